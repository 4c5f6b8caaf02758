#include "vtkFisheyeLensWidget.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkEvent.h"
#include "vtkFisheyeLensConstants.h"
#include "vtkFisheyeLensRepresentation.h"
#include "vtkFisheyeLensSizing.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkWidgetCallbackMapper.h"
#include "vtkWidgetEvent.h"

#include <cmath>
#include <cstring>

vtkStandardNewMacro(vtkFisheyeLensWidget);

//------------------------------------------------------------------------------
vtkFisheyeLensWidget::vtkFisheyeLensWidget()
{
  this->CallbackMapper->SetCallbackMethod(vtkCommand::LeftButtonPressEvent, vtkWidgetEvent::Select,
    this, vtkFisheyeLensWidget::SelectAction);
  this->CallbackMapper->SetCallbackMethod(vtkCommand::LeftButtonReleaseEvent,
    vtkWidgetEvent::EndSelect, this, vtkFisheyeLensWidget::EndSelectAction);
  this->CallbackMapper->SetCallbackMethod(
    vtkCommand::MouseMoveEvent, vtkWidgetEvent::Move, this, vtkFisheyeLensWidget::MoveAction);
  // Every key press (any modifier, key code and key symbol); the action picks its keys.
  this->CallbackMapper->SetCallbackMethod(vtkCommand::KeyPressEvent, vtkEvent::AnyModifier, 0, 0,
    nullptr, vtkWidgetEvent::ModifyEvent, this, vtkFisheyeLensWidget::KeyPressAction);
}

//------------------------------------------------------------------------------
vtkFisheyeLensWidget::~vtkFisheyeLensWidget() = default;

//------------------------------------------------------------------------------
void vtkFisheyeLensWidget::SetRepresentation(vtkFisheyeLensRepresentation* representation)
{
  this->Superclass::SetWidgetRepresentation(representation);
}

//------------------------------------------------------------------------------
vtkFisheyeLensRepresentation* vtkFisheyeLensWidget::GetLensRepresentation()
{
  return vtkFisheyeLensRepresentation::SafeDownCast(this->WidgetRep);
}

