/**
 * @file    rapIllusionOptions.h
 * @brief   rap-illusion's options: one table from which the usage text, the
 *          parsing, the checks and their messages all come.
 *
 * Each row of the table (rapIllusionOptions.cxx) holds an option's names, the
 * placeholder of its value (none for a switch), its help text, how its value
 * is read and checked (a number in a range, one of some names, a file name
 * with its extension, ...) and the setting of IllusionOptions it fills, whose
 * fields hold vtkRAPIllusion's own values (its enums, its units), so that the
 * program copies them onto the filter as they are. The usage text (--help)
 * lists the rows in their groups; a bad value gives one message,
 * "<option> expects <what the row takes>, got '<value>'", unless the row has
 * its own.
 *
 * Options take their value as the next argument or after '=' (--size=WxH);
 * an option whose row names what it needs ("a file name") also takes an
 * empty value as missing. Every bad option is one line on stderr,
 * "rap-illusion: options: <reason>", and exit status 2.
 */
#ifndef rapIllusionOptions_h
#define rapIllusionOptions_h

#include "vtkRAPIllusion.h"
#include "vtkRAPMapper.h"
#include "vtkRAPOrient.h"

#include <string>
#include <vector>

namespace rap {

/** Where an option's row lists it in the usage; some checks go by group. */
enum class OptionGroup
{
  Output,
  Camera, ///< the camera's options (--street-art's eye replaces them)
  Field,
  Enhancements,
  Street, ///< --street-art and the options that shape the painting
  General
};

/** What the command line asks for, in vtkRAPIllusion's own values. */
struct IllusionOptions
{
  std::string Mesh; ///< empty: the built-in flower
  std::string Output = "illusion.png";
  std::string Export;
  int Size[2] = { 1920, 1080 };
  int View = vtkRAPIllusion::VIEW_AUTO;
  double Azimuth = 0.0, Elevation = 0.0, Roll = 0.0, Zoom = 1.0;
  std::string Field;     ///< --field as given ("" when not given)
  int FieldSource = -1;  ///< vtkRAPIllusion::FIELD_*; -1: not given
  std::string FieldName; ///< the array (vectors:, tensors:) or file (curves:)
  int Symmetry = 0;      ///< 0: the field source's own (vtkRAPIllusion)
  int Pattern = -1;      ///< vtkRAPPatternSource type; -1: the symmetry's own
  int Tiling = vtkRAPOrient::AUTOMATIC;
  double Refine = 0.0125; ///< vtkRAPIllusion::RefineEdgeLength
  bool ResolveZeroLines = false; ///< vtkRAPIllusion::ResolveZeroLines
  double CrestScale = 1.5; ///< vtkRAPIllusion::CrestScale
  double RAPSize = 48.0;
  bool FlowAdjust = true, Background = true, Unsharp = false, LIC = false, LICOnly = false;
  int Shading = vtkRAPMapper::PHONG;
  bool Quiet = false, Help = false;
  bool Interactive = false; ///< --interactive: a window instead of the picture file

  // --street-art (see --help); Eye is empty without it.
  std::vector<double> Eye; ///< the eye's height and distance, metres
  double EyeAzimuth = 0.0;
  double Ground[2] = { 2.0, 3.0 };
  double PixelsPerMetre = 200.0;
  double ModelSize = 0.0, ModelBase = 0.0, ModelTilt = 0.0;
  std::string Preview, Photo, Composite;
  double Paper[2] = { 0.0, 0.0 }; ///< --tiles in millimetres; 0: no sheets
  std::vector<double> PhotoCorners;
  double PhotoFov = 0.0; ///< --photo-fov, degrees; 0: the photo is placed by its corners

  /** Each option given, as typed ("-o" or "--output"), in command-line order. */
  struct Given
  {
    std::string Name;
    OptionGroup Group;
    bool SurfaceOnly; ///< a planar field ignores it
  };
  std::vector<Given> GivenOptions;

  bool StreetArt() const { return !this->Eye.empty(); }
  /** The first option given from group, "" when none was. */
  std::string FirstGiven(OptionGroup group) const;
  /** The options given that only a surface uses, in command-line order. */
  std::vector<std::string> SurfaceOnlyGiven() const;
};

/**
 * Reads the command line into options. Returns -1 to go on; otherwise the
 * exit status: 0 after printing the usage (--help), 2 after printing why
 * the options are wrong.
 */
int ParseIllusionOptions(int argc, char* argv[], IllusionOptions& options);

/** The usage text that --help prints. */
std::string IllusionUsage();

/** Prints "rap-illusion: options: <reason>" on stderr; returns 2. */
int BadOption(const std::string& reason);

} // namespace rap

#endif
