// The shape cue in rendered pictures: crest-like curves on a plane, their
// field from vtkTensorFieldPropagate, vtkRAPOrient and vtkRAPMapper, seen from
// above. Decoded from the picture, the motion on the two sides of every curve
// runs opposite ways along it, also beyond an open curve's ends (along the
// continuations, which follow the field), and vtkFlowAdjust's measure says the
// same. The pictures are written to the build folder to be looked at.
#include "rapMath.h"
#include "rapOpposition.h"
#include "rapPatterns.h"
#include "rapRenderFixture.h"
#include "rapTestMeshes.h"
#include "rapTestPolyData.h"
#include "vtkFlowAdjust.h"
#include "vtkRAPMapper.h"
#include "vtkRAPOrient.h"
#include "vtkTensorFieldPropagate.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkMatrix4x4.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"

#include <cmath>
#include <vector>

using namespace rap;
using namespace rap::test;

namespace
{
constexpr double kPi = rap::Pi;

vtkSmartPointer<vtkPolyData> Polylines(const std::vector<std::vector<Vec3>>& lines)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  for (const auto& line : lines)
  {
    cells->InsertNextCell(static_cast<int>(line.size()));
    for (const Vec3& p : line)
    {
      cells->InsertCellPoint(points->InsertNextPoint(p.data()));
    }
  }
  poly->SetPoints(points);
  poly->SetLines(cells);
  return poly;
}

std::vector<Vec3> Segment(const Vec3& a, const Vec3& b, int n)
{
  std::vector<Vec3> line;
  for (int k = 0; k <= n; ++k)
  {
    line.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  return line;
}
}

class OppositionRenderingTest : public OffscreenRenderTest
{
protected:
  // Plane [0, 2] x [0, 1], the curves propagated into a line field, oriented,
  // drawn from above in a 1000 x 500 picture (500 pixels per unit).
  RGBImage Draw(vtkPolyData* curves, const char* file, vtkFlowAdjust* measure)
  {
    MeshData grid = PlaneGrid(160, 2.0);
    for (Vec3& p : grid.Points)
    {
      p.y() *= 0.5;
    }
    auto plane = ToPolyData(grid);
    this->Propagate->SetInputData(plane);
    this->Propagate->SetCurvesData(curves);
    this->Orient->SetInputConnection(this->Propagate->GetOutputPort());
    this->Orient->SetCurvesData(curves);
    this->Orient->SetRAPSize(0.06);
    this->Orient->SetCurveTolerance(0.02);
    vtkNew<vtkRAPMapper> mapper;
    mapper->SetInputConnection(this->Orient->GetOutputPort());
    mapper->SetShadingModeToNone();
    this->CatchErrors(mapper);
    this->CatchErrors(this->Orient);
    this->CatchErrors(this->Propagate);
    this->SetSize(1000, 500);
    this->AddActor(mapper);
    this->LookDown(1.0, 0.5, 0.5);
    const RGBImage image = this->Render();
    WritePNG(image, std::string(RAP_TEST_OUTPUT_DIR) + "/" + file);
    measure->SetInputConnection(this->Orient->GetOutputPort());
    measure->SetCurvesConnection(this->Orient->GetOutputPort(2));
    measure->SetCamera(this->Renderer->GetActiveCamera());
    measure->SetImageSize(1000, 500);
    measure->AdjustOff();
    measure->Update();
    return image;
  }

  // Decoded motion angle in the 40 x 40 pixel window centred at world (x, y).
  Motion At(const RGBImage& image, double x, double y)
  {
    const int px = static_cast<int>(std::lround(x * 500.0)), py = static_cast<int>(std::lround(y * 500.0));
    return DecodeMotion(image, px - 20, py - 20, px + 20, py + 20, PatternStyle().Colours);
  }

