#include "vtkPVRAPOrient.h"

#include "rapPieceGather.h"
#include "vtkRAPArrays.h"
#include "vtkDataObject.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkPVRAPOrient);

void vtkPVRAPOrient::SetFieldArrayName(const char* name)
{
  // The field is a user's choice: 3-vectors or tensors, FieldTensor by default.
  this->SetInputArrayToProcess(0,
    0,
    0,
    vtkDataObject::FIELD_ASSOCIATION_POINTS,
    name ? name : vtkRAPArrays::GetName(vtkRAPArrays::FIELD_TENSOR));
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
