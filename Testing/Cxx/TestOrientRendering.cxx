// The chain vtkRAPOrient -> vtkRAPMapper on a triangle mesh (the built-in
// flower, triangulated, without its own parameterisation): the rendered RAP
// tiles must move along the field. Decoded from the picture, which is also
// written to the build folder (TestOrientRendering.png) to be looked at.
#include "rapMath.h"
#include "rapRenderFixture.h"
#include "vtkRAPFlowerSource.h"
#include "vtkRAPMapper.h"
#include "vtkRAPOrient.h"

#include "vtkActor.h"
#include "vtkCellData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"

#include <cmath>

using namespace rap;
using namespace rap::test;

namespace
{
constexpr double kPi = rap::Pi;
}

class OrientRenderingTest : public OffscreenRenderTest
{
};

TEST_F(OrientRenderingTest, TilesOnTrianglesMoveAlongTheField)
{
  vtkNew<vtkRAPFlowerSource> flower;
  flower->OutputTrianglesOn();
  flower->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(flower->GetOutput());
  mesh->GetCellData()->RemoveArray("RAPCornerCoordinates");

  // PetalDirection as a vector field: seen from above it runs out from the heart.
  vtkNew<vtkRAPOrient> orient;
  orient->SetInputData(mesh);
  orient->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "PetalDirection");
  orient->SetSymmetry(1);
  orient->SetRAPSize(0.12);
  vtkNew<vtkRAPMapper> mapper;
  mapper->SetInputConnection(orient->GetOutputPort());
  mapper->SetShadingModeToNone();
  this->CatchErrors(mapper);
  this->AddActor(mapper);
  this->LookDown(0.0, 0.0, 1.05);
  const RGBImage image = this->Render();
  WritePNG(image, RAP_TEST_OUTPUT_DIR "/TestOrientRendering.png");
  EXPECT_TRUE(this->Errors.empty()) << this->Errors[0];
  EXPECT_FALSE(orient->GetUsedQuadCells());

  // Block by block: decoded motion against the radial direction seen from above,
  // away from the heart's centre where the field turns fast.
  const double block = 32.0;
  std::vector<double> errors;
  const double scale = image.Height / 2.1; // pixels per world unit
  for (int by = 0; by + block <= image.Height; by += block)
  {
    for (int bx = 0; bx + block <= image.Width; bx += block)
    {
      const Motion m = DecodeMotion(image, bx, by, bx + block, by + block, PatternStyle().Colours);
      const double x = (bx + block / 2 - image.Width / 2) / scale;
      const double y = (by + block / 2 - image.Height / 2) / scale;
      if (m.Pairs < 400 || m.Strength <= 0.0 || std::hypot(x, y) < 0.25)
      {
        continue;
      }
      errors.push_back(AngleDifference(m.Angle, std::atan2(y, x)) * 180.0 / kPi);
    }
  }
  ASSERT_GT(errors.size(), 60u);
  EXPECT_LE(Median(errors), 20.0);
  int within = 0;
  for (double e : errors)
  {
    within += e < 45.0 ? 1 : 0;
  }
  EXPECT_GE(within, 0.75 * errors.size()) << within << " of " << errors.size();
}
