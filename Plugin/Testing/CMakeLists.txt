# Tests of the FisheyeLens plugin as users meet it: pvpython with the plugin loaded, a rendering
# baseline, and the server-manager XML. Added by the top-level CMakeLists when BUILD_TESTING is ON.
#
#   Plugin.Phantom.Small / Plugin.Phantom.Full   fixtures: write phantoms into the build tree
#   Plugin.Python.Defaults                        defaults, output geometry, LensEnabled 0, input kept
#   Plugin.Python.OrientationDefaults             a new SliceOrientation brings its lens defaults
#   Plugin.Python.PoreMagnification.Small|Full    pore area factor vs an independent numpy TPS
#   Plugin.Python.Profiles                        profiles, exact identity outside R, source arrays, probe
#   Plugin.Python.Rendering                       view vs Data/Baseline/TestFisheyeRendering.png
#   Plugin.Python.WidgetProxies                   lens widget proxies, Lens group, widget -> filter
#   Plugin.XMLDocumentation                       every property documented, pvpython names
#   Plugin.MainJob.Headless / Plugin.GUI.MainJobScene   the main job's scene, pvpython and GUI
#   Plugin.GUI.RealInput                          real X keys and drag in the main job's GUI
#   Plugin.GUI.ProfilesRealInput                  Profile / Magnification and the read-out, real X
#   pv.FisheyeLens*                               XML GUI tests of the interactive lens (below)
#
# The rendering and GUI tests need an X display: scripts/test.sh runs ctest under xvfb-run.

set(_fisheye_py "${CMAKE_CURRENT_SOURCE_DIR}/Python")
set(_fisheye_data "${CMAKE_CURRENT_BINARY_DIR}/Data")
set(_fisheye_temp "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
set(_fisheye_plugin "$<TARGET_FILE:FisheyeLens>")
set(_fisheye_pvpython "$<TARGET_FILE:ParaView::pvpython>")
set(_fisheye_small "${_fisheye_data}/phantom-small.mhd")
set(_fisheye_full "${_fisheye_data}/phantom-full.mhd")
file(MAKE_DIRECTORY "${_fisheye_data}" "${_fisheye_temp}")

# Fixtures: the phantoms, generated at test time by the project's own tool.
add_test(NAME Plugin.Phantom.Small
  COMMAND fisheye-phantom "${_fisheye_small}" --size 200 30 200 --spacing 10.5)
set_tests_properties(Plugin.Phantom.Small PROPERTIES
  FIXTURES_SETUP FisheyePhantomSmall LABELS "FisheyeLens;Plugin")
# Full size (800 x 75 x 800, the main job's data): about 3 s and 96 MB.
add_test(NAME Plugin.Phantom.Full
  COMMAND fisheye-phantom "${_fisheye_full}" --size 800 75 800 --spacing 10.5)
set_tests_properties(Plugin.Phantom.Full PROPERTIES
  FIXTURES_SETUP FisheyePhantomFull LABELS "FisheyeLens;Plugin")

function (fisheye_add_pvpython_test name fixture)
  add_test(NAME Plugin.Python.${name}
    COMMAND "${_fisheye_pvpython}" --dr ${ARGN})
  set_tests_properties(Plugin.Python.${name} PROPERTIES
    FIXTURES_REQUIRED ${fixture}
    LABELS "FisheyeLens;Plugin;Python"
    TIMEOUT 300
    # A test that prints FAIL must not pass whatever its exit status.
    FAIL_REGULAR_EXPRESSION "FAIL:|Traceback")
endfunction ()

fisheye_add_pvpython_test(Defaults FisheyePhantomSmall
  "${_fisheye_py}/TestFisheyeDefaults.py" "${_fisheye_plugin}" "${_fisheye_small}"
  "${_fisheye_temp}")

# A new SliceOrientation of an existing filter brings its lens defaults unless the script set
# them (vtkSMFisheyeSliceFilterProxy); keyword arguments and states keep their values.
fisheye_add_pvpython_test(OrientationDefaults FisheyePhantomSmall
  "${_fisheye_py}/TestFisheyeOrientationDefaults.py" "${_fisheye_plugin}" "${_fisheye_small}"
  "${_fisheye_temp}")

fisheye_add_pvpython_test(PoreMagnification.Small FisheyePhantomSmall
  "${_fisheye_py}/TestFisheyePoreMagnification.py" "${_fisheye_plugin}" "${_fisheye_small}")
fisheye_add_pvpython_test(PoreMagnification.Full FisheyePhantomFull
  "${_fisheye_py}/TestFisheyePoreMagnification.py" "${_fisheye_plugin}" "${_fisheye_full}")

# The lens widget's proxies, the Lens group, and a widget change reaching the filter.
fisheye_add_pvpython_test(Profiles FisheyePhantomSmall
  "${_fisheye_py}/TestFisheyeProfiles.py" "${_fisheye_plugin}" "${_fisheye_small}")
fisheye_add_pvpython_test(WidgetProxies FisheyePhantomSmall
  "${_fisheye_py}/TestFisheyeWidgetProxies.py" "${_fisheye_plugin}" "${_fisheye_small}")

# Rendering regression: a committed baseline made with Mesa llvmpipe under Xvfb. A missing or
# different baseline fails; the rendered image is then Temporary/TestFisheyeRendering.png.
fisheye_add_pvpython_test(Rendering FisheyePhantomSmall
  "${_fisheye_py}/TestFisheyeRendering.py" "${_fisheye_plugin}" "${_fisheye_small}"
  -V "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline/TestFisheyeRendering.png"
  -T "${_fisheye_temp}" --threshold 10)
set_property(TEST Plugin.Python.Rendering APPEND PROPERTY LABELS "Rendering")

# The XML: plain python3, no ParaView.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME Plugin.XMLDocumentation
  COMMAND "${Python3_EXECUTABLE}" "${_fisheye_py}/TestFisheyeXMLDocumentation.py"
    "${PROJECT_SOURCE_DIR}/Plugin/FisheyeLens.xml")
