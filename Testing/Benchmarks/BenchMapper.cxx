// Frame time of vtkRAPMapper against vtkOpenGLPolyDataMapper on the same mesh
// and window (not a test). Usage: bench-mapper [frames] [width height]
//
// Meshes: torus grids of about 100k and 1M triangles. The RAP mapper gets
// per-corner RAP coordinates (continuous, as vtkRAPOrient writes away from
// cuts) so that it shares vertices where it can; the plain mapper gets the
// same points and normals. Each frame turns the camera a little; the time is
// the median over frames of Render() + glFinish, after one warm-up frame
// (whose time, the upload, is reported separately).
#include "vtkMath.h"
#include "rapOffscreenWindow.h"
#include "vtkRAPMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{
const double kPi = vtkMath::Pi();

vtkSmartPointer<vtkPolyData> Torus(int nu, int nv)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  const double R = 1.0, r = 0.4;
  for (int i = 0; i < nu; ++i)
  {
    const double u = 2.0 * kPi * i / nu;
    for (int j = 0; j < nv; ++j)
    {
      const double v = 2.0 * kPi * j / nv;
      points->InsertNextPoint((R + r * std::cos(v)) * std::cos(u),
        (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
      normals->InsertNextTuple3(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
    }
  }
  vtkNew<vtkCellArray> tris;
  vtkNew<vtkFloatArray> corners;
  corners->SetName("RAPCornerCoordinates");
  corners->SetNumberOfComponents(6);
  // About 40 tiles around the big circle, 16 around the small one.
  const double su = 40.0 / nu, sv = 16.0 / nv;
  auto id = [&](int i, int j) -> vtkIdType { return (i % nu) * nv + (j % nv); };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const vtkIdType a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      const vtkIdType t0[3] = { a, b, c }, t1[3] = { a, c, d };
      tris->InsertNextCell(3, t0);
      tris->InsertNextCell(3, t1);
      const float c0[6] = { float(i * su), float(j * sv), float((i + 1) * su), float(j * sv),
        float((i + 1) * su), float((j + 1) * sv) };
      const float c1[6] = { float(i * su), float(j * sv), float((i + 1) * su),
        float((j + 1) * sv), float(i * su), float((j + 1) * sv) };
      corners->InsertNextTypedTuple(c0);
      corners->InsertNextTypedTuple(c1);
    }
  }
  poly->SetPoints(points);
  poly->SetPolys(tris);
  poly->GetPointData()->SetNormals(normals);
  poly->GetCellData()->AddArray(corners);
  return poly;
}

struct Timing
{
  double First;
  double Median;
};

Timing TimeFrames(vtkRenderWindow* window, vtkRenderer* renderer, int frames)
{
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  auto now = [] { return std::chrono::steady_clock::now(); };
  renderer->ResetCamera();
  auto t0 = now();
  window->Render();
  gl->WaitForCompletion();
  const double first = std::chrono::duration<double>(now() - t0).count();
  std::vector<double> times;
  for (int f = 0; f < frames; ++f)
  {
    renderer->GetActiveCamera()->Azimuth(360.0 / frames);
    t0 = now();
    window->Render();
    gl->WaitForCompletion();
    times.push_back(std::chrono::duration<double>(now() - t0).count());
  }
  std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
  return { first, times[times.size() / 2] };
}
}

int main(int argc, char* argv[])
{
  const int frames = argc > 1 ? std::atoi(argv[1]) : 15;
  const int width = argc > 3 ? std::atoi(argv[2]) : 1920;
  const int height = argc > 3 ? std::atoi(argv[3]) : 1080;
  std::string error;
  vtkSmartPointer<vtkRenderWindow> window = rap::NewOffscreenRenderWindow(error);
  if (!window)
  {
    std::fprintf(stderr, "bench-mapper: %s\n", error.c_str());
    return 1;
  }
  window->SetSize(width, height);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.5, 0.5, 0.5);
  window->AddRenderer(renderer);
  vtkNew<vtkActor> actor;
  actor->GetProperty()->SetSpecular(0.0);
  renderer->AddActor(actor);

  std::printf("window %dx%d, %d frames per mapper, median frame time (Render + glFinish)\n",
    width, height, frames);
  std::printf("%10s %12s %12s %8s %12s %12s %12s\n", "triangles", "plain ms", "RAP ms", "ratio",
    "RAP points", "plain first", "RAP first");
  for (const auto& size : { std::make_pair(250, 200), std::make_pair(790, 633) })
  {
    vtkSmartPointer<vtkPolyData> mesh = Torus(size.first, size.second);
    vtkNew<vtkPolyDataMapper> plain;
    plain->SetInputData(mesh);
    plain->ScalarVisibilityOff();
    vtkNew<vtkRAPMapper> rapMapper;
    rapMapper->SetInputData(mesh);
    // Alternate the two mappers a few times so drift hits both alike.
    std::vector<double> plainTimes, rapTimes;
    double plainFirst = 0.0, rapFirst = 0.0;
    for (int round = 0; round < 3; ++round)
    {
      actor->SetMapper(plain);
      const Timing p = TimeFrames(window, renderer, frames);
      actor->SetMapper(rapMapper);
      const Timing r = TimeFrames(window, renderer, frames);
      plainTimes.push_back(p.Median);
      rapTimes.push_back(r.Median);
      if (round == 0)
      {
        plainFirst = p.First;
        rapFirst = r.First;
      }
    }
    std::sort(plainTimes.begin(), plainTimes.end());
    std::sort(rapTimes.begin(), rapTimes.end());
    const double pm = plainTimes[1] * 1e3, rm = rapTimes[1] * 1e3;
    std::printf("%10lld %12.1f %12.1f %8.2f %12lld %12.2f %12.2f\n",
      static_cast<long long>(mesh->GetNumberOfPolys()), pm, rm, rm / pm,
      static_cast<long long>(rapMapper->GetNumberOfRenderedPoints()), plainFirst, rapFirst);
    actor->SetMapper(nullptr);
    plain->ReleaseGraphicsResources(window);
    rapMapper->ReleaseGraphicsResources(window);
  }
  return 0;
}
