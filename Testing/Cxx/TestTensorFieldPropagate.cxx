// vtkTensorFieldPropagate: curves on port 1, vector and tensor arrays, output
// arrays, invariances in a VTK pipeline, and every kind of bad input.
#include "rapCurveSnap.h"
#include "rapMath.h"
#include "rapPolyData.h"
#include "rapTestChain.h"
#include "rapTestMeshes.h"
#include "rapTestMessages.h"
#include "rapTestPolyData.h"
#include "rapTestShapes.h"
#include "vtkCrestLines.h"
#include "vtkRAPFlowerSource.h"
#include "vtkTensorFieldPropagate.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

using rap::Vec3;
using rap::test::ToPolyData;

namespace
{
constexpr double kPi = rap::Pi;
constexpr double kDegree = kPi / 180.0;

vtkSmartPointer<vtkPolyData> Polylines(const std::vector<std::vector<Vec3>>& lines)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIntArray> type; // as vtkCrestLines labels its lines
  type->SetName("CrestType");
  for (const auto& line : lines)
  {
    cells->InsertNextCell(static_cast<vtkIdType>(line.size()));
    for (const Vec3& p : line)
    {
      cells->InsertCellPoint(points->InsertNextPoint(p.data()));
    }
    type->InsertNextValue(1);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetLines(cells);
  data->GetCellData()->AddArray(type);
  return data;
}

Vec3 Tuple3(vtkDataArray* array, vtkIdType i)
{
  Vec3 v;
  array->GetTuple(i, v.data());
  return v;
}

double FieldAngle(const Vec3& a, const Vec3& b, int symmetry)
{
  const double period = 2.0 * kPi / symmetry;
  const double angle = std::fmod(std::atan2(a.cross(b).norm(), a.dot(b)), period);
  return std::min(angle, period - angle);
}

int IndexSum(vtkPolyData* output)
{
  vtkDataArray* index = output->GetCellData()->GetArray("SingularityIndex");
  int sum = 0;
  for (vtkIdType c = 0; c < index->GetNumberOfTuples(); ++c)
  {
    sum += static_cast<int>(index->GetTuple1(c));
  }
  return sum;
}

// A plane with a straight polyline at 30 degrees through its middle.
const Vec3 kLine(std::cos(30 * kDegree), std::sin(30 * kDegree), 0.0);
vtkSmartPointer<vtkPolyData> LineAcrossThePlane()
{
  return Polylines({ { Vec3(0.5, 0.5, 0) - 0.5 * kLine, Vec3(0.5, 0.5, 0) + 0.5 * kLine } });
}
}

TEST(TensorFieldPropagate, CurvesOnPort1GiveAUniformFieldOnAPlane)
{
  auto plane = ToPolyData(rap::test::PlaneGrid(20));
  vtkNew<vtkFloatArray> other; // passes through
  other->SetName("Temperature");
  other->SetNumberOfTuples(plane->GetNumberOfPoints());
  other->FillValue(3.0f);
  plane->GetPointData()->AddArray(other);
  vtkNew<vtkTensorFieldPropagate> propagate;
  propagate->SetInputData(plane);
  propagate->SetCurvesData(LineAcrossThePlane());
  propagate->Update();
  vtkPolyData* out = propagate->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), plane->GetNumberOfPoints());
  EXPECT_GT(propagate->GetNumberOfConstrainedPoints(), 12);
  vtkDataArray* tensor = out->GetPointData()->GetArray("FieldTensor");
  vtkDataArray* direction = out->GetPointData()->GetArray("FieldDirection");
  vtkDataArray* magnitude = out->GetPointData()->GetArray("FieldMagnitude");
  vtkDataArray* index = out->GetCellData()->GetArray("SingularityIndex");
  ASSERT_TRUE(tensor && direction && magnitude && index);
  EXPECT_EQ(tensor->GetNumberOfComponents(), 9);
  EXPECT_EQ(direction->GetNumberOfComponents(), 3);
  EXPECT_EQ(magnitude->GetNumberOfComponents(), 1);
  EXPECT_EQ(index->GetNumberOfTuples(), plane->GetNumberOfCells());
  EXPECT_NE(out->GetPointData()->GetArray("Temperature"), nullptr);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    EXPECT_LT(FieldAngle(Tuple3(direction, i), kLine, 2), 0.1 * kDegree);
    EXPECT_NEAR(Tuple3(direction, i).norm(), 1.0, 1e-12);
    // |z| (d d^T - e e^T) with d = kLine, e = n x d.
    const Vec3 e = Vec3::UnitZ().cross(kLine);
    const Eigen::Matrix3d expected = kLine * kLine.transpose() - e * e.transpose();
    double t[9];
    tensor->GetTuple(i, t);
    EXPECT_LT(
      (Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(t) - expected).norm(), 1e-9);
    EXPECT_NEAR(magnitude->GetTuple1(i), 1.0, 1e-9);
  }
  EXPECT_EQ(IndexSum(out), 0);
}

TEST(TensorFieldPropagate, SphereWithAnEquatorPolyline)
{
  auto sphere = ToPolyData(rap::test::Icosphere(3));
  std::vector<Vec3> equator;
  for (int k = 0; k <= 60; ++k)
  {
    equator.emplace_back(std::cos(2 * kPi * k / 60), std::sin(2 * kPi * k / 60), 0.0);
  }
  for (int n : { 1, 2, 4 })
  {
    vtkNew<vtkTensorFieldPropagate> propagate;
    propagate->SetSymmetry(n);
    propagate->SetInputData(sphere);
    propagate->SetCurvesData(Polylines({ equator }));
    propagate->Update();
    vtkPolyData* out = propagate->GetOutput();
    ASSERT_GT(out->GetNumberOfPoints(), 0);
    EXPECT_EQ(IndexSum(out), 2 * n);
    vtkDataArray* direction = out->GetPointData()->GetArray("FieldDirection");
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double p[3];
      out->GetPoint(i, p);
      if (std::abs(p[2]) < 0.1)
      {
        EXPECT_LT(FieldAngle(Tuple3(direction, i), Vec3(-p[1], p[0], 0.0), n), 2.0 * kDegree);
      }
    }
  }
}

