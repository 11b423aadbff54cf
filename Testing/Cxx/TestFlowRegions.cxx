// rap::FlowRegions, the motion's choice: opposite flows across salient
// curves along their whole length, closed or open, crossing or ending at the
// boundary, for line and cross fields; the cuts that continue open curves
// follow the field.
#include "rapFlowRegions.h"
#include "rapMath.h"
#include "rapOrientedTiling.h"
#include "rapStreamline.h"
#include "rapTestMeshes.h"
#include "rapTestShapes.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <numeric>
#include <set>
#include <thread>

using namespace rap;
using namespace rap::test;

namespace
{
constexpr double kPi = rap::Pi;
using Field = std::function<Vec3(const Vec3&)>;

std::vector<Vec3> VertexField(const SurfaceMesh& mesh, const Field& field)
{
  std::vector<Vec3> d(mesh.NumberOfVertices());
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    const Vec3 f = field(mesh.Point(v));
    const Vec3& n = mesh.VertexNormal(v);
    d[v] = (f - f.dot(n) * n).normalized();
  }
  return d;
}

// Per face the field at its centre, in its plane: the tiles' direction.
std::vector<Vec3> FaceField(const SurfaceMesh& mesh, const Field& field)
{
  std::vector<Vec3> d(mesh.NumberOfFaces());
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const Triangle& t = mesh.Face(f);
    const Vec3 c = (mesh.Point(t[0]) + mesh.Point(t[1]) + mesh.Point(t[2])) / 3.0;
    const Vec3 v = field(c);
    const Vec3& n = mesh.FaceNormal(f);
    d[f] = (v - v.dot(n) * n).normalized();
  }
  return d;
}

// Curve edges along a path of vertices, each marked with the way it runs.
void AddCurve(const SurfaceMesh& mesh, const std::vector<int>& path, std::vector<signed char>& curves)
{
  curves.resize(mesh.NumberOfEdges(), 0);
  for (size_t k = 0; k + 1 < path.size(); ++k)
  {
    int h = mesh.FindHalfEdge(path[k], path[k + 1]);
    const bool along = h >= 0;
    h = along ? h : mesh.FindHalfEdge(path[k + 1], path[k]);
    ASSERT_GE(h, 0) << path[k] << " " << path[k + 1];
    const int e = mesh.EdgeOf(h);
    curves[e] = static_cast<signed char>((mesh.EdgeHalfEdgeOf(e) == h) == along ? 1 : -1);
  }
}

// Share of the curves' length whose two faces move opposite ways (more than
// 120 degrees apart, the faces' motions compared in 3D).
double OppositeShare(const SurfaceMesh& mesh, const FlowRegions& flow, const std::vector<signed char>& curves)
{
  double total = 0.0, opposite = 0.0;
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    if (!curves[e] || mesh.Twin(h) < 0)
    {
      continue;
    }
    const double length = (mesh.Point(mesh.To(h)) - mesh.Point(mesh.From(h))).norm();
    const Vec3 a = flow.Motion(mesh, SurfaceMesh::FaceOf(h));
    const Vec3 b = flow.Motion(mesh, SurfaceMesh::FaceOf(mesh.Twin(h)));
    total += length;
    opposite += a.dot(b) < -0.5 ? length : 0.0;
  }
  return total > 0.0 ? opposite / total : 0.0;
}

// The vertices on the continuation cuts.
std::vector<Vec3> ContinuationPoints(const SurfaceMesh& mesh, const FlowRegions& flow)
{
  std::vector<Vec3> points;
  for (size_t k = 0; k < flow.CutEdges().size(); ++k)
  {
    if (flow.CutContinuesCurve()[k])
    {
      const int h = mesh.EdgeHalfEdgeOf(flow.CutEdges()[k]);
      points.push_back(mesh.Point(mesh.From(h)));
      points.push_back(mesh.Point(mesh.To(h)));
    }
  }
  return points;
}

// Inside each region the motion is continuous: every link between two
// patterned faces of one region keeps its wanted relation (faces moving the
// same way, up to the field's own turning).
void ExpectContinuousRegions(const SurfaceMesh& mesh, const FlowRegions& flow,
  const std::vector<signed char>& curves, const std::vector<char>& holes = {})
{
  int links = 0, broken = 0;
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    if (mesh.Twin(h) < 0 || curves[e])
    {
      continue;
    }
    const int f = SurfaceMesh::FaceOf(h), g = SurfaceMesh::FaceOf(mesh.Twin(h));
    if (!holes.empty() && (holes[f] || holes[g]))
    {
      continue;
    }
    const Vec3 a = flow.Motion(mesh, f), b = flow.Motion(mesh, g);
    // Where the field itself turns by less than 45 degrees between the faces.
    if (flow.FaceRegion(f) == flow.FaceRegion(g) && std::abs(a.dot(b)) > 0.7)
    {
      ++links;
      broken += a.dot(b) < 0.0 ? 1 : 0;
    }
  }
  EXPECT_GT(links, 0);
  EXPECT_EQ(broken, 0);
}

int GridId(int n, int i, int j)
{
  return j * (n + 1) + i;
}

FlowRegions::Options Tiles(double tile)
{
  FlowRegions::Options o;
  o.MinimumRegionArea = tile * tile;
  o.MinimumRegionWidth = 0.5 * tile;
  o.CurveClearance = 1.5 * tile;
  o.NearCurveCost = 8.0;
  o.ContinuationLength = 60.0 * tile;
  return o;
}

