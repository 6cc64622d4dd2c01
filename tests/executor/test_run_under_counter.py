"""A pick from a cupboard under the counter, executed: the cereal onto the counter top.

BreakfastCereal45 stands in Cupboard40, a cupboard under CounterTop80. Opened, the
cupboard's door stands beside the robot between the mast camera and the cereal, and the
counter top hangs 0.54 m over the cereal's top, too low for the arm to swing down onto it
from above (it ran into the counter's edge). The executor looks again from where nothing
blocks the view (:meth:`Primitives.view_stance`) and the pick goes in level under the
counter from the front (:meth:`Primitives._go_in_under`). One world and one run of
``(on BreakfastCereal45 CounterTop80)``; checked on the simulated poses after it.
"""

from __future__ import annotations

import numpy as np
import pytest
from resting import assert_rests_on_top

from homekb.executor.run import Executor, load_world, place_robot
from homekb.executor.state import read_back
from homekb.kb.computables import IN, relations_of
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import KNOWROB, local_name

CEREAL, CUPBOARD, COUNTER = (KNOWROB.BreakfastCereal45, KNOWROB.Cupboard40,
                             KNOWROB.CounterTop80)
#: The others in the cupboard may move this far (metres).
MOVED_LIMIT = 0.02


@pytest.fixture(scope="module")
def cereal_run():
    kb = open_kb(["demo"])
    world, _ = load_world(kb)
    robot = place_robot(world)
    read_back(world)
    inside = {o for o in kb.derived.subjects(IN, CUPBOARD) if o in world.objects}
    before = {o: world.object_pose(o)[:3, 3].copy() for o in inside - {CEREAL}}
    report = Executor(world, robot).run("(on BreakfastCereal45 CounterTop80)")
    yield kb, world, report, inside, before
    robot.close()
    world.close()


def test_the_cereal_starts_in_the_cupboard_under_the_counter(cereal_run):
    kb, _, _, inside, _ = cereal_run
    relations = relations_of(kb)
    cupboard, counter = relations.box(CUPBOARD), relations.box(COUNTER)
    assert CEREAL in inside
    # the counter top is right over the cupboard
    assert abs(counter.center[2] - counter.half[2] - cupboard.center[2] - cupboard.half[2]) \
        <= 0.01
    local = counter.rotation.T @ (cupboard.center - counter.center)
    assert np.all(np.abs(local[:2]) <= counter.half[:2])


def test_the_run_picks_the_cereal_and_its_goal_is_verified(cereal_run):
    _, _, report, _, _ = cereal_run
    assert report.status == "success", report.reason
    assert report.verified
    assert [s.outcome for s in report.steps if s.action == "pick-from"] == ["succeeded"]


def test_the_cereal_rests_upright_on_the_counter_top(cereal_run):
    kb, world, _, _, _ = cereal_run
    assert_rests_on_top(kb, world, CEREAL, COUNTER)


def test_the_others_in_the_cupboard_stay_where_they_were(cereal_run):
    _, world, _, _, before = cereal_run
    assert before
    moved = {local_name(str(o)): round(float(np.linalg.norm(world.object_pose(o)[:3, 3] - xyz)),
                                       3) for o, xyz in before.items()}
    assert {name: d for name, d in moved.items() if d > MOVED_LIMIT} == {}
