// rap::RasterizePattern and vtkRAPPatternSource: band order, widths, symmetry,
// and the decoded motion direction of every precomputed slice.
#include "rapMath.h"
#include "rapPatterns.h"
#include "rapTestImages.h"
#include "vtkRAPPatternSource.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <sstream>

using namespace rap;

namespace
{
constexpr double kPi = rap::Pi;
const PatternType kTypes[] = { PatternType::Circle, PatternType::Quad, PatternType::NestedQuad,
  PatternType::Diamond };

// Bands met along the motion direction through the tile centre, runs merged.
std::vector<int> CentreLineRuns(const PatternStyle& style, double angle)
{
  std::vector<int> runs;
  for (int i = 0; i < 2000; ++i)
  {
    const double u = -0.5 + (i + 0.5) / 2000.0;
    const int b =
      PatternBand(style, angle, 0.5 + u * std::cos(angle), 0.5 + u * std::sin(angle));
    if (runs.empty() || runs.back() != b)
    {
      runs.push_back(b);
    }
  }
  return runs;
}

test::RGBImage TiledImage(const std::vector<std::uint8_t>& rgba, int size, int repeat)
{
  test::RGBImage image;
  image.Width = image.Height = size * repeat;
  image.Data.resize(static_cast<size_t>(image.Width) * image.Height * 3);
  for (int y = 0; y < image.Height; ++y)
  {
    for (int x = 0; x < image.Width; ++x)
    {
      const std::uint8_t* px = &rgba[((y % size) * size + (x % size)) * 4];
      std::copy(px, px + 3, &image.Data[(static_cast<size_t>(y) * image.Width + x) * 3]);
    }
  }
  return image;
}
}

TEST(Patterns, DefaultColoursFollowTheLuminanceGuidance)
{
  const PatternStyle style;
  const double black = RelativeLuminance(style.Colours[BandBlack]);
  const double dark = RelativeLuminance(style.Colours[BandDark]);
  const double white = RelativeLuminance(style.Colours[BandWhite]);
  const double light = RelativeLuminance(style.Colours[BandLight]);
  EXPECT_NEAR(black, 0.0, 1e-12);
  EXPECT_NEAR(white, 1.0, 1e-12);
  EXPECT_GT(dark, 0.15);
  EXPECT_LT(dark, 0.25);
  EXPECT_GT(light, 0.5);
  EXPECT_LT(light, 0.7);
}

TEST(Patterns, BandsCycleForwardAlongTheMotion)
{
  for (PatternType type : kTypes)
  {
    PatternStyle style;
    style.Type = type;
    for (int k = 0; k < 36; ++k)
    {
      const double angle = 2.0 * kPi * k / 36;
      const std::vector<int> runs = CentreLineRuns(style, angle);
      ASSERT_GE(runs.size(), 4u);
      for (size_t i = 0; i + 1 < runs.size(); ++i)
      {
        EXPECT_EQ((runs[i] + 1) % 4, runs[i + 1])
          << "type " << static_cast<int>(type) << " slice " << k << " run " << i;
      }
      // Every type uses all four bands.
      for (int b = 0; b < 4; ++b)
      {
        EXPECT_NE(std::find(runs.begin(), runs.end(), b), runs.end());
      }
    }
  }
  PatternStyle nested;
  nested.Type = PatternType::NestedQuad;
  EXPECT_EQ(CentreLineRuns(nested, 0.0),
    (std::vector<int>{ BandLight, BandBlack, BandDark, BandWhite, BandLight, BandBlack, BandDark,
      BandWhite, BandLight }));
}

TEST(Patterns, BandWidthsAlongTheCentreLine)
{
  PatternStyle style;
  style.Type = PatternType::Circle;
  style.BandWidths = { 1.0, 2.0, 1.0, 2.0 };
  std::array<int, 4> counts = { 0, 0, 0, 0 };
  const int n = 6000;
  for (int i = 0; i < n; ++i)
  {
    ++counts[PatternBand(style, 0.0, (i + 0.5) / n, 0.5)];
  }
  EXPECT_NEAR(counts[BandBlack] / double(n), 1.0 / 6, 1e-3);
  EXPECT_NEAR(counts[BandDark] / double(n), 2.0 / 6, 1e-3);
  EXPECT_NEAR(counts[BandWhite] / double(n), 1.0 / 6, 1e-3);
  EXPECT_NEAR(counts[BandLight] / double(n), 2.0 / 6, 1e-3);

  style.BandWidths = { 1.0, 1.0, 1.0, 1.0 };
  counts = { 0, 0, 0, 0 };
  for (int i = 0; i < n; ++i)
  {
    ++counts[PatternBand(style, 0.0, (i + 0.5) / n, 0.5)];
  }
  for (int b = 0; b < 4; ++b)
  {
    EXPECT_NEAR(counts[b] / double(n), 0.25, 1e-3);
  }
}

TEST(Patterns, HalfTurnReversesTheMotion)
{
  // All element shapes are centrally symmetric: turning the direction by pi is
  // the point reflection of the tile about its centre.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (PatternType type : kTypes)
  {
    PatternStyle style;
    style.Type = type;
    for (int i = 0; i < 4000; ++i)
    {
      const double a = 2.0 * kPi * uni(rng);
      const double s = uni(rng), t = uni(rng);
      EXPECT_EQ(PatternBand(style, a + kPi, s, t), PatternBand(style, a, 1.0 - s, 1.0 - t));
    }
  }
}

