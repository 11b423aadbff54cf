#include "vtkRAPStreetArt.h"

#include "vtkRAPIllusion.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTexture.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include "rapMessageObserver.h"
#include "rapOffscreenWindow.h"
#include "rapPolyData.h"
#include "rapScaledPNG.h"
#include "rapStreetArt.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

vtkStandardNewMacro(vtkRAPStreetArt);

namespace
{
// The preview's surroundings: the pavement round the painting, the sky.
const double kPavement[3] = { 0.36, 0.36, 0.34 };
const double kSky[3] = { 0.80, 0.84, 0.88 };
// The largest ground picture side the preview lays on its plane as it is.
const int kPreviewTexture = 8192;
// Ground pictures beyond this many pixels are refused (3 bytes each).
const double kMaxGroundPixels = 1.0e9;

std::string Number(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

rap::StreetScene Scene(const vtkRAPStreetArt* self)
{
  rap::StreetScene scene;
  auto* s = const_cast<vtkRAPStreetArt*>(self);
  scene.EyeHeight = s->GetEyeHeight();
  scene.EyeDistance = s->GetEyeDistance();
  scene.EyeAzimuth = s->GetEyeAzimuth();
  scene.GroundWidth = s->GetGroundSize()[0];
  scene.GroundLength = s->GetGroundSize()[1];
  return scene;
}

// The surface's points that its cells use, the non-finite left out.
std::vector<Eigen::Vector3d> ModelPoints(vtkPolyData* surface)
{
  const std::vector<char> used = rap::SurfacePoints(surface);
  std::vector<Eigen::Vector3d> points;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    if (used[i] && std::isfinite(p[0] + p[1] + p[2]))
    {
      points.emplace_back(p[0], p[1], p[2]);
    }
  }
  return points;
}

// The eye's view in the model's coordinates, into camera: the picture of a
// rotated and uniformly scaled scene through the camera moved with it is the
// same, and the model keeps its own arrays (vectors, tensors) untouched.
void ViewInModel(vtkCamera* eyeCamera, const rap::ModelPlacement& placement, vtkCamera* camera)
{
  auto toModel = [&placement](const double w[3]) {
    return Eigen::Vector3d(
      placement.Rotation.transpose() * (Eigen::Vector3d(w[0], w[1], w[2]) - placement.Position) /
        placement.Scale +
      placement.ModelCentre);
  };
  const Eigen::Vector3d modelEye = toModel(eyeCamera->GetPosition());
  const Eigen::Vector3d modelFocal = toModel(eyeCamera->GetFocalPoint());
  double viewUp[3];
  eyeCamera->GetViewUp(viewUp);
  const Eigen::Vector3d modelUp =
    placement.Rotation.transpose() * Eigen::Vector3d(viewUp[0], viewUp[1], viewUp[2]);
  camera->SetPosition(modelEye.data());
  camera->SetFocalPoint(modelFocal.data());
  camera->SetViewUp(modelUp.data());
  camera->SetViewAngle(eyeCamera->GetViewAngle());
}

// A cv::Mat view of an unsigned char image's scalars (VTK row order).
cv::Mat View(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  const int c = image->GetNumberOfScalarComponents();
  return cv::Mat(dims[1], dims[0], CV_8UC(c), image->GetScalarPointer());
}

vtkSmartPointer<vtkImageData> NewPicture(const cv::Mat& rgb)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(rgb.cols, rgb.rows, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  rgb.copyTo(View(image));
  return image;
}

// The pavement: four quads round the painting out to reach metres.
vtkSmartPointer<vtkPolyData> Pavement(double halfWidth, double halfLength, double reach)
{
  const double inner[4][2] = { { -halfWidth, -halfLength }, { halfWidth, -halfLength },
    { halfWidth, halfLength }, { -halfWidth, halfLength } };
  const double outer[4][2] = { { -reach, -reach }, { reach, -reach }, { reach, reach },
    { -reach, reach } };
  vtkNew<vtkPoints> points;
  for (int k = 0; k < 4; ++k)
  {
    points->InsertNextPoint(inner[k][0], inner[k][1], 0.0);
  }
  for (int k = 0; k < 4; ++k)
  {
    points->InsertNextPoint(outer[k][0], outer[k][1], 0.0);
  }
  vtkNew<vtkCellArray> quads;
  for (vtkIdType k = 0; k < 4; ++k)
  {
    const vtkIdType quad[4] = { k, 4 + k, 4 + (k + 1) % 4, (k + 1) % 4 };
    quads->InsertNextCell(4, quad);
  }
  auto pavement = vtkSmartPointer<vtkPolyData>::New();
  pavement->SetPoints(points);
  pavement->SetPolys(quads);
  return pavement;
}
}