const Field kAlongX = [](const Vec3&) { return Vec3(1.0, 0.0, 0.0); };

// flow.Compute with field's directions on the faces and at the vertices.
bool ComputeWithField(FlowRegions& flow, const SurfaceMesh& mesh, const Field& field,
  const std::vector<char>& holes, const std::vector<signed char>& curves,
  const FlowRegions::Options& options, std::string& error,
  const ParallelFor& parallelFor = SequentialFor)
{
  return flow.Compute(mesh, FaceField(mesh, field), holes, VertexField(mesh, field), curves,
    options, error, parallelFor);
}

// The curve edges between faces on different sides: side(the sum of a face's
// corners) differs across them (a closed mesh: every edge has two faces).
std::vector<signed char> CurvesBetweenSides(
  const SurfaceMesh& mesh, const std::function<int(const Vec3&)>& side)
{
  std::vector<signed char> curves(mesh.NumberOfEdges(), 0);
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    const Triangle& a = mesh.Face(SurfaceMesh::FaceOf(h));
    const Triangle& b = mesh.Face(SurfaceMesh::FaceOf(mesh.Twin(h)));
    curves[e] = side(mesh.Point(a[0]) + mesh.Point(a[1]) + mesh.Point(a[2])) !=
        side(mesh.Point(b[0]) + mesh.Point(b[1]) + mesh.Point(b[2]))
      ? 1
      : 0;
  }
  return curves;
}

// The faces at a sphere's poles (|z| > 0.99 at their first corner), where
// the latitudes turn too fast to tile.
std::vector<char> PoleHoles(const SurfaceMesh& mesh)
{
  std::vector<char> holes(mesh.NumberOfFaces(), 0);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    holes[f] = std::abs(mesh.Point(mesh.Face(f)[0]).z()) > 0.99;
  }
  return holes;
}

// A PlaneGrid(n) whose curves run along its rows and columns, with the
// field along x.
struct GridCase
{
  explicit GridCase(int n)
    : N(n)
    , Mesh(PlaneGrid(n).Build())
  {
  }

  // The curve along row j from column i0 to column i1.
  void AddRow(int i0, int i1, int j)
  {
    std::vector<int> path;
    for (int i = i0; i <= i1; ++i)
    {
      path.push_back(GridId(this->N, i, j));
    }
    AddCurve(this->Mesh, path, this->Curves);
  }

  // The curve along column i from row j0 to row j1.
  void AddColumn(int i, int j0, int j1)
  {
    std::vector<int> path;
    for (int j = j0; j <= j1; ++j)
    {
      path.push_back(GridId(this->N, i, j));
    }
    AddCurve(this->Mesh, path, this->Curves);
  }

  bool Compute(FlowRegions& flow, const FlowRegions::Options& options)
  {
    return ComputeWithField(flow, this->Mesh, kAlongX, {}, this->Curves, options, this->Error);
  }

  int N;
  SurfaceMesh Mesh;
  std::vector<signed char> Curves;
  std::string Error;
};
}

TEST(FlowRegions, ClosedCurveOnASphere)
{
  // The equator of a sphere with a latitude field: two regions, opposite
  // along the whole curve, no cut (the poles' +1 singularities need none).
  const SurfaceMesh mesh = Icosphere(4).Build();
  const Vec3 axis = Vec3(0.03, 0.02, 1.0).normalized();
  const Field latitudes = [axis](const Vec3& p) { return Vec3(axis.cross(p)); };
  const std::vector<signed char> curves =
    CurvesBetweenSides(mesh, [](const Vec3& corners) { return corners.z() > 0.0 ? 1 : 0; });
  std::vector<char> holes(mesh.NumberOfFaces(), 0);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    // The poles, where the field turns too fast to tile.
    for (int v : mesh.Face(f))
    {
      holes[f] = holes[f] || std::abs(mesh.Point(v).dot(axis)) > 0.98;
    }
  }
  FlowRegions flow;
  std::string error;
  ASSERT_TRUE(ComputeWithField(flow, mesh, latitudes, holes, curves, Tiles(0.1), error)) << error;
  EXPECT_EQ(flow.NumberOfTerminals(), 0);
  EXPECT_TRUE(flow.CutEdges().empty());
  EXPECT_EQ(flow.NumberOfRegions(), 2);
  EXPECT_DOUBLE_EQ(flow.CurveAgreement(), 1.0);
  EXPECT_DOUBLE_EQ(OppositeShare(mesh, flow, curves), 1.0);
  ExpectContinuousRegions(mesh, flow, curves, holes);
}

TEST(FlowRegions, OpenCurveOnAPlaneContinuesAlongTheField)
{
  // A segment along x in the middle of a plane, the field along x: the
  // motion must turn across the whole segment, so the turn continues from its
  // ends along the field (here: straight on, to the boundary).
  GridCase grid(40);
  grid.AddRow(12, 28, 20);
  FlowRegions flow;
  ASSERT_TRUE(grid.Compute(flow, Tiles(0.1))) << grid.Error;
  EXPECT_EQ(flow.NumberOfTerminals(), 2);
  EXPECT_DOUBLE_EQ(flow.CurveAgreement(), 1.0);
  EXPECT_DOUBLE_EQ(OppositeShare(grid.Mesh, flow, grid.Curves), 1.0);
  EXPECT_EQ(flow.NumberOfRegions(), 2);
  // The continuations run on along y = 0.5 to the two sides of the plane.
  const std::vector<Vec3> points = ContinuationPoints(grid.Mesh, flow);
  ASSERT_FALSE(points.empty());
  double xmin = 1.0, xmax = 0.0;
  for (const Vec3& p : points)
  {
    EXPECT_NEAR(p.y(), 0.5, 1e-9);
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
  }
  EXPECT_NEAR(xmin, 0.0, 1e-9);
  EXPECT_NEAR(xmax, 1.0, 1e-9);
  EXPECT_NEAR(flow.CutLength(), 0.6, 1e-9);
  ExpectContinuousRegions(grid.Mesh, flow, grid.Curves);
}

