"""fit_patch (paper Fig. 10) on the simulated chapel's vault (committed sample assets/chapel).

A hole of radius 0.2 m is cut in the ball-pivoting mesh of a piece of the barrel vault; the patch
is a copy of the mesh 0.75 m along the vault's axis (small holes closed), moved over the hole and
left 3 cm / 3 degrees off, as a user would in Blender. Scored with the evaluator against the
truth's roof. The full figures over several placements: tests/bench/bench_patch_fill.py.
"""
import os
import sys

import numpy as np
import pytest

from reliquary import native

TAU = 0.01


@pytest.fixture(scope="module")
def vault(source_dir_path):
    """The bench's vault scene (one construction for both), the patch left 3 cm / 3 degrees off."""
    sys.path.insert(0, os.path.join(source_dir_path, "tests", "bench"))
    from bench_patch_fill import vault_scene

    from reliquary.pipeline import rotation_about

    rq = native.load()
    v = vault_scene(rq)
    PV = v["PV"]
    c = PV.mean(axis=0)
    v["PV"] = ((PV - c) @ rotation_about((0.3, 1.0, 0.2), np.radians(3.0)).T + c + np.array([0.01, -0.02, 0.02])).astype(np.float32)
    v["rq"] = rq
    return v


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
