#include "rapTestImages.h"
#include "rapMath.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace rap
{
namespace test
{

namespace
{
constexpr double kPi = rap::Pi;
}

RGBImage FromImageData(vtkImageData* image)
{
  RGBImage out;
  int dims[3];
  image->GetDimensions(dims);
  out.Width = dims[0];
  out.Height = dims[1];
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const int comps = scalars->GetNumberOfComponents();
  out.Data.resize(static_cast<size_t>(out.Width) * out.Height * 3);
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(out.Width) * out.Height; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      out.Data[3 * i + c] =
        static_cast<std::uint8_t>(scalars->GetComponent(i, std::min(c, comps - 1)));
    }
  }
  return out;
}

RGBImage Capture(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  return FromImageData(grab->GetOutput());
}

double DifferentShare(const RGBImage& a, const RGBImage& b, int threshold)
{
  EXPECT_EQ(a.Width, b.Width);
  EXPECT_EQ(a.Height, b.Height);
  if (a.Width != b.Width || a.Height != b.Height || a.Data.empty())
  {
    return 1.0;
  }
  std::size_t different = 0;
  for (std::size_t i = 0; i + 2 < a.Data.size(); i += 3)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (std::abs(int(a.Data[i + c]) - int(b.Data[i + c])) > threshold)
      {
        ++different;
        break;
      }
    }
  }
  return static_cast<double>(different) / (a.Data.size() / 3);
}

double DifferentShare(vtkImageData* a, vtkImageData* b, int threshold)
{
  return DifferentShare(FromImageData(a), FromImageData(b), threshold);
}

RGBImage ReadPNG(const std::string& path)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return FromImageData(reader->GetOutput());
}

void WritePNG(const RGBImage& image, const std::string& path)
{
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.Width, image.Height, 1);
  vtkNew<vtkUnsignedCharArray> px;
  px->SetNumberOfComponents(3);
  px->SetNumberOfTuples(static_cast<vtkIdType>(image.Width) * image.Height);
  std::copy(image.Data.begin(), image.Data.end(), px->GetPointer(0));
  data->GetPointData()->SetScalars(px);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  writer->Write();
}

int ClassifyBand(const std::uint8_t* rgb, const std::array<Colour, 4>& colours, double tolerance)
{
  int best = -1;
  double bestDistance = tolerance * tolerance;
  double grey = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    grey += (rgb[c] - 127.5) * (rgb[c] - 127.5);
  }
  bestDistance = std::min(bestDistance, grey);
  for (int b = 0; b < 4; ++b)
  {
    double d = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const double diff = rgb[c] - 255.0 * colours[b][c];
      d += diff * diff;
    }
    if (d < bestDistance)
    {
      bestDistance = d;
      best = b;
    }
  }
  return best;
}

Motion DecodeMotion(const RGBImage& image, int x0, int y0, int x1, int y1,
  const std::array<Colour, 4>& colours, double tolerance)
{
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, image.Width);
  y1 = std::min(y1, image.Height);
  std::vector<int> band(static_cast<size_t>(std::max(0, x1 - x0)) * std::max(0, y1 - y0));
  const int w = x1 - x0;
  for (int y = y0; y < y1; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      band[(y - y0) * w + (x - x0)] = ClassifyBand(image.At(x, y), colours, tolerance);
    }
  }
  double gx = 0.0, gy = 0.0;
  Motion m;
  auto step = [](int a, int b) -> int {
    // Band steps modulo 4: +1 forward, -1 backward, 2 ambiguous (ignored).
    int d = ((b - a) % 4 + 4) % 4;
    return d == 1 ? 1 : (d == 3 ? -1 : 0);
  };
  for (int y = y0; y < y1; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      const int b = band[(y - y0) * w + (x - x0)];
      if (b < 0)
      {
        continue;
      }
      if (x + 1 < x1)
      {
        const int r = band[(y - y0) * w + (x + 1 - x0)];
        if (r >= 0)
        {
          gx += step(b, r);
          ++m.Pairs;
        }
      }
      if (y + 1 < y1)
      {
        const int u = band[(y + 1 - y0) * w + (x - x0)];
        if (u >= 0)
        {
          gy += step(b, u);
          ++m.Pairs;
        }
      }
    }
  }
  m.Angle = std::atan2(gy, gx);
  m.Strength = m.Pairs > 0 ? std::hypot(gx, gy) / m.Pairs : 0.0;
  return m;
}

