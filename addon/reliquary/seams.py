"""Closing the merged model (bpy-free): seams bridged, then every remaining loop closed but the openings.

Issue 20's "no holes left", after workflow.merge:

1. seams: facing borders of neighbouring components within `gap` are joined by zipper strips
   (native bridge_seams: shortest-diagonal strips, never across scanned surface, edge-manifold);
2. every remaining boundary loop is closed (Liepa 2003, native close_holes) except
   - the project's openings (``project["openings"]``: boxes; a loop with half its rim inside one
     stays open, e.g. the doorway), and
   - closings a station saw through: of the station rays that meet the closing (station_views.py,
     an exact ray cast against the closing's triangles), more than max_seen_fraction went through
     it and ended beyond -- it covers space the scanner saw to be empty: an opening to the outside
     or a gap in front of scanned surface (it would hide it);
   - larger curved closings the scan does not support: at least free_area, less than
     min_support of the area with a return within support_tolerance, and not flat (flatness above
     max_flatness) -- a membrane guessed across an occlusion hole in clutter, which lies 1 to 3 cm
     off the hidden surface (precision); flat ones (a wall's or the floor's occlusion hole) pass;
   - closings over max_area.
   Loops Liepa's triangulation cannot close (every triangulation needs an edge the mesh has)
   get a fan about a centre vertex. Without station positions occlusion is unknown: a closing is
   refused wherever no scan point supports it (an open top of a room, say).

Every insert stays its own Mesh ("seams": the strips; "close": the closings), so a user can remove
it; the report lists each with its area and kind, and every loop left open with the reason.
"""
import numpy as np

from . import native
from .reconstruction import Mesh, compact, drop_degenerate, find_holes, topology
from .settings import SeamsSettings


def _box_contains(box, points):
    lo, hi = np.asarray(box["min"], np.float64), np.asarray(box["max"], np.float64)
    return np.all((points >= lo) & (points <= hi), axis=1)


def opening_of(loop_points, openings):
    """The name of the first opening (project boxes) holding at least half of the loop's rim, or None."""
    for i, o in enumerate(openings or []):
        if np.mean(_box_contains(o, loop_points)) >= 0.5:
            return o.get("name") or "opening-%d" % i
    return None


def _edge_parts(faces):
    """Connected parts of `faces` (joined by shared edges): an id per face."""
    n = len(faces)
    if n == 0:
        return np.zeros(0, np.int64)
    e = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    fid = np.tile(np.arange(n), 3)
    _, inv = np.unique(e, axis=0, return_inverse=True)
    parent = np.arange(n)

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x
    order = np.argsort(inv, kind="stable")
    inv_s, fid_s = inv[order], fid[order]
    same = np.flatnonzero(inv_s[1:] == inv_s[:-1])
    for k in same:
        a, b = find(fid_s[k]), find(fid_s[k + 1])
        if a != b:
            parent[max(a, b)] = min(a, b)
    return np.array([find(i) for i in range(n)])


def seen_through(model, points, scan_index, stations, tolerance):
    """Mask of `points` (closing samples) without station views: a station's ray reaches the point
    unblocked by `model` (a MeshIndex) and no scan point lies within `tolerance` of it. Without
    stations every point counts as reached (occlusion unknown: only closings the scan supports
    pass); without scan points nothing is seen. With station views, StationViews.pierced judges instead."""
    points = np.ascontiguousarray(points, np.float32)
    if len(points) == 0 or scan_index is None:
        return np.zeros(len(points), bool)
    near = np.asarray(scan_index.nearest(points)[1]) <= tolerance
    if model is None or stations is None or len(stations) == 0:
        return ~near
    seen = np.zeros(len(points), bool)
    for s in np.asarray(stations, np.float32):
        d = points - s
        length = np.linalg.norm(d, axis=1)
        ok = length > tolerance
        unit = np.zeros_like(d)
        unit[ok] = d[ok] / length[ok, None]
        hit = model.ray_cast(np.repeat(s[None], len(points), axis=0), unit, t_max=np.float32(np.inf))
        dist = np.asarray(hit["distances"])
        seen |= ok & (dist > length - tolerance)  # nothing in the way before the point
    return seen & ~near


