#include "vtkFisheyeLensRepresentation.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkFisheyeLensConstants.h"
#include "vtkFisheyeLensSizing.h"
#include "vtkFisheyeSliceFrame.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTimeStamp.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
// Largest distance in display pixels between a drawn circle segment and the true circle.
constexpr double ChordErrorPixels = 0.1;
constexpr int MinimumSegments = 64;
constexpr int MaximumSegments = 4096;
// Offsets of the halo and of the coloured lines off the slice plane, in slice pixels.
constexpr double HaloOffsetPixels = 0.25;
constexpr double LineOffsetPixels = 0.5;
}

class vtkFisheyeLensRepresentation::vtkInternals
{
public:
  enum LayerIds
  {
    OutlineHalo = 0,
    InnerHalo,
    CenterHalo,
    Outline,
    Inner,
    CenterMark,
    NumberOfLayers
  };

  struct Layer
  {
    Layer()
    {
      this->Mapper->SetInputData(this->PolyData);
      this->Mapper->ScalarVisibilityOff();
      this->Actor->SetMapper(this->Mapper);
      this->Actor->GetProperty()->LightingOff();
      this->Actor->PickableOff();
    }
    vtkNew<vtkPolyData> PolyData;
    vtkNew<vtkPolyDataMapper> Mapper;
    vtkNew<vtkActor> Actor;
  };

  Layer Layers[NumberOfLayers];

  static bool IsInnerRing(int layer) { return layer == InnerHalo || layer == Inner; }
  vtkTimeStamp BuildTime;
  vtkMTimeType CameraMTime = 0;
  int WindowSize[2] = { 0, 0 };
  int OutlineSegments = 0;
  double Bounds[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };

  static void BuildCircle(vtkPolyData* polyData, const vtkFisheyeSliceFrame& frame, double u,
    double v, double radius, int segments, double normalCoordinate)
  {
    vtkNew<vtkPoints> points;
    points->SetNumberOfPoints(segments);
    vtkNew<vtkCellArray> lines;
    lines->InsertNextCell(segments + 1);
    for (int k = 0; k < segments; ++k)
    {
      const double a = 2.0 * vtkMath::Pi() * k / segments;
      double world[3];
      frame.SliceToWorld(
        u + radius * std::cos(a), v + radius * std::sin(a), normalCoordinate, world);
      points->SetPoint(k, world);
      lines->InsertCellPoint(k);
    }
    lines->InsertCellPoint(0);
    polyData->SetPoints(points);
    polyData->SetLines(lines);
  }

  static void BuildCross(vtkPolyData* polyData, const vtkFisheyeSliceFrame& frame, double u,
    double v, double halfSize, double normalCoordinate)
  {
    vtkNew<vtkPoints> points;
    points->SetNumberOfPoints(4);
    double world[3];
    frame.SliceToWorld(u - halfSize, v, normalCoordinate, world);
    points->SetPoint(0, world);
    frame.SliceToWorld(u + halfSize, v, normalCoordinate, world);
    points->SetPoint(1, world);
    frame.SliceToWorld(u, v - halfSize, normalCoordinate, world);
    points->SetPoint(2, world);
    frame.SliceToWorld(u, v + halfSize, normalCoordinate, world);
    points->SetPoint(3, world);
    vtkNew<vtkCellArray> lines;
    const vtkIdType first[2] = { 0, 1 };
    const vtkIdType second[2] = { 2, 3 };
    lines->InsertNextCell(2, first);
    lines->InsertNextCell(2, second);
    polyData->SetPoints(points);
    polyData->SetLines(lines);
  }

  static int Segments(double radiusPixels)
  {
    if (!(radiusPixels > ChordErrorPixels))
    {
      return MinimumSegments;
    }
    const double angle = 2.0 * std::acos(1.0 - ChordErrorPixels / radiusPixels);
    const double n = std::ceil(2.0 * vtkMath::Pi() / angle);
    return static_cast<int>(
      std::min(std::max(n, static_cast<double>(MinimumSegments)), double(MaximumSegments)));
  }
};

