// GoogleTest fixture for offscreen rendering tests: one offscreen window with
// a mid-grey renderer and a parallel camera looking along -Z with +Y up, so
// that world x, y map to image x, y. The test command starts Xvfb (see
// Testing/run.sh); without a display the fixture fails with a clear message.
#ifndef rapRenderFixture_h
#define rapRenderFixture_h

#include "rapTestImages.h"

#include "vtkCallbackCommand.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

class vtkActor;
class vtkMapper;
class vtkObject;
class vtkRenderWindow;
class vtkRenderer;

namespace rap
{
namespace test
{

class OffscreenRenderTest : public ::testing::Test
{
protected:
  void SetUp() override;
  void TearDown() override;

  /** Window size in pixels (call before the first Render). */
  void SetSize(int width, int height);
  /** Add an actor for mapper; returns it. */
  vtkActor* AddActor(vtkMapper* mapper);
  /** Parallel camera looking along -Z at (cx, cy), showing halfHeight above and below. */
  void LookDown(double cx, double cy, double halfHeight);
  RGBImage Render();

  /** Collect vtkErrorMacro messages of object instead of printing them. */
  void CatchErrors(vtkObject* object);
  std::vector<std::string> Errors;

  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkNew<vtkCallbackCommand> ErrorCatcher;
};

} // namespace test
} // namespace rap

#endif
