#include "vtkRAPIllusion.h"

#include "vtkRAPArrays.h"
#include "vtkRAPMapper.h"
#include "vtkCrestLines.h"
#include "vtkFlowAdjust.h"
#include "vtkPrincipalCurvatures.h"
#include "vtkTensorFieldPropagate.h"
#include "vtkRAPOrient.h"
#include "vtkImageBackgroundFlow.h"
#include "vtkImageDepthUnsharpMask.h"
#include "vtkImageLIC.h"
#include "vtkImageRAPLICBlend.h"
#include "vtkRAPPatternSource.h"

#include "vtkActor.h"
#include "vtkAdaptiveSubdivisionFilter.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkPolyDataMapper.h"
#include "vtkUnsignedCharArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTimerLog.h"
#include "vtkWindowToImageFilter.h"

#include "vtkExecutive.h"
#include "vtkTriangleFilter.h"
#include "vtkPoints.h"
#include "vtkCellArray.h"
#include "vtkIdList.h"

#include "rapItemBuffer.h"
#include "rapMessageObserver.h"
#include "rapOffscreenWindow.h"
#include "rapOpposition.h"
#include "rapPointNormals.h"
#include "rapPolyData.h"
#include "rapViewSelection.h"

#include <vtksys/SystemInformation.hxx>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <future>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkRAPIllusion);

namespace
{
vtkSmartPointer<vtkImageData> GrabRGB(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff(); // the caller has just rendered the frame
  grab->Update();
  // The filter goes with this function: share its pixels, do not copy them.
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(grab->GetOutput());
  return image;
}

// A double-precision copy of points (none for nullptr), each point p (its
// index i) changed by map(i, p).
template <typename Map>
vtkSmartPointer<vtkPoints> MapPoints(vtkPoints* in, Map map)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  const vtkIdType n = in ? in->GetNumberOfPoints() : 0;
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    in->GetPoint(i, p);
    map(i, p);
    points->SetPoint(i, p);
  }
  return points;
}

// Where the chain runs (see the class description): the user's coordinates,
// or, for a surface too small, too large or too far from the origin for float
// rendering and the cores' tolerances, a unit box around the origin.
struct ChainFrame
{
  double Centre[3] = { 0.0, 0.0, 0.0 };
  double Scale = 1.0;             // chain = (user - Centre) / Scale
  double SurfaceCentre[3] = { 0.0, 0.0, 0.0 }; // in chain coordinates
  std::vector<char> Used;         // the input's points that a polygon uses

  bool Fit(vtkPolyData* input, std::string& error)
  {
    this->Used = rap::SurfacePoints(input);
    double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
    double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      double p[3];
      input->GetPoint(i, p);
      for (int k = 0; k < 3 && this->Used[i]; ++k)
      {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    }
    double extent = 0.0, offset = 0.0, centre[3];
    for (int k = 0; k < 3; ++k)
    {
      centre[k] = 0.5 * lo[k] + 0.5 * hi[k]; // no overflow near VTK_DOUBLE_MAX
      extent = std::max(extent, 0.5 * hi[k] - 0.5 * lo[k]);
      offset = std::max(offset, std::abs(centre[k]));
    }
    extent *= 2.0;
    if (!(extent > 0.0) || !std::isfinite(extent))
    {
      error = extent > 0.0
        ? "the surface is too large: its bounding box overflows double precision"
        : "the surface has no extent: all its points coincide";
      return false;
    }
    if (extent < 1e-4 || extent > 1e4 || offset > 1e4 * extent)
    {
      std::copy(centre, centre + 3, this->Centre);
      this->Scale = extent;
    }
    for (int k = 0; k < 3; ++k)
    {
      this->SurfaceCentre[k] = (centre[k] - this->Centre[k]) / this->Scale;
    }
    return true;
  }

  // Points in chain coordinates back in the user's.
  vtkSmartPointer<vtkPoints> ToUser(vtkPoints* chain) const
  {
    return MapPoints(chain, [this](vtkIdType, double p[3]) {
      for (int k = 0; k < 3; ++k)
      {
        p[k] = p[k] * this->Scale + this->Centre[k];
      }
    });
  }

  // A shallow copy of data in chain coordinates; for the surface, points no
  // polygon uses go to its centre, and strips become triangles.
  vtkSmartPointer<vtkPolyData> Apply(vtkPolyData* data, bool surface) const
  {
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->ShallowCopy(data);
    if (surface && data->GetNumberOfStrips() > 0)
    {
      // vtkRAPOrient gives each cell one tile direction: a strip's many
      // triangles need their own.
      vtkNew<vtkTriangleFilter> triangles;
      triangles->SetInputData(data);
      triangles->Update();
      copy->ShallowCopy(triangles->GetOutput());
    }
    copy->SetPoints(MapPoints(data->GetPoints(), [this, surface](vtkIdType i, double p[3]) {
      for (int k = 0; k < 3; ++k)
      {
        p[k] = surface && !this->Used[i] ? this->SurfaceCentre[k]
                                         : (p[k] - this->Centre[k]) / this->Scale;
      }
    }));
    return copy;
  }
};

// Replace mesh's array name by a copy scaled by factor (curvatures back to
// the user's units).
void ScaleArray(vtkPolyData* mesh, const char* name, double factor)
{
  vtkDataArray* array = name ? mesh->GetPointData()->GetArray(name) : nullptr;
  if (!array || factor == 1.0)
  {
    return;
  }
  vtkSmartPointer<vtkDataArray> scaled = vtkSmartPointer<vtkDataArray>::Take(array->NewInstance());
  scaled->DeepCopy(array);
  for (vtkIdType i = 0; i < scaled->GetNumberOfValues(); ++i)
  {
    const vtkIdType t = i / scaled->GetNumberOfComponents();
    const int c = static_cast<int>(i % scaled->GetNumberOfComponents());
    scaled->SetComponent(t, c, scaled->GetComponent(t, c) * factor);
  }
  mesh->GetPointData()->AddArray(scaled);
}

// The motion pass's picture (encoded as RenderMotionImage draws it) decoded:
// each pixel's unit direction and the surface mask, as an image.
vtkSmartPointer<vtkImageData> DecodeMotionImage(vtkImageData* flowImage, int w, int h)
{
  const vtkIdType pixels = static_cast<vtkIdType>(w) * h;
  vtkNew<vtkFloatArray> direction;
  direction->SetName("Direction");
  direction->SetNumberOfComponents(2);
  direction->SetNumberOfTuples(pixels);
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetName("Mask");
  mask->SetNumberOfTuples(pixels);
  const unsigned char* f = static_cast<unsigned char*>(flowImage->GetScalarPointer());
  float* directionOut = direction->GetPointer(0);
  unsigned char* maskOut = mask->GetPointer(0);
  rap::SMPFor(h, [&](int firstRow, int lastRow) {
    for (vtkIdType i = static_cast<vtkIdType>(firstRow) * w;
         i < static_cast<vtkIdType>(lastRow) * w;
         ++i)
    {
      const unsigned char* px = f + 3 * i;
      const bool surface = px[2] > 250;
      maskOut[i] = surface ? 255 : 0;
      float d[2] = { px[0] / 127.5f - 1.0f, px[1] / 127.5f - 1.0f };
      const float len = std::hypot(d[0], d[1]);
      const float unit = surface && len > 0.2f ? 1.0f / len : 0.0f;
      directionOut[2 * i] = d[0] * unit;
      directionOut[2 * i + 1] = d[1] * unit;
    }
  });
  vtkNew<vtkImageData> motion;
  motion->SetDimensions(w, h, 1);
  motion->GetPointData()->AddArray(direction);
  motion->GetPointData()->SetScalars(mask);
  return vtkSmartPointer<vtkImageData>(motion);
}

// Summed polygon side lengths (each side of each polygon) and the polygon
// kinds of a mesh, for vtkRAPIllusion::RefineCoarseMesh.
struct MeshEdgeStats
{
  vtkPolyData* Input = nullptr; // what they were counted on (not owned)
  vtkMTimeType Time = 0;
  double Length = 0.0;
  vtkIdType Edges = 0, Triangles = 0, Quads = 0;

  // Counted again only for a new input (or a modified one).
  void Update(vtkPolyData* input)
  {
    if (this->Input == input && this->Time == input->GetMTime())
    {
      return;
    }
    *this = MeshEdgeStats();
    this->Input = input;
    this->Time = input->GetMTime();
    vtkCellArray* polys = input->GetPolys();
    vtkNew<vtkIdList> cell;
    for (polys->InitTraversal(); polys->GetNextCell(cell);)
    {
      this->Triangles += cell->GetNumberOfIds() == 3;
      this->Quads += cell->GetNumberOfIds() == 4;
      for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
      {
        double a[3], b[3];
        input->GetPoint(cell->GetId(k), a);
        input->GetPoint(cell->GetId((k + 1) % cell->GetNumberOfIds()), b);
        this->Length += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
        ++this->Edges;
      }
    }
  }
};

