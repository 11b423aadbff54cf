// Curve design in vtkRAPInteractiveView, driven as a user would drive it:
// mouse and key events sent to the interactor of an on-screen window (Xvfb).
// The surface is a noisy roof (two slopes meeting at a sharp ridge along y),
// whose one salient crest line is the ridge. The test orbits, enters curve
// mode, hovers the ridge (drawn highlighted), clicks it away, draws a curve
// across the roof (points clicked on the surface, one of them dragged to a
// new place and one deleted), and asserts what the picture shows afterwards,
// decoded from the rendered image: the motion on the two sides of the new
// curve runs opposite ways, and across the removed ridge, where it ran
// opposite ways before, it now runs the same way. The edited curves saved
// as .vtp come back unchanged, and rap-illusion --field curves:FILE makes
// from them the picture a vtkRAPIllusion makes from the view's curves.
// Through the edits the curves keep their places on the surface (the
// SurfaceEdge arrays), so that the propagation puts every segment on its
// face without a search. On a scanned-looking surface dense with crest
// lines, a click removes a crest only within CurvePickDistance of it on
// screen, and a shift-click always draws.
#include "rapPatterns.h"
#include "rapPolyData.h"
#include "rapProgramFixture.h"
#include "rapTestIllusion.h"
#include "rapTestImages.h"
#include "rapTestShapes.h"
#include "vtkRAPIllusion.h"
#include "vtkRAPInteractiveView.h"
#include "vtkTensorFieldPropagate.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

using namespace rap::test;

namespace {
const int kWidth = 360, kHeight = 270;
const double kRidge = 0.45; // the roof's height at the ridge x = 0

double RoofHeight(double x)
{
  return kRidge * (1.0 - std::abs(x));
}

// The roof over [-1, 1]^2: a grid of n x n points (the ridge's column in the
// middle), triangulated with alternating diagonals (or quads), with
// scanner-like noise.
vtkSmartPointer<vtkPolyData> Roof(int n = 61, bool quads = false)
{
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 0.003);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double x = -1.0 + 2.0 * i / (n - 1), y = -1.0 + 2.0 * j / (n - 1);
      points->InsertNextPoint(
        x + 0.3 * noise(random), y + 0.3 * noise(random), RoofHeight(x) + noise(random));
    }
  }
  vtkNew<vtkCellArray> triangles;
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const vtkIdType a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      const vtkIdType t1[2][3] = { { a, b, d }, { a, d, c } };
      const vtkIdType t2[2][3] = { { a, b, c }, { b, d, c } };
      const auto& pair = (i + j) % 2 ? t1 : t2;
      if (quads)
      {
        const vtkIdType quad[4] = { a, b, d, c };
        triangles->InsertNextCell(4, quad);
        continue;
      }
      triangles->InsertNextCell(3, pair[0]);
      triangles->InsertNextCell(3, pair[1]);
    }
  }
  auto roof = vtkSmartPointer<vtkPolyData>::New();
  roof->SetPoints(points);
  roof->SetPolys(triangles);
  return roof;
}

// The cell of curves that lies along the ridge (|x| small, long in y), or -1.
vtkIdType RidgeCell(vtkPolyData* curves)
{
  if (!curves || !curves->GetLines())
  {
    return -1;
  }
  vtkIdType count;
  const vtkIdType* ids;
  vtkIdType cell = 0;
  vtkCellArray* lines = curves->GetLines();
  for (lines->InitTraversal(); lines->GetNextCell(count, ids); ++cell)
  {
    double lo = VTK_DOUBLE_MAX, hi = -VTK_DOUBLE_MAX, wide = 0.0;
    for (vtkIdType i = 0; i < count; ++i)
    {
      const double* p = curves->GetPoint(ids[i]);
      lo = std::min(lo, p[1]);
      hi = std::max(hi, p[1]);
      wide = std::max(wide, std::abs(p[0]));
    }
    if (wide < 0.06 && hi - lo > 1.0)
    {
      return cell;
    }
  }
  return -1;
}

