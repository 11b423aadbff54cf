#include "rapBrickTexture.h"

#include "rapMath.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rap
{

namespace
{
double Shift(int row, double tile)
{
  return (row % 2) ? 0.5 * tile : 0.0;
}

/** Union-find that keeps each element's sign relative to its root. */
class SignedUnionFind
{
public:
  explicit SignedUnionFind(int n)
    : Parent(n)
    , Sign(n, 1)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }
  /** Root of i; sign becomes i's sign relative to the root. */
  int Find(int i, int& sign)
  {
    sign = 1;
    int root = i;
    while (this->Parent[root] != root)
    {
      sign *= this->Sign[root];
      root = this->Parent[root];
    }
    // Path compression: point every node on the way straight at the root.
    int s = sign;
    while (this->Parent[i] != root)
    {
      const int next = this->Parent[i];
      const int step = this->Sign[i];
      this->Parent[i] = root;
      this->Sign[i] = s;
      s *= step;
      i = next;
    }
    return root;
  }
  /** Join the sets of i and j so that sign(j) = relation * sign(i); false if already one set. */
  bool Join(int i, int j, int relation)
  {
    int si = 1, sj = 1;
    const int ri = this->Find(i, si), rj = this->Find(j, sj);
    if (ri == rj)
    {
      return false;
    }
    this->Parent[rj] = ri;
    this->Sign[rj] = si * relation * sj;
    return true;
  }

private:
  std::vector<int> Parent;
  std::vector<int> Sign;
};

double Orient2D(const cv::Point2d& a, const cv::Point2d& b, const cv::Point2d& c)
{
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

/**
 * How many times the segment pq crosses the curves. A point exactly on a
 * line counts as on its left, so a curve through a vertex is counted once.
 */
int Crossings(const std::vector<Polyline2f>& curves, const cv::Point2d& p, const cv::Point2d& q)
{
  int count = 0;
  for (const Polyline2f& curve : curves)
  {
    for (size_t i = 0; i + 1 < curve.size(); ++i)
    {
      const cv::Point2d a(curve[i].x, curve[i].y), b(curve[i + 1].x, curve[i + 1].y);
      if (std::max(a.x, b.x) < std::min(p.x, q.x) || std::min(a.x, b.x) > std::max(p.x, q.x) ||
        std::max(a.y, b.y) < std::min(p.y, q.y) || std::min(a.y, b.y) > std::max(p.y, q.y))
      {
        continue;
      }
      const bool aLeft = Orient2D(p, q, a) >= 0.0, bLeft = Orient2D(p, q, b) >= 0.0;
      const bool pLeft = Orient2D(a, b, p) >= 0.0, qLeft = Orient2D(a, b, q) >= 0.0;
      if (aLeft != bLeft && pLeft != qLeft)
      {
        ++count;
      }
    }
  }
  return count;
}

struct Link
{
  int First, Second;
  int Relation; ///< +1: same sign, -1: opposite signs
  double Weight;
};
}

BrickLayout::BrickLayout(int width, int height, double tile)
  : Width(width)
  , Height(height)
  , Tile(std::max(tile, 2.0))
{
  const int rows = static_cast<int>(std::ceil(height / this->Tile)) + 1;
  this->RowStart.assign(1, 0);
  for (int r = 0; r < rows; ++r)
  {
    const int columns =
      static_cast<int>(std::ceil((width + Shift(r, this->Tile)) / this->Tile)) + 1;
    this->RowStart.push_back(this->RowStart.back() + columns);
  }
}

int BrickLayout::RowOf(int brick) const
{
  return static_cast<int>(std::upper_bound(this->RowStart.begin(), this->RowStart.end(), brick) -
    this->RowStart.begin() - 1);
}

cv::Point2d BrickLayout::Corner(int brick) const
{
  const int r = this->RowOf(brick), c = brick - this->RowStart[r];
  return cv::Point2d(c * this->Tile - Shift(r, this->Tile), r * this->Tile);
}

cv::Point2d BrickLayout::Centre(int brick) const
{
  return this->Corner(brick) + cv::Point2d(0.5 * this->Tile, 0.5 * this->Tile);
}

cv::Point BrickLayout::SamplePixel(int brick) const
{
  const cv::Point2d c = this->Centre(brick);
  return cv::Point(std::min(std::max(static_cast<int>(c.x), 0), this->Width - 1),
    std::min(std::max(static_cast<int>(c.y), 0), this->Height - 1));
}

std::vector<std::pair<int, int>> BrickLayout::Neighbours() const
{
  std::vector<std::pair<int, int>> pairs;
  const double t = this->Tile;
  for (int r = 0; r < this->GetNumberOfRows(); ++r)
  {
    for (int b = this->RowStart[r]; b < this->RowStart[r + 1]; ++b)
    {
      if (b + 1 < this->RowStart[r + 1])
      {
        pairs.emplace_back(b, b + 1);
      }
      if (r + 1 >= this->GetNumberOfRows())
      {
        continue;
      }
      // The two bricks of the next row that overlap this one (shifts differ by half a tile).
      const double x0 = this->Corner(b).x;
      const int first = static_cast<int>(std::floor((x0 + Shift(r + 1, t)) / t)) - 1;
      for (int c = std::max(first, 0); c <= first + 2; ++c)
      {
        const int other = this->RowStart[r + 1] + c;
        if (other >= this->RowStart[r + 2])
        {
          break;
        }
        const double overlap = t - std::abs(this->Corner(other).x - x0);
        if (overlap > 1e-6 * t)
        {
          pairs.emplace_back(b, other);
        }
      }
    }
  }
  return pairs;
}

void OrientBricks(
  const BrickLayout& layout, std::vector<cv::Vec2f>& axes, const std::vector<Polyline2f>& curves)
{
  std::vector<Link> links;
  for (const auto& pair : layout.Neighbours())
  {
    const cv::Vec2f a = axes[pair.first], b = axes[pair.second];
    if (a.dot(a) < 1e-12f || b.dot(b) < 1e-12f)
    {
      continue;
    }
    const double dot = a.dot(b);
    const int aligned = dot < 0.0 ? -1 : 1;
    const cv::Point2d p = layout.Centre(pair.first), q = layout.Centre(pair.second);
    const bool across = !curves.empty() && (Crossings(curves, p, q) % 2) == 1;
    // How much the link runs along the (mean) field: 1 along it, 0 across it.
    cv::Vec2d mean(a[0] + aligned * b[0], a[1] + aligned * b[1]);
    const cv::Point2d e = (q - p) * (1.0 / std::max(cv::norm(q - p), 1e-12));
    const double along = std::abs(e.x * mean[0] + e.y * mean[1]) / std::max(cv::norm(mean), 1e-12);
    links.push_back({ pair.first, pair.second, across ? -aligned : aligned,
      std::abs(dot) * (0.25 + 0.75 * along) + (across ? 2.0 : 0.0) });
  }
  // Kruskal: the heaviest links first, each joining two trees fixes a sign.
  std::stable_sort(
    links.begin(), links.end(), [](const Link& x, const Link& y) { return x.Weight > y.Weight; });
  SignedUnionFind trees(static_cast<int>(axes.size()));
  for (const Link& link : links)
  {
    trees.Join(link.First, link.Second, link.Relation);
  }
  for (size_t i = 0; i < axes.size(); ++i)
  {
    int sign = 1;
    trees.Find(static_cast<int>(i), sign);
    axes[i] *= static_cast<float>(sign);
  }
}

void PaintBricks(cv::Mat& image, const cv::Mat& mask, const BrickLayout& layout,
  const std::vector<cv::Vec2f>& directions, const std::vector<std::uint8_t>& patterns, int tile,
  int slices, const cv::Vec4b* neutral, const ParallelFor& parallelFor)
{
  CV_Assert(image.type() == CV_8UC3 || image.type() == CV_8UC4);
  CV_Assert(mask.empty() || (mask.type() == CV_8U && mask.size() == image.size()));
  CV_Assert(static_cast<int>(directions.size()) == layout.GetNumberOfBricks());
  CV_Assert(patterns.size() >= static_cast<size_t>(tile) * tile * slices * 4);
  const int channels = image.channels();
  const double t = layout.GetTile();
  parallelFor(layout.GetNumberOfRows(), [&](int rowBegin, int rowEnd) {
    for (int b = layout.RowBegin(rowBegin); b < layout.RowBegin(rowEnd); ++b)
    {
      const cv::Vec2f d = directions[b];
      const bool blank = neutral && d.dot(d) < 1e-12f;
      const double angle = std::atan2(d[1], d[0]);
      const int slice =
        ((static_cast<int>(std::lround(angle / rap::TwoPi * slices)) % slices) + slices) % slices;
      const std::uint8_t* base = &patterns[static_cast<size_t>(slice) * tile * tile * 4];
      const cv::Point2d corner = layout.Corner(b);
      const double x0 = corner.x, y0 = corner.y;
      const int xa = std::max(static_cast<int>(std::ceil(x0)), 0);
      const int xb = std::min(static_cast<int>(std::ceil(x0 + t)), image.cols);
      const int ya = std::max(static_cast<int>(std::ceil(y0)), 0);
      const int yb = std::min(static_cast<int>(std::ceil(y0 + t)), image.rows);
      for (int y = ya; y < yb; ++y)
      {
        const int ty = std::min(static_cast<int>((y + 0.5 - y0) / t * tile), tile - 1);
        std::uint8_t* px = image.ptr<std::uint8_t>(y);
        const std::uint8_t* m = mask.empty() ? nullptr : mask.ptr<std::uint8_t>(y);
        for (int x = xa; x < xb; ++x)
        {
          if (m && m[x])
          {
            continue;
          }
          const int tx = std::min(static_cast<int>((x + 0.5 - x0) / t * tile), tile - 1);
          const std::uint8_t* texel =
            blank ? neutral->val : base + (static_cast<size_t>(ty) * tile + tx) * 4;
          std::copy(texel, texel + channels, px + static_cast<size_t>(x) * channels);
        }
      }
    }
  });
}

} // namespace rap