TEST(Patterns, DiamondFootprintHasFourFoldSymmetry)
{
  PatternStyle style;
  style.Type = PatternType::Diamond;
  const double a = 0.3;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(-0.45, 0.45);
  for (int i = 0; i < 4000; ++i)
  {
    const double x = uni(rng), y = uni(rng);
    const bool inside = PatternBand(style, a, 0.5 + x, 0.5 + y) != BandLight;
    const bool turned = PatternBand(style, a, 0.5 - y, 0.5 + x) != BandLight;
    EXPECT_EQ(inside, turned);
  }
}

TEST(Patterns, EverySliceDecodesToItsAngle)
{
  for (PatternType type : kTypes)
  {
    PatternStyle style;
    style.Type = type;
    for (int k = 0; k < 36; ++k)
    {
      const double angle = 2.0 * kPi * k / 36;
      std::vector<std::uint8_t> rgba;
      RasterizePattern(style, angle, 64, rgba);
      const test::RGBImage image = TiledImage(rgba, 64, 3);
      const test::Motion m =
        test::DecodeMotion(image, 0, 0, image.Width, image.Height, style.Colours);
      EXPECT_LT(test::AngleDifference(m.Angle, angle), 5.0 * kPi / 180.0)
        << "type " << static_cast<int>(type) << " slice " << k << " decoded "
        << m.Angle * 180.0 / kPi;
    }
  }
}

TEST(Patterns, AlphaHoldsTheBandPhase)
{
  PatternStyle style;
  std::vector<std::uint8_t> rgba;
  RasterizePattern(style, 0.0, 32, rgba);
  int seen[4] = { 0, 0, 0, 0 };
  for (size_t i = 0; i < rgba.size(); i += 4)
  {
    const int a = rgba[i + 3];
    ASSERT_TRUE(a == 0 || a == 64 || a == 128 || a == 191) << a;
    ++seen[a == 0 ? 0 : (a == 64 ? 1 : (a == 128 ? 2 : 3))];
  }
  for (int b = 0; b < 4; ++b)
  {
    EXPECT_GT(seen[b], 0);
  }
  style.UseLightBackground = false;
  RasterizePattern(style, 0.0, 32, rgba);
  EXPECT_EQ(rgba[3], 255); // corner texel is the separate background
  EXPECT_EQ(rgba[0], 128);
}

TEST(PatternSource, OutputIsTheVolumeOfRasterisedSlices)
{
  vtkNew<vtkRAPPatternSource> source;
  source->SetResolution(32);
  source->SetPatternTypeToDiamond();
  source->Update();
  vtkImageData* image = source->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 32);
  EXPECT_EQ(dims[1], 32);
  EXPECT_EQ(dims[2], 36);
  auto* texels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  ASSERT_NE(texels, nullptr);
  EXPECT_STREQ(texels->GetName(), "RAPPattern");
  EXPECT_EQ(texels->GetNumberOfComponents(), 4);

  PatternStyle style;
  source->GetStyle(style);
  EXPECT_EQ(style.Type, PatternType::Diamond);
  for (int k : { 0, 7, 35 })
  {
    std::vector<std::uint8_t> expected;
    RasterizePattern(style, 2.0 * kPi * k / 36, 32, expected);
    EXPECT_EQ(0, std::memcmp(expected.data(), texels->GetPointer(k * 32 * 32 * 4), expected.size()))
      << "slice " << k;
  }
}

TEST(PatternSource, SettingsReachTheTiles)
{
  vtkNew<vtkRAPPatternSource> source;
  source->SetResolution(16);
  source->SetNumberOfDirections(8);
  source->SetDarkColor(1.0, 0.0, 0.0);
  source->Update();
  int dims[3];
  source->GetOutput()->GetDimensions(dims);
  EXPECT_EQ(dims[2], 8);
  auto* texels =
    vtkUnsignedCharArray::SafeDownCast(source->GetOutput()->GetPointData()->GetScalars());
  bool red = false;
  for (vtkIdType i = 0; i < texels->GetNumberOfTuples(); ++i)
  {
    red = red || (texels->GetValue(4 * i) == 255 && texels->GetValue(4 * i + 1) == 0 &&
                   texels->GetValue(4 * i + 3) == 64);
  }
  EXPECT_TRUE(red);

  EXPECT_TRUE(source->SetPatternTypeByName("nested"));
  EXPECT_EQ(source->GetPatternType(), vtkRAPPatternSource::NESTED_QUAD);
  EXPECT_FALSE(source->SetPatternTypeByName("hexagon"));
  EXPECT_EQ(source->GetPatternType(), vtkRAPPatternSource::NESTED_QUAD);
  source->SetResolution(1); // clamped
  EXPECT_EQ(source->GetResolution(), 8);

  std::ostringstream print;
  source->Print(print);
  EXPECT_NE(print.str().find("PatternType: nested"), std::string::npos);
  EXPECT_NE(print.str().find("BandWidths: (1, 2, 1, 2)"), std::string::npos);
}
