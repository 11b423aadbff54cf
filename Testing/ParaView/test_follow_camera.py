"""pvpython: the RAP Surface representation's flow adjustment follows the view.

A low version of rap_paraview.py's raised square through Crest Lines -> Tensor Field
Propagate -> RAP Orient with cross-field tiles turned a quarter turn across
the ridge (Symmetry 4, BoundaryTurn 90): the two halves move 90 degrees apart
on the surface, so whether one of them must reverse to look opposite on
screen depends on the view. Seen low from azimuth 45 degrees (view A) they
look nearly opposite as they are; seen low from azimuth -45 (view B, the
camera turned 90 degrees about the vertical) they look nearly aligned until
one half reverses. A flow adjustment made for view A and kept for view B
shows the halves aligned.

RAP Orient's output is shown as RAP Surface (RAPFlowAdjust on by default),
rendered from view A, then the camera turns to view B and it renders again.
RAP Flow Adjust (vtkFlowAdjust) with the same cameras must keep the turns for
view A and reverse a half for view B (its opposite share 1 for B, 0 with A's
turns). The representation's picture in view B must be exactly that of RAP
Flow Adjust's output for view B, and not that of view A's turns (which is
also what RAPFlowAdjust off draws): decoded along the measured crest edges
(the band order on the two sides of every visible edge), the two pictures'
shares of curve length whose sides move opposite ways (over 120 degrees
apart) differ by more than half.

In all three pictures (view A, view B, view A's turns seen in view B) the
decoded opposite share is vtkFlowAdjust's own measure within 0.1: it takes
a cell's on-screen motion across its bands (rap::ScreenMotion), as the
picture shows it. (With the projected motion vector, as before, the two
were inverted in these low diagonal views.)

Usage: pvpython test_follow_camera.py <plugin .so> <output folder>
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rap_paraview as rp  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402
from vtkmodules.vtkRenderingCore import vtkCamera  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
import numpy as np  # noqa: E402

check = rp.Checks()


plugin_path, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
plugin = rp.load_plugin(plugin_path)

# A lower ridge than rap_paraview.py's (0.08 high, slopes under 21 degrees),
# so that a low camera sees both of its sides.
plane = Plane(XResolution=64, YResolution=64)
raised = Calculator(Input=Triangulate(Input=plane), ResultArrayName='Raised',
                    Function='coordsX*iHat + coordsY*jHat + 0.08*exp(-30*coordsX*coordsX)*kHat')
raised.CoordinateResults = 1
surface = GenerateGlobalIds(Input=raised)
crest, field, orient = rp.chain(surface, plugin)
# Cross-field tiles turned a quarter turn across the ridge: the two halves
# move 90 degrees apart on the surface (along y on one side, across the
# ridge on the other).
orient.Symmetry = 'Cross field'
orient.BoundaryTurn = 90
orient.UpdatePipeline()

ELEVATION = math.radians(28)
DISTANCE = 3.0


def camera_from(azimuth):
    """A parallel camera looking at the square's centre from low (ELEVATION) at an azimuth."""
    a = math.radians(azimuth)
    direction = [math.cos(ELEVATION) * math.cos(a), math.cos(ELEVATION) * math.sin(a), math.sin(ELEVATION)]
    return dict(CameraPosition=[DISTANCE * c for c in direction], CameraFocalPoint=[0, 0, 0],
                CameraViewUp=[0, 0, 1], CameraParallelProjection=1, CameraParallelScale=0.5)


# Seen low along a diagonal, the picture foreshortens the surface along that
# diagonal: motions 90 degrees apart look nearly opposite from one diagonal
# and nearly aligned from the other, until one half reverses.
VIEW_A = camera_from(45)
VIEW_B = camera_from(-45)

view = rp.top_view()
display = Show(orient, view)
check(display.Representation == 'RAP Surface', "RAP Orient's output shows as RAP Surface")
check(display.RAPFlowAdjust == 1, 'RAPFlowAdjust (the adjustment follows the view) is on by default')
display.RAPShading = 'None'   # the bands' own colours, for decoding
display.RAPScreenSize = 9
Render(view)


