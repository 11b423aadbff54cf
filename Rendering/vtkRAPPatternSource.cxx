#include "vtkRAPPatternSource.h"

#include "rapPatterns.h"

#include "vtkMath.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstring>
#include <vector>

vtkStandardNewMacro(vtkRAPPatternSource);

namespace
{
const char* const kTypeNames[] = { "circle", "quad", "nested", "diamond" };
}

vtkRAPPatternSource::vtkRAPPatternSource()
  : PatternType(QUAD)
  , Resolution(64)
  , NumberOfDirections(36)
  , UseLightBackground(true)
  , NestingScale(0.5)
{
  this->SetNumberOfInputPorts(0);
  const rap::PatternStyle defaults;
  for (int i = 0; i < 3; ++i)
  {
    this->BlackColor[i] = defaults.Colours[0][i];
    this->DarkColor[i] = defaults.Colours[1][i];
    this->WhiteColor[i] = defaults.Colours[2][i];
    this->LightColor[i] = defaults.Colours[3][i];
    this->BackgroundColor[i] = defaults.Background[i];
  }
  for (int i = 0; i < 4; ++i)
  {
    this->BandWidths[i] = defaults.BandWidths[i];
  }
}

vtkRAPPatternSource::~vtkRAPPatternSource() = default;

bool vtkRAPPatternSource::SetPatternTypeByName(const char* name)
{
  for (int t = CIRCLE; t <= DIAMOND; ++t)
  {
    if (name && std::strcmp(name, kTypeNames[t]) == 0)
    {
      this->SetPatternType(t);
      return true;
    }
  }
  return false;
}

const char* vtkRAPPatternSource::GetPatternTypeName(int type)
{
  return type >= CIRCLE && type <= DIAMOND ? kTypeNames[type] : "unknown";
}

void vtkRAPPatternSource::GetStyle(rap::PatternStyle& style) const
{
  style.Type = static_cast<rap::PatternType>(this->PatternType);
  for (int i = 0; i < 3; ++i)
  {
    style.Colours[0][i] = this->BlackColor[i];
    style.Colours[1][i] = this->DarkColor[i];
    style.Colours[2][i] = this->WhiteColor[i];
    style.Colours[3][i] = this->LightColor[i];
    style.Background[i] = this->BackgroundColor[i];
  }
  for (int i = 0; i < 4; ++i)
  {
    style.BandWidths[i] = this->BandWidths[i];
  }
  style.UseLightBackground = this->UseLightBackground;
  style.NestingScale = this->NestingScale;
}

int vtkRAPPatternSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->Resolution - 1, 0, this->Resolution - 1, 0,
    this->NumberOfDirections - 1 };
  const double spacing[3] = { 1.0 / this->Resolution, 1.0 / this->Resolution, 1.0 };
  const double origin[3] = { 0.5 / this->Resolution, 0.5 / this->Resolution, 0.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 4);
  return 1;
}

int vtkRAPPatternSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  const int n = this->Resolution;
  const int slices = this->NumberOfDirections;
  output->SetExtent(0, n - 1, 0, n - 1, 0, slices - 1);
  output->SetSpacing(1.0 / n, 1.0 / n, 1.0);
  output->SetOrigin(0.5 / n, 0.5 / n, 0.0);

  vtkNew<vtkUnsignedCharArray> texels;
  texels->SetName("RAPPattern");
  texels->SetNumberOfComponents(4);
  texels->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * slices);
  rap::PatternStyle style;
  this->GetStyle(style);

  const size_t sliceBytes = static_cast<size_t>(n) * n * 4;
  unsigned char* out = texels->GetPointer(0);
  vtkSMPTools::For(0, slices, [&](vtkIdType begin, vtkIdType end) {
    std::vector<std::uint8_t> rgba;
    for (vtkIdType k = begin; k < end; ++k)
    {
      rap::RasterizePattern(style, 2.0 * vtkMath::Pi() * k / slices, n, rgba);
      std::memcpy(out + k * sliceBytes, rgba.data(), sliceBytes);
    }
  });
  output->GetPointData()->SetScalars(texels);
  return 1;
}

void vtkRAPPatternSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PatternType: " << GetPatternTypeName(this->PatternType) << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "NumberOfDirections: " << this->NumberOfDirections << "\n";
  auto colour = [&](const char* label, const double* c) {
    os << indent << label << ": (" << c[0] << ", " << c[1] << ", " << c[2] << ")\n";
  };
  colour("BlackColor", this->BlackColor);
  colour("DarkColor", this->DarkColor);
  colour("WhiteColor", this->WhiteColor);
  colour("LightColor", this->LightColor);
  colour("BackgroundColor", this->BackgroundColor);
  os << indent << "BandWidths: (" << this->BandWidths[0] << ", " << this->BandWidths[1] << ", "
     << this->BandWidths[2] << ", " << this->BandWidths[3] << ")\n";
  os << indent << "UseLightBackground: " << this->UseLightBackground << "\n";
  os << indent << "NestingScale: " << this->NestingScale << "\n";
}
