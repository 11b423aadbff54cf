// rap::RepairTriangles: seams welded, duplicates dropped, non-manifold edges
// and points split into sheets, orientation made consistent, and the maps
// between input points and vertices; every result builds as a SurfaceMesh.
#include "rapMeshRepair.h"
#include "rapTestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <random>

using namespace rap;
using namespace rap::test;

namespace
{
// Repair and build; fails the test on any error.
SurfaceMesh RepairAndBuild(const MeshData& data, RepairedTriangles& repaired)
{
  std::string error;
  EXPECT_TRUE(RepairTriangles(data.Points, data.Triangles, repaired, error)) << error;
  SurfaceMesh mesh;
  EXPECT_TRUE(mesh.Build(repaired.Points, repaired.Triangles, error)) << error;
  EXPECT_EQ(mesh.FlippedTriangles(), 0); // the repair oriented everything
  EXPECT_EQ(mesh.DroppedTriangles(), 0);
  return mesh;
}

// The maps agree: every vertex stands for an input point at the same place,
// and every input point's vertex stands for it (or for its weld cluster).
void ExpectConsistentMaps(const MeshData& data, const RepairedTriangles& r)
{
  ASSERT_EQ(r.VertexOfPoint.size(), data.Points.size());
  ASSERT_EQ(r.PointOfVertex.size(), r.Points.size());
  for (size_t v = 0; v < r.Points.size(); ++v)
  {
    EXPECT_EQ(r.Points[v], data.Points[r.PointOfVertex[v]]) << v;
  }
  for (size_t p = 0; p < data.Points.size(); ++p)
  {
    const int v = r.VertexOfPoint[p];
    EXPECT_LE((r.Points[v] - data.Points[p]).norm(), 1e-9) << p;
  }
}
}

TEST(MeshRepair, CleanMeshesAreLeftAlone)
{
  const MeshData sphere = Icosphere(2);
  RepairedTriangles r;
  const SurfaceMesh mesh = RepairAndBuild(sphere, r);
  EXPECT_TRUE(r.Report.Empty()) << r.Report.Describe();
  EXPECT_EQ(r.Report.Describe(), "");
  EXPECT_EQ(r.Triangles, sphere.Triangles);
  EXPECT_EQ(mesh.EulerCharacteristic(), 2);
  for (size_t p = 0; p < sphere.Points.size(); ++p)
  {
    EXPECT_EQ(r.VertexOfPoint[p], static_cast<int>(p));
    EXPECT_EQ(r.PointOfVertex[p], static_cast<int>(p));
  }
}

TEST(MeshRepair, SeamsAreWeldedAndCollapsedFacesDropped)
{
  // A torus grid whose last row and column repeat the first ones as their
  // own points (how parametric sources store seams): open until welded.
  const int n = 12;
  MeshData torus = Torus(n, n);
  MeshData seams;
  auto id = [n](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j <= n; ++j)
    {
      seams.Points.push_back(torus.Points[(i % n) * n + j % n]);
    }
  }
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      seams.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      seams.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  seams.Triangles.push_back({ id(0, 0), id(n, 0), id(1, 1) }); // collapses when welded
  RepairedTriangles r;
  const SurfaceMesh mesh = RepairAndBuild(seams, r);
  EXPECT_EQ(r.Report.WeldedPoints, 2 * n + 1);
  EXPECT_EQ(r.Report.ZeroAreaFaces, 1);
  EXPECT_EQ(mesh.NumberOfBoundaryEdges(), 0);
  EXPECT_EQ(mesh.EulerCharacteristic(), 0);
  EXPECT_EQ(r.VertexOfPoint[id(n, n)], id(0, 0)); // the smallest id of the cluster
  EXPECT_EQ(r.VertexOfPoint[id(3, n)], id(3, 0));
  EXPECT_EQ(r.Origin.size(), seams.Triangles.size() - 1);
  ExpectConsistentMaps(seams, r);
  EXPECT_NE(r.Report.Describe().find("welded 25 seam points"), std::string::npos);
}

TEST(MeshRepair, DuplicateFacesAreDroppedInEitherOrientation)
{
  MeshData sphere = Icosphere(2);
  sphere.Triangles.push_back(sphere.Triangles[7]);
  Triangle reversed = sphere.Triangles[11];
  std::swap(reversed[0], reversed[1]);
  sphere.Triangles.push_back(reversed);
  RepairedTriangles r;
  const SurfaceMesh mesh = RepairAndBuild(sphere, r);
  EXPECT_EQ(r.Report.DuplicateFaces, 2);
  EXPECT_EQ(r.Report.NonManifoldEdges, 0);
  EXPECT_EQ(mesh.NumberOfFaces(), 320);
  EXPECT_EQ(mesh.EulerCharacteristic(), 2);
  // The first copies are kept.
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    EXPECT_LT(r.Origin[mesh.OriginalTriangle(f)], 320);
  }
}

