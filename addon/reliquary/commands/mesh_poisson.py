"""`mesh --method poisson`: screened Poisson (Kazhdan & Hoppe 2013) of an oriented cloud."""
from .. import cloud as cloud_io
from .. import native
from ..progress import TerminalProgress
from .scan import read_oriented


def check_poisson_options(args):
    """The Poisson options of `mesh` (--depth, --spacing, --trim), refused with a one-line message."""
    if args.depth is not None and args.spacing is not None:
        raise ValueError("--depth and --spacing: give one of them")
    if args.spacing is not None and not args.spacing > 0:
        raise ValueError("--spacing: expected a length > 0 in metres, got %g" % args.spacing)
    if not 0.0 <= args.trim < 1.0:
        raise ValueError("--trim: expected a density quantile in [0, 1), got %g" % args.trim)


def mesh_poisson(args):
    if not str(args.output).lower().endswith(".ply"):
        raise ValueError("%s: the mesh is written as .ply" % args.output)
    check_poisson_options(args)
    by_points = getattr(args, "trim_by", "vertices") == "points"
    c = read_oriented(args.input, "screened Poisson")
    nat = native.load()
    with TerminalProgress("screened Poisson") as progress:
        r = nat.screened_poisson(c.positions, c.normals, colors=c.colors,
                                 depth=8 if args.depth is None else args.depth,
                                 spacing=args.spacing or 0.0, progress=progress,
                                 **{"trim_sample_quantile" if by_points else "trim_quantile": args.trim})
    rep = r["report"]
    out = cloud_io.PointCloud(positions=r["vertices"], offset=c.offset, colors=r["colors"], faces=r["faces"])
    with TerminalProgress("writing " + str(args.output)) as progress:
        cloud_io.write(args.output, out, progress=progress)
    print("wrote %s: %d faces, %d vertices (screened Poisson depth %d, cell %.6g, %d points used%s)" % (
        args.output, len(r["faces"]), len(r["vertices"]), rep["depth"], rep["cell"], rep["samples"],
        ", trimmed %d vertices below density %.4g (the %g quantile over the %s)" % (
            rep["trimmed_vertices"], rep["trim_threshold"], args.trim, "points" if by_points else "vertices")
        if args.trim > 0 else ""))
    if rep["unusable_normals"]:
        print("note: %d points without a usable normal were skipped" % rep["unusable_normals"])
    return 0
