"""The Workflow II pipeline at the paper's size: a 60 M-point simulated chapel, wall time and peak
memory per step (the issue's aim: under 10 minutes and 8 GB on a 2-core machine).

    /usr/bin/python3 tests/bench/bench_pipeline_60m.py --scratch /work/scratch/reliquary_60m --blender
    /usr/bin/python3 tests/bench/bench_pipeline_60m.py --scratch ... --pieces [--components ground,roof]

Simulates the chapel once (`simulate --points 60000000 --seed 1 --no-pts --no-station-files`)
and writes its project (`assets/chapel/make_project.py`), each under /usr/bin/time -v. Then:
  --blender  the headless pipeline, `blender -b --factory-startup -P scripts/reconstruct.py --
             PROJECT --out DIR` under /usr/bin/time -v; the per-step figures from DIR/report.json.
  --pieces   the bpy-free pieces in this process, each step measured by reliquary.measure:
             read, segment, split into component clouds, then per component the steps of
             mesh_component (normals on the component -> Poisson-disk sample -> ball pivoting,
             timed one by one through the native calls; `reconstruction.mesh_component` itself
             with --mesh-component), and the same normals computed after the sampling
             (--normals-after-sampling: what meshing costs when normals are estimated on the
             sample only).
Every figure is printed with the load average (the machine is shared).
"""
import argparse
import json
import os
import re
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "addon"))

MESH = {"size": 0.01, "normals_k": 16, "radii": [2.0, 4.0], "min_component": 100}


def load():
    return " ".join(open("/proc/loadavg").read().split()[:3])


def timed(cmd, log):
    """Runs cmd under /usr/bin/time -v; returns (exit code, wall s, max RSS MB, user s, sys s)."""
    t = time.perf_counter()
    with open(log, "w") as f:
        rc = subprocess.run(["/usr/bin/time", "-v"] + cmd, stdout=f, stderr=subprocess.STDOUT,
                            env=dict(os.environ, PYTHONPATH=os.path.join(ROOT, "addon"))).returncode
    wall = time.perf_counter() - t
    text = open(log).read()

    def num(key):
        m = re.search(re.escape(key) + r":\s*([\d.]+)", text)
        return float(m.group(1)) if m else float("nan")
    return rc, wall, num("Maximum resident set size (kbytes)") / 1024.0, num("User time (seconds)"), \
        num("System time (seconds)")


def prepare(args):
    d = os.path.abspath(args.scratch)
    os.makedirs(d, exist_ok=True)
    st = os.statvfs(d)
    print("scratch %s: %.1f GB free; load %s" % (d, st.f_bavail * st.f_frsize / 1e9, load()), flush=True)
    data = os.path.join(d, "chapel_%dm" % round(args.points / 1e6))
    scan, project = os.path.join(data, "scan.ply"), os.path.join(data, "project.json")
    if args.project and os.path.exists(os.path.join(data, args.project)):
        return d, scan, os.path.join(data, args.project)  # e.g. with Workflow II settings added
    if not os.path.exists(scan):
        rc, wall, rss, user, sys_ = timed([sys.executable, "-m", "reliquary", "simulate", data, "--points",
                                           str(args.points), "--seed", "1", "--no-pts", "--no-station-files"],
                                          os.path.join(d, "simulate.log"))
        print("simulate: %.1f s wall, %.0f MB peak, %.1f s user + %.1f s sys; load %s" % (
            wall, rss, user, sys_, load()), flush=True)
        if rc:
            raise SystemExit("simulate failed: see %s" % os.path.join(d, "simulate.log"))
    if not os.path.exists(project):
        rc, wall, rss, user, sys_ = timed([sys.executable, os.path.join(ROOT, "assets", "chapel", "make_project.py"),
                                           scan, project], os.path.join(d, "make_project.log"))
        print("make_project: %.1f s wall, %.0f MB peak; load %s" % (wall, rss, load()), flush=True)
        if rc:
            raise SystemExit("make_project failed: see %s" % os.path.join(d, "make_project.log"))
    return d, scan, project


def blender_run(args, d, project):
    out = os.path.join(d, "out_blender")
    log = os.path.join(d, "blender.log")
    before = load()
    rc, wall, rss, user, sys_ = timed(["blender", "-b", "--factory-startup", "-P",
                                       os.path.join(ROOT, "scripts", "reconstruct.py"), "--", project,
                                       "--out", out], log)
    # time -v's maximum RSS is only the peak since the last StepMeter reset when reconstruct.py
    # measures its steps; report.json's process peak (if written) is the real one
    print("blender reconstruct.py: exit %d, %.1f s wall, %.0f MB max RSS by time -v (see note), %.1f s user + "
          "%.1f s sys; load %s before, %s after" % (rc, wall, rss, user, sys_, before, load()), flush=True)
    rep_path = os.path.join(out, "report.json")
    if rc or not os.path.exists(rep_path):
        print("\n".join(open(log).read().splitlines()[-15:]))
        return rc or 1
    rep = json.load(open(rep_path))
    for key in ("process_peak_rss_mb", "peak_rss_mb", "total_time_s"):
        if key in rep:
            print("report.json %s: %s" % (key, rep[key]))
    print("| step | time s | cpu s | peak RSS MB | points in | points out |")
    print("| --- | --- | --- | --- | --- | --- |")
    for s in rep.get("steps", []):
        print("| %s | %s | %s | %s | %s | %s |" % (s.get("step"), s.get("time_s"), s.get("cpu_s", "-"),
                                                s.get("peak_rss_mb", s.get("peak_mb", "-")), s.get("points_in", "-"),
                                                s.get("points_out", "-")))
    return 0


