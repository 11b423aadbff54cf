// Flow adjustment: the region-turn optimiser against brute force, and
// vtkFlowAdjust with its measure on strips of a plane seen from above.
#include "rapMath.h"
#include "rapFlowAdjust.h"
#include "rapTestMessages.h"
#include "vtkFlowAdjust.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSOADataArrayTemplate.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include "vtkIdList.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

using namespace rap;

namespace
{
constexpr double kPi = rap::Pi;

double BruteForceBest(const RegionGraph& g, const FlowAdjustOptions& o)
{
  const int n = static_cast<int>(g.Area.size());
  double best = -1.0;
  std::vector<int> t(n, 0);
  const long long count = static_cast<long long>(std::pow(g.Turns, n));
  for (long long code = 0; code < count; ++code)
  {
    long long c = code;
    for (int i = 0; i < n; ++i, c /= g.Turns)
    {
      t[i] = static_cast<int>(c % g.Turns);
    }
    best = std::max(best, FlowEnergy(g, o, t));
  }
  return best;
}

// An edge whose boundary has `samples` pixels with the given on-screen motion
// angles on sides A and B; a turn turns a side's motion by 2 pi / turns (as
// for a face parallel to the screen).
RegionGraph::Edge EdgeOf(
  int a, int b, int turns, const std::vector<std::pair<double, double>>& angles)
{
  RegionGraph::Edge e;
  e.A = a;
  e.B = b;
  e.Length = static_cast<double>(angles.size());
  e.Cosine.assign(turns * turns, 0.0);
  e.Parallel.assign(turns * turns, 0.0);
  for (const auto& ab : angles)
  {
    for (int ta = 0; ta < turns; ++ta)
    {
      for (int tb = 0; tb < turns; ++tb)
      {
        const double c = std::cos(ab.first + ta * 2.0 * kPi / turns - ab.second - tb * 2.0 * kPi / turns);
        e.Cosine[ta * turns + tb] += c;
        e.Parallel[ta * turns + tb] += std::abs(c);
      }
    }
  }
  return e;
}

RegionGraph RandomGraph(int n, int turns, double edgeProbability, std::mt19937& rng)
{
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  RegionGraph g;
  g.Turns = turns;
  std::vector<double> heading(n);
  for (int i = 0; i < n; ++i)
  {
    g.Area.push_back(0.5 + uni(rng));
    heading[i] = 2.0 * kPi * uni(rng);
  }
  for (int a = 0; a < n; ++a)
  {
    for (int b = a + 1; b < n; ++b)
    {
      if (uni(rng) < edgeProbability)
      {
        // Directions near each region's heading along the boundary.
        std::vector<std::pair<double, double>> angles;
        const int samples = 2 + static_cast<int>(10 * uni(rng));
        for (int k = 0; k < samples; ++k)
        {
          angles.emplace_back(heading[a] + 0.5 * (uni(rng) - 0.5), heading[b] + 0.5 * (uni(rng) - 0.5));
        }
        g.Edges.push_back(EdgeOf(a, b, turns, angles));
      }
    }
  }
  return g;
}

// Strips of the plane z = 0, [0, n] x [0, 1], one region each, field along +y.
vtkSmartPointer<vtkPolyData> Strips(int n, int perStrip)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  const int nx = n * perStrip;
  for (int j = 0; j <= perStrip; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      points->InsertNextPoint(static_cast<double>(i) / perStrip, static_cast<double>(j) / perStrip, 0);
    }
  }
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkIntArray> region;
  region->SetName("RegionId");
  vtkNew<vtkDoubleArray> slice;
  slice->SetName("RAPSlice");
  for (int j = 0; j < perStrip; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const vtkIdType a = j * (nx + 1) + i;
      const vtkIdType q[4] = { a, a + 1, a + nx + 2, a + nx + 1 };
      quads->InsertNextCell(4, q);
      region->InsertNextValue(10 + i / perStrip);
      slice->InsertNextValue(9);
    }
  }
  vtkNew<vtkDoubleArray> dir;
  dir->SetName("RAPDirection");
  dir->SetNumberOfComponents(3);
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    dir->InsertNextTuple3(0, 1, 0);
  }
  poly->SetPoints(points);
  poly->SetPolys(quads);
  poly->GetCellData()->AddArray(region);
  poly->GetCellData()->AddArray(slice);
  poly->GetPointData()->AddArray(dir);
  return poly;
}
}

