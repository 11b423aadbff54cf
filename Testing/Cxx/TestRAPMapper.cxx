// vtkRAPMapper rendered offscreen and decoded: motion direction, sign flips,
// all 36 slices, band proportions, triangle meshes, screen-size levels,
// shading that keeps the band order, bad input, and the vtkMapper settings
// (clipping planes, polygon offset, hardware selection of the input's cells,
// Static, bounds, released resources, input arrays by index).
#include "rapMath.h"
#include "rapPointNormals.h"
#include "rapRenderFixture.h"
#include "vtkRAPMapper.h"
#include "vtkRAPPatternSource.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkHardwareSelector.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkPlane.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace rap;
using namespace rap::test;

namespace
{
constexpr double kPi = rap::Pi;
constexpr double kDegree = kPi / 180.0;

// n x n unit quads on [0, n]^2, z = 0, with a uniform point direction array.
vtkSmartPointer<vtkPolyData> QuadGrid(int n, double angle)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> direction;
  direction->SetName("RAPDirection");
  direction->SetNumberOfComponents(3);
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      points->InsertNextPoint(i, j, 0.0);
      direction->InsertNextTuple3(std::cos(angle), std::sin(angle), 0.0);
    }
  }
  vtkNew<vtkCellArray> quads;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType q[4] = { j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1,
        (j + 1) * (n + 1) + i };
      quads->InsertNextCell(4, q);
    }
  }
  poly->SetPoints(points);
  poly->SetPolys(quads);
  poly->GetPointData()->AddArray(direction);
  return poly;
}

// The same square split into triangles, with texture coordinates = (x, y).
vtkSmartPointer<vtkPolyData> TriangleGrid(int n, double angle)
{
  auto poly = QuadGrid(n, angle);
  vtkNew<vtkCellArray> tris;
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName("TCoords");
  tcoords->SetNumberOfComponents(2);
  for (vtkIdType p = 0; p < poly->GetNumberOfPoints(); ++p)
  {
    double x[3];
    poly->GetPoint(p, x);
    tcoords->InsertNextTuple2(x[0], x[1]);
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      const vtkIdType t0[3] = { a, b, c }, t1[3] = { a, c, d };
      tris->InsertNextCell(3, t0);
      tris->InsertNextCell(3, t1);
    }
  }
  poly->SetPolys(tris);
  poly->GetPointData()->SetTCoords(tcoords);
  return poly;
}

// The same square as one triangle strip per row of quads (bottom and top
// points alternating), with texture coordinates = (x, y).
vtkSmartPointer<vtkPolyData> StripGrid(int n, double angle)
{
  auto poly = TriangleGrid(n, angle);
  vtkNew<vtkCellArray> strips;
  for (int j = 0; j < n; ++j)
  {
    strips->InsertNextCell(2 * (n + 1));
    for (int i = 0; i <= n; ++i)
    {
      strips->InsertCellPoint(j * (n + 1) + i);
      strips->InsertCellPoint((j + 1) * (n + 1) + i);
    }
  }
  poly->SetPolys(nullptr);
  poly->SetStrips(strips);
  return poly;
}

// CIELAB (D65) of an sRGB pixel, for the Gooch test.
std::array<double, 3> Lab(const std::uint8_t* rgb)
{
  double lin[3];
  for (int c = 0; c < 3; ++c)
  {
    const double v = rgb[c] / 255.0;
    lin[c] = v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  }
  const double x = (0.4124 * lin[0] + 0.3576 * lin[1] + 0.1805 * lin[2]) / 0.95047;
  const double y = 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2];
  const double z = (0.0193 * lin[0] + 0.1192 * lin[1] + 0.9505 * lin[2]) / 1.08883;
  auto f = [](double t) {
    return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0;
  };
  return { 116.0 * f(y) - 16.0, 500.0 * (f(x) - f(y)), 200.0 * (f(y) - f(z)) };
}

vtkSmartPointer<vtkPolyData> TexturedSphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  sphere->SetRadius(1.0);
  sphere->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(sphere->GetOutput());
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetNumberOfComponents(2);
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    tcoords->InsertNextTuple2(4.0 * x[0], 4.0 * x[1]);
  }
  mesh->GetPointData()->SetTCoords(tcoords);
  return mesh;
}

std::array<Colour, 4> DefaultColours()
{
  return PatternStyle().Colours;
}

class RAPMapperTest : public OffscreenRenderTest
{
protected:
  // Median decoded angle error (degrees) of windows of `block` pixels, by
  // default one unit quad of the 6 x 6 grids the tests show in 512 pixels.
  double MedianError(const RGBImage& image, double expected, double block = 512.0 / 6.0)
  {
    const std::vector<double> angles = BlockMotionAngles(image, block, DefaultColours());
    EXPECT_GT(angles.size(), 4u);
    std::vector<double> errors;
    for (double a : angles)
    {
      errors.push_back(AngleDifference(a, expected) / kDegree);
    }
    return Median(errors);
  }
};
}

TEST_F(RAPMapperTest, UniformFieldOnQuadsDecodesToItsDirection)
{
  for (double degrees : { 0.0, 30.0, 100.0, 250.0 })
  {
    vtkNew<vtkRAPMapper> mapper;
    mapper->SetInputData(QuadGrid(6, degrees * kDegree));
    mapper->SetShadingModeToNone();
    this->Renderer->RemoveAllViewProps();
    this->AddActor(mapper);
    this->LookDown(3.0, 3.0, 3.0);
    const RGBImage image = this->Render();
    EXPECT_LE(this->MedianError(image, degrees * kDegree), 5.0) << degrees << " degrees";
  }
}

