/**
 * @class   pqFisheyeLensReaction
 * @brief   "Fisheye Lens": one click from a selected image to the interactive lens.
 *
 * For the active source (its data must be an image), in the active Render View: creates
 * FisheyeSliceFilter on it, on the slice the input shows (its Slice representation's
 * orientation and slice when it has one, else the plane across the input's thinnest axis,
 * middle slice), shows the filter's output as a Slice representation coloured like the input
 * (its coloured array, else its active point scalars; same lookup table), hides the input in
 * that view, looks at the slice with a 2D camera and makes the filter active so that its lens
 * widget starts in follow-cursor mode. One undo step.
 *
 * In an Orthographic Slice View (which cuts what it shows at its slice position, so a one-slice
 * image has nothing to show there) the filter's OutputMode is Slice in Volume and its output is
 * shown with the view's "Slices" representation, the view's slice position moves to the lens
 * slice, and the lens widget lives in the pane of the slice's orientation (the top pane for XZ,
 * the side pane for YZ, the front pane for XY).
 */

#ifndef pqFisheyeLensReaction_h
#define pqFisheyeLensReaction_h

#include "pqReaction.h"

class pqFisheyeLensReaction : public pqReaction
{
  Q_OBJECT
  typedef pqReaction Superclass;

public:
  pqFisheyeLensReaction(QAction* parent);

  /**
   * Start the lens on the active source in the active view; false (and a warning) when there is
   * no image source or no Render View / Orthographic Slice View.
   */
  static bool startLens();

protected Q_SLOTS:
  void updateEnableState() override;

protected:
  void onTriggered() override { pqFisheyeLensReaction::startLens(); }

private:
  Q_DISABLE_COPY(pqFisheyeLensReaction)
};

#endif
