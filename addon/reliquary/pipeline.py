"""Workflow I (paper section 3.2) without bpy: pose, landmark planes, picking, segmentation.

Coordinates: every scan is a PointCloud whose float32 positions are local to the scene's float64
offset; its object matrix (4x4, row-major numpy) maps those local positions to the scene's world
frame. Landmarks, planes and components live in that world frame. Nothing here rewrites a scan:
planes are carried into each scan's local frame instead (exact for any affine object matrix).
"""
import numpy as np

from . import native
from .errors import Cancelled

KEEP_SIDES = ("positive", "negative")


def sub_progress(progress, lo, hi):
    """A progress callable mapping [0, 1] onto [lo, hi] of `progress` (None stays None)."""
    if progress is None:
        return None
    return lambda f: progress(lo + (hi - lo) * float(f))


def check_progress(progress, fraction):
    if progress is not None and progress(fraction) is False:
        raise Cancelled("cancelled")


def as_matrix4(m, name="matrix"):
    a = np.asarray(m, dtype=np.float64)
    if a.shape != (4, 4) or not np.all(np.isfinite(a)):
        raise ValueError("%s: expected a finite 4x4 matrix, got shape %s" % (name, a.shape))
    return a


def rotation_about(axis, angle):
    """(3, 3) rotation by `angle` radians about `axis` (any length but 0; Rodrigues' formula)."""
    axis = np.asarray(axis, dtype=np.float64)
    axis = axis / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def transform_points(positions, matrix):
    """World positions (float64) of local positions under a 4x4 matrix."""
    m = as_matrix4(matrix)
    return np.asarray(positions, dtype=np.float64) @ m[:3, :3].T + m[:3, 3]


# --- pose -------------------------------------------------------------------------------------

def pose_matrices(clouds, matrices, upright=False, progress=None):
    """New object matrices aligning the scans together by PCA (largest eigenvector = x).

    clouds: PointClouds (local positions); matrices: their current object matrices. The PCA runs
    natively on all points in the current world frame; each new matrix is PCA @ current, so the
    data is never rewritten. `upright` keeps z (levelled scanners) and turns about it only.
    Returns (list of 4x4, the native pca_frame dict).
    """
    if not clouds:
        raise ValueError("align: no scans to align")
    def to_world(c, m):  # identity (the usual first alignment): no float64 copy of the cloud
        if np.array_equal(as_matrix4(m), np.eye(4)):
            return c.positions
        return np.concatenate([transform_points(c.positions[i:i + 4_000_000], m).astype(np.float32)
                               for i in range(0, len(c), 4_000_000)] or [np.zeros((0, 3), np.float32)])

    world = [to_world(c, m) for c, m in zip(clouds, matrices)]
    world = world[0] if len(world) == 1 else np.concatenate(world)
    if len(world) < 3:
        raise ValueError("align: need at least 3 points, got %d" % len(world))
    frame = native.load().pca_frame(np.ascontiguousarray(world), upright=upright, progress=progress)
    pca = np.asarray(frame["matrix"], dtype=np.float64)
    return [pca @ as_matrix4(m) for m in matrices], frame


# --- planes -----------------------------------------------------------------------------------

def plane_matrix(point, normal):
    """A rigid 4x4 whose translation is `point` and whose local z is the unit `normal`."""
    n = np.asarray(normal, dtype=np.float64)
    length = np.linalg.norm(n)
    if not np.isfinite(length) or length < 1e-12:
        raise ValueError("plane normal must be a non-zero vector, got %s" % (list(n),))
    n = n / length
    # x axis: the world axis least aligned with n, projected into the plane (stable, deterministic)
    helper = np.eye(3)[int(np.argmin(np.abs(n)))]
    if abs(n[2]) < 0.9:  # walls: keep the plane's y axis vertical-ish for a readable grid
        helper = np.array([0.0, 0.0, 1.0])
        y = helper - n * np.dot(helper, n)
        y /= np.linalg.norm(y)
        x = np.cross(y, n)
    else:
        x = helper - n * np.dot(helper, n)
        x /= np.linalg.norm(x)
        y = np.cross(n, x)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = x, y, n, np.asarray(point, dtype=np.float64)
    return m


