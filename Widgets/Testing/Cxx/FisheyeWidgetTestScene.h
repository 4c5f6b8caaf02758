/**
 * @file    FisheyeWidgetTestScene.h
 * @brief   A real render window with a parallel camera looking at a slice plane, a lens widget
 *          on it, synthetic interactor events and an event counter, for the widget tests.
 */

#ifndef FisheyeWidgetTestScene_h
#define FisheyeWidgetTestScene_h

#include "FisheyeTestUtilities.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkFisheyeLensRepresentation.h"
#include "vtkFisheyeLensWidget.h"
#include "vtkFisheyeSliceFrame.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <cmath>
#include <map>
#include <string>

namespace FisheyeTest
{
/** Counts the events an object fires (or, on an interactor, the events that reach it). */
class EventCounter : public vtkCommand
{
public:
  static EventCounter* New() { return new EventCounter; }
  void Execute(vtkObject*, unsigned long event, void*) override { ++this->Counts[event]; }
  int operator[](unsigned long event) { return this->Counts[event]; }
  void Clear() { this->Counts.clear(); }
  std::map<unsigned long, int> Counts;
};

/**
 * 400 x 400 window, 4 display pixels per world unit (parallel scale 50; fewer when the renderer
 * gets a viewport smaller than the window), camera centred on the
 * image's in-plane centre and looking at the slice plane from the normal's + side (towards -n)
 * or the - side. The lens: Center = image centre on the slice, R = 20, Ri = 15 (world units).
 */
class Scene
{
public:
  static constexpr int Size = 400;
  static constexpr double ParallelScale = 50.0;

  Scene(int orientation, const double bounds[6], const double spacing[3], double slicePosition,
    bool cameraOnPlusSide = true, const double* viewport = nullptr)
  {
    this->Window->SetSize(Size, Size);
    this->Window->AddRenderer(this->Renderer);
    if (viewport)
    {
      // One pane of a multi-pane view (as ParaView's Orthographic Slice View has).
      this->Renderer->SetViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    }
    this->Interactor->SetRenderWindow(this->Window);
    // No interactor style: the probe below stands in for the camera, so the view never moves.
    this->Interactor->SetInteractorStyle(nullptr);

    int u, v, n;
    vtkFisheyeSliceFrame::GetAxes(orientation, u, v, n);
    double focal[3], position[3], up[3] = { 0, 0, 0 };
    for (int a = 0; a < 3; ++a)
    {
      focal[a] = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
    }
    focal[n] = slicePosition;
    std::copy(focal, focal + 3, position);
    const double side = cameraOnPlusSide ? 1.0 : -1.0;
    position[n] += side * 500.0;
    up[v] = 1.0;
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(focal);
    camera->SetPosition(position);
    camera->SetViewUp(up);
    camera->SetParallelScale(ParallelScale);
    camera->SetClippingRange(1.0, 1000.0);

    this->Rep->SetSliceOrientation(orientation);
    this->Rep->SetImageSpacing(const_cast<double*>(spacing));
    this->Rep->SetSlicePosition(slicePosition);
    this->Rep->PlaceWidget(const_cast<double*>(bounds));
    this->Rep->SetRadius(20.0);
    this->Rep->SetInnerRadius(15.0);

    this->Widget->SetInteractor(this->Interactor);
    this->Widget->SetRepresentation(this->Rep);
    this->Widget->SetCurrentRenderer(this->Renderer);
    this->Widget->On();
    this->Window->Render();

    for (unsigned long e : { vtkCommand::StartInteractionEvent, vtkCommand::InteractionEvent,
           vtkCommand::EndInteractionEvent })
    {
      this->Widget->AddObserver(e, this->WidgetEvents);
    }
    // Below the widget's priority (0.5): sees only what the widget did not abort.
    for (unsigned long e : { vtkCommand::LeftButtonPressEvent, vtkCommand::LeftButtonReleaseEvent,
           vtkCommand::RightButtonPressEvent, vtkCommand::RightButtonReleaseEvent,
           vtkCommand::MiddleButtonPressEvent, vtkCommand::MiddleButtonReleaseEvent,
           vtkCommand::MouseWheelForwardEvent, vtkCommand::MouseWheelBackwardEvent,
           vtkCommand::MouseMoveEvent, vtkCommand::KeyPressEvent })
    {
      this->Interactor->AddObserver(e, this->Probe, -1.0);
    }
  }

