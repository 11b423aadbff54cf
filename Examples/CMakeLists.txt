# rap-illusion: the command-line program (the main job of vtkRAP), with its
# option table (rapIllusionOptions). Its file reading and checks (rapMeshFile,
# rapPLYFile, rapXMLFile) are also what the fuzz target in Testing/Fuzz compiles.
add_executable(rap-illusion rap-illusion.cxx rapIllusionOptions.cxx rapMeshFile.cxx
  rapPLYFile.cxx rapXMLFile.cxx)
target_link_libraries(rap-illusion PRIVATE RAP::Filters RAP::Rendering
  VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::IOImage VTK::FiltersGeometry
  VTK::RenderingUI VTK::InteractionStyle)
# RenderingUI: the X interactor of --interactive (its event loop).
vtk_module_autoinit(TARGETS rap-illusion MODULES RAP::Rendering VTK::RenderingOpenGL2
  VTK::RenderingUI VTK::InteractionStyle)
install(TARGETS rap-illusion RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
