"""`info` and `convert`: scan import and export from the command line."""

from .. import cloud as cloud_io
from .. import safe_write
from ..progress import TerminalProgress


def register(subparsers):
    p = subparsers.add_parser("info", help="summarise a scan (points, attributes, bbox, offset, stations)")
    p.add_argument("path")
    p.add_argument("--json", action="store_true", help="print a JSON object")
    p.set_defaults(func=info)

    p = subparsers.add_parser("convert", help="convert any readable scan to .ply or .pts")
    p.add_argument("input")
    p.add_argument("output")
    p.set_defaults(func=convert)


def read_with_progress(path):
    with TerminalProgress("reading " + str(path)) as progress:
        return cloud_io.read(path, progress=progress)


def info(args):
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


def convert(args):
    c = read_with_progress(args.input)
    with TerminalProgress("writing " + str(args.output)) as progress:
        cloud_io.write(args.output, c, progress=progress)
    print("wrote %s: %d points" % (args.output, len(c)))
    return 0
