// vtkRAPInteractiveView driven as a user would drive it: mouse and key events
// sent to the interactor of an on-screen window (Xvfb), and what the window
// shows afterwards. After an orbit stops, the window shows, pixel for pixel,
// the picture a fresh vtkRAPIllusion makes for that camera, and only the
// view-dependent stages ran; during the drag it shows the fast mapper view;
// each key changes the setting it names and the picture with it; the save
// key writes a PNG of RAP bands.
#include "rapPatterns.h"
#include "rapTestIllusion.h"
#include "rapTestImages.h"
#include "rapTestShapes.h"
#include "vtkRAPIllusion.h"
#include "vtkRAPInteractiveView.h"
#include "vtkRAPMapper.h"
#include "vtkRAPPatternSource.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <vtksys/SystemTools.hxx>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

using namespace rap::test;

namespace {
const int kWidth = 360, kHeight = 270;

// Share of a block's pixels that are the plain mid-grey background.
double GreyShare(const RGBImage& image, int x0, int y0, int size)
{
  int grey = 0;
  for (int y = y0; y < y0 + size; ++y)
  {
    for (int x = x0; x < x0 + size; ++x)
    {
      const std::uint8_t* p = image.At(x, y);
      grey +=
        std::abs(p[0] - 127.5) < 2 && std::abs(p[1] - 127.5) < 2 && std::abs(p[2] - 127.5) < 2;
    }
  }
  return static_cast<double>(grey) / (size * size);
}

// The four corners' grey share (the model sits in the middle).
double CornerGreyShare(const RGBImage& image)
{
  const int s = 24;
  return 0.25 * (GreyShare(image, 0, 0, s) + GreyShare(image, image.Width - s, 0, s) +
                  GreyShare(image, 0, image.Height - s, s) +
                  GreyShare(image, image.Width - s, image.Height - s, s));
}
}

class RapInteractiveView
  : public ::testing::Test
  , protected InteractiveWindow
{
protected:
  void SetUp() override
  {
    this->Mesh = MakeShape(Shape::NoisyBlob, 3000);
    this->Window->SetMultiSamples(0);
    this->Open(kWidth, kHeight);
    vtkRAPIllusion* illusion = this->View->GetIllusion();
    illusion->SetInputData(this->Mesh);
    illusion->SetRAPSize(20);
    this->Interactor->Initialize();
    ASSERT_TRUE(this->View->Initialize()) << this->View->GetStatusText();
  }

  // A left-button drag from (x0, y0) to (x1, y1) in steps, as the X server
  // would send it; what the window showed just before the release.
  RGBImage Drag(int x0, int y0, int x1, int y1)
  {
    this->Interactor->SetEventInformation(x0, y0);
    this->Interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent);
    for (int i = 1; i <= 8; ++i)
    {
      this->Interactor->SetEventInformation(x0 + (x1 - x0) * i / 8, y0 + (y1 - y0) * i / 8);
      this->Interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
    }
    const RGBImage during = Capture(this->Window);
    this->DragShowedPicture = this->View->GetShowingPicture();
    this->Interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
    return during;
  }

  // A fresh illusion with the view's settings, through a copy of its camera.
  vtkSmartPointer<vtkImageData> Fresh(bool background = true)
  {
    vtkNew<vtkCamera> camera;
    camera->DeepCopy(this->View->GetRenderer()->GetActiveCamera());
    vtkNew<vtkRAPIllusion> fresh;
    fresh->SetInputData(this->Mesh);
    fresh->SetRAPSize(20);
    fresh->SetImageSize(kWidth, kHeight);
    fresh->SetBackgroundFlow(background);
    fresh->SetUserCamera(camera);
    fresh->Update();
    EXPECT_STREQ(fresh->GetFailedStage(), "") << fresh->GetLastErrorText();
    auto picture = vtkSmartPointer<vtkImageData>::New();
    picture->DeepCopy(fresh->GetOutput());
    return picture;
  }

  vtkSmartPointer<vtkPolyData> Mesh;
  bool DragShowedPicture = true;
};

