#include "rapTilingChecks.h"
#include "rapMath.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace rap
{
namespace test
{

namespace
{
constexpr double kPi = rap::Pi;

double DistanceToInteger(double x)
{
  return std::abs(x - std::round(x));
}
}

Vec3 FaceGradient(const SurfaceMesh& mesh, int f, const double values[3])
{
  const Triangle& t = mesh.Face(f);
  Eigen::Matrix<double, 3, 2> g;
  g.col(0) = mesh.Point(t[1]) - mesh.Point(t[0]);
  g.col(1) = mesh.Point(t[2]) - mesh.Point(t[0]);
  const Eigen::Vector2d d(values[1] - values[0], values[2] - values[0]);
  return g * (g.transpose() * g).ldlt().solve(d);
}

TilingQuality MeasureTiling(const SurfaceMesh& mesh, const OrientedTiling& tiling, double spacing,
  const std::function<Vec3(const Vec3&)>& wanted)
{
  TilingQuality q;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    if (tiling.IsSingular(f))
    {
      ++q.SingularFaces;
      continue;
    }
    const auto& uv = tiling.FaceCoordinates(f);
    const double u[3] = { uv[0].x(), uv[1].x(), uv[2].x() };
    const double v[3] = { uv[0].y(), uv[1].y(), uv[2].y() };
    const Vec3 gu = FaceGradient(mesh, f, u);
    const Vec3 gv = FaceGradient(mesh, f, v);
    const Triangle& t = mesh.Face(f);
    const Vec3 centre = (mesh.Point(t[0]) + mesh.Point(t[1]) + mesh.Point(t[2])) / 3.0;
    Vec3 d = wanted ? wanted(centre) : tiling.FaceDirection(mesh, f);
    const Vec3& n = mesh.FaceNormal(f);
    d = (d - d.dot(n) * n).normalized();
    q.AngleErrors.push_back(std::atan2(gu.cross(d).norm(), gu.dot(d)) * 180.0 / kPi);
    q.SizeRatios.push_back(1.0 / (gu.norm() * spacing));
    q.SizeRatios.push_back(1.0 / (gv.norm() * spacing));
  }
  // Continuity: an interior edge between two non-singular faces that follow
  // the same direction at its ends must carry the same (u, v) modulo 1. A
  // face that continues its neighbour's stripes over a winding of the
  // stripes (rap::OrientedTiling::PatternFace) carries the seam that the
  // winding needs on its other edges: those edges are not checked.
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    q.FilledFaces += tiling.PatternFace(f) != f ? 1 : 0;
  }
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    const int t = mesh.Twin(h);
    if (t < 0)
    {
      continue;
    }
    const int f = SurfaceMesh::FaceOf(h), g = SurfaceMesh::FaceOf(t);
    if (tiling.IsSingular(f) || tiling.IsSingular(g) || tiling.PatternFace(f) != f ||
      tiling.PatternFace(g) != g ||
      tiling.FaceDirection(mesh, f).dot(tiling.FaceDirection(mesh, g)) < 0.5)
    {
      continue;
    }
    ++q.CheckedEdges;
    bool jump = false;
    for (int end = 0; end < 2; ++end)
    {
      const int vtx = end == 0 ? mesh.From(h) : mesh.To(h);
      Eigen::Vector2d cf, cg;
      for (int k = 0; k < 3; ++k)
      {
        if (mesh.Face(f)[k] == vtx)
        {
          cf = tiling.FaceCoordinates(f)[k];
        }
        if (mesh.Face(g)[k] == vtx)
        {
          cg = tiling.FaceCoordinates(g)[k];
        }
      }
      const Eigen::Vector2d diff = cf - cg;
      jump = jump || DistanceToInteger(diff.x()) > 1e-3 || DistanceToInteger(diff.y()) > 1e-3;
    }
    q.DiscontinuousEdges += jump ? 1 : 0;
  }
  return q;
}

double Quantile(std::vector<double> values, double q)
{
  if (values.empty())
  {
    return NAN;
  }
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(q * (values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

} // namespace test
} // namespace rap
