/**
 * @class   vtkPVFisheyeProbeInformation
 * @brief   A FisheyeSliceFilter's probe (what the lens shows at a point), from every rank.
 *
 * Gathered from a vtkFisheyeSliceFilter on the data server for one world point (the
 * information's parameter, sent to every rank with the request): each rank runs
 * vtkFisheyeSliceFilter::Probe() on the lens of its last update. The source position, nearest
 * voxel and magnification are the same on every rank (the lens lives in the whole slice's
 * frame); the input's value there is known only to the ranks whose input piece holds the voxel.
 * Ranks are merged by status: a rank with the value wins over one that knows only the position,
 * which wins over one that has no lens (a rank with an empty piece). The result is the serial
 * one on any number of ranks, without the filter re-executing.
 *
 * In symmetric MPI mode (`pvbatch --symmetric`) ParaView gathers on each rank alone; every rank
 * runs the script and asks, so the ranks merge their results among themselves there
 * (an all-gather over ParaView's global controller) and every rank reads the same answer.
 *
 * vtkSMFisheyeSliceFilterProxy gathers it for the ProbeResult information property and for the
 * Properties panel's read-out.
 */

#ifndef vtkPVFisheyeProbeInformation_h
#define vtkPVFisheyeProbeInformation_h

#include "FisheyeLensRemotingModule.h" // for export macro
#include "vtkPVInformation.h"

class FISHEYELENSREMOTING_EXPORT vtkPVFisheyeProbeInformation : public vtkPVInformation
{
public:
  static vtkPVFisheyeProbeInformation* New();
  vtkTypeMacro(vtkPVFisheyeProbeInformation, vtkPVInformation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The world point to probe (the parameter sent to every rank). Default (0, 0, 0).
   */
  vtkSetVector3Macro(Point, double);
  vtkGetVector3Macro(Point, double);
  ///@}

  /**
   * Probes a vtkFisheyeSliceFilter at Point (status off-slice for another object).
   */
  void CopyFromObject(vtkObject* object) override;

  /**
   * Keeps the better of the two (see the class description).
   */
  void AddInformation(vtkPVInformation* other) override;

  ///@{
  /**
   * Serialization (client-server) of the result, and of the parameter.
   */
  void CopyToStream(vtkClientServerStream* css) override;
  void CopyFromStream(const vtkClientServerStream* css) override;
  void CopyParametersToStream(vtkMultiProcessStream& stream) override;
  void CopyParametersFromStream(vtkMultiProcessStream& stream) override;
  ///@}

  /**
   * vtkFisheyeSliceFilter::ProbeStatus of the merged result.
   */
  vtkGetMacro(Status, int);

  /**
   * The merged result, laid out as vtkFisheyeSliceFilter::GetProbeResult()'s 9 values.
   */
  const double* GetResult() const { return this->Result; }

  static constexpr int ResultSize = 9; // vtkFisheyeSliceFilter::ProbeResultSize

protected:
  vtkPVFisheyeProbeInformation();
  ~vtkPVFisheyeProbeInformation() override;

  // Status and result back to "off the slice".
  void Clear();
  // Takes the other result when its status ranks higher.
  void Merge(int status, const double result[ResultSize]);

  double Point[3] = { 0.0, 0.0, 0.0 };
  int Status = 0;
  double Result[ResultSize];

private:
  vtkPVFisheyeProbeInformation(const vtkPVFisheyeProbeInformation&) = delete;
  void operator=(const vtkPVFisheyeProbeInformation&) = delete;
};

#endif
