"""Writes project.json for a simulated crypt (`simulate --crypt BAYS`), made as the chapel's is
(assets/chapel/make_project.py): landmarks placed as a user would click them, snapped to the scan,
the cutting planes and the components (paper section 3.2).

Spots: on the floor in the aisles, on the long walls above the shelves, along the springing of the
vaults, on the end walls, and on the front faces of the piers (a vertical plane through each pier's
middle splits the bays). A spot snaps to the nearest point of the scan's *preview* (an even,
seeded subsample of at most 2 M points, what the Blender preview shows and the Place landmarks
tool snaps to), so a scan of hundreds of millions of points is never read whole. Components, first
match wins: the ground; per bay its north wall and shelves, its south wall and shelves, its stack
of bones (every other bay); the remainder "vault" (the vaults, the arches, the end walls). Crypt
frame (the simulator's): x along the crypt, y south -> north, z up, floor z = 0.

    PYTHONPATH=addon /usr/bin/python3 assets/crypt/make_project.py OUT/scan.ply OUT/project.json
"""
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "addon"))
sys.path.insert(0, os.path.join(HERE, "..", "chapel"))

from make_project import FILLED, HOLES, MESH, fit_planes, kept_sides, snap  # noqa: E402  (the chapel's)
from reliquary import project as project_io  # noqa: E402
from reliquary.outofcore import rows_at, scan_rows  # noqa: E402
from reliquary.preview import preview_indices  # noqa: E402

PREVIEW = 2_000_000
# The plain surfaces (the vaults, arches and end walls; the floor) are sampled at 2 cm instead of the
# shelves' 1.2 cm: they have no detail at that scale, and the model stays a few million triangles.
PLAIN = dict(MESH, size=0.02)


def spots_for(p):
    """{plane: [spot, ...]} for the crypt of scene parameters p (metres)."""
    B, W, H, n, pd = p["bay_length"], p["width"], p["wall_height"], p["bays"], p["pier_depth"]
    L = n * B
    xs = [(k + f) * B for k in range(n) for f in (0.3, 0.7)]
    pick = [xs[int(i * (len(xs) - 1) / 4)] for i in range(5)]  # five spots spread along the crypt
    spots = {
        "floor": [(x, 1.0 if i % 2 else W - 1.0, 0) for i, x in enumerate(pick)],
        "north": [(x, W, H - 0.2 - 0.1 * (i % 3)) for i, x in enumerate(pick)],
        "south": [(x, 0, H - 0.2 - 0.1 * (i % 3)) for i, x in enumerate(pick)],
        "springing": [(x, W if i % 2 else 0, H) for i, x in enumerate(pick)],
        "west": [(0, 1.2, 0.6), (0, 3.8, 1.8), (0, W / 2, H + 0.8), (0, 1.0, 2.5), (0, W - 1.0, 3.0)],
        "east": [(L, 1.2, 0.6), (L, 3.8, 1.8), (L, W / 2, H + 0.8), (L, 1.0, 2.5), (L, W - 1.0, 3.0)],
    }
    for k in range(1, n):  # the piers' front faces at x = k B
        spots["split-%d" % k] = [(k * B, pd, 0.5), (k * B, pd, 1.9), (k * B, W - pd, 0.9), (k * B, W - pd, 2.4),
                                 (k * B, pd, 2.6)]
    return spots


def components_for(p):
    """[(name, [(plane, a point on the kept side, margin)])] in order (first match wins)."""
    B, W, n = p["bay_length"], p["width"], p["bays"]
    out = [("ground", [("floor", (B / 2, W / 2, -1), 0.012)])]
    for k in range(n):
        xc = (k + 0.5) * B
        west = ("west", -0.015) if k == 0 else ("split-%d" % k, 0.0)
        east = ("east", -0.015) if k == n - 1 else ("split-%d" % (k + 1), 0.0)
        for side, y, front in (("north", W, "north-front"), ("south", 0.0, "south-front")):
            ref = (xc, y, 1)
            out.append(("bay-%d-%s" % (k + 1, side), [(front, ref, 0.0), (west[0], ref, west[1]),
                                                       (east[0], ref, east[1]), ("springing", ref, 0.0)]))
        if k % 2 == 1:  # the simulator's stacks stand in every other bay
            ref = (xc, W / 2, 0.5)
            out.append(("bay-%d-stack" % (k + 1), [(west[0], ref, 0.0), (east[0], ref, 0.0), ("stack-top", ref, 0.0),
                                                   ("north-front", ref, 0.0), ("south-front", ref, 0.0)]))
    return out


def main():
    scan, out = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    scene = json.load(open(os.path.join(os.path.dirname(scan), "scene.json")))
    params = scene["parameters"]
    n = scan_rows(scan)
    if n is None:
        raise SystemExit("%s: expected the simulator's binary PLY" % scan)
    offset = np.zeros(3)
    preview = rows_at(scan, preview_indices(n, PREVIEW), offset)  # what the Blender preview shows
    from reliquary import native

    index = native.load().PointIndex(preview.positions)
    spots = spots_for(params)
    landmarks = {k: [[round(x, 4) for x in q] for q in snap(index, preview.positions, v)] for k, v in spots.items()}
    planes = [{"name": k, "landmarks": k, "method": "orthogonal"} for k in spots]
    offsets = [("north-front", "north", 0.5), ("south-front", "south", 0.5),
               ("stack-top", "floor", params["stack_size"][2] + 0.25)]
    planes += [{"name": a, "offset_of": b, "distance": d} for a, b, d in offsets]
    draft = {"version": 1, "name": "crypt", "offset": [0.0, 0.0, 0.0], "preview_points": PREVIEW, "pose": "none",
             "scans": [{"name": "scan", "path": scan}], "landmarks": landmarks, "planes": planes,
             "components": [], "remainder": "vault"}
    centre = np.array([params["bays"] * params["bay_length"] / 2, params["width"] / 2, 1.5])
    matrices, fits = fit_planes(draft, offsets, centre)
    components = []
    for name, uses in components_for(params):
        chosen = kept_sides(matrices, uses, np.zeros(3))
        filled = name.endswith("-north") or name.endswith("-south")
        components.append({"name": name, "planes": chosen, "mesh": dict(PLAIN if name == "ground" else MESH),
                           "holes": dict(FILLED if filled else HOLES)})
    draft["components"] = components
    draft["remainder_mesh"] = dict(PLAIN)
    # No truth, no site, no seams step (the evaluation and the seams step read every scan point).
    draft["finish"] = {"weld": 0.0, "simplify_faces": 150000, "camera": True, "web": False, "truth": None}
    draft["seams"] = {"enabled": False}
    path = project_io.save(out, draft)
    worst = max(fits.items(), key=lambda kv: kv[1]["rms"])
    print("%d planes, %d components; worst fit %s RMS %.1f mm; wrote %s" % (
        len(fits), len(components), worst[0], 1000 * worst[1]["rms"], path))


if __name__ == "__main__":
    main()
