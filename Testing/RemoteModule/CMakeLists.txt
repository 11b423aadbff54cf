# Stands in for VTK's own build: scans Remote/vtkRAP/vtk.module (a link to the
# vtkRAP source root made by run.cmake) and builds it with vtk_module_build,
# as VTK does for remote modules.
cmake_minimum_required(VERSION 3.16)
project(vtkRAPRemoteModuleCheck C CXX)
include(GNUInstallDirs)
# The modules the root vtk.module depends on.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel
  CommonMath CommonSystem FiltersCore FiltersModeling FiltersSources IOImage IOXML RenderingCore
  RenderingFreeType RenderingOpenGL2)
vtk_module_scan(
  MODULE_FILES     "${CMAKE_CURRENT_SOURCE_DIR}/Remote/vtkRAP/vtk.module"
  REQUEST_MODULES  VTK::RAP
  PROVIDES_MODULES rap_modules)
if (NOT rap_modules STREQUAL "VTK::RAP")
  message(FATAL_ERROR "the root vtk.module does not provide VTK::RAP: ${rap_modules}")
endif ()
vtk_module_build(MODULES ${rap_modules} INSTALL_HEADERS OFF CMAKE_DESTINATION lib/cmake/check)
if (NOT TARGET VTK::RAP)
  message(FATAL_ERROR "no VTK::RAP target")
endif ()
message(STATUS "vtkRAP remote module: VTK::RAP configured")
