"""`register`: target-less multi-station registration, a bundle report, poses and one cloud.

Exit codes: 0 all scans registered, 3 some could not be (named on stderr; they are left out of
OUT.ply, never merged silently), 2 bad input, 130 cancelled.
"""
import sys

from .. import registration as reg
from ..progress import TerminalProgress


def register(subparsers):
    p = subparsers.add_parser(
        "register", help="register scanner stations into one frame (no targets, no initial poses)")
    p.add_argument("scans", nargs="+", metavar="SCAN",
                   help="scan files in any readable format; a file with several scans (.ptx, a "
                        ".ply/.pts with station ids) contributes each")
    p.add_argument("-o", "--output", required=True, metavar="OUT.ply",
                   help="merged cloud in the reference frame, station id per point, station positions")
    p.add_argument("--poses", required=True, metavar="POSES.json",
                   help="per scan matrix (scan -> reference, row-major 4x4), registered, rms, overlap; "
                        "per link rms, overlap, inliers, used")
    p.add_argument("--reference", type=int, default=0, metavar="K",
                   help="index of the scan whose frame is the output frame (default 0, input order)")
    p.add_argument("--use-poses", nargs="?", const=True, default=False, metavar="POSES.json",
                   help="start from the poses in the files (or in this POSES.json) and only refine")
    p.add_argument("--voxel", type=float, default=None,
                   help="fine voxel for the final ICP and the figures (m, default 0.02)")
    p.add_argument("--feature-voxel", type=float, default=None,
                   help="voxel of the descriptor cloud (m, default 0.1; normals 2.5x, FPFH 5x, "
                        "keypoints 2x, match tolerance 2.5x it)")
    p.add_argument("--seed", type=int, default=None, help="sampling seed (default 1)")
    p.set_defaults(func=run)


def options_from_args(args):
    o = {}
    if args.voxel is not None:
        if not args.voxel > 0:
            raise ValueError("--voxel must be > 0, got %g" % args.voxel)
        o["fine_voxel"] = args.voxel
        o["overlap_distance"] = 2.5 * args.voxel
    if args.feature_voxel is not None:
        fv = args.feature_voxel
        if not fv > 0:
            raise ValueError("--feature-voxel must be > 0, got %g" % fv)
        o.update(feature_voxel=fv, normal_radius=2.5 * fv, feature_radius=5 * fv,
                 keypoint_voxel=2 * fv, match_tolerance=2.5 * fv)
    if args.seed is not None:
        o["seed"] = args.seed
    return o


def run(args):
    scans = []
    for path in args.scans:
        with TerminalProgress("reading " + path) as progress:
            scans.extend(reg.load_scans([path], progress=progress))
    if len(scans) < 2:
        raise ValueError("registration needs at least 2 scans, got %d (%s)" % (
            len(scans), ", ".join(s.name for s in scans)))
    initial = None
    if isinstance(args.use_poses, str):
        _, entries = reg.read_poses(args.use_poses)
        if len(entries) != len(scans):
            raise ValueError("%s lists %d scans, the inputs have %d" % (args.use_poses, len(entries), len(scans)))
        initial = [e["matrix"] for e in entries]
    with TerminalProgress("registering %d scans" % len(scans)) as progress:
        result = reg.register(scans, reference=args.reference, use_poses=bool(args.use_poses),
                              initial_poses=initial, options=options_from_args(args), progress=progress)
    for line in reg.bundle_table(result):
        print(line)
    reg.write_poses(args.poses, result)
    with TerminalProgress("writing " + args.output) as progress:
        merged = reg.write_merged(args.output, scans, result, progress=progress)
    done = [s for s in result["scans"] if s["registered"]]
    print("wrote %s: %d points from %d of %d scans; poses in %s" % (
        args.output, len(merged), len(done), len(scans), args.poses))
    missing = [s["name"] for s in result["scans"] if not s["registered"]]
    if missing:
        print("reliquary: error: not registered (no accepted link to the reference; left out of %s): %s"
              % (args.output, ", ".join(missing)), file=sys.stderr)
        return 3
    return 0