//------------------------------------------------------------------------------
void vtkFisheyeLensWidget::CreateDefaultRepresentation()
{
  if (!this->WidgetRep)
  {
    this->WidgetRep = vtkFisheyeLensRepresentation::New();
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeLensWidget::SetLensEnabled(vtkTypeBool enabled)
{
  this->CreateDefaultRepresentation();
  vtkFisheyeLensRepresentation* rep = this->GetLensRepresentation();
  if (!rep)
  {
    return;
  }
  rep->SetLensVisibility(enabled ? 1 : 0);
  if (!enabled)
  {
    this->SetFollowCursor(0);
  }
}

//------------------------------------------------------------------------------
vtkTypeBool vtkFisheyeLensWidget::GetLensEnabled()
{
  vtkFisheyeLensRepresentation* rep = this->GetLensRepresentation();
  return rep ? rep->GetLensVisibility() : 0;
}

//------------------------------------------------------------------------------
void vtkFisheyeLensWidget::FireSingleChange()
{
  if (this->FollowStroke)
  {
    this->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  }
  else
  {
    this->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
    this->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
    this->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  }
  this->Render();
}

//------------------------------------------------------------------------------
void vtkFisheyeLensWidget::ContinueFollowStroke()
{
  if (!this->FollowStroke)
  {
    this->FollowStroke = true;
    this->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
  }
  this->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  this->Render();
}

//------------------------------------------------------------------------------
void vtkFisheyeLensWidget::EndFollowStroke()
{
  if (this->FollowStroke)
  {
    this->FollowStroke = false;
    this->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeLensWidget::SetFollowCursor(vtkTypeBool follow)
{
  follow = follow ? 1 : 0;
  if (this->FollowCursor == follow)
  {
    return;
  }
  this->FollowCursor = follow;
  if (!follow)
  {
    this->EndFollowStroke();
  }
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFisheyeLensWidget::SetEnabled(int enabling)
{
  if (!enabling)
  {
    this->SetFollowCursor(0);
  }
  this->Superclass::SetEnabled(enabling);
}

//------------------------------------------------------------------------------
bool vtkFisheyeLensWidget::IsEventInLensViewport()
{
  if (!this->Interactor)
  {
    return false;
  }
  const int* pos = this->Interactor->GetEventPosition();
  return !this->CurrentRenderer || this->CurrentRenderer->IsInViewport(pos[0], pos[1]) != 0;
}

//------------------------------------------------------------------------------
bool vtkFisheyeLensWidget::MoveLensToCursor()
{
  vtkFisheyeLensRepresentation* rep = this->GetLensRepresentation();
  if (!rep || !this->Interactor)
  {
    return false;
  }
  const int* pos = this->Interactor->GetEventPosition();
  double world[3];
  if (!rep->DisplayToSlice(pos[0], pos[1], world))
  {
    return false;
  }
  rep->SetCenter(world);
  return true;
}

//------------------------------------------------------------------------------
void vtkFisheyeLensWidget::SelectAction(vtkAbstractWidget* w)
{
  vtkFisheyeLensWidget* self = static_cast<vtkFisheyeLensWidget*>(w);
  vtkFisheyeLensRepresentation* rep = self->GetLensRepresentation();
  if (!rep || !rep->GetLensVisibility() || !self->IsEventInLensViewport())
  {
    return;
  }
  // A click while following drops the lens under the cursor.
  if (self->FollowCursor)
  {
    if (self->MoveLensToCursor())
    {
      self->ContinueFollowStroke();
    }
    self->SetFollowCursor(0);
  }
  const int X = self->Interactor->GetEventPosition()[0];
  const int Y = self->Interactor->GetEventPosition()[1];
  if (rep->ComputeInteractionState(X, Y) == vtkFisheyeLensRepresentation::Outside)
  {
    return;
  }
  self->WidgetState = vtkFisheyeLensWidget::Active;
  self->GrabFocus(self->EventCallbackCommand);
  double e[2] = { static_cast<double>(X), static_cast<double>(Y) };
  rep->StartWidgetInteraction(e);
  self->EventCallbackCommand->SetAbortFlag(1);
  self->StartInteraction();
  self->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
}

//------------------------------------------------------------------------------
void vtkFisheyeLensWidget::MoveAction(vtkAbstractWidget* w)
{
  vtkFisheyeLensWidget* self = static_cast<vtkFisheyeLensWidget*>(w);
  vtkFisheyeLensRepresentation* rep = self->GetLensRepresentation();
  if (!rep)
  {
    return;
  }
  if (self->WidgetState == vtkFisheyeLensWidget::Active)
  {
    const int* pos = self->Interactor->GetEventPosition();
    double e[2] = { static_cast<double>(pos[0]), static_cast<double>(pos[1]) };
    rep->WidgetInteraction(e);
    self->EventCallbackCommand->SetAbortFlag(1);
    self->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
    self->Render();
    return;
  }
  // Follow mode: move the lens but leave the event to the camera too.
  if (self->FollowCursor && rep->GetLensVisibility() && self->IsEventInLensViewport() &&
    self->MoveLensToCursor())
  {
    self->ContinueFollowStroke();
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeLensWidget::EndSelectAction(vtkAbstractWidget* w)
{
  vtkFisheyeLensWidget* self = static_cast<vtkFisheyeLensWidget*>(w);
  if (self->WidgetState != vtkFisheyeLensWidget::Active)
  {
    return;
  }
  vtkFisheyeLensRepresentation* rep = self->GetLensRepresentation();
  const int* pos = self->Interactor->GetEventPosition();
  double e[2] = { static_cast<double>(pos[0]), static_cast<double>(pos[1]) };
  if (rep)
  {
    rep->EndWidgetInteraction(e);
    rep->SetInteractionState(vtkFisheyeLensRepresentation::Outside);
  }
  self->WidgetState = vtkFisheyeLensWidget::Start;
  self->ReleaseFocus();
  self->EventCallbackCommand->SetAbortFlag(1);
  self->EndInteraction();
  self->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  self->Render();
}

//------------------------------------------------------------------------------
void vtkFisheyeLensWidget::KeyPressAction(vtkAbstractWidget* w)
{
  vtkFisheyeLensWidget* self = static_cast<vtkFisheyeLensWidget*>(w);
  vtkFisheyeLensRepresentation* rep = self->GetLensRepresentation();
  vtkRenderWindowInteractor* iren = self->Interactor;
  if (!rep || !iren || self->WidgetState == vtkFisheyeLensWidget::Active)
  {
    return;
  }
  const char* keySym = iren->GetKeySym();
  const int keyCode = iren->GetKeyCode();
  const bool control = iren->GetControlKey() != 0;
  const bool shift = iren->GetShiftKey() != 0;

  const bool isO = (keySym && (std::strcmp(keySym, "o") == 0 || std::strcmp(keySym, "O") == 0)) ||
    ((!keySym || !*keySym) && (keyCode == 'o' || keyCode == 'O'));
  if (isO && !control)
  {
    if (rep->GetLensVisibility())
    {
      rep->SetLensVisibility(0);
      self->EventCallbackCommand->SetAbortFlag(1);
      if (self->FollowStroke)
      {
        // The last change of the followed stroke, which then ends.
        self->FireSingleChange();
        self->SetFollowCursor(0);
        return;
      }
      self->FollowCursor = 0;
    }
    else
    {
      if (self->IsEventInLensViewport())
      {
        self->MoveLensToCursor();
      }
      rep->SetLensVisibility(1);
      self->SetFollowCursor(1);
    }
    self->EventCallbackCommand->SetAbortFlag(1);
    self->FireSingleChange();
    return;
  }

  const vtkFisheyeLensSizing::Action action =
    vtkFisheyeLensSizing::GetKeyAction(keySym, keyCode, control, shift);
  if (action == vtkFisheyeLensSizing::NoAction || !rep->GetLensVisibility())
  {
    return;
  }
  // The key is the lens'; a key at a clamp changes nothing and fires nothing.
  self->EventCallbackCommand->SetAbortFlag(1);
  vtkFisheyeLensSizing sizing(
    rep->GetPixelSize(), rep->GetRadius(), rep->GetInnerRadius(), rep->GetProfile());
  const bool radial = vtkFisheyeLensConstants::IsRadialProfile(rep->GetProfile());
  if (radial)
  {
    sizing.SetMagnification(rep->GetMagnification());
  }
  const double noise = 1e-9 * sizing.GetPixelSize();
  const bool clampedNow = std::abs(sizing.GetRadius() - rep->GetRadius()) > noise ||
    std::abs(sizing.GetInnerRadius() - rep->GetInnerRadius()) > noise ||
    (radial && sizing.GetMagnification() != rep->GetMagnification());
  if (sizing.Apply(action) || clampedNow)
  {
    rep->SetRadius(sizing.GetRadius());
    rep->SetInnerRadius(sizing.GetInnerRadius());
    if (radial)
    {
      rep->SetMagnification(sizing.GetMagnification());
    }
    self->FireSingleChange();
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeLensWidget::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "WidgetState: " << (this->WidgetState == Active ? "Active" : "Start") << "\n";
  os << indent << "FollowCursor: " << (this->FollowCursor ? "On" : "Off") << "\n";
  os << indent << "FollowStroke: " << (this->FollowStroke ? "On" : "Off") << "\n";
}