def plane_of_matrix(matrix):
    """(point, unit normal) of a plane object's world matrix: translation and local z."""
    m = as_matrix4(matrix)
    n = m[:3, 2].copy()
    length = np.linalg.norm(n)
    if length < 1e-12:
        raise ValueError("plane object has a degenerate matrix (zero z axis)")
    return m[:3, 3].copy(), n / length


def fit_landmark_plane(landmarks, method="orthogonal", towards=None, flip=False):
    """Least-squares plane through >= 3 landmarks (world), oriented so `towards` is on its + side.

    Returns the native fit dict plus "matrix" (plane_matrix of the fit). Raises ValueError for
    fewer than 3, coincident or collinear landmarks (from the native fit).
    """
    pts = np.asarray(landmarks, dtype=np.float64).reshape(-1, 3)
    fit = dict(native.load().fit_plane(np.ascontiguousarray(pts), method=method))
    point = np.asarray(fit["point"], dtype=np.float64)
    normal = np.asarray(fit["normal"], dtype=np.float64)
    if towards is not None and np.dot(np.asarray(towards, dtype=np.float64) - point, normal) < 0:
        normal = -normal
    if flip:
        normal = -normal
    fit["point"], fit["normal"] = point, normal
    fit["matrix"] = plane_matrix(point, normal)
    return fit


def offset_matrix(matrix, distance):
    """A parallel copy of a plane matrix moved `distance` along its normal."""
    m = as_matrix4(matrix).copy()
    _, n = plane_of_matrix(m)
    m[:3, 3] += float(distance) * n
    return m


def plane_to_local(point, normal, offset, object_matrix):
    """The plane side·(dot(x−q, n) − d) ≥ 0 (world x) rewritten for local p with x = M p.

    dot(A p + t − q, n) − d = dot(p − A⁻¹(q − t), Aᵀn) − d; normalised so the native side test
    keeps its unit-normal meaning. Returns (q', n', d').
    """
    m = as_matrix4(object_matrix)
    a, t = m[:3, :3], m[:3, 3]
    q_local = np.linalg.solve(a, np.asarray(point, dtype=np.float64) - t)
    n_local = a.T @ np.asarray(normal, dtype=np.float64)
    length = np.linalg.norm(n_local)
    return q_local, n_local / length, float(offset) / length


# --- picking ----------------------------------------------------------------------------------

def screen_ray(x, y, width, height, view_matrix, projection_matrix):
    """World ray (origin, unit direction) through pixel (x, y) of a width x height region.

    view_matrix: world -> camera; projection_matrix: camera -> clip (Blender's region_3d
    view_matrix and window_matrix). Works for perspective and orthographic views.
    """
    ndc_x = 2.0 * float(x) / float(width) - 1.0
    ndc_y = 2.0 * float(y) / float(height) - 1.0
    inv = np.linalg.inv(as_matrix4(projection_matrix, "projection_matrix") @ as_matrix4(view_matrix, "view_matrix"))
    near = inv @ np.array([ndc_x, ndc_y, -1.0, 1.0])
    far = inv @ np.array([ndc_x, ndc_y, 1.0, 1.0])
    near, far = near[:3] / near[3], far[:3] / far[3]
    d = far - near
    return near, d / np.linalg.norm(d)


def ray_pick(points, origin, direction, tolerance=0.01):
    """Index of the point the ray hits: the front-most point within `tolerance` (radians) of it.

    When no point is that close (a sparse preview), the cone is widened once, 4 times.

    points (N, 3) world. Front-most among the points inside the cone, so the click lands on the
    visible surface, not on a wall behind it. Returns None when no point is inside the cone.
    """
    p = np.asarray(points, dtype=np.float64)
    if len(p) == 0:
        return None
    o = np.asarray(origin, dtype=np.float64)
    d = np.asarray(direction, dtype=np.float64)
    d = d / np.linalg.norm(d)
    rel = p - o
    t = rel @ d
    perp = np.linalg.norm(rel - t[:, None] * d, axis=1)
    ok = (t > 0) & (perp <= np.tan(tolerance) * np.maximum(t, 1e-9))
    if not ok.any():  # a sparse preview: widen the cone once before giving up
        tolerance = 4.0 * tolerance
        ok = (t > 0) & (perp <= np.tan(tolerance) * np.maximum(t, 1e-9))
        if not ok.any():
            return None
    candidates = np.flatnonzero(ok)
    # front-most within the cone; a thin depth band lets the closest-to-ray point win among ties
    tc = t[candidates]
    front = tc.min()
    band = candidates[tc <= front + 2.0 * np.tan(tolerance) * front]
    return int(band[np.argmin(perp[band] / np.maximum(t[band], 1e-9))])


