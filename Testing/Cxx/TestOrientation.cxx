// The VTK-free cores of vtkRAPOrient: rap::Orientation (sign choice, regions,
// cuts), rap::StripeParameterization and rap::OrientedTiling (field-aligned
// tile coordinates), on meshes with known fields.
#include "rapOrientedTiling.h"
#include "rapTestMeshes.h"
#include "rapTilingChecks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

using namespace rap;
using namespace rap::test;

namespace
{
constexpr double kPi = 3.14159265358979323846;

using Field = std::function<Vec3(const Vec3&)>;

// Representative frame angles of a field given as 3D vectors; with flip, a
// random half of them point the other way (a line field's arbitrary signs).
std::vector<double> FieldAngles(const SurfaceMesh& mesh, const Field& field, bool flip)
{
  std::mt19937 random(7);
  std::vector<double> angles(mesh.NumberOfVertices(), 0.0);
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    Vec3 d = field(mesh.Point(v));
    if (flip && (random() & 1))
    {
      d = -d;
    }
    double a = 0.0;
    if (mesh.DirectionAngle(v, d, a))
    {
      angles[v] = a;
    }
  }
  return angles;
}

const Field kLatitudes = [](const Vec3& p) { return Vec3(-p.y(), p.x(), 0.0); };
const Field kMeridians = [](const Vec3& p) { return Vec3(Vec3::UnitZ() - p.z() * p.normalized()); };

struct TilingRun
{
  SurfaceMesh Mesh;
  OrientedTiling Tiling;
  double Spacing = 0.0;
};

void Tile(TilingRun& run, const MeshData& data, const Field& field, int symmetry, double spacing,
  const std::vector<char>& curves = {})
{
  run.Mesh = data.Build();
  run.Spacing = spacing;
  OrientedTiling::Options options;
  options.Orient.Symmetry = symmetry;
  options.Stripes.Spacing = spacing;
  std::string error;
  ASSERT_TRUE(run.Tiling.Compute(run.Mesh, FieldAngles(run.Mesh, field, symmetry > 1), curves,
    options, error))
    << error;
}

void Report(const char* what, const TilingQuality& q)
{
  std::printf("%s: angle median %.2f p95 %.2f; size median %.3f p05 %.3f p95 %.3f; singular %d; "
              "edges %d discontinuous %d\n",
    what, Quantile(q.AngleErrors, 0.5), Quantile(q.AngleErrors, 0.95), Quantile(q.SizeRatios, 0.5),
    Quantile(q.SizeRatios, 0.05), Quantile(q.SizeRatios, 0.95), q.SingularFaces, q.CheckedEdges,
    q.DiscontinuousEdges);
}
}

TEST(StripeTiling, SphereLatitudes)
{
  TilingRun run;
  Tile(run, Icosphere(5), kLatitudes, 2, 3.464 / 40);
  const TilingQuality q = MeasureTiling(run.Mesh, run.Tiling, run.Spacing);
  Report("sphere latitudes", q);
}

TEST(StripeTiling, SphereMeridians)
{
  TilingRun run;
  Tile(run, Icosphere(5), kMeridians, 2, 3.464 / 40);
  Report("sphere meridians", MeasureTiling(run.Mesh, run.Tiling, run.Spacing));
}

TEST(StripeTiling, TorusTube)
{
  TilingRun run;
  const Field tube = [](const Vec3& p) {
    const Vec3 c = Vec3(p.x(), p.y(), 0.0).normalized();
    const Vec3 r = p - c;
    return Vec3(Vec3(-p.y(), p.x(), 0.0).normalized().cross(r));
  };
  Tile(run, Torus(160, 64), tube, 2, 0.05);
  Report("torus tube", MeasureTiling(run.Mesh, run.Tiling, run.Spacing));
}
