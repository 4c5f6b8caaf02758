#include "vtkFisheyeSliceResampler.h"

#include "vtkDataArray.h"
#include "vtkFisheyeArrayRange.h"
#include "vtkFisheyeMinMaxPrivate.h"
#include "vtkFisheyeSimd.h"
#include "vtkTypeTraits.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#if defined(__GNUC__) && defined(__x86_64__)
#define FISHEYE_RESAMPLER_X86_SIMD 1
#include <immintrin.h>
#else
#define FISHEYE_RESAMPLER_X86_SIMD 0
#endif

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
  static vtkIdType CopyOffset(const vtkFisheyeSliceResampler& r) { return r.CopyOffset; }
};

namespace
{
//------------------------------------------------------------------------------
template <typename Access, int Mode>
struct vtkFisheyeSliceResamplerRows
{
  static void Run(const Access& a, const vtkFisheyeSliceResampler::Slice& s,
    const vtkFisheyeSliceResampler::Slice& o, int row, int first, int last, const float* positions)
  {
    const int nu = s.NumberOfU;
    const int nv = s.NumberOfV;
    const int nc = a.NC;
    const vtkIdType outRow = o.Offset + row * o.StrideV;
    for (int col = first; col < last; ++col)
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

// The common case, one component and linear interpolation: the row's geometry, shared by the
// scalar loop below and its vector versions.
template <typename T>
struct LinearRow
{
  int NU, NV;
  int LastCellU, LastCellV; // cells [0, n - 2]; a single-sample axis uses cell 0, no neighbour
  vtkIdType SU, SV;         // neighbour strides (0 on a single-sample axis)
  vtkIdType StrideU, StrideV;
  float HiU, HiV;
  const T* In;
  T* Out;
  vtkIdType OutStride;

  LinearRow(const RawAccess<T>& a, const vtkFisheyeSliceResampler::Slice& s,
    const vtkFisheyeSliceResampler::Slice& o, int row)
    : NU(s.NumberOfU)
    , NV(s.NumberOfV)
    , LastCellU(std::max(0, s.NumberOfU - 2))
    , LastCellV(std::max(0, s.NumberOfV - 2))
    , SU(s.NumberOfU > 1 ? s.StrideU : 0)
    , SV(s.NumberOfV > 1 ? s.StrideV : 0)
    , StrideU(s.StrideU)
    , StrideV(s.StrideV)
    , HiU(static_cast<float>(s.NumberOfU - 1))
    , HiV(static_cast<float>(s.NumberOfV - 1))
    , In(a.In + s.Offset)
    , Out(a.Out + o.Offset + row * o.StrideV)
    , OutStride(o.StrideU)
  {
  }
};

// Scalar loop over columns [first, last): single precision for types that float represents
// exactly. The vector kernels below do the same operations in the same order.
template <typename T>
void LinearScalarColumns(const LinearRow<T>& g, const float* positions, int first, int last)
{
  using Real = typename std::conditional<(sizeof(T) <= 2 || std::is_same<T, float>::value), float,
    double>::type;
  for (int col = first; col < last; ++col)
  {
    float x = positions[2 * col];
    float y = positions[2 * col + 1];
    x = x > 0.0f ? (x < g.HiU ? x : g.HiU) : 0.0f; // NaN -> 0
    y = y > 0.0f ? (y < g.HiV ? y : g.HiV) : 0.0f;
    const int i0 = std::min(static_cast<int>(x), g.LastCellU);
    const int j0 = std::min(static_cast<int>(y), g.LastCellV);
    const Real fx = static_cast<Real>(x - i0);
    const Real fy = static_cast<Real>(y - j0);
    const T* p = g.In + i0 * g.StrideU + j0 * g.StrideV;
    const Real v00 = static_cast<Real>(p[0]);
    const Real v10 = static_cast<Real>(p[g.SU]);
    const Real v01 = static_cast<Real>(p[g.SV]);
    const Real v11 = static_cast<Real>(p[g.SU + g.SV]);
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
      g.Out[col * g.OutStride] = static_cast<T>(t);
    }
    else
    {
      g.Out[col * g.OutStride] = static_cast<T>(v);
    }
  }
}

template <typename T>
void LinearScalarRow(
  const vtkFisheyeSliceResampler& r, int row, int first, int last, const float* positions)
{
  const LinearRow<T> g(vtkFisheyeSliceResamplerAccess::Raw<T>(r),
    vtkFisheyeSliceResamplerAccess::In(r), vtkFisheyeSliceResamplerAccess::Out(r), row);
  LinearScalarColumns<T>(g, positions, first, last);
}

#if FISHEYE_RESAMPLER_X86_SIMD
//------------------------------------------------------------------------------
// AVX2 version of LinearScalarColumns for float and the 8- and 16-bit integer types, 8 columns
// per step, for NU >= 2, an output row of unit stride and input indices that fit in 32 bits
// (LinearVectorRowFunction()). With StrideU == 1 (XY and XZ slices) the samples i0 and i0 + 1 of
// a row (both inside the row) are read as one 2 * sizeof(T)-byte load per column and row, element
// by element: on the machines measured (AMD EPYC) that beats the AVX2 and AVX-512 gather
// instructions; where 8 columns fall within one 9-sample window of a row, two vector loads and
// permutes replace those. Other strides (YZ slices of a volume) load each sample on its own.

// The sample pair (p[0], p[1]) as one integer.
template <typename T>
using PairBits = typename std::conditional<sizeof(T) == 4, long long,
  typename std::conditional<sizeof(T) == 2, int, unsigned short>::type>::type;

template <typename T>
inline PairBits<T> LoadPair(const T* p)
{
  PairBits<T> v;
  std::memcpy(&v, p, sizeof(v));
  return v;
}

// The float pairs at in + a and in + b in one register.
__attribute__((target("avx2"))) inline __m128i LoadTwoPairs(const float* in, int a, int b)
{
  return _mm_insert_epi64(_mm_cvtsi64_si128(LoadPair(in + a)), LoadPair(in + b), 1);
}

// The pairs at in + index[0..7]: v0 = the p[0]s, v1 = the p[1]s.
__attribute__((target("avx2"))) inline void LoadPairs(
  const float* in, __m256i index, __m256& v0, __m256& v1)
{
  alignas(32) int k[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(k), index);
  // a: pairs of columns 0..3, b: 4..7; as floats x0 y0 x1 y1 | x2 y2 x3 y3 (x = p[0], y = p[1]).
  const __m256 a = _mm256_castsi256_ps(
    _mm256_set_m128i(LoadTwoPairs(in, k[2], k[3]), LoadTwoPairs(in, k[0], k[1])));
  const __m256 b = _mm256_castsi256_ps(
    _mm256_set_m128i(LoadTwoPairs(in, k[6], k[7]), LoadTwoPairs(in, k[4], k[5])));
  v0 = _mm256_castpd_ps(_mm256_permute4x64_pd(
    _mm256_castps_pd(_mm256_shuffle_ps(a, b, _MM_SHUFFLE(2, 0, 2, 0))), 0xD8));
  v1 = _mm256_castpd_ps(_mm256_permute4x64_pd(
    _mm256_castps_pd(_mm256_shuffle_ps(a, b, _MM_SHUFFLE(3, 1, 3, 1))), 0xD8));
}

template <typename T>
__attribute__((target("avx2"))) inline void LoadPairs(
  const T* in, __m256i index, __m256& v0, __m256& v1)
{
  alignas(32) int k[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(k), index);
  // Lane c: the pair's bits (p[0] low, p[1] above it), then each sample sign- or zero-extended.
  const __m256i d = _mm256_setr_epi32(LoadPair(in + k[0]), LoadPair(in + k[1]), LoadPair(in + k[2]),
    LoadPair(in + k[3]), LoadPair(in + k[4]), LoadPair(in + k[5]), LoadPair(in + k[6]),
    LoadPair(in + k[7]));
  constexpr int bits = 8 * sizeof(T);
  if constexpr (std::is_signed<T>::value)
  {
    v0 = _mm256_cvtepi32_ps(_mm256_srai_epi32(_mm256_slli_epi32(d, 32 - bits), 32 - bits));
    v1 = _mm256_cvtepi32_ps(_mm256_srai_epi32(_mm256_slli_epi32(d, 32 - 2 * bits), 32 - bits));
  }
  else
  {
    const __m256i mask = _mm256_set1_epi32((1 << bits) - 1);
    v0 = _mm256_cvtepi32_ps(_mm256_and_si256(d, mask));
    v1 = _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(d, bits), mask));
  }
}

