// rap-illusion: render a surface with repeated asymmetric patterns (RAPs) so
// that the static picture seems to move along a field on the surface.
//
// Without a mesh argument it renders vtkRAP's built-in flower to
// illusion.png. Every option is in --help, which comes, with the options'
// checks, from one table (rapIllusionOptions.cxx). Bad input exits non-zero with one
// line on stderr, "rap-illusion: <stage>: <reason>", and writes no file;
// warnings are one line each, "rap-illusion: warning: <stage>: <text>".

#include "rapIllusionOptions.h"
#include "rapMeshFile.h"
#include "rapMessageObserver.h"
#include "vtkRAPArrays.h"
#include "vtkRAPFlowerSource.h"
#include "vtkRAPIllusion.h"
#include "vtkRAPInteractiveView.h"
#include "vtkRAPStreetArt.h"
#include "rapScaledPNG.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkErrorCode.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkImageLIC.h"
#include "vtkImageRAPLICBlend.h"
#include "vtkImageRAPTexture.h"
#include "vtkPointData.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLPolyDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

namespace
{
using rap::BadOption;
using Options = rap::IllusionOptions;

// One line on stderr, "rap-illusion: <stage>: <reason>"; returns the exit status.
int Fail(const std::string& stage, const std::string& reason)
{
  std::cerr << "rap-illusion: " << stage << ": " << reason << std::endl;
  return 1;
}

// The files a run writes, all or nothing: each writer writes a temporary
// beside its target, and Commit() renames them onto the targets only when
// every writer succeeded. Temporaries left over are removed on destruction.
class OutputFiles
{
public:
  ~OutputFiles()
  {
    for (const auto& file : this->Files)
    {
      vtksys::SystemTools::RemoveFile(file.first);
    }
  }

  // Writes through writer (a vtkXMLWriter or vtkImageWriter) to a temporary.
  template <typename Writer>
  bool Write(Writer* writer, const std::string& path, std::string& error)
  {
    const std::string temp = this->Temporary(path);
    rap::MessageObserver messages;
    messages.Watch(writer);
    writer->SetFileName(temp.c_str());
    writer->Write();
    const unsigned long code = writer->GetErrorCode();
    std::string why = messages.GetFirstError();
    if (why.empty() && code != vtkErrorCode::NoError)
    {
      // Below FirstVTKErrorCode, VTK's writers pass errno on.
      why = code == vtkErrorCode::OutOfDiskSpaceError ? std::string("the disk is full")
        : code < vtkErrorCode::FirstVTKErrorCode
        ? std::string(std::strerror(static_cast<int>(code)))
        : std::string(vtkErrorCode::GetStringFromErrorCode(code));
    }
    if (why.empty() && vtksys::SystemTools::FileLength(temp) == 0)
    {
      why = "nothing was written";
    }
    if (!why.empty())
    {
      error = "cannot write '" + path + "': " + why;
      return false;
    }
    return true;
  }

  // Writes bytes to a temporary (for writers that write to memory).
  bool WriteBytes(const void* bytes, size_t size, const std::string& path, std::string& error)
  {
    const std::string temp = this->Temporary(path);
    std::ofstream out(temp, std::ios::binary);
    out.write(static_cast<const char*>(bytes), static_cast<std::streamsize>(size));
    out.close();
    if (!out)
    {
      error = "cannot write '" + path + "': " + std::strerror(errno);
      return false;
    }
    return true;
  }

  // Encodes picture as PNG in memory (libpng prints its own lines on a
  // failed file write; the program reports the failure itself) and writes it
  // to a temporary.
  bool WritePNG(vtkImageData* picture, const std::string& path, std::string& error)
  {
    vtkNew<vtkPNGWriter> png;
    png->SetInputData(picture);
    png->WriteToMemoryOn();
    png->Write();
    vtkUnsignedCharArray* bytes = png->GetResult();
    if (!bytes || png->GetErrorCode() != vtkErrorCode::NoError || bytes->GetNumberOfValues() == 0)
    {
      error = "cannot encode the picture as PNG";
      return false;
    }
    return this->WriteBytes(
      bytes->GetVoidPointer(0), static_cast<size_t>(bytes->GetNumberOfValues()), path, error);
  }

