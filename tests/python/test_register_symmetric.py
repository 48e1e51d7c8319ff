"""Registration in a room that is its own 180-degree twin but for one cupboard.

The room (8 x 4 x 3 m: boards along both long walls, two stacks placed point-symmetrically about
the centre) maps onto itself when turned 180 degrees about the vertical line through its centre;
only a cupboard in the south-east corner breaks the symmetry. Four ray-cast stations, each written
in its own frame with its scanner position, so every pair that mixes the two halves has a twin
that fits the walls, boards and stacks as well as the truth, and stations 1-2 and 0-3 find only
their twin (the twin of one sits next to the other, so it overlaps more than the truth). The twin
puts the cupboard (about 1 % of the points) where the other scanner looked through (free space);
the pairs that found the truth and the joins of groups (every pair across) must carry every
station to its true pose. On main before the joins (free space at 5 %, one hypothesis per pair)
stations 2 and 3 came out on the twin, 4.6 m and 6.6 m off.

Seeds tried with these settings: 4, 5, 6 all right (<= 0.7 mm); 7: station 1 left unregistered
(its only pairs with the truth were refused), never wrong.
"""
import numpy as np

from reliquary import registration
from reliquary.pipeline import rotation_about

ROOM = (np.zeros(3), np.array([8.0, 4.0, 3.0]))
BOXES = [  # (lo, hi) solids inside the room
    ((0.5, 0.0, 0.96), (7.5, 0.4, 1.0)),    # board on the south wall
    ((0.5, 3.6, 0.96), (7.5, 4.0, 1.0)),    # board on the north wall (its 180-degree twin)
    ((0.5, 0.0, 1.96), (7.5, 0.4, 2.0)),
    ((0.5, 3.6, 1.96), (7.5, 4.0, 2.0)),
    ((1.5, 0.9, 0.0), (2.5, 1.9, 1.0)),     # a stack ...
    ((5.5, 2.1, 0.0), (6.5, 3.1, 1.0)),     # ... and its twin
    ((7.2, 0.45, 0.0), (7.8, 0.95, 1.8)),   # the cupboard: the one asymmetric thing
]
STATIONS = [(1.0, 3.0, 1.5), (3.5, 1.3, 1.5), (4.8, 2.6, 1.6), (7.0, 2.0, 1.4)]


def scan(station, step_deg, rng):
    """World points of a station: the nearest hit along a grid of rays (azimuth x elevation
    -45..90 deg) beyond 0.4 m, 1 mm range noise."""
    az = np.radians(np.arange(0, 360, step_deg) + rng.uniform(0, step_deg))
    el = np.radians(np.arange(-45, 90, step_deg))
    A, E = np.meshgrid(az, el)
    d = np.stack([np.cos(E) * np.cos(A), np.cos(E) * np.sin(A), np.sin(E)], -1).reshape(-1, 3)
    c = np.asarray(station, float)
    lo, hi = ROOM
    with np.errstate(divide="ignore", invalid="ignore"):
        exits = (np.where(d > 0, hi, lo) - c) / d
        exits[~np.isfinite(exits)] = np.inf
        best = exits.min(axis=1)
        for blo, bhi in BOXES:
            t1, t2 = (np.array(blo) - c) / d, (np.array(bhi) - c) / d
            tn = np.max(np.where(np.isnan(t1), -np.inf, np.minimum(t1, t2)), axis=1)
            tf = np.min(np.where(np.isnan(t1), np.inf, np.maximum(t1, t2)), axis=1)
            ok = (tn <= tf) & (tn > 0.4)
            best = np.where(ok & (tn < best), tn, best)
    hit = np.isfinite(best) & (best > 0.4)
    t = best[hit] + rng.normal(scale=0.001, size=hit.sum())
    return c + t[:, None] * d[hit]


def _stations(seed):
    """Scans in their own frames (Scan objects as registration.load_scans makes) and the truth."""
    rng = np.random.default_rng(seed)
    scans, truth = [], []
    for i, st in enumerate(STATIONS):
        world = scan(st, 0.5 + 0.1 * i, rng)
        G = np.eye(4)  # file coordinates -> world
        G[:3, :3] = rotation_about(rng.normal(size=3), np.radians(rng.uniform(0, 180)))
        G[:3, 3] = rng.uniform(-2, 2, size=3)
        inv = np.linalg.inv(G)
        local = world @ inv[:3, :3].T + inv[:3, 3]
        view = inv[:3, :3] @ np.asarray(st, float) + inv[:3, 3]
        origin = np.round(local.mean(axis=0), 1)
        scans.append(registration.Scan("s%d.ply" % i, 0, "s%d" % i, None, (local - origin).astype(np.float32),
                                       origin, np.eye(4), view - origin))
        truth.append(G)
    return scans, truth


def test_the_twin_room_registers_every_station():
    scans, truth = _stations(seed=4)
    r = registration.register(scans, options={"fine_voxel": 0.03, "fine_points": 8000})
    for i, (s, sc, G) in enumerate(zip(r["scans"], scans, truth)):
        assert s["registered"], (i, [l["status"] for l in r["links"]])
        want = np.linalg.inv(truth[0]) @ G  # file coordinates of i -> file coordinates of 0
        P = sc.local.astype(np.float64) + sc.origin
        M = np.asarray(s["matrix"])
        rms = np.sqrt(np.mean(np.sum((P @ M[:3, :3].T + M[:3, 3] - (P @ want[:3, :3].T + want[:3, 3])) ** 2, 1)))
        assert rms < 0.003, (i, rms)
