// Bad input: every case gives an error or warning that names the property, a defined output
// (the unwarped slice, or an empty image for an empty input), no crash, and an untouched input.
#include "FisheyeTestUtilities.h"

#include "vtkCellData.h"
#include "vtkFisheyeSliceFilter.h"
#include "vtkFloatArray.h"
#include "vtkSOADataArrayTemplate.h"
#include "vtkStringArray.h"

#include <cstdlib>
#include <limits>

using namespace FisheyeTest;

namespace
{
const int Ext[6] = { 0, 49, 0, 39, 0, 9 };
const double Origin[3] = { 0, 0, 0 };
const double Spacing[3] = { 1, 1, 1 };

struct Outcome
{
  vtkSmartPointer<vtkImageData> Output;
  vtkSmartPointer<MessageLog> Log;
};

Outcome Run(vtkImageData* input, const std::function<void(vtkFisheyeSliceFilter*)>& configure)
{
  vtkNew<vtkFisheyeSliceFilter> filter;
  Outcome o;
  o.Log = Listen(filter);
  filter->SetInputData(input);
  configure(filter);
  filter->Update();
  o.Output = vtkSmartPointer<vtkImageData>::New();
  o.Output->ShallowCopy(filter->GetOutput());
  return o;
}

// The output is exactly the input's XY slice k.
bool IsUnwarpedSlice(vtkImageData* input, vtkImageData* output, int k)
{
  int e[6];
  output->GetExtent(e);
  if (e[4] != k || e[5] != k || e[0] != Ext[0] || e[1] != Ext[1] || e[2] != Ext[2] ||
    e[3] != Ext[3] || !output->GetPointData()->GetScalars())
  {
    return false;
  }
  for (int j = e[2]; j <= e[3]; ++j)
    for (int i = e[0]; i <= e[1]; ++i)
      if (Value(input, i, j, k) != Value(output, i, j, k))
        return false;
  return true;
}

void ExpectError(vtkImageData* input, const std::string& what, const std::string& property,
  const std::function<void(vtkFisheyeSliceFilter*)>& configure)
{
  Outcome o = Run(input, configure);
  Check(o.Log->ErrorMentions(property), what + ": an error names " + property);
  Check(IsUnwarpedSlice(input, o.Output, 4), what + ": output is the unwarped slice");
}

void TestBadLensParameters(vtkImageData* input)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto lens = [](vtkFisheyeSliceFilter* f, double cx, double cy, double r, double ri)
  {
    f->SetSliceIndex(4);
    f->SetCenter(cx, cy, 0);
    f->SetRadius(r);
    f->SetInnerRadius(ri);
  };
  ExpectError(
    input, "NaN centre", "Center", [&](vtkFisheyeSliceFilter* f) { lens(f, nan, 20, 8, 6); });
  ExpectError(
    input, "infinite centre", "Center", [&](vtkFisheyeSliceFilter* f) { lens(f, 25, inf, 8, 6); });
  ExpectError(input, "NaN centre along the normal", "Center",
    [&](vtkFisheyeSliceFilter* f)
    {
      lens(f, 25, 20, 8, 6);
      f->SetCenter(25, 20, nan);
    });
  ExpectError(
    input, "radius 0", "Radius", [&](vtkFisheyeSliceFilter* f) { lens(f, 25, 20, 0, 0); });
  ExpectError(
    input, "negative radius", "Radius", [&](vtkFisheyeSliceFilter* f) { lens(f, 25, 20, -5, 1); });
  ExpectError(
    input, "NaN radius", "Radius", [&](vtkFisheyeSliceFilter* f) { lens(f, 25, 20, nan, 1); });
  ExpectError(input, "inner radius > radius", "InnerRadius",
    [&](vtkFisheyeSliceFilter* f) { lens(f, 25, 20, 8, 9); });
  ExpectError(input, "inner radius 0", "InnerRadius",
    [&](vtkFisheyeSliceFilter* f) { lens(f, 25, 20, 8, 0); });
  ExpectError(input, "infinite inner radius", "InnerRadius",
    [&](vtkFisheyeSliceFilter* f) { lens(f, 25, 20, 8, inf); });

