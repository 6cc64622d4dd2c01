"""planning.solve: Fast Downward through unified-planning, validated plans, timeouts."""

from __future__ import annotations

import os
import time
from pathlib import Path

import pytest
from unified_planning.engines import SequentialPlanValidator
from unified_planning.model import Fluent, InstantaneousAction, Object, Problem
from unified_planning.shortcuts import BoolType, UserType

from homekb.planning.problem import read_pddl
from homekb.planning.solve import STATUSES, solve

DOMAINS = Path(__file__).resolve().parents[2] / "domains"


def chain_problem(length: int, *, idle_action: bool = False, reachable: bool = True) -> Problem:
    """A robot on a line of ``length`` cells that must reach the last one."""
    cell = UserType("cell")
    at = Fluent("at_cell", BoolType(), c=cell)
    link = Fluent("link", BoolType(), a=cell, b=cell)
    move = InstantaneousAction("step", a=cell, b=cell)
    a, b = move.parameters
    move.add_precondition(at(a))
    move.add_precondition(link(a, b))
    move.add_effect(at(a), False)
    move.add_effect(at(b), True)
    problem = Problem("chain")
    problem.add_fluent(at, default_initial_value=False)
    problem.add_fluent(link, default_initial_value=False)
    problem.add_action(move)
    if idle_action:
        wait = InstantaneousAction("wait", a=cell)
        wait.add_precondition(at(wait.parameters[0]))
        problem.add_action(wait)
    cells = [Object(f"c{i}", cell) for i in range(length)]
    problem.add_objects(cells)
    for i in range(length - 1):
        if reachable or i != length // 2:
            problem.set_initial_value(link(cells[i], cells[i + 1]), True)
    problem.set_initial_value(at(cells[0]), True)
    problem.add_goal(at(cells[-1]))
    return problem


def _parent(pid: int) -> int:
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return 0
    return int(stat[stat.rindex(")") + 2:].split()[1])


def downward_processes() -> set[int]:
    """Pids of Fast Downward processes (running or zombie) that this test process started
    or that were orphaned (their parent is init): not other programs' planners."""
    me = os.getpid()
    found = set()
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            cmdline = Path(f"/proc/{entry}/cmdline").read_bytes().replace(b"\0", b" ")
            comm = Path(f"/proc/{entry}/comm").read_text().strip()
        except OSError:
            continue
        if comm != "downward" and b"fast-downward.py" not in cmdline:
            continue
        pid, chain = int(entry), []
        while pid > 1 and len(chain) < 64:
            pid = _parent(pid)
            chain.append(pid)
        if me in chain or chain[:1] == [1]:
            found.add(int(entry))
    return found


def test_seed_recycle_plan_is_found_and_validated():
    problem = read_pddl(DOMAINS / "recycle.pddl", DOMAINS / "recycle-seed.pddl")
    result = solve(problem, timeout=20)
    assert result.status == "solved" and result.solved
    assert result.plan is not None and result.cost == len(result.plan.actions)
    checked = SequentialPlanValidator(environment=problem.environment).validate(
        problem, result.plan)
    assert checked.status.name == "VALID"
    assert result.steps[0]["action"] in {"detect", "move"}
    assert all(set(s) == {"action", "args"} for s in result.steps)
    assert result.trace is not None and len(result.trace) == len(result.steps) + 1


def test_optimal_search_is_no_worse_and_says_so():
    problem = chain_problem(6)
    fast = solve(problem)
    best = solve(problem, optimal=True)
    assert best.status == "solved-optimally"
    assert best.cost == 5 and fast.cost >= best.cost


def test_unreachable_goal_is_no_plan():
    result = solve(chain_problem(6, reachable=False))
    assert result.status == "no-plan" and result.plan is None and result.message


def test_action_without_effects_does_not_break_the_translator():
    problem = chain_problem(4, idle_action=True)
    result = solve(problem)
    assert result.status == "solved"
    assert {s["action"] for s in result.steps} == {"step"}
    assert problem.action("wait") in problem.actions  # the caller's problem is unchanged


def test_unsupported_problem_is_an_error_not_an_exception():
    from unified_planning.shortcuts import GE, IntType

    problem = chain_problem(3)
    level = Fluent("level", IntType())
    problem.add_fluent(level, default_initial_value=0)
    problem.add_goal(GE(level(), 3))
    result = solve(problem)
    assert result.status == "error" and "unsupported" in result.message


def test_timeout_returns_and_leaves_no_planner_process():
    before = downward_processes()
    problem = read_pddl(DOMAINS / "recycle.pddl", DOMAINS / "recycle-seed.pddl")
    started = time.monotonic()
    result = solve(problem, optimal=True, timeout=1.0)
    elapsed = time.monotonic() - started
    assert result.status == "timeout" and result.plan is None
    assert "1 s" in result.message
    assert elapsed < 10.0  # 1 s of search, the translation, the kill; a loaded machine
    time.sleep(0.2)
    assert downward_processes() - before == set()


@pytest.mark.parametrize("timeout", [0.0, -1.0])
def test_no_time_is_a_timeout(timeout):
    assert solve(chain_problem(3), timeout=timeout).status == "timeout"


def test_statuses_are_the_documented_ones():
    assert STATUSES == ("solved", "solved-optimally", "no-plan", "timeout", "error")


def test_anytime_search_improves_within_the_timeout_and_cleans_up():
    before = downward_processes()
    problem = read_pddl(DOMAINS / "recycle.pddl", DOMAINS / "recycle-seed.pddl")
    first = solve(problem, timeout=20)
    better = solve(problem, anytime=True, timeout=3)
    assert better.status == "solved" and better.cost <= first.cost
    assert better.seconds < 8
    time.sleep(0.2)
    assert downward_processes() - before == set()
