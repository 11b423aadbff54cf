#include "vtkImageBackgroundFlow.h"

#include "rapImageData.h"
#include "rapImageEnhancements.h"
#include "rapPolyData.h" // for SMPFor

#include "vtkAlgorithmOutput.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRAPPatternSource.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkImageBackgroundFlow);

namespace
{
/** Unit directions of the surface pixels (zero elsewhere) from the chosen array. */
std::string ReadDirections(vtkDataArray* array, const rap::Picture& picture, cv::Mat& directions)
{
  // Directions are in pixels already: no direction matrix applies.
  rap::PlanarGrid pixels = picture.Grid;
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  std::copy(identity, identity + 9, pixels.Direction);
  rap::PlanarField field;
  std::string error = rap::ReadPlanarField(array, pixels, false, field);
  if (error.empty() && field.Kind != rap::FieldKind::Vector)
  {
    error = "it has a tensor's components; give 2 or 3 (x and y in pixels)";
  }
  if (!error.empty())
  {
    return "the direction image (input 2): " + error;
  }
  directions = field.Values;
  for (int y = 0; y < directions.rows; ++y)
  {
    cv::Vec2f* d = directions.ptr<cv::Vec2f>(y);
    for (int x = 0; x < directions.cols; ++x)
    {
      const float length = std::sqrt(d[x].dot(d[x]));
      d[x] = length > 0.0f ? d[x] / length : cv::Vec2f(0.0f, 0.0f);
    }
  }
  return std::string();
}

/** The pattern volume of source as BrickTiles takes it. */
std::vector<std::uint8_t> Slices(vtkRAPPatternSource* source)
{
  source->Update();
  vtkImageData* volume = source->GetOutput();
  int dims[3];
  volume->GetDimensions(dims);
  const auto* texels = static_cast<const std::uint8_t*>(volume->GetScalarPointer());
  return std::vector<std::uint8_t>(
    texels, texels + static_cast<size_t>(dims[0]) * dims[1] * dims[2] * 4);
}
}

vtkImageBackgroundFlow::vtkImageBackgroundFlow()
  : SurfaceMode(MASK)
  , BackgroundDepth(1.0)
  , CurveSense(ALIGNED)
  , RAPSize(32.0)
  , Coarsening(8)
  , OutputField(false)
{
  this->SetNumberOfInputPorts(4);
  this->SetInputArrayToProcess(
    0, 2, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
  // vtkRAPIllusion's background colours: complementary hues, the same luminances.
  this->Patterns->SetDarkColor(210 / 255.0, 75 / 255.0, 60 / 255.0);
  this->Patterns->SetLightColor(110 / 255.0, 215 / 255.0, 215 / 255.0);
}

vtkImageBackgroundFlow::~vtkImageBackgroundFlow() = default;

int vtkImageBackgroundFlow::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 3)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

void vtkImageBackgroundFlow::SetSurfaceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkImageBackgroundFlow::SetDirectionConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(2, output);
}

void vtkImageBackgroundFlow::SetCurvesConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(3, output);
}

void vtkImageBackgroundFlow::SetCurvesData(vtkDataObject* curves)
{
  this->SetInputData(3, curves);
}

vtkRAPPatternSource* vtkImageBackgroundFlow::GetPatternSource()
{
  return this->Patterns;
}

vtkMTimeType vtkImageBackgroundFlow::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Patterns->GetMTime());
}

std::string vtkImageBackgroundFlow::Enhance(
  rap::Picture& picture, vtkInformationVector** inputVector, vtkImageData* extra)
{
  cv::Mat surface, directions;
  std::string error = rap::ReadPlane(
    vtkImageData::GetData(inputVector[1]), picture, "the surface image (input 1)", surface);
  vtkImageData* directionImage = vtkImageData::GetData(inputVector[2]);
  if (error.empty())
  {
    error = rap::CheckSize(directionImage, picture.Grid.InputSize[0], picture.Grid.InputSize[1],
      "the direction image (input 2)");
  }
  if (error.empty())
  {
    vtkDataArray* array = this->GetInputArrayToProcess(0, directionImage);
    array = array ? array : directionImage->GetPointData()->GetScalars();
    error = array ? ReadDirections(array, picture, directions)
                  : "the direction image (input 2) has no vectors or scalars";
  }
  if (!error.empty())
  {
    return error;
  }
  cv::Mat mask;
  cv::compare(surface, this->SurfaceMode == DEPTH ? this->BackgroundDepth : 0.0, mask,
    this->SurfaceMode == DEPTH ? cv::CMP_LT : cv::CMP_NE);
  const std::vector<rap::Polyline2f> curves =
    rap::ReadPixelCurves(vtkPolyData::GetData(inputVector[3]));
  this->UpdateProgress(0.2);
  const rap::BackgroundSolution field(directions, mask, this->Coarsening, curves,
    this->CurveSense == AS_GIVEN ? rap::CurveSense::AsGiven : rap::CurveSense::Aligned);
  this->UpdateProgress(0.7);
  const std::vector<std::uint8_t> slices = Slices(this->Patterns);
  rap::OnRGB(picture.Colours, [&](cv::Mat& rgb) {
    rap::BrickTiles(rgb, mask, field, this->RAPSize, slices, this->Patterns->GetResolution(),
      this->Patterns->GetNumberOfDirections(), rap::SMPFor);
  });
  if (this->OutputField)
  {
    extra->GetPointData()->AddArray(rap::ToArray(field.Field(rap::SMPFor), "BackgroundDirection"));
  }
  return std::string();
}

void vtkImageBackgroundFlow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SurfaceMode: " << (this->SurfaceMode == DEPTH ? "DEPTH" : "MASK") << "\n";
  os << indent << "BackgroundDepth: " << this->BackgroundDepth << "\n";
  os << indent << "CurveSense: " << (this->CurveSense == AS_GIVEN ? "AS_GIVEN" : "ALIGNED") << "\n";
  os << indent << "RAPSize: " << this->RAPSize << "\n";
  os << indent << "Coarsening: " << this->Coarsening << "\n";
  os << indent << "OutputField: " << this->OutputField << "\n";
  os << indent << "PatternSource:\n";
  this->Patterns->PrintSelf(os, indent.GetNextIndent());
}
