# The ParaView plugin's tests (included by Testing/CMakeLists.txt when the
# plugin is built): pvpython, and pvbatch serial and under mpiexec -n 2.
# pvpython and ParaView's Python modules come from the prefix where
# Module/deps.sh unpacked python3-paraview; pvbatch (Debian's paraview
# package) finds those modules through PYTHONPATH. pvpython must not get it:
# it then puts /usr's dist-packages (VTK 9.1's vtkmodules) before its own.
set(rap_pv_dir "${CMAKE_CURRENT_SOURCE_DIR}/ParaView")
set(rap_pv_out "${CMAKE_CURRENT_BINARY_DIR}/ParaView")
set(rap_pvbatch_env
  "PYTHONPATH=${RAP_PARAVIEW_PYTHON_PREFIX}/usr/lib/python3/dist-packages"
  # CI runs as root; Open MPI refuses to unless told.
  "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  "OMPI_MCA_rmaps_base_oversubscribe=1"
  # Loopback TCP, not shared memory: twice on this VM, after earlier runs had
  # been killed, the two ranks hung in MPI_Barrier over the shared-memory
  # transport until the timeout (the same test passed in 6 s once the stale
  # /dev/shm segments were gone).
  "OMPI_MCA_btl=self,tcp" "OMPI_MCA_btl_tcp_if_include=lo")
if (NOT RAP_PVPYTHON OR NOT RAP_PVBATCH OR NOT RAP_MPIEXEC)
  message(FATAL_ERROR "The ParaView plugin's tests need pvpython (${RAP_PVPYTHON}), pvbatch "
    "(${RAP_PVBATCH}) and mpiexec (${RAP_MPIEXEC}): run Module/deps.sh")
endif ()

# retry_x.sh: a start whose X connection fails is started again (see there).
set(rap_retry sh "${rap_pv_dir}/retry_x.sh")
add_test(NAME TestParaViewPython
  COMMAND ${rap_retry} "${RAP_PVPYTHON}" "${rap_pv_dir}/test_pvpython.py" "${RAP_PARAVIEW_PLUGIN_FILE}" "${rap_pv_out}")
add_test(NAME TestParaViewFollowCamera
  COMMAND ${rap_retry} "${RAP_PVPYTHON}" "${rap_pv_dir}/test_follow_camera.py" "${RAP_PARAVIEW_PLUGIN_FILE}" "${rap_pv_out}")
add_test(NAME TestParaViewRAPLIC
  COMMAND ${rap_retry} "${RAP_PVPYTHON}" "${rap_pv_dir}/test_rap_lic.py" "${RAP_PARAVIEW_PLUGIN_FILE}" "${rap_pv_out}"
    "${PROJECT_SOURCE_DIR}/Examples/ParaView/rap_lic.py")
add_test(NAME TestParaViewBatchSerial
  COMMAND ${rap_retry} "${RAP_PVBATCH}" "${rap_pv_dir}/test_pvbatch.py" "${RAP_PARAVIEW_PLUGIN_FILE}" "${rap_pv_out}" serial)
add_test(NAME TestParaViewBatchMPI
  COMMAND ${rap_retry} "${RAP_MPIEXEC}" -n 2 "${RAP_PVBATCH}" "${rap_pv_dir}/test_pvbatch.py"
    "${RAP_PARAVIEW_PLUGIN_FILE}" "${rap_pv_out}" mpi)
add_test(NAME TestParaViewBatchSameField
  COMMAND ${rap_retry} "${RAP_PVPYTHON}" "${rap_pv_dir}/test_pvbatch.py" "${RAP_PARAVIEW_PLUGIN_FILE}" "${rap_pv_out}" compare)
set_tests_properties(TestParaViewPython TestParaViewFollowCamera TestParaViewRAPLIC
  TestParaViewBatchSerial TestParaViewBatchMPI TestParaViewBatchSameField PROPERTIES
  LABELS "rendering;paraview"
  # Exit codes of scripts run by pvbatch are not reliable: the output says.
  PASS_REGULAR_EXPRESSION "all checks passed"
  FAIL_REGULAR_EXPRESSION "FAIL |Traceback|ERR\\||ERROR"
  # Each passes in under 10 s; retry_x.sh gives a try 45 s, three tries.
  TIMEOUT 160)
# Under ctest -j the two MPI ranks, oversubscribed on a 2-core machine that
# other tests load, hung in MPI_Barrier: the MPI run has the machine to
# itself (CI runs the suite one test at a time anyway).
set_tests_properties(TestParaViewBatchMPI PROPERTIES RUN_SERIAL TRUE)
set_tests_properties(TestParaViewBatchSerial TestParaViewBatchMPI PROPERTIES
  ENVIRONMENT "${rap_pvbatch_env}")
# The runs write what the comparison reads.
set_tests_properties(TestParaViewBatchSerial PROPERTIES FIXTURES_SETUP rap_pv_serial)
set_tests_properties(TestParaViewBatchMPI PROPERTIES FIXTURES_SETUP rap_pv_mpi)
set_tests_properties(TestParaViewBatchSameField PROPERTIES FIXTURES_REQUIRED "rap_pv_serial;rap_pv_mpi")

# The README's ParaView example runs so that it cannot rot.
add_test(NAME ExampleParaViewFlower
  COMMAND ${rap_retry} "${RAP_PVPYTHON}" "${PROJECT_SOURCE_DIR}/Examples/ParaView/flower.py"
    "${rap_pv_out}/flower_paraview.png")
set_tests_properties(ExampleParaViewFlower PROPERTIES
  LABELS "rendering;paraview;example"
  ENVIRONMENT "RAP_PLUGIN=${RAP_PARAVIEW_PLUGIN_FILE}"
  PASS_REGULAR_EXPRESSION "wrote .*flower_paraview.png"
  FAIL_REGULAR_EXPRESSION "Traceback|ERR\\||ERROR"
  TIMEOUT 300)