TEST_F(RAPMapperTest, NegativeSignReversesTheMotion)
{
  auto grid = QuadGrid(6, 30.0 * kDegree);
  vtkNew<vtkDoubleArray> sign;
  sign->SetName("RAPSign");
  sign->SetNumberOfTuples(grid->GetNumberOfCells());
  sign->Fill(-1.0);
  grid->GetCellData()->AddArray(sign);
  vtkNew<vtkRAPMapper> mapper;
  mapper->SetInputData(grid);
  mapper->SetShadingModeToNone();
  this->AddActor(mapper);
  this->LookDown(3.0, 3.0, 3.0);
  EXPECT_LE(this->MedianError(this->Render(), 210.0 * kDegree), 5.0);

  // Per-point signs work the same way.
  grid->GetCellData()->RemoveArray("RAPSign");
  vtkNew<vtkDoubleArray> pointSign;
  pointSign->SetName("RAPSign");
  pointSign->SetNumberOfTuples(grid->GetNumberOfPoints());
  pointSign->Fill(-2.0);
  grid->GetPointData()->AddArray(pointSign);
  grid->Modified();
  EXPECT_LE(this->MedianError(this->Render(), 210.0 * kDegree), 5.0);
}

TEST_F(RAPMapperTest, EachSliceRendersAtItsNominalAngle)
{
  this->SetSize(256, 256);
  auto grid = QuadGrid(4, 0.0);
  grid->GetPointData()->RemoveArray("RAPDirection");
  vtkNew<vtkDoubleArray> slice;
  slice->SetName("RAPSlice");
  slice->SetNumberOfTuples(grid->GetNumberOfCells());
  grid->GetCellData()->AddArray(slice);
  vtkNew<vtkRAPMapper> mapper;
  mapper->SetInputData(grid);
  mapper->SetShadingModeToNone();
  this->AddActor(mapper);
  this->LookDown(2.0, 2.0, 2.0);
  for (int k = 0; k < 36; ++k)
  {
    slice->Fill(k);
    grid->Modified();
    const RGBImage image = this->Render();
    const Motion m = DecodeMotion(image, 0, 0, image.Width, image.Height, DefaultColours());
    EXPECT_LT(AngleDifference(m.Angle, k * 10.0 * kDegree) / kDegree, 5.0)
      << "slice " << k << " decoded " << m.Angle / kDegree;
  }
}

TEST_F(RAPMapperTest, BandProportionsMatchTheTile)
{
  vtkNew<vtkRAPMapper> mapper;
  mapper->SetInputData(QuadGrid(8, 0.0));
  mapper->SetShadingModeToNone();
  this->AddActor(mapper);
  this->LookDown(4.0, 4.0, 4.0);
  const std::array<double, 5> rendered = BandFractions(this->Render(), DefaultColours());

  PatternStyle style;
  std::vector<std::uint8_t> rgba;
  RasterizePattern(style, 0.0, 64, rgba);
  RGBImage tile;
  tile.Width = tile.Height = 64;
  for (size_t i = 0; i < rgba.size(); i += 4)
  {
    tile.Data.insert(tile.Data.end(), &rgba[i], &rgba[i] + 3);
  }
  const std::array<double, 5> expected = BandFractions(tile, DefaultColours());
  for (int b = 0; b < 4; ++b)
  {
    EXPECT_GT(rendered[b], 0.05) << "band " << b;
    EXPECT_NEAR(rendered[b], expected[b], 0.03) << "band " << b;
  }
}

TEST_F(RAPMapperTest, TrianglesWithTextureOrCornerCoordinatesRenderTheSame)
{
  vtkNew<vtkRAPMapper> quads;
  quads->SetInputData(QuadGrid(6, 60.0 * kDegree));
  quads->SetShadingModeToNone();
  vtkActor* actor = this->AddActor(quads);
  this->LookDown(3.0, 3.0, 3.0);
  const std::array<double, 5> quadBands = BandFractions(this->Render(), DefaultColours());

  vtkNew<vtkRAPMapper> tris;
  tris->SetInputData(TriangleGrid(6, 60.0 * kDegree));
  tris->SetShadingModeToNone();
  actor->SetMapper(tris);
  const RGBImage fromTCoords = this->Render();
  EXPECT_LE(this->MedianError(fromTCoords, 60.0 * kDegree), 5.0);
  const std::array<double, 5> triBands = BandFractions(fromTCoords, DefaultColours());
  for (int b = 0; b < 4; ++b)
  {
    EXPECT_NEAR(triBands[b], quadBands[b], 0.01);
  }

  // Per-corner coordinates take precedence over texture coordinates.
  auto withCorners = TriangleGrid(6, 60.0 * kDegree);
  vtkNew<vtkFloatArray> corners;
  corners->SetName("RAPCornerCoordinates");
  corners->SetNumberOfComponents(6);
  vtkIdType npts;
  const vtkIdType* pts;
  withCorners->GetPolys()->InitTraversal();
  while (withCorners->GetPolys()->GetNextCell(npts, pts))
  {
    float c[6];
    for (int k = 0; k < 3; ++k)
    {
      double x[3];
      withCorners->GetPoint(pts[k], x);
      // Rotate the coordinates a quarter turn: motion along +s now runs along +y.
      c[2 * k] = static_cast<float>(x[1]);
      c[2 * k + 1] = static_cast<float>(-x[0]);
    }
    corners->InsertNextTypedTuple(c);
  }
  withCorners->GetCellData()->AddArray(corners);
  withCorners->GetPointData()->RemoveArray("RAPDirection");
  tris->SetInputData(withCorners);
  EXPECT_LE(this->MedianError(this->Render(), 90.0 * kDegree), 5.0);
}

