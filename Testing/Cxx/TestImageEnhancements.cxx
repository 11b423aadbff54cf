// Image-space enhancements: depth unsharp masking, LIC, the background field
// and its brick tiles, the CIELAB colour turn, on synthetic images with known
// answers.
#include "rapMath.h"
#include "rapImageEnhancements.h"
#include "rapPatterns.h"
#include "rapTestImages.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>
#include <set>

using namespace rap;

namespace
{
constexpr double kPi = rap::Pi;

// A disk of radius r in the middle of a w x h image: mask and a rotation field.
void Disk(int w, int h, double r, cv::Mat& mask, cv::Mat& direction)
{
  mask = cv::Mat::zeros(h, w, CV_8U);
  direction = cv::Mat(h, w, CV_32FC2, cv::Scalar(0.0f, 0.0f));
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const double dx = x + 0.5 - 0.5 * w, dy = y + 0.5 - 0.5 * h;
      const double len = std::hypot(dx, dy);
      if (len < r)
      {
        mask.at<uchar>(y, x) = 255;
        direction.at<cv::Vec2f>(y, x) =
          len > 0 ? cv::Vec2f(-dy / len, dx / len) : cv::Vec2f(1.0f, 0.0f);
      }
    }
  }
}

double Correlation(const cv::Mat& a, int dx, int dy, const cv::Mat& mask)
{
  rap::test::PairCorrelation correlation;
  for (int y = 10; y + dy < a.rows - 10; ++y)
  {
    for (int x = 10; x + dx < a.cols - 10; ++x)
    {
      if (!mask.at<uchar>(y, x) || !mask.at<uchar>(y + dy, x + dx))
      {
        continue;
      }
      correlation.Add(a.at<float>(y, x), a.at<float>(y + dy, x + dx));
    }
  }
  return correlation.Value();
}
}

TEST(ImageEnhancements, UnsharpMaskDarkensOnlyTheFarSideOfDepthEdges)
{
  const int w = 120, h = 100;
  cv::Mat rgb(h, w, CV_8UC3, cv::Scalar(200, 200, 200));
  cv::Mat depth(h, w, CV_32F, cv::Scalar(1.0f)), mask = cv::Mat::zeros(h, w, CV_8U);
  const cv::Rect square(40, 30, 40, 40);
  depth(square).setTo(0.5f);
  mask(square).setTo(255);
  DepthUnsharpMask(rgb, depth, mask, 4.0, 0.7, SequentialFor);
  // The surface (near side) is untouched; the background just outside it is
  // darker; far from the edge nothing changes.
  for (int y = 30; y < 70; ++y)
  {
    for (int x = 40; x < 80; ++x)
    {
      ASSERT_EQ(rgb.at<cv::Vec3b>(y, x)[0], 200);
    }
  }
  EXPECT_LT(rgb.at<cv::Vec3b>(50, 38)[0], 170);
  EXPECT_LT(rgb.at<cv::Vec3b>(28, 60)[1], 170);
  EXPECT_EQ(rgb.at<cv::Vec3b>(50, 5)[2], 200);
  EXPECT_EQ(rgb.at<cv::Vec3b>(95, 60)[0], 200);
  // Darker closer to the edge.
  EXPECT_LT(rgb.at<cv::Vec3b>(50, 38)[0], rgb.at<cv::Vec3b>(50, 30)[0]);
}

