/**
 * @class   vtkFisheyeDisplacementGrid
 * @brief   A lens mapping sampled on two node grids and interpolated per pixel (fast path).
 *
 * Evaluating the thin-plate spline at every pixel costs 32 kernel evaluations per pixel. The
 * spline's displacement is smooth away from its landmarks, so it is evaluated once per lens
 * change on nodes only, on nested grids: every 4 px over the square around the lens centre that
 * holds the disc of radius R + 100 px, every 16 px over the square holding R + 400 px, every
 * 32 px over the rest of the slice (the spline flattens out away from the lens; the levels were
 * chosen by measuring the error, TestFisheyeDisplacementGrid). Each pixel's displacement is the
 * Catmull-Rom (C1, interpolating) cubic interpolation of the finest grid it lies in, separable:
 * once per row along v, then per pixel along u with tabulated weights. Near its landmarks the
 * spline's curvature has a logarithmic singularity that no cubic follows, so the pixels within a
 * few pixels of each "singular point" (the landmarks) are evaluated exactly. Steps are in pixels of
 * the smaller spacing ("px"), so anisotropic slices get proportionally more nodes along the coarser
 * axis. With the thesis landmarks this stays within 0.05 px of the exact spline everywhere
 * (measured by the tests and the benchmark).
 *
 * Positions come out as continuous slice-local indices (0 .. nu - 1, 0 .. nv - 1) ready for
 * vtkFisheyeSliceResampler. The interpolation along u has an AVX2 version chosen by Build() at run
 * time (vtkFisheyeSimd) that gives the scalar loop's positions bit for bit. Pure maths: no pipeline
 * code; ComputeRow() is read-only and safe to call from several threads.
 */

#ifndef vtkFisheyeDisplacementGrid_h
#define vtkFisheyeDisplacementGrid_h

#include "FisheyeLensFiltersModule.h" // for export macro
#include "vtkFisheyeSliceFrame.h"     // for vtkFisheyeSliceFrame member

#include <functional> // for std::function
#include <utility>    // for std::pair
#include <vector>     // for std::vector

class vtkFisheyeLensLandmarks;

class FISHEYELENSFILTERS_EXPORT vtkFisheyeDisplacementGrid
{
public:
  /**
   * Sampling direction of a lens, for n points: (outU[k], outV[k]) = where the output point
   * (u[k], v[k]) samples the input.
   */
  using Mapping =
    std::function<void(int n, const double* u, const double* v, double* outU, double* outV)>;

  /** A point (u, v) near which the mapping is evaluated exactly, within RadiusPixels px. */
  struct Singularity
  {
    double U;
    double V;
    double RadiusPixels;
  };

  /**
   * Evaluate `mapping` on the nodes for a lens centred at (centerU, centerV) with radius
   * `radius` (world units) on `frame`'s slice, and exactly around `singularities`, on up to
   * `threads` threads (0 = all).
   */
  void Build(const Mapping& mapping, const vtkFisheyeSliceFrame& frame, double centerU,
    double centerV, double radius, const std::vector<Singularity>& singularities, int threads);

  /**
   * The singular points of the thesis spline: its landmarks' sources.
   */
  static std::vector<Singularity> ThinPlateSplineSingularities(
    const vtkFisheyeLensLandmarks& landmarks);

  /**
   * Positions (2 floats per pixel, u fastest) of the pixels of slice-local row `row`.
   */
  void ComputeRow(int row, float* positions) const;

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
  void EvaluateLevelRow(Level& level, int nj, const Mapping& mapping, double* u, double* v,
    double* pu, double* pv) const;
  // Set up the exact pixels (Exact) and list them with their rows, then evaluate n of them.
  void LayoutExact(const std::vector<Singularity>& singularities,
    std::vector<std::pair<int, ExactPixel*>>& pixels);
  void EvaluateExact(const std::pair<int, ExactPixel*>* pixels, int n, const Mapping& mapping,
    double* u, double* v, double* pu, double* pv) const;
  void InterpolateRow(const Level& level, int row, int first, int last, float* positions) const;

  vtkFisheyeSliceFrame Frame;
  int NumberOfU = 0;
  int NumberOfV = 0;
  std::vector<Level> Levels;                  // coarsest (whole slice) first
  std::vector<std::vector<ExactPixel>> Exact; // per row, sorted by column
  long long NumberOfExact = 0;
  int SimdLevel = 0; // vtkFisheyeSimd::GetLevel() at Build()
};

#endif