TEST(FlowAdjust, ExactSearchMatchesBruteForce)
{
  std::mt19937 rng(11);
  FlowAdjustOptions options;
  options.CollapseThreshold = 0.0;
  for (int trial = 0; trial < 40; ++trial)
  {
    const int turns = trial % 2 ? 4 : 2;
    const RegionGraph g = RandomGraph(turns == 4 ? 2 + trial % 5 : 3 + trial % 9, turns, 0.5, rng);
    const FlowAdjustResult r = ChooseRegionTurns(g, options);
    EXPECT_TRUE(r.Exact);
    EXPECT_NEAR(r.FinalEnergy, BruteForceBest(g, options), 1e-9) << "trial " << trial;
    EXPECT_NEAR(r.FinalEnergy, FlowEnergy(g, options, r.Turns), 1e-9);
    EXPECT_GE(r.FinalEnergy, r.InitialEnergy - 1e-12);
  }
}

TEST(FlowAdjust, LocalSearchIsCloseToTheOptimumAndNeverWorse)
{
  std::mt19937 rng(5);
  FlowAdjustOptions exact, heuristic;
  exact.CollapseThreshold = heuristic.CollapseThreshold = 0.0;
  heuristic.ExactStates = 0.0;
  for (int turns : { 2, 4 })
  {
    double ratioSum = 0.0;
    const int trials = 30;
    for (int trial = 0; trial < trials; ++trial)
    {
      const RegionGraph g = RandomGraph(turns == 2 ? 14 : 7, turns, 0.35, rng);
      const FlowAdjustResult r = ChooseRegionTurns(g, heuristic);
      EXPECT_FALSE(r.Exact);
      EXPECT_GE(r.FinalEnergy, r.InitialEnergy - 1e-12);
      const double best = ChooseRegionTurns(g, exact).FinalEnergy;
      EXPECT_LE(r.FinalEnergy, best + 1e-9);
      ratioSum += r.FinalEnergy / best;
    }
    EXPECT_GT(ratioSum / trials, 0.97) << turns << " turns";
  }
}

TEST(FlowAdjust, ParallelNeighboursAlternateAlongAPath)
{
  // A path of five regions all flowing +x along long boundaries: the best is
  // alternating, every boundary opposed.
  RegionGraph g;
  g.Area.assign(5, 1.0);
  for (int i = 0; i + 1 < 5; ++i)
  {
    g.Edges.push_back(EdgeOf(i, i + 1, 2, std::vector<std::pair<double, double>>(10, { 0.0, 0.0 })));
  }
  const FlowAdjustResult r = ChooseRegionTurns(g, FlowAdjustOptions());
  for (int i = 0; i + 1 < 5; ++i)
  {
    EXPECT_NE(r.Turns[i], r.Turns[i + 1]);
  }
  EXPECT_NEAR(r.FinalEnergy, 4 * 10.0 * kPi, 1e-9);
  EXPECT_NEAR(r.InitialEnergy, 0.0, 1e-9);
}

TEST(FlowAdjust, CrossFieldRegionsTakeOppositeQuarterTurns)
{
  // Two cross-field regions whose boundary flows meet at 90 degrees: a
  // quarter turn of one makes them opposite (180 degrees) along it.
  RegionGraph g;
  g.Turns = 4;
  g.Area.assign(2, 1.0);
  g.Edges.push_back(EdgeOf(0, 1, 4, std::vector<std::pair<double, double>>(8, { 0.0, 0.5 * kPi })));
  const FlowAdjustResult r = ChooseRegionTurns(g, FlowAdjustOptions());
  EXPECT_EQ(((r.Turns[1] - r.Turns[0]) % 4 + 4) % 4, 1);
  EXPECT_NEAR(r.FinalEnergy, 8.0 * kPi, 1e-9);
}

