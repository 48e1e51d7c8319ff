"""Hole filling (paper section 3.4) from the command line: `icp`, `holes`, `fill`, `deform`,
`close-holes` (bpy-free).

All inputs are read into one local frame (the first input's offset), so survey coordinates keep
their precision; outputs are written with that offset.
"""
import math

import numpy as np

from .. import cloud as cloud_io
from .. import native, safe_write
from ..progress import TerminalProgress
from ..settings import HolesSettings, PatchSettings
from . import _args as A


def register(subparsers):
    p = subparsers.add_parser("icp", help="rigid ICP of a cloud/mesh onto a cloud/mesh")
    p.add_argument("source", help="source cloud or mesh (.ply/.pts/...; a mesh's vertices are used)")
    p.add_argument("target", help="target cloud, or mesh (closest points on its triangles)")
    p.add_argument("--point-to-plane", action="store_true", help="point-to-plane (default point-to-point)")
    p.add_argument("--max-distance", type=A.positive_float_or_inf, default=math.inf, help="reject pairs farther apart (m)")
    p.add_argument("--trim", type=A.fraction, default=0.0, help="drop this fraction of the worst pairs")
    p.add_argument("--iterations", type=A.positive_int, default=50)
    p.add_argument("-o", "--output", default=None, help="write the moved source here")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_icp)

    p = subparsers.add_parser("holes", help="list the holes (boundary loops) of a mesh")
    p.add_argument("mesh")
    p.add_argument("--max-small-edges", type=A.non_negative_int, default=HolesSettings.default("small_max_edges"),
                   help=HolesSettings.doc("small_max_edges"))
    p.add_argument("--max-planarity", type=A.non_negative_float, default=HolesSettings.default("planar_max"),
                   help=HolesSettings.doc("planar_max"))
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_holes)

    p = subparsers.add_parser("fill", help="fill a planar missing region from a bounding plane (Fig. 9)")
    p.add_argument("points", help="the component's points (with colours)")
    p.add_argument("mesh", help="the component's mesh")
    p.add_argument("-o", "--output", required=True, help="mesh out (.ply): the mesh plus the insert")
    p.add_argument("--plane", default="auto", help="'auto' or a box face 0..5 (default auto)")
    p.add_argument("--mode", choices=("holes", "hull"), default="holes",
                   help="holes: only where the mesh has no surface (default); hull: the paper's whole hull")
    p.add_argument("--spacing", type=A.non_negative_float, default=0.0, help="insert grid spacing (m; default mean point spacing)")
    p.add_argument("--near", type=A.non_negative_float, default=0.0, help="points this near the face register it (m)")
    p.add_argument("--project", type=A.non_negative_float, default=0.0, help="points this near the plane are projected (m)")
    p.add_argument("--coverage", type=A.non_negative_float, default=0.0, help="holes mode: mesh within this covers (m)")
    p.add_argument("--no-csrbf", action="store_true", help="skip closing the gap by CSRBF")
    p.add_argument("--csrbf-all", action="store_true",
                   help="CSRBF from every insert vertex near the mesh (default: the insert's rim only)")
    p.add_argument("--hull-margin", type=A.non_negative_or(-1.0), default=-1.0,
                   help="clip the hull inward by this (m; default -1 = from the noise, 0 = the hull itself)")
    p.add_argument("--no-diffusion", action="store_true", help="colour far vertices by the mean, not diffusion")
    p.add_argument("--insert-only", action="store_true", help="write only the inserted mesh")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_fill)

    p = subparsers.add_parser("deform", help="fit a patch over a curved hole: ICP then CSRBF (Figs. 10, 11)")
    p.add_argument("patch", help="patch mesh (.ply), roughly placed over the hole")
    p.add_argument("mesh", help="mesh with the hole")
    p.add_argument("-o", "--output", required=True, help="the fitted patch (.ply)")
    p.add_argument("--support", type=A.non_negative_float, default=PatchSettings.default("support"),
                   help=PatchSettings.doc("support"))
    p.add_argument("--rim-distance", type=A.positive_float, default=PatchSettings.default("rim_distance"),
                   help=PatchSettings.doc("rim_distance"))
    p.add_argument("--icp-distance", type=A.positive_float, default=PatchSettings.default("icp_distance"),
                   help=PatchSettings.doc("icp_distance"))
    p.add_argument("--trim", type=A.fraction, default=PatchSettings.default("icp_trim"), help=PatchSettings.doc("icp_trim"))
    p.add_argument("--no-icp", action="store_true")
    p.add_argument("--merge", action="store_true", help="write the mesh plus the patch")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_deform)

    p = subparsers.add_parser("close-holes", help="close small holes (Liepa 2003)")
    p.add_argument("mesh")
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--max-edges", type=A.int_range(3), default=HolesSettings.default("close_max_edges"),
                   help=HolesSettings.doc("close_max_edges"))
    p.add_argument("--no-fair", action="store_true")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=run_close)


