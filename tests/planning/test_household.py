"""Household planning on the demo home and CCRL2: problems from the KB, goals, diagnosis."""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pytest
from rdflib import RDF, Literal, URIRef
from rdflib.namespace import XSD

from homekb.kb.computables import relations_of
from homekb.kb.errors import InputError, UnknownTermError
from homekb.kb.fit import fits
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import KNOWROB, local_name
from homekb.kb.place_at import place_at
from homekb.kb.store import KnowledgeBase
from homekb.kb.verify import movable_objects, verify
from homekb.planning import household
from homekb.planning.goals import And, Atom, Not, Or, parse_goal, tidy_targets
from homekb.planning.household import emit_pddl, plan_household
from homekb.planning.navigation import DELTA, ROBOT_RADIUS
from homekb.planning.problem import build_problem, read_pddl
from homekb.planning.solve import solve

DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data" / "knowrob"
CCRL2 = [DATA / "ccrl2_semantic_map.owl", DATA / "ccrl2_map_objects.owl"]


@pytest.fixture(scope="module")
def demo() -> KnowledgeBase:
    kb = open_kb(["demo"])
    kb.refresh()
    return kb


@pytest.fixture(scope="module")
def demo_tidy(demo):
    return plan_household(demo, "tidy")


@pytest.fixture(scope="module")
def demo_verdicts(demo):
    return {obj: verify(demo, obj) for obj in movable_objects(demo)}


def names(step: dict) -> list[str]:
    return [local_name(a) for a in step["args"]]


def index_of(steps: list[dict], action: str, *args: str) -> int:
    for i, step in enumerate(steps):
        if step["action"] == action and names(step)[:len(args)] == list(args):
            return i
    raise AssertionError(f"no {action} {args} in {[(s['action'], names(s)) for s in steps]}")


def final_facts(answer) -> set[tuple[str, ...]]:
    """The true facts of the plan's last state, with KB local names."""
    hp, result = answer.problem, answer.result
    state = result.trace[-1]
    facts = set()
    em = hp.problem.environment.expression_manager
    items = [hp.objects[i] for i in hp.items]
    places = [hp.objects[c] for c in {*hp.containers, *hp.surfaces}]
    for name in ("in", "on"):
        fluent = hp.problem.fluent(name)
        for item in items:
            for place in places:
                if state.get_value(em.FluentExp(fluent, (item, place))).is_true():
                    facts.add((name, item.name, place.name))
    opened = hp.problem.fluent("opened")
    for c in hp.containers:
        if state.get_value(em.FluentExp(opened, (hp.objects[c],))).is_true():
            facts.add(("opened", hp.objects[c].name))
    return facts


def left_open(answer) -> set[str]:
    """Containers with a door or front that the plan leaves open."""
    doors = {local_name(str(c)) for c in answer.problem.openable}
    return {f[1] for f in final_facts(answer) if f[0] == "opened" and f[1] in doors}


# ------------------------------------------------------------------ must work
def test_cup_into_the_dishwasher(demo):
    answer = plan_household(demo, "(in Cup67 Dishwasher30)")
    assert answer.status == "solved" and answer.result.plan is not None
    steps = answer.steps
    assert steps[0]["action"] == "navigate"
    opened = index_of(steps, "open", "Dishwasher30")
    picked = index_of(steps, "pick-from", "Cup67", "Drawer13")
    placed = index_of(steps, "place-in", "Cup67", "Dishwasher30")
    closed = index_of(steps, "close", "Dishwasher30")
    assert index_of(steps, "open", "Drawer13") < picked < placed
    assert opened < placed < closed
    assert steps[-1]["action"] == "close"
    facts = final_facts(answer)
    assert ("in", "Cup67", "Dishwasher30") in facts
    assert left_open(answer) == set()  # everything closed again
    assert answer.cost == pytest.approx(sum(s["cost"] for s in steps))
    assert all(s["args"][0].startswith("http://") for s in steps)


def test_cup_into_the_dishwasher_optimally_opens_the_dishwasher_first(demo):
    answer = plan_household(demo, "(in Cup67 Dishwasher30)", optimal=True)
    assert answer.status == "solved-optimally"
    assert [(s["action"], names(s)[:1]) for s in answer.steps] == [
        ("navigate", ["RobotStart"]), ("open", ["Dishwasher30"]),
        ("navigate", ["BasePlace-Dishwasher30"]), ("open", ["Drawer13"]),
        ("pick-from", ["Cup67"]), ("navigate", ["BasePlace-Drawer13"]),
        ("place-in", ["Cup67"]), ("close", ["Dishwasher30"]),
        ("navigate", ["BasePlace-Dishwasher30"]), ("close", ["Drawer13"])]
    satisficing = plan_household(demo, "(in Cup67 Dishwasher30)")
    assert answer.cost <= satisficing.cost


