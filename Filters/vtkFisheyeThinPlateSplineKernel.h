/**
 * @file    vtkFisheyeThinPlateSplineKernel.h
 * @brief   The thin-plate spline's kernel sum over many points (private to the Filters module).
 *
 * d(p) += sum_i U(|p - s_i|) w_i with U(r) = r^2 ln r, for n points at once. Compiled on its own
 * with -ffast-math so that GCC vectorises the logarithm (glibc's libmvec), and cloned for AVX-512
 * (8 logarithms per call) and AVX2 (4) with a run-time dispatch to the plain x86-64 version on
 * older processors.
 */

#ifndef vtkFisheyeThinPlateSplineKernel_h
#define vtkFisheyeThinPlateSplineKernel_h

namespace vtkFisheyeThinPlateSplineKernel
{
/**
 * For k < n: dx[k] += sum_i U(|(x[k], y[k]) - (su[i], sv[i])|) wu[i], likewise dy with wv.
 */
void Accumulate(int count, const double* su, const double* sv, const double* wu, const double* wv,
  int n, const double* x, const double* y, double* dx, double* dy);
}

#endif
