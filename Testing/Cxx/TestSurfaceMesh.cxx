// rap::SurfaceMesh: connectivity, validation, vertex frames, transport, indices.
#include "rapMath.h"
#include "rapSurfaceMesh.h"
#include "rapTestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>

using namespace rap;
using namespace rap::test;

namespace
{
constexpr double kPi = rap::Pi;

// Power representation of the tangent projection of a constant 3D vector.
std::vector<std::complex<double>> ProjectedConstant(
  const SurfaceMesh& mesh, const Vec3& w, int symmetry)
{
  std::vector<std::complex<double>> z(mesh.NumberOfVertices());
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    double angle = 0.0;
    if (mesh.DirectionAngle(v, w, angle))
    {
      z[v] = std::polar(1.0, symmetry * angle);
    }
  }
  return z;
}

int IndexSum(const SurfaceMesh& mesh, const std::vector<std::complex<double>>& z, int symmetry)
{
  int sum = 0;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    sum += mesh.FaceIndex(f, z, symmetry);
  }
  return sum;
}
}

TEST(SurfaceMesh, TopologyOfStandardShapes)
{
  EXPECT_EQ(Icosphere(2).Build().EulerCharacteristic(), 2);
  EXPECT_EQ(Torus(24, 12).Build().EulerCharacteristic(), 0);
  EXPECT_EQ(Disk(5).Build().EulerCharacteristic(), 1);
  EXPECT_EQ(PlaneGrid(4).Build().EulerCharacteristic(), 1);
  EXPECT_EQ(Cylinder(16, 4).Build().EulerCharacteristic(), 0);

  const SurfaceMesh grid = PlaneGrid(4).Build();
  EXPECT_EQ(grid.NumberOfBoundaryEdges(), 16);
  EXPECT_EQ(Icosphere(1).Build().NumberOfBoundaryEdges(), 0);
}

TEST(SurfaceMesh, FansAreCounterClockwiseAndComplete)
{
  const SurfaceMesh mesh = Icosphere(2).Build();
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    ASSERT_FALSE(mesh.IsBoundaryVertex(v));
    const int n = mesh.NumberOfSpokes(v);
    ASSERT_GE(n, 5);
    double angleSum = 0.0;
    for (int k = 0; k < n; ++k)
    {
      const Vec3 a = mesh.Point(mesh.Spoke(v, k)) - mesh.Point(v);
      const Vec3 b = mesh.Point(mesh.Spoke(v, (k + 1) % n)) - mesh.Point(v);
      // Counter-clockwise about the outward normal.
      EXPECT_GT(a.cross(b).dot(mesh.VertexNormal(v)), 0.0);
      angleSum += std::atan2(a.cross(b).norm(), a.dot(b));
    }
    EXPECT_NEAR(angleSum, mesh.AngleSum(v), 1e-12);
    EXPECT_NEAR(mesh.AngleScale(v) * mesh.AngleSum(v), 2.0 * kPi, 1e-12);
    // Outward normals on a sphere.
    EXPECT_GT(mesh.VertexNormal(v).dot(mesh.Point(v)), 0.99);
  }
}

TEST(SurfaceMesh, BoundaryFansSpanHalfTurn)
{
  const SurfaceMesh mesh = Disk(4).Build();
  int boundary = 0;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    if (!mesh.IsBoundaryVertex(v))
    {
      continue;
    }
    ++boundary;
    const int n = mesh.NumberOfSpokes(v);
    EXPECT_EQ(mesh.NumberOfFanFaces(v), n - 1);
    EXPECT_EQ(mesh.SpokeAngle(v, 0), 0.0);
    // The last spoke (the other boundary edge) sits at exactly pi.
    const int f = mesh.SpokeFace(v, n - 2);
    const Triangle& t = mesh.Face(f);
    const int corner = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    EXPECT_NEAR(mesh.SpokeAngle(v, n - 2) + mesh.AngleScale(v) * mesh.CornerAngle(f, corner), kPi,
      1e-12);
  }
  EXPECT_EQ(boundary, 24);
}

TEST(SurfaceMesh, CotanWeightsOfRightTriangles)
{
  // Two right isosceles triangles sharing the hypotenuse: cot(90) = 0 each side.
  SurfaceMesh mesh;
  std::string error;
  ASSERT_TRUE(mesh.Build({ Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0) },
    { { 0, 1, 2 }, { 0, 2, 3 } }, error))
    << error;
  const int h = mesh.FindHalfEdge(0, 2);
  ASSERT_GE(h, 0);
  EXPECT_NEAR(mesh.CotanWeight(mesh.EdgeOf(h)), 0.0, 1e-15);
  // A leg: opposite angle 45 degrees on one side only: (cot 45) / 2.
  EXPECT_NEAR(mesh.CotanWeight(mesh.EdgeOf(mesh.FindHalfEdge(0, 1))), 0.5, 1e-15);
  EXPECT_NEAR(mesh.VertexArea(0), 1.0 / 3.0, 1e-15);
}