TEST(FlowAdjust, LightEdgesKeepTheirRegionsTogether)
{
  // Regions 0 and 1 share only a tiny boundary: collapsed, the same turn.
  RegionGraph g;
  g.Area = { 1.0, 1.0, 1.0 };
  g.Edges = { EdgeOf(0, 1, 2, { { 0.0, 0.0 } }),
    EdgeOf(1, 2, 2, std::vector<std::pair<double, double>>(100, { 0.0, 0.0 })) };
  const FlowAdjustResult r = ChooseRegionTurns(g, FlowAdjustOptions());
  EXPECT_EQ(r.Groups, 2);
  EXPECT_EQ(r.Turns[0], r.Turns[1]);
  EXPECT_NE(r.Turns[1], r.Turns[2]);
}

TEST(FlowAdjust, FilterAlternatesVisibleStrips)
{
  vtkNew<vtkCamera> camera;
  camera->SetPosition(2.0, 0.5, 5.0);
  camera->SetFocalPoint(2.0, 0.5, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  vtkNew<vtkFlowAdjust> adjust;
  adjust->SetInputData(Strips(4, 4));
  adjust->SetCamera(camera);
  adjust->Update();
  EXPECT_EQ(adjust->GetNumberOfRegions(), 4);
  EXPECT_EQ(adjust->GetNumberOfReversedRegions(), 2);
  EXPECT_GT(adjust->GetFinalEnergy(), adjust->GetInitialEnergy());
  vtkPolyData* out = adjust->GetOutput();
  auto* reversed = vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetArray("FlowReversed"));
  vtkDataArray* slice = out->GetCellData()->GetArray("RAPSlice");
  vtkDataArray* dir = out->GetPointData()->GetArray("RAPDirection");
  ASSERT_NE(reversed, nullptr);
  // Neighbouring strips differ; reversed cells' slices turn by half a turn.
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    const int strip = static_cast<int>(out->GetCellData()->GetArray("RegionId")->GetComponent(c, 0)) - 10;
    EXPECT_EQ(reversed->GetValue(c), strip % 2 == 0 ? reversed->GetValue(0) : 1 - reversed->GetValue(0));
    EXPECT_EQ(slice->GetComponent(c, 0), reversed->GetValue(c) ? 27.0 : 9.0);
  }
  // Points of a reversed strip (owned by it) point along -y.
  int negated = 0;
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    negated += dir->GetComponent(p, 1) < 0.0 ? 1 : 0;
  }
  EXPECT_GT(negated, 0);
  EXPECT_LT(negated, out->GetNumberOfPoints());
}

TEST(FlowAdjust, MissingCameraOrNothingInViewChangesNothing)
{
  vtkNew<vtkFlowAdjust> adjust;
  adjust->SetInputData(Strips(4, 2));
  adjust->Update();
  EXPECT_EQ(adjust->GetNumberOfReversedRegions(), 0);
  EXPECT_EQ(adjust->GetOutput()->GetNumberOfCells(), 16);

  // Looking away from the plane: no pixel shows it, nothing changes.
  vtkNew<vtkCamera> camera;
  camera->SetPosition(2.0, 0.5, 5.0);
  camera->SetFocalPoint(2.0, 0.5, 10.0);
  adjust->SetCamera(camera);
  adjust->Update();
  EXPECT_EQ(adjust->GetNumberOfReversedRegions(), 0);
  EXPECT_EQ(adjust->GetVisibleCurveLength(), 0.0);
}

namespace
{
// The surface's points on x = x0 (z = 0), in order of y, as one polyline on
// its edges (sharing its points, as vtkRAPOrient's curve output does).
vtkSmartPointer<vtkPolyData> Line(vtkPolyData* surface, double x0)
{
  std::vector<std::pair<double, vtkIdType>> on;
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
  {
    double x[3];
    surface->GetPoint(p, x);
    if (std::abs(x[0] - x0) < 1e-9 && x[2] == 0.0)
    {
      on.emplace_back(x[1], p);
    }
  }
  std::sort(on.begin(), on.end());
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<int>(on.size()));
  for (const auto& yp : on)
  {
    lines->InsertCellPoint(yp.second);
  }
  poly->SetPoints(surface->GetPoints());
  poly->SetLines(lines);
  return poly;
}

