"""E57 read speed and memory: a cloud written by our E57 writer, read back as whole processes,
against the same cloud as .pts through our own .pts reader (the issue's target: >= 3x).

Cases, each a fresh /usr/bin/python3 process (start, import, read; page cache warm for all):
  info e57      `python3 -m reliquary info X.e57` (header + XML only)
  info pts      `python3 -m reliquary info X.pts` (a .pts has no header: the whole file is parsed)
  read e57      cloud.read(X.e57): every point decoded (CRCs checked)
  read pts      cloud.read(X.pts)
Peak memory is the process's ru_maxrss; "arrays" is the size of what the read returns; "over"
subtracts a process that only imports the module.

    /usr/bin/python3 tests/bench/bench_e57.py [--points 10000000] [--repeat 3]
    /usr/bin/python3 tests/bench/bench_e57.py --chapel DIR   # DIR from `simulate DIR --points 60000000 --e57`
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

from _common import SOURCE_DIR, room_cloud

from reliquary import cloud as cloud_io

ADDON = os.path.join(SOURCE_DIR, "addon")


def run_process(args, repeat):
    """Best wall time (s), the largest peak RSS (MiB) and the best CPU time (user + system, all
    threads: what other jobs on a shared machine disturb least) of `repeat` runs of a process."""
    best, rss, cpu = float("inf"), 0.0, float("inf")
    env = dict(os.environ, PYTHONPATH=ADDON)
    for _ in range(repeat):
        t = time.perf_counter()
        p = subprocess.Popen(args, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        _, status, usage = os.wait4(p.pid, 0)
        wall = time.perf_counter() - t
        p.returncode = os.waitstatus_to_exitcode(status)
        if p.returncode != 0:
            raise RuntimeError("%s failed: %s" % (" ".join(args), p.stderr.read().decode()[-300:]))
        best, rss = min(best, wall), max(rss, usage.ru_maxrss / 1024.0)
        cpu = min(cpu, usage.ru_utime + usage.ru_stime)
    return best, rss, cpu


def read_code(path):
    return ("from reliquary import cloud; c = cloud.read(%r); "
            "assert len(c) > 0" % str(path))


def make_cloud(n, seed=1):
    """n points of a 10 x 6 x 4 m room with survey coordinates, Leica intensities and colours,
    in two scans."""
    rng = np.random.default_rng(seed)
    pts = room_cloud(n, seed)
    station = (pts[:, 0] > 5).astype(np.int32)
    order = np.argsort(station, kind="stable")
    offset = np.array([512300.0, 5401200.0, 100.0])
    return cloud_io.PointCloud(
        positions=np.ascontiguousarray(pts[order]), offset=offset,
        intensity=rng.integers(-2048, 2048, n).astype(np.float32),
        colors=rng.integers(0, 256, (n, 3), dtype=np.uint8), station=station[order],
        stations=[{"position": offset + [2.5, 3, 1.5], "name": "west"},
                  {"position": offset + [7.5, 3, 1.5], "name": "east"}])


def make_files(e57_path, pts_path, n):
    """Writes the cloud as .e57 (our writer) and .pts; returns (e57 s, pts s, array bytes)."""
    c = make_cloud(n)
    t = time.perf_counter()
    cloud_io.write(e57_path, c)
    t_e57 = time.perf_counter() - t
    t = time.perf_counter()
    cloud_io.write(pts_path, c)
    t_pts = time.perf_counter() - t
    return t_e57, t_pts, sum(a.nbytes for a in (c.positions, c.colors, c.intensity, c.station))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=10_000_000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--dir", default=None, help="where the files go (default: a temporary folder)")
    ap.add_argument("--chapel", default=None, help="a `simulate --e57` folder: time its scan.e57")
    ap.add_argument("--make", nargs=3, default=None, metavar=("E57", "PTS", "N"), help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.make:  # (the child that writes the files)
        print("MADE " + json.dumps(make_files(args.make[0], args.make[1], int(args.make[2]))))
        return
    py = sys.executable
    base_t, base_rss, base_cpu = run_process([py, "-c", "import reliquary.native as n; n.load()"], args.repeat)
    print("baseline (python3 + import the module): %.2f s, %.0f MiB, CPU %.2f s" % (base_t, base_rss, base_cpu))
    if args.chapel:
        path = os.path.join(args.chapel, "scan.e57")
        c = cloud_io.read(path)
        arrays = sum(a.nbytes for a in (c.positions, c.colors, c.intensity, c.normals, c.station) if a is not None)
        n, scans = len(c), len(c.stations)
        del c
        t, rss, cpu = run_process([py, "-c", read_code(path)], args.repeat)
        ti, _, cpu_i = run_process([py, "-m", "reliquary", "info", path], args.repeat)
        size = os.path.getsize(path)
        print("chapel %s: %d points, %d scans, %.2f GB" % (path, n, scans, size / 1e9))
        print("  read e57   %.2f s (%.2f GB/s of file), peak %.0f MiB = %.2f x the %.0f MiB of arrays "
              "(%.2f x over the baseline)" % (t, size / 1e9 / t, rss, rss / (arrays / 2**20), arrays / 2**20,
                                              (rss - base_rss) / (arrays / 2**20)))
        print("  read CPU   %.2f s (user + system, all threads)" % cpu)
        print("  info e57   %.2f s (CPU %.2f s)" % (ti, cpu_i))
        return
    folder = args.dir or tempfile.mkdtemp(prefix="reliquary_bench_e57_")
    e57_path, pts_path = os.path.join(folder, "room.e57"), os.path.join(folder, "room.pts")
    # Made in a child process: a large parent would inflate its children's ru_maxrss (Linux
    # carries the high-water mark across fork + exec).
    made = subprocess.run([py, __file__, "--make", e57_path, pts_path, str(args.points)],
                          capture_output=True, text=True)
    lines = [l for l in made.stdout.splitlines() if l.startswith("MADE ")]
    if not lines:
        raise RuntimeError("making the files failed: " + made.stderr[-500:])
    t_write_e57, t_write_pts, arrays = json.loads(lines[0][5:])
    s_e57, s_pts = os.path.getsize(e57_path), os.path.getsize(pts_path)
    print("%d points; e57 %.0f MB (written in %.2f s), pts %.0f MB (written in %.2f s); arrays %.0f MiB"
          % (args.points, s_e57 / 1e6, t_write_e57, s_pts / 1e6, t_write_pts, arrays / 2**20))
    info_e57 = run_process([py, "-m", "reliquary", "info", e57_path], args.repeat)
    info_pts = run_process([py, "-m", "reliquary", "info", pts_path], args.repeat)
    read_e57 = run_process([py, "-c", read_code(e57_path)], args.repeat)
    read_pts = run_process([py, "-c", read_code(pts_path)], args.repeat)
    for label, (t, rss, cpu), size in (("info e57", info_e57, s_e57), ("info pts", info_pts, s_pts),
                                       ("read e57", read_e57, s_e57), ("read pts", read_pts, s_pts)):
        print("  %-9s %6.2f s (CPU %5.2f s)  %5.2f GB/s of file after start-up  peak %5.0f MiB "
              "(%.2f x arrays over the baseline)"
              % (label, t, cpu, size / 1e9 / max(t - base_t, 1e-9), rss, (rss - base_rss) / (arrays / 2**20)))
    print("ratio info: pts / e57 = %.1f x wall, %.1f x CPU" % (info_pts[0] / info_e57[0], info_pts[2] / info_e57[2]))
    print("ratio read: pts / e57 = %.1f x wall, %.1f x CPU (whole processes)"
          % (read_pts[0] / read_e57[0], read_pts[2] / read_e57[2]))
    if not args.dir:
        os.remove(e57_path)
        os.remove(pts_path)


if __name__ == "__main__":
    main()
