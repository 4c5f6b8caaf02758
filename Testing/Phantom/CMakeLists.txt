# Deterministic CT-like phantom: a small library (used by the C++ tests) and a command-line
# generator that writes MetaImage (used by the main job and the pvpython tests).
add_library(FisheyePhantom STATIC FisheyePhantom.cxx)
target_include_directories(FisheyePhantom PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(FisheyePhantom PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(fisheye-phantom fisheye-phantom.cxx)
target_link_libraries(fisheye-phantom PRIVATE FisheyePhantom)
