#include "vtkRAPIllusion.h"

#include "vtkRAPMapper.h"
#include "vtkCrestLines.h"
#include "vtkFlowAdjust.h"
#include "vtkPrincipalCurvatures.h"
#include "vtkTensorFieldPropagate.h"
#include "vtkRAPOrient.h"
#include "vtkRAPPatternSource.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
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

#include "rapImageEnhancements.h"
#include "rapOffscreenWindow.h"

#include <cmath>

vtkStandardNewMacro(vtkRAPIllusion);

namespace
{
vtkSmartPointer<vtkImageData> GrabRGB(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}
}

vtkRAPIllusion::vtkRAPIllusion()
  : FieldSource(FIELD_CREST)
  , FieldArrayName(nullptr)
  , Symmetry(2)
  , PatternType(vtkRAPPatternSource::QUAD)
  , RAPSize(48.0)
  , Azimuth(0.0)
  , Elevation(0.0)
  , Zoom(1.0)
  , ShadingMode(vtkRAPMapper::PHONG)
  , FlowAdjust(true)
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
{
  this->SetNumberOfInputPorts(2);
  this->ImageSize[0] = 1920;
  this->ImageSize[1] = 1080;
}

vtkRAPIllusion::~vtkRAPIllusion()
{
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

vtkPolyData* vtkRAPIllusion::GetProcessedMesh()
{
  return this->ProcessedMesh;
}

std::string vtkRAPIllusion::GetSettingsError() const
{
  if (this->Symmetry != 1 && this->Symmetry != 2 && this->Symmetry != 4)
  {
    return "symmetry must be 1, 2 or 4, not " + std::to_string(this->Symmetry);
  }
  if (this->FieldSource == FIELD_VECTORS || this->FieldSource == FIELD_TENSORS)
  {
    if (!this->FieldArrayName || !*this->FieldArrayName)
    {
      return "the vector and tensor field sources need a point array name";
    }
  }
  return "";
}

void vtkRAPIllusion::BeginStage(const char* name)
{
  const double now = vtkTimerLog::GetUniversalTime();
  if (!this->StageTimes.empty() && this->StageTimes.back().second < 0.0)
  {
    this->StageTimes.back().second = now - this->StageStart;
  }
  if (name)
  {
    this->StageTimes.emplace_back(name, -1.0);
    this->StageStart = now;
    this->SetProgressText(name);
  }
}

void vtkRAPIllusion::Fail(const std::string& message)
{
  this->LastErrorText = message;
  vtkErrorMacro(<< message);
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

int vtkRAPIllusion::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->LastErrorText.clear();
  this->NumberOfCurves = 0;
  this->OppositeShare = this->AlignedShare = this->UnadjustedOppositeShare = 0.0;
  this->VisibleCurveLength = this->NeutralShare = 0.0;
  this->NumberOfRegions = 0;
  this->StageTimes.clear();
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  this->ProcessedMesh = vtkSmartPointer<vtkPolyData>::New();
  output->Initialize();

  if (this->ImageSize[0] < 16 || this->ImageSize[1] < 16 || this->ImageSize[0] > 16384 ||
    this->ImageSize[1] > 16384)
  {
    this->Fail("image size " + std::to_string(this->ImageSize[0]) + "x" +
      std::to_string(this->ImageSize[1]) + " is outside 16x16 to 16384x16384");
    return 0;
  }
  const std::string settings = this->GetSettingsError();
  if (!settings.empty())
  {
    this->Fail(settings);
    return 0;
  }
  if (!input || input->GetNumberOfPoints() == 0)
  {
    this->Fail("the mesh is empty (no points)");
    return 0;
  }
  if (input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    this->Fail("the mesh has no polygons (" + std::to_string(input->GetNumberOfCells()) +
      " cells, none of them triangles, quads or polygons)");
    return 0;
  }

  // The scene first: the RAP size in pixels fixes the tiles' size on the
  // surface through the camera.
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.5, 0.5, 0.5);
  std::string windowError;
  vtkSmartPointer<vtkRenderWindow> window = rap::NewOffscreenRenderWindow(windowError);
  if (!window)
  {
    this->Fail("cannot render: " + windowError);
    return 0;
  }
  window->SetMultiSamples(8);
  window->SetSize(this->ImageSize[0], this->ImageSize[1]);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, 0.0, 1.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  double bounds[6];
  input->GetBounds(bounds);
  renderer->ResetCamera(bounds);
  camera->Azimuth(this->Azimuth);
  camera->Elevation(this->Elevation);
  camera->OrthogonalizeViewUp();
  camera->Zoom(this->Zoom);
  const double pixelsPerUnit = this->ImageSize[1] /
    (2.0 * camera->GetDistance() * std::tan(0.5 * camera->GetViewAngle() * 3.14159265358979 / 180.0));

  // Stage 1: the field, as a point array of fieldMesh, and the salient curves
  // that separate regions (crest lines or the user's curves), if any.
  this->BeginStage("field");
  this->UpdateProgress(0.0);
  vtkSmartPointer<vtkPolyData> fieldMesh = input;
  vtkSmartPointer<vtkPolyData> curves;
  std::string fieldName = this->FieldArrayName ? this->FieldArrayName : "";
  if (this->FieldSource == FIELD_CURVATURE)
  {
    this->BeginStage("curvature");
    vtkNew<vtkPrincipalCurvatures> curvatures;
    curvatures->SetInputData(input);
    // Raw per-face estimates are noisy near umbilics; two passes settle them.
    curvatures->SetSmoothingIterations(2);
    const std::string error = this->RunStage(curvatures, 0.0, 0.15);
    if (!error.empty())
    {
      this->Fail("principal curvatures failed: " + error);
      return 0;
    }
    fieldMesh = curvatures->GetOutput();
    fieldName = curvatures->GetTensorArrayName();
  }
  else if (this->FieldSource == FIELD_CREST || this->FieldSource == FIELD_CURVES)
  {
    if (this->FieldSource == FIELD_CREST)
    {
      this->BeginStage("crest lines");
      vtkNew<vtkCrestLines> crest;
      crest->SetInputData(input);
      const std::string error = this->RunStage(crest, 0.0, 0.1);
      if (!error.empty() && error != "the stage produced an empty output")
      {
        this->Fail("crest lines failed: " + error);
        return 0;
      }
      curves = crest->GetOutput();
    }
    else
    {
      curves = vtkPolyData::GetData(inputVector[1]);
      if (!curves || curves->GetNumberOfLines() == 0)
      {
        this->Fail("the curves field source needs polylines (input port 1), and none were given");
        return 0;
      }
    }
    this->NumberOfCurves = curves ? curves->GetNumberOfLines() : 0;
    this->BeginStage("propagate");
    vtkNew<vtkTensorFieldPropagate> propagate;
    propagate->SetInputData(input);
    propagate->SetSymmetryOrder(this->Symmetry);
    if (this->NumberOfCurves > 0)
    {
      propagate->SetConstraintCurvesData(curves);
    }
    else
    {
      // A surface without crests (a sphere, a plane) still gets a field: the
      // smoothest one.
      curves = nullptr;
    }
    const std::string error = this->RunStage(propagate, 0.1, 0.3);
    if (!error.empty())
    {
      this->Fail("propagating the field failed: " + error);
      return 0;
    }
    fieldMesh = propagate->GetOutput();
    fieldName = propagate->GetFieldTensorArrayName();
  }
  else
  {
    vtkDataArray* field = input->GetPointData()->GetArray(fieldName.c_str());
    if (!field)
    {
      std::string available;
      for (int i = 0; i < input->GetPointData()->GetNumberOfArrays(); ++i)
      {
        const char* name = input->GetPointData()->GetArrayName(i);
        available += std::string(available.empty() ? "" : ", ") + (name ? name : "(unnamed)");
      }
      this->Fail("the mesh has no point array '" + fieldName +
        "' (point arrays: " + (available.empty() ? "none" : available) + ")");
      return 0;
    }
    const int components = field->GetNumberOfComponents();
    if (this->FieldSource == FIELD_VECTORS && components != 3)
    {
      this->Fail("point array '" + fieldName + "' has " + std::to_string(components) +
        " components; vectors need 3");
      return 0;
    }
    if (this->FieldSource == FIELD_TENSORS && components != 6 && components != 9)
    {
      this->Fail("point array '" + fieldName + "' has " + std::to_string(components) +
        " components; symmetric tensors need 6 or 9");
      return 0;
    }
  }

  // Stage 2: one direction per region, field-aligned tiles.
  this->BeginStage("orient");
  vtkNew<vtkRAPOrient> orient;
  orient->SetInputData(fieldMesh);
  orient->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, fieldName.c_str());
  orient->SetSymmetry(this->Symmetry);
  orient->SetRAPSize(this->RAPSize / pixelsPerUnit);
  if (curves)
  {
    orient->SetCurvesData(curves);
  }
  const std::string orientError = this->RunStage(orient, 0.3, 0.8);
  if (!orientError.empty())
  {
    this->Fail("orienting the field failed: " + orientError);
    return 0;
  }
  this->ProcessedMesh->ShallowCopy(orient->GetOutput());

  // Stage 3: turn whole regions where opposing flows show best from here,
  // and measure what the picture shows along the curves.
  this->NumberOfRegions = orient->GetNumberOfRegions();
  this->BeginStage("flow adjust");
  vtkNew<vtkFlowAdjust> adjust;
  adjust->SetInputData(this->ProcessedMesh);
  vtkNew<vtkPolyData> meshCurves;
  meshCurves->ShallowCopy(orient->GetOutput(2));
  adjust->SetCurvesData(meshCurves);
  adjust->SetSideOffset(std::max(2.0, 0.05 * this->RAPSize));
  adjust->SetCamera(camera);
  adjust->SetImageSize(this->ImageSize);
  adjust->SetSymmetry(this->Symmetry);
  adjust->SetAdjust(this->FlowAdjust);
  const std::string adjustError = this->RunStage(adjust, 0.8, 0.85);
  if (!adjustError.empty())
  {
    this->Fail("flow adjustment failed: " + adjustError);
    return 0;
  }
  this->ProcessedMesh->ShallowCopy(adjust->GetOutput());
  this->OppositeShare = adjust->GetOppositeShare();
  this->AlignedShare = adjust->GetAlignedShare();
  this->UnadjustedOppositeShare = adjust->GetUnadjustedOppositeShare();
  this->VisibleCurveLength = adjust->GetVisibleCurveLength();
  this->NeutralShare = adjust->GetNeutralShare();

  // Stage 4: RAP placement and rendering.
  this->BeginStage("render");
  this->UpdateProgress(0.8);
  vtkNew<vtkRAPMapper> mapper;
  mapper->SetInputData(this->ProcessedMesh);
  mapper->GetDefaultPatternSource()->SetPatternType(this->PatternType);
  mapper->SetShadingMode(this->ShadingMode);
  mapper->SetScreenSizeRange(this->RAPSize / 1.41421356, this->RAPSize * 1.41421356);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(0.0);
  renderer->AddActor(actor);
  renderer->ResetCameraClippingRange();
  window->Render();
  this->UpdateProgress(0.9);
  output->ShallowCopy(GrabRGB(window));
  if (this->BackgroundFlow || this->UnsharpMask || this->LIC)
  {
    this->BeginStage("enhance");
    this->Enhance(window, renderer, actor, output);
  }
  this->BeginStage(nullptr);
  output->GetPointData()->GetScalars()->SetName("Illusion");
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRAPIllusion::Enhance(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkActor* actor, vtkImageData* picture)
{
  const int w = this->ImageSize[0], h = this->ImageSize[1];
  vtkNew<vtkFloatArray> zbuffer;
  window->GetZbufferData(0, 0, w - 1, h - 1, zbuffer);

  // A second pass renders each surface pixel's projected motion direction,
  // encoded as a colour (x, y in red and green, blue marks the surface).
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkMatrix4x4* m =
    camera->GetCompositeProjectionTransformMatrix(static_cast<double>(w) / h, -1, 1);
  vtkPolyData* mesh = this->ProcessedMesh;
  vtkDataArray* directions = mesh->GetPointData()->GetArray("RAPDirection");
  vtkNew<vtkUnsignedCharArray> encoded;
  encoded->SetNumberOfComponents(3);
  encoded->SetNumberOfTuples(mesh->GetNumberOfPoints());
  const double eps = 1e-3 * mesh->GetLength();
  auto toPixels = [&](const double p[3], double q[2]) {
    double in[4] = { p[0], p[1], p[2], 1.0 }, out[4];
    m->MultiplyPoint(in, out);
    q[0] = 0.5 * w * out[0] / out[3];
    q[1] = 0.5 * h * out[1] / out[3];
  };
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3], d[3] = { 0, 0, 0 }, q0[2], q1[2];
    mesh->GetPoint(i, p);
    if (directions)
    {
      directions->GetTuple(i, d);
    }
    const double p1[3] = { p[0] + eps * d[0], p[1] + eps * d[1], p[2] + eps * d[2] };
    toPixels(p, q0);
    toPixels(p1, q1);
    double dx = q1[0] - q0[0], dy = q1[1] - q0[1];
    const double len = std::hypot(dx, dy);
    dx = len > 0.0 ? dx / len : 0.0;
    dy = len > 0.0 ? dy / len : 0.0;
    encoded->SetTuple3(i, 127.5 + 127.5 * dx, 127.5 + 127.5 * dy, 255);
  }
  vtkNew<vtkPolyData> flow;
  flow->ShallowCopy(mesh);
  flow->GetPointData()->SetScalars(encoded);
  vtkNew<vtkPolyDataMapper> flowMapper;
  flowMapper->SetInputData(flow);
  flowMapper->SetColorModeToDirectScalars();
  flowMapper->ScalarVisibilityOn();
  vtkMapper* rapMapper = actor->GetMapper();
  actor->SetMapper(flowMapper);
  actor->GetProperty()->LightingOff();
  double background[3];
  renderer->GetBackground(background);
  renderer->SetBackground(0.0, 0.0, 0.0);
  window->Render();
  vtkSmartPointer<vtkImageData> flowImage = GrabRGB(window);
  actor->SetMapper(rapMapper);
  actor->GetProperty()->LightingOn();
  renderer->SetBackground(background);

  cv::Mat rgb(h, w, CV_8UC3, picture->GetScalarPointer());
  cv::Mat mask(h, w, CV_8U), direction(h, w, CV_32FC2), depth(h, w, CV_32F);
  const unsigned char* f = static_cast<unsigned char*>(flowImage->GetScalarPointer());
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const unsigned char* px = f + (static_cast<size_t>(y) * w + x) * 3;
      const bool surface = px[2] > 250;
      mask.at<uchar>(y, x) = surface ? 255 : 0;
      cv::Vec2f d(px[0] / 127.5f - 1.0f, px[1] / 127.5f - 1.0f);
      const float len = std::sqrt(d.dot(d));
      direction.at<cv::Vec2f>(y, x) = surface && len > 0.2f ? d / len : cv::Vec2f(0.0f, 0.0f);
      depth.at<float>(y, x) = zbuffer->GetValue(static_cast<vtkIdType>(y) * w + x);
    }
  }
  if (this->BackgroundFlow)
  {
    // The background is one more region, flowing against the surface across
    // the silhouette, in complementary colours (brick red and cyan keep the
    // dark and light bands' luminances).
    vtkNew<vtkRAPPatternSource> patterns;
    patterns->SetPatternType(this->PatternType);
    patterns->SetDarkColor(210 / 255.0, 75 / 255.0, 60 / 255.0);
    patterns->SetLightColor(110 / 255.0, 215 / 255.0, 215 / 255.0);
    patterns->Update();
    vtkImageData* volume = patterns->GetOutput();
    int dims[3];
    volume->GetDimensions(dims);
    const auto* texels = static_cast<const std::uint8_t*>(volume->GetScalarPointer());
    const std::vector<std::uint8_t> slices(texels, texels + static_cast<size_t>(dims[0]) * dims[1] * dims[2] * 4);
    const cv::Mat field = rap::BackgroundField(direction, mask, 8);
    rap::BrickTiles(rgb, mask, field, this->RAPSize, slices, dims[0], dims[2]);
  }
  if (this->UnsharpMask)
  {
    rap::DepthUnsharpMask(rgb, depth, mask, 0.012 * h, 1.0);
  }
  if (this->LIC)
  {
    const cv::Mat lic = rap::LineIntegralConvolution(
      direction, mask, std::max(4, static_cast<int>(0.4 * this->RAPSize)), 1u);
    rap::BlendLIC(rgb, lic, mask, 0.4);
  }
}

