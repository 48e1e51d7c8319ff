"""Writes project.json for the simulated chapel: landmarks placed on the scan as a user would,
the cutting planes and the paper's components (section 3.2, Figure 12).

Each landmark is a spot a user would click (on the floor in the aisles, on the walls above the
shelves, on door reveals, on shelf uprights, along the springing of the vault), snapped to the
nearest point of scan.ply like the Place landmarks tool does. Each component keeps, for each of
its planes, the side holding a reference point, so the project does not depend on the sign a
fit gives its normal. Chapel frame (the simulator's): x west -> east (0..9 m), y south -> north
(0..4.5 m), z up, floor z = 0, walls to z = 3 m, door in the south wall at x 5..6 m.

    PYTHONPATH=addon /usr/bin/python3 assets/chapel/make_project.py [SCAN.ply [PROJECT.json]]
"""
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "addon"))

from reliquary import cloud as cloud_io  # noqa: E402
from reliquary import project as project_io  # noqa: E402
from reliquary.pipeline import plane_of_matrix  # noqa: E402

SCAN = os.path.join(HERE, "scan.ply")

# Where a user clicks, per plane (chapel coordinates, metres).
SPOTS = {
    "floor": [(1.0, 1.0, 0), (1.5, 3.5, 0), (5.5, 2.2, 0), (8.6, 1.1, 0), (8.0, 3.4, 0)],
    "north": [(0.8, 4.5, 2.6), (3.5, 4.5, 2.85), (5.2, 4.5, 2.5), (7.0, 4.5, 2.9), (8.3, 4.5, 2.6)],
    "south": [(1.0, 0, 2.6), (2.6, 0, 2.9), (3.9, 0, 2.5), (7.2, 0, 2.6), (8.5, 0, 2.85)],
    "west": [(0, 1.2, 0.6), (0, 3.2, 1.8), (0, 2.25, 3.8), (0, 1.0, 2.8), (0, 3.5, 3.2)],
    "east": [(9, 1.2, 0.6), (9, 3.2, 1.8), (9, 2.25, 3.8), (9, 1.0, 2.8), (9, 3.5, 3.2)],
    "springing": [(1.5, 4.5, 3.0), (7.5, 4.5, 3.0), (2.0, 0, 3.0), (7.0, 0, 3.0), (4.5, 4.5, 3.0)],
    "door-west": [(5, -0.2, 0.6), (5, -0.3, 1.7), (5, -0.9, 1.2), (5, -0.6, 2.3), (5, -1.4, 1.6)],
    "door-east": [(6, -0.2, 0.6), (6, -0.3, 1.7), (6, -0.9, 1.2), (6, -0.6, 2.3), (6, -1.4, 1.6)],
    "split-3": [(3.0, 4.1, 0.4), (3.0, 4.1, 1.1), (3.0, 4.1, 1.8), (3.0, 4.5, 2.6), (3.0, 4.5, 2.9)],
    "split-6": [(6.0, 4.1, 0.4), (6.0, 4.1, 1.1), (6.0, 4.1, 1.8), (6.0, 4.5, 2.6), (6.0, 4.5, 2.9)],
}
# Parallel copies (paper Fig. 7): the shelf fronts 0.45 m off the long walls, the tops of the boxes.
OFFSETS = [("north-front", "north", 0.45), ("south-front", "south", 0.45), ("box-top", "floor", 1.45)]

