// The VTK-free cores of vtkRAPOrient: rap::Orientation (the tiles' sign
// choice, cuts), rap::StripeParameterization and rap::OrientedTiling
// (field-aligned tile coordinates), on meshes with known fields.
#include "rapMath.h"
#include "rapOrientedTiling.h"
#include "rapTestMeshes.h"
#include "rapTilingChecks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <thread>

using namespace rap;
using namespace rap::test;

namespace
{
constexpr double kPi = rap::Pi;

using Field = std::function<Vec3(const Vec3&)>;

// Unit tangent representatives of a field given as 3D vectors; with flip, a
// random half of them point the other way (a line field's arbitrary signs).
std::vector<Vec3> FieldDirections(const SurfaceMesh& mesh, const Field& field, bool flip)
{
  std::mt19937 random(7);
  std::vector<Vec3> directions(mesh.NumberOfVertices());
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    Vec3 d = field(mesh.Point(v));
    if (flip && (random() & 1))
    {
      d = -d;
    }
    const Vec3& n = mesh.VertexNormal(v);
    directions[v] = (d - d.dot(n) * n).normalized();
  }
  return directions;
}

// Major lines of diag(3, 1, -2) projected on each tangent plane: on a sphere,
// four +1/2 singularities whose flips are no coboundary.
std::vector<Vec3> TensorMajorLines(const SurfaceMesh& mesh)
{
  std::vector<Vec3> directions(mesh.NumberOfVertices());
  const Eigen::Matrix3d s = Eigen::Vector3d(3.0, 1.0, -2.0).asDiagonal();
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    Vec3 b1, b2;
    mesh.TangentBasis(v, b1, b2);
    const double t = 0.5 * std::atan2(2.0 * b1.dot(s * b2), b1.dot(s * b1) - b2.dot(s * b2));
    directions[v] = std::cos(t) * b1 + std::sin(t) * b2;
  }
  return directions;
}

// Circles around an axis slightly off Z, so that no vertex sits on a zero.
const Vec3 kAxis = Vec3(0.05, 0.03, 1.0).normalized();
const Field kLatitudes = [](const Vec3& p) { return kAxis.cross(p); };
const Field kMeridians = [](const Vec3& p) { return Vec3(kAxis - kAxis.dot(p) * p.normalized()); };

struct TilingRun
{
  SurfaceMesh Mesh;
  OrientedTiling Tiling;
  double Spacing = 0.0;
};

void Tile(TilingRun& run, const MeshData& data, const Field& field, int symmetry, double spacing,
  const std::vector<signed char>& curves = {})
{
  run.Mesh = data.Build();
  run.Spacing = spacing;
  OrientedTiling::Options options;
  options.Orient.Symmetry = symmetry;
  options.Stripes.Spacing = spacing;
  std::string error;
  ASSERT_TRUE(run.Tiling.Compute(run.Mesh, FieldDirections(run.Mesh, field, symmetry > 1), curves,
    options, error))
    << error;
}

// The bar for field-aligned tiles, and continuity across every edge
// between two non-singular faces that follow the same direction.
void ExpectGoodTiling(const TilingRun& run, int maxSingularPercent = 2)
{
  const TilingQuality q = MeasureTiling(run.Mesh, run.Tiling, run.Spacing);
  EXPECT_LE(Quantile(q.AngleErrors, 0.5), 5.0);
  EXPECT_LE(Quantile(q.AngleErrors, 0.95), 15.0);
  EXPECT_NEAR(Quantile(q.SizeRatios, 0.5), 1.0, 0.15);
  EXPECT_GT(q.CheckedEdges, run.Mesh.NumberOfEdges() * 9 / 10);
  EXPECT_EQ(q.DiscontinuousEdges, 0);
  EXPECT_LE(100 * q.SingularFaces, maxSingularPercent * run.Mesh.NumberOfFaces());
}
}

TEST(StripeTiling, SphereLatitudesAndMeridians)
{
  for (const Field& field : { kLatitudes, kMeridians })
  {
    TilingRun run;
    Tile(run, Icosphere(5), field, 2, 2.0 * std::sqrt(3.0) / 40.0);
    ExpectGoodTiling(run);
  }
}

