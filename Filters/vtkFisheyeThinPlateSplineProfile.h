/**
 * @class   vtkFisheyeThinPlateSplineProfile
 * @brief   The thesis lens as a profile: 32 landmarks and their 2D thin-plate spline.
 *
 * The thesis lens (vtkFisheyeLensLandmarks + vtkFisheyeThinPlateSplineMapping): the output
 * ring of radius R samples the input ring of radius Ri; Magnification is not used (the thesis'
 * centre magnification follows from R and Ri). The spline reaches the whole slice, so the
 * profile has no reach; it is served on nested node grids (every 4 px over the square holding
 * the disc of radius R + 100 px, every 16 px over R + 400 px, every 32 px over the rest: the
 * spline flattens out away from the lens; the levels were chosen by measuring the error,
 * TestFisheyeDisplacementGrid) and evaluated exactly near its landmarks: the ring landmarks
 * within 5 px, the border landmarks within 12 px when they lie within 20 px of the outer fixed
 * ring (only then do they carry large weights). With these the positions stay within 0.05 px
 * of the exact spline.
 *
 * Pure maths: no pipeline code.
 */

#ifndef vtkFisheyeThinPlateSplineProfile_h
#define vtkFisheyeThinPlateSplineProfile_h

#include "FisheyeLensFiltersModule.h" // for export macro
#include "vtkFisheyeLensLandmarks.h"  // for vtkFisheyeLensLandmarks member
#include "vtkFisheyeLensProfile.h"
#include "vtkFisheyeThinPlateSplineMapping.h" // for vtkFisheyeThinPlateSplineMapping member

class FISHEYELENSFILTERS_EXPORT vtkFisheyeThinPlateSplineProfile : public vtkFisheyeLensProfile
{
public:
  vtkFisheyeThinPlateSplineProfile() = default;

  int GetProfile() const override;
  void Map(int n, const double* u, const double* v, double* outU, double* outV) const override;
  double GetReach() const override;
  std::vector<GridLevel> GetGridLevels() const override;
  std::vector<Singularity> GetSingularities() const override;

  const vtkFisheyeLensLandmarks& GetLandmarks() const { return this->Landmarks; }
  vtkFisheyeThinPlateSplineMapping& GetMapping() { return this->Mapping; }

protected:
  bool Initialize(std::string& why) override;
  void Clear() override;

  vtkFisheyeLensLandmarks Landmarks;
  vtkFisheyeThinPlateSplineMapping Mapping;
  bool Solved = false;
};

#endif