// The first picture fills the window texel for texel, under the help
// overlay; 'h' hides the overlay.
TEST_F(RapInteractiveView, ThePictureFillsTheWindowAndTheHelpOverlaysIt)
{
  ASSERT_TRUE(this->View->GetShowingPicture());
  ASSERT_NE(this->View->GetPicture(), nullptr);
  const RGBImage withHelp = Capture(this->Window);
  const RGBImage picture = FromImageData(this->View->GetPicture());
  EXPECT_GT(DifferentShare(withHelp, picture), 0.01) << "the help text covers a corner";
  EXPECT_NE(this->View->GetHelpText().find("background flow"), std::string::npos);
  this->Key('h');
  EXPECT_FALSE(this->View->GetShowHelp());
  EXPECT_LT(DifferentShare(Capture(this->Window), picture, 2), 1e-4);
}

// An orbit: the mapper view while dragging (plain background), then the
// picture of a fresh illusion for the new camera, made by the view-dependent
// stages alone.
TEST_F(RapInteractiveView, OrbitStopShowsTheFreshPictureForTheNewCamera)
{
  this->Key('h');
  const RGBImage before = Capture(this->Window);
  EXPECT_LT(CornerGreyShare(before), 0.5) << "the background flow fills the corners";
  double position[3];
  this->View->GetRenderer()->GetActiveCamera()->GetPosition(position);

  const RGBImage during = this->Drag(kWidth / 2, kHeight / 2, kWidth / 2 + 90, kHeight / 2 + 30);
  EXPECT_FALSE(this->DragShowedPicture);
  EXPECT_GT(CornerGreyShare(during), 0.99) << "the drag view has no background flow";

  ASSERT_TRUE(this->View->GetShowingPicture()) << this->View->GetStatusText();
  const double* moved = this->View->GetRenderer()->GetActiveCamera()->GetPosition();
  EXPECT_GT(
    std::sqrt(vtkMath::Distance2BetweenPoints(position, moved)), 0.2 * this->Mesh->GetLength())
    << "the drag orbited the camera";
  auto executed = StagesExecuted(this->View->GetIllusion());
  for (const char* stage : { "crest lines", "propagate", "orient" })
  {
    EXPECT_FALSE(executed[stage]) << stage << " ran for an orbit";
  }
  for (const char* stage : { "flow adjust", "render", "enhance" })
  {
    EXPECT_TRUE(executed[stage]) << stage << " did not run";
  }
  const RGBImage after = Capture(this->Window);
  EXPECT_GT(DifferentShare(before, after), 0.05) << "the view changed";
  EXPECT_LT(DifferentShare(after, FromImageData(this->View->GetPicture()), 2), 1e-4);
  EXPECT_LT(DifferentShare(after, FromImageData(this->Fresh())), 0.002);
}

// Keys change their settings, and the picture shows it: 'b' leaves a plain
// background (a fresh illusion's without background flow), 'p' the next
// pattern, '+' a larger RAP (re-tiled); 'r' goes back to the first camera. The style's
// own meanings of these keys (wireframe, pick, reset camera) do not happen.
TEST_F(RapInteractiveView, KeysToggleTheirSettings)
{
  this->Key('h');
  vtkRAPIllusion* illusion = this->View->GetIllusion();
  const RGBImage home = Capture(this->Window);
  this->Key('b');
  EXPECT_FALSE(illusion->GetBackgroundFlow());
  const RGBImage plain = Capture(this->Window);
  EXPECT_GT(CornerGreyShare(plain), 0.99);
  EXPECT_LT(DifferentShare(plain, FromImageData(this->Fresh(false))), 0.002);
  auto executed = StagesExecuted(illusion);
  EXPECT_FALSE(executed["orient"]);
  EXPECT_FALSE(executed["flow adjust"]);
  EXPECT_TRUE(executed["render"]);

  const int pattern = illusion->GetUsedPatternType();
  this->Key('p');
  EXPECT_EQ(illusion->GetUsedPatternType(), (pattern + 1) % (vtkRAPPatternSource::DIAMOND + 1));
  EXPECT_GT(DifferentShare(plain, Capture(this->Window)), 0.02);

  this->Key('s');
  EXPECT_EQ(illusion->GetShadingMode(), vtkRAPMapper::GOOCH);
  this->Key('+');
  EXPECT_DOUBLE_EQ(illusion->GetRAPSize(), 25.0);
  EXPECT_TRUE(StagesExecuted(illusion)["orient"]) << "a new RAP size re-tiles";
  this->Key('-');
  EXPECT_DOUBLE_EQ(illusion->GetRAPSize(), 20.0);
  this->Key('l');
  EXPECT_TRUE(illusion->GetLIC());
  this->Key('u');
  EXPECT_TRUE(illusion->GetUnsharpMask());
  this->Key('w'); // the style would turn the actors to wireframe
  vtkActorCollection* actors = this->View->GetRenderer()->GetActors();
  actors->InitTraversal();
  for (vtkActor* actor = actors->GetNextActor(); actor; actor = actors->GetNextActor())
  {
    EXPECT_EQ(actor->GetProperty()->GetRepresentation(), VTK_SURFACE);
  }

  this->Drag(kWidth / 2, kHeight / 2, kWidth / 2 - 60, kHeight / 2 + 60);
  this->Key('r');
  for (char key : { 'b', 'p', 'p', 'p', 's', 's', 'l', 'u' })
  {
    this->Key(key); // back to the first settings
  }
  EXPECT_LT(DifferentShare(Capture(this->Window), home), 0.002);
}

