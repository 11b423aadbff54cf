// vtkImageRAPTexture: the decoded motion of every brick follows the field
// (vectors with their sign, line fields consistently), curves reverse a line
// field, the output honours spacing, origin, planes and OutputScale, and bad
// input gives an error and an empty output.
#include "rapMath.h"
#include "rapBrickTexture.h"
#include "rapPatterns.h"
#include "rapTestFields.h"
#include "rapTestImages.h"
#include "rapTestMessages.h"
#include "vtkImageRAPTexture.h"
#include "vtkRAPPatternSource.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rap::test;

namespace
{
constexpr double kPi = rap::Pi;
constexpr double kDegree = kPi / 180.0;
const std::array<rap::Colour, 4> kColours = rap::PatternStyle().Colours;

vtkSmartPointer<vtkImageData> Texture(vtkImageData* field, vtkImageRAPTexture* filter)
{
  filter->SetInputData(field);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Field");
  filter->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->ShallowCopy(filter->GetOutput());
  return out;
}

vtkSmartPointer<vtkImageData> Texture(vtkImageData* field, double rapSize = 32.0)
{
  vtkNew<vtkImageRAPTexture> filter;
  filter->SetRAPSize(rapSize);
  return Texture(field, filter);
}

struct Case
{
  const char* Name;
  std::function<double(double, double)> Angle;
  bool Singular; ///< a singularity at (128, 128)
};

// Uniform, rotational (about the image centre) and saddle fields on 256 x 256 points.
std::vector<Case> Cases()
{
  return { { "uniform", [](double, double) { return 35.0 * kDegree; }, false },
    { "rotational", [](double x, double y) { return std::atan2(x - 128.0, -(y - 128.0)); }, true },
    { "saddle", [](double x, double y) { return std::atan2(-(y - 128.0), x - 128.0); }, true } };
}

double Distance(const BrickMotion& b, double x, double y)
{
  return std::hypot(b.X - x, b.Y - y);
}

/** Bricks two tiles or more from the singularity, if there is one. */
std::vector<BrickMotion> Regular(const std::vector<BrickMotion>& bricks, const Case& c)
{
  std::vector<BrickMotion> kept;
  for (const BrickMotion& b : bricks)
  {
    if (!c.Singular || Distance(b, 128.5, 128.5) > 64.0)
    {
      kept.push_back(b);
    }
  }
  return kept;
}

vtkSmartPointer<vtkPolyData> Polyline(const std::vector<std::array<double, 2>>& points)
{
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<int>(points.size()));
  for (const auto& p : points)
  {
    lines->InsertCellPoint(pts->InsertNextPoint(p[0], p[1], 0.0));
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(pts);
  poly->SetLines(lines);
  return poly;
}
}

TEST(ImageRAPTexture, VectorFieldsMoveWithTheirVectors)
{
  for (const Case& c : Cases())
  {
    for (int components : { 2, 3 })
    {
      const auto texture =
        Texture(FieldImage(256, 256, 1.0, 1.0, components, AlongAngle(c.Angle, components)));
      int dims[3];
      texture->GetDimensions(dims);
      ASSERT_EQ(dims[0], 256);
      ASSERT_EQ(dims[1], 256);
      const auto bricks = Regular(DecodeBricks(FromImageData(texture), 32.0, kColours), c);
      ASSERT_GT(bricks.size(), 15u) << c.Name;
      std::vector<double> errors;
      for (const BrickMotion& b : bricks)
      {
        // Output pixel centre x + 0.5 sits on world x (origin 0, spacing 1).
        errors.push_back(AngleDifference(b.Decoded.Angle, c.Angle(b.X - 0.5, b.Y - 0.5)));
      }
      EXPECT_LT(Median(errors), 5.0 * kDegree) << c.Name << " " << components;
      // The sign is the vectors': no brick runs backwards.
      EXPECT_LT(*std::max_element(errors.begin(), errors.end()), 45.0 * kDegree) << c.Name;
    }
  }
}