set_tests_properties(Plugin.XMLDocumentation PROPERTIES
  LABELS "FisheyeLens;Plugin" FAIL_REGULAR_EXPRESSION "FAIL:|Traceback")

# The main job's scene (scripts/fisheye_scene.py), on the small phantom: headless as
# run-fisheye.sh renders it without a display, and in the ParaView GUI with the plugin on
# PV_PLUGIN_PATH (the start-up script must run without a Python error and build the scene).
add_test(NAME Plugin.MainJob.Headless
  COMMAND "${_fisheye_pvpython}" --dr "${PROJECT_SOURCE_DIR}/scripts/fisheye_scene.py"
    --plugin "${_fisheye_plugin}" --data "${_fisheye_small}"
    --png "${_fisheye_temp}/MainJobHeadless.png" --size 600 500)
set_tests_properties(Plugin.MainJob.Headless PROPERTIES
  FIXTURES_REQUIRED FisheyePhantomSmall LABELS "FisheyeLens;Plugin;Rendering" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "MainJobHeadless\\.png" FAIL_REGULAR_EXPRESSION "Traceback|ERR\\|")

add_test(NAME Plugin.GUI.MainJobScene
  COMMAND "${CMAKE_COMMAND}" -E env
    "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:FisheyeLens>"
    "PYTHONPATH=${PROJECT_SOURCE_DIR}/scripts"
    "FISHEYE_PLUGIN=${_fisheye_plugin}" "FISHEYE_DATA=${_fisheye_small}"
    "$<TARGET_FILE:ParaView::paraview>" --dr
      "--script=${PROJECT_SOURCE_DIR}/scripts/fisheye_gui.py"
      "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/XML/NoEvents.xml" --exit)
set_tests_properties(Plugin.GUI.MainJobScene PROPERTIES
  FIXTURES_REQUIRED FisheyePhantomSmall LABELS "FisheyeLens;Plugin;GUI" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "fisheye_gui: scene ready: FisheyeSliceFilter output extent \\[0, 199, 14, 14, 0, 199\\], 40000 points"
  FAIL_REGULAR_EXPRESSION "Traceback|ERR\\|")

# The lens in the GUI driven by real X input (xdotool under the suite's Xvfb): the thesis keys
# reach the lens (not ParaView's + / - shortcuts), keys and a drag update the image without
# Apply, one undo step per key and per drag. On the main job's data (800 x 75 x 800).
add_test(NAME Plugin.GUI.RealInput
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/GUI/TestFisheyeRealInput.py"
    "$<TARGET_FILE:ParaView::paraview>" "$<TARGET_FILE_DIR:FisheyeLens>" "${_fisheye_full}"
    "${PROJECT_SOURCE_DIR}/scripts" "${_fisheye_temp}/RealInput")
