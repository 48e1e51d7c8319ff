"""Workflow II (paper sections 3.3-3.4) without bpy: component -> mesh -> holes -> one model.

Every function takes and returns plain numpy data in the scene frame (float32 positions local to
a float64 offset, like PointCloud), so the Blender operators, scripts/reconstruct.py and the
benchmarks share one implementation. Inserts (closed holes, plane fills, fitted patches) are
returned as their own Mesh, never merged into the component's mesh, so a user can remove or
redo each one; merge() joins everything at the end.
"""
import time
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from . import native
from .cloud import station_arrays
from .pipeline import check_progress, sub_progress
from .settings import FILL_MODES, HolesSettings, MeshSettings, PatchSettings

@dataclass
class Mesh:
    vertices: np.ndarray                      # (N, 3) float32, local to offset
    faces: np.ndarray                         # (F, 3) int32
    offset: np.ndarray = field(default_factory=lambda: np.zeros(3))  # (3,) float64
    colors: Optional[np.ndarray] = None       # (N, 3) uint8
    report: dict = field(default_factory=dict)

    def __post_init__(self):
        self.vertices = np.ascontiguousarray(np.asarray(self.vertices, dtype=np.float32).reshape(-1, 3))
        self.faces = np.ascontiguousarray(np.asarray(self.faces, dtype=np.int32).reshape(-1, 3))
        self.offset = np.asarray(self.offset, dtype=np.float64).reshape(3).copy()
        if self.colors is not None:
            self.colors = np.ascontiguousarray(np.asarray(self.colors, dtype=np.uint8).reshape(-1, 3))
            if len(self.colors) != len(self.vertices):
                raise ValueError("mesh colours: expected (%d, 3) uint8, got %s"
                                 % (len(self.vertices), self.colors.shape))

    @property
    def empty(self):
        return len(self.faces) == 0

    @classmethod
    def from_cloud(cls, cloud, name="mesh"):
        if cloud.faces is None or len(cloud.faces) == 0:
            raise ValueError("%s: expected a mesh (faces), got a point cloud without faces" % name)
        return cls(cloud.positions, cloud.faces, cloud.offset, cloud.colors)

    def to_cloud(self):
        from .cloud import PointCloud

        return PointCloud(positions=self.vertices, offset=self.offset.copy(), colors=self.colors,
                          faces=self.faces)


def empty_mesh(offset, report=None):
    return Mesh(np.zeros((0, 3), np.float32), np.zeros((0, 3), np.int32), offset,
                np.zeros((0, 3), np.uint8), dict(report or {}))


def _positive(v, where, integer=False, allow_zero=False):
    ok = isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool) and np.isfinite(v)
    ok = ok and (v >= 0 if allow_zero else v > 0) and (not integer or float(v).is_integer())
    if not ok:
        raise ValueError("%s: expected a %s%s number, got %r" % (
            where, "non-negative" if allow_zero else "positive", " whole" if integer else "", v))
    return int(v) if integer else float(v)


# --- meshing ----------------------------------------------------------------------------------

def sample(cloud, settings, progress=None):
    """The sampled PointCloud (with normals, colours) of `cloud` under mesh settings."""
    nat = native.load()
    s = settings
    if s.sampling == "none":
        return cloud
    if s.sampling == "voxel":
        r = nat.voxel_downsample(cloud.positions, s.size, colors=cloud.colors, intensity=cloud.intensity,
                                 normals=cloud.normals)
        from .cloud import PointCloud

        return PointCloud(positions=r["positions"], offset=cloud.offset.copy(), colors=r["colors"],
                          intensity=r["intensity"], normals=r["normals"])
    if s.by == "count":
        idx = nat.poisson_disk_sample(cloud.positions, target_count=min(s.count, len(cloud)), seed=1,
                                      progress=progress)
    else:
        idx = nat.poisson_disk_sample(cloud.positions, radius=s.size, seed=1, progress=progress)
    return cloud.subset(np.asarray(idx))


