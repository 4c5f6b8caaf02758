/**
 * @class   vtkFisheyeLensProfile
 * @brief   A lens profile: its mapping output -> input, its reach, and what must be exact.
 *
 * A lens profile says where each output point of a lensed slice samples the input (Map(), the
 * sampling direction, in the slice's 2D world coordinates (u, v) of vtkFisheyeSliceFrame), how
 * far from the lens centre it reaches (GetReach(): at and beyond that distance the mapping is
 * exactly the identity, so the filter copies those pixels instead of resampling them), which
 * pixels of a row it touches (GetRowSpan()), and how the mapping is best served per pixel:
 * on nested node grids with exactly evaluated pixels around singular points
 * (GetGridLevels(), GetSingularities(): the thesis spline, whose tail reaches the whole slice)
 * or evaluated exactly at every pixel it touches (no grid levels: the radial profiles, whose
 * mapping costs a square root). vtkFisheyeDisplacementGrid serves the positions,
 * vtkFisheyeSliceResampler the samples; vtkFisheyeSliceFilter only asks.
 *
 * Profiles (vtkFisheyeLensConstants::Profile; New() makes one):
 * - Thesis TPS (vtkFisheyeThinPlateSplineProfile): the thesis' 32-landmark thin-plate spline;
 * - Linear, Gaussian, Sarkar-Brown (vtkFisheyeRadialLensProfile): round, strictly increasing
 *   source radius along every ray, exactly the identity for r >= Radius.
 *
 * Pure maths: no pipeline code. After SetLens() returned true, every const method may be called
 * from several threads at once.
 */

#ifndef vtkFisheyeLensProfile_h
#define vtkFisheyeLensProfile_h

#include "FisheyeLensFiltersModule.h" // for export macro
#include "vtkFisheyeSliceFrame.h"     // for vtkFisheyeSliceFrame member

#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector

class FISHEYELENSFILTERS_EXPORT vtkFisheyeLensProfile
{
public:
  /**
   * The lens in the slice's (u, v) world coordinates. InnerRadius and Magnification mean what
   * each profile says they mean (and may be unused).
   */
  struct Lens
  {
    double CenterU = 0.0;
    double CenterV = 0.0;
    double Radius = 1.0;
    double InnerRadius = 1.0;
    double Magnification = 2.0;
  };

  /**
   * One level of nested node grids: nodes every StepPixels px over the square around the lens
   * centre holding the disc of radius Reach (world units; infinity: the whole slice).
   */
  struct GridLevel
  {
    int StepPixels;
    double Reach;
  };

  /** A point (u, v) near which the mapping is evaluated exactly, within RadiusPixels px. */
  struct Singularity
  {
    double U;
    double V;
    double RadiusPixels;
  };

  virtual ~vtkFisheyeLensProfile();
  vtkFisheyeLensProfile(const vtkFisheyeLensProfile&) = delete;
  vtkFisheyeLensProfile& operator=(const vtkFisheyeLensProfile&) = delete;

  /**
   * A new profile of this kind (vtkFisheyeLensConstants::Profile), nullptr when unknown.
   */
  static std::unique_ptr<vtkFisheyeLensProfile> New(int profile);

  /** This profile's vtkFisheyeLensConstants::Profile. */
  virtual int GetProfile() const = 0;

  /**
   * Set up the lens on a slice. The filter has checked that the centre is finite and the radius
   * finite and > 0; the profile checks the rest (InnerRadius, Magnification) and on failure
   * returns false with `why` naming the property. After a failure the profile maps every point
   * to itself.
   */
  bool SetLens(const vtkFisheyeSliceFrame& frame, const Lens& lens, std::string& why);

  const Lens& GetLens() const { return this->Parameters; }
  const vtkFisheyeSliceFrame& GetFrame() const { return this->Frame; }

  /**
   * Where the output points (u[k], v[k]) sample the input: (outU[k], outV[k]). The outputs may
   * alias the inputs.
   */
  virtual void Map(int n, const double* u, const double* v, double* outU, double* outV) const = 0;

  /**
   * The distance from the lens centre at and beyond which Map() is exactly the identity;
   * infinity when there is no such distance (the thesis spline).
   */
  virtual double GetReach() const = 0;

  /**
   * The columns [first, last) of slice-local row `row` (0 .. nu - 1) that the lens may move:
   * outside them Map() is exactly the identity. The whole row for a profile without reach; for
   * a radial profile exactly the pixels strictly inside the lens circle. first == last: none.
   */
  virtual void GetRowSpan(int row, int& first, int& last) const;

  /**
   * How the mapping is served: the node grid levels, coarsest first; none means Map() is
   * evaluated exactly at every pixel of GetRowSpan().
   */
  virtual std::vector<GridLevel> GetGridLevels() const;

  /** Where the mapping must be evaluated exactly on a grid (its singular points). */
  virtual std::vector<Singularity> GetSingularities() const;

  /**
   * Local areal magnification 1 / |det J| of the mapping at n points, when the profile knows it
   * in closed form; false otherwise (vtkFisheyeSliceFilter then differentiates the sampled
   * positions).
   */
  virtual bool GetAreaMagnification(int n, const double* u, const double* v, double* m) const;

  /** True when Map() is the identity everywhere (e.g. Magnification 1). */
  virtual bool IsIdentity() const { return false; }

protected:
  vtkFisheyeLensProfile() = default;

  /** The profile's part of SetLens(): validate and set up (Parameters and Frame are set). */
  virtual bool Initialize(std::string& why) = 0;

  /** Reset to a state in which Map() is the identity (after a failed Initialize()). */
  virtual void Clear() = 0;

  Lens Parameters;
  vtkFisheyeSliceFrame Frame;
};

#endif
