"""`simulate --e57`: the simulated stations as one multi-scan E57 with poses (bpy-free).

The simulator writes OUT/scan.ply (world coordinates, a station id per point); this rewrites it
as OUT/scan.e57 with one data3D per station, each posed by its scanner-to-world transform, so
registration and large-scale tests can start from E57 input.
"""
import os

import numpy as np

from . import cloud as cloud_io
from .progress import TerminalProgress


def write_stations_e57(out_dir, stations, resolution=1e-4):
    c = cloud_io.read(os.path.join(out_dir, "scan.ply"))
    if c.station is None:
        raise ValueError("%s/scan.ply has no station ids" % out_dir)
    c.stations = [{"position": np.asarray(s["position"], dtype=np.float64),
                   "transform": np.asarray(s["pose"], dtype=np.float64),
                   "name": "station_%02d" % i} for i, s in enumerate(stations)]
    path = os.path.join(out_dir, "scan.e57")
    with TerminalProgress("writing " + path) as progress:
        cloud_io.write(path, c, progress=progress, e57_resolution=resolution)
    return path