std::vector<double> BlockMotionAngles(const RGBImage& image, double block,
  const std::array<Colour, 4>& colours, int minPairs, double tolerance)
{
  std::vector<double> angles;
  const int nx = static_cast<int>(image.Width / block + 1e-9);
  const int ny = static_cast<int>(image.Height / block + 1e-9);
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const int x0 = static_cast<int>(std::lround(i * block));
      const int y0 = static_cast<int>(std::lround(j * block));
      const int x1 = static_cast<int>(std::lround((i + 1) * block));
      const int y1 = static_cast<int>(std::lround((j + 1) * block));
      const Motion m = DecodeMotion(image, x0, y0, x1, y1, colours, tolerance);
      if (m.Pairs >= minPairs && m.Strength > 0.0)
      {
        angles.push_back(m.Angle);
      }
    }
  }
  return angles;
}

std::array<double, 5> BandFractions(
  const RGBImage& image, const std::array<Colour, 4>& colours, double tolerance)
{
  std::array<double, 5> f = { 0, 0, 0, 0, 0 };
  const size_t n = static_cast<size_t>(image.Width) * image.Height;
  for (size_t i = 0; i < n; ++i)
  {
    const int b = ClassifyBand(&image.Data[3 * i], colours, tolerance);
    f[b < 0 ? 4 : b] += 1.0;
  }
  for (double& v : f)
  {
    v /= static_cast<double>(std::max<size_t>(n, 1));
  }
  return f;
}

double AngleDifference(double a, double b)
{
  double d = std::fmod(std::abs(a - b), 2.0 * kPi);
  return d > kPi ? 2.0 * kPi - d : d;
}

void PairCorrelation::Add(double u, double v)
{
  this->Sa += u;
  this->Sb += v;
  this->Sab += u * v;
  this->Saa += u * u;
  this->Sbb += v * v;
  ++this->N;
}

double PairCorrelation::Value() const
{
  const double n = this->N, ma = this->Sa / n, mb = this->Sb / n;
  const double cov = this->Sab / n - ma * mb;
  return cov / std::sqrt((this->Saa / n - ma * ma) * (this->Sbb / n - mb * mb));
}

double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return NAN;
  }
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  return values[mid];
}

double MeasurePeriod(
  const RGBImage& image, double angle, const std::array<Colour, 4>& colours, double tolerance)
{
  const double dx = std::cos(angle), dy = std::sin(angle);
  // Lines through the image along (dx, dy), started on a grid of offsets.
  std::vector<double> gaps;
  const double length = std::hypot(image.Width, image.Height);
  for (int k = -20; k <= 20; ++k)
  {
    const double ox = 0.5 * image.Width - dy * k * image.Height / 50.0;
    const double oy = 0.5 * image.Height + dx * k * image.Height / 50.0;
    int previous = -1;
    double lastHit = NAN;
    for (double t = -length; t < length; t += 0.5)
    {
      const int x = static_cast<int>(std::floor(ox + t * dx));
      const int y = static_cast<int>(std::floor(oy + t * dy));
      if (x < 0 || y < 0 || x >= image.Width || y >= image.Height)
      {
        previous = -1;
        lastHit = NAN;
        continue;
      }
      const int b = ClassifyBand(image.At(x, y), colours, tolerance);
      if (b < 0)
      {
        continue;
      }
      if (previous == BandBlack && b == BandDark)
      {
        if (!std::isnan(lastHit))
        {
          gaps.push_back(t - lastHit);
        }
        lastHit = t;
      }
      previous = b;
    }
  }
  return Median(gaps);
}

} // namespace test
} // namespace rap
