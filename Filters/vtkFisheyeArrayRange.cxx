#include "vtkFisheyeArrayRange.h"

#include "vtkDataArray.h"
#include "vtkFisheyeMinMaxPrivate.h"
#include "vtkFisheyeParallel.h"
#include "vtkFisheyeSimd.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkInformationInformationVectorKey.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkTypeTraits.h"

#include <cmath>
#include <limits>
#include <mutex>
#include <type_traits>

#if defined(__GNUC__) && defined(__x86_64__)
#define FISHEYE_RANGE_X86_SIMD 1
#include <immintrin.h>
#else
#define FISHEYE_RANGE_X86_SIMD 0
#endif

namespace
{
// VTK's comparisons: a NaN value never replaces an extreme (vtkFisheyeMinMaxPrivate.h).
using vtkFisheyeMinMax::Higher;
using vtkFisheyeMinMax::Lower;

template <typename T>
inline bool IsInfinite(T value)
{
  if constexpr (std::numeric_limits<T>::has_infinity)
  {
    return std::isinf(value);
  }
  else
  {
    (void)value;
    return false;
  }
}

// Extremes of one component, `count` values `stride` apart, in lanes that the compiler turns
// into vector minimum / maximum instructions (no reduction to reassociate: each lane is its own
// chain, folded at the end). out = (min, max, finite min, finite max).
template <typename T>
inline __attribute__((always_inline)) void SingleComponent(
  const T* p, vtkIdType count, vtkIdType stride, T out[4])
{
  constexpr bool floating = std::numeric_limits<T>::has_infinity;
  constexpr int lanes = static_cast<int>(64 / sizeof(T));
  const T inf = floating ? std::numeric_limits<T>::infinity() : T(0);
  T lo[lanes], hi[lanes], flo[lanes], fhi[lanes];
  for (int l = 0; l < lanes; ++l)
  {
    lo[l] = flo[l] = vtkTypeTraits<T>::Max();
    hi[l] = fhi[l] = vtkTypeTraits<T>::Min();
  }
  vtkIdType i = 0;
  if (stride == 1)
  {
    for (; i + lanes <= count; i += lanes)
    {
      for (int l = 0; l < lanes; ++l)
      {
        const T v = p[i + l];
        lo[l] = Lower(lo[l], v);
        hi[l] = Higher(hi[l], v);
        if (floating)
        {
          flo[l] = (v < flo[l] && v > -inf) ? v : flo[l];
          fhi[l] = (v > fhi[l] && v < inf) ? v : fhi[l];
        }
      }
    }
  }
  for (; i < count; ++i)
  {
    const T v = p[i * stride];
    lo[0] = Lower(lo[0], v);
    hi[0] = Higher(hi[0], v);
    if (floating)
    {
      flo[0] = (v < flo[0] && v > -inf) ? v : flo[0];
      fhi[0] = (v > fhi[0] && v < inf) ? v : fhi[0];
    }
  }
  for (int l = 1; l < lanes; ++l)
  {
    lo[0] = Lower(lo[0], lo[l]);
    hi[0] = Higher(hi[0], hi[l]);
    flo[0] = Lower(flo[0], flo[l]);
    fhi[0] = Higher(fhi[0], fhi[l]);
  }
  out[0] = lo[0];
  out[1] = hi[0];
  out[2] = floating ? flo[0] : lo[0];
  out[3] = floating ? fhi[0] : hi[0];
}

template <typename T>
void SingleComponentBaseline(const T* p, vtkIdType count, vtkIdType stride, T out[4])
{
  SingleComponent(p, count, stride, out);
}

#if FISHEYE_RANGE_X86_SIMD
using vtkFisheyeMinMax::Vector256;

// SingleComponent for contiguous float or double values at the price of one minimum and one
// maximum per value: the finite extremes differ from the extremes only when the values hold an
// infinity, and then the minimum is -inf or the maximum +inf (nothing else compares beyond
// them); only then are the values gathered again with SingleComponent's finite tests. The
// lanes (64 bytes: two registers, lane l in register l / k at position l % k), the tail on lane
// 0 and the final fold are SingleComponent's, in its order, so the results are its own bit for
// bit (zeros' signs included). Written with intrinsics: GCC 12 does not vectorise the minimum /
// maximum-only form of SingleComponent's lanes.
template <typename T>
__attribute__((target("avx2"))) void FloatingAVX2(const T* p, vtkIdType count, T out[4])
{
  using V = Vector256<T>;
  constexpr int width = static_cast<int>(32 / sizeof(T));
  constexpr int lanes = 2 * width;
  typename V::Type lo0 = V::Set1(vtkTypeTraits<T>::Max()), lo1 = lo0;
  typename V::Type hi0 = V::Set1(vtkTypeTraits<T>::Min()), hi1 = hi0;
  vtkIdType i = 0;
  for (; i + lanes <= count; i += lanes)
  {
    const typename V::Type v0 = V::Load(p + i);
    const typename V::Type v1 = V::Load(p + i + width);
    lo0 = V::Min(v0, lo0);
    lo1 = V::Min(v1, lo1);
    hi0 = V::Max(v0, hi0);
    hi1 = V::Max(v1, hi1);
  }
  T lo[lanes], hi[lanes];
  V::Store(lo, lo0);
  V::Store(lo + width, lo1);
  V::Store(hi, hi0);
  V::Store(hi + width, hi1);
  for (; i < count; ++i)
  {
    lo[0] = Lower(lo[0], p[i]);
    hi[0] = Higher(hi[0], p[i]);
  }
  for (int l = 1; l < lanes; ++l)
  {
    lo[0] = Lower(lo[0], lo[l]);
    hi[0] = Higher(hi[0], hi[l]);
  }
  const T inf = std::numeric_limits<T>::infinity();
  if (lo[0] == -inf || hi[0] == inf)
  {
    SingleComponent(p, count, 1, out);
    return;
  }
  out[0] = out[2] = lo[0];
  out[1] = out[3] = hi[0];
}

template <typename T>
__attribute__((target("avx2"))) void SingleComponentAVX2(
  const T* p, vtkIdType count, vtkIdType stride, T out[4])
{
  if constexpr (std::is_same<T, float>::value || std::is_same<T, double>::value)
  {
    if (stride == 1)
    {
      FloatingAVX2(p, count, out);
      return;
    }
  }
  SingleComponent(p, count, stride, out);
}
#endif
} // namespace

