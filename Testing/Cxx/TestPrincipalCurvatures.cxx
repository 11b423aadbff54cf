// rap::PrincipalCurvatures and vtkPrincipalCurvatures against analytic
// surfaces (sphere, cylinder, torus, elliptic cylinder), invariants (rigid
// motions, the tensor's eigen-structure, orientation), noise, and bad input.
#include "rapMath.h"
#include "rapPrincipalCurvatures.h"
#include "rapTestMeshes.h"
#include "rapTestMessages.h"
#include "rapTestPolyData.h"
#include "vtkPrincipalCurvatures.h"
#include "vtkRAPFlowerSource.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

using namespace rap;
using namespace rap::test;

namespace
{
constexpr double kPi = rap::Pi;

struct Estimate
{
  SurfaceMesh Mesh;
  PrincipalCurvatures Curvatures;
  const CurvatureField& Field() const { return this->Curvatures.Field(); }
};

void Compute(const MeshData& data, Estimate& out, int smoothing = 0)
{
  out.Mesh = data.Build();
  out.Curvatures.SetSmoothingIterations(smoothing);
  out.Curvatures.Compute(out.Mesh);
}

// Angle in degrees between two lines (directions up to sign).
double LineAngle(const Vec3& a, const Vec3& b)
{
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) * 180.0 / kPi;
}

double Median(std::vector<double> values)
{
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

struct FilterRun
{
  vtkSmartPointer<vtkPolyData> Output;
  std::string Errors;
  std::string Warnings;
};

FilterRun RunFilter(vtkPolyData* input)
{
  vtkNew<vtkPrincipalCurvatures> filter;
  MessageLog log(filter);
  filter->SetInputData(input);
  filter->Update();
  return { filter->GetOutput(), log.Errors, log.Warnings };
}
}

TEST(PrincipalCurvatures, SphereIsExactWithOutwardPositiveSign)
{
  // Max's normals and the per-face fit are exact for points on a sphere,
  // whatever the triangulation: the icosphere and a projected cube grid.
  const double radius = 2.0;
  MeshData cube = Cube(6);
  for (Vec3& p : cube.Points)
  {
    p = radius * p.normalized();
  }
  for (const MeshData& data : { Icosphere(3, radius), cube })
  {
    for (bool inward : { false, true })
    {
      MeshData oriented = data;
      if (inward)
      {
        FlipOrientation(oriented);
      }
      Estimate e;
      Compute(oriented, e);
      const double expected = (inward ? -1.0 : 1.0) / radius;
      for (int v = 0; v < e.Mesh.NumberOfVertices(); ++v)
      {
        ASSERT_NEAR(e.Field().MaxCurvature[v], expected, 1e-9) << "vertex " << v;
        ASSERT_NEAR(e.Field().MinCurvature[v], expected, 1e-9) << "vertex " << v;
        // The shape operator of a sphere: (I - n n^T) / R.
        const Vec3 n = e.Mesh.Point(v).normalized();
        const Eigen::Matrix3d exact = expected * (Eigen::Matrix3d::Identity() - n * n.transpose());
        ASSERT_LT((e.Curvatures.Tensor(v) - exact).norm(), 1e-9);
      }
    }
  }
}

TEST(PrincipalCurvatures, SmoothingTransportsTensorsExactly)
{
  // Neighbouring tensors are rotated, not projected, into a vertex's tangent
  // plane, so smoothing keeps a sphere exact (projection would shrink it).
  Estimate e;
  Compute(Icosphere(3, 2.0), e, 5);
  for (int v = 0; v < e.Mesh.NumberOfVertices(); ++v)
  {
    ASSERT_NEAR(e.Field().MaxCurvature[v], 0.5, 1e-9);
    ASSERT_NEAR(e.Field().MinCurvature[v], 0.5, 1e-9);
  }
}