TEST(TensorFieldPropagate, CrestLinesAreLocatedByTheirArraysAsASearchWouldPutThem)
{
  // vtkCrestLines' points say which mesh edge they lie on (SurfaceEdge,
  // SurfaceEdgeWeight); propagate then puts each segment on the face that
  // holds it without a search. The same curves without those arrays (a
  // user's polylines) are searched for: on a surface that does not nearly
  // touch itself, the constraints and the field are exactly the same.
  vtkNew<vtkRAPFlowerSource> flower;
  flower->SetThetaResolution(48);
  flower->SetPhiResolution(96);
  vtkNew<vtkCrestLines> crests;
  crests->SetInputConnection(flower->GetOutputPort());
  crests->Update();
  vtkPolyData* located = crests->GetOutput();
  ASSERT_GT(located->GetNumberOfLines(), 4);

  rap::PolyDataMesh mesh;
  std::string error;
  ASSERT_TRUE(mesh.Build(flower->GetOutput(), error, rap::SurfaceMesh::BuildLevel::Full,
    rap::PolyDataMesh::Repair::Full))
    << error;
  const std::vector<rap::MeshLocation> locations =
    rap::ReadCurveLocations(located, mesh, "SurfaceEdge", "SurfaceEdgeWeight");
  ASSERT_EQ(static_cast<vtkIdType>(locations.size()), located->GetNumberOfPoints());
  const rap::CurveSnap snap(mesh.Mesh);
  for (vtkIdType p = 0; p < located->GetNumberOfPoints(); ++p)
  {
    ASSERT_TRUE(locations[p].IsKnown()) << p;
    Vec3 x;
    located->GetPoint(p, x.data());
    EXPECT_LT((snap.LocationPoint(locations[p]) - x).norm(), 1e-12) << p;
  }
  // Curves moved off the mesh, or named arrays that do not exist: no locations.
  EXPECT_TRUE(rap::ReadCurveLocations(located, mesh, "NoSuchArray", "SurfaceEdgeWeight").empty());
  vtkNew<vtkPolyData> moved;
  moved->DeepCopy(located);
  for (vtkIdType p = 0; p < moved->GetNumberOfPoints(); ++p)
  {
    double x[3];
    moved->GetPoint(p, x);
    x[2] += 1e-3 * mesh.Mesh.MeanEdgeLength();
    moved->GetPoints()->SetPoint(p, x);
  }
  for (const rap::MeshLocation& l :
    rap::ReadCurveLocations(moved, mesh, "SurfaceEdge", "SurfaceEdgeWeight"))
  {
    EXPECT_FALSE(l.IsKnown());
  }

  vtkNew<vtkPolyData> plain;
  plain->ShallowCopy(located);
  plain->GetPointData()->Initialize();
  vtkSmartPointer<vtkPolyData> fields[2];
  vtkIdType constrained[2];
  for (int k = 0; k < 2; ++k)
  {
    vtkNew<vtkTensorFieldPropagate> propagate;
    propagate->SetInputConnection(flower->GetOutputPort());
    propagate->SetCurvesData(k == 0 ? located : plain.Get());
    propagate->Update();
    fields[k] = propagate->GetOutput();
    constrained[k] = propagate->GetNumberOfConstrainedPoints();
  }
  EXPECT_GT(constrained[0], 50);
  EXPECT_EQ(constrained[0], constrained[1]);
  vtkDataArray* a = fields[0]->GetPointData()->GetArray("FieldTensor");
  vtkDataArray* b = fields[1]->GetPointData()->GetArray("FieldTensor");
  ASSERT_TRUE(a && b);
  double largest = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 9; ++c)
    {
      largest = std::max(largest, std::abs(a->GetComponent(i, c) - b->GetComponent(i, c)));
    }
  }
  EXPECT_LT(largest, 1e-9);
}

TEST(TensorFieldPropagate, QuadIndicesAreTheSumsOfTheirTriangles)
{
  vtkNew<vtkRAPFlowerSource> flower; // quads and triangle fans, genus 0
  flower->SetThetaResolution(24);
  flower->SetPhiResolution(48);
  for (int n : { 2, 4 })
  {
    vtkNew<vtkTensorFieldPropagate> propagate;
    propagate->SetSymmetry(n);
    propagate->SetInputConnection(flower->GetOutputPort());
    propagate->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "PetalDirection");
    propagate->Update();
    vtkPolyData* out = propagate->GetOutput();
    ASSERT_EQ(out->GetNumberOfCells(), flower->GetOutput()->GetNumberOfCells());
    EXPECT_EQ(IndexSum(out), 2 * n); // Poincare-Hopf, chi = 2
    EXPECT_NE(out->GetCellData()->GetArray("RAPCornerCoordinates"), nullptr);
  }
}

TEST(TensorFieldPropagate, FloatAndDoublePointsGiveTheSameField)
{
  // The same values as float and as double points (copied through VTK: GCC
  // 12's -O2 vectoriser can drop a double -> float -> double round trip).
  auto single = ToPolyData(rap::test::Ellipsoid(3, 1.0, 0.8, 0.6), true);
  auto twice = vtkSmartPointer<vtkPolyData>::New();
  twice->SetPolys(single->GetPolys());
  vtkNew<vtkPoints> doubles;
  doubles->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < single->GetNumberOfPoints(); ++i)
  {
    doubles->InsertNextPoint(single->GetPoint(i));
  }
  twice->SetPoints(doubles);
  std::vector<Vec3> curve;
  for (int k = 0; k <= 40; ++k)
  {
    curve.emplace_back(std::cos(kPi * k / 40), 0.8 * std::sin(kPi * k / 40), 0.0);
  }
  vtkSmartPointer<vtkPolyData> outputs[2];
  for (int precision = 0; precision < 2; ++precision)
  {
    vtkNew<vtkTensorFieldPropagate> propagate;
    propagate->SetInputData(precision == 0 ? single : twice);
    propagate->SetCurvesData(Polylines({ curve }));
    propagate->Update();
    outputs[precision] = propagate->GetOutput();
  }
  ASSERT_GT(outputs[0]->GetNumberOfPoints(), 0);
  EXPECT_EQ(outputs[0]->GetPoints()->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(outputs[1]->GetPoints()->GetDataType(), VTK_DOUBLE);
  for (const char* name : { "FieldTensor", "FieldDirection", "FieldMagnitude" })
  {
    vtkDataArray* a = outputs[0]->GetPointData()->GetArray(name);
    vtkDataArray* b = outputs[1]->GetPointData()->GetArray(name);
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    {
      EXPECT_NEAR(a->GetComponent(i / a->GetNumberOfComponents(), i % a->GetNumberOfComponents()),
        b->GetComponent(i / b->GetNumberOfComponents(), i % b->GetNumberOfComponents()), 1e-12);
    }
  }
}

