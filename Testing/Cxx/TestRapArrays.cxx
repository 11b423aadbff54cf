// vtkRAPArrays, the contract between the stages: every stage's output carries
// each array of the contract under its default name, with the contract's
// association and shape; the sign rule and the tile-frame rule that orient
// and the mapper share (rapTileFrame) against brute force.
#include "rapMath.h"
#include "rapTestChain.h"
#include "vtkRAPArrays.h"

#include "rapTileFrame.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCrestLines.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFlowAdjust.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPrincipalCurvatures.h"
#include "vtkRAPFlowerSource.h"
#include "vtkRAPOrient.h"
#include "vtkTensorFieldPropagate.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <set>
#include <string>

namespace
{
constexpr double kPi = rap::Pi;

// The arrays a data set carries that the contract names, checked by Find.
void ExpectCarries(vtkPolyData* data, std::initializer_list<int> arrays, const char* stage)
{
  for (int a : arrays)
  {
    std::string error;
    vtkDataArray* found = vtkRAPArrays::Find(data, a, nullptr, error);
    EXPECT_NE(found, nullptr) << stage << " lacks " << vtkRAPArrays::GetName(a) << " " << error;
    EXPECT_TRUE(error.empty()) << error;
    EXPECT_STREQ(vtkRAPArrays::GetProducer(a), stage);
  }
}
}

TEST(RapArrays, TableIsComplete)
{
  std::set<std::string> names;
  for (int a = 0; a < vtkRAPArrays::NUMBER_OF_ARRAYS; ++a)
  {
    ASSERT_NE(vtkRAPArrays::GetName(a), nullptr);
    EXPECT_TRUE(names.insert(vtkRAPArrays::GetName(a)).second)
      << "twice: " << vtkRAPArrays::GetName(a);
    EXPECT_EQ(vtkRAPArrays::FromName(vtkRAPArrays::GetName(a)), a);
    const int association = vtkRAPArrays::GetAssociation(a);
    EXPECT_TRUE(association == vtkDataObject::POINT || association == vtkDataObject::CELL);
    EXPECT_GE(
      vtkRAPArrays::GetMaximumNumberOfComponents(a), vtkRAPArrays::GetMinimumNumberOfComponents(a));
    EXPECT_GE(vtkRAPArrays::GetMinimumNumberOfComponents(a), 1);
  }
  EXPECT_EQ(vtkRAPArrays::GetName(vtkRAPArrays::NUMBER_OF_ARRAYS), nullptr);
  EXPECT_EQ(vtkRAPArrays::GetName(-1), nullptr);
  EXPECT_EQ(vtkRAPArrays::FromName("NoSuchArray"), -1);
  EXPECT_EQ(vtkRAPArrays::FromName(nullptr), -1);
}