  // The radial profiles: InnerRadius is the flat top (< Radius), Magnification must be finite
  // (the setter clamps finite values to [1, 16]; NaN passes the clamp and is reported).
  for (int profile :
    { vtkFisheyeSliceFilter::PROFILE_LINEAR, vtkFisheyeSliceFilter::PROFILE_GAUSSIAN })
  {
    const std::string name = vtkFisheyeLensConstants::GetProfileName(profile);
    ExpectError(input, name + ": inner radius == radius", "InnerRadius",
      [&](vtkFisheyeSliceFilter* f)
      {
        lens(f, 25, 20, 8, 8);
        f->SetProfile(profile);
      });
  }
  for (int profile : { vtkFisheyeSliceFilter::PROFILE_LINEAR,
         vtkFisheyeSliceFilter::PROFILE_GAUSSIAN, vtkFisheyeSliceFilter::PROFILE_SARKAR_BROWN })
  {
    const std::string name = vtkFisheyeLensConstants::GetProfileName(profile);
    ExpectError(input, name + ": NaN magnification", "Magnification",
      [&](vtkFisheyeSliceFilter* f)
      {
        lens(f, 25, 20, 8, 6);
        f->SetProfile(profile);
        f->SetMagnification(nan);
      });
  }
  {
    vtkNew<vtkFisheyeSliceFilter> f;
    f->SetMagnification(0.2);
    Check(f->GetMagnification() == 1.0, "Magnification below 1 clamped to 1");
    f->SetMagnification(100.0);
    Check(f->GetMagnification() == 16.0, "Magnification above 16 clamped to 16");
    f->SetProfile(9);
    Check(f->GetProfile() == vtkFisheyeSliceFilter::PROFILE_SARKAR_BROWN, "Profile clamped");
  }

  // Lens entirely off the slice: a warning, the unwarped slice.
  Outcome off = Run(input, [&](vtkFisheyeSliceFilter* f) { lens(f, 200, 20, 8, 6); });
  Check(off.Log->WarningMentions("Center") && off.Log->Errors.empty(),
    "lens off the slice: a warning names Center");
  Check(IsUnwarpedSlice(input, off.Output, 4), "lens off the slice: unwarped slice");
  // Partly off the slice is a valid lens: no message, a warped slice.
  Outcome edge = Run(input, [&](vtkFisheyeSliceFilter* f) { lens(f, 52, 20, 8, 6); });
  Check(edge.Log->Errors.empty() && edge.Log->Warnings.empty(), "lens over the edge: no message");
  Check(!IsUnwarpedSlice(input, edge.Output, 4), "lens over the edge: warped");

  // Slice index out of range: clamped with a warning naming SliceIndex.
  for (int index : { 1000, -3 })
  {
    Outcome o = Run(input,
      [&](vtkFisheyeSliceFilter* f)
      {
        lens(f, 25, 20, 8, 6);
        f->SetSliceIndex(index);
      });
    const int expected = index > 0 ? 9 : 0;
    int e[6];
    o.Output->GetExtent(e);
    Check(o.Log->WarningMentions("SliceIndex"), "slice " + std::to_string(index) + ": warning");
    Check(e[4] == expected && e[5] == expected,
      "slice " + std::to_string(index) + " clamped to " + std::to_string(expected));
  }
}