def _sample_faces(group, per_group):
    """Indices of at most `per_group` faces of each group (evenly spread over its faces)."""
    order = np.argsort(group, kind="stable")
    g = group[order]
    start = np.searchsorted(g, g, side="left")
    n = np.bincount(g)[g]
    rank = np.arange(len(g)) - start
    step = np.maximum(1, n // per_group)
    return np.sort(order[(rank % step == 0) & (rank // step < per_group)])


def _fan_small_loops(V, F, F_model, loops, untouched, hole, piece, max_edges):
    """Loops Liepa's triangulation left open (every triangulation of them needs an edge the mesh
    already has, e.g. a pinched quad) of at most `max_edges` edges, each closed by a fan about a new
    vertex at its centroid: its spokes are new edges, so the result stays edge-manifold. A loop
    through a vertex twice, or whose fan has a triangle without area, is left as it is. Returns
    (V, F, hole, piece, fan pieces) with the fans appended (each its own piece)."""
    if max_edges < 3 or not untouched:
        return V, F, hole, piece, set()
    directed = np.sort(np.concatenate([F_model[:, [0, 1]], F_model[:, [1, 2]], F_model[:, [2, 0]]]).astype(np.int64)
                       @ np.array([len(V), 1], np.int64))

    def has(a, b):  # a face of the model runs a -> b
        key = int(a) * len(V) + int(b)
        j = np.searchsorted(directed, key)
        return j < len(directed) and directed[j] == key
    new_v, new_f, new_hole, new_piece, fans = [], [], [], [], set()
    next_piece = int(piece.max()) + 1 if len(piece) else 0
    for i in untouched:
        loop = np.asarray(loops[i]["loop"], np.int64)
        if len(loop) < 3 or len(loop) > max_edges or len(np.unique(loop)) != len(loop):
            continue
        a, b = loop, np.roll(loop, -1)
        # the existing face along rim edge (a, b) runs a -> b or b -> a: the fan's face runs the other way
        forward = has(a[0], b[0])
        if not forward and not has(b[0], a[0]):
            continue
        c = V[loop].astype(np.float64).mean(axis=0)
        tri = np.stack([np.repeat(c[None], len(loop), 0), V[b].astype(np.float64), V[a].astype(np.float64)], 1)
        if np.min(np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)) < 1e-12:
            continue
        k = len(V) + len(new_v)
        new_v.append(c)
        f = np.stack([np.full(len(loop), k), b, a], 1) if forward else np.stack([np.full(len(loop), k), a, b], 1)
        new_f.append(f)
        new_hole.append(np.full(len(loop), i))
        new_piece.append(np.full(len(loop), next_piece))
        fans.add(next_piece)
        next_piece += 1
    if not new_f:
        return V, F, hole, piece, set()
    return (np.concatenate([V, np.asarray(new_v, np.float32)]), np.concatenate([F, np.concatenate(new_f).astype(np.int32)]),
            np.concatenate([hole, np.concatenate(new_hole)]), np.concatenate([piece, np.concatenate(new_piece)]), fans)


def _piece_share(piece, weight, mask, counted):
    """Per piece: the share of its counted weight (area) where mask holds (0 where nothing counted)."""
    n = int(piece.max()) + 1 if len(piece) else 0
    total = np.bincount(piece, weights=weight * counted, minlength=n)
    part = np.bincount(piece, weights=weight * (mask & counted), minlength=n)
    return np.where(total > 0, part / np.maximum(total, 1e-30), 0.0)


def _piece_flatness(piece, tri, tri_area, n):
    """Per piece: the RMS distance of its face centres to their (area-weighted) best-fit plane,
    over the square root of its area (0: flat; as find_holes' planarity)."""
    if len(piece) == 0:
        return np.zeros(n)
    c = tri.mean(axis=1)
    w = np.bincount(piece, weights=tri_area, minlength=n)
    mean = np.stack([np.bincount(piece, weights=tri_area * c[:, j], minlength=n) for j in range(3)], 1)
    mean /= np.maximum(w, 1e-30)[:, None]
    d = c - mean[piece]
    cov = np.zeros((n, 3, 3))
    for i in range(3):
        for j in range(3):
            cov[:, i, j] = np.bincount(piece, weights=tri_area * d[:, i] * d[:, j], minlength=n)
    cov /= np.maximum(w, 1e-30)[:, None, None]
    lowest = np.linalg.eigvalsh(cov)[:, 0]
    return np.sqrt(np.maximum(lowest, 0.0)) / np.sqrt(np.maximum(w, 1e-30))


def _centroid(x):
    return [round(float(v), 3) for v in x]


def close_model(model, settings=None, openings=None, views=None, scan=None, stations=None, progress=None,
                before=None):
    """The merged Mesh with its seams bridged and its loops closed; returns (Mesh, inserts, report).

    inserts: [(kind, key, Mesh)]: "seams" (the strips), "close" "small" (every closing below
    SeamsSettings.piece_area, together) and "close" "NN" (each larger closing its own piece);
    vertices are copies of the model's, so each welds back exactly.
    views: a StationViews (station_views.py) of the scan: a closing some station saw through is
    refused. Without views, scan (N, 3) and stations (S, 3) give the older test (a mesh ray cast
    and a scan point within seen_tolerance; without stations a closing needs scan points under it;
    without a scan nothing is refused).
    before: the model's {"boundary_edges", "holes"} (counts) when the caller has them already (the
    merge step does), else they are counted here."""
    from .pipeline import sub_progress

    s = SeamsSettings.parse(settings)
    nat = native.load()
    V0 = model.vertices
    report = dict(settings=s.to_dict())
    if before is None:
        before = {"boundary_edges": topology(model)["boundary_edges"], "holes": len(find_holes(model))}
    report["before"] = {"boundary_edges": int(before["boundary_edges"]), "holes": int(before["holes"])}
    b = nat.bridge_seams(V0, model.faces, gap=s.gap, max_angle=s.max_angle, progress=sub_progress(progress, 0.0, 0.3))
    F1 = np.asarray(b["faces"], np.int32)
    n0 = len(model.faces)
    report["seams"] = {"strips": int(b["strips"]), "faces": int(b["new_faces"]), "flipped_faces": int(b["flipped_faces"]),
                       "bridged_edges": int(b["bridged_edges"]), "refused_crossing": int(b["refused_crossing"]),
                       "area": round(float(np.sum(b["strip_area"])), 4),
                       "median_gap": round(float(np.median(b["strip_gap"])), 4) if len(b["strip_gap"]) else None}
    bridged = Mesh(V0, F1, model.offset, model.colors)
    loops = find_holes(bridged) if len(F1) else []  # the order close_holes' face_hole refers to
    open_loops, keep_open = [], []
    for h in loops:
        name = opening_of(V0[h["loop"]].astype(np.float64), openings)
        if name is not None:
            open_loops.append(dict(edges=h["edges"], perimeter=round(h["perimeter"], 3), reason="opening " + name,
                                   centroid=_centroid(h["centroid"])))
            keep_open.extend(int(v) for v in h["loop"])
        elif h["edges"] > s.close_max_edges:
            open_loops.append(dict(edges=h["edges"], perimeter=round(h["perimeter"], 3), reason="too long",
                                   centroid=_centroid(h["centroid"])))
    V2, F2 = V0, F1
    closings, pieces = [], []
    if s.close_max_edges > 0 and loops:
        r = nat.close_holes(V0, F1, max_edges=int(s.close_max_edges), keep_outer=False, keep_open=keep_open,
                            max_polygon=int(s.max_polygon), progress=sub_progress(progress, 0.3, 0.85))
        V2, F2 = np.asarray(r["vertices"], np.float32), np.asarray(r["faces"], np.int32)
        hole = np.asarray(r["face_hole"], np.int64)
        piece = np.asarray(r["face_piece"], np.int64)
        held = set(keep_open)
        tried = [i for i, h in enumerate(loops) if h["edges"] <= s.close_max_edges and not held.intersection(h["loop"].tolist())]
        V2, F2, hole, piece, fans = _fan_small_loops(V2, F2, F1, loops, sorted(set(tried) - set(hole.tolist())), hole, piece,
                                                     s.fan_max_edges)
        caps = F2[len(F1):]
        tri = V2[caps].astype(np.float64)
        cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        tri_area = 0.5 * np.linalg.norm(cross, axis=1)
        seen = np.zeros(len(caps), bool)
        sample = _sample_faces(piece, s.max_samples)  # a bounded number of faces per piece
        centres = tri[sample].mean(axis=1)
        sampled = np.zeros(len(caps), bool)
        support = through_share = None  # per piece: area share with a scan return on it; rays through it
        if views is not None:  # exact: the kept station rays that meet a face, through it or ending on it
            through, ending = views.pierced(V2, caps, s.seen_tolerance, progress=sub_progress(progress, 0.85, 0.9))
            n_p = int(piece.max()) + 1 if len(piece) else 0
            t_p = np.bincount(piece, weights=through, minlength=n_p)
            e_p = np.bincount(piece, weights=ending, minlength=n_p)
            through_share = np.where(t_p > 0, t_p / np.maximum(t_p + e_p, 1), 0.0)
            on = np.zeros(len(caps), bool)
            on[sample] = views.supported(centres, s.support_tolerance)
            hit = np.zeros(len(caps), bool)
            hit[sample] = True
            support = _piece_share(piece, tri_area, on, hit)
        else:
            scan_index = nat.PointIndex(np.ascontiguousarray(scan, np.float32)) if scan is not None and len(scan) else None
            mesh_index = nat.MeshIndex(V2, F1) if stations is not None and len(stations) else None
            seen[sample] = seen_through(mesh_index, centres, scan_index, stations, s.seen_tolerance)
            sampled[sample] = True
        n_pieces = int(piece.max()) + 1 if len(piece) else 0
        area = np.bincount(piece, weights=tri_area, minlength=n_pieces)
        sampled_area = np.bincount(piece, weights=tri_area * sampled, minlength=n_pieces)
        seen_area = np.bincount(piece, weights=tri_area * (seen & sampled), minlength=n_pieces)
        count = np.bincount(piece, minlength=n_pieces)
        pieces_of = {}
        for h, pc in np.unique(np.stack([hole, piece], axis=1), axis=0).tolist():  # (loop, piece) pairs
            pieces_of.setdefault(h, set()).add(pc)
        by_piece = np.argsort(piece, kind="stable")  # each piece's faces (ascending), not a mask per piece
        piece_ids, piece_start = np.unique(piece[by_piece], return_index=True)
        rows_of = dict(zip(piece_ids.tolist(), np.split(by_piece, piece_start[1:])))
        keep = np.ones(len(caps), bool)
        centre_of = np.zeros((n_pieces, 3))
        np.add.at(centre_of, piece, tri.mean(axis=1) * tri_area[:, None])
        entry_of = {}
        flat = _piece_flatness(piece, tri, tri_area, n_pieces)
        for pc in np.unique(piece):
            faces = rows_of[int(pc)]
            h = loops[int(hole[faces][0])]
            a = float(area[pc])
            if through_share is not None:
                frac = float(through_share[pc])
            else:
                frac = float(seen_area[pc] / sampled_area[pc]) if sampled_area[pc] > 0 else 0.0
            cuts = len(pieces_of[int(hole[faces][0])])
            kind = "fan" if int(pc) in fans else "liepa" if cuts == 1 else "liepa-cut"
            entry = dict(kind=kind, loop_edges=h["edges"], faces=int(count[pc]),
                         area=round(a, 5), seen_fraction=round(frac, 3),
                         centroid=_centroid(centre_of[pc] / a if a > 0 else h["centroid"]))
            if cuts > 1:
                entry["loop_pieces"] = cuts
            entry["flatness"] = round(float(flat[pc]), 4)
            if support is not None:
                entry["support"] = round(float(support[pc]), 3)
            if frac > s.max_seen_fraction:
                keep[faces] = False
                open_loops.append(dict(entry, reason="seen through (an opening, or scanned surface behind it)"))
            elif a > s.max_area:
                keep[faces] = False
                open_loops.append(dict(entry, reason="too large"))
            elif (support is not None and a >= s.free_area and support[pc] < s.min_support
                  and flat[pc] > s.max_flatness):
                keep[faces] = False
                open_loops.append(dict(entry, reason="unsupported (a large curved closing without scan under it)"))
            else:
                closings.append(entry)
                entry_of[int(pc)] = entry
        F2 = np.concatenate([F1, caps[keep]])
        piece = piece[keep]
        large = [int(pc) for pc in entry_of if area[pc] >= s.piece_area]  # each its own piece
        for c in closings:
            c["piece"] = "small"
        for k, pc in enumerate(large):
            entry_of[pc]["piece"] = "%02d" % (k + 1)
        pieces = [("small", np.flatnonzero(~np.isin(piece, large)))] + [
            ("%02d" % (k + 1), np.flatnonzero(piece == pc)) for k, pc in enumerate(large)]
    colors = model.colors
    if colors is not None and len(V2) > len(V0):  # new (fairing) vertices: the nearest original's colour
        idx = np.asarray(nat.PointIndex(V0).nearest(V2[len(V0):])[0])
        colors = np.concatenate([colors, colors[idx]])
    out = drop_degenerate(compact(Mesh(V2, F2, model.offset, colors)))  # slivers on collinear rims
    inserts = []

    def piece(kind, key, faces):
        if len(faces):
            used, inv = np.unique(faces.ravel(), return_inverse=True)
            inserts.append((kind, key, Mesh(V2[used], inv.reshape(-1, 3), model.offset,
                                            None if colors is None else colors[used])))
    piece("seams", "", F1[n0:])
    caps = F2[len(F1):]
    for key, rows in pieces:
        piece("close", key, caps[rows])
    after = topology(out)
    left = find_holes(out) if len(out.faces) else []
    report["closings"] = closings
    report["closed"] = len(closings)
    report["closed_area"] = round(sum(c["area"] for c in closings), 4)
    report["open"] = open_loops
    report["after"] = {"boundary_edges": int(after["boundary_edges"]), "holes": len(left),
                       "nonmanifold_edges": int(after["nonmanifold_edges"])}
    out.report = dict(model.report, seams=report)
    return out, inserts, report
