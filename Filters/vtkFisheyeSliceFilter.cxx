#include "vtkFisheyeSliceFilter.h"

#include "vtkAbstractArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFisheyeArrayRange.h"
#include "vtkFisheyeDisplacementGrid.h"
#include "vtkFisheyeLensProfile.h"
#include "vtkFisheyeParallel.h"
#include "vtkFisheyeSliceFrame.h"
#include "vtkFisheyeSliceResampler.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkFisheyeSliceFilter);

namespace
{
const char* InterpolationName(int interpolation)
{
  switch (interpolation)
  {
    case vtkFisheyeSliceFilter::INTERPOLATION_NEAREST:
      return "Nearest";
    case vtkFisheyeSliceFilter::INTERPOLATION_CUBIC:
      return "Cubic";
    default:
      return "Linear";
  }
}

bool IsEmptyExtent(const int e[6])
{
  return e[1] < e[0] || e[3] < e[2] || e[5] < e[4];
}

int MiddleSlice(int first, int last)
{
  return static_cast<int>(std::floor(0.5 * (static_cast<double>(first) + last)));
}

double DefaultRadius(const vtkFisheyeSliceFrame& frame)
{
  return std::min(vtkFisheyeLensConstants::DefaultRadiusPixels * frame.GetPixelSize(),
    vtkFisheyeLensConstants::DefaultRadiusShortSideFraction * frame.GetShortSide());
}

// Distance from (u, v) to the rectangle b = (umin, umax, vmin, vmax); 0 inside.
double DistanceToRectangle(double u, double v, const double b[4])
{
  const double du = std::max({ b[0] - u, 0.0, u - b[1] });
  const double dv = std::max({ b[2] - v, 0.0, v - b[3] });
  return std::sqrt(du * du + dv * dv);
}

// Tuple strides of a structured extent's axes: x fastest.
void AxisStrides(const int e[6], vtkIdType strides[3])
{
  strides[0] = 1;
  strides[1] = static_cast<vtkIdType>(e[1] - e[0] + 1);
  strides[2] = strides[1] * (e[3] - e[2] + 1);
}

// The slice of an image with extent e at normal index n, in the resampler's terms.
vtkFisheyeSliceResampler::Slice MakeSlice(const int e[6], const vtkFisheyeSliceFrame& frame, int n)
{
  vtkIdType strides[3];
  AxisStrides(e, strides);
  vtkFisheyeSliceResampler::Slice s;
  s.StrideU = strides[frame.GetUAxis()];
  s.StrideV = strides[frame.GetVAxis()];
  const int na = frame.GetNormalAxis();
  s.Offset = static_cast<vtkIdType>(n - e[2 * na]) * strides[na];
  s.NumberOfU = e[2 * frame.GetUAxis() + 1] - e[2 * frame.GetUAxis()] + 1;
  s.NumberOfV = e[2 * frame.GetVAxis() + 1] - e[2 * frame.GetVAxis()] + 1;
  return s;
}
// Copies slice n (index along normal axis na) of extent e from one array to another of the
// same kind and size, as runs of consecutive tuples.
void CopySlice(vtkDataArray* from, vtkDataArray* to, const int e[6], int na, int n)
{
  vtkIdType strides[3];
  AxisStrides(e, strides);
  const int a1 = na == 0 ? 1 : 0; // the in-plane axes, a1 faster than a2
  const int a2 = na == 2 ? 1 : 2;
  const vtkIdType base = static_cast<vtkIdType>(n - e[2 * na]) * strides[na];
  const int n1 = e[2 * a1 + 1] - e[2 * a1] + 1;
  const int n2 = e[2 * a2 + 1] - e[2 * a2] + 1;
  if (na == 2)
  {
    to->InsertTuples(base, strides[2], base, from); // an XY slice is one run
    return;
  }
  // Runs along x (XZ slices) or single tuples (YZ slices).
  const vtkIdType run = na == 0 ? 1 : n1;
  for (int j2 = 0; j2 < n2; ++j2)
  {
    for (int j1 = 0; j1 < (na == 0 ? n1 : 1); ++j1)
    {
      const vtkIdType start = base + j2 * strides[a2] + j1 * strides[a1];
      to->InsertTuples(start, run, start, from);
    }
  }
}

// The unwarped output: shallow when the input holds exactly the output's extent, else cropped.
void PassThrough(vtkImageData* input, const int outExt[6], vtkImageData* output)
{
  output->ShallowCopy(input);
  if (!std::equal(outExt, outExt + 6, input->GetExtent()))
  {
    output->Crop(outExt);
  }
}
} // namespace

// What the output arrays of the Slice in Volume mode hold: a copy of the input (array Input at
// modification time InputTime) on extent Extent, with slice WarpedSlice warped. The addresses
// only identify; an entry is trusted only for an output array this update reuses whose
// modification time is still OutputTime (a new array at a freed one's address has another).
struct vtkFisheyeSliceFilter::SliceInVolumeState
{
  struct Entry
  {
    vtkDataArray* Input;
    vtkMTimeType InputTime;
    vtkDataArray* Output;
    vtkMTimeType OutputTime;
  };
  std::vector<Entry> Entries;
  int Extent[6];
  int Orientation;
  int WarpedSlice;

  const Entry* Find(vtkDataArray* output) const
  {
    for (const Entry& e : this->Entries)
    {
      if (e.Output == output)
      {
        return &e;
      }
    }
    return nullptr;
  }
};

// The output arrays of the last update (Current: normally still in the output, and held by a
// view's representation if one shows it) and the older ones that update did not reuse (Spare:
// free again once the representation took the newer output; kept in Slice mode only). An
// array is rewritten only when the pool's reference is its only one, so two arrays per output
// array suffice for a view.
struct vtkFisheyeSliceFilter::OutputArrayPool
{
  std::vector<vtkSmartPointer<vtkDataArray>> Current;
  std::vector<vtkSmartPointer<vtkDataArray>> Spare;
};

