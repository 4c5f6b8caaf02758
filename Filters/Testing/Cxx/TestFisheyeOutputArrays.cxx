// vtkFisheyeSliceFilter's output arrays as ParaView meets them: every warped array carries range
// caches (per component, finite, L2 norm) equal to what vtkDataArray computes afresh, for every
// type, component count, interpolation, orientation and output mode, with NaN and infinities;
// the caches follow input changes and never land on the input's arrays (pass-through); arrays
// a consumer still holds (as a view's representation does) are never written, and steady lens
// moves reuse the filter's own arrays instead of allocating new ones.
#include "FisheyeTestUtilities.h"

#include "vtkFisheyeArrayRange.h"
#include "vtkFisheyeSimd.h"
#include "vtkFisheyeSliceFilter.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkInformationInformationVectorKey.h"
#include "vtkInformationVector.h"
#include "vtkUnsignedShortArray.h"
#include "vtkWeakPointer.h"

#include <cstdlib>
#include <limits>
#include <set>

using namespace FisheyeTest;

namespace
{
const double NaN = std::numeric_limits<double>::quiet_NaN();
const double Inf = std::numeric_limits<double>::infinity();

bool Same(double a, double b)
{
  return a == b || (std::isnan(a) && std::isnan(b));
}

std::string RangeText(const double r[2])
{
  std::ostringstream s;
  s << "[" << r[0] << ", " << r[1] << "]";
  return s.str();
}

bool HasRangeCache(vtkDataArray* a)
{
  return a->HasInformation() &&
    (a->GetInformation()->Has(vtkAbstractArray::PER_COMPONENT()) ||
      a->GetInformation()->Has(vtkAbstractArray::PER_FINITE_COMPONENT()) ||
      a->GetInformation()->Has(vtkDataArray::L2_NORM_RANGE()) ||
      a->GetInformation()->Has(vtkDataArray::L2_NORM_FINITE_RANGE()));
}

// The caches of `a` are all there and equal what VTK computes on a copy without them; returns
// false (after reporting) otherwise. Sets sawInfinity when a range holds an infinity.
bool CheckRangeCache(vtkDataArray* a, const std::string& what, bool* sawInfinity = nullptr)
{
  const int nc = a->GetNumberOfComponents();
  vtkInformation* info = a->HasInformation() ? a->GetInformation() : nullptr;
  bool ok = Check(info && info->Has(vtkAbstractArray::PER_COMPONENT()) &&
      info->Has(vtkAbstractArray::PER_FINITE_COMPONENT()),
    what + ": PER_COMPONENT and PER_FINITE_COMPONENT caches present");
  if (nc > 1)
  {
    ok = Check(info && info->Has(vtkDataArray::L2_NORM_RANGE()) &&
             info->Has(vtkDataArray::L2_NORM_FINITE_RANGE()),
           what + ": L2_NORM_RANGE and L2_NORM_FINITE_RANGE caches present") &&
      ok;
  }
  if (!ok)
  {
    return false;
  }
  vtkSmartPointer<vtkDataArray> fresh = vtkSmartPointer<vtkDataArray>::Take(a->NewInstance());
  fresh->DeepCopy(a);
  fresh->Modified(); // drops whatever caches the copy took over
  Check(!HasRangeCache(fresh), what + ": the reference copy has no cache");
  for (int c = (nc > 1 ? -1 : 0); c < nc; ++c)
  {
    double cached[2], cachedFinite[2], expected[2], expectedFinite[2];
    if (c < 0)
    {
      info->Get(vtkDataArray::L2_NORM_RANGE(), cached);
      info->Get(vtkDataArray::L2_NORM_FINITE_RANGE(), cachedFinite);
    }
    else
    {
      info->Get(vtkAbstractArray::PER_COMPONENT())
        ->GetInformationObject(c)
        ->Get(vtkDataArray::COMPONENT_RANGE(), cached);
      info->Get(vtkAbstractArray::PER_FINITE_COMPONENT())
        ->GetInformationObject(c)
        ->Get(vtkDataArray::COMPONENT_RANGE(), cachedFinite);
    }
    fresh->GetRange(expected, c);
    fresh->GetFiniteRange(expectedFinite, c);
    const std::string comp = what + ", component " + std::to_string(c);
    ok = Check(Same(cached[0], expected[0]) && Same(cached[1], expected[1]),
           comp + ": cached range " + RangeText(cached) + " == computed " + RangeText(expected)) &&
      ok;
    ok = Check(Same(cachedFinite[0], expectedFinite[0]) && Same(cachedFinite[1], expectedFinite[1]),
           comp + ": cached finite range " + RangeText(cachedFinite) + " == computed " +
             RangeText(expectedFinite)) &&
      ok;
    // What ParaView reads back (GetRange uses the cache).
    double read[2];
    a->GetRange(read, c);
    ok = Check(Same(read[0], expected[0]) && Same(read[1], expected[1]),
           comp + ": GetRange() " + RangeText(read)) &&
      ok;
    if (sawInfinity && (std::isinf(cached[0]) || std::isinf(cached[1])))
    {
      *sawInfinity = true;
    }
  }
  return ok;
}

// Every point array of an output.
bool CheckAllRangeCaches(vtkImageData* image, const std::string& what, bool* sawInfinity = nullptr)
{
  bool ok = Check(image->GetPointData()->GetNumberOfArrays() > 0, what + ": has arrays");
  for (int i = 0; i < image->GetPointData()->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = image->GetPointData()->GetArray(i);
    ok =
      CheckRangeCache(a, what + " '" + (a->GetName() ? a->GetName() : "") + "'", sawInfinity) && ok;
  }
  return ok;
}

// A test image whose floating-point values include NaN, +inf and -inf at scattered points (and
// one component that is NaN everywhere when `nanComponent` is set), plus a second array.
vtkSmartPointer<vtkImageData> MakeInput(
  const int ext[6], int type, int components, bool specials, int nanComponent = -1)
{
  const double origin[3] = { 0.5, -1.0, 2.0 };
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  const bool floating = type == VTK_FLOAT || type == VTK_DOUBLE;
  const double scale = (type == VTK_UNSIGNED_CHAR || type == VTK_SIGNED_CHAR) ? 0.004 : 1.0;
  const double offset = type == VTK_SHORT || type == VTK_SIGNED_CHAR ? -25000.0 * scale : 0.0;
  auto image = MakeImage(ext, origin, spacing, type, components,
    [&](int i, int j, int k, int c)
    {
      const int id = i + 37 * j + 1013 * k + c;
      if (floating && c == nanComponent)
      {
        return NaN;
      }
      if (floating && specials)
      {
        if (id % 97 == 5)
        {
          return NaN;
        }
        if (id % 211 == 7)
        {
          return Inf;
        }
        if (id % 223 == 11)
        {
          return -Inf;
        }
      }
      return offset + scale * Pattern(i, j, k, c) - (floating ? 30000.0 : 0.0);
    });
  vtkNew<vtkFloatArray> other;
  other->SetName("other");
  other->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType t = 0; t < other->GetNumberOfTuples(); ++t)
  {
    other->SetValue(t, static_cast<float>((t * 7919) % 1000) - 500.0f);
  }
  image->GetPointData()->AddArray(other);
  return image;
}