  // Renames every temporary onto its target; on a failure, the targets
  // already renamed are removed again.
  bool Commit(std::string& error)
  {
    for (size_t i = 0; i < this->Files.size(); ++i)
    {
      if (std::rename(this->Files[i].first.c_str(), this->Files[i].second.c_str()) != 0)
      {
        error = "cannot write '" + this->Files[i].second + "': " + std::strerror(errno);
        for (size_t j = 0; j < i; ++j)
        {
          vtksys::SystemTools::RemoveFile(this->Files[j].second);
        }
        return false;
      }
    }
    this->Files.clear();
    return true;
  }

private:
  // A hidden temporary in the target's folder (so that the rename cannot
  // cross file systems), remembered for Commit() and the clean-up.
  std::string Temporary(const std::string& path)
  {
    std::string dir = vtksys::SystemTools::GetFilenamePath(path);
    dir = dir.empty() ? "." : dir;
    const std::string temp = dir + "/." + vtksys::SystemTools::GetFilenameName(path) +
      ".partial-" + std::to_string(getpid());
    this->Files.emplace_back(temp, path);
    return temp;
  }

  std::vector<std::pair<std::string, std::string>> Files; // temporary, target
};

// Progress and warnings on stderr, one line each (none with -q).
struct Reporter
{
  bool Quiet = false;
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();

