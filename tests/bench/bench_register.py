"""Target-less registration of the simulated 17-station chapel: Reliquary against Open3D.

    /usr/bin/python3 tests/bench/bench_register.py [--points 6000000] [--deg 180] [--metres 2] [--seed 1]
                                                    [--out /tmp/reliquary_bench_register] [--skip-open3d]
                                                    [--skip-first] [--skip-multiway] [--open3d-limit 600]

The chapel is simulated once with `simulate OUT --unregistered DEG,M`: every station in its own
scanner frame, turned by up to DEG about a random axis and moved up to M, true poses in
scene.json. Cases, each a whole process (read, work, write), in the same run:
  reliquary   `python3 -m reliquary register OUT/unregistered/*.ply -o reg.ply --poses poses.json`
  o3d-first   Open3D's textbook pipeline (the "global registration" tutorial) on the same stations
              downsampled to 2 cm (our fine voxel; written once before the timings, so Open3D reads
              about 1/4 of the points): voxel 5 cm (the tutorial's), normals
              r 10 cm, FPFH r 25 cm, RANSAC on feature matching (mutual filter, 1.5 voxel,
              edge-length + distance checkers, 100000 iterations, 0.999), then point-to-plane ICP
              at 2 cm (r 4 cm), every station against the first
  o3d-multi   Open3D's multiway registration (tutorial): the same pairwise FPFH + RANSAC + ICP for
              every pair, a pose graph (odometry = the spanning tree of best pairs, others
              uncertain loop closures), global_optimization (Levenberg-Marquardt, 1.5 voxel,
              edge_prune_threshold 0.25, reference node 0)
Each Open3D case runs under a time limit (--open3d-limit seconds); one that does not finish is
reported as "did not finish in N s", with no figures. Time the whole script under the shared lock:
    flock /tmp/rq-timing.lock /usr/bin/python3 tests/bench/bench_register.py ...
Per case: stations within 2 mm (and 1 cm) RMS displacement of their true pose (over the station's
own points), the worst RMS, wall time. "Within" counts only registered stations.
"""
import argparse
import glob
import json
import os
import resource
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.abspath(os.path.join(HERE, "..", ".."))
ADDON = os.path.join(SOURCE_DIR, "addon")
sys.path.insert(0, ADDON)

