"""The walkthrough's starting view (bpy-free): where a visitor stands and looks."""
import numpy as np

EYE_HEIGHT = 1.6  # metres above the floor


def walkthrough_view(vertices, faces, eye_height=EYE_HEIGHT, bin_size=0.05):
    """Where to stand and look (bpy-free): on the floor, the model's lowest large horizontal region.

    Returns dict(location (3,), direction (3,) unit horizontal, floor_z, floor_min (2,), floor_max (2,)):
    the floor face nearest the centre of the floor's bounding box, eye_height above it, looking
    along the floor's longest horizontal axis (towards the farther end).
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    if len(f) == 0:
        raise ValueError("camera: the model has no triangles")
    tri = v[f]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area2 = np.linalg.norm(n, axis=1)
    ok = area2 > 0
    horizontal = ok & (np.abs(n[:, 2]) > 0.9 * np.where(ok, area2, 1.0))
    if not horizontal.any():
        raise ValueError("camera: the model has no horizontal surface to stand on")
    cz = tri[:, :, 2].mean(axis=1)
    area = area2 / 2
    z, a = cz[horizontal], area[horizontal]
    lo = z.min()
    bins = np.floor((z - lo) / bin_size).astype(np.int64)
    per_bin = np.bincount(bins, weights=a)
    floor_bin = int(np.flatnonzero(per_bin >= 0.3 * per_bin.max())[0])
    on_floor = np.abs(bins - floor_bin) <= 1
    idx = np.flatnonzero(horizontal)[on_floor]
    centres = tri[idx].mean(axis=1)
    w = area[idx]
    order = np.argsort(centres[:, 2])
    cw = np.cumsum(w[order])
    floor_z = float(centres[order[np.searchsorted(cw, cw[-1] / 2)], 2])
    xy = centres[:, :2]
    fmin, fmax = xy.min(axis=0), xy.max(axis=0)
    mid = (fmin + fmax) / 2
    stand = xy[np.argmin(np.linalg.norm(xy - mid, axis=1))]  # on the floor, not inside a box in the middle
    mean = np.average(xy, axis=0, weights=w)
    cov = np.cov((xy - mean).T, aweights=w)
    evals, evecs = np.linalg.eigh(cov)
    d = evecs[:, np.argmax(evals)]
    ahead = (xy - stand) @ d
    if ahead.max() < -ahead.min():
        d = -d
    direction = np.array([d[0], d[1], 0.0])
    return dict(location=np.array([stand[0], stand[1], floor_z + eye_height]), direction=direction / np.linalg.norm(direction),
                floor_z=floor_z, floor_min=fmin, floor_max=fmax)