  void Progress(const std::string& text) const
  {
    if (!this->Quiet)
    {
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
      std::fprintf(stderr, "rap-illusion: [%6.2f s] %s\n", seconds, text.c_str());
    }
  }
  void Warning(const std::string& text) const
  {
    if (!this->Quiet)
    {
      std::fprintf(stderr, "rap-illusion: warning: %s\n", text.c_str());
    }
  }
};

// A mesh file through rap::ReadMeshFile; nullptr after printing why. A
// planar image goes to image (nullptr returned) where the caller takes one.
vtkSmartPointer<vtkPolyData> Read(const std::string& path, rap::MeshContent content,
  const Reporter& report, vtkSmartPointer<vtkImageData>* image = nullptr)
{
  const rap::MeshFile file = rap::ReadMeshFile(path, content);
  for (const std::string& warning : file.Warnings)
  {
    report.Warning("read: " + warning);
  }
  if (file.Image && image)
  {
    *image = file.Image;
  }
  else if (file.Image)
  {
    Fail("read", "'" + path + "' holds a planar image, not a mesh");
  }
  else if (!file.Mesh)
  {
    Fail("read", file.Error);
  }
  return file.Mesh;
}

// The surface: the built-in flower, or the mesh file (nullptr after printing
// why, or when the file is a planar image, which goes to image).
vtkSmartPointer<vtkPolyData> LoadSurface(
  const Options& o, const Reporter& report, vtkSmartPointer<vtkImageData>& image)
{
  if (o.Mesh.empty())
  {
    report.Progress("building the built-in flower model");
    vtkNew<vtkRAPFlowerSource> flower;
    flower->Update();
    return flower->GetOutput();
  }
  report.Progress("reading " + o.Mesh);
  vtkSmartPointer<vtkPolyData> mesh = Read(o.Mesh, rap::MeshContent::Surface, report, &image);
  if (image)
  {
    int dims[3];
    image->GetDimensions(dims);
    report.Progress("read a planar image of " + std::to_string(dims[0]) + "x" +
      std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + " points");
  }
  if (mesh)
  {
    report.Progress("read " + std::to_string(mesh->GetNumberOfPoints()) + " points, " +
      std::to_string(mesh->GetNumberOfCells()) + " cells");
  }
  return mesh;
}

// The options on the illusion (their values are its own: rapIllusionOptions.h),
// with the curves file read for curves:FILE; false after printing why.
bool Configure(vtkRAPIllusion* illusion, const Options& o, const Reporter& report)
{
  // Without --field, the illusion's own default: crest lines.
  illusion->SetFieldSource(o.FieldSource < 0 ? vtkRAPIllusion::FIELD_CREST : o.FieldSource);
  if (o.FieldSource == vtkRAPIllusion::FIELD_VECTORS ||
      o.FieldSource == vtkRAPIllusion::FIELD_TENSORS)
  {
    illusion->SetFieldArrayName(o.FieldName.c_str());
  }
  else if (o.FieldSource == vtkRAPIllusion::FIELD_CURVES)
  {
    report.Progress("reading curves " + o.FieldName);
    vtkSmartPointer<vtkPolyData> curves = Read(o.FieldName, rap::MeshContent::Curves, report);
    if (!curves)
    {
      return false;
    }
    illusion->SetCurvesData(curves);
  }
  illusion->SetSymmetry(o.Symmetry);
  if (o.Pattern >= 0)
  {
    illusion->SetPatternType(o.Pattern);
  }
  illusion->SetTilingMode(o.Tiling);
  illusion->SetRefineEdgeLength(o.Refine);
  illusion->SetResolveZeroLines(o.ResolveZeroLines);
  illusion->SetCrestScale(o.CrestScale);
  illusion->SetRAPSize(o.RAPSize);
  illusion->SetImageSize(o.Size[0], o.Size[1]);
  illusion->SetView(o.View);
  illusion->SetAzimuth(o.Azimuth);
  illusion->SetElevation(o.Elevation);
  illusion->SetRoll(o.Roll);
  illusion->SetZoom(o.Zoom);
  illusion->SetShadingMode(o.Shading);
  illusion->SetFlowAdjust(o.FlowAdjust);
  illusion->SetBackgroundFlow(o.Background);
  illusion->SetUnsharpMask(o.Unsharp);
  illusion->SetLIC(o.LIC);
  const std::string settings = illusion->GetSettingsError();
  if (!settings.empty())
  {
    Fail("settings", settings);
    return false;
  }
  return true;
}

// Runs the chain with progress and warnings on stderr; false after printing
// the failing stage and its reason.
bool RunIllusion(vtkRAPIllusion* illusion, const Reporter& report)
{
  struct ProgressState
  {
    std::string Stage;
    const Reporter* Report;
  } state{ "", &report };
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&state);
  onProgress->SetCallback([](vtkObject* caller, unsigned long, void* client, void*) {
    auto* s = static_cast<ProgressState*>(client);
    const char* text = static_cast<vtkAlgorithm*>(caller)->GetProgressText();
    if (text && s->Stage != text)
    {
      s->Stage = text;
      s->Report->Progress("stage: " + s->Stage);
    }
  });
  illusion->AddObserver(vtkCommand::ProgressEvent, onProgress);
  // vtkRAPIllusion raises each stage's warning again as "<stage>: <text>".
  rap::MessageObserver messages;
  messages.SetCallback([&report](const rap::Message& m) {
    if (!m.IsError)
    {
      report.Warning(m.Text);
    }
  });
  messages.Watch(illusion);
  illusion->Update();
  if (illusion->GetFailedStage()[0] != '\0')
  {
    Fail(illusion->GetFailedStage(), illusion->GetLastErrorText());
    return false;
  }
  vtkImageData* picture = illusion->GetOutput();
  if (!picture || picture->GetNumberOfPoints() == 0)
  {
    Fail("render", messages.HasError() ? messages.GetFirstError() : "no picture came out");
    return false;
  }
  const double* d = illusion->GetViewDirection();
  char view[96];
  std::snprintf(view, sizeof view, "view: looking along (%.2f, %.2f, %.2f)", d[0], d[1], d[2]);
  report.Progress(view);
  // What the picture achieves along the salient curves (vtkFlowAdjust's measure).
  if (illusion->GetVisibleCurveLength() > 0.0)
  {
    auto percent = [](double share) { return std::to_string(std::lround(100.0 * share)) + "%"; };
    report.Progress("opposite flow across " + percent(illusion->GetOppositeShare()) +
      " of visible salient curves (the same way across " + percent(illusion->GetAlignedShare()) +
      ")");
  }
  return true;
}

// The export and the picture, all or nothing; the exit status.
int WriteFiles(vtkRAPIllusion* illusion, const Options& o, const Reporter& report)
{
  OutputFiles files;
  std::string error;
  if (!o.Export.empty())
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(illusion->GetProcessedMesh());
    writer->SetDataModeToAppended();
    writer->SetCompressorTypeToZLib();
    if (!files.Write(writer.Get(), o.Export, error))
    {
      return Fail("write", error);
    }
  }
  vtkImageData* picture = illusion->GetOutput();
  if (!files.WritePNG(picture, o.Output, error) || !files.Commit(error))
  {
    return Fail("write", error);
  }
  if (!o.Export.empty())
  {
    report.Progress("wrote " + o.Export);
  }
  int dims[3];
  picture->GetDimensions(dims);
  report.Progress("wrote " + o.Output + " (" + std::to_string(dims[0]) + "x" +
    std::to_string(dims[1]) + ")");
  return 0;
}