std::string vtkRAPIllusion::RunStage(vtkAlgorithm* stage, double from, double to)
{
  struct Watch
  {
    vtkRAPIllusion* Self;
    double From, To;
    std::string Error;
  } watch{ this, from, to, {} };
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&watch);
  progress->SetCallback([](vtkObject* caller, unsigned long, void* client, void*) {
    auto* w = static_cast<Watch*>(client);
    const double p = static_cast<vtkAlgorithm*>(caller)->GetProgress();
    w->Self->UpdateProgress(w->From + p * (w->To - w->From));
  });
  vtkNew<vtkCallbackCommand> error;
  error->SetClientData(&watch);
  error->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    auto* w = static_cast<Watch*>(client);
    if (w->Error.empty() && call)
    {
      // VTK's text is "ERROR: In file, line N\nclass (ptr): message\n\n".
      std::string text = static_cast<const char*>(call);
      const size_t colon = text.find("): ");
      text = colon == std::string::npos ? text : text.substr(colon + 3);
      w->Error = text.substr(0, text.find('\n'));
    }
  });
  const unsigned long p = stage->AddObserver(vtkCommand::ProgressEvent, progress);
  const unsigned long e = stage->AddObserver(vtkCommand::ErrorEvent, error);
  stage->Update();
  stage->RemoveObserver(p);
  stage->RemoveObserver(e);
  if (watch.Error.empty() && stage->GetOutputDataObject(0) &&
    vtkPolyData::SafeDownCast(stage->GetOutputDataObject(0)) &&
    vtkPolyData::SafeDownCast(stage->GetOutputDataObject(0))->GetNumberOfPoints() == 0)
  {
    watch.Error = "the stage produced an empty output";
  }
  return watch.Error;
}

void vtkRAPIllusion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FieldSource: " << this->FieldSource << "\n";
  os << indent << "FieldArrayName: " << (this->FieldArrayName ? this->FieldArrayName : "(none)")
     << "\n";
  os << indent << "Symmetry: " << this->Symmetry << "\n";
  os << indent << "PatternType: " << vtkRAPPatternSource::GetPatternTypeName(this->PatternType)
     << "\n";
  os << indent << "RAPSize: " << this->RAPSize << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "Azimuth: " << this->Azimuth << "\n";
  os << indent << "Elevation: " << this->Elevation << "\n";
  os << indent << "Zoom: " << this->Zoom << "\n";
  os << indent << "ShadingMode: " << this->ShadingMode << "\n";
  os << indent << "FlowAdjust: " << this->FlowAdjust << "\n";
  os << indent << "BackgroundFlow: " << this->BackgroundFlow << "\n";
  os << indent << "UnsharpMask: " << this->UnsharpMask << "\n";
  os << indent << "LIC: " << this->LIC << "\n";
}
