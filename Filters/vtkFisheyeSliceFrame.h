/**
 * @class   vtkFisheyeSliceFrame
 * @brief   Slice-local 2D frame of an axis-aligned slice through an image.
 *
 * vtkFisheyeSliceFrame maps between the world coordinates of an image (origin + index * spacing)
 * and the 2D coordinates (u, v) of one of its axis-aligned slices:
 *
 * | orientation | u | v | normal |
 * |-------------|---|---|--------|
 * | XY          | x | y | z      |
 * | YZ          | y | z | x      |
 * | XZ          | x | z | y      |
 *
 * (u, v) are world units (not indices), so per-axis spacing and a non-zero origin are honoured.
 * The class is pure geometry: it holds no data and runs no pipeline.
 */

#ifndef vtkFisheyeSliceFrame_h
#define vtkFisheyeSliceFrame_h

#include "FisheyeLensFiltersModule.h" // for export macro
#include "vtkFisheyeLensConstants.h"  // for the orientation values

class FISHEYELENSFILTERS_EXPORT vtkFisheyeSliceFrame
{
public:
  enum Orientation
  {
    XY = vtkFisheyeLensConstants::SLICE_XY,
    YZ = vtkFisheyeLensConstants::SLICE_YZ,
    XZ = vtkFisheyeLensConstants::SLICE_XZ
  };

  vtkFisheyeSliceFrame() = default;

  /**
   * Build the frame of the slice with the given orientation through an image with this
   * (whole) extent, origin and spacing.
   */
  vtkFisheyeSliceFrame(
    int orientation, const int extent[6], const double origin[3], const double spacing[3]);

  /**
   * Axis indices (0 = x, 1 = y, 2 = z) of u, v and the slice normal for an orientation.
   */
  static void GetAxes(int orientation, int& uAxis, int& vAxis, int& normalAxis);

  /**
   * Name of an orientation ("XY", "YZ", "XZ"), "?" when out of range.
   */
  static const char* GetOrientationName(int orientation);

  int GetOrientation() const { return this->Orientation; }
  int GetUAxis() const { return this->Axes[0]; }
  int GetVAxis() const { return this->Axes[1]; }
  int GetNormalAxis() const { return this->Axes[2]; }

  ///@{
  /**
   * Number of samples along u and v, and index range along the normal.
   */
  int GetNumberOfU() const { return this->Extent[1] - this->Extent[0] + 1; }
  int GetNumberOfV() const { return this->Extent[3] - this->Extent[2] + 1; }
  int GetFirstSlice() const { return this->Extent[4]; }
  int GetLastSlice() const { return this->Extent[5]; }
  ///@}

  /**
   * In-plane index ranges (u0, u1, v0, v1) followed by the normal's (n0, n1).
   */
  const int* GetLocalExtent() const { return this->Extent; }

  ///@{
  /**
   * Origin and spacing along u and v.
   */
  double GetOriginU() const { return this->Origin[0]; }
  double GetOriginV() const { return this->Origin[1]; }
  double GetSpacingU() const { return this->Spacing[0]; }
  double GetSpacingV() const { return this->Spacing[1]; }
  ///@}

  /**
   * The thesis' "pixel": the smaller of the two in-plane spacings (absolute value).
   */
  double GetPixelSize() const;

  /**
   * In-plane bounds (umin, umax, vmin, vmax) in world units.
   */
  void GetBounds(double bounds[4]) const;

  /**
   * The smaller in-plane side of the slice's bounds, (n - 1) * spacing.
   */
  double GetShortSide() const;

  /**
   * Centre of the slice's in-plane bounds.
   */
  void GetCenter(double& u, double& v) const;

  /**
   * True when both in-plane axes have more than one sample (a real 2D slice).
   */
  bool IsTwoDimensional() const { return this->GetNumberOfU() > 1 && this->GetNumberOfV() > 1; }

  ///@{
  /**
   * World point -> (u, v); (u, v) plus a world coordinate along the normal -> world point.
   */
  void WorldToSlice(const double world[3], double& u, double& v) const;
  void SliceToWorld(double u, double v, double normalCoordinate, double world[3]) const;
  ///@}

  ///@{
  /**
   * (u, v) world units <-> continuous structured indices (i along u, j along v; VTK's absolute
   * indices, world = origin + index * spacing).
   */
  double UToIndex(double u) const { return (u - this->Origin[0]) / this->Spacing[0]; }
  double VToIndex(double v) const { return (v - this->Origin[1]) / this->Spacing[1]; }
  double IndexToU(double i) const { return this->Origin[0] + i * this->Spacing[0]; }
  double IndexToV(double j) const { return this->Origin[1] + j * this->Spacing[1]; }
  ///@}

  /**
   * World coordinate of a slice index along the normal.
   */
  double SliceIndexToNormalCoordinate(int sliceIndex) const
  {
    return this->Origin[2] + sliceIndex * this->Spacing[2];
  }

  /** Same orientation, extent, origin and spacing. */
  bool operator==(const vtkFisheyeSliceFrame& other) const;

private:
  int Orientation = XY;
  int Axes[3] = { 0, 1, 2 };
  int Extent[6] = { 0, -1, 0, -1, 0, -1 }; // u0 u1 v0 v1 n0 n1
  double Origin[3] = { 0.0, 0.0, 0.0 };    // u v n
  double Spacing[3] = { 1.0, 1.0, 1.0 };   // u v n
};

#endif
