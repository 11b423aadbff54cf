#include "rapIllusionOptions.h"

#include "rapScaledPNG.h"
#include "vtkRAPPatternSource.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <utility>

namespace rap {
namespace {
using Options = IllusionOptions;

// Reads an option's value into the options; returns "" when the value is
// good, else what the option expects (the message is "<option> expects
// <that>, got '<value>'").
using Reader = std::function<std::string(const std::string& value, Options& o)>;

// One option: the row of the table below.
struct OptionRow
{
  OptionGroup Group;
  const char* Names; // every spelling it accepts, ", " between them
  const char* Value; // the value's placeholder in the usage; nullptr: a switch
  const char* Help;  // its usage text; each '\n' continues it on a new line
  Reader Read;
  // What a missing (or empty) value lacks: "option <name> needs <Needs>";
  // nullptr: a missing value is a bad one, ''.
  const char* Needs = nullptr;
  // Its own message for a bad value, "%s" the value; nullptr: the one above.
  const char* Bad = nullptr;
  bool SurfaceOnly = false; // a planar field ignores it (with a warning)
};

// The allowed values of a number: [Min, Max], or (Min, Max] when AboveMin.
struct Range
{
  double Min = -HUGE_VAL, Max = HUGE_VAL;
  bool AboveMin = false;
  bool Holds(double v) const
  {
    return (this->AboveMin ? v > this->Min : v >= this->Min) && v <= this->Max;
  }
};
const Range kAnyNumber;
const Range kPositive{ 0.0, HUGE_VAL, true };

bool EndsWith(const std::string& s, const std::string& suffix)
{
  if (s.size() < suffix.size())
  {
    return false;
  }
  return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(), [](char a, char b) {
    return std::tolower(a) == std::tolower(b);
  });
}

bool SameName(const std::string& a, const std::string& b, bool ignoreCase)
{
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [ignoreCase](char x, char y) {
           return ignoreCase ? std::tolower(x) == std::tolower(y) : x == y;
         });
}

bool ParseNumber(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && std::isfinite(value);
}

bool ParseNumber(const std::string& text, int& value)
{
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  value = static_cast<int>(std::max<long>(
    std::numeric_limits<int>::min(), std::min<long>(std::numeric_limits<int>::max(), v)));
  return !text.empty() && *end == '\0';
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
    if (!ParseNumber(text.substr(from, comma - from), v))
    {
      return false;
    }
    values.push_back(v);
    from = comma + 1;
  }
  return true;
}

// The readers the rows use, one per kind of value.

Reader Switch(bool Options::*setting, bool value = true)
{
  return [=](const std::string&, Options& o) {
    o.*setting = value;
    return std::string();
  };
}

// A number in range; "a number" is what a value that is no number lacks.
Reader Number(double Options::*setting, Range range = kAnyNumber, const char* expects = "a number")
{
  return [=](const std::string& text, Options& o) -> std::string {
    double v;
    if (!ParseNumber(text, v))
    {
      return "a number";
    }
    if (!range.Holds(v))
    {
      return expects;
    }
    o.*setting = v;
    return "";
  };
}

// Two numbers, "AxB" (or "AXB"), both in range.
template<typename T>
Reader Pair(T (Options::*setting)[2], Range range, const char* expects)
{
  return [=](const std::string& text, Options& o) -> std::string {
    const size_t x = text.find_first_of("xX");
    T v[2];
    if (x == std::string::npos || !ParseNumber(text.substr(0, x), v[0]) ||
        !ParseNumber(text.substr(x + 1), v[1]) || !range.Holds(v[0]) || !range.Holds(v[1]))
    {
      return expects;
    }
    std::copy(v, v + 2, o.*setting);
    return "";
  };
}

// count comma-separated numbers, each in range.
Reader Numbers(std::vector<double> Options::*setting,
  size_t count,
  Range range,
  const char* expects)
{
  return [=](const std::string& text, Options& o) -> std::string {
    std::vector<double> v;
    if (!ParseNumbers(text, v) || v.size() != count ||
        !std::all_of(v.begin(), v.end(), [&](double x) { return range.Holds(x); }))
    {
      return expects;
    }
    o.*setting = v;
    return "";
  };
}

