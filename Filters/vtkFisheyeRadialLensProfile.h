/**
 * @class   vtkFisheyeRadialLensProfile
 * @brief   Round lens profiles that are exactly the identity outside the lens radius.
 *
 * A radial profile maps an output point p at distance r = |p - c| from the lens centre c to the
 * input point c + (p - c) * s(r) / r on the same ray, with a source radius s(r) that is strictly
 * increasing on [0, R) (no fold-over), s(r) < R inside, and s(r) = r for r >= R: output points on
 * or outside the circle of radius R are exactly the identity (the filter copies them), and the
 * rim is the circle R itself at every angle. Distances are in world units of the slice's (u, v),
 * so the lens is a circle in world space whatever the spacing.
 *
 * Subclasses give s(r) / r (Scale(), written without dividing by r so that the centre is exact)
 * and ds/dr (Slope()). The local areal magnification is 1 / ((s / r) * ds/dr); at the centre it
 * is M^2 for a centre magnification M.
 *
 * - vtkFisheyeLinearLensProfile: a flat top of radius Ri (InnerRadius) with uniform
 *   magnification M (s = r / M), then a straight, continuous rise of s from Ri / M to R.
 * - vtkFisheyeGaussianLensProfile: the same flat top, then the ZVTM-style raised-cosine drop-off
 *   of the gain g = r / s from M at Ri to 1 at R: s is C1 at Ri and at R.
 * - vtkFisheyeSarkarBrownLensProfile: Sarkar & Brown's graphical fisheye with distortion
 *   d = M - 1: at normalised radius x = r / R the input at radius R x / (d + 1 - d x);
 *   InnerRadius unused.
 *
 * Pure maths: no pipeline code.
 */

#ifndef vtkFisheyeRadialLensProfile_h
#define vtkFisheyeRadialLensProfile_h

#include "FisheyeLensFiltersModule.h" // for export macro
#include "vtkFisheyeLensProfile.h"

class FISHEYELENSFILTERS_EXPORT vtkFisheyeRadialLensProfile : public vtkFisheyeLensProfile
{
public:
  void Map(int n, const double* u, const double* v, double* outU, double* outV) const override;
  double GetReach() const override { return this->Parameters.Radius; }
  void GetRowSpan(int row, int& first, int& last) const override;
  std::vector<GridLevel> GetGridLevels() const override { return {}; }
  bool GetAreaMagnification(int n, const double* u, const double* v, double* m) const override;
  bool IsIdentity() const override { return this->Parameters.Magnification == 1.0; }

  /** Whether (u, v) lies strictly inside the lens circle (the points Map() may move). */
  bool IsInside(double u, double v) const;

  /** The source radius s(r) for an output radius r >= 0. */
  double SourceRadius(double r) const
  {
    return r < this->Parameters.Radius ? r * this->Scale(r) : r;
  }

  ///@{
  /**
   * s(r) / r and ds/dr for 0 <= r < R.
   */
  virtual double Scale(double r) const = 0;
  virtual double Slope(double r) const = 0;
  ///@}

protected:
  vtkFisheyeRadialLensProfile() = default;
  bool Initialize(std::string& why) override;
  void Clear() override;

  // Checks shared by the flat-top profiles: 0 < InnerRadius < Radius.
  bool CheckFlatTop(std::string& why) const;

  double RadiusSquared = 1.0;
};

/**
 * @class   vtkFisheyeLinearLensProfile
 * @brief   Flat top of radius Ri at magnification M, then a straight rise of the source radius.
 */
class FISHEYELENSFILTERS_EXPORT vtkFisheyeLinearLensProfile : public vtkFisheyeRadialLensProfile
{
public:
  vtkFisheyeLinearLensProfile() = default;
  int GetProfile() const override;
  double Scale(double r) const override;
  double Slope(double r) const override;

protected:
  bool Initialize(std::string& why) override;

  double RampSlope = 1.0; // ds/dr on [Ri, R)
};

/**
 * @class   vtkFisheyeGaussianLensProfile
 * @brief   Flat top of radius Ri at magnification M, then a raised-cosine drop-off of the gain.
 */
class FISHEYELENSFILTERS_EXPORT vtkFisheyeGaussianLensProfile : public vtkFisheyeRadialLensProfile
{
public:
  vtkFisheyeGaussianLensProfile() = default;
  int GetProfile() const override;
  double Scale(double r) const override;
  double Slope(double r) const override;

  /** The gain r / s(r) (M on the flat top, 1 at R). */
  double Gain(double r) const;

protected:
  bool Initialize(std::string& why) override;
};

/**
 * @class   vtkFisheyeSarkarBrownLensProfile
 * @brief   Sarkar & Brown's graphical fisheye, distortion d = M - 1.
 */
class FISHEYELENSFILTERS_EXPORT vtkFisheyeSarkarBrownLensProfile
  : public vtkFisheyeRadialLensProfile
{
public:
  vtkFisheyeSarkarBrownLensProfile() = default;
  int GetProfile() const override;
  double Scale(double r) const override;
  double Slope(double r) const override;
};

#endif
