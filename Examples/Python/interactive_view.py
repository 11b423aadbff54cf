#!/usr/bin/python3
"""The live illusion window from Python: vtkRAPInteractiveView shows the whole
picture of vtkRAPIllusion (background flow, shading, unsharp mask, LIC) in a
VTK window, and makes it again for the view each time the camera stops; while
you drag, the surface is drawn by vtkRAPMapper alone. The keys are listed on
screen ('w' writes the picture to OUT.png).

    PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 \\
        Examples/Python/interactive_view.py [MESH] [-o OUT.png]

MESH: .vtp, .vtk, .stl, .ply or .obj (default: the built-in flower).
With --script (no user needed, as the test runs it) an orbit and the keys
'l' (LIC on) and 'w' are sent to the interactor instead of waiting for you,
then curve mode: 'c', the mouse over a crest line (highlighted), a click
that removes it, a curve drawn with two clicks on the surface and 'f', and
'v' (the curves saved as OUT-curves.vtp, where 'v' and 'o' save and load
them); the script checks what they did.
--screenshot FILE.png writes the window as it looks after the orbit, help
overlay included, and --curve-screenshot FILE.png as it looks in curve mode
with the new curve drawn and the crest line highlighted.

In the window, 'c' enters curve mode (see vtkRAPInteractiveView.h): click a
crest line to remove it (within 4 pixels of it, where it shows green),
click elsewhere on the surface, or shift-click anywhere on it, to draw a
curve ('f' finishes it, 'x' deletes a point, drag a point to move it), 'v'
saves the curves, which `rap-illusion --field curves:FILE` reads back.
"""
import os
import sys

