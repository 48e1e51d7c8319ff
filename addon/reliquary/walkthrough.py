"""The walkthrough's starting view and walking (bpy-free): where a visitor stands, where they look,
and how a step moves them (gravity and collision against the model, by native ray casts)."""
import numpy as np

EYE_HEIGHT = 1.6  # metres above the floor
BODY_RADIUS = 0.25  # metres: a walker keeps this far from walls
STEP_HEIGHT = 0.35  # metres: higher than this is a wall, lower is a step up


def _index(vertices, faces):
    from . import native

    return native.load().MeshIndex(np.ascontiguousarray(vertices, dtype=np.float32),
                                   np.ascontiguousarray(faces, dtype=np.int32).reshape(-1, 3))


def _cast(index, origins, directions, t_max=np.inf):
    o = np.ascontiguousarray(np.asarray(origins, dtype=np.float32).reshape(-1, 3))
    d = np.ascontiguousarray(np.asarray(directions, dtype=np.float32).reshape(-1, 3))
    return np.asarray(index.ray_cast(o, d, t_max=float(t_max))["distances"], dtype=np.float64)


def _floor(v, f, bin_size):
    """(floor_z, centres (M, 3) of the floor's triangles): the lowest large horizontal region."""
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
    return float(centres[order[np.searchsorted(cw, cw[-1] / 2)], 2]), centres


def walkthrough_view(vertices, faces, eye_height=EYE_HEIGHT, bin_size=0.05, grid=0.25, directions=48):
    """Where to stand and look (bpy-free): in the open on the floor, along the longest free line.

    vertices (V, 3), faces (F, 3) of the model (z up). The floor is the model's lowest large
    horizontal region. Candidate spots (one per `grid` metres of floor) are kept when nothing
    stands on them up to eye height; of those at least half as far from any wall or object as the
    most open one (horizontal rays at knee and eye height), the one with the longest free line of
    sight is chosen, looking along it (the shortest hit within ±7.5° of it, so not through a
    slit), at knee and at eye height (so not over a box just ahead); a ray that leaves the model
    counts as far as the model's extent that way. Returns dict(location (3,), direction (3,) unit horizontal, floor_z, floor_min (2,),
    floor_max (2,), clearance (m to the nearest wall or object), free_distance (m ahead)).
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    if len(f) == 0:
        raise ValueError("camera: the model has no triangles")
    floor_z, centres = _floor(v, f, bin_size)
    xy = centres[:, :2]
    fmin, fmax = xy.min(axis=0), xy.max(axis=0)
    cells = np.floor((xy - fmin) / grid).astype(np.int64)
    _, first = np.unique(cells[:, 0] * 1_000_003 + cells[:, 1], return_index=True)
    spots = xy[np.sort(first)]
    index = _index(v, f)
    # nothing standing on the spot: a ray from just above the floor up to eye height misses
    up = _cast(index, np.c_[spots, np.full(len(spots), floor_z + 0.05)], np.tile([0.0, 0.0, 1.0], (len(spots), 1)),
               t_max=eye_height)
    spots = spots[~np.isfinite(up)]
    if not len(spots):
        raise ValueError("camera: no free spot on the floor (every floor point is covered below eye height)")
    angles = np.arange(directions) * (2 * np.pi / directions)
    dirs = np.c_[np.cos(angles), np.sin(angles), np.zeros(directions)]
    m = len(spots)
    dist = {}
    for h in (0.5, eye_height):
        origins = np.repeat(np.c_[spots, np.full(m, floor_z + h)], directions, axis=0)
        dist[h] = _cast(index, origins, np.tile(dirs, (m, 1))).reshape(m, directions)
    # a miss (an opening, or a wall the model lacks) counts as far as the model's extent that way
    lo, hi = v[:, :2].min(axis=0), v[:, :2].max(axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        tx = np.where(dirs[None, :, 0] > 1e-9, (hi[0] - spots[:, :1]) / dirs[None, :, 0],
                      np.where(dirs[None, :, 0] < -1e-9, (lo[0] - spots[:, :1]) / dirs[None, :, 0], np.inf))
        ty = np.where(dirs[None, :, 1] > 1e-9, (hi[1] - spots[:, 1:]) / dirs[None, :, 1],
                      np.where(dirs[None, :, 1] < -1e-9, (lo[1] - spots[:, 1:]) / dirs[None, :, 1], np.inf))
    to_edge = np.minimum(tx, ty)
    free = np.min([np.where(np.isfinite(d), d, to_edge) for d in dist.values()], axis=0)  # (spots, directions)
    clearance = free.min(axis=1)
    sight = free  # free at knee and eye height: not looking over a box just ahead
    half = max(1, int(round(directions * 7.5 / 360)))
    window = np.min([np.roll(sight, k, axis=1) for k in range(-half, half + 1)], axis=0)
    best_clear = clearance.max()
    candidates = np.flatnonzero(clearance >= 0.5 * best_clear)  # in the open (an aisle counts); then the longest view
    pick = candidates[np.argmax(window[candidates].max(axis=1))]
    j = int(np.argmax(window[pick]))
    # the middle of the plateau of near-best directions around j (a room's axis, not one ray step off it)
    good = window[pick] >= 0.9 * window[pick, j]
    lo_k = hi_k = 0
    while lo_k < directions // 2 and good[(j - lo_k - 1) % directions]:
        lo_k += 1
    while hi_k < directions // 2 and good[(j + hi_k + 1) % directions]:
        hi_k += 1
    a = angles[j] + (hi_k - lo_k) * np.pi / directions
    d = np.array([np.cos(a), np.sin(a), 0.0])
    return dict(location=np.array([spots[pick, 0], spots[pick, 1], floor_z + eye_height]), direction=d,
                floor_z=floor_z, floor_min=fmin, floor_max=fmax, clearance=float(clearance[pick]),
                free_distance=float(window[pick, j]))


class Walker:
    """Walking over a model with gravity and collision (ray casts against its triangles).

    vertices (V, 3), faces (F, 3) in the walker's frame (z up). `step(position, move)` moves an eye
    position by a horizontal displacement: blocked (sliding along the wall) where a wall or object
    higher than STEP_HEIGHT comes within BODY_RADIUS, then put eye_height above the surface below
    (steps up and down; over a gap with nothing below it stays at its height)."""

    def __init__(self, vertices, faces, eye_height=EYE_HEIGHT, radius=BODY_RADIUS, step_height=STEP_HEIGHT):
        self.index = _index(vertices, faces)
        self.eye_height, self.radius, self.step_height = float(eye_height), float(radius), float(step_height)

    def _heights(self, p):
        feet = p[2] - self.eye_height
        return np.linspace(feet + self.step_height, p[2], 4)  # from above a step up to the eye

    def blocked(self, position, move):
        """Distance free along the horizontal move from `position` (inf when nothing is hit)."""
        p = np.asarray(position, dtype=np.float64)
        d = np.array([move[0], move[1], 0.0])
        length = np.linalg.norm(d)
        if length == 0:
            return np.inf
        d /= length
        heights = self._heights(p)
        origins = np.c_[np.full(len(heights), p[0]), np.full(len(heights), p[1]), heights]
        return float(_cast(self.index, origins, np.tile(d, (len(heights), 1))).min())

    def clearance(self, position, directions=12):
        """Horizontal distance from `position` to the nearest wall or object above step height."""
        p = np.asarray(position, dtype=np.float64)
        a = np.arange(directions) * (2 * np.pi / directions)
        dirs = np.c_[np.cos(a), np.sin(a), np.zeros(directions)]
        heights = self._heights(p)
        origins = np.repeat(np.c_[np.full(len(heights), p[0]), np.full(len(heights), p[1]), heights], directions, axis=0)
        return float(_cast(self.index, origins, np.tile(dirs, (len(heights), 1))).min())

    def ground(self, position):
        """The eye height over the surface below (z), or the position's z when nothing is below."""
        p = np.asarray(position, dtype=np.float64)
        top = p[2] - self.eye_height + self.step_height
        hit = _cast(self.index, [[p[0], p[1], top]], [[0.0, 0.0, -1.0]])[0]
        return p[2] if not np.isfinite(hit) else top - hit + self.eye_height

    def step(self, position, move):
        """The new eye position after a horizontal displacement `move` (2 or 3 numbers; z ignored)."""
        p = np.asarray(position, dtype=np.float64).copy()
        move = np.array([move[0], move[1]], dtype=np.float64)
        here = None
        for part in (move, np.array([move[0], 0.0]), np.array([0.0, move[1]])):  # straight, else slide
            length = np.linalg.norm(part)
            if length == 0 or self.blocked(p, part) <= length:
                continue
            q = p.copy()
            q[:2] += part
            room = self.clearance(q)
            if room < self.radius:  # too close to a wall there; allowed only when moving away from it
                here = self.clearance(p) if here is None else here
                if room <= here:
                    continue
            p = q
            break
        p[2] = self.ground(p)
        return p


