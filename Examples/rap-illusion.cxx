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
#include "vtkRAPStreetArt.h"
#include "rapScaledPNG.h"

#include "vtkCallbackCommand.h"
#include "vtkErrorCode.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkImageLIC.h"
#include "vtkImageRAPLICBlend.h"
#include "vtkImageRAPTexture.h"
#include "vtkPointData.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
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

Street art (an anamorphic ground painting that looks 3D from one spot):
  --street-art H,D        paint the model on the ground for an eye H metres
                          high, D metres (horizontally) from the painting's
                          centre; -o then writes the ground picture (top
                          down, far edge at the top, its scale in the PNG's
                          pHYs chunk) and --size is the eye's picture
  --ground WxL            the painted rectangle in metres: across x L along
                          the view (default 2x3)
  --ppm N                 ground picture pixels per metre (default 200)
  --eye-azimuth DEG       the eye's direction of view, turned from the
                          rectangle's long axis towards its +x side (0)
  --model-size M          the model's largest side in metres (default: the
                          largest whose painting fits the rectangle)
  --model-base M          height of the model's lowest point: 0 stands on
                          the ground, > 0 floats, < 0 sinks in (default 0)
  --model-tilt DEG        tilt the model back from standing (90: face up)
  --preview FILE.png      the painting seen from the eye, on the pavement
  --tiles PAPER           also write the ground picture on sheets of PAPER
                          (a0 to a6, letter, legal or WxH millimetres):
                          FILE_r1_c1.png ..., row 1 at the far edge
  --photo FILE            a photo of the site (.png or .jpg) to lay it into
  --photo-corners LIST    the painting's corners in the photo, 8 numbers
                          x,y,... in pixels from its top-left corner:
                          near-left, near-right, far-right, far-left
  --composite FILE.png    the photo with the painting laid in

  -q, --quiet             no progress or warnings on stderr
  -h, --help              this text

Errors are one line on stderr, "rap-illusion: STAGE: REASON" (STAGE: options,
read, settings, input, field, crest lines, curvature, propagate, view, orient,
flow adjust, render or write; for a planar field rap texture, lic and lic
blend; with --street-art also placement, ground, preview and photo); warnings
one line each, "rap-illusion: warning:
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

// --street-art and the options that shape the painting (see --help).
struct StreetOptions
{
  bool Enabled = false;
  double EyeHeight = 0.0, EyeDistance = 0.0, EyeAzimuth = 0.0;
  double Ground[2] = { 2.0, 3.0 };
  double PixelsPerMetre = 200.0;
  double ModelSize = 0.0, ModelBase = 0.0, ModelTilt = 0.0;
  std::string Preview, Photo, Composite, Tiles;
  double Paper[2] = { 0.0, 0.0 }; // millimetres, 0: no tiles
  std::vector<double> PhotoCorners;
  std::vector<std::string> Given; // the street options given, for the checks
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
  std::vector<std::string> CameraOptions; // given, for --street-art's check
  StreetOptions Street;
};

bool IsStreetOption(const std::string& arg)
{
  static const char* const names[] = { "--street-art", "--ground", "--ppm", "--eye-azimuth",
    "--model-size", "--model-base", "--model-tilt", "--preview", "--tiles", "--photo",
    "--photo-corners", "--composite" };
  return std::find(std::begin(names), std::end(names), arg) != std::end(names);
}

// Comma-separated finite numbers.
bool ParseNumbers(const std::string& text, std::vector<double>& values)
{
  values.clear();
  size_t from = 0;
  while (from <= text.size())
  {
    const size_t comma = std::min(text.find(',', from), text.size());
    double v;
    if (!ParseDouble(text.substr(from, comma - from), v))
    {
      return false;
    }
    values.push_back(v);
    from = comma + 1;
  }
  return true;
}

