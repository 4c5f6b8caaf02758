#include "vtkFisheyeSliceResampler.h"

#include "vtkDataArray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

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

inline int ClampIndex(int i, int n)
{
  return i < 0 ? 0 : (i >= n ? n - 1 : i);
}

// Clamp a position to [0, n - 1]; NaN (never produced by a valid lens) goes to 0.
inline float ClampPosition(float x, int n)
{
  if (!(x > 0.0f))
  {
    return 0.0f;
  }
  const float hi = static_cast<float>(n - 1);
  return x > hi ? hi : x;
}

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
// Element access: raw pointers for AOS arrays of type T, the virtual API otherwise.
template <typename T>
struct RawAccess
{
  const T* In;
  T* Out;
  int NC;
  double Get(vtkIdType t, int c) const { return static_cast<double>(this->In[t * this->NC + c]); }
  void Set(vtkIdType t, int c, double v) const
  {
    this->Out[t * this->NC + c] = ConvertSample<T>(v);
  }
};

struct GenericAccess
{
  vtkDataArray* In;
  vtkDataArray* Out;
  int NC;
  double Get(vtkIdType t, int c) const { return this->In->GetComponent(t, c); }
  void Set(vtkIdType t, int c, double v) const { this->Out->SetComponent(t, c, v); }
};

} // namespace

// Reads the resampler's private state for the typed row functions below.
struct vtkFisheyeSliceResamplerAccess
{
  template <typename T>
  static RawAccess<T> Raw(const vtkFisheyeSliceResampler& r)
  {
    return RawAccess<T>{ static_cast<const T*>(r.InPointer), static_cast<T*>(r.OutPointer),
      r.Components };
  }
  static GenericAccess Generic(const vtkFisheyeSliceResampler& r)
  {
    return GenericAccess{ r.Input, r.Output, r.Components };
  }
  static const vtkFisheyeSliceResampler::Slice& In(const vtkFisheyeSliceResampler& r)
  {
    return r.In;
  }
  static const vtkFisheyeSliceResampler::Slice& Out(const vtkFisheyeSliceResampler& r)
  {
    return r.Out;
  }
};