vtkRAPStreetArt::vtkRAPStreetArt()
  : EyeHeight(1.6)
  , EyeDistance(4.0)
  , EyeAzimuth(0.0)
  , PixelsPerMetre(200.0)
  , ModelSize(0.0)
  , ModelBase(0.0)
  , ModelTilt(0.0)
  , PaintedShare(0.0)
  , NarrowestBand(0.0)
  , PlacedSize(0.0)
  , Illusion(vtkSmartPointer<vtkRAPIllusion>::New())
  , EyeCamera(vtkSmartPointer<vtkCamera>::New())
  , IllusionCamera(vtkSmartPointer<vtkCamera>::New())
  , ModelToGround(vtkSmartPointer<vtkMatrix4x4>::New())
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  this->GroundSize[0] = 2.0;
  this->GroundSize[1] = 3.0;
  std::fill(this->GroundToEye, this->GroundToEye + 9, 0.0);
}

vtkRAPStreetArt::~vtkRAPStreetArt() = default;

int vtkRAPStreetArt::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

void vtkRAPStreetArt::SetCurvesConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkRAPStreetArt::SetCurvesData(vtkPolyData* curves)
{
  this->SetInputData(1, curves);
}

vtkImageData* vtkRAPStreetArt::GetGroundPicture()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(0));
}

vtkImageData* vtkRAPStreetArt::GetPreview()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(1));
}

vtkRAPIllusion* vtkRAPStreetArt::GetIllusion()
{
  return this->Illusion;
}

vtkMTimeType vtkRAPStreetArt::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Illusion->GetMTime());
}

vtkCamera* vtkRAPStreetArt::GetEyeCamera()
{
  return this->EyeCamera;
}

vtkMatrix4x4* vtkRAPStreetArt::GetModelToGround()
{
  return this->ModelToGround;
}

vtkImageData* vtkRAPStreetArt::GetEyePicture()
{
  return this->Illusion->GetOutput();
}

void vtkRAPStreetArt::GetGroundToEye(double h[9]) const
{
  std::copy(this->GroundToEye, this->GroundToEye + 9, h);
}

void vtkRAPStreetArt::GroundPixels(int& nx, int& ny) const
{
  nx = std::max(1, static_cast<int>(std::lround(
                     std::min(this->GroundSize[0] * this->PixelsPerMetre, 1e9))));
  ny = std::max(1, static_cast<int>(std::lround(
                     std::min(this->GroundSize[1] * this->PixelsPerMetre, 1e9))));
}

std::string vtkRAPStreetArt::GetSettingsError() const
{
  const std::pair<const char*, double> positive[5] = { { "EyeHeight", this->EyeHeight },
    { "EyeDistance", this->EyeDistance }, { "GroundSize (width)", this->GroundSize[0] },
    { "GroundSize (length)", this->GroundSize[1] }, { "PixelsPerMetre", this->PixelsPerMetre } };
  for (const auto& setting : positive)
  {
    if (!(setting.second > 0.0) || !std::isfinite(setting.second))
    {
      return std::string(setting.first) + " is " + Number(setting.second) +
        "; it must be a positive finite number";
    }
  }
  const std::pair<const char*, double> finite[4] = { { "EyeAzimuth", this->EyeAzimuth },
    { "ModelSize", this->ModelSize }, { "ModelBase", this->ModelBase },
    { "ModelTilt", this->ModelTilt } };
  for (const auto& setting : finite)
  {
    if (!std::isfinite(setting.second))
    {
      return std::string(setting.first) + " is " + Number(setting.second) +
        "; it must be a finite number";
    }
  }
  if (this->ModelSize < 0.0)
  {
    return "ModelSize is " + Number(this->ModelSize) + "; it must be 0 (fit) or positive";
  }
  if (!(this->ModelBase < this->EyeHeight))
  {
    return "ModelBase (" + Number(this->ModelBase) + " m) must be below the EyeHeight (" +
      Number(this->EyeHeight) + " m): nothing at or above the eye can be painted on the ground";
  }
  int nx, ny;
  this->GroundPixels(nx, ny);
  if (static_cast<double>(nx) * ny > kMaxGroundPixels || nx > 1000000 || ny > 1000000)
  {
    return "a " + Number(this->GroundSize[0]) + " x " + Number(this->GroundSize[1]) +
      " m ground picture at " + Number(this->PixelsPerMetre) + " PixelsPerMetre has " +
      Number(static_cast<double>(nx) * ny) + " pixels, more than " + Number(kMaxGroundPixels) +
      "; lower PixelsPerMetre";
  }
  return "";
}