// Adds values of type T to an accumulator (friend of vtkFisheyeArrayRange).
template <typename T>
struct vtkFisheyeArrayRangeAdd
{
  static void Run(vtkFisheyeArrayRange& r, const T* p, vtkIdType count, vtkIdType stride)
  {
    const int nc = r.Components;
    r.Tuples += count;
    if (nc == 1)
    {
      T e[4];
#if FISHEYE_RANGE_X86_SIMD
      if (vtkFisheyeSimd::GetLevel() >= vtkFisheyeSimd::AVX2)
      {
        SingleComponentAVX2(p, count, stride, e);
      }
      else
#endif
      {
        SingleComponentBaseline(p, count, stride, e);
      }
      Fold(r.Ranges.data(), e[0], e[1]);
      Fold(r.FiniteRanges.data(), e[2], e[3]);
      return;
    }
    // Several components: per component, and the squared norm.
    constexpr int maxLocal = 16;
    T lo[maxLocal], hi[maxLocal], flo[maxLocal], fhi[maxLocal];
    const int local = nc < maxLocal ? nc : maxLocal;
    for (int c = 0; c < local; ++c)
    {
      lo[c] = flo[c] = vtkTypeTraits<T>::Max();
      hi[c] = fhi[c] = vtkTypeTraits<T>::Min();
    }
    double* n2 = r.Norm2;
    double* fn2 = r.FiniteNorm2;
    for (vtkIdType i = 0; i < count; ++i)
    {
      const T* t = p + i * stride;
      double s = 0.0; // VTK sums the squares in double whatever the type
      for (int c = 0; c < nc; ++c)
      {
        const T v = t[c];
        const double d = static_cast<double>(v);
        s += d * d;
        if (c < local)
        {
          lo[c] = Lower(lo[c], v);
          hi[c] = Higher(hi[c], v);
          if (!IsInfinite(v))
          {
            flo[c] = Lower(flo[c], v);
            fhi[c] = Higher(fhi[c], v);
          }
        }
        else
        {
          // Beyond the local lanes (more than 16 components): straight into the doubles.
          T one[1] = { v };
          T ext[4];
          SingleComponentBaseline(one, 1, 1, ext);
          Fold(r.Ranges.data() + 2 * c, ext[0], ext[1]);
          Fold(r.FiniteRanges.data() + 2 * c, ext[2], ext[3]);
        }
      }
      // vtkDataArrayPrivate's detail::min / max: (s <= min ? s : min), (s > max ? s : max).
      n2[0] = s <= n2[0] ? s : n2[0];
      n2[1] = s > n2[1] ? s : n2[1];
      if (!IsInfinite(s))
      {
        fn2[0] = s <= fn2[0] ? s : fn2[0];
        fn2[1] = s > fn2[1] ? s : fn2[1];
      }
    }
    for (int c = 0; c < local; ++c)
    {
      Fold(r.Ranges.data() + 2 * c, lo[c], hi[c]);
      Fold(r.FiniteRanges.data() + 2 * c, flo[c], fhi[c]);
    }
  }

