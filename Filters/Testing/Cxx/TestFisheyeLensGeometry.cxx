// Lens geometry: the slice frame, the 32 thesis landmarks in every orientation (non-zero origin,
// anisotropic spacing) and the thin-plate spline's interpolation T(source_i) = target_i.
#include "FisheyeTestUtilities.h"

#include "vtkFisheyeLensLandmarks.h"
#include "vtkFisheyeSliceFrame.h"
#include "vtkFisheyeThinPlateSplineMapping.h"
#include "vtkThinPlateSplineTransform.h"

#include <algorithm> // std::max({...}): ParaView 5.13's VTK headers no longer bring it
#include <cmath>
#include <cstdlib>

using namespace FisheyeTest;

namespace
{
const int Extent[6] = { 2, 101, -5, 44, 10, 39 }; // 100 x 50 x 30 samples
const double Origin[3] = { -10.0, 5.0, 2.5 };
const double Spacing[3] = { 0.5, 0.8, 1.2 };

void CheckFrame(int orientation, int uAxis, int vAxis, int nAxis)
{
  const std::string name = vtkFisheyeSliceFrame::GetOrientationName(orientation);
  const vtkFisheyeSliceFrame frame(orientation, Extent, Origin, Spacing);
  Check(frame.GetUAxis() == uAxis && frame.GetVAxis() == vAxis && frame.GetNormalAxis() == nAxis,
    name + " axes");
  double b[4];
  frame.GetBounds(b);
  CheckNear(b[0], Origin[uAxis] + Extent[2 * uAxis] * Spacing[uAxis], 1e-12, name + " umin");
  CheckNear(b[1], Origin[uAxis] + Extent[2 * uAxis + 1] * Spacing[uAxis], 1e-12, name + " umax");
  CheckNear(b[2], Origin[vAxis] + Extent[2 * vAxis] * Spacing[vAxis], 1e-12, name + " vmin");
  CheckNear(b[3], Origin[vAxis] + Extent[2 * vAxis + 1] * Spacing[vAxis], 1e-12, name + " vmax");
  CheckNear(frame.GetPixelSize(), std::min(Spacing[uAxis], Spacing[vAxis]), 0, name + " px");
  Check(frame.GetFirstSlice() == Extent[2 * nAxis] && frame.GetLastSlice() == Extent[2 * nAxis + 1],
    name + " slice range");
  CheckNear(frame.GetShortSide(), std::min(b[1] - b[0], b[3] - b[2]), 1e-12, name + " short side");

  // Round trips world <-> (u, v) <-> index.
  const double world[3] = { 1.25, 7.5, 20.0 };
  double u, v;
  frame.WorldToSlice(world, u, v);
  CheckNear(u, world[uAxis], 0, name + " world->u");
  CheckNear(v, world[vAxis], 0, name + " world->v");
  double back[3];
  frame.SliceToWorld(u, v, world[nAxis], back);
  Check(back[0] == world[0] && back[1] == world[1] && back[2] == world[2], name + " u,v->world");
  CheckNear(frame.UToIndex(frame.IndexToU(17.25)), 17.25, 1e-12, name + " u index round trip");
  CheckNear(frame.IndexToV(3.0), Origin[vAxis] + 3.0 * Spacing[vAxis], 1e-12, name + " v index");

  // Landmarks of a lens off-centre, R = 9, Ri = 7 world units.
  const double cu = b[0] + 0.4 * (b[1] - b[0]);
  const double cv = b[2] + 0.55 * (b[3] - b[2]);
  const double R = 9.0, Ri = 7.0;
  const double px = frame.GetPixelSize();
  vtkFisheyeLensLandmarks lm;
  lm.Compute(frame, cu, cv, R, Ri);
  const double midU = 0.5 * (b[0] + b[1]), midV = 0.5 * (b[2] + b[3]);
  const double border[8][2] = { { b[0], b[2] }, { midU, b[2] }, { b[1], b[2] }, { b[1], midV },
    { b[1], b[3] }, { midU, b[3] }, { b[0], b[3] }, { b[0], midV } };
  for (int i = 0; i < 8; ++i)
  {
    const std::string id = name + " border landmark " + std::to_string(i);
    CheckNear(lm.GetSource(i)[0], border[i][0], 1e-12, id + " u");
    CheckNear(lm.GetSource(i)[1], border[i][1], 1e-12, id + " v");
    Check(lm.GetTarget(i)[0] == lm.GetSource(i)[0] && lm.GetTarget(i)[1] == lm.GetSource(i)[1],
      id + " fixed");
  }
  for (int k = 0; k < 8; ++k)
  {
    const double a = k * 3.14159265358979323846 / 4.0;
    const struct
    {
      int Id;
      double SourceR, TargetR;
    } rings[3] = { { 8 + k, R + 15 * px, R + 15 * px }, { 16 + k, R + 80 * px, R + 80 * px },
      { 24 + k, R, Ri } };
    for (const auto& ring : rings)
    {
      const std::string id = name + " ring landmark " + std::to_string(ring.Id);
      CheckNear(lm.GetSource(ring.Id)[0], cu + ring.SourceR * std::cos(a), 1e-12, id + " src u");
      CheckNear(lm.GetSource(ring.Id)[1], cv + ring.SourceR * std::sin(a), 1e-12, id + " src v");
      CheckNear(lm.GetTarget(ring.Id)[0], cu + ring.TargetR * std::cos(a), 1e-12, id + " dst u");
      CheckNear(lm.GetTarget(ring.Id)[1], cv + ring.TargetR * std::sin(a), 1e-12, id + " dst v");
    }
  }

  // The spline interpolates its landmarks: T(source_i) = target_i.
  vtkFisheyeThinPlateSplineMapping mapping;
  mapping.SetLandmarks(lm);
  Check(mapping.GetTransform()->GetBasis() == VTK_RBF_R2LOGR, name + " R2LogR basis");
  CheckNear(mapping.GetTransform()->GetSigma(), 1.0, 0, name + " sigma 1");
  double worst = 0.0;
  for (int i = 0; i < vtkFisheyeLensLandmarks::NumberOfLandmarks; ++i)
  {
    double p[2];
    mapping.Map(lm.GetSource(i)[0], lm.GetSource(i)[1], p);
    worst =
      std::max({ worst, std::abs(p[0] - lm.GetTarget(i)[0]), std::abs(p[1] - lm.GetTarget(i)[1]) });
  }
  CheckNear(worst, 0.0, 1e-6 * (b[1] - b[0]), name + " max |T(source) - target|");

  // Map() evaluates the spline vtkThinPlateSplineTransform solved, without it: same values.
  double mapVsVtk = 0.0;
  for (int k = 0; k < 500; ++k)
  {
    const double p3[3] = { b[0] - 5 + (b[1] - b[0] + 10) * ((k * 37) % 101) / 100.0,
      b[2] - 5 + (b[3] - b[2] + 10) * ((k * 53) % 97) / 96.0, 0.0 };
    double q3[3], p2[2];
    mapping.GetTransform()->TransformPoint(p3, q3);
    mapping.Map(p3[0], p3[1], p2);
    mapVsVtk = std::max({ mapVsVtk, std::abs(p2[0] - q3[0]), std::abs(p2[1] - q3[1]) });
  }
  CheckNear(mapVsVtk, 0.0, 1e-9 * (b[1] - b[0]), name + " Map() == vtkThinPlateSplineTransform");

  // Magnification: the lens centre stays put (up to the spline's slight asymmetry: the border
  // landmarks are not symmetric about an off-centre lens); a point at R / 4 maps inwards.
  double c[2], q[2];
  mapping.Map(cu, cv, c);
  CheckNear(c[0], cu, 0.5 * px, name + " T(centre) u");
  CheckNear(c[1], cv, 0.5 * px, name + " T(centre) v");
  mapping.Map(cu + 0.25 * R, cv, q);
  Check(q[0] - cu < 0.25 * R && q[0] - cu > 0.0, name + " T(centre + R/4) is pulled inwards");
}
}

int main()
{
  CheckFrame(vtkFisheyeSliceFrame::XY, 0, 1, 2);
  CheckFrame(vtkFisheyeSliceFrame::YZ, 1, 2, 0);
  CheckFrame(vtkFisheyeSliceFrame::XZ, 0, 2, 1);
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