namespace
{
//------------------------------------------------------------------------------
template <typename Access, int Mode>
struct vtkFisheyeSliceResamplerRows
{
  static void Run(const Access& a, const vtkFisheyeSliceResampler::Slice& s,
    const vtkFisheyeSliceResampler::Slice& o, int row, const float* positions)
  {
    const int nu = s.NumberOfU;
    const int nv = s.NumberOfV;
    const int nc = a.NC;
    const vtkIdType outRow = o.Offset + row * o.StrideV;
    for (int col = 0; col < nu; ++col)
    {
      const float x = ClampPosition(positions[2 * col], nu);
      const float y = ClampPosition(positions[2 * col + 1], nv);
      const vtkIdType outTuple = outRow + col * o.StrideU;
      if (Mode == vtkFisheyeSliceResampler::NEAREST)
      {
        const int i = ClampIndex(static_cast<int>(x + 0.5f), nu);
        const int j = ClampIndex(static_cast<int>(y + 0.5f), nv);
        const vtkIdType t = s.Offset + i * s.StrideU + j * s.StrideV;
        for (int c = 0; c < nc; ++c)
        {
          a.Set(outTuple, c, a.Get(t, c));
        }
      }
      else if (Mode == vtkFisheyeSliceResampler::LINEAR)
      {
        const int i0 = std::min(static_cast<int>(x), nu - 1);
        const int j0 = std::min(static_cast<int>(y), nv - 1);
        const vtkIdType di = i0 + 1 < nu ? s.StrideU : 0;
        const vtkIdType dj = j0 + 1 < nv ? s.StrideV : 0;
        const double fx = x - i0;
        const double fy = y - j0;
        const vtkIdType t00 = s.Offset + i0 * s.StrideU + j0 * s.StrideV;
        for (int c = 0; c < nc; ++c)
        {
          const double v00 = a.Get(t00, c);
          const double v10 = a.Get(t00 + di, c);
          const double v01 = a.Get(t00 + dj, c);
          const double v11 = a.Get(t00 + di + dj, c);
          const double v0 = v00 + fx * (v10 - v00);
          const double v1 = v01 + fx * (v11 - v01);
          a.Set(outTuple, c, v0 + fy * (v1 - v0));
        }
      }
      else
      {
        const int i0 = static_cast<int>(std::floor(x));
        const int j0 = static_cast<int>(std::floor(y));
        double wu[4], wv[4];
        CubicWeights(x - i0, wu);
        CubicWeights(y - j0, wv);
        vtkIdType ti[4], tj[4];
        for (int d = 0; d < 4; ++d)
        {
          ti[d] = ClampIndex(i0 - 1 + d, nu) * s.StrideU;
          tj[d] = s.Offset + ClampIndex(j0 - 1 + d, nv) * s.StrideV;
        }
        for (int c = 0; c < nc; ++c)
        {
          double acc = 0.0;
          for (int dj = 0; dj < 4; ++dj)
          {
            double racc = 0.0;
            for (int di = 0; di < 4; ++di)
            {
              racc += wu[di] * a.Get(tj[dj] + ti[di], c);
            }
            acc += wv[dj] * racc;
          }
          a.Set(outTuple, c, acc);
        }
      }
    }
  }
};

// The common case, one component and linear interpolation, as a tight loop the compiler can
// keep in registers: single precision for types that float represents exactly.
template <typename T>
void LinearScalarRow(const RawAccess<T>& a, const vtkFisheyeSliceResampler::Slice& s,
  const vtkFisheyeSliceResampler::Slice& o, int row, const float* positions)
{
  using Real = typename std::conditional<(sizeof(T) <= 2 || std::is_same<T, float>::value), float,
    double>::type;
  const int nu = s.NumberOfU;
  const int nv = s.NumberOfV;
  // Cells [0, n - 2]; a single-sample axis uses cell 0 with no neighbour.
  const int lastCellU = std::max(0, nu - 2);
  const int lastCellV = std::max(0, nv - 2);
  const vtkIdType su = nu > 1 ? s.StrideU : 0;
  const vtkIdType sv = nv > 1 ? s.StrideV : 0;
  const T* in = a.In + s.Offset;
  T* out = a.Out + o.Offset + row * o.StrideV;
  const float hiU = static_cast<float>(nu - 1);
  const float hiV = static_cast<float>(nv - 1);
  for (int col = 0; col < nu; ++col)
  {
    float x = positions[2 * col];
    float y = positions[2 * col + 1];
    x = x > 0.0f ? (x < hiU ? x : hiU) : 0.0f; // NaN -> 0
    y = y > 0.0f ? (y < hiV ? y : hiV) : 0.0f;
    const int i0 = std::min(static_cast<int>(x), lastCellU);
    const int j0 = std::min(static_cast<int>(y), lastCellV);
    const Real fx = static_cast<Real>(x - i0);
    const Real fy = static_cast<Real>(y - j0);
    const T* p = in + i0 * s.StrideU + j0 * s.StrideV;
    const Real v00 = static_cast<Real>(p[0]);
    const Real v10 = static_cast<Real>(p[su]);
    const Real v01 = static_cast<Real>(p[sv]);
    const Real v11 = static_cast<Real>(p[su + sv]);
    const Real v0 = v00 + fx * (v10 - v00);
    const Real v1 = v01 + fx * (v11 - v01);
    const Real v = v0 + fy * (v1 - v0);
    if (std::is_integral<T>::value)
    {
      // Round half up without a floor() call (a library call on baseline x86-64): truncation
      // is floor for v + 0.5 >= 0, else step down when truncation went up.
      const Real h = v + Real(0.5);
      long long t = static_cast<long long>(h);
      t -= (static_cast<Real>(t) > h) ? 1 : 0;
      out[col * o.StrideU] = static_cast<T>(t);
    }
    else
    {
      out[col * o.StrideU] = static_cast<T>(v);
    }
  }
}

template <typename T, int Mode>
void TypedRow(const vtkFisheyeSliceResampler& r, int row, const float* positions)
{
  if (Mode == vtkFisheyeSliceResampler::LINEAR && vtkFisheyeSliceResamplerAccess::Raw<T>(r).NC == 1)
  {
    LinearScalarRow<T>(vtkFisheyeSliceResamplerAccess::Raw<T>(r),
      vtkFisheyeSliceResamplerAccess::In(r), vtkFisheyeSliceResamplerAccess::Out(r), row,
      positions);
    return;
  }
  vtkFisheyeSliceResamplerRows<RawAccess<T>, Mode>::Run(vtkFisheyeSliceResamplerAccess::Raw<T>(r),
    vtkFisheyeSliceResamplerAccess::In(r), vtkFisheyeSliceResamplerAccess::Out(r), row, positions);
}

template <typename T>
vtkFisheyeSliceResampler::RowFunction TypedRowFunction(int mode)
{
  switch (mode)
  {
    case vtkFisheyeSliceResampler::NEAREST:
      return &TypedRow<T, vtkFisheyeSliceResampler::NEAREST>;
    case vtkFisheyeSliceResampler::CUBIC:
      return &TypedRow<T, vtkFisheyeSliceResampler::CUBIC>;
    default:
      return &TypedRow<T, vtkFisheyeSliceResampler::LINEAR>;
  }
}
}

