/**
 * @class   vtkFisheyeArrayRange
 * @brief   Value ranges of a data array gathered while it is written, stored as VTK's range caches.
 *
 * After every update ParaView asks each output array for its range and finite range per
 * component and of the L2 norm (vtkPVArrayInformation: vtkDataArray::GetRange() and
 * GetFiniteRange() for components -1 .. n - 1); without cached values each is a full
 * single-threaded pass over the array, and the texture of a Slice representation asks again.
 * The lens writes its output row by row: vtkFisheyeArrayRange accumulates each row while it is
 * still in the cache (AddTuples(); one accumulator per thread, Merge()), or a whole array in
 * parallel (Compute()), and Store() puts the result where vtkDataArray looks for it.
 *
 * The values are exactly those of VTK 9.2's vtkDataArray::ComputeRange() and
 * ComputeFiniteRange(): per component the minimum and maximum ignoring NaN (the finite range
 * ignores infinities too), in the array's value type, and a component with no such value keeps
 * vtkTypeTraits<T>::Max() and Min(); for the L2 norm the extremes of a tuple's squared sum in
 * double ignoring NaN (and, finite, infinite sums), square-rooted (no such tuple: the square
 * roots of vtkTypeTraits<double>::Max() and Min()). Only the zeros' signs may differ from a
 * sequential pass (-0 == +0). VTK caches nothing for an empty array, nor does Store().
 *
 * Cache validity in VTK 9.2: a present key is trusted until the array's Modified() removes it
 * (vtkAbstractArray::Modified() drops PER_COMPONENT and PER_FINITE_COMPONENT,
 * vtkDataArray::Modified() the L2 norm keys). Store() must therefore come after the array's
 * last write and its last Modified(), and only on an array whose values the caller owns: never
 * on an array the filter passes through from its input.
 */

#ifndef vtkFisheyeArrayRange_h
#define vtkFisheyeArrayRange_h

#include "FisheyeLensFiltersModule.h" // for export macro
#include "vtkType.h"                  // for vtkIdType

#include <vector> // for std::vector

class vtkDataArray;

class FISHEYELENSFILTERS_EXPORT vtkFisheyeArrayRange
{
public:
  /**
   * Start empty for values of a VTK data type (VTK_FLOAT, VTK_UNSIGNED_SHORT, ...) with this
   * many components. Types outside vtkTemplateMacro's leave the accumulator invalid.
   */
  void Initialize(int dataType, int components);

  /**
   * Whether the ranges describe every value added (false after Invalidate() or for an
   * unsupported type); Store() stores nothing when false.
   */
  bool IsValid() const { return this->Valid; }

  /**
   * Mark the ranges incomplete (some values could not be added).
   */
  void Invalidate() { this->Valid = false; }

  /**
   * Add `count` tuples of the data type given to Initialize(): the first at `values`, each next
   * `stride` values (not bytes) after the previous one.
   */
  void AddTuples(const void* values, vtkIdType count, vtkIdType stride);

  /**
   * Add `count` values of a one-component accumulator whose extremes the caller found itself:
   * extremes = (minimum, maximum, finite minimum, finite maximum) of the values in the data
   * type, converted to double, exactly as AddTuples() would find them (a NaN never an extreme,
   * the finite ones without infinities; no such value: the type's Max() and Min()). For a
   * writer that gathers the extremes while it writes the values (vtkFisheyeSliceResampler).
   * More than one component makes the accumulator invalid.
   */
  void AddExtremes(vtkIdType count, const double extremes[4]);

  /**
   * Add another accumulator's values (same type and components; else this becomes invalid).
   */
  void Merge(const vtkFisheyeArrayRange& other);

  ///@{
  /**
   * The ranges so far: component c >= 0, or the L2 norm for c = -1 (component 0 for one
   * component, as vtkDataArray::GetRange()).
   */
  void GetRange(int component, double range[2]) const;
  void GetFiniteRange(int component, double range[2]) const;
  ///@}

  /**
   * Store the ranges as `array`'s range caches (PER_COMPONENT and PER_FINITE_COMPONENT with
   * COMPONENT_RANGE; with several components also L2_NORM_RANGE and L2_NORM_FINITE_RANGE).
   * Does nothing when invalid, when no tuple was added or when the array's type or components
   * differ.
   */
  void Store(vtkDataArray* array) const;

  /**
   * The ranges of all values of an array with the standard memory layout, on `threads` threads
   * (0 = all; vtkFisheyeParallel); invalid for other layouts.
   */
  static vtkFisheyeArrayRange Compute(vtkDataArray* array, int threads);

private:
  // GetRange / GetFiniteRange of one kind: a component's range, or the L2 norm's for -1.
  void Select(
    const std::vector<double>& ranges, const double norm2[2], int component, double range[2]) const;

  int DataType = -1;
  int Components = 0;
  bool Valid = false;
  // Per component (min, max) of all values and of the finite ones, in double (the exact
  // conversions of the type's extremes).
  std::vector<double> Ranges;
  std::vector<double> FiniteRanges;
  // Extremes of the squared norm (before the square root), of all tuples and of the finite ones.
  double Norm2[2] = { 0.0, 0.0 };
  double FiniteNorm2[2] = { 0.0, 0.0 };
  vtkIdType Tuples = 0; // tuples added

  template <typename T>
  friend struct vtkFisheyeArrayRangeAdd;
};

#endif
