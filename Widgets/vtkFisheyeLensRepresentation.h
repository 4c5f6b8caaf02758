/**
 * @class   vtkFisheyeLensRepresentation
 * @brief   Draws the fish-eye lens in its slice plane and maps mouse motion to lens changes.
 *
 * The lens lives in an axis-aligned slice plane: SliceOrientation (XY, YZ, XZ as in
 * vtkFisheyeSliceFilter and vtkFisheyeSliceFrame) and SlicePosition, the slice's world
 * coordinate along the normal. The image's bounds (PlaceWidget or SetImageBounds) and spacing
 * (SetImageSpacing) give the slice frame and so the thesis' pixel size px (the smaller in-plane
 * spacing), used for the clamps of the radii (vtkFisheyeLensSizing).
 *
 * The lens profile (Profile: Thesis TPS, Linear, Gaussian, Sarkar-Brown, as the filter's) says
 * what InnerRadius is and how it may change: the ring the thesis' spline shows the input ring
 * InnerRadius on (Thesis TPS), the flat top (Linear, Gaussian), or nothing (Sarkar-Brown: the
 * inner ring is neither drawn nor grabbed). Magnification, the radial profiles' centre
 * magnification, is stored here for the widget's Ctrl + / Ctrl - keys.
 *
 * Drawn (all lines, no lighting):
 * - the lens outline at Radius, LensColor (orange by default), LineWidth px wide;
 * - a thinner circle at InnerRadius (half the width, at least 1 px), same colour; not for
 *   Sarkar-Brown;
 * - a small cross at the Center, CenterMarkSize px on each side on screen.
 * Every line has a dark halo (HaloColor, 2 px wider, drawn just behind it), so it stays visible
 * on light and dark colormaps alike. Circles are rebuilt from their size on screen (chord error
 * below 0.1 px, at least 64 segments), so they stay round at any zoom. The lines lie slightly
 * off the slice plane towards the camera (halo 0.25 px, colour 0.5 px, px in world units) so the
 * image in the plane does not hide them; on screen that offset is invisible for a 2D camera.
 *
 * Interaction states (ComputeInteractionState, tolerance Tolerance display pixels):
 * OnOutline (near the outline: resize R), OnInnerRing (near the inner ring: resize Ri), Inside
 * (elsewhere inside R: move), Outside. Near both rings the nearer wins (the outline on a tie).
 * During an interaction the cursor is intersected with the slice plane:
 * - Inside: the Center follows the motion;
 * - OnOutline: R changes by the change of the cursor's distance from the Center, and Ri by the
 *   same amount (as with the '+' / '-' keys);
 * - OnInnerRing: Ri changes by the change of that distance, R stays.
 * R is then clamped to [2, 220] px and Ri to the profile's range (vtkFisheyeLensSizing): the
 * thesis' [max(1, R - 22), R] px, or [1, R - 1] px for the radial profiles (the flat top strictly
 * inside the lens).
 *
 * The setters store their values as given (ParaView pushes the filter's values); only the
 * interactions apply the clamps. The Center always keeps SlicePosition as its coordinate along
 * the normal. With LensVisibility off nothing is drawn and every position is Outside.
 */

#ifndef vtkFisheyeLensRepresentation_h
#define vtkFisheyeLensRepresentation_h

#include "FisheyeLensWidgetsModule.h" // for export macro
#include "vtkWidgetRepresentation.h"

#include <memory> // for std::unique_ptr

class vtkPropCollection;
class vtkViewport;
class vtkWindow;

