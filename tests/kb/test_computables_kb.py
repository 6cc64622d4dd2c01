"""Computed relations through the KB, in Prolog and SPARQL: KnowRob's fixture, rotated
scenes, articulated drawers, and the real CCRL2 kitchen."""

from pathlib import Path

import numpy as np
import pytest
from rdflib import RDF, XSD, Literal, Namespace

from homekb.kb import sparql
from homekb.kb.articulation import openings, set_joint
from homekb.kb.computables import IN, ON
from homekb.kb.directional import pairs
from homekb.kb.namespaces import KNOWROB
from homekb.kb.prolog import prolog_query
from homekb.kb.spatial import rotation_z, translation
from homekb.kb.store import KnowledgeBase

DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data" / "knowrob"
TEST = Namespace("http://knowrob.org/kb/test_comp_spatial.owl#")

# KnowRob's expected answers for test_comp_spatial.owl (shared/data/README.md)
EXPECTED = [("inCenterOf", "cup3", "cupboard1"), ("in-ContGeneric", "cup3", "cupboard1"),
            ("inFrontOf-Generally", "cup1", "cup2"), ("on-Physical", "cup1", "cupboard1"),
            ("aboveOf", "cup1", "cupboard1"), ("belowOf", "cupboard1", "cup1"),
            ("toTheLeftOf", "cup2", "cup1"), ("toTheRightOf", "cup1", "cup2"),
            ("toTheSideOf", "cup1", "cup2")]


def holds_in_prolog(kb, prop, a, b, ns):
    answers = prolog_query(kb, "rdf_triple(P, A, B)",
                           bindings={"P": KNOWROB[prop], "A": ns[a], "B": ns[b]})
    return len(answers) >= 1


def holds_in_sparql(kb, prop, a, b, ns):
    rows = sparql.select(kb, "ASK { ?a ?p ?b }", {"a": ns[a], "p": KNOWROB[prop], "b": ns[b]})
    return bool(rows[0]) if rows else False


@pytest.fixture(scope="module")
def fixture_kb():
    path = DATA / "test_comp_spatial.owl"
    if not path.exists():
        pytest.skip(f"shared data not found at {path}")
    from homekb.kb.maps import open_kb

    return open_kb([str(path)])


@pytest.mark.parametrize("relation", EXPECTED, ids=lambda r: r[0])
def test_knowrob_spatial_fixture_in_prolog_and_sparql(fixture_kb, relation):
    prop, a, b = relation
    assert holds_in_prolog(fixture_kb, prop, a, b, TEST)
    assert holds_in_sparql(fixture_kb, prop, a, b, TEST)


def test_fixture_negatives(fixture_kb):
    for prop, a, b in [("in-ContGeneric", "cup1", "cupboard1"),
                       ("on-Physical", "cup3", "cupboard1"),
                       ("inFrontOf-Generally", "cup2", "cup1"), ("toTheLeftOf", "cup1", "cup2")]:
        assert not holds_in_prolog(fixture_kb, prop, a, b, TEST)
        assert not holds_in_sparql(fixture_kb, prop, a, b, TEST)


def test_seed_walk_from_spatially_related_finds_the_fixture_relations(fixture_kb):
    found = prolog_query(fixture_kb, "rdfs_subproperty_of(P, knowrob:spatiallyRelated), "
                                     "rdf_triple(P, A, B)", bindings={"A": TEST.cup3})
    props = {s["P"].split("#")[1] for s in found if s["B"] == str(TEST.cupboard1)}
    assert {"in-ContGeneric", "inCenterOf", "topologicalRelations", "spatiallyRelated"} <= props


def rotated_fixture(angle_deg: float) -> KnowledgeBase:
    """KnowRob's spatial fixture built through the write API, turned about z."""
    kb = KnowledgeBase()
    turn = rotation_z(np.radians(angle_deg))
    things = {"cupboard1": (KNOWROB.Cupboard, (1, 1, 0.5), (1, 1, 1)),
              "cup1": (KNOWROB.Cup, (1.25, 0.75, 1.05), (0.1, 0.1, 0.1)),
              "cup2": (KNOWROB.Cup, (1, 1, 1.05), (0.1, 0.1, 0.1)),
              "cup3": (KNOWROB.Cup, (1, 1, 0.5), (0.1, 0.1, 0.1))}
    for name, (cls, position, size) in things.items():
        obj = TEST[name]
        kb.tell(obj, RDF.type, cls)
        for prop, value in zip((KNOWROB.depthOfObject, KNOWROB.widthOfObject,
                                KNOWROB.heightOfObject), size, strict=True):
            kb.tell(obj, prop, Literal(float(value), datatype=XSD.double))
        kb.set_pose(obj, turn @ translation(*position))
    return kb


