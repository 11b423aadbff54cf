"""Shared by the ParaView tests: the plugin, a generated surface with a known
crest, the chain, the camera and the decoding of screenshots.

The surface: a unit square (-0.5..0.5) raised along a Gaussian ridge,
z = 0.25 exp(-30 x^2): one ridge line along y at x = 0 (Crest Lines with
valleys off finds it), so the line field runs along y and RAP Orient makes
the two halves flow opposite ways. Seen from +z with a parallel camera, the
left half (x < 0) fills the left half of the picture.
"""
import math

from paraview.simple import *  # noqa: F401,F403 (pvpython's own idiom)
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy
import numpy as np

SIZE = 800
# vtkRAPPatternSource's default band colours (0-255): black, dark, white, light.
BANDS = np.array([[0, 0, 0], [40, 105, 255], [255, 255, 255], [209, 211, 18]], float)
GREY = np.array([128, 128, 128], float)


class Checks:
    """A test's checks: check(condition, what) prints an "ok" or "FAIL" line;
    finish() reports and exits 1 if any failed."""

    def __init__(self):
        self.failures = []

    def __call__(self, condition, what):
        print(("ok   " if condition else "FAIL ") + what)
        if not condition:
            self.failures.append(what)

    def finish(self):
        if self.failures:
            print('%d check(s) failed' % len(self.failures))
            raise SystemExit(1)
        print('all checks passed')


def load_plugin(path):
    LoadPlugin(path, ns=globals())
    return globals()


def ridge_surface(split=False):
    """The raised square with global ids; split: redistributed over the ranks."""
    plane = Plane(XResolution=64, YResolution=64)
    tri = Triangulate(Input=plane)
    raised = Calculator(Input=tri, ResultArrayName='Raised',
                        Function='coordsX*iHat + coordsY*jHat + 0.25*exp(-30*coordsX*coordsX)*kHat')
    raised.CoordinateResults = 1
    ids = GenerateGlobalIds(Input=raised)
    if not split:
        return ids
    pieces = RedistributeDataSet(Input=ids)
    return ExtractSurface(Input=pieces)


def chain(surface, plugin):
    """Crest lines -> propagate -> orient, as a user builds it in the GUI."""
    crest = plugin['CrestLines'](Input=surface, ExtractValleys=0)
    field = plugin['TensorFieldPropagate'](Input=surface, Curves=crest)
    orient = plugin['RAPOrient'](Input=field, Curves=crest)
    return crest, field, orient


def top_view():
    view = CreateRenderView() if GetActiveView() is None else GetActiveView()
    view.ViewSize = [SIZE, SIZE]
    view.OrientationAxesVisibility = 0
    if hasattr(view, 'UseColorPaletteForBackground'):
        view.UseColorPaletteForBackground = 0
    view.Background = [0.5, 0.5, 0.5]
    return view


def aim(view):
    """Looking down z at the whole square (after the first render, which resets the camera)."""
    Render(view)
    view.CameraPosition = [0, 0, 3]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 0.5
    return view


def read_png(path):
    """RGB array [row, column, 3], row 0 at the bottom (y up, as VTK)."""
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    rgb = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3]
    return rgb.astype(float)


def classify(rgb, tolerance=60.0):
    """Band index per pixel (0 black .. 3 light), -1 for grey and others."""
    d = np.linalg.norm(rgb[:, :, None, :] - BANDS[None, None, :, :], axis=3)
    band = np.argmin(d, axis=2)
    nearest = np.min(d, axis=2)
    grey = np.linalg.norm(rgb - GREY, axis=2)
    band[(nearest > tolerance) | (grey < nearest)] = -1
    return band


def decode(band, x0, y0, x1, y1):
    """Illusory motion in a window: angle (radians, x right, y up), pairs.

    Along the motion the bands run black, dark, white, light (0, 1, 2, 3):
    a step of +1 (mod 4) between neighbours points along the motion.
    """
    b = band[y0:y1, x0:x1]

    def steps(a, c):
        ok = (a >= 0) & (c >= 0)
        d = np.mod(c - a, 4)
        return np.where(ok & (d == 1), 1, 0) - np.where(ok & (d == 3), 1, 0), ok.sum()

    sx, nx = steps(b[:, :-1], b[:, 1:])
    sy, ny = steps(b[:-1, :], b[1:, :])
    return math.atan2(sy.sum(), sx.sum()), int(nx + ny)


def angle_between(a, b):
    d = abs(a - b) % (2 * math.pi)
    return min(d, 2 * math.pi - d)
