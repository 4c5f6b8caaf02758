/**
 * @file    TestFisheyeLensWidgetKeys.cxx
 * @brief   vtkFisheyeLensWidget keys through real interactor key events (SetKeySym / SetKeyCode /
 *          SetControlKey / SetShiftKey, then KeyPressEvent): every '+' / '-' / Ctrl variant on the
 *          main keyboard and the keypad, every clamp and the 1 px steps below 10 px, the events
 *          fired, follow-cursor mode (O) with the lens following mouse moves, settings kept
 *          across toggles, and a vtkFisheyeSliceFilter following the widget through its events;
 *          the radial profiles' keys (Ctrl +/- scale Magnification by 1.25 within [1, 16],
 *          + / - change Radius with the flat top moving along within [1, R - 1] px).
 */

#include "FisheyeWidgetTestScene.h"

#include "vtkFisheyeLensConstants.h"
#include "vtkFisheyeSliceFilter.h"

#include <cstdlib>
#include <sstream>
#include <vector>

using FisheyeTest::Check;
using FisheyeTest::CheckNear;
using FisheyeTest::CheckPoint;
using FisheyeTest::Scene;

namespace
{
constexpr double Tol = 1e-9;

// Press a key n times; return the (R, Ri) after each press, in pixels.
std::vector<std::pair<double, double>> Press(
  Scene& scene, const char* keySym, char keyCode, bool control, bool shift, int n, double px)
{
  std::vector<std::pair<double, double>> values;
  for (int k = 0; k < n; ++k)
  {
    scene.Key(keySym, keyCode, control, shift);
    values.emplace_back(scene.Rep->GetRadius() / px, scene.Rep->GetInnerRadius() / px);
  }
  return values;
}

void SetRadii(Scene& scene, double r, double ri, double px)
{
  scene.Rep->SetRadius(r * px);
  scene.Rep->SetInnerRadius(ri * px);
  scene.Clear();
}

void TestEveryKey(Scene& scene, double px, const std::string& n)
{
  struct Case
  {
    const char* keySym;
    char keyCode;
    bool control, shift;
    double dR, dRi;
    const char* what;
  };
  const Case cases[] = {
    { "plus", '+', false, true, 10, 10, "plus (Shift =)" },
    { "plus", '+', false, false, 10, 10, "plus without Shift (other layouts)" },
    { "KP_Add", '+', false, false, 10, 10, "keypad +" },
    { "equal", '=', false, true, 10, 10, "Shift + equal" },
    { nullptr, '+', false, false, 10, 10, "key code '+' only" },
    { "minus", '-', false, false, -10, -10, "minus" },
    { "KP_Subtract", '-', false, false, -10, -10, "keypad -" },
    { nullptr, '-', false, false, -10, -10, "key code '-' only" },
    { "plus", '+', true, true, 0, -2, "Ctrl plus" },
    { "KP_Add", 0, true, false, 0, -2, "Ctrl keypad +" },
    { "equal", '=', true, true, 0, -2, "Ctrl Shift equal" },
    { "minus", '-', true, false, 0, 2, "Ctrl minus" },
    { "KP_Subtract", 0, true, false, 0, 2, "Ctrl keypad -" },
  };
  for (const Case& c : cases)
  {
    SetRadii(scene, 80, 70, px);
    scene.Key(c.keySym, c.keyCode, c.control, c.shift);
    const std::string name = n + ": " + c.what;
    CheckNear(scene.Rep->GetRadius() / px, 80 + c.dR, Tol, name + ": R px");
    CheckNear(scene.Rep->GetInnerRadius() / px, 70 + c.dRi, Tol, name + ": Ri px");
    Check(scene.Passed(vtkCommand::KeyPressEvent) == 0, name + ": key consumed");
    Check(scene.Starts() == 1 && scene.Interactions() == 1 && scene.Ends() == 1,
      name + ": Start, Interaction, End once");
  }
  // Keys that are not the lens': passed on, nothing changes.
  struct Other
  {
    const char* keySym;
    char keyCode;
    bool control, shift;
  };
  for (const Other& o : { Other{ "equal", '=', false, false }, Other{ "a", 'a', false, false },
         Other{ "r", 'r', false, false }, Other{ "o", 15, true, false },
         Other{ "KP_Multiply", '*', false, false } })
  {
    SetRadii(scene, 80, 70, px);
    const vtkTypeBool on = scene.Widget->GetLensEnabled();
    scene.Key(o.keySym, o.keyCode, o.control, o.shift);
    const std::string name = n + ": other key " + o.keySym + (o.control ? " (Ctrl)" : "");
    Check(scene.Passed(vtkCommand::KeyPressEvent) == 1, name + ": passed on");
    CheckNear(scene.Rep->GetRadius() / px, 80, Tol, name + ": R kept");
    CheckNear(scene.Rep->GetInnerRadius() / px, 70, Tol, name + ": Ri kept");
    Check(scene.Widget->GetLensEnabled() == on, name + ": lens state kept");
    Check(scene.Starts() + scene.Interactions() + scene.Ends() == 0, name + ": no events");
  }
}

void CheckSequence(const std::vector<std::pair<double, double>>& got,
  const std::vector<double>& expectR, const std::vector<double>& expectRi, const std::string& n)
{
  if (!Check(got.size() == expectR.size() && got.size() == expectRi.size(), n + ": size"))
  {
    return;
  }
  for (size_t k = 0; k < got.size(); ++k)
  {
    CheckNear(got[k].first, expectR[k], Tol, n + ": R after press " + std::to_string(k + 1));
    CheckNear(got[k].second, expectRi[k], Tol, n + ": Ri after press " + std::to_string(k + 1));
  }
}

void TestClamps(Scene& scene, double px, const std::string& n)
{
  // '+' from 2 px: 1 px steps to 10, 10 px steps to 220, then four presses at the clamp.
  SetRadii(scene, 2, 1, px);
  std::vector<double> r, ri;
  for (double x = 3; x <= 10; ++x)
  {
    r.push_back(x);
  }
  for (double x = 20; x <= 220; x += 10)
  {
    r.push_back(x);
  }
  const size_t effective = r.size();
  for (int k = 0; k < 4; ++k)
  {
    r.push_back(220);
  }
  for (double x : r)
  {
    ri.push_back(x - 1);
  }
  CheckSequence(Press(scene, "plus", '+', false, true, static_cast<int>(r.size()), px), r, ri,
    n + ": '+' to the 220 px clamp");
  Check(
    scene.Starts() == static_cast<int>(effective) && scene.Ends() == static_cast<int>(effective),
    n + ": events only for effective presses");
  Check(scene.Passed(vtkCommand::KeyPressEvent) == 0, n + ": presses at the clamp consumed");

  // '-' from 220 px: 10 px steps to 10, 1 px steps to 2, then the clamp. Ri follows (R - 1).
  r.clear();
  ri.clear();
  for (double x = 210; x >= 10; x -= 10)
  {
    r.push_back(x);
  }
  for (double x = 9; x >= 2; --x)
  {
    r.push_back(x);
  }
  r.push_back(2);
  r.push_back(2);
  for (double x : r)
  {
    ri.push_back(x - 1);
  }
  CheckSequence(Press(scene, "KP_Subtract", '-', false, false, static_cast<int>(r.size()), px), r,
    ri, n + ": keypad '-' to the 2 px clamp");

  // Ctrl '+' from 80 / 70: 2 px steps to R - 22 = 58, then the clamp; Ctrl '-' back up to R.
  SetRadii(scene, 80, 70, px);
  CheckSequence(Press(scene, "plus", '+', true, true, 8, px), std::vector<double>(8, 80),
    { 68, 66, 64, 62, 60, 58, 58, 58 }, n + ": Ctrl '+' to R - 22");
  CheckSequence(Press(scene, "minus", '-', true, false, 13, px), std::vector<double>(13, 80),
    { 60, 62, 64, 66, 68, 70, 72, 74, 76, 78, 80, 80, 80 }, n + ": Ctrl '-' to R");

  // Below 10 px: R = 10, Ctrl '+' in 1 px steps to 1 px, Ctrl '-' in 1 px steps back to 10.
  SetRadii(scene, 10, 10, px);
  CheckSequence(Press(scene, "KP_Add", '+', true, false, 10, px), std::vector<double>(10, 10),
    { 9, 8, 7, 6, 5, 4, 3, 2, 1, 1 }, n + ": Ctrl '+' at R = 10 px");
  CheckSequence(Press(scene, "KP_Subtract", '-', true, false, 10, px), std::vector<double>(10, 10),
    { 2, 3, 4, 5, 6, 7, 8, 9, 10, 10 }, n + ": Ctrl '-' at R = 10 px");
  // R = 20: Ri 2 px steps above 10, stops at 10, then 1 px steps.
  SetRadii(scene, 20, 13, px);
  CheckSequence(Press(scene, "plus", '+', true, true, 4, px), std::vector<double>(4, 20),
    { 11, 10, 9, 8 }, n + ": Ctrl '+' across Ri = 10 px");
  // The 10 px boundary of R: '-' from 15 stops at 10, '+' from 9.5 stops at 10.
  SetRadii(scene, 15, 12, px);
  CheckSequence(Press(scene, "minus", '-', false, false, 2, px), { 10, 9 }, { 7, 6 },
    n + ": '-' from 15 px: 10, then 9");
  SetRadii(scene, 9.5, 9, px);
  CheckSequence(Press(scene, "plus", '+', false, true, 2, px), { 10, 20 }, { 9.5, 19.5 },
    n + ": '+' from 9.5 px: 10, then 20");
  // Values outside the ranges (set by a panel) are brought into range by the next key.
  SetRadii(scene, 300, 100, px);
  scene.Key("plus", '+', false, true);
  CheckNear(scene.Rep->GetRadius() / px, 220, Tol, n + ": out-of-range R clamped by a key");
  CheckNear(scene.Rep->GetInnerRadius() / px, 198, Tol, n + ": out-of-range Ri clamped by a key");
  Check(scene.Ends() == 1, n + ": the clamping key fires the events");

  // Lens off: the keys are not the lens'.
  SetRadii(scene, 80, 70, px);
  scene.Widget->SetLensEnabled(0);
  scene.Key("plus", '+', false, true);
  scene.Key("plus", '+', true, true);
  Check(scene.Passed(vtkCommand::KeyPressEvent) == 2, n + ": lens off: keys passed on");
  CheckNear(scene.Rep->GetRadius() / px, 80, Tol, n + ": lens off: R kept");
  CheckNear(scene.Rep->GetInnerRadius() / px, 70, Tol, n + ": lens off: Ri kept");
  scene.Widget->SetLensEnabled(1);
}

// A filter following the widget the way ParaView's property links do: on EndInteractionEvent.
class FilterLink : public vtkCommand
{
public:
  static FilterLink* New() { return new FilterLink; }
  void Execute(vtkObject*, unsigned long, void*) override
  {
    this->Filter->SetLensEnabled(this->Rep->GetLensVisibility());
    this->Filter->SetCenter(this->Rep->GetCenter());
    this->Filter->SetRadius(this->Rep->GetRadius());
    this->Filter->SetInnerRadius(this->Rep->GetInnerRadius());
  }
  vtkFisheyeSliceFilter* Filter = nullptr;
  vtkFisheyeLensRepresentation* Rep = nullptr;
};

void TestFollowCursor(Scene& scene, double px, const std::string& n)
{
  vtkFisheyeLensRepresentation* rep = scene.Rep;
  vtkFisheyeLensWidget* widget = scene.Widget;
  vtkNew<vtkFisheyeSliceFilter> filter;
  vtkNew<FilterLink> link;
  link->Filter = filter;
  link->Rep = rep;
  // ParaView's panel follows the lens live on every InteractionEvent.
  widget->AddObserver(vtkCommand::InteractionEvent, link);

  SetRadii(scene, 40, 30, px);
  widget->SetLensEnabled(0);
  Check(!widget->GetFollowCursor(), n + ": follow off by default");
  double c0[3];
  std::copy(rep->GetCenter(), rep->GetCenter() + 3, c0);
  int p1[2], p2[2], p3[2], p4[2], p5[2];
  scene.Offset(c0, -10.0, 5.0, p1);
  scene.Offset(c0, 12.5, -7.25, p2);
  scene.Offset(c0, 3.0, 3.0, p3);
  scene.Offset(c0, -4.0, -6.0, p4);
  scene.Offset(c0, 1.0, -2.0, p5);
  double w1[3], w2[3], w3[3], w4[3], w5[3];
  scene.InPlane(c0, -10.0, 5.0, w1);
  scene.InPlane(c0, 12.5, -7.25, w2);
  scene.InPlane(c0, 3.0, 3.0, w3);
  scene.InPlane(c0, -4.0, -6.0, w4);
  scene.InPlane(c0, 1.0, -2.0, w5);

  // Lens off: a mouse move changes nothing and passes.
  scene.Clear();
  scene.Mouse(vtkCommand::MouseMoveEvent, p1);
  CheckPoint(rep->GetCenter(), c0, 0.0, n + ": lens off: move does not follow");
  Check(scene.Passed(vtkCommand::MouseMoveEvent) == 1, n + ": lens off: move passed");

  // O: on at the cursor, following.
  scene.Clear();
  scene.Key("o", 'o');
  Check(widget->GetLensEnabled() && rep->GetLensVisibility(), n + ": 'o' turns the lens on");
  Check(widget->GetFollowCursor(), n + ": 'o' starts follow mode");
  CheckPoint(rep->GetCenter(), w1, Tol, n + ": 'o' puts the lens at the cursor");
  Check(scene.Starts() == 1 && scene.Interactions() == 1 && scene.Ends() == 1, n + ": 'o' events");
  Check(scene.Passed(vtkCommand::KeyPressEvent) == 0, n + ": 'o' consumed");
  Check(filter->GetLensEnabled() == 1, n + ": filter LensEnabled follows 'o' (on)");
  CheckPoint(filter->GetCenter(), w1, Tol, n + ": filter Center follows 'o'");

  // Following: moves without a button move the lens, and still reach the camera. The moves are
  // one stroke: Start with the first, one InteractionEvent per move, End when following ends.
  scene.Clear();
  scene.Mouse(vtkCommand::MouseMoveEvent, p2);
  CheckPoint(rep->GetCenter(), w2, Tol, n + ": the lens follows the mouse");
  Check(scene.Passed(vtkCommand::MouseMoveEvent) == 1, n + ": followed move passed to the camera");
  Check(scene.Starts() == 1 && scene.Interactions() == 1 && scene.Ends() == 0,
    n + ": the first followed move starts a stroke");
  Check(widget->GetFollowStroke(), n + ": followed stroke under way");
  CheckPoint(filter->GetCenter(), w2, Tol, n + ": filter Center follows the mouse");
  scene.Mouse(vtkCommand::MouseMoveEvent, p3);
  scene.Mouse(vtkCommand::MouseMoveEvent, p2);
  Check(scene.Starts() == 1 && scene.Interactions() == 3 && scene.Ends() == 0,
    n + ": one InteractionEvent per further followed move, no new stroke");
  // Keys work while following, as changes of the stroke.
  scene.Key("KP_Add", '+');
  CheckNear(rep->GetRadius() / px, 50, Tol, n + ": '+' while following");
  scene.Key("KP_Add", '+', true);
  CheckNear(rep->GetInnerRadius() / px, 38, Tol, n + ": Ctrl '+' while following");
  CheckNear(filter->GetRadius() / px, 50, Tol, n + ": filter R follows the keys");
  CheckNear(filter->GetInnerRadius() / px, 38, Tol, n + ": filter Ri follows the keys");
  Check(scene.Starts() == 1 && scene.Interactions() == 5 && scene.Ends() == 0,
    n + ": keys while following belong to the stroke");

  // 'O' (upper case, Shift): off; the lens stays put and keeps its settings; the stroke ends.
  scene.Clear();
  scene.Key("O", 'O', false, true);
  Check(!widget->GetLensEnabled() && !rep->GetLensVisibility(), n + ": 'O' turns the lens off");
  Check(!widget->GetFollowCursor(), n + ": 'O' ends follow mode");
  Check(scene.Starts() == 0 && scene.Interactions() == 1 && scene.Ends() == 1,
    n + ": 'O' is the stroke's last change and ends it");
  Check(!widget->GetFollowStroke(), n + ": no stroke after 'O'");
  Check(filter->GetLensEnabled() == 0, n + ": filter LensEnabled follows 'O' (off)");
  scene.Mouse(vtkCommand::MouseMoveEvent, p3);
  CheckPoint(rep->GetCenter(), w2, Tol, n + ": lens off: no following");
  CheckNear(rep->GetRadius() / px, 50, Tol, n + ": R kept while off");
  CheckNear(rep->GetInnerRadius() / px, 38, Tol, n + ": Ri kept while off");

  // 'o' again: on at the new cursor with the same settings.
  scene.Key("o", 'o');
  CheckPoint(rep->GetCenter(), w3, Tol, n + ": on again at the cursor");
  CheckNear(rep->GetRadius() / px, 50, Tol, n + ": R survives toggling");
  CheckNear(rep->GetInnerRadius() / px, 38, Tol, n + ": Ri survives toggling");
  Check(filter->GetLensEnabled() == 1, n + ": filter on again");
  // Key code only (no key symbol).
  scene.Key(nullptr, 'o');
  Check(!widget->GetLensEnabled(), n + ": key code 'o' toggles off");
  scene.Key(nullptr, 'O');
  Check(widget->GetLensEnabled() && widget->GetFollowCursor(), n + ": key code 'O' toggles on");

  // A left press while following drops the lens there (ending the followed stroke); the drag
  // then moves it as a stroke of its own.
  scene.Mouse(vtkCommand::MouseMoveEvent, p4);
  CheckPoint(rep->GetCenter(), w4, Tol, n + ": following to p4");
  scene.Clear();
  scene.Drag(p4, p5, 2);
  Check(!widget->GetFollowCursor(), n + ": left press ends follow mode");
  Check(scene.Starts() == 1 && scene.Ends() == 2,
    n + ": the drop ends the followed stroke, the drag is one");
  Check(widget->GetLensEnabled(), n + ": the lens stays on after the drop");
  CheckPoint(rep->GetCenter(), w5, Tol, n + ": the drop's drag moves the lens");
  Check(scene.Passed(vtkCommand::LeftButtonPressEvent) == 0, n + ": the drop press consumed");
  scene.Mouse(vtkCommand::MouseMoveEvent, p1);
  CheckPoint(rep->GetCenter(), w5, Tol, n + ": no following after the drop");
  // 'o' now turns it off (the lens was on).
  scene.Key("o", 'o');
  Check(!widget->GetLensEnabled() && !widget->GetFollowCursor(), n + ": 'o' after the drop: off");

  // Programmatic control.
  widget->SetLensEnabled(1);
  widget->FollowCursorOn();
  scene.Clear();
  scene.Mouse(vtkCommand::MouseMoveEvent, p2);
  widget->SetLensEnabled(0);
  Check(!widget->GetFollowCursor(), n + ": SetLensEnabled(0) ends follow mode");
  Check(scene.Starts() == 1 && scene.Ends() == 1 && !widget->GetFollowStroke(),
    n + ": SetLensEnabled(0) ends the followed stroke");
  widget->SetLensEnabled(1);
  widget->FollowCursorOn();
  scene.Mouse(vtkCommand::MouseMoveEvent, p3);
  scene.Clear();
  widget->SetEnabled(0);
  Check(scene.Ends() == 1 && !widget->GetFollowStroke() && !widget->GetFollowCursor(),
    n + ": disabling the widget ends the followed stroke");
  widget->SetEnabled(1);
  widget->SetLensEnabled(1);
  widget->RemoveObserver(link);
}

void TestRadialKeys(Scene& scene, double px, const std::string& n)
{
  vtkFisheyeLensRepresentation* rep = scene.Rep;
  for (int profile : { vtkFisheyeLensConstants::PROFILE_LINEAR,
         vtkFisheyeLensConstants::PROFILE_GAUSSIAN, vtkFisheyeLensConstants::PROFILE_SARKAR_BROWN })
  {
    const std::string name = n + " " + vtkFisheyeLensConstants::GetProfileName(profile);
    rep->SetProfile(profile);
    rep->SetMagnification(2.0);
    SetRadii(scene, 80, 70, px);
    struct Case
    {
      const char* keySym;
      char keyCode;
      bool control, shift;
      double factor;
      const char* what;
    };
    const Case cases[] = {
      { "plus", '+', true, true, 1.25, "Ctrl plus" },
      { "KP_Add", 0, true, false, 1.25, "Ctrl keypad +" },
      { "equal", '=', true, true, 1.25, "Ctrl Shift equal" },
      { "minus", '-', true, false, 0.8, "Ctrl minus" },
      { "KP_Subtract", 0, true, false, 0.8, "Ctrl keypad -" },
    };
    for (const Case& c : cases)
    {
      rep->SetMagnification(2.0);
      SetRadii(scene, 80, 70, px);
      scene.Key(c.keySym, c.keyCode, c.control, c.shift);
      const std::string w = name + ": " + c.what;
      CheckNear(rep->GetMagnification(), 2.0 * c.factor, 1e-12, w + ": Magnification");
      CheckNear(rep->GetRadius() / px, 80, Tol, w + ": R kept");
      CheckNear(rep->GetInnerRadius() / px, 70, Tol, w + ": Ri kept");
      Check(scene.Passed(vtkCommand::KeyPressEvent) == 0, w + ": key consumed");
      Check(scene.Starts() == 1 && scene.Interactions() == 1 && scene.Ends() == 1,
        w + ": Start, Interaction, End once");
    }
    // At the ends of [1, 16]: a partial step, then nothing (no events).
    rep->SetMagnification(15.0);
    scene.Clear();
    scene.Key("plus", '+', true, true);
    CheckNear(rep->GetMagnification(), 16.0, 0.0, name + ": Ctrl + at 15 stops at 16");
    scene.Clear();
    scene.Key("plus", '+', true, true);
    CheckNear(rep->GetMagnification(), 16.0, 0.0, name + ": Ctrl + at 16: 16");
    Check(scene.Starts() + scene.Interactions() + scene.Ends() == 0, name + ": at 16 no events");
    Check(scene.Passed(vtkCommand::KeyPressEvent) == 0, name + ": at 16 the key is still taken");
    rep->SetMagnification(1.0);
    scene.Clear();
    scene.Key("minus", '-', true, false);
    CheckNear(rep->GetMagnification(), 1.0, 0.0, name + ": Ctrl - at 1: 1");
    Check(scene.Starts() + scene.Interactions() + scene.Ends() == 0, name + ": at 1 no events");
    // A magnification out of range (from Python, say) is clamped by the next key.
    rep->SetMagnification(40.0);
    scene.Clear();
    scene.Key("plus", '+', true, true);
    CheckNear(rep->GetMagnification(), 16.0, 0.0, name + ": M 40 clamped to 16 by a key");
    Check(scene.Ends() == 1, name + ": the clamp is a change");
    // + / - : Radius steps, the flat top moves along, Magnification kept.
    rep->SetMagnification(3.0);
    SetRadii(scene, 80, 70, px);
    scene.Key("plus", '+', false, true);
    CheckNear(rep->GetRadius() / px, 90, Tol, name + ": + R");
    CheckNear(rep->GetInnerRadius() / px, 80, Tol, name + ": + Ri moves along");
    CheckNear(rep->GetMagnification(), 3.0, 0.0, name + ": + keeps M");
    scene.Key("minus", '-', false, false);
    scene.Key("minus", '-', false, false);
    CheckNear(rep->GetRadius() / px, 70, Tol, name + ": - - R");
    CheckNear(rep->GetInnerRadius() / px, 60, Tol, name + ": - - Ri");
    // Ri = R (the thesis allows it) is taken one pixel in by the next key.
    SetRadii(scene, 80, 80, px);
    scene.Key("plus", '+', false, true);
    CheckNear(rep->GetRadius() / px, 90, Tol, name + ": + from Ri = R: R");
    CheckNear(rep->GetInnerRadius() / px, 89, Tol, name + ": + from Ri = R: Ri = R - 1");
    // A small flat top (below the thesis' R - 22) is kept.
    SetRadii(scene, 100, 10, px);
    scene.Key("plus", '+', false, true);
    CheckNear(rep->GetInnerRadius() / px, 20, Tol, name + ": + with Ri 10: Ri 20 (thesis: 88)");
  }
  // Thesis TPS: Ctrl keys change Ri, never Magnification.
  rep->SetProfile(vtkFisheyeLensConstants::PROFILE_THESIS_TPS);
  rep->SetMagnification(3.0);
  SetRadii(scene, 80, 70, px);
  scene.Key("plus", '+', true, true);
  CheckNear(rep->GetInnerRadius() / px, 68, Tol, n + " thesis: Ctrl + Ri - 2 px");
  CheckNear(rep->GetMagnification(), 3.0, 0.0, n + " thesis: Ctrl + keeps Magnification");
  rep->SetMagnification(2.0);
  SetRadii(scene, 80, 70, px);
}
}

