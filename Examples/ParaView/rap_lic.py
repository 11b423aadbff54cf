"""RAP and ParaView's Surface LIC on one surface: the flower's RAPs, its LIC,
and the two combined.

  /opt/vtkrap-pvpython/usr/bin/pvpython rap_lic.py [picture.png]

Surface LIC is built into Debian's ParaView 5.11 (the "Surface LIC"
representation; no plugin to load). The same display of RAP Orient's output
is drawn three times with the same camera: as RAP Surface (its flow
adjustment follows the view), as Surface LIC of the motion directions
(RAPDirection) and flat white on black (the surface's mask). The right panel
is the RAP picture times the LIC, vtkImageRAPLICBlend's formula (the LIC
blend of rap-illusion --lic): every colour channel times
(1 - BLEND) + BLEND * 2 * lic, with the LIC intensity scaled to a mean of 0.5
on the surface; mid-grey LIC leaves the RAP colour as it is, the streaks
darken and lighten it, so the RAPs' luminance order survives. The picture is
three panels side by side: RAP Surface, Surface LIC, RAP x LIC.

The plugin is looked for where `cmake --install` puts it, or in RAP_PLUGIN.
"""
import os
import sys
import tempfile

from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.util.numpy_support import vtk_to_numpy, numpy_to_vtk
import numpy as np

BLEND = 0.5
PANEL = 512

plugin = os.environ.get('RAP_PLUGIN', '/usr/local/lib/paraview-5.11/plugins/RAP/RAP.so')
LoadPlugin(plugin, ns=globals())

flower = RAPFlower()
crest = CrestLines(Input=flower)
field = TensorFieldPropagate(Input=flower, Curves=crest)
orient = RAPOrient(Input=field, Curves=crest)

view = GetActiveViewOrCreate('RenderView')
view.ViewSize = [PANEL, PANEL]
view.OrientationAxesVisibility = 0
if hasattr(view, 'UseColorPaletteForBackground'):
    view.UseColorPaletteForBackground = 0
display = Show(orient, view)
view.CameraPosition = [0.0, -1.2, 3.2]
view.CameraFocalPoint = [0.0, 0.0, 0.2]
view.CameraViewUp = [0.0, 1.0, 0.0]
ResetCamera(view)
view.GetActiveCamera().Dolly(1.45)   # the flower fills the panel


def capture(folder, name):
    """The view as an RGB array [row, column, 3] (row 0 at the bottom), 0-255 floats."""
    path = os.path.join(folder, name + '.png')
    SaveScreenshot(path, view, ImageResolution=[PANEL, PANEL])
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3].astype(float)


with tempfile.TemporaryDirectory() as folder:
    view.Background = [0.32, 0.34, 0.43]
    display.SetRepresentationType('RAP Surface')
    display.RAPScreenSize = 12
    display.RAPShading = 'None'
    rap = capture(folder, 'rap')

    display.SetRepresentationType('Surface LIC')
    display.ColorArrayName = ['POINTS', '']
    display.DiffuseColor = [1.0, 1.0, 1.0]
    display.SelectInputVectors = ['POINTS', 'RAPDirection']
    display.EnhanceContrast = 'LIC Only'
    display.NoiseGrainSize = 1
    lic = capture(folder, 'lic')

    display.SetRepresentationType('Surface')
    display.Ambient, display.Diffuse = 1.0, 0.0
    view.Background = [0.0, 0.0, 0.0]
    mask = capture(folder, 'mask').mean(axis=2) > 128
    display.Ambient, display.Diffuse = 0.0, 1.0
    display.SetRepresentationType('RAP Surface')

intensity = lic.mean(axis=2) / 255.0
intensity = intensity * (0.5 / max(intensity[mask].mean(), 1e-6))
factor = np.where(mask, (1.0 - BLEND) + BLEND * 2.0 * intensity, 1.0)
combined = np.clip(rap * factor[:, :, None], 0, 255)
picture = np.concatenate([rap, lic, combined], axis=1).astype(np.uint8)

if len(sys.argv) > 1:
    h, w, _ = picture.shape
    image = vtkImageData()
    image.SetDimensions(w, h, 1)
    scalars = numpy_to_vtk(picture.reshape(-1, 3), deep=1)
    scalars.SetName('RGB')
    image.GetPointData().SetScalars(scalars)
    writer = vtkPNGWriter()
    writer.SetFileName(sys.argv[1])
    writer.SetInputData(image)
    writer.Write()
    print('wrote ' + sys.argv[1])
