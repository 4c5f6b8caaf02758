#include "vtkFisheyeDisplacementGrid.h"

#include "vtkFisheyeLensProfile.h"
#include "vtkFisheyeParallel.h"
#include "vtkFisheyeSimd.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#if defined(__GNUC__) && defined(__x86_64__)
#define FISHEYE_GRID_X86_SIMD 1
#include <immintrin.h>
#else
#define FISHEYE_GRID_X86_SIMD 0
#endif

namespace
{
// Catmull-Rom weights (a = -0.5) of the four nodes around a point at phase t in [0, 1), stored
// `stride` apart.
void CatmullRom(double t, float* w, int stride)
{
  const double t2 = t * t;
  const double t3 = t2 * t;
  w[0] = static_cast<float>(-0.5 * t3 + t2 - 0.5 * t);
  w[stride] = static_cast<float>(1.5 * t3 - 2.5 * t2 + 1.0);
  w[2 * stride] = static_cast<float>(-1.5 * t3 + 2.0 * t2 + 0.5 * t);
  w[3 * stride] = static_cast<float>(0.5 * t3 - 0.5 * t2);
}

// Positions of the pixels pixel0 + k, k in [k0, k1), of one cell along u: the nodes n[0..7]
// ((du, dv) of 4 nodes) weighted by the phases' weights w (4 planes `step` apart).
inline void InterpolateCell(const float* w, int step, const float* n, int k0, int k1, int pixel0,
  float rowF, float* positions)
{
  for (int k = k0; k < k1; ++k)
  {
    const int p = pixel0 + k;
    const float w0 = w[k], w1 = w[step + k], w2 = w[2 * step + k], w3 = w[3 * step + k];
    const float du = w0 * n[0] + w1 * n[2] + w2 * n[4] + w3 * n[6];
    const float dv = w0 * n[1] + w1 * n[3] + w2 * n[5] + w3 * n[7];
    positions[2 * p] = static_cast<float>(p) + du;
    positions[2 * p + 1] = rowF + dv;
  }
}

// Pixels [first, last) of a row, cells of `step` pixels from pixel `origin` on, node row nr
// ((du, dv) per node, node 0 one cell before `origin`).
void InterpolateSpan(const float* w, int step, const float* nr, int origin, int first, int last,
  float rowF, float* positions)
{
  int cell = (first - origin) / step;
  int k0 = (first - origin) - cell * step;
  for (int p = first; p < last; ++cell, k0 = 0)
  {
    const int k1 = std::min(step, k0 + (last - p));
    InterpolateCell(w, step, nr + 2 * cell, k0, k1, p - k0, rowF, positions);
    p += k1 - k0;
  }
}

#if FISHEYE_GRID_X86_SIMD
// The same with AVX2, 8 (or 4) phases of a cell per step: the same operations in the same order
// (no FMA: this file is compiled with -ffp-contract=off), so the same positions bit for bit.
__attribute__((target("avx2"))) void InterpolateSpanAVX2(const float* w, int step, const float* nr,
  int origin, int first, int last, float rowF, float* positions)
{
  const __m256 rows = _mm256_set1_ps(rowF);
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  int cell = (first - origin) / step;
  int k0 = (first - origin) - cell * step;
  for (int p = first; p < last; ++cell, k0 = 0)
  {
    const int k1 = std::min(step, k0 + (last - p));
    const int pixel0 = p - k0;
    const float* n = nr + 2 * cell;
    const __m256 u0 = _mm256_set1_ps(n[0]), u1 = _mm256_set1_ps(n[2]);
    const __m256 u2 = _mm256_set1_ps(n[4]), u3 = _mm256_set1_ps(n[6]);
    const __m256 v0 = _mm256_set1_ps(n[1]), v1 = _mm256_set1_ps(n[3]);
    const __m256 v2 = _mm256_set1_ps(n[5]), v3 = _mm256_set1_ps(n[7]);
    int k = k0;
    for (; k + 8 <= k1; k += 8)
    {
      const int q = pixel0 + k;
      const __m256 w0 = _mm256_loadu_ps(w + k);
      const __m256 w1 = _mm256_loadu_ps(w + step + k);
      const __m256 w2 = _mm256_loadu_ps(w + 2 * step + k);
      const __m256 w3 = _mm256_loadu_ps(w + 3 * step + k);
      const __m256 du =
        _mm256_add_ps(_mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(w0, u0), _mm256_mul_ps(w1, u1)),
                        _mm256_mul_ps(w2, u2)),
          _mm256_mul_ps(w3, u3));
      const __m256 dv =
        _mm256_add_ps(_mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(w0, v0), _mm256_mul_ps(w1, v1)),
                        _mm256_mul_ps(w2, v2)),
          _mm256_mul_ps(w3, v3));
      const __m256 x =
        _mm256_add_ps(_mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(q), iota)), du);
      const __m256 y = _mm256_add_ps(rows, dv);
      const __m256 lo = _mm256_unpacklo_ps(x, y); // x0 y0 x1 y1 | x4 y4 x5 y5
      const __m256 hi = _mm256_unpackhi_ps(x, y); // x2 y2 x3 y3 | x6 y6 x7 y7
      _mm256_storeu_ps(positions + 2 * q, _mm256_permute2f128_ps(lo, hi, 0x20));
      _mm256_storeu_ps(positions + 2 * q + 8, _mm256_permute2f128_ps(lo, hi, 0x31));
    }
    for (; k + 4 <= k1; k += 4)
    {
      const int q = pixel0 + k;
      const __m128 w0 = _mm_loadu_ps(w + k);
      const __m128 w1 = _mm_loadu_ps(w + step + k);
      const __m128 w2 = _mm_loadu_ps(w + 2 * step + k);
      const __m128 w3 = _mm_loadu_ps(w + 3 * step + k);
      const __m128 du = _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(w0, _mm256_castps256_ps128(u0)),
                                                _mm_mul_ps(w1, _mm256_castps256_ps128(u1))),
                                     _mm_mul_ps(w2, _mm256_castps256_ps128(u2))),
        _mm_mul_ps(w3, _mm256_castps256_ps128(u3)));
      const __m128 dv = _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(w0, _mm256_castps256_ps128(v0)),
                                                _mm_mul_ps(w1, _mm256_castps256_ps128(v1))),
                                     _mm_mul_ps(w2, _mm256_castps256_ps128(v2))),
        _mm_mul_ps(w3, _mm256_castps256_ps128(v3)));
      const __m128 x = _mm_add_ps(
        _mm_cvtepi32_ps(_mm_add_epi32(_mm_set1_epi32(q), _mm256_castsi256_si128(iota))), du);
      const __m128 y = _mm_add_ps(_mm256_castps256_ps128(rows), dv);
      _mm_storeu_ps(positions + 2 * q, _mm_unpacklo_ps(x, y));
      _mm_storeu_ps(positions + 2 * q + 4, _mm_unpackhi_ps(x, y));
    }
    InterpolateCell(w, step, n, k, k1, pixel0, rowF, positions);
    p = pixel0 + k1;
  }
}
#endif
}

