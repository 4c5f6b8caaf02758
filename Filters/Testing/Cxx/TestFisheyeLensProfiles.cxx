// The lens profiles (issue "local lens profiles and measurement-true output"):
// - the radial profiles' maths: centre magnification, flat top, strictly increasing source radius
//   along every ray, round at any angle, continuity (C0 Linear, C1 Gaussian), exactly the
//   identity at and beyond Radius, row spans equal to the pixels Map() moves, invalid settings
//   named;
// - through vtkFisheyeSliceFilter, for every point array type (NaN and infinities included),
//   interpolation, orientation and output mode: every output point at or beyond Radius is bit
//   for bit the lens-off output (also on the CT-like phantom);
// - FisheyeSourcePoint equals the sampled positions (a ramp whose values are its world
//   coordinates shows them) for every profile including the thesis spline;
//   FisheyeMagnification is Magnification^2 at the centre and exactly 1 outside the lens.
#include "FisheyeTestUtilities.h"

#include "FisheyePhantom.h"
#include "FisheyePhantomImage.h"
#include "vtkDoubleArray.h"
#include "vtkFisheyeLensConstants.h"
#include "vtkFisheyeRadialLensProfile.h"
#include "vtkFisheyeSliceFilter.h"
#include "vtkFisheyeThinPlateSplineProfile.h"
#include "vtkUnsignedShortArray.h"

#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>

using namespace FisheyeTest;
namespace C = vtkFisheyeLensConstants;

