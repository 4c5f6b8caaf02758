#include "pqFisheyeLensPropertyWidget.h"
#include "ui_pqFisheyeLensPropertyWidget.h"

#include "pqApplicationCore.h"
#include "pqComboBoxDomain.h"
#include "pqCoreUtilities.h"
#include "pqFisheyeLensReadout.h"
#include "pqProxy.h"
#include "pqServerManagerModel.h"
#include "pqSignalAdaptors.h"
#include "pqUndoStack.h"
#include "pqView.h"
#include "vtkCommand.h"
#include "vtkFisheyeLensConstants.h"
#include "vtkFisheyeLensRepresentation.h"
#include "vtkFisheyeLensSizing.h"
#include "vtkFisheyeSliceFilter.h"
#include "vtkFisheyeSliceFrame.h"
#include "vtkPVDataInformation.h"
#include "vtkRenderer.h"
#include "vtkSMFisheyeSliceFilterProxy.h"
#include "vtkSMIntVectorProperty.h"
#include "vtkSMNewWidgetRepresentationProxy.h"
#include "vtkSMPropertyGroup.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMSession.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTrace.h"
#include "vtkSMUncheckedPropertyHelper.h"
#include "vtkSMViewProxy.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QKeyEvent>
#include <QLabel>
#include <QtDebug>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace
{
// Slice normal axis of a FisheyeSliceFilter SliceOrientation (XY: z, YZ: x, XZ: y).
int NormalAxis(int orientation)
{
  switch (orientation)
  {
    case 1:
      return 0;
    case 2:
      return 1;
    default:
      return 2;
  }
}

// Set a lens property's (applied) values from doubles; LensEnabled is an int property, which
// vtkSMPropertyHelper cannot set from doubles.
void SetValues(vtkSMProperty* prop, const std::vector<double>& values)
{
  const unsigned int count = static_cast<unsigned int>(values.size());
  if (vtkSMIntVectorProperty::SafeDownCast(prop))
  {
    std::vector<int> ints;
    for (double value : values)
    {
      ints.push_back(static_cast<int>(std::lround(value)));
    }
    vtkSMPropertyHelper(prop).Set(ints.data(), count);
  }
  else
  {
    vtkSMPropertyHelper(prop).Set(values.data(), count);
  }
}

}

