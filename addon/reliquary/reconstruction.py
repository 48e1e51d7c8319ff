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
from .pipeline import check_progress, sub_progress

SAMPLINGS = ("poisson", "voxel", "none")
SAMPLING_BY = ("radius", "count")
FILL_MODES = ("holes", "hull")

DEFAULT_MESH_SETTINGS = {
    "sampling": "poisson",   # "poisson" | "voxel" | "none"
    "by": "radius",          # "radius": size is the Poisson radius / voxel edge; "count": target points
    "size": 0.01,            # metres
    "count": 200000,         # target point count when by == "count"
    "normals_k": 16,         # neighbours for PCA normals
    "radii": [2.0, 4.0],     # ball radii, multiples of the sampled cloud's mean spacing r
    "min_component": 100,    # drop mesh pieces with fewer faces (0 keeps all)
    "smooth": True,          # project the sampled points onto the full cloud's robust MLS surface
    "smooth_radius": 0.04,   # metres: only scan points this close count (fewer than 10: the point
                             # stays), so a scan too sparse for its detail is not flattened
    "method": "ball_pivoting",  # "ball_pivoting" | "poisson" (screened Poisson, mesh_poisson.py)
    "poisson_depth": 0,      # octree depth; 0: the finest cell is `size`
    "poisson_trim": 0.0,     # density quantile of the vertices removed (0 keeps the closed surface)
}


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


# --- settings ---------------------------------------------------------------------------------

def _positive(v, where, integer=False, allow_zero=False):
    ok = isinstance(v, (int, float)) and not isinstance(v, bool) and np.isfinite(v)
    ok = ok and (v >= 0 if allow_zero else v > 0) and (not integer or float(v).is_integer())
    if not ok:
        raise ValueError("%s: expected a %s%s number, got %r" % (
            where, "non-negative" if allow_zero else "positive", " whole" if integer else "", v))
    return int(v) if integer else float(v)


def parse_radii(text, where="radii"):
    """Radii typed as text ("2,4", "1.5; 3 6") -> a list of floats (ValueError names `where`)."""
    try:
        return [float(v) for v in str(text).replace(";", ",").replace(" ", ",").split(",") if v]
    except ValueError:
        raise ValueError("%s: expected comma-separated multiples of r like 2,4, got %r" % (where, text)) from None


def mesh_settings(settings=None, where="mesh"):
    """DEFAULT_MESH_SETTINGS with `settings` on top, validated (ValueError names the key)."""
    s = dict(DEFAULT_MESH_SETTINGS)
    settings = settings or {}
    if not isinstance(settings, dict):
        raise ValueError("%s: expected an object, got %r" % (where, settings))
    unknown = set(settings) - set(s)
    if unknown:
        raise ValueError("%s: unknown key(s) %s (known: %s)" % (where, ", ".join(sorted(unknown)), ", ".join(s)))
    s.update(settings)
    if s["sampling"] not in SAMPLINGS:
        raise ValueError("%s.sampling: expected one of %s, got %r" % (where, ", ".join(SAMPLINGS), s["sampling"]))
    if s["by"] not in SAMPLING_BY:
        raise ValueError("%s.by: expected 'radius' or 'count', got %r" % (where, s["by"]))
    if s["sampling"] == "voxel" and s["by"] == "count":
        raise ValueError("%s: voxel sampling is by size; use by 'radius' or Poisson sampling for a count" % where)
    s["size"] = _positive(s["size"], where + ".size")
    s["count"] = _positive(s["count"], where + ".count", integer=True)
    s["normals_k"] = _positive(s["normals_k"], where + ".normals_k", integer=True)
    if s["normals_k"] < 3 or s["normals_k"] > 256:
        raise ValueError("%s.normals_k: expected 3..256 neighbours, got %d" % (where, s["normals_k"]))
    s["min_component"] = _positive(s["min_component"], where + ".min_component", integer=True, allow_zero=True)
    if not isinstance(s["smooth"], bool):
        raise ValueError("%s.smooth: expected true or false, got %r" % (where, s["smooth"]))
    s["smooth_radius"] = _positive(s["smooth_radius"], where + ".smooth_radius")
    if not 1e-4 <= s["smooth_radius"] <= 10.0:  # the range of the Blender property
        raise ValueError("%s.smooth_radius: expected 0.0001..10 m, got %g" % (where, s["smooth_radius"]))
    radii = parse_radii(s["radii"], where + ".radii") if isinstance(s["radii"], str) else s["radii"]
    if not isinstance(radii, (list, tuple)) or not radii:
        raise ValueError("%s.radii: expected a non-empty list of multiples of r, got %r" % (where, s["radii"]))
    radii = [_positive(r, "%s.radii[%d]" % (where, i)) for i, r in enumerate(radii)]
    if any(b <= a for a, b in zip(radii, radii[1:])):
        raise ValueError("%s.radii: expected increasing radii, got %s" % (where, radii))
    if radii[-1] > 100:
        raise ValueError("%s.radii: %g r is absurd (at most 100 r)" % (where, radii[-1]))
    s["radii"] = radii
    from .mesh_poisson import check_poisson_settings

    check_poisson_settings(s, where)
    return s