TEST(StripeTiling, TorusBothWays)
{
  const Field tube = [](const Vec3& p) {
    const Vec3 ring = Vec3(p.x(), p.y(), 0.0).normalized();
    return Vec3(Vec3(-p.y(), p.x(), 0.0).normalized().cross(p - ring));
  };
  const Field around = [](const Vec3& p) { return Vec3(-p.y(), p.x(), 0.0); };
  for (const Field& field : { tube, around })
  {
    TilingRun run;
    Tile(run, Torus(160, 64), field, 2, 0.05);
    ExpectGoodTiling(run);
    EXPECT_TRUE(run.Tiling.GetOrientation().CutEdges().empty());
  }
}

TEST(StripeTiling, UniformFieldOnAPlaneIsExact)
{
  // u = x / h + const exactly for a constant field along x; v = y / h.
  TilingRun run;
  Tile(run, PlaneGrid(30), [](const Vec3&) { return Vec3(1.0, 0.0, 0.0); }, 1, 0.1);
  const TilingQuality q = MeasureTiling(run.Mesh, run.Tiling, run.Spacing);
  EXPECT_EQ(q.SingularFaces, 0);
  EXPECT_LT(Quantile(q.AngleErrors, 1.0), 1e-3);
  EXPECT_NEAR(Quantile(q.SizeRatios, 0.0), 1.0, 1e-3);
  EXPECT_NEAR(Quantile(q.SizeRatios, 1.0), 1.0, 1e-3);
}

TEST(Orientation, LineFieldSignsBecomeConsistent)
{
  // Random representative signs on a torus (no singularities): after
  // orientation every edge matches, so there are no cuts.
  const SurfaceMesh mesh = Torus(48, 24).Build();
  const Field around = [](const Vec3& p) { return Vec3(-p.y(), p.x(), 0.0); };
  Orientation orient;
  std::string error;
  ASSERT_TRUE(orient.Compute(mesh, FieldDirections(mesh, around, true), {}, error)) << error;
  EXPECT_EQ(orient.NumberOfComponents(), 1);
  EXPECT_EQ(orient.NumberOfBranchFaces(), 0);
  EXPECT_TRUE(orient.CutEdges().empty());
  for (int h = 0; h < 3 * mesh.NumberOfFaces(); ++h)
  {
    ASSERT_EQ(orient.OrientedMatching(h), 0) << h;
    ASSERT_GT(orient.OrientedDirection(mesh, mesh.From(h)).dot(orient.OrientedDirection(mesh, mesh.To(h))), 0.5);
  }
}

TEST(Orientation, CutsPairHalfIndexSingularities)
{
  // Major lines of diag(3, 1, -2) projected on the sphere: four +1/2 faces.
  const SurfaceMesh mesh = Icosphere(4).Build();
  const std::vector<Vec3> directions = TensorMajorLines(mesh);
  Orientation orient;
  std::string error;
  ASSERT_TRUE(orient.Compute(mesh, directions, {}, error)) << error;
  ASSERT_EQ(orient.NumberOfBranchFaces(), 4);
  // The jumps form a T-join of the branch faces: every branch face has an odd
  // number of cut edges, every other face an even number.
  std::vector<int> cutCount(mesh.NumberOfFaces(), 0);
  for (int e : orient.CutEdges())
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    ++cutCount[SurfaceMesh::FaceOf(h)];
    ++cutCount[SurfaceMesh::FaceOf(mesh.Twin(h))];
  }
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    EXPECT_EQ(cutCount[f] % 2, orient.IsBranchFace(f) ? 1 : 0) << f;
  }
  // Everywhere but the cuts, the oriented field is continuous.
  std::vector<char> cut(mesh.NumberOfEdges(), 0);
  for (int e : orient.CutEdges())
  {
    cut[e] = 1;
  }
  for (int h = 0; h < 3 * mesh.NumberOfFaces(); ++h)
  {
    if (!cut[mesh.EdgeOf(h)])
    {
      ASSERT_EQ(orient.OrientedMatching(h), 0) << h;
    }
  }
}