TEST(SurfaceMesh, DirectionAngleRoundTrip)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (const MeshData& data : { Icosphere(2), Disk(4), Torus(20, 10) })
  {
    const SurfaceMesh mesh = data.Build();
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    {
      const Vec3 n = mesh.VertexNormal(v);
      Vec3 w(uni(rng), uni(rng), uni(rng));
      if (mesh.IsBoundaryVertex(v))
      {
        // Only directions in the fan (or opposite to one) have frame angles
        // there; others clamp to the fan's ends.
        const double t = 0.5 * (uni(rng) + 1.0);
        const Vec3 a = mesh.Point(mesh.Spoke(v, 0)) - mesh.Point(v);
        const Vec3 b = mesh.Point(mesh.Spoke(v, 1)) - mesh.Point(v);
        w = (uni(rng) > 0.0 ? 1.0 : -1.0) * ((1.0 - t) * a.normalized() + t * b.normalized());
      }
      w -= w.dot(n) * n;
      if (w.norm() < 1e-3)
      {
        continue;
      }
      double angle;
      ASSERT_TRUE(mesh.DirectionAngle(v, w, angle));
      const Vec3 back = mesh.DirectionVector(v, angle);
      EXPECT_GT(back.dot(w.normalized()), 1.0 - 1e-9) << "vertex " << v;
      // Spokes map to their own angles.
      double spokeAngle;
      ASSERT_TRUE(mesh.DirectionAngle(v, mesh.Point(mesh.Spoke(v, 1)) - mesh.Point(v), spokeAngle));
      EXPECT_NEAR(WrapAngle(spokeAngle - mesh.SpokeAngle(v, 1)), 0.0, 1e-9);
    }
  }
}

TEST(SurfaceMesh, TransportIsExactOnAPlane)
{
  // On a flat mesh a constant vector is parallel: phi_j = phi_i + rho_ij.
  const SurfaceMesh mesh = PlaneGrid(6).Build();
  const Vec3 w(0.6, 0.8, 0.0);
  for (int h = 0; h < 3 * mesh.NumberOfFaces(); ++h)
  {
    // Corners of the square are where its boundary turns: frames scale there.
    if (mesh.AngleScale(mesh.From(h)) != 1.0 || mesh.AngleScale(mesh.To(h)) != 1.0)
    {
      continue;
    }
    double ai, aj;
    ASSERT_TRUE(mesh.DirectionAngle(mesh.From(h), w, ai));
    ASSERT_TRUE(mesh.DirectionAngle(mesh.To(h), w, aj));
    EXPECT_NEAR(WrapAngle(aj - ai - mesh.TransportAngle(h)), 0.0, 1e-9);
  }
  const auto z = ProjectedConstant(mesh, w, 2);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    EXPECT_EQ(mesh.FaceIndex(f, z, 2), 0);
  }
}

TEST(SurfaceMesh, PoincareHopfForProjectedConstantFields)
{
  // The tangent projection of a constant vector has isolated singularities
  // where the normal is parallel to it; their indices sum to the Euler
  // characteristic for every symmetry order N (FaceIndex counts 1/N units).
  const Vec3 w = Vec3(1.0, 0.3, 0.2).normalized();
  const SurfaceMesh sphere = Icosphere(3).Build();
  const SurfaceMesh torus = Torus(48, 20).Build();
  for (int n : { 1, 2, 4 })
  {
    EXPECT_EQ(IndexSum(sphere, ProjectedConstant(sphere, w, n), n), 2 * n) << "N = " << n;
    EXPECT_EQ(IndexSum(torus, ProjectedConstant(torus, w, n), n), 0) << "N = " << n;
  }
  // A disk whose field is tangent to the boundary circle has index sum 1
  // (2 units of 1/2). The vortex centre is off the vertices, so that no
  // vertex is exactly singular.
  const SurfaceMesh disk = Disk(8).Build();
  std::vector<std::complex<double>> z(disk.NumberOfVertices());
  for (int v = 0; v < disk.NumberOfVertices(); ++v)
  {
    const Vec3 p = disk.Point(v) - Vec3(0.013, 0.007, 0.0);
    double a = 0.0;
    if (disk.DirectionAngle(v, Vec3(-p.y(), p.x(), 0.0), a))
    {
      z[v] = std::polar(1.0, 2.0 * a);
    }
  }
  EXPECT_EQ(IndexSum(disk, z, 2), 2);
}

