#include "rapViewSelection.h"

#include "rapMath.h"

#include "rapItemBuffer.h"
#include "rapMeshRepair.h"
#include "rapOpposition.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

namespace rap
{
namespace
{
struct AxisEntry
{
  ViewAxis Axis;
  const char* Name;
};
const AxisEntry kAxes[] = { { ViewAxis::Auto, "auto" }, { ViewAxis::MinusZ, "-z" },
  { ViewAxis::PlusZ, "+z" }, { ViewAxis::MinusX, "-x" }, { ViewAxis::PlusX, "+x" },
  { ViewAxis::MinusY, "-y" }, { ViewAxis::PlusY, "+y" } };

// The points' bounding-box centre and the radius of the sphere about it that holds them.
void BoundingSphere(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d& centre, double& radius)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3d& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  centre = points.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0.5 * (lo + hi));
  radius = 0.0;
  for (const Eigen::Vector3d& p : points)
  {
    radius = std::max(radius, (p - centre).norm());
  }
  radius = radius > 0.0 ? radius : 1.0;
}
}

const char* ViewAxisName(ViewAxis axis)
{
  for (const AxisEntry& entry : kAxes)
  {
    if (entry.Axis == axis)
    {
      return entry.Name;
    }
  }
  return "auto";
}

bool ParseViewAxis(const std::string& name, ViewAxis& axis)
{
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const AxisEntry& entry : kAxes)
  {
    if (lower == entry.Name)
    {
      axis = entry.Axis;
      return true;
    }
  }
  return false;
}

ViewDirection AxisView(ViewAxis axis)
{
  ViewDirection view;
  switch (axis)
  {
    case ViewAxis::PlusZ:
      view = TurnedView(180.0, 0.0);
      break;
    case ViewAxis::MinusX:
      view = TurnedView(90.0, 0.0);
      break;
    case ViewAxis::PlusX:
      view = TurnedView(-90.0, 0.0);
      break;
    case ViewAxis::MinusY:
      view.Direction = Eigen::Vector3d(0.0, -1.0, 0.0);
      view.Up = Eigen::Vector3d(0.0, 0.0, 1.0);
      view.Elevation = 90.0;
      break;
    case ViewAxis::PlusY:
      view.Direction = Eigen::Vector3d(0.0, 1.0, 0.0);
      view.Up = Eigen::Vector3d(0.0, 0.0, -1.0);
      view.Elevation = -90.0;
      break;
    default:
      break;
  }
  // Exact axes: no round-off from the turns.
  view.Direction = view.Direction.array().round().matrix();
  view.Up = view.Up.array().round().matrix();
  return view;
}

ViewDirection TurnedView(double azimuth, double elevation)
{
  const double a = azimuth * rap::Pi / 180.0, e = elevation * rap::Pi / 180.0;
  ViewDirection view;
  view.Azimuth = azimuth;
  view.Elevation = elevation;
  // The camera's position seen from the focal point.
  const Eigen::Vector3d position(std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a));
  view.Direction = -position;
  const Eigen::Vector3d y(0.0, 1.0, 0.0);
  view.Up = (y - y.dot(view.Direction) * view.Direction).normalized();
  return view;
}

std::vector<ViewDirection> AutomaticViewCandidates()
{
  std::vector<ViewDirection> candidates;
  for (double elevation : { 0.0, 20.0, 40.0, 60.0 })
  {
    for (int k = 0; k < 12; ++k)
    {
      candidates.push_back(TurnedView(30.0 * k, elevation));
    }
  }
  return candidates;
}

Eigen::Matrix4d ViewMatrix(const Eigen::Vector3d& position, const ViewDirection& view,
  double viewAngle, double aspect, const Eigen::Vector3d& centre, double radius)
{
  const Eigen::Vector3d d = view.Direction.normalized();
  const Eigen::Vector3d right = d.cross(view.Up).normalized();
  const Eigen::Vector3d up = right.cross(d);
  Eigen::Matrix4d look = Eigen::Matrix4d::Identity();
  look.block<1, 3>(0, 0) = right.transpose();
  look.block<1, 3>(1, 0) = up.transpose();
  look.block<1, 3>(2, 0) = -d.transpose();
  look(0, 3) = -right.dot(position);
  look(1, 3) = -up.dot(position);
  look(2, 3) = d.dot(position);
  const double depth = d.dot(centre - position);
  const double farPlane = depth + 1.01 * radius;
  const double nearPlane = std::max(depth - 1.01 * radius, 1e-3 * farPlane);
  const double f = 1.0 / std::tan(0.5 * viewAngle * rap::Pi / 180.0);
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = f / aspect;
  projection(1, 1) = f;
  projection(2, 2) = (farPlane + nearPlane) / (nearPlane - farPlane);
  projection(2, 3) = 2.0 * farPlane * nearPlane / (nearPlane - farPlane);
  projection(3, 2) = -1.0;
  return projection * look;
}