def test_milk_into_the_refrigerator_opens_and_closes_its_door(demo):
    answer = plan_household(demo, "(in CowsMilk-Product101 Refrigerator20)")
    assert answer.status == "solved"
    steps = answer.steps
    opened = index_of(steps, "open", "Refrigerator20")
    placed = index_of(steps, "place-in", "CowsMilk-Product101", "Refrigerator20")
    closed = index_of(steps, "close", "Refrigerator20")
    assert opened < placed < closed
    assert index_of(steps, "pick-up", "CowsMilk-Product101", "KitchenTable100") < placed
    assert ("in", "CowsMilk-Product101", "Refrigerator20") in final_facts(answer)


def test_tidy_puts_every_misplaced_object_where_verify_suggests(demo_tidy, demo_verdicts):
    answer = demo_tidy
    assert answer.status == "solved"
    facts = final_facts(answer)
    checked = 0
    for obj, verdict in demo_verdicts.items():
        if verdict.verdict != "misplaced":
            continue
        name = local_name(str(obj))
        if not verdict.suggestions:
            assert any(name in note for note in answer.notes)
            continue
        allowed = {local_name(s["place"]) for s in verdict.suggestions}
        ends = {f[2] for f in facts if f[0] in ("in", "on") and f[1] == name}
        assert ends & allowed, f"{name} ends in {ends}, allowed {allowed}"
        checked += 1
    assert checked == 6  # Cup81, DinnerFork83, milk, DinnerPlate102, Book111, Cup114
    assert left_open(answer) == set()


def test_tidy_leaves_the_target_to_the_planner(demo_tidy):
    hp = demo_tidy.problem
    formula = hp.goal_formula
    assert isinstance(formula, And)
    cup = next(part for part in formula.args if isinstance(part, Or)
               and part.args[0].args[0] == KNOWROB.Cup81)
    targets = {local_name(str(a.args[1])) for a in cup.args}
    assert {"Dishwasher30", "Cupboard40", "Drawer13"} <= targets
    # for the planner: (stowed cup81) with the storage places as facts, no disjunction
    text = hp.writer.get_problem()
    goal = text.split("(:goal", 1)[1]
    assert "(stowed cup81)" in goal and " or " not in goal.replace("(or", " or ")
    for place in ("dishwasher30", "cupboard40", "drawer13"):
        assert f"(storage cup81 {place})" in text
    assert "confirm-stored" not in {s["action"] for s in demo_tidy.steps}
    raw = {ai.action.name for ai in demo_tidy.result.plan.actions}
    assert "confirm-stored" in raw


def test_place_at_task_for_a_cup_released_in_a_drawer(demo):
    task = place_at(demo, KNOWROB.Cup81, (2.55, 3.6, 0.85)).to_dict()
    assert task["target"] == str(KNOWROB.Drawer50)
    assert [s["action"] for s in task["steps"]] == ["open", "place-in", "close"]
    answer = plan_household(demo, task)
    assert answer.status == "solved"
    steps = answer.steps
    opened = index_of(steps, "open", "Drawer50")
    placed = index_of(steps, "place-in", "Cup81", "Drawer50")
    closed = index_of(steps, "close", "Drawer50")
    assert opened < placed < closed
    assert ("in", "Cup81", "Drawer50") in final_facts(answer)


@pytest.mark.skipif(not all(p.is_file() for p in CCRL2),
                    reason="needs ../shared/data/knowrob (the CCRL2 maps)")
def test_ccrl2_tidy_moves_buttermilk_into_the_refrigerator():
    kb = open_kb([str(p) for p in CCRL2])
    answer = plan_household(kb, "tidy")
    assert answer.status == "solved"
    facts = final_facts(answer)
    assert ("in", "buttermilk1", "Refrigerator67") in facts
    placed = index_of(answer.steps, "place-in", "buttermilk1", "Refrigerator67")
    assert index_of(answer.steps, "open", "Refrigerator67") < placed
    assert index_of(answer.steps, "pick-from", "buttermilk1", "Oven19") < placed