def pieces(args, d, scan, project_path):
    from reliquary import cloud as cloud_io
    from reliquary import native, pipeline
    from reliquary import project as project_io
    from reliquary.cloud import station_arrays
    from reliquary.measure import StepMeter

    nat = native.load()
    meter = StepMeter()
    print("load %s" % load(), flush=True)
    with meter.step("read") as s:
        project = project_io.load(project_path)
        offset = np.asarray(project["offset"]) if any(project["offset"]) else None
        c = cloud_io.read(scan, offset=offset)
        s["points"] = len(c)
    with meter.step("segment") as s:
        labels, names = project_io.segment_project(project, [c])
        s["components"] = len(names) - 1
    with meter.step("split") as s:
        matrix = np.asarray(project["scans"][0].get("matrix", np.eye(4)), dtype=np.float64)
        comps = pipeline.component_clouds([(c, matrix)], labels, len(names) - 1)
        s["points"] = {n: len(cc) for n, cc in zip(names, comps)}
    del c, labels
    print(meter.table(), flush=True)
    wanted = [n for n in args.components.split(",") if n] if args.components else names
    rc = None
    if args.mesh_component:
        from reliquary import reconstruction as rc
    for name, cc in zip(names, comps):
        if name not in wanted or len(cc) == 0:
            continue
        print("%s: %d points; load %s" % (name, len(cc), load()), flush=True)
        if rc is not None:
            with meter.step("mesh_component " + name, points_in=len(cc)) as s:
                m = rc.mesh_component(cc, None)
                s["faces"] = len(m.faces)
                s["report"] = m.report
        else:
            st = station_arrays(cc)
            stations = dict(station=None if st is None else st[0], station_positions=None if st is None else st[1])
            with meter.step("normals " + name, points_in=len(cc)):
                normals = nat.estimate_normals(cc.positions, k=MESH["normals_k"], **stations)
            with meter.step("sampling " + name, points_in=len(cc)) as s:
                idx = nat.poisson_disk_sample(cc.positions, radius=MESH["size"])
                s["points_out"] = len(idx)
            P = np.ascontiguousarray(cc.positions[idx])
            N = np.ascontiguousarray(normals[idx])
            del normals
            if args.normals_after_sampling:
                sub_st = None if st is None else (np.ascontiguousarray(st[0][idx]), st[1])
                with meter.step("normals on sample " + name, points_in=len(P)):
                    nat.estimate_normals(P, k=MESH["normals_k"], station=None if sub_st is None else sub_st[0],
                                         station_positions=None if sub_st is None else sub_st[1])
            with meter.step("ball pivoting " + name, points_in=len(P)) as s:
                r = nat.ball_pivoting(P, N, radii=MESH["radii"], min_component=MESH["min_component"])
                s["faces"] = len(r["faces"])
            del r, P, N
        print(meter.table().splitlines()[-1], flush=True)
    print()
    print(meter.table())
    rep = meter.report()
    rep["load_after"] = load()
    with open(os.path.join(d, "pieces.json"), "w") as f:
        json.dump(rep, f, indent=1, default=str)
    # not ru_maxrss / time -v: the meter's peak resets reset those too (see reliquary.measure)
    print("total %.1f s, peak %.0f MB (process since start %.0f MB); load %s" % (
        rep["total_time_s"], rep["peak_rss_mb"], rep["process_peak_rss_mb"], load()))
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scratch", default="/work/scratch/reliquary_60m")
    ap.add_argument("--points", type=int, default=60_000_000)
    ap.add_argument("--blender", action="store_true", help="run scripts/reconstruct.py in blender -b")
    ap.add_argument("--project", default="", help="another project file in the data folder (e.g. one with "
                    "the Workflow II keys of assets/chapel/project.json copied in)")
    ap.add_argument("--pieces", action="store_true", help="measure the bpy-free steps in this process")
    ap.add_argument("--components", default="", help="with --pieces: only these (comma-separated)")
    ap.add_argument("--mesh-component", action="store_true", help="with --pieces: reconstruction.mesh_component")
    ap.add_argument("--normals-after-sampling", action="store_true",
                    help="with --pieces: also time normals estimated on the Poisson-disk sample")
    args = ap.parse_args()
    d, scan, project = prepare(args)
    code = 0
    if args.pieces:
        code = pieces(args, d, scan, project) or code
    if args.blender:
        code = blender_run(args, d, project) or code
    return code


if __name__ == "__main__":
    sys.exit(main())
