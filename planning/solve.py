"""Solving a unified-planning problem with Fast Downward, and checking the plan.

:func:`solve` is the one entry point every planner in homekb goes through (the
household and recycle domains, the PPDDL determinisations). It runs Fast
Downward through unified-planning's ``up-fast-downward`` engine:

- ``lama-first`` by default (satisficing, fast), or with ``optimal=True`` an
  A* search with the LM-cut heuristic (``seq-opt-lmcut``), whose plans are
  optimal for the problem's action costs;
- the time bound is set twice: as Fast Downward's own ``--search-time-limit``
  (the planner stops itself, exit code 23) and as unified-planning's solve
  timeout (which kills the planner's process group if it overruns, for
  example in the translator). Either way :func:`solve` returns ``timeout`` and
  leaves no planner process behind;
- the translator's ``output.sas`` is written into the planner's own temporary
  directory (``--sas-file``), not the current directory, so that planners run
  by processes sharing a working directory never read each other's translation
  (and a killed planner leaves no file behind); calls from threads of one
  process are serialised (unified-planning's shared environment is not
  thread-safe);
- every plan is checked with unified-planning's ``SequentialPlanValidator``
  against the problem before it is returned; its cost is the validator's
  evaluation of the problem's quality metric (the plan length when the problem
  has none).

Actions without effects are dropped before the problem reaches Fast Downward
(its translator breaks on them, and no plan needs them); the returned plan
refers to the caller's own actions.

Example::

    >>> from homekb.planning.problem import read_pddl
    >>> problem = read_pddl("recycle", "domains/recycle-seed.pddl")
    >>> result = solve(problem, timeout=10)
    >>> result.status, len(result.steps), result.steps[0]["action"]
    ('solved', 50, 'detect')
"""

from __future__ import annotations

import contextlib
import ctypes
import math
import os
import signal
import sys
import threading
import time
import warnings
from collections.abc import Iterator
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import unified_planning as up
from unified_planning.engines import PDDLPlanner, SequentialPlanValidator
from unified_planning.engines import PlanGenerationResultStatus as Status
from unified_planning.engines.results import LogLevel, ValidationResultStatus
from unified_planning.model import InstantaneousAction, Problem
from unified_planning.model.state import UPState
from unified_planning.plans import ActionInstance, SequentialPlan
from up_fast_downward.fast_downward import (
    FastDownwardMixin,
    FastDownwardOptimalPDDLPlanner,
    FastDownwardPDDLPlanner,
)

#: Fast Downward's configuration for satisficing plans.
SATISFICING_ALIAS = "lama-first"
#: Fast Downward's anytime configuration (plans of decreasing cost).
ANYTIME_ALIAS = "seq-sat-lama-2011"
#: The search of Fast Downward's ``seq-opt-lmcut`` alias (A* with LM-cut).
OPTIMAL_SEARCH = "astar(lmcut())"

STATUSES = ("solved", "solved-optimally", "no-plan", "timeout", "error")


@dataclass
class SolveResult:
    """What :func:`solve` found.

    ``status`` is one of ``solved``, ``solved-optimally`` (optimal search, plan
    proven optimal), ``no-plan`` (the planner proved, or its complete search
    found, that no plan exists), ``timeout`` and ``error``. ``plan`` and
    ``cost`` are set exactly when a plan was found and validated; ``steps``
    lists the plan's actions as ``{"action": name, "args": [object names]}``
    (object names are the unified-planning names, which for problems built by
    :mod:`homekb.planning.problem` are the objects' IRIs). ``message`` says why
    for every status but the solved ones. ``seconds`` is the wall time of the
    whole call.
    """

    status: str
    plan: SequentialPlan | None = None
    cost: float | None = None
    seconds: float = 0.0
    message: str = ""
    steps: list[dict[str, Any]] = field(default_factory=list)
    #: the validator's state trace (initial state first), when a plan was found
    trace: list[Any] | None = field(default=None, repr=False)

    @property
    def solved(self) -> bool:
        """True when a validated plan was found."""
        return self.status in ("solved", "solved-optimally")

    def to_dict(self) -> dict[str, Any]:
        """The JSON form ``{"status", "steps", "cost", "seconds", "message"}``."""
        return {"status": self.status, "steps": self.steps, "cost": self.cost,
                "seconds": round(self.seconds, 3), "message": self.message}


