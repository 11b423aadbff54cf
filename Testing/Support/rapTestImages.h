// Image helpers for rendering tests: offscreen capture, band classification
// and the phase-gradient decoding of the illusory motion direction
// (shared/docs/algorithms.md section 1: black 0, dark 1/4, white 1/2, light 3/4;
// the gradient of the phase, taken modulo 1, points along the motion).
#ifndef rapTestImages_h
#define rapTestImages_h

#include "rapPatterns.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

class vtkRenderWindow;
class vtkImageData;

namespace rap
{
namespace test
{

/** RGB image, row 0 at the bottom (VTK's convention), y up. */
struct RGBImage
{
  int Width = 0;
  int Height = 0;
  std::vector<std::uint8_t> Data;
  const std::uint8_t* At(int x, int y) const { return &Data[(static_cast<size_t>(y) * Width + x) * 3]; }
};

RGBImage Capture(vtkRenderWindow* window);
RGBImage FromImageData(vtkImageData* image);
RGBImage ReadPNG(const std::string& path);
void WritePNG(const RGBImage& image, const std::string& path);

/**
 * Band of a pixel: the nearest of the four colours if within tolerance (RGB
 * distance in 0-255 units), else -1. Pixels nearer to mid-grey (the
 * background of the tests and the program) than to any band are -1 too, so
 * anti-aliased edges go to the nearer band and the background stays out.
 */
int ClassifyBand(const std::uint8_t* rgb, const std::array<Colour, 4>& colours, double tolerance);

struct Motion
{
  double Angle = 0.0;    ///< radians, image x towards image y (up)
  double Strength = 0.0; ///< length of the summed phase gradient per pixel pair
  int Pairs = 0;         ///< neighbouring pixel pairs that both classified
};

/** Decoded motion in the window [x0, x1) x [y0, y1). */
Motion DecodeMotion(const RGBImage& image, int x0, int y0, int x1, int y1,
  const std::array<Colour, 4>& colours, double tolerance = 1000.0);

/**
 * Decoded motion angle of each block x block window (block in pixels, may be
 * fractional so that windows match whole tiles) holding at least minPairs
 * classified pairs.
 */
std::vector<double> BlockMotionAngles(const RGBImage& image, double block,
  const std::array<Colour, 4>& colours, int minPairs = 200, double tolerance = 1000.0);

/** Fraction of pixels in each band (4 entries) and unclassified (5th). */
std::array<double, 5> BandFractions(
  const RGBImage& image, const std::array<Colour, 4>& colours, double tolerance = 1000.0);

/**
 * Share of the pixels of a whose colour differs from b's by more than
 * threshold (0-255) in any channel; two pictures of different sizes fail
 * the calling test (and give 1).
 */
double DifferentShare(const RGBImage& a, const RGBImage& b, int threshold = 24);
double DifferentShare(vtkImageData* a, vtkImageData* b, int threshold = 24);

/** Smallest absolute difference of two angles, radians. */
double AngleDifference(double a, double b);

/** Pearson's correlation of pairs of values, summed one pair at a time. */
struct PairCorrelation
{
  void Add(double u, double v);
  /** The correlation of the pairs added (NaN with none, or with a constant
   * side). */
  double Value() const;

  double Sa = 0.0, Sb = 0.0, Sab = 0.0, Saa = 0.0, Sbb = 0.0;
  int N = 0;
};

/** Median of values (copy). */
double Median(std::vector<double> values);

/**
 * Period of the pattern along a direction (pixels): the mean distance between
 * successive black-to-dark transitions along lines in that direction.
 */
double MeasurePeriod(const RGBImage& image, double angle, const std::array<Colour, 4>& colours,
  double tolerance = 1000.0);

} // namespace test
} // namespace rap

#endif
