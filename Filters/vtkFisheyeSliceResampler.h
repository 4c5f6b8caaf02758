/**
 * @class   vtkFisheyeSliceResampler
 * @brief   Samples one slice of a point-data array at given continuous positions.
 *
 * The slice is described by the tuple index of its first sample and the tuple strides along u
 * and v, so a slice can be read in place from a whole volume without extracting it first.
 * Positions are continuous slice-local indices (0 .. nu - 1, 0 .. nv - 1), one (i, j) pair per
 * output sample, row by row (u fastest). Positions outside the slice take the nearest edge
 * sample's value (no black seams).
 *
 * Any numeric type and any number of components; arrays with the standard (AOS) memory layout
 * take a typed fast path, other vtkDataArray layouts a generic one. Integer results are rounded
 * and clamped to the type's range (cubic interpolation can overshoot).
 */

#ifndef vtkFisheyeSliceResampler_h
#define vtkFisheyeSliceResampler_h

#include "FisheyeLensFiltersModule.h" // for export macro
#include "vtkType.h"                  // for vtkIdType

class vtkDataArray;

class FISHEYELENSFILTERS_EXPORT vtkFisheyeSliceResampler
{
public:
  enum Interpolation
  {
    NEAREST = 0,
    LINEAR = 1,
    CUBIC = 2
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
   * Fill `outputSlice` of `output` (same number of components as `input`, same slice size) with
   * `inputSlice` of `input` sampled at `positions` (2 floats per output sample, row by row, u
   * fastest), on up to `threads` threads (0 = all). Returns false when the arrays or slices do
   * not match.
   */
  static bool Resample(vtkDataArray* input, const Slice& inputSlice, const float* positions,
    int interpolation, vtkDataArray* output, const Slice& outputSlice, int threads = 0);
};

#endif
