// bench-image: the public image filters at 1920 x 1080 against
// vtkImageGaussianSmooth in the same run. Not a test: it never fails on time.
//
// The field is a planar flow of eight vortices (3-component float vectors);
// the noise is a 1920 x 1080 float image of uniform noise. The baseline is
// one vtkImageGaussianSmooth pass (2D, both axes) over that noise image with a
// kernel of 2 L + 1 samples, the length of vtkImageLIC's kernel (HalfLength L);
// vtkImageLIC convolves the same noise along the field. The other rows are
// absolute times with the same ratio for reference: vtkImageRAPTexture on the
// vectors and on the same field as a line field (9-component tensors, with the
// brick sign tree), fresh filters each time (the pattern tiles rasterised
// again, as a pipeline's first update would), and the picture filters
// (vtkImageRAPLICBlend, vtkImageBackgroundFlow on a disk, vtkImageGoochTone,
// vtkImageDepthUnsharpMask).
//
// The machine is shared, so its load drifts during a run. Each repetition
// runs the baseline and every candidate back to back, and the report gives the
// median time of each and the median of the per-repetition ratios.
//
//   bench-image [repetitions (default 5)] [half length L (default 10)]
#include "rapBenchTiming.h"
#include "vtkImageBackgroundFlow.h"
#include "vtkImageDepthUnsharpMask.h"
#include "vtkImageGoochTone.h"
#include "vtkImageLIC.h"
#include "vtkImageRAPLICBlend.h"
#include "vtkImageRAPTexture.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageGaussianSmooth.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

using namespace rap::test;

namespace
{
constexpr int kWidth = 1920, kHeight = 1080;

/** kWidth x kHeight points with one array of the given components from f(x, y, tuple). */
vtkSmartPointer<vtkImageData> Image(
  int components, int type, const std::function<void(int, int, double*)>& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(kWidth, kHeight, 1);
  image->AllocateScalars(type, components);
  vtkDataArray* values = image->GetPointData()->GetScalars();
  values->SetName("Values");
  std::vector<double> tuple(components);
  for (int y = 0; y < kHeight; ++y)
  {
    for (int x = 0; x < kWidth; ++x)
    {
      f(x, y, tuple.data());
      values->SetTuple(static_cast<vtkIdType>(y) * kWidth + x, tuple.data());
    }
  }
  return image;
}

/** Eight alternating vortices in two rows: a vortex-street-like planar flow. */
void Vortices(int x, int y, double* v)
{
  v[0] = 1.0;
  v[1] = v[2] = 0.0;
  for (int k = 0; k < 8; ++k)
  {
    const double cx = 120.0 + 240.0 * k, cy = k % 2 ? 380.0 : 700.0, s = k % 2 ? 1.0 : -1.0;
    const double dx = x - cx, dy = y - cy, r2 = dx * dx + dy * dy + 400.0;
    v[0] += s * -dy * 150.0 / r2;
    v[1] += s * dx * 150.0 / r2;
  }
}

/** The filters read the field from the "Values" array. */
void UseValues(vtkAlgorithm* filter)
{
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Values");
}

/** The images the filters read: the field as vectors and as tensors, noise, a picture of a disk. */
struct Inputs
{
  vtkSmartPointer<vtkImageData> Vectors, Tensors, Noise, Picture, Mask, Depth, Direction;
  vtkSmartPointer<vtkImageData> Texture, LIC; ///< the blend's and the tone step's inputs
};

Inputs MakeInputs()
{
  Inputs in;
  in.Vectors = Image(3, VTK_FLOAT, Vortices);
  in.Tensors = Image(9, VTK_FLOAT, [](int x, int y, double* t) {
    double v[3];
    Vortices(x, y, v);
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        t[3 * i + j] = v[i] * v[j];
      }
    }
  });
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  in.Noise = Image(1, VTK_FLOAT, [&](int, int, double* n) { n[0] = uni(rng); });
  auto inDisk = [](int x, int y) { return std::hypot(x - 960.0, y - 540.0) < 400.0; };
  in.Picture = Image(3, VTK_UNSIGNED_CHAR,
    [&](int x, int y, double* c) { c[0] = c[1] = c[2] = inDisk(x, y) ? 200.0 : 128.0; });
  in.Mask = Image(
    1, VTK_UNSIGNED_CHAR, [&](int x, int y, double* m) { m[0] = inDisk(x, y) ? 255.0 : 0.0; });
  in.Depth = Image(1, VTK_FLOAT, [&](int x, int y, double* d) { d[0] = inDisk(x, y) ? 0.5 : 1.0; });
  in.Direction = Image(2, VTK_FLOAT, [&](int x, int y, double* d) {
    const double dx = x - 960.0, dy = y - 540.0, r = std::hypot(dx, dy);
    d[0] = inDisk(x, y) && r > 0 ? -dy / r : 0.0;
    d[1] = inDisk(x, y) && r > 0 ? dx / r : 0.0;
  });
  vtkNew<vtkImageRAPTexture> texture;
  texture->SetInputData(in.Vectors);
  UseValues(texture);
  texture->Update();
  in.Texture = texture->GetOutput();
  vtkNew<vtkImageLIC> lic;
  lic->SetInputData(in.Vectors);
  UseValues(lic);
  lic->Update();
  in.LIC = lic->GetOutput();
  return in;
}

