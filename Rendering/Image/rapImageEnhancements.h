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
 *   Optional curves (polylines in pixel coordinates: x from 0 at the left
 *   edge to width at the right) that cross the background are boundary
 *   values too: the background cells they cross take their tangent.
 * - BrickTiles: RAP tiles on the background laid out in a brick pattern
 *   (every other row shifted by half a tile), each tile's slice chosen from
 *   the background field at its centre (rapBrickTexture.h does the work).
 * - GoochTone: the modified Gooch shading in CIELAB (algorithms.md section
 *   6): a light-band pixel keeps its L* and its (a*, b*) chroma turns about
 *   the L axis by an angle set by the shading intensity.
 *
 * The loops of the functions that take a ParallelFor run on the one they are
 * given: the vtkImage* filters, which vtkRAPIllusion uses, pass rap::SMPFor
 * (vtkSMPTools), so the project's own loops share one thread pool; tests may
 * pass rap::SequentialFor. (OpenCV's own calls inside, such as GaussianBlur,
 * keep OpenCV's threads.)
 */
#ifndef rapImageEnhancements_h
#define rapImageEnhancements_h

#include "rapBrickTexture.h" // for Polyline2f, ParallelFor
#include "vtkRAPRenderingModule.h" // for export macro

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace rap
{

VTKRAPRENDERING_EXPORT void DepthUnsharpMask(cv::Mat& rgb,
  const cv::Mat& depth,
  const cv::Mat& mask,
  double sigma,
  double strength,
  const ParallelFor& parallelFor);

/**
 * Returns CV_32F intensities in [0, 1] (0.5 off the surface): WhiteNoise(seed),
 * ConvolveAlongField, then StretchContrast over the mask.
 */
VTKRAPRENDERING_EXPORT cv::Mat LineIntegralConvolution(const cv::Mat& direction,
  const cv::Mat& mask,
  int halfLength,
  std::uint32_t seed,
  const ParallelFor& parallelFor);

/** CV_32F uniform noise in [0, 1), drawn row by row from std::mt19937(seed). */
VTKRAPRENDERING_EXPORT cv::Mat WhiteNoise(int width, int height, std::uint32_t seed);

/**
 * The box-kernel LIC of noise (CV_32F, the size of direction): each pixel of
 * the mask is the mean of the noise at the pixels on its streamline,
 * halfLength steps each way (midpoint rule in float; directions longer than
 * unit are normalised; line fields are followed the way the step came). A
 * streamline stops at the mask's edge, the image's edge or a zero direction.
 * Off the mask: 0.5. Rows run on parallelFor.
 */
VTKRAPRENDERING_EXPORT cv::Mat ConvolveAlongField(const cv::Mat& direction,
  const cv::Mat& mask,
  const cv::Mat& noise,
  int halfLength,
  const ParallelFor& parallelFor);

/** Linear stretch of the masked values to mean 0.5, standard deviation 0.18, clamped to [0, 1]. */
VTKRAPRENDERING_EXPORT void StretchContrast(cv::Mat& lic, const cv::Mat& mask);

/** Histogram equalisation of the masked values (4096 bins) to a uniform spread over [0, 1]. */
VTKRAPRENDERING_EXPORT void EqualizeContrast(cv::Mat& lic, const cv::Mat& mask);

/** Multiply the surface pixels by (1 - blend) + blend * 2 * lic, clamped. */
VTKRAPRENDERING_EXPORT void BlendLIC(cv::Mat& rgb,
  const cv::Mat& lic,
  const cv::Mat& mask,
  double blend);

/** CV_32FC2 unit directions for every pixel (the surface keeps its own). */
VTKRAPRENDERING_EXPORT cv::Mat BackgroundField(const cv::Mat& direction,
  const cv::Mat& mask,
  int coarsening);

/** Which way a curve's tangent runs as a boundary value. */
enum class CurveSense
{
  Aligned, ///< the way the background without curves runs along the curve (summed)
  AsGiven  ///< from each polyline's first point towards its last
};

/**
 * BackgroundField with curves as further boundary values: the background
 * cells that a curve crosses take its tangent (cells where crossing curves
 * cancel take nothing). With no curves the same as the function above.
 */
VTKRAPRENDERING_EXPORT cv::Mat BackgroundField(const cv::Mat& direction,
  const cv::Mat& mask,
  int coarsening,
  const std::vector<Polyline2f>& curves,
  CurveSense sense);

/**
 * The background field of BackgroundField kept at the coarse grid's size, so
 * that a caller that needs a few pixels (BrickTiles reads one per brick) does
 * not make the full-size field: At evaluates one pixel as the full field has
 * it (the bilinear upsampling of cv::resize with INTER_LINEAR, then unit
 * length; the surface pixels keep their own direction). The direction and
 * mask matrices are shared, not copied: keep them unchanged while it is used.
 */
class VTKRAPRENDERING_EXPORT BackgroundSolution
{
public:
  BackgroundSolution(const cv::Mat& direction,
    const cv::Mat& mask,
    int coarsening,
    const std::vector<Polyline2f>& curves,
    CurveSense sense);
  /** The unit direction at pixel (x, y), inside the picture. */
  cv::Vec2f At(int x, int y) const;
  /** Every pixel's direction (what BackgroundField returns), rows on parallelFor. */
  cv::Mat Field(const ParallelFor& parallelFor) const;
  /** The coarse solution (CV_32FC2, a value per cell), before upsampling. */
  const cv::Mat& GetCoarse() const { return this->Coarse; }

private:
  cv::Mat Direction, Mask;
  cv::Mat Coarse; // CV_32FC2, one value per cell; empty when no cell is free
  int Cell = 1;
};

/**
 * Paint the background pixels (mask zero) with brick-laid RAP tiles of
 * tileSize pixels: patterns is the volume of slices (tile x tile x slices RGBA,
 * row-major, slice k at angle 2 pi k / slices), slices its depth. Brick rows
 * run on parallelFor.
 */
VTKRAPRENDERING_EXPORT void BrickTiles(cv::Mat& rgb,
  const cv::Mat& mask,
  const cv::Mat& field,
  double tileSize,
  const std::vector<std::uint8_t>& patterns,
  int tile,
  int slices,
  const ParallelFor& parallelFor);

/** BrickTiles with the field of a BackgroundSolution, read at the bricks' pixels only. */
VTKRAPRENDERING_EXPORT void BrickTiles(cv::Mat& rgb,
  const cv::Mat& mask,
  const BackgroundSolution& field,
  double tileSize,
  const std::vector<std::uint8_t>& patterns,
  int tile,
  int slices,
  const ParallelFor& parallelFor);

/** CIELAB (D65) of an sRGB colour (components in [0, 1]). */
VTKRAPRENDERING_EXPORT cv::Vec3d SRGBToLab(const cv::Vec3d& srgb);

/** sRGB (components in [0, 1], clipped) of a CIELAB colour. */
VTKRAPRENDERING_EXPORT cv::Vec3d LabToSRGB(const cv::Vec3d& lab);

/**
 * The sRGB colour with srgb's L* and its (a*, b*) turned by turn radians
 * (a' = a cos p - b sin p, b' = a sin p + b cos p); where that leaves the
 * gamut the chroma shrinks (bisection) until it fits, so L* and hue stay.
 */
VTKRAPRENDERING_EXPORT cv::Vec3d TurnChroma(const cv::Vec3d& srgb, double turn);

/**
 * Gooch tone in CIELAB: each pixel of rgb (CV_8UC3 or CV_8UC4; alpha kept)
 * where lightBand (CV_8U) is non-zero becomes TurnChroma(colour,
 * maxTurn * (1 - 2 intensity)), intensity (CV_32F) clamped to [0, 1]: lit
 * pixels turn by -maxTurn (yellow towards orange, warm), unlit ones by
 * +maxTurn (towards green, cool), as vtkRAPMapper's GOOCH shading does.
 */
VTKRAPRENDERING_EXPORT void GoochTone(cv::Mat& rgb,
  const cv::Mat& intensity,
  const cv::Mat& lightBand,
  double maxTurn,
  const ParallelFor& parallelFor);

} // namespace rap

#endif