  // Along the line y = y0 for x in the given ranges, windows 0.06 above and
  // below: the share of clear pairs whose motions run opposite ways along x.
  double OppositeAcross(const RGBImage& image, double y0, const std::vector<std::pair<double, double>>& xs,
    int& pairs)
  {
    int opposite = 0;
    pairs = 0;
    for (const auto& range : xs)
    {
      for (double x = range.first; x <= range.second + 1e-9; x += 0.04)
      {
        const Motion above = At(image, x, y0 + 0.06), below = At(image, x, y0 - 0.06);
        if (above.Pairs < 400 || below.Pairs < 400 || above.Strength <= 0.0 || below.Strength <= 0.0)
        {
          continue;
        }
        ++pairs;
        // Both along the field (x), and opposite.
        const bool along = std::abs(std::cos(above.Angle)) > 0.8 && std::abs(std::cos(below.Angle)) > 0.8;
        opposite += along && AngleDifference(above.Angle, below.Angle) > 2.0 * kPi / 3.0 ? 1 : 0;
      }
    }
    return pairs > 0 ? static_cast<double>(opposite) / pairs : 0.0;
  }

  vtkNew<vtkTensorFieldPropagate> Propagate;
  vtkNew<vtkRAPOrient> Orient;
};

TEST_F(OppositionRenderingTest, OpenCurveOppositeAlongItAndBeyondItsEnds)
{
  // One open curve along y = 0.5 from x = 0.6 to 1.4: the field runs along
  // it, the flows on its two sides run opposite ways along its whole length,
  // and on along the continuations to both sides of the plane.
  auto curves = Polylines({ Segment(Vec3(0.6, 0.5, 0.0), Vec3(1.4, 0.5, 0.0), 40) });
  vtkNew<vtkFlowAdjust> measure;
  const RGBImage image = this->Draw(curves, "TestOppositionOpenCurve.png", measure);
  ASSERT_TRUE(this->Errors.empty()) << this->Errors[0];
  int pairs = 0;
  EXPECT_GE(this->OppositeAcross(image, 0.5, { { 0.7, 1.3 } }, pairs), 0.9);
  EXPECT_GE(pairs, 12);
  EXPECT_GE(this->OppositeAcross(image, 0.5, { { 0.15, 0.45 }, { 1.55, 1.85 } }, pairs), 0.9)
    << "the continuations beyond the ends";
  EXPECT_GE(pairs, 12);
  EXPECT_GT(this->Orient->GetContinuationLength(), 1.0);
  EXPECT_GT(measure->GetVisibleCurveLength(), 350.0);
  EXPECT_GE(measure->GetOppositeShare(), 0.95);
  EXPECT_LE(measure->GetAlignedShare(), 0.02);
  // Away from the line, windows move along x too (the field is the curve's).
  const Motion far = this->At(image, 1.0, 0.2);
  EXPECT_GT(std::abs(std::cos(far.Angle)), 0.9);
}

TEST_F(OppositionRenderingTest, TwoCrossingOpenCurves)
{
  // A horizontal and a slanted open curve crossing at (1, 0.5): the line
  // field bends between them, and the flows are opposite across both.
  const Vec3 c(1.0, 0.5, 0.0);
  const Vec3 d(std::cos(kPi / 3.0), std::sin(kPi / 3.0), 0.0);
  auto curves = Polylines({ Segment(Vec3(0.45, 0.5, 0.0), Vec3(1.55, 0.5, 0.0), 55),
    Segment(c - 0.36 * d, c + 0.36 * d, 36) });
  vtkNew<vtkFlowAdjust> measure;
  const RGBImage image = this->Draw(curves, "TestOppositionCrossingCurves.png", measure);
  ASSERT_TRUE(this->Errors.empty()) << this->Errors[0];
  int pairs = 0;
  // Along the horizontal curve, away from the crossing where the field turns.
  EXPECT_GE(this->OppositeAcross(image, 0.5, { { 0.5, 0.8 }, { 1.2, 1.5 } }, pairs), 0.85);
  EXPECT_GE(pairs, 10);
  EXPECT_GT(measure->GetVisibleCurveLength(), 600.0);
  EXPECT_GE(measure->GetOppositeShare(), 0.85);
  EXPECT_GE(this->Orient->GetBoundaryAgreement(), 0.95);
}

