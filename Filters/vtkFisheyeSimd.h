/**
 * @class   vtkFisheyeSimd
 * @brief   Which vector instruction set the lens' row kernels use: run-time dispatch and a switch.
 *
 * The row kernels of vtkFisheyeSliceResampler and vtkFisheyeDisplacementGrid have hand-vectorised
 * AVX2 versions next to their plain x86-64 (scalar) versions (AVX-512 versions were measured and
 * were no faster: the resampler is bound by its sample loads, not by arithmetic). The vector
 * versions do the same single-precision operations in the same order (their files are compiled with
 * -ffp-contract=off, so no fused multiply-add on either side), so they give the scalar versions'
 * results bit for bit; the tests check it (TestFisheyeSimd).
 *
 * GetLevel() is the best level the processor supports, capped by SetMaximumLevel() or, on first
 * use, by the environment variable FISHEYE_LENS_SIMD = scalar | avx2 (for example
 * FISHEYE_LENS_SIMD=scalar runs the plain versions only). The level is read when a kernel is
 * chosen (vtkFisheyeSliceResampler::Prepare(), vtkFisheyeDisplacementGrid::Build()).
 */

#ifndef vtkFisheyeSimd_h
#define vtkFisheyeSimd_h

#include "FisheyeLensFiltersModule.h" // for export macro

class FISHEYELENSFILTERS_EXPORT vtkFisheyeSimd
{
public:
  enum Level
  {
    SCALAR = 0,
    AVX2 = 1
  };

  /** The level the kernels use: min(GetSupportedLevel(), GetMaximumLevel()). */
  static int GetLevel();

  /** The best level this processor (and this build's compiler) supports. */
  static int GetSupportedLevel();

  /** Cap the level (SCALAR forces the plain versions, AVX2 = no cap). */
  static void SetMaximumLevel(int level);
  static int GetMaximumLevel();

  /** "scalar" or "avx2". */
  static const char* GetLevelName(int level);
};

#endif
