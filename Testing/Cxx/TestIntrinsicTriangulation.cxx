// rap::IntrinsicTriangulation and what it buys rap::FieldConnection and
// rap::FieldPropagation: sliver-ridden meshes (179.6-degree needles) become
// Delaunay without moving the surface, the connection Laplacian is positive
// definite where the mesh's own is not, and the field on the needles matches
// the field on a well-shaped mesh of the same surface.
#include "rapMath.h"
#include "rapFieldConnection.h"
#include "rapFieldPropagation.h"
#include "rapIntrinsicTriangulation.h"
#include "rapTestMeshes.h"

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <functional>
#include <tuple>

using namespace rap;
using namespace rap::test;

namespace
{
constexpr double kPi = rap::Pi;
constexpr double kDegree = kPi / 180.0;
using Complex = std::complex<double>;

int NegativeWeights(const SurfaceMesh& mesh)
{
  int count = 0;
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    count += mesh.CotanWeight(e) < 0.0 ? 1 : 0;
  }
  return count;
}

double LargestAngle(const SurfaceMesh& mesh)
{
  double largest = 0.0;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      largest = std::max(largest, mesh.CornerAngle(f, k));
    }
  }
  return largest;
}

double PositiveAngle(double a, double period)
{
  a = std::fmod(a, period);
  return a < 0.0 ? a + period : a;
}

// Smallest pivot of the LDLT factorisation of the line-field (N = 2)
// connection Laplacian with vertex 0 fixed, from per-vertex (neighbour,
// weight, transport) lists: negative when the matrix is indefinite.
using SpokeList = std::function<void(int, std::vector<std::tuple<int, double, double>>&)>;
double SmallestPivot(int nv, const SpokeList& spokes)
{
  std::vector<Eigen::Triplet<Complex>> entries;
  std::vector<std::tuple<int, double, double>> list;
  for (int v = 1; v < nv; ++v)
  {
    spokes(v, list);
    double diagonal = 0.0;
    for (const auto& s : list)
    {
      diagonal += std::get<1>(s);
      if (std::get<0>(s) > 0)
      {
        entries.emplace_back(
          v - 1, std::get<0>(s) - 1, -std::get<1>(s) * std::polar(1.0, -2.0 * std::get<2>(s)));
      }
    }
    entries.emplace_back(v - 1, v - 1, diagonal);
  }
  Eigen::SparseMatrix<Complex> a(nv - 1, nv - 1);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<Complex>, Eigen::Lower> ldlt(a);
  EXPECT_EQ(ldlt.info(), Eigen::Success);
  return ldlt.vectorD().real().minCoeff();
}

// The line field propagated from curve samples given as (vertex, tangent).
std::vector<Vec3> LineField(const SurfaceMesh& mesh,
  const std::vector<std::pair<int, Vec3>>& samples, FieldPropagation::Solver method,
  int* flips = nullptr)
{
  FieldPropagation propagation(mesh);
  propagation.GetOptions().Method = method;
  propagation.GetOptions().Tolerance = 1e-10;
  for (const auto& s : samples)
  {
    propagation.AddCurveSample(s.first, s.second);
  }
  std::string error;
  EXPECT_TRUE(propagation.Solve(error)) << error;
  if (flips)
  {
    *flips = propagation.GetStatistics().IntrinsicFlips;
  }
  std::vector<Vec3> directions(mesh.NumberOfVertices());
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    directions[v] = propagation.Direction(v);
  }
  return directions;
}

// Median and 90th percentile of the angle between two line fields over the
// first n vertices (the ones both meshes share), in degrees.
std::pair<double, double> Disagreement(
  const std::vector<Vec3>& a, const std::vector<Vec3>& b, int n)
{
  std::vector<double> angles;
  for (int v = 0; v < n; ++v)
  {
    angles.push_back(std::acos(std::min(1.0, std::abs(a[v].dot(b[v])))) / kDegree);
  }
  std::sort(angles.begin(), angles.end());
  return { angles[angles.size() / 2], angles[angles.size() * 9 / 10] };
}
}

