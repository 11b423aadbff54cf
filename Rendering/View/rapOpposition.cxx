#include "rapOpposition.h"

#include "rapMath.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rap
{

namespace
{

bool Inside(const ItemBuffer& buffer, const Eigen::Vector2d& p, int& x, int& y)
{
  x = static_cast<int>(std::floor(p.x()));
  y = static_cast<int>(std::floor(p.y()));
  return x >= 0 && y >= 0 && x < buffer.Width() && y < buffer.Height();
}

// Nearest surface depth in the 3 x 3 pixels around (x, y).
float NearestAround(const ItemBuffer& buffer, int x, int y)
{
  float nearest = std::numeric_limits<float>::infinity();
  for (int j = std::max(0, y - 1); j <= std::min(buffer.Height() - 1, y + 1); ++j)
  {
    for (int i = std::max(0, x - 1); i <= std::min(buffer.Width() - 1, x + 1); ++i)
    {
      nearest = std::min(nearest, buffer.Depth(i, j));
    }
  }
  return nearest;
}

// Does the picture show cell c's region at q, at about the depth z?
bool ShowsRegionAt(const ScreenScene& scene,
  const Eigen::Vector2d& q,
  double z,
  int c,
  double tolerance)
{
  int x, y;
  if (!Inside(*scene.Buffer, q, x, y))
  {
    return false;
  }
  const int item = scene.Buffer->Item(x, y);
  return item >= 0 && scene.CellRegion[scene.ItemCell[item]] == scene.CellRegion[c] &&
         std::abs(scene.Buffer->Depth(x, y) - z) < tolerance;
}

// Does the picture show cell c's region next to the edge point m (screen
// position and depth), offset pixels from it: towards c's centre (a step
// that stays inside the cell, so that it does not cross a neighbouring
// curve where the curve's edges zigzag), or else straight across the edge
// (unit normal on screen, across) on the side of c's centre? The second
// finds a cell seen foreshortened next to a crease, thinner than a pixel
// on screen: its centre lies almost on the edge, and the pixel there shows
// the other side.
bool ShowsSide(const ScreenScene& scene,
  const Eigen::Vector3d& m,
  const Eigen::Vector2d& across,
  int c,
  double offset,
  double tolerance)
{
  const ItemBuffer::ScreenPoint& centre = scene.CellCentre[c];
  if (!centre.Valid)
  {
    return false;
  }
  const Eigen::Vector2d towards = centre.Position.head<2>() - m.head<2>();
  const double length = towards.norm();
  if (!(length > 0.0))
  {
    return false;
  }
  if (ShowsRegionAt(
        scene, m.head<2>() + std::min(offset, length) * towards / length, m.z(), c, tolerance))
  {
    return true;
  }
  const double side = across.dot(towards);
  return std::abs(side) > 0.0 &&
         ShowsRegionAt(
           scene, m.head<2>() + std::copysign(offset, side) * across, m.z(), c, tolerance);
}
}

double OppositionResult::OppositeShare() const
{
  return this->VisibleLength > 0.0 ? this->OppositeLength / this->VisibleLength : 0.0;
}

double OppositionResult::AlignedShare() const
{
  return this->VisibleLength > 0.0 ? this->AlignedLength / this->VisibleLength : 0.0;
}

double DepthRange(const ItemBuffer& buffer)
{
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (int y = 0; y < buffer.Height(); ++y)
  {
    for (int x = 0; x < buffer.Width(); ++x)
    {
      if (buffer.Item(x, y) >= 0)
      {
        lo = std::min(lo, buffer.Depth(x, y));
        hi = std::max(hi, buffer.Depth(x, y));
      }
    }
  }
  return hi >= lo ? static_cast<double>(hi - lo) : 0.0;
}

double NeutralShare(const ScreenScene& scene, const std::vector<char>& patterned)
{
  size_t covered = 0, neutral = 0;
  for (int item : scene.Buffer->Items())
  {
    if (item >= 0)
    {
      ++covered;
      neutral += patterned[scene.ItemCell[item]] ? 0 : 1;
    }
  }
  return covered > 0 ? static_cast<double>(neutral) / covered : 0.0;
}

OppositionResult MeasureOpposition(const ScreenScene& scene,
  const std::vector<Eigen::Vector2d>& cellMotion, const std::vector<CurveEdge>& curves,
  const OppositionOptions& options, std::vector<double>* angles)
{
  OppositionResult result;
  if (angles)
  {
    angles->assign(curves.size(), -1.0);
  }
  const ItemBuffer& buffer = *scene.Buffer;
  const double range = scene.Depths >= 0.0 ? scene.Depths : DepthRange(buffer);
  const double tolerance = options.DepthTolerance * std::max(range, 1e-6);
  const double opposite = std::cos(options.OppositeAngle * rap::Pi / 180.0);
  const double aligned = std::cos(options.AlignedAngle * rap::Pi / 180.0);
  for (size_t k = 0; k < curves.size(); ++k)
  {
    const CurveEdge& edge = curves[k];
    const ItemBuffer::ScreenPoint& a = scene.Points[edge.A];
    const ItemBuffer::ScreenPoint& b = scene.Points[edge.B];
    if (!a.Valid || !b.Valid || edge.Left < 0 || edge.Right < 0)
    {
      continue;
    }
    const Eigen::Vector3d m = 0.5 * (a.Position + b.Position);
    const double length = (b.Position - a.Position).head<2>().norm();
    int x, y;
    if (!(length > 0.0) || !Inside(buffer, m.head<2>(), x, y) ||
        m.z() > NearestAround(buffer, x, y) + tolerance)
    {
      continue;
    }
    const Eigen::Vector2d d = (b.Position - a.Position).head<2>() / length;
    const Eigen::Vector2d across(-d.y(), d.x());
    if (!ShowsSide(scene, m, across, edge.Left, options.SideOffset, 4.0 * tolerance) ||
        !ShowsSide(scene, m, across, edge.Right, options.SideOffset, 4.0 * tolerance))
    {
      continue;
    }
    result.VisibleLength += length;
    const Eigen::Vector2d& l = cellMotion[edge.Left];
    const Eigen::Vector2d& r = cellMotion[edge.Right];
    double angle = -2.0;
    if (l.squaredNorm() > 0.0 && r.squaredNorm() > 0.0)
    {
      const double c = std::min(1.0, std::max(-1.0, l.normalized().dot(r.normalized())));
      result.OppositeLength += c < opposite ? length : 0.0;
      result.AlignedLength += c > aligned ? length : 0.0;
      angle = std::acos(c) * 180.0 / rap::Pi;
    }
    if (angles)
    {
      (*angles)[k] = angle;
    }
  }
  return result;
}


bool ProjectionJacobian(const Eigen::Matrix4d& matrix, const Eigen::Vector3d& p,
  const int size[2], Eigen::Matrix<double, 2, 3>& jacobian)
{
  const Eigen::Vector4d h = matrix * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  if (!(h.w() > 0.0))
  {
    return false;
  }
  for (int r = 0; r < 2; ++r)
  {
    const double x = h[r] / h.w();
    jacobian.row(r) =
      0.5 * size[r] * (matrix.block<1, 3>(r, 0) - x * matrix.block<1, 3>(3, 0)) / h.w();
  }
  return true;
}

Eigen::Vector2d ScreenMotion(const Eigen::Matrix<double, 2, 3>& jacobian,
  const Eigen::Vector3d& normal, const Eigen::Vector3d& motion)
{
  const Eigen::Vector3d e1 = normal.unitOrthogonal(), e2 = normal.cross(e1);
  Eigen::Matrix2d tangent; // tangent coordinates to pixels
  tangent.col(0) = jacobian * e1;
  tangent.col(1) = jacobian * e2;
  const double det = tangent.determinant();
  const double scale = tangent.squaredNorm();
  if (!(std::abs(det) > 1e-9 * scale) || !std::isfinite(det))
  {
    return Eigen::Vector2d::Zero(); // edge-on: no bands to see
  }
  // The phase m_t . u with u = tangent^-1 s: its gradient in s.
  const Eigen::Vector2d m(e1.dot(motion), e2.dot(motion));
  const Eigen::Vector2d g = tangent.inverse().transpose() * m;
  const double n = g.norm();
  return n > 0.0 && std::isfinite(n) ? Eigen::Vector2d(g / n) : Eigen::Vector2d::Zero();
}
} // namespace rap
