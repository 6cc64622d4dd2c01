"""Search strategies: the concealed condition, the multi-object heuristic, PTPO, baselines.

The concealed-condition home has a chest of four drawers, two of them too shallow for
a cup (a cup must stand upright); the cup was last seen on the table and is now in the
last deep drawer.
"""

from __future__ import annotations

import numpy as np
import pytest
from rdflib import URIRef

from homekb.kb.homefile import compile_home
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import KNOWROB
from homekb.kb.store import KnowledgeBase
from homekb.planning import baselines, search
from homekb.planning.priors import PriorModel
from homekb.planning.search_space import BASE, OPEN, REGION, SearchSpace

NS = "http://homekb.org/tests/concealed#"

CHEST_HOME = """\
homekb: 1
namespace: http://homekb.org/tests/concealed#
rooms:
  - {name: Kitchen1, class: Kitchen, box: {x: [0, 5], y: [0, 4]}}
furniture:
  - name: DrawerA
    class: Drawer
    pose: {x: 2.0, y: 3.7, z: 0.835, facing: -90}
    size: [0.6, 0.6, 0.07]
    parts: [{name: FrontA, joint: {type: prismatic, max: 0.45}}]
  - name: DrawerB
    class: Drawer
    pose: {x: 2.0, y: 3.7, z: 0.755, facing: -90}
    size: [0.6, 0.6, 0.09]
    parts: [{name: FrontB, joint: {type: prismatic, max: 0.45}}]
  - name: DrawerC
    class: Drawer
    pose: {x: 2.0, y: 3.7, z: 0.56, facing: -90}
    size: [0.6, 0.6, 0.30]
    parts: [{name: FrontC, joint: {type: prismatic, max: 0.45}}]
  - name: DrawerD
    class: Drawer
    pose: {x: 2.0, y: 3.7, z: 0.205, facing: -90}
    size: [0.6, 0.6, 0.40]
    parts: [{name: FrontD, joint: {type: prismatic, max: 0.45}}]
  - {name: Counter1, class: CounterTop, pose: {x: 2.0, y: 3.675, z: 0.89, facing: -90},
     size: [0.65, 0.8, 0.04]}
  - {name: Table1, class: KitchenTable, pose: {x: 2.5, y: 1.2}, size: [0.8, 1.2, 0.75]}
objects:
  - {name: Cup1, class: Cup, on: Table1, at: {x: 0.1, y: 0.2}, size: [0.08, 0.08, 0.1]}
"""


@pytest.fixture(scope="module")
def chest():
    kb = KnowledgeBase()
    kb.add_triples(compile_home(kb, CHEST_HOME, "<chest home>")[0])
    return kb, SearchSpace(kb), PriorModel(kb)


@pytest.fixture(scope="module")
def demo():
    kb = open_kb(["demo"])
    return kb, SearchSpace(kb), PriorModel(kb)


def test_concealed_cup_found_without_opening_drawers_too_small(chest):
    kb, space, model = chest
    drawers = {n: space.index[URIRef(NS + n)] for n in ("DrawerA", "DrawerB", "DrawerC",
                                                        "DrawerD")}
    # the four drawers are one piece of furniture: one base place
    assert len({space.places[i].unit for i in drawers.values()}) == 1
    for target in (URIRef(NS + "Cup1"), "cup"):  # the cup of the map, and any cup
        prob = search.problem(space, model, [target], start=(2.5, 2.3))
        assert prob.memory == [space.index[URIRef(NS + "Table1")]]  # last seen there
        assert not prob.fit[0, drawers["DrawerA"]] and not prob.fit[0, drawers["DrawerB"]]
        assert prob.fit[0, drawers["DrawerC"]] and prob.fit[0, drawers["DrawerD"]]
        truth = [drawers["DrawerD"]]
        ours = search.simulate(prob, search.staged, truth)
        semantic = search.simulate(prob, search.semantic_only, truth)
        assert ours.success and semantic.success
        opened = [s.place for s in ours.steps if s.action == OPEN]
        assert drawers["DrawerA"] not in opened and drawers["DrawerB"] not in opened
        assert ours.opened == 2 and semantic.opened == 4
        assert ours.time < semantic.time
        assert ours.steps[0].stage == search.SPATIAL  # the table first: last seen there
        assert ours.steps[-1].place == drawers["DrawerD"]


def test_concealed_cup_in_the_kb_itself_is_found_where_it_is(chest):
    kb, space, model = chest
    cup = URIRef(NS + "Cup1")
    old = kb.pose(cup)
    moved = old.copy()
    moved[:3, 3] = kb.pose(URIRef(NS + "DrawerD"))[:3, 3] + np.array([0.1, 0.0, -0.14])
    kb.set_pose(cup, moved)
    try:
        prob = search.problem(space, model, [cup], start=(2.5, 2.3))
        # the map says the cup is in DrawerD: the spatial stage opens it first
        assert prob.memory == [space.index[URIRef(NS + "DrawerD")]]
        plan = search.plan_steps(prob, search.staged)
        assert plan[0][0].landmark == URIRef(NS + "DrawerD") and plan[0][0].action == OPEN
    finally:
        kb.set_pose(cup, old)