TEST_F(RAPMapperTest, TriangleStripsRenderLikeTheirTriangles)
{
  vtkNew<vtkRAPMapper> tris;
  tris->SetInputData(TriangleGrid(6, 60.0 * kDegree));
  tris->SetShadingModeToNone();
  vtkActor* actor = this->AddActor(tris);
  this->LookDown(3.0, 3.0, 3.0);
  const std::array<double, 5> triBands = BandFractions(this->Render(), DefaultColours());

  vtkNew<vtkRAPMapper> strips;
  auto grid = StripGrid(6, 60.0 * kDegree);
  strips->SetInputData(grid);
  strips->SetShadingModeToNone();
  this->CatchErrors(strips);
  actor->SetMapper(strips);
  const RGBImage image = this->Render();
  EXPECT_TRUE(this->Errors.empty()) << this->Errors.front();
  EXPECT_EQ(strips->GetNumberOfRenderedTriangles(), 72);
  EXPECT_LE(this->MedianError(image, 60.0 * kDegree), 5.0);
  const std::array<double, 5> stripBands = BandFractions(image, DefaultColours());
  for (int b = 0; b < 4; ++b)
  {
    EXPECT_NEAR(stripBands[b], triBands[b], 0.01) << "band " << b;
  }

  // Per-corner coordinates of a strip: one (s, t) pair per strip point, here
  // turned a quarter: motion along +s runs along +y.
  vtkNew<vtkFloatArray> corners;
  corners->SetName("RAPCornerCoordinates");
  corners->SetNumberOfComponents(2 * 14);
  vtkIdType npts;
  const vtkIdType* pts;
  grid->GetStrips()->InitTraversal();
  while (grid->GetStrips()->GetNextCell(npts, pts))
  {
    std::vector<float> c(2 * npts);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      double x[3];
      grid->GetPoint(pts[k], x);
      c[2 * k] = static_cast<float>(x[1]);
      c[2 * k + 1] = static_cast<float>(-x[0]);
    }
    corners->InsertNextTypedTuple(c.data());
  }
  grid->GetCellData()->AddArray(corners);
  grid->GetPointData()->RemoveArray("RAPDirection");
  strips->SetInputData(grid);
  EXPECT_LE(this->MedianError(this->Render(), 90.0 * kDegree), 5.0);
}

TEST_F(RAPMapperTest, ScreenSizeStaysInRangeWhenZooming)
{
  vtkNew<vtkRAPMapper> mapper;
  mapper->SetInputData(QuadGrid(8, 0.0));
  mapper->SetShadingModeToNone();
  mapper->SetScreenSizeRange(20.0, 48.0);
  vtkActor* actor = this->AddActor(mapper);
  this->LookDown(4.0, 4.0, 4.0);
  const RGBImage before = this->Render();
  EXPECT_NEAR(mapper->GetTileObjectSize(), 1.0, 1e-9);
  const double sizeBefore = MeasurePeriod(before, 0.0, DefaultColours());
  EXPECT_EQ(mapper->GetCurrentLevel(), 1) << "a unit quad is 64 px on screen";
  EXPECT_GE(sizeBefore, 20.0);
  EXPECT_LE(sizeBefore, 48.0);
  EXPECT_NEAR(mapper->EstimateTileScreenSize(this->Renderer, actor), 64.0, 0.5);

  this->Renderer->GetActiveCamera()->Zoom(4.0);
  const RGBImage after = this->Render();
  const double sizeAfter = MeasurePeriod(after, 0.0, DefaultColours());
  EXPECT_EQ(mapper->GetCurrentLevel(), 3);
  EXPECT_GE(sizeAfter, 20.0);
  EXPECT_LE(sizeAfter, 48.0);
  EXPECT_LE(this->MedianError(after, 0.0), 5.0);
}