std::string Gigabytes(double bytes)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.1f GB", bytes / 1e9);
  return text;
}
}

// What the chain keeps between updates (see "Cached chain" in the class
// description): its input in the chain's frame, the stage filters with their
// outputs, the automatic view's choice and the offscreen render objects.
struct vtkRAPIllusion::vtkInternals
{
  // The chain's input and the user's curves, in the chain's frame, and what
  // they were made from (object and modification time).
  vtkPolyData* SourceInput = nullptr;
  vtkMTimeType SourceInputTime = 0;
  vtkPolyData* SourceCurves = nullptr;
  vtkMTimeType SourceCurvesTime = 0;
  ChainFrame Frame;
  vtkSmartPointer<vtkPolyData> Input;
  vtkSmartPointer<vtkPolyData> Curves;
  // The salient curves of the last update (chain frame), and their copy in
  // the user's frame (GetSalientCurves) with the time it was made.
  vtkSmartPointer<vtkPolyData> UsedCurves;
  vtkSmartPointer<vtkPolyData> UserCurves;
  vtkPolyData* UserCurvesSource = nullptr;
  vtkMTimeType UserCurvesTime = 0;
  // The surface as the view choice sees it, and the automatic view's choice
  // with what it was chosen for.
  rap::ViewScene Scene;
  bool HaveAutoView = false;
  vtkPolyData* AutoViewCurves = nullptr;
  vtkMTimeType AutoViewCurvesTime = 0;
  rap::ViewDirection AutoView;
  // The automatic view being chosen on a thread of its own (it reads Scene,
  // which must outlive it and not change meanwhile), and its curves.
  std::future<rap::ViewDirection> PendingView;
  vtkPolyData* PendingViewCurves = nullptr;
  vtkMTimeType PendingViewCurvesTime = 0;
  // The stages, and each one's warnings from its last execution.
  vtkNew<vtkPrincipalCurvatures> Curvatures;
  vtkNew<vtkCrestLines> Crest;
  MeshEdgeStats EdgeStats; // of the chain's input, for the refine decision
  vtkNew<vtkTriangleFilter> RefineTriangles;
  vtkNew<vtkAdaptiveSubdivisionFilter> Refine;
  bool Refined = false; // whether the last update tiled Refine's output
  // The curves without their mesh locations (they name the given mesh's
  // edges, which the refined copy splits), remade when the curves change.
  vtkNew<vtkPolyData> RefineCurves;
  vtkPolyData* RefineCurvesSource = nullptr;
  vtkMTimeType RefineCurvesTime = 0;
  vtkNew<vtkTensorFieldPropagate> Propagate;
  vtkNew<vtkRAPOrient> Orient;
  bool HaveTiles = false;
  vtkNew<vtkFlowAdjust> Adjust;
  vtkNew<vtkCamera> AdjustCamera; // changed only when the view changes
  std::vector<std::pair<std::string, std::string>> StageWarnings;
  // Rendering; the window last, so that it is released first.
  vtkNew<vtkRAPMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindow> Window;
  // The last frame's depth buffer, as CheckCoverage read it, for Enhance.
  vtkNew<vtkFloatArray> Depth;
  // Enhance's second pass (the motion directions as colours) for the mesh it
  // was made for, in a window of its own without multisampling (a pixel is
  // one face's colour, not a blend of the silhouette's samples, and
  // llvmpipe draws it in a fraction of the picture's time), sharing the
  // picture's camera; and the enhancement filters.
  vtkNew<vtkRenderer> MotionRenderer;
  vtkNew<vtkActor> MotionActor;
  vtkNew<vtkPolyDataMapper> MotionMapper;
  vtkSmartPointer<vtkRenderWindow> MotionWindow;
  vtkNew<vtkPolyData> MotionPass;
  vtkNew<vtkUnsignedCharArray> MotionColours;
  vtkSmartPointer<vtkPolyData> MotionMesh;
  vtkMTimeType MotionMeshTime = 0;
  std::vector<Eigen::Vector3d> MotionNormals;
  vtkNew<vtkImageBackgroundFlow> Background;
  vtkNew<vtkImageDepthUnsharpMask> Unsharp;
  vtkNew<vtkImageLIC> LICFilter;
  vtkNew<vtkImageRAPLICBlend> LICBlend;

  vtkInternals()
  {
    // Raw per-face estimates are noisy near umbilics; two passes settle them.
    this->Curvatures->SetSmoothingIterations(2);
    this->Actor->SetMapper(this->Mapper);
    this->Actor->GetProperty()->SetSpecular(0.0);
    this->Renderer->SetBackground(0.5, 0.5, 0.5);
    this->Renderer->AddActor(this->Actor);
    this->MotionActor->SetMapper(this->MotionMapper);
    this->MotionActor->GetProperty()->LightingOff();
    this->MotionRenderer->SetBackground(0.0, 0.0, 0.0);
    this->MotionRenderer->AddActor(this->MotionActor);
  }

  std::string* Warnings(const std::string& stage)
  {
    for (auto& entry : this->StageWarnings)
    {
      if (entry.first == stage)
      {
        return &entry.second;
      }
    }
    this->StageWarnings.emplace_back(stage, std::string());
    return &this->StageWarnings.back().second;
  }
};

namespace
{
// Whether two cameras give the same view (what the flow adjustment and the
// tiles depend on; not the clipping range, which each render fits).
bool SameView(vtkCamera* a, vtkCamera* b)
{
  auto same3 = [](const double* x, const double* y) {
    return x[0] == y[0] && x[1] == y[1] && x[2] == y[2];
  };
  return same3(a->GetPosition(), b->GetPosition()) &&
    same3(a->GetFocalPoint(), b->GetFocalPoint()) && same3(a->GetViewUp(), b->GetViewUp()) &&
    a->GetViewAngle() == b->GetViewAngle() &&
    a->GetParallelProjection() == b->GetParallelProjection() &&
    a->GetParallelScale() == b->GetParallelScale();
}
}

vtkRAPIllusion::vtkRAPIllusion()
  : FieldSource(FIELD_CREST)
  , FieldArrayName(nullptr)
  , Symmetry(0)
  , PatternType(-1)
  , TilingMode(vtkRAPOrient::AUTOMATIC)
  , RAPSize(48.0)
  , View(VIEW_AUTO)
  , Azimuth(0.0)
  , Elevation(0.0)
  , Roll(0.0)
  , FrameFill(0.85)
  , Zoom(1.0)
  , ShadingMode(vtkRAPMapper::PHONG)
  , FlowAdjust(true)
  , ResolveZeroLines(false)
  , BackgroundFlow(true)
  , UnsharpMask(false)
  , LIC(false)
  , NumberOfCurves(0)
  , OppositeShare(0.0)
  , AlignedShare(0.0)
  , UnadjustedOppositeShare(0.0)
  , VisibleCurveLength(0.0)
  , NeutralShare(0.0)
  , NumberOfRegions(0)
  , StageStart(0.0)
  , MemoryLimit(0.0)
  , TileSizeTolerance(1.0)
  , RefineEdgeLength(0.0125)
  , CrestScale(1.5)
  , NumberOfRefinedTriangles(0)
  , ReuseMesh(false)
  , MeshReused(false)
  , CacheStale(false)
  , Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(2);
  this->Camera = vtkSmartPointer<vtkCamera>::New();
  this->ImageSize[0] = 1920;
  this->ImageSize[1] = 1080;
  for (int k = 0; k < 3; ++k)
  {
    this->ViewDirection[k] = k == 2 ? -1.0 : 0.0;
    this->ViewUp[k] = k == 1 ? 1.0 : 0.0;
  }
}

int vtkRAPIllusion::GetUsedSymmetry() const
{
  if (this->Symmetry != 0)
  {
    return this->Symmetry;
  }
  // Vectors keep their sign; every other source is a line field.
  return this->FieldSource == FIELD_VECTORS ? 1 : 2;
}

int vtkRAPIllusion::GetUsedPatternType() const
{
  if (this->PatternType >= 0)
  {
    return this->PatternType;
  }
  // The paper's cross fields use diamonds (its Fig. 9).
  return this->GetUsedSymmetry() == 4 ? vtkRAPPatternSource::DIAMOND : vtkRAPPatternSource::QUAD;
}

bool vtkRAPIllusion::SetViewByName(const char* name)
{
  rap::ViewAxis axis;
  if (!name || !rap::ParseViewAxis(name, axis))
  {
    return false;
  }
  this->SetView(static_cast<int>(axis));
  return true;
}

const char* vtkRAPIllusion::GetViewName(int view)
{
  return rap::ViewAxisName(static_cast<rap::ViewAxis>(
    std::min(std::max(view, static_cast<int>(VIEW_AUTO)), static_cast<int>(VIEW_PLUS_Y))));
}