TEST(ImageRAPTexture, LineFieldsAreOrientedConsistently)
{
  const int components[] = { 4, 9, 6 };
  int k = 0;
  for (const Case& c : Cases())
  {
    const int n = components[k++];
    const auto texture = Texture(FieldImage(256, 256, 1.0, 1.0, n, AlongAngle(c.Angle, n)));
    const auto bricks = Regular(DecodeBricks(FromImageData(texture), 32.0, kColours), c);
    ASSERT_GT(bricks.size(), 15u) << c.Name;
    std::vector<double> errors;
    std::map<int, double> decoded;
    for (const BrickMotion& b : bricks)
    {
      // The line's sign is free: compare modulo pi.
      const double e = AngleDifference(b.Decoded.Angle, c.Angle(b.X - 0.5, b.Y - 0.5));
      errors.push_back(std::min(e, kPi - e));
      decoded[b.Brick] = b.Decoded.Angle;
    }
    EXPECT_LT(Median(errors), 5.0 * kDegree) << c.Name;
    // Neighbouring bricks away from the singularity run the same way.
    const rap::BrickLayout layout(256, 256, 32.0);
    int pairs = 0, disagree = 0;
    for (const auto& pair : layout.Neighbours())
    {
      if (decoded.count(pair.first) && decoded.count(pair.second))
      {
        ++pairs;
        disagree += AngleDifference(decoded[pair.first], decoded[pair.second]) > 0.5 * kPi;
      }
    }
    EXPECT_GT(pairs, 20) << c.Name;
    EXPECT_EQ(disagree, 0) << c.Name;
  }
}

TEST(ImageRAPTexture, CurvesReverseALineFieldAcrossThem)
{
  // A line field along x; a closed square curve: inside runs opposite to outside.
  const auto field =
    FieldImage(256, 256, 1.0, 1.0, 4, AlongAngle([](double, double) { return 0.0; }, 4));
  vtkNew<vtkImageRAPTexture> filter;
  filter->SetCurvesData(
    Polyline({ { 64, 64 }, { 192, 64 }, { 192, 192 }, { 64, 192 }, { 64, 64 } }));
  const auto bricks = DecodeBricks(FromImageData(Texture(field, filter)), 32.0, kColours);
  std::vector<double> inside, outside;
  for (const BrickMotion& b : bricks)
  {
    const double d = std::max(std::abs(b.X - 128.0), std::abs(b.Y - 128.0));
    (d < 40.0 ? inside : outside).push_back(std::cos(b.Decoded.Angle));
    if (d > 40.0 && d < 88.0)
    {
      outside.pop_back(); // bricks that the curve cuts
    }
  }
  ASSERT_GT(inside.size(), 3u);
  ASSERT_GT(outside.size(), 10u);
  for (double c : inside)
  {
    EXPECT_LT(c * outside.front(), -0.9);
  }
  for (double c : outside)
  {
    EXPECT_GT(c * outside.front(), 0.9);
  }

  // An open curve across the field: opposite flows on its two sides along its
  // length; past its ends the flip continues along the field (whole brick
  // rows agree), not across it.
  vtkNew<vtkImageRAPTexture> open;
  open->SetCurvesData(Polyline({ { 128, 64 }, { 128, 192 } }));
  const auto texture = Texture(field, open);
  const rap::BrickLayout layout(256, 256, 32.0);
  std::map<int, std::vector<std::pair<double, double>>> rows; // row -> (x, cos)
  for (const BrickMotion& b : DecodeBricks(FromImageData(texture), 32.0, kColours))
  {
    rows[layout.RowOf(b.Brick)].emplace_back(b.X, std::cos(b.Decoded.Angle));
  }
  for (const auto& row : rows)
  {
    const double y = (row.first + 0.5) * 32.0;
    const bool cut = y > 64.0 && y < 192.0;
    for (const auto& left : row.second)
    {
      for (const auto& right : row.second)
      {
        if (left.first < 112.0 && right.first > 144.0)
        {
          if (cut)
          {
            EXPECT_LT(left.second * right.second, -0.9) << "row " << row.first;
          }
          else
          {
            EXPECT_GT(left.second * right.second, 0.9) << "row " << row.first;
          }
        }
      }
    }
  }
}

TEST(ImageRAPTexture, CurvesLeaveVectorFieldsAlone)
{
  const auto field =
    FieldImage(128, 128, 1.0, 1.0, 2, AlongAngle([](double, double) { return 0.0; }, 2));
  vtkNew<vtkImageRAPTexture> filter;
  filter->SetCurvesData(Polyline({ { 64, 0 }, { 64, 128 } }));
  MessageLog log(filter);
  for (const BrickMotion& b : DecodeBricks(FromImageData(Texture(field, filter)), 32.0, kColours))
  {
    EXPECT_LT(AngleDifference(b.Decoded.Angle, 0.0), 10.0 * kDegree);
  }
  EXPECT_TRUE(log.HasWarning("turn line fields only")) << log.Warnings;
}

