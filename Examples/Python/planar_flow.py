#!/usr/bin/python3
"""A planar flow as RAPs, as LIC and as both: a von Karman vortex street (an
analytic field: a uniform stream and two staggered rows of vortices of
opposite sign) sampled on a vtkImageData, textured by vtkImageRAPTexture,
vtkImageLIC and vtkImageRAPLICBlend, the three pictures side by side in one
PNG. Pure VTK and the standard library (no numpy).

    PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 \\
        Examples/Python/planar_flow.py [planar_flow.png]

Prints what it checked (the picture's size, the share of RAP band colours in
the RAP panel, the LIC's contrast) and exits non-zero if a check fails.
"""
import math
import sys

import vtkrap
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersCore import vtkImageAppend
from vtkmodules.vtkImagingCore import vtkImageAppendComponents, vtkImageShiftScale
from vtkmodules.vtkIOImage import vtkPNGWriter

# The street: 6 x 3 (world units) sampled every 0.02, upstream on the left,
# seen from a frame that moves almost with the vortices (a weak stream), so
# that their swirls show as closed loops.
NX, NY, SPACING = 301, 151, 0.02
STREAM = 0.3                  # uniform flow along +x
CIRCULATION = 2.0             # of each vortex; the rows turn opposite ways
CORE = 0.15                   # vortex core radius (no singular points)
ROWS = (1.85, 1.15)           # y of the two rows
PITCH = 1.2                   # distance between vortices of one row


def vortices():
    """(x, y, circulation) of the street's vortices: the rows are offset by half a pitch."""
    out = []
    for k in range(-1, 7):
        out.append((0.4 + PITCH * k, ROWS[0], CIRCULATION))
        out.append((0.4 + PITCH * (k + 0.5), ROWS[1], -CIRCULATION))
    return out


def velocity(x, y, street):
    """The stream plus each vortex's swirl (a Rankine-like core)."""
    u, v = STREAM, 0.0
    for cx, cy, gamma in street:
        dx, dy = x - cx, y - cy
        scale = gamma / (2.0 * math.pi * (dx * dx + dy * dy + CORE * CORE))
        u -= scale * dy
        v += scale * dx
    return u, v


def street_image():
    image = vtkImageData()
    image.SetDimensions(NX, NY, 1)
    image.SetSpacing(SPACING, SPACING, 1.0)
    field = vtkFloatArray()
    field.SetName("Velocity")
    field.SetNumberOfComponents(3)
    field.SetNumberOfTuples(NX * NY)
    street = vortices()
    for j in range(NY):
        for i in range(NX):
            u, v = velocity(i * SPACING, j * SPACING, street)
            field.SetTuple3(j * NX + i, u, v, 0.0)
    image.GetPointData().SetVectors(field)
    return image


def as_rgb(grey):
    """A one-component 0-255 image as RGB."""
    rgb = vtkImageAppendComponents()
    for _ in range(3):
        rgb.AddInputConnection(grey.GetOutputPort())
    return rgb


def check(condition, what):
    print(("ok: " if condition else "FAILED: ") + what)
    return condition


def main(argv):
    output = argv[1] if len(argv) > 1 else "planar_flow.png"
    image = street_image()

    rap = vtkrap.vtkImageRAPTexture()       # the active vectors: "Velocity"
    rap.SetInputData(image)
    rap.SetOutputScale(2.0)                 # two output pixels per grid step
    rap.SetRAPSize(24)                      # tiles of 24 output pixels
    rap.SetPatternType(vtkrap.vtkRAPPatternSource.CIRCLE)

    lic = vtkrap.vtkImageLIC()
    lic.SetInputData(image)
    lic.SetOutputScale(2.0)
    lic.SetHalfLength(14)

    blend = vtkrap.vtkImageRAPLICBlend()
    blend.SetInputConnection(0, rap.GetOutputPort())
    blend.SetLICConnection(lic.GetOutputPort())
    blend.SetBlend(0.5)

    lic_bytes = vtkImageShiftScale()
    lic_bytes.SetInputConnection(lic.GetOutputPort())
    lic_bytes.SetScale(255.0)
    lic_bytes.SetOutputScalarTypeToUnsignedChar()
    lic_bytes.ClampOverflowOn()

    lic_rgb = as_rgb(lic_bytes)             # held: a port does not keep its filter alive

    panels = vtkImageAppend()
    panels.SetAppendAxis(0)
    panels.AddInputConnection(rap.GetOutputPort())
    panels.AddInputConnection(lic_rgb.GetOutputPort())
    panels.AddInputConnection(blend.GetOutputPort())

    writer = vtkPNGWriter()
    writer.SetInputConnection(panels.GetOutputPort())
    writer.SetFileName(output)
    writer.Write()

    ok = True
    panel = rap.GetOutput().GetDimensions()
    width, height, _ = panels.GetOutput().GetDimensions()
    ok &= check(panel[:2] == (601, 301) and (width, height) == (3 * 601, 301),
                "%s: %d x %d pixels, three panels of %d x %d" % (output, width, height,
                                                                 panel[0], panel[1]))
    colours = [rap.GetBlackColor(), rap.GetDarkColor(), rap.GetWhiteColor(), rap.GetLightColor()]
    texture = rap.GetOutput().GetPointData().GetScalars()
    banded, samples = 0, 0
    for p in range(0, texture.GetNumberOfTuples(), 7):
        rgb = texture.GetTuple3(p)
        nearest = min(sum((rgb[c] - 255.0 * band[c]) ** 2 for c in range(3)) for band in colours)
        banded += nearest < 40.0 ** 2
        samples += 1
    ok &= check(banded > 0.8 * samples,
                "%.0f%% of the RAP panel's pixels are band colours" % (100.0 * banded / samples))
    values = lic.GetOutput().GetPointData().GetScalars()
    picked = [values.GetValue(p) for p in range(0, values.GetNumberOfTuples(), 11)]
    mean = sum(picked) / len(picked)
    deviation = math.sqrt(sum((v - mean) ** 2 for v in picked) / len(picked))
    ok &= check(abs(mean - 0.5) < 0.02 and abs(deviation - 0.18) < 0.02,
                "LIC mean %.3f, standard deviation %.3f (stretched to 0.5, 0.18)"
                % (mean, deviation))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