TEST(TensorFieldPropagate, RotatingAndTranslatingRotatesTheField)
{
  auto mesh = ToPolyData(rap::test::Ellipsoid(3, 1.0, 0.7, 0.5));
  // Two curves on the ellipsoid: half its equator and part of a tilted section.
  std::vector<Vec3> equator, section;
  for (int k = 0; k <= 40; ++k)
  {
    const double t = kPi * k / 40;
    equator.emplace_back(std::cos(t), 0.7 * std::sin(t), 0.0);
    const double s = 1.5 * t, r = std::sqrt(1.0 - 0.09);
    section.emplace_back(0.3, 0.7 * r * std::cos(s), 0.5 * r * std::sin(s));
  }
  auto curves = Polylines({ equator, section });
  vtkNew<vtkTransform> transform;
  transform->Translate(2.0, -1.0, 3.0);
  transform->RotateWXYZ(37.0, 0.3, -0.5, 0.8);
  vtkNew<vtkTransformPolyDataFilter> movedMesh, movedCurves;
  movedMesh->SetInputData(mesh);
  movedMesh->SetTransform(transform);
  movedMesh->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  movedCurves->SetInputData(curves);
  movedCurves->SetTransform(transform);
  movedCurves->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  Eigen::Matrix3d rotation;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      rotation(r, c) = transform->GetMatrix()->GetElement(r, c);
    }
  }
  for (int n : { 1, 2, 4 })
  {
    vtkNew<vtkTensorFieldPropagate> a, b;
    for (vtkTensorFieldPropagate* p : { a.Get(), b.Get() })
    {
      p->SetSymmetry(n);
    }
    a->SetInputData(mesh);
    a->SetCurvesData(curves);
    b->SetInputConnection(movedMesh->GetOutputPort());
    b->SetCurvesConnection(movedCurves->GetOutputPort());
    a->Update();
    b->Update();
    vtkDataArray* da = a->GetOutput()->GetPointData()->GetArray("FieldDirection");
    vtkDataArray* db = b->GetOutput()->GetPointData()->GetArray("FieldDirection");
    vtkDataArray* ta = a->GetOutput()->GetPointData()->GetArray("FieldTensor");
    vtkDataArray* tb = b->GetOutput()->GetPointData()->GetArray("FieldTensor");
    ASSERT_TRUE(da && db && ta && tb);
    for (vtkIdType i = 0; i < da->GetNumberOfTuples(); ++i)
    {
      EXPECT_LT((rotation * Tuple3(da, i) - Tuple3(db, i)).norm(), 1e-6);
      double x[9], y[9];
      ta->GetTuple(i, x);
      tb->GetTuple(i, y);
      using RowMajor = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
      const Eigen::Matrix3d expected = rotation * Eigen::Map<RowMajor>(x) * rotation.transpose();
      EXPECT_LT((expected - Eigen::Map<RowMajor>(y)).cwiseAbs().maxCoeff(), 1e-6);
    }
  }
}

TEST(TensorFieldPropagate, StressTensorArrayGivesTheAnalyticPrincipalDirection)
{
  // A tilted plate with a 3D stress: s = R diag-free in-plane part R^T plus
  // out-of-plane components that the projection removes.
  auto plate = ToPolyData(rap::test::PlaneGrid(12, 2.0));
  const Vec3 u = Vec3(1.0, 0.0, 1.0).normalized(), w(0.0, 1.0, 0.0), normal = u.cross(w);
  vtkNew<vtkDoubleArray> stress6, stress9;
  stress6->SetName("Stress6");
  stress6->SetNumberOfComponents(6);
  stress9->SetName("Stress9");
  stress9->SetNumberOfComponents(9);
  std::vector<Vec3> major;
  for (vtkIdType i = 0; i < plate->GetNumberOfPoints(); ++i)
  {
    double p[3];
    plate->GetPoint(i, p);
    const double x = p[0] - 1.0, y = p[1] - 1.0;
    const Vec3 q = x * u + y * w;
    plate->GetPoints()->SetPoint(i, q.data());
    const double sxx = 2.0 + x * y, syy = -1.0 + 0.5 * x, sxy = 0.8 * x - 0.3 * y;
    Eigen::Matrix3d s = sxx * u * u.transpose() + syy * w * w.transpose() +
      sxy * (u * w.transpose() + w * u.transpose()) + 7.0 * normal * normal.transpose() -
      3.0 * (w * normal.transpose() + normal * w.transpose());
    stress6->InsertNextTuple6(s(0, 0), s(1, 1), s(2, 2), s(0, 1), s(1, 2), s(0, 2));
    stress9->InsertNextTuple(s.data()); // symmetric: order does not matter
    const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
    major.push_back(std::cos(angle) * u + std::sin(angle) * w);
  }
  plate->GetPointData()->AddArray(stress6);
  plate->GetPointData()->AddArray(stress9);
  for (const char* name : { "Stress6", "Stress9" })
  {
    vtkNew<vtkTensorFieldPropagate> propagate;
    propagate->SetInputData(plate);
    propagate->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name);
    propagate->SetSmoothingWeight(0.0);
    propagate->Update();
    vtkDataArray* direction = propagate->GetOutput()->GetPointData()->GetArray("FieldDirection");
    ASSERT_NE(direction, nullptr) << name;
    for (vtkIdType i = 0; i < plate->GetNumberOfPoints(); ++i)
    {
      EXPECT_LT(FieldAngle(Tuple3(direction, i), major[i], 2), 1e-7 * kDegree) << name;
    }
  }
  // With a mask: hard where it says, smooth elsewhere, still close.
  vtkNew<vtkIntArray> fixed;
  fixed->SetName("Fixed");
  for (vtkIdType i = 0; i < plate->GetNumberOfPoints(); ++i)
  {
    fixed->InsertNextValue(i % 5 == 0 ? 1 : 0);
  }
  plate->GetPointData()->AddArray(fixed);
  vtkNew<vtkTensorFieldPropagate> masked;
  masked->SetInputData(plate);
  masked->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Stress6");
  masked->SetConstraintMaskArrayName("Fixed");
  masked->SoftGuidanceOff();
  masked->Update();
  vtkDataArray* direction = masked->GetOutput()->GetPointData()->GetArray("FieldDirection");
  ASSERT_NE(direction, nullptr);
  EXPECT_EQ(masked->GetNumberOfConstrainedPoints(), (plate->GetNumberOfPoints() + 4) / 5);
  for (vtkIdType i = 0; i < plate->GetNumberOfPoints(); i += 5)
  {
    EXPECT_LT(FieldAngle(Tuple3(direction, i), major[i], 2), 1e-7 * kDegree);
  }
}

