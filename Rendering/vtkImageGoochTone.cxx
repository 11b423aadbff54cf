#include "vtkImageGoochTone.h"

#include "rapImageData.h"
#include "rapImageEnhancements.h"
#include "rapPatterns.h"
#include "rapPolyData.h" // for SMPFor

#include "vtkMath.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <array>

vtkStandardNewMacro(vtkImageGoochTone);

namespace
{
/** Light-band pixels of an RGB picture: the nearest band colour is the light one, within tolerance.
 */
cv::Mat LightBandByColour(
  const cv::Mat& rgb, const std::array<const double*, 4>& colours, double tolerance)
{
  cv::Mat band(rgb.size(), CV_8U, cv::Scalar(0));
  rap::SMPFor(rgb.rows, [&](int begin, int end) {
    for (int y = begin; y < end; ++y)
    {
      const cv::Vec3b* px = rgb.ptr<cv::Vec3b>(y);
      uchar* out = band.ptr<uchar>(y);
      for (int x = 0; x < rgb.cols; ++x)
      {
        int nearest = -1;
        double best = tolerance * tolerance;
        for (int b = 0; b < 4; ++b)
        {
          double d = 0.0;
          for (int c = 0; c < 3; ++c)
          {
            const double diff = px[x][c] - 255.0 * colours[b][c];
            d += diff * diff;
          }
          if (d <= best)
          {
            best = d;
            nearest = b;
          }
        }
        out[x] = nearest == rap::BandLight ? 255 : 0;
      }
    }
  });
  return band;
}
}

vtkImageGoochTone::vtkImageGoochTone()
  : GoochAngle(35.0)
  , ColourTolerance(60.0)
{
  this->SetNumberOfInputPorts(2);
  const rap::PatternStyle defaults;
  for (int i = 0; i < 3; ++i)
  {
    this->BlackColor[i] = defaults.Colours[rap::BandBlack][i];
    this->DarkColor[i] = defaults.Colours[rap::BandDark][i];
    this->WhiteColor[i] = defaults.Colours[rap::BandWhite][i];
    this->LightColor[i] = defaults.Colours[rap::BandLight][i];
  }
}

vtkImageGoochTone::~vtkImageGoochTone() = default;

void vtkImageGoochTone::SetIntensityConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

std::string vtkImageGoochTone::Enhance(
  rap::Picture& picture, vtkInformationVector** inputVector, vtkImageData*)
{
  vtkImageData* shading = vtkImageData::GetData(inputVector[1]);
  cv::Mat intensity;
  const std::string error =
    rap::ReadPlane(shading, picture, "the intensity image (input 1)", intensity);
  if (!error.empty())
  {
    return error;
  }
  if (shading->GetPointData()->GetScalars()->GetDataType() == VTK_UNSIGNED_CHAR)
  {
    intensity *= 1.0 / 255.0;
  }
  cv::Mat light;
  if (picture.Colours.channels() == 4)
  {
    // Alpha is the band phase: the light band is 0.75 (191).
    cv::Mat alpha;
    cv::extractChannel(picture.Colours, alpha, 3);
    cv::inRange(alpha, cv::Scalar(154), cv::Scalar(229), light); // (0.6, 0.9) * 255
  }
  else
  {
    light = LightBandByColour(picture.Colours,
      { this->BlackColor, this->DarkColor, this->WhiteColor, this->LightColor },
      this->ColourTolerance);
  }
  rap::GoochTone(picture.Colours, intensity, light,
    this->GoochAngle * vtkMath::Pi() / 180.0, rap::SMPFor);
  return std::string();
}

void vtkImageGoochTone::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GoochAngle: " << this->GoochAngle << "\n";
  auto colour = [&](const char* label, const double* c) {
    os << indent << label << ": (" << c[0] << ", " << c[1] << ", " << c[2] << ")\n";
  };
  colour("BlackColor", this->BlackColor);
  colour("DarkColor", this->DarkColor);
  colour("WhiteColor", this->WhiteColor);
  colour("LightColor", this->LightColor);
  os << indent << "ColourTolerance: " << this->ColourTolerance << "\n";
}