TEST(PrincipalCurvatures, CylinderOrderAndDirections)
{
  const double radius = 1.5;
  Estimate e;
  Compute(Cylinder(48, 16, radius, 3.0), e);
  int interior = 0;
  for (int v = 0; v < e.Mesh.NumberOfVertices(); ++v)
  {
    const Vec3& p = e.Mesh.Point(v);
    const Vec3 around(-p.y(), p.x(), 0.0);
    const CurvatureField& f = e.Field();
    if (e.Mesh.IsBoundaryVertex(v))
    {
      // Boundary vertices have half fans: still the right curvatures.
      EXPECT_NEAR(f.MaxCurvature[v], 1.0 / radius, 0.02 / radius);
      EXPECT_NEAR(f.MinCurvature[v], 0.0, 0.02 / radius);
      continue;
    }
    ++interior;
    // k_max = 1/R around the axis, k_min = 0 along it.
    EXPECT_NEAR(f.MaxCurvature[v], 1.0 / radius, 0.02 / radius);
    EXPECT_NEAR(f.MinCurvature[v], 0.0, 0.02 / radius);
    EXPECT_LT(LineAngle(f.MaxDirection[v], around), 2.0);
    EXPECT_LT(LineAngle(f.MinDirection[v], Vec3::UnitZ()), 2.0);
    EXPECT_NEAR(f.MaxDirection[v].norm(), 1.0, 1e-12);
    // (t_max, t_min, n) is right-handed.
    EXPECT_GT(f.MaxDirection[v].cross(f.MinDirection[v]).dot(e.Curvatures.Normal(v)), 0.999);
    // Constant curvature: no derivative.
    EXPECT_NEAR(f.MaxDerivative[v], 0.0, 1e-9);
    EXPECT_NEAR(f.MinDerivative[v], 0.0, 1e-9);
  }
  EXPECT_EQ(interior, 48 * 15);
}

TEST(PrincipalCurvatures, TorusMatchesAnalyticCurvatures)
{
  // Around the tube k = 1/r; along it k = cos v / (R + r cos v), negative on
  // the inner (saddle) side.
  const double R = 1.0, r = 0.35;
  Estimate e;
  Compute(Torus(96, 48, R, r), e);
  int saddles = 0;
  for (int v = 0; v < e.Mesh.NumberOfVertices(); ++v)
  {
    const Vec3& p = e.Mesh.Point(v);
    const double u = std::atan2(p.y(), p.x());
    const double tube = std::atan2(p.z(), std::hypot(p.x(), p.y()) - R);
    const double kmin = std::cos(tube) / (R + r * std::cos(tube));
    const CurvatureField& f = e.Field();
    EXPECT_NEAR(f.MaxCurvature[v], 1.0 / r, 0.01 / r);
    EXPECT_NEAR(f.MinCurvature[v], kmin, 0.01 / r);
    EXPECT_LT(LineAngle(f.MinDirection[v], Vec3(-std::sin(u), std::cos(u), 0.0)), 1.0);
    saddles += f.MinCurvature[v] < 0.0 ? 1 : 0;
  }
  EXPECT_GT(saddles, e.Mesh.NumberOfVertices() / 3);
}

TEST(PrincipalCurvatures, DerivativesMatchEllipseAndConvergeQuadratically)
{
  // Elliptic cylinder x = a cos s, y = b sin s: k_max is the ellipse's
  // curvature ab / D^(3/2), D = a^2 sin^2 s + b^2 cos^2 s, and its derivative
  // along the unit tangent is -3 ab (a^2 - b^2) sin s cos s / D^3.
  const double a = 1.5, b = 0.75;
  auto maxError = [&](int around, double& largest) {
    Estimate e;
    Compute(EllipticCylinder(around, 16, a, b, 2.0), e);
    double error = 0.0;
    largest = 0.0;
    for (int v = 0; v < e.Mesh.NumberOfVertices(); ++v)
    {
      const Vec3& p = e.Mesh.Point(v);
      if (e.Mesh.IsBoundaryVertex(v))
      {
        continue;
      }
      const double s = std::atan2(p.y() / b, p.x() / a);
      const double d = a * a * std::sin(s) * std::sin(s) + b * b * std::cos(s) * std::cos(s);
      const double exact = -3.0 * a * b * (a * a - b * b) * std::sin(s) * std::cos(s) / (d * d * d);
      const Vec3 tangent = Vec3(-a * std::sin(s), b * std::cos(s), 0.0).normalized();
      const CurvatureField& f = e.Field();
      EXPECT_NEAR(f.MaxCurvature[v], a * b / std::pow(d, 1.5), 0.01 * a / (b * b));
      // The derivative is along the output direction: its sign follows it.
      const double along = f.MaxDirection[v].dot(tangent) > 0.0 ? 1.0 : -1.0;
      error = std::max(error, std::abs(along * f.MaxDerivative[v] - exact));
      largest = std::max(largest, std::abs(exact));
      EXPECT_NEAR(f.MinDerivative[v], 0.0, 1e-9);
    }
    return error;
  };
  double largest = 0.0;
  const double coarse = maxError(128, largest);
  EXPECT_LT(coarse, 0.05 * largest);
  const double fine = maxError(256, largest);
  EXPECT_LT(fine, coarse / 3.0); // second order: halving h divides the error by about 4
}

