"""The walkthrough's start view, the hole viewpoint and the walker (bpy-free, native ray casts)."""
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "web"))
from room import box_room  # noqa: E402

from reliquary import native  # noqa: E402

pytestmark = pytest.mark.skipif(not native.available(), reason="needs the native module")


def _with_box(v, f, lo, hi):
    """A closed axis-aligned box [lo, hi] added to a mesh (outward faces)."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    c = np.array([[lo[0], lo[1], lo[2]], [hi[0], lo[1], lo[2]], [hi[0], hi[1], lo[2]], [lo[0], hi[1], lo[2]],
                  [lo[0], lo[1], hi[2]], [hi[0], lo[1], hi[2]], [hi[0], hi[1], hi[2]], [lo[0], hi[1], hi[2]]])
    q = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
    tri = [(a, b, c_) for a, b, c_, d in q] + [(a, c_, d) for a, b, c_, d in q]
    return np.vstack([v, c]), np.vstack([f, len(v) + np.array(tri)])


def test_camera_stands_in_the_open_and_looks_along_the_free_line():
    from reliquary.walkthrough import walkthrough_view

    v, f, _ = box_room(size=(8.0, 4.0, 3.0), cells=0.2, shelf=False)
    # a 1.2 m high box of bones in the middle of the floor, where the old camera stood
    v, f = _with_box(v, f, (3.4, 1.4, 0.0), (4.6, 2.6, 1.2))
    view = walkthrough_view(v, f)
    x, y, z = view["location"]
    assert abs(z - 1.6) < 1e-6 and view["floor_z"] == pytest.approx(0.0, abs=1e-6)
    assert not (3.4 - 0.25 < x < 4.6 + 0.25 and 1.4 - 0.25 < y < 2.6 + 0.25), view  # not on or against the box
    assert view["clearance"] > 0.5, view
    # along the room's long axis (8 m), past the box: at least 3 m of free sight ahead
    assert abs(view["direction"][0]) > 0.9 and view["free_distance"] > 3.0, view


def test_camera_refuses_a_model_without_a_floor():
    from reliquary.walkthrough import walkthrough_view

    with pytest.raises(ValueError, match="no horizontal surface"):
        walkthrough_view(np.array([[0, 0, 0], [0, 1, 0], [0, 0, 1.0]]), np.array([[0, 1, 2]]))


def test_hole_viewpoint_goes_around_what_blocks_the_view():
    from reliquary.walkthrough import open_viewpoint

    v, f, _ = box_room(size=(6.0, 4.0, 3.0), cells=0.25, shelf=False)
    hole = dict(centre=[3.0, 0.01, 0.8], normal=[0.0, 1.0, 0.0], distance=1.5, towards=[3.0, 2.0, 1.5])
    assert open_viewpoint(v, f, **hole)["tilt"] == 0  # nothing in the way: face-on
    vb, fb = _with_box(v, f, (2.5, 0.4, 0.0), (3.5, 0.9, 1.4))  # a box of bones in front of the hole
    view = open_viewpoint(vb, fb, **hole)
    assert view["tilt"] > 0 and view["free"] >= 1.5 and view["distance"] == pytest.approx(1.5), view
    eye = view["eye"]
    assert 0 < eye[1] < 4 and not (2.5 < eye[0] < 3.5 and 0.4 < eye[1] < 0.9), view
    # the line from the eye to the hole misses the box
    t = np.linspace(0, 1, 200)[:, None]
    line = eye + t * (np.asarray(hole["centre"]) - eye)
    inside = (line[:, 0] > 2.5) & (line[:, 0] < 3.5) & (line[:, 1] > 0.4) & (line[:, 1] < 0.9) & (line[:, 2] < 1.4)
    assert not inside.any()


def test_walker_stops_at_walls_and_follows_the_floor():
    from reliquary.walkthrough import BODY_RADIUS, Walker

    v, f, _ = box_room(size=(6.0, 4.0, 3.0), cells=0.25, shelf=False)
    v, f = _with_box(v, f, (2.0, 0.0, 0.0), (3.0, 4.0, 0.2))  # a 20 cm step across the room
    w = Walker(v, f)
    p = np.array([1.0, 2.0, 1.6])
    for _ in range(100):
        p = w.step(p, (0.1, 0.0))
    assert 6.0 - BODY_RADIUS - 0.11 < p[0] < 6.0 - BODY_RADIUS + 1e-6 and p[2] == pytest.approx(1.6, abs=1e-4)
    p = np.array([2.5, 2.0, 1.6])
    assert w.step(p, (0.0, 0.0))[2] == pytest.approx(1.8, abs=1e-4)  # on the step: eye 1.6 above it
    p = w.step(np.array([1.0, 2.0, 1.6]), (0.1, 0.1))
    q = np.array([1.0, 3.6, 1.6])
    for _ in range(10):
        q = w.step(q, (0.1, 0.1))  # diagonally into the y = 4 wall: slides along it
    assert q[0] > 1.5 and q[1] < 4.0 - BODY_RADIUS + 1e-6