// One of names (the first of each pair), ignoring case where ignoreCase.
Reader Choice(int Options::*setting,
  std::vector<std::pair<std::string, int>> names,
  bool ignoreCase = false)
{
  std::string expects;
  for (size_t i = 0; i < names.size(); ++i)
  {
    expects += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i].first;
  }
  return [=](const std::string& text, Options& o) -> std::string {
    for (const auto& name : names)
    {
      if (SameName(name.first, text, ignoreCase))
      {
        o.*setting = name.second;
        return "";
      }
    }
    return expects;
  };
}

// A file name, ending in extension where one is given.
Reader File(std::string Options::*setting, const char* extension = nullptr)
{
  const std::string expects =
    std::string("a ") + (extension ? extension : "") + (extension ? " " : "") + "file name";
  return [=](const std::string& text, Options& o) -> std::string {
    if (text.empty() || (extension && !EndsWith(text, extension)))
    {
      return expects;
    }
    o.*setting = text;
    return "";
  };
}

// --field: vectors:NAME, tensors:NAME, crest, curvature or curves:FILE.
std::string ReadField(const std::string& text, Options& o)
{
  struct Source
  {
    const char* Name;
    int Value;
    bool Named; // NAME or FILE follows the name
  };
  static const Source sources[] = { { "vectors:", vtkRAPIllusion::FIELD_VECTORS, true },
    { "tensors:", vtkRAPIllusion::FIELD_TENSORS, true },
    { "crest", vtkRAPIllusion::FIELD_CREST, false },
    { "curvature", vtkRAPIllusion::FIELD_CURVATURE, false },
    { "curves:", vtkRAPIllusion::FIELD_CURVES, true } };
  for (const Source& source : sources)
  {
    const size_t n = std::char_traits<char>::length(source.Name);
    if (source.Named ? text.size() > n && text.compare(0, n, source.Name) == 0
                     : text == source.Name)
    {
      o.Field = text;
      o.FieldSource = source.Value;
      o.FieldName = text.substr(source.Named ? n : text.size());
      return "";
    }
  }
  return "vectors:NAME, tensors:NAME, crest, curvature or curves:FILE";
}

// --tiles: a paper size (rap::ParsePaperSize).
std::string ReadPaper(const std::string& text, Options& o)
{
  return rap::ParsePaperSize(text, o.Paper)
           ? ""
           : "a paper size (a0 to a6, letter, legal or WxH millimetres)";
}

std::vector<std::pair<std::string, int>> ViewNames()
{
  std::vector<std::pair<std::string, int>> names;
  for (int v = vtkRAPIllusion::VIEW_AUTO; v <= vtkRAPIllusion::VIEW_PLUS_Y; ++v)
  {
    names.emplace_back(vtkRAPIllusion::GetViewName(v), v);
  }
  return names;
}

std::vector<std::pair<std::string, int>> PatternNames()
{
  std::vector<std::pair<std::string, int>> names;
  for (int t = vtkRAPPatternSource::CIRCLE; t <= vtkRAPPatternSource::DIAMOND; ++t)
  {
    names.emplace_back(vtkRAPPatternSource::GetPatternTypeName(t), t);
  }
  return names;
}

const char* const kIntroduction = R"(Usage: rap-illusion [options] [MESH]

Renders a surface with repeated asymmetric patterns (RAPs) laid along a field
so that the static picture seems to move. Without MESH it renders the built-in
flower model. MESH may be .vtp, .vtk (legacy), .ply, .obj or .stl; or a
planar field, an image with one slice (.vti, or an image .vtk) and a point
vector (2 or 3 components) or tensor (4, 6 or 9) array, whose RAP texture
(vtkImageRAPTexture) is drawn at the data's own aspect ratio, fitted into
--size, with --field, --symmetry, --pattern, --rap-size, --lic, --lic-only.
)";

const char* const kClosing = R"(
Errors are one line on stderr, "rap-illusion: STAGE: REASON" (STAGE: options,
read, settings, input, field, crest lines, curvature, propagate, view, orient,
flow adjust, render or write; for a planar field rap texture, lic and lic
blend; with --street-art also placement, ground, preview and photo); warnings
one line each, "rap-illusion: warning:
STAGE: TEXT". A failed run writes no file: the picture and the export appear
together or not at all.

Exit status: 0 on success, 1 when the input or a stage fails, 2 for bad options.
)";

