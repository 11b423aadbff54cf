/**
 * @file    rapOffscreenWindow.h
 * @brief   An offscreen render window that fails with a message, not an abort.
 *
 * VTK's X11 render window aborts the process when it cannot connect to the
 * display, and an X server may refuse a connection that comes right after
 * another one closed. NewOffscreenRenderWindow() connects once per process,
 * retrying for a moment, and hands that one connection to every window it
 * makes (the connection lives until the process ends). Without a usable
 * display it returns nullptr and says why.
 */
#ifndef rapOffscreenWindow_h
#define rapOffscreenWindow_h

#include "vtkRAPRenderingModule.h" // for export macro
#include "vtkSmartPointer.h"       // for vtkSmartPointer

#include <string>

class vtkRenderWindow;

namespace rap
{
VTKRAPRENDERING_EXPORT vtkSmartPointer<vtkRenderWindow> NewOffscreenRenderWindow(
  std::string& error);
}

#endif