void Configure(vtkFisheyeSliceFilter* f, int orientation, int mode, int interpolation)
{
  f->SetSliceOrientation(orientation);
  f->SetOutputMode(mode);
  f->SetInterpolation(interpolation);
  f->SetSliceIndex(2);
  f->SetRadius(9.0);
  f->SetInnerRadius(6.0);
}

void SetLens(vtkFisheyeSliceFilter* f, double du, double dv)
{
  // 3D centre with the in-plane components set for every orientation (the normal one ignored).
  f->SetCenter(14.5 + du, 12.0 + dv, 12.0 + dv);
}

// The output a filter that never ran before gives for the same settings.
vtkSmartPointer<vtkImageData> FreshOutput(vtkImageData* input, vtkFisheyeSliceFilter* like)
{
  vtkNew<vtkFisheyeSliceFilter> f;
  f->SetInputData(input);
  Configure(f, like->GetSliceOrientation(), like->GetOutputMode(), like->GetInterpolation());
  f->SetSliceIndex(like->GetSliceIndex());
  f->SetCenter(like->GetCenter());
  f->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->DeepCopy(f->GetOutput());
  return out;
}

double OutputDifference(vtkImageData* a, vtkImageData* b)
{
  if (a->GetPointData()->GetNumberOfArrays() != b->GetPointData()->GetNumberOfArrays())
  {
    return INFINITY;
  }
  double worst = 0.0;
  for (int i = 0; i < a->GetPointData()->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* x = a->GetPointData()->GetArray(i);
    vtkDataArray* y = b->GetPointData()->GetArray(x->GetName());
    if (!y)
    {
      return INFINITY;
    }
    // NaN == NaN here: compare bit for bit through the values' doubles.
    for (vtkIdType t = 0; t < x->GetNumberOfTuples(); ++t)
    {
      for (int c = 0; c < x->GetNumberOfComponents(); ++c)
      {
        const double u = x->GetComponent(t, c), v = y->GetComponent(t, c);
        if (!Same(u, v))
        {
          worst = std::max(worst, std::isnan(u - v) ? INFINITY : std::abs(u - v));
        }
      }
    }
  }
  return worst;
}