//------------------------------------------------------------------------------
vtkFisheyeSliceFilter::vtkFisheyeSliceFilter()
  : OutputArrays(new OutputArrayPool)
{
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFilter::SetSliceIndex(int index)
{
  if (!this->SliceIndexSet || this->SliceIndex != index)
  {
    this->SliceIndex = index;
    this->SliceIndexSet = true;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFilter::SetCenter(double x, double y, double z)
{
  // NaN equals NaN here, so that setting the same invalid value does not keep re-executing.
  const auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  const bool unchanged = this->CenterSet && same(this->Center[0], x) && same(this->Center[1], y) &&
    same(this->Center[2], z);
  if (!unchanged)
  {
    this->Center[0] = x;
    this->Center[1] = y;
    this->Center[2] = z;
    this->CenterSet = true;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFilter::SetRadius(double radius)
{
  if (!this->RadiusSet || !(this->Radius == radius))
  {
    this->Radius = radius;
    this->RadiusSet = true;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFilter::SetInnerRadius(double innerRadius)
{
  if (!this->InnerRadiusSet || !(this->InnerRadius == innerRadius))
  {
    this->InnerRadius = innerRadius;
    this->InnerRadiusSet = true;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFilter::ResetLensToInputDefaults()
{
  this->SliceIndexSet = this->CenterSet = this->RadiusSet = this->InnerRadiusSet = false;
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkFisheyeSliceFilter::GetLensDefaults(int orientation, const int extent[6],
  const double origin[3], const double spacing[3], int& sliceIndex, double center[3],
  double& radius, double& innerRadius)
{
  if (IsEmptyExtent(extent))
  {
    return false;
  }
  const vtkFisheyeSliceFrame frame(orientation, extent, origin, spacing);
  const int n = frame.GetNormalAxis();
  sliceIndex = MiddleSlice(frame.GetFirstSlice(), frame.GetLastSlice());
  double cu, cv;
  frame.GetCenter(cu, cv);
  frame.SliceToWorld(cu, cv, origin[n] + sliceIndex * spacing[n], center);
  radius = DefaultRadius(frame);
  innerRadius = radius * vtkFisheyeLensConstants::DefaultInnerRadiusRatio;
  return true;
}

//------------------------------------------------------------------------------
int vtkFisheyeSliceFilter::ClampedSliceIndex(const int wholeExtent[6], bool warn)
{
  int uAxis, vAxis, nAxis;
  vtkFisheyeSliceFrame::GetAxes(this->SliceOrientation, uAxis, vAxis, nAxis);
  const int first = wholeExtent[2 * nAxis];
  const int last = wholeExtent[2 * nAxis + 1];
  if (!this->SliceIndexSet)
  {
    return MiddleSlice(first, last);
  }
  const int clamped = std::max(first, std::min(last, this->SliceIndex));
  if (warn && clamped != this->SliceIndex)
  {
    vtkWarningMacro(
      "SliceIndex " << this->SliceIndex << " is outside the input's "
                    << vtkFisheyeSliceFrame::GetOrientationName(this->SliceOrientation)
                    << " slice range [" << first << ", " << last << "]; using slice " << clamped
                    << ".");
  }
  return clamped;
}

//------------------------------------------------------------------------------
int vtkFisheyeSliceFilter::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);

  int whole[6] = { 0, -1, 0, -1, 0, -1 };
  double origin[3] = { 0.0, 0.0, 0.0 };
  double spacing[3] = { 1.0, 1.0, 1.0 };
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  }
  if (inInfo->Has(vtkDataObject::ORIGIN()))
  {
    inInfo->Get(vtkDataObject::ORIGIN(), origin);
  }
  if (inInfo->Has(vtkDataObject::SPACING()))
  {
    inInfo->Get(vtkDataObject::SPACING(), spacing);
  }

  const vtkFisheyeSliceFrame frame(this->SliceOrientation, whole, origin, spacing);
  this->SliceIndexRange[0] = frame.GetFirstSlice();
  this->SliceIndexRange[1] = frame.GetLastSlice();
  for (int axis = 0; axis < 3; ++axis)
  {
    const double a = origin[axis] + whole[2 * axis] * spacing[axis];
    const double b = origin[axis] + whole[2 * axis + 1] * spacing[axis];
    this->InputBounds[2 * axis] = std::min(a, b);
    this->InputBounds[2 * axis + 1] = std::max(a, b);
  }
  const double r = IsEmptyExtent(whole) ? 0.0 : DefaultRadius(frame);
  this->RadiusDefault[0] = this->RadiusDefault[1] = r;
  this->InnerRadiusDefault[0] = this->InnerRadiusDefault[1] = r * vtkFisheyeLensConstants::DefaultInnerRadiusRatio;

  int outWhole[6];
  std::copy(whole, whole + 6, outWhole);
  if (this->OutputMode == OUTPUT_SLICE && !IsEmptyExtent(whole))
  {
    const int n = this->ClampedSliceIndex(whole, true);
    outWhole[2 * frame.GetNormalAxis()] = outWhole[2 * frame.GetNormalAxis() + 1] = n;
  }
  else if (this->OutputMode == OUTPUT_SLICE_IN_VOLUME && !IsEmptyExtent(whole))
  {
    this->ClampedSliceIndex(whole, true);
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), outWhole, 6);
  return 1;
}

//------------------------------------------------------------------------------
int vtkFisheyeSliceFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);

  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  if (IsEmptyExtent(whole))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), whole, 6);
    return 1;
  }
  int uAxis, vAxis, nAxis;
  vtkFisheyeSliceFrame::GetAxes(this->SliceOrientation, uAxis, vAxis, nAxis);

  // The lens needs the whole slice in-plane; along the normal only what is asked for. Ask for
  // less than the whole extent only from producers that say they can deliver sub-extents:
  // some readers (vtkMetaImageReader among them) read the whole file whatever is asked for.
  int requested[6];
  std::copy(whole, whole + 6, requested);
  const bool canStream = inInfo->Has(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT()) &&
    inInfo->Get(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT()) != 0;
  if (canStream && this->OutputMode == OUTPUT_SLICE)
  {
    requested[2 * nAxis] = requested[2 * nAxis + 1] = this->ClampedSliceIndex(whole, false);
  }
  else if (canStream && this->OutputMode == OUTPUT_VOLUME &&
    outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    int outUpdate[6];
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), outUpdate);
    requested[2 * nAxis] = std::max(whole[2 * nAxis], outUpdate[2 * nAxis]);
    requested[2 * nAxis + 1] = std::min(whole[2 * nAxis + 1], outUpdate[2 * nAxis + 1]);
    if (requested[2 * nAxis + 1] < requested[2 * nAxis])
    {
      requested[2 * nAxis + 1] = requested[2 * nAxis];
    }
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), requested, 6);
  return 1;
}

