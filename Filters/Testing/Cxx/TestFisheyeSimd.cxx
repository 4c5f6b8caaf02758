// The row kernels' vector versions (vtkFisheyeSimd) against their scalar versions, bit for bit:
// vtkFisheyeSliceResampler (float and the 8- and 16-bit integer types, linear, XY / XZ / YZ, widths
// that are and are not multiples of the vector width, slices inside volumes, positions outside the
// slice and NaN), vtkFisheyeDisplacementGrid positions for several lenses, and
// vtkFisheyeSliceFilter's output. On a processor without AVX2 only the scalar versions exist and
// the test says so.
#include "FisheyeTestUtilities.h"

#include "vtkFisheyeDisplacementGrid.h"
#include "vtkFisheyeLensLandmarks.h"
#include "vtkFisheyeSimd.h"
#include "vtkFisheyeSliceFilter.h"
#include "vtkFisheyeSliceFrame.h"
#include "vtkFisheyeSliceResampler.h"
#include "vtkFisheyeThinPlateSplineMapping.h"
#include "vtkFisheyeThinPlateSplineProfile.h"

#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

using namespace FisheyeTest;

namespace
{
enum Orientation
{
  XY,
  XZ,
  YZ
};

// The slice `slice` of orientation `o` of a volume nx * ny * nz (x fastest), read in place.
vtkFisheyeSliceResampler::Slice MakeSlice(int nx, int ny, int nz, int o, int slice)
{
  vtkFisheyeSliceResampler::Slice s;
  const vtkIdType sy = nx;
  const vtkIdType sz = static_cast<vtkIdType>(nx) * ny;
  s.StrideU = o == YZ ? sy : 1;
  s.StrideV = o == XY ? sy : sz;
  s.NumberOfU = o == YZ ? ny : nx;
  s.NumberOfV = o == XY ? ny : nz;
  s.Offset = slice * (o == XY ? sz : (o == XZ ? sy : 1));
  return s;
}

// Output of resampling slice `slice` of orientation `o` of `in` at `positions` with the current
// vtkFisheyeSimd level.
vtkSmartPointer<vtkDataArray> Resample(vtkDataArray* in, int nx, int ny, int nz, int orientation,
  int slice, const std::vector<float>& positions)
{
  const vtkFisheyeSliceResampler::Slice s = MakeSlice(nx, ny, nz, orientation, slice);
  vtkFisheyeSliceResampler::Slice o = s;
  o.Offset = 0;
  o.StrideU = 1;
  o.StrideV = s.NumberOfU;
  auto out = vtkSmartPointer<vtkDataArray>::Take(in->NewInstance());
  out->SetNumberOfTuples(static_cast<vtkIdType>(s.NumberOfU) * s.NumberOfV);
  std::memset(out->GetVoidPointer(0), 0, out->GetDataSize() * out->GetDataTypeSize());
  vtkFisheyeSliceResampler r;
  Check(r.Prepare(in, s, vtkFisheyeSliceResampler::LINEAR, out, o), "Prepare");
  for (int row = 0; row < s.NumberOfV; ++row)
  {
    r.ResampleRow(row, positions.data() + 2 * static_cast<size_t>(row) * s.NumberOfU);
  }
  return out;
}

bool SameBits(vtkDataArray* a, vtkDataArray* b)
{
  return a->GetNumberOfValues() == b->GetNumberOfValues() &&
    std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0),
      a->GetNumberOfValues() * a->GetDataTypeSize()) == 0;
}

