"""`normals`, `outliers` and `smooth`: PCA normals (oriented toward the scanner stations when the
scan knows them), statistical outlier removal and robust MLS denoising, from the command line."""
import numpy as np

from .. import cloud as cloud_io
from ..cloud import station_arrays
from .. import native
from ..progress import TerminalProgress
from .scan import read_with_progress
from . import _args as A

ORIENTATIONS = ("auto", "stations", "toward", "mst", "none")


def register(subparsers):
    p = subparsers.add_parser(
        "normals", help="estimate PCA normals and orient them (stations, a point, or MST propagation)")
    p.add_argument("input")
    p.add_argument("output", help=".ply or .pts; the input's attributes are kept, normals added")
    p.add_argument("--k", type=A.non_negative_int, default=16, help="neighbours per point, itself included (default 16)")
    p.add_argument("--radius", type=A.non_negative_float, default=0.0,
                   help="use the neighbours within this distance instead (at most K; K=0 no cap)")
    p.add_argument("--toward", type=_point, metavar="X,Y,Z",
                   help="orient toward this point (the file's world coordinates)")
    p.add_argument("--orientation", choices=ORIENTATIONS, default="auto",
                   help="auto: scanner stations when the input has them (PTX, or 'station' + station "
                        "comments in our PLY), else --toward, else mst")
    p.set_defaults(func=normals)

    p = subparsers.add_parser("outliers", help="drop points far from their neighbours (statistical outlier removal)")
    p.add_argument("input")
    p.add_argument("output")
    p.add_argument("--k", type=A.positive_int, default=16, help="neighbours per point (default 16)")
    p.add_argument("--std", type=A.non_negative_float, default=2.0,
                   help="drop points whose mean neighbour distance exceeds mean + STD standard deviations")
    p.set_defaults(func=outliers)

    p = subparsers.add_parser(
        "smooth", help="move points onto the scan's local surface (robust MLS: range noise off, edges kept)")
    p.add_argument("input", help="the points to move, e.g. a sample made by `sample`; attributes are kept")
    p.add_argument("output")
    p.add_argument("--reference", help="the scan whose surface is fitted (default: the input itself)")
    p.add_argument("--k", type=A.positive_int, default=24, help="reference neighbours per point (default 24)")
    p.add_argument("--radius", type=A.finite_float, default=0.04,
                   help="only reference points this close count; with fewer than 10 the point stays "
                        "(default 0.04 m; 0 = no limit)")
    p.add_argument("--min-neighbours", type=A.non_negative_int, default=10,
                   help="fewer reference points than this within --radius: the point stays (default 10, at most K)")
    p.add_argument("--degree", type=A.int_range(1, 2), choices=(1, 2), default=2, help="1 plane, 2 quadric (default)")
    p.add_argument("--robust-iterations", type=A.non_negative_int, default=2,
                   help="reweighting rounds (Tukey's biweight; default 2, 0 = plain MLS)")
    p.set_defaults(func=smooth)


def _point(text):
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        values = []
    if len(values) != 3 or not all(np.isfinite(values)):
        import argparse
        raise argparse.ArgumentTypeError("expected X,Y,Z (three numbers), got %r" % text)
    return values


def normals(args):
    c = read_with_progress(args.input)
    stations = station_arrays(c)
    if args.orientation == "stations" and stations is None:
        raise ValueError("%s: --orientation stations, but the scan has no per-point station with known "
                         "scanner positions" % args.input)
    if args.orientation == "toward" and args.toward is None:
        raise ValueError("--orientation toward needs --toward X,Y,Z")
    use_stations = stations is not None and args.orientation in ("auto", "stations")
    toward = None if args.toward is None else (np.asarray(args.toward) - c.offset).astype(np.float32)
    with TerminalProgress("normals") as progress:
        c.normals = native.load().estimate_normals(
            c.positions, k=args.k, radius=args.radius,
            station=stations[0] if use_stations else None,
            station_positions=stations[1] if use_stations else None,
            toward=toward, orientation=args.orientation, progress=progress)
    with TerminalProgress("writing " + str(args.output)) as progress:
        cloud_io.write(args.output, c, progress=progress)
    how = args.orientation
    if how == "auto":
        how = "stations" if use_stations else ("toward" if toward is not None else "mst")
    print("wrote %s: %d points with normals (orientation: %s)" % (args.output, len(c), how))
    return 0


def outliers(args):
    c = read_with_progress(args.input)
    if c.faces is not None:
        raise ValueError("%s: has faces; outlier removal works on point clouds" % args.input)
    with TerminalProgress("outliers") as progress:
        keep = native.load().statistical_outlier_mask(c.positions, k=args.k, std_ratio=args.std, progress=progress)
    kept = c.subset(keep)
    with TerminalProgress("writing " + str(args.output)) as progress:
        cloud_io.write(args.output, kept, progress=progress)
    print("wrote %s: kept %d of %d points (%d outliers removed)" % (args.output, len(kept), len(c), len(c) - len(kept)))
    return 0


def smooth(args):
    if not (args.radius >= 0):
        raise ValueError("--radius: expected a distance >= 0 (0 = no limit), got %r" % args.radius)
    c = read_with_progress(args.input)
    ref = c if args.reference is None else read_with_progress(args.reference)
    # the reference in the input's local frame (each file keeps its own offset)
    reference = (ref.positions.astype(np.float64) + (np.asarray(ref.offset) - np.asarray(c.offset))).astype(np.float32)
    with TerminalProgress("smooth") as progress:
        r = native.load().mls_project(reference, c.positions, k=args.k, degree=args.degree,
                                      robust_iterations=args.robust_iterations, max_radius=args.radius,
                                      min_neighbours=args.min_neighbours,
                                      progress=progress)
    c.positions = r["positions"]
    with TerminalProgress("writing " + str(args.output)) as progress:
        cloud_io.write(args.output, c, progress=progress)
    print("wrote %s: moved %d of %d points, mean shift %.2f mm (%d fitted by a plane)" % (
        args.output, r["moved"], len(c), 1000 * r["mean_shift"], r["plane_fallbacks"]))
    if r["moved"] == 0 and len(c):
        print("note: no point had %d reference points within %s (too sparse? raise --radius)" % (
            args.min_neighbours, "%g m" % args.radius if args.radius > 0 else "reach"))
    return 0
