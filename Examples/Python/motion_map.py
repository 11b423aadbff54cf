#!/usr/bin/python3
"""Where the picture's flows oppose each other: the default chain run filter by
filter on a mesh (crest lines -> vtkTensorFieldPropagate -> vtkRAPOrient ->
vtkFlowAdjust for the program's default view, the camera of
vtkRAPIllusion's automatic view), drawn as a motion map: every
cell coloured by the direction its pattern moves on screen (hue: right red,
up yellow-green, left cyan, down violet), cells without a pattern grey, the
salient curves green where their two sides move opposite ways, red where the
same way, yellow in between, and the cuts that continue open curves white.
Prints vtkFlowAdjust's measure.

    PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 \\
        Examples/Python/motion_map.py [MESH.vtp|.ply|.stl|.obj|.vtk] motion_map.png
"""
import colorsys
import math
import sys

import vtkrap
from vtkmodules.vtkCommonCore import vtkIdList, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOLegacy import vtkPolyDataReader
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL back end)

READERS = {".vtp": vtkXMLPolyDataReader, ".vtk": vtkPolyDataReader, ".ply": vtkPLYReader,
           ".stl": vtkSTLReader, ".obj": vtkOBJReader}


def read(path):
    if path is None:
        flower = vtkrap.vtkRAPFlowerSource()
        flower.Update()
        return flower.GetOutput()
    reader = READERS[path[path.rfind("."):].lower()]()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def lines_of(polydata, keep):
    """The line cells of polydata for which keep(cell id) holds."""
    out = vtkPolyData()
    out.SetPoints(polydata.GetPoints())
    out.SetLines(vtkCellArray())
    ids = vtkIdList()
    for c in range(polydata.GetNumberOfCells()):
        if keep(c):
            polydata.GetCellPoints(c, ids)
            out.GetLines().InsertNextCell(ids)
    return out


def main(argv):
    args = argv[1:]
    output = args.pop() if args and args[-1].endswith(".png") else "motion_map.png"
    mesh = read(args[0] if args else None)
    width, height = 1600, 900

    # The program's default view: vtkRAPIllusion's automatic view direction
    # and silhouette framing for a picture of this aspect ratio (a small
    # picture is enough: the camera depends on the aspect ratio, not the
    # size), and its crest lines' scale (RAPs an eighth the size on a picture
    # an eighth the size: the same lengths on the surface).
    illusion = vtkrap.vtkRAPIllusion()
    illusion.SetInputData(mesh)
    illusion.SetImageSize(width // 8, height // 8)
    illusion.SetRAPSize(illusion.GetRAPSize() / 8)
    illusion.SetBackgroundFlow(False)
    illusion.Update()
    if illusion.GetFailedStage():
        print("motion_map: %s: %s" % (illusion.GetFailedStage(), illusion.GetLastErrorText()))
        return 1
    scale = illusion.GetProcessedMesh().GetFieldData().GetArray("RAPCrestScale")

    crest = vtkrap.vtkCrestLines()
    crest.SetInputData(mesh)
    crest.SetScale(scale.GetValue(0))
    crest.SetMinimumLength(scale.GetValue(1))
    propagate = vtkrap.vtkTensorFieldPropagate()
    propagate.SetInputData(mesh)
    propagate.SetCurvesConnection(crest.GetOutputPort())
    orient = vtkrap.vtkRAPOrient()
    orient.SetInputConnection(propagate.GetOutputPort())
    orient.SetCurvesConnection(crest.GetOutputPort())

    renderer = vtkRenderer()
    renderer.SetBackground(0.5, 0.5, 0.5)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.DeepCopy(illusion.GetCamera())

    adjust = vtkrap.vtkFlowAdjust()
    adjust.SetInputConnection(orient.GetOutputPort())
    adjust.SetCurvesConnection(orient.GetOutputPort(2))
    adjust.SetCamera(camera)
    adjust.SetImageSize(width, height)
    adjust.Update()
    surface = adjust.GetOutput()

    # Hue from the on-screen angle of each cell's motion.
    matrix = camera.GetCompositeProjectionTransformMatrix(width / height, -1, 1)

    def screen(p):
        x = matrix.MultiplyPoint((p[0], p[1], p[2], 1.0))
        return x[0] / x[3] * width, x[1] / x[3] * height

    motion = surface.GetCellData().GetArray("RAPMotion")
    singular = surface.GetCellData().GetArray("RAPSingular")
    colours = vtkUnsignedCharArray()
    colours.SetNumberOfComponents(3)
    eps = 1e-3 * surface.GetLength()
    ids = vtkIdList()
    for c in range(surface.GetNumberOfCells()):
        surface.GetCellPoints(c, ids)
        n = ids.GetNumberOfIds()
        centre = [sum(surface.GetPoint(ids.GetId(k))[i] for k in range(n)) / max(n, 1)
                  for i in range(3)]
        d = motion.GetTuple3(c)
        a, b = screen(centre), screen([centre[i] + eps * d[i] for i in range(3)])
        if singular.GetValue(c) or d == (0.0, 0.0, 0.0):
            colours.InsertNextTuple3(80, 80, 80)
            continue
        hue = (math.atan2(b[1] - a[1], b[0] - a[0]) / (2 * math.pi)) % 1.0
        r, g, bl = colorsys.hsv_to_rgb(hue, 0.85, 0.95)
        colours.InsertNextTuple3(int(255 * r), int(255 * g), int(255 * bl))
    surface.GetCellData().SetScalars(colours)
    cells = vtkPolyDataMapper()
    cells.SetInputData(surface)
    cells.SetScalarModeToUseCellData()
    cells.SetColorModeToDirectScalars()
    actor = vtkActor()
    actor.SetMapper(cells)
    actor.GetProperty().SetAmbient(0.6)
    actor.GetProperty().SetDiffuse(0.4)
    renderer.AddActor(actor)

    def draw(lines, colour, width_px):
        mapper = vtkPolyDataMapper()
        mapper.SetInputData(lines)
        mapper.ScalarVisibilityOff()
        mapper.SetResolveCoincidentTopologyToPolygonOffset()
        line_actor = vtkActor()
        line_actor.SetMapper(mapper)
        line_actor.GetProperty().SetColor(*colour)
        line_actor.GetProperty().SetLineWidth(width_px)
        line_actor.GetProperty().LightingOff()
        renderer.AddActor(line_actor)

    cuts = orient.GetOutput(1)
    continues = cuts.GetCellData().GetArray("ContinuesCurve")
    draw(lines_of(cuts, lambda c: continues.GetValue(c) == 1), (1, 1, 1), 2)
    measured = adjust.GetOutput(1)
    kind = measured.GetCellData().GetArray("Opposition")
    for value, colour in ((1, (0.0, 0.55, 0.0)), (2, (0.9, 0.0, 0.0)), (3, (1.0, 0.9, 0.0))):
        draw(lines_of(measured, lambda c, v=value: kind.GetValue(c) == v), colour, 4)
    renderer.ResetCameraClippingRange()
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(output)
    writer.Write()
    print("%s: %d regions; opposite flow across %d%% of visible salient curves "
          "(the same way across %d%%)" % (output, orient.GetNumberOfRegions(),
                                           round(100 * adjust.GetOppositeShare()),
                                           round(100 * adjust.GetAlignedShare())))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