namespace
{
// The slice frame of the representation's image bounds, spacing and orientation.
vtkFisheyeSliceFrame MakeFrame(int orientation, const double bounds[6], const double spacing[3])
{
  int extent[6];
  double origin[3];
  double step[3];
  for (int a = 0; a < 3; ++a)
  {
    step[a] = std::abs(spacing[a]) > 0.0 ? std::abs(spacing[a]) : 1.0;
    origin[a] = std::min(bounds[2 * a], bounds[2 * a + 1]);
    const double length = std::abs(bounds[2 * a + 1] - bounds[2 * a]);
    extent[2 * a] = 0;
    extent[2 * a + 1] = static_cast<int>(std::round(length / step[a]));
  }
  return vtkFisheyeSliceFrame(orientation, extent, origin, step);
}
}

vtkStandardNewMacro(vtkFisheyeLensRepresentation);

//------------------------------------------------------------------------------
vtkFisheyeLensRepresentation::vtkFisheyeLensRepresentation()
  : Radius(vtkFisheyeLensConstants::DefaultRadiusPixels)
  , InnerRadius(vtkFisheyeLensConstants::DefaultInnerRadiusPixels)
  , Profile(vtkFisheyeLensConstants::PROFILE_THESIS_TPS)
  , Magnification(vtkFisheyeLensConstants::DefaultMagnification)
  , Internals(new vtkInternals)
{
  this->InteractionState = Outside;
}

//------------------------------------------------------------------------------
bool vtkFisheyeLensRepresentation::HasInnerRing() const
{
  return this->Profile != vtkFisheyeLensConstants::PROFILE_SARKAR_BROWN;
}

//------------------------------------------------------------------------------
vtkFisheyeLensRepresentation::~vtkFisheyeLensRepresentation() = default;