OPEN3D = r"""
import json, sys, time
import numpy as np
import open3d as o3d
files, mode, out = sys.argv[1], sys.argv[2], sys.argv[3]
files = json.loads(files)
t0 = time.perf_counter()
voxel = 0.05
clouds, downs, feats = [], [], []
for f in files:
    pc = o3d.io.read_point_cloud(f)
    fine = pc.voxel_down_sample(0.02)
    fine.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=0.04, max_nn=30))
    d = pc.voxel_down_sample(voxel)
    d.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=2 * voxel, max_nn=30))
    ft = o3d.pipelines.registration.compute_fpfh_feature(
        d, o3d.geometry.KDTreeSearchParamHybrid(radius=5 * voxel, max_nn=100))
    clouds.append(fine); downs.append(d); feats.append(ft)

reg = o3d.pipelines.registration
def pair(i, j):  # j -> i
    dist = 1.5 * voxel
    r = reg.registration_ransac_based_on_feature_matching(
        downs[j], downs[i], feats[j], feats[i], True, dist,
        reg.TransformationEstimationPointToPoint(False), 3,
        [reg.CorrespondenceCheckerBasedOnEdgeLength(0.9), reg.CorrespondenceCheckerBasedOnDistance(dist)],
        reg.RANSACConvergenceCriteria(100000, 0.999))
    icp = reg.registration_icp(clouds[j], clouds[i], 0.04, r.transformation,
                               reg.TransformationEstimationPointToPlane())
    info = reg.get_information_matrix_from_point_clouds(clouds[j], clouds[i], 0.04, icp.transformation)
    return icp.transformation, info, icp.fitness

n = len(files)
poses = [np.eye(4)] * n
if mode == "first":
    for j in range(1, n):
        poses[j] = pair(0, j)[0]
else:
    results = {}
    for i in range(n):
        for j in range(i + 1, n):
            results[(i, j)] = pair(i, j)
    # odometry: maximum spanning tree by fitness from node 0; every other pair an uncertain loop
    reached, tree = {0}, set()
    while len(reached) < n:
        best = max(((k, v[2]) for k, v in results.items() if (k[0] in reached) != (k[1] in reached)),
                   key=lambda kv: kv[1], default=None)
        if best is None:
            break
        (i, j), _ = best
        T = results[(i, j)][0]
        if i in reached:
            poses[j] = poses[i] @ T
        else:
            poses[i] = poses[j] @ np.linalg.inv(T)
        reached |= {i, j}
        tree.add((i, j))
    g = reg.PoseGraph()
    for k in range(n):
        g.nodes.append(reg.PoseGraphNode(poses[k]))
    for (i, j), (T, info, fit) in results.items():
        # Open3D's edge (source j, target i) with T mapping j -> i
        g.edges.append(reg.PoseGraphEdge(j, i, T, info, uncertain=(i, j) not in tree))
    opt = reg.GlobalOptimizationOption(max_correspondence_distance=1.5 * voxel, edge_prune_threshold=0.25,
                                       reference_node=0)
    reg.global_optimization(g, reg.GlobalOptimizationLevenbergMarquardt(),
                            reg.GlobalOptimizationConvergenceCriteria(), opt)
    poses = [np.asarray(nd.pose) for nd in g.nodes]
merged = o3d.geometry.PointCloud()
for c, P in zip(clouds, poses):
    merged += o3d.geometry.PointCloud(c).transform(P)
o3d.io.write_point_cloud(out, merged)
print("POSES " + json.dumps([np.asarray(P).tolist() for P in poses]))
print("SECONDS %.3f" % (time.perf_counter() - t0))
"""


def rms_displacement(points, M, truth):
    a = points @ M[:3, :3].T + M[:3, 3]
    b = points @ truth[:3, :3].T + truth[:3, 3]
    return float(np.sqrt(np.mean(np.sum((a - b) ** 2, axis=1))))


