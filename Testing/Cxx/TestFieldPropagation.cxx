// rap::FieldPropagation, rap::FieldConnection and rap::MultilevelSolver:
// exact fields on flat domains, Poincare-Hopf, invariances, data fields,
// fallbacks, and the multilevel solver against the direct one.
#include "rapMath.h"
#include "rapFieldConnection.h"
#include "rapFieldPropagation.h"
#include "rapHugePages.h"
#include "rapMultilevelSolver.h"
#include "rapTestMeshes.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

using namespace rap;
using namespace rap::test;

namespace
{
constexpr double kPi = rap::Pi;
constexpr double kDegree = kPi / 180.0;
using Complex = std::complex<double>;
using Solver = FieldPropagation::Solver;

// Rasterise a parametric curve: samples every `step` in t, each at its
// nearest vertex with the curve's tangent (what vtkTensorFieldPropagate does
// with snapped polylines).
template <typename Curve>
void AddCurve(FieldPropagation& propagation, const SurfaceMesh& mesh, Curve curve, double t0,
  double t1, int samples)
{
  for (int k = 0; k <= samples; ++k)
  {
    const double t = t0 + (t1 - t0) * k / samples;
    const double dt = 1e-6 * (t1 - t0);
    const Vec3 tangent = curve(t + dt) - curve(t - dt);
    propagation.AddCurveSample(NearestVertex(mesh, curve(t)), tangent);
  }
}

// Angle between two tangent directions as N-direction fields: modulo 2 pi / N.
double FieldAngle(const Vec3& a, const Vec3& b, int symmetry)
{
  const double period = 2.0 * kPi / symmetry;
  const double angle = std::fmod(std::atan2(a.cross(b).norm(), a.dot(b)), period);
  return std::min(angle, period - angle);
}

int IndexSum(const FieldPropagation& propagation, const SurfaceMesh& mesh)
{
  int sum = 0;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    sum += propagation.FaceIndex(f);
  }
  return sum;
}

Eigen::Matrix3d RandomRotation(unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized().toRotationMatrix();
}
}

TEST(FieldPropagation, StraightLineOnAPlaneGivesAUniformField)
{
  const SurfaceMesh mesh = PlaneGrid(20).Build();
  const Vec3 d(std::cos(30 * kDegree), std::sin(30 * kDegree), 0.0);
  for (Solver method : { Solver::Direct, Solver::Multilevel })
  {
    for (int n : { 1, 2, 4 })
    {
      FieldPropagation propagation(mesh);
      propagation.GetOptions().Symmetry = n;
      propagation.GetOptions().Method = method;
      propagation.GetOptions().Tolerance = 1e-12;
      // -> Vec3: an Eigen sum expression would refer to the dead temporary.
      AddCurve(
        propagation, mesh, [&](double t) -> Vec3 { return Vec3(0.5, 0.5, 0.0) + t * d; }, -0.55,
        0.55, 200);
      std::string error;
      ASSERT_TRUE(propagation.Solve(error)) << error;
      EXPECT_GT(propagation.GetStatistics().ConstrainedVertices, 12);
      double worst = 0.0;
      for (int v = 0; v < mesh.NumberOfVertices(); ++v)
      {
        worst = std::max(worst, FieldAngle(propagation.Direction(v), d, n));
        EXPECT_NEAR(propagation.Magnitude(v), 1.0, 1e-9);
      }
      // Corners and edges included: the frames keep the true boundary angles.
      EXPECT_LT(worst, 0.1 * kDegree) << "N = " << n;
      EXPECT_EQ(IndexSum(propagation, mesh), 0);
    }
  }
}

TEST(FieldPropagation, SphereWithTheEquatorAsConstraint)
{
  const SurfaceMesh mesh = Icosphere(3).Build();
  for (int n : { 1, 2, 4 })
  {
    FieldPropagation propagation(mesh);
    propagation.GetOptions().Symmetry = n;
    AddCurve(
      propagation, mesh, [](double t) { return Vec3(std::cos(t), std::sin(t), 0.0); }, 0.0,
      2.0 * kPi, 400);
    std::string error;
    ASSERT_TRUE(propagation.Solve(error)) << error;
    double onCurve = 0.0, elsewhere = 0.0;
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    {
      const Vec3& p = mesh.Point(v);
      const Vec3 parallel(-p.y(), p.x(), 0.0); // along the circles of latitude
      const double angle = FieldAngle(propagation.Direction(v), parallel, n);
      if (propagation.IsConstrained(v))
      {
        onCurve = std::max(onCurve, angle);
      }
      else if (std::abs(p.z()) < 0.8)
      {
        elsewhere = std::max(elsewhere, angle);
      }
    }
    EXPECT_LT(onCurve, 1.0 * kDegree) << "N = " << n;
    // Each hemisphere is a disk with a tangent boundary field: the solution
    // follows the latitudes up to the poles' singularities.
    EXPECT_LT(elsewhere, 3.0 * kDegree) << "N = " << n;
    // Poincare-Hopf: indices (units of 1/N) sum to N times chi = 2.
    EXPECT_EQ(IndexSum(propagation, mesh), 2 * n) << "N = " << n;
  }
}

TEST(FieldPropagation, TorusWithAMeridianAsConstraint)
{
  const SurfaceMesh mesh = Torus(40, 20).Build();
  for (int n : { 1, 2, 4 })
  {
    FieldPropagation propagation(mesh);
    propagation.GetOptions().Symmetry = n;
    for (int j = 0; j < 20; ++j) // vertices 0..19 are the meridian u = 0
    {
      const double v = 2.0 * kPi * j / 20;
      propagation.AddCurveSample(j, Vec3(-std::sin(v), 0.0, std::cos(v)));
    }
    std::string error;
    ASSERT_TRUE(propagation.Solve(error)) << error;
    EXPECT_EQ(IndexSum(propagation, mesh), 0) << "N = " << n;
    for (int j = 0; j < 20; ++j)
    {
      // Constrained: the meridian's tangent projected to the tangent plane.
      const double v = 2.0 * kPi * j / 20;
      const Vec3 t(-std::sin(v), 0.0, std::cos(v));
      const Vec3& normal = mesh.VertexNormal(j);
      EXPECT_LT(FieldAngle(propagation.Direction(j), t - t.dot(normal) * normal, n), 1e-9);
    }
  }
}

TEST(FieldPropagation, DiskWithItsBoundaryCircleAsConstraint)
{
  const SurfaceMesh mesh = Disk(10).Build();
  for (int n : { 1, 2, 4 })
  {
    FieldPropagation propagation(mesh);
    propagation.GetOptions().Symmetry = n;
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    {
      if (mesh.IsBoundaryVertex(v))
      {
        propagation.AddCurveSample(v, Vec3(-mesh.Point(v).y(), mesh.Point(v).x(), 0.0));
      }
    }
    std::string error;
    ASSERT_TRUE(propagation.Solve(error)) << error;
    // Poincare-Hopf with a tangent boundary: the index sum is chi = 1.
    EXPECT_EQ(IndexSum(propagation, mesh), n) << "N = " << n;
    // The harmonic extension of exp(i N (theta + pi/2)) is i^N (x + i y)^N:
    // circles everywhere.
    double worst = 0.0;
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    {
      const Vec3& p = mesh.Point(v);
      if (p.norm() > 0.3)
      {
        worst = std::max(worst, FieldAngle(propagation.Direction(v), Vec3(-p.y(), p.x(), 0), n));
      }
    }
    EXPECT_LT(worst, 1.0 * kDegree) << "N = " << n;
  }
}