int main(int, char*[])
{
  const double phantom[6] = { 0, 95, 0, 11, 0, 95 };
  const double unit[3] = { 1, 1, 1 };
  {
    Scene xz(vtkFisheyeSliceFrame::XZ, phantom, unit, 5.0);
    TestEveryKey(xz, 1.0, "XZ");
    TestClamps(xz, 1.0, "XZ");
    TestFollowCursor(xz, 1.0, "XZ");
    TestRadialKeys(xz, 1.0, "XZ");
  }
  {
    const double bounds[6] = { 0, 50, 0, 25, 0, 20 };
    const double spacing[3] = { 0.5, 0.25, 2.0 };
    Scene xy(vtkFisheyeSliceFrame::XY, bounds, spacing, 10.0);
    TestEveryKey(xy, 0.25, "XY px 0.25");
    TestClamps(xy, 0.25, "XY px 0.25");
    TestFollowCursor(xy, 0.25, "XY px 0.25");
    TestRadialKeys(xy, 0.25, "XY px 0.25");
    std::ostringstream os;
    xy.Widget->Print(os);
    Check(os.str().find("FollowCursor") != std::string::npos &&
        os.str().find("WidgetState") != std::string::npos,
      "widget PrintSelf");
  }
  const int failures = FisheyeTest::Failures();
  std::cout << "TestFisheyeLensWidgetKeys: " << failures << " failure(s)" << std::endl;
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
