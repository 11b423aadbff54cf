// rap-illusion: render a surface with repeated asymmetric patterns (RAPs) so
// that the static picture seems to move along a field on the surface.
//
// Without a mesh argument it renders vtkRAP's built-in flower to
// illusion.png. Every option is in --help. Bad input exits non-zero with one
// line on stderr, "rap-illusion: <stage>: <reason>", and writes no file;
// warnings are one line each, "rap-illusion: warning: <stage>: <text>".

#include "rapMeshFile.h"
#include "rapMessageObserver.h"
#include "vtkRAPFlowerSource.h"
#include "vtkRAPIllusion.h"
#include "vtkRAPMapper.h"
#include "vtkRAPOrient.h"
#include "vtkRAPPatternSource.h"

#include "vtkCallbackCommand.h"
#include "vtkErrorCode.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkImageLIC.h"
#include "vtkImageRAPLICBlend.h"
#include "vtkImageRAPTexture.h"
#include "vtkPointData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLPolyDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

namespace
{
const char* const kUsage = R"(Usage: rap-illusion [options] [MESH]

Renders a surface with repeated asymmetric patterns (RAPs) laid along a field
so that the static picture seems to move. Without MESH it renders the built-in
flower model. MESH may be .vtp, .vtk (legacy), .ply, .obj or .stl; or a
planar field, an image with one slice (.vti, or an image .vtk) and a point
vector (2 or 3 components) or tensor (4, 6 or 9) array, whose RAP texture
(vtkImageRAPTexture) is drawn at the data's own aspect ratio, fitted into
--size, with --field, --symmetry, --pattern, --rap-size, --lic, --lic-only.

Output:
  -o, --output FILE.png   picture to write (default illusion.png)
  --size WxH              picture size in pixels (default 1920x1080)
  --export FILE.vtp       also write the processed mesh with every array

Camera (the model's silhouette fills 85% of the picture's width or height):
  --view DIR              auto (default): the direction that shows most of
                          the surface and of its salient curves, keeping +Y
                          up; or -z, +z, -x, +x (looking along that axis,
                          +Y up), -y (+Z up), +y (-Z up)
  --azimuth DEG           turn the camera about the view-up axis
  --elevation DEG         turn the camera up or down
  --roll DEG              turn the camera about its view direction
  --zoom F                zoom factor on top of the framing, > 1 moves closer

Field and patterns:
  --field SOURCE          where the field comes from:
                            vectors:NAME   a point 3-vector array of the mesh
                            tensors:NAME   a point 3x3 symmetric tensor array
                            crest          crest lines (ridges and valleys)
                            curvature      principal curvature directions
                            curves:FILE    your own polylines (.vtp/.vtk)
                          default: crest (the paper's chain: crest lines
                          propagated over the surface, opposite flow
                          across them)
  --symmetry 1|2|4        vector, line or cross field (default: 1 for
                          vectors:NAME, which keeps the vectors' sign; 2 else;
                          tensors and curvature have no sign: 2 or 4)
  --pattern NAME          circle, quad, nested or diamond (default: diamond
                          for --symmetry 4, quad else)
  --tiling MODE           auto (default: one RAP per quad on all-quad meshes
                          whose quads are about --rap-size on screen,
                          field-aligned tiles else), quads or field
  --rap-size PX           RAP length on screen in pixels (default 48)

Enhancements:
  --no-flow-adjust        keep the field's own signs (no view-dependent flips)
  --no-background         plain grey background, no opposite RAP flow
  --shading MODE          none, phong (default) or gooch
  --unsharp               darken depth edges (unsharp-masked depth)
  --lic                   blend a line integral convolution of the field
  --lic-only              planar fields: write the LIC alone (grey)