TEST(Orientation, BadInput)
{
  const SurfaceMesh mesh = Icosphere(1).Build();
  Orientation orient;
  std::string error;
  Orientation::Options options;
  options.Symmetry = 3;
  EXPECT_FALSE(orient.Compute(mesh, std::vector<Vec3>(mesh.NumberOfVertices()), options, error));
  EXPECT_NE(error.find("symmetry must be 1, 2 or 4"), std::string::npos) << error;
  EXPECT_FALSE(orient.Compute(mesh, std::vector<Vec3>(3), {}, error));
  EXPECT_NE(error.find("one direction per vertex"), std::string::npos) << error;
}

namespace
{
// Per edge where the u sheet continues as itself, the phase advance
// arg(psi_j conj(psi_i)) (free of the global phase the eigenvector leaves open).
std::vector<double> PhaseAdvances(const SurfaceMesh& mesh, const OrientedTiling& tiling)
{
  std::vector<double> advances;
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    if (tiling.GetOrientation().OrientedMatching(h) != 0)
    {
      continue;
    }
    const StripeParameterization& s = tiling.GetStripes();
    for (int q : { 0, 1 })
    {
      advances.push_back(std::arg(s.Phase(mesh.To(h), q) * std::conj(s.Phase(mesh.From(h), q))));
    }
  }
  return advances;
}

// The multilevel stripe solver (forced, the meshes being small enough for the
// direct one by default) against the direct one. With its solves converged
// it must compute the same iterates (the complex, or double-cover, system is
// the real one rewritten): the same phase advances along the edges. With its
// default loose solves the tiling must be as good.
void ExpectMultilevelAgreesWithDirect(const MeshData& data, const std::vector<Vec3>& directions,
  int symmetry, double spacing, bool doubled)
{
  using Solver = StripeParameterization::Options::Solver;
  TilingRun runs[3]; // direct, multilevel converged, multilevel default
  for (int k = 0; k < 3; ++k)
  {
    runs[k].Mesh = data.Build();
    runs[k].Spacing = spacing;
    OrientedTiling::Options options;
    options.Orient.Symmetry = symmetry;
    options.Stripes.Spacing = spacing;
    options.Stripes.Method = k == 0 ? Solver::Direct : Solver::Multilevel;
    if (k == 1)
    {
      options.Stripes.Tolerance = 1e-10;
      options.Stripes.SolverIterations = 500;
    }
    std::string error;
    ASSERT_TRUE(runs[k].Tiling.Compute(runs[k].Mesh, directions, {}, options, error)) << error;
  }
  EXPECT_EQ(runs[0].Tiling.GetStripes().NumberOfMultilevelProblems(), 0);
  for (int k : { 1, 2 })
  {
    const StripeParameterization& stripes = runs[k].Tiling.GetStripes();
    EXPECT_EQ(stripes.NumberOfMultilevelProblems(), stripes.NumberOfProblems());
    EXPECT_GT(stripes.NumberOfSolverIterations(), 0);
    EXPECT_EQ(stripes.NumberOfDoubledProblems() > 0, doubled);
  }
  const std::vector<double> direct = PhaseAdvances(runs[0].Mesh, runs[0].Tiling);
  const std::vector<double> multilevel = PhaseAdvances(runs[1].Mesh, runs[1].Tiling);
  ASSERT_EQ(direct.size(), multilevel.size());
  ASSERT_FALSE(direct.empty());
  std::vector<double> differences;
  for (size_t k = 0; k < direct.size(); ++k)
  {
    differences.push_back(
      std::abs(std::remainder(multilevel[k] - direct[k], 2.0 * kPi)) * 180.0 / kPi);
  }
  EXPECT_LE(Quantile(differences, 0.5), 1e-3);
  EXPECT_LE(Quantile(differences, 1.0), 0.1);
  const TilingQuality q[2] = { MeasureTiling(runs[0].Mesh, runs[0].Tiling, spacing),
    MeasureTiling(runs[2].Mesh, runs[2].Tiling, spacing) };
  EXPECT_LE(Quantile(q[1].AngleErrors, 0.5), Quantile(q[0].AngleErrors, 0.5) + 0.5);
  EXPECT_LE(Quantile(q[1].AngleErrors, 0.95), Quantile(q[0].AngleErrors, 0.95) + 1.0);
  EXPECT_NEAR(Quantile(q[1].SizeRatios, 0.5), Quantile(q[0].SizeRatios, 0.5), 0.02);
  EXPECT_EQ(q[1].DiscontinuousEdges, 0);
  EXPECT_LE(q[1].SingularFaces, q[0].SingularFaces + q[0].SingularFaces / 10 + 2);
}
}