// Samples p[rel[0..7]] of the 8 samples from p on (a window of the row).
__attribute__((target("avx2"))) inline __m256 WindowSamples(const float* p, __m256i rel)
{
  return _mm256_permutevar8x32_ps(_mm256_loadu_ps(p), rel);
}

template <typename T>
__attribute__((target("avx2"))) inline __m256 WindowSamples(const T* p, __m256i rel)
{
  __m256i w;
  if constexpr (sizeof(T) == 2)
  {
    const __m128i raw = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    w = std::is_signed<T>::value ? _mm256_cvtepi16_epi32(raw) : _mm256_cvtepu16_epi32(raw);
  }
  else
  {
    const __m128i raw = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p));
    w = std::is_signed<T>::value ? _mm256_cvtepi8_epi32(raw) : _mm256_cvtepu8_epi32(raw);
  }
  return _mm256_cvtepi32_ps(_mm256_permutevar8x32_epi32(w, rel));
}

__attribute__((target("avx2"))) inline void StoreSamples(float* out, __m256 v)
{
  _mm256_storeu_ps(out, v);
}

template <typename T>
__attribute__((target("avx2"))) inline void StoreSamples(T* out, __m256 v)
{
  // floor(v + 0.5) as the scalar loop; linear interpolation keeps the values in T's range, so
  // the saturating packs below never saturate.
  const __m256i t = _mm256_cvttps_epi32(_mm256_floor_ps(_mm256_add_ps(v, _mm256_set1_ps(0.5f))));
  const __m256i packed =
    std::is_signed<T>::value ? _mm256_packs_epi32(t, t) : _mm256_packus_epi32(t, t);
  const __m128i words = _mm256_castsi256_si128(_mm256_permute4x64_epi64(packed, 0xD8));
  if constexpr (sizeof(T) == 2)
  {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), words);
  }
  else
  {
    const __m128i bytes =
      std::is_signed<T>::value ? _mm_packs_epi16(words, words) : _mm_packus_epi16(words, words);
    _mm_storel_epi64(reinterpret_cast<__m128i*>(out), bytes);
  }
}