TEST_F(RAPMapperTest, PhongScalesEachPixelByOnePositiveFactor)
{
  // A sphere: every lit pixel is its unshaded colour times one factor in
  // [floor, 1], so neighbouring bands keep their luminance order.
  vtkSmartPointer<vtkPolyData> mesh = TexturedSphere();
  vtkNew<vtkRAPMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->SetShadingModeToNone();
  this->AddActor(mapper);
  this->LookDown(0.0, 0.0, 1.2);
  const RGBImage flat = this->Render();
  mapper->SetShadingModeToPhong();
  mapper->SetShadingFloor(0.4);
  const RGBImage lit = this->Render();

  int checked = 0;
  for (int y = 0; y < flat.Height; y += 3)
  {
    for (int x = 0; x < flat.Width; x += 3)
    {
      const std::uint8_t* f = flat.At(x, y);
      const std::uint8_t* l = lit.At(x, y);
      const int maxChannel = std::max({ f[0], f[1], f[2] });
      if (maxChannel < 150 || (f[0] == 127 && f[1] == 127 && f[2] == 127))
      {
        continue; // dark or background pixels carry no reliable ratio
      }
      const int c = f[0] == maxChannel ? 0 : (f[1] == maxChannel ? 1 : 2);
      const double factor = double(l[c]) / f[c];
      EXPECT_GE(factor, 0.4 - 0.02);
      EXPECT_LE(factor, 1.0 + 0.02);
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_NEAR(l[k], factor * f[k], 3.0);
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST_F(RAPMapperTest, GoochKeepsLightnessAndTurnsTheLightBand)
{
  vtkNew<vtkRAPMapper> mapper;
  mapper->SetInputData(TexturedSphere());
  mapper->SetShadingModeToNone();
  mapper->SetGoochAngle(50.0);
  this->AddActor(mapper);
  this->LookDown(0.0, 0.0, 1.2);
  const RGBImage flat = this->Render();
  mapper->SetShadingModeToGooch();
  const RGBImage gooch = this->Render();

  const std::array<Colour, 4> colours = DefaultColours();
  std::vector<double> centreTurn, rimTurn;
  int others = 0;
  for (int y = 0; y < flat.Height; y += 2)
  {
    for (int x = 0; x < flat.Width; x += 2)
    {
      const int band = ClassifyBand(flat.At(x, y), colours, 30.0);
      if (band < 0)
      {
        continue;
      }
      const std::array<double, 3> before = Lab(flat.At(x, y));
      const std::array<double, 3> after = Lab(gooch.At(x, y));
      // Every band keeps its lightness: the luminance order is untouched.
      EXPECT_NEAR(after[0], before[0], 2.5) << "band " << band << " at " << x << ", " << y;
      if (band != BandLight)
      {
        for (int c = 0; c < 3; ++c)
        {
          EXPECT_NEAR(gooch.At(x, y)[c], flat.At(x, y)[c], 2.0);
        }
        ++others;
        continue;
      }
      const double turn = std::remainder(std::atan2(after[2], after[1]) -
          std::atan2(before[2], before[1]), 2.0 * kPi) / kDegree;
      const double r = std::hypot(x - 256.0, y - 256.0) / (256.0 / 1.2);
      if (r < 0.3)
      {
        centreTurn.push_back(turn);
      }
      else if (r > 0.9 && r < 0.98)
      {
        rimTurn.push_back(turn);
      }
    }
  }
  EXPECT_GT(others, 1000);
  ASSERT_GT(centreTurn.size(), 50u);
  ASSERT_GT(rimTurn.size(), 20u);
  // Lit (facing the headlight): towards warm, negative turn; grazing: cool.
  EXPECT_LT(Median(centreTurn), -30.0);
  EXPECT_GT(Median(rimTurn), 10.0);
}

TEST_F(RAPMapperTest, WorksBesideOtherActorsAndAfterCameraMoves)
{
  vtkNew<vtkRAPMapper> mapper;
  mapper->SetInputData(QuadGrid(6, 0.0));
  mapper->SetShadingModeToNone();
  this->AddActor(mapper);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(5.0, 5.0, 0.5);
  sphere->SetRadius(0.8);
  vtkNew<vtkPolyDataMapper> plain;
  plain->SetInputConnection(sphere->GetOutputPort());
  vtkActor* other = this->AddActor(plain);
  other->GetProperty()->SetColor(1.0, 0.0, 0.0);
  other->GetProperty()->LightingOff();
  this->LookDown(3.0, 3.0, 3.0);
  RGBImage image = this->Render();
  // The red sphere covers the top-right corner; the pattern the rest.
  const std::uint8_t* red = image.At(image.Width * 5 / 6, image.Height * 5 / 6);
  EXPECT_GT(red[0], 200);
  EXPECT_LT(red[1], 40);
  EXPECT_LE(this->MedianError(image, 0.0), 5.0);

  // Interaction: pan the camera and render again.
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  camera->SetFocalPoint(2.0, 2.0, 0.0);
  camera->SetPosition(2.0, 2.0, 10.0);
  image = this->Render();
  EXPECT_LE(this->MedianError(image, 0.0), 5.0);
}

TEST_F(RAPMapperTest, BadInputGivesErrorsAndAPlainRender)
{
  vtkNew<vtkRAPMapper> mapper;
  mapper->SetNeutralColor(1.0, 0.0, 1.0);
  mapper->SetShadingModeToNone();
  this->CatchErrors(mapper);
  this->AddActor(mapper);
  this->LookDown(3.0, 3.0, 3.0);

  // A mesh without polygons: an error, nothing drawn.
  vtkNew<vtkPolyData> lines;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(6, 6, 0);
  vtkNew<vtkCellArray> line;
  const vtkIdType ids[2] = { 0, 1 };
  line->InsertNextCell(2, ids);
  lines->SetPoints(points);
  lines->SetLines(line);
  mapper->SetInputData(lines);
  RGBImage image = this->Render();
  ASSERT_EQ(this->Errors.size(), 1u);
  EXPECT_NE(this->Errors[0].find("no polygons"), std::string::npos) << this->Errors[0];
  EXPECT_NEAR(image.At(256, 256)[0], 127.5, 1.0);

  // An empty mesh: nothing drawn (VTK culls a prop without bounds), no crash.
  this->Errors.clear();
  vtkNew<vtkPolyData> empty;
  mapper->SetInputData(empty);
  image = this->Render();
  EXPECT_NEAR(image.At(256, 256)[0], 127.5, 1.0);

  // Corner coordinates with an odd number of components: error, neutral fill.
  this->Errors.clear();
  auto grid = TriangleGrid(6, 0.0);
  grid->GetPointData()->SetTCoords(nullptr);
  vtkNew<vtkFloatArray> bad;
  bad->SetName("RAPCornerCoordinates");
  bad->SetNumberOfComponents(7);
  bad->SetNumberOfTuples(grid->GetNumberOfCells());
  bad->Fill(0.0);
  grid->GetCellData()->AddArray(bad);
  mapper->SetInputData(grid);
  image = this->Render();
  ASSERT_GE(this->Errors.size(), 1u);
  EXPECT_NE(this->Errors[0].find("7 components"), std::string::npos) << this->Errors[0];
  const std::uint8_t* px = image.At(256, 256);
  EXPECT_EQ(px[0], 255);
  EXPECT_EQ(px[1], 0);
  EXPECT_EQ(px[2], 255);

  // A direction array of 2-vectors: an error, and slice 0 instead.
  this->Errors.clear();
  auto quads = QuadGrid(6, 90.0 * kDegree);
  vtkNew<vtkDoubleArray> flat;
  flat->SetName("RAPDirection");
  flat->SetNumberOfComponents(2);
  flat->SetNumberOfTuples(quads->GetNumberOfPoints());
  flat->Fill(1.0);
  quads->GetPointData()->AddArray(flat);
  mapper->SetInputData(quads);
  image = this->Render();
  ASSERT_EQ(this->Errors.size(), 1u) << this->Errors.back();
  EXPECT_NE(this->Errors[0].find("direction array 'RAPDirection' has 2 components"),
    std::string::npos)
    << this->Errors[0];
  EXPECT_LE(this->MedianError(image, 0.0), 5.0);

  // A cell that refers to a point past the last one: an error, nothing drawn.
  this->Errors.clear();
  auto past = QuadGrid(6, 0.0);
  const vtkIdType beyond[4] = { 0, 1, 8, past->GetNumberOfPoints() };
  past->GetPolys()->InsertNextCell(4, beyond);
  mapper->SetInputData(past);
  image = this->Render();
  ASSERT_EQ(this->Errors.size(), 1u);
  EXPECT_NE(this->Errors[0].find("refers to point 49, but the mesh has 49 points"),
    std::string::npos)
    << this->Errors[0];
  EXPECT_NEAR(image.At(256, 256)[0], 127.5, 1.0);
  EXPECT_EQ(mapper->GetNumberOfRenderedTriangles(), 0);

  // Arrays shorter than the points or cells: an error each, and left out.
  this->Errors.clear();
  auto shortArrays = QuadGrid(6, 90.0 * kDegree);
  shortArrays->GetPointData()->GetArray("RAPDirection")->SetNumberOfTuples(10);
  vtkNew<vtkFloatArray> slices;
  slices->SetName("RAPSlice");
  slices->SetNumberOfTuples(5);
  slices->Fill(3.0);
  shortArrays->GetCellData()->AddArray(slices);
  mapper->SetInputData(shortArrays);
  image = this->Render();
  ASSERT_EQ(this->Errors.size(), 2u);
  EXPECT_NE(this->Errors[0].find("cell array 'RAPSlice' has 5 tuples for 36 cells"),
    std::string::npos)
    << this->Errors[0];
  EXPECT_NE(this->Errors[1].find("point array 'RAPDirection' has 10 tuples for 49 points"),
    std::string::npos)
    << this->Errors[1];
  EXPECT_LE(this->MedianError(image, 0.0), 5.0); // slice 0 for want of both

  // A pattern input that is not unsigned char: an error, the neutral colour.
  this->Errors.clear();
  vtkNew<vtkImageData> floats;
  floats->SetDimensions(8, 8, 2);
  floats->AllocateScalars(VTK_FLOAT, 4);
  mapper->SetPatternData(floats);
  image = this->Render();
  ASSERT_GE(this->Errors.size(), 1u);
  EXPECT_TRUE(std::any_of(this->Errors.begin(), this->Errors.end(),
    [](const std::string& e) { return e.find("pattern input") != std::string::npos; }));
  px = image.At(256, 256);
  EXPECT_EQ(px[0], 255);
  EXPECT_EQ(px[1], 0);
}

namespace
{
// An n x n grid on [0, n]^2 with its inner points moved by up to a quarter
// of a cell, each cell a quad or (every third one) two triangles, with
// per-corner coordinates that jump from cell to cell (so that the mapper
// splits every point): what a user's tiled mesh with cuts looks like.
vtkSmartPointer<vtkPolyData> JitteredMixedGrid(int n)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const bool inner = i > 0 && j > 0 && i < n && j < n;
      const double dx = inner ? jitter(random) : 0.0, dy = inner ? jitter(random) : 0.0;
      points->InsertNextPoint(i + dx, j + dy, 0.0);
    }
  }
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkFloatArray> corners;
  corners->SetName("RAPCornerCoordinates");
  corners->SetNumberOfComponents(8);
  std::uniform_real_distribution<double> shift(0.0, 1.0);
  auto addCorners = [&](int count) {
    const double s0 = shift(random), t0 = shift(random);
    const double unit[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    float c[8] = { 0, 0, 0, 0, 0, 0, 0, 0 };
    for (int k = 0; k < count; ++k)
    {
      c[2 * k] = static_cast<float>(s0 + unit[k][0]);
      c[2 * k + 1] = static_cast<float>(t0 + unit[k][1]);
    }
    corners->InsertNextTypedTuple(c);
  };
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      if ((i + j) % 3 == 0)
      {
        const vtkIdType t0[3] = { a, b, c }, t1[3] = { a, c, d };
        cells->InsertNextCell(3, t0);
        addCorners(3);
        cells->InsertNextCell(3, t1);
        addCorners(3);
      }
      else
      {
        const vtkIdType q[4] = { a, b, c, d };
        cells->InsertNextCell(4, q);
        addCorners(4);
      }
    }
  }
  poly->SetPoints(points);
  poly->SetPolys(cells);
  poly->GetCellData()->AddArray(corners);
  return poly;
}

