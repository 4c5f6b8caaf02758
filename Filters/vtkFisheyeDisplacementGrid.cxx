#include "vtkFisheyeDisplacementGrid.h"

#include "vtkFisheyeLensLandmarks.h"
#include "vtkFisheyeParallel.h"

#include <algorithm>
#include <cmath>

namespace
{
// Catmull-Rom weights (a = -0.5) of the four nodes around a point at phase t in [0, 1).
void CatmullRom(double t, float w[4])
{
  const double t2 = t * t;
  const double t3 = t2 * t;
  w[0] = static_cast<float>(-0.5 * t3 + t2 - 0.5 * t);
  w[1] = static_cast<float>(1.5 * t3 - 2.5 * t2 + 1.0);
  w[2] = static_cast<float>(-1.5 * t3 + 2.0 * t2 + 0.5 * t);
  w[3] = static_cast<float>(0.5 * t3 - 0.5 * t2);
}
}

//------------------------------------------------------------------------------
void vtkFisheyeDisplacementGrid::Build(const Mapping& mapping, const vtkFisheyeSliceFrame& frame,
  double centerU, double centerV, double radius, const std::vector<Singularity>& singularities,
  int threads)
{
  this->Frame = frame;
  this->NumberOfU = frame.GetNumberOfU();
  this->NumberOfV = frame.GetNumberOfV();

  const int* local = frame.GetLocalExtent();
  const double ci = frame.UToIndex(centerU) - local[0];
  const double cj = frame.VToIndex(centerV) - local[2];
  const double px = frame.GetPixelSize();
  // (step, reach): the whole slice every 32 px, then R + 400 px every 16, R + 100 px every 4.
  const struct
  {
    int Step;
    double Reach;
  } levels[3] = { { 32, INFINITY }, { 16, radius + 400.0 * px }, { 4, radius + 100.0 * px } };
  this->Levels.clear();
  for (const auto& l : levels)
  {
    Level level;
    this->BuildLevel(level, l.Step, l.Reach, ci, cj, mapping, threads);
    if (level.PixelEnd[0] > level.Pixel0[0] && level.PixelEnd[1] > level.Pixel0[1])
    {
      this->Levels.push_back(std::move(level));
    }
  }
  this->BuildExact(mapping, singularities, threads);
}

//------------------------------------------------------------------------------
void vtkFisheyeDisplacementGrid::BuildExact(
  const Mapping& mapping, const std::vector<Singularity>& singularities, int threads)
{
  const vtkFisheyeSliceFrame& frame = this->Frame;
  const int* local = frame.GetLocalExtent();
  this->Exact.assign(this->NumberOfV, std::vector<ExactPixel>());
  const double px = frame.GetPixelSize();

  // The pixels within each singularity's disc, once each.
  for (const Singularity& s : singularities)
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
  std::vector<std::pair<int, ExactPixel*>> pixels;
  for (int j = 0; j < this->NumberOfV; ++j)
  {
    for (ExactPixel& e : this->Exact[j])
    {
      pixels.emplace_back(j, &e);
    }
  }
  this->NumberOfExact = static_cast<long long>(pixels.size());

  vtkFisheyeParallel::For(0, static_cast<vtkIdType>(pixels.size()), threads, 256,
    [&](vtkIdType begin, vtkIdType end)
    {
      const int n = static_cast<int>(end - begin);
      std::vector<double> u(n), v(n), pu(n), pv(n);
      for (int k = 0; k < n; ++k)
      {
        u[k] = frame.IndexToU(local[0] + pixels[begin + k].second->Column);
        v[k] = frame.IndexToV(local[2] + pixels[begin + k].first);
      }
      mapping(n, u.data(), v.data(), pu.data(), pv.data());
      for (int k = 0; k < n; ++k)
      {
        ExactPixel& e = *pixels[begin + k].second;
        e.Position[0] = static_cast<float>(frame.UToIndex(pu[k]) - local[0]);
        e.Position[1] = static_cast<float>(frame.VToIndex(pv[k]) - local[2]);
      }
    });
}

//------------------------------------------------------------------------------
std::vector<vtkFisheyeDisplacementGrid::Singularity>
vtkFisheyeDisplacementGrid::ThinPlateSplineSingularities(const vtkFisheyeLensLandmarks& landmarks)
{
  // Ring landmarks: 5 px. Border landmarks carry large weights only when the lens reaches
  // them: 12 px for those within 20 px of the outer fixed ring, none for the others. Measured
  // by TestFisheyeDisplacementGrid. The lens centre and px are read off the rings.
  const double* east = landmarks.GetSource(24);
  const double* west = landmarks.GetSource(28);
  const double cu = 0.5 * (east[0] + west[0]);
  const double cv = 0.5 * (east[1] + west[1]);
  const auto distance = [&](int i)
  { return std::hypot(landmarks.GetSource(i)[0] - cu, landmarks.GetSource(i)[1] - cv); };
  const double farRing = distance(16);
  const double px = (farRing - distance(8)) /
    (vtkFisheyeLensLandmarks::FarRingOffsetPixels - vtkFisheyeLensLandmarks::NearRingOffsetPixels);
  std::vector<Singularity> singularities;
  for (int i = 0; i < vtkFisheyeLensLandmarks::NumberOfLandmarks; ++i)
  {
    const double* p = landmarks.GetSource(i);
    if (i >= 8)
    {
      singularities.push_back(Singularity{ p[0], p[1], 5.0 });
    }
    else if (distance(i) <= farRing + 20.0 * px)
    {
      singularities.push_back(Singularity{ p[0], p[1], 12.0 });
    }
  }
  return singularities;
}