  -q, --quiet             no progress or warnings on stderr
  -h, --help              this text

Errors are one line on stderr, "rap-illusion: STAGE: REASON" (STAGE: options,
read, settings, input, field, crest lines, curvature, propagate, view, orient,
flow adjust, render or write); warnings one line each, "rap-illusion: warning:
STAGE: TEXT". A failed run writes no file: the picture and the export appear
together or not at all.

Exit status: 0 on success, 1 when the input or a stage fails, 2 for bad options.
)";

// One line on stderr, "rap-illusion: <stage>: <reason>"; returns the exit status.
int Fail(const std::string& stage, const std::string& reason, int status = 1)
{
  std::cerr << "rap-illusion: " << stage << ": " << reason << std::endl;
  return status;
}

int BadOption(const std::string& reason)
{
  return Fail("options", reason, 2);
}

bool EndsWith(const std::string& s, const std::string& suffix)
{
  if (s.size() < suffix.size())
  {
    return false;
  }
  return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(),
    [](char a, char b) { return std::tolower(a) == std::tolower(b); });
}

bool ParseDouble(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && std::isfinite(value);
}

bool ParseSize(const std::string& text, int size[2])
{
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos)
  {
    return false;
  }
  char* end = nullptr;
  const std::string w = text.substr(0, x), h = text.substr(x + 1);
  const long sw = std::strtol(w.c_str(), &end, 10);
  if (w.empty() || *end != '\0')
  {
    return false;
  }
  const long sh = std::strtol(h.c_str(), &end, 10);
  if (h.empty() || *end != '\0')
  {
    return false;
  }
  size[0] = static_cast<int>(sw);
  size[1] = static_cast<int>(sh);
  return sw >= 16 && sh >= 16 && sw <= 16384 && sh <= 16384;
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

struct Options
{
  std::string Mesh;
  std::string Output = "illusion.png";
  std::string Export;
  int Size[2] = { 1920, 1080 };
  std::string View = "auto";
  double Azimuth = 0.0, Elevation = 0.0, Roll = 0.0, Zoom = 1.0;
  std::string Field;
  int Symmetry = 0;         // 0: the field source's own (vtkRAPIllusion)
  std::string Pattern;      // empty: the symmetry's own (vtkRAPIllusion)
  std::string Tiling = "auto";
  double RAPSize = 48.0;
  bool FlowAdjust = true, Background = true, Unsharp = false, LIC = false, Quiet = false;
  bool LICOnly = false;
  std::string Shading = "phong";
};