namespace {
// Whether curve segment k can show opposite flows from this view (see the
// file comment): the field runs along the curve, so each side moves along
// it, one side each way, seen across its own bands.
bool Reads(const ViewScene& scene,
  std::ptrdiff_t k,
  const Eigen::Matrix4d& matrix,
  int n,
  const ViewOptions& options)
{
  if (scene.CurveSides.size() != scene.Curves.size())
  {
    return true;
  }
  const std::array<Eigen::Vector3d, 2>& sides = scene.CurveSides[k];
  const std::array<Eigen::Vector3d, 2>& segment = scene.Curves[k];
  const Eigen::Vector3d t = segment[1] - segment[0];
  if (sides[0].squaredNorm() == 0.0 || sides[1].squaredNorm() == 0.0 || !(t.norm() > 0.0) ||
      sides[0].dot(sides[1]) > std::cos(options.CreaseAngle * rap::Pi / 180.0))
  {
    return true;
  }
  const int size[2] = { n, n };
  Eigen::Matrix<double, 2, 3> jacobian;
  if (!ProjectionJacobian(matrix, 0.5 * (segment[0] + segment[1]), size, jacobian))
  {
    return true;
  }
  const Eigen::Vector3d along = t.normalized();
  const Eigen::Vector2d left = ScreenMotion(jacobian, sides[0], along);
  const Eigen::Vector2d right = ScreenMotion(jacobian, sides[1], -along);
  if (left.squaredNorm() == 0.0 || right.squaredNorm() == 0.0)
  {
    return false; // a side seen edge-on shows no motion
  }
  return left.dot(right) < std::cos(options.OppositeAngle * rap::Pi / 180.0);
}
// Whether a pixel next to segment middle m shows the surface at its depth
// (curves run on the surface, and along silhouettes).
bool MiddleVisible(const ItemBuffer& buffer, const ItemBuffer::ScreenPoint& m, double tolerance)
{
  const int x = static_cast<int>(std::floor(m.Position.x()));
  const int y = static_cast<int>(std::floor(m.Position.y()));
  for (int dy = -1; dy <= 1; ++dy)
  {
    for (int dx = -1; dx <= 1; ++dx)
    {
      const int px = x + dx, py = y + dy;
      if (px >= 0 && py >= 0 && px < buffer.Width() && py < buffer.Height() &&
        buffer.Item(px, py) >= 0 && m.Position.z() <= buffer.Depth(px, py) + tolerance)
      {
        return true;
      }
    }
  }
  return false;
}

// Whether the surface shows at about m's depth (within depthTolerance)
// offset pixels from the middle m of segment ab, straight across it on
// screen, on both sides.
bool BothSidesShow(const ItemBuffer& buffer, const ItemBuffer::ScreenPoint& a,
  const ItemBuffer::ScreenPoint& b, const ItemBuffer::ScreenPoint& m, double offset,
  double depthTolerance)
{
  const Eigen::Vector2d across = (b.Position - a.Position).head<2>();
  if (!(across.norm() > 1e-9))
  {
    return false;
  }
  const Eigen::Vector2d normal = Eigen::Vector2d(-across.y(), across.x()).normalized();
  for (int side = -1; side <= 1; side += 2)
  {
    const Eigen::Vector2d q = m.Position.head<2>() + side * offset * normal;
    const int px = static_cast<int>(std::floor(q.x()));
    const int py = static_cast<int>(std::floor(q.y()));
    if (!(px >= 0 && py >= 0 && px < buffer.Width() && py < buffer.Height() &&
          buffer.Item(px, py) >= 0 &&
          std::abs(buffer.Depth(px, py) - m.Position.z()) <= depthTolerance))
    {
      return false;
    }
  }
  return true;
}
}

