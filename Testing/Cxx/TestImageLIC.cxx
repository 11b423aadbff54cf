// vtkImageLIC and vtkImageRAPLICBlend: LIC streaks run along the field and
// not across it, a circular field gives circles, the noise input and the
// contrast modes do what they say, the filter reproduces vtkRAPIllusion's
// LIC, and the blend multiplies by the LIC intensity.
#include "rapImageEnhancements.h"
#include "rapMath.h"
#include "rapTestFields.h"
#include "rapTestImages.h"
#include "rapTestMessages.h"
#include "vtkImageLIC.h"
#include "vtkImageRAPLICBlend.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace rap::test;

namespace
{
constexpr double kPi = rap::Pi;
constexpr double kDegree = kPi / 180.0;

/** A one-component float image's values with bilinear look-up. */
struct Plane
{
  int Width = 0, Height = 0;
  std::vector<double> Values;
  double At(int x, int y) const { return this->Values[static_cast<size_t>(y) * this->Width + x]; }
  double Sample(double x, double y) const
  {
    const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
    const double fx = x - i, fy = y - j;
    return (1 - fy) * ((1 - fx) * this->At(i, j) + fx * this->At(i + 1, j)) +
      fy * ((1 - fx) * this->At(i, j + 1) + fx * this->At(i + 1, j + 1));
  }
};

Plane ToPlane(vtkImageData* image)
{
  Plane p;
  int dims[3];
  image->GetDimensions(dims);
  p.Width = dims[0];
  p.Height = dims[1];
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    p.Values.push_back(scalars->GetComponent(i, 0));
  }
  return p;
}

Plane LIC(vtkImageData* field, const std::function<void(vtkImageLIC*)>& configure = {})
{
  vtkNew<vtkImageLIC> lic;
  lic->SetInputData(field);
  lic->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Field");
  if (configure)
  {
    configure(lic);
  }
  lic->Update();
  return ToPlane(lic->GetOutput());
}

/**
 * Correlation of the LIC with itself displaced by lag pixels along
 * direction(x, y) (a unit vector), over the pixels that pass keep.
 */
double Correlation(const Plane& p, double lag,
  const std::function<std::array<double, 2>(double, double)>& direction,
  const std::function<bool(int, int)>& keep)
{
  rap::test::PairCorrelation correlation;
  for (int y = 20; y < p.Height - 20; ++y)
  {
    for (int x = 20; x < p.Width - 20; ++x)
    {
      if (!keep(x, y))
      {
        continue;
      }
      const auto d = direction(x, y);
      const double sx = x + lag * d[0], sy = y + lag * d[1];
      if (sx < 0.0 || sy < 0.0 || sx > p.Width - 2.0 || sy > p.Height - 2.0)
      {
        continue;
      }
      correlation.Add(p.At(x, y), p.Sample(sx, sy));
    }
  }
  return correlation.Value();
}

/** Lag (pixels, interpolated) at which the correlation along direction falls to 1/2. */
double CorrelationLength(
  const Plane& p, const std::function<std::array<double, 2>(double, double)>& direction)
{
  const auto all = [](int, int) { return true; };
  double previous = 1.0;
  for (double lag = 0.25; lag < 60.0; lag += 0.25)
  {
    const double c = Correlation(p, lag, direction, all);
    if (c < 0.5)
    {
      return lag - 0.25 + 0.25 * (previous - 0.5) / (previous - c);
    }
    previous = c;
  }
  return 60.0;
}

std::function<std::array<double, 2>(double, double)> Constant(double angle)
{
  return [angle](double, double) {
    return std::array<double, 2>{ std::cos(angle), std::sin(angle) };
  };
}
}

TEST(ImageLIC, CorrelatesAlongAUniformFieldAndNotAcrossIt)
{
  for (double degrees : { 0.0, 30.0, 90.0 })
  {
    for (int components : { 2, 4 })
    {
      const double a = degrees * kDegree;
      const Plane p = LIC(FieldImage(
        200, 200, 1.0, 1.0, components, AlongAngle([a](double, double) { return a; }, components)));
      const double along = CorrelationLength(p, Constant(a));
      const double across = CorrelationLength(p, Constant(a + 0.5 * kPi));
      // A box kernel of 21 samples: the correlation falls to 1/2 at about 10 pixels along.
      EXPECT_GT(along, 7.0) << degrees;
      EXPECT_GT(along, 4.0 * across) << degrees << " along " << along << " across " << across;
    }
  }
}

TEST(ImageLIC, ACircularFieldGivesCircles)
{
  for (int components : { 3, 9 })
  {
    const auto angle = [](double x, double y) { return std::atan2(x - 128.0, -(y - 128.0)); };
    const Plane p = LIC(FieldImage(256, 256, 1.0, 1.0, components, AlongAngle(angle, components)));
    const auto ring = [](int x, int y) {
      const double r = std::hypot(x - 128.0, y - 128.0);
      return r > 30.0 && r < 100.0;
    };
    const auto tangent = [&](double x, double y) {
      const double a = angle(x, y);
      return std::array<double, 2>{ std::cos(a), std::sin(a) };
    };
    const auto radial = [&](double x, double y) {
      const double a = angle(x, y) - 0.5 * kPi;
      return std::array<double, 2>{ std::cos(a), std::sin(a) };
    };
    const double alongCircles = Correlation(p, 4.0, tangent, ring);
    const double alongRadii = Correlation(p, 4.0, radial, ring);
    EXPECT_GT(alongCircles, 0.5) << components;
    EXPECT_LT(std::abs(alongRadii), 0.15) << components;
  }
}