//------------------------------------------------------------------------------
void vtkFisheyeDisplacementGrid::Build(const vtkFisheyeLensProfile& profile, int threads)
{
  const vtkFisheyeSliceFrame& frame = profile.GetFrame();
  this->Profile = &profile;
  this->Frame = frame;
  this->SimdLevel = vtkFisheyeSimd::GetLevel();
  this->NumberOfU = frame.GetNumberOfU();
  this->NumberOfV = frame.GetNumberOfV();
  this->Levels.clear();
  this->Exact.clear();
  this->NumberOfExact = 0;
  const std::vector<vtkFisheyeLensProfile::GridLevel> levels = profile.GetGridLevels();
  if (levels.empty())
  {
    return; // evaluated exactly per pixel (EvaluateSpan)
  }

  const int* local = frame.GetLocalExtent();
  const double ci = frame.UToIndex(profile.GetLens().CenterU) - local[0];
  const double cj = frame.VToIndex(profile.GetLens().CenterV) - local[2];
  for (const vtkFisheyeLensProfile::GridLevel& l : levels)
  {
    Level level;
    if (this->LayoutLevel(level, l.StepPixels, l.Reach, ci, cj))
    {
      this->Levels.push_back(std::move(level));
    }
  }
  std::vector<std::pair<int, ExactPixel*>> exact;
  this->LayoutExact(exact);

  // All the mapping evaluations in one parallel loop (one start-up of the threads per lens
  // move): items [0, rows) are the levels' node rows, then chunks of exact pixels.
  constexpr int ExactChunk = 128;
  int rows = 0;
  int widest = ExactChunk;
  for (const Level& level : this->Levels)
  {
    rows += level.Nodes[1];
    widest = std::max(widest, level.Nodes[0]);
  }
  const vtkIdType chunks = (static_cast<vtkIdType>(exact.size()) + ExactChunk - 1) / ExactChunk;
  vtkFisheyeParallel::For(0, rows + chunks, threads, 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<double> buffers(4 * static_cast<size_t>(widest));
      double* b = buffers.data();
      for (vtkIdType item = begin; item < end; ++item)
      {
        if (item < rows)
        {
          int nj = static_cast<int>(item);
          size_t l = 0;
          while (nj >= this->Levels[l].Nodes[1])
          {
            nj -= this->Levels[l++].Nodes[1];
          }
          this->EvaluateLevelRow(
            this->Levels[l], nj, b, b + widest, b + 2 * widest, b + 3 * widest);
        }
        else
        {
          const size_t first = static_cast<size_t>(item - rows) * ExactChunk;
          const size_t last = std::min(exact.size(), first + ExactChunk);
          this->EvaluateExact(exact.data() + first, static_cast<int>(last - first), b, b + widest,
            b + 2 * widest, b + 3 * widest);
        }
      }
    });
}

