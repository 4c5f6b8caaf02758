// Compiled with -ffast-math (see CMakeLists.txt): only this loop, whose inputs are finite.
#include "vtkFisheyeThinPlateSplineKernel.h"

#include <algorithm>
#include <cmath>

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define FISHEYE_KERNEL_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define FISHEYE_KERNEL_CLONES
#endif

FISHEYE_KERNEL_CLONES
void vtkFisheyeThinPlateSplineKernel::Accumulate(int count, const double* su, const double* sv,
  const double* wu, const double* wv, int n, const double* x, const double* y, double* dx,
  double* dy)
{
  for (int i = 0; i < count; ++i)
  {
    const double u0 = su[i];
    const double v0 = sv[i];
    const double w0 = wu[i];
    const double w1 = wv[i];
    for (int k = 0; k < n; ++k)
    {
      const double a = x[k] - u0;
      const double b = y[k] - v0;
      // r^2 ln r = r^2 ln(r^2) / 2; at a landmark (r = 0) the tiny floor gives ~1e-198, i.e. 0.
      const double r2 = std::max(a * a + b * b, 1e-200);
      const double kernel = 0.5 * r2 * std::log(r2);
      dx[k] += kernel * w0;
      dy[k] += kernel * w1;
    }
  }
}
