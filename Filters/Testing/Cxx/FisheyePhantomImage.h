// The CT-like phantom (Testing/Phantom) as a vtkImageData, for the filter tests that run on it.
#ifndef FisheyePhantomImage_h
#define FisheyePhantomImage_h

#include "FisheyePhantom.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>

namespace FisheyeTest
{
/**
 * The CT-like phantom (Testing/Phantom) as an image: point array "ImageFile" (uint16, the
 * MetaImage reader's name), origin 0, the phantom's spacing.
 */
inline vtkSmartPointer<vtkImageData> PhantomImage(
  const FisheyePhantom::Parameters& p, const FisheyePhantom::Volume& phantom)
{
  auto volume = vtkSmartPointer<vtkImageData>::New();
  volume->SetDimensions(p.Size);
  volume->SetSpacing(p.Spacing, p.Spacing, p.Spacing);
  vtkNew<vtkUnsignedShortArray> voxels;
  voxels->SetName("ImageFile");
  voxels->SetNumberOfTuples(static_cast<vtkIdType>(phantom.Voxels.size()));
  std::copy(phantom.Voxels.begin(), phantom.Voxels.end(), voxels->GetPointer(0));
  volume->GetPointData()->SetScalars(voxels);
  return volume;
}

/** A phantom of nx x ny x nz voxels (the generator's other defaults), and its image. */
struct PhantomCase
{
  FisheyePhantom::Parameters Parameters;
  FisheyePhantom::Volume Volume;
  vtkSmartPointer<vtkImageData> Image;
};

inline PhantomCase MakePhantom(int nx, int ny, int nz)
{
  PhantomCase c;
  c.Parameters.Size[0] = nx;
  c.Parameters.Size[1] = ny;
  c.Parameters.Size[2] = nz;
  c.Volume = FisheyePhantom::Generate(c.Parameters);
  c.Image = PhantomImage(c.Parameters, c.Volume);
  return c;
}
}

#endif