//------------------------------------------------------------------------------
bool vtkFisheyeSliceResampler::Prepare(vtkDataArray* input, const Slice& inputSlice,
  int interpolation, vtkDataArray* output, const Slice& outputSlice)
{
  const auto lastTuple = [](const Slice& s)
  { return s.Offset + (s.NumberOfU - 1) * s.StrideU + (s.NumberOfV - 1) * s.StrideV; };
  this->Typed = nullptr;
  if (!input || !output || inputSlice.NumberOfU <= 0 || inputSlice.NumberOfV <= 0 ||
    outputSlice.NumberOfU != inputSlice.NumberOfU ||
    outputSlice.NumberOfV != inputSlice.NumberOfV ||
    input->GetNumberOfComponents() != output->GetNumberOfComponents() || inputSlice.Offset < 0 ||
    outputSlice.Offset < 0 || lastTuple(inputSlice) >= input->GetNumberOfTuples() ||
    lastTuple(outputSlice) >= output->GetNumberOfTuples())
  {
    return false;
  }
  this->Input = input;
  this->Output = output;
  this->In = inputSlice;
  this->Out = outputSlice;
  this->Mode = interpolation;
  this->Components = input->GetNumberOfComponents();
  if (input->HasStandardMemoryLayout() && output->HasStandardMemoryLayout() &&
    input->GetDataType() == output->GetDataType())
  {
    this->InPointer = input->GetVoidPointer(0);
    this->OutPointer = output->GetVoidPointer(0);
    switch (input->GetDataType())
    {
      vtkTemplateMacro(this->Typed = TypedRowFunction<VTK_TT>(interpolation));
      default:
        break;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceResampler::ResampleRow(int row, const float* positions) const
{
  if (this->Typed)
  {
    this->Typed(*this, row, positions);
    return;
  }
  const GenericAccess a = vtkFisheyeSliceResamplerAccess::Generic(*this);
  switch (this->Mode)
  {
    case NEAREST:
      vtkFisheyeSliceResamplerRows<GenericAccess, NEAREST>::Run(
        a, this->In, this->Out, row, positions);
      break;
    case CUBIC:
      vtkFisheyeSliceResamplerRows<GenericAccess, CUBIC>::Run(
        a, this->In, this->Out, row, positions);
      break;
    default:
      vtkFisheyeSliceResamplerRows<GenericAccess, LINEAR>::Run(
        a, this->In, this->Out, row, positions);
      break;
  }
}
