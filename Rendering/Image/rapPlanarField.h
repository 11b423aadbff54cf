/**
 * @file    rapPlanarField.h
 * @brief   VTK-free sampling of a planar vector or line field (a slice of a
 *          simulation) on the pixels of an output image that covers the
 *          same rectangle, for the RAP and LIC textures of planar fields.
 *
 * The field is stored on its own (input) grid as CV_32FC2, row r along the
 * plane's second axis. A vector field stores its two in-plane components in
 * world units. A line field stores the doubled-angle form of its 2x2
 * symmetric tensor, z = ((T11 - T22) / 2, T12) (shared/docs/algorithms.md
 * section 2): both signs of a direction map to the same z, so bilinear
 * interpolation of z is interpolation of the lines, and the direction is
 * arg(z) / 2.
 *
 * Output pixel coordinates: x from 0 at the output's left edge to width at
 * its right edge; pixel i's centre x = i + 0.5 sits on input index
 * u = i * Scale[0]. Directions come back in the output's pixel frame (world
 * directions divided by the output pixel size along each axis), unit length,
 * or zero where the field's magnitude is below Threshold (a singularity).
 */
#ifndef rapPlanarField_h
#define rapPlanarField_h

#include "rapBrickTexture.h"

#include <opencv2/core.hpp>

#include <vector>

namespace rap
{

enum class FieldKind
{
  Vector, ///< signed directions: the motion follows the vectors
  Line    ///< lines (tensors): the sign is free
};

struct PlanarField
{
  FieldKind Kind = FieldKind::Vector;
  /** CV_32FC2 on the input grid: vectors, or the doubled-angle form of lines. */
  cv::Mat Values;
  /** Input index per output pixel along each axis ((N - 1) / (n - 1)). */
  double Scale[2] = { 1.0, 1.0 };
  /** World size of an output pixel along each axis. */
  double PixelSize[2] = { 1.0, 1.0 };
  /** Magnitudes (of vectors, or of z) below this count as zero. */
  double Threshold = 0.0;
};

/** The doubled-angle form z of the symmetric tensor [[t11, t12], [t12, t22]]. */
inline cv::Vec2f LineForm(double t11, double t12, double t22)
{
  return cv::Vec2f(static_cast<float>(0.5 * (t11 - t22)), static_cast<float>(t12));
}

/** Direction at output pixel coordinates (x, y), bilinear, clamped to the grid. */
cv::Vec2f SampleDirection(const PlanarField& field, double x, double y);

/** SampleDirection at every pixel centre of a width x height output (CV_32FC2); rows on
 * parallelFor. */
cv::Mat SampleDirections(
  const PlanarField& field, int width, int height, const ParallelFor& parallelFor);

/** The direction each brick shows: the field at its centre, clamped into the image. */
std::vector<cv::Vec2f> BrickDirections(const PlanarField& field, const BrickLayout& layout);

} // namespace rap

#endif
