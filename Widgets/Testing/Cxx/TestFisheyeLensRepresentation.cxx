/**
 * @file    TestFisheyeLensRepresentation.cxx
 * @brief   vtkFisheyeLensRepresentation in a real render window: interaction states at display
 *          positions, drawing (layers, colours, widths, offset towards the camera, circle
 *          resolution from the on-screen size), bounds, the slice-plane rules of Center; per
 *          profile the inner ring (hidden and not grabbed for Sarkar-Brown) and the range of
 *          its drag (thesis [R - 22, R] px, radial [1, R - 1] px).
 */

#include "FisheyeWidgetTestScene.h"

#include "vtkActor.h"
#include "vtkFisheyeLensConstants.h"
#include "vtkMapper.h"
#include "vtkMath.h"
#include "vtkPolyData.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"

#include <cstdlib>
#include <sstream>
#include <vector>

using FisheyeTest::Check;
using FisheyeTest::CheckNear;
using FisheyeTest::CheckPoint;
using FisheyeTest::Scene;
using Rep = vtkFisheyeLensRepresentation;

namespace
{
const double PhantomBounds[6] = { 0, 95, 0, 11, 0, 95 };
const double UnitSpacing[3] = { 1, 1, 1 };

std::vector<vtkActor*> Actors(Rep* rep)
{
  vtkNew<vtkPropCollection> props;
  rep->GetActors(props);
  std::vector<vtkActor*> actors;
  props->InitTraversal();
  while (vtkProp* p = props->GetNextProp())
  {
    actors.push_back(vtkActor::SafeDownCast(p));
  }
  return actors;
}

void TestStates(
  int orientation, const double bounds[6], const double spacing[3], double slice, const char* name)
{
  Scene scene(orientation, bounds, spacing, slice);
  Rep* rep = scene.Rep;
  const std::string n = name;
  const double* c = rep->GetCenter();
  double center[3] = { c[0], c[1], c[2] };
  int d[2];
  // Scale 4 px / world: tolerance 6 px = 1.5 world units.
  struct Probe
  {
    double du, dv;
    int expect;
    const char* what;
  };
  const Probe probes[] = {
    { 0, 0, Rep::Inside, "centre" },
    { 5, 5, Rep::Inside, "between centre and inner ring" },
    { 20, 0, Rep::OnOutline, "outline +u" },
    { 0, -20, Rep::OnOutline, "outline -v" },
    { 21.25, 0, Rep::OnOutline, "outline + 5 px" },
    { 18.75, 0, Rep::OnOutline, "outline - 5 px (nearer than the inner ring)" },
    { 21.75, 0, Rep::Outside, "outline + 7 px" },
    { 15, 0, Rep::OnInnerRing, "inner ring +u" },
    { -15 / std::sqrt(2.0) - 0.0, 15 / std::sqrt(2.0), Rep::OnInnerRing, "inner ring 135 deg" },
    { 13.75, 0, Rep::OnInnerRing, "inner ring - 5 px" },
    { 12.0, 0, Rep::Inside, "inner ring - 12 px" },
    { 17.5, 0, Rep::Inside, "midway between the rings (10 px from both)" },
    { 40, 0, Rep::Outside, "far outside" },
  };
  for (const Probe& p : probes)
  {
    scene.Offset(center, p.du, p.dv, d);
    const int state = rep->ComputeInteractionState(d[0], d[1]);
    std::ostringstream s;
    s << n << ": state at " << p.what << " = " << state << ", expected " << p.expect;
    Check(state == p.expect, s.str());
  }
  // Rings 1 px apart on screen: the nearer wins, the outline on a tie.
  rep->SetInnerRadius(19.75);
  scene.Offset(center, 20, 0, d);
  Check(rep->ComputeInteractionState(d[0], d[1]) == Rep::OnOutline, n + ": on R with Ri 1 px in");
  scene.Offset(center, 19.75, 0, d);
  Check(rep->ComputeInteractionState(d[0], d[1]) == Rep::OnInnerRing, n + ": on Ri 1 px inside R");
  rep->SetInnerRadius(20.0);
  scene.Offset(center, 20, 0, d);
  Check(rep->ComputeInteractionState(d[0], d[1]) == Rep::OnOutline, n + ": Ri = R: outline");
  // Tolerance is in display pixels.
  rep->SetTolerance(2);
  scene.Offset(center, 21.25, 0, d);
  Check(rep->ComputeInteractionState(d[0], d[1]) == Rep::Outside, n + ": tolerance 2 px");
  // Hidden lens: always outside.
  rep->LensVisibilityOff();
  scene.Offset(center, 0, 0, d);
  Check(rep->ComputeInteractionState(d[0], d[1]) == Rep::Outside, n + ": hidden lens is Outside");

  // DisplayToSlice lands on the plane at the world point of the display position.
  double world[3];
  scene.Offset(center, 7.5, -2.25, d);
  double expect[3];
  scene.InPlane(center, 7.5, -2.25, expect);
  Check(rep->DisplayToSlice(d[0], d[1], world), n + ": DisplayToSlice");
  CheckPoint(world, expect, 1e-9, n + ": DisplayToSlice point");
}

void TestDrawing()
{
  Scene scene(vtkFisheyeSliceFrame::XZ, PhantomBounds, UnitSpacing, 5.0);
  Rep* rep = scene.Rep;
  std::vector<vtkActor*> actors = Actors(rep);
  Check(actors.size() == 6, "6 actors: 3 halos and outline, inner ring, centre mark");
  if (actors.size() != 6)
  {
    return;
  }
  // Layers: 0-2 halos (outline, inner, centre), 3-5 colour (outline, inner, centre).
  double color[3];
  actors[3]->GetProperty()->GetColor(color);
  CheckNear(color[0], 1.0, 1e-12, "outline orange r");
  CheckNear(color[1], 0.5, 1e-12, "outline orange g");
  CheckNear(color[2], 0.0, 1e-12, "outline orange b");
  actors[0]->GetProperty()->GetColor(color);
  CheckNear(color[0] + color[1] + color[2], 0.0, 1e-12, "halo black");
  CheckNear(actors[3]->GetProperty()->GetLineWidth(), 2.0, 1e-6, "outline 2 px");
  CheckNear(actors[4]->GetProperty()->GetLineWidth(), 1.0, 1e-6, "inner ring 1 px (thinner)");
  CheckNear(actors[0]->GetProperty()->GetLineWidth(), 4.0, 1e-6, "outline halo 4 px");
  CheckNear(actors[1]->GetProperty()->GetLineWidth(), 3.0, 1e-6, "inner halo 3 px");
  for (vtkActor* a : actors)
  {
    Check(!a->GetProperty()->GetLighting(), "lines are unlit");
  }

  // Pixels: along +u from the outline's display position (280, 200) an orange pixel, a dark
  // halo pixel just outside it, then the grey background.
  scene.Renderer->SetBackground(0.5, 0.5, 0.5);
  scene.Window->Render();
  unsigned char* row = scene.Window->GetPixelData(270, 200, 299, 200, 0);
  bool orange = false, dark = false;
  for (int x = 276; x <= 284; ++x)
  {
    const unsigned char* p = row + 3 * (x - 270);
    orange = orange || (p[0] > 220 && p[1] > 100 && p[1] < 160 && p[2] < 40);
    dark = dark || (p[0] < 40 && p[1] < 40 && p[2] < 40);
  }
  const unsigned char* background = row + 3 * (295 - 270);
  Check(orange, "an orange outline pixel near display (280, 200)");
  Check(dark, "a dark halo pixel next to it");
  Check(std::abs(background[0] - 128) < 3 && std::abs(background[2] - 128) < 3,
    "grey background 15 px outside the outline");
  delete[] row;

  // Geometry: circles of radius R and Ri around the centre, lifted towards the camera (+y).
  auto polyData = [&](int k)
  { return vtkPolyData::SafeDownCast(actors[k]->GetMapper()->GetInput()); };
  double b[6];
  polyData(3)->GetBounds(b);
  CheckNear(0.5 * (b[1] - b[0]), 20.0, 1e-6, "outline radius along x");
  CheckNear(0.5 * (b[5] - b[4]), 20.0, 1e-6, "outline radius along z");
  CheckNear(0.5 * (b[0] + b[1]), 47.5, 1e-9, "outline centred in x");
  CheckNear(b[2], 5.5, 1e-12, "outline 0.5 px towards the camera");
  polyData(0)->GetBounds(b);
  CheckNear(b[2], 5.25, 1e-12, "halo 0.25 px towards the camera (behind the outline)");
  polyData(4)->GetBounds(b);
  CheckNear(0.5 * (b[1] - b[0]), 15.0, 1e-6, "inner ring radius");
  polyData(5)->GetBounds(b);
  CheckNear(b[1] - b[0], 2.5, 1e-9, "centre mark 2 x 5 display px = 2.5 world");

  // Resolution from the on-screen radius: R = 20 world = 80 px.
  auto chordError = [&](double radiusPixels)
  {
    const int nSeg = rep->GetNumberOfOutlineSegments();
    return radiusPixels * (1.0 - std::cos(vtkMath::Pi() / nSeg));
  };
  const int coarse = rep->GetNumberOfOutlineSegments();
  Check(coarse >= 64, "at least 64 segments");
  Check(chordError(80.0) <= 0.1 + 1e-12, "chord error <= 0.1 px at 80 px");
  // Zoom in 20x: 1600 px on screen.
  scene.Renderer->GetActiveCamera()->SetParallelScale(2.5);
  scene.Window->Render();
  const int fine = rep->GetNumberOfOutlineSegments();
  Check(fine > coarse, "more segments when zoomed in");
  Check(chordError(1600.0) <= 0.1 + 1e-12, "chord error <= 0.1 px at 1600 px on screen");
  polyData(5)->GetBounds(b);
  CheckNear(b[1] - b[0], 2 * 5 * 2.5 / 200.0, 1e-9, "centre mark stays 5 px when zoomed");
  scene.Renderer->GetActiveCamera()->SetParallelScale(Scene::ParallelScale);

  // Colour and width settable; picked up at the next render.
  rep->SetLensColor(0.0, 1.0, 1.0);
  rep->SetHaloColor(1.0, 1.0, 1.0);
  rep->SetLineWidth(4.0);
  scene.Window->Render();
  actors[3]->GetProperty()->GetColor(color);
  CheckNear(color[0] + std::abs(color[1] - 1) + std::abs(color[2] - 1), 0.0, 1e-12, "colour set");
  actors[2]->GetProperty()->GetColor(color);
  CheckNear(color[0] + color[1] + color[2], 3.0, 1e-12, "halo colour set");
  CheckNear(actors[3]->GetProperty()->GetLineWidth(), 4.0, 1e-6, "line width set");
  CheckNear(actors[4]->GetProperty()->GetLineWidth(), 2.0, 1e-6, "inner ring half width");

  Check(rep->RenderOpaqueGeometry(scene.Renderer) > 0, "renders opaque geometry");
  Check(!rep->HasTranslucentPolygonalGeometry(), "no translucent geometry");
  rep->LensVisibilityOff();
  Check(rep->RenderOpaqueGeometry(scene.Renderer) == 0, "hidden lens renders nothing");
  rep->LensVisibilityOn();

  // Bounds: the lens disc on the slice (plus the lift).
  const double* lb = rep->GetBounds();
  const double expectBounds[6] = { 27.5, 67.5, 4.5, 5.5, 27.5, 67.5 };
  for (int k = 0; k < 6; ++k)
  {
    CheckNear(lb[k], expectBounds[k], 1e-9, "GetBounds " + std::to_string(k));
  }
  rep->ReleaseGraphicsResources(scene.Window);
}

void TestCameraSide()
{
  // Camera on the -y side of an XZ slice: the lines are lifted towards -y.
  Scene scene(vtkFisheyeSliceFrame::XZ, PhantomBounds, UnitSpacing, 5.0, false);
  std::vector<vtkActor*> actors = Actors(scene.Rep);
  double b[6];
  vtkPolyData::SafeDownCast(actors[3]->GetMapper()->GetInput())->GetBounds(b);
  CheckNear(b[2], 4.5, 1e-12, "camera on -y: outline at y = 4.5");
  // Anisotropic XY slice: px = 0.25, lift 0.125 towards +z.
  const double bounds[6] = { 0, 50, 0, 25, 0, 20 };
  const double spacing[3] = { 0.5, 0.25, 2.0 };
  Scene xy(vtkFisheyeSliceFrame::XY, bounds, spacing, 10.0);
  CheckNear(xy.Rep->GetPixelSize(), 0.25, 1e-12, "XY pixel size = smaller in-plane spacing");
  actors = Actors(xy.Rep);
  vtkPolyData::SafeDownCast(actors[3]->GetMapper()->GetInput())->GetBounds(b);
  CheckNear(b[4], 10.125, 1e-12, "XY: outline 0.5 px = 0.125 towards the camera");
  CheckNear(0.5 * (b[0] + b[1]), 25.0, 1e-9, "XY: centred on the image in x");
  CheckNear(0.5 * (b[2] + b[3]), 12.5, 1e-9, "XY: centred on the image in y");
}

void TestCenterRules()
{
  vtkNew<Rep> rep;
  Check(rep->GetLensVisibility() == 1, "lens visible by default");
  CheckNear(rep->GetRadius(), 80.0, 0.0, "default R");
  CheckNear(rep->GetInnerRadius(), 70.0, 0.0, "default Ri");
  rep->SetSliceOrientation(Rep::SLICE_XZ);
  rep->SetSlicePosition(3.0);
  rep->SetCenter(10.0, 99.0, 20.0);
  const double e1[3] = { 10.0, 3.0, 20.0 };
  CheckPoint(rep->GetCenter(), e1, 0.0, "Center keeps the slice coordinate");
  rep->SetSlicePosition(4.0);
  const double e2[3] = { 10.0, 4.0, 20.0 };
  CheckPoint(rep->GetCenter(), e2, 0.0, "SlicePosition moves the Center along the normal");
  rep->SetSliceOrientation(Rep::SLICE_XY);
  CheckNear(rep->GetSlicePosition(), 20.0, 0.0, "new orientation: plane through the Center");
  CheckPoint(rep->GetCenter(), e2, 0.0, "new orientation keeps the Center");
  rep->SetSliceOrientation(7);
  Check(rep->GetSliceOrientation() == Rep::SLICE_XZ, "orientation clamped");
  // Setters store as given (only interactions clamp).
  rep->SetRadius(1000.0);
  rep->SetInnerRadius(2000.0);
  CheckNear(rep->GetRadius(), 1000.0, 0.0, "SetRadius stores as given");
  CheckNear(rep->GetInnerRadius(), 2000.0, 0.0, "SetInnerRadius stores as given");
  // PlaceWidget: image bounds, centred on the slice; SlicePosition kept when inside.
  rep->SetSliceOrientation(Rep::SLICE_XZ);
  rep->SetSlicePosition(4.0);
  double bounds[6] = { 10, 0, 0, 11, 0, 95 }; // unordered x is sorted
  rep->PlaceWidget(bounds);
  const double e3[3] = { 5.0, 4.0, 47.5 };
  CheckPoint(rep->GetCenter(), e3, 0.0, "PlaceWidget centres the lens on the slice");
  CheckNear(rep->GetImageBounds()[0], 0.0, 0.0, "PlaceWidget sorts the bounds");
  rep->SetSlicePosition(50.0);
  rep->PlaceWidget(bounds);
  CheckNear(rep->GetSlicePosition(), 5.5, 0.0, "PlaceWidget: slice outside -> middle");
  // Without a renderer: no display mapping, Outside, nothing crashes.
  double w[3];
  Check(!rep->DisplayToSlice(1, 1, w), "no renderer: DisplayToSlice false");
  Check(rep->ComputeInteractionState(1, 1) == Rep::Outside, "no renderer: Outside");
  rep->BuildRepresentation();
  Check(rep->GetNumberOfOutlineSegments() >= 64, "builds without a renderer");
  std::ostringstream os;
  rep->Print(os);
  for (const char* member : { "SliceOrientation: XZ", "SlicePosition", "Center", "Radius",
         "InnerRadius", "LensVisibility", "ImageBounds", "ImageSpacing", "PixelSize", "LensColor",
         "HaloColor", "LineWidth", "CenterMarkSize", "Tolerance", "StartRadius" })
  {
    Check(os.str().find(member) != std::string::npos, std::string("PrintSelf prints ") + member);
  }
}

// Whether a row of display pixels [x0, x1] at y has an orange lens pixel (grey background).
bool HasOrange(Scene& scene, int x0, int x1, int y)
{
  unsigned char* row = scene.Window->GetPixelData(x0, y, x1, y, 0);
  bool orange = false;
  for (int x = 0; x <= x1 - x0; ++x)
  {
    const unsigned char* p = row + 3 * x;
    // Orange, possibly at partial coverage (a 1 px line between two pixels): r high, g about
    // r / 2, no blue.
    orange = orange || (p[0] > 100 && std::abs(2 * p[1] - p[0]) < 0.3 * p[0] && p[2] < 30);
  }
  delete[] row;
  return orange;
}

void TestProfiles()
{
  Scene scene(vtkFisheyeSliceFrame::XZ, PhantomBounds, UnitSpacing, 5.0);
  Rep* rep = scene.Rep;
  const double* c = rep->GetCenter();
  const double center[3] = { c[0], c[1], c[2] };
  Check(rep->GetProfile() == vtkFisheyeLensConstants::PROFILE_THESIS_TPS, "default profile");
  CheckNear(rep->GetMagnification(), vtkFisheyeLensConstants::DefaultMagnification, 0.0,
    "default Magnification");
  rep->SetProfile(9);
  Check(rep->GetProfile() == vtkFisheyeLensConstants::PROFILE_SARKAR_BROWN, "profile clamped");
  rep->SetMagnification(40.0);
  CheckNear(rep->GetMagnification(), 40.0, 0.0, "SetMagnification stores as given");
  rep->SetMagnification(2.0);

  // The inner ring at 15 world = 60 display px right of the centre (display 260, 200): drawn
  // and grabbed for every profile but Sarkar-Brown.
  scene.Renderer->SetBackground(0.5, 0.5, 0.5);
  std::vector<vtkActor*> actors = Actors(rep);
  int d[2];
  for (int profile :
    { vtkFisheyeLensConstants::PROFILE_THESIS_TPS, vtkFisheyeLensConstants::PROFILE_LINEAR,
      vtkFisheyeLensConstants::PROFILE_GAUSSIAN, vtkFisheyeLensConstants::PROFILE_SARKAR_BROWN })
  {
    const std::string name = vtkFisheyeLensConstants::GetProfileName(profile);
    const bool ring = profile != vtkFisheyeLensConstants::PROFILE_SARKAR_BROWN;
    rep->SetProfile(profile);
    rep->SetRadius(20.0);
    rep->SetInnerRadius(15.0);
    scene.Window->Render();
    Check(rep->HasInnerRing() == ring, name + ": HasInnerRing");
    Check(HasOrange(scene, 256, 264, 200) == ring,
      name + ": inner ring pixels drawn: " + (ring ? "yes" : "no"));
    Check(HasOrange(scene, 276, 284, 200), name + ": outline pixels drawn");
    Check(actors.size() == 6 && actors[1]->GetVisibility() == ring &&
        actors[4]->GetVisibility() == ring && actors[3]->GetVisibility(),
      name + ": inner ring actors visible only with a ring");
    scene.Offset(center, 15, 0, d);
    Check(rep->ComputeInteractionState(d[0], d[1]) == (ring ? Rep::OnInnerRing : Rep::Inside),
      name + ": at the inner ring: " + (ring ? "OnInnerRing" : "Inside"));
    scene.Offset(center, 20, 0, d);
    Check(rep->ComputeInteractionState(d[0], d[1]) == Rep::OnOutline, name + ": outline");
  }

  // Drag ranges of the inner ring (R = 40, Ri = 35 world = px; 4 display px per world unit).
  struct DragCase
  {
    int profile;
    double to, expect;
    const char* what;
  };
  const DragCase drags[] = {
    { vtkFisheyeLensConstants::PROFILE_THESIS_TPS, 10, 18, "thesis inward: R - 22" },
    { vtkFisheyeLensConstants::PROFILE_THESIS_TPS, 45, 40, "thesis outward: R" },
    { vtkFisheyeLensConstants::PROFILE_THESIS_TPS, 25, 25, "thesis inside the range" },
    { vtkFisheyeLensConstants::PROFILE_LINEAR, 10, 10, "Linear inward: no R - 22 limit" },
    { vtkFisheyeLensConstants::PROFILE_LINEAR, 45, 39, "Linear outward: R - 1 px" },
    { vtkFisheyeLensConstants::PROFILE_GAUSSIAN, 0.25, 1, "Gaussian to the centre: 1 px" },
    { vtkFisheyeLensConstants::PROFILE_GAUSSIAN, 45, 39, "Gaussian outward: R - 1 px" },
  };
  for (const DragCase& dc : drags)
  {
    const std::string name = std::string("inner ring drag, ") + dc.what;
    rep->SetProfile(dc.profile);
    rep->SetCenter(center);
    rep->SetRadius(40.0);
    rep->SetInnerRadius(35.0);
    scene.Window->Render();
    int a[2], b[2];
    scene.Offset(center, 35, 0, a);
    scene.Offset(center, dc.to, 0, b);
    Check(rep->ComputeInteractionState(a[0], a[1]) == Rep::OnInnerRing, name + ": grabbed");
    scene.Drag(a, b);
    CheckNear(rep->GetInnerRadius(), dc.expect, 1e-9, name + ": Ri");
    CheckNear(rep->GetRadius(), 40.0, 0.0, name + ": R kept");
  }
  // Sarkar-Brown: a press where the ring would be moves the lens; Ri stays.
  rep->SetProfile(vtkFisheyeLensConstants::PROFILE_SARKAR_BROWN);
  rep->SetCenter(center);
  rep->SetRadius(40.0);
  rep->SetInnerRadius(35.0);
  scene.Window->Render();
  int a[2], b[2];
  scene.Offset(center, 35, 0, a);
  scene.Offset(center, 30, 0, b);
  scene.Drag(a, b);
  CheckNear(rep->GetInnerRadius(), 35.0, 0.0, "Sarkar-Brown: no inner ring drag, Ri kept");
  CheckNear(rep->GetCenter()[0], center[0] - 5.0, 1e-9, "Sarkar-Brown: the press moved the lens");
  // The outline drag moves Ri along, clamped to the profile's range.
  rep->SetProfile(vtkFisheyeLensConstants::PROFILE_LINEAR);
  rep->SetCenter(center);
  rep->SetRadius(40.0);
  rep->SetInnerRadius(39.0);
  scene.Window->Render();
  scene.Offset(center, 40, 0, a);
  scene.Offset(center, 30, 0, b);
  scene.Drag(a, b);
  CheckNear(rep->GetRadius(), 30.0, 1e-9, "Linear outline drag: R");
  CheckNear(rep->GetInnerRadius(), 29.0, 1e-9, "Linear outline drag: Ri moves along");
  rep->SetInnerRadius(40.0);
  scene.Window->Render();
  scene.Offset(center, 30, 0, a);
  scene.Offset(center, 35, 0, b);
  scene.Drag(a, b);
  CheckNear(rep->GetRadius(), 35.0, 1e-9, "Linear outline drag from Ri = R: R");
  CheckNear(rep->GetInnerRadius(), 34.0, 1e-9, "Linear outline drag from Ri = R: R - 1 px");
  std::ostringstream os;
  rep->Print(os);
  Check(os.str().find("Profile: Linear") != std::string::npos &&
      os.str().find("Magnification: 2") != std::string::npos,
    "PrintSelf prints Profile and Magnification");
}
}

int main(int, char*[])
{
  TestStates(vtkFisheyeSliceFrame::XZ, PhantomBounds, UnitSpacing, 5.0, "XZ");
  const double bounds[6] = { 0, 50, 0, 25, 0, 20 };
  const double spacing[3] = { 0.5, 0.25, 2.0 };
  TestStates(vtkFisheyeSliceFrame::XY, bounds, spacing, 10.0, "XY anisotropic");
  TestDrawing();
  TestCameraSide();
  TestCenterRules();
  TestProfiles();
  const int failures = FisheyeTest::Failures();
  std::cout << "TestFisheyeLensRepresentation: " << failures << " failure(s)" << std::endl;
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