// Points of curves whose surface location (SurfaceEdge, SurfaceEdgeWeight)
// is unknown or does not hold on mesh, as the propagation reads them.
vtkIdType UnlocatedPoints(vtkPolyData* curves, vtkPolyData* mesh)
{
  rap::PolyDataMesh surface;
  std::string error;
  if (!surface.Build(
        mesh, error, rap::SurfaceMesh::BuildLevel::Full, rap::PolyDataMesh::Repair::Full))
  {
    ADD_FAILURE() << error;
    return -1;
  }
  const std::vector<rap::MeshLocation> locations =
    rap::ReadCurveLocations(curves, surface, "SurfaceEdge", "SurfaceEdgeWeight");
  if (locations.empty())
  {
    return curves->GetNumberOfPoints();
  }
  vtkIdType unknown = 0;
  for (const rap::MeshLocation& l : locations)
  {
    unknown += !l.IsKnown();
  }
  return unknown;
}

// The segments of curves that a propagation on mesh puts on their faces from
// their locations, and all its segments.
std::array<vtkIdType, 2> LocatedSegments(vtkPolyData* curves, vtkPolyData* mesh)
{
  vtkNew<vtkTensorFieldPropagate> propagate;
  propagate->SetInputData(mesh);
  propagate->SetCurvesData(curves);
  propagate->Update();
  return { propagate->GetNumberOfLocatedCurveSegments(), propagate->GetNumberOfCurveSegments() };
}

// Points of curves near the ridge away from the middle (|x| < 0.06, |y| > 0.2).
int PointsOnTheRidge(vtkPolyData* curves)
{
  int near = 0;
  for (vtkIdType i = 0; curves && i < curves->GetNumberOfPoints(); ++i)
  {
    const double* p = curves->GetPoint(i);
    near += std::abs(p[0]) < 0.06 && std::abs(p[1]) > 0.2;
  }
  return near;
}
}

class RapCurveDesign
  : public ProgramTest
  , protected InteractiveWindow
{
protected:
  void SetUp() override
  {
    ProgramTest::SetUp();
    this->Mesh = this->MakeMesh();
    this->Window->SetMultiSamples(0);
    this->Open(kWidth, kHeight);
    vtkRAPIllusion* illusion = this->View->GetIllusion();
    illusion->SetInputData(this->Mesh);
    illusion->SetRAPSize(20);
    illusion->SetView(vtkRAPIllusion::VIEW_MINUS_Z); // from above, the ridge up the picture
    this->Configure(illusion);
    this->Interactor->Initialize();
    ASSERT_TRUE(this->View->Initialize()) << this->View->GetStatusText();
  }

  virtual vtkSmartPointer<vtkPolyData> MakeMesh() { return Roof(); }
  virtual void Configure(vtkRAPIllusion*) {}

  // Where the roof's point (x, y) shows in the window.
  std::array<double, 2> Display(double x, double y)
  {
    vtkRenderer* renderer = this->View->GetRenderer();
    renderer->SetWorldPoint(x, y, RoofHeight(x), 1.0);
    renderer->WorldToDisplay();
    const double* d = renderer->GetDisplayPoint();
    return { d[0], d[1] };
  }

  void Event(unsigned long event, const std::array<double, 2>& at)
  {
    this->Interactor->SetEventInformation(
      static_cast<int>(std::lround(at[0])), static_cast<int>(std::lround(at[1])), 0, this->Shift);
    this->Interactor->InvokeEvent(event);
  }

  void Click(const std::array<double, 2>& at)
  {
    this->Event(vtkCommand::MouseMoveEvent, at);
    this->Event(vtkCommand::LeftButtonPressEvent, at);
    this->Event(vtkCommand::LeftButtonReleaseEvent, at);
  }

  // A left-button drag in steps, as the X server would send it.
  void Drag(const std::array<double, 2>& from, const std::array<double, 2>& to)
  {
    this->Event(vtkCommand::MouseMoveEvent, from);
    this->Event(vtkCommand::LeftButtonPressEvent, from);
    for (int i = 1; i <= 8; ++i)
    {
      this->Event(vtkCommand::MouseMoveEvent,
        { from[0] + (to[0] - from[0]) * i / 8, from[1] + (to[1] - from[1]) * i / 8 });
    }
    this->Event(vtkCommand::LeftButtonReleaseEvent, to);
  }

  // The decoded motion angle in a square window of the picture about the
  // roof's point (x, y); NaN when too few pixels decode.
  double MotionAt(const RGBImage& picture, double x, double y)
  {
    const std::array<double, 2> c = this->Display(x, y);
    const int h = 11, cx = static_cast<int>(c[0]), cy = static_cast<int>(c[1]);
    const Motion m =
      DecodeMotion(picture, cx - h, cy - h, cx + h, cy + h, rap::PatternStyle().Colours);
    return m.Pairs > 150 ? m.Angle : std::nan("");
  }

  // Angles between the motions on the two sides of a line, at pairs of roof
  // points (x, y) and (x', y'); each NaN-free pair gives one.
  std::vector<double> Across(const RGBImage& picture,
    const std::vector<std::array<double, 4>>& pairs)
  {
    std::vector<double> angles;
    for (const auto& p : pairs)
    {
      const double a = this->MotionAt(picture, p[0], p[1]), b = this->MotionAt(picture, p[2], p[3]);
      if (!std::isnan(a) && !std::isnan(b))
      {
        angles.push_back(AngleDifference(a, b));
      }
    }
    return angles;
  }

  // Green pixels (the hovered curve's colour) within r pixels of a point of the window.
  int GreenNear(const std::array<double, 2>& at, int r = 12)
  {
    const RGBImage window = Capture(this->Window);
    int green = 0;
    for (int y = static_cast<int>(at[1]) - r; y <= static_cast<int>(at[1]) + r; ++y)
    {
      for (int x = static_cast<int>(at[0]) - r; x <= static_cast<int>(at[0]) + r; ++x)
      {
        if (x >= 0 && y >= 0 && x < window.Width && y < window.Height)
        {
          const std::uint8_t* p = window.At(x, y);
          green += p[1] > 200 && p[0] < 80 && p[2] < 80;
        }
      }
    }
    return green;
  }

  vtkSmartPointer<vtkPolyData> Mesh;
  int Shift = 0; // the shift key held in the mouse events
};

