/**
 * @file    FisheyeBenchmark.cxx
 * @brief   fisheye-benchmark: lens-move timings, accuracy, locality and memory of the fish-eye
 *          lens (issue 4), against the public API of FisheyeLens::Filters only.
 *
 * In one process, for float32 and uint16 XY slices of each size, with 1 thread and with all
 * threads, it times a sequence of lens moves (the centre shifted a few pixels between updates,
 * as when dragging) for
 *  - the thesis method: vtkImageReslice (linear) with SetResliceTransform(the thesis
 *    vtkThinPlateSplineTransform, from vtkFisheyeLensLandmarks + vtkFisheyeThinPlateSplineMapping),
 *    at its best (vtkMultiThreader cap lifted; multithreader or STDThread SMP, whichever is
 *    faster here);
 *  - vtkFisheyeSliceFilter in Slice mode with the thesis TPS lens, under ParaView's shipped
 *    threading (vtkSMPTools backend Sequential, vtkMultiThreader capped at 1 thread, as pvpython);
 *  - the floor: an identity vtkImageReslice, memcpy of the slice and vtkImageData::DeepCopy.
 * It also measures the filter's displacement error against the exact per-pixel TPS (through a
 * coordinate-ramp image), the difference to the thesis output, the locality of the lens,
 * LensEnabled = 0 pass-through and peak memory of Slice mode on a 1 GiB uint16 volume.
 *
 * Exit status: 0 when every run produced the expected output without VTK errors (no timing
 * assertions), 1 otherwise.
 */

#include "vtkFisheyeDisplacementGrid.h"
#include "vtkFisheyeLensConstants.h"
#include "vtkFisheyeLensLandmarks.h"
#include "vtkFisheyeLensProfile.h"
#include "vtkFisheyeParallel.h"
#include "vtkFisheyeSimd.h"
#include "vtkFisheyeSliceFilter.h"
#include "vtkFisheyeSliceFrame.h"
#include "vtkFisheyeSliceResampler.h"
#include "vtkFisheyeThinPlateSplineMapping.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExtractVOI.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageReslice.h"
#include "vtkMultiThreader.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkThinPlateSplineTransform.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedShortArray.h"
#include "vtkVersion.h"

#include <sched.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#ifndef FISHEYE_BENCHMARK_BUILD_TYPE
#define FISHEYE_BENCHMARK_BUILD_TYPE "unknown"
#endif
#ifndef FISHEYE_BENCHMARK_CXX_FLAGS
#define FISHEYE_BENCHMARK_CXX_FLAGS ""
#endif

namespace
{
//==============================================================================
// Failure accounting and VTK message capture
//==============================================================================
std::atomic<int> Failures{ 0 };

void Fail(const std::string& what)
{
  std::cerr << "FAILED: " << what << std::endl;
  ++Failures;
}

/** Counts VTK errors and warnings (from any thread) and prints them as usual. */
class CountingOutputWindow : public vtkOutputWindow
{
public:
  static CountingOutputWindow* New();
  vtkTypeMacro(CountingOutputWindow, vtkOutputWindow);
  void DisplayErrorText(const char* text) override
  {
    ++this->Errors;
    this->Superclass::DisplayErrorText(text);
  }
  void DisplayWarningText(const char* text) override
  {
    ++this->Warnings;
    this->Superclass::DisplayWarningText(text);
  }
  void DisplayGenericWarningText(const char* text) override
  {
    ++this->Warnings;
    this->Superclass::DisplayGenericWarningText(text);
  }
  std::atomic<int> Errors{ 0 };
  std::atomic<int> Warnings{ 0 };

protected:
  CountingOutputWindow() = default;
  ~CountingOutputWindow() override = default;
};
vtkStandardNewMacro(CountingOutputWindow);

CountingOutputWindow* Messages = nullptr;

//==============================================================================
// Small utilities
//==============================================================================
using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

int HardwareThreads()
{
  const unsigned n = std::thread::hardware_concurrency();
  return n > 0 ? static_cast<int>(n) : 1;
}

/** fn(begin, end) over [0, n) on `threads` std::threads (the benchmark's own helpers). */
void ParallelFor(
  std::int64_t n, int threads, const std::function<void(std::int64_t, std::int64_t)>& fn)
{
  threads = static_cast<int>(std::max<std::int64_t>(1, std::min<std::int64_t>(threads, n)));
  if (threads == 1)
  {
    fn(0, n);
    return;
  }
  std::vector<std::thread> pool;
  const std::int64_t chunk = (n + threads - 1) / threads;
  for (int t = 1; t < threads; ++t)
  {
    const std::int64_t b = t * chunk;
    const std::int64_t e = std::min(n, b + chunk);
    if (b < e)
    {
      pool.emplace_back([&fn, b, e] { fn(b, e); });
    }
  }
  fn(0, std::min(n, chunk));
  for (std::thread& t : pool)
  {
    t.join();
  }
}

/** kB value of a "Name:   1234 kB" line of /proc/self/status, -1 if unavailable. */
long ProcStatusKiB(const char* name)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t len = std::strlen(name);
  while (std::getline(in, line))
  {
    if (line.compare(0, len, name) == 0 && line.size() > len && line[len] == ':')
    {
      return std::atol(line.c_str() + len + 1);
    }
  }
  return -1;
}

double MiB(double bytes)
{
  return bytes / (1024.0 * 1024.0);
}

/** Reset VmHWM to the current RSS (Linux >= 4.0, "echo 5 > /proc/self/clear_refs"). */
bool ResetPeakRss()
{
  {
    std::ofstream out("/proc/self/clear_refs");
    if (!out)
    {
      return false;
    }
    out << "5\n";
    out.flush();
    if (!out)
    {
      return false;
    }
  }
  const long hwm = ProcStatusKiB("VmHWM");
  const long rss = ProcStatusKiB("VmRSS");
  return hwm >= 0 && rss >= 0 && hwm <= rss + 1024;
}

std::string Trim(const std::string& s)
{
  const std::size_t b = s.find_first_not_of(" \t");
  const std::size_t e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::string CpuModel()
{
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
  {
    if (line.compare(0, 10, "model name") == 0)
    {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos)
      {
        return Trim(line.substr(colon + 1));
      }
    }
  }
  return "unknown";
}

std::string CpuFlagsOfInterest()
{
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
  {
    if (line.compare(0, 5, "flags") == 0)
    {
      std::string found;
      for (const char* f : { " sse4_2", " avx", " avx2", " fma", " avx512f" })
      {
        if ((line + " ").find(std::string(f) + " ") != std::string::npos)
        {
          found += f;
        }
      }
      return Trim(found);
    }
  }
  return "";
}

std::string Fmt(const char* format, double value);

std::string LoadAverage()
{
  std::ifstream in("/proc/loadavg");
  double a = -1, b = -1, c = -1;
  in >> a >> b >> c;
  return a < 0 ? std::string("?") : Fmt("%.2f", a) + " " + Fmt("%.2f", b) + " " + Fmt("%.2f", c);
}

long MemTotalMiB()
{
  std::ifstream in("/proc/meminfo");
  std::string key;
  long kb = 0;
  while (in >> key >> kb)
  {
    if (key == "MemTotal:")
    {
      return kb / 1024;
    }
    in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return -1;
}

std::string Fmt(const char* format, double value)
{
  char buf[64];
  if (!std::isfinite(value))
  {
    std::snprintf(buf, sizeof(buf), "%s", "-");
    return buf;
  }
  std::snprintf(buf, sizeof(buf), format, value);
  return buf;
}

std::string Pad(const std::string& s, int width, bool left = false)
{
  if (static_cast<int>(s.size()) >= width)
  {
    return s;
  }
  const std::string fill(width - s.size(), ' ');
  return left ? s + fill : fill + s;
}

/** A number with a precision that suits milliseconds from 0.01 to 100000. */
std::string Ms(double ms)
{
  if (!std::isfinite(ms))
  {
    return "-";
  }
  if (ms < 10.0)
  {
    return Fmt("%.3f", ms);
  }
  if (ms < 1000.0)
  {
    return Fmt("%.2f", ms);
  }
  return Fmt("%.1f", ms);
}

//==============================================================================
// Options
//==============================================================================
struct Options
{
  std::vector<int> Sizes = { 512, 1024, 2048, 4096 };
  std::vector<int> Threads = { 1, 0 }; // 0 = all
  int Moves = 20;
  bool MovesSet = false;
  double CellBudgetMs = 5000.0;
  bool Adaptive = true;
  bool Memory = true;
  int MemorySize[3] = { 1024, 1024, 512 };
  bool Smoke = false;
  double Spacing = 10.5;
  bool LiftCapsForFilter = false;
  // Issue 4's measurements (the thesis method, accuracy, locality, memory); off with
  // --radial-only.
  bool Issue4 = true;
  // Issue 11's radial profiles against the copy of the slice; off with --no-radial.
  bool Radial = true;
  std::vector<int> RadialSizes = { 1024, 2048, 4096 };
  std::vector<int> Profiles = { vtkFisheyeLensConstants::PROFILE_LINEAR,
    vtkFisheyeLensConstants::PROFILE_GAUSSIAN, vtkFisheyeLensConstants::PROFILE_SARKAR_BROWN };
  int RadialMoves = 60;
  int Rounds = 6;
  double Magnification = 2.0;
};

void Usage(std::ostream& os)
{
  os << "Usage: fisheye-benchmark [options]\n"
        "  --sizes A,B,...     slice sizes (square), default 512,1024,2048,4096\n"
        "  --moves N           lens moves per timed cell (maximum; default 20)\n"
        "  --budget S          seconds per timed cell before the move count is cut (default 5);\n"
        "                      a method whose first update alone exceeds it is timed once\n"
        "  --no-adaptive       always run --moves moves, however long they take\n"
        "  --threads LIST      thread counts, numbers or 'all' (default 1,all)\n"
        "  --memory / --no-memory   1024x1024x512 uint16 volume memory check (default on)\n"
        "  --memory-size X,Y,Z volume size of the memory check\n"
        "  --spacing S         in-plane and slice spacing of the test images (default 10.5)\n"
        "  --lift-caps-for-filter   time the filter with vtkSMPTools STDThread and the\n"
        "                      vtkMultiThreader cap lifted (default: ParaView's shipped\n"
        "                      Sequential backend and a 1-thread cap, as pvpython)\n"
        "  --radial-only       only the radial profiles (issue 11), not issue 4's tables\n"
        "  --no-radial         only issue 4's tables, not the radial profiles\n"
        "  --radial-sizes A,B  slice sizes of the radial profiles (default 1024,2048,4096)\n"
        "  --profiles LIST     radial profiles: linear, gaussian, sarkar-brown or 1, 2, 3\n"
        "                      (default all three)\n"
        "  --radial-moves N    timed moves per column of the radial benchmark (default 60)\n"
        "  --rounds R          interleaved rounds the radial moves are split into (default 6)\n"
        "  --magnification M   Magnification of the radial profiles (default 2)\n"
        "  --smoke             tiny run for ctest: sizes 64,128, 3 moves, 128x128x64 volume\n"
        "  --help\n";
}

bool ParseIntList(const std::string& text, std::vector<int>& out, bool allowAll)
{
  out.clear();
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
  {
    item = Trim(item);
    if (allowAll && item == "all")
    {
      out.push_back(0);
      continue;
    }
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || v <= 0 || v > 1000000)
    {
      return false;
    }
    out.push_back(static_cast<int>(v));
  }
  return !out.empty();
}

