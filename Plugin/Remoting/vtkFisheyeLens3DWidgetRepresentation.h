/**
 * @class   vtkFisheyeLens3DWidgetRepresentation
 * @brief   Puts the fish-eye lens widget in the renderer of a ParaView view that shows its slice.
 *
 * ParaView's vtk3DWidgetRepresentation adds a widget to a render view's main renderer. That is
 * right for the Render View, but the Orthographic Slice View (vtkPVOrthographicSliceView) shows
 * each slice orientation in a pane of its own, with its own renderer and 2D camera, and the 3D
 * pane is the main renderer. This subclass moves the lens widget (vtkFisheyeLensWidget and its
 * vtkFisheyeLensRepresentation) into the pane that looks along the lens' slice normal: YZ into
 * the side (sagittal) pane, XZ into the top (axial) pane, XY into the front (coronal) pane. It
 * follows the representation's SliceOrientation when that changes. In any other view it
 * behaves exactly as vtk3DWidgetRepresentation.
 */

#ifndef vtkFisheyeLens3DWidgetRepresentation_h
#define vtkFisheyeLens3DWidgetRepresentation_h

#include "FisheyeLensRemotingModule.h" // for export macro
#include "vtk3DWidgetRepresentation.h"
#include "vtkWeakPointer.h" // for ObservedLens

class vtkRenderer;
class vtkWidgetRepresentation;

class FISHEYELENSREMOTING_EXPORT vtkFisheyeLens3DWidgetRepresentation
  : public vtk3DWidgetRepresentation
{
public:
  static vtkFisheyeLens3DWidgetRepresentation* New();
  vtkTypeMacro(vtkFisheyeLens3DWidgetRepresentation, vtk3DWidgetRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The Orthographic Slice View renderer type (vtkPVOrthographicSliceView::SAGITTAL_VIEW_RENDERER
   * and the two after it) for a vtkFisheyeSliceFilter slice orientation (0 XY, 1 YZ, 2 XZ).
   */
  static int GetPaneRendererType(int sliceOrientation);

protected:
  vtkFisheyeLens3DWidgetRepresentation();
  ~vtkFisheyeLens3DWidgetRepresentation() override;

  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

  // Moves the widget and its representation to the renderer they belong in for this view.
  void PlaceInPane();
  void OnLensModified();
  void StopObservingLens();

  // The orientation whose pane the widget is in (-1: not in a pane).
  int PaneOrientation = -1;
  // The representation observed for SliceOrientation changes, and the observer's tag.
  vtkWeakPointer<vtkWidgetRepresentation> ObservedLens;
  unsigned long LensObserverTag = 0;

private:
  vtkFisheyeLens3DWidgetRepresentation(const vtkFisheyeLens3DWidgetRepresentation&) = delete;
  void operator=(const vtkFisheyeLens3DWidgetRepresentation&) = delete;
};

#endif
