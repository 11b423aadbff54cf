// bench-propagation: timings of field propagation on torus grids of growing
// size (not a test; never fails on time). For each size it reports the
// stages of rap::FieldPropagation with the multilevel solver (median of
// --repeat runs), its iterations and peak memory, and, up to --direct-limit
// vertices, the direct solve of the same system as the baseline: its time and
// the angle between the two fields. Then the same without curves (the
// smoothest field, an eigenvector): its stages, iterations and peak memory,
// its ratio to the constrained propagation of the same run, and, up to
// --direct-limit, its angle to the direct solver's smoothest field. With
// --vtk it also times the whole vtkTensorFieldPropagate filter on the same
// mesh and curves.
//
//   bench-propagation [--sizes 10000,100000,1000000] [--repeat 3]
//                     [--direct-limit 200000] [--tolerance 1e-5] [--vtk]
//                     [--no-smoothest]
#include "rapMath.h"
#include "rapFieldPropagation.h"
#include "rapTestMeshes.h"
#include "vtkTensorFieldPropagate.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
constexpr double kPi = rap::Pi;
using Clock = std::chrono::steady_clock;
using rap::FieldPropagation;
using rap::Vec3;

double Since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Peak resident memory since the last reset, in MiB (Linux /proc).
void ResetPeakMemory()
{
  std::ofstream("/proc/self/clear_refs") << "5";
}
double PeakMemoryMiB()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind("VmHWM:", 0) == 0)
    {
      return std::atof(line.c_str() + 6) / 1024.0;
    }
  }
  return 0.0;
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Crest-like constraint curves on the torus grid (nu x nu, R = 1, r = 0.35):
// the meridian u = 0 and the parallel v = pi / 2, as vertex chains with their
// analytic tangents.
struct Curve
{
  std::vector<int> Vertices;
  std::vector<Vec3> Tangents;
  std::vector<Vec3> Points;
};
std::vector<Curve> TorusCurves(const rap::test::MeshData& torus, int nu)
{
  std::vector<Curve> curves(2);
  for (int j = 0; j <= nu; ++j) // closed: the first vertex again at the end
  {
    const double v = 2.0 * kPi * j / nu;
    curves[0].Vertices.push_back(j % nu);
    curves[0].Tangents.emplace_back(-std::sin(v), 0.0, std::cos(v));
  }
  for (int i = 0; i <= nu; ++i)
  {
    const double u = 2.0 * kPi * i / nu;
    curves[1].Vertices.push_back((i % nu) * nu + nu / 4);
    curves[1].Tangents.emplace_back(-std::sin(u), std::cos(u), 0.0);
  }
  for (Curve& c : curves)
  {
    for (int v : c.Vertices)
    {
      c.Points.push_back(torus.Points[v]);
    }
  }
  return curves;
}

struct Run
{
  double Mesh = 0, Connection = 0, Constraints = 0, Assembly = 0, Setup = 0, Solve = 0, Decode = 0,
         Total = 0;
  int Iterations = 0, Levels = 0;
  std::vector<std::complex<double>> Field;
};

Run Propagate(const rap::test::MeshData& data, const std::vector<Curve>& curves,
  FieldPropagation::Solver method, double tolerance)
{
  Run run;
  const auto start = Clock::now();
  auto t = Clock::now();
  rap::SurfaceMesh mesh;
  std::string error;
  if (!mesh.Build(data.Points, data.Triangles, error))
  {
    std::fprintf(stderr, "bench-propagation: %s\n", error.c_str());
    std::exit(1);
  }
  run.Mesh = Since(t);
  t = Clock::now();
  FieldPropagation propagation(mesh);
  run.Connection = Since(t);
  t = Clock::now();
  propagation.GetOptions().Method = method;
  propagation.GetOptions().Tolerance = tolerance;
  for (const Curve& c : curves)
  {
    for (size_t k = 0; k < c.Vertices.size(); ++k)
    {
      propagation.AddCurveSample(c.Vertices[k], c.Tangents[k]);
    }
  }
  run.Constraints = Since(t);
  if (!propagation.Solve(error))
  {
    std::fprintf(stderr, "bench-propagation: %s\n", error.c_str());
    std::exit(1);
  }
  const FieldPropagation::Statistics& s = propagation.GetStatistics();
  run.Assembly = s.AssemblySeconds;
  run.Setup = s.SetupSeconds;
  run.Solve = s.SolveSeconds;
  run.Iterations = s.Iterations;
  run.Levels = s.Levels;
  t = Clock::now();
  // What the filter's output needs: a direction and a tensor per vertex.
  double checksum = 0.0;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    Vec3 direction;
    Eigen::Matrix3d tensor;
    propagation.Decode(v, direction, tensor);
    checksum += direction.x() + tensor(0, 1);
  }
  run.Decode = Since(t);
  run.Total = Since(start);
  run.Field = propagation.Field();
  if (!std::isfinite(checksum))
  {
    std::fprintf(stderr, "bench-propagation: the field is not finite\n");
  }
  return run;
}