TEST(ImageRAPTexture, OutputCoversTheInputRectangleWithSquarePixels)
{
  // 45 degrees in world space on pixels twice as wide as high: the output has
  // square pixels, so the motion decodes at 45 degrees (at atan(1/2) = 27
  // degrees if the spacing were ignored).
  const auto field = FieldImage(
    65, 129, 2.0, 1.0, 2, AlongAngle([](double, double) { return 45.0 * kDegree; }, 2), 10.0, -5.0);
  const auto texture = Texture(field);
  int dims[3];
  texture->GetDimensions(dims);
  EXPECT_EQ(dims[0], 129);
  EXPECT_EQ(dims[1], 129);
  double in[6], out[6];
  field->GetBounds(in);
  texture->GetBounds(out);
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_NEAR(in[k], out[k], 1e-9) << k;
  }
  EXPECT_NEAR(texture->GetSpacing()[0], 1.0, 1e-12);
  EXPECT_NEAR(texture->GetSpacing()[1], 1.0, 1e-12);
  std::vector<double> angles;
  for (const BrickMotion& b : DecodeBricks(FromImageData(texture), 32.0, kColours))
  {
    angles.push_back(AngleDifference(b.Decoded.Angle, 45.0 * kDegree));
  }
  ASSERT_GT(angles.size(), 5u);
  EXPECT_LT(Median(angles), 5.0 * kDegree);

  // OutputScale 2: twice the pixels over the same rectangle.
  vtkNew<vtkImageRAPTexture> large;
  large->SetOutputScale(2.0);
  const auto print = Texture(field, large);
  print->GetDimensions(dims);
  EXPECT_EQ(dims[0], 257);
  EXPECT_EQ(dims[1], 257);
  print->GetBounds(out);
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_NEAR(in[k], out[k], 1e-9) << k;
  }
}

TEST(ImageRAPTexture, AnXZSliceTexturesInItsOwnPlane)
{
  // A slice of a volume at constant y: the plane's axes are x and z, and a
  // 3-component vector (1, 5, 1) moves at 45 degrees from x towards z.
  vtkNew<vtkImageData> slice;
  slice->SetExtent(0, 127, 7, 7, 0, 95);
  vtkNew<vtkDoubleArray> v;
  v->SetName("Field");
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(128 * 96);
  for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
  {
    v->SetTuple3(i, 1.0, 5.0, 1.0);
  }
  slice->GetPointData()->SetVectors(v);
  const auto texture = Texture(slice);
  int extent[6];
  texture->GetExtent(extent);
  EXPECT_EQ(extent[1], 127);
  EXPECT_EQ(extent[2], 7);
  EXPECT_EQ(extent[3], 7);
  EXPECT_EQ(extent[5], 95);
  std::vector<double> angles;
  // FromImageData reads XY images: copy the x-z plane's pixels by hand.
  RGBImage image;
  image.Width = 128;
  image.Height = 96;
  vtkDataArray* px = texture->GetPointData()->GetScalars();
  ASSERT_EQ(px->GetNumberOfTuples(), 128 * 96);
  for (vtkIdType i = 0; i < px->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      image.Data.push_back(static_cast<std::uint8_t>(px->GetComponent(i, c)));
    }
  }
  for (const BrickMotion& b : DecodeBricks(image, 32.0, kColours))
  {
    angles.push_back(AngleDifference(b.Decoded.Angle, 45.0 * kDegree));
  }
  ASSERT_GT(angles.size(), 3u);
  EXPECT_LT(Median(angles), 5.0 * kDegree);
}

TEST(ImageRAPTexture, WorldVectorsGoThroughTheDirectionMatrix)
{
  // Index axes turned by 90 degrees (i runs along world y, j along -x): a
  // world vector along +y runs along the index x axis, so the picture (in
  // index space) moves along its x axis, and the output keeps the matrix.
  const auto field = FieldImage(128, 128, 1.0, 1.0, 3, [](double, double, double* t) {
    t[0] = 0.0;
    t[1] = 1.0;
    t[2] = 0.0;
  });
  field->SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1);
  const auto texture = Texture(field);
  std::vector<double> angles;
  for (const BrickMotion& b : DecodeBricks(FromImageData(texture), 32.0, kColours))
  {
    angles.push_back(AngleDifference(b.Decoded.Angle, 0.0));
  }
  ASSERT_GT(angles.size(), 5u);
  EXPECT_LT(Median(angles), 5.0 * kDegree);
  for (int k = 0; k < 9; ++k)
  {
    EXPECT_EQ(
      texture->GetDirectionMatrix()->GetData()[k], field->GetDirectionMatrix()->GetData()[k]);
  }
}

