"""The PPDDL reader, the grounded model and the determinisations."""

from __future__ import annotations

from pathlib import Path

import pytest

from homekb.kb.errors import InputError
from homekb.planning.determinize import DeterminizedPlanner, determinize
from homekb.planning.ppddl import (
    ground,
    parse_domain,
    parse_problem,
    read_domain,
    read_problem,
    relaxed_goal_reachable,
)

DOMAINS = Path(__file__).resolve().parents[2] / "domains"
RECYCLE = DOMAINS / "recycle.ppddl"
UNCERTAIN = DOMAINS / "recycle-uncertain.ppddl"

COIN = """(define (domain coin)
  (:requirements :strips :negative-preconditions :probabilistic-effects)
  (:predicates (heads) (tails) (tossed))
  (:action toss
    :parameters ()
    :precondition (not (tossed))
    :effect (and (tossed)
                 (probabilistic 0.5 (heads) 0.3 (tails))))
  (:action wait :parameters () :effect (and))
  (:action hope :parameters () :effect (probabilistic 0.1 (and)))
  (:action nested
    :parameters ()
    :effect (probabilistic 0.5 (probabilistic 0.5 (heads) 0.5 (tails)) 0.5 (heads))))
"""
COIN_PROBLEM = "(define (problem p) (:domain coin) (:init) (:goal (heads)))"


@pytest.fixture(scope="module")
def recycle():
    domain = read_domain(RECYCLE)
    return domain, read_problem(UNCERTAIN, domain)


def test_recycle_domain_has_the_challenge_vocabulary_of_the_classical_domain(recycle):
    domain, _ = recycle
    classical = read_domain(DOMAINS / "recycle.pddl")  # the same reader reads plain PDDL
    assert domain.name == classical.name == "arm_domain"
    assert domain.predicates == classical.predicates
    assert set(domain.predicates) == {"robot", "object", "area", "position", "bottle", "can",
                                      "pouch", "detected", "at", "hold", "busy"}
    assert [(a.name, [p for p, _ in a.parameters]) for a in domain.actions] == \
        [(a.name, [p for p, _ in a.parameters]) for a in classical.actions] == [
            ("move", ["?r", "?from", "?to"]), ("detect", ["?o", "?a", "?r"]),
            ("pick", ["?o", "?a", "?r"]), ("throw", ["?o", "?p", "?r"])]
    for a in domain.actions:  # only pick differs: it is probabilistic
        b = classical.action(a.name)
        assert a.precondition == b.precondition
        if a.name != "pick":
            assert a.outcomes == b.outcomes


def test_pick_succeeds_with_0_8_and_otherwise_loses_the_detection(recycle):
    domain, _ = recycle
    success, slip = domain.action("pick").outcomes
    assert success.probability == 0.8 and slip.probability == 0.2
    assert set(success.add) == {("hold", "?o", "?r"), ("busy", "?r")}
    assert set(success.delete) == {("at", "?o", "?a"), ("detected", "?o")}
    assert slip.add == () and slip.delete == (("detected", "?o"),)
    assert not any(a.probabilistic for a in domain.actions if a.name != "pick")


def test_uncertain_problem_is_a_distribution_over_three_initial_states(recycle):
    domain, problem = recycle
    task = ground(domain, problem)
    assert len(task.initial_states) == 3
    where = {}
    for p, state in task.initial_states:
        [region] = [a[2] for a in state if a[:2] == ("at", "bottle1")]
        where[region] = p
        assert ("at", "arm", "region1") in state
        assert len(state) == 11  # the arm and ten objects, nothing detected or held
    assert where == {"region1": 0.34, "region2": 0.33, "region3": 0.33}
    assert sum(where.values()) == pytest.approx(1.0)
    commons = [s - {a for a in s if a[:2] == ("at", "bottle1")} for _, s in task.initial_states]
    assert commons[0] == commons[1] == commons[2]


def test_grounding_keeps_exactly_the_statically_possible_actions(recycle):
    task = ground(*recycle)
    counts = {}
    for action in task.actions:
        counts[action.name] = counts.get(action.name, 0) + 1
    # move: 6 places x 5 others; detect/pick: 10 objects x 4 regions; throw: 10 x 2 bins
    assert counts == {"move": 30, "detect": 40, "pick": 40, "throw": 20}
    pick = task.action("pick", "can1", "region1", "arm")
    assert pick.pre_pos == {("at", "arm", "region1"), ("at", "can1", "region1"),
                            ("detected", "can1")}
    assert pick.pre_neg == {("busy", "arm")}
    assert [o.probability for o in pick.outcomes] == [0.8, 0.2]
    # static facts are evaluated away and kept apart from the states
    assert ("bottle", "bottle1") in task.static
    assert all(a[0] in {"at", "detected", "hold", "busy"} for _, s in task.initial_states
               for a in s)