bool IsBackground(const std::uint8_t* px)
{
  return px[0] >= 126 && px[0] <= 129 && px[1] >= 126 && px[1] <= 129 && px[2] >= 126 &&
    px[2] <= 129;
}

// The input cell whose projection holds display point (x, y) at least margin
// pixels inside its edges (by brute force over every cell); -1 for none, -2
// when the point is within margin of an edge of the cell that holds it.
vtkIdType CellUnderPixel(
  vtkRenderer* renderer, vtkPolyData* mesh, double x, double y, double margin)
{
  std::vector<std::array<double, 2>> display(static_cast<size_t>(mesh->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double w[3];
    mesh->GetPoint(p, w);
    renderer->SetWorldPoint(w[0], w[1], w[2], 1.0);
    renderer->WorldToDisplay();
    const double* d = renderer->GetDisplayPoint();
    display[p] = { d[0], d[1] };
  }
  vtkIdType npts;
  const vtkIdType* pts;
  vtkIdType cellId = 0;
  auto iter = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++cellId)
  {
    iter->GetCurrentCell(npts, pts);
    // Convex polygons: inside when on the left of every edge.
    double nearest = std::numeric_limits<double>::max();
    bool inside = true;
    for (vtkIdType k = 0; k < npts && inside; ++k)
    {
      const auto& a = display[pts[k]];
      const auto& b = display[pts[(k + 1) % npts]];
      const double ex = b[0] - a[0], ey = b[1] - a[1];
      const double side = (ex * (y - a[1]) - ey * (x - a[0])) / std::hypot(ex, ey);
      inside = side >= 0.0;
      nearest = std::min(nearest, side);
    }
    if (inside)
    {
      return nearest >= margin ? cellId : -2;
    }
  }
  return -1;
}
}