void TestResampler(int level)
{
  std::mt19937 random(42);
  const struct
  {
    int NX, NY, NZ;
    int Orientation;
    int Slice;
  } cases[] = { { 64, 48, 1, XY, 0 }, { 37, 23, 3, XY, 2 }, { 2, 9, 1, XY, 0 }, { 7, 5, 1, XY, 0 },
    { 41, 6, 19, XZ, 4 }, { 300, 200, 1, XY, 0 }, { 5, 45, 21, YZ, 3 }, { 3, 2, 7, YZ, 1 } };
  for (const auto& c : cases)
  {
    const vtkFisheyeSliceResampler::Slice slice = MakeSlice(c.NX, c.NY, c.NZ, c.Orientation, 0);
    const int nu = slice.NumberOfU;
    const int nv = slice.NumberOfV;
    // Positions: (0) mostly near the identity, some far outside, on the last row/column, NaN;
    // (1) smooth and close to the identity, as the lens away from its rings (the AVX2 kernel's
    // row-window path), up to the slice's edges.
    std::uniform_real_distribution<float> jitter(-3.0f, 3.0f);
    std::uniform_real_distribution<float> wide(-20.0f, static_cast<float>(nu + nv) + 20.0f);
    std::vector<float> fields[2];
    for (std::vector<float>& positions : fields)
    {
      positions.resize(2 * static_cast<size_t>(nu) * nv);
    }
    for (int j = 0; j < nv; ++j)
    {
      for (int i = 0; i < nu; ++i)
      {
        float* p = fields[0].data() + 2 * (static_cast<size_t>(j) * nu + i);
        const unsigned kind = random() % 16;
        p[0] = static_cast<float>(i) + jitter(random);
        p[1] = static_cast<float>(j) + jitter(random);
        if (kind == 0)
        {
          p[0] = wide(random);
          p[1] = wide(random);
        }
        else if (kind == 1)
        {
          p[0] = static_cast<float>(nu - 1);
          p[1] = static_cast<float>(nv - 1);
        }
        else if (kind == 2)
        {
          p[random() % 2] = std::numeric_limits<float>::quiet_NaN();
        }
        else if (kind == 3)
        {
          p[0] = static_cast<float>(i);
          p[1] = -0.0f;
        }
        float* q = fields[1].data() + 2 * (static_cast<size_t>(j) * nu + i);
        q[0] = static_cast<float>(i + 0.8 * std::sin(0.05 * j) + 0.3 * std::sin(0.2 * i) + 0.25);
        q[1] = static_cast<float>(j + 0.6 * std::cos(0.03 * i) - 0.1);
      }
    }
    const vtkIdType tuples = static_cast<vtkIdType>(c.NX) * c.NY * c.NZ;
    // Every type with a vector kernel, values over the type's whole range and at its ends.
    std::vector<vtkSmartPointer<vtkDataArray>> arrays;
    for (int type :
      { VTK_FLOAT, VTK_UNSIGNED_SHORT, VTK_SHORT, VTK_UNSIGNED_CHAR, VTK_SIGNED_CHAR, VTK_CHAR })
    {
      auto a = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type));
      a->SetNumberOfTuples(tuples);
      const double lo = type == VTK_FLOAT ? -1000.0 : a->GetDataTypeMin();
      const double hi = type == VTK_FLOAT ? 23000.0 : a->GetDataTypeMax();
      std::uniform_real_distribution<double> value(0.0, 1.0);
      for (vtkIdType t = 0; t < tuples; ++t)
      {
        const double v = (t % 7 == 0) ? (t % 2 ? hi : lo) : lo + (hi - lo) * value(random);
        a->SetComponent(t, 0, type == VTK_FLOAT ? v : std::floor(v));
      }
      arrays.push_back(a);
    }
    for (vtkDataArray* in : arrays)
    {
      for (int field = 0; field < 2; ++field)
      {
        vtkFisheyeSimd::SetMaximumLevel(vtkFisheyeSimd::SCALAR);
        auto scalar = Resample(in, c.NX, c.NY, c.NZ, c.Orientation, c.Slice, fields[field]);
        vtkFisheyeSimd::SetMaximumLevel(level);
        auto vector = Resample(in, c.NX, c.NY, c.NZ, c.Orientation, c.Slice, fields[field]);
        std::ostringstream what;
        what << "resampler " << in->GetDataTypeAsString() << " " << c.NX << "x" << c.NY << "x"
             << c.NZ << (c.Orientation == XY ? " XY" : (c.Orientation == XZ ? " XZ" : " YZ"))
             << " slice " << c.Slice << (field ? " smooth" : " random")
             << " positions: " << vtkFisheyeSimd::GetLevelName(level) << " == scalar";
        Check(SameBits(scalar, vector), what.str());
      }
    }
  }
}

std::vector<float> GridPositions(
  int nu, int nv, double cuFraction, double cvFraction, double radiusPx, double innerPx)
{
  const int ext[6] = { 0, nu - 1, 0, nv - 1, 0, 0 };
  const double origin[3] = { -3.0, 7.0, 0.0 };
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const vtkFisheyeSliceFrame frame(vtkFisheyeSliceFrame::XY, ext, origin, spacing);
  double b[4];
  frame.GetBounds(b);
  const double cu = b[0] + cuFraction * (b[1] - b[0]);
  const double cv = b[2] + cvFraction * (b[3] - b[2]);
  vtkFisheyeThinPlateSplineProfile profile;
  vtkFisheyeLensProfile::Lens lens;
  lens.CenterU = cu;
  lens.CenterV = cv;
  lens.Radius = radiusPx;
  lens.InnerRadius = innerPx;
  std::string why;
  profile.SetLens(frame, lens, why);
  vtkFisheyeThinPlateSplineMapping& mapping = profile.GetMapping();
  vtkFisheyeDisplacementGrid grid;
  grid.Build(profile, 0);
  std::vector<float> positions(2 * static_cast<size_t>(nu) * nv);
  for (int j = 0; j < nv; ++j)
  {
    grid.ComputeRow(j, positions.data() + 2 * static_cast<size_t>(j) * nu);
  }
  return positions;
}

