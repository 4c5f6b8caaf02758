/**
 * @class   vtkSMFisheyeSliceFilterProxy
 * @brief   FisheyeSliceFilter's proxy: a new SliceOrientation brings that orientation's lens.
 *
 * The server-manager class of the FisheyeSliceFilter proxy (the XML element
 * FisheyeSliceFilterProxy in FisheyeLens.xml). SliceIndex, Center, Radius and InnerRadius get
 * their defaults from the input for one slice orientation (their domains, when the proxy is
 * initialized). When UpdateVTKObjects() pushes a SliceOrientation other than the one the lens
 * values belong to (see GetLensOrientation()), each of the four that still has the previous
 * orientation's default is given the new orientation's default in the same push (and so never
 * reaches the filter with the wrong orientation, e.g. as a clamped SliceIndex); a value the
 * script or the user set is kept. Then the pipeline information is updated, so that the
 * information properties and domains are those of the new orientation.
 *
 * The rule, per property, with the defaults vtkFisheyeSliceFilter::GetLensDefaults() gives for
 * the input (read on the server by vtkPVFisheyeLensDefaultsInformation):
 * - SliceIndex has the previous default if it equals the previous orientation's middle slice,
 *   as GetLensDefaults() or the IntRangeDomain ((first + last) / 2) give it;
 * - Center, if its two components in the previous slice plane equal the previous default's (the
 *   component along the normal is ignored by the filter, so it does not count);
 * - Radius and InnerRadius, if they equal the previous orientation's defaults;
 * (floating-point values within 1e-9 relative to the previous default Radius). A value that
 * happens to equal the previous default counts as a default.
 *
 * Nothing is changed when the values come with their orientation or were never derived:
 * - the first push (a new proxy, a proxy created from a state file: the values as given);
 * - values loaded from a state (LoadXMLState, LoadState: .pvsm, undo / redo, collaboration)
 *   belong to the orientation loaded with them;
 * - while the session proxy manager loads an XML state;
 * - before the lens was initialized from the input (no UpdatePipelineInformation() with an input
 *   and no state loaded yet: paraview.simple's keyword arguments are set then, and the domains
 *   give the defaults afterwards in vtkSMParaViewPipelineController::PostInitializeProxy);
 * - a filter without input.
 * The Properties panel (pqFisheyeLensPropertyWidget) already sets the new orientation's
 * defaults before Apply; they differ from the previous ones, so Apply pushes them as they are.
 *
 * The ProbeResult information property is gathered from every rank of the data server
 * (vtkPVFisheyeProbeInformation at ProbePoint), not only read on the root as ParaView reads
 * information properties: on a distributed server the input value under the probe lives on
 * the rank whose piece holds it (with one data-server process the root's answer is the whole
 * answer, and only that is read).
 */

#ifndef vtkSMFisheyeSliceFilterProxy_h
#define vtkSMFisheyeSliceFilterProxy_h

#include "FisheyeLensRemotingModule.h" // for export macro
#include "vtkSMSourceProxy.h"

class vtkPVFisheyeLensDefaultsInformation;

class FISHEYELENSREMOTING_EXPORT vtkSMFisheyeSliceFilterProxy : public vtkSMSourceProxy
{
public:
  static vtkSMFisheyeSliceFilterProxy* New();
  vtkTypeMacro(vtkSMFisheyeSliceFilterProxy, vtkSMSourceProxy);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Gives the lens properties the new orientation's defaults (see the class description)
   * before pushing a changed SliceOrientation, then pushes the modified properties.
   */
  void UpdateVTKObjects() override;

  /**
   * Also marks the lens as initialized from the input once the filter has one. In symmetric
   * MPI mode (`pvbatch --symmetric`), where ParaView disables domain defaults
   * (vtkSMProperty::ResetToDomainDefaults), it gives SliceIndex, Center, Radius and InnerRadius
   * the values their domains would give (the input-derived information properties), unless the
   * script set them: the same defaults as in pvpython.
   */
  void UpdatePipelineInformation() override;

  ///@{
  /**
   * Loaded values belong to the loaded orientation.
   */
  int LoadXMLState(vtkPVXMLElement* element, vtkSMProxyLocator* locator) override;
  void LoadState(const vtkSMMessage* msg, vtkSMProxyLocator* locator) override;
  ///@}

  /**
   * The slice orientation the lens values (SliceIndex, Center, Radius, InnerRadius) belong to:
   * the last one pushed or loaded from a state; -1 before the proxy's first UpdateVTKObjects().
   */
  vtkGetMacro(LensOrientation, int);

  /**
   * Whether the lens values have been derived from the input (pipeline information updated
   * with an input) or loaded from a state.
   */
  vtkGetMacro(LensInitialized, bool);

  /**
   * What the lens of the filter's last update shows at a world point (see
   * vtkFisheyeSliceFilter::GetProbeResult(); 9 values), gathered from every rank of the data
   * server, without a property, an undo step or a re-execution. False, with result[0] = 0 and
   * the rest NaN, when the point is on no slice or the filter has not run.
   */
  bool Probe(const double point[3], double result[9]);

protected:
  vtkSMFisheyeSliceFilterProxy();
  ~vtkSMFisheyeSliceFilterProxy() override;

  // The current (unpushed) SliceOrientation value, -1 if there is none.
  int GetSliceOrientationValue();
  // Whether the filter's VTK object has an input connection (Input pushed, not empty).
  bool HasInput();
  // Gives the lens properties still at the `from` orientation's defaults those of `to`.
  // False when nothing could be decided (no input).
  bool FollowOrientation(int from, int to);
  void OnPropertyPushed(vtkObject* caller, unsigned long event, void* name);
  // vtkSMProxy pulls the information properties and loads them with LoadState().
  void UpdatePropertyInformationInternal(vtkSMProperty* prop = nullptr) override;
  // Records when the XML defaults were set (properties modified later were set by the caller).
  int ReadXMLAttributes(vtkSMSessionProxyManager* pm, vtkPVXMLElement* element) override;
  // Symmetric MPI mode: the domain defaults ParaView does not apply there.
  void ApplyInputDefaults();

  vtkTimeStamp DefaultsTime;

  int LensOrientation = -1;
  bool LensInitialized = false;
  bool InFollowOrientation = false;
  bool InPropertyInformationUpdate = false;
  unsigned long PushObserverTag = 0;

private:
  vtkSMFisheyeSliceFilterProxy(const vtkSMFisheyeSliceFilterProxy&) = delete;
  void operator=(const vtkSMFisheyeSliceFilterProxy&) = delete;
};

#endif