// The planar field's array and its kind: vectors (2 or 3 components) or
// tensors (4, 6 or 9); nullptr after printing why.
vtkDataArray* PlanarField(vtkImageData* image, const Options& o, bool& tensors)
{
  vtkPointData* arrays = image->GetPointData();
  const std::string names = vtkRAPArrays::DescribeArrays(image, vtkDataObject::POINT);
  vtkDataArray* array = nullptr;
  if (o.FieldSource < 0)
  {
    array = arrays->GetVectors() ? arrays->GetVectors() : arrays->GetTensors();
    if (!array)
    {
      Fail("field", "the planar image has no active vectors or tensors: choose its field with "
                    "--field vectors:NAME or tensors:NAME (point arrays: " + names + ")");
      return nullptr;
    }
    tensors = array == arrays->GetTensors();
  }
  else if (o.FieldSource == vtkRAPIllusion::FIELD_VECTORS ||
           o.FieldSource == vtkRAPIllusion::FIELD_TENSORS)
  {
    tensors = o.FieldSource == vtkRAPIllusion::FIELD_TENSORS;
    array = arrays->GetArray(o.FieldName.c_str());
    if (!array)
    {
      Fail("field",
        "the planar image has no point array '" + o.FieldName + "' (point arrays: " + names + ")");
      return nullptr;
    }
  }
  else
  {
    Fail("field",
      "--field " + o.Field + " needs a surface; a planar field takes vectors:NAME or tensors:NAME");
    return nullptr;
  }
  const int n = array->GetNumberOfComponents();
  if (tensors ? n != 4 && n != 6 && n != 9 : n != 2 && n != 3)
  {
    Fail("field", std::string("point array '") + (array->GetName() ? array->GetName() : "") +
        "' has " + std::to_string(n) + " components; " +
        (tensors ? "tensors need 4 (2x2), 6 (symmetric) or 9 (3x3)"
                 : "vectors need 2 (in the plane) or 3 (x, y, z)"));
    return nullptr;
  }
  return array;
}

// A vector array's line field, v v^T (4 components for 2, 9 for 3), for a
// sign-free picture of vectors (--symmetry 2).
vtkSmartPointer<vtkDataArray> LinesOfVectors(vtkDataArray* vectors)
{
  const int n = vectors->GetNumberOfComponents();
  auto lines = vtkSmartPointer<vtkDoubleArray>::New();
  lines->SetName("RAPFieldLines");
  lines->SetNumberOfComponents(n * n);
  lines->SetNumberOfTuples(vectors->GetNumberOfTuples());
  for (vtkIdType i = 0; i < vectors->GetNumberOfTuples(); ++i)
  {
    for (int r = 0; r < n; ++r)
    {
      for (int c = 0; c < n; ++c)
      {
        lines->SetComponent(i, r * n + c, vectors->GetComponent(i, r) * vectors->GetComponent(i, c));
      }
    }
  }
  return lines;
}

// Runs one image filter with the program's messages; false after printing why.
bool RunImageStage(vtkAlgorithm* filter, const std::string& stage, const Reporter& report)
{
  report.Progress("stage: " + stage);
  rap::MessageObserver messages;
  messages.SetCallback([&report, &stage](const rap::Message& m) {
    if (!m.IsError)
    {
      report.Warning(stage + ": " + m.Text);
    }
  });
  messages.Watch(filter);
  filter->Update();
  auto* output = vtkImageData::SafeDownCast(filter->GetOutputDataObject(0));
  if (messages.HasError() || !output || output->GetNumberOfPoints() == 0)
  {
    Fail(stage, messages.HasError() ? messages.GetFirstError() : "no picture came out");
    return false;
  }
  return true;
}

