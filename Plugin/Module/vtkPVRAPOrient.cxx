#include "vtkPVRAPOrient.h"

#include "rapPieceGather.h"
#include "vtkDataObject.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkPVRAPOrient);

void vtkPVRAPOrient::SetFieldArrayName(const char* name)
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name ? name : "FieldTensor");
}

int vtkPVRAPOrient::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const rap::pv::GatheredInputs whole(inputVector, this->GetNumberOfInputPorts());
  if (!whole.RunsHere())
  {
    return 1; // empty outputs: rank 0 has the whole result
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}
