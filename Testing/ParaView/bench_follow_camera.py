"""Benchmark (not a test): what the RAP Surface representation's flow
adjustment (RAPFlowAdjust) costs per render, on the built-in flower.

  /opt/vtkrap-pvpython/usr/bin/pvpython bench_follow_camera.py <plugin .so> [repeats]

Median render time of 15 renders in four cases, in one process: adjustment
off or on, camera still or turning 7 degrees before every render; printed as
ratios to "off, still". With the camera still, the adjustment and the
mappers' buffers are reused; turning, vtkFlowAdjust runs once per render.
"""
import statistics
import sys
import time

from paraview.simple import *  # noqa: F401,F403

LoadPlugin(sys.argv[1], ns=globals())
repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
flower = RAPFlower()
crest = CrestLines(Input=flower)
field = TensorFieldPropagate(Input=flower, Curves=crest)
orient = RAPOrient(Input=field, Curves=crest)
view = CreateRenderView()
view.ViewSize = [800, 800]
display = Show(orient, view)
Render(view)
ResetCamera(view)
Render(view)
camera = GetActiveCamera()


def median_render(follow, turning, n=15):
    display.RAPFlowAdjust = follow
    Render(view)
    times = []
    for _ in range(n):
        if turning:
            camera.Azimuth(7)
        start = time.perf_counter()
        Render(view)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


print('%d cells, %d x %d view' % (orient.GetDataInformation().GetNumberOfCells(), 800, 800))
for _ in range(repeats):
    base = median_render(0, False)
    cases = [('off, turning', median_render(0, True)), ('on, still', median_render(1, False)),
             ('on, turning', median_render(1, True))]
    print('off, still %.4f s; ' % base + '; '.join('%s %.2fx' % (name, t / base) for name, t in cases))
