// The fast path's accuracy: positions from vtkFisheyeDisplacementGrid against the exact thin-plate
// spline at every pixel, for the thesis' range of lenses (R from 2 to 220 px, Ri from R - 22 px
// or 1 px up to R), centred and near edges and corners. Target: within 0.05 px everywhere.
#include "FisheyeTestUtilities.h"

#include "vtkFisheyeDisplacementGrid.h"
#include "vtkFisheyeLensLandmarks.h"
#include "vtkFisheyeSliceFrame.h"
#include "vtkFisheyeThinPlateSplineMapping.h"
#include "vtkFisheyeThinPlateSplineProfile.h"

#include <cstdlib>
#include <string>
#include <vector>

using namespace FisheyeTest;

namespace
{
double MaxError(int nu, int nv, double su, double sv, double cuFraction, double cvFraction,
  double radiusPx, double innerPx, long long& nodes)
{
  const int ext[6] = { 0, nu - 1, 0, nv - 1, 0, 0 };
  const double origin[3] = { -3.0, 7.0, 0.0 };
  const double spacing[3] = { su, sv, 1.0 };
  const vtkFisheyeSliceFrame frame(vtkFisheyeSliceFrame::XY, ext, origin, spacing);
  const double px = frame.GetPixelSize();
  double b[4];
  frame.GetBounds(b);
  const double cu = b[0] + cuFraction * (b[1] - b[0]);
  const double cv = b[2] + cvFraction * (b[3] - b[2]);
  vtkFisheyeThinPlateSplineProfile profile;
  vtkFisheyeLensProfile::Lens lens;
  lens.CenterU = cu;
  lens.CenterV = cv;
  lens.Radius = radiusPx * px;
  lens.InnerRadius = innerPx * px;
  std::string why;
  profile.SetLens(frame, lens, why);
  vtkFisheyeThinPlateSplineMapping& mapping = profile.GetMapping();
  vtkFisheyeDisplacementGrid grid;
  grid.Build(profile, 0);
  nodes = grid.GetNumberOfNodes();
  std::vector<float> row(2 * static_cast<size_t>(nu));
  double worst = 0.0;
  for (int j = 0; j < nv; ++j)
  {
    grid.ComputeRow(j, row.data());
    for (int i = 0; i < nu; ++i)
    {
      double p[2];
      mapping.Map(frame.IndexToU(i), frame.IndexToV(j), p);
      const double ei = row[2 * i] - frame.UToIndex(p[0]);
      const double ej = row[2 * i + 1] - frame.VToIndex(p[1]);
      // In pixels of the smaller spacing, the unit of the target.
      const double e = std::hypot(ei * su, ej * sv) / px;
      worst = std::max(worst, e);
    }
  }
  return worst;
}
}

int main()
{
  const struct
  {
    int NU, NV;
    double SU, SV, CU, CV, R, Ri;
  } cases[] = {
    { 600, 500, 1.0, 1.0, 0.5, 0.5, 80, 70 },     // thesis default
    { 600, 500, 1.0, 1.0, 0.5, 0.5, 80, 58 },     // strongest at R 80
    { 600, 500, 1.0, 1.0, 0.1, 0.9, 80, 60 },     // near a corner
    { 700, 700, 1.0, 1.0, 0.5, 0.5, 220, 198 },   // largest, strongest
    { 400, 400, 1.0, 1.0, 0.5, 0.5, 33, 26.7 },   // small lens
    { 400, 400, 1.0, 1.0, 0.45, 0.5, 20, 12 },    // R 20, Ri at R - 8
    { 300, 300, 1.0, 1.0, 0.5, 0.5, 10, 4 },      // R 10
    { 300, 300, 1.0, 1.0, 0.5, 0.5, 9, 1 },       // below 10 px: Ri down to 1 px
    { 300, 300, 1.0, 1.0, 0.5, 0.5, 2, 1 },       // smallest
    { 500, 300, 0.5, 1.3, 0.6, 0.4, 80, 66 },     // anisotropic spacing
    { 640, 320, 10.5, 10.5, 0.58, 0.46, 80, 70 }, // the phantom's spacing
    { 2048, 2048, 1.0, 1.0, 0.5, 0.5, 80, 70 },   // large slice: the coarse levels matter
    { 2048, 1536, 1.0, 1.0, 0.9, 0.15, 150, 128 } // large slice, lens near a corner
  };
  for (const auto& c : cases)
  {
    long long nodes = 0;
    const double e = MaxError(c.NU, c.NV, c.SU, c.SV, c.CU, c.CV, c.R, c.Ri, nodes);
    std::ostringstream what;
    what << c.NU << "x" << c.NV << " spacing " << c.SU << "/" << c.SV << " R " << c.R << " px Ri "
         << c.Ri << " px: max error " << e << " px (" << nodes << " nodes)";
    std::cout << what.str() << std::endl;
    Check(e <= 0.05, what.str());
  }
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
