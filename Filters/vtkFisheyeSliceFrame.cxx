#include "vtkFisheyeSliceFrame.h"

#include <algorithm>
#include <cmath>

//------------------------------------------------------------------------------
vtkFisheyeSliceFrame::vtkFisheyeSliceFrame(
  int orientation, const int extent[6], const double origin[3], const double spacing[3])
{
  this->Orientation = (orientation >= XY && orientation <= XZ) ? orientation : XY;
  vtkFisheyeSliceFrame::GetAxes(this->Orientation, this->Axes[0], this->Axes[1], this->Axes[2]);
  for (int k = 0; k < 3; ++k)
  {
    const int axis = this->Axes[k];
    this->Extent[2 * k] = extent[2 * axis];
    this->Extent[2 * k + 1] = extent[2 * axis + 1];
    this->Origin[k] = origin[axis];
    this->Spacing[k] = spacing[axis];
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFrame::GetAxes(int orientation, int& uAxis, int& vAxis, int& normalAxis)
{
  switch (orientation)
  {
    case YZ:
      uAxis = 1;
      vAxis = 2;
      normalAxis = 0;
      break;
    case XZ:
      uAxis = 0;
      vAxis = 2;
      normalAxis = 1;
      break;
    case XY:
    default:
      uAxis = 0;
      vAxis = 1;
      normalAxis = 2;
      break;
  }
}

//------------------------------------------------------------------------------
const char* vtkFisheyeSliceFrame::GetOrientationName(int orientation)
{
  switch (orientation)
  {
    case XY:
      return "XY";
    case YZ:
      return "YZ";
    case XZ:
      return "XZ";
    default:
      return "?";
  }
}

//------------------------------------------------------------------------------
double vtkFisheyeSliceFrame::GetPixelSize() const
{
  return std::min(std::abs(this->Spacing[0]), std::abs(this->Spacing[1]));
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFrame::GetBounds(double bounds[4]) const
{
  for (int k = 0; k < 2; ++k)
  {
    const double a = this->Origin[k] + this->Extent[2 * k] * this->Spacing[k];
    const double b = this->Origin[k] + this->Extent[2 * k + 1] * this->Spacing[k];
    bounds[2 * k] = std::min(a, b);
    bounds[2 * k + 1] = std::max(a, b);
  }
}

//------------------------------------------------------------------------------
double vtkFisheyeSliceFrame::GetShortSide() const
{
  double b[4];
  this->GetBounds(b);
  return std::min(b[1] - b[0], b[3] - b[2]);
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFrame::GetCenter(double& u, double& v) const
{
  double b[4];
  this->GetBounds(b);
  u = 0.5 * (b[0] + b[1]);
  v = 0.5 * (b[2] + b[3]);
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFrame::WorldToSlice(const double world[3], double& u, double& v) const
{
  u = world[this->Axes[0]];
  v = world[this->Axes[1]];
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFrame::SliceToWorld(
  double u, double v, double normalCoordinate, double world[3]) const
{
  world[this->Axes[0]] = u;
  world[this->Axes[1]] = v;
  world[this->Axes[2]] = normalCoordinate;
}

//------------------------------------------------------------------------------
bool vtkFisheyeSliceFrame::operator==(const vtkFisheyeSliceFrame& other) const
{
  return this->Orientation == other.Orientation &&
    std::equal(this->Extent, this->Extent + 6, other.Extent) &&
    std::equal(this->Origin, this->Origin + 3, other.Origin) &&
    std::equal(this->Spacing, this->Spacing + 3, other.Spacing);
}