class _SasFileInTempDir:
    """Mixin for the Fast Downward engines: ``--sas-file`` beside the plan file.

    unified-planning writes the domain, problem and plan files into a fresh
    temporary directory per call; Fast Downward's driver writes the translator
    output to ``output.sas`` in the *current* directory unless told otherwise, so
    two calls from the same directory would overwrite each other's file.
    """

    def _base_cmd(self, plan_filename: str) -> list[str]:
        cmd = super()._base_cmd(plan_filename)  # type: ignore[misc]
        return [*cmd, "--sas-file", os.path.join(os.path.dirname(plan_filename), "output.sas")]


class _SatisficingFastDownward(_SasFileInTempDir, FastDownwardPDDLPlanner):
    """Fast Downward's satisficing engine, translating into its temporary directory."""


class _OptimalFastDownward(_SasFileInTempDir, FastDownwardOptimalPDDLPlanner):
    """Fast Downward's optimal engine with a search time limit.

    The packaged optimal engine (``fast-downward-opt``) takes no time limit;
    this one is the same engine (A* with LM-cut over the problem with an
    artificial goal action, so that disjunctive goals need no axioms) with
    ``--search-time-limit`` set.
    """

    def __init__(self, search_time_limit: str | None = None, log_level: str = "info") -> None:
        PDDLPlanner.__init__(self)
        FastDownwardMixin.__init__(self, fast_downward_search_config=OPTIMAL_SEARCH,
                                   fast_downward_search_time_limit=search_time_limit,
                                   log_level=log_level)
        self._guarantee_no_plan_found = Status.UNSOLVABLE_PROVEN
        self._guarantee_metrics_task = Status.SOLVED_OPTIMALLY


def _without_effectless_actions(problem: Problem) -> Problem:
    """The problem without actions that change nothing (Fast Downward's translator fails
    on them, and no plan needs them); ``problem`` itself when it has none."""
    effectless = [a for a in problem.actions
                  if isinstance(a, InstantaneousAction) and not a.effects
                  and a.simulated_effect is None]
    if not effectless:
        return problem
    pruned = problem.clone()
    keep = [a for a in pruned.actions if a.name not in {e.name for e in effectless}]
    pruned.clear_actions()
    pruned.add_actions(keep)
    if pruned.quality_metrics:
        metric = pruned.quality_metrics[0]
        if isinstance(metric, up.model.metrics.MinimizeActionCosts):
            costs = {a: c for a, c in metric.costs.items() if a.name in {k.name for k in keep}}
            pruned.clear_quality_metrics()
            pruned.add_quality_metric(up.model.metrics.MinimizeActionCosts(
                costs, metric.default, pruned.environment))
    return pruned


def _as_number(value: Any) -> float:
    if isinstance(value, Fraction):
        return float(value)
    if hasattr(value, "constant_value"):
        return float(value.constant_value())
    return float(value)


def _log_tail(result: Any, limit: int = 400) -> str:
    """The last lines of the planner's error output, or of its output, for messages."""
    texts = []
    for log in result.log_messages or []:
        if log.level == LogLevel.ERROR and log.message.strip():
            texts.append(log.message.strip())
    if not texts:
        texts = [log.message.strip() for log in result.log_messages or [] if log.message.strip()]
    text = " | ".join(line for t in texts for line in t.splitlines()[-3:])
    return text[-limit:]


_chain_lock = threading.Lock()


@contextlib.contextmanager
def _long_state_chains(steps: int) -> Iterator[None]:
    """Let the validator's states chain up to ``steps`` ancestors before condensing.

    unified-planning's ``UPState`` stores each state as changes over its parent and,
    every ``MAX_ANCESTORS`` (20) steps, copies every non-default value into a fresh
    state: for a home's problem, tens of thousands of static facts (distances, fits)
    at every 20th step of a long plan, most of the validation time. A longer chain
    changes no answer, only when states are condensed.
    """
    with _chain_lock:
        before = UPState.MAX_ANCESTORS
        UPState.MAX_ANCESTORS = max(before or 20, steps + 1)
        try:
            yield
        finally:
            UPState.MAX_ANCESTORS = before


def validate(problem: Problem, plan: SequentialPlan) -> tuple[bool, float | None, str, list | None]:
    """Check ``plan`` with unified-planning's ``SequentialPlanValidator``.

    Returns ``(valid, cost, reason, trace)``: the cost is the problem's quality metric
    evaluated along the plan (its length when the problem has none), the reason the
    validator's message when the plan is invalid, the trace the states the plan passes.
    """
    validator = SequentialPlanValidator(environment=problem.environment)
    with warnings.catch_warnings(), _long_state_chains(len(plan.actions)):
        warnings.simplefilter("ignore")
        checked = validator.validate(problem, plan)
    if checked.status != ValidationResultStatus.VALID:
        reason = "; ".join(m.message for m in checked.log_messages or []) or str(checked.status)
        return False, None, reason, checked.trace
    if checked.metric_evaluations:
        cost = _as_number(next(iter(checked.metric_evaluations.values())))
    else:
        cost = float(len(plan.actions))
    return True, cost, "", checked.trace