//-----------------------------------------------------------------------------
pqFisheyeLensPropertyWidget::pqFisheyeLensPropertyWidget(
  vtkSMProxy* smproxy, vtkSMPropertyGroup* smgroup, QWidget* parentObject)
  : Superclass("representations", "FisheyeLensWidgetRepresentation", smproxy, smgroup, parentObject)
{
  Ui::FisheyeLensPropertyWidget ui;
  ui.setupUi(this);

  const char* changed = SIGNAL(textChangedAndEditingFinished());
  if (vtkSMProperty* center = smgroup->GetProperty("Center"))
  {
    this->addPropertyLink(ui.centerX, "text2", changed, center, 0);
    this->addPropertyLink(ui.centerY, "text2", changed, center, 1);
    this->addPropertyLink(ui.centerZ, "text2", changed, center, 2);
    this->labelAndTooltip(center, ui.centerLabel, { ui.centerX, ui.centerY, ui.centerZ });
  }
  else
  {
    qCritical("Missing required property for function 'Center'.");
  }
  if (vtkSMProperty* radius = smgroup->GetProperty("Radius"))
  {
    this->addPropertyLink(ui.radius, "text2", changed, radius);
    this->labelAndTooltip(radius, ui.radiusLabel, { ui.radius });
  }
  else
  {
    qCritical("Missing required property for function 'Radius'.");
  }
  if (vtkSMProperty* inner = smgroup->GetProperty("InnerRadius"))
  {
    this->addPropertyLink(ui.innerRadius, "text2", changed, inner);
    this->labelAndTooltip(inner, ui.innerRadiusLabel, { ui.innerRadius });
  }
  else
  {
    qCritical("Missing required property for function 'InnerRadius'.");
  }
  this->InnerRadiusField = ui.innerRadius;
  if (vtkSMProperty* profile = smgroup->GetProperty("Profile"))
  {
    // As ParaView's own enumeration widgets (pqIntVectorPropertyWidget) link a combo box.
    new pqComboBoxDomain(ui.profile, profile);
    pqSignalAdaptorComboBox* adaptor = new pqSignalAdaptorComboBox(ui.profile);
    this->addPropertyLink(adaptor, "currentData", SIGNAL(currentTextChanged(QString)), profile);
    this->labelAndTooltip(profile, ui.profileLabel, { ui.profile });
    pqCoreUtilities::connect(
      profile, vtkCommand::UncheckedPropertyModifiedEvent, this, SLOT(profileChanged()));
    pqCoreUtilities::connect(profile, vtkCommand::ModifiedEvent, this, SLOT(profileChanged()));
  }
  else
  {
    ui.profileLabel->hide();
    ui.profile->hide();
  }
  if (vtkSMProperty* magnification = smgroup->GetProperty("Magnification"))
  {
    this->addPropertyLink(ui.magnification, "text2", changed, magnification);
    this->labelAndTooltip(magnification, ui.magnificationLabel, { ui.magnification });
    this->MagnificationField = ui.magnification;
  }
  else
  {
    ui.magnificationLabel->hide();
    ui.magnification->hide();
  }
  this->Hint = ui.hint;
  if (smproxy->GetProperty("ProbeResult"))
  {
    this->Readout = new pqFisheyeLensReadout(
      smproxy, { ui.readoutSource, ui.readoutVoxel, ui.readoutValue, ui.readoutMagnification },
      [this](const int display[2], double point[3])
      { return this->cursorOutputPoint(display, point); },
      this);
    // Every update of the filter may change what the pixel under the cursor shows.
    pqCoreUtilities::connect(smproxy, vtkCommand::UpdateDataEvent, this->Readout, SLOT(refresh()));
  }
  else
  {
    ui.readout->hide();
  }
  this->profileChanged();

  if (vtkSMProperty* enabled = smgroup->GetProperty("LensEnabled"))
  {
    this->addPropertyLink(ui.lensEnabled, "checked", SIGNAL(toggled(bool)), enabled);
    ui.lensEnabled->setText(
      QCoreApplication::translate("ServerManagerXML", enabled->GetXMLLabel()));
  }
  else
  {
    ui.lensEnabled->hide();
  }

  this->ShowLens = ui.showLens;
  this->connect(ui.showLens, SIGNAL(toggled(bool)), SLOT(setWidgetVisible(bool)));
  ui.showLens->connect(this, SIGNAL(widgetVisibilityToggled(bool)), SLOT(setChecked(bool)));
  this->setWidgetVisible(ui.showLens->isChecked());

  this->connect(ui.recenter, SIGNAL(clicked()), SLOT(recenterOnSlice()));

  // The lens is live: field edits go to the filter at once (lensEdited) instead of waiting for
  // Apply (pqPropertyWidget turns every link change into changeAvailable), and the widget's
  // strokes are handled before the base class would mark the filter modified.
  QObject::disconnect(&this->links(), SIGNAL(qtWidgetChanged()), this, SIGNAL(changeAvailable()));
  this->connect(&this->links(), SIGNAL(qtWidgetChanged()), SLOT(lensEdited()));
  for (unsigned long event : { vtkCommand::StartInteractionEvent, vtkCommand::InteractionEvent,
         vtkCommand::EndInteractionEvent })
  {
    this->WidgetObservers.push_back(this->widgetProxy()->AddObserver(
      event, this, &pqFisheyeLensPropertyWidget::onWidgetInteraction, 1.0f));
  }
  if (pqUndoStack* undoStack = pqApplicationCore::instance()->getUndoStack())
  {
    this->connect(undoStack, SIGNAL(undone()), SLOT(restartLensStroke()));
    this->connect(undoStack, SIGNAL(redone()), SLOT(restartLensStroke()));
  }

  // An orientation edited in the panel brings that orientation's lens defaults.
  if (vtkSMProperty* orientationProp = smproxy->GetProperty("SliceOrientation"))
  {
    this->LensOrientation = vtkSMUncheckedPropertyHelper(orientationProp).GetAsInt();
    pqCoreUtilities::connect(orientationProp, vtkCommand::UncheckedPropertyModifiedEvent, this,
      SLOT(followOrientationEdit()));
    pqCoreUtilities::connect(
      orientationProp, vtkCommand::ModifiedEvent, this, SLOT(orientationApplied()));
  }

  // A followed stroke ends before a slice edit (the lens values belong to the applied slice).
  if (vtkSMProperty* indexProp = smproxy->GetProperty("SliceIndex"))
  {
    pqCoreUtilities::connect(
      indexProp, vtkCommand::UncheckedPropertyModifiedEvent, this, SLOT(slicePropertyEdited()));
  }

  // The slice plane follows the filter's SliceOrientation / SliceIndex (panel values too) and
  // the input's geometry once the filter has data.
  for (const char* name : { "SliceOrientation", "SliceIndex" })
  {
    if (vtkSMProperty* prop = smproxy->GetProperty(name))
    {
      pqCoreUtilities::connect(prop, vtkCommand::ModifiedEvent, this, SLOT(placeWidget()));
      pqCoreUtilities::connect(
        prop, vtkCommand::UncheckedPropertyModifiedEvent, this, SLOT(placeWidget()));
    }
  }
  pqCoreUtilities::connect(smproxy, vtkCommand::UpdateDataEvent, this, SLOT(placeWidget()));
  this->placeWidget();

  this->followCursorIfRequested();
}

