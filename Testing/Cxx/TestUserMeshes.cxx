// Meshes like users' data, which any VTK viewer shows, through
// vtkPrincipalCurvatures -> vtkCrestLines -> vtkTensorFieldPropagate: VTK's
// parametric surfaces (seams, poles, Boy's non-orientable surface), an arrow,
// a cylinder with 40-gon caps, triangle strips, a duplicate face, a fin on an
// edge, two cones touching at the tip, and 179-degree needles. Each must run,
// say in one line per stage what was repaired, keep one tuple per input point
// and cell, join its seams, and keep Poincare-Hopf exact where it is closed.
#include "rapMath.h"
#include "rapPolyData.h"
#include "rapTestMeshes.h"
#include "rapTestMessages.h"
#include "rapTestPolyData.h"
#include "vtkCrestLines.h"
#include "vtkPrincipalCurvatures.h"
#include "vtkTensorFieldPropagate.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

using rap::Vec3;
using rap::test::MessageLog;
using rap::test::ToPolyData;

namespace
{
constexpr double kPi = rap::Pi;
constexpr double kDegree = kPi / 180.0;

// What the three stages made of one input, and what each said.
struct StageRun
{
  vtkSmartPointer<vtkPolyData> Curvatures, Crests, Field;
  std::string Errors;
  std::string Warnings[3];
  int Flips = 0;
};

StageRun RunStages(vtkPolyData* input)
{
  vtkNew<vtkPrincipalCurvatures> curvatures;
  vtkNew<vtkCrestLines> crests;
  vtkNew<vtkTensorFieldPropagate> propagate;
  MessageLog logs[3] = { MessageLog(curvatures), MessageLog(crests), MessageLog(propagate) };
  curvatures->SetInputData(input);
  crests->SetInputConnection(curvatures->GetOutputPort());
  propagate->SetInputData(input);
  propagate->SetCurvesConnection(crests->GetOutputPort());
  propagate->Update();
  StageRun run;
  run.Curvatures = curvatures->GetOutput();
  run.Crests = crests->GetOutput();
  run.Field = propagate->GetOutput();
  for (int s = 0; s < 3; ++s)
  {
    run.Errors += logs[s].Errors;
    run.Warnings[s] = logs[s].Warnings;
  }
  run.Flips = propagate->GetNumberOfIntrinsicFlips();
  return run;
}

int Count(const std::string& text, const std::string& part)
{
  int n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1))
  {
    ++n;
  }
  return n;
}

Vec3 Tuple3(vtkDataArray* array, vtkIdType i)
{
  Vec3 v;
  array->GetTuple(i, v.data());
  return v;
}

// The repaired mesh as the filters see it.
rap::PolyDataMesh Repaired(vtkPolyData* input)
{
  rap::PolyDataMesh mesh;
  std::string error;
  EXPECT_TRUE(mesh.Build(
    input, error, rap::SurfaceMesh::BuildLevel::Topology, rap::PolyDataMesh::Repair::Full))
    << error;
  return mesh;
}

int IndexSum(vtkPolyData* field, vtkIdType firstCell = 0, vtkIdType endCell = -1)
{
  vtkDataArray* index = field->GetCellData()->GetArray("SingularityIndex");
  endCell = endCell < 0 ? index->GetNumberOfTuples() : endCell;
  int sum = 0;
  for (vtkIdType c = firstCell; c < endCell; ++c)
  {
    sum += static_cast<int>(index->GetTuple1(c));
  }
  return sum;
}