// Each stage's defaults are the contract's names, and its output carries
// them in the contract's shape: crest lines -> propagate -> orient -> flow
// adjustment on the flower.
TEST(RapArrays, EveryStageWritesTheContract)
{
  rap::test::FlowerCrestLines chain;
  vtkRAPFlowerSource* flower = chain.Flower;
  vtkCrestLines* crests = chain.Crests;
  vtkNew<vtkTensorFieldPropagate> propagate;
  propagate->SetInputConnection(flower->GetOutputPort());
  propagate->SetCurvesConnection(crests->GetOutputPort());
  vtkNew<vtkRAPOrient> orient;
  orient->SetInputConnection(propagate->GetOutputPort());
  orient->SetCurvesConnection(crests->GetOutputPort());
  orient->SetRAPSize(0.15);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0.0, 0.0, 5.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  vtkNew<vtkFlowAdjust> adjust;
  adjust->SetInputConnection(orient->GetOutputPort(0));
  adjust->SetCurvesConnection(orient->GetOutputPort(2));
  adjust->SetCamera(camera);
  adjust->SetImageSize(200, 200);
  adjust->Update();

  vtkPolyData* curves = crests->GetOutput();
  ASSERT_GT(curves->GetNumberOfCells(), 0);
  using A = vtkRAPArrays;
  vtkNew<vtkPrincipalCurvatures> curvatures;
  curvatures->SetInputConnection(flower->GetOutputPort());
  curvatures->Update();
  ExpectCarries(curvatures->GetOutput(),
    { A::MAX_CURVATURE,
      A::MIN_CURVATURE,
      A::MAX_CURVATURE_DIRECTION,
      A::MIN_CURVATURE_DIRECTION,
      A::CURVATURE_TENSOR,
      A::MAX_CURVATURE_DERIVATIVE,
      A::MIN_CURVATURE_DERIVATIVE },
    "vtkPrincipalCurvatures");
  ExpectCarries(curves,
    { A::CREST_TYPE, A::CREST_STRENGTH, A::CREST_LENGTH, A::CURVE_ID, A::CREST_TANGENT,
      A::SURFACE_EDGE, A::SURFACE_EDGE_WEIGHT },
    "vtkCrestLines");
  ExpectCarries(propagate->GetOutput(),
    { A::FIELD_TENSOR, A::FIELD_DIRECTION, A::FIELD_MAGNITUDE, A::SINGULARITY_INDEX },
    "vtkTensorFieldPropagate");
  ExpectCarries(orient->GetOutput(0),
    { A::RAP_DIRECTION, A::RAP_SIGN, A::REGION_ID, A::RAP_CORNER_COORDINATES, A::RAP_SLICE,
      A::RAP_SINGULAR, A::RAP_MOTION },
    "vtkRAPOrient");
  vtkPolyData* cuts = orient->GetOutput(1);
  ASSERT_GT(cuts->GetNumberOfCells(), 0) << "the flower's open crest lines have continuations";
  ExpectCarries(cuts, { A::CUT_TURN, A::CONTINUES_CURVE }, "vtkRAPOrient");
  ExpectCarries(adjust->GetOutput(0), { A::FLOW_REVERSED }, "vtkFlowAdjust");
  ASSERT_GT(adjust->GetOutput(1)->GetNumberOfCells(), 0);
  ExpectCarries(adjust->GetOutput(1), { A::OPPOSITION_ANGLE, A::OPPOSITION }, "vtkFlowAdjust");

  // Find reports a wrong shape in one line naming the array, and nothing
  // for an absent array.
  std::string error;
  EXPECT_EQ(A::Find(orient->GetOutput(0), A::RAP_DIRECTION, "RAPSign", error), nullptr);
  EXPECT_NE(error.find("'RAPSign' has 1 components; expected 3"), std::string::npos) << error;
  EXPECT_EQ(A::Find(orient->GetOutput(0), A::RAP_SLICE, "NoSuchArray", error), nullptr);
  EXPECT_TRUE(error.empty());
  vtkNew<vtkPolyData> fewer;
  fewer->ShallowCopy(orient->GetOutput(0));
  vtkNew<vtkPolyData> half;
  half->SetPoints(fewer->GetPoints());
  half->GetCellData()->AddArray(fewer->GetCellData()->GetArray("RAPSlice"));
  EXPECT_EQ(A::Find(half, A::RAP_SLICE, nullptr, error), nullptr);
  EXPECT_NE(error.find("tuples for 0 cells; it needs one per cell"), std::string::npos) << error;
}

// FindField: the one shape rule for a field to tile along (vtkRAPOrient's
// input array 0, vtkRAPIllusion's vectors and tensors): 3 components for
// vectors, 6 or 9 for tensors, either for -1, one tuple per point.
TEST(RapArrays, FindFieldChecksTheFieldShapes)
{
  using A = vtkRAPArrays;
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(4);
  mesh->SetPoints(points);
  for (int comps : { 1, 2, 3, 4, 5, 6, 7, 8, 9 })
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(("F" + std::to_string(comps)).c_str());
    a->SetNumberOfComponents(comps);
    a->SetNumberOfTuples(4);
    mesh->GetPointData()->AddArray(a);
  }
  vtkNew<vtkDoubleArray> shortField;
  shortField->SetName("Short");
  shortField->SetNumberOfComponents(3);
  shortField->SetNumberOfTuples(3);
  mesh->GetPointData()->AddArray(shortField);
  for (int comps = 1; comps <= 9; ++comps)
  {
    const std::string name = "F" + std::to_string(comps);
    for (int kind : { -1, int(A::FIELD_DIRECTION), int(A::FIELD_TENSOR) })
    {
      const bool vectors = comps == 3 && kind != A::FIELD_TENSOR;
      const bool tensors = (comps == 6 || comps == 9) && kind != A::FIELD_DIRECTION;
      std::string error;
      vtkDataArray* found = A::FindField(mesh, name.c_str(), kind, error);
      EXPECT_EQ(found != nullptr, vectors || tensors) << name << " kind " << kind;
      EXPECT_EQ(error.empty(), vectors || tensors) << name << " kind " << kind << ": " << error;
      if (!error.empty())
      {
        EXPECT_EQ(
          error.find("point array '" + name + "' has " + std::to_string(comps) + " components; "),
          0u)
          << error;
      }
    }
  }
  std::string error;
  EXPECT_EQ(A::FindField(mesh, "Short", -1, error), nullptr);
  EXPECT_EQ(error, "point array 'Short' has 3 tuples for 4 points; it needs one per point");
  EXPECT_EQ(A::FindField(mesh, "Absent", -1, error), nullptr);
  EXPECT_TRUE(error.empty());
  // The tensor entry of the contract takes 6 or 9 components, not 7 or 8.
  EXPECT_EQ(A::Find(mesh, A::FIELD_TENSOR, "F7", error), nullptr);
  EXPECT_NE(error.find("expected 6 (XX YY ZZ XY YZ XZ) or 9"), std::string::npos) << error;
  EXPECT_NE(A::Find(mesh, A::FIELD_TENSOR, "F6", error), nullptr);
  EXPECT_EQ(
    A::DescribeArrays(mesh, vtkDataObject::POINT), "F1, F2, F3, F4, F5, F6, F7, F8, F9, Short");
  EXPECT_EQ(A::DescribeArrays(mesh, vtkDataObject::CELL), "none");
}

