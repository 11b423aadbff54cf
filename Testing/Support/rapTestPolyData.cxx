#include "rapTestPolyData.h"
#include "rapMath.h"

#include "vtkArrowSource.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCylinderSource.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkParametricBoy.h"
#include "vtkParametricEllipsoid.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricSuperEllipsoid.h"
#include "vtkParametricTorus.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkStripper.h"

#include <gtest/gtest.h>

#include <cstring>

namespace rap
{
namespace test
{

vtkSmartPointer<vtkPolyData> ToPolyData(const MeshData& mesh, bool floatPoints)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(floatPoints ? VTK_FLOAT : VTK_DOUBLE);
  for (const Vec3& p : mesh.Points)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> cells;
  for (const Triangle& t : mesh.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    cells->InsertNextCell(3, ids);
  }
  poly->SetPoints(points);
  poly->SetPolys(cells);
  return poly;
}

void ForEachCellEdge(vtkPolyData* poly, const std::function<void(vtkIdType, vtkIdType)>& edge)
{
  for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    poly->GetCellPoints(c, n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      edge(ids[k], ids[(k + 1) % n]);
    }
  }
}

vtkSmartPointer<vtkPolyData> ClosedPolyline(int n, const std::function<Vec3(double)>& point)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> line;
  line->InsertNextCell(n + 1);
  for (int k = 0; k <= n; ++k)
  {
    if (k < n)
    {
      const Vec3 p = point(2.0 * rap::Pi * k / n);
      points->InsertNextPoint(p.x(), p.y(), p.z());
    }
    line->InsertCellPoint(k % n);
  }
  auto curve = vtkSmartPointer<vtkPolyData>::New();
  curve->SetPoints(points);
  curve->SetLines(line);
  return curve;
}

vtkDataArray* AddPointField(vtkPolyData* poly, const char* name,
  const std::function<Vec3(const Vec3&)>& field, int components, bool useFloat)
{
  vtkSmartPointer<vtkDataArray> array;
  if (useFloat)
  {
    array = vtkSmartPointer<vtkFloatArray>::New();
  }
  else
  {
    array = vtkSmartPointer<vtkDoubleArray>::New();
  }
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(poly->GetNumberOfPoints());
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
  {
    Vec3 p;
    poly->GetPoint(i, p.data());
    const Vec3 d = field(p);
    if (components == 3)
    {
      array->SetTuple(i, d.data());
    }
    else
    {
      const Eigen::Matrix3d t = d * d.transpose();
      array->SetTuple(i, t.data());
    }
  }
  poly->GetPointData()->AddArray(array);
  return array;
}

vtkSmartPointer<vtkPolyData> ParametricSurface(const std::string& name)
{
  vtkSmartPointer<vtkParametricFunction> function;
  if (name == "Ellipsoid")
  {
    function = vtkSmartPointer<vtkParametricEllipsoid>::New();
  }
  else if (name == "Torus")
  {
    function = vtkSmartPointer<vtkParametricTorus>::New();
  }
  else if (name == "Boy")
  {
    function = vtkSmartPointer<vtkParametricBoy>::New();
  }
  else
  {
    function = vtkSmartPointer<vtkParametricSuperEllipsoid>::New();
  }
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(function);
  source->Update();
  return source->GetOutput();
}

vtkSmartPointer<vtkPolyData> ArrowSurface()
{
  vtkNew<vtkArrowSource> source;
  source->Update();
  return source->GetOutput();
}

vtkSmartPointer<vtkPolyData> CappedCylinder(int resolution)
{
  vtkNew<vtkCylinderSource> source;
  source->SetResolution(resolution);
  source->SetCapping(true);
  source->Update();
  return source->GetOutput();
}

vtkSmartPointer<vtkPolyData> LineOnly()
{
  auto lines = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  vtkNew<vtkCellArray> cells;
  const vtkIdType ids[2] = { 0, 1 };
  cells->InsertNextCell(2, ids);
  lines->SetPoints(points);
  lines->SetLines(cells);
  return lines;
}

vtkSmartPointer<vtkPolyData> StrippedSphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  vtkNew<vtkStripper> stripper;
  stripper->SetInputConnection(sphere->GetOutputPort());
  stripper->Update();
  return stripper->GetOutput();
}

void ExpectSameBits(vtkPolyData* a, vtkPolyData* b, const std::string& what)
{
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints()) << what;
  ASSERT_EQ(a->GetNumberOfCells(), b->GetNumberOfCells()) << what;
  auto sameBytes = [&](vtkDataArray* x, vtkDataArray* y, const std::string& name) {
    ASSERT_TRUE(x && y) << what << " " << name;
    ASSERT_EQ(x->GetDataType(), y->GetDataType()) << what << " " << name;
    ASSERT_EQ(x->GetNumberOfValues(), y->GetNumberOfValues()) << what << " " << name;
    const size_t bytes = static_cast<size_t>(x->GetNumberOfValues()) * x->GetDataTypeSize();
    EXPECT_EQ(std::memcmp(x->GetVoidPointer(0), y->GetVoidPointer(0), bytes), 0)
      << what << " " << name;
  };
  if (a->GetNumberOfPoints() > 0)
  {
    sameBytes(a->GetPoints()->GetData(), b->GetPoints()->GetData(), "points");
  }
  vtkCellArray* cellsA[4] = { a->GetVerts(), a->GetLines(), a->GetPolys(), a->GetStrips() };
  vtkCellArray* cellsB[4] = { b->GetVerts(), b->GetLines(), b->GetPolys(), b->GetStrips() };
  for (int k = 0; k < 4; ++k)
  {
    sameBytes(cellsA[k]->GetConnectivityArray(), cellsB[k]->GetConnectivityArray(), "cells");
    sameBytes(cellsA[k]->GetOffsetsArray(), cellsB[k]->GetOffsetsArray(), "offsets");
  }
  for (int which = 0; which < 2; ++which)
  {
    vtkDataSetAttributes* x = which == 0 ? static_cast<vtkDataSetAttributes*>(a->GetPointData())
                                         : static_cast<vtkDataSetAttributes*>(a->GetCellData());
    vtkDataSetAttributes* y = which == 0 ? static_cast<vtkDataSetAttributes*>(b->GetPointData())
                                         : static_cast<vtkDataSetAttributes*>(b->GetCellData());
    ASSERT_EQ(x->GetNumberOfArrays(), y->GetNumberOfArrays()) << what;
    for (int i = 0; i < x->GetNumberOfArrays(); ++i)
    {
      const std::string name = x->GetArrayName(i) ? x->GetArrayName(i) : "";
      sameBytes(x->GetArray(i), y->GetArray(name.c_str()), name);
    }
  }
}

vtkSmartPointer<vtkPolyData> WithoutFirstLine(vtkPolyData* curves, bool keepPointData)
{
  vtkNew<vtkCellArray> fewer;
  auto it = vtk::TakeSmartPointer(curves->GetLines()->NewIterator());
  for (it->GoToFirstCell(), it->GoToNextCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    fewer->InsertNextCell(n, ids);
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(curves->GetPoints());
  if (keepPointData)
  {
    result->GetPointData()->ShallowCopy(curves->GetPointData());
  }
  result->SetLines(fewer);
  return result;
}

} // namespace test
} // namespace rap
