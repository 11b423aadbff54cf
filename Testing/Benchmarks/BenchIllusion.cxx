// bench-illusion: the default chain of rap-illusion (crest lines ->
// vtkTensorFieldPropagate -> vtkRAPOrient -> vtkFlowAdjust -> render) on
// generated shapes that look like users' meshes, not on analytic surfaces.
// Per shape it prints what the picture achieves and what each stage costs:
//  - opposite: share of the visible salient-curve length whose two sides move
//    opposite ways on screen (over 120 degrees apart), with the flow
//    adjustment and without it (the same view), and the share moving the
//    same way (under 60 degrees);
//  - regions (vtkRAPOrient's), tiny: those of at most 10 cells of the
//    processed mesh (the "handful": what the joins of small regions
//    leave), grey: share of the visible surface's pixels without a pattern;
//  - each stage's wall time and its ratio to the propagate stage of the same
//    run, and the total.
// With --baselines it then measures, in the same process and on the same
// mesh, what the stages should be compared with:
//  - vtkTensorFieldPropagate alone with the mesh's crest lines: its time, the
//    share spent putting the curves on the mesh, its solve (assembly, setup,
//    iterations) and CG iterations; the same without curves (the smoothest
//    field); and the filter on a torus of the same size with two curves (the
//    analytic case that bench-propagation times);
//  - one frame of a plain vtkOpenGLPolyDataMapper (vtkPolyDataMapper) of the
//    processed mesh in an offscreen window like the chain's (same size, 8
//    samples): the first frame (upload included) and a second one;
//  - peak memory (getrusage ru_maxrss): after the mesh is made or read, after
//    the chain, and at the end. Peaks only grow: run one shape per process
//    (Testing/Benchmarks/bench_illusion_sizes.py does) and give the shape as
//    a cache file (--cache), so that making it does not count.
// With --propagate-only it skips the chain and measures only the propagation
// baselines (medians of --repeat runs) and peak memory.
// Every shape's results also go to one machine-readable line starting
// "result" (key=value pairs) for the driver script.
// Not a test: nothing fails on a number.
//
// Usage: bench-illusion [--size WxH] [--vertices N] [--shape NAME] [--write DIR]
//                       [--cache DIR [--generate]] [--baselines]
//                       [--propagate-only] [--repeat N] [--crest-scale RAPS]
//   --write DIR also writes DIR/NAME.png (the picture), DIR/NAME.vtp (the
//   processed mesh) and DIR/NAME-input.vtp (the shape as generated).
//   --cache DIR reads the shape from DIR/NAME-N.vtp, making and writing it
//   there first if it is missing; with --generate it only does that.
#include "rapOffscreenWindow.h"
#include "rapTestMeshes.h"
#include "rapTestPolyData.h"
#include "rapTestShapes.h"
#include "vtkCrestLines.h"
#include "vtkRAPArrays.h"
#include "vtkRAPIllusion.h"
#include "vtkTensorFieldPropagate.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPNGWriter.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Peak resident memory of this process so far, MiB.
double PeakMiB()
{
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0; // KiB on Linux
}

// The regions of at most `cells` cells in the processed mesh's region ids
// (vtkRAPOrient's; -1, no region, not counted); 0 without the array.
int TinyRegions(vtkPolyData* mesh, int cells)
{
  vtkDataArray* ids =
    mesh ? mesh->GetCellData()->GetArray(vtkRAPArrays::GetName(vtkRAPArrays::REGION_ID)) : nullptr;
  if (!ids)
  {
    return 0;
  }
  std::map<long long, int> count;
  for (vtkIdType c = 0; c < ids->GetNumberOfTuples(); ++c)
  {
    const long long r = static_cast<long long>(ids->GetComponent(c, 0));
    if (r >= 0)
    {
      ++count[r];
    }
  }
  int tiny = 0;
  for (const auto& kv : count)
  {
    tiny += kv.second <= cells ? 1 : 0;
  }
  return tiny;
}