TEST(ImageEnhancements, LICStreaksFollowTheField)
{
  const int w = 160, h = 120;
  cv::Mat mask(h, w, CV_8U, cv::Scalar(255));
  for (double angle : { 0.0, 0.5 * kPi })
  {
    cv::Mat direction(h, w, CV_32FC2,
      cv::Scalar(static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle))));
    const cv::Mat lic = LineIntegralConvolution(direction, mask, 10, 7u, SequentialFor);
    const double along = angle == 0.0 ? Correlation(lic, 4, 0, mask) : Correlation(lic, 0, 4, mask);
    const double across = angle == 0.0 ? Correlation(lic, 0, 4, mask) : Correlation(lic, 4, 0, mask);
    EXPECT_GT(along, 0.6) << angle;
    EXPECT_LT(std::abs(across), 0.15) << angle;
    cv::Scalar mean, stddev;
    cv::meanStdDev(lic, mean, stddev, mask);
    EXPECT_NEAR(mean[0], 0.5, 0.02);
    EXPECT_NEAR(stddev[0], 0.18, 0.02);
  }
  // Off the surface the LIC image stays neutral.
  cv::Mat direction(h, w, CV_32FC2, cv::Scalar(1.0f, 0.0f));
  cv::Mat half = cv::Mat::zeros(h, w, CV_8U);
  half(cv::Rect(0, 0, w / 2, h)).setTo(255);
  const cv::Mat lic = LineIntegralConvolution(direction, half, 10, 7u, SequentialFor);
  EXPECT_EQ(lic.at<float>(60, 150), 0.5f);
}

TEST(ImageEnhancements, BackgroundFlowsAgainstTheSurfaceAtTheSilhouette)
{
  const int w = 200, h = 160;
  cv::Mat mask, direction;
  Disk(w, h, 40.0, mask, direction);
  const cv::Mat field = BackgroundField(direction, mask, 4);
  int checked = 0;
  for (int k = 0; k < 64; ++k)
  {
    const double a = 2.0 * kPi * k / 64;
    // Just outside the outline, and the surface just inside it.
    const int xo = static_cast<int>(0.5 * w + 48.0 * std::cos(a));
    const int yo = static_cast<int>(0.5 * h + 48.0 * std::sin(a));
    const int xi = static_cast<int>(0.5 * w + 36.0 * std::cos(a));
    const int yi = static_cast<int>(0.5 * h + 36.0 * std::sin(a));
    const cv::Vec2f out = field.at<cv::Vec2f>(yo, xo);
    const cv::Vec2f in = direction.at<cv::Vec2f>(yi, xi);
    EXPECT_NEAR(std::sqrt(out.dot(out)), 1.0, 1e-4);
    EXPECT_LT(out.dot(in), -0.9) << "angle " << a;
    ++checked;
  }
  EXPECT_EQ(checked, 64);
  // The surface keeps its own directions; with no surface at all, +x.
  EXPECT_EQ(field.at<cv::Vec2f>(80, 110), direction.at<cv::Vec2f>(80, 110));
  const cv::Mat none =
    BackgroundField(cv::Mat(h, w, CV_32FC2, cv::Scalar(0, 0)), cv::Mat::zeros(h, w, CV_8U), 4);
  EXPECT_EQ(none.at<cv::Vec2f>(10, 10), cv::Vec2f(1.0f, 0.0f));
}

namespace
{
// The volume BrickTiles reads: slices tiles of tile x tile RGBA, slice k at 2 pi k / slices.
std::vector<std::uint8_t> PatternSlices(const PatternStyle& style, int tile, int slices)
{
  std::vector<std::uint8_t> patterns;
  for (int k = 0; k < slices; ++k)
  {
    std::vector<std::uint8_t> one;
    RasterizePattern(style, 2.0 * kPi * k / slices, tile, one);
    patterns.insert(patterns.end(), one.begin(), one.end());
  }
  return patterns;
}
}

