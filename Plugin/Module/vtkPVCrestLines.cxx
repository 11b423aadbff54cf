#include "vtkPVCrestLines.h"

#include "rapPieceGather.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkPVCrestLines);

int vtkPVCrestLines::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const rap::pv::GatheredInputs whole(inputVector, this->GetNumberOfInputPorts());
  if (!whole.RunsHere())
  {
    return 1; // empty outputs: rank 0 has the whole result
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}
