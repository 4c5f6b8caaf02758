#include "vtkFisheyeSliceResampler.h"

#include "vtkDataArray.h"
#include "vtkFisheyeParallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

namespace
{
//------------------------------------------------------------------------------
template <typename T>
inline T ConvertSample(double value)
{
  if (std::is_integral<T>::value)
  {
    const double lo = static_cast<double>(std::numeric_limits<T>::lowest());
    const double hi = static_cast<double>(std::numeric_limits<T>::max());
    value = std::floor(value + 0.5);
    value = value < lo ? lo : (value > hi ? hi : value);
  }
  return static_cast<T>(value);
}

//------------------------------------------------------------------------------
inline int ClampIndex(int i, int n)
{
  return i < 0 ? 0 : (i >= n ? n - 1 : i);
}

//------------------------------------------------------------------------------
inline double ClampPosition(double x, int n)
{
  // NaN positions (never produced by a valid lens) fall back to the first sample.
  if (!(x > 0.0))
  {
    return 0.0;
  }
  return x > n - 1 ? static_cast<double>(n - 1) : x;
}

//------------------------------------------------------------------------------
// Catmull-Rom weights (a = -0.5), the cubic kernel of vtkImageInterpolator.
inline void CubicWeights(double t, double w[4])
{
  const double t2 = t * t;
  const double t3 = t2 * t;
  w[0] = -0.5 * t3 + t2 - 0.5 * t;
  w[1] = 1.5 * t3 - 2.5 * t2 + 1.0;
  w[2] = -1.5 * t3 + 2.0 * t2 + 0.5 * t;
  w[3] = 0.5 * t3 - 0.5 * t2;
}

//------------------------------------------------------------------------------
// Reads component c of tuple t: a raw pointer for AOS arrays, the virtual API otherwise.
template <typename T>
struct RawAccess
{
  const T* In;
  T* Out;
  int NC;
  double Get(vtkIdType t, int c) const { return static_cast<double>(this->In[t * this->NC + c]); }
  void Set(vtkIdType t, int c, double v) const { this->Out[t * this->NC + c] = ConvertSample<T>(v); }
};

struct GenericAccess
{
  vtkDataArray* In;
  vtkDataArray* Out;
  int NC;
  double Get(vtkIdType t, int c) const { return this->In->GetComponent(t, c); }
  void Set(vtkIdType t, int c, double v) const { this->Out->SetComponent(t, c, v); }
};

//------------------------------------------------------------------------------
template <typename Access>
void ResampleRows(const Access& a, const vtkFisheyeSliceResampler::Slice& s, const float* positions,
  int interpolation, const vtkFisheyeSliceResampler::Slice& o, vtkIdType rowBegin, vtkIdType rowEnd)
{
  const int nu = s.NumberOfU;
  const int nv = s.NumberOfV;
  const int nc = a.NC;
  std::vector<double> acc(nc);
  for (vtkIdType row = rowBegin; row < rowEnd; ++row)
  {
    for (int col = 0; col < nu; ++col)
    {
      const vtkIdType k = row * nu + col;
      const double x = ClampPosition(positions[2 * k], nu);
      const double y = ClampPosition(positions[2 * k + 1], nv);
      const vtkIdType outTuple = o.Offset + col * o.StrideU + row * o.StrideV;
      if (interpolation == vtkFisheyeSliceResampler::NEAREST)
      {
        const int i = ClampIndex(static_cast<int>(std::floor(x + 0.5)), nu);
        const int j = ClampIndex(static_cast<int>(std::floor(y + 0.5)), nv);
        const vtkIdType t = s.Offset + i * s.StrideU + j * s.StrideV;
        for (int c = 0; c < nc; ++c)
        {
          a.Set(outTuple, c, a.Get(t, c));
        }
      }
      else if (interpolation == vtkFisheyeSliceResampler::CUBIC)
      {
        const int i0 = static_cast<int>(std::floor(x));
        const int j0 = static_cast<int>(std::floor(y));
        double wu[4], wv[4];
        CubicWeights(x - i0, wu);
        CubicWeights(y - j0, wv);
        std::fill(acc.begin(), acc.end(), 0.0);
        for (int dj = 0; dj < 4; ++dj)
        {
          const vtkIdType rowBase = s.Offset + ClampIndex(j0 - 1 + dj, nv) * s.StrideV;
          for (int di = 0; di < 4; ++di)
          {
            const double w = wu[di] * wv[dj];
            const vtkIdType t = rowBase + ClampIndex(i0 - 1 + di, nu) * s.StrideU;
            for (int c = 0; c < nc; ++c)
            {
              acc[c] += w * a.Get(t, c);
            }
          }
        }
        for (int c = 0; c < nc; ++c)
        {
          a.Set(outTuple, c, acc[c]);
        }
      }
      else
      {
        const int i0 = std::min(static_cast<int>(x), nu - 1);
        const int j0 = std::min(static_cast<int>(y), nv - 1);
        const int i1 = std::min(i0 + 1, nu - 1);
        const int j1 = std::min(j0 + 1, nv - 1);
        const double fx = x - i0;
        const double fy = y - j0;
        const vtkIdType t00 = s.Offset + i0 * s.StrideU + j0 * s.StrideV;
        const vtkIdType t10 = s.Offset + i1 * s.StrideU + j0 * s.StrideV;
        const vtkIdType t01 = s.Offset + i0 * s.StrideU + j1 * s.StrideV;
        const vtkIdType t11 = s.Offset + i1 * s.StrideU + j1 * s.StrideV;
        for (int c = 0; c < nc; ++c)
        {
          const double v0 = a.Get(t00, c) + fx * (a.Get(t10, c) - a.Get(t00, c));
          const double v1 = a.Get(t01, c) + fx * (a.Get(t11, c) - a.Get(t01, c));
          a.Set(outTuple, c, v0 + fy * (v1 - v0));
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
template <typename Access>
void ResampleParallel(const Access& a, const vtkFisheyeSliceResampler::Slice& s,
  const float* positions, int interpolation, const vtkFisheyeSliceResampler::Slice& o,
  int threads)
{
  const vtkIdType minRows = std::max<vtkIdType>(1, 16384 / std::max(1, s.NumberOfU));
  vtkFisheyeParallel::For(0, s.NumberOfV, threads, minRows, [&](vtkIdType begin, vtkIdType end) {
    ResampleRows(a, s, positions, interpolation, o, begin, end);
  });
}

//------------------------------------------------------------------------------
template <typename T>
void ResampleTyped(vtkDataArray* input, const vtkFisheyeSliceResampler::Slice& s,
  const float* positions, int interpolation, vtkDataArray* output,
  const vtkFisheyeSliceResampler::Slice& o, int threads)
{
  RawAccess<T> a{ static_cast<const T*>(input->GetVoidPointer(0)),
    static_cast<T*>(output->GetVoidPointer(0)), input->GetNumberOfComponents() };
  ResampleParallel(a, s, positions, interpolation, o, threads);
}
} // namespace

//------------------------------------------------------------------------------
bool vtkFisheyeSliceResampler::Resample(vtkDataArray* input, const Slice& slice,
  const float* positions, int interpolation, vtkDataArray* output, const Slice& outputSlice,
  int threads)
{
  const auto lastTuple = [](const Slice& s) {
    return s.Offset + (s.NumberOfU - 1) * s.StrideU + (s.NumberOfV - 1) * s.StrideV;
  };
  if (!input || !output || !positions || slice.NumberOfU <= 0 || slice.NumberOfV <= 0 ||
    outputSlice.NumberOfU != slice.NumberOfU || outputSlice.NumberOfV != slice.NumberOfV ||
    input->GetNumberOfComponents() != output->GetNumberOfComponents() || slice.Offset < 0 ||
    outputSlice.Offset < 0 || lastTuple(slice) >= input->GetNumberOfTuples() ||
    lastTuple(outputSlice) >= output->GetNumberOfTuples())
  {
    return false;
  }
  const int nc = input->GetNumberOfComponents();
  if (input->HasStandardMemoryLayout() && output->HasStandardMemoryLayout() &&
    input->GetDataType() == output->GetDataType())
  {
    bool done = true;
    switch (input->GetDataType())
    {
      vtkTemplateMacro(ResampleTyped<VTK_TT>(
        input, slice, positions, interpolation, output, outputSlice, threads));
      default:
        done = false;
        break;
    }
    if (done)
    {
      return true;
    }
  }
  // Other layouts (SOA, implicit, bit arrays) go through the virtual API, on one thread: their
  // setters need not be safe for concurrent writes.
  GenericAccess a{ input, output, nc };
  ResampleRows(a, slice, positions, interpolation, outputSlice, 0, slice.NumberOfV);
  return true;
}