namespace
{
const int RadialProfiles[3] = { C::PROFILE_LINEAR, C::PROFILE_GAUSSIAN, C::PROFILE_SARKAR_BROWN };

std::string Name(int profile)
{
  return C::GetProfileName(profile);
}

vtkFisheyeSliceFrame MakeFrame(int nu, int nv, double su, double sv)
{
  const int ext[6] = { 0, nu - 1, 0, nv - 1, 0, 0 };
  const double origin[3] = { -3.0, 7.0, 0.0 };
  const double spacing[3] = { su, sv, 1.0 };
  return vtkFisheyeSliceFrame(vtkFisheyeSliceFrame::XY, ext, origin, spacing);
}

std::unique_ptr<vtkFisheyeRadialLensProfile> MakeRadial(int profile,
  const vtkFisheyeSliceFrame& frame, double cu, double cv, double r, double ri, double m)
{
  std::unique_ptr<vtkFisheyeLensProfile> p = vtkFisheyeLensProfile::New(profile);
  vtkFisheyeLensProfile::Lens lens;
  lens.CenterU = cu;
  lens.CenterV = cv;
  lens.Radius = r;
  lens.InnerRadius = ri;
  lens.Magnification = m;
  std::string why;
  Check(p && p->SetLens(frame, lens, why), Name(profile) + ": SetLens succeeds (" + why + ")");
  return std::unique_ptr<vtkFisheyeRadialLensProfile>(
    static_cast<vtkFisheyeRadialLensProfile*>(p.release()));
}

// The pure maths of one radial profile.
void CheckRadialMaths(int profile, double m, double riFraction)
{
  const vtkFisheyeSliceFrame frame = MakeFrame(300, 200, 0.7, 1.3);
  const double cu = 100.3, cv = 130.9, r = 55.0, ri = riFraction * r;
  auto p = MakeRadial(profile, frame, cu, cv, r, ri, m);
  std::ostringstream tag;
  tag << Name(profile) << " M " << m << " Ri/R " << riFraction;
  const std::string what = tag.str();
  const double px = frame.GetPixelSize();

  // Centre magnification: s(r) / r -> 1 / M, areal magnification M^2 (within 1 %).
  const double tiny = 1e-4 * r;
  CheckNear(tiny / p->SourceRadius(tiny), m, 0.01 * m, what + ": centre magnification");
  double am = 0.0;
  p->GetAreaMagnification(1, &cu, &cv, &am);
  CheckNear(am, m * m, 0.01 * m * m, what + ": areal magnification at the centre");

  // Flat top (Linear, Gaussian): uniform magnification M for r <= Ri, within 1e-3 px.
  if (profile != C::PROFILE_SARKAR_BROWN)
  {
    double worst = 0.0;
    for (int k = 0; k <= 200; ++k)
    {
      const double rr = ri * k / 200.0;
      const double a = 0.37 * k;
      const double u = cu + rr * std::cos(a), v = cv + rr * std::sin(a);
      double su, sv;
      p->Map(1, &u, &v, &su, &sv);
      worst = std::max(worst, std::hypot(su - (cu + (u - cu) / m), sv - (cv + (v - cv) / m)) / px);
    }
    Check(worst <= 1e-3, what + ": flat top within 1e-3 px (worst " + std::to_string(worst) + ")");
  }

  // Along rays at many angles: strictly increasing source radius, direction kept (round: the
  // source radius depends on r only), s < R inside, identity from R on.
  bool increasing = true, round = true, inside = true, identity = true;
  for (int a = 0; a < 37; ++a)
  {
    const double angle = 2.0 * 3.14159265358979323846 * a / 37.0 + 0.01;
    const double cs = std::cos(angle), sn = std::sin(angle);
    double previous = -1.0;
    for (int k = 0; k <= 4000; ++k)
    {
      const double rr = 1.5 * r * k / 4000.0;
      const double u = cu + rr * cs, v = cv + rr * sn;
      double su, sv;
      p->Map(1, &u, &v, &su, &sv);
      const double s = std::hypot(su - cu, sv - cv);
      if (rr < r)
      {
        increasing = increasing && s > previous;
        inside = inside && s < r;
        round = round && std::abs(s - p->SourceRadius(rr)) <= 1e-9 * r &&
          (rr == 0.0 || std::abs((su - cu) * sn - (sv - cv) * cs) <= 1e-9 * r);
        previous = s;
      }
      else
      {
        identity = identity && su == u && sv == v;
      }
    }
  }
  Check(increasing, what + ": source radius strictly increasing along every ray");
  Check(round, what + ": round (source radius depends on r only, on the same ray)");
  Check(inside, what + ": inside points sample inside the lens");
  Check(identity, what + ": exactly the identity at and beyond Radius");

  // Continuity: s -> R at the rim (no seam); Linear continuous at Ri; Gaussian C1 at Ri and R.
  // (C1 at R: the slope reaches 1 linearly, at a rate ~ R (M - 1) pi^2 / (2 (R - Ri)^2).)
  const double e = 1e-10 * r;
  CheckNear(p->SourceRadius(r - e), r, 1e-5 * r, what + ": source radius continuous at R");
  if (profile != C::PROFILE_SARKAR_BROWN)
  {
    CheckNear(p->SourceRadius(ri + e), ri / m, 1e-5 * r, what + ": continuous at Ri");
  }
  if (profile == C::PROFILE_GAUSSIAN)
  {
    CheckNear(p->Slope(ri + e), 1.0 / m, 1e-5, what + ": C1 at Ri (slope 1 / M)");
    CheckNear(p->Slope(r - e), 1.0, 1e-5, what + ": C1 at R (slope 1)");
  }
  // The analytic slope is the derivative of the source radius (central differences).
  double slopeError = 0.0;
  for (int k = 1; k < 100; ++k)
  {
    const double rr = r * k / 100.0;
    if (std::abs(rr - ri) < 1e-3 * r)
    {
      continue; // Linear's kink
    }
    const double h = 1e-6 * r;
    const double numeric = (p->SourceRadius(rr + h) - p->SourceRadius(rr - h)) / (2 * h);
    slopeError = std::max(slopeError, std::abs(numeric - p->Slope(rr)) / p->Slope(rr));
  }
  Check(slopeError < 1e-5, what + ": Slope() is ds/dr");

  // Row spans: exactly the pixels strictly inside the circle.
  bool spans = true;
  const int* local = frame.GetLocalExtent();
  for (int j = 0; j < frame.GetNumberOfV(); ++j)
  {
    int first, last;
    p->GetRowSpan(j, first, last);
    for (int i = 0; i < frame.GetNumberOfU(); ++i)
    {
      const bool in = p->IsInside(frame.IndexToU(local[0] + i), frame.IndexToV(local[2] + j));
      spans = spans && in == (i >= first && i < last);
    }
  }
  Check(spans, what + ": row spans are exactly the pixels inside the lens");
}

void CheckInvalidSettings()
{
  const vtkFisheyeSliceFrame frame = MakeFrame(64, 64, 1.0, 1.0);
  const auto expectFailure = [&](int profile, double ri, double m, const std::string& property)
  {
    std::unique_ptr<vtkFisheyeLensProfile> p = vtkFisheyeLensProfile::New(profile);
    vtkFisheyeLensProfile::Lens lens;
    lens.CenterU = lens.CenterV = 30.0;
    lens.Radius = 10.0;
    lens.InnerRadius = ri;
    lens.Magnification = m;
    std::string why;
    const bool ok = p->SetLens(frame, lens, why);
    Check(!ok && why.find(property) != std::string::npos,
      Name(profile) + ": Ri " + std::to_string(ri) + " M " + std::to_string(m) +
        " rejected, naming " + property + " (" + why + ")");
    const double u = 31.0, v = 32.0;
    double su, sv;
    p->Map(1, &u, &v, &su, &sv);
    Check(su == u && sv == v, Name(profile) + ": a rejected lens maps to the identity");
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int profile : { C::PROFILE_LINEAR, C::PROFILE_GAUSSIAN })
  {
    expectFailure(profile, 10.0, 2.0, "InnerRadius"); // Ri == R: no room for the drop-off
    expectFailure(profile, 12.0, 2.0, "InnerRadius");
    expectFailure(profile, 0.0, 2.0, "InnerRadius");
    expectFailure(profile, nan, 2.0, "InnerRadius");
  }
  for (int profile : RadialProfiles)
  {
    expectFailure(profile, 5.0, nan, "Magnification");
    expectFailure(profile, 5.0, 0.5, "Magnification");
    expectFailure(profile, 5.0, 17.0, "Magnification");
  }
  expectFailure(C::PROFILE_THESIS_TPS, 11.0, 2.0, "InnerRadius");
  // Sarkar-Brown does not use InnerRadius; the thesis spline not Magnification.
  for (const auto& ok :
    { std::make_pair(C::PROFILE_SARKAR_BROWN, 30.0), std::make_pair(C::PROFILE_THESIS_TPS, 8.0) })
  {
    std::unique_ptr<vtkFisheyeLensProfile> p = vtkFisheyeLensProfile::New(ok.first);
    vtkFisheyeLensProfile::Lens lens;
    lens.CenterU = lens.CenterV = 30.0;
    lens.Radius = 10.0;
    lens.InnerRadius = ok.second;
    lens.Magnification = ok.first == C::PROFILE_THESIS_TPS ? nan : 3.0;
    std::string why;
    Check(p->SetLens(frame, lens, why), Name(ok.first) + ": unused settings are not checked");
  }
  Check(vtkFisheyeLensProfile::New(7) == nullptr, "unknown profile: no profile");
}

// Fills component c of tuple t with a value of the type's range, NaN and infinities for
// floating types, so that any resampling or conversion of a copied value would show.
double Awkward(int type, vtkIdType t, int c)
{
  const double hash = std::fmod(t * 7919.0 + c * 104729.0, 1000.0);
  if (type == VTK_FLOAT || type == VTK_DOUBLE)
  {
    if (static_cast<int>(hash) % 97 == 0)
    {
      return std::numeric_limits<double>::quiet_NaN();
    }
    if (static_cast<int>(hash) % 89 == 0)
    {
      return (t % 2 ? 1 : -1) * std::numeric_limits<double>::infinity();
    }
    return (hash - 500.0) * 1e30 + 1.0 / 3.0;
  }
  if (type == VTK_LONG_LONG || type == VTK_UNSIGNED_LONG_LONG || type == VTK_LONG ||
    type == VTK_UNSIGNED_LONG || type == VTK_ID_TYPE)
  {
    // Not representable as double: 2^60 + odd.
    return 0.0; // set through the typed pointer below
  }
  return hash;
}

vtkSmartPointer<vtkImageData> AwkwardImage(int type, int components, const int ext[6])
{
  const double origin[3] = { 2.5, -4.0, 1.0 };
  const double spacing[3] = { 0.9, 1.1, 1.3 };
  auto image =
    MakeImage(ext, origin, spacing, type, components, [](int, int, int, int) { return 0.0; });
  vtkDataArray* a = image->GetPointData()->GetScalars();
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < components; ++c)
    {
      if (type == VTK_LONG_LONG || type == VTK_ID_TYPE || type == VTK_LONG)
      {
        static_cast<long long*>(a->GetVoidPointer(0))[t * components + c] =
          (1LL << 60) + 2 * t + 1 + c;
      }
      else if (type == VTK_UNSIGNED_LONG_LONG || type == VTK_UNSIGNED_LONG)
      {
        static_cast<unsigned long long*>(a->GetVoidPointer(0))[t * components + c] =
          (1ULL << 62) + 2 * t + 1 + c;
      }
      else
      {
        a->SetComponent(t, c, Awkward(type, t, c));
      }
    }
  }
  return image;
}