TEST(FlowRegions, ContinuationsFollowAFieldAcrossTheMeshEdges)
{
  // The field at 30 degrees to the grid's edges; the curve follows it (as
  // salient curves do, the field being made from them) from (0.3, 0.3) for a
  // length of 0.35. The continuations follow the field's line through it
  // within two edge lengths, although no mesh edge runs that way.
  const int n = 60;
  const SurfaceMesh mesh = PlaneGrid(n).Build();
  const double a = 30.0 * kPi / 180.0;
  const Vec3 d(std::cos(a), std::sin(a), 0.0);
  const Field field = [d](const Vec3&) { return d; };
  // The curve: vertices nearest to the line, joined by grid steps.
  std::vector<int> path;
  const Vec3 start(0.3, 0.3, 0.0);
  int i = 18, j = 18;
  path.push_back(GridId(n, i, j));
  while ((Vec3(i, j, 0.0) / n - start).norm() < 0.35)
  {
    // The step (right, up or diagonal) that stays nearest to the line.
    const Vec3 steps[3] = { Vec3(i + 1, j, 0), Vec3(i, j + 1, 0), Vec3(i + 1, j + 1, 0) };
    int best = 0;
    double nearest = HUGE_VAL;
    for (int k = 0; k < 3; ++k)
    {
      const int si = static_cast<int>(steps[k].x()), sj = static_cast<int>(steps[k].y());
      const bool edge = mesh.FindHalfEdge(GridId(n, i, j), GridId(n, si, sj)) >= 0 ||
        mesh.FindHalfEdge(GridId(n, si, sj), GridId(n, i, j)) >= 0;
      const Vec3 r = steps[k] / n - start;
      const double off = (r - r.dot(d) * d).norm();
      if (edge && off < nearest)
      {
        nearest = off;
        best = k;
      }
    }
    i = static_cast<int>(steps[best].x());
    j = static_cast<int>(steps[best].y());
    path.push_back(GridId(n, i, j));
  }
  std::vector<signed char> curves;
  AddCurve(mesh, path, curves);
  FlowRegions flow;
  std::string error;
  ASSERT_TRUE(ComputeWithField(flow, mesh, field, {}, curves, Tiles(0.1), error)) << error;
  EXPECT_DOUBLE_EQ(OppositeShare(mesh, flow, curves), 1.0);
  const std::vector<Vec3> points = ContinuationPoints(mesh, flow);
  ASSERT_GT(points.size(), 20u);
  double worst = 0.0;
  for (const Vec3& p : points)
  {
    const Vec3 r = p - start;
    worst = std::max(worst, (r - r.dot(d) * d).norm());
  }
  EXPECT_LT(worst, 2.0 / n) << "a continuation strays " << worst * n << " edges off the field line";
  ExpectContinuousRegions(mesh, flow, curves);
}

TEST(FlowRegions, AContinuationThatClosesOnItselfEndsWhereItCloses)
{
  // Circles around the grid's centre: the streamline from a vertex off the
  // centre is a closed orbit. It ends where it comes back into a face it ran
  // through (after about one turn, each face once), instead of running round
  // until MaximumLength or MaximumFaces.
  const int n = 30;
  const SurfaceMesh mesh = PlaneGrid(n).Build();
  const Vec3 centre(0.5, 0.5, 0.0);
  std::vector<Vec3> field(mesh.NumberOfVertices());
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    const Vec3 r = mesh.Point(v) - centre;
    field[v] = r.norm() > 0.0 ? Vec3(Vec3::UnitZ().cross(r).normalized()) : Vec3::UnitX();
  }
  StreamlineOptions options;
  options.Symmetry = 2;
  options.MaximumLength = 1000.0;
  const int start = GridId(n, 15, 8);
  const Streamline line =
    TraceStreamline(mesh, field, start, field[start], [](int) { return false; }, options);
  const std::set<int> faces(line.Faces.begin(), line.Faces.end());
  EXPECT_EQ(faces.size(), line.Faces.size());
  EXPECT_EQ(line.Reason, Streamline::End::Singular);
  // About one turn of radius 7 edges.
  const double turn = 2.0 * kPi * 7.0 / n;
  EXPECT_GT(line.Length, 0.8 * turn);
  EXPECT_LT(line.Length, 1.2 * turn);
  for (const Vec3& p : line.Points)
  {
    EXPECT_NEAR((p - centre).norm(), 7.0 / n, 1.0 / n);
  }
}

