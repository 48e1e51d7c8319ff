"""The simulated crypt (issue 19: a site of at least 300 M points, 60+ stations) end to end out of
core: `simulate --crypt BAYS` (streamed to disk), assets/crypt/make_project.py, then
`reliquary reconstruct PROJECT --memory 4GB` as one whole process under /usr/bin/time -v (take the
timing lock first: `flock /tmp/rq-timing.lock ...`). Prints wall time, the peak memory of every
process (the driving one: report.json's process_peak_mb and time -v; each task's: peak_mb), the
time per step and per task, with the load average before and after.

    /usr/bin/python3 tests/bench/bench_crypt.py --scratch /work/scratch/crypt --bays 8 --points 310000000
"""
import argparse
import json
import os
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)

from bench_pipeline_60m import load, timed  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scratch", default="/work/scratch/crypt")
    ap.add_argument("--bays", type=int, default=8)
    ap.add_argument("--points", type=int, default=310_000_000)
    ap.add_argument("--memory", default="4GB")
    ap.add_argument("--extra", default="", help="more reconstruct options, e.g. '--workers 2'")
    args = ap.parse_args()
    data = os.path.join(os.path.abspath(args.scratch), "crypt%d" % round(args.points / 1e6))
    scan, project = os.path.join(data, "scan.ply"), os.path.join(data, "project.json")
    if not os.path.exists(scan):
        rc, wall, rss, user, sys_ = timed([sys.executable, "-m", "reliquary", "simulate", data, "--crypt", str(args.bays),
                                           "--points", str(args.points), "--seed", "1"], data + "-simulate.log")
        print("simulate: %.1f s wall, %.0f MB peak; load %s" % (wall, rss, load()), flush=True)
        if rc:
            raise SystemExit("simulate failed: see %s-simulate.log" % data)
    if not os.path.exists(project):
        rc, wall, rss, _, _ = timed([sys.executable, os.path.join(ROOT, "assets", "crypt", "make_project.py"), scan,
                                     project], data + "-make_project.log")
        print("make_project: %.1f s wall, %.0f MB peak; load %s" % (wall, rss, load()), flush=True)
        if rc:
            raise SystemExit("make_project failed: see %s-make_project.log" % data)
    out = data + "-out"
    shutil.rmtree(out, ignore_errors=True)
    before = load()
    rc, wall, rss, user, sys_ = timed([sys.executable, "-m", "reliquary", "reconstruct", project, "--out", out,
                                       "--memory", args.memory] + args.extra.split(), data + "-reconstruct.log")
    after = load()
    if rc:
        raise SystemExit("reconstruct: exit %d (see %s-reconstruct.log)" % (rc, data))
    rep = json.load(open(os.path.join(out, "report.json")))
    tasks = rep.get("tasks", [])
    print("reconstruct %d points: %.1f s wall, %.1f s user + %.1f s sys (driving process); peak: driving process "
          "%.0f MB (report) / %.0f MB (time -v since the meter's last reset), largest task %.0f MB; load %s before, "
          "%s after; model %d triangles, %d non-manifold edges, %d holes left" % (
              rep["points"], wall, user, sys_, rep["process_peak_mb"], rss,
              max([t.get("peak_mb") or 0 for t in tasks] or [0]), before, after, rep["model"]["triangles"],
              rep["model"]["nonmanifold_edges"], rep["model"]["holes_left"]), flush=True)
    print("| step | time s | peak MB |\n| --- | --- | --- |")
    for s in rep["steps"]:
        print("| %s | %s | %s |" % (s["step"], s["time_s"], s.get("peak_mb", "-")))
    print("| task | worker | time s | peak MB | points |\n| --- | --- | --- | --- | --- |")
    for t in tasks:
        print("| %s | %s | %s | %s | %s |" % (t["task"], t["worker"], t["time_s"], t["peak_mb"], t.get("points", "")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
