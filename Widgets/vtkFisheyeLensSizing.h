/**
 * @class   vtkFisheyeLensSizing
 * @brief   The thesis' keyboard rules for the lens radius R and inner radius Ri (Algorithm 4.3).
 *
 * vtkFisheyeLensSizing holds a lens radius R and inner radius Ri in world units together with
 * the slice's pixel size px (the smaller in-plane spacing, vtkFisheyeSliceFrame::GetPixelSize)
 * and applies the thesis' keys to them. All rules are stated in pixels (r = R / px,
 * ri = Ri / px); a value within 1e-6 px of a whole pixel counts as that whole pixel, so sums of
 * world-unit steps do not drift across a boundary.
 *
 * Ranges (the "clamps"), applied after every key and by Clamp():
 * - r in [2, 220] px;
 * - ri in [max(1, r - 22), r] px. For r > 10 px this is the thesis' [r - 22, r] whenever
 *   r - 22 >= 1; for r <= 10 px (and, so that Ri stays positive, up to r = 23 px) the lower end is
 *   1 px. One rule therefore covers both of the cases and is continuous in r.
 *
 * Keys ('+' / '-' change R, Ctrl '+' / Ctrl '-' change Ri; Ctrl '+' = stronger magnification =
 * smaller Ri). Steps never jump across the 10 px boundary: a step that would cross it stops
 * exactly at 10 px, and from there the next step is the one of the other side.
 * - '+': r < 10 -> min(r + 1, 10); r >= 10 -> r + 10. Then clamp r.
 * - '-': r > 10 -> max(r - 10, 10); r <= 10 -> r - 1. Then clamp r.
 *   Ri moves with R by the same (clamped) amount, then Ri is clamped to the range of the new R.
 *   From the default 80 px: '-' gives 70, 60, ..., 20, 10, 9, ..., 2; '+' from 2 gives 3, ...,
 *   10, 20, ..., 220.
 * - Ctrl '+' (smaller Ri): ri > 10 -> max(ri - 2, 10); ri <= 10 -> ri - 1. Then clamp ri.
 * - Ctrl '-' (larger Ri): ri < 10 -> min(ri + 1, 10); ri >= 10 -> ri + 2. Then clamp ri.
 *   The step size follows Ri itself (the radius being changed), like the R keys follow R.
 *
 * A key at a clamp leaves the values unchanged (Apply() returns false). Toggling the lens does
 * not involve this class; the values simply stay where they are.
 *
 * The class is pure arithmetic: no pipeline, no rendering.
 */

#ifndef vtkFisheyeLensSizing_h
#define vtkFisheyeLensSizing_h

#include "FisheyeLensWidgetsModule.h" // for export macro

class FISHEYELENSWIDGETS_EXPORT vtkFisheyeLensSizing
{
public:
  ///@{
  /**
   * The thesis' numbers, in pixels.
   */
  static constexpr double DefaultRadiusPixels = 80.0;
  static constexpr double DefaultInnerRadiusPixels = 70.0;
  static constexpr double MinimumRadiusPixels = 2.0;
  static constexpr double MaximumRadiusPixels = 220.0;
  static constexpr double MinimumInnerRadiusPixels = 1.0;
  static constexpr double MaximumStrengthPixels = 22.0; // largest R - Ri
  static constexpr double RadiusStepPixels = 10.0;
  static constexpr double InnerRadiusStepPixels = 2.0;
  static constexpr double FineStepPixels = 1.0;
  static constexpr double FineStepBoundaryPixels = 10.0;
  ///@}

  enum Action
  {
    NoAction = 0,
    IncreaseRadius,        // '+'
    DecreaseRadius,        // '-'
    IncreaseMagnification, // Ctrl '+': smaller Ri
    DecreaseMagnification  // Ctrl '-': larger Ri
  };

  /**
   * Pixel size 1, R = 80 px, Ri = 70 px.
   */
  vtkFisheyeLensSizing() = default;

  /**
   * Pixel size (> 0, else 1) and radii in world units; the radii are clamped.
   */
  vtkFisheyeLensSizing(double pixelSize, double radius, double innerRadius);

  ///@{
  /**
   * The slice's pixel size in world units (> 0; other values are ignored).
   */
  void SetPixelSize(double pixelSize);
  double GetPixelSize() const { return this->PixelSize; }
  ///@}

  /**
   * Set R and Ri in world units, clamped to the ranges above.
   */
  void SetRadii(double radius, double innerRadius);

  double GetRadius() const { return this->Radius; }
  double GetInnerRadius() const { return this->InnerRadius; }

  /**
   * Apply one key's action; true when R or Ri changed.
   */
  bool Apply(Action action);

  /**
   * The action of a key: keySym as VTK/Qt spell it ("plus", "KP_Add", "minus", "KP_Subtract",
   * "equal" with shift = '+'), else keyCode '+' / '-' (and '=' with shift); control selects the
   * Ctrl variants. NoAction for any other key.
   */
  static Action GetKeyAction(const char* keySym, int keyCode, bool control, bool shift);

  ///@{
  /**
   * The clamps in world units for a pixel size: R into [2, 220] px, Ri into
   * [max(1, R - 22), R] px for the given R.
   */
  static double ClampRadius(double pixelSize, double radius);
  static double ClampInnerRadius(double pixelSize, double radius, double innerRadius);
  static void GetInnerRadiusRange(double pixelSize, double radius, double range[2]);
  ///@}

  ///@{
  /**
   * The steps in pixels for a value in pixels (see the class description).
   */
  static double NextRadiusUp(double radiusPixels);
  static double NextRadiusDown(double radiusPixels);
  static double NextInnerRadiusUp(double innerRadiusPixels);
  static double NextInnerRadiusDown(double innerRadiusPixels);
  ///@}

private:
  static double StepUp(double value, double step);
  static double StepDown(double value, double step);

  double PixelSize = 1.0;
  double Radius = DefaultRadiusPixels;
  double InnerRadius = DefaultInnerRadiusPixels;
};

#endif
