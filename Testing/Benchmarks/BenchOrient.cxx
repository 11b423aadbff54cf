// bench-orient: time vtkRAPOrient on tori of about 10k, 100k and 1M vertices
// (or the vertex counts given as arguments), with a line field along the tube
// as the point array "FieldDirection", the default RAP size and 8 open
// salient curves (half circles round the tube, along the field: each needs
// its continuation; --curves K for another number). Not a test: it prints,
// it never fails on time.
//
//   bench-orient [--repeat 3] [--curves 8] [--only orient|propagate|flow] [vertex counts...]
//   bench-orient --shape scanned-organic [--repeat 3] [--reuse] [vertex count]
//
// --only runs just that filter, once per size, and prints its time, its CPU
// time (user and system, all threads: steadier than wall time on a shared
// machine) and the process's peak resident memory (for measuring one
// filter's memory); --only
// flow runs orient once and the flow adjustment repeat times, and prints the
// flow adjustment's median.
//
// Per size and repetition it times rap::OrientedTiling's stages on the cores
// (orient, stripes, coords, motion: rap::FlowRegions), the whole vtkRAPOrient
// filter end to end with the curves, vtkFlowAdjust on its output for a
// 1920 x 1080 view of the torus ("flow") and, as the baseline, the whole
// vtkTensorFieldPropagate filter end to end on the same vtkPolyData with the
// same array as its input (line field, N = 2, default settings). It prints
// the medians over the repetitions; "ratio" is the median of orient + flow
// over the median propagate filter time (the measure: <= 2), and
// "flow/cc" the flow adjustment over one cv::connectedComponents pass over a
// 1920 x 1080 picture (<= 10). After "|", the first repetition's tiling
// quality as TestOrientation measures it: median and 95th percentile of the
// angle (degrees) between grad u and the field, median period / RAP size,
// percent singular faces. Last, the process's peak resident memory so far
// (MiB; peaks only grow, so give one size per run to measure one size's).
//
// --shape NAME (one of rap::test::ShapeName's, e.g. scanned-organic; 100000
// vertices unless a count is given) times vtkRAPOrient on that generated
// shape as the default chain gives it the field: its crest lines, the line
// field vtkTensorFieldPropagate makes from them, the default RAP size. It
// prints the medians of each of vtkRAPOrient's steps (GetStepSeconds) over
// --repeat updates of a fresh filter, and the whole update; with --reuse one
// filter with ReuseMesh on is updated alternately without the first crest
// line and with all of them (a curve edit, the mesh kept), and the updates
// after the first are timed. Only the filter's public API is used, so the
// same program can time another build's library (LD_LIBRARY_PATH).
#include "rapMath.h"
#include "rapOrientedTiling.h"
#include "rapPolyData.h"
#include "rapTestMeshes.h"
#include "rapTestPolyData.h"
#include "rapTestShapes.h"
#include "rapTilingChecks.h"
#include "vtkFlowAdjust.h"
#include "vtkRAPOrient.h"
#include "vtkTensorFieldPropagate.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCrestLines.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <opencv2/imgproc.hpp>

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
  propagate->SetSymmetry(2);
  propagate->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "FieldDirection");
  propagate->Update();
  const double seconds = Seconds(start);
  return propagate->GetOutput()->GetNumberOfPoints() == poly->GetNumberOfPoints() ? seconds : NAN;
}

// K open half circles round the tube of the torus (R = 1, r = 0.35), at
// evenly spaced angles round the axis: along the tube field, open.
vtkSmartPointer<vtkPolyData> TubeArcs(int k)
{
  auto arcs = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (int a = 0; a < k; ++a)
  {
    const double u = 2.0 * rap::Pi * (a + 0.25) / k;
    lines->InsertNextCell(41);
    for (int i = 0; i <= 40; ++i)
    {
      const double v = rap::Pi * i / 40.0;
      const double w = 1.0 + 0.35 * std::cos(v);
      lines->InsertCellPoint(points->InsertNextPoint(w * std::cos(u), w * std::sin(u), 0.35 * std::sin(v)));
    }
  }
  arcs->SetPoints(points);
  arcs->SetLines(lines);
  return arcs;
}

// vtkFlowAdjust on an orient output for a 1920 x 1080 view from above: seconds.
double FlowSeconds(vtkRAPOrient* orient)
{
  const auto start = std::chrono::steady_clock::now();
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.0, -2.5, 4.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  vtkNew<vtkFlowAdjust> adjust;
  adjust->SetInputConnection(orient->GetOutputPort());
  adjust->SetCurvesConnection(orient->GetOutputPort(2));
  adjust->SetCamera(camera);
  adjust->SetImageSize(1920, 1080);
  adjust->Update();
  return Seconds(start);
}

