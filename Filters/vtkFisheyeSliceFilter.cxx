#include "vtkFisheyeSliceFilter.h"

#include "vtkAbstractArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkExtentTranslator.h"
#include "vtkFieldData.h"
#include "vtkFisheyeArrayRange.h"
#include "vtkFisheyeDisplacementGrid.h"
#include "vtkFisheyeLensProfile.h"
#include "vtkFisheyeParallel.h"
#include "vtkFisheyeSliceFrame.h"
#include "vtkFisheyeSliceResampler.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationExecutivePortKey.h"
#include "vtkInformationIntegerRequestKey.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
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
// Copies the region r (an extent inside both) from one array on extent fe to another of the same
// kind on extent te, as runs of consecutive tuples (whole x rows, whole slabs or one run where
// the extents allow).
void CopyRegion(
  vtkDataArray* from, const int fe[6], vtkDataArray* to, const int te[6], const int r[6])
{
  vtkIdType fs[3], ts[3];
  AxisStrides(fe, fs);
  AxisStrides(te, ts);
  const auto tuple = [](const int e[6], const vtkIdType st[3], int x, int y, int z)
  { return (x - e[0]) * st[0] + (y - e[2]) * st[1] + (z - e[4]) * st[2]; };
  const bool fullX = r[0] == fe[0] && r[1] == fe[1] && r[0] == te[0] && r[1] == te[1];
  const bool fullY = fullX && r[2] == fe[2] && r[3] == fe[3] && r[2] == te[2] && r[3] == te[3];
  const vtkIdType row = r[1] - r[0] + 1;
  for (int z = r[4]; z <= r[5]; ++z)
  {
    if (fullY)
    {
      // Whole slabs: consecutive z slabs are one run too.
      const int z1 = r[5];
      to->InsertTuples(
        tuple(te, ts, r[0], r[2], z), (z1 - z + 1) * ts[2], tuple(fe, fs, r[0], r[2], z), from);
      break;
    }
    if (fullX)
    {
      // Whole rows: the rows of one z are one run.
      to->InsertTuples(
        tuple(te, ts, r[0], r[2], z), (r[3] - r[2] + 1) * row, tuple(fe, fs, r[0], r[2], z), from);
      continue;
    }
    for (int y = r[2]; y <= r[3]; ++y)
    {
      to->InsertTuples(tuple(te, ts, r[0], y, z), row, tuple(fe, fs, r[0], y, z), from);
    }
  }
}

// The extent e with axis `axis` restricted to [n, n].
void SliceOf(const int e[6], int axis, int n, int slice[6])
{
  std::copy(e, e + 6, slice);
  slice[2 * axis] = slice[2 * axis + 1] = n;
}

// Whether extent a holds extent b.
bool Holds(const int a[6], const int b[6])
{
  return a[0] <= b[0] && b[1] <= a[1] && a[2] <= b[2] && b[3] <= a[3] && a[4] <= b[4] &&
    b[5] <= a[5];
}

// Whether the producer of an input can produce sub-extents (CAN_PRODUCE_SUB_EXTENT), looking
// through the pass-through filter ParaView puts behind every source (vtkPVPostFilter, which does
// not forward the flag).
bool CanProduceSubExtents(vtkInformation* info)
{
  for (int depth = 0; info && depth < 8; ++depth)
  {
    if (info->Has(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT()))
    {
      return info->Get(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT()) != 0;
    }
    vtkExecutive* producer = vtkExecutive::PRODUCER()->GetExecutive(info);
    vtkAlgorithm* algorithm = producer ? producer->GetAlgorithm() : nullptr;
    if (!algorithm || !algorithm->IsA("vtkPVPostFilter") ||
      algorithm->GetNumberOfInputPorts() < 1 || algorithm->GetNumberOfInputConnections(0) < 1)
    {
      return false;
    }
    info = algorithm->GetInputInformation(0, 0);
  }
  return false;
}

