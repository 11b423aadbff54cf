"""pvpython: Examples/ParaView/rap_lic.py, RAP and Surface LIC on one surface.

Runs the example (RAP Surface, Surface LIC and the two combined, three panels
side by side), reads its picture back and decodes it:
- the RAP panel and the combined panel both show the four RAP band classes,
  and the combined panel's bands still decode to the RAP panel's motion
  (window by window);
- the LIC panel is streaked (structure-tensor coherence per window) and its
  streaks (the direction of least luminance change) run along the RAP motion
  within 30 degrees, mod 180, in most windows: not in all, since the LIC
  follows the projected field while the bands' order runs along the
  stripes' on-screen normal, and the two part where the petals are seen
  obliquely;
- the combined panel carries those streaks: inside a band, luminance changes
  across the LIC's streaks much more than along them (1.5 times, and 6 grey
  levels more than in the RAP panel), which the plain RAP panel (flat bands:
  what varies there, filtered tile edges, has no direction) does not show.

Usage: pvpython test_rap_lic.py <plugin .so> <output folder> <example script>
"""
import math
import os
import runpy
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rap_paraview as rp  # noqa: E402
import numpy as np  # noqa: E402

check = rp.Checks()


plugin_path, out, example = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(out, exist_ok=True)
picture_path = os.path.join(out, 'paraview_rap_lic.png')
os.environ['RAP_PLUGIN'] = plugin_path
sys.argv = [example, picture_path]
runpy.run_path(example, run_name='__main__')

picture = rp.read_png(picture_path)
h, w, _ = picture.shape
P = w // 3
check(w == 3 * P and h == P, 'three square panels (%d x %d)' % (w, h))
rap, lic, combined = picture[:, :P], picture[:, P:2 * P], picture[:, 2 * P:]


def bands(rgb):
    """Band class per pixel from hue and lightness, for colours scaled by the LIC
    (black, blue dark, white, yellow light: 0-3; -1 other, e.g. the background)."""
    r, g, b = rgb[:, :, 0], rgb[:, :, 1], rgb[:, :, 2]
    mx, mn = rgb.max(axis=2), rgb.min(axis=2)
    out = np.full(r.shape, -1)
    out[mx < 45] = 0
    out[b - np.maximum(r, g) > 60] = 1
    out[(mx - mn < 50) & (mn > 100)] = 2
    out[np.minimum(r, g) - b > 60] = 3
    return out


surface = bands(rap) >= 0
check(surface.mean() > 0.15, 'the flower fills the picture (%.2f of the RAP panel)' % surface.mean())
for name, panel in (('RAP', rap), ('combined', combined)):
    b = bands(panel)
    fractions = [(b == k).sum() / max(surface.sum(), 1) for k in range(4)]
    check(min(fractions) > 0.03, 'the %s panel shows the four bands (%s)' % (name, np.round(fractions, 3)))

luminance = {name: panel.mean(axis=2) for name, panel in (('rap', rap), ('lic', lic), ('combined', combined))}
band_rap, band_combined = bands(rap), bands(combined)
gy, gx = np.gradient(luminance['lic'])
W = 32
agree = decoded_same = windows = 0
coherence = []
across = {'rap': [], 'combined': []}
along = {'rap': [], 'combined': []}
for y0 in range(0, P - W + 1, W):
    for x0 in range(0, P - W + 1, W):
        if surface[y0:y0 + W, x0:x0 + W].mean() < 0.95:
            continue
        theta, pairs = rp.decode(band_rap, x0, y0, x0 + W, y0 + W)
        if pairs < 500:
            continue
        windows += 1
        theta_c, pairs_c = rp.decode(band_combined, x0, y0, x0 + W, y0 + W)
        if pairs_c > 300 and rp.angle_between(theta, theta_c) < math.radians(30):
            decoded_same += 1
        jxx = (gx[y0:y0 + W, x0:x0 + W] ** 2).sum()
        jyy = (gy[y0:y0 + W, x0:x0 + W] ** 2).sum()
        jxy = (gx[y0:y0 + W, x0:x0 + W] * gy[y0:y0 + W, x0:x0 + W]).sum()
        streak = 0.5 * math.atan2(2 * jxy, jxx - jyy) + 0.5 * math.pi
        root = math.sqrt((jxx - jyy) ** 2 + 4 * jxy ** 2)
        coherence.append(root / max(jxx + jyy, 1e-9))
        d = abs((streak - theta + 0.5 * math.pi) % math.pi - 0.5 * math.pi)
        agree += 1 if d < math.radians(30) else 0
        # Luminance differences two pixels along and across the LIC's
        # streaks, between pixels of the same band.
        t = np.array([math.cos(streak), math.sin(streak)])
        for name, band in (('rap', band_rap), ('combined', band_combined)):
            lum = luminance[name]
            for store, (dx, dy) in ((along, 2 * t), (across, 2 * np.array([-t[1], t[0]]))):
                dx, dy = int(round(dx)), int(round(dy))
                ys, xs = np.mgrid[y0 + 3:y0 + W - 3, x0 + 3:x0 + W - 3]
                same = (band[ys, xs] == band[ys + dy, xs + dx]) & (band[ys, xs] >= 0)
                store[name].extend(np.abs(lum[ys, xs] - lum[ys + dy, xs + dx])[same].tolist())
check(windows >= 20, '%d windows on the surface with decodable RAPs' % windows)
check(np.median(coherence) > 0.3,
      'the LIC panel is streaked (median structure-tensor coherence %.2f)' % np.median(coherence))
check(agree >= 0.55 * windows,
      "the LIC streaks run along the RAPs' motion (within 30 degrees) in %d of %d windows" % (agree, windows))
check(decoded_same >= 0.8 * windows,
      'the combined bands decode to the RAP motion in %d of %d windows' % (decoded_same, windows))
a_c, x_c = np.mean(along['combined']), np.mean(across['combined'])
a_r, x_r = np.mean(along['rap']), np.mean(across['rap'])
print("     mean |dL| inside a band, along / across the LIC's streaks: RAP %.1f / %.1f, combined %.1f / %.1f"
      % (a_r, x_r, a_c, x_c))
check(x_c > 1.5 * a_c and x_c > x_r + 6, "the combined panel carries the LIC's streaks")
check(x_r < 1.2 * a_r, 'the plain RAP panel has none (no direction: its bands are flat)')

check.finish()
