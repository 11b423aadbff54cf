/**
 * @file    rapBrickTexture.h
 * @brief   VTK-free brick tiling of RAP tiles over an image (the paper's
 *          background, Sect. 4.3.1), on OpenCV matrices: the layout, the
 *          signs of a line field per brick, and the painting.
 *
 * Pixel coordinates: x runs from 0 at the left edge of the image to width at
 * its right edge, y likewise; pixel (i, j) is the square [i, i+1) x [j, j+1).
 * Row 0 is wherever the matrix's row 0 is (vtkImageData's bottom row in this
 * project); nothing here depends on it.
 *
 * Bricks: rows of Tile pixels; odd rows shifted left by half a tile; brick
 * (r, c) covers [c t - shift_r, (c + 1) t - shift_r) x [r t, (r + 1) t). Each
 * brick shows one RAP tile whose motion follows the brick's direction.
 */
#ifndef rapBrickTexture_h
#define rapBrickTexture_h

#include "rapParallelFor.h"
#include "vtkRAPRenderingModule.h" // for export macro

#include <opencv2/core.hpp>

#include <cstdint>
#include <utility>
#include <vector>

namespace rap
{

/** A polyline in pixel coordinates. */
using Polyline2f = std::vector<cv::Point2f>;

class VTKRAPRENDERING_EXPORT BrickLayout
{
public:
  /** Bricks of tile pixels (at least 2) covering a width x height image. */
  BrickLayout(int width, int height, double tile);

  int GetWidth() const { return this->Width; }
  int GetHeight() const { return this->Height; }
  double GetTile() const { return this->Tile; }
  int GetNumberOfRows() const { return static_cast<int>(this->RowStart.size()) - 1; }
  int GetNumberOfBricks() const { return this->RowStart.back(); }
  /** Bricks of row r are RowBegin(r) .. RowBegin(r + 1) - 1. */
  int RowBegin(int row) const { return this->RowStart[row]; }
  int RowOf(int brick) const;
  /** Lower-left corner and centre of a brick, pixel coordinates. */
  cv::Point2d Corner(int brick) const;
  cv::Point2d Centre(int brick) const;
  /** The image pixel whose field a brick shows: its centre's, clamped into the image. */
  cv::Point SamplePixel(int brick) const;
  /** Pairs of bricks that share an edge, each pair once with first < second. */
  std::vector<std::pair<int, int>> Neighbours() const;

private:
  int Width;
  int Height;
  double Tile;
  std::vector<int> RowStart;
};

/**
 * Choose a sign for each brick's line direction (axes: unit vectors, or zero
 * for a brick on a singularity, left as is) so that neighbours run the same
 * way, except across the curves (polylines in pixel coordinates), across
 * which they run opposite ways. Where no choice satisfies every pair (around
 * a half-integer singularity, or past the ends of an open curve) the
 * disagreement falls on the weakest links: the sign spreads along a maximum
 * spanning tree of the brick graph whose weights are the alignment |a_i . a_j|,
 * highest where the link runs along the field, and highest of all across a
 * curve. So a flip that must continue past a curve's end continues along the
 * field, where opposite flows run side by side (a shear boundary).
 */
VTKRAPRENDERING_EXPORT void OrientBricks(const BrickLayout& layout,
  std::vector<cv::Vec2f>& axes,
  const std::vector<Polyline2f>& curves);

/**
 * Paint the bricks into image (CV_8UC3 RGB, or CV_8UC4 RGBA whose alpha gets
 * the texels' alpha, the band phase), skipping pixels where mask (CV_8U, may
 * be empty) is non-zero. patterns is the volume of slices (tile x tile x
 * slices RGBA, row-major, slice k at angle 2 pi k / slices, as
 * vtkRAPPatternSource makes); each brick shows the slice nearest to its
 * direction's angle, texels sampled nearest. A brick with a zero direction
 * gets neutral (RGBA) when given, slice 0 otherwise. Brick rows run in
 * parallel.
 */
VTKRAPRENDERING_EXPORT void PaintBricks(cv::Mat& image,
  const cv::Mat& mask,
  const BrickLayout& layout,
  const std::vector<cv::Vec2f>& directions,
  const std::vector<std::uint8_t>& patterns,
  int tile,
  int slices,
  const cv::Vec4b* neutral,
  const ParallelFor& parallelFor);

} // namespace rap

#endif