TEST(StripeTiling, MultilevelAgreesWithDirect)
{
  // Orientable without branch faces (a torus along the tube, random signs):
  // one complex Hermitian system per sheet.
  {
    const Field tube = [](const Vec3& p) {
      const Vec3 ring = Vec3(p.x(), p.y(), 0.0).normalized();
      return Vec3(Vec3(-p.y(), p.x(), 0.0).normalized().cross(p - ring));
    };
    const MeshData data = Torus(100, 40);
    const SurfaceMesh mesh = data.Build();
    ExpectMultilevelAgreesWithDirect(data, FieldDirections(mesh, tube, true), 2, 0.08, false);
  }
  // Latitudes on a sphere: each pole's +1 splits into two +1/2 branch faces
  // joined by a cut, so this one is doubled too.
  {
    const MeshData data = Icosphere(4);
    const SurfaceMesh mesh = data.Build();
    ExpectMultilevelAgreesWithDirect(
      data, FieldDirections(mesh, kLatitudes, true), 2, 2.0 * std::sqrt(3.0) / 30.0, true);
  }
  // Four +1/2 singularities joined by cuts across which the field flips: the
  // flips are no coboundary, the double cover is solved.
  {
    const MeshData data = Icosphere(4);
    const SurfaceMesh mesh = data.Build();
    ExpectMultilevelAgreesWithDirect(
      data, TensorMajorLines(mesh), 2, 2.0 * std::sqrt(3.0) / 30.0, true);
  }
}

TEST(StripeTiling, SameResultForAnySplitOfTheFaceLoops)
{
  // vtkRAPOrient runs the per-face loops on vtkSMPTools: any split of the
  // range, in any order, must give what the sequential loop gives.
  const MeshData data = Icosphere(3);
  const ParallelFor reversedChunks = [](int count, const std::function<void(int, int)>& body) {
    for (int end = count; end > 0; end -= 7)
    {
      body(std::max(0, end - 7), end);
    }
  };
  TilingRun runs[2];
  for (int k = 0; k < 2; ++k)
  {
    runs[k].Mesh = data.Build();
    OrientedTiling::Options options;
    options.Orient.Symmetry = 2;
    options.Stripes.Spacing = 0.2;
    std::string error;
    ASSERT_TRUE(runs[k].Tiling.Compute(runs[k].Mesh,
      FieldDirections(runs[k].Mesh, kLatitudes, true), {}, options, error,
      k == 0 ? ParallelFor(SequentialFor) : reversedChunks))
      << error;
  }
  EXPECT_GT(runs[0].Tiling.NumberOfSingularFaces(), 0); // the poles
  for (int f = 0; f < runs[0].Mesh.NumberOfFaces(); ++f)
  {
    EXPECT_EQ(runs[0].Tiling.ReferenceCorner(f), runs[1].Tiling.ReferenceCorner(f));
    EXPECT_EQ(runs[0].Tiling.IsSingular(f), runs[1].Tiling.IsSingular(f));
    EXPECT_EQ(runs[0].Tiling.FaceIndex(f), runs[1].Tiling.FaceIndex(f));
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(runs[0].Tiling.FaceCoordinates(f)[c], runs[1].Tiling.FaceCoordinates(f)[c]);
    }
  }
}

