#include "vtkImageLIC.h"

#include "rapImageData.h"
#include "rapImageEnhancements.h"
#include "rapPolyData.h" // for SMPFor

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkImageLIC);

namespace
{
/** The optional mask (input array 1) on the output's pixels, nearest; "" or the reason. */
std::string ReadMask(
  vtkDataArray* array, const rap::PlanarGrid& grid, const rap::PlanarField& field, cv::Mat& mask)
{
  const int w = grid.OutputSize[0], h = grid.OutputSize[1];
  if (!array)
  {
    mask = cv::Mat(h, w, CV_8U, cv::Scalar(255));
    return std::string();
  }
  cv::Mat values;
  const std::string error = rap::ReadScalars(array, grid.InputSize[0], grid.InputSize[1], values);
  if (!error.empty())
  {
    return "mask: " + error;
  }
  mask.create(h, w, CV_8U);
  for (int y = 0; y < h; ++y)
  {
    const float* row = values.ptr<float>(
      std::min(static_cast<int>(std::lround(y * field.Scale[1])), values.rows - 1));
    for (int x = 0; x < w; ++x)
    {
      const int u = std::min(static_cast<int>(std::lround(x * field.Scale[0])), values.cols - 1);
      mask.at<uchar>(y, x) = row[u] != 0.0f ? 255 : 0;
    }
  }
  return std::string();
}

/** The noise of input 1 repeated over the output; "" or the reason. */
std::string ReadNoise(vtkImageData* image, int w, int h, cv::Mat& noise)
{
  rap::PlanarGrid grid;
  std::string error = rap::MakePlanarGrid(image, 1.0, grid);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (error.empty() && !scalars)
  {
    error = "it has no point scalars";
  }
  cv::Mat tile;
  if (error.empty())
  {
    error = rap::ReadScalars(scalars, grid.InputSize[0], grid.InputSize[1], tile);
  }
  if (!error.empty())
  {
    return "the noise image (input 1): " + error;
  }
  if (scalars->GetDataType() == VTK_UNSIGNED_CHAR)
  {
    tile *= 1.0 / 255.0;
  }
  cv::repeat(tile, (h + tile.rows - 1) / tile.rows, (w + tile.cols - 1) / tile.cols, noise);
  noise = noise(cv::Rect(0, 0, w, h)).clone();
  return std::string();
}
}

vtkImageLIC::vtkImageLIC()
  : HalfLength(10)
  , Seed(1)
  , ContrastMode(STRETCH)
  , OutputScalarType(VTK_FLOAT)
{
  this->SetNumberOfInputPorts(2);
}

vtkImageLIC::~vtkImageLIC() = default;

int vtkImageLIC::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

void vtkImageLIC::SetNoiseConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkImageLIC::SetNoiseData(vtkDataObject* noise)
{
  this->SetInputData(1, noise);
}

void vtkImageLIC::GetOutputScalars(int& type, int& components)
{
  type = this->OutputScalarType == VTK_UNSIGNED_CHAR ? VTK_UNSIGNED_CHAR : VTK_FLOAT;
  components = 1;
}

std::string vtkImageLIC::Texture(const rap::PlanarGrid& grid, const rap::PlanarField& field,
  vtkImageData* input, vtkInformationVector** inputVector, vtkImageData* output)
{
  const int w = grid.OutputSize[0], h = grid.OutputSize[1];
  vtkInformation* maskChoice = this->GetInputArrayInformation(1);
  const bool wantsMask = maskChoice->Has(vtkDataObject::FIELD_NAME()) ||
    maskChoice->Has(vtkDataObject::FIELD_ATTRIBUTE_TYPE());
  vtkDataArray* maskArray = wantsMask ? this->GetInputArrayToProcess(1, input) : nullptr;
  if (wantsMask && !maskArray)
  {
    return "the mask array (input array 1) is not on the input";
  }
  cv::Mat mask, noise;
  std::string error = ReadMask(maskArray, grid, field, mask);
  vtkImageData* noiseImage = vtkImageData::GetData(inputVector[1]);
  if (error.empty() && noiseImage)
  {
    error = ReadNoise(noiseImage, w, h, noise);
  }
  if (!error.empty())
  {
    return error;
  }
  if (noise.empty())
  {
    noise = rap::WhiteNoise(w, h, this->Seed);
  }
  const cv::Mat directions = rap::SampleDirections(field, w, h, rap::SMPFor);
  this->UpdateProgress(0.3);
  cv::Mat lic = rap::ConvolveAlongField(directions, mask, noise, this->HalfLength, rap::SMPFor);
  this->UpdateProgress(0.9);
  if (this->ContrastMode == STRETCH)
  {
    rap::StretchContrast(lic, mask);
  }
  else if (this->ContrastMode == EQUALIZE)
  {
    rap::EqualizeContrast(lic, mask);
  }
  if (this->OutputScalarType == VTK_UNSIGNED_CHAR)
  {
    cv::Mat bytes;
    lic.convertTo(bytes, CV_8U, 255.0);
    lic = bytes;
  }
  output->GetPointData()->SetScalars(rap::ToArray(lic, "LIC"));
  return std::string();
}

void vtkImageLIC::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HalfLength: " << this->HalfLength << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  const char* modes[] = { "NONE", "STRETCH", "EQUALIZE" };
  os << indent << "ContrastMode: " << modes[this->ContrastMode] << "\n";
  os << indent << "OutputScalarType: "
     << (this->OutputScalarType == VTK_UNSIGNED_CHAR ? "unsigned char" : "float") << "\n";
}
