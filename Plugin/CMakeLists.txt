# The RAP plugin (paraview_plugin_build adds this folder; see SubBuild.cmake).
# Its modules are built from the same sources as the main build's.
paraview_add_plugin(RAP
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES RAP::Filters RAP::Rendering RAP::ParaView
  MODULE_FILES
    "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
    "${PROJECT_SOURCE_DIR}/Rendering/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Module/vtk.module"
  SERVER_MANAGER_XML
    RAPFilters.xml
    RAPRepresentation.xml
  XML_DOCUMENTATION OFF)