TEST(FlowRegions, OpenCurveOnASphereClosesAlongItsLatitude)
{
  // An arc of 120 degrees of the latitude z = 0.3 on a sphere whose field
  // runs along the latitudes: the continuation closes the circle along the
  // same latitude (the field line through the arc).
  const SurfaceMesh mesh = Icosphere(5).Build();
  const Vec3 axis = Vec3::UnitZ();
  const Field latitudes = [axis](const Vec3& p) { return Vec3(axis.cross(p)); };
  // The arc: nearest vertices to points of the latitude, joined along edges.
  const double z = 0.3, r = std::sqrt(1.0 - z * z);
  std::vector<int> path;
  for (int k = 0; k <= 400; ++k)
  {
    const double phi = (2.0 * kPi / 3.0) * k / 400.0;
    const int best = NearestVertex(mesh, Vec3(r * std::cos(phi), r * std::sin(phi), z));
    if (path.empty() || path.back() != best)
    {
      // Grid neighbours along the latitude are mesh neighbours on this mesh.
      if (!path.empty() && mesh.SpokeIndex(path.back(), best) < 0)
      {
        // Two steps through the common neighbour nearest to the latitude.
        int via = -1;
        double off = HUGE_VAL;
        for (int s = 0; s < mesh.NumberOfSpokes(best); ++s)
        {
          const int w = mesh.Spoke(best, s);
          const double o = std::abs(mesh.Point(w).z() - z);
          if (mesh.SpokeIndex(path.back(), w) >= 0 && o < off)
          {
            via = w;
            off = o;
          }
        }
        ASSERT_GE(via, 0);
        path.push_back(via);
      }
      path.push_back(best);
    }
  }
  std::vector<signed char> curves;
  AddCurve(mesh, path, curves);
  const std::vector<char> holes = PoleHoles(mesh);
  FlowRegions flow;
  std::string error;
  ASSERT_TRUE(ComputeWithField(flow, mesh, latitudes, holes, curves, Tiles(0.1), error)) << error;
  EXPECT_DOUBLE_EQ(OppositeShare(mesh, flow, curves), 1.0);
  EXPECT_EQ(flow.NumberOfRegions(), 2);
  const std::vector<Vec3> points = ContinuationPoints(mesh, flow);
  ASSERT_FALSE(points.empty());
  const double edge = mesh.MeanEdgeLength();
  for (const Vec3& p : points)
  {
    EXPECT_NEAR(p.z(), z, 2.0 * edge) << p.transpose();
  }
  // Closing the circle: the continuation is about the rest of the latitude.
  EXPECT_NEAR(flow.CutLength(), (4.0 * kPi / 3.0) * r, 0.25 * (4.0 * kPi / 3.0) * r);
  ExpectContinuousRegions(mesh, flow, curves, holes);
}

TEST(FlowRegions, CurveEndingAtTheBoundary)
{
  // A segment from the boundary x = 0 to the middle: only its inner end
  // needs a continuation, which runs on along the field to x = 1.
  GridCase grid(40);
  grid.AddRow(0, 20, 13);
  FlowRegions flow;
  ASSERT_TRUE(grid.Compute(flow, Tiles(0.1))) << grid.Error;
  EXPECT_EQ(flow.NumberOfTerminals(), 1);
  EXPECT_DOUBLE_EQ(OppositeShare(grid.Mesh, flow, grid.Curves), 1.0);
  EXPECT_EQ(flow.NumberOfRegions(), 2);
  for (const Vec3& p : ContinuationPoints(grid.Mesh, flow))
  {
    EXPECT_NEAR(p.y(), 13.0 / grid.N, 1e-9);
    EXPECT_GE(p.x(), 0.5 - 1e-9);
  }
  EXPECT_NEAR(flow.CutLength(), 0.5, 1e-9);
}

TEST(FlowRegions, TwoCrossingOpenCurves)
{
  // Two segments crossing in a "+" on a plane, with a cross field along the
  // grid (each segment along an arm): a half turn across both, everywhere.
  // The four ends pair up, each continuing along its own arm to the boundary.
  GridCase grid(40);
  grid.AddRow(10, 30, 20);
  grid.AddColumn(20, 10, 30);
  FlowRegions::Options options = Tiles(0.1);
  options.Symmetry = 4;
  FlowRegions flow;
  ASSERT_TRUE(grid.Compute(flow, options)) << grid.Error;
  EXPECT_EQ(flow.NumberOfTerminals(), 4); // the crossing has four curve edges: even
  EXPECT_DOUBLE_EQ(OppositeShare(grid.Mesh, flow, grid.Curves), 1.0);
  EXPECT_EQ(flow.NumberOfRegions(), 4);
  for (const Vec3& p : ContinuationPoints(grid.Mesh, flow))
  {
    // On the lines x = 0.5 or y = 0.5, beyond the segments.
    const bool onX = std::abs(p.y() - 0.5) < 1e-9 && std::abs(p.x() - 0.5) >= 0.25 - 1e-9;
    const bool onY = std::abs(p.x() - 0.5) < 1e-9 && std::abs(p.y() - 0.5) >= 0.25 - 1e-9;
    EXPECT_TRUE(onX || onY) << p.transpose();
  }
  EXPECT_NEAR(flow.CutLength(), 4 * 0.25, 1e-9);
}