void vtkRAPStreetArt::Fail(const std::string& stage, const std::string& message)
{
  this->FailedStage = stage;
  this->LastErrorText = message;
  vtkErrorMacro(<< stage << ": " << message);
}

void vtkRAPStreetArt::Warn(const std::string& stage, const std::string& text)
{
  this->WarningText += stage + ": " + text + "\n";
  vtkWarningMacro(<< stage << ": " << text);
}

int vtkRAPStreetArt::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  int nx, ny;
  this->GroundPixels(nx, ny);
  const int ground[6] = { 0, nx - 1, 0, ny - 1, 0, 0 };
  vtkInformation* groundInfo = outputVector->GetInformationObject(0);
  groundInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), ground, 6);
  const double spacing[3] = { 1.0 / this->PixelsPerMetre, 1.0 / this->PixelsPerMetre, 1.0 };
  const double origin[3] = { (0.5 - 0.5 * nx) / this->PixelsPerMetre,
    (0.5 - 0.5 * ny) / this->PixelsPerMetre, 0.0 };
  groundInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  groundInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(groundInfo, VTK_UNSIGNED_CHAR, 3);
  const int* size = this->Illusion->GetImageSize();
  const int eye[6] = { 0, size[0] - 1, 0, size[1] - 1, 0, 0 };
  vtkInformation* previewInfo = outputVector->GetInformationObject(1);
  previewInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), eye, 6);
  vtkDataObject::SetPointDataActiveScalarInfo(previewInfo, VTK_UNSIGNED_CHAR, 3);
  return 1;
}

bool vtkRAPStreetArt::PlaceEye(vtkPolyData* surface)
{
  const rap::StreetScene scene = Scene(this);
  const std::vector<Eigen::Vector3d> points = ModelPoints(surface);
  rap::ModelPlacement placement;
  std::string error;
  if (!rap::PlaceModel(scene, points, this->ModelSize, this->ModelBase, this->ModelTilt,
        placement, this->PaintedShare, error))
  {
    this->Fail("placement", error);
    return false;
  }
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const Eigen::Vector3d& m : points)
  {
    lo = lo.cwiseMin(m);
    hi = hi.cwiseMax(m);
  }
  this->PlacedSize = placement.Scale * (hi - lo).maxCoeff();
  const std::array<double, 16> matrix = placement.Matrix();
  this->ModelToGround->DeepCopy(matrix.data());

  // The eye looks at the model's centre (where vtkRAPIllusion holds the RAP
  // size) and sees the whole rectangle and the model.
  const Eigen::Vector3d eye = scene.Eye();
  const Eigen::Vector3d focal = placement.Position;
  const std::array<Eigen::Vector3d, 4> corners = scene.Corners();
  std::vector<Eigen::Vector3d> seen(corners.begin(), corners.end());
  for (const Eigen::Vector3d& m : points)
  {
    seen.push_back(placement.Apply(m));
  }
  const int* size = this->Illusion->GetImageSize();
  const double angle =
    rap::FitViewAngle(eye, focal, seen, static_cast<double>(size[0]) / size[1], 0.03);
  if (!(angle > 0.0) || angle > 150.0)
  {
    this->Fail("placement",
      "the eye (" + Number(this->EyeHeight) + " m high, " + Number(this->EyeDistance) +
        " m from the painting's centre) cannot see the whole rectangle and the model in one "
        "view under 150 degrees; stand farther away or higher");
    return false;
  }
  Eigen::Vector3d up(0.0, 0.0, 1.0);
  if ((focal - eye).normalized().cross(up).norm() < 1e-3)
  {
    up = scene.Heading(); // looking straight down
  }
  this->EyeCamera->SetPosition(eye.data());
  this->EyeCamera->SetFocalPoint(focal.data());
  this->EyeCamera->SetViewUp(up.data());
  this->EyeCamera->SetViewAngle(angle);
  this->EyeCamera->OrthogonalizeViewUp();

  // One camera, moved: the illusion runs again only when the view changed.
  vtkCamera* camera = this->IllusionCamera;
  ViewInModel(this->EyeCamera, placement, camera);
  if (this->Illusion->GetUserCamera() != camera)
  {
    this->Illusion->SetUserCamera(camera);
  }
  return true;
}

