#include "vtkFisheyeThinPlateSplineMapping.h"

#include "vtkFisheyeLensLandmarks.h"
#include "vtkPoints.h"
#include "vtkThinPlateSplineTransform.h"

//------------------------------------------------------------------------------
vtkFisheyeThinPlateSplineMapping::vtkFisheyeThinPlateSplineMapping()
{
  this->Transform->SetBasisToR2LogR();
  this->Transform->SetSigma(1.0);
}

//------------------------------------------------------------------------------
vtkFisheyeThinPlateSplineMapping::~vtkFisheyeThinPlateSplineMapping() = default;

//------------------------------------------------------------------------------
void vtkFisheyeThinPlateSplineMapping::SetLandmarks(const vtkFisheyeLensLandmarks& landmarks)
{
  vtkNew<vtkPoints> source;
  vtkNew<vtkPoints> target;
  source->SetDataTypeToDouble();
  target->SetDataTypeToDouble();
  source->SetNumberOfPoints(vtkFisheyeLensLandmarks::NumberOfLandmarks);
  target->SetNumberOfPoints(vtkFisheyeLensLandmarks::NumberOfLandmarks);
  for (int i = 0; i < vtkFisheyeLensLandmarks::NumberOfLandmarks; ++i)
  {
    const double* s = landmarks.GetSource(i);
    const double* t = landmarks.GetTarget(i);
    source->SetPoint(i, s[0], s[1], 0.0);
    target->SetPoint(i, t[0], t[1], 0.0);
  }
  this->Transform->SetSourceLandmarks(source);
  this->Transform->SetTargetLandmarks(target);
  // Solve now, on this thread, so that Map() never triggers a lazy update.
  this->Transform->Update();
}

//------------------------------------------------------------------------------
void vtkFisheyeThinPlateSplineMapping::Map(double u, double v, double out[2]) const
{
  const double in[3] = { u, v, 0.0 };
  double p[3];
  this->Transform->InternalTransformPoint(in, p);
  out[0] = p[0];
  out[1] = p[1];
}

//------------------------------------------------------------------------------
vtkThinPlateSplineTransform* vtkFisheyeThinPlateSplineMapping::GetTransform() const
{
  return this->Transform;
}
