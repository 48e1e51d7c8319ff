"""A region of the sample chapel before and after the seams step, as coloured PLYs for
tests/bench/render_mesh.py (faces on a boundary red, seam strips blue, closings green, the rest in
the scan's colours, lightened):

  PYTHONPATH=addon /usr/bin/python3 tests/bench/seams_chapel_picture.py assets/chapel/project.json CACHE_DIR OUTDIR \
        [--box 2.3,3.9,0,3.7,4.6,3.1]
  blender -b --factory-startup --python tests/bench/render_mesh.py -- OUTDIR/before.ply docs/img/seams-before.png --axis y --size 1000
  blender -b --factory-startup --python tests/bench/render_mesh.py -- OUTDIR/after.ply docs/img/seams-after.png --axis y --size 1000

CACHE_DIR is tests/bench/holes_census.py's (the merged model, made there once). The default box is
the north wall around the split-3 cut (x = 3 m) up to the springing, seen from the room (+y).
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "addon"))
sys.path.insert(0, HERE)

from holes_census import merged_model, parser  # noqa: E402
from reliquary import cloud as cloud_io  # noqa: E402
from reliquary import native  # noqa: E402
from reliquary import project as project_io  # noqa: E402
from reliquary.reconstruction import Mesh  # noqa: E402
from reliquary.seams import close_model  # noqa: E402


def painted(mesh, box, kind=None):
    """The faces of `mesh` inside `box` unwelded, coloured: rim red, kind 1 (strips) blue, 2 green."""
    f = mesh.faces
    e = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    _, inv, count = np.unique(e, axis=0, return_inverse=True, return_counts=True)
    on_rim = (count[inv] == 1).reshape(3, -1).any(axis=0)
    c = mesh.vertices[f].mean(axis=1)
    inside = np.all((c >= box[:3]) & (c <= box[3:]), axis=1)
    colors = (0.5 * mesh.colors[f[:, 0]].astype(np.float64) + 0.5 * 230).astype(np.uint8) if mesh.colors is not None \
        else np.full((len(f), 3), 190, np.uint8)
    if kind is not None:
        colors[kind == 1] = (40, 90, 230)
        colors[kind == 2] = (40, 180, 60)
    colors[on_rim] = (225, 30, 30)
    f, colors = f[inside], colors[inside]
    v = mesh.vertices[f.ravel()]
    return Mesh(v, np.arange(len(v), dtype=np.int32).reshape(-1, 3), mesh.offset, np.repeat(colors, 3, axis=0))


def insert_kind(out, inserts):
    """Per face of `out`: 1 where it is a seam strip's face, 2 a closing's, else 0 (matched by centroid)."""
    kind = np.zeros(len(out.faces), np.int8)
    centres = out.vertices[out.faces].mean(axis=1).astype(np.float32)
    for k, _, m in inserts:
        if not len(m.faces):
            continue
        idx = native.load().PointIndex(np.ascontiguousarray(m.vertices[m.faces].mean(axis=1), np.float32))
        near = np.asarray(idx.nearest(centres)[1]) < 1e-6
        kind[near] = 1 if k == "seams" else 2
    return kind


def main():
    ap = parser(__doc__)
    ap.add_argument("out")
    ap.add_argument("--box", default="2.3,3.9,0,3.7,4.6,3.1")
    a = ap.parse_args()
    box = np.array([float(x) for x in a.box.split(",")])
    project = project_io.load(a.project)
    model, _, _, views, _, _ = merged_model(a.project, a.cache)
    out, inserts, report = close_model(model, project.get("seams"), openings=project.get("openings"), views=views)
    os.makedirs(a.out, exist_ok=True)
    cloud_io.write(os.path.join(a.out, "before.ply"), painted(model, box).to_cloud())
    cloud_io.write(os.path.join(a.out, "after.ply"), painted(out, box, insert_kind(out, inserts)).to_cloud())
    print("holes %d -> %d, boundary edges %d -> %d" % (report["before"]["holes"], report["after"]["holes"],
                                                       report["before"]["boundary_edges"], report["after"]["boundary_edges"]))


if __name__ == "__main__":
    main()