def _read(path, origin=None, need_faces=False, role="input"):
    c = cloud_io.read(path)
    if len(c) == 0:
        raise ValueError("%s: %s is empty (0 points)" % (path, role))
    if need_faces and (c.faces is None or len(c.faces) == 0):
        raise ValueError("%s: %s has no triangles (%d points, 0 faces): expected a triangle mesh"
                         % (path, role, len(c)))
    origin = c.offset.copy() if origin is None else origin
    v = (c.positions.astype(np.float64) + (c.offset - origin)).astype(np.float32)
    return c, v, origin


def _print(out, as_json, lines):
    if as_json:
        print(safe_write.dumps(out, indent=2))  # NaN/inf as null: always valid JSON
    else:
        for line in lines:
            print(line)


def _rotation_deg(m):
    return math.degrees(math.acos(max(-1.0, min(1.0, (np.trace(m[:3, :3]) - 1) / 2))))


def run_icp(args):
    src, S, origin = _read(args.source, role="the source")
    tgt, T, _ = _read(args.target, origin, role="the target")
    faces = tgt.faces if tgt.faces is not None and len(tgt.faces) else None
    with TerminalProgress("icp") as progress:
        r = native.load().icp(S, T, faces, method="point_to_plane" if args.point_to_plane else "point_to_point",
                              max_iterations=args.iterations, max_distance=args.max_distance,
                              trim=args.trim, progress=progress)
    m = np.asarray(r["transform"])
    out = {"source": args.source, "target": args.target, "target_kind": "mesh" if faces is not None else "cloud",
           "method": "point_to_plane" if args.point_to_plane else "point_to_point",
           "transform": m.tolist(), "rotation_deg": _rotation_deg(m), "translation": m[:3, 3].tolist(),
           "rmse": r["rmse"], "fitness": r["fitness"], "correspondences": r["correspondences"],
           "iterations": r["iterations"], "converged": r["converged"]}
    if args.output:
        moved = native.load().transform_points(S, m)
        src.positions, src.offset = moved, origin
        src.normals = None
        cloud_io.write(args.output, src)
    _print(out, args.json, [
        "%s -> %s (%s, %s)" % (args.source, args.target, out["target_kind"], out["method"]),
        "  rotation %.5f deg, translation (%.6f, %.6f, %.6f) m" % ((out["rotation_deg"],) + tuple(out["translation"])),
        "  rmse %.6f m, fitness %.4f, %d iterations, %s" % (r["rmse"], r["fitness"], r["iterations"],
                                                           "converged" if r["converged"] else "NOT converged"),
        "  transform:"] + ["    " + " ".join("%12.8f" % x for x in row) for row in m])
    return 0


