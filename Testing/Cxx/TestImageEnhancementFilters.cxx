// The image-space enhancements as VTK filters: vtkImageBackgroundFlow (the
// background runs against the surface at the silhouette and follows the
// curves near them), vtkImageDepthUnsharpMask and vtkImageGoochTone, each
// checked against the cores vtkRAPIllusion calls and against what it must do.
#include "rapMath.h"
#include "rapImageEnhancements.h"
#include "rapPatterns.h"
#include "rapTestFields.h"
#include "rapTestImages.h"
#include "rapTestMessages.h"
#include "vtkImageBackgroundFlow.h"
#include "vtkImageDepthUnsharpMask.h"
#include "vtkImageGoochTone.h"
#include "vtkImageRAPTexture.h"
#include "vtkRAPPatternSource.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstring>

using namespace rap::test;

namespace
{
constexpr double kPi = rap::Pi;
constexpr double kDegree = kPi / 180.0;
constexpr int kW = 320, kH = 240;
constexpr double kRadius = 60.0;

/** A vtkImageData holding a copy of a matrix as its active scalars. */
vtkSmartPointer<vtkImageData> ToImage(const cv::Mat& m)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(m.cols, m.rows, 1);
  image->AllocateScalars(m.depth() == CV_8U ? VTK_UNSIGNED_CHAR : VTK_FLOAT, m.channels());
  std::memcpy(image->GetScalarPointer(), m.data, m.total() * m.elemSize());
  return image;
}

cv::Mat ToMat(vtkImageData* image, int type)
{
  int dims[3];
  image->GetDimensions(dims);
  return cv::Mat(dims[1], dims[0], type, image->GetScalarPointer()).clone();
}

/** A disk of kRadius turning counter-clockwise in the middle of a grey kW x kH picture. */
struct Scene
{
  cv::Mat Picture, Mask, Direction, Depth;
  Scene()
    : Picture(kH, kW, CV_8UC3, cv::Scalar(128, 128, 128))
    , Mask(cv::Mat::zeros(kH, kW, CV_8U))
    , Direction(kH, kW, CV_32FC2, cv::Scalar(0, 0))
    , Depth(kH, kW, CV_32F, cv::Scalar(1.0f))
  {
    for (int y = 0; y < kH; ++y)
    {
      for (int x = 0; x < kW; ++x)
      {
        const double dx = x + 0.5 - 0.5 * kW, dy = y + 0.5 - 0.5 * kH, r = std::hypot(dx, dy);
        if (r < kRadius)
        {
          Mask.at<uchar>(y, x) = 255;
          Direction.at<cv::Vec2f>(y, x) = r > 0 ? cv::Vec2f(-dy / r, dx / r) : cv::Vec2f(1, 0);
          Picture.at<cv::Vec3b>(y, x) = cv::Vec3b(10, 200, 10);
          Depth.at<float>(y, x) = 0.4f + 0.2f * static_cast<float>(r / kRadius);
        }
      }
    }
  }
};

vtkSmartPointer<vtkPolyData> Line(double x0, double y0, double x1, double y1)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(x0, y0, 0.0);
  points->InsertNextPoint(x1, y1, 0.0);
  vtkNew<vtkCellArray> lines;
  const vtkIdType ids[2] = { 0, 1 };
  lines->InsertNextCell(2, ids);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  return poly;
}

struct Background
{
  cv::Mat Picture; ///< CV_8UC3
  cv::Mat Field;   ///< CV_32FC2
};

Background RunBackground(const Scene& s, vtkPolyData* curves, double rapSize,
  const std::function<void(vtkImageBackgroundFlow*)>& configure = {})
{
  vtkNew<vtkImageBackgroundFlow> flow;
  flow->SetInputData(0, ToImage(s.Picture));
  flow->SetInputData(1, ToImage(s.Mask));
  flow->SetInputData(2, ToImage(s.Direction));
  if (curves)
  {
    flow->SetCurvesData(curves);
  }
  flow->SetRAPSize(rapSize);
  flow->OutputFieldOn();
  if (configure)
  {
    configure(flow);
  }
  flow->Update();
  vtkImageData* out = flow->GetOutput();
  Background b;
  b.Picture = ToMat(out, CV_8UC3);
  vtkDataArray* field = out->GetPointData()->GetArray("BackgroundDirection");
  EXPECT_NE(field, nullptr);
  b.Field = cv::Mat(kH, kW, CV_32FC2, field->GetVoidPointer(0)).clone();
  return b;
}