double FilterSeconds(const rap::test::MeshData& data, const std::vector<Curve>& curves)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Vec3& p : data.Points)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(data.Triangles.size(), 3 * data.Triangles.size());
  for (const rap::Triangle& f : data.Triangles)
  {
    const vtkIdType ids[3] = { f[0], f[1], f[2] };
    polys->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(points);
  surface->SetPolys(polys);
  vtkNew<vtkPoints> curvePoints;
  curvePoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  for (const Curve& c : curves)
  {
    lines->InsertNextCell(static_cast<vtkIdType>(c.Points.size()));
    for (const Vec3& p : c.Points)
    {
      lines->InsertCellPoint(curvePoints->InsertNextPoint(p.data()));
    }
  }
  vtkNew<vtkPolyData> polylines;
  polylines->SetPoints(curvePoints);
  polylines->SetLines(lines);
  vtkNew<vtkTensorFieldPropagate> propagate;
  propagate->SetInputData(surface);
  propagate->SetCurvesData(polylines);
  const auto start = Clock::now();
  propagate->Update();
  const double seconds = Since(start);
  if (propagate->GetOutput()->GetNumberOfPoints() != surface->GetNumberOfPoints())
  {
    std::fprintf(stderr, "bench-propagation: vtkTensorFieldPropagate failed\n");
  }
  return seconds;
}
}

