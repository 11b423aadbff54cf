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
  rapCrestLines
  rapCurveSnap
  rapFieldConnection
  rapFieldPropagation
  rapFlowRegions
  rapHugePages
  rapIntrinsicTriangulation
  rapLinearSolver
  rapMeshRepair
  rapMultilevelSolver
  rapOrientation
  rapOrientedTiling
  rapParallelFor
  rapPolyData
  rapPrincipalCurvatures
  rapStreamline
  rapStripeParameterization
  rapSurfaceMesh
  rapTileFrame)
# Header-only helpers of the cores.
set(rap_filters_private_headers
  rapMath.h
  rapUnionFind.h)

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
vtk_module_link(RAP::Filters PUBLIC "$<BUILD_INTERFACE:Eigen3::Eigen>" PRIVATE Threads::Threads)
# Only what carries an export macro leaves the library, as on Windows: a
# missing VTKRAPFILTERS_EXPORT fails the link here too.
vtk_module_set_properties(RAP::Filters CXX_VISIBILITY_PRESET hidden)