def snap_to_cloud(index, world_point, object_matrix):
    """The full-resolution point nearest `world_point`: (local index, world position, distance).

    index is a native PointIndex over the scan's local positions.
    """
    m = as_matrix4(object_matrix)
    local = np.linalg.solve(m[:3, :3], np.asarray(world_point, dtype=np.float64) - m[:3, 3])
    idx, dist = index.nearest(np.asarray(local, dtype=np.float32).reshape(1, 3))
    return int(idx[0]), float(dist[0])


# --- segmentation -----------------------------------------------------------------------------

def validate_components(components, planes):
    """components: list of dict(name, planes=[dict(plane, keep, offset)], manual=None|dict(mode)).

    planes: name -> 4x4 world matrix. Raises ValueError naming the component and plane.
    """
    names = set()
    for i, comp in enumerate(components):
        name = comp.get("name") or ""
        if not name:
            raise ValueError("component %d has no name" % (i + 1))
        if name in names:
            raise ValueError("component name %r is used twice" % name)
        names.add(name)
        manual = comp.get("manual")
        if not comp.get("planes") and not (manual and manual.get("mode") == "add"):
            raise ValueError("component %r has no cutting plane and no manual selection" % name)
        for use in comp.get("planes", []):
            if use.get("plane") not in planes:
                raise ValueError("component %r: unknown plane %r" % (name, use.get("plane")))
            if use.get("keep", "positive") not in KEEP_SIDES:
                raise ValueError("component %r: keep must be 'positive' or 'negative', got %r"
                                 % (name, use.get("keep")))


def _native_components(components, planes, object_matrix):
    out = []
    for comp in components:
        planes_local = []
        for use in comp.get("planes", []):
            q, n = plane_of_matrix(planes[use["plane"]])
            ql, nl, dl = plane_to_local(q, n, use.get("offset", 0.0), object_matrix)
            planes_local.append(dict(point=ql, normal=nl, offset=dl, keep=use.get("keep", "positive")))
        out.append(planes_local)
    return out


def manual_mask(positions, preview_positions, selected, index=None):
    """Full-cloud points whose nearest preview point is selected (the edit-mode selection).

    positions (N, 3) local; preview_positions (M, 3) local; selected (M,) bool.
    """
    selected = np.asarray(selected, dtype=bool)
    if not selected.any():
        return np.zeros(len(positions), dtype=bool)
    if index is None:
        index = native.load().PointIndex(np.ascontiguousarray(preview_positions, dtype=np.float32))
    nearest, _ = index.nearest(np.ascontiguousarray(positions, dtype=np.float32))
    return selected[np.asarray(nearest)]


def segment_cloud(cloud, object_matrix, components, planes, manual=None, progress=None):
    """Labels (N,) int32 for one scan: 0 remainder, k the k-th component (first match wins).

    manual: None or {component name: (preview_positions (M,3) local, selected (M,) bool)} for
    components whose dict has manual=dict(mode="add"|"subtract"): an edit-mode selection on the
    preview, carried to the full cloud by proximity, added to or removed from the planes' region.
    """
    validate_components(components, planes)
    nat = native.load()
    positions = np.ascontiguousarray(cloud.positions, dtype=np.float32)
    specs = _native_components(components, planes, object_matrix)
    manual = manual or {}
    uses_manual = [c["name"] in manual and (c.get("manual") or {}).get("mode") in ("add", "subtract")
                   for c in components]
    if not any(uses_manual):  # one native pass over the full cloud
        result = nat.segment(positions, specs, progress=progress)
        return np.asarray(result["labels"], dtype=np.int32)
    # with manual selections: component by component over the points still unassigned
    labels = np.zeros(len(positions), dtype=np.int32)
    unassigned = np.arange(len(positions))
    k_total = len(components)
    for k, (comp, spec, man) in enumerate(zip(components, specs, uses_manual), start=1):
        lo, hi = (k - 1) / k_total, k / k_total
        sub = positions[unassigned]
        if spec:
            inside = np.asarray(nat.segment(sub, [spec], progress=sub_progress(progress, lo, lo + 0.5 * (hi - lo)))
                                ["labels"]) == 1
        else:
            inside = np.zeros(len(sub), dtype=bool)
        if man:
            preview, selected = manual[comp["name"]]
            m = manual_mask(sub, preview, selected)
            inside = inside | m if comp["manual"]["mode"] == "add" else inside & ~m
        labels[unassigned[inside]] = k
        unassigned = unassigned[~inside]
        check_progress(progress, hi)
    return labels