bool ParseOptions(int argc, char* argv[], Options& o)
{
  bool sizesSet = false, memorySizeSet = false, radialSizesSet = false, radialMovesSet = false,
       roundsSet = false;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    auto value = [&](std::string& v)
    {
      if (a + 1 >= argc)
      {
        std::cerr << arg << " needs a value\n";
        return false;
      }
      v = argv[++a];
      return true;
    };
    std::string v;
    if (arg == "--help" || arg == "-h")
    {
      Usage(std::cout);
      std::exit(0);
    }
    else if (arg == "--sizes")
    {
      if (!value(v) || !ParseIntList(v, o.Sizes, false))
      {
        std::cerr << "bad --sizes\n";
        return false;
      }
      for (int s : o.Sizes)
      {
        if (s < 16)
        {
          std::cerr << "--sizes: sizes must be >= 16\n";
          return false;
        }
      }
      sizesSet = true;
    }
    else if (arg == "--moves")
    {
      std::vector<int> m;
      if (!value(v) || !ParseIntList(v, m, false) || m.size() != 1)
      {
        std::cerr << "bad --moves\n";
        return false;
      }
      o.Moves = m[0];
      o.MovesSet = true;
    }
    else if (arg == "--budget")
    {
      if (!value(v))
      {
        return false;
      }
      o.CellBudgetMs = 1000.0 * std::atof(v.c_str());
      if (!(o.CellBudgetMs > 0.0))
      {
        std::cerr << "bad --budget\n";
        return false;
      }
    }
    else if (arg == "--no-adaptive")
    {
      o.Adaptive = false;
    }
    else if (arg == "--threads")
    {
      if (!value(v) || !ParseIntList(v, o.Threads, true))
      {
        std::cerr << "bad --threads\n";
        return false;
      }
    }
    else if (arg == "--memory")
    {
      o.Memory = true;
    }
    else if (arg == "--no-memory")
    {
      o.Memory = false;
    }
    else if (arg == "--memory-size")
    {
      std::vector<int> m;
      if (!value(v) || !ParseIntList(v, m, false) || m.size() != 3)
      {
        std::cerr << "bad --memory-size\n";
        return false;
      }
      std::copy(m.begin(), m.end(), o.MemorySize);
      memorySizeSet = true;
    }
    else if (arg == "--spacing")
    {
      if (!value(v) || !(std::atof(v.c_str()) > 0.0))
      {
        std::cerr << "bad --spacing\n";
        return false;
      }
      o.Spacing = std::atof(v.c_str());
    }
    else if (arg == "--lift-caps-for-filter")
    {
      o.LiftCapsForFilter = true;
    }
    else if (arg == "--radial-only")
    {
      o.Issue4 = false;
      o.Radial = true;
    }
    else if (arg == "--no-radial")
    {
      o.Radial = false;
    }
    else if (arg == "--radial-sizes")
    {
      if (!value(v) || !ParseIntList(v, o.RadialSizes, false) ||
        *std::min_element(o.RadialSizes.begin(), o.RadialSizes.end()) < 16)
      {
        std::cerr << "bad --radial-sizes (sizes >= 16)\n";
        return false;
      }
      radialSizesSet = true;
    }
    else if (arg == "--profiles")
    {
      if (!value(v))
      {
        return false;
      }
      o.Profiles.clear();
      std::stringstream ss(v);
      std::string item;
      while (std::getline(ss, item, ','))
      {
        item = Trim(item);
        std::string lower = item;
        std::transform(lower.begin(), lower.end(), lower.begin(),
          [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
        const int p = lower == "linear" || lower == "1" ? vtkFisheyeLensConstants::PROFILE_LINEAR
          : lower == "gaussian" || lower == "2"         ? vtkFisheyeLensConstants::PROFILE_GAUSSIAN
          : lower == "sarkar-brown" || lower == "3" ? vtkFisheyeLensConstants::PROFILE_SARKAR_BROWN
                                                    : -1;
        if (p < 0)
        {
          std::cerr << "bad --profiles entry '" << item << "' (linear, gaussian, sarkar-brown)\n";
          return false;
        }
        o.Profiles.push_back(p);
      }
      if (o.Profiles.empty())
      {
        std::cerr << "bad --profiles\n";
        return false;
      }
    }
    else if (arg == "--radial-moves" || arg == "--rounds")
    {
      std::vector<int> m;
      if (!value(v) || !ParseIntList(v, m, false) || m.size() != 1)
      {
        std::cerr << "bad " << arg << "\n";
        return false;
      }
      (arg == "--rounds" ? o.Rounds : o.RadialMoves) = m[0];
      (arg == "--rounds" ? roundsSet : radialMovesSet) = true;
    }
    else if (arg == "--magnification")
    {
      if (!value(v) || !(std::atof(v.c_str()) >= 1.0) || !(std::atof(v.c_str()) <= 16.0))
      {
        std::cerr << "bad --magnification (1 to 16)\n";
        return false;
      }
      o.Magnification = std::atof(v.c_str());
    }
    else if (arg == "--smoke")
    {
      o.Smoke = true;
    }
    else
    {
      std::cerr << "unknown option " << arg << "\n";
      Usage(std::cerr);
      return false;
    }
  }
  if (o.Smoke)
  {
    if (!sizesSet)
    {
      o.Sizes = { 64, 128 };
    }
    if (!o.MovesSet)
    {
      o.Moves = 3;
    }
    if (!memorySizeSet)
    {
      o.MemorySize[0] = 128;
      o.MemorySize[1] = 128;
      o.MemorySize[2] = 64;
    }
    if (!radialSizesSet)
    {
      o.RadialSizes = { 64, 128 };
    }
    if (!radialMovesSet)
    {
      o.RadialMoves = 4;
    }
    if (!roundsSet)
    {
      o.Rounds = 2;
    }
  }
  return true;
}

std::string ThreadLabel(int threads)
{
  return threads == 0 ? "all(" + std::to_string(HardwareThreads()) + ")" : std::to_string(threads);
}

int ResolveThreads(int threads)
{
  return threads == 0 ? HardwareThreads() : threads;
}

//==============================================================================
// Test images
//==============================================================================
std::uint64_t SplitMix64(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/**
 * A smooth, deterministic CT-like pattern at pixel (x, y), in [0, 65535]: a matrix with ply
 * banding, wavy bright fibres every 90 px and one dark Gaussian pore per 64 x 64 cell.
 */
double CTPattern(double x, double y)
{
  constexpr double twoPi = 6.283185307179586;
  double v = 18000.0 + 1500.0 * std::sin(twoPi * y / 173.0 + 0.7) +
    600.0 * std::sin(twoPi * (x + 0.5 * y) / 411.0);
  const double yy = y + 20.0 * std::sin(twoPi * x / 800.0);
  const double d = yy - 90.0 * std::floor(yy / 90.0) - 45.0;
  v += 9000.0 * std::exp(-d * d / (2.0 * 3.0 * 3.0));
  const double cx = std::floor(x / 64.0);
  const double cy = std::floor(y / 64.0);
  const std::uint64_t h =
    SplitMix64(static_cast<std::uint64_t>(static_cast<std::int64_t>(cx)) * 0x100000001B3ull ^
      static_cast<std::uint64_t>(static_cast<std::int64_t>(cy)));
  const double h1 = (h & 0xFFFF) / 65535.0;
  const double h2 = ((h >> 16) & 0xFFFF) / 65535.0;
  const double h3 = ((h >> 32) & 0xFFFF) / 65535.0;
  const double px = 64.0 * cx + 20.0 + 24.0 * h1;
  const double py = 64.0 * cy + 20.0 + 24.0 * h2;
  const double sigma = 1.0 + 2.5 * h3;
  const double r2 = (x - px) * (x - px) + (y - py) * (y - py);
  v -= 14000.0 * std::exp(-r2 / (2.0 * sigma * sigma));
  return std::max(0.0, std::min(65535.0, v));
}

/** The test slices' origin: non-zero in-plane, z = 0 (the TPS is solved on (u, v, 0)). */
void SliceOrigin(double spacing, double origin[3])
{
  origin[0] = -1234.5 * spacing / 10.5;
  origin[1] = 567.25 * spacing / 10.5;
  origin[2] = 0.0;
}

vtkSmartPointer<vtkImageData> NewSliceImage(int n, double spacing, int vtkType, int components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(0, n - 1, 0, n - 1, 0, 0);
  double origin[3];
  SliceOrigin(spacing, origin);
  image->SetOrigin(origin);
  image->SetSpacing(spacing, spacing, spacing);
  image->AllocateScalars(vtkType, components);
  return image;
}

vtkSmartPointer<vtkImageData> MakeCTSlice(int n, double spacing, int vtkType)
{
  auto image = NewSliceImage(n, spacing, vtkType, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  scalars->SetName("CT");
  void* ptr = scalars->GetVoidPointer(0);
  ParallelFor(n, HardwareThreads(),
    [&](std::int64_t j0, std::int64_t j1)
    {
      for (std::int64_t j = j0; j < j1; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          const double v = CTPattern(i, static_cast<double>(j));
          const std::int64_t id = j * n + i;
          if (vtkType == VTK_FLOAT)
          {
            static_cast<float*>(ptr)[id] = static_cast<float>(v);
          }
          else
          {
            static_cast<std::uint16_t*>(ptr)[id] = static_cast<std::uint16_t>(std::lround(v));
          }
        }
      }
    });
  return image;
}

/** 2-component float64 image whose components are the pixel's own (i, j) indices. */
vtkSmartPointer<vtkImageData> MakeRampSlice(int n, double spacing)
{
  auto image = NewSliceImage(n, spacing, VTK_DOUBLE, 2);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  scalars->SetName("ij");
  double* p = static_cast<double*>(scalars->GetVoidPointer(0));
  ParallelFor(n, HardwareThreads(),
    [&](std::int64_t j0, std::int64_t j1)
    {
      for (std::int64_t j = j0; j < j1; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          p[2 * (j * n + i)] = i;
          p[2 * (j * n + i) + 1] = static_cast<double>(j);
        }
      }
    });
  return image;
}

/** Output of an update: n x n x 1, point scalars with n^2 tuples of `components`. */
bool CheckSliceOutput(vtkImageData* out, int n, int components, const std::string& what)
{
  std::ostringstream why;
  if (!out)
  {
    why << "no output";
  }
  else
  {
    int dims[3];
    out->GetDimensions(dims);
    vtkDataArray* s = out->GetPointData()->GetScalars();
    if (dims[0] != n || dims[1] != n || dims[2] != 1)
    {
      why << "output dimensions " << dims[0] << " x " << dims[1] << " x " << dims[2]
          << ", expected " << n << " x " << n << " x 1";
    }
    else if (!s)
    {
      why << "output has no point scalars";
    }
    else if (s->GetNumberOfTuples() != static_cast<vtkIdType>(n) * n ||
      s->GetNumberOfComponents() != components)
    {
      why << "output scalars have " << s->GetNumberOfTuples() << " tuples of "
          << s->GetNumberOfComponents() << " components";
    }
  }
  if (!why.str().empty())
  {
    Fail(what + ": " + why.str());
    return false;
  }
  return true;
}

//==============================================================================
// Lens geometry shared by all methods
//==============================================================================
struct Lens
{
  int N = 0;            // slice size (pixels per side)
  double Spacing = 1.0; // world units per pixel
  double Origin[3] = { 0, 0, 0 };
  double RadiusPx = 80; // thesis default R = min(80 px, 0.4 L)
  double InnerPx = vtkFisheyeLensConstants::DefaultInnerRadiusPixels; // Ri = R * 70 / 80
  double CenterI = 0;   // lens centre at move 0, index units (the slice centre)
  double CenterJ = 0;

  Lens(int n, double spacing)
    : N(n)
    , Spacing(spacing)
  {
    SliceOrigin(spacing, this->Origin);
    this->RadiusPx = std::min(vtkFisheyeLensConstants::DefaultRadiusPixels,
      vtkFisheyeLensConstants::DefaultRadiusShortSideFraction * (n - 1));
    this->InnerPx = this->RadiusPx * vtkFisheyeLensConstants::DefaultInnerRadiusRatio;
    this->CenterI = this->CenterJ = 0.5 * (n - 1);
  }

  double Radius() const { return this->RadiusPx * this->Spacing; }
  double InnerRadius() const { return this->InnerPx * this->Spacing; }

  /** Move k's offset (index units): a triangle wave along (3, 2) px, up to (30, 20) px. */
  static void MoveOffset(int k, double& di, double& dj)
  {
    const int m = k % 20;
    const int t = m <= 10 ? m : 20 - m;
    di = 3.0 * t;
    dj = 2.0 * t;
  }

  void MoveCenterIndex(int k, double& ci, double& cj) const
  {
    double di, dj;
    MoveOffset(k, di, dj);
    ci = this->CenterI + di;
    cj = this->CenterJ + dj;
  }

  void MoveCenterWorld(int k, double world[3]) const
  {
    double ci, cj;
    this->MoveCenterIndex(k, ci, cj);
    world[0] = this->Origin[0] + ci * this->Spacing;
    world[1] = this->Origin[1] + cj * this->Spacing;
    world[2] = this->Origin[2];
  }

  vtkFisheyeSliceFrame Frame() const
  {
    const int ext[6] = { 0, this->N - 1, 0, this->N - 1, 0, 0 };
    const double sp[3] = { this->Spacing, this->Spacing, this->Spacing };
    return vtkFisheyeSliceFrame(vtkFisheyeSliceFrame::XY, ext, this->Origin, sp);
  }
};

/** A timed move's output: checked, and the first move's kept (deep copy) when asked for. */
bool CheckMoveOutput(vtkImageData* out, const Lens& lens, int components, const std::string& what,
  int move, vtkSmartPointer<vtkImageData>* firstOutput)
{
  if (!CheckSliceOutput(out, lens.N, components, what))
  {
    return false;
  }
  if (move == 0 && firstOutput)
  {
    *firstOutput = vtkSmartPointer<vtkImageData>::New();
    (*firstOutput)->DeepCopy(out);
  }
  return true;
}

//==============================================================================
// Timing of a sequence of lens moves
//==============================================================================
struct Stats
{
  int N = 0;
  double Median = NAN;
  double Min = NAN;
  double Max = NAN;
  bool FirstUpdateOnly = false; // timed once: the first update took longer than the budget
  bool Ran = false;
};

Stats Summarize(std::vector<double> samples, bool firstOnly)
{
  Stats s;
  s.Ran = true;
  s.FirstUpdateOnly = firstOnly;
  s.N = static_cast<int>(samples.size());
  if (samples.empty())
  {
    return s;
  }
  std::sort(samples.begin(), samples.end());
  const std::size_t n = samples.size();
  s.Median = n % 2 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
  s.Min = samples.front();
  s.Max = samples.back();
  return s;
}

/**
 * step(k) performs lens move k and returns its milliseconds (negative: failed). Move 0 (the
 * first update, lens placed at the slice centre) is a warm-up; moves 1.. are timed until
 * o.Moves moves or, when adaptive, until the cell's budget is spent (at least one move). If
 * the first update alone takes longer than the budget, it is the only sample.
 */
Stats RunMoves(const Options& o, const std::function<double(int)>& step)
{
  const double t0 = step(0);
  if (t0 < 0.0)
  {
    return Summarize({}, false);
  }
  if (o.Adaptive && t0 >= o.CellBudgetMs)
  {
    return Summarize({ t0 }, true);
  }
  std::vector<double> samples;
  double spent = t0;
  for (int k = 1; k <= o.Moves; ++k)
  {
    const double t = step(k);
    if (t < 0.0)
    {
      break;
    }
    samples.push_back(t);
    spent += t;
    if (o.Adaptive && spent >= o.CellBudgetMs)
    {
      break;
    }
  }
  return Summarize(samples, false);
}

//==============================================================================
// Threading set-ups
//==============================================================================
enum class ResliceThreading
{
  MultiThreader, // vtkMultiThreader, reslice->SetNumberOfThreads(n)
  SMP            // EnableSMP on, vtkSMPTools STDThread backend, Initialize(n)
};

const char* ResliceThreadingName(ResliceThreading t)
{
  return t == ResliceThreading::SMP ? "EnableSMP + vtkSMPTools STDThread"
                                    : "vtkMultiThreader (SetNumberOfThreads)";
}

/** The thesis method at its best: cap lifted and, for SMP, the STDThread backend. */
void SetThesisThreading(vtkImageReslice* reslice, ResliceThreading mode, int threads)
{
  vtkMultiThreader::SetGlobalMaximumNumberOfThreads(0);
  const int n = ResolveThreads(threads);
  reslice->SetNumberOfThreads(n);
  const bool smp = mode == ResliceThreading::SMP && n > 1;
  reslice->SetEnableSMP(smp);
  if (smp)
  {
    vtkSMPTools::SetBackend("STDThread");
    vtkSMPTools::Initialize(n);
  }
  else
  {
    vtkSMPTools::SetBackend("Sequential");
  }
}

/** What pvpython / pvbatch / the GUI give a filter: Sequential SMP, multithreader capped at 1. */
void SetFilterThreading(const Options& o)
{
  if (o.LiftCapsForFilter)
  {
    vtkMultiThreader::SetGlobalMaximumNumberOfThreads(0);
    vtkSMPTools::SetBackend("STDThread");
    vtkSMPTools::Initialize(0);
  }
  else
  {
    vtkMultiThreader::SetGlobalMaximumNumberOfThreads(1);
    vtkSMPTools::SetBackend("Sequential");
  }
}

//==============================================================================
// The timed methods
//==============================================================================
/** The thesis method: vtkImageReslice (linear) + the thesis TPS, re-solved for every move. */
Stats TimeThesis(const Options& o, vtkImageData* image, const Lens& lens, int threads,
  ResliceThreading mode, const std::string& what, vtkSmartPointer<vtkImageData>* firstOutput)
{
  const vtkFisheyeSliceFrame frame = lens.Frame();
  vtkFisheyeLensLandmarks landmarks;
  vtkFisheyeThinPlateSplineMapping mapping;
  vtkNew<vtkImageReslice> reslice;
  reslice->SetInputData(image);
  reslice->SetInterpolationModeToLinear();
  SetThesisThreading(reslice, mode, threads);
  const int components = image->GetNumberOfScalarComponents();
  const int errorsBefore = Messages->Errors;
  bool failed = false;
  Stats s = RunMoves(o,
    [&](int k) -> double
    {
      if (failed)
      {
        return -1.0;
      }
      double c[3];
      lens.MoveCenterWorld(k, c);
      const Clock::time_point start = Clock::now();
      landmarks.Compute(frame, c[0], c[1], lens.Radius(), lens.InnerRadius());
      mapping.SetLandmarks(landmarks);
      // GetTransform() after every SetLandmarks(): the mapping may hand out a new (re-solved)
      // vtkThinPlateSplineTransform per lens change rather than update the same one.
      reslice->SetResliceTransform(mapping.GetTransform());
      reslice->Modified();
      reslice->Update();
      const double ms = MsSince(start);
      if (!CheckMoveOutput(reslice->GetOutput(), lens, components, what, k, firstOutput))
      {
        failed = true;
        return -1.0;
      }
      return ms;
    });
  if (Messages->Errors != errorsBefore)
  {
    Fail(what + ": VTK reported errors");
  }
  return s;
}

vtkSmartPointer<vtkFisheyeSliceFilter> NewLensFilter(const Lens& lens, int threads)
{
  auto filter = vtkSmartPointer<vtkFisheyeSliceFilter>::New();
  filter->SetSliceOrientationToXY();
  filter->SetSliceIndex(0);
  filter->SetOutputMode(vtkFisheyeSliceFilter::OUTPUT_SLICE);
  filter->SetInterpolation(vtkFisheyeSliceFilter::INTERPOLATION_LINEAR);
  // The thesis defaults for this slice (the filter's own defaults, set explicitly so that the
  // thesis method and the filter show the same lens).
  filter->SetRadius(lens.Radius());
  filter->SetInnerRadius(lens.InnerRadius());
  filter->SetLensEnabled(1);
  filter->SetNumberOfThreads(threads);
  return filter;
}

/** vtkFisheyeSliceFilter, Slice mode, thesis TPS lens: SetCenter + Update per move. */
Stats TimeFilter(const Options& o, vtkImageData* image, const Lens& lens, int threads,
  bool lensEnabled, const std::string& what, vtkSmartPointer<vtkImageData>* firstOutput,
  bool* shallow = nullptr)
{
  SetFilterThreading(o);
  vtkSmartPointer<vtkFisheyeSliceFilter> filter = NewLensFilter(lens, threads);
  filter->SetLensEnabled(lensEnabled ? 1 : 0);
  filter->SetInputData(image);
  const int components = image->GetNumberOfScalarComponents();
  const int errorsBefore = Messages->Errors;
  bool failed = false;
  Stats s = RunMoves(o,
    [&](int k) -> double
    {
      if (failed)
      {
        return -1.0;
      }
      double c[3];
      lens.MoveCenterWorld(k, c);
      const Clock::time_point start = Clock::now();
      filter->SetCenter(c[0], c[1], c[2]);
      filter->Update();
      const double ms = MsSince(start);
      if (!CheckMoveOutput(filter->GetOutput(), lens, components, what, k, firstOutput))
      {
        failed = true;
        return -1.0;
      }
      return ms;
    });
  if (shallow && !failed)
  {
    *shallow =
      filter->GetOutput()->GetPointData()->GetScalars() == image->GetPointData()->GetScalars();
  }
  if (Messages->Errors != errorsBefore)
  {
    Fail(what + ": VTK reported errors");
  }
  return s;
}

/** The floor: an identity vtkImageReslice (no transform), same threading as the thesis. */
Stats TimeIdentityReslice(const Options& o, vtkImageData* image, const Lens& lens, int threads,
  ResliceThreading mode, const std::string& what)
{
  vtkNew<vtkImageReslice> reslice;
  reslice->SetInputData(image);
  reslice->SetInterpolationModeToLinear();
  SetThesisThreading(reslice, mode, threads);
  const int components = image->GetNumberOfScalarComponents();
  const int errorsBefore = Messages->Errors;
  bool failed = false;
  Stats s = RunMoves(o,
    [&](int) -> double
    {
      if (failed)
      {
        return -1.0;
      }
      const Clock::time_point start = Clock::now();
      reslice->Modified();
      reslice->Update();
      const double ms = MsSince(start);
      if (!CheckSliceOutput(reslice->GetOutput(), lens.N, components, what))
      {
        failed = true;
        return -1.0;
      }
      return ms;
    });
  if (Messages->Errors != errorsBefore)
  {
    Fail(what + ": VTK reported errors");
  }
  return s;
}

/** The floor: memcpy of the slice's scalars into a buffer allocated beforehand. */
Stats TimeMemcpy(const Options& o, vtkImageData* image)
{
  vtkDataArray* s = image->GetPointData()->GetScalars();
  const std::size_t bytes = static_cast<std::size_t>(s->GetNumberOfValues()) * s->GetDataTypeSize();
  std::vector<unsigned char> dst(bytes, 1);
  const void* src = s->GetVoidPointer(0);
  volatile unsigned char sink = 0;
  Stats r = RunMoves(o,
    [&](int) -> double
    {
      const Clock::time_point start = Clock::now();
      std::memcpy(dst.data(), src, bytes);
      const double ms = MsSince(start);
      sink = sink + dst[bytes / 2];
      return ms;
    });
  (void)sink;
  return r;
}

/** The floor: vtkImageData::DeepCopy of the slice (allocation included). */
Stats TimeDeepCopy(const Options& o, vtkImageData* image, const Lens& lens, const std::string& what)
{
  const int components = image->GetNumberOfScalarComponents();
  bool failed = false;
  return RunMoves(o,
    [&](int) -> double
    {
      if (failed)
      {
        return -1.0;
      }
      const Clock::time_point start = Clock::now();
      vtkNew<vtkImageData> copy;
      copy->DeepCopy(image);
      const double ms = MsSince(start);
      if (!CheckSliceOutput(copy, lens.N, components, what))
      {
        failed = true;
        return -1.0;
      }
      return ms;
    });
}

//==============================================================================
// Accuracy and locality (coordinate ramp vs exact per-pixel TPS)
//==============================================================================
struct Accuracy
{
  std::string Where;
  double CenterI = 0, CenterJ = 0;
  std::int64_t Pixels = 0;
  std::int64_t Excluded = 0; // exact position outside the slice (clamped by the filter)
  double MaxError = NAN;
  double MeanError = NAN;
  int MaxI = -1, MaxJ = -1;
  // Locality (over the compared pixels).
  std::int64_t OutsideR = 0;
  std::int64_t MovedOutsideRExact = 0;
  std::int64_t MovedOutsideRFilter = 0;
  double MaxDispFarExact = 0; // at > 2R from the centre
  double MaxDispFarFilter = 0;
  std::int64_t Far = 0;    // pixels at > 2R from the centre
  double MaxDispExact = 0; // anywhere (sanity: the lens does something)
  double FilterMs = NAN;
  // The thesis method's own spline: max and mean |vtkThinPlateSplineTransform - Map| over the
  // compared pixels (the thesis' vtkImageReslice samples at the former).
  double ThesisMaxDeviation = NAN;
  double ThesisMeanDeviation = NAN;
  bool Ok = false;
};

/**
 * Runs the filter (all threads, linear) on the ramp with the lens at (ci, cj) (index units) and
 * compares its sampled positions with the exact TPS positions (Map per pixel). When `interior`
 * is given, it is filled with 1 where the exact position lies at least 1 px inside the slice.
 */
Accuracy MeasureAccuracy(const Options& o, vtkImageData* ramp, const Lens& lens, double ci,
  double cj, const std::string& where, std::vector<unsigned char>* interior)
{
  Accuracy acc;
  acc.Where = where;
  acc.CenterI = ci;
  acc.CenterJ = cj;
  const int n = lens.N;
  const std::string what = "accuracy " + std::to_string(n) + " " + where;

  SetFilterThreading(o);
  vtkSmartPointer<vtkFisheyeSliceFilter> filter = NewLensFilter(lens, 0);
  filter->SetInputData(ramp);
  const double cx = lens.Origin[0] + ci * lens.Spacing;
  const double cy = lens.Origin[1] + cj * lens.Spacing;
  filter->SetCenter(cx, cy, lens.Origin[2]);
  const int errorsBefore = Messages->Errors;
  const Clock::time_point start = Clock::now();
  filter->Update();
  acc.FilterMs = MsSince(start);
  if (Messages->Errors != errorsBefore)
  {
    Fail(what + ": VTK reported errors");
    return acc;
  }
  vtkImageData* out = filter->GetOutput();
  if (!CheckSliceOutput(out, n, 2, what))
  {
    return acc;
  }
  vtkDataArray* outArray = out->GetPointData()->GetScalars();
  vtkSmartPointer<vtkDoubleArray> positions = vtkDoubleArray::SafeDownCast(outArray);
  if (!positions)
  {
    // Not double any more: compare through a double copy.
    positions = vtkSmartPointer<vtkDoubleArray>::New();
    positions->DeepCopy(outArray);
  }
  const double* fp = positions->GetPointer(0);

  // The exact TPS of this lens (the same landmarks the filter uses by default).
  const vtkFisheyeSliceFrame frame = lens.Frame();
  vtkFisheyeLensLandmarks landmarks;
  landmarks.Compute(frame, cx, cy, lens.Radius(), lens.InnerRadius());
  vtkFisheyeThinPlateSplineMapping mapping;
  mapping.SetLandmarks(landmarks);

  // The thesis method's spline, as its vtkImageReslice evaluates it (solved once, read-only).
  vtkThinPlateSplineTransform* thesisTps = mapping.GetTransform();
  thesisTps->Update();

  if (interior)
  {
    interior->assign(static_cast<std::size_t>(n) * n, 0);
  }
  const int threads = HardwareThreads();
  struct Partial
  {
    std::int64_t Pixels = 0, Excluded = 0, OutsideR = 0, MovedExact = 0, MovedFilter = 0, Far = 0;
    double Max = -1, Sum = 0, FarExact = 0, FarFilter = 0, DispExact = 0, Thesis = 0, ThesisSum = 0;
    int MaxI = -1, MaxJ = -1;
  };
  std::vector<Partial> parts(threads);
  std::atomic<int> nextPart{ 0 };
  const double r = lens.RadiusPx;
  ParallelFor(n, threads,
    [&](std::int64_t j0, std::int64_t j1)
    {
      Partial& p = parts[nextPart++];
      for (std::int64_t j = j0; j < j1; ++j)
      {
        const double v = frame.IndexToV(static_cast<double>(j));
        for (int i = 0; i < n; ++i)
        {
          double t[2];
          mapping.Map(frame.IndexToU(i), v, t);
          const double ei = frame.UToIndex(t[0]);
          const double ej = frame.VToIndex(t[1]);
          if (!(ei >= 0.0 && ei <= n - 1 && ej >= 0.0 && ej <= n - 1))
          {
            ++p.Excluded;
            continue;
          }
          const std::int64_t id = j * n + i;
          if (interior && ei >= 1.0 && ei <= n - 2 && ej >= 1.0 && ej <= n - 2)
          {
            (*interior)[id] = 1;
          }
          const double fi = fp[2 * id];
          const double fj = fp[2 * id + 1];
          const double err = std::hypot(fi - ei, fj - ej);
          ++p.Pixels;
          p.Sum += err;
          if (!(err <= p.Max)) // NaN counts as the worst
          {
            p.Max = std::isnan(err) ? INFINITY : err;
            p.MaxI = i;
            p.MaxJ = static_cast<int>(j);
          }
          const double dc = std::hypot(i - ci, j - cj);
          const double dExact = std::hypot(ei - i, ej - static_cast<double>(j));
          const double dFilter = std::hypot(fi - i, fj - static_cast<double>(j));
          p.DispExact = std::max(p.DispExact, dExact);
          if (dc > r)
          {
            ++p.OutsideR;
            p.MovedExact += dExact > 0.05;
            p.MovedFilter += dFilter > 0.05;
          }
          {
            const double world[3] = { frame.IndexToU(i), v, 0.0 };
            double tw[3];
            thesisTps->InternalTransformPoint(world, tw);
            const double dev = std::hypot(frame.UToIndex(tw[0]) - ei, frame.VToIndex(tw[1]) - ej);
            p.Thesis = std::max(p.Thesis, dev);
            p.ThesisSum += dev;
          }
          if (dc > 2.0 * r)
          {
            ++p.Far;
            p.FarExact = std::max(p.FarExact, dExact);
            p.FarFilter = std::max(p.FarFilter, dFilter);
          }
        }
      }
    });
  double sum = 0, thesisMax = 0, thesisSum = 0;
  acc.MaxError = -1;
  for (const Partial& p : parts)
  {
    acc.Pixels += p.Pixels;
    acc.Excluded += p.Excluded;
    acc.OutsideR += p.OutsideR;
    acc.MovedOutsideRExact += p.MovedExact;
    acc.MovedOutsideRFilter += p.MovedFilter;
    acc.MaxDispFarExact = std::max(acc.MaxDispFarExact, p.FarExact);
    acc.MaxDispFarFilter = std::max(acc.MaxDispFarFilter, p.FarFilter);
    acc.MaxDispExact = std::max(acc.MaxDispExact, p.DispExact);
    acc.Far += p.Far;
    thesisMax = std::max(thesisMax, p.Thesis);
    thesisSum += p.ThesisSum;
    sum += p.Sum;
    if (p.Max > acc.MaxError)
    {
      acc.MaxError = p.Max;
      acc.MaxI = p.MaxI;
      acc.MaxJ = p.MaxJ;
    }
  }
  acc.MeanError = acc.Pixels ? sum / acc.Pixels : NAN;
  acc.Ok = true;
  acc.ThesisMaxDeviation = thesisMax;
  acc.ThesisMeanDeviation = acc.Pixels ? thesisSum / acc.Pixels : NAN;
  // Sanity only (the 0.05 px target is reported, not asserted): the filter's positions follow
  // the TPS on average, and the lens does something.
  if (acc.Pixels == 0 || !std::isfinite(acc.MaxError) || !(acc.MeanError <= 0.5))
  {
    Fail(what + ": filter positions do not follow the exact TPS (mean error " +
      std::to_string(acc.MeanError) + " px, max " + std::to_string(acc.MaxError) + " px)");
  }
  if (!(acc.MaxDispExact > 1.0))
  {
    Fail(what + ": the exact TPS lens moves no pixel by more than 1 px");
  }
  return acc;
}

struct PixelDifference
{
  std::int64_t Pixels = 0;
  double Max = NAN;
  double Mean = NAN;
  double RangeMin = NAN, RangeMax = NAN;
};

PixelDifference ComparePixels(
  vtkImageData* a, vtkImageData* b, const std::vector<unsigned char>& interior)
{
  PixelDifference d;
  vtkDataArray* x = a ? a->GetPointData()->GetScalars() : nullptr;
  vtkDataArray* y = b ? b->GetPointData()->GetScalars() : nullptr;
  if (!x || !y || x->GetNumberOfTuples() != y->GetNumberOfTuples() ||
    static_cast<std::size_t>(x->GetNumberOfTuples()) != interior.size())
  {
    Fail("filter vs thesis comparison: outputs missing or of different sizes");
    return d;
  }
  double m = 0, s = 0, lo = INFINITY, hi = -INFINITY;
  for (vtkIdType t = 0; t < x->GetNumberOfTuples(); ++t)
  {
    const double u = x->GetComponent(t, 0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    if (!interior[t])
    {
      continue;
    }
    const double diff = std::abs(u - y->GetComponent(t, 0));
    m = std::max(m, diff);
    s += diff;
    ++d.Pixels;
  }
  d.Max = m;
  d.Mean = d.Pixels ? s / d.Pixels : NAN;
  d.RangeMin = lo;
  d.RangeMax = hi;
  return d;
}

//==============================================================================
// Memory: Slice mode on a generated volume
//==============================================================================
struct MemoryRow
{
  std::string Orientation;
  double SliceBytes = 0;
  int Moves = 0;
  double MedianMs = NAN;
  double PeakMiB = NAN;  // VmHWM during the run
  double DeltaMiB = NAN; // over the RSS right before the run (volume resident)
  bool HwmWasReset = false;
};

struct MemoryResult
{
  bool Ran = false;
  int Size[3] = { 0, 0, 0 };
  double VolumeBytes = 0;
  double RssBeforeMiB = NAN;
  double RssAfterVolumeMiB = NAN;
  double FillMs = NAN;
  bool HwmResettable = false;
  std::vector<MemoryRow> Rows;
};

MemoryResult RunMemoryCheck(const Options& o)
{
  MemoryResult m;
  m.Ran = true;
  std::copy(o.MemorySize, o.MemorySize + 3, m.Size);
  const int nx = o.MemorySize[0], ny = o.MemorySize[1], nz = o.MemorySize[2];
  const std::int64_t voxels = static_cast<std::int64_t>(nx) * ny * nz;
  m.VolumeBytes = 2.0 * voxels;
  // Warm-up on a small slice first, so that code pages and one-time allocations of the
  // pipeline and the filter are not counted as the filter's memory.
  {
    vtkSmartPointer<vtkImageData> small = MakeCTSlice(64, o.Spacing, VTK_UNSIGNED_SHORT);
    SetFilterThreading(o);
    vtkNew<vtkFisheyeSliceFilter> warm;
    warm->SetInputData(small);
    warm->SetNumberOfThreads(0);
    warm->Update();
  }
  m.HwmResettable = ResetPeakRss();
  m.RssBeforeMiB = ProcStatusKiB("VmRSS") / 1024.0;

  const Clock::time_point start = Clock::now();
  vtkNew<vtkImageData> volume;
  volume->SetExtent(0, nx - 1, 0, ny - 1, 0, nz - 1);
  volume->SetSpacing(o.Spacing, o.Spacing, o.Spacing);
  volume->SetOrigin(-100.0, 50.0, 25.0);
  {
    vtkNew<vtkUnsignedShortArray> voxelsArray;
    voxelsArray->SetName("CT");
    voxelsArray->SetNumberOfTuples(voxels);
    std::uint16_t* v = voxelsArray->GetPointer(0);
    // One CT-like base slice, shifted cyclically along x by 3 px per z (cheap and deterministic).
    std::vector<std::uint16_t> base(static_cast<std::size_t>(nx) * ny);
    ParallelFor(ny, HardwareThreads(),
      [&](std::int64_t j0, std::int64_t j1)
      {
        for (std::int64_t j = j0; j < j1; ++j)
        {
          for (int i = 0; i < nx; ++i)
          {
            base[j * nx + i] =
              static_cast<std::uint16_t>(std::lround(CTPattern(i, static_cast<double>(j))));
          }
        }
      });
    ParallelFor(nz, HardwareThreads(),
      [&](std::int64_t z0, std::int64_t z1)
      {
        for (std::int64_t z = z0; z < z1; ++z)
        {
          const int shift = static_cast<int>((3 * z) % nx);
          for (int j = 0; j < ny; ++j)
          {
            std::uint16_t* row = v + (z * ny + j) * nx;
            const std::uint16_t* src = base.data() + static_cast<std::size_t>(j) * nx;
            std::memcpy(row, src + shift, sizeof(std::uint16_t) * (nx - shift));
            std::memcpy(row + (nx - shift), src, sizeof(std::uint16_t) * shift);
          }
        }
      });
    volume->GetPointData()->SetScalars(voxelsArray);
  }
  m.FillMs = MsSince(start);
  m.RssAfterVolumeMiB = ProcStatusKiB("VmRSS") / 1024.0;

  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(volume);

  struct Case
  {
    const char* Name;
    int Orientation;
    int U, V; // slice size
  };
  const Case cases[] = { { "XY", vtkFisheyeSliceFilter::SLICE_XY, nx, ny },
    { "XZ", vtkFisheyeSliceFilter::SLICE_XZ, nx, nz } };
  for (const Case& c : cases)
  {
    MemoryRow row;
    row.Orientation = c.Name;
    row.SliceBytes = 2.0 * c.U * c.V;
    row.HwmWasReset = ResetPeakRss();
    const double rssBefore = ProcStatusKiB("VmRSS") / 1024.0;
    {
      SetFilterThreading(o);
      vtkNew<vtkFisheyeSliceFilter> filter;
      filter->SetInputConnection(producer->GetOutputPort());
      filter->SetOutputMode(vtkFisheyeSliceFilter::OUTPUT_SLICE);
      filter->SetSliceOrientation(c.Orientation);
      filter->SetNumberOfThreads(0);
      const int errorsBefore = Messages->Errors;
      std::vector<double> samples;
      const int moves = std::max(3, std::min(o.Moves, 5));
      for (int k = 0; k <= moves; ++k)
      {
        // Default lens (R = min(80 px, 0.4 L)), centre dragged from the slice centre.
        double di, dj;
        Lens::MoveOffset(k, di, dj);
        double center[3];
        double* b = volume->GetBounds();
        for (int a = 0; a < 3; ++a)
        {
          center[a] = 0.5 * (b[2 * a] + b[2 * a + 1]);
        }
        int uAxis, vAxis, nAxis;
        vtkFisheyeSliceFrame::GetAxes(c.Orientation, uAxis, vAxis, nAxis);
        center[uAxis] += di * o.Spacing;
        center[vAxis] += dj * o.Spacing;
        const Clock::time_point t0 = Clock::now();
        filter->SetCenter(center);
        filter->Update();
        if (k > 0)
        {
          samples.push_back(MsSince(t0));
        }
        vtkImageData* out = filter->GetOutput();
        int dims[3];
        out->GetDimensions(dims);
        const int expected[3] = { c.Orientation == vtkFisheyeSliceFilter::SLICE_XY ? nx : nx,
          c.Orientation == vtkFisheyeSliceFilter::SLICE_XY ? ny : 1,
          c.Orientation == vtkFisheyeSliceFilter::SLICE_XY ? 1 : nz };
        if (dims[0] != expected[0] || dims[1] != expected[1] || dims[2] != expected[2] ||
          !out->GetPointData()->GetScalars() ||
          out->GetPointData()->GetScalars()->GetNumberOfTuples() !=
            static_cast<vtkIdType>(c.U) * c.V)
        {
          Fail(std::string("memory check ") + c.Name + ": wrong or empty output");
          break;
        }
      }
      if (Messages->Errors != errorsBefore)
      {
        Fail(std::string("memory check ") + c.Name + ": VTK reported errors");
      }
      const Stats s = Summarize(samples, false);
      row.Moves = s.N;
      row.MedianMs = s.Median;
      row.PeakMiB = ProcStatusKiB("VmHWM") / 1024.0;
    }
    row.DeltaMiB = row.PeakMiB - (row.HwmWasReset ? rssBefore : m.RssAfterVolumeMiB);
    m.Rows.push_back(row);
  }
  return m;
}

//==============================================================================
// Reporting
//==============================================================================
struct CellKey
{
  std::string Type;
  int Size;
  int Threads;
  bool operator<(const CellKey& o) const
  {
    return std::tie(Type, Size, Threads) < std::tie(o.Type, o.Size, o.Threads);
  }
};

struct Cell
{
  Stats Thesis, Filter, Identity, Memcpy, DeepCopy, Disabled;
  bool Shallow = false;
};

std::string StatsColumns(const Stats& s)
{
  if (!s.Ran)
  {
    return Pad("-", 4) + Pad("-", 11) + Pad("-", 10) + Pad("-", 10);
  }
  return Pad(std::to_string(s.N) + (s.FirstUpdateOnly ? "*" : ""), 4) + Pad(Ms(s.Median), 11) +
    Pad(Ms(s.Min), 10) + Pad(Ms(s.Max), 10);
}

std::string SizeLabel(int n)
{
  return std::to_string(n) + "x" + std::to_string(n);
}

//==============================================================================
// Radial profiles (issue 11): a lens move against the copy of the slice
//==============================================================================
/**
 * An n x n x 3 volume of XY slices (slice z: the CT-like pattern shifted by 37 z px along x);
 * the radial benchmark's lens works on slice 1, read in place, as a slice of a volume is in
 * ParaView.
 */
vtkSmartPointer<vtkImageData> MakeCTVolume(int n, double spacing, int vtkType)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(0, n - 1, 0, n - 1, 0, 2);
  double origin[3];
  SliceOrigin(spacing, origin);
  image->SetOrigin(origin);
  image->SetSpacing(spacing, spacing, spacing);
  image->AllocateScalars(vtkType, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  scalars->SetName("CT");
  void* ptr = scalars->GetVoidPointer(0);
  ParallelFor(3 * static_cast<std::int64_t>(n), HardwareThreads(),
    [&](std::int64_t r0, std::int64_t r1)
    {
      for (std::int64_t r = r0; r < r1; ++r)
      {
        const std::int64_t z = r / n;
        const std::int64_t j = r % n;
        for (int i = 0; i < n; ++i)
        {
          const double v = CTPattern(static_cast<double>(i + 37 * z), static_cast<double>(j));
          const std::int64_t id = r * n + i;
          if (vtkType == VTK_FLOAT)
          {
            static_cast<float*>(ptr)[id] = static_cast<float>(v);
          }
          else
          {
            static_cast<std::uint16_t*>(ptr)[id] = static_cast<std::uint16_t>(std::lround(v));
          }
        }
      }
    });
  return image;
}

/** Median, quartiles and extremes of a column's samples (ms). */
struct Spread
{
  int N = 0;
  double Median = NAN, Q1 = NAN, Q3 = NAN, Min = NAN, Max = NAN;
};

Spread Describe(std::vector<double> s)
{
  Spread d;
  d.N = static_cast<int>(s.size());
  if (s.empty())
  {
    return d;
  }
  std::sort(s.begin(), s.end());
  // Linear interpolation between order statistics (as numpy's default percentile).
  const auto quantile = [&](double q)
  {
    const double x = q * (s.size() - 1);
    const std::size_t i = static_cast<std::size_t>(x);
    const double f = x - i;
    return i + 1 < s.size() ? s[i] + f * (s[i + 1] - s[i]) : s[i];
  };
  d.Median = quantile(0.5);
  d.Q1 = quantile(0.25);
  d.Q3 = quantile(0.75);
  d.Min = s.front();
  d.Max = s.back();
  return d;
}

/** "median (q1-q3)" in ms. */
std::string SpreadText(const Spread& s)
{
  if (s.N == 0)
  {
    return "-";
  }
  return Ms(s.Median) + " (" + Ms(s.Q1) + "-" + Ms(s.Q3) + ")";
}

/** One timed column of the radial benchmark: Step(k) performs step k, returns ms (< 0: failed). */
struct TimedColumn
{
  std::string Key;
  std::function<double(int)> Step;
  std::vector<double> Samples;
  int Next = 0;
  bool Failed = false;
};

/**
 * All columns' steps in `rounds` interleaved rounds: per round and column one untimed warm-up
 * step, then the column's share of `moves` timed steps; a column's step index runs on across
 * rounds (the lens keeps being dragged). A change of the machine's load during the run then
 * weighs on every column alike.
 */
void RunInterleaved(std::vector<TimedColumn>& columns, int moves, int rounds)
{
  rounds = std::max(1, std::min(rounds, moves));
  for (int r = 0; r < rounds; ++r)
  {
    const int share = moves / rounds + (r < moves % rounds ? 1 : 0);
    for (TimedColumn& c : columns)
    {
      for (int j = 0; j <= share && !c.Failed; ++j)
      {
        const double ms = c.Step(c.Next++);
        if (ms < 0.0)
        {
          c.Failed = true;
        }
        else if (j > 0)
        {
          c.Samples.push_back(ms);
        }
      }
    }
  }
}

/** The radial benchmark's lens filter: Slice mode, XY slice 1 of the volume, linear. */
vtkSmartPointer<vtkFisheyeSliceFilter> NewVolumeLensFilter(vtkImageData* volume, int profile,
  double magnification, double radius, double innerRadius, int threads)
{
  auto filter = vtkSmartPointer<vtkFisheyeSliceFilter>::New();
  filter->SetInputData(volume);
  filter->SetSliceOrientationToXY();
  filter->SetSliceIndex(1);
  filter->SetOutputMode(vtkFisheyeSliceFilter::OUTPUT_SLICE);
  filter->SetInterpolation(vtkFisheyeSliceFilter::INTERPOLATION_LINEAR);
  filter->SetRadius(radius);
  filter->SetInnerRadius(innerRadius);
  filter->SetProfile(profile);
  filter->SetMagnification(magnification);
  filter->SetLensEnabled(1);
  filter->SetNumberOfThreads(threads);
  return filter;
}

/** FNV-1a, 64 bits. */
std::uint64_t Fnv1a(const void* data, std::size_t bytes, std::uint64_t h = 0xcbf29ce484222325ull)
{
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i)
  {
    h = (h ^ p[i]) * 0x100000001b3ull;
  }
  return h;
}

std::string Hex(std::uint64_t h)
{
  char buf[24];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

/** What one radial lens output holds (for the before/after comparison of outputs). */
struct RadialOutputCheck
{
  std::string Profile;
  std::string Type;
  int N = 0;
  std::uint64_t Hash = 0; // FNV-1a of the scalars' bytes, then of the cached range and finite range
  double Range[2] = { NAN, NAN };
  std::int64_t OutsidePixels = 0;    // pixels at r >= R (+ a hair)
  std::int64_t OutsideDifferent = 0; // of those, bits differing from the input slice (must be 0)
  std::int64_t InsideChanged = 0;    // pixels at r < R whose value differs from the input's
};

/** A radial lens output at lens position `move` against its input slice. */
RadialOutputCheck CheckRadialOutput(vtkFisheyeSliceFilter* filter, vtkImageData* volume,
  const Lens& lens, int move, const std::string& profile, const std::string& type)
{
  RadialOutputCheck r;
  r.Profile = profile;
  r.Type = type;
  r.N = lens.N;
  double c[3];
  lens.MoveCenterWorld(move, c);
  c[2] = lens.Origin[2] + lens.Spacing;
  filter->SetCenter(c);
  filter->Update();
  vtkImageData* out = filter->GetOutput();
  const std::string what = "radial output check " + profile + " " + type + " " + SizeLabel(lens.N);
  if (!CheckSliceOutput(out, lens.N, 1, what))
  {
    return r;
  }
  vtkDataArray* o = out->GetPointData()->GetScalars();
  vtkDataArray* in = volume->GetPointData()->GetScalars();
  const int bytes = o->GetDataTypeSize();
  const std::size_t pixels = static_cast<std::size_t>(lens.N) * lens.N;
  const unsigned char* op = static_cast<const unsigned char*>(o->GetVoidPointer(0));
  const unsigned char* ip = static_cast<const unsigned char*>(in->GetVoidPointer(0)) + pixels * bytes;
  r.Hash = Fnv1a(op, pixels * bytes);
  // The range caches the filter stored (GetRange() reads them without a pass when present).
  double finite[2];
  o->GetRange(r.Range, 0);
  o->GetFiniteRange(finite, 0);
  r.Hash = Fnv1a(r.Range, sizeof(r.Range), r.Hash);
  r.Hash = Fnv1a(finite, sizeof(finite), r.Hash);
  const double radius = lens.Radius();
  const double hair = 1e-9 * radius;
  for (int j = 0; j < lens.N; ++j)
  {
    const double dv = lens.Origin[1] + j * lens.Spacing - c[1];
    for (int i = 0; i < lens.N; ++i)
    {
      const double du = lens.Origin[0] + i * lens.Spacing - c[0];
      const std::size_t id = static_cast<std::size_t>(j) * lens.N + i;
      const bool same = std::memcmp(op + id * bytes, ip + id * bytes, bytes) == 0;
      if (std::sqrt(du * du + dv * dv) >= radius + hair)
      {
        ++r.OutsidePixels;
        r.OutsideDifferent += same ? 0 : 1;
      }
      else
      {
        r.InsideChanged += same ? 0 : 1;
      }
    }
  }
  // The thesis spline moves pixels far outside R (its known flaw): counted, not a failure.
  if (r.OutsideDifferent != 0 && profile != "Thesis TPS")
  {
    Fail(what + ": " + std::to_string(r.OutsideDifferent) +
      " pixels at or beyond Radius differ from the input");
  }
  if (r.InsideChanged == 0 && lens.N >= 64)
  {
    Fail(what + ": the lens changed no pixel inside Radius");
  }
  return r;
}

/** One (type, size, threads) cell of the radial benchmark. */
struct RadialCell
{
  std::string Type;
  int N = 0;
  int Threads = 0;
  Spread Memcpy, MemcpyThreads, ExtractVOI, DeepCopy, CopyPath, Thesis;
  std::map<int, Spread> Move; // per profile
  std::map<int, Spread> Area; // per profile: the span work alone
  std::map<int, double> DiscPixels; // per profile: mean pixels resampled per move
};

/**
 * The lens-area work alone, as the filter does it per lens move, with its own classes: the
 * profile set up for the new centre, the displacement grid "built" (nothing for a radial
 * profile), and for each row of the lens' bounding rows its span's positions computed and
 * resampled (vtkFisheyeDisplacementGrid::ComputeSpan + vtkFisheyeSliceResampler::ResampleSpan),
 * on the filter's thread pool with the filter's row blocks. Not done: the copy of the rest of
 * the row, the range caches, the pipeline.
 */
struct AreaWork
{
  vtkFisheyeSliceFrame Frame;
  std::unique_ptr<vtkFisheyeLensProfile> Profile;
  vtkFisheyeDisplacementGrid Grid;
  vtkFisheyeSliceResampler Resampler;
  vtkSmartPointer<vtkDataArray> Output;
  vtkFisheyeLensProfile::Lens Parameters;
  int Threads = 0;
  std::atomic<long long> Pixels{ 0 };
  long long Moves = 0;
  long long TotalPixels = 0;

  bool Setup(vtkImageData* volume, int profile, double magnification, const Lens& lens, int threads)
  {
    this->Frame = vtkFisheyeSliceFrame(vtkFisheyeSliceFrame::XY, volume->GetExtent(),
      volume->GetOrigin(), volume->GetSpacing());
    this->Profile = vtkFisheyeLensProfile::New(profile);
    this->Threads = threads;
    vtkDataArray* in = volume->GetPointData()->GetScalars();
    this->Output = vtkSmartPointer<vtkDataArray>::Take(in->NewInstance());
    this->Output->SetNumberOfTuples(static_cast<vtkIdType>(lens.N) * lens.N);
    std::memset(this->Output->GetVoidPointer(0), 0,
      static_cast<std::size_t>(lens.N) * lens.N * in->GetDataTypeSize());
    vtkFisheyeSliceResampler::Slice inSlice, outSlice;
    inSlice.Offset = static_cast<vtkIdType>(lens.N) * lens.N; // slice z = 1
    inSlice.StrideU = outSlice.StrideU = 1;
    inSlice.StrideV = outSlice.StrideV = lens.N;
    inSlice.NumberOfU = inSlice.NumberOfV = outSlice.NumberOfU = outSlice.NumberOfV = lens.N;
    this->Parameters.Radius = lens.Radius();
    this->Parameters.InnerRadius = lens.InnerRadius();
    this->Parameters.Magnification = magnification;
    return this->Profile &&
      this->Resampler.Prepare(in, inSlice, vtkFisheyeSliceResampler::LINEAR, this->Output, outSlice);
  }

  /** One lens move's span work with the centre at world (cu, cv); false on failure. */
  bool Move(double cu, double cv)
  {
    this->Parameters.CenterU = cu;
    this->Parameters.CenterV = cv;
    std::string why;
    if (!this->Profile->SetLens(this->Frame, this->Parameters, why))
    {
      Fail("lens-area work: " + why);
      return false;
    }
    this->Grid.Build(*this->Profile, this->Threads);
    const int nu = this->Frame.GetNumberOfU();
    const int nv = this->Frame.GetNumberOfV();
    const double cj = this->Frame.VToIndex(cv) - this->Frame.GetLocalExtent()[2];
    const double rj = this->Parameters.Radius / this->Frame.GetSpacingV();
    const vtkIdType j0 = std::max<vtkIdType>(0, static_cast<vtkIdType>(std::floor(cj - rj)) - 1);
    const vtkIdType j1 = std::min<vtkIdType>(nv, static_cast<vtkIdType>(std::ceil(cj + rj)) + 2);
    this->Pixels = 0;
    vtkFisheyeParallel::For(j0, std::max(j0, j1), this->Threads, std::max(1, 8192 / std::max(1, nu)),
      [&](vtkIdType begin, vtkIdType end)
      {
        std::vector<float> positions(2 * static_cast<std::size_t>(nu));
        long long pixels = 0;
        for (vtkIdType j = begin; j < end; ++j)
        {
          int first, last;
          this->Grid.ComputeSpan(static_cast<int>(j), positions.data(), first, last);
          this->Resampler.ResampleSpan(static_cast<int>(j), first, last, positions.data());
          pixels += std::max(0, last - first);
        }
        this->Pixels += pixels;
      });
    this->TotalPixels += this->Pixels;
    ++this->Moves;
    return true;
  }
};

/** memcpy of the slice's bytes into `dst`, rows split in blocks on the filter's thread pool. */
void ParallelMemcpy(void* dst, const void* src, int rows, std::size_t rowBytes, int nu, int threads)
{
  vtkFisheyeParallel::For(0, rows, threads, std::max(1, 8192 / std::max(1, nu)),
    [&](vtkIdType begin, vtkIdType end)
    {
      std::memcpy(static_cast<char*>(dst) + begin * rowBytes,
        static_cast<const char*>(src) + begin * rowBytes, (end - begin) * rowBytes);
    });
}

struct RadialResult
{
  bool Ran = false;
  std::vector<RadialCell> Cells;
  std::vector<RadialOutputCheck> Outputs;
};

RadialResult RunRadial(const Options& o, const std::function<void(const std::string&)>& progress)
{
  RadialResult result;
  result.Ran = true;
  SetFilterThreading(o);
  const char* typeNames[2] = { "float32", "uint16" };
  const int types[2] = { VTK_FLOAT, VTK_UNSIGNED_SHORT };
  for (int t = 0; t < 2; ++t)
  {
    for (int n : o.RadialSizes)
    {
      const Lens lens(n, o.Spacing);
      vtkSmartPointer<vtkImageData> volume = MakeCTVolume(n, o.Spacing, types[t]);
      vtkDataArray* scalars = volume->GetPointData()->GetScalars();
      const std::size_t sliceBytes = static_cast<std::size_t>(n) * n * scalars->GetDataTypeSize();
      const void* slice1 = static_cast<const char*>(scalars->GetVoidPointer(0)) + sliceBytes;
      // The slice as its own image, for vtkImageData::DeepCopy.
      vtkSmartPointer<vtkImageData> sliceImage;
      {
        vtkNew<vtkExtractVOI> voi;
        voi->SetInputData(volume);
        voi->SetVOI(0, n - 1, 0, n - 1, 1, 1);
        voi->Update();
        sliceImage = vtkSmartPointer<vtkImageData>::New();
        sliceImage->DeepCopy(voi->GetOutput());
      }
      const double zSlice = lens.Origin[2] + lens.Spacing;
      for (int threads : o.Threads)
      {
        const std::string label =
          std::string(typeNames[t]) + " " + SizeLabel(n) + " threads " + ThreadLabel(threads);
        progress("radial profiles " + label);
        RadialCell cell;
        cell.Type = typeNames[t];
        cell.N = n;
        cell.Threads = threads;
        std::vector<TimedColumn> columns;
        const int errorsBefore = Messages->Errors;

        // The copies of the slice.
        std::vector<unsigned char> dst1(sliceBytes, 1), dstT(sliceBytes, 1);
        volatile unsigned char sink = 0;
        columns.push_back({ "memcpy",
          [&](int) -> double
          {
            const Clock::time_point start = Clock::now();
            std::memcpy(dst1.data(), slice1, sliceBytes);
            const double ms = MsSince(start);
            sink = sink + dst1[sliceBytes / 2];
            return ms;
          } });
        columns.push_back({ "memcpyT",
          [&](int) -> double
          {
            const Clock::time_point start = Clock::now();
            ParallelMemcpy(dstT.data(), slice1, n, sliceBytes / n, n, threads);
            const double ms = MsSince(start);
            sink = sink + dstT[sliceBytes / 2];
            return ms;
          } });
        vtkNew<vtkExtractVOI> voi;
        voi->SetInputData(volume);
        voi->SetVOI(0, n - 1, 0, n - 1, 1, 1);
        columns.push_back({ "ExtractVOI",
          [&](int) -> double
          {
            const Clock::time_point start = Clock::now();
            voi->Modified();
            voi->Update();
            const double ms = MsSince(start);
            vtkImageData* out = voi->GetOutput();
            if (!CheckSliceOutput(out, n, 1, "ExtractVOI " + label) ||
              out->GetPointData()->GetScalars()->GetVoidPointer(0) == scalars->GetVoidPointer(0))
            {
              Fail("ExtractVOI " + label + ": no copy");
              return -1.0;
            }
            return ms;
          } });
        columns.push_back({ "DeepCopy",
          [&](int) -> double
          {
            const Clock::time_point start = Clock::now();
            vtkNew<vtkImageData> copy;
            copy->DeepCopy(sliceImage);
            const double ms = MsSince(start);
            return CheckSliceOutput(copy, n, 1, "DeepCopy " + label) ? ms : -1.0;
          } });

        // The filter: a lens with no pixel inside (R = 0.5 px with the centre between pixels:
        // the rows are copied, the range caches gathered, nothing resampled), the thesis TPS and
        // the radial profiles. Each column keeps its own filter (and its two output arrays).
        std::vector<std::pair<std::string, vtkSmartPointer<vtkFisheyeSliceFilter>>> filters;
        filters.emplace_back("copy path",
          NewVolumeLensFilter(volume, vtkFisheyeLensConstants::PROFILE_LINEAR, o.Magnification,
            0.5 * lens.Spacing, 0.25 * lens.Spacing, threads));
        filters.emplace_back("Thesis TPS",
          NewVolumeLensFilter(volume, vtkFisheyeLensConstants::PROFILE_THESIS_TPS, o.Magnification,
            lens.Radius(), lens.InnerRadius(), threads));
        for (int p : o.Profiles)
        {
          filters.emplace_back(vtkFisheyeLensConstants::GetProfileName(p),
            NewVolumeLensFilter(
              volume, p, o.Magnification, lens.Radius(), lens.InnerRadius(), threads));
        }
        for (auto& f : filters)
        {
          vtkFisheyeSliceFilter* filter = f.second;
          const std::string what = f.first + " " + label;
          columns.push_back({ f.first,
            [&lens, filter, what, zSlice, n](int k) -> double
            {
              double c[3];
              lens.MoveCenterWorld(k, c);
              c[2] = zSlice;
              const Clock::time_point start = Clock::now();
              filter->SetCenter(c);
              filter->Update();
              const double ms = MsSince(start);
              return CheckSliceOutput(filter->GetOutput(), n, 1, what) ? ms : -1.0;
            } });
        }
        // The lens-area work alone, per radial profile.
        std::vector<std::unique_ptr<AreaWork>> areas;
        for (int p : o.Profiles)
        {
          areas.emplace_back(new AreaWork);
          AreaWork* area = areas.back().get();
          if (!area->Setup(volume, p, o.Magnification, lens, threads))
          {
            Fail("lens-area work set-up " + label);
            continue;
          }
          columns.push_back({ std::string("area ") + vtkFisheyeLensConstants::GetProfileName(p),
            [&lens, area](int k) -> double
            {
              double c[3];
              lens.MoveCenterWorld(k, c);
              const Clock::time_point start = Clock::now();
              const bool ok = area->Move(c[0], c[1]);
              const double ms = MsSince(start);
              return ok ? ms : -1.0;
            } });
        }

        RunInterleaved(columns, o.RadialMoves, o.Rounds);
        (void)sink;
        for (const TimedColumn& c : columns)
        {
          if (c.Failed || c.Samples.empty())
          {
            Fail("radial " + c.Key + " " + label + ": no timing");
          }
        }
        if (Messages->Errors != errorsBefore)
        {
          Fail("radial " + label + ": VTK reported errors");
        }
        const auto spreadOf = [&](const std::string& key)
        {
          for (const TimedColumn& c : columns)
          {
            if (c.Key == key)
            {
              return Describe(c.Samples);
            }
          }
          return Spread();
        };
        cell.Memcpy = spreadOf("memcpy");
        cell.MemcpyThreads = spreadOf("memcpyT");
        cell.ExtractVOI = spreadOf("ExtractVOI");
        cell.DeepCopy = spreadOf("DeepCopy");
        cell.CopyPath = spreadOf("copy path");
        cell.Thesis = spreadOf("Thesis TPS");
        for (std::size_t a = 0; a < o.Profiles.size(); ++a)
        {
          const int p = o.Profiles[a];
          const std::string name = vtkFisheyeLensConstants::GetProfileName(p);
          cell.Move[p] = spreadOf(name);
          cell.Area[p] = spreadOf("area " + name);
          cell.DiscPixels[p] = areas[a]->Moves
            ? static_cast<double>(areas[a]->TotalPixels) / areas[a]->Moves
            : NAN;
        }
        result.Cells.push_back(cell);

        // The outputs at one lens position (untimed): every pixel at or beyond R bit for bit the
        // input's; a hash to compare builds (before / after a change of the filter).
        if (threads == o.Threads.front())
        {
          for (auto& f : filters)
          {
            if (f.first != "copy path")
            {
              result.Outputs.push_back(
                CheckRadialOutput(f.second, volume, lens, 7, f.first, typeNames[t]));
            }
          }
        }
      }
    }
  }
  return result;
}

void ReportRadial(const Options& o, const RadialResult& r, std::ostream& os)
{
  os << "Radial profiles (issue 11): a lens move against the copy of the slice\n"
        "  input: n x n x 3 volume (float32 or uint16, CT-like pattern, spacing "
     << o.Spacing
     << "), the lens on XY slice 1 (read in place); Slice mode, linear, R = min(80 px, 0.4 L),"
        " Ri = 7/8 R, Magnification "
     << o.Magnification
     << ";\n"
        "  ms per move: median (q1-q3) of "
     << o.RadialMoves << " moves in " << o.Rounds
     << " interleaved rounds (each round: every column in turn, one untimed warm-up step "
        "each);\n"
        "  the lens is dragged by (3, 2) px per move (triangle wave up to (30, 20) px), "
        "SetCenter + Update, the filter's threading as in pvpython (its own thread pool);\n"
        "  copies of the slice: memcpy = std::memcpy of the slice's bytes into a buffer allocated"
        " once (1 thread); memcpy T = the same split in row blocks on the filter's thread pool\n"
        "  (the filter's threads); ExtractVOI = vtkExtractVOI of slice 1 (a new output each "
        "time); DeepCopy = vtkImageData::DeepCopy of the slice as its own image (allocates);\n"
        "  copy path = the filter with a lens that covers no pixel (R = 0.5 px, centre between "
        "pixels): its copy of the slice, range caches and pipeline, no resampling.\n\n";

  const auto cellKey = [](const RadialCell& c)
  { return Pad(c.Type, 8, true) + Pad(SizeLabel(c.N), 10, true) + Pad(ThreadLabel(c.Threads), 7, true); };
  {
    const std::string head = Pad("type", 8, true) + Pad("size", 10, true) + Pad("thr", 7, true) +
      "|" + Pad("memcpy", 22) + Pad("memcpy T", 22) + Pad("ExtractVOI", 24) + Pad("DeepCopy", 24) +
      Pad("copy path", 22) + Pad("Thesis TPS", 26);
    os << "Copies of the slice and the filter's fixed costs (ms per move)\n";
    os << head << "\n" << std::string(head.size(), '-') << "\n";
    for (const RadialCell& c : r.Cells)
    {
      os << cellKey(c) << "|" << Pad(SpreadText(c.Memcpy), 22) << Pad(SpreadText(c.MemcpyThreads), 22)
         << Pad(SpreadText(c.ExtractVOI), 24) << Pad(SpreadText(c.DeepCopy), 24)
         << Pad(SpreadText(c.CopyPath), 22) << Pad(SpreadText(c.Thesis), 26) << "\n";
    }
    os << "\n";
  }
  {
    os << "Radial lens moves: ms per move and ratios of the medians. copy = the faster of memcpy "
          "and memcpy T (the floor); area = the lens-area work alone (see below);\n"
          "  disc px = pixels resampled per move (mean); move - path = the move minus the "
          "filter's copy path (the lens-area work inside the filter)\n";
    const std::string head = Pad("type", 8, true) + Pad("size", 10, true) + Pad("thr", 7, true) +
      Pad("profile", 14, true) + "|" + Pad("move", 22) + Pad("/copy", 7) + Pad("/memcpy", 9) +
      Pad("/memcpyT", 9) + Pad("/VOI", 7) + Pad("/Deep", 7) + Pad("/path", 7) + Pad("TPS/", 7) +
      " |" + Pad("area", 22) + Pad("disc px", 9) + Pad("ns/px", 7) + Pad("move-path", 11);
    os << head << "\n" << std::string(head.size(), '-') << "\n";
    for (int p : o.Profiles)
    {
      for (const RadialCell& c : r.Cells)
      {
        const Spread& m = c.Move.at(p);
        const Spread& a = c.Area.at(p);
        const double copy = std::min(c.Memcpy.Median, c.MemcpyThreads.Median);
        const double disc = c.DiscPixels.at(p);
        os << cellKey(c) << Pad(vtkFisheyeLensConstants::GetProfileName(p), 14, true) << "|"
           << Pad(SpreadText(m), 22) << Pad(Fmt("%.2f", m.Median / copy), 7)
           << Pad(Fmt("%.2f", m.Median / c.Memcpy.Median), 9)
           << Pad(Fmt("%.2f", m.Median / c.MemcpyThreads.Median), 9)
           << Pad(Fmt("%.2f", m.Median / c.ExtractVOI.Median), 7)
           << Pad(Fmt("%.2f", m.Median / c.DeepCopy.Median), 7)
           << Pad(Fmt("%.2f", m.Median / c.CopyPath.Median), 7)
           << Pad(Fmt("%.1f", c.Thesis.Median / m.Median), 7) << " |" << Pad(SpreadText(a), 22)
           << Pad(Fmt("%.0f", disc), 9) << Pad(Fmt("%.1f", 1e6 * a.Median / disc), 7)
           << Pad(Ms(m.Median - c.CopyPath.Median), 11) << "\n";
      }
    }
    os << "  area: per move the profile set up for the new centre, then for each row of the lens'"
          " bounding rows vtkFisheyeDisplacementGrid::ComputeSpan +\n"
          "  vtkFisheyeSliceResampler::ResampleSpan on the filter's thread pool, as the filter does"
          " (not the copy of the rest of the row, the range caches, the pipeline);\n"
          "  ns/px = area / disc px\n\n";
  }
  {
    os << "Radial outputs (lens at move 7: centre + (21, 14) px; hash = FNV-1a 64 of the scalars' "
          "bytes and the cached ranges; outside = pixels at r >= R, all bit for bit the input's)\n";
    const std::string head = Pad("profile", 14, true) + Pad("type", 9, true) + Pad("size", 11, true) +
      Pad("hash", 18, true) + Pad("range", 22, true) + Pad("outside R", 11) + Pad("differ", 8) +
      Pad("changed inside", 16);
    os << head << "\n" << std::string(head.size(), '-') << "\n";
    for (const RadialOutputCheck& c : r.Outputs)
    {
      os << Pad(c.Profile, 14, true) << Pad(c.Type, 9, true) << Pad(SizeLabel(c.N), 11, true)
         << Pad(Hex(c.Hash), 18, true)
         << Pad("[" + Fmt("%.6g", c.Range[0]) + ", " + Fmt("%.6g", c.Range[1]) + "]", 22, true)
         << Pad(std::to_string(c.OutsidePixels), 11) << Pad(std::to_string(c.OutsideDifferent), 8)
         << Pad(std::to_string(c.InsideChanged), 16) << "\n";
    }
    os << "\n";
  }
  {
    os << "Issue 11 target (informational): a radial move within 1.2x of copying the slice "
          "(copy = the faster memcpy), all threads, at 2048^2 and 4096^2\n";
    for (const RadialCell& c : r.Cells)
    {
      if (c.Threads != 0 || (c.N != 2048 && c.N != 4096))
      {
        continue;
      }
      const double copy = std::min(c.Memcpy.Median, c.MemcpyThreads.Median);
      for (int p : o.Profiles)
      {
        const double ratio = c.Move.at(p).Median / copy;
        os << "  " << Pad(std::string(vtkFisheyeLensConstants::GetProfileName(p)) + " " + c.Type +
                              " " + SizeLabel(c.N),
                        36, true)
           << Pad(Fmt("%.2fx", ratio) + " (" + Ms(c.Move.at(p).Median) + " / " + Ms(copy) + " ms)", 30,
                true)
           << (ratio <= 1.2 ? "met" : "NOT met") << "\n";
      }
    }
    os << "\n";
  }
}

} // namespace

//==============================================================================
int main(int argc, char* argv[])
{
  Options o;
  if (!ParseOptions(argc, argv, o))
  {
    return 2;
  }
  const Clock::time_point runStart = Clock::now();
  const std::string loadAtStart = LoadAverage();

  vtkNew<CountingOutputWindow> window;
  Messages = window;
  vtkOutputWindow::SetInstance(window);

  // Startup state, before this program changes anything.
  const std::string defaultBackend = vtkSMPTools::GetBackend() ? vtkSMPTools::GetBackend() : "?";
  const int defaultGlobalMax = vtkMultiThreader::GetGlobalMaximumNumberOfThreads();
  const char* smpEnv = std::getenv("VTK_SMP_BACKEND_IN_USE");
  vtkSMPTools::SetBackend("STDThread");
  const bool haveStdThread = std::string(vtkSMPTools::GetBackend()) == "STDThread";
  vtkSMPTools::SetBackend(defaultBackend.c_str());

  auto progress = [&](const std::string& what)
  { std::cerr << "[" << Fmt("%7.1f", MsSince(runStart) / 1000.0) << " s] " << what << std::endl; };

  // ---- Memory (first, so that the peak RSS is not polluted by the slice benchmarks) ----
  MemoryResult memory;
  if (o.Memory && o.Issue4)
  {
    progress("memory check: " + std::to_string(o.MemorySize[0]) + "x" +
      std::to_string(o.MemorySize[1]) + "x" + std::to_string(o.MemorySize[2]) + " uint16 volume");
    memory = RunMemoryCheck(o);
  }

  // ---- Thesis threading: multithreader or STDThread SMP, whichever is faster here ----
  ResliceThreading thesisMode = ResliceThreading::MultiThreader;
  Stats calibration[2];
  const int calibrationSize = o.Sizes.front();
  if (o.Issue4 && haveStdThread && HardwareThreads() > 1)
  {
    progress("thesis threading calibration at " + SizeLabel(calibrationSize));
    Options c = o;
    c.Moves = 3;
    c.Adaptive = true;
    c.CellBudgetMs = std::min(o.CellBudgetMs, 3000.0);
    vtkSmartPointer<vtkImageData> slice = MakeCTSlice(calibrationSize, o.Spacing, VTK_FLOAT);
    const Lens lens(calibrationSize, o.Spacing);
    calibration[0] = TimeThesis(c, slice, lens, 0, ResliceThreading::MultiThreader,
      "thesis calibration (multithreader)", nullptr);
    calibration[1] =
      TimeThesis(c, slice, lens, 0, ResliceThreading::SMP, "thesis calibration (SMP)", nullptr);
    if (calibration[1].Median < calibration[0].Median)
    {
      thesisMode = ResliceThreading::SMP;
    }
  }

  // ---- Per size ----
  std::map<CellKey, Cell> cells;
  std::map<int, std::vector<Accuracy>> accuracy;
  std::map<int, PixelDifference> pixelDiff;
  const char* typeNames[2] = { "float32", "uint16" };
  const int types[2] = { VTK_FLOAT, VTK_UNSIGNED_SHORT };
  for (int n : o.Issue4 ? o.Sizes : std::vector<int>())
  {
    const Lens lens(n, o.Spacing);
    std::vector<unsigned char> interior;
    {
      progress("accuracy " + SizeLabel(n));
      vtkSmartPointer<vtkImageData> ramp = MakeRampSlice(n, o.Spacing);
      accuracy[n].push_back(
        MeasureAccuracy(o, ramp, lens, lens.CenterI, lens.CenterJ, "centre", &interior));
      accuracy[n].push_back(MeasureAccuracy(o, ramp, lens, lens.CenterI + 0.3 * (n - 1),
        lens.CenterJ - 0.2 * (n - 1), "off-centre", nullptr));
    }
    vtkSmartPointer<vtkImageData> thesisFirst, filterFirst;
    for (int t = 0; t < 2; ++t)
    {
      vtkSmartPointer<vtkImageData> slice = MakeCTSlice(n, o.Spacing, types[t]);
      for (int threads : o.Threads)
      {
        const std::string label =
          std::string(typeNames[t]) + " " + SizeLabel(n) + " threads " + ThreadLabel(threads);
        Cell& cell = cells[CellKey{ typeNames[t], n, threads }];
        const bool keep = types[t] == VTK_FLOAT;
        progress("thesis " + label);
        cell.Thesis = TimeThesis(o, slice, lens, threads, thesisMode, "thesis " + label,
          keep && !thesisFirst ? &thesisFirst : nullptr);
        progress("filter " + label);
        cell.Filter = TimeFilter(o, slice, lens, threads, true, "filter " + label,
          keep && !filterFirst ? &filterFirst : nullptr);
        progress("floor " + label);
        cell.Identity =
          TimeIdentityReslice(o, slice, lens, threads, thesisMode, "identity reslice " + label);
        cell.Memcpy = TimeMemcpy(o, slice);
        cell.DeepCopy = TimeDeepCopy(o, slice, lens, "DeepCopy " + label);
        cell.Disabled = TimeFilter(
          o, slice, lens, threads, false, "LensEnabled=0 " + label, nullptr, &cell.Shallow);
      }
    }
    if (thesisFirst && filterFirst)
    {
      pixelDiff[n] = ComparePixels(filterFirst, thesisFirst, interior);
    }
  }
  // ---- Radial profiles (issue 11) ----
  RadialResult radial;
  if (o.Radial)
  {
    radial = RunRadial(o, progress);
  }
  const double runSeconds = MsSince(runStart) / 1000.0;
  const std::string loadAtEnd = LoadAverage();

  //============================================================================
  // Report
  //============================================================================
  std::ostream& os = std::cout;
  os << "FisheyeLens benchmark (issues 4 and 11)\n";
  os << "======================================\n\n";

  // ---- Machine ----
  {
    struct utsname u;
    const std::string kernel =
      uname(&u) == 0 ? std::string(u.sysname) + " " + u.release + " " + u.machine : "?";
    cpu_set_t set;
    CPU_ZERO(&set);
    const int affinity = sched_getaffinity(0, sizeof(set), &set) == 0 ? CPU_COUNT(&set) : -1;
    os << "Machine\n";
    os << "  CPU:            " << CpuModel() << " (" << CpuFlagsOfInterest() << ")\n";
    os << "  cores:          " << HardwareThreads() << " hardware threads, "
       << sysconf(_SC_NPROCESSORS_ONLN) << " online, " << affinity << " usable by this process\n";
    os << "  memory:         " << MemTotalMiB() << " MiB\n";
    os << "  load average:   " << loadAtStart << " at the start, " << loadAtEnd
       << " at the end (1, 5, 15 min; other work on the machine inflates the timings)\n";
    os << "  kernel:         " << kernel << "\n";
#if defined(__clang__)
    os << "  compiler:       clang " << __clang_version__ << "\n";
#elif defined(__GNUC__)
    os << "  compiler:       GCC " << __VERSION__ << "\n";
#else
    os << "  compiler:       unknown\n";
#endif
    os << "  build type:     " << FISHEYE_BENCHMARK_BUILD_TYPE
       << " (flags: " << FISHEYE_BENCHMARK_CXX_FLAGS << ")\n";
    os << "  VTK:            " << vtkVersion::GetVTKVersion() << " (ParaView's bundled VTK)\n";
    os << "  VTK threading at startup: vtkSMPTools backend " << defaultBackend
       << ", vtkMultiThreader global maximum " << defaultGlobalMax
       << (smpEnv ? std::string(", VTK_SMP_BACKEND_IN_USE=") + smpEnv : std::string(""))
       << ", STDThread backend " << (haveStdThread ? "available" : "NOT available") << "\n";
    os << "  lens row kernels: " << vtkFisheyeSimd::GetLevelName(vtkFisheyeSimd::GetLevel())
       << " (processor supports "
       << vtkFisheyeSimd::GetLevelName(vtkFisheyeSimd::GetSupportedLevel())
       << "; FISHEYE_LENS_SIMD=scalar forces the scalar loops)\n";
    os << "\n";
  }

  // ---- Set-up ----
  if (o.Issue4)
  {
    const Lens l(o.Sizes.front(), o.Spacing);
    double o3[3];
    SliceOrigin(o.Spacing, o3);
    os << "Set-up\n";
    os << "  slices: XY, extent z = 0, spacing " << o.Spacing << ", origin (" << o3[0] << ", "
       << o3[1] << ", " << o3[2]
       << "), smooth CT-like pattern (deterministic), float32 and uint16\n";
    os << "  lens: thesis TPS (32 landmarks, R2LogR, sigma 1), R = min(80 px, 0.4 L) = 80 px and"
          " Ri = 70 px from 512^2 up (filter default), linear interpolation\n";
    os << "  moves: move 0 = the lens placed at the slice centre (warm-up, not counted), then the"
          " centre is dragged by (3, 2) px per move (triangle wave, up to (30, 20) px);\n"
          "         at most "
       << o.Moves << " moves per cell"
       << (o.Adaptive ? ", cut after " + Fmt("%.1f", o.CellBudgetMs / 1000.0) +
                " s per cell; '*' = the first update alone took longer and is the only sample"
                      : std::string(" (not adaptive)"))
       << "\n";
    os << "  thesis: vtkImageReslice linear, SetResliceTransform(vtkFisheyeThinPlateSplineMapping::"
          "GetTransform()) re-solved per move, vtkMultiThreader global cap lifted (0); threading: "
       << ResliceThreadingName(thesisMode) << " for all threads";
    if (calibration[0].Ran)
    {
      os << " (calibration at " << SizeLabel(calibrationSize) << " float32: multithreader "
         << Ms(calibration[0].Median) << " ms, STDThread SMP " << Ms(calibration[1].Median)
         << " ms per move)";
    }
    os << "; 1 thread: SetNumberOfThreads(1)\n";
    os << "  filter: vtkFisheyeSliceFilter, Slice mode, SetCenter + Update per move, "
          "SetNumberOfThreads("
          "1 or 0 = all), under "
       << (o.LiftCapsForFilter
              ? "LIFTED caps (STDThread backend, vtkMultiThreader cap 0) (--lift-caps-for-filter)"
              : "ParaView's shipped threading: vtkSMPTools Sequential, vtkMultiThreader cap 1 "
                "(as pvpython)")
       << "\n";
    os << "  floor: identity vtkImageReslice (no transform, same threading as the thesis), memcpy "
          "into a preallocated buffer, vtkImageData::DeepCopy\n";
    (void)l;
    os << "\n";
  }

  // ---- Main table ----
  bool tablePrinted = !o.Issue4;
  if (o.Issue4)
  {
    os << "Lens moves (ms per move: n moves, median, min, max; thesis/filter = ratio of the "
          "medians)\n";
    const std::string head1 = Pad("type", 8, true) + Pad("size", 10, true) + Pad("thr", 7, true) +
      "| thesis" + Pad("", 29) + " | filter" + Pad("", 29) + " | thesis/ | floor (median ms)" +
      Pad("", 15) + " | filter";
    const std::string head2 = Pad("", 25) + "|" + Pad("n", 4) + Pad("median", 11) + Pad("min", 10) +
      Pad("max", 10) + " |" + Pad("n", 4) + Pad("median", 11) + Pad("min", 10) + Pad("max", 10) +
      " |  filter |" + Pad("id.reslice", 11) + Pad("memcpy", 10) + Pad("DeepCopy", 10) + " | ns/px";
    os << head1 << "\n" << head2 << "\n";
    os << std::string(head2.size() + 4, '-') << "\n";
    int rows = 0;
    for (int t = 0; t < 2; ++t)
    {
      for (int n : o.Sizes)
      {
        for (int threads : o.Threads)
        {
          const auto it = cells.find(CellKey{ typeNames[t], n, threads });
          if (it == cells.end())
          {
            continue;
          }
          const Cell& c = it->second;
          const double ratio = c.Thesis.Median / c.Filter.Median;
          const double nsPerPx = 1e6 * c.Filter.Median / (static_cast<double>(n) * n);
          os << Pad(typeNames[t], 8, true) << Pad(SizeLabel(n), 10, true)
             << Pad(ThreadLabel(threads), 7, true) << "|" << StatsColumns(c.Thesis) << " |"
             << StatsColumns(c.Filter) << " |" << Pad(Fmt("%.1fx", ratio), 8) << " |"
             << Pad(Ms(c.Identity.Median), 11) << Pad(Ms(c.Memcpy.Median), 10)
             << Pad(Ms(c.DeepCopy.Median), 10) << " | " << Fmt("%.2f", nsPerPx) << "\n";
          if (c.Thesis.N > 0 && c.Filter.N > 0)
          {
            ++rows;
          }
        }
      }
    }
    tablePrinted = rows == static_cast<int>(2 * o.Sizes.size() * o.Threads.size());
    if (!tablePrinted)
    {
      Fail("the lens-move table misses rows (a method produced no timing)");
    }
    os << "\n";
  }

  // ---- Growth ----
  if (o.Issue4)
  {
    os << "Growth (median ms per move / pixels, in ns per pixel; (x) = relative to "
       << SizeLabel(o.Sizes.front()) << ")\n";
    std::string head = Pad("method", 8, true) + Pad("type", 9, true) + Pad("thr", 7, true);
    for (int n : o.Sizes)
    {
      head += Pad(SizeLabel(n), 18);
    }
    os << head << "\n" << std::string(head.size(), '-') << "\n";
    for (int m = 0; m < 2; ++m)
    {
      for (int t = 0; t < 2; ++t)
      {
        for (int threads : o.Threads)
        {
          os << Pad(m == 0 ? "filter" : "thesis", 8, true) << Pad(typeNames[t], 9, true)
             << Pad(ThreadLabel(threads), 7, true);
          double first = NAN;
          for (int n : o.Sizes)
          {
            const Cell& c = cells[CellKey{ typeNames[t], n, threads }];
            const double ms = m == 0 ? c.Filter.Median : c.Thesis.Median;
            const double ns = 1e6 * ms / (static_cast<double>(n) * n);
            if (!std::isfinite(first))
            {
              first = ns;
            }
            os << Pad(Fmt("%.2f", ns) + " (" + Fmt("%.2f", ns / first) + ")", 18);
          }
          os << "\n";
        }
      }
    }
    os << "\n";
  }

  // ---- Accuracy ----
  if (o.Issue4)
  {
    os << "Accuracy of the filter vs the exact per-pixel TPS "
          "(vtkFisheyeThinPlateSplineMapping::Map)\n"
          "  2-component float64 coordinate ramp (i, j), linear interpolation, all threads: the"
          " output is the position each pixel sampled; error = |sampled - exact| in px (index "
          "units);\n"
          "  excluded = pixels whose exact position is outside the slice (the filter clamps "
          "there);\n"
          "  thesis TPS = max and mean |vtkThinPlateSplineTransform (the thesis method's spline, "
          "GetTransform()) - Map| in px over the same pixels:\n"
          "  how far the thesis method's own VTK solve is from the exact spline through the same "
          "32 landmarks\n";
    const std::string head = Pad("size", 10, true) + Pad("lens", 11, true) +
      Pad("centre (i,j) px", 18, true) + Pad("compared", 10) + Pad("excluded", 10) +
      Pad("max err px", 12) + Pad("mean err px", 13) + Pad("max at (i,j)", 15) +
      Pad("<= 0.05 px", 12) + Pad("filter ms", 11) + Pad("thesis TPS max", 16) + Pad("mean", 10);
    os << head << "\n" << std::string(head.size(), '-') << "\n";
    for (int n : o.Sizes)
    {
      for (const Accuracy& a : accuracy[n])
      {
        os << Pad(SizeLabel(n), 10, true) << Pad(a.Where, 11, true)
           << Pad("(" + Fmt("%.1f", a.CenterI) + ", " + Fmt("%.1f", a.CenterJ) + ")", 18, true)
           << Pad(std::to_string(a.Pixels), 10) << Pad(std::to_string(a.Excluded), 10)
           << Pad(Fmt("%.5f", a.MaxError), 12) << Pad(Fmt("%.2e", a.MeanError), 13)
           << Pad("(" + std::to_string(a.MaxI) + "," + std::to_string(a.MaxJ) + ")", 15)
           << Pad(a.Ok ? (a.MaxError <= 0.05 ? "yes" : "NO") : "-", 12) << Pad(Ms(a.FilterMs), 11)
           << Pad(Fmt("%.5f", a.ThesisMaxDeviation), 16)
           << Pad(Fmt("%.2e", a.ThesisMeanDeviation), 10) << "\n";
      }
    }
    os << "\n";
    os << "Filter vs thesis output, float32 CT-like slice, lens at the slice centre (interior "
          "pixels: exact TPS position >= 1 px inside the slice)\n";
    const std::string head2 = Pad("size", 10, true) + Pad("interior px", 13) +
      Pad("max |diff|", 12) + Pad("mean |diff|", 13) + Pad("data range", 20) + Pad("max/range", 11);
    os << head2 << "\n" << std::string(head2.size(), '-') << "\n";
    for (int n : o.Sizes)
    {
      const auto it = pixelDiff.find(n);
      if (it == pixelDiff.end())
      {
        continue;
      }
      const PixelDifference& d = it->second;
      os << Pad(SizeLabel(n), 10, true) << Pad(std::to_string(d.Pixels), 13)
         << Pad(Fmt("%.4f", d.Max), 12) << Pad(Fmt("%.2e", d.Mean), 13)
         << Pad("[" + Fmt("%.0f", d.RangeMin) + ", " + Fmt("%.0f", d.RangeMax) + "]", 20)
         << Pad(Fmt("%.2e", d.Max / (d.RangeMax - d.RangeMin)), 11) << "\n";
    }
    os << "  (both the filter's approximation and the thesis TPS' own deviation from the exact "
          "spline (table above) contribute; the pattern's pores change by up to ~8000 per px)\n";
    os << "\n";
  }

  // ---- Locality ----
  if (o.Issue4)
  {
    os << "Locality of the thesis TPS lens (known flaw of the thesis method; reported, not a "
          "target here)\n"
          "  moved = displacement |T(p) - p| > 0.05 px among pixels farther than R from the "
          "centre; far = max displacement at > 2R\n";
    const std::string head = Pad("size", 10, true) + Pad("lens", 11, true) +
      Pad("px outside R", 13) + Pad("moved exact", 13) + Pad("moved filter", 14) +
      Pad("far exact px", 14) + Pad("far filter px", 15) + Pad("px at > 2R", 12);
    os << head << "\n" << std::string(head.size(), '-') << "\n";
    for (int n : o.Sizes)
    {
      for (const Accuracy& a : accuracy[n])
      {
        const double out = static_cast<double>(std::max<std::int64_t>(a.OutsideR, 1));
        os << Pad(SizeLabel(n), 10, true) << Pad(a.Where, 11, true)
           << Pad(std::to_string(a.OutsideR), 13)
           << Pad(Fmt("%.2f %%", 100.0 * a.MovedOutsideRExact / out), 13)
           << Pad(Fmt("%.2f %%", 100.0 * a.MovedOutsideRFilter / out), 14)
           << Pad(a.Far ? Fmt("%.3f", a.MaxDispFarExact) : "-", 14)
           << Pad(a.Far ? Fmt("%.3f", a.MaxDispFarFilter) : "-", 15)
           << Pad(std::to_string(a.Far), 12) << "\n";
      }
    }
    os << "\n";
  }

  // ---- LensEnabled = 0 ----
  if (o.Issue4)
  {
    os << "LensEnabled = 0 (pass-through; SetCenter + Update per update, ms)\n";
    const std::string head = Pad("type", 8, true) + Pad("size", 10, true) + Pad("thr", 7, true) +
      "|" + Pad("n", 4) + Pad("median", 11) + Pad("min", 10) + Pad("max", 10) + Pad("shallow", 9);
    os << head << "\n" << std::string(head.size(), '-') << "\n";
    for (int t = 0; t < 2; ++t)
    {
      for (int n : o.Sizes)
      {
        for (int threads : o.Threads)
        {
          const Cell& c = cells[CellKey{ typeNames[t], n, threads }];
          os << Pad(typeNames[t], 8, true) << Pad(SizeLabel(n), 10, true)
             << Pad(ThreadLabel(threads), 7, true) << "|" << StatsColumns(c.Disabled)
             << Pad(c.Shallow ? "yes" : "no", 9) << "\n";
        }
      }
    }
    os << "\n";
  }

  // ---- Memory ----
  if (memory.Ran)
  {
    os << "Memory: Slice mode on a generated " << memory.Size[0] << " x " << memory.Size[1] << " x "
       << memory.Size[2] << " uint16 volume (" << Fmt("%.1f", MiB(memory.VolumeBytes))
       << " MiB) through vtkTrivialProducer, default lens, all threads\n";
    os << "  RSS before the volume " << Fmt("%.1f", memory.RssBeforeMiB)
       << " MiB, right after allocating and filling it " << Fmt("%.1f", memory.RssAfterVolumeMiB)
       << " MiB (+" << Fmt("%.1f", memory.RssAfterVolumeMiB - memory.RssBeforeMiB) << " MiB, "
       << Fmt("%.0f", memory.FillMs) << " ms)\n";
    os << "  peak = VmHWM of /proc/self/status; "
       << (memory.HwmResettable
              ? "reset (clear_refs 5) before each orientation, delta over the RSS right before it"
              : "cannot be reset here: delta over the RSS right after the volume (cumulative)")
       << "\n";
    const std::string head = Pad("orient", 8, true) + Pad("slice MiB", 11) + Pad("moves", 7) +
      Pad("median ms", 11) + Pad("peak MiB", 11) + Pad("delta MiB", 11) + Pad("delta/slice", 13) +
      Pad("peak/volume", 13) + Pad("(peak-base)/vol", 17) + Pad("<= vol + 4 slices", 19);
    os << head << "\n" << std::string(head.size(), '-') << "\n";
    for (const MemoryRow& r : memory.Rows)
    {
      const double sliceMiB = MiB(r.SliceBytes);
      os << Pad(r.Orientation, 8, true) << Pad(Fmt("%.2f", sliceMiB), 11)
         << Pad(std::to_string(r.Moves), 7) << Pad(Ms(r.MedianMs), 11)
         << Pad(Fmt("%.1f", r.PeakMiB), 11) << Pad(Fmt("%.1f", r.DeltaMiB), 11)
         << Pad(Fmt("%.2f", r.DeltaMiB / sliceMiB), 13)
         << Pad(Fmt("%.3f", r.PeakMiB / MiB(memory.VolumeBytes)), 13)
         << Pad(Fmt("%.4f", (r.PeakMiB - memory.RssBeforeMiB) / MiB(memory.VolumeBytes)), 17)
         << Pad(r.DeltaMiB <= 4.0 * sliceMiB ? "yes" : "NO", 19) << "\n";
    }
    os << "  (peak/volume includes the process' baseline of " << Fmt("%.0f", memory.RssBeforeMiB)
       << " MiB (libraries); (peak-base)/vol leaves it out; delta/slice = the run's extra memory in"
          " slices of that orientation)\n\n";
  }

  // ---- Targets of issue 4 (informational; no timing assertion) ----
  if (o.Issue4)
  {
    os << "Issue 4 targets (informational; both cores = all threads, float32)\n";
    auto cellOf = [&](int n) -> const Cell*
    {
      const auto it = cells.find(CellKey{ "float32", n, 0 });
      return it == cells.end() ? nullptr : &it->second;
    };
    auto line = [&](const std::string& what, const std::string& value, bool met) {
      os << "  " << Pad(what, 60, true) << Pad(value, 30, true) << (met ? "met" : "NOT met")
         << "\n";
    };
    if (const Cell* c = cellOf(2048))
    {
      line(
        "2048^2 lens move median <= 15 ms", Ms(c->Filter.Median) + " ms", c->Filter.Median <= 15.0);
      const double ratio = c->Thesis.Median / c->Filter.Median;
      line("2048^2 >= 200x the thesis method", Fmt("%.1fx", ratio), ratio >= 200.0);
    }
    if (const Cell* c = cellOf(1024))
    {
      line(
        "1024^2 lens move median <= 4 ms", Ms(c->Filter.Median) + " ms", c->Filter.Median <= 4.0);
    }
    double worst = 0;
    bool haveAccuracy = false;
    for (const auto& kv : accuracy)
    {
      for (const Accuracy& a : kv.second)
      {
        if (a.Ok)
        {
          worst = std::max(worst, a.MaxError);
          haveAccuracy = true;
        }
      }
    }
    if (haveAccuracy)
    {
      line("displacement within 0.05 px of the exact TPS", Fmt("%.5f", worst) + " px max",
        worst <= 0.05);
    }
    if (o.Sizes.size() > 1 && cellOf(o.Sizes.front()) && cellOf(o.Sizes.back()))
    {
      const int a = o.Sizes.front(), b = o.Sizes.back();
      const double nsA = cellOf(a)->Filter.Median / (static_cast<double>(a) * a);
      const double nsB = cellOf(b)->Filter.Median / (static_cast<double>(b) * b);
      // 10 % slack for timer noise on the smallest size.
      line("time/move grows no faster than pixels " + SizeLabel(a) + " -> " + SizeLabel(b),
        "per-px x" + Fmt("%.2f", nsB / nsA), nsB / nsA <= 1.1);
    }
    if (memory.Ran)
    {
      bool met = true;
      std::string v;
      for (const MemoryRow& r : memory.Rows)
      {
        met = met && r.DeltaMiB <= 4.0 * MiB(r.SliceBytes);
        v += r.Orientation + " +" + Fmt("%.2f", r.DeltaMiB / MiB(r.SliceBytes)) + " sl ";
      }
      line("Slice mode peak <= volume + 4 slices", v, met);
    }
    if (const Cell* c = cellOf(2048))
    {
      line("LensEnabled = 0 <= 1 ms per update at 2048^2", Ms(c->Disabled.Median) + " ms",
        c->Disabled.Median <= 1.0);
    }
    os << "\n";
  }

  if (radial.Ran)
  {
    ReportRadial(o, radial, os);
  }

  const int errors = Messages->Errors;
  const int warnings = Messages->Warnings;
  os << "VTK messages during the run: " << errors << " errors, " << warnings << " warnings\n";
  os << "Benchmark wall time: " << Fmt("%.1f", runSeconds) << " s\n";
  if (errors > 0 && Failures == 0)
  {
    Fail("VTK reported errors");
  }
  if (Failures == 0 && tablePrinted)
  {
    os << "RESULT: OK\n";
    return 0;
  }
  os << "RESULT: FAILED (" << Failures << " problems, see stderr)\n";
  return 1;
}