// The input-array side of the contract: SetInputArray asks a stage for an
// array in the contract's association (the default name, another one, or
// none), GetInputArrayName tells what it asks for, FindInput reads it back
// through Find with the input index in the message.
TEST(RapArrays, InputArraysThroughSetInputArrayToProcess)
{
  using A = vtkRAPArrays;
  vtkNew<vtkFlowAdjust> stage;
  // The stages' defaults are the contract's names.
  EXPECT_STREQ(A::GetInputArrayName(stage, vtkFlowAdjust::REGION_INPUT), "RegionId");
  EXPECT_STREQ(A::GetInputArrayName(stage, vtkFlowAdjust::DIRECTION_INPUT), "RAPDirection");
  vtkNew<vtkRAPOrient> orient;
  EXPECT_STREQ(orient->GetSurfaceEdgeArrayName(), "SurfaceEdge");
  EXPECT_STREQ(A::GetInputArrayName(orient, 0), "FieldTensor");
  vtkNew<vtkCrestLines> crests;
  EXPECT_STREQ(A::GetInputArrayName(crests, 4), "MaxCurvatureDerivative");
  vtkNew<vtkTensorFieldPropagate> propagate;
  EXPECT_STREQ(propagate->GetSurfaceEdgeWeightArrayName(), "SurfaceEdgeWeight");
  EXPECT_EQ(propagate->GetConstraintMaskArrayName(), nullptr);

  vtkNew<vtkPolyData> data;
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(4);
  data->SetPoints(points);
  vtkNew<vtkDoubleArray> zone;
  zone->SetName("Zone");
  zone->SetNumberOfTuples(4);
  zone->Fill(1.0);
  data->GetPointData()->AddArray(zone);
  std::string error;
  A::SetInputArray(stage, 0, 0, A::RAP_SIGN, "Zone");
  EXPECT_STREQ(A::GetInputArrayName(stage, 0), "Zone");
  EXPECT_EQ(A::FindInput(stage, 0, data, A::RAP_SIGN, error), zone.Get());
  EXPECT_TRUE(error.empty()) << error;
  // Read as a 3-component array: one line with the index and the contract's name.
  A::SetInputArray(stage, 2, 0, A::RAP_DIRECTION, "Zone");
  EXPECT_EQ(A::FindInput(stage, 2, data, A::RAP_DIRECTION, error), nullptr);
  EXPECT_EQ(error, "point array 'Zone' has 1 components; expected 3 (input array 2, RAPDirection)");
  // Asked for as a point array where the contract has a cell array.
  stage->SetInputArrayToProcess(3, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Zone");
  EXPECT_EQ(A::FindInput(stage, 3, data, A::RAP_SLICE, error), nullptr);
  EXPECT_NE(error.find("must be a cell array, not a point array"), std::string::npos) << error;
  // Absent, or asked for none: no array and no error.
  A::SetInputArray(stage, 0, 0, A::RAP_SIGN, "Nowhere");
  EXPECT_EQ(A::FindInput(stage, 0, data, A::RAP_SIGN, error), nullptr);
  EXPECT_TRUE(error.empty());
  const vtkMTimeType before = stage->GetMTime();
  A::SetInputArray(stage, 0, 0, A::RAP_SIGN, "");
  EXPECT_GT(stage->GetMTime(), before);
  EXPECT_EQ(A::GetInputArrayName(stage, 0), nullptr);
  EXPECT_EQ(A::FindInput(stage, 0, data, A::RAP_SIGN, error), nullptr);
  EXPECT_TRUE(error.empty());
  // A null name is the contract's default.
  A::SetInputArray(stage, 0, 0, A::REGION_ID);
  EXPECT_STREQ(stage->GetRegionArrayName(), "RegionId");
}

// The sign rule: UnsignedSlice (what orient writes) and SignedSlice (what
// the mapper reads) are inverses for every number of slices, odd ones too,
// keep -1, and turn by half a turn exactly where the sign sum is negative;
// for an even number each is its own inverse.
TEST(RapArrays, SignRuleRoundTrips)
{
  for (int slices : { 1, 2, 3, 4, 8, 9, 16, 36, 37 })
  {
    for (int s = -1; s < slices; ++s)
    {
      for (double sum : { -3.0, -1.0, 0.0, 1.0, 4.0 })
      {
        const int written = vtkRAPArrays::UnsignedSlice(s, sum, slices);
        EXPECT_EQ(vtkRAPArrays::SignedSlice(written, sum, slices), s) << slices << " " << s;
        const int read = vtkRAPArrays::SignedSlice(s, sum, slices);
        EXPECT_EQ(read, s < 0 ? -1 : sum < 0.0 ? (s + slices / 2) % slices : s);
        if (slices % 2 == 0)
        {
          EXPECT_EQ(written, read);
        }
      }
    }
  }
}

// FitTileFrame recovers an affine map exactly, and SliceOfDirection agrees
// with the brute-force nearest slice of the direction's coordinate angle.
TEST(RapArrays, TileFrameAgainstBruteForce)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial)
  {
    rap::TileFrame truth;
    for (int i = 0; i < 3; ++i)
    {
      truth(i, 0) = u(random);
      truth(i, 1) = u(random);
    }
    if (truth.col(0).cross(truth.col(1)).norm() < 0.05)
    {
      continue;
    }
    const Eigen::Vector3d origin(u(random), u(random), u(random));
    const int n = 3 + trial % 2;
    std::vector<Eigen::Vector2d> q(n);
    std::vector<Eigen::Vector3d> p(n);
    for (int k = 0; k < n; ++k)
    {
      q[k] = Eigen::Vector2d(u(random), u(random)) * 5.0;
      p[k] = origin + truth * q[k];
    }
    rap::TileFrame frame;
    ASSERT_TRUE(rap::FitTileFrame(p.data(), q.data(), p.size(), frame));
    EXPECT_LT((frame - truth).norm(), 1e-9 * truth.norm());
    // A direction in the tile plane at a known coordinate angle.
    const double angle = u(random) * kPi;
    const Eigen::Vector2d dq(std::cos(angle), std::sin(angle));
    const Eigen::Vector3d w = truth * dq * (1.0 + u(random) * 0.5 + 0.6);
    for (int slices : { 4, 8, 16 })
    {
      int best = -1;
      double bestDistance = 10.0;
      for (int s = 0; s < slices; ++s)
      {
        const double d = std::abs(std::remainder(angle - 2.0 * kPi * s / slices, 2.0 * kPi));
        if (d < bestDistance - 1e-12)
        {
          bestDistance = d;
          best = s;
        }
      }
      if (std::abs(bestDistance - kPi / slices) > 1e-6) // not on a tie
      {
        EXPECT_EQ(rap::SliceOfDirection(frame, w, slices), best);
      }
    }
  }
  // Degenerate coordinates (all on a line) and zero directions: undefined.
  const std::vector<Eigen::Vector2d> line = { { 0, 0 }, { 1, 1 }, { 2, 2 } };
  const std::vector<Eigen::Vector3d> pts = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  rap::TileFrame frame;
  EXPECT_FALSE(rap::FitTileFrame(pts.data(), line.data(), 3, frame));
  EXPECT_EQ(rap::SliceOfDirection(frame, Eigen::Vector3d(1, 0, 0), 8), -1);
  const std::vector<Eigen::Vector2d> square = { { 0, 0 }, { 1, 0 }, { 0, 1 } };
  ASSERT_TRUE(rap::FitTileFrame(pts.data(), square.data(), 3, frame));
  EXPECT_EQ(rap::SliceOfDirection(frame, Eigen::Vector3d::Zero(), 8), -1);
  EXPECT_EQ(rap::SliceOfDirection(frame, Eigen::Vector3d(0, 1, 0), 8), 2);
  EXPECT_EQ(rap::SliceOfDirection(frame, Eigen::Vector3d(-1, 0, 0), 8), 4);
}
