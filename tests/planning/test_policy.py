"""PRP-style policies: construction, the checker, and simulation against replanning."""

from __future__ import annotations

from pathlib import Path

import pytest

from homekb.planning.determinize import DeterminizedPlanner, Forbidden, PartialState
from homekb.planning.policy import (
    NOT_CLOSED,
    STRONG,
    STRONG_CYCLIC,
    Policy,
    build_policy,
    classify,
    plan_rules,
    regress,
)
from homekb.planning.ppddl import ground, parse_domain, parse_problem, read_domain, read_problem
from homekb.planning.simulate import percentile, simulate_policy, simulate_replanning

DOMAINS = Path(__file__).resolve().parents[2] / "domains"

BRIDGE = """(define (domain bridge)
  (:requirements :strips :probabilistic-effects)
  (:predicates (at-start) (at-middle) (at-goal) (fallen))
  (:action shortcut :parameters () :precondition (at-start)
    :effect (probabilistic 0.9 (and (at-goal) (not (at-start)))
                           0.1 (and (fallen) (not (at-start)))))
  (:action walk :parameters () :precondition (at-start)
    :effect (and (at-middle) (not (at-start))))
  (:action climb :parameters () :precondition (at-middle)
    :effect (probabilistic 0.5 (and (at-goal) (not (at-middle))))))"""
CROSS = "(define (problem cross) (:domain bridge) (:init (at-start)) (:goal (at-goal)))"

SMALL_RECYCLE = """(define (problem small) (:domain arm_domain)
  (:objects arm region1 region2 bottle_bin can_bin bottle1 can1)
  (:init (robot arm) (area region1) (area region2) (position bottle_bin) (position can_bin)
         (object bottle1) (object can1) (bottle bottle1) (can can1) (at arm region1)
         (probabilistic 0.5 (at bottle1 region1) 0.5 (at bottle1 region2))
         (at can1 region2))
  (:goal (and (at bottle1 bottle_bin) (at can1 can_bin))))"""


def task_of(domain_text: str, problem_text: str):
    domain = parse_domain(domain_text)
    return ground(domain, parse_problem(problem_text, domain))


def strong_cyclic_states(task):
    """Exact check by explicit search (tests only): the states, reachable from the initial
    states by any actions, from which a strong-cyclic policy reaches the goal."""
    frontier = [s for _, s in task.initial_states]
    reach = set(frontier)
    while frontier:
        state = frontier.pop()
        if task.is_goal(state):
            continue
        for action in task.applicable(state):
            for outcome in action.outcomes:
                nxt = outcome.apply(state)
                if nxt not in reach:
                    reach.add(nxt)
                    frontier.append(nxt)
    alive = set(reach)
    while True:
        good = {s for s in alive if task.is_goal(s)}
        changed = True
        while changed:
            changed = False
            for state in alive - good:
                for action in task.applicable(state):
                    succ = [o.apply(state) for o in action.outcomes]
                    if all(x in alive for x in succ) and any(x in good for x in succ):
                        good.add(state)
                        changed = True
                        break
        if good == alive:
            return alive
        alive = good


def expected_actions(task, policy) -> float:
    """The exact expected number of actions to the goal (value iteration on the policy's
    Markov chain), averaged over the initial distribution."""
    states, frontier = set(), [s for _, s in task.initial_states]
    while frontier:
        s = frontier.pop()
        if s in states or task.is_goal(s):
            continue
        states.add(s)
        frontier.extend(o.apply(s) for o in policy(s).outcomes)
    value = dict.fromkeys(states, 0.0)
    for _ in range(5000):
        delta = 0.0
        for s in states:
            new = 1 + sum(o.probability * value.get(o.apply(s), 0.0)
                          for o in policy(s).outcomes)
            delta = max(delta, abs(new - value[s]))
            value[s] = new
        if delta < 1e-12:
            break
    return sum(p * value[s] for p, s in task.initial_states)


@pytest.fixture(scope="module")
def recycle():
    domain = read_domain(DOMAINS / "recycle.ppddl")
    task = ground(domain, read_problem(DOMAINS / "recycle-uncertain.ppddl", domain))
    built = build_policy(task, DeterminizedPlanner(task, "all-outcome"), timeout=120)
    return task, built