// The groups in the usage's order, with their headings.
const std::pair<OptionGroup, const char*> kGroups[] = { { OptionGroup::Output, "Output:" },
  { OptionGroup::Camera,
    "Camera (the model's silhouette fills 85% of the picture's width or height):" },
  { OptionGroup::Field, "Field and patterns:" },
  { OptionGroup::Enhancements, "Enhancements:" },
  { OptionGroup::Street,
    "Street art (an anamorphic ground painting that looks 3D from one spot):" },
  { OptionGroup::General, "" } };

// Every option of rap-illusion.
// Long by design: the option table is data, one row per option (flags, group, help, mapping).
const std::vector<OptionRow>& Table()
{
  using G = OptionGroup;
  static const std::vector<OptionRow> rows = {
    { G::Output,
      "-o, --output",
      "FILE.png",
      "picture to write (default illusion.png)",
      File(&Options::Output, ".png"),
      "a file name",
      "the output '%s' must be a .png file" },
    { G::Output,
      "--size",
      "WxH",
      "picture size in pixels (default 1920x1080)",
      Pair(&Options::Size, Range{ 16, 16384 }, "WxH with both between 16 and 16384") },
    { G::Output,
      "--interactive",
      nullptr,
      "open a window on the illusion instead of writing\n"
      "it: drag to orbit (shift: pan, wheel: zoom), and\n"
      "the picture is made again for the view when the\n"
      "camera stops; keys listed on screen ('w' writes\n"
      "the -o file; 'c' curve mode: click a crest line\n"
      "to remove it, click the surface to draw a curve,\n"
      "'f' finishes it, 'v' saves the curves as\n"
      "OUT-curves.vtp for --field curves:FILE); --size\n"
      "is the window's (default 1280x720)",
      Switch(&Options::Interactive) },
    { G::Output,
      "--export",
      "FILE.vtp",
      "also write the processed mesh with every array",
      File(&Options::Export, ".vtp"),
      "a file name",
      "the export file '%s' must be a .vtp file" },

    { G::Camera,
      "--view",
      "DIR",
      "auto (default): the direction that shows most of\n"
      "the surface and of its salient curves, keeping +Y\n"
      "up; or -z, +z, -x, +x (looking along that axis,\n"
      "+Y up), -y (+Z up), +y (-Z up)",
      Choice(&Options::View, ViewNames(), true),
      nullptr,
      nullptr,
      true },
    { G::Camera,
      "--azimuth",
      "DEG",
      "turn the camera about the view-up axis",
      Number(&Options::Azimuth),
      nullptr,
      nullptr,
      true },
    { G::Camera,
      "--elevation",
      "DEG",
      "turn the camera up or down",
      Number(&Options::Elevation),
      nullptr,
      nullptr,
      true },
    { G::Camera,
      "--roll",
      "DEG",
      "turn the camera about its view direction",
      Number(&Options::Roll),
      nullptr,
      nullptr,
      true },
    { G::Camera,
      "--zoom",
      "F",
      "zoom factor on top of the framing, > 1 moves closer",
      Number(&Options::Zoom, kPositive, "a positive factor"),
      nullptr,
      nullptr,
      true },

    { G::Field,
      "--field",
      "SOURCE",
      "where the field comes from:\n"
      "  vectors:NAME   a point 3-vector array of the mesh\n"
      "  tensors:NAME   a point 3x3 symmetric tensor array\n"
      "  crest          crest lines (ridges and valleys)\n"
      "  curvature      principal curvature directions\n"
      "  curves:FILE    your own polylines (.vtp/.vtk)\n"
      "default: crest (the paper's chain: crest lines\n"
      "propagated over the surface, opposite flow\n"
      "across them)",
      ReadField,
      "a source" },
    { G::Field,
      "--symmetry",
      "1|2|4",
      "vector, line or cross field (default: 1 for\n"
      "vectors:NAME, which keeps the vectors' sign; 2 else;\n"
      "tensors and curvature have no sign: 2 or 4)",
      Choice(&Options::Symmetry, { { "1", 1 }, { "2", 2 }, { "4", 4 } }) },
    { G::Field,
      "--pattern",
      "NAME",
      "circle, quad, nested or diamond (default: diamond\n"
      "for --symmetry 4, quad else)",
      Choice(&Options::Pattern, PatternNames()) },
    { G::Field,
      "--tiling",
      "MODE",
      "auto (default: one RAP per quad on all-quad meshes\n"
      "whose quads are about --rap-size on screen,\n"
      "field-aligned tiles else), quads or field",
      Choice(&Options::Tiling,
        { { "auto", vtkRAPOrient::AUTOMATIC },
          { "quads", vtkRAPOrient::QUAD_CELLS },
          { "field", vtkRAPOrient::FIELD_ALIGNED } }),
      nullptr,
      nullptr,
      true },
    { G::Field,
      "--refine",
      "SHARE",
      "split a coarse mesh's edges down to SHARE of its\n"
      "bounding-box diagonal for the field and the tiles\n"
      "when its mean edge is over twice that (default\n"
      "0.0125; 0: never); its crest lines stay the given\n"
      "mesh's",
      Number(&Options::Refine, Range{ 0, 1 }, "a share between 0 and 1"),
      nullptr,
      nullptr,
      true },
    { G::Field,
      "--resolve-zero-lines",
      nullptr,
      "turn the field continuously where it would jump\n"
      "by 90 degrees (flat faces between perpendicular\n"
      "creases); the tiles then fan around their corners",
      Switch(&Options::ResolveZeroLines, true),
      nullptr,
      nullptr,
      true },
    { G::Field,
      "--crest-scale",
      "RAPS",
      "find crest lines at the scale of RAPS patterns on\n"
      "screen (default 1.5): narrower bumps (scan texture,\n"
      "noise) make none, and lines shorter than half that\n"
      "are dropped; 0: every crest of the mesh as it is",
      Number(&Options::CrestScale, Range{ 0, 1000 }, "a number of RAPs between 0 and 1000"),
      nullptr,
      nullptr,
      true },
    { G::Field,
      "--rap-size",
      "PX",
      "RAP length on screen in pixels (default 48)",
      Number(&Options::RAPSize, Range{ 4, 4096 }, "pixels between 4 and 4096") },

    { G::Enhancements,
      "--no-flow-adjust",
      nullptr,
      "keep the field's own signs (no view-dependent flips)",
      Switch(&Options::FlowAdjust, false),
      nullptr,
      nullptr,
      true },
    { G::Enhancements,
      "--no-background",
      nullptr,
      "plain grey background, no opposite RAP flow",
      Switch(&Options::Background, false),
      nullptr,
      nullptr,
      true },
    { G::Enhancements,
      "--shading",
      "MODE",
      "none, phong (default) or gooch",
      Choice(&Options::Shading,
        { { "none", vtkRAPMapper::NONE },
          { "phong", vtkRAPMapper::PHONG },
          { "gooch", vtkRAPMapper::GOOCH } }),
      nullptr,
      nullptr,
      true },
    { G::Enhancements,
      "--unsharp",
      nullptr,
      "darken depth edges (unsharp-masked depth)",
      Switch(&Options::Unsharp),
      nullptr,
      nullptr,
      true },
    { G::Enhancements,
      "--lic",
      nullptr,
      "blend a line integral convolution of the field",
      Switch(&Options::LIC) },
    { G::Enhancements,
      "--lic-only",
      nullptr,
      "planar fields: write the LIC alone (grey)",
      Switch(&Options::LICOnly) },

    { G::Street,
      "--street-art",
      "H,D",
      "paint the model on the ground for an eye H metres\n"
      "high, D metres (horizontally) from the painting's\n"
      "centre; -o then writes the ground picture (top\n"
      "down, far edge at the top, its scale in the PNG's\n"
      "pHYs chunk) and --size is the eye's picture",
      Numbers(&Options::Eye, 2, kPositive, "EYE_HEIGHT,DISTANCE in metres, both positive"),
      "a value" },
    { G::Street,
      "--ground",
      "WxL",
      "the painted rectangle in metres: across x L along\n"
      "the view (default 2x3)",
      Pair(&Options::Ground, kPositive, "WxL in metres, both positive (e.g. 2x3)"),
      "a value" },
    { G::Street,
      "--ppm",
      "N",
      "ground picture pixels per metre (default 200)",
      Number(&Options::PixelsPerMetre, Range{ 1, 100000 }, "pixels per metre between 1 and 100000"),
      "a value" },
    { G::Street,
      "--eye-azimuth",
      "DEG",
      "the eye's direction of view, turned from the\n"
      "rectangle's long axis towards its +x side (0)",
      Number(&Options::EyeAzimuth),
      "a value" },
    { G::Street,
      "--model-size",
      "M",
      "the model's largest side in metres (default: the\n"
      "largest whose painting fits the rectangle)",
      Number(&Options::ModelSize, kPositive, "a positive size in metres"),
      "a value" },
    { G::Street,
      "--model-base",
      "M",
      "height of the model's lowest point: 0 stands on\n"
      "the ground, > 0 floats, < 0 sinks in (default 0)",
      Number(&Options::ModelBase),
      "a value" },
    { G::Street,
      "--model-tilt",
      "DEG",
      "tilt the model back from standing (90: face up)",
      Number(&Options::ModelTilt),
      "a value" },
    { G::Street,
      "--preview",
      "FILE.png",
      "the painting seen from the eye, on the pavement",
      File(&Options::Preview, ".png"),
      "a value" },
    { G::Street,
      "--tiles",
      "PAPER",
      "also write the ground picture on sheets of PAPER\n"
      "(a0 to a6, letter, legal or WxH millimetres):\n"
      "FILE_r1_c1.png ..., row 1 at the far edge",
      ReadPaper,
      "a value" },
    { G::Street,
      "--photo",
      "FILE",
      "a photo of the site (.png or .jpg) to lay it into",
      File(&Options::Photo),
      "a value" },
    { G::Street,
      "--photo-corners",
      "LIST",
      "the painting's corners in the photo, 8 numbers\n"
      "x,y,... in pixels from its top-left corner:\n"
      "near-left, near-right, far-right, far-left",
      Numbers(&Options::PhotoCorners,
        8,
        kAnyNumber,
        "8 numbers x,y,... (near-left, near-right, far-right, far-left corners in photo "
        "pixels)"),
      "a value" },
    { G::Street,
      "--photo-fov",
      "DEG",
      "instead of --photo-corners: the photo was taken\n"
      "from the eye, with this vertical field of view",
      Number(&Options::PhotoFov, Range{ 1, 179 }, "degrees between 1 and 179"),
      "a value" },
    { G::Street,
      "--composite",
      "FILE.png",
      "the photo with the painting laid in",
      File(&Options::Composite, ".png"),
      "a value" },

    { G::General,
      "-q, --quiet",
      nullptr,
      "no progress or warnings on stderr",
      Switch(&Options::Quiet) },
    { G::General, "-h, --help", nullptr, "this text", Switch(&Options::Help) },
  };
  return rows;
}

