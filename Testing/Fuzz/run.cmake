# cmake -DRAP_BUILD_DIR=... -DRAP_SOURCE_DIR=... -DWORK_DIR=... -DCLANGXX=...
#       -DPython3_EXECUTABLE=... -DSECONDS=60 -DSUPPRESSIONS=.../lsan.supp -P run.cmake
# Installs the build into a scratch prefix, builds the fuzz target against it
# with clang, writes the seed corpus and fuzzes for SECONDS. Any finding
# (crash, sanitizer report, leak, hang) fails, and its input is kept in
# WORK_DIR as crash-*, leak-*, timeout-* or oom-* for replay:
#   WORK_DIR/build/fuzz-mesh-file WORK_DIR/crash-...
# Leak stacks go through VTK's libraries, which have no frame pointers, hence
# the slow unwinder: the suppressions name VTK's own functions. A request for
# an impossible amount of memory returns null, as malloc does for the program
# (VTK's arrays then fail with an error), instead of ending the run.
include("${CMAKE_CURRENT_LIST_DIR}/../InstallPrefix.cmake")
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${CMAKE_CURRENT_LIST_DIR}" -B "${WORK_DIR}/build"
    "-DCMAKE_CXX_COMPILER=${CLANGXX}" "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix"
    "-DRAP_SOURCE_DIR=${RAP_SOURCE_DIR}" "-DPython3_EXECUTABLE=${Python3_EXECUTABLE}"
    -DCMAKE_BUILD_TYPE=RelWithDebInfo
  OUTPUT_QUIET RESULT_VARIABLE result)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "configuring the fuzz target with ${CLANGXX} failed")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK_DIR}/build" -j2
  OUTPUT_QUIET RESULT_VARIABLE result)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "building the fuzz target failed (is libclang-rt-14-dev installed?)")
endif ()
execute_process(COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_LIST_DIR}/seeds.py"
  "${WORK_DIR}/seeds" RESULT_VARIABLE result)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "writing the seed corpus failed")
endif ()
file(MAKE_DIRECTORY "${WORK_DIR}/corpus" "${WORK_DIR}/tmp")
execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env "TMPDIR=${WORK_DIR}/tmp"
    "ASAN_OPTIONS=fast_unwind_on_malloc=0:allocator_may_return_null=1"
    "LSAN_OPTIONS=suppressions=${SUPPRESSIONS}:print_suppressions=0"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
    "${WORK_DIR}/build/fuzz-mesh-file" -max_total_time=${SECONDS} -timeout=30
    -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 "-artifact_prefix=${WORK_DIR}/"
    "${WORK_DIR}/corpus" "${WORK_DIR}/seeds"
  RESULT_VARIABLE result)
if (NOT result EQUAL 0)
  file(GLOB findings "${WORK_DIR}/crash-*" "${WORK_DIR}/leak-*" "${WORK_DIR}/timeout-*"
    "${WORK_DIR}/oom-*")
  message(FATAL_ERROR "the fuzz target found a problem: ${findings}")
endif ()