void TestGrid(int level)
{
  const struct
  {
    int NU, NV;
    double CU, CV, R, Ri;
  } cases[] = { { 600, 500, 0.5, 0.5, 80, 70 }, { 1021, 700, 0.1, 0.9, 150, 128 },
    { 301, 300, 0.5, 0.5, 9, 1 } };
  for (const auto& c : cases)
  {
    vtkFisheyeSimd::SetMaximumLevel(vtkFisheyeSimd::SCALAR);
    const std::vector<float> scalar = GridPositions(c.NU, c.NV, c.CU, c.CV, c.R, c.Ri);
    vtkFisheyeSimd::SetMaximumLevel(level);
    const std::vector<float> vector = GridPositions(c.NU, c.NV, c.CU, c.CV, c.R, c.Ri);
    std::ostringstream what;
    what << "grid " << c.NU << "x" << c.NV << " R " << c.R << ": "
         << vtkFisheyeSimd::GetLevelName(level) << " positions == scalar";
    Check(scalar.size() == vector.size() &&
        std::memcmp(scalar.data(), vector.data(), scalar.size() * sizeof(float)) == 0,
      what.str());
  }
}

void TestFilter(int level)
{
  const int ext[6] = { 0, 410, 0, 333, 0, 0 };
  const double origin[3] = { 1.5, -2.0, 0.0 };
  const double spacing[3] = { 0.7, 0.7, 1.0 };
  for (int type : { VTK_FLOAT, VTK_UNSIGNED_SHORT, VTK_SHORT, VTK_UNSIGNED_CHAR })
  {
    // The test pattern (about 5000 .. 45000) scaled to the type's range.
    vtkSmartPointer<vtkDataArray> probe =
      vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(type));
    const double lo = type == VTK_FLOAT ? 0.0 : probe->GetDataTypeMin();
    const double hi = type == VTK_FLOAT ? 50000.0 : probe->GetDataTypeMax();
    auto image = MakeImage(ext, origin, spacing, type, 1,
      [lo, hi](int i, int j, int k, int c)
      {
        const double t = std::min(1.0, std::max(0.0, (Pattern(i, j, k, c) - 5000.0) / 40000.0));
        return std::floor(lo + (hi - lo) * t);
      });
    vtkSmartPointer<vtkDataArray> outputs[2];
    for (int pass = 0; pass < 2; ++pass)
    {
      vtkFisheyeSimd::SetMaximumLevel(pass == 0 ? vtkFisheyeSimd::SCALAR : level);
      vtkNew<vtkFisheyeSliceFilter> filter;
      filter->SetInputData(image);
      filter->SetCenter(120.0, 90.0, 0.0);
      filter->SetRadius(50.0);
      filter->SetInnerRadius(40.0);
      filter->Update();
      outputs[pass] = filter->GetOutput()->GetPointData()->GetScalars();
    }
    std::ostringstream what;
    what << "vtkFisheyeSliceFilter " << vtkImageScalarTypeNameMacro(type) << ": "
         << vtkFisheyeSimd::GetLevelName(level) << " output == scalar";
    Check(outputs[0] && outputs[1] && SameBits(outputs[0], outputs[1]), what.str());
  }
}
}

int main()
{
  const int supported = vtkFisheyeSimd::GetSupportedLevel();
  std::cout << "supported: " << vtkFisheyeSimd::GetLevelName(supported) << std::endl;
  if (supported == vtkFisheyeSimd::SCALAR)
  {
    std::cout << "no vector kernels on this processor: nothing to compare" << std::endl;
    return EXIT_SUCCESS;
  }
  for (int level = vtkFisheyeSimd::AVX2; level <= supported; ++level)
  {
    TestResampler(level);
    TestGrid(level);
    TestFilter(level);
  }
  // The switch itself: the cap lowers the level, and lifting it restores the supported one.
  vtkFisheyeSimd::SetMaximumLevel(vtkFisheyeSimd::SCALAR);
  Check(vtkFisheyeSimd::GetLevel() == vtkFisheyeSimd::SCALAR, "SetMaximumLevel(SCALAR)");
  vtkFisheyeSimd::SetMaximumLevel(vtkFisheyeSimd::AVX2);
  Check(vtkFisheyeSimd::GetLevel() == supported, "SetMaximumLevel(AVX2)");
  std::cout << (Failures() == 0 ? "vector kernels == scalar kernels" : "MISMATCH") << std::endl;
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