# ------------------------------------------------------------------ diagnosis
def small_home(extra_objects: str = "", extra_furniture: str = "") -> KnowledgeBase:
    text = f"""
homekb: 1
rooms:
  - {{name: Kitchen1, class: Kitchen, box: {{x: [0, 4], y: [0, 3]}}}}
furniture:
  - name: Cupboard1
    class: Cupboard
    pose: {{x: 1.0, y: 2.7, facing: -90}}
    size: {{depth: 0.3, width: 0.25, height: 0.25}}
    parts:
      - name: Door2
        joint: {{name: Hinge3, type: hinged, side: right, min: 0.0, max: 1.6}}
        parts:
          - {{name: Handle4, class: Handle, size: [0.03, 0.02, 0.1]}}
  - name: Cupboard5
    class: Cupboard
    pose: {{x: 2.0, y: 2.7, facing: -90}}
    size: {{depth: 0.3, width: 0.25, height: 0.25}}
    parts:
      - name: Door6
        joint: {{name: Hinge7, type: hinged, side: right, min: 0.0, max: 1.6}}
        parts:
          - {{name: Handle8, class: Handle, size: [0.03, 0.02, 0.1]}}
  - name: Table9
    class: KitchenTable
    pose: {{x: 2.0, y: 1.0, yaw: 0}}
    size: {{depth: 0.8, width: 1.2, height: 0.75}}
{extra_furniture}
objects:
  - {{name: Cup10, class: Cup, on: Table9, at: {{x: 0.2, y: 0.3}}, size: [0.2, 0.2, 0.15]}}
  - {{name: Cup11, class: Cup, on: Table9, at: {{x: -0.2, y: -0.3}}, size: [0.2, 0.2, 0.15]}}
{extra_objects}
"""
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "small.yaml"
        path.write_text(text, encoding="utf-8")
        kb = open_kb([str(path)])
    kb.refresh()
    return kb


def test_capacity_is_respected_and_tidy_chooses_among_containers():
    kb = small_home()
    hp = build_problem(kb, "tidy")
    assert hp.capacity[KNOWROB.Cupboard1] == 1 and hp.capacity[KNOWROB.Cupboard5] == 1
    answer = plan_household(kb, "tidy")
    assert answer.status == "solved"
    facts = final_facts(answer)
    homes = {f[2] for f in facts if f[0] == "in" and f[1] in ("Cup10", "Cup11")}
    assert homes == {"Cupboard1", "Cupboard5"}  # one each: neither holds two
    both = plan_household(kb, "(and (in Cup10 Cupboard1) (in Cup11 Cupboard1))")
    assert both.status == "no-plan" and not both.reasons  # the planner proves it


def test_object_larger_than_every_allowed_container_is_no_plan_before_planning(monkeypatch):
    kb = small_home("  - {name: Pot12, class: Cup, on: Table9, at: {x: 0.0, y: 0.0}, "
                    "size: [0.5, 0.5, 0.4]}")

    def no_planner(*args, **kwargs):
        raise AssertionError("the planner must not be called")

    monkeypatch.setattr(household, "solve", no_planner)
    answer = plan_household(kb, "tidy")
    assert answer.status == "no-plan" and answer.result is None
    kinds = {(r.kind, local_name(r.subject)) for r in answer.reasons}
    assert ("no-place", "Pot12") in kinds and ("no-fit", "Pot12") in kinds
    assert "Pot12 (0.50 x 0.50 x 0.40 m) does not fit Cupboard1's interior" in answer.message
    single = plan_household(kb, "(in Pot12 Cupboard5)")
    assert single.status == "no-plan" and "does not fit Cupboard5" in single.message


def test_container_with_no_way_to_open_it_is_named():
    kb = small_home()
    kb.forget(KNOWROB.Hinge3, KNOWROB.maxJointValue)
    kb.tell(KNOWROB.Hinge3, KNOWROB.maxJointValue, Literal(0.0, datatype=XSD.double))
    answer = plan_household(kb, "(in Cup10 Cupboard1)")
    assert answer.status == "no-plan"
    assert [(r.kind, local_name(r.subject)) for r in answer.reasons] == [
        ("cannot-open", "Cupboard1")]
    assert "Hinge3 has no range" in answer.message


def test_unreachable_place_is_named():
    blocker = """  - name: Crate20
    class: KitchenTable
    pose: {x: 1.0, y: 1.9, yaw: 0}
    size: {depth: 0.6, width: 3.8, height: 0.5}
"""
    kb = small_home(extra_furniture=blocker)
    answer = plan_household(kb, "(in Cup10 Cupboard1)")
    assert answer.status == "no-plan"
    assert ("unreachable", "Cupboard1") in {(r.kind, local_name(r.subject))
                                           for r in answer.reasons}
    assert "Cupboard1" in answer.message and "path" in answer.message