TEST(PrincipalCurvatures, InvariantUnderRigidMotions)
{
  MeshData data = Torus(40, 20);
  Estimate reference;
  Compute(data, reference);
  const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  Transform(data, rotation, Vec3(3.0, -1.0, 2.0));
  Estimate moved;
  Compute(data, moved);
  for (int v = 0; v < reference.Mesh.NumberOfVertices(); ++v)
  {
    const CurvatureField& f0 = reference.Field();
    const CurvatureField& f1 = moved.Field();
    ASSERT_NEAR(f0.MaxCurvature[v], f1.MaxCurvature[v], 1e-9);
    ASSERT_NEAR(f0.MinCurvature[v], f1.MinCurvature[v], 1e-9);
    ASSERT_LT(LineAngle(rotation * f0.MaxDirection[v], f1.MaxDirection[v]), 1e-5);
    // e t is invariant: the derivative flips with its direction.
    const double sign = (rotation * f0.MaxDirection[v]).dot(f1.MaxDirection[v]) > 0.0 ? 1.0 : -1.0;
    ASSERT_NEAR(sign * f0.MaxDerivative[v], f1.MaxDerivative[v], 1e-7);
  }
}

TEST(PrincipalCurvatures, TensorHasThePrincipalEigenpairs)
{
  Estimate e;
  Compute(Ellipsoid(3, 1.6, 1.2, 0.8), e);
  for (int v = 0; v < e.Mesh.NumberOfVertices(); ++v)
  {
    const CurvatureField& f = e.Field();
    const Eigen::Matrix3d t = e.Curvatures.Tensor(v);
    ASSERT_LT((t - t.transpose()).norm(), 1e-12);
    ASSERT_LT((t * e.Curvatures.Normal(v)).norm(), 1e-12);
    ASSERT_LT((t * f.MaxDirection[v] - f.MaxCurvature[v] * f.MaxDirection[v]).norm(), 1e-12);
    ASSERT_LT((t * f.MinDirection[v] - f.MinCurvature[v] * f.MinDirection[v]).norm(), 1e-12);
    ASSERT_GE(f.MaxCurvature[v], f.MinCurvature[v]);
    ASSERT_GT(f.MinCurvature[v], 0.0); // convex
  }
}

TEST(PrincipalCurvatures, NoisySphereIsUsableWithSmoothing)
{
  // Noise of 2 % of the edge length: the raw estimate is off by about 10 %,
  // a few smoothing passes bring the median back near 2 %.
  const double radius = 2.0;
  MeshData data = Icosphere(4, radius);
  const double edge = data.Build().MeanEdgeLength();
  AddNoise(data, 0.02 * edge, 3);
  std::vector<double> raw, smoothed;
  for (int smoothing : { 0, 2 })
  {
    Estimate e;
    Compute(data, e, smoothing);
    for (int v = 0; v < e.Mesh.NumberOfVertices(); ++v)
    {
      for (double k : { e.Field().MaxCurvature[v], e.Field().MinCurvature[v] })
      {
        (smoothing == 0 ? raw : smoothed).push_back(std::abs(k * radius - 1.0));
      }
    }
  }
  EXPECT_LT(Median(smoothed), 0.04);
  EXPECT_LT(Median(smoothed), 0.5 * Median(raw));
}

TEST(PrincipalCurvatures, FlatMeshesHaveZeroCurvature)
{
  for (const MeshData& data : { PlaneGrid(8, 2.0), Disk(5) })
  {
    Estimate e;
    Compute(data, e);
    for (int v = 0; v < e.Mesh.NumberOfVertices(); ++v)
    {
      ASSERT_EQ(e.Field().MaxCurvature[v], 0.0);
      ASSERT_EQ(e.Field().MinCurvature[v], 0.0);
      ASSERT_EQ(e.Field().MaxDerivative[v], 0.0);
    }
  }
}

TEST(PrincipalCurvatures, WithoutDerivativesTheyAreZero)
{
  MeshData data = EllipticCylinder(32, 8, 1.5, 0.75);
  Estimate e;
  e.Mesh = data.Build();
  e.Curvatures.SetComputeDerivatives(false);
  e.Curvatures.Compute(e.Mesh);
  for (int v = 0; v < e.Mesh.NumberOfVertices(); ++v)
  {
    ASSERT_EQ(e.Field().MaxDerivative[v], 0.0);
    ASSERT_GT(e.Field().MaxCurvature[v], 0.0);
  }
}

