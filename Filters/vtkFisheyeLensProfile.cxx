#include "vtkFisheyeLensProfile.h"

#include "vtkFisheyeLensConstants.h"
#include "vtkFisheyeRadialLensProfile.h"
#include "vtkFisheyeThinPlateSplineProfile.h"

//------------------------------------------------------------------------------
vtkFisheyeLensProfile::~vtkFisheyeLensProfile() = default;

//------------------------------------------------------------------------------
std::unique_ptr<vtkFisheyeLensProfile> vtkFisheyeLensProfile::New(int profile)
{
  switch (profile)
  {
    case vtkFisheyeLensConstants::PROFILE_THESIS_TPS:
      return std::unique_ptr<vtkFisheyeLensProfile>(new vtkFisheyeThinPlateSplineProfile);
    case vtkFisheyeLensConstants::PROFILE_LINEAR:
      return std::unique_ptr<vtkFisheyeLensProfile>(new vtkFisheyeLinearLensProfile);
    case vtkFisheyeLensConstants::PROFILE_GAUSSIAN:
      return std::unique_ptr<vtkFisheyeLensProfile>(new vtkFisheyeGaussianLensProfile);
    case vtkFisheyeLensConstants::PROFILE_SARKAR_BROWN:
      return std::unique_ptr<vtkFisheyeLensProfile>(new vtkFisheyeSarkarBrownLensProfile);
    default:
      return nullptr;
  }
}

//------------------------------------------------------------------------------
bool vtkFisheyeLensProfile::SetLens(
  const vtkFisheyeSliceFrame& frame, const Lens& lens, std::string& why)
{
  this->Frame = frame;
  this->Parameters = lens;
  why.clear();
  if (!this->Initialize(why))
  {
    this->Clear();
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFisheyeLensProfile::GetRowSpan(int, int& first, int& last) const
{
  first = 0;
  last = this->Frame.GetNumberOfU();
}

//------------------------------------------------------------------------------
std::vector<vtkFisheyeLensProfile::GridLevel> vtkFisheyeLensProfile::GetGridLevels() const
{
  return {};
}

//------------------------------------------------------------------------------
std::vector<vtkFisheyeLensProfile::Singularity> vtkFisheyeLensProfile::GetSingularities() const
{
  return {};
}

//------------------------------------------------------------------------------
bool vtkFisheyeLensProfile::GetAreaMagnification(int, const double*, const double*, double*) const
{
  return false;
}