// The samples at in + offset + k[0..7], one load each (u stride > 1: no pairs, no windows).
__attribute__((target("avx2"))) inline __m256 LoadSamples(
  const float* in, const int* k, vtkIdType offset)
{
  const float* p = in + offset;
  return _mm256_setr_ps(p[k[0]], p[k[1]], p[k[2]], p[k[3]], p[k[4]], p[k[5]], p[k[6]], p[k[7]]);
}

template <typename T>
__attribute__((target("avx2"))) inline __m256 LoadSamples(
  const T* in, const int* k, vtkIdType offset)
{
  const T* p = in + offset;
  return _mm256_cvtepi32_ps(
    _mm256_setr_epi32(p[k[0]], p[k[1]], p[k[2]], p[k[3]], p[k[4]], p[k[5]], p[k[6]], p[k[7]]));
}

// UnitU: the row's samples are contiguous (StrideU == 1), else StrideU apart.
template <typename T, bool UnitU>
__attribute__((target("avx2"))) void LinearRowAVX2(
  const vtkFisheyeSliceResampler& r, int row, int first, int last, const float* positions)
{
  const LinearRow<T> g(vtkFisheyeSliceResamplerAccess::Raw<T>(r),
    vtkFisheyeSliceResamplerAccess::In(r), vtkFisheyeSliceResamplerAccess::Out(r), row);
  const __m256 zero = _mm256_setzero_ps();
  const __m256 hiU = _mm256_set1_ps(g.HiU);
  const __m256 hiV = _mm256_set1_ps(g.HiV);
  const __m256i lastU = _mm256_set1_epi32(g.LastCellU);
  const __m256i lastV = _mm256_set1_epi32(g.LastCellV);
  const __m256i strideU = _mm256_set1_epi32(static_cast<int>(g.StrideU));
  const __m256i strideV = _mm256_set1_epi32(static_cast<int>(g.StrideV));
  const __m256i seven = _mm256_set1_epi32(7);
  const int windowLast = g.NU - 9; // windows p[0..7] and p[1..8] inside the row
  int col = first;
  for (; col + 8 <= last; col += 8)
  {
    // (x, y) pairs -> x0..x7, y0..y7.
    const __m256 a = _mm256_loadu_ps(positions + 2 * col);
    const __m256 b = _mm256_loadu_ps(positions + 2 * col + 8);
    const __m256 xs = _mm256_shuffle_ps(a, b, _MM_SHUFFLE(2, 0, 2, 0));
    const __m256 ys = _mm256_shuffle_ps(a, b, _MM_SHUFFLE(3, 1, 3, 1));
    __m256 x = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(xs), 0xD8));
    __m256 y = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(ys), 0xD8));
    x = _mm256_and_ps(_mm256_min_ps(x, hiU), _mm256_cmp_ps(x, zero, _CMP_GT_OQ));
    y = _mm256_and_ps(_mm256_min_ps(y, hiV), _mm256_cmp_ps(y, zero, _CMP_GT_OQ));
    const __m256i i0 = _mm256_min_epi32(_mm256_cvttps_epi32(x), lastU);
    const __m256i j0 = _mm256_min_epi32(_mm256_cvttps_epi32(y), lastV);
    const __m256 fx = _mm256_sub_ps(x, _mm256_cvtepi32_ps(i0));
    const __m256 fy = _mm256_sub_ps(y, _mm256_cvtepi32_ps(j0));
    __m256 v00, v10, v01, v11;
    if constexpr (UnitU)
    {
      const __m256i index = _mm256_add_epi32(i0, _mm256_mullo_epi32(j0, strideV));
      // Where the lens barely moves the pixels (most of the slice), the 8 columns read one row
      // pair j0 and cells i0 within 8 of the first's: read windows of the two rows, permute.
      const __m256i rel = _mm256_sub_epi32(i0, _mm256_broadcastd_epi32(_mm256_castsi256_si128(i0)));
      const __m256i sameRow =
        _mm256_cmpeq_epi32(j0, _mm256_broadcastd_epi32(_mm256_castsi256_si128(j0)));
      const __m256i inWindow = _mm256_cmpeq_epi32(_mm256_min_epu32(rel, seven), rel);
      if (_mm256_movemask_epi8(_mm256_and_si256(sameRow, inWindow)) == -1 &&
        _mm256_cvtsi256_si32(i0) <= windowLast)
      {
        const T* p = g.In + _mm256_cvtsi256_si32(index);
        v00 = WindowSamples(p, rel);
        v10 = WindowSamples(p + 1, rel);
        v01 = WindowSamples(p + g.SV, rel);
        v11 = WindowSamples(p + g.SV + 1, rel);
      }
      else
      {
        LoadPairs(g.In, index, v00, v10);
        LoadPairs(g.In + g.SV, index, v01, v11);
      }
    }
    else
    {
      alignas(32) int k[8];
      _mm256_store_si256(reinterpret_cast<__m256i*>(k),
        _mm256_add_epi32(_mm256_mullo_epi32(i0, strideU), _mm256_mullo_epi32(j0, strideV)));
      v00 = LoadSamples(g.In, k, 0);
      v10 = LoadSamples(g.In, k, g.SU);
      v01 = LoadSamples(g.In, k, g.SV);
      v11 = LoadSamples(g.In, k, g.SU + g.SV);
    }
    const __m256 v0 = _mm256_add_ps(v00, _mm256_mul_ps(fx, _mm256_sub_ps(v10, v00)));
    const __m256 v1 = _mm256_add_ps(v01, _mm256_mul_ps(fx, _mm256_sub_ps(v11, v01)));
    StoreSamples(g.Out + col, _mm256_add_ps(v0, _mm256_mul_ps(fy, _mm256_sub_ps(v1, v0))));
  }
  // Clean upper register halves before the scalar tail and the caller's code: GCC 12 emits no
  // vzeroupper here, and legacy-SSE code after it (the tail, the radial profiles' Map() of the
  // next row) then ran about 4 times slower on the machines measured.
  _mm256_zeroupper();
  LinearScalarColumns<T>(g, positions, col, last);
}

