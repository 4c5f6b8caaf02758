/**
 * @class   vtkFisheyeThinPlateSplineMapping
 * @brief   The thesis lens mapping: a 2D thin-plate spline solved on the lens landmarks.
 *
 * Wraps a vtkThinPlateSplineTransform (R2LogR basis, sigma 1) solved on the landmarks of a
 * vtkFisheyeLensLandmarks placed at (u, v, 0), i.e. in slice-local 2D coordinates. Solving in 2D
 * (rather than on coplanar 3D world points, as the thesis' reference implementation did) makes
 * the XY, YZ and XZ lenses identical and avoids the degenerate bulk transform of coplanar
 * landmarks off the XY plane.
 *
 * Map() is the sampling direction: an output point p of the lensed slice shows the input at
 * T(p), so T(source_i) = target_i.
 *
 * Pure maths: no pipeline code. After SetLandmarks() returns, Map() is read-only and may be
 * called from several threads at once.
 */

#ifndef vtkFisheyeThinPlateSplineMapping_h
#define vtkFisheyeThinPlateSplineMapping_h

#include "FisheyeLensFiltersModule.h" // for export macro
#include "vtkNew.h"                   // for vtkNew

class vtkFisheyeLensLandmarks;
class vtkThinPlateSplineTransform;

class FISHEYELENSFILTERS_EXPORT vtkFisheyeThinPlateSplineMapping
{
public:
  vtkFisheyeThinPlateSplineMapping();
  ~vtkFisheyeThinPlateSplineMapping();
  vtkFisheyeThinPlateSplineMapping(const vtkFisheyeThinPlateSplineMapping&) = delete;
  vtkFisheyeThinPlateSplineMapping& operator=(const vtkFisheyeThinPlateSplineMapping&) = delete;

  /**
   * Solve the spline on these landmarks (the expensive part, done once per lens change).
   */
  void SetLandmarks(const vtkFisheyeLensLandmarks& landmarks);

  /**
   * Where the output point (u, v) samples the input: out = T(u, v).
   */
  void Map(double u, double v, double out[2]) const;

  /**
   * The underlying transform (landmarks at (u, v, 0)), e.g. to reuse it in vtkImageReslice.
   */
  vtkThinPlateSplineTransform* GetTransform() const;

private:
  vtkNew<vtkThinPlateSplineTransform> Transform;
};

#endif