# ------------------------------------------------------------------ goals
def test_unknown_object_lists_close_matches(demo):
    with pytest.raises(UnknownTermError) as info:
        parse_goal(demo, "(in Cupp67 Dishwasher30)")
    assert "Cup67" in info.value.suggestions


def test_unknown_predicate_lists_close_matches(demo):
    with pytest.raises(UnknownTermError) as info:
        parse_goal(demo, "(inside-of Cup67 Dishwasher30)")
    assert info.value.suggestions and "in" in info.value.suggestions or "inside" in str(
        info.value)
    with pytest.raises(UnknownTermError) as info:
        parse_goal(demo, "(opn Drawer13)")
    assert "open" in info.value.suggestions or "opened" in info.value.suggestions


def test_wrong_kind_of_argument_is_named(demo):
    with pytest.raises(UnknownTermError) as info:
        build_problem(demo, "(in Cup67 Cup34)")
    assert "container" in str(info.value)


@pytest.mark.parametrize("text, line, column", [
    ("(in Cup67 Dishwasher30", 1, 1),
    ("(and (in Cup67 Dishwasher30)\n  (on Cup81))", 2, 4),
    ("(in Cup67 Dishwasher30))", 1, 24),
])
def test_malformed_goal_names_line_and_column(demo, text, line, column):
    with pytest.raises(InputError) as info:
        parse_goal(demo, text)
    assert (info.value.line, info.value.column) == (line, column)


def test_goal_forms(demo):
    goal = parse_goal(demo, "(and (in Cup67 Dishwasher30) (closed Drawer13) (not (on Cup81 "
                            "CounterTop80)))")
    assert goal.formula == And((Atom("in", (KNOWROB.Cup67, KNOWROB.Dishwasher30)),
                                Not(Atom("opened", (KNOWROB.Drawer13,))),
                                Not(Atom("on", (KNOWROB.Cup81, KNOWROB.CounterTop80)))))
    task = {"object": str(KNOWROB.Cup81), "relation": "on", "target": "KitchenTable100",
            "steps": []}
    assert parse_goal(demo, task).formula == Atom("on", (KNOWROB.Cup81, KNOWROB.KitchenTable100))
    with pytest.raises(InputError):
        parse_goal(demo, "put the cup away")


def test_misplaced_objects_agree_with_verify(demo, demo_verdicts):
    targets, skipped = tidy_targets(demo)
    mine = {t.object for t in targets} | {o for o, _ in skipped}
    theirs = {o for o, v in demo_verdicts.items() if v.verdict == "misplaced"}
    assert mine == theirs


# ------------------------------------------------------------------ the problem
def test_types_come_from_the_ontology(demo):
    hp = build_problem(demo, "(in Cup67 Dishwasher30)")
    cup = hp.objects[KNOWROB.Cup67].type
    plate = hp.objects[KNOWROB.DinnerPlate44].type
    assert cup.name == "Cup" and plate.name == "DinnerPlate"

    def ancestors(t):
        out = []
        while t is not None:
            out.append(t.name)
            t = t.father
        return out

    assert ancestors(cup)[-1] == "item" and ancestors(plate)[-1] == "item"
    assert "FoodVessel" in set(ancestors(cup)) & set(ancestors(plate))
    milk = ancestors(hp.objects[KNOWROB["CowsMilk-Product101"]].type)
    assert "DairyProduct" in milk and "FoodVessel" not in milk
    assert ancestors(hp.objects[KNOWROB.Drawer13].type)[-1] == "furnishing"
    assert "(:types" in hp.writer.get_domain() and "cup" in hp.writer.get_domain()


def test_pddl_names_map_back_to_iris(demo):
    hp = build_problem(demo, "(in Cup67 Dishwasher30)")
    for iri, obj in hp.objects.items():
        assert hp.iri(hp.writer.get_pddl_name(obj)) == iri
    assert hp.iri("n0") is None


def test_initial_state_from_the_kb(demo):
    hp = build_problem(demo, "(in Cup67 Dishwasher30)")
    assert hp.location[KNOWROB.Cup67] == ("in", KNOWROB.Drawer13)
    assert hp.location[KNOWROB.Cup81] == ("on", KNOWROB.CounterTop80)
    assert hp.location[KNOWROB.DinnerFork54] == ("in", KNOWROB.Drawer50)
    assert not hp.is_open[KNOWROB.Drawer13] and KNOWROB.Drawer13 in hp.openable
    assert KNOWROB.Shelf115 not in hp.openable and hp.is_open[KNOWROB.Shelf115]
    assert hp.fit[(KNOWROB.Cup67, KNOWROB.Dishwasher30)].fits
    # base places merge for the three stacked drawers
    base = hp.basemap.base_of
    assert base[KNOWROB.Drawer50] == base[KNOWROB.Drawer57] == base[KNOWROB.Drawer61]