#endif

// The vector kernel for this slice pair, or nullptr (then the scalar loop runs).
template <typename T>
vtkFisheyeSliceResampler::RowFunction LinearVectorRowFunction(
  const vtkFisheyeSliceResampler::Slice& s, const vtkFisheyeSliceResampler::Slice& o)
{
#if FISHEYE_RESAMPLER_X86_SIMD
  if constexpr (std::is_same<T, float>::value || (std::is_integral<T>::value && sizeof(T) <= 2))
  {
    const long long last = static_cast<long long>(s.NumberOfU) * s.StrideU +
      static_cast<long long>(s.NumberOfV) * s.StrideV;
    if (o.StrideU == 1 && s.StrideU >= 1 && s.NumberOfU >= 2 && s.StrideV >= 0 &&
      last < (1LL << 31) && vtkFisheyeSimd::GetLevel() >= vtkFisheyeSimd::AVX2)
    {
      return s.StrideU == 1 ? &LinearRowAVX2<T, true> : &LinearRowAVX2<T, false>;
    }
  }
#endif
  (void)s;
  (void)o;
  return nullptr;
}

template <typename T, int Mode>
void TypedRow(
  const vtkFisheyeSliceResampler& r, int row, int first, int last, const float* positions)
{
  vtkFisheyeSliceResamplerRows<RawAccess<T>, Mode>::Run(vtkFisheyeSliceResamplerAccess::Raw<T>(r),
    vtkFisheyeSliceResamplerAccess::In(r), vtkFisheyeSliceResamplerAccess::Out(r), row, first, last,
    positions);
}

