"""The spatial rules on KnowRob's spatial fixture numbers, rotated scenes and corner cases."""

import numpy as np
import pytest

from homekb.kb import spatial
from homekb.kb.spatial import Box, rotation_z, translation

CUPBOARD = ((1, 1, 0.5), (1, 1, 1))
CUPS = {"cup1": (1.25, 0.75, 1.05), "cup2": (1, 1, 1.05), "cup3": (1, 1, 0.5)}


def scene(angle_deg: float = 0.0) -> tuple[dict[str, Box], np.ndarray]:
    turn = rotation_z(np.radians(angle_deg))
    boxes = {"cupboard1": Box.from_pose(turn @ translation(*CUPBOARD[0]), *CUPBOARD[1])}
    for name, position in CUPS.items():
        boxes[name] = Box.from_pose(turn @ translation(*position), 0.1, 0.1, 0.1)
    return boxes, turn


@pytest.mark.parametrize("angle", [0, 30, 45])
def test_knowrob_fixture_answers_hold_in_rotated_scenes(angle):
    b, view = scene(angle)
    assert spatial.in_center(b["cup3"], b["cupboard1"])
    assert spatial.inside(b["cup3"], b["cupboard1"])
    assert spatial.on_top(b["cup1"], b["cupboard1"])
    assert spatial.in_front(b["cup1"], b["cup2"], view)
    assert spatial.above(b["cup1"], b["cupboard1"], view)
    assert spatial.above(b["cup1"], b["cupboard1"])  # 'above' does not depend on yaw
    assert spatial.left_of(b["cup2"], b["cup1"], view)
    assert not spatial.left_of(b["cup1"], b["cup2"], view)
    # and what must not hold
    assert not spatial.inside(b["cup1"], b["cupboard1"])
    assert not spatial.on_top(b["cup3"], b["cupboard1"])
    assert not spatial.in_front(b["cup2"], b["cup1"], view)


def test_directional_relations_depend_on_the_viewpoint():
    b, _ = scene(0)
    behind_the_scene = rotation_z(np.pi)  # an observer on the other side
    assert spatial.in_front(b["cup1"], b["cup2"])
    assert not spatial.in_front(b["cup1"], b["cup2"], behind_the_scene)
    assert spatial.left_of(b["cup1"], b["cup2"], behind_the_scene)


def test_rotated_cupboard_corner_cases_need_the_exact_rule():
    cupboard = Box.from_pose(rotation_z(np.radians(45)) @ translation(0, 0, 0.5), 1, 1, 1)
    # Near a corner of the rotated cupboard: inside it, but outside the box KnowRob
    # would test (the unrotated +-0.5 m extents plus 5 cm slack).
    in_corner = Box.from_pose(translation(0.62, 0, 0.5), 0.05, 0.05, 0.05)
    # Inside those unrotated extents, but outside the rotated cupboard.
    outside = Box.from_pose(translation(0.45, 0.45, 0.5), 0.05, 0.05, 0.05)
    assert spatial.inside(in_corner, cupboard)
    assert not spatial.inside(outside, cupboard)
    knowrob_style = Box.from_pose(translation(0, 0, 0.5), 1, 1, 1)
    assert not spatial.inside(in_corner, knowrob_style)
    assert spatial.inside(outside, knowrob_style)


def test_on_requires_contact_within_tolerance():
    table = Box.from_pose(translation(0, 0, 0.35), 1, 1, 0.7)
    resting = Box.from_pose(translation(0, 0, 0.75), 0.1, 0.1, 0.1)
    hovering = Box.from_pose(translation(0, 0, 0.95), 0.1, 0.1, 0.1)
    beside = Box.from_pose(translation(0.6, 0, 0.75), 0.1, 0.1, 0.1)
    assert spatial.on_top(resting, table)
    assert not spatial.on_top(hovering, table)
    assert spatial.above(hovering, table)
    assert not spatial.on_top(beside, table)


def test_near_uses_closest_points():
    a = Box.from_pose(translation(0, 0, 0.5), 1, 1, 1)
    b = Box.from_pose(translation(1.4, 0, 0.5), 0.2, 0.2, 0.2)
    assert spatial.distance(a, b) == pytest.approx(0.8)
    assert not spatial.near(a, b)
    c = Box.from_pose(translation(0.9, 0, 0.5), 0.2, 0.2, 0.2)
    assert spatial.near(a, c)