TEST_F(RAPMapperTest, ClippingPlaneRemovesThePatternOnItsSide)
{
  vtkNew<vtkRAPMapper> mapper;
  mapper->SetInputData(QuadGrid(6, 0.0));
  mapper->SetShadingModeToNone();
  this->AddActor(mapper);
  this->LookDown(3.0, 3.0, 3.0);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(2.0, 0.0, 0.0);
  plane->SetNormal(1.0, 0.0, 0.0); // keeps x >= 2: pixels 171 and up
  mapper->AddClippingPlane(plane);
  const RGBImage image = this->Render();
  int leftPattern = 0, rightBackground = 0;
  for (int y = 0; y < image.Height; ++y)
  {
    for (int x = 0; x < image.Width; ++x)
    {
      const bool background = IsBackground(image.At(x, y));
      leftPattern += x < 168 && !background;
      rightBackground += x >= 174 && background;
    }
  }
  EXPECT_EQ(leftPattern, 0);
  EXPECT_LT(rightBackground, image.Width * image.Height / 50);
  const Motion kept = DecodeMotion(image, 174, 0, image.Width, image.Height, DefaultColours());
  EXPECT_GT(kept.Pairs, 1000);
  EXPECT_LT(AngleDifference(kept.Angle, 0.0) / kDegree, 5.0);
  EXPECT_EQ(DecodeMotion(image, 0, 0, 168, image.Height, DefaultColours()).Pairs, 0);

  // Without the plane the whole grid is patterned again.
  mapper->RemoveAllClippingPlanes();
  const RGBImage whole = this->Render();
  EXPECT_GT(DecodeMotion(whole, 0, 0, 168, whole.Height, DefaultColours()).Pairs, 1000);
}

TEST_F(RAPMapperTest, PolygonOffsetDecidesBetweenCoplanarSurfaces)
{
  const int oldMode = vtkMapper::GetResolveCoincidentTopology();
  vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
  vtkNew<vtkRAPMapper> mapper;
  mapper->SetInputData(QuadGrid(6, 0.0));
  mapper->SetShadingModeToNone();
  this->AddActor(mapper);
  // A red plain surface on the same plane, drawn after it: it wins a tie.
  vtkNew<vtkPolyDataMapper> plain;
  plain->SetInputData(QuadGrid(6, 0.0));
  vtkActor* red = this->AddActor(plain);
  red->GetProperty()->SetColor(1.0, 0.0, 0.0);
  red->GetProperty()->LightingOff();
  this->LookDown(3.0, 3.0, 3.0);
  auto redShare = [](const RGBImage& image) {
    int count = 0;
    for (int y = 0; y < image.Height; ++y)
    {
      for (int x = 0; x < image.Width; ++x)
      {
        const std::uint8_t* px = image.At(x, y);
        count += px[0] > 240 && px[1] < 15 && px[2] < 15;
      }
    }
    return count / static_cast<double>(image.Width * image.Height);
  };
  RGBImage image = this->Render();
  EXPECT_GT(redShare(image), 0.95);
  // Pulled towards the camera by its own offset: the pattern wins.
  mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(-4.0, -40.0);
  image = this->Render();
  EXPECT_LT(redShare(image), 0.01);
  EXPECT_LE(this->MedianError(image, 0.0), 5.0);
  vtkMapper::SetResolveCoincidentTopology(oldMode);
}

