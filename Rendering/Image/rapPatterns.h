/**
 * @file    rapPatterns.h
 * @brief   VTK-free rasteriser of repeated asymmetric patterns (RAPs).
 *
 * A RAP tile is the unit square [0,1)^2 in its own (s, t) frame. It holds one
 * element (a circle, a square or a diamond, turned with the motion direction
 * d) on a surround, cut
 * into the four bands of Kitaoka's optimized Fraser-Wilcox illusion: with
 * increasing arc length along the motion direction d the colours run
 * surround (light) -> black -> dark -> white -> light, so the illusory motion
 * follows +d (shared/docs/algorithms.md section 1). The black band is the
 * element's trailing crescent S \ (S + w_black d), the white band its leading
 * crescent S \ (S - w_white d), the dark band the rest of S.
 *
 * Band phases: black 0, dark 1/4, white 1/2, light 3/4. The nested pattern
 * puts a second element inside the dark body whose bands continue the cycle
 * (white crescent, light body, black crescent), a RAP inside a RAP.
 *
 * Band widths are measured along d through the tile centre and given as
 * relative weights (black, dark, white, light); the default 1:2:1:2 is the one
 * of Chi et al.'s self-animating images. Every shape is mirror symmetric about
 * the d axis, so the tile's mean phase gradient points exactly along d. The
 * nested pattern uses fixed proportions (outer half-extent 0.34 of the cell,
 * crescents 30 % of it) so that the inner element has room.
 */
#ifndef rapPatterns_h
#define rapPatterns_h

#include "vtkRAPRenderingModule.h" // for export macro

#include <array>
#include <cstdint>
#include <vector>

namespace rap
{

enum class PatternType
{
  Circle = 0,     ///< Kitaoka's circle-like element
  Quad = 1,       ///< square with sides across and along d (square in the cell at slice 0)
  NestedQuad = 2, ///< a quad-like RAP with a second one inside its dark body
  Diamond = 3     ///< four-fold symmetric diamond, a vertex pointing along d
};

/** Bands of a RAP tile, in the order of the illusory motion. */
enum Band : std::uint8_t
{
  BandBlack = 0,
  BandDark = 1,
  BandWhite = 2,
  BandLight = 3,
  BandBackground = 4 ///< surround, when it differs from the light band
};

using Colour = std::array<double, 3>; ///< sRGB in [0, 1]

struct PatternStyle
{
  PatternType Type = PatternType::Quad;
  /** Colours of black, dark, white and light bands (sRGB, 0-1). */
  std::array<Colour, 4> Colours = { { { 0.0, 0.0, 0.0 }, { 40 / 255.0, 105 / 255.0, 1.0 },
    { 1.0, 1.0, 1.0 }, { 209 / 255.0, 211 / 255.0, 18 / 255.0 } } };
  /** Relative widths of black, dark, white and light bands along d. */
  std::array<double, 4> BandWidths = { { 1.0, 2.0, 1.0, 2.0 } };
  /** Surround colour; used only when UseLightBackground is false. */
  Colour Background = { { 0.5, 0.5, 0.5 } };
  bool UseLightBackground = true;
  /** Size of the inner element of NestedQuad relative to the outer one's dark body. */
  double NestingScale = 0.5;
};

/** Relative luminance (Rec. 709 / sRGB primaries) of an sRGB colour. */
VTKRAPRENDERING_EXPORT double RelativeLuminance(const Colour& c);

/** Phase of a band: black 0, dark 0.25, white 0.5, light 0.75 (background 0.75). */
VTKRAPRENDERING_EXPORT double BandPhase(int band);

/**
 * Band at point (s, t) of the tile (taken modulo 1) for motion direction
 * angle (radians, from +s towards +t).
 */
VTKRAPRENDERING_EXPORT int PatternBand(const PatternStyle& style, double angle, double s, double t);

/**
 * Rasterise one tile, size x size texels, RGBA (alpha = band phase, 255 for a
 * separate background), row-major with t increasing with the row, 4 x 4
 * supersampled so that band edges are anti-aliased.
 */
VTKRAPRENDERING_EXPORT void RasterizePattern(const PatternStyle& style,
  double angle,
  int size,
  std::vector<std::uint8_t>& rgba);

} // namespace rap

#endif