// The output scale of the image filters that fits a planar image's two axes
// (returned in axes) into --size: their pixels are min(spacing) / OutputScale
// (vtkImageFieldAlgorithm), clamped to [0.05, 16] with a warning; 0 after
// printing why there is none.
double PlanarScale(vtkImageData* image, const Options& o, const Reporter& report, int axes[2])
{
  int dims[3];
  double spacing[3];
  image->GetDimensions(dims);
  image->GetSpacing(spacing);
  for (int k = 0, n = 0; k < 3; ++k)
  {
    if (dims[k] > 1)
    {
      axes[n++] = k;
    }
  }
  const double pixel = std::min(std::abs(spacing[axes[0]]), std::abs(spacing[axes[1]]));
  double scale = HUGE_VAL;
  for (int k = 0; k < 2; ++k)
  {
    const double extent = (dims[axes[k]] - 1) * std::abs(spacing[axes[k]]);
    scale = std::min(scale, extent > 0.0 ? (o.Size[k] - 1) / (extent / pixel) : HUGE_VAL);
  }
  if (!(pixel > 0.0) || !std::isfinite(scale))
  {
    Fail("input", "the planar image's spacing must be positive along its two axes");
    return 0.0;
  }
  if (scale > 16.0 || scale < 0.05)
  {
    scale = std::max(0.05, std::min(16.0, scale));
    report.Warning("options: the field's " + std::to_string(dims[axes[0]]) + "x" +
      std::to_string(dims[axes[1]]) + " points take " + std::to_string(scale).substr(0, 5) +
      " pixels per point at most; the picture is smaller than --size");
  }
  return scale;
}

// The image filters on a planar field's array: its RAP texture, blended with
// its LIC (--lic), or the LIC alone (--lic-only); the last filter, nullptr
// after printing why.
vtkSmartPointer<vtkImageAlgorithm> RunPlanarFilters(vtkImageData* input, vtkDataArray* field,
  double scale, const Options& o, const Reporter& report)
{
  auto choose = [&](vtkAlgorithm* filter) {
    filter->SetInputDataObject(0, input);
    if (field->GetName()) // else the active vectors or tensors, the filters' default
    {
      filter->SetInputArrayToProcess(
        0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, field->GetName());
    }
  };
  vtkNew<vtkImageLIC> lic;
  choose(lic);
  lic->SetOutputScale(scale);
  lic->SetHalfLength(std::max(4, static_cast<int>(0.4 * o.RAPSize)));
  if (o.LICOnly)
  {
    lic->SetOutputScalarTypeToUnsignedChar();
    return RunImageStage(lic, "lic", report) ? lic.Get() : nullptr;
  }
  vtkNew<vtkImageRAPTexture> texture;
  choose(texture);
  texture->SetOutputScale(scale);
  texture->SetRAPSize(o.RAPSize);
  if (o.Pattern >= 0)
  {
    texture->SetPatternType(o.Pattern);
  }
  if (!RunImageStage(texture, "rap texture", report))
  {
    return nullptr;
  }
  if (!o.LIC)
  {
    return texture.Get();
  }
  if (!RunImageStage(lic, "lic", report))
  {
    return nullptr;
  }
  vtkNew<vtkImageRAPLICBlend> blend;
  blend->SetInputConnection(texture->GetOutputPort());
  blend->SetLICConnection(lic->GetOutputPort());
  blend->SetBlend(0.4);
  return RunImageStage(blend, "lic blend", report) ? blend.Get() : nullptr;
}

// The picture of a planar field (a .vti or an image .vtk), at the data's
// aspect ratio fitted into --size; the exit status.
int RunPlanar(vtkImageData* image, Options& o, const Reporter& report)
{
  if (!o.Export.empty())
  {
    return BadOption("--export writes the processed surface; a planar field has none");
  }
  for (const std::string& option : o.SurfaceOnlyGiven())
  {
    report.Warning("options: " + option + " does not apply to a planar field; ignored");
  }
  bool tensors = false;
  vtkDataArray* field = PlanarField(image, o, tensors);
  if (!field)
  {
    return 1;
  }
  if (o.Symmetry == 0)
  {
    o.Symmetry = tensors ? 2 : 1;
  }
  if (o.Symmetry == 4)
  {
    return Fail("settings", "a planar field is drawn as a vector (--symmetry 1) or line field "
                            "(--symmetry 2); cross fields are for surfaces");
  }
  if (o.Symmetry == 1 && tensors)
  {
    return Fail("settings", "tensors' lines have no sign: use --symmetry 2 with tensors:NAME");
  }
  vtkNew<vtkImageData> input;
  input->ShallowCopy(image);
  if (o.Symmetry == 2 && !tensors)
  {
    vtkSmartPointer<vtkDataArray> lines = LinesOfVectors(field);
    input->GetPointData()->AddArray(lines);
    field = lines;
  }
  int axes[2] = { 0, 1 };
  const double scale = PlanarScale(image, o, report, axes);
  vtkSmartPointer<vtkImageAlgorithm> last =
    scale > 0.0 ? RunPlanarFilters(input, field, scale, o, report) : nullptr;
  if (!last)
  {
    return 1;
  }
  // The picture as the PNG writer takes it: the plane's first axis across,
  // its second up (an XZ or YZ slice has the same memory order).
  vtkImageData* result = last->GetOutput();
  int out[3];
  result->GetDimensions(out);
  vtkNew<vtkImageData> picture;
  picture->SetDimensions(out[axes[0]], out[axes[1]], 1);
  picture->GetPointData()->SetScalars(result->GetPointData()->GetScalars());
  OutputFiles files;
  std::string error;
  if (!files.WritePNG(picture, o.Output, error) || !files.Commit(error))
  {
    return Fail("write", error);
  }
  report.Progress("wrote " + o.Output + " (" + std::to_string(out[axes[0]]) + "x" +
    std::to_string(out[axes[1]]) + ")");
  return 0;
}

