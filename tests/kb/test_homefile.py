"""Tests of home files: the demo home (seed example, plausible geometry), the format, errors."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from rdflib import OWL, RDF, XSD, Literal, URIRef
from shapely.geometry import Polygon

from homekb.kb import geometry, homefile
from homekb.kb.errors import InputError
from homekb.kb.homefile import FLOOR_PANEL, HOMES_DIR, compile_home, load_home
from homekb.kb.knowrob_map import trajectory_points
from homekb.kb.maps import environment_maps, map_child_objects, map_root_objects, open_kb
from homekb.kb.namespaces import HOMEKB, KNOWROB, ONTOLOGY_GRAPH
from homekb.kb.store import KnowledgeBase, time_of

DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data"
DEMO = HOMES_DIR / "demo.yaml"
DEMO_MAP = KNOWROB.SemanticEnvironmentMap_DemoHome
JOINTED = {KNOWROB.PrismaticJoint, KNOWROB.HingedJoint}


@pytest.fixture(scope="module")
def demo() -> KnowledgeBase:
    kb = KnowledgeBase(ontology=False)  # classes are checked in test_demo_classes_...
    load_home(kb, DEMO)
    return kb


def size_of(kb: KnowledgeBase, obj: URIRef) -> tuple[float, float, float]:
    return tuple(float(kb.value(obj, p)) for p in (  # type: ignore[return-value]
        KNOWROB.depthOfObject, KNOWROB.widthOfObject, KNOWROB.heightOfObject))


def kb_with_classes(*names: str, typical: dict[str, tuple[float, float, float]] | None = None
                    ) -> KnowledgeBase:
    """A KB whose ontology declares just ``names`` (prefixed or KnowRob local names)."""
    kb = KnowledgeBase(ontology=False)
    for name in names:
        iri = HOMEKB[name.split(":", 1)[1]] if name.startswith("homekb:") else KNOWROB[name]
        kb.tell(iri, RDF.type, OWL.Class, ONTOLOGY_GRAPH)
        for prop, value in zip((HOMEKB.typicalDepth, HOMEKB.typicalWidth, HOMEKB.typicalHeight),
                               (typical or {}).get(name, ()), strict=False):
            kb.tell(iri, prop, Literal(value, datatype=XSD.double), ONTOLOGY_GRAPH)
    return kb


def footprint(kb: KnowledgeBase, obj: URIRef) -> Polygon:
    corners = geometry.box_corners(kb.pose(obj), size_of(kb, obj))
    return Polygon(corners[[0, 2, 6, 4], :2])


# --------------------------------------------------------------- seed example
def test_drawer13_is_the_seed_example(demo: KnowledgeBase) -> None:
    drawer = KNOWROB.Drawer13
    assert (drawer, RDF.type, KNOWROB.Drawer) in demo.map
    assert size_of(demo, drawer) == (0.572, 0.289, 1.318)
    assert demo.value(drawer, KNOWROB.widthOfObject).datatype == XSD.double
    assert (drawer, KNOWROB.describedInMap, DEMO_MAP) in demo.map
    assert (drawer, KNOWROB.properPhysicalParts, KNOWROB.Door16) in demo.map
    assert (drawer, KNOWROB.prismaticallyConnectedTo, KNOWROB.Door16) in demo.map
    assert (KNOWROB.Door16, RDF.type, KNOWROB.Door) in demo.map
    assert set(map_child_objects(demo, drawer)) == {KNOWROB.Door16, KNOWROB.Slider17,
                                                    KNOWROB.Handle18}
    slider = KNOWROB.Slider17
    assert (slider, RDF.type, KNOWROB.PrismaticJoint) in demo.map
    assert set(demo.map.objects(slider, KNOWROB["connectedTo-Rigidly"])) == {
        drawer, KNOWROB.Door16}
    assert demo.joint_limits(slider) == (0.0, 0.48)
    assert demo.joint_value(slider) == 0.0
    assert (KNOWROB.Door16, KNOWROB.properPhysicalParts, KNOWROB.Handle18) in demo.map
    assert demo.value(drawer, KNOWROB.openingTrajectory) == KNOWROB.ArmTrajectory1


def test_arm_trajectory1_points_are_ordered(demo: KnowledgeBase) -> None:
    trajectory = KNOWROB.ArmTrajectory1
    assert (trajectory, RDF.type, KNOWROB.ArmTrajectory) in demo.map
    points = trajectory_points(demo, trajectory)
    assert points == [KNOWROB[f"ArmTrajectory1_Point{i}"] for i in range(1, 8)]
    assert all((p, RDF.type, KNOWROB.Point3D) in demo.map for p in points)
    # the order is recoverable three ways: index, perception time, insertion order
    assert [int(demo.value(p, HOMEKB.pointIndex)) for p in points] == list(range(7))
    times = [time_of(demo.value(next(demo.map.subjects(KNOWROB.objectActedOn, p)),
                                KNOWROB.startTime)) for p in points]
    assert times == sorted(times) and len(set(times)) == 7
    told = [c.object for c in demo.changes.since(0)
            if c.subject == trajectory and c.predicate == KNOWROB.pointOnTrajectory]
    assert told == points
    # the gripper starts on the handle's outer face and pulls straight out of the front
    handle = demo.pose(KNOWROB.Handle18)
    outward = geometry.front_normal(demo.pose(KNOWROB.Drawer13))
    positions = np.array([demo.pose(p)[:3, 3] for p in points])
    start = handle[:3, 3] + outward * size_of(demo, KNOWROB.Handle18)[0] / 2
    assert positions[0] == pytest.approx(start, abs=1e-6)
    steps = np.diff(positions, axis=0)
    assert np.all(steps @ outward > 0.05)
    assert np.allclose(np.cross(steps, outward), 0.0, atol=1e-9)
    assert (positions[-1] - positions[0]) @ outward <= 0.48 + 1e-9


def test_cup67_stands_inside_drawer13(demo: KnowledgeBase) -> None:
    drawer, cup = KNOWROB.Drawer13, KNOWROB.Cup67
    assert (cup, RDF.type, KNOWROB.Cup) in demo.map
    assert geometry.box_inside(demo.pose(cup), size_of(demo, cup),
                               demo.pose(drawer), size_of(demo, drawer))
    bottom = geometry.box_bottom(demo.pose(cup), size_of(demo, cup))
    assert bottom == pytest.approx(
        geometry.box_bottom(demo.pose(drawer), size_of(demo, drawer)) + FLOOR_PANEL)
    assert demo.value(cup, HOMEKB.inRoom) == KNOWROB.Kitchen1


# ------------------------------------------------------------------ plausibility
def test_demo_compiles_without_warnings() -> None:
    _, report = compile_home(KnowledgeBase(ontology=False), DEMO.read_text(), str(DEMO))
    assert report.warnings == []
    assert report.maps == [DEMO_MAP]


def test_demo_has_the_required_rooms_furniture_and_objects(demo: KnowledgeBase) -> None:
    def of(cls: URIRef) -> set:
        return set(demo.map.subjects(RDF.type, cls))

    assert of(KNOWROB.Kitchen) == {KNOWROB.Kitchen1}
    assert of(HOMEKB.LivingRoom) == {KNOWROB.LivingRoom1}
    for cls in (KNOWROB.Cupboard, KNOWROB.Drawer, KNOWROB.Refrigerator, KNOWROB.Dishwasher,
                KNOWROB.CounterTop, KNOWROB.KitchenTable, KNOWROB["Sofa-PieceOfFurniture"]):
        assert of(cls), cls
    assert len(of(KNOWROB.Drawer)) >= 4
    # refrigerator and dishwasher have hinged doors with handles
    for appliance, door in ((KNOWROB.Refrigerator20, KNOWROB.Door21),
                            (KNOWROB.Dishwasher30, KNOWROB.Door31)):
        assert (appliance, KNOWROB.hingedTo, door) in demo.map
        hinges = [j for j in map_child_objects(demo, appliance)
                  if (j, RDF.type, KNOWROB.HingedJoint) in demo.map]
        assert len(hinges) == 1
        assert any((h, RDF.type, KNOWROB.Handle) in demo.map
                   for h in demo.map.objects(door, KNOWROB.properPhysicalParts))
    roots = map_root_objects(demo, DEMO_MAP)
    assert KNOWROB.Drawer13 in roots and KNOWROB.Door16 not in roots
    assert len(roots) == 37


def test_things_rest_on_what_they_stand_on(demo: KnowledgeBase) -> None:
    for thing, support in ((KNOWROB.Cup81, KNOWROB.CounterTop80),
                           (KNOWROB.DinnerFork83, KNOWROB.CounterTop80),
                           (KNOWROB["CowsMilk-Product101"], KNOWROB.KitchenTable100),
                           (KNOWROB.Book111, KNOWROB.Sofa110),
                           (KNOWROB.Cup114, KNOWROB.CoffeeTable112)):
        bottom = geometry.box_bottom(demo.pose(thing), size_of(demo, thing))
        top = geometry.box_top(demo.pose(support), size_of(demo, support))
        assert bottom == pytest.approx(top, abs=1e-9), thing
        assert footprint(demo, support).contains(footprint(demo, thing).centroid)
    # base units stand on the floor, the counter top on the base units
    for unit in (KNOWROB.Dishwasher30, KNOWROB.Cupboard40, KNOWROB.Drawer61, KNOWROB.Oven70,
                 KNOWROB.Refrigerator20, KNOWROB.Drawer13, KNOWROB.Sofa110):
        assert geometry.box_bottom(demo.pose(unit), size_of(demo, unit)) == pytest.approx(0.0)
    assert geometry.box_bottom(demo.pose(KNOWROB.CounterTop80),
                               size_of(demo, KNOWROB.CounterTop80)) == pytest.approx(
        geometry.box_top(demo.pose(KNOWROB.Drawer50), size_of(demo, KNOWROB.Drawer50)))


def boxes(kb: KnowledgeBase) -> list[URIRef]:
    return [s for s in set(kb.map.subjects(KNOWROB.depthOfObject, None))
            if kb.pose(s) is not None and not set(kb.map.objects(s, RDF.type)) & {
                KNOWROB.Kitchen, HOMEKB.LivingRoom}]


def test_nothing_interpenetrates(demo: KnowledgeBase) -> None:
    things = boxes(demo)
    assert len(things) > 50
    for i, a in enumerate(things):
        for b in things[i + 1:]:
            pa, sa, pb, sb = demo.pose(a), size_of(demo, a), demo.pose(b), size_of(demo, b)
            if not geometry.boxes_overlap(pa, sa, pb, sb, tolerance=1e-6):
                continue
            inside = (geometry.box_inside(pa, sa, pb, sb, 1e-9)
                      or geometry.box_inside(pb, sb, pa, sa, 1e-9))
            assert inside, f"{a} and {b} interpenetrate"
            container = b if geometry.box_inside(pa, sa, pb, sb, 1e-9) else a
            assert container in map_root_objects(demo, DEMO_MAP)


def fronts(kb: KnowledgeBase) -> list[tuple[URIRef, URIRef, URIRef]]:
    """(carcass, front, joint) for every jointed front in the map."""
    result = []
    for joint in set(kb.map.subjects(RDF.type, None)):
        if not set(kb.map.objects(joint, RDF.type)) & JOINTED:
            continue
        linked = set(kb.map.objects(joint, KNOWROB["connectedTo-Rigidly"]))
        carcass = next(c for c in linked if (c, KNOWROB.properPhysicalParts, joint) in kb.map)
        (front,) = linked - {carcass}
        result.append((carcass, front, joint))
    return result


def test_fronts_sit_on_the_front_face_and_joints_open_outwards(demo: KnowledgeBase) -> None:
    found = fronts(demo)
    assert len(found) == 9
    for carcass, front, joint in found:
        pose, size = demo.pose(carcass), size_of(demo, carcass)
        outward = geometry.front_normal(pose)
        front_face = pose[:3, 3] + outward * size[0] / 2
        front_back = demo.pose(front)[:3, 3] - outward * size_of(demo, front)[0] / 2
        assert (front_back - front_face) @ outward == pytest.approx(0.0, abs=1e-9), front
        vector = demo.value(joint, KNOWROB.direction)
        axis = np.array([float(demo.value(vector, p))
                         for p in (KNOWROB.vectorX, KNOWROB.vectorY, KNOWROB.vectorZ)])
        if (joint, RDF.type, KNOWROB.PrismaticJoint) in demo.map:
            assert axis @ outward == pytest.approx(1.0)
        else:  # a small positive rotation about the hinge swings the front's centre outwards
            hinge = demo.pose(joint)[:3, 3]
            centre = demo.pose(front)[:3, 3]
            moved = geometry.rotation_about(axis, 0.2) @ (centre - hinge) + hinge
            assert (moved - centre) @ outward > 0.01, joint


def test_clear_floor_in_front_of_every_front(demo: KnowledgeBase) -> None:
    obstacles = {o: footprint(demo, o) for o in map_root_objects(demo, DEMO_MAP)
                 if demo.value(o, KNOWROB.depthOfObject) is not None
                 and (o, RDF.type, KNOWROB.Kitchen) not in demo.map
                 and (o, RDF.type, HOMEKB.LivingRoom) not in demo.map
                 and geometry.box_bottom(demo.pose(o), size_of(demo, o)) < 0.5}
    carcasses = {c for c, _, _ in fronts(demo)} | {KNOWROB.Sofa110, KNOWROB.Shelf115}
    for carcass in carcasses:
        pose, (depth, width, _) = demo.pose(carcass), size_of(demo, carcass)
        if geometry.box_bottom(pose, size_of(demo, carcass)) > 0.5:
            continue  # a wall cupboard: the floor below it is free anyway
        outward = geometry.front_normal(pose)
        side = pose[:3, :3] @ np.array([0.0, 1.0, 0.0])
        face = pose[:3, 3] + outward * depth / 2
        corners = [face + outward * d + side * s for d, s in
                   ((0.1, -width / 2), (0.8, -width / 2), (0.8, width / 2), (0.1, width / 2))]
        area = Polygon([c[:2] for c in corners])
        for other, shape in obstacles.items():
            if other != carcass:
                assert not area.intersects(shape), f"{other} blocks the floor before {carcass}"


def test_objects_in_and_out_of_their_storage_places(demo: KnowledgeBase) -> None:
    def inside(thing: URIRef, container: URIRef) -> bool:
        return geometry.box_inside(demo.pose(thing), size_of(demo, thing),
                                   demo.pose(container), size_of(demo, container))

    fridge = KNOWROB.Refrigerator20
    for food in (KNOWROB.Cheese25, KNOWROB.Butter26, KNOWROB.Yogurt27):
        assert inside(food, fridge)
    milk = KNOWROB["CowsMilk-Product101"]
    assert (milk, RDF.type, KNOWROB["CowsMilk-Product"]) in demo.map
    assert not inside(milk, fridge)
    assert inside(KNOWROB.DinnerFork54, KNOWROB.Drawer50)
    assert inside(KNOWROB.Cup34, KNOWROB.Dishwasher30)
    assert inside(KNOWROB.Cup94, KNOWROB.Cupboard90)
    assert (KNOWROB.Book111, RDF.type, KNOWROB.BookCopy) in demo.map
    assert demo.value(KNOWROB.Book111, HOMEKB.inRoom) == KNOWROB.LivingRoom1
    assert demo.value(milk, HOMEKB.inRoom) == KNOWROB.Kitchen1
    assert str(demo.value(KNOWROB.Kitchen1, HOMEKB.floorPolygon)) == \
        "POLYGON ((0 0, 5 0, 5 4, 0 4, 0 0))"


def test_demo_classes_exist_in_the_ontology() -> None:
    kb = KnowledgeBase()
    classes = {s for s in kb.ontology.subjects(RDF.type, OWL.Class)}
    if len(classes) < 50:
        pytest.skip(f"homekb's ontology is still a placeholder ({len(classes)} classes)")
    report = load_home(kb, DEMO)  # raises on an unknown class
    assert report.added > 2000 and report.warnings == []


def test_small_home_loads_beside_the_demo() -> None:
    kb = open_kb(["demo", "small"], ontology=False)
    small = URIRef("http://homekb.org/homes/small#SmallHomeMap")
    assert environment_maps(kb) == sorted([DEMO_MAP, small], key=str)
    assert len(map_root_objects(kb, small)) == 10
    milk = URIRef("http://homekb.org/homes/small#Milk3")
    fridge = URIRef("http://homekb.org/homes/small#Fridge1")
    assert geometry.box_inside(kb.pose(milk), size_of(kb, milk), kb.pose(fridge),
                               size_of(kb, fridge))
    assert kb.warnings == []


def test_docstring_example_is_a_valid_home() -> None:
    block = homefile.__doc__.split(".. code-block:: yaml", 1)[1].split("\nRules", 1)[0]
    text = "\n".join(line[4:] for line in block.splitlines())
    kb = kb_with_classes("Kitchen", "Cupboard", "Door", "Handle", "CounterTop", "Cup",
                         "Cheese", typical={"Cheese": (0.1, 0.1, 0.05)})
    triples, report = compile_home(kb, text, "example.yaml")
    assert report.warnings == []
    kb.add_triples(triples)
    flat = URIRef("http://knowrob.org/kb/knowrob.owl#SemanticEnvironmentMap_Flat")
    assert environment_maps(kb) == [flat]
    assert size_of(kb, KNOWROB.Cheese9) == (0.1, 0.1, 0.05)
    assert geometry.box_inside(kb.pose(KNOWROB.Cup8), size_of(kb, KNOWROB.Cup8),
                               kb.pose(KNOWROB.Cupboard1), size_of(kb, KNOWROB.Cupboard1))
    assert len(trajectory_points(kb, KNOWROB.ArmTrajectory5)) == 3
    assert kb.value(KNOWROB.Cup7, HOMEKB.inRoom) == KNOWROB.Kitchen1
    assert str(kb.value(KNOWROB.Cup7, KNOWROB.mainColorOfObject)) == "1 0 0 1"


# ------------------------------------------------------------------ the format
MINI = """\
map: MiniMap
furniture:
  - name: Chest1
    class: Cupboard
    pose: {x: 1.0, y: 1.0, yaw: 0}
    size: [0.5, 0.6, 0.8]
    parts:
      - name: Front1
        joint: {type: prismatic, max: 0.4, value: VALUE}
        parts:
          - {name: Knob1, class: Handle, size: [0.03, 0.1, 0.02]}
      - name: Lid1
        class: Door
        size: [0.02, 0.6, 0.5]
        at: {x: 0.0, y: 0.0, z: 0.65}
