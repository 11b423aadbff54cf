// bench-curvatures: vtkPrincipalCurvatures and vtkCrestLines against
// vtkCurvatures (mean curvature) on the same meshes in the same run: the
// built-in flower, triangulated, at about 100k and 1M points. Not a test: it
// never fails on time.
//
// Every vtkRAP surface filter first builds the shared rap::PolyDataMesh:
// the curvature and crest line filters its Topology level (half-edges, fans,
// face normals), the others the Full one (with intrinsic vertex frames). The
// cost of both is shown on rows of their own.
//
// vtkCurvatures is single-threaded; the vtkRAP filters run their per-vertex
// and per-face loops through vtkSMPTools (backend and threads on the first
// line of the report).
//
// The machine is shared, so its load drifts during a run. Each repetition
// therefore runs the baseline and every candidate back to back (fresh
// filters, as a pipeline's first update would), and the report gives the
// median time of each and the median of the per-repetition ratios to the
// baseline.
//
//   bench-curvatures [repetitions (default 5)] [largest size (default 1000000)]
#include "rapBenchTiming.h"
#include "rapPolyData.h"
#include "vtkCrestLines.h"
#include "vtkPrincipalCurvatures.h"
#include "vtkRAPFlowerSource.h"

#include "vtkCurvatures.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

using namespace rap::test;

namespace
{
vtkSmartPointer<vtkPolyData> Flower(long points)
{
  // (ThetaResolution - 1) * PhiResolution + 2 points, PhiResolution = 2 ThetaResolution.
  const int theta = static_cast<int>(std::lround(std::sqrt(points / 2.0)));
  vtkNew<vtkRAPFlowerSource> flower;
  flower->SetThetaResolution(theta);
  flower->SetPhiResolution(2 * theta);
  flower->SetOutputTriangles(true);
  flower->Update();
  return flower->GetOutput();
}
}

int main(int argc, char* argv[])
{
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const long largest = argc > 2 ? std::atol(argv[2]) : 1000000;
  std::printf("vtkSMPTools backend %s, %d threads; medians of %d interleaved repetitions\n",
    vtkSMPTools::GetBackend(), vtkSMPTools::GetEstimatedNumberOfThreads(), repetitions);
  std::printf("(vtkCurvatures is single-threaded; the vtkRAP rows use vtkSMPTools. For a\n"
              " one-thread comparison run with VTK_SMP_BACKEND_IN_USE=Sequential.)\n");
  for (long size : { 100000L, 1000000L })
  {
    if (size > largest)
    {
      break;
    }
    vtkSmartPointer<vtkPolyData> mesh = Flower(size);
    vtkNew<vtkPrincipalCurvatures> upstream;
    upstream->SetInputData(mesh);
    upstream->SetSmoothingIterations(2); // what vtkCrestLines uses by default
    upstream->Update();
    vtkSmartPointer<vtkPolyData> withCurvatures = upstream->GetOutput();
    long lines = 0;

    auto baseline = [&] {
      vtkNew<vtkCurvatures> filter;
      filter->SetInputData(mesh);
      filter->SetCurvatureTypeToMean();
      filter->Update();
    };
    auto principal = [&](bool derivatives, int smoothing) {
      vtkNew<vtkPrincipalCurvatures> filter;
      filter->SetInputData(mesh);
      filter->SetComputeDerivatives(derivatives);
      filter->SetSmoothingIterations(smoothing);
      filter->Update();
    };
    auto crests = [&](vtkPolyData* input) {
      vtkNew<vtkCrestLines> filter;
      filter->SetInputData(input);
      filter->Update();
      lines = filter->GetOutput()->GetNumberOfLines();
    };
    auto meshOnly = [&](rap::SurfaceMesh::BuildLevel level) {
      rap::PolyDataMesh converted;
      std::string error;
      converted.Build(mesh, error, level);
    };
    std::vector<Candidate> candidates = {
      { "rap::PolyDataMesh Topology build (inside every row below)",
        [&] { meshOnly(rap::SurfaceMesh::BuildLevel::Topology); }, {}, {} },
      { "rap::PolyDataMesh Full build (what orient/propagate use)",
        [&] { meshOnly(rap::SurfaceMesh::BuildLevel::Full); }, {}, {} },
      { "vtkPrincipalCurvatures, no derivatives", [&] { principal(false, 0); }, {}, {} },
      { "vtkPrincipalCurvatures, with derivatives (default)", [&] { principal(true, 0); }, {},
        {} },
      { "vtkPrincipalCurvatures, derivatives, 2 smoothing passes", [&] { principal(true, 2); },
        {}, {} },
      { "vtkCrestLines on vtkPrincipalCurvatures' output (on top)",
        [&] { crests(withCurvatures); }, {}, {} },
      { "vtkCrestLines alone (computes curvatures)", [&] { crests(mesh); }, {}, {} },
    };
    const std::vector<double> baseTimes = TimeInterleaved(baseline, candidates, repetitions);

    std::printf("\n%lld points, %lld triangles (%ld crest lines)\n",
      static_cast<long long>(mesh->GetNumberOfPoints()),
      static_cast<long long>(mesh->GetNumberOfPolys()), lines);
    PrintTimes("vtkCurvatures (mean curvature)", baseTimes, candidates);
  }
  return 0;
}
