"""`sample`, `align`, `segment`: pose, cutting planes and downsampling (paper 3.2, 3.3)."""
import os

import numpy as np

from .. import cloud as cloud_io
from .. import native, planes as planes_io, safe_write
from ..cloud import PointCloud
from ..progress import TerminalProgress
from .scan import read_with_progress
from . import _args as A


def register(subparsers):
    p = subparsers.add_parser("sample", help="downsample a cloud: voxel-grid centroids or Poisson-disk")
    p.add_argument("input")
    p.add_argument("output")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--voxel", type=A.finite_float, metavar="SIZE",
                   help="voxel size (m): one centroid per occupied voxel (colours, intensity, normals "
                        "averaged; station ids and labels dropped)")
    g.add_argument("--poisson-radius", type=A.finite_float, metavar="R", help="Poisson-disk: minimum distance between samples (m)")
    g.add_argument("--poisson-count", type=A.positive_int, metavar="N", help="Poisson-disk: about N samples (radius search)")
    p.add_argument("--seed", type=A.seed, default=0, help="Poisson-disk random seed (default 0)")
    p.set_defaults(func=sample)

    p = subparsers.add_parser("align", help="pose the scan: level and turn it (upright, the default) or full PCA",
                              description="upright: the scan's vertical (from the stations' poses, else its "
                                          "horizontal surfaces) becomes z, then a turn about z puts the largest "
                                          "spread along x. pca: the paper's PCA frame (largest spread x, smallest "
                                          "z), with a warning when it tilts the vertical (docs/user-guide.md).")
    p.add_argument("input")
    p.add_argument("output")
    p.add_argument("--mode", choices=("upright", "pca"), default="upright", help="default upright")
    p.add_argument("--upright", action="store_const", dest="mode", const="upright",
                   help="the same as --mode upright (the default)")
    p.add_argument("--pca", action="store_const", dest="mode", const="pca", help="the same as --mode pca")
    p.set_defaults(func=align)

    p = subparsers.add_parser("segment", help="split a cloud into components by cutting planes (PLANES.json)")
    p.add_argument("input")
    p.add_argument("planes", metavar="PLANES.json")
    p.add_argument("out_dir")
    p.set_defaults(func=segment)


def _write(path, c):
    with TerminalProgress("writing " + str(path)) as progress:
        cloud_io.write(path, c, progress=progress)


def sample(args):
    c = read_with_progress(args.input)
    if len(c) == 0:
        raise ValueError("%s: the cloud is empty" % args.input)
    nat = native.load()
    if args.voxel is not None:
        r = nat.voxel_downsample(c.positions, args.voxel, colors=c.colors, intensity=c.intensity,
                                 normals=c.normals)
        out = PointCloud(positions=r["positions"], offset=c.offset.copy(), colors=r["colors"],
                         intensity=r["intensity"], normals=r["normals"])
        how = "voxel %g m" % args.voxel
    else:
        with TerminalProgress("sampling") as progress:
            if args.poisson_radius is not None:
                idx = nat.poisson_disk_sample(c.positions, radius=args.poisson_radius, seed=args.seed, progress=progress)
                how = "Poisson-disk r = %g m" % args.poisson_radius
            else:
                idx = nat.poisson_disk_sample(c.positions, target_count=args.poisson_count, seed=args.seed, progress=progress)
                how = "Poisson-disk, target %d" % args.poisson_count
        out = c.subset(idx)
    _write(args.output, out)
    print("wrote %s: %d of %d points (%s)" % (args.output, len(out), len(c), how))
    return 0


def align(args):
    from ..pose import describe, pose_matrices

    c = read_with_progress(args.input)
    if len(c) == 0:
        raise ValueError("%s: the cloud is empty" % args.input)
    with TerminalProgress("pose") as progress:
        _, rep = pose_matrices([c], [np.eye(4)], mode=args.mode, progress=progress)
    # the pose acts on world coordinates (offset included) and the result is centred, in float64
    D = np.asarray(rep["matrix"], dtype=np.float64)
    center = c.positions.astype(np.float64).mean(axis=0)
    M = np.eye(4)
    M[:3, :3] = D[:3, :3]
    M[:3, 3] = -D[:3, :3] @ (center + c.offset)
    aligned = ((c.positions.astype(np.float64) - center) @ D[:3, :3].T).astype(np.float32)
    normals = None if c.normals is None else (c.normals.astype(np.float64) @ D[:3, :3].T).astype(np.float32)
    stations = []
    for s in c.stations:
        s = dict(s)
        if s.get("position") is not None:
            s["position"] = M[:3, :3] @ np.asarray(s["position"], dtype=np.float64) + M[:3, 3]
        if s.get("transform") is not None:
            s["transform"] = M @ np.asarray(s["transform"], dtype=np.float64)
        stations.append(s)
    out = PointCloud(positions=aligned, offset=np.zeros(3), colors=c.colors, intensity=c.intensity,
                     normals=normals, station=c.station, stations=stations, labels=dict(c.labels),
                     faces=c.faces)
    _write(args.output, out)
    print("wrote %s: %d points aligned (%s); world -> aligned matrix:" % (args.output, len(out), describe(rep)))
    for row in M:
        print("  " + " ".join("% .12g" % v for v in row))
    if rep.get("warning"):
        print("warning: " + rep["warning"])
    print("variances along x y z: %s" % " ".join("%.6g" % v for v in rep["eigenvalues"]))
    return 0


def segment(args):
    data = planes_io.load(args.planes)
    c = read_with_progress(args.input)
    # fitted normals point towards the scan's centre, as in a project file (one convention)
    centre = (c.positions.min(axis=0).astype(np.float64) + c.positions.max(axis=0)) / 2 if len(c) else None
    names, comps, resolved = planes_io.build_components(data, c.offset, towards=centre)
    for name, p in resolved.items():
        if p["rms"] is not None:
            print("plane %s: fitted (%s), rms %.4g m" % (name, p["method"], p["rms"]))
    with TerminalProgress("segmenting") as progress:
        s = native.load().segment(c.positions, comps, progress=progress)
    # Never replace an input: a component named like the input (or PLANES.json) in its folder.
    outputs = [os.path.join(args.out_dir, name + ".ply") for name in [planes_io.REMAINDER] + names]
    for path in outputs:
        for role, given in (("input", args.input), ("planes file", args.planes)):
            if safe_write.same_file(path, given):
                raise ValueError("%s: would replace the %s %s: choose another output folder" % (
                    path, role, given))
    os.makedirs(args.out_dir, exist_ok=True)
    labels = s["labels"]
    for k, name in enumerate([planes_io.REMAINDER] + names):
        path = outputs[k]
        part = c.subset(np.flatnonzero(labels == k))
        _write(path, part)
        print("wrote %s: %d points" % (path, len(part)))
    return 0