// Everything one update works with, passed between the steps of RequestData.
struct vtkFisheyeSliceFilter::UpdateState
{
  vtkImageData* Input = nullptr;
  vtkImageData* Output = nullptr;
  int Extent[6];    // the input's
  int OutExtent[6]; // the slice, or the input's extent
  vtkFisheyeSliceFrame Frame;
  int SliceIndex = 0;
  bool SliceInVolumeMode = false;
  int FirstSlice = 0;     // the slices to warp: [FirstSlice, FirstSlice + NumberOfSlices)
  int NumberOfSlices = 0; //

  std::unique_ptr<vtkFisheyeLensProfile> Profile;
  vtkFisheyeDisplacementGrid Grid;

  // Arrays to reuse: the filter's own from its last updates (the first NumberOfCurrent are
  // the last update's). Taken ones are set to null.
  std::vector<vtkSmartPointer<vtkDataArray>> Candidates;
  size_t NumberOfCurrent = 0;
  std::unique_ptr<SliceInVolumeState> LastSliceInVolume;

  std::vector<vtkDataArray*> InArrays;
  std::vector<vtkSmartPointer<vtkDataArray>> OutArrays; // warped arrays, then generated ones
  std::vector<vtkMTimeType> ReusedTimes; // a reused array's modification time, 0 if new
  std::vector<vtkFisheyeArrayRange> Ranges;
  std::unique_ptr<SliceInVolumeState> SliceInVolume;
  size_t NumberOfWarped = 0; // OutArrays[NumberOfWarped..] are FisheyeSourcePoint, ...
};

// What the probe needs of the last update.
struct vtkFisheyeSliceFilter::LastLens
{
  vtkSmartPointer<vtkImageData> Input;
  vtkFisheyeSliceFrame Frame;
  std::unique_ptr<vtkFisheyeLensProfile> Profile; // null: unwarped
  double NormalCoordinate = 0.0;
  int SliceIndex = 0;
};

namespace
{
constexpr const char* SourcePointName = "FisheyeSourcePoint";
constexpr const char* MagnificationName = "FisheyeMagnification";

// An array of `candidates` that only the pool holds (no output, representation or user),
// of this name, class, component count and size, taken out of the pool; else null.
vtkSmartPointer<vtkDataArray> TakeReusable(std::vector<vtkSmartPointer<vtkDataArray>>& candidates,
  const char* name, const char* className, int components, vtkIdType tuples,
  const vtkDataArray* exclude)
{
  const auto sameName = [](const char* a, const char* b)
  { return (!a && !b) || (a && b && std::strcmp(a, b) == 0); };
  for (vtkSmartPointer<vtkDataArray>& candidate : candidates)
  {
    if (candidate && candidate->GetReferenceCount() == 1 && candidate != exclude &&
      sameName(candidate->GetName(), name) &&
      std::strcmp(candidate->GetClassName(), className) == 0 &&
      candidate->GetNumberOfComponents() == components && candidate->GetNumberOfTuples() == tuples)
    {
      vtkSmartPointer<vtkDataArray> taken = std::move(candidate);
      candidate = nullptr;
      return taken;
    }
  }
  return nullptr;
}

// Clamp a continuous index to [0, n - 1] as vtkFisheyeSliceResampler does (NaN -> 0).
double ClampToSlice(float x, int n)
{
  return x > 0.0f ? std::min(static_cast<double>(x), static_cast<double>(n - 1)) : 0.0;
}
}

//------------------------------------------------------------------------------
vtkFisheyeSliceFilter::~vtkFisheyeSliceFilter() = default;

