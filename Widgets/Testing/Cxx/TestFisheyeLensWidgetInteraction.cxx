/**
 * @file    TestFisheyeLensWidgetInteraction.cxx
 * @brief   vtkFisheyeLensWidget mouse interaction with synthetic interactor events in a real
 *          render window, on an XZ slice (px 1) and an anisotropic XY slice (px 0.25): left drags
 *          move the lens and change R / Ri by the world amounts of the motion, clamps apply,
 *          interaction events fire like vtkSphereWidget2's, and presses outside the lens, the
 *          other buttons and the wheel are not consumed.
 *
 * The scene maps 1 world unit to 4 display pixels exactly and all positions used are quarter
 * units, so display positions are integers and the expected world amounts exact; tolerance
 * 1e-6 world units.
 */

#include "FisheyeWidgetTestScene.h"

#include <cstdlib>

using FisheyeTest::Check;
using FisheyeTest::CheckNear;
using FisheyeTest::CheckPoint;
using FisheyeTest::Scene;

namespace
{
constexpr double Tol = 1e-6;

void Save(const double* c, double out[3])
{
  std::copy(c, c + 3, out);
}

void TestMove(Scene& scene, const std::string& n)
{
  vtkFisheyeLensRepresentation* rep = scene.Rep;
  double c0[3];
  Save(rep->GetCenter(), c0);
  int a[2], b[2];
  scene.Offset(c0, 3.0, 2.0, a);
  scene.Offset(c0, 10.0, -4.0, b);
  scene.Clear();
  scene.Drag(a, b, 4);
  double expect[3];
  scene.InPlane(c0, 7.0, -6.0, expect);
  CheckPoint(rep->GetCenter(), expect, Tol, n + ": move drag moves the Center by (7, -6)");
  CheckNear(rep->GetRadius(), 20.0, Tol, n + ": move keeps R");
  CheckNear(rep->GetInnerRadius(), 15.0, Tol, n + ": move keeps Ri");
  Check(scene.Starts() == 1 && scene.Ends() == 1, n + ": one Start and one End event");
  Check(scene.Interactions() == 4, n + ": one InteractionEvent per move (4)");
  Check(scene.Passed(vtkCommand::LeftButtonPressEvent) == 0, n + ": press consumed");
  Check(scene.Passed(vtkCommand::MouseMoveEvent) == 0, n + ": drag moves consumed");
  Check(scene.Passed(vtkCommand::LeftButtonReleaseEvent) == 0, n + ": release consumed");
  Check(scene.Widget->GetWidgetState() == vtkFisheyeLensWidget::Start, n + ": idle after");
  // Back to the start for the next tests.
  scene.Drag(b, a, 1);
  CheckPoint(rep->GetCenter(), c0, Tol, n + ": drag back");
}

void TestResize(Scene& scene, const std::string& n, double px)
{
  vtkFisheyeLensRepresentation* rep = scene.Rep;
  double c[3];
  Save(rep->GetCenter(), c);
  int a[2], b[2];

  // Outline along +u, 6 world units outwards: R and Ri + 6.
  scene.Offset(c, 20.0, 0.0, a);
  scene.Offset(c, 26.0, 0.0, b);
  scene.Clear();
  scene.Drag(a, b);
  CheckNear(rep->GetRadius(), 26.0, Tol, n + ": outline drag +6: R");
  CheckNear(rep->GetInnerRadius(), 21.0, Tol, n + ": outline drag +6: Ri moves with R");
  CheckPoint(rep->GetCenter(), c, Tol, n + ": outline drag keeps the Center");
  Check(scene.Starts() == 1 && scene.Interactions() == 4 && scene.Ends() == 1,
    n + ": outline drag events");

  // Outline at 45 degrees (inside the tolerance, 1 px off), radially inwards by 4: R - 4.
  const double s = 1.0 / std::sqrt(2.0);
  scene.Offset(c, 26.0 * s, 26.0 * s, a);
  double pa[3];
  rep->DisplayToSlice(a[0], a[1], pa);
  scene.Offset(c, 22.0 * s, 22.0 * s, b);
  double pb[3];
  rep->DisplayToSlice(b[0], b[1], pb);
  int u, v, nn;
  vtkFisheyeSliceFrame::GetAxes(rep->GetSliceOrientation(), u, v, nn);
  const double radial =
    std::hypot(pb[u] - c[u], pb[v] - c[v]) - std::hypot(pa[u] - c[u], pa[v] - c[v]);
  scene.Drag(a, b);
  CheckNear(
    rep->GetRadius(), 26.0 + radial, Tol, n + ": diagonal outline drag: R by the radial motion");
  CheckNear(radial, -4.0, 0.5, n + ": diagonal drag about -4 (display rounding)");

  // Tangential motion along the outline: R unchanged (to second order).
  rep->SetRadius(20.0);
  rep->SetInnerRadius(15.0);
  scene.Offset(c, 20.0, 0.0, a);
  scene.Offset(c, 20.0, 1.0, b);
  scene.Drag(a, b);
  CheckNear(rep->GetRadius(), std::hypot(20.0, 1.0), Tol, n + ": tangential drag: R = |p - c|");

  // Inner ring along -v, 3 inwards: Ri - 3 (at least R - 22 px), R kept.
  const double low = std::max(px, 20.0 - 22.0 * px);
  rep->SetRadius(20.0);
  rep->SetInnerRadius(17.0);
  scene.Offset(c, 0.0, -17.0, a);
  scene.Offset(c, 0.0, -14.0, b);
  scene.Clear();
  scene.Drag(a, b);
  CheckNear(rep->GetInnerRadius(), std::max(14.0, low), Tol, n + ": inner ring drag -3: Ri");
  CheckNear(rep->GetRadius(), 20.0, Tol, n + ": inner ring drag keeps R");
  Check(scene.Starts() == 1 && scene.Ends() == 1, n + ": inner ring drag events");

  // Clamps while dragging. Inner ring outwards past R: Ri = R.
  scene.Offset(c, rep->GetInnerRadius(), 0.0, a);
  scene.Offset(c, 30.0, 0.0, b);
  scene.Drag(a, b);
  CheckNear(rep->GetInnerRadius(), 20.0, Tol, n + ": Ri never above R");
  CheckPoint(rep->GetCenter(), c, Tol, n + ": ring drags keep the Center");
  // Inner ring far inwards: Ri = max(1 px, R - 22 px). (With Ri = R the outline wins, so grab
  // Ri 1 world unit inside R.)
  rep->SetInnerRadius(19.0);
  scene.Offset(c, 19.0, 0.0, a);
  scene.Offset(c, 0.25, 0.0, b);
  scene.Drag(a, b);
  CheckNear(rep->GetInnerRadius(), low, Tol, n + ": Ri clamped to max(1 px, R - 22 px)");
  CheckNear(rep->GetRadius(), 20.0, Tol, n + ": R kept by the Ri clamp");

  // Outline far outwards: R = 220 px, Ri moved with R then at least R - 22 px.
  rep->SetRadius(20.0);
  rep->SetInnerRadius(15.0);
  scene.Offset(c, 20.0, 0.0, a);
  scene.Offset(c, 20.0 + 300.0 * px, 0.0, b);
  scene.Drag(a, b);
  CheckNear(
    rep->GetRadius(), std::min(220.0 * px, 20.0 + 300.0 * px), Tol, n + ": R clamped to 220 px");
  if (px == 1.0)
  {
    CheckNear(rep->GetRadius(), 220.0, Tol, n + ": R = 220");
    CheckNear(rep->GetInnerRadius(), 215.0, Tol, n + ": Ri moved by the clamped 200");
  }
  // Outline far inwards: R = 2 px, Ri in [1 px, R].
  rep->SetRadius(20.0);
  rep->SetInnerRadius(15.0);
  scene.Offset(c, 20.0, 0.0, a);
  scene.Offset(c, 0.25, 0.0, b);
  scene.Drag(a, b);
  const double rMin = std::max(2.0 * px, 0.25);
  CheckNear(rep->GetRadius(), rMin, Tol, n + ": R clamped to 2 px (or the cursor distance)");
  Check(rep->GetInnerRadius() <= rep->GetRadius() + Tol, n + ": Ri <= R after the R clamp");
  Check(rep->GetInnerRadius() >= px - Tol, n + ": Ri >= 1 px after the R clamp");
  rep->SetRadius(20.0);
  rep->SetInnerRadius(15.0);
}

void TestNotConsumed(Scene& scene, const std::string& n)
{
  vtkFisheyeLensRepresentation* rep = scene.Rep;
  double c[3];
  Save(rep->GetCenter(), c);
  int inside[2], outside[2];
  scene.Offset(c, 2.0, 2.0, inside);
  scene.Offset(c, 35.0, 0.0, outside);
  scene.Clear();
  // Left press outside the lens: the camera's.
  scene.Drag(outside, inside);
  Check(scene.Passed(vtkCommand::LeftButtonPressEvent) == 1, n + ": press outside not consumed");
  Check(scene.Passed(vtkCommand::MouseMoveEvent) == 4, n + ": its moves not consumed");
  Check(scene.Passed(vtkCommand::LeftButtonReleaseEvent) == 1, n + ": its release not consumed");
  CheckPoint(rep->GetCenter(), c, 0.0, n + ": press outside does not move the lens");
  Check(scene.Starts() + scene.Interactions() + scene.Ends() == 0, n + ": no events outside");
  // Other buttons and the wheel, even inside the lens and on the outline.
  int outline[2];
  scene.Offset(c, 20.0, 0.0, outline);
  for (const int* p : { inside, outline })
  {
    for (unsigned long e : { vtkCommand::RightButtonPressEvent, vtkCommand::RightButtonReleaseEvent,
           vtkCommand::MiddleButtonPressEvent, vtkCommand::MiddleButtonReleaseEvent,
           vtkCommand::MouseWheelForwardEvent, vtkCommand::MouseWheelBackwardEvent })
    {
      scene.Mouse(e, p);
    }
    // A right drag: its moves reach the camera too.
    scene.Mouse(vtkCommand::RightButtonPressEvent, p);
    scene.Mouse(vtkCommand::MouseMoveEvent, outside);
    scene.Mouse(vtkCommand::RightButtonReleaseEvent, outside);
  }
  Check(scene.Passed(vtkCommand::RightButtonPressEvent) == 4, n + ": right press not consumed");
  Check(scene.Passed(vtkCommand::RightButtonReleaseEvent) == 4, n + ": right release not consumed");
  Check(scene.Passed(vtkCommand::MiddleButtonPressEvent) == 2, n + ": middle press not consumed");
  Check(
    scene.Passed(vtkCommand::MiddleButtonReleaseEvent) == 2, n + ": middle release not consumed");
  Check(scene.Passed(vtkCommand::MouseWheelForwardEvent) == 2, n + ": wheel forward not consumed");
  Check(scene.Passed(vtkCommand::MouseWheelBackwardEvent) == 2, n + ": wheel back not consumed");
  Check(scene.Passed(vtkCommand::MouseMoveEvent) == 6, n + ": moves without left button passed");
  CheckPoint(rep->GetCenter(), c, 0.0, n + ": other buttons do not move the lens");
  CheckNear(rep->GetRadius(), 20.0, 0.0, n + ": other buttons keep R");
  CheckNear(rep->GetInnerRadius(), 15.0, 0.0, n + ": other buttons keep Ri");
  Check(scene.Starts() + scene.Interactions() + scene.Ends() == 0, n + ": no widget events");
  // Hidden lens: a left press inside is the camera's.
  rep->LensVisibilityOff();
  scene.Clear();
  scene.Drag(inside, outside);
  Check(scene.Passed(vtkCommand::LeftButtonPressEvent) == 1, n + ": hidden lens: press passed");
  CheckPoint(rep->GetCenter(), c, 0.0, n + ": hidden lens does not move");
  rep->LensVisibilityOn();
}

// The widget in one pane of a multi-pane window (the top-left quarter, like the Orthographic
// Slice View's top pane): presses and followed moves elsewhere in the window are not its own.
void TestPane()
{
  const double phantom[6] = { 0, 95, 0, 11, 0, 95 };
  const double unit[3] = { 1, 1, 1 };
  const double topLeft[4] = { 0.0, 0.5, 0.5, 1.0 };
  Scene scene(vtkFisheyeSliceFrame::XZ, phantom, unit, 5.0, true, topLeft);
  vtkFisheyeLensRepresentation* rep = scene.Rep;
  double c[3];
  Save(rep->GetCenter(), c);
  int inside[2], moved[2];
  scene.Offset(c, 2.0, 2.0, inside);
  scene.Offset(c, 9.0, -4.0, moved);
  Check(inside[0] < Scene::Size / 2 && inside[1] > Scene::Size / 2, "pane: lens in the pane");

  // A drag in the pane moves the lens by the world amount.
  scene.Clear();
  scene.Drag(inside, moved);
  double expect[3];
  scene.InPlane(c, 7.0, -6.0, expect);
  CheckPoint(rep->GetCenter(), expect, 1e-9, "pane: drag in the pane");
  Check(scene.Passed(vtkCommand::LeftButtonPressEvent) == 0, "pane: press in the lens consumed");

  // The same display offsets in the bottom-right pane (where the 3D view would be): not ours.
  Save(rep->GetCenter(), c);
  const int elsewhere[2] = { inside[0] + Scene::Size / 2, inside[1] - Scene::Size / 2 };
  const int elsewhere2[2] = { moved[0] + Scene::Size / 2, moved[1] - Scene::Size / 2 };
  scene.Clear();
  scene.Drag(elsewhere, elsewhere2);
  CheckPoint(rep->GetCenter(), c, 0.0, "pane: drag in another pane leaves the lens");
  Check(scene.Passed(vtkCommand::LeftButtonPressEvent) == 1, "pane: press elsewhere passed on");
  Check(scene.Starts() + scene.Interactions() + scene.Ends() == 0, "pane: no events elsewhere");

  // Follow mode: O in the pane puts the lens at the cursor; moves elsewhere are not followed.
  rep->LensVisibilityOff();
  scene.Mouse(vtkCommand::MouseMoveEvent, moved);
  scene.Key("o", 'o');
  Check(scene.Widget->GetFollowCursor() == 1, "pane: O starts follow mode");
  double atCursor[3];
  scene.InPlane(c, 2.0, 2.0, atCursor); // moved = old centre + (9, -4) = c + (2, 2)
  CheckPoint(rep->GetCenter(), atCursor, 1e-9, "pane: O in the pane puts the lens at the cursor");
  Save(rep->GetCenter(), atCursor);
  scene.Mouse(vtkCommand::MouseMoveEvent, elsewhere);
  CheckPoint(rep->GetCenter(), atCursor, 0.0, "pane: a move in another pane is not followed");
  scene.Mouse(vtkCommand::MouseMoveEvent, inside);
  double followed[3];
  scene.InPlane(c, -5.0, 8.0, followed); // inside = old centre + (2, 2) = c + (2 - 7, 2 + 6)
  CheckPoint(rep->GetCenter(), followed, 1e-9, "pane: a move in the pane is followed");
  // O with the cursor in another pane: off, then on where the lens was (not at the cursor).
  scene.Mouse(vtkCommand::MouseMoveEvent, elsewhere);
  scene.Key("o", 'o');
  Check(rep->GetLensVisibility() == 0, "pane: O elsewhere turns the lens off");
  scene.Key("o", 'o');
  Check(rep->GetLensVisibility() == 1, "pane: O elsewhere turns it on again");
  CheckPoint(rep->GetCenter(), followed, 1e-9, "pane: O elsewhere keeps the lens where it was");
  // The keys work wherever the cursor is.
  const double r = rep->GetRadius();
  scene.Key("plus", '+');
  CheckNear(rep->GetRadius(), r + 10.0, 1e-9, "pane: + with the cursor in another pane");
}

void Run(int orientation, const double bounds[6], const double spacing[3], double slice, double px,
  const std::string& n)
{
  Scene scene(orientation, bounds, spacing, slice);
  CheckNear(scene.Rep->GetPixelSize(), px, 1e-12, n + ": pixel size");
  TestMove(scene, n);
  TestResize(scene, n, px);
  TestNotConsumed(scene, n);
  // The Center stays on the slice through all of it.
  int u, v, nn;
  vtkFisheyeSliceFrame::GetAxes(orientation, u, v, nn);
  CheckNear(scene.Rep->GetCenter()[nn], slice, 0.0, n + ": Center on the slice");
}
}

int main(int, char*[])
{
  const double phantom[6] = { 0, 95, 0, 11, 0, 95 };
  const double unit[3] = { 1, 1, 1 };
  Run(vtkFisheyeSliceFrame::XZ, phantom, unit, 5.0, 1.0, "XZ");
  const double bounds[6] = { 0, 50, 0, 25, 0, 20 };
  const double spacing[3] = { 0.5, 0.25, 2.0 };
  Run(vtkFisheyeSliceFrame::XY, bounds, spacing, 10.0, 0.25, "XY px 0.25");
  TestPane();
  const int failures = FisheyeTest::Failures();
  std::cout << "TestFisheyeLensWidgetInteraction: " << failures << " failure(s)" << std::endl;
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
