#include "rapImageEnhancements.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace rap
{

namespace
{
constexpr double kPi = 3.14159265358979323846;
}

void DepthUnsharpMask(
  cv::Mat& rgb, const cv::Mat& depth, const cv::Mat& mask, double sigma, double strength)
{
  CV_Assert(rgb.type() == CV_8UC3 && depth.type() == CV_32F && mask.type() == CV_8U);
  double lo = 1.0, hi = 0.0, unused = 0.0;
  cv::minMaxLoc(depth, &lo, &unused, nullptr, nullptr, mask);
  cv::minMaxLoc(depth, &unused, &hi);
  // The depth range of the scene (nearest surface pixel to the farthest
  // pixel, the background if any) sets the scale, so the halo does not depend
  // on where the near and far planes are.
  const double range = std::max(hi - lo, 1e-3);
  cv::Mat blurred;
  cv::GaussianBlur(depth, blurred, cv::Size(0, 0), std::max(sigma, 0.5));
  cv::parallel_for_(cv::Range(0, rgb.rows), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y)
    {
      const float* d = depth.ptr<float>(y);
      const float* b = blurred.ptr<float>(y);
      cv::Vec3b* px = rgb.ptr<cv::Vec3b>(y);
      for (int x = 0; x < rgb.cols; ++x)
      {
        // Below 1e-3 of the range it is the blur's rounding, not an edge.
        const double dd = (b[x] - d[x]) / range;
        if (dd < -1e-3)
        {
          const double f = 1.0 - strength * std::min(-dd, 1.0);
          for (int c = 0; c < 3; ++c)
          {
            px[x][c] = cv::saturate_cast<uchar>(px[x][c] * std::max(f, 0.0));
          }
        }
      }
    }
  });
}

cv::Mat LineIntegralConvolution(
  const cv::Mat& direction, const cv::Mat& mask, int halfLength, std::uint32_t seed)
{
  CV_Assert(direction.type() == CV_32FC2 && mask.type() == CV_8U);
  const int w = direction.cols, h = direction.rows;
  cv::Mat noise(h, w, CV_32F);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (int y = 0; y < h; ++y)
  {
    float* n = noise.ptr<float>(y);
    for (int x = 0; x < w; ++x)
    {
      n[x] = uni(rng);
    }
  }
  cv::Mat lic(h, w, CV_32F, cv::Scalar(0.5f));
  const int steps = std::max(halfLength, 1);
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        if (!mask.at<uchar>(y, x))
        {
          continue;
        }
        double sum = noise.at<float>(y, x);
        int count = 1;
        for (int sign : { 1, -1 })
        {
          double px = x + 0.5, py = y + 0.5;
          cv::Vec2f previous = sign * direction.at<cv::Vec2f>(y, x);
          for (int s = 0; s < steps; ++s)
          {
            const int ix = static_cast<int>(px), iy = static_cast<int>(py);
            if (ix < 0 || iy < 0 || ix >= w || iy >= h || !mask.at<uchar>(iy, ix))
            {
              break;
            }
            // Midpoint rule; a line field may flip sign between pixels, so
            // keep going the way we came.
            cv::Vec2f d = direction.at<cv::Vec2f>(iy, ix);
            if (d.dot(previous) < 0.0f)
            {
              d = -d;
            }
            if (d.dot(d) < 1e-6f)
            {
              break;
            }
            const int mx = static_cast<int>(px + 0.5 * d[0]), my = static_cast<int>(py + 0.5 * d[1]);
            cv::Vec2f dm = (mx >= 0 && my >= 0 && mx < w && my < h) ? direction.at<cv::Vec2f>(my, mx) : d;
            if (dm.dot(d) < 0.0f)
            {
              dm = -dm;
            }
            if (dm.dot(dm) < 1e-6f)
            {
              dm = d;
            }
            px += dm[0];
            py += dm[1];
            previous = dm;
            const int nx = static_cast<int>(px), ny = static_cast<int>(py);
            if (nx < 0 || ny < 0 || nx >= w || ny >= h || !mask.at<uchar>(ny, nx))
            {
              break;
            }
            sum += noise.at<float>(ny, nx);
            ++count;
          }
        }
        lic.at<float>(y, x) = static_cast<float>(sum / count);
      }
    }
  });
  // Averaging shrinks the noise's contrast; stretch the surface's values to a
  // mean of 0.5 and a standard deviation of 0.18.
  cv::Scalar mean, stddev;
  cv::meanStdDev(lic, mean, stddev, mask);
  const double scale = stddev[0] > 1e-9 ? 0.18 / stddev[0] : 1.0;
  for (int y = 0; y < h; ++y)
  {
    float* l = lic.ptr<float>(y);
    for (int x = 0; x < w; ++x)
    {
      if (mask.at<uchar>(y, x))
      {
        l[x] = static_cast<float>(std::min(1.0, std::max(0.0, 0.5 + (l[x] - mean[0]) * scale)));
      }
    }
  }
  return lic;
}

