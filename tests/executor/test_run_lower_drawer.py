"""A cup put into the bottom drawer of the stack, executed: Cup81 from the counter into
Drawer61. A drawer pulled out is put into from above; the put comes in from the front
only for a container under a door let down in front of it (see test_run_dishwasher).
One world and one run of ``(in Cup81 Drawer61)``; checked on the simulated pose."""

from __future__ import annotations

import numpy as np
import pytest
from resting import demo_run

from homekb.kb.computables import relations_of
from homekb.kb.namespaces import KNOWROB

CUP, DRAWER = KNOWROB.Cup81, KNOWROB.Drawer61


@pytest.fixture(scope="module")
def drawer_run():
    yield from demo_run("(in Cup81 Drawer61)")


def test_the_run_puts_the_cup_in_the_bottom_drawer_and_verifies(drawer_run):
    report = drawer_run.report
    assert report.status == "success", report.reason
    assert report.verified


def test_the_cup_is_inside_the_drawer_box(drawer_run):
    kb, world = drawer_run.kb, drawer_run.world
    box = relations_of(kb).box(DRAWER)
    local = box.rotation.T @ (world.object_pose(CUP)[:3, 3] - box.center)
    assert np.all(np.abs(local) <= box.half), local
    assert world.object_pose(CUP)[2, 2] > 0.99