//------------------------------------------------------------------------------
void TestRangeCachesEverywhere()
{
  const int ext[6] = { 0, 28, 0, 24, 0, 24 };
  const struct
  {
    int Type;
    int Components;
    bool Specials;
    int NaNComponent;
  } cases[] = { { VTK_UNSIGNED_SHORT, 1, false, -1 }, { VTK_UNSIGNED_SHORT, 2, false, -1 },
    { VTK_SHORT, 1, false, -1 }, { VTK_UNSIGNED_CHAR, 1, false, -1 },
    { VTK_UNSIGNED_CHAR, 3, false, -1 }, { VTK_SIGNED_CHAR, 1, false, -1 },
    { VTK_INT, 1, false, -1 }, { VTK_LONG_LONG, 2, false, -1 }, { VTK_FLOAT, 1, false, -1 },
    { VTK_FLOAT, 1, true, -1 }, { VTK_DOUBLE, 1, true, -1 }, { VTK_FLOAT, 3, true, 2 },
    { VTK_DOUBLE, 2, true, -1 } };
  bool sawInfinity = false;
  for (const auto& tc : cases)
  {
    auto input = MakeInput(ext, tc.Type, tc.Components, tc.Specials, tc.NaNComponent);
    for (int mode : { vtkFisheyeSliceFilter::OUTPUT_SLICE, vtkFisheyeSliceFilter::OUTPUT_VOLUME,
           vtkFisheyeSliceFilter::OUTPUT_SLICE_IN_VOLUME })
    {
      for (int orientation = 0; orientation < 3; ++orientation)
      {
        for (int interpolation : { vtkFisheyeSliceFilter::INTERPOLATION_NEAREST,
               vtkFisheyeSliceFilter::INTERPOLATION_LINEAR,
               vtkFisheyeSliceFilter::INTERPOLATION_CUBIC })
        {
          vtkNew<vtkFisheyeSliceFilter> f;
          f->SetInputData(input);
          Configure(f, orientation, mode, interpolation);
          SetLens(f, 0, 0);
          std::ostringstream what;
          what << vtkImageScalarTypeNameMacro(tc.Type) << " x" << tc.Components
               << (tc.Specials ? " (NaN, inf)" : "") << ", mode " << mode << ", orientation "
               << orientation << ", interpolation " << interpolation;
          f->Update();
          CheckAllRangeCaches(f->GetOutput(), what.str(), &sawInfinity);
          // A second update reuses the arrays: the caches are rewritten, not left over.
          SetLens(f, 2.5, -1.5);
          f->Update();
          CheckAllRangeCaches(f->GetOutput(), what.str() + ", moved", &sawInfinity);
        }
      }
    }
  }
  Check(sawInfinity, "some cached ranges hold an infinity (finite range != range tested)");

  // vtkFisheyeArrayRange on its own: a fully NaN component and an empty accumulator keep the
  // type's extremes, as VTK leaves them.
  vtkNew<vtkFloatArray> nan;
  nan->SetNumberOfComponents(2);
  nan->SetNumberOfTuples(50);
  for (vtkIdType t = 0; t < 50; ++t)
  {
    nan->SetComponent(t, 0, NaN);
    nan->SetComponent(t, 1, t % 3 ? static_cast<double>(t) : Inf);
  }
  vtkFisheyeArrayRange::Compute(nan, 0).Store(nan);
  CheckRangeCache(nan, "vtkFisheyeArrayRange::Compute, NaN component");
  // More components than the accumulator's per-component lanes (16).
  vtkNew<vtkFloatArray> wide;
  wide->SetNumberOfComponents(20);
  wide->SetNumberOfTuples(40);
  for (vtkIdType t = 0; t < 40; ++t)
  {
    for (int c = 0; c < 20; ++c)
    {
      const int id = static_cast<int>(t) * 20 + c;
      wide->SetComponent(t, c, id % 13 == 3 ? NaN : (id % 17 == 5 ? -Inf : 0.5 * id - 100.0 * c));
    }
  }
  vtkFisheyeArrayRange::Compute(wide, 0).Store(wide);
  CheckRangeCache(wide, "vtkFisheyeArrayRange::Compute, 20 components");

  // The plain x86-64 loops (FISHEYE_LENS_SIMD=scalar) give the same caches.
  vtkFisheyeSimd::SetMaximumLevel(vtkFisheyeSimd::SCALAR);
  for (int type : { VTK_UNSIGNED_SHORT, VTK_FLOAT })
  {
    auto input = MakeInput(ext, type, 1, type == VTK_FLOAT);
    vtkNew<vtkFisheyeSliceFilter> f;
    f->SetInputData(input);
    Configure(f, vtkFisheyeSliceFilter::SLICE_XY, vtkFisheyeSliceFilter::OUTPUT_SLICE,
      vtkFisheyeSliceFilter::INTERPOLATION_LINEAR);
    SetLens(f, 0.5, 0.5);
    f->Update();
    CheckAllRangeCaches(
      f->GetOutput(), std::string("scalar kernels, ") + vtkImageScalarTypeNameMacro(type));
  }
  vtkFisheyeSimd::SetMaximumLevel(vtkFisheyeSimd::AVX2);

  // No values: VTK caches nothing for an empty array, nor does Store().
  vtkNew<vtkUnsignedShortArray> empty;
  vtkFisheyeArrayRange none;
  none.Initialize(VTK_UNSIGNED_SHORT, 1);
  none.Store(empty);
  Check(!HasRangeCache(empty), "vtkFisheyeArrayRange, no values: no cache stored");
}