// Returns -1 to go on, otherwise the exit status.
int ParseOptions(int argc, char* argv[], Options& o)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  for (size_t i = 0; i < args.size(); ++i)
  {
    std::string arg = args[i];
    std::string value;
    bool inlineValue = false;
    if (arg.rfind("--", 0) == 0 && arg.find('=') != std::string::npos)
    {
      value = arg.substr(arg.find('=') + 1);
      arg = arg.substr(0, arg.find('='));
      inlineValue = true;
    }
    auto next = [&](std::string& out) -> bool {
      if (inlineValue)
      {
        out = value;
        return true;
      }
      if (i + 1 >= args.size())
      {
        return false;
      }
      out = args[++i];
      return true;
    };
    auto needs = [&](const std::string& what) {
      return BadOption("option " + arg + " needs " + what + " (see --help)");
    };
    if (arg == "-h" || arg == "--help")
    {
      std::cout << kUsage;
      return 0;
    }
    else if (arg == "-q" || arg == "--quiet")
    {
      o.Quiet = true;
    }
    else if (arg == "-o" || arg == "--output")
    {
      if (!next(o.Output) || o.Output.empty())
      {
        return needs("a file name");
      }
      if (!EndsWith(o.Output, ".png"))
      {
        return BadOption("the output '" + o.Output + "' must be a .png file");
      }
    }
    else if (arg == "--export")
    {
      if (!next(o.Export) || o.Export.empty())
      {
        return needs("a file name");
      }
      if (!EndsWith(o.Export, ".vtp"))
      {
        return BadOption("the export file '" + o.Export + "' must be a .vtp file");
      }
    }
    else if (arg == "--size")
    {
      if (!next(value) || !ParseSize(value, o.Size))
      {
        return BadOption("--size expects WxH with both between 16 and 16384, got '" + value + "'");
      }
    }
    else if (arg == "--view")
    {
      vtkNew<vtkRAPIllusion> probe;
      if (!next(o.View) || !probe->SetViewByName(o.View.c_str()))
      {
        return BadOption("--view expects auto, -z, +z, -x, +x, -y or +y, got '" + o.View + "'");
      }
    }
    else if (arg == "--tiling")
    {
      if (!next(o.Tiling) || (o.Tiling != "auto" && o.Tiling != "quads" && o.Tiling != "field"))
      {
        return BadOption("--tiling expects auto, quads or field, got '" + o.Tiling + "'");
      }
    }
    else if (arg == "--azimuth" || arg == "--elevation" || arg == "--roll" || arg == "--zoom" ||
      arg == "--rap-size")
    {
      double v;
      if (!next(value) || !ParseDouble(value, v))
      {
        return BadOption(arg + " expects a number, got '" + value + "'");
      }
      if (arg == "--azimuth")
      {
        o.Azimuth = v;
      }
      else if (arg == "--roll")
      {
        o.Roll = v;
      }
      else if (arg == "--elevation")
      {
        o.Elevation = v;
      }
      else if (arg == "--zoom")
      {
        if (!(v > 0.0))
        {
          return BadOption("--zoom expects a positive factor, got '" + value + "'");
        }
        o.Zoom = v;
      }
      else
      {
        if (!(v >= 4.0 && v <= 4096.0))
        {
          return BadOption("--rap-size expects pixels between 4 and 4096, got '" + value + "'");
        }
        o.RAPSize = v;
      }
    }
    else if (arg == "--field")
    {
      if (!next(o.Field))
      {
        return needs("a source");
      }
      const bool named = (o.Field.rfind("vectors:", 0) == 0 && o.Field.size() > 8) ||
        (o.Field.rfind("tensors:", 0) == 0 && o.Field.size() > 8) ||
        (o.Field.rfind("curves:", 0) == 0 && o.Field.size() > 7);
      if (!named && o.Field != "crest" && o.Field != "curvature")
      {
        return BadOption("--field expects vectors:NAME, tensors:NAME, crest, curvature or "
                         "curves:FILE, got '" +
          o.Field + "'");
      }
    }
    else if (arg == "--symmetry")
    {
      if (!next(value) || (value != "1" && value != "2" && value != "4"))
      {
        return BadOption("--symmetry expects 1, 2 or 4, got '" + value + "'");
      }
      o.Symmetry = std::stoi(value);
    }
    else if (arg == "--pattern")
    {
      vtkNew<vtkRAPPatternSource> probe;
      if (!next(o.Pattern) || !probe->SetPatternTypeByName(o.Pattern.c_str()))
      {
        return BadOption(
          "--pattern expects circle, quad, nested or diamond, got '" + o.Pattern + "'");
      }
    }
    else if (arg == "--shading")
    {
      if (!next(o.Shading) || (o.Shading != "none" && o.Shading != "phong" && o.Shading != "gooch"))
      {
        return BadOption("--shading expects none, phong or gooch, got '" + o.Shading + "'");
      }
    }
    else if (arg == "--no-flow-adjust")
    {
      o.FlowAdjust = false;
    }
    else if (arg == "--no-background")
    {
      o.Background = false;
    }
    else if (arg == "--unsharp")
    {
      o.Unsharp = true;
    }
    else if (arg == "--lic")
    {
      o.LIC = true;
    }
    else if (arg == "--lic-only")
    {
      o.LICOnly = true;
    }
    else if (!arg.empty() && arg[0] == '-' && arg != "-")
    {
      return BadOption("unknown option '" + arg + "' (see --help)");
    }
    else if (o.Mesh.empty())
    {
      o.Mesh = arg;
    }
    else
    {
      return BadOption("more than one mesh given ('" + o.Mesh + "' and '" + arg + "')");
    }
  }
  return -1;
}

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