set_tests_properties(Plugin.GUI.RealInput PROPERTIES
  FIXTURES_REQUIRED FisheyePhantomFull LABELS "FisheyeLens;Plugin;GUI" TIMEOUT 300
  # One X server for the suite: no other GUI test may take the pointer and keyboard meanwhile.
  RUN_SERIAL ON
  FAIL_REGULAR_EXPRESSION "FAIL:|Traceback")

# Lens profiles and the read-out under the cursor in the GUI, real X input: the Profile combo box,
# Ctrl + / Ctrl - on Magnification (live, one undo step each), the read-out equal to a fresh
# filter's probe under the cursor, "—" off the slice. Needs python3-pyqt5 (bookworm) or python3-pyqt6 (trixie) to read the panel.
add_test(NAME Plugin.GUI.ProfilesRealInput
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/GUI/TestFisheyeProfilesRealInput.py"
    "$<TARGET_FILE:ParaView::paraview>" "$<TARGET_FILE_DIR:FisheyeLens>" "${_fisheye_small}"
    "${PROJECT_SOURCE_DIR}/scripts" "${_fisheye_temp}/ProfilesRealInput")
set_tests_properties(Plugin.GUI.ProfilesRealInput PROPERTIES
  FIXTURES_REQUIRED FisheyePhantomSmall LABELS "FisheyeLens;Plugin;GUI" TIMEOUT 300
  RUN_SERIAL ON
  FAIL_REGULAR_EXPRESSION "FAIL:|Traceback")

# ParaView XML GUI tests (pv.<Script>): the plugin loaded by the client, the phantom from the
# test data directory ($PARAVIEW_DATA_ROOT), the view compared at the end with the committed
# baseline Data/Baseline/<Script>.png (made with Mesa llvmpipe under Xvfb; a missing or different
# baseline fails, the rendered image is then Testing/Temporary/<Script>.png).
#
#   pv.FisheyeLensRenderView       toolbar button, drag onto the showcase pore, + / - / Ctrl +
#                                  keys, panel values, Apply, Render View baseline
#   pv.FisheyeLensStateRoundTrip   the same from the Filters menu entry, then .pvsm save, Delete
#                                  All, load: panel values and view (lens widget) restored
#   pv.FisheyeLensPanel            Re-centre on slice and typed radii move the widget
#   pv.FisheyeLensOrthographicSliceView
#                                  the same as FisheyeLensRenderView in the top pane of an
#                                  Orthographic Slice View (a drag in the 3D pane is left alone)
#   pv.FisheyeLensTrace            a key and a drag with Tools > Start Trace on: the trace's text
#                                  sets Center, Radius and InnerRadius to the widget's values
set(_fisheye_gui_tests
  FisheyeLensRenderView
  FisheyeLensOrthographicSliceView
  FisheyeLensTrace
  FisheyeLensStateRoundTrip
  FisheyeLensPanel)
# The scripts are written for ParaView 5.11 (edit those). Where a later ParaView shows other text
# than the script checks, the test plays a copy in the build tree with that ParaView's text:
# - pv.FisheyeLensTrace checks the whole trace; its first lines name ParaView's version, and 5.12
#   replaced 5.11's closing comment (paraview/smtrace.py: _get_standard_postamble_comment()).
# - pv.FisheyeLensOrthographicSliceView: 5.13's top pane maps the same pixels to world points
#   less than a pixel away (already where the lens follows the cursor, before the drag), so the
#   drag's centre differs in its digits; the view's picture is the same (5.11 baseline, error 0).
#   The values are those of 5.13 with its SVG icons shown (qt6-svg-plugins, scripts/setup-deps.sh):
#   without them the text toolbars are taller, the pane shorter, and Z came out 958.74 (-2.67,
#   a quarter of a voxel, under a pixel of that pane).
# (The texts hold "&#10;": their semicolons rule out CMake lists, hence one call per edit.)
function (fisheye_edit_gui_script test from to)
  set(_text "${_fisheye_${test}_text}")
  if (NOT DEFINED _fisheye_${test}_text)
    file(READ "${CMAKE_CURRENT_SOURCE_DIR}/XML/${test}.xml" _text)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "XML/${test}.xml")
  endif ()
  string(FIND "${_text}" "${from}" _at)
  if (_at EQUAL -1)
    message(FATAL_ERROR "XML/${test}.xml no longer contains: ${from}")
  endif ()
  string(REPLACE "${from}" "${to}" _text "${_text}")
  set(_fisheye_${test}_text "${_text}" PARENT_SCOPE)