//------------------------------------------------------------------------------
void TestCachesFollowTheInput()
{
  const int ext[6] = { 0, 30, 0, 26, 0, 4 };
  for (int mode : { vtkFisheyeSliceFilter::OUTPUT_SLICE, vtkFisheyeSliceFilter::OUTPUT_VOLUME,
         vtkFisheyeSliceFilter::OUTPUT_SLICE_IN_VOLUME })
  {
    const std::string what = "mode " + std::to_string(mode);
    auto input = MakeInput(ext, VTK_FLOAT, 1, true);
    vtkDataArray* in = input->GetPointData()->GetScalars();
    vtkNew<vtkFisheyeSliceFilter> f;
    f->SetInputData(input);
    Configure(
      f, vtkFisheyeSliceFilter::SLICE_XY, mode, vtkFisheyeSliceFilter::INTERPOLATION_LINEAR);
    SetLens(f, 0, 0);
    f->Update();
    CheckAllRangeCaches(f->GetOutput(), what + ", first update");
    Check(!HasRangeCache(in), what + ": no cache on the input's array");

    // The input's values change (larger, and shifted): the new caches describe the new values.
    for (vtkIdType t = 0; t < in->GetNumberOfTuples(); ++t)
    {
      in->SetComponent(t, 0, 3.0 * in->GetComponent(t, 0) + 7.0);
    }
    in->Modified();
    f->Update();
    CheckAllRangeCaches(f->GetOutput(), what + ", input modified");
    CheckNear(OutputDifference(f->GetOutput(), FreshOutput(input, f)), 0.0, 0.0,
      what + ", input modified: output == a fresh filter's");

    // Pass-through: the output is the input's (Volume: the same arrays) and nothing is cached
    // on them; the input stays unmodified.
    const vtkMTimeType inTime = in->GetMTime();
    f->SetLensEnabled(0);
    f->Update();
    if (mode != vtkFisheyeSliceFilter::OUTPUT_SLICE)
    {
      Check(f->GetOutput()->GetPointData()->GetScalars() == in,
        what + ", LensEnabled 0: shallow pass-through");
    }
    Check(!HasRangeCache(in), what + ", LensEnabled 0: no cache on the input's array");
    Check(in->GetMTime() == inTime, what + ", LensEnabled 0: input array not modified");
    // ParaView computes the range of a pass-through itself: that cache belongs to the input and
    // must be what the next warp ignores (its arrays are the filter's own).
    double r[2];
    f->GetOutput()->GetPointData()->GetScalars()->GetRange(r);
    f->SetLensEnabled(1);
    f->Update();
    Check(f->GetOutput()->GetPointData()->GetScalars() != in, what + ": lens on again, own array");
    CheckAllRangeCaches(f->GetOutput(), what + ", lens on again");
    Check(in->GetMTime() == inTime, what + ", lens on again: input array not modified");
  }
}