//------------------------------------------------------------------------------
void vtkFisheyeDisplacementGrid::LayoutExact(std::vector<std::pair<int, ExactPixel*>>& pixels)
{
  const std::vector<vtkFisheyeLensProfile::Singularity> singularities =
    this->Profile->GetSingularities();
  const vtkFisheyeSliceFrame& frame = this->Frame;
  const int* local = frame.GetLocalExtent();
  this->Exact.assign(this->NumberOfV, std::vector<ExactPixel>());
  const double px = frame.GetPixelSize();

  // The pixels within each singularity's disc, once each.
  for (const vtkFisheyeLensProfile::Singularity& s : singularities)
  {
    const double ci = frame.UToIndex(s.U) - local[0];
    const double cj = frame.VToIndex(s.V) - local[2];
    const double ru = s.RadiusPixels * px / std::abs(frame.GetSpacingU());
    const double rv = s.RadiusPixels * px / std::abs(frame.GetSpacingV());
    const int j0 = std::max(0, static_cast<int>(std::ceil(cj - rv)));
    const int j1 = std::min(this->NumberOfV - 1, static_cast<int>(std::floor(cj + rv)));
    const int i0 = std::max(0, static_cast<int>(std::ceil(ci - ru)));
    const int i1 = std::min(this->NumberOfU - 1, static_cast<int>(std::floor(ci + ru)));
    for (int j = j0; j <= j1; ++j)
    {
      for (int i = i0; i <= i1; ++i)
      {
        const double du = (i - ci) / ru;
        const double dv = (j - cj) / rv;
        if (du * du + dv * dv <= 1.0)
        {
          this->Exact[j].push_back(ExactPixel{ i, { 0.0f, 0.0f } });
        }
      }
    }
  }
  for (std::vector<ExactPixel>& row : this->Exact)
  {
    std::sort(row.begin(), row.end(),
      [](const ExactPixel& a, const ExactPixel& b) { return a.Column < b.Column; });
    row.erase(std::unique(row.begin(), row.end(),
                [](const ExactPixel& a, const ExactPixel& b) { return a.Column == b.Column; }),
      row.end());
  }
  pixels.clear();
  for (int j = 0; j < this->NumberOfV; ++j)
  {
    for (ExactPixel& e : this->Exact[j])
    {
      pixels.emplace_back(j, &e);
    }
  }
  this->NumberOfExact = static_cast<long long>(pixels.size());
}