// Pairs of points on the two sides of the ridge (x = -+0.2), away from the
// new curve (y = 0), and on the two sides of the new curve (y = -+0.2).
const std::vector<std::array<double, 4>> kAcrossRidge = { { -0.2, 0.45, 0.2, 0.45 },
  { -0.2, 0.65, 0.2, 0.65 },
  { -0.2, -0.45, 0.2, -0.45 },
  { -0.2, -0.65, 0.2, -0.65 } };
const std::vector<std::array<double, 4>> kAcrossCurve = { { -0.65, -0.2, -0.65, 0.2 },
  { -0.4, -0.2, -0.4, 0.2 },
  { 0.4, -0.2, 0.4, 0.2 },
  { 0.65, -0.2, 0.65, 0.2 } };

TEST_F(RapCurveDesign, RemoveTheRidgeAndDrawACurveAcross)
{
  vtkRAPIllusion* illusion = this->View->GetIllusion();
  ASSERT_GE(RidgeCell(illusion->GetSalientCurves()), 0) << "the ridge is a crest line";
  this->Key('h');

  // An orbit, from the background (the picture's corner).
  this->Drag({ 30.0, 30.0 }, { 50.0, 40.0 });
  ASSERT_TRUE(this->View->GetShowingPicture()) << this->View->GetStatusText();
  const RGBImage before = FromImageData(this->View->GetPicture());
  const std::vector<double> ridgeBefore = this->Across(before, kAcrossRidge);
  ASSERT_GE(ridgeBefore.size(), 3u);
  EXPECT_GT(Median(ridgeBefore), 2.1) << "the ridge separates opposite flows";
  WritePNG(before, std::string(RAP_TEST_OUTPUT_DIR) + "/curve_design_before.png");

  // Curve mode: the ridge is highlighted under the mouse, and a click removes it.
  this->Key('c');
  ASSERT_TRUE(this->View->GetCurveMode());
  const vtkIdType ridge = RidgeCell(this->View->GetCurves());
  ASSERT_GE(ridge, 0);
  const vtkIdType curves = this->View->GetCurves()->GetNumberOfLines();
  EXPECT_EQ(curves, illusion->GetNumberOfCurves());
  const std::array<double, 2> onRidge = this->Display(0.0, 0.5);
  const int greenBefore = this->GreenNear(onRidge);
  this->Event(vtkCommand::MouseMoveEvent, onRidge);
  EXPECT_EQ(this->View->PickCurve(onRidge[0], onRidge[1]), ridge);
  EXPECT_GT(this->GreenNear(onRidge), greenBefore + 15) << "the hovered ridge is drawn green";
  WritePNG(Capture(this->Window), std::string(RAP_TEST_OUTPUT_DIR) + "/curve_design_hover.png");
  this->Click(onRidge);
  ASSERT_STREQ(illusion->GetFailedStage(), "") << this->View->GetStatusText();
  EXPECT_TRUE(this->View->GetShowingPicture());
  EXPECT_EQ(this->View->GetCurves()->GetNumberOfLines(), curves - 1);
  EXPECT_LT(RidgeCell(this->View->GetCurves()), 0);
  EXPECT_EQ(illusion->GetNumberOfCurves(), curves - 1) << this->View->GetStatusText();
  // The crest lines that stay keep their places on the surface.
  EXPECT_EQ(UnlocatedPoints(this->View->GetCurves(), this->Mesh), 0);

  // A curve across the roof: three clicks, the third dragged from off the
  // line onto it, a fourth deleted with 'x', then 'f'.
  this->Click(this->Display(-0.8, 0.0));
  this->Click(this->Display(0.0, 0.0));
  this->Click(this->Display(0.8, 0.4));
  EXPECT_EQ(this->View->GetNumberOfDrawnPoints(), 3);
  this->Drag(this->Display(0.8, 0.4), this->Display(0.8, 0.0));
  this->Click(this->Display(0.5, -0.6));
  EXPECT_EQ(this->View->GetNumberOfDrawnPoints(), 4);
  this->Key('x');
  EXPECT_EQ(this->View->GetNumberOfDrawnPoints(), 3);
  EXPECT_EQ(this->View->GetCurves()->GetNumberOfLines(), curves - 1) << "not finished yet";
  this->Key('f');
  EXPECT_EQ(this->View->GetNumberOfDrawnPoints(), 0);
  ASSERT_EQ(this->View->GetCurves()->GetNumberOfLines(), curves) << this->View->GetStatusText();
  ASSERT_TRUE(this->View->GetShowingPicture()) << this->View->GetStatusText();
  WritePNG(Capture(this->Window), std::string(RAP_TEST_OUTPUT_DIR) + "/curve_design_window.png");

  // The new curve lies on the surface, across it from x = -0.8 to 0.8 along
  // y = 0 (the dragged point moved; the deleted one is not on it).
  vtkPolyData* edited = this->View->GetCurves();
  vtkIdType count;
  const vtkIdType* ids;
  edited->GetCellPoints(curves - 1, count, ids);
  double lo = VTK_DOUBLE_MAX, hi = -VTK_DOUBLE_MAX, off = 0.0;
  for (vtkIdType i = 0; i < count; ++i)
  {
    const double* p = edited->GetPoint(ids[i]);
    lo = std::min(lo, p[0]);
    hi = std::max(hi, p[0]);
    off = std::max(off, std::abs(p[1]));
    EXPECT_LT(std::abs(p[2] - RoofHeight(p[0])), 0.02) << "on the surface";
  }
  EXPECT_LT(lo, -0.7);
  EXPECT_GT(hi, 0.7);
  EXPECT_LT(off, 0.1);
  // The drawn curve's points are surface vertices, and say so: every
  // segment of the edited curves goes on its face without a search.
  EXPECT_EQ(UnlocatedPoints(edited, this->Mesh), 0);
  const std::array<vtkIdType, 2> segments = LocatedSegments(edited, this->Mesh);
  EXPECT_GT(segments[1], 30);
  EXPECT_EQ(segments[0], segments[1]);

  // The chain ran from the propagation on (no crest lines), and the curves
  // that reached it are the edited ones: the ridge is not among them.
  auto executed = StagesExecuted(illusion);
  EXPECT_FALSE(executed["crest lines"]);
  for (const char* stage : { "propagate", "orient", "flow adjust", "render" })
  {
    EXPECT_TRUE(executed[stage]) << stage;
  }
  EXPECT_EQ(illusion->GetFieldSource(), vtkRAPIllusion::FIELD_CURVES);
  EXPECT_EQ(illusion->GetNumberOfCurves(), curves);
  EXPECT_EQ(PointsOnTheRidge(illusion->GetSalientCurves()), 0);
  EXPECT_GT(illusion->GetOppositeShare(), 0.6) << "along the curves, the new one among them";

  // What the picture shows: opposite motions across the new curve, the same
  // motion across the removed ridge.
  const RGBImage after = FromImageData(this->View->GetPicture());
  WritePNG(after, std::string(RAP_TEST_OUTPUT_DIR) + "/curve_design_after.png");
  const std::vector<double> curveAfter = this->Across(after, kAcrossCurve);
  const std::vector<double> ridgeAfter = this->Across(after, kAcrossRidge);
  ASSERT_GE(curveAfter.size(), 3u);
  ASSERT_GE(ridgeAfter.size(), 3u);
  std::printf("across the ridge before %.2f rad, after %.2f; across the new curve %.2f (medians)\n",
    Median(ridgeBefore),
    Median(ridgeAfter),
    Median(curveAfter));
  for (double angle : curveAfter)
  {
    EXPECT_GT(angle, 2.1) << "opposite across the new curve";
  }
  for (double angle : ridgeAfter)
  {
    EXPECT_LT(angle, 1.05) << "the same way across the removed ridge";
  }
}

