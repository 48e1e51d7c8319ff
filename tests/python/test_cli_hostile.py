"""Property test of the whole CLI against a hostile user (issue 13), fixed seed.

For every subcommand (found from the parser itself, so a new command is covered or the test says
how to feed it): random bad option values, and each family of bad files in each input position,
give exit 2 with one line naming the option or the file; Ctrl-C at a random moment gives 130 (or
0 when the work was done). Never a traceback, never a changed input (hash before and after),
never a temporary file left or a half-written output under the final name.

Bad arguments and files run in process (cli.main) to stay fast; Ctrl-C runs real processes.
"""
import argparse
import contextlib
import hashlib
import io
import json
import os
import random
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from conftest import ADDON_DIR, wait_until_running
from reliquary import cli, cloud
from reliquary.cloud import PointCloud

SEED = 13
TRIALS_PER_COMMAND = 10
UB_PTX = ("DTMzMzMzMzMzMzMzMzMzMzMwMzMyCjAKMCAwIDAKMSAwIDAKMCAxIDAKMCAwIDEKMSAwIDAgMAowIDEgMCAwCjAgMCAx"
          "IDAKMCAwIDAgMQoAMwohTgAAAAAAAAAAAAAAADIKMQ==")

# Positional and required arguments by dest: what a valid call passes ("cloud", "mesh", ... are
# files made below; "out.ply" an output; "dir" an output folder).
ROLE = {
    "path": "cloud", "input": "cloud", "source": "cloud", "target": "mesh", "mesh": "mesh",
    "points": "cloud", "patch": "mesh", "planes": "planes", "output": "out.ply", "out_dir": "dir",
    "reference": "mesh", "tau": "0.02", "project": "project", "out": "dir", "model": "mesh",
    "scans": "cloud", "poses": "out.json",
}
# Exit codes of a valid call besides 0: register's 3 says a scan could not be registered (the flat
# test grid has nothing to register by), which is its honest answer, not a failure of the CLI.
VALID_RC = {"register": (0, 3)}
# Extra options that keep a valid call quick.
QUICK = {
    "simulate": ["--points", "2000", "--no-station-files", "--no-pts"],
    "evaluate": ["--samples", "2000"],
    "sample": ["--voxel", "0.05"],
    "smooth": ["--radius", "0.2"],
}
FREE_TEXT = {"title"}  # options where any text is a fine value
INPUT_ROLES = {"cloud", "mesh", "planes", "project"}
JSON_ROLES = {"planes", "project"}


def grid(side=12, step=0.05):
    i, j = np.meshgrid(np.arange(side), np.arange(side), indexing="ij")
    P = np.stack([i.ravel() * step, j.ravel() * step, 0.01 * np.sin(i.ravel() + j.ravel())], 1).astype(np.float32)
    faces = []
    for a in range(side - 1):
        for b in range(side - 1):
            v = a * side + b
            faces += [[v, v + side, v + 1], [v + 1, v + side, v + side + 1]]
    colors = np.full((len(P), 3), 200, np.uint8)
    normals = np.tile(np.array([[0, 0, 1]], np.float32), (len(P), 1))
    return P, np.asarray(faces, np.int32), colors, normals


