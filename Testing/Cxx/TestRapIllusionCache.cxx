// vtkRAPIllusion's cached chain: an update re-executes only the stages whose
// inputs or settings changed (counted from GetStageExecuted and from the
// stage filters' own executions), and a cached update gives the picture that
// a fresh object with the same settings gives.
#include "rapTestIllusion.h"
#include "rapTestImages.h"
#include "rapTestPolyData.h"
#include "rapTestShapes.h"
#include "vtkRAPIllusion.h"
#include "vtkRAPMapper.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

using namespace rap::test;

namespace
{
// Counts an algorithm's executions (VTK invokes StartEvent before each).
struct ExecutionCounter
{
  int Count = 0;
  vtkNew<vtkCallbackCommand> Command;
  explicit ExecutionCounter(vtkObject* object)
  {
    this->Command->SetClientData(&this->Count);
    this->Command->SetCallback(
      [](vtkObject*, unsigned long, void* client, void*) { ++*static_cast<int*>(client); });
    object->AddObserver(vtkCommand::StartEvent, this->Command);
  }
};

vtkSmartPointer<vtkRAPIllusion> NewIllusion(vtkPolyData* mesh)
{
  auto illusion = vtkSmartPointer<vtkRAPIllusion>::New();
  illusion->SetInputData(mesh);
  illusion->SetImageSize(320, 240);
  illusion->SetRAPSize(20);
  return illusion;
}

vtkSmartPointer<vtkImageData> Picture(vtkRAPIllusion* illusion)
{
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->DeepCopy(illusion->GetOutput());
  return copy;
}
}

class RapIllusionCache : public ::testing::Test
{
protected:
  void SetUp() override { this->Mesh = MakeShape(Shape::NoisyBlob, 3000); }
  vtkSmartPointer<vtkPolyData> Mesh;
};

// Orbiting the caller's camera about its focal point keeps the field and the
// tiles: only the flow adjustment, the render and the enhancements run, and
// the picture is the one a fresh object makes for the new camera.
TEST_F(RapIllusionCache, CameraOrbitRunsOnlyTheViewDependentStages)
{
  vtkNew<vtkCamera> camera;
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, 0.0, 5.0 * this->Mesh->GetLength());
  camera->SetViewAngle(20.0);
  auto illusion = NewIllusion(this->Mesh);
  illusion->SetUserCamera(camera);
  ExecutionCounter runs(illusion);
  illusion->Update();
  ASSERT_STREQ(illusion->GetFailedStage(), "");
  auto first = StagesExecuted(illusion);
  for (const char* stage : { "crest lines", "propagate", "orient", "flow adjust" })
  {
    EXPECT_TRUE(first[stage]) << stage;
  }
  const auto before = Picture(illusion);

  camera->Azimuth(60.0);
  illusion->Update();
  ASSERT_STREQ(illusion->GetFailedStage(), "");
  auto second = StagesExecuted(illusion);
  EXPECT_FALSE(second["crest lines"]);
  EXPECT_FALSE(second["propagate"]);
  EXPECT_FALSE(second["orient"]) << "the orbit keeps the distance, so the tiles' size";
  EXPECT_TRUE(second["flow adjust"]);
  EXPECT_EQ(runs.Count, 2);
  const auto after = Picture(illusion);
  EXPECT_GT(DifferentShare(before, after), 0.05) << "the view changed";

  auto fresh = NewIllusion(this->Mesh);
  fresh->SetUserCamera(camera);
  fresh->Update();
  ASSERT_STREQ(fresh->GetFailedStage(), "");
  EXPECT_LT(DifferentShare(after, Picture(fresh)), 0.002);
  EXPECT_NEAR(illusion->GetOppositeShare(), fresh->GetOppositeShare(), 1e-6);

  // Nothing changed: the illusion does not execute at all.
  illusion->Update();
  EXPECT_EQ(runs.Count, 2);
}

