"""Drives straight where a plan drives on through a place it does nothing at.

``lama-first`` (the satisficing search) minds plan length, not cost, and may route the
robot through a base place where it does nothing: a replan from beside the demo home's
dishwasher once drove 6 m to the coffee table and 8 m back before its put. Between two
places every pair the navigation map connects has a ``path`` fact and a ``distance`` no
longer than any way round (shortest paths over the free floor), so consecutive
``navigate ?a ?b``, ``navigate ?b ?c`` become ``navigate ?a ?c`` (and a round trip back
to ``?a`` goes). The shortened plan is validated again and kept only when it is valid
and no dearer.
"""

from __future__ import annotations

from dataclasses import replace

from unified_planning.plans import ActionInstance, SequentialPlan

from homekb.planning.problem import HouseholdProblem
from homekb.planning.solve import SolveResult, plan_steps, validate

#: The action that moves the base: ``navigate ?from ?to``.
NAVIGATE = "navigate"


def merged_drives(hp: HouseholdProblem, plan: SequentialPlan) -> SequentialPlan | None:
    """``plan`` with each run of consecutive drives made one drive from the run's first
    place to its last (none when they are the same); None when it has no such run."""
    problem = hp.problem
    path = problem.fluent("path")
    actions: list[ActionInstance] = []
    changed = False
    for ai in plan.actions:
        previous = actions[-1] if actions else None
        if ai.action.name != NAVIGATE or previous is None \
                or previous.action.name != NAVIGATE:
            actions.append(ai)
            continue
        origin, destination = previous.actual_parameters[0], ai.actual_parameters[1]
        if origin == destination:
            actions.pop()
            changed = True
            continue
        direct = problem.initial_value(path(origin, destination))
        if not direct.is_bool_constant() or not direct.bool_constant_value():
            actions.append(ai)
            continue
        actions[-1] = ActionInstance(ai.action, (origin, destination))
        changed = True
    if not changed:
        return None
    return SequentialPlan(actions, environment=problem.environment)


def shortcut(hp: HouseholdProblem, result: SolveResult) -> SolveResult:
    """``result`` with its plan's drives through idle places merged
    (:func:`merged_drives`), validated; ``result`` itself when nothing merges or the
    merged plan is invalid or dearer."""
    if result.plan is None:
        return result
    shorter = merged_drives(hp, result.plan)
    if shorter is None:
        return result
    valid, cost, _, trace = validate(hp.problem, shorter)
    if not valid or cost is None or (result.cost is not None and cost > result.cost):
        return result
    return replace(result, plan=shorter, cost=cost, steps=plan_steps(shorter), trace=trace)