// Every output point at or beyond Radius (in world units) is bit for bit the lens-off output.
int CountChangedOutside(vtkImageData* lensed, vtkImageData* off, int orientation, double cu,
  double cv, double radius, int* moved = nullptr)
{
  vtkDataArray* a = lensed->GetPointData()->GetScalars();
  vtkDataArray* b = off->GetPointData()->GetScalars();
  if (!a || !b || a->GetNumberOfTuples() != b->GetNumberOfTuples())
  {
    return -1;
  }
  int uAxis, vAxis, nAxis;
  vtkFisheyeSliceFrame::GetAxes(orientation, uAxis, vAxis, nAxis);
  const int bytes = a->GetDataTypeSize() * a->GetNumberOfComponents();
  const char* pa = static_cast<const char*>(a->GetVoidPointer(0));
  const char* pb = static_cast<const char*>(b->GetVoidPointer(0));
  int changed = 0;
  if (moved)
  {
    *moved = 0;
  }
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
  {
    double x[3];
    lensed->GetPoint(t, x);
    const bool same = std::memcmp(pa + t * bytes, pb + t * bytes, bytes) == 0;
    if (std::hypot(x[uAxis] - cu, x[vAxis] - cv) >= radius)
    {
      changed += same ? 0 : 1;
    }
    else if (moved && !same)
    {
      ++*moved;
    }
  }
  return changed;
}

