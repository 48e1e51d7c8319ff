"""Workflow I on the simulated chapel: the sample project's segmentation, scored point by point
against the simulator's `part` labels (the paper's components, section 3.2)."""
import json
import os

import numpy as np
import pytest

from reliquary import cloud as cloud_io
from reliquary import project as project_io

CHAPEL = os.path.join(os.path.dirname(__file__), "..", "..", "assets", "chapel")
PROJECT = os.path.join(CHAPEL, "project.json")
# the simulator's part ids (native/include/reliquary/tls_simulator.h)
PARTS = ["roof", "entrance", "ground", "wall-shelf-1", "wall-shelf-2", "wall-shelf-3", "wall-shelf-4",
         "wall-shelf-5", "box-1", "box-2"]


@pytest.fixture(scope="module")
def scored():
    if not os.path.isfile(PROJECT) or not os.path.isfile(os.path.join(CHAPEL, "scan.ply")):
        pytest.skip("the simulated chapel sample (assets/chapel/scan.ply, project.json) is not here")
    p = project_io.load(PROJECT)
    clouds = [cloud_io.read(s["path"], offset=p["offset"]) for s in p["scans"]]
    labels, names = project_io.segment_project(p, clouds)
    predicted = np.concatenate([np.asarray([PARTS.index(names[k]) for k in range(len(names))])[lab]
                                for lab in labels])
    truth = np.concatenate([c.labels["part"] for c in clouds])
    return p, predicted, truth


def test_every_component_is_a_part_of_the_chapel():
    if not os.path.isfile(PROJECT):
        pytest.skip("assets/chapel/project.json is not here")
    with open(PROJECT) as f:
        p = json.load(f)
    assert sorted([c["name"] for c in p["components"]] + [p["remainder"]]) == sorted(PARTS)
    assert all(len(v) >= 3 for v in p["landmarks"].values())


def test_segmentation_matches_the_parts(scored):
    p, predicted, truth = scored
    accuracy = float((predicted == truth).mean())
    per_part = {PARTS[k]: float((predicted[truth == k] == k).mean()) for k in np.unique(truth)}
    print("chapel segmentation: %.4f of %d points right; per part %s" % (
        accuracy, len(truth), {k: round(v, 4) for k, v in per_part.items()}))
    assert accuracy >= 0.98, (accuracy, per_part)
    assert min(per_part.values()) >= 0.9, per_part