TEST(StripeTiling, SameStripesForAnyScheduleOfTheSolves)
{
  // The stripes' independent eigen-problems (the u and v sheets of each
  // connected part) run through the ParallelFor too: solved one by one in
  // reverse order, or all at once on their own threads, they must give the
  // sequential result bit for bit. Two parts, a torus (the tube direction,
  // random signs) and a sphere (latitudes: +1/2 branch faces and cuts, the
  // double cover), so at least four problems, each solver in turn.
  MeshData data = Torus(60, 24);
  const MeshData sphere = Icosphere(3);
  const int offset = static_cast<int>(data.Points.size());
  const Vec3 shift(4.0, 0.0, 0.0);
  for (const Vec3& p : sphere.Points)
  {
    data.Points.push_back(p + shift);
  }
  for (const Triangle& t : sphere.Triangles)
  {
    data.Triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  }
  const Field field = [&shift](const Vec3& p) {
    if (p.x() > 2.5)
    {
      return kLatitudes(p - shift);
    }
    const Vec3 ring = Vec3(p.x(), p.y(), 0.0).normalized();
    return Vec3(Vec3(-p.y(), p.x(), 0.0).normalized().cross(p - ring));
  };
  const ParallelFor oneByOneReversed = [](int count, const std::function<void(int, int)>& body) {
    for (int k = count - 1; k >= 0; --k)
    {
      body(k, k + 1);
    }
  };
  const ParallelFor allAtOnce = [](int count, const std::function<void(int, int)>& body) {
    std::vector<std::thread> threads;
    for (int k = 0; k < count; ++k)
    {
      threads.emplace_back([&body, k] { body(k, k + 1); });
    }
    for (std::thread& t : threads)
    {
      t.join();
    }
  };
  using Solver = StripeParameterization::Options::Solver;
  for (Solver method : { Solver::Automatic, Solver::Multilevel })
  {
    const SurfaceMesh mesh = data.Build();
    const std::vector<Vec3> directions = FieldDirections(mesh, field, true);
    OrientedTiling::Options options;
    options.Orient.Symmetry = 2;
    options.Stripes.Spacing = 0.15;
    options.Stripes.Method = method;
    // The fourth run: all at once offered, but a memory budget of 0 makes
    // the solves go one after the other.
    OrientedTiling tilings[4];
    const ParallelFor schedules[4] = { SequentialFor, oneByOneReversed, allAtOnce, allAtOnce };
    for (int k = 0; k < 4; ++k)
    {
      OrientedTiling::Options run = options;
      run.Stripes.ParallelMemoryBudget = k == 3 ? 0.0 : options.Stripes.ParallelMemoryBudget;
      std::string error;
      if (k == 2)
      {
        // Released after a Compute with another spacing, a tiling is empty
        // and the next Compute sees nothing of that run (vtkRAPOrient
        // releases its tiling after every update).
        OrientedTiling::Options other = run;
        other.Stripes.Spacing = 0.3;
        ASSERT_TRUE(tilings[k].Compute(mesh, directions, {}, other, error, schedules[k])) << error;
        ASSERT_GT(tilings[k].GetStripes().NumberOfProblems(), 0);
        tilings[k].Release();
        EXPECT_EQ(tilings[k].GetStripes().NumberOfProblems(), 0);
        EXPECT_EQ(tilings[k].NumberOfSingularFaces(), 0);
      }
      ASSERT_TRUE(tilings[k].Compute(mesh, directions, {}, run, error, schedules[k])) << error;
      EXPECT_EQ(tilings[k].GetStripes().SolvedOneAfterAnother(),
        k == 3 && tilings[k].GetStripes().NumberOfMultilevelProblems() > 0)
        << "schedule " << k;
    }
    const StripeParameterization& reference = tilings[0].GetStripes();
    EXPECT_GE(reference.NumberOfProblems(), 4);
    EXPECT_GE(reference.NumberOfDoubledProblems(), method == Solver::Multilevel ? 1 : 0);
    for (int k = 1; k < 4; ++k)
    {
      const StripeParameterization& stripes = tilings[k].GetStripes();
      EXPECT_EQ(stripes.NumberOfProblems(), reference.NumberOfProblems());
      EXPECT_EQ(stripes.NumberOfSolverIterations(), reference.NumberOfSolverIterations());
      int differences = 0;
      for (int v = 0; v < mesh.NumberOfVertices(); ++v)
      {
        for (int q = 0; q < 2; ++q)
        {
          differences += stripes.Phase(v, q) != reference.Phase(v, q);
        }
      }
      for (int f = 0; f < mesh.NumberOfFaces(); ++f)
      {
        differences += tilings[k].IsSingular(f) != tilings[0].IsSingular(f);
        for (int c = 0; c < 3; ++c)
        {
          differences += tilings[k].FaceCoordinates(f)[c] != tilings[0].FaceCoordinates(f)[c];
        }
      }
      EXPECT_EQ(differences, 0) << "schedule " << k;
    }
  }
}