//------------------------------------------------------------------------------
void vtkFisheyeDisplacementGrid::BuildLevel(
  Level& level, int step, double reach, double ci, double cj, const Mapping& mapping, int threads)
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
    return;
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
      CatmullRom(static_cast<double>(k) / level.Step[a], level.Weights[a].data() + 4 * k);
    }
  }
  level.Displacement.resize(2 * static_cast<size_t>(level.Nodes[0]) * level.Nodes[1]);

  const int* local = this->Frame.GetLocalExtent();
  const vtkFisheyeSliceFrame& frame = this->Frame;
  vtkFisheyeParallel::For(0, level.Nodes[1], threads, 8,
    [&](vtkIdType begin, vtkIdType end)
    {
      const int nu = level.Nodes[0];
      std::vector<double> u(nu), v(nu), pu(nu), pv(nu);
      for (int ni = 0; ni < nu; ++ni)
      {
        u[ni] = frame.IndexToU(local[0] + level.Pixel0[0] + (ni - 1.0) * level.Step[0]);
      }
      for (vtkIdType nj = begin; nj < end; ++nj)
      {
        const double pj = level.Pixel0[1] + (static_cast<double>(nj) - 1.0) * level.Step[1];
        std::fill(v.begin(), v.end(), frame.IndexToV(local[2] + pj));
        mapping(nu, u.data(), v.data(), pu.data(), pv.data());
        float* d = level.Displacement.data() + 2 * nj * nu;
        for (int ni = 0; ni < nu; ++ni)
        {
          const double pi = level.Pixel0[0] + (ni - 1.0) * level.Step[0];
          d[2 * ni] = static_cast<float>(frame.UToIndex(pu[ni]) - local[0] - pi);
          d[2 * ni + 1] = static_cast<float>(frame.VToIndex(pv[ni]) - local[2] - pj);
        }
      }
    });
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
  const float* wv = level.Weights[1].data() + 4 * (rj % stepV);

  // Interpolate along v once for the whole row of nodes.
  thread_local std::vector<float> nodeRow;
  nodeRow.resize(2 * static_cast<size_t>(nodesU));
  const float* r0 = level.Displacement.data() + 2 * static_cast<size_t>(cellV) * nodesU;
  const float* r1 = r0 + 2 * nodesU;
  const float* r2 = r1 + 2 * nodesU;
  const float* r3 = r2 + 2 * nodesU;
  for (int n = 0; n < 2 * nodesU; ++n)
  {
    nodeRow[n] = wv[0] * r0[n] + wv[1] * r1[n] + wv[2] * r2[n] + wv[3] * r3[n];
  }

  // Then along u, cell by cell, with the tabulated weights of each phase.
  const float rowF = static_cast<float>(row);
  const float* nr = nodeRow.data();
  int p = first;
  while (p < last)
  {
    const int q = p - level.Pixel0[0];
    const int cell = q / stepU;
    const int phaseEnd = std::min(stepU, q % stepU + (last - p));
    const float* n0 = nr + 2 * cell;
    for (int k = q % stepU; k < phaseEnd; ++k, ++p)
    {
      const float* w = level.Weights[0].data() + 4 * k;
      const float du = w[0] * n0[0] + w[1] * n0[2] + w[2] * n0[4] + w[3] * n0[6];
      const float dv = w[0] * n0[1] + w[1] * n0[3] + w[2] * n0[5] + w[3] * n0[7];
      positions[2 * p] = static_cast<float>(p) + du;
      positions[2 * p + 1] = rowF + dv;
    }
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeDisplacementGrid::ComputeRow(int row, float* positions) const
{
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
    if (covered1 <= covered0)
    {
      this->InterpolateRow(*level, row, p0, p1, positions);
    }
    else
    {
      this->InterpolateRow(*level, row, p0, std::max(p0, covered0), positions);
      this->InterpolateRow(*level, row, std::min(p1, covered1), p1, positions);
    }
    covered0 = covered1 <= covered0 ? p0 : std::min(covered0, p0);
    covered1 = std::max(covered1, p1);
  }
  for (const ExactPixel& e : this->Exact[row])
  {
    positions[2 * e.Column] = e.Position[0];
    positions[2 * e.Column + 1] = e.Position[1];
  }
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