// Per-cell motions +y or -y by the cell centre's x.
void SetMotions(vtkPolyData* poly, const std::function<double(double)>& sign)
{
  vtkNew<vtkDoubleArray> motion;
  motion->SetName("RAPMotion");
  motion->SetNumberOfComponents(3);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c)
  {
    poly->GetCellPoints(c, ids);
    double x = 0.0;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      x += poly->GetPoint(ids->GetId(k))[0] / ids->GetNumberOfIds();
    }
    motion->InsertNextTuple3(0.0, sign(x), 0.0);
  }
  poly->GetCellData()->AddArray(motion);
}

vtkNew<vtkCamera> TopView(double x)
{
  vtkNew<vtkCamera> camera;
  camera->SetPosition(x, 0.5, 5.0);
  camera->SetFocalPoint(x, 0.5, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  return camera;
}
}

TEST(FlowAdjust, JudgesTheBoundaryNotRegionAverages)
{
  // Two strips. Strip 0 moves -y on most of its area but +y along the shared
  // boundary, strip 1 moves +y: by their averages they are opposite already,
  // along the boundary they are the same way, and reversing one fixes that.
  auto strips = Strips(2, 10);
  SetMotions(strips, [](double x) { return x < 0.8 ? -1.0 : 1.0; });
  vtkNew<vtkFlowAdjust> adjust;
  adjust->SetInputData(strips);
  adjust->SetCurvesData(Line(strips, 1.0));
  auto camera = TopView(1.0);
  adjust->SetCamera(camera);
  adjust->SetImageSize(400, 200);
  adjust->Update();
  EXPECT_EQ(adjust->GetNumberOfReversedRegions(), 1);
  EXPECT_GT(adjust->GetVisibleCurveLength(), 50.0);
  EXPECT_LT(adjust->GetUnadjustedOppositeShare(), 0.05);
  EXPECT_GT(adjust->GetOppositeShare(), 0.95);
  EXPECT_LT(adjust->GetAlignedShare(), 0.05);
  // The output's motions say so: across x = 1 they are opposite now.
  vtkDataArray* motion = adjust->GetOutput()->GetCellData()->GetArray("RAPMotion");
  EXPECT_LT(motion->GetComponent(9, 1) * motion->GetComponent(10, 1), 0.0);

  // Measuring only leaves the signs and reports the unadjusted share.
  adjust->AdjustOff();
  adjust->Update();
  EXPECT_EQ(adjust->GetNumberOfReversedRegions(), 0);
  EXPECT_LT(adjust->GetOppositeShare(), 0.05);
  EXPECT_GT(adjust->GetAlignedShare(), 0.95);
}

TEST(FlowAdjust, NeverLowersTheMeasure)
{
  // Region A = x < 1 moves +y; B = x > 1, y > 0.7 and C = x > 1, y < 0.7 move
  // -y. The curve is the short boundary A | B. By the energy, reversing B is
  // best (it opposes the long B | C boundary and keeps A | C), but it makes the
  // curve's two sides move the same way: the adjustment must be refused.
  auto grid = Strips(2, 10);
  vtkDataArray* region = grid->GetCellData()->GetArray("RegionId");
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCellPoints(c, ids);
    double x = 0.0, y = 0.0;
    for (vtkIdType k = 0; k < 4; ++k)
    {
      x += grid->GetPoint(ids->GetId(k))[0] / 4.0;
      y += grid->GetPoint(ids->GetId(k))[1] / 4.0;
    }
    region->SetComponent(c, 0, x < 1.0 ? 0 : (y > 0.7 ? 1 : 2));
  }
  SetMotions(grid, [](double x) { return x < 1.0 ? 1.0 : -1.0; });
  auto curve = Line(grid, 1.0);
  vtkNew<vtkCellArray> upper; // the points of x = 1 with y >= 0.7
  vtkIdType n;
  const vtkIdType* line;
  curve->GetLines()->GetCellAtId(0, n, line);
  upper->InsertNextCell(4, line + 7);
  curve->SetLines(upper);
  vtkNew<vtkFlowAdjust> adjust;
  adjust->SetInputData(grid);
  adjust->SetCurvesData(curve);
  auto camera = TopView(1.0);
  adjust->SetCamera(camera);
  adjust->SetImageSize(400, 200);
  adjust->Update();
  EXPECT_GT(adjust->GetVisibleCurveLength(), 20.0);
  EXPECT_GT(adjust->GetUnadjustedOppositeShare(), 0.95);
  EXPECT_GE(adjust->GetOppositeShare(), adjust->GetUnadjustedOppositeShare());
  EXPECT_EQ(adjust->GetNumberOfReversedRegions(), 0);
  // Without the curve to judge by, the energy alone reverses B.
  adjust->SetCurvesData(nullptr);
  adjust->Update();
  EXPECT_EQ(adjust->GetNumberOfReversedRegions(), 1);
  vtkDataArray* reversed = adjust->GetOutput()->GetCellData()->GetArray("FlowReversed");
  EXPECT_EQ(reversed->GetComponent(199, 0), 1.0); // top right: B
  EXPECT_EQ(reversed->GetComponent(19, 0), 0.0);  // bottom right: C
  EXPECT_EQ(reversed->GetComponent(0, 0), 0.0);
}