TEST(FlowRegions, CrossFieldQuarterTurnAcrossACurve)
{
  // A cross field along the grid and a segment along x, with a quarter turn
  // wanted across it (counter-clockwise from its left to its right side).
  GridCase grid(40);
  grid.AddRow(0, 40, 20); // running +x: its left side is y > 0.5
  const SurfaceMesh& mesh = grid.Mesh;
  const std::vector<signed char>& curves = grid.Curves;
  FlowRegions::Options options = Tiles(0.1);
  options.Symmetry = 4;
  options.BoundaryTurn = 1;
  FlowRegions flow;
  ASSERT_TRUE(grid.Compute(flow, options)) << grid.Error;
  EXPECT_DOUBLE_EQ(flow.CurveAgreement(), 1.0);
  EXPECT_EQ(flow.NumberOfRegions(), 2);
  EXPECT_TRUE(flow.CutEdges().empty());
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    if (!curves[e])
    {
      continue;
    }
    const int h = mesh.EdgeHalfEdgeOf(e);
    const int f = SurfaceMesh::FaceOf(h), g = SurfaceMesh::FaceOf(mesh.Twin(h));
    const Triangle& t = mesh.Face(f);
    const bool fLeft = mesh.Point(t[0]).y() + mesh.Point(t[1]).y() + mesh.Point(t[2]).y() > 1.5;
    const Vec3 left = flow.Motion(mesh, fLeft ? f : g), right = flow.Motion(mesh, fLeft ? g : f);
    ASSERT_NEAR(Vec3::UnitZ().cross(left).dot(right), 1.0, 1e-9) << e;
  }
}

TEST(FlowRegions, SectorsOfASphereWithAFieldAcrossTheirMeet)
{
  // Three meridian curves from pole to pole (the old test of region turns:
  // three mutually adjacent regions cannot be pairwise opposite). Their ends
  // at the poles are odd junctions; the cut that pairs them must cross the
  // latitude field, and does, so that every curve keeps its half turn.
  const SurfaceMesh mesh = Icosphere(4).Build();
  const Field latitudes = [](const Vec3& p) { return Vec3(Vec3(0.05, 0.03, 1.0).normalized().cross(p)); };
  auto sector = [](const Vec3& p) {
    return static_cast<int>((std::atan2(p.y(), p.x()) + kPi) / (2.0 * kPi / 3.0)) % 3;
  };
  const std::vector<signed char> curves = CurvesBetweenSides(mesh, sector);
  FlowRegions flow;
  std::string error;
  ASSERT_TRUE(ComputeWithField(flow, mesh, latitudes, {}, curves, FlowRegions::Options(), error))
    << error;
  EXPECT_EQ(flow.NumberOfTerminals(), 2);
  EXPECT_DOUBLE_EQ(flow.CurveAgreement(), 1.0);
  // The three sectors and a fourth where the cut splits one (a fifth if it
  // passes from one sector into the next across a curve).
  EXPECT_GE(flow.NumberOfRegions(), 4);
  EXPECT_LE(flow.NumberOfRegions(), 5);
  // One cut from pole to pole (half a great circle, along mesh edges).
  EXPECT_GT(flow.CutLength(), kPi);
  EXPECT_LT(flow.CutLength(), 1.3 * kPi);
}

TEST(FlowRegions, SmallRegionsJoinTheirNeighbour)
{
  // Two parallel segments two edges apart on a plane along the field: the
  // strip between them is narrower than the minimum width and joins one side
  // (the paper's edge collapse); with no minimum it stays a region of its own.
  GridCase grid(40);
  grid.AddRow(0, 40, 20);
  grid.AddRow(0, 40, 22);
  FlowRegions keep, join;
  FlowRegions::Options none;
  ASSERT_TRUE(grid.Compute(keep, none));
  EXPECT_EQ(keep.NumberOfRegions(), 3);
  EXPECT_EQ(keep.NumberOfMergedRegions(), 0);
  ASSERT_TRUE(grid.Compute(join, Tiles(0.2)));
  EXPECT_EQ(join.NumberOfRegions(), 2);
  EXPECT_EQ(join.NumberOfMergedRegions(), 1);
  // One of the two curves still turns the motion; the other, two edges off,
  // runs inside a region.
  EXPECT_NEAR(join.CurveAgreement(), 0.5, 1e-9);
}

TEST(FlowRegions, TinyRegionsJoinWhateverTheCurvesLose)
{
  // The strip between two parallel segments two edges apart (width 2 area /
  // perimeter = 0.048 on the unit grid) without the joins that keep curves'
  // turns: below TinyRegionWidth it joins a side although one curve loses
  // its turn; just above it, it stays a region of its own.
  GridCase grid(40);
  grid.AddRow(0, 40, 20);
  grid.AddRow(0, 40, 22);
  FlowRegions::Options options;
  options.TinyRegionWidth = 0.05;
  FlowRegions join, keep;
  ASSERT_TRUE(grid.Compute(join, options));
  EXPECT_EQ(join.NumberOfRegions(), 2);
  EXPECT_EQ(join.NumberOfMergedRegions(), 1);
  EXPECT_NEAR(join.CurveAgreement(), 0.5, 1e-9);
  options.TinyRegionWidth = 0.045;
  ASSERT_TRUE(grid.Compute(keep, options));
  EXPECT_EQ(keep.NumberOfRegions(), 3);
  EXPECT_EQ(keep.NumberOfMergedRegions(), 0);
  EXPECT_DOUBLE_EQ(keep.CurveAgreement(), 1.0);
  // By area alone: the strip's 0.05 is below 0.06, not below 0.04.
  options.TinyRegionWidth = 0.0;
  for (const double area : { 0.06, 0.04 })
  {
    options.TinyRegionArea = area;
    FlowRegions flow;
    ASSERT_TRUE(grid.Compute(flow, options));
    EXPECT_EQ(flow.NumberOfRegions(), area > 0.05 ? 2 : 3) << area;
  }
}