void CheckExactOutside()
{
  const int types[] = { VTK_CHAR, VTK_SIGNED_CHAR, VTK_UNSIGNED_CHAR, VTK_SHORT, VTK_UNSIGNED_SHORT,
    VTK_INT, VTK_UNSIGNED_INT, VTK_LONG_LONG, VTK_UNSIGNED_LONG_LONG, VTK_FLOAT, VTK_DOUBLE,
    VTK_ID_TYPE };
  const int ext[6] = { 0, 40, 0, 33, 0, 6 };
  for (int type : types)
  {
    for (int components : { 1, 3 })
    {
      auto image = AwkwardImage(type, components, ext);
      for (int orientation = 0; orientation < 3; ++orientation)
      {
        for (int profile : RadialProfiles)
        {
          for (int interpolation = 0; interpolation < 3; ++interpolation)
          {
            for (int mode = 0; mode < 3; ++mode)
            {
              vtkNew<vtkFisheyeSliceFilter> off;
              off->SetInputData(image);
              off->SetSliceOrientation(orientation);
              off->SetOutputMode(mode);
              off->SetLensEnabled(0);
              off->Update();
              vtkNew<vtkFisheyeSliceFilter> f;
              f->SetInputData(image);
              f->SetSliceOrientation(orientation);
              f->SetOutputMode(mode);
              f->SetProfile(profile);
              f->SetInterpolation(interpolation);
              f->SetMagnification(3.0);
              f->SetSourceCoordinates(1);
              // Centre near a corner so that the lens is cut by the slice's edge.
              double b[6];
              image->GetBounds(b);
              int uAxis, vAxis, nAxis;
              vtkFisheyeSliceFrame::GetAxes(orientation, uAxis, vAxis, nAxis);
              double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
              c[uAxis] = b[2 * uAxis] + 0.3 * (b[2 * uAxis + 1] - b[2 * uAxis]);
              c[vAxis] = b[2 * vAxis] + 0.6 * (b[2 * vAxis + 1] - b[2 * vAxis]);
              const double radius =
                0.35 * std::min(b[2 * uAxis + 1] - b[2 * uAxis], b[2 * vAxis + 1] - b[2 * vAxis]);
              f->SetCenter(c);
              f->SetRadius(radius);
              f->SetInnerRadius(0.5 * radius);
              auto log = Listen(f);
              f->Update();
              std::ostringstream what;
              what << vtkImageScalarTypeNameMacro(type) << " x" << components << " "
                   << vtkFisheyeSliceFrame::GetOrientationName(orientation) << " " << Name(profile)
                   << " interpolation " << interpolation << " mode " << mode;
              int moved = 0;
              const int changed = CountChangedOutside(
                f->GetOutput(), off->GetOutput(), orientation, c[uAxis], c[vAxis], radius, &moved);
              if (!Check(changed == 0 && log->Errors.empty(),
                    what.str() + ": outside Radius bit for bit the lens-off output (" +
                      std::to_string(changed) + " differ)"))
              {
                continue;
              }
              Check(moved > 0, what.str() + ": the lens changes points inside Radius");
              // Magnification exactly 1 outside the lens.
              vtkDataArray* mag = f->GetOutput()->GetPointData()->GetArray("FisheyeMagnification");
              bool one = mag != nullptr;
              for (vtkIdType t = 0; one && t < mag->GetNumberOfTuples(); ++t)
              {
                double x[3];
                f->GetOutput()->GetPoint(t, x);
                if (std::hypot(x[uAxis] - c[uAxis], x[vAxis] - c[vAxis]) >= radius)
                {
                  one = mag->GetComponent(t, 0) == 1.0;
                }
              }
              Check(one, what.str() + ": FisheyeMagnification exactly 1 outside Radius");
            }
          }
        }
      }
    }
  }
}

