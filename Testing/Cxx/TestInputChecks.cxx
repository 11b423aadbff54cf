// The shared input checks (rapPolyData) and the message observer
// (rapMessageObserver): what they accept, what they refuse and what they say.
#include "rapMessageObserver.h"
#include "rapPolyData.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace rap;

namespace
{
// Two triangles sharing an edge, plus an unused fifth point.
vtkSmartPointer<vtkPolyData> Square()
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(1, 1, 0);
  points->InsertNextPoint(0, 1, 0);
  points->InsertNextPoint(9, 9, 9);
  vtkNew<vtkCellArray> polys;
  const vtkIdType a[3] = { 0, 1, 2 }, b[3] = { 0, 2, 3 };
  polys->InsertNextCell(3, a);
  polys->InsertNextCell(3, b);
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

// A filter that says what it is told to, as vtkRAP's filters do.
class Talker : public vtkPolyDataAlgorithm
{
public:
  static Talker* New();
  vtkTypeMacro(Talker, vtkPolyDataAlgorithm);
  void Error(const std::string& text) { vtkErrorMacro(<< text); }
  void Warning(const std::string& text) { vtkWarningMacro(<< text); }
};
vtkStandardNewMacro(Talker);
}

TEST(InputChecks, PointIdsPastTheLastPointAreNamed)
{
  auto mesh = Square();
  std::string error;
  EXPECT_TRUE(CheckPointIds(mesh, error)) << error;
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = { 1, 5 };
  lines->InsertNextCell(2, line);
  mesh->SetLines(lines);
  EXPECT_FALSE(CheckPointIds(mesh, error));
  // VTK numbers lines before polygons: the line is cell 0.
  EXPECT_EQ(error, "cell 0 (a line) refers to point 5, but the mesh has 5 points");
  const vtkIdType negative[3] = { 0, -1, 2 };
  mesh->SetLines(nullptr);
  mesh->GetPolys()->InsertNextCell(3, negative);
  EXPECT_FALSE(CheckPointIds(mesh, error));
  EXPECT_EQ(error, "cell 2 (a polygon) refers to point -1, but the mesh has 5 points");
  // The mesh builder refuses them too, before reading any point.
  PolyDataMesh built;
  EXPECT_FALSE(built.Build(mesh, error));
  EXPECT_NE(error.find("refers to point -1"), std::string::npos) << error;
}

TEST(InputChecks, ArraysNeedOneTuplePerPointOrCell)
{
  auto mesh = Square();
  vtkNew<vtkDoubleArray> perPoint;
  perPoint->SetName("P");
  perPoint->SetNumberOfComponents(3);
  perPoint->SetNumberOfTuples(5);
  std::string error;
  EXPECT_TRUE(CheckArrayLength(perPoint, mesh, vtkDataObject::POINT, error));
  EXPECT_FALSE(CheckArrayLength(perPoint, mesh, vtkDataObject::CELL, error));
  EXPECT_EQ(error, "cell array 'P' has 5 tuples for 2 cells; it needs one per cell");
  perPoint->SetNumberOfTuples(4);
  EXPECT_FALSE(CheckArrayLength(perPoint, mesh, vtkDataObject::POINT, error));
  EXPECT_EQ(error, "point array 'P' has 4 tuples for 5 points; it needs one per point");
}

TEST(InputChecks, NaNMattersOnlyWhereAPolygonUsesIt)
{
  auto mesh = Square();
  EXPECT_EQ(FirstNonFiniteSurfacePoint(mesh), -1);
  mesh->GetPoints()->SetPoint(4, std::nan(""), 0.0, INFINITY);
  EXPECT_EQ(FirstNonFiniteSurfacePoint(mesh), -1);
  const std::vector<char> used = SurfacePoints(mesh);
  EXPECT_EQ(used, std::vector<char>({ 1, 1, 1, 1, 0 }));
  // The mesh builder ignores the unused NaN point, and its bounds stay the
  // square's.
  PolyDataMesh built;
  std::string error;
  ASSERT_TRUE(built.Build(mesh, error)) << error;
  EXPECT_NEAR(built.Mesh.BoundsDiagonal(), std::sqrt(2.0), 1e-12);
  mesh->GetPoints()->SetPoint(2, 1.0, std::nan(""), 0.0);
  EXPECT_EQ(FirstNonFiniteSurfacePoint(mesh), 2);
  EXPECT_FALSE(built.Build(mesh, error));
  EXPECT_NE(error.find("point 2 has a NaN"), std::string::npos) << error;
}

TEST(MessageObserver, KeepsTheObjectsOwnTextInOrder)
{
  vtkNew<Talker> talker;
  MessageObserver messages;
  std::vector<std::string> seen;
  messages.SetCallback([&seen](const Message& m) { seen.push_back(m.Text); });
  messages.Watch(talker);
  talker->Warning("3 zero-area triangles were ignored");
  talker->Error("Talker: the curve is 0.031 from the surface;\nthe tolerance is 0.016");
  talker->Error("a second error");
  ASSERT_EQ(messages.GetMessages().size(), 3u);
  EXPECT_FALSE(messages.GetMessages()[0].IsError);
  EXPECT_EQ(messages.GetMessages()[0].Text, "3 zero-area triangles were ignored");
  EXPECT_TRUE(messages.HasError());
  // VTK's header, the object's "Class (address): " and its "Class: " go; the
  // line break becomes a space.
  EXPECT_EQ(messages.GetFirstError(), "the curve is 0.031 from the surface; the tolerance is 0.016");
  EXPECT_EQ(seen.size(), 3u);
  messages.Clear();
  EXPECT_FALSE(messages.HasError());
}

TEST(MessageObserver, CollectsObjectlessWarningsAndStopsObservingWhenGone)
{
  vtkNew<Talker> talker;
  {
    MessageObserver messages;
    messages.Watch(talker);
    messages.WatchUnownedMessages();
    vtkGenericWarningMacro(<< "Error reading ascii data.");
    ASSERT_EQ(messages.GetMessages().size(), 1u);
    EXPECT_FALSE(messages.GetMessages()[0].Owned);
    EXPECT_EQ(messages.GetMessages()[0].Text, "Error reading ascii data.");
    EXPECT_TRUE(talker->HasObserver(vtkCommand::ErrorEvent));
  }
  // The observer is gone from the object and from vtkLogger.
  EXPECT_FALSE(talker->HasObserver(vtkCommand::ErrorEvent));
  EXPECT_FALSE(talker->HasObserver(vtkCommand::WarningEvent));
}