# Components in order (first match wins), each plane with a point on its kept side and a margin
# (how far the kept region reaches past the plane, away from that point; negative: short of it).
COMPONENTS = [
    ("ground", [("floor", (4.5, 2.2, -1), 0.012), ("south", (4.5, 2.0, 1), 0.01)]),
    ("entrance", [("door-west", (5.5, -1, 1), 0.01), ("door-east", (5.5, -1, 1), 0.01),
                  ("south", (5.5, -1, 1), 0.03), ("springing", (5.5, -1, 1), 0.0)]),
    ("wall-shelf-5", [("south-front", (2, 0, 1), 0.0), ("door-west", (2, 0, 1), 0.0),
                      ("west", (2, 0, 1), -0.015), ("springing", (2, 0, 1), 0.0)]),
    ("wall-shelf-4", [("south-front", (7, 0, 1), 0.0), ("door-east", (7, 0, 1), 0.0),
                      ("east", (7, 0, 1), -0.015), ("springing", (7, 0, 1), 0.0)]),
    ("wall-shelf-1", [("north-front", (1, 4.5, 1), 0.0), ("split-3", (1, 4.5, 1), 0.0),
                      ("west", (1, 4.5, 1), -0.015), ("springing", (1, 4.5, 1), 0.0)]),
    ("wall-shelf-2", [("north-front", (4.5, 4.5, 1), 0.0), ("split-3", (4.5, 4.5, 1), 0.0),
                      ("split-6", (4.5, 4.5, 1), 0.0), ("springing", (4.5, 4.5, 1), 0.0)]),
    ("wall-shelf-3", [("north-front", (8, 4.5, 1), 0.0), ("split-6", (8, 4.5, 1), 0.0),
                      ("east", (8, 4.5, 1), -0.015), ("springing", (8, 4.5, 1), 0.0)]),
    ("box-1", [("door-west", (3.4, 2.2, 0.5), 0.0), ("west", (3.4, 2.2, 0.5), -0.015),
               ("box-top", (3.4, 2.2, 0.5), 0.0)]),
    ("box-2", [("door-west", (7.5, 2.2, 0.5), 0.0), ("east", (7.5, 2.2, 0.5), -0.015),
               ("box-top", (7.5, 2.2, 0.5), 0.0)]),
]
REMAINDER = "roof"  # the vault and the two plain end walls

# Workflow II (paper sections 3.3-3.4): Poisson-disk sampling at 1.2 cm (1 cm for a scan of more
# than DENSE points: the 10 M chapel's F-score at 5 mm 0.930 -> 0.954 with it and radii 1, 2, 3 r,
# docs/benchmarks.md, Workflow II, 2026-12-18; on this 300 k sample the 1 cm disk keeps more points
# for no better F and doubles the seams step), ball pivoting with radii 1, 2 and 3 r (the first ball
# no larger than a bone: box F 0.806 / 0.802 -> 0.832 / 0.847 here against 1.5, 3, 6 r), holes of up
# to 30 edges closed; the walls behind all five shelf runs are filled from their bounding box
# (face auto: the busiest face looking away from the scanners, i.e. the wall).
MESH = {"sampling": "poisson", "by": "radius", "size": 0.012, "normals_k": 16, "radii": [1.0, 2.0, 3.0],
        "min_component": 50}
DENSE, DENSE_SIZE = 5_000_000, 0.01
HOLES = {"close_max_edges": 30, "fill": [], "patches": []}
FILLED = {"close_max_edges": 30, "fill": [{"face": "auto", "mode": "holes"}], "patches": []}
FILL = ("wall-shelf-1", "wall-shelf-2", "wall-shelf-3", "wall-shelf-4", "wall-shelf-5")
FINISH = {"weld": 0.0, "simplify_faces": 150000, "camera": True, "web": True, "tau": 0.01}

# The doorway's outer end (where the scan stops, beyond the steps) stays open: the seams step closes
# every other loop of the model (docs/project-file.md, "openings").
OPENINGS = [{"name": "doorway", "min": [4.7, -3.0, -1.0], "max": [6.3, -1.6, 3.5]}]


def snap(index, positions, spots):
    """The scan point nearest each spot (what Place landmarks does, through a PointIndex)."""
    spots = np.asarray(spots, dtype=np.float64)
    idx, dist = index.nearest(spots.astype(np.float32))
    out = []
    for s, i, d in zip(spots, np.asarray(idx), np.asarray(dist)):
        if d > 0.08:
            raise SystemExit("spot %s: nearest scan point is %.2f m away (not scanned?)" % (s.tolist(), d))
        out.append(positions[int(i)].astype(np.float64).tolist())
    return out