TEST(FieldPropagation, ConstraintValuesAreReproduced)
{
  const SurfaceMesh mesh = Ellipsoid(3, 1.0, 0.7, 0.5).Build();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int n : { 1, 2, 4 })
  {
    FieldPropagation propagation(mesh);
    propagation.GetOptions().Symmetry = n;
    std::vector<std::pair<int, Vec3>> curve;
    std::vector<std::pair<int, Complex>> explicitValues;
    for (int v = 0; v < mesh.NumberOfVertices(); v += 7)
    {
      if (v % 2 == 0)
      {
        curve.emplace_back(v, Vec3(uni(rng), uni(rng), uni(rng)));
        propagation.AddCurveSample(v, curve.back().second);
      }
      else
      {
        explicitValues.emplace_back(v, Complex(uni(rng), uni(rng)));
        propagation.SetConstraint(v, explicitValues.back().second);
      }
    }
    std::string error;
    ASSERT_TRUE(propagation.Solve(error)) << error;
    for (const auto& c : explicitValues)
    {
      EXPECT_EQ(propagation.Field()[c.first], c.second);
    }
    for (const auto& c : curve)
    {
      // The projected tangent, exactly (DirectionFromPower inverts the encoding).
      const Vec3& normal = mesh.VertexNormal(c.first);
      const Vec3 tangent = c.second - c.second.dot(normal) * normal;
      EXPECT_LT(FieldAngle(propagation.Direction(c.first), tangent, n), 1e-9) << "N = " << n;
      EXPECT_NEAR(propagation.Magnitude(c.first), 1.0, 1e-12);
    }
  }
}

TEST(FieldPropagation, RotatingAndTranslatingTheMeshRotatesTheField)
{
  const MeshData data = Ellipsoid(3, 1.0, 0.7, 0.5);
  MeshData moved = data;
  const Eigen::Matrix3d rotation = RandomRotation(11);
  Transform(moved, rotation, Vec3(3.0, -2.0, 5.0));
  const SurfaceMesh mesh = data.Build();
  const SurfaceMesh movedMesh = moved.Build();
  for (Solver method : { Solver::Direct, Solver::Multilevel })
  {
    for (int n : { 1, 2, 4 })
    {
      FieldPropagation a(mesh), b(movedMesh);
      for (FieldPropagation* p : { &a, &b })
      {
        p->GetOptions().Symmetry = n;
        p->GetOptions().Method = method;
        p->GetOptions().Tolerance = 1e-12;
      }
      for (int v = 0; v < mesh.NumberOfVertices(); ++v)
      {
        if (std::abs(data.Points[v].z()) < 0.05 || std::abs(data.Points[v].x() - 0.3) < 0.04)
        {
          const Vec3 tangent = Vec3(0, 0, 1).cross(data.Points[v]) + Vec3(0.2, 0.1, 0.3);
          a.AddCurveSample(v, tangent);
          b.AddCurveSample(v, rotation * tangent);
        }
      }
      std::string error;
      ASSERT_TRUE(a.Solve(error)) << error;
      ASSERT_TRUE(b.Solve(error)) << error;
      double direction = 0.0, tensor = 0.0;
      for (int v = 0; v < mesh.NumberOfVertices(); ++v)
      {
        direction = std::max(direction, (rotation * a.Direction(v) - b.Direction(v)).norm());
        tensor = std::max(tensor,
          (rotation * a.Tensor(v) * rotation.transpose() - b.Tensor(v)).cwiseAbs().maxCoeff());
      }
      EXPECT_LT(direction, 1e-6) << "N = " << n;
      EXPECT_LT(tensor, 1e-6) << "N = " << n;
    }
  }
}

TEST(FieldPropagation, EvenSymmetryIgnoresTheSignAndQuarterTurnsOfConstraints)
{
  // On a curved mesh, where the frame map is not exactly rotation-equivariant.
  const SurfaceMesh mesh = Ellipsoid(3, 1.0, 0.7, 0.5).Build();
  for (int n : { 2, 4 })
  {
    FieldPropagation a(mesh), b(mesh);
    a.GetOptions().Symmetry = b.GetOptions().Symmetry = n;
    for (int v = 0; v < mesh.NumberOfVertices(); v += 5)
    {
      const Vec3& normal = mesh.VertexNormal(v);
      const Vec3 tangent = normal.cross(Vec3(0.3, 1.0, 0.2)).normalized();
      // A half turn for N = 2, a quarter turn for N = 4, about the normal.
      const Vec3 turned = n == 2 ? Vec3(-tangent) : normal.cross(tangent);
      a.AddCurveSample(v, tangent);
      b.AddCurveSample(v, turned);
    }
    std::string error;
    ASSERT_TRUE(a.Solve(error)) << error;
    ASSERT_TRUE(b.Solve(error)) << error;
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    {
      EXPECT_LT(std::abs(a.Field()[v] - b.Field()[v]), 1e-12) << "N = " << n;
    }
  }
}

TEST(FieldPropagation, VectorFieldsKeepTheirSign)
{
  const SurfaceMesh mesh = Disk(8).Build();
  std::vector<Vec3> vectors(mesh.NumberOfVertices()), reversed(mesh.NumberOfVertices());
  std::vector<char> mask(mesh.NumberOfVertices(), 0);
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    const Vec3& p = mesh.Point(v);
    vectors[v] = Vec3(1.0 + p.y(), 0.5 * p.x(), 0.0);
    reversed[v] = -vectors[v];
    mask[v] = mesh.IsBoundaryVertex(v) || p.norm() < 0.15;
  }
  FieldPropagation a(mesh), b(mesh);
  a.GetOptions().Symmetry = b.GetOptions().Symmetry = 1;
  a.GetOptions().SoftGuidance = b.GetOptions().SoftGuidance = false;
  a.SetDataVectors(vectors);
  b.SetDataVectors(reversed);
  a.SetDataMask(mask);
  b.SetDataMask(mask);
  std::string error;
  ASSERT_TRUE(a.Solve(error)) << error;
  ASSERT_TRUE(b.Solve(error)) << error;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    if (mask[v])
    {
      EXPECT_GT(a.Direction(v).dot(vectors[v].normalized()), 1.0 - 1e-12);
      EXPECT_NEAR(a.Magnitude(v), vectors[v].norm(), 1e-12);
    }
    EXPECT_LT((a.Direction(v) + b.Direction(v)).norm(), 1e-9);
  }
}