// Shading and enhancement settings run only the render: no stage filter
// executes, and the picture is a fresh object's.
TEST_F(RapIllusionCache, ShadingChangeRunsOnlyTheRender)
{
  auto illusion = NewIllusion(this->Mesh);
  illusion->Update();
  ASSERT_STREQ(illusion->GetFailedStage(), "");
  const auto phong = Picture(illusion);
  illusion->SetShadingMode(vtkRAPMapper::NONE);
  illusion->SetUnsharpMask(true);
  illusion->Update();
  ASSERT_STREQ(illusion->GetFailedStage(), "");
  for (const auto& stage : StagesExecuted(illusion))
  {
    if (stage.first != "render" && stage.first != "enhance" && stage.first != "field" &&
      stage.first != "view")
    {
      EXPECT_FALSE(stage.second) << stage.first;
    }
  }
  EXPECT_GT(DifferentShare(phong, illusion->GetOutput()), 0.02);
  auto fresh = NewIllusion(this->Mesh);
  fresh->SetShadingMode(vtkRAPMapper::NONE);
  fresh->SetUnsharpMask(true);
  fresh->Update();
  EXPECT_LT(DifferentShare(illusion->GetOutput(), fresh->GetOutput()), 0.002);
}

// A zoom changes the tiles' wanted size: orient runs again (the field does
// not), unless TileSizeTolerance allows the change.
TEST_F(RapIllusionCache, ZoomRetilesUnlessTolerated)
{
  auto illusion = NewIllusion(this->Mesh);
  illusion->Update();
  ASSERT_STREQ(illusion->GetFailedStage(), "");
  illusion->SetZoom(1.5);
  illusion->Update();
  auto zoomed = StagesExecuted(illusion);
  EXPECT_FALSE(zoomed["crest lines"]);
  EXPECT_FALSE(zoomed["propagate"]);
  EXPECT_TRUE(zoomed["orient"]);
  EXPECT_TRUE(zoomed["flow adjust"]);
  auto fresh = NewIllusion(this->Mesh);
  fresh->SetZoom(1.5);
  fresh->Update();
  EXPECT_LT(DifferentShare(illusion->GetOutput(), fresh->GetOutput()), 0.002);

  illusion->SetTileSizeTolerance(1.6);
  illusion->SetZoom(1.2);
  illusion->Update();
  ASSERT_STREQ(illusion->GetFailedStage(), "");
  EXPECT_FALSE(StagesExecuted(illusion)["orient"]);
  illusion->SetZoom(0.5); // a factor 3 from the tiles: beyond the tolerance
  illusion->Update();
  EXPECT_TRUE(StagesExecuted(illusion)["orient"]);
}

// A new input runs everything again; a failed update drops the cache, and
// the next one runs everything and gives the first picture again.
TEST_F(RapIllusionCache, InputChangesAndFailuresRunEverything)
{
  auto illusion = NewIllusion(this->Mesh);
  illusion->Update();
  ASSERT_STREQ(illusion->GetFailedStage(), "");

  vtkPoints* points = this->Mesh->GetPoints();
  double p[3];
  points->GetPoint(0, p);
  p[0] += 1e-3 * this->Mesh->GetLength();
  points->SetPoint(0, p);
  points->Modified();
  illusion->Update();
  ASSERT_STREQ(illusion->GetFailedStage(), "");
  for (const char* stage : { "crest lines", "propagate", "orient", "flow adjust" })
  {
    EXPECT_TRUE(StagesExecuted(illusion)[stage]) << stage;
  }

  illusion->SetFieldSource(vtkRAPIllusion::FIELD_VECTORS);
  illusion->SetFieldArrayName("NoSuchArray");
  const int warnings = vtkObject::GetGlobalWarningDisplay();
  vtkObject::GlobalWarningDisplayOff();
  illusion->Update();
  vtkObject::SetGlobalWarningDisplay(warnings);
  EXPECT_STREQ(illusion->GetFailedStage(), "field");
  illusion->SetFieldSource(vtkRAPIllusion::FIELD_CREST);
  illusion->Update();
  ASSERT_STREQ(illusion->GetFailedStage(), "");
  for (const char* stage : { "crest lines", "propagate", "orient", "flow adjust" })
  {
    EXPECT_TRUE(StagesExecuted(illusion)[stage]) << stage;
  }
  auto fresh = NewIllusion(this->Mesh);
  fresh->Update();
  EXPECT_LT(DifferentShare(illusion->GetOutput(), fresh->GetOutput()), 0.002);
}

