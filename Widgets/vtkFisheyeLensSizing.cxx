#include "vtkFisheyeLensSizing.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace
{
// A value within this many pixels of a whole pixel is that whole pixel.
constexpr double SnapTolerancePixels = 1e-6;

double Snap(double pixels)
{
  const double whole = std::round(pixels);
  return std::abs(pixels - whole) < SnapTolerancePixels ? whole : pixels;
}

double ClampRadiusPixels(double r)
{
  return std::min(std::max(r, vtkFisheyeLensSizing::MinimumRadiusPixels),
    vtkFisheyeLensSizing::MaximumRadiusPixels);
}

bool IsRadial(int profile)
{
  return vtkFisheyeLensConstants::IsRadialProfile(profile);
}

void InnerRadiusRangePixels(int profile, double r, double& low, double& high)
{
  r = ClampRadiusPixels(r);
  if (IsRadial(profile))
  {
    // A flat top strictly inside the lens; R >= 2 px keeps the range non-empty.
    low = vtkFisheyeLensSizing::MinimumInnerRadiusPixels;
    high = std::max(low, r - vtkFisheyeLensSizing::MinimumRadialRimPixels);
    return;
  }
  low = std::max(vtkFisheyeLensSizing::MinimumInnerRadiusPixels,
    r - vtkFisheyeLensSizing::MaximumStrengthPixels);
  high = r;
}

double ClampInnerRadiusPixels(int profile, double r, double ri)
{
  double low, high;
  InnerRadiusRangePixels(profile, r, low, high);
  return std::min(std::max(ri, low), high);
}

// A magnification within this relative distance of an end of its range is that end.
constexpr double MagnificationSnap = 1e-9;

bool Is(const char* keySym, const char* name)
{
  return keySym && std::strcmp(keySym, name) == 0;
}
}

//------------------------------------------------------------------------------
vtkFisheyeLensSizing::vtkFisheyeLensSizing(
  double pixelSize, double radius, double innerRadius, int profile)
{
  this->SetPixelSize(pixelSize);
  this->Profile = IsRadial(profile) ? profile : vtkFisheyeLensConstants::PROFILE_THESIS_TPS;
  this->SetRadii(radius, innerRadius);
}

//------------------------------------------------------------------------------
void vtkFisheyeLensSizing::SetProfile(int profile)
{
  this->Profile = IsRadial(profile) ? profile : vtkFisheyeLensConstants::PROFILE_THESIS_TPS;
  this->SetRadii(this->Radius, this->InnerRadius);
}