// Every stage ran, each said what it repaired in one line (containing each
// of `repairs`), and the outputs keep one tuple per input point and cell.
void ExpectSound(const StageRun& run, vtkPolyData* input, const std::vector<std::string>& repairs)
{
  ASSERT_TRUE(run.Errors.empty()) << run.Errors;
  for (const std::string& w : run.Warnings)
  {
    EXPECT_EQ(Count(w, "repaired the mesh"), repairs.empty() ? 0 : 1) << w;
    for (const std::string& part : repairs)
    {
      EXPECT_NE(w.find(part), std::string::npos) << "'" << part << "' not in: " << w;
    }
  }
  const vtkIdType np = input->GetNumberOfPoints();
  ASSERT_EQ(run.Field->GetNumberOfPoints(), np);
  ASSERT_EQ(run.Curvatures->GetNumberOfPoints(), np);
  for (const char* name : { "FieldDirection", "FieldTensor", "FieldMagnitude" })
  {
    ASSERT_EQ(run.Field->GetPointData()->GetArray(name)->GetNumberOfTuples(), np) << name;
  }
  for (const char* name : { "MaxCurvature", "MinCurvatureDirection", "CurvatureTensor" })
  {
    ASSERT_EQ(run.Curvatures->GetPointData()->GetArray(name)->GetNumberOfTuples(), np) << name;
  }
  EXPECT_EQ(run.Field->GetCellData()->GetArray("SingularityIndex")->GetNumberOfTuples(),
    input->GetNumberOfCells());
  // Crest points name the input points of their edge: p = (1 - w) a + w b.
  vtkDataArray* edge = run.Crests->GetPointData()->GetArray("SurfaceEdge");
  vtkDataArray* weight = run.Crests->GetPointData()->GetArray("SurfaceEdgeWeight");
  for (vtkIdType i = 0; i < run.Crests->GetNumberOfPoints(); ++i)
  {
    const vtkIdType a = static_cast<vtkIdType>(edge->GetComponent(i, 0));
    const vtkIdType b = static_cast<vtkIdType>(edge->GetComponent(i, 1));
    ASSERT_TRUE(a >= 0 && a < np && b >= 0 && b < np) << i;
    Vec3 pa, pb, x;
    input->GetPoint(a, pa.data());
    input->GetPoint(b, pb.data());
    run.Crests->GetPoint(i, x.data());
    const double w = weight->GetTuple1(i);
    EXPECT_LT((x - ((1.0 - w) * pa + w * pb)).norm(), 1e-6) << i;
  }
  const rap::PolyDataMesh mesh = Repaired(input);
  vtkDataArray* direction = run.Field->GetPointData()->GetArray("FieldDirection");
  for (vtkIdType p = 0; p < np; ++p)
  {
    const double length = Tuple3(direction, p).norm();
    EXPECT_NEAR(length, mesh.VertexOfPoint(p) >= 0 ? 1.0 : 0.0, 1e-9) << p;
  }
}

// Poincare-Hopf on a repaired closed surface: the indices (units of 1/2)
// sum to twice the Euler characteristic.
void ExpectPoincareHopf(const StageRun& run, vtkPolyData* input, int euler)
{
  const rap::PolyDataMesh mesh = Repaired(input);
  ASSERT_EQ(mesh.Mesh.NumberOfBoundaryEdges(), 0);
  EXPECT_EQ(mesh.Mesh.EulerCharacteristic(), euler);
  EXPECT_EQ(IndexSum(run.Field), 2 * euler);
}

// Pairs of input points at the same place (the seams that welding joins).
std::vector<std::pair<vtkIdType, vtkIdType>> CoincidentPoints(vtkPolyData* input)
{
  std::map<std::array<long long, 3>, vtkIdType> first;
  std::vector<std::pair<vtkIdType, vtkIdType>> pairs;
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    Vec3 x;
    input->GetPoint(p, x.data());
    const std::array<long long, 3> key = { std::llround(x.x() * 1e6), std::llround(x.y() * 1e6),
      std::llround(x.z() * 1e6) };
    auto it = first.emplace(key, p);
    if (!it.second)
    {
      pairs.emplace_back(it.first->second, p);
    }
  }
  return pairs;
}

// The seams are joined: coincident points get one value, and the field turns
// no faster across the edges at seam points than elsewhere.
void ExpectContinuousAcrossSeams(const StageRun& run, vtkPolyData* input)
{
  const auto pairs = CoincidentPoints(input);
  ASSERT_FALSE(pairs.empty());
  vtkDataArray* direction = run.Field->GetPointData()->GetArray("FieldDirection");
  vtkDataArray* kmax = run.Curvatures->GetPointData()->GetArray("MaxCurvature");
  std::vector<char> seam(input->GetNumberOfPoints(), 0);
  for (const auto& pair : pairs)
  {
    EXPECT_EQ(Tuple3(direction, pair.first), Tuple3(direction, pair.second));
    EXPECT_EQ(kmax->GetTuple1(pair.first), kmax->GetTuple1(pair.second));
    seam[pair.first] = seam[pair.second] = 1;
  }
  std::vector<double> all, across;
  rap::test::ForEachCellEdge(input, [&](vtkIdType a, vtkIdType b) {
    const Vec3 da = Tuple3(direction, a), db = Tuple3(direction, b);
    if (a == b || da.norm() == 0.0 || db.norm() == 0.0)
    {
      return;
    }
    const double angle = std::acos(std::min(1.0, std::abs(da.dot(db)))) / kDegree;
    all.push_back(angle);
    if (seam[a] != seam[b])
    {
      across.push_back(angle);
    }
  });
  ASSERT_FALSE(across.empty());
  std::sort(all.begin(), all.end());
  std::sort(across.begin(), across.end());
  EXPECT_LT(across[across.size() / 2], 2.0 * all[all.size() / 2] + 1.0);
}

