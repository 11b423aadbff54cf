#!/usr/bin/python3
"""Salient curves as the paper's users make them: extract, edit, add, save.

Extracts the crest lines of the built-in flower with vtkCrestLines, edits them
with ordinary VTK filters (vtkThreshold removes the strongest curve by its id,
the valleys by type and weak curves by strength), adds a polyline of the
user's own with vtkAppendPolyData, and writes the result as a .vtp file, ready
for vtkTensorFieldPropagate's constraint port. Needs no display.

From the build tree (Debian's python3 with python3-vtk9):

    PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 \\
        Examples/Python/edit_crest_lines.py [edited_crest_lines.vtp]
"""
import math
import sys

import vtkrap
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkDataObject, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkThreshold
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def keep_cells(source, array, low, high, invert=False):
    """Cells whose cell array `array` lies in [low, high] (or outside, inverted)."""
    threshold = vtkThreshold()
    threshold.SetInputConnection(source.GetOutputPort())
    threshold.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_CELLS, array)
    threshold.SetLowerThreshold(low)
    threshold.SetUpperThreshold(high)
    threshold.SetThresholdFunction(vtkThreshold.THRESHOLD_BETWEEN)
    threshold.SetInvert(invert)
    # vtkThreshold makes an unstructured grid; back to polylines.
    surface = vtkGeometryFilter()
    surface.SetInputConnection(threshold.GetOutputPort())
    return surface


def user_curve(mesh, ring_points, curve_id):
    """A closed polyline through mesh points (so it lies on the surface),
    with the cell arrays of vtkCrestLines so that vtkAppendPolyData keeps them."""
    points = vtkPoints()
    for point_id in ring_points:
        points.InsertNextPoint(mesh.GetPoint(point_id))
    lines = vtkCellArray()
    lines.InsertNextCell(len(ring_points) + 1)
    for k in range(len(ring_points) + 1):
        lines.InsertCellPoint(k % len(ring_points))
    curve = vtkPolyData()
    curve.SetPoints(points)
    curve.SetLines(lines)
    length = sum(math.dist(points.GetPoint(k), points.GetPoint((k + 1) % len(ring_points)))
                 for k in range(len(ring_points)))
    for name, array_type, value in (("CrestType", vtkIntArray, vtkrap.vtkCrestLines.USER_CURVE),
                                    ("CrestStrength", vtkDoubleArray, 0.0),
                                    ("CrestLength", vtkDoubleArray, length),
                                    ("CurveId", vtkIntArray, curve_id)):
        array = array_type()
        array.SetName(name)
        array.InsertNextValue(value)
        curve.GetCellData().AddArray(array)
    return curve


def main(output):
    flower = vtkrap.vtkRAPFlowerSource()
    crests = vtkrap.vtkCrestLines()
    crests.SetInputConnection(flower.GetOutputPort())
    crests.Update()
    extracted = crests.GetOutput()
    types = extracted.GetCellData().GetArray("CrestType")
    counts = {t: sum(1 for c in range(extracted.GetNumberOfLines()) if types.GetValue(c) == t)
              for t in (vtkrap.vtkCrestLines.RIDGE, vtkrap.vtkCrestLines.VALLEY)}
    print(f"extracted {extracted.GetNumberOfLines()} crest lines: "
          f"{counts[vtkrap.vtkCrestLines.RIDGE]} ridges, {counts[vtkrap.vtkCrestLines.VALLEY]} valleys")

    # Edits: drop curve 0 (the strongest), then the valleys, then weak curves.
    without_first = keep_cells(crests, "CurveId", 0, 0, invert=True)
    ridges = keep_cells(without_first, "CrestType", vtkrap.vtkCrestLines.RIDGE,
                        vtkrap.vtkCrestLines.RIDGE)
    strong = keep_cells(ridges, "CrestStrength", 6.0, float("inf"))
    strong.Update()
    edited = strong.GetOutput()
    print(f"after the edits: {edited.GetNumberOfLines()} ridges of strength 6 or more, "
          f"curve 0 removed")

    # The user's own curve: the flower's equator, a ring of mesh points.
    flower.Update()
    mesh = flower.GetOutput()
    phi_samples = flower.GetPhiResolution()
    equator_ring = flower.GetThetaResolution() // 2
    ring = [1 + (equator_ring - 1) * phi_samples + j for j in range(phi_samples)]
    append = vtkAppendPolyData()
    append.AddInputData(edited)
    append.AddInputData(user_curve(mesh, ring, 1000))
    append.Update()
    result = append.GetOutput()

    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(output)
    writer.SetInputData(result)
    if writer.Write() != 1:
        sys.exit(f"cannot write {output}")
    print(f"wrote {result.GetNumberOfLines()} curves to {output}")

    # Self-checks, so that running this as a test keeps the example honest.
    ids = result.GetCellData().GetArray("CurveId")
    kinds = result.GetCellData().GetArray("CrestType")
    strengths = result.GetCellData().GetArray("CrestStrength")
    cells = range(result.GetNumberOfLines())
    checks = [
        (edited.GetNumberOfLines() > 0, "some ridges are left"),
        (edited.GetNumberOfLines() < counts[vtkrap.vtkCrestLines.RIDGE], "edits removed ridges"),
        (result.GetNumberOfLines() == edited.GetNumberOfLines() + 1, "the user curve was added"),
        (all(ids.GetValue(c) != 0 for c in cells), "curve 0 is gone"),
        (all(kinds.GetValue(c) != vtkrap.vtkCrestLines.VALLEY for c in cells), "no valleys"),
        (all(kinds.GetValue(c) == vtkrap.vtkCrestLines.USER_CURVE or strengths.GetValue(c) >= 6.0
             for c in cells), "weak curves are gone"),
    ]
    failed = [what for ok, what in checks if not ok]
    if failed:
        sys.exit("edit_crest_lines: failed: " + ", ".join(failed))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "edited_crest_lines.vtp")