// --street-art: a photo of the site as 8-bit RGB (nullptr after printing why).
vtkSmartPointer<vtkImageData> ReadPhoto(const std::string& path)
{
  vtkSmartPointer<vtkImageReader2> reader =
    vtkSmartPointer<vtkImageReader2>::Take(vtkImageReader2Factory::CreateImageReader2(path.c_str()));
  if (!reader)
  {
    Fail("read", "cannot read the photo '" + path + "': " +
        (vtksys::SystemTools::FileExists(path) ? "not a PNG, JPEG, TIFF or BMP picture"
                                               : "no such file"));
    return nullptr;
  }
  rap::MessageObserver messages;
  messages.Watch(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* photo = reader->GetOutput();
  if (messages.HasError() || !photo || photo->GetNumberOfPoints() == 0)
  {
    Fail("read", "cannot read the photo '" + path + "'" +
        (messages.HasError() ? ": " + messages.GetFirstError() : std::string()));
    return nullptr;
  }
  return photo;
}

// --street-art: the painting, its preview and the photo composite; false
// after printing the failing stage and its reason.
bool RunStreetArt(vtkRAPStreetArt* art, const Options& o, const Reporter& report)
{
  art->SetEyeHeight(o.Eye[0]);
  art->SetEyeDistance(o.Eye[1]);
  art->SetEyeAzimuth(o.EyeAzimuth);
  art->SetGroundSize(o.Ground[0], o.Ground[1]);
  art->SetPixelsPerMetre(o.PixelsPerMetre);
  art->SetModelSize(o.ModelSize);
  art->SetModelBase(o.ModelBase);
  art->SetModelTilt(o.ModelTilt);
  const std::string settings = art->GetSettingsError();
  if (!settings.empty())
  {
    Fail("settings", settings);
    return false;
  }
  vtkNew<vtkCallbackCommand> onProgress;
  std::string stage;
  struct ProgressState
  {
    std::string* Stage;
    const Reporter* Report;
  } state{ &stage, &report };
  onProgress->SetClientData(&state);
  onProgress->SetCallback([](vtkObject* caller, unsigned long, void* client, void*) {
    auto* st = static_cast<ProgressState*>(client);
    const char* text = static_cast<vtkAlgorithm*>(caller)->GetProgressText();
    if (text && *st->Stage != text)
    {
      *st->Stage = text;
      st->Report->Progress("stage: " + *st->Stage);
    }
  });
  art->AddObserver(vtkCommand::ProgressEvent, onProgress);
  rap::MessageObserver messages;
  messages.SetCallback([&report](const rap::Message& m) {
    if (!m.IsError)
    {
      report.Warning(m.Text);
    }
  });
  messages.Watch(art);
  art->Update();
  if (art->GetFailedStage()[0] != '\0')
  {
    Fail(art->GetFailedStage(), art->GetLastErrorText());
    return false;
  }
  vtkRAPIllusion* illusion = art->GetIllusion();
  if (illusion->GetVisibleCurveLength() > 0.0)
  {
    auto percent = [](double share) { return std::to_string(std::lround(100.0 * share)) + "%"; };
    report.Progress("seen from the eye: opposite flow across " +
      percent(illusion->GetOppositeShare()) + " of visible salient curves (the same way across " +
      percent(illusion->GetAlignedShare()) + ")");
  }
  char line[200];
  std::snprintf(line,
    sizeof line,
    "painted %g x %g m: the model %.2f m across its largest side, its lowest point %g m above "
    "the ground; the narrowest RAP bands %.1f ground pixels wide",
    o.Ground[0],
    o.Ground[1],
    art->GetModelSize() > 0.0 ? art->GetModelSize() : art->GetPlacedSize(),
    o.ModelBase,
    art->GetNarrowestBand());
  report.Progress(line);
  return true;
}

// --street-art's pictures, written as temporaries until Commit, with the
// list of what they are for the report.
struct StreetFiles
{
  OutputFiles Files;
  std::string Error;
  std::vector<std::string> Written;

  // The w x h piece of image at (x, y), as PNG with ppm pixels per metre (0: none).
  bool Piece(vtkImageData* image, int x, int y, int w, int h, double ppm, const std::string& path)
  {
    int dims[3];
    image->GetDimensions(dims);
    const rap::PictureView view{ static_cast<const std::uint8_t*>(image->GetScalarPointer()),
      dims[0], dims[1], image->GetNumberOfScalarComponents() };
    const std::vector<std::uint8_t> png =
      rap::EncodeScaledPNG(view, x, y, w, h, ppm, this->Error);
    if (png.empty() || !this->Files.WriteBytes(png.data(), png.size(), path, this->Error))
    {
      return false;
    }
    this->Written.push_back(path + " (" + std::to_string(w) + "x" + std::to_string(h) + ")");
    return true;
  }

  // The whole image.
  bool Picture(vtkImageData* image, double ppm, const std::string& path)
  {
    int dims[3];
    image->GetDimensions(dims);
    return this->Piece(image, 0, 0, dims[0], dims[1], ppm, path);
  }

  // The ground picture cut into --paper sheets (none without --paper).
  bool Sheets(vtkImageData* ground, const Options& o)
  {
    if (!(o.Paper[0] > 0.0))
    {
      return true;
    }
    int dims[3];
    ground->GetDimensions(dims);
    const int tw = std::max(1, static_cast<int>(std::lround(o.Paper[0] * 1e-3 * o.PixelsPerMetre)));
    const int th = std::max(1, static_cast<int>(std::lround(o.Paper[1] * 1e-3 * o.PixelsPerMetre)));
    for (const rap::PaperTile& tile : rap::PaperTiles(dims[0], dims[1], tw, th))
    {
      if (!this->Piece(ground,
            tile.X,
            tile.Y,
            tile.Width,
            tile.Height,
            o.PixelsPerMetre,
            rap::TileFileName(o.Output, tile)))
      {
        return false;
      }
    }
    return true;
  }
};

// --street-art's files, all or nothing: the ground picture (and its sheets),
// the preview, the composite, the export; the exit status.
int WriteStreetFiles(vtkRAPStreetArt* art, const Options& o, const Reporter& report)
{
  StreetFiles files;
  if (!files.Picture(art->GetGroundPicture(), o.PixelsPerMetre, o.Output) ||
    !files.Sheets(art->GetGroundPicture(), o) ||
    (!o.Preview.empty() && !files.Picture(art->GetPreview(), 0.0, o.Preview)))
  {
    return Fail("write", files.Error);
  }
  if (!o.Photo.empty())
  {
    vtkSmartPointer<vtkImageData> photo = ReadPhoto(o.Photo);
    if (!photo)
    {
      return 1;
    }
    // Placed by its marked corners, or by the eye's camera with the photo's
    // field of view.
    vtkNew<vtkCamera> camera;
    camera->DeepCopy(art->GetEyeCamera());
    camera->SetViewAngle(o.PhotoFov);
    vtkImageData* composite = o.PhotoFov > 0.0 ? art->ComposeOnPhotoFromCamera(photo, camera)
                                               : art->ComposeOnPhoto(photo, o.PhotoCorners.data());
    if (!composite)
    {
      return Fail(art->GetFailedStage(), art->GetLastErrorText());
    }
    if (!files.Picture(composite, 0.0, o.Composite))
    {
      return Fail("write", files.Error);
    }
  }
  if (!o.Export.empty())
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(art->GetIllusion()->GetProcessedMesh());
    writer->SetDataModeToAppended();
    writer->SetCompressorTypeToZLib();
    if (!files.Files.Write(writer.Get(), o.Export, files.Error))
    {
      return Fail("write", files.Error);
    }
    files.Written.push_back(o.Export);
  }
  if (!files.Files.Commit(files.Error))
  {
    return Fail("write", files.Error);
  }
  for (const std::string& file : files.Written)
  {
    report.Progress("wrote " + file);
  }
  return 0;
}
}

