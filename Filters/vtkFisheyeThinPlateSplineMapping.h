/**
 * @class   vtkFisheyeThinPlateSplineMapping
 * @brief   The thesis lens mapping: a 2D thin-plate spline through the lens landmarks.
 *
 * The thin-plate spline (basis U(r) = r^2 ln r, sigma 1: vtkThinPlateSplineTransform's R2LogR)
 * through the 32 landmarks of a vtkFisheyeLensLandmarks, solved in slice-local 2D coordinates
 * (u, v). Solving in 2D (rather than on coplanar 3D world points, as the thesis' reference
 * implementation did) makes the XY, YZ and XZ lenses identical and avoids the degenerate bulk
 * transform of coplanar landmarks off the XY plane.
 *
 * Map() is the sampling direction: an output point p of the lensed slice shows the input at
 * T(p), so T(source_i) = target_i.
 *
 * The spline is the unique interpolant of its landmarks, the same one vtkThinPlateSplineTransform
 * computes for landmarks at (u, v, 0) (the tests compare the two to 1e-9 of the slice size). It is
 * solved here directly as the (N + 3) x (N + 3) system of the 2D spline, in coordinates centred
 * on the landmarks and scaled to unit size for conditioning: vtkThinPlateSplineTransform solves
 * the 3D system and, for coplanar landmarks, regularises it with an eigen decomposition that
 * costs ~5 ms per lens change. GetTransform() returns the equivalent vtkThinPlateSplineTransform
 * (built on first use) for the thesis' vtkImageReslice method and for reference checks.
 *
 * Pure maths: no pipeline code. After SetLandmarks() returns, Map() is read-only and may be
 * called from several threads at once.
 */

#ifndef vtkFisheyeThinPlateSplineMapping_h
#define vtkFisheyeThinPlateSplineMapping_h

#include "FisheyeLensFiltersModule.h" // for export macro
#include "vtkFisheyeLensLandmarks.h"  // for NumberOfLandmarks
#include "vtkSmartPointer.h"          // for vtkSmartPointer

class vtkThinPlateSplineTransform;

class FISHEYELENSFILTERS_EXPORT vtkFisheyeThinPlateSplineMapping
{
public:
  vtkFisheyeThinPlateSplineMapping();
  ~vtkFisheyeThinPlateSplineMapping();
  vtkFisheyeThinPlateSplineMapping(const vtkFisheyeThinPlateSplineMapping&) = delete;
  vtkFisheyeThinPlateSplineMapping& operator=(const vtkFisheyeThinPlateSplineMapping&) = delete;

  /**
   * Solve the spline through these landmarks (once per lens change). Of coincident sources
   * only the first is kept (the fixed landmarks come first). Returns false (and maps every
   * point to itself) when the system is still singular.
   */
  bool SetLandmarks(const vtkFisheyeLensLandmarks& landmarks);

  /**
   * Where the output point (u, v) samples the input: out = T(u, v).
   */
  void Map(double u, double v, double out[2]) const;

  /**
   * The same for n points at once (vectorised): (outU[k], outV[k]) = T(u[k], v[k]).
   */
  void Map(int n, const double* u, const double* v, double* outU, double* outV) const;

  /**
   * The same spline as a vtkThinPlateSplineTransform (R2LogR, sigma 1) on landmarks at
   * (u, v, 0), e.g. for vtkImageReslice::SetResliceTransform. Built on first call.
   */
  vtkThinPlateSplineTransform* GetTransform();

private:
  static constexpr int N = vtkFisheyeLensLandmarks::NumberOfLandmarks;
  vtkFisheyeLensLandmarks Landmarks;
  vtkSmartPointer<vtkThinPlateSplineTransform> Transform;
  double Offset[2] = { 0.0, 0.0 }; // local = (p - Offset) * Scale
  double Scale = 1.0;
  int Count = 0;          // landmarks kept (coincident sources dropped)
  double SourceU[N] = {}; // local coordinates
  double SourceV[N] = {};
  double WeightU[N] = {}; // kernel weights of the local displacement
  double WeightV[N] = {};
  double Affine[6] = {}; // local displacement's affine part: a0 + a1 u + a2 v, ...
};

#endif