// The input's origin and spacing from its pipeline information (defaults 0 and 1).
void InputGeometry(vtkInformation* inInfo, double origin[3], double spacing[3])
{
  if (inInfo->Has(vtkDataObject::ORIGIN()))
  {
    inInfo->Get(vtkDataObject::ORIGIN(), origin);
  }
  if (inInfo->Has(vtkDataObject::SPACING()))
  {
    inInfo->Get(vtkDataObject::SPACING(), spacing);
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
  int Extent[6];    // the input's
  int OutExtent[6]; // the output's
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
  InputGeometry(inInfo, origin, spacing);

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
  this->InnerRadiusDefault[0] = this->InnerRadiusDefault[1] =
    r * vtkFisheyeLensConstants::DefaultInnerRadiusRatio;

  int outWhole[6];
  this->OutputWholeExtent(whole, outWhole);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), outWhole, 6);
  // The output can be produced piece by piece (MPI ranks, streaming): each piece is computed
  // from the whole slice's lens and asks upstream only for what it samples.
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFilter::OutputWholeExtent(const int whole[6], int outWhole[6])
{
  std::copy(whole, whole + 6, outWhole);
  if (this->OutputMode == OUTPUT_SLICE && !IsEmptyExtent(whole))
  {
    int uAxis, vAxis, nAxis;
    vtkFisheyeSliceFrame::GetAxes(this->SliceOrientation, uAxis, vAxis, nAxis);
    outWhole[2 * nAxis] = outWhole[2 * nAxis + 1] = this->ClampedSliceIndex(whole, false);
  }
}

// The lens of one whole slice frame and the lens properties: whether it applies (else why
// not), its profile and the grid that serves it. Made once per lens change and shared by
// RequestUpdateExtent, RequestData and the probe.
struct vtkFisheyeSliceFilter::LensPlan
{
  vtkFisheyeSliceFrame Frame; // of the whole extent
  vtkFisheyeLensProfile::Lens Lens;
  double Center[3] = { 0.0, 0.0, 0.0 }; // the property (its normal component is checked too)
  int ProfileType = PROFILE_THESIS_TPS;
  bool Enabled = true;
  bool Warp = false;  // the lens applies
  bool Error = false; // Why is an error (else a warning)
  std::string Why;    // empty when the lens applies or is off
  std::unique_ptr<vtkFisheyeLensProfile> Profile;
  vtkFisheyeDisplacementGrid Grid;
};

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
  // Ask upstream for exactly what this output piece needs, as one piece: the input must not be
  // split again by piece number (a producer that handles pieces, e.g. ParaView's XML image
  // reader, would read only *its* piece of the request). Only producers that say they can
  // produce sub-extents are asked for less than the whole extent: vtkMetaImageReader, which
  // does not, reads the whole file into a buffer of the requested size (a heap overflow), and
  // the filter takes its piece out of the whole instead.
  int requested[6];
  std::copy(whole, whole + 6, requested);
  int piece[6];
  if (CanProduceSubExtents(inInfo) && this->GetOutputPiece(outInfo, whole, piece))
  {
    this->RequestedInputExtent(inInfo, whole, piece, requested);
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), requested, 6);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkFisheyeSliceFilter::GetOutputPiece(
  vtkInformation* outInfo, const int whole[6], int piece[6])
{
  // The output's update extent, split into this piece as vtkStreamingDemandDrivenPipeline will
  // split it before RequestData (CAN_PRODUCE_SUB_EXTENT): the same extent translator call.
  int outWhole[6];
  this->OutputWholeExtent(whole, outWhole);
  int update[6];
  std::copy(outWhole, outWhole + 6, update);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), update);
  }
  const int pieces = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    : 1;
  if (pieces > 1)
  {
    const int number = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
    const int ghosts =
      outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
    const int split = outInfo->Has(vtkExtentTranslator::UPDATE_SPLIT_MODE())
      ? outInfo->Get(vtkExtentTranslator::UPDATE_SPLIT_MODE())
      : vtkExtentTranslator::BLOCK_MODE;
    vtkNew<vtkExtentTranslator> translator;
    int all[6];
    std::copy(update, update + 6, all);
    translator->PieceToExtentThreadSafe(number, pieces, ghosts, all, update, split, 0);
  }
  // Clipped to the output's whole extent.
  for (int a = 0; a < 3; ++a)
  {
    piece[2 * a] = std::max(update[2 * a], outWhole[2 * a]);
    piece[2 * a + 1] = std::min(update[2 * a + 1], outWhole[2 * a + 1]);
  }
  return !IsEmptyExtent(piece);
}