// One street-art option; the reason it is wrong ("" when it is fine).
std::string ParseStreetOption(const std::string& arg, const std::string& value, StreetOptions& s)
{
  s.Given.push_back(arg);
  std::vector<double> v;
  double number = 0.0;
  const bool isNumber = ParseDouble(value, number);
  if (arg == "--street-art")
  {
    if (!ParseNumbers(value, v) || v.size() != 2 || !(v[0] > 0.0) || !(v[1] > 0.0))
    {
      return "--street-art expects EYE_HEIGHT,DISTANCE in metres, both positive, got '" + value +
        "'";
    }
    s.Enabled = true;
    s.EyeHeight = v[0];
    s.EyeDistance = v[1];
  }
  else if (arg == "--ground")
  {
    const size_t x = value.find_first_of("xX");
    double w = 0.0, l = 0.0;
    if (x == std::string::npos || !ParseDouble(value.substr(0, x), w) ||
      !ParseDouble(value.substr(x + 1), l) || !(w > 0.0) || !(l > 0.0))
    {
      return "--ground expects WxL in metres, both positive (e.g. 2x3), got '" + value + "'";
    }
    s.Ground[0] = w;
    s.Ground[1] = l;
  }
  else if (arg == "--ppm")
  {
    if (!isNumber || !(number >= 1.0) || number > 100000.0)
    {
      return "--ppm expects pixels per metre between 1 and 100000, got '" + value + "'";
    }
    s.PixelsPerMetre = number;
  }
  else if (arg == "--eye-azimuth" || arg == "--model-base" || arg == "--model-tilt")
  {
    if (!isNumber)
    {
      return arg + " expects a number, got '" + value + "'";
    }
    (arg == "--eye-azimuth" ? s.EyeAzimuth : arg == "--model-base" ? s.ModelBase : s.ModelTilt) =
      number;
  }
  else if (arg == "--model-size")
  {
    if (!isNumber || !(number > 0.0))
    {
      return "--model-size expects a positive size in metres, got '" + value + "'";
    }
    s.ModelSize = number;
  }
  else if (arg == "--tiles")
  {
    if (!rap::ParsePaperSize(value, s.Paper))
    {
      return "--tiles expects a paper size (a0 to a6, letter, legal or WxH millimetres), got '" +
        value + "'";
    }
  }
  else if (arg == "--photo-corners")
  {
    if (!ParseNumbers(value, s.PhotoCorners) || s.PhotoCorners.size() != 8)
    {
      return "--photo-corners expects 8 numbers x,y,... (near-left, near-right, far-right, "
             "far-left corners in photo pixels), got '" +
        value + "'";
    }
  }
  else
  {
    const bool png = arg != "--photo";
    if (value.empty() || (png && !EndsWith(value, ".png")))
    {
      return arg + " expects a " + (png ? ".png file" : "file") + " name, got '" + value + "'";
    }
    (arg == "--preview" ? s.Preview : arg == "--photo" ? s.Photo : s.Composite) = value;
  }
  return "";
}

