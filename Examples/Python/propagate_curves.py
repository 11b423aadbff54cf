#!/usr/bin/env python3
"""Propagate crest-like curves on a mesh into a smooth line field; write a .vtp.

The built-in flower's petal ridges are its crest lines: cutting the surface
with planes through its axis at the petals' angles gives polylines that lie on
the mesh (as vtkCrestLines' output would). vtkTensorFieldPropagate takes the
surface on port 0 and the curves on port 1 and solves for the smoothest line
field that follows them.

    PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 \\
        Examples/Python/propagate_curves.py [-o propagated.vtp] [--symmetry 2]

Open the result in ParaView: FieldDirection (glyphs), FieldMagnitude (colour)
and SingularityIndex (cells) show the field, its strength and its singularities.
"""
import argparse
import math
import sys

import vtkrap
from vtkmodules.vtkCommonDataModel import vtkPlane
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkCutter, vtkStripper
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def ridge_curves(surface_port, petals):
    """Polylines along the petal ridges (planes through the Z axis)."""
    append = vtkAppendPolyData()
    # Each plane through the axis cuts two opposite meridians; with an even
    # number of petals both are ridges, so petals / 2 planes give them all.
    for k in range(max(1, petals // 2)):
        angle = 2.0 * math.pi * k / petals
        plane = vtkPlane()
        plane.SetOrigin(0.0, 0.0, 0.0)
        plane.SetNormal(-math.sin(angle), math.cos(angle), 0.0)
        cutter = vtkCutter()
        cutter.SetInputConnection(surface_port)
        cutter.SetCutFunction(plane)
        append.AddInputConnection(cutter.GetOutputPort())
    stripper = vtkStripper()  # segments -> polylines
    stripper.SetInputConnection(append.GetOutputPort())
    return stripper


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="propagated.vtp", help="output .vtp file")
    parser.add_argument("--symmetry", type=int, default=2, choices=(1, 2, 4),
                        help="1 vector, 2 line (default), 4 cross field")
    parser.add_argument("--petals", type=int, default=8, help="petals of the flower")
    args = parser.parse_args(argv)

    flower = vtkrap.vtkRAPFlowerSource()
    flower.SetNumberOfPetals(args.petals)
    curves = ridge_curves(flower.GetOutputPort(), args.petals)

    propagate = vtkrap.vtkTensorFieldPropagate()
    propagate.SetInputConnection(flower.GetOutputPort())
    propagate.SetCurvesConnection(curves.GetOutputPort())
    propagate.SetSymmetry(args.symmetry)

    writer = vtkXMLPolyDataWriter()
    writer.SetInputConnection(propagate.GetOutputPort())
    writer.SetFileName(args.output)
    if not writer.Write():
        print("propagate_curves: could not write " + args.output, file=sys.stderr)
        return 1

    mesh = propagate.GetOutput()
    index = mesh.GetCellData().GetArray(propagate.GetSingularityIndexArrayName())
    total = sum(index.GetValue(c) for c in range(index.GetNumberOfTuples()))
    print("wrote %s: %d points, %d of them on %d ridge curves; singularity indices sum to %g"
          % (args.output, mesh.GetNumberOfPoints(), propagate.GetNumberOfConstrainedPoints(),
             curves.GetOutput().GetNumberOfLines(), total / args.symmetry))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
