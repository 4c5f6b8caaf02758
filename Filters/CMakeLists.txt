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
  NOWRAP_CLASSES ${nowrap_classes}
  SOURCES vtkFisheyeThinPlateSplineKernel.cxx
  PRIVATE_HEADERS vtkFisheyeThinPlateSplineKernel.h)

# The spline's kernel loop: -ffast-math lets GCC vectorise its logarithm (libmvec, in libm).
if (CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(vtkFisheyeThinPlateSplineKernel.cxx
    PROPERTIES COMPILE_OPTIONS "-ffast-math")
endif ()
vtk_module_link(FisheyeLens::Filters PRIVATE m)
