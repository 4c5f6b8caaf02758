cmake_minimum_required(VERSION 3.16)
# C as well as C++: ParaView's bundled FindHDF5 and FindMPI try C compiles.
project(FisheyeLens VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# Debian trixie's ParaView 5.13 export files name its Python modules by names the package
# renamed: see cmake/FisheyeParaViewPythonTargets.cmake (does nothing elsewhere).
include(cmake/FisheyeParaViewPythonTargets.cmake)
fisheye_fix_paraview_python_targets()
find_package(ParaView 5.11 REQUIRED)
# The plugin's Qt code is built by paraview_add_plugin() with the Qt ParaView was built with:
# ParaView 5.12 and later export its major version (PARAVIEW_QT_MAJOR_VERSION), 5.11 is Qt 5 only.
if (DEFINED PARAVIEW_QT_MAJOR_VERSION)
  set(FISHEYE_QT_MAJOR_VERSION "${PARAVIEW_QT_MAJOR_VERSION}")
else ()
  set(FISHEYE_QT_MAJOR_VERSION 5)
endif ()
message(STATUS "FisheyeLens: ParaView ${ParaView_VERSION} (${ParaView_DIR}), Qt ${FISHEYE_QT_MAJOR_VERSION}")

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

option(BUILD_SHARED_LIBS "Build shared libraries (a ParaView plugin must be shared)" ON)
option(BUILD_TESTING "Build the FisheyeLens tests" OFF)
if (BUILD_TESTING)
  include(CTest)
endif ()

# The descriptor lives at the top level; Plugin/paraview.plugin is a symlink to it, so that
# paraview_plugin_build() adds Plugin/ (not this folder again) as the plugin's directory.
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS plugins
  ENABLE_BY_DEFAULT ON)

paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS ${plugins})

# The CT-like phantom generator (sample data for the main job and the tests).
add_subdirectory(Testing/Phantom)
add_subdirectory(Testing/Benchmarks)

if (BUILD_TESTING)
  add_subdirectory(Filters/Testing)
  add_subdirectory(Plugin/Testing)
  add_subdirectory(Widgets/Testing)
endif ()
