"""The pose step (bpy-free; paper section 3.2): a safe upright first, PCA only when asked.

The scan's own vertical comes first: a levelled scanner's up vector is the vertical of the
room. ``scan_vertical`` takes it, in the current world frame (object matrices applied), from

1. the stations' poses (.ptx headers, E57 poses) when the file gave any rotation and the
   stations agree within STATION_AGREE_DEG (levelled scanners);
2. else the horizontal surfaces: the dominant direction of the point normals that lie near the
   current vertical (floor, shelf tops, box lids; windows of 30, 15 and 5 degrees in turn), so a
   scan tilted by up to about 30 degrees (e.g. by an earlier PCA) is levelled again;
3. else (fewer than MIN_HORIZONTAL_SHARE of the normals on such a surface) the current z.

``pose_matrices(clouds, matrices, mode)`` gives the new object matrices:
- "upright": level (the scan's vertical -> +z), then turn about z only so the largest spread lies
  along x; a scan that is already level stays level, whatever was applied before.
- "pca": the paper's full PCA frame (largest spread = x, smallest = z); when it would tilt the
  scan's vertical by more than PCA_TILT_WARN_DEG the result says so (``warning``), since the two
  smaller spreads of a long room are often nearly equal and PCA then picks an arbitrary axis.
Neither rewrites the data: each matrix is the pose @ the current matrix.
"""
import numpy as np

from .settings import PCA_TILT_WARN_DEG

STATION_AGREE_DEG = 2.0      # levelled stations: their up vectors agree within this
VERTICAL_SAMPLES = 100_000   # points (evenly strided) whose normals give the horizontal surfaces
VERTICAL_WINDOWS = (30.0, 15.0, 5.0)  # degrees around the current estimate, in turn
MIN_HORIZONTAL_SHARE = 0.02  # fewer sampled normals within 5 degrees of it: no horizontal surface found
                             # (random directions give 0.4 %; the committed chapel 9.6 %)
POSES = ("none", "pca", "upright")


def _unit(v):
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v)


def angle_deg(a, b):
    """Angle between two directions, degrees (0..180)."""
    return float(np.degrees(np.arccos(np.clip(np.dot(_unit(a), _unit(b)), -1.0, 1.0))))


def station_vertical(clouds, matrices):
    """(unit up (3,) in the world frame, spread in degrees) from the stations' poses, or None when no
    station pose has a rotation (a file without poses gives identities, which say nothing)."""
    ups = []
    informative = False
    for c, m in zip(clouds, matrices):
        rot = np.asarray(m, dtype=np.float64)[:3, :3]
        for s in c.stations or []:
            t = s.get("transform")
            if t is None:
                continue
            r = np.asarray(t, dtype=np.float64)[:3, :3]
            informative |= not np.allclose(r, np.eye(3), atol=1e-9)
            ups.append(_unit(rot @ r[:, 2]))
    if not ups or not informative:
        return None
    up = _unit(np.mean(ups, axis=0))
    return up, max(angle_deg(u, up) for u in ups)


