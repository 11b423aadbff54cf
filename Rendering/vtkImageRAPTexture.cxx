#include "vtkImageRAPTexture.h"

#include "rapBrickTexture.h"
#include "rapImageData.h"
#include "rapPolyData.h" // for SMPFor

#include "vtkAlgorithmOutput.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRAPPatternSource.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkImageRAPTexture);

vtkImageRAPTexture::vtkImageRAPTexture()
  : RAPSize(32.0)
  , NeutralColor{ 0.5, 0.5, 0.5 }
  , OutputAlpha(false)
{
  this->SetNumberOfInputPorts(2);
  this->Patterns->SetResolution(32);
  this->Patterns->SetNumberOfDirections(72);
}

vtkImageRAPTexture::~vtkImageRAPTexture() = default;

int vtkImageRAPTexture::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

void vtkImageRAPTexture::SetCurvesConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkImageRAPTexture::SetCurvesData(vtkDataObject* curves)
{
  this->SetInputData(1, curves);
}

void vtkImageRAPTexture::SetRAPSize(double size)
{
  size = std::min(std::max(size, 4.0), 4096.0);
  if (size != this->RAPSize)
  {
    this->RAPSize = size;
    this->Patterns->SetResolution(std::min(static_cast<int>(std::ceil(size)), 512));
    this->Modified();
  }
}

vtkRAPPatternSource* vtkImageRAPTexture::GetPatternSource()
{
  return this->Patterns;
}

vtkMTimeType vtkImageRAPTexture::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Patterns->GetMTime());
}

void vtkImageRAPTexture::SetPatternType(int type)
{
  this->Patterns->SetPatternType(type);
}
int vtkImageRAPTexture::GetPatternType()
{
  return this->Patterns->GetPatternType();
}
void vtkImageRAPTexture::SetNumberOfDirections(int directions)
{
  this->Patterns->SetNumberOfDirections(std::max(directions, 4));
}
int vtkImageRAPTexture::GetNumberOfDirections()
{
  return this->Patterns->GetNumberOfDirections();
}
void vtkImageRAPTexture::SetBlackColor(double r, double g, double b)
{
  this->Patterns->SetBlackColor(r, g, b);
}
void vtkImageRAPTexture::SetDarkColor(double r, double g, double b)
{
  this->Patterns->SetDarkColor(r, g, b);
}
void vtkImageRAPTexture::SetWhiteColor(double r, double g, double b)
{
  this->Patterns->SetWhiteColor(r, g, b);
}
void vtkImageRAPTexture::SetLightColor(double r, double g, double b)
{
  this->Patterns->SetLightColor(r, g, b);
}
double* vtkImageRAPTexture::GetBlackColor()
{
  return this->Patterns->GetBlackColor();
}
double* vtkImageRAPTexture::GetDarkColor()
{
  return this->Patterns->GetDarkColor();
}
double* vtkImageRAPTexture::GetWhiteColor()
{
  return this->Patterns->GetWhiteColor();
}
double* vtkImageRAPTexture::GetLightColor()
{
  return this->Patterns->GetLightColor();
}

void vtkImageRAPTexture::GetOutputScalars(int& type, int& components)
{
  type = VTK_UNSIGNED_CHAR;
  components = this->OutputAlpha ? 4 : 3;
}

std::string vtkImageRAPTexture::Texture(const rap::PlanarGrid& grid, const rap::PlanarField& field,
  vtkImageData*, vtkInformationVector** inputVector, vtkImageData* output)
{
  this->Patterns->Update();
  vtkImageData* volume = this->Patterns->GetOutput();
  const int resolution = this->Patterns->GetResolution();
  const int slices = this->Patterns->GetNumberOfDirections();
  const auto* texels = static_cast<const std::uint8_t*>(volume->GetScalarPointer());
  const std::vector<std::uint8_t> patterns(
    texels, texels + static_cast<size_t>(resolution) * resolution * slices * 4);
  this->UpdateProgress(0.3);

  const int w = grid.OutputSize[0], h = grid.OutputSize[1];
  const rap::BrickLayout layout(w, h, this->RAPSize);
  std::vector<cv::Vec2f> directions = rap::BrickDirections(field, layout);
  vtkPolyData* curves = vtkPolyData::GetData(inputVector[1]);
  if (field.Kind == rap::FieldKind::Line)
  {
    rap::OrientBricks(layout, directions, rap::ReadCurves(curves, grid));
  }
  else if (curves && curves->GetNumberOfLines() > 0)
  {
    vtkWarningMacro(
      << "the curves of input 1 turn line fields only; a vector field keeps its sign");
  }
  this->UpdateProgress(0.5);

  cv::Mat image(h, w, this->OutputAlpha ? CV_8UC4 : CV_8UC3);
  cv::Vec4b neutral(0, 0, 0, 255);
  for (int c = 0; c < 3; ++c)
  {
    neutral[c] =
      static_cast<uchar>(std::lround(255.0 * std::min(std::max(this->NeutralColor[c], 0.0), 1.0)));
  }
  rap::PaintBricks(
    image, cv::Mat(), layout, directions, patterns, resolution, slices, &neutral, rap::SMPFor);
  output->GetPointData()->SetScalars(rap::ToArray(image, "RAPTexture"));
  return std::string();
}

void vtkImageRAPTexture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RAPSize: " << this->RAPSize << "\n";
  auto colour = [&](const char* label, const double* c) {
    os << indent << label << ": (" << c[0] << ", " << c[1] << ", " << c[2] << ")\n";
  };
  colour("NeutralColor", this->NeutralColor);
  os << indent << "OutputAlpha: " << this->OutputAlpha << "\n";
  os << indent << "PatternSource:\n";
  this->Patterns->PrintSelf(os, indent.GetNextIndent());
}