TEST(ImageEnhancements, BackgroundSolutionUpsamplesAsCvResizeDoes)
{
  // A size that is not a multiple of the cells, so the last cells are cut.
  const int w = 203, h = 157, cell = 8;
  cv::Mat mask, direction;
  Disk(w, h, 45.0, mask, direction);
  const BackgroundSolution solution(direction, mask, cell, {}, CurveSense::Aligned);
  const cv::Mat& coarse = solution.GetCoarse();
  ASSERT_EQ(coarse.cols, (w + cell - 1) / cell);
  ASSERT_EQ(coarse.rows, (h + cell - 1) / cell);
  // The reference: the whole field upsampled by OpenCV, cut, made unit.
  cv::Mat up;
  cv::resize(coarse, up, cv::Size(coarse.cols * cell, coarse.rows * cell), 0, 0, cv::INTER_LINEAR);
  const cv::Mat field = solution.Field(SequentialFor);
  double worst = 0.0;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const cv::Vec2f at = solution.At(x, y);
      ASSERT_EQ(field.at<cv::Vec2f>(y, x), at);
      if (mask.at<uchar>(y, x))
      {
        ASSERT_EQ(at, direction.at<cv::Vec2f>(y, x));
        continue;
      }
      const cv::Vec2f u = up.at<cv::Vec2f>(y, x);
      const cv::Vec2f r = u / std::sqrt(u.dot(u));
      worst = std::max(worst, static_cast<double>(cv::norm(r - at)));
    }
  }
  EXPECT_LT(worst, 1e-6); // float rounding only
  // BrickTiles reads the solution at the bricks' pixels as it reads the full field.
  PatternStyle style;
  const int tile = 32, slices = 36;
  const std::vector<std::uint8_t> patterns = PatternSlices(style, tile, slices);
  cv::Mat fromField(h, w, CV_8UC3, cv::Scalar(0, 0, 0)), fromSolution = fromField.clone();
  BrickTiles(fromField, mask, field, 24.0, patterns, tile, slices, SequentialFor);
  BrickTiles(fromSolution, mask, solution, 24.0, patterns, tile, slices, SequentialFor);
  EXPECT_EQ(cv::norm(fromField, fromSolution, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::countNonZero(fromField.reshape(1)), 0);
}

TEST(ImageEnhancements, BrickTilesMoveAlongTheBackgroundField)
{
  PatternStyle style;
  style.Type = PatternType::Circle;
  const int tile = 32, slices = 36;
  const std::vector<std::uint8_t> patterns = PatternSlices(style, tile, slices);
  const int w = 240, h = 192;
  for (double degrees : { 0.0, 90.0, 200.0 })
  {
    const double a = degrees * kPi / 180.0;
    cv::Mat rgb(h, w, CV_8UC3, cv::Scalar(128, 128, 128));
    cv::Mat field(h, w, CV_32FC2,
      cv::Scalar(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a))));
    BrickTiles(rgb, cv::Mat::zeros(h, w, CV_8U), field, 24.0, patterns, tile, slices, SequentialFor);
    test::RGBImage image;
    image.Width = w;
    image.Height = h;
    image.Data.assign(rgb.data, rgb.data + rgb.total() * 3);
    const test::Motion m = test::DecodeMotion(image, 0, 0, w, h, style.Colours);
    EXPECT_LT(test::AngleDifference(m.Angle, a), 5.0 * kPi / 180.0) << degrees;
  }
  // Bricks: odd rows are shifted by half a tile. With a field along +x the
  // tiles' black crescents sit at the same x within a row, half a tile apart
  // between rows.
  cv::Mat rgb(h, w, CV_8UC3, cv::Scalar(128, 128, 128));
  BrickTiles(rgb, cv::Mat::zeros(h, w, CV_8U),
    cv::Mat(h, w, CV_32FC2, cv::Scalar(1.0f, 0.0f)), 24.0, patterns, tile, slices, SequentialFor);
  auto firstBlack = [&](int y) {
    for (int x = 0; x < w; ++x)
    {
      const cv::Vec3b p = rgb.at<cv::Vec3b>(y, x);
      if (p[0] < 20 && p[1] < 20 && p[2] < 20)
      {
        return x;
      }
    }
    return -1;
  };
  const int even = firstBlack(12), odd = firstBlack(36);
  ASSERT_GE(even, 0);
  ASSERT_GE(odd, 0);
  EXPECT_EQ(std::abs(even - odd) % 24, 12);
  // Masked (surface) pixels are left alone.
  cv::Mat keep(h, w, CV_8UC3, cv::Scalar(1, 2, 3));
  BrickTiles(keep, cv::Mat(h, w, CV_8U, cv::Scalar(255)),
    cv::Mat(h, w, CV_32FC2, cv::Scalar(1.0f, 0.0f)), 24.0, patterns, tile, slices, SequentialFor);
  EXPECT_EQ(keep.at<cv::Vec3b>(50, 50), cv::Vec3b(1, 2, 3));
}