def look(settings):
    for k, v in settings.items():
        setattr(view, k, v)
    Render(view)
    cam = view.GetActiveCamera()
    return dict(CameraPosition=list(cam.GetPosition()), CameraFocalPoint=list(cam.GetFocalPoint()),
                CameraViewUp=list(cam.GetViewUp()), CameraViewAngle=cam.GetViewAngle(),
                CameraParallelProjection=cam.GetParallelProjection(),
                CameraParallelScale=cam.GetParallelScale())


def library_adjust(source, camera, adjust=True):
    """RAP Flow Adjust (vtkFlowAdjust) for a camera, measuring along the curve edges."""
    f = plugin['RAPFlowAdjust'](Input=OutputPort(source, 0), Curves=OutputPort(orient, 2))
    for k, v in camera.items():
        setattr(f, k, v)
    f.ImageSize = [rp.SIZE, rp.SIZE]
    f.Adjust = 1 if adjust else 0
    f.UpdatePipeline()
    f.UpdatePropertyInformation()
    return f


def screen_projector(camera):
    cam = vtkCamera()
    cam.SetPosition(camera['CameraPosition'])
    cam.SetFocalPoint(camera['CameraFocalPoint'])
    cam.SetViewUp(camera['CameraViewUp'])
    cam.SetViewAngle(camera['CameraViewAngle'])
    cam.SetParallelProjection(camera['CameraParallelProjection'])
    cam.SetParallelScale(camera['CameraParallelScale'])
    cam.SetClippingRange(0.01, 100)
    m = np.array([[cam.GetCompositeProjectionTransformMatrix(1.0, -1, 1).GetElement(i, j)
                   for j in range(4)] for i in range(4)])

    def project(p):
        h = m @ np.array([p[0], p[1], p[2], 1.0])
        return np.array([(h[0] / h[3] + 1) * 0.5 * rp.SIZE, (h[1] / h[3] + 1) * 0.5 * rp.SIZE])
    return project


def decoded_share(shot, measured, camera, name):
    """Share of the counted curve length whose two sides decode over 120 degrees apart.

    measured: RAP Flow Adjust's Measured Curves (cell array Opposition: 0 not
    counted); the curve is decoded where vtkFlowAdjust counted it. For every
    counted edge, windows of W x W pixels on both sides of its midpoint
    (offset along the on-screen normal) give the motion decoded from the band
    order there.
    """
    band = rp.classify(rp.read_png(shot))
    curves = servermanager.Fetch(measured, None, None, 1)
    opposition = vtk_to_numpy(curves.GetCellData().GetArray('Opposition'))
    project = screen_projector(camera)
    W, OFFSET = 24, 18
    total = opposite = 0.0
    undecoded = 0
    for c in range(curves.GetNumberOfCells()):
        if opposition[c] == 0:
            continue
        ids = curves.GetCell(c).GetPointIds()
        a = project(curves.GetPoint(ids.GetId(0)))
        b = project(curves.GetPoint(ids.GetId(ids.GetNumberOfIds() - 1)))
        length = np.linalg.norm(b - a)
        if length < 1e-9:
            continue
        t = (b - a) / length
        n = np.array([-t[1], t[0]])
        mid = 0.5 * (a + b)
        angles = []
        for side in (-1, 1):
            x, y = mid + side * OFFSET * n
            x0, y0 = int(round(x - W / 2)), int(round(y - W / 2))
            if x0 < 0 or y0 < 0 or x0 + W > rp.SIZE or y0 + W > rp.SIZE:
                break
            angle, pairs = rp.decode(band, x0, y0, x0 + W, y0 + W)
            if pairs < 150:
                break
            angles.append(angle)
        total += length
        if len(angles) < 2:
            undecoded += 1
            continue
        if rp.angle_between(angles[0], angles[1]) > math.radians(120):
            opposite += length
    print('     %s: %.0f px of counted curve, %d edges not decodable' % (name, total, undecoded))
    return opposite / total if total > 0 else 0.0