RGBImage ToRGB(const cv::Mat& rgb)
{
  RGBImage image;
  image.Width = rgb.cols;
  image.Height = rgb.rows;
  image.Data.assign(rgb.data, rgb.data + rgb.total() * 3);
  return image;
}

std::array<rap::Colour, 4> BackgroundColours()
{
  vtkNew<vtkImageBackgroundFlow> flow;
  rap::PatternStyle style;
  flow->GetPatternSource()->GetStyle(style);
  return style.Colours;
}
}

TEST(ImageBackgroundFlow, IsTheIllusionsBackgroundAndRunsAgainstTheSurface)
{
  const Scene s;
  const Background b = RunBackground(s, nullptr, 24.0);
  // The same pixels as vtkRAPIllusion's calls of the cores.
  vtkNew<vtkRAPPatternSource> patterns;
  patterns->SetDarkColor(210 / 255.0, 75 / 255.0, 60 / 255.0);
  patterns->SetLightColor(110 / 255.0, 215 / 255.0, 215 / 255.0);
  patterns->Update();
  const auto* texels = static_cast<const std::uint8_t*>(patterns->GetOutput()->GetScalarPointer());
  const std::vector<std::uint8_t> slices(texels, texels + 64 * 64 * 36 * 4);
  cv::Mat expected = s.Picture.clone();
  rap::BrickTiles(
    expected, s.Mask, rap::BackgroundField(s.Direction, s.Mask, 8), 24.0, slices, 64, 36, rap::SequentialFor);
  EXPECT_EQ(cv::norm(expected, b.Picture, cv::NORM_INF), 0.0);

  // Decoded: the bricks just outside the silhouette run against the surface
  // next to them (the disk turns counter-clockwise: outside, clockwise).
  std::vector<double> errors;
  for (const BrickMotion& m : DecodeBricks(ToRGB(b.Picture), 24.0, BackgroundColours()))
  {
    const double dx = m.X - 0.5 * kW, dy = m.Y - 0.5 * kH, r = std::hypot(dx, dy);
    if (r - 12.0 * std::sqrt(2.0) > kRadius && r < kRadius + 40.0)
    {
      const double against = std::atan2(-dx, dy); // -(-dy, dx)
      errors.push_back(AngleDifference(m.Decoded.Angle, against));
    }
  }
  ASSERT_GT(errors.size(), 10u);
  EXPECT_LT(Median(errors), 20.0 * kDegree);
  EXPECT_LT(*std::max_element(errors.begin(), errors.end()), 60.0 * kDegree);
  // The surface keeps its pixels.
  EXPECT_EQ(b.Picture.at<cv::Vec3b>(120, 160), cv::Vec3b(10, 200, 10));
  // A depth image instead of the mask marks the same surface.
  const Background depth = RunBackground(s, nullptr, 24.0, [&](vtkImageBackgroundFlow* flow) {
    flow->SetInputData(1, ToImage(s.Depth));
    flow->SetSurfaceModeToDepth();
  });
  EXPECT_EQ(cv::norm(depth.Picture, b.Picture, cv::NORM_INF), 0.0);
}

TEST(ImageBackgroundFlow, SalientCurvesSteerTheBackgroundNearThem)
{
  // Left of the disk the background runs up (against the disk's downward
  // motion there). A horizontal curve in that background turns it along x
  // near the curve, and leaves the far side of the picture alone.
  const Scene s;
  const auto curve = Line(8.0, 120.0, 72.0, 120.0);
  const Background plain = RunBackground(s, nullptr, 16.0);
  const Background steered = RunBackground(s, curve, 16.0);
  for (int x = 12; x <= 68; x += 4)
  {
    for (int y : { 117, 120, 123 })
    {
      const cv::Vec2f f0 = plain.Field.at<cv::Vec2f>(y, x), f1 = steered.Field.at<cv::Vec2f>(y, x);
      EXPECT_LT(std::abs(f0[0]), 0.5) << x << " " << y;
      EXPECT_GT(std::abs(f1[0]), 0.9) << x << " " << y;
    }
  }
  const cv::Vec2f far0 = plain.Field.at<cv::Vec2f>(120, 300),
                  far1 = steered.Field.at<cv::Vec2f>(120, 300);
  EXPECT_GT(far0.dot(far1), std::cos(10.0 * kDegree));
  // The bricks on the curve show it: decoded along x.
  int onCurve = 0;
  for (const BrickMotion& m : DecodeBricks(ToRGB(steered.Picture), 16.0, BackgroundColours()))
  {
    if (std::abs(m.Y - 120.0) < 8.0 && m.X > 16.0 && m.X < 64.0)
    {
      const double e = AngleDifference(m.Decoded.Angle, 0.0);
      EXPECT_LT(std::min(e, kPi - e), 20.0 * kDegree) << m.X;
      ++onCurve;
    }
  }
  EXPECT_GE(onCurve, 2);
  // AS_GIVEN: the curve's point order is its sense.
  for (int order : { 1, -1 })
  {
    const auto given = order > 0 ? curve : Line(72.0, 120.0, 8.0, 120.0);
    const Background b = RunBackground(
      s, given, 16.0, [](vtkImageBackgroundFlow* flow) { flow->SetCurveSenseToAsGiven(); });
    EXPECT_GT(order * b.Field.at<cv::Vec2f>(120, 40)[0], 0.9) << order;
  }
}

