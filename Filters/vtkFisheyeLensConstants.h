/**
 * @class   vtkFisheyeLensConstants
 * @brief   The lens' enumerations and default values, in one place.
 *
 * Every class of the plugin that names a slice orientation, an interpolation, an output mode or
 * a lens profile, or that needs the thesis' default radii or the magnification range, takes them
 * from here (the filter, the slice frame, the resampler, the lens profiles, the widget and its
 * keyboard rules). The numeric values are those of the ParaView XML enumerations
 * (Plugin/FisheyeLens.xml), which cannot include this header and list them again.
 *
 * Pure constants: no code, no pipeline.
 */

#ifndef vtkFisheyeLensConstants_h
#define vtkFisheyeLensConstants_h

namespace vtkFisheyeLensConstants
{
/** Slice orientations: XY (normal z), YZ (normal x), XZ (normal y). */
enum SliceOrientation
{
  SLICE_XY = 0,
  SLICE_YZ = 1,
  SLICE_XZ = 2
};

/** Interpolation of the warped samples. */
enum Interpolation
{
  INTERPOLATION_NEAREST = 0,
  INTERPOLATION_LINEAR = 1,
  INTERPOLATION_CUBIC = 2
};

/** What the filter outputs: one slice, the warped volume, or the volume with one warped slice. */
enum OutputMode
{
  OUTPUT_SLICE = 0,
  OUTPUT_VOLUME = 1,
  OUTPUT_SLICE_IN_VOLUME = 2
};

/**
 * Lens profiles: the thesis' thin-plate spline, and three radial profiles that are exactly the
 * identity outside the lens radius (vtkFisheyeLensProfile).
 */
enum Profile
{
  PROFILE_THESIS_TPS = 0,
  PROFILE_LINEAR = 1,
  PROFILE_GAUSSIAN = 2,
  PROFILE_SARKAR_BROWN = 3
};

/** The profiles' names as ParaView and pvpython spell them ("Thesis TPS", ...); "?" if unknown. */
inline const char* GetProfileName(int profile)
{
  switch (profile)
  {
    case PROFILE_THESIS_TPS:
      return "Thesis TPS";
    case PROFILE_LINEAR:
      return "Linear";
    case PROFILE_GAUSSIAN:
      return "Gaussian";
    case PROFILE_SARKAR_BROWN:
      return "Sarkar-Brown";
    default:
      return "?";
  }
}

/** Whether a profile is radial (round, exactly the identity outside Radius). */
inline bool IsRadialProfile(int profile)
{
  return profile >= PROFILE_LINEAR && profile <= PROFILE_SARKAR_BROWN;
}

///@{
/**
 * The thesis' lens in pixels of the slice (px: the smaller in-plane spacing): R = 80 px,
 * Ri = 70 px. The filter's default radius is min(80 px, 0.4 of the slice's shorter side), so
 * that the lens fits on small data too, and its default inner radius R * 70 / 80.
 */
constexpr double DefaultRadiusPixels = 80.0;
constexpr double DefaultInnerRadiusPixels = 70.0;
constexpr double DefaultInnerRadiusRatio = DefaultInnerRadiusPixels / DefaultRadiusPixels;
constexpr double DefaultRadiusShortSideFraction = 0.4;
///@}

///@{
/**
 * Centre magnification of the radial profiles: default 2, range [1, 16] (1 is the identity).
 */
constexpr double DefaultMagnification = 2.0;
constexpr double MinimumMagnification = 1.0;
constexpr double MaximumMagnification = 16.0;
///@}
}

#endif
