#include "vtkFisheyeThinPlateSplineProfile.h"

#include "vtkFisheyeLensConstants.h"

#include <cmath>
#include <sstream>

//------------------------------------------------------------------------------
int vtkFisheyeThinPlateSplineProfile::GetProfile() const
{
  return vtkFisheyeLensConstants::PROFILE_THESIS_TPS;
}

//------------------------------------------------------------------------------
bool vtkFisheyeThinPlateSplineProfile::Initialize(std::string& why)
{
  const Lens& lens = this->Parameters;
  std::ostringstream os;
  if (!std::isfinite(lens.InnerRadius) || lens.InnerRadius <= 0.0 || lens.InnerRadius > lens.Radius)
  {
    os << "InnerRadius (" << lens.InnerRadius << ") must be > 0 and <= Radius (" << lens.Radius
       << ").";
    why = os.str();
    return false;
  }
  this->Landmarks.Compute(this->Frame, lens.CenterU, lens.CenterV, lens.Radius, lens.InnerRadius);
  if (!this->Mapping.SetLandmarks(this->Landmarks))
  {
    os << "The lens landmarks for Center (" << lens.CenterU << ", " << lens.CenterV
       << ") and Radius " << lens.Radius << " give a singular spline.";
    why = os.str();
    return false;
  }
  this->Solved = true;
  return true;
}

//------------------------------------------------------------------------------
void vtkFisheyeThinPlateSplineProfile::Clear()
{
  this->Solved = false;
}

//------------------------------------------------------------------------------
void vtkFisheyeThinPlateSplineProfile::Map(
  int n, const double* u, const double* v, double* outU, double* outV) const
{
  if (this->Solved)
  {
    this->Mapping.Map(n, u, v, outU, outV);
    return;
  }
  for (int k = 0; k < n; ++k)
  {
    const double pu = u[k];
    const double pv = v[k];
    outU[k] = pu;
    outV[k] = pv;
  }
}

//------------------------------------------------------------------------------
double vtkFisheyeThinPlateSplineProfile::GetReach() const
{
  return INFINITY;
}

//------------------------------------------------------------------------------
std::vector<vtkFisheyeLensProfile::GridLevel> vtkFisheyeThinPlateSplineProfile::GetGridLevels()
  const
{
  const double px = this->Frame.GetPixelSize();
  const double radius = this->Parameters.Radius;
  return { { 32, INFINITY }, { 16, radius + 400.0 * px }, { 4, radius + 100.0 * px } };
}

//------------------------------------------------------------------------------
std::vector<vtkFisheyeLensProfile::Singularity> vtkFisheyeThinPlateSplineProfile::GetSingularities()
  const
{
  // Ring landmarks: 5 px. Border landmarks carry large weights only when the lens reaches
  // them: 12 px for those within 20 px of the outer fixed ring, none for the others. Measured
  // by TestFisheyeDisplacementGrid.
  const vtkFisheyeLensLandmarks& landmarks = this->Landmarks;
  const double cu = this->Parameters.CenterU;
  const double cv = this->Parameters.CenterV;
  const double px = this->Frame.GetPixelSize();
  const double farRing =
    this->Parameters.Radius + vtkFisheyeLensLandmarks::FarRingOffsetPixels * px;
  std::vector<Singularity> singularities;
  for (int i = 0; i < vtkFisheyeLensLandmarks::NumberOfLandmarks; ++i)
  {
    const double* p = landmarks.GetSource(i);
    if (i >= 8)
    {
      singularities.push_back(Singularity{ p[0], p[1], 5.0 });
    }
    else if (std::hypot(p[0] - cu, p[1] - cv) <= farRing + 20.0 * px)
    {
      singularities.push_back(Singularity{ p[0], p[1], 12.0 });
    }
  }
  return singularities;
}