// Layout number layout of ten short staggered curves along the rows of an
// n x n grid, one to a few rows apart (pseudo-random, the same every run).
std::vector<signed char> CloseCurves(const SurfaceMesh& mesh, int n, int layout, int count = 10)
{
  std::vector<signed char> curves(mesh.NumberOfEdges(), 0);
  unsigned state = 12345u * static_cast<unsigned>(layout);
  auto draw = [&state](int m) {
    state = state * 1103515245u + 12345u;
    return static_cast<int>((state >> 16) % static_cast<unsigned>(m));
  };
  for (int c = 0; c < count; ++c)
  {
    const int j = 4 + draw(n - 8), i0 = 2 + draw(n - 16), length = 6 + draw(12);
    std::vector<int> path;
    for (int i = i0; i <= std::min(n - 2, i0 + length); ++i)
    {
      path.push_back(GridId(n, i, j));
    }
    AddCurve(mesh, path, curves);
  }
  return curves;
}

TEST(FlowRegions, PocketsBetweenCloseCurvesAndCutsKeepTheCurvesTurn)
{
  // Short staggered crest-like curves one to a few edges apart on a bumpy
  // surface, a wavy field along them, tiles 1.5 edges long (a coarse mesh,
  // as scanned meshes are next to the tiles): cuts from the curves' ends
  // pass a cell or so from a neighbouring curve and leave pockets of one or
  // two cells between them. A pocket is too small to stay a region, and
  // joining it to a neighbour takes the turn off the curve on its boundary
  // (the region on its other side is the same); the cuts are chosen again
  // around such pockets' edges, which gives the curves their turn back. With
  // one plan, 5 of these 12 layouts kept 94.9-99.0% of the curve length.
  const int n = 36;
  const SurfaceMesh mesh = BumpyGrid(n, 0.08).Build();
  const Field wavy = [](const Vec3& p) {
    return Vec3(1.0, 0.25 * std::sin(5.0 * p.y() + 3.0 * p.x()), 0.0);
  };
  const double tile = 1.5 / n;
  const FlowRegions::Options options = Tiles(tile);
  double sum = 0.0;
  for (int layout = 1; layout <= 12; ++layout)
  {
    const std::vector<signed char> curves = CloseCurves(mesh, n, layout);
    FlowRegions flow;
    std::string error;
    ASSERT_TRUE(ComputeWithField(flow, mesh, wavy, {}, curves, options, error)) << error;
    EXPECT_GE(flow.CurveAgreement(), 0.99) << "layout " << layout;
    EXPECT_DOUBLE_EQ(OppositeShare(mesh, flow, curves), flow.CurveAgreement()) << layout;
    sum += flow.CurveAgreement();
    ExpectContinuousRegions(mesh, flow, curves);
    // No region of a handful of cells is left: each is at least the minimum
    // area and width.
    std::vector<double> area(flow.NumberOfRegions(), 0.0), perimeter(area.size(), 0.0);
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      area[flow.FaceRegion(f)] += mesh.FaceArea(f);
      for (int k = 0; k < 3; ++k)
      {
        const int t = mesh.Twin(3 * f + k);
        if (t >= 0 && flow.FaceRegion(SurfaceMesh::FaceOf(t)) != flow.FaceRegion(f))
        {
          perimeter[flow.FaceRegion(f)] +=
            (mesh.Point(mesh.To(3 * f + k)) - mesh.Point(mesh.From(3 * f + k))).norm();
        }
      }
    }
    for (size_t r = 0; r < area.size(); ++r)
    {
      EXPECT_GE(area[r], options.MinimumRegionArea) << "layout " << layout << " region " << r;
      EXPECT_GE(perimeter[r] > 0.0 ? 2.0 * area[r] / perimeter[r] : 1.0, options.MinimumRegionWidth)
        << "layout " << layout << " region " << r;
    }
  }
  EXPECT_GE(sum / 12.0, 0.998);
}

