// vtkRAPFlowerSource: a closed, consistently oriented genus-0 surface whose
// arrays describe it correctly.
#include "rapPolyData.h"
#include "vtkRAPFlowerSource.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

TEST(FlowerSource, ClosedGenusZeroSurface)
{
  for (bool triangles : { false, true })
  {
    vtkNew<vtkRAPFlowerSource> flower;
    flower->SetOutputTriangles(triangles);
    flower->Update();
    rap::PolyDataMesh converted;
    std::string error;
    ASSERT_TRUE(converted.Build(flower->GetOutput(), error)) << error;
    EXPECT_EQ(converted.Mesh.NumberOfBoundaryEdges(), 0);
    EXPECT_EQ(converted.Mesh.EulerCharacteristic(), 2);
    EXPECT_EQ(converted.Mesh.FlippedTriangles(), 0);
    EXPECT_EQ(converted.Mesh.DroppedTriangles(), 0);
  }
}

TEST(FlowerSource, ArraysAgreeWithTheGeometry)
{
  vtkNew<vtkRAPFlowerSource> flower;
  flower->Update();
  vtkPolyData* mesh = flower->GetOutput();
  // Reference normals from the mesh itself.
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(mesh);
  normals->SplittingOff();
  normals->ConsistencyOff();
  normals->Update();
  vtkDataArray* reference = normals->GetOutput()->GetPointData()->GetNormals();
  vtkDataArray* analytic = mesh->GetPointData()->GetNormals();
  vtkDataArray* petal = mesh->GetPointData()->GetArray("PetalDirection");
  ASSERT_NE(analytic, nullptr);
  ASSERT_NE(petal, nullptr);
  int agree = 0;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double n[3], r[3], d[3];
    analytic->GetTuple(p, n);
    reference->GetTuple(p, r);
    petal->GetTuple(p, d);
    agree += (n[0] * r[0] + n[1] * r[1] + n[2] * r[2]) > 0.9 ? 1 : 0;
    EXPECT_NEAR(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), 1.0, 1e-6);
    EXPECT_NEAR(n[0] * d[0] + n[1] * d[1] + n[2] * d[2], 0.0, 1e-3) << "point " << p;
  }
  // Creased valleys have two-sided normals; elsewhere they agree.
  EXPECT_GT(agree, 0.95 * mesh->GetNumberOfPoints());
  // The top is the flower: the first pole looks along +Z.
  double top[3];
  mesh->GetPoint(0, top);
  EXPECT_NEAR(top[2], flower->GetHeight(), 1e-12);
}

TEST(FlowerSource, CornerCoordinatesAreContinuousAcrossEdges)
{
  vtkNew<vtkRAPFlowerSource> flower;
  flower->SetThetaResolution(16);
  flower->SetPhiResolution(32);
  flower->SetTilesAround(8);
  flower->SetTilesAlong(4);
  flower->Update();
  vtkPolyData* mesh = flower->GetOutput();
  vtkDataArray* corners = mesh->GetCellData()->GetArray("RAPCornerCoordinates");
  ASSERT_NE(corners, nullptr);
  ASSERT_EQ(corners->GetNumberOfComponents(), 8);
  // Across each interior edge of the quad strips the two cells agree on the
  // coordinates of the shared corners, up to a whole number of turns around.
  std::map<std::pair<vtkIdType, vtkIdType>, std::vector<std::array<double, 4>>> edges;
  vtkIdType npts;
  const vtkIdType* pts;
  vtkIdType cell = 0;
  for (mesh->GetPolys()->InitTraversal(); mesh->GetPolys()->GetNextCell(npts, pts); ++cell)
  {
    for (vtkIdType k = 0; k < npts; ++k)
    {
      const vtkIdType a = pts[k], b = pts[(k + 1) % npts];
      if (a == 0 || b == 0 || a == mesh->GetNumberOfPoints() - 1 ||
        b == mesh->GetNumberOfPoints() - 1)
      {
        continue; // poles are singular in the parameterisation
      }
      const int kb = static_cast<int>((k + 1) % npts);
      std::array<double, 4> st = { corners->GetComponent(cell, 2 * k),
        corners->GetComponent(cell, 2 * k + 1), corners->GetComponent(cell, 2 * kb),
        corners->GetComponent(cell, 2 * kb + 1) };
      if (a > b)
      {
        std::swap(st[0], st[2]);
        std::swap(st[1], st[3]);
      }
      edges[{ std::min(a, b), std::max(a, b) }].push_back(st);
    }
  }
  int shared = 0;
  for (const auto& e : edges)
  {
    if (e.second.size() != 2)
    {
      continue;
    }
    ++shared;
    const auto& x = e.second[0];
    const auto& y = e.second[1];
    for (int c = 0; c < 4; ++c)
    {
      const double d = x[c] - y[c];
      const double period = (c % 2 == 1) ? 8.0 : 1e9;
      EXPECT_NEAR(d - period * std::round(d / period), 0.0, 1e-5);
    }
  }
  EXPECT_GT(shared, 900);
}