def test_effects_combine_and_leave_the_rest_of_the_probability_to_nothing():
    domain = parse_domain(COIN, "coin.ppddl")
    toss = domain.action("toss")
    outcomes = {frozenset(o.add): o.probability for o in toss.outcomes}
    assert outcomes == {frozenset({("heads",), ("tossed",)}): 0.5,
                        frozenset({("tails",), ("tossed",)}): 0.3,
                        frozenset({("tossed",)}): pytest.approx(0.2)}
    assert all(o.delete == () for o in toss.outcomes)
    assert [o.empty for o in domain.action("wait").outcomes] == [True]
    assert [(o.probability, o.empty) for o in domain.action("hope").outcomes] == [(1.0, True)]
    nested = {o.add: o.probability for o in domain.action("nested").outcomes}
    assert nested == {(("heads",),): 0.75, (("tails",),): 0.25}  # merged by effect


def test_all_outcome_determinisation_drops_outcomes_and_actions_without_effects():
    domain = parse_domain(COIN, "coin.ppddl")
    det = determinize(domain, "all-outcome")
    assert det.origin == {"toss_o0": ("toss", 0), "toss_o1": ("toss", 1),
                          "toss_o2": ("toss", 2), "nested_o0": ("nested", 0),
                          "nested_o1": ("nested", 1)}
    assert sorted(det.dropped) == ["hope", "wait"]
    assert all(len(a.outcomes) == 1 and not a.outcomes[0].empty for a in det.domain.actions)
    likely = determinize(domain, "most-likely")
    assert likely.origin == {"toss": ("toss", 0), "nested": ("nested", 0)}
    # no effect-free action reaches unified-planning / Fast Downward, and it plans
    task = ground(domain, parse_problem(COIN_PROBLEM, domain))
    planner = DeterminizedPlanner(task)
    assert all(a.effects for a in planner.problem(frozenset()).actions)
    answer = planner.plan(task.initial_states[0][1])
    assert answer.status == "solved"
    assert [(str(a), o) for a, o in answer.steps] in ([("(toss)", 0)], [("(nested)", 0)])


def test_most_likely_determinisation_of_pick_keeps_success(recycle):
    det = determinize(recycle[0], "most-likely")
    assert det.origin["pick"] == ("pick", 0)
    all_outcome = determinize(recycle[0], "all-outcome")
    assert {n for n, (orig, _) in all_outcome.origin.items() if orig == "pick"} == \
        {"pick_o0", "pick_o1"}


def test_relaxed_reachability_proves_dead_ends(recycle):
    task = ground(*recycle)
    start = task.initial_states[0][1]
    assert relaxed_goal_reachable(task, start)
    # with the arm nowhere nothing can move it: a dead end
    assert not relaxed_goal_reachable(task, start - {("at", "arm", "region1")})


def test_typed_domains_ground_by_type():
    domain = parse_domain("""(define (domain typed)
      (:requirements :typing :equality)
      (:types place - object room - place)
      (:predicates (at ?p - place) (visited ?r - room))
      (:action go :parameters (?from - place ?to - room)
        :precondition (and (at ?from) (not (= ?from ?to)))
        :effect (and (at ?to) (visited ?to) (not (at ?from)))))""")
    problem = parse_problem("""(define (problem t) (:domain typed)
      (:objects hall - place kitchen bath - room)
      (:init (at hall)) (:goal (and (visited kitchen) (visited bath))))""", domain)
    task = ground(domain, problem)
    assert sorted(a.args for a in task.actions) == [
        ("bath", "kitchen"), ("hall", "bath"), ("hall", "kitchen"), ("kitchen", "bath")]


# ----------------------------------------------------------------------------- bad input

def error_of(domain_text: str, problem_text: str | None = None) -> InputError:
    with pytest.raises(InputError) as info:
        domain = parse_domain(domain_text, "d.ppddl")
        if problem_text is not None:
            ground(domain, parse_problem(problem_text, domain, "p.ppddl"))
    return info.value


SMALL = """(define (domain small)
  (:requirements :strips :probabilistic-effects)
  (:predicates (p ?x) (q))
  (:action a :parameters (?x) :precondition (p ?x)
    :effect (probabilistic 0.5 (q))))"""