void BlendLIC(cv::Mat& rgb, const cv::Mat& lic, const cv::Mat& mask, double blend)
{
  for (int y = 0; y < rgb.rows; ++y)
  {
    cv::Vec3b* px = rgb.ptr<cv::Vec3b>(y);
    const float* l = lic.ptr<float>(y);
    for (int x = 0; x < rgb.cols; ++x)
    {
      if (mask.at<uchar>(y, x))
      {
        const double f = (1.0 - blend) + blend * 2.0 * l[x];
        for (int c = 0; c < 3; ++c)
        {
          px[x][c] = cv::saturate_cast<uchar>(px[x][c] * f);
        }
      }
    }
  }
}

cv::Mat BackgroundField(const cv::Mat& direction, const cv::Mat& mask, int coarsening)
{
  CV_Assert(direction.type() == CV_32FC2 && mask.type() == CV_8U);
  const int c = std::max(coarsening, 1);
  const int w = direction.cols, h = direction.rows;
  const int cw = (w + c - 1) / c, ch = (h + c - 1) / c;
  // Coarse cells: the summed surface direction of the surface pixels in each.
  std::vector<Eigen::Vector2d> surface(static_cast<size_t>(cw) * ch, Eigen::Vector2d::Zero());
  std::vector<char> isSurface(static_cast<size_t>(cw) * ch, 0);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      if (mask.at<uchar>(y, x))
      {
        const size_t k = static_cast<size_t>(y / c) * cw + x / c;
        const cv::Vec2f d = direction.at<cv::Vec2f>(y, x);
        surface[k] += Eigen::Vector2d(d[0], d[1]);
        isSurface[k] = 1;
      }
    }
  }
  // Unknowns: the background cells; Dirichlet values: minus the surface's
  // direction in the neighbouring surface cells; Neumann at the image border.
  std::vector<int> index(surface.size(), -1);
  int n = 0;
  for (size_t k = 0; k < surface.size(); ++k)
  {
    if (!isSurface[k])
    {
      index[k] = n++;
    }
  }
  cv::Mat field(h, w, CV_32FC2, cv::Scalar(1.0f, 0.0f));
  if (n > 0)
  {
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(n, 2);
    const int dx[4] = { 1, -1, 0, 0 }, dy[4] = { 0, 0, 1, -1 };
    // A tiny pull towards +x keeps components that touch no surface solvable.
    const double pull = 1e-6;
    for (int y = 0; y < ch; ++y)
    {
      for (int x = 0; x < cw; ++x)
      {
        const int i = index[static_cast<size_t>(y) * cw + x];
        if (i < 0)
        {
          continue;
        }
        double diagonal = pull;
        rhs(i, 0) += pull;
        for (int k = 0; k < 4; ++k)
        {
          const int nx = x + dx[k], ny = y + dy[k];
          if (nx < 0 || ny < 0 || nx >= cw || ny >= ch)
          {
            continue;
          }
          const size_t nk = static_cast<size_t>(ny) * cw + nx;
          if (index[nk] >= 0)
          {
            diagonal += 1.0;
            entries.emplace_back(i, index[nk], -1.0);
          }
          else if (surface[nk].norm() > 1e-9)
          {
            diagonal += 1.0;
            rhs.row(i) -= surface[nk].normalized().transpose();
          }
        }
        entries.emplace_back(i, i, diagonal);
      }
    }
    Eigen::SparseMatrix<double> a(n, n);
    a.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
    const Eigen::MatrixX2d u = solver.solve(rhs);
    cv::Mat coarse(ch, cw, CV_32FC2, cv::Scalar(1.0f, 0.0f));
    for (int y = 0; y < ch; ++y)
    {
      for (int x = 0; x < cw; ++x)
      {
        const size_t k = static_cast<size_t>(y) * cw + x;
        const Eigen::Vector2d v =
          index[k] >= 0 ? Eigen::Vector2d(u.row(index[k]).transpose()) : Eigen::Vector2d(-surface[k]);
        coarse.at<cv::Vec2f>(y, x) = cv::Vec2f(static_cast<float>(v.x()), static_cast<float>(v.y()));
      }
    }
    cv::resize(coarse, field, cv::Size(cw * c, ch * c), 0, 0, cv::INTER_LINEAR);
    field = field(cv::Rect(0, 0, w, h)).clone();
  }
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      cv::Vec2f& f = field.at<cv::Vec2f>(y, x);
      if (mask.at<uchar>(y, x))
      {
        f = direction.at<cv::Vec2f>(y, x);
        continue;
      }
      const float len = std::sqrt(f.dot(f));
      f = len > 1e-6f ? f / len : cv::Vec2f(1.0f, 0.0f);
    }
  }
  return field;
}