def plan_steps(plan: SequentialPlan) -> list[dict[str, Any]]:
    """The plan's actions as ``{"action": name, "args": [object names]}``."""
    steps = []
    for ai in plan.actions:
        args = []
        for p in ai.actual_parameters:
            args.append(p.object().name if p.is_object_exp() else str(p))
        steps.append({"action": ai.action.name, "args": args})
    return steps


def action_cost(problem: Problem, ai: ActionInstance) -> float:
    """The cost of one plan step under the problem's ``MinimizeActionCosts`` metric (static
    fluents read from the initial state); 1 without such a metric."""
    metric = problem.quality_metrics[0] if problem.quality_metrics else None
    if not isinstance(metric, up.model.metrics.MinimizeActionCosts):
        return 1.0
    cost = metric.get_action_cost(ai.action)
    if cost is None:
        return 0.0
    env = problem.environment
    params = [env.expression_manager.ParameterExp(p) for p in ai.action.parameters]
    bound = env.substituter.substitute(cost, dict(zip(params, ai.actual_parameters,
                                                      strict=True)))
    bound = env.simplifier.simplify(bound)
    if not bound.is_constant():
        bound = env.simplifier.simplify(problem.initial_value(bound) if bound.is_fluent_exp()
                                        else bound)
    return _as_number(bound)


_PR_SET_CHILD_SUBREAPER = 36
_reaper_lock = threading.Lock()
_reaper_users = 0


