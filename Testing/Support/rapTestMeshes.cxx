#include "rapTestMeshes.h"
#include "rapMath.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

namespace rap
{
namespace test
{

namespace
{
constexpr double kPi = rap::Pi;
}

SurfaceMesh MeshData::Build() const
{
  SurfaceMesh mesh;
  std::string error;
  const bool ok = mesh.Build(this->Points, this->Triangles, error);
  EXPECT_TRUE(ok) << error;
  return mesh;
}

MeshData PlaneGrid(int n, double size)
{
  MeshData m;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      m.Points.emplace_back(size * i / n, size * j / n, 0.0);
    }
  }
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      // Alternate the diagonal so the grid has no preferred direction.
      if ((i + j) % 2 == 0)
      {
        m.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
        m.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
      }
      else
      {
        m.Triangles.push_back({ id(i, j), id(i + 1, j), id(i, j + 1) });
        m.Triangles.push_back({ id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
      }
    }
  }
  return m;
}

MeshData Icosphere(int level, double radius)
{
  MeshData m;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const double base[12][3] = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 },
    { 0, -1, t }, { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 },
    { -t, 0, -1 }, { -t, 0, 1 } };
  for (const auto& p : base)
  {
    m.Points.push_back(Vec3(p[0], p[1], p[2]).normalized());
  }
  m.Triangles = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 },
    { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 },
    { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 },
    { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  for (int l = 0; l < level; ++l)
  {
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = middle.find(key);
      if (it != middle.end())
      {
        return it->second;
      }
      m.Points.push_back((m.Points[a] + m.Points[b]).normalized());
      const int id = static_cast<int>(m.Points.size()) - 1;
      middle[key] = id;
      return id;
    };
    std::vector<Triangle> next;
    for (const Triangle& f : m.Triangles)
    {
      const int a = mid(f[0], f[1]), b = mid(f[1], f[2]), c = mid(f[2], f[0]);
      next.push_back({ f[0], a, c });
      next.push_back({ f[1], b, a });
      next.push_back({ f[2], c, b });
      next.push_back({ a, b, c });
    }
    m.Triangles.swap(next);
  }
  for (Vec3& p : m.Points)
  {
    p *= radius;
  }
  return m;
}

