/**
 * @class   vtkFisheyeSliceResampler
 * @brief   Samples one slice of a point-data array at given continuous positions, row by row.
 *
 * A slice is described by the tuple index of its first sample and the tuple strides along u
 * and v, so a slice can be read in place from a whole volume (and written in place into one)
 * without extracting it first. Positions are continuous slice-local indices
 * (0 .. nu - 1, 0 .. nv - 1), one (i, j) pair per output sample of a row. Positions outside
 * the slice take the nearest edge sample's value (no black seams).
 *
 * Any numeric type and any number of components: arrays with the standard (AOS) memory layout
 * take a typed path (ResampleRow() may then run on several rows at once), other vtkDataArray
 * layouts a generic one through the virtual API (one thread only: see IsThreadSafe()). Integer
 * results are rounded and clamped to the type's range (cubic interpolation can overshoot).
 *
 * The lens' common case, linear interpolation of one float or unsigned short component along a
 * unit u stride, has an AVX2 version chosen by Prepare() at run time (vtkFisheyeSimd) that gives
 * the scalar loop's results bit for bit.
 */

#ifndef vtkFisheyeSliceResampler_h
#define vtkFisheyeSliceResampler_h

#include "FisheyeLensFiltersModule.h" // for export macro
#include "vtkFisheyeLensConstants.h"  // for the interpolation values
#include "vtkType.h"                  // for vtkIdType

class vtkDataArray;
class vtkFisheyeArrayRange;

class FISHEYELENSFILTERS_EXPORT vtkFisheyeSliceResampler
{
public:
  enum Interpolation
  {
    NEAREST = vtkFisheyeLensConstants::INTERPOLATION_NEAREST,
    LINEAR = vtkFisheyeLensConstants::INTERPOLATION_LINEAR,
    CUBIC = vtkFisheyeLensConstants::INTERPOLATION_CUBIC
  };

  /**
   * A slice of an array: first tuple and tuple strides along u and v, and its size.
   */
  struct Slice
  {
    vtkIdType Offset = 0;
    vtkIdType StrideU = 1;
    vtkIdType StrideV = 1;
    int NumberOfU = 0;
    int NumberOfV = 0;
  };

  /**
   * Set up sampling `inputSlice` of `input` into `outputSlice` of `output` (same number of
   * components). Positions are indices of the input slice; rows and columns of ResampleSpan()
   * and CopySpan() are the output slice's. `outputOrigin` (u, v) is where the output slice's
   * first sample lies in the input slice (default (0, 0)): CopySpan() copies from there. The
   * output slice may be smaller than the input slice (an output piece of a larger input) but
   * must lie inside it. Returns false when the arrays or slices do not match.
   */
  bool Prepare(vtkDataArray* input, const Slice& inputSlice, int interpolation,
    vtkDataArray* output, const Slice& outputSlice, const int outputOrigin[2] = nullptr);

  /**
   * Fill output row `row` from the row's positions (2 floats per sample, u fastest).
   */
  void ResampleRow(int row, const float* positions) const;

  /**
   * Fill the samples [first, last) of output row `row` from the positions of those columns
   * (positions[2 * col], positions[2 * col + 1]); the same values as ResampleRow() gives them.
   */
  void ResampleSpan(int row, int first, int last, const float* positions) const;

  /**
   * Copy the samples [first, last) of output row `row` unchanged from the input (at the same
   * position, shifted by the output origin): what the identity shows, bit for bit for every
   * type (no interpolation, no conversion).
   */
  void CopySpan(int row, int first, int last) const;

  /**
   * Add output row `row`'s values (as ResampleRow() wrote them) to `range` (initialised for the
   * output's type and components); for arrays without the standard memory layout `range` is
   * marked invalid instead.
   */
  void AddRowToRange(int row, vtkFisheyeArrayRange& range) const;

  /**
   * Write output row `row` as a lens with the row span [first, last) has it: those samples
   * resampled from their positions (ResampleSpan()), the others copied (CopySpan()), and, when
   * `range` is given, the row's values added to it (AddRowToRange()): the same output and the
   * same range as those calls, bit for bit. For one component along unit u strides (AVX2) the
   * copies gather the row's extremes while they copy, instead of a second pass over the row.
   */
  void WriteRow(int row, int first, int last, const float* positions,
    vtkFisheyeArrayRange* range) const;

  /**
   * Whether ResampleRow() may run on different rows concurrently (typed AOS path).
   */
  bool IsThreadSafe() const { return this->Typed != nullptr; }

  using RowFunction = void (*)(const vtkFisheyeSliceResampler&, int, int, int, const float*);
  using CopyFunction = void (*)(const vtkFisheyeSliceResampler&, int, int, int);
  using WriteFunction = void (*)(
    const vtkFisheyeSliceResampler&, int, int, int, const float*, vtkFisheyeArrayRange*);

private:
  vtkDataArray* Input = nullptr;
  vtkDataArray* Output = nullptr;
  Slice In;
  Slice Out;
  vtkIdType CopyOffset = 0; // input tuple of the output slice's first sample
  int Mode = LINEAR;
  int Components = 1;
  const void* InPointer = nullptr;
  void* OutPointer = nullptr;
  RowFunction Typed = nullptr;
  CopyFunction TypedCopy = nullptr;
  WriteFunction TypedWrite = nullptr; // WriteRow() fused, or null (then the separate calls)

  friend struct vtkFisheyeSliceResamplerAccess;
};

#endif