DEFAULT_HOLES_SETTINGS = {
    "close_max_edges": 60,   # close holes of at most this many edges (0: do not close)
    "fill": [],              # plane fills: [{"face": "auto" | 0..5, "mode": "holes" | "hull"}]
    "patches": [],           # user patches: [{"path": "patch.ply", "support": 0.1}]
}
DEFAULT_FINISH_SETTINGS = {
    "weld": 0.0,             # weld distance in metres (0: automatic)
    "simplify_faces": 0,     # target triangle count for the web model (0: no decimation)
    "camera": True,          # add a walkthrough camera
    "truth": None,           # optional ground-truth mesh (for the evaluator)
    "tau": 0.01,             # evaluator distance threshold, metres
}


def _known(settings, defaults, where):
    if settings is None:
        settings = {}
    if not isinstance(settings, dict):
        raise ValueError("%s: expected an object, got %r" % (where, settings))
    unknown = set(settings) - set(defaults)
    if unknown:
        raise ValueError("%s: unknown key(s) %s (known: %s)" % (where, ", ".join(sorted(unknown)), ", ".join(defaults)))
    out = {k: (list(v) if isinstance(v, list) else v) for k, v in defaults.items()}
    out.update(settings)
    return out


def holes_settings(settings=None, where="holes"):
    """DEFAULT_HOLES_SETTINGS with `settings` on top, validated."""
    s = _known(settings, DEFAULT_HOLES_SETTINGS, where)
    s["close_max_edges"] = _positive(s["close_max_edges"], where + ".close_max_edges", integer=True, allow_zero=True)
    if not isinstance(s["fill"], list):
        raise ValueError("%s.fill: expected a list of plane fills, got %r" % (where, s["fill"]))
    fills = []
    for i, f in enumerate(s["fill"]):
        w = "%s.fill[%d]" % (where, i)
        f = _known(f, {"face": "auto", "mode": "holes"}, w)
        face = f["face"]
        if not (face == "auto" or (isinstance(face, int) and not isinstance(face, bool) and 0 <= face <= 5)):
            raise ValueError("%s.face: expected 'auto' or 0..5, got %r" % (w, face))
        if f["mode"] not in FILL_MODES:
            raise ValueError("%s.mode: expected 'holes' or 'hull', got %r" % (w, f["mode"]))
        fills.append(f)
    s["fill"] = fills
    if not isinstance(s["patches"], list):
        raise ValueError("%s.patches: expected a list of patches, got %r" % (where, s["patches"]))
    patches = []
    for i, p in enumerate(s["patches"]):
        w = "%s.patches[%d]" % (where, i)
        p = _known(p, {"path": None, "support": 0.1}, w)
        if not isinstance(p["path"], str) or not p["path"]:
            raise ValueError("%s.path: expected the path of a patch mesh, got %r" % (w, p["path"]))
        p["support"] = _positive(p["support"], w + ".support")
        patches.append(p)
    s["patches"] = patches
    return s


