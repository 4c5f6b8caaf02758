#include "vtkFisheyeThinPlateSplineMapping.h"

#include "vtkFisheyeThinPlateSplineKernel.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkThinPlateSplineTransform.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
// r^2 ln r from r^2 (no square root).
inline double Kernel(double r2)
{
  return r2 > 0.0 ? 0.5 * r2 * std::log(r2) : 0.0;
}
}

//------------------------------------------------------------------------------
vtkFisheyeThinPlateSplineMapping::vtkFisheyeThinPlateSplineMapping() = default;

//------------------------------------------------------------------------------
vtkFisheyeThinPlateSplineMapping::~vtkFisheyeThinPlateSplineMapping() = default;

//------------------------------------------------------------------------------
bool vtkFisheyeThinPlateSplineMapping::SetLandmarks(const vtkFisheyeLensLandmarks& landmarks)
{
  this->Landmarks = landmarks;
  this->Transform = nullptr;

  // Centre and scale the sources to the unit box for a well-conditioned system. The spline
  // is invariant under such a similarity: the affine part absorbs the change of scale of U.
  double lo[2] = { landmarks.GetSource(0)[0], landmarks.GetSource(0)[1] };
  double hi[2] = { lo[0], lo[1] };
  for (int i = 1; i < N; ++i)
  {
    for (int a = 0; a < 2; ++a)
    {
      lo[a] = std::min(lo[a], landmarks.GetSource(i)[a]);
      hi[a] = std::max(hi[a], landmarks.GetSource(i)[a]);
    }
  }
  this->Offset[0] = 0.5 * (lo[0] + hi[0]);
  this->Offset[1] = 0.5 * (lo[1] + hi[1]);
  const double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  this->Scale = extent > 0.0 ? 1.0 / extent : 1.0;

  // Coincident sources would make the system singular; keep the first of each (the fixed
  // border and ring landmarks come before the moving ones, so a fixed landmark wins).
  int kept[N];
  int n = 0;
  for (int i = 0; i < N; ++i)
  {
    const double* si = landmarks.GetSource(i);
    bool duplicate = false;
    for (int k = 0; k < n && !duplicate; ++k)
    {
      const double* sk = landmarks.GetSource(kept[k]);
      duplicate = std::abs(si[0] - sk[0]) * this->Scale <= 1e-9 &&
        std::abs(si[1] - sk[1]) * this->Scale <= 1e-9;
    }
    if (!duplicate)
    {
      kept[n++] = i;
    }
  }
  this->Count = n;

  // [K P; P^T 0] [w; a] = [d; 0] for the displacements d = target - source (local units).
  const int M = n + 3;
  std::vector<double> storage(static_cast<size_t>(M) * M, 0.0);
  std::vector<double*> rows(M);
  for (int r = 0; r < M; ++r)
  {
    rows[r] = storage.data() + static_cast<size_t>(r) * M;
  }
  std::vector<double> du(M, 0.0), dv(M, 0.0);
  for (int k = 0; k < n; ++k)
  {
    const double* src = landmarks.GetSource(kept[k]);
    const double* dst = landmarks.GetTarget(kept[k]);
    this->SourceU[k] = (src[0] - this->Offset[0]) * this->Scale;
    this->SourceV[k] = (src[1] - this->Offset[1]) * this->Scale;
    du[k] = (dst[0] - src[0]) * this->Scale;
    dv[k] = (dst[1] - src[1]) * this->Scale;
  }
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const double x = this->SourceU[i] - this->SourceU[j];
      const double y = this->SourceV[i] - this->SourceV[j];
      rows[i][j] = Kernel(x * x + y * y);
    }
    rows[i][n] = rows[n][i] = 1.0;
    rows[i][n + 1] = rows[n + 1][i] = this->SourceU[i];
    rows[i][n + 2] = rows[n + 2][i] = this->SourceV[i];
  }
  std::vector<int> index(M);
  std::fill(this->WeightU, this->WeightU + N, 0.0);
  std::fill(this->WeightV, this->WeightV + N, 0.0);
  std::fill(this->Affine, this->Affine + 6, 0.0);
  if (!vtkMath::LUFactorLinearSystem(rows.data(), index.data(), M))
  {
    this->Count = 0;
    return false;
  }
  vtkMath::LUSolveLinearSystem(rows.data(), index.data(), du.data(), M);
  vtkMath::LUSolveLinearSystem(rows.data(), index.data(), dv.data(), M);
  std::copy(du.begin(), du.begin() + n, this->WeightU);
  std::copy(dv.begin(), dv.begin() + n, this->WeightV);
  this->Affine[0] = du[n];
  this->Affine[1] = du[n + 1];
  this->Affine[2] = du[n + 2];
  this->Affine[3] = dv[n];
  this->Affine[4] = dv[n + 1];
  this->Affine[5] = dv[n + 2];
  return true;
}