  /** Display position of a world point (exact: the scene maps quarter units to pixels). */
  void ToDisplay(const double world[3], int display[2])
  {
    this->Renderer->SetWorldPoint(world[0], world[1], world[2], 1.0);
    this->Renderer->WorldToDisplay();
    const double* d = this->Renderer->GetDisplayPoint();
    display[0] = static_cast<int>(std::lround(d[0]));
    display[1] = static_cast<int>(std::lround(d[1]));
  }

  /** A world point on the slice: the lens centre plus (du, dv) along the slice's u and v. */
  void InPlane(const double center[3], double du, double dv, double world[3]) const
  {
    int u, v, n;
    vtkFisheyeSliceFrame::GetAxes(this->Rep->GetSliceOrientation(), u, v, n);
    std::copy(center, center + 3, world);
    world[u] += du;
    world[v] += dv;
  }

  /** Display position of centre + (du, dv). */
  void Offset(const double center[3], double du, double dv, int display[2])
  {
    double w[3];
    this->InPlane(center, du, dv, w);
    this->ToDisplay(w, display);
  }

  void Mouse(unsigned long event, const int display[2], bool control = false, bool shift = false)
  {
    this->Interactor->SetEventInformation(display[0], display[1], control, shift);
    this->Interactor->InvokeEvent(event, nullptr);
  }

  /** A left-button drag: press at a, moves in `steps` equal steps to b, release at b. */
  void Drag(const int a[2], const int b[2], int steps = 4)
  {
    this->Mouse(vtkCommand::LeftButtonPressEvent, a);
    for (int k = 1; k <= steps; ++k)
    {
      const int p[2] = { a[0] + (b[0] - a[0]) * k / steps, a[1] + (b[1] - a[1]) * k / steps };
      this->Mouse(vtkCommand::MouseMoveEvent, p);
    }
    this->Mouse(vtkCommand::LeftButtonReleaseEvent, b);
  }

  /** A key press with key symbol, key code and modifiers, at the current event position. */
  void Key(const char* keySym, char keyCode, bool control = false, bool shift = false)
  {
    this->Interactor->SetKeySym(keySym);
    this->Interactor->SetKeyCode(keyCode);
    this->Interactor->SetControlKey(control);
    this->Interactor->SetShiftKey(shift);
    this->Interactor->InvokeEvent(vtkCommand::KeyPressEvent, nullptr);
    this->Interactor->SetControlKey(0);
    this->Interactor->SetShiftKey(0);
  }

  void Clear()
  {
    this->WidgetEvents->Clear();
    this->Probe->Clear();
  }

  int Starts() { return (*this->WidgetEvents)[vtkCommand::StartInteractionEvent]; }
  int Interactions() { return (*this->WidgetEvents)[vtkCommand::InteractionEvent]; }
  int Ends() { return (*this->WidgetEvents)[vtkCommand::EndInteractionEvent]; }
  int Passed(unsigned long event) { return (*this->Probe)[event]; }

  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkFisheyeLensRepresentation> Rep;
  vtkNew<vtkFisheyeLensWidget> Widget;
  vtkNew<EventCounter> WidgetEvents;
  vtkNew<EventCounter> Probe;
};

/** Check a world point against an expected one, component by component. */
inline void CheckPoint(
  const double* got, const double expect[3], double tolerance, const std::string& what)
{
  for (int a = 0; a < 3; ++a)
  {
    CheckNear(got[a], expect[a], tolerance, what + " [" + std::to_string(a) + "]");
  }
}
}

#endif
