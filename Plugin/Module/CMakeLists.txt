# RAP::ParaView: what ParaView needs around the RAP modules: the filters as
# ParaView runs them (vtkPV*: whole surface under MPI, names for array lists,
# the camera as values) and the RAP Surface representation.
vtk_module_add_module(RAP::ParaView
  CLASSES
    vtkPVCrestLines
    vtkPVFlowAdjust
    vtkPVPrincipalCurvatures
    vtkPVRAPOrient
    vtkPVTensorFieldPropagate
    vtkRAPCompositeMapper
    vtkRAPSurfaceRepresentation
  PRIVATE_CLASSES
    rapPieceGather)
