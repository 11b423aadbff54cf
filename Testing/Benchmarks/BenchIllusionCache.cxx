// bench-illusion-cache: what vtkRAPIllusion's cached chain saves. On a
// generated scanned-organic surface (bumpy, noisy, Loop-subdivided, hundreds
// of crest lines) it times, in one process:
//  - full: a fresh vtkRAPIllusion's Update (every stage, the window made);
//  - orbit: the same object updated after its UserCamera turned 30 degrees
//    about the focal point (the view-dependent stages: view, flow
//    adjustment, render, enhancements);
//  - shading: the same object updated after only ShadingMode changed (the
//    render and the enhancements);
//  - stop: vtkRAPInteractiveView's camera-stop update (UpdatePicture) after
//    its renderer's camera turned 30 degrees: the same view-dependent stages,
//    the picture's upload as the window's background and the window's render;
//  - edit: vtkRAPInteractiveView's curve edits in curve mode, from the call
//    to the picture in the window: a crest line removed (RemoveCurve) and a
//    curve drawn across the surface finished (FinishCurve; its two clicks,
//    AddCurvePoint, are not timed): the propagation (its mesh kept), the
//    orientation, the view-dependent stages, the upload and the window's
//    render, and the curve overlay made for the new picture; alternately, so
//    that the number of curves stays;
//  - snap: what the edited curves' surface locations (SurfaceEdge arrays,
//    kept through the edits) save the propagation: a vtkTensorFieldPropagate
//    with its mesh kept, given the view's edited curves with the arrays and
//    without them (every point searched for), alternately; its CurveSeconds
//    and its located segments;
//  - plain: one render of the same mesh with a plain vtkPolyDataMapper in a
//    window of the same size (the camera turned 3 degrees before each, and
//    one pixel read back so that the render has finished), the baseline of
//    the orbit and stop ratios;
// with the medians over --repeat runs (plain: 10 renders per run), each
// cached update's ratio to the full one, the orbit's and the stop's ratio to
// the plain render, the edits' ratio to the full update, the stages that
// executed in each, and the peak memory
// (ru_maxrss). Not a test: nothing fails on a number.
//
// Usage: bench-illusion-cache [--vertices N] [--size WxH] [--repeat R]
//   defaults: 50000 vertices (about 100k triangles), 1920x1080, 3 repeats.
//   Needs an X display (xvfb-run) like the illusion itself.
#include "rapTestIllusion.h"
#include "rapTestShapes.h"
#include "vtkRAPIllusion.h"
#include "vtkRAPInteractiveView.h"
#include "vtkRAPMapper.h"
#include "vtkTensorFieldPropagate.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"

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
  const double* b = mesh->GetBounds();
  const double centre[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  auto placeCamera = [&](vtkCamera* camera) {
    camera->SetFocalPoint(centre);
    camera->SetPosition(centre[0], centre[1], centre[2] + 2.5 * mesh->GetLength());
    camera->SetViewAngle(30.0);
  };

  // The baseline: a plain mapper's render of the mesh at the same size.
  std::vector<double> plain;
  vtkNew<vtkRenderWindow> plainWindow;
  plainWindow->SetOffScreenRendering(1);
  plainWindow->SetSize(width, height);
  vtkNew<vtkRenderer> plainRenderer;
  plainWindow->AddRenderer(plainRenderer);
  vtkNew<vtkPolyDataMapper> plainMapper;
  plainMapper->SetInputData(mesh);
  vtkNew<vtkActor> plainActor;
  plainActor->SetMapper(plainMapper);
  plainRenderer->AddActor(plainActor);
  placeCamera(plainRenderer->GetActiveCamera());
  plainRenderer->ResetCameraClippingRange();
  vtkNew<vtkUnsignedCharArray> pixel;
  plainWindow->Render(); // uploads the mesh: not timed
  for (int k = 0; k < 10 * repeat; ++k)
  {
    plainRenderer->GetActiveCamera()->Azimuth(3.0);
    const double t = Now();
    plainWindow->Render();
    plainWindow->GetPixelData(0, 0, 0, 0, 0, pixel, 0);
    plain.push_back(Now() - t);
  }
  std::printf("plain   %.4f s (median of %d renders)\n", Median(plain), 10 * repeat);

  std::vector<double> full, orbit, shading, stop, removeEdit, drawEdit, snapLocated, snapSearched;
  vtkIdType locatedSegments = 0, segments = 0;
  for (int r = 0; r < repeat; ++r)
  {
    vtkNew<vtkCamera> camera;
    placeCamera(camera);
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
  // The interactive view's camera stop, in a window of the same size.
  {
    rap::test::InteractiveWindow live;
    live.Window->SetOffScreenRendering(1);
    live.Open(width, height);
    vtkRAPInteractiveView* view = live.View;
    view->GetIllusion()->SetInputData(mesh);
    if (!view->Initialize())
    {
      std::fprintf(stderr, "bench-illusion-cache: %s\n", view->GetStatusText());
      return 1;
    }
    for (int r = 0; r < repeat; ++r)
    {
      view->GetRenderer()->GetActiveCamera()->Azimuth(30.0);
      const double t = Now();
      view->UpdatePicture();
      stop.push_back(Now() - t);
      std::printf("stop    %.3f s:%s\n", stop.back(), Stages(view->GetIllusion()).c_str());
    }
    // Curve edits: the crest lines are the edited curves.
    view->SetCurveMode(true);
    const int* size = view->GetRenderer()->GetSize();
    for (int r = 0; r < repeat; ++r)
    {
      const vtkIdType curves = view->GetCurves()->GetNumberOfLines();
      double t = Now();
      const bool removed = view->RemoveCurve(curves / 2);
      removeEdit.push_back(Now() - t);
      std::printf("remove  %.3f s:%s\n", removeEdit.back(), Stages(view->GetIllusion()).c_str());
      if (!removed || !view->GetShowingPicture())
      {
        std::fprintf(stderr, "bench-illusion-cache: remove: %s\n", view->GetStatusText());
        return 1;
      }
      // A curve across the middle of the window, on the surface.
      bool drawn = true;
      for (double x : { 0.4, 0.5, 0.6 })
      {
        drawn = view->AddCurvePoint(x * size[0], (0.4 + 0.2 * x) * size[1]) && drawn;
      }
      t = Now();
      drawn = drawn && view->FinishCurve();
      drawEdit.push_back(Now() - t);
      std::printf("draw    %.3f s:%s\n", drawEdit.back(), Stages(view->GetIllusion()).c_str());
      if (!drawn || !view->GetShowingPicture() ||
        view->GetCurves()->GetNumberOfLines() != curves)
      {
        std::fprintf(stderr, "bench-illusion-cache: draw: %s\n", view->GetStatusText());
        return 1;
      }
    }
    // The propagation's curve placement with and without the locations.
    vtkNew<vtkPolyData> located, bare;
    located->DeepCopy(view->GetCurves());
    bare->ShallowCopy(located);
    bare->GetPointData()->Initialize(); // the points alone (its own point data)
    vtkNew<vtkTensorFieldPropagate> propagate;
    propagate->SetInputData(mesh);
    propagate->SetCurvesData(located);
    propagate->Update(); // builds the mesh structures: not timed
    for (int r = 0; r < repeat; ++r)
    {
      for (vtkPolyData* curves : { bare.Get(), located.Get() })
      {
        propagate->SetCurvesData(curves);
        propagate->Update();
        (curves == bare ? snapSearched : snapLocated).push_back(propagate->GetCurveSeconds());
        if (curves == located)
        {
          locatedSegments = propagate->GetNumberOfLocatedCurveSegments();
          segments = propagate->GetNumberOfCurveSegments();
        }
      }
    }
  }
  const double f = Median(full), o = Median(orbit), s = Median(shading), p = Median(plain),
               v = Median(stop);
  std::printf("medians: full %.3f s, orbit %.3f s (full/orbit %.1f), shading %.3f s "
              "(full/shading %.1f); peak %.0f MiB\n",
    f, o, f / o, s, f / s, PeakMiB());
  std::printf("camera stop: orbit/plain %.1f, stop/plain %.1f (plain render %.4f s, "
              "stop %.3f s)\n",
    o / p, v / p, p, v);
  const double re = Median(removeEdit), de = Median(drawEdit);
  std::printf("curve edit to picture: remove %.3f s (remove/full %.2f), draw %.3f s "
              "(draw/full %.2f)\n",
    re, re / f, de, de / f);
  std::printf("propagate's curve placement (%lld of %lld segments located): with the locations "
              "%.4f s, without %.4f s (%.1fx)\n",
    static_cast<long long>(locatedSegments),
    static_cast<long long>(segments),
    Median(snapLocated),
    Median(snapSearched),
    Median(snapSearched) / std::max(Median(snapLocated), 1e-9));
  return 0;
}
