# vtkRAP as a remote module inside a VTK source tree (VTK/Remote/vtkRAP): VTK
# scans the root vtk.module and add_subdirectory()s the source root, whose
# CMakeLists.txt includes this file. The same sources as the standalone
# build's RAP::Filters and RAP::Rendering become one module, VTK::RAP.
set(rap_list_sources_only ON)
include("${CMAKE_CURRENT_LIST_DIR}/../Filters/CMakeLists.txt")
include("${CMAKE_CURRENT_LIST_DIR}/../Rendering/CMakeLists.txt")
unset(rap_list_sources_only)

set(rap_classes)
foreach (rap_class IN LISTS rap_filters_classes)
  list(APPEND rap_classes "Filters/${rap_class}")
endforeach ()
foreach (rap_class IN LISTS rap_rendering_classes)
  list(APPEND rap_classes "Rendering/${rap_class}")
endforeach ()
set(rap_private_classes)
foreach (rap_class IN LISTS rap_filters_private_classes)
  list(APPEND rap_private_classes "Filters/${rap_class}")
endforeach ()
foreach (rap_class IN LISTS rap_rendering_private_classes)
  list(APPEND rap_private_classes "Rendering/${rap_class}")
endforeach ()
set(rap_private_headers)
foreach (rap_header IN LISTS rap_filters_private_headers)
  list(APPEND rap_private_headers "Filters/${rap_header}")
endforeach ()

# The sources include the standalone modules' export headers; map them to VTK::RAP's.
set(rap_shim_dir "${CMAKE_CURRENT_BINARY_DIR}/rap-export-shims")
foreach (rap_part IN ITEMS Filters Rendering)
  string(TOUPPER "${rap_part}" rap_upper)
  file(WRITE "${rap_shim_dir}/vtkRAP${rap_part}Module.h"
    "#pragma once\n#include \"vtkRAPModule.h\"\n#define VTKRAP${rap_upper}_EXPORT VTKRAP_EXPORT\n")
endforeach ()

vtk_module_find_package(PRIVATE PACKAGE Eigen3 VERSION 3.3 CONFIG_MODE)
vtk_module_find_package(PRIVATE PACKAGE OpenCV VERSION 4 COMPONENTS core imgproc calib3d)
vtk_module_find_package(PRIVATE PACKAGE PNG)
vtk_module_find_package(PRIVATE PACKAGE Threads)
vtk_module_add_module(VTK::RAP
  CLASSES ${rap_classes}
  PRIVATE_CLASSES ${rap_private_classes}
  PRIVATE_HEADERS ${rap_private_headers}
  HEADERS "${rap_shim_dir}/vtkRAPFiltersModule.h" "${rap_shim_dir}/vtkRAPRenderingModule.h")
vtk_module_include(VTK::RAP PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Filters>"
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Rendering>"
  "$<BUILD_INTERFACE:${rap_shim_dir}>")
foreach (rap_dir IN LISTS rap_filters_core_dirs)
  vtk_module_include(VTK::RAP PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Filters/${rap_dir}>")
endforeach ()
foreach (rap_dir IN LISTS rap_rendering_core_dirs)
  vtk_module_include(VTK::RAP PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Rendering/${rap_dir}>")
endforeach ()
vtk_module_link(VTK::RAP PUBLIC "$<BUILD_INTERFACE:Eigen3::Eigen>"
  PRIVATE opencv_core opencv_imgproc opencv_calib3d PNG::PNG Threads::Threads)
vtk_module_set_properties(VTK::RAP CXX_VISIBILITY_PRESET hidden)
