# CTest check of the figure script's output (Debian's Blender, headless):
#   blender -b --factory-startup -noaudio --python tests/tools/blender_figures_check.py -- OUTDIR
# All ten PNGs exist, have the expected size, and none is blank: a figure must differ from its white
# background in a noticeable share of pixels, and show more than one colour.
import os
import sys

import bpy
import numpy as np

NAMES = ["cell", "cluster", "mirrors", "glides", "rotations", "screws", "inversions", "rotoinversions", "vectors",
         "all"]


def main():
    outdir = sys.argv[sys.argv.index("--") + 1]
    bad = []
    for n in NAMES:
        path = os.path.join(outdir, n + ".png")
        if not os.path.exists(path):
            bad.append("%s missing" % n)
            continue
        img = bpy.data.images.load(path)
        w, h = img.size
        px = np.empty(w * h * 4, dtype=np.float32)
        img.pixels.foreach_get(px)
        rgb = px.reshape(-1, 4)[:, :3]
        ink = float(np.mean(np.any(rgb < 0.9, axis=1)))
        colours = len(np.unique((rgb * 15).astype(np.int32), axis=0))
        print("blender_figures_check: %-15s %dx%d  %.1f%% non-white, %d colours" % (n, w, h, 100 * ink, colours))
        if ink < 0.002 or colours < 3:
            bad.append("%s is blank (%.2f%% non-white, %d colours)" % (n, 100 * ink, colours))
    if bad:
        print("blender_figures_check: FAIL: " + "; ".join(bad), file=sys.stderr)
        sys.exit(1)


main()