def finish_settings(settings=None, where="finish"):
    """DEFAULT_FINISH_SETTINGS with `settings` on top, validated."""
    s = _known(settings, DEFAULT_FINISH_SETTINGS, where)
    s["weld"] = _positive(s["weld"], where + ".weld", allow_zero=True)
    s["simplify_faces"] = _positive(s["simplify_faces"], where + ".simplify_faces", integer=True, allow_zero=True)
    if not isinstance(s["camera"], bool):
        raise ValueError("%s.camera: expected true or false, got %r" % (where, s["camera"]))
    if s["truth"] is not None and (not isinstance(s["truth"], str) or not s["truth"]):
        raise ValueError("%s.truth: expected the path of a ground-truth mesh, got %r" % (where, s["truth"]))
    s["tau"] = _positive(s["tau"], where + ".tau")
    return s


# --- meshing ----------------------------------------------------------------------------------

def _station_arrays(cloud):
    """(station (N,) int32, station positions (S, 3) float32 local) or None (see commands.normals)."""
    from .commands.normals import station_arrays

    return station_arrays(cloud)


def sample(cloud, settings, progress=None):
    """The sampled PointCloud (with normals, colours) of `cloud` under mesh settings."""
    nat = native.load()
    s = settings
    if s["sampling"] == "none":
        return cloud
    if s["sampling"] == "voxel":
        r = nat.voxel_downsample(cloud.positions, s["size"], colors=cloud.colors, intensity=cloud.intensity,
                                 normals=cloud.normals)
        from .cloud import PointCloud

        return PointCloud(positions=r["positions"], offset=cloud.offset.copy(), colors=r["colors"],
                          intensity=r["intensity"], normals=r["normals"])
    if s["by"] == "count":
        idx = nat.poisson_disk_sample(cloud.positions, target_count=min(s["count"], len(cloud)), seed=1,
                                      progress=progress)
    else:
        idx = nat.poisson_disk_sample(cloud.positions, radius=s["size"], seed=1, progress=progress)
    return cloud.subset(np.asarray(idx))


