"""pvpython: the RAP plugin in ParaView's own Python.

Loads the plugin, checks its proxies and property panels' domains, runs
Crest Lines -> Tensor Field Propagate -> RAP Orient on the raised square,
shows the result with the RAP Surface representation, saves a screenshot and
decodes it: the four bands are there, each half of the surface moves along
the field (along y on screen) the way RAP Orient's RAPMotion says, and the
two halves move opposite ways across the ridge.

Usage: pvpython test_pvpython.py <plugin .so> <output folder>
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rap_paraview as rp  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
import numpy as np  # noqa: E402

check = rp.Checks()


plugin_path, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
plugin = rp.load_plugin(plugin_path)
for name in ('PrincipalCurvatures', 'CrestLines', 'TensorFieldPropagate', 'RAPOrient',
             'RAPFlowAdjust', 'RAPPatterns', 'RAPFlower'):
    check(name in plugin, 'the plugin adds ' + name)

surface = rp.ridge_surface()
crest, field, orient = rp.chain(surface, plugin)

# Property panels: enumerations with their texts, array lists from the input.
check(orient.GetProperty('TilingMode').Available == ['Automatic', 'One RAP per quad', 'Field aligned'],
      'RAP Orient TilingMode is a drop-down of its three modes')
check(field.GetProperty('Symmetry').Available == ['Vector field', 'Line field', 'Cross field'],
      'Tensor Field Propagate Symmetry is a drop-down')
orient.UpdatePipeline()
domain = orient.GetProperty('Field').SMProperty.GetDomain('array_list')
listed = [domain.GetString(i) for i in range(domain.GetNumberOfStrings())]
check('FieldTensor' in listed and 'FieldDirection' in listed,
      "RAP Orient's Field lists the input's point arrays (%s)" % listed)
# The input arrays are SetInputArrayToProcess properties, as in ParaView's own filters.
check(orient.Field.GetArrayName() == 'FieldTensor' and orient.Field.GetAssociation() == 'POINTS',
      "RAP Orient's Field defaults to Tensor Field Propagate's FieldTensor (%s)" % orient.Field)
check(field.GuidanceArray.GetArrayName() == 'None',
      'Tensor Field Propagate has no guidance array by default')
check(field.ConstraintMask.GetArrayName() == 'None',
      'Tensor Field Propagate has no constraint mask by default')

# The chain's results.
crest.UpdatePipeline()
check(crest.GetDataInformation().GetNumberOfCells() >= 1, 'Crest Lines finds the ridge')
curves = servermanager.Fetch(crest)
bounds = curves.GetBounds()
check(abs(bounds[0]) < 0.03 and abs(bounds[1]) < 0.03 and bounds[3] - bounds[2] > 0.8,
      'the ridge is the line x = 0 along y (bounds %s)' % (bounds,))
mesh = servermanager.Fetch(orient)
for name in ('RAPCornerCoordinates', 'RAPSlice', 'RAPMotion', 'RegionId'):
    check(mesh.GetCellData().GetArray(name) is not None, 'RAP Orient gives cell array ' + name)
direction = vtk_to_numpy(mesh.GetPointData().GetArray('FieldDirection'))
along_y = np.median(np.abs(direction[:, 1]))
check(along_y > 0.95, 'the propagated field runs along the ridge (median |d_y| %.3f)' % along_y)

# Picking the input array in the XML's list works: the field copied under
# another name, chosen as RAP Orient's Field, gives exactly the same tiles;
# Tensor Field Propagate guided by FieldDirection with a mask runs too.
renamed = ProgrammableFilter(Input=field)
renamed.Script = ("out = self.GetOutput(); out.ShallowCopy(self.GetInput())\n"
                  "a = out.GetPointData().GetArray('FieldTensor').NewInstance()\n"
                  "a.DeepCopy(out.GetPointData().GetArray('FieldTensor')); a.SetName('MyTensor')\n"
                  "out.GetPointData().RemoveArray('FieldTensor')\n"
                  "out.GetPointData().RemoveArray('FieldDirection')\n"
                  "out.GetPointData().AddArray(a)")
chosen = plugin['RAPOrient'](Input=renamed, Curves=crest)
chosen.Field = ['POINTS', 'MyTensor']
chosen_mesh = servermanager.Fetch(chosen)
for name in ('RAPSlice', 'RAPCornerCoordinates', 'RegionId', 'RAPMotion'):
    a = vtk_to_numpy(mesh.GetCellData().GetArray(name))
    b = chosen_mesh.GetCellData().GetArray(name)
    check(b is not None and np.array_equal(a, vtk_to_numpy(b)),
          "RAP Orient with Field = MyTensor gives the same %s as with FieldTensor" % name)
guided = plugin['TensorFieldPropagate'](Input=field)
guided.GuidanceArray = ['POINTS', 'FieldDirection']
guided_mesh = servermanager.Fetch(guided)
check(guided_mesh.GetPointData().GetArray('FieldTensor') is not None,
      'Tensor Field Propagate runs with GuidanceArray picked from the list')
guided_direction = vtk_to_numpy(guided_mesh.GetPointData().GetArray('FieldDirection'))
check(np.median(np.abs(guided_direction[:, 1])) > 0.95,
      'the guided field follows its guidance, along the ridge')

# Expected on-screen motion of each half: the mean RAPMotion of its cells.
motion = vtk_to_numpy(mesh.GetCellData().GetArray('RAPMotion'))
centres = np.array([np.mean([mesh.GetPoint(mesh.GetCell(c).GetPointId(k)) for k in range(3)], axis=0)
                    for c in range(mesh.GetNumberOfCells())])
expected = {}
for side, mask in (('left', centres[:, 0] < -0.08), ('right', centres[:, 0] > 0.08)):
    m = motion[mask].mean(axis=0)
    expected[side] = math.atan2(m[1], m[0])

view = rp.top_view()
display = Show(orient, view)
check(display.Representation == 'RAP Surface', "RAP Orient's output shows as RAP Surface by default")
display.RAPShading = 'None'   # the bands' own colours, for decoding
rp.aim(view)
Render(view)
shot = os.path.join(out, 'pvpython_rap_surface.png')
SaveScreenshot(shot, view, ImageResolution=[rp.SIZE, rp.SIZE])
band = rp.classify(rp.read_png(shot))
fractions = [(band == b).mean() for b in range(4)]
check(min(fractions) > 0.03, 'all four bands on screen (fractions %s)' % np.round(fractions, 3))
s = rp.SIZE
decoded = {'left': rp.decode(band, int(0.08 * s), int(0.1 * s), int(0.42 * s), int(0.9 * s)),
           'right': rp.decode(band, int(0.58 * s), int(0.1 * s), int(0.92 * s), int(0.9 * s))}
for side in ('left', 'right'):
    angle, pairs = decoded[side]
    check(pairs > 10000, '%s half decodes (%d pixel pairs)' % (side, pairs))
    check(abs(math.sin(angle)) > math.sin(math.radians(70)),
          '%s half moves along the field, along y (%.0f deg)' % (side, math.degrees(angle)))
    check(rp.angle_between(angle, expected[side]) < math.radians(30),
          '%s half moves as RAPMotion says (decoded %.0f, RAPMotion %.0f deg)'
          % (side, math.degrees(angle), math.degrees(expected[side])))
check(rp.angle_between(decoded['left'][0], decoded['right'][0]) > math.radians(150),
      'the two halves move opposite ways across the ridge')

# Display properties reach the mapper: Gooch shading changes the light band.
display.RAPShading = 'Gooch'
Render(view)
gooch = os.path.join(out, 'pvpython_rap_surface_gooch.png')
SaveScreenshot(gooch, view, ImageResolution=[rp.SIZE, rp.SIZE])
check(np.abs(rp.read_png(gooch) - rp.read_png(shot)).mean() > 1.0,
      'RAPShading Gooch changes the picture')

check.finish()