vtkRAPIllusion::~vtkRAPIllusion()
{
  delete this->Internals;
  this->SetFieldArrayName(nullptr);
}

int vtkRAPIllusion::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

void vtkRAPIllusion::SetCurvesConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkRAPIllusion::SetCurvesData(vtkPolyData* curves)
{
  this->SetInputData(1, curves);
}

void vtkRAPIllusion::SetUserCamera(vtkCamera* camera)
{
  if (this->UserCamera != camera)
  {
    this->UserCamera = camera;
    this->Modified();
  }
}

vtkCamera* vtkRAPIllusion::GetUserCamera() const
{
  return this->UserCamera;
}

vtkMTimeType vtkRAPIllusion::GetMTime()
{
  const vtkMTimeType own = this->Superclass::GetMTime();
  return this->UserCamera ? std::max(own, this->UserCamera->GetMTime()) : own;
}

void vtkRAPIllusion::ApplyCamera(vtkCamera* camera, const double centre[3], double scale) const
{
  double position[3], focal[3];
  this->UserCamera->GetPosition(position);
  this->UserCamera->GetFocalPoint(focal);
  for (int k = 0; k < 3; ++k)
  {
    position[k] = (position[k] - centre[k]) / scale;
    focal[k] = (focal[k] - centre[k]) / scale;
  }
  camera->SetPosition(position);
  camera->SetFocalPoint(focal);
  camera->SetViewUp(this->UserCamera->GetViewUp());
  camera->SetViewAngle(this->UserCamera->GetViewAngle());
  camera->SetParallelProjection(this->UserCamera->GetParallelProjection());
  camera->SetParallelScale(this->UserCamera->GetParallelScale() / scale);
  camera->OrthogonalizeViewUp();
}

vtkPolyData* vtkRAPIllusion::GetProcessedMesh()
{
  return this->ProcessedMesh;
}

vtkCamera* vtkRAPIllusion::GetCamera()
{
  return this->Camera;
}

std::string vtkRAPIllusion::GetSettingsError() const
{
  if (this->ImageSize[0] < 16 || this->ImageSize[1] < 16 || this->ImageSize[0] > 16384 ||
    this->ImageSize[1] > 16384)
  {
    return "image size " + std::to_string(this->ImageSize[0]) + "x" +
      std::to_string(this->ImageSize[1]) + " is outside 16x16 to 16384x16384";
  }
  if (this->Symmetry != 0 && this->Symmetry != 1 && this->Symmetry != 2 && this->Symmetry != 4)
  {
    return "symmetry must be 1, 2 or 4 (or 0: the field source's own), not " +
      std::to_string(this->Symmetry);
  }
  if (this->PatternType < -1 || this->PatternType > vtkRAPPatternSource::DIAMOND)
  {
    return "pattern type " + std::to_string(this->PatternType) +
      " does not exist (0 to 3, or -1 for the symmetry's own)";
  }
  if (this->FieldSource == FIELD_VECTORS || this->FieldSource == FIELD_TENSORS)
  {
    if (!this->FieldArrayName || !*this->FieldArrayName)
    {
      return "the vector and tensor field sources need a point array name";
    }
  }
  if (this->UserCamera)
  {
    const double* p = this->UserCamera->GetPosition();
    const double* f = this->UserCamera->GetFocalPoint();
    const double d = std::sqrt(vtkMath::Distance2BetweenPoints(p, f));
    if (!std::isfinite(d + p[0] + p[1] + p[2] + f[0] + f[1] + f[2]) || !(d > 0.0))
    {
      return "the camera's position and focal point must be finite and apart";
    }
  }
  // NaN passes the clamping setters and would give a picture of nothing.
  const std::pair<const char*, double> numbers[6] = { { "azimuth", this->Azimuth },
    { "elevation", this->Elevation }, { "roll", this->Roll }, { "frame fill", this->FrameFill },
    { "zoom", this->Zoom }, { "RAP size", this->RAPSize } };
  for (const auto& number : numbers)
  {
    if (!std::isfinite(number.second))
    {
      char value[32];
      std::snprintf(value, sizeof value, "%g", number.second);
      return std::string("the ") + number.first + " is " + value + "; it must be a finite number";
    }
  }
  return "";
}

void vtkRAPIllusion::BeginStage(const char* name)
{
  const double now = vtkTimerLog::GetUniversalTime();
  if (!this->StageTimes.empty() && this->StageTimes.back().Seconds < 0.0)
  {
    this->StageTimes.back().Seconds = now - this->StageStart;
  }
  if (name)
  {
    this->StageTimes.push_back({ name, -1.0, true });
    this->StageStart = now;
    this->SetProgressText(name);
  }
}

void vtkRAPIllusion::Fail(const std::string& message)
{
  const char* stage = this->GetProgressText();
  this->FailedStage = stage && *stage ? stage : "illusion";
  this->LastErrorText = message;
  this->CacheStale = true;
  vtkErrorMacro(<< this->FailedStage << ": " << message);
}

double vtkRAPIllusion::EstimatePictureBytes() const
{
  // Bytes per pixel: the slope of rap-illusion's peak resident memory
  // between 1024x1024 and 3072x3072 pictures (Mesa llvmpipe, Debian 12):
  // 62 for the window's multisampled buffers and the read-back pictures, 61
  // more (123 in all) for the enhancements' motion window, their depth and
  // flow read-backs and their images; rounded up.
  const double render = 64.0;
  const double enhance = (this->BackgroundFlow || this->UnsharpMask || this->LIC) ? 64.0 : 0.0;
  const double pixels = static_cast<double>(this->ImageSize[0]) * this->ImageSize[1];
  return pixels * (render + enhance);
}

bool vtkRAPIllusion::CheckPictureMemory()
{
  vtksys::SystemInformation system;
  // KiB: the host's free memory, and what this process's limits leave.
  const double host = static_cast<double>(system.GetHostMemoryAvailable()) -
    static_cast<double>(system.GetHostMemoryUsed());
  const double process = static_cast<double>(system.GetProcMemoryAvailable()) -
    static_cast<double>(system.GetProcMemoryUsed());
  double limit = 1024.0 * std::min(host, process);
  if (this->MemoryLimit > 0.0)
  {
    limit = this->MemoryLimit * 1024.0 * 1024.0;
  }
  const double needed = this->EstimatePictureBytes();
  if (needed <= limit)
  {
    return true;
  }
  const double pixels = static_cast<double>(this->ImageSize[0]) * this->ImageSize[1];
  char perPixel[32];
  std::snprintf(perPixel, sizeof perPixel, "%.0f", needed / pixels);
  this->Fail("a " + std::to_string(this->ImageSize[0]) + "x" + std::to_string(this->ImageSize[1]) +
    " picture needs about " + Gigabytes(needed) + " of memory (" + perPixel +
    " bytes per pixel), but " + Gigabytes(std::max(limit, 0.0)) +
    (this->MemoryLimit > 0.0 ? " are allowed (MemoryLimit)" : " are free") +
    "; ask for a smaller picture");
  return false;
}

bool vtkRAPIllusion::CheckInput(vtkPolyData* input)
{
  this->SetProgressText("input");
  std::string error;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    this->Fail("the mesh is empty (no points)");
    return false;
  }
  if (input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    this->Fail("the mesh has no polygons (" + std::to_string(input->GetNumberOfCells()) +
      " cells, none of them triangles, quads or polygons)");
    return false;
  }
  if (!rap::CheckPointIds(input, error))
  {
    this->Fail(error);
    return false;
  }
  const vtkIdType bad = rap::FirstNonFiniteSurfacePoint(input);
  if (bad >= 0)
  {
    this->Fail("point " + std::to_string(bad) +
      ", which a polygon uses, has a NaN or infinite coordinate");
    return false;
  }
  return true;
}