TEST(FlowRegions, ReplansKeepTheBestPlanAndTheRegionsAreTheContinuousParts)
{
  // The pocket layouts again, each planned with 0, 1 and 2 re-plans. More
  // re-plans never keep less curve length (the best plan is kept, and the
  // first plans are the same: a re-plan reuses the earlier plans' searches
  // and routes where the newly avoided edges cannot change them). Whatever
  // the joins of small regions did, the regions are the parts of the mesh
  // joined by links across which the motion continues, numbered in order of
  // their first face: found here by brute force from the motions alone.
  const int n = 36;
  const SurfaceMesh mesh = BumpyGrid(n, 0.08).Build();
  const Field wavy = [](const Vec3& p) {
    return Vec3(1.0, 0.25 * std::sin(5.0 * p.y() + 3.0 * p.x()), 0.0);
  };
  FlowRegions::Options options = Tiles(1.5 / n);
  int replanned = 0;
  for (int layout = 1; layout <= 12; ++layout)
  {
    const std::vector<signed char> curves = CloseCurves(mesh, n, layout);
    double agreement = -1.0;
    for (int replans = 0; replans <= 2; ++replans)
    {
      options.Replans = replans;
      FlowRegions flow;
      std::string error;
      ASSERT_TRUE(ComputeWithField(flow, mesh, wavy, {}, curves, options, error)) << error;
      EXPECT_GE(flow.CurveAgreement(), agreement) << "layout " << layout << ", " << replans;
      replanned += flow.CurveAgreement() > agreement && replans > 0;
      agreement = flow.CurveAgreement();
      // Brute force: join the faces across every interior edge where the
      // motion carried over the hinge is nearer the other face's motion than
      // its opposite.
      const int nf = mesh.NumberOfFaces();
      std::vector<int> parent(nf);
      std::iota(parent.begin(), parent.end(), 0);
      auto find = [&parent](int a) {
        while (parent[a] != a)
        {
          a = parent[a] = parent[parent[a]];
        }
        return a;
      };
      for (int e = 0; e < mesh.NumberOfEdges(); ++e)
      {
        const int h = mesh.EdgeHalfEdgeOf(e);
        if (mesh.Twin(h) < 0)
        {
          continue;
        }
        const int f = SurfaceMesh::FaceOf(h), g = SurfaceMesh::FaceOf(mesh.Twin(h));
        const Vec3 edge = (mesh.Point(mesh.To(h)) - mesh.Point(mesh.From(h))).normalized();
        const Vec3 a = flow.Motion(mesh, f);
        const Vec3 carried = a.dot(edge) * edge +
          a.dot(mesh.FaceNormal(f).cross(edge)) * mesh.FaceNormal(g).cross(edge);
        if (carried.dot(flow.Motion(mesh, g)) > 0.0)
        {
          parent[find(f)] = find(g);
        }
      }
      std::vector<int> number(nf, -1);
      int count = 0;
      for (int f = 0; f < nf; ++f)
      {
        int& r = number[find(f)];
        r = r < 0 ? count++ : r;
        ASSERT_EQ(flow.FaceRegion(f), r)
          << "layout " << layout << ", " << replans << ", face " << f;
      }
      EXPECT_EQ(flow.NumberOfRegions(), count) << "layout " << layout << ", " << replans;
    }
  }
  // The re-plans gained somewhere (else this would not test them).
  EXPECT_GT(replanned, 0);
}

TEST(FlowRegions, ReplansSearchAgainOnlyWhereTheDearerEdgesChangeTheSearch)
{
  // A generated scan (rap::test::ScannedOrganic, 8k vertices) whose
  // sharpest edges are the curves: many short pieces a cell or so apart, as
  // crest lines of scan texture are, and so many pockets, whose dear edges
  // lie on the search paths of many vertices. The bridges' search of a
  // re-plan made again only behind the edges that became dear (ReuseSearch)
  // gives the plan that searching the whole mesh again gives, face by face.
  vtkSmartPointer<vtkPolyData> poly = MakeShape(Shape::ScannedOrganic, 8000);
  MeshData data;
  for (vtkIdType p = 0; p < poly->GetNumberOfPoints(); ++p)
  {
    data.Points.emplace_back(poly->GetPoint(p));
  }
  const vtkIdType* ids;
  vtkIdType count;
  auto polys = vtk::TakeSmartPointer(poly->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    polys->GetCurrentCell(count, ids);
    data.Triangles.push_back({ static_cast<int>(ids[0]), static_cast<int>(ids[1]),
      static_cast<int>(ids[2]) });
  }
  const SurfaceMesh mesh = data.Build();
  std::vector<signed char> curves(mesh.NumberOfEdges(), 0);
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    curves[e] = mesh.Twin(h) >= 0 &&
        mesh.FaceNormal(SurfaceMesh::FaceOf(h))
            .dot(mesh.FaceNormal(SurfaceMesh::FaceOf(mesh.Twin(h)))) < std::cos(0.35)
      ? 1
      : 0;
  }
  const Field latitudes = [](const Vec3& p) { return Vec3(-p.y(), p.x(), 0.0); };
  FlowRegions::Options options = Tiles(1.5 * mesh.MeanEdgeLength());
  FlowRegions flow[2];
  for (int k = 0; k < 2; ++k)
  {
    options.ReuseSearch = k == 0;
    std::string error;
    ASSERT_TRUE(ComputeWithField(flow[k], mesh, latitudes, {}, curves, options, error)) << error;
  }
  std::printf("%d terminals, %d merged regions, agreement %.4f\n", flow[0].NumberOfTerminals(),
    flow[0].NumberOfMergedRegions(), flow[0].CurveAgreement());
  // Every plan alike, not only the kept one (a worse replan is not kept).
  EXPECT_GT(flow[0].PlanAgreements().size(), 1u);
  EXPECT_EQ(flow[0].PlanAgreements(), flow[1].PlanAgreements());
  EXPECT_EQ(flow[0].CurveAgreement(), flow[1].CurveAgreement());
  EXPECT_EQ(flow[0].CutLength(), flow[1].CutLength());
  EXPECT_EQ(flow[0].CutEdges(), flow[1].CutEdges());
  ASSERT_EQ(flow[0].NumberOfRegions(), flow[1].NumberOfRegions());
  int differ = 0;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    differ += flow[0].FaceTurn(f) != flow[1].FaceTurn(f) ||
              flow[0].FaceRegion(f) != flow[1].FaceRegion(f);
  }
  EXPECT_EQ(differ, 0);
}