def test_base_places_stand_in_front_and_paths_avoid_furniture(demo):
    hp = build_problem(demo, "(in Cup67 Dishwasher30)")
    basemap = hp.basemap
    box = relations_of(demo).box(KNOWROB.Dishwasher30)
    place = basemap.places[basemap.base_of[KNOWROB.Dishwasher30]]
    normal = (box.rotation @ np.array([-1.0, 0, 0]))[:2]
    expected = box.center[:2] + normal * (box.half[0] + DELTA)
    assert np.allclose([place.x, place.y], expected, atol=1e-6)
    assert abs(np.cos(place.yaw) + normal[0]) < 1e-6  # facing the front
    start = basemap.start
    sofa = basemap.base_of[KNOWROB.Sofa110]
    fridge = basemap.base_of[KNOWROB.Refrigerator20]
    d = basemap.distance(fridge, sofa)
    assert d == pytest.approx(basemap.distance(sofa, fridge))
    straight = np.hypot(basemap.places[fridge].x - basemap.places[sofa].x,
                        basemap.places[fridge].y - basemap.places[sofa].y)
    assert d >= straight - 1e-9
    table = relations_of(demo).box(KNOWROB.KitchenTable100).footprint.buffer(
        ROBOT_RADIUS - 0.02)
    from shapely.geometry import LineString

    for a, b in [(start, fridge), (fridge, sofa), (basemap.base_of[KNOWROB.KitchenTable100],
                                                   fridge)]:
        path = basemap.path(a, b)
        assert len(path) >= 2 and not LineString(path).intersects(table)


def test_fit_facts_agree_with_kb_fit(demo):
    from homekb.planning.problem import _FitCache

    cache = _FitCache(demo)
    hp = build_problem(demo, "(in Cup67 Dishwasher30)")
    for item in hp.items:
        for container in hp.containers:
            assert cache.fits(item, container).fits == fits(demo, item, container).fits


def test_emitted_pddl_solves_again_to_the_same_cost(demo, tmp_path):
    answer = plan_household(demo, "(in CowsMilk-Product101 Refrigerator20)", optimal=True)
    hp = answer.problem
    paths = emit_pddl(hp.problem, tmp_path, answer.result, writer=hp.writer)
    assert set(paths) == {"domain", "problem", "plan"}
    again = read_pddl(paths["domain"], paths["problem"])
    result = solve(again, optimal=True)
    assert result.status == "solved-optimally" and result.cost == answer.cost
    plan_text = paths["plan"].read_text()
    assert f"; cost = {answer.cost:g}" in plan_text
    from unified_planning.io import PDDLReader

    replayed = PDDLReader(environment=again.environment).parse_plan(again, str(paths["plan"]))
    from homekb.planning.solve import validate

    valid, cost, _, _ = validate(again, replayed)
    assert valid and cost == answer.cost


def test_robot_start_options(demo):
    at_fridge = build_problem(demo, "(in Cup67 Dishwasher30)", robot_at="Refrigerator20")
    assert at_fridge.robot_start == at_fridge.basemap.base_of[KNOWROB.Refrigerator20]
    at_point = build_problem(demo, "(in Cup67 Dishwasher30)", robot_at=(4.0, 1.0))
    start = at_point.basemap.places[at_point.robot_start]
    assert (start.x, start.y) == (4.0, 1.0)
    with pytest.raises(InputError):
        build_problem(demo, "(in Cup67 Dishwasher30)", robot_at="Cup81")


def test_nothing_to_do_is_solved_without_planning(demo):
    answer = plan_household(demo, "(in Cup67 Drawer13)")
    assert answer.status == "solved" and answer.steps == [] and answer.cost == 0


def test_a_robot_individual_gives_the_start():
    kb = small_home()
    robot = URIRef(str(KNOWROB) + "PR2_1")
    kb.tell(robot, RDF.type, KNOWROB.Robot)
    pose = np.eye(4)
    pose[:2, 3] = (3.0, 0.5)
    kb.set_pose(robot, pose)
    hp = build_problem(kb, "(in Cup10 Cupboard1)")
    start = hp.basemap.places[hp.robot_start]
    assert (start.x, start.y) == (3.0, 0.5)