void vtkRAPIllusion::CheckFieldDirections(vtkPolyData* mesh, vtkDataArray* field)
{
  // The surface's own normals, not the mesh's (the field's normal part is
  // measured against the surface the field lies on).
  vtkSmartPointer<vtkPolyData> owner;
  vtkDataArray* n = rap::PointNormals(mesh, owner, false);
  if (!n)
  {
    return;
  }
  const std::vector<char> used = rap::SurfacePoints(mesh);
  const bool vectors = field->GetNumberOfComponents() == 3;
  // The part of the field that gives directions: the tangential vector, or
  // the tangent-plane tensor's anisotropy. Below 3 degrees (5 %) everywhere,
  // it is round-off or the difference between two estimates of the normal.
  const double threshold = 0.05;
  bool nonZero = false;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double normal[3], t[9];
    n->GetTuple(i, normal);
    field->GetTuple(i, t);
    const Eigen::Vector3d nv(normal[0], normal[1], normal[2]);
    double part = 0.0, size = 0.0;
    if (vectors)
    {
      const Eigen::Vector3d v(t[0], t[1], t[2]);
      part = (v - v.dot(nv) * nv).norm();
      size = v.norm();
    }
    else
    {
      Eigen::Matrix3d m;
      if (field->GetNumberOfComponents() == 6)
      {
        m << t[0], t[3], t[5], t[3], t[1], t[4], t[5], t[4], t[2];
      }
      else
      {
        m << t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7], t[8];
      }
      const Eigen::Vector3d b1 = nv.unitOrthogonal(), b2 = nv.cross(b1);
      const double t11 = b1.dot(m * b1), t22 = b2.dot(m * b2), t12 = b1.dot(m * b2);
      part = std::hypot(0.5 * (t11 - t22), t12);
      size = m.norm();
    }
    if (used[i] && part > threshold * size)
    {
      return;
    }
    nonZero = nonZero || (used[i] && size > 0.0);
  }
  if (!nonZero)
  {
    return; // a zero field: vtkRAPOrient refuses it with its own reason
  }
  const std::string name = field->GetName() ? field->GetName() : "(unnamed)";
  const std::string text = vectors
    ? "the vectors '" + name + "' are normal to the surface (within 3 degrees) at every point"
    : "the tensors '" + name + "' are isotropic in the tangent plane (within 5 %) at every point";
  this->WarningText += this->GetProgressText() + std::string(": ") + text +
    "; the directions on the surface are noise\n";
  vtkWarningMacro(<< this->GetProgressText() << ": " << text
                  << "; the directions on the surface are noise");
}

bool vtkRAPIllusion::CheckCoverage(vtkRenderWindow* window)
{
  const int w = this->ImageSize[0], h = this->ImageSize[1];
  // Kept for Enhance, which reads the same frame's depth.
  vtkFloatArray* depth = this->Internals->Depth;
  window->GetZbufferData(0, 0, w - 1, h - 1, depth);
  const float* z = depth->GetPointer(0);
  const vtkIdType covered =
    std::count_if(z, z + depth->GetNumberOfValues(), [](float v) { return v < 1.0f; });
  if (covered == 0)
  {
    char camera[160];
    std::snprintf(camera, sizeof camera, "view %s, azimuth %g, elevation %g, roll %g, zoom %g",
      GetViewName(this->View), this->Azimuth, this->Elevation, this->Roll, this->Zoom);
    this->Fail(std::string("the surface covers no pixel of the picture (") + camera + ")");
    return false;
  }
  return true;
}

namespace {
// Per segment of the curves' lines (in scene.Curves' order), the normals of
// the surface on its two sides (rap::CurveSideNormals), from the surface
// vertices next to the segment: those of the edges its points lie on (point
// arrays as vtkCrestLines writes them). Empty when the curves do not carry
// their mesh location.
std::vector<std::array<Eigen::Vector3d, 2>> CurveSideNormals(vtkPolyData* curves,
  const rap::ViewScene& scene,
  const char* edgeName)
{
  vtkDataArray* edges = curves ? curves->GetPointData()->GetArray(edgeName) : nullptr;
  if (!edges || edges->GetNumberOfComponents() != 2)
  {
    return {};
  }
  std::vector<std::array<int, 4>> near;
  vtkNew<vtkIdList> cell;
  vtkCellArray* lines = curves->GetLines();
  for (lines->InitTraversal(); lines->GetNextCell(cell);)
  {
    for (vtkIdType k = 1; k < cell->GetNumberOfIds(); ++k)
    {
      const vtkIdType a = cell->GetId(k - 1), b = cell->GetId(k);
      near.push_back({ static_cast<int>(edges->GetComponent(a, 0)),
        static_cast<int>(edges->GetComponent(a, 1)),
        static_cast<int>(edges->GetComponent(b, 0)),
        static_cast<int>(edges->GetComponent(b, 1)) });
    }
  }
  return rap::CurveSideNormals(scene, near);
}
}

void vtkRAPIllusion::StartAutomaticView(vtkPolyData* curves)
{
  vtkInternals* I = this->Internals;
  const vtkMTimeType curvesTime = curves ? curves->GetMTime() : 0;
  if ((I->HaveAutoView && I->AutoViewCurves == curves && I->AutoViewCurvesTime == curvesTime) ||
    (I->PendingView.valid() && I->PendingViewCurves == curves &&
      I->PendingViewCurvesTime == curvesTime))
  {
    return;
  }
  if (I->PendingView.valid())
  {
    I->PendingView.wait(); // it reads the scene that changes below
  }
  rap::ViewScene& scene = I->Scene;
  vtkNew<vtkIdList> cell;
  scene.Curves.clear();
  vtkCellArray* lines = curves ? curves->GetLines() : nullptr;
  for (lines ? lines->InitTraversal() : void(); lines && lines->GetNextCell(cell);)
  {
    for (vtkIdType k = 1; k < cell->GetNumberOfIds(); ++k)
    {
      std::array<Eigen::Vector3d, 2> segment;
      curves->GetPoint(cell->GetId(k - 1), segment[0].data());
      curves->GetPoint(cell->GetId(k), segment[1].data());
      scene.Curves.push_back(segment);
    }
  }
  scene.CurveSides = CurveSideNormals(curves, scene, I->Crest->GetSurfaceEdgeArrayName());
  // The choice itself reads only the scene (no VTK object), so it runs
  // beside the main thread's stages.
  I->PendingViewCurves = curves;
  I->PendingViewCurvesTime = curvesTime;
  const rap::ViewScene* chosenFor = &scene;
  I->PendingView = std::async(std::launch::async, [chosenFor]() {
    return rap::ChooseView(*chosenFor, rap::AutomaticViewCandidates(), rap::ViewOptions(),
      rap::SMPFor)
      .View;
  });
}

void vtkRAPIllusion::PlaceCamera(vtkCamera* camera, vtkPolyData* curves)
{
  vtkInternals* I = this->Internals;
  rap::ViewScene& scene = I->Scene;
  rap::ViewDirection view = rap::AxisView(static_cast<rap::ViewAxis>(this->View));
  const vtkMTimeType curvesTime = curves ? curves->GetMTime() : 0;
  if (this->View == VIEW_AUTO)
  {
    this->StartAutomaticView(curves);
    if (I->PendingView.valid())
    {
      I->AutoView = I->PendingView.get();
      I->HaveAutoView = true;
      I->AutoViewCurves = curves;
      I->AutoViewCurvesTime = curvesTime;
    }
    view = I->AutoView;
  }
  // The user's turns on top, as vtkCamera makes them.
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition((-view.Direction).eval().data());
  camera->SetViewUp(view.Up.data());
  camera->Azimuth(this->Azimuth);
  camera->Elevation(this->Elevation);
  camera->OrthogonalizeViewUp();
  camera->Roll(this->Roll);
  camera->GetDirectionOfProjection(view.Direction.data());
  camera->GetViewUp(view.Up.data());
  const rap::ViewFrame frame = rap::FrameSilhouette(scene.Points, view, camera->GetViewAngle(),
    static_cast<double>(this->ImageSize[0]) / this->ImageSize[1], this->FrameFill);
  camera->SetFocalPoint(frame.FocalPoint.data());
  camera->SetPosition(frame.Position.data());
  camera->SetViewUp(view.Up.data());
  camera->Zoom(this->Zoom);
  std::copy(view.Direction.data(), view.Direction.data() + 3, this->ViewDirection);
  std::copy(view.Up.data(), view.Up.data() + 3, this->ViewUp);
}

void vtkRAPIllusion::RecordCamera(vtkCamera* camera, const double centre[3], double scale)
{
  // In the user's coordinates: chain = (user - centre) / scale.
  this->Camera->DeepCopy(camera);
  double position[3], focal[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  for (int k = 0; k < 3; ++k)
  {
    position[k] = position[k] * scale + centre[k];
    focal[k] = focal[k] * scale + centre[k];
  }
  this->Camera->SetPosition(position);
  this->Camera->SetFocalPoint(focal);
  double range[2];
  camera->GetClippingRange(range);
  this->Camera->SetClippingRange(range[0] * scale, range[1] * scale);
  vtkNew<vtkDoubleArray> record;
  record->SetName("RAPCamera");
  record->SetNumberOfValues(10);
  const double* up = this->Camera->GetViewUp();
  for (int k = 0; k < 3; ++k)
  {
    record->SetValue(k, position[k]);
    record->SetValue(3 + k, focal[k]);
    record->SetValue(6 + k, up[k]);
  }
  record->SetValue(9, this->Camera->GetViewAngle());
  this->ProcessedMesh->GetFieldData()->AddArray(record);
}

int vtkRAPIllusion::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->ImageSize[0] - 1, 0, this->ImageSize[1] - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 3);
  return 1;
}

void vtkRAPIllusion::ReleaseCache()
{
  delete this->Internals;
  this->Internals = new vtkInternals;
}

