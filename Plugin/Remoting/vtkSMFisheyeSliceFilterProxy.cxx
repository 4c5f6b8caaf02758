#include "vtkSMFisheyeSliceFilterProxy.h"

#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVFisheyeLensDefaultsInformation.h"
#include "vtkPVFisheyeProbeInformation.h"
#include "vtkPVXMLElement.h"
#include "vtkProcessModule.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSession.h"
#include "vtkSMSessionProxyManager.h"

#include <algorithm>
#include <cmath>
#include <cstring>

vtkStandardNewMacro(vtkSMFisheyeSliceFilterProxy);

namespace
{
const char* const OrientationProperty = "SliceOrientation";

// In-plane axes (u, v) of a slice orientation (XY: x, y; YZ: y, z; XZ: x, z).
void InPlaneAxes(int orientation, int& u, int& v)
{
  u = orientation == 1 ? 1 : 0;
  v = orientation == 0 ? 1 : 2;
}

// Equal up to the rounding a value may pick up on its way (relative to a length of the data).
bool SameLength(double a, double b, double scale)
{
  return std::abs(a - b) <= 1e-9 * std::max({ std::abs(a), std::abs(b), std::abs(scale) });
}
}

//------------------------------------------------------------------------------
vtkSMFisheyeSliceFilterProxy::vtkSMFisheyeSliceFilterProxy()
{
  this->PushObserverTag = this->AddObserver(
    vtkCommand::UpdatePropertyEvent, this, &vtkSMFisheyeSliceFilterProxy::OnPropertyPushed);
}

//------------------------------------------------------------------------------
vtkSMFisheyeSliceFilterProxy::~vtkSMFisheyeSliceFilterProxy()
{
  this->RemoveObserver(this->PushObserverTag);
}

//------------------------------------------------------------------------------
int vtkSMFisheyeSliceFilterProxy::GetSliceOrientationValue()
{
  vtkSMProperty* prop = this->GetProperty(OrientationProperty);
  if (!prop)
  {
    return -1;
  }
  vtkSMPropertyHelper helper(prop);
  return helper.GetNumberOfElements() == 1 ? helper.GetAsInt() : -1;
}

//------------------------------------------------------------------------------
bool vtkSMFisheyeSliceFilterProxy::HasInput()
{
  vtkSMProperty* prop = this->GetProperty("Input");
  return prop && vtkSMPropertyHelper(prop).GetAsProxy() != nullptr;
}

//------------------------------------------------------------------------------
void vtkSMFisheyeSliceFilterProxy::OnPropertyPushed(vtkObject*, unsigned long, void* name)
{
  if (name && std::strcmp(static_cast<const char*>(name), OrientationProperty) == 0)
  {
    this->LensOrientation = this->GetSliceOrientationValue();
  }
}

//------------------------------------------------------------------------------
void vtkSMFisheyeSliceFilterProxy::UpdateVTKObjects()
{
  bool followed = false;
  if (!this->InFollowOrientation && this->ObjectsCreated && this->LensInitialized &&
    this->LensOrientation >= 0)
  {
    const int orientation = this->GetSliceOrientationValue();
    vtkSMSessionProxyManager* pxm = this->GetSessionProxyManager();
    if (orientation >= 0 && orientation != this->LensOrientation &&
      !(pxm && pxm->GetInLoadXMLState()))
    {
      this->InFollowOrientation = true;
      followed = this->FollowOrientation(this->LensOrientation, orientation);
      this->InFollowOrientation = false;
    }
  }
  this->Superclass::UpdateVTKObjects();
  if (this->ObjectsCreated && this->LensOrientation < 0)
  {
    // The first push (or none, where the XML default is the filter's): the values as given.
    this->LensOrientation = this->GetSliceOrientationValue();
  }
  if (followed && this->HasInput())
  {
    // The information properties (and so the domains) of the new orientation.
    this->UpdatePipelineInformation();
  }
}

