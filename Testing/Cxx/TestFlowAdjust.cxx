// Flow adjustment: the region-sign optimiser against brute force, and
// vtkFlowAdjust on strips of a plane seen from above and from behind.
#include "rapFlowAdjust.h"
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
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace rap;

namespace
{
double BruteForceBest(const RegionGraph& g, const FlowAdjustOptions& o)
{
  const int n = static_cast<int>(g.Area.size());
  double best = -1.0;
  for (unsigned mask = 0; mask < (1u << n); ++mask)
  {
    std::vector<int> s(n);
    for (int i = 0; i < n; ++i)
    {
      s[i] = (mask >> i) & 1u ? -1 : 1;
    }
    best = std::max(best, FlowEnergy(g, o, s));
  }
  return best;
}

RegionGraph RandomGraph(int n, double edgeProbability, std::mt19937& rng)
{
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  RegionGraph g;
  for (int i = 0; i < n; ++i)
  {
    g.Area.push_back(1.0 + uni(rng));
    g.Direction.emplace_back(uni(rng), uni(rng));
  }
  for (int a = 0; a < n; ++a)
  {
    for (int b = a + 1; b < n; ++b)
    {
      if (0.5 * (uni(rng) + 1.0) < edgeProbability)
      {
        RegionGraph::Edge e;
        e.A = a;
        e.B = b;
        e.Length = 1.0 + 5.0 * (uni(rng) + 1.0);
        e.Parallel = e.Length * 0.5 * (uni(rng) + 1.0);
        g.Edges.push_back(e);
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
    const RegionGraph g = RandomGraph(3 + trial % 8, 0.5, rng);
    const FlowAdjustResult r = ChooseRegionSigns(g, options);
    EXPECT_TRUE(r.Exact);
    EXPECT_NEAR(r.FinalEnergy, BruteForceBest(g, options), 1e-9) << "trial " << trial;
    EXPECT_NEAR(r.FinalEnergy, FlowEnergy(g, options, r.Signs), 1e-9);
    EXPECT_GE(r.FinalEnergy, r.InitialEnergy - 1e-12);
  }
}

TEST(FlowAdjust, LocalSearchIsCloseToTheOptimumAndNeverWorse)
{
  std::mt19937 rng(5);
  FlowAdjustOptions exact, heuristic;
  exact.CollapseThreshold = heuristic.CollapseThreshold = 0.0;
  heuristic.ExactLimit = 0;
  double ratioSum = 0.0;
  const int trials = 30;
  for (int trial = 0; trial < trials; ++trial)
  {
    const RegionGraph g = RandomGraph(12, 0.35, rng);
    const FlowAdjustResult r = ChooseRegionSigns(g, heuristic);
    EXPECT_FALSE(r.Exact);
    EXPECT_GE(r.FinalEnergy, r.InitialEnergy - 1e-12);
    const double best = ChooseRegionSigns(g, exact).FinalEnergy;
    EXPECT_LE(r.FinalEnergy, best + 1e-9);
    ratioSum += r.FinalEnergy / best;
  }
  EXPECT_GT(ratioSum / trials, 0.97);
}

TEST(FlowAdjust, ParallelNeighboursAlternateAlongAPath)
{
  // A path of five regions all flowing +x with long parallel boundaries: the
  // best is alternating signs, every boundary opposed.
  RegionGraph g;
  for (int i = 0; i < 5; ++i)
  {
    g.Area.push_back(1.0);
    g.Direction.emplace_back(1.0, 0.0);
  }
  for (int i = 0; i + 1 < 5; ++i)
  {
    g.Edges.push_back({ i, i + 1, 10.0, 10.0 });
  }
  const FlowAdjustResult r = ChooseRegionSigns(g, FlowAdjustOptions());
  for (int i = 0; i + 1 < 5; ++i)
  {
    EXPECT_EQ(r.Signs[i], -r.Signs[i + 1]);
  }
  EXPECT_NEAR(r.FinalEnergy, 4 * 10.0 * std::acos(-1.0), 1e-9);
  EXPECT_NEAR(r.InitialEnergy, 0.0, 1e-9);
}

TEST(FlowAdjust, LightEdgesKeepTheirRegionsTogether)
{
  // Regions 0 and 1 share only a tiny boundary: collapsed, same sign.
  RegionGraph g;
  g.Area = { 1.0, 1.0, 1.0 };
  g.Direction = { Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 0) };
  g.Edges = { { 0, 1, 0.01, 0.01 }, { 1, 2, 10.0, 10.0 } };
  FlowAdjustOptions options;
  const FlowAdjustResult r = ChooseRegionSigns(g, options);
  EXPECT_EQ(r.Groups, 2);
  EXPECT_EQ(r.Signs[0], r.Signs[1]);
  EXPECT_EQ(r.Signs[1], -r.Signs[2]);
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

TEST(FlowAdjust, BackFacingAndMissingCameraChangeNothing)
{
  vtkNew<vtkFlowAdjust> adjust;
  adjust->SetInputData(Strips(4, 2));
  adjust->Update();
  EXPECT_EQ(adjust->GetNumberOfReversedRegions(), 0);
  EXPECT_EQ(adjust->GetOutput()->GetNumberOfCells(), 16);

  // Seen from below, every cell faces away: no visible boundary, no change.
  vtkNew<vtkCamera> camera;
  camera->SetPosition(2.0, 0.5, -5.0);
  camera->SetFocalPoint(2.0, 0.5, 0.0);
  adjust->SetCamera(camera);
  adjust->Update();
  EXPECT_EQ(adjust->GetNumberOfReversedRegions(), 0);
}

TEST(FlowAdjust, MissingArraysAreErrors)
{
  auto strips = Strips(3, 2);
  strips->GetCellData()->RemoveArray("RegionId");
  vtkNew<vtkFlowAdjust> adjust;
  adjust->SetInputData(strips);
  adjust->GlobalWarningDisplayOff();
  adjust->Update();
  EXPECT_EQ(adjust->GetOutput()->GetNumberOfPoints(), 0);

  auto noDirection = Strips(3, 2);
  noDirection->GetPointData()->RemoveArray("RAPDirection");
  adjust->SetInputData(noDirection);
  adjust->Update();
  EXPECT_EQ(adjust->GetOutput()->GetNumberOfPoints(), 0);
  adjust->GlobalWarningDisplayOn();
}
