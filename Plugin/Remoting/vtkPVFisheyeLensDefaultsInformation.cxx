#include "vtkPVFisheyeLensDefaultsInformation.h"

#include "vtkAlgorithm.h"
#include "vtkClientServerStream.h"
#include "vtkDataObject.h"
#include "vtkFisheyeSliceFilter.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>

vtkStandardNewMacro(vtkPVFisheyeLensDefaultsInformation);

namespace
{
// Axis along the normal of a slice orientation (XY: z, YZ: x, XZ: y).
int NormalAxis(int orientation)
{
  return orientation == vtkFisheyeSliceFilter::SLICE_YZ
    ? 0
    : (orientation == vtkFisheyeSliceFilter::SLICE_XZ ? 1 : 2);
}

bool ValidOrientation(int orientation)
{
  return orientation >= vtkFisheyeSliceFilter::SLICE_XY &&
    orientation <= vtkFisheyeSliceFilter::SLICE_XZ;
}
}

//------------------------------------------------------------------------------
vtkPVFisheyeLensDefaultsInformation::vtkPVFisheyeLensDefaultsInformation()
{
  // Every rank updates its input's information: a reader's RequestInformation may be collective.
  this->RootOnly = 0;
}

//------------------------------------------------------------------------------
vtkPVFisheyeLensDefaultsInformation::~vtkPVFisheyeLensDefaultsInformation() = default;

//------------------------------------------------------------------------------
void vtkPVFisheyeLensDefaultsInformation::CopyFromObject(vtkObject* object)
{
  this->HasInput = false;
  for (OrientationDefaults& d : this->Defaults)
  {
    d = OrientationDefaults();
  }
  vtkFisheyeSliceFilter* filter = vtkFisheyeSliceFilter::SafeDownCast(object);
  if (!filter || filter->GetNumberOfInputPorts() < 1 || filter->GetNumberOfInputConnections(0) < 1)
  {
    return;
  }
  // Only the producer's information: the filter's own RequestInformation would run with the
  // orientation and SliceIndex it has now, which the caller is about to change.
  vtkAlgorithm* producer = filter->GetInputAlgorithm(0, 0);
  vtkInformation* inInfo = filter->GetInputInformation(0, 0);
  if (!producer || !inInfo)
  {
    return;
  }
  producer->UpdateInformation();
  if (!inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return;
  }
  int extent[6];
  double origin[3] = { 0.0, 0.0, 0.0 };
  double spacing[3] = { 1.0, 1.0, 1.0 };
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  if (inInfo->Has(vtkDataObject::ORIGIN()))
  {
    inInfo->Get(vtkDataObject::ORIGIN(), origin);
  }
  if (inInfo->Has(vtkDataObject::SPACING()))
  {
    inInfo->Get(vtkDataObject::SPACING(), spacing);
  }
  for (int orientation = 0; orientation < 3; ++orientation)
  {
    OrientationDefaults& d = this->Defaults[orientation];
    d.Valid = vtkFisheyeSliceFilter::GetLensDefaults(
      orientation, extent, origin, spacing, d.SliceIndex, d.Center, d.Radius, d.InnerRadius);
    const int n = NormalAxis(orientation);
    d.SliceIndexRange[0] = extent[2 * n];
    d.SliceIndexRange[1] = extent[2 * n + 1];
    this->HasInput = this->HasInput || d.Valid;
  }
}

//------------------------------------------------------------------------------
void vtkPVFisheyeLensDefaultsInformation::AddInformation(vtkPVInformation* other)
{
  vtkPVFisheyeLensDefaultsInformation* info =
    vtkPVFisheyeLensDefaultsInformation::SafeDownCast(other);
  if (info && info->HasInput && !this->HasInput)
  {
    this->HasInput = true;
    std::copy(info->Defaults, info->Defaults + 3, this->Defaults);
  }
}

//------------------------------------------------------------------------------
void vtkPVFisheyeLensDefaultsInformation::CopyToStream(vtkClientServerStream* css)
{
  css->Reset();
  *css << vtkClientServerStream::Reply << this->HasInput;
  for (const OrientationDefaults& d : this->Defaults)
  {
    *css << d.Valid << d.SliceIndexRange[0] << d.SliceIndexRange[1] << d.SliceIndex << d.Center[0]
         << d.Center[1] << d.Center[2] << d.Radius << d.InnerRadius;
  }
  *css << vtkClientServerStream::End;
}

//------------------------------------------------------------------------------
void vtkPVFisheyeLensDefaultsInformation::CopyFromStream(const vtkClientServerStream* css)
{
  int arg = 0;
  bool ok = css->GetArgument(0, arg++, &this->HasInput);
  for (OrientationDefaults& d : this->Defaults)
  {
    ok = ok && css->GetArgument(0, arg++, &d.Valid) &&
      css->GetArgument(0, arg++, &d.SliceIndexRange[0]) &&
      css->GetArgument(0, arg++, &d.SliceIndexRange[1]) &&
      css->GetArgument(0, arg++, &d.SliceIndex) && css->GetArgument(0, arg++, &d.Center[0]) &&
      css->GetArgument(0, arg++, &d.Center[1]) && css->GetArgument(0, arg++, &d.Center[2]) &&
      css->GetArgument(0, arg++, &d.Radius) && css->GetArgument(0, arg++, &d.InnerRadius);
  }
  if (!ok)
  {
    vtkErrorMacro("Error parsing the lens defaults from the stream.");
    this->HasInput = false;
  }
}

//------------------------------------------------------------------------------
bool vtkPVFisheyeLensDefaultsInformation::GetDefaults(
  int orientation, int& sliceIndex, double center[3], double& radius, double& innerRadius) const
{
  if (!ValidOrientation(orientation) || !this->Defaults[orientation].Valid)
  {
    return false;
  }
  const OrientationDefaults& d = this->Defaults[orientation];
  sliceIndex = d.SliceIndex;
  std::copy(d.Center, d.Center + 3, center);
  radius = d.Radius;
  innerRadius = d.InnerRadius;
  return true;
}

//------------------------------------------------------------------------------
bool vtkPVFisheyeLensDefaultsInformation::GetSliceIndexRange(int orientation, int range[2]) const
{
  if (!ValidOrientation(orientation) || !this->Defaults[orientation].Valid)
  {
    return false;
  }
  range[0] = this->Defaults[orientation].SliceIndexRange[0];
  range[1] = this->Defaults[orientation].SliceIndexRange[1];
  return true;
}

//------------------------------------------------------------------------------
void vtkPVFisheyeLensDefaultsInformation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HasInput: " << this->HasInput << "\n";
  const char* names[3] = { "XY", "YZ", "XZ" };
  for (int o = 0; o < 3; ++o)
  {
    const OrientationDefaults& d = this->Defaults[o];
    os << indent << "Defaults " << names[o] << ": Valid " << d.Valid << ", SliceIndexRange ["
       << d.SliceIndexRange[0] << ", " << d.SliceIndexRange[1] << "], SliceIndex " << d.SliceIndex
       << ", Center (" << d.Center[0] << ", " << d.Center[1] << ", " << d.Center[2] << "), Radius "
       << d.Radius << ", InnerRadius " << d.InnerRadius << "\n";
  }
}