def open_viewpoint(vertices, faces, centre, normal, distance, towards=None, tilts=(0, 20, 40, 60), azimuths=8):
    """An eye position that sees `centre` (a hole's centroid) with nothing in between.

    Directions around the hole's normal (on the side of `towards`, e.g. the room's inside, when
    given; both sides otherwise) are ray cast from the centre against the mesh (vertices (V, 3),
    faces (F, 3)); the most face-on one whose line of sight is free for `distance` metres wins,
    else the freest. Returns dict(eye (3,), direction (3,) unit from the eye to the centre,
    distance (m, shortened to stay in front of what blocks the view), free (m of free sight,
    inf when nothing is hit), tilt (degrees from the normal))."""
    c = np.asarray(centre, dtype=np.float64).reshape(3)
    n = np.asarray(normal, dtype=np.float64).reshape(3)
    n = n / np.linalg.norm(n) if np.linalg.norm(n) > 0 else np.array([0.0, 0.0, 1.0])
    sides = [n, -n]
    if towards is not None:
        sides.sort(key=lambda s: -np.dot(s, np.asarray(towards, dtype=np.float64) - c))
    helper = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(n, helper)
    u /= np.linalg.norm(u)
    w = np.cross(n, u)
    dirs, tilt_of = [], []
    for si, side in enumerate(sides):
        for t in tilts:
            for k in range(1 if t == 0 else azimuths):
                a = 2 * np.pi * k / azimuths
                r = np.cos(np.radians(t)) * side + np.sin(np.radians(t)) * (np.cos(a) * u + np.sin(a) * w)
                dirs.append(r / np.linalg.norm(r))
                tilt_of.append(t + (1000 if si and towards is not None else 0))  # the far side only when needed
    dirs = np.asarray(dirs)
    free = _cast(_index(vertices, faces), np.tile(c, (len(dirs), 1)) + 0.03 * dirs, dirs)
    tilt_of = np.asarray(tilt_of)
    ok = np.flatnonzero(free >= distance)
    if len(ok):
        i = ok[np.argmin(tilt_of[ok])]
    else:
        i = int(np.argmax(free))
    d = min(float(distance), 0.85 * float(free[i]))
    return dict(eye=c + d * dirs[i], direction=-dirs[i], distance=d, free=float(free[i]), tilt=float(tilt_of[i] % 1000))
