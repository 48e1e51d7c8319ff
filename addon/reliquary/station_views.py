"""What each station saw (bpy-free): its laser rays, for judging an insert.

An insert (a closing, a fill) is wrong where a station's laser went *through* it: a ray from the
station to one of its returns crosses a triangle of the insert and the return lies more than
`tolerance` beyond that crossing (``pierced``: an exact ray cast of every kept ray against the
insert's triangles only). The insert then covers space the scanner saw to be empty -- an opening
to the outside, or a gap in front of scanned surface it would hide (issue 20: "a fill must never
hide scanned surface"). Rays that pass *beside* a small ragged closing in clutter do not count (an
earlier sampled test -- a ray crossing the insert's plane within 3 x `tolerance` of a sample point
-- counted them and refused most closings among bones and crania). ``supported`` tells where a
return lies on the insert (the scan supports it there). The tests need no ray cast against the
model (a model full of small holes lets rays through everywhere) and no index of every scan
point: per station its kept returns and an index of their directions (unit vectors), at most
`max_points` per station (a deterministic random subset, thinned as the parts stream past, so
out of core one spilled part is in memory at a time and the views take at most 12 bytes x
max_points per station).
"""
import numpy as np

from . import native
from .pipeline import check_progress


class StationViews:
    """The rays of the stations, in the model's frame; stations are added with their points."""

    def __init__(self, max_points=400000, seed=0):
        self.max_points = int(max_points)
        self.positions = np.zeros((0, 3), np.float64)
        self._points, self._keep = [], []  # per station: list of (M, 3) float32 returns; keep probability
        self._rng = np.random.default_rng(seed)
        self._index = None

    def _station(self, position):
        """The index of the station at `position` (one per distinct position: parts list theirs apart)."""
        position = np.asarray(position, np.float64)
        if len(self.positions):
            d = np.linalg.norm(self.positions - position, axis=1)
            if d.min() < 1e-4:
                return int(np.argmin(d))
        self.positions = np.vstack([self.positions, position])
        self._points.append([])
        self._keep.append(1.0)
        return len(self.positions) - 1

    def add(self, points, station, positions):
        """Adds scan points (N, 3) taken from stations `station` (N,), indices into `positions` (S, 3)."""
        points = np.asarray(points)
        station = np.asarray(station)
        positions = np.asarray(positions, np.float64).reshape(-1, 3)
        for local in np.unique(station):
            if local < 0 or local >= len(positions):
                continue
            s = self._station(positions[local])
            p = points[station == local]
            if self._keep[s] < 1.0:
                p = p[self._rng.random(len(p)) < self._keep[s]]
            self._points[s].append(np.ascontiguousarray(p, np.float32))
            while sum(len(x) for x in self._points[s]) > 2 * self.max_points:  # thin to half, keep halving
                self._points[s] = [x[self._rng.random(len(x)) < 0.5] for x in self._points[s]]
                self._keep[s] *= 0.5
        self._index = None

    def points(self, s):
        """The (M, 3) returns kept for station s."""
        return np.concatenate(self._points[s]) if self._points[s] else np.zeros((0, 3), np.float32)

    def _indices(self):
        if self._index is None:
            nat = native.load()
            self._index = []
            for s in range(len(self.positions)):
                p = self.points(s).astype(np.float64) - self.positions[s]
                r = np.linalg.norm(p, axis=1)
                ok = r > 1e-6
                p, r = p[ok], r[ok]
                self._index.append(None if len(p) == 0 else
                                   (nat.PointIndex(np.ascontiguousarray(p / r[:, None], np.float32)), p, r))
        return self._index

    def pierced(self, vertices, faces, tolerance, progress=None):
        """Per face of the mesh (vertices (V, 3), faces (F, 3)): (through, ending), how many kept
        station rays cross it and end on a return more than `tolerance` beyond the crossing (the
        face covers space a laser went through: an opening, or scanned surface behind it), and
        how many end on it (within `tolerance` of the crossing: the scan supports it). One ray
        cast per kept return against these faces only (Embree), so the cost is the returns kept
        (at most max_points per station), not the scan's size."""
        faces = np.ascontiguousarray(faces, np.int32).reshape(-1, 3)
        through = np.zeros(len(faces), np.int64)
        ending = np.zeros(len(faces), np.int64)
        if len(faces) == 0 or len(self.positions) == 0:
            return through, ending
        nat = native.load()
        index = nat.MeshIndex(np.ascontiguousarray(vertices, np.float32), faces)
        for s in range(len(self.positions)):
            check_progress(progress, s / len(self.positions))
            p = self.points(s)
            if not len(p):
                continue
            o = self.positions[s].astype(np.float32)
            d = p - o
            r = np.linalg.norm(d, axis=1)
            ok = r > tolerance
            d, r = d[ok], r[ok]
            hit = index.ray_cast(np.broadcast_to(o, d.shape).copy(), np.ascontiguousarray(d / r[:, None], np.float32),
                                 t_max=np.float32(np.inf))
            t, tri = np.asarray(hit["distances"]), np.asarray(hit["triangles"])
            met = tri >= 0
            through += np.bincount(tri[met & (t < r - tolerance)], minlength=len(faces))
            ending += np.bincount(tri[met & (np.abs(t - r) <= tolerance)], minlength=len(faces))
        return through, ending

    def supported(self, points, tolerance, k=8):
        """Mask of `points` (N, 3) with a kept return within `tolerance`: some station's k rays
        nearest in direction end there (the scan supports a surface through the point)."""
        q = np.asarray(points, np.float64).reshape(-1, 3)
        out = np.zeros(len(q), bool)
        for s, entry in enumerate(self._indices()):
            if entry is None or not len(q):
                continue
            index, rays, ranges = entry
            d = q - self.positions[s]
            u = d / np.maximum(np.linalg.norm(d, axis=1), 1e-12)[:, None]
            idx, _ = index.knn(np.ascontiguousarray(u, np.float32), min(k, len(ranges)))
            gap = np.linalg.norm(rays[np.asarray(idx, np.int64)] - d[:, None, :], axis=2)
            out |= gap.min(axis=1) < tolerance
        return out
