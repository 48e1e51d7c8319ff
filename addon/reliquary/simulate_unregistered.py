"""Unregistered stations for the simulator (bpy-free): `simulate OUT --unregistered DEG,M`.

Each station of OUT/scan.ply is written to OUT/unregistered/station_NN.ply in its own scanner
frame, turned by up to DEG degrees about a random axis and moved by up to M metres (seeded), with
its scanner position as a PLY station comment; scene.json gets the true poses (file coordinates ->
world, row-major 4x4), so a registration can be scored against them.
"""
import os

import numpy as np

from . import cloud as cloud_io
from .cloud import PointCloud
from .pipeline import rotation_about


def parse(text):
    """'DEG,M' -> (degrees, metres)."""
    try:
        deg, metres = (float(v) for v in text.split(","))
    except ValueError:
        raise ValueError("--unregistered: expected DEG,M (e.g. 180,2), got %r" % text)
    if not (0 <= deg <= 180 and metres >= 0):
        raise ValueError("--unregistered: expected DEG in [0, 180] and M >= 0, got %r" % text)
    return deg, metres


def perturbations(count, deg, metres, seed):
    """`count` rigid motions: a uniform random axis, angle uniform in [0, deg], a shift of uniform
    random direction and length in [0, metres]."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        Q = np.eye(4)
        Q[:3, :3] = rotation_about(rng.normal(size=3), np.radians(deg) * rng.uniform())
        d = rng.normal(size=3)
        Q[:3, 3] = d / np.linalg.norm(d) * metres * rng.uniform()
        out.append(Q)
    return out


def write_unregistered(out_dir, station_poses, deg, metres, seed, progress=None):
    """Writes OUT/unregistered/station_NN.ply; returns the scene.json entry.

    station_poses: per station the simulator's scanner -> world pose (4, 4)."""
    scan = cloud_io.read(os.path.join(out_dir, "scan.ply"), progress=progress)
    folder = os.path.join(out_dir, "unregistered")
    os.makedirs(folder, exist_ok=True)
    files, poses = [], []
    for i, (P, Q) in enumerate(zip(station_poses, perturbations(len(station_poses), deg, metres, seed + 7))):
        P = np.asarray(P, dtype=np.float64)
        to_file = Q @ np.linalg.inv(P)          # world -> file coordinates
        truth = np.linalg.inv(to_file)          # file coordinates -> world
        idx = np.flatnonzero(scan.station == i)
        part = scan.subset(idx)
        world = part.world_positions()
        local = world @ to_file[:3, :3].T + to_file[:3, 3]
        c = PointCloud(positions=local.astype(np.float32), colors=part.colors, intensity=part.intensity,
                       station=np.zeros(len(idx), np.int32), stations=[{"position": Q[:3, 3].copy()}],
                       labels=dict(part.labels))
        name = "unregistered/station_%02d.ply" % i
        cloud_io.write(os.path.join(out_dir, name), c)
        files.append(name)
        poses.append([[float(v) for v in row] for row in truth])
    return {"max_deg": deg, "max_m": metres, "files": files,
            "poses": poses, "poses_are": "file coordinates -> world, row-major 4x4"}