// vtkRAPOrient end to end (reading arrays, snapping the curves, the cores,
// writing the output), and the flow adjustment on its output: seconds of each
// (NaN if it failed); flows > 1 repeats the flow adjustment and gives its median.
std::pair<double, double> OrientSeconds(vtkPolyData* poly, vtkPolyData* curves, int flows = 1)
{
  const auto start = std::chrono::steady_clock::now();
  vtkNew<vtkRAPOrient> orient;
  orient->SetInputData(poly);
  if (curves)
  {
    orient->SetCurvesData(curves);
  }
  orient->Update();
  const double seconds = Seconds(start);
  if (orient->GetOutput()->GetNumberOfPoints() != poly->GetNumberOfPoints())
  {
    return { NAN, NAN };
  }
  std::vector<double> flow;
  for (int k = 0; k < flows; ++k)
  {
    flow.push_back(FlowSeconds(orient));
  }
  return { seconds, Median(flow) };
}

// One cv::connectedComponents pass over a 1920 x 1080 picture of RAP-sized
// squares (the baseline of the flow adjustment's cost).
double ConnectedComponentsSeconds()
{
  cv::Mat mask(1080, 1920, CV_8U);
  for (int y = 0; y < mask.rows; ++y)
  {
    for (int x = 0; x < mask.cols; ++x)
    {
      const double r = std::hypot(x - 960.0, y - 540.0);
      mask.at<uchar>(y, x) = r < 500.0 && ((x / 48 + y / 48) % 2 == 0) ? 255 : 0;
    }
  }
  cv::Mat labels;
  const auto start = std::chrono::steady_clock::now();
  cv::connectedComponents(mask, labels, 8, CV_32S);
  return Seconds(start);
}

// --shape: vtkRAPOrient's steps on a generated shape with the chain's field.
int ShapeOrient(const std::string& name, long vertices, int repeat, bool reuse)
{
  const std::vector<test::Shape>& shapes = test::AllShapes();
  const auto shape = std::find_if(
    shapes.begin(), shapes.end(), [&](test::Shape s) { return name == test::ShapeName(s); });
  if (shape == shapes.end())
  {
    std::fprintf(stderr, "bench-orient: no shape '%s'\n", name.c_str());
    return 2;
  }
  vtkSmartPointer<vtkPolyData> mesh = test::MakeShape(*shape, static_cast<int>(vertices));
  vtkNew<vtkCrestLines> crest;
  crest->SetInputData(mesh);
  crest->Update();
  vtkNew<vtkTensorFieldPropagate> propagate;
  propagate->SetInputData(mesh);
  propagate->SetCurvesConnection(crest->GetOutputPort());
  propagate->Update();
  vtkPolyData* curves = crest->GetOutput();
  vtkPolyData* field = propagate->GetOutput();
  const vtkSmartPointer<vtkPolyData> fewer = rap::test::WithoutFirstLine(curves, true);
  std::printf("%s, %lld vertices, %lld crest lines; vtkRAPOrient %s, medians "
              "of %d updates, "
              "seconds\n",
    name.c_str(),
    static_cast<long long>(field->GetNumberOfPoints()),
    static_cast<long long>(curves->GetNumberOfLines()),
    reuse ? "with its mesh kept, a crest line removed or put back" : "fresh",
    repeat);
  const int steps = vtkRAPOrient::GetNumberOfSteps();
  std::vector<std::vector<double>> stepTimes(steps);
  std::vector<double> totals;
  vtkNew<vtkRAPOrient> kept;
  kept->ReuseMeshOn();
  for (int r = 0; r < repeat + (reuse ? 1 : 0); ++r)
  {
    vtkNew<vtkRAPOrient> fresh;
    vtkRAPOrient* orient = reuse ? kept.Get() : fresh.Get();
    orient->SetInputData(field);
    orient->SetCurvesData(reuse && r % 2 == 0 ? fewer.Get() : curves);
    const auto start = std::chrono::steady_clock::now();
    orient->Update();
    const double seconds = Seconds(start);
    if (orient->GetOutput()->GetNumberOfPoints() != field->GetNumberOfPoints())
    {
      std::fprintf(stderr, "bench-orient: vtkRAPOrient failed\n");
      return 1;
    }
    if (reuse && r == 0)
    {
      continue; // the first update builds the kept mesh
    }
    totals.push_back(seconds);
    for (int i = 0; i < steps; ++i)
    {
      stepTimes[i].push_back(orient->GetStepSeconds(i));
    }
  }
  for (int i = 0; i < steps; ++i)
  {
    std::printf("%s %.3f; ", vtkRAPOrient::GetStepName(i), Median(stepTimes[i]));
  }
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  std::printf("update %.3f; peak %.0f MiB\n", Median(totals), usage.ru_maxrss / 1024.0);
  return 0;
}

// The command line (see the header); false after printing the usage.
struct Arguments
{
  std::vector<long> Sizes;
  int Repeat = 3;
  int CurveCount = 8;
  std::string Only, ShapeName;
  bool Reuse = false;
};