// Columns [first, last) of a row copied unchanged (the identity, without resampling: exact for
// every type, NaN and infinity included).
template <typename T>
void CopyColumns(const vtkFisheyeSliceResampler& r, int row, int first, int last)
{
  const RawAccess<T> a = vtkFisheyeSliceResamplerAccess::Raw<T>(r);
  const vtkFisheyeSliceResampler::Slice& s = vtkFisheyeSliceResamplerAccess::In(r);
  const vtkFisheyeSliceResampler::Slice& o = vtkFisheyeSliceResamplerAccess::Out(r);
  const T* in = a.In +
    (vtkFisheyeSliceResamplerAccess::CopyOffset(r) + row * s.StrideV + first * s.StrideU) * a.NC;
  T* out = a.Out + (o.Offset + row * o.StrideV + first * o.StrideU) * a.NC;
  const int n = last - first;
  if (n <= 0)
  {
    return;
  }
  if (s.StrideU == 1 && o.StrideU == 1)
  {
    std::memcpy(out, in, static_cast<size_t>(n) * a.NC * sizeof(T));
    return;
  }
  const vtkIdType si = s.StrideU * a.NC;
  const vtkIdType so = o.StrideU * a.NC;
  for (int k = 0; k < n; ++k, in += si, out += so)
  {
    for (int c = 0; c < a.NC; ++c)
    {
      out[c] = in[c];
    }
  }
}