// Magnification 1 is the identity: the whole output is the lens-off output, bit for bit.
void CheckMagnificationOne()
{
  const int ext[6] = { 0, 40, 0, 33, 0, 6 };
  for (int type : { VTK_FLOAT, VTK_LONG_LONG, VTK_UNSIGNED_CHAR })
  {
    auto image = AwkwardImage(type, 1, ext);
    for (int profile : RadialProfiles)
    {
      vtkNew<vtkFisheyeSliceFilter> off;
      off->SetInputData(image);
      off->SetLensEnabled(0);
      off->Update();
      vtkNew<vtkFisheyeSliceFilter> f;
      f->SetInputData(image);
      f->SetProfile(profile);
      f->SetMagnification(1.0);
      f->SetInterpolation(vtkFisheyeSliceFilter::INTERPOLATION_CUBIC);
      f->Update();
      int moved = -1;
      const double* c = f->GetInputBounds();
      const int changed = CountChangedOutside(
        f->GetOutput(), off->GetOutput(), 0, 0.5 * (c[0] + c[1]), 0.5 * (c[2] + c[3]), 0.0, &moved);
      Check(changed == 0, Name(profile) + " Magnification 1, " + vtkImageScalarTypeNameMacro(type) +
          ": the lens-off output everywhere (" + std::to_string(changed) + " differ)");
    }
  }
}

// The CT-like phantom, XZ slice, lens on its showcase pore: outside R bit for bit unlensed.
void CheckPhantom()
{
  const PhantomCase phantomCase = MakePhantom(160, 16, 120);
  const FisheyePhantom::Parameters& p = phantomCase.Parameters;
  const FisheyePhantom::Pore& pore = phantomCase.Volume.Pores[0];
  vtkImageData* volume = phantomCase.Image;
  const double c[3] = { pore.Center[0] * p.Spacing, pore.Center[1] * p.Spacing,
    pore.Center[2] * p.Spacing };
  for (int profile : RadialProfiles)
  {
    for (int interpolation = 0; interpolation < 3; ++interpolation)
    {
      vtkNew<vtkFisheyeSliceFilter> off;
      off->SetInputData(volume);
      off->SetSliceOrientationToXZ();
      off->SetSliceIndex(static_cast<int>(std::lround(pore.Center[1])));
      off->SetLensEnabled(0);
      off->Update();
      vtkNew<vtkFisheyeSliceFilter> f;
      f->SetInputData(volume);
      f->SetSliceOrientationToXZ();
      f->SetSliceIndex(static_cast<int>(std::lround(pore.Center[1])));
      f->SetProfile(profile);
      f->SetInterpolation(interpolation);
      f->SetCenter(c);
      f->Update();
      const double radius = f->GetRadiusDefault()[0];
      int moved = 0;
      const int changed =
        CountChangedOutside(f->GetOutput(), off->GetOutput(), 2, c[0], c[2], radius, &moved);
      Check(changed == 0 && moved > 0,
        "phantom " + Name(profile) + " interpolation " + std::to_string(interpolation) +
          ": outside R unchanged (" + std::to_string(changed) + " differ), inside changed (" +
          std::to_string(moved) + ")");
    }
  }
}

