#include "vtkFisheyeRadialLensProfile.h"

#include "vtkFisheyeLensConstants.h"

#include <algorithm>
#include <cmath>
#include <sstream>

//------------------------------------------------------------------------------
bool vtkFisheyeRadialLensProfile::Initialize(std::string& why)
{
  const double m = this->Parameters.Magnification;
  if (!std::isfinite(m) || m < vtkFisheyeLensConstants::MinimumMagnification ||
    m > vtkFisheyeLensConstants::MaximumMagnification)
  {
    std::ostringstream os;
    os << "Magnification (" << m << ") must be a finite number in ["
       << vtkFisheyeLensConstants::MinimumMagnification << ", "
       << vtkFisheyeLensConstants::MaximumMagnification << "].";
    why = os.str();
    return false;
  }
  this->RadiusSquared = this->Parameters.Radius * this->Parameters.Radius;
  return true;
}

//------------------------------------------------------------------------------
void vtkFisheyeRadialLensProfile::Clear()
{
  this->RadiusSquared = 0.0; // nothing is inside: Map() is the identity
}

//------------------------------------------------------------------------------
bool vtkFisheyeRadialLensProfile::CheckFlatTop(std::string& why) const
{
  const Lens& lens = this->Parameters;
  if (std::isfinite(lens.InnerRadius) && lens.InnerRadius > 0.0 && lens.InnerRadius < lens.Radius)
  {
    return true;
  }
  std::ostringstream os;
  os << "InnerRadius (" << lens.InnerRadius << ") must be > 0 and < Radius (" << lens.Radius
     << ") for Profile " << vtkFisheyeLensConstants::GetProfileName(this->GetProfile())
     << ": it is the radius of the flat top.";
  why = os.str();
  return false;
}

//------------------------------------------------------------------------------
bool vtkFisheyeRadialLensProfile::IsInside(double u, double v) const
{
  const double du = u - this->Parameters.CenterU;
  const double dv = v - this->Parameters.CenterV;
  return du * du + dv * dv < this->RadiusSquared;
}

