/**
 * @file    rapImageEnhancements.h
 * @brief   VTK-free image-space enhancements of a rendered RAP picture (the
 *          paper's Sect. 4.3 and its Fig. 10), on OpenCV matrices.
 *
 * Inputs come from the renderer: the picture (CV_8UC3, RGB), the window depth
 * (CV_32F, 0 near to 1 far, 1 on the background), the surface mask (CV_8U,
 * non-zero on the surface) and the projected motion direction per surface
 * pixel (CV_32FC2, unit or zero). Row 0 is the bottom row, as VTK stores
 * images; nothing here depends on it.
 *
 * - DepthUnsharpMask (Luft, Colditz, Deussen 2006): dD = G_sigma * D - D; where
 *   dD < 0 (background close to an occluder, the far side of a depth edge)
 *   the picture darkens by Strength * |dD| / depth range (nearest surface
 *   pixel to farthest pixel), a halo that
 *   separates the shape from what lies behind it.
 * - LineIntegralConvolution (Cabral & Leedom 1993): white noise averaged along
 *   the streamline of the direction field through each surface pixel, HalfLength
 *   unit steps each way (midpoint rule); the streaks show the field's lines.
 * - BackgroundField: the background's direction field, a harmonic
 *   interpolation (Laplace's equation, on a grid coarsened by Coarsening) whose
 *   boundary values at the silhouette are the surface's directions reversed,
 *   so the background flows against the surface across its outline (the
 *   paper's Sect. 4.3.1); unit length, +x where nothing constrains it.
 * - BrickTiles: RAP tiles on the background laid out in a brick pattern
 *   (every other row shifted by half a tile), each tile's slice chosen from
 *   the background field at its centre.
 */
#ifndef rapImageEnhancements_h
#define rapImageEnhancements_h

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace rap
{

void DepthUnsharpMask(
  cv::Mat& rgb, const cv::Mat& depth, const cv::Mat& mask, double sigma, double strength);

/** Returns CV_32F intensities in [0, 1] (0.5 off the surface). */
cv::Mat LineIntegralConvolution(
  const cv::Mat& direction, const cv::Mat& mask, int halfLength, std::uint32_t seed);

/** Multiply the surface pixels by (1 - blend) + blend * 2 * lic, clamped. */
void BlendLIC(cv::Mat& rgb, const cv::Mat& lic, const cv::Mat& mask, double blend);

/** CV_32FC2 unit directions for every pixel (the surface keeps its own). */
cv::Mat BackgroundField(const cv::Mat& direction, const cv::Mat& mask, int coarsening);

/**
 * Paint the background pixels (mask zero) with brick-laid RAP tiles of
 * tileSize pixels: patterns is the volume of slices (tile x tile x slices RGBA,
 * row-major, slice k at angle 2 pi k / slices), slices its depth.
 */
void BrickTiles(cv::Mat& rgb, const cv::Mat& mask, const cv::Mat& field, double tileSize,
  const std::vector<std::uint8_t>& patterns, int tile, int slices);

} // namespace rap

#endif
