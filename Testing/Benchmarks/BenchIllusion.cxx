// bench-illusion: the default chain of rap-illusion (crest lines ->
// vtkTensorFieldPropagate -> vtkRAPOrient -> vtkFlowAdjust -> render) on
// generated shapes that look like users' meshes, not on analytic surfaces.
// Per shape it prints what the picture achieves and what each stage costs:
//  - opposite: share of the visible salient-curve length whose two sides move
//    opposite ways on screen (over 120 degrees apart), with the flow
//    adjustment and without it (the same view), and the share moving the
//    same way (under 60 degrees);
//  - regions (vtkRAPOrient's), grey: share of the visible surface's pixels
//    without a pattern;
//  - each stage's wall time and its ratio to the propagate stage of the same
//    run (the baseline).
// Not a test: nothing fails on a number.
//
// Usage: bench-illusion [--size WxH] [--vertices N] [--shape NAME] [--write DIR]
//   --write DIR also writes DIR/NAME.png (the picture), DIR/NAME.vtp (the
//   processed mesh) and DIR/NAME-input.vtp (the shape as generated).
#include "rapTestShapes.h"
#include "vtkRAPIllusion.h"

#include "vtkImageData.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataWriter.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

int main(int argc, char* argv[])
{
  int width = 1920, height = 1080, vertices = 20000;
  std::string only, write;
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
    else
    {
      std::fprintf(stderr,
        "usage: bench-illusion [--size WxH] [--vertices N] [--shape NAME] [--write DIR]\n");
      return 2;
    }
  }
  std::printf("%-14s %8s %6s %7s %9s %9s %8s %6s | %s\n", "shape", "vertices", "curves",
    "regions", "opposite", "unadjust", "aligned", "grey",
    "stage seconds (ratio to propagate)");
  for (rap::test::Shape shape : rap::test::AllShapes())
  {
    const char* name = rap::test::ShapeName(shape);
    if (!only.empty() && only != name)
    {
      continue;
    }
    vtkSmartPointer<vtkPolyData> mesh = rap::test::MakeShape(shape, vertices);
    vtkNew<vtkRAPIllusion> illusion;
    illusion->SetInputData(mesh);
    illusion->SetImageSize(width, height);
    const auto start = std::chrono::steady_clock::now();
    illusion->Update();
    const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (illusion->GetLastErrorText()[0] != '\0')
    {
      std::printf("%-14s failed: %s\n", name, illusion->GetLastErrorText());
      continue;
    }
    std::map<std::string, double> seconds;
    for (int s = 0; s < illusion->GetNumberOfStages(); ++s)
    {
      seconds[illusion->GetStageName(s)] += illusion->GetStageSeconds(s);
    }
    const double propagate = seconds["propagate"];
    std::printf("%-14s %8lld %6lld %7d %9.3f %9.3f %8.3f %6.3f |", name,
      static_cast<long long>(mesh->GetNumberOfPoints()),
      static_cast<long long>(illusion->GetNumberOfCurves()), illusion->GetNumberOfRegions(),
      illusion->GetOppositeShare(), illusion->GetUnadjustedOppositeShare(),
      illusion->GetAlignedShare(), illusion->GetNeutralShare());
    for (const char* stage : { "crest lines", "propagate", "orient", "flow adjust", "render",
           "enhance" })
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
