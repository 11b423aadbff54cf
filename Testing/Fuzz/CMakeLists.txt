# The fuzz target of rap-illusion's input path (FuzzMeshFile.cxx), a project
# of its own because libFuzzer needs clang while vtkRAP builds with g++: it
# compiles the program's rapMeshFile and rapPLYFile with clang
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
  "${examples}/rapPLYFile.cxx")
target_include_directories(fuzz-mesh-file PRIVATE "${examples}")
set(sanitizers -fsanitize=fuzzer,address,undefined)
# -fno-sanitize=vptr: the VTK objects come from libraries g++ built, whose
# type information clang's vptr check cannot match (false reports).
target_compile_options(fuzz-mesh-file PRIVATE ${sanitizers} -fno-sanitize=vptr
  -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g -O1)
target_link_options(fuzz-mesh-file PRIVATE ${sanitizers})
target_link_libraries(fuzz-mesh-file PRIVATE RAP::Filters RAP::Rendering VTK::IOGeometry
  VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::FiltersGeometry)