void TestEmptyAndTwoDimensionalInput()
{
  auto empty = vtkSmartPointer<vtkImageData>::New();
  Outcome o = Run(empty, [](vtkFisheyeSliceFilter*) {});
  Check(o.Log->WarningMentions("empty"), "empty input: warning");
  Check(o.Output->GetNumberOfPoints() == 0, "empty input: empty output");

  // A 2D XY image asked for a YZ or XZ slice: error naming SliceOrientation, input slice out.
  const int ext2d[6] = { 0, 29, 0, 19, 0, 0 };
  auto flat = MakeImage(ext2d, Origin, Spacing, VTK_FLOAT, 1, Pattern);
  for (int orientation : { vtkFisheyeSliceFilter::SLICE_YZ, vtkFisheyeSliceFilter::SLICE_XZ })
  {
    Outcome f =
      Run(flat, [&](vtkFisheyeSliceFilter* filter) { filter->SetSliceOrientation(orientation); });
    const std::string name = orientation == vtkFisheyeSliceFilter::SLICE_YZ ? "YZ" : "XZ";
    Check(f.Log->ErrorMentions("SliceOrientation"), "2D input, " + name + ": error");
    Check(f.Output->GetNumberOfPoints() > 0 && f.Output->GetPointData()->GetScalars() != nullptr,
      "2D input, " + name + ": defined (unwarped) output");
  }
  Outcome xy = Run(flat, [](vtkFisheyeSliceFilter*) {});
  Check(xy.Log->Errors.empty() && xy.Log->Warnings.empty(), "2D input, XY: no message");
  Check(xy.Output->GetNumberOfPoints() == 30 * 20, "2D input, XY: the slice");
}

void TestUnusualArrays(vtkImageData* input)
{
  // A string array, cell data, and an SOA float copy of the scalars.
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(input);
  vtkNew<vtkStringArray> names;
  names->SetName("names");
  names->SetNumberOfValues(image->GetNumberOfPoints());
  image->GetPointData()->AddArray(names);
  vtkNew<vtkFloatArray> cells;
  cells->SetName("cellvalues");
  cells->SetNumberOfTuples(image->GetNumberOfCells());
  cells->FillValue(1.0f);
  image->GetCellData()->AddArray(cells);
  vtkNew<vtkSOADataArrayTemplate<float>> soa;
  soa->SetName("soa");
  soa->SetNumberOfComponents(1);
  soa->SetNumberOfTuples(image->GetNumberOfPoints());
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  for (vtkIdType t = 0; t < image->GetNumberOfPoints(); ++t)
  {
    soa->SetTypedComponent(t, 0, static_cast<float>(scalars->GetComponent(t, 0)));
  }
  image->GetPointData()->AddArray(soa);

  Outcome o = Run(image,
    [](vtkFisheyeSliceFilter* f)
    {
      f->SetSliceIndex(4);
      f->SetCenter(25, 20, 0);
      f->SetRadius(10);
      f->SetInnerRadius(7);
    });
  Check(o.Log->WarningMentions("names"), "string array: warning names it");
  Check(o.Output->GetPointData()->GetAbstractArray("names") == nullptr, "string array dropped");
  Check(o.Log->WarningMentions("cell data"), "cell data: warning");
  Check(o.Output->GetCellData()->GetNumberOfArrays() == 0, "cell data dropped");
  vtkDataArray* warpedSoa = o.Output->GetPointData()->GetArray("soa");
  vtkDataArray* warped = o.Output->GetPointData()->GetArray("values");
  if (Check(warpedSoa && warped, "SOA and AOS arrays in the output"))
  {
    // The AOS path interpolates floats in single precision, the generic path in double.
    CheckNear(MaxDifference(warpedSoa, warped), 0.0, 0.05, "SOA array warped like its AOS copy");
    Check(MaxDifference(warped, nullptr) == INFINITY, "MaxDifference sanity");
  }
}
}

int main()
{
  auto input = MakeImage(Ext, Origin, Spacing, VTK_FLOAT, 1, Pattern);
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->DeepCopy(input);
  TestBadLensParameters(input);
  TestEmptyAndTwoDimensionalInput();
  TestUnusualArrays(input);
  CheckNear(MaxDifference(input->GetPointData()->GetScalars(), copy->GetPointData()->GetScalars()),
    0.0, 0.0, "input never modified");
  std::cout << Failures() << " failed checks" << std::endl;
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