TEST(FlowRegions, ParallelRoutesGiveTheSequentialResult)
{
  // Many open arcs of latitudes on a noisy sphere whose field runs along the
  // latitudes: their ends are joined by many cuts, each routed on its own
  // (in parallel when a ParallelFor is given, as are the two clearance
  // searches, from the curves and from their ends, that the cut cost reads).
  // Uneven chunks run on three threads in reverse order must give exactly
  // the sequential result.
  MeshData data = Icosphere(5);
  for (size_t v = 0; v < data.Points.size(); ++v)
  {
    // Deterministic radial noise of about a tenth of an edge.
    data.Points[v] *= 1.0 + 0.004 * std::sin(12.9898 * v + 78.233 * std::sin(0.37 * v));
  }
  const SurfaceMesh mesh = data.Build();
  const Vec3 axis = Vec3::UnitZ();
  const Field latitudes = [axis](const Vec3& p) { return Vec3(axis.cross(p)); };
  // The mesh path from a to b with the fewest edges (breadth first).
  auto join = [&mesh](int a, int b) {
    std::vector<int> parent(mesh.NumberOfVertices(), -1), queue(1, a);
    parent[a] = a;
    for (size_t head = 0; head < queue.size() && parent[b] < 0; ++head)
    {
      for (int k = 0; k < mesh.NumberOfSpokes(queue[head]); ++k)
      {
        const int w = mesh.Spoke(queue[head], k);
        if (parent[w] < 0)
        {
          parent[w] = queue[head];
          queue.push_back(w);
        }
      }
    }
    std::vector<int> path;
    for (int v = b; v != a; v = parent[v])
    {
      path.push_back(v);
    }
    std::reverse(path.begin(), path.end());
    return path;
  };
  std::vector<signed char> curves;
  for (int arc = 0; arc < 6; ++arc)
  {
    const double z = -0.6 + 0.24 * arc, r = std::sqrt(1.0 - z * z);
    const double phi0 = 1.1 * arc, phi1 = phi0 + 1.2 + 0.2 * arc;
    std::vector<int> path(1, NearestVertex(mesh, Vec3(r * std::cos(phi0), r * std::sin(phi0), z)));
    for (int k = 1; k <= 40; ++k)
    {
      const double phi = phi0 + (phi1 - phi0) * k / 40.0;
      const int v = NearestVertex(mesh, Vec3(r * std::cos(phi), r * std::sin(phi), z));
      if (v != path.back())
      {
        for (int w : join(path.back(), v))
        {
          path.push_back(w);
        }
      }
    }
    AddCurve(mesh, path, curves);
  }
  const std::vector<char> holes = PoleHoles(mesh);
  const ParallelFor threaded = [](int count, const std::function<void(int, int)>& body) {
    std::vector<std::pair<int, int>> chunks;
    for (int begin = 0, size = 1; begin < count; begin += size, size = size % 3 + 1)
    {
      chunks.emplace_back(begin, std::min(count, begin + size));
    }
    std::atomic<int> next(static_cast<int>(chunks.size()));
    auto work = [&] {
      for (int k = --next; k >= 0; k = --next)
      {
        body(chunks[k].first, chunks[k].second);
      }
    };
    std::thread a(work), b(work);
    work();
    a.join();
    b.join();
  };
  for (double continuation : { 0.0, 6.0 })
  {
    FlowRegions::Options options = Tiles(0.1);
    options.ContinuationLength = continuation;
    FlowRegions sequential, parallel;
    std::string error;
    ASSERT_TRUE(ComputeWithField(sequential, mesh, latitudes, holes, curves, options, error))
      << error;
    ASSERT_TRUE(
      ComputeWithField(parallel, mesh, latitudes, holes, curves, options, error, threaded))
      << error;
    // Routes were made: the twelve open ends (and the poles' holes) are joined by cuts.
    EXPECT_GE(sequential.NumberOfTerminals(), 12);
    EXPECT_GT(sequential.CutEdges().size(), 20u);
    EXPECT_EQ(parallel.CutEdges(), sequential.CutEdges());
    EXPECT_EQ(parallel.CutTurns(), sequential.CutTurns());
    EXPECT_EQ(parallel.CutContinuesCurve(), sequential.CutContinuesCurve());
    EXPECT_EQ(parallel.CutLength(), sequential.CutLength());
    EXPECT_EQ(parallel.NumberOfRegions(), sequential.NumberOfRegions());
    int differ = 0;
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      differ += parallel.FaceTurn(f) != sequential.FaceTurn(f) ||
                parallel.FaceRegion(f) != sequential.FaceRegion(f);
    }
    EXPECT_EQ(differ, 0);
    EXPECT_GT(OppositeShare(mesh, sequential, curves), 0.9);
  }
}

TEST(FlowRegions, BadInput)
{
  const SurfaceMesh mesh = Icosphere(1).Build();
  FlowRegions flow;
  std::string error;
  FlowRegions::Options options;
  options.Symmetry = 3;
  EXPECT_FALSE(flow.Compute(mesh, FaceField(mesh, kAlongX), {}, {}, {}, options, error));
  EXPECT_NE(error.find("symmetry must be 1, 2 or 4"), std::string::npos) << error;
  EXPECT_FALSE(flow.Compute(mesh, std::vector<Vec3>(3), {}, {}, {}, {}, error));
  EXPECT_NE(error.find("one per face"), std::string::npos) << error;
  EXPECT_FALSE(flow.Compute(mesh, FaceField(mesh, kAlongX), {}, {}, std::vector<signed char>(2), {}, error));
  EXPECT_NE(error.find("one per edge"), std::string::npos) << error;
}
