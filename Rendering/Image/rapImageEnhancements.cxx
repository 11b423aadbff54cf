#include "rapImageEnhancements.h"

#include "rapBrickTexture.h"
#include "rapLinearSolver.h"

#include <Eigen/SparseCore>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>

namespace rap
{

namespace
{
// D65 reference white (CIE XYZ, Y = 1).
constexpr double kWhite[3] = { 0.95047, 1.0, 1.08883 };
}

void DepthUnsharpMask(cv::Mat& rgb, const cv::Mat& depth, const cv::Mat& mask, double sigma,
  double strength, const ParallelFor& parallelFor)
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
  parallelFor(rgb.rows, [&](int firstRow, int lastRow) {
    for (int y = firstRow; y < lastRow; ++y)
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

cv::Mat WhiteNoise(int width, int height, std::uint32_t seed)
{
  cv::Mat noise(height, width, CV_32F);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (int y = 0; y < height; ++y)
  {
    float* n = noise.ptr<float>(y);
    for (int x = 0; x < width; ++x)
    {
      n[x] = uni(rng);
    }
  }
  return noise;
}

namespace
{
/** What a LIC step reads of a pixel, in one place (one cache line, not three). */
struct LICCell
{
  cv::Vec2f Direction; ///< at most unit length
  float Noise;
  std::int32_t Inside; ///< non-zero on the mask
};

/**
 * The pixels as cells with a border of kLICPad cells outside the mask all
 * round, so that a walk (unit steps at most) never needs a bounds check.
 */
constexpr int kLICPad = 2;
struct LICGrid
{
  std::vector<LICCell> Cells;
  int Stride = 0;
  const LICCell* Row(int y) const
  {
    return &this->Cells[static_cast<size_t>(y + kLICPad) * this->Stride + kLICPad];
  }
};

LICGrid PackCells(const cv::Mat& direction, const cv::Mat& mask, const cv::Mat& noise,
  const ParallelFor& parallelFor)
{
  const int w = direction.cols, h = direction.rows;
  LICGrid grid;
  grid.Stride = w + 2 * kLICPad;
  grid.Cells.assign(static_cast<size_t>(grid.Stride) * (h + 2 * kLICPad),
    LICCell{ cv::Vec2f(0.0f, 0.0f), 0.0f, 0 });
  parallelFor(h, [&](int begin, int end) {
    for (int y = begin; y < end; ++y)
    {
      const cv::Vec2f* d = direction.ptr<cv::Vec2f>(y);
      const float* n = noise.ptr<float>(y);
      const uchar* m = mask.ptr<uchar>(y);
      LICCell* c = const_cast<LICCell*>(grid.Row(y));
      for (int x = 0; x < w; ++x)
      {
        const float length = std::sqrt(d[x].dot(d[x]));
        c[x] = { length > 1.0f ? d[x] / length : d[x], n[x], m[x] != 0 };
      }
    }
  });
  return grid;
}

/**
 * One streamline walk of the LIC: where it is (padded pixel coordinates, so
 * truncation is the floor), the way it goes, what it has summed.
 */
struct Walk
{
  float X, Y;
  cv::Vec2f Previous;
  cv::Vec2f Here; ///< the direction of the walk's own cell
  float Sum;
  int Count;
  bool Alive;
};

/**
 * One unit step of a walk (midpoint rule, nearest noise sample); false where
 * the walk stops (the mask's or the image's edge, a zero direction). The
 * walk's own cell is inside the mask: the step before checked it and kept
 * its direction.
 */
inline bool Step(const LICCell* cells, int stride, Walk& k)
{
  // A line field may flip sign between pixels, so keep going the way we came.
  cv::Vec2f d = k.Here;
  if (d.dot(k.Previous) < 0.0f)
  {
    d = -d;
  }
  if (d.dot(d) < 1e-6f)
  {
    return false;
  }
  const int mx = static_cast<int>(k.X + 0.5f * d[0]), my = static_cast<int>(k.Y + 0.5f * d[1]);
  // Off the image the border's zero direction falls back to d.
  cv::Vec2f dm = cells[my * stride + mx].Direction;
  if (dm.dot(d) < 0.0f)
  {
    dm = -dm;
  }
  if (dm.dot(dm) < 1e-6f)
  {
    dm = d;
  }
  k.X += dm[0];
  k.Y += dm[1];
  k.Previous = dm;
  const LICCell& next = cells[static_cast<int>(k.Y) * stride + static_cast<int>(k.X)];
  if (!next.Inside)
  {
    return false;
  }
  k.Sum += next.Noise;
  ++k.Count;
  k.Here = next.Direction;
  return true;
}

/**
 * The LIC of pixels x0 .. x0 + lanes - 1 of row y. Their walks advance in
 * lockstep: each step waits on two dependent loads, and independent walks
 * side by side let the processor overlap those waits (twice as fast as one
 * walk at a time here). Each pixel's arithmetic is what a walk of its own
 * would do: the walk carries the pixel's running sum.
 */
template <int Lanes>
void ConvolveRun(const LICGrid& grid, int x0, int lanes, int y, int steps, float* out)
{
  Walk walks[Lanes];
  float sum[Lanes];
  int count[Lanes];
  const LICCell* row = grid.Row(y);
  for (int i = 0; i < lanes; ++i)
  {
    sum[i] = row[x0 + i].Noise;
    count[i] = 1;
  }
  for (float sign : { 1.0f, -1.0f })
  {
    bool any = false;
    for (int i = 0; i < lanes; ++i)
    {
      const LICCell& c = row[x0 + i];
      walks[i] = { x0 + i + kLICPad + 0.5f, y + kLICPad + 0.5f, sign * c.Direction, c.Direction,
        sum[i], count[i], c.Inside != 0 };
      any = any || walks[i].Alive;
    }
    for (int s = 0; s < steps && any; ++s)
    {
      any = false;
      for (int i = 0; i < lanes; ++i)
      {
        if (walks[i].Alive)
        {
          walks[i].Alive = Step(grid.Cells.data(), grid.Stride, walks[i]);
          any = any || walks[i].Alive;
        }
      }
    }
    for (int i = 0; i < lanes; ++i)
    {
      sum[i] = walks[i].Sum;
      count[i] = walks[i].Count;
    }
  }
  for (int i = 0; i < lanes; ++i)
  {
    if (row[x0 + i].Inside)
    {
      out[x0 + i] = sum[i] / count[i];
    }
  }
}
}

cv::Mat ConvolveAlongField(const cv::Mat& direction, const cv::Mat& mask, const cv::Mat& noise,
  int halfLength, const ParallelFor& parallelFor)
{
  CV_Assert(direction.type() == CV_32FC2 && mask.type() == CV_8U && noise.type() == CV_32F);
  CV_Assert(mask.size() == direction.size() && noise.size() == direction.size());
  const int w = direction.cols, h = direction.rows;
  cv::Mat lic(h, w, CV_32F, cv::Scalar(0.5f));
  const int steps = std::max(halfLength, 1);
  const LICGrid grid = PackCells(direction, mask, noise, parallelFor);
  parallelFor(h, [&](int begin, int end) {
    constexpr int kLanes = 8;
    for (int y = begin; y < end; ++y)
    {
      float* l = lic.ptr<float>(y);
      for (int x = 0; x < w; x += kLanes)
      {
        ConvolveRun<kLanes>(grid, x, std::min(kLanes, w - x), y, steps, l);
      }
    }
  });
  return lic;
}

void StretchContrast(cv::Mat& lic, const cv::Mat& mask)
{
  // Averaging shrinks the noise's contrast; stretch the masked values to a
  // mean of 0.5 and a standard deviation of 0.18.
  cv::Scalar mean, stddev;
  cv::meanStdDev(lic, mean, stddev, mask);
  const double scale = stddev[0] > 1e-9 ? 0.18 / stddev[0] : 1.0;
  for (int y = 0; y < lic.rows; ++y)
  {
    float* l = lic.ptr<float>(y);
    const uchar* m = mask.ptr<uchar>(y);
    for (int x = 0; x < lic.cols; ++x)
    {
      if (m[x])
      {
        l[x] = static_cast<float>(std::min(1.0, std::max(0.0, 0.5 + (l[x] - mean[0]) * scale)));
      }
    }
  }
}

void EqualizeContrast(cv::Mat& lic, const cv::Mat& mask)
{
  // A fine histogram of the masked values, then each value becomes its
  // cumulative share (the mid-point of its bin), so the output is uniform.
  constexpr int kBins = 4096;
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(lic, &lo, &hi, nullptr, nullptr, mask);
  if (!(hi > lo))
  {
    return;
  }
  const double scale = (kBins - 1) / (hi - lo);
  std::vector<double> cdf(kBins + 1, 0.0);
  for (int y = 0; y < lic.rows; ++y)
  {
    const float* l = lic.ptr<float>(y);
    const uchar* m = mask.ptr<uchar>(y);
    for (int x = 0; x < lic.cols; ++x)
    {
      if (m[x])
      {
        cdf[1 + static_cast<int>((l[x] - lo) * scale)] += 1.0;
      }
    }
  }
  for (int b = 1; b <= kBins; ++b)
  {
    cdf[b] += cdf[b - 1];
  }
  const double total = cdf[kBins];
  for (int y = 0; y < lic.rows; ++y)
  {
    float* l = lic.ptr<float>(y);
    const uchar* m = mask.ptr<uchar>(y);
    for (int x = 0; x < lic.cols; ++x)
    {
      if (m[x])
      {
        const int b = static_cast<int>((l[x] - lo) * scale);
        l[x] = static_cast<float>(0.5 * (cdf[b] + cdf[b + 1]) / total);
      }
    }
  }
}

cv::Mat LineIntegralConvolution(const cv::Mat& direction, const cv::Mat& mask, int halfLength,
  std::uint32_t seed, const ParallelFor& parallelFor)
{
  CV_Assert(direction.type() == CV_32FC2 && mask.type() == CV_8U);
  const cv::Mat noise = WhiteNoise(direction.cols, direction.rows, seed);
  cv::Mat lic = ConvolveAlongField(direction, mask, noise, halfLength, parallelFor);
  StretchContrast(lic, mask);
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

namespace
{
/** The background problem on a grid of Cell x Cell pixel cells. */
struct CoarseGrid
{
  int Cell = 1, Width = 0, Height = 0;
  /** Summed surface direction of the surface pixels in each cell. */
  std::vector<Eigen::Vector2d> Surface;
  std::vector<char> IsSurface;
  /** Summed tangent of the curves through each background cell. */
  std::vector<Eigen::Vector2d> Curve;
  std::vector<char> IsCurve;
};

CoarseGrid CoarsenSurface(const cv::Mat& direction, const cv::Mat& mask, int coarsening)
{
  CoarseGrid g;
  g.Cell = std::max(coarsening, 1);
  g.Width = (direction.cols + g.Cell - 1) / g.Cell;
  g.Height = (direction.rows + g.Cell - 1) / g.Cell;
  const size_t cells = static_cast<size_t>(g.Width) * g.Height;
  g.Surface.assign(cells, Eigen::Vector2d::Zero());
  g.IsSurface.assign(cells, 0);
  g.Curve.assign(cells, Eigen::Vector2d::Zero());
  g.IsCurve.assign(cells, 0);
  for (int y = 0; y < direction.rows; ++y)
  {
    for (int x = 0; x < direction.cols; ++x)
    {
      if (mask.at<uchar>(y, x))
      {
        const size_t k = static_cast<size_t>(y / g.Cell) * g.Width + x / g.Cell;
        const cv::Vec2f d = direction.at<cv::Vec2f>(y, x);
        g.Surface[k] += Eigen::Vector2d(d[0], d[1]);
        g.IsSurface[k] = 1;
      }
    }
  }
  return g;
}

/** The cell holding pixel-coordinate point p, or -1 outside the grid. */
long CellOf(const CoarseGrid& g, double x, double y)
{
  const int cx = static_cast<int>(std::floor(x / g.Cell));
  const int cy = static_cast<int>(std::floor(y / g.Cell));
  if (cx < 0 || cy < 0 || cx >= g.Width || cy >= g.Height)
  {
    return -1;
  }
  return static_cast<long>(cy) * g.Width + cx;
}

/** The coarse Laplace system: its unknowns (the free cells) and equations. */
struct CoarseSystem
{
  /** The unknown of each cell, -1 for surface and curve cells. */
  std::vector<int> Index;
  int Unknowns = 0;
  Eigen::SparseMatrix<double> A;
  /** One right-hand side per component of the direction. */
  Eigen::MatrixX2d Rhs;
};

/** Numbers the free cells and assembles their five-point Laplacian with the Dirichlet values. */
CoarseSystem AssembleCoarse(const CoarseGrid& g)
{
  CoarseSystem system;
  const size_t cells = g.Surface.size();
  std::vector<int>& index = system.Index;
  index.assign(cells, -1);
  int n = 0;
  for (size_t k = 0; k < cells; ++k)
  {
    if (!g.IsSurface[k] && !g.IsCurve[k])
    {
      index[k] = n++;
    }
  }
  system.Unknowns = n;
  if (n == 0)
  {
    return system;
  }
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX2d& rhs = system.Rhs;
  rhs = Eigen::MatrixX2d::Zero(n, 2);
  const int dx[4] = { 1, -1, 0, 0 }, dy[4] = { 0, 0, 1, -1 };
  // A tiny pull towards +x keeps components that touch no surface solvable.
  const double pull = 1e-6;
  for (int y = 0; y < g.Height; ++y)
  {
    for (int x = 0; x < g.Width; ++x)
    {
      const int i = index[static_cast<size_t>(y) * g.Width + x];
      if (i < 0)
      {
        continue;
      }
      double diagonal = pull;
      rhs(i, 0) += pull;
      for (int k = 0; k < 4; ++k)
      {
        const int nx = x + dx[k], ny = y + dy[k];
        if (nx < 0 || ny < 0 || nx >= g.Width || ny >= g.Height)
        {
          continue;
        }
        const size_t nk = static_cast<size_t>(ny) * g.Width + nx;
        if (index[nk] >= 0)
        {
          diagonal += 1.0;
          entries.emplace_back(i, index[nk], -1.0);
        }
        else if (g.IsSurface[nk] && g.Surface[nk].norm() > 1e-9)
        {
          diagonal += 1.0;
          rhs.row(i) -= g.Surface[nk].normalized().transpose();
        }
        else if (g.IsCurve[nk])
        {
          diagonal += 1.0;
          rhs.row(i) += g.Curve[nk].normalized().transpose();
        }
      }
      entries.emplace_back(i, i, diagonal);
    }
  }
  system.A.resize(n, n);
  system.A.setFromTriplets(entries.begin(), entries.end());
  return system;
}

/**
 * Solve Laplace's equation for the background cells: Dirichlet values minus
 * the surface's direction in neighbouring surface cells and the curves'
 * tangents in curve cells; Neumann at the image border. Returns the coarse
 * field (surface cells hold minus their summed direction), or an empty
 * matrix when no cell is free.
 */
cv::Mat SolveCoarse(const CoarseGrid& g)
{
  const CoarseSystem system = AssembleCoarse(g);
  const int n = system.Unknowns;
  if (n == 0)
  {
    return cv::Mat();
  }
  const std::vector<int>& index = system.Index;
  const Eigen::SparseMatrix<double>& a = system.A;
  const Eigen::MatrixX2d& rhs = system.Rhs;
  // The project's one direct solver (SimplicialLDLT), factorised once for both components.
  const std::unique_ptr<LinearSolver> solver = NewDirectSolver();
  Eigen::MatrixX2d u = Eigen::MatrixX2d::Zero(n, 2);
  if (solver->Factorize(a))
  {
    u.col(0) = solver->Solve(rhs.col(0));
    u.col(1) = solver->Solve(rhs.col(1));
  }
  cv::Mat coarse(g.Height, g.Width, CV_32FC2, cv::Scalar(1.0f, 0.0f));
  for (int y = 0; y < g.Height; ++y)
  {
    for (int x = 0; x < g.Width; ++x)
    {
      const size_t k = static_cast<size_t>(y) * g.Width + x;
      const Eigen::Vector2d v = index[k] >= 0 ? Eigen::Vector2d(u.row(index[k]).transpose())
        : g.IsSurface[k]                      ? Eigen::Vector2d(-g.Surface[k])
                                              : Eigen::Vector2d(g.Curve[k].normalized());
      coarse.at<cv::Vec2f>(y, x) = cv::Vec2f(static_cast<float>(v.x()), static_cast<float>(v.y()));
    }
  }
  return coarse;
}

/**
 * Mark the background cells the curves run through, with their tangents.
 * With a reference field (coarse, as SolveCoarse returns) each curve's sense
 * is chosen to run with it (the sum of tangent . field along the curve is
 * not negative); without one, the sense of the point order.
 */
void AddCurves(CoarseGrid& g, const std::vector<Polyline2f>& curves, const cv::Mat& reference)
{
  for (const Polyline2f& curve : curves)
  {
    double agreement = 0.0;
    std::vector<std::pair<long, Eigen::Vector2d>> samples;
    for (size_t i = 0; i + 1 < curve.size(); ++i)
    {
      const Eigen::Vector2d p(curve[i].x, curve[i].y), q(curve[i + 1].x, curve[i + 1].y);
      const double length = (q - p).norm();
      if (!(length > 1e-9))
      {
        continue;
      }
      const Eigen::Vector2d t = (q - p) / length;
      // Four samples per cell so that no cell the segment crosses is missed.
      const int count = 1 + static_cast<int>(std::ceil(4.0 * length / g.Cell));
      for (int s = 0; s <= count; ++s)
      {
        const Eigen::Vector2d x = p + (q - p) * (static_cast<double>(s) / count);
        const long k = CellOf(g, x.x(), x.y());
        if (k < 0 || g.IsSurface[k])
        {
          continue;
        }
        samples.emplace_back(k, t);
        if (!reference.empty())
        {
          const cv::Vec2f r =
            reference.at<cv::Vec2f>(static_cast<int>(k / g.Width), static_cast<int>(k % g.Width));
          agreement += t.x() * r[0] + t.y() * r[1];
        }
      }
    }
    const double sense = agreement < 0.0 ? -1.0 : 1.0;
    for (const auto& sample : samples)
    {
      g.Curve[sample.first] += sense * sample.second;
    }
  }
  for (size_t k = 0; k < g.Curve.size(); ++k)
  {
    // Curves that cross in one cell may cancel: no constraint there.
    g.IsCurve[k] = !g.IsSurface[k] && g.Curve[k].norm() > 1e-6;
  }
}
}

cv::Mat BackgroundField(const cv::Mat& direction, const cv::Mat& mask, int coarsening)
{
  return BackgroundField(direction, mask, coarsening, {}, CurveSense::Aligned);
}

cv::Mat BackgroundField(const cv::Mat& direction, const cv::Mat& mask, int coarsening,
  const std::vector<Polyline2f>& curves, CurveSense sense)
{
  return BackgroundSolution(direction, mask, coarsening, curves, sense).Field(SequentialFor);
}

BackgroundSolution::BackgroundSolution(const cv::Mat& direction, const cv::Mat& mask,
  int coarsening, const std::vector<Polyline2f>& curves, CurveSense sense)
  : Direction(direction)
  , Mask(mask)
{
  CV_Assert(direction.type() == CV_32FC2 && mask.type() == CV_8U);
  CoarseGrid grid = CoarsenSurface(direction, mask, coarsening);
  this->Cell = grid.Cell;
  this->Coarse = SolveCoarse(grid);
  if (!curves.empty() && !this->Coarse.empty())
  {
    AddCurves(grid, curves, sense == CurveSense::Aligned ? this->Coarse : cv::Mat());
    this->Coarse = SolveCoarse(grid);
  }
}

namespace
{
// cv::resize's INTER_LINEAR source index and weight for destination index d
// of an upsampling by cell (src n values): the same arithmetic, in float.
void LinearTap(int d, int cell, int n, int& s, float& f)
{
  f = static_cast<float>((d + 0.5) * (1.0 / cell) - 0.5);
  s = cvFloor(f);
  f -= static_cast<float>(s);
  if (s < 0)
  {
    s = 0;
    f = 0.0f;
  }
  if (s >= n - 1)
  {
    s = n - 1;
    f = 0.0f;
  }
}
}

cv::Vec2f BackgroundSolution::At(int x, int y) const
{
  if (this->Mask.at<uchar>(y, x))
  {
    return this->Direction.at<cv::Vec2f>(y, x);
  }
  cv::Vec2f f(1.0f, 0.0f);
  if (!this->Coarse.empty())
  {
    int sx, sy;
    float fx, fy;
    LinearTap(x, this->Cell, this->Coarse.cols, sx, fx);
    LinearTap(y, this->Cell, this->Coarse.rows, sy, fy);
    const int sx1 = std::min(sx + 1, this->Coarse.cols - 1);
    const int sy1 = std::min(sy + 1, this->Coarse.rows - 1);
    const cv::Vec2f* row0 = this->Coarse.ptr<cv::Vec2f>(sy);
    const cv::Vec2f* row1 = this->Coarse.ptr<cv::Vec2f>(sy1);
    for (int c = 0; c < 2; ++c)
    {
      // Horizontal pass on both rows, then vertical, as cv::resize does.
      const float h0 = row0[sx][c] * (1.0f - fx) + row0[sx1][c] * fx;
      const float h1 = row1[sx][c] * (1.0f - fx) + row1[sx1][c] * fx;
      f[c] = h0 * (1.0f - fy) + h1 * fy;
    }
  }
  const float len = std::sqrt(f.dot(f));
  return len > 1e-6f ? f / len : cv::Vec2f(1.0f, 0.0f);
}

cv::Mat BackgroundSolution::Field(const ParallelFor& parallelFor) const
{
  cv::Mat field(this->Direction.rows, this->Direction.cols, CV_32FC2);
  parallelFor(field.rows, [&](int first, int last) {
    for (int y = first; y < last; ++y)
    {
      cv::Vec2f* out = field.ptr<cv::Vec2f>(y);
      for (int x = 0; x < field.cols; ++x)
      {
        out[x] = this->At(x, y);
      }
    }
  });
  return field;
}

namespace
{
void BrickTilesAt(cv::Mat& rgb, const cv::Mat& mask,
  const std::function<cv::Vec2f(const cv::Point&)>& fieldAt, double tileSize,
  const std::vector<std::uint8_t>& patterns, int tile, int slices, const ParallelFor& parallelFor)
{
  const BrickLayout layout(rgb.cols, rgb.rows, tileSize);
  std::vector<cv::Vec2f> directions(layout.GetNumberOfBricks());
  for (int b = 0; b < layout.GetNumberOfBricks(); ++b)
  {
    directions[b] = fieldAt(layout.SamplePixel(b));
  }
  PaintBricks(rgb, mask, layout, directions, patterns, tile, slices, nullptr, parallelFor);
}
}

void BrickTiles(cv::Mat& rgb, const cv::Mat& mask, const cv::Mat& field, double tileSize,
  const std::vector<std::uint8_t>& patterns, int tile, int slices, const ParallelFor& parallelFor)
{
  BrickTilesAt(rgb, mask, [&field](const cv::Point& p) { return field.at<cv::Vec2f>(p.y, p.x); },
    tileSize, patterns, tile, slices, parallelFor);
}

void BrickTiles(cv::Mat& rgb, const cv::Mat& mask, const BackgroundSolution& field,
  double tileSize, const std::vector<std::uint8_t>& patterns, int tile, int slices,
  const ParallelFor& parallelFor)
{
  BrickTilesAt(rgb, mask, [&field](const cv::Point& p) { return field.At(p.x, p.y); }, tileSize,
    patterns, tile, slices, parallelFor);
}

cv::Vec3d SRGBToLab(const cv::Vec3d& srgb)
{
  double linear[3];
  for (int i = 0; i < 3; ++i)
  {
    const double c = srgb[i];
    linear[i] = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  }
  const double x = 0.4124564 * linear[0] + 0.3575761 * linear[1] + 0.1804375 * linear[2];
  const double y = 0.2126729 * linear[0] + 0.7151522 * linear[1] + 0.0721750 * linear[2];
  const double z = 0.0193339 * linear[0] + 0.1191920 * linear[1] + 0.9503041 * linear[2];
  auto f = [](double t) {
    return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0;
  };
  const double fx = f(x / kWhite[0]), fy = f(y / kWhite[1]), fz = f(z / kWhite[2]);
  return cv::Vec3d(116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz));
}

namespace
{
/** Linear sRGB of a CIELAB colour (may leave [0, 1]: out of gamut). */
cv::Vec3d LabToLinear(const cv::Vec3d& lab)
{
  auto inverse = [](double f) {
    const double f3 = f * f * f;
    return f3 > 216.0 / 24389.0 ? f3 : (116.0 * f - 16.0) * 27.0 / 24389.0;
  };
  const double fy = (lab[0] + 16.0) / 116.0;
  const double x = kWhite[0] * inverse(fy + lab[1] / 500.0);
  const double y = kWhite[1] * inverse(fy);
  const double z = kWhite[2] * inverse(fy - lab[2] / 200.0);
  return cv::Vec3d(3.2404542 * x - 1.5371385 * y - 0.4985314 * z,
    -0.9692660 * x + 1.8760108 * y + 0.0415560 * z, 0.0556434 * x - 0.2040259 * y + 1.0572252 * z);
}

bool InGamut(const cv::Vec3d& linear)
{
  constexpr double eps = 1e-9;
  return linear[0] >= -eps && linear[1] >= -eps && linear[2] >= -eps && linear[0] <= 1.0 + eps &&
    linear[1] <= 1.0 + eps && linear[2] <= 1.0 + eps;
}

cv::Vec3d LinearToSRGB(const cv::Vec3d& linear)
{
  cv::Vec3d out;
  for (int i = 0; i < 3; ++i)
  {
    const double c = std::min(std::max(linear[i], 0.0), 1.0);
    out[i] = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  }
  return out;
}
}

cv::Vec3d LabToSRGB(const cv::Vec3d& lab)
{
  return LinearToSRGB(LabToLinear(lab));
}

cv::Vec3d TurnChroma(const cv::Vec3d& srgb, double turn)
{
  const cv::Vec3d lab = SRGBToLab(srgb);
  const double c = std::cos(turn), s = std::sin(turn);
  const double a = c * lab[1] - s * lab[2], b = s * lab[1] + c * lab[2];
  cv::Vec3d linear = LabToLinear(cv::Vec3d(lab[0], a, b));
  if (!InGamut(linear))
  {
    // Keep L* and the new hue; shrink the chroma until the colour fits.
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 16; ++i)
    {
      const double mid = 0.5 * (lo + hi);
      (InGamut(LabToLinear(cv::Vec3d(lab[0], mid * a, mid * b))) ? lo : hi) = mid;
    }
    linear = LabToLinear(cv::Vec3d(lab[0], lo * a, lo * b));
  }
  return LinearToSRGB(linear);
}

void GoochTone(cv::Mat& rgb, const cv::Mat& intensity, const cv::Mat& lightBand, double maxTurn,
  const ParallelFor& parallelFor)
{
  CV_Assert(rgb.type() == CV_8UC3 || rgb.type() == CV_8UC4);
  CV_Assert(intensity.type() == CV_32F && intensity.size() == rgb.size());
  CV_Assert(lightBand.type() == CV_8U && lightBand.size() == rgb.size());
  const int channels = rgb.channels();
  parallelFor(rgb.rows, [&](int begin, int end) {
    for (int y = begin; y < end; ++y)
    {
      std::uint8_t* px = rgb.ptr<std::uint8_t>(y);
      const float* l = intensity.ptr<float>(y);
      const std::uint8_t* m = lightBand.ptr<std::uint8_t>(y);
      for (int x = 0; x < rgb.cols; ++x)
      {
        if (!m[x])
        {
          continue;
        }
        std::uint8_t* p = px + static_cast<size_t>(x) * channels;
        const double light = std::min(std::max(static_cast<double>(l[x]), 0.0), 1.0);
        // Lit pixels turn one way (towards warm), shadowed ones the other.
        const cv::Vec3d out =
          TurnChroma(cv::Vec3d(p[0], p[1], p[2]) / 255.0, maxTurn * (1.0 - 2.0 * light));
        for (int c = 0; c < 3; ++c)
        {
          p[c] = cv::saturate_cast<std::uint8_t>(std::lround(out[c] * 255.0));
        }
      }
    }
  });
}

} // namespace rap