endfunction ()
if (ParaView_VERSION VERSION_GREATER_EQUAL 5.12)
  fisheye_edit_gui_script(FisheyeLensTrace
    "paraview version 5.11.0&#10;" "paraview version ${ParaView_VERSION}&#10;")
  fisheye_edit_gui_script(FisheyeLensTrace
    "compatibility.minor = 11&#10;" "compatibility.minor = ${ParaView_VERSION_MINOR}&#10;")
  fisheye_edit_gui_script(FisheyeLensTrace
    [=[&#10;&#10;#--------------------------------------------&#10;# uncomment the following to render all views&#10;# RenderAllViews()&#10;# alternatively, if you want to write images, you can use SaveScreenshot(...)." />]=]
    [=[&#10;&#10;&#10;##--------------------------------------------&#10;## You may need to add some code at the end of this python script depending on your usage, eg:&#10;#&#10;## Render all views to see them appears&#10;# RenderAllViews()&#10;#&#10;## Interact with the view, usefull when running from pvpython&#10;# Interact()&#10;#&#10;## Save a screenshot of the active view&#10;# SaveScreenshot(&quot;path/to/screenshot.png&quot;)&#10;#&#10;## Save a screenshot of a layout (multiple splitted view)&#10;# SaveScreenshot(&quot;path/to/screenshot.png&quot;, GetLayout())&#10;#&#10;## Save all &quot;Extractors&quot; from the pipeline browser&#10;# SaveExtracts()&#10;#&#10;## Save a animation of the current active view&#10;# SaveAnimation()&#10;#&#10;## Please refer to the documentation of paraview.simple&#10;## https://www.paraview.org/paraview-docs/latest/python/paraview.simple.html&#10;##--------------------------------------------" />]=])
endif ()
if (ParaView_VERSION VERSION_GREATER_EQUAL 5.13)
  fisheye_edit_gui_script(FisheyeLensOrthographicSliceView
    [=[arguments="1211.038562345252"]=] [=[arguments="1202.4100108666803"]=])
  fisheye_edit_gui_script(FisheyeLensOrthographicSliceView
    [=[arguments="954.3881286527574"]=] [=[arguments="956.0739844614747"]=])
endif ()
set(_fisheye_gui_scripts)
foreach (_fisheye_gui_test IN LISTS _fisheye_gui_tests)
  set(${_fisheye_gui_test}_USES_DIRECT_DATA ON)
  if (DEFINED _fisheye_${_fisheye_gui_test}_text)
    set(_fisheye_script "${CMAKE_CURRENT_BINARY_DIR}/XML/${_fisheye_gui_test}.xml")
    file(WRITE "${_fisheye_script}" "${_fisheye_${_fisheye_gui_test}_text}")
  else ()
    set(_fisheye_script "${CMAKE_CURRENT_SOURCE_DIR}/XML/${_fisheye_gui_test}.xml")
  endif ()
  list(APPEND _fisheye_gui_scripts "${_fisheye_script}")
endforeach ()
paraview_add_client_tests(
  LOAD_PLUGIN FisheyeLens
  PLUGIN_PATH "$<TARGET_FILE_DIR:FisheyeLens>"
  BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline"
  DATA_DIRECTORY "${_fisheye_data}"
  TEST_SCRIPTS ${_fisheye_gui_scripts})
foreach (_fisheye_gui_test IN LISTS _fisheye_gui_tests)
  set_tests_properties(pv.${_fisheye_gui_test} PROPERTIES
    FIXTURES_REQUIRED FisheyePhantomSmall
    LABELS "FisheyeLens;Plugin;GUI;Rendering"
    TIMEOUT 300)
endforeach ()
# The state file is written into the test directory ($PARAVIEW_TEST_ROOT).
set_tests_properties(pv.FisheyeLensStateRoundTrip PROPERTIES
  RESOURCE_LOCK FisheyeLensState.pvsm)

set(_fisheye_mpi_environment
  "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

# The same GUI tests with the GUI connected to a pvserver (pvcs.<Script>; the plugin loaded on
# both sides, smTestDriver starting the server): the lens widget, the Lens panel and the live
# lens across the client-server connection, the view compared with the same baselines.
set(_fisheye_cs_tests FisheyeLensRenderView FisheyeLensPanel)
set(_fisheye_cs_scripts)
foreach (_fisheye_gui_test IN LISTS _fisheye_cs_tests)
  list(FIND _fisheye_gui_tests "${_fisheye_gui_test}" _at)
  list(GET _fisheye_gui_scripts ${_at} _fisheye_script)
  list(APPEND _fisheye_cs_scripts "${_fisheye_script}")
  set(_fisheye_script_${_fisheye_gui_test} "${_fisheye_script}")
endforeach ()
paraview_add_client_server_tests(
  LOAD_PLUGIN FisheyeLens
  PLUGIN_PATH "$<TARGET_FILE_DIR:FisheyeLens>"
  BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline"
  DATA_DIRECTORY "${_fisheye_data}"
  TEST_SCRIPTS ${_fisheye_cs_scripts})
# And with an MPI pvserver of 2 ranks (pvcs-mpi2.<Script>): the lens slice is split between them.
paraview_add_client_server_tests(
  PREFIX "pvcs-mpi2"
  NUMPROCS 2
  LOAD_PLUGIN FisheyeLens
  PLUGIN_PATH "$<TARGET_FILE_DIR:FisheyeLens>"
  BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline"
  DATA_DIRECTORY "${_fisheye_data}"
  TEST_SCRIPTS "${_fisheye_script_FisheyeLensRenderView}")
set_tests_properties(pvcs-mpi2.FisheyeLensRenderView PROPERTIES
  FIXTURES_REQUIRED FisheyePhantomSmall
  LABELS "FisheyeLens;Plugin;GUI;Rendering;ClientServer;Distributed"
  ENVIRONMENT "${_fisheye_mpi_environment};SMTESTDRIVER_MPI_NUMPROCS=2"
  TIMEOUT 300)
foreach (_fisheye_gui_test IN LISTS _fisheye_cs_tests)
  set_tests_properties(pvcs.${_fisheye_gui_test} PROPERTIES
    FIXTURES_REQUIRED FisheyePhantomSmall
    LABELS "FisheyeLens;Plugin;GUI;Rendering;ClientServer"
    # smTestDriver starts the server with mpiexec: Open MPI refuses root (CI, containers) and
    # more processes than cores unless told.
    ENVIRONMENT "${_fisheye_mpi_environment}"
    TIMEOUT 300)
endforeach ()

# Distributed: the lens on MPI ranks and through a pvserver gives the serial / builtin answer.
#   Plugin.MPI.Pieces               mpiexec -n 2 and -n 3 pvbatch: every orientation x output mode
#                                   x profile, lens across piece boundaries and inside one piece:
#                                   the serial bytes, pieces sharing at most their boundary plane;
#                                   the serial ProbeResult in every piece; the defaults and a
#                                   probe with mpiexec pvbatch and pvbatch --symmetric
#   Plugin.ClientServer.Python      pvpython connected to pvserver and to mpiexec -n 2 pvserver:
#                                   defaults, outputs (bytes), ProbeResult, widget proxies, the
#                                   server's output free of errors, a bad Radius reported once
find_package(MPI COMPONENTS C)
set(_fisheye_mpiexec "${MPIEXEC_EXECUTABLE}")
if (NOT _fisheye_mpiexec)
  set(_fisheye_mpiexec "mpiexec")
endif ()
set(_fisheye_distributed_environment
  "FISHEYE_PVBATCH=$<TARGET_FILE:ParaView::pvbatch>"
  "FISHEYE_PVSERVER=$<TARGET_FILE:ParaView::pvserver>"
  "FISHEYE_MPIEXEC=${_fisheye_mpiexec}")
add_test(NAME Plugin.MPI.Pieces
  COMMAND "${_fisheye_pvpython}" --dr "${_fisheye_py}/TestFisheyeParallelPieces.py"
    "${_fisheye_plugin}" "${_fisheye_temp}/MPIPieces" 2 3)
add_test(NAME Plugin.ClientServer.Python
  COMMAND "${_fisheye_pvpython}" --dr "${_fisheye_py}/TestFisheyeClientServer.py"
    "${_fisheye_plugin}" "${_fisheye_small}" "${_fisheye_temp}/ClientServer")
set_tests_properties(Plugin.MPI.Pieces Plugin.ClientServer.Python PROPERTIES
  LABELS "FisheyeLens;Plugin;Python;Distributed"
  ENVIRONMENT "${_fisheye_distributed_environment}"
  FAIL_REGULAR_EXPRESSION "FAIL:|Traceback"
  TIMEOUT 900)
set_tests_properties(Plugin.ClientServer.Python PROPERTIES FIXTURES_REQUIRED FisheyePhantomSmall)
