"""Planning a goal in the knowledge base: build the problem, diagnose, solve, map back.

:func:`plan_household` is what ``homekb plan GOAL`` (and the executor) call::

    >>> from homekb.kb.maps import open_kb
    >>> kb = open_kb(["demo"])
    >>> answer = plan_household(kb, "(in Cup67 Dishwasher30)")   # doctest: +SKIP
    >>> answer.status, [s["action"] for s in answer.steps][:2]   # doctest: +SKIP
    ('solved', ['navigate', 'open'])

A satisficing plan's drives through places it does nothing at are merged
(:mod:`homekb.planning.shortcuts`). When :func:`homekb.planning.diagnose.diagnose`
finds why the goal cannot be reached, the planner is not called and the answer is
``no-plan`` with the reasons. :func:`emit_pddl` writes the domain, problem and plan
as PDDL files that any planner or validator can rerun; :func:`plan_pddl_files` plans
a given PDDL domain and problem without a map.
"""

from __future__ import annotations

import time
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from rdflib import URIRef
from unified_planning.model import Problem

from homekb.kb.namespaces import local_name
from homekb.kb.store import KnowledgeBase
from homekb.planning.diagnose import Reason, diagnose
from homekb.planning.goals import Goal
from homekb.planning.problem import (
    HOUSEHOLD_DOMAIN,
    HouseholdProblem,
    build_problem,
    read_pddl,
)
from homekb.planning.shortcuts import shortcut
from homekb.planning.solve import SolveResult, solve


@dataclass
class HouseholdPlan:
    """The answer of :func:`plan_household`.

    ``steps`` are ``{"action", "args": [IRIs], "cost"}`` (KB individuals only; the
    -counted variants show as their plain action). ``reasons`` explain a
    ``no-plan`` found before planning; ``notes`` name what a tidy-up leaves as it is.
    """

    status: str
    steps: list[dict[str, Any]] = field(default_factory=list)
    cost: float | None = None
    message: str = ""
    reasons: list[Reason] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    generation_seconds: float = 0.0
    solve_seconds: float = 0.0
    problem: HouseholdProblem | None = field(default=None, repr=False)
    result: SolveResult | None = field(default=None, repr=False)

    def to_dict(self) -> dict[str, Any]:
        """``{"status", "steps", "cost", ...}`` as ``homekb plan --json`` prints it."""
        return {"status": self.status,
                "steps": [{"action": s["action"], "args": s["args"], "cost": s["cost"]}
                          for s in self.steps],
                "cost": self.cost, "message": self.message,
                "reasons": [r.to_dict() for r in self.reasons], "notes": self.notes,
                "seconds": {"generation": round(self.generation_seconds, 3),
                            "solve": round(self.solve_seconds, 3)}}


def plan_household(kb: KnowledgeBase, goal: Goal | str | Mapping[str, Any], *,
                   optimal: bool = False, timeout: float = 30.0, robot_at: Any = None,
                   domain: str | Path = HOUSEHOLD_DOMAIN,
                   keep_closed: Iterable[URIRef] = (), anytime: bool = False
                   ) -> HouseholdPlan:
    """Plan ``goal`` (any form :func:`homekb.planning.goals.parse_goal` takes) in the
    KB's current state; see :func:`homekb.planning.problem.build_problem` for
    ``robot_at``, ``domain`` and ``keep_closed``, :func:`homekb.planning.solve.solve`
    for the rest."""
    started = time.perf_counter()
    hp = build_problem(kb, goal, robot_at=robot_at, domain=domain, keep_closed=keep_closed)
    generation = time.perf_counter() - started
    reasons = diagnose(hp)
    if reasons:
        message = "; ".join(r.message for r in reasons)
        return HouseholdPlan("no-plan", message=f"no plan: {message}", reasons=reasons,
                             notes=list(hp.notes), generation_seconds=generation, problem=hp)
    if not hp.problem.goals:
        return HouseholdPlan("solved", cost=0.0, message="nothing to do: the goal holds",
                             notes=list(hp.notes), generation_seconds=generation, problem=hp)
    result = solve(hp.problem, optimal=optimal, timeout=timeout, anytime=anytime)
    if not optimal:
        result = shortcut(hp, result)  # lama-first may drive through idle places
    steps = hp.household_steps(result.plan) if result.plan is not None else []
    return HouseholdPlan(result.status, steps, result.cost, result.message,
                         notes=list(hp.notes), generation_seconds=generation,
                         solve_seconds=result.seconds, problem=hp, result=result)


def emit_pddl(problem: Problem, directory: str | Path, result: SolveResult | None = None,
              writer: Any = None) -> dict[str, Path]:
    """Write ``domain.pddl``, ``problem.pddl`` and, with a plan, ``plan.pddl`` (one
    action a line, then ``; cost = N``) into ``directory``; returns the paths."""
    from unified_planning.io import PDDLWriter

    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    writer = writer or PDDLWriter(problem)
    paths = {"domain": out / "domain.pddl", "problem": out / "problem.pddl"}
    paths["domain"].write_text(writer.get_domain(), encoding="utf-8")
    paths["problem"].write_text(writer.get_problem(), encoding="utf-8")
    if result is not None and result.plan is not None:
        text = writer.get_plan(result.plan).rstrip("\n")
        if result.cost is not None:
            text += f"\n; cost = {result.cost:g} (general cost)"
        paths["plan"] = out / "plan.pddl"
        paths["plan"].write_text(text + "\n", encoding="utf-8")
    return paths


def plan_pddl_files(domain: str | Path, problem: str | Path, *, optimal: bool = False,
                    timeout: float = 30.0, anytime: bool = False
                    ) -> tuple[Problem, SolveResult]:
    """Read a PDDL domain and problem (errors name file, line and column) and solve it."""
    parsed = read_pddl(domain, problem)
    return parsed, solve(parsed, optimal=optimal, timeout=timeout, anytime=anytime)


def describe_step(step: dict[str, Any]) -> str:
    """One plan step as a line with KB names: ``open Dishwasher30 (from BasePlace-...)``."""
    args = [local_name(a) for a in step["args"]]
    return f"{step['action']} {' '.join(args)}"