//-----------------------------------------------------------------------------
pqFisheyeLensPropertyWidget::~pqFisheyeLensPropertyWidget()
{
  // A followed stroke ends while this widget still records it (the base class's removal of the
  // widget from the view would end it later, unrecorded).
  this->endFollowing();
  if (this->ObservedSlicePosition)
  {
    this->ObservedSlicePosition->RemoveObserver(this->SlicePositionObserver);
  }
  for (unsigned long observer : this->WidgetObservers)
  {
    this->widgetProxy()->RemoveObserver(observer);
  }
  if (this->KeyWidget)
  {
    this->KeyWidget->removeEventFilter(this);
  }
  if (this->Readout)
  {
    this->Readout->setInteractor(nullptr);
  }
}

//-----------------------------------------------------------------------------
std::vector<vtkSMProperty*> pqFisheyeLensPropertyWidget::lensProperties() const
{
  std::vector<vtkSMProperty*> props;
  for (const char* function :
    { "Center", "Radius", "InnerRadius", "LensEnabled", "Profile", "Magnification" })
  {
    if (vtkSMProperty* prop = this->propertyGroup()->GetProperty(function))
    {
      props.push_back(prop);
    }
  }
  return props;
}

//-----------------------------------------------------------------------------
bool pqFisheyeLensPropertyWidget::canApplyLive() const
{
  vtkSMProxy* filter = this->proxy();
  pqProxy* item = filter
    ? pqApplicationCore::instance()->getServerManagerModel()->findItem<pqProxy*>(filter)
    : nullptr;
  if (!item || item->modifiedState() == pqProxy::UNINITIALIZED)
  {
    return false;
  }
  for (const char* name : { "SliceOrientation", "SliceIndex" })
  {
    vtkSMProperty* prop = filter->GetProperty(name);
    if (prop &&
      vtkSMUncheckedPropertyHelper(prop).GetAsInt() != vtkSMPropertyHelper(prop).GetAsInt())
    {
      return false;
    }
  }
  return true;
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::beginLensStroke()
{
  this->InLensStroke = true;
  this->LensStrokeStart.clear();
  for (vtkSMProperty* prop : this->lensProperties())
  {
    this->LensStrokeStart.push_back(vtkSMPropertyHelper(prop).GetDoubleArray());
  }
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::applyLensLive()
{
  BEGIN_UNDO_EXCLUDE();
  for (vtkSMProperty* prop : this->lensProperties())
  {
    vtkSMPropertyHelper(prop).Copy(vtkSMUncheckedPropertyHelper(prop));
  }
  this->proxy()->UpdateVTKObjects();
  END_UNDO_EXCLUDE();
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::endLensStroke()
{
  this->InLensStroke = false;
  this->applyLensLive();
  const std::vector<vtkSMProperty*> props = this->lensProperties();
  std::vector<std::vector<double>> end;
  for (vtkSMProperty* prop : props)
  {
    end.push_back(vtkSMPropertyHelper(prop).GetDoubleArray());
  }
  if (end == this->LensStrokeStart || end.size() != this->LensStrokeStart.size())
  {
    return;
  }
  // Back to the start values unrecorded, then to the end values as one undo step and one trace
  // block (the trace writes the properties modified within its scope).
  vtkSMProxy* filter = this->proxy();
  BEGIN_UNDO_EXCLUDE();
  for (size_t i = 0; i < props.size(); ++i)
  {
    SetValues(props[i], this->LensStrokeStart[i]);
  }
  filter->UpdateVTKObjects();
  END_UNDO_EXCLUDE();

  BEGIN_UNDO_SET(tr("Change Fisheye Lens"));
  {
    SM_SCOPED_TRACE(PropertiesModified).arg("proxy", filter);
    for (size_t i = 0; i < props.size(); ++i)
    {
      SetValues(props[i], end[i]);
    }
    filter->UpdateVTKObjects();
  }
  END_UNDO_SET();
}

//-----------------------------------------------------------------------------
bool pqFisheyeLensPropertyWidget::onWidgetInteraction(
  vtkObject* vtkNotUsed(caller), unsigned long event, void* vtkNotUsed(callData))
{
  // ParaView copies the widget's values to the filter's unchecked properties right after its
  // observers: do it first, so that this stroke sees them.
  vtkSMNewWidgetRepresentationProxy* wdgProxy = this->widgetProxy();
  if (vtkSMProxy* rep = wdgProxy->GetRepresentationProxy())
  {
    rep->UpdatePropertyInformation();
  }
  // ParaView's links pass on a change of the widget's information values only, and those are
  // pulled only here: after an undo or a panel edit moved the widget they are stale and miss a
  // change back to them (O turning the lens off again after an undo). Copy the widget's values
  // to the filter's pending ones directly.
  for (vtkSMProperty* prop : this->lensProperties())
  {
    vtkSMProperty* widgetProp = wdgProxy->GetProperty(this->propertyGroup()->GetFunction(prop));
    if (vtkSMProperty* info = widgetProp ? widgetProp->GetInformationProperty() : nullptr)
    {
      vtkSMUncheckedPropertyHelper(prop).Copy(vtkSMPropertyHelper(info));
    }
  }
  const bool live = this->InLensStroke || this->canApplyLive();
  if (live && !this->InLensStroke)
  {
    // A Start, or an Interaction / End whose Start found the lens waiting for Apply.
    this->beginLensStroke();
  }
  switch (event)
  {
    case vtkCommand::StartInteractionEvent:
      if (!live)
      {
        Q_EMIT this->changeAvailable();
      }
      Q_EMIT this->startInteraction();
      break;
    case vtkCommand::InteractionEvent:
      if (live)
      {
        this->applyLensLive();
      }
      else
      {
        Q_EMIT this->changeAvailable();
      }
      Q_EMIT this->interaction();
      break;
    default:
      if (live)
      {
        this->endLensStroke();
      }
      else
      {
        Q_EMIT this->changeAvailable();
        Q_EMIT this->changeFinished();
      }
      Q_EMIT this->endInteraction();
      break;
  }
  // Abort: the base class's observers would turn the stroke into pending changes (Apply).
  return true;
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::endFollowing()
{
  vtkSMNewWidgetRepresentationProxy* wdgProxy = this->widgetProxy();
  vtkSMProperty* follow = wdgProxy ? wdgProxy->GetProperty("FollowCursor") : nullptr;
  if (!this->InLensStroke || !follow)
  {
    return;
  }
  // The property may still read 1 from the start of following: push 0 whatever it reads.
  vtkSMPropertyHelper(follow).Set(0);
  follow->Modified();
  wdgProxy->UpdateVTKObjects();
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::slicePropertyEdited()
{
  this->endFollowing();
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::restartLensStroke()
{
  if (this->InLensStroke)
  {
    this->beginLensStroke();
  }
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::apply()
{
  this->endFollowing();
  this->Superclass::apply();
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::reset()
{
  this->endFollowing();
  this->Superclass::reset();
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::lensEdited()
{
  if (this->InLensStroke)
  {
    // A followed stroke is under way: the edit is one of its changes; Lens Enabled off ends it
    // (the widget would go on following an invisible lens).
    if (vtkSMProperty* enabled = this->propertyGroup()->GetProperty("LensEnabled"))
    {
      if (vtkSMUncheckedPropertyHelper(enabled).GetAsInt() == 0)
      {
        this->endFollowing();
        return;
      }
    }
    this->applyLensLive();
    this->render();
    return;
  }
  // A Radius typed below Inner Radius takes Inner Radius along (into the same edit): the
  // filter would reject the pair, and an error for a half-typed lens helps nobody.
  this->keepInnerRadiusInsideRadius();
  if (!this->canApplyLive())
  {
    Q_EMIT this->changeAvailable();
    return;
  }
  this->beginLensStroke();
  this->endLensStroke();
  this->render();
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::keepInnerRadiusInsideRadius()
{
  vtkSMProperty* profileProp = this->propertyGroup()->GetProperty("Profile");
  const int profile = profileProp ? vtkSMUncheckedPropertyHelper(profileProp).GetAsInt()
                                  : vtkFisheyeLensConstants::PROFILE_THESIS_TPS;
  // Sarkar-Brown does not use Inner Radius; the others take at most Radius (the thesis) or a
  // pixel less (flat tops).
  if (profile != vtkFisheyeLensConstants::PROFILE_SARKAR_BROWN)
  {
    this->clampInnerRadius(profile, false);
  }
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::clampInnerRadius(int profile, bool fromBelowToo)
{
  vtkSMProperty* radiusProp = this->propertyGroup()->GetProperty("Radius");
  vtkSMProperty* innerProp = this->propertyGroup()->GetProperty("InnerRadius");
  double bounds[6], spacing[3];
  int extent[6];
  if (!radiusProp || !innerProp || !this->inputGeometry(bounds, spacing, extent))
  {
    return;
  }
  int u, v, n;
  vtkFisheyeSliceFrame::GetAxes(
    vtkSMUncheckedPropertyHelper(this->proxy(), "SliceOrientation").GetAsInt(), u, v, n);
  const double px = std::min(spacing[u], spacing[v]);
  const double radius = vtkSMUncheckedPropertyHelper(radiusProp).GetAsDouble();
  const double inner = vtkSMUncheckedPropertyHelper(innerProp).GetAsDouble();
  if (!(px > 0.0) || !(radius > 0.0) || !(inner > 0.0 || fromBelowToo))
  {
    return;
  }
  double range[2];
  vtkFisheyeLensSizing::GetInnerRadiusRange(profile, px, radius, range);
  if (inner > range[1] || (fromBelowToo && !(inner >= range[0])))
  {
    vtkSMUncheckedPropertyHelper(innerProp).Set(std::min(std::max(inner, range[0]), range[1]));
  }
}

//-----------------------------------------------------------------------------
bool pqFisheyeLensPropertyWidget::lensTakesKeys() const
{
  vtkSMProxy* wdgProxy = this->widgetProxy();
  return wdgProxy && this->isSelected() && this->isWidgetVisible() &&
    vtkSMPropertyHelper(wdgProxy, "LensEnabled").GetAsInt() != 0;
}

//-----------------------------------------------------------------------------
bool pqFisheyeLensPropertyWidget::eventFilter(QObject* watched, QEvent* event)
{
  if (event->type() == QEvent::ShortcutOverride && watched == this->KeyWidget &&
    this->lensTakesKeys())
  {
    const QKeyEvent* keyEvent = static_cast<QKeyEvent*>(event);
    const int key = keyEvent->key();
    if (key == Qt::Key_Plus || key == Qt::Key_Minus ||
      (key == Qt::Key_Equal && (keyEvent->modifiers() & Qt::ShiftModifier)))
    {
      // An accepted override delivers the key to the view (and the lens widget) instead of
      // triggering the main window's shortcut.
      event->accept();
      return true;
    }
  }
  return this->Superclass::eventFilter(watched, event);
}

//-----------------------------------------------------------------------------
vtkSMProperty* pqFisheyeLensPropertyWidget::orthographicSlicePosition() const
{
  pqView* pview = this->view();
  vtkSMViewProxy* viewProxy = pview ? pview->getViewProxy() : nullptr;
  if (!viewProxy || std::strcmp(viewProxy->GetXMLName(), "OrthographicSliceView") != 0)
  {
    return nullptr;
  }
  return viewProxy->GetProperty("SlicePosition");
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::setView(pqView* pview)
{
  this->Superclass::setView(pview);
  vtkSMRenderViewProxy* renderView =
    vtkSMRenderViewProxy::SafeDownCast(this->view() ? this->view()->getViewProxy() : nullptr);
  if (this->Readout)
  {
    this->Readout->setInteractor(renderView ? renderView->GetInteractor() : nullptr);
  }
  QWidget* keyWidget = this->view() ? this->view()->widget() : nullptr;
  if (keyWidget != this->KeyWidget)
  {
    if (this->KeyWidget)
    {
      this->KeyWidget->removeEventFilter(this);
    }
    this->KeyWidget = keyWidget;
    if (keyWidget)
    {
      keyWidget->installEventFilter(this);
    }
  }
  vtkSMProperty* position = this->orthographicSlicePosition();
  if (position == this->ObservedSlicePosition)
  {
    return;
  }
  if (this->ObservedSlicePosition)
  {
    this->ObservedSlicePosition->RemoveObserver(this->SlicePositionObserver);
    this->SlicePositionObserver = 0;
  }
  this->ObservedSlicePosition = position;
  if (position)
  {
    this->SlicePositionObserver = pqCoreUtilities::connect(
      position, vtkCommand::ModifiedEvent, this, SLOT(followViewSlicePosition()));
    this->placeWidget();
  }
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::orientationApplied()
{
  if (vtkSMProxy* filter = this->proxy())
  {
    this->LensOrientation = vtkSMPropertyHelper(filter, "SliceOrientation").GetAsInt();
  }
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::followOrientationEdit()
{
  vtkSMProxy* filter = this->proxy();
  if (!filter)
  {
    return;
  }
  // A followed stroke ends with the lens of the applied orientation, before the new
  // orientation's defaults arrive.
  this->endFollowing();
  const int edited = vtkSMUncheckedPropertyHelper(filter, "SliceOrientation").GetAsInt();
  if (edited == this->LensOrientation || edited < 0 || edited > 2)
  {
    return;
  }
  const char* lensProperties[] = { "SliceIndex", "Center", "Radius", "InnerRadius" };
  if (edited == vtkSMPropertyHelper(filter, "SliceOrientation").GetAsInt())
  {
    // The applied orientation (edited back, Reset, or an applied change from Apply, undo,
    // Python or a state: the unchecked value follows the checked one before ModifiedEvent):
    // the lens is the applied one.
    for (const char* name : lensProperties)
    {
      filter->GetProperty(name)->ClearUncheckedElements();
    }
    this->LensOrientation = edited;
    this->placeWidget();
    return;
  }
  double bounds[6], spacing[3], origin[3], center[3], radius, innerRadius;
  int extent[6], sliceIndex;
  if (!this->inputGeometry(bounds, spacing, extent))
  {
    return;
  }
  for (int i = 0; i < 3; ++i)
  {
    origin[i] = bounds[2 * i] - extent[2 * i] * spacing[i];
  }
  if (!vtkFisheyeSliceFilter::GetLensDefaults(
        edited, extent, origin, spacing, sliceIndex, center, radius, innerRadius))
  {
    return;
  }
  vtkSMUncheckedPropertyHelper(filter, "SliceIndex").Set(sliceIndex);
  vtkSMUncheckedPropertyHelper(filter, "Center").Set(center, 3);
  vtkSMUncheckedPropertyHelper(filter, "Radius").Set(radius);
  vtkSMUncheckedPropertyHelper(filter, "InnerRadius").Set(innerRadius);
  this->LensOrientation = edited;
  this->placeWidget();
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::followViewSlicePosition()
{
  vtkSMProperty* positionProp = this->orthographicSlicePosition();
  double bounds[6], spacing[3];
  int extent[6];
  if (!positionProp || !this->proxy() || !this->inputGeometry(bounds, spacing, extent))
  {
    return;
  }
  const int axis =
    NormalAxis(vtkSMUncheckedPropertyHelper(this->proxy(), "SliceOrientation").GetAsInt());
  double position[3];
  vtkSMPropertyHelper(positionProp).Get(position, 3);
  if (!std::isfinite(position[axis]) || spacing[axis] <= 0.0)
  {
    return;
  }
  const int index =
    std::min(std::max(extent[2 * axis] +
                 static_cast<int>(std::lround((position[axis] - bounds[2 * axis]) / spacing[axis])),
               extent[2 * axis]),
      extent[2 * axis + 1]);
  vtkSMUncheckedPropertyHelper sliceIndex(this->proxy(), "SliceIndex");
  if (sliceIndex.GetAsInt() != index)
  {
    sliceIndex.Set(index);
    Q_EMIT this->changeAvailable();
    Q_EMIT this->changeFinished();
  }
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::labelAndTooltip(
  vtkSMProperty* prop, QLabel* label, std::initializer_list<QWidget*> fields)
{
  label->setText(QCoreApplication::translate("ServerManagerXML", prop->GetXMLLabel()));
  const QString tooltip = this->getTooltip(prop);
  label->setToolTip(tooltip);
  for (QWidget* field : fields)
  {
    field->setToolTip(tooltip);
  }
}

//-----------------------------------------------------------------------------
bool pqFisheyeLensPropertyWidget::inputGeometry(
  double bounds[6], double spacing[3], int extent[6]) const
{
  vtkSMSourceProxy* input = vtkSMSourceProxy::SafeDownCast(this->dataSource());
  if (!input)
  {
    return false;
  }
  unsigned int port = 0;
  if (vtkSMProperty* inputProp = this->proxy()->GetProperty("Input"))
  {
    port = vtkSMUncheckedPropertyHelper(inputProp).GetOutputPort();
  }
  vtkPVDataInformation* info = input->GetDataInformation(port);
  if (!info || info->GetNumberOfPoints() == 0)
  {
    return false;
  }
  const double* b = info->GetBounds();
  const int* e = info->GetExtent();
  for (int i = 0; i < 3; ++i)
  {
    bounds[2 * i] = b[2 * i];
    bounds[2 * i + 1] = b[2 * i + 1];
    const int n = e[2 * i + 1] - e[2 * i];
    extent[2 * i] = e[2 * i];
    extent[2 * i + 1] = e[2 * i + 1];
    spacing[i] = (n > 0 && b[2 * i + 1] > b[2 * i]) ? (b[2 * i + 1] - b[2 * i]) / n : 1.0;
  }
  return true;
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::placeWidget()
{
  vtkSMProxy* filter = this->proxy();
  vtkSMNewWidgetRepresentationProxy* wdgProxy = this->widgetProxy();
  // The "Fisheye Lens" action asks for follow-cursor mode after this widget may exist already;
  // it then updates the filter, which calls this.
  this->followCursorIfRequested();
  double bounds[6], spacing[3];
  int extent[6];
  if (!filter || !wdgProxy || !this->inputGeometry(bounds, spacing, extent))
  {
    return;
  }
  const int orientation = vtkSMUncheckedPropertyHelper(filter, "SliceOrientation").GetAsInt();
  const int axis = NormalAxis(orientation);
  // SliceIndex is a structured index of the input's extent (the filter clamps it likewise).
  const int index = std::min(
    std::max(vtkSMUncheckedPropertyHelper(filter, "SliceIndex").GetAsInt(), extent[2 * axis]),
    extent[2 * axis + 1]);
  const double position = bounds[2 * axis] + (index - extent[2 * axis]) * spacing[axis];

  // Called after every update of the filter (each live lens move): push only a slice that changed.
  std::vector<double> slice(bounds, bounds + 6);
  slice.insert(slice.end(), spacing, spacing + 3);
  slice.push_back(orientation);
  slice.push_back(position);
  bool changed = slice != this->PlacedSlice;
  if (changed)
  {
    this->PlacedSlice = slice;
    this->pushSlice(bounds, spacing, orientation, axis, position);
  }

  // In an Orthographic Slice View the pane of this orientation shows the lens slice.
  if (vtkSMProperty* positionProp = this->orthographicSlicePosition())
  {
    double viewPosition[3];
    vtkSMPropertyHelper(positionProp).Get(viewPosition, 3);
    if (viewPosition[axis] != position)
    {
      viewPosition[axis] = position;
      vtkSMPropertyHelper(positionProp).Set(viewPosition, 3);
      this->view()->getViewProxy()->UpdateVTKObjects();
      changed = true;
    }
  }
  if (changed)
  {
    this->render();
  }
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::pushSlice(
  const double bounds[6], const double spacing[3], int orientation, int axis, double position)
{
  vtkSMProxy* filter = this->proxy();
  vtkSMNewWidgetRepresentationProxy* wdgProxy = this->widgetProxy();
  vtkSMPropertyHelper(wdgProxy, "ImageBounds").Set(bounds, 6);
  vtkSMPropertyHelper(wdgProxy, "ImageSpacing").Set(spacing, 3);
  vtkSMPropertyHelper(wdgProxy, "SliceOrientation").Set(orientation);
  vtkSMPropertyHelper(wdgProxy, "SlicePosition").Set(position);
  // The representation moves the slice position when the orientation changes: always push the
  // position after it, even when its value is the same as before.
  wdgProxy->UpdateVTKObjects();
  wdgProxy->GetProperty("SlicePosition")->Modified();
  wdgProxy->UpdateVTKObjects();
  // On the old plane the representation replaced the Center's component along that plane's
  // normal (a widget created with the default XY plane loses the z of a loaded state's Center):
  // push the filter's Center again, in the new plane.
  double center[3];
  vtkSMUncheckedPropertyHelper(filter, "Center").Get(center, 3);
  center[axis] = position;
  vtkSMPropertyHelper(wdgProxy, "Center").Set(center, 3);
  wdgProxy->GetProperty("Center")->Modified();
  wdgProxy->UpdateVTKObjects();
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::followCursorIfRequested()
{
  vtkSMProxy* filter = this->proxy();
  if (filter && filter->HasAnnotation(FollowCursorAnnotation()))
  {
    filter->RemoveAnnotation(FollowCursorAnnotation());
    this->startFollowingCursor();
  }
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::startFollowingCursor()
{
  vtkSMNewWidgetRepresentationProxy* wdgProxy = this->widgetProxy();
  vtkSMPropertyHelper(wdgProxy, "LensEnabled").Set(1);
  // The property still reads 1 when the widget ended following by itself (O, a drop).
  vtkSMPropertyHelper(wdgProxy, "FollowCursor").Set(1);
  wdgProxy->GetProperty("FollowCursor")->Modified();
  wdgProxy->UpdateVTKObjects();
  if (this->ShowLens)
  {
    this->ShowLens->setChecked(true);
  }
  this->lensEdited();
  this->render();
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::recenterOnSlice()
{
  double bounds[6], spacing[3];
  int extent[6];
  if (!this->inputGeometry(bounds, spacing, extent))
  {
    return;
  }
  vtkSMNewWidgetRepresentationProxy* wdgProxy = this->widgetProxy();
  double center[3];
  vtkSMPropertyHelper(wdgProxy, "Center").Get(center, 3);
  const int axis =
    NormalAxis(vtkSMUncheckedPropertyHelper(this->proxy(), "SliceOrientation").GetAsInt());
  for (int i = 0; i < 3; ++i)
  {
    if (i != axis)
    {
      center[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
    }
  }
  vtkSMPropertyHelper(wdgProxy, "Center").Set(center, 3);
  wdgProxy->UpdateVTKObjects();
  this->lensEdited();
}

//-----------------------------------------------------------------------------
void pqFisheyeLensPropertyWidget::profileChanged()
{
  vtkSMProperty* profileProp = this->propertyGroup()->GetProperty("Profile");
  if (!profileProp)
  {
    return;
  }
  using namespace vtkFisheyeLensConstants;
  const int profile = vtkSMUncheckedPropertyHelper(profileProp).GetAsInt();
  const bool radial = IsRadialProfile(profile);
  if (this->MagnificationField)
  {
    this->MagnificationField->setEnabled(radial);
  }
  if (this->InnerRadiusField)
  {
    this->InnerRadiusField->setEnabled(profile != PROFILE_SARKAR_BROWN);
  }
  if (this->Hint)
  {
    const QString drag = profile == PROFILE_SARKAR_BROWN
      ? tr("Drag inside the lens to move it, its outline to resize.")
      : tr("Drag inside the lens to move it, its outline or inner ring to resize.");
    const QString ctrl = radial ? tr("magnification &times; 1.25 / &divide; 1.25")
                                : tr("magnification (inner radius)");
    this->Hint->setText(QString("<p>%1 <b>O</b>: %2; <b>+</b> / <b>-</b>: %3; <b>Ctrl +</b> / "
                                "<b>Ctrl -</b>: %4.</p>")
                          .arg(drag, tr("lens on/off at the cursor (it then follows the mouse)"),
                            tr("radius"), ctrl));
  }
  const bool edited = profile != vtkSMPropertyHelper(profileProp).GetAsInt();
  const bool changed = profile != this->ShownProfile;
  this->ShownProfile = profile;
  if (!edited || !changed || (profile != PROFILE_LINEAR && profile != PROFILE_GAUSSIAN))
  {
    return;
  }
  // A panel edit to a flat-top profile: the flat top must lie inside the lens (the thesis
  // allows Inner Radius = Radius). The pending Inner Radius goes with the Profile edit.
  this->clampInnerRadius(profile, true);
}

//-----------------------------------------------------------------------------
bool pqFisheyeLensPropertyWidget::cursorOutputPoint(const int display[2], double point[3])
{
  vtkSMNewWidgetRepresentationProxy* wdgProxy = this->widgetProxy();
  vtkSMProxy* repProxy = wdgProxy ? wdgProxy->GetRepresentationProxy() : nullptr;
  vtkFisheyeLensRepresentation* rep = repProxy
    ? vtkFisheyeLensRepresentation::SafeDownCast(repProxy->GetClientSideObject())
    : nullptr;
  // The output shown must be the one of the slice the widget is on.
  if (!rep || !rep->GetRenderer() || !this->isSelected() || !this->isWidgetVisible() ||
    !this->canApplyLive())
  {
    return false;
  }
  double world[3], bounds[6], spacing[3];
  int extent[6];
  if (!rep->GetRenderer()->IsInViewport(display[0], display[1]) ||
    !rep->DisplayToSlice(display[0], display[1], world) ||
    !this->inputGeometry(bounds, spacing, extent))
  {
    return false;
  }
  // The output point whose pixel is under the cursor (pixels extend half a spacing around it).
  int u, v, n;
  vtkFisheyeSliceFrame::GetAxes(rep->GetSliceOrientation(), u, v, n);
  for (int a : { u, v })
  {
    const double index = (world[a] - bounds[2 * a]) / spacing[a];
    const int last = extent[2 * a + 1] - extent[2 * a];
    if (!(index >= -0.5 && index <= last + 0.5))
    {
      return false;
    }
    point[a] = bounds[2 * a] + std::min(std::max(std::lround(index), 0L), long(last)) * spacing[a];
  }
  point[n] = rep->GetSlicePosition();
  return true;
}