namespace
{
// A plate in the plane spanned by u and w (tilted in 3D), with a 3D stress
// whose in-plane part has the harmonic power form
// (s_uu - s_ww) / 2 + i s_uw = (0.3 + x) + i (0.2 - 0.5 y),
// plus out-of-plane components that the projection P S P must remove.
struct Plate
{
  Vec3 U = Vec3(1.0, 1.0, 0.0).normalized();
  Vec3 W = Vec3(-1.0, 1.0, 1.5).normalized().cross(U).cross(U).normalized();
  Vec3 N = U.cross(W);
  MeshData Data;
  std::vector<Eigen::Matrix3d> Stress;

  Plate()
  {
    Data = PlaneGrid(16, 2.0);
    for (Vec3& p : Data.Points)
    {
      const double x = p.x() - 1.0, y = p.y() - 1.0;
      p = x * U + y * W + Vec3(0.5, 0.2, -0.1);
      const double a = 0.3 + x, b = 0.2 - 0.5 * y, mean = 0.7 + 0.2 * x;
      const Eigen::Matrix2d inPlane = (Eigen::Matrix2d() << mean + a, b, b, mean - a).finished();
      Eigen::Matrix<double, 3, 2> basis;
      basis << U, W;
      Eigen::Matrix3d s = basis * inPlane * basis.transpose();
      s += 5.0 * N * N.transpose() + 2.0 * (U * N.transpose() + N * U.transpose());
      Stress.push_back(s);
    }
  }
  // Analytic major principal direction of the in-plane stress at point p.
  Vec3 Major(const Vec3& p) const
  {
    const Vec3 q = p - Vec3(0.5, 0.2, -0.1);
    const double x = q.dot(U), y = q.dot(W);
    const double angle = 0.5 * std::atan2(0.2 - 0.5 * y, 0.3 + x);
    return std::cos(angle) * U + std::sin(angle) * W;
  }
};
}

TEST(FieldPropagation, StressTensorsGiveTheAnalyticPrincipalDirections)
{
  const Plate plate;
  const SurfaceMesh mesh = plate.Data.Build();
  std::vector<char> boundary(mesh.NumberOfVertices());
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    boundary[v] = mesh.IsBoundaryVertex(v);
  }
  // Hard on the boundary only: the propagated interior is the harmonic (here
  // linear) field, which the cotangent Laplacian reproduces exactly.
  FieldPropagation propagated(mesh);
  propagated.GetOptions().SoftGuidance = false;
  propagated.SetDataTensors(plate.Stress);
  propagated.SetDataMask(boundary);
  // Soft guidance with weight 0: the projected field itself.
  FieldPropagation reproduced(mesh);
  reproduced.GetOptions().SmoothingWeight = 0.0;
  reproduced.SetDataTensors(plate.Stress);
  std::string error;
  ASSERT_TRUE(propagated.Solve(error)) << error;
  ASSERT_TRUE(reproduced.Solve(error)) << error;
  double worstPropagated = 0.0, worstReproduced = 0.0;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    const Vec3 major = plate.Major(mesh.Point(v));
    worstPropagated = std::max(worstPropagated, FieldAngle(propagated.Direction(v), major, 2));
    worstReproduced = std::max(worstReproduced, FieldAngle(reproduced.Direction(v), major, 2));
    // The magnitude of the tangential traceless part, (l1 - l2) / 2.
    const Vec3 q = mesh.Point(v) - Vec3(0.5, 0.2, -0.1);
    EXPECT_NEAR(reproduced.Magnitude(v),
      std::abs(Complex(0.3 + q.dot(plate.U), 0.2 - 0.5 * q.dot(plate.W))), 1e-9);
    // FieldTensor lies in the tangent plane and is traceless.
    EXPECT_NEAR(reproduced.Tensor(v).trace(), 0.0, 1e-12);
    EXPECT_LT((reproduced.Tensor(v) * plate.N).norm(), 1e-9);
  }
  EXPECT_LT(worstPropagated, 1e-6 * kDegree);
  EXPECT_LT(worstReproduced, 1e-9 * kDegree);
}

TEST(FieldPropagation, SoftGuidanceKeepsAParallelField)
{
  // A constant field is parallel on a flat domain: smoothing cannot change it.
  const SurfaceMesh mesh = Disk(8).Build();
  std::vector<Vec3> vectors(mesh.NumberOfVertices(), Vec3(0.6, 0.8, 0.0));
  for (double weight : { 0.0, 1.0, 100.0 })
  {
    FieldPropagation propagation(mesh);
    propagation.GetOptions().SmoothingWeight = weight;
    propagation.SetDataVectors(vectors);
    std::string error;
    ASSERT_TRUE(propagation.Solve(error)) << error;
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    {
      EXPECT_LT(FieldAngle(propagation.Direction(v), vectors[v], 2), 1e-9);
      EXPECT_NEAR(propagation.Magnitude(v), 1.0, 1e-9);
    }
  }
}

TEST(FieldPropagation, SmoothestFieldWhereNothingConstrains)
{
  const SurfaceMesh sphere = Icosphere(3).Build();
  for (int n : { 1, 2, 4 })
  {
    FieldPropagation propagation(sphere);
    propagation.GetOptions().Symmetry = n;
    std::string error;
    ASSERT_TRUE(propagation.Solve(error)) << error;
    EXPECT_EQ(propagation.GetStatistics().FallbackComponents, 1);
    double area = 0.0, squares = 0.0;
    for (int v = 0; v < sphere.NumberOfVertices(); ++v)
    {
      area += sphere.VertexArea(v);
      squares += sphere.VertexArea(v) * std::norm(propagation.Field()[v]);
    }
    EXPECT_NEAR(squares / area, 1.0, 1e-9); // never a zero field
    EXPECT_EQ(IndexSum(propagation, sphere), 2 * n);
  }
  // On a flat disk the smoothest fields are the uniform ones.
  const SurfaceMesh disk = Disk(6).Build();
  FieldPropagation flat(disk);
  std::string error;
  ASSERT_TRUE(flat.Solve(error)) << error;
  for (int v = 1; v < disk.NumberOfVertices(); ++v)
  {
    EXPECT_LT(FieldAngle(flat.Direction(v), flat.Direction(0), 2), 1e-4);
  }
}

TEST(FieldPropagation, CurvatureFallbackFollowsTheMaximumCurvature)
{
  // A cylinder bends around its axis and not along it.
  const SurfaceMesh mesh = Cylinder(32, 12).Build();
  for (int n : { 2, 4 })
  {
    FieldPropagation propagation(mesh);
    propagation.GetOptions().Symmetry = n;
    propagation.GetOptions().Unconstrained = FieldPropagation::Fallback::Curvature;
    std::string error;
    ASSERT_TRUE(propagation.Solve(error)) << error;
    EXPECT_TRUE(propagation.Warnings().empty()) << propagation.Warnings();
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    {
      const Vec3& p = mesh.Point(v);
      EXPECT_LT(FieldAngle(propagation.Direction(v), Vec3(-p.y(), p.x(), 0.0), n), 0.5 * kDegree);
    }
  }
  // A plane has no principal directions: the smoothest field, with a warning.
  const SurfaceMesh plane = PlaneGrid(6).Build();
  FieldPropagation planar(plane);
  planar.GetOptions().Unconstrained = FieldPropagation::Fallback::Curvature;
  std::string error;
  ASSERT_TRUE(planar.Solve(error)) << error;
  EXPECT_NE(planar.Warnings().find("no curvature anisotropy"), std::string::npos);
  EXPECT_GT(planar.Magnitude(0), 0.5);
}

