"""The default settings (derived from the data) against the hand-set ones, on chapels not tuned on.

The defaults (mesh size 0 = 0.5 x the measured spacing, radii 1.5,3,6 r, close 30 edges, fill
'auto', remainder meshed) were tuned on the committed sample (assets/chapel, seed 1, 300 k
points). Here each case simulates another chapel (`reliquary simulate`, its own seed and
density), writes its project with assets/chapel/make_project.py (landmarks snapped to that
scan; the hand-set mesh and hole settings of the sample: 1.2 cm Poisson disk, radii 1.5,3,6 r,
close 30, fills on the five shelf runs), and runs `reliquary reconstruct` twice as whole
processes: "hand" (the project as written) and "defaults" (every per-component mesh and hole
setting and remainder_mesh/remainder_holes removed). Prints the evaluator's figures at 1 cm of
both and the ratio defaults / hand, with the wall time of each run.

    /usr/bin/python3 tests/bench/bench_default_settings.py                 # seeds 2 (300 k) and 3 (600 k)
    /usr/bin/python3 tests/bench/bench_default_settings.py --cases 4:150000 --scratch /tmp/b
"""
import argparse
import json
import os
import subprocess
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
PY = "/usr/bin/python3"
ENV = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "addon"))


def run(*cmd):
    t0 = time.perf_counter()
    r = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, env=ENV)
    if r.returncode != 0:
        raise SystemExit("bench: %s failed:\n%s" % (" ".join(map(str, cmd[:4])), (r.stdout + r.stderr)[-3000:]))
    return time.perf_counter() - t0


def strip(project):
    p = json.loads(json.dumps(project))
    for c in p["components"]:
        c.pop("mesh", None)
        c.pop("holes", None)
    p.pop("remainder_mesh", None)
    p.pop("remainder_holes", None)
    return p


def case(seed, points, scratch):
    out = os.path.join(scratch, "seed%d_%d" % (seed, points))
    if not os.path.isfile(os.path.join(out, "truth.ply")):
        run(PY, "-m", "reliquary", "simulate", out, "--points", points, "--seed", seed, "--decimals", 3,
            "--no-pts", "--no-station-files")
    hand_path = os.path.join(out, "hand.json")
    run(PY, os.path.join(ROOT, "assets", "chapel", "make_project.py"), os.path.join(out, "scan.ply"), hand_path)
    hand = json.load(open(hand_path))
    hand["finish"].update(truth=os.path.join(out, "truth.ply"), web=False)
    json.dump(hand, open(hand_path, "w"), indent=1)
    json.dump(strip(hand), open(os.path.join(out, "defaults.json"), "w"), indent=1)
    rows = {}
    for kind in ("hand", "defaults"):
        seconds = run(PY, "-m", "reliquary", "reconstruct", os.path.join(out, kind + ".json"), "--out",
                      os.path.join(out, "out_" + kind))
        report = json.load(open(os.path.join(out, "out_" + kind, "report.json")))
        rows[kind] = dict(report["evaluation"]["figures"], seconds=seconds, triangles=report["model"]["triangles"],
                          derived={n: m.get("derived", {}).get("size") for n, m in report["meshes"].items()},
                          filled=sorted(n for n, h in report["holes"].items()
                                        if any("-fill-" in k for k in h["inserts"])))
    return rows


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--cases", default="2:300000,3:600000", help="SEED:POINTS, comma separated")
    p.add_argument("--scratch", default=None, help="where the simulated chapels go (default: a temp folder)")
    args = p.parse_args()
    scratch = args.scratch or tempfile.mkdtemp(prefix="bench-defaults-")
    os.makedirs(scratch, exist_ok=True)
    print("load: %s" % open("/proc/loadavg").read().split()[:3])
    for item in args.cases.split(","):
        seed, points = (int(x) for x in item.split(":"))
        rows = case(seed, points, scratch)
        h, d = rows["hand"]["model"], rows["defaults"]["model"]
        print("seed %d, %d points:" % (seed, points))
        for kind in ("hand", "defaults"):
            m = rows[kind]["model"]
            print("  %-9s F %.3f  precision %.3f  recall %.3f  %7d triangles  %5.1f s" % (
                kind, m["fscore"], m["precision"], m["recall"], rows[kind]["triangles"], rows[kind]["seconds"]))
        print("  defaults / hand: F x%.3f" % (d["fscore"] / h["fscore"]))
        sizes = rows["defaults"]["derived"]
        print("  derived sizes (m): " + ", ".join("%s %.4f" % (n, s) for n, s in sizes.items() if s))
        print("  auto plane fills on: " + ", ".join(rows["defaults"]["filled"]))
    print("load: %s" % open("/proc/loadavg").read().split()[:3])


if __name__ == "__main__":
    main()