TEST(ImageEnhancements, LabRoundTripsAndChromaTurnsKeepLStarAndTurnTheHue)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int i = 0; i < 200; ++i)
  {
    const cv::Vec3d c(uni(rng), uni(rng), uni(rng));
    // The standard's 7-digit matrices invert each other to about 1e-6.
    EXPECT_LT(cv::norm(LabToSRGB(SRGBToLab(c)) - c), 1e-5);
    EXPECT_LT(cv::norm(TurnChroma(c, 0.0) - c), 1e-5);
    const double turn = (uni(rng) - 0.5) * kPi;
    const cv::Vec3d before = SRGBToLab(c), after = SRGBToLab(TurnChroma(c, turn));
    EXPECT_NEAR(before[0], after[0], 1e-4);
    const double chroma = std::hypot(before[1], before[2]);
    EXPECT_LE(std::hypot(after[1], after[2]), chroma + 1e-4);
    if (std::hypot(after[1], after[2]) > 2.0)
    {
      const double hue = std::atan2(after[2], after[1]) - std::atan2(before[2], before[1]);
      EXPECT_NEAR(std::remainder(hue - turn, 2.0 * kPi), 0.0, 1e-3) << i;
    }
  }
  // The RAP colours' L* (what the illusion needs) in CIELAB: black 0, white 100.
  EXPECT_NEAR(SRGBToLab(cv::Vec3d(0, 0, 0))[0], 0.0, 1e-9);
  EXPECT_NEAR(SRGBToLab(cv::Vec3d(1, 1, 1))[0], 100.0, 1e-3);
}

TEST(ImageEnhancements, BricksHaveSixNeighboursAndTakeConsistentSigns)
{
  const BrickLayout layout(200, 150, 20.0);
  std::vector<int> count(layout.GetNumberOfBricks(), 0);
  std::set<std::pair<int, int>> seen;
  for (const auto& pair : layout.Neighbours())
  {
    ASSERT_LT(pair.first, pair.second);
    EXPECT_TRUE(seen.insert(pair).second);
    const double d = cv::norm(layout.Centre(pair.first) - layout.Centre(pair.second));
    EXPECT_NEAR(d, pair.first + 1 == pair.second ? 20.0 : std::hypot(10.0, 20.0), 1e-9);
    ++count[pair.first];
    ++count[pair.second];
  }
  // Bricks away from the layout's edge: two in their row, two above, two below.
  for (int b = 0; b < layout.GetNumberOfBricks(); ++b)
  {
    const int r = layout.RowOf(b);
    if (r > 0 && r + 1 < layout.GetNumberOfRows() && b > layout.RowBegin(r) + 1 &&
      b + 2 < layout.RowBegin(r + 1))
    {
      EXPECT_EQ(count[b], 6) << b;
    }
  }
  // A line field along x with random signs: one sign everywhere after
  // OrientBricks, and opposite signs inside a closed curve.
  std::mt19937 rng(2);
  std::vector<cv::Vec2f> axes(layout.GetNumberOfBricks());
  for (cv::Vec2f& a : axes)
  {
    a = cv::Vec2f(rng() % 2 ? 1.0f : -1.0f, 0.0f);
  }
  std::vector<cv::Vec2f> free = axes;
  OrientBricks(layout, free, {});
  for (const cv::Vec2f& a : free)
  {
    EXPECT_EQ(a[0], free[0][0]);
  }
  // (No brick centre lies on the box: they sit at multiples of 10.)
  const Polyline2f box = { { 65, 45 }, { 145, 45 }, { 145, 115 }, { 65, 115 }, { 65, 45 } };
  OrientBricks(layout, axes, { box });
  for (int b = 0; b < layout.GetNumberOfBricks(); ++b)
  {
    const cv::Point2d c = layout.Centre(b);
    const bool inside = c.x > 65 && c.x < 145 && c.y > 45 && c.y < 115;
    EXPECT_EQ(axes[b][0], inside ? -axes[0][0] : axes[0][0]) << b;
  }
}