TEST(FieldPropagation, OnlyUnconstrainedComponentsFallBack)
{
  MeshData two = Icosphere(2);
  const MeshData other = Icosphere(2);
  const int offset = static_cast<int>(two.Points.size());
  for (const Vec3& p : other.Points)
  {
    two.Points.push_back(p + Vec3(5.0, 0.0, 0.0));
  }
  for (const Triangle& t : other.Triangles)
  {
    two.Triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  }
  const SurfaceMesh mesh = two.Build();
  FieldPropagation propagation(mesh);
  propagation.AddCurveSample(0, Vec3(0.0, 0.0, 1.0).cross(mesh.Point(0)));
  std::string error;
  ASSERT_TRUE(propagation.Solve(error)) << error;
  EXPECT_EQ(propagation.GetStatistics().FallbackComponents, 1);
  EXPECT_GT(propagation.Magnitude(offset + 3), 0.1);

  propagation.GetOptions().Unconstrained = FieldPropagation::Fallback::None;
  EXPECT_FALSE(propagation.Solve(error));
  EXPECT_NE(error.find("1 of the surface's 2 connected components"), std::string::npos) << error;
}

TEST(FieldPropagation, RejectsWhatItCannotDo)
{
  const SurfaceMesh mesh = Icosphere(1).Build();
  const int nv = mesh.NumberOfVertices();
  std::string error;
  {
    FieldPropagation p(mesh);
    p.GetOptions().Unconstrained = FieldPropagation::Fallback::None;
    EXPECT_FALSE(p.Solve(error));
    EXPECT_NE(error.find("nothing to propagate"), std::string::npos) << error;
  }
  {
    FieldPropagation p(mesh);
    p.SetDataVectors(std::vector<Vec3>(nv - 1, Vec3::UnitX()));
    EXPECT_FALSE(p.Solve(error));
    EXPECT_NE(error.find("values for"), std::string::npos) << error;
  }
  {
    FieldPropagation p(mesh);
    p.GetOptions().Symmetry = 1;
    p.SetDataTensors(std::vector<Eigen::Matrix3d>(nv, Eigen::Matrix3d::Identity()));
    EXPECT_FALSE(p.Solve(error));
    EXPECT_NE(error.find("no sign"), std::string::npos) << error;
  }
  {
    FieldPropagation p(mesh);
    p.GetOptions().Symmetry = 1;
    p.GetOptions().Unconstrained = FieldPropagation::Fallback::Curvature;
    EXPECT_FALSE(p.Solve(error));
    EXPECT_NE(error.find("no sign"), std::string::npos) << error;
  }
  {
    FieldPropagation p(mesh);
    p.SetDataMask(std::vector<char>(nv, 1));
    EXPECT_FALSE(p.Solve(error));
    EXPECT_NE(error.find("without a data field"), std::string::npos) << error;
  }
  {
    // All-zero data says nothing about directions: fallback, not a zero field.
    FieldPropagation p(mesh);
    p.SetDataVectors(std::vector<Vec3>(nv, Vec3::Zero()));
    ASSERT_TRUE(p.Solve(error)) << error;
    EXPECT_NE(p.Warnings().find("zero-magnitude"), std::string::npos) << p.Warnings();
    EXPECT_GT(p.Magnitude(0), 0.1);
  }
}

TEST(FieldConnection, AgreesWithTheMeshOnClosedSurfacesAndInvertsItsMaps)
{
  const SurfaceMesh sphere = Icosphere(2).Build();
  const FieldConnection frames(sphere);
  std::vector<Complex> z(sphere.NumberOfVertices());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (Complex& c : z)
  {
    c = Complex(uni(rng), uni(rng));
  }
  for (int f = 0; f < sphere.NumberOfFaces(); ++f)
  {
    for (int n : { 1, 2, 4 })
    {
      EXPECT_EQ(frames.FaceIndex(f, z, n), sphere.FaceIndex(f, z, n));
    }
  }
  for (int h = 0; h < 3 * sphere.NumberOfFaces(); ++h)
  {
    const int v = sphere.From(h);
    int s = frames.SpokeBegin(v);
    while (frames.Neighbour(s) != sphere.To(h))
    {
      ++s;
    }
    EXPECT_NEAR(frames.Transport(s), sphere.TransportAngle(h), 1e-12);
    EXPECT_EQ(frames.Weight(s), sphere.CotanWeight(sphere.EdgeOf(h)));
  }
  // Boundary vertices: the whole circle maps both ways, outside included.
  const SurfaceMesh cylinder = Cylinder(12, 3).Build();
  const FieldConnection open(cylinder);
  for (int v = 0; v < cylinder.NumberOfVertices(); ++v)
  {
    for (double a = 0.05; a < 2.0 * kPi; a += 0.3)
    {
      const Vec3 d = open.DirectionVector(v, a);
      double back = 0.0;
      ASSERT_TRUE(open.DirectionAngle(v, d, back));
      EXPECT_NEAR(back, a, 1e-9);
      EXPECT_NEAR(d.dot(cylinder.VertexNormal(v)), 0.0, 1e-12);
    }
  }
}

// rap::ResizeFreshEntries hands Eigen raw, advised storage through the
// storage's swap: the matrix written into it must be the one Eigen builds
// itself, usable by Eigen's products, and it must release the storage as its
// own (a second resize frees the first; ASan checks the pairing).
TEST(HugePages, FreshEntriesMakeTheSameMatrixAsEigen)
{
  const int n = 60000; // 180k entries, over the 2 MiB of the huge-page advice
  MultilevelSolver::Matrix fresh(n, n);
  for (int round = 0; round < 2; ++round)
  {
    const int rows = round == 0 ? n : n / 3;
    fresh.resize(rows, rows);
    const Eigen::Index entries = 3 * static_cast<Eigen::Index>(rows) - 2;
    ResizeFreshEntries(fresh, entries);
    EXPECT_EQ(fresh.data().size(), entries);
    EXPECT_EQ(fresh.data().allocatedSize(), entries);
    // Hermitian tridiagonal, rows sorted by column, as the callers write it.
    int* outer = fresh.outerIndexPtr();
    int* inner = fresh.innerIndexPtr();
    Complex* value = fresh.valuePtr();
    std::vector<Eigen::Triplet<Complex>> triplets;
    int fill = 0;
    for (int i = 0; i < rows; ++i)
    {
      outer[i] = fill;
      for (int j = std::max(i - 1, 0); j <= std::min(i + 1, rows - 1); ++j)
      {
        const Complex v = j == i ? Complex(4.0 + i % 7, 0.0)
                                 : std::polar(1.0 + 0.001 * std::min(i, j), 0.3 * (j - i));
        inner[fill] = j;
        value[fill++] = v;
        triplets.emplace_back(i, j, v);
      }
    }
    outer[rows] = fill;
    ASSERT_EQ(fill, entries);
    EXPECT_EQ(fresh.nonZeros(), entries);
    MultilevelSolver::Matrix eigen(rows, rows);
    eigen.setFromTriplets(triplets.begin(), triplets.end());
    EXPECT_EQ((fresh - eigen).norm(), 0.0);
    MultilevelSolver::Vector x(rows);
    for (int i = 0; i < rows; ++i)
    {
      x[i] = std::polar(1.0, 0.01 * i);
    }
    const MultilevelSolver::Vector a = fresh * x, b = eigen * x, c = fresh.adjoint() * x;
    EXPECT_EQ((a - b).norm(), 0.0);
    EXPECT_LE((c - a).norm(), 1e-12 * a.norm()); // Hermitian
  }
}

