"""The holed box of tests/python/test_seams.py before and after the seams step, as coloured PLYs for
tests/bench/render_mesh.py (faces on a boundary red, closings green, the rest grey):

  PYTHONPATH=addon /usr/bin/python3 tests/bench/seams_box_picture.py OUTDIR
  blender -b --factory-startup --python tests/bench/render_mesh.py -- OUTDIR/box_before.ply docs/img/seams-box-before.png --axis x --size 700
  blender -b --factory-startup --python tests/bench/render_mesh.py -- OUTDIR/box_after.ply docs/img/seams-box-after.png --axis x --size 700

The camera looks along +x at the east wall (the large hole, cut by chords) with the west wall cut
away; the floor's small hole, the doorway (an opening: stays open) and the window (seen through:
stays open) are seen edge-on at the bottom, left and right.
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "addon"))
sys.path.insert(0, os.path.join(HERE, "..", "python"))

from reliquary import cloud as cloud_io  # noqa: E402
from reliquary.reconstruction import Mesh  # noqa: E402
from test_seams import box_scan, holed_box, seams, views_of, box_openings  # noqa: E402


def painted(mesh, inserted=None):
    """The mesh unwelded (three vertices per face) with a colour per face."""
    f = mesh.faces
    e = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    _, inv, count = np.unique(e, axis=0, return_inverse=True, return_counts=True)
    on_rim = (count[inv] == 1).reshape(3, -1).any(axis=0)
    colors = np.tile(np.array([[190, 190, 190]], np.uint8), (len(f), 1))
    if inserted is not None:
        colors[inserted] = (60, 170, 60)
    colors[on_rim] = (220, 40, 40)
    west = np.all(mesh.vertices[f][:, :, 0] < 1e-6, axis=1)  # a cutaway: the near wall is left out
    f, colors = f[~west], colors[~west]
    v = mesh.vertices[f.ravel()]
    return Mesh(v, np.arange(len(v), dtype=np.int32).reshape(-1, 3), mesh.offset, np.repeat(colors, 3, axis=0))


def main(out):
    os.makedirs(out, exist_ok=True)
    model = holed_box()
    scan, station = box_scan()
    after, _, report = seams.close_model(model, {"max_polygon": 20, "seen_tolerance": 0.02}, openings=box_openings(),
                                         views=views_of(scan, station))
    cloud_io.write(os.path.join(out, "box_before.ply"), painted(model).to_cloud())
    new = np.zeros(len(after.faces), bool)
    new[len(model.faces):] = True  # the closings follow the model's faces
    cloud_io.write(os.path.join(out, "box_after.ply"), painted(after, new).to_cloud())
    print("closed %d, open %s" % (report["closed"], [o["reason"][:20] for o in report["open"]]))


if __name__ == "__main__":
    main(sys.argv[1])