TEST(IntrinsicTriangulation, DelaunayMeshesAreTheirOwnTriangulation)
{
  for (const MeshData& data : { Icosphere(3), PlaneGrid(10), Torus(40, 20) })
  {
    const SurfaceMesh mesh = data.Build();
    const IntrinsicTriangulation idt(mesh);
    EXPECT_EQ(idt.NumberOfFlips(), 0);
    EXPECT_EQ(idt.NumberOfNonDelaunayEdges(), 0);
    EXPECT_EQ(FieldConnection(mesh).NumberOfIntrinsicFlips(), 0);
  }
}

TEST(IntrinsicTriangulation, SliversBecomeDelaunayOnTheSameSurface)
{
  const SurfaceMesh mesh = Slivers(Icosphere(3)).Build();
  // The input is as bad as a scanned mesh: needles of 179.6 degrees and many
  // negative cotangent weights.
  EXPECT_GT(LargestAngle(mesh), 179.5 * kDegree);
  EXPECT_GT(NegativeWeights(mesh), 500);
  const IntrinsicTriangulation idt(mesh);
  ASSERT_GT(idt.NumberOfFlips(), 500);
  EXPECT_EQ(idt.NumberOfNonDelaunayEdges(), 0);
  ASSERT_EQ(idt.NumberOfFaces(), mesh.NumberOfFaces());

  std::vector<double> angleSum(mesh.NumberOfVertices(), 0.0);
  double area = 0.0, meshArea = 0.0;
  for (int f = 0; f < idt.NumberOfFaces(); ++f)
  {
    meshArea += mesh.FaceArea(f);
    const Triangle& t = idt.Face(f);
    EXPECT_TRUE(t[0] != t[1] && t[1] != t[2] && t[2] != t[0]) << f;
    double sum = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const int h = 3 * f + k;
      sum += idt.CornerAngle(h);
      angleSum[t[k]] += idt.CornerAngle(h);
      EXPECT_GT(idt.CornerAngle(h), 0.0);
      // Half-edges meet their twins: same length, opposite ends.
      ASSERT_GE(idt.Twin(h), 0); // a closed surface
      EXPECT_EQ(idt.Twin(idt.Twin(h)), h);
      EXPECT_EQ(idt.From(idt.Twin(h)), idt.To(h));
      EXPECT_EQ(idt.Length(idt.Twin(h)), idt.Length(h));
      // Signposts: around corner k the direction of the previous edge
      // (reversed) follows this one by the corner angle.
      const int v = t[k];
      const int back = idt.Twin(3 * f + (k + 2) % 3);
      const double step =
        PositiveAngle(idt.Signpost(back) - idt.Signpost(h) - idt.CornerAngle(h), mesh.AngleSum(v));
      EXPECT_LT(std::min(step, mesh.AngleSum(v) - step), 1e-9) << f << " " << k;
    }
    EXPECT_NEAR(sum, kPi, 1e-9) << f;
    const double l0 = idt.Length(3 * f), l1 = idt.Length(3 * f + 1);
    area += 0.5 * l0 * l1 * std::sin(idt.CornerAngle(3 * f + 1));
  }
  // The same surface: the same area, the same cone angle at every vertex.
  EXPECT_NEAR(area, meshArea, 1e-9 * meshArea);
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    EXPECT_NEAR(angleSum[v], mesh.AngleSum(v), 1e-9) << v;
  }
}