TEST_F(RAPMapperTest, HardwareSelectionReportsTheInputCells)
{
  auto mesh = JitteredMixedGrid(6);
  vtkNew<vtkIdTypeArray> global;
  global->SetName("GlobalCellId");
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    global->InsertNextValue(1000 + 7 * c);
  }
  mesh->GetCellData()->AddArray(global);
  vtkNew<vtkRAPMapper> mapper;
  mapper->SetInputData(mesh);
  this->AddActor(mapper);
  this->LookDown(3.0, 3.0, 3.0);
  const RGBImage before = this->Render();
  EXPECT_GT(DecodeMotion(before, 0, 0, 512, 512, DefaultColours()).Pairs, 1000);
  // The split copy has other cells and points than the input.
  ASSERT_GT(mapper->GetNumberOfRenderedPoints(), 2 * mesh->GetNumberOfPoints());
  ASSERT_GT(mapper->GetNumberOfRenderedTriangles(), mesh->GetNumberOfCells());

  for (const char* idArray : { static_cast<const char*>(nullptr), "GlobalCellId" })
  {
    mapper->SetCellIdArrayName(idArray);
    vtkNew<vtkHardwareSelector> selector;
    selector->SetRenderer(this->Renderer);
    selector->SetFieldAssociation(vtkDataObject::FIELD_ASSOCIATION_CELLS);
    selector->SetArea(0, 0, 511, 511);
    ASSERT_TRUE(selector->CaptureBuffers());
    int compared = 0, agreed = 0;
    for (unsigned int y = 4; y < 512; y += 9)
    {
      for (unsigned int x = 4; x < 512; x += 9)
      {
        const vtkIdType expected = CellUnderPixel(this->Renderer, mesh, x + 0.5, y + 0.5, 1.5);
        if (expected == -2)
        {
          continue;
        }
        const unsigned int pos[2] = { x, y };
        const vtkHardwareSelector::PixelInformation info = selector->GetPixelInformation(pos);
        const vtkIdType got = info.Valid ? info.AttributeID : -1;
        const vtkIdType want = expected < 0 ? -1 : (idArray ? 1000 + 7 * expected : expected);
        ++compared;
        agreed += got == want;
        EXPECT_EQ(got, want) << "pixel " << x << ", " << y << (idArray ? " (GlobalCellId)" : "");
      }
    }
    selector->ClearBuffers();
    EXPECT_GT(compared, 2000);
    EXPECT_EQ(agreed, compared);
  }
  // Point selection: the input point drawn at a projected inner point's pixel.
  {
    vtkNew<vtkHardwareSelector> selector;
    selector->SetRenderer(this->Renderer);
    selector->SetFieldAssociation(vtkDataObject::FIELD_ASSOCIATION_POINTS);
    selector->SetArea(0, 0, 511, 511);
    ASSERT_TRUE(selector->CaptureBuffers());
    int compared = 0, agreed = 0;
    for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
    {
      double w[3];
      mesh->GetPoint(p, w);
      this->Renderer->SetWorldPoint(w[0], w[1], w[2], 1.0);
      this->Renderer->WorldToDisplay();
      const double* d = this->Renderer->GetDisplayPoint();
      if (d[0] < 2.0 || d[1] < 2.0 || d[0] > 510.0 || d[1] > 510.0)
      {
        continue;
      }
      const unsigned int pos[2] = { static_cast<unsigned int>(d[0]),
        static_cast<unsigned int>(d[1]) };
      const vtkHardwareSelector::PixelInformation info = selector->GetPixelInformation(pos);
      ++compared;
      agreed += info.Valid && info.AttributeID == p;
    }
    selector->ClearBuffers();
    EXPECT_GT(compared, 20);
    EXPECT_EQ(agreed, compared);
  }

  // Selection leaves the picture as it was.
  mapper->SetCellIdArrayName(nullptr);
  EXPECT_EQ(this->Render().Data, before.Data);
}

TEST_F(RAPMapperTest, StaticBoundsAndReleasedResources)
{
  // A plane source: 6 x 6 quads on [0, 6]^2 whose texture coordinates span
  // one unit, six tiles across at PatternScale 6.
  vtkNew<vtkPlaneSource> source;
  source->SetOrigin(0.0, 0.0, 0.0);
  source->SetPoint1(6.0, 0.0, 0.0);
  source->SetPoint2(0.0, 6.0, 0.0);
  source->SetResolution(6, 6);
  vtkNew<vtkRAPMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->SetPatternScale(6.0);
  mapper->SetShadingModeToNone();
  this->AddActor(mapper);
  this->LookDown(3.0, 3.0, 3.0);
  const RGBImage first = this->Render();
  EXPECT_LE(this->MedianError(first, 0.0), 5.0);

  // GetBounds: the input's.
  double bounds[6];
  mapper->GetBounds(bounds);
  const double* inputBounds = source->GetOutput()->GetBounds();
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_EQ(bounds[i], inputBounds[i]) << i;
  }

  // Static: the mapper does not update its input, so the moved plane is not seen.
  mapper->StaticOn();
  source->SetCenter(103.0, 3.0, 0.0);
  RGBImage image = this->Render();
  EXPECT_EQ(image.Data, first.Data);
  mapper->StaticOff();
  image = this->Render();
  EXPECT_TRUE(IsBackground(image.At(256, 256)));
  mapper->GetBounds(bounds);
  EXPECT_EQ(bounds[0], 100.0);

  // After ReleaseGraphicsResources the next render rebuilds the same picture.
  source->SetCenter(3.0, 3.0, 0.0);
  image = this->Render();
  EXPECT_EQ(image.Data, first.Data);
  mapper->ReleaseGraphicsResources(this->Window);
  image = this->Render();
  EXPECT_EQ(image.Data, first.Data);
}