bool vtkRAPStreetArt::CheckInput(vtkPolyData* surface)
{
  const std::string settings = this->GetSettingsError();
  if (!settings.empty())
  {
    this->Fail("street art", settings);
    return false;
  }
  if (!surface || surface->GetNumberOfPoints() == 0)
  {
    this->Fail("input", "the mesh is empty (no points)");
    return false;
  }
  if (surface->GetNumberOfPolys() + surface->GetNumberOfStrips() == 0)
  {
    this->Fail("input", "the mesh has no polygons (" + std::to_string(surface->GetNumberOfCells()) +
        " cells, none of them triangles, quads or polygons)");
    return false;
  }
  std::string error;
  if (!rap::CheckPointIds(surface, error))
  {
    this->Fail("input", error);
    return false;
  }
  return true;
}

vtkImageData* vtkRAPStreetArt::RunIllusion(vtkPolyData* surface, vtkPolyData* curves)
{
  // The illusion seen from the eye, its stages' progress in [0, 0.8] of ours.
  this->Illusion->SetInputData(surface);
  if (curves)
  {
    this->Illusion->SetCurvesData(curves);
  }
  struct Forward
  {
    vtkRAPStreetArt* Self;
  } forward{ this };
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&forward);
  progress->SetCallback([](vtkObject* caller, unsigned long, void* client, void*) {
    auto* self = static_cast<Forward*>(client)->Self;
    auto* illusion = static_cast<vtkAlgorithm*>(caller);
    self->SetProgressText(illusion->GetProgressText());
    self->UpdateProgress(0.8 * illusion->GetProgress());
  });
  const unsigned long tag = this->Illusion->AddObserver(vtkCommand::ProgressEvent, progress);
  rap::MessageObserver messages;
  messages.SetCallback([this](const rap::Message& m) {
    if (!m.IsError)
    {
      this->WarningText += m.Text + "\n";
      vtkWarningMacro(<< m.Text);
    }
  });
  messages.Watch(this->Illusion);
  this->Illusion->Update();
  this->Illusion->RemoveObserver(tag);
  if (this->Illusion->GetFailedStage()[0] != '\0')
  {
    this->Fail(this->Illusion->GetFailedStage(), this->Illusion->GetLastErrorText());
    return nullptr;
  }
  vtkImageData* eyePicture = this->Illusion->GetOutput();
  if (!eyePicture || eyePicture->GetNumberOfPoints() == 0)
  {
    this->Fail("render", messages.HasError() ? messages.GetFirstError() : "no picture came out");
    return nullptr;
  }
  return eyePicture;
}

void vtkRAPStreetArt::PaintGroundPicture(vtkImageData* eyePicture, vtkImageData* ground)
{
  // Each ground pixel shows what the eye sees there.
  int nx, ny, eyeSize[3];
  this->GroundPixels(nx, ny);
  eyePicture->GetDimensions(eyeSize);
  vtkMatrix4x4* composite = this->EyeCamera->GetCompositeProjectionTransformMatrix(
    static_cast<double>(eyeSize[0]) / eyeSize[1], -1.0, 1.0);
  const cv::Matx33d h = rap::GroundToEyePixels(composite->GetData(), eyeSize[0], eyeSize[1]) *
    rap::GroundPixelsToMetres(nx, ny, this->PixelsPerMetre);
  std::copy(h.val, h.val + 9, this->GroundToEye);
  const cv::Mat painted = rap::PaintGround(View(eyePicture), h, nx, ny);
  ground->SetDimensions(nx, ny, 1);
  ground->SetSpacing(1.0 / this->PixelsPerMetre, 1.0 / this->PixelsPerMetre, 1.0);
  ground->SetOrigin(
    (0.5 - 0.5 * nx) / this->PixelsPerMetre, (0.5 - 0.5 * ny) / this->PixelsPerMetre, 0.0);
  ground->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  painted.copyTo(View(ground));
  ground->GetPointData()->GetScalars()->SetName("GroundPicture");
  // The black and white bands are a sixth of a RAP (1:2:1:2), and
  // vtkRAPMapper keeps RAPs within a factor sqrt(2) of RAPSize on screen.
  this->NarrowestBand = rap::SmallestStretch(h, nx, ny) * this->Illusion->GetRAPSize() /
    (6.0 * std::sqrt(2.0));
  // A band narrower than a ground pixel cannot be painted: it merges with
  // its neighbours.
  if (this->NarrowestBand < 1.0)
  {
    const double needed = this->PixelsPerMetre / this->NarrowestBand;
    this->Warn("ground", "the narrowest RAP bands are " + Number(this->NarrowestBand) +
        " ground pixels wide near the eye, too narrow to survive; use at least " +
        Number(std::ceil(needed)) + " PixelsPerMetre");
  }
}