bool vtkRAPIllusion::PrepareInput(vtkPolyData* userInput, vtkPolyData* userCurves)
{
  vtkInternals* I = this->Internals;
  if (!I->Input || I->SourceInput != userInput || I->SourceInputTime != userInput->GetMTime())
  {
    if (!this->CheckInput(userInput))
    {
      return false;
    }
    // The chain runs on a copy in its own frame (see the class description).
    std::string error;
    if (!I->Frame.Fit(userInput, error))
    {
      this->Fail(error);
      return false;
    }
    I->Input = I->Frame.Apply(userInput, true);
    I->SourceInput = userInput;
    I->SourceInputTime = userInput->GetMTime();
    I->SourceCurves = nullptr;
    I->HaveAutoView = false;
    // The surface as points and triangles (polygons fanned: the view choice
    // only needs what covers pixels).
    vtkPolyData* surface = I->Input;
    I->Scene = rap::ViewScene();
    I->Scene.Points.resize(surface->GetNumberOfPoints());
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
    {
      surface->GetPoint(i, I->Scene.Points[i].data());
    }
    vtkCellArray* polys = surface->GetPolys();
    vtkNew<vtkIdList> cell;
    for (polys->InitTraversal(); polys->GetNextCell(cell);)
    {
      for (vtkIdType k = 2; k < cell->GetNumberOfIds(); ++k)
      {
        I->Scene.Triangles.push_back({ static_cast<int>(cell->GetId(0)),
          static_cast<int>(cell->GetId(k - 1)), static_cast<int>(cell->GetId(k)) });
      }
    }
  }
  if (this->FieldSource != FIELD_CURVES)
  {
    return true;
  }
  this->SetProgressText("field");
  if (!userCurves)
  {
    this->Fail("the curves field source needs polylines (input port 1), and none were given");
    return false;
  }
  if (!I->Curves || I->SourceCurves != userCurves ||
    I->SourceCurvesTime != userCurves->GetMTime())
  {
    std::string error;
    if (!rap::CheckPointIds(userCurves, error))
    {
      this->Fail("the curves: " + error);
      return false;
    }
    I->Curves = I->Frame.Apply(userCurves, false);
    I->SourceCurves = userCurves;
    I->SourceCurvesTime = userCurves->GetMTime();
  }
  return true;
}

vtkPolyData* vtkRAPIllusion::RefineCoarseMesh(vtkPolyData* input)
{
  vtkInternals* I = this->Internals;
  const double diagonal = input->GetLength();
  // The edge statistics, made again only for a new input.
  MeshEdgeStats& stats = I->EdgeStats;
  stats.Update(input);
  const double edges = stats.Length;
  const vtkIdType count = stats.Edges, triangles = stats.Triangles, quads = stats.Quads;
  // Quads that vtkRAPOrient would tile one RAP each stay (QUAD_CELLS, or
  // AUTOMATIC for quads up to about 1.6 RAPs: 48-pixel RAPs of the default
  // picture are about 3.7% of a framed model's diagonal).
  const vtkIdType cells = input->GetNumberOfPolys();
  const bool allQuads = cells > 0 && quads == cells;
  double limit = 2.0;
  if (this->TilingMode == vtkRAPOrient::QUAD_CELLS && triangles < cells)
  {
    limit = VTK_DOUBLE_MAX;
  }
  else if (this->TilingMode == vtkRAPOrient::AUTOMATIC && allQuads)
  {
    limit = 5.0;
  }
  const double target = this->RefineEdgeLength * diagonal;
  if (cells == 0 || input->GetNumberOfStrips() > 0 || !(target > 0.0) ||
    !(edges > limit * target * count))
  {
    return input; // fine enough, or off
  }
  this->BeginStage("refine");
  vtkAdaptiveSubdivisionFilter* refine = I->Refine;
  if (triangles < cells)
  {
    I->RefineTriangles->SetInputData(input); // the subdivision takes triangles
    refine->SetInputConnection(I->RefineTriangles->GetOutputPort());
  }
  else
  {
    refine->SetInputData(input);
  }
  refine->SetMaximumEdgeLength(target);
  refine->SetMaximumTriangleArea(VTK_DOUBLE_MAX);
  const std::string error = this->RunStage(refine, 0.1, 0.15);
  if (!error.empty())
  {
    this->Fail(error);
    return nullptr;
  }
  I->Refined = true;
  vtkPolyData* refined = refine->GetOutput();
  this->NumberOfRefinedTriangles = refined->GetNumberOfPolys();
  char text[256];
  std::snprintf(text, sizeof text,
    "the mesh is coarse (mean edge %.1f%% of its diagonal): its %lld polygons were "
    "split into %lld triangles (edges up to %.2f%%) for the field and the tiles",
    100.0 * edges / count / diagonal, static_cast<long long>(cells),
    static_cast<long long>(refined->GetNumberOfPolys()), 100.0 * this->RefineEdgeLength);
  if (this->WarningText.find(text) == std::string::npos)
  {
    this->WarningText += std::string("refine: ") + text + "\n";
    if (!this->StageTimes.empty() && this->StageTimes.back().Executed)
    {
      vtkWarningMacro(<< "refine: " << text);
    }
  }
  return refined;
}

bool vtkRAPIllusion::RunCurvature(vtkPolyData*& fieldMesh, std::string& fieldName,
  std::vector<std::pair<std::string, double>>& lengthArrays)
{
  vtkInternals* I = this->Internals;
  this->BeginStage("curvature");
  vtkPrincipalCurvatures* curvatures = I->Curvatures;
  curvatures->SetInputData(I->Input);
  const std::string error = this->RunStage(curvatures, 0.0, 0.15);
  if (!error.empty())
  {
    this->Fail(error);
    return false;
  }
  fieldMesh = curvatures->GetOutput();
  fieldName = curvatures->GetTensorArrayName();
  for (const char* name : { curvatures->GetMaxCurvatureArrayName(),
         curvatures->GetMinCurvatureArrayName(), curvatures->GetTensorArrayName() })
  {
    lengthArrays.emplace_back(name ? name : "", -1.0);
  }
  for (const char* name :
    { curvatures->GetMaxDerivativeArrayName(), curvatures->GetMinDerivativeArrayName() })
  {
    lengthArrays.emplace_back(name ? name : "", -2.0);
  }
  return true;
}

bool vtkRAPIllusion::RunPropagation(
  vtkPolyData*& fieldMesh, std::string& fieldName, vtkPolyData*& curves)
{
  vtkInternals* I = this->Internals;
  vtkPolyData* input = I->Input;
  const int symmetry = this->GetUsedSymmetry();
  if (this->FieldSource == FIELD_CREST)
  {
    this->BeginStage("crest lines");
    I->Crest->SetInputData(input);
    // One RAP on the surface before the view exists: the framing fits the
    // silhouette, which for most models spans about 0.72 of the bounding-box
    // diagonal (48-pixel RAPs of the default picture come to about 3.7% of
    // it), to FrameFill of the picture. Zoom and the camera leave it alone
    // (they are the view's), and, as for the tiles, a change within
    // TileSizeTolerance keeps the lines there are.
    const double pixels = std::max(1, std::min(this->ImageSize[0], this->ImageSize[1]));
    const double rap = this->RAPSize * 0.72 * input->GetLength() / (this->FrameFill * pixels);
    const double wanted = this->CrestScale * rap, used = I->Crest->GetScale();
    const double change = wanted > 0.0 && used > 0.0 ? std::max(wanted / used, used / wanted)
                                                     : (wanted == used ? 1.0 : VTK_DOUBLE_MAX);
    if (change > 1.0 + 1e-9 && change > this->TileSizeTolerance)
    {
      I->Crest->SetScale(wanted);
      I->Crest->SetMinimumLength(0.5 * wanted);
    }
    // A surface without crests (a sphere) gives no curves, and that is fine.
    const std::string error = this->RunStage(I->Crest, 0.0, 0.1, true);
    if (!error.empty())
    {
      this->Fail(error);
      return false;
    }
    curves = I->Crest->GetOutput();
  }
  else
  {
    curves = I->Curves;
  }
  this->NumberOfCurves = curves ? curves->GetNumberOfLines() : 0;
  vtkPolyData* surface = this->RefineCoarseMesh(input);
  if (!surface)
  {
    return false;
  }
  this->BeginStage("propagate");
  vtkTensorFieldPropagate* propagate = I->Propagate;
  // Its mesh structures stay for the next update only where asked
  // (ReuseMesh): a one-shot chain frees them before the orientation, whose
  // stripe solve is the chain's peak.
  propagate->SetReuseMesh(this->ReuseMesh);
  propagate->SetInputData(surface);
  propagate->SetSymmetry(symmetry);
  propagate->SetResolveZeroLines(this->ResolveZeroLines);
  // A surface without crests (a sphere, a plane) still gets a field: the
  // smoothest one.
  curves = this->NumberOfCurves > 0 ? curves : nullptr;
  if (curves && I->Refined)
  {
    if (I->RefineCurvesSource != curves || I->RefineCurvesTime < curves->GetMTime())
    {
      I->RefineCurves->ShallowCopy(curves);
      vtkNew<vtkPointData> located;
      located->ShallowCopy(curves->GetPointData());
      for (auto a : { vtkRAPArrays::SURFACE_EDGE, vtkRAPArrays::SURFACE_EDGE_WEIGHT })
      {
        located->RemoveArray(vtkRAPArrays::GetName(a));
      }
      I->RefineCurves->GetPointData()->ShallowCopy(located);
      I->RefineCurvesSource = curves;
      I->RefineCurvesTime = curves->GetMTime();
    }
    curves = I->RefineCurves;
  }
  propagate->SetCurvesData(curves);
  // The automatic view needs the curves, not the field: it is chosen beside
  // the propagation.
  if (this->View == VIEW_AUTO && !this->UserCamera)
  {
    this->StartAutomaticView(curves);
  }
  const std::string error = this->RunStage(propagate, 0.1, 0.3);
  if (!error.empty())
  {
    this->Fail(error);
    return false;
  }
  fieldMesh = propagate->GetOutput();
  // FieldTensor is a line field's own tensor; for vectors and crosses it is
  // the power form at another angle, so vtkRAPOrient reads the directions.
  fieldName = symmetry == 2 ? propagate->GetFieldTensorArrayName()
                            : propagate->GetFieldDirectionArrayName();
  return true;
}