TEST(vtkPrincipalCurvatures, ArraysNamesAndPassThrough)
{
  vtkNew<vtkRAPFlowerSource> flower;
  flower->SetThetaResolution(24);
  flower->SetPhiResolution(48);
  vtkNew<vtkPrincipalCurvatures> filter;
  filter->SetInputConnection(flower->GetOutputPort());
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  vtkPointData* pd = out->GetPointData();
  const std::pair<const char*, int> expected[] = { { "MaxCurvature", 1 }, { "MinCurvature", 1 },
    { "MaxCurvatureDirection", 3 }, { "MinCurvatureDirection", 3 }, { "CurvatureTensor", 9 },
    { "MaxCurvatureDerivative", 1 }, { "MinCurvatureDerivative", 1 } };
  for (const auto& [name, components] : expected)
  {
    vtkDataArray* array = pd->GetArray(name);
    ASSERT_NE(array, nullptr) << name;
    EXPECT_EQ(array->GetNumberOfComponents(), components) << name;
    EXPECT_EQ(array->GetNumberOfTuples(), out->GetNumberOfPoints()) << name;
  }
  // The input's own arrays and cells pass through (quads stay quads).
  EXPECT_NE(pd->GetArray("PetalDirection"), nullptr);
  EXPECT_NE(pd->GetNormals(), nullptr);
  EXPECT_EQ(out->GetNumberOfPolys(), flower->GetOutput()->GetNumberOfPolys());

  // The tensor array agrees with the principal arrays.
  vtkDataArray* tensor = pd->GetArray("CurvatureTensor");
  vtkDataArray* kmax = pd->GetArray("MaxCurvature");
  vtkDataArray* tmax = pd->GetArray("MaxCurvatureDirection");
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    double t[9], d[3];
    tensor->GetTuple(p, t);
    tmax->GetTuple(p, d);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> m(t);
    const Vec3 dir(d[0], d[1], d[2]);
    ASSERT_LT((m * dir - kmax->GetTuple1(p) * dir).norm(), 1e-9);
  }

  filter->SetMaxCurvatureArrayName("K1");
  filter->SetTensorArrayName("ShapeOperator");
  filter->Update();
  EXPECT_NE(filter->GetOutput()->GetPointData()->GetArray("K1"), nullptr);
  EXPECT_NE(filter->GetOutput()->GetPointData()->GetArray("ShapeOperator"), nullptr);
  EXPECT_EQ(filter->GetOutput()->GetPointData()->GetArray("MaxCurvature"), nullptr);
}

TEST(vtkPrincipalCurvatures, OpenMeshesWork)
{
  const FilterRun run = RunFilter(ToPolyData(Cylinder(32, 6, 1.0, 2.0)));
  EXPECT_TRUE(run.Errors.empty()) << run.Errors;
  vtkDataArray* kmax = run.Output->GetPointData()->GetArray("MaxCurvature");
  ASSERT_NE(kmax, nullptr);
  for (vtkIdType p = 0; p < kmax->GetNumberOfTuples(); ++p)
  {
    EXPECT_NEAR(kmax->GetTuple1(p), 1.0, 0.02);
  }
}

TEST(vtkPrincipalCurvatures, NonManifoldMeshIsSplitIntoSheets)
{
  // Three triangles on one edge: the plane keeps its two, the fin becomes a
  // sheet of its own; the plane stays flat and every point has its tuple.
  MeshData data = PlaneGrid(2);
  data.Points.emplace_back(0.5, 0.5, 1.0);
  const Triangle& first = data.Triangles[0];
  data.Triangles.push_back({ first[0], first[2], static_cast<int>(data.Points.size()) - 1 });
  const FilterRun run = RunFilter(ToPolyData(data));
  EXPECT_TRUE(run.Errors.empty()) << run.Errors;
  EXPECT_NE(run.Warnings.find("split 1 non-manifold edge"), std::string::npos) << run.Warnings;
  ASSERT_EQ(run.Output->GetNumberOfPoints(), static_cast<vtkIdType>(data.Points.size()));
  vtkDataArray* kmax = run.Output->GetPointData()->GetArray("MaxCurvature");
  ASSERT_EQ(kmax->GetNumberOfTuples(), run.Output->GetNumberOfPoints());
  for (vtkIdType p = 0; p < 9; ++p) // the plane's points
  {
    EXPECT_NEAR(kmax->GetTuple1(p), 0.0, 1e-9) << p;
  }
}

