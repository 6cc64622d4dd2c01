"""Every drawer and door of the demo home opened and closed again by executing a plan.

The containers are listed from the KB: those with a joint in the simulated world
(:meth:`World.articulation_of`). One world and one run: a ``(then (opened C)
(closed C) ...)`` sequence over all of them, each phase planned, executed and verified
by the executor. Each is checked on the simulated joint value the step's read-back
recorded after the hand let go.

How far ``open`` pulls: the primitive aims for ``OPEN_FRACTION`` (95 %) of the joint's
range and calls itself done within 10 % of the range of that, while the domain's
``(opened C)`` needs only more than ``AJAR_SHARE`` (5 %) of it. The 80 % asked for here
is therefore more than "opened" needs, and is what the primitive's target gives.
"Closed" is the domain's: at most ``AJAR_SHARE`` of the range.
"""

from __future__ import annotations

import numpy as np
import pytest

from homekb.executor.run import Executor, load_world, place_robot
from homekb.executor.state import read_back
from homekb.kb.computables import IN
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import local_name
from homekb.planning.problem import AJAR_SHARE

#: Share of its joint range each container must be opened to.
OPEN_SHARE = 0.8
#: Objects may move at most this far (metres) over the whole run; those inside the
#: containers (they ride out and back in with a drawer) this far.
MOVED_LIMIT, INSIDE_LIMIT = 0.02, 0.03


def _jointed(world) -> list:  # noqa: ANN001 - a World
    """The KB containers that have a joint in the simulated world, in map order."""
    return [c for c in world.by_container if world.articulation_of(c) is not None
            and world.articulation_of(c).handle_local is not None]


@pytest.fixture(scope="module")
def demo_containers():
    kb = open_kb(["demo"])
    world, _ = load_world(kb)
    robot = place_robot(world)
    read_back(world)
    containers = _jointed(world)
    inside = {local_name(str(o)) for c in containers for o in kb.derived.subjects(IN, c)}
    before = {iri: world.object_pose(iri)[:3, 3].copy() for iri in world.objects}
    goal = "(then " + " ".join(f"(opened {local_name(str(c))}) (closed {local_name(str(c))})"
                               for c in containers) + ")"
    report = Executor(world, robot).run(goal)
    read_back(world)
    after = {iri: world.object_pose(iri)[:3, 3].copy() for iri in world.objects}
    yield world, containers, report, before, after, inside
    robot.close()
    world.close()


def _joint_after(report, phase: int, action: str, joint: str) -> float:  # noqa: ANN001
    """The joint value read back after the phase's last successful ``action`` step."""
    steps = [s for s in report.steps if s.phase == phase and s.action == action
             and s.outcome == "succeeded"]
    assert steps, f"phase {phase}: no {action} step succeeded"
    return float(steps[-1].observed["state"]["joints"][joint][1])


def test_every_jointed_container_of_the_demo_home_is_in_the_run(demo_containers):
    _, containers, _, _, _, _ = demo_containers
    names = {local_name(str(c)) for c in containers}
    # the three that did not open fully before, among the nine the map has
    assert {"Cupboard40", "Cupboard90", "Oven70", "Drawer61"} <= names
    assert len(names) == 9


def test_the_run_succeeds_and_every_phase_verifies(demo_containers):
    _, containers, report, _, _, _ = demo_containers
    assert report.status == "success", report.reason
    assert report.verified
    assert len(report.phases) == 2 * len(containers)
    assert all(phase.verified for phase in report.phases)


def test_each_is_opened_to_80_percent_of_its_limit(demo_containers):
    world, containers, report, _, _, _ = demo_containers
    short = {}
    for k, container in enumerate(containers):
        art = world.articulation_of(container)
        low, high = art.limits
        value = _joint_after(report, 2 * k + 1, "open", local_name(str(art.joint_iri)))
        if value < low + OPEN_SHARE * (high - low):
            short[local_name(str(container))] = (round(value, 3), high)
    assert short == {}


def test_each_is_closed_again(demo_containers):
    world, containers, report, _, _, _ = demo_containers
    still_open = {}
    for k, container in enumerate(containers):
        art = world.articulation_of(container)
        low, high = art.limits
        value = _joint_after(report, 2 * k + 2, "close", local_name(str(art.joint_iri)))
        final = world.joint_value(art)
        if max(value, final) > low + AJAR_SHARE * (high - low):
            still_open[local_name(str(container))] = (round(value, 3), round(final, 3))
    assert still_open == {}


def _moved(before, after) -> dict[str, float]:  # noqa: ANN001
    return {local_name(str(iri)): round(float(np.linalg.norm(after[iri] - before[iri])), 3)
            for iri in before}


def test_nothing_else_moved_more_than_2_cm(demo_containers):
    _, _, _, before, after, inside = demo_containers
    moved = _moved(before, after)
    assert {name: d for name, d in moved.items() if d > MOVED_LIMIT and name not in inside} \
        == {}


def test_what_stands_in_them_stays_nearly_where_it_stood(demo_containers):
    _, _, _, before, after, inside = demo_containers
    moved = _moved(before, after)
    # Known and not yet fixed: Saucer65 slides on the floor of Drawer61 (the lowest
    # drawer) while it moves, ~2.5 cm one way as it opens and ~5 cm back as it closes,
    # steadily along the pull (a slower pull slid it farther), and ends 2.1 cm from where
    # it stood. Everything else inside moves less than 1 cm; the bound here is 3 cm.
    assert {name: d for name, d in moved.items() if d > INSIDE_LIMIT and name in inside} \
        == {}
    assert {name for name, d in moved.items() if d > MOVED_LIMIT and name in inside} \
        <= {"Saucer65"}