struct PropagateRun
{
  double Seconds = 0.0, CurveSeconds = 0.0, SolveSeconds = 0.0;
  int Iterations = 0;
  bool Failed = false;
};

// One timed update of the filter as it is set up, with its own statistics.
PropagateRun TimedUpdate(vtkTensorFieldPropagate* propagate)
{
  const auto start = Clock::now();
  propagate->Update();
  PropagateRun run;
  run.Seconds = Since(start);
  run.CurveSeconds = propagate->GetCurveSeconds();
  run.SolveSeconds = propagate->GetSolveSeconds();
  run.Iterations = propagate->GetNumberOfIterations();
  run.Failed = propagate->GetOutput()->GetNumberOfPoints() == 0;
  return run;
}

PropagateRun Propagate(vtkPolyData* mesh, vtkPolyData* curves)
{
  vtkNew<vtkTensorFieldPropagate> propagate;
  propagate->SetInputData(mesh);
  if (curves && curves->GetNumberOfLines() > 0)
  {
    propagate->SetCurvesData(curves);
  }
  return TimedUpdate(propagate);
}

// A curve edit as a live window makes it: one filter propagates from the
// curves without their first line, then from all of them; the second update
// (the surface kept, vtkTensorFieldPropagate::ReuseMesh) is timed.
PropagateRun EditPropagate(vtkPolyData* mesh, vtkPolyData* curves)
{
  const vtkSmartPointer<vtkPolyData> before = rap::test::WithoutFirstLine(curves, true);
  vtkNew<vtkTensorFieldPropagate> propagate;
  propagate->SetInputData(mesh);
  propagate->SetCurvesData(before);
  propagate->Update();
  propagate->SetCurvesData(curves);
  PropagateRun run = TimedUpdate(propagate);
  run.Failed = run.Failed || !propagate->GetMeshReused();
  return run;
}

// The analytic case of the same size: a torus grid (R = 1, r = 0.35) with a
// meridian and a parallel as polylines through its vertices.
PropagateRun TorusPropagate(vtkIdType vertices)
{
  const int nu = std::max(8, static_cast<int>(std::lround(std::sqrt(double(vertices)))));
  vtkSmartPointer<vtkPolyData> torus = rap::test::ToPolyData(rap::test::Torus(nu, nu));
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  for (int curve = 0; curve < 2; ++curve)
  {
    lines->InsertNextCell(nu + 1);
    for (int k = 0; k <= nu; ++k)
    {
      const vtkIdType v = curve == 0 ? k % nu : (k % nu) * nu + nu / 4;
      lines->InsertCellPoint(points->InsertNextPoint(torus->GetPoint(v)));
    }
  }
  vtkNew<vtkPolyData> curves;
  curves->SetPoints(points);
  curves->SetLines(lines);
  return Propagate(torus, curves);
}

struct FrameTimes
{
  double First = 0.0, Second = 0.0;
};