int vtkRAPStreetArt::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->FailedStage.clear();
  this->LastErrorText.clear();
  this->WarningText.clear();
  this->PaintedShare = this->NarrowestBand = this->PlacedSize = 0.0;
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* curves = vtkPolyData::GetData(inputVector[1]);
  vtkImageData* ground = vtkImageData::GetData(outputVector, 0);
  vtkImageData* preview = vtkImageData::GetData(outputVector, 1);
  ground->Initialize();
  preview->Initialize();

  this->SetProgressText("street art");
  if (!this->CheckInput(surface))
  {
    return 0;
  }
  this->SetProgressText("placement");
  if (!this->PlaceEye(surface))
  {
    return 0;
  }
  if (this->PaintedShare < 0.999)
  {
    char share[32];
    std::snprintf(share, sizeof share, "%.0f%%", 100.0 * (1.0 - this->PaintedShare));
    this->Warn("placement", std::string("the painting of the model leaves the rectangle (") +
        share + " of its points lie outside and are cut); lower ModelSize or use 0 to fit");
  }

  vtkImageData* eyePicture = this->RunIllusion(surface, curves);
  if (!eyePicture)
  {
    return 0;
  }
  this->SetProgressText("ground");
  this->UpdateProgress(0.8);
  this->PaintGroundPicture(eyePicture, ground);

  this->SetProgressText("preview");
  this->UpdateProgress(0.9);
  if (!this->RenderPreview(ground, preview))
  {
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

bool vtkRAPStreetArt::RenderPreview(vtkImageData* ground, vtkImageData* preview)
{
  int dims[3];
  ground->GetDimensions(dims);
  vtkSmartPointer<vtkImageData> texels = ground;
  if (std::max(dims[0], dims[1]) > kPreviewTexture)
  {
    // Beyond what the preview's texture needs (and what GL drivers take).
    const double shrink = static_cast<double>(kPreviewTexture) / std::max(dims[0], dims[1]);
    cv::Mat smaller;
    cv::resize(View(ground), smaller,
      cv::Size(std::max(1, static_cast<int>(dims[0] * shrink)),
        std::max(1, static_cast<int>(dims[1] * shrink))),
      0.0, 0.0, cv::INTER_AREA);
    texels = NewPicture(smaller);
  }
  const double halfWidth = 0.5 * dims[0] / this->PixelsPerMetre;
  const double halfLength = 0.5 * dims[1] / this->PixelsPerMetre;
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-halfWidth, -halfLength, 0.0);
  plane->SetPoint1(halfWidth, -halfLength, 0.0);
  plane->SetPoint2(-halfWidth, halfLength, 0.0);
  vtkNew<vtkTexture> texture;
  texture->SetInputData(texels);
  texture->InterpolateOn();
  vtkNew<vtkPolyDataMapper> paintingMapper;
  paintingMapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> painting;
  painting->SetMapper(paintingMapper);
  painting->SetTexture(texture);
  painting->GetProperty()->LightingOff();
  painting->GetProperty()->SetColor(1.0, 1.0, 1.0);

  const double reach = 50.0 * (this->EyeDistance + this->GroundSize[0] + this->GroundSize[1]);
  vtkNew<vtkPolyDataMapper> pavementMapper;
  pavementMapper->SetInputData(Pavement(halfWidth, halfLength, reach));
  vtkNew<vtkActor> pavement;
  pavement->SetMapper(pavementMapper);
  pavement->GetProperty()->LightingOff();
  pavement->GetProperty()->SetColor(kPavement[0], kPavement[1], kPavement[2]);

  std::string error;
  vtkSmartPointer<vtkRenderWindow> window = rap::NewOffscreenRenderWindow(error);
  if (!window)
  {
    this->Fail("preview", "cannot render: " + error);
    return false;
  }
  const int* size = this->Illusion->GetImageSize();
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(kSky[0], kSky[1], kSky[2]);
  renderer->AddActor(pavement);
  renderer->AddActor(painting);
  window->SetSize(size[0], size[1]);
  window->AddRenderer(renderer);
  renderer->GetActiveCamera()->DeepCopy(this->EyeCamera);
  renderer->ResetCameraClippingRange();
  rap::MessageObserver messages;
  messages.Watch(window);
  messages.Watch(renderer);
  window->Render();
  if (messages.HasError())
  {
    this->Fail("preview", messages.GetFirstError());
    return false;
  }
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  preview->DeepCopy(grab->GetOutput());
  preview->GetPointData()->GetScalars()->SetName("Preview");
  return true;
}