def mesh_component(cloud, settings=None, progress=None, interior_point=None):
    """Oriented normals -> sampling -> ball pivoting of one component (paper section 3.3).

    With Poisson-disk sampling (a subset of the points) the normals are estimated on the sample
    (at 60 M points normals on every point were 65 % of the meshing time, for the same F-score);
    otherwise on the full cloud. They are oriented to the scanner stations when the points know
    them, else by a minimum spanning tree; the tree's
    sign is then chosen so most normals face `interior_point` (local; e.g. the centre of the
    room: faces look at the visitor), since its seed (+z at the highest point) faces out of a
    vaulted interior. Returns a Mesh whose vertices are sampled points with their scan colours.
    """
    s = mesh_settings(settings)
    nat = native.load()
    n = len(cloud)
    if n < 3:
        raise ValueError("mesh: the component has %d points; at least 3 are needed" % n)
    if not np.all(np.isfinite(cloud.positions)):
        raise ValueError("mesh: the component's positions contain NaN or inf")
    if float(np.ptp(cloud.positions, axis=0).max()) == 0.0:
        raise ValueError("mesh: all %d points of the component coincide: there is no surface to mesh" % n)
    report = dict(points_in=n, settings=s)
    times = {}
    # Poisson-disk sampling keeps a subset of the points (with their stations): estimate the
    # normals on that subset only. At 60 M points normals on every point were 65 % of the
    # meshing time; on the 1 cm sample they cost 27x less for the same F-score (docs/benchmarks.md).
    presampled = s["sampling"] == "poisson" and (cloud.normals is None or len(cloud.normals) != n)
    full = cloud  # the scan points: the reference of the smoothing
    if presampled:
        t0 = time.perf_counter()
        cloud = sample(cloud, s, progress=sub_progress(progress, 0.0, 0.1))
        times["sampling"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    if len(cloud) < 3:
        raise ValueError("mesh: sampling left %d points (size %g m is too large for this component?)"
                         % (len(cloud), s["size"]))
    if cloud.normals is None or len(cloud.normals) != len(cloud):
        stations = _station_arrays(cloud)
        k = min(s["normals_k"], len(cloud) - 1)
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
                         % (len(sampled), s["size"]))
    check_progress(progress, 0.45)
    if s["smooth"]:  # range noise off the sampled points: robust MLS against the full cloud
        t0 = time.perf_counter()
        sm = nat.mls_project(full.positions, sampled.positions, max_radius=s["smooth_radius"],
                             progress=sub_progress(progress, 0.45, 0.5))
        from dataclasses import replace

        sampled = replace(sampled, positions=sm["positions"])
        report["smoothed_points"], report["smooth_mean_shift"] = int(sm["moved"]), float(sm["mean_shift"])
        times["smooth"] = time.perf_counter() - t0
    check_progress(progress, 0.5)
    if s["method"] == "poisson":
        from .mesh_poisson import poisson_mesh

        return poisson_mesh(sampled, s, report, times, sub_progress(progress, 0.5, 1.0))
    t0 = time.perf_counter()
    r = nat.ball_pivoting(sampled.positions, sampled.normals, radii=s["radii"], min_component=s["min_component"],
                          progress=sub_progress(progress, 0.5, 1.0))
    times["ball_pivoting"] = time.perf_counter() - t0
    bp = r["report"]
    mesh = Mesh(sampled.positions, r["faces"], cloud.offset, sampled.colors)
    mesh = compact(mesh)  # points the balls never touched are not mesh vertices
    report.update(faces=len(mesh.faces), vertices=len(mesh.vertices), mean_spacing=float(bp["mean_spacing"]),
                  radii_abs=[float(x) for x in bp["radii"]], faces_per_pass=[int(x) for x in bp["faces_per_pass"]],
                  boundary_edges=int(bp["boundary_edges"]), message=bp["message"],
                  time_s={k: round(v, 3) for k, v in times.items()})
    report["nonmanifold_edges"] = topology(mesh)["nonmanifold_edges"] if len(mesh.faces) else 0
    mesh.report = report
    return mesh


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


def topology(mesh):
    """Native mesh_topology: boundary_edges, nonmanifold_edges, components, area, ..."""
    return dict(native.load().mesh_topology(mesh.vertices, mesh.faces))


# --- holes ------------------------------------------------------------------------------------

def _require_mesh(mesh, what):
    if mesh is None or len(mesh.faces) == 0:
        raise ValueError("%s: the mesh is empty (reconstruct the component first)" % what)


def find_holes(mesh, max_small_edges=60, max_planarity=0.05):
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
                        planarity=float(h["planarity"]), cls=str(h["class"]), centroid=centroid,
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


def close_small_holes(mesh, max_edges=60, progress=None):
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


