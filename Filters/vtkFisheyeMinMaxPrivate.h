/**
 * @file    vtkFisheyeMinMaxPrivate.h
 * @brief   Minimum and maximum as VTK's ranges compare (scalar and AVX2), for the range kernels.
 *
 * One place for the comparisons vtkFisheyeArrayRange and vtkFisheyeSliceResampler's fused
 * copy-and-range rows gather extremes with. VTK's order (vtkMathUtilities::UpdateRange,
 * vtkDataArrayPrivate's detail::min / max): a NaN value never replaces an extreme, and of equal
 * values (zeros of either sign) the extreme stays. The AVX2 minimum and maximum take the operands
 * in the same order (_mm256_min_ps(value, extreme) = value < extreme ? value : extreme), so lanes
 * folded with Lower() / Higher() give the scalar result.
 */

#ifndef vtkFisheyeMinMaxPrivate_h
#define vtkFisheyeMinMaxPrivate_h

#if defined(__GNUC__) && defined(__x86_64__)
#define FISHEYE_MINMAX_X86_SIMD 1
#include <immintrin.h>
#else
#define FISHEYE_MINMAX_X86_SIMD 0
#endif

namespace vtkFisheyeMinMax
{
/** The smaller of an extreme and a value; a NaN value never replaces the extreme. */
template <typename T>
inline T Lower(T extreme, T value)
{
  return value < extreme ? value : extreme;
}

/** The larger of an extreme and a value; a NaN value never replaces the extreme. */
template <typename T>
inline T Higher(T extreme, T value)
{
  return value > extreme ? value : extreme;
}

#if FISHEYE_MINMAX_X86_SIMD
/**
 * A 256-bit register of T (float, double, and the integer types AVX2 has minimum and maximum
 * instructions for): Set1, unaligned Load / Store, Min(value, extreme), Max(value, extreme).
 */
template <typename T>
struct Vector256;

template <>
struct Vector256<float>
{
  using Type = __m256;
  __attribute__((target("avx2"))) static Type Set1(float v) { return _mm256_set1_ps(v); }
  __attribute__((target("avx2"))) static Type Load(const float* p) { return _mm256_loadu_ps(p); }
  __attribute__((target("avx2"))) static void Store(float* p, Type v) { _mm256_storeu_ps(p, v); }
  __attribute__((target("avx2"))) static Type Min(Type v, Type e) { return _mm256_min_ps(v, e); }
  __attribute__((target("avx2"))) static Type Max(Type v, Type e) { return _mm256_max_ps(v, e); }
};

template <>
struct Vector256<double>
{
  using Type = __m256d;
  __attribute__((target("avx2"))) static Type Set1(double v) { return _mm256_set1_pd(v); }
  __attribute__((target("avx2"))) static Type Load(const double* p) { return _mm256_loadu_pd(p); }
  __attribute__((target("avx2"))) static void Store(double* p, Type v) { _mm256_storeu_pd(p, v); }
  __attribute__((target("avx2"))) static Type Min(Type v, Type e) { return _mm256_min_pd(v, e); }
  __attribute__((target("avx2"))) static Type Max(Type v, Type e) { return _mm256_max_pd(v, e); }
};

#define FISHEYE_VECTOR256_INT(T, set1, suffix)                                                     \
  template <>                                                                                      \
  struct Vector256<T>                                                                              \
  {                                                                                                \
    using Type = __m256i;                                                                          \
    __attribute__((target("avx2"))) static Type Set1(T v) { return set1(v); }                      \
    __attribute__((target("avx2"))) static Type Load(const T* p)                                   \
    {                                                                                              \
      return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));                              \
    }                                                                                              \
    __attribute__((target("avx2"))) static void Store(T* p, Type v)                                \
    {                                                                                              \
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), v);                                       \
    }                                                                                              \
    __attribute__((target("avx2"))) static Type Min(Type v, Type e)                                \
    {                                                                                              \
      return _mm256_min_##suffix(v, e);                                                            \
    }                                                                                              \
    __attribute__((target("avx2"))) static Type Max(Type v, Type e)                                \
    {                                                                                              \
      return _mm256_max_##suffix(v, e);                                                            \
    }                                                                                              \
  }
FISHEYE_VECTOR256_INT(signed char, _mm256_set1_epi8, epi8);
FISHEYE_VECTOR256_INT(char, _mm256_set1_epi8, epi8); // VTK_CHAR: signed on x86-64
FISHEYE_VECTOR256_INT(unsigned char, _mm256_set1_epi8, epu8);
FISHEYE_VECTOR256_INT(short, _mm256_set1_epi16, epi16);
FISHEYE_VECTOR256_INT(unsigned short, _mm256_set1_epi16, epu16);
FISHEYE_VECTOR256_INT(int, _mm256_set1_epi32, epi32);
FISHEYE_VECTOR256_INT(unsigned int, _mm256_set1_epi32, epu32);
#undef FISHEYE_VECTOR256_INT
#endif
}

#endif