  // Extremes in T into extremes in double (exact or monotonic conversions).
  static void Fold(double* range, T lo, T hi)
  {
    range[0] = Lower(range[0], static_cast<double>(lo));
    range[1] = Higher(range[1], static_cast<double>(hi));
  }
};

//------------------------------------------------------------------------------
void vtkFisheyeArrayRange::Initialize(int dataType, int components)
{
  this->DataType = dataType;
  this->Components = components > 0 ? components : 0;
  this->Valid = false;
  this->Ranges.clear();
  this->FiniteRanges.clear();
  double lo = 0.0, hi = 0.0;
  switch (dataType)
  {
    vtkTemplateMacro(lo = static_cast<double>(vtkTypeTraits<VTK_TT>::Max());
                     hi = static_cast<double>(vtkTypeTraits<VTK_TT>::Min()); this->Valid = true);
    default:
      break;
  }
  if (this->Components == 0)
  {
    this->Valid = false;
  }
  for (int c = 0; c < this->Components; ++c)
  {
    this->Ranges.push_back(lo);
    this->Ranges.push_back(hi);
    this->FiniteRanges.push_back(lo);
    this->FiniteRanges.push_back(hi);
  }
  this->Norm2[0] = this->FiniteNorm2[0] = vtkTypeTraits<double>::Max();
  this->Norm2[1] = this->FiniteNorm2[1] = vtkTypeTraits<double>::Min();
  this->Tuples = 0;
}

