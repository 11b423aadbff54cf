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
  Support/rapTestFields.cxx
  Support/rapTestIllusion.cxx
  Support/rapTestChain.cxx
  Support/rapBenchTiming.cxx)
target_include_directories(rapTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Support")
# rapTestFields decodes bricks with rapBrickTexture (OpenCV types);
# rapTestIllusion's live window has a trackball-camera style.
target_link_libraries(rapTestSupport PUBLIC
  RAP::Filters RAP::Rendering GTest::gtest VTK::IOImage VTK::RenderingCore opencv_core
  VTK::InteractionStyle
  PRIVATE VTK::FiltersSources VTK::FiltersCore VTK::FiltersModeling
  VTK::CommonComputationalGeometry)

# rap_add_test(<name> [RENDERING] [LIBRARIES ...] [AUTOINIT ...]): Cxx/<name>.cxx as
# one CTest test; AUTOINIT: more VTK modules whose implementations it registers.
function (rap_add_test name)
  cmake_parse_arguments(arg "RENDERING" "" "LIBRARIES;AUTOINIT" ${ARGN})
  add_executable(${name} Cxx/${name}.cxx)
  target_link_libraries(${name} PRIVATE rapTestSupport GTest::gtest_main ${arg_LIBRARIES}
    ${arg_AUTOINIT})
  add_test(NAME ${name} COMMAND ${name})
  if (arg_RENDERING)
    vtk_module_autoinit(TARGETS ${name} MODULES RAP::Rendering VTK::RenderingOpenGL2
      ${arg_AUTOINIT})
    set_tests_properties(${name} PROPERTIES LABELS "rendering")
  endif ()
endfunction ()

rap_add_test(TestSurfaceMesh)
rap_add_test(TestInputChecks)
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
rap_add_test(TestRapIllusionView RENDERING LIBRARIES VTK::FiltersSources)
rap_add_test(TestRapIllusionCache RENDERING)
# The live window (vtkRAPInteractiveView): events sent to an on-screen interactor.
rap_add_test(TestRapInteractiveView RENDERING AUTOINIT VTK::RenderingUI VTK::InteractionStyle)
target_compile_definitions(TestRapInteractiveView PRIVATE RAP_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}")
# Its curve mode: a crest removed, a curve drawn, the picture decoded; the curves through the program.
rap_add_test(TestRapCurveDesign RENDERING LIBRARIES VTK::IOXML
  AUTOINIT VTK::RenderingUI VTK::InteractionStyle)
target_compile_definitions(TestRapCurveDesign PRIVATE RAP_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}")
rap_add_test(TestRapIllusionBadInput RENDERING LIBRARIES
  VTK::IOXML VTK::IOLegacy VTK::IOPLY VTK::IOGeometry VTK::FiltersCore)
# Planar fields (.vti, image .vtk) through the program's image filters.
rap_add_test(TestRapIllusionPlanar LIBRARIES VTK::IOXML VTK::IOLegacy VTK::IOImage)
# Street art: the geometry cores (OpenCV, Eigen), the rendering and the program.
rap_add_test(TestStreetArt RENDERING LIBRARIES opencv_core opencv_imgproc VTK::FiltersSources)
target_compile_definitions(TestStreetArt PRIVATE RAP_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}")
foreach (program_test IN ITEMS TestRapIllusionProgram TestRapIllusionBadInput TestRapIllusionPlanar
    TestStreetArt TestRapCurveDesign)
  target_compile_definitions(${program_test} PRIVATE
    RAP_ILLUSION_EXE="$<TARGET_FILE:rap-illusion>")
  add_dependencies(${program_test} rap-illusion)
endforeach ()
# rap-illusion --interactive driven through the X server (xdotool: Module/deps.sh).
find_program(RAP_XDOTOOL xdotool)
if (RAP_XDOTOOL)
  add_test(NAME TestInteractiveProgram
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/Program/interactive.sh" "$<TARGET_FILE:rap-illusion>"
      "${CMAKE_CURRENT_BINARY_DIR}/InteractiveProgram")
  # Alone: XTEST events go to whichever window is under the pointer.
  set_tests_properties(TestInteractiveProgram PROPERTIES LABELS "rendering" TIMEOUT 300 RUN_SERIAL ON)
else ()
  message(STATUS "xdotool not found: TestInteractiveProgram (rap-illusion --interactive) is not added")
endif ()
rap_add_test(TestFlowAdjust)
rap_add_test(TestRapArrays LIBRARIES VTK::RenderingCore)
rap_add_test(TestItemBuffer)
rap_add_test(TestImageEnhancements LIBRARIES opencv_core opencv_imgproc)
# The public image filters (vtkImage*): planar-field textures and enhancements.
rap_add_test(TestImageRAPTexture)
rap_add_test(TestImageLIC LIBRARIES opencv_core)
rap_add_test(TestImageEnhancementFilters LIBRARIES opencv_core opencv_imgproc)
rap_add_test(TestPrincipalCurvatures)
rap_add_test(TestCrestLines LIBRARIES VTK::FiltersCore VTK::FiltersGeometry)

if (RAP_WRAP_PYTHON)
  # Under RAP_SANITIZE, Debian's python3 is not instrumented: the sanitizer
  # runtimes must be loaded first for our extension modules to load. Mesa's
  # software driver is loaded with them so that it stays mapped at exit,
  # where LeakSanitizer looks at what it still holds.
  set(rap_python_env "PYTHONPATH=${RAP_PYTHON_BUILD_DIR}")
  if (RAP_SANITIZE)
    foreach (runtime IN ITEMS asan ubsan)
      execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=lib${runtime}.so
        OUTPUT_VARIABLE rap_${runtime} OUTPUT_STRIP_TRAILING_WHITESPACE)
    endforeach ()
    set(rap_preload "${rap_asan}:${rap_ubsan}")
    find_file(RAP_MESA_DRIVER swrast_dri.so PATHS /usr/lib/x86_64-linux-gnu/dri NO_DEFAULT_PATH)
    if (RAP_MESA_DRIVER)
      string(APPEND rap_preload ":${RAP_MESA_DRIVER}")
    endif ()
    list(APPEND rap_python_env "LD_PRELOAD=${rap_preload}")
  endif ()
  add_test(NAME TestPythonPackage
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_vtkrap.py")
  set_tests_properties(TestPythonPackage PROPERTIES
    LABELS "rendering;python"
    ENVIRONMENT "${rap_python_env}")
  # Bad input from Python: errors with the real reason, no crash.
  add_test(NAME TestPythonRobustness
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_robustness.py")
  set_tests_properties(TestPythonRobustness PROPERTIES
    LABELS "rendering;python"
    ENVIRONMENT "${rap_python_env}")
  # The example scripts run as tests so that they cannot rot.
  add_test(NAME ExampleFlowerScene
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/flower_scene.py"
      "${CMAKE_CURRENT_BINARY_DIR}/flower_scene.png")
  set_tests_properties(ExampleFlowerScene PROPERTIES
    LABELS "rendering;python;example"
    ENVIRONMENT "${rap_python_env}")
  # The live window example, scripted (an orbit and keys sent to its
  # interactor; it checks what they did).
  add_test(NAME ExampleInteractiveView
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/interactive_view.py"
      --script -o "${CMAKE_CURRENT_BINARY_DIR}/interactive_view.png")
  set_tests_properties(ExampleInteractiveView PROPERTIES
    LABELS "rendering;python;example"
    ENVIRONMENT "${rap_python_env}")
  # The crest-line editing example runs (and checks itself) so it cannot rot.
  add_test(NAME ExampleEditCrestLines
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/edit_crest_lines.py"
      "${CMAKE_CURRENT_BINARY_DIR}/edited_crest_lines.vtp")
  set_tests_properties(ExampleEditCrestLines PROPERTIES
    LABELS "python;example"
    ENVIRONMENT "${rap_python_env}")
  # The motion map example runs the chain filter by filter on the built-in
  # flower and says what the picture achieves: the test wants the shape cue.
  add_test(NAME ExampleMotionMap
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/motion_map.py"
      "${CMAKE_CURRENT_BINARY_DIR}/motion_map.png")
  set_tests_properties(ExampleMotionMap PROPERTIES
    LABELS "rendering;python;example"
    PASS_REGULAR_EXPRESSION "opposite flow across (8[0-9]|9[0-9]|100)% of visible salient curves"
    ENVIRONMENT "${rap_python_env}")
  # The planar-field example (RAP, LIC and blend of a vortex street) checks
  # its own picture; the image filters' Python test checks defaults, geometry
  # and errors. Neither needs a display or numpy.
  add_test(NAME ExamplePlanarFlow
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/planar_flow.py"
      "${CMAKE_CURRENT_BINARY_DIR}/planar_flow.png")
  set_tests_properties(ExamplePlanarFlow PROPERTIES
    LABELS "python;example"
    ENVIRONMENT "${rap_python_env}")
  add_test(NAME TestPythonImageFilters
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_image_filters.py")
  set_tests_properties(TestPythonImageFilters PROPERTIES
    LABELS "python"
    ENVIRONMENT "${rap_python_env}")
  # vtkTensorFieldPropagate from Python and Examples/Python/propagate_curves.py
  # (no display needed, so the example cannot rot unnoticed).
  add_test(NAME TestPythonPropagate
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_propagate.py")
  set_tests_properties(TestPythonPropagate PROPERTIES
    LABELS "python"
    ENVIRONMENT "${rap_python_env};RAP_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/Examples/Python")
endif ()

# The ParaView plugin (Plugin/): pvpython and pvbatch (MPI) tests.
if (TARGET rap-paraview-plugin)
  include(ParaView/Tests.cmake)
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
    "-DRAP_SANITIZE=${RAP_SANITIZE}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/Consumer/run.cmake")

# rap-illusion's input path under libFuzzer (Testing/Fuzz): clang builds the
# fuzz target against the installed package and runs it for RAP_FUZZ_SECONDS.
# Not in sanitizer builds: libFuzzer brings clang's own sanitizers.
find_program(RAP_CLANGXX NAMES clang++-14 clang++)
set(RAP_FUZZ_SECONDS 60 CACHE STRING "Seconds TestFuzzMeshFile fuzzes for")
if (RAP_CLANGXX AND RAP_WRAP_PYTHON AND NOT RAP_SANITIZE)
  add_test(NAME TestFuzzMeshFile
    COMMAND "${CMAKE_COMMAND}"
      "-DRAP_BUILD_DIR=${PROJECT_BINARY_DIR}"
      "-DRAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/Fuzz"
      "-DCLANGXX=${RAP_CLANGXX}"
      "-DPython3_EXECUTABLE=${Python3_EXECUTABLE}"
      "-DSECONDS=${RAP_FUZZ_SECONDS}"
      "-DSUPPRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/run.cmake")
  set_tests_properties(TestFuzzMeshFile PROPERTIES LABELS "fuzz" TIMEOUT 900)
endif ()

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
add_executable(bench-illusion-cache Benchmarks/BenchIllusionCache.cxx)
target_link_libraries(bench-illusion-cache PRIVATE rapTestSupport VTK::CommonSystem VTK::RenderingOpenGL2
  VTK::InteractionStyle)
vtk_module_autoinit(TARGETS bench-illusion-cache MODULES RAP::Rendering VTK::RenderingOpenGL2
  VTK::InteractionStyle)
add_executable(bench-image Benchmarks/BenchImage.cxx)
target_link_libraries(bench-image PRIVATE rapTestSupport RAP::Rendering VTK::ImagingGeneral)
add_executable(bench-curvatures Benchmarks/BenchCurvatures.cxx)
target_link_libraries(bench-curvatures PRIVATE rapTestSupport RAP::Filters VTK::FiltersGeneral)