TEST(FlowAdjust, AMeshWithItsOwnPointsPerFaceIsMeasuredAsWelded)
{
  // The same strips and curve, once welded and once with every quad's own
  // four points (as an OBJ with per-corner texture coordinates reads): the
  // curve lies along the quads' edges all the same, and the measure sees it.
  auto welded = Strips(2, 10);
  SetMotions(welded, [](double x) { return x < 1.0 ? -1.0 : 1.0; });
  auto own = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkDoubleArray> directions;
  directions->SetName("RAPDirection");
  directions->SetNumberOfComponents(3);
  vtkDataArray* weldedDirections = welded->GetPointData()->GetArray("RAPDirection");
  std::vector<vtkIdType> copy(welded->GetNumberOfPoints(), -1);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < welded->GetNumberOfCells(); ++c)
  {
    welded->GetCellPoints(c, ids);
    quads->InsertNextCell(ids->GetNumberOfIds());
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      const vtkIdType p = ids->GetId(k);
      const vtkIdType q = points->InsertNextPoint(welded->GetPoint(p));
      directions->InsertNextTuple(weldedDirections->GetTuple(p));
      copy[p] = copy[p] < 0 ? q : copy[p];
      quads->InsertCellPoint(q);
    }
  }
  own->SetPoints(points);
  own->SetPolys(quads);
  own->GetCellData()->ShallowCopy(welded->GetCellData());
  own->GetPointData()->AddArray(directions);
  auto weldedCurve = Line(welded, 1.0);
  auto ownCurve = vtkSmartPointer<vtkPolyData>::New();
  ownCurve->SetPoints(points);
  vtkNew<vtkCellArray> line;
  vtkIdType n;
  const vtkIdType* along;
  weldedCurve->GetLines()->GetCellAtId(0, n, along);
  line->InsertNextCell(static_cast<int>(n));
  for (vtkIdType k = 0; k < n; ++k)
  {
    line->InsertCellPoint(copy[along[k]]);
  }
  ownCurve->SetLines(line);
  double visible[2], opposite[2];
  int run = 0;
  for (auto pair : { std::make_pair(welded, weldedCurve), std::make_pair(own, ownCurve) })
  {
    vtkNew<vtkFlowAdjust> adjust;
    adjust->SetInputData(pair.first);
    adjust->SetCurvesData(pair.second);
    auto camera = TopView(1.0);
    adjust->SetCamera(camera);
    adjust->SetImageSize(400, 200);
    adjust->AdjustOff();
    adjust->Update();
    visible[run] = adjust->GetVisibleCurveLength();
    opposite[run++] = adjust->GetOppositeShare();
  }
  EXPECT_GT(visible[0], 20.0);
  EXPECT_NEAR(visible[1], visible[0], 1e-9);
  EXPECT_GT(opposite[0], 0.95);
  EXPECT_NEAR(opposite[1], opposite[0], 1e-9);
}