TEST(SurfaceMesh, RejectsBadInput)
{
  SurfaceMesh mesh;
  std::string error;
  EXPECT_FALSE(mesh.Build({}, {}, error));
  EXPECT_NE(error.find("no triangles"), std::string::npos) << error;

  EXPECT_FALSE(mesh.Build({ Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, NAN, 0) }, { { 0, 1, 2 } }, error));
  EXPECT_NE(error.find("NaN"), std::string::npos) << error;

  EXPECT_FALSE(mesh.Build({ Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0) }, { { 0, 1, 7 } }, error));
  EXPECT_NE(error.find("does not exist"), std::string::npos) << error;

  // Three triangles on one edge.
  EXPECT_FALSE(mesh.Build(
    { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1) },
    { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } }, error));
  EXPECT_NE(error.find("non-manifold edge"), std::string::npos) << error;

  // Two triangles touching at one vertex only (a bow tie).
  EXPECT_FALSE(mesh.Build({ Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(-1, 0, 0),
                            Vec3(-1, -1, 0) },
    { { 0, 1, 2 }, { 0, 3, 4 } }, error));
  EXPECT_NE(error.find("non-manifold vertex"), std::string::npos) << error;

  // Only degenerate triangles.
  EXPECT_FALSE(mesh.Build({ Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0) }, { { 0, 1, 2 } }, error));
  EXPECT_NE(error.find("zero area"), std::string::npos) << error;
}

TEST(SurfaceMesh, RepairsWhatItCan)
{
  MeshData data = Icosphere(1);
  // One degenerate triangle is dropped, one flipped triangle is reoriented.
  data.Points.push_back(data.Points[0]);
  data.Triangles.push_back({ 0, 1, static_cast<int>(data.Points.size()) - 1 });
  std::swap(data.Triangles[3][1], data.Triangles[3][2]);
  SurfaceMesh mesh;
  std::string error;
  ASSERT_TRUE(mesh.Build(data.Points, data.Triangles, error)) << error;
  EXPECT_EQ(mesh.DroppedTriangles(), 1);
  EXPECT_EQ(mesh.FlippedTriangles(), 1);
  EXPECT_EQ(mesh.IsolatedVertices(), 1);
  EXPECT_EQ(mesh.EulerCharacteristic(), 2);
  EXPECT_EQ(mesh.NumberOfBoundaryEdges(), 0);
}

TEST(SurfaceMesh, TopologyBuildIsAPrefixOfTheFullBuild)
{
  // A Topology build has the same connectivity and face geometry as a Full
  // one, and CompleteGeometry() then gives exactly the Full build.
  for (const MeshData& data : { Torus(24, 12), Disk(5), Ellipsoid(2, 1.0, 0.7, 0.5) })
  {
    SurfaceMesh full, light;
    std::string error;
    ASSERT_TRUE(full.Build(data.Points, data.Triangles, error)) << error;
    ASSERT_TRUE(
      light.Build(data.Points, data.Triangles, error, SurfaceMesh::BuildLevel::Topology))
      << error;
    EXPECT_EQ(full.GetBuildLevel(), SurfaceMesh::BuildLevel::Full);
    EXPECT_EQ(light.GetBuildLevel(), SurfaceMesh::BuildLevel::Topology);
    ASSERT_EQ(light.NumberOfEdges(), full.NumberOfEdges());
    EXPECT_EQ(light.MeanEdgeLength(), full.MeanEdgeLength());
    for (int h = 0; h < 3 * full.NumberOfFaces(); ++h)
    {
      ASSERT_EQ(light.Twin(h), full.Twin(h));
      ASSERT_EQ(light.EdgeOf(h), full.EdgeOf(h));
    }
    for (int f = 0; f < full.NumberOfFaces(); ++f)
    {
      ASSERT_EQ(light.FaceNormal(f), full.FaceNormal(f));
      ASSERT_EQ(light.FaceArea(f), full.FaceArea(f));
    }
    for (int v = 0; v < full.NumberOfVertices(); ++v)
    {
      ASSERT_EQ(light.NumberOfSpokes(v), full.NumberOfSpokes(v));
      for (int k = 0; k < full.NumberOfSpokes(v); ++k)
      {
        ASSERT_EQ(light.Spoke(v, k), full.Spoke(v, k));
        ASSERT_EQ(light.SpokeFace(v, k), full.SpokeFace(v, k));
      }
    }
    light.CompleteGeometry();
    EXPECT_EQ(light.GetBuildLevel(), SurfaceMesh::BuildLevel::Full);
    for (int v = 0; v < full.NumberOfVertices(); ++v)
    {
      ASSERT_EQ(light.VertexNormal(v), full.VertexNormal(v));
      ASSERT_EQ(light.VertexArea(v), full.VertexArea(v));
      ASSERT_EQ(light.AngleSum(v), full.AngleSum(v));
      for (int k = 0; k < full.NumberOfSpokes(v); ++k)
      {
        ASSERT_EQ(light.SpokeAngle(v, k), full.SpokeAngle(v, k));
      }
      ASSERT_EQ(light.DirectionVector(v, 1.0), full.DirectionVector(v, 1.0));
    }
    for (int e = 0; e < full.NumberOfEdges(); ++e)
    {
      ASSERT_EQ(light.CotanWeight(e), full.CotanWeight(e));
    }
  }
}