TEST(MultilevelSolver, AgreesWithTheDirectSolverInFewIterations)
{
  const SurfaceMesh mesh = Torus(100, 50).Build();
  const FieldConnection frames(mesh);
  const int n = mesh.NumberOfVertices();
  std::vector<Eigen::Triplet<Complex>> entries;
  for (int v = 0; v < n; ++v)
  {
    double diagonal = 1e-3 * mesh.VertexArea(v); // a little guidance keeps it definite
    for (int s = frames.SpokeBegin(v); s < frames.SpokeBegin(v + 1); ++s)
    {
      diagonal += frames.Weight(s);
      entries.emplace_back(
        v, frames.Neighbour(s), -frames.Weight(s) * std::polar(1.0, -2.0 * frames.Transport(s)));
    }
    entries.emplace_back(v, v, diagonal);
  }
  MultilevelSolver::Matrix a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  const MultilevelSolver::Vector b = MultilevelSolver::Vector::Random(n);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<Complex>, Eigen::Lower> direct(
    (Eigen::SparseMatrix<Complex>(a)));
  const MultilevelSolver::Vector reference = direct.solve(b);

  // Smoothed aggregation (propagation's) and plain aggregation (the stripes'
  // rough solves): both converge to the direct solution, the plain hierarchy
  // in more iterations; capped, a solve stops at the cap unconverged.
  for (bool smooth : { true, false })
  {
    SCOPED_TRACE(smooth ? "smoothed aggregation" : "plain aggregation");
    MultilevelSolver solver;
    solver.GetOptions().CoarsestSize = 100;
    solver.GetOptions().Tolerance = 1e-10;
    solver.GetOptions().SmoothProlongation = smooth;
    std::string error;
    MultilevelSolver::Matrix copy = a;
    ASSERT_TRUE(solver.Setup(std::move(copy), error)) << error;
    EXPECT_GE(solver.NumberOfLevels(), 3);
    for (auto start : { MultilevelSolver::Start::Zero, MultilevelSolver::Start::Coarse })
    {
      MultilevelSolver::Vector x;
      ASSERT_TRUE(solver.Solve(b, x, start, error)) << error;
      EXPECT_TRUE(solver.Converged());
      EXPECT_LE(solver.Iterations(), smooth ? 25 : 60); // 15 and 41 now
      EXPECT_LT((x - reference).norm(), 1e-8 * reference.norm());
    }
    solver.GetOptions().MaximumIterations = 3;
    MultilevelSolver::Vector x;
    ASSERT_TRUE(solver.Solve(b, x, MultilevelSolver::Start::Zero, error)) << error;
    EXPECT_FALSE(solver.Converged());
    EXPECT_EQ(solver.Iterations(), 3);
    EXPECT_LT((x - reference).norm(), 0.5 * reference.norm());
  }
}

// SetupMirrored keeps only the first half of a double cover's rows, the
// stripes' largest buffer: the hierarchy and every solve must have exactly the
// bits that Setup with the whole matrix gives. The matrix: a connection
// Laplacian of a torus doubled (y and conj(y)), with the couplings of a
// band of edges crossing between the copies (a cut: the stripes' half-index
// case), its rows as setFromTriplets sorts them.
TEST(MultilevelSolver, MirroredDoubleCoverGivesTheBitsOfTheWholeMatrix)
{
  const SurfaceMesh mesh = Torus(80, 40).Build();
  const FieldConnection frames(mesh);
  const int h = mesh.NumberOfVertices();
  std::vector<Eigen::Triplet<Complex>> entries;
  for (int v = 0; v < h; ++v)
  {
    double diagonal = 1e-3 * mesh.VertexArea(v);
    for (int s = frames.SpokeBegin(v); s < frames.SpokeBegin(v + 1); ++s)
    {
      const int w = frames.Neighbour(s);
      diagonal += frames.Weight(s);
      // The angle from the edge's ends: (v, w) and (w, v) conjugate, and
      // across the copies (v, w + h) and (w, v + h) equal (so that the whole
      // is Hermitian).
      const int lo = std::min(v, w), hi = std::max(v, w);
      const double angle = std::fmod(0.37 * lo + 0.11 * hi, 6.0) - 3.0;
      const bool cut = (lo % 80 < 3) != (hi % 80 < 3); // a band of crossing edges
      const Complex r = std::polar(frames.Weight(s), v == lo || cut ? angle : -angle);
      const int column = cut ? w + h : w;
      entries.emplace_back(v, column, -r);
      entries.emplace_back(v + h, (column + h) % (2 * h), -std::conj(r));
    }
    entries.emplace_back(v, v, diagonal);
    entries.emplace_back(v + h, v + h, diagonal);
  }
  MultilevelSolver::Matrix whole(2 * h, 2 * h);
  whole.setFromTriplets(entries.begin(), entries.end());
  ASSERT_EQ((MultilevelSolver::Matrix(whole.adjoint()) - whole).norm(), 0.0); // Hermitian
  const MultilevelSolver::Vector b = MultilevelSolver::Vector::Random(2 * h);
  const MultilevelSolver::Vector guess = MultilevelSolver::Vector::Random(2 * h);
  auto same = [](const MultilevelSolver::Vector& x, const MultilevelSolver::Vector& y) {
    return x.size() == y.size() &&
           std::equal(
             x.data(), x.data() + x.size(), y.data(), [](const Complex& p, const Complex& q) {
               return std::memcmp(&p, &q, sizeof(Complex)) == 0;
             });
  };
  for (bool smooth : { false, true }) // smoothing reads the whole matrix: formed then
  {
    SCOPED_TRACE(smooth ? "smoothed aggregation" : "plain aggregation");
    MultilevelSolver plain, mirrored;
    for (MultilevelSolver* solver : { &plain, &mirrored })
    {
      solver->GetOptions().CoarsestSize = 200;
      solver->GetOptions().Tolerance = 1e-8;
      solver->GetOptions().MaximumIterations = 6;
      solver->GetOptions().SmoothProlongation = smooth;
    }
    std::string error;
    MultilevelSolver::Matrix copy = whole;
    ASSERT_TRUE(plain.Setup(std::move(copy), error)) << error;
    MultilevelSolver::Matrix top = whole.topRows(h);
    ASSERT_TRUE(mirrored.SetupMirrored(std::move(top), error)) << error;
    ASSERT_GE(plain.NumberOfLevels(), 3);
    ASSERT_EQ(mirrored.NumberOfLevels(), plain.NumberOfLevels());
    for (int l = 0; l < plain.NumberOfLevels(); ++l)
    {
      EXPECT_EQ(mirrored.LevelSize(l), plain.LevelSize(l));
      EXPECT_EQ(mirrored.LevelNonZeros(l), plain.LevelNonZeros(l));
    }
    EXPECT_EQ(mirrored.LevelStoredNonZeros(0), smooth ? whole.nonZeros() : whole.nonZeros() / 2);
    for (auto start : { MultilevelSolver::Start::Zero,
           MultilevelSolver::Start::Guess,
           MultilevelSolver::Start::Coarse })
    {
      MultilevelSolver::Vector x = guess, y = guess;
      ASSERT_TRUE(plain.Solve(b, x, start, error)) << error;
      ASSERT_TRUE(mirrored.Solve(b, y, start, error)) << error;
      EXPECT_EQ(mirrored.Iterations(), plain.Iterations());
      EXPECT_EQ(mirrored.RelativeResidual(), plain.RelativeResidual());
      EXPECT_TRUE(same(x, y));
      EXPECT_LT((whole * x - b).norm(), 0.1 * b.norm()); // and it solves
    }
    MultilevelSolver::Vector z, zm;
    plain.Precondition(b, z);
    mirrored.Precondition(b, zm);
    EXPECT_TRUE(same(z, zm));
  }
  // Not h x 2h: refused with the reason.
  MultilevelSolver solver;
  std::string error;
  MultilevelSolver::Matrix square = whole;
  EXPECT_FALSE(solver.SetupMirrored(std::move(square), error));
  EXPECT_NE(error.find("h x 2h"), std::string::npos);
}