void BrickTiles(cv::Mat& rgb, const cv::Mat& mask, const cv::Mat& field, double tileSize,
  const std::vector<std::uint8_t>& patterns, int tile, int slices)
{
  const double t = std::max(tileSize, 2.0);
  const int rows = static_cast<int>(std::ceil(rgb.rows / t)) + 1;
  for (int r = 0; r < rows; ++r)
  {
    // Every other row shifted by half a tile: bricks.
    const double shift = (r % 2) ? 0.5 * t : 0.0;
    const int columns = static_cast<int>(std::ceil((rgb.cols + shift) / t)) + 1;
    for (int col = 0; col < columns; ++col)
    {
      const double x0 = col * t - shift, y0 = r * t;
      const int cx = std::min(std::max(static_cast<int>(x0 + 0.5 * t), 0), rgb.cols - 1);
      const int cy = std::min(std::max(static_cast<int>(y0 + 0.5 * t), 0), rgb.rows - 1);
      const cv::Vec2f d = field.at<cv::Vec2f>(cy, cx);
      const double angle = std::atan2(d[1], d[0]);
      const int slice =
        ((static_cast<int>(std::lround(angle / (2.0 * kPi) * slices)) % slices) + slices) % slices;
      const std::uint8_t* base = &patterns[static_cast<size_t>(slice) * tile * tile * 4];
      const int xa = std::max(static_cast<int>(std::ceil(x0)), 0);
      const int xb = std::min(static_cast<int>(std::ceil(x0 + t)), rgb.cols);
      const int ya = std::max(static_cast<int>(std::ceil(y0)), 0);
      const int yb = std::min(static_cast<int>(std::ceil(y0 + t)), rgb.rows);
      for (int y = ya; y < yb; ++y)
      {
        const int ty = std::min(static_cast<int>((y + 0.5 - y0) / t * tile), tile - 1);
        cv::Vec3b* px = rgb.ptr<cv::Vec3b>(y);
        for (int x = xa; x < xb; ++x)
        {
          if (mask.at<uchar>(y, x))
          {
            continue;
          }
          const int tx = std::min(static_cast<int>((x + 0.5 - x0) / t * tile), tile - 1);
          const std::uint8_t* texel = base + (static_cast<size_t>(ty) * tile + tx) * 4;
          px[x] = cv::Vec3b(texel[0], texel[1], texel[2]);
        }
      }
    }
  }
}

} // namespace rap