/** The timed filters, fresh each run (as a pipeline's first update would be). */
std::vector<Candidate> Candidates(const Inputs& in, int half)
{
  auto texture = [](vtkImageData* field) {
    vtkNew<vtkImageRAPTexture> filter;
    filter->SetInputData(field);
    UseValues(filter);
    filter->Update();
  };
  return {
    { "vtkImageLIC (the same noise on port 1)",
      [&in, half] {
        vtkNew<vtkImageLIC> lic;
        lic->SetInputData(in.Vectors);
        UseValues(lic);
        lic->SetNoiseData(in.Noise);
        lic->SetHalfLength(half);
        lic->Update();
      },
      {}, {} },
    { "vtkImageRAPTexture, vectors", [&in, texture] { texture(in.Vectors); }, {}, {} },
    { "vtkImageRAPTexture, line field (9-component tensors)",
      [&in, texture] { texture(in.Tensors); }, {}, {} },
    { "vtkImageRAPLICBlend",
      [&in] {
        vtkNew<vtkImageRAPLICBlend> blend;
        blend->SetInputData(0, in.Texture);
        blend->SetInputData(1, in.LIC);
        blend->Update();
      },
      {}, {} },
    { "vtkImageBackgroundFlow (disk, Coarsening 8)",
      [&in] {
        vtkNew<vtkImageBackgroundFlow> flow;
        flow->SetInputData(0, in.Picture);
        flow->SetInputData(1, in.Mask);
        flow->SetInputData(2, in.Direction);
        flow->Update();
      },
      {}, {} },
    { "vtkImageGoochTone (RGB, colour classification)",
      [&in] {
        vtkNew<vtkImageGoochTone> gooch;
        gooch->SetInputData(0, in.Texture);
        gooch->SetInputData(1, in.LIC);
        gooch->Update();
      },
      {}, {} },
    { "vtkImageDepthUnsharpMask (sigma 12)",
      [&in] {
        vtkNew<vtkImageDepthUnsharpMask> unsharp;
        unsharp->SetInputData(0, in.Picture);
        unsharp->SetInputData(1, in.Depth);
        unsharp->Update();
      },
      {}, {} },
  };
}
}

int main(int argc, char* argv[])
{
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const int half = argc > 2 ? std::max(1, std::atoi(argv[2])) : 10;
  std::printf(
    "vtkSMPTools backend %s, %d threads; %d x %d; medians of %d interleaved repetitions\n",
    vtkSMPTools::GetBackend(), vtkSMPTools::GetEstimatedNumberOfThreads(), kWidth, kHeight,
    repetitions);
  const Inputs in = MakeInputs();
  auto baseline = [&] {
    vtkNew<vtkImageGaussianSmooth> smooth;
    smooth->SetInputData(in.Noise);
    smooth->SetDimensionality(2);
    // Kernel radius floor(sigma * factor) = L: 2 L + 1 samples along each axis.
    smooth->SetStandardDeviations(half / 3.0, half / 3.0);
    smooth->SetRadiusFactors(3.0 + 1e-6, 3.0 + 1e-6);
    smooth->Update();
  };
  std::vector<Candidate> candidates = Candidates(in, half);
  const std::vector<double> baseTimes = TimeInterleaved(baseline, candidates, repetitions);
  PrintTimes(
    "vtkImageGaussianSmooth, 2D, kernel " + std::to_string(2 * half + 1), baseTimes, candidates);
  return 0;
}