// 'v' writes the edited curves as .vtp: read back, they are the same
// polylines; rap-illusion --field curves:FILE on the same mesh makes the
// picture that a vtkRAPIllusion makes from the view's curves; 'o' loads them.
TEST_F(RapCurveDesign, SavedCurvesComeBackThroughTheProgram)
{
  this->Key('c');
  const vtkIdType ridge = RidgeCell(this->View->GetCurves());
  ASSERT_GE(ridge, 0);
  ASSERT_TRUE(this->View->RemoveCurve(ridge));
  ASSERT_STREQ(this->View->GetIllusion()->GetFailedStage(), "") << this->View->GetStatusText();
  ASSERT_TRUE(this->View->AddCurvePoint(this->Display(-0.8, 0.1)[0], this->Display(-0.8, 0.1)[1]));
  ASSERT_TRUE(this->View->AddCurvePoint(this->Display(0.8, -0.1)[0], this->Display(0.8, -0.1)[1]));
  ASSERT_TRUE(this->View->FinishCurve());
  ASSERT_STREQ(this->View->GetIllusion()->GetFailedStage(), "") << this->View->GetStatusText();
  vtkPolyData* curves = this->View->GetCurves();
  ASSERT_GT(curves->GetNumberOfLines(), 0);
  // The crest lines left keep their type; the drawn curve (the last cell)
  // is none (0).
  vtkDataArray* types = curves->GetCellData()->GetArray("CrestType");
  ASSERT_NE(types, nullptr);
  ASSERT_EQ(types->GetNumberOfTuples(), curves->GetNumberOfLines());
  for (vtkIdType cell = 0; cell + 1 < curves->GetNumberOfLines(); ++cell)
  {
    EXPECT_GE(types->GetTuple1(cell), 1.0) << cell;
  }
  EXPECT_EQ(types->GetTuple1(curves->GetNumberOfLines() - 1), 0.0);

  const std::string file = this->Dir + "/edited.vtp";
  this->View->SetCurvesFileName(file.c_str());
  this->Key('v');
  ASSERT_NE(std::string(this->View->GetStatusText()).find("wrote"), std::string::npos)
    << this->View->GetStatusText();
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* read = reader->GetOutput();
  ASSERT_EQ(read->GetNumberOfLines(), curves->GetNumberOfLines());
  ASSERT_EQ(read->GetNumberOfPoints(), curves->GetNumberOfPoints());
  for (vtkIdType cell = 0; cell < curves->GetNumberOfCells(); ++cell)
  {
    vtkIdType n1, n2;
    const vtkIdType *ids1, *ids2;
    curves->GetCellPoints(cell, n1, ids1);
    read->GetCellPoints(cell, n2, ids2);
    ASSERT_EQ(n1, n2);
    for (vtkIdType i = 0; i < n1; ++i)
    {
      double a[3], b[3];
      curves->GetPoint(ids1[i], a);
      read->GetPoint(ids2[i], b);
      EXPECT_EQ(vtkMath::Distance2BetweenPoints(a, b), 0.0);
    }
  }
  // With their places on the surface and their cell arrays.
  EXPECT_EQ(UnlocatedPoints(read, this->Mesh), 0);
  vtkDataArray* readTypes = read->GetCellData()->GetArray("CrestType");
  ASSERT_NE(readTypes, nullptr);
  for (vtkIdType cell = 0; cell < curves->GetNumberOfLines(); ++cell)
  {
    EXPECT_EQ(readTypes->GetTuple1(cell), types->GetTuple1(cell)) << cell;
  }

  // The program reads them back: its picture is a fresh illusion's with the
  // view's curves.
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(this->Mesh);
  writer->SetFileName((this->Dir + "/roof.vtp").c_str());
  ASSERT_EQ(writer->Write(), 1);
  const ProgramResult r = this->Run(
    "-q roof.vtp --field curves:edited.vtp --view -z --size 360x270 --rap-size 20 -o out.png");
  ASSERT_EQ(r.Status, 0) << r.Err;
  vtkNew<vtkRAPIllusion> fresh;
  fresh->SetInputData(this->Mesh);
  fresh->SetFieldSource(vtkRAPIllusion::FIELD_CURVES);
  fresh->SetCurvesData(curves);
  fresh->SetView(vtkRAPIllusion::VIEW_MINUS_Z);
  fresh->SetImageSize(kWidth, kHeight);
  fresh->SetRAPSize(20);
  fresh->Update();
  ASSERT_STREQ(fresh->GetFailedStage(), "") << fresh->GetLastErrorText();
  EXPECT_LT(
    DifferentShare(ReadPNG(this->Dir + "/out.png"), FromImageData(fresh->GetOutput())), 0.002);
  EXPECT_EQ(fresh->GetNumberOfCurves(), curves->GetNumberOfLines());

  // 'o' loads them into a view that starts from the crest lines again.
  InteractiveWindow live;
  live.Open(kWidth, kHeight);
  vtkRAPInteractiveView* other = live.View;
  other->GetIllusion()->SetInputData(this->Mesh);
  other->GetIllusion()->SetRAPSize(20);
  live.Interactor->Initialize();
  ASSERT_TRUE(other->Initialize());
  other->SetCurvesFileName(file.c_str());
  ASSERT_TRUE(other->HandleKey('o'));
  EXPECT_EQ(other->GetIllusion()->GetFieldSource(), vtkRAPIllusion::FIELD_CURVES);
  EXPECT_EQ(other->GetIllusion()->GetNumberOfCurves(), curves->GetNumberOfLines());
  EXPECT_EQ(PointsOnTheRidge(other->GetIllusion()->GetSalientCurves()), 0);
  EXPECT_EQ(UnlocatedPoints(other->GetCurves(), this->Mesh), 0) << "loaded with their places";
  // A file that is not there: the status line says so, the curves stay.
  EXPECT_FALSE(other->LoadCurves((this->Dir + "/nothere.vtp").c_str()));
  EXPECT_NE(
    std::string(other->GetStatusText()).find("load curves: cannot read"), std::string::npos);
  EXPECT_EQ(other->GetIllusion()->GetNumberOfCurves(), curves->GetNumberOfLines());
}

