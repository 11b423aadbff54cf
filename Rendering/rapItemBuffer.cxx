#include "rapItemBuffer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rap
{

ItemBuffer::ScreenPoint ItemBuffer::ProjectPoint(
  const Eigen::Vector3d& point, const Eigen::Matrix4d& matrix, int width, int height)
{
  const Eigen::Vector4d h = matrix * Eigen::Vector4d(point.x(), point.y(), point.z(), 1.0);
  ScreenPoint s;
  s.Valid = h.w() > 0.0 && h.allFinite();
  if (s.Valid)
  {
    s.Position = Eigen::Vector3d(0.5 * (h.x() / h.w() + 1.0) * width,
      0.5 * (h.y() / h.w() + 1.0) * height, h.z() / h.w());
  }
  return s;
}

std::vector<ItemBuffer::ScreenPoint> ItemBuffer::Project(
  const std::vector<Eigen::Vector3d>& points, const Eigen::Matrix4d& matrix, int width, int height)
{
  std::vector<ScreenPoint> screen(points.size());
  for (size_t k = 0; k < points.size(); ++k)
  {
    screen[k] = ProjectPoint(points[k], matrix, width, height);
  }
  return screen;
}

size_t ItemBuffer::CoveredPixels() const
{
  return static_cast<size_t>(
    std::count_if(this->ItemIds.begin(), this->ItemIds.end(), [](int id) { return id >= 0; }));
}

void ItemBuffer::Rasterize(int width, int height, const std::vector<ScreenPoint>& points,
  const std::vector<std::array<int, 3>>& triangles, const ParallelFor& parallelFor)
{
  this->W = std::max(width, 0);
  this->H = std::max(height, 0);
  const size_t pixels = static_cast<size_t>(this->W) * this->H;
  this->ItemIds.assign(pixels, -1);
  this->Depths.assign(pixels, std::numeric_limits<float>::infinity());
  if (pixels == 0)
  {
    return;
  }
  // Triangles sorted into bands of rows by their first row, so that each
  // band (one parallel item) visits only the triangles that touch it.
  const int bandRows = 32;
  const int bands = (this->H + bandRows - 1) / bandRows;
  std::vector<std::vector<int>> inBand(bands);
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    const ScreenPoint& a = points[triangles[t][0]];
    const ScreenPoint& b = points[triangles[t][1]];
    const ScreenPoint& c = points[triangles[t][2]];
    if (!a.Valid || !b.Valid || !c.Valid)
    {
      continue;
    }
    const double ymin = std::min({ a.Position.y(), b.Position.y(), c.Position.y() });
    const double ymax = std::max({ a.Position.y(), b.Position.y(), c.Position.y() });
    const int first = std::max(0, static_cast<int>(std::ceil(ymin - 0.5)));
    const int last = std::min(this->H - 1, static_cast<int>(std::floor(ymax - 0.5)));
    for (int band = first / bandRows; first <= last && band <= last / bandRows; ++band)
    {
      inBand[band].push_back(static_cast<int>(t));
    }
  }
  parallelFor(bands, [&](int firstBand, int lastBand) {
    for (int band = firstBand; band < lastBand; ++band)
    {
      const int rowBegin = band * bandRows;
      const int rowEnd = std::min(this->H, rowBegin + bandRows);
      for (int t : inBand[band])
      {
        const Eigen::Vector3d& a = points[triangles[t][0]].Position;
        const Eigen::Vector3d& b = points[triangles[t][1]].Position;
        const Eigen::Vector3d& c = points[triangles[t][2]].Position;
        // Twice the signed area; either winding is drawn.
        const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
        if (!(std::abs(area) > 0.0))
        {
          continue;
        }
        const double xmin = std::min({ a.x(), b.x(), c.x() });
        const double xmax = std::max({ a.x(), b.x(), c.x() });
        const double ymin = std::min({ a.y(), b.y(), c.y() });
        const double ymax = std::max({ a.y(), b.y(), c.y() });
        const int x0 = std::max(0, static_cast<int>(std::ceil(xmin - 0.5)));
        const int x1 = std::min(this->W - 1, static_cast<int>(std::floor(xmax - 0.5)));
        const int y0 = std::max(rowBegin, static_cast<int>(std::ceil(ymin - 0.5)));
        const int y1 = std::min(rowEnd - 1, static_cast<int>(std::floor(ymax - 0.5)));
        const double inv = 1.0 / area;
        for (int y = y0; y <= y1; ++y)
        {
          const double py = y + 0.5;
          for (int x = x0; x <= x1; ++x)
          {
            const double px = x + 0.5;
            // Barycentric weights of the pixel centre.
            const double wa = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) * inv;
            const double wb = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) * inv;
            const double wc = 1.0 - wa - wb;
            if (wa < 0.0 || wb < 0.0 || wc < 0.0)
            {
              continue;
            }
            const float z = static_cast<float>(wa * a.z() + wb * b.z() + wc * c.z());
            const size_t p = static_cast<size_t>(y) * this->W + x;
            if (z < this->Depths[p])
            {
              this->Depths[p] = z;
              this->ItemIds[p] = t;
            }
          }
        }
      }
    }
  });
}

} // namespace rap
