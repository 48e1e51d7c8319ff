"""Checks on a new landmark (bpy-free): did the click land where the user meant?

Two symptoms of a click that landed on another surface (a floor behind boxes, a door reveal, a
shelf partition): the snapped scan point is far from where the mouse ray met the preview, or the
landmark is far from the plane the group's other landmarks already define.
"""
import numpy as np

WARN_DISTANCE = 0.05  # metres: farther from the ray hit or from the others' plane -> a warning
MIN_SPAN_RATIO = 0.1  # the others' second spread over their first: below it they define no plane


def plane_of(points):
    """Orthogonal least-squares plane of (N >= 3, 3) points: (centroid, unit normal, rms)."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if len(p) < 3:
        raise ValueError("a plane needs at least 3 points, got %d" % len(p))
    c = p.mean(axis=0)
    _, s, vt = np.linalg.svd(p - c, full_matrices=False)
    n = vt[-1]
    return c, n / np.linalg.norm(n), float(s[-1] / np.sqrt(len(p)))


def check_landmark(point, hit=None, others=(), warn_distance=WARN_DISTANCE):
    """How far a new landmark is from where the ray hit and from the plane of the group's others.

    point: (3,) snapped world position; hit: (3,) where the mouse ray met the cloud (None: not
    known); others: (K, 3) the group's earlier landmarks (the plane test needs K >= 3 spread in
    both directions of their plane: MIN_SPAN_RATIO). Returns dict(ray_gap, plane_distance (None when not tested), warnings: list of
    one-line messages about the new landmark, empty when it looks right, suspect: the index in
    `others` of an earlier landmark that is the one off the plane (the new one and the rest agree),
    or None).
    """
    p = np.asarray(point, dtype=np.float64).reshape(3)
    out = dict(ray_gap=None, plane_distance=None, warnings=[])
    if hit is not None:
        out["ray_gap"] = float(np.linalg.norm(p - np.asarray(hit, dtype=np.float64).reshape(3)))
        if out["ray_gap"] > warn_distance:
            out["warnings"].append("snapped %.2f m from where the click met the cloud" % out["ray_gap"])
    others = np.asarray(others, dtype=np.float64).reshape(-1, 3)
    out["suspect"] = None
    if len(others) >= 3 and _spans(others):
        c, n, rms = plane_of(others)
        out["plane_distance"] = float(abs(np.dot(p - c, n)))
        limit = max(warn_distance, 3.0 * rms)
        suspect = None
        if len(others) >= 4 and (out["plane_distance"] > limit or rms > warn_distance / 3):
            suspect = _odd_one_out(others, p, warn_distance)
        if suspect is not None:  # an earlier landmark is the one off the plane the rest agree on
            out["suspect"] = suspect
        elif out["plane_distance"] > limit:
            out["warnings"].append("%.2f m off the plane of the other %d landmarks%s" % (
                out["plane_distance"], len(others), " (or one of those is off)" if len(others) == 3 else ""))
    return out


def _spans(points):
    """True when the points spread in both directions of their plane (MIN_SPAN_RATIO)."""
    spread = np.linalg.svd(points - points.mean(axis=0), compute_uv=False)
    return spread[1] >= MIN_SPAN_RATIO * spread[0]


def _odd_one_out(others, point, warn_distance):
    """The index of the earlier landmark whose removal leaves the rest and `point` on one plane
    (within warn_distance, and clearly better than leaving out any other), while it is off that
    plane; None when no single one explains it."""
    fits = []
    for j in range(len(others)):
        rest = np.vstack([np.delete(others, j, axis=0), point])
        if not _spans(rest):
            continue
        c, n, _ = plane_of(rest)
        fits.append((float(np.abs((rest - c) @ n).max()), float(abs(np.dot(others[j] - c, n))), j))
    fits.sort()
    if not fits or fits[0][0] > warn_distance or fits[0][1] <= warn_distance:
        return None
    if len(fits) > 1 and fits[1][0] < 2.0 * fits[0][0] + 1e-3:
        return None  # two explanations fit about as well
    return fits[0][2]
