"""`info` and `convert`: scan import and export from the command line."""

from .. import cloud as cloud_io
from .. import safe_write
from ..progress import TerminalProgress


def register(subparsers):
    p = subparsers.add_parser("info", help="summarise a scan (points, attributes, bbox, offset, stations)")
    p.add_argument("path")
    p.add_argument("--json", action="store_true", help="print a JSON object")
    p.add_argument("--scan", action="append", default=None, metavar="NAME_OR_INDEX",
                   help=".e57: only this scan (repeatable)")
    p.set_defaults(func=info)

    p = subparsers.add_parser("convert", help="convert any readable scan to .ply, .pts or .e57")
    p.add_argument("input")
    p.add_argument("output")
    p.add_argument("--scan", action="append", default=None, metavar="NAME_OR_INDEX",
                   help=".e57 input: read only this scan (repeatable)")
    p.add_argument("--e57-resolution", type=float, default=1e-4, metavar="METRES",
                   help=".e57 output: coordinate quantum in metres (default 0.0001 = 0.1 mm)")
    p.set_defaults(func=convert)


def read_with_progress(path, scans=None):
    with TerminalProgress("reading " + str(path)) as progress:
        return cloud_io.read(path, progress=progress, scans=scans)


def read_oriented(path, method):
    """The input cloud, which must have normals (`method`, e.g. ball pivoting, needs oriented points)."""
    c = read_with_progress(path)
    if c.normals is None:
        raise ValueError("%s has no normals: run `python3 -m reliquary normals` first "
                         "(%s needs oriented normals)" % (path, method))
    return c


def info(args):
    if str(args.path).lower().endswith(".e57"):
        return e57_info(args)
    if args.scan:
        raise ValueError("--scan applies to .e57 files only")
    c = read_with_progress(args.path)
    s = c.summary()
    if args.json:
        print(safe_write.dumps(s, indent=2))  # NaN/inf as null: always valid JSON
        return 0
    print("%s: %d points%s (%s)" % (args.path, s["points"],
                                    ", %d faces" % s["faces"] if s["faces"] else "", s["format"]))
    if s["points"]:
        print("  bbox min   %.4f %.4f %.4f" % tuple(s["bbox_min"]))
        print("  bbox max   %.4f %.4f %.4f" % tuple(s["bbox_max"]))
    print("  offset     %.3f %.3f %.3f" % tuple(s["offset"]))
    print("  attributes %s" % (", ".join(s["attributes"]) or "none"))
    print("  scans      %d, stations with known position: %d" % (
        s["scans"], sum(1 for st in s["stations"] if st["position"] is not None)))
    if s["dropped_nonfinite"]:
        print("  dropped    %d rows with NaN/inf coordinates" % s["dropped_nonfinite"])
    if s["no_return"]:
        print("  no return  %d .ptx cells" % s["no_return"])
    return 0


def e57_info(args):
    from .. import e57  # header and XML only: no points are read
    d = e57.describe(args.path)
    picked = e57.resolve_scans(d, args.scan) if args.scan else None
    if args.json:
        if picked is not None:
            d["scans"] = [s for i, s in enumerate(d["scans"]) if i in picked]
        print(safe_write.dumps(d, indent=2))
        return 0
    print("\n".join(e57.lines(args.path, d, picked)))
    return 0


def convert(args):
    if args.scan and not str(args.input).lower().endswith(".e57"):
        raise ValueError("--scan applies to .e57 input only")
    if not args.e57_resolution > 0:
        raise ValueError("--e57-resolution must be positive, got %g" % args.e57_resolution)
    c = read_with_progress(args.input, args.scan)
    with TerminalProgress("writing " + str(args.output)) as progress:
        cloud_io.write(args.output, c, progress=progress, e57_resolution=args.e57_resolution)
    print("wrote %s: %d points" % (args.output, len(c)))
    return 0