def test_recycle_policy_is_strong_cyclic_and_reaches_the_goal_in_every_trial(recycle):
    task, built = recycle
    assert built.status == "solved" and built.rounds == 1 and not built.dead_ends
    # one Fast Downward plan per initial state; every slipped grasp is connected back to the
    # policy by detecting the object again, without the planner
    assert built.planner_calls == 3 and built.connected >= 10
    check = classify(task, built.policy)
    assert check.policy_class == STRONG_CYCLIC
    assert check.closed and check.proper and not check.acyclic
    assert check.unhandled == [] and check.trapped == [] and check.goal_states == 1
    result = simulate_policy(task, built.policy, trials=1000, seed=7)
    assert result.successes == 1000 and result.success_rate == 1.0
    assert not result.failures
    # every object needs detect, pick and throw, and the arm must go to all four regions and
    # both bins: no run is shorter than 10 * 3 + 6 actions
    assert min(result.actions) >= 36
    assert result.p95_actions >= result.mean_actions
    # the Monte-Carlo mean agrees with the exact expectation of the policy's Markov chain
    exact = expected_actions(task, built.policy)
    spread = (sum((a - result.mean_actions) ** 2 for a in result.actions) / 999) ** 0.5
    assert abs(result.mean_actions - exact) < 4 * spread / 1000 ** 0.5
    # the replanning baseline, beside it: it also always succeeds here (no dead ends)
    baseline = simulate_replanning(task, DeterminizedPlanner(task, "most-likely"),
                                   trials=1000, seed=7)
    assert baseline.success_rate == 1.0
    assert baseline.mean_actions == pytest.approx(exact, rel=0.05)
    assert baseline.planner_calls >= 3  # at least one plan per initial state
    # it replans after every slip: 10 picks, each failing a geometric number of times with
    # mean 0.2 / 0.8, so 2.5 slips per run on average (standard error about 0.06)
    assert baseline.mean_replans == pytest.approx(2.5, abs=0.25)


def test_recycle_policy_covers_every_initial_location_of_the_bottle(recycle):
    task, built = recycle
    for _, start in task.initial_states:
        [region] = [a[2] for a in start if a[:2] == ("at", "bottle1")]
        action = built.policy(start)
        assert action is not None and action.applicable(start)
        # following the intended outcomes, bottle1 is picked in the region it starts in
        state, picked = start, None
        while not task.is_goal(state):
            rule = built.policy.rule_for(state)
            if rule.action.name == "pick" and rule.action.args[0] == "bottle1":
                picked = rule.action.args[1]
            state = rule.action.outcomes[rule.outcome].apply(state)
        assert picked == region


def test_a_slipped_grasp_is_followed_by_detecting_again_and_retrying(recycle):
    task, built = recycle
    state = task.initial_states[0][1]
    while built.policy(state).name != "pick":
        rule = built.policy.rule_for(state)
        state = rule.action.outcomes[rule.outcome].apply(state)
    pick = built.policy(state)
    obj = pick.args[0]
    slipped = pick.outcomes[1].apply(state)
    assert ("detected", obj) not in slipped and ("at", obj, pick.args[1]) in slipped
    names = []
    state = slipped
    while not (names and names[-1] == ("pick", obj)):
        rule = built.policy.rule_for(state)
        names.append((rule.action.name, rule.action.args[0]))
        state = rule.action.outcomes[rule.outcome].apply(state)
    assert ("detect", obj) in names


def test_small_recycle_policy_agrees_with_an_exact_explicit_search():
    domain = read_domain(DOMAINS / "recycle.ppddl")
    task = ground(domain, parse_problem(SMALL_RECYCLE, domain))
    built = build_policy(task)
    check = classify(task, built.policy)
    assert built.status == "solved" and check.policy_class == STRONG_CYCLIC
    solvable = strong_cyclic_states(task)
    assert all(s in solvable for _, s in task.initial_states)
    # every state the policy can reach is one from which the goal stays reachable
    reached, frontier = set(), [s for _, s in task.initial_states]
    while frontier:
        s = frontier.pop()
        if s in reached or task.is_goal(s):
            continue
        reached.add(s)
        frontier.extend(o.apply(s) for o in built.policy(s).outcomes)
    assert reached <= solvable and len(reached) == check.reachable_states - check.goal_states
    assert simulate_policy(task, built.policy, trials=1000, seed=1).success_rate == 1.0


def test_policy_avoids_a_dead_end_that_the_replanner_walks_into():
    task = task_of(BRIDGE, CROSS)
    built = build_policy(task)
    assert built.status == "solved" and built.rounds == 2
    assert [str(d) for d in built.dead_ends] == [
        "(and (not (at-goal)) (not (at-middle)) (not (at-start)))"]  # fallen, generalised
    start = task.initial_states[0][1]
    assert str(built.policy(start)) == "(walk)"  # never the risky shortcut
    assert built.policy.is_forbidden(start, task.action("shortcut"))
    check = classify(task, built.policy)
    assert check.policy_class == STRONG_CYCLIC and check.reachable_states == 3
    policy_run = simulate_policy(task, built.policy, trials=1000, seed=3)
    assert policy_run.success_rate == 1.0
    assert policy_run.mean_actions == pytest.approx(3.0, abs=0.2)  # 1 + 1/0.5
    replanned = simulate_replanning(task, trials=1000, seed=3)  # most-likely: shortcut
    assert 0.86 <= replanned.success_rate <= 0.94
    assert set(replanned.failures) == {"planner: no-plan"}
    assert replanned.mean_actions == 1.0
    assert replanned.planner_calls == 1  # the dead end is proven without Fast Downward
    # planning on the all-outcome determinisation makes the same optimistic choice
    optimistic = simulate_replanning(task, DeterminizedPlanner(task, "all-outcome"),
                                     trials=1000, seed=3)
    assert optimistic.success_rate == replanned.success_rate


