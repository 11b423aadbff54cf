# RAP::Rendering. Module/RemoteModule.cmake includes this file with
# rap_list_sources_only set, to reuse the lists in the one-module remote build.
set(rap_rendering_classes
  vtkFlowAdjust
  vtkRAPIllusion
  vtkRAPMapper
  vtkRAPPatternSource)
set(rap_rendering_nowrap_classes
  rapFlowAdjust
  rapMessageObserver
  rapOffscreenWindow
  rapPatterns)

# Image-space cores use OpenCV; their header stays private (not installed), so
# the package's users need no OpenCV.
set(rap_rendering_private_classes
  rapImageEnhancements)

if (rap_list_sources_only)
  return ()
endif ()

vtk_module_find_package(PRIVATE PACKAGE OpenCV VERSION 4 COMPONENTS core imgproc)
vtk_module_add_module(RAP::Rendering
  CLASSES ${rap_rendering_classes}
  NOWRAP_CLASSES ${rap_rendering_nowrap_classes}
  PRIVATE_CLASSES ${rap_rendering_private_classes})
vtk_module_link(RAP::Rendering PRIVATE opencv_core opencv_imgproc)
# rapOffscreenWindow connects to the X display itself (see its header).
find_package(X11)
if (X11_FOUND)
  vtk_module_link(RAP::Rendering PRIVATE X11::X11)
endif ()