def component_clouds(scans, labels, n_components, consume=False):
    """World-frame PointClouds per label (index 0 = remainder) gathered over all scans.

    scans: list of (PointCloud, object matrix); labels: list of (N_i,) arrays. Positions are
    moved into the world frame (still local to the scene offset), so component objects sit at
    the identity matrix. Within a component the points keep their scan order.

    consume=True reorders each scan's arrays by label (the caller's clouds then hold the same
    points, grouped by component) and returns slices of them instead of copies: there is never a
    second copy of the scan (1.9 GB at 60 M points); the scan's own arrays become the components'.
    """
    per_scan = []
    for (cloud, matrix), lab in zip(scans, labels):
        lab = np.asarray(lab)
        if consume:
            # stable sort by label (radix for int16): same order within a label as a mask gives
            order = np.argsort(lab.astype(np.int16 if n_components < 32767 else np.int32), kind="stable")
            bounds = np.searchsorted(lab[order], np.arange(n_components + 2))
            _reorder(cloud, order)
            del order
            parts = [cloud.subset(slice(bounds[k], bounds[k + 1])) for k in range(n_components + 1)]  # views
        else:
            parts = [cloud.subset(lab == k) for k in range(n_components + 1)]
        m = as_matrix4(matrix)
        if not np.array_equal(m, np.eye(4)):  # (the float64 temporary of 32 M points is 0.8 GB)
            for part in parts:
                part.positions = transform_points(part.positions, m).astype(np.float32)
        per_scan.append(parts)
    offset = scans[0][0].offset if scans else np.zeros(3)
    return [concatenate([parts[k] for parts in per_scan if len(parts[k])], offset=offset)
            for k in range(n_components + 1)]


def _reorder(cloud, order):
    """Every per-point array of cloud in `order`, one array at a time (the old one is freed), so
    the peak is one attribute more, not a second cloud as `cloud.subset(order)` would make."""
    for name in ("positions", "colors", "intensity", "normals", "station"):
        a = getattr(cloud, name)
        if a is not None:
            setattr(cloud, name, a[order])
            del a
    for key in list(cloud.labels):
        cloud.labels[key] = cloud.labels[key][order]


def concatenate(clouds, offset):
    """One PointCloud of several with the same offset; attributes kept where all clouds have them."""
    from .cloud import PointCloud

    if not clouds:
        return PointCloud(positions=np.zeros((0, 3), dtype=np.float32), offset=np.asarray(offset, dtype=np.float64).copy())
    if len(clouds) == 1:
        return clouds[0]

    def cat(name):
        vals = [getattr(c, name) for c in clouds]
        return None if any(v is None for v in vals) else np.concatenate(vals)

    # station indices point into each cloud's own station list: renumber into the joined list
    stations, station = [], None
    if all(c.station is not None for c in clouds):
        parts = []
        for c in clouds:
            parts.append(np.asarray(c.station, dtype=np.int32) + len(stations))
            stations.extend(c.stations)
        station = np.concatenate(parts)
    labels = {}
    for key in set.intersection(*(set(c.labels) for c in clouds)):
        labels[key] = np.concatenate([c.labels[key] for c in clouds])
    return PointCloud(positions=np.concatenate([c.positions for c in clouds]),
                      offset=np.asarray(clouds[0].offset, dtype=np.float64).copy(),
                      colors=cat("colors"), intensity=cat("intensity"), normals=None,
                      station=station, stations=stations, labels=labels)
