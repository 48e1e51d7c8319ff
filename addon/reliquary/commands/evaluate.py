"""`evaluate`: score a reconstructed mesh against the true mesh of a simulation (bpy-free).

Precision is the share of the reconstructed surface within tau of the truth; recall the share of
the *visible* true surface within tau of the reconstruction. Visibility (with --visible SCAN): a
truth sample is visible when a point of the simulated scan lies within the visibility radius
(default tau) of it; the rest is reported as unseen (a hole filler may cover it). Without
--visible, the whole true surface counts as visible.
"""
import sys

import numpy as np

from .. import cloud as cloud_io
from .. import native, safe_write
from ..progress import TerminalProgress
from . import _args as A


def register(subparsers):
    p = subparsers.add_parser("evaluate", help="score a mesh against a ground-truth mesh")
    p.add_argument("mesh", help="reconstructed mesh (.ply)")
    p.add_argument("--reference", required=True, help="true mesh (e.g. OUT_DIR/truth.ply of simulate)")
    p.add_argument("--tau", type=A.positive_float, required=True, help="distance threshold in metres")
    p.add_argument("--visible", default=None,
                   help="simulated scan (.ply/.pts/...) deciding which true surface was seen")
    p.add_argument("--visibility-radius", type=A.non_negative_float, default=0.0,
                   help="metres; a truth sample with a scan point this near is visible (default tau)")
    p.add_argument("--samples", type=A.int_range(1, 100000000), default=1000000, help="samples per surface (default 1e6)")
    p.add_argument("--seed", type=A.seed, default=1)
    p.add_argument("--json", action="store_true", help="print a JSON object")
    p.set_defaults(func=run)


def _read_mesh(path, role, origin):
    c = cloud_io.read(path)
    if c.faces is None or len(c.faces) == 0:
        raise ValueError("%s: %s has no triangles (%d points, 0 faces): expected a non-empty "
                         "triangle mesh" % (path, role, len(c)))
    origin = c.offset if origin is None else origin
    v = (c.positions.astype(np.float64) + (c.offset - origin)).astype(np.float32)
    return v, c.faces, origin


def run(args):
    if not args.tau > 0:
        raise ValueError("--tau must be a positive distance in metres, got %g" % args.tau)
    vt, ft, origin = _read_mesh(args.reference, "the reference", None)
    vr, fr, _ = _read_mesh(args.mesh, "the mesh", origin)
    scan = None
    if args.visible:
        s = cloud_io.read(args.visible)
        scan = (s.positions.astype(np.float64) + (s.offset - origin)).astype(np.float32)
    with TerminalProgress("evaluating") as progress:
        r = native.load().evaluate(vr, fr, vt, ft, tau=args.tau, samples=args.samples,
                                   seed=args.seed, scan=scan,
                                   visibility_radius=args.visibility_radius, progress=progress)
    rec = r["reconstruction"]
    out = {
        "mesh": args.mesh, "reference": args.reference, "tau": args.tau,
        "precision": r["precision"], "recall": r["recall"], "fscore": r["fscore"],
        "chamfer": r["chamfer"], "hausdorff": r["hausdorff"],
        "accuracy": r["accuracy"], "completeness": r["completeness"],
        "recall_all": r["recall_all"], "unseen_fraction": r["unseen_fraction"],
        "unseen_covered": r["unseen_covered"], "visibility": "scan" if r["visibility_known"] else "all",
        "boundary_edges": rec["boundary_edges"], "nonmanifold_edges": rec["nonmanifold_edges"],
        "components": rec["components"], "degenerate_triangles": rec["degenerate_triangles"],
        "triangles": rec["triangles"], "area": rec["area"],
        "reference_topology": r["reference"], "samples": args.samples,
    }
    notes = []
    if rec["nonmanifold_edges"]:
        notes.append("the mesh is non-manifold (%d edges shared by 3+ triangles); measured, not an "
                     "error" % rec["nonmanifold_edges"])
    if not r["visibility_known"]:
        notes.append("no --visible scan: recall counts the whole true surface, seen or not")
    out["notes"] = notes
    for n in notes:
        print("reliquary: note: " + n, file=sys.stderr)
    if args.json:
        print(safe_write.dumps(out, indent=2))  # NaN/inf as null: always valid JSON
        return 0
    print("%s vs %s at tau = %g m" % (args.mesh, args.reference, args.tau))
    print("  precision  %.4f   recall %.4f (%s)   F-score %.4f" % (
        out["precision"], out["recall"],
        "visible truth" if r["visibility_known"] else "all truth: no --visible scan", out["fscore"]))
    print("  chamfer    %.6f m   hausdorff %.6f m   (accuracy %.6f, completeness %.6f)" % (
        out["chamfer"], out["hausdorff"], out["accuracy"], out["completeness"]))
    if r["visibility_known"]:
        print("  unseen     %.1f%% of the true surface; %.1f%% of it covered within tau; "
              "recall over all truth %.4f" % (100 * out["unseen_fraction"],
                                              100 * out["unseen_covered"], out["recall_all"]))
    print("  mesh       %d triangles, %d components, %d boundary edges, %d non-manifold edges%s" % (
        rec["triangles"], rec["components"], rec["boundary_edges"], rec["nonmanifold_edges"],
        ", %d degenerate triangles" % rec["degenerate_triangles"] if rec["degenerate_triangles"] else ""))
    return 0
