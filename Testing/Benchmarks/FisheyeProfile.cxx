/**
 * fisheye-profile: only the filter's lens moves, for profilers (valgrind --tool=callgrind,
 * perf stat) and quick A/B timings, without the thesis method that dominates fisheye-benchmark's
 * run time. Same lens and moves as fisheye-benchmark's filter column (Slice mode, thesis TPS,
 * R = min(80 px, 0.4 L), Ri = 7/8 R, linear, centre dragged by (3, 2) px per move), under
 * ParaView's shipped threading (Sequential vtkSMPTools, vtkMultiThreader capped at 1).
 *
 * Usage: fisheye-profile [size (2048)] [float|uint16 (float)] [threads (0 = all)] [moves (20)]
 * Prints the median, min and max ms per move (move 0, the warm-up, is not counted).
 */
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
void Fill(vtkImageData* image, int n)
{
  T* p = static_cast<T*>(image->GetScalarPointer());
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double v =
        0.5 + 0.25 * std::sin(0.05 * i) * std::cos(0.037 * j) + 0.2 * std::sin(0.31 * i + 0.17 * j);
      p[static_cast<size_t>(j) * n + i] = static_cast<T>(60000.0 * v);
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
  if (n < 16 || moves < 1)
  {
    std::fprintf(stderr, "usage: %s [size] [float|uint16] [threads] [moves]\n", argv[0]);
    return EXIT_FAILURE;
  }
  vtkMultiThreader::SetGlobalMaximumNumberOfThreads(1);
  vtkSMPTools::SetBackend("Sequential");

  const double spacing = 10.5;
  vtkNew<vtkImageData> image;
  image->SetExtent(0, n - 1, 0, n - 1, 0, 0);
  image->SetSpacing(spacing, spacing, spacing);
  image->SetOrigin(-1234.5, 567.25, 0.0);
  image->AllocateScalars(isFloat ? VTK_FLOAT : VTK_UNSIGNED_SHORT, 1);
  if (isFloat)
  {
    Fill<float>(image, n);
  }
  else
  {
    Fill<unsigned short>(image, n);
  }

  const double radius = std::min(80.0, 0.4 * n) * spacing;
  vtkNew<vtkFisheyeSliceFilter> filter;
  filter->SetInputData(image);
  filter->SetSliceOrientationToXY();
  filter->SetSliceIndex(0);
  filter->SetOutputMode(vtkFisheyeSliceFilter::OUTPUT_SLICE);
  filter->SetInterpolation(vtkFisheyeSliceFilter::INTERPOLATION_LINEAR);
  filter->SetRadius(radius);
  filter->SetInnerRadius(radius * 7.0 / 8.0);
  filter->SetNumberOfThreads(threads);

  const double c0 = -1234.5 + 0.5 * (n - 1) * spacing;
  const double c1 = 567.25 + 0.5 * (n - 1) * spacing;
  std::vector<double> ms;
  for (int k = 0; k <= moves; ++k)
  {
    // Triangle wave of (3, 2) px steps up to (30, 20) px, as fisheye-benchmark.
    const int t = k % 20;
    const int s = t <= 10 ? t : 20 - t;
    const auto start = std::chrono::steady_clock::now();
    filter->SetCenter(c0 + 3.0 * s * spacing, c1 + 2.0 * s * spacing, 0.0);
    filter->Update();
    const auto end = std::chrono::steady_clock::now();
    if (k > 0)
    {
      ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
    }
  }
  std::sort(ms.begin(), ms.end());
  std::printf("%dx%d %s threads %d: median %.3f ms, min %.3f, max %.3f (%d moves)\n", n, n,
    isFloat ? "float32" : "uint16", threads, ms[ms.size() / 2], ms.front(), ms.back(), moves);
  return EXIT_SUCCESS;
}