int main(int argc, char* argv[])
{
  std::vector<int> sizes = { 10000, 100000, 1000000 };
  int repeat = 3;
  int directLimit = 200000;
  double tolerance = 1e-5;
  bool vtk = false;
  bool smoothest = true;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--sizes" && a + 1 < argc)
    {
      sizes.clear();
      std::stringstream list(argv[++a]);
      std::string item;
      while (std::getline(list, item, ','))
      {
        sizes.push_back(std::atoi(item.c_str()));
      }
    }
    else if (arg == "--repeat" && a + 1 < argc)
    {
      repeat = std::max(1, std::atoi(argv[++a]));
    }
    else if (arg == "--direct-limit" && a + 1 < argc)
    {
      directLimit = std::atoi(argv[++a]);
    }
    else if (arg == "--tolerance" && a + 1 < argc)
    {
      tolerance = std::atof(argv[++a]);
    }
    else if (arg == "--vtk")
    {
      vtk = true;
    }
    else if (arg == "--no-smoothest")
    {
      smoothest = false;
    }
    else
    {
      std::fprintf(stderr,
        "usage: bench-propagation [--sizes 10000,100000,1000000] [--repeat 3] "
        "[--direct-limit 200000] [--tolerance 1e-5] [--vtk] [--no-smoothest]\n");
      return 2;
    }
  }
  std::printf("torus grids, N = 2, a meridian and a parallel as constraints; multilevel "
              "solver to relative residual %g; medians of %d runs, seconds\n",
    tolerance, repeat);
  for (int size : sizes)
  {
    const int nu = std::max(8, static_cast<int>(std::lround(std::sqrt(size))));
    const rap::test::MeshData torus = rap::test::Torus(nu, nu);
    const std::vector<Curve> curves = TorusCurves(torus, nu);
    const int n = nu * nu;

    std::vector<Run> runs;
    ResetPeakMemory();
    for (int r = 0; r < repeat; ++r)
    {
      runs.push_back(Propagate(torus, curves, FieldPropagation::Solver::Multilevel, tolerance));
    }
    const double peak = PeakMemoryMiB();
    auto median = [&](double Run::*stage) {
      std::vector<double> v;
      for (const Run& run : runs)
      {
        v.push_back(run.*stage);
      }
      return Median(v);
    };
    const double core = median(&Run::Assembly) + median(&Run::Setup) + median(&Run::Solve);
    std::printf("\n%d vertices (%d x %d)\n", n, nu, nu);
    std::printf("  multilevel: mesh %.3f  connection %.3f  assembly %.3f  setup %.3f  "
                "solve %.3f  decode %.3f | propagation (assembly+setup+solve) %.3f  "
                "total %.3f\n",
      median(&Run::Mesh), median(&Run::Connection), median(&Run::Assembly), median(&Run::Setup),
      median(&Run::Solve), median(&Run::Decode), core, median(&Run::Total));
    std::printf("  iterations %d, levels %d, peak memory %.0f MiB\n", runs[0].Iterations,
      runs[0].Levels, peak);

    if (n <= directLimit)
    {
      std::vector<Run> direct;
      for (int r = 0; r < repeat; ++r)
      {
        direct.push_back(Propagate(torus, curves, FieldPropagation::Solver::Direct, tolerance));
      }
      std::vector<double> d;
      std::vector<double> assembly, setup, solve;
      for (const Run& run : direct)
      {
        assembly.push_back(run.Assembly);
        setup.push_back(run.Setup);
        solve.push_back(run.Solve);
      }
      const double directCore = Median(assembly) + Median(setup) + Median(solve);
      // Angle between the line fields: half the wrapped difference of arg z.
      for (int v = 0; v < n; ++v)
      {
        const double jump = std::arg(runs[0].Field[v] / direct[0].Field[v]);
        d.push_back(std::abs(jump) / 2.0 * 180.0 / kPi);
      }
      std::sort(d.begin(), d.end());
      std::printf("  direct (SimplicialLDLT): assembly %.3f  factorisation %.3f  solve %.3f | "
                  "%.3f, %.1fx the multilevel propagation\n",
        Median(assembly), Median(setup), Median(solve), directCore, directCore / core);
      std::printf("  multilevel vs direct: median %.2e deg, 99th percentile %.2e deg, "
                  "max %.2e deg\n",
        d[d.size() / 2], d[d.size() * 99 / 100], d.back());
    }
    if (smoothest)
    {
      std::vector<Run> free;
      ResetPeakMemory();
      for (int r = 0; r < repeat; ++r)
      {
        free.push_back(Propagate(torus, {}, FieldPropagation::Solver::Multilevel, tolerance));
      }
      const double freePeak = PeakMemoryMiB();
      auto freeMedian = [&](double Run::*stage) {
        std::vector<double> v;
        for (const Run& run : free)
        {
          v.push_back(run.*stage);
        }
        return Median(v);
      };
      const double freeCore =
        freeMedian(&Run::Assembly) + freeMedian(&Run::Setup) + freeMedian(&Run::Solve);
      std::printf("  smoothest (no curves), multilevel: assembly %.3f  setup %.3f  solve %.3f | "
                  "propagation %.3f = %.2fx the constrained one; total %.3f\n",
        freeMedian(&Run::Assembly),
        freeMedian(&Run::Setup),
        freeMedian(&Run::Solve),
        freeCore,
        freeCore / core,
        freeMedian(&Run::Total));
      std::printf("  smoothest iterations %d (constrained %d), peak memory %.0f MiB\n",
        free[0].Iterations,
        runs[0].Iterations,
        freePeak);
      if (n <= directLimit)
      {
        const Run direct = Propagate(torus, {}, FieldPropagation::Solver::Direct, tolerance);
        std::vector<double> d;
        for (int v = 0; v < n; ++v)
        {
          d.push_back(std::abs(std::arg(free[0].Field[v] / direct.Field[v])) / 2.0 * 180.0 / kPi);
        }
        std::sort(d.begin(), d.end());
        std::printf("  smoothest multilevel vs direct: %.3f s direct; median %.2e deg, max %.2e "
                    "deg\n",
          direct.Assembly + direct.Setup + direct.Solve,
          d[d.size() / 2],
          d.back());
      }
    }
    if (vtk)
    {
      std::printf("  vtkTensorFieldPropagate end to end: %.3f\n", FilterSeconds(torus, curves));
    }
    std::fflush(stdout);
  }
  return 0;
}
