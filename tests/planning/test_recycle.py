"""The ARM challenge recycling domain (PDDL) and its seed problem."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from homekb.planning.problem import read_pddl
from homekb.planning.solve import solve

DOMAINS = Path(__file__).resolve().parents[2] / "domains"
DOMAIN = DOMAINS / "recycle.pddl"
SEED = DOMAINS / "recycle-seed.pddl"


@pytest.fixture(scope="module")
def seed():
    problem = read_pddl(DOMAIN, SEED)
    return problem, solve(problem, timeout=30)


def test_domain_has_exactly_the_challenge_vocabulary():
    text = DOMAIN.read_text()
    assert re.search(r"\(define\s+\(domain\s+arm_domain\)", text)
    assert ":typing" not in text and " - " not in text.split("(:predicates")[1]
    problem = read_pddl(DOMAIN)
    arities = {f.name: f.arity for f in problem.fluents}
    assert arities == {"robot": 1, "object": 1, "area": 1, "position": 1, "bottle": 1,
                       "can": 1, "pouch": 1, "detected": 1, "at": 2, "hold": 2, "busy": 1}
    actions = {a.name: [p.name for p in a.parameters] for a in problem.actions}
    assert actions == {"move": ["r", "from", "to"], "detect": ["o", "a", "r"],
                       "pick": ["o", "a", "r"], "throw": ["o", "p", "r"]}


def test_seed_problem_is_the_mission_one(seed):
    problem, _ = seed
    facts = {str(f) for f, v in problem.initial_values.items() if v.is_true()}

    def count(pred: str) -> int:
        return sum(1 for f in facts if f.startswith(pred + "("))

    assert (count("bottle"), count("can"), count("pouch")) == (4, 3, 3)
    assert (count("area"), count("position"), count("robot")) == (4, 2, 1)


def test_seed_plan_puts_bottles_in_the_bottle_bin_and_the_rest_in_the_can_bin(seed):
    problem, result = seed
    assert result.status == "solved" and result.plan is not None
    final = result.trace[-1]
    at = problem.fluent("at")
    em = problem.environment.expression_manager
    for name in ("bottle1", "bottle2", "bottle3", "bottle4"):
        assert final.get_value(at(problem.object(name), problem.object("bottle_bin"))).is_true()
    for name in ("can1", "can2", "can3", "pouch1", "pouch2", "pouch3"):
        assert final.get_value(at(problem.object(name), problem.object("can_bin"))).is_true()
    hold = problem.fluent("hold")
    arm = problem.object("arm")
    held = [o for o in problem.all_objects
            if final.get_value(em.FluentExp(hold, (o, arm))).is_true()]
    assert held == []
    # every pick comes after a detect of the same object in the same region
    detected = set()
    for step in result.steps:
        if step["action"] == "detect":
            detected.add(tuple(step["args"][:2]))
        if step["action"] == "pick":
            assert tuple(step["args"][:2]) in detected
            detected.discard(tuple(step["args"][:2]))


def test_malformed_recycle_problem_names_file_line_and_column(tmp_path):
    from homekb.kb.errors import InputError

    bad = tmp_path / "bad.pddl"
    bad.write_text(SEED.read_text().replace("(:init", "(:init\n    (robot arm", 1))
    with pytest.raises(InputError) as info:
        read_pddl(DOMAIN, bad)
    err = info.value
    assert err.source == str(bad) and err.line is not None and err.column is not None
    assert str(err).startswith(f"{bad}:{err.line}:{err.column}: ")
