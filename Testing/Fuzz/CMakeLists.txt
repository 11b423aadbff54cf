# The fuzz target of rap-illusion's input path (FuzzMeshFile.cxx), a project
# of its own because libFuzzer needs clang while vtkRAP builds with g++: it
# compiles the program's rapMeshFile, rapPLYFile and rapXMLFile with clang
# (-fsanitize=fuzzer,address,undefined) against an installed vtkRAP.
# Testing/Fuzz/run.cmake configures, builds and runs it (TestFuzzMeshFile).
cmake_minimum_required(VERSION 3.16)
project(vtkRAPFuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(vtkRAP REQUIRED)
find_package(VTK REQUIRED COMPONENTS IOGeometry IOLegacy IOPLY IOXML FiltersGeometry)
set(examples "${RAP_SOURCE_DIR}/Examples")
add_executable(fuzz-mesh-file FuzzMeshFile.cxx "${examples}/rapMeshFile.cxx"
  "${examples}/rapPLYFile.cxx"
  "${examples}/rapXMLFile.cxx")
# The program's file checks use two internal headers of the modules
# (rapMessageObserver.h, rapPolyData.h and what it includes, some of it
# Eigen), which the package does not install: they come from the sources,
# their functions from the installed libraries, which export them.
find_package(Eigen3 3.3 REQUIRED CONFIG)
# The cores' folders come from the modules' own lists.
set(rap_list_sources_only ON)
include("${RAP_SOURCE_DIR}/Filters/CMakeLists.txt")
include("${RAP_SOURCE_DIR}/Rendering/CMakeLists.txt")
unset(rap_list_sources_only)
target_include_directories(fuzz-mesh-file PRIVATE "${examples}" "${RAP_SOURCE_DIR}/Filters"
  "${RAP_SOURCE_DIR}/Rendering")
foreach (rap_dir IN LISTS rap_filters_core_dirs)
  target_include_directories(fuzz-mesh-file PRIVATE "${RAP_SOURCE_DIR}/Filters/${rap_dir}")
endforeach ()
foreach (rap_dir IN LISTS rap_rendering_core_dirs)
  target_include_directories(fuzz-mesh-file PRIVATE "${RAP_SOURCE_DIR}/Rendering/${rap_dir}")
endforeach ()
set(sanitizers -fsanitize=fuzzer,address,undefined)
# -fno-sanitize=vptr: the VTK objects come from libraries g++ built, whose
# type information clang's vptr check cannot match (false reports).
target_compile_options(fuzz-mesh-file PRIVATE ${sanitizers} -fno-sanitize=vptr
  -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g -O1)
target_link_options(fuzz-mesh-file PRIVATE ${sanitizers})
target_link_libraries(fuzz-mesh-file PRIVATE RAP::Filters RAP::Rendering Eigen3::Eigen
  VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::FiltersGeometry)
