"""Monte-Carlo simulation of a policy, and of a replanning executor for comparison.

Each trial samples an initial state from the task's initial distribution, then repeatedly
takes an action and samples its outcome by the PPDDL probabilities until the goal holds,
the executor has nothing to do (a failure), or ``max_steps`` actions were taken (a
failure). The numbers of actions are those of the successful trials.

- :func:`simulate_policy` follows a policy (a :class:`~homekb.planning.policy.Policy` or
  any function from state to action).
- :func:`simulate_replanning` is FF-Replan's executor: plan on a determinisation (the
  most-likely one by default, or the all-outcome one) with Fast Downward, execute the plan,
  and replan from the current state whenever an outcome differs from the one the plan
  expected. Plans are cached by state (with their suffixes) across trials, so a trial
  meeting a state met before does not run the planner again; ``planner_calls`` counts the
  Fast Downward runs and ``replans`` the surprises.

Everything is seeded: the same seed gives the same trials.

Example::

    >>> import random
    >>> from homekb.planning.ppddl import parse_domain, parse_problem, ground
    >>> d = parse_domain("(define (domain coin) (:requirements :probabilistic-effects)"
    ...                  " (:predicates (heads)) (:action flip :parameters ()"
    ...                  " :effect (probabilistic 0.5 (heads))))")
    >>> task = ground(d, parse_problem("(define (problem p) (:domain coin) (:init)"
    ...                                " (:goal (heads)))", d))
    >>> result = simulate_policy(task, lambda s: task.actions[0], trials=1000, seed=1)
    >>> result.success_rate, round(result.mean_actions)
    (1.0, 2)
"""

from __future__ import annotations

import bisect
import math
import random
import time
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from itertools import accumulate

from homekb.planning.determinize import DeterminizedPlanner
from homekb.planning.ppddl import Atom, GroundAction, GroundOutcome, Task


@dataclass
class SimulationResult:
    """Outcome of ``trials`` simulated runs."""

    executor: str
    trials: int
    successes: int
    actions: list[int]
    seconds: float
    failures: Counter = field(default_factory=Counter)
    replans: list[int] = field(default_factory=list)
    planner_calls: int = 0
    planner_seconds: float = 0.0

    @property
    def success_rate(self) -> float:
        """Fraction of trials that reached the goal."""
        return self.successes / self.trials if self.trials else 0.0

    @property
    def mean_actions(self) -> float | None:
        """Mean number of actions of the successful trials."""
        return sum(self.actions) / len(self.actions) if self.actions else None

    @property
    def p95_actions(self) -> int | None:
        """95th percentile (nearest rank) of the successful trials' action counts."""
        return percentile(self.actions, 95)

    @property
    def max_actions(self) -> int | None:
        """Most actions any successful trial took."""
        return max(self.actions) if self.actions else None

    @property
    def mean_replans(self) -> float | None:
        """Mean number of replans per trial (replanning executor only)."""
        return sum(self.replans) / len(self.replans) if self.replans else None

    def to_dict(self) -> dict:
        """JSON form."""
        data = {"executor": self.executor, "trials": self.trials,
                "successes": self.successes, "success_rate": self.success_rate,
                "mean_actions": _round(self.mean_actions), "p95_actions": self.p95_actions,
                "max_actions": self.max_actions, "seconds": round(self.seconds, 3),
                "failures": dict(self.failures)}
        if self.executor != "policy":
            data.update(mean_replans=_round(self.mean_replans),
                        planner_calls=self.planner_calls,
                        planner_seconds=round(self.planner_seconds, 3))
        return data


def _round(value: float | None) -> float | None:
    return None if value is None else round(value, 3)


def percentile(values: Sequence[int], q: float) -> int | None:
    """The ``q``-th percentile of ``values`` by the nearest-rank method."""
    if not values:
        return None
    ordered = sorted(values)
    return ordered[max(0, math.ceil(q / 100 * len(ordered)) - 1)]


class _Sampler:
    """Draws initial states and outcomes with one seeded generator."""

    def __init__(self, task: Task, seed: int) -> None:
        self.rng = random.Random(seed)
        self.initial = [s for _, s in task.initial_states]
        self.initial_cum = list(accumulate(p for p, _ in task.initial_states))
        self._cum: dict[GroundAction, list[float]] = {}

    def initial_state(self) -> frozenset[Atom]:
        return self.initial[self._pick(self.initial_cum)]

    def outcome(self, action: GroundAction) -> tuple[int, GroundOutcome]:
        cum = self._cum.get(action)
        if cum is None:
            cum = self._cum[action] = list(accumulate(o.probability for o in action.outcomes))
        i = self._pick(cum)
        return i, action.outcomes[i]

    def _pick(self, cumulative: list[float]) -> int:
        x = self.rng.random() * cumulative[-1]
        return min(bisect.bisect_right(cumulative, x), len(cumulative) - 1)


def simulate_policy(task: Task, policy: Callable[[frozenset[Atom]], GroundAction | None], *,
                    trials: int = 1000, seed: int = 0, max_steps: int = 1000
                    ) -> SimulationResult:
    """Run ``policy`` ``trials`` times from sampled initial states."""
    started = time.monotonic()
    sampler = _Sampler(task, seed)
    actions: list[int] = []
    failures: Counter = Counter()
    for _ in range(trials):
        state = sampler.initial_state()
        steps = 0
        while not task.is_goal(state):
            if steps >= max_steps:
                failures["step limit"] += 1
                break
            action = policy(state)
            if action is None:
                failures["unhandled state"] += 1
                break
            if not action.applicable(state):
                failures["inapplicable action"] += 1
                break
            state = sampler.outcome(action)[1].apply(state)
            steps += 1
        else:
            actions.append(steps)
    return SimulationResult("policy", trials, len(actions), actions,
                            time.monotonic() - started, failures)


def simulate_replanning(task: Task, planner: DeterminizedPlanner | None = None, *,
                        trials: int = 1000, seed: int = 0, max_steps: int = 1000,
                        max_replans: int = 200, timeout: float = 30.0) -> SimulationResult:
    """Run the replanning executor ``trials`` times; ``planner`` defaults to the
    most-likely determinisation."""
    started = time.monotonic()
    planner = planner or DeterminizedPlanner(task, "most-likely", timeout=timeout)
    calls0, seconds0 = planner.calls, planner.planner_seconds
    sampler = _Sampler(task, seed)
    actions: list[int] = []
    replans: list[int] = []
    failures: Counter = Counter()
    for _ in range(trials):
        state = sampler.initial_state()
        steps, surprises = 0, 0
        answer = planner.plan(state)
        plan = answer.steps
        i = 0
        while not task.is_goal(state):
            if plan is None:
                failures[f"planner: {answer.status}"] += 1
                break
            if steps >= max_steps:
                failures["step limit"] += 1
                break
            if i >= len(plan) or not plan[i][0].applicable(state):
                failures["plan does not apply"] += 1  # cannot happen with checked plans
                break
            action, expected = plan[i]
            index, outcome = sampler.outcome(action)
            successor = outcome.apply(state)
            steps += 1
            if successor != action.outcomes[expected].apply(state):
                surprises += 1
                if surprises > max_replans:
                    failures["replan limit"] += 1
                    break
                answer = planner.plan(successor)
                plan, i = answer.steps, 0
            else:
                i += 1
            state = successor
        else:
            actions.append(steps)
        replans.append(surprises)
    return SimulationResult(f"replanning ({planner.mode})", trials, len(actions), actions,
                            time.monotonic() - started, failures, replans,
                            planner.calls - calls0, planner.planner_seconds - seconds0)
