// vtkFisheyeSliceFilter behaviour: defaults from the input, identity at Ri == R, the same lens
// in XY / YZ / XZ (axis-permuted volumes), centre magnification, agreement with an independent
// vtkImageReslice + vtkThinPlateSplineTransform reference, array types and components, Volume
// and Slice in Volume modes, pass-through, update extent, and an untouched input.
#include "FisheyeTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkFisheyeLensLandmarks.h"
#include "vtkFisheyeSliceFilter.h"
#include "vtkFisheyeSliceFrame.h"
#include "vtkFloatArray.h"
#include "vtkImageReslice.h"
#include "vtkIntArray.h"
#include "vtkPoints.h"
#include "vtkRTAnalyticSource.h"
#include "vtkThinPlateSplineTransform.h"

#include <cstdlib>
#include <limits>
#include <sstream>

using namespace FisheyeTest;

namespace
{
struct Lens
{
  int Orientation = vtkFisheyeSliceFilter::SLICE_XY;
  int Slice = 0;
  double Center[3] = { 0, 0, 0 };
  double Radius = 10;
  double InnerRadius = 8;
  int Interpolation = vtkFisheyeSliceFilter::INTERPOLATION_LINEAR;
  int Mode = vtkFisheyeSliceFilter::OUTPUT_SLICE;
};

vtkSmartPointer<vtkImageData> Run(vtkImageData* input, const Lens& lens)
{
  vtkNew<vtkFisheyeSliceFilter> filter;
  filter->SetInputData(input);
  filter->SetSliceOrientation(lens.Orientation);
  filter->SetSliceIndex(lens.Slice);
  filter->SetCenter(lens.Center);
  filter->SetRadius(lens.Radius);
  filter->SetInnerRadius(lens.InnerRadius);
  filter->SetInterpolation(lens.Interpolation);
  filter->SetOutputMode(lens.Mode);
  filter->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->ShallowCopy(filter->GetOutput());
  return out;
}

// Max |out - input| over the slice of `input` at `slice` along the orientation's normal.
double SliceDifference(vtkImageData* input, vtkImageData* output, int orientation, int slice)
{
  int u, v, n;
  vtkFisheyeSliceFrame::GetAxes(orientation, u, v, n);
  int e[6];
  output->GetExtent(e);
  if (e[2 * n] != slice || e[2 * n + 1] != slice)
  {
    return INFINITY;
  }
  double m = 0.0;
  const int nc = input->GetPointData()->GetScalars()->GetNumberOfComponents();
  for (int k = e[4]; k <= e[5]; ++k)
    for (int j = e[2]; j <= e[3]; ++j)
      for (int i = e[0]; i <= e[1]; ++i)
        for (int c = 0; c < nc; ++c)
          m = std::max(m, std::abs(Value(input, i, j, k, c) - Value(output, i, j, k, c)));
  return m;
}

void TestDefaults()
{
  const int ext[6] = { 0, 119, -5, 4, 3, 82 }; // y range [-5, 4]: middle floor(-0.5) = -1
  const double origin[3] = { 5, -1, 2 };
  const double spacing[3] = { 0.5, 2.0, 0.25 };
  auto image = MakeImage(ext, origin, spacing, VTK_FLOAT, 1, Pattern);
  vtkNew<vtkFisheyeSliceFilter> f;
  f->SetInputData(image);
  f->SetSliceOrientationToXZ();
  f->UpdateInformation();
  Check(f->GetSliceIndexRange()[0] == -5 && f->GetSliceIndexRange()[1] == 4, "XZ slice range");
  // px = min(0.5, 0.25) = 0.25; sides 119 * 0.5 = 59.5 and 79 * 0.25 = 19.75.
  const double R = std::min(80 * 0.25, 0.4 * 19.75);
  CheckNear(f->GetRadiusDefault()[0], R, 1e-12, "XZ default radius");
  CheckNear(f->GetInnerRadiusDefault()[0], R * 70 / 80, 1e-12, "XZ default inner radius");
  const double* b = f->GetInputBounds();
  CheckNear(b[0], 5, 0, "bounds xmin");
  CheckNear(b[1], 5 + 119 * 0.5, 1e-12, "bounds xmax");
  CheckNear(b[2], -11, 1e-12, "bounds ymin");
  CheckNear(b[5], 2 + 82 * 0.25, 1e-12, "bounds zmax");
  f->Update();
  int oe[6];
  f->GetOutput()->GetExtent(oe);
  Check(oe[2] == -1 && oe[3] == -1 && oe[0] == 0 && oe[1] == 119 && oe[4] == 3 && oe[5] == 82,
    "default XZ output is the middle slice -1");

  // The static defaults (what ParaView's panel takes on an orientation edit) are the filter's.
  int defaultSlice = 0;
  double defaultCenter[3] = { 0, 0, 0 }, defaultR = 0, defaultRi = 0;
  Check(vtkFisheyeSliceFilter::GetLensDefaults(vtkFisheyeSliceFilter::SLICE_XZ, ext, origin,
          spacing, defaultSlice, defaultCenter, defaultR, defaultRi),
    "GetLensDefaults on a non-empty extent");
  Check(defaultSlice == -1, "GetLensDefaults XZ slice -1");
  CheckNear(defaultCenter[0], 5 + 0.5 * 119 * 0.5, 1e-12, "GetLensDefaults XZ centre x");
  CheckNear(defaultCenter[1], -1 + -1 * 2.0, 1e-12, "GetLensDefaults XZ centre y (slice -1)");
  CheckNear(defaultCenter[2], 2 + 0.5 * (3 + 82) * 0.25, 1e-12, "GetLensDefaults XZ centre z");
  CheckNear(defaultR, f->GetRadiusDefault()[0], 0, "GetLensDefaults radius == RadiusDefault");
  CheckNear(defaultRi, f->GetInnerRadiusDefault()[0], 0, "GetLensDefaults Ri == default");
  Check(vtkFisheyeSliceFilter::GetLensDefaults(vtkFisheyeSliceFilter::SLICE_YZ, ext, origin,
          spacing, defaultSlice, defaultCenter, defaultR, defaultRi) &&
      defaultSlice == 59 && std::abs(defaultCenter[0] - (5 + 59 * 0.5)) < 1e-12 &&
      std::abs(defaultR - std::min(80 * 0.25, 0.4 * 18.0)) < 1e-12,
    "GetLensDefaults YZ: slice 59, x on it, R from the 18 x 19.75 slice");
  const int empty[6] = { 0, -1, 0, 0, 0, 0 };
  Check(!vtkFisheyeSliceFilter::GetLensDefaults(
          0, empty, origin, spacing, defaultSlice, defaultCenter, defaultR, defaultRi),
    "GetLensDefaults on an empty extent: false");

  // Defaults equal the explicit values they stand for.
  Lens lens;
  lens.Orientation = vtkFisheyeSliceFilter::SLICE_XZ;
  lens.Slice = -1;
  for (int a = 0; a < 3; ++a)
  {
    lens.Center[a] = 0.5 * (b[2 * a] + b[2 * a + 1]);
  }
  lens.Radius = R;
  lens.InnerRadius = R * 70 / 80;
  auto explicitOut = Run(image, lens);
  CheckNear(MaxDifference(f->GetOutput()->GetPointData()->GetScalars(),
              explicitOut->GetPointData()->GetScalars()),
    0.0, 0.0, "defaults == explicit defaults");
  Check(SliceDifference(image, explicitOut, lens.Orientation, -1) > 100,
    "the default lens changes the slice");

  // XY on the same input: slice range [3, 82] -> 42; px 0.5, sides 59.5 and 18 -> R = 7.2.
  f->SetSliceOrientationToXY();
  f->UpdateInformation();
  Check(f->GetSliceIndexRange()[0] == 3 && f->GetSliceIndexRange()[1] == 82, "XY slice range");
  CheckNear(f->GetRadiusDefault()[0], std::min(80 * 0.5, 0.4 * 18.0), 1e-12, "XY default R");
  f->Update();
  f->GetOutput()->GetExtent(oe);
  Check(oe[4] == 42 && oe[5] == 42, "default XY output is the middle slice 42");
  Check(f->GetOutput()->GetOrigin()[2] == 2 && f->GetOutput()->GetSpacing()[2] == 0.25,
    "slice keeps the input's origin and spacing");
}

void TestIdentityWhenInnerRadiusEqualsRadius()
{
  const int ext[6] = { 0, 79, 0, 59, 0, 9 };
  const double origin[3] = { 3, -2, 1 };
  const double spacing[3] = { 1, 1.5, 2 };
  for (int type : { VTK_UNSIGNED_SHORT, VTK_FLOAT })
  {
    auto image = MakeImage(ext, origin, spacing, type, 1, Pattern);
    for (int o = 0; o < 3; ++o)
    {
      Lens lens;
      lens.Orientation = o;
      lens.Slice = 4;
      lens.Center[0] = 40;
      lens.Center[1] = 40;
      lens.Center[2] = 10;
      lens.Radius = lens.InnerRadius = 20;
      auto out = Run(image, lens);
      CheckNear(SliceDifference(image, out, o, 4), 0.0, type == VTK_FLOAT ? 1e-3 : 0.0,
        std::string("Ri == R is the identity, ") + vtkFisheyeSliceFrame::GetOrientationName(o) +
          (type == VTK_FLOAT ? " float" : " uint16"));
    }
  }
}

void TestAxisPermutation()
{
  const int dims[3] = { 40, 50, 60 };
  const double spacing[3] = { 0.7, 1.1, 1.3 };
  const double origin[3] = { 1, 2, 3 };
  const int ext[6] = { 0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1 };
  auto a = MakeImage(ext, origin, spacing, VTK_DOUBLE, 1, Pattern);
  const double center[3] = { 14.2, 31.7, 40.3 };
  for (int o : { vtkFisheyeSliceFilter::SLICE_YZ, vtkFisheyeSliceFilter::SLICE_XZ,
         vtkFisheyeSliceFilter::SLICE_XY })
  {
    int ax[3];
    vtkFisheyeSliceFrame::GetAxes(o, ax[0], ax[1], ax[2]);
    // B's x, y, z are A's u, v, normal: A's slice in orientation o is B's XY slice.
    const int bext[6] = { 0, dims[ax[0]] - 1, 0, dims[ax[1]] - 1, 0, dims[ax[2]] - 1 };
    const double bs[3] = { spacing[ax[0]], spacing[ax[1]], spacing[ax[2]] };
    const double bo[3] = { origin[ax[0]], origin[ax[1]], origin[ax[2]] };
    auto b = MakeImage(bext, bo, bs, VTK_DOUBLE, 1,
      [&](int i, int j, int k, int)
      {
        int idx[3];
        idx[ax[0]] = i;
        idx[ax[1]] = j;
        idx[ax[2]] = k;
        return Value(a, idx[0], idx[1], idx[2]);
      });
    Lens la;
    la.Orientation = o;
    la.Slice = 17;
    std::copy(center, center + 3, la.Center);
    la.Radius = 8;
    la.InnerRadius = 5.5;
    Lens lb = la;
    lb.Orientation = vtkFisheyeSliceFilter::SLICE_XY;
    for (int c = 0; c < 3; ++c)
    {
      lb.Center[c] = center[ax[c]];
    }
    auto outA = Run(a, la);
    auto outB = Run(b, lb);
    double worst = 0.0, changed = 0.0;
    for (int j = 0; j < dims[ax[1]]; ++j)
    {
      for (int i = 0; i < dims[ax[0]]; ++i)
      {
        int idx[3];
        idx[ax[0]] = i;
        idx[ax[1]] = j;
        idx[ax[2]] = 17;
        const double va = Value(outA, idx[0], idx[1], idx[2]);
        worst = std::max(worst, std::abs(va - Value(outB, i, j, 17)));
        changed = std::max(changed, std::abs(va - Value(a, idx[0], idx[1], idx[2])));
      }
    }
    const std::string name = vtkFisheyeSliceFrame::GetOrientationName(o);
    CheckNear(worst, 0.0, 1e-6, name + " lens == XY lens on the axis-permuted volume");
    Check(changed > 100.0, name + " lens changes the slice");
  }
}

// Centre magnification from a coordinate ramp: the output's value is the sampled position.
double CentreMagnification(double radius, double innerRadius, int size)
{
  const int ext[6] = { 0, size - 1, 0, size - 1, 0, 0 };
  const double origin[3] = { 0, 0, 0 };
  const double spacing[3] = { 1, 1, 1 };
  auto ramp = MakeImage(
    ext, origin, spacing, VTK_DOUBLE, 2, [](int i, int j, int, int c) { return c ? j : i; });
  Lens lens;
  const int m = size / 2;
  lens.Center[0] = lens.Center[1] = m;
  lens.Radius = radius;
  lens.InnerRadius = innerRadius;
  auto out = Run(ramp, lens);
  const double du = Value(out, m + 1, m, 0, 0) - Value(out, m - 1, m, 0, 0);
  const double dv = Value(out, m, m + 1, 0, 1) - Value(out, m, m - 1, 0, 1);
  return 0.5 * (2.0 / du + 2.0 / dv);
}

void TestMagnification()
{
  double previous = CentreMagnification(30, 30, 121);
  CheckNear(previous, 1.0, 1e-6, "magnification at Ri == R");
  for (double ri : { 28.0, 25.0, 22.0, 19.0 })
  {
    const double mag = CentreMagnification(30, ri, 121);
    std::cout << "centre magnification R 30, Ri " << ri << ": " << mag << std::endl;
    Check(mag > 1.0 && mag > previous + 0.01,
      "magnification grows as Ri shrinks (Ri " + std::to_string(ri) + ")");
    previous = mag;
  }
  const double thesis = CentreMagnification(80, 70, 512);
  std::cout << "centre magnification of the thesis default (R 80 px, Ri 70 px): " << thesis
            << std::endl;
  Check(thesis > 1.3 && thesis < 2.0, "thesis default magnifies about 1.6x at the centre");
}

// The filter against vtkImageReslice + vtkThinPlateSplineTransform on the same landmarks.
void TestAgainstResliceReference()
{
  const int ext[6] = { 0, 149, 0, 119, 0, 0 };
  const double origin[3] = { -20, 10, 0 };
  const double spacing[3] = { 0.9, 1.2, 1.0 };
  auto image = MakeImage(ext, origin, spacing, VTK_FLOAT, 1, Pattern);
  Lens lens;
  lens.Center[0] = origin[0] + 70 * spacing[0];
  lens.Center[1] = origin[1] + 55 * spacing[1];
  lens.Radius = 30;
  lens.InnerRadius = 24;

  const vtkFisheyeSliceFrame frame(vtkFisheyeSliceFrame::XY, ext, origin, spacing);
  vtkFisheyeLensLandmarks lm;
  lm.Compute(frame, lens.Center[0], lens.Center[1], lens.Radius, lens.InnerRadius);
  vtkNew<vtkPoints> src, dst;
  for (int i = 0; i < vtkFisheyeLensLandmarks::NumberOfLandmarks; ++i)
  {
    src->InsertNextPoint(lm.GetSource(i)[0], lm.GetSource(i)[1], 0.0);
    dst->InsertNextPoint(lm.GetTarget(i)[0], lm.GetTarget(i)[1], 0.0);
  }
  vtkNew<vtkThinPlateSplineTransform> tps;
  tps->SetBasisToR2LogR();
  tps->SetSigma(1.0);
  tps->SetSourceLandmarks(src);
  tps->SetTargetLandmarks(dst);

  for (int interpolation :
    { vtkFisheyeSliceFilter::INTERPOLATION_LINEAR, vtkFisheyeSliceFilter::INTERPOLATION_CUBIC })
  {
    vtkNew<vtkImageReslice> reslice;
    reslice->SetInputData(image);
    reslice->SetResliceTransform(tps);
    reslice->SetBackgroundLevel(std::numeric_limits<double>::quiet_NaN());
    if (interpolation == vtkFisheyeSliceFilter::INTERPOLATION_LINEAR)
    {
      reslice->SetInterpolationModeToLinear();
    }
    else
    {
      reslice->SetInterpolationModeToCubic();
    }
    reslice->Update();
    vtkImageData* ref = reslice->GetOutput();
    lens.Interpolation = interpolation;
    auto out = Run(image, lens);

    // Within what a 0.05 px displacement error allows for the image's local steepness.
    int compared = 0, bad = 0;
    double worst = 0.0;
    for (int j = 2; j < 118; ++j)
    {
      for (int i = 2; i < 148; ++i)
      {
        const double r = Value(ref, i, j, 0);
        if (!std::isfinite(r))
        {
          continue;
        }
        // The steepest pixel step around where the reference samples the input.
        double world[3] = { origin[0] + i * spacing[0], origin[1] + j * spacing[1], 0.0 };
        tps->TransformPoint(world, world);
        const int si = static_cast<int>(std::floor((world[0] - origin[0]) / spacing[0]));
        const int sj = static_cast<int>(std::floor((world[1] - origin[1]) / spacing[1]));
        double g = 0.0;
        for (int b = std::max(0, sj - 1); b <= std::min(118, sj + 2); ++b)
        {
          for (int a = std::max(0, si - 1); a <= std::min(148, si + 2); ++a)
          {
            g = std::max({ g, std::abs(Value(image, a + 1, b, 0) - Value(image, a, b, 0)),
              std::abs(Value(image, a, b + 1, 0) - Value(image, a, b, 0)) });
          }
        }
        const double tolerance = 0.05 * std::sqrt(2.0) * g + 0.5;
        const double d = std::abs(Value(out, i, j, 0) - r);
        worst = std::max(worst, d);
        ++compared;
        bad += d > tolerance;
      }
    }
    const std::string name =
      interpolation == vtkFisheyeSliceFilter::INTERPOLATION_LINEAR ? "linear" : "cubic";
    std::cout << name << " vs reslice reference: " << compared << " pixels, max |diff| " << worst
              << std::endl;
    Check(compared > 15000, name + ": reference covers the slice");
    Check(bad == 0, name + ": " + std::to_string(bad) + " pixels differ from the reference");
  }
}

void TestTypesAndComponents()
{
  const int ext[6] = { 0, 63, 0, 47, 0, 2 };
  const double origin[3] = { 0, 0, 0 };
  const double spacing[3] = { 1, 1, 1 };
  Lens lens;
  lens.Slice = 1;
  lens.Center[0] = 30;
  lens.Center[1] = 22;
  lens.Radius = 15;
  lens.InnerRadius = 10;
  const struct
  {
    int Type;
    int Components;
    double Scale, Offset, Tolerance;
  } cases[] = { { VTK_UNSIGNED_CHAR, 1, 0.004, 20, 1 }, { VTK_UNSIGNED_CHAR, 3, 0.004, 20, 1 },
    { VTK_SHORT, 1, 1.0, -30000, 1 }, { VTK_UNSIGNED_SHORT, 1, 1.0, 0, 1 },
    { VTK_FLOAT, 1, 1.0, 0, 0.02 }, { VTK_FLOAT, 3, 1.0, 0, 0.02 }, { VTK_DOUBLE, 1, 1.0, 0, 1e-9 },
    { VTK_SIGNED_CHAR, 1, 0.004, -110, 1 }, { VTK_LONG_LONG, 2, 3.0, -5, 1 },
    { VTK_UNSIGNED_INT, 1, 2.0, 0, 1 } };
  for (const auto& tc : cases)
  {
    const auto f = [&](int i, int j, int k, int c)
    { return tc.Offset + tc.Scale * Pattern(i, j, k, c); };
    auto image = MakeImage(ext, origin, spacing, tc.Type, tc.Components, f);
    vtkNew<vtkIntArray> other;
    other->SetName("labels");
    other->SetNumberOfTuples(image->GetNumberOfPoints());
    for (vtkIdType t = 0; t < image->GetNumberOfPoints(); ++t)
    {
      other->SetValue(t, static_cast<int>(t % 7));
    }
    image->GetPointData()->AddArray(other);
    auto reference = MakeImage(ext, origin, spacing, VTK_DOUBLE, tc.Components, f);
    auto out = Run(image, lens);
    auto ref = Run(reference, lens);
    vtkDataArray* scalars = out->GetPointData()->GetScalars();
    const std::string name =
      std::string(vtkImageScalarTypeNameMacro(tc.Type)) + " x" + std::to_string(tc.Components);
    if (!Check(scalars != nullptr && scalars->GetName() == std::string("values"),
          name + ": active scalars stay active"))
    {
      continue;
    }
    Check(scalars->GetDataType() == tc.Type, name + ": type kept");
    Check(scalars->GetNumberOfComponents() == tc.Components, name + ": components kept");
    Check(out->GetPointData()->GetArray("labels") != nullptr &&
        out->GetPointData()->GetArray("labels")->GetDataType() == VTK_INT,
      name + ": second array warped too");
    Check(out->GetNumberOfPoints() == 64 * 48, name + ": one slice");
    double worst = 0.0;
    for (vtkIdType t = 0; t < out->GetNumberOfPoints(); ++t)
    {
      for (int c = 0; c < tc.Components; ++c)
      {
        double expected = ref->GetPointData()->GetScalars()->GetComponent(t, c);
        if (tc.Type != VTK_FLOAT && tc.Type != VTK_DOUBLE)
        {
          expected = std::floor(expected + 0.5);
        }
        worst = std::max(worst, std::abs(scalars->GetComponent(t, c) - expected));
      }
    }
    CheckNear(worst, 0.0, tc.Tolerance, name + ": equals the double-precision lens");
  }
}

void TestVolumeModeAndPassThrough()
{
  const int ext[6] = { 0, 59, 0, 29, 0, 39 };
  const double origin[3] = { 1, 1, 1 };
  const double spacing[3] = { 1, 1.2, 0.8 };
  auto image = MakeImage(ext, origin, spacing, VTK_FLOAT, 1, Pattern);
  Lens lens;
  lens.Orientation = vtkFisheyeSliceFilter::SLICE_XZ;
  lens.Center[0] = 30;
  lens.Center[2] = 16;
  lens.Radius = 9;
  lens.InnerRadius = 6;
  lens.Mode = vtkFisheyeSliceFilter::OUTPUT_VOLUME;

  vtkNew<vtkFisheyeSliceFilter> filter;
  filter->SetInputData(image);
  filter->SetSliceOrientation(lens.Orientation);
  filter->SetCenter(lens.Center);
  filter->SetRadius(lens.Radius);
  filter->SetInnerRadius(lens.InnerRadius);
  filter->SetOutputMode(vtkFisheyeSliceFilter::OUTPUT_VOLUME);
  int progressEvents = 0;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&progressEvents);
  progress->SetCallback(
    [](vtkObject*, unsigned long, void* clientData, void*) { ++*static_cast<int*>(clientData); });
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  filter->Update();
  vtkImageData* volume = filter->GetOutput();
  int oe[6];
  volume->GetExtent(oe);
  Check(std::equal(ext, ext + 6, oe), "Volume output extent == input extent");
  Check(progressEvents >= 30,
    "Volume mode reports progress (" + std::to_string(progressEvents) + " events)");
  for (int k : { 0, 13, 29 })
  {
    lens.Mode = vtkFisheyeSliceFilter::OUTPUT_SLICE;
    lens.Slice = k;
    auto slice = Run(image, lens);
    double worst = 0.0;
    for (int z = 0; z <= 39; ++z)
      for (int x = 0; x <= 59; ++x)
        worst = std::max(worst, std::abs(Value(slice, x, k, z) - Value(volume, x, k, z)));
    CheckNear(worst, 0.0, 0.0, "Volume slice " + std::to_string(k) + " == Slice mode");
  }

