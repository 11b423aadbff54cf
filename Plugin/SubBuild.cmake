# The ParaView plugin's build: the top-level CMakeLists includes this file
# (and stops) when configured with RAP_PARAVIEW_SUBBUILD, which the main
# build does for its external project rap-paraview-plugin
# (ParaViewPlugin.cmake). The source root stays the repository's, so that
# VTK's module build places Filters/ and Rendering/ under this build tree.
# Debian 12's python3-paraview conflicts with python3-vtk9 (both own
# /usr/lib/python3/dist-packages/vtkmodules), which the main build needs, so
# Module/deps.sh unpacks python3-paraview into a prefix of its own
# (/opt/vtkrap-pvpython) instead of installing it. paraview-dev's CMake files
# still ask for ParaView's Python modules and /usr/bin/pvpython (python3-paraview's
# files) and stop when they are missing. The plugin wraps nothing for Python
# and runs none of ParaView's programs, so empty stand-ins for those imported
# targets let find_package(ParaView) go on (the generated targets
# files return early when every target they define exists).
if (NOT EXISTS "/usr/lib/python3/dist-packages/vtkmodules/vtkCommonCore.so")
  foreach (rap_targets_file IN ITEMS
      vtk/VTKPython-targets.cmake ParaViewPython-targets.cmake ParaViewTools-targets.cmake)
    set(rap_targets_file "${ParaView_DIR}/${rap_targets_file}")
    if (NOT EXISTS "${rap_targets_file}")
      continue ()
    endif ()
    file(STRINGS "${rap_targets_file}" rap_line REGEX "^foreach\\(_cmake_expected_target IN ITEMS ")
    string(REGEX REPLACE "^foreach\\(_cmake_expected_target IN ITEMS (.*)\\)$" "\\1"
      rap_python_targets "${rap_line}")
    separate_arguments(rap_python_targets)
    foreach (rap_target IN LISTS rap_python_targets)
      if (NOT TARGET "${rap_target}")
        add_library("${rap_target}" INTERFACE IMPORTED GLOBAL)
      endif ()
    endforeach ()
  endforeach ()
endif ()
# ParaView's VTK::Python names Python3::Module, which only its Python
# components would have found.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
# Only what the plugin links: the GUI modules would ask for Qt development files.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews)

# The wrap hierarchy files of ParaView's modules (which the client-server
# wrapping of our modules reads) are python3-paraview's files too: take them
# from the private prefix where they are not in /usr.
set(RAP_PARAVIEW_PYTHON_PREFIX "/opt/vtkrap-pvpython" CACHE PATH
  "Where Module/deps.sh unpacked python3-paraview")
get_property(rap_imported_targets DIRECTORY PROPERTY IMPORTED_TARGETS)
foreach (rap_target IN LISTS rap_imported_targets)
  get_property(rap_hierarchy TARGET "${rap_target}" PROPERTY INTERFACE_vtk_module_hierarchy)
  if (rap_hierarchy AND NOT EXISTS "${rap_hierarchy}")
    set(rap_private_hierarchy "${RAP_PARAVIEW_PYTHON_PREFIX}${rap_hierarchy}")
    if (NOT EXISTS "${rap_private_hierarchy}")
      message(FATAL_ERROR "${rap_target}: no wrap hierarchy file, neither ${rap_hierarchy} nor "
        "${rap_private_hierarchy}: run Module/deps.sh")
    endif ()
    set_property(TARGET "${rap_target}" PROPERTY INTERFACE_vtk_module_hierarchy
      "${rap_private_hierarchy}")
  endif ()
endforeach ()

# The plugin carries its modules (RAP::Filters, RAP::Rendering built against
# ParaView's VTK, and RAP::ParaView) as shared libraries in its own folder,
# found through $ORIGIN; they never meet the VTK 9.1 ones of the main build.
set(BUILD_SHARED_LIBS ON)
set(CMAKE_INSTALL_RPATH "")

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  rap_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS              ${rap_plugins}
  INSTALL_HEADERS      OFF
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS_FILE_NAME    "rap.plugins.xml")
