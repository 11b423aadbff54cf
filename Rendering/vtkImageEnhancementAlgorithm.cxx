#include "vtkImageEnhancementAlgorithm.h"

#include "rapImageData.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

vtkImageEnhancementAlgorithm::vtkImageEnhancementAlgorithm() = default;

vtkImageEnhancementAlgorithm::~vtkImageEnhancementAlgorithm() = default;

int vtkImageEnhancementAlgorithm::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Blurs, Laplace solves and bricks reach across the picture: whole inputs.
  rap::RequestWholeInputs(this, inputVector);
  return 1;
}

int vtkImageEnhancementAlgorithm::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  rap::Picture picture;
  std::string error = rap::ReadPicture(input, picture);
  // Arrays the enhancement adds go to a scratch image first, so a failure
  // leaves the output empty.
  vtkNew<vtkImageData> extra;
  if (error.empty())
  {
    error = this->Enhance(picture, inputVector, extra);
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error); // the macro names the class
    return 0;
  }
  rap::WritePicture(input, picture.Colours, output);
  for (int i = 0; i < extra->GetPointData()->GetNumberOfArrays(); ++i)
  {
    output->GetPointData()->AddArray(extra->GetPointData()->GetArray(i));
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkImageEnhancementAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