// A plain vtkPolyDataMapper frame of the mesh, framed as the chain frames it.
FrameTimes PlainFrames(vtkPolyData* mesh, int width, int height)
{
  FrameTimes times;
  std::string error;
  vtkSmartPointer<vtkRenderWindow> window = rap::NewOffscreenRenderWindow(error);
  if (!window)
  {
    std::fprintf(stderr, "bench-illusion: %s\n", error.c_str());
    return times;
  }
  window->SetMultiSamples(8);
  window->SetSize(width, height);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.5, 0.5, 0.5);
  window->AddRenderer(renderer);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(0.0);
  renderer->AddActor(actor);
  renderer->ResetCamera();
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  for (double* t : { &times.First, &times.Second })
  {
    const auto start = Clock::now();
    window->Render();
    if (gl)
    {
      gl->WaitForCompletion();
    }
    *t = Since(start);
    renderer->GetActiveCamera()->Azimuth(10.0);
  }
  actor->SetMapper(nullptr);
  mapper->ReleaseGraphicsResources(window);
  return times;
}

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& file)
{
  if (!std::ifstream(file).good())
  {
    return nullptr;
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(reader->GetOutput());
  return mesh->GetNumberOfPoints() > 0 ? mesh : nullptr;
}

void WriteMesh(vtkPolyData* mesh, const std::string& file)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(file.c_str());
  writer->SetInputData(mesh);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->Write();
}
// vtkTensorFieldPropagate alone on the mesh, medians of `repeat` runs: with
// the mesh's crest lines, without curves (the smoothest field) and on a
// torus of the same size with two curves; printed and added to the result.
template<class Add>
void PropagateBaselines(vtkPolyData* mesh, int repeat, const Add& add)
{
  vtkNew<vtkCrestLines> crest;
  crest->SetInputData(mesh);
  crest->Update();
  vtkPolyData* curves = crest->GetOutput();
  std::vector<PropagateRun> with, without, torus, edit;
  for (int r = 0; r < repeat; ++r)
  {
    with.push_back(Propagate(mesh, curves));
    if (curves->GetNumberOfLines() > 1)
    {
      edit.push_back(EditPropagate(mesh, curves));
    }
    without.push_back(Propagate(mesh, nullptr));
    torus.push_back(TorusPropagate(mesh->GetNumberOfPoints()));
  }
  auto median = [](std::vector<PropagateRun> runs, double PropagateRun::*field) {
    std::sort(runs.begin(), runs.end(), [field](const PropagateRun& a, const PropagateRun& b) {
      return a.*field < b.*field;
    });
    return runs[runs.size() / 2].*field;
  };
  const double withSeconds = median(with, &PropagateRun::Seconds);
  const double curveSeconds = median(with, &PropagateRun::CurveSeconds);
  const double smoothest = median(without, &PropagateRun::Seconds);
  const double torusSeconds = median(torus, &PropagateRun::Seconds);
  std::printf("  vtkTensorFieldPropagate alone (medians of %d): %.3f s with %lld curves (curves "
              "%.3f s = %.1f%%, solve %.3f s, %d iterations)%s; without curves (smoothest) %.3f "
              "s = %.2fx (solve %.3f s, %d iterations)%s\n",
    repeat,
    withSeconds,
    static_cast<long long>(curves->GetNumberOfLines()),
    curveSeconds,
    100.0 * curveSeconds / withSeconds,
    median(with, &PropagateRun::SolveSeconds),
    with[0].Iterations,
    with[0].Failed ? " FAILED" : "",
    smoothest,
    smoothest / withSeconds,
    median(without, &PropagateRun::SolveSeconds),
    without[0].Iterations,
    without[0].Failed ? " FAILED" : "");
  std::printf("  torus of the same size, two curves: %.3f s (solve %.3f s, %d iterations); "
              "this shape / torus %.2f, smoothest / torus %.2f\n",
    torusSeconds,
    median(torus, &PropagateRun::SolveSeconds),
    torus[0].Iterations,
    withSeconds / torusSeconds,
    smoothest / torusSeconds);
  add("propagate-alone", withSeconds);
  add("propagate-curves", curveSeconds);
  add("propagate-solve", median(with, &PropagateRun::SolveSeconds));
  add("propagate-iterations", with[0].Iterations);
  add("smoothest", smoothest);
  add("smoothest-solve", median(without, &PropagateRun::SolveSeconds));
  add("smoothest-iterations", without[0].Iterations);
  add("torus", torusSeconds);
  add("torus-solve", median(torus, &PropagateRun::SolveSeconds));
  if (!edit.empty())
  {
    const double editSeconds = median(edit, &PropagateRun::Seconds);
    std::printf("  after a curve edit (one line added, the surface kept): %.3f s = %.2fx of a "
                "fresh propagate (solve %.3f s)%s\n",
      editSeconds,
      editSeconds / withSeconds,
      median(edit, &PropagateRun::SolveSeconds),
      edit[0].Failed ? " FAILED" : "");
    add("propagate-edit", editSeconds);
  }
}
}

