# The vtkrap Python package: one wrapped extension per module plus an
# __init__.py that gathers their classes, placed where Debian's python3 looks
# (<prefix>/lib/python3.X/dist-packages) unless RAP_PYTHON_DESTINATION says otherwise.
set(rap_python_version "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}")
set(RAP_PYTHON_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python${rap_python_version}/dist-packages"
  CACHE STRING "Install destination of the vtkrap package, relative to the prefix")
mark_as_advanced(RAP_PYTHON_DESTINATION)

vtk_module_wrap_python(
  MODULES             ${rap_modules}
  TARGET              RAP::vtkrap
  INSTALL_EXPORT      vtkRAPPython
  PYTHON_PACKAGE      "vtkrap"
  MODULE_DESTINATION  "${RAP_PYTHON_DESTINATION}"
  CMAKE_DESTINATION   "${rap_cmake_destination}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  SOABI               "${Python3_SOABI}"
  BUILD_STATIC        OFF
  INSTALL_HEADERS     OFF)

set(rap_python_modules)
foreach (rap_module IN LISTS rap_modules)
  _vtk_module_get_module_property("${rap_module}" PROPERTY "library_name" VARIABLE rap_library)
  list(APPEND rap_python_modules "${rap_library}")
endforeach ()
list(JOIN rap_python_modules " " rap_python_modules_string)
set(rap_python_package_dir "${CMAKE_BINARY_DIR}/${RAP_PYTHON_DESTINATION}/vtkrap")
configure_file(
  "${CMAKE_CURRENT_LIST_DIR}/__init__.py.in"
  "${rap_python_package_dir}/__init__.py"
  @ONLY)
install(
  FILES       "${rap_python_package_dir}/__init__.py"
  DESTINATION "${RAP_PYTHON_DESTINATION}/vtkrap")
# Where the build tree's package lives, for the tests.
set(RAP_PYTHON_BUILD_DIR "${CMAKE_BINARY_DIR}/${RAP_PYTHON_DESTINATION}")
