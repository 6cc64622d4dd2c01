"""A book brought from deep in the sofa's seat, executed: ``bring Book111`` on the demo
home (what ``homekb ask "bring me the book from the sofa" --run`` carries out).

The book (0.22 x 0.15 x 0.03 m) is too wide for the hand, so it is picked by its rim
(:meth:`Primitives._rim_pick`). It lies 0.22 m in from the sofa's back edge and farther
from the others: in front, the base (kept 0.37 m off the seat by its footprint) leaves
the book's far rim beyond the arm. Its first pull starts from behind the sofa, the arm
nearly stretched (``PULL_REACHES``), a drive round the sofa's end away; the book, lying
askew, turns against the open fingers and comes less far than the hand, and later
strokes pull what is left, each capped so that it cannot tip over the edge (on this run
the pull over the back edge stalls short and the book ends up pulled over the sofa's
end). Which edge it leaves by is not checked here; that it is held and brought is. One
world and one run; checked on the simulated poses after it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from resting import demo_run

from homekb.executor.search_run import START_TOLERANCE
from homekb.executor.state import held_object
from homekb.kb.namespaces import KNOWROB

BOOK, SOFA = KNOWROB.Book111, KNOWROB.Sofa110


@pytest.fixture(scope="module")
def book_run():
    yield from demo_run("bring Book111", lambda kb, world: (world.robot.x, world.robot.y))


def test_the_book_is_picked_by_its_rim_from_the_sofa_and_the_goal_verified(book_run):
    report = book_run.report
    assert report.status == "success" and report.verified, report.reason
    picks = [s for s in report.steps if s.action.startswith("pick")]
    assert [s.outcome for s in picks] == ["succeeded"]
    assert "by its rim" in picks[0].message and str(SOFA) in picks[0].args


def test_the_book_is_held_by_its_rim_at_the_start_off_the_sofa(book_run):
    world, robot, start = book_run.world, book_run.robot, book_run.start
    assert held_object(world) == BOOK and robot.grasp is not None and robot.grasp.rim
    assert math.dist((robot.x, robot.y), book_run.before) <= START_TOLERANCE
    pose = world.object_pose(BOOK)
    assert math.dist(pose[:2, 3], (robot.x, robot.y)) < 0.5  # over the chassis
    assert np.linalg.norm(pose[:2, 3] - start[BOOK][:2, 3]) > 1.5  # away from the sofa
    assert pose[2, 3] > start[BOOK][2, 3] + 0.1  # carried, not on the seat
    others = [o for o in start if o != BOOK]
    for obj in others:  # nothing else was moved (the remote on the same seat)
        shift = np.linalg.norm(world.object_pose(obj)[:3, 3] - start[obj][:3, 3])
        assert shift < 0.02, (obj, shift)