// The row of an option as typed (one of its Names), nullptr when none has it.
const OptionRow* FindOption(const std::string& name)
{
  for (const OptionRow& row : Table())
  {
    const std::string names = row.Names;
    for (size_t from = 0; from < names.size();)
    {
      const size_t comma = std::min(names.find(", ", from), names.size());
      if (names.compare(from, comma - from, name) == 0)
      {
        return &row;
      }
      from = comma + 2;
    }
  }
  return nullptr;
}

// What options given together cannot mean ("" when they can): the street-art
// ones, and --interactive's (one surface's illusion, without a run's files).
std::string CheckCombinations(const Options& o)
{
  if (o.Interactive && (o.StreetArt() || !o.Export.empty()))
  {
    return std::string(o.StreetArt() ? "--street-art" : "--export") +
      " does not go with --interactive, which shows the illusion in a window";
  }
  if (!o.StreetArt())
  {
    const std::string first = o.FirstGiven(OptionGroup::Street);
    return first.empty() ? "" : first + " needs --street-art";
  }
  const std::string camera = o.FirstGiven(OptionGroup::Camera);
  if (!camera.empty())
  {
    return camera + " does not apply with --street-art: the eye fixes the camera "
                    "(use --eye-azimuth to turn it)";
  }
  if (!o.PhotoCorners.empty() && o.PhotoFov > 0.0)
  {
    return "--photo-corners and --photo-fov are two ways to place the photo: give one";
  }
  const bool placed = !o.PhotoCorners.empty() || o.PhotoFov > 0.0;
  if (!o.Photo.empty() != placed || !o.Photo.empty() != !o.Composite.empty())
  {
    return "--photo, --photo-corners and --composite go together: the photo, where the "
           "painting's corners are in it (or --photo-fov, the field of view it was taken with "
           "from the eye), and the file to write";
  }
  if (!(o.ModelBase < o.Eye[0]))
  {
    char height[32];
    std::snprintf(height, sizeof height, "%g", o.Eye[0]);
    return std::string("--model-base must be below the eye's height (") + height +
           " m): nothing at or above the eye can be painted on the ground";
  }
  return "";
}

