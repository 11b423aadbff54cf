# cmake -DRAP_BUILD_DIR=... -DWORK_DIR=... -P run.cmake
# Installs the build into a scratch prefix, then configures, builds and runs
# Testing/Consumer against it.
include("${CMAKE_CURRENT_LIST_DIR}/../InstallPrefix.cmake")
# A sanitized vtkRAP needs a sanitized consumer (the runtime must come first).
set(flags "")
if (RAP_SANITIZE)
  set(flags "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined"
    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${CMAKE_CURRENT_LIST_DIR}" -B "${WORK_DIR}/build"
    "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_BUILD_TYPE=Release
    "-DPython3_EXECUTABLE=${Python3_EXECUTABLE}" ${flags}
  RESULT_VARIABLE result)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "find_package(vtkRAP) from the installed prefix failed")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK_DIR}/build" RESULT_VARIABLE result)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "building against the installed vtkRAP failed")
endif ()
execute_process(COMMAND "${WORK_DIR}/build/consumer" RESULT_VARIABLE result)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "the consumer program failed")
endif ()