//------------------------------------------------------------------------------
void vtkFisheyeSliceFilter::RequestedInputExtent(
  vtkInformation* inInfo, const int whole[6], const int piece[6], int requested[6])
{
  // Along the normal: the piece's slices (Slice mode: the one slice). In the plane: the piece
  // itself (the pixels the lens leaves alone are copies) and, where the piece holds warped
  // slices, the input pixels its warped pixels sample, with the interpolation's support.
  std::copy(piece, piece + 6, requested);
  double origin[3] = { 0.0, 0.0, 0.0 };
  double spacing[3] = { 1.0, 1.0, 1.0 };
  InputGeometry(inInfo, origin, spacing);
  const vtkFisheyeSliceFrame frame(this->SliceOrientation, whole, origin, spacing);
  const int uAxis = frame.GetUAxis();
  const int vAxis = frame.GetVAxis();
  const int nAxis = frame.GetNormalAxis();
  const int n = this->ClampedSliceIndex(whole, false);
  const bool warped = this->OutputMode != OUTPUT_SLICE_IN_VOLUME ||
    (piece[2 * nAxis] <= n && n <= piece[2 * nAxis + 1]);
  const std::shared_ptr<LensPlan> plan = warped ? this->PlanLens(frame) : nullptr;
  if (!plan || !plan->Warp)
  {
    return;
  }
  // The piece in slice-local indices, then the source's.
  const int* local = frame.GetLocalExtent();
  const int region[4] = { piece[2 * uAxis] - local[0], piece[2 * uAxis + 1] - local[0],
    piece[2 * vAxis] - local[2], piece[2 * vAxis + 1] - local[2] };
  int source[4];
  if (plan->Grid.GetSourceExtent(region, source, this->NumberOfThreads))
  {
    requested[2 * uAxis] = std::min(requested[2 * uAxis], local[0] + source[0]);
    requested[2 * uAxis + 1] = std::max(requested[2 * uAxis + 1], local[0] + source[1]);
    requested[2 * vAxis] = std::min(requested[2 * vAxis], local[2] + source[2]);
    requested[2 * vAxis + 1] = std::max(requested[2 * vAxis + 1], local[2] + source[3]);
  }
}