// --interactive: the illusion in a window (vtkRAPInteractiveView), made again
// for the view whenever the camera stops; the exit status.
int RunInteractive(vtkPolyData* mesh, const Options& o, const Reporter& report)
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    return Fail("window", "--interactive needs an X display, and DISPLAY is not set");
  }
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkRAPInteractiveView> view;
  const bool sized = std::any_of(o.GivenOptions.begin(), o.GivenOptions.end(),
    [](const Options::Given& given) { return given.Name == "--size"; });
  window->SetSize(sized ? o.Size[0] : 1280, sized ? o.Size[1] : 720);
  window->SetWindowName("rap-illusion");
  interactor->SetRenderWindow(window);
  vtkNew<vtkInteractorStyleTrackballCamera> style; // orbits about the focal point: keeps the tiles
  interactor->SetInteractorStyle(style);
  view->SetInteractor(interactor);
  view->GetIllusion()->SetInputData(mesh);
  if (!Configure(view->GetIllusion(), o, report))
  {
    return 1;
  }
  view->SetSnapshotFileName(o.Output.c_str());
  // Curve mode's 'v' and 'o': the -o file's name with -curves.vtp, which
  // --field curves:FILE reads back.
  const std::string stem = vtksys::SystemTools::GetFilenameWithoutLastExtension(o.Output);
  const std::string folder = vtksys::SystemTools::GetFilenamePath(o.Output);
  view->SetCurvesFileName(((folder.empty() ? "" : folder + "/") + stem + "-curves.vtp").c_str());
  interactor->Initialize();
  report.Progress("making the first picture");
  if (!view->Initialize())
  {
    return Fail(view->GetIllusion()->GetFailedStage(), view->GetIllusion()->GetLastErrorText());
  }
  report.Progress(view->GetStatusText());
  interactor->Start();
  return 0;
}