TEST(ImageBackgroundFlow, BadInputGivesAnErrorAndNoOutput)
{
  const Scene s;
  auto run = [&](vtkImageData* picture, vtkImageData* surface, vtkImageData* direction,
               const char* reason) {
    vtkNew<vtkImageBackgroundFlow> flow;
    MessageLog log(flow);
    flow->SetInputData(0, picture);
    flow->SetInputData(1, surface);
    flow->SetInputData(2, direction);
    flow->Update();
    EXPECT_TRUE(log.HasError("vtkImageBackgroundFlow")) << log.Errors;
    EXPECT_TRUE(log.HasError(reason)) << reason << ": " << log.Errors;
    EXPECT_EQ(flow->GetOutput()->GetNumberOfPoints(), 0) << reason;
  };
  const auto picture = ToImage(s.Picture), mask = ToImage(s.Mask), direction = ToImage(s.Direction);
  run(ToImage(cv::Mat(kH, kW, CV_32FC3, cv::Scalar(0.5, 0.5, 0.5))), mask, direction,
    "must be unsigned char RGB or RGBA");
  run(picture, ToImage(s.Mask(cv::Rect(0, 0, 100, 100)).clone()), direction,
    "the surface image (input 1) has 100 x 100 points; it must match the 320 x 240 image");
  run(picture, mask, ToImage(cv::Mat(kH, kW, CV_32FC4, cv::Scalar(1, 0, 0, 1))),
    "the direction image (input 2): it has a tensor's components");
  cv::Mat nan = s.Direction.clone();
  nan.at<cv::Vec2f>(1, 2) = cv::Vec2f(NAN, 0.0f);
  run(picture, mask, ToImage(nan), "NaN or infinite values (first at point 322)");
}

