/**
 * @class   pqFisheyeLensReadout
 * @brief   The Lens group's "Under the cursor" read-out: what the pixel under the mouse shows.
 *
 * Watches a view's interactor (mouse moves, also during drags that the lens widget takes, and
 * leaving the view), asks its owner where the cursor is on the lens' output slice (the output
 * point nearest to it, or none) and shows for that point the filter's probe
 * (vtkSMFisheyeSliceFilterProxy::Probe(): the true source position, the nearest input voxel,
 * the input's value there and the local magnification, areal and linear) in four labels. Off
 * the slice, outside the view or without an interactor the labels show "—".
 *
 * The probe goes to the server as an information request gathered from every rank (the value
 * from the rank whose piece holds the voxel): no property, so no undo step, trace line, state
 * entry or pending Apply, in builtin, client-server and MPI server sessions alike. Probes are
 * throttled: one at once, then at most one per Interval() ms, the last position always.
 * refresh() probes the last position again (the panel calls it after every update of the
 * filter: a lens change changes what the pixel shows).
 */

#ifndef pqFisheyeLensReadout_h
#define pqFisheyeLensReadout_h

#include "vtkWeakPointer.h" // for Interactor

#include <QObject>
#include <QPointer>

#include <array>
#include <functional>
#include <vector>

class QLabel;
class QTimer;
class vtkObject;
class vtkRenderWindowInteractor;
class vtkSMFisheyeSliceFilterProxy;
class vtkSMProxy;

class pqFisheyeLensReadout : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  /**
   * Where the cursor (display position) is on the output slice: the output point (world) nearest
   * to it, false when it is not on the slice or the lens is not shown.
   */
  using CursorToOutputPoint = std::function<bool(const int display[2], double point[3])>;

  /**
   * The read-out of `filter` (a FisheyeSliceFilter proxy) in the four labels (source, voxel,
   * value, magnification), with `cursorToOutputPoint` from the owner.
   */
  pqFisheyeLensReadout(vtkSMProxy* filter, const std::array<QLabel*, 4>& labels,
    CursorToOutputPoint cursorToOutputPoint, QObject* parent = nullptr);
  ~pqFisheyeLensReadout() override;

  /**
   * Shortest time between two probes, in ms (50: 20 Hz).
   */
  static int Interval() { return 50; }

  /**
   * Follow this interactor's cursor (nullptr: none, the read-out shows "—").
   */
  void setInteractor(vtkRenderWindowInteractor* interactor);

public Q_SLOTS:
  /**
   * Probe the last cursor position on the slice again and show the result (or "—").
   */
  void refresh();

private:
  Q_DISABLE_COPY(pqFisheyeLensReadout)

  // A mouse move or a leave of the view: remember where the cursor is on the slice, if it is.
  void onMouseEvent(vtkObject* caller, unsigned long event, void* callData);
  // Show a probe result (9 values, vtkFisheyeSliceFilter::GetProbeResult) or "—" (nullptr).
  void show(const double* result);

  vtkWeakPointer<vtkSMFisheyeSliceFilterProxy> Filter;
  std::array<QPointer<QLabel>, 4> Labels;
  CursorToOutputPoint CursorToPoint;
  vtkWeakPointer<vtkRenderWindowInteractor> Interactor;
  std::vector<unsigned long> Observers;
  QTimer* Throttle = nullptr;
  // The cursor's output point on the slice (valid when CursorOnSlice), and a probe of it that
  // waits for the throttle.
  bool CursorOnSlice = false;
  bool Pending = false;
  double CursorPoint[3] = { 0.0, 0.0, 0.0 };
};

#endif