//------------------------------------------------------------------------------
std::shared_ptr<vtkFisheyeSliceFilter::LensPlan> vtkFisheyeSliceFilter::PlanLens(
  const vtkFisheyeSliceFrame& frame)
{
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

  const auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  const LensPlan* last = this->Plan.get();
  if (last && last->Frame == frame && last->ProfileType == this->Profile &&
    last->Enabled == (this->LensEnabled != 0) && same(last->Lens.CenterU, lens.CenterU) &&
    same(last->Lens.CenterV, lens.CenterV) && same(last->Lens.Radius, lens.Radius) &&
    same(last->Lens.InnerRadius, lens.InnerRadius) &&
    same(last->Lens.Magnification, lens.Magnification) && same(last->Center[0], this->Center[0]) &&
    same(last->Center[1], this->Center[1]) && same(last->Center[2], this->Center[2]))
  {
    return this->Plan;
  }

  auto plan = std::make_shared<LensPlan>();
  plan->Frame = frame;
  plan->Lens = lens;
  plan->ProfileType = this->Profile;
  plan->Enabled = this->LensEnabled != 0;
  std::copy(this->Center, this->Center + 3, plan->Center);
  this->Plan = plan;
  if (!plan->Enabled)
  {
    return plan;
  }

  // Decide whether the lens can be applied; say why not, naming the property.
  const char* orientation = vtkFisheyeSliceFrame::GetOrientationName(this->SliceOrientation);
  const int* e = frame.GetLocalExtent();
  std::ostringstream why;
  bool error = true;
  double bounds[4];
  frame.GetBounds(bounds);
  if (!frame.IsTwoDimensional())
  {
    why << "SliceOrientation " << orientation << " needs more than one sample along both "
        << "in-plane axes, but the input's " << orientation << " slices are " << e[1] - e[0] + 1
        << " x " << e[3] - e[2] + 1 << " samples; choose the orientation the image lies in.";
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
    plan->Profile = vtkFisheyeLensProfile::New(this->Profile);
    std::string profileWhy;
    if (!plan->Profile)
    {
      why << "Profile " << this->Profile << " is unknown.";
    }
    else if (!plan->Profile->SetLens(frame, lens, profileWhy))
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
  plan->Why = why.str();
  plan->Error = error;
  plan->Warp = plan->Why.empty();
  if (plan->Warp)
  {
    plan->Grid.Build(*plan->Profile, this->NumberOfThreads);
  }
  else
  {
    plan->Profile.reset();
  }
  return plan;
}

// Everything one update works with, passed between the steps of RequestData.
struct vtkFisheyeSliceFilter::UpdateState
{
  vtkImageData* Input = nullptr;
  vtkImageData* Output = nullptr;
  int Whole[6];     // the input's whole extent: the lens' frame
  int Extent[6];    // the input's data (what upstream delivered: the request or more)
  int OutExtent[6]; // this output piece (the slice, the volume, or a piece of either)
  vtkFisheyeSliceFrame Frame;
  int SliceIndex = 0;
  bool SliceInVolumeMode = false;
  bool Reporting = true;  // piece 0 (or the only piece) says what is wrong, once for all ranks
  int FirstSlice = 0;     // the slices to warp: [FirstSlice, FirstSlice + NumberOfSlices)
  int NumberOfSlices = 0; //

  std::shared_ptr<LensPlan> Plan;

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
  std::shared_ptr<LensPlan> Plan; // Plan->Warp false: unwarped
  vtkFisheyeSliceFrame Frame;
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

// FisheyeSourcePoint and FisheyeMagnification of the identity on extent e: each point shows
// itself, magnification 1.
void FillIdentitySourceCoordinates(const int e[6], const double origin[3], const double spacing[3],
  double* points, double* magnifications, int threads)
{
  vtkIdType strides[3];
  AxisStrides(e, strides);
  vtkFisheyeParallel::For(e[4], e[5] + 1, threads, 1,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType z = begin; z < end; ++z)
      {
        for (int y = e[2]; y <= e[3]; ++y)
        {
          vtkIdType t = (z - e[4]) * strides[2] + (y - e[2]) * strides[1];
          for (int x = e[0]; x <= e[1]; ++x, ++t)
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

  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  u.Reporting = !outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) ||
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) <= 0;
  u.Input->GetExtent(u.Extent);
  std::copy(u.Extent, u.Extent + 6, u.Whole);
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), u.Whole);
  }
  if (IsEmptyExtent(u.Whole) || IsEmptyExtent(u.Extent) || u.Input->GetNumberOfPoints() == 0)
  {
    if (u.Reporting)
    {
      vtkWarningMacro("Input image is empty; the output is empty.");
    }
    return 1;
  }
  // The lens lives in the frame of the whole slice, whatever piece this is.
  u.Frame = vtkFisheyeSliceFrame(
    this->SliceOrientation, u.Whole, u.Input->GetOrigin(), u.Input->GetSpacing());
  const int nAxis = u.Frame.GetNormalAxis();
  u.SliceIndex = this->ClampedSliceIndex(u.Whole, u.Reporting);

  // This output piece: the update extent (already this piece's), within the output's whole.
  int outWhole[6];
  this->OutputWholeExtent(u.Whole, outWhole);
  std::copy(outWhole, outWhole + 6, u.OutExtent);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    int update[6];
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), update);
    for (int a = 0; a < 3; ++a)
    {
      u.OutExtent[2 * a] = std::max(update[2 * a], outWhole[2 * a]);
      u.OutExtent[2 * a + 1] = std::min(update[2 * a + 1], outWhole[2 * a + 1]);
    }
  }
  if (IsEmptyExtent(u.OutExtent))
  {
    return 1; // no piece for this process (more pieces than samples)
  }
  if (!Holds(u.Extent, u.OutExtent))
  {
    vtkErrorMacro("The input's extent ["
      << u.Extent[0] << ", " << u.Extent[1] << ", " << u.Extent[2] << ", " << u.Extent[3] << ", "
      << u.Extent[4] << ", " << u.Extent[5] << "] does not hold the requested output piece.");
    return 0;
  }
  u.SliceInVolumeMode = this->OutputMode == OUTPUT_SLICE_IN_VOLUME;
  if (u.SliceInVolumeMode)
  {
    u.FirstSlice = u.SliceIndex;
    u.NumberOfSlices =
      (u.OutExtent[2 * nAxis] <= u.SliceIndex && u.SliceIndex <= u.OutExtent[2 * nAxis + 1]) ? 1
                                                                                             : 0;
  }
  else
  {
    u.FirstSlice = u.OutExtent[2 * nAxis];
    u.NumberOfSlices = u.OutExtent[2 * nAxis + 1] - u.FirstSlice + 1;
  }

  this->Last.reset(new LastLens);
  this->Last->Input = u.Input;
  this->Last->Frame = u.Frame;
  this->Last->SliceIndex = u.SliceIndex;
  this->Last->NormalCoordinate = u.Frame.SliceIndexToNormalCoordinate(u.SliceIndex);

  const bool warp = this->DecideLens(u);
  this->Last->Plan = u.Plan;
  if (!warp)
  {
    PassThrough(u.Input, u.OutExtent, u.Output);
    if (this->SourceCoordinates)
    {
      // The same arrays with the lens off, so that what reads them keeps working: identity.
      vtkNew<vtkDoubleArray> points;
      points->SetName(SourcePointName);
      points->SetNumberOfComponents(3);
      points->SetNumberOfTuples(u.Output->GetNumberOfPoints());
      vtkNew<vtkDoubleArray> magnifications;
      magnifications->SetName(MagnificationName);
      magnifications->SetNumberOfTuples(u.Output->GetNumberOfPoints());
      FillIdentitySourceCoordinates(u.OutExtent, u.Input->GetOrigin(), u.Input->GetSpacing(),
        points->GetPointer(0), magnifications->GetPointer(0), this->NumberOfThreads);
      u.Output->GetPointData()->AddArray(points);
      u.Output->GetPointData()->AddArray(magnifications);
    }
    return 1;
  }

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
  return 1;
}

