# RAP::Rendering. Module/RemoteModule.cmake includes this file with
# rap_list_sources_only set, to reuse the lists in the one-module remote build.
set(rap_rendering_classes
  vtkFlowAdjust
  vtkImageBackgroundFlow
  vtkImageDepthUnsharpMask
  vtkImageEnhancementAlgorithm
  vtkImageFieldAlgorithm
  vtkImageGoochTone
  vtkImageLIC
  vtkImageRAPLICBlend
  vtkImageRAPTexture
  vtkRAPIllusion
  vtkRAPMapper
  vtkRAPPatternSource
  vtkRAPStreetArt)
set(rap_rendering_nowrap_classes
  rapFlowAdjust
  rapItemBuffer
  rapMessageObserver
  rapOffscreenWindow
  rapOpposition
  rapPatterns
  rapViewSelection
  rapScaledPNG)

# Image-space cores use OpenCV; their headers stay private (not installed), so
# the package's users need no OpenCV: the enhancements, the brick tiling, the
# planar-field sampling, the vtkImageData <-> cv::Mat conversions of the
# vtkImage* filters, and the street-art geometry (homographies: calib3d).
set(rap_rendering_private_classes
  rapBrickTexture
  rapImageData
  rapImageEnhancements
  rapPlanarField
  rapStreetArt)

if (rap_list_sources_only)
  return ()
endif ()

vtk_module_find_package(PRIVATE PACKAGE OpenCV VERSION 4 COMPONENTS core imgproc calib3d)
# rapScaledPNG writes the pHYs chunk (print scale), which vtkPNGWriter cannot.
vtk_module_find_package(PRIVATE PACKAGE PNG)
vtk_module_add_module(RAP::Rendering
  CLASSES ${rap_rendering_classes}
  NOWRAP_CLASSES ${rap_rendering_nowrap_classes}
  PRIVATE_CLASSES ${rap_rendering_private_classes})
vtk_module_link(RAP::Rendering PRIVATE opencv_core opencv_imgproc opencv_calib3d PNG::PNG)
# rapOffscreenWindow connects to the X display itself (see its header).
find_package(X11)
if (X11_FOUND)
  vtk_module_link(RAP::Rendering PRIVATE X11::X11)
endif ()
