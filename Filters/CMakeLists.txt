# Lens maths (pure classes, no pipeline code) and the pipeline filter.
set(classes
  vtkFisheyeSliceFilter)

set(nowrap_classes
  vtkFisheyeArrayRange
  vtkFisheyeDisplacementGrid
  vtkFisheyeLensLandmarks
  vtkFisheyeLensProfile
  vtkFisheyeParallel
  vtkFisheyeRadialLensProfile
  vtkFisheyeSimd
  vtkFisheyeSliceFrame
  vtkFisheyeSliceResampler
  vtkFisheyeThinPlateSplineMapping
  vtkFisheyeThinPlateSplineProfile)

vtk_module_add_module(FisheyeLens::Filters
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes}
  SOURCES vtkFisheyeThinPlateSplineKernel.cxx
  HEADERS vtkFisheyeLensConstants.h
  PRIVATE_HEADERS vtkFisheyeMinMaxPrivate.h vtkFisheyeThinPlateSplineKernel.h)

# The spline's kernel loop: -ffast-math lets GCC vectorise its logarithm (libmvec, in libm).
if (CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(vtkFisheyeThinPlateSplineKernel.cxx
    PROPERTIES COMPILE_OPTIONS "-ffast-math")
endif ()
# The row kernels' vector versions (vtkFisheyeSimd) must give their scalar versions' results bit
# for bit: no fused multiply-add contraction on either side (AVX-512 implies FMA in GCC).
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(vtkFisheyeSliceResampler.cxx vtkFisheyeDisplacementGrid.cxx
    PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif ()
vtk_module_link(FisheyeLens::Filters PRIVATE m)
