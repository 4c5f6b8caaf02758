/**
 * @class   vtkFisheyeSliceFilter
 * @brief   Fish-eye lens on an axis-aligned slice of an image (thesis spline or radial profiles).
 *
 * vtkFisheyeSliceFilter magnifies a disc of an image slice in place while keeping its context.
 * The lens profile (vtkFisheyeLensProfile) says where each output point p samples the input:
 * - Thesis TPS (default), the thesis "Fish-eye lens for CT slice views": 32 landmarks
 *   (vtkFisheyeLensLandmarks) define a 2D thin-plate spline (R2LogR, sigma 1) solved in
 *   slice-local coordinates; it moves the whole slice a little;
 * - Linear, Gaussian, Sarkar-Brown (vtkFisheyeRadialLensProfile): round lenses with centre
 *   magnification Magnification that leave every point at or beyond Radius exactly as it is
 *   (copied, bit for bit).
 * Points that map outside the slice take the nearest edge sample's value.
 *
 * Properties:
 * - SliceOrientation (XY, YZ, XZ) and SliceIndex (index along the normal; default the middle
 *   slice, clamped to the extent with a warning);
 * - Center (world coordinates; the component along the normal is ignored; default the centre
 *   of the slice's bounds), Radius and InnerRadius (world units; defaults
 *   R = min(80 px, 0.4 L), Ri = R * 70 / 80 with px the smaller in-plane spacing and L the
 *   smaller in-plane side of the slice's bounds). Ri < R magnifies, Ri == R is the identity;
 * - Profile and Magnification (the radial profiles' centre magnification, >= 1, default 2;
 *   for Linear and Gaussian InnerRadius is the radius of the flat top of uniform magnification);
 * - SourceCoordinates: adds the point arrays FisheyeSourcePoint (the world position in the
 *   input that each output point shows) and FisheyeMagnification (the local areal
 *   magnification 1 / |det J| of the output -> input mapping);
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
 * Pieces (MPI ranks, streaming): the lens is planned on the whole slice (WHOLE_EXTENT, origin,
 * spacing) and shared by RequestUpdateExtent, RequestData and the probe; the output can be
 * produced piece by piece (CAN_PRODUCE_SUB_EXTENT), each piece giving the whole output's values
 * there bit for bit. A piece asks upstream, as one piece, for its own extent plus the input
 * pixels its warped pixels sample (vtkFisheyeDisplacementGrid::GetSourceExtent), if the producer
 * can produce sub-extents (looked for through ParaView's vtkPVPostFilter), else for the whole
 * extent. Warnings and errors are reported by piece 0 only.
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
#include "vtkFisheyeLensConstants.h"  // for the enumerations and defaults
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer member

#include <memory> // for std::unique_ptr

class vtkFisheyeLensProfile;
class vtkFisheyeSliceFrame;

class FISHEYELENSFILTERS_EXPORT vtkFisheyeSliceFilter : public vtkImageAlgorithm
{
public:
  static vtkFisheyeSliceFilter* New();
  vtkTypeMacro(vtkFisheyeSliceFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The values are vtkFisheyeLensConstants' (one place for the plugin's enumerations).
  enum SliceOrientations
  {
    SLICE_XY = vtkFisheyeLensConstants::SLICE_XY,
    SLICE_YZ = vtkFisheyeLensConstants::SLICE_YZ,
    SLICE_XZ = vtkFisheyeLensConstants::SLICE_XZ
  };

  enum OutputModes
  {
    OUTPUT_SLICE = vtkFisheyeLensConstants::OUTPUT_SLICE,
    OUTPUT_VOLUME = vtkFisheyeLensConstants::OUTPUT_VOLUME,
    OUTPUT_SLICE_IN_VOLUME = vtkFisheyeLensConstants::OUTPUT_SLICE_IN_VOLUME
  };

  enum Interpolations
  {
    INTERPOLATION_NEAREST = vtkFisheyeLensConstants::INTERPOLATION_NEAREST,
    INTERPOLATION_LINEAR = vtkFisheyeLensConstants::INTERPOLATION_LINEAR,
    INTERPOLATION_CUBIC = vtkFisheyeLensConstants::INTERPOLATION_CUBIC
  };

  enum Profiles
  {
    PROFILE_THESIS_TPS = vtkFisheyeLensConstants::PROFILE_THESIS_TPS,
    PROFILE_LINEAR = vtkFisheyeLensConstants::PROFILE_LINEAR,
    PROFILE_GAUSSIAN = vtkFisheyeLensConstants::PROFILE_GAUSSIAN,
    PROFILE_SARKAR_BROWN = vtkFisheyeLensConstants::PROFILE_SARKAR_BROWN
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
   * Inner radius Ri in world units. Thesis TPS (0 < Ri <= R): the input disc of radius Ri is
   * shown inside the lens disc of radius R. Linear and Gaussian (0 < Ri < R): the radius of the
   * flat top, shown at uniform magnification Magnification. Unused by Sarkar-Brown. Default
   * (until set): R * 70 / 80.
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
   * The lens profile (vtkFisheyeLensConstants::Profile): Thesis TPS (default), Linear, Gaussian
   * or Sarkar-Brown.
   */
  vtkSetClampMacro(Profile, int, PROFILE_THESIS_TPS, PROFILE_SARKAR_BROWN);
  vtkGetMacro(Profile, int);
  ///@}

  ///@{
  /**
   * Centre magnification M of the radial profiles, in [1, 16], default 2 (1: the identity).
   * Linear and Gaussian show the flat top (r <= InnerRadius) at uniform magnification M;
   * Sarkar-Brown uses the distortion d = M - 1. Thesis TPS ignores it (its magnification
   * follows from Radius and InnerRadius). NaN is reported at the next update.
   */
  vtkSetClampMacro(Magnification, double, vtkFisheyeLensConstants::MinimumMagnification,
    vtkFisheyeLensConstants::MaximumMagnification);
  vtkGetMacro(Magnification, double);
  ///@}

  ///@{
  /**
   * When on, the output carries two more point arrays for the warped slices: FisheyeSourcePoint
   * (3 doubles: the world position in the input that each output point shows, i.e. where it
   * was sampled, clamped to the slice as the samples are) and FisheyeMagnification (1 double:
   * the local areal magnification 1 / |det J| of the output -> input mapping; exactly 1 where a
   * radial profile leaves the slice unchanged, M^2 at its centre). For radial profiles the
   * magnification is exact; for the thesis spline it is the central difference of the sampled
   * positions. In Volume and Slice in Volume modes the arrays cover the whole output (32 bytes
   * per point). Default off.
   */
  vtkSetClampMacro(SourceCoordinates, vtkTypeBool, 0, 1);
  vtkGetMacro(SourceCoordinates, vtkTypeBool);
  vtkBooleanMacro(SourceCoordinates, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Read-out under the cursor: set a world point on the output slice (does not modify the
   * filter: no re-execution), then GetProbeResult() says, for the lens of the last update,
   * where that output point shows the input from: { on slice (1) or not (0), source x, y, z,
   * nearest input voxel i, j, k, the input's value there (active scalars, else the first point
   * array; component 0; NaN when there is none), areal magnification }. Off the slice, or
   * before the first update, everything but the flag is NaN. With the lens off the source is
   * the point itself. The value is that of this process' input: NaN when the voxel lies outside
   * the piece this process was given (see Probe()).
   */
  void SetProbePoint(double x, double y, double z);
  void SetProbePoint(const double point[3]) { this->SetProbePoint(point[0], point[1], point[2]); }
  vtkGetVector3Macro(ProbePoint, double);
  double* GetProbeResult() VTK_SIZEHINT(9); // ProbeResultSize
  static constexpr int ProbeResultSize = 9;
  ///@}

  /**
   * What Probe() knew of a point.
   */
  enum ProbeStatus
  {
    PROBE_OFF_SLICE = 0,      ///< not on the last update's slice (or no update yet)
    PROBE_VALUE_HERE = 1,     ///< on the slice; the voxel is in this process' input
    PROBE_VALUE_ELSEWHERE = 2 ///< on the slice; the voxel is in another piece (value NaN)
  };

  /**
   * The probe of GetProbeResult() for any world point, without touching ProbePoint. The source
   * position, voxel and magnification depend only on the lens, which is the same on every
   * process (it lives in the whole slice's frame); the value needs the voxel, which only the
   * processes whose input piece holds it have. Distributed callers merge the processes' results
   * by status (vtkPVFisheyeProbeInformation in the ParaView plugin does).
   */
  int Probe(const double point[3], double result[ProbeResultSize]) const;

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
  int Profile = PROFILE_THESIS_TPS;
  double Magnification = vtkFisheyeLensConstants::DefaultMagnification;
  vtkTypeBool SourceCoordinates = 0;
  double ProbePoint[3] = { 0.0, 0.0, 0.0 };
  double ProbeResult[ProbeResultSize] = {};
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

  // The lens of the whole slice frame and the lens properties, shared by RequestUpdateExtent,
  // RequestData and the probe; remade when either changes.
  struct LensPlan;
  std::shared_ptr<LensPlan> Plan;
  std::shared_ptr<LensPlan> PlanLens(const vtkFisheyeSliceFrame& frame);

  // The last update's lens (for the probe): its input, plan, slice index and normal coordinate.
  struct LastLens;
  std::unique_ptr<LastLens> Last;

  // The output's whole extent for an input's whole extent; this piece of the output's update
  // extent (false when empty); what the piece needs of the input.
  void OutputWholeExtent(const int whole[6], int outWhole[6]);
  bool GetOutputPiece(vtkInformation* outInfo, const int whole[6], int piece[6]);
  void RequestedInputExtent(
    vtkInformation* inInfo, const int whole[6], const int piece[6], int requested[6]);

  // One update, step by step (RequestData).
  struct UpdateState;
  bool DecideLens(UpdateState& u);
  void AcquireOutputArrays(UpdateState& u);
  void PrepareSliceInVolume(UpdateState& u);
  bool WarpSlices(UpdateState& u);
  void AddSourceCoordinates(UpdateState& u);
  void FinishOutput(UpdateState& u);

private:
  vtkFisheyeSliceFilter(const vtkFisheyeSliceFilter&) = delete;
  void operator=(const vtkFisheyeSliceFilter&) = delete;

  int ClampedSliceIndex(const int wholeExtent[6], bool warn);
};

#endif