  // Lens off: Volume passes the input's arrays through shallowly; Slice gives the input slice.
  filter->SetLensEnabled(0);
  filter->Update();
  Check(filter->GetOutput()->GetPointData()->GetScalars() == image->GetPointData()->GetScalars(),
    "LensEnabled 0, Volume: shallow pass-through");
  filter->SetOutputMode(vtkFisheyeSliceFilter::OUTPUT_SLICE);
  filter->SetSliceIndex(7);
  filter->Update();
  CheckNear(SliceDifference(image, filter->GetOutput(), lens.Orientation, 7), 0.0, 0.0,
    "LensEnabled 0, Slice: the input slice");
  Check(filter->GetOutput()->GetNumberOfPoints() == 60 * 40, "LensEnabled 0, Slice: one slice");
}

// Slice in Volume output against its definition: the input everywhere but slice k, and slice k
// equal to the Slice mode output for the same lens. Returns the max difference found.
double SliceInVolumeError(
  vtkImageData* input, vtkImageData* output, Lens lens, int k, const char* array = nullptr)
{
  if (array && !output->GetPointData()->GetArray(array))
  {
    return INFINITY;
  }
  int ie[6], oe[6];
  input->GetExtent(ie);
  output->GetExtent(oe);
  if (!std::equal(ie, ie + 6, oe))
  {
    return INFINITY;
  }
  lens.Mode = vtkFisheyeSliceFilter::OUTPUT_SLICE;
  lens.Slice = k;
  auto slice = Run(input, lens);
  int u, v, n;
  vtkFisheyeSliceFrame::GetAxes(lens.Orientation, u, v, n);
  double worst = 0.0;
  for (int z = ie[4]; z <= ie[5]; ++z)
    for (int y = ie[2]; y <= ie[3]; ++y)
      for (int x = ie[0]; x <= ie[1]; ++x)
      {
        const int ijk[3] = { x, y, z };
        const double expected =
          ijk[n] == k ? Value(slice, x, y, z, 0, array) : Value(input, x, y, z, 0, array);
        worst = std::max(worst, std::abs(Value(output, x, y, z, 0, array) - expected));
      }
  return worst;
}