TEST(FieldPropagation, MultilevelAndDirectSolversGiveTheSameField)
{
  // Large enough for a real hierarchy (levels stop at 2000 unknowns), with
  // hard curve constraints and soft guidance of a projected constant vector.
  const SurfaceMesh mesh = Torus(100, 50).Build();
  std::vector<Vec3> guidance(mesh.NumberOfVertices(), Vec3(0.3, 1.0, 0.5));
  FieldPropagation direct(mesh), multilevel(mesh);
  direct.GetOptions().Method = Solver::Direct;
  multilevel.GetOptions().Method = Solver::Multilevel;
  for (FieldPropagation* p : { &direct, &multilevel })
  {
    p->GetOptions().SmoothingWeight = 50.0;
    p->SetDataVectors(guidance);
    for (int j = 0; j < 50; ++j) // the meridian u = 0
    {
      const double v = 2.0 * kPi * j / 50;
      p->AddCurveSample(j, Vec3(-std::sin(v), 0.0, std::cos(v)));
    }
  }
  std::string error;
  ASSERT_TRUE(direct.Solve(error)) << error;
  ASSERT_TRUE(multilevel.Solve(error)) << error;
  EXPECT_TRUE(multilevel.GetStatistics().UsedMultilevel);
  EXPECT_GE(multilevel.GetStatistics().Levels, 2);
  EXPECT_LE(multilevel.GetStatistics().Iterations, 20);
  std::vector<double> angles;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    angles.push_back(FieldAngle(direct.Direction(v), multilevel.Direction(v), 2));
  }
  std::sort(angles.begin(), angles.end());
  // The default tolerance (relative residual 1e-5) is far inside 0.5 degrees.
  EXPECT_LT(angles[angles.size() / 2], 0.01 * kDegree);
  EXPECT_LT(angles[angles.size() * 99 / 100], 0.1 * kDegree);
}

namespace {
// The connection Laplacian of field propagation (its Assemble) as a dense
// matrix, and the vertex areas: brute force for small meshes.
void DenseSystem(const SurfaceMesh& mesh, int symmetry, Eigen::MatrixXcd& a, Eigen::VectorXd& mass)
{
  const FieldConnection frames(mesh);
  const int n = mesh.NumberOfVertices();
  a = Eigen::MatrixXcd::Zero(n, n);
  mass.resize(n);
  for (int v = 0; v < n; ++v)
  {
    mass[v] = mesh.VertexArea(v);
    for (int s = frames.SpokeBegin(v); s < frames.SpokeBegin(v + 1); ++s)
    {
      a(v, v) += frames.Weight(s);
      a(v, frames.Neighbour(s)) -=
        frames.Weight(s) * std::polar(1.0, -symmetry * frames.Transport(s));
    }
  }
}

// |<x, y>_M| / (|x|_M |y|_M): 1 when the fields are the same up to a global phase.
double MassCosine(const std::vector<Complex>& x,
  const Eigen::VectorXcd& y,
  const Eigen::VectorXd& m)
{
  Complex dot = 0.0;
  double xx = 0.0, yy = 0.0;
  for (int v = 0; v < m.size(); ++v)
  {
    dot += m[v] * std::conj(x[v]) * y[v];
    xx += m[v] * std::norm(x[v]);
    yy += m[v] * std::norm(y[v]);
  }
  return std::abs(dot) / std::sqrt(xx * yy);
}
}

TEST(FieldPropagation, SmoothestFieldIsTheSmallestEigenvector)
{
  // A noisy triaxial ellipsoid: no symmetry makes the smallest eigenvalue
  // of A z = mu M z multiple. Dense generalised eigen-decomposition as the
  // reference, for both solvers.
  MeshData data = Ellipsoid(2, 1.0, 0.7, 0.5);
  AddNoise(data, 0.004, 5);
  const SurfaceMesh mesh = data.Build();
  for (int n : { 1, 2, 4 })
  {
    Eigen::MatrixXcd a;
    Eigen::VectorXd mass;
    DenseSystem(mesh, n, a, mass);
    const Eigen::MatrixXcd m = mass.cast<Complex>().asDiagonal();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXcd> reference(a, m);
    ASSERT_EQ(reference.info(), Eigen::Success);
    const Eigen::VectorXd mu = reference.eigenvalues();
    // Where the smallest eigenvalue is well apart from the next (N = 1, 2
    // here), the field is its eigenvector; the energy is mu_1 for any N.
    const bool simple = mu[1] > 1.2 * mu[0];
    EXPECT_TRUE(simple || n == 4) << "N = " << n;
    for (Solver method : { Solver::Direct, Solver::Multilevel })
    {
      SCOPED_TRACE(method == Solver::Direct ? "direct" : "multilevel");
      FieldPropagation propagation(mesh);
      propagation.GetOptions().Symmetry = n;
      propagation.GetOptions().Method = method;
      std::string error;
      ASSERT_TRUE(propagation.Solve(error)) << error;
      EXPECT_TRUE(propagation.Warnings().empty()) << propagation.Warnings();
      const std::vector<Complex>& z = propagation.Field();
      // The eigenvector, up to a phase, to within the residual over the gap.
      if (simple)
      {
        EXPECT_GT(MassCosine(z, reference.eigenvectors().col(0), mass), 1.0 - 1e-9) << "N = " << n;
      }
      Eigen::VectorXcd x(z.size());
      for (size_t v = 0; v < z.size(); ++v)
      {
        x[v] = z[v];
      }
      const double rayleigh = x.dot(a * x).real() / x.dot(m * x).real();
      EXPECT_NEAR(rayleigh, mu[0], 1e-9 * mu[0]) << "N = " << n;
      EXPECT_LE(propagation.GetStatistics().Iterations, 30) << "N = " << n;
    }
  }
}

