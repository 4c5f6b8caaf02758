# The FisheyeLens ParaView plugin: server-manager XML, the modules it ships (Remoting/: which
# renderer of a view the lens widget lives in), the lens' Properties panel widget (with the lens
# widget in the render view) and the one-click "Fisheye Lens" action.
paraview_plugin_add_property_widget(
  KIND GROUP_WIDGET
  TYPE "InteractiveFisheyeLens"
  CLASS_NAME pqFisheyeLensPropertyWidget
  INTERFACES _fisheye_widget_interfaces
  SOURCES _fisheye_widget_sources)

paraview_plugin_add_action_group(
  CLASS_NAME pqFisheyeLensToolBarActions
  GROUP_NAME "ToolBar/Fisheye Lens"
  INTERFACES _fisheye_toolbar_interfaces
  SOURCES _fisheye_toolbar_sources)

paraview_plugin_add_action_group(
  CLASS_NAME pqFisheyeLensMenuActions
  GROUP_NAME "MenuBar/Filters"
  INTERFACES _fisheye_menu_interfaces
  SOURCES _fisheye_menu_sources)

paraview_add_plugin(FisheyeLens
  VERSION "${PROJECT_VERSION}"
  MODULES FisheyeLens::Filters FisheyeLens::Widgets FisheyeLens::Remoting
  MODULE_FILES
    "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
    "${PROJECT_SOURCE_DIR}/Widgets/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Remoting/vtk.module"
  MODULE_ARGS TEST_DIRECTORY_NAME NONE
  SERVER_MANAGER_XML FisheyeLens.xml
  UI_INTERFACES
    ${_fisheye_widget_interfaces}
    ${_fisheye_toolbar_interfaces}
    ${_fisheye_menu_interfaces}
  UI_FILES pqFisheyeLensPropertyWidget.ui
  SOURCES
    pqFisheyeLensActions.cxx
    pqFisheyeLensMenuActions.h
    pqFisheyeLensToolBarActions.h
    pqFisheyeLensPropertyWidget.cxx
    pqFisheyeLensPropertyWidget.h
    pqFisheyeLensReaction.cxx
    pqFisheyeLensReaction.h
    pqFisheyeLensReadout.cxx
    pqFisheyeLensReadout.h
    ${_fisheye_widget_sources}
    ${_fisheye_toolbar_sources}
    ${_fisheye_menu_sources})

target_include_directories(FisheyeLens PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(FisheyeLens
  PRIVATE
    ParaView::pqApplicationComponents
    ParaView::RemotingViews)
target_compile_definitions(FisheyeLens PRIVATE QT_NO_KEYWORDS)