def score(name, files, matrices, registered, truths, seconds, clouds):
    # matrices: station -> frame of station 0; truth relative: G0^-1 Gi
    G0inv = np.linalg.inv(truths[0])
    rms = []
    for P, M, G in zip(clouds, matrices, truths):
        rms.append(rms_displacement(P, np.asarray(M), G0inv @ G))
    rms = np.array(rms)
    ok = np.array(registered)
    within2 = int(np.sum((rms <= 0.002) & ok))
    within10 = int(np.sum((rms <= 0.01) & ok))
    worst = float(rms[ok].max()) if ok.any() else float("nan")
    print("%-12s %3d/%d within 2 mm, %3d within 1 cm, %d registered, worst %.2f mm, median %.2f mm, %.1f s" % (
        name, within2, len(rms), within10, int(ok.sum()), 1000 * worst, 1000 * float(np.median(rms)), seconds))
    return {"within_2mm": within2, "within_1cm": within10, "registered": int(ok.sum()),
            "rms_mm": [round(1000 * v, 3) for v in rms], "seconds": seconds}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=6000000)
    ap.add_argument("--deg", type=float, default=180)
    ap.add_argument("--metres", type=float, default=2)
    ap.add_argument("--out", default="/tmp/reliquary_bench_register")
    ap.add_argument("--skip-open3d", action="store_true")
    ap.add_argument("--skip-multiway", action="store_true")
    ap.add_argument("--skip-first", action="store_true", help="no Open3D first-vs-all case (multiway only)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--open3d-limit", type=float, default=600, help="seconds per Open3D case")
    args = ap.parse_args()
    env = dict(os.environ, PYTHONPATH=ADDON)
    sim = os.path.join(args.out, "sim_%d_seed%d" % (args.points, args.seed))
    if not os.path.exists(os.path.join(sim, "scene.json")):
        t = time.perf_counter()
        subprocess.run([sys.executable, "-m", "reliquary", "simulate", sim, "--points", str(args.points),
                        "--no-station-files", "--no-pts", "--unregistered", "%g,%g" % (args.deg, args.metres),
                        "--seed", str(args.seed)],
                       check=True, env=env)
        print("simulated in %.1f s" % (time.perf_counter() - t))
    scene = json.load(open(os.path.join(sim, "scene.json")))
    un = scene["unregistered"]
    files = [os.path.join(sim, f) for f in un["files"]]
    truths = [np.array(p) for p in un["poses"]]
    from reliquary import cloud as cloud_io
    clouds = [cloud_io.read(f).world_positions() for f in files]
    print("uptime at the start:", subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())
    print("%d stations, %d points, perturbed up to %g deg and %g m" % (
        len(files), sum(len(c) for c in clouds), un["max_deg"], un["max_m"]))
    out = {}
    t = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "reliquary", "register", *files, "-o",
                        os.path.join(args.out, "reg.ply"), "--poses", os.path.join(args.out, "poses.json")],
                       env=env, capture_output=True, text=True)
    secs = time.perf_counter() - t
    print(r.stdout[-3000:])
    # ru_maxrss of the children waited for so far: the register process (and the simulation, when
    # this run made it: then the figure is the larger of the two)
    print("peak RSS of reliquary register: %.2f GB" % (resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1e6))
    if r.returncode not in (0, 3):
        print(r.stderr)
        sys.exit(1)
    doc = json.load(open(os.path.join(args.out, "poses.json")))
    out["reliquary"] = score("reliquary", files, [s["matrix"] for s in doc["scans"]],
                             [s["registered"] for s in doc["scans"]], truths, secs, clouds)
    if not args.skip_open3d:
        native = __import__("reliquary.native", fromlist=["load"]).load()
        small = []
        os.makedirs(os.path.join(args.out, "o3d_input"), exist_ok=True)
        for f, P in zip(files, (cloud_io.read(f) for f in files)):
            path = os.path.join(args.out, "o3d_input", os.path.basename(f))
            down = native.voxel_downsample(P.positions, 0.02)["positions"]
            cloud_io.write(path, cloud_io.PointCloud(positions=down, offset=P.offset.copy()))
            small.append(path)
        print("Open3D input: %d points (2 cm voxels)" % sum(len(cloud_io.read(f).positions) for f in small))
        modes = ([] if args.skip_first else ["first"]) + ([] if args.skip_multiway else ["multi"])
        for mode in modes:
            t = time.perf_counter()
            try:
                r = subprocess.run(["/usr/bin/python3", "-c", OPEN3D, json.dumps(small), mode,
                                    os.path.join(args.out, "o3d_%s.ply" % mode)], capture_output=True, text=True,
                                   timeout=args.open3d_limit)
            except subprocess.TimeoutExpired:
                print("%-12s did not finish in %.0f s (time limit; stopped)" % ("o3d-" + mode, args.open3d_limit))
                out["o3d-" + mode] = {"did_not_finish_s": args.open3d_limit}
                continue
            secs = time.perf_counter() - t
            poses = None
            for line in r.stdout.splitlines():
                if line.startswith("POSES "):
                    poses = json.loads(line[6:])
            if poses is None:
                print("o3d-%s failed: %s" % (mode, r.stderr[-500:]))
                continue
            out["o3d-" + mode] = score("o3d-" + mode, files, poses, [True] * len(files), truths, secs, clouds)
    for name in ("o3d-first", "o3d-multi"):
        if "seconds" in out.get(name, {}):
            print("time ratio %s / reliquary: %.2f" % (name, out[name]["seconds"] / out["reliquary"]["seconds"]))
        elif name in out:
            print("time ratio %s / reliquary: > %.2f (did not finish)" % (
                name, out[name]["did_not_finish_s"] / out["reliquary"]["seconds"]))
    print("uptime:", subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())
    with open(os.path.join(args.out, "bench_register.json"), "w") as f:
        json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