def _prctl_subreaper(on: bool) -> bool:
    """Make this process the reaper of its orphaned descendants (Linux); False elsewhere."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        return libc.prctl(_PR_SET_CHILD_SUBREAPER, 1 if on else 0, 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def _planner_children() -> list[int]:
    """Our child processes that run in a session of their own: the planner processes
    (unified-planning starts Fast Downward with ``start_new_session``), including the
    ones orphaned by a kill and handed to us as their subreaper."""
    me, my_group = os.getpid(), os.getpgid(0)
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                stat = f.read()
        except OSError:
            continue
        fields = stat[stat.rindex(")") + 2:].split()
        ppid, pgrp = int(fields[1]), int(fields[2])
        if ppid == me and pgrp != my_group:
            found.append(int(entry))
    return found


def _reap_planners(patience: float = 2.0) -> None:
    """Kill (with their process groups) and wait for every planner child, until none is
    left: reaping the Fast Downward driver hands us its search process, which the next
    round collects."""
    deadline = time.monotonic() + patience
    while True:
        found = _planner_children()
        if not found:
            return
        for pid in found:
            with contextlib.suppress(OSError):
                os.killpg(os.getpgid(pid), signal.SIGKILL)
            with contextlib.suppress(OSError):
                os.kill(pid, signal.SIGKILL)
            with contextlib.suppress(ChildProcessError, OSError):
                os.waitpid(pid, 0)
        if time.monotonic() > deadline:
            return


@contextlib.contextmanager
def _no_process_left_behind() -> Iterator[None]:
    """While planning, adopt the planner's orphans; afterwards kill and reap every
    planner process still there.

    unified-planning ends a planner that overruns its timeout by sending SIGTERM to
    its process group without waiting: the Fast Downward driver dies first, its search
    process is orphaned, and where the machine's init does not reap (containers) it
    stays as a zombie. As subreaper we receive those orphans and collect them here.
    """
    global _reaper_users
    with _reaper_lock:
        if _reaper_users == 0:
            _prctl_subreaper(True)
        _reaper_users += 1
    try:
        yield
    finally:
        with _reaper_lock:
            _reaper_users -= 1
            last = _reaper_users == 0
        if sys.platform.startswith("linux"):
            _reap_planners()
        if last:
            with _reaper_lock:
                if _reaper_users == 0:
                    _prctl_subreaper(False)


#: unified-planning's shared environment memoises walks in plain dicts that threads would
#: share: one planner call (with its validation) at a time per process.
_solve_lock = threading.RLock()


def solve(problem: Problem, *, optimal: bool = False, timeout: float = 30.0,
          anytime: bool = False) -> SolveResult:
    """Solve ``problem`` with Fast Downward and validate the plan.

    Calls from several threads are serialised (see ``_solve_lock``); calls from
    several processes run in parallel (each translates in its own directory).

    Parameters
    ----------
    problem:
        a classical unified-planning problem (instantaneous actions, Boolean fluents,
        optionally ``MinimizeActionCosts`` with integer or static-fluent costs).
    optimal:
        use the optimal search (A* with LM-cut) instead of ``lama-first``.
    timeout:
        seconds; both Fast Downward's search time limit (rounded up to whole seconds,
        as Fast Downward takes it) and unified-planning's solve timeout.
    anytime:
        (satisficing only) keep improving the plan with Fast Downward's anytime LAMA
        (``seq-sat-lama-2011``, which takes action costs into account; through
        unified-planning's anytime interface, the only way its several plan files are
        read) until ``timeout``, and return the cheapest plan found; the call then takes
        the whole timeout unless the search space is exhausted first.

    Returns
    -------
    SolveResult
        never raises for a problem the planner cannot handle: that is ``error`` with
        the planner's message.
    """
    with _solve_lock:
        return _solve(problem, optimal, timeout, anytime and not optimal)


def _solve(problem: Problem, optimal: bool, timeout: float, anytime: bool = False
           ) -> SolveResult:
    start = time.monotonic()

    def done(status: str, message: str = "", **kw: Any) -> SolveResult:
        return SolveResult(status=status, message=message,
                           seconds=time.monotonic() - start, **kw)

    if timeout <= 0:
        return done("timeout", "no time to plan (timeout <= 0)")
    search_limit = str(max(1, math.ceil(timeout)))
    pruned = _without_effectless_actions(problem)
    if optimal:
        engine: Any = _OptimalFastDownward(search_time_limit=search_limit)
    elif anytime:
        engine = _SatisficingFastDownward(fast_downward_anytime_alias=ANYTIME_ALIAS,
                                          fast_downward_search_time_limit=search_limit)
    else:
        engine = _SatisficingFastDownward(fast_downward_alias=SATISFICING_ALIAS,
                                          fast_downward_search_time_limit=search_limit)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            engine.skip_checks = False
            if not engine.supports(pruned.kind):
                return done("error", f"Fast Downward cannot plan for this problem "
                                     f"(unsupported features: {_unsupported(engine, pruned)})")
            with _no_process_left_behind():
                if anytime:
                    result = _best_of(engine.get_solutions(pruned, timeout=timeout))
                else:
                    result = engine.solve(pruned, timeout=timeout)
    except up.exceptions.UPException as exc:
        return done("error", f"{type(exc).__name__}: {exc}")
    finally:
        engine.destroy()

    status = result.status
    if anytime and result.plan is not None and status in (Status.TIMEOUT,
                                                          Status.INTERMEDIATE):
        status = Status.SOLVED_SATISFICING  # the best plan found in the time given
    if status == Status.TIMEOUT:
        return done("timeout", f"no plan within {timeout:g} s")
    if status in (Status.UNSOLVABLE_PROVEN, Status.UNSOLVABLE_INCOMPLETELY):
        return done("no-plan", "the planner's search space holds no plan reaching the goal")
    if status == Status.MEMOUT:
        return done("error", "the planner ran out of memory")
    if status not in (Status.SOLVED_SATISFICING, Status.SOLVED_OPTIMALLY) or result.plan is None:
        return done("error", f"planner status {status.name}: {_log_tail(result)}")

    plan = _on_original_actions(problem, result.plan)
    valid, cost, reason, trace = validate(problem, plan)
    if not valid:
        return done("error", f"the planner's plan failed validation: {reason}")
    # A* with LM-cut is optimal for the action costs, or for the plan length when the
    # problem has none (the engine then reports SOLVED_SATISFICING all the same).
    solved = "solved-optimally" if optimal else "solved"
    return done(solved, plan=plan, cost=cost, steps=plan_steps(plan), trace=trace)


def _best_of(results: Iterator[Any]) -> Any:
    """The last result of an anytime run, carrying the last (cheapest) plan found."""
    best_plan, last = None, None
    for result in results:
        last = result
        if result.plan is not None:
            best_plan = result.plan
    if last is not None and last.plan is None and best_plan is not None:
        last.plan = best_plan
    return last


def _unsupported(engine: Any, problem: Problem) -> str:
    supported = engine.supported_kind()
    missing = [f for f in problem.kind.features if f not in supported.features]
    return ", ".join(sorted(missing)) or "unknown"


def _on_original_actions(problem: Problem, plan: Any) -> SequentialPlan:
    """The plan with its actions looked up by name in ``problem`` (the planner may have
    planned on a pruned clone)."""
    actions = []
    for ai in plan.actions:
        action = problem.action(ai.action.name)
        actions.append(ActionInstance(action, ai.actual_parameters))
    return SequentialPlan(actions, environment=problem.environment)
