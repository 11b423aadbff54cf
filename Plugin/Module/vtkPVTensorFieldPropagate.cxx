#include "vtkPVTensorFieldPropagate.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "rapPieceGather.h"
#include "vtkObjectFactory.h"

#include <cstring>

vtkStandardNewMacro(vtkPVTensorFieldPropagate);

namespace
{
bool IsNone(const char* name)
{
  return !name || !*name || std::strcmp(name, "None") == 0;
}
}

void vtkPVTensorFieldPropagate::SetGuidanceArrayName(const char* name)
{
  if (IsNone(name))
  {
    // No request at all: the superclass then uses the curves only.
    vtkInformation* request = this->GetInputArrayInformation(0);
    if (request->Has(vtkDataObject::FIELD_NAME()) ||
      request->Has(vtkDataObject::FIELD_ATTRIBUTE_TYPE()))
    {
      request->Clear();
      this->Modified();
    }
    return;
  }
  this->Superclass::SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name);
}

void vtkPVTensorFieldPropagate::SetMaskArrayName(const char* name)
{
  this->SetConstraintMaskArrayName(IsNone(name) ? nullptr : name);
}

void vtkPVTensorFieldPropagate::SetInputArrayToProcess(int idx,
  int port,
  int connection,
  int fieldAssociation,
  const char* name)
{
  if (IsNone(name) && idx == 0)
  {
    this->SetGuidanceArrayName(nullptr);
  }
  else if (IsNone(name) && idx == 1)
  {
    this->SetConstraintMaskArrayName(nullptr);
  }
  else
  {
    this->Superclass::SetInputArrayToProcess(idx, port, connection, fieldAssociation, name);
  }
}

void vtkPVTensorFieldPropagate::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

int vtkPVTensorFieldPropagate::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const rap::pv::GatheredInputs whole(inputVector, this->GetNumberOfInputPorts());
  if (!whole.RunsHere())
  {
    return 1; // empty outputs: rank 0 has the whole result
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}
