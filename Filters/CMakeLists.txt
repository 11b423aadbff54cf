# RAP::Filters. Module/RemoteModule.cmake includes this file with
# rap_list_sources_only set, to reuse the lists in the one-module remote build.
set(rap_filters_classes
  vtkCrestLines
  vtkPrincipalCurvatures
  vtkRAPArrays
  vtkRAPFlowerSource
  vtkRAPOrient
  vtkTensorFieldPropagate)
# VTK-free algorithm cores (namespace rap) and VTK conversion helpers: not
# wrapped and not installed (the installed API is the classes above). The
# tests, the program and RAP::Rendering use them from the source tree; what
# they call is exported (VTKRAPFILTERS_EXPORT), since the module hides every
# other symbol.
set(rap_filters_private_classes
  # Mesh/: the half-edge mesh, its repair, vtkPolyData conversion, curve snapping
  Mesh/rapCurveSnap
  Mesh/rapIntrinsicTriangulation
  Mesh/rapMeshRepair
  Mesh/rapPolyData
  Mesh/rapSurfaceMesh
  # Curves/: curvature and crest lines (vtkPrincipalCurvatures, vtkCrestLines)
  Curves/rapCrestLines
  Curves/rapPrincipalCurvatures
  # Field/: field propagation (vtkTensorFieldPropagate) and streamlines
  Field/rapFieldConnection
  Field/rapFieldPropagation
  Field/rapStreamline
  # Tiling/: signs, motion regions, stripes, tiles (vtkRAPOrient)
  Tiling/rapFlowRegions
  Tiling/rapOrientArrays
  Tiling/rapOrientation
  Tiling/rapOrientedTiling
  Tiling/rapStripeParameterization
  Tiling/rapTileFrame
  # Numerics/: solvers, loops, memory, constants
  Numerics/rapHugePages
  Numerics/rapLinearSolver
  Numerics/rapMultilevelSolver
  Numerics/rapParallelFor)
# Header-only helpers of the cores.
set(rap_filters_private_headers
  Mesh/rapArrayRanges.h
  Numerics/rapMath.h
  Numerics/rapUnionFind.h)

# The cores' folders, one per stage (see the README's "What is where").
set(rap_filters_core_dirs Mesh Curves Field Tiling Numerics)

if (rap_list_sources_only)
  return ()
endif ()

# Eigen: only the cores' (private) headers use it, so the installed package
# needs none; in the build tree the tests that include them get it too.
vtk_module_find_package(PRIVATE PACKAGE Eigen3 VERSION 3.3 CONFIG_MODE)
# std::mutex (rap::FlowRegions' scratch pool): pthread on older glibc.
vtk_module_find_package(PRIVATE PACKAGE Threads)
vtk_module_add_module(RAP::Filters
  CLASSES ${rap_filters_classes}
  PRIVATE_CLASSES ${rap_filters_private_classes}
  PRIVATE_HEADERS ${rap_filters_private_headers})
# The cores' headers by bare name, for the module itself, RAP::Rendering and
# the tests (build tree only: they are not installed).
foreach (rap_dir IN LISTS rap_filters_core_dirs)
  vtk_module_include(RAP::Filters PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${rap_dir}>")
endforeach ()
vtk_module_link(RAP::Filters PUBLIC "$<BUILD_INTERFACE:Eigen3::Eigen>" PRIVATE Threads::Threads)
# Only what carries an export macro leaves the library, as on Windows: a
# missing VTKRAPFILTERS_EXPORT fails the link here too.
vtk_module_set_properties(RAP::Filters CXX_VISIBILITY_PRESET hidden)
