// rap-illusion: render a surface with repeated asymmetric patterns (RAPs) so
// that the static picture seems to move along a field on the surface.
//
// Without a mesh argument it renders vtkRAP's built-in flower to
// illusion.png. Every option is in --help. Bad input exits non-zero with one
// line on stderr and writes no file.

#include "vtkRAPFlowerSource.h"
#include "vtkRAPIllusion.h"
#include "vtkRAPMapper.h"
#include "vtkRAPPatternSource.h"

#include "vtkCallbackCommand.h"
#include "vtkDataSet.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <iostream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace
{
const char* const kUsage = R"(Usage: rap-illusion [options] [MESH]

Renders a surface with repeated asymmetric patterns (RAPs) laid along a field
so that the static picture seems to move. Without MESH it renders the built-in
flower model. MESH may be .vtp, .vtk (legacy), .ply, .obj or .stl.

Output:
  -o, --output FILE.png   picture to write (default illusion.png)
  --size WxH              picture size in pixels (default 1920x1080)
  --export FILE.vtp       also write the processed mesh with every array

Camera (default: looking along -Z with +Y up at the reset camera):
  --azimuth DEG           turn the camera about the view-up axis
  --elevation DEG         turn the camera up or down
  --zoom F                zoom factor, > 1 moves closer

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
                          vectors:NAME, which keeps the vectors' sign; 2 else)
  --pattern NAME          circle, quad (default), nested or diamond
  --rap-size PX           RAP length on screen in pixels (default 48)

Enhancements:
  --no-flow-adjust        keep the field's own signs (no view-dependent flips)
  --no-background         plain grey background, no opposite RAP flow
  --shading MODE          none, phong (default) or gooch
  --unsharp               darken depth edges (unsharp-masked depth)
  --lic                   blend a line integral convolution of the field

  -q, --quiet             no progress on stderr
  -h, --help              this text

Exit status: 0 on success, 1 when the input or a stage fails, 2 for bad options.
)";

int Fail(const std::string& message, int status = 1)
{
  std::cerr << "rap-illusion: error: " << message << std::endl;
  return status;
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

// Collects the first VTK error message of the objects it observes, as one line.
struct ErrorCatcher
{
  std::string First;
  vtkNew<vtkCallbackCommand> Command;
  ErrorCatcher()
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
      auto* self = static_cast<ErrorCatcher*>(client);
      if (!self->First.empty() || !call)
      {
        return;
      }
      std::string text = static_cast<const char*>(call);
      // VTK's text is "ERROR: In file, line N\nclass (ptr): message\n\n".
      const size_t colon = text.find("): ");
      if (colon != std::string::npos)
      {
        text = text.substr(colon + 3);
      }
      text = text.substr(0, text.find('\n'));
      self->First = text;
    });
  }
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this->Command);
    object->AddObserver(vtkCommand::WarningEvent, this->Command);
  }
};

bool FileReadable(const std::string& path, std::string& why)
{
  struct stat info;
  if (stat(path.c_str(), &info) != 0)
  {
    why = "no such file";
    return false;
  }
  if (S_ISDIR(info.st_mode))
  {
    why = "it is a directory";
    return false;
  }
  if (access(path.c_str(), R_OK) != 0)
  {
    why = "permission denied";
    return false;
  }
  return true;
}

// VTK 9.1's vtkOBJReader writes out of bounds when a face refers to a texture
// coordinate or normal the file does not have; check the references first.
bool CheckOBJReferences(const std::string& path, std::string& error)
{
  std::ifstream in(path);
  long long counts[3] = { 0, 0, 0 }; // v, vt, vn
  std::string line;
  while (std::getline(in, line))
  {
    if (line.rfind("v ", 0) == 0 || line.rfind("v\t", 0) == 0)
    {
      ++counts[0];
    }
    else if (line.rfind("vt", 0) == 0)
    {
      ++counts[1];
    }
    else if (line.rfind("vn", 0) == 0)
    {
      ++counts[2];
    }
  }
  in.clear();
  in.seekg(0);
  long long number = 0;
  static const char* const kinds[3] = { "vertex", "texture coordinate", "normal" };
  while (std::getline(in, line))
  {
    ++number;
    if (line.size() < 2 || (line[0] != 'f' && line[0] != 'l' && line[0] != 'p') ||
      !std::isspace(static_cast<unsigned char>(line[1])))
    {
      continue;
    }
    std::istringstream tokens(line.substr(1));
    std::string token;
    while (tokens >> token)
    {
      // a, a/b, a//c or a/b/c; negative indices count back from the end.
      size_t start = 0;
      for (int k = 0; k < 3 && start <= token.size(); ++k)
      {
        const size_t slash = token.find('/', start);
        const std::string part = token.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
        if (!part.empty())
        {
          char* end = nullptr;
          const long long index = std::strtoll(part.c_str(), &end, 10);
          if (*end != '\0' || index == 0 || index > counts[k] || -index > counts[k])
          {
            error = "cannot read '" + path + "': line " + std::to_string(number) +
              " refers to " + kinds[k] + " " + part + ", but the file has " +
              std::to_string(counts[k]);
            return false;
          }
        }
        if (slash == std::string::npos)
        {
          break;
        }
        start = slash + 1;
      }
    }
  }
  return true;
}