TEST(TensorFieldPropagate, VectorsKeepTheirSignAndCrossesIgnoreQuarterTurns)
{
  auto disk = ToPolyData(rap::test::Disk(8));
  vtkNew<vtkDoubleArray> vectors, turned;
  vectors->SetName("Flow");
  vectors->SetNumberOfComponents(3);
  turned->SetName("Turned");
  turned->SetNumberOfComponents(3);
  vtkNew<vtkIntArray> rim;
  rim->SetName("Rim");
  for (vtkIdType i = 0; i < disk->GetNumberOfPoints(); ++i)
  {
    double p[3];
    disk->GetPoint(i, p);
    const Vec3 v(1.0 + p[1], 0.4 * p[0] - 0.2, 0.0);
    vectors->InsertNextTuple(v.data());
    turned->InsertNextTuple(Vec3(Vec3::UnitZ().cross(v)).data());
    rim->InsertNextValue(std::hypot(p[0], p[1]) > 0.99 ? 1 : 0);
  }
  disk->GetPointData()->AddArray(vectors);
  disk->GetPointData()->AddArray(turned);
  disk->GetPointData()->AddArray(rim);

  vtkNew<vtkTensorFieldPropagate> vector;
  vector->SetInputData(disk);
  vector->SetSymmetry(1);
  vector->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Flow");
  vector->SetConstraintMaskArrayName("Rim");
  vector->SoftGuidanceOff();
  vector->Update();
  vtkDataArray* direction = vector->GetOutput()->GetPointData()->GetArray("FieldDirection");
  ASSERT_NE(direction, nullptr);
  for (vtkIdType i = 0; i < disk->GetNumberOfPoints(); ++i)
  {
    if (rim->GetValue(i))
    {
      EXPECT_GT(Tuple3(direction, i).dot(Tuple3(vectors, i).normalized()), 1.0 - 1e-12);
    }
  }

  vtkSmartPointer<vtkPolyData> crosses[2];
  for (int k = 0; k < 2; ++k)
  {
    vtkNew<vtkTensorFieldPropagate> cross;
    cross->SetInputData(disk);
    cross->SetSymmetry(4);
    cross->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, k == 0 ? "Flow" : "Turned");
    cross->Update();
    crosses[k] = cross->GetOutput();
  }
  vtkDataArray* a = crosses[0]->GetPointData()->GetArray("FieldTensor");
  vtkDataArray* b = crosses[1]->GetPointData()->GetArray("FieldTensor");
  ASSERT_TRUE(a && b);
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 9; ++c)
    {
      EXPECT_NEAR(a->GetComponent(i, c), b->GetComponent(i, c), 1e-12);
    }
  }
}

TEST(TensorFieldPropagate, ArrayNamesAreSettable)
{
  vtkNew<vtkTensorFieldPropagate> propagate;
  propagate->SetInputData(ToPolyData(rap::test::PlaneGrid(4)));
  propagate->SetCurvesData(LineAcrossThePlane());
  propagate->SetFieldTensorArrayName("T");
  propagate->SetFieldDirectionArrayName("D");
  propagate->SetFieldMagnitudeArrayName("M");
  propagate->SetSingularityIndexArrayName("I");
  propagate->Update();
  vtkPolyData* out = propagate->GetOutput();
  EXPECT_NE(out->GetPointData()->GetArray("T"), nullptr);
  EXPECT_NE(out->GetPointData()->GetArray("D"), nullptr);
  EXPECT_NE(out->GetPointData()->GetArray("M"), nullptr);
  EXPECT_NE(out->GetCellData()->GetArray("I"), nullptr);
  EXPECT_EQ(out->GetPointData()->GetArray("FieldDirection"), nullptr);
}

TEST(TensorFieldPropagate, ReportsProgressAndPrintsItsSettings)
{
  vtkNew<vtkTensorFieldPropagate> propagate;
  propagate->SetInputData(ToPolyData(rap::test::PlaneGrid(8)));
  propagate->SetCurvesData(LineAcrossThePlane());
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetClientData(&progress);
  callback->SetCallback([](vtkObject*, unsigned long, void* client, void* data) {
    static_cast<std::vector<double>*>(client)->push_back(*static_cast<double*>(data));
  });
  propagate->AddObserver(vtkCommand::ProgressEvent, callback);
  propagate->Update();
  ASSERT_GE(progress.size(), 4u);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_EQ(progress.back(), 1.0);

  std::ostringstream printed;
  propagate->Print(printed);
  for (const char* label : { "Symmetry: 2", "Fallback: Smoothest",
         "ConstraintMaskArrayName: (none)", "SoftGuidance: On", "SmoothingWeight: 1",
         "CurveTolerance: 0.01", "Solver: Automatic", "DirectSolverMaximumSize: 5000",
         "SolverTolerance: 1e-05", "MaximumIterations: 500", "FieldTensorArrayName: FieldTensor",
         "FieldDirectionArrayName: FieldDirection", "FieldMagnitudeArrayName: FieldMagnitude",
         "SingularityIndexArrayName: SingularityIndex", "NumberOfConstrainedPoints: " })
  {
    EXPECT_NE(printed.str().find(label), std::string::npos) << label;
  }
}