TEST(FlowAdjust, HiddenCurvesAreNotMeasured)
{
  // The curve x = 1 on strips seen from above, half of it under a second,
  // nearer sheet: only the uncovered half counts.
  auto strips = Strips(2, 10);
  SetMotions(strips, [](double x) { return x < 1.0 ? -1.0 : 1.0; });
  vtkNew<vtkPoints> points;
  points->DeepCopy(strips->GetPoints());
  const vtkIdType base = points->GetNumberOfPoints();
  for (double y : { -0.1, 0.5 })
  {
    points->InsertNextPoint(0.0, y, 0.5);
    points->InsertNextPoint(2.0, y, 0.5);
  }
  strips->SetPoints(points);
  const vtkIdType cover[4] = { base, base + 1, base + 3, base + 2 };
  strips->GetPolys()->InsertNextCell(4, cover);
  strips->GetCellData()->GetArray("RegionId")->InsertNextTuple1(99);
  strips->GetCellData()->GetArray("RAPSlice")->InsertNextTuple1(9);
  strips->GetCellData()->GetArray("RAPMotion")->InsertNextTuple3(1.0, 0.0, 0.0);
  vtkDataArray* dir = strips->GetPointData()->GetArray("RAPDirection");
  for (int k = 0; k < 4; ++k)
  {
    dir->InsertNextTuple3(0.0, 1.0, 0.0);
  }
  vtkNew<vtkFlowAdjust> adjust;
  adjust->SetInputData(strips);
  adjust->SetCurvesData(Line(strips, 1.0));
  auto camera = TopView(1.0);
  camera->SetParallelProjection(1);
  camera->SetParallelScale(0.6);
  adjust->SetCamera(camera);
  adjust->SetImageSize(240, 240);
  adjust->AdjustOff();
  adjust->Update();
  // 200 pixels of curve on screen, about 0.4 of them uncovered (y in 0.5..1,
  // less the side samples' margin at the cover's edge).
  EXPECT_GT(adjust->GetVisibleCurveLength(), 80.0);
  EXPECT_LT(adjust->GetVisibleCurveLength(), 105.0);
  EXPECT_GT(adjust->GetOppositeShare(), 0.95);
}

TEST(FlowAdjust, BadArraysAreErrors)
{
  auto expect = [](vtkPolyData* input, const std::string& message) {
    vtkNew<vtkFlowAdjust> adjust;
    rap::test::MessageLog log(adjust);
    adjust->SetInputData(input);
    auto camera = TopView(1.5);
    adjust->SetCamera(camera);
    adjust->Update();
    EXPECT_TRUE(log.HasError(message)) << "wanted '" << message << "', got '" << log.Errors << "'";
    EXPECT_EQ(adjust->GetOutput()->GetNumberOfPoints(), 0);
  };
  auto noRegion = Strips(3, 2);
  noRegion->GetCellData()->RemoveArray("RegionId");
  expect(noRegion, "no cell array 'RegionId'");
  auto noDirection = Strips(3, 2);
  noDirection->GetPointData()->RemoveArray("RAPDirection");
  expect(noDirection, "no point array 'RAPDirection'");
  auto shortDirection = Strips(3, 2);
  shortDirection->GetPointData()->GetArray("RAPDirection")->SetNumberOfTuples(5);
  expect(shortDirection, "point array 'RAPDirection' has 5 tuples for");
  auto shortSlices = Strips(3, 2);
  shortSlices->GetCellData()->GetArray("RAPSlice")->SetNumberOfTuples(2);
  expect(shortSlices, "cell array 'RAPSlice' has 2 tuples for");
  auto shortMotion = Strips(3, 2);
  SetMotions(shortMotion, [](double) { return 1.0; });
  shortMotion->GetCellData()->GetArray("RAPMotion")->SetNumberOfTuples(3);
  expect(shortMotion, "cell array 'RAPMotion' has 3 tuples for");
  auto pastTheEnd = Strips(3, 2);
  const vtkIdType bad[3] = { 0, 1, 999 };
  pastTheEnd->GetPolys()->InsertNextCell(3, bad);
  pastTheEnd->GetCellData()->GetArray("RegionId")->InsertNextTuple1(10);
  pastTheEnd->GetCellData()->GetArray("RAPSlice")->InsertNextTuple1(9);
  expect(pastTheEnd, "refers to point 999, but the mesh has 21 points");
}

