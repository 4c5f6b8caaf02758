/**
 * @class   vtkFisheyeSliceFilter
 * @brief   Fish-eye lens on an axis-aligned slice of an image (thesis thin-plate-spline lens).
 *
 * vtkFisheyeSliceFilter magnifies a disc of an image slice in place while keeping its context,
 * as the thesis "Fish-eye lens for CT slice views" does: 32 landmarks (vtkFisheyeLensLandmarks)
 * define a 2D thin-plate spline (vtkFisheyeThinPlateSplineMapping, R2LogR, sigma 1) solved in
 * slice-local coordinates, and an output point p shows the input at T(p). Points that map
 * outside the slice take the nearest edge sample's value.
 *
 * Properties:
 * - SliceOrientation (XY, YZ, XZ) and SliceIndex (index along the normal; default the middle
 *   slice, clamped to the extent with a warning);
 * - Center (world coordinates; the component along the normal is ignored; default the centre
 *   of the slice's bounds), Radius and InnerRadius (world units; defaults
 *   R = min(80 px, 0.4 L), Ri = R * 70 / 80 with px the smaller in-plane spacing and L the
 *   smaller in-plane side of the slice's bounds). Ri < R magnifies, Ri == R is the identity;
 * - Interpolation (nearest, linear, cubic);
 * - OutputMode: Slice (the one slice at SliceIndex, lying exactly on the input), Volume (every
 *   slice along the normal warped by the same 2D lens) or Slice in Volume (the input volume with
 *   only the slice at SliceIndex warped: what views that cut the data themselves, such as
 *   ParaView's Orthographic Slice View, need to show the lens);
 * - LensEnabled: off passes the data through unchanged (shallowly whenever the input holds no
 *   more than the output).
 *
 * Until SliceIndex, Center, Radius or InnerRadius is set, its default is derived from the
 * input; ResetLensToInputDefaults() returns to that. The same defaults are published after
 * RequestInformation by the Get...Default() methods (ParaView's domains read them).
 *
 * All point-data arrays of any numeric type and component count are warped and the active
 * attributes stay active; cell data is dropped (with a warning once). Invalid lens settings
 * give an error naming the property and the unwarped slice or volume. The input is never
 * modified.
 *
 * For interactive use (ParaView re-reads every output after every update) the warped arrays
 * carry their value ranges in VTK's range caches (vtkFisheyeArrayRange: per component, finite,
 * and L2 norm, as vtkDataArray::GetRange() and GetFiniteRange() would compute them), gathered
 * while the rows are written; and output arrays are recycled: the filter rewrites its last
 * output's arrays when nothing else references them and, in Slice mode, also keeps the arrays
 * of the update before (a view's representation holding the previous output keeps that one
 * untouched and the filter writes the other), so that steady lens moves allocate nothing. A
 * Volume or Slice in Volume output held elsewhere gets new arrays instead (no second copy of a
 * volume is kept). Pass-through outputs (LensEnabled off, invalid lens) are the input's arrays,
 * untouched, and release the kept ones.
 */

#ifndef vtkFisheyeSliceFilter_h
#define vtkFisheyeSliceFilter_h

#include "FisheyeLensFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <memory> // for std::unique_ptr