//------------------------------------------------------------------------------
bool vtkSMFisheyeSliceFilterProxy::FollowOrientation(int from, int to)
{
  // The defaults are those of the input this push connects.
  this->UpdateProperty("Input");
  if (!this->HasInput())
  {
    return false;
  }
  vtkNew<vtkPVFisheyeLensDefaultsInformation> info;
  this->GatherInformation(info);
  int fromIndex, toIndex, fromRange[2];
  double fromCenter[3], toCenter[3], fromRadius, toRadius, fromInner, toInner;
  if (!info->GetDefaults(from, fromIndex, fromCenter, fromRadius, fromInner) ||
    !info->GetSliceIndexRange(from, fromRange) ||
    !info->GetDefaults(to, toIndex, toCenter, toRadius, toInner))
  {
    return false;
  }

  vtkSMPropertyHelper sliceIndex(this, "SliceIndex");
  const int index = sliceIndex.GetAsInt();
  // The middle slice as the filter has it (floor) or as the IntRangeDomain gave it.
  if (index == fromIndex || index == (fromRange[0] + fromRange[1]) / 2)
  {
    sliceIndex.Set(toIndex);
  }

  vtkSMPropertyHelper center(this, "Center");
  if (center.GetNumberOfElements() == 3)
  {
    double value[3];
    center.Get(value, 3);
    int u, v;
    InPlaneAxes(from, u, v);
    if (SameLength(value[u], fromCenter[u], fromRadius) &&
      SameLength(value[v], fromCenter[v], fromRadius))
    {
      center.Set(toCenter, 3);
    }
  }

  vtkSMPropertyHelper radius(this, "Radius");
  if (SameLength(radius.GetAsDouble(), fromRadius, fromRadius))
  {
    radius.Set(toRadius);
  }
  vtkSMPropertyHelper innerRadius(this, "InnerRadius");
  if (SameLength(innerRadius.GetAsDouble(), fromInner, fromRadius))
  {
    innerRadius.Set(toInner);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkSMFisheyeSliceFilterProxy::UpdatePipelineInformation()
{
  this->Superclass::UpdatePipelineInformation();
  if (this->ObjectsCreated && this->HasInput())
  {
    vtkProcessModule* pm = vtkProcessModule::GetProcessModule();
    if (!this->LensInitialized && pm && pm->GetSymmetricMPIMode())
    {
      this->ApplyInputDefaults();
    }
    this->LensInitialized = true;
  }
}

//------------------------------------------------------------------------------
int vtkSMFisheyeSliceFilterProxy::ReadXMLAttributes(
  vtkSMSessionProxyManager* pm, vtkPVXMLElement* element)
{
  const int status = this->Superclass::ReadXMLAttributes(pm, element);
  this->DefaultsTime.Modified();
  return status;
}

//------------------------------------------------------------------------------
void vtkSMFisheyeSliceFilterProxy::ApplyInputDefaults()
{
  // What the XML's range domains give (Plugin/FisheyeLens.xml): SliceIndex and Center the middle
  // of their information ranges ("mid"), Radius and InnerRadius their minimum ("min"), from the
  // information properties this pipeline update just pulled.
  struct Default
  {
    const char* Property;
    const char* Information;
    bool Middle;
  };
  const Default defaults[] = { { "SliceIndex", "SliceIndexRangeInfo", true },
    { "Center", "InputBoundsInfo", true }, { "Radius", "RadiusInfo", false },
    { "InnerRadius", "InnerRadiusInfo", false } };
  for (const Default& d : defaults)
  {
    vtkSMProperty* prop = this->GetProperty(d.Property);
    vtkSMProperty* info = this->GetProperty(d.Information);
    if (!prop || !info || prop->GetMTime() > this->DefaultsTime)
    {
      continue; // set by the caller (e.g. a keyword argument): kept
    }
    vtkSMPropertyHelper range(info);
    vtkSMPropertyHelper value(prop);
    const unsigned int n = value.GetNumberOfElements();
    if (range.GetNumberOfElements() < 2 * n)
    {
      continue;
    }
    for (unsigned int c = 0; c < n; ++c)
    {
      const double lo = range.GetAsDouble(2 * c);
      const double hi = range.GetAsDouble(2 * c + 1);
      if (std::strcmp(d.Property, "SliceIndex") == 0)
      {
        // vtkSMIntRangeDomain's "mid": (min + max) / 2 in integers.
        value.Set(c, (range.GetAsInt(2 * c) + range.GetAsInt(2 * c + 1)) / 2);
      }
      else
      {
        value.Set(c, d.Middle ? 0.5 * (lo + hi) : lo);
      }
    }
  }
  this->UpdateVTKObjects();
}

//------------------------------------------------------------------------------
int vtkSMFisheyeSliceFilterProxy::LoadXMLState(vtkPVXMLElement* element, vtkSMProxyLocator* locator)
{
  const int status = this->Superclass::LoadXMLState(element, locator);
  this->LensOrientation = this->GetSliceOrientationValue();
  this->LensInitialized = true;
  return status;
}

//------------------------------------------------------------------------------
void vtkSMFisheyeSliceFilterProxy::LoadState(const vtkSMMessage* msg, vtkSMProxyLocator* locator)
{
  this->Superclass::LoadState(msg, locator);
  if (!this->InPropertyInformationUpdate)
  {
    this->LensOrientation = this->GetSliceOrientationValue();
    this->LensInitialized = true;
  }
}

//------------------------------------------------------------------------------
void vtkSMFisheyeSliceFilterProxy::UpdatePropertyInformationInternal(vtkSMProperty* prop)
{
  // The information properties pulled from the server come in through LoadState(): no state.
  const bool wasUpdating = this->InPropertyInformationUpdate;
  this->InPropertyInformationUpdate = true;
  this->Superclass::UpdatePropertyInformationInternal(prop);
  // ProbeResult from every rank of a distributed data server (the root's own probe, pulled
  // above, has the value only where the root's piece holds the voxel; with one process it is
  // the whole answer, and no second round trip is made).
  vtkSMProperty* probeResult = this->GetProperty("ProbeResult");
  vtkSMProperty* probePoint = this->GetProperty("ProbePoint");
  vtkSMSession* session = this->GetSession();
  if (probeResult && probePoint && (!prop || prop == probeResult) && this->ObjectsCreated &&
    session && session->GetNumberOfProcesses(vtkPVSession::DATA_SERVER) > 1 &&
    vtkSMPropertyHelper(probePoint).GetNumberOfElements() == 3 &&
    vtkSMPropertyHelper(probeResult).GetNumberOfElements() == 9)
  {
    double point[3], result[9];
    vtkSMPropertyHelper(probePoint).Get(point, 3);
    this->Probe(point, result);
    vtkSMPropertyHelper(probeResult).Set(result, 9);
  }
  this->InPropertyInformationUpdate = wasUpdating;
}

//------------------------------------------------------------------------------
bool vtkSMFisheyeSliceFilterProxy::Probe(const double point[3], double result[9])
{
  vtkNew<vtkPVFisheyeProbeInformation> info;
  info->SetPoint(point[0], point[1], point[2]);
  this->CreateVTKObjects();
  if (this->ObjectsCreated && this->GetSession())
  {
    this->GatherInformation(info);
  }
  std::copy(
    info->GetResult(), info->GetResult() + vtkPVFisheyeProbeInformation::ResultSize, result);
  return info->GetStatus() != 0;
}

//------------------------------------------------------------------------------
void vtkSMFisheyeSliceFilterProxy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LensOrientation: " << this->LensOrientation << "\n";
  os << indent << "LensInitialized: " << this->LensInitialized << "\n";
  os << indent << "InFollowOrientation: " << this->InFollowOrientation << "\n";
  os << indent << "InPropertyInformationUpdate: " << this->InPropertyInformationUpdate << "\n";
  os << indent << "PushObserverTag: " << this->PushObserverTag << "\n";
  os << indent << "DefaultsTime: " << this->DefaultsTime.GetMTime() << "\n";
}