namespace {
// A copy of array under another name, as a structure-of-arrays double array
// (another memory layout than the stages write: the generic read path).
vtkSmartPointer<vtkDataArray> RenamedCopy(vtkDataArray* array, const char* name)
{
  auto copy = vtkSmartPointer<vtkSOADataArrayTemplate<double>>::New();
  copy->SetNumberOfComponents(array->GetNumberOfComponents());
  copy->SetNumberOfTuples(array->GetNumberOfTuples());
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    for (int k = 0; k < array->GetNumberOfComponents(); ++k)
    {
      copy->SetComponent(i, k, array->GetComponent(i, k));
    }
  }
  copy->SetName(name);
  return copy;
}

// Every value of a and b, which must match exactly.
void ExpectSameValues(vtkDataArray* a, vtkDataArray* b, const char* what)
{
  ASSERT_NE(a, nullptr) << what;
  ASSERT_NE(b, nullptr) << what;
  ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples()) << what;
  ASSERT_EQ(a->GetNumberOfComponents(), b->GetNumberOfComponents()) << what;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int k = 0; k < a->GetNumberOfComponents(); ++k)
    {
      ASSERT_EQ(a->GetComponent(i, k), b->GetComponent(i, k)) << what << " " << i << " " << k;
    }
  }
}
}