def fill_from_plane(cloud, mesh, face="auto", mode="holes", progress=None):
    """Planar missing region from a bounding-box face (paper Fig. 9; native planar_fill).

    face: "auto" or 0..5; mode "holes" (only where the mesh has no surface) or "hull" (the
    paper). "auto" is the face with most component points near it among the faces that look
    away from the scanners (outward normal pointing away from the mean position of the
    component's stations): the occluded surface is behind what the scanners saw, so the wall
    behind shelves wins over the shelves' front or an end face. Without station positions,
    among all six. Returns the coloured INSERT.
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
    auto_rule = None
    if face_index == -1:
        face_index, auto_rule = _auto_face(cloud)
    # The insert's grid, coverage and colour radii follow the MESH's spacing, not the scan's:
    # planar_fill's default (the mean spacing of `cloud`) is ~1 mm on a dense scan, which makes
    # a grid of up to 4e6 cells and a colour-diffusion solve over millions of vertices (measured:
    # no result after 30 min on one wall-shelf component of the 10 M-point chapel).
    spacing = float(mesh.report.get("mean_spacing") or 0.0)
    if not spacing > 0:
        spacing = float(native.load().mean_spacing(mesh.vertices))
    r = native.load().planar_fill(cloud.positions, cloud.colors, mesh.vertices, mesh.faces, face=face_index,
                                  mode=mode, spacing=spacing, progress=progress)
    report = dict(face=int(r["face"]), auto_rule=auto_rule, mode=mode, face_counts=[int(x) for x in r["face_counts"]],
                  icp_rmse=float(r["icp_rmse"]), near_points=int(r["near_points"]),
                  projected_points=int(r["projected_points"]), hull_vertices=int(r["hull_vertices"]),
                  inserted_vertices=int(len(r["vertices"])), inserted_faces=int(len(r["faces"])),
                  diffused_vertices=int(r["diffused_vertices"]), csrbf_constraints=int(r["csrbf_constraints"]),
                  plane_point=np.asarray(r["plane_point"]).tolist(), plane_normal=np.asarray(r["plane_normal"]).tolist())
    colors = r["colors"]
    if colors is None or len(colors) != len(r["vertices"]):
        colors = None
    return Mesh(r["vertices"], r["faces"], mesh.offset, colors, report)


def _auto_face(cloud):
    """(face index, rule) for face="auto" (see fill_from_plane); -1 leaves it to planar_fill."""
    stations = _station_arrays(cloud)
    if stations is None:
        return -1, "most points near"
    eye = stations[1][np.unique(stations[0])].astype(np.float64).mean(axis=0)
    away = [f for f in box_faces(cloud) if np.dot(f["normal"], f["centre"] - eye) > 0 and f["points_near"] > 0]
    if not away:
        return -1, "most points near"
    return int(max(away, key=lambda f: f["points_near"])["index"]), "most points near, facing away from the scanners"


def _p95(g):
    g = np.asarray(g, dtype=np.float64)
    g = g[np.isfinite(g)]
    return float(np.percentile(g, 95)) if len(g) else None


def fit_patch(patch, mesh, support=0.1, max_distance=0.05, icp_distance=0.1, trim=0.3, progress=None):
    """A user-made patch over a curved hole: trimmed ICP onto the mesh, then CSRBF (Figs. 10-11)."""
    _require_mesh(patch, "fit patch (the patch)")
    _require_mesh(mesh, "fit patch (the mesh)")
    support = _positive(support, "support")
    max_distance = _positive(max_distance, "max_distance")
    offset_shift = (patch.offset - mesh.offset).astype(np.float32)  # patch into the mesh's frame
    PV = patch.vertices + offset_shift
    r = native.load().fit_patch(PV, patch.faces, mesh.vertices, mesh.faces, max_distance=float(icp_distance),
                                trim=float(trim), support=support, csrbf_max_distance=max_distance,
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
    merged = compact(Mesh(r["vertices"], r["faces"], offset, colors))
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
    out = Mesh(r["vertices"], r["faces"], mesh.offset.copy(), colors)
    out.report = dict(faces_in=len(mesh.faces), faces=len(out.faces), vertices=len(out.vertices),
                      ratio=len(out.faces) / len(mesh.faces), error=float(r["error"]),
                      reached_target=bool(r["reached_target"]),
                      nonmanifold_faces_dropped=int(r["nonmanifold_faces_dropped"]))
    return out
