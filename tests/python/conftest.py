import os
import subprocess
import sys

import pytest

SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
ADDON_DIR = os.path.join(SOURCE_DIR, "addon")
if ADDON_DIR not in sys.path:
    sys.path.insert(0, ADDON_DIR)


def run_cli(*args, check=None):
    """Runs `python3 -m reliquary ARGS` with the add-on on PYTHONPATH; returns CompletedProcess."""
    env = dict(os.environ, PYTHONPATH=ADDON_DIR)
    return subprocess.run([sys.executable, "-m", "reliquary", *map(str, args)],
                          capture_output=True, text=True, env=env)


@pytest.fixture
def cli():
    return run_cli


@pytest.fixture
def source_dir():
    return SOURCE_DIR


def wait_until_running(process, timeout=30):
    """Waits until a `python3 -m reliquary` child runs Reliquary's own code (numpy is loaded): a
    Ctrl-C during Python's start-up, before any of our code, is out of the CLI's reach."""
    import time
    deadline = time.monotonic() + timeout
    while process.poll() is None and time.monotonic() < deadline:
        try:
            with open("/proc/%d/maps" % process.pid) as f:
                if "_multiarray_umath" in f.read():
                    return
        except OSError:
            return
        time.sleep(0.005)
