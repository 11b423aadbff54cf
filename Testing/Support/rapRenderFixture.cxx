#include "rapRenderFixture.h"

#include "rapOffscreenWindow.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"


namespace rap
{
namespace test
{

void OffscreenRenderTest::SetUp()
{
  std::string error;
  this->Window = NewOffscreenRenderWindow(error);
  if (!this->Window)
  {
    GTEST_FAIL() << error << " - run the rendering tests through Testing/run.sh, which starts Xvfb";
  }
  this->Window->SetMultiSamples(0);
  this->Window->SetSize(512, 512);
  this->Renderer = vtkSmartPointer<vtkRenderer>::New();
  this->Renderer->SetBackground(0.5, 0.5, 0.5);
  this->Window->AddRenderer(this->Renderer);
  this->ErrorCatcher->SetClientData(this);
  this->ErrorCatcher->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    auto* self = static_cast<OffscreenRenderTest*>(client);
    self->Errors.emplace_back(call ? static_cast<const char*>(call) : "");
  });
}

void OffscreenRenderTest::TearDown()
{
  this->Renderer = nullptr;
  this->Window = nullptr;
}

void OffscreenRenderTest::SetSize(int width, int height)
{
  this->Window->SetSize(width, height);
}

vtkActor* OffscreenRenderTest::AddActor(vtkMapper* mapper)
{
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  this->Renderer->AddActor(actor);
  return actor;
}

void OffscreenRenderTest::LookDown(double cx, double cy, double halfHeight)
{
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetPosition(cx, cy, 10.0);
  camera->SetFocalPoint(cx, cy, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(halfHeight);
  camera->SetClippingRange(1.0, 100.0);
}

RGBImage OffscreenRenderTest::Render()
{
  this->Window->Render();
  return Capture(this->Window);
}

void OffscreenRenderTest::CatchErrors(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this->ErrorCatcher);
}

} // namespace test
} // namespace rap