TEST(MeshRepair, AFinIsSplitOffItsEdge)
{
  const MeshData data = SphereWithFin(2);
  RepairedTriangles r;
  const SurfaceMesh mesh = RepairAndBuild(data, r);
  EXPECT_EQ(r.Report.NonManifoldEdges, 1);
  EXPECT_EQ(r.Report.SplitPoints, 2); // the edge's two ends
  ASSERT_EQ(r.Points.size(), data.Points.size() + 2);
  std::vector<int> component;
  EXPECT_EQ(mesh.FaceComponents(component), 2);
  // The sphere stays closed and keeps its own faces glued; the fin is a
  // square with a boundary of four edges.
  EXPECT_EQ(mesh.NumberOfBoundaryEdges(), 4);
  const int sphereComponent = component[0];
  for (int f = 0; f < 320; ++f)
  {
    EXPECT_EQ(component[f], sphereComponent) << f;
  }
  EXPECT_EQ(mesh.EulerCharacteristic(), 2 + 1);
  ExpectConsistentMaps(data, r);
}

TEST(MeshRepair, ConesTouchingAtTheTipGetOneTipEach)
{
  const MeshData data = ConesTouchingAtTheTip(16);
  RepairedTriangles r;
  const SurfaceMesh mesh = RepairAndBuild(data, r);
  EXPECT_EQ(r.Report.SplitPoints, 1);
  EXPECT_EQ(r.Report.NonManifoldEdges, 0);
  ASSERT_EQ(r.Points.size(), data.Points.size() + 1);
  EXPECT_EQ(r.PointOfVertex.back(), 0);
  EXPECT_EQ(r.VertexOfPoint[0], 0);
  std::vector<int> component;
  EXPECT_EQ(mesh.FaceComponents(component), 2);
  EXPECT_EQ(mesh.NumberOfBoundaryEdges(), 0);
  EXPECT_EQ(mesh.EulerCharacteristic(), 4); // two spheres
  EXPECT_NE(r.Report.Describe().find("split 1 point into one vertex per sheet"), std::string::npos)
    << r.Report.Describe();
}

TEST(MeshRepair, AMoebiusBandIsCutWhereItCannotBeOriented)
{
  const MeshData data = MoebiusBand(24);
  std::string error;
  SurfaceMesh strict;
  ASSERT_FALSE(strict.Build(data.Points, data.Triangles, error));
  RepairedTriangles r;
  const SurfaceMesh mesh = RepairAndBuild(data, r);
  EXPECT_GE(r.Report.OrientationCuts, 1);
  EXPECT_GE(r.Report.SplitPoints, 1);
  // Cut across, the band is a disk: one component, Euler characteristic 1.
  std::vector<int> component;
  EXPECT_EQ(mesh.FaceComponents(component), 1);
  EXPECT_EQ(mesh.EulerCharacteristic(), 1);
  ExpectConsistentMaps(data, r);
}

TEST(MeshRepair, InconsistentOrientationIsFixedTheMajorityWay)
{
  MeshData sphere = Icosphere(2);
  for (int f : { 3, 50, 51, 200 })
  {
    std::swap(sphere.Triangles[f][1], sphere.Triangles[f][2]);
  }
  sphere.Triangles.push_back(sphere.Triangles[9]); // a duplicate forces the repair path
  RepairedTriangles r;
  RepairAndBuild(sphere, r);
  EXPECT_EQ(r.Report.ReorientedFaces, 4);
  const MeshData original = Icosphere(2);
  for (int f = 0; f < 320; ++f)
  {
    EXPECT_EQ(r.Triangles[f], original.Triangles[f]) << f;
  }
}

