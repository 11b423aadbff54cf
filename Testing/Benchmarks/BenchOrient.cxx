// bench-orient: time vtkRAPOrient on tori of about 10k, 100k and 1M vertices
// (or the vertex counts given as arguments), with a line field along the tube
// as the point array "FieldDirection" and the default RAP size. Not a test: it
// prints, it never fails on time.
//
//   bench-orient [--repeat 3] [--only orient|propagate] [vertex counts...]
//
// --only runs just that filter, once per size, and prints its time and the
// process's peak resident memory (for measuring one filter's memory).
//
// Per size and repetition it times rap::OrientedTiling's stages on the cores
// (orient, stripes, coords), the whole vtkRAPOrient filter end to end and, as
// the baseline, the whole vtkTensorFieldPropagate filter end to end on the same
// vtkPolyData with the same array as its input (line field, N = 2, default
// settings). It prints the medians over the repetitions; "ratio" is the
// median orient filter time over the median propagate filter time (the
// issue's measure: <= 2). After "|", the first repetition's tiling quality as
// TestOrientation measures it: median and 95th percentile of the angle (degrees)
// between grad u and the field, median period / RAP size, percent singular faces.
#include "rapOrientedTiling.h"
#include "rapPolyData.h"
#include "rapTestMeshes.h"
#include "rapTestPolyData.h"
#include "rapTilingChecks.h"
#include "vtkRAPOrient.h"
#include "vtkTensorFieldPropagate.h"

#include "vtkPolyData.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace rap;

namespace
{
double Seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : v[v.size() / 2];
}

// Baseline: vtkTensorFieldPropagate end to end on the same input, propagating
// its "FieldDirection" point array as a line field. NaN if it failed.
double PropagateSeconds(vtkPolyData* poly)
{
  const auto start = std::chrono::steady_clock::now();
  vtkNew<vtkTensorFieldPropagate> propagate;
  propagate->SetInputData(poly);
  propagate->SetSymmetryOrder(2);
  propagate->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "FieldDirection");
  propagate->Update();
  const double seconds = Seconds(start);
  return propagate->GetOutput()->GetNumberOfPoints() == poly->GetNumberOfPoints() ? seconds : NAN;
}

// vtkRAPOrient end to end (reading arrays, the cores, writing the output). NaN if it failed.
double OrientSeconds(vtkPolyData* poly)
{
  const auto start = std::chrono::steady_clock::now();
  vtkNew<vtkRAPOrient> orient;
  orient->SetInputData(poly);
  orient->Update();
  const double seconds = Seconds(start);
  return orient->GetOutput()->GetNumberOfPoints() == poly->GetNumberOfPoints() ? seconds : NAN;
}
}

int main(int argc, char* argv[])
{
  std::vector<long> sizes;
  int repeat = 3;
  std::string only;
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc)
    {
      repeat = std::max(1, std::atoi(argv[++i]));
    }
    else if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc &&
      (std::strcmp(argv[i + 1], "orient") == 0 || std::strcmp(argv[i + 1], "propagate") == 0))
    {
      only = argv[++i];
    }
    else if (std::atol(argv[i]) > 0)
    {
      sizes.push_back(std::atol(argv[i]));
    }
    else
    {
      std::fprintf(
        stderr, "usage: bench-orient [--repeat 3] [--only orient|propagate] [vertex counts...]\n");
      return 2;
    }
  }
  if (sizes.empty())
  {
    sizes = { 10000, 100000, 1000000 };
  }
  std::printf("torus grids, line field along the tube; medians of %d runs, seconds\n", repeat);
  std::printf("%9s %8s %8s %8s %8s %8s %9s %7s | %7s %7s %6s %6s\n", "vertices", "mesh",
    "orient", "stripes", "coords", "filter", "propagate", "ratio", "align50", "align95", "size",
    "sing%");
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
    if (!only.empty())
    {
      rusage before;
      getrusage(RUSAGE_SELF, &before);
      const double seconds = only == "orient" ? OrientSeconds(poly) : PropagateSeconds(poly);
      rusage after;
      getrusage(RUSAGE_SELF, &after);
      std::printf("%9lld %s filter %.3f s, peak memory %.0f MiB (%.0f MiB before it)\n",
        static_cast<long long>(poly->GetNumberOfPoints()), only.c_str(), seconds,
        after.ru_maxrss / 1024.0, before.ru_maxrss / 1024.0);
      std::fflush(stdout);
      continue;
    }

    std::vector<double> meshTimes, orientTimes, stripeTimes, coordTimes, filterTimes,
      propagateTimes;
    int vertices = 0;
    double align50 = NAN, align95 = NAN, size50 = NAN, singular = NAN;
    for (int r = 0; r < repeat; ++r)
    {
      // The stages on the cores.
      auto start = std::chrono::steady_clock::now();
      SurfaceMesh mesh;
      std::string error;
      if (!mesh.Build(data.Points, data.Triangles, error))
      {
        std::fprintf(stderr, "bench-orient: %s\n", error.c_str());
        return 1;
      }
      meshTimes.push_back(Seconds(start));
      vertices = mesh.NumberOfVertices();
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
      if (!tiling.Compute(mesh, directions, {}, options, error, SMPFor)) // as vtkRAPOrient
      {
        std::fprintf(stderr, "bench-orient: %s\n", error.c_str());
        return 1;
      }
      if (r == 0)
      {
        // Quality of the tiling, as the tests measure it (grad u against the
        // field, tile size against the target), so that speed is not bought
        // with alignment.
        const test::TilingQuality q =
          test::MeasureTiling(mesh, tiling, options.Stripes.Spacing);
        align50 = test::Quantile(q.AngleErrors, 0.5);
        align95 = test::Quantile(q.AngleErrors, 0.95);
        size50 = test::Quantile(q.SizeRatios, 0.5);
        singular = 100.0 * q.SingularFaces / mesh.NumberOfFaces();
      }
      orientTimes.push_back(tiling.OrientSeconds);
      stripeTimes.push_back(tiling.StripeSeconds);
      coordTimes.push_back(tiling.CoordinateSeconds);

      // The two filters end to end on the same vtkPolyData.
      filterTimes.push_back(OrientSeconds(poly));
      propagateTimes.push_back(PropagateSeconds(poly));
    }
    const double filterSeconds = Median(filterTimes);
    const double baseline = Median(propagateTimes);
    std::printf("%9d %8.3f %8.3f %8.3f %8.3f %8.3f %9.3f %7.2f | %7.2f %7.2f %6.3f %6.2f\n",
      vertices, Median(meshTimes), Median(orientTimes), Median(stripeTimes), Median(coordTimes),
      filterSeconds, baseline, filterSeconds / baseline, align50, align95, size50, singular);
    std::fflush(stdout);
  }
  return 0;
}
