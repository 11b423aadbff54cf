# include()d by the cmake -P scripts that test the installed package
# (Consumer/run.cmake, Fuzz/run.cmake): a fresh WORK_DIR, and the build in
# RAP_BUILD_DIR installed into WORK_DIR/prefix.
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${RAP_BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
  OUTPUT_QUIET RESULT_VARIABLE result)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "cmake --install failed")
endif ()