def fit_planes(draft, offsets, centre):
    """(matrices, fits) of the draft project's planes; the offset copies (draft["planes"] ends with
    them, in the order of `offsets`) get the sign that moves them towards `centre` (the room)."""
    p = project_io.validate(json.loads(json.dumps(draft)))
    matrices, fits = project_io.plane_matrices(p, scan_centre=centre)
    first = len(draft["planes"]) - len(offsets)
    for i, (name, src, d) in enumerate(offsets):  # flip where the fit's normal points out of the room
        q, n = plane_of_matrix(matrices[src])
        if np.dot(centre - q, n) < 0:
            draft["planes"][first + i]["distance"] = -d
    p = project_io.validate(json.loads(json.dumps(draft)))
    return project_io.plane_matrices(p, scan_centre=centre)


def kept_sides(matrices, uses, offset):
    """A component's planes: for each (plane, a point on its kept side, margin) the side holding the
    point, the margin reaching past the plane away from it."""
    chosen = []
    for plane, ref, margin in uses:
        q, n = plane_of_matrix(matrices[plane])
        s = 1.0 if np.dot(np.asarray(ref, dtype=np.float64) - offset - q, n) >= 0 else -1.0
        chosen.append({"plane": plane, "keep": "positive" if s > 0 else "negative", "offset": round(-margin * s, 6)})
    return chosen


def main():
    scan = os.path.abspath(sys.argv[1]) if len(sys.argv) > 1 else SCAN
    out = os.path.abspath(sys.argv[2]) if len(sys.argv) > 2 else os.path.join(HERE, "project.json")
    c = cloud_io.read(scan)
    mesh = dict(MESH, size=DENSE_SIZE) if len(c) > DENSE else dict(MESH)
    from reliquary import native

    index = native.load().PointIndex(c.positions)  # positions are the scene frame (local to the offset)
    offset = [float(v) for v in c.offset]
    spots = {k: [np.asarray(s, dtype=np.float64) - c.offset for s in v] for k, v in SPOTS.items()}
    landmarks = {k: [[round(x, 4) for x in p] for p in snap(index, c.positions, v)] for k, v in spots.items()}
    planes = [{"name": k, "landmarks": k, "method": "orthogonal"} for k in SPOTS]
    planes += [{"name": n, "offset_of": src, "distance": d} for n, src, d in OFFSETS]
    draft = {"version": 1, "name": "chapel", "offset": offset, "preview_points": 2_000_000,
             "pose": "none", "scans": [{"name": "scan", "path": scan}], "landmarks": landmarks,
             "planes": planes, "components": [], "remainder": REMAINDER}
    centre = project_io.scans_centre([c], [np.eye(4)])
    matrices, fits = fit_planes(draft, OFFSETS, centre)
    components = []
    for name, uses in COMPONENTS:
        components.append({"name": name, "planes": kept_sides(matrices, uses, c.offset), "mesh": dict(mesh),
                           "holes": dict(FILLED if name in FILL else HOLES)})
    draft["components"] = components
    draft["remainder_mesh"] = dict(mesh)
    draft["finish"] = dict(FINISH)
    truth = os.path.join(os.path.dirname(scan), "truth.ply")  # the simulation's own (simulate OUT writes it)
    if os.path.isfile(truth):
        draft["finish"]["truth"] = truth
    draft["openings"] = OPENINGS
    with open(os.path.join(HERE, "annotations.json"), encoding="utf-8") as f:  # the site's hotspots
        draft["annotations"] = json.load(f)
    path = project_io.save(out, draft)
    for name, f in fits.items():
        print("%-10s %d landmarks, RMS %.1f mm" % (name, len(f["residuals"]), 1000 * f["rms"]))
    print("wrote", path)


if __name__ == "__main__":
    main()