// 'w' writes the picture on screen as a PNG of RAP bands.
TEST_F(RapInteractiveView, SaveKeyWritesThePictureAsPNG)
{
  const std::string path = std::string(RAP_TEST_OUTPUT_DIR) + "/interactive_view_snapshot.png";
  vtksys::SystemTools::RemoveFile(path);
  this->View->SetSnapshotFileName(path.c_str());
  this->Drag(kWidth / 2, kHeight / 2, kWidth / 2 + 40, kHeight / 2);
  this->Key('w');
  EXPECT_NE(std::string(this->View->GetStatusText()).find("wrote"), std::string::npos);
  ASSERT_TRUE(vtksys::SystemTools::FileExists(path));
  const RGBImage saved = ReadPNG(path);
  EXPECT_EQ(DifferentShare(saved, FromImageData(this->View->GetPicture()), 0), 0.0);
  const auto bands = BandFractions(saved, rap::PatternStyle().Colours);
  for (int b = 0; b < 4; ++b)
  {
    EXPECT_GT(bands[b], 0.03) << "band " << b;
  }
  // A folder that does not exist: the status line says so, nothing crashes.
  EXPECT_FALSE(this->View->SaveSnapshot("/no/such/folder/view.png"));
  EXPECT_NE(std::string(this->View->GetStatusText()).find("cannot write"), std::string::npos);
}

// A camera that looks away from the surface: the update fails with the
// illusion's stage and reason on the status line, the window keeps the
// mapper view, and 'r' brings the picture back.
TEST_F(RapInteractiveView, AFailedUpdateSaysWhyAndResetRecovers)
{
  vtkCamera* camera = this->View->GetRenderer()->GetActiveCamera();
  camera->Yaw(180.0);
  EXPECT_FALSE(this->View->UpdatePicture());
  EXPECT_EQ(
    std::string(this->View->GetStatusText()).rfind("render: the surface covers no pixel", 0), 0u)
    << this->View->GetStatusText();
  EXPECT_FALSE(this->View->GetShowingPicture());
  this->Key('r');
  EXPECT_TRUE(this->View->GetShowingPicture()) << this->View->GetStatusText();
  this->Key('h');
  EXPECT_LT(DifferentShare(Capture(this->Window), FromImageData(this->Fresh())), 0.002);
}

// Settings that cannot work: Initialize fails with the illusion's reason and
// nothing crashes afterwards (keys, a drag).
TEST(RapInteractiveViewBadInput, MissingArraySaysWhy)
{
  InteractiveWindow live;
  live.Open(200, 150);
  vtkRenderWindowInteractor* interactor = live.Interactor;
  vtkRAPInteractiveView* view = live.View;
  view->GetIllusion()->SetInputData(MakeShape(Shape::NoisyBlob, 1000));
  view->GetIllusion()->SetFieldSource(vtkRAPIllusion::FIELD_VECTORS);
  view->GetIllusion()->SetFieldArrayName("Nope");
  interactor->Initialize();
  EXPECT_FALSE(view->Initialize());
  EXPECT_NE(std::string(view->GetStatusText()).find("field: the mesh has no point array 'Nope'"),
    std::string::npos)
    << view->GetStatusText();
  EXPECT_EQ(view->GetPicture(), nullptr);
  EXPECT_FALSE(view->SaveSnapshot("never.png"));
  EXPECT_TRUE(view->HandleKey('b'));
  interactor->SetEventInformation(100, 75);
  interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  interactor->SetEventInformation(140, 75);
  interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
  interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
  EXPECT_FALSE(view->GetShowingPicture());
}
