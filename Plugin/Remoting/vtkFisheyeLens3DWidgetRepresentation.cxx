#include "vtkFisheyeLens3DWidgetRepresentation.h"

#include "vtkAbstractWidget.h"
#include "vtkCommand.h"
#include "vtkFisheyeLensRepresentation.h"
#include "vtkObjectFactory.h"
#include "vtkPVOrthographicSliceView.h"
#include "vtkRenderer.h"

vtkStandardNewMacro(vtkFisheyeLens3DWidgetRepresentation);

//------------------------------------------------------------------------------
vtkFisheyeLens3DWidgetRepresentation::vtkFisheyeLens3DWidgetRepresentation() = default;

//------------------------------------------------------------------------------
vtkFisheyeLens3DWidgetRepresentation::~vtkFisheyeLens3DWidgetRepresentation()
{
  this->StopObservingLens();
}

//------------------------------------------------------------------------------
void vtkFisheyeLens3DWidgetRepresentation::StopObservingLens()
{
  if (this->ObservedLens && this->LensObserverTag)
  {
    this->ObservedLens->RemoveObserver(this->LensObserverTag);
  }
  this->ObservedLens = nullptr;
  this->LensObserverTag = 0;
}

//------------------------------------------------------------------------------
int vtkFisheyeLens3DWidgetRepresentation::GetPaneRendererType(int sliceOrientation)
{
  // The panes are numbered by the axis they look along: x (side), y (top), z (front).
  const int normalAxis = sliceOrientation == 1 ? 0 : (sliceOrientation == 2 ? 1 : 2);
  return vtkPVOrthographicSliceView::SAGITTAL_VIEW_RENDERER + normalAxis;
}

//------------------------------------------------------------------------------
bool vtkFisheyeLens3DWidgetRepresentation::AddToView(vtkView* view)
{
  if (!this->Superclass::AddToView(view))
  {
    return false;
  }
  if (this->Representation != this->ObservedLens)
  {
    this->StopObservingLens();
    if (this->Representation)
    {
      this->ObservedLens = this->Representation;
      this->LensObserverTag = this->Representation->AddObserver(
        vtkCommand::ModifiedEvent, this, &vtkFisheyeLens3DWidgetRepresentation::OnLensModified);
    }
  }
  this->PaneOrientation = -1;
  this->PlaceInPane();
  return true;
}

//------------------------------------------------------------------------------
bool vtkFisheyeLens3DWidgetRepresentation::RemoveFromView(vtkView* view)
{
  if (!this->Superclass::RemoveFromView(view))
  {
    return false;
  }
  this->StopObservingLens();
  this->PaneOrientation = -1;
  return true;
}

//------------------------------------------------------------------------------
void vtkFisheyeLens3DWidgetRepresentation::OnLensModified()
{
  vtkFisheyeLensRepresentation* lens =
    vtkFisheyeLensRepresentation::SafeDownCast(this->Representation);
  if (lens && this->PaneOrientation >= 0 && lens->GetSliceOrientation() != this->PaneOrientation)
  {
    this->PlaceInPane();
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeLens3DWidgetRepresentation::PlaceInPane()
{
  vtkPVOrthographicSliceView* view = vtkPVOrthographicSliceView::SafeDownCast(this->View);
  vtkFisheyeLensRepresentation* lens =
    vtkFisheyeLensRepresentation::SafeDownCast(this->Representation);
  if (!view || !lens || !this->Widget)
  {
    return;
  }
  const int orientation = lens->GetSliceOrientation();
  vtkRenderer* pane = view->GetRenderer(GetPaneRendererType(orientation));
  vtkRenderer* current = lens->GetRenderer();
  this->PaneOrientation = orientation;
  if (!pane || pane == current)
  {
    return;
  }
  // A widget takes its renderer when enabled: disable, move, and let UpdateEnabled() restore.
  if (this->Widget->GetEnabled())
  {
    this->Widget->SetEnabled(0);
  }
  if (current)
  {
    current->RemoveActor(lens);
  }
  this->Widget->SetDefaultRenderer(nullptr);
  this->Widget->SetCurrentRenderer(pane);
  this->Widget->SetDefaultRenderer(pane);
  lens->SetRenderer(pane);
  pane->AddActor(lens);
  this->UpdateEnabled();
}

//------------------------------------------------------------------------------
void vtkFisheyeLens3DWidgetRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PaneOrientation: " << this->PaneOrientation << "\n";
  os << indent << "ObservedLens: " << this->ObservedLens.GetPointer() << "\n";
  os << indent << "LensObserverTag: " << this->LensObserverTag << "\n";
}
