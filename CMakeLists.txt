# vtkRAP: repeated asymmetric patterns that make static pictures of surfaces
# appear to move. Two ways in:
#  - standalone (the usual one): find VTK, scan the module files kept in
#    Filters/ and Rendering/, build, wrap for Python, install a CMake package;
#  - as a remote module inside a VTK source tree: VTK scans the root vtk.module
#    and add_subdirectory()s this folder; Module/RemoteModule.cmake then adds
#    the same sources as one module, VTK::RAP.
cmake_minimum_required(VERSION 3.16)

# vtk_module_build() sets _vtk_build_module while it adds a module's folder.
if (_vtk_build_module STREQUAL "VTK::RAP")
  include("${CMAKE_CURRENT_SOURCE_DIR}/Module/RemoteModule.cmake")
  return ()
endif ()

project(vtkRAP VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Installed programs and Python modules find our libraries without LD_LIBRARY_PATH.
set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")

# The ParaView plugin's own build (Plugin/SubBuild.cmake): the same sources
# against ParaView's VTK, in build/paraview. The main build below starts it as
# an external project, so the two VTKs never meet in one CMake project.
if (RAP_PARAVIEW_SUBBUILD)
  include("${CMAKE_CURRENT_SOURCE_DIR}/Plugin/SubBuild.cmake")
  return ()
endif ()

# VTK's Python bindings belong to the system interpreter (Debian's python3-vtk9);
# another python3 first on PATH (pyenv, conda) would give modules it cannot load.
if (NOT DEFINED Python3_EXECUTABLE AND EXISTS "/usr/bin/python3")
  set(Python3_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH "Python used for the VTK wrapping")
endif ()

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(RAP_WRAP_PYTHON "Build the vtkrap Python package" ON)
option(BUILD_TESTING "Build the tests" ON)
# Testing/sanitize.sh: every target (libraries, program, tests) with
# AddressSanitizer and UndefinedBehaviorSanitizer; a UB report fails.
option(RAP_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if (RAP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif ()

set(rap_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
  FiltersCore FiltersGeneral FiltersSources FiltersModeling FiltersGeometry
  ImagingCore IOCore IOGeometry IOLegacy IOPLY IOXML IOImage
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingUI InteractionStyle)
if (RAP_WRAP_PYTHON)
  list(APPEND rap_vtk_components Python WrappingPythonCore)
endif ()
if (BUILD_TESTING)
  # The tests' meshes like users' data come from VTK's parametric sources.
  list(APPEND rap_vtk_components CommonComputationalGeometry)
endif ()
find_package(VTK 9.1 REQUIRED COMPONENTS ${rap_vtk_components})

if (BUILD_TESTING)
  include(CTest)
  enable_testing()
endif ()

vtk_module_find_modules(rap_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters"
  "${CMAKE_CURRENT_SOURCE_DIR}/Rendering")
vtk_module_scan(
  MODULE_FILES     ${rap_module_files}
  REQUEST_MODULES  RAP::Filters RAP::Rendering
  PROVIDES_MODULES rap_modules
  ENABLE_TESTS     OFF)

set(rap_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/vtkRAP")
vtk_module_build(
  MODULES              ${rap_modules}
  INSTALL_EXPORT       vtkRAP
  CMAKE_DESTINATION    "${rap_cmake_destination}"
  HEADERS_DESTINATION  "${CMAKE_INSTALL_INCLUDEDIR}/vtkRAP"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtkRAP/hierarchy"
  VERSION              "${PROJECT_VERSION}"
  SOVERSION            "0")

include(Module/Package.cmake)
if (RAP_WRAP_PYTHON)
  include(Module/Python.cmake)
endif ()

# The ParaView plugin (Plugin/), ON when ParaView's development files are found.
include(Plugin/ParaViewPlugin.cmake)

add_subdirectory(Examples)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