ViewScore ScoreView(const ViewScene& scene, const ViewDirection& view, const ViewOptions& options,
  const ParallelFor& parallelFor)
{
  ViewScore score;
  score.View = view;
  Eigen::Vector3d centre;
  double radius;
  BoundingSphere(scene.Points, centre, radius);
  // The bounding sphere fitted to a square buffer: the area's scale is the
  // same for every direction.
  const double half = 0.5 * options.ViewAngle * rap::Pi / 180.0;
  const double distance = radius / std::sin(half);
  const Eigen::Vector3d position = centre - distance * view.Direction.normalized();
  const int n = std::max(8, options.Resolution);
  const Eigen::Matrix4d matrix = ViewMatrix(position, view, options.ViewAngle, 1.0, centre, radius);
  const std::vector<ItemBuffer::ScreenPoint> screen = ItemBuffer::Project(scene.Points, matrix, n, n);
  ItemBuffer buffer;
  buffer.Rasterize(n, n, screen, scene.Triangles, parallelFor);
  const double pixelsPerUnit = n / (2.0 * distance * std::tan(half));
  const double area = static_cast<double>(buffer.CoveredPixels()) / (pixelsPerUnit * pixelsPerUnit);
  score.Area = area / (rap::Pi * radius * radius);

  double total = 0.0, seen = 0.0, shown = 0.0, measured = 0.0;
  const double tolerance = options.DepthTolerance * DepthRange(buffer);
  for (const auto& segment : scene.Curves)
  {
    const double length = (segment[1] - segment[0]).norm();
    total += length;
    const ItemBuffer::ScreenPoint a = ItemBuffer::ProjectPoint(segment[0], matrix, n, n);
    const ItemBuffer::ScreenPoint b = ItemBuffer::ProjectPoint(segment[1], matrix, n, n);
    const ItemBuffer::ScreenPoint m =
      ItemBuffer::ProjectPoint(0.5 * (segment[0] + segment[1]), matrix, n, n);
    if (!a.Valid || !b.Valid || !m.Valid)
    {
      continue;
    }
    if (!MiddleVisible(buffer, m, tolerance))
    {
      continue;
    }
    const double projected = (b.Position - a.Position).head<2>().norm() / pixelsPerUnit;
    const bool reads = Reads(scene, &segment - scene.Curves.data(), matrix, n, options);
    if (reads)
    {
      seen += projected;
    }
    // The measure counts a segment only where the picture shows both of its
    // sides next to it at about its depth: not along a silhouette, where the
    // far side is the background or a surface behind (a crease whose second
    // face turns away), which the prediction counted as unread.
    if (BothSidesShow(buffer, a, b, m, options.SideOffset, options.SideDepthTolerance * tolerance))
    {
      shown += projected;
      measured += reads ? projected : 0.0;
    }
  }
  score.Curves = total > 0.0 ? seen / total : 0.0;
  score.Opposite = shown > 0.0 ? measured / shown : 0.0;
  // A mild preference for level views: an upright model is seen from about
  // its own height; a flat one still wins from above, where its face shows.
  const double level = std::sqrt(std::max(0.0, 1.0 - std::pow(view.Direction.normalized().y(), 2)));
  score.Score = (score.Area + options.CurveWeight * score.Curves) * std::sqrt(level);
  return score;
}

// Long by design: the weld of points at one place, the triangles around each
// place and the pairing of each segment's two side faces share the same
// compressed rows.
std::vector<std::array<Eigen::Vector3d, 2>> CurveSideNormals(const ViewScene& scene,
  const std::vector<std::array<int, 4>>& near)
{
  const int nv = static_cast<int>(scene.Points.size());
  const int nf = static_cast<int>(scene.Triangles.size());
  // Points at one place (within RepairTriangles' weld tolerance) are one
  // place, their smallest id: a crease whose faces have their own points
  // then has both faces around its vertices.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3d& p : scene.Points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diagonal = nv > 0 ? (hi - lo).norm() : 0.0;
  std::vector<int> same(nv);
  for (int v = 0; v < nv; ++v)
  {
    same[v] = v;
  }
  if (diagonal > 0.0)
  {
    same = WeldMap(scene.Points, same, DefaultWeldTolerance * diagonal);
  }
  // Triangles around each place (compressed rows) and their normals.
  std::vector<int> start(static_cast<size_t>(nv) + 1, 0), faces(3 * static_cast<size_t>(nf));
  std::vector<Eigen::Vector3d> normals(nf);
  for (int f = 0; f < nf; ++f)
  {
    const std::array<int, 3>& t = scene.Triangles[f];
    normals[f] = (scene.Points[t[1]] - scene.Points[t[0]])
                   .cross(scene.Points[t[2]] - scene.Points[t[0]])
                   .normalized();
    for (int v : t)
    {
      ++start[same[v] + 1];
    }
  }
  for (int v = 0; v < nv; ++v)
  {
    start[v + 1] += start[v];
  }
  std::vector<int> next(start.begin(), start.end() - 1);
  for (int f = 0; f < nf; ++f)
  {
    for (int v : scene.Triangles[f])
    {
      faces[next[same[v]]++] = f;
    }
  }
  std::vector<std::array<Eigen::Vector3d, 2>> sides;
  sides.reserve(near.size());
  std::vector<int> around;
  for (const std::array<int, 4>& vertices : near)
  {
    around.clear();
    for (int v : vertices)
    {
      for (int i = v >= 0 && v < nv ? start[same[v]] : 0;
           v >= 0 && v < nv && i < start[same[v] + 1];
           ++i)
      {
        around.push_back(faces[i]);
      }
    }
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    std::array<Eigen::Vector3d, 2> pair = { Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero() };
    double lowest = 2.0;
    for (size_t i = 0; i < around.size(); ++i)
    {
      for (size_t j = i + 1; j < around.size(); ++j)
      {
        const double c = normals[around[i]].dot(normals[around[j]]);
        if (c < lowest)
        {
          lowest = c;
          pair = { normals[around[i]], normals[around[j]] };
        }
      }
    }
    const bool finite = pair[0].allFinite() && pair[1].allFinite();
    sides.push_back(
      finite ? pair
             : std::array<Eigen::Vector3d, 2>{ Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero() });
  }
  return sides;
}