// A loop of points as one polyline cell.
vtkSmartPointer<vtkPolyData> Polyline(const std::vector<Vec3>& points)
{
  vtkNew<vtkPoints> p;
  vtkNew<vtkCellArray> cells;
  cells->InsertNextCell(static_cast<vtkIdType>(points.size()));
  for (const Vec3& x : points)
  {
    cells->InsertCellPoint(p->InsertNextPoint(x.data()));
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(p);
  data->SetLines(cells);
  return data;
}
}

TEST(UserMeshes, ParametricSurfacesWeldTheirSeamsAndPoles)
{
  const std::pair<const char*, int> surfaces[] = { { "Ellipsoid", 2 }, { "Torus", 0 },
    { "SuperEllipsoid", 2 } };
  for (const auto& surface : surfaces)
  {
    SCOPED_TRACE(surface.first);
    auto input = rap::test::ParametricSurface(surface.first);
    const StageRun run = RunStages(input);
    ExpectSound(run, input, { "welded", "zero-area" });
    ExpectPoincareHopf(run, input, surface.second);
    ExpectContinuousAcrossSeams(run, input);
  }
  // VTK's default ellipsoid is the unit sphere: curvature 1 everywhere, the
  // seams and poles included, once they are welded.
  auto sphere = rap::test::ParametricSurface("Ellipsoid");
  const StageRun run = RunStages(sphere);
  const rap::PolyDataMesh mesh = Repaired(sphere);
  for (const char* name : { "MaxCurvature", "MinCurvature" })
  {
    vtkDataArray* k = run.Curvatures->GetPointData()->GetArray(name);
    for (vtkIdType p = 0; p < sphere->GetNumberOfPoints(); ++p)
    {
      EXPECT_NEAR(std::abs(k->GetTuple1(p)), 1.0, 0.05) << name << " " << p;
    }
  }
}

TEST(UserMeshes, BoysSurfaceIsCutWhereItCannotBeOriented)
{
  auto boy = rap::test::ParametricSurface("Boy");
  const StageRun run = RunStages(boy);
  ExpectSound(run, boy, { "welded", "cannot be oriented" });
  EXPECT_GT(run.Crests->GetNumberOfLines(), 0);
}

TEST(UserMeshes, ArrowsAndCappedCylindersAreClosedSurfaces)
{
  auto arrow = rap::test::ArrowSurface();
  StageRun run = RunStages(arrow);
  ExpectSound(run, arrow, { "welded" });
  ExpectPoincareHopf(run, arrow, Repaired(arrow).Mesh.EulerCharacteristic());
  EXPECT_GT(Repaired(arrow).Mesh.EulerCharacteristic(), 0);

  // The 40-gon caps are fanned into needles of up to 171 degrees: the
  // operator flips them.
  auto cylinder = rap::test::CappedCylinder(40);
  run = RunStages(cylinder);
  ExpectSound(run, cylinder, { "welded 80 seam points" });
  ExpectPoincareHopf(run, cylinder, 2);
  EXPECT_GT(run.Flips, 40);
}

TEST(UserMeshes, TriangleStripsNeedNoRepair)
{
  auto strips = rap::test::StrippedSphere();
  ASSERT_GT(strips->GetNumberOfStrips(), 0);
  ASSERT_EQ(strips->GetNumberOfPolys(), 0);
  const StageRun run = RunStages(strips);
  ExpectSound(run, strips, {});
  ExpectPoincareHopf(run, strips, 2);
}

TEST(UserMeshes, OnlyTheDiagonalsInsideQuadsAreNotSurfaceEdges)
{
  // Strips and polygon fans: every edge is an edge of the surface.
  const rap::PolyDataMesh strips = Repaired(rap::test::StrippedSphere());
  const std::vector<char> none = strips.QuadDiagonals();
  EXPECT_EQ(std::count(none.begin(), none.end(), 1), 0);
  const rap::PolyDataMesh fans = Repaired(rap::test::CappedCylinder(12));
  const std::vector<char> quadsOnly = fans.QuadDiagonals();
  EXPECT_EQ(std::count(quadsOnly.begin(), quadsOnly.end(), 1), 12); // the 12 side quads
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(4, 3);
  plane->Update();
  const rap::PolyDataMesh quads = Repaired(plane->GetOutput());
  const std::vector<char> diagonals = quads.QuadDiagonals();
  EXPECT_EQ(std::count(diagonals.begin(), diagonals.end(), 1), 12);
  for (int e = 0; e < quads.Mesh.NumberOfEdges(); ++e)
  {
    // A diagonal is never axis-aligned on the plane's grid.
    const int h = quads.Mesh.EdgeHalfEdgeOf(e);
    const Vec3 d = quads.Mesh.Point(quads.Mesh.To(h)) - quads.Mesh.Point(quads.Mesh.From(h));
    const bool axisAligned = std::abs(d.x()) < 1e-12 || std::abs(d.y()) < 1e-12;
    EXPECT_EQ(diagonals[e] != 0, !axisAligned) << e;
  }
}