class FISHEYELENSWIDGETS_EXPORT vtkFisheyeLensRepresentation : public vtkWidgetRepresentation
{
public:
  static vtkFisheyeLensRepresentation* New();
  vtkTypeMacro(vtkFisheyeLensRepresentation, vtkWidgetRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum InteractionStateType
  {
    Outside = 0,
    Inside,
    OnOutline,
    OnInnerRing
  };

  enum SliceOrientations
  {
    SLICE_XY = 0,
    SLICE_YZ = 1,
    SLICE_XZ = 2
  };

  ///@{
  /**
   * Orientation of the slice plane (XY: normal z, YZ: normal x, XZ: normal y). Default XY.
   * Changing it moves SlicePosition to the Center's coordinate along the new normal, so the
   * Center stays where it is until SlicePosition is set.
   */
  void SetSliceOrientation(int orientation);
  vtkGetMacro(SliceOrientation, int);
  ///@}

  ///@{
  /**
   * World coordinate of the slice plane along its normal. Default 0. Also sets the Center's
   * coordinate along the normal.
   */
  void SetSlicePosition(double position);
  vtkGetMacro(SlicePosition, double);
  ///@}

  ///@{
  /**
   * Lens centre in world coordinates; its component along the normal is replaced by
   * SlicePosition. Default (0, 0, 0).
   */
  void SetCenter(double x, double y, double z);
  void SetCenter(const double center[3]) { this->SetCenter(center[0], center[1], center[2]); }
  vtkGetVector3Macro(Center, double);
  ///@}

  ///@{
  /**
   * Lens radius R and inner radius Ri in world units. Defaults 80 and 70 (the thesis' pixels,
   * vtkFisheyeLensConstants).
   */
  vtkSetMacro(Radius, double);
  vtkGetMacro(Radius, double);
  vtkSetMacro(InnerRadius, double);
  vtkGetMacro(InnerRadius, double);
  ///@}

  ///@{
  /**
   * The lens profile (vtkFisheyeLensConstants::Profile, clamped to its range): Thesis TPS
   * (default), Linear, Gaussian, Sarkar-Brown. Sarkar-Brown hides the inner ring.
   */
  vtkSetClampMacro(Profile, int, 0, 3);
  vtkGetMacro(Profile, int);
  ///@}

  /**
   * Whether the profile shows (and lets one drag) the inner ring: all but Sarkar-Brown.
   */
  bool HasInnerRing() const;

  ///@{
  /**
   * Centre magnification of the radial profiles (stored as given; the keys keep it within
   * [1, 16]). Default 2. Thesis TPS does not use it.
   */
  vtkSetMacro(Magnification, double);
  vtkGetMacro(Magnification, double);
  ///@}

  ///@{
  /**
   * Whether the lens is shown (and can be grabbed). Default on. The widget's follow-cursor
   * toggle (key O) switches it; a filter's LensEnabled is meant to follow it.
   */
  vtkSetClampMacro(LensVisibility, vtkTypeBool, 0, 1);
  vtkGetMacro(LensVisibility, vtkTypeBool);
  vtkBooleanMacro(LensVisibility, vtkTypeBool);
  ///@}

  ///@{
  /**
   * The image's bounds (xmin, xmax, ymin, ymax, zmin, zmax) and spacing; they define the slice
   * frame and its pixel size. Defaults: unit cube, spacing 1.
   */
  vtkSetVector6Macro(ImageBounds, double);
  vtkGetVector6Macro(ImageBounds, double);
  vtkSetVector3Macro(ImageSpacing, double);
  vtkGetVector3Macro(ImageSpacing, double);
  ///@}

  /**
   * The thesis' pixel size of the slice: the smaller in-plane spacing (vtkFisheyeSliceFrame).
   */
  double GetPixelSize() const;

  ///@{
  /**
   * Colour of the rings and the centre mark (default orange 1, 0.5, 0) and of their halo
   * (default black).
   */
  vtkSetVector3Macro(LensColor, double);
  vtkGetVector3Macro(LensColor, double);
  vtkSetVector3Macro(HaloColor, double);
  vtkGetVector3Macro(HaloColor, double);
  ///@}

  ///@{
  /**
   * Width of the outline in display pixels (the inner ring is half as wide, at least 1 px).
   * Default 2.
   */
  vtkSetClampMacro(LineWidth, double, 1.0, 20.0);
  vtkGetMacro(LineWidth, double);
  ///@}

  ///@{
  /**
   * Half-size of the centre cross in display pixels. Default 5.
   */
  vtkSetClampMacro(CenterMarkSize, double, 1.0, 100.0);
  vtkGetMacro(CenterMarkSize, double);
  ///@}

  ///@{
  /**
   * Distance in display pixels within which a ring is grabbed. Default 6.
   */
  vtkSetClampMacro(Tolerance, int, 1, 100);
  vtkGetMacro(Tolerance, int);
  ///@}

  /**
   * Intersect the ray through display point (x, y) with the slice plane; false (world
   * untouched) without a renderer or when the view is edge-on to the plane.
   */
  bool DisplayToSlice(double x, double y, double world[3]);

  /**
   * Number of segments of the outline circle at the last build.
   */
  int GetNumberOfOutlineSegments() const;

  ///@{
  /**
   * vtkWidgetRepresentation API. PlaceWidget(bounds) sets ImageBounds and centres the lens on
   * the slice (SlicePosition is kept when inside the bounds, else set to their middle); the
   * radii are not changed.
   */
  void PlaceWidget(double bounds[6]) override;
  void BuildRepresentation() override;
  int ComputeInteractionState(int X, int Y, int modify = 0) override;
  void StartWidgetInteraction(double eventPos[2]) override;
  void WidgetInteraction(double eventPos[2]) override;
  void EndWidgetInteraction(double eventPos[2]) override;
  vtkSetClampMacro(InteractionState, int, Outside, OnInnerRing);
  ///@}

  ///@{
  /**
   * vtkProp API.
   */
  double* GetBounds() VTK_SIZEHINT(6) override;
  void GetActors(vtkPropCollection* actors) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  int RenderOpaqueGeometry(vtkViewport* viewport) override;
  int RenderTranslucentPolygonalGeometry(vtkViewport* viewport) override;
  vtkTypeBool HasTranslucentPolygonalGeometry() override;
  ///@}

protected:
  vtkFisheyeLensRepresentation();
  ~vtkFisheyeLensRepresentation() override;

  int SliceOrientation = SLICE_XY;
  double SlicePosition = 0.0;
  double Center[3] = { 0.0, 0.0, 0.0 };
  // Radius, InnerRadius, Profile and Magnification: set in the constructor from
  // vtkFisheyeLensConstants.
  double Radius = 0.0;
  double InnerRadius = 0.0;
  int Profile = 0;
  double Magnification = 0.0;
  vtkTypeBool LensVisibility = 1;
  double ImageBounds[6] = { 0.0, 1.0, 0.0, 1.0, 0.0, 1.0 };
  double ImageSpacing[3] = { 1.0, 1.0, 1.0 };
  double LensColor[3] = { 1.0, 0.5, 0.0 };
  double HaloColor[3] = { 0.0, 0.0, 0.0 };
  double LineWidth = 2.0;
  double CenterMarkSize = 5.0;
  int Tolerance = 6;

  // State at StartWidgetInteraction.
  double StartPoint[3] = { 0.0, 0.0, 0.0 };
  double StartCenter[3] = { 0.0, 0.0, 0.0 };
  double StartRadius = 0.0;
  double StartInnerRadius = 0.0;
  bool StartPointValid = false;

private:
  vtkFisheyeLensRepresentation(const vtkFisheyeLensRepresentation&) = delete;
  void operator=(const vtkFisheyeLensRepresentation&) = delete;

  // In-plane distance of a world point from the Center.
  double InPlaneDistance(const double world[3]) const;
  // Display pixels per world unit at the Center (0 without a renderer).
  double DisplayScale();
  // Whether a drawing layer is shown for the profile (the inner ring's are not for Sarkar-Brown).
  bool IsLayerShown(int layer) const;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
