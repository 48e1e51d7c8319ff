"""The point cloud of the Python layer: numpy arrays mirroring rq::PointCloud (bpy-free).

Positions are float32 relative to a float64 ``offset`` (survey coordinates do not fit float32);
``world_positions()`` adds it back in float64.
"""
import os
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from . import native


@dataclass
class PointCloud:
    positions: np.ndarray                      # (N, 3) float32, local to offset
    offset: np.ndarray = field(default_factory=lambda: np.zeros(3))  # (3,) float64
    colors: Optional[np.ndarray] = None        # (N, 3) uint8
    intensity: Optional[np.ndarray] = None     # (N,) float32
    normals: Optional[np.ndarray] = None       # (N, 3) float32
    station: Optional[np.ndarray] = None       # (N,) int32 index into stations
    stations: list = field(default_factory=list)  # dicts: position (3,) or None, transform (4, 4)
    labels: dict = field(default_factory=dict)    # name -> (N,) int32
    faces: Optional[np.ndarray] = None         # (F, 3) int32
    report: dict = field(default_factory=dict)    # what the reader saw (format, dropped, ...)

    def __len__(self):
        return int(self.positions.shape[0])

    def world_positions(self):
        return self.positions.astype(np.float64) + self.offset

    def attributes(self):
        names = [n for n in ("colors", "intensity", "normals", "station", "faces")
                 if getattr(self, n) is not None]
        return names + sorted(self.labels)

    def subset(self, index):
        """The points at `index` (indices or a boolean mask: copies; a slice: views); faces are dropped."""
        pick = lambda a: None if a is None else a[index]
        return PointCloud(
            positions=self.positions[index], offset=self.offset.copy(), colors=pick(self.colors),
            intensity=pick(self.intensity), normals=pick(self.normals), station=pick(self.station),
            stations=list(self.stations), labels={k: v[index] for k, v in self.labels.items()})

    def summary(self):
        """A JSON-ready description (what `python3 -m reliquary info --json` prints)."""
        n = len(self)
        lo = hi = None
        if n:  # float32 extremes plus the offset, in one native pass (numpy's axis-0 min is 10x slower)
            b = native.load().bounds(self.positions)
            if b["finite"]:
                lo = (b["min"].astype(np.float64) + self.offset).tolist()
                hi = (b["max"].astype(np.float64) + self.offset).tolist()
        stations = []
        for s in self.stations:
            pos = s.get("position")
            entry = {"position": None if pos is None else [float(v) for v in pos]}
            if s.get("name"):
                entry["name"] = s["name"]
            stations.append(entry)
        return {
            "points": n,
            "faces": 0 if self.faces is None else int(self.faces.shape[0]),
            "bbox_min": lo,
            "bbox_max": hi,
            "offset": [float(v) for v in self.offset],
            "attributes": self.attributes(),
            "stations": stations,
            "format": self.report.get("format"),
            "dropped_nonfinite": int(self.report.get("dropped_nonfinite", 0)),
            "no_return": int(self.report.get("no_return", 0)),
            "scans": int(self.report.get("scans", 1)),
        }


def station_arrays(c):
    """(station (N,) int32, station positions (S, 3) float32 in c's local frame) or None when
    the cloud has no per-point station or a station used by a point has no known position."""
    if c.station is None or not c.stations:
        return None
    used = np.unique(c.station)
    if used.size and (used.min() < 0 or used.max() >= len(c.stations)):
        return None
    if any(c.stations[int(s)].get("position") is None for s in used):
        return None
    positions = np.array([np.zeros(3) if s.get("position") is None else np.asarray(s["position"], float)
                          for s in c.stations]) - c.offset
    return c.station.astype(np.int32), positions.astype(np.float32)


def _native_path(path):
    """The path as bytes: any file name the OS allows, UTF-8 or not, reaches the native side."""
    return os.fsencode(os.fspath(path))


def read(path, offset=None, progress=None, scans=None):
    """Reads .pts/.ptx/.xyz/.txt/.csv/.ply/.e57. ``progress(f)`` in [0, 1]; returning False cancels.
    ``scans``: E57 only, the scans to read (names or 0-based indices); None = all."""
    if scans is not None:
        scans = [str(s) for s in scans]
    d = native.load().read_point_cloud(_native_path(path), offset=offset, progress=progress, scans=scans)
    return PointCloud(**d)


def write(path, cloud, progress=None, double_precision=None, e57_resolution=1e-4):
    """Writes binary little-endian .ply, Leica .pts or .e57 (by extension; ``e57_resolution``
    is the coordinate quantum in metres)."""
    native.load().write_point_cloud(
        _native_path(path), cloud.positions, offset=cloud.offset, colors=cloud.colors,
        intensity=cloud.intensity, normals=cloud.normals, station=cloud.station,
        stations=cloud.stations or None, labels=cloud.labels or None, faces=cloud.faces,
        double_precision=double_precision, progress=progress, e57_resolution=e57_resolution)