class FISHEYELENSFILTERS_EXPORT vtkFisheyeSliceFilter : public vtkImageAlgorithm
{
public:
  static vtkFisheyeSliceFilter* New();
  vtkTypeMacro(vtkFisheyeSliceFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SliceOrientations
  {
    SLICE_XY = 0,
    SLICE_YZ = 1,
    SLICE_XZ = 2
  };

  enum OutputModes
  {
    OUTPUT_SLICE = 0,
    OUTPUT_VOLUME = 1,
    OUTPUT_SLICE_IN_VOLUME = 2
  };

  enum Interpolations
  {
    INTERPOLATION_NEAREST = 0,
    INTERPOLATION_LINEAR = 1,
    INTERPOLATION_CUBIC = 2
  };

  ///@{
  /**
   * Orientation of the slice: XY (normal z), YZ (normal x) or XZ (normal y). Default XY.
   */
  vtkSetClampMacro(SliceOrientation, int, SLICE_XY, SLICE_XZ);
  vtkGetMacro(SliceOrientation, int);
  void SetSliceOrientationToXY() { this->SetSliceOrientation(SLICE_XY); }
  void SetSliceOrientationToYZ() { this->SetSliceOrientation(SLICE_YZ); }
  void SetSliceOrientationToXZ() { this->SetSliceOrientation(SLICE_XZ); }
  ///@}

  ///@{
  /**
   * Index of the slice along the normal. Default (until set): the middle slice,
   * (first + last) / 2 rounded down. Out-of-range values are clamped with a warning.
   */
  void SetSliceIndex(int index);
  vtkGetMacro(SliceIndex, int);
  ///@}

  ///@{
  /**
   * Lens centre in world coordinates; the component along the slice normal is ignored.
   * Default (until set): the centre of the slice's bounds.
   */
  void SetCenter(double x, double y, double z);
  void SetCenter(const double center[3]) { this->SetCenter(center[0], center[1], center[2]); }
  vtkGetVector3Macro(Center, double);
  ///@}

  ///@{
  /**
   * Lens radius R in world units (> 0). Default (until set): min(80 px, 0.4 L).
   */
  void SetRadius(double radius);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /**
   * Inner radius Ri in world units, 0 < Ri <= R: the input disc of radius Ri is shown inside
   * the lens disc of radius R. Default (until set): R * 70 / 80.
   */
  void SetInnerRadius(double innerRadius);
  vtkGetMacro(InnerRadius, double);
  ///@}

  /**
   * Forget SliceIndex, Center, Radius and InnerRadius: use the input-derived defaults again.
   */
  void ResetLensToInputDefaults();

  /**
   * The input-derived defaults for a slice orientation of an image with this whole extent,
   * origin and spacing: the middle slice index ((first + last) / 2 rounded down), the centre of
   * that slice's bounds (world coordinates), R = min(80 px, 0.4 L) and Ri = R * 70 / 80 (px the
   * smaller in-plane spacing, L the smaller in-plane side). What the filter uses until the
   * properties are set; ParaView's panel takes them when Slice Orientation is edited. False
   * (nothing written) for an empty extent.
   */
  static bool GetLensDefaults(int orientation, const int extent[6], const double origin[3],
    const double spacing[3], int& sliceIndex, double center[3], double& radius,
    double& innerRadius);

  ///@{
  /**
   * Interpolation of the warped samples. Default linear.
   */
  vtkSetClampMacro(Interpolation, int, INTERPOLATION_NEAREST, INTERPOLATION_CUBIC);
  vtkGetMacro(Interpolation, int);
  ///@}

  ///@{
  /**
   * Slice (default): the one slice at SliceIndex; Volume: every slice along the normal warped;
   * Slice in Volume: the input's extent with only the slice at SliceIndex warped and every other
   * slice a copy of the input. In that mode the output owns a copy of the volume; a lens move
   * rewrites only the lens slice of it (and a slice change restores the old one) when its arrays
   * are held by nothing but the output, else (e.g. a ParaView representation holds them) the
   * volume is copied again.
   */
  vtkSetClampMacro(OutputMode, int, OUTPUT_SLICE, OUTPUT_SLICE_IN_VOLUME);
  vtkGetMacro(OutputMode, int);
  ///@}

  ///@{
  /**
   * When off, the slice (or volume) passes through unwarped. Default on.
   */
  vtkSetClampMacro(LensEnabled, vtkTypeBool, 0, 1);
  vtkGetMacro(LensEnabled, vtkTypeBool);
  vtkBooleanMacro(LensEnabled, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Threads for the per-pixel work (0, the default: all hardware threads). The filter runs
   * its own threads, independent of vtkSMPTools' backend and vtkMultiThreader's global cap.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Input-derived values, valid after RequestInformation (UpdateInformation()): the slice
   * index range along the normal [first, last], the input's bounds (xmin, xmax, ymin, ymax,
   * zmin, zmax), and the default Radius / InnerRadius (both entries equal). ParaView's domains
   * derive the properties' defaults from these.
   */
  vtkGetVector2Macro(SliceIndexRange, int);
  vtkGetVector6Macro(InputBounds, double);
  vtkGetVector2Macro(RadiusDefault, double);
  vtkGetVector2Macro(InnerRadiusDefault, double);
  ///@}

protected:
  vtkFisheyeSliceFilter();
  ~vtkFisheyeSliceFilter() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int SliceOrientation = SLICE_XY;
  int SliceIndex = 0;
  double Center[3] = { 0.0, 0.0, 0.0 };
  double Radius = 1.0;
  double InnerRadius = 1.0;
  int Interpolation = INTERPOLATION_LINEAR;
  int OutputMode = OUTPUT_SLICE;
  vtkTypeBool LensEnabled = 1;
  int NumberOfThreads = 0;

  // Which lens properties were set explicitly (the others follow the input).
  bool SliceIndexSet = false;
  bool CenterSet = false;
  bool RadiusSet = false;
  bool InnerRadiusSet = false;

  int SliceIndexRange[2] = { 0, 0 };
  double InputBounds[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
  double RadiusDefault[2] = { 0.0, 0.0 };
  double InnerRadiusDefault[2] = { 0.0, 0.0 };

  // One-time warnings.
  bool WarnedCellData = false;
  bool WarnedDirection = false;

  // Slice in Volume: what the output arrays hold, so that a lens move can rewrite one slice.
  struct SliceInVolumeState;
  std::unique_ptr<SliceInVolumeState> SliceInVolume;

  // The arrays the filter wrote in its last updates, reused when nothing else holds them.
  struct OutputArrayPool;
  std::unique_ptr<OutputArrayPool> OutputArrays;

private:
  vtkFisheyeSliceFilter(const vtkFisheyeSliceFilter&) = delete;
  void operator=(const vtkFisheyeSliceFilter&) = delete;

  int ClampedSliceIndex(const int wholeExtent[6], bool warn);
};

#endif
