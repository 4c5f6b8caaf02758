# fisheye-benchmark: lens-move timings, accuracy, locality and memory of the fish-eye lens
# (issue 4). Built with the project; ctest runs it once at tiny sizes (no timing assertions).
find_package(Threads REQUIRED)

add_executable(fisheye-benchmark FisheyeBenchmark.cxx)
target_link_libraries(fisheye-benchmark PRIVATE
  FisheyeLens::Filters
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel
  VTK::CommonTransforms
  VTK::ImagingCore
  Threads::Threads)
vtk_module_autoinit(TARGETS fisheye-benchmark
  MODULES FisheyeLens::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
          VTK::CommonTransforms VTK::ImagingCore)

# fisheye-profile: the filter's lens moves only, for profilers and quick A/B timings.
add_executable(fisheye-profile FisheyeProfile.cxx)
target_link_libraries(fisheye-profile PRIVATE
  FisheyeLens::Filters
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonExecutionModel)
vtk_module_autoinit(TARGETS fisheye-profile
  MODULES FisheyeLens::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)

# What the program prints as its build: the build type and the flags it was compiled with.
if (CMAKE_CONFIGURATION_TYPES)
  set(_fisheye_build_type "$<CONFIG>")
  set(_fisheye_flags "${CMAKE_CXX_FLAGS}")
else ()
  set(_fisheye_build_type "${CMAKE_BUILD_TYPE}")
  string(TOUPPER "${CMAKE_BUILD_TYPE}" _fisheye_bt)
  set(_fisheye_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_fisheye_bt}}")
endif ()
string(STRIP "${_fisheye_flags}" _fisheye_flags)
target_compile_definitions(fisheye-benchmark PRIVATE
  "FISHEYE_BENCHMARK_BUILD_TYPE=\"${_fisheye_build_type}\""
  "FISHEYE_BENCHMARK_CXX_FLAGS=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}: ${_fisheye_flags}\"")

if (BUILD_TESTING)
  # Tiny sizes, 3 moves, a small memory volume. The program exits non-zero when any run fails
  # (VTK error, empty or wrong output, missing table rows) and prints "RESULT: OK" last.
  add_test(NAME FisheyeBenchmarkSmoke COMMAND fisheye-benchmark --smoke)
  set_tests_properties(FisheyeBenchmarkSmoke PROPERTIES
    LABELS "FisheyeLens;Benchmark"
    TIMEOUT 300
    FAIL_REGULAR_EXPRESSION "RESULT: FAILED;ERROR: In;FAILED: ")
endif ()

# fisheye_view_benchmark.py: a lens move as the user sees it (pvpython, Render View and
# Orthographic Slice View; see README.md). Run by hand for timings; ctest only checks that it
# runs and prints its tables (tiny sizes; needs an X display, as the rendering tests do).
if (BUILD_TESTING AND TARGET ParaView::pvpython AND TARGET FisheyeLens)
  add_test(NAME FisheyeViewBenchmarkSmoke
    COMMAND "$<TARGET_FILE:ParaView::pvpython>" --dr
      "${CMAKE_CURRENT_SOURCE_DIR}/fisheye_view_benchmark.py"
      --plugin "$<TARGET_FILE:FisheyeLens>" --smoke)
  set_tests_properties(FisheyeViewBenchmarkSmoke PROPERTIES
    LABELS "FisheyeLens;Benchmark;Rendering"
    TIMEOUT 300
    PASS_REGULAR_EXPRESSION "RESULT: OK"
    FAIL_REGULAR_EXPRESSION "RESULT: FAILED;FAILED: ;Traceback")
endif ()
