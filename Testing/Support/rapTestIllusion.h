// Helpers for tests of vtkRAPIllusion's cached chain and of the views built
// on it (vtkRAPInteractiveView).
#ifndef rapTestIllusion_h
#define rapTestIllusion_h

#include "vtkRAPInteractiveView.h"

#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"

#include <map>
#include <string>

class vtkRAPIllusion;

namespace rap {
namespace test {

/** Which stages executed in the illusion's last update, by name (GetStageExecuted). */
std::map<std::string, bool> StagesExecuted(vtkRAPIllusion* illusion);

/**
 * A live window as the program opens it: a vtkRAPInteractiveView on an
 * interactor with a trackball-camera style in a render window. Open() sizes
 * the window and wires them; the caller sets the window's other settings
 * (multisampling, offscreen), the view's illusion, and initialises.
 */
struct InteractiveWindow
{
  void Open(int width, int height);
  /** A key typed, as the X server sends it: press, char and release events. */
  void Key(char key);

  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> Style;
  vtkNew<vtkRAPInteractiveView> View;
};

} // namespace test
} // namespace rap

#endif