//------------------------------------------------------------------------------
void vtkFisheyeLensRepresentation::SetSliceOrientation(int orientation)
{
  orientation =
    std::min(std::max(orientation, static_cast<int>(SLICE_XY)), static_cast<int>(SLICE_XZ));
  if (orientation == this->SliceOrientation)
  {
    return;
  }
  this->SliceOrientation = orientation;
  int u, v, n;
  vtkFisheyeSliceFrame::GetAxes(orientation, u, v, n);
  this->SlicePosition = this->Center[n];
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFisheyeLensRepresentation::SetSlicePosition(double position)
{
  int u, v, n;
  vtkFisheyeSliceFrame::GetAxes(this->SliceOrientation, u, v, n);
  if (position == this->SlicePosition && this->Center[n] == position)
  {
    return;
  }
  this->SlicePosition = position;
  this->Center[n] = position;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFisheyeLensRepresentation::SetCenter(double x, double y, double z)
{
  double c[3] = { x, y, z };
  int u, v, n;
  vtkFisheyeSliceFrame::GetAxes(this->SliceOrientation, u, v, n);
  c[n] = this->SlicePosition;
  if (c[0] != this->Center[0] || c[1] != this->Center[1] || c[2] != this->Center[2])
  {
    std::copy(c, c + 3, this->Center);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
double vtkFisheyeLensRepresentation::GetPixelSize() const
{
  const double px =
    MakeFrame(this->SliceOrientation, this->ImageBounds, this->ImageSpacing).GetPixelSize();
  return px > 0.0 ? px : 1.0;
}

//------------------------------------------------------------------------------
int vtkFisheyeLensRepresentation::GetNumberOfOutlineSegments() const
{
  return this->Internals->OutlineSegments;
}

//------------------------------------------------------------------------------
bool vtkFisheyeLensRepresentation::DisplayToSlice(double x, double y, double world[3])
{
  vtkRenderer* ren = this->Renderer;
  if (!ren || !ren->GetActiveCamera())
  {
    return false;
  }
  double p[2][3];
  for (int k = 0; k < 2; ++k)
  {
    ren->SetDisplayPoint(x, y, static_cast<double>(k));
    ren->DisplayToWorld();
    const double* w = ren->GetWorldPoint();
    if (w[3] == 0.0)
    {
      return false;
    }
    for (int a = 0; a < 3; ++a)
    {
      p[k][a] = w[a] / w[3];
    }
  }
  int u, v, n;
  vtkFisheyeSliceFrame::GetAxes(this->SliceOrientation, u, v, n);
  const double d[3] = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
  if (std::abs(d[n]) <= 1e-12 * vtkMath::Norm(d))
  {
    return false;
  }
  const double t = (this->SlicePosition - p[0][n]) / d[n];
  for (int a = 0; a < 3; ++a)
  {
    world[a] = p[0][a] + t * d[a];
  }
  world[n] = this->SlicePosition;
  return true;
}

//------------------------------------------------------------------------------
double vtkFisheyeLensRepresentation::InPlaneDistance(const double world[3]) const
{
  int u, v, n;
  vtkFisheyeSliceFrame::GetAxes(this->SliceOrientation, u, v, n);
  return std::hypot(world[u] - this->Center[u], world[v] - this->Center[v]);
}

//------------------------------------------------------------------------------
double vtkFisheyeLensRepresentation::DisplayScale()
{
  vtkRenderer* ren = this->Renderer;
  if (!ren || !ren->GetActiveCamera() || !ren->GetRenderWindow())
  {
    return 0.0;
  }
  const int* size = ren->GetRenderWindow()->GetSize();
  if (!size || size[0] <= 0 || size[1] <= 0)
  {
    return 0.0;
  }
  int u, v, n;
  vtkFisheyeSliceFrame::GetAxes(this->SliceOrientation, u, v, n);
  const double length = std::max(std::abs(this->Radius), this->GetPixelSize());
  double display[3][3];
  for (int k = 0; k < 3; ++k)
  {
    double p[3] = { this->Center[0], this->Center[1], this->Center[2] };
    if (k > 0)
    {
      p[k == 1 ? u : v] += length;
    }
    ren->SetWorldPoint(p[0], p[1], p[2], 1.0);
    ren->WorldToDisplay();
    ren->GetDisplayPoint(display[k]);
  }
  const double du = std::hypot(display[1][0] - display[0][0], display[1][1] - display[0][1]);
  const double dv = std::hypot(display[2][0] - display[0][0], display[2][1] - display[0][1]);
  return 0.5 * (du + dv) / length;
}

//------------------------------------------------------------------------------
void vtkFisheyeLensRepresentation::PlaceWidget(double bounds[6])
{
  double b[6];
  for (int a = 0; a < 3; ++a)
  {
    b[2 * a] = std::min(bounds[2 * a], bounds[2 * a + 1]);
    b[2 * a + 1] = std::max(bounds[2 * a], bounds[2 * a + 1]);
  }
  this->SetImageBounds(b);
  const vtkFisheyeSliceFrame frame = MakeFrame(this->SliceOrientation, b, this->ImageSpacing);
  const int n = frame.GetNormalAxis();
  if (!(this->SlicePosition >= b[2 * n] && this->SlicePosition <= b[2 * n + 1]))
  {
    this->SlicePosition = 0.5 * (b[2 * n] + b[2 * n + 1]);
  }
  double cu, cv;
  frame.GetCenter(cu, cv);
  frame.SliceToWorld(cu, cv, this->SlicePosition, this->Center);
  this->Placed = 1;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFisheyeLensRepresentation::BuildRepresentation()
{
  vtkInternals& in = *this->Internals;
  vtkRenderer* ren = this->Renderer;
  vtkCamera* camera = ren ? ren->GetActiveCamera() : nullptr;
  const vtkMTimeType cameraMTime = camera ? camera->GetMTime() : 0;
  int windowSize[2] = { 0, 0 };
  if (ren && ren->GetRenderWindow())
  {
    const int* size = ren->GetRenderWindow()->GetSize();
    windowSize[0] = size[0];
    windowSize[1] = size[1];
  }
  if (this->GetMTime() <= in.BuildTime && cameraMTime == in.CameraMTime &&
    windowSize[0] == in.WindowSize[0] && windowSize[1] == in.WindowSize[1])
  {
    return;
  }

  const vtkFisheyeSliceFrame frame =
    MakeFrame(this->SliceOrientation, this->ImageBounds, this->ImageSpacing);
  const double px = this->GetPixelSize();
  const int n = frame.GetNormalAxis();
  double cu, cv;
  frame.WorldToSlice(this->Center, cu, cv);

  // Display pixels per world unit; without a view assume one display pixel per slice pixel.
  double scale = this->DisplayScale();
  if (!(scale > 0.0))
  {
    scale = 1.0 / px;
  }

  // Lift the lines off the plane towards the camera.
  double side = 1.0;
  if (camera)
  {
    side = camera->GetPosition()[n] >= this->SlicePosition ? 1.0 : -1.0;
  }
  const double haloN = this->SlicePosition + side * HaloOffsetPixels * px;
  const double lineN = this->SlicePosition + side * LineOffsetPixels * px;

  const int outlineSegments = vtkInternals::Segments(std::abs(this->Radius) * scale);
  const int innerSegments = vtkInternals::Segments(std::abs(this->InnerRadius) * scale);
  const double cross = this->CenterMarkSize / scale;
  vtkInternals::Layer* L = in.Layers;
  vtkInternals::BuildCircle(
    L[vtkInternals::OutlineHalo].PolyData, frame, cu, cv, this->Radius, outlineSegments, haloN);
  vtkInternals::BuildCircle(
    L[vtkInternals::Outline].PolyData, frame, cu, cv, this->Radius, outlineSegments, lineN);
  vtkInternals::BuildCircle(
    L[vtkInternals::InnerHalo].PolyData, frame, cu, cv, this->InnerRadius, innerSegments, haloN);
  vtkInternals::BuildCircle(
    L[vtkInternals::Inner].PolyData, frame, cu, cv, this->InnerRadius, innerSegments, lineN);
  vtkInternals::BuildCross(L[vtkInternals::CenterHalo].PolyData, frame, cu, cv, cross, haloN);
  vtkInternals::BuildCross(L[vtkInternals::CenterMark].PolyData, frame, cu, cv, cross, lineN);

  const double outlineWidth = this->LineWidth;
  const double thinWidth = std::max(1.0, 0.5 * this->LineWidth);
  const double widths[vtkInternals::NumberOfLayers] = { outlineWidth + 2.0, thinWidth + 2.0,
    thinWidth + 2.0, outlineWidth, thinWidth, thinWidth };
  for (int k = 0; k < vtkInternals::NumberOfLayers; ++k)
  {
    L[k].Actor->SetVisibility(this->IsLayerShown(k));
    vtkProperty* property = L[k].Actor->GetProperty();
    property->SetColor(k < vtkInternals::Outline ? this->HaloColor : this->LensColor);
    property->SetLineWidth(static_cast<float>(widths[k]));
  }

  in.OutlineSegments = outlineSegments;
  in.CameraMTime = cameraMTime;
  in.WindowSize[0] = windowSize[0];
  in.WindowSize[1] = windowSize[1];
  in.BuildTime.Modified();
}

//------------------------------------------------------------------------------
int vtkFisheyeLensRepresentation::ComputeInteractionState(int X, int Y, int vtkNotUsed(modify))
{
  this->InteractionState = Outside;
  double p[3];
  const double scale = this->DisplayScale();
  if (!this->LensVisibility || !(scale > 0.0) || !this->DisplayToSlice(X, Y, p))
  {
    return this->InteractionState;
  }
  const double tolerance = this->Tolerance / scale;
  const double d = this->InPlaneDistance(p);
  const double toOutline = std::abs(d - this->Radius);
  // Sarkar-Brown has no inner ring to grab.
  const double toInner =
    this->HasInnerRing() ? std::abs(d - this->InnerRadius) : std::numeric_limits<double>::max();
  if (toOutline <= tolerance && toOutline <= toInner)
  {
    this->InteractionState = OnOutline;
  }
  else if (toInner <= tolerance)
  {
    this->InteractionState = OnInnerRing;
  }
  else if (d < this->Radius)
  {
    this->InteractionState = Inside;
  }
  return this->InteractionState;
}

//------------------------------------------------------------------------------
void vtkFisheyeLensRepresentation::StartWidgetInteraction(double eventPos[2])
{
  this->StartEventPosition[0] = eventPos[0];
  this->StartEventPosition[1] = eventPos[1];
  this->StartEventPosition[2] = 0.0;
  this->StartPointValid = this->DisplayToSlice(eventPos[0], eventPos[1], this->StartPoint);
  std::copy(this->Center, this->Center + 3, this->StartCenter);
  this->StartRadius = this->Radius;
  this->StartInnerRadius = this->InnerRadius;
}

//------------------------------------------------------------------------------
void vtkFisheyeLensRepresentation::WidgetInteraction(double eventPos[2])
{
  double p[3];
  if (!this->StartPointValid || !this->DisplayToSlice(eventPos[0], eventPos[1], p))
  {
    return;
  }
  const double px = this->GetPixelSize();
  int u, v, n;
  vtkFisheyeSliceFrame::GetAxes(this->SliceOrientation, u, v, n);
  auto distanceFromStartCenter = [&](const double w[3])
  { return std::hypot(w[u] - this->StartCenter[u], w[v] - this->StartCenter[v]); };
  const double radial = distanceFromStartCenter(p) - distanceFromStartCenter(this->StartPoint);
  switch (this->InteractionState)
  {
    case Inside:
    {
      double c[3];
      std::copy(this->StartCenter, this->StartCenter + 3, c);
      c[u] += p[u] - this->StartPoint[u];
      c[v] += p[v] - this->StartPoint[v];
      this->SetCenter(c);
      break;
    }
    case OnOutline:
    {
      const double r = vtkFisheyeLensSizing::ClampRadius(px, this->StartRadius + radial);
      this->SetRadius(r);
      this->SetInnerRadius(vtkFisheyeLensSizing::ClampInnerRadius(
        this->Profile, px, r, this->StartInnerRadius + (r - this->StartRadius)));
      break;
    }
    case OnInnerRing:
      this->SetInnerRadius(vtkFisheyeLensSizing::ClampInnerRadius(
        this->Profile, px, this->StartRadius, this->StartInnerRadius + radial));
      break;
    default:
      return;
  }
  this->BuildRepresentation();
}

//------------------------------------------------------------------------------
void vtkFisheyeLensRepresentation::EndWidgetInteraction(double vtkNotUsed(eventPos)[2])
{
  this->StartPointValid = false;
}

//------------------------------------------------------------------------------
double* vtkFisheyeLensRepresentation::GetBounds()
{
  int u, v, n;
  vtkFisheyeSliceFrame::GetAxes(this->SliceOrientation, u, v, n);
  const double r = std::abs(this->Radius);
  const double lift = LineOffsetPixels * this->GetPixelSize();
  double* b = this->Internals->Bounds;
  b[2 * u] = this->Center[u] - r;
  b[2 * u + 1] = this->Center[u] + r;
  b[2 * v] = this->Center[v] - r;
  b[2 * v + 1] = this->Center[v] + r;
  b[2 * n] = this->SlicePosition - lift;
  b[2 * n + 1] = this->SlicePosition + lift;
  return b;
}

//------------------------------------------------------------------------------
bool vtkFisheyeLensRepresentation::IsLayerShown(int layer) const
{
  return this->HasInnerRing() || !vtkInternals::IsInnerRing(layer);
}

//------------------------------------------------------------------------------
void vtkFisheyeLensRepresentation::GetActors(vtkPropCollection* actors)
{
  for (auto& layer : this->Internals->Layers)
  {
    actors->AddItem(layer.Actor);
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeLensRepresentation::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& layer : this->Internals->Layers)
  {
    layer.Actor->ReleaseGraphicsResources(window);
  }
}

//------------------------------------------------------------------------------
int vtkFisheyeLensRepresentation::RenderOpaqueGeometry(vtkViewport* viewport)
{
  if (!this->LensVisibility)
  {
    return 0;
  }
  this->BuildRepresentation();
  int count = 0;
  for (int k = 0; k < vtkInternals::NumberOfLayers; ++k)
  {
    if (this->IsLayerShown(k))
    {
      count += this->Internals->Layers[k].Actor->RenderOpaqueGeometry(viewport);
    }
  }
  return count;
}

//------------------------------------------------------------------------------
int vtkFisheyeLensRepresentation::RenderTranslucentPolygonalGeometry(vtkViewport* viewport)
{
  if (!this->LensVisibility)
  {
    return 0;
  }
  int count = 0;
  for (int k = 0; k < vtkInternals::NumberOfLayers; ++k)
  {
    if (this->IsLayerShown(k))
    {
      count += this->Internals->Layers[k].Actor->RenderTranslucentPolygonalGeometry(viewport);
    }
  }
  return count;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkFisheyeLensRepresentation::HasTranslucentPolygonalGeometry()
{
  if (!this->LensVisibility)
  {
    return 0;
  }
  vtkTypeBool result = 0;
  for (int k = 0; k < vtkInternals::NumberOfLayers; ++k)
  {
    if (this->IsLayerShown(k))
    {
      result |= this->Internals->Layers[k].Actor->HasTranslucentPolygonalGeometry();
    }
  }
  return result;
}

//------------------------------------------------------------------------------
void vtkFisheyeLensRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "SliceOrientation: " << vtkFisheyeSliceFrame::GetOrientationName(this->SliceOrientation)
     << "\n";
  os << indent << "SlicePosition: " << this->SlicePosition << "\n";
  os << indent << "Center: (" << this->Center[0] << ", " << this->Center[1] << ", "
     << this->Center[2] << ")\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "InnerRadius: " << this->InnerRadius << "\n";
  os << indent << "Profile: " << vtkFisheyeLensConstants::GetProfileName(this->Profile) << "\n";
  os << indent << "Magnification: " << this->Magnification << "\n";
  os << indent << "LensVisibility: " << (this->LensVisibility ? "On" : "Off") << "\n";
  os << indent << "ImageBounds: (" << this->ImageBounds[0] << ", " << this->ImageBounds[1] << ", "
     << this->ImageBounds[2] << ", " << this->ImageBounds[3] << ", " << this->ImageBounds[4] << ", "
     << this->ImageBounds[5] << ")\n";
  os << indent << "ImageSpacing: (" << this->ImageSpacing[0] << ", " << this->ImageSpacing[1]
     << ", " << this->ImageSpacing[2] << ")\n";
  os << indent << "PixelSize: " << this->GetPixelSize() << "\n";
  os << indent << "LensColor: (" << this->LensColor[0] << ", " << this->LensColor[1] << ", "
     << this->LensColor[2] << ")\n";
  os << indent << "HaloColor: (" << this->HaloColor[0] << ", " << this->HaloColor[1] << ", "
     << this->HaloColor[2] << ")\n";
  os << indent << "LineWidth: " << this->LineWidth << "\n";
  os << indent << "CenterMarkSize: " << this->CenterMarkSize << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "StartPoint: (" << this->StartPoint[0] << ", " << this->StartPoint[1] << ", "
     << this->StartPoint[2] << ")\n";
  os << indent << "StartCenter: (" << this->StartCenter[0] << ", " << this->StartCenter[1] << ", "
     << this->StartCenter[2] << ")\n";
  os << indent << "StartRadius: " << this->StartRadius << "\n";
  os << indent << "StartInnerRadius: " << this->StartInnerRadius << "\n";
  os << indent << "StartPointValid: " << (this->StartPointValid ? "true" : "false") << "\n";
  os << indent << "NumberOfOutlineSegments: " << this->Internals->OutlineSegments << "\n";
}