// Reads polygonal data with VTK's readers; returns nullptr with a one-line reason.
vtkSmartPointer<vtkPolyData> ReadPolyData(const std::string& path, std::string& error)
{
  std::string why;
  if (!FileReadable(path, why))
  {
    error = "cannot open '" + path + "': " + why;
    return nullptr;
  }
  ErrorCatcher catcher;
  vtkSmartPointer<vtkDataObject> data;
  if (EndsWith(path, ".vtp"))
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    catcher.Watch(reader);
    if (!reader->CanReadFile(path.c_str()))
    {
      error = "cannot read '" + path + "': it is not a VTK XML PolyData file";
      return nullptr;
    }
    reader->SetFileName(path.c_str());
    reader->Update();
    data = reader->GetOutputDataObject(0);
  }
  else if (EndsWith(path, ".vtk"))
  {
    vtkNew<vtkGenericDataObjectReader> reader;
    catcher.Watch(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    data = reader->GetOutputDataObject(0);
  }
  else if (EndsWith(path, ".ply"))
  {
    vtkNew<vtkPLYReader> reader;
    catcher.Watch(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    data = reader->GetOutputDataObject(0);
  }
  else if (EndsWith(path, ".obj"))
  {
    if (!CheckOBJReferences(path, error))
    {
      return nullptr;
    }
    vtkNew<vtkOBJReader> reader;
    catcher.Watch(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    data = reader->GetOutputDataObject(0);
  }
  else if (EndsWith(path, ".stl"))
  {
    vtkNew<vtkSTLReader> reader;
    catcher.Watch(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    data = reader->GetOutputDataObject(0);
  }
  else
  {
    const size_t dot = path.find_last_of('.');
    error = "unknown mesh file type '" +
      (dot == std::string::npos ? std::string("(none)") : path.substr(dot)) + "' of '" + path +
      "' (use .vtp, .vtk, .ply, .obj or .stl)";
    return nullptr;
  }
  if (!catcher.First.empty())
  {
    error = "cannot read '" + path + "': " + catcher.First;
    return nullptr;
  }
  vtkSmartPointer<vtkPolyData> mesh = vtkPolyData::SafeDownCast(data);
  if (!mesh)
  {
    vtkDataSet* dataset = vtkDataSet::SafeDownCast(data);
    if (!dataset)
    {
      error = "cannot read '" + path + "': it holds no data set";
      return nullptr;
    }
    vtkNew<vtkDataSetSurfaceFilter> surface;
    surface->SetInputData(dataset);
    surface->Update();
    mesh = surface->GetOutput();
  }
  if (!mesh || mesh->GetNumberOfPoints() == 0)
  {
    error = "'" + path + "' holds an empty mesh (no points)";
    return nullptr;
  }
  return mesh;
}

// A surface: polygonal data with polygons.
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path, std::string& error)
{
  vtkSmartPointer<vtkPolyData> mesh = ReadPolyData(path, error);
  if (mesh && mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() == 0)
  {
    error = "'" + path + "' has no polygons (" + std::to_string(mesh->GetNumberOfCells()) +
      " cells, none of them triangles, quads or polygons)";
    return nullptr;
  }
  return mesh;
}

// Salient curves: polygonal data with lines.
vtkSmartPointer<vtkPolyData> ReadCurves(const std::string& path, std::string& error)
{
  vtkSmartPointer<vtkPolyData> curves = ReadPolyData(path, error);
  if (curves && curves->GetNumberOfLines() == 0)
  {
    error = "'" + path + "' has no polylines to use as curves (" +
      std::to_string(curves->GetNumberOfCells()) + " cells, none of them lines)";
    return nullptr;
  }
  return curves;
}

// Writes through a temporary file so that a failure never leaves half a file.
template <typename Writer>
bool WriteAtomically(Writer* writer, const std::string& path, std::string& error)
{
  const std::string temp = path + ".partial-" + std::to_string(getpid());
  ErrorCatcher catcher;
  catcher.Watch(writer);
  writer->SetFileName(temp.c_str());
  writer->Write();
  struct stat info;
  const bool written = stat(temp.c_str(), &info) == 0 && info.st_size > 0;
  if (!written || !catcher.First.empty() || std::rename(temp.c_str(), path.c_str()) != 0)
  {
    std::remove(temp.c_str());
    error = "cannot write '" + path + "'" +
      (catcher.First.empty() ? std::string() : ": " + catcher.First);
    return false;
  }
  return true;
}

struct Options
{
  std::string Mesh;
  std::string Output = "illusion.png";
  std::string Export;
  int Size[2] = { 1920, 1080 };
  double Azimuth = 0.0, Elevation = 0.0, Zoom = 1.0;
  std::string Field;
  int Symmetry = 0; // 0: chosen by the field source
  std::string Pattern = "quad";
  double RAPSize = 48.0;
  bool FlowAdjust = true, Background = true, Unsharp = false, LIC = false, Quiet = false;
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
      return Fail("option " + arg + " needs " + what + " (see --help)", 2);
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
        return Fail("the output '" + o.Output + "' must be a .png file", 2);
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
        return Fail("the export file '" + o.Export + "' must be a .vtp file", 2);
      }
    }
    else if (arg == "--size")
    {
      if (!next(value) || !ParseSize(value, o.Size))
      {
        return Fail("--size expects WxH with both between 16 and 16384, got '" + value + "'", 2);
      }
    }
    else if (arg == "--azimuth" || arg == "--elevation" || arg == "--zoom" ||
      arg == "--rap-size")
    {
      double v;
      if (!next(value) || !ParseDouble(value, v))
      {
        return Fail(arg + " expects a number, got '" + value + "'", 2);
      }
      if (arg == "--azimuth")
      {
        o.Azimuth = v;
      }
      else if (arg == "--elevation")
      {
        o.Elevation = v;
      }
      else if (arg == "--zoom")
      {
        if (!(v > 0.0))
        {
          return Fail("--zoom expects a positive factor, got '" + value + "'", 2);
        }
        o.Zoom = v;
      }
      else
      {
        if (!(v >= 4.0 && v <= 4096.0))
        {
          return Fail("--rap-size expects pixels between 4 and 4096, got '" + value + "'", 2);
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
        return Fail("--field expects vectors:NAME, tensors:NAME, crest, curvature or "
                    "curves:FILE, got '" +
            o.Field + "'",
          2);
      }
    }
    else if (arg == "--symmetry")
    {
      if (!next(value) || (value != "1" && value != "2" && value != "4"))
      {
        return Fail("--symmetry expects 1, 2 or 4, got '" + value + "'", 2);
      }
      o.Symmetry = std::stoi(value);
    }
    else if (arg == "--pattern")
    {
      vtkNew<vtkRAPPatternSource> probe;
      if (!next(o.Pattern) || !probe->SetPatternTypeByName(o.Pattern.c_str()))
      {
        return Fail(
          "--pattern expects circle, quad, nested or diamond, got '" + o.Pattern + "'", 2);
      }
    }
    else if (arg == "--shading")
    {
      if (!next(o.Shading) || (o.Shading != "none" && o.Shading != "phong" && o.Shading != "gooch"))
      {
        return Fail("--shading expects none, phong or gooch, got '" + o.Shading + "'", 2);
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
    else if (!arg.empty() && arg[0] == '-' && arg != "-")
    {
      return Fail("unknown option '" + arg + "' (see --help)", 2);
    }
    else if (o.Mesh.empty())
    {
      o.Mesh = arg;
    }
    else
    {
      return Fail("more than one mesh given ('" + o.Mesh + "' and '" + arg + "')", 2);
    }
  }
  return -1;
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
  // Errors reach the user as one line from this program, not as VTK's dumps.
  vtkObject::GlobalWarningDisplayOff();
  const auto start = std::chrono::steady_clock::now();
  auto progress = [&](const std::string& text) {
    if (!options.Quiet)
    {
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "rap-illusion: [%6.2f s] %s\n", seconds, text.c_str());
    }
  };

  vtkSmartPointer<vtkPolyData> mesh;
  if (options.Mesh.empty())
  {
    progress("building the built-in flower model");
    vtkNew<vtkRAPFlowerSource> flower;
    flower->Update();
    mesh = flower->GetOutput();
  }
  else
  {
    progress("reading " + options.Mesh);
    std::string error;
    mesh = ReadMesh(options.Mesh, error);
    if (!mesh)
    {
      return Fail(error);
    }
    progress("read " + std::to_string(mesh->GetNumberOfPoints()) + " points, " +
      std::to_string(mesh->GetNumberOfCells()) + " cells");
  }
  if (options.Field.empty())
  {
    options.Field = "crest";
  }

  vtkNew<vtkRAPIllusion> illusion;
  illusion->SetInputData(mesh);
  const std::string& field = options.Field;
  if (field.rfind("vectors:", 0) == 0)
  {
    illusion->SetFieldSource(vtkRAPIllusion::FIELD_VECTORS);
    illusion->SetFieldArrayName(field.substr(8).c_str());
  }
  else if (field.rfind("tensors:", 0) == 0)
  {
    illusion->SetFieldSource(vtkRAPIllusion::FIELD_TENSORS);
    illusion->SetFieldArrayName(field.substr(8).c_str());
  }
  else if (field == "crest")
  {
    illusion->SetFieldSource(vtkRAPIllusion::FIELD_CREST);
  }
  else if (field == "curvature")
  {
    illusion->SetFieldSource(vtkRAPIllusion::FIELD_CURVATURE);
  }
  else
  {
    const std::string file = field.substr(7);
    progress("reading curves " + file);
    std::string error;
    vtkSmartPointer<vtkPolyData> curves = ReadCurves(file, error);
    if (!curves)
    {
      return Fail(error);
    }
    illusion->SetFieldSource(vtkRAPIllusion::FIELD_CURVES);
    illusion->SetCurvesData(curves);
  }
  if (options.Symmetry == 0)
  {
    options.Symmetry = field.rfind("vectors:", 0) == 0 ? 1 : 2;
  }
  illusion->SetSymmetry(options.Symmetry);
  vtkNew<vtkRAPPatternSource> patternNames;
  patternNames->SetPatternTypeByName(options.Pattern.c_str());
  illusion->SetPatternType(patternNames->GetPatternType());
  illusion->SetRAPSize(options.RAPSize);
  illusion->SetImageSize(options.Size);
  illusion->SetAzimuth(options.Azimuth);
  illusion->SetElevation(options.Elevation);
  illusion->SetZoom(options.Zoom);
  illusion->SetShadingMode(options.Shading == "none"
      ? vtkRAPMapper::NONE
      : (options.Shading == "gooch" ? vtkRAPMapper::GOOCH : vtkRAPMapper::PHONG));
  illusion->SetFlowAdjust(options.FlowAdjust);
  illusion->SetBackgroundFlow(options.Background);
  illusion->SetUnsharpMask(options.Unsharp);
  illusion->SetLIC(options.LIC);

  const std::string settings = illusion->GetSettingsError();
  if (!settings.empty())
  {
    return Fail(settings);
  }

  vtkNew<vtkCallbackCommand> onProgress;
  struct ProgressState
  {
    std::string Stage;
    decltype(progress)* Print;
  } state{ "", &progress };
  onProgress->SetClientData(&state);
  onProgress->SetCallback([](vtkObject* caller, unsigned long, void* client, void*) {
    auto* s = static_cast<ProgressState*>(client);
    auto* algorithm = static_cast<vtkAlgorithm*>(caller);
    const char* text = algorithm->GetProgressText();
    if (text && s->Stage != text)
    {
      s->Stage = text;
      (*s->Print)("stage: " + s->Stage);
    }
  });
  illusion->AddObserver(vtkCommand::ProgressEvent, onProgress);
  illusion->Update();
  if (illusion->GetLastErrorText()[0] != '\0')
  {
    return Fail(illusion->GetLastErrorText());
  }
  vtkImageData* picture = illusion->GetOutput();
  if (!picture || picture->GetNumberOfPoints() == 0)
  {
    return Fail("rendering produced no picture");
  }
  if (illusion->GetVisibleCurveLength() > 0.0)
  {
    auto percent = [](double share) { return std::to_string(std::lround(100.0 * share)) + "%"; };
    progress("opposite flow across " + percent(illusion->GetOppositeShare()) +
      " of visible salient curves (the same way across " + percent(illusion->GetAlignedShare()) +
      ")");
  }

  std::string error;
  if (!options.Export.empty())
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(illusion->GetProcessedMesh());
    writer->SetDataModeToAppended();
    writer->SetCompressorTypeToZLib();
    if (!WriteAtomically(writer.Get(), options.Export, error))
    {
      return Fail(error);
    }
    progress("wrote " + options.Export);
  }
  vtkNew<vtkPNGWriter> png;
  png->SetInputData(picture);
  if (!WriteAtomically(png.Get(), options.Output, error))
  {
    return Fail(error);
  }
  int dims[3];
  picture->GetDimensions(dims);
  progress("wrote " + options.Output + " (" + std::to_string(dims[0]) + "x" +
    std::to_string(dims[1]) + ")");
  return 0;
}
