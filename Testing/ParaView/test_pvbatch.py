"""pvbatch, serial and under MPI: the same field and the same picture.

  pvbatch test_pvbatch.py <plugin .so> <folder> serial
  mpiexec -n 2 pvbatch test_pvbatch.py <plugin .so> <folder> mpi
  pvpython test_pvbatch.py <plugin .so> <folder> compare

serial: the chain on the raised square on one process. mpi: the same square
redistributed over the ranks (Redistribute DataSet, then Extract Surface), so
that each rank holds a piece (checked), then the same chain; the plugin's
filters gather the pieces on rank 0 (Plugin/Module/rapPieceGather.h). Each run
writes RAP Orient's surface (fetched to rank 0) and a RAP Surface screenshot.
compare: the two fields at the same global point ids (FieldDirection as lines,
RAPDirection as motions) and the decoded motion of the two pictures in 40 x 40
pixel blocks, each within 1 degree (median), and the pieces were two.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rap_paraview as rp  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from paraview import servermanager  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLPolyDataReader  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
import numpy as np  # noqa: E402

plugin_path, out, mode = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(out, exist_ok=True)


def run(split):
    plugin = rp.load_plugin(plugin_path)
    surface = rp.ridge_surface(split=split)
    ranks = ProcessIdScalars(Input=surface)
    ranks.UpdatePipeline()
    span = ranks.GetPointDataInformation().GetArray('ProcessId').GetRange()
    with open(os.path.join(out, mode + '_ranks.txt'), 'w') as f:
        f.write('%d %d\n' % (int(span[0]), int(span[1])))
    _, _, orient = rp.chain(surface, plugin)
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(servermanager.Fetch(orient))
    writer.SetFileName(os.path.join(out, mode + '.vtp'))
    writer.Write()
    view = rp.top_view()
    display = Show(orient, view)
    display.SetRepresentationType('RAP Surface')
    display.RAPShading = 'None'
    rp.aim(view)
    Render(view)
    SaveScreenshot(os.path.join(out, mode + '.png'), view, ImageResolution=[rp.SIZE, rp.SIZE])
    print('all checks passed: wrote %s.vtp and %s.png' % (mode, mode))


def read(name):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(out, name + '.vtp'))
    reader.Update()
    mesh = reader.GetOutput()
    ids = vtk_to_numpy(mesh.GetPointData().GetArray('GlobalPointIds')).astype(int)
    order = np.argsort(ids)
    get = lambda n: vtk_to_numpy(mesh.GetPointData().GetArray(n))[order]  # noqa: E731
    return ids[order], get('FieldDirection'), get('RAPDirection')


def compare():
    check = rp.Checks()

    with open(os.path.join(out, 'mpi_ranks.txt')) as f:
        low, high = map(int, f.read().split())
    check((low, high) == (0, 1), 'under MPI the surface was split over ranks 0 and 1')
    ids_s, field_s, motion_s = read('serial')
    ids_m, field_m, motion_m = read('mpi')
    check(len(ids_s) > 4000 and np.array_equal(ids_s, ids_m),
          'both runs give every point (%d and %d)' % (len(ids_s), len(ids_m)))
    lines = np.degrees(np.arccos(np.clip(np.abs(np.sum(field_s * field_m, axis=1)), 0, 1)))
    motions = np.degrees(np.arccos(np.clip(np.sum(motion_s * motion_m, axis=1), -1, 1)))
    check(np.median(lines) < 1.0, 'the same line field (median %.3g deg, max %.3g)'
          % (np.median(lines), lines.max()))
    check(np.median(motions) < 1.0, 'the same motion (median %.3g deg, %.2f%% of points differ by over 90)'
          % (np.median(motions), 100 * np.mean(motions > 90)))
    bands = [rp.classify(rp.read_png(os.path.join(out, m + '.png'))) for m in ('serial', 'mpi')]
    differences = []
    for y in range(40, rp.SIZE - 80, 40):
        for x in range(40, rp.SIZE - 80, 40):
            a, na = rp.decode(bands[0], x, y, x + 40, y + 40)
            b, nb = rp.decode(bands[1], x, y, x + 40, y + 40)
            if na > 1000 and nb > 1000:
                differences.append(math.degrees(rp.angle_between(a, b)))
    check(len(differences) > 100 and np.median(differences) < 1.0,
          'the same decoded picture (%d blocks, median %.3g deg)'
          % (len(differences), np.median(differences) if differences else -1))
    check.finish()


if mode == 'compare':
    compare()
else:
    run(split=(mode == 'mpi'))
