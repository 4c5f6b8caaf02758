/**
 * @class   vtkFisheyeLensLandmarks
 * @brief   The thesis' 32 thin-plate-spline landmarks of a fish-eye lens in slice coordinates.
 *
 * Landmark layout (thesis chapter 4.3), all in slice-local 2D coordinates (u, v) in world units,
 * "px" being the frame's pixel size (the smaller in-plane spacing):
 *
 * - 0-7: the slice's four corners and four edge midpoints (source == target), computed from the
 *   true in-plane bounds (so a non-zero origin is honoured);
 * - 8-15: a ring at R + 15 px around the centre (source == target);
 * - 16-23: a ring at R + 80 px (source == target);
 * - 24-31: source on the lens radius R, target on the inner radius Ri.
 *
 * Ring landmarks are at k * 45 degrees, k = 0..7, from +u towards +v. An output point at the
 * source ring (R) samples the input at the target ring (Ri): Ri < R magnifies.
 *
 * The class is pure geometry; it neither solves nor evaluates the spline.
 */

#ifndef vtkFisheyeLensLandmarks_h
#define vtkFisheyeLensLandmarks_h

#include "FisheyeLensFiltersModule.h" // for export macro

class vtkFisheyeSliceFrame;

class FISHEYELENSFILTERS_EXPORT vtkFisheyeLensLandmarks
{
public:
  static constexpr int NumberOfLandmarks = 32;
  static constexpr double NearRingOffsetPixels = 15.0;
  static constexpr double FarRingOffsetPixels = 80.0;

  vtkFisheyeLensLandmarks() = default;

  /**
   * Compute the landmarks of a lens centred at (centerU, centerV) with radius and inner radius
   * in world units on the slice described by frame.
   */
  void Compute(const vtkFisheyeSliceFrame& frame, double centerU, double centerV, double radius,
    double innerRadius);

  ///@{
  /**
   * Landmark i as (u, v), 0 <= i < NumberOfLandmarks.
   */
  const double* GetSource(int i) const { return this->Source[i]; }
  const double* GetTarget(int i) const { return this->Target[i]; }
  ///@}

private:
  double Source[NumberOfLandmarks][2] = {};
  double Target[NumberOfLandmarks][2] = {};
};

#endif