// A scanned-looking surface dense with crest lines (bumpy, noisy,
// Loop-subdivided): nearly every point of the picture is within a few
// pixels of some crest. A click removes a crest only within the view's
// CurvePickDistance of it on screen (what the hover highlights); a click
// farther off, or a shift-click anywhere on the surface, starts a curve.
class RapCurveDesignDense : public RapCurveDesign
{
protected:
  vtkSmartPointer<vtkPolyData> MakeMesh() override
  {
    return MakeShape(Shape::ScannedOrganic, 6000);
  }
  void Configure(vtkRAPIllusion* illusion) override
  {
    illusion->SetView(vtkRAPIllusion::VIEW_AUTO);
    illusion->SetCrestScale(0.0); // every crest of the scan: dense ones
  }

  // The pixels of the window's middle (a third each way: the surface) on a
  // grid every 3 pixels where a click removes a crest (within), and those
  // where one does not although a crest shows within reach pixels (near:
  // PickCurve with CurvePickDistance reach).
  void Survey(double reach,
    std::vector<std::array<double, 2>>& near,
    std::vector<std::array<double, 2>>& within)
  {
    const double kept = this->View->GetCurvePickDistance();
    for (int y = kHeight / 3; y < 2 * kHeight / 3; y += 3)
    {
      for (int x = kWidth / 3; x < 2 * kWidth / 3; x += 3)
      {
        this->View->SetCurvePickDistance(reach);
        const bool close = this->View->PickCurve(x, y) >= 0;
        this->View->SetCurvePickDistance(kept);
        if (this->View->PickCurve(x, y) >= 0)
        {
          within.push_back({ double(x), double(y) });
        }
        else if (close)
        {
          near.push_back({ double(x), double(y) });
        }
      }
    }
  }
};