TEST(FieldPropagation, MultilevelSmoothestFieldAgreesWithTheDirectOne)
{
  // The default tolerances on a 10k-vertex noisy ellipsoid (a hierarchy of
  // several levels): the same field as the direct solver's, in few
  // iterations.
  MeshData data = Ellipsoid(5, 1.0, 0.7, 0.5);
  AddNoise(data, 0.001, 9);
  const SurfaceMesh mesh = data.Build();
  FieldPropagation direct(mesh), multilevel(mesh);
  direct.GetOptions().Method = Solver::Direct;
  multilevel.GetOptions().Method = Solver::Multilevel;
  std::string error;
  ASSERT_TRUE(direct.Solve(error)) << error;
  ASSERT_TRUE(multilevel.Solve(error)) << error;
  EXPECT_TRUE(multilevel.Warnings().empty()) << multilevel.Warnings();
  EXPECT_TRUE(multilevel.GetStatistics().UsedMultilevel);
  EXPECT_GE(multilevel.GetStatistics().Levels, 2);
  EXPECT_LE(multilevel.GetStatistics().Iterations, 40);
  std::vector<double> angles;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    angles.push_back(FieldAngle(direct.Direction(v), multilevel.Direction(v), 2));
  }
  std::sort(angles.begin(), angles.end());
  EXPECT_LT(angles[angles.size() / 2], 0.01 * kDegree);
  EXPECT_LT(angles.back(), 0.5 * kDegree);
}

TEST(FieldPropagation, SmoothestFieldMovesWithTheMesh)
{
  // Its start and phase depend on vertex ids only, and the solvers on the
  // intrinsic matrix: a rotated and translated mesh gets the rotated field.
  MeshData data = Ellipsoid(4, 1.0, 0.7, 0.5);
  AddNoise(data, 0.002, 3);
  MeshData moved = data;
  const Eigen::Matrix3d rotation = RandomRotation(5);
  Transform(moved, rotation, Vec3(-1.0, 4.0, 2.0));
  const SurfaceMesh mesh = data.Build();
  const SurfaceMesh movedMesh = moved.Build();
  for (Solver method : { Solver::Direct, Solver::Multilevel })
  {
    FieldPropagation a(mesh), b(movedMesh);
    for (FieldPropagation* p : { &a, &b })
    {
      p->GetOptions().Method = method;
    }
    std::string error;
    ASSERT_TRUE(a.Solve(error)) << error;
    ASSERT_TRUE(b.Solve(error)) << error;
    double largest = 0.0;
    for (int v = 0; v < mesh.NumberOfVertices(); ++v)
    {
      largest = std::max(largest, FieldAngle(rotation * a.Direction(v), b.Direction(v), 2));
    }
    EXPECT_LT(largest, 1e-4 * kDegree) << (method == Solver::Direct ? "direct" : "multilevel");
  }
}

namespace
{
// Per edge between two unknown vertices that keep(v) accepts: the largest
// turn of the field along it (as N-direction fields; the domains below are
// flat where they are measured, so no transport is needed).
template <typename Keep>
double WorstEdgeTurn(
  const FieldPropagation& propagation, const SurfaceMesh& mesh, int symmetry, Keep keep)
{
  double worst = 0.0;
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    const int a = mesh.From(h), b = mesh.To(h);
    if (!propagation.IsConstrained(a) && !propagation.IsConstrained(b) && keep(a) && keep(b))
    {
      const double turn = FieldAngle(propagation.Direction(a), propagation.Direction(b), symmetry);
      worst = std::max(worst, turn);
    }
  }
  return worst;
}

// Per spoke the cosine of the transported neighbours' power-form angle (-1
// at a zero): below -0.5 (120 degrees; 60 for lines) a jump, what
// ResolveZeroLines looks for.
std::vector<double> SpokeCosines(const FieldPropagation& propagation, int symmetry)
{
  const FieldConnection& frames = propagation.Connection();
  const std::vector<Complex>& z = propagation.Field();
  const int nv = static_cast<int>(z.size());
  std::vector<double> cosines(frames.SpokeBegin(nv), -1.0);
  for (int v = 0; v < nv; ++v)
  {
    for (int s = frames.SpokeBegin(v); s < frames.SpokeBegin(v + 1); ++s)
    {
      const Complex a = std::polar(1.0, symmetry * frames.Transport(s)) * z[v];
      const Complex b = z[frames.Neighbour(s)];
      if (std::abs(a) > 1e-12 && std::abs(b) > 1e-12)
      {
        cosines[s] = std::real(std::conj(b) * a) / (std::abs(a) * std::abs(b));
      }
    }
  }
  return cosines;
}

// The square's four sides as curves, each with its own direction: a CAD
// face between crease lines.
void AddSquareSides(FieldPropagation& propagation, const SurfaceMesh& mesh)
{
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    const Vec3& p = mesh.Point(v);
    if (p.y() < 1e-9 || p.y() > 1.0 - 1e-9)
    {
      propagation.AddCurveSample(v, Vec3::UnitX());
    }
    if (p.x() < 1e-9 || p.x() > 1.0 - 1e-9)
    {
      propagation.AddCurveSample(v, Vec3::UnitY());
    }
  }
}
}

