/**
 * @class   vtkPVFisheyeLensDefaultsInformation
 * @brief   The lens defaults of every slice orientation for a FisheyeSliceFilter's input.
 *
 * Gathered from a vtkFisheyeSliceFilter (the VTK object of a FisheyeSliceFilter proxy) where
 * it lives, on the data server: the input's pipeline information (whole extent, origin,
 * spacing; its producer's UpdateInformation() only, the filter itself does not execute) and,
 * for each slice orientation (XY, YZ, XZ), what vtkFisheyeSliceFilter::GetLensDefaults() gives
 * for it, with the slice index range along that orientation's normal.
 * vtkSMFisheyeSliceFilterProxy asks for it before it pushes a new SliceOrientation, so that
 * the new orientation's lens goes to the server together with the orientation (no clamped
 * SliceIndex on the way).
 *
 * The input's geometry is the same on every rank of a distributed server (whole extent), so
 * ranks are merged by keeping the first rank that has an input.
 */

#ifndef vtkPVFisheyeLensDefaultsInformation_h
#define vtkPVFisheyeLensDefaultsInformation_h

#include "FisheyeLensRemotingModule.h" // for export macro
#include "vtkPVInformation.h"

class FISHEYELENSREMOTING_EXPORT vtkPVFisheyeLensDefaultsInformation : public vtkPVInformation
{
public:
  static vtkPVFisheyeLensDefaultsInformation* New();
  vtkTypeMacro(vtkPVFisheyeLensDefaultsInformation, vtkPVInformation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Reads the input's geometry of a vtkFisheyeSliceFilter (nothing for another object or a
   * filter without input).
   */
  void CopyFromObject(vtkObject* object) override;

  /**
   * Keeps the first information that has an input.
   */
  void AddInformation(vtkPVInformation* other) override;

  ///@{
  /**
   * Serialization (client-server).
   */
  void CopyToStream(vtkClientServerStream* css) override;
  void CopyFromStream(const vtkClientServerStream* css) override;
  ///@}

  /**
   * Whether the filter had an input with a non-empty whole extent.
   */
  vtkGetMacro(HasInput, bool);

  /**
   * Whether the input has defaults for this orientation (vtkFisheyeSliceFilter::SLICE_XY,
   * SLICE_YZ, SLICE_XZ), and then what they are. False for an orientation out of range.
   */
  bool GetDefaults(
    int orientation, int& sliceIndex, double center[3], double& radius, double& innerRadius) const;

  /**
   * First and last slice index along the orientation's normal (false as GetDefaults()).
   */
  bool GetSliceIndexRange(int orientation, int range[2]) const;

protected:
  vtkPVFisheyeLensDefaultsInformation();
  ~vtkPVFisheyeLensDefaultsInformation() override;

  struct OrientationDefaults
  {
    bool Valid = false;
    int SliceIndexRange[2] = { 0, -1 };
    int SliceIndex = 0;
    double Center[3] = { 0.0, 0.0, 0.0 };
    double Radius = 0.0;
    double InnerRadius = 0.0;
  };

  bool HasInput = false;
  OrientationDefaults Defaults[3];

private:
  vtkPVFisheyeLensDefaultsInformation(const vtkPVFisheyeLensDefaultsInformation&) = delete;
  void operator=(const vtkPVFisheyeLensDefaultsInformation&) = delete;
};

#endif
