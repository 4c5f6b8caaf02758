#include "vtkFisheyeSliceFilter.h"

#include "vtkAbstractArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkFisheyeArrayRange.h"
#include "vtkFisheyeDisplacementGrid.h"
#include "vtkFisheyeLensLandmarks.h"
#include "vtkFisheyeParallel.h"
#include "vtkFisheyeSliceFrame.h"
#include "vtkFisheyeSliceResampler.h"
#include "vtkFisheyeThinPlateSplineMapping.h"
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
// Thesis defaults: R = 80 px, Ri = 70 px; the default radius never exceeds 0.4 of the slice's
// shorter side, so the lens fits on small data too.
constexpr double DefaultRadiusPixels = 80.0;
constexpr double DefaultInnerRadiusRatio = 70.0 / 80.0;
constexpr double DefaultRadiusShortSideFraction = 0.4;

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
  return std::min(DefaultRadiusPixels * frame.GetPixelSize(),
    DefaultRadiusShortSideFraction * frame.GetShortSide());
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
vtkFisheyeSliceFilter::~vtkFisheyeSliceFilter() = default;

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
  innerRadius = radius * DefaultInnerRadiusRatio;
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
  this->InnerRadiusDefault[0] = this->InnerRadiusDefault[1] = r * DefaultInnerRadiusRatio;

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