TEST(IntrinsicTriangulation, FlatSliversFlipToStraightSegments)
{
  // On a plane an intrinsic edge is the straight segment between its ends:
  // its length and its direction at each end are those of the plane. Needles
  // along the boundary get a vertex at the foot of their altitude, on the
  // boundary.
  const SurfaceMesh mesh = Slivers(PlaneGrid(8), 0.002).Build();
  const IntrinsicTriangulation idt(mesh);
  ASSERT_GT(idt.NumberOfFlips(), 20);
  ASSERT_GT(idt.NumberOfInsertedVertices(), 10);
  EXPECT_EQ(idt.NumberOfNonDelaunayEdges(), 0);
  const int nv = mesh.NumberOfVertices();
  for (int v = nv; v < idt.NumberOfVertices(); ++v)
  {
    const Vec3 p = idt.InsertedPoint(v);
    EXPECT_NEAR(p.z(), 0.0, 1e-15);
    const double border = std::min({ p.x(), p.y(), 1.0 - p.x(), 1.0 - p.y() });
    EXPECT_NEAR(border, 0.0, 1e-12) << v;
    EXPECT_TRUE(idt.IsBoundaryVertex(v));
    EXPECT_NEAR(idt.AngleSum(v), kPi, 1e-15);
  }
  // The first spoke's direction at each vertex (angle 0 of its signposts).
  std::vector<Vec3> reference(idt.NumberOfVertices());
  for (int v = 0; v < nv; ++v)
  {
    reference[v] = mesh.Point(mesh.Spoke(v, 0)) - mesh.Point(v);
  }
  for (int h = 0; h < 3 * idt.NumberOfFaces(); ++h)
  {
    if (idt.From(h) >= nv && idt.Twin(h) < 0) // an inserted vertex's outgoing boundary edge
    {
      reference[idt.From(h)] = idt.InsertedPoint(idt.To(h)) - idt.InsertedPoint(idt.From(h));
    }
  }
  for (int e = 0; e < idt.NumberOfEdges(); ++e)
  {
    const IntrinsicTriangulation::Edge edge = idt.GetEdge(e);
    const Vec3 d = idt.InsertedPoint(edge.B) - idt.InsertedPoint(edge.A);
    EXPECT_GE(edge.Weight, -1e-9) << e; // boundary edges included, after the splits
    for (int end = 0; end < 2; ++end)
    {
      const int v = end == 0 ? edge.A : edge.B;
      const Vec3 towards = end == 0 ? d : Vec3(-d);
      const Vec3& r = reference[v];
      const double planar = PositiveAngle(
        std::atan2(r.x() * towards.y() - r.y() * towards.x(), r.dot(towards)), 2.0 * kPi);
      const double angle = end == 0 ? edge.AngleA : edge.AngleB;
      const double gap = std::abs(PositiveAngle(angle - planar + kPi, 2.0 * kPi) - kPi);
      EXPECT_LT(gap, 1e-9) << e << " " << end;
    }
  }
  for (int f = 0; f < idt.NumberOfFaces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int h = 3 * f + k;
      const Vec3 d = idt.InsertedPoint(idt.To(h)) - idt.InsertedPoint(idt.From(h));
      EXPECT_NEAR(idt.Length(h), d.norm(), 1e-12);
    }
  }
}

TEST(IntrinsicTriangulation, TheConnectionLaplacianStaysPositiveDefinite)
{
  // Needles next to spikes, as in a noisy scan: the needles' negative
  // weights meet the holonomy of wavy fans.
  const SurfaceMesh mesh = Slivers(Icosphere(3), 0.002, 1, 0.5).Build();
  EXPECT_GT(NegativeWeights(mesh), 500);
  const FieldConnection frames(mesh);
  EXPECT_GT(frames.NumberOfIntrinsicFlips(), 500);
  for (int s = 0; s < frames.SpokeBegin(mesh.NumberOfVertices()); ++s)
  {
    EXPECT_GE(frames.Weight(s), 0.0);
  }
  const double intrinsic = SmallestPivot(mesh.NumberOfVertices(), [&](int v, auto& list) {
    list.clear();
    for (int s = frames.SpokeBegin(v); s < frames.SpokeBegin(v + 1); ++s)
    {
      list.emplace_back(frames.Neighbour(s), frames.Weight(s), frames.Transport(s));
    }
  });
  EXPECT_GT(intrinsic, 0.0);
  // The mesh's own cotangent weights make it indefinite: what both solvers
  // refused before.
  const double own = SmallestPivot(mesh.NumberOfVertices(), [&](int v, auto& list) {
    list.clear();
    for (int k = 0; k < mesh.NumberOfSpokes(v); ++k)
    {
      const int h = mesh.FindHalfEdge(v, mesh.Spoke(v, k));
      list.emplace_back(mesh.Spoke(v, k), mesh.CotanWeight(mesh.EdgeOf(h)), mesh.TransportAngle(h));
    }
  });
  EXPECT_LT(own, 0.0);
  // Both solvers now solve it, to the same field.
  std::vector<std::pair<int, Vec3>> samples;
  for (int v = 0; v < 642; ++v) // the icosphere's own vertices
  {
    const Vec3& p = mesh.Point(v);
    if (std::abs(p.z()) < 0.1)
    {
      samples.emplace_back(v, Vec3(-p.y(), p.x(), 0.0));
    }
  }
  const std::vector<Vec3> direct = LineField(mesh, samples, FieldPropagation::Solver::Direct);
  const std::vector<Vec3> multilevel =
    LineField(mesh, samples, FieldPropagation::Solver::Multilevel);
  EXPECT_LT(Disagreement(direct, multilevel, mesh.NumberOfVertices()).second, 0.01);
}