// A flat face between perpendicular curves: the constraints are +1 and -1 in
// power form, so the Dirichlet solution is real and vanishes along the
// diagonals, across which the line field jumps by 90 degrees. Resolved, it
// turns continuously there, and nothing changes where the field is decided.
TEST(FieldPropagation, ZeroLinesOfAFlatFaceTurnContinuously)
{
  const SurfaceMesh mesh = PlaneGrid(40).Build();
  auto awayFromCorners = [&](int v) {
    const Vec3& p = mesh.Point(v);
    const double x = std::min(p.x(), 1.0 - p.x()), y = std::min(p.y(), 1.0 - p.y());
    return std::hypot(x, y) > 0.2;
  };
  auto faceAwayFromCorners = [&](int f) {
    const Triangle& t = mesh.Face(f);
    return awayFromCorners(t[0]) && awayFromCorners(t[1]) && awayFromCorners(t[2]);
  };
  std::vector<Complex> before, after;
  for (bool resolve : { false, true })
  {
    FieldPropagation propagation(mesh);
    EXPECT_FALSE(propagation.GetOptions().ResolveZeroLines); // off by default
    propagation.GetOptions().ResolveZeroLines = resolve;
    AddSquareSides(propagation, mesh);
    std::string error;
    ASSERT_TRUE(propagation.Solve(error)) << error;
    const double worst = WorstEdgeTurn(propagation, mesh, 2, awayFromCorners);
    const FieldPropagation::Statistics& stats = propagation.GetStatistics();
    if (!resolve)
    {
      // The problem is real: a 90 degree jump across one edge.
      EXPECT_GT(worst, 80.0 * kDegree);
      EXPECT_EQ(stats.ZeroLines, 0);
      before = propagation.Field();
    }
    else
    {
      // The diagonals cross at the centre: one line, turned through 45
      // degrees there, by at most a few degrees per edge (1/40 long).
      EXPECT_EQ(stats.ZeroLines, 1);
      EXPECT_GT(stats.ZeroLineVertices, 200);
      EXPECT_LT(worst, 12.0 * kDegree);
      after = propagation.Field();
      // Singular only at the corners, where the curves meet at right angles.
      for (int f = 0; f < mesh.NumberOfFaces(); ++f)
      {
        if (faceAwayFromCorners(f))
        {
          EXPECT_EQ(propagation.FaceIndex(f), 0) << f;
        }
      }
      for (int v = 0; v < mesh.NumberOfVertices(); ++v)
      {
        if (mesh.IsBoundaryVertex(v) && awayFromCorners(v))
        {
          // The curves' directions are kept exactly.
          const Vec3& p = mesh.Point(v);
          const bool alongX = p.y() < 1e-9 || p.y() > 1.0 - 1e-9;
          EXPECT_LT(FieldAngle(propagation.Direction(v), alongX ? Vec3::UnitX() : Vec3::UnitY(), 2),
            1e-9);
        }
      }
    }
  }
  // Where the field was decided (|z| at least 0.9 of the constraints'), or is
  // a constraint, it is the same bit for bit; inside the band it changed.
  int changed = 0;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    if (std::abs(before[v]) >= 0.9)
    {
      EXPECT_EQ(after[v], before[v]) << v;
    }
    changed += after[v] != before[v];
  }
  EXPECT_GT(changed, 200);
}

// The same on every face of a creased box whose 12 crease edges are the
// curves (the CAD part): each face's zero lines turn continuously, and the
// bands stop at the creases, not around the box's corners (cone points).
TEST(FieldPropagation, ZeroLinesOfACreasedBoxTurnContinuouslyOnEveryFace)
{
  const SurfaceMesh mesh = CreasedBox(12).Build();
  std::vector<char> nearCrease(mesh.NumberOfVertices(), 0);
  FieldPropagation off(mesh), on(mesh);
  on.GetOptions().ResolveZeroLines = true;
  for (int e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const int h = mesh.EdgeHalfEdgeOf(e);
    const int t = mesh.Twin(h);
    if (t < 0 ||
      mesh.FaceNormal(SurfaceMesh::FaceOf(h)).dot(mesh.FaceNormal(SurfaceMesh::FaceOf(t))) > 0.5)
    {
      continue;
    }
    const Vec3 d = mesh.Point(mesh.To(h)) - mesh.Point(mesh.From(h));
    for (FieldPropagation* p : { &off, &on })
    {
      p->AddCurveSample(mesh.From(h), d);
      p->AddCurveSample(mesh.To(h), d);
    }
  }
  std::string error;
  ASSERT_TRUE(off.Solve(error)) << error;
  ASSERT_TRUE(on.Solve(error)) << error;
  // Away from the box's corners (a fifth of its size; they are singular).
  std::vector<Vec3> corners;
  for (int v = 0; v < mesh.NumberOfVertices(); ++v)
  {
    if (off.Magnitude(v) < 0.5 && off.IsConstrained(v))
    {
      corners.push_back(mesh.Point(v));
    }
  }
  EXPECT_EQ(corners.size(), 8u);
  auto awayFromCorners = [&](int v) {
    for (const Vec3& c : corners)
    {
      if ((mesh.Point(v) - c).norm() < 0.3)
      {
        return false;
      }
    }
    return true;
  };
  EXPECT_GT(WorstEdgeTurn(off, mesh, 2, awayFromCorners), 80.0 * kDegree);
  EXPECT_GE(on.GetStatistics().ZeroLines, 6);
  // Turned through the middle direction over the faces' undecided parts: at
  // most 30 degrees per edge of this coarse box (12 edges a side).
  EXPECT_LT(WorstEdgeTurn(on, mesh, 2, awayFromCorners), 30.0 * kDegree);
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const Triangle& t = mesh.Face(f);
    if (awayFromCorners(t[0]) && awayFromCorners(t[1]) && awayFromCorners(t[2]))
    {
      EXPECT_EQ(on.FaceIndex(f), 0) << f;
    }
  }
  const std::vector<double> before = SpokeCosines(off, 2), after = SpokeCosines(on, 2);
  for (std::size_t s = 0; s < before.size(); ++s)
  {
    EXPECT_GE(after[s], std::min(-0.5, before[s] - 0.05)) << "spoke " << s;
  }
}

// Curved surfaces have isolated singular points, not lines: nothing changes.
// Where a line is resolved among them (two great circles crossing: each
// octant is a triangle of right-angled corners), no edge jumps that did not
// before (the lift is peeled off where it would).
TEST(FieldPropagation, ZeroLinesLeaveIsolatedSingularitiesAloneAndMakeNoNewJumps)
{
  MeshData data = Icosphere(4);
  AddNoise(data, 0.01, 3);
  const SurfaceMesh mesh = data.Build();
  for (int circles : { 1, 2 })
  {
    for (int n : { 2, 4 })
    {
      FieldPropagation off(mesh), on(mesh);
      on.GetOptions().ResolveZeroLines = true;
      for (FieldPropagation* p : { &off, &on })
      {
        p->GetOptions().Symmetry = n;
        AddCurve(
          *p, mesh, [](double t) { return Vec3(std::cos(t), std::sin(t), 0.0); }, 0.0,
          2.0 * kPi, 400);
        if (circles == 2)
        {
          AddCurve(
            *p, mesh, [](double t) { return Vec3(std::cos(t), 0.0, std::sin(t)); }, 0.0,
            2.0 * kPi, 400);
        }
      }
      std::string error;
      ASSERT_TRUE(off.Solve(error)) << error;
      ASSERT_TRUE(on.Solve(error)) << error;
      if (circles == 1)
      {
        // The poles' singularities: isolated zeros.
        EXPECT_EQ(on.GetStatistics().ZeroLines, 0) << "N = " << n;
        EXPECT_EQ(on.Field(), off.Field()) << "N = " << n;
        continue;
      }
      // No edge jumps clearly more than before (the rule's 0.05 of slack).
      const std::vector<double> before = SpokeCosines(off, n), after = SpokeCosines(on, n);
      int removed = 0;
      for (std::size_t s = 0; s < before.size(); ++s)
      {
        EXPECT_GE(after[s], std::min(-0.5, before[s] - 0.05)) << "spoke " << s << ", N = " << n;
        removed += before[s] < -0.5 && after[s] >= -0.5;
      }
      if (n == 2)
      {
        EXPECT_GT(on.GetStatistics().ZeroLines, 0);
        EXPECT_GT(removed, 0);
      }
    }
  }
}
