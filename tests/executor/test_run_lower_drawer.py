"""A cup put into the bottom drawer of the stack, executed: Cup81 from the counter into
Drawer61. A drawer pulled out is put into from above; the put comes in from the front
only for a container under a door let down in front of it (see test_run_dishwasher).
One world and one run of ``(in Cup81 Drawer61)``; checked on the simulated pose."""

from __future__ import annotations

import pytest
from resting import assert_upright_inside, demo_run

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
    assert_upright_inside(drawer_run.kb, drawer_run.world, CUP, DRAWER)