TEST(SurfaceMesh, MovedPointsGiveTheGeometryOfAFreshBuild)
{
  // MovePoints keeps the connectivity and recomputes the build level's
  // geometry: the same numbers as a fresh build on the moved points.
  for (const SurfaceMesh::BuildLevel level :
    { SurfaceMesh::BuildLevel::Topology, SurfaceMesh::BuildLevel::Full })
  {
    const MeshData before = Torus(24, 12);
    MeshData after = before;
    AddNoise(after, 0.01, 3);
    SurfaceMesh moved, fresh;
    std::string error;
    ASSERT_TRUE(moved.Build(before.Points, before.Triangles, error, level)) << error;
    ASSERT_TRUE(fresh.Build(after.Points, after.Triangles, error, level)) << error;
    EXPECT_FALSE(moved.MovePoints(std::vector<Vec3>(before.Points.size() - 1)));
    EXPECT_EQ(moved.Point(0), before.Points[0]); // a wrong size changes nothing
    const double unmoved = moved.MeanEdgeLength();
    ASSERT_TRUE(moved.MovePoints(after.Points));
    EXPECT_EQ(moved.GetBuildLevel(), level);
    EXPECT_NE(moved.MeanEdgeLength(), unmoved);
    EXPECT_EQ(moved.MeanEdgeLength(), fresh.MeanEdgeLength());
    for (int f = 0; f < fresh.NumberOfFaces(); ++f)
    {
      ASSERT_EQ(moved.FaceNormal(f), fresh.FaceNormal(f));
      ASSERT_EQ(moved.FaceArea(f), fresh.FaceArea(f));
    }
    if (level == SurfaceMesh::BuildLevel::Full)
    {
      for (int v = 0; v < fresh.NumberOfVertices(); ++v)
      {
        ASSERT_EQ(moved.VertexNormal(v), fresh.VertexNormal(v));
        ASSERT_EQ(moved.VertexArea(v), fresh.VertexArea(v));
        ASSERT_EQ(moved.AngleSum(v), fresh.AngleSum(v));
      }
      for (int e = 0; e < fresh.NumberOfEdges(); ++e)
      {
        ASSERT_EQ(moved.CotanWeight(e), fresh.CotanWeight(e));
      }
    }
  }
}

TEST(SurfaceMesh, HugePageMemoryIsAlignedAndUsable)
{
  // Big blocks are 2 MiB-aligned (huge pages can back all of them), small
  // ones come from malloc; both are released with free().
  for (size_t bytes : { size_t(100), size_t(300) << 10, size_t(5) << 20 })
  {
    char* memory = static_cast<char*>(AllocateHuge(bytes));
    ASSERT_NE(memory, nullptr);
    if (bytes >= (size_t(256) << 10))
    {
      EXPECT_EQ(reinterpret_cast<uintptr_t>(memory) % (uintptr_t(2) << 20), 0u);
    }
    memory[0] = 1;
    memory[bytes - 1] = 2;
    EXPECT_EQ(memory[0] + memory[bytes - 1], 3);
    std::free(memory);
  }
  BigVector<Vec3> points(200000, Vec3(1.0, 2.0, 3.0));
  points.push_back(Vec3::Zero());
  EXPECT_EQ(points.size(), 200001u);
  EXPECT_EQ(points[123456], Vec3(1.0, 2.0, 3.0));
}