// One option of the command line, at args[i] (i moves past its value): ""
// when it is fine, else the reason.
std::string ReadOption(const std::vector<std::string>& args, size_t& i, Options& o)
{
  std::string name = args[i], value;
  const size_t equals = name.rfind("--", 0) == 0 ? name.find('=') : std::string::npos;
  const bool inlineValue = equals != std::string::npos;
  if (inlineValue)
  {
    value = name.substr(equals + 1);
    name.resize(equals);
  }
  const OptionRow* row = FindOption(name);
  if (!row)
  {
    return "unknown option '" + name + "' (see --help)";
  }
  o.GivenOptions.push_back({ name, row->Group, row->SurfaceOnly });
  bool missing = false;
  if (!row->Value)
  {
    if (inlineValue)
    {
      return "option " + name + " takes no value (see --help)";
    }
  }
  else if (!inlineValue)
  {
    missing = i + 1 >= args.size();
    value = missing ? "" : args[++i];
  }
  if (row->Needs && (missing || value.empty()))
  {
    return "option " + name + " needs " + row->Needs + " (see --help)";
  }
  const std::string expects = row->Read(value, o);
  if (expects.empty())
  {
    return "";
  }
  if (row->Bad)
  {
    std::string message = row->Bad;
    return message.replace(message.find("%s"), 2, value);
  }
  return name + " expects " + expects + ", got '" + value + "'";
}
}