ViewScore ChooseView(const ViewScene& scene, const std::vector<ViewDirection>& candidates,
  const ViewOptions& options, const ParallelFor& parallelFor, std::vector<ViewScore>* scores)
{
  // Candidates in parallel (each buffer is small: bands of rows would leave
  // cores idle); the choice runs in order, so it does not depend on the split.
  std::vector<ViewScore> all(candidates.size());
  parallelFor(static_cast<int>(candidates.size()), [&](int begin, int end) {
    for (int k = begin; k < end; ++k)
    {
      all[k] = ScoreView(scene, candidates[k], options, SequentialFor);
    }
  });
  ViewScore best;
  for (size_t k = 0; k < all.size(); ++k)
  {
    if (k == 0 || all[k].Score > best.Score + 1e-3)
    {
      best = all[k];
    }
  }
  if (scores)
  {
    *scores = all;
  }
  return best;
}

ViewFrame FrameSilhouette(const std::vector<Eigen::Vector3d>& points, const ViewDirection& view,
  double viewAngle, double aspect, double fill)
{
  Eigen::Vector3d centre;
  double radius;
  BoundingSphere(points, centre, radius);
  const Eigen::Vector3d d = view.Direction.normalized();
  const Eigen::Vector3d right = d.cross(view.Up).normalized();
  const Eigen::Vector3d up = right.cross(d);
  const double t = std::tan(0.5 * viewAngle * rap::Pi / 180.0);
  fill = std::min(std::max(fill, 1e-3), 1.0);
  // The eye: centre + across * right + upward * up - distance * d.
  double across = 0.0, upward = 0.0;
  double distance = radius / (fill * std::min(t, aspect * t)) + radius;
  ViewFrame frame;
  for (int step = 0; step < 60; ++step)
  {
    const Eigen::Vector3d eye = centre + across * right + upward * up - distance * d;
    // Extremes of the projection (NDC) and the depths of the points that make them.
    double lo[2] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max() };
    double hi[2] = { -lo[0], -lo[1] };
    double depthLo[2] = { distance, distance }, depthHi[2] = { distance, distance };
    double nearest = std::numeric_limits<double>::max();
    for (const Eigen::Vector3d& p : points)
    {
      const Eigen::Vector3d q = p - eye;
      const double z = d.dot(q);
      nearest = std::min(nearest, z);
      const double ndc[2] = { right.dot(q) / (z * aspect * t), up.dot(q) / (z * t) };
      for (int k = 0; k < 2; ++k)
      {
        if (ndc[k] < lo[k])
        {
          lo[k] = ndc[k];
          depthLo[k] = z;
        }
        if (ndc[k] > hi[k])
        {
          hi[k] = ndc[k];
          depthHi[k] = z;
        }
      }
    }
    const double mid[2] = { 0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]) };
    const double extent[2] = { 0.5 * (hi[0] - lo[0]), 0.5 * (hi[1] - lo[1]) };
    const int limiting = extent[0] >= extent[1] ? 0 : 1;
    frame.Position = eye;
    frame.Distance = distance;
    frame.FocalPoint = eye + distance * d;
    frame.Fill = extent[limiting];
    if (std::abs(mid[0]) < 1e-6 && std::abs(mid[1]) < 1e-6 &&
      std::abs(extent[limiting] - fill) < 1e-6 * fill)
    {
      break;
    }
    // Sideways: move the eye so that the extremes' middle comes to the
    // centre at their depth; then along d so that the limiting extent
    // scales to fill (projections scale as 1 / depth).
    const double depthX = 0.5 * (depthLo[0] + depthHi[0]);
    const double depthY = 0.5 * (depthLo[1] + depthHi[1]);
    across += mid[0] * depthX * aspect * t;
    upward += mid[1] * depthY * t;
    const double depth = limiting == 0 ? depthX : depthY;
    double change = depth * (extent[limiting] / fill - 1.0);
    // Keep every point in front of the eye.
    change = std::max(change, -(nearest - 1e-3 * radius));
    distance += change;
  }
  return frame;
}

} // namespace rap