bool vtkRAPIllusion::RunField(vtkPolyData*& fieldMesh, std::string& fieldName,
  vtkPolyData*& curves, std::vector<std::pair<std::string, double>>& lengthArrays)
{
  vtkPolyData* input = this->Internals->Input;
  fieldMesh = input;
  curves = nullptr;
  fieldName = this->FieldArrayName ? this->FieldArrayName : "";
  if (this->FieldSource == FIELD_CURVATURE)
  {
    return this->RunCurvature(fieldMesh, fieldName, lengthArrays);
  }
  if (this->FieldSource == FIELD_CREST || this->FieldSource == FIELD_CURVES)
  {
    return this->RunPropagation(fieldMesh, fieldName, curves);
  }
  std::string error;
  vtkDataArray* field = vtkRAPArrays::FindField(input,
    fieldName.c_str(),
    this->FieldSource == FIELD_VECTORS ? vtkRAPArrays::FIELD_DIRECTION : vtkRAPArrays::FIELD_TENSOR,
    error);
  if (!field)
  {
    this->Fail(!error.empty() ? error
                              : "the mesh has no point array '" + fieldName + "' (point arrays: " +
                                  vtkRAPArrays::DescribeArrays(input, vtkDataObject::POINT) + ")");
    return false;
  }
  this->CheckFieldDirections(input, field);
  return true;
}

double vtkRAPIllusion::PlaceView(vtkPolyData* curves)
{
  vtkInternals* I = this->Internals;
  vtkCamera* camera = I->Renderer->GetActiveCamera();
  // The view on a fresh camera (the turns and the zoom apply to the view,
  // not to the last update's camera); the renderer's camera and the flow
  // adjustment's copy change only when the view does.
  vtkNew<vtkCamera> view;
  if (this->UserCamera)
  {
    this->ApplyCamera(view, I->Frame.Centre, I->Frame.Scale);
  }
  else
  {
    this->PlaceCamera(view, curves);
  }
  if (!SameView(view, camera) || !I->HaveTiles)
  {
    camera->DeepCopy(view); // vtkCamera::DeepCopy does not mark it modified
    camera->Modified();
    if (this->UserCamera)
    {
      I->Renderer->ResetCameraClippingRange(I->Input->GetBounds());
    }
    I->AdjustCamera->DeepCopy(camera);
    I->AdjustCamera->Modified();
  }
  return this->ImageSize[1] /
    (2.0 * camera->GetDistance() * std::tan(0.5 * vtkMath::RadiansFromDegrees(camera->GetViewAngle())));
}

bool vtkRAPIllusion::PrepareWindow()
{
  vtkInternals* I = this->Internals;
  this->SetProgressText("render");
  // Offscreen windows: the picture's with 8-sample multisampling, and the
  // motion pass's without (made once the enhancements need it).
  std::string windowError;
  auto prepare = [&](vtkSmartPointer<vtkRenderWindow>& window, int samples, vtkRenderer* renderer) {
    if (!window)
    {
      window = rap::NewOffscreenRenderWindow(windowError);
      if (!window)
      {
        return false;
      }
      window->SetMultiSamples(samples);
      window->AddRenderer(renderer);
    }
    window->SetSize(this->ImageSize[0], this->ImageSize[1]);
    return true;
  };
  const bool motionPass = this->BackgroundFlow || this->UnsharpMask || this->LIC;
  if (!prepare(I->Window, 8, I->Renderer) ||
    (motionPass && !prepare(I->MotionWindow, 0, I->MotionRenderer)))
  {
    this->Fail("cannot render: " + windowError);
    return false;
  }
  return true;
}

void vtkRAPIllusion::ClearResults()
{
  this->FailedStage.clear();
  this->LastErrorText.clear();
  this->WarningText.clear();
  this->NumberOfCurves = 0;
  this->OppositeShare = this->AlignedShare = this->UnadjustedOppositeShare = 0.0;
  this->VisibleCurveLength = this->NeutralShare = 0.0;
  this->NumberOfRegions = 0;
  this->NumberOfRefinedTriangles = 0;
  this->MeshReused = false;
  this->Internals->Refined = false;
  this->StageTimes.clear();
}

bool vtkRAPIllusion::RunOrient(
  vtkPolyData* fieldMesh, const std::string& fieldName, vtkPolyData* curves, double pixelsPerUnit)
{
  vtkInternals* I = this->Internals;
  // Cached tiles are kept while their size on screen stays within
  // TileSizeTolerance.
  this->BeginStage("orient");
  vtkRAPOrient* orient = I->Orient;
  orient->SetReuseMesh(this->ReuseMesh);
  orient->SetInputData(fieldMesh);
  orient->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, fieldName.c_str());
  orient->SetSymmetry(this->GetUsedSymmetry());
  orient->SetTilingMode(this->TilingMode);
  const double wanted = this->RAPSize / pixelsPerUnit, used = orient->GetRAPSize();
  const double change = used > 0.0 ? std::max(used / wanted, wanted / used) : VTK_DOUBLE_MAX;
  if (!I->HaveTiles || (change > 1.0 + 1e-9 && change > this->TileSizeTolerance))
  {
    orient->SetRAPSize(wanted);
  }
  orient->SetCurvesData(curves);
  I->HaveTiles = false;
  const std::string orientError = this->RunStage(orient, 0.3, 0.8);
  if (!orientError.empty())
  {
    this->Fail(orientError);
    return false;
  }
  I->HaveTiles = true;
  this->ProcessedMesh->ShallowCopy(orient->GetOutput());
  this->NumberOfRegions = orient->GetNumberOfRegions();
  bool executed = false, reused = true;
  for (const StageTime& stage : this->StageTimes)
  {
    const bool propagation = stage.Name == "propagate", orientation = stage.Name == "orient";
    if (stage.Executed && (propagation || orientation))
    {
      executed = true;
      reused = reused && (propagation ? I->Propagate->GetMeshReused() : I->Orient->GetMeshReused());
    }
  }
  this->MeshReused = executed && reused;
  return true;
}

vtkPolyData* vtkRAPIllusion::RunFlowAdjust()
{
  vtkInternals* I = this->Internals;
  this->BeginStage("flow adjust");
  vtkFlowAdjust* adjust = I->Adjust;
  adjust->SetInputData(I->Orient->GetOutput());
  adjust->SetCurvesData(I->Orient->GetOutput(2));
  adjust->SetSideOffset(std::max(2.0, 0.05 * this->RAPSize));
  adjust->SetCamera(I->AdjustCamera);
  adjust->SetImageSize(this->ImageSize);
  adjust->SetSymmetry(this->GetUsedSymmetry());
  adjust->SetAdjust(this->FlowAdjust);
  const std::string adjustError = this->RunStage(adjust, 0.8, 0.85);
  if (!adjustError.empty())
  {
    this->Fail(adjustError);
    return nullptr;
  }
  this->OppositeShare = adjust->GetOppositeShare();
  this->AlignedShare = adjust->GetAlignedShare();
  this->UnadjustedOppositeShare = adjust->GetUnadjustedOppositeShare();
  this->VisibleCurveLength = adjust->GetVisibleCurveLength();
  this->NeutralShare = adjust->GetNeutralShare();
  return adjust->GetOutput();
}