bool ParseArguments(int argc, char* argv[], Arguments& args)
{
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--shape") == 0 && i + 1 < argc)
    {
      args.ShapeName = argv[++i];
    }
    else if (std::strcmp(argv[i], "--reuse") == 0)
    {
      args.Reuse = true;
    }
    else if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc)
    {
      args.Repeat = std::max(1, std::atoi(argv[++i]));
    }
    else if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc &&
      (std::strcmp(argv[i + 1], "orient") == 0 || std::strcmp(argv[i + 1], "propagate") == 0 ||
        std::strcmp(argv[i + 1], "flow") == 0))
    {
      args.Only = argv[++i];
    }
    else if (std::strcmp(argv[i], "--curves") == 0 && i + 1 < argc)
    {
      args.CurveCount = std::max(0, std::atoi(argv[++i]));
    }
    else if (std::atol(argv[i]) > 0)
    {
      args.Sizes.push_back(std::atol(argv[i]));
    }
    else
    {
      std::fprintf(stderr,
        "usage: bench-orient [--repeat 3] [--curves 8] [--only orient|propagate|flow] "
        "[vertex counts...]\n"
        "       bench-orient --shape NAME [--repeat 3] [--reuse] [vertex count]\n");
      return false;
    }
  }
  return true;
}
}

int main(int argc, char* argv[])
{
  Arguments args;
  if (!ParseArguments(argc, argv, args))
  {
    return 2;
  }
  std::vector<long>& sizes = args.Sizes;
  const int repeat = args.Repeat;
  const int curveCount = args.CurveCount;
  const std::string& only = args.Only;
  const std::string& shapeName = args.ShapeName;
  const bool reuse = args.Reuse;
  if (!shapeName.empty())
  {
    return ShapeOrient(shapeName, sizes.empty() ? 100000 : sizes[0], repeat, reuse);
  }
  if (sizes.empty())
  {
    sizes = { 10000, 100000, 1000000 };
  }
  std::printf(
    "torus grids, line field along the tube, %d open curves; medians of %d runs, seconds\n",
    curveCount, repeat);
  std::printf("%9s %7s %7s %7s %7s %7s %7s %7s %9s %6s %7s | %7s %7s %6s %6s | %7s\n", "vertices",
    "mesh", "orient", "stripes", "coords", "motion", "filter", "flow", "propagate", "ratio",
    "flow/cc", "align50", "align95", "size", "sing%", "peakMiB");
  vtkSmartPointer<vtkPolyData> curves = curveCount > 0 ? TubeArcs(curveCount) : nullptr;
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
      double seconds = 0.0;
      if (only == "flow")
      {
        // The flow adjustment alone, repeat times on one orient output (for profiles).
        seconds = OrientSeconds(poly, curves, repeat).second;
      }
      else
      {
        seconds = only == "orient" ? OrientSeconds(poly, curves).first : PropagateSeconds(poly);
      }
      rusage after;
      getrusage(RUSAGE_SELF, &after);
      // CPU time too (all threads, user and system): on a shared machine
      // wall time measures the load as much as the filter.
      auto cpu = [](const timeval& a, const timeval& b) {
        return (b.tv_sec - a.tv_sec) + 1e-6 * (b.tv_usec - a.tv_usec);
      };
      std::printf("%9lld %s filter %.3f s, cpu %.3f s user %.3f s system, peak memory %.0f MiB "
                  "(%.0f MiB before it)\n",
        static_cast<long long>(poly->GetNumberOfPoints()), only.c_str(), seconds,
        cpu(before.ru_utime, after.ru_utime), cpu(before.ru_stime, after.ru_stime),
        after.ru_maxrss / 1024.0, before.ru_maxrss / 1024.0);
      std::fflush(stdout);
      continue;
    }

    std::vector<double> meshTimes, orientTimes, stripeTimes, coordTimes, motionTimes, filterTimes,
      flowTimes, propagateTimes, ccTimes;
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
      motionTimes.push_back(tiling.FlowSeconds);

      // The filters end to end on the same vtkPolyData.
      const std::pair<double, double> orient = OrientSeconds(poly, curves);
      filterTimes.push_back(orient.first);
      flowTimes.push_back(orient.second);
      propagateTimes.push_back(PropagateSeconds(poly));
      ccTimes.push_back(ConnectedComponentsSeconds());
    }
    const double filterSeconds = Median(filterTimes), flowSeconds = Median(flowTimes);
    const double baseline = Median(propagateTimes);
    rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    std::printf("%9d %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f %9.3f %6.2f %7.1f | %7.2f %7.2f "
                "%6.3f %6.2f | %7.0f\n",
      vertices, Median(meshTimes), Median(orientTimes), Median(stripeTimes), Median(coordTimes),
      Median(motionTimes), filterSeconds, flowSeconds, baseline,
      (filterSeconds + flowSeconds) / baseline, flowSeconds / Median(ccTimes), align50, align95,
      size50, singular, usage.ru_maxrss / 1024.0);
    std::fflush(stdout);
  }
  return 0;
}
