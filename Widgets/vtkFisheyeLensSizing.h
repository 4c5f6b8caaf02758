/**
 * @class   vtkFisheyeLensSizing
 * @brief   The lens' keyboard rules for the radius R, the inner radius Ri and the magnification
 *          M: the thesis' (Algorithm 4.3) for Thesis TPS, and those of the radial profiles.
 *
 * vtkFisheyeLensSizing holds a lens radius R and inner radius Ri in world units together with
 * the slice's pixel size px (the smaller in-plane spacing, vtkFisheyeSliceFrame::GetPixelSize),
 * the lens profile (vtkFisheyeLensConstants::Profile, default Thesis TPS) and the radial
 * profiles' centre magnification M, and applies the keys to them. All radius rules are stated in
 * pixels (r = R / px, ri = Ri / px); a value within 1e-6 px of a whole pixel counts as that whole
 * pixel, so sums of world-unit steps do not drift across a boundary.
 *
 * Thesis TPS (the default profile) ranges (the "clamps"), applied after every key and by the
 * setters:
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
 * The radial profiles (Linear, Gaussian, Sarkar-Brown) keep the R keys and their clamps, and
 * change the magnification instead of Ri with Ctrl:
 * - ri in [1, r - 1] px: the flat top of Linear and Gaussian must lie strictly inside the lens
 *   (0 < Ri < R); Sarkar-Brown does not use Ri but keeps it in the same range, so that a switch
 *   to Linear or Gaussian finds a valid flat top. '+' / '-' move Ri with R as for the thesis,
 *   then clamp it to this range.
 * - Ctrl '+' (stronger): M * 1.25; Ctrl '-' (weaker): M / 1.25; M in [1, 16]
 *   (vtkFisheyeLensConstants::MinimumMagnification, MaximumMagnification), a step past an end
 *   stops at it. From the default 2: Ctrl '+' gives 2.5, 3.125, ..., 14.90, 16; Ctrl '-' gives
 *   1.6, 1.28, 1.024, 1. The thesis ignores M and its keys leave M unchanged.
 *
 * A key at a clamp leaves the values unchanged (Apply() returns false). Toggling the lens does
 * not involve this class; the values simply stay where they are.
 *
 * The class is pure arithmetic: no pipeline, no rendering.
 */

#ifndef vtkFisheyeLensSizing_h
#define vtkFisheyeLensSizing_h

#include "FisheyeLensWidgetsModule.h" // for export macro
#include "vtkFisheyeLensConstants.h"  // for the profiles and the defaults

class FISHEYELENSWIDGETS_EXPORT vtkFisheyeLensSizing
{
public:
  ///@{
  /**
   * The thesis' numbers, in pixels.
   */
  static constexpr double DefaultRadiusPixels = vtkFisheyeLensConstants::DefaultRadiusPixels;
  static constexpr double DefaultInnerRadiusPixels =
    vtkFisheyeLensConstants::DefaultInnerRadiusPixels;
  static constexpr double MinimumRadiusPixels = 2.0;
  static constexpr double MaximumRadiusPixels = 220.0;
  static constexpr double MinimumInnerRadiusPixels = 1.0;
  static constexpr double MaximumStrengthPixels = 22.0; // largest R - Ri
  static constexpr double RadiusStepPixels = 10.0;
  static constexpr double InnerRadiusStepPixels = 2.0;
  static constexpr double FineStepPixels = 1.0;
  static constexpr double FineStepBoundaryPixels = 10.0;
  ///@}

  ///@{
  /**
   * The radial profiles' numbers: the smallest rim R - Ri of a flat top in pixels, the
   * magnification range and the factor of one Ctrl '+' / Ctrl '-'.
   */
  static constexpr double MinimumRadialRimPixels = 1.0;
  static constexpr double MinimumMagnification = vtkFisheyeLensConstants::MinimumMagnification;
  static constexpr double MaximumMagnification = vtkFisheyeLensConstants::MaximumMagnification;
  static constexpr double DefaultMagnification = vtkFisheyeLensConstants::DefaultMagnification;
  static constexpr double MagnificationStep = 1.25;
  ///@}

  enum Action
  {
    NoAction = 0,
    IncreaseRadius,        // '+'
    DecreaseRadius,        // '-'
    IncreaseMagnification, // Ctrl '+': smaller Ri (thesis), M * 1.25 (radial profiles)
    DecreaseMagnification  // Ctrl '-': larger Ri (thesis), M / 1.25 (radial profiles)
  };

  /**
   * Pixel size 1, R = 80 px, Ri = 70 px, Thesis TPS, M = 2.
   */
  vtkFisheyeLensSizing() = default;

  /**
   * Pixel size (> 0, else 1) and radii in world units; the radii are clamped (for
   * profile, default Thesis TPS).
   */
  vtkFisheyeLensSizing(double pixelSize, double radius, double innerRadius,
    int profile = vtkFisheyeLensConstants::PROFILE_THESIS_TPS);

  ///@{
  /**
   * The lens profile whose rules apply (vtkFisheyeLensConstants::Profile; unknown values count
   * as Thesis TPS). Setting it clamps Ri to that profile's range.
   */
  void SetProfile(int profile);
  int GetProfile() const { return this->Profile; }
  ///@}

  ///@{
  /**
   * The radial profiles' centre magnification, clamped to [1, 16] (NaN is ignored).
   */
  void SetMagnification(double magnification);
  double GetMagnification() const { return this->Magnification; }
  ///@}

  ///@{
  /**
   * The slice's pixel size in world units (> 0; other values are ignored).
   */
  void SetPixelSize(double pixelSize);
  double GetPixelSize() const { return this->PixelSize; }
  ///@}

  /**
   * Set R and Ri in world units, clamped to the ranges of the profile.
   */
  void SetRadii(double radius, double innerRadius);

  double GetRadius() const { return this->Radius; }
  double GetInnerRadius() const { return this->InnerRadius; }

  /**
   * Apply one key's action; true when R, Ri or M changed.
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
   * The Ri clamp and range of a profile: the thesis' above for Thesis TPS, [1, R - 1] px for
   * the radial profiles (R clamped to [2, 220] px first).
   */
  static double ClampInnerRadius(int profile, double pixelSize, double radius, double innerRadius);
  static void GetInnerRadiusRange(int profile, double pixelSize, double radius, double range[2]);
  ///@}

  ///@{
  /**
   * The magnification clamp [1, 16] and the Ctrl '+' / Ctrl '-' steps (x 1.25, / 1.25, stopping
   * at the ends).
   */
  static double ClampMagnification(double magnification);
  static double NextMagnificationUp(double magnification);
  static double NextMagnificationDown(double magnification);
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
  int Profile = vtkFisheyeLensConstants::PROFILE_THESIS_TPS;
  double Magnification = DefaultMagnification;
};

#endif