@pytest.mark.parametrize("text, where, words", [
    ("(define (domain d)\n  (:predicates (p)\n", (2, 3), "never closed"),
    ("(define (domain d)) )", (1, 21), "no matching '('"),
    ("", (1, 1), "empty file"),
    ("(define (domain d)) (extra)", (1, 21), "after the closing"),
    ("(define (problem d))", (1, 9), "problem file, not a domain"),
    ("(define (domain d) (:requirements :conditional-effects))", (1, 35),
     "requirement :conditional-effects is not supported"),
    ("(define (domain d) (:functions (f)))", (1, 20), "section :functions is not supported"),
    (SMALL.replace(":precondition (p ?x)", ":precondition (p ?x ?x)"), (4, 45),
     "takes 1 argument(s), given 2"),
    (SMALL.replace(":precondition (p ?x)", ":precondition (pp ?x)"), (4, 45),
     "unknown predicate 'pp' (did you mean: p?)"),
    (SMALL.replace(":precondition (p ?x)", ":precondition (p ?y)"), (4, 48),
     "unknown variable '?y'"),
    (SMALL.replace("0.5 (q)", "0.7 (q) 0.6 (p ?x)"), (5, 13), "add up to 1.3, more than 1"),
    (SMALL.replace("0.5 (q)", "half (q)"), (5, 28), "expected a probability, found 'half'"),
    (SMALL.replace("0.5 (q)", "1.5 (q)"), (5, 28), "outside [0, 1]"),
    (SMALL.replace("(probabilistic 0.5 (q))", "(when (q) (p ?x))"), (5, 13),
     "conditional effects (when) is not supported"),
    (SMALL.replace("(probabilistic 0.5 (q))", "(forall (?y) (q))"), (5, 13),
     "universal quantification (forall) is not supported"),
    (SMALL.replace(":precondition (p ?x)", ":precondition (or (p ?x) (q))"), (4, 45),
     "needs the :disjunctive-preconditions"),
    (SMALL.replace(":precondition (p ?x)", ":precondition (not (p ?x))"), (4, 45),
     "negative preconditions need :negative-preconditions"),
    (SMALL.replace(":probabilistic-effects", ":strips"), (5, 13),
     "probabilistic effects need :probabilistic-effects"),
    (SMALL.replace(":parameters (?x)", ":parameters (?x) :duration 3"), (4, 31),
     "unexpected ':duration'"),
    (SMALL.replace("(:predicates", "(:types thing)\n  (:predicates"), (3, 3),
     "(:types ...) needs the :typing requirement"),
    (SMALL.replace("(p ?x) (q))", "(p ?x) (q) (p ?y))"), (3, 27), "predicate 'p' declared twice"),
])
def test_malformed_domains_name_file_line_and_column(text, where, words):
    error = error_of(text)
    assert (error.source, error.line, error.column) == ("d.ppddl", *where)
    assert words in str(error)
    assert str(error).startswith(f"d.ppddl:{where[0]}:{where[1]}: ")


@pytest.mark.parametrize("text, where, words", [
    ("(define (problem p) (:domain other) (:init) (:goal (q)))", (1, 30),
     "problem is for domain 'other'"),
    ("(define (problem p) (:domain small)\n (:objects a)\n (:init (p b)) (:goal (q)))",
     (3, 12), "unknown object 'b'"),
    ("(define (problem p) (:domain small) (:init (not (q))) (:goal (q)))", (1, 44),
     "(not ...) is not allowed in :init"),
    ("(define (problem p) (:domain small) (:init (probabilistic 0.6 (q) 0.6 (q)))"
     " (:goal (q)))", (1, 44), "add up to 1.2"),
    ("(define (problem p) (:domain small) (:init) (:goal (q)) (:metric minimize (c)))",
     (1, 57), "section :metric is not supported"),
    ("(define (problem p) (:domain small) (:init) (:goal (or (q) (q))))", (1, 52),
     "disjunction (or) is supported only in action preconditions"),
    ("(define (problem p) (:domain small) (:init))", (1, 1), "no (:goal ...)"),
    ("(define (problem p) (:domain small) (:objects a) (:init (p a))\n"
     " (:goal (p ?x)))", (2, 12), "variable '?x' where a ground term is required"),
])
def test_malformed_problems_name_file_line_and_column(text, where, words):
    error = error_of(SMALL, text)
    assert (error.source, error.line, error.column) == ("p.ppddl", *where)
    assert words in str(error)


def test_disjunction_over_a_changing_predicate_is_refused_at_its_place():
    text = SMALL.replace(":requirements :strips", ":requirements :strips "
                         ":disjunctive-preconditions").replace(
        ":precondition (p ?x)", ":precondition (or (p ?x) (q))")
    error = error_of(text, "(define (problem p) (:domain small) (:init) (:goal (q)))")
    assert (error.line, error.column) == (4, 45)
    assert "allows (or ...) only over static predicates" in str(error)


def test_unreadable_files_are_reported_with_their_name(tmp_path):
    with pytest.raises(InputError, match="cannot read domain file"):
        read_domain(tmp_path / "missing.ppddl")
    bad = tmp_path / "bad.ppddl"
    bad.write_text("(define (domain d)\n  (:requirements :probabilistic-effects)\n"
                   "  (:predicates (p))\n  (:action a :parameters ()"
                   " :effect (probabilistic 0.5)))\n")
    with pytest.raises(InputError) as info:
        read_domain(bad)
    assert str(info.value).startswith(f"{bad}:4:37: expected (probabilistic P1 E1")
