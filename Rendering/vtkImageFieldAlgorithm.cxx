#include "vtkImageFieldAlgorithm.h"

#include "rapImageData.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

vtkImageFieldAlgorithm::vtkImageFieldAlgorithm()
  : OutputScale(1.0)
  , MinorDirection(false)
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

vtkImageFieldAlgorithm::~vtkImageFieldAlgorithm() = default;

int vtkImageFieldAlgorithm::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkImageFieldAlgorithm::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6];
  double origin[3], spacing[3], direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  inInfo->Get(vtkDataObject::ORIGIN(), origin);
  inInfo->Get(vtkDataObject::SPACING(), spacing);
  if (inInfo->Has(vtkDataObject::DIRECTION()))
  {
    inInfo->Get(vtkDataObject::DIRECTION(), direction);
  }
  rap::PlanarGrid grid;
  // A bad input declares an empty output here; RequestData says why.
  int outExtent[6] = { 0, -1, 0, -1, 0, -1 };
  double outOrigin[3] = { origin[0], origin[1], origin[2] };
  double outSpacing[3] = { 1, 1, 1 };
  if (rap::MakePlanarGrid(extent, origin, spacing, direction, this->OutputScale, grid).empty())
  {
    grid.GetOutputExtent(outExtent);
    grid.GetOutputOrigin(outOrigin);
    grid.GetOutputSpacing(outSpacing);
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), outExtent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), outOrigin, 3);
  outInfo->Set(vtkDataObject::SPACING(), outSpacing, 3);
  outInfo->Set(vtkDataObject::DIRECTION(), direction, 9);
  int type = VTK_UNSIGNED_CHAR, components = 3;
  this->GetOutputScalars(type, components);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, type, components);
  return 1;
}

int vtkImageFieldAlgorithm::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Streamlines and bricks reach anywhere: every input wants all of itself.
  rap::RequestWholeInputs(this, inputVector);
  return 1;
}

vtkDataArray* vtkImageFieldAlgorithm::FieldArray(vtkImageData* input)
{
  vtkDataArray* array = this->GetInputArrayToProcess(0, input);
  vtkInformation* chosen = this->GetInputArrayInformation(0);
  if (!array && chosen->Has(vtkDataObject::FIELD_ATTRIBUTE_TYPE()) &&
    chosen->Get(vtkDataObject::FIELD_ATTRIBUTE_TYPE()) == vtkDataSetAttributes::VECTORS)
  {
    array = input->GetPointData()->GetTensors();
  }
  return array;
}

int vtkImageFieldAlgorithm::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  rap::PlanarGrid grid;
  std::string error = rap::MakePlanarGrid(input, this->OutputScale, grid);
  vtkDataArray* array = error.empty() ? this->FieldArray(input) : nullptr;
  if (error.empty() && !array)
  {
    vtkInformation* chosen = this->GetInputArrayInformation(0);
    error = chosen->Has(vtkDataObject::FIELD_NAME())
      ? std::string("the input has no point array '") + chosen->Get(vtkDataObject::FIELD_NAME()) +
        "'"
      : "the input has no vectors or tensors (choose the field with SetInputArrayToProcess)";
  }
  rap::PlanarField field;
  if (error.empty())
  {
    error = rap::ReadPlanarField(array, grid, this->MinorDirection, field);
  }
  if (error.empty())
  {
    int extent[6];
    double origin[3], spacing[3];
    grid.GetOutputExtent(extent);
    grid.GetOutputOrigin(origin);
    grid.GetOutputSpacing(spacing);
    output->SetExtent(extent);
    output->SetOrigin(origin);
    output->SetSpacing(spacing);
    output->SetDirectionMatrix(grid.Direction);
    this->UpdateProgress(0.1);
    error = this->Texture(grid, field, input, inputVector, output);
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error); // the macro names the class
    output->Initialize();
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkImageFieldAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputScale: " << this->OutputScale << "\n";
  os << indent << "MinorDirection: " << this->MinorDirection << "\n";
}
