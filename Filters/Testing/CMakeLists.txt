# C++ tests of the lens maths and of vtkFisheyeSliceFilter (plain executables, one per file).
set(fisheye_filter_tests
  TestFisheyeLensGeometry
  TestFisheyeLensProfiles
  TestFisheyeDisplacementGrid
  TestFisheyeSliceFilter
  TestFisheyeOutputArrays
  TestFisheyeBadInput
  TestFisheyeDataBaseline
  TestFisheyeSimd
  TestFisheyeParallel)

set(TestFisheyeDataBaseline_ARGS
  "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline/TestFisheyeDataBaseline.vti"
  "${CMAKE_CURRENT_BINARY_DIR}/TestFisheyeDataBaseline.vti")

foreach (test IN LISTS fisheye_filter_tests)
  add_executable(${test} Cxx/${test}.cxx)
  target_link_libraries(${test} PRIVATE
    FisheyeLens::Filters
    FisheyePhantom
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonTransforms
    VTK::ImagingCore
    VTK::IOXML)
  target_include_directories(${test} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Cxx")
  add_test(NAME Filters.${test} COMMAND ${test} ${${test}_ARGS})
  set_tests_properties(Filters.${test} PROPERTIES LABELS "FisheyeLens;Filters")
endforeach ()
