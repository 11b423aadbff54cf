# A separate project that uses an installed vtkRAP through find_package, as a
# C++ user would (run by the TestInstalledPackage test).
cmake_minimum_required(VERSION 3.16)
project(vtkRAPConsumer CXX)
find_package(vtkRAP REQUIRED)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE RAP::Filters RAP::Rendering)
vtk_module_autoinit(TARGETS consumer MODULES RAP::Rendering)

# The installed API is the VTK classes and the modules' export headers: no
# core (rap*) header is installed, and each installed header compiles on its
# own with only the package (and the VTK it finds) on the include path.
get_target_property(rap_include_dirs RAP::Filters INTERFACE_INCLUDE_DIRECTORIES)
set(rap_header_sources)
foreach (rap_dir IN LISTS rap_include_dirs)
  file(GLOB rap_headers RELATIVE "${rap_dir}" "${rap_dir}/*.h")
  foreach (rap_header IN LISTS rap_headers)
    if (NOT rap_header MATCHES "^vtk")
      message(FATAL_ERROR "an internal header is installed: ${rap_dir}/${rap_header}")
    endif ()
    set(rap_source "${CMAKE_CURRENT_BINARY_DIR}/headers/${rap_header}.cxx")
    file(WRITE "${rap_source}" "#include \"${rap_header}\"\n")
    list(APPEND rap_header_sources "${rap_source}")
  endforeach ()
endforeach ()
list(LENGTH rap_header_sources rap_header_count)
if (rap_header_count LESS 20)
  message(FATAL_ERROR "only ${rap_header_count} headers installed in ${rap_include_dirs}")
endif ()
add_library(installed_headers OBJECT ${rap_header_sources})
target_link_libraries(installed_headers PRIVATE RAP::Filters RAP::Rendering)
add_dependencies(consumer installed_headers)