TEST(ImageDepthUnsharpMask, IsTheIllusionsHaloAndKeepsAlpha)
{
  const Scene s;
  cv::Mat rgba;
  cv::cvtColor(s.Picture, rgba, cv::COLOR_RGB2RGBA);
  rgba.forEach<cv::Vec4b>([](cv::Vec4b& p, const int*) { p[3] = 33; });
  vtkNew<vtkImageDepthUnsharpMask> unsharp;
  unsharp->SetInputData(0, ToImage(rgba));
  unsharp->SetInputData(1, ToImage(s.Depth));
  unsharp->SetStandardDeviation(6.0);
  unsharp->Update();
  const cv::Mat out = ToMat(unsharp->GetOutput(), CV_8UC4);
  cv::Mat expected = s.Picture.clone();
  rap::DepthUnsharpMask(expected, s.Depth, s.Mask, 6.0, 1.0, rap::SequentialFor);
  cv::Mat rgb, alpha;
  cv::cvtColor(out, rgb, cv::COLOR_RGBA2RGB);
  cv::extractChannel(out, alpha, 3);
  EXPECT_EQ(cv::norm(expected, rgb, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::countNonZero(alpha != 33), 0);
  // The halo: darker just outside the disk, untouched far away and on the disk.
  EXPECT_LT(rgb.at<cv::Vec3b>(120, 160 - 64)[0], 118);
  EXPECT_EQ(rgb.at<cv::Vec3b>(10, 10)[0], 128);
  EXPECT_EQ(rgb.at<cv::Vec3b>(120, 160), cv::Vec3b(10, 200, 10));

  cv::Mat nan = s.Depth.clone();
  nan.at<float>(0, 5) = NAN;
  unsharp->SetInputData(1, ToImage(nan));
  MessageLog log(unsharp);
  unsharp->Update();
  EXPECT_TRUE(log.HasError("the depth image (input 1): the array")) << log.Errors;
  EXPECT_TRUE(log.HasError("NaN or infinite values (first at point 5)")) << log.Errors;
  EXPECT_EQ(unsharp->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(ImageGoochTone, TurnsTheLightBandsChromaAndKeepsEveryLStar)
{
  // Columns of the four band colours; the intensity rises from 0 to 1 up the rows.
  const rap::PatternStyle style;
  const int w = 8, h = 21;
  cv::Mat picture(h, w, CV_8UC3), intensity(h, w, CV_32F);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const rap::Colour& c = style.Colours[x / 2];
      picture.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(std::lround(255 * c[0])),
        static_cast<uchar>(std::lround(255 * c[1])), static_cast<uchar>(std::lround(255 * c[2])));
      intensity.at<float>(y, x) = static_cast<float>(y) / (h - 1);
    }
  }
  vtkNew<vtkImageGoochTone> gooch;
  gooch->SetInputData(0, ToImage(picture));
  gooch->SetInputData(1, ToImage(intensity));
  gooch->Update();
  const cv::Mat out = ToMat(gooch->GetOutput(), CV_8UC3);
  auto lab = [](const cv::Vec3b& p) { return rap::SRGBToLab(cv::Vec3d(p[0], p[1], p[2]) / 255.0); };
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const cv::Vec3b before = picture.at<cv::Vec3b>(y, x), after = out.at<cv::Vec3b>(y, x);
      if (x / 2 != rap::BandLight)
      {
        EXPECT_EQ(before, after) << x << " " << y;
        continue;
      }
      const cv::Vec3d a = lab(before), b = lab(after);
      EXPECT_NEAR(a[0], b[0], 0.6) << "L* at row " << y;
      const double turn = 35.0 * kDegree * (1.0 - 2.0 * y / (h - 1.0));
      const double hue = std::atan2(b[2], b[1]) - std::atan2(a[2], a[1]);
      EXPECT_NEAR(std::remainder(hue - turn, 2.0 * kPi), 0.0, 1.5 * kDegree) << "row " << y;
    }
  }
  // Lit: towards warm (red grows), shadowed: towards cool (red falls).
  const cv::Vec3b yellow = picture.at<cv::Vec3b>(0, 6);
  EXPECT_GT(out.at<cv::Vec3b>(h - 1, 6)[0], yellow[0]);
  EXPECT_LT(out.at<cv::Vec3b>(0, 6)[0], yellow[0]);
}

TEST(ImageGoochTone, KeepsTheIllusionOfARAPTexture)
{
  // vtkImageRAPTexture's RGBA output names the light band in alpha; after the
  // tone step the decoded motion is still the field's.
  const auto field =
    FieldImage(192, 192, 1.0, 1.0, 2, AlongAngle([](double, double) { return 0.5; }, 2));
  vtkNew<vtkImageRAPTexture> texture;
  texture->SetInputData(field);
  texture->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Field");
  texture->OutputAlphaOn();
  cv::Mat ramp(192, 192, CV_8U);
  for (int y = 0; y < 192; ++y)
  {
    ramp.row(y).setTo(y * 255 / 191);
  }
  vtkNew<vtkImageGoochTone> gooch;
  gooch->SetInputConnection(0, texture->GetOutputPort());
  gooch->SetInputData(1, ToImage(ramp));
  gooch->Update();
  const cv::Mat before = ToMat(texture->GetOutput(), CV_8UC4);
  const cv::Mat after = ToMat(gooch->GetOutput(), CV_8UC4);
  int changed = 0, wrong = 0;
  for (int y = 0; y < 192; ++y)
  {
    for (int x = 0; x < 192; ++x)
    {
      const bool light = before.at<cv::Vec4b>(y, x)[3] == 191;
      const bool differs = before.at<cv::Vec4b>(y, x) != after.at<cv::Vec4b>(y, x);
      changed += light && differs;
      wrong += !light && differs;
    }
  }
  EXPECT_GT(changed, 5000);
  EXPECT_EQ(wrong, 0);
  cv::Mat rgb;
  cv::cvtColor(after, rgb, cv::COLOR_RGBA2RGB);
  std::vector<double> errors;
  for (const BrickMotion& m : DecodeBricks(ToRGB(rgb), 32.0, rap::PatternStyle().Colours))
  {
    errors.push_back(AngleDifference(m.Decoded.Angle, 0.5));
  }
  ASSERT_GT(errors.size(), 10u);
  EXPECT_LT(Median(errors), 5.0 * kDegree);
}