TEST(TensorFieldPropagate, PointsOutsideThePolygonsGetZeros)
{
  rap::test::MeshData data = rap::test::PlaneGrid(6);
  data.Points.emplace_back(3.0, 3.0, 3.0); // used by no triangle
  vtkNew<vtkTensorFieldPropagate> propagate;
  propagate->SetInputData(ToPolyData(data));
  propagate->SetCurvesData(LineAcrossThePlane());
  propagate->Update();
  vtkPolyData* out = propagate->GetOutput();
  const vtkIdType lonely = out->GetNumberOfPoints() - 1;
  ASSERT_EQ(lonely + 1, static_cast<vtkIdType>(data.Points.size()));
  EXPECT_EQ(Tuple3(out->GetPointData()->GetArray("FieldDirection"), lonely).norm(), 0.0);
  EXPECT_EQ(out->GetPointData()->GetArray("FieldMagnitude")->GetTuple1(lonely), 0.0);
  EXPECT_LT(FieldAngle(Tuple3(out->GetPointData()->GetArray("FieldDirection"), 0), kLine, 2), 1e-9);
}

// ---- bad input: a clear error (or a warning where it can go on), an empty
// or correct output, no crash.
namespace
{
struct FilterRun
{
  vtkNew<vtkTensorFieldPropagate> Filter;
  rap::test::MessageLog Log{ Filter };
  vtkPolyData* Update()
  {
    this->Filter->Update();
    return this->Filter->GetOutput();
  }
};
}

TEST(TensorFieldPropagateBadInput, NoConstraintsAndNoFallback)
{
  FilterRun run;
  run.Filter->SetInputData(ToPolyData(rap::test::Icosphere(2)));
  run.Filter->SetFallbackToNone();
  EXPECT_EQ(run.Update()->GetNumberOfPoints(), 0);
  EXPECT_NE(run.Log.Errors.find("nothing to propagate"), std::string::npos) << run.Log.Errors;
}

TEST(TensorFieldPropagateBadInput, CurvesFartherThanTheTolerance)
{
  FilterRun run;
  run.Filter->SetInputData(ToPolyData(rap::test::PlaneGrid(10)));
  run.Filter->SetCurvesData(Polylines({ { Vec3(0.2, 0.2, 0.0), Vec3(0.5, 0.5, 0.1) } }));
  EXPECT_EQ(run.Update()->GetNumberOfPoints(), 0);
  EXPECT_NE(run.Log.Errors.find("farther than the tolerance"), std::string::npos) << run.Log.Errors;
  // 0.1 is 7 % of the diagonal: a looser tolerance accepts the curve.
  run.Log.Errors.clear();
  run.Filter->SetCurveTolerance(0.08);
  EXPECT_GT(run.Update()->GetNumberOfPoints(), 0);
  EXPECT_TRUE(run.Log.Errors.empty()) << run.Log.Errors;
}

TEST(TensorFieldPropagateBadInput, NaNCoordinatesOrTensors)
{
  {
    rap::test::MeshData data = rap::test::PlaneGrid(4);
    data.Points[3].y() = std::nan("");
    FilterRun run;
    run.Filter->SetInputData(ToPolyData(data));
    run.Filter->SetCurvesData(LineAcrossThePlane());
    EXPECT_EQ(run.Update()->GetNumberOfPoints(), 0);
    EXPECT_NE(run.Log.Errors.find("NaN"), std::string::npos) << run.Log.Errors;
  }
  {
    FilterRun run;
    run.Filter->SetInputData(ToPolyData(rap::test::PlaneGrid(4)));
    run.Filter->SetCurvesData(
      Polylines({ { Vec3(0.1, 0.1, 0.0), Vec3(std::nan(""), 0.5, 0.0) } }));
    EXPECT_EQ(run.Update()->GetNumberOfPoints(), 0);
    EXPECT_NE(run.Log.Errors.find("NaN"), std::string::npos) << run.Log.Errors;
  }
  {
    auto plane = ToPolyData(rap::test::PlaneGrid(4));
    vtkNew<vtkDoubleArray> stress;
    stress->SetName("Stress");
    stress->SetNumberOfComponents(6);
    stress->SetNumberOfTuples(plane->GetNumberOfPoints());
    stress->Fill(1.0);
    stress->SetComponent(7, 3, std::nan(""));
    plane->GetPointData()->AddArray(stress);
    FilterRun run;
    run.Filter->SetInputData(plane);
    run.Filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Stress");
    EXPECT_EQ(run.Update()->GetNumberOfPoints(), 0);
    EXPECT_NE(run.Log.Errors.find("NaN"), std::string::npos) << run.Log.Errors;
  }
}

TEST(TensorFieldPropagateBadInput, ZeroAreaTrianglesAreIgnoredWithAWarning)
{
  rap::test::MeshData data = rap::test::PlaneGrid(20);
  data.Triangles.push_back({ 0, 1, 2 }); // collinear points on the bottom edge
  FilterRun run;
  run.Filter->SetInputData(ToPolyData(data));
  run.Filter->SetCurvesData(LineAcrossThePlane());
  vtkPolyData* out = run.Update();
  EXPECT_TRUE(run.Log.Errors.empty()) << run.Log.Errors;
  EXPECT_NE(run.Log.Warnings.find("zero-area"), std::string::npos) << run.Log.Warnings;
  ASSERT_EQ(out->GetNumberOfCells(), static_cast<vtkIdType>(data.Triangles.size()));
  vtkDataArray* direction = out->GetPointData()->GetArray("FieldDirection");
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    EXPECT_LT(FieldAngle(Tuple3(direction, i), kLine, 2), 0.1 * kDegree);
  }
  EXPECT_EQ(
    out->GetCellData()->GetArray("SingularityIndex")->GetTuple1(out->GetNumberOfCells() - 1), 0);
}

