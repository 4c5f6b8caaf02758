#include "vtkPVFisheyeProbeInformation.h"

#include "vtkClientServerStream.h"
#include "vtkFisheyeSliceFilter.h"
#include "vtkMultiProcessController.h"
#include "vtkMultiProcessStream.h"
#include "vtkObjectFactory.h"
#include "vtkProcessModule.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkPVFisheyeProbeInformation);

static_assert(vtkPVFisheyeProbeInformation::ResultSize == vtkFisheyeSliceFilter::ProbeResultSize,
  "the probe information carries the filter's probe result");

namespace
{
// How much a status knows: the value > the position only > nothing.
int Knowledge(int status)
{
  switch (status)
  {
    case vtkFisheyeSliceFilter::PROBE_VALUE_HERE:
      return 2;
    case vtkFisheyeSliceFilter::PROBE_VALUE_ELSEWHERE:
      return 1;
    default:
      return 0;
  }
}
}

//------------------------------------------------------------------------------
vtkPVFisheyeProbeInformation::vtkPVFisheyeProbeInformation()
{
  // Every rank probes: the value lives on the rank whose piece holds the voxel.
  this->RootOnly = 0;
  this->Clear();
}

//------------------------------------------------------------------------------
vtkPVFisheyeProbeInformation::~vtkPVFisheyeProbeInformation() = default;

//------------------------------------------------------------------------------
void vtkPVFisheyeProbeInformation::Clear()
{
  this->Status = vtkFisheyeSliceFilter::PROBE_OFF_SLICE;
  std::fill(this->Result, this->Result + ResultSize, std::nan(""));
  this->Result[0] = 0.0;
}

//------------------------------------------------------------------------------
void vtkPVFisheyeProbeInformation::Merge(int status, const double result[ResultSize])
{
  if (Knowledge(status) > Knowledge(this->Status))
  {
    this->Status = status;
    std::copy(result, result + ResultSize, this->Result);
  }
}

//------------------------------------------------------------------------------
void vtkPVFisheyeProbeInformation::CopyFromObject(vtkObject* object)
{
  this->Clear();
  if (vtkFisheyeSliceFilter* filter = vtkFisheyeSliceFilter::SafeDownCast(object))
  {
    this->Status = filter->Probe(this->Point, this->Result);
  }
  // Symmetric MPI mode: ParaView gathers on each rank alone, every rank asks (it runs the same
  // script), so the ranks merge here, collectively.
  vtkProcessModule* pm = vtkProcessModule::GetProcessModule();
  vtkMultiProcessController* controller = pm ? pm->GetGlobalController() : nullptr;
  if (pm && pm->GetSymmetricMPIMode() && controller && controller->GetNumberOfProcesses() > 1)
  {
    const int n = controller->GetNumberOfProcesses();
    double mine[ResultSize + 1];
    mine[0] = this->Status;
    std::copy(this->Result, this->Result + ResultSize, mine + 1);
    std::vector<double> all(static_cast<size_t>(n) * (ResultSize + 1));
    controller->AllGather(mine, all.data(), ResultSize + 1);
    this->Clear();
    for (int p = 0; p < n; ++p)
    {
      const double* theirs = all.data() + static_cast<size_t>(p) * (ResultSize + 1);
      this->Merge(static_cast<int>(theirs[0]), theirs + 1);
    }
  }
}

//------------------------------------------------------------------------------
void vtkPVFisheyeProbeInformation::AddInformation(vtkPVInformation* other)
{
  if (vtkPVFisheyeProbeInformation* info = vtkPVFisheyeProbeInformation::SafeDownCast(other))
  {
    this->Merge(info->Status, info->Result);
  }
}

//------------------------------------------------------------------------------
void vtkPVFisheyeProbeInformation::CopyToStream(vtkClientServerStream* css)
{
  css->Reset();
  *css << vtkClientServerStream::Reply << this->Status;
  for (double value : this->Result)
  {
    *css << value;
  }
  *css << vtkClientServerStream::End;
}

//------------------------------------------------------------------------------
void vtkPVFisheyeProbeInformation::CopyFromStream(const vtkClientServerStream* css)
{
  bool ok = css->GetArgument(0, 0, &this->Status);
  for (int i = 0; ok && i < ResultSize; ++i)
  {
    ok = css->GetArgument(0, i + 1, &this->Result[i]);
  }
  if (!ok)
  {
    vtkErrorMacro("Error parsing the lens probe from the stream.");
    this->Clear();
  }
}

//------------------------------------------------------------------------------
void vtkPVFisheyeProbeInformation::CopyParametersToStream(vtkMultiProcessStream& stream)
{
  stream << 0x7e5e << this->Point[0] << this->Point[1] << this->Point[2];
}

//------------------------------------------------------------------------------
void vtkPVFisheyeProbeInformation::CopyParametersFromStream(vtkMultiProcessStream& stream)
{
  int magic = 0;
  stream >> magic >> this->Point[0] >> this->Point[1] >> this->Point[2];
  if (magic != 0x7e5e)
  {
    vtkErrorMacro("Magic number mismatch in the lens probe's parameters.");
  }
}

//------------------------------------------------------------------------------
void vtkPVFisheyeProbeInformation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Point: (" << this->Point[0] << ", " << this->Point[1] << ", " << this->Point[2]
     << ")\n";
  os << indent << "Status: " << this->Status << "\n";
  os << indent << "Result:";
  for (double value : this->Result)
  {
    os << " " << value;
  }
  os << "\n";
}
