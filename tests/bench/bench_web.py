"""Web walkthrough figures: site payload against Open3D's .glb of the same model, time to first
frame and median frame time at 1280x800 in headless Chromium (software GL: SwiftShader, no GPU).

  PYTHONPATH=addon /usr/bin/python3 tests/bench/bench_web.py MODEL.ply|MODEL.glb [--web-faces 150000]
  PYTHONPATH=addon /usr/bin/python3 tests/bench/bench_web.py --stand-in 2500000   # see stand_in()
  PYTHONPATH=addon /usr/bin/python3 tests/bench/bench_web.py SCRATCH/workflow_10m/ours.ply \
        --colours-from assets/chapel/truth.ply   # the 10 M chapel's reconstruction (bench_workflow.py --keep)

Each step runs as a whole process where a user would run one: `reliquary web` (read, simplify,
bake the texture, encode, write) and Open3D's write_triangle_mesh to .glb (read the .ply, write) side by side.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "addon"))
PY = "/usr/bin/python3"


def stand_in(triangles, path, seed=1, noise=0.001):
    """The simulated chapel's ground-truth mesh (assets/chapel/truth.ply) split 1 -> 4 while that
    stays within `triangles`, then its largest triangles split 1 -> 3 at their centroid up to
    `triangles`, every vertex moved by Gaussian noise (sigma `noise` m per axis) and its
    colour by +-8: a stand-in for a reconstructed scan model of that size (real scans are noisier
    still, so they compress a little worse)."""
    from reliquary import cloud

    c = cloud.read(os.path.join(ROOT, "assets", "chapel", "truth.ply"))
    v, f, col = c.positions.astype(np.float64), c.faces.astype(np.int64), c.colors.astype(np.int64)
    while 4 * len(f) <= triangles:
        e = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
        uniq, inv = np.unique(e, axis=0, return_inverse=True)
        mid = len(v) + inv.reshape(3, -1).T  # midpoints of edges 01, 12, 20
        v = np.concatenate([v, (v[uniq[:, 0]] + v[uniq[:, 1]]) / 2])
        col = np.concatenate([col, (col[uniq[:, 0]] + col[uniq[:, 1]]) // 2])
        a, b, cc = f[:, 0], f[:, 1], f[:, 2]
        m01, m12, m20 = mid[:, 0], mid[:, 1], mid[:, 2]
        f = np.concatenate([np.stack([a, m01, m20], 1), np.stack([m01, b, m12], 1),
                            np.stack([m20, m12, cc], 1), np.stack([m01, m12, m20], 1)])
    extra = (triangles - len(f)) // 2  # the largest triangles split at their centroid (1 -> 3, no cracks)
    if extra > 0:
        area = np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1)
        pick = np.argsort(-area)[:extra]
        c = len(v) + np.arange(extra)
        v = np.concatenate([v, v[f[pick]].mean(axis=1)])
        col = np.concatenate([col, col[f[pick]].mean(axis=1).astype(np.int64)])
        a, b, cc = f[pick, 0], f[pick, 1], f[pick, 2]
        keep = np.ones(len(f), dtype=bool)
        keep[pick] = False
        f = np.concatenate([f[keep], np.stack([a, b, c], 1), np.stack([b, cc, c], 1), np.stack([cc, a, c], 1)])
    rng = np.random.default_rng(seed)
    v = v + rng.normal(0, noise, v.shape)
    col = np.clip(col + rng.integers(-8, 9, col.shape), 0, 255)
    cloud.write(path, cloud.PointCloud(positions=v.astype(np.float32), colors=col.astype(np.uint8),
                                       faces=f.astype(np.int32)))
    return len(f)


def colour_from(model, reference, path):
    """model (a .ply mesh without colours, e.g. bench_workflow.py's reconstruction) with each
    vertex coloured by the reference mesh's vertex colours at its closest surface point (native
    MeshIndex), written to path: a real reconstruction's geometry with the truth's colours."""
    from reliquary import cloud, native

    m, ref = cloud.read(model), cloud.read(reference)
    if ref.colors is None or ref.faces is None:
        raise ValueError("%s: expected a coloured mesh" % reference)
    local = np.asarray(m.world_positions(), dtype=np.float64) - np.asarray(ref.offset, dtype=np.float64)
    q = native.load().MeshIndex(ref.positions, ref.faces).closest_points(local.astype(np.float32))
    tri = ref.faces[np.asarray(q["triangles"])]
    w = np.asarray(q["barycentrics"], dtype=np.float64)
    col = np.einsum("ij,ijk->ik", w, ref.colors.astype(np.float64)[tri])
    m.colors = np.clip(np.rint(col), 0, 255).astype(np.uint8)
    cloud.write(path, m)
    return len(m.faces)


def timed(cmd, env=None):
    t0 = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        raise RuntimeError("%s failed: %s" % (cmd[:4], r.stderr[-2000:]))
    return time.perf_counter() - t0, r.stdout


O3D_GLB = """
import sys, open3d as o3d
m = o3d.io.read_triangle_mesh(sys.argv[1])
assert o3d.io.write_triangle_mesh(sys.argv[2], m)
"""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("model", nargs="?")
    ap.add_argument("--stand-in", type=int, default=0, help="make the truth.ply stand-in with this many triangles")
    ap.add_argument("--web-faces", type=int, default=150000)
    ap.add_argument("--colours-from", default=None, help="colour MODEL's vertices from this coloured mesh first "
                    "(e.g. assets/chapel/truth.ply for bench_workflow.py's uncoloured reconstruction)")
    ap.add_argument("--frames", type=int, default=60)
    ap.add_argument("--keep", default=None, help="folder for the site (kept)")
    args = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="bench-web-")
    model = args.model
    if args.stand_in:
        model = os.path.join(tmp, "stand_in.ply")
        n = stand_in(args.stand_in, model)
        print("stand-in model: %d triangles (%.1f MB PLY)" % (n, os.path.getsize(model) / 1e6))
    if model is None:
        ap.error("give MODEL or --stand-in N")
    if args.colours_from:
        coloured = os.path.join(tmp, "coloured.ply")
        n = colour_from(model, args.colours_from, coloured)
        print("%s coloured from %s: %d triangles" % (model, args.colours_from, n))
        model = coloured
    print("load before:", open("/proc/loadavg").read().split()[:3])
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "addon"))
    site = args.keep or os.path.join(tmp, "site")
    t_ours, out = timed([PY, "-m", "reliquary", "web", model, site, "--web-faces", str(args.web_faces)], env)
    print(out.strip())
    files = {n: os.path.getsize(os.path.join(site, n)) for n in os.listdir(site)}
    total = sum(files.values())
    row = dict(model=os.path.basename(model), site_bytes=total, files=files, reliquary_web_s=round(t_ours, 2))
    if model.lower().endswith(".ply"):
        o3d_glb = os.path.join(tmp, "open3d.glb")
        try:
            t_o3d, _ = timed([PY, "-c", O3D_GLB, model, o3d_glb])
            row.update(open3d_glb_bytes=os.path.getsize(o3d_glb), open3d_s=round(t_o3d, 2),
                       full_glb_vs_open3d=round(os.path.getsize(o3d_glb) / files["full.glb"], 2))
        except RuntimeError as exc:
            row["open3d_error"] = str(exc)[:200]
    _, frames = timed(["node", os.path.join(ROOT, "tests", "web", "bench_frames.mjs"), site, "--frames", str(args.frames)])
    row["browser"] = json.loads(frames.strip().splitlines()[-1])
    print("load after:", open("/proc/loadavg").read().split()[:3])
    print(json.dumps(row, indent=1))
    if "full_glb_vs_open3d" in row:
        print("full.glb is %.2fx smaller than Open3D's .glb of the same mesh (%.2f MB vs %.2f MB)" % (
            row["full_glb_vs_open3d"], files["full.glb"] / 1e6, row["open3d_glb_bytes"] / 1e6))


if __name__ == "__main__":
    main()