TEST(TensorFieldPropagateBadInput, NonManifoldEdgeIsSplitOff)
{
  // A third triangle on the interior edge between points 5 and 6: it becomes
  // a sheet of its own (the plane's field does not see it).
  rap::test::MeshData data = rap::test::PlaneGrid(3);
  data.Points.emplace_back(0.5, 0.3, 1.0);
  data.Triangles.push_back({ 5, 6, static_cast<int>(data.Points.size()) - 1 });
  FilterRun run;
  run.Filter->SetInputData(ToPolyData(data));
  run.Filter->SetCurvesData(LineAcrossThePlane());
  vtkPolyData* out = run.Update();
  EXPECT_TRUE(run.Log.Errors.empty()) << run.Log.Errors;
  EXPECT_NE(run.Log.Warnings.find("split 1 non-manifold edge"), std::string::npos)
    << run.Log.Warnings;
  ASSERT_EQ(out->GetNumberOfPoints(), static_cast<vtkIdType>(data.Points.size()));
  vtkDataArray* direction = out->GetPointData()->GetArray("FieldDirection");
  ASSERT_EQ(direction->GetNumberOfTuples(), out->GetNumberOfPoints());
  for (vtkIdType i = 0; i < 16; ++i) // the plane's points
  {
    EXPECT_LT(FieldAngle(Tuple3(direction, i), kLine, 2), 0.1 * kDegree) << i;
  }
  EXPECT_EQ(out->GetCellData()->GetArray("SingularityIndex")->GetNumberOfTuples(),
    static_cast<vtkIdType>(data.Triangles.size()));
}

TEST(TensorFieldPropagateBadInput, EmptyMesh)
{
  FilterRun run;
  vtkNew<vtkPolyData> empty;
  run.Filter->SetInputData(empty);
  EXPECT_EQ(run.Update()->GetNumberOfPoints(), 0);
  EXPECT_NE(run.Log.Errors.find("empty"), std::string::npos) << run.Log.Errors;
}

TEST(TensorFieldPropagateBadInput, ArraysWithTheWrongShapeOrName)
{
  auto plane = ToPolyData(rap::test::PlaneGrid(4));
  vtkNew<vtkDoubleArray> two;
  two->SetName("Two");
  two->SetNumberOfComponents(2);
  two->SetNumberOfTuples(plane->GetNumberOfPoints());
  two->Fill(1.0);
  plane->GetPointData()->AddArray(two);
  vtkNew<vtkDoubleArray> cellVectors;
  cellVectors->SetName("CellVectors");
  cellVectors->SetNumberOfComponents(3);
  cellVectors->SetNumberOfTuples(plane->GetNumberOfCells());
  cellVectors->Fill(1.0);
  plane->GetCellData()->AddArray(cellVectors);
  vtkNew<vtkDoubleArray> good;
  good->SetName("Good");
  good->SetNumberOfComponents(3);
  good->SetNumberOfTuples(plane->GetNumberOfPoints());
  good->Fill(1.0);
  plane->GetPointData()->AddArray(good);
  struct Case
  {
    int Association;
    const char* Array;
    const char* Mask;
    const char* Expected;
  };
  const Case cases[] = {
    { vtkDataObject::FIELD_ASSOCIATION_POINTS, "Two", nullptr, "2 components" },
    { vtkDataObject::FIELD_ASSOCIATION_POINTS, "Missing", nullptr, "no point array 'Missing'" },
    { vtkDataObject::FIELD_ASSOCIATION_CELLS, "CellVectors", nullptr, "must be a point array" },
    { vtkDataObject::FIELD_ASSOCIATION_POINTS, "Good", "Two", "one-component" },
    { vtkDataObject::FIELD_ASSOCIATION_POINTS, "Good", "Nowhere", "one-component" },
    { -1, nullptr, "Two", "one-component" },
  };
  for (const Case& c : cases)
  {
    FilterRun run;
    run.Filter->SetInputData(plane);
    if (c.Array)
    {
      run.Filter->SetInputArrayToProcess(0, 0, 0, c.Association, c.Array);
    }
    if (c.Mask)
    {
      run.Filter->SetConstraintMaskArrayName(c.Mask);
    }
    EXPECT_EQ(run.Update()->GetNumberOfPoints(), 0) << c.Expected;
    EXPECT_NE(run.Log.Errors.find(c.Expected), std::string::npos) << run.Log.Errors;
  }
  // A mask without an array to propagate.
  vtkNew<vtkIntArray> mask;
  mask->SetName("Mask");
  mask->SetNumberOfTuples(plane->GetNumberOfPoints());
  mask->FillValue(1);
  plane->GetPointData()->AddArray(mask);
  FilterRun run;
  run.Filter->SetInputData(plane);
  run.Filter->SetConstraintMaskArrayName("Mask");
  EXPECT_EQ(run.Update()->GetNumberOfPoints(), 0);
  EXPECT_NE(run.Log.Errors.find("needs an input array"), std::string::npos) << run.Log.Errors;
}

TEST(TensorFieldPropagateBadInput, SymmetryOrderAndTensorsWithoutSign)
{
  auto plane = ToPolyData(rap::test::PlaneGrid(4));
  {
    FilterRun run;
    run.Filter->SetInputData(plane);
    run.Filter->SetSymmetry(3);
    EXPECT_EQ(run.Update()->GetNumberOfPoints(), 0);
    EXPECT_NE(run.Log.Errors.find("Symmetry must be 1"), std::string::npos) << run.Log.Errors;
  }
  vtkNew<vtkDoubleArray> stress;
  stress->SetName("Stress");
  stress->SetNumberOfComponents(9);
  stress->SetNumberOfTuples(plane->GetNumberOfPoints());
  stress->Fill(0.5);
  plane->GetPointData()->AddArray(stress);
  FilterRun run;
  run.Filter->SetInputData(plane);
  run.Filter->SetSymmetry(1);
  run.Filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Stress");
  EXPECT_EQ(run.Update()->GetNumberOfPoints(), 0);
  EXPECT_NE(run.Log.Errors.find("no sign"), std::string::npos) << run.Log.Errors;
}

TEST(TensorFieldPropagateBadInput, CurvesWithoutLinesAreIgnoredWithAWarning)
{
  vtkNew<vtkPolyData> vertsOnly;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0.5, 0.5, 0.0);
  vtkNew<vtkCellArray> verts;
  const vtkIdType id = 0;
  verts->InsertNextCell(1, &id);
  vertsOnly->SetPoints(points);
  vertsOnly->SetVerts(verts);
  FilterRun run;
  run.Filter->SetInputData(ToPolyData(rap::test::PlaneGrid(4)));
  run.Filter->SetCurvesData(vertsOnly);
  EXPECT_GT(run.Update()->GetNumberOfPoints(), 0); // the smoothest field
  EXPECT_NE(run.Log.Warnings.find("no lines"), std::string::npos) << run.Log.Warnings;
}

