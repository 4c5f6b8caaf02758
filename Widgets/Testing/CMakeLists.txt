# C++ tests of FisheyeLens::Widgets (plain executables, one per file). The widget tests open a
# real render window: run them with a display (ctest runs the suite under xvfb-run).
set(fisheye_widget_tests
  TestFisheyeLensSizing
  TestFisheyeLensRepresentation
  TestFisheyeLensWidgetInteraction
  TestFisheyeLensWidgetKeys)

foreach (test IN LISTS fisheye_widget_tests)
  add_executable(${test} Cxx/${test}.cxx)
  target_link_libraries(${test} PRIVATE
    FisheyeLens::Widgets
    FisheyeLens::Filters
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::InteractionWidgets
    VTK::RenderingCore
    VTK::RenderingOpenGL2)
  target_include_directories(${test} PRIVATE
    "${CMAKE_CURRENT_SOURCE_DIR}/Cxx"
    "${PROJECT_SOURCE_DIR}/Filters/Testing/Cxx")
  vtk_module_autoinit(TARGETS ${test} MODULES VTK::RenderingOpenGL2)
  add_test(NAME Widgets.${test} COMMAND ${test})
  set_tests_properties(Widgets.${test} PROPERTIES LABELS "FisheyeLens;Widgets")
endforeach ()
