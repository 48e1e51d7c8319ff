"""The workflow layer and `reliquary reconstruct` (the full run against the Blender one is
tests/blender/test_reconstruct_workflow2.py)."""
import json
import os

import numpy as np
import pytest

from reliquary import project as project_io
from reliquary import workflow
from reliquary.settings import HolesSettings, MeshSettings

ROOM = os.path.join(os.path.dirname(__file__), "..", "..", "assets", "sample", "room_project.json")


def room(tmp_path, **changes):
    data = json.load(open(ROOM))
    data["scans"][0]["path"] = os.path.abspath(os.path.join(os.path.dirname(ROOM), data["scans"][0]["path"]))
    data.update(changes)
    path = tmp_path / "room.json"
    path.write_text(json.dumps(data))
    return path


def test_workflow_i_steps_and_component_settings(tmp_path):
    project = project_io.load(room(tmp_path))
    run = workflow.Run()
    clouds = workflow.read_scans(project, run)
    workflow.pose(project, clouds, run)
    mats, fits = workflow.planes(project, clouds, run)
    parts = workflow.segment(project, clouds, run)
    assert [s["step"] for s in run.steps] == ["import", "pose", "planes", "segment"]
    assert list(parts)[0] == "plinth" and set(parts) == {"plinth", "ground", "wall-west", "wall-east", "wall-south",
                                                         "wall-north"}
    assert sum(len(c) for c in parts.values()) == run.steps[0]["points_in"]
    assert all(f["rms"] < 0.01 for f in fits.values())
    assert not workflow.wants_model(project)
    settings = workflow.component_settings(project)
    # no remainder_mesh: the remainder is meshed with the defaults, last
    assert [n for n, _, _ in settings] == [c["name"] for c in project["components"]] + [project["remainder"]]
    assert all(m == MeshSettings() and h == HolesSettings() for _, m, h in settings)


def test_holes_step_returns_each_insert_apart(tmp_path):
    project = project_io.load(room(tmp_path))
    run = workflow.Run()
    clouds = workflow.read_scans(project, run)
    parts = workflow.segment(project, clouds, run)
    ground = parts["ground"]
    mesh = workflow.mesh(ground, {"size": 0.03, "radii": [2, 4], "min_component": 20})
    h = workflow.holes(ground, mesh, {"close_max_edges": 30, "fill": [{"face": "auto"}]})
    kinds = [k for k, _, _ in h.inserts]
    assert kinds == ["close", "fill"] and sum(h.classes().values()) == len(h.found)
    assert all(np.allclose(m.offset, mesh.offset) for _, _, m in h.inserts)


def test_reconstruct_command_bad_project_is_one_line(cli, tmp_path):
    r = cli("reconstruct", tmp_path / "missing.json", "--out", tmp_path / "out")
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "missing.json" in r.stderr
    bad = room(tmp_path, components=[{"name": "x", "planes": [{"plane": "nope"}]}])
    r = cli("reconstruct", bad, "--out", tmp_path / "out")
    assert r.returncode == 2 and "components[0].planes[0].plane" in r.stderr and "Traceback" not in r.stderr
    bad = room(tmp_path, finish={"tau": -1})
    r = cli("reconstruct", bad, "--out", tmp_path / "out")
    assert r.returncode == 2 and "finish.tau: expected" in r.stderr


def test_reconstruct_command_workflow_i_only_writes_the_report(cli, tmp_path):
    out = tmp_path / "out"
    r = cli("reconstruct", room(tmp_path), "--out", out)
    assert r.returncode == 0, r.stderr
    report = json.load(open(out / "report.json"))
    assert [s["step"] for s in report["steps"]] == ["import", "pose", "planes", "segment"]
    assert report["components"]["ground"] > 1000 and "model" not in report
    assert not list(out.glob("*.ply"))