// The field source and every other option on the illusion; false after
// printing why.
bool Configure(vtkRAPIllusion* illusion, Options& o, const Reporter& report)
{
  const std::string& field = o.Field;
  if (field.rfind("vectors:", 0) == 0 || field.rfind("tensors:", 0) == 0)
  {
    illusion->SetFieldSource(
      field[0] == 'v' ? vtkRAPIllusion::FIELD_VECTORS : vtkRAPIllusion::FIELD_TENSORS);
    illusion->SetFieldArrayName(field.substr(8).c_str());
  }
  else if (field == "crest" || field == "curvature")
  {
    illusion->SetFieldSource(
      field == "crest" ? vtkRAPIllusion::FIELD_CREST : vtkRAPIllusion::FIELD_CURVATURE);
  }
  else
  {
    const std::string file = field.substr(7);
    report.Progress("reading curves " + file);
    vtkSmartPointer<vtkPolyData> curves = Read(file, rap::MeshContent::Curves, report);
    if (!curves)
    {
      return false;
    }
    illusion->SetFieldSource(vtkRAPIllusion::FIELD_CURVES);
    illusion->SetCurvesData(curves);
  }
  illusion->SetSymmetry(o.Symmetry);
  if (!o.Pattern.empty())
  {
    vtkNew<vtkRAPPatternSource> patternNames;
    patternNames->SetPatternTypeByName(o.Pattern.c_str());
    illusion->SetPatternType(patternNames->GetPatternType());
  }
  illusion->SetTilingMode(o.Tiling == "quads"
      ? vtkRAPOrient::QUAD_CELLS
      : (o.Tiling == "field" ? vtkRAPOrient::FIELD_ALIGNED : vtkRAPOrient::AUTOMATIC));
  illusion->SetRAPSize(o.RAPSize);
  illusion->SetImageSize(o.Size);
  illusion->SetViewByName(o.View.c_str());
  illusion->SetAzimuth(o.Azimuth);
  illusion->SetElevation(o.Elevation);
  illusion->SetRoll(o.Roll);
  illusion->SetZoom(o.Zoom);
  illusion->SetShadingMode(o.Shading == "none"
      ? vtkRAPMapper::NONE
      : (o.Shading == "gooch" ? vtkRAPMapper::GOOCH : vtkRAPMapper::PHONG));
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
  const std::string& field = o.Field;
  std::string names;
  for (int i = 0; i < arrays->GetNumberOfArrays(); ++i)
  {
    const char* name = arrays->GetArrayName(i);
    names += std::string(names.empty() ? "" : ", ") + (name ? name : "(unnamed)");
  }
  names = names.empty() ? "none" : names;
  vtkDataArray* array = nullptr;
  if (field.empty())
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
  else if (field.rfind("vectors:", 0) == 0 || field.rfind("tensors:", 0) == 0)
  {
    tensors = field[0] == 't';
    array = arrays->GetArray(field.substr(8).c_str());
    if (!array)
    {
      Fail("field", "the planar image has no point array '" + field.substr(8) +
          "' (point arrays: " + names + ")");
      return nullptr;
    }
  }
  else
  {
    Fail("field", "--field " + field +
        " needs a surface; a planar field takes vectors:NAME or tensors:NAME");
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

// The picture of a planar field (a .vti or an image .vtk): its RAP texture,
// blended with its LIC (--lic), or the LIC alone (--lic-only), at the data's
// aspect ratio fitted into --size; the exit status.
int RunPlanar(vtkImageData* image, Options& o, const Reporter& report)
{
  if (!o.Export.empty())
  {
    return BadOption("--export writes the processed surface; a planar field has none");
  }
  const std::pair<bool, const char*> ignored[] = { { o.View != "auto", "--view" },
    { o.Azimuth != 0.0, "--azimuth" }, { o.Elevation != 0.0, "--elevation" },
    { o.Roll != 0.0, "--roll" }, { o.Zoom != 1.0, "--zoom" }, { o.Tiling != "auto", "--tiling" },
    { o.Shading != "phong", "--shading" }, { o.Unsharp, "--unsharp" },
    { !o.Background, "--no-background" }, { !o.FlowAdjust, "--no-flow-adjust" } };
  for (const auto& option : ignored)
  {
    if (option.first)
    {
      report.Warning(std::string("options: ") + option.second +
        " does not apply to a planar field; ignored");
    }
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
  // The output's pixels are min(spacing) / OutputScale (vtkImageFieldAlgorithm):
  // the scale that fits the plane's two axes into --size.
  int dims[3];
  double spacing[3];
  image->GetDimensions(dims);
  image->GetSpacing(spacing);
  std::vector<int> axes;
  for (int k = 0; k < 3; ++k)
  {
    if (dims[k] > 1)
    {
      axes.push_back(k);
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
    return Fail("input", "the planar image's spacing must be positive along its two axes");
  }
  if (scale > 16.0 || scale < 0.05)
  {
    scale = std::max(0.05, std::min(16.0, scale));
    report.Warning("options: the field's " + std::to_string(dims[axes[0]]) + "x" +
      std::to_string(dims[axes[1]]) + " points take " + std::to_string(scale).substr(0, 5) +
      " pixels per point at most; the picture is smaller than --size");
  }
  auto choose = [&](vtkAlgorithm* filter) {
    filter->SetInputDataObject(0, input);
    filter->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, field->GetName());
  };
  vtkNew<vtkImageLIC> lic;
  choose(lic);
  lic->SetOutputScale(scale);
  lic->SetHalfLength(std::max(4, static_cast<int>(0.4 * o.RAPSize)));
  vtkSmartPointer<vtkImageAlgorithm> last;
  if (o.LICOnly)
  {
    lic->SetOutputScalarTypeToUnsignedChar();
    if (!RunImageStage(lic, "lic", report))
    {
      return 1;
    }
    last = lic;
  }
  else
  {
    vtkNew<vtkImageRAPTexture> texture;
    choose(texture);
    texture->SetOutputScale(scale);
    texture->SetRAPSize(o.RAPSize);
    if (!o.Pattern.empty())
    {
      vtkNew<vtkRAPPatternSource> patternNames;
      patternNames->SetPatternTypeByName(o.Pattern.c_str());
      texture->SetPatternType(patternNames->GetPatternType());
    }
    if (!RunImageStage(texture, "rap texture", report))
    {
      return 1;
    }
    last = texture;
    if (o.LIC)
    {
      if (!RunImageStage(lic, "lic", report))
      {
        return 1;
      }
      vtkNew<vtkImageRAPLICBlend> blend;
      blend->SetInputConnection(texture->GetOutputPort());
      blend->SetLICConnection(lic->GetOutputPort());
      blend->SetBlend(0.4);
      if (!RunImageStage(blend, "lic blend", report))
      {
        return 1;
      }
      last = blend;
    }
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
}

int main(int argc, char* argv[])
{
  Options options;
  const int parsed = ParseOptions(argc, argv, options);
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
  if (image)
  {
    return RunPlanar(image, options, report);
  }
  if (!mesh)
  {
    return 1;
  }
  if (options.LICOnly)
  {
    return BadOption("--lic-only needs a planar field (.vti or an image .vtk), not a surface");
  }
  if (options.Field.empty())
  {
    options.Field = "crest";
  }
  vtkNew<vtkRAPIllusion> illusion;
  illusion->SetInputData(mesh);
  if (!Configure(illusion, options, report) || !RunIllusion(illusion, report))
  {
    return 1;
  }
  return WriteFiles(illusion, options, report);
}
