# The FisheyeLens ParaView plugin: server-manager XML and the modules it ships.
paraview_add_plugin(FisheyeLens
  VERSION "${PROJECT_VERSION}"
  MODULES FisheyeLens::Filters FisheyeLens::Widgets
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Filters/vtk.module" "${PROJECT_SOURCE_DIR}/Widgets/vtk.module"
  MODULE_ARGS TEST_DIRECTORY_NAME NONE
  SERVER_MANAGER_XML FisheyeLens.xml)