//------------------------------------------------------------------------------
int vtkFisheyeSliceFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  UpdateState u;
  u.Input = vtkImageData::GetData(inputVector[0]);
  u.Output = vtkImageData::GetData(outputVector);
  // Valid only for the arrays this update writes in Slice in Volume mode; cleared otherwise.
  u.LastSliceInVolume = std::move(this->SliceInVolume);
  this->Last.reset();
  if (!u.Input || !u.Output)
  {
    vtkErrorMacro("Input and output must be vtkImageData.");
    return 0;
  }
  // Only a successful warp puts arrays back in the pool.
  u.Candidates = std::move(this->OutputArrays->Current);
  u.NumberOfCurrent = u.Candidates.size();
  for (vtkSmartPointer<vtkDataArray>& spare : this->OutputArrays->Spare)
  {
    u.Candidates.push_back(std::move(spare));
  }
  this->OutputArrays->Current.clear();
  this->OutputArrays->Spare.clear();
  u.Output->Initialize();

  u.Input->GetExtent(u.Extent);
  if (IsEmptyExtent(u.Extent) || u.Input->GetNumberOfPoints() == 0)
  {
    vtkWarningMacro("Input image is empty; the output is empty.");
    return 1;
  }
  u.Frame = vtkFisheyeSliceFrame(
    this->SliceOrientation, u.Extent, u.Input->GetOrigin(), u.Input->GetSpacing());
  const int nAxis = u.Frame.GetNormalAxis();
  u.SliceIndex = this->ClampedSliceIndex(u.Extent, false);
  std::copy(u.Extent, u.Extent + 6, u.OutExtent);
  if (this->OutputMode == OUTPUT_SLICE)
  {
    u.OutExtent[2 * nAxis] = u.OutExtent[2 * nAxis + 1] = u.SliceIndex;
  }
  u.SliceInVolumeMode = this->OutputMode == OUTPUT_SLICE_IN_VOLUME;
  u.FirstSlice = u.SliceInVolumeMode ? u.SliceIndex : u.OutExtent[2 * nAxis];
  u.NumberOfSlices = u.SliceInVolumeMode ? 1 : u.OutExtent[2 * nAxis + 1] - u.FirstSlice + 1;

  this->Last.reset(new LastLens);
  this->Last->Input = u.Input;
  this->Last->Frame = u.Frame;
  this->Last->SliceIndex = u.SliceIndex;
  this->Last->NormalCoordinate = u.Frame.SliceIndexToNormalCoordinate(u.SliceIndex);

  if (!this->DecideLens(u))
  {
    PassThrough(u.Input, u.OutExtent, u.Output);
    return 1;
  }
  u.Grid.Build(*u.Profile, this->NumberOfThreads);

  u.Output->SetExtent(u.OutExtent);
  u.Output->SetOrigin(u.Input->GetOrigin());
  u.Output->SetSpacing(u.Input->GetSpacing());
  u.Output->SetDirectionMatrix(u.Input->GetDirectionMatrix());
  u.Output->GetFieldData()->PassData(u.Input->GetFieldData());

  this->AcquireOutputArrays(u);
  this->PrepareSliceInVolume(u);
  if (!this->WarpSlices(u))
  {
    u.Output->Initialize();
    this->Last.reset();
    return 0;
  }
  this->AddSourceCoordinates(u);
  this->FinishOutput(u);
  this->Last->Profile = std::move(u.Profile);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkFisheyeSliceFilter::DecideLens(UpdateState& u)
{
  const vtkFisheyeSliceFrame& frame = u.Frame;
  const int* ext = u.Extent;
  const char* orientation = vtkFisheyeSliceFrame::GetOrientationName(this->SliceOrientation);

  // Effective lens parameters: explicit values, or the input's defaults.
  vtkFisheyeLensProfile::Lens lens;
  frame.GetCenter(lens.CenterU, lens.CenterV);
  if (this->CenterSet)
  {
    frame.WorldToSlice(this->Center, lens.CenterU, lens.CenterV);
  }
  lens.Radius = this->RadiusSet ? this->Radius : DefaultRadius(frame);
  lens.InnerRadius = this->InnerRadiusSet
    ? this->InnerRadius
    : lens.Radius * vtkFisheyeLensConstants::DefaultInnerRadiusRatio;
  lens.Magnification = this->Magnification;
  if (!this->LensEnabled)
  {
    return false;
  }

  // Say why the lens cannot be applied, naming the property.
  std::ostringstream why;
  bool error = true;
  double bounds[4];
  frame.GetBounds(bounds);
  if (!frame.IsTwoDimensional())
  {
    why << "SliceOrientation " << orientation << " needs more than one sample along both "
        << "in-plane axes, but the input's extent is [" << ext[0] << ", " << ext[1] << ", "
        << ext[2] << ", " << ext[3] << ", " << ext[4] << ", " << ext[5]
        << "]; choose the orientation the image lies in.";
  }
  else if (!std::isfinite(this->Center[0]) || !std::isfinite(this->Center[1]) ||
    !std::isfinite(this->Center[2]))
  {
    why << "Center (" << this->Center[0] << ", " << this->Center[1] << ", " << this->Center[2]
        << ") must be finite.";
  }
  else if (!std::isfinite(lens.Radius) || lens.Radius <= 0.0)
  {
    why << "Radius (" << lens.Radius << ") must be a finite number > 0.";
  }
  else
  {
    u.Profile = vtkFisheyeLensProfile::New(this->Profile);
    std::string profileWhy;
    if (!u.Profile)
    {
      why << "Profile " << this->Profile << " is unknown.";
    }
    else if (!u.Profile->SetLens(frame, lens, profileWhy))
    {
      why << profileWhy;
    }
    else if (DistanceToRectangle(lens.CenterU, lens.CenterV, bounds) >= lens.Radius)
    {
      error = false;
      why << "Center (" << this->Center[0] << ", " << this->Center[1] << ", " << this->Center[2]
          << ") puts the whole lens (Radius " << lens.Radius << ") off the " << orientation
          << " slice [" << bounds[0] << ", " << bounds[1] << "] x [" << bounds[2] << ", "
          << bounds[3] << "].";
    }
  }
  if (why.str().empty())
  {
    if (!this->WarnedCellData && u.Input->GetCellData()->GetNumberOfArrays() > 0)
    {
      vtkWarningMacro("The lens warps point data only; cell data is not passed to the output.");
      this->WarnedCellData = true;
    }
    if (!this->WarnedDirection && !u.Input->GetDirectionMatrix()->IsIdentity())
    {
      vtkWarningMacro("The input has a non-identity direction matrix; the lens works in index-"
                      "aligned world coordinates (origin + index * spacing).");
      this->WarnedDirection = true;
    }
    return true;
  }
  u.Profile.reset();
  if (error)
  {
    vtkErrorMacro(<< why.str() << " The slice is passed through without the lens.");
  }
  else
  {
    vtkWarningMacro(<< why.str() << " The slice is passed through without the lens.");
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFilter::AcquireOutputArrays(UpdateState& u)
{
  // One output array per numeric input array, reused from the pool when possible.
  vtkPointData* inPD = u.Input->GetPointData();
  const vtkIdType outTuples = u.Output->GetNumberOfPoints();
  for (int a = 0; a < inPD->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* in = inPD->GetArray(a);
    if (!in)
    {
      vtkAbstractArray* abstract = inPD->GetAbstractArray(a);
      vtkWarningMacro("Point array '"
        << (abstract && abstract->GetName() ? abstract->GetName() : "")
        << "' is not numeric; it is not passed to the output.");
      continue;
    }
    if (this->SourceCoordinates && in->GetName() &&
      (std::strcmp(in->GetName(), SourcePointName) == 0 ||
        std::strcmp(in->GetName(), MagnificationName) == 0))
    {
      continue; // replaced by this filter's own (SourceCoordinates)
    }
    vtkSmartPointer<vtkDataArray> out = TakeReusable(u.Candidates, in->GetName(),
      in->GetClassName(), in->GetNumberOfComponents(), outTuples, in);
    if (!out)
    {
      out = vtkSmartPointer<vtkDataArray>::Take(in->NewInstance());
      u.ReusedTimes.push_back(0);
    }
    else
    {
      u.ReusedTimes.push_back(out->GetMTime());
      out->Modified(); // also drops its range caches (written again below)
    }
    out->SetName(in->GetName());
    out->SetNumberOfComponents(in->GetNumberOfComponents());
    for (int c = 0; c < in->GetNumberOfComponents(); ++c)
    {
      if (const char* name = in->GetComponentName(c))
      {
        out->SetComponentName(c, name);
      }
    }
    out->SetNumberOfTuples(outTuples);
    u.InArrays.push_back(in);
    u.OutArrays.push_back(out);
  }
  u.NumberOfWarped = u.OutArrays.size();
  if (this->SourceCoordinates)
  {
    const std::pair<const char*, int> generated[2] = { { SourcePointName, 3 },
      { MagnificationName, 1 } };
    for (const auto& g : generated)
    {
      vtkSmartPointer<vtkDataArray> out =
        TakeReusable(u.Candidates, g.first, "vtkDoubleArray", g.second, outTuples, nullptr);
      if (!out)
      {
        out = vtkSmartPointer<vtkDoubleArray>::New();
        out->SetName(g.first);
        out->SetNumberOfComponents(g.second);
        out->SetNumberOfTuples(outTuples);
      }
      else
      {
        out->Modified();
      }
      u.OutArrays.push_back(out);
    }
  }
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFilter::PrepareSliceInVolume(UpdateState& u)
{
  if (!u.SliceInVolumeMode)
  {
    return;
  }
  // Every slice but the lens' is the input's. An output array still holding the same input
  // (same array, unmodified, same extent and orientation) only needs the slice warped last
  // time restored; any other gets a full copy.
  const int nAxis = u.Frame.GetNormalAxis();
  const vtkIdType outTuples = u.Output->GetNumberOfPoints();
  const SliceInVolumeState* last = u.LastSliceInVolume.get();
  u.SliceInVolume.reset(new SliceInVolumeState);
  std::copy(u.Extent, u.Extent + 6, u.SliceInVolume->Extent);
  u.SliceInVolume->Orientation = this->SliceOrientation;
  u.SliceInVolume->WarpedSlice = u.SliceIndex;
  const bool sameFrame = last && std::equal(u.Extent, u.Extent + 6, last->Extent) &&
    last->Orientation == this->SliceOrientation;
  for (size_t a = 0; a < u.InArrays.size(); ++a)
  {
    vtkDataArray* in = u.InArrays[a];
    vtkDataArray* out = u.OutArrays[a];
    const SliceInVolumeState::Entry* known =
      (sameFrame && u.ReusedTimes[a] != 0) ? last->Find(out) : nullptr;
    if (known && known->OutputTime == u.ReusedTimes[a] && known->Input == in &&
      known->InputTime == in->GetMTime())
    {
      if (last->WarpedSlice != u.SliceIndex)
      {
        CopySlice(in, out, u.Extent, nAxis, last->WarpedSlice);
      }
    }
    else
    {
      out->InsertTuples(0, outTuples, 0, in);
    }
    u.SliceInVolume->Entries.push_back({ in, in->GetMTime(), out, 0 });
  }
}

//------------------------------------------------------------------------------
bool vtkFisheyeSliceFilter::WarpSlices(UpdateState& u)
{
  const vtkFisheyeSliceFrame& frame = u.Frame;
  // The output arrays' value ranges (vtkFisheyeArrayRange), from the rows as they are written;
  // in Slice in Volume mode, where most of the volume is copied, from a pass at the end.
  u.Ranges.resize(u.OutArrays.size());
  for (size_t a = 0; a < u.OutArrays.size(); ++a)
  {
    u.Ranges[a].Initialize(u.OutArrays[a]->GetDataType(), u.OutArrays[a]->GetNumberOfComponents());
  }
  const std::vector<vtkFisheyeArrayRange> emptyRanges(u.Ranges.begin(), u.Ranges.begin() + u.NumberOfWarped);
  std::mutex rangesMutex;

  // Per row: the lens' span resampled from the profile's positions, the rest copied as it is
  // (the identity, bit for bit). Volume mode works in groups of slices so that progress is
  // reported from this thread.
  const int nu = frame.GetNumberOfU();
  const int nv = frame.GetNumberOfV();
  const int group = u.NumberOfSlices > 1 ? std::max(1, u.NumberOfSlices / 20) : 1;
  std::vector<vtkFisheyeSliceResampler> parallel, sequential;
  std::vector<size_t> parallelArray, sequentialArray; // each job's output array
  for (int k0 = 0; k0 < u.NumberOfSlices; k0 += group)
  {
    parallel.clear();
    sequential.clear();
    parallelArray.clear();
    sequentialArray.clear();
    for (int k = k0; k < std::min(u.NumberOfSlices, k0 + group); ++k)
    {
      const vtkFisheyeSliceResampler::Slice inSlice = MakeSlice(u.Extent, frame, u.FirstSlice + k);
      const vtkFisheyeSliceResampler::Slice outSlice =
        MakeSlice(u.OutExtent, frame, u.FirstSlice + k);
      for (size_t a = 0; a < u.InArrays.size(); ++a)
      {
        vtkFisheyeSliceResampler r;
        if (!r.Prepare(u.InArrays[a], inSlice, this->Interpolation, u.OutArrays[a], outSlice))
        {
          vtkErrorMacro("Could not resample point array '"
            << (u.InArrays[a]->GetName() ? u.InArrays[a]->GetName() : "") << "'.");
          return false;
        }
        (r.IsThreadSafe() ? parallel : sequential).push_back(r);
        (r.IsThreadSafe() ? parallelArray : sequentialArray).push_back(a);
      }
    }
    const auto resampleRows = [&](const std::vector<vtkFisheyeSliceResampler>& jobs,
                                const std::vector<size_t>& jobArray, int threads)
    {
      if (jobs.empty())
      {
        return;
      }
      const vtkIdType minRows = std::max(1, 8192 / std::max(1, nu));
      vtkFisheyeParallel::For(0, nv, threads, minRows,
        [&](vtkIdType begin, vtkIdType end)
        {
          std::vector<float> positions(2 * static_cast<size_t>(nu));
          std::vector<vtkFisheyeArrayRange> blockRanges = emptyRanges;
          for (vtkIdType row = begin; row < end; ++row)
          {
            const int j = static_cast<int>(row);
            int first, last;
            u.Grid.ComputeSpan(j, positions.data(), first, last);
            for (size_t job = 0; job < jobs.size(); ++job)
            {
              jobs[job].WriteRow(j, first, last, positions.data(),
                u.SliceInVolumeMode ? nullptr : &blockRanges[jobArray[job]]);
            }
          }
          const std::lock_guard<std::mutex> lock(rangesMutex);
          for (size_t a = 0; a < blockRanges.size(); ++a)
          {
            u.Ranges[a].Merge(blockRanges[a]);
          }
        });
    };
    resampleRows(parallel, parallelArray, this->NumberOfThreads);
    resampleRows(sequential, sequentialArray, 1);
    if (u.NumberOfSlices > 1)
    {
      this->UpdateProgress(static_cast<double>(std::min(u.NumberOfSlices, k0 + group)) /
        u.NumberOfSlices);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFilter::AddSourceCoordinates(UpdateState& u)
{
  if (u.OutArrays.size() < u.NumberOfWarped + 2)
  {
    return;
  }
  // FisheyeSourcePoint and FisheyeMagnification for the warped slices (Slice, Volume: every
  // slice; Slice in Volume: the lens slice, the identity elsewhere). Per row the same positions
  // the samples were taken at.
  const vtkFisheyeSliceFrame& frame = u.Frame;
  const vtkFisheyeLensProfile& profile = *u.Profile;
  double* points = vtkDoubleArray::SafeDownCast(u.OutArrays[u.NumberOfWarped])->GetPointer(0);
  double* magnifications =
    vtkDoubleArray::SafeDownCast(u.OutArrays[u.NumberOfWarped + 1])->GetPointer(0);
  const int* oe = u.OutExtent;
  vtkIdType strides[3];
  AxisStrides(oe, strides);
  const int uAxis = frame.GetUAxis();
  const int vAxis = frame.GetVAxis();
  const int nAxis = frame.GetNormalAxis();
  const int* local = frame.GetLocalExtent();
  const int nu = frame.GetNumberOfU();
  const int nv = frame.GetNumberOfV();
  const double* origin = u.Input->GetOrigin();
  const double* spacing = u.Input->GetSpacing();

  // Slice in Volume: the identity everywhere first (the lens slice is overwritten below).
  if (u.SliceInVolumeMode)
  {
    vtkFisheyeParallel::For(oe[4], oe[5] + 1, this->NumberOfThreads, 1,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType z = begin; z < end; ++z)
        {
          for (int y = oe[2]; y <= oe[3]; ++y)
          {
            vtkIdType t = (z - oe[4]) * strides[2] + (y - oe[2]) * strides[1];
            for (int x = oe[0]; x <= oe[1]; ++x, ++t)
            {
              points[3 * t] = origin[0] + x * spacing[0];
              points[3 * t + 1] = origin[1] + y * spacing[1];
              points[3 * t + 2] = origin[2] + z * spacing[2];
              magnifications[t] = 1.0;
            }
          }
        }
      });
  }

  // Without a closed form (the thesis spline) the magnification is 1 / |det J| of the sampled
  // positions' central differences (one-sided at the slice's edges), in index units: det J is
  // the same in world units, the spacing scales input and output alike.
  std::vector<double> sliceMagnification(static_cast<size_t>(nu) * nv);
  std::vector<float> slicePositions(2 * static_cast<size_t>(nu) * nv);
  vtkFisheyeParallel::For(0, nv, this->NumberOfThreads, std::max(1, 8192 / std::max(1, nu)),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType j = begin; j < end; ++j)
      {
        u.Grid.ComputeRow(static_cast<int>(j), slicePositions.data() + 2 * j * nu);
      }
    });
  vtkFisheyeParallel::For(0, nv, this->NumberOfThreads, std::max(1, 8192 / std::max(1, nu)),
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<double> uu(nu), vv(nu);
      for (vtkIdType j = begin; j < end; ++j)
      {
        double* m = sliceMagnification.data() + j * nu;
        for (int i = 0; i < nu; ++i)
        {
          uu[i] = frame.IndexToU(local[0] + i);
          vv[i] = frame.IndexToV(local[2] + static_cast<int>(j));
        }
        if (profile.GetAreaMagnification(nu, uu.data(), vv.data(), m))
        {
          continue;
        }
        const float* p = slicePositions.data();
        const vtkIdType j0 = j > 0 ? j - 1 : j;
        const vtkIdType j1 = j + 1 < nv ? j + 1 : j;
        for (int i = 0; i < nu; ++i)
        {
          const int i0 = i > 0 ? i - 1 : i;
          const int i1 = i + 1 < nu ? i + 1 : i;
          const float* a = p + 2 * (j * nu + i0);
          const float* b = p + 2 * (j * nu + i1);
          const float* c = p + 2 * (j0 * nu + i);
          const float* d = p + 2 * (j1 * nu + i);
          const double di = i1 - i0;
          const double dj = static_cast<double>(j1 - j0);
          const double xu = (b[0] - a[0]) / di, yu = (b[1] - a[1]) / di;
          const double xv = (d[0] - c[0]) / dj, yv = (d[1] - c[1]) / dj;
          m[i] = 1.0 / std::abs(xu * yv - xv * yu);
        }
      }
    });

  // The slices: source positions in world coordinates (clamped as the samples are).
  const int first = u.FirstSlice;
  vtkFisheyeParallel::For(0, static_cast<vtkIdType>(u.NumberOfSlices) * nv, this->NumberOfThreads,
    std::max(1, 8192 / std::max(1, nu)),
    [&](vtkIdType begin, vtkIdType end)
    {
      int index[3];
      for (vtkIdType item = begin; item < end; ++item)
      {
        const int k = first + static_cast<int>(item / nv);
        const int j = static_cast<int>(item % nv);
        const double normal = frame.SliceIndexToNormalCoordinate(k);
        index[nAxis] = k - oe[2 * nAxis];
        index[vAxis] = j;
        for (int i = 0; i < nu; ++i)
        {
          index[uAxis] = i;
          const vtkIdType t = index[0] * strides[0] + index[1] * strides[1] + index[2] * strides[2];
          const float* p = slicePositions.data() + 2 * (static_cast<vtkIdType>(j) * nu + i);
          frame.SliceToWorld(frame.IndexToU(local[0] + ClampToSlice(p[0], nu)),
            frame.IndexToV(local[2] + ClampToSlice(p[1], nv)), normal, points + 3 * t);
          magnifications[t] = sliceMagnification[static_cast<size_t>(j) * nu + i];
        }
      }
    });
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFilter::FinishOutput(UpdateState& u)
{
  vtkPointData* inPD = u.Input->GetPointData();
  vtkPointData* outPD = u.Output->GetPointData();
  for (size_t a = 0; a < u.OutArrays.size(); ++a)
  {
    const int index = outPD->AddArray(u.OutArrays[a]);
    for (int attribute = 0; attribute < vtkDataSetAttributes::NUM_ATTRIBUTES && a < u.NumberOfWarped; ++attribute)
    {
      if (inPD->GetAbstractAttribute(attribute) == u.InArrays[a])
      {
        outPD->SetActiveAttribute(index, attribute);
      }
    }
  }
  // The range caches, after the arrays' last write and Modified().
  for (size_t a = 0; a < u.OutArrays.size(); ++a)
  {
    if (u.SliceInVolumeMode || a >= u.NumberOfWarped)
    {
      u.Ranges[a] = vtkFisheyeArrayRange::Compute(u.OutArrays[a], this->NumberOfThreads);
    }
    u.Ranges[a].Store(u.OutArrays[a]);
  }

  // Keep this update's arrays, and the previous update's ones it could not reuse (a view may
  // still show them; they are free again once it shows these). Only for one-slice outputs: a
  // spare Volume or Slice in Volume array would keep a second copy of the volume alive.
  for (size_t c = 0; c < u.NumberOfCurrent && this->OutputMode == OUTPUT_SLICE; ++c)
  {
    if (u.Candidates[c])
    {
      this->OutputArrays->Spare.push_back(std::move(u.Candidates[c]));
    }
  }
  this->OutputArrays->Current = u.OutArrays;

  if (u.SliceInVolume)
  {
    for (SliceInVolumeState::Entry& entry : u.SliceInVolume->Entries)
    {
      entry.OutputTime = entry.Output->GetMTime();
    }
  }
  this->SliceInVolume = std::move(u.SliceInVolume);
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFilter::SetProbePoint(double x, double y, double z)
{
  // Not Modified(): the probe reads the last update's lens, it does not change the output.
  this->ProbePoint[0] = x;
  this->ProbePoint[1] = y;
  this->ProbePoint[2] = z;
}

//------------------------------------------------------------------------------
double* vtkFisheyeSliceFilter::GetProbeResult()
{
  double* r = this->ProbeResult;
  std::fill(r, r + ProbeResultSize, std::nan(""));
  r[0] = 0.0;
  const LastLens* last = this->Last.get();
  if (!last || !last->Input || !std::isfinite(this->ProbePoint[0]) ||
    !std::isfinite(this->ProbePoint[1]) || !std::isfinite(this->ProbePoint[2]))
  {
    return r;
  }
  const vtkFisheyeSliceFrame& frame = last->Frame;
  double pu, pv;
  frame.WorldToSlice(this->ProbePoint, pu, pv);
  double bounds[4];
  frame.GetBounds(bounds);
  if (DistanceToRectangle(pu, pv, bounds) > 0.0)
  {
    return r;
  }
  double su = pu, sv = pv, magnification = 1.0;
  if (last->Profile)
  {
    last->Profile->Map(1, &pu, &pv, &su, &sv);
    if (!last->Profile->GetAreaMagnification(1, &pu, &pv, &magnification))
    {
      // Central differences of the exact mapping, half a pixel either side.
      const double h = 0.5 * frame.GetPixelSize();
      double u4[4] = { pu + h, pu - h, pu, pu };
      double v4[4] = { pv, pv, pv + h, pv - h };
      double mu[4], mv[4];
      last->Profile->Map(4, u4, v4, mu, mv);
      const double xu = (mu[0] - mu[1]) / (2 * h), yu = (mv[0] - mv[1]) / (2 * h);
      const double xv = (mu[2] - mu[3]) / (2 * h), yv = (mv[2] - mv[3]) / (2 * h);
      magnification = 1.0 / std::abs(xu * yv - xv * yu);
    }
  }
  // Clamped to the slice as the samples are.
  const int* local = frame.GetLocalExtent();
  const double ci = std::max(0.0, std::min(frame.UToIndex(su) - local[0], frame.GetNumberOfU() - 1.0));
  const double cj = std::max(0.0, std::min(frame.VToIndex(sv) - local[2], frame.GetNumberOfV() - 1.0));
  su = frame.IndexToU(local[0] + ci);
  sv = frame.IndexToV(local[2] + cj);
  r[0] = 1.0;
  frame.SliceToWorld(su, sv, last->NormalCoordinate, r + 1);
  int ijk[3];
  ijk[frame.GetUAxis()] = local[0] + static_cast<int>(std::floor(ci + 0.5));
  ijk[frame.GetVAxis()] = local[2] + static_cast<int>(std::floor(cj + 0.5));
  ijk[frame.GetNormalAxis()] = last->SliceIndex;
  r[4] = ijk[0];
  r[5] = ijk[1];
  r[6] = ijk[2];
  vtkPointData* pd = last->Input->GetPointData();
  vtkDataArray* values = pd->GetScalars() ? pd->GetScalars() : pd->GetArray(0);
  if (values)
  {
    const vtkIdType id = last->Input->ComputePointId(ijk);
    if (id >= 0 && id < values->GetNumberOfTuples())
    {
      r[7] = values->GetComponent(id, 0);
    }
  }
  r[8] = magnification;
  return r;
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "SliceOrientation: " << vtkFisheyeSliceFrame::GetOrientationName(this->SliceOrientation)
     << "\n";
  os << indent << "SliceIndex: " << this->SliceIndex
     << (this->SliceIndexSet ? "" : " (unset: middle slice)") << "\n";
  os << indent << "Center: (" << this->Center[0] << ", " << this->Center[1] << ", "
     << this->Center[2] << ")" << (this->CenterSet ? "" : " (unset: slice centre)") << "\n";
  os << indent << "Radius: " << this->Radius << (this->RadiusSet ? "" : " (unset: default)")
     << "\n";
  os << indent << "InnerRadius: " << this->InnerRadius
     << (this->InnerRadiusSet ? "" : " (unset: default)") << "\n";
  os << indent << "Profile: " << vtkFisheyeLensConstants::GetProfileName(this->Profile) << "\n";
  os << indent << "Magnification: " << this->Magnification << "\n";
  os << indent << "SourceCoordinates: " << this->SourceCoordinates << "\n";
  os << indent << "ProbePoint: (" << this->ProbePoint[0] << ", " << this->ProbePoint[1] << ", "
     << this->ProbePoint[2] << ")\n";
  os << indent << "ProbeResult:";
  for (double value : this->ProbeResult)
  {
    os << " " << value;
  }
  os << "\n";
  os << indent << "Interpolation: " << InterpolationName(this->Interpolation) << "\n";
  os << indent << "OutputMode: "
     << (this->OutputMode == OUTPUT_VOLUME
            ? "Volume"
            : (this->OutputMode == OUTPUT_SLICE_IN_VOLUME ? "Slice in Volume" : "Slice"))
     << "\n";
  os << indent << "LensEnabled: " << this->LensEnabled << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "SliceIndexRange: [" << this->SliceIndexRange[0] << ", "
     << this->SliceIndexRange[1] << "]\n";
  os << indent << "InputBounds: [" << this->InputBounds[0] << ", " << this->InputBounds[1] << ", "
     << this->InputBounds[2] << ", " << this->InputBounds[3] << ", " << this->InputBounds[4] << ", "
     << this->InputBounds[5] << "]\n";
  os << indent << "RadiusDefault: " << this->RadiusDefault[0] << "\n";
  os << indent << "InnerRadiusDefault: " << this->InnerRadiusDefault[0] << "\n";
  os << indent << "WarnedCellData: " << this->WarnedCellData << "\n";
  os << indent << "WarnedDirection: " << this->WarnedDirection << "\n";
  os << indent << "OutputArrays: " << this->OutputArrays->Current.size() << " current, "
     << this->OutputArrays->Spare.size() << " spare (kept for reuse)\n";
  if (this->Last)
  {
    os << indent << "Last: slice " << this->Last->SliceIndex << ", "
       << (this->Last->Profile
              ? vtkFisheyeLensConstants::GetProfileName(this->Last->Profile->GetProfile())
              : "unwarped")
       << " (for the probe)\n";
  }
  else
  {
    os << indent << "Last: (none)\n";
  }
  if (this->SliceInVolume)
  {
    os << indent << "SliceInVolume: " << this->SliceInVolume->Entries.size()
       << " output array(s) holding the input with slice " << this->SliceInVolume->WarpedSlice
       << " warped\n";
  }
  else
  {
    os << indent << "SliceInVolume: (none)\n";
  }
}