def _world_sample(clouds, matrices, n):
    total = sum(len(c) for c in clouds)
    step = max(1, total // n)
    parts = []
    for c, m in zip(clouds, matrices):
        p = c.positions[::step].astype(np.float64)
        m = np.asarray(m, dtype=np.float64)
        parts.append(p @ m[:3, :3].T + m[:3, 3])
    world = np.concatenate(parts) if parts else np.zeros((0, 3))
    return np.ascontiguousarray(world - world.mean(axis=0), dtype=np.float32)


def surface_vertical(clouds, matrices, start=(0.0, 0.0, 1.0), progress=None):
    """(unit up, share of the sampled normals within 5 degrees of it) from the horizontal surfaces."""
    from . import native

    pts = _world_sample(clouds, matrices, VERTICAL_SAMPLES)
    if len(pts) < 20:
        raise ValueError("pose: need at least 20 points to find the vertical, got %d" % len(pts))
    normals = np.asarray(native.load().estimate_normals(pts, k=16, orientation="none", progress=progress),
                         dtype=np.float64)
    normals = normals[np.all(np.isfinite(normals), axis=1)]
    up = _unit(start)
    for window in VERTICAL_WINDOWS:
        for _ in range(20):  # to convergence within this window
            near = normals[np.abs(normals @ up) >= np.cos(np.radians(window))]
            if len(near) < 10:
                break
            w, v = np.linalg.eigh(near.T @ near)  # the axis the near-horizontal surfaces' normals share
            new = _unit(v[:, -1] if np.dot(v[:, -1], up) >= 0 else -v[:, -1])
            moved = angle_deg(new, up)
            up = new
            if moved < 0.01:
                break
    share = float(np.mean(np.abs(normals @ up) >= np.cos(np.radians(VERTICAL_WINDOWS[-1])))) if len(normals) else 0.0
    return up, share


def scan_vertical(clouds, matrices, progress=None):
    """(unit up (3,) in the current world frame, dict saying where it came from)."""
    st = station_vertical(clouds, matrices)
    if st is not None and st[1] <= STATION_AGREE_DEG:
        return st[0], {"source": "stations", "stations_spread_deg": round(st[1], 3)}
    # start from the current frame's z (or the stations' mean when they disagree)
    start = st[0] if st is not None else np.array([0.0, 0.0, 1.0])
    up, share = surface_vertical(clouds, matrices, start, progress)
    info = {"source": "horizontal surfaces", "horizontal_share": round(share, 4)}
    if share < MIN_HORIZONTAL_SHARE:  # nothing level to go by: keep the frame's z (or the stations')
        up = _unit(start)
        info["source"] = "stations' mean" if st is not None else "current z (no horizontal surfaces found)"
    if st is not None:
        info["stations_spread_deg"] = round(st[1], 3)
    return up, info


def level_matrix(up, centre=(0.0, 0.0, 0.0)):
    """The smallest rotation (4x4, about `centre`) that takes `up` to +z."""
    up = _unit(up)
    z = np.array([0.0, 0.0, 1.0])
    axis = np.cross(up, z)
    s, c = np.linalg.norm(axis), float(np.dot(up, z))
    if s < 1e-12:
        r = np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    else:
        k = axis / s
        kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        r = np.eye(3) + s * kx + (1 - c) * kx @ kx
    m = np.eye(4)
    m[:3, :3] = r
    m[:3, 3] = np.asarray(centre, dtype=np.float64) - r @ np.asarray(centre, dtype=np.float64)
    return m


def tilt_deg(matrix, up):
    """How far a pose `matrix` (applied on top of the current frame) leaves the scan's vertical `up` from +z."""
    r = np.asarray(matrix, dtype=np.float64)[:3, :3]
    return angle_deg(r @ _unit(up), (0.0, 0.0, 1.0))


def pose_matrices(clouds, matrices, mode="upright", progress=None):
    """(new object matrices, report) for mode "upright" or "pca" (see the module doc).

    report: mode, vertical (the scan's up in the frame before), source, tilt_before_deg (the scan's
    vertical from +z before), tilt_deg (after), eigenvalues, the applied delta `matrix` (new @
    inverse(old), the same for every scan), and `warning` when PCA tilts the vertical by more than
    PCA_TILT_WARN_DEG."""
    from .pipeline import as_matrix4, pose_matrices as pca_matrices, sub_progress

    if mode not in ("upright", "pca"):
        raise ValueError("pose: expected 'upright' or 'pca', got %r" % (mode,))
    if not clouds:
        raise ValueError("align: no scans to align")
    matrices = [as_matrix4(m) for m in matrices]
    up, info = scan_vertical(clouds, matrices, progress=sub_progress(progress, 0.0, 0.5))
    report = dict(mode=mode, vertical=[round(float(x), 6) for x in up], tilt_before_deg=round(angle_deg(up, (0, 0, 1)), 3),
                  **info)
    if mode == "upright":
        level = level_matrix(up)
        levelled = [level @ m for m in matrices]
        new, frame = pca_matrices(clouds, levelled, upright=True, progress=sub_progress(progress, 0.5, 1.0))
        delta = np.asarray(frame["matrix"], dtype=np.float64) @ level
    else:
        new, frame = pca_matrices(clouds, matrices, upright=False, progress=sub_progress(progress, 0.5, 1.0))
        delta = np.asarray(frame["matrix"], dtype=np.float64)
    report["tilt_deg"] = round(tilt_deg(delta, up), 3)
    report["eigenvalues"] = [float(x) for x in np.asarray(frame["eigenvalues"])]
    report["matrix"] = delta.tolist()
    if mode == "pca" and report["tilt_deg"] > PCA_TILT_WARN_DEG:
        report["warning"] = ("PCA tilts the scan's vertical (from the %s) by %.1f degrees (more than %g); "
                             "'upright' keeps it" % (info["source"], report["tilt_deg"], PCA_TILT_WARN_DEG))
    return new, report


def describe(report):
    """One line for a panel or a log: the pose really applied."""
    if not report or report.get("mode", "none") == "none":
        return "as imported"
    text = {"upright": "upright", "pca": "PCA"}[report["mode"]]
    text += " (vertical from the %s; tilt %.1f\N{DEGREE SIGN})" % (report.get("source", "?"), report.get("tilt_deg", 0.0))
    return text