#if FISHEYE_RESAMPLER_X86_SIMD
//------------------------------------------------------------------------------
// WriteRow() fused for one component along unit u strides: the copied columns' extremes are
// gathered while they are copied (AVX2, four registers of accumulators), the resampled ones' from
// the output just written. Minimum and maximum are those of VTK's range (vtkFisheyeArrayRange:
// a NaN never replaces an extreme; _mm256_min_ps(v, e) = v < e ? v : e), but gathered in another
// order than vtkFisheyeArrayRange's lanes, which for floating types may only change the sign of
// a zero extreme; and the finite extremes equal them unless an extreme is infinite. A floating
// row whose extremes are zero or infinite is therefore added with vtkFisheyeArrayRange's own
// pass (AddTuples()); any other row with the extremes found here (AddExtremes()): the same bits.
using vtkFisheyeMinMax::Higher;
using vtkFisheyeMinMax::Lower;
using vtkFisheyeMinMax::Vector256;

// Extremes of in[0, n) folded into lo and hi; with Copy, in[0, n) copied to out as well.
template <typename T, bool Copy>
__attribute__((target("avx2"))) inline void GatherExtremes(const T* in, T* out, int n, T& lo, T& hi)
{
  using M = Vector256<T>;
  constexpr int width = static_cast<int>(32 / sizeof(T));
  int k = 0;
  if (n >= width)
  {
    typename M::Type lo0 = M::Set1(lo), lo1 = lo0, lo2 = lo0, lo3 = lo0;
    typename M::Type hi0 = M::Set1(hi), hi1 = hi0, hi2 = hi0, hi3 = hi0;
    for (; k + 4 * width <= n; k += 4 * width)
    {
      const typename M::Type v0 = M::Load(in + k);
      const typename M::Type v1 = M::Load(in + k + width);
      const typename M::Type v2 = M::Load(in + k + 2 * width);
      const typename M::Type v3 = M::Load(in + k + 3 * width);
      if (Copy)
      {
        M::Store(out + k, v0);
        M::Store(out + k + width, v1);
        M::Store(out + k + 2 * width, v2);
        M::Store(out + k + 3 * width, v3);
      }
      lo0 = M::Min(v0, lo0);
      lo1 = M::Min(v1, lo1);
      lo2 = M::Min(v2, lo2);
      lo3 = M::Min(v3, lo3);
      hi0 = M::Max(v0, hi0);
      hi1 = M::Max(v1, hi1);
      hi2 = M::Max(v2, hi2);
      hi3 = M::Max(v3, hi3);
    }
    for (; k + width <= n; k += width)
    {
      const typename M::Type v0 = M::Load(in + k);
      if (Copy)
      {
        M::Store(out + k, v0);
      }
      lo0 = M::Min(v0, lo0);
      hi0 = M::Max(v0, hi0);
    }
    lo0 = M::Min(M::Min(lo0, lo1), M::Min(lo2, lo3));
    hi0 = M::Max(M::Max(hi0, hi1), M::Max(hi2, hi3));
    alignas(32) T l[width], h[width];
    M::Store(l, lo0);
    M::Store(h, hi0);
    for (int i = 0; i < width; ++i)
    {
      lo = Lower(lo, l[i]);
      hi = Higher(hi, h[i]);
    }
  }
  if (Copy && k < n)
  {
    std::memcpy(out + k, in + k, static_cast<size_t>(n - k) * sizeof(T)); // bits as they are
  }
  for (; k < n; ++k)
  {
    lo = Lower(lo, in[k]);
    hi = Higher(hi, in[k]);
  }
}