TEST_F(RAPMapperTest, InputArraysChosenByIndexGiveTheSamePicture)
{
  vtkNew<vtkRAPMapper> mapper;
  mapper->SetInputData(QuadGrid(6, 60.0 * kDegree));
  mapper->SetShadingModeToNone();
  this->AddActor(mapper);
  this->LookDown(3.0, 3.0, 3.0);
  const RGBImage reference = this->Render();
  EXPECT_LE(this->MedianError(reference, 60.0 * kDegree), 5.0);

  // The direction renamed and chosen with SetInputArrayToProcess.
  auto renamed = QuadGrid(6, 60.0 * kDegree);
  renamed->GetPointData()->GetArray("RAPDirection")->SetName("MyDirection");
  mapper->SetInputData(renamed);
  mapper->SetInputArrayToProcess(vtkRAPMapper::DIRECTION_ARRAY, 0, 0,
    vtkDataObject::FIELD_ASSOCIATION_POINTS, "MyDirection");
  EXPECT_STREQ(mapper->GetDirectionArrayName(), "MyDirection");
  EXPECT_EQ(this->Render().Data, reference.Data);

  // The same direction as a cell array, chosen as cells.
  auto onCells = QuadGrid(6, 0.0);
  onCells->GetPointData()->RemoveArray("RAPDirection");
  vtkNew<vtkDoubleArray> cellDirection;
  cellDirection->SetName("CellDirection");
  cellDirection->SetNumberOfComponents(3);
  for (vtkIdType c = 0; c < onCells->GetNumberOfCells(); ++c)
  {
    cellDirection->InsertNextTuple3(std::cos(60.0 * kDegree), std::sin(60.0 * kDegree), 0.0);
  }
  onCells->GetCellData()->AddArray(cellDirection);
  mapper->SetInputData(onCells);
  mapper->SetInputArrayToProcess(vtkRAPMapper::DIRECTION_ARRAY, 0, 0,
    vtkDataObject::FIELD_ASSOCIATION_CELLS, "CellDirection");
  EXPECT_EQ(this->Render().Data, reference.Data);

  // Set*ArrayName forwards: the name back to the default association; an
  // empty name turns the array off (slice 0, motion along +s).
  mapper->SetInputData(QuadGrid(6, 60.0 * kDegree));
  mapper->SetDirectionArrayName("RAPDirection");
  EXPECT_EQ(this->Render().Data, reference.Data);
  mapper->SetDirectionArrayName(nullptr);
  EXPECT_EQ(mapper->GetDirectionArrayName(), nullptr);
  EXPECT_LE(this->MedianError(this->Render(), 0.0), 5.0);
}

// rap::PointNormals, the one rule for the point normals that the mapper
// shades with and vtkRAPIllusion projects and checks the field with: the
// mesh's own when asked for and usable; else computed, one per point (ids
// kept), radial on a sphere; zero (UnitPointNormals) where no polygon uses a
// point.
TEST(PointNormals, GivenOrComputedOnePerPoint)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  sphere->SetRadius(2.0);
  sphere->Update();
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(sphere->GetOutput());
  vtkDataArray* given = mesh->GetPointData()->GetNormals();
  ASSERT_NE(given, nullptr);
  vtkSmartPointer<vtkPolyData> owner;
  EXPECT_EQ(rap::PointNormals(mesh, owner), given);
  EXPECT_EQ(owner, nullptr);

  // Given normals that point the wrong way are still the mesh's own; without
  // them (useGiven false, or none) the computed ones are radial.
  for (vtkIdType i = 0; i < given->GetNumberOfTuples(); ++i)
  {
    given->SetTuple3(i, 0.0, 0.0, 1.0);
  }
  vtkDataArray* computed = rap::PointNormals(mesh, owner, false);
  ASSERT_NE(computed, nullptr);
  ASSERT_NE(owner, nullptr);
  EXPECT_NE(computed, given);
  ASSERT_EQ(computed->GetNumberOfTuples(), mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3], n[3];
    mesh->GetPoint(i, p);
    computed->GetTuple(i, n);
    const double radial = (p[0] * n[0] + p[1] * n[1] + p[2] * n[2]) / 2.0;
    EXPECT_GT(std::abs(radial), 0.99) << i;
  }
  const std::vector<Eigen::Vector3d> fromGiven = rap::UnitPointNormals(mesh);
  EXPECT_EQ(fromGiven[5], Eigen::Vector3d(0, 0, 1));

  // A point that no polygon uses: zero, and the others keep their ids.
  mesh->GetPointData()->SetNormals(nullptr);
  mesh->GetPoints()->InsertNextPoint(10.0, 0.0, 0.0);
  const std::vector<Eigen::Vector3d> unit = rap::UnitPointNormals(mesh);
  ASSERT_EQ(static_cast<vtkIdType>(unit.size()), mesh->GetNumberOfPoints());
  EXPECT_EQ(unit.back(), Eigen::Vector3d::Zero());
  double p[3];
  mesh->GetPoint(7, p);
  EXPECT_NEAR(std::abs(unit[7].dot(Eigen::Vector3d(p[0], p[1], p[2]) / 2.0)), 1.0, 0.01);
  EXPECT_NEAR(unit[7].norm(), 1.0, 1e-12);
}