//------------------------------------------------------------------------------
int vtkFisheyeSliceFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  // Valid only for the arrays this update writes in Slice in Volume mode; cleared otherwise.
  const std::unique_ptr<SliceInVolumeState> lastSliceInVolume = std::move(this->SliceInVolume);
  if (!input || !output)
  {
    vtkErrorMacro("Input and output must be vtkImageData.");
    return 0;
  }
  // Arrays to reuse: the filter's own from its last updates (Current first). Those nobody else
  // holds are rewritten below, which spares the page faults of fresh allocations (the bulk of
  // an update's cost for large slices). Only a successful warp puts arrays back in the pool.
  std::vector<vtkSmartPointer<vtkDataArray>> candidates = std::move(this->OutputArrays->Current);
  const size_t numCurrent = candidates.size();
  for (vtkSmartPointer<vtkDataArray>& spare : this->OutputArrays->Spare)
  {
    candidates.push_back(std::move(spare));
  }
  this->OutputArrays->Current.clear();
  this->OutputArrays->Spare.clear();
  output->Initialize();

  int ext[6];
  input->GetExtent(ext);
  if (IsEmptyExtent(ext) || input->GetNumberOfPoints() == 0)
  {
    vtkWarningMacro("Input image is empty; the output is empty.");
    return 1;
  }

  const vtkFisheyeSliceFrame frame(
    this->SliceOrientation, ext, input->GetOrigin(), input->GetSpacing());
  const int nAxis = frame.GetNormalAxis();
  const char* orientation = vtkFisheyeSliceFrame::GetOrientationName(this->SliceOrientation);
  const int sliceIndex = this->ClampedSliceIndex(ext, false);

  // Output extent: the slice, or the input's extent along the normal.
  int outExt[6];
  std::copy(ext, ext + 6, outExt);
  if (this->OutputMode == OUTPUT_SLICE)
  {
    outExt[2 * nAxis] = outExt[2 * nAxis + 1] = sliceIndex;
  }

  // Effective lens parameters: explicit values, or the input's defaults.
  double cu, cv;
  frame.GetCenter(cu, cv);
  if (this->CenterSet)
  {
    frame.WorldToSlice(this->Center, cu, cv);
  }
  const double radius = this->RadiusSet ? this->Radius : DefaultRadius(frame);
  const double innerRadius =
    this->InnerRadiusSet ? this->InnerRadius : radius * DefaultInnerRadiusRatio;

  // Decide whether the lens can be applied; say why not, naming the property.
  bool warp = this->LensEnabled != 0;
  if (warp)
  {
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
    else if (!std::isfinite(radius) || radius <= 0.0)
    {
      why << "Radius (" << radius << ") must be a finite number > 0.";
    }
    else if (!std::isfinite(innerRadius) || innerRadius <= 0.0 || innerRadius > radius)
    {
      why << "InnerRadius (" << innerRadius << ") must be > 0 and <= Radius (" << radius << ").";
    }
    else if (DistanceToRectangle(cu, cv, bounds) >= radius)
    {
      error = false;
      why << "Center (" << this->Center[0] << ", " << this->Center[1] << ", " << this->Center[2]
          << ") puts the whole lens (Radius " << radius << ") off the " << orientation << " slice ["
          << bounds[0] << ", " << bounds[1] << "] x [" << bounds[2] << ", " << bounds[3] << "].";
    }
    if (!why.str().empty())
    {
      if (error)
      {
        vtkErrorMacro(<< why.str() << " The slice is passed through without the lens.");
      }
      else
      {
        vtkWarningMacro(<< why.str() << " The slice is passed through without the lens.");
      }
      warp = false;
    }
  }

  if (!warp)
  {
    PassThrough(input, outExt, output);
    return 1;
  }

  if (!this->WarnedCellData && input->GetCellData()->GetNumberOfArrays() > 0)
  {
    vtkWarningMacro("The lens warps point data only; cell data is not passed to the output.");
    this->WarnedCellData = true;
  }
  if (!this->WarnedDirection && !input->GetDirectionMatrix()->IsIdentity())
  {
    vtkWarningMacro("The input has a non-identity direction matrix; the lens works in index-"
                    "aligned world coordinates (origin + index * spacing).");
    this->WarnedDirection = true;
  }

  // The lens: the thesis spline solved once per lens change, evaluated on grid nodes only.
  vtkFisheyeLensLandmarks landmarks;
  landmarks.Compute(frame, cu, cv, radius, innerRadius);
  vtkFisheyeThinPlateSplineMapping mapping;
  if (!mapping.SetLandmarks(landmarks))
  {
    vtkErrorMacro("The lens landmarks for Center ("
      << cu << ", " << cv << ") and Radius " << radius
      << " give a singular spline; the slice is passed"
         " through without the lens.");
    PassThrough(input, outExt, output);
    return 1;
  }
  vtkFisheyeDisplacementGrid grid;
  grid.Build([&mapping](int n, const double* u, const double* v, double* pu, double* pv)
    { mapping.Map(n, u, v, pu, pv); },
    frame, cu, cv, radius, vtkFisheyeDisplacementGrid::ThinPlateSplineSingularities(landmarks),
    this->NumberOfThreads);

  output->SetExtent(outExt);
  output->SetOrigin(input->GetOrigin());
  output->SetSpacing(input->GetSpacing());
  output->SetDirectionMatrix(input->GetDirectionMatrix());
  output->GetFieldData()->PassData(input->GetFieldData());

  // One output array per numeric input array; one resampler per array and output slice.
  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  const vtkIdType outTuples = output->GetNumberOfPoints();
  const bool sliceInVolume = this->OutputMode == OUTPUT_SLICE_IN_VOLUME;
  const int firstSlice = sliceInVolume ? sliceIndex : outExt[2 * nAxis];
  const int numSlices = sliceInVolume ? 1 : outExt[2 * nAxis + 1] - firstSlice + 1;
  std::vector<vtkDataArray*> inArrays;
  std::vector<vtkSmartPointer<vtkDataArray>> outArrays;
  std::vector<vtkMTimeType> reusedTimes; // a reused array's modification time, 0 if new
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
    // Reusable: referenced only by `candidates` (no output, representation or user holds it),
    // and of the same name, kind and size.
    const auto sameName = [](const char* a, const char* b)
    { return (!a && !b) || (a && b && std::strcmp(a, b) == 0); };
    vtkSmartPointer<vtkDataArray> out;
    for (vtkSmartPointer<vtkDataArray>& candidate : candidates)
    {
      if (candidate && candidate->GetReferenceCount() == 1 && candidate != in &&
        sameName(candidate->GetName(), in->GetName()) &&
        std::strcmp(candidate->GetClassName(), in->GetClassName()) == 0 &&
        candidate->GetNumberOfComponents() == in->GetNumberOfComponents() &&
        candidate->GetNumberOfTuples() == outTuples)
      {
        out = candidate;
        candidate = nullptr; // taken: not a spare any more
        break;
      }
    }
    if (!out)
    {
      out = vtkSmartPointer<vtkDataArray>::Take(in->NewInstance());
      reusedTimes.push_back(0);
    }
    else
    {
      reusedTimes.push_back(out->GetMTime());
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
    inArrays.push_back(in);
    outArrays.push_back(out);
  }

  // Slice in Volume: every slice but the lens' is the input's. An output array still holding
  // the same input (same array, unmodified, same extent and orientation) only needs the slice
  // warped last time restored; any other gets a full copy.
  std::unique_ptr<SliceInVolumeState> sliceInVolumeState;
  if (sliceInVolume)
  {
    sliceInVolumeState.reset(new SliceInVolumeState);
    std::copy(ext, ext + 6, sliceInVolumeState->Extent);
    sliceInVolumeState->Orientation = this->SliceOrientation;
    sliceInVolumeState->WarpedSlice = sliceIndex;
    const bool sameFrame = lastSliceInVolume &&
      std::equal(ext, ext + 6, lastSliceInVolume->Extent) &&
      lastSliceInVolume->Orientation == this->SliceOrientation;
    for (size_t a = 0; a < inArrays.size(); ++a)
    {
      vtkDataArray* in = inArrays[a];
      vtkDataArray* out = outArrays[a];
      const SliceInVolumeState::Entry* known =
        (sameFrame && reusedTimes[a] != 0) ? lastSliceInVolume->Find(out) : nullptr;
      if (known && known->OutputTime == reusedTimes[a] && known->Input == in &&
        known->InputTime == in->GetMTime())
      {
        if (lastSliceInVolume->WarpedSlice != sliceIndex)
        {
          CopySlice(in, out, ext, nAxis, lastSliceInVolume->WarpedSlice);
        }
      }
      else
      {
        out->InsertTuples(0, outTuples, 0, in);
      }
      sliceInVolumeState->Entries.push_back({ in, in->GetMTime(), out, 0 });
    }
  }

  // The output arrays' value ranges (vtkFisheyeArrayRange), from the rows as they are written;
  // in Slice in Volume mode, where most of the volume is copied, from a pass at the end.
  std::vector<vtkFisheyeArrayRange> ranges(outArrays.size());
  for (size_t a = 0; a < outArrays.size(); ++a)
  {
    ranges[a].Initialize(outArrays[a]->GetDataType(), outArrays[a]->GetNumberOfComponents());
  }
  const std::vector<vtkFisheyeArrayRange> emptyRanges = ranges;
  std::mutex rangesMutex;

  // Volume mode works in groups of slices so that progress is reported from this thread.
  const int group = numSlices > 1 ? std::max(1, numSlices / 20) : 1;
  const int nv = frame.GetNumberOfV();
  std::vector<vtkFisheyeSliceResampler> parallel, sequential;
  std::vector<size_t> parallelArray, sequentialArray; // each job's output array
  for (int k0 = 0; k0 < numSlices; k0 += group)
  {
    parallel.clear();
    sequential.clear();
    parallelArray.clear();
    sequentialArray.clear();
    for (int k = k0; k < std::min(numSlices, k0 + group); ++k)
    {
      const vtkFisheyeSliceResampler::Slice inSlice = MakeSlice(ext, frame, firstSlice + k);
      const vtkFisheyeSliceResampler::Slice outSlice = MakeSlice(outExt, frame, firstSlice + k);
      for (size_t a = 0; a < inArrays.size(); ++a)
      {
        vtkFisheyeSliceResampler r;
        if (!r.Prepare(inArrays[a], inSlice, this->Interpolation, outArrays[a], outSlice))
        {
          vtkErrorMacro("Could not resample point array '"
            << (inArrays[a]->GetName() ? inArrays[a]->GetName() : "") << "'.");
          output->Initialize();
          return 0;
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
      const vtkIdType minRows = std::max(1, 8192 / std::max(1, frame.GetNumberOfU()));
      vtkFisheyeParallel::For(0, nv, threads, minRows,
        [&](vtkIdType begin, vtkIdType end)
        {
          std::vector<float> positions(2 * static_cast<size_t>(frame.GetNumberOfU()));
          std::vector<vtkFisheyeArrayRange> blockRanges = emptyRanges;
          for (vtkIdType row = begin; row < end; ++row)
          {
            grid.ComputeRow(static_cast<int>(row), positions.data());
            for (size_t j = 0; j < jobs.size(); ++j)
            {
              jobs[j].ResampleRow(static_cast<int>(row), positions.data());
              if (!sliceInVolume)
              {
                jobs[j].AddRowToRange(static_cast<int>(row), blockRanges[jobArray[j]]);
              }
            }
          }
          const std::lock_guard<std::mutex> lock(rangesMutex);
          for (size_t a = 0; a < ranges.size(); ++a)
          {
            ranges[a].Merge(blockRanges[a]);
          }
        });
    };
    resampleRows(parallel, parallelArray, this->NumberOfThreads);
    resampleRows(sequential, sequentialArray, 1);
    if (numSlices > 1)
    {
      this->UpdateProgress(static_cast<double>(std::min(numSlices, k0 + group)) / numSlices);
    }
  }

  for (size_t a = 0; a < inArrays.size(); ++a)
  {
    const int index = outPD->AddArray(outArrays[a]);
    for (int attribute = 0; attribute < vtkDataSetAttributes::NUM_ATTRIBUTES; ++attribute)
    {
      if (inPD->GetAbstractAttribute(attribute) == inArrays[a])
      {
        outPD->SetActiveAttribute(index, attribute);
      }
    }
  }
  // The range caches, after the arrays' last write and Modified().
  for (size_t a = 0; a < outArrays.size(); ++a)
  {
    if (sliceInVolume)
    {
      ranges[a] = vtkFisheyeArrayRange::Compute(outArrays[a], this->NumberOfThreads);
    }
    ranges[a].Store(outArrays[a]);
  }

  // Keep this update's arrays, and the previous update's ones it could not reuse (a view may
  // still show them; they are free again once it shows these). Only for one-slice outputs: a
  // spare Volume or Slice in Volume array would keep a second copy of the volume alive.
  for (size_t c = 0; c < numCurrent && this->OutputMode == OUTPUT_SLICE; ++c)
  {
    if (candidates[c])
    {
      this->OutputArrays->Spare.push_back(std::move(candidates[c]));
    }
  }
  this->OutputArrays->Current = outArrays;

  if (sliceInVolumeState)
  {
    for (SliceInVolumeState::Entry& entry : sliceInVolumeState->Entries)
    {
      entry.OutputTime = entry.Output->GetMTime();
    }
  }
  this->SliceInVolume = std::move(sliceInVolumeState);
  return 1;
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
