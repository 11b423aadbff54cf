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
  vtkRAPInteractiveView
  vtkRAPMapper
  vtkRAPPatternSource
  vtkRAPStreetArt)
# The cores (namespace rap): not wrapped and not installed (the installed API
# is the classes above), so the package's users need neither OpenCV nor
# Eigen. The tests and the program use them from the source tree; what they
# call is exported (VTKRAPRENDERING_EXPORT), since the module hides every
# other symbol. The image-space ones use OpenCV: the enhancements, the brick
# tiling, the planar-field sampling, the vtkImageData <-> cv::Mat conversions
# of the vtkImage* filters, and the street-art geometry (homographies: calib3d).
set(rap_rendering_private_classes
  # View/: view choice, flow adjustment, the opposition measure, item buffer
  View/rapFlowAdjust
  View/rapItemBuffer
  View/rapOpposition
  View/rapViewSelection
  # Image/: patterns, image enhancements, planar fields, PNG, street art
  Image/rapBrickTexture
  Image/rapImageData
  Image/rapImageEnhancements
  Image/rapPatterns
  Image/rapPlanarField
  Image/rapScaledPNG
  Image/rapStreetArt
  # Tiles/: what vtkRAPMapper draws, the tile-vertex build, the point normals
  Tiles/rapPointNormals
  Tiles/rapTileVertices
  # Window/: offscreen window, VTK message capture
  Window/rapMessageObserver
  Window/rapOffscreenWindow)

# The cores' folders, one per stage (see the README's "What is where").
set(rap_rendering_core_dirs View Image Tiles Window)

if (rap_list_sources_only)
  return ()
endif ()

vtk_module_find_package(PRIVATE PACKAGE OpenCV VERSION 4 COMPONENTS core imgproc calib3d)
# The view selection, the item buffer, the measure and the street-art
# geometry use Eigen (in private headers: the build tree's tests get it).
vtk_module_find_package(PRIVATE PACKAGE Eigen3 VERSION 3.3 CONFIG_MODE)
# rapScaledPNG writes the pHYs chunk (print scale), which vtkPNGWriter cannot.
vtk_module_find_package(PRIVATE PACKAGE PNG)
vtk_module_add_module(RAP::Rendering
  CLASSES ${rap_rendering_classes}
  PRIVATE_CLASSES ${rap_rendering_private_classes})
# The cores' headers by bare name (build tree only, as in Filters/).
foreach (rap_dir IN LISTS rap_rendering_core_dirs)
  vtk_module_include(RAP::Rendering PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${rap_dir}>")
endforeach ()
vtk_module_link(RAP::Rendering PUBLIC "$<BUILD_INTERFACE:Eigen3::Eigen>"
  PRIVATE opencv_core opencv_imgproc opencv_calib3d PNG::PNG)
# Only what carries an export macro leaves the library (see Filters/).
vtk_module_set_properties(RAP::Rendering CXX_VISIBILITY_PRESET hidden)
# rapOffscreenWindow connects to the X display itself (see its header).
find_package(X11)
if (X11_FOUND)
  vtk_module_link(RAP::Rendering PRIVATE X11::X11)
endif ()
