# cmake -DRAP_SOURCE_DIR=... -DWORK_DIR=... -P run.cmake
# Lays out a miniature "VTK source tree" with Remote/vtkRAP pointing at the
# vtkRAP sources and configures it.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/tree/Remote")
configure_file("${CMAKE_CURRENT_LIST_DIR}/CMakeLists.txt" "${WORK_DIR}/tree/CMakeLists.txt" COPYONLY)
file(CREATE_LINK "${RAP_SOURCE_DIR}" "${WORK_DIR}/tree/Remote/vtkRAP" SYMBOLIC)
execute_process(
  COMMAND "${CMAKE_COMMAND}" -S "${WORK_DIR}/tree" -B "${WORK_DIR}/build"
    "-DPython3_EXECUTABLE=${Python3_EXECUTABLE}"
  RESULT_VARIABLE result)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "configuring vtkRAP as a remote module failed")
endif ()