TEST(MeshRepair, InputNoRepairCanFixIsAnError)
{
  RepairedTriangles r;
  std::string error;
  MeshData nan = Icosphere(1);
  nan.Points[4].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(RepairTriangles(nan.Points, nan.Triangles, r, error));
  EXPECT_EQ(error, "point 4 has a NaN or infinite coordinate");
  MeshData index = Icosphere(1);
  index.Triangles[2][1] = 1000;
  EXPECT_FALSE(RepairTriangles(index.Points, index.Triangles, r, error));
  EXPECT_NE(error.find("refers to point 1000"), std::string::npos) << error;
  MeshData flat;
  flat.Points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0) };
  flat.Triangles = { { 0, 1, 2 }, { 0, 0, 1 } };
  EXPECT_FALSE(RepairTriangles(flat.Points, flat.Triangles, r, error));
  EXPECT_EQ(error, "every triangle of the mesh has zero area");
}

TEST(MeshRepair, TheCheapTestsFindSeamsAndPillows)
{
  const std::vector<Vec3> points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1e-12, 0, 0),
    Vec3(0, 1, 0) };
  EXPECT_TRUE(HasCoincidentPoints(points, { 0, 1, 2 }, 1e-9));
  EXPECT_FALSE(HasCoincidentPoints(points, { 0, 1, 3 }, 1e-9));
  EXPECT_FALSE(HasCoincidentPoints(points, { 0, 2 }, 1e-13));
  // A lone triangle and its reversed copy build as a flat pillow.
  SurfaceMesh pillow;
  std::string error;
  ASSERT_TRUE(pillow.Build(points, { { 0, 1, 3 }, { 0, 3, 1 } }, error)) << error;
  EXPECT_TRUE(HasPillowFaces(pillow));
  EXPECT_FALSE(HasPillowFaces(Icosphere(1).Build()));
}

// rap::WeldMap against brute force: clusters of points closer than the
// tolerance, chained among the candidates; with nearby points, every other
// point within the tolerance of a candidate joins the candidate's cluster
// (and nothing else). Points sit on cell borders of the grid too (integer
// multiples of the tolerance), where a ball-range bug would miss neighbours.
TEST(MeshRepair, WeldMapMatchesBruteForce)
{
  const double tolerance = 0.25;
  for (int layout = 0; layout < 6; ++layout)
  {
    std::mt19937 random(17 + layout);
    std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
    std::uniform_int_distribution<int> onGrid(-8, 8);
    std::vector<Vec3> points;
    for (int i = 0; i < 400; ++i)
    {
      if (i % 3 == 0)
      {
        // A cell border of the grid (cells are four tolerances), or a point
        // within the tolerance of one, in every axis.
        points.emplace_back(onGrid(random) * tolerance,
          onGrid(random) * tolerance,
          onGrid(random) * tolerance + (i % 2 ? 0.0 : 0.999 * tolerance));
      }
      else
      {
        points.emplace_back(coordinate(random), coordinate(random), coordinate(random) * 0.3);
      }
    }
    std::vector<int> candidates;
    std::vector<char> isCandidate(points.size(), 0);
    for (int i = 0; i < static_cast<int>(points.size()); ++i)
    {
      if (random() % 3 != 0)
      {
        candidates.push_back(i);
        isCandidate[i] = 1;
      }
    }
    auto close = [&](size_t a, size_t b) {
      return (points[a] - points[b]).squaredNorm() <= tolerance * tolerance;
    };
    for (bool nearby : { false, true })
    {
      // Brute force: union of every close candidate pair, then (nearby) of
      // every other point with the candidates close to it; the smallest id.
      std::vector<int> root(points.size());
      std::iota(root.begin(), root.end(), 0);
      std::function<int(int)> find = [&](int a) {
        return root[a] == a ? a : root[a] = find(root[a]);
      };
      auto join = [&](int a, int b) {
        a = find(a);
        b = find(b);
        root[std::max(a, b)] = std::min(a, b);
      };
      for (size_t a = 0; a < points.size(); ++a)
      {
        for (size_t b = 0; b < a; ++b)
        {
          if (close(a, b) && ((isCandidate[a] && isCandidate[b]) ||
                               (nearby && (isCandidate[a] != isCandidate[b]))))
          {
            join(static_cast<int>(a), static_cast<int>(b));
          }
        }
      }
      const std::vector<int> weld = WeldMap(points, candidates, tolerance, nearby);
      ASSERT_EQ(weld.size(), points.size());
      int joined = 0;
      for (size_t p = 0; p < points.size(); ++p)
      {
        EXPECT_EQ(weld[p], find(static_cast<int>(p))) << "layout " << layout << " point " << p;
        joined += weld[p] != static_cast<int>(p);
      }
      EXPECT_GT(joined, 20) << "layout " << layout; // the layouts do weld
    }
  }
}
