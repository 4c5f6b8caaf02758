/**
 * @file    TestFisheyeLensSizing.cxx
 * @brief   Every key and every clamp of vtkFisheyeLensSizing (thesis Algorithm 4.3), in pixels
 *          and in world units, including the 1 px steps below 10 px and the 10 px boundary; the
 *          radial profiles' rules (Ctrl +/- scale the magnification by 1.25 within [1, 16],
 *          Ri in [1, R - 1] px).
 */

#include "FisheyeTestUtilities.h"
#include "vtkFisheyeLensSizing.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using FisheyeTest::Check;
using FisheyeTest::CheckNear;
using S = vtkFisheyeLensSizing;

namespace
{
constexpr double Tol = 1e-9;

std::string Name(const char* what, double px, double r, double ri)
{
  std::ostringstream s;
  s << what << " (px " << px << ", from R " << r << " px, Ri " << ri << " px)";
  return s.str();
}

// Apply an action to (r, ri) in pixels and check the result in pixels.
void Expect(double px, double r, double ri, S::Action action, double expectR, double expectRi,
  bool expectChange, const char* what)
{
  S sizing(px, r * px, ri * px);
  const std::string name = Name(what, px, r, ri);
  Check(sizing.Apply(action) == expectChange, name + ": change flag");
  CheckNear(sizing.GetRadius() / px, expectR, Tol, name + ": R px");
  CheckNear(sizing.GetInnerRadius() / px, expectRi, Tol, name + ": Ri px");
}

// Repeat an action until it no longer changes anything and compare the sequence of values.
void ExpectLadder(double px, double r, double ri, S::Action action,
  const std::vector<double>& expectR, const std::vector<double>& expectRi, const char* what)
{
  S sizing(px, r * px, ri * px);
  std::vector<double> gotR, gotRi;
  for (int k = 0; k < 1000 && sizing.Apply(action); ++k)
  {
    gotR.push_back(sizing.GetRadius() / px);
    gotRi.push_back(sizing.GetInnerRadius() / px);
  }
  const std::string name = Name(what, px, r, ri);
  if (!Check(gotR.size() == expectR.size(),
        name + ": number of effective presses " + std::to_string(gotR.size()) + " vs " +
          std::to_string(expectR.size())))
  {
    return;
  }
  for (size_t k = 0; k < gotR.size(); ++k)
  {
    CheckNear(gotR[k], expectR[k], 1e-9, name + ": R after press " + std::to_string(k + 1));
    CheckNear(gotRi[k], expectRi[k], 1e-9, name + ": Ri after press " + std::to_string(k + 1));
  }
  // At the clamp the key is a no-op.
  const double lastR = sizing.GetRadius(), lastRi = sizing.GetInnerRadius();
  Check(!sizing.Apply(action), name + ": no change at the clamp");
  Check(sizing.GetRadius() == lastR && sizing.GetInnerRadius() == lastRi,
    name + ": values kept at the clamp");
}

void TestDefaults()
{
  S sizing;
  CheckNear(sizing.GetPixelSize(), 1.0, 0.0, "default pixel size");
  CheckNear(sizing.GetRadius(), 80.0, 0.0, "default R");
  CheckNear(sizing.GetInnerRadius(), 70.0, 0.0, "default Ri");
  sizing.SetPixelSize(0.0);
  sizing.SetPixelSize(-2.0);
  sizing.SetPixelSize(INFINITY);
  CheckNear(sizing.GetPixelSize(), 1.0, 0.0, "invalid pixel sizes ignored");
  Check(!sizing.Apply(S::NoAction), "NoAction changes nothing");
  S bad(0.0, 5.0, 4.0);
  CheckNear(bad.GetPixelSize(), 1.0, 0.0, "constructor: invalid pixel size -> 1");
}

void TestRadiusKeys(double px)
{
  // '+' from the minimum: 1 px steps up to 10, then 10 px steps up to 220.
  std::vector<double> up, upRi;
  for (double r = 3; r <= 10; ++r)
  {
    up.push_back(r);
  }
  for (double r = 20; r <= 220; r += 10)
  {
    up.push_back(r);
  }
  for (double r : up)
  {
    upRi.push_back(r - 1); // Ri = 1 at R = 2 moves with R
  }
  ExpectLadder(px, 2, 1, S::IncreaseRadius, up, upRi, "'+' ladder from 2 px");

  // '-' from the maximum: 10 px steps down to 10, then 1 px steps down to 2. Ri moves with R
  // (R - Ri = 10 while possible), clamped to at least 1 px.
  std::vector<double> down, downRi;
  for (double r = 210; r >= 10; r -= 10)
  {
    down.push_back(r);
  }
  for (double r = 9; r >= 2; --r)
  {
    down.push_back(r);
  }
  for (double r : down)
  {
    downRi.push_back(std::max(1.0, r - 10));
  }
  ExpectLadder(px, 220, 210, S::DecreaseRadius, down, downRi, "'-' ladder from 220 px");

  // The defaults, one press each.
  Expect(px, 80, 70, S::IncreaseRadius, 90, 80, true, "'+' from the defaults");
  Expect(px, 80, 70, S::DecreaseRadius, 70, 60, true, "'-' from the defaults");

  // The 10 px boundary: a step never crosses it, it stops at 10 px.
  Expect(px, 10, 9, S::IncreaseRadius, 20, 19, true, "'+' at 10 px is a 10 px step");
  Expect(px, 10, 9, S::DecreaseRadius, 9, 8, true, "'-' at 10 px is a 1 px step");
  Expect(px, 9, 8, S::IncreaseRadius, 10, 9, true, "'+' at 9 px is a 1 px step");
  Expect(px, 11, 10, S::DecreaseRadius, 10, 9, true, "'-' at 11 px stops at 10 px");
  Expect(px, 15, 12, S::DecreaseRadius, 10, 7, true, "'-' at 15 px stops at 10 px");
  Expect(px, 9.5, 8, S::IncreaseRadius, 10, 8.5, true, "'+' at 9.5 px stops at 10 px");
  Expect(px, 9.5, 8, S::DecreaseRadius, 8.5, 7, true, "'-' at 9.5 px is a 1 px step");
  Expect(px, 20, 19, S::DecreaseRadius, 10, 9, true, "'-' at 20 px lands on 10 px");
  Expect(px, 25, 20, S::IncreaseRadius, 35, 30, true, "'+' at 25 px is a 10 px step");

  // The R clamps [2, 220] px: a partial step up to the clamp, then no change.
  Expect(px, 215, 200, S::IncreaseRadius, 220, 205, true, "'+' at 215 px stops at 220");
  Expect(px, 220, 200, S::IncreaseRadius, 220, 200, false, "'+' at 220 px");
  Expect(px, 2.5, 1.5, S::DecreaseRadius, 2, 1, true, "'-' at 2.5 px stops at 2");
  Expect(px, 2, 1, S::DecreaseRadius, 2, 1, false, "'-' at 2 px");
  Expect(px, 2, 2, S::DecreaseRadius, 2, 2, false, "'-' at 2 px, Ri = R");

  // Ri moving with R is clamped to the new range.
  Expect(px, 3, 1, S::DecreaseRadius, 2, 1, true, "'-' at 3 px: Ri 0 -> 1 px");
  Expect(px, 10, 1, S::DecreaseRadius, 9, 1, true, "'-' at 10 px, Ri 1: Ri stays 1 px");
  Expect(px, 20, 10, S::DecreaseRadius, 10, 1, true, "'-' at 20 px, Ri 10: Ri 0 -> 1 px");
  Expect(px, 10, 1, S::IncreaseRadius, 20, 11, true, "'+' at 10 px, Ri 1: Ri moves by 10");
  Expect(px, 80, 58, S::IncreaseRadius, 90, 68, true, "'+' keeps R - Ri = 22 px");
}

void TestInnerRadiusKeys(double px)
{
  // Ctrl '+' (stronger): 2 px steps down to R - 22.
  ExpectLadder(px, 80, 70, S::IncreaseMagnification, { 80, 80, 80, 80, 80, 80 },
    { 68, 66, 64, 62, 60, 58 }, "Ctrl '+' ladder from the defaults");
  // Ctrl '-' (weaker): 2 px steps up to R.
  ExpectLadder(px, 80, 58, S::DecreaseMagnification, std::vector<double>(11, 80.0),
    { 60, 62, 64, 66, 68, 70, 72, 74, 76, 78, 80 }, "Ctrl '-' ladder from R - 22");

  // Below 10 px: 1 px steps. R = 10 px: Ri in [1, 10].
  ExpectLadder(px, 10, 10, S::IncreaseMagnification, std::vector<double>(9, 10.0),
    { 9, 8, 7, 6, 5, 4, 3, 2, 1 }, "Ctrl '+' ladder at R = 10 px");
  ExpectLadder(px, 10, 1, S::DecreaseMagnification, std::vector<double>(9, 10.0),
    { 2, 3, 4, 5, 6, 7, 8, 9, 10 }, "Ctrl '-' ladder at R = 10 px");
  // R = 20 px: Ri in [1, 20]; 2 px steps above 10, 1 px steps below, stops at 10.
  ExpectLadder(px, 20, 15, S::IncreaseMagnification, std::vector<double>(12, 20.0),
    { 13, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1 }, "Ctrl '+' ladder at R = 20 px");
  ExpectLadder(px, 20, 1, S::DecreaseMagnification, std::vector<double>(14, 20.0),
    { 2, 3, 4, 5, 6, 7, 8, 9, 10, 12, 14, 16, 18, 20 }, "Ctrl '-' ladder at R = 20 px");
  // R = 2 px: Ri in [1, 2].
  ExpectLadder(px, 2, 2, S::IncreaseMagnification, { 2 }, { 1 }, "Ctrl '+' at R = 2 px");
  ExpectLadder(px, 2, 1, S::DecreaseMagnification, { 2 }, { 2 }, "Ctrl '-' at R = 2 px");

  // The Ri boundary and the clamps, one press each.
  Expect(px, 30, 11, S::IncreaseMagnification, 30, 10, true, "Ctrl '+' at Ri 11 stops at 10");
  Expect(px, 30, 10, S::IncreaseMagnification, 30, 9, true, "Ctrl '+' at Ri 10: 1 px");
  Expect(px, 30, 9.5, S::DecreaseMagnification, 30, 10, true, "Ctrl '-' at Ri 9.5 stops at 10");
  Expect(px, 30, 10, S::DecreaseMagnification, 30, 12, true, "Ctrl '-' at Ri 10: 2 px");
  Expect(px, 30, 9, S::IncreaseMagnification, 30, 8, true, "Ctrl '+' at R 30, Ri 9 (R - 22 = 8)");
  Expect(px, 30, 8, S::IncreaseMagnification, 30, 8, false, "Ctrl '+' at R - 22 (R 30)");
  Expect(px, 80, 59, S::IncreaseMagnification, 80, 58, true, "Ctrl '+' stops at R - 22");
  Expect(px, 80, 79, S::DecreaseMagnification, 80, 80, true, "Ctrl '-' stops at R");
  Expect(px, 80, 80, S::DecreaseMagnification, 80, 80, false, "Ctrl '-' at R");
  Expect(px, 220, 198, S::IncreaseMagnification, 220, 198, false, "Ctrl '+' at 220, R - 22");
  Expect(px, 5, 1, S::IncreaseMagnification, 5, 1, false, "Ctrl '+' at Ri 1 px");
}

void TestClamps(double px)
{
  struct Case
  {
    double r, ri, expectR, expectRi;
    const char* what;
  };
  const Case cases[] = {
    { 80, 70, 80, 70, "in range" },
    { 1, 1, 2, 1, "R below 2 px" },
    { 0, 0, 2, 1, "R and Ri zero" },
    { -5, -5, 2, 1, "negative" },
    { 300, 290, 220, 220, "R above 220 px (Ri = 290 -> R)" },
    { 300, 100, 220, 198, "R above 220 px (Ri -> R - 22)" },
    { 80, 90, 80, 80, "Ri above R" },
    { 100, 50, 100, 78, "Ri below R - 22" },
    { 10, 0.2, 10, 1, "R 10: Ri below 1 px" },
    { 10, 5, 10, 5, "R 10: any Ri in [1, 10]" },
    { 11, 1, 11, 1, "R 11: lower end still 1 px" },
    { 23, 0, 23, 1, "R 23: R - 22 = 1" },
    { 24, 0, 24, 2, "R 24: R - 22 = 2" },
    { 9.5, 9.7, 9.5, 9.5, "fractional R" },
  };
  for (const Case& c : cases)
  {
    S sizing(px, c.r * px, c.ri * px);
    const std::string name = Name(c.what, px, c.r, c.ri);
    CheckNear(sizing.GetRadius() / px, c.expectR, Tol, name + ": clamped R");
    CheckNear(sizing.GetInnerRadius() / px, c.expectRi, Tol, name + ": clamped Ri");
    CheckNear(S::ClampRadius(px, c.r * px) / px, c.expectR, Tol, name + ": ClampRadius");
    CheckNear(S::ClampInnerRadius(px, c.expectR * px, c.ri * px) / px, c.expectRi, Tol,
      name + ": ClampInnerRadius");
  }
  double range[2];
  S::GetInnerRadiusRange(px, 80 * px, range);
  CheckNear(range[0] / px, 58, Tol, "Ri range at 80 px: low");
  CheckNear(range[1] / px, 80, Tol, "Ri range at 80 px: high");
  S::GetInnerRadiusRange(px, 10 * px, range);
  CheckNear(range[0] / px, 1, Tol, "Ri range at 10 px: low");
  CheckNear(range[1] / px, 10, Tol, "Ri range at 10 px: high");
  S::GetInnerRadiusRange(px, 500 * px, range);
  CheckNear(range[0] / px, 198, Tol, "Ri range for R above the clamp: low");
  CheckNear(range[1] / px, 220, Tol, "Ri range for R above the clamp: high");
}

void TestNoDrift()
{
  // px = 0.1 is not exact in binary: 200 presses down and up must stay on the whole-pixel ladder.
  const double px = 0.1;
  S sizing(px, 80 * px, 70 * px);
  for (int k = 0; k < 100; ++k)
  {
    sizing.Apply(S::DecreaseRadius);
  }
  CheckNear(sizing.GetRadius() / px, 2, Tol, "px 0.1: down to 2 px");
  for (int k = 0; k < 100; ++k)
  {
    sizing.Apply(S::IncreaseRadius);
  }
  CheckNear(sizing.GetRadius() / px, 220, Tol, "px 0.1: up to 220 px");
  S ten(px, 1.0, 1.0); // 1.0 / 0.1 = 10.000000000000002 must count as 10 px
  ten.Apply(S::DecreaseRadius);
  CheckNear(ten.GetRadius() / px, 9, Tol, "px 0.1: '-' from 10 px (inexact) is a 1 px step");
}

void TestKeyMapping()
{
  struct Case
  {
    const char* keySym;
    int keyCode;
    bool control, shift;
    S::Action expect;
  };
  const Case cases[] = {
    { "plus", '+', false, true, S::IncreaseRadius },
    { "plus", 0, false, false, S::IncreaseRadius },
    { "KP_Add", '+', false, false, S::IncreaseRadius },
    { "equal", '=', false, true, S::IncreaseRadius },
    { "equal", '=', false, false, S::NoAction },
    { "minus", '-', false, false, S::DecreaseRadius },
    { "KP_Subtract", '-', false, false, S::DecreaseRadius },
    { "plus", 0, true, true, S::IncreaseMagnification },
    { "KP_Add", 0, true, false, S::IncreaseMagnification },
    { "equal", 0, true, true, S::IncreaseMagnification },
    { "minus", 0, true, false, S::DecreaseMagnification },
    { "KP_Subtract", 0, true, false, S::DecreaseMagnification },
    { nullptr, '+', false, false, S::IncreaseRadius },
    { "", '-', false, false, S::DecreaseRadius },
    { nullptr, '=', false, true, S::IncreaseRadius },
    { nullptr, '=', false, false, S::NoAction },
    { nullptr, '+', true, false, S::IncreaseMagnification },
    { nullptr, '-', true, false, S::DecreaseMagnification },
    { "o", 'o', false, false, S::NoAction },
    { "a", 'a', true, false, S::NoAction },
    { "KP_Multiply", '*', false, false, S::NoAction },
    { nullptr, 0, false, false, S::NoAction },
  };
  for (const Case& c : cases)
  {
    std::ostringstream name;
    name << "key " << (c.keySym ? c.keySym : "(null)") << " code " << c.keyCode
         << (c.control ? " ctrl" : "") << (c.shift ? " shift" : "");
    Check(S::GetKeyAction(c.keySym, c.keyCode, c.control, c.shift) == c.expect, name.str());
  }
}

void TestWorldUnits()
{
  // px = 0.25 world units (e.g. spacing 0.5 x 0.25): steps and clamps scale with it.
  const double px = 0.25;
  S sizing(px, 20.0, 17.5); // 80 px, 70 px
  sizing.Apply(S::IncreaseRadius);
  CheckNear(sizing.GetRadius(), 22.5, Tol, "world: '+' adds 10 px = 2.5");
  CheckNear(sizing.GetInnerRadius(), 20.0, Tol, "world: Ri moves with R");
  sizing.Apply(S::IncreaseMagnification);
  CheckNear(sizing.GetInnerRadius(), 19.5, Tol, "world: Ctrl '+' removes 2 px = 0.5");
  sizing.SetRadii(100.0, 1.0);
  CheckNear(sizing.GetRadius(), 55.0, Tol, "world: R clamped to 220 px = 55");
  CheckNear(sizing.GetInnerRadius(), 49.5, Tol, "world: Ri clamped to R - 22 px = 49.5");
  sizing.SetRadii(0.1, 0.1);
  CheckNear(sizing.GetRadius(), 0.5, Tol, "world: R clamped to 2 px = 0.5");
  CheckNear(sizing.GetInnerRadius(), 0.25, Tol, "world: Ri clamped to 1 px = 0.25");
}

const int RadialProfiles[] = { vtkFisheyeLensConstants::PROFILE_LINEAR,
  vtkFisheyeLensConstants::PROFILE_GAUSSIAN, vtkFisheyeLensConstants::PROFILE_SARKAR_BROWN };

void TestMagnificationKeys(int profile, double px)
{
  const std::string name = std::string(vtkFisheyeLensConstants::GetProfileName(profile)) + " (px " +
    std::to_string(px) + ")";
  S sizing(px, 80 * px, 70 * px, profile);
  Check(sizing.GetProfile() == profile, name + ": profile kept");
  CheckNear(sizing.GetMagnification(), 2.0, 0.0, name + ": default M = 2");
  // Ctrl '+': x 1.25 up to 16, the last step stops at 16; R and Ri never change.
  std::vector<double> up;
  for (double m = 2.5; m < 16.0; m *= 1.25)
  {
    up.push_back(m);
  }
  up.push_back(16.0);
  Check(up.size() == 10, name + ": 10 steps from 2 to 16");
  for (size_t k = 0; k < up.size(); ++k)
  {
    Check(sizing.Apply(S::IncreaseMagnification), name + ": Ctrl '+' changes M");
    CheckNear(sizing.GetMagnification(), up[k], 1e-12 * up[k],
      name + ": M after Ctrl '+' " + std::to_string(k + 1));
    CheckNear(sizing.GetRadius() / px, 80, Tol, name + ": Ctrl '+' keeps R");
    CheckNear(sizing.GetInnerRadius() / px, 70, Tol, name + ": Ctrl '+' keeps Ri");
  }
  Check(!sizing.Apply(S::IncreaseMagnification), name + ": Ctrl '+' at 16 changes nothing");
  CheckNear(sizing.GetMagnification(), 16.0, 0.0, name + ": M stays 16");
  // Ctrl '-' all the way down: / 1.25 down to 1.
  int presses = 0;
  double previous = sizing.GetMagnification();
  while (sizing.Apply(S::DecreaseMagnification) && presses < 100)
  {
    ++presses;
    const double m = sizing.GetMagnification();
    const double expect = previous / 1.25 <= 1.0 ? 1.0 : previous / 1.25;
    CheckNear(m, expect, 1e-12 * expect, name + ": Ctrl '-' divides by 1.25");
    previous = m;
  }
  Check(presses == 13, name + ": 13 Ctrl '-' from 16 to 1, got " + std::to_string(presses));
  CheckNear(sizing.GetMagnification(), 1.0, 0.0, name + ": M stops at 1");
  Check(!sizing.Apply(S::DecreaseMagnification), name + ": Ctrl '-' at 1 changes nothing");
  // From the default down: 1.6, 1.28, 1.024, 1.
  sizing.SetMagnification(2.0);
  for (double expect : { 1.6, 1.28, 1.024, 1.0 })
  {
    Check(sizing.Apply(S::DecreaseMagnification), name + ": Ctrl '-' from 2 changes M");
    CheckNear(sizing.GetMagnification(), expect, 1e-12, name + ": Ctrl '-' ladder from 2");
  }
  // Up and down again: back to 2 (no drift).
  sizing.SetMagnification(2.0);
  for (int k = 0; k < 5; ++k)
  {
    sizing.Apply(S::IncreaseMagnification);
  }
  for (int k = 0; k < 5; ++k)
  {
    sizing.Apply(S::DecreaseMagnification);
  }
  CheckNear(sizing.GetMagnification(), 2.0, 1e-12, name + ": 5 up, 5 down: M = 2 again");
  // A step past an end stops at it.
  sizing.SetMagnification(15.0);
  Check(sizing.Apply(S::IncreaseMagnification), name + ": Ctrl '+' at 15");
  CheckNear(sizing.GetMagnification(), 16.0, 0.0, name + ": 15 -> 16 (not 18.75)");
  sizing.SetMagnification(1.1);
  Check(sizing.Apply(S::DecreaseMagnification), name + ": Ctrl '-' at 1.1");
  CheckNear(sizing.GetMagnification(), 1.0, 0.0, name + ": 1.1 -> 1 (not 0.88)");
}

void TestRadialRadii(int profile, double px)
{
  const std::string name = std::string(vtkFisheyeLensConstants::GetProfileName(profile)) + " (px " +
    std::to_string(px) + ")";
  // Ri in [1, R - 1] px: Ri = R (valid for the thesis) is one pixel in, far below R - 22 is fine.
  struct Case
  {
    double r, ri, expectR, expectRi;
    const char* what;
  };
  const Case cases[] = {
    { 80, 70, 80, 70, "in range" },
    { 80, 80, 80, 79, "Ri = R -> R - 1" },
    { 80, 90, 80, 79, "Ri above R -> R - 1" },
    { 100, 10, 100, 10, "Ri far below R - 22 kept" },
    { 80, 0.2, 80, 1, "Ri below 1 px -> 1" },
    { 2, 2, 2, 1, "R 2 px: Ri 1" },
    { 0, 0, 2, 1, "R and Ri zero" },
    { 300, 300, 220, 219, "R above 220 px" },
    { 9.5, 9.5, 9.5, 8.5, "fractional R" },
  };
  for (const Case& c : cases)
  {
    S sizing(px, c.r * px, c.ri * px, profile);
    const std::string n = name + ": " + c.what;
    CheckNear(sizing.GetRadius() / px, c.expectR, Tol, n + ": clamped R");
    CheckNear(sizing.GetInnerRadius() / px, c.expectRi, Tol, n + ": clamped Ri");
    CheckNear(S::ClampInnerRadius(profile, px, c.expectR * px, c.ri * px) / px, c.expectRi, Tol,
      n + ": ClampInnerRadius");
  }
  double range[2];
  S::GetInnerRadiusRange(profile, px, 80 * px, range);
  CheckNear(range[0] / px, 1, Tol, name + ": Ri range at 80 px: low");
  CheckNear(range[1] / px, 79, Tol, name + ": Ri range at 80 px: high");
  S::GetInnerRadiusRange(profile, px, 2 * px, range);
  CheckNear(range[0] / px, 1, Tol, name + ": Ri range at 2 px: low");
  CheckNear(range[1] / px, 1, Tol, name + ": Ri range at 2 px: high");

  // '+' / '-' keep the thesis' R steps; Ri moves with R, clamped to [1, R - 1].
  auto expect = [&](double r, double ri, S::Action action, double er, double eri, const char* w)
  {
    S sizing(px, r * px, ri * px, profile);
    sizing.SetMagnification(3.0);
    const std::string n = name + ": " + w;
    Check(sizing.Apply(action), n + ": changes");
    CheckNear(sizing.GetRadius() / px, er, Tol, n + ": R px");
    CheckNear(sizing.GetInnerRadius() / px, eri, Tol, n + ": Ri px");
    CheckNear(sizing.GetMagnification(), 3.0, 0.0, n + ": M kept");
  };
  expect(80, 70, S::IncreaseRadius, 90, 80, "'+' from the defaults");
  expect(80, 70, S::DecreaseRadius, 70, 60, "'-' from the defaults");
  expect(80, 79, S::IncreaseRadius, 90, 89, "'+' with Ri = R - 1");
  expect(100, 10, S::IncreaseRadius, 110, 20, "'+' with a small flat top (thesis: R - 22)");
  expect(10, 9, S::DecreaseRadius, 9, 8, "'-' at 10 px is a 1 px step");
  expect(3, 2, S::DecreaseRadius, 2, 1, "'-' to 2 px: Ri 1");
  expect(20, 5, S::DecreaseRadius, 10, 1, "'-' at 20 px, Ri 5: Ri -5 -> 1 px");
  S top(px, 220 * px, 219 * px, profile);
  Check(!top.Apply(S::IncreaseRadius), name + ": '+' at 220 px changes nothing");
  S bottom(px, 2 * px, 1 * px, profile);
  Check(!bottom.Apply(S::DecreaseRadius), name + ": '-' at 2 px changes nothing");
}

void TestProfileSwitch()
{
  // The thesis allows Ri = R; a radial profile takes it one pixel in; back to the thesis the
  // value stays (it is within the thesis' range).
  S sizing(1.0, 80.0, 80.0);
  Check(sizing.GetProfile() == vtkFisheyeLensConstants::PROFILE_THESIS_TPS, "default: thesis");
  sizing.SetProfile(vtkFisheyeLensConstants::PROFILE_GAUSSIAN);
  CheckNear(sizing.GetInnerRadius(), 79.0, Tol, "thesis Ri = R -> Gaussian R - 1");
  sizing.SetProfile(vtkFisheyeLensConstants::PROFILE_THESIS_TPS);
  CheckNear(sizing.GetInnerRadius(), 79.0, Tol, "back to the thesis: Ri kept");
  // A radial Ri far below R - 22 is clamped by the thesis.
  S small(1.0, 100.0, 10.0, vtkFisheyeLensConstants::PROFILE_LINEAR);
  small.SetProfile(vtkFisheyeLensConstants::PROFILE_THESIS_TPS);
  CheckNear(small.GetInnerRadius(), 78.0, Tol, "Linear Ri 10 -> thesis R - 22 = 78");
  // Unknown profiles count as the thesis.
  S unknown(1.0, 80.0, 80.0, 17);
  Check(unknown.GetProfile() == vtkFisheyeLensConstants::PROFILE_THESIS_TPS, "unknown: thesis");
  // The thesis' Ctrl keys change Ri, never M.
  S thesis(1.0, 80.0, 70.0);
  thesis.SetMagnification(3.0);
  thesis.Apply(S::IncreaseMagnification);
  CheckNear(thesis.GetInnerRadius(), 68.0, Tol, "thesis Ctrl '+': Ri - 2 px");
  CheckNear(thesis.GetMagnification(), 3.0, 0.0, "thesis Ctrl '+': M kept");
  thesis.Apply(S::DecreaseMagnification);
  CheckNear(thesis.GetMagnification(), 3.0, 0.0, "thesis Ctrl '-': M kept");
  // Magnification clamps.
  CheckNear(S::ClampMagnification(0.5), 1.0, 0.0, "M 0.5 -> 1");
  CheckNear(S::ClampMagnification(20.0), 16.0, 0.0, "M 20 -> 16");
  CheckNear(S::ClampMagnification(std::nan("")), 2.0, 0.0, "M NaN -> the default 2");
  CheckNear(S::ClampMagnification(16.0 * (1 - 1e-12)), 16.0, 0.0, "M within 1e-9 of 16 -> 16");
  S m;
  m.SetMagnification(std::nan(""));
  CheckNear(m.GetMagnification(), 2.0, 0.0, "SetMagnification(NaN) ignored");
  m.SetMagnification(100.0);
  CheckNear(m.GetMagnification(), 16.0, 0.0, "SetMagnification clamps");
  CheckNear(S::DefaultRadiusPixels, vtkFisheyeLensConstants::DefaultRadiusPixels, 0.0,
    "default R from vtkFisheyeLensConstants");
  CheckNear(S::DefaultMagnification, vtkFisheyeLensConstants::DefaultMagnification, 0.0,
    "default M from vtkFisheyeLensConstants");
}
}

int TestFisheyeLensSizing(int, char*[])
{
  TestDefaults();
  for (double px : { 1.0, 0.25, 10.5, 0.1 })
  {
    TestRadiusKeys(px);
    TestInnerRadiusKeys(px);
    TestClamps(px);
  }
  TestNoDrift();
  TestKeyMapping();
  TestWorldUnits();
  for (int profile : RadialProfiles)
  {
    for (double px : { 1.0, 0.25, 10.5, 0.1 })
    {
      TestMagnificationKeys(profile, px);
      TestRadialRadii(profile, px);
    }
  }
  TestProfileSwitch();
  const int failures = FisheyeTest::Failures();
  std::cout << "TestFisheyeLensSizing: " << failures << " failure(s)" << std::endl;
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

int main(int argc, char* argv[])
{
  return TestFisheyeLensSizing(argc, argv);
}