// A ramp whose values are the world coordinates, linear interpolation: each output point's
// value is the position it sampled, which FisheyeSourcePoint must report.
void CheckSourcePoints()
{
  const int ext[6] = { -5, 70, 3, 60, -2, 4 };
  const double origin[3] = { 10.0, -20.0, 5.0 };
  const double spacing[3] = { 0.5, 0.75, 2.0 };
  auto ramp = MakeImage(ext, origin, spacing, VTK_DOUBLE, 3,
    [&](int i, int j, int k, int c)
    {
      const int ijk[3] = { i, j, k };
      return origin[c] + ijk[c] * spacing[c];
    });
  const int profiles[4] = { C::PROFILE_THESIS_TPS, C::PROFILE_LINEAR, C::PROFILE_GAUSSIAN,
    C::PROFILE_SARKAR_BROWN };
  for (int orientation = 0; orientation < 3; ++orientation)
  {
    for (int profile : profiles)
    {
      for (int mode = 0; mode < 3; ++mode)
      {
        vtkNew<vtkFisheyeSliceFilter> f;
        f->SetInputData(ramp);
        f->SetSliceOrientation(orientation);
        f->SetOutputMode(mode);
        f->SetProfile(profile);
        f->SetMagnification(2.5);
        f->SetSourceCoordinates(1);
        f->UpdateInformation();
        f->Update();
        vtkImageData* out = f->GetOutput();
        vtkDataArray* values = out->GetPointData()->GetArray("values");
        vtkDataArray* source = out->GetPointData()->GetArray("FisheyeSourcePoint");
        vtkDataArray* mag = out->GetPointData()->GetArray("FisheyeMagnification");
        std::ostringstream what;
        what << vtkFisheyeSliceFrame::GetOrientationName(orientation) << " " << Name(profile)
             << " mode " << mode;
        if (!Check(values && source && mag && source->GetNumberOfComponents() == 3 &&
                source->GetNumberOfTuples() == out->GetNumberOfPoints(),
              what.str() + ": FisheyeSourcePoint and FisheyeMagnification present"))
        {
          continue;
        }
        // Values are interpolated in double from float positions: equal to 1e-9 of the extent.
        CheckNear(MaxDifference(values, source), 0.0, 1e-9 * 200.0,
          what.str() + ": FisheyeSourcePoint equals the sampled positions");
        // The default lens sits at the slice centre: the probe there reports M^2 (radial), and
        // every output point's FisheyeSourcePoint / FisheyeMagnification is what the probe
        // reports for that point.
        int index;
        double cw[3], r, ri;
        vtkFisheyeSliceFilter::GetLensDefaults(orientation, ext, origin, spacing, index, cw, r, ri);
        f->SetProbePoint(cw[0], cw[1], cw[2]);
        const double* probe = f->GetProbeResult();
        Check(probe[0] == 1.0, what.str() + ": probe at the centre is on the slice");
        if (profile != C::PROFILE_THESIS_TPS)
        {
          CheckNear(probe[8], 2.5 * 2.5, 1e-9, what.str() + ": magnification M^2 at the centre");
        }
        else
        {
          Check(probe[8] > 1.5 && probe[8] < 4.0,
            what.str() + ": thesis areal magnification at the centre " + std::to_string(probe[8]));
        }
        double worstPoint = 0.0, worstMagnification = 0.0;
        const int sliceIndex = index; // the default slice (SliceIndex unset)
        for (vtkIdType t = 0; t < out->GetNumberOfPoints(); t += 7)
        {
          double x[3];
          out->GetPoint(t, x);
          int uAxis, vAxis, nAxis;
          vtkFisheyeSliceFrame::GetAxes(orientation, uAxis, vAxis, nAxis);
          if (std::lround((x[nAxis] - origin[nAxis]) / spacing[nAxis]) != sliceIndex)
          {
            continue; // Volume modes: the probe reports the lens slice
          }
          f->SetProbePoint(x);
          const double* result = f->GetProbeResult();
          for (int c = 0; c < 3; ++c)
          {
            worstPoint = std::max(worstPoint, std::abs(result[1 + c] - source->GetComponent(t, c)));
          }
          const double m = mag->GetComponent(t, 0);
          worstMagnification = std::max(worstMagnification, std::abs(result[8] - m) / m);
        }
        // The probe maps exactly in double; the output's positions are floats (1e-4 px) and,
        // for the thesis spline, served by its node grids (within 0.05 px).
        const double tolerance = (profile == C::PROFILE_THESIS_TPS ? 0.05 : 1e-4) * 2.0;
        Check(worstPoint <= tolerance,
          what.str() + ": probe = FisheyeSourcePoint (worst " + std::to_string(worstPoint) + ")");
        if (profile != C::PROFILE_THESIS_TPS)
        {
          Check(worstMagnification <= 1e-9,
            what.str() + ": probe magnification = FisheyeMagnification (worst " +
              std::to_string(worstMagnification) + ")");
        }
      }
    }
  }
}