TEST_F(RapCurveDesignDense, AClickRemovesACrestOnlyOnIt)
{
  this->Key('c');
  ASSERT_TRUE(this->View->GetCurveMode());
  const vtkIdType crests = this->View->GetCurves()->GetNumberOfLines();
  ASSERT_GE(crests, 40) << "a surface dense with crest lines";
  EXPECT_EQ(this->View->GetCurvePickDistance(), 4.0);
  // Where 8 pixels (the earlier rule) would remove a crest and the 4 do not.
  std::vector<std::array<double, 2>> near, within;
  this->Survey(8.0, near, within);
  std::printf(
    "grid pixels within 4 px of a visible crest %zu, 4 to 8 px %zu\n", within.size(), near.size());
  ASSERT_GT(near.size(), 20u);
  ASSERT_GT(within.size(), 20u);

  // A click 4 to 8 pixels from a crest starts a curve and removes nothing;
  // 'x' takes its point back.
  const std::array<double, 2> off = near[near.size() / 2];
  this->Event(vtkCommand::MouseMoveEvent, off);
  this->Click(off);
  EXPECT_EQ(this->View->GetNumberOfDrawnPoints(), 1);
  EXPECT_EQ(this->View->GetCurves()->GetNumberOfLines(), crests);
  this->Key('x');
  EXPECT_EQ(this->View->GetNumberOfDrawnPoints(), 0);

  // On a crest: highlighted (green), and a shift-click there draws, not removes.
  const std::array<double, 2> on = within[within.size() / 2];
  const vtkIdType crest = this->View->PickCurve(on[0], on[1]);
  ASSERT_GE(crest, 0);
  const int greenBefore = this->GreenNear(on, 6);
  this->Event(vtkCommand::MouseMoveEvent, on);
  EXPECT_GT(this->GreenNear(on, 6), greenBefore) << "the crest under the mouse is drawn green";
  this->Shift = 1;
  this->Click(on);
  this->Shift = 0;
  EXPECT_EQ(this->View->GetNumberOfDrawnPoints(), 1);
  EXPECT_EQ(this->View->GetCurves()->GetNumberOfLines(), crests);
  this->Key('x');
  ASSERT_EQ(this->View->GetNumberOfDrawnPoints(), 0);

  // A plain click there removes that crest, and only it; the others keep
  // their places on the surface.
  vtkNew<vtkPolyData> before;
  before->DeepCopy(this->View->GetCurves());
  this->Event(vtkCommand::MouseMoveEvent, on);
  this->Click(on);
  ASSERT_STREQ(this->View->GetIllusion()->GetFailedStage(), "") << this->View->GetStatusText();
  vtkPolyData* after = this->View->GetCurves();
  ASSERT_EQ(after->GetNumberOfLines(), crests - 1);
  EXPECT_EQ(this->View->GetNumberOfDrawnPoints(), 0);
  vtkIdType n1, n2;
  const vtkIdType *ids1, *ids2;
  for (vtkIdType cell = 0, kept = 0; cell < crests; ++cell)
  {
    if (cell == crest)
    {
      continue;
    }
    before->GetCellPoints(cell, n1, ids1);
    after->GetCellPoints(kept, n2, ids2);
    ASSERT_EQ(n1, n2) << cell;
    EXPECT_EQ(
      vtkMath::Distance2BetweenPoints(before->GetPoint(ids1[0]), after->GetPoint(ids2[0])), 0.0);
    // With their cell arrays (vtkCrestLines' CrestType, CrestStrength, ...).
    for (const char* name : { "CrestType", "CrestStrength", "CrestLength", "CurveId" })
    {
      vtkDataArray* was = before->GetCellData()->GetArray(name);
      vtkDataArray* is = after->GetCellData()->GetArray(name);
      ASSERT_TRUE(was && is) << name;
      EXPECT_EQ(was->GetTuple1(cell), is->GetTuple1(kept)) << name << " of crest " << cell;
    }
    ++kept;
  }
  EXPECT_EQ(UnlocatedPoints(after, this->Mesh), 0);
  EXPECT_EQ(this->View->GetIllusion()->GetNumberOfCurves(), crests - 1);
}