int main(int argc, char* argv[])
{
  int width = 1920, height = 1080, vertices = 20000;
  std::string only, write, cache;
  bool generate = false, baselines = false, propagateOnly = false;
  int repeat = 1;
  double crestScale = -1.0; // -1: vtkRAPIllusion's default
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const bool more = i + 1 < argc;
    if (arg == "--size" && more && std::sscanf(argv[i + 1], "%dx%d", &width, &height) == 2)
    {
      ++i;
    }
    else if (arg == "--vertices" && more)
    {
      vertices = std::atoi(argv[++i]);
    }
    else if (arg == "--shape" && more)
    {
      only = argv[++i];
    }
    else if (arg == "--write" && more)
    {
      write = argv[++i];
    }
    else if (arg == "--cache" && more)
    {
      cache = argv[++i];
    }
    else if (arg == "--generate")
    {
      generate = true;
    }
    else if (arg == "--baselines")
    {
      baselines = true;
    }
    else if (arg == "--propagate-only")
    {
      propagateOnly = true;
    }
    else if (arg == "--repeat" && more)
    {
      repeat = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--crest-scale" && more)
    {
      crestScale = std::max(0.0, std::atof(argv[++i]));
    }
    else
    {
      std::fprintf(stderr,
        "usage: bench-illusion [--size WxH] [--vertices N] [--shape NAME] [--write DIR]\n"
        "                      [--cache DIR [--generate]] [--baselines] [--propagate-only]\n"
        "                      [--repeat N] [--crest-scale RAPS]\n");
      return 2;
    }
  }
  if (generate && cache.empty())
  {
    std::fprintf(stderr, "bench-illusion: --generate needs --cache DIR\n");
    return 2;
  }
  if (!generate && !propagateOnly)
  {
    std::printf("%-15s %8s %6s %7s %5s %9s %9s %8s %6s | %s\n", "shape", "vertices", "curves",
      "regions", "tiny", "opposite", "unadjust", "aligned", "grey",
      "stage seconds (ratio to propagate)");
  }
  for (rap::test::Shape shape : rap::test::AllShapes())
  {
    const char* name = rap::test::ShapeName(shape);
    if (!only.empty() && only != name)
    {
      continue;
    }
    const std::string cached = cache + "/" + name + "-" + std::to_string(vertices) + ".vtp";
    vtkSmartPointer<vtkPolyData> mesh = cache.empty() ? nullptr : ReadMesh(cached);
    if (!mesh)
    {
      mesh = rap::test::MakeShape(shape, vertices);
      if (!cache.empty())
      {
        WriteMesh(mesh, cached);
      }
    }
    if (generate)
    {
      std::printf(
        "%s: %lld vertices\n", cached.c_str(), static_cast<long long>(mesh->GetNumberOfPoints()));
      continue;
    }
    const double inputPeak = PeakMiB();
    if (propagateOnly)
    {
      std::string result = std::string("result shape=") + name +
                           " vertices=" + std::to_string(mesh->GetNumberOfPoints());
      auto add = [&result](const std::string& key, double value) {
        char text[64];
        std::snprintf(text, sizeof(text), " %s=%.4g", key.c_str(), value);
        result += text;
      };
      std::printf("%s, %lld vertices: vtkTensorFieldPropagate only\n",
        name,
        static_cast<long long>(mesh->GetNumberOfPoints()));
      PropagateBaselines(mesh, repeat, add);
      std::printf(
        "  peak memory: %.0f MiB with the mesh, %.0f MiB at the end\n", inputPeak, PeakMiB());
      add("peak-input-MiB", inputPeak);
      add("peak-end-MiB", PeakMiB());
      std::printf("%s\n", result.c_str());
      std::fflush(stdout);
      continue;
    }
    vtkNew<vtkRAPIllusion> illusion;
    illusion->SetInputData(mesh);
    illusion->SetImageSize(width, height);
    if (crestScale >= 0.0)
    {
      illusion->SetCrestScale(crestScale); // e.g. 0 for the crest lines of the mesh as it is
    }
    const auto start = Clock::now();
    illusion->Update();
    const double total = Since(start);
    const double chainPeak = PeakMiB();
    if (illusion->GetLastErrorText()[0] != '\0')
    {
      std::printf("%-15s failed: %s\n", name, illusion->GetLastErrorText());
      continue;
    }
    std::map<std::string, double> seconds;
    for (int s = 0; s < illusion->GetNumberOfStages(); ++s)
    {
      seconds[illusion->GetStageName(s)] += illusion->GetStageSeconds(s);
    }
    const double propagate = seconds["propagate"];
    const int tiny = TinyRegions(illusion->GetProcessedMesh(), 10);
    std::printf("%-15s %8lld %6lld %7d %5d %9.3f %9.3f %8.3f %6.3f |", name,
      static_cast<long long>(mesh->GetNumberOfPoints()),
      static_cast<long long>(illusion->GetNumberOfCurves()), illusion->GetNumberOfRegions(), tiny,
      illusion->GetOppositeShare(), illusion->GetUnadjustedOppositeShare(),
      illusion->GetAlignedShare(), illusion->GetNeutralShare());
    static const char* const stages[] = { "crest lines", "propagate", "orient", "flow adjust",
      "render", "enhance" };
    for (const char* stage : stages)
    {
      const double t = seconds[stage];
      std::printf(" %s %.3f", stage, t);
      if (propagate > 0.0 && std::strcmp(stage, "propagate") != 0)
      {
        std::printf(" (%.2f)", t / propagate);
      }
      std::printf(";");
    }
    std::printf(" total %.3f\n", total);

    std::string result = std::string("result shape=") + name +
      " vertices=" + std::to_string(mesh->GetNumberOfPoints()) +
      " curves=" + std::to_string(illusion->GetNumberOfCurves()) +
      " regions=" + std::to_string(illusion->GetNumberOfRegions()) +
      " tiny=" + std::to_string(tiny);
    auto add = [&result](const std::string& key, double value) {
      char text[64];
      std::snprintf(text, sizeof(text), " %s=%.4g", key.c_str(), value);
      result += text;
    };
    add("opposite", illusion->GetOppositeShare());
    for (const char* stage : stages)
    {
      std::string key = stage;
      std::replace(key.begin(), key.end(), ' ', '-');
      add(key, seconds[stage]);
    }
    add("total", total);
    add("peak-input-MiB", inputPeak);
    add("peak-chain-MiB", chainPeak);

    if (baselines)
    {
      PropagateBaselines(mesh, repeat, add);
      const FrameTimes plain = PlainFrames(illusion->GetProcessedMesh(), width, height);
      const double endPeak = PeakMiB();
      std::printf("  plain vtkPolyDataMapper %dx%d, 8 samples: first frame %.3f s, second %.3f "
                  "s; render stage / first plain frame %.1f\n",
        width, height, plain.First, plain.Second,
        plain.First > 0.0 ? seconds["render"] / plain.First : 0.0);
      std::printf("  peak memory: %.0f MiB with the mesh, %.0f MiB after the chain, %.0f MiB "
                  "after the baselines\n",
        inputPeak,
        chainPeak,
        endPeak);
      add("plain-first-frame", plain.First);
      add("plain-second-frame", plain.Second);
      add("peak-end-MiB", endPeak);
    }
    std::printf("%s\n", result.c_str());
    std::fflush(stdout);
    if (!write.empty())
    {
      vtkNew<vtkPNGWriter> png;
      png->SetFileName((write + "/" + name + ".png").c_str());
      png->SetInputData(illusion->GetOutput());
      png->Write();
      vtkNew<vtkXMLPolyDataWriter> vtp;
      vtp->SetFileName((write + "/" + name + ".vtp").c_str());
      vtp->SetInputData(illusion->GetProcessedMesh());
      vtp->Write();
      vtp->SetFileName((write + "/" + name + "-input.vtp").c_str());
      vtp->SetInputData(mesh);
      vtp->Write();
    }
  }
  return 0;
}