int main(int argc, char* argv[])
{
  Options options;
  const int parsed = rap::ParseIllusionOptions(argc, argv, options);
  if (parsed >= 0)
  {
    return parsed;
  }
  // Every message reaches the user as one line from this program: VTK's own
  // output stays silent, and warnings stay on (VTK builds no message, not
  // even for observers, while they are off).
  rap::SilenceVTKOutput();
  Reporter report;
  report.Quiet = options.Quiet;
  if (options.LICOnly && options.Mesh.empty())
  {
    return BadOption("--lic-only needs a planar field (.vti or an image .vtk), not a surface");
  }
  vtkSmartPointer<vtkImageData> image;
  vtkSmartPointer<vtkPolyData> mesh = LoadSurface(options, report, image);
  if (image && options.Interactive)
  {
    return BadOption("--interactive shows a surface; '" + options.Mesh + "' is a planar field");
  }
  if (image)
  {
    return options.StreetArt()
             ? BadOption("--street-art paints a surface; '" + options.Mesh + "' is a planar field")
             : RunPlanar(image, options, report);
  }
  if (!mesh)
  {
    return 1;
  }
  if (options.LICOnly)
  {
    return BadOption("--lic-only needs a planar field (.vti or an image .vtk), not a surface");
  }
  if (options.StreetArt())
  {
    vtkNew<vtkRAPStreetArt> art;
    art->SetInputData(mesh);
    if (!Configure(art->GetIllusion(), options, report) || !RunStreetArt(art, options, report))
    {
      return 1;
    }
    return WriteStreetFiles(art, options, report);
  }
  if (options.Interactive)
  {
    return RunInteractive(mesh, options, report);
  }
  vtkNew<vtkRAPIllusion> illusion;
  illusion->SetInputData(mesh);
  if (!Configure(illusion, options, report) || !RunIllusion(illusion, report))
  {
    return 1;
  }
  return WriteFiles(illusion, options, report);
}
