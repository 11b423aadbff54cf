# Included by the main (VTK 9.1) build: builds the ParaView plugin as an
# external project of this same source tree (configured with
# RAP_PARAVIEW_SUBBUILD, see SubBuild.cmake) in ${PROJECT_BINARY_DIR}/paraview,
# against ParaView's own VTK. find_package(ParaView) is never called here:
# ParaView's VTK targets would clash with the VTK 9.1 ones of this project.
#
# Sets RAP_PARAVIEW_PLUGIN_FILE (the plugin library in the build tree),
# RAP_PVPYTHON and RAP_PVBATCH for the tests.
if (NOT ParaView_DIR)
  find_path(RAP_PARAVIEW_CONFIG_DIR NAMES paraview-config.cmake
    PATH_SUFFIXES
      "lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11"
      "lib/cmake/paraview-5.11"
    DOC "Folder of ParaView 5.11's paraview-config.cmake")
else ()
  set(RAP_PARAVIEW_CONFIG_DIR "${ParaView_DIR}")
endif ()
set(rap_paraview_found OFF)
if (RAP_PARAVIEW_CONFIG_DIR)
  set(rap_paraview_found ON)
endif ()
option(RAP_PARAVIEW_PLUGIN "Build the ParaView plugin (ON when ParaView 5.11 is found)"
  ${rap_paraview_found})
if (NOT RAP_PARAVIEW_PLUGIN)
  return ()
endif ()
if (NOT RAP_PARAVIEW_CONFIG_DIR)
  message(FATAL_ERROR "RAP_PARAVIEW_PLUGIN is on but ParaView 5.11 was not found: "
    "install paraview-dev (Module/deps.sh) or set ParaView_DIR")
endif ()
if (RAP_SANITIZE)
  # ParaView's executables are not instrumented; the plugin stays out of the
  # sanitizer build.
  return ()
endif ()

set(RAP_PARAVIEW_PYTHON_PREFIX "/opt/vtkrap-pvpython" CACHE PATH
  "Where Module/deps.sh unpacked python3-paraview (pvpython, ParaView's Python modules)")

include(ExternalProject)
set(rap_paraview_binary_dir "${PROJECT_BINARY_DIR}/paraview")
ExternalProject_Add(rap-paraview-plugin
  SOURCE_DIR "${PROJECT_SOURCE_DIR}"
  BINARY_DIR "${rap_paraview_binary_dir}"
  PREFIX "${PROJECT_BINARY_DIR}/paraview-stamp"
  CMAKE_ARGS
    -DRAP_PARAVIEW_SUBBUILD=ON
    "-DParaView_DIR=${RAP_PARAVIEW_CONFIG_DIR}"
    "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}"
    "-DCMAKE_INSTALL_PREFIX=${CMAKE_INSTALL_PREFIX}"
    "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}"
    "-DRAP_PARAVIEW_PYTHON_PREFIX=${RAP_PARAVIEW_PYTHON_PREFIX}"
  # Our sources change without the external project knowing: let its own
  # make decide what is out of date.
  BUILD_ALWAYS ON
  INSTALL_COMMAND "")

# cmake --install of the main build installs the plugin as well: its folder
# under lib/paraview-5.11/plugins (RAP.so and the module libraries it loads)
# and rap.plugins.xml; not the sub-build's development files (static
# client-server wrappers, CMake files).
install(CODE "foreach (rap_component IN ITEMS runtime paraview_plugins plugin Unspecified)
  execute_process(COMMAND \"${CMAKE_COMMAND}\" --install \"${rap_paraview_binary_dir}\"
    --prefix \"\${CMAKE_INSTALL_PREFIX}\" --component \${rap_component} RESULT_VARIABLE rap_rc)
  if (rap_rc)
    message(FATAL_ERROR \"installing the ParaView plugin (\${rap_component}) failed\")
  endif ()
endforeach ()")

set(RAP_PARAVIEW_PLUGIN_FILE
  "${rap_paraview_binary_dir}/${CMAKE_INSTALL_LIBDIR}/paraview-5.11/plugins/RAP/RAP.so")
find_program(RAP_PVPYTHON pvpython HINTS "${RAP_PARAVIEW_PYTHON_PREFIX}/usr/bin" NO_DEFAULT_PATH)
find_program(RAP_PVBATCH pvbatch)
find_program(RAP_MPIEXEC NAMES mpiexec mpirun)