//------------------------------------------------------------------------------
void vtkFisheyeThinPlateSplineMapping::Map(double u, double v, double out[2]) const
{
  this->Map(1, &u, &v, out, out + 1);
}

//------------------------------------------------------------------------------
void vtkFisheyeThinPlateSplineMapping::Map(
  int n, const double* u, const double* v, double* outU, double* outV) const
{
  constexpr int Block = 128;
  double x[Block], y[Block], dx[Block], dy[Block];
  const double* a = this->Affine;
  for (int k0 = 0; k0 < n; k0 += Block)
  {
    const int m = std::min(Block, n - k0);
    for (int k = 0; k < m; ++k)
    {
      x[k] = (u[k0 + k] - this->Offset[0]) * this->Scale;
      y[k] = (v[k0 + k] - this->Offset[1]) * this->Scale;
      dx[k] = a[0] + a[1] * x[k] + a[2] * y[k];
      dy[k] = a[3] + a[4] * x[k] + a[5] * y[k];
    }
    // Padded to a multiple of 8 points (copies of the last, results unused): the kernel's vector
    // loop then has no scalar remainder (whose logarithms cost several times more per point).
    const int padded = std::min(Block, (m + 7) / 8 * 8);
    for (int k = m; k < padded; ++k)
    {
      x[k] = x[m - 1];
      y[k] = y[m - 1];
      dx[k] = dy[k] = 0.0;
    }
    vtkFisheyeThinPlateSplineKernel::Accumulate(this->Count, this->SourceU, this->SourceV,
      this->WeightU, this->WeightV, padded, x, y, dx, dy);
    for (int k = 0; k < m; ++k)
    {
      // Written after reading: the outputs may alias the inputs (Map(u, v, out)).
      const double pu = u[k0 + k] + dx[k] / this->Scale;
      const double pv = v[k0 + k] + dy[k] / this->Scale;
      outU[k0 + k] = pu;
      outV[k0 + k] = pv;
    }
  }
}

//------------------------------------------------------------------------------
vtkThinPlateSplineTransform* vtkFisheyeThinPlateSplineMapping::GetTransform()
{
  if (!this->Transform)
  {
    vtkNew<vtkPoints> source;
    vtkNew<vtkPoints> target;
    source->SetDataTypeToDouble();
    target->SetDataTypeToDouble();
    for (int i = 0; i < N; ++i)
    {
      const double* s = this->Landmarks.GetSource(i);
      const double* t = this->Landmarks.GetTarget(i);
      source->InsertNextPoint(s[0], s[1], 0.0);
      target->InsertNextPoint(t[0], t[1], 0.0);
    }
    this->Transform = vtkSmartPointer<vtkThinPlateSplineTransform>::New();
    this->Transform->SetBasisToR2LogR();
    this->Transform->SetSigma(1.0);
    this->Transform->SetSourceLandmarks(source);
    this->Transform->SetTargetLandmarks(target);
    this->Transform->Update();
  }
  return this->Transform;
}
