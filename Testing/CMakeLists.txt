# Tests: GoogleTest executables registered with CTest, a Python test of the
# vtkrap package, and a configure test of the remote-module build. Rendering
# tests need an X display: Testing/run.sh starts Xvfb for the whole run.
if (NOT TARGET RAP::Rendering)
  # Inside a VTK source tree (the remote module VTK::RAP) VTK adds this folder
  # as the module's tests; these tests belong to the standalone build.
  return ()
endif ()
find_package(GTest REQUIRED)
# The image-enhancement cores are tested directly (they use OpenCV).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)

add_library(rapTestSupport STATIC
  Support/rapTestMeshes.cxx
  Support/rapTestImages.cxx
  Support/rapRenderFixture.cxx
  Support/rapTestPolyData.cxx
  Support/rapTilingChecks.cxx
  Support/rapTestMessages.cxx
  Support/rapTestShapes.cxx
  Support/rapTestFields.cxx)
target_include_directories(rapTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Support")
# rapTestFields decodes bricks with rapBrickTexture (OpenCV types).
target_link_libraries(rapTestSupport PUBLIC
  RAP::Filters RAP::Rendering GTest::gtest VTK::IOImage VTK::RenderingCore opencv_core
  PRIVATE VTK::FiltersSources VTK::FiltersCore VTK::FiltersModeling
  VTK::CommonComputationalGeometry)

# rap_add_test(<name> [RENDERING] [LIBRARIES ...]): Cxx/<name>.cxx as one CTest test.
function (rap_add_test name)
  cmake_parse_arguments(arg "RENDERING" "" "LIBRARIES" ${ARGN})
  add_executable(${name} Cxx/${name}.cxx)
  target_link_libraries(${name} PRIVATE rapTestSupport GTest::gtest_main ${arg_LIBRARIES})
  add_test(NAME ${name} COMMAND ${name})
  if (arg_RENDERING)
    vtk_module_autoinit(TARGETS ${name} MODULES RAP::Rendering VTK::RenderingOpenGL2)
    set_tests_properties(${name} PROPERTIES LABELS "rendering")
  endif ()
endfunction ()

rap_add_test(TestSurfaceMesh)
rap_add_test(TestFieldPropagation)
rap_add_test(TestIntrinsicTriangulation)
rap_add_test(TestMeshRepair)
rap_add_test(TestUserMeshes)
rap_add_test(TestTensorFieldPropagate LIBRARIES VTK::FiltersGeneral VTK::CommonTransforms)
rap_add_test(TestPatterns)
rap_add_test(TestOrientation)
rap_add_test(TestFlowRegions)
rap_add_test(TestRAPOrient LIBRARIES VTK::FiltersCore)
rap_add_test(TestFlowerSource LIBRARIES VTK::FiltersCore)
rap_add_test(TestRAPMapper RENDERING LIBRARIES VTK::FiltersSources)
rap_add_test(TestOrientRendering RENDERING)
target_compile_definitions(TestOrientRendering PRIVATE RAP_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}")
rap_add_test(TestOppositionRendering RENDERING)
target_compile_definitions(TestOppositionRendering PRIVATE RAP_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}")
rap_add_test(TestRapIllusionProgram RENDERING LIBRARIES VTK::IOXML)
target_compile_definitions(TestRapIllusionProgram PRIVATE
  RAP_ILLUSION_EXE="$<TARGET_FILE:rap-illusion>")
add_dependencies(TestRapIllusionProgram rap-illusion)
rap_add_test(TestFlowAdjust)
rap_add_test(TestItemBuffer)
rap_add_test(TestImageEnhancements LIBRARIES opencv_core opencv_imgproc)
# The public image filters (vtkImage*): planar-field textures and enhancements.
rap_add_test(TestImageRAPTexture)
rap_add_test(TestImageLIC LIBRARIES opencv_core)
rap_add_test(TestImageEnhancementFilters LIBRARIES opencv_core opencv_imgproc)
rap_add_test(TestPrincipalCurvatures)
rap_add_test(TestCrestLines LIBRARIES VTK::FiltersCore VTK::FiltersGeometry)

if (RAP_WRAP_PYTHON)
  add_test(NAME TestPythonPackage
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_vtkrap.py")
  set_tests_properties(TestPythonPackage PROPERTIES
    LABELS "rendering;python"
    ENVIRONMENT "PYTHONPATH=${RAP_PYTHON_BUILD_DIR}")
  # The example scripts run as tests so that they cannot rot.
  add_test(NAME ExampleFlowerScene
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/flower_scene.py"
      "${CMAKE_CURRENT_BINARY_DIR}/flower_scene.png")
  set_tests_properties(ExampleFlowerScene PROPERTIES
    LABELS "rendering;python;example"
    ENVIRONMENT "PYTHONPATH=${RAP_PYTHON_BUILD_DIR}")
  # The crest-line editing example runs (and checks itself) so it cannot rot.
  add_test(NAME ExampleEditCrestLines
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/edit_crest_lines.py"
      "${CMAKE_CURRENT_BINARY_DIR}/edited_crest_lines.vtp")
  set_tests_properties(ExampleEditCrestLines PROPERTIES
    LABELS "python;example"
    ENVIRONMENT "PYTHONPATH=${RAP_PYTHON_BUILD_DIR}")
  # The motion map example runs the chain filter by filter on the built-in
  # flower and says what the picture achieves: the test wants the shape cue.
  add_test(NAME ExampleMotionMap
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/motion_map.py"
      "${CMAKE_CURRENT_BINARY_DIR}/motion_map.png")
  set_tests_properties(ExampleMotionMap PROPERTIES
    LABELS "rendering;python;example"
    PASS_REGULAR_EXPRESSION "opposite flow across (8[0-9]|9[0-9]|100)% of visible salient curves"
    ENVIRONMENT "PYTHONPATH=${RAP_PYTHON_BUILD_DIR}")
  # The planar-field example (RAP, LIC and blend of a vortex street) checks
  # its own picture; the image filters' Python test checks defaults, geometry
  # and errors. Neither needs a display or numpy.
  add_test(NAME ExamplePlanarFlow
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/planar_flow.py"
      "${CMAKE_CURRENT_BINARY_DIR}/planar_flow.png")
  set_tests_properties(ExamplePlanarFlow PROPERTIES
    LABELS "python;example"
    ENVIRONMENT "PYTHONPATH=${RAP_PYTHON_BUILD_DIR}")
  add_test(NAME TestPythonImageFilters
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_image_filters.py")
  set_tests_properties(TestPythonImageFilters PROPERTIES
    LABELS "python"
    ENVIRONMENT "PYTHONPATH=${RAP_PYTHON_BUILD_DIR}")
  # vtkTensorFieldPropagate from Python and Examples/Python/propagate_curves.py
  # (no display needed, so the example cannot rot unnoticed).
  add_test(NAME TestPythonPropagate
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_propagate.py")
  set_tests_properties(TestPythonPropagate PROPERTIES
    LABELS "python"
    ENVIRONMENT "PYTHONPATH=${RAP_PYTHON_BUILD_DIR};RAP_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/Examples/Python")
endif ()

# The root vtk.module as VTK's own build would use it (Remote/vtkRAP).
add_test(NAME TestRemoteModuleConfigure
  COMMAND "${CMAKE_COMMAND}"
    "-DRAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/RemoteModule"
    "-DPython3_EXECUTABLE=${Python3_EXECUTABLE}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RemoteModule/run.cmake")

# The installed CMake package works for another project.
add_test(NAME TestInstalledPackage
  COMMAND "${CMAKE_COMMAND}"
    "-DRAP_BUILD_DIR=${PROJECT_BINARY_DIR}"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/Consumer"
    "-DPython3_EXECUTABLE=${Python3_EXECUTABLE}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Consumer/run.cmake")

# Benchmarks (not tests): programs that print timings as ratios against a
# baseline measured in the same run. See each file's header for its usage.
add_executable(bench-mapper Benchmarks/BenchMapper.cxx)
target_link_libraries(bench-mapper PRIVATE RAP::Rendering VTK::RenderingCore)
vtk_module_autoinit(TARGETS bench-mapper MODULES RAP::Rendering VTK::RenderingOpenGL2)
add_executable(bench-orient Benchmarks/BenchOrient.cxx)
target_link_libraries(bench-orient PRIVATE rapTestSupport opencv_core opencv_imgproc)
add_executable(bench-propagation Benchmarks/BenchPropagation.cxx)
target_link_libraries(bench-propagation PRIVATE rapTestSupport)
add_executable(bench-illusion Benchmarks/BenchIllusion.cxx)
target_link_libraries(bench-illusion PRIVATE rapTestSupport VTK::IOXML VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS bench-illusion MODULES RAP::Rendering VTK::RenderingOpenGL2)
add_executable(bench-image Benchmarks/BenchImage.cxx)
target_link_libraries(bench-image PRIVATE RAP::Rendering VTK::ImagingGeneral)
add_executable(bench-curvatures Benchmarks/BenchCurvatures.cxx)
target_link_libraries(bench-curvatures PRIVATE RAP::Filters VTK::FiltersGeneral)
