#include "vtkImageRAPLICBlend.h"

#include "rapImageData.h"
#include "rapImageEnhancements.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

vtkStandardNewMacro(vtkImageRAPLICBlend);

vtkImageRAPLICBlend::vtkImageRAPLICBlend()
  : Blend(0.4)
{
  this->SetNumberOfInputPorts(2);
}

vtkImageRAPLICBlend::~vtkImageRAPLICBlend() = default;

void vtkImageRAPLICBlend::SetLICConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

std::string vtkImageRAPLICBlend::Enhance(
  rap::Picture& picture, vtkInformationVector** inputVector, vtkImageData*)
{
  vtkImageData* licImage = vtkImageData::GetData(inputVector[1]);
  cv::Mat lic;
  const std::string error = rap::ReadPlane(licImage, picture, "the LIC image (input 1)", lic);
  if (!error.empty())
  {
    return error;
  }
  if (licImage->GetPointData()->GetScalars()->GetDataType() == VTK_UNSIGNED_CHAR)
  {
    lic *= 1.0 / 255.0;
  }
  // Every pixel: vtkRAPIllusion's mask is the LIC's own 0.5 off the surface.
  const cv::Mat all(lic.size(), CV_8U, cv::Scalar(255));
  rap::OnRGB(picture.Colours, [&](cv::Mat& rgb) { rap::BlendLIC(rgb, lic, all, this->Blend); });
  return std::string();
}

void vtkImageRAPLICBlend::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Blend: " << this->Blend << "\n";
}
