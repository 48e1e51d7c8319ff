"""The checks on a new landmark (reliquary.landmark_check, bpy-free)."""
from reliquary.landmark_check import check_landmark

SQUARE = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.01]]


def test_a_landmark_on_the_plane_passes():
    c = check_landmark([0.3, 0.6, 0.01], [0.3, 0.6, 0.0], SQUARE)
    assert c["warnings"] == [] and c["suspect"] is None and c["plane_distance"] < 0.01


def test_off_the_plane_or_far_from_the_ray_hit_is_flagged():
    c = check_landmark([0.3, 0.6, 0.4], None, SQUARE)
    assert c["warnings"] == ["0.40 m off the plane of the other 4 landmarks"]
    c = check_landmark([0.3, 0.6, 0.0], [0.3, 0.6, 0.2], SQUARE)
    assert c["warnings"] == ["snapped 0.20 m from where the click met the cloud"]
    # three others cannot tell which one is off
    c = check_landmark([0.5, 0.5, 0.5], None, SQUARE[:3])
    assert c["warnings"] == ["0.50 m off the plane of the other 3 landmarks (or one of those is off)"]


def test_an_earlier_odd_one_is_named_not_the_new_one():
    c = check_landmark([0.3, 0.6, 0.0], None, [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.5]])
    assert c["warnings"] == [] and c["suspect"] == 3


def test_no_plane_test_for_nearly_collinear_landmarks():
    # a partition's landmarks up one vertical line: the plane could turn about it
    line = [[3.008, 4.10, 0.42], [3.004, 4.109, 1.09], [3.006, 4.098, 1.80]]
    assert check_landmark([3.0, 4.5, 2.6], None, line)["plane_distance"] is None