namespace
{
// The crest lines without line `drop` (points and their mesh locations kept).
vtkSmartPointer<vtkPolyData> WithoutLine(vtkPolyData* curves, vtkIdType drop)
{
  vtkNew<vtkCellArray> kept;
  auto it = vtk::TakeSmartPointer(curves->GetLines()->NewIterator());
  vtkIdType line = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++line)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (line != drop)
    {
      kept->InsertNextCell(n, ids);
    }
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(curves->GetPoints());
  result->GetPointData()->ShallowCopy(curves->GetPointData());
  result->SetLines(kept);
  return result;
}

// The largest difference between two propagations' field tensors.
double FieldDifference(vtkPolyData* a, vtkPolyData* b)
{
  vtkDataArray* ta = a->GetPointData()->GetArray("FieldTensor");
  vtkDataArray* tb = b->GetPointData()->GetArray("FieldTensor");
  double largest = ta->GetNumberOfTuples() == tb->GetNumberOfTuples() ? 0.0 : 1e300;
  for (vtkIdType i = 0; i < ta->GetNumberOfTuples() && largest < 1e300; ++i)
  {
    for (int c = 0; c < 9; ++c)
    {
      largest = std::max(largest, std::abs(ta->GetComponent(i, c) - tb->GetComponent(i, c)));
    }
  }
  return largest;
}
}

TEST(TensorFieldPropagate, ACurveEditReusesTheSurfaceAndStartsFromTheLastField)
{
  // What a live window does after the user adds a curve: the surface is the
  // same object, only the curves change. The kept mesh is reused, and the
  // result is bit for bit what a fresh filter gives.
  vtkSmartPointer<vtkPolyData> surface =
    rap::test::MakeShape(rap::test::Shape::ScannedOrganic, 12000);
  vtkNew<vtkCrestLines> crests;
  crests->SetInputData(surface);
  crests->Update();
  vtkPolyData* all = crests->GetOutput();
  ASSERT_GT(all->GetNumberOfLines(), 20);
  // The longest line is the edit.
  vtkDataArray* lengths = all->GetCellData()->GetArray("CrestLength");
  ASSERT_NE(lengths, nullptr);
  vtkIdType longest = 0;
  for (vtkIdType l = 1; l < lengths->GetNumberOfTuples(); ++l)
  {
    longest = lengths->GetTuple1(l) > lengths->GetTuple1(longest) ? l : longest;
  }
  vtkSmartPointer<vtkPolyData> before = WithoutLine(all, longest);

  for (int solver : { vtkTensorFieldPropagate::SOLVER_MULTILEVEL,
         vtkTensorFieldPropagate::SOLVER_DIRECT })
  {
    SCOPED_TRACE(solver == vtkTensorFieldPropagate::SOLVER_DIRECT ? "direct" : "multilevel");
    vtkNew<vtkTensorFieldPropagate> live;
    live->SetSolver(solver);
    live->SetInputData(surface);
    live->SetCurvesData(before);
    live->Update();
    EXPECT_FALSE(live->GetMeshReused());
    live->SetCurvesData(all);
    live->Update();
    EXPECT_TRUE(live->GetMeshReused());

    vtkNew<vtkTensorFieldPropagate> fresh;
    fresh->SetSolver(solver);
    fresh->SetInputData(surface);
    fresh->SetCurvesData(all);
    fresh->Update();
    EXPECT_EQ(live->GetNumberOfConstrainedPoints(), fresh->GetNumberOfConstrainedPoints());
    EXPECT_EQ(live->GetNumberOfIterations(), fresh->GetNumberOfIterations());
    EXPECT_EQ(FieldDifference(live->GetOutput(), fresh->GetOutput()), 0.0);
    // Back to the curves before: the first field again.
    live->SetCurvesData(before);
    live->Update();
    EXPECT_TRUE(live->GetMeshReused());
    fresh->SetCurvesData(before);
    fresh->Update();
    EXPECT_EQ(FieldDifference(live->GetOutput(), fresh->GetOutput()), 0.0);
  }

  // A moved point changes the surface: built again, as a fresh filter.
  vtkNew<vtkPolyData> moving;
  moving->DeepCopy(surface);
  vtkNew<vtkTensorFieldPropagate> live;
  live->SetInputData(moving);
  live->SetCurvesData(all);
  live->Update();
  double x[3];
  moving->GetPoint(7, x);
  x[0] += 0.01;
  moving->GetPoints()->SetPoint(7, x);
  moving->GetPoints()->Modified();
  live->Update();
  EXPECT_FALSE(live->GetMeshReused());
  vtkNew<vtkTensorFieldPropagate> fresh;
  fresh->SetInputData(moving);
  fresh->SetCurvesData(all);
  fresh->Update();
  EXPECT_EQ(FieldDifference(live->GetOutput(), fresh->GetOutput()), 0.0);

  // ReuseMesh off keeps nothing.
  live->ReuseMeshOff();
  live->SetCurvesData(before);
  live->Update();
  EXPECT_FALSE(live->GetMeshReused());
}