// The thesis spline's magnification (differences of the sampled positions) against the exact
// spline's Jacobian (differences of the exact mapping) in the lens.
void CheckThesisMagnification()
{
  const int ext[6] = { 0, 199, 0, 149, 0, 0 };
  const double origin[3] = { 0.0, 0.0, 0.0 };
  const double spacing[3] = { 1.0, 1.0, 1.0 };
  auto image = MakeImage(ext, origin, spacing, VTK_FLOAT, 1, Pattern);
  vtkNew<vtkFisheyeSliceFilter> f;
  f->SetInputData(image);
  f->SetSourceCoordinates(1);
  f->SetCenter(90.0, 70.0, 0.0);
  f->SetRadius(40.0);
  f->SetInnerRadius(32.0);
  f->Update();
  vtkDataArray* mag = f->GetOutput()->GetPointData()->GetArray("FisheyeMagnification");
  const vtkFisheyeSliceFrame frame(vtkFisheyeSliceFrame::XY, ext, origin, spacing);
  vtkFisheyeThinPlateSplineProfile tps;
  vtkFisheyeLensProfile::Lens lens;
  lens.CenterU = 90.0;
  lens.CenterV = 70.0;
  lens.Radius = 40.0;
  lens.InnerRadius = 32.0;
  std::string why;
  tps.SetLens(frame, lens, why);
  double worst = 0.0;
  for (int j = 40; j <= 100; j += 5)
  {
    for (int i = 60; i <= 120; i += 5)
    {
      const double h = 1.0;
      double u[4] = { i + h, i - h, double(i), double(i) };
      double v[4] = { double(j), double(j), j + h, j - h };
      double pu[4], pv[4];
      tps.Map(4, u, v, pu, pv);
      const double xu = (pu[0] - pu[1]) / 2, yu = (pv[0] - pv[1]) / 2;
      const double xv = (pu[2] - pu[3]) / 2, yv = (pv[2] - pv[3]) / 2;
      const double exact = 1.0 / std::abs(xu * yv - xv * yu);
      const int ijk[3] = { i, j, 0 };
      const double got =
        mag->GetComponent(f->GetOutput()->ComputePointId(const_cast<int*>(ijk)), 0);
      worst = std::max(worst, std::abs(got - exact) / exact);
    }
  }
  Check(worst < 0.01,
    "thesis FisheyeMagnification within 1 % of the spline's (worst " + std::to_string(worst) + ")");
}
}

int main()
{
  for (int profile : RadialProfiles)
  {
    for (double m : { 1.25, 2.0, 5.0, 16.0 })
    {
      for (double riFraction : { 0.2, 0.5, 0.875 })
      {
        CheckRadialMaths(profile, m, riFraction);
      }
    }
  }
  CheckInvalidSettings();
  CheckExactOutside();
  CheckMagnificationOne();
  CheckPhantom();
  CheckSourcePoints();
  CheckThesisMagnification();
  std::cout << Failures() << " failed checks" << std::endl;
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