std::string IllusionOptions::FirstGiven(OptionGroup group) const
{
  for (const Given& given : this->GivenOptions)
  {
    if (given.Group == group)
    {
      return given.Name;
    }
  }
  return "";
}

std::vector<std::string> IllusionOptions::SurfaceOnlyGiven() const
{
  std::vector<std::string> names;
  for (const Given& given : this->GivenOptions)
  {
    if (given.SurfaceOnly && std::find(names.begin(), names.end(), given.Name) == names.end())
    {
      names.push_back(given.Name);
    }
  }
  return names;
}

int BadOption(const std::string& reason)
{
  std::cerr << "rap-illusion: options: " << reason << std::endl;
  return 2;
}

std::string IllusionUsage()
{
  const size_t helpColumn = 26;
  std::string text = kIntroduction;
  for (const auto& group : kGroups)
  {
    text += std::string("\n") + group.second + (*group.second ? "\n" : "");
    for (const OptionRow& row : Table())
    {
      if (row.Group != group.first)
      {
        continue;
      }
      std::string line =
        std::string("  ") + row.Names + (row.Value ? " " : "") + (row.Value ? row.Value : "");
      line.resize(std::max(helpColumn, line.size() + 2), ' ');
      for (const char* c = row.Help; *c; ++c)
      {
        line += *c == '\n' ? "\n" + std::string(helpColumn, ' ') : std::string(1, *c);
      }
      text += line + "\n";
    }
  }
  return text + kClosing;
}

int ParseIllusionOptions(int argc, char* argv[], IllusionOptions& o)
{
  const std::vector<std::string> args(argv + 1, argv + argc);
  for (size_t i = 0; i < args.size(); ++i)
  {
    const std::string& arg = args[i];
    if (arg.empty() || arg[0] != '-' || arg == "-")
    {
      if (!o.Mesh.empty())
      {
        return BadOption("more than one mesh given ('" + o.Mesh + "' and '" + arg + "')");
      }
      o.Mesh = arg;
      continue;
    }
    const std::string why = ReadOption(args, i, o);
    if (!why.empty())
    {
      return BadOption(why);
    }
    if (o.Help)
    {
      std::cout << IllusionUsage();
      return 0;
    }
  }
  const std::string combination = CheckCombinations(o);
  return combination.empty() ? -1 : BadOption(combination);
}

} // namespace rap
