"""fit_patch (paper Fig. 10) on the simulated chapel's vault (committed sample assets/chapel).

A hole of radius 0.2 m is cut in the ball-pivoting mesh of a piece of the barrel vault; the patch
is a copy of the mesh 0.75 m along the vault's axis (small holes closed), moved over the hole and
left 3 cm / 3 degrees off, as a user would in Blender. Scored with the evaluator against the
truth's roof. The full figures over several placements: tests/bench/bench_patch_fill.py.
"""
import os

import numpy as np
import pytest

from reliquary import cloud as cloud_io
from reliquary import native

HOLE_C = np.array([4.2, 2.25])
SHIFT = 0.75
TAU = 0.01


def rotation(deg, axis):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    t = np.radians(deg)
    return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K


@pytest.fixture(scope="module")
def vault(source_dir_path):
    rq = native.load()
    assets = os.path.join(source_dir_path, "assets", "chapel")
    s = cloud_io.read(os.path.join(assets, "scan.ply"))
    tr = cloud_io.read(os.path.join(assets, "truth.ply"))
    P = s.positions
    box = (s.labels["part"] == 0) & (P[:, 2] > 3.0) & (P[:, 0] > 3.6) & (P[:, 0] < 5.6) & \
          (P[:, 1] > 1.0) & (P[:, 1] < 3.5)
    V = P[box]
    st = np.array([x["position"] for x in s.stations], np.float32) - s.offset.astype(np.float32)
    N = rq.estimate_normals(V, k=16, station=s.station[box], station_positions=st, orientation="stations")
    F = rq.ball_pivoting(V, N)["faces"]
    cen = V[F].mean(axis=1)
    MF = F[np.linalg.norm(cen[:, :2] - HOLE_C, axis=1) >= 0.2]
    pf = F[np.linalg.norm(cen[:, :2] - (HOLE_C + [SHIFT, 0]), axis=1) < 0.3]
    used = np.unique(pf)
    remap = -np.ones(len(V), np.int64)
    remap[used] = np.arange(len(used))
    ch = rq.close_holes(V[used] - np.array([SHIFT, 0, 0], np.float32), remap[pf].astype(np.int32), max_edges=60)
    PV, PF = ch["vertices"].astype(np.float32), ch["faces"].astype(np.int32)
    c = PV.mean(axis=0)
    PV = ((PV - c) @ rotation(3.0, (0.3, 1.0, 0.2)).T + c + np.array([0.01, -0.02, 0.02])).astype(np.float32)
    TV = (tr.positions.astype(np.float64) + tr.offset - s.offset).astype(np.float32)
    TF = tr.faces
    tpart = tr.labels["part"][TF[:, 0]]
    tcen = TV[TF].mean(axis=1)
    hole_f = TF[(tpart == 0) & (tcen[:, 2] > 3.0) & (np.linalg.norm(tcen[:, :2] - HOLE_C, axis=1) < 0.2)]
    rim = max(rq.find_holes(PV, PF), key=lambda h: h["edges"])["loop"]
    return dict(rq=rq, V=V, MF=MF, PV=PV, PF=PF, TV=TV, roof_f=TF[tpart == 0], hole_f=hole_f, rim=rim)


@pytest.fixture(scope="module")
def source_dir_path():
    return os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def score(v, PVx):
    rq = v["rq"]
    gap = rq.MeshIndex(v["V"], v["MF"]).closest_points(PVx[v["rim"]])["distances"]
    prec = rq.evaluate(PVx, v["PF"], v["TV"], v["roof_f"], tau=TAU, samples=50000)["precision"]
    VV = np.concatenate([v["V"], PVx]).astype(np.float32)
    FF = np.concatenate([v["MF"], v["PF"] + len(v["V"])]).astype(np.int32)
    rec = rq.evaluate(VV, FF, v["TV"], v["hole_f"], tau=TAU, samples=50000)["recall"]
    return float(np.percentile(gap, 95)), prec, rec, 2 * prec * rec / max(prec + rec, 1e-12)


def test_patch_over_a_hole_in_the_vault(vault):
    rq = vault["rq"]
    assert len(vault["hole_f"]) > 10 and len(vault["rim"]) > 50
    gap0, _, _, f0 = score(vault, vault["PV"])
    assert gap0 > 0.02 and f0 < 0.5  # placed by hand: off the vault
    rigid = rq.fit_patch(vault["PV"], vault["PF"], vault["V"], vault["MF"], deform=False)
    full = rq.fit_patch(vault["PV"], vault["PF"], vault["V"], vault["MF"])
    gap_r, prec_r, rec_r, f_r = score(vault, rigid["vertices"])
    gap_f, prec_f, rec_f, f_f = score(vault, full["vertices"])
    assert f_r > 0.99 and f_f > 0.99  # on the true vault, filling the hole
    assert prec_f > 0.99 and rec_f > 0.99
    assert full["constraints"] > 100
    # CSRBF zips the rim: well below rigid ICP alone, and below the scanner-noise-level tau
    assert gap_f < 0.5 * gap_r and gap_f < 0.005


def test_patch_errors_on_the_vault(vault):
    rq = vault["rq"]
    far = vault["PV"] + np.array([0, 0, 2.0], np.float32)  # 2 m below the vault: nothing near
    with pytest.raises(ValueError, match="too far"):
        rq.fit_patch(far, vault["PF"], vault["V"], vault["MF"])
    with pytest.raises(ValueError, match="empty"):
        rq.fit_patch(vault["PV"], vault["PF"], np.zeros((0, 3), np.float32), np.zeros((0, 3), np.int32))
    bad = vault["PF"].copy()
    bad[0, 0] = len(vault["PV"]) + 5
    with pytest.raises(ValueError, match="out of range"):
        rq.fit_patch(vault["PV"], bad, vault["V"], vault["MF"])
