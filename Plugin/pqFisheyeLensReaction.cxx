#include "pqFisheyeLensReaction.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqFisheyeLensPropertyWidget.h"
#include "pqObjectBuilder.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqUndoStack.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkNew.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkPVRenderView.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTransferFunctionProxy.h"
#include "vtkSMViewProxy.h"
#include "vtkType.h"

#include <QtDebug>

#include <string>

namespace
{
// ParaView 5.13 dropped vtkSMPVRepresentationProxy's static Get/SetScalarColoring(proxy, ...) of
// 5.11; the member functions are in both.
bool UsingScalarColoring(vtkSMProxy* repr)
{
  vtkSMPVRepresentationProxy* pvRepr = vtkSMPVRepresentationProxy::SafeDownCast(repr);
  return pvRepr && pvRepr->GetUsingScalarColoring();
}

void SetScalarColoring(vtkSMProxy* repr, const char* arrayName, int association)
{
  if (vtkSMPVRepresentationProxy* pvRepr = vtkSMPVRepresentationProxy::SafeDownCast(repr))
  {
    pvRepr->SetScalarColoring(arrayName, association);
  }
}

bool IsImage(pqOutputPort* port)
{
  vtkPVDataInformation* info = port ? port->getDataInformation() : nullptr;
  if (!info)
  {
    return false;
  }
  const int type = info->GetDataSetType();
  return type == VTK_IMAGE_DATA || type == VTK_STRUCTURED_POINTS || type == VTK_UNIFORM_GRID;
}

// FisheyeSliceFilter's SliceOrientation for a Slice representation's SliceMode, -1 if none.
int OrientationOfSliceMode(const char* mode)
{
  const std::string m = mode ? mode : "";
  if (m == "XY Plane")
  {
    return 0;
  }
  if (m == "YZ Plane")
  {
    return 1;
  }
  if (m == "XZ Plane")
  {
    return 2;
  }
  return -1;
}

int NormalAxis(int orientation)
{
  return orientation == 1 ? 0 : (orientation == 2 ? 1 : 2);
}

// A Render View or an Orthographic Slice View (also a pqRenderView).
pqRenderView* LensView(pqView* view)
{
  return qobject_cast<pqRenderView*>(view);
}

bool IsOrthographicSliceView(pqView* view)
{
  return view && std::string(view->getViewProxy()->GetXMLName()) == "OrthographicSliceView";
}
}

//-----------------------------------------------------------------------------
pqFisheyeLensReaction::pqFisheyeLensReaction(QAction* parentObject)
  : Superclass(parentObject)
{
  pqActiveObjects& active = pqActiveObjects::instance();
  QObject::connect(
    &active, &pqActiveObjects::portChanged, this, &pqFisheyeLensReaction::updateEnableState);
  QObject::connect(
    &active, &pqActiveObjects::viewChanged, this, &pqFisheyeLensReaction::updateEnableState);
  QObject::connect(
    &active, &pqActiveObjects::dataUpdated, this, &pqFisheyeLensReaction::updateEnableState);
  this->updateEnableState();
}

//-----------------------------------------------------------------------------
void pqFisheyeLensReaction::updateEnableState()
{
  pqActiveObjects& active = pqActiveObjects::instance();
  this->parentAction()->setEnabled(
    IsImage(active.activePort()) && LensView(active.activeView()) != nullptr);
}