template <typename T>
__attribute__((target("avx2"))) void FusedWriteRow(const vtkFisheyeSliceResampler& r, int row,
  int first, int last, const float* positions, vtkFisheyeArrayRange* range)
{
  const RawAccess<T> a = vtkFisheyeSliceResamplerAccess::Raw<T>(r);
  const vtkFisheyeSliceResampler::Slice& s = vtkFisheyeSliceResamplerAccess::In(r);
  const vtkFisheyeSliceResampler::Slice& o = vtkFisheyeSliceResamplerAccess::Out(r);
  // The output row (of an output piece: its width), copied from the input at the same place.
  const int nu = o.NumberOfU;
  const T* in = a.In + vtkFisheyeSliceResamplerAccess::CopyOffset(r) + row * s.StrideV;
  T* out = a.Out + o.Offset + row * o.StrideV;
  if (!range)
  {
    std::memcpy(out, in, static_cast<size_t>(first) * sizeof(T));
    r.ResampleSpan(row, first, last, positions);
    std::memcpy(out + last, in + last, static_cast<size_t>(nu - last) * sizeof(T));
    return;
  }
  T lo = vtkTypeTraits<T>::Max();
  T hi = vtkTypeTraits<T>::Min();
  GatherExtremes<T, true>(in, out, first, lo, hi);
  r.ResampleSpan(row, first, last, positions);
  GatherExtremes<T, false>(out + first, nullptr, last - first, lo, hi);
  GatherExtremes<T, true>(in + last, out + last, nu - last, lo, hi);
  if (std::numeric_limits<T>::has_infinity &&
    (lo == T(0) || hi == T(0) || std::isinf(lo) || std::isinf(hi)))
  {
    r.AddRowToRange(row, *range);
    return;
  }
  const double extremes[4] = { static_cast<double>(lo), static_cast<double>(hi),
    static_cast<double>(lo), static_cast<double>(hi) };
  range->AddExtremes(nu, extremes);
}
#endif

// The fused WriteRow() for this slice pair, or nullptr (then WriteRow() makes the separate calls).
template <typename T>
vtkFisheyeSliceResampler::WriteFunction FusedWriteFunction(int components,
  const vtkFisheyeSliceResampler::Slice& s, const vtkFisheyeSliceResampler::Slice& o)
{
#if FISHEYE_RESAMPLER_X86_SIMD
  constexpr bool supported = std::is_same<T, float>::value || std::is_same<T, double>::value ||
    (std::is_integral<T>::value && sizeof(T) <= 4);
  if constexpr (supported)
  {
    if (components == 1 && s.StrideU == 1 && o.StrideU == 1 &&
      vtkFisheyeSimd::GetLevel() >= vtkFisheyeSimd::AVX2)
    {
      return &FusedWriteRow<T>;
    }
  }
#endif
  (void)components;
  (void)s;
  (void)o;
  return nullptr;
}

template <typename T>
vtkFisheyeSliceResampler::RowFunction TypedRowFunction(int mode, int components,
  const vtkFisheyeSliceResampler::Slice& s, const vtkFisheyeSliceResampler::Slice& o)
{
  switch (mode)
  {
    case vtkFisheyeSliceResampler::NEAREST:
      return &TypedRow<T, vtkFisheyeSliceResampler::NEAREST>;
    case vtkFisheyeSliceResampler::CUBIC:
      return &TypedRow<T, vtkFisheyeSliceResampler::CUBIC>;
    default:
      if (components != 1)
      {
        return &TypedRow<T, vtkFisheyeSliceResampler::LINEAR>;
      }
      if (vtkFisheyeSliceResampler::RowFunction vector = LinearVectorRowFunction<T>(s, o))
      {
        return vector;
      }
      return &LinearScalarRow<T>;
  }
}
}