vtkImageData* vtkRAPStreetArt::ComposeOnPhoto(vtkImageData* photo, const double photoCorners[8])
{
  this->Composite = nullptr;
  this->FailedStage.clear();
  this->LastErrorText.clear();
  vtkImageData* ground = this->GetGroundPicture();
  if (!ground || ground->GetNumberOfPoints() == 0)
  {
    this->Fail("photo", "there is no ground picture yet (Update first)");
    return nullptr;
  }
  int dims[3] = { 0, 0, 0 };
  if (photo)
  {
    photo->GetDimensions(dims);
  }
  const int c = photo ? photo->GetNumberOfScalarComponents() : 0;
  if (!photo || dims[0] < 2 || dims[1] < 2 || dims[2] != 1 ||
    photo->GetScalarType() != VTK_UNSIGNED_CHAR || c < 1 || c > 4)
  {
    this->Fail("photo", "the photo must be a 2D picture of 8-bit grey, RGB or RGBA pixels");
    return nullptr;
  }
  for (int k = 0; k < 8; ++k)
  {
    if (!std::isfinite(photoCorners[k]))
    {
      this->Fail("photo", "the photo points must be finite numbers");
      return nullptr;
    }
  }
  cv::Mat rgb;
  const cv::Mat view = View(photo);
  if (c == 1 || c == 2)
  {
    cv::Mat grey;
    cv::extractChannel(view, grey, 0);
    cv::cvtColor(grey, rgb, cv::COLOR_GRAY2RGB);
  }
  else
  {
    cv::Mat channels[4];
    cv::split(view, channels);
    cv::merge(channels, 3, rgb);
  }
  // Image editors count rows from the top; the views count them from the bottom.
  std::array<cv::Point2d, 4> corners;
  for (int k = 0; k < 4; ++k)
  {
    corners[k] = cv::Point2d(photoCorners[2 * k], dims[1] - 1.0 - photoCorners[2 * k + 1]);
  }
  std::string error;
  const cv::Mat composite = rap::ComposeOnPhoto(rgb, View(ground), corners, error);
  if (composite.empty())
  {
    this->Fail("photo", error);
    return nullptr;
  }
  this->Composite = NewPicture(composite);
  this->Composite->GetPointData()->GetScalars()->SetName("Composite");
  return this->Composite;
}

vtkImageData* vtkRAPStreetArt::ComposeOnPhotoFromCamera(vtkImageData* photo, vtkCamera* camera)
{
  vtkImageData* ground = this->GetGroundPicture();
  if (!ground || ground->GetNumberOfPoints() == 0 || !photo)
  {
    // ComposeOnPhoto gives the reason.
    const double none[8] = { 0, 0, 0, 0, 0, 0, 0, 0 };
    return this->ComposeOnPhoto(photo, none);
  }
  camera = camera ? camera : this->EyeCamera.GetPointer();
  int g[3], p[3];
  ground->GetDimensions(g);
  photo->GetDimensions(p);
  // Ground picture pixels to the photo's pixels (VTK's row order), as the
  // ground picture was made from the eye's.
  vtkMatrix4x4* composite = camera->GetCompositeProjectionTransformMatrix(
    static_cast<double>(p[0]) / std::max(p[1], 1), -1.0, 1.0);
  const cv::Matx33d h = rap::GroundToEyePixels(composite->GetData(), p[0], p[1]) *
    rap::GroundPixelsToMetres(g[0], g[1], this->PixelsPerMetre);
  // The picture's outer corners: near-left, near-right, far-right, far-left.
  const double corners[4][2] = { { -0.5, -0.5 }, { g[0] - 0.5, -0.5 },
    { g[0] - 0.5, g[1] - 0.5 }, { -0.5, g[1] - 0.5 } };
  double marked[8];
  for (int k = 0; k < 4; ++k)
  {
    const cv::Vec3d q = h * cv::Vec3d(corners[k][0], corners[k][1], 1.0);
    if (!(q[2] > 0.0))
    {
      this->FailedStage.clear();
      this->LastErrorText.clear();
      this->Composite = nullptr;
      this->Fail("photo", "a corner of the painting is behind the photo's camera");
      return nullptr;
    }
    marked[2 * k] = q[0] / q[2];
    marked[2 * k + 1] = p[1] - 1.0 - q[1] / q[2]; // from the top, as ComposeOnPhoto counts
  }
  return this->ComposeOnPhoto(photo, marked);
}

