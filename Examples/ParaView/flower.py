"""The built-in flower through the RAP filters in ParaView, shown as RAP Surface.

  /opt/vtkrap-pvpython/usr/bin/pvpython flower.py [picture.png]
  paraview --script=flower.py          (the GUI, PYTHONPATH as in the README)

The plugin is looked for where `cmake --install` puts it, or in RAP_PLUGIN.
"""
import os
import sys

from paraview.simple import *  # noqa: F401,F403

plugin = os.environ.get('RAP_PLUGIN', '/usr/local/lib/paraview-5.11/plugins/RAP/RAP.so')
LoadPlugin(plugin, ns=globals())

flower = RAPFlower()
crest = CrestLines(Input=flower)
field = TensorFieldPropagate(Input=flower, Curves=crest)
orient = RAPOrient(Input=field, Curves=crest)

view = GetActiveViewOrCreate('RenderView')
view.OrientationAxesVisibility = 0
display = Show(orient, view)
display.SetRepresentationType('RAP Surface')
display.RAPScreenSize = 16           # pixels per tile at least, kept as you zoom
view.CameraPosition = [0.0, -1.2, 3.2]
view.CameraFocalPoint = [0.0, 0.0, 0.2]
view.CameraViewUp = [0.0, 1.0, 0.0]
ResetCamera(view)

# RAP Surface adjusts the flow for the view by itself (RAPFlowAdjust); the
# filter judges one given camera and measures it (adjust.OppositeShare).
adjust = RAPFlowAdjust(Input=OutputPort(orient, 0), Curves=OutputPort(orient, 2))
adjust.CameraPosition = view.CameraPosition
adjust.CameraFocalPoint = view.CameraFocalPoint
adjust.CameraViewUp = view.CameraViewUp
adjust.CameraViewAngle = view.CameraViewAngle
adjust.ImageSize = view.ViewSize
Hide(orient, view)
Show(adjust, view).SetRepresentationType('RAP Surface')
Show(crest, view)
SetActiveSource(orient)
Render(view)

if len(sys.argv) > 1:
    SaveScreenshot(sys.argv[1], view, ImageResolution=[1280, 800])
    print('wrote ' + sys.argv[1])