MeshData Torus(int nu, int nv, double R, double r)
{
  MeshData m;
  for (int i = 0; i < nu; ++i)
  {
    const double u = 2.0 * kPi * i / nu;
    for (int j = 0; j < nv; ++j)
    {
      const double v = 2.0 * kPi * j / nv;
      m.Points.emplace_back(
        (R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  }
  auto id = [nu, nv](int i, int j) { return ((i + nu) % nu) * nv + ((j + nv) % nv); };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      m.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      m.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return m;
}

MeshData Disk(int rings)
{
  MeshData m;
  m.Points.emplace_back(0.0, 0.0, 0.0);
  std::vector<int> start = { 0 };
  std::vector<int> count = { 1 };
  for (int k = 1; k <= rings; ++k)
  {
    start.push_back(static_cast<int>(m.Points.size()));
    count.push_back(6 * k);
    for (int i = 0; i < 6 * k; ++i)
    {
      const double a = 2.0 * kPi * i / (6 * k);
      const double rad = static_cast<double>(k) / rings;
      m.Points.emplace_back(rad * std::cos(a), rad * std::sin(a), 0.0);
    }
  }
  // Stitch ring k-1 to ring k by walking both rings in angle order.
  for (int i = 0; i < 6; ++i)
  {
    m.Triangles.push_back({ 0, start[1] + i, start[1] + (i + 1) % 6 });
  }
  for (int k = 2; k <= rings; ++k)
  {
    const int n0 = count[k - 1], n1 = count[k];
    int i0 = 0, i1 = 0;
    while (i0 < n0 || i1 < n1)
    {
      const double a0 = static_cast<double>(i0 + 1) / n0;
      const double a1 = static_cast<double>(i1 + 1) / n1;
      const int inner = start[k - 1] + i0 % n0;
      const int outer = start[k] + i1 % n1;
      if (i1 < n1 && (i0 >= n0 || a1 <= a0))
      {
        m.Triangles.push_back({ inner, outer, start[k] + (i1 + 1) % n1 });
        ++i1;
      }
      else
      {
        m.Triangles.push_back({ inner, outer, start[k - 1] + (i0 + 1) % n0 });
        ++i0;
      }
    }
  }
  return m;
}

MeshData Cylinder(int nu, int nv, double R, double h)
{
  MeshData m;
  for (int j = 0; j <= nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const double u = 2.0 * kPi * i / nu;
      m.Points.emplace_back(R * std::cos(u), R * std::sin(u), h * j / nv - 0.5 * h);
    }
  }
  auto id = [nu](int i, int j) { return j * nu + (i + nu) % nu; };
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      m.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      m.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return m;
}

MeshData Ellipsoid(int level, double a, double b, double c)
{
  MeshData m = Icosphere(level, 1.0);
  for (Vec3& p : m.Points)
  {
    p = Vec3(a * p.x(), b * p.y(), c * p.z());
  }
  return m;
}

MeshData EllipticCylinder(int nu, int nv, double a, double b, double h)
{
  MeshData m = Cylinder(nu, nv, 1.0, h);
  for (Vec3& p : m.Points)
  {
    p = Vec3(a * p.x(), b * p.y(), p.z());
  }
  return m;
}

MeshData Cube(int n)
{
  MeshData m;
  // Lattice points (i, j, k) in [0, n]^3 on the surface, shared between faces.
  std::map<std::array<int, 3>, int> ids;
  auto id = [&](std::array<int, 3> ijk) {
    auto it = ids.find(ijk);
    if (it != ids.end())
    {
      return it->second;
    }
    m.Points.emplace_back(2.0 * ijk[0] / n - 1.0, 2.0 * ijk[1] / n - 1.0, 2.0 * ijk[2] / n - 1.0);
    const int newId = static_cast<int>(m.Points.size()) - 1;
    ids[ijk] = newId;
    return newId;
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    // (b, c) follow axis cyclically, so b x c = +axis: counter-clockwise in
    // (b, c) faces outwards on the + side and is reversed on the - side.
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    for (int side : { 0, n })
    {
      auto at = [&](int i, int j) {
        std::array<int, 3> ijk;
        ijk[axis] = side;
        ijk[b] = i;
        ijk[c] = j;
        return id(ijk);
      };
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; j < n; ++j)
        {
          const int q[4] = { at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1) };
          Triangle t1, t2;
          if ((i + j) % 2 == 0)
          {
            t1 = { q[0], q[1], q[2] };
            t2 = { q[0], q[2], q[3] };
          }
          else
          {
            t1 = { q[0], q[1], q[3] };
            t2 = { q[1], q[2], q[3] };
          }
          if (side == 0)
          {
            std::swap(t1[1], t1[2]);
            std::swap(t2[1], t2[2]);
          }
          m.Triangles.push_back(t1);
          m.Triangles.push_back(t2);
        }
      }
    }
  }
  return m;
}

MeshData CreasedBox(int n)
{
  MeshData box = Cube(n);
  for (Vec3& p : box.Points)
  {
    p = Vec3(0.8 * p.x(), 0.5 * p.y(), 0.6 * p.z());
  }
  Transform(box,
    (Eigen::AngleAxisd(-30.0 * kPi / 180.0, Vec3::UnitY()) *
      Eigen::AngleAxisd(35.0 * kPi / 180.0, Vec3::UnitX()))
      .toRotationMatrix(),
    Vec3::Zero());
  return box;
}

MeshData RoundedBox(int n, double exponent)
{
  MeshData m = Cube(n);
  for (Vec3& p : m.Points)
  {
    // Scale (x, y) radially so that the square of max-norm r lands on the
    // superellipse of "radius" r: the sides map onto the rounded wall, the
    // caps onto flat superelliptic disks.
    const double inf = std::max(std::abs(p.x()), std::abs(p.y()));
    if (inf > 0.0)
    {
      const double pn =
        std::pow(std::pow(std::abs(p.x()), exponent) + std::pow(std::abs(p.y()), exponent),
          1.0 / exponent);
      p.x() *= inf / pn;
      p.y() *= inf / pn;
    }
  }
  return m;
}

MeshData BumpyGrid(int n, double amplitude)
{
  MeshData m = PlaneGrid(n, 1.0);
  for (Vec3& p : m.Points)
  {
    p.z() = amplitude * std::sin(2.0 * kPi * p.x()) * std::sin(2.0 * kPi * p.y());
  }
  return m;
}

