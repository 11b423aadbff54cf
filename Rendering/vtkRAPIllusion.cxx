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
#include "vtkWindowToImageFilter.h"

#include "rapOffscreenWindow.h"

#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkRAPIllusion);

vtkRAPIllusion::vtkRAPIllusion()
  : FieldSource(FIELD_VECTORS)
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

std::string vtkRAPIllusion::GetUnavailableStages() const
{
  std::ostringstream out;
  const char* sep = "";
  auto add = [&](const char* what) {
    out << sep << what;
    sep = "; ";
  };
  switch (this->FieldSource)
  {
    default:
      break;
  }
  if (this->Symmetry != 1 && this->Symmetry != 2 && this->Symmetry != 4)
  {
    add("symmetry must be 1, 2 or 4");
  }
  if (this->UnsharpMask)
  {
    add("depth unsharp masking is not available yet");
  }
  if (this->LIC)
  {
    add("LIC is not available yet");
  }
  if (this->ShadingMode == vtkRAPMapper::GOOCH)
  {
    // Available: the mapper does CIELAB Gooch shading itself.
  }
  return out.str();
}

std::string vtkRAPIllusion::GetSkippedStages() const
{
  return this->BackgroundFlow ? "background flow (not available yet)" : "";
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
  const std::string missing = this->GetUnavailableStages();
  if (!missing.empty())
  {
    this->Fail(missing);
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
  this->SetProgressText("field");
  this->UpdateProgress(0.0);
  vtkSmartPointer<vtkPolyData> fieldMesh = input;
  vtkSmartPointer<vtkPolyData> curves;
  std::string fieldName = this->FieldArrayName ? this->FieldArrayName : "";
  if (this->FieldSource == FIELD_CURVATURE)
  {
    this->SetProgressText("curvature");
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
      this->SetProgressText("crest lines");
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
    this->SetProgressText("propagate");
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
  this->SetProgressText("orient");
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

  // Stage 3: reverse whole regions where opposing flows show best from here.
  if (this->FlowAdjust && orient->GetNumberOfRegions() > 1)
  {
    this->SetProgressText("flow adjust");
    vtkNew<vtkFlowAdjust> adjust;
    adjust->SetInputData(this->ProcessedMesh);
    adjust->SetCamera(camera);
    adjust->SetAspectRatio(static_cast<double>(this->ImageSize[0]) / this->ImageSize[1]);
    const std::string adjustError = this->RunStage(adjust, 0.8, 0.85);
    if (!adjustError.empty())
    {
      this->Fail("flow adjustment failed: " + adjustError);
      return 0;
    }
    this->ProcessedMesh->ShallowCopy(adjust->GetOutput());
  }

  // Stage 4: RAP placement and rendering.
  this->SetProgressText("render");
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
  this->UpdateProgress(0.95);

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  output->ShallowCopy(grab->GetOutput());
  output->GetPointData()->GetScalars()->SetName("Illusion");
  this->UpdateProgress(1.0);
  return 1;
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