//------------------------------------------------------------------------------
bool vtkFisheyeSliceResampler::Prepare(vtkDataArray* input, const Slice& inputSlice,
  int interpolation, vtkDataArray* output, const Slice& outputSlice, const int outputOrigin[2])
{
  const int origin[2] = { outputOrigin ? outputOrigin[0] : 0, outputOrigin ? outputOrigin[1] : 0 };
  const auto lastTuple = [](const Slice& s)
  { return s.Offset + (s.NumberOfU - 1) * s.StrideU + (s.NumberOfV - 1) * s.StrideV; };
  this->Typed = nullptr;
  this->TypedCopy = nullptr;
  this->TypedWrite = nullptr;
  if (!input || !output || inputSlice.NumberOfU <= 0 || inputSlice.NumberOfV <= 0 ||
    origin[0] < 0 || origin[1] < 0 || outputSlice.NumberOfU <= 0 || outputSlice.NumberOfV <= 0 ||
    origin[0] + outputSlice.NumberOfU > inputSlice.NumberOfU ||
    origin[1] + outputSlice.NumberOfV > inputSlice.NumberOfV ||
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
  this->CopyOffset =
    inputSlice.Offset + origin[0] * inputSlice.StrideU + origin[1] * inputSlice.StrideV;
  this->Mode = interpolation;
  this->Components = input->GetNumberOfComponents();
  if (input->HasStandardMemoryLayout() && output->HasStandardMemoryLayout() &&
    input->GetDataType() == output->GetDataType())
  {
    this->InPointer = input->GetVoidPointer(0);
    this->OutPointer = output->GetVoidPointer(0);
    switch (input->GetDataType())
    {
      vtkTemplateMacro(
        this->Typed =
          TypedRowFunction<VTK_TT>(interpolation, this->Components, inputSlice, outputSlice);
        this->TypedCopy = &CopyColumns<VTK_TT>;
        this->TypedWrite = FusedWriteFunction<VTK_TT>(this->Components, inputSlice, outputSlice));
      default:
        break;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceResampler::ResampleRow(int row, const float* positions) const
{
  this->ResampleSpan(row, 0, this->Out.NumberOfU, positions);
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceResampler::ResampleSpan(
  int row, int first, int last, const float* positions) const
{
  if (this->Typed)
  {
    this->Typed(*this, row, first, last, positions);
    return;
  }
  const GenericAccess a = vtkFisheyeSliceResamplerAccess::Generic(*this);
  switch (this->Mode)
  {
    case NEAREST:
      vtkFisheyeSliceResamplerRows<GenericAccess, NEAREST>::Run(
        a, this->In, this->Out, row, first, last, positions);
      break;
    case CUBIC:
      vtkFisheyeSliceResamplerRows<GenericAccess, CUBIC>::Run(
        a, this->In, this->Out, row, first, last, positions);
      break;
    default:
      vtkFisheyeSliceResamplerRows<GenericAccess, LINEAR>::Run(
        a, this->In, this->Out, row, first, last, positions);
      break;
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceResampler::CopySpan(int row, int first, int last) const
{
  if (this->TypedCopy)
  {
    this->TypedCopy(*this, row, first, last);
    return;
  }
  for (int col = first; col < last; ++col)
  {
    this->Output->SetTuple(this->Out.Offset + row * this->Out.StrideV + col * this->Out.StrideU,
      this->CopyOffset + row * this->In.StrideV + col * this->In.StrideU, this->Input);
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceResampler::AddRowToRange(int row, vtkFisheyeArrayRange& range) const
{
  if (!this->Typed)
  {
    range.Invalidate();
    return;
  }
  const vtkIdType first = this->Out.Offset + row * this->Out.StrideV;
  const vtkIdType valueBytes = this->Output->GetDataTypeSize();
  range.AddTuples(
    static_cast<const char*>(this->OutPointer) + first * this->Components * valueBytes,
    this->Out.NumberOfU, this->Out.StrideU * this->Components);
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceResampler::WriteRow(
  int row, int first, int last, const float* positions, vtkFisheyeArrayRange* range) const
{
  last = std::max(first, last);
  if (this->TypedWrite)
  {
    this->TypedWrite(*this, row, first, last, positions, range);
    return;
  }
  this->CopySpan(row, 0, first);
  this->ResampleSpan(row, first, last, positions);
  this->CopySpan(row, last, this->Out.NumberOfU);
  if (range)
  {
    this->AddRowToRange(row, *range);
  }
}
