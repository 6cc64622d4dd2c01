"""A satisficing plan's drives through places where nothing is done, merged into one."""

from __future__ import annotations

import pytest
from unified_planning.plans import ActionInstance, SequentialPlan

from homekb.kb.maps import open_kb
from homekb.kb.namespaces import KNOWROB
from homekb.planning.household import plan_household
from homekb.planning.problem import build_problem
from homekb.planning.shortcuts import merged_drives, shortcut
from homekb.planning.solve import solve, validate

DEMO_TASK = "(and (in Cup81 Drawer50) (in CowsMilk-Product101 Refrigerator20))"


@pytest.fixture(scope="module")
def demo():
    kb = open_kb(["demo"])
    kb.refresh()
    return kb


def _names(plan: SequentialPlan) -> list[str]:
    """Each step as ``action(local names)``."""
    return [f"{ai.action.name}("
            f"{', '.join(str(p).rsplit('#', 1)[-1] for p in ai.actual_parameters)})"
            for ai in plan.actions]


def test_the_demo_tasks_satisficing_plan_drives_straight_and_costs_less(demo):
    hp = build_problem(demo, DEMO_TASK)
    raw = solve(hp.problem)
    merged = shortcut(hp, raw)
    drives = [i for i, ai in enumerate(merged.plan.actions) if ai.action.name == "navigate"]
    assert all(b != a + 1 for a, b in zip(drives, drives[1:], strict=False)), \
        _names(merged.plan)
    assert validate(hp.problem, merged.plan)[0]
    assert merged.cost <= raw.cost
    # what the planner is asked for is what plan_household answers
    answer = plan_household(demo, DEMO_TASK)
    assert answer.cost == merged.cost
    assert [s["action"] for s in answer.steps] == [ai.action.name for ai in merged.plan.actions]


def test_a_detour_and_a_round_trip_are_cut(demo):
    hp = build_problem(demo, "(on Cup81 KitchenTable100)")
    problem = hp.problem
    navigate, pick, put = (problem.action(n) for n in ("navigate", "pick-up", "place-on"))
    base = hp.basemap.base_of
    start, sofa, counter, table = (hp.objects[iri] for iri in (
        hp.basemap.start, base[KNOWROB.Sofa110], base[KNOWROB.CounterTop80],
        base[KNOWROB.KitchenTable100]))
    cup, counter_top, kitchen_table = (hp.objects[KNOWROB[n]] for n in (
        "Cup81", "CounterTop80", "KitchenTable100"))
    detour = SequentialPlan([
        ActionInstance(navigate, (start, sofa)), ActionInstance(navigate, (sofa, counter)),
        ActionInstance(pick, (cup, counter_top, counter)),
        ActionInstance(navigate, (counter, table)), ActionInstance(navigate, (table, counter)),
        ActionInstance(navigate, (counter, table)),
        ActionInstance(put, (cup, kitchen_table, table))], environment=problem.environment)
    valid, cost, reason, _ = validate(problem, detour)
    assert valid, reason
    merged = merged_drives(hp, detour)
    assert _names(merged) == [
        "navigate(RobotStart, BasePlace-CounterTop80)",
        "pick-up(Cup81, CounterTop80, BasePlace-CounterTop80)",
        "navigate(BasePlace-CounterTop80, BasePlace-KitchenTable100)",
        "place-on(Cup81, KitchenTable100, BasePlace-KitchenTable100)"]
    shorter, shorter_cost, _, _ = validate(problem, merged)
    assert shorter and shorter_cost < cost
    # nothing to merge in a plan that drives once between things done
    assert merged_drives(hp, merged) is None
