"""The plan-and-execute loop's goal handling and monitoring rules, without a simulation."""

from __future__ import annotations

import numpy as np
import pytest

from homekb.executor import monitor
from homekb.executor.run import describe_step, split_sequence, write_png
from homekb.executor.state import HOLDING, ROBOT
from homekb.kb.errors import InputError
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import KNOWROB
from homekb.planning.goals import parse_formula
from homekb.planning.household import plan_household


@pytest.fixture(scope="module")
def demo():
    return open_kb(["demo"])


def test_a_sequence_splits_into_its_goals():
    assert split_sequence("(then (opened Drawer50) (closed Drawer50))") == [
        "(opened Drawer50)", "(closed Drawer50)"]
    assert split_sequence("(THEN (in Cup81 Drawer50) tidy)") == ["(in Cup81 Drawer50)", "tidy"]
    assert split_sequence("(and (in Cup81 Drawer50))") == ["(and (in Cup81 Drawer50))"]
    assert split_sequence("tidy") == ["tidy"]
    assert split_sequence({"object": "Cup81"}) == [{"object": "Cup81"}]


@pytest.mark.parametrize("text, words", [
    ("(then (opened Drawer50)", "unbalanced"),
    ("(then)", "at least one"),
    ("(then (opened Drawer50)) (closed Drawer50)", "after the end"),
    ("(then (then (opened Drawer50)))", "do not nest"),
])
def test_a_malformed_sequence_is_bad_input(text, words):
    with pytest.raises(InputError, match=words):
        split_sequence(text)


def test_steps_read_with_kb_names_and_without_base_places():
    base = "http://homekb.org/ns#BasePlace-CounterTop80"
    cup, counter = str(KNOWROB.Cup81), str(KNOWROB.CounterTop80)
    assert describe_step("pick-up", [cup, counter, base]) == "pick-up Cup81 CounterTop80"
    assert describe_step("navigate", ["http://homekb.org/ns#RobotStart", base]) == \
        "navigate to BasePlace-CounterTop80"


def test_expected_effects_are_the_plan_actions_observable_effects(demo):
    answer = plan_household(demo, "(in Cup81 Drawer50)")
    hp = answer.problem
    effects = {}
    for ai in answer.result.plan.actions:
        effects.setdefault(ai.action.name, set(map(str, monitor.expected_effects(hp, ai))))
    assert effects["open"] == {"(opened Drawer50)"}
    assert effects["close"] == {"(not (opened Drawer50))"}
    # a pick: holding, no free hand; its (not (on ...)) is left to (holding ...)
    assert effects["pick-up"] == {"(holding Cup81)", "(not (hand-free))"}
    assert effects["place-in"] == {"(in Cup81 Drawer50)", "(hand-free)",
                                   "(not (holding Cup81))"}
    assert all(str(e).startswith("(robot-at BasePlace-") for e in
               monitor.expected_effects(hp, answer.result.plan.actions[0]))


def test_facts_and_goals_evaluate_in_the_kb(demo):
    assert monitor.holds(demo, "on", (KNOWROB.Cup81, KNOWROB.CounterTop80))
    assert not monitor.holds(demo, "in", (KNOWROB.Cup81, KNOWROB.Drawer50))
    assert monitor.holds(demo, "in", (KNOWROB.Cup67, KNOWROB.Drawer13))
    assert not monitor.holds(demo, "opened", (KNOWROB.Drawer50,))
    assert monitor.holds(demo, "hand-free", ())
    goal = parse_formula(demo, "(and (on Cup81 CounterTop80) (or (opened Drawer50) "
                               "(not (holding Cup81))))")
    assert monitor.evaluate(demo, goal)
    failing = parse_formula(demo, "(and (on Cup81 CounterTop80) (in Cup81 Drawer50))")
    assert not monitor.evaluate(demo, failing)
    assert monitor.unmet(demo, failing) == ["(in Cup81 Drawer50)"]
    mismatch = monitor.check(demo, [monitor.Expectation("in", (KNOWROB.Cup81,
                                                               KNOWROB.Drawer50))])
    assert len(mismatch) == 1 and "Cup81 is on CounterTop80" in str(mismatch[0])


def test_holding_is_read_from_the_robot_individual():
    kb = open_kb(["demo"])
    kb.tell(ROBOT, HOLDING, KNOWROB.Cup81)
    assert monitor.holds(kb, "holding", (KNOWROB.Cup81,))
    assert not monitor.holds(kb, "hand-free", ())
    assert "the hand holds Cup81" in monitor.describe(kb, "in", (KNOWROB.Cup81,
                                                                 KNOWROB.Drawer50))


def test_a_stuck_joint_makes_its_drawer_unopenable_for_the_planner():
    kb = open_kb(["demo"])
    monitor.record_stuck(kb, KNOWROB.Slider52)
    answer = plan_household(kb, "(in Cup81 Drawer50)")
    assert answer.status == "no-plan"
    assert "Drawer50" in answer.message and "stuck" in answer.message


def test_not_seen_records_use_the_observation_vocabulary():
    from homekb.kb.observe import not_seen

    kb = open_kb(["demo"])
    monitor.record_not_seen(kb, KNOWROB.Cup81, [KNOWROB.CounterTop80], 12.0)
    assert not_seen(kb, KNOWROB.Cup81) == [KNOWROB.CounterTop80]
    monitor.forget_not_seen(kb, KNOWROB.Cup81)
    assert not_seen(kb, KNOWROB.Cup81) == []


def test_png_files_are_valid(tmp_path):
    image = np.zeros((4, 6, 3), dtype=np.uint8)
    image[1, 2] = (255, 0, 0)
    path = tmp_path / "x.png"
    write_png(path, image)
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    assert int.from_bytes(data[16:20], "big") == 6 and int.from_bytes(data[20:24], "big") == 4


def test_a_door_left_ajar_is_open_for_the_planner_and_gets_closed():
    from homekb.kb.articulation import set_joint
    from homekb.planning.problem import is_opened

    kb = open_kb(["demo"])
    set_joint(kb, KNOWROB.Hinge22, 0.6)  # the refrigerator door, 38 % open
    assert is_opened(kb, KNOWROB.Refrigerator20)
    answer = plan_household(kb, "(closed Refrigerator20)")
    assert [s["action"] for s in answer.steps][-1] == "close"
    set_joint(kb, KNOWROB.Hinge22, 0.05)  # within 5 % of closed
    assert not is_opened(kb, KNOWROB.Refrigerator20)


def test_a_replan_with_the_object_in_the_hand_starts_from_holding_it():
    kb = open_kb(["demo"])
    kb.tell(ROBOT, HOLDING, KNOWROB["CowsMilk-Product101"])
    answer = plan_household(kb, "(in CowsMilk-Product101 Refrigerator20)")
    actions = [s["action"] for s in answer.steps if s["action"] != "navigate"]
    assert answer.status == "solved", answer.message
    # the hand must be free to open the door: put the milk down, open, take it again
    assert actions == ["place-on", "open", "pick-up", "place-in", "close"]
