"""`reliquary reconstruct` on the 60 M-point chapel as whole processes: in memory (the default, the
peer), out of core in one process (--memory), and on a local Dask cluster (--workers 2 --memory);
wall time, the peak memory of every process (the driving one and each task's worker) and the time
per task, with the load average before and after each run.

    /usr/bin/python3 tests/bench/bench_scale_out.py --scratch /work/scratch/dask60 [--modes memory,ooc,local2]

The data (simulate 60 M + assets/chapel/make_project.py) comes from bench_pipeline_60m.prepare;
the project then gets the Workflow II settings of assets/chapel/project.json (meshes, holes,
remainder mesh, finish) without its truth and web site, as the 60 M runs in docs/benchmarks.md.
The driving process's peak is report.json's process_peak_mb (its StepMeter keeps the true one:
`time -v` only sees the peak since the meter's last reset, see reliquary.measure); a worker's is
the task's peak_mb (its process's peak during the task).
"""
import argparse
import json
import os
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)

from bench_pipeline_60m import load, prepare, timed  # noqa: E402

MODES = {"memory": [], "ooc": ["--memory", "4GB"], "local2": ["--workers", "2", "--memory", "4GB"],
         "local1": ["--workers", "1", "--memory", "4GB"]}


def workflow_two_project(project_path):
    """PROJECT_w2.json beside the project: the chapel's Workflow II keys, no truth, no site."""
    out = os.path.join(os.path.dirname(project_path), "project_w2.json")
    if os.path.exists(out):
        return out
    p = json.load(open(project_path))
    w2 = json.load(open(os.path.join(ROOT, "assets", "chapel", "project.json")))
    keys = {c["name"]: c for c in w2["components"]}
    for c in p["components"]:
        for k in ("mesh", "holes"):
            if k in keys.get(c["name"], {}):
                c[k] = keys[c["name"]][k]
    p["remainder_mesh"] = w2["remainder_mesh"]
    p["finish"] = dict(w2["finish"], truth=None, web=False)
    with open(out, "w") as f:
        json.dump(p, f, indent=1)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scratch", default="/work/scratch/dask60")
    ap.add_argument("--points", type=int, default=60_000_000)
    ap.add_argument("--modes", default="memory,ooc,local2", help="comma-separated: " + ", ".join(MODES))
    args = ap.parse_args()
    args.project = ""
    d, _, project = prepare(args)
    project = workflow_two_project(project)
    rows = []
    for mode in args.modes.split(","):
        out = os.path.join(d, "out_" + mode)
        shutil.rmtree(out, ignore_errors=True)
        before = load()
        rc, wall, rss, user, sys_ = timed([sys.executable, "-m", "reliquary", "reconstruct", project, "--out", out]
                                          + MODES[mode], os.path.join(d, "reconstruct_%s.log" % mode))
        after = load()
        if rc:
            print("%s: exit %d (see %s)" % (mode, rc, os.path.join(d, "reconstruct_%s.log" % mode)), flush=True)
            continue
        rep = json.load(open(os.path.join(out, "report.json")))
        tasks = rep.get("tasks", [])
        worker_peak = max([t.get("peak_mb") or 0 for t in tasks if t.get("worker") != "process"] or [0])
        rows.append((mode, wall, rep["process_peak_mb"], worker_peak, user, sys_, before, after, rep))
        print("%s: %.1f s wall, driving process peak %.0f MB, largest worker peak %.0f MB, %.1f s user + %.1f s sys; "
              "load %s before, %s after; model %d triangles, %d non-manifold edges" % (
                  mode, wall, rep["process_peak_mb"], worker_peak, user, sys_, before, after,
                  rep["model"]["triangles"], rep["model"]["nonmanifold_edges"]), flush=True)
        print("| step | time s | peak MB | worker |")
        print("| --- | --- | --- | --- |")
        for s in rep["steps"]:
            print("| %s | %s | %s | %s |" % (s["step"], s["time_s"], s.get("peak_mb", "-"), s.get("worker", "-")))
        if tasks:
            print("| task | worker | time s | peak MB | points |")
            print("| --- | --- | --- | --- | --- |")
            for t in tasks:
                print("| %s | %s | %s | %s | %s |" % (t["task"], t["worker"], t["time_s"], t["peak_mb"], t.get("points", "")))
        print(flush=True)
    base = next((r for r in rows if r[0] == "memory"), None)
    for r in rows:
        same = ""
        if base is not None and r is not base:
            a = open(os.path.join(d, "out_memory", "%s_model.ply" % base[8]["name"]), "rb").read()
            b = open(os.path.join(d, "out_" + r[0], "%s_model.ply" % r[8]["name"]), "rb").read()
            same = ", model %s the in-memory one" % ("byte-identical to" if a == b else "DIFFERENT from")
        print("%-7s %7.1f s (%s x the in-memory run), peak %6.0f MB driving / %6.0f MB worker%s" % (
            r[0], r[1], "%.2f" % (r[1] / base[1]) if base else "-", r[2], r[3], same))
    return 0


if __name__ == "__main__":
    sys.exit(main())
