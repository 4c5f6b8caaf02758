/**
 * @class   pqFisheyeLensPropertyWidget
 * @brief   Properties-panel widget of FisheyeSliceFilter's "Lens" group, with the lens widget in
 *          the render view.
 *
 * Created for `<PropertyGroup label="Lens" panel_widget="InteractiveFisheyeLens">`. The group's
 * functions Center, Radius, InnerRadius, LensEnabled, Profile and Magnification are linked to the
 * widget proxy (FisheyeLensWidgetRepresentation) of the same names, Input is the data source.
 * The panel shows a Profile combo box, numeric fields for Center, Radius, Inner Radius and
 * Magnification, a "Show lens" check box (the widget's visibility), a "Re-centre on slice"
 * button and the read-out under the cursor. Magnification is enabled for the radial profiles
 * only (Thesis TPS ignores it), Inner Radius for all but Sarkar-Brown (which does not use it);
 * choosing Linear or Gaussian moves an Inner Radius outside [1, R - 1] px into it, in the same
 * undo step (their flat top must lie inside the lens).
 *
 * Read-out under the cursor (pqFisheyeLensReadout): while the lens widget is shown and the
 * mouse pointer is over the lens' slice in the view, the "Under the cursor" box shows where the
 * pixel under the pointer really comes from: the true source position, the nearest input
 * voxel, the input's value there and the local magnification. The panel tells it which output
 * point is under the pointer (the one nearest to the pointer's world position on the slice
 * plane, from the lens representation) and to probe again after every update of the filter.
 *
 * The widget follows the filter's slice: its SliceOrientation is the filter's, its
 * SlicePosition origin[n] + SliceIndex * spacing[n] along the slice normal n, and its image
 * bounds and spacing are the input's; they are updated whenever SliceOrientation or SliceIndex
 * change (also before Apply) and whenever the filter's data updates.
 *
 * In an Orthographic Slice View the widget is in the pane of the slice's orientation
 * (vtkFisheyeLens3DWidgetRepresentation) and the lens slice and the view's slice position go
 * together: a SliceIndex change moves the view's slice position along the normal to it, and a
 * slice position the user picks in the view (wheel, double click) moves SliceIndex to the
 * nearest slice, as an unapplied change of the panel (applied at once with auto-apply).
 *
 * Editing Slice Orientation in the panel gives SliceIndex, Center, Radius and InnerRadius the new
 * orientation's defaults (pending Apply, like the edit itself); editing it back gives the applied
 * lens again.
 *
 * A filter proxy carrying the annotation "FisheyeLens.FollowCursor" (set by the "Fisheye Lens"
 * action) starts the widget in follow-cursor mode when the widget is created or placed (the
 * action updates the filter after setting it); the annotation is then removed.
 *
 * The lens is live: the lens properties (the group's Center, Radius, InnerRadius and
 * LensEnabled) changed by the widget (drags, keys, followed moves), by the Lens group's fields or
 * buttons go to the filter at once, Auto Apply or not, as a representation property would, and
 * never light the Apply button. One widget stroke (a drag, a key, a followed stroke from its
 * first move to the drop) or one field edit is one undo step and one Python trace block. The
 * other properties keep ParaView's Apply behaviour; while one of the slice properties
 * (SliceOrientation, SliceIndex) has an unapplied change, or before the filter's first Apply,
 * the lens changes wait for Apply with them (the lens values belong to that slice).
 *
 * The view's widget takes the lens keys (+, -, keypad + and -, Shift =) while the lens widget is
 * shown and on: ParaView binds + and - to "grow / shrink selection" shortcuts of the main window,
 * which would otherwise take them before the view sees them.
 */

#ifndef pqFisheyeLensPropertyWidget_h
#define pqFisheyeLensPropertyWidget_h

#include "pqInteractivePropertyWidget.h"
#include "vtkWeakPointer.h" // for ObservedSlicePosition

#include <QPointer>

#include <initializer_list>
#include <vector>

class QCheckBox;
class QLabel;
class pqFisheyeLensReadout;
class vtkObject;
class vtkSMProperty;

class pqFisheyeLensPropertyWidget : public pqInteractivePropertyWidget
{
  Q_OBJECT
  typedef pqInteractivePropertyWidget Superclass;

public:
  pqFisheyeLensPropertyWidget(
    vtkSMProxy* proxy, vtkSMPropertyGroup* smgroup, QWidget* parent = nullptr);
  ~pqFisheyeLensPropertyWidget() override;

  /**
   * Annotation on the filter proxy asking a new panel widget for follow-cursor mode.
   */
  static const char* FollowCursorAnnotation() { return "FisheyeLens.FollowCursor"; }

public Q_SLOTS:
  /**
   * Lens on and follow-cursor mode on (as key O does, without moving the lens).
   */
  void startFollowingCursor();

  /**
   * Put the lens centre in the middle of the slice (in-plane centre of the input's bounds).
   */
  void recenterOnSlice();

  /**
   * Also follows the Orthographic Slice View's slice position when the view is one.
   */
  void setView(pqView* view) override;

