#include "rapTestShapes.h"
#include "rapMath.h"

#include "rapTestMeshes.h"
#include "rapTestPolyData.h"
#include "vtkRAPFlowerSource.h"

#include "vtkCleanPolyData.h"
#include "vtkFloatArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"

#include <cmath>
#include <functional>
#include <random>

namespace rap
{
namespace test
{

namespace
{
constexpr double kPi = rap::Pi;

// Boxy parts posed as a file might hold them: turned 35 degrees about x and
// -30 about y, so that a view along -z sees three faces, not one.
Eigen::Matrix3d Tilted()
{
  return (Eigen::AngleAxisd(-30.0 * kPi / 180.0, Vec3::UnitY()) *
    Eigen::AngleAxisd(35.0 * kPi / 180.0, Vec3::UnitX()))
    .toRotationMatrix();
}

// A unit sphere with about `vertices` vertices: a cube's six grids projected.
MeshData Sphere(int vertices)
{
  const int n = std::max(4, static_cast<int>(std::lround(std::sqrt(vertices / 6.0))));
  MeshData m = Cube(n);
  for (Vec3& p : m.Points)
  {
    p.normalize();
  }
  return m;
}

// Radial deformation of the unit sphere.
vtkSmartPointer<vtkPolyData> Radial(int vertices, const std::function<Vec3(const Vec3&)>& map)
{
  MeshData m = Sphere(vertices);
  for (Vec3& p : m.Points)
  {
    p = map(p);
  }
  return ToPolyData(m);
}

// The zero set of f on a grid of about `vertices` surface vertices over the
// box [lo, hi]: marching cubes, as a scanned or CAD-exported mesh would come.
vtkSmartPointer<vtkPolyData> Implicit(int vertices, const Vec3& lo, const Vec3& hi, double area,
  const std::function<double(const Vec3&)>& f, bool tilt = false)
{
  // About one vertex per h^2 / 1.8 of area for marching-cubes output.
  const double h = std::sqrt(1.8 * area / std::max(vertices, 100));
  int dims[3];
  for (int k = 0; k < 3; ++k)
  {
    dims[k] = std::max(8, static_cast<int>(std::ceil((hi[k] - lo[k]) / h)) + 3);
  }
  vtkNew<vtkImageData> grid;
  grid->SetDimensions(dims);
  grid->SetOrigin(lo.x() - h, lo.y() - h, lo.z() - h);
  grid->SetSpacing(h, h, h);
  vtkNew<vtkFloatArray> values;
  values->SetName("f");
  values->SetNumberOfTuples(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  vtkIdType id = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const Vec3 x(lo.x() + (i - 1) * h, lo.y() + (j - 1) * h, lo.z() + (k - 1) * h);
        values->SetValue(id++, static_cast<float>(f(x)));
      }
    }
  }
  grid->GetPointData()->SetScalars(values);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(grid);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(contour->GetOutputPort());
  clean->PointMergingOn();
  // Outward normals: f < 0 inside.
  vtkNew<vtkPolyDataNormals> orient;
  orient->SetInputConnection(clean->GetOutputPort());
  orient->ComputePointNormalsOff();
  orient->SplittingOff();
  orient->ConsistencyOn();
  orient->AutoOrientNormalsOn();
  orient->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(orient->GetOutput()->GetPoints());
  out->SetPolys(orient->GetOutput()->GetPolys());
  for (vtkIdType p = 0; tilt && p < out->GetNumberOfPoints(); ++p)
  {
    Vec3 x;
    out->GetPoint(p, x.data());
    x = Tilted() * x;
    out->GetPoints()->SetPoint(p, x.data());
  }
  return out;
}

// Five blobs of different sizes, merged smoothly (metaballs); < 0 inside.
double Metaballs(const Vec3& x)
{
  static const double balls[5][4] = { { 0.0, 0.0, 0.0, 0.75 }, { 0.95, 0.25, 0.1, 0.5 },
    { -0.85, 0.35, -0.1, 0.55 }, { 0.2, -0.75, 0.25, 0.45 }, { -0.3, 0.1, 0.7, 0.4 } };
  double sum = 0.0;
  for (const auto& b : balls)
  {
    const double d2 = (x - Vec3(b[0], b[1], b[2])).squaredNorm();
    sum += std::exp(-d2 / (b[3] * b[3]));
  }
  return 0.5 - sum;
}

// The metaballs as a scanner and its software leave them: marching cubes at
// a quarter of the vertices, moved along the normal by bumps at several
// scales (random plane waves, wavelengths 0.25 to 0.8, amplitude falling
// with the wavenumber) and by measurement noise of a tenth of an edge, then
// one Loop subdivision, as in issue 14's statue (4x the vertices).
vtkSmartPointer<vtkPolyData> ScannedOrganic(int vertices)
{
  vtkSmartPointer<vtkPolyData> coarse = Implicit(
    std::max(vertices / 4, 100), Vec3(-1.7, -1.3, -1.1), Vec3(1.7, 1.3, 1.1), 11.0, Metaballs);
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  struct Wave
  {
    Vec3 K;
    double Phase, Amplitude;
  };
  std::vector<Wave> waves;
  for (int k = 0; k < 40; ++k)
  {
    Vec3 direction(gauss(rng), gauss(rng), gauss(rng));
    const double wavenumber = 2.0 * kPi / (0.25 + 0.55 * uniform(rng));
    waves.push_back({ wavenumber * direction.normalized(), 2.0 * kPi * uniform(rng),
      0.5 / (wavenumber * wavenumber) });
  }
  const vtkIdType np = coarse->GetNumberOfPoints();
  const double edge = std::sqrt(11.0 / std::max(np, vtkIdType(1)) * 1.8);
  for (vtkIdType i = 0; i < np; ++i)
  {
    Vec3 x;
    coarse->GetPoint(i, x.data());
    const double h = 1e-4;
    Vec3 gradient;
    for (int c = 0; c < 3; ++c)
    {
      Vec3 d = Vec3::Zero();
      d[c] = h;
      gradient[c] = (Metaballs(x + d) - Metaballs(x - d)) / (2.0 * h);
    }
    double bump = 0.1 * edge * gauss(rng);
    for (const Wave& w : waves)
    {
      bump += w.Amplitude * std::sin(w.K.dot(x) + w.Phase);
    }
    x += bump * gradient.normalized();
    coarse->GetPoints()->SetPoint(i, x.data());
  }
  vtkNew<vtkLoopSubdivisionFilter> subdivide;
  subdivide->SetInputData(coarse);
  subdivide->SetNumberOfSubdivisions(1);
  subdivide->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(subdivide->GetOutput()->GetPoints());
  out->SetPolys(subdivide->GetOutput()->GetPolys());
  return out;
}

vtkSmartPointer<vtkPolyData> TorusKnotTube(int vertices)
{
  // Centre line of the (2, 3) torus knot; a tube of radius 0.28 with a
  // rotation-minimising frame, its closing twist spread along the knot.
  const int nv = std::max(8, static_cast<int>(std::lround(std::sqrt(vertices / 12.0))));
  const int nu = std::max(24, vertices / nv);
  auto centre = [](double t) {
    const double r = 2.0 + std::cos(3.0 * t);
    return Vec3(r * std::cos(2.0 * t), r * std::sin(2.0 * t), -std::sin(3.0 * t));
  };
  std::vector<Vec3> c(nu), tangent(nu), normal(nu);
  for (int i = 0; i < nu; ++i)
  {
    c[i] = centre(2.0 * kPi * i / nu);
  }
  for (int i = 0; i < nu; ++i)
  {
    tangent[i] = (c[(i + 1) % nu] - c[(i + nu - 1) % nu]).normalized();
  }
  normal[0] = tangent[0].cross(Vec3::UnitZ()).normalized();
  for (int i = 1; i <= nu; ++i)
  {
    const Vec3& t = tangent[i % nu];
    const Vec3 n = normal[i - 1] - normal[i - 1].dot(t) * t;
    if (i < nu)
    {
      normal[i] = n.normalized();
    }
    else
    {
      // The frame carried once round: spread its angle to normal[0].
      const Vec3 b0 = tangent[0].cross(normal[0]);
      const double twist = std::atan2(n.dot(b0), n.dot(normal[0]));
      for (int k = 0; k < nu; ++k)
      {
        const double a = -twist * k / nu;
        const Vec3 b = tangent[k].cross(normal[k]);
        normal[k] = std::cos(a) * normal[k] + std::sin(a) * b;
      }
    }
  }
  MeshData m;
  for (int i = 0; i < nu; ++i)
  {
    const Vec3 b = tangent[i].cross(normal[i]);
    for (int j = 0; j < nv; ++j)
    {
      const double a = 2.0 * kPi * j / nv;
      m.Points.push_back(c[i] + 0.28 * (std::cos(a) * normal[i] + std::sin(a) * b));
    }
  }
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const int a = i * nv + j, b = ((i + 1) % nu) * nv + j;
      const int c1 = ((i + 1) % nu) * nv + (j + 1) % nv, d = i * nv + (j + 1) % nv;
      m.Triangles.push_back({ a, b, c1 });
      m.Triangles.push_back({ a, c1, d });
    }
  }
  return ToPolyData(m);
}
}