void vtkRAPIllusion::ExportMesh(vtkPolyData* mesh, vtkPolyData* userInput,
  const std::vector<std::pair<std::string, double>>& lengthArrays)
{
  vtkInternals* I = this->Internals;
  // The exported mesh: the user's points, curvatures in the user's units,
  // and the camera its view-dependent flips were made for.
  this->ProcessedMesh->ShallowCopy(mesh);
  vtkNew<vtkFieldData> fieldData;
  fieldData->ShallowCopy(mesh->GetFieldData());
  this->ProcessedMesh->SetFieldData(fieldData);
  this->ProcessedMesh->SetPoints(
    I->Refined ? I->Frame.ToUser(mesh->GetPoints()).GetPointer() : userInput->GetPoints());
  this->RecordCamera(I->Renderer->GetActiveCamera(), I->Frame.Centre, I->Frame.Scale);
  if (this->FieldSource == FIELD_CREST)
  {
    // What vtkCrestLines needs to find the same crest lines on the export.
    vtkNew<vtkDoubleArray> crest;
    crest->SetName("RAPCrestScale");
    crest->SetNumberOfValues(2);
    crest->SetValue(0, I->Crest->GetScale() * I->Frame.Scale);
    crest->SetValue(1, I->Crest->GetMinimumLength() * I->Frame.Scale);
    this->ProcessedMesh->GetFieldData()->AddArray(crest);
  }
  for (const auto& array : lengthArrays)
  {
    ScaleArray(this->ProcessedMesh, array.first.c_str(), std::pow(I->Frame.Scale, array.second));
  }
}

int vtkRAPIllusion::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->ClearResults();
  if (this->CacheStale)
  {
    // A failed update may have left any stage half-way: start afresh.
    this->ReleaseCache();
    this->CacheStale = false;
  }
  vtkInternals* I = this->Internals;
  if (I->PendingView.valid())
  {
    // A view the last update started and did not read (it failed after
    // starting it): done with before the scene may change.
    I->PendingView.wait();
    I->PendingView = std::future<rap::ViewDirection>();
  }
  vtkPolyData* userInput = vtkPolyData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  this->ProcessedMesh = vtkSmartPointer<vtkPolyData>::New();
  output->Initialize();

  this->SetProgressText("settings");
  const std::string settings = this->GetSettingsError();
  if (!settings.empty())
  {
    this->Fail(settings);
    return 0;
  }
  // The window before the stages: a machine that cannot render fails first.
  if (!this->CheckPictureMemory() ||
    !this->PrepareInput(userInput, vtkPolyData::GetData(inputVector[1])) ||
    !this->PrepareWindow())
  {
    return 0;
  }

  // Stage 1: the field, as a point array of fieldMesh, and the salient curves
  // that separate regions (crest lines or the user's curves), if any.
  this->BeginStage("field");
  this->UpdateProgress(0.0);
  vtkPolyData* fieldMesh = nullptr;
  vtkPolyData* curves = nullptr;
  std::string fieldName;
  std::vector<std::pair<std::string, double>> lengthArrays; // name, power of the length
  I->UsedCurves = nullptr;
  if (!this->RunField(fieldMesh, fieldName, curves, lengthArrays))
  {
    return 0;
  }
  I->UsedCurves = curves;

  // The view, once the salient curves are known (they count in the
  // automatic choice); the RAP size in pixels fixes the tiles' size on the
  // surface through the camera.
  this->BeginStage("view");
  this->UpdateProgress(0.3);
  const double pixelsPerUnit = this->PlaceView(curves);

  // Stage 2: one direction per region, field-aligned tiles.
  if (!this->RunOrient(fieldMesh, fieldName, curves, pixelsPerUnit))
  {
    return 0;
  }

  // Stage 3: turn whole regions where opposing flows show best from here,
  // and measure what the picture shows along the curves.
  vtkPolyData* mesh = this->RunFlowAdjust(); // in the chain's frame
  if (!mesh)
  {
    return 0;
  }

  // Stage 4: RAP placement and rendering.
  this->BeginStage("render");
  this->UpdateProgress(0.8);
  if (!this->RenderPicture(mesh, output))
  {
    return 0;
  }
  this->BeginStage(nullptr);
  output->GetPointData()->GetScalars()->SetName("Illusion");
  this->ExportMesh(mesh, userInput, lengthArrays);
  this->UpdateProgress(1.0);
  return 1;
}

vtkPolyData* vtkRAPIllusion::GetSalientCurves()
{
  vtkInternals* I = this->Internals;
  if (!I->UsedCurves || !this->FailedStage.empty())
  {
    return nullptr;
  }
  if (!I->UserCurves || I->UserCurvesSource != I->UsedCurves ||
    I->UserCurvesTime != I->UsedCurves->GetMTime())
  {
    // chain = (user - Centre) / Scale
    vtkPolyData* chain = I->UsedCurves;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(chain->GetNumberOfPoints());
    for (vtkIdType i = 0; i < chain->GetNumberOfPoints(); ++i)
    {
      double p[3];
      chain->GetPoint(i, p);
      for (int k = 0; k < 3; ++k)
      {
        p[k] = p[k] * I->Frame.Scale + I->Frame.Centre[k];
      }
      points->SetPoint(i, p);
    }
    I->UserCurves = vtkSmartPointer<vtkPolyData>::New();
    I->UserCurves->ShallowCopy(chain);
    I->UserCurves->SetPoints(points);
    I->UserCurvesSource = chain;
    I->UserCurvesTime = chain->GetMTime();
  }
  return I->UserCurves;
}

void vtkRAPIllusion::ConfigureMapper(vtkRAPMapper* mapper) const
{
  mapper->GetDefaultPatternSource()->SetPatternType(this->GetUsedPatternType());
  mapper->SetShadingMode(this->ShadingMode);
  mapper->SetScreenSizeRange(this->RAPSize / 1.41421356, this->RAPSize * 1.41421356);
}

bool vtkRAPIllusion::RenderPicture(vtkPolyData* mesh, vtkImageData* output)
{
  vtkInternals* I = this->Internals;
  vtkRAPMapper* mapper = I->Mapper;
  mapper->SetInputData(mesh);
  this->ConfigureMapper(mapper);
  I->Renderer->ResetCameraClippingRange();
  rap::MessageObserver mapperMessages;
  mapperMessages.Watch(mapper);
  I->Window->Render();
  if (mapperMessages.HasError())
  {
    this->Fail(mapperMessages.GetFirstError());
    return false;
  }
  if (!this->CheckCoverage(I->Window))
  {
    return false;
  }
  this->UpdateProgress(0.9);
  output->ShallowCopy(GrabRGB(I->Window));
  if (this->BackgroundFlow || this->UnsharpMask || this->LIC)
  {
    this->BeginStage("enhance");
    this->Enhance(mesh, output);
  }
  return true;
}

vtkSmartPointer<vtkImageData> vtkRAPIllusion::RenderMotionImage(vtkPolyData* mesh)
{
  vtkInternals* I = this->Internals;
  const int w = this->ImageSize[0], h = this->ImageSize[1];
  vtkCamera* camera = I->Renderer->GetActiveCamera();
  vtkMatrix4x4* m =
    camera->GetCompositeProjectionTransformMatrix(static_cast<double>(w) / h, -1, 1);
  const Eigen::Matrix4d matrix = rap::ItemBuffer::Matrix(m->GetData());
  // The mesh, its normals and the second pass's mapper are kept while the
  // mesh stays: a new view uploads only the colours below.
  if (I->MotionMesh.GetPointer() != mesh || I->MotionMeshTime != mesh->GetMTime())
  {
    I->MotionNormals = rap::UnitPointNormals(mesh);
    I->MotionMesh = mesh;
    I->MotionMeshTime = mesh->GetMTime();
    I->MotionPass->ShallowCopy(mesh);
    I->MotionColours->SetNumberOfComponents(3);
    I->MotionColours->SetNumberOfTuples(mesh->GetNumberOfPoints());
    I->MotionPass->GetPointData()->SetScalars(I->MotionColours);
    I->MotionMapper->SetInputData(I->MotionPass);
    I->MotionMapper->SetColorModeToDirectScalars();
    I->MotionMapper->ScalarVisibilityOn();
  }
  // Each surface pixel's projected motion direction, encoded as a colour (x,
  // y in red and green, blue marks the surface): the motion as the picture
  // shows it, across the bands (rap::ScreenMotion, as vtkFlowAdjust judges it).
  vtkDataArray* directions =
    mesh->GetPointData()->GetArray(vtkRAPArrays::GetName(vtkRAPArrays::RAP_DIRECTION));
  const int size[2] = { w, h };
  unsigned char* encoded = I->MotionColours->GetPointer(0);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    Eigen::Vector3d p, d = Eigen::Vector3d::Zero();
    mesh->GetPoint(i, p.data());
    if (directions)
    {
      directions->GetTuple(i, d.data());
    }
    Eigen::Matrix<double, 2, 3> jacobian;
    Eigen::Vector2d s = Eigen::Vector2d::Zero();
    if (rap::ProjectionJacobian(matrix, p, size, jacobian))
    {
      s = rap::ScreenMotion(jacobian, I->MotionNormals[i], d);
    }
    // Truncated, as vtkDataArray::SetTuple3 converts (s is a unit vector).
    unsigned char* px = encoded + 3 * i;
    px[0] = static_cast<unsigned char>(127.5 + 127.5 * s.x());
    px[1] = static_cast<unsigned char>(127.5 + 127.5 * s.y());
    px[2] = 255;
  }
  I->MotionColours->Modified();
  I->MotionRenderer->SetActiveCamera(camera);
  I->MotionWindow->Render();
  vtkSmartPointer<vtkImageData> flowImage = GrabRGB(I->MotionWindow);

  return DecodeMotionImage(flowImage, w, h);
}