void TestSliceInVolumeMode()
{
  const int ext[6] = { 0, 39, 0, 29, 0, 19 };
  const double origin[3] = { -2, 1, 0.5 };
  const double spacing[3] = { 1, 1.2, 0.8 };
  for (int o = 0; o < 3; ++o)
  {
    auto image = MakeImage(ext, origin, spacing, VTK_UNSIGNED_SHORT, 1, Pattern);
    const std::string name = vtkFisheyeSliceFrame::GetOrientationName(o);
    int u, v, n;
    vtkFisheyeSliceFrame::GetAxes(o, u, v, n);
    const int last = ext[2 * n + 1];
    Lens lens;
    lens.Orientation = o;
    lens.Mode = vtkFisheyeSliceFilter::OUTPUT_SLICE_IN_VOLUME;
    for (int a = 0; a < 3; ++a)
    {
      lens.Center[a] = origin[a] + 0.5 * (ext[2 * a + 1] - ext[2 * a]) * spacing[a];
    }
    lens.Radius = 6;
    lens.InnerRadius = 4;

    vtkNew<vtkFisheyeSliceFilter> filter;
    filter->SetInputData(image);
    filter->SetSliceOrientation(o);
    filter->SetOutputMode(lens.Mode);
    filter->SetSliceIndex(last / 2);
    filter->SetCenter(lens.Center);
    filter->SetRadius(lens.Radius);
    filter->SetInnerRadius(lens.InnerRadius);
    filter->Update();
    vtkDataArray* out = filter->GetOutput()->GetPointData()->GetScalars();
    Check(out && out != image->GetPointData()->GetScalars(), name + " Slice in Volume: own array");
    CheckNear(SliceInVolumeError(image, filter->GetOutput(), lens, last / 2), 0.0, 0.0,
      name + " Slice in Volume: input + lens on slice " + std::to_string(last / 2));
    Lens sliceLens = lens;
    sliceLens.Mode = vtkFisheyeSliceFilter::OUTPUT_SLICE;
    sliceLens.Slice = last / 2;
    Check(SliceDifference(image, Run(image, sliceLens), o, last / 2) > 100,
      name + " the lens changes the slice (so the checks above can fail)");

    // A lens move (same slice), then another slice: the old slice is the input's again.
    lens.Center[u] += 2.5;
    filter->SetCenter(lens.Center);
    filter->Update();
    CheckNear(SliceInVolumeError(image, filter->GetOutput(), lens, last / 2), 0.0, 0.0,
      name + " Slice in Volume after a lens move");
    for (int k : { 0, last, 3 })
    {
      filter->SetSliceIndex(k);
      filter->Update();
      CheckNear(SliceInVolumeError(image, filter->GetOutput(), lens, k), 0.0, 0.0,
        name + " Slice in Volume after moving to slice " + std::to_string(k));
    }
    Check(filter->GetOutput()->GetPointData()->GetScalars() == out,
      name + " Slice in Volume reuses its array between moves");

    // The input changes: the copy follows it.
    vtkDataArray* in = image->GetPointData()->GetScalars();
    for (vtkIdType t = 0; t < in->GetNumberOfTuples(); t += 7)
    {
      in->SetTuple1(t, 65535 - in->GetTuple1(t));
    }
    in->Modified();
    filter->Update();
    CheckNear(SliceInVolumeError(image, filter->GetOutput(), lens, 3), 0.0, 0.0,
      name + " Slice in Volume after the input changed");

    // Lens off: shallow pass-through; on again: correct again.
    filter->SetLensEnabled(0);
    filter->Update();
    Check(filter->GetOutput()->GetPointData()->GetScalars() == in,
      name + " Slice in Volume, LensEnabled 0: shallow pass-through");
    filter->SetLensEnabled(1);
    filter->SetSliceIndex(1);
    filter->Update();
    CheckNear(SliceInVolumeError(image, filter->GetOutput(), lens, 1), 0.0, 0.0,
      name + " Slice in Volume after LensEnabled 0 then 1");

    // Held elsewhere, the output array is not reused: the held copy keeps what it showed.
    vtkSmartPointer<vtkDataArray> held = filter->GetOutput()->GetPointData()->GetScalars();
    auto heldCopy = vtkSmartPointer<vtkDataArray>::Take(held->NewInstance());
    heldCopy->DeepCopy(held);
    filter->SetSliceIndex(2);
    filter->Update();
    CheckNear(MaxDifference(held, heldCopy), 0.0, 0.0,
      name + " Slice in Volume leaves an array held downstream alone");
    CheckNear(SliceInVolumeError(image, filter->GetOutput(), lens, 2), 0.0, 0.0,
      name + " Slice in Volume with the previous array held downstream");
    std::ostringstream printed;
    filter->Print(printed);
    Check(printed.str().find("SliceInVolume: 1 output array(s) holding the input with slice 2") !=
        std::string::npos,
      name + " PrintSelf reports what the Slice in Volume output holds");
  }
}