MeshData Slivers(const MeshData& mesh, double offset, int every, double lift)
{
  MeshData m;
  m.Points = mesh.Points;
  for (size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    const Triangle& f = mesh.Triangles[t];
    if (t % every != 0)
    {
      m.Triangles.push_back(f);
      continue;
    }
    const Vec3& a = mesh.Points[f[0]];
    const Vec3& b = mesh.Points[f[1]];
    const Vec3& c = mesh.Points[f[2]];
    const Vec3 middle = 0.5 * (a + b);
    m.Points.push_back(middle + offset * (c - middle));
    const int p = static_cast<int>(m.Points.size()) - 1;
    m.Triangles.push_back({ f[0], f[1], p });
    m.Triangles.push_back({ f[2], f[0], p });
    if (!(lift > 0.0))
    {
      m.Triangles.push_back({ f[1], f[2], p });
      continue;
    }
    const Vec3 normal = (b - a).cross(c - a).normalized();
    m.Points.push_back((m.Points[p] + b + c) / 3.0 + lift * (b - a).norm() * normal);
    const int q = p + 1;
    m.Triangles.push_back({ p, f[1], q });
    m.Triangles.push_back({ f[1], f[2], q });
    m.Triangles.push_back({ f[2], p, q });
  }
  return m;
}

MeshData SphereWithFin(int level)
{
  MeshData m = Icosphere(level);
  const Triangle f = m.Triangles[0];
  const Vec3 a = m.Points[f[0]], b = m.Points[f[1]];
  const double side = (b - a).norm();
  const Vec3 up = (0.5 * (a + b)).normalized();
  const int c = static_cast<int>(m.Points.size());
  m.Points.push_back(a + side * up);
  m.Points.push_back(b + side * up);
  m.Triangles.push_back({ f[0], f[1], c + 1 });
  m.Triangles.push_back({ f[0], c + 1, c });
  return m;
}

MeshData ConesTouchingAtTheTip(int sides)
{
  MeshData m;
  m.Points.emplace_back(0.0, 0.0, 0.0);
  for (double z : { 1.0, -1.0 })
  {
    const int ring = static_cast<int>(m.Points.size());
    for (int i = 0; i < sides; ++i)
    {
      const double u = 2.0 * kPi * i / sides;
      m.Points.emplace_back(0.5 * std::cos(u), 0.5 * std::sin(u), z);
    }
    const int centre = static_cast<int>(m.Points.size());
    m.Points.emplace_back(0.0, 0.0, z);
    for (int i = 0; i < sides; ++i)
    {
      const int p = ring + i, q = ring + (i + 1) % sides;
      // Outward normals on both cones: the upper one is counter-clockwise
      // seen from outside with (tip, q, p), the lower one mirrored.
      m.Triangles.push_back(z > 0 ? Triangle{ 0, q, p } : Triangle{ 0, p, q });
      m.Triangles.push_back(z > 0 ? Triangle{ centre, p, q } : Triangle{ centre, q, p });
    }
  }
  return m;
}

MeshData MoebiusBand(int nu)
{
  MeshData m;
  for (int i = 0; i < nu; ++i)
  {
    const double u = 2.0 * kPi * i / nu;
    for (double w : { -0.2, 0.2 })
    {
      // The width direction turns half a turn on the way round.
      const Vec3 radial(std::cos(u), std::sin(u), 0.0);
      const Vec3 across = std::cos(0.5 * u) * radial + std::sin(0.5 * u) * Vec3::UnitZ();
      m.Points.push_back(radial + w * across);
    }
  }
  for (int i = 0; i < nu; ++i)
  {
    const int a = 2 * i, b = 2 * i + 1;
    // The last square joins the first with its sides swapped.
    const int c = i + 1 < nu ? 2 * (i + 1) : 1, d = i + 1 < nu ? 2 * (i + 1) + 1 : 0;
    m.Triangles.push_back({ a, c, d });
    m.Triangles.push_back({ a, d, b });
  }
  return m;
}

void AddNoise(MeshData& mesh, double sigma, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, sigma);
  for (Vec3& p : mesh.Points)
  {
    p += Vec3(gauss(rng), gauss(rng), gauss(rng));
  }
}

void FlipOrientation(MeshData& mesh)
{
  for (Triangle& t : mesh.Triangles)
  {
    std::swap(t[1], t[2]);
  }
}

int NearestVertex(const SurfaceMesh& mesh, const Vec3& p)
{
  int best = 0;
  for (int v = 1; v < mesh.NumberOfVertices(); ++v)
  {
    if ((mesh.Point(v) - p).squaredNorm() < (mesh.Point(best) - p).squaredNorm())
    {
      best = v;
    }
  }
  return best;
}

void Transform(MeshData& mesh, const Eigen::Matrix3d& rotation, const Vec3& translation)
{
  for (Vec3& p : mesh.Points)
  {
    p = rotation * p + translation;
  }
}

} // namespace test
} // namespace rap
