#include "vtkFisheyeLensLandmarks.h"

#include "vtkFisheyeSliceFrame.h"

#include <cmath>

//------------------------------------------------------------------------------
void vtkFisheyeLensLandmarks::Compute(const vtkFisheyeSliceFrame& frame, double centerU,
  double centerV, double radius, double innerRadius)
{
  double b[4];
  frame.GetBounds(b);
  const double midU = 0.5 * (b[0] + b[1]);
  const double midV = 0.5 * (b[2] + b[3]);

  // 0-7: corners and edge midpoints, counter-clockwise from (umin, vmin).
  const double border[8][2] = {
    { b[0], b[2] },
    { midU, b[2] },
    { b[1], b[2] },
    { b[1], midV },
    { b[1], b[3] },
    { midU, b[3] },
    { b[0], b[3] },
    { b[0], midV },
  };
  for (int i = 0; i < 8; ++i)
  {
    this->Source[i][0] = this->Target[i][0] = border[i][0];
    this->Source[i][1] = this->Target[i][1] = border[i][1];
  }

  const double px = frame.GetPixelSize();
  const double nearRing = radius + NearRingOffsetPixels * px;
  const double farRing = radius + FarRingOffsetPixels * px;
  const double quarterPi = std::atan(1.0);
  for (int k = 0; k < 8; ++k)
  {
    const double c = std::cos(k * quarterPi);
    const double s = std::sin(k * quarterPi);
    double* src = this->Source[8 + k];
    double* dst = this->Target[8 + k];
    src[0] = dst[0] = centerU + nearRing * c;
    src[1] = dst[1] = centerV + nearRing * s;

    src = this->Source[16 + k];
    dst = this->Target[16 + k];
    src[0] = dst[0] = centerU + farRing * c;
    src[1] = dst[1] = centerV + farRing * s;

    src = this->Source[24 + k];
    dst = this->Target[24 + k];
    src[0] = centerU + radius * c;
    src[1] = centerV + radius * s;
    dst[0] = centerU + innerRadius * c;
    dst[1] = centerV + innerRadius * s;
  }
}