// What the street options given together cannot mean ("" when they can).
std::string CheckStreetOptions(const Options& o)
{
  const StreetOptions& s = o.Street;
  if (!s.Enabled)
  {
    return s.Given.empty() ? "" : s.Given[0] + " needs --street-art";
  }
  if (!o.CameraOptions.empty())
  {
    return o.CameraOptions[0] + " does not apply with --street-art: the eye fixes the camera "
                                "(use --eye-azimuth to turn it)";
  }
  if (!s.Photo.empty() != !s.PhotoCorners.empty() || !s.Photo.empty() != !s.Composite.empty())
  {
    return "--photo, --photo-corners and --composite go together: the photo, where the "
           "painting's corners are in it, and the file to write";
  }
  if (!(s.ModelBase < s.EyeHeight))
  {
    char height[32];
    std::snprintf(height, sizeof height, "%g", s.EyeHeight);
    return std::string("--model-base must be below the eye's height (") + height +
      " m): nothing at or above the eye can be painted on the ground";
  }
  return "";
}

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
      o.CameraOptions.push_back(arg);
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
      if (arg != "--rap-size")
      {
        o.CameraOptions.push_back(arg);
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
    else if (IsStreetOption(arg))
    {
      if (!next(value))
      {
        return needs("a value");
      }
      const std::string why = ParseStreetOption(arg, value, o.Street);
      if (!why.empty())
      {
        return BadOption(why);
      }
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
  const std::string street = CheckStreetOptions(o);
  if (!street.empty())
  {
    return BadOption(street);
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
  const StreetOptions& s = o.Street;
  art->SetEyeHeight(s.EyeHeight);
  art->SetEyeDistance(s.EyeDistance);
  art->SetEyeAzimuth(s.EyeAzimuth);
  art->SetGroundSize(s.Ground[0], s.Ground[1]);
  art->SetPixelsPerMetre(s.PixelsPerMetre);
  art->SetModelSize(s.ModelSize);
  art->SetModelBase(s.ModelBase);
  art->SetModelTilt(s.ModelTilt);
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
  std::snprintf(line, sizeof line,
    "painted %g x %g m: the model %.2f m across its largest side, its lowest point %g m above "
    "the ground; the narrowest RAP bands %.1f ground pixels wide",
    s.Ground[0], s.Ground[1], art->GetModelSize() > 0.0 ? art->GetModelSize() : art->GetPlacedSize(),
    s.ModelBase, art->GetNarrowestBand());
  report.Progress(line);
  return true;
}

// --street-art's files, all or nothing: the ground picture (and its sheets),
// the preview, the composite, the export; the exit status.
int WriteStreetFiles(vtkRAPStreetArt* art, const Options& o, const Reporter& report)
{
  const StreetOptions& s = o.Street;
  OutputFiles files;
  std::string error;
  std::vector<std::string> written;
  auto writePNG = [&](vtkImageData* image, int x, int y, int w, int h, double ppm,
                    const std::string& path) {
    int dims[3];
    image->GetDimensions(dims);
    const rap::PictureView view{ static_cast<const std::uint8_t*>(image->GetScalarPointer()),
      dims[0], dims[1], image->GetNumberOfScalarComponents() };
    const std::vector<std::uint8_t> png = rap::EncodeScaledPNG(view, x, y, w, h, ppm, error);
    if (png.empty() || !files.WriteBytes(png.data(), png.size(), path, error))
    {
      return false;
    }
    written.push_back(path + " (" + std::to_string(w) + "x" + std::to_string(h) + ")");
    return true;
  };
  vtkImageData* ground = art->GetGroundPicture();
  int dims[3];
  ground->GetDimensions(dims);
  if (!writePNG(ground, 0, 0, dims[0], dims[1], s.PixelsPerMetre, o.Output))
  {
    return Fail("write", error);
  }
  if (s.Paper[0] > 0.0)
  {
    const int tw = std::max(1, static_cast<int>(std::lround(s.Paper[0] * 1e-3 * s.PixelsPerMetre)));
    const int th = std::max(1, static_cast<int>(std::lround(s.Paper[1] * 1e-3 * s.PixelsPerMetre)));
    for (const rap::PaperTile& tile : rap::PaperTiles(dims[0], dims[1], tw, th))
    {
      if (!writePNG(ground, tile.X, tile.Y, tile.Width, tile.Height, s.PixelsPerMetre,
            rap::TileFileName(o.Output, tile)))
      {
        return Fail("write", error);
      }
    }
  }
  vtkImageData* preview = art->GetPreview();
  preview->GetDimensions(dims);
  if (!s.Preview.empty() && !writePNG(preview, 0, 0, dims[0], dims[1], 0.0, s.Preview))
  {
    return Fail("write", error);
  }
  if (!s.Photo.empty())
  {
    vtkSmartPointer<vtkImageData> photo = ReadPhoto(s.Photo);
    if (!photo)
    {
      return 1;
    }
    vtkImageData* composite = art->ComposeOnPhoto(photo, s.PhotoCorners.data());
    if (!composite)
    {
      return Fail(art->GetFailedStage(), art->GetLastErrorText());
    }
    composite->GetDimensions(dims);
    if (!writePNG(composite, 0, 0, dims[0], dims[1], 0.0, s.Composite))
    {
      return Fail("write", error);
    }
  }
  if (!o.Export.empty())
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(art->GetIllusion()->GetProcessedMesh());
    writer->SetDataModeToAppended();
    writer->SetCompressorTypeToZLib();
    if (!files.Write(writer.Get(), o.Export, error))
    {
      return Fail("write", error);
    }
    written.push_back(o.Export);
  }
  if (!files.Commit(error))
  {
    return Fail("write", error);
  }
  for (const std::string& file : written)
  {
    report.Progress("wrote " + file);
  }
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
    return options.Street.Enabled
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
  if (options.Field.empty())
  {
    options.Field = "crest";
  }
  if (options.Street.Enabled)
  {
    vtkNew<vtkRAPStreetArt> art;
    art->SetInputData(mesh);
    if (!Configure(art->GetIllusion(), options, report) || !RunStreetArt(art, options, report))
    {
      return 1;
    }
    return WriteStreetFiles(art, options, report);
  }
  vtkNew<vtkRAPIllusion> illusion;
  illusion->SetInputData(mesh);
  if (!Configure(illusion, options, report) || !RunIllusion(illusion, report))
  {
    return 1;
  }
  return WriteFiles(illusion, options, report);
}