def mesh_component(cloud, settings=None, progress=None, interior_point=None, smooth_reference=None):
    """Oriented normals -> sampling -> ball pivoting of one component (paper section 3.3).

    With Poisson-disk sampling (a subset of the points) the normals are estimated on the sample
    (at 60 M points normals on every point were 65 % of the meshing time, for the same F-score);
    otherwise on the full cloud. They are oriented to the scanner stations when the points know
    them, else by a minimum spanning tree; the tree's
    sign is then chosen so most normals face `interior_point` (local; e.g. the centre of the
    room: faces look at the visitor), since its seed (+z at the highest point) faces out of a
    vaulted interior. Returns a Mesh whose vertices are sampled points with their scan colours.
    smooth_reference: the scan points the smoothing projects onto (default: `cloud`), for a cloud
    that is already a sample (sampling "none"; the tiles of outofcore_tiles).
    """
    from .defaults import resolve_mesh

    s = MeshSettings.parse(settings)
    nat = native.load()
    n = len(cloud)
    if n < 3:
        raise ValueError("mesh: the component has %d points; at least 3 are needed" % n)
    if not np.all(np.isfinite(cloud.positions)):
        raise ValueError("mesh: the component's positions contain NaN or inf")
    if float(np.ptp(cloud.positions, axis=0).max()) == 0.0:
        raise ValueError("mesh: all %d points of the component coincide: there is no surface to mesh" % n)
    s, derived = resolve_mesh(cloud, s)  # size 0: from the measured spacing (defaults.py)
    report = dict(points_in=n, settings=s.to_dict(), derived=derived)
    times = {}
    # Poisson-disk sampling keeps a subset of the points (with their stations): estimate the
    # normals on that subset only. At 60 M points normals on every point were 65 % of the
    # meshing time; on the 1 cm sample they cost 27x less for the same F-score (docs/benchmarks.md).
    presampled = s.sampling == "poisson" and (cloud.normals is None or len(cloud.normals) != n)
    full = cloud if smooth_reference is None else smooth_reference  # the scan points: the smoothing's reference
    if presampled:
        t0 = time.perf_counter()
        cloud = sample(cloud, s, progress=sub_progress(progress, 0.0, 0.1))
        times["sampling"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    if len(cloud) < 3:
        raise ValueError("mesh: sampling left %d points (size %g m is too large for this component?)"
                         % (len(cloud), s.size))
    if cloud.normals is None or len(cloud.normals) != len(cloud):
        stations = station_arrays(cloud)
        k = min(s.normals_k, len(cloud) - 1)
        normals = nat.estimate_normals(
            cloud.positions, k=k, station=None if stations is None else stations[0],
            station_positions=None if stations is None else stations[1],
            orientation="stations" if stations is not None else "mst",
            progress=sub_progress(progress, 0.1 if presampled else 0.0, 0.35))
        report["orientation"] = "stations" if stations is not None else "mst"
        if stations is None and interior_point is not None:
            towards = np.asarray(interior_point, dtype=np.float64).reshape(3) - cloud.positions
            if np.mean(np.einsum("ij,ij->i", normals, towards) > 0) < 0.5:
                normals = -np.asarray(normals)
                report["orientation"] = "mst, flipped towards the interior"
        from dataclasses import replace

        cloud = replace(cloud, normals=np.asarray(normals, dtype=np.float32))
    else:
        report["orientation"] = "given"
    times["normals"] = time.perf_counter() - t0
    check_progress(progress, 0.35)
    if presampled:
        sampled = cloud
    else:
        t0 = time.perf_counter()
        sampled = sample(cloud, s, progress=sub_progress(progress, 0.35, 0.45))
        times["sampling"] = time.perf_counter() - t0
    report["points_sampled"] = len(sampled)
    if len(sampled) < 3:
        raise ValueError("mesh: sampling left %d points (size %g m is too large for this component?)"
                         % (len(sampled), s.size))
    check_progress(progress, 0.45)
    if s.smooth:  # range noise off the sampled points: robust MLS against the full cloud
        t0 = time.perf_counter()
        sm = nat.mls_project(full.positions, sampled.positions, max_radius=s.smooth_radius,
                             progress=sub_progress(progress, 0.45, 0.5))
        from dataclasses import replace

        sampled = replace(sampled, positions=sm["positions"])
        report["smoothed_points"], report["smooth_mean_shift"] = int(sm["moved"]), float(sm["mean_shift"])
        times["smooth"] = time.perf_counter() - t0
    check_progress(progress, 0.5)
    if s.method == "poisson":
        return poisson_mesh(sampled, s, report, times, sub_progress(progress, 0.5, 1.0))
    if s.method == "auto":
        from .mesh_choice import mesh_auto

        return mesh_auto(full, sampled, s, report, times, ball_pivoting_mesh, poisson_mesh, support_unit(sampled, s),
                         progress=sub_progress(progress, 0.5, 1.0))
    return ball_pivoting_mesh(sampled, s, report, times, sub_progress(progress, 0.5, 1.0))


def ball_pivoting_mesh(sampled, s, report, times, progress=None):
    """The ball-pivoting Mesh of the oriented, sampled points of a component (its vertices are
    sampled points with their scan colours)."""
    nat = native.load()
    t0 = time.perf_counter()
    r = nat.ball_pivoting(sampled.positions, sampled.normals, radii=s.radii, min_component=s.min_component,
                          progress=progress)
    times["ball_pivoting"] = time.perf_counter() - t0
    bp = r["report"]
    mesh = Mesh(sampled.positions, r["faces"], sampled.offset, sampled.colors)
    mesh = compact(mesh)  # points the balls never touched are not mesh vertices
    report.update(faces=len(mesh.faces), vertices=len(mesh.vertices), mean_spacing=float(bp["mean_spacing"]),
                  radii_abs=[float(x) for x in bp["radii"]], faces_per_pass=[int(x) for x in bp["faces_per_pass"]],
                  boundary_edges=int(bp["boundary_edges"]), message=bp["message"],
                  time_s={k: round(v, 3) for k, v in times.items()})
    report["nonmanifold_edges"] = topology(mesh)["nonmanifold_edges"] if len(mesh.faces) else 0
    mesh.report = report
    return mesh


def poisson_mesh(sampled, s, report, times, progress=None):
    """The screened Poisson Mesh (native screened_poisson, Kazhdan & Hoppe 2013) of the oriented,
    sampled points of a component: watertight, edge-manifold, coloured from the nearest points."""
    get = lambda k: getattr(s, k)  # noqa: E731
    t0 = time.perf_counter()
    depth = int(get("poisson_depth"))
    support = float(getattr(s, "poisson_support", 0.0)) * support_unit(sampled, s)
    r = native.load().screened_poisson(sampled.positions, sampled.normals, colors=sampled.colors,
                                       depth=depth or 8, spacing=0.0 if depth else float(get("size")),
                                       trim_quantile=float(get("poisson_trim")), trim_distance=support,
                                       progress=progress)
    times["screened_poisson"] = time.perf_counter() - t0
    rep = r["report"]
    mesh = Mesh(r["vertices"], r["faces"], sampled.offset, r["colors"])
    report.update(faces=len(mesh.faces), vertices=len(mesh.vertices), method="poisson",
                  poisson=dict({k: rep[k] for k in ("depth", "cell", "iso_value", "samples", "trimmed_vertices",
                                                    "trim_threshold", "trimmed_by_distance")}, support_m=support),
                  time_s={k: round(v, 3) for k, v in times.items()})
    topo = topology(mesh) if len(mesh.faces) else {"boundary_edges": 0, "nonmanifold_edges": 0}
    report["boundary_edges"] = int(topo["boundary_edges"])
    report["nonmanifold_edges"] = int(topo["nonmanifold_edges"])
    report["message"] = ""
    mesh.report = report
    return mesh


def support_unit(sampled, s):
    """The length poisson_support multiplies: the sampling size (Poisson-disk radius, voxel edge),
    but at least twice the sampled points' mean spacing, so the kept surface stays one sheet
    between neighbouring samples of a scan sparser than the sampling size (a smaller support
    leaves a disk around each sample: it scores well and looks like confetti)."""
    spacing = 2.0 * float(native.load().mean_spacing(sampled.positions, k=1))
    if s.sampling != "none" and s.by == "radius":
        return max(float(s.size), spacing)
    return spacing


def compact(mesh):
    """The mesh without vertices no face uses (colours follow)."""
    if len(mesh.vertices) == 0:
        return mesh
    used = np.zeros(len(mesh.vertices), dtype=bool)
    used[mesh.faces.ravel()] = True
    if used.all():
        return mesh
    remap = np.cumsum(used, dtype=np.int64) - 1
    return Mesh(mesh.vertices[used], remap[mesh.faces].astype(np.int32), mesh.offset,
                None if mesh.colors is None else mesh.colors[used], dict(mesh.report))


def zero_area_faces(mesh):
    """How many triangles of `mesh` have no area (what drop_degenerate removes; report key)."""
    return int(np.count_nonzero(native.load().zero_area_mask(mesh.vertices, mesh.faces)))


def drop_degenerate(mesh, passes=4):
    """The mesh without zero-area triangles, which viewers and Open3D's distance queries trip on.

    A zero-area triangle (a, b, o) with o on its longest edge ab is removed by flipping ab with
    the neighbouring triangle (b, a, d) into (a, d, o) and (d, b, o): the surface and its topology
    stay, only the sliver goes. On the boundary (no neighbour) or with repeated vertices the
    triangle is dropped (it covers nothing). Slivers a flip cannot remove (the edge it would make
    exists already) go by collapsing their middle vertex onto the nearer end where the link
    condition holds; the last few (on coincident vertices) are dropped. Native (mesh_degenerate.h):
    one parallel pass over the faces per round, the fixes in face order. Report key
    `degenerate_faces_fixed`."""
    r = native.load().drop_degenerate(mesh.vertices, mesh.faces, passes=int(passes))
    out = compact(Mesh(mesh.vertices, r["faces"], mesh.offset, mesh.colors, dict(mesh.report)))
    out.report["degenerate_faces_fixed"] = int(r["fixed"])
    return out


def topology(mesh):
    """Native mesh_topology: boundary_edges, nonmanifold_edges, components, area, ..."""
    return dict(native.load().mesh_topology(mesh.vertices, mesh.faces))


# --- holes ------------------------------------------------------------------------------------

def _require_mesh(mesh, what):
    if mesh is None or len(mesh.faces) == 0:
        raise ValueError("%s: the mesh is empty (reconstruct the component first)" % what)


def find_holes(mesh, max_small_edges=HolesSettings.default("small_max_edges"),
               max_planarity=HolesSettings.default("planar_max")):
    """Boundary loops of `mesh`, longest first, with size and class (small/planar/curved/outer)."""
    _require_mesh(mesh, "find holes")
    holes = native.load().find_holes(mesh.vertices, mesh.faces, max_small_edges=int(max_small_edges),
                                     max_planarity=float(max_planarity))
    out = []
    for h in holes:
        loop = np.asarray(h["loop"], dtype=np.int64)
        centroid = np.asarray(h["centroid"], dtype=np.float64)
        radius = float(np.linalg.norm(mesh.vertices[loop] - centroid, axis=1).max()) if len(loop) else 0.0
        out.append(dict(loop=loop, edges=int(h["edges"]), perimeter=float(h["perimeter"]), area=float(h["area"]),
                        planarity=float(h["planarity"]), kind=str(h["kind"]), centroid=centroid,
                        normal=np.asarray(h["normal"], dtype=np.float64), radius=radius))
    return out


def _insert(vertices, faces, base, offset, colors, report):
    """The sub-mesh of (vertices, faces) made of faces[base:]: its own vertices, re-indexed."""
    new_faces = np.asarray(faces, dtype=np.int64)[base:]
    if len(new_faces) == 0:
        return empty_mesh(offset, report)
    used, inverse = np.unique(new_faces.ravel(), return_inverse=True)
    return Mesh(np.asarray(vertices)[used], inverse.reshape(-1, 3).astype(np.int32), offset,
                None if colors is None else np.asarray(colors)[used], report)


def close_small_holes(mesh, max_edges=HolesSettings.default("close_max_edges"), progress=None):
    """Closes the holes of at most `max_edges` edges (Liepa 2003); returns the INSERT only.

    The insert carries copies of the loop vertices it uses, so merge() welds it back exactly.
    """
    _require_mesh(mesh, "close small holes")
    max_edges = _positive(max_edges, "max_edges", integer=True)
    nat = native.load()
    r = nat.close_holes(mesh.vertices, mesh.faces, max_edges=max_edges, progress=progress)
    V = np.asarray(r["vertices"], dtype=np.float32)
    colors = None
    if mesh.colors is not None:
        colors = mesh.colors
        extra = len(V) - len(mesh.vertices)
        if extra:  # fairing vertices: the colour of the nearest original vertex
            idx = np.asarray(nat.PointIndex(mesh.vertices).nearest(V[len(mesh.vertices):])[0])
            colors = np.concatenate([colors, colors[idx]])
    report = dict(closed=int(r["closed"]), skipped=int(r["skipped"]), new_vertices=int(r["new_vertices"]),
                  new_faces=int(r["new_faces"]), max_edges=max_edges)
    return _insert(V, r["faces"], len(mesh.faces), mesh.offset, colors, report)


def box_faces(cloud, near_distance=0.0):
    """The six faces of the component's oriented bounding box (paper Fig. 9).

    Each: index, corners (4, 3) local (counter-clockwise from outside), centre, outward normal,
    points_near (component points within near_distance of the face plane; 0 = 2 % of the
    box diagonal, as planar_fill's auto choice uses).
    """
    if len(cloud) < 3:
        raise ValueError("box faces: the component has %d points; at least 3 are needed" % len(cloud))
    box = native.load().oriented_bounding_box(cloud.positions)
    diag = 2.0 * float(np.linalg.norm(box["half_extents"]))
    near = float(near_distance) or 0.02 * diag
    P = cloud.positions.astype(np.float64)
    out = []
    for i, f in enumerate(box["faces"]):
        normal = np.asarray(f["normal"], dtype=np.float64)
        centre = np.asarray(f["centre"], dtype=np.float64)
        dist = np.abs((P - centre) @ normal)
        out.append(dict(index=i, corners=np.asarray(f["corners"], dtype=np.float64), centre=centre,
                        normal=normal, points_near=int((dist <= near).sum())))
    return out


def fill_from_plane(cloud, mesh, face="auto", mode="holes", progress=None, stations=None):
    """Planar missing region from a bounding-box face (paper Fig. 9; native planar_fill).

    face: "auto" or 0..5; mode "holes" (only where the mesh has no surface) or "hull" (the
    paper). stations: (S, 3) scanner positions in the cloud's local frame; None = the stations
    of `cloud`'s points (none known: no visibility test). With stations, an insert never hides
    scanned surface: a cell that a station saw the mesh through (its ray meets the mesh behind
    the plane) is trimmed, and "auto" is the best-supported face (most points near) whose
    insert would not hide scanned surface; the report's face_verdicts say why each face was
    taken or rejected. Without stations "auto" is the face with most points near.
    Returns the coloured INSERT (empty when every face would hide scanned surface).
    """
    _require_mesh(mesh, "fill from plane")
    if face == "auto" or face == -1:
        face_index = -1
    elif isinstance(face, (int, np.integer)) and not isinstance(face, bool) and 0 <= face <= 5:
        face_index = int(face)
    else:
        raise ValueError("fill from plane: face must be 'auto' or 0..5, got %r" % (face,))
    if mode not in FILL_MODES:
        raise ValueError("fill from plane: mode must be 'holes' or 'hull', got %r" % (mode,))
    if len(cloud) < 3:
        raise ValueError("fill from plane: the component has %d points" % len(cloud))
    if not np.allclose(cloud.offset, mesh.offset):
        raise ValueError("fill from plane: the points and the mesh have different offsets")
    if stations is None:
        stations = station_positions(cloud)
    elif len(stations):
        stations = np.ascontiguousarray(stations, dtype=np.float32).reshape(-1, 3)
    # The insert's grid, coverage and colour radii follow the MESH's spacing, not the scan's:
    # planar_fill's default (the mean spacing of `cloud`) is ~1 mm on a dense scan, which makes
    # a grid of up to 4e6 cells and a colour-diffusion solve over millions of vertices (measured:
    # no result after 30 min on one wall-shelf component of the 10 M-point chapel).
    spacing = float(mesh.report.get("mean_spacing") or 0.0)
    if not spacing > 0:
        spacing = float(native.load().mean_spacing(mesh.vertices))
    r = native.load().planar_fill(cloud.positions, cloud.colors, mesh.vertices, mesh.faces, face=face_index,
                                  mode=mode, spacing=spacing, progress=progress,
                                  stations=stations if stations is not None and len(stations) else None)
    report = dict(face=int(r["face"]), mode=mode, face_counts=[int(x) for x in r["face_counts"]],
                  icp_rmse=float(r["icp_rmse"]), near_points=int(r["near_points"]),
                  projected_points=int(r["projected_points"]), hull_vertices=int(r["hull_vertices"]),
                  inserted_vertices=int(len(r["vertices"])), inserted_faces=int(len(r["faces"])),
                  diffused_vertices=int(r["diffused_vertices"]), csrbf_constraints=int(r["csrbf_constraints"]),
                  plane_point=np.asarray(r["plane_point"]).tolist(), plane_normal=np.asarray(r["plane_normal"]).tolist())
    for key in ("stations", "face_open_cells", "face_hiding_cells", "face_verdicts", "hiding_cells",
                "trimmed_cells", "trimmed_area", "reason"):  # the visibility test (planar_fill.h)
        report[key] = r[key]
    colors = r["colors"]
    if colors is None or len(colors) != len(r["vertices"]):
        colors = None
    return Mesh(r["vertices"], r["faces"], mesh.offset, colors, report)


def station_positions(cloud):
    """(S, 3) float32 local positions of the stations that scanned `cloud`'s points, or None."""
    stations = station_arrays(cloud)
    if stations is None:
        return None
    return np.ascontiguousarray(stations[1][np.unique(stations[0])], dtype=np.float32)


def _p95(g):
    g = np.asarray(g, dtype=np.float64)
    g = g[np.isfinite(g)]
    return float(np.percentile(g, 95)) if len(g) else None


def fit_patch(patch, mesh, support=PatchSettings.default("support"), rim_distance=PatchSettings.default("rim_distance"),
              icp_distance=PatchSettings.default("icp_distance"), icp_trim=PatchSettings.default("icp_trim"),
              rigid=True, progress=None):
    """A user-made patch over a curved hole: trimmed ICP onto the mesh, then CSRBF (Figs. 10-11).

    The keyword names and defaults are PatchSettings'."""
    _require_mesh(patch, "fit patch (the patch)")
    _require_mesh(mesh, "fit patch (the mesh)")
    support = _positive(support, "support", allow_zero=True)  # 0: 3 x the patch's mean edge length
    rim_distance = _positive(rim_distance, "rim_distance")
    offset_shift = (patch.offset - mesh.offset).astype(np.float32)  # patch into the mesh's frame
    PV = patch.vertices + offset_shift
    r = native.load().fit_patch(PV, patch.faces, mesh.vertices, mesh.faces, icp_distance=float(icp_distance),
                                icp_trim=float(icp_trim), support=support, rim_distance=rim_distance, rigid=bool(rigid),
                                progress=progress)
    m = np.asarray(r["transform"], dtype=np.float64)
    angle = float(np.degrees(np.arccos(np.clip((np.trace(m[:3, :3]) - 1) / 2, -1, 1))))
    report = dict(rotation_deg=angle, translation=m[:3, 3].tolist(), icp_rmse=float(r["icp"]["rmse"]),
                  icp_iterations=int(r["icp"]["iterations"]), constraints=int(r["constraints"]),
                  gap_p95_rigid=_p95(r["gap_rigid"]), gap_p95_after=_p95(r["gap_after"]))
    colors = patch.colors
    if colors is None and mesh.colors is not None:  # a plain user patch takes the scan's colours
        idx = np.asarray(native.load().PointIndex(mesh.vertices).nearest(np.asarray(r["vertices"], np.float32))[0])
        colors = mesh.colors[idx]
    return Mesh(r["vertices"], patch.faces, mesh.offset, colors, report)


# --- finish -----------------------------------------------------------------------------------

def merge(meshes, weld_distance=0.0, progress=None):
    """One model of the component meshes and their inserts, welded along their seams.

    Boundary vertices of different pieces within `weld_distance` (0 = half the median boundary
    edge) are merged, closest first, never making an edge or a vertex non-manifold (native
    weld_pieces); faces two pieces both carry are kept once. Colours are kept when every piece
    has them. Empty pieces are skipped.
    """
    pieces = [m for m in meshes if m is not None and len(m.faces)]
    if not pieces:
        raise ValueError("merge: no mesh to merge (reconstruct the components first)")
    offset = pieces[0].offset
    weld_distance = _positive(weld_distance, "weld_distance", allow_zero=True)
    V, F, C, piece = [], [], [], []
    base = 0
    for i, m in enumerate(pieces):
        V.append(m.vertices + (m.offset - offset).astype(np.float32))  # pieces share one frame
        F.append(m.faces.astype(np.int64) + base)
        C.append(m.colors)
        piece.append(np.full(len(m.vertices), i, dtype=np.int32))
        base += len(m.vertices)
    V, F, piece = np.concatenate(V), np.concatenate(F).astype(np.int32), np.concatenate(piece)
    r = native.load().weld_pieces(V, F, piece, distance=weld_distance, progress=progress)
    colors = None
    if all(c is not None for c in C):
        colors = np.zeros((len(r["vertices"]), 3), dtype=np.uint8)
        vmap = np.asarray(r["vertex_map"])
        colors[vmap[::-1]] = np.concatenate(C)[::-1]  # a welded vertex keeps its first member's colour
    merged = drop_degenerate(compact(Mesh(r["vertices"], r["faces"], offset, colors)))
    topo = topology(merged)
    merged.report = dict(pieces=len(pieces), vertices=len(merged.vertices), faces=len(merged.faces),
                         weld_distance=float(r["distance"]), welded_vertices=int(r["welded_vertices"]),
                         rejected_welds=int(r["rejected_welds"]), removed_faces=int(r["removed_faces"]),
                         boundary_edges=int(topo["boundary_edges"]), nonmanifold_edges=int(topo["nonmanifold_edges"]),
                         components=int(topo["components"]), area=float(topo["area"]))
    return merged


def simplify(mesh, target_faces, max_error=0.0, progress=None):
    """The mesh reduced to at most `target_faces` triangles for the web (quadric edge collapse,
    native simplify_mesh on meshoptimizer). The kept vertices are input vertices, so their
    colours carry over; boundary vertices slide only along their boundary. Triangles the
    collapses fold or stack three to an edge are dropped (report `nonmanifold_faces_dropped`),
    which opens a few small holes. `max_error` (metres, 0 = no limit) stops earlier, at that
    quadric (vertex-to-plane) error: a guide, not a bound on the surface distance."""
    if mesh is None or len(mesh.faces) == 0:
        raise ValueError("simplify: the model has no triangles (merge the components first)")
    target = _positive(target_faces, "simplify: target triangles", integer=True)
    max_error = _positive(max_error, "simplify: max_error", allow_zero=True)
    r = native.load().simplify_mesh(mesh.vertices, mesh.faces, target_faces=target, max_error=max_error,
                                    progress=progress)
    if len(r["faces"]) == 0:
        raise ValueError("simplify: %d triangles is too few for this model (%d triangles): nothing is left"
                         % (target, len(mesh.faces)))
    vmap = np.asarray(r["vertex_map"])
    colors = None if mesh.colors is None else mesh.colors[vmap]
    out = drop_degenerate(Mesh(r["vertices"], r["faces"], mesh.offset.copy(), colors))
    out.report = dict(faces_in=len(mesh.faces), faces=len(out.faces), vertices=len(out.vertices),
                      ratio=len(out.faces) / len(mesh.faces), error=float(r["error"]),
                      reached_target=bool(r["reached_target"]),
                      nonmanifold_faces_dropped=int(r["nonmanifold_faces_dropped"]))
    return out