void vtkRAPIllusion::Enhance(vtkPolyData* mesh, vtkImageData* picture)
{
  vtkInternals* I = this->Internals;
  vtkSmartPointer<vtkImageData> motion = this->RenderMotionImage(mesh);
  // The picture's depth, as CheckCoverage read it just after the frame.
  vtkNew<vtkImageData> depth;
  depth->SetDimensions(this->ImageSize[0], this->ImageSize[1], 1);
  I->Depth->SetName("Depth");
  depth->GetPointData()->SetScalars(I->Depth);

  // The filters are members, so that their pattern tiles are made once.
  vtkSmartPointer<vtkImageData> current = picture;
  auto apply = [&current](vtkImageAlgorithm* filter) {
    filter->SetInputData(0, current);
    filter->Update();
    current = filter->GetOutput();
  };
  if (this->BackgroundFlow)
  {
    // The background is one more region, flowing against the surface across
    // the silhouette, in complementary colours (the filter's defaults).
    vtkImageBackgroundFlow* background = I->Background;
    background->SetInputDataObject(1, motion);
    background->SetInputDataObject(2, motion);
    background->SetInputArrayToProcess(
      0, 2, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Direction");
    background->SetRAPSize(this->RAPSize);
    background->SetCoarsening(8);
    background->GetPatternSource()->SetPatternType(this->GetUsedPatternType());
    apply(background);
  }
  if (this->UnsharpMask)
  {
    vtkImageDepthUnsharpMask* unsharp = I->Unsharp;
    unsharp->SetInputDataObject(1, depth);
    unsharp->SetStandardDeviation(0.012 * this->ImageSize[1]);
    unsharp->SetStrength(1.0);
    apply(unsharp);
  }
  if (this->LIC)
  {
    vtkImageLIC* lic = I->LICFilter;
    lic->SetInputData(motion);
    lic->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Direction");
    lic->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Mask");
    lic->SetHalfLength(std::max(4, static_cast<int>(0.4 * this->RAPSize)));
    lic->SetSeed(1u);
    vtkImageRAPLICBlend* blend = I->LICBlend;
    blend->SetLICConnection(lic->GetOutputPort());
    blend->SetBlend(0.4);
    apply(blend);
  }
  picture->GetPointData()->GetScalars()->DeepCopy(current->GetPointData()->GetScalars());
}

std::string vtkRAPIllusion::RunStage(vtkAlgorithm* stage, double from, double to, bool mayBeEmpty)
{
  struct Watch
  {
    vtkRAPIllusion* Self;
    double From, To;
  } watch{ this, from, to };
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&watch);
  progress->SetCallback([](vtkObject* caller, unsigned long, void* client, void*) {
    auto* w = static_cast<Watch*>(client);
    const double p = static_cast<vtkAlgorithm*>(caller)->GetProgress();
    w->Self->UpdateProgress(w->From + p * (w->To - w->From));
  });
  const std::string name = this->GetProgressText() ? this->GetProgressText() : "";
  // This stage's warnings, kept for the updates that reuse its output.
  std::string* kept = this->Internals->Warnings(name);
  bool executed = false;
  vtkNew<vtkCallbackCommand> start;
  start->SetClientData(&executed);
  start->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    *static_cast<bool*>(client) = true;
  });
  auto tell = [this, &name](const std::string& text, bool raise) {
    // A warning an earlier stage gave already (each stage repairs the same
    // mesh the same way) is said once, after the first stage that gave it.
    if (this->WarningText.find(": " + text + "\n") == std::string::npos)
    {
      this->WarningText += name + ": " + text + "\n";
      if (raise)
      {
        vtkWarningMacro(<< name << ": " << text);
      }
    }
  };
  rap::MessageObserver messages;
  messages.SetCallback([&tell, &kept](const rap::Message& m) {
    if (!m.IsError)
    {
      *kept += m.Text + "\n";
      tell(m.Text, true);
    }
  });
  messages.Watch(stage);
  const unsigned long p = stage->AddObserver(vtkCommand::ProgressEvent, progress);
  const unsigned long s = stage->AddObserver(vtkCommand::StartEvent, start);
  const std::string before = *kept;
  kept->clear();
  const bool updated = stage->GetExecutive()->Update() != 0;
  stage->RemoveObserver(p);
  stage->RemoveObserver(s);
  if (!executed)
  {
    // The output is the last execution's: so are its warnings, said again
    // in GetWarningText() (not raised again).
    *kept = before;
    for (std::size_t at = 0, end; (end = before.find('\n', at)) != std::string::npos; at = end + 1)
    {
      tell(before.substr(at, end - at), false);
    }
  }
  if (!this->StageTimes.empty())
  {
    this->StageTimes.back().Executed = executed;
  }
  if (messages.HasError())
  {
    return messages.GetFirstError();
  }
  if (!updated)
  {
    // VTK builds no message while vtkObject::GlobalWarningDisplay is off.
    return std::string(stage->GetClassName()) + " failed without a message" +
      (vtkObject::GetGlobalWarningDisplay() ? "" : " (VTK's warning display is off)");
  }
  vtkDataSet* output = vtkDataSet::SafeDownCast(stage->GetOutputDataObject(0));
  if (!mayBeEmpty && (!output || output->GetNumberOfPoints() == 0))
  {
    return std::string(stage->GetClassName()) + " gave an empty output without a message";
  }
  return std::string();
}

void vtkRAPIllusion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FieldSource: " << this->FieldSource << "\n";
  os << indent << "FieldArrayName: " << (this->FieldArrayName ? this->FieldArrayName : "(none)")
     << "\n";
  os << indent << "Symmetry: " << this->Symmetry << " (used " << this->GetUsedSymmetry() << ")\n";
  os << indent << "PatternType: "
     << vtkRAPPatternSource::GetPatternTypeName(this->GetUsedPatternType())
     << (this->PatternType < 0 ? " (the symmetry's own)" : "") << "\n";
  os << indent << "TilingMode: " << this->TilingMode << "\n";
  os << indent << "View: " << GetViewName(this->View) << "\n";
  os << indent << "Roll: " << this->Roll << "\n";
  os << indent << "FrameFill: " << this->FrameFill << "\n";
  os << indent << "ViewDirection: " << this->ViewDirection[0] << " " << this->ViewDirection[1]
     << " " << this->ViewDirection[2] << "\n";
  os << indent << "ViewUp: " << this->ViewUp[0] << " " << this->ViewUp[1] << " "
     << this->ViewUp[2] << "\n";
  os << indent << "RAPSize: " << this->RAPSize << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "Azimuth: " << this->Azimuth << "\n";
  os << indent << "Elevation: " << this->Elevation << "\n";
  os << indent << "Zoom: " << this->Zoom << "\n";
  os << indent << "UserCamera: " << (this->UserCamera ? "the caller's" : "(none: View chooses)") << "\n";
  os << indent << "ShadingMode: " << this->ShadingMode << "\n";
  os << indent << "FlowAdjust: " << this->FlowAdjust << "\n";
  os << indent << "BackgroundFlow: " << this->BackgroundFlow << "\n";
  os << indent << "UnsharpMask: " << this->UnsharpMask << "\n";
  os << indent << "LIC: " << this->LIC << "\n";
  os << indent << "MemoryLimit: " << this->MemoryLimit << " MiB\n";
  os << indent << "TileSizeTolerance: " << this->TileSizeTolerance << "\n";
  os << indent << "RefineEdgeLength: " << this->RefineEdgeLength << "\n";
  os << indent << "ResolveZeroLines: " << (this->ResolveZeroLines ? "On" : "Off") << "\n";
  os << indent << "CrestScale: " << this->CrestScale << "\n";
  os << indent << "ReuseMesh: " << (this->ReuseMesh ? "On" : "Off") << "\n";
  os << indent << "MeshReused: " << this->MeshReused << "\n";
  os << indent << "FailedStage: " << this->FailedStage << "\n";
}
