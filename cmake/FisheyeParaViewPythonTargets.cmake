# Debian trixie's ParaView 5.13.2 (packages 5.13.2+dfsg-2 and later) ships its Python extension
# modules under ABI-tagged names (/usr/lib/python3/dist-packages/vtkmodules/
# vtkCommonCore.cpython-313-x86_64-linux-gnu.so, paraview/modules/..., paraview/incubator/...),
# while the CMake export files made by ParaView's build still name them untagged (vtkCommonCore.so):
# dh_python3 renames the extensions after CMake exported them (debian/changelog of 5.13.2+dfsg-2:
# "drop --no-ext-rename option from dh_python3 override"). The files are
# <ParaView_DIR>/vtk/VTKPython-targets-debug.cmake, ParaViewPython-targets-debug.cmake and
# ParaViewPythonIncubator-targets-debug.cmake (180 modules); CMake's check of imported files then
# stops find_package(ParaView): 'The imported target "VTK::vtkCommonCorePython" references the
# file ".../vtkmodules/vtkCommonCore.so" but this file does not exist'.
#
# fisheye_fix_paraview_python_targets() works around it without touching system files: before
# find_package(ParaView) it defines those three export sets' targets from copies in the build
# tree whose locations name the files that exist (a missing X.so becomes the one existing
# X.cpython-*.so next to it); ParaView's own export files then find their targets defined and
# return early. Where every referenced file exists (bookworm's 5.11, an official ParaView build)
# it does nothing.
function (fisheye_fix_paraview_python_targets)
  if (ParaView_DIR)
    set(_pv_dir "${ParaView_DIR}")
  else ()
    # Debian's location (only one paraview-dev can be installed).
    file(GLOB _pv_dir "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-*")
    list(LENGTH _pv_dir _n)
    if (NOT _n EQUAL 1)
      return ()
    endif ()
  endif ()
  set(_fixed "${CMAKE_BINARY_DIR}/CMakeFiles/fisheye-paraview-python-targets")
  set(_sets vtk/VTKPython ParaViewPython ParaViewPythonIncubator)
  set(_broken FALSE)
  foreach (_set IN LISTS _sets)
    set(_main "${_pv_dir}/${_set}-targets.cmake")
    if (NOT EXISTS "${_main}")
      return ()
    endif ()
    get_filename_component(_main_dir "${_main}" DIRECTORY)
    get_filename_component(_base "${_set}" NAME)
    file(READ "${_main}" _text)
    # The prefix the export file computes: its directory, one level up per "PATH" step.
    string(REGEX MATCHALL "get_filename_component\\(_IMPORT_PREFIX \"\\\${_IMPORT_PREFIX}\" PATH\\)"
      _ups "${_text}")
    set(_prefix "${_main_dir}")
    foreach (_up IN LISTS _ups)
      get_filename_component(_prefix "${_prefix}" DIRECTORY)
    endforeach ()
    string(REPLACE "get_filename_component(_IMPORT_PREFIX \"\${CMAKE_CURRENT_LIST_FILE}\" PATH)"
      "set(_IMPORT_PREFIX \"${_main_dir}\") # FisheyeLens: the original file's directory"
      _text "${_text}")
    file(WRITE "${_fixed}/${_base}/${_base}-targets.cmake" "${_text}")
    file(GLOB _configs "${_main_dir}/${_base}-targets-*.cmake")
    foreach (_config IN LISTS _configs)
      file(READ "${_config}" _text)
      string(REGEX MATCHALL "\\\${_IMPORT_PREFIX}/[^\"]+\\.so\"" _refs "${_text}")
      list(REMOVE_DUPLICATES _refs)
      foreach (_ref IN LISTS _refs)
        string(REPLACE "\${_IMPORT_PREFIX}" "${_prefix}" _file "${_ref}")
        string(REGEX REPLACE "\\.so\"$" "" _stem "${_file}")
        if (NOT EXISTS "${_stem}.so")
          file(GLOB _tagged "${_stem}.cpython-*.so")
          list(LENGTH _tagged _n)
          if (_n EQUAL 1)
            get_filename_component(_tagged "${_tagged}" NAME)
            string(REGEX REPLACE "[^/]+\\.so\"$" "${_tagged}\"" _new "${_ref}")
            string(REPLACE "${_ref}" "${_new}" _text "${_text}")
            set(_broken TRUE)
          endif ()
        endif ()
      endforeach ()
      get_filename_component(_name "${_config}" NAME)
      file(WRITE "${_fixed}/${_base}/${_name}" "${_text}")
    endforeach ()
  endforeach ()
  if (NOT _broken)
    file(REMOVE_RECURSE "${_fixed}")
    return ()
  endif ()
  message(STATUS "FisheyeLens: ${_pv_dir} names Python modules by untagged names that its "
    "package renamed (Debian's dh_python3); using corrected copies of its Python export files")
  # In dependency order (ParaView's Python modules need VTK::vtkpythonmodules).
  foreach (_set IN LISTS _sets)
    get_filename_component(_base "${_set}" NAME)
    include("${_fixed}/${_base}/${_base}-targets.cmake")
  endforeach ()
  # find_package(ParaView) must load the package whose targets were just defined.
  set(ParaView_DIR "${_pv_dir}" CACHE PATH "The directory containing ParaViewConfig.cmake")
endfunction ()