//------------------------------------------------------------------------------
void vtkFisheyeDisplacementGrid::EvaluateExact(const std::pair<int, ExactPixel*>* pixels, int n,
  double* u, double* v, double* pu, double* pv) const
{
  const vtkFisheyeSliceFrame& frame = this->Frame;
  const int* local = frame.GetLocalExtent();
  for (int k = 0; k < n; ++k)
  {
    u[k] = frame.IndexToU(local[0] + pixels[k].second->Column);
    v[k] = frame.IndexToV(local[2] + pixels[k].first);
  }
  this->Profile->Map(n, u, v, pu, pv);
  for (int k = 0; k < n; ++k)
  {
    ExactPixel& e = *pixels[k].second;
    e.Position[0] = static_cast<float>(frame.UToIndex(pu[k]) - local[0]);
    e.Position[1] = static_cast<float>(frame.VToIndex(pv[k]) - local[2]);
  }
}

//------------------------------------------------------------------------------
bool vtkFisheyeDisplacementGrid::LayoutLevel(
  Level& level, int step, double reach, double ci, double cj) const
{
  // The square around (ci, cj) that holds the disc of radius `reach`, clipped to the slice.
  const auto clampPixel = [](double x, int n)
  { return static_cast<int>(std::max(0.0, std::min(static_cast<double>(n), x))); };
  const double hu = reach / std::abs(this->Frame.GetSpacingU());
  const double hv = reach / std::abs(this->Frame.GetSpacingV());
  if (std::isinf(reach))
  {
    level.PixelEnd[0] = this->NumberOfU;
    level.PixelEnd[1] = this->NumberOfV;
  }
  else if (std::isfinite(ci) && std::isfinite(cj) && std::isfinite(reach))
  {
    level.Pixel0[0] = clampPixel(std::floor(ci - hu), this->NumberOfU);
    level.Pixel0[1] = clampPixel(std::floor(cj - hv), this->NumberOfV);
    level.PixelEnd[0] = clampPixel(std::ceil(ci + hu) + 1, this->NumberOfU);
    level.PixelEnd[1] = clampPixel(std::ceil(cj + hv) + 1, this->NumberOfV);
  }
  if (level.PixelEnd[0] <= level.Pixel0[0] || level.PixelEnd[1] <= level.Pixel0[1])
  {
    return false;
  }

  // Steps in px (the smaller spacing): fewer index steps along a coarser axis.
  const double spacing[2] = { std::abs(this->Frame.GetSpacingU()),
    std::abs(this->Frame.GetSpacingV()) };
  for (int a = 0; a < 2; ++a)
  {
    level.Step[a] = std::max(1, static_cast<int>(step * this->Frame.GetPixelSize() / spacing[a]));
    const int cells = (level.PixelEnd[a] - 1 - level.Pixel0[a]) / level.Step[a] + 1;
    level.Nodes[a] = std::max(1, cells) + 3;
    level.Weights[a].resize(4 * static_cast<size_t>(level.Step[a]));
    for (int k = 0; k < level.Step[a]; ++k)
    {
      CatmullRom(
        static_cast<double>(k) / level.Step[a], level.Weights[a].data() + k, level.Step[a]);
    }
  }
  level.Displacement.resize(2 * static_cast<size_t>(level.Nodes[0]) * level.Nodes[1]);

  return true;
}

