"""What each station saw (bpy-free): its laser rays, for judging an insert.

An insert (a closing, a fill) is wrong where a station's laser went *through* it: a ray from the
station passes within `tolerance` of a point of the insert and ends on a return on the insert's
other side, farther than `tolerance` from its plane. The insert then covers space the scanner saw
to be empty -- an opening to the outside, or a gap in front of scanned surface it would hide
(issue 20: "a fill must never hide scanned surface"). The test needs no ray cast against the model
(a model full of small holes lets rays through everywhere) and no index of every scan point: per
station an index of its ray directions (unit vectors), at most `max_points` per station (a
deterministic random subset, thinned as the parts stream past, so out of core one spilled part is
in memory at a time and the views take at most 12 bytes x max_points per station).
"""
import numpy as np

from . import native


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

    def seen_through(self, points, normals, tolerance, reach=3.0, k=16):
        """Mask of `points` (N, 3) with unit `normals` (N, 3) of the insert there that a station saw
        through: one of its k rays nearest in direction crosses the insert's plane at `points`
        within reach x tolerance of the point and ends more than `tolerance` behind that plane.
        (A ray that crosses next to a closing's rim ends on the real surface, in the plane: not
        behind it, so rays passing beside an insert do not count.)
        Each (station, block of BLOCK points) is its own job, on threads (the kNN and numpy release
        the GIL): the blocks bound the temporary arrays, and a point's answer is its own."""
        import os
        from concurrent.futures import ThreadPoolExecutor

        q = np.asarray(points, np.float64).reshape(-1, 3)
        n = np.asarray(normals, np.float64).reshape(-1, 3)
        seen = np.zeros(len(q), bool)
        if len(q) == 0:
            return seen
        entries = self._indices()
        jobs = [(s, lo) for s, entry in enumerate(entries) if entry is not None for lo in range(0, len(q), BLOCK)]

        def job(item):
            s, lo = item
            index, rays, ranges = entries[s]
            d = q[lo:lo + BLOCK] - self.positions[s]
            ns = n[lo:lo + BLOCK]
            r = np.linalg.norm(d, axis=1)
            u = d / np.maximum(r, 1e-12)[:, None]
            idx, _ = index.knn(np.ascontiguousarray(u, np.float32), min(k, len(ranges)))
            idx = np.asarray(idx, np.int64)
            rd = rays[idx] / ranges[idx][..., None]                          # (N, k, 3) unit rays
            facing = np.einsum("nkj,nj->nk", rd, ns)
            plane = np.einsum("nj,nj->n", d, ns)                             # station to the plane along n
            with np.errstate(divide="ignore", invalid="ignore"):
                t = plane[:, None] / facing                                  # where each ray meets the plane
            cross = rd * t[..., None] - d[:, None, :]
            near = np.linalg.norm(cross, axis=2) < reach * tolerance
            behind = (ranges[idx] - t) * np.abs(facing) > tolerance          # the return beyond the plane
            hit = np.isfinite(t) & (t > 0) & near & behind
            return lo, hit.any(axis=1)

        threads = min(len(jobs), os.cpu_count() or 1)
        with ThreadPoolExecutor(max_workers=max(1, threads), thread_name_prefix="station-views") as pool:
            for lo, hit in pool.map(job, jobs):
                seen[lo:lo + len(hit)] |= hit
        return seen


BLOCK = 65536  # points per seen_through job (about 25 MB per (N, k, 3) temporary)