TEST(IntrinsicTriangulation, SliverFieldMatchesTheWellShapedOneOnASphere)
{
  // Latitude constraints on a band around the equator, at vertices that both
  // meshes share; the needles cut every triangle.
  const MeshData good = Icosphere(3);
  const SurfaceMesh smooth = good.Build();
  const SurfaceMesh needles = Slivers(good).Build();
  std::vector<std::pair<int, Vec3>> samples;
  for (int v = 0; v < smooth.NumberOfVertices(); ++v)
  {
    const Vec3& p = smooth.Point(v);
    if (std::abs(p.z()) < 0.1 && std::abs(p.x() + p.y()) > 0.2)
    {
      samples.emplace_back(v, Vec3(-p.y(), p.x(), 0.0));
    }
  }
  ASSERT_GT(samples.size(), 20u);
  const auto direct = FieldPropagation::Solver::Direct;
  const std::vector<Vec3> reference = LineField(smooth, samples, direct);
  int flips = 0;
  const std::vector<Vec3> sliver = LineField(needles, samples, direct, &flips);
  EXPECT_GT(flips, 500);
  const auto gap = Disagreement(reference, sliver, smooth.NumberOfVertices());
  EXPECT_LT(gap.first, 2.0);
  EXPECT_LT(gap.second, 5.0);
  // The multilevel solver solves the same system.
  const std::vector<Vec3> multilevel =
    LineField(needles, samples, FieldPropagation::Solver::Multilevel);
  EXPECT_LT(Disagreement(sliver, multilevel, needles.NumberOfVertices()).second, 0.01);
}

TEST(IntrinsicTriangulation, SliverFieldMatchesTheWellShapedOneOnBumps)
{
  // An open bumpy surface with needles in every other triangle; the
  // constraint is the surface curve x = 0.5 (its tangent, along y).
  const MeshData good = BumpyGrid(24, 0.15);
  const SurfaceMesh smooth = good.Build();
  const SurfaceMesh needles = Slivers(good, 0.002, 2).Build();
  EXPECT_GT(NegativeWeights(needles), 100);
  std::vector<std::pair<int, Vec3>> samples;
  for (int v = 0; v < smooth.NumberOfVertices(); ++v)
  {
    const Vec3& p = smooth.Point(v);
    if (std::abs(p.x() - 0.5) < 1e-9)
    {
      const double dzdy =
        0.15 * 2.0 * kPi * std::sin(2.0 * kPi * p.x()) * std::cos(2.0 * kPi * p.y());
      samples.emplace_back(v, Vec3(0.0, 1.0, dzdy));
    }
  }
  ASSERT_EQ(samples.size(), 25u);
  const auto direct = FieldPropagation::Solver::Direct;
  const std::vector<Vec3> reference = LineField(smooth, samples, direct);
  const std::vector<Vec3> sliver = LineField(needles, samples, direct);
  const auto gap = Disagreement(reference, sliver, smooth.NumberOfVertices());
  EXPECT_LT(gap.first, 2.0);
  EXPECT_LT(gap.second, 5.0);
}