//------------------------------------------------------------------------------
// A consumer that holds each new output, as a view's representation does (a shallow copy that
// it keeps until the next one): the held arrays are never written, in Slice mode the filter
// alternates between two arrays of its own (Volume modes: no spare copy of a volume is kept),
// and without a consumer it rewrites one array in place.
void TestHeldArraysAreNeverWritten()
{
  const int ext[6] = { 0, 30, 0, 26, 0, 6 };
  for (int mode : { vtkFisheyeSliceFilter::OUTPUT_SLICE, vtkFisheyeSliceFilter::OUTPUT_VOLUME,
         vtkFisheyeSliceFilter::OUTPUT_SLICE_IN_VOLUME })
  {
    for (int type : { VTK_UNSIGNED_SHORT, VTK_FLOAT })
    {
      const std::string what =
        std::string(vtkImageScalarTypeNameMacro(type)) + ", mode " + std::to_string(mode);
      auto input = MakeInput(ext, type, 1, type == VTK_FLOAT);
      vtkNew<vtkFisheyeSliceFilter> f;
      f->SetInputData(input);
      Configure(
        f, vtkFisheyeSliceFilter::SLICE_XZ, mode, vtkFisheyeSliceFilter::INTERPOLATION_LINEAR);

      vtkSmartPointer<vtkImageData> held; // the "representation"
      vtkSmartPointer<vtkImageData> heldValues;
      vtkWeakPointer<vtkDataArray> seen[2];
      bool alternates = true;
      for (int move = 0; move < 8; ++move)
      {
        SetLens(f, 1.5 * move, 0.5 * move);
        if (move == 5)
        {
          f->SetSliceIndex(4); // a slice change in between (Slice in Volume restores one)
        }
        f->Update();
        vtkImageData* out = f->GetOutput();
        vtkDataArray* scalars = out->GetPointData()->GetScalars();
        const std::string step = what + ", move " + std::to_string(move);
        if (held)
        {
          Check(held->GetPointData()->GetScalars() != scalars,
            step + ": the held array is not the new output's");
          CheckNear(OutputDifference(held, heldValues), 0.0, 0.0,
            step + ": the held output's values are unchanged");
          CheckAllRangeCaches(held, step + ", held output");
        }
        CheckNear(OutputDifference(out, FreshOutput(input, f)), 0.0, 0.0,
          step + ": output == a fresh filter's");
        CheckAllRangeCaches(out, step);
        if (move < 2)
        {
          seen[move] = scalars;
        }
        else
        {
          alternates = alternates && seen[0] && seen[1] &&
            (scalars == seen[0].GetPointer() || scalars == seen[1].GetPointer());
        }
        held = vtkSmartPointer<vtkImageData>::New();
        held->ShallowCopy(out);
        heldValues = vtkSmartPointer<vtkImageData>::New();
        heldValues->DeepCopy(out);
      }
      if (mode == vtkFisheyeSliceFilter::OUTPUT_SLICE)
      {
        Check(alternates, what + ": with a consumer, the filter alternates between two arrays");
      }
      else
      {
        std::ostringstream printed;
        f->Print(printed);
        Check(printed.str().find("current, 0 spare") != std::string::npos,
          what + ": with a consumer, no spare volume kept (PrintSelf)");
      }

      // No consumer: the one array is rewritten in place.
      held = nullptr;
      f->Update();
      vtkDataArray* first = f->GetOutput()->GetPointData()->GetScalars();
      bool inPlace = true;
      for (int move = 0; move < 4; ++move)
      {
        SetLens(f, -1.0 * move, 1.0 * move);
        f->Update();
        inPlace = inPlace && f->GetOutput()->GetPointData()->GetScalars() == first;
        CheckAllRangeCaches(f->GetOutput(), what + ", no consumer, move " + std::to_string(move));
      }
      Check(inPlace, what + ": without a consumer, one array is rewritten in place");
      CheckNear(OutputDifference(f->GetOutput(), FreshOutput(input, f)), 0.0, 0.0,
        what + ", no consumer: output == a fresh filter's");

      // A user keeps an array itself (not the data set): that one is left alone too.
      vtkSmartPointer<vtkDataArray> kept = f->GetOutput()->GetPointData()->GetScalars();
      vtkSmartPointer<vtkDataArray> keptValues =
        vtkSmartPointer<vtkDataArray>::Take(kept->NewInstance());
      keptValues->DeepCopy(kept);
      SetLens(f, 4.0, 4.0);
      f->Update();
      Check(f->GetOutput()->GetPointData()->GetScalars() != kept,
        what + ": a kept array is not reused");
      CheckNear(MaxDifference(kept, keptValues), 0.0, 0.0, what + ": a kept array is unchanged");

      // Lens off releases the filter's arrays (the output is the input's).
      f->SetLensEnabled(0);
      f->Update();
      std::ostringstream printed;
      f->Print(printed);
      Check(printed.str().find("OutputArrays: 0 current, 0 spare") != std::string::npos,
        what + ": LensEnabled 0 keeps no arrays (PrintSelf)");
    }
  }
}
}

int main()
{
  TestRangeCachesEverywhere();
  TestCachesFollowTheInput();
  TestHeldArraysAreNeverWritten();
  std::cout << Failures() << " failed checks" << std::endl;
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