int vtkRAPStreetArt::WriteGround(const char* fileName)
{
  return this->WriteGroundTiles(fileName, 0.0, 0.0);
}

int vtkRAPStreetArt::WriteGroundTiles(const char* fileName, double paperWidth, double paperHeight)
{
  vtkImageData* ground = this->GetGroundPicture();
  if (!fileName || !*fileName || !ground || ground->GetNumberOfPoints() == 0)
  {
    this->Fail("write", !fileName || !*fileName ? "no file name" : "no ground picture (Update first)");
    return 0;
  }
  const bool tiled = paperWidth != 0.0 || paperHeight != 0.0;
  if (tiled && !(paperWidth > 0.0 && paperHeight > 0.0 && std::isfinite(paperWidth + paperHeight)))
  {
    this->Fail("write", "the paper size must be two positive millimetre lengths");
    return 0;
  }
  int dims[3];
  ground->GetDimensions(dims);
  const rap::PictureView picture{ static_cast<const std::uint8_t*>(ground->GetScalarPointer()),
    dims[0], dims[1], 3 };
  std::vector<rap::PaperTile> tiles = { { 0, 0, 0, 0, dims[0], dims[1] } };
  if (tiled)
  {
    tiles = rap::PaperTiles(dims[0], dims[1],
      std::max(1, static_cast<int>(std::lround(paperWidth * 1e-3 * this->PixelsPerMetre))),
      std::max(1, static_cast<int>(std::lround(paperHeight * 1e-3 * this->PixelsPerMetre))));
  }
  for (const rap::PaperTile& tile : tiles)
  {
    std::string error;
    const std::vector<std::uint8_t> png = rap::EncodeScaledPNG(
      picture, tile.X, tile.Y, tile.Width, tile.Height, this->PixelsPerMetre, error);
    const std::string path = tiled ? rap::TileFileName(fileName, tile) : std::string(fileName);
    if (png.empty())
    {
      this->Fail("write", error);
      return 0;
    }
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    out.close();
    if (!out)
    {
      this->Fail("write", "cannot write '" + path + "': " + std::strerror(errno));
      return 0;
    }
  }
  return 1;
}

void vtkRAPStreetArt::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "EyeHeight: " << this->EyeHeight << " m\n";
  os << indent << "EyeDistance: " << this->EyeDistance << " m\n";
  os << indent << "EyeAzimuth: " << this->EyeAzimuth << " degrees\n";
  os << indent << "GroundSize: " << this->GroundSize[0] << " x " << this->GroundSize[1] << " m\n";
  os << indent << "PixelsPerMetre: " << this->PixelsPerMetre << "\n";
  os << indent << "ModelSize: " << this->ModelSize << " m" << (this->ModelSize == 0.0 ? " (fit)" : "")
     << "\n";
  os << indent << "ModelBase: " << this->ModelBase << " m\n";
  os << indent << "ModelTilt: " << this->ModelTilt << " degrees\n";
  os << indent << "PaintedShare: " << this->PaintedShare << "\n";
  os << indent << "PlacedSize: " << this->PlacedSize << " m\n";
  os << indent << "NarrowestBand: " << this->NarrowestBand << " ground pixels\n";
  os << indent << "FailedStage: " << this->FailedStage << "\n";
  os << indent << "Illusion:\n";
  this->Illusion->PrintSelf(os, indent.GetNextIndent());
}