const std::vector<Shape>& AllShapes()
{
  static const std::vector<Shape> shapes = { Shape::Flower, Shape::RoundedBox, Shape::BevelledPart,
    Shape::TorusKnot, Shape::Superquadric, Shape::NoisyBlob, Shape::Organic,
    Shape::ScannedOrganic };
  return shapes;
}

const char* ShapeName(Shape shape)
{
  switch (shape)
  {
    case Shape::Flower:
      return "flower";
    case Shape::RoundedBox:
      return "rounded-box";
    case Shape::BevelledPart:
      return "bevelled-part";
    case Shape::TorusKnot:
      return "torus-knot";
    case Shape::Superquadric:
      return "superquadric";
    case Shape::NoisyBlob:
      return "noisy-blob";
    case Shape::Organic:
      return "organic";
    case Shape::ScannedOrganic:
      return "scanned-organic";
  }
  return "?";
}

vtkSmartPointer<vtkPolyData> MakeShape(Shape shape, int vertices)
{
  switch (shape)
  {
    case Shape::Flower:
    {
      vtkNew<vtkRAPFlowerSource> flower;
      if (vertices > 20000)
      {
        const int nt = static_cast<int>(std::sqrt(vertices / 2.0));
        flower->SetThetaResolution(nt);
        flower->SetPhiResolution(2 * nt);
      }
      flower->Update();
      auto out = vtkSmartPointer<vtkPolyData>::New();
      out->ShallowCopy(flower->GetOutput());
      return out;
    }
    case Shape::RoundedBox:
    {
      MeshData m = RoundedBox(std::max(4, static_cast<int>(std::sqrt(vertices / 6.0))), 6.0);
      for (Vec3& p : m.Points)
      {
        p = Tilted() * Vec3(1.3 * p.x(), 0.9 * p.y(), 0.6 * p.z());
      }
      return ToPolyData(m);
    }
    case Shape::BevelledPart:
      return Implicit(vertices, Vec3(-1.3, -0.9, -0.45), Vec3(1.3, 0.9, 0.45), 8.5, [](const Vec3& x) {
        const Vec3 a = x.cwiseAbs();
        // A block with 45-degree chamfers on every edge...
        double f = std::max({ a.x() - 1.2, a.y() - 0.8, a.z() - 0.4 });
        f = std::max({ f, (a.x() + a.y()) / std::sqrt(2.0) - 1.28, (a.y() + a.z()) / std::sqrt(2.0) - 0.75,
          (a.x() + a.z()) / std::sqrt(2.0) - 1.05 });
        // ...a round through-hole along z, and a groove across the top.
        f = std::max(f, 0.32 - std::hypot(x.x() - 0.45, x.y()));
        f = std::max(f, 0.14 - std::hypot(x.x() + 0.55, x.z() - 0.42));
        return f;
      }, true);
    case Shape::TorusKnot:
      return TorusKnotTube(vertices);
    case Shape::Superquadric:
      return Radial(vertices, [](const Vec3& p) {
        const double e = 0.35;
        const Vec3 q(std::copysign(std::pow(std::abs(p.x()), e), p.x()),
          std::copysign(std::pow(std::abs(p.y()), e), p.y()),
          std::copysign(std::pow(std::abs(p.z()), e), p.z()));
        return Vec3(1.4 * q.x(), q.y(), 0.7 * q.z());
      });
    case Shape::NoisyBlob:
    {
      std::mt19937 rng(3);
      std::normal_distribution<double> noise(0.0, 1.0);
      const double sigma = 0.12 / std::sqrt(static_cast<double>(std::max(vertices, 100)));
      return Radial(vertices, [&](const Vec3& p) {
        const double r = 1.0 + 0.22 * std::sin(3.0 * p.x() + 1.0) * std::cos(2.0 * p.y()) +
          0.14 * std::sin(5.0 * p.z() + 2.0 * p.x()) + 0.06 * std::cos(7.0 * p.y() - p.z());
        return Vec3(r * p + sigma * Vec3(noise(rng), noise(rng), noise(rng)));
      });
    }
    case Shape::Organic:
      return Implicit(vertices, Vec3(-1.6, -1.2, -1.0), Vec3(1.6, 1.2, 1.0), 11.0, Metaballs);
    case Shape::ScannedOrganic:
      return ScannedOrganic(vertices);
  }
  return nullptr;
}

} // namespace test
} // namespace rap