objects:
  - {name: Cup9, class: Cup, in: Chest1, size: [0.08, 0.08, 0.1]}
"""


def mini(value: str = "0.0") -> str:
    return MINI.replace("VALUE", value)


def test_an_open_drawer_front_is_posed_at_its_joint_value() -> None:
    closed, opened = KnowledgeBase(ontology=False), KnowledgeBase(ontology=False)
    closed.add_triples(compile_home(closed, mini("0.0"))[0])
    opened.add_triples(compile_home(opened, mini("0.3"))[0])
    outward = geometry.front_normal(closed.pose(KNOWROB.Chest1))
    assert outward == pytest.approx([-1.0, 0.0, 0.0])
    for part in (KNOWROB.Front1, KNOWROB.Knob1):
        shift = opened.pose(part)[:3, 3] - closed.pose(part)[:3, 3]
        assert shift == pytest.approx(0.3 * outward)
    joint = KNOWROB.Front1_Joint
    assert opened.joint_value(joint) == 0.3
    assert opened.pose(joint) == pytest.approx(closed.pose(joint))
    assert closed.pose(KNOWROB.Front1)[:3, 3] == pytest.approx([1.0 - 0.25 - 0.01, 1.0, 0.4])


def test_an_open_hinged_door_swings_about_its_hinge() -> None:
    text = MINI.replace("{type: prismatic, max: 0.4, value: VALUE}",
                        "{type: hinged, side: left, max: 1.6, value: 1.5707963267948966}")
    kb = KnowledgeBase(ontology=False)
    kb.add_triples(compile_home(kb, text)[0])
    door = kb.pose(KNOWROB.Front1)
    # hinged on the left (+y, seen from the front at -x), on the back edge of the door
    # (x 0.75, y 1.298); opened 90 degrees the door sticks straight out of the front
    assert door[:3, 3] == pytest.approx([1.0 - 0.25 - 0.298, 1.0 + 0.298 + 0.01, 0.4], abs=1e-6)
    assert geometry.yaw_degrees(door) == pytest.approx(-90.0)


def test_pose_forms_agree() -> None:
    base = "furniture:\n  - {name: Box1, class: Cupboard, size: [0.5, 0.5, 0.8], pose: POSE}\n"
    poses = {}
    for form in ("{x: 1, y: 2, yaw: 90}", "{x: 1, y: 2, z: 0.4, facing: -90}",
                 "{matrix: [[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 0.4], [0, 0, 0, 1]]}"):
        kb = KnowledgeBase(ontology=False)
        kb.add_triples(compile_home(kb, base.replace("POSE", form))[0])
        poses[form] = kb.pose(KNOWROB.Box1)
    first, *others = poses.values()
    for other in others:
        assert other == pytest.approx(first, abs=1e-12)
    assert geometry.front_normal(first) == pytest.approx([0.0, -1.0, 0.0])


def test_typical_size_comes_from_the_ontology() -> None:
    kb = kb_with_classes("Cupboard", "Door", "Handle", "Cup", typical={"Cup": (0.09, 0.09, 0.11)})
    report = load_home_text(kb, mini().replace(", size: [0.08, 0.08, 0.1]", ""))
    assert report.added > 0
    assert size_of(kb, KNOWROB.Cup9) == (0.09, 0.09, 0.11)


def load_home_text(kb: KnowledgeBase, text: str, name: str = "home.yaml") -> homefile.LoadReport:
    triples, report = compile_home(kb, text, name)
    report.added = kb.add_triples(triples)
    return report


def test_objects_can_be_put_into_a_loaded_real_map() -> None:
    owl = DATA / "knowrob" / "ccrl2_semantic_map.owl"
    if not owl.is_file():
        pytest.skip(f"reference data not found at {DATA}")
    kb = open_kb([owl], ontology=False)
    text = ("map: http://knowrob.org/kb/ias_semantic_map.owl#SemanticEnvironmentMap0\n"
            "objects:\n  - {name: Milk99, class: CowsMilk-Product, in: Refrigerator67,"
            " size: [0.07, 0.07, 0.2]}\n")
    load_home_text(kb, text)
    fridge = KNOWROB.Refrigerator67
    assert geometry.box_inside(kb.pose(KNOWROB.Milk99), (0.07, 0.07, 0.2), kb.pose(fridge),
                               size_of(kb, fridge))
    map0 = URIRef("http://knowrob.org/kb/ias_semantic_map.owl#SemanticEnvironmentMap0")
    assert KNOWROB.Milk99 in map_root_objects(kb, map0)


# ------------------------------------------------------------------ bad input
def write(tmp_path: Path, text: str, name: str = "home.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def line_of(text: str, fragment: str) -> int:
    return next(i for i, line in enumerate(text.splitlines(), 1) if fragment in line)


def assert_rejected(kb: KnowledgeBase, path: Path, line: int, *terms: str) -> InputError:
    before = (len(kb), set(kb.dataset.quads()), list(kb.sources), list(kb.warnings))
    with pytest.raises(InputError) as caught:
        load_home(kb, path)
    error = caught.value
    assert (error.source, error.line) == (str(path), line), str(error)
    assert str(error).startswith(f"{path}:{line}")
    for term in terms:
        assert term in str(error)
    assert (len(kb), set(kb.dataset.quads()), kb.sources, kb.warnings) == before
    return error


@pytest.fixture
def loaded() -> KnowledgeBase:
    kb = kb_with_classes("Cupboard", "Door", "Handle", "Cup", "Drawer")
    load_home_text(kb, mini())
    return kb


def test_missing_size_names_file_line_and_object(tmp_path: Path, loaded: KnowledgeBase) -> None:
    text = "objects:\n  - name: Cup10\n    class: Cup\n    pose: {x: 1, y: 1}\n"
    assert_rejected(loaded, write(tmp_path, text), 2, "Cup10", "no size", "knowrob:Cup")


def test_unknown_class_offers_close_matches(tmp_path: Path, loaded: KnowledgeBase) -> None:
    text = ("objects:\n  - name: Cup10\n    class: Cupp\n"
            "    pose: {x: 1, y: 1}\n    size: [0.1, 0.1, 0.1]\n")
    error = assert_rejected(loaded, write(tmp_path, text), 3, "unknown class 'knowrob:Cupp'",
                            "Cup10")
    assert "did you mean: knowrob:Cup" in str(error)


def test_yaml_syntax_error_names_the_line(tmp_path: Path, loaded: KnowledgeBase) -> None:
    text = "objects:\n  - name: Cup10\n    class: [Cup\n    pose: {x: 1, y: 1}\n"
    assert_rejected(loaded, write(tmp_path, text), 4, "YAML syntax error")


def test_bad_number_names_the_line_and_term(tmp_path: Path, loaded: KnowledgeBase) -> None:
    text = ("objects:\n  - name: Cup10\n    class: Cup\n    pose: {x: 1, y: 1}\n"
            "    size:\n      depth: 0.1\n      width: 0.1m\n      height: 0.1\n")
    assert_rejected(loaded, write(tmp_path, text), 7, "bad number '0.1m'", "width of Cup10")


@pytest.mark.parametrize(("text", "fragment", "terms"), [
    ("objects:\n  - {name: Cup9, class: Cup, pose: {x: 1, y: 1}, size: [0.1, 0.1, 0.1]}\n",
     "Cup9", ("Cup9", "already in the KB")),
    ("objects:\n  - {name: A1, class: Cup, pose: {x: 1, y: 1}, size: [0.1, 0.1, 0.1]}\n"
     "  - {name: A1, class: Cup, pose: {x: 2, y: 1}, size: [0.1, 0.1, 0.1]}\n",
     "x: 2", ("'A1'", "used twice")),
    ("objects:\n  - {name: A1, class: Cup, in: Chest2, size: [0.1, 0.1, 0.1]}\n",
     "A1", ("Chest2", "did you mean: Chest1")),
    ("objects:\n  - {name: A1, class: Cup, in: Chest1, size: [0.1, 0.1, 0.9]}\n",
     "A1", ("A1 does not fit in Chest1",)),
    ("objects:\n  - {name: A1, class: Cup, pose: {x: 1, y: 1}, sise: [0.1, 0.1, 0.1]}\n",
     "A1", ("unknown key 'sise'", "did you mean: size")),
    ("objects:\n  - {name: A1, class: Cup, pose: {x: 1, y: 1}, size: [0.1, 0, 0.1]}\n",
     "A1", ("width of A1 must be positive",)),
    ("furniture:\n  - name: Box2\n    class: Drawer\n    pose: {x: 3, y: 3}\n"
     "    size: [0.5, 0.5, 0.5]\n    parts:\n      - name: Front2\n"
     "        joint: {type: prismatic, max: 0.4, value: 0.5}\n",
     "value: 0.5", ("Front2_Joint", "outside [0, 0.4]")),
    ("furniture:\n  - name: Box2\n    class: Drawer\n    pose: {x: 3, y: 3}\n"
     "    size: [0.5, 0.5, 0.5]\n    parts:\n      - name: Front2\n"
     "        joint: {type: hinged, max: 1.5}\n",
     "joint:", ("hinged joint of Front2 needs side",)),
    ("furniture:\n  - name: Box2\n    class: Drawer\n    size: [0.5, 0.5, 0.5]\n"
     "    pose: {matrix: [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}\n",
     "matrix", ("matrix of Box2 is not a rigid transform",)),
    ("objects:\n  - {name: 'My Cup', class: Cup, pose: {x: 1, y: 1}, size: [0.1, 0.1, 0.1]}\n",
     "My Cup", ("'My Cup'", "letters, digits")),
    ("objects:\n  - {name: A1, class: nope:Cup, pose: {x: 1, y: 1}, size: [0.1, 0.1, 0.1]}\n",
     "A1", ("unknown prefix 'nope'",)),
    ("objects:\n  - name: A1\n    class: Cup\n    colour: rde\n    pose: {x: 1, y: 1}\n"
     "    size: [0.1, 0.1, 0.1]\n", "rde", ("unknown colour 'rde'", "did you mean: red")),
    ("objects:\n  - {name: A1, class: Cup, colour: [1, 0.5, 2], pose: {x: 1, y: 1},\n"
     "     size: [0.1, 0.1, 0.1]}\n", "A1", ("from 0 to 1",)),
])
def test_semantic_errors_name_file_line_and_term(tmp_path: Path, loaded: KnowledgeBase,
                                                 text: str, fragment: str,
                                                 terms: tuple[str, ...]) -> None:
    assert_rejected(loaded, write(tmp_path, text), line_of(text, fragment), *terms)


def test_missing_and_empty_files(tmp_path: Path) -> None:
    kb = KnowledgeBase(ontology=False)
    with pytest.raises(InputError, match="no such file"):
        load_home(kb, tmp_path / "absent.yaml")
    with pytest.raises(InputError, match="empty home file"):
        load_home(kb, write(tmp_path, "# nothing\n"))
    with pytest.raises(InputError, match=re.escape("home.yaml:1")):
        load_home(kb, write(tmp_path, "- just\n- a list\n"))
    assert len(kb) == 0


def test_interpenetrating_boxes_are_warned_about() -> None:
    text = ("furniture:\n"
            "  - {name: A1, class: Cupboard, pose: {x: 1, y: 1}, size: [1, 1, 1]}\n"
            "  - {name: B1, class: Cupboard, pose: {x: 1.5, y: 1}, size: [1, 1, 1]}\n")
    triples, report = compile_home(KnowledgeBase(ontology=False), text, "clash.yaml")
    assert triples
    assert report.warnings == ["clash.yaml:2: A1 and B1 interpenetrate"]


def test_a_room_without_outline_and_room_inference() -> None:
    text = ("rooms:\n  - {name: Hall1, class: Kitchen}\n"
            "  - {name: Den1, class: Kitchen, floor: [[0, 0], [2, 0], [2, 2]]}\n"
            "furniture:\n"
            "  - {name: Box1, class: Cupboard, pose: {x: 1.5, y: 0.4}, size: [0.4, 0.4, 0.4]}\n"
            "  - {name: Box2, class: Cupboard, pose: {x: 0.5, y: 1.5}, size: [0.4, 0.4, 0.4]}\n"
            "  - {name: Box3, class: Cupboard, room: Hall1, pose: {x: 9, y: 9},"
            " size: [0.4, 0.4, 0.4]}\n"
            "objects:\n  - {name: Cup1, class: Cup, on: Box1, size: [0.1, 0.1, 0.1]}\n")
    kb = KnowledgeBase(ontology=False)
    load_home_text(kb, text)
    assert kb.pose(KNOWROB.Hall1) is None and kb.value(KNOWROB.Hall1, KNOWROB.depthOfObject) is None
    assert (KNOWROB.Hall1, RDF.type, KNOWROB.Kitchen) in kb.map
    assert str(kb.value(KNOWROB.Den1, HOMEKB.floorPolygon)) == "POLYGON ((0 0, 2 0, 2 2, 0 0))"
    assert size_of(kb, KNOWROB.Den1) == (2.0, 2.0, 2.5)
    assert kb.value(KNOWROB.Box1, HOMEKB.inRoom) == KNOWROB.Den1  # inside the triangle
    assert kb.value(KNOWROB.Box2, HOMEKB.inRoom) is None  # outside it
    assert kb.value(KNOWROB.Box3, HOMEKB.inRoom) == KNOWROB.Hall1
    assert kb.value(KNOWROB.Cup1, HOMEKB.inRoom) == KNOWROB.Den1  # its support's room