// The input arrays chosen with SetInputArrayToProcess under other names
// give exactly the output of the defaults: the curves' mesh locations
// (input arrays 2 and 3), the guidance and its mask (0 and 1); a location
// array of the wrong shape is one error naming the stage and the array.
TEST(TensorFieldPropagate, RenamedInputArraysGiveTheSameOutput)
{
  rap::test::FlowerCrestLines chain;
  vtkRAPFlowerSource* flower = chain.Flower;
  vtkCrestLines* crests = chain.Crests;
  crests->Update();
  vtkPolyData* curves = crests->GetOutput();
  ASSERT_GT(curves->GetNumberOfLines(), 2);
  flower->Update();
  // A guidance field with a mask on every seventh point.
  vtkNew<vtkPolyData> surface;
  surface->ShallowCopy(flower->GetOutput());
  vtkNew<vtkIntArray> mask;
  mask->SetName("Pinned");
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    mask->InsertNextValue(i % 7 == 0 ? 3 : 0);
  }
  surface->GetPointData()->AddArray(mask);

  vtkNew<vtkPolyData> renamedCurves;
  renamedCurves->CopyStructure(curves);
  for (const char* name : { "SurfaceEdge", "SurfaceEdgeWeight" })
  {
    vtkSmartPointer<vtkDataArray> copy =
      vtk::TakeSmartPointer(curves->GetPointData()->GetArray(name)->NewInstance());
    copy->DeepCopy(curves->GetPointData()->GetArray(name));
    copy->SetName((std::string("My") + name).c_str());
    renamedCurves->GetPointData()->AddArray(copy);
  }
  auto run = [&](
               vtkPolyData* withCurves, const std::function<void(vtkTensorFieldPropagate*)>& set) {
    vtkNew<vtkTensorFieldPropagate> propagate;
    rap::test::MessageLog log(propagate);
    propagate->SetInputData(surface);
    propagate->SetCurvesData(withCurves);
    propagate->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "PetalDirection");
    set(propagate);
    propagate->Update();
    EXPECT_TRUE(log.Errors.empty()) << log.Errors;
    EXPECT_EQ(propagate->GetNumberOfConstrainedPoints() > 0, true);
    vtkSmartPointer<vtkPolyData> out = propagate->GetOutput();
    return out;
  };
  const auto expected = run(curves, [](vtkTensorFieldPropagate* p) {
    p->SetConstraintMaskArrayName("Pinned");
    EXPECT_STREQ(p->GetConstraintMaskArrayName(), "Pinned");
  });
  const auto renamed = run(renamedCurves, [](vtkTensorFieldPropagate* p) {
    p->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Pinned");
    p->SetInputArrayToProcess(2, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MySurfaceEdge");
    p->SetSurfaceEdgeWeightArrayName("MySurfaceEdgeWeight");
    EXPECT_STREQ(p->GetConstraintMaskArrayName(), "Pinned");
    EXPECT_STREQ(p->GetSurfaceEdgeArrayName(), "MySurfaceEdge");
  });
  for (const char* name : { "FieldTensor", "FieldDirection", "FieldMagnitude" })
  {
    vtkDataArray* a = expected->GetPointData()->GetArray(name);
    vtkDataArray* b = renamed->GetPointData()->GetArray(name);
    ASSERT_TRUE(a && b) << name;
    ASSERT_EQ(a->GetNumberOfValues(), b->GetNumberOfValues());
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    {
      ASSERT_EQ(a->GetVariantValue(i), b->GetVariantValue(i)) << name << " " << i;
    }
  }
  // Without the mask the guidance is soft everywhere: another field.
  const auto unmasked = run(curves, [](vtkTensorFieldPropagate* p) {
    p->SetConstraintMaskArrayName(nullptr);
    EXPECT_EQ(p->GetConstraintMaskArrayName(), nullptr);
  });
  vtkDataArray* a = expected->GetPointData()->GetArray("FieldTensor");
  vtkDataArray* c = unmasked->GetPointData()->GetArray("FieldTensor");
  double largest = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    largest = std::max(
      largest, std::abs(a->GetVariantValue(i).ToDouble() - c->GetVariantValue(i).ToDouble()));
  }
  EXPECT_GT(largest, 1e-6);

  // A location array of another shape.
  vtkNew<vtkPolyData> bad;
  bad->ShallowCopy(curves);
  vtkNew<vtkDoubleArray> weights;
  weights->SetName("SurfaceEdgeWeight");
  weights->SetNumberOfComponents(2);
  weights->SetNumberOfTuples(curves->GetNumberOfPoints());
  weights->Fill(0.0);
  bad->GetPointData()->AddArray(weights);
  vtkNew<vtkTensorFieldPropagate> propagate;
  rap::test::MessageLog log(propagate);
  propagate->SetInputData(surface);
  propagate->SetCurvesData(bad);
  propagate->Update();
  EXPECT_EQ(propagate->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_TRUE(log.HasError("bad constraint curves: point array 'SurfaceEdgeWeight' has 2 "
                           "components; expected 1 (input array 3, SurfaceEdgeWeight)"))
    << log.Errors;
}

// ResolveZeroLines reaches the core, and the output arrays show it: a flat
// square between four perpendicular polylines (a CAD face between its crease
// lines) jumps by 90 degrees along its diagonals when off (the default), and
// turns continuously when on.
TEST(TensorFieldPropagate, ResolveZeroLinesTurnsAFlatFaceContinuously)
{
  auto plane = ToPolyData(rap::test::PlaneGrid(40));
  auto sides = Polylines({ { Vec3(0, 0, 0), Vec3(1, 0, 0) }, { Vec3(1, 0, 0), Vec3(1, 1, 0) },
    { Vec3(1, 1, 0), Vec3(0, 1, 0) }, { Vec3(0, 1, 0), Vec3(0, 0, 0) } });
  vtkNew<vtkTensorFieldPropagate> propagate;
  EXPECT_FALSE(propagate->GetResolveZeroLines());
  propagate->SetInputData(plane);
  propagate->SetCurvesData(sides);
  for (bool on : { false, true })
  {
    propagate->SetResolveZeroLines(on);
    propagate->Update();
    vtkPolyData* out = propagate->GetOutput();
    vtkDataArray* direction = out->GetPointData()->GetArray("FieldDirection");
    ASSERT_NE(direction, nullptr);
    // The largest turn along an edge a fifth of the side or more from the corners.
    double worst = 0.0;
    auto inside = [&](vtkIdType i) {
      const Vec3 p(out->GetPoint(i));
      const double x = std::min(p.x(), 1.0 - p.x()), y = std::min(p.y(), 1.0 - p.y());
      return std::hypot(x, y) > 0.2 && x > 1e-9 && y > 1e-9;
    };
    rap::test::ForEachCellEdge(out, [&](vtkIdType a, vtkIdType b) {
      if (inside(a) && inside(b))
      {
        worst = std::max(worst, FieldAngle(Tuple3(direction, a), Tuple3(direction, b), 2));
      }
    });
    if (on)
    {
      EXPECT_EQ(propagate->GetNumberOfZeroLines(), 1);
      EXPECT_GT(propagate->GetNumberOfZeroLinePoints(), 200);
      EXPECT_LT(worst, 15.0 * kDegree);
    }
    else
    {
      EXPECT_EQ(propagate->GetNumberOfZeroLines(), 0);
      EXPECT_EQ(propagate->GetNumberOfZeroLinePoints(), 0);
      EXPECT_GT(worst, 80.0 * kDegree);
    }
  }
}