// Seen obliquely, RAPs appear to move across their bands: along the screen
// gradient of the phase (rap::ScreenMotion, what vtkFlowAdjust measures and
// turns regions by), not along the projected motion vector. A plane with a
// uniform vector field, tilted away from the camera, the field diagonal to
// the foreshortening: the decoded motion follows ScreenMotion, which a brute
// force construction of the bands' on-screen normal confirms, and the
// projected vector is off by more than the decode's error.
TEST_F(OppositionRenderingTest, ObliqueViewMotionIsAcrossTheBands)
{
  auto plane = ToPolyData(PlaneGrid(120, 2.0));
  const Vec3 m = Vec3(1.0, 1.0, 0.0).normalized();
  AddPointField(plane, "Field", [&m](const Vec3&) { return m; });
  this->Orient->SetInputData(plane);
  this->Orient->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Field");
  this->Orient->SetSymmetry(1);
  this->Orient->SetRAPSize(0.08);
  vtkNew<vtkRAPMapper> mapper;
  mapper->SetInputConnection(this->Orient->GetOutputPort());
  mapper->SetShadingModeToNone();
  this->CatchErrors(mapper);
  this->CatchErrors(this->Orient);
  const int w = 800, h = 600;
  this->SetSize(w, h);
  this->AddActor(mapper);
  // Looking at the plane's centre from 20 degrees above it.
  const Vec3 centre(1.0, 1.0, 0.0);
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  camera->ParallelProjectionOff();
  camera->SetFocalPoint(centre.data());
  const double e = 20.0 * kPi / 180.0;
  camera->SetPosition(1.0, 1.0 - 2.0 * std::cos(e), 2.0 * std::sin(e));
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  this->Renderer->ResetCameraClippingRange();
  const RGBImage image = this->Render();
  ASSERT_TRUE(this->Errors.empty()) << this->Errors[0];
  WritePNG(image, std::string(RAP_TEST_OUTPUT_DIR) + "/TestOppositionOblique.png");

  // Pixels of a world point (row 0 at the bottom, as the picture's).
  vtkMatrix4x4* matrix = camera->GetCompositeProjectionTransformMatrix(double(w) / h, -1, 1);
  auto pixel = [&](const Vec3& p) {
    double in[4] = { p.x(), p.y(), p.z(), 1.0 }, out[4];
    matrix->MultiplyPoint(in, out);
    return Eigen::Vector2d(0.5 * w * (out[0] / out[3] + 1.0), 0.5 * h * (out[1] / out[3] + 1.0));
  };
  const double eps = 1e-6;
  Eigen::Matrix<double, 2, 3> jacobian;
  for (int k = 0; k < 3; ++k)
  {
    jacobian.col(k) = (pixel(centre + eps * Vec3::Unit(k)) - pixel(centre)) / eps;
  }
  const Vec3 normal(0.0, 0.0, 1.0);
  const Eigen::Vector2d predicted = ScreenMotion(jacobian, normal, m);
  // Brute force: the bands' on-screen direction is where the iso-line
  // (along normal x m) goes; motion is its normal, towards growing phase.
  const Eigen::Vector2d iso = pixel(centre + eps * normal.cross(m)) - pixel(centre);
  Eigen::Vector2d across(-iso.y(), iso.x());
  across.normalize();
  if (across.dot(pixel(centre + eps * m) - pixel(centre)) < 0.0)
  {
    across = -across;
  }
  EXPECT_LT((predicted - across).norm(), 1e-4);
  const Eigen::Vector2d projected = (jacobian * m).normalized();
  const double split = std::acos(std::min(1.0, predicted.dot(projected)));
  EXPECT_GT(split, 15.0 * kPi / 180.0) << "the view must be oblique enough to tell them apart";

  const Eigen::Vector2d c = pixel(centre);
  const Motion decoded = DecodeMotion(image, int(c.x()) - 60, int(c.y()) - 40, int(c.x()) + 60,
    int(c.y()) + 40, PatternStyle().Colours);
  ASSERT_GT(decoded.Pairs, 1000);
  const double angle = std::atan2(predicted.y(), predicted.x());
  const double old = std::atan2(projected.y(), projected.x());
  std::printf("oblique plane: decoded %.1f deg, ScreenMotion %.1f deg, projected vector %.1f deg\n",
    decoded.Angle * 180.0 / kPi, angle * 180.0 / kPi, old * 180.0 / kPi);
  EXPECT_LT(AngleDifference(decoded.Angle, angle), 6.0 * kPi / 180.0);
  EXPECT_GT(AngleDifference(decoded.Angle, old), 10.0 * kPi / 180.0);
}