//-----------------------------------------------------------------------------
bool pqFisheyeLensReaction::startLens()
{
  pqActiveObjects& active = pqActiveObjects::instance();
  pqOutputPort* port = active.activePort();
  pqRenderView* view = LensView(active.activeView());
  if (!IsImage(port) || !view)
  {
    qWarning("Fisheye Lens needs an image source selected and a Render View or an Orthographic "
             "Slice View active.");
    return false;
  }
  pqPipelineSource* input = port->getSource();
  vtkSMViewProxy* viewProxy = view->getViewProxy();
  vtkPVDataInformation* info = port->getDataInformation();
  const int* extent = info->GetExtent();

  // The slice: the one the input shows in this view, else across its thinnest axis.
  int orientation = -1;
  int sliceIndex = -1;
  vtkSMProxy* inputRepr = nullptr;
  if (pqDataRepresentation* repr = port->getRepresentation(view))
  {
    inputRepr = repr->getProxy();
    if (inputRepr->GetProperty("Representation") && inputRepr->GetProperty("SliceMode") &&
      std::string(vtkSMPropertyHelper(inputRepr, "Representation").GetAsString()) == "Slice")
    {
      orientation =
        OrientationOfSliceMode(vtkSMPropertyHelper(inputRepr, "SliceMode").GetAsString());
      if (orientation >= 0)
      {
        sliceIndex =
          extent[2 * NormalAxis(orientation)] + vtkSMPropertyHelper(inputRepr, "Slice").GetAsInt();
      }
    }
  }
  if (orientation < 0)
  {
    const int size[3] = { extent[1] - extent[0], extent[3] - extent[2], extent[5] - extent[4] };
    const int thinnest =
      (size[0] <= size[1] && size[0] <= size[2]) ? 0 : (size[1] <= size[2] ? 1 : 2);
    orientation = thinnest == 0 ? 1 : (thinnest == 1 ? 2 : 0);
  }
  const int axis = NormalAxis(orientation);
  if (sliceIndex < 0)
  {
    sliceIndex = (extent[2 * axis] + extent[2 * axis + 1]) / 2;
  }

  // Colouring: the input's coloured array, else its active point scalars.
  std::string arrayName;
  int association = vtkDataObject::POINT;
  if (inputRepr && UsingScalarColoring(inputRepr))
  {
    vtkSMPropertyHelper colorArray(inputRepr, "ColorArrayName");
    arrayName =
      colorArray.GetInputArrayNameToProcess() ? colorArray.GetInputArrayNameToProcess() : "";
    association = colorArray.GetInputArrayAssociation();
  }
  if (arrayName.empty())
  {
    if (vtkPVArrayInformation* scalars =
          info->GetPointDataInformation()->GetAttributeInformation(vtkDataSetAttributes::SCALARS))
    {
      arrayName = scalars->GetName() ? scalars->GetName() : "";
    }
    else if (info->GetPointDataInformation()->GetNumberOfArrays() > 0)
    {
      arrayName = info->GetPointDataInformation()->GetArrayInformation(0)->GetName();
    }
  }

  BEGIN_UNDO_SET(tr("Fisheye Lens"));
  pqObjectBuilder* builder = pqApplicationCore::instance()->getObjectBuilder();
  pqPipelineSource* filter =
    builder->createFilter("filters", "FisheyeSliceFilter", input, port->getPortNumber());
  if (!filter)
  {
    END_UNDO_SET();
    qWarning("Fisheye Lens: could not create FisheyeSliceFilter (is the plugin loaded?)");
    return false;
  }
  vtkSMSourceProxy* filterProxy = vtkSMSourceProxy::SafeDownCast(filter->getProxy());
  const bool orthographic = IsOrthographicSliceView(view);
  vtkSMPropertyHelper(filterProxy, "SliceOrientation").Set(orientation);
  vtkSMPropertyHelper(filterProxy, "SliceIndex").Set(sliceIndex);
  if (orthographic)
  {
    // The view cuts what it shows at its slice position: it needs the volume around the slice.
    vtkSMPropertyHelper(filterProxy, "OutputMode").Set(2); // Slice in Volume
  }
  filterProxy->UpdateVTKObjects();
  // The radius defaults depend on the orientation: take them again for the chosen one.
  filterProxy->UpdatePipelineInformation();
  for (const char* name : { "Radius", "InnerRadius" })
  {
    filterProxy->GetProperty(name)->ResetToDomainDefaults();
  }
  filterProxy->UpdateVTKObjects();
  // The panel's widget starts in follow-cursor mode (pqFisheyeLensPropertyWidget).
  filterProxy->SetAnnotation(pqFisheyeLensPropertyWidget::FollowCursorAnnotation(), "1");
  filterProxy->UpdatePipeline();

  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  vtkSMProxy* lensRepr = controller->Show(filterProxy, 0, viewProxy);
  if (lensRepr)
  {
    if (lensRepr->GetProperty("Representation"))
    {
      // The Orthographic Slice View's own "Slices"; a Slice representation in a Render View.
      vtkSMRepresentationProxy::SetRepresentationType(lensRepr, orthographic ? "Slices" : "Slice");
    }
    if (!arrayName.empty())
    {
      SetScalarColoring(lensRepr, arrayName.c_str(), association);
      if (!inputRepr || !UsingScalarColoring(inputRepr))
      {
        // A new colormap: the input's whole range, so every slice and lens position shares it.
        if (vtkPVArrayInformation* range =
              info->GetArrayInformation(arrayName.c_str(), association))
        {
          double r[2];
          range->GetComponentRange(-1, r);
          if (vtkSMProxy* lut = vtkSMPropertyHelper(lensRepr, "LookupTable").GetAsProxy())
          {
            vtkSMPropertyHelper(lut, "AutomaticRescaleRangeMode").Set(-1);
            vtkSMTransferFunctionProxy::RescaleTransferFunction(lut, r[0], r[1]);
          }
        }
      }
    }
    lensRepr->UpdateVTKObjects();
  }
  controller->Hide(input->getSourceProxy(), port->getPortNumber(), viewProxy);

  if (orthographic)
  {
    // The pane of the lens' orientation shows the lens slice: move the view's slice position
    // there along the normal (pqFisheyeLensPropertyWidget keeps the two together afterwards).
    double position[3];
    vtkSMPropertyHelper(viewProxy, "SlicePosition").Get(position, 3);
    const double* bounds = info->GetBounds();
    const int n = extent[2 * axis + 1] - extent[2 * axis];
    const double spacing = n > 0 ? (bounds[2 * axis + 1] - bounds[2 * axis]) / n : 0.0;
    position[axis] = bounds[2 * axis] + (sliceIndex - extent[2 * axis]) * spacing;
    vtkSMPropertyHelper(viewProxy, "SlicePosition").Set(position, 3);
    viewProxy->UpdateVTKObjects();
    view->resetDisplay();
  }
  else
  {
    // Look at the slice along its normal (XZ as the main job: along +y).
    vtkSMPropertyHelper(viewProxy, "InteractionMode").Set(vtkPVRenderView::INTERACTION_MODE_2D);
    viewProxy->UpdateVTKObjects();
    switch (orientation)
    {
      case 1:
        view->resetViewDirection(1, 0, 0, 0, 0, 1);
        break;
      case 2:
        view->resetViewDirection(0, 1, 0, 0, 0, 1);
        break;
      default:
        view->resetViewDirection(0, 0, -1, 0, 1, 0);
        break;
    }
  }
  END_UNDO_SET();

  filter->setModifiedState(pqProxy::UNMODIFIED);
  active.setActiveSource(filter);
  view->render();
  return true;
}