def test_multi_object_heuristic_and_its_drop_to_single_object(demo):
    kb, space, model = demo
    prob = search.problem(space, model, ["remote control", "cup"], weights=[0.7, 0.3],
                          start=(5.0, 2.0), memory=False)
    d = search.effort(prob, space.distances_to((5.0, 2.0), BASE))
    h = d / (0.7 * prob.priors[0] + 0.3 * prob.priors[1])
    truth = [space.index[KNOWROB.Shelf115], space.index[KNOWROB.KitchenTable100]]
    outcome = search.simulate(prob, search.multi_object, truth)
    assert outcome.steps[0].place == int(np.argmin(h))
    assert outcome.success
    # once the remote is found, the next place minimises Dist / P(cup) alone
    k = outcome.found_at[0]
    assert k < outcome.found_at[1]
    visited = {s.place for s in outcome.steps[:k + 1]}
    position = _replay(prob, outcome.steps[:k + 1])
    cup = np.where([i in visited for i in range(prob.n)], 0.0, prob.priors[1])
    cup = cup / cup.sum()
    d = search.effort(prob, space.distances_to(position, BASE))
    scores = np.where(cup > 0, d / np.where(cup > 0, cup, 1), np.inf)
    for i in visited:
        scores[i] = np.inf
    assert outcome.steps[k + 1].place == int(np.argmin(scores))


def _replay(prob, steps):
    position = prob.start
    for step in steps:
        _, position = prob.arrive(step.place, position, step.action)
    return position


def test_observable_regions_are_never_farther_than_base_places(demo):
    kb, space, model = demo
    base = space.distances_to((5.0, 2.0), BASE)
    region = space.distances_to((5.0, 2.0), REGION)
    inspect = [p.index for p in space.places if p.action == "inspect"]
    assert all(region[i] <= base[i] + 1e-9 for i in inspect)
    assert region[space.index[KNOWROB.Sofa110]] < base[space.index[KNOWROB.Sofa110]]
    # closed containers are opened from their base place in both modes
    fridge = space.index[KNOWROB.Refrigerator20]
    assert region[fridge] == pytest.approx(base[fridge])


def test_paths_go_around_furniture_not_through_it(demo):
    kb, space, model = demo
    # from one side of the kitchen table to the other: longer than the straight line
    a, b = (2.4, 0.7), (2.4, 2.3)
    assert space.distance(a, b) > 1.6 + 0.5


def test_baselines_visit_every_candidate_once(demo):
    kb, space, model = demo
    prob = search.problem(space, model, ["book"], start=(5.0, 2.0), memory=False)
    for strategy in (baselines.distance_tsp, baselines.nearest_neighbour,
                     baselines.greedy_prior, baselines.seeded_random(4), search.room_first,
                     search.staged, search.multi_object, search.rollout):
        plan = search.plan_steps(prob, strategy)
        places = [s.place for s, _, _ in plan]
        assert sorted(places) == list(range(prob.n)), strategy
    greedy = [s.place for s, _, _ in search.plan_steps(prob, baselines.greedy_prior)]
    assert greedy[0] == int(np.argmax(prob.priors[0]))
    tsp_a = [s.place for s, _, _ in search.plan_steps(prob, baselines.distance_tsp)]
    tsp_b = [s.place for s, _, _ in search.plan_steps(prob, baselines.distance_tsp)]
    assert tsp_a == tsp_b
    expected = search.expected_cost(prob, search.plan_steps(prob, search.multi_object))
    assert 0 < expected < sum(c for _, _, c in search.plan_steps(prob, search.multi_object))


def test_post_task_position(demo):
    kb, space, model = demo
    living = [KNOWROB.Sofa110, KNOWROB.CoffeeTable112, KNOWROB.Shelf115]
    weights = np.array([1.0 if p.landmark in living else 0.0 for p in space.places])
    best = search.ptpo_position(space, weights, agent=(2.0, 2.0))
    assert space.room_at(best.xy) == KNOWROB.LivingRoom1
    # the literal reading divides by the agent's distance to Q: it stays in the kitchen
    literal = search.ptpo_position(space, weights, agent=(2.0, 2.0), reading="agent")
    assert space.room_at(literal.xy) == KNOWROB.Kitchen1
    assert space.room_steps(KNOWROB.Kitchen1, KNOWROB.LivingRoom1) == 1