// Arrays that are not the active scalars: vtkImageData::PrepareForNewData() frees them before
// each update, and their replacements may get the freed addresses; the copy must not be trusted
// then (it once was: most of the volume was left unwritten).
void TestSliceInVolumeOtherArrays()
{
  const int ext[6] = { 0, 47, 0, 35, 0, 11 };
  const double origin[3] = { 0, 0, 0 };
  const double spacing[3] = { 1, 1, 1 };
  for (bool withScalars : { true, false })
  {
    auto image = MakeImage(ext, origin, spacing, VTK_UNSIGNED_SHORT, 1, Pattern);
    vtkNew<vtkFloatArray> other;
    other->SetName("other");
    other->SetNumberOfTuples(image->GetNumberOfPoints());
    for (vtkIdType t = 0; t < other->GetNumberOfTuples(); ++t)
    {
      other->SetValue(t, static_cast<float>((t * 7919) % 1000));
    }
    if (withScalars)
    {
      image->GetPointData()->AddArray(other);
    }
    else
    {
      image->GetPointData()->Initialize();
      image->GetPointData()->AddArray(other); // the only array, not the active scalars
    }
    const std::string name = withScalars ? "second array" : "only array, not scalars";
    Lens lens;
    lens.Orientation = vtkFisheyeSliceFilter::SLICE_XY;
    lens.Mode = vtkFisheyeSliceFilter::OUTPUT_SLICE_IN_VOLUME;
    lens.Center[0] = 20;
    lens.Center[1] = 18;
    lens.Radius = 9;
    lens.InnerRadius = 6;
    vtkNew<vtkFisheyeSliceFilter> filter;
    filter->SetInputData(image);
    filter->SetOutputMode(lens.Mode);
    filter->SetSliceOrientation(lens.Orientation);
    filter->SetRadius(lens.Radius);
    filter->SetInnerRadius(lens.InnerRadius);
    int k = 5;
    for (int step = 0; step < 6; ++step)
    {
      if (step % 2)
      {
        k = (k + 3) % 12; // a slice change
      }
      else
      {
        lens.Center[0] += 1.5; // a lens move
      }
      filter->SetSliceIndex(k);
      filter->SetCenter(lens.Center);
      filter->Update();
      CheckNear(SliceInVolumeError(image, filter->GetOutput(), lens, k, "other"), 0.0, 0.0,
        "Slice in Volume, " + name + ", update " + std::to_string(step));
    }
  }
}