// A reused stage's warnings stay in GetWarningText().
TEST_F(RapIllusionCache, ReusedStagesKeepTheirWarnings)
{
  // A face with no area (two corners at one point): the stages drop it and
  // say so.
  vtkNew<vtkPolyData> mesh;
  mesh->DeepCopy(this->Mesh);
  vtkNew<vtkIdList> ids;
  mesh->GetPolys()->GetCellAtId(0, ids);
  const vtkIdType flat[3] = { ids->GetId(0), ids->GetId(0), ids->GetId(1) };
  mesh->GetPolys()->InsertNextCell(3, flat);
  auto illusion = NewIllusion(mesh);
  illusion->Update();
  const std::string text = illusion->GetWarningText();
  illusion->SetShadingMode(vtkRAPMapper::GOOCH);
  illusion->Update();
  ASSERT_STREQ(illusion->GetFailedStage(), "") << illusion->GetLastErrorText();
  EXPECT_FALSE(text.empty());
  EXPECT_EQ(text, illusion->GetWarningText());
  EXPECT_FALSE(StagesExecuted(illusion)["propagate"]);
}

// ReuseMesh (what vtkRAPInteractiveView turns on): after the curves change
// on the same surface (a crest line removed, the rest without their mesh
// locations, as a curve edit gives them), the orientation runs again on its
// kept surface structures (GetMeshReused), and the processed mesh and the
// picture are a fresh object's (without ReuseMesh, which builds them each
// time), array for array.
TEST_F(RapIllusionCache, ReusedMeshGivesAFreshObjectsPicture)
{
  auto crests = NewIllusion(this->Mesh);
  crests->Update();
  ASSERT_STREQ(crests->GetFailedStage(), "") << crests->GetLastErrorText();
  vtkNew<vtkPolyData> curvesA;
  curvesA->DeepCopy(crests->GetSalientCurves());
  ASSERT_GT(curvesA->GetNumberOfLines(), 3);
  // All lines but the first, the points alone.
  vtkSmartPointer<vtkPolyData> curvesB = WithoutFirstLine(curvesA, false);
  auto curvesIllusion = [&](vtkPolyData* curves) {
    auto illusion = NewIllusion(this->Mesh);
    illusion->SetFieldSource(vtkRAPIllusion::FIELD_CURVES);
    illusion->SetCurvesData(curves);
    return illusion;
  };
  auto kept = curvesIllusion(curvesA);
  kept->ReuseMeshOn();
  kept->Update();
  ASSERT_STREQ(kept->GetFailedStage(), "") << kept->GetLastErrorText();
  kept->SetCurvesData(curvesB);
  kept->Update();
  ASSERT_STREQ(kept->GetFailedStage(), "") << kept->GetLastErrorText();
  auto ran = StagesExecuted(kept);
  EXPECT_TRUE(ran["propagate"]);
  EXPECT_TRUE(ran["orient"]);
  EXPECT_TRUE(kept->GetMeshReused()) << "both stages read their kept meshes";

  auto fresh = curvesIllusion(curvesB);
  fresh->Update();
  ASSERT_STREQ(fresh->GetFailedStage(), "") << fresh->GetLastErrorText();
  EXPECT_EQ(kept->GetNumberOfRegions(), fresh->GetNumberOfRegions());
  EXPECT_EQ(kept->GetOppositeShare(), fresh->GetOppositeShare());
  ExpectSameBits(kept->GetProcessedMesh(), fresh->GetProcessedMesh(), "processed mesh");
  EXPECT_EQ(DifferentShare(Picture(kept), Picture(fresh)), 0.0);

  // Without ReuseMesh the stages build their meshes at every update.
  EXPECT_FALSE(fresh->GetMeshReused());
  fresh->SetCurvesData(curvesA);
  fresh->Update();
  ASSERT_STREQ(fresh->GetFailedStage(), "") << fresh->GetLastErrorText();
  EXPECT_TRUE(StagesExecuted(fresh)["orient"]);
  EXPECT_FALSE(fresh->GetMeshReused());
}
