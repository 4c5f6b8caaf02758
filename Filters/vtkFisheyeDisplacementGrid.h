/**
 * @class   vtkFisheyeDisplacementGrid
 * @brief   Serves a lens profile's positions per pixel: node grids (fast path) or exactly.
 *
 * vtkFisheyeDisplacementGrid gives, row by row, where the pixels of a lensed slice sample the
 * input, for a vtkFisheyeLensProfile, in the way the profile asks for:
 *
 * - Grid levels (the thesis spline: 32 kernel evaluations per pixel would be slow, and its
 *   displacement is smooth away from its landmarks): the mapping is evaluated once per lens
 *   change on nodes only, on the profile's nested grids (GetGridLevels(): e.g. every 4 px near
 *   the lens, coarser further out). Each pixel's displacement is the Catmull-Rom (C1,
 *   interpolating) cubic interpolation of the finest grid it lies in, separable: once per row
 *   along v, then per pixel along u with tabulated weights. The pixels within a few pixels of
 *   the profile's singular points (GetSingularities(), where no cubic follows the mapping) are
 *   evaluated exactly. Steps are in pixels of the smaller spacing ("px"), so anisotropic slices
 *   get proportionally more nodes along the coarser axis.
 * - No grid levels (the radial profiles, whose mapping costs a square root): the mapping is
 *   evaluated exactly at each pixel of the row's span (GetRowSpan()), and nothing is built.
 *
 * Either way only the row's span is computed; outside it the profile is exactly the identity.
 * Positions come out as continuous slice-local indices (0 .. nu - 1, 0 .. nv - 1) ready for
 * vtkFisheyeSliceResampler. The interpolation along u has an AVX2 version chosen by Build() at
 * run time (vtkFisheyeSimd) that gives the scalar loop's positions bit for bit. Pure maths: no
 * pipeline code; ComputeSpan() and ComputeRow() are read-only and safe to call from several
 * threads. The profile must outlive the grid's use.
 */

#ifndef vtkFisheyeDisplacementGrid_h
#define vtkFisheyeDisplacementGrid_h

#include "FisheyeLensFiltersModule.h" // for export macro
#include "vtkFisheyeSliceFrame.h"     // for vtkFisheyeSliceFrame member

#include <utility> // for std::pair
#include <vector>  // for std::vector

class vtkFisheyeLensProfile;

class FISHEYELENSFILTERS_EXPORT vtkFisheyeDisplacementGrid
{
public:
  /**
   * Prepare serving `profile` (set up with its lens and slice frame) on up to `threads` threads
   * (0 = all): evaluate its grid levels' nodes and exact pixels, if it has grid levels.
   */
  void Build(const vtkFisheyeLensProfile& profile, int threads);

  /**
   * Positions (2 floats per pixel, u fastest, indexed by column) of the pixels [first, last) of
   * slice-local row `row` that the lens may move (the profile's GetRowSpan()); the other entries
   * of `positions` are left as they are.
   */
  void ComputeSpan(int row, float* positions, int& first, int& last) const;

  /**
   * The same within the columns [clipFirst, clipLast) only (an output piece): first and last
   * are clipped to them.
   */
  void ComputeSpan(
    int row, float* positions, int& first, int& last, int clipFirst, int clipLast) const;

  /**
   * Positions of every pixel of row `row`: ComputeSpan(), and the pixels' own positions (the
   * identity) outside the span.
   */
  void ComputeRow(int row, float* positions) const;

  /**
   * The input pixels the region [region[0], region[1]] x [region[2], region[3]] (slice-local
   * indices, inclusive) samples where the lens moves it, with every interpolation's support
   * (cubic: one sample before, two after), clamped to the slice: source (u0, u1, v0, v1),
   * inclusive. False (source untouched) when the lens moves no pixel of the region. Computed
   * on up to `threads` threads.
   */
  bool GetSourceExtent(const int region[4], int source[4], int threads) const;

  /** Number of mapping evaluations of the last Build() (grid nodes and exact pixels). */
  long long GetNumberOfNodes() const;

private:
  struct Level
  {
    int Step[2] = { 1, 1 };
    int Pixel0[2] = { 0, 0 };        // pixel (slice-local) of node (1, 1)
    int PixelEnd[2] = { 0, 0 };      // pixels [Pixel0, PixelEnd) are served by this level
    int Nodes[2] = { 0, 0 };         // node counts along u and v (one extra ring each side)
    std::vector<float> Displacement; // 2 floats per node, u fastest
    std::vector<float> Weights[2];   // Catmull-Rom weights: 4 planes of Step phases
  };

  struct ExactPixel
  {
    int Column;
    float Position[2];
  };

  // Set up a level's nodes and weights (false: the level covers no pixel), then evaluate its
  // node row nj into Displacement (u, v, pu, pv: buffers of Nodes[0] doubles).
  bool LayoutLevel(Level& level, int step, double reach, double ci, double cj) const;
  void EvaluateLevelRow(Level& level, int nj, double* u, double* v, double* pu, double* pv) const;
  // Set up the exact pixels (Exact) and list them with their rows, then evaluate n of them.
  void LayoutExact(std::vector<std::pair<int, ExactPixel*>>& pixels);
  void EvaluateExact(const std::pair<int, ExactPixel*>* pixels, int n, double* u, double* v,
    double* pu, double* pv) const;
  // No grid levels: the profile evaluated at the pixels [first, last) of a row.
  void EvaluateSpan(int row, int first, int last, float* positions) const;
  void InterpolateRow(const Level& level, int row, int first, int last, float* positions) const;

  const vtkFisheyeLensProfile* Profile = nullptr;
  vtkFisheyeSliceFrame Frame;
  int NumberOfU = 0;
  int NumberOfV = 0;
  std::vector<Level> Levels;                  // coarsest (whole slice) first
  std::vector<std::vector<ExactPixel>> Exact; // per row, sorted by column
  long long NumberOfExact = 0;
  int SimdLevel = 0; // vtkFisheyeSimd::GetLevel() at Build()
};

#endif