TEST(UserMeshes, DuplicateFacesAreDropped)
{
  rap::test::MeshData sphere = rap::test::Icosphere(3);
  sphere.Triangles.push_back(sphere.Triangles[17]);
  auto input = ToPolyData(sphere);
  const StageRun run = RunStages(input);
  ExpectSound(run, input, { "dropped 1 duplicate face" });
  ExpectPoincareHopf(run, input, 2);
  EXPECT_EQ(run.Field->GetCellData()->GetArray("SingularityIndex")->GetTuple1(1280), 0);
}

TEST(UserMeshes, AFinOnASphereBecomesASheetOfItsOwn)
{
  const rap::test::MeshData data = rap::test::SphereWithFin(3);
  auto input = ToPolyData(data);
  const StageRun run = RunStages(input);
  ExpectSound(run, input, { "split 1 non-manifold edge", "split 2 points" });
  // The sphere's own cells still sum to its Euler characteristic.
  EXPECT_EQ(IndexSum(run.Field, 0, 1280), 4);
}

TEST(UserMeshes, ConesTouchingAtTheTipBecomeTwoClosedSurfaces)
{
  auto input = ToPolyData(rap::test::ConesTouchingAtTheTip(24));
  const StageRun run = RunStages(input);
  ExpectSound(run, input, { "split 1 point into one vertex per sheet" });
  ExpectPoincareHopf(run, input, 4);
}

TEST(UserMeshes, NeedlesGiveTheFieldOfTheWellShapedMesh)
{
  // The same equator polyline on a sphere and on the sphere with a
  // 179.6-degree needle in every triangle (1-to-3 splits).
  const rap::test::MeshData good = rap::test::Icosphere(3);
  std::vector<Vec3> equator;
  for (int k = 0; k <= 90; ++k)
  {
    const double t = 2.0 * kPi * k / 90;
    equator.emplace_back(std::cos(t), std::sin(t), 0.0);
  }
  auto curve = Polyline(equator);
  std::vector<vtkSmartPointer<vtkPolyData>> fields;
  std::vector<int> flips;
  for (const rap::test::MeshData& data : { good, rap::test::Slivers(good) })
  {
    vtkNew<vtkTensorFieldPropagate> propagate;
    MessageLog log(propagate);
    propagate->SetInputData(ToPolyData(data));
    propagate->SetCurvesData(curve);
    propagate->SetCurveTolerance(0.05);
    propagate->Update();
    EXPECT_TRUE(log.Errors.empty()) << log.Errors;
    fields.push_back(propagate->GetOutput());
    flips.push_back(propagate->GetNumberOfIntrinsicFlips());
  }
  EXPECT_EQ(flips[0], 0);
  EXPECT_GT(flips[1], 500);
  std::vector<double> angles;
  vtkDataArray* a = fields[0]->GetPointData()->GetArray("FieldDirection");
  vtkDataArray* b = fields[1]->GetPointData()->GetArray("FieldDirection");
  for (vtkIdType p = 0; p < static_cast<vtkIdType>(good.Points.size()); ++p)
  {
    angles.push_back(std::acos(std::min(1.0, std::abs(Tuple3(a, p).dot(Tuple3(b, p))))) / kDegree);
  }
  std::sort(angles.begin(), angles.end());
  EXPECT_LT(angles[angles.size() / 2], 2.0);
  EXPECT_EQ(IndexSum(fields[1]), 4);

  // Needles next to spikes (a noisy scan, whose own cotangent Laplacian is
  // indefinite) through the whole pipeline.
  auto scan = ToPolyData(rap::test::Slivers(rap::test::Icosphere(3), 0.002, 1, 0.5));
  const StageRun run = RunStages(scan);
  ExpectSound(run, scan, {});
  EXPECT_GT(run.Flips, 500);
  ExpectPoincareHopf(run, scan, 2);
}