def test_unavoidable_dead_ends_give_a_best_effort_policy_that_is_not_closed():
    walk = BRIDGE.index("  (:action walk")
    cliff = BRIDGE[:walk] + BRIDGE[BRIDGE.index("  (:action climb"):]
    task = task_of(cliff, CROSS)
    built = build_policy(task)
    assert built.status == "no-plan" and len(built.unsolvable_initial_states) == 1
    check = classify(task, built.policy)
    assert check.policy_class == NOT_CLOSED and not check.closed and len(check.unhandled) == 1
    start = task.initial_states[0][1]
    assert str(built.policy(start)) == "(shortcut)"
    run = simulate_policy(task, built.policy, trials=1000, seed=3)
    assert 0.86 <= run.success_rate <= 0.94 and set(run.failures) == {"unhandled state"}


def test_a_policy_without_cycles_is_strong():
    domain = BRIDGE.replace("(probabilistic 0.5 (and (at-goal) (not (at-middle))))",
                            "(and (at-goal) (not (at-middle)))")
    task = task_of(domain, CROSS)
    built = build_policy(task)
    assert classify(task, built.policy).policy_class == STRONG
    run = simulate_policy(task, built.policy, trials=200, seed=0)
    assert run.actions == [2] * 200 and run.p95_actions == 2


def test_checker_finds_unhandled_trapped_and_inapplicable_states():
    task = task_of(BRIDGE, CROSS)
    walk, climb = task.action("walk"), task.action("climb")
    start = task.initial_states[0][1]
    # walks, then has nothing to do
    check = classify(task, lambda s: walk if s == start else None)
    assert check.policy_class == NOT_CLOSED and check.unhandled == [frozenset({("at-middle",)})]
    # takes an action that does not apply
    check = classify(task, lambda s: climb)
    assert check.policy_class == NOT_CLOSED and check.inapplicable == [start]
    # a closed loop that never reaches the goal
    loop = task_of(BRIDGE.replace("(:action walk :parameters () :precondition (at-start)\n"
                                  "    :effect (and (at-middle) (not (at-start))))",
                                  "(:action stay :parameters () :precondition (at-start)"
                                  " :effect (probabilistic 0.5 (and)))"), CROSS)
    stay = loop.action("stay")
    check = classify(loop, lambda s: stay)
    assert check.closed and not check.proper and check.trapped == [start]
    assert check.policy_class == NOT_CLOSED


def test_regression_gives_the_weakest_condition_of_a_plan_suffix():
    domain = read_domain(DOMAINS / "recycle.ppddl")
    task = ground(domain, parse_problem(SMALL_RECYCLE, domain))
    throw = task.action("throw", "can1", "can_bin", "arm")
    goal = PartialState(task.goal_pos, task.goal_neg)
    before = regress(goal, throw, throw.outcomes[0])
    assert before.pos == {("at", "bottle1", "bottle_bin"), ("at", "arm", "can_bin"),
                          ("hold", "can1", "arm")}
    assert before.neg == frozenset()
    pick = task.action("pick", "can1", "region2", "arm")
    needs_detection = PartialState(frozenset({("detected", "can1")}), frozenset())
    assert regress(needs_detection, pick, pick.outcomes[1]) is None  # a slip loses it
    assert regress(needs_detection, pick, pick.outcomes[0]) is None  # so does a grasp
    steps = [(task.action("move", "arm", "region2", "can_bin"), 0), (throw, 0)]
    rules = plan_rules(task, steps)
    assert [(str(r.action), r.distance) for r in rules] == [
        ("(throw can1 can_bin arm)", 1), ("(move arm region2 can_bin)", 2)]
    assert rules[1].condition.pos == {("at", "bottle1", "bottle_bin"), ("at", "arm", "region2"),
                                      ("hold", "can1", "arm")}


def test_forbidden_pairs_reach_the_planner_as_preconditions():
    task = task_of(BRIDGE, CROSS)
    start = task.initial_states[0][1]
    planner = DeterminizedPlanner(task)
    assert [str(a) for a, _ in planner.plan(start).steps] == ["(shortcut)"]
    avoid = Forbidden(task.action("shortcut"), PartialState(frozenset({("at-start",)}),
                                                            frozenset()))
    steps = planner.plan(start, [avoid]).steps
    assert [(str(a), o) for a, o in steps] == [("(walk)", 0), ("(climb)", 0)]
    policy = Policy(task, plan_rules(task, planner.plan(start).steps), [avoid])
    assert policy(start) is None  # its only rule is forbidden there


def test_percentile_is_nearest_rank():
    assert percentile(list(range(1, 101)), 95) == 95
    assert percentile([5], 95) == 5 and percentile([], 95) is None
    assert percentile([1, 2, 3, 4], 50) == 2
