# A separate project that uses an installed vtkRAP through find_package, as a
# C++ user would (run by the TestInstalledPackage test).
cmake_minimum_required(VERSION 3.16)
project(vtkRAPConsumer CXX)
find_package(vtkRAP REQUIRED)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE RAP::Filters RAP::Rendering)
vtk_module_autoinit(TARGETS consumer MODULES RAP::Rendering)