import vtkrap
from vtkmodules.vtkInteractionStyle import vtkInteractorStyleTrackballCamera
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (the help overlay's text)
import vtkmodules.vtkRenderingUI  # noqa: F401  (the X interactor and its event loop)
from vtkmodules.vtkRenderingCore import (vtkRenderWindow, vtkRenderWindowInteractor,
                                         vtkWindowToImageFilter)


def read_mesh(path):
    from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
    from vtkmodules.vtkIOLegacy import vtkPolyDataReader
    from vtkmodules.vtkIOPLY import vtkPLYReader
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    readers = {".vtp": vtkXMLPolyDataReader, ".vtk": vtkPolyDataReader, ".stl": vtkSTLReader,
               ".ply": vtkPLYReader, ".obj": vtkOBJReader}
    extension = os.path.splitext(path)[1].lower()
    if extension not in readers:
        raise SystemExit("interactive_view: cannot read '%s' (.vtp .vtk .stl .ply .obj)" % path)
    reader = readers[extension]()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def drag(interactor, start, end, steps=8):
    """A left-button drag, as the window system would send it."""
    interactor.SetEventInformation(*start)
    interactor.InvokeEvent("LeftButtonPressEvent")
    for i in range(1, steps + 1):
        interactor.SetEventInformation(start[0] + (end[0] - start[0]) * i // steps,
                                       start[1] + (end[1] - start[1]) * i // steps)
        interactor.InvokeEvent("MouseMoveEvent")
    interactor.InvokeEvent("LeftButtonReleaseEvent")


def press(interactor, key):
    interactor.SetKeyEventInformation(0, 0, key, 0, key)
    interactor.InvokeEvent("CharEvent")


def mouse(interactor, event, at):
    interactor.SetEventInformation(int(round(at[0])), int(round(at[1])))
    interactor.InvokeEvent(event)


def click(interactor, at):
    for event in ("MouseMoveEvent", "LeftButtonPressEvent", "LeftButtonReleaseEvent"):
        mouse(interactor, event, at)


def on_screen_curve_point(view):
    """A display point on one of the edited curves that the view can pick."""
    renderer = view.GetRenderer()
    curves = view.GetCurves()
    width, height = renderer.GetSize()
    for i in range(0, curves.GetNumberOfPoints(), 3):
        renderer.SetWorldPoint(*curves.GetPoint(i), 1.0)
        renderer.WorldToDisplay()
        x, y, _ = renderer.GetDisplayPoint()
        if 0.2 * width < x < 0.8 * width and 0.2 * height < y < 0.8 * height and \
                view.PickCurve(x, y) >= 0:
            return (x, y)
    return None


def design_curves(view, interactor, output, screenshot, problems):
    """Curve mode as a user would use it: remove a crest line, draw a curve, save."""
    illusion = view.GetIllusion()
    width, height = view.GetRenderer().GetSize()
    press(interactor, "c")
    curves = view.GetCurves().GetNumberOfLines()
    at = on_screen_curve_point(view)
    if not view.GetCurveMode() or curves == 0 or at is None:
        problems.append("curve mode shows no crest line to pick (%d curves)" % curves)
        return
    mouse(interactor, "MouseMoveEvent", at)   # highlighted under the mouse
    # A curve being drawn: its first click away from the curves (a click on
    # one removes it), the next anywhere on the surface.
    # (The window's centre is the focal point's, on the surface.)
    starts = [(width * (0.5 - 0.01 * k), height * 0.5) for k in range(10)]
    start = next((p for p in starts if view.PickCurve(*p) < 0), starts[0])
    end = (start[0] + 0.08 * width, start[1] - 0.12 * height)
    click(interactor, start)
    click(interactor, end)
    if view.GetNumberOfDrawnPoints() != 2:
        problems.append("two clicks on the surface drew %d points" % view.GetNumberOfDrawnPoints())
    press(interactor, "x")                      # the last point deleted ...
    click(interactor, end)                      # ... and clicked again
    press(interactor, "f")
    print("after the new curve:", view.GetStatusText())
    if view.GetCurves().GetNumberOfLines() != curves + 1:
        problems.append("'f' did not add the drawn curve")
    mouse(interactor, "MouseMoveEvent", at)     # the crest line highlighted again
    if screenshot:
        write_window(interactor.GetRenderWindow(), screenshot)
    click(interactor, at)                       # the crest line removed
    print("after the removal:", view.GetStatusText())
    if view.GetCurves().GetNumberOfLines() != curves or \
            illusion.GetNumberOfCurves() != curves or not view.GetShowingPicture():
        problems.append("the click did not remove the crest line from the picture: %s"
                        % view.GetStatusText())
    curves_file = view.GetCurvesFileName()
    if os.path.exists(curves_file):
        os.remove(curves_file)
    press(interactor, "v")
    print(view.GetStatusText())
    if not os.path.exists(curves_file):
        problems.append("'v' wrote no %s" % curves_file)


def write_window(window, path):
    """The window as it looks, help overlay included, as a PNG."""
    from vtkmodules.vtkIOImage import vtkPNGWriter
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(path)
    writer.Write()


def run_script(view, interactor, output, screenshot, curve_screenshot):
    """What a user would do, and checks of what it did; the exit status."""
    illusion = view.GetIllusion()
    width, height = view.GetRenderer().GetSize()
    drag(interactor, (width // 2, height // 2), (width // 2 + width // 4, height // 2))
    executed = {illusion.GetStageName(i): illusion.GetStageExecuted(i)
                for i in range(illusion.GetNumberOfStages())}
    print("after the orbit:", view.GetStatusText())
    problems = []
    if not view.GetShowingPicture():
        problems.append("the window does not show the picture after the orbit")
    if executed.get("orient", True) or executed.get("propagate", True):
        problems.append("the orbit re-ran view-independent stages: %s" % executed)
    if not executed.get("flow adjust", False):
        problems.append("the orbit did not adjust the flow for the new view")
    if screenshot:
        write_window(interactor.GetRenderWindow(), screenshot)
    press(interactor, "l")
    if not illusion.GetLIC():
        problems.append("'l' did not turn LIC on")
    if os.path.exists(output):
        os.remove(output)
    press(interactor, "w")
    print(view.GetStatusText())
    if not os.path.exists(output):
        problems.append("'w' wrote no %s" % output)
    design_curves(view, interactor, output, curve_screenshot, problems)
    for problem in problems:
        print("interactive_view: " + problem, file=sys.stderr)
    return 1 if problems else 0


def main(argv):
    args = argv[1:]
    script = "--script" in args
    args = [a for a in args if a != "--script"]
    screenshots = {}
    for option in ("--screenshot", "--curve-screenshot"):
        if option in args:
            at = args.index(option)
            screenshots[option] = args[at + 1]
            del args[at:at + 2]
    output = "interactive_view.png"
    if "-o" in args:
        at = args.index("-o")
        output = args[at + 1]
        del args[at:at + 2]
    if args:
        mesh = read_mesh(args[0])
    else:
        flower = vtkrap.vtkRAPFlowerSource()
        flower.Update()
        mesh = flower.GetOutput()

    window = vtkRenderWindow()
    window.SetSize(800, 500) if script else window.SetSize(1280, 720)
    window.SetWindowName("vtkRAP interactive view")
    interactor = vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    style = vtkInteractorStyleTrackballCamera()   # orbits about the focal point: keeps the tiles
    interactor.SetInteractorStyle(style)
    view = vtkrap.vtkRAPInteractiveView()
    view.SetInteractor(interactor)
    illusion = view.GetIllusion()       # every vtkRAPIllusion setting applies
    illusion.SetInputData(mesh)
    illusion.SetRAPSize(32)
    view.SetSnapshotFileName(output)
    view.SetCurvesFileName(os.path.splitext(output)[0] + "-curves.vtp")   # 'v' and 'o'
    interactor.Initialize()
    if not view.Initialize():
        print("interactive_view: " + view.GetStatusText(), file=sys.stderr)
        return 1
    print("first picture:", view.GetStatusText())
    if script:
        return run_script(view, interactor, output, screenshots.get("--screenshot"),
                          screenshots.get("--curve-screenshot"))
    interactor.Start()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
