"""Thin things picked from above, executed: the remote (2 cm thick) from the coffee table
onto the sofa, the fork (2 cm) from the counter onto the kitchen table.

The grasp point of a thin object is ``THIN_GRASP`` over its bottom, the fingertips clear
of what it lies on; the free-finger check probes the fingers from their tips up (it
once probed 2 cm below them, so that every object thinner than 4 cm had "no finger yaw
free" of the table under it). Checked on the simulated poses after each run.

Not tested here, because it fails: the fork into the cutlery drawer. The plan opens
Drawer50 before the pick (one hand: open needs it free), and the open drawer, 0.43 m
out under the fork, leaves no base pose from which the arm reaches the fork.
"""

from __future__ import annotations

import numpy as np
import pytest
from resting import assert_rests_on_top, demo_run

from homekb.executor.primitives import FINGERTIP_BELOW, THIN_GRASP, grasp_height
from homekb.kb.namespaces import KNOWROB


@pytest.fixture(scope="module")
def remote_run():
    yield from demo_run("(on RemoteControl113 Sofa110)")


@pytest.fixture(scope="module")
def fork_run():
    yield from demo_run("(on DinnerFork83 KitchenTable100)")


def test_a_thin_object_is_grasped_with_the_fingertips_over_its_support():
    bottom, height = 0.45, 0.02
    point = grasp_height(bottom + height, height)
    assert point == pytest.approx(bottom + THIN_GRASP)
    assert point - FINGERTIP_BELOW > bottom + 0.005
    assert grasp_height(0.10, 0.10) == pytest.approx(0.07)  # a cup: 3 cm under its top


def test_the_remote_is_picked_and_its_goal_verified(remote_run):
    report = remote_run.report
    assert report.status == "success" and report.verified, report.reason
    picks = [s for s in report.steps if s.action == "pick-up"]
    assert len(picks) == 1 and picks[0].outcome == "succeeded"


def test_the_remote_lies_at_rest_on_the_sofa(remote_run):
    kb, world, start = remote_run.kb, remote_run.world, remote_run.start
    assert_rests_on_top(kb, world, KNOWROB.RemoteControl113, KNOWROB.Sofa110)
    moved = np.linalg.norm(world.object_pose(KNOWROB.RemoteControl113)[:2, 3]
                           - start[KNOWROB.RemoteControl113][:2, 3])
    assert moved > 0.5


def test_the_fork_is_picked_from_the_counter_and_lies_on_the_table(fork_run):
    kb, world, report, start = fork_run.kb, fork_run.world, fork_run.report, fork_run.start
    assert report.status == "success" and report.verified, report.reason
    assert_rests_on_top(kb, world, KNOWROB.DinnerFork83, KNOWROB.KitchenTable100)
    others = [o for o in start if o != KNOWROB.DinnerFork83]
    for obj in others:  # nothing else was knocked over or carried along
        shift = np.linalg.norm(world.object_pose(obj)[:3, 3] - start[obj][:3, 3])
        assert shift < 0.02, (obj, shift)