  /**
   * A followed stroke under way ends first (its lens values become one undo step), then the
   * panel's changes are applied / reset as usual.
   */
  void apply() override;
  void reset() override;

protected Q_SLOTS:
  /**
   * Slice plane, image bounds and spacing from the filter and its input; the lens' own values
   * (centre, radii) are not changed. In an Orthographic Slice View also its slice position.
   */
  void placeWidget() override;

  /**
   * SliceIndex (unchecked, as if typed in the panel) from the Orthographic Slice View's slice
   * position along the lens' normal.
   */
  void followViewSlicePosition();

  /**
   * A Slice Orientation edited in the panel (not yet applied): SliceIndex, Center, Radius and
   * InnerRadius take the new orientation's defaults (vtkFisheyeSliceFilter::GetLensDefaults),
   * as unapplied changes; back at the applied orientation (edited back, Reset, or an applied
   * change) the lens values are the applied ones.
   */
  void followOrientationEdit();

  /**
   * The applied Slice Orientation changed (Apply, undo, Python): remember it.
   */
  void orientationApplied();

  /**
   * A lens field or check box of the panel was edited: apply it live (one undo step; during a
   * followed stroke a change of that stroke, and Lens Enabled off ends following).
   */
  void lensEdited();

  /**
   * A slice property edited in the panel (not yet applied): a followed stroke ends first, with
   * the lens values of the applied slice.
   */
  void slicePropertyEdited();

  /**
   * After an undo or redo a stroke under way starts again from the values it brought.
   */
  void restartLensStroke();

  /**
   * Profile changed (panel, widget, undo): enable Magnification and Inner Radius for it, and
   * for a panel edit to Linear or Gaussian keep the flat top inside the lens.
   */
  void profileChanged();

protected:
  /**
   * Takes the lens keys from ParaView's + / - shortcuts in the view (ShortcutOverride).
   */
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  Q_DISABLE_COPY(pqFisheyeLensPropertyWidget)

  // Follow-cursor mode if the filter carries FollowCursorAnnotation() (which is then removed).
  void followCursorIfRequested();
  // The input image's bounds, spacing and extent; false without data.
  bool inputGeometry(double bounds[6], double spacing[3], int extent[6]) const;
  // An Inner Radius the profile cannot take with the edited Radius comes down to its largest.
  void keepInnerRadiusInsideRadius();
  // The pending Inner Radius into the profile's range for the pending Radius (fromBelowToo:
  // also up to its lower end; else only down to its upper end).
  void clampInnerRadius(int profile, bool fromBelowToo);
  // Label text and tooltips of the fields from a property's XML label and documentation.
  void labelAndTooltip(vtkSMProperty* prop, QLabel* label, std::initializer_list<QWidget*> fields);

  // The view's SlicePosition property when the view is an Orthographic Slice View.
  vtkSMProperty* orthographicSlicePosition() const;

  // The widget proxy's Start/Interaction/EndInteraction events, observed before the base
  // class's (which would mark the filter modified): the lens strokes. Returns true (abort).
  bool onWidgetInteraction(vtkObject* caller, unsigned long event, void* callData);
  // Whether lens changes can go to the filter now (applied once, no pending slice change).
  bool canApplyLive() const;
  // The group's lens properties of the filter.
  std::vector<vtkSMProperty*> lensProperties() const;
  // Start a stroke: remember the filter's applied lens values.
  void beginLensStroke();
  // The lens' pending (unchecked) values become the applied ones, outside undo and trace.
  void applyLensLive();
  // End a stroke: one undo step and one trace block from the stroke's start to its end values.
  void endLensStroke();
  // Whether the widget is shown and on, so that it takes the lens keys.
  bool lensTakesKeys() const;
  // Push the slice plane, image bounds and spacing to the widget proxy (and the filter's Center
  // in that plane).
  void pushSlice(
    const double bounds[6], const double spacing[3], int orientation, int axis, double position);
  // End follow-cursor mode in the widget, which ends a followed stroke (EndInteractionEvent).
  void endFollowing();

  // The output point (world) nearest to the cursor's point on the slice; false off the slice,
  // outside the view or while the lens is not shown on the output's slice (the read-out's).
  bool cursorOutputPoint(const int display[2], double point[3]);

  QCheckBox* ShowLens = nullptr;
  // The Slice Orientation the lens values in the panel belong to.
  int LensOrientation = -1;
  // Observer of the observed view's SlicePosition property.
  vtkWeakPointer<vtkSMProperty> ObservedSlicePosition;
  unsigned long SlicePositionObserver = 0;
  // Observers of the widget proxy's interaction events.
  std::vector<unsigned long> WidgetObservers;
  // A stroke is under way, and the filter's lens values at its start.
  bool InLensStroke = false;
  std::vector<std::vector<double>> LensStrokeStart;
  // The view widget the key filter is installed on.
  QPointer<QWidget> KeyWidget;
  // What placeWidget() last pushed to the widget proxy: bounds, spacing, orientation, position.
  std::vector<double> PlacedSlice;

  // Profile-dependent fields and hint.
  QWidget* MagnificationField = nullptr;
  QWidget* InnerRadiusField = nullptr;
  QLabel* Hint = nullptr;
  // The applied or pending Profile the panel last saw (-1: none yet).
  int ShownProfile = -1;

  // The read-out under the cursor (nullptr when the filter has no ProbeResult).
  pqFisheyeLensReadout* Readout = nullptr;
};

#endif
