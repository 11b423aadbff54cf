// Planar field images for the tests of the vtkImage* filters: analytic
// vector and tensor fields sampled on a vtkImageData, and per-brick decoding
// of a RAP texture (rapTestImages' phase-gradient decoder on each brick).
#ifndef rapTestFields_h
#define rapTestFields_h

#include "rapTestImages.h"

#include "vtkSmartPointer.h"

#include <functional>

class vtkImageData;

namespace rap
{
namespace test
{

/** f(x, y, tuple) fills one tuple at world point (x, y). */
using FieldFunction = std::function<void(double x, double y, double* tuple)>;

/**
 * An nx x ny XY image (origin (ox, oy, 0), spacing (sx, sy, 1)) with a point
 * array "Field" of the given components from f; 3-component arrays are also
 * the active vectors, 6 and 9 the active tensors.
 */
vtkSmartPointer<vtkImageData> FieldImage(int nx, int ny, double sx, double sy, int components,
  const FieldFunction& f, double ox = 0.0, double oy = 0.0);

/** Unit vectors along angle(x, y) as 2 or 3 components, or as a 4-, 6- or 9-component line tensor d
 * d^T. */
FieldFunction AlongAngle(const std::function<double(double x, double y)>& angle, int components);

/** One brick of a texture and what it shows. */
struct BrickMotion
{
  int Brick = -1;
  double X = 0.0, Y = 0.0; ///< centre, output pixel coordinates
  Motion Decoded;
};

/**
 * The decoded motion of every brick of tile pixels lying wholly inside the
 * image (rapBrickTexture.h's layout), decoded on its interior (one pixel in
 * from its edges) with the given colours; bricks with fewer than minPairs
 * classified pixel pairs are left out.
 */
std::vector<BrickMotion> DecodeBricks(
  const RGBImage& image, double tile, const std::array<Colour, 4>& colours, int minPairs = 100);

} // namespace test
} // namespace rap

#endif