//------------------------------------------------------------------------------
bool vtkFisheyeSliceFilter::DecideLens(UpdateState& u)
{
  u.Plan = this->PlanLens(u.Frame);
  const LensPlan& plan = *u.Plan;
  if (!plan.Enabled)
  {
    return false;
  }
  if (!plan.Warp)
  {
    if (u.Reporting && plan.Error)
    {
      vtkErrorMacro(<< plan.Why << " The slice is passed through without the lens.");
    }
    else if (u.Reporting)
    {
      vtkWarningMacro(<< plan.Why << " The slice is passed through without the lens.");
    }
    return false;
  }
  if (u.Reporting && !this->WarnedCellData && u.Input->GetCellData()->GetNumberOfArrays() > 0)
  {
    vtkWarningMacro("The lens warps point data only; cell data is not passed to the output.");
    this->WarnedCellData = true;
  }
  if (u.Reporting && !this->WarnedDirection && !u.Input->GetDirectionMatrix()->IsIdentity())
  {
    vtkWarningMacro("The input has a non-identity direction matrix; the lens works in index-"
                    "aligned world coordinates (origin + index * spacing).");
    this->WarnedDirection = true;
  }
  return true;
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
    vtkSmartPointer<vtkDataArray> out = TakeReusable(
      u.Candidates, in->GetName(), in->GetClassName(), in->GetNumberOfComponents(), outTuples, in);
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
  const SliceInVolumeState* last = u.LastSliceInVolume.get();
  u.SliceInVolume.reset(new SliceInVolumeState);
  std::copy(u.Extent, u.Extent + 6, u.SliceInVolume->Extent);
  std::copy(u.OutExtent, u.OutExtent + 6, u.SliceInVolume->OutExtent);
  u.SliceInVolume->Orientation = this->SliceOrientation;
  u.SliceInVolume->WarpedSlice = u.SliceIndex;
  const bool sameFrame = last && std::equal(u.Extent, u.Extent + 6, last->Extent) &&
    std::equal(u.OutExtent, u.OutExtent + 6, last->OutExtent) &&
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
      const int w = last->WarpedSlice;
      if (w != u.SliceIndex && u.OutExtent[2 * nAxis] <= w && w <= u.OutExtent[2 * nAxis + 1])
      {
        int slice[6];
        SliceOf(u.OutExtent, nAxis, w, slice);
        CopyRegion(in, u.Extent, out, u.OutExtent, slice);
      }
    }
    else
    {
      CopyRegion(in, u.Extent, out, u.OutExtent, u.OutExtent);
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
  const std::vector<vtkFisheyeArrayRange> emptyRanges(
    u.Ranges.begin(), u.Ranges.begin() + u.NumberOfWarped);
  std::mutex rangesMutex;

  // Per row: the lens' span resampled from the profile's positions, the rest copied as it is
  // (the identity, bit for bit). The lens is the whole slice's: rows and columns below are the
  // whole slice's local indices; this output piece is [pu0, pu1) x [pv0, pv1) of them and the
  // input's data starts at (iu0, iv0). Volume mode works in groups of slices so that progress
  // is reported from this thread.
  const vtkFisheyeDisplacementGrid& grid = u.Plan->Grid;
  const int uAxis = frame.GetUAxis();
  const int vAxis = frame.GetVAxis();
  const int* local = frame.GetLocalExtent();
  const int nu = frame.GetNumberOfU();
  const int nv = frame.GetNumberOfV();
  const int pu0 = u.OutExtent[2 * uAxis] - local[0];
  const int pu1 = u.OutExtent[2 * uAxis + 1] - local[0] + 1;
  const int pv0 = u.OutExtent[2 * vAxis] - local[2];
  const int pv1 = u.OutExtent[2 * vAxis + 1] - local[2] + 1;
  const int iu0 = u.Extent[2 * uAxis] - local[0];
  const int iv0 = u.Extent[2 * vAxis] - local[2];
  const bool partialInput = iu0 != 0 || iv0 != 0 || u.Extent[2 * uAxis + 1] - local[0] + 1 != nu ||
    u.Extent[2 * vAxis + 1] - local[2] + 1 != nv;
  const int outputOrigin[2] = { pu0 - iu0, pv0 - iv0 };
  const float hiU = static_cast<float>(nu - 1);
  const float hiV = static_cast<float>(nv - 1);
  const float shiftU = static_cast<float>(iu0);
  const float shiftV = static_cast<float>(iv0);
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
        if (!r.Prepare(
              u.InArrays[a], inSlice, this->Interpolation, u.OutArrays[a], outSlice, outputOrigin))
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
      const vtkIdType minRows = std::max(1, 8192 / std::max(1, pu1 - pu0));
      vtkFisheyeParallel::For(pv0, pv1, threads, minRows,
        [&](vtkIdType begin, vtkIdType end)
        {
          std::vector<float> positions(2 * static_cast<size_t>(nu));
          std::vector<vtkFisheyeArrayRange> blockRanges = emptyRanges;
          for (vtkIdType row = begin; row < end; ++row)
          {
            int first, last;
            grid.ComputeSpan(static_cast<int>(row), positions.data(), first, last, pu0, pu1);
            if (partialInput)
            {
              // Clamped to the whole slice as the samples would be, then relative to the
              // input's data (exact in float: integer shifts of values below 2^24).
              for (int i = first; i < last; ++i)
              {
                float& x = positions[2 * i];
                float& y = positions[2 * i + 1];
                x = (x > 0.0f ? std::min(x, hiU) : 0.0f) - shiftU;
                y = (y > 0.0f ? std::min(y, hiV) : 0.0f) - shiftV;
              }
            }
            const float* piecePositions = positions.data() + 2 * pu0;
            const int j = static_cast<int>(row) - pv0;
            for (size_t job = 0; job < jobs.size(); ++job)
            {
              jobs[job].WriteRow(j, first - pu0, last - pu0, piecePositions,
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
      this->UpdateProgress(
        static_cast<double>(std::min(u.NumberOfSlices, k0 + group)) / u.NumberOfSlices);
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
  const vtkFisheyeLensProfile& profile = *u.Plan->Profile;
  const vtkFisheyeDisplacementGrid& grid = u.Plan->Grid;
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
  // The piece [pu0, pu1) x [pv0, pv1) of the whole slice (local indices), and the rows around it
  // [rv0, rv1) that the differences read.
  const int pu0 = oe[2 * uAxis] - local[0];
  const int pu1 = oe[2 * uAxis + 1] - local[0] + 1;
  const int pv0 = oe[2 * vAxis] - local[2];
  const int pv1 = oe[2 * vAxis + 1] - local[2] + 1;
  const int rv0 = std::max(0, pv0 - 1);
  const int rv1 = std::min(nv, pv1 + 1);
  const vtkIdType minRows = std::max(1, 8192 / std::max(1, nu));

  // Slice in Volume: the identity everywhere first (the lens slice is overwritten below).
  if (u.SliceInVolumeMode)
  {
    FillIdentitySourceCoordinates(
      oe, origin, spacing, points, magnifications, this->NumberOfThreads);
  }

  // Without a closed form (the thesis spline) the magnification is 1 / |det J| of the sampled
  // positions' central differences (one-sided at the whole slice's edges), in index units: det J
  // is the same in world units, the spacing scales input and output alike.
  std::vector<double> sliceMagnification(static_cast<size_t>(nu) * (pv1 - pv0));
  std::vector<float> slicePositions(2 * static_cast<size_t>(nu) * (rv1 - rv0));
  const auto position = [&](vtkIdType j, int i)
  { return slicePositions.data() + 2 * ((j - rv0) * nu + i); };
  vtkFisheyeParallel::For(rv0, rv1, this->NumberOfThreads, minRows,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType j = begin; j < end; ++j)
      {
        grid.ComputeRow(static_cast<int>(j), position(j, 0));
      }
    });
  vtkFisheyeParallel::For(pv0, pv1, this->NumberOfThreads, minRows,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<double> uu(nu), vv(nu);
      for (vtkIdType j = begin; j < end; ++j)
      {
        double* m = sliceMagnification.data() + (j - pv0) * nu;
        for (int i = 0; i < nu; ++i)
        {
          uu[i] = frame.IndexToU(local[0] + i);
          vv[i] = frame.IndexToV(local[2] + static_cast<int>(j));
        }
        if (profile.GetAreaMagnification(nu, uu.data(), vv.data(), m))
        {
          continue;
        }
        const vtkIdType j0 = j > 0 ? j - 1 : j;
        const vtkIdType j1 = j + 1 < nv ? j + 1 : j;
        for (int i = 0; i < nu; ++i)
        {
          const int i0 = i > 0 ? i - 1 : i;
          const int i1 = i + 1 < nu ? i + 1 : i;
          const float* a = position(j, i0);
          const float* b = position(j, i1);
          const float* c = position(j0, i);
          const float* d = position(j1, i);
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
  const int rows = pv1 - pv0;
  vtkFisheyeParallel::For(0, static_cast<vtkIdType>(u.NumberOfSlices) * rows, this->NumberOfThreads,
    minRows,
    [&](vtkIdType begin, vtkIdType end)
    {
      int index[3];
      for (vtkIdType item = begin; item < end; ++item)
      {
        const int k = first + static_cast<int>(item / rows);
        const int j = pv0 + static_cast<int>(item % rows);
        const double normal = frame.SliceIndexToNormalCoordinate(k);
        index[nAxis] = k - oe[2 * nAxis];
        index[vAxis] = j - pv0;
        for (int i = pu0; i < pu1; ++i)
        {
          index[uAxis] = i - pu0;
          const vtkIdType t = index[0] * strides[0] + index[1] * strides[1] + index[2] * strides[2];
          const float* p = position(j, i);
          frame.SliceToWorld(frame.IndexToU(local[0] + ClampToSlice(p[0], nu)),
            frame.IndexToV(local[2] + ClampToSlice(p[1], nv)), normal, points + 3 * t);
          magnifications[t] = sliceMagnification[static_cast<size_t>(j - pv0) * nu + i];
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
    for (int attribute = 0;
         attribute < vtkDataSetAttributes::NUM_ATTRIBUTES && a < u.NumberOfWarped; ++attribute)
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
  this->Probe(this->ProbePoint, this->ProbeResult);
  return this->ProbeResult;
}

//------------------------------------------------------------------------------
int vtkFisheyeSliceFilter::Probe(const double point[3], double r[ProbeResultSize]) const
{
  std::fill(r, r + ProbeResultSize, std::nan(""));
  r[0] = 0.0;
  const LastLens* last = this->Last.get();
  if (!last || !last->Input || !std::isfinite(point[0]) || !std::isfinite(point[1]) ||
    !std::isfinite(point[2]))
  {
    return PROBE_OFF_SLICE;
  }
  const vtkFisheyeSliceFrame& frame = last->Frame;
  double pu, pv;
  frame.WorldToSlice(point, pu, pv);
  double bounds[4];
  frame.GetBounds(bounds);
  if (DistanceToRectangle(pu, pv, bounds) > 0.0)
  {
    return PROBE_OFF_SLICE;
  }
  double su = pu, sv = pv, magnification = 1.0;
  const vtkFisheyeLensProfile* profile =
    last->Plan && last->Plan->Warp ? last->Plan->Profile.get() : nullptr;
  if (profile)
  {
    profile->Map(1, &pu, &pv, &su, &sv);
    if (!profile->GetAreaMagnification(1, &pu, &pv, &magnification))
    {
      // Central differences of the exact mapping, half a pixel either side.
      const double h = 0.5 * frame.GetPixelSize();
      double u4[4] = { pu + h, pu - h, pu, pu };
      double v4[4] = { pv, pv, pv + h, pv - h };
      double mu[4], mv[4];
      profile->Map(4, u4, v4, mu, mv);
      const double xu = (mu[0] - mu[1]) / (2 * h), yu = (mv[0] - mv[1]) / (2 * h);
      const double xv = (mu[2] - mu[3]) / (2 * h), yv = (mv[2] - mv[3]) / (2 * h);
      magnification = 1.0 / std::abs(xu * yv - xv * yu);
    }
  }
  // Clamped to the (whole) slice as the samples are.
  const int* slice = frame.GetLocalExtent();
  const double ci =
    std::max(0.0, std::min(frame.UToIndex(su) - slice[0], frame.GetNumberOfU() - 1.0));
  const double cj =
    std::max(0.0, std::min(frame.VToIndex(sv) - slice[2], frame.GetNumberOfV() - 1.0));
  su = frame.IndexToU(slice[0] + ci);
  sv = frame.IndexToV(slice[2] + cj);
  r[0] = 1.0;
  frame.SliceToWorld(su, sv, last->NormalCoordinate, r + 1);
  int ijk[3];
  ijk[frame.GetUAxis()] = slice[0] + static_cast<int>(std::floor(ci + 0.5));
  ijk[frame.GetVAxis()] = slice[2] + static_cast<int>(std::floor(cj + 0.5));
  ijk[frame.GetNormalAxis()] = last->SliceIndex;
  r[4] = ijk[0];
  r[5] = ijk[1];
  r[6] = ijk[2];
  r[8] = magnification;
  // The value only where this process' input holds the voxel (a piece of a distributed input
  // has fewer points than the whole slice: ComputePointId() does not check the extent).
  const int* extent = last->Input->GetExtent();
  for (int a = 0; a < 3; ++a)
  {
    if (ijk[a] < extent[2 * a] || ijk[a] > extent[2 * a + 1])
    {
      return PROBE_VALUE_ELSEWHERE;
    }
  }
  vtkPointData* pd = last->Input->GetPointData();
  vtkDataArray* values = pd->GetScalars() ? pd->GetScalars() : pd->GetArray(0);
  const vtkIdType id = last->Input->ComputePointId(ijk);
  if (values && id >= 0 && id < values->GetNumberOfTuples())
  {
    r[7] = values->GetComponent(id, 0);
  }
  return PROBE_VALUE_HERE;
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
       << (this->Last->Plan && this->Last->Plan->Warp
              ? vtkFisheyeLensConstants::GetProfileName(this->Last->Plan->ProfileType)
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