def run_holes(args):
    _, V, origin = _read(args.mesh, need_faces=True, role="the mesh")
    c = cloud_io.read(args.mesh)
    holes = native.load().find_holes(V, c.faces, max_small_edges=args.max_small_edges,
                                     max_planarity=args.max_planarity)
    rows = [{"edges": h["edges"], "perimeter": h["perimeter"], "area": h["area"], "planarity": h["planarity"],
             "kind": h["kind"], "centroid": (np.asarray(h["centroid"]) + origin).tolist(),
             "normal": np.asarray(h["normal"]).tolist()} for h in holes]
    counts = {k: sum(1 for h in rows if h["kind"] == k) for k in ("small", "planar", "curved", "outer")}
    advice = {"small": "close-holes", "planar": "fill", "curved": "deform (a patch)", "outer": "-"}
    lines = ["%s: %d boundary loops (%s)" % (args.mesh, len(rows), ", ".join("%d %s" % (v, k) for k, v in counts.items()))]
    lines += ["  %4d edges  perimeter %8.3f m  area %9.4f m2  planarity %.4f  %-6s -> %s" % (
        h["edges"], h["perimeter"], h["area"], h["planarity"], h["kind"], advice[h["kind"]]) for h in rows]
    _print({"mesh": args.mesh, "holes": rows, "counts": counts}, args.json, lines)
    return 0


def run_fill(args):
    pts, P, origin = _read(args.points, role="the points")
    mesh, MV, _ = _read(args.mesh, origin, need_faces=True, role="the mesh")
    if args.plane == "auto":
        face = -1
    else:
        try:
            face = int(args.plane)
        except ValueError:
            face = -2
        if not 0 <= face <= 5:
            raise ValueError("--plane: expected 'auto' or a box face 0..5, got %r" % args.plane)
    # the stations that scanned the points (for the visibility test: no insert hides scanned surface)
    from .normals import station_arrays

    st = station_arrays(pts)
    S = None if st is None else (st[1][np.unique(st[0])].astype(np.float64) + (pts.offset - origin)).astype(np.float32)
    with TerminalProgress("fill") as progress:
        r = native.load().planar_fill(P, pts.colors, MV, mesh.faces, face=face, mode=args.mode, stations=S,
                                      spacing=args.spacing, near_distance=args.near,
                                      project_distance=args.project, coverage_tolerance=args.coverage,
                                      diffuse_colour=not args.no_diffusion, csrbf=not args.no_csrbf,
                                      csrbf_rim_only=not args.csrbf_all, hull_margin=args.hull_margin,
                                      progress=progress)
    iv, if_, ic = r["vertices"], r["faces"], r["colors"]
    has_colors = ic is not None and len(ic) == len(iv) and len(iv) > 0
    if args.insert_only:
        out_v, out_f, out_c = iv, if_, ic if has_colors else None
    else:
        mc = mesh.colors
        if has_colors and mc is None:  # colour the mesh from its nearest points, to keep colours
            idx = native.load().PointIndex(P).nearest(MV)[0]
            mc = pts.colors[idx]
        out_v = np.concatenate([MV, iv]).astype(np.float32)
        out_f = np.concatenate([mesh.faces, if_ + len(MV)]).astype(np.int32)
        out_c = np.concatenate([mc, ic]) if has_colors and mc is not None else (mc if not len(iv) else None)
    cloud_io.write(args.output, cloud_io.PointCloud(positions=out_v, offset=origin, colors=out_c, faces=out_f))
    out = {"points": args.points, "mesh": args.mesh, "output": args.output, "mode": args.mode,
           "face": r["face"], "face_counts": r["face_counts"],
           "plane_point": (np.asarray(r["plane_point"]) + origin).tolist(),
           "plane_normal": np.asarray(r["plane_normal"]).tolist(), "icp_rmse": r["icp_rmse"],
           "near_points": r["near_points"], "projected_points": r["projected_points"],
           "hull_vertices": r["hull_vertices"], "hull_margin": r["hull_margin"], "inserted_vertices": int(len(iv)),
           "inserted_faces": int(len(if_)), "diffused_vertices": r["diffused_vertices"],
           "csrbf_constraints": r["csrbf_constraints"], "stations": r["stations"],
           "face_verdicts": r["face_verdicts"], "trimmed_cells": r["trimmed_cells"],
           "trimmed_area": r["trimmed_area"], "reason": r["reason"]}
    _print(out, args.json, [
        "%s: box face %d (points near each face: %s), ICP rmse %.5f m" % (
            args.mode, r["face"], r["face_counts"], r["icp_rmse"]),
        "  %d points projected, hull of %d vertices; inserted %d vertices, %d triangles "
        "(%d coloured by diffusion, %d CSRBF constraints)" % (
            r["projected_points"], r["hull_vertices"], len(iv), len(if_), r["diffused_vertices"],
            r["csrbf_constraints"]),
        "  visibility: %s" % ("%d stations; %s" % (r["stations"], r["reason"] or "nothing hidden, nothing trimmed")
                              if r["stations"] else "not tested (the points have no stations)")]
        + ["  face %d: %s" % (k, v) for k, v in enumerate(r["face_verdicts"]) if v]
        + ["  wrote %s" % args.output])
    return 0


