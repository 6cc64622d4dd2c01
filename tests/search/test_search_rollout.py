"""The expected-cost rollout over the H heuristic: the exact cost of a fixed order, the
rollout's bound against H's own order, and its plan when it looks only at H's choice.

Expected costs here are exact under the rollout's model: each target independently at
one of the places it may be (reachable, fitting), with probability its prior there
renormalised; a strategy's expected cost is the sum over every placement of the targets
of its probability times the simulated time until both are found.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from homekb.kb.maps import open_kb
from homekb.planning import search
from homekb.planning.priors import PriorModel
from homekb.planning.search_space import BASE, REGION, SearchSpace


@pytest.fixture(scope="module")
def demo():
    kb = open_kb(["demo"])
    space = SearchSpace(kb)
    space.prepare(BASE, REGION)
    return kb, space, PriorModel(kb)


def test_fixed_order_cost_matches_a_hand_computation():
    seconds = [10.0, 20.0, 30.0]
    masses = np.array([[0.5, 0.3, 0.2], [0.2, 0.2, 0.6]])
    # P(not both found before step k): 1, 1 - 0.5 * 0.2, 1 - 0.8 * 0.4
    assert search.fixed_order_cost(seconds, masses) == pytest.approx(10 + 20 * 0.9 + 30 * 0.68)
    # the same by enumerating where the two targets are: time until the later is found
    done = np.cumsum(seconds)
    brute = sum(masses[0, i] * masses[1, j] * done[max(i, j)]
                for i, j in itertools.product(range(3), repeat=2))
    assert search.fixed_order_cost(seconds, masses) == pytest.approx(brute) == 48.4
    # one target: E[T] = 10 + 20 * 0.5 + 30 * 0.2
    assert search.fixed_order_cost(seconds, masses[:1]) == pytest.approx(26.0)
    # unequal priority: the weighted mean of the targets' expected times (26 s and 44 s)
    assert search.fixed_order_cost(seconds, masses, [0.7, 0.3]) == pytest.approx(31.4)
    assert search.fixed_order_cost(seconds, masses, [2.0, 2.0]) == pytest.approx(48.4)
    # mass left elsewhere: it is paid on every step
    assert search.fixed_order_cost([10.0, 20.0], np.array([[0.5, 0.3]])) == pytest.approx(20.0)


def _beliefs(prob):
    reach = np.array([p.reachable for p in prob.space.places])
    out = []
    for t in range(len(prob.targets)):
        b = np.where(prob.fit[t] & reach, prob.priors[t], 0.0)
        out.append(b / b.sum())
    return out


def _expected(prob, strategy) -> float:
    """Exact expected seconds until both targets are found, by enumeration."""
    b1, b2 = _beliefs(prob)
    total = 0.0
    for i in np.flatnonzero(b1):
        for j in np.flatnonzero(b2):
            outcome = search.simulate(prob, strategy, [int(i), int(j)])
            assert outcome.success
            total += b1[i] * b2[j] * outcome.time
    return total


def _order_cost(prob, strategy) -> float:
    """Expected cost of the strategy's plan followed as a fixed order (nothing found)."""
    plan = search.plan_steps(prob, strategy)
    places = [s.place for s, _, _ in plan]
    masses = np.array([[b[p] for p in places] for b in _beliefs(prob)])
    return search.fixed_order_cost([c for _, _, c in plan], masses)


PAIRS = [(("remote control", "cup"), (5.0, 2.0)), (("book", "cup"), (2.0, 2.0)),
         (("tennis ball", "water bottle"), (7.0, 2.0)), (("remote control", "book"), (2.0, 1.0)),
         (("cup", "book"), (5.0, 2.0)), (("phone", "remote control"), (3.0, 2.0))]


def test_rollout_never_costs_more_than_h_own_order(demo):
    kb, space, model = demo
    for targets, start in PAIRS:
        prob = search.problem(space, model, list(targets), start=start, memory=False)
        h_order = _order_cost(prob, search.multi_object)
        rollout = _expected(prob, search.rollout)
        # the guarantee: under the model, at most H's own order (nothing found) from here
        assert rollout <= h_order + 1e-6, targets
        if targets in {("tennis ball", "water bottle"), ("remote control", "book"),
                       ("cup", "book"), ("phone", "remote control")}:
            # and here cheaper than H itself, which re-plans after a find (its order does
            # not); no guarantee: with ("remote control", "cup") and ("book", "cup") H's
            # re-planning wins (139.3 s vs 146.4 s, 145.7 s vs 146.2 s)
            assert rollout < _expected(prob, search.multi_object), targets


def test_rollout_with_one_candidate_follows_h(demo):
    kb, space, model = demo
    for targets, start in PAIRS[:2] + [(("book",), (5.0, 2.0))]:
        for mode in (BASE, REGION):
            prob = search.problem(space, model, list(targets), start=start, memory=False,
                                  mode=mode)
            h = [s.place for s, _, _ in search.plan_steps(prob, search.multi_object)]
            one = [s.place for s, _, _ in search.plan_steps(
                prob, lambda p: search.rollout(p, k=1))]
            full = [s.place for s, _, _ in search.plan_steps(
                prob, lambda p: search.rollout(p, k=1, horizon=None))]
            assert one == h == full, (targets, mode)


def test_rollout_finds_both_and_drops_a_found_target(demo):
    kb, space, model = demo
    prob = search.problem(space, model, ["remote control", "cup"], start=(5.0, 2.0),
                          memory=False)
    plan = [s.place for s, _, _ in search.plan_steps(prob, search.rollout)]
    assert sorted(plan) == list(range(prob.n))       # every place once, nothing found
    truth = [plan[1], plan[-1]]
    outcome = search.simulate(prob, search.rollout, truth)
    assert outcome.success and outcome.found_at[0] == 1
    # after the first find, one target is left: the rollout then costs E[T] of the cup
    # alone, so its choices are those of the one-target problem from the same state
    assert len(outcome.steps) <= len(plan)


def test_the_benchmarks_expected_time_equals_the_enumeration(demo):
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench" / "search"))
    import trials

    kb, space, model = demo
    for targets, start in PAIRS[:2]:
        prob = search.problem(space, model, list(targets), start=start, memory=False)
        for strategy in (search.multi_object, search.rollout):
            assert trials.expected_time(prob, strategy) == pytest.approx(
                _expected(prob, strategy), rel=1e-9)
    prob = search.problem(space, model, ["book"], start=(5.0, 2.0), memory=False)
    b = trials.model_beliefs(prob)[0]
    one = sum(b[i] * search.simulate(prob, search.rollout, [int(i)]).time
              for i in np.flatnonzero(b))
    assert trials.expected_time(prob, search.rollout) == pytest.approx(one, rel=1e-9)