void TestUpdateExtentAndUntouchedInput()
{
  vtkNew<vtkRTAnalyticSource> source;
  source->SetWholeExtent(0, 63, 0, 47, 0, 31);
  vtkNew<vtkFisheyeSliceFilter> filter;
  filter->SetInputConnection(source->GetOutputPort());
  filter->SetSliceOrientationToXZ();
  filter->SetSliceIndex(20);
  filter->Update();
  int se[6];
  source->GetOutput()->GetExtent(se);
  Check(se[2] == 20 && se[3] == 20 && se[0] == 0 && se[1] == 63 && se[4] == 0 && se[5] == 31,
    "Slice mode asks a streaming source for the one slice only");
  filter->SetOutputMode(vtkFisheyeSliceFilter::OUTPUT_VOLUME);
  filter->Update();
  source->GetOutput()->GetExtent(se);
  Check(se[2] == 0 && se[3] == 47, "Volume mode asks for the whole volume");
  filter->SetOutputMode(vtkFisheyeSliceFilter::OUTPUT_SLICE);
  filter->Update();
  filter->SetOutputMode(vtkFisheyeSliceFilter::OUTPUT_SLICE_IN_VOLUME);
  filter->Update();
  source->GetOutput()->GetExtent(se);
  Check(se[2] == 0 && se[3] == 47 && se[4] == 0 && se[5] == 31,
    "Slice in Volume mode asks for the whole volume");

  const int ext[6] = { 0, 39, 0, 39, 0, 4 };
  const double origin[3] = { 0, 0, 0 };
  const double spacing[3] = { 1, 1, 1 };
  auto image = MakeImage(ext, origin, spacing, VTK_UNSIGNED_SHORT, 1, Pattern);
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->DeepCopy(image);
  const vtkMTimeType mtime = image->GetPointData()->GetScalars()->GetMTime();
  for (int mode : { vtkFisheyeSliceFilter::OUTPUT_SLICE, vtkFisheyeSliceFilter::OUTPUT_VOLUME,
         vtkFisheyeSliceFilter::OUTPUT_SLICE_IN_VOLUME })
  {
    for (int o = 0; o < 3; ++o)
    {
      Lens lens;
      lens.Orientation = o;
      lens.Mode = mode;
      lens.Slice = 2;
      lens.Center[0] = lens.Center[1] = lens.Center[2] = 2; // on the slice in every orientation
      lens.Radius = 2;
      lens.InnerRadius = 1;
      Run(image, lens);
    }
  }
  CheckNear(MaxDifference(image->GetPointData()->GetScalars(), copy->GetPointData()->GetScalars()),
    0.0, 0.0, "input values untouched");
  Check(image->GetPointData()->GetScalars()->GetMTime() == mtime, "input array not modified");
}
}

int main()
{
  TestDefaults();
  TestIdentityWhenInnerRadiusEqualsRadius();
  TestAxisPermutation();
  TestMagnification();
  TestAgainstResliceReference();
  TestTypesAndComponents();
  TestVolumeModeAndPassThrough();
  TestSliceInVolumeMode();
  TestSliceInVolumeOtherArrays();
  TestUpdateExtentAndUntouchedInput();
  std::cout << Failures() << " failed checks" << std::endl;
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
