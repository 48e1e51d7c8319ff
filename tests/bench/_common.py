"""Shared by the benchmarks: synthetic scan-like clouds and isolated timed runs.

Each measured case runs in its own /usr/bin/python3 subprocess, so its peak memory (ru_maxrss)
is its own and an out-of-memory or time-out in the peer does not end the benchmark.
"""
import json
import os
import resource
import subprocess
import sys
import time

import numpy as np

SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(SOURCE_DIR, "addon"))


def room_cloud(n, seed=0, truth=False):
    """(n, 3) float32: the six faces of a 10 x 6 x 4 m room plus 40 spheres (skulls on shelves),
    1 mm noise, shuffled (scan order would flatter any method). With truth=True also returns
    outward unit normals (n, 3) and a component label (0 = room, 1..40 = sphere)."""
    rng = np.random.default_rng(seed)
    n_room = n * 2 // 3
    size = np.array([10.0, 6.0, 4.0])
    areas = np.array([size[1] * size[2], size[1] * size[2], size[0] * size[2], size[0] * size[2],
                      size[0] * size[1], size[0] * size[1]])
    face = rng.choice(6, n_room, p=areas / areas.sum())
    p = rng.random((n_room, 3)) * size
    axis = face // 2
    p[np.arange(n_room), axis] = np.where(face % 2 == 0, 0.0, size[axis])
    wall_normal = np.zeros((n_room, 3))
    wall_normal[np.arange(n_room), axis] = np.where(face % 2 == 0, -1.0, 1.0)
    centres = rng.random((40, 3)) * (size - 1.0) + 0.5
    radii = rng.uniform(0.08, 0.12, 40)
    which = rng.integers(0, 40, n - n_room)
    d = rng.normal(size=(n - n_room, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    s = centres[which] + d * radii[which, None]
    pts = np.concatenate([p, s]) + rng.normal(scale=0.001, size=(n, 3))
    order = rng.permutation(n)
    pts = pts[order].astype(np.float32)
    if not truth:
        return pts
    normals = np.concatenate([wall_normal, d])[order].astype(np.float32)
    label = np.concatenate([np.zeros(n_room, np.int32), which.astype(np.int32) + 1])[order]
    return pts, normals, label


def error_colours(d, limits, below):
    """(N, 3) uint8 colours of distances d for the benchmarks' error meshes: `below` under
    limits[0], then yellow, orange, and red from limits[2] on (limits ascending, metres)."""
    c = np.empty((len(d), 3), np.uint8)
    c[:] = below
    for limit, colour in zip(limits, [(235, 200, 40), (240, 120, 20), (210, 20, 20)]):
        c[d >= limit] = colour
    return c


def cached_cloud(n, seed=0):
    """Path of an .npz with P (n, 3) float32, normals (outward truth) and label; made once."""
    path = "/tmp/reliquary_bench_room_%d_%d.npz" % (n, seed)
    if not os.path.exists(path):
        P, normals, label = room_cloud(n, seed, truth=True)
        np.savez(path, P=P, normals=normals, label=label)
    return path


def run_case(code, timeout=None, memory_limit_gb=None):
    """Runs `code` (Python source that sets `result`, a dict) in a subprocess.
    Returns the dict plus seconds (wall, whole case), max_rss_gb, or status 'timeout'/'failed'."""
    prog = ("import json, resource, sys, time\nsys.path.insert(0, %r)\n" % os.path.join(SOURCE_DIR, "addon")
            + code + "\nresult['max_rss_gb'] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 2**20\n"
            "print('RESULT ' + json.dumps(result))\n")

    def limit():
        if memory_limit_gb:
            b = int(memory_limit_gb * 2**30)
            resource.setrlimit(resource.RLIMIT_AS, (b, b))

    try:
        r = subprocess.run([sys.executable, "-c", prog], capture_output=True, text=True, timeout=timeout,
                           preexec_fn=limit)
    except subprocess.TimeoutExpired:
        return {"status": "timeout after %ds" % timeout}
    for line in r.stdout.splitlines():
        if line.startswith("RESULT "):
            d = json.loads(line[7:])
            d["status"] = "ok"
            return d
    tail = (r.stderr.strip().splitlines() or ["exit %d" % r.returncode])[-1]
    return {"status": "failed (exit %d): %s" % (r.returncode, tail[:120])}


def fmt(d, key="seconds"):
    return "%.2f s" % d[key] if d.get("status") == "ok" else d["status"]


def best_of(fn, repeat=3):
    """Best wall time of `repeat` in-process runs (seconds) and the last result."""
    best, result = float("inf"), None
    for _ in range(repeat):
        t = time.perf_counter()
        result = fn()
        best = min(best, time.perf_counter() - t)
    return best, result


def peak_rss_mb():
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def simulated_part(rq, out, part, points=3000000):
    """One part of the simulated chapel (seed 1), simulated into OUT/sim once: dict(scan, truth,
    TV (truth vertices in the scan's frame), sel (the part's points), P (their positions), stations
    (station positions in the scan's frame), sim_seconds (0 when the simulation was cached))."""
    from reliquary import cloud as cloud_io

    sim = os.path.join(out, "sim")
    t = time.perf_counter()
    if not os.path.exists(os.path.join(sim, "truth.ply")):
        rq.simulate_chapel(sim, points=points, scan_pts=False, station_files=False)
    secs = time.perf_counter() - t
    scan = cloud_io.read(os.path.join(sim, "scan.ply"))
    truth = rq.generate_chapel(seed=1)  # the scene simulate_chapel scanned (same default seed)
    TV = (truth["vertices"].astype(np.float64) - scan.offset).astype(np.float32)
    sel = scan.labels["part"] == part
    stations = np.array([s["position"] for s in scan.stations], np.float32) - scan.offset.astype(np.float32)
    return dict(scan=scan, truth=truth, TV=TV, sel=sel, P=scan.positions[sel], stations=stations, sim_seconds=secs)


def torus(n, seed=0, R=1.0, r=0.35, noise=0.0):
    """n points spread uniformly by area over a torus (major radius R, minor r) with outward unit
    normals; with noise > 0 each point moves along its normal by N(0, noise) (range noise).
    Returns (positions (n, 3) float32, normals (n, 3) float32)."""
    rng = np.random.default_rng(seed)
    out_p, out_n, have = [], [], 0
    while have < n:
        m = 2 * (n - have) + 1000
        a = rng.uniform(0, 2 * np.pi, m)
        b = rng.uniform(0, 2 * np.pi, m)
        keep = rng.uniform(0, 1, m) < (R + r * np.cos(b)) / (R + r)
        a, b = a[keep], b[keep]
        nn = np.stack([np.cos(a) * np.cos(b), np.sin(a) * np.cos(b), np.sin(b)], axis=1)
        e = rng.normal(0, noise, len(a))[:, None] if noise > 0 else 0.0
        p = np.stack([np.cos(a) * R, np.sin(a) * R, np.zeros_like(a)], axis=1) + (r + e) * nn
        out_p.append(p)
        out_n.append(nn)
        have += len(a)
    return (np.concatenate(out_p)[:n].astype(np.float32), np.concatenate(out_n)[:n].astype(np.float32))