@pytest.fixture(scope="module")
def world(tmp_path_factory):
    d = tmp_path_factory.mktemp("hostile")
    P, F, C, N = grid()
    files = {}
    files["cloud"] = str(d / "cloud.ply")
    cloud.write(files["cloud"], PointCloud(positions=P, colors=C, normals=N))
    files["mesh"] = str(d / "mesh.ply")
    cloud.write(files["mesh"], PointCloud(positions=P, colors=C, normals=N, faces=F))
    files["planes"] = str(d / "planes.json")
    with open(files["planes"], "w") as f:
        json.dump({"planes": {"cut": {"point": [0.25, 0, 0], "normal": [1, 0, 0]}},
                   "components": {"left": [{"plane": "cut", "keep": "negative"}]}}, f)
    files["project"] = str(d / "project.json")  # Workflow I only: one scan, one component
    with open(files["project"], "w") as f:
        json.dump({"version": 2, "name": "grid", "scans": [{"name": "grid", "path": files["cloud"]}],
                   "landmarks": {"cut": [[0.25, 0, 0], [0.25, 1, 0], [0.25, 0, 1]]},
                   "planes": [{"name": "cut", "landmarks": "cut"}],
                   "components": [{"name": "left", "planes": [{"plane": "cut", "keep": "negative"}]}]}, f)
    bad = d / "bad"
    bad.mkdir()
    fam = {}

    def put(name, data):
        path = bad / name
        with open(path, "wb") as f:
            f.write(data)
        fam[name] = str(path)

    rng = random.Random(SEED)
    xyz = b"property float x\nproperty float y\nproperty float z\n"
    put("empty.ply", b"")
    put("empty.pts", b"")
    put("truncated.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 9\n" + xyz + b"end_header\n" + b"\0" * 20)
    put("garbage.pts", bytes(rng.randrange(256) for _ in range(300)))
    put("latin1.xyz", b"1 2 3\n\xe9\xe8 5 6\n")
    put("nul.xyz", b"1 2 3\n4 5\x00 6\n")
    put("station.ply", b"ply\nformat ascii 1.0\nelement vertex 2\n" + xyz + b"property int station\nend_header\n"
                       b"0 0 0 0\n1 0 0 5000000\n")
    import base64
    put("ub.ptx", base64.b64decode(UB_PTX))
    nan_mesh = b"ply\nformat ascii 1.0\nelement vertex 3\n" + xyz + \
        b"element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"
    put("nanmesh.ply", nan_mesh)
    put("lying.ply", b"ply\nformat ascii 1.0\nelement vertex 5\n" + xyz + b"end_header\n1 2 3\n")
    put("bad.json", b'{"planes": {"cut": {"point": [1' + b"0" * 400 + b', 0, 0], "normal": [1, 0, 0]}}, '
                    b'"components": {"a": [{"plane": "cut"}]}}')
    put("notjson.json", b"\xff\xfe{not json")
    os.mkfifo(bad / "fifo.pts")
    fam["fifo.pts"] = str(bad / "fifo.pts")
    (bad / "folder.ply").mkdir()
    fam["folder.ply"] = str(bad / "folder.ply")
    fam["missing.ply"] = str(bad / "missing.ply")
    fam["caf\udce9.pts"] = os.fsdecode(os.fsencode(str(bad)) + b"/caf\xe9.pts")  # not UTF-8, missing
    return {"dir": d, "files": files, "bad": fam}


def commands():
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return sub.choices


def digests(paths):
    out = {}
    for p in paths:
        if os.path.isfile(p):
            with open(p, "rb") as f:
                out[p] = hashlib.sha256(f.read()).hexdigest()
    return out


def valid_call(name, parser, world, out_dir):
    """argv of a quick valid call, and {position: role} of its file arguments."""
    args, roles = [name], {}
    for action in parser._actions:
        if action.option_strings and not action.required:
            continue
        if isinstance(action, argparse._HelpAction):
            continue
        role = ROLE.get(action.dest)
        assert role is not None, "test_cli_hostile: say how to feed %s's %r (ROLE)" % (name, action.dest)
        if role in world["files"]:
            value = world["files"][role]
        elif role in ("out.ply", "out.json"):
            value = os.path.join(out_dir, role)
        elif role == "dir":
            value = os.path.join(out_dir, "outdir")
        else:
            value = role
        if action.option_strings:
            args.append(action.option_strings[0])
        roles[len(args)] = role
        args.append(value)
        if action.nargs == "+":  # several inputs (register's scans): the same file twice
            args.append(value)
    return args + QUICK.get(name, []), roles


def run_main(argv):
    err, out = io.StringIO(), io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
        try:
            rc = cli.main(argv)
        except SystemExit as exc:  # argparse
            rc = exc.code
    return rc, err.getvalue()


