# Lens maths (pure classes, no pipeline code) and the pipeline filter.
set(classes
  vtkFisheyeSliceFilter)

set(nowrap_classes
  vtkFisheyeDisplacementGrid
  vtkFisheyeLensLandmarks
  vtkFisheyeParallel
  vtkFisheyeSliceFrame
  vtkFisheyeSliceResampler
  vtkFisheyeThinPlateSplineMapping)

vtk_module_add_module(FisheyeLens::Filters
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes})