//------------------------------------------------------------------------------
void vtkFisheyeArrayRange::AddTuples(const void* values, vtkIdType count, vtkIdType stride)
{
  if (!this->Valid || count <= 0)
  {
    return;
  }
  switch (this->DataType)
  {
    vtkTemplateMacro(vtkFisheyeArrayRangeAdd<VTK_TT>::Run(
      *this, static_cast<const VTK_TT*>(values), count, stride));
    default:
      this->Valid = false;
      break;
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeArrayRange::AddExtremes(vtkIdType count, const double extremes[4])
{
  if (!this->Valid || count <= 0)
  {
    return;
  }
  if (this->Components != 1)
  {
    this->Valid = false;
    return;
  }
  // As vtkFisheyeArrayRangeAdd<T>::Fold() folds AddTuples()' extremes.
  this->Tuples += count;
  this->Ranges[0] = Lower(this->Ranges[0], extremes[0]);
  this->Ranges[1] = Higher(this->Ranges[1], extremes[1]);
  this->FiniteRanges[0] = Lower(this->FiniteRanges[0], extremes[2]);
  this->FiniteRanges[1] = Higher(this->FiniteRanges[1], extremes[3]);
}

//------------------------------------------------------------------------------
void vtkFisheyeArrayRange::Merge(const vtkFisheyeArrayRange& other)
{
  if (other.DataType != this->DataType || other.Components != this->Components)
  {
    this->Valid = false;
    return;
  }
  this->Valid = this->Valid && other.Valid;
  this->Tuples += other.Tuples;
  for (size_t i = 0; i < this->Ranges.size(); i += 2)
  {
    this->Ranges[i] = Lower(this->Ranges[i], other.Ranges[i]);
    this->Ranges[i + 1] = Higher(this->Ranges[i + 1], other.Ranges[i + 1]);
    this->FiniteRanges[i] = Lower(this->FiniteRanges[i], other.FiniteRanges[i]);
    this->FiniteRanges[i + 1] = Higher(this->FiniteRanges[i + 1], other.FiniteRanges[i + 1]);
  }
  this->Norm2[0] = Lower(this->Norm2[0], other.Norm2[0]);
  this->Norm2[1] = Higher(this->Norm2[1], other.Norm2[1]);
  this->FiniteNorm2[0] = Lower(this->FiniteNorm2[0], other.FiniteNorm2[0]);
  this->FiniteNorm2[1] = Higher(this->FiniteNorm2[1], other.FiniteNorm2[1]);
}

//------------------------------------------------------------------------------
void vtkFisheyeArrayRange::GetRange(int component, double range[2]) const
{
  this->Select(this->Ranges, this->Norm2, component, range);
}

//------------------------------------------------------------------------------
void vtkFisheyeArrayRange::GetFiniteRange(int component, double range[2]) const
{
  this->Select(this->FiniteRanges, this->FiniteNorm2, component, range);
}

//------------------------------------------------------------------------------
void vtkFisheyeArrayRange::Select(
  const std::vector<double>& ranges, const double norm2[2], int component, double range[2]) const
{
  if (component < 0 && this->Components == 1)
  {
    component = 0;
  }
  if (component < 0)
  {
    range[0] = this->Tuples ? std::sqrt(norm2[0]) : norm2[0];
    range[1] = this->Tuples ? std::sqrt(norm2[1]) : norm2[1];
  }
  else if (component < this->Components)
  {
    range[0] = ranges[2 * component];
    range[1] = ranges[2 * component + 1];
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeArrayRange::Store(vtkDataArray* array) const
{
  if (!this->Valid || this->Tuples == 0 || !array || array->GetDataType() != this->DataType ||
    array->GetNumberOfComponents() != this->Components)
  {
    return;
  }
  vtkInformation* info = array->GetInformation();
  const auto perComponent = [&](vtkInformationInformationVectorKey* key, bool finite)
  {
    vtkNew<vtkInformationVector> components;
    components->SetNumberOfInformationObjects(this->Components);
    for (int c = 0; c < this->Components; ++c)
    {
      double range[2];
      finite ? this->GetFiniteRange(c, range) : this->GetRange(c, range);
      components->GetInformationObject(c)->Set(vtkDataArray::COMPONENT_RANGE(), range, 2);
    }
    info->Set(key, components);
  };
  perComponent(vtkAbstractArray::PER_COMPONENT(), false);
  perComponent(vtkAbstractArray::PER_FINITE_COMPONENT(), true);
  if (this->Components > 1)
  {
    double range[2];
    this->GetRange(-1, range);
    info->Set(vtkDataArray::L2_NORM_RANGE(), range, 2);
    this->GetFiniteRange(-1, range);
    info->Set(vtkDataArray::L2_NORM_FINITE_RANGE(), range, 2);
  }
}

//------------------------------------------------------------------------------
vtkFisheyeArrayRange vtkFisheyeArrayRange::Compute(vtkDataArray* array, int threads)
{
  vtkFisheyeArrayRange result;
  if (!array)
  {
    return result;
  }
  const int nc = array->GetNumberOfComponents();
  result.Initialize(array->GetDataType(), nc);
  if (!array->HasStandardMemoryLayout())
  {
    result.Invalidate();
    return result;
  }
  const char* base = static_cast<const char*>(array->GetVoidPointer(0));
  const vtkIdType tupleBytes = static_cast<vtkIdType>(array->GetDataTypeSize()) * nc;
  std::mutex mutex;
  vtkFisheyeParallel::For(0, array->GetNumberOfTuples(), threads, 65536,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkFisheyeArrayRange block;
      block.Initialize(result.DataType, nc);
      block.AddTuples(base + begin * tupleBytes, end - begin, nc);
      const std::lock_guard<std::mutex> lock(mutex);
      result.Merge(block);
    });
  return result;
}