// The four input arrays chosen with SetInputArrayToProcess under other names
// (and in another memory layout) give exactly the output of the defaults,
// with the turned arrays under the input's names; the Set...ArrayName
// methods forward to the same requests.
TEST(FlowAdjust, RenamedInputArraysGiveTheSameOutput)
{
  auto strips = Strips(4, 4);
  // A slightly wavy sheet, motions with a sideways part: every turn changes values.
  for (vtkIdType p = 0; p < strips->GetNumberOfPoints(); ++p)
  {
    double x[3];
    strips->GetPoint(p, x);
    x[2] = 0.03 * std::sin(3.0 * x[0]) * std::cos(2.0 * x[1]);
    strips->GetPoints()->SetPoint(p, x);
  }
  SetMotions(strips, [](double x) { return x < 2.0 ? 1.0 : -1.0; });
  vtkDataArray* motion = strips->GetCellData()->GetArray("RAPMotion");
  for (vtkIdType c = 0; c < motion->GetNumberOfTuples(); ++c)
  {
    motion->SetComponent(c, 0, 0.1 * std::sin(static_cast<double>(c)));
  }
  for (vtkIdType c = 0; c < strips->GetNumberOfCells(); c += 7)
  {
    strips->GetCellData()->GetArray("RAPSlice")->SetComponent(c, 0, -1.0); // no pattern
  }
  vtkNew<vtkCamera> camera;
  camera->SetPosition(2.0, 0.5, 5.0);
  camera->SetFocalPoint(2.0, 0.5, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);

  vtkNew<vtkFlowAdjust> byDefault;
  byDefault->SetInputData(strips);
  byDefault->SetCurvesData(Line(strips, 2.0));
  byDefault->SetCamera(camera);
  byDefault->SetImageSize(300, 300);
  byDefault->Update();
  ASSERT_GT(byDefault->GetNumberOfReversedRegions(), 0);

  vtkNew<vtkPolyData> renamed;
  renamed->CopyStructure(strips);
  const char* cellNames[][2] = {
    { "RegionId", "Zone" }, { "RAPMotion", "Drift" }, { "RAPSlice", "Wedge" }
  };
  for (const auto& names : cellNames)
  {
    renamed->GetCellData()->AddArray(
      RenamedCopy(strips->GetCellData()->GetArray(names[0]), names[1]));
  }
  renamed->GetPointData()->AddArray(
    RenamedCopy(strips->GetPointData()->GetArray("RAPDirection"), "Heading"));
  vtkNew<vtkFlowAdjust> byName;
  byName->SetInputData(renamed);
  byName->SetCurvesData(Line(renamed, 2.0));
  byName->SetCamera(camera);
  byName->SetImageSize(300, 300);
  byName->SetInputArrayToProcess(
    vtkFlowAdjust::REGION_INPUT, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "Zone");
  byName->SetInputArrayToProcess(
    vtkFlowAdjust::MOTION_INPUT, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "Drift");
  byName->SetInputArrayToProcess(
    vtkFlowAdjust::DIRECTION_INPUT, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Heading");
  byName->SetSliceArrayName("Wedge"); // the forwarding setter
  EXPECT_STREQ(byName->GetRegionArrayName(), "Zone");
  EXPECT_STREQ(byName->GetSliceArrayName(), "Wedge");
  byName->Update();

  EXPECT_EQ(byName->GetNumberOfRegions(), byDefault->GetNumberOfRegions());
  EXPECT_EQ(byName->GetNumberOfReversedRegions(), byDefault->GetNumberOfReversedRegions());
  EXPECT_EQ(byName->GetFinalEnergy(), byDefault->GetFinalEnergy());
  EXPECT_EQ(byName->GetOppositeShare(), byDefault->GetOppositeShare());
  EXPECT_EQ(byName->GetNeutralShare(), byDefault->GetNeutralShare());
  vtkPolyData* a = byDefault->GetOutput();
  vtkPolyData* b = byName->GetOutput();
  ExpectSameValues(a->GetCellData()->GetArray("FlowReversed"),
    b->GetCellData()->GetArray("FlowReversed"),
    "FlowReversed");
  ExpectSameValues(
    a->GetCellData()->GetArray("RAPMotion"), b->GetCellData()->GetArray("Drift"), "motion");
  ExpectSameValues(
    a->GetCellData()->GetArray("RAPSlice"), b->GetCellData()->GetArray("Wedge"), "slice");
  ExpectSameValues(a->GetPointData()->GetArray("RAPDirection"),
    b->GetPointData()->GetArray("Heading"),
    "direction");
  // The turns did change the motions (the comparison is not of copies).
  int turned = 0;
  for (vtkIdType c = 0; c < motion->GetNumberOfTuples(); ++c)
  {
    turned +=
      a->GetCellData()->GetArray("RAPMotion")->GetComponent(c, 1) != motion->GetComponent(c, 1);
  }
  EXPECT_GT(turned, 0);
}

// A present input array of the wrong shape is one error line naming the
// stage, the array, its input index and what is wrong; a request for another
// association is one too.
TEST(FlowAdjust, MisshapenInputArraysSayWhich)
{
  auto expect = [](vtkPolyData* input,
                  const std::function<void(vtkFlowAdjust*)>& set,
                  const std::string& message) {
    vtkNew<vtkFlowAdjust> adjust;
    rap::test::MessageLog log(adjust);
    adjust->SetInputData(input);
    auto camera = TopView(1.5);
    adjust->SetCamera(camera);
    set(adjust);
    adjust->Update();
    EXPECT_TRUE(log.HasError(message)) << "wanted '" << message << "', got '" << log.Errors << "'";
    // One error, its reason on one line.
    const size_t first = log.Errors.find("ERROR:");
    EXPECT_EQ(log.Errors.find("ERROR:", first + 1), std::string::npos) << log.Errors;
    const size_t at = log.Errors.find(message);
    EXPECT_EQ(log.Errors.find('\n', at), log.Errors.find_first_of('\n', at + message.size()))
      << log.Errors;
    EXPECT_EQ(adjust->GetOutput()->GetNumberOfPoints(), 0);
  };
  auto strips = Strips(3, 2);
  vtkNew<vtkDoubleArray> twoComponents;
  twoComponents->SetName("Flat");
  twoComponents->SetNumberOfComponents(2);
  twoComponents->SetNumberOfTuples(strips->GetNumberOfCells());
  twoComponents->Fill(1.0);
  strips->GetCellData()->AddArray(twoComponents);
  expect(
    strips,
    [](vtkFlowAdjust* a) { a->SetMotionArrayName("Flat"); },
    "vtkFlowAdjust: cell array 'Flat' has 2 components; expected 3 (input array 1, RAPMotion)");
  expect(
    strips,
    [](vtkFlowAdjust* a) { a->SetRegionArrayName("Flat"); },
    "vtkFlowAdjust: cell array 'Flat' has 2 components; expected 1 (input array 0, RegionId)");
  expect(
    strips,
    [](vtkFlowAdjust* a) {
      a->SetInputArrayToProcess(
        vtkFlowAdjust::REGION_INPUT, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RegionId");
    },
    "vtkFlowAdjust: input array 0 ('RegionId', RegionId) must be a cell array, not a point array");
  // No region array asked for: the surface has none.
  expect(
    strips,
    [](vtkFlowAdjust* a) { a->SetRegionArrayName(nullptr); },
    "the surface has no cell array '(none)'");
}
