#include "vtkPVFlowAdjust.h"

#include "vtkCamera.h"
#include "rapPieceGather.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkPVFlowAdjust);

vtkPVFlowAdjust::vtkPVFlowAdjust()
  : UseCamera(true)
{
  // vtkFlowAdjust's MTime includes its camera's: changing a value below
  // re-executes the filter.
  this->SetCamera(this->ViewCamera);
}

vtkPVFlowAdjust::~vtkPVFlowAdjust()
{
  this->SetCamera(nullptr);
}

void vtkPVFlowAdjust::SetCameraPosition(double x, double y, double z)
{
  this->ViewCamera->SetPosition(x, y, z);
}

void vtkPVFlowAdjust::SetCameraFocalPoint(double x, double y, double z)
{
  this->ViewCamera->SetFocalPoint(x, y, z);
}

void vtkPVFlowAdjust::SetCameraViewUp(double x, double y, double z)
{
  this->ViewCamera->SetViewUp(x, y, z);
}

void vtkPVFlowAdjust::SetCameraViewAngle(double degrees)
{
  this->ViewCamera->SetViewAngle(degrees);
}

void vtkPVFlowAdjust::SetCameraParallelProjection(int on)
{
  this->ViewCamera->SetParallelProjection(on);
}

void vtkPVFlowAdjust::SetCameraParallelScale(double scale)
{
  this->ViewCamera->SetParallelScale(scale);
}

void vtkPVFlowAdjust::SetUseCamera(bool use)
{
  if (use != this->UseCamera)
  {
    this->UseCamera = use;
    this->SetCamera(use ? this->ViewCamera.GetPointer() : nullptr);
    this->Modified();
  }
}

void vtkPVFlowAdjust::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UseCamera: " << (this->UseCamera ? "on" : "off") << "\n";
  os << indent << "ViewCamera:\n";
  this->ViewCamera->PrintSelf(os, indent.GetNextIndent());
}

int vtkPVFlowAdjust::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const rap::pv::GatheredInputs whole(inputVector, this->GetNumberOfInputPorts());
  if (!whole.RunsHere())
  {
    return 1; // empty outputs: rank 0 has the whole result
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}
