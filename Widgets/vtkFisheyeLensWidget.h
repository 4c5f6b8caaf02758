/**
 * @class   vtkFisheyeLensWidget
 * @brief   Interactive fish-eye lens in a slice view: drag, resize, follow the cursor, thesis keys.
 *
 * The widget drives a vtkFisheyeLensRepresentation:
 * - left button inside the lens drags it, on the outline changes Radius (InnerRadius moves with
 *   it), on the inner ring changes InnerRadius (never above Radius); a left press outside the
 *   lens, the other buttons and the wheel are left to the camera (not aborted);
 * - key O (either case, no Ctrl) toggles the lens, as in the thesis (Algorithm 4.1): on puts the
 *   lens at the cursor, shows it and starts follow-cursor mode (the lens follows MouseMove with
 *   no button held; the move events still reach the camera); off hides it and ends follow
 *   mode. A left press while following drops the lens there (follow mode ends, the lens stays
 *   on) and drags it while the button is held;
 * - '+' / '-' (main keyboard and keypad, "equal" with Shift as '+') and Ctrl '+' / Ctrl '-'
 *   apply vtkFisheyeLensSizing with the representation's pixel size and Profile, only while the
 *   lens is on: for Thesis TPS the thesis' keys (Algorithm 4.3: + / - change Radius,
 *   Ctrl + / Ctrl - InnerRadius); for the radial profiles + / - change Radius (InnerRadius, the
 *   flat top, moving along within [1, R - 1] px) and Ctrl + / Ctrl - multiply / divide the
 *   representation's Magnification by 1.25 within [1, 16].
 * The lens settings (Radius, InnerRadius, Magnification) are kept when the lens is toggled. Mouse
 * events count only inside the widget's renderer: in a view of several panes (ParaView's
 * Orthographic Slice View) presses and followed moves in the other panes are left alone, and O
 * there toggles the lens where it is; the keys work wherever the cursor is.
 *
 * Every change fires StartInteractionEvent, InteractionEvent(s) and EndInteractionEvent, as
 * vtkSphereWidget2 does, so ParaView's property links pick it up. One Start ... End pair is one
 * stroke (one undo step in ParaView): a drag fires one InteractionEvent per move between its
 * Start and End; a key and an O toggle fire the three at once; a followed stroke starts with
 * the first followed mouse move (Start and Interaction), fires one InteractionEvent per further
 * move (and per key pressed while following) and ends (EndInteractionEvent) when following
 * ends: the drop (left press), O, SetFollowCursor(0), SetLensEnabled(0) or disabling the
 * widget. Every change of the lens comes with an InteractionEvent: observers that follow the
 * lens live read the representation after each one. LensEnabled is the representation's
 * LensVisibility; a filter's LensEnabled follows it by reading that after the events.
 */

#ifndef vtkFisheyeLensWidget_h
#define vtkFisheyeLensWidget_h

#include "FisheyeLensWidgetsModule.h" // for export macro
#include "vtkAbstractWidget.h"

class vtkFisheyeLensRepresentation;

class FISHEYELENSWIDGETS_EXPORT vtkFisheyeLensWidget : public vtkAbstractWidget
{
public:
  static vtkFisheyeLensWidget* New();
  vtkTypeMacro(vtkFisheyeLensWidget, vtkAbstractWidget);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Set the representation (ParaView's WidgetBase proxy calls this).
   */
  void SetRepresentation(vtkFisheyeLensRepresentation* representation);

  /**
   * The representation as its own type (nullptr until set or created).
   */
  vtkFisheyeLensRepresentation* GetLensRepresentation();

  /**
   * Create a vtkFisheyeLensRepresentation if none is set.
   */
  void CreateDefaultRepresentation() override;

  ///@{
  /**
   * The lens on or off (the representation's LensVisibility). Turning it off also ends follow
   * mode. Setting it programmatically fires no interaction events.
   */
  void SetLensEnabled(vtkTypeBool enabled);
  vtkTypeBool GetLensEnabled();
  ///@}

  ///@{
  /**
   * Follow-cursor mode: while on (and the lens is on) the lens centre follows mouse moves
   * without a button held. Key O switches it together with the lens. Default off. Turning it
   * off ends a followed stroke (EndInteractionEvent) if one is under way.
   */
  virtual void SetFollowCursor(vtkTypeBool follow);
  vtkGetMacro(FollowCursor, vtkTypeBool);
  vtkBooleanMacro(FollowCursor, vtkTypeBool);
  ///@}

  enum WidgetStateType
  {
    Start = 0,
    Active
  };

  /**
   * Start (idle) or Active (a left-button drag is in progress).
   */
  vtkGetMacro(WidgetState, int);

  /**
   * Disabling the widget ends a followed stroke (EndInteractionEvent) first.
   */
  void SetEnabled(int enabling) override;

  /**
   * Whether a followed stroke is under way (its StartInteractionEvent fired, its End not yet).
   */
  vtkGetMacro(FollowStroke, bool);

protected:
  vtkFisheyeLensWidget();
  ~vtkFisheyeLensWidget() override;

  static void SelectAction(vtkAbstractWidget* widget);
  static void EndSelectAction(vtkAbstractWidget* widget);
  static void MoveAction(vtkAbstractWidget* widget);
  static void KeyPressAction(vtkAbstractWidget* widget);

  // Start, Interaction and End interaction events at once (only Interaction inside a followed
  // stroke: the change belongs to it), then render.
  void FireSingleChange();
  // Put the lens centre at the cursor; false when the cursor misses the slice plane.
  bool MoveLensToCursor();
  // Whether the event position is in the widget's renderer (a pane of a multi-pane view).
  bool IsEventInLensViewport();

  // A followed stroke: Start on the first followed move, then Interaction per change.
  void ContinueFollowStroke();
  // End a followed stroke if one is under way (EndInteractionEvent).
  void EndFollowStroke();

  int WidgetState = Start;
  vtkTypeBool FollowCursor = 0;
  bool FollowStroke = false;

private:
  vtkFisheyeLensWidget(const vtkFisheyeLensWidget&) = delete;
  void operator=(const vtkFisheyeLensWidget&) = delete;
};

#endif
