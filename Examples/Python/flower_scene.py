#!/usr/bin/python3
"""vtkRAPMapper in an ordinary VTK scene: the built-in flower beside a plain
sphere, rendered offscreen to a PNG (or shown in a window with --interactive).

    PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 \
        Examples/Python/flower_scene.py flower_scene.png
"""
import sys

import vtkrap
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkRenderWindowInteractor,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkInteractionStyle  # noqa: F401  (default interactor style)


def main(argv):
    interactive = "--interactive" in argv
    args = [a for a in argv[1:] if a != "--interactive"]
    output = args[0] if args else "flower_scene.png"

    flower = vtkrap.vtkRAPFlowerSource()
    flower.SetNumberOfPetals(6)

    # The flower carries its own RAP coordinates ("RAPCornerCoordinates") and a
    # field along its petals; the mapper reads both by their default names.
    mapper = vtkrap.vtkRAPMapper()
    mapper.SetInputConnection(flower.GetOutputPort())
    mapper.SetDirectionArrayName("PetalDirection")
    mapper.SetScreenSizeRange(24, 64)          # keep tiles 24-64 pixels long
    mapper.GetDefaultPatternSource().SetPatternTypeToCircle()
    flower_actor = vtkActor()
    flower_actor.SetMapper(mapper)

    sphere = vtkSphereSource()
    sphere.SetCenter(1.6, 0.0, 0.0)
    sphere.SetRadius(0.4)
    plain = vtkPolyDataMapper()
    plain.SetInputConnection(sphere.GetOutputPort())
    sphere_actor = vtkActor()
    sphere_actor.SetMapper(plain)
    sphere_actor.GetProperty().SetColor(0.8, 0.3, 0.3)

    renderer = vtkRenderer()
    renderer.SetBackground(0.5, 0.5, 0.5)   # mid-grey: where the illusion is strongest
    renderer.AddActor(flower_actor)
    renderer.AddActor(sphere_actor)
    window = vtkRenderWindow()
    window.SetSize(800, 500)
    window.AddRenderer(renderer)
    if not interactive:
        window.SetOffScreenRendering(1)
    renderer.ResetCamera()
    renderer.GetActiveCamera().Elevation(-25)
    window.Render()

    if interactive:
        interactor = vtkRenderWindowInteractor()
        interactor.SetRenderWindow(window)
        interactor.Start()
        return 0
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(output)
    writer.Write()
    print("wrote %s (tile level %d)" % (output, mapper.GetCurrentLevel()))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
