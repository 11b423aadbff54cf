# RAP::Filters. Module/RemoteModule.cmake includes this file with
# rap_list_sources_only set, to reuse the lists in the one-module remote build.
set(rap_filters_classes
  vtkCrestLines
  vtkPrincipalCurvatures
  vtkRAPFlowerSource
  vtkRAPOrient
  vtkTensorFieldPropagate)
# VTK-free algorithm cores (namespace rap) and VTK conversion helpers: not wrapped.
set(rap_filters_nowrap_classes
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
  rapSurfaceMesh)
# Header-only helpers of the cores (not installed).
set(rap_filters_private_headers
  rapUnionFind.h)

if (rap_list_sources_only)
  return ()
endif ()

vtk_module_find_package(PACKAGE Eigen3 VERSION 3.3 CONFIG_MODE)
# std::thread (the stripes solve u and v at once): pthread on older glibc.
vtk_module_find_package(PRIVATE PACKAGE Threads)
vtk_module_add_module(RAP::Filters
  CLASSES ${rap_filters_classes}
  NOWRAP_CLASSES ${rap_filters_nowrap_classes}
  PRIVATE_HEADERS ${rap_filters_private_headers})
vtk_module_link(RAP::Filters PUBLIC Eigen3::Eigen PRIVATE Threads::Threads)
