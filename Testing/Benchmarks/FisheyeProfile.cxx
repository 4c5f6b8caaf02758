/**
 * fisheye-profile: only the filter's lens moves, for profilers (valgrind --tool=callgrind,
 * perf stat) and quick A/B timings, without the thesis method that dominates fisheye-benchmark's
 * run time. Same lens and moves as fisheye-benchmark's filter column (Slice mode, thesis TPS,
 * R = min(80 px, 0.4 L), Ri = 7/8 R, linear, centre dragged by (3, 2) px per move), under
 * ParaView's shipped threading (Sequential vtkSMPTools, vtkMultiThreader capped at 1).
 *
 * Usage: fisheye-profile [size (2048)] [float|uint16 (float)] [threads (0 = all)] [moves (20)]
 *                        [xy|xz|yz (xy)] [profile (0 = Thesis TPS; 1 Linear, 2 Gaussian,
 *                        3 Sarkar-Brown)] [magnification (2)] [radius px (min(80, 0.4 size))]
 * xy: one size x size slice; xz and yz: the middle slice of a volume 4 samples thick along the
 * slice normal (so that the slice is read in place with its volume strides).
 * Prints the median, min and max ms per move (move 0, the warm-up, is not counted).
 */
#include "vtkFisheyeLensConstants.h"
#include "vtkFisheyeSliceFilter.h"
#include "vtkImageData.h"
#include "vtkMultiThreader.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace
{
template <typename T>
void Fill(vtkImageData* image)
{
  const int* d = image->GetDimensions();
  T* p = static_cast<T*>(image->GetScalarPointer());
  for (int k = 0; k < d[2]; ++k)
  {
    for (int j = 0; j < d[1]; ++j)
    {
      for (int i = 0; i < d[0]; ++i)
      {
        // The pattern over the slice's two in-plane axes (the long ones).
        const int a = d[0] > 4 ? i : j;
        const int b = d[0] > 4 ? (d[1] > 4 ? j : k) : k;
        const double v = 0.5 + 0.25 * std::sin(0.05 * a) * std::cos(0.037 * b) +
          0.2 * std::sin(0.31 * a + 0.17 * b);
        *p++ = static_cast<T>(60000.0 * v);
      }
    }
  }
}
}

int main(int argc, char* argv[])
{
  const int n = argc > 1 ? std::atoi(argv[1]) : 2048;
  const bool isFloat = argc > 2 ? std::strcmp(argv[2], "uint16") != 0 : true;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 0;
  const int moves = argc > 4 ? std::atoi(argv[4]) : 20;
  const char* orientation = argc > 5 ? argv[5] : "xy";
  const int profile = argc > 6 ? std::atoi(argv[6]) : 0;
  const double magnification = argc > 7 ? std::atof(argv[7]) : 2.0;
  const double radiusPx = argc > 8 ? std::atof(argv[8]) : std::min(vtkFisheyeLensConstants::DefaultRadiusPixels,
      vtkFisheyeLensConstants::DefaultRadiusShortSideFraction * n);
  const int normal = std::strcmp(orientation, "yz") == 0 ? 0
    : std::strcmp(orientation, "xz") == 0                ? 1
                                                         : 2;
  if (n < 16 || moves < 1 || profile < 0 || profile > 3 || !(magnification >= 1.0) ||
    !(radiusPx > 0.0))
  {
    std::fprintf(stderr,
      "usage: %s [size] [float|uint16] [threads] [moves] [xy|xz|yz] [profile 0-3] [magnification] [radius px]\n",
      argv[0]);
    return EXIT_FAILURE;
  }
  vtkMultiThreader::SetGlobalMaximumNumberOfThreads(1);
  vtkSMPTools::SetBackend("Sequential");

  const double spacing = 10.5;
  vtkNew<vtkImageData> image;
  int extent[6] = { 0, n - 1, 0, n - 1, 0, n - 1 };
  extent[2 * normal + 1] = normal == 2 ? 0 : 3;
  image->SetExtent(extent);
  image->SetSpacing(spacing, spacing, spacing);
  image->SetOrigin(-1234.5, 567.25, 0.0);
  image->AllocateScalars(isFloat ? VTK_FLOAT : VTK_UNSIGNED_SHORT, 1);
  if (isFloat)
  {
    Fill<float>(image);
  }
  else
  {
    Fill<unsigned short>(image);
  }

  const double radius = radiusPx * spacing;
  vtkNew<vtkFisheyeSliceFilter> filter;
  filter->SetInputData(image);
  filter->SetSliceOrientation(normal == 2 ? vtkFisheyeSliceFilter::SLICE_XY
      : normal == 1                       ? vtkFisheyeSliceFilter::SLICE_XZ
                                          : vtkFisheyeSliceFilter::SLICE_YZ);
  filter->SetSliceIndex(normal == 2 ? 0 : 1);
  filter->SetOutputMode(vtkFisheyeSliceFilter::OUTPUT_SLICE);
  filter->SetInterpolation(vtkFisheyeSliceFilter::INTERPOLATION_LINEAR);
  filter->SetRadius(radius);
  filter->SetInnerRadius(radius * 7.0 / 8.0);
  filter->SetNumberOfThreads(threads);
  filter->SetProfile(profile);
  filter->SetMagnification(magnification);

  // In-plane centre (c0, c1) along the slice's u and v axes.
  const double origin[3] = { -1234.5, 567.25, 0.0 };
  const int axisU = normal == 0 ? 1 : 0;
  const int axisV = normal == 2 ? 1 : 2;
  const double c0 = origin[axisU] + 0.5 * (n - 1) * spacing;
  const double c1 = origin[axisV] + 0.5 * (n - 1) * spacing;
  std::vector<double> ms;
  for (int k = 0; k <= moves; ++k)
  {
    // Triangle wave of (3, 2) px steps up to (30, 20) px, as fisheye-benchmark.
    const int t = k % 20;
    const int s = t <= 10 ? t : 20 - t;
    const auto start = std::chrono::steady_clock::now();
    double center[3] = { origin[0], origin[1], origin[2] };
    center[normal] = origin[normal] + (normal == 2 ? 0.0 : spacing);
    center[axisU] = c0 + 3.0 * s * spacing;
    center[axisV] = c1 + 2.0 * s * spacing;
    filter->SetCenter(center);
    filter->Update();
    const auto end = std::chrono::steady_clock::now();
    if (k > 0)
    {
      ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
    }
  }
  std::sort(ms.begin(), ms.end());
  std::printf("%dx%d %s %s threads %d profile %d M %g: median %.3f ms, min %.3f, max %.3f (%d moves)\n",
    n, n, orientation, isFloat ? "float32" : "uint16", threads, profile, magnification,
    ms[ms.size() / 2], ms.front(), ms.back(), moves);
  return EXIT_SUCCESS;
}
