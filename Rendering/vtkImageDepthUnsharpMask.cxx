#include "vtkImageDepthUnsharpMask.h"

#include "rapImageData.h"
#include "rapImageEnhancements.h"
#include "rapPolyData.h" // for SMPFor

#include "vtkImageData.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkImageDepthUnsharpMask);

vtkImageDepthUnsharpMask::vtkImageDepthUnsharpMask()
  : StandardDeviation(12.0)
  , Strength(1.0)
  , BackgroundDepth(1.0)
{
  this->SetNumberOfInputPorts(2);
}

vtkImageDepthUnsharpMask::~vtkImageDepthUnsharpMask() = default;

void vtkImageDepthUnsharpMask::SetDepthConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

std::string vtkImageDepthUnsharpMask::Enhance(
  rap::Picture& picture, vtkInformationVector** inputVector, vtkImageData*)
{
  cv::Mat depth;
  const std::string error = rap::ReadPlane(
    vtkImageData::GetData(inputVector[1]), picture, "the depth image (input 1)", depth);
  if (!error.empty())
  {
    return error;
  }
  // The surface is what lies nearer than the background: it sets the depth range.
  cv::Mat surface;
  cv::compare(depth, this->BackgroundDepth, surface, cv::CMP_LT);
  rap::OnRGB(picture.Colours, [&](cv::Mat& rgb) {
    rap::DepthUnsharpMask(
      rgb, depth, surface, this->StandardDeviation, this->Strength, rap::SMPFor);
  });
  return std::string();
}

void vtkImageDepthUnsharpMask::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StandardDeviation: " << this->StandardDeviation << "\n";
  os << indent << "Strength: " << this->Strength << "\n";
  os << indent << "BackgroundDepth: " << this->BackgroundDepth << "\n";
}
