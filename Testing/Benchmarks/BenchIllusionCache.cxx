// bench-illusion-cache: what vtkRAPIllusion's cached chain saves. On a
// generated scanned-organic surface (bumpy, noisy, Loop-subdivided, hundreds
// of crest lines) it times, in one process:
//  - full: a fresh vtkRAPIllusion's Update (every stage, the window made);
//  - orbit: the same object updated after its UserCamera turned 30 degrees
//    about the focal point (the view-dependent stages: view, flow
//    adjustment, render, enhancements);
//  - shading: the same object updated after only ShadingMode changed (the
//    render and the enhancements);
// with the medians over --repeat runs, each cached update's ratio to the full
// one, the stages that executed in each, and the peak memory (ru_maxrss).
// Not a test: nothing fails on a number.
//
// Usage: bench-illusion-cache [--vertices N] [--size WxH] [--repeat R]
//   defaults: 50000 vertices (about 100k triangles), 1920x1080, 3 repeats.
#include "rapTestShapes.h"
#include "vtkRAPIllusion.h"
#include "vtkRAPMapper.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTimerLog.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double Now()
{
  return vtkTimerLog::GetUniversalTime();
}

double PeakMiB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

std::string Stages(vtkRAPIllusion* illusion)
{
  std::string text;
  for (int i = 0; i < illusion->GetNumberOfStages(); ++i)
  {
    char entry[96];
    std::snprintf(entry, sizeof entry, " %s%s %.3f", illusion->GetStageName(i),
      illusion->GetStageExecuted(i) ? "" : "(cached)", illusion->GetStageSeconds(i));
    text += entry;
  }
  return text;
}
}

int main(int argc, char* argv[])
{
  int vertices = 50000, width = 1920, height = 1080, repeat = 3;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const bool more = i + 1 < argc;
    if (arg == "--vertices" && more)
    {
      vertices = std::atoi(argv[++i]);
    }
    else if (arg == "--size" && more && std::sscanf(argv[i + 1], "%dx%d", &width, &height) == 2)
    {
      ++i;
    }
    else if (arg == "--repeat" && more)
    {
      repeat = std::max(1, std::atoi(argv[++i]));
    }
    else
    {
      std::fprintf(stderr, "usage: bench-illusion-cache [--vertices N] [--size WxH] [--repeat R]\n");
      return 2;
    }
  }
  auto mesh = rap::test::MakeShape(rap::test::Shape::ScannedOrganic, vertices);
  std::printf("scanned-organic: %lld vertices, %lld triangles, %dx%d, %d repeats\n",
    static_cast<long long>(mesh->GetNumberOfPoints()),
    static_cast<long long>(mesh->GetNumberOfPolys()), width, height, repeat);
  std::vector<double> full, orbit, shading;
  for (int r = 0; r < repeat; ++r)
  {
    vtkNew<vtkCamera> camera;
    const double* b = mesh->GetBounds();
    const double centre[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
    camera->SetFocalPoint(centre);
    camera->SetPosition(centre[0], centre[1], centre[2] + 2.5 * mesh->GetLength());
    camera->SetViewAngle(30.0);
    vtkNew<vtkRAPIllusion> illusion;
    illusion->SetInputData(mesh);
    illusion->SetImageSize(width, height);
    illusion->SetUserCamera(camera);
    double t = Now();
    illusion->Update();
    full.push_back(Now() - t);
    if (*illusion->GetFailedStage())
    {
      std::fprintf(stderr, "bench-illusion-cache: %s\n", illusion->GetLastErrorText());
      return 1;
    }
    std::printf("full    %.3f s:%s\n", full.back(), Stages(illusion).c_str());
    camera->Azimuth(30.0);
    t = Now();
    illusion->Update();
    orbit.push_back(Now() - t);
    std::printf("orbit   %.3f s:%s\n", orbit.back(), Stages(illusion).c_str());
    illusion->SetShadingMode(vtkRAPMapper::GOOCH);
    t = Now();
    illusion->Update();
    shading.push_back(Now() - t);
    std::printf("shading %.3f s:%s\n", shading.back(), Stages(illusion).c_str());
  }
  const double f = Median(full), o = Median(orbit), s = Median(shading);
  std::printf("medians: full %.3f s, orbit %.3f s (full/orbit %.1f), shading %.3f s "
              "(full/shading %.1f); peak %.0f MiB\n",
    f, o, f / o, s, f / s, PeakMiB());
  return 0;
}