TEST(ImageLIC, ReproducesTheIllusionsLIC)
{
  // vtkRAPIllusion's input: unit directions on a disk (a rotation), a mask.
  const int w = 160, h = 120;
  cv::Mat direction(h, w, CV_32FC2, cv::Scalar(0, 0)), mask = cv::Mat::zeros(h, w, CV_8U);
  vtkNew<vtkFloatArray> d;
  d->SetName("Direction");
  d->SetNumberOfComponents(2);
  d->SetNumberOfTuples(w * h);
  vtkNew<vtkUnsignedCharArray> m;
  m->SetName("Mask");
  m->SetNumberOfTuples(w * h);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const double dx = x + 0.5 - 0.5 * w, dy = y + 0.5 - 0.5 * h, r = std::hypot(dx, dy);
      const bool in = r < 50.0 && r > 0.0;
      const cv::Vec2f v = in ? cv::Vec2f(-dy / r, dx / r) : cv::Vec2f(0, 0);
      direction.at<cv::Vec2f>(y, x) = v;
      mask.at<uchar>(y, x) = in ? 255 : 0;
      d->SetTuple2(y * w + x, v[0], v[1]);
      m->SetValue(y * w + x, in ? 255 : 0);
    }
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(w, h, 1);
  image->GetPointData()->AddArray(d);
  image->GetPointData()->AddArray(m);
  vtkNew<vtkImageLIC> lic;
  lic->SetInputData(image);
  lic->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Direction");
  lic->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Mask");
  lic->SetHalfLength(10);
  lic->SetSeed(7);
  lic->Update();
  const Plane p = ToPlane(lic->GetOutput());
  const cv::Mat expected = rap::LineIntegralConvolution(direction, mask, 10, 7u, rap::SequentialFor);
  int differ = 0;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      differ += std::abs(p.At(x, y) - expected.at<float>(y, x)) > 1e-6;
    }
  }
  EXPECT_EQ(differ, 0) << "pixels that differ";
  EXPECT_EQ(p.At(5, 5), 0.5); // off the mask
}

