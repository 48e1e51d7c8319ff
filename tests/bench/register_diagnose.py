"""Per-link and per-station truth check of `register_scans` on a simulated unregistered chapel.

    /usr/bin/python3 tests/bench/register_diagnose.py SOURCE_DIR SIM_DIR ['{"option": value}']

SIM_DIR from `reliquary simulate SIM_DIR --unregistered 180,2`. Prints every tried link (status,
RMS displacement of its transform against the truth, over every 50th point of scan b) and every
station's RMS displacement against its true pose (every 20th point). Not a timing benchmark.
"""
import sys, json, os, time
import numpy as np
sys.path.insert(0, sys.argv[1] + "/addon")
from reliquary import registration as R, native
sim = sys.argv[2]
opts = json.loads(sys.argv[3]) if len(sys.argv) > 3 else {}
scene = json.load(open(os.path.join(sim, "scene.json")))
un = scene["unregistered"]
files = [os.path.join(sim, f) for f in un["files"]]
G = [np.array(p) for p in un["poses"]]
scans = R.load_scans(files)
def tr(v):
    M = np.eye(4); M[:3, 3] = v; return M
vp = np.array([s.viewpoint for s in scans], np.float32)
t = time.perf_counter()
r = native.load().register_scans([s.local for s in scans], viewpoints=vp, initial=None, options=opts, progress=None)
print("seconds %.1f" % (time.perf_counter() - t))
def err(M, W, P):
    a = P @ M[:3, :3].T + M[:3, 3]; b = P @ W[:3, :3].T + W[:3, 3]
    return float(np.sqrt(np.mean(np.sum((a - b) ** 2, 1))))
ref = 0
for l in r["links"]:
    a, b = l["a"], l["b"]
    W = tr(-scans[a].origin) @ np.linalg.inv(G[a]) @ G[b] @ tr(scans[b].origin)
    e = err(np.asarray(l["transform"]), W, scans[b].local[::50].astype(float))
    if l["status"] in ("no match",) : continue
    print("link %2d-%2d %-20s e=%8.4f m  ov=%.2f inl=%5d rms=%.4f w=%.2f %s" % (a, b, l["status"], e, l["overlap"], l["inliers"], l["rms"], l["weight"], "TWIN/WRONG" if e > 0.01 else ""))
ok = 0
for i, s in enumerate(r["scans"]):
    W = tr(-scans[ref].origin) @ np.linalg.inv(G[ref]) @ G[i] @ tr(scans[i].origin)
    e = err(np.asarray(s["matrix"]), W, scans[i].local[::20].astype(float))
    ok += e < 0.002 and s["registered"]
    print("scan %2d reg=%d e=%.4f m pos=%s" % (i, s["registered"], e, np.round(np.array(scene["stations"][i]["position"]), 2)))
print("within 2 mm: %d / %d" % (ok, len(scans)))