//------------------------------------------------------------------------------
void vtkFisheyeRadialLensProfile::Map(
  int n, const double* u, const double* v, double* outU, double* outV) const
{
  const double cu = this->Parameters.CenterU;
  const double cv = this->Parameters.CenterV;
  for (int k = 0; k < n; ++k)
  {
    const double pu = u[k];
    const double pv = v[k];
    const double du = pu - cu;
    const double dv = pv - cv;
    const double r2 = du * du + dv * dv;
    if (r2 < this->RadiusSquared && !this->IsIdentity())
    {
      const double s = this->Scale(std::sqrt(r2));
      outU[k] = cu + du * s;
      outV[k] = cv + dv * s;
    }
    else
    {
      outU[k] = pu;
      outV[k] = pv;
    }
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeRadialLensProfile::GetRowSpan(int row, int& first, int& last) const
{
  const vtkFisheyeSliceFrame& frame = this->Frame;
  const int* local = frame.GetLocalExtent();
  const int nu = frame.GetNumberOfU();
  first = last = 0;
  if (this->IsIdentity())
  {
    return; // Magnification 1: nothing moves, every pixel is a copy
  }
  const double v = frame.IndexToV(local[2] + row);
  const double dv = v - this->Parameters.CenterV;
  const double rest = this->RadiusSquared - dv * dv;
  if (!(rest > 0.0))
  {
    return;
  }
  // The circle's chord on this row, widened by a pixel each side, then trimmed with the very
  // test Map() applies, so that the span is exactly the pixels Map() moves.
  const double half = std::sqrt(rest);
  const double a = frame.UToIndex(this->Parameters.CenterU - half) - local[0];
  const double b = frame.UToIndex(this->Parameters.CenterU + half) - local[0];
  const double lo = std::floor(std::min(a, b)) - 1.0;
  const double hi = std::ceil(std::max(a, b)) + 2.0;
  first = static_cast<int>(std::max(0.0, std::min(static_cast<double>(nu), lo)));
  last = static_cast<int>(std::max(0.0, std::min(static_cast<double>(nu), hi)));
  while (first < last && !this->IsInside(frame.IndexToU(local[0] + first), v))
  {
    ++first;
  }
  while (last > first && !this->IsInside(frame.IndexToU(local[0] + last - 1), v))
  {
    --last;
  }
}

//------------------------------------------------------------------------------
bool vtkFisheyeRadialLensProfile::GetAreaMagnification(
  int n, const double* u, const double* v, double* m) const
{
  const double cu = this->Parameters.CenterU;
  const double cv = this->Parameters.CenterV;
  for (int k = 0; k < n; ++k)
  {
    const double du = u[k] - cu;
    const double dv = v[k] - cv;
    const double r2 = du * du + dv * dv;
    if (r2 < this->RadiusSquared)
    {
      const double r = std::sqrt(r2);
      m[k] = 1.0 / (this->Scale(r) * this->Slope(r));
    }
    else
    {
      m[k] = 1.0;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkFisheyeLinearLensProfile::GetProfile() const
{
  return vtkFisheyeLensConstants::PROFILE_LINEAR;
}

//------------------------------------------------------------------------------
bool vtkFisheyeLinearLensProfile::Initialize(std::string& why)
{
  if (!this->vtkFisheyeRadialLensProfile::Initialize(why) || !this->CheckFlatTop(why))
  {
    return false;
  }
  const Lens& lens = this->Parameters;
  this->RampSlope =
    (lens.Radius - lens.InnerRadius / lens.Magnification) / (lens.Radius - lens.InnerRadius);
  return true;
}

//------------------------------------------------------------------------------
double vtkFisheyeLinearLensProfile::Scale(double r) const
{
  const Lens& lens = this->Parameters;
  if (r <= lens.InnerRadius)
  {
    return 1.0 / lens.Magnification;
  }
  return (lens.InnerRadius / lens.Magnification + (r - lens.InnerRadius) * this->RampSlope) / r;
}

//------------------------------------------------------------------------------
double vtkFisheyeLinearLensProfile::Slope(double r) const
{
  return r <= this->Parameters.InnerRadius ? 1.0 / this->Parameters.Magnification : this->RampSlope;
}

//------------------------------------------------------------------------------
int vtkFisheyeGaussianLensProfile::GetProfile() const
{
  return vtkFisheyeLensConstants::PROFILE_GAUSSIAN;
}

//------------------------------------------------------------------------------
bool vtkFisheyeGaussianLensProfile::Initialize(std::string& why)
{
  return this->vtkFisheyeRadialLensProfile::Initialize(why) && this->CheckFlatTop(why);
}

//------------------------------------------------------------------------------
double vtkFisheyeGaussianLensProfile::Gain(double r) const
{
  const Lens& lens = this->Parameters;
  const double m = lens.Magnification;
  if (r <= lens.InnerRadius)
  {
    return m;
  }
  if (r >= lens.Radius)
  {
    return 1.0;
  }
  const double pi = 3.14159265358979323846;
  const double t = (r - lens.InnerRadius) / (lens.Radius - lens.InnerRadius);
  return 0.5 * (1.0 + m) + 0.5 * (m - 1.0) * std::cos(pi * t);
}

//------------------------------------------------------------------------------
double vtkFisheyeGaussianLensProfile::Scale(double r) const
{
  return 1.0 / this->Gain(r);
}

//------------------------------------------------------------------------------
double vtkFisheyeGaussianLensProfile::Slope(double r) const
{
  // s = r / g: s' = (g - r g') / g^2, g' = -(M - 1) / 2 * pi / (R - Ri) * sin(pi t).
  const Lens& lens = this->Parameters;
  const double g = this->Gain(r);
  if (r <= lens.InnerRadius || r >= lens.Radius)
  {
    return 1.0 / g;
  }
  const double pi = 3.14159265358979323846;
  const double width = lens.Radius - lens.InnerRadius;
  const double t = (r - lens.InnerRadius) / width;
  const double dg = -0.5 * (lens.Magnification - 1.0) * pi / width * std::sin(pi * t);
  return (g - r * dg) / (g * g);
}

//------------------------------------------------------------------------------
int vtkFisheyeSarkarBrownLensProfile::GetProfile() const
{
  return vtkFisheyeLensConstants::PROFILE_SARKAR_BROWN;
}

//------------------------------------------------------------------------------
double vtkFisheyeSarkarBrownLensProfile::Scale(double r) const
{
  const double d = this->Parameters.Magnification - 1.0;
  return 1.0 / (d + 1.0 - d * (r / this->Parameters.Radius));
}

//------------------------------------------------------------------------------
double vtkFisheyeSarkarBrownLensProfile::Slope(double r) const
{
  const double d = this->Parameters.Magnification - 1.0;
  const double q = d + 1.0 - d * (r / this->Parameters.Radius);
  return (d + 1.0) / (q * q);
}