//------------------------------------------------------------------------------
void vtkFisheyeDisplacementGrid::EvaluateLevelRow(
  Level& level, int nj, double* u, double* v, double* pu, double* pv) const
{
  const int* local = this->Frame.GetLocalExtent();
  const vtkFisheyeSliceFrame& frame = this->Frame;
  const int nu = level.Nodes[0];
  const double pj = level.Pixel0[1] + (static_cast<double>(nj) - 1.0) * level.Step[1];
  const double vj = frame.IndexToV(local[2] + pj);
  for (int ni = 0; ni < nu; ++ni)
  {
    u[ni] = frame.IndexToU(local[0] + level.Pixel0[0] + (ni - 1.0) * level.Step[0]);
    v[ni] = vj;
  }
  this->Profile->Map(nu, u, v, pu, pv);
  float* d = level.Displacement.data() + 2 * static_cast<size_t>(nj) * nu;
  for (int ni = 0; ni < nu; ++ni)
  {
    const double pi = level.Pixel0[0] + (ni - 1.0) * level.Step[0];
    d[2 * ni] = static_cast<float>(frame.UToIndex(pu[ni]) - local[0] - pi);
    d[2 * ni + 1] = static_cast<float>(frame.VToIndex(pv[ni]) - local[2] - pj);
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeDisplacementGrid::InterpolateRow(
  const Level& level, int row, int first, int last, float* positions) const
{
  if (first >= last)
  {
    return;
  }
  const int stepU = level.Step[0];
  const int stepV = level.Step[1];
  const int nodesU = level.Nodes[0];
  const int rj = row - level.Pixel0[1];
  const int cellV = rj / stepV;
  const float* wv = level.Weights[1].data() + rj % stepV;
  const float wv0 = wv[0], wv1 = wv[stepV], wv2 = wv[2 * stepV], wv3 = wv[3 * stepV];

  // Interpolate along v once for the whole row of nodes.
  thread_local std::vector<float> nodeRow;
  nodeRow.resize(2 * static_cast<size_t>(nodesU));
  const float* r0 = level.Displacement.data() + 2 * static_cast<size_t>(cellV) * nodesU;
  const float* r1 = r0 + 2 * nodesU;
  const float* r2 = r1 + 2 * nodesU;
  const float* r3 = r2 + 2 * nodesU;
  for (int n = 0; n < 2 * nodesU; ++n)
  {
    nodeRow[n] = wv0 * r0[n] + wv1 * r1[n] + wv2 * r2[n] + wv3 * r3[n];
  }

  // Then along u, cell by cell, with the tabulated weights of each phase.
#if FISHEYE_GRID_X86_SIMD
  if (this->SimdLevel >= vtkFisheyeSimd::AVX2)
  {
    InterpolateSpanAVX2(level.Weights[0].data(), stepU, nodeRow.data(), level.Pixel0[0], first,
      last, static_cast<float>(row), positions);
    return;
  }
#endif
  InterpolateSpan(level.Weights[0].data(), stepU, nodeRow.data(), level.Pixel0[0], first, last,
    static_cast<float>(row), positions);
}

//------------------------------------------------------------------------------
void vtkFisheyeDisplacementGrid::ComputeSpan(int row, float* positions, int& first, int& last) const
{
  this->ComputeSpan(row, positions, first, last, 0, this->NumberOfU);
}

//------------------------------------------------------------------------------
void vtkFisheyeDisplacementGrid::ComputeSpan(
  int row, float* positions, int& first, int& last, int clipFirst, int clipLast) const
{
  this->Profile->GetRowSpan(row, first, last);
  // Within [clipFirst, clipLast), also when the span lies wholly outside it (then empty).
  first = std::min(std::max(first, clipFirst), clipLast);
  last = std::max(first, std::min(last, clipLast));
  if (this->Levels.empty())
  {
    this->EvaluateSpan(row, first, last, positions);
    return;
  }
  // The levels' spans of a row are nested intervals: the finest first, then each coarser
  // level on what is left of its span on either side.
  int covered0 = 0, covered1 = 0;
  for (auto level = this->Levels.rbegin(); level != this->Levels.rend(); ++level)
  {
    if (row < level->Pixel0[1] || row >= level->PixelEnd[1])
    {
      continue;
    }
    const int p0 = level->Pixel0[0];
    const int p1 = level->PixelEnd[0];
    const auto interpolate = [&](int a, int b)
    { this->InterpolateRow(*level, row, std::max(a, first), std::min(b, last), positions); };
    if (covered1 <= covered0)
    {
      interpolate(p0, p1);
    }
    else
    {
      interpolate(p0, std::max(p0, covered0));
      interpolate(std::min(p1, covered1), p1);
    }
    covered0 = covered1 <= covered0 ? p0 : std::min(covered0, p0);
    covered1 = std::max(covered1, p1);
  }
  for (const ExactPixel& e : this->Exact[row])
  {
    if (e.Column >= first && e.Column < last)
    {
      positions[2 * e.Column] = e.Position[0];
      positions[2 * e.Column + 1] = e.Position[1];
    }
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeDisplacementGrid::ComputeRow(int row, float* positions) const
{
  int first, last;
  this->ComputeSpan(row, positions, first, last);
  const float rowF = static_cast<float>(row);
  const auto identity = [&](int i0, int i1)
  {
    for (int i = i0; i < i1; ++i)
    {
      positions[2 * i] = static_cast<float>(i);
      positions[2 * i + 1] = rowF;
    }
  };
  identity(0, first);
  identity(std::max(first, last), this->NumberOfU);
}

//------------------------------------------------------------------------------
void vtkFisheyeDisplacementGrid::EvaluateSpan(int row, int first, int last, float* positions) const
{
  constexpr int Chunk = 128;
  double u[Chunk], v[Chunk], pu[Chunk], pv[Chunk];
  const vtkFisheyeSliceFrame& frame = this->Frame;
  const int* local = frame.GetLocalExtent();
  const double rowV = frame.IndexToV(local[2] + row);
  for (int i0 = first; i0 < last; i0 += Chunk)
  {
    const int n = std::min(Chunk, last - i0);
    for (int k = 0; k < n; ++k)
    {
      u[k] = frame.IndexToU(local[0] + i0 + k);
      v[k] = rowV;
    }
    this->Profile->Map(n, u, v, pu, pv);
    for (int k = 0; k < n; ++k)
    {
      positions[2 * (i0 + k)] = static_cast<float>(frame.UToIndex(pu[k]) - local[0]);
      positions[2 * (i0 + k) + 1] = static_cast<float>(frame.VToIndex(pv[k]) - local[2]);
    }
  }
}

//------------------------------------------------------------------------------
bool vtkFisheyeDisplacementGrid::GetSourceExtent(
  const int region[4], int source[4], int threads) const
{
  const int u0 = std::max(0, region[0]);
  const int u1 = std::min(this->NumberOfU, region[1] + 1);
  const int v0 = std::max(0, region[2]);
  const int v1 = std::min(this->NumberOfV, region[3] + 1);
  if (u1 <= u0 || v1 <= v0)
  {
    return false;
  }
  const float hiU = static_cast<float>(this->NumberOfU - 1);
  const float hiV = static_cast<float>(this->NumberOfV - 1);
  float lo[2] = { hiU + 1.0f, hiV + 1.0f };
  float hi[2] = { -1.0f, -1.0f };
  std::mutex mutex;
  vtkFisheyeParallel::For(v0, v1, threads, std::max(1, 8192 / (u1 - u0)),
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<float> positions(2 * static_cast<size_t>(this->NumberOfU));
      float blockLo[2] = { lo[0], lo[1] };
      float blockHi[2] = { hi[0], hi[1] };
      for (vtkIdType row = begin; row < end; ++row)
      {
        int first, last;
        this->ComputeSpan(static_cast<int>(row), positions.data(), first, last, u0, u1);
        for (int i = first; i < last; ++i)
        {
          // Clamped as the resampler clamps.
          const float x = positions[2 * i] > 0.0f ? std::min(positions[2 * i], hiU) : 0.0f;
          const float y = positions[2 * i + 1] > 0.0f ? std::min(positions[2 * i + 1], hiV) : 0.0f;
          blockLo[0] = std::min(blockLo[0], x);
          blockLo[1] = std::min(blockLo[1], y);
          blockHi[0] = std::max(blockHi[0], x);
          blockHi[1] = std::max(blockHi[1], y);
        }
      }
      const std::lock_guard<std::mutex> lock(mutex);
      lo[0] = std::min(lo[0], blockLo[0]);
      lo[1] = std::min(lo[1], blockLo[1]);
      hi[0] = std::max(hi[0], blockHi[0]);
      hi[1] = std::max(hi[1], blockHi[1]);
    });
  if (hi[0] < lo[0])
  {
    return false;
  }
  const int n[2] = { this->NumberOfU, this->NumberOfV };
  for (int a = 0; a < 2; ++a)
  {
    source[2 * a] = std::max(0, static_cast<int>(std::floor(lo[a])) - 1);
    source[2 * a + 1] = std::min(n[a] - 1, static_cast<int>(std::floor(hi[a])) + 2);
  }
  return true;
}

//------------------------------------------------------------------------------
long long vtkFisheyeDisplacementGrid::GetNumberOfNodes() const
{
  long long n = this->NumberOfExact;
  for (const Level& level : this->Levels)
  {
    n += static_cast<long long>(level.Nodes[0]) * level.Nodes[1];
  }
  return n;
}