TEST(ImageRAPTexture, SettingsReachThePicture)
{
  const auto field =
    FieldImage(128, 128, 1.0, 1.0, 2, AlongAngle([](double, double) { return 0.0; }, 2));
  // RGBA: the alpha is the band phase, and the colours are the band colours.
  vtkNew<vtkImageRAPTexture> rgba;
  rgba->OutputAlphaOn();
  rgba->SetDarkColor(1.0, 0.0, 0.0);
  const auto texture = Texture(field, rgba);
  auto* px = vtkUnsignedCharArray::SafeDownCast(texture->GetPointData()->GetScalars());
  ASSERT_NE(px, nullptr);
  ASSERT_EQ(px->GetNumberOfComponents(), 4);
  EXPECT_STREQ(px->GetName(), "RAPTexture");
  std::map<int, int> phases;
  int red = 0;
  for (vtkIdType i = 0; i < px->GetNumberOfTuples(); ++i)
  {
    ++phases[px->GetTypedComponent(i, 3)];
    if (px->GetTypedComponent(i, 3) == 64)
    {
      red += px->GetTypedComponent(i, 0) > 200 && px->GetTypedComponent(i, 2) < 60;
    }
  }
  EXPECT_EQ(phases.size(), 4u); // 0, 64, 128, 191
  EXPECT_GT(phases[64], 1000);
  EXPECT_GT(red, phases[64] * 8 / 10);
  // A pattern type change changes the band areas.
  vtkNew<vtkImageRAPTexture> circles;
  circles->SetPatternType(vtkRAPPatternSource::CIRCLE);
  const auto quad = BandFractions(FromImageData(Texture(field)), kColours);
  const auto circle = BandFractions(FromImageData(Texture(field, circles)), kColours);
  EXPECT_GT(circle[rap::BandLight], quad[rap::BandLight] + 0.05);
  // A zero field shows the neutral colour.
  const auto zero =
    FieldImage(64, 64, 1.0, 1.0, 2, [](double, double, double* t) { t[0] = t[1] = 0.0; });
  vtkNew<vtkImageRAPTexture> neutral;
  neutral->SetNeutralColor(0.2, 0.4, 0.6);
  const auto flat = Texture(zero, neutral);
  double rgb[3];
  flat->GetPointData()->GetScalars()->GetTuple(100, rgb);
  EXPECT_EQ(rgb[0], 51.0);
  EXPECT_EQ(rgb[1], 102.0);
  EXPECT_EQ(rgb[2], 153.0);
}

TEST(ImageRAPTexture, BadInputGivesAnErrorAndNoOutput)
{
  const auto good =
    FieldImage(32, 32, 1.0, 1.0, 2, AlongAngle([](double, double) { return 0.0; }, 2));
  struct Bad
  {
    const char* Reason;
    vtkSmartPointer<vtkImageData> Image;
    const char* Array;
  };
  std::vector<Bad> cases;
  auto noVectors = vtkSmartPointer<vtkImageData>::New();
  noVectors->SetDimensions(16, 16, 1);
  cases.push_back({ "no vectors or tensors", noVectors, nullptr });
  cases.push_back({ "no point array 'Missing'", good, "Missing" });
  cases.push_back({ "has 5 components",
    FieldImage(16, 16, 1, 1, 5, [](double, double, double* t) { std::fill(t, t + 5, 1.0); }),
    "Field" });
  cases.push_back({ "NaN or infinite values (first at point 17)",
    FieldImage(16, 16, 1, 1, 2,
      [](double x, double y, double* t) {
        t[0] = (x == 1 && y == 1) ? NAN : 1.0;
        t[1] = 0.0;
      }),
    "Field" });
  cases.push_back({ "1 x 1 x 1 points",
    FieldImage(1, 1, 1, 1, 2, AlongAngle([](double, double) { return 0.0; }, 2)), "Field" });
  cases.push_back({ "spacing (0, 1, 1) is not positive",
    FieldImage(16, 16, 0.0, 1.0, 2, AlongAngle([](double, double) { return 0.0; }, 2)), "Field" });
  auto volume = vtkSmartPointer<vtkImageData>::New();
  volume->DeepCopy(FieldImage(8, 8, 1, 1, 3, AlongAngle([](double, double) { return 0.0; }, 3)));
  volume->SetDimensions(4, 4, 4);
  cases.push_back({ "3D volume of 4 x 4 x 4 points", volume, "Field" });
  for (const Bad& bad : cases)
  {
    vtkNew<vtkImageRAPTexture> filter;
    // A good run first: the bad one must not leave its picture behind.
    filter->SetInputData(good);
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Field");
    filter->Update();
    ASSERT_EQ(filter->GetOutput()->GetNumberOfPoints(), 32 * 32);
    MessageLog log(filter);
    filter->SetInputData(bad.Image);
    if (bad.Array)
    {
      filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, bad.Array);
    }
    else
    {
      filter->SetInputArrayToProcess(
        0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
    }
    filter->Update();
    EXPECT_TRUE(log.HasError("vtkImageRAPTexture")) << log.Errors;
    EXPECT_TRUE(log.HasError(bad.Reason)) << bad.Reason << ": " << log.Errors;
    EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0) << bad.Reason;
  }
}