@pytest.mark.parametrize("angle", [30, 45])
def test_rotated_scene_keeps_topology_and_view_relative_directions(angle):
    kb = rotated_fixture(angle)
    for prop, a, b in EXPECTED[:2] + [EXPECTED[3]]:
        assert holds_in_prolog(kb, prop, a, b, TEST), (prop, a, b)
        assert holds_in_sparql(kb, prop, a, b, TEST), (prop, a, b)
    view = rotation_z(np.radians(angle))
    for prop, a, b in EXPECTED[2:]:
        if prop in ("in-ContGeneric", "on-Physical", "inCenterOf"):
            continue
        assert (TEST[a], TEST[b]) in pairs(kb, KNOWROB[prop], TEST[a], TEST[b], view), prop
    # turned half round, front and back swap in the map frame but not for the turned view
    half = rotated_fixture(180)
    assert not pairs(half, KNOWROB["inFrontOf-Generally"], TEST.cup1, TEST.cup2)
    assert pairs(half, KNOWROB["inFrontOf-Generally"], TEST.cup1, TEST.cup2, rotation_z(np.pi))


@pytest.fixture
def demo():
    from homekb.kb.maps import open_kb

    return open_kb(["demo"])


def test_opening_a_drawer_carries_its_contents_and_keeps_them_in_it(demo):
    kb = demo
    kb.refresh()
    assert (KNOWROB.Cup67, IN, KNOWROB.Drawer13) in kb.derived
    opening = openings(kb, KNOWROB.Drawer13)[0]
    before = kb.pose(KNOWROB.Cup67)[:3, 3].copy()
    front_before = kb.pose(opening.front)[:3, 3].copy()
    set_joint(kb, opening.joint, 0.4)
    after = kb.pose(KNOWROB.Cup67)[:3, 3]
    assert np.linalg.norm(after - before) == pytest.approx(0.4, abs=1e-6)
    assert np.linalg.norm(kb.pose(opening.front)[:3, 3] - front_before) == pytest.approx(0.4)
    assert prolog_query(kb, "rdf_triple(knowrob:'in-ContGeneric', knowrob:'Cup67', B)") == [
        {"B": str(KNOWROB.Drawer13)}]
    set_joint(kb, opening.joint, 0.0)
    assert np.allclose(kb.pose(KNOWROB.Cup67)[:3, 3], before)
    kb.set_pose(KNOWROB.Cup67, translation(3.0, 2.0, 0.05))  # taken out, put on the floor
    assert prolog_query(kb, "rdf_triple(knowrob:'in-ContGeneric', knowrob:'Cup67', B)") == []


def test_mission_seed_queries_on_the_demo_home(demo):
    walk = prolog_query(demo, "rdfs_subproperty_of(Prop, knowrob:spatiallyRelated), "
                              "rdf_triple(Prop, knowrob:'Cup67', Loc)")
    assert {"Prop": str(KNOWROB["in-ContGeneric"]), "Loc": str(KNOWROB.Drawer13)} in walk
    storage = prolog_query(demo, "rdf_triple(knowrob:'in-ContGeneric', knowrob:'Cup67', Loc), "
                                 "storagePlaceFor(Loc, knowrob:'Cup67')")
    assert storage == [{"Loc": str(KNOWROB.Drawer13)}]
    trajectory = prolog_query(
        demo, "rdf_triple(knowrob:'in-ContGeneric', knowrob:'Cup67', B), "
              "rdf_has(B, knowrob:openingTrajectory, Traj), "
              "findall(P, rdf_has(Traj, knowrob:pointOnTrajectory, P), Points)")
    assert trajectory[0]["Traj"] == str(KNOWROB.ArmTrajectory1)
    points = trajectory[0]["Points"]
    assert len(points) >= 5
    assert points == sorted(points, key=lambda p: int(p.rsplit("Point", 1)[1]))
    because = prolog_query(demo, "storagePlaceForBecause(knowrob:'Dishwasher30', "
                                 "knowrob:'Cup67', R)")
    assert because == [{"R": str(KNOWROB.FoodVessel)}]
    assert prolog_query(demo, "storagePlaceFor(knowrob:'Refrigerator20', knowrob:'Cup67')") == []


def test_relations_are_in_the_derived_graph_not_asserted(demo):
    assert prolog_query(demo, "rdf_has(knowrob:'Cup67', knowrob:'in-ContGeneric', B)") == []
    rows = sparql.select(demo, "SELECT ?b WHERE { GRAPH <http://homekb.org/graph/derived> "
                               "{ knowrob:Cup67 knowrob:in-ContGeneric ?b } }")
    assert [str(r.b) for r in rows] == [str(KNOWROB.Drawer13)]
    assert (KNOWROB.Cup81, ON, KNOWROB.CounterTop80) in demo.derived
