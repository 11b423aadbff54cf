// bench-orient: time vtkRAPOrient's stages on tori of about 10k, 100k and 1M
// vertices (or the vertex counts given as arguments), with a line field along
// the tube and the default RAP size. Not a test: it prints, it never fails on time.
//
// The measure is the ratio to vtkTensorFieldPropagate on the same
// mesh in the same run: PropagateSeconds() below is the place for that
// baseline; until the filter is in this branch it reports "n/a".
#include "rapOrientedTiling.h"
#include "rapPolyData.h"
#include "rapTestMeshes.h"
#include "rapTestPolyData.h"
#include "vtkRAPOrient.h"

#include "vtkPolyData.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace rap;

namespace
{
double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Baseline: vtkTensorFieldPropagate on the same input (add it here once the
// filter is merged; return its wall-clock seconds). NaN means not measured.
double PropagateSeconds(vtkPolyData*)
{
  return NAN;
}
}

int main(int argc, char* argv[])
{
  std::vector<long> sizes = { 10000, 100000, 1000000 };
  if (argc > 1)
  {
    sizes.clear();
    for (int i = 1; i < argc; ++i)
    {
      sizes.push_back(std::atol(argv[i]));
    }
  }
  std::printf("%9s %8s %8s %8s %8s %8s %9s %9s\n", "vertices", "mesh", "orient", "stripes",
    "coords", "filter", "propagate", "ratio");
  for (long target : sizes)
  {
    // A torus grid of nu x nv with nu = 2.5 nv.
    const int nv = std::max(8, static_cast<int>(std::lround(std::sqrt(target / 2.5))));
    const int nu = static_cast<int>(std::lround(static_cast<double>(target) / nv));
    const test::MeshData data = test::Torus(nu, nv);
    auto poly = test::ToPolyData(data);
    test::AddPointField(poly, "FieldDirection", [](const Vec3& p) {
      const Vec3 ring = Vec3(p.x(), p.y(), 0.0).normalized();
      return Vec3(Vec3(-p.y(), p.x(), 0.0).normalized().cross(p - ring));
    });

    // The stages on the cores.
    auto start = std::chrono::steady_clock::now();
    SurfaceMesh mesh;
    std::string error;
    if (!mesh.Build(data.Points, data.Triangles, error))
    {
      std::fprintf(stderr, "bench-orient: %s\n", error.c_str());
      return 1;
    }
    const double meshSeconds = Seconds(start);
    std::vector<Vec3> directions(mesh.NumberOfVertices());
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    {
      const Vec3& p = mesh.Point(v);
      const Vec3 ring = Vec3(p.x(), p.y(), 0.0).normalized();
      const Vec3 d = Vec3(-p.y(), p.x(), 0.0).normalized().cross(p - ring);
      const Vec3& n = mesh.VertexNormal(v);
      directions[v] = (d - d.dot(n) * n).normalized();
    }
    OrientedTiling tiling;
    OrientedTiling::Options options;
    options.Stripes.Spacing = mesh.BoundsDiagonal() / 40.0;
    if (!tiling.Compute(mesh, directions, {}, options, error))
    {
      std::fprintf(stderr, "bench-orient: %s\n", error.c_str());
      return 1;
    }

    // The whole VTK filter (reading arrays, writing the output).
    start = std::chrono::steady_clock::now();
    vtkNew<vtkRAPOrient> orient;
    orient->SetInputData(poly);
    orient->Update();
    const double filterSeconds = Seconds(start);
    const double baseline = PropagateSeconds(poly);
    std::printf("%9d %8.3f %8.3f %8.3f %8.3f %8.3f %9s %9s\n", mesh.NumberOfVertices(), meshSeconds,
      tiling.OrientSeconds, tiling.StripeSeconds, tiling.CoordinateSeconds, filterSeconds,
      std::isnan(baseline) ? "n/a" : std::to_string(baseline).c_str(),
      std::isnan(baseline) ? "n/a" : std::to_string(filterSeconds / baseline).c_str());
    std::fflush(stdout);
  }
  return 0;
}
