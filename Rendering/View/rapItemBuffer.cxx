#include "rapItemBuffer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rap
{

Eigen::Matrix4d ItemBuffer::Matrix(const double rowMajor[16])
{
  return Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(rowMajor);
}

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
        this->Fill(points[triangles[t][0]].Position, points[triangles[t][1]].Position,
          points[triangles[t][2]].Position, t, rowBegin, rowEnd);
      }
    }
  });
}

void ItemBuffer::Fill(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
  int id, int rowBegin, int rowEnd)
{
  // Twice the signed area; either winding is drawn.
  const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  if (!(std::abs(area) > 0.0))
  {
    return;
  }
  const double inv = 1.0 / area;
  // Barycentric weight of each corner as a linear function of the pixel
  // centre: w = gx x + gy y + g0 (the third is 1 - the other two).
  const Eigen::Vector3d* corner[3] = { &a, &b, &c };
  double gx[3], gy[3], g0[3];
  for (int k = 0; k < 3; ++k)
  {
    const Eigen::Vector3d& p = *corner[(k + 1) % 3];
    const Eigen::Vector3d& q = *corner[(k + 2) % 3];
    gx[k] = (p.y() - q.y()) * inv;
    gy[k] = (q.x() - p.x()) * inv;
    g0[k] = (p.x() * q.y() - q.x() * p.y()) * inv;
  }
  const double zx = gx[0] * a.z() + gx[1] * b.z() + gx[2] * c.z();
  const double zy = gy[0] * a.z() + gy[1] * b.z() + gy[2] * c.z();
  const double z0 = g0[0] * a.z() + g0[1] * b.z() + g0[2] * c.z();
  const double ymin = std::min({ a.y(), b.y(), c.y() });
  const double ymax = std::max({ a.y(), b.y(), c.y() });
  const double xmin = std::min({ a.x(), b.x(), c.x() });
  const double xmax = std::max({ a.x(), b.x(), c.x() });
  const int y0 = std::max(rowBegin, static_cast<int>(std::ceil(ymin - 0.5)));
  const int y1 = std::min(rowEnd - 1, static_cast<int>(std::floor(ymax - 0.5)));
  for (int y = y0; y <= y1; ++y)
  {
    // The row's pixels where all three weights are non-negative: each weight
    // bounds x from one side.
    const double py = y + 0.5;
    double lo = xmin - 0.5, hi = xmax - 0.5;
    for (int k = 0; k < 3; ++k)
    {
      const double w0 = gy[k] * py + g0[k]; // weight at x = 0
      if (gx[k] > 0.0)
      {
        lo = std::max(lo, -w0 / gx[k] - 0.5);
      }
      else if (gx[k] < 0.0)
      {
        hi = std::min(hi, -w0 / gx[k] - 0.5);
      }
      else if (w0 < 0.0)
      {
        hi = lo - 1.0;
      }
    }
    const int x0 = std::max(0, static_cast<int>(std::ceil(lo)));
    const int x1 = std::min(this->W - 1, static_cast<int>(std::floor(hi)));
    const size_t row = static_cast<size_t>(y) * this->W;
    for (int x = x0; x <= x1; ++x)
    {
      const float z = static_cast<float>(zx * (x + 0.5) + zy * py + z0);
      const size_t p = row + x;
      if (z < this->Depths[p])
      {
        this->Depths[p] = z;
        this->ItemIds[p] = id;
      }
    }
  }
}

} // namespace rap