TEST(ImageLIC, NoiseInputAndContrastModes)
{
  // A zero field: every streamline stops at once, so the LIC is the noise,
  // here a small noise image repeated over the output.
  const auto zero =
    FieldImage(100, 80, 1.0, 1.0, 2, [](double, double, double* t) { t[0] = t[1] = 0.0; });
  vtkNew<vtkImageData> noise;
  noise->SetDimensions(30, 20, 1);
  noise->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  std::mt19937 rng(3);
  auto* bytes = static_cast<unsigned char*>(noise->GetScalarPointer());
  for (int i = 0; i < 600; ++i)
  {
    bytes[i] = static_cast<unsigned char>(rng() % 256);
  }
  const Plane p = LIC(zero, [&](vtkImageLIC* lic) {
    lic->SetNoiseData(noise);
    lic->SetContrastModeToNone();
  });
  ASSERT_EQ(p.Width, 100);
  for (int y = 0; y < 80; y += 7)
  {
    for (int x = 0; x < 100; x += 3)
    {
      EXPECT_NEAR(p.At(x, y), bytes[(y % 20) * 30 + x % 30] / 255.0, 1e-6) << x << " " << y;
    }
  }
  // Contrast: stretch to mean 0.5 and deviation 0.18; equalise to uniform quartiles.
  const auto field =
    FieldImage(200, 200, 1.0, 1.0, 2, AlongAngle([](double, double) { return 0.3; }, 2));
  const Plane stretched = LIC(field);
  double sum = 0, sum2 = 0;
  for (double v : stretched.Values)
  {
    sum += v;
    sum2 += v * v;
  }
  const double n = static_cast<double>(stretched.Values.size());
  EXPECT_NEAR(sum / n, 0.5, 0.01);
  EXPECT_NEAR(std::sqrt(sum2 / n - sum / n * sum / n), 0.18, 0.01);
  const Plane equalised = LIC(field, [](vtkImageLIC* lic) { lic->SetContrastModeToEqualize(); });
  std::array<double, 4> quartiles = { 0, 0, 0, 0 };
  for (double v : equalised.Values)
  {
    quartiles[std::min(static_cast<int>(v * 4.0), 3)] += 1.0 / n;
  }
  for (double q : quartiles)
  {
    EXPECT_NEAR(q, 0.25, 0.01);
  }
  const Plane none = LIC(field, [](vtkImageLIC* lic) { lic->SetContrastModeToNone(); });
  double lo = 1, hi = 0;
  for (double v : none.Values)
  {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_GT(lo, 0.1); // averaging 21 uniform samples narrows the spread
  EXPECT_LT(hi, 0.9);
  // Unsigned char output: the same picture in 0-255.
  vtkNew<vtkImageLIC> bytesOut;
  bytesOut->SetInputData(field);
  bytesOut->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Field");
  bytesOut->SetOutputScalarTypeToUnsignedChar();
  bytesOut->Update();
  ASSERT_EQ(bytesOut->GetOutput()->GetScalarType(), VTK_UNSIGNED_CHAR);
  const Plane b = ToPlane(bytesOut->GetOutput());
  for (size_t i = 0; i < b.Values.size(); i += 97)
  {
    EXPECT_NEAR(b.Values[i], 255.0 * stretched.Values[i], 0.51);
  }
}

TEST(ImageLIC, BadInputGivesAnErrorAndNoOutput)
{
  const auto good =
    FieldImage(32, 32, 1.0, 1.0, 2, AlongAngle([](double, double) { return 0.0; }, 2));
  auto run = [&](vtkImageData* field, const char* array, const char* reason,
               const std::function<void(vtkImageLIC*)>& configure) {
    vtkNew<vtkImageLIC> lic;
    MessageLog log(lic);
    lic->SetInputData(field);
    lic->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array);
    if (configure)
    {
      configure(lic);
    }
    lic->Update();
    EXPECT_TRUE(log.HasError("vtkImageLIC")) << log.Errors;
    EXPECT_TRUE(log.HasError(reason)) << reason << ": " << log.Errors;
    EXPECT_EQ(lic->GetOutput()->GetNumberOfPoints(), 0) << reason;
  };
  run(good, "Missing", "no point array 'Missing'", {});
  run(FieldImage(16, 16, 1, 1, 1, [](double, double, double* t) { t[0] = 1.0; }), "Field",
    "has 1 components", {});
  run(FieldImage(16, 16, 1, 1, 2, [](double, double, double* t) { t[0] = t[1] = INFINITY; }),
    "Field", "NaN or infinite values (first at point 0)", {});
  run(FieldImage(1, 1, 1, 1, 2, [](double, double, double* t) { t[0] = t[1] = 1.0; }), "Field",
    "at least 2 x 2", {});
  run(FieldImage(8, 8, 1, 0, 2, [](double, double, double* t) { t[0] = t[1] = 1.0; }), "Field",
    "is not positive", {});
  run(good, "Field", "the mask array (input array 1) is not on the input", [](vtkImageLIC* lic) {
    lic->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "NoMask");
  });
  vtkNew<vtkImageData> colourNoise;
  colourNoise->SetDimensions(8, 8, 1);
  colourNoise->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  run(good, "Field", "the noise image (input 1): the array",
    [&](vtkImageLIC* lic) { lic->SetNoiseData(colourNoise); });
}

TEST(ImageRAPLICBlend, MultipliesTheColoursByTheLICIntensity)
{
  vtkNew<vtkImageData> picture;
  picture->SetDimensions(3, 2, 1);
  picture->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* px = static_cast<unsigned char*>(picture->GetScalarPointer());
  for (int i = 0; i < 6; ++i)
  {
    px[4 * i + 0] = 100;
    px[4 * i + 1] = 150;
    px[4 * i + 2] = 200;
    px[4 * i + 3] = 77;
  }
  vtkNew<vtkImageData> lic;
  lic->SetDimensions(3, 2, 1);
  lic->AllocateScalars(VTK_FLOAT, 1);
  const float values[6] = { 0.5f, 1.0f, 0.0f, 0.75f, 0.25f, 0.5f };
  std::copy(values, values + 6, static_cast<float*>(lic->GetScalarPointer()));
  vtkNew<vtkImageRAPLICBlend> blend;
  blend->SetInputData(0, picture);
  blend->SetInputData(1, lic);
  blend->SetBlend(0.4);
  blend->Update();
  auto* out = static_cast<unsigned char*>(blend->GetOutput()->GetScalarPointer());
  for (int i = 0; i < 6; ++i)
  {
    const double f = 0.6 + 0.8 * values[i];
    EXPECT_EQ(out[4 * i + 0], std::min(255L, std::lround(100 * f))) << i;
    EXPECT_EQ(out[4 * i + 1], std::min(255L, std::lround(150 * f))) << i;
    EXPECT_EQ(out[4 * i + 2], std::min(255L, std::lround(200 * f))) << i;
    EXPECT_EQ(out[4 * i + 3], 77) << i; // alpha kept
  }
  // Another size is an error, and the output is empty.
  vtkNew<vtkImageData> small;
  small->SetDimensions(2, 2, 1);
  small->AllocateScalars(VTK_FLOAT, 1);
  blend->SetInputData(1, small);
  MessageLog log(blend);
  blend->Update();
  EXPECT_TRUE(log.HasError("vtkImageRAPLICBlend")) << log.Errors;
  EXPECT_TRUE(log.HasError("the LIC image (input 1) has 2 x 2 points; it must match the 3 x 2"))
    << log.Errors;
  EXPECT_EQ(blend->GetOutput()->GetNumberOfPoints(), 0);
}
