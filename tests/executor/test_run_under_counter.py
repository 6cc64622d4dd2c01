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
from rdflib import URIRef
from resting import assert_rests_on_top, demo_run

from homekb.executor.world import World
from homekb.kb.computables import IN, relations_of
from homekb.kb.namespaces import KNOWROB, local_name
from homekb.kb.store import KnowledgeBase

CEREAL, CUPBOARD, COUNTER = (KNOWROB.BreakfastCereal45, KNOWROB.Cupboard40,
                             KNOWROB.CounterTop80)
#: The others in the cupboard may move this far (metres).
MOVED_LIMIT = 0.02


def _in_the_cupboard(kb: KnowledgeBase, world: World) -> set[URIRef]:
    """What the KB has in the cupboard, of the simulated objects."""
    return {o for o in kb.derived.subjects(IN, CUPBOARD) if o in world.objects}


@pytest.fixture(scope="module")
def cereal_run():
    for run in demo_run("(on BreakfastCereal45 CounterTop80)", before=_in_the_cupboard):
        inside = run.before
        before = {o: run.start[o][:3, 3].copy() for o in inside - {CEREAL}}
        yield run.kb, run.world, run.report, inside, before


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