TEST(vtkPrincipalCurvatures, NaNCoordinatesAreAnError)
{
  MeshData data = Icosphere(1);
  data.Points[3].y() = std::numeric_limits<double>::quiet_NaN();
  const FilterRun run = RunFilter(ToPolyData(data));
  EXPECT_NE(run.Errors.find("NaN"), std::string::npos) << run.Errors;
  EXPECT_EQ(run.Output->GetNumberOfPoints(), 0);
}

TEST(vtkPrincipalCurvatures, DegenerateTrianglesAreSkipped)
{
  // A zero-area triangle (repeated corner) and a collinear one on a sphere:
  // dropped with a warning, the rest stays exact.
  MeshData data = Icosphere(2, 1.0);
  data.Triangles.push_back({ 0, 0, 1 });
  data.Points.push_back(0.5 * (data.Points[0] + data.Points[1]));
  data.Triangles.push_back({ 0, 1, static_cast<int>(data.Points.size()) - 1 });
  const FilterRun run = RunFilter(ToPolyData(data));
  EXPECT_TRUE(run.Errors.empty()) << run.Errors;
  EXPECT_NE(run.Warnings.find("zero-area"), std::string::npos) << run.Warnings;
  vtkDataArray* kmin = run.Output->GetPointData()->GetArray("MinCurvature");
  ASSERT_NE(kmin, nullptr);
  for (vtkIdType p = 0; p + 1 < kmin->GetNumberOfTuples(); ++p)
  {
    EXPECT_NEAR(kmin->GetTuple1(p), 1.0, 1e-9);
  }
  // The extra point is used by no kept triangle: zeros, not NaN.
  EXPECT_EQ(kmin->GetTuple1(kmin->GetNumberOfTuples() - 1), 0.0);
}

TEST(vtkPrincipalCurvatures, InputsWithoutSurfaces)
{
  // No points: empty output, no error.
  vtkNew<vtkPolyData> empty;
  FilterRun run = RunFilter(empty);
  EXPECT_TRUE(run.Errors.empty()) << run.Errors;
  EXPECT_EQ(run.Output->GetNumberOfPoints(), 0);

  // Only lines: nothing to estimate curvature on, an error.
  vtkSmartPointer<vtkPolyData> lines = LineOnly();
  run = RunFilter(lines);
  EXPECT_NE(run.Errors.find("no polygons"), std::string::npos) << run.Errors;
  EXPECT_EQ(run.Output->GetNumberOfPoints(), 0);
}

TEST(PrincipalCurvatures, TopologyBuildAndOutputStorageGiveTheSameResults)
{
  // The filters run the core on a Topology build and write into their output
  // arrays: exactly the values of a Full build and Field().
  const MeshData data = Ellipsoid(3, 1.0, 0.7, 0.5);
  SurfaceMesh full, light;
  std::string error;
  ASSERT_TRUE(full.Build(data.Points, data.Triangles, error)) << error;
  ASSERT_TRUE(light.Build(data.Points, data.Triangles, error, SurfaceMesh::BuildLevel::Topology))
    << error;
  for (int smoothing : { 0, 2 })
  {
    PrincipalCurvatures reference, direct;
    reference.SetSmoothingIterations(smoothing);
    direct.SetSmoothingIterations(smoothing);
    reference.Compute(full);
    const int n = full.NumberOfVertices();
    std::vector<double> kmax(n), kmin(n), tmax(3 * n), tmin(3 * n), tensor(9 * n), emax(n),
      emin(n);
    CurvatureOutput out;
    out.MaxCurvature = kmax.data();
    out.MinCurvature = kmin.data();
    out.MaxDirection = tmax.data();
    out.MinDirection = tmin.data();
    out.Tensor = tensor.data();
    out.MaxDerivative = emax.data();
    out.MinDerivative = emin.data();
    direct.Compute(light, out);
    EXPECT_EQ(direct.Field().Size(), 0);
    const CurvatureField& f = reference.Field();
    for (int v = 0; v < n; ++v)
    {
      ASSERT_EQ(kmax[v], f.MaxCurvature[v]);
      ASSERT_EQ(kmin[v], f.MinCurvature[v]);
      ASSERT_EQ(emax[v], f.MaxDerivative[v]);
      ASSERT_EQ(emin[v], f.MinDerivative[v]);
      for (int c = 0; c < 3; ++c)
      {
        ASSERT_EQ(tmax[3 * v + c], f.MaxDirection[v][c]);
        ASSERT_EQ(tmin[3 * v + c], f.MinDirection[v][c]);
      }
      const Eigen::Matrix3d t = reference.Tensor(v);
      for (int c = 0; c < 9; ++c)
      {
        ASSERT_EQ(tensor[9 * v + c], t.data()[c]);
      }
    }
  }
}