def run_deform(args):
    from ..reconstruction import Mesh, fit_patch

    patch, PV, origin = _read(args.patch, need_faces=True, role="the patch")
    mesh, MV, _ = _read(args.mesh, origin, need_faces=True, role="the mesh")
    with TerminalProgress("deform") as progress:
        fitted = fit_patch(Mesh(PV, patch.faces, origin, patch.colors), Mesh(MV, mesh.faces, origin, mesh.colors),
                           support=args.support, rim_distance=args.rim_distance, icp_distance=args.icp_distance,
                           icp_trim=args.trim, rigid=not args.no_icp, progress=progress)
    r = fitted.report
    v = fitted.vertices
    if args.merge:
        out = cloud_io.PointCloud(positions=np.concatenate([MV, v]).astype(np.float32), offset=origin,
                                  faces=np.concatenate([mesh.faces, patch.faces + len(MV)]).astype(np.int32))
    else:
        out = cloud_io.PointCloud(positions=v, offset=origin, colors=patch.colors, faces=patch.faces)
    cloud_io.write(args.output, out)
    res = dict({"patch": args.patch, "mesh": args.mesh, "output": args.output}, **r)
    _print(res, args.json, [
        "ICP: rotation %.3f deg, translation %s m, rmse %.5f m" % (r["rotation_deg"],
                                                                   np.round(r["translation"], 5).tolist(), r["icp_rmse"]),
        "CSRBF: %d constraints; 95th percentile gap %s -> %s m" % (r["constraints"], r["gap_p95_rigid"],
                                                                   r["gap_p95_after"]),
        "  wrote %s" % args.output])
    return 0


def run_close(args):
    mesh, V, origin = _read(args.mesh, need_faces=True, role="the mesh")
    with TerminalProgress("close-holes") as progress:
        r = native.load().close_holes(V, mesh.faces, max_edges=args.max_edges, fair=not args.no_fair,
                                      progress=progress)
    colors = mesh.colors
    if colors is not None and r["new_vertices"]:
        # new vertices take the mean colour of the loop they fill: nearest original vertex
        idx = native.load().PointIndex(V).nearest(r["vertices"][len(V):])[0]
        colors = np.concatenate([colors, colors[idx]])
    cloud_io.write(args.output, cloud_io.PointCloud(positions=r["vertices"], offset=origin, colors=colors,
                                                    faces=r["faces"]))
    holes_after = native.load().find_holes(r["vertices"], r["faces"])
    out = {"mesh": args.mesh, "output": args.output, "closed": r["closed"], "skipped": r["skipped"],
           "new_vertices": r["new_vertices"], "new_faces": r["new_faces"], "holes_left": len(holes_after)}
    _print(out, args.json, ["closed %d holes (%d skipped), %d new vertices, %d new triangles; %d loops left"
                            % (r["closed"], r["skipped"], r["new_vertices"], r["new_faces"], len(holes_after)),
                            "  wrote %s" % args.output])
    return 0