def check_one_line(rc, err, argv, must_name):
    assert "Traceback" not in err, (argv, err)
    assert rc == 2, (argv, rc, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1, (argv, err)
    assert any(n in lines[0] for n in must_name), (argv, must_name, err)


def check_outputs(out_dir):
    """No temporary file left; whatever is under a final name is complete."""
    for root, dirs, files in os.walk(out_dir):
        for f in files:
            assert not f.startswith("."), "temporary file left: " + os.path.join(root, f)
            path = os.path.join(root, f)
            if f.endswith((".ply", ".pts")):
                cloud.read(path)  # raises on a half-written file
            elif f.endswith(".json"):
                with open(path) as fh:
                    json.load(fh)


def bad_values(action, rng):
    """Values that must be refused for this option."""
    if action.choices:
        return ["bogus", "", "nan"]
    kind = None
    if action.type is not None:
        try:
            action.type("2.5")
            kind = "float"
        except (argparse.ArgumentTypeError, ValueError, TypeError):
            kind = "int"
    if kind == "int":
        values = ["2147483648", "-2147483649", "99999999999", "1.5", "nan", "abc", ""]
    elif kind == "float":
        values = ["nan", "abc", "", "1,2", "--", "0x1p", "-1e400"]
    else:
        return ["nan", "", "-1", "a,b", "\udcff"]  # free text: numbers lists, planes, paths

    def refused(v):
        try:
            action.type(v)
        except (argparse.ArgumentTypeError, ValueError, TypeError):
            return True
        return False
    return [v for v in values if refused(v)]  # "1,2" is a fine list of radii


def test_bad_arguments_and_files_give_one_line(world, tmp_path):
    rng = random.Random(SEED)
    protected = list(world["files"].values()) + [p for p in world["bad"].values() if os.path.isfile(p)]
    before = digests(protected)
    checked = 0
    for name, parser in sorted(commands().items()):
        base_out = tmp_path / name
        base_out.mkdir()
        argv, roles = valid_call(name, parser, world, str(base_out))
        rc, err = run_main(argv)
        assert rc in VALID_RC.get(name, (0,)), ("the valid call fails", argv, err)
        check_outputs(base_out)
        # Random bad option values.
        options = [a for a in parser._actions if a.option_strings and a.nargs is None
                   and not isinstance(a, argparse._HelpAction) and a.dest not in ROLE and a.dest not in FREE_TEXT]
        for _ in range(TRIALS_PER_COMMAND if options else 0):
            action = rng.choice(options)
            value = rng.choice(bad_values(action, rng))
            out = tmp_path / ("%s-%d" % (name, checked))
            out.mkdir()
            bad_argv = valid_call(name, parser, world, str(out))[0] + [action.option_strings[-1], value]
            rc, err = run_main(bad_argv)
            names = list(action.option_strings)
            if action.type is None and not action.choices:  # a file option may name the file instead
                names.append("'%s'" % value.encode("utf-8", "surrogateescape").decode("utf-8", "backslashreplace"))
            check_one_line(rc, err, bad_argv, names)
            check_outputs(out)
            checked += 1
        # Each bad-file family in each input position.
        for position, role in roles.items():
            if role not in INPUT_ROLES:
                continue
            for family, path in sorted(world["bad"].items()):
                if role in JSON_ROLES and not family.endswith(".json") and family != "missing.ply":
                    continue
                if role not in JSON_ROLES and family.endswith(".json"):
                    continue
                out = tmp_path / ("%s-%d" % (name, checked))
                out.mkdir()
                bad_argv = valid_call(name, parser, world, str(out))[0]
                bad_argv[position] = path
                rc, err = run_main(bad_argv)
                shown = os.path.basename(path).encode("utf-8", "surrogateescape").decode("utf-8", "backslashreplace")
                check_one_line(rc, err, bad_argv, [shown])
                check_outputs(out)
                checked += 1
    assert digests(protected) == before  # no input ever changed
    assert checked > 200


def test_ctrl_c_at_a_random_moment(world, tmp_path):
    rng = random.Random(SEED)
    protected = list(world["files"].values())
    before = digests(protected)
    env = dict(os.environ, PYTHONPATH=ADDON_DIR)
    for name, parser in sorted(commands().items()):
        out = tmp_path / name
        out.mkdir()
        argv = valid_call(name, parser, world, str(out))[0]
        p = subprocess.Popen([sys.executable, "-m", "reliquary"] + argv, env=env,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        # From when Reliquary's own code runs (numpy loaded: Python's start-up, before any of our
        # code, is out of reach), a random moment of the command's work.
        wait_until_running(p)
        time.sleep(rng.uniform(0.0, 0.5))
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=60)
        err = err.decode("utf-8", "replace")
        assert b"Traceback" not in err.encode(), (argv, err)
        assert p.returncode in VALID_RC.get(name, (0,)) + (130,), (argv, p.returncode, err)
        if p.returncode == 130:
            assert err.strip().splitlines()[-1] == "reliquary: cancelled", err
        check_outputs(out)
    assert digests(protected) == before