// The roof made of quads (as the built-in flower is): a curve drawn with two
// clicks follows the quads' edges (vtkDijkstraGraphGeodesicPath joins no
// quad's points itself: the view gives it the edges), not a chord.
class RapCurveDesignQuads : public RapCurveDesign
{
protected:
  vtkSmartPointer<vtkPolyData> MakeMesh() override { return Roof(41, true); }
};

TEST_F(RapCurveDesignQuads, ADrawnCurveFollowsTheQuadsEdges)
{
  this->Key('c');
  const vtkIdType curves = this->View->GetCurves()->GetNumberOfLines();
  this->Click(this->Display(-0.8, 0.05));
  this->Click(this->Display(0.8, -0.05));
  ASSERT_EQ(this->View->GetNumberOfDrawnPoints(), 2) << this->View->GetStatusText();
  this->Key('f');
  ASSERT_STREQ(this->View->GetIllusion()->GetFailedStage(), "") << this->View->GetStatusText();
  vtkPolyData* edited = this->View->GetCurves();
  ASSERT_EQ(edited->GetNumberOfLines(), curves + 1);
  // Each step of the new curve is an edge of one of the quads.
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  vtkIdType n;
  const vtkIdType* ids;
  vtkCellArray* quads = this->Mesh->GetPolys();
  for (quads->InitTraversal(); quads->GetNextCell(n, ids);)
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      edges.insert(std::minmax(ids[k], ids[(k + 1) % n]));
    }
  }
  vtkDataArray* where = edited->GetPointData()->GetArray("SurfaceEdge");
  ASSERT_NE(where, nullptr);
  edited->GetCellPoints(curves, n, ids);
  EXPECT_GT(n, 30) << "along the surface, over the ridge";
  for (vtkIdType i = 0; i + 1 < n; ++i)
  {
    const vtkIdType a = static_cast<vtkIdType>(where->GetComponent(ids[i], 0)),
                    b = static_cast<vtkIdType>(where->GetComponent(ids[i + 1], 0));
    EXPECT_EQ(edges.count(std::minmax(a, b)), 1u) << i;
  }
  EXPECT_EQ(UnlocatedPoints(edited, this->Mesh), 0);
}
