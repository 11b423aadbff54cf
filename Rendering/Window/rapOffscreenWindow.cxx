#include "rapOffscreenWindow.h"

#include "vtkAutoInit.h"
#include "vtkRenderWindow.h"
#include "vtkRenderingOpenGLConfigure.h" // for VTK_USE_X

#ifdef VTK_USE_X
#include <X11/Xlib.h>
#endif

#include <chrono>
#include <cstdlib>
#include <mutex>
#include <thread>

// Whoever links vtkRAP gets VTK's OpenGL2 factories for these windows.
VTK_MODULE_INIT(vtkRenderingOpenGL2);

namespace rap
{

vtkSmartPointer<vtkRenderWindow> NewOffscreenRenderWindow(std::string& error)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
#ifdef VTK_USE_X
  if (window->IsA("vtkXOpenGLRenderWindow"))
  {
    static std::mutex mutex;
    static Display* display = nullptr;
    std::lock_guard<std::mutex> lock(mutex);
    const char* name = std::getenv("DISPLAY");
    if (!display)
    {
      if (!name || !*name)
      {
        error = "no X display to render on (DISPLAY is not set; start Xvfb, e.g. with xvfb-run)";
        return nullptr;
      }
      for (int attempt = 0; attempt < 50 && !display; ++attempt)
      {
        display = XOpenDisplay(name);
        if (!display)
        {
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
      }
      if (!display)
      {
        error = std::string("cannot connect to the X display '") + name + "'";
        return nullptr;
      }
    }
    window->SetDisplayId(display);
  }
#endif
  window->SetOffScreenRendering(1);
  return window;
}

} // namespace rap
