/**
 * @class   rap::ItemBuffer
 * @brief   VTK-free software rasteriser of a triangle mesh into per-pixel
 *          triangle ids and depths: what the picture shows, pixel by pixel.
 *
 * The view-dependent stages (flow adjustment, the opposition measure) need to
 * know which surface each pixel shows, without a GPU round trip and the same
 * on every machine. Points are projected by a 4 x 4 matrix to normalised
 * device coordinates (VTK's vtkCamera::GetCompositeProjectionTransformMatrix
 * with z range -1..1), then to pixels: x in [0, Width), y in [0, Height), row
 * 0 at the bottom as in VTK images. A pixel holds the triangle whose plane is
 * nearest at its centre (smallest NDC z; front and back faces alike). A
 * triangle with a vertex behind the eye (w <= 0) is skipped. Rows are
 * rasterised in bands through the injected ParallelFor; each band writes only
 * its own pixels, so the result does not depend on the split.
 */
#ifndef rapItemBuffer_h
#define rapItemBuffer_h

#include "rapHugePages.h" // for BigVector
#include "rapParallelFor.h"
#include "vtkRAPRenderingModule.h" // for export macro

#include <Eigen/Core>

#include <array>
#include <vector>

namespace rap
{

class VTKRAPRENDERING_EXPORT ItemBuffer
{
public:
  /** A projected point: pixel x, y, NDC depth z; Valid false behind the eye. */
  struct ScreenPoint
  {
    Eigen::Vector3d Position = Eigen::Vector3d::Zero();
    bool Valid = false;
  };

  /**
   * The 4 x 4 matrix of 16 row-major values, as vtkMatrix4x4::GetData()
   * gives them: the projection matrix of a camera's
   * GetCompositeProjectionTransformMatrix(aspect, -1, 1).
   */
  static Eigen::Matrix4d Matrix(const double rowMajor[16]);

  /** Project points by matrix (row-major 4 x 4) into a width x height picture. */
  static std::vector<ScreenPoint> Project(const std::vector<Eigen::Vector3d>& points,
    const Eigen::Matrix4d& matrix, int width, int height);

  /** One point, as Project does. */
  static ScreenPoint ProjectPoint(
    const Eigen::Vector3d& point, const Eigen::Matrix4d& matrix, int width, int height);

  /** Rasterise the triangles (indices into points); ids are triangle indices. */
  void Rasterize(int width, int height, const std::vector<ScreenPoint>& points,
    const std::vector<std::array<int, 3>>& triangles,
    const ParallelFor& parallelFor = SequentialFor);

  int Width() const { return this->W; }
  int Height() const { return this->H; }
  /** Triangle shown at pixel (x, y), or -1 for the background. */
  int Item(int x, int y) const { return this->ItemIds[static_cast<size_t>(y) * this->W + x]; }
  /** Its NDC depth (+infinity for the background). */
  float Depth(int x, int y) const { return this->Depths[static_cast<size_t>(y) * this->W + x]; }
  const BigVector<int>& Items() const { return this->ItemIds; }
  /** Number of pixels that show a triangle. */
  size_t CoveredPixels() const;

private:
  /** Rasterise one triangle (pixel x, y, NDC z corners) into rows [rowBegin, rowEnd). */
  void Fill(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, int id,
    int rowBegin, int rowEnd);

  int W = 0;
  int H = 0;
  // Huge-page memory: a full-HD buffer is 16 MB, whose first touch costs
  // more in 4 KiB pages than the rasterising.
  BigVector<int> ItemIds;
  BigVector<float> Depths;
};

} // namespace rap

#endif