//------------------------------------------------------------------------------
void vtkFisheyeLensSizing::SetMagnification(double magnification)
{
  if (!std::isnan(magnification))
  {
    this->Magnification = ClampMagnification(magnification);
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeLensSizing::SetPixelSize(double pixelSize)
{
  if (pixelSize > 0.0 && std::isfinite(pixelSize))
  {
    this->PixelSize = pixelSize;
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeLensSizing::SetRadii(double radius, double innerRadius)
{
  const double px = this->PixelSize;
  const double r = ClampRadiusPixels(Snap(radius / px));
  const double ri = ClampInnerRadiusPixels(this->Profile, r, Snap(innerRadius / px));
  this->Radius = r * px;
  this->InnerRadius = ri * px;
}

//------------------------------------------------------------------------------
bool vtkFisheyeLensSizing::Apply(Action action)
{
  const double px = this->PixelSize;
  const double r = Snap(this->Radius / px);
  const double ri = Snap(this->InnerRadius / px);
  const int profile = this->Profile;
  const bool radial = IsRadial(profile);
  double newR = r;
  double newRi = ri;
  double newM = this->Magnification;
  switch (action)
  {
    case IncreaseRadius:
    case DecreaseRadius:
      newR = ClampRadiusPixels(action == IncreaseRadius ? NextRadiusUp(r) : NextRadiusDown(r));
      newRi = ClampInnerRadiusPixels(profile, newR, Snap(ri + (newR - r)));
      break;
    case IncreaseMagnification:
      if (radial)
      {
        newM = NextMagnificationUp(newM);
      }
      else
      {
        newRi = ClampInnerRadiusPixels(profile, r, NextInnerRadiusDown(ri));
      }
      break;
    case DecreaseMagnification:
      if (radial)
      {
        newM = NextMagnificationDown(newM);
      }
      else
      {
        newRi = ClampInnerRadiusPixels(profile, r, NextInnerRadiusUp(ri));
      }
      break;
    case NoAction:
    default:
      return false;
  }
  if (newR == r && newRi == ri && newM == this->Magnification)
  {
    return false;
  }
  this->Radius = newR * px;
  this->InnerRadius = newRi * px;
  this->Magnification = newM;
  return true;
}

//------------------------------------------------------------------------------
vtkFisheyeLensSizing::Action vtkFisheyeLensSizing::GetKeyAction(
  const char* keySym, int keyCode, bool control, bool shift)
{
  bool plus = Is(keySym, "plus") || Is(keySym, "KP_Add") || (shift && Is(keySym, "equal"));
  bool minus = Is(keySym, "minus") || Is(keySym, "KP_Subtract");
  if (!plus && !minus && !Is(keySym, "equal"))
  {
    plus = keyCode == '+' || (shift && keyCode == '=');
    minus = keyCode == '-';
  }
  if (plus)
  {
    return control ? IncreaseMagnification : IncreaseRadius;
  }
  if (minus)
  {
    return control ? DecreaseMagnification : DecreaseRadius;
  }
  return NoAction;
}

//------------------------------------------------------------------------------
double vtkFisheyeLensSizing::ClampRadius(double pixelSize, double radius)
{
  return ClampRadiusPixels(Snap(radius / pixelSize)) * pixelSize;
}

//------------------------------------------------------------------------------
double vtkFisheyeLensSizing::ClampInnerRadius(double pixelSize, double radius, double innerRadius)
{
  return ClampInnerRadius(
    vtkFisheyeLensConstants::PROFILE_THESIS_TPS, pixelSize, radius, innerRadius);
}

//------------------------------------------------------------------------------
void vtkFisheyeLensSizing::GetInnerRadiusRange(double pixelSize, double radius, double range[2])
{
  GetInnerRadiusRange(vtkFisheyeLensConstants::PROFILE_THESIS_TPS, pixelSize, radius, range);
}

//------------------------------------------------------------------------------
double vtkFisheyeLensSizing::ClampInnerRadius(
  int profile, double pixelSize, double radius, double innerRadius)
{
  return ClampInnerRadiusPixels(profile, Snap(radius / pixelSize), Snap(innerRadius / pixelSize)) *
    pixelSize;
}

//------------------------------------------------------------------------------
void vtkFisheyeLensSizing::GetInnerRadiusRange(
  int profile, double pixelSize, double radius, double range[2])
{
  InnerRadiusRangePixels(profile, Snap(radius / pixelSize), range[0], range[1]);
  range[0] *= pixelSize;
  range[1] *= pixelSize;
}

//------------------------------------------------------------------------------
double vtkFisheyeLensSizing::ClampMagnification(double magnification)
{
  if (std::isnan(magnification))
  {
    return DefaultMagnification;
  }
  if (magnification >= MaximumMagnification * (1.0 - MagnificationSnap))
  {
    return MaximumMagnification;
  }
  if (magnification <= MinimumMagnification * (1.0 + MagnificationSnap))
  {
    return MinimumMagnification;
  }
  return magnification;
}

//------------------------------------------------------------------------------
double vtkFisheyeLensSizing::NextMagnificationUp(double magnification)
{
  return ClampMagnification(ClampMagnification(magnification) * MagnificationStep);
}

//------------------------------------------------------------------------------
double vtkFisheyeLensSizing::NextMagnificationDown(double magnification)
{
  return ClampMagnification(ClampMagnification(magnification) / MagnificationStep);
}

//------------------------------------------------------------------------------
// One rule for both radii: `step` px above the fine-step boundary, 1 px at and below it, and a
// step never jumps across the boundary.
double vtkFisheyeLensSizing::StepUp(double value, double step)
{
  return value < FineStepBoundaryPixels ? std::min(value + FineStepPixels, FineStepBoundaryPixels)
                                        : value + step;
}

//------------------------------------------------------------------------------
double vtkFisheyeLensSizing::StepDown(double value, double step)
{
  return value > FineStepBoundaryPixels ? std::max(value - step, FineStepBoundaryPixels)
                                        : value - FineStepPixels;
}

//------------------------------------------------------------------------------
double vtkFisheyeLensSizing::NextRadiusUp(double r)
{
  return StepUp(r, RadiusStepPixels);
}

//------------------------------------------------------------------------------
double vtkFisheyeLensSizing::NextRadiusDown(double r)
{
  return StepDown(r, RadiusStepPixels);
}

//------------------------------------------------------------------------------
double vtkFisheyeLensSizing::NextInnerRadiusUp(double ri)
{
  return StepUp(ri, InnerRadiusStepPixels);
}

//------------------------------------------------------------------------------
double vtkFisheyeLensSizing::NextInnerRadiusDown(double ri)
{
  return StepDown(ri, InnerRadiusStepPixels);
}
