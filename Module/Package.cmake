# The CMake package for C++ users: find_package(vtkRAP) gives the module
# targets RAP::Filters and RAP::Rendering (and finds VTK for them). Their
# installed headers are the VTK classes' only, which include no third-party
# header: users need neither Eigen nor OpenCV.
include(CMakePackageConfigHelpers)
# The VTK modules RAP::Filters and RAP::Rendering link (the DEPENDS and
# PRIVATE_DEPENDS of their vtk.module).
set(rap_package_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem
  FiltersCore FiltersModeling FiltersSources IOImage IOXML RenderingCore RenderingFreeType
  RenderingOpenGL2)
set(rap_config_dir "${CMAKE_BINARY_DIR}/${rap_cmake_destination}")
configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/vtkRAPConfig.cmake.in"
  "${rap_config_dir}/vtkRAPConfig.cmake"
  INSTALL_DESTINATION "${rap_cmake_destination}")
write_basic_package_version_file(
  "${rap_config_dir}/vtkRAPConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(
  FILES       "${rap_config_dir}/vtkRAPConfig.cmake"
              "${rap_config_dir}/vtkRAPConfigVersion.cmake"
  DESTINATION "${rap_cmake_destination}")