# View A.
camera_a = look(VIEW_A)
shot_a = os.path.join(out, 'follow_camera_a.png')
SaveScreenshot(shot_a, view, ImageResolution=[rp.SIZE, rp.SIZE])
lib_a = library_adjust(orient, camera_a)
check(lib_a.GetPropertyValue('VisibleCurveLength') > 100,
      'view A: vtkFlowAdjust sees the ridge (%.0f px)' % lib_a.GetPropertyValue('VisibleCurveLength'))
check(lib_a.GetPropertyValue('NumberOfReversedRegions') == 0,
      "view A: vtkFlowAdjust keeps RAP Orient's turns")
share_a = decoded_share(shot_a, lib_a, camera_a, 'view A')

# View B: the camera turns 90 degrees about the vertical.
camera_b = look(VIEW_B)
shot_b = os.path.join(out, 'follow_camera_b.png')
SaveScreenshot(shot_b, view, ImageResolution=[rp.SIZE, rp.SIZE])
lib_b = library_adjust(orient, camera_b)
stale = library_adjust(lib_a, camera_b, adjust=False)   # view A's turns, measured in view B
opp = lambda f: f.GetPropertyValue('OppositeShare')  # noqa: E731
check(lib_b.GetPropertyValue('NumberOfReversedRegions') == 1 and opp(lib_b) - opp(stale) > 0.5,
      'the scene needs other turns in view B (vtkFlowAdjust reverses a half: opposite share %.2f, '
      "%.2f with view A's turns)" % (opp(lib_b), opp(stale)))
share_b = decoded_share(shot_b, lib_b, camera_b, 'view B')

# The representation's picture in view B is RAP Flow Adjust's output for view
# B, not the picture of view A's turns, which RAPFlowAdjust off also shows
# (view A turned nothing).
Hide(orient, view)
pictures = {}
for source, name in ((lib_b, 'library_b'), (lib_a, 'stale')):
    d = Show(OutputPort(source, 0), view)
    d.SetRepresentationType('RAP Surface')
    d.RAPFlowAdjust = 0        # exactly the filter's turns
    d.RAPShading = 'None'
    d.RAPScreenSize = 9
    Render(view)
    pictures[name] = os.path.join(out, 'follow_camera_%s.png' % name)
    SaveScreenshot(pictures[name], view, ImageResolution=[rp.SIZE, rp.SIZE])
    Hide(OutputPort(source, 0), view)
Show(orient, view)
display.RAPFlowAdjust = 0
Render(view)
pictures['off'] = os.path.join(out, 'follow_camera_off.png')
SaveScreenshot(pictures['off'], view, ImageResolution=[rp.SIZE, rp.SIZE])


def differing(a, b):
    return (np.abs(rp.read_png(a) - rp.read_png(b)).max(axis=2) > 30).mean()


check(differing(shot_b, pictures['library_b']) < 0.002,
      "view B: the representation's picture is RAP Flow Adjust's for that camera (%.4f of the pixels differ)"
      % differing(shot_b, pictures['library_b']))
check(differing(pictures['off'], pictures['stale']) < 0.002,
      "RAPFlowAdjust off draws RAP Orient's own turns (view A's: %.4f of the pixels differ)"
      % differing(pictures['off'], pictures['stale']))
share_stale = decoded_share(pictures['stale'], lib_b, camera_b, "view A's turns in view B")
check(differing(shot_b, pictures['stale']) > 0.05 and abs(share_b - share_stale) > 0.5,
      "view B: the adjustment followed the camera: the picture is not view A's turns' "
      '(%.2f of the pixels differ; decoded opposite shares %.2f and %.2f)'
      % (differing(shot_b, pictures['stale']), share_b, share_stale))

# What vtkFlowAdjust measures is what the pictures decode to.
for name, measured, decoded in (('view A', opp(lib_a), share_a), ('view B', opp(lib_b), share_b),
                                ("view A's turns in view B", opp(stale), share_stale)):
    check(abs(measured - decoded) <= 0.1,
          '%s: vtkFlowAdjust measures the opposite share the picture shows (%.2f measured, '
          '%.2f decoded)' % (name, measured, decoded))

check.finish()
