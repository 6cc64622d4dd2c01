"""The Prolog mirror and KnowRob-compatible predicates (homekb.kb.prolog, kb/*.pl).

Most tests build their KB with ``kb.tell`` (a small KnowRob-style ontology and the
MISSION.md seed map), so they depend on nothing but the store. Tests on the
built-in demo home and on the real CCRL2 kitchen skip with a reason when the map
modules or ../shared/data are not there.
"""

from __future__ import annotations

import random
import subprocess
import sys
from pathlib import Path

import pytest
from rdflib import OWL, RDF, RDFS, XSD, BNode, Graph, Literal, URIRef

from homekb.kb.errors import HomekbError, QueryError
from homekb.kb.namespaces import DERIVED_GRAPH, HOMEKB, KNOWROB, MAP_GRAPH, ONTOLOGY_GRAPH
from homekb.kb.prolog import PrologMirror, nquads_term, prolog_query, to_value
from homekb.kb.store import KnowledgeBase

K = str(KNOWROB)
DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data"
CCRL2 = DATA / "knowrob" / "ccrl2_semantic_map.owl"
CCRL2_ADDONS = DATA / "knowrob" / "ccrl2_semantic_map_addons.owl"
MAP0 = "http://knowrob.org/kb/ias_semantic_map.owl#SemanticEnvironmentMap0"
POINT_NAMES = ["Point3D522", "Point3D9", "Point3D525", "Point3D100", "Point3D1"]


def seed_kb() -> KnowledgeBase:
    """A KB told by hand: a slice of KnowRob's TBox and MISSION.md's seed map."""
    kb = KnowledgeBase(ontology=False, computables=False)  # derived facts told by hand
    onto = ONTOLOGY_GRAPH
    sub_property = [("spatiallyRelated", None), ("topologicalRelations", "spatiallyRelated"),
                    ("in-ContGeneric", "topologicalRelations"),
                    ("on-Physical", "topologicalRelations"),
                    ("directionalRelations", "spatiallyRelated"),
                    ("toTheSideOf", "directionalRelations"), ("toTheLeftOf", "toTheSideOf")]
    for prop, parent in sub_property:
        kb.tell(KNOWROB[prop], RDF.type, OWL.ObjectProperty, onto)
        if parent:
            kb.tell(KNOWROB[prop], RDFS.subPropertyOf, KNOWROB[parent], onto)
    for cls, parent in [("Cup", "DrinkingVessel"), ("DrinkingVessel", "FoodVessel"),
                        ("FoodVessel", "Container"), ("Drawer", "StorageConstruct"),
                        ("Water", "Liquid")]:
        kb.tell(KNOWROB[cls], RDFS.subClassOf, KNOWROB[parent], onto)
    # homekb:FilledContainer == (contains some Liquid); homekb:Blue == (colour value blue)
    filled = BNode()
    kb.tell(filled, RDF.type, OWL.Restriction, onto)
    kb.tell(filled, OWL.onProperty, HOMEKB.contains, onto)
    kb.tell(filled, OWL.someValuesFrom, KNOWROB.Liquid, onto)
    kb.tell(HOMEKB.FilledContainer, OWL.equivalentClass, filled, onto)
    blue = BNode()
    kb.tell(blue, RDF.type, OWL.Restriction, onto)
    kb.tell(blue, OWL.onProperty, HOMEKB.colour, onto)
    kb.tell(blue, OWL.hasValue, Literal("blue"), onto)
    kb.tell(blue, RDFS.subClassOf, HOMEKB.BlueThing, onto)  # a sufficient condition
    # Cupboard [= (storagePlaceFor some FoodVessel): necessary only, classifies nothing
    stores = BNode()
    kb.tell(stores, OWL.onProperty, KNOWROB["typePrimaryFunction-StoragePlaceFor"], onto)
    kb.tell(stores, OWL.someValuesFrom, KNOWROB.FoodVessel, onto)
    kb.tell(KNOWROB.Cupboard, RDFS.subClassOf, stores, onto)

    mp = MAP_GRAPH
    kb.tell(KNOWROB.Drawer13, RDF.type, KNOWROB.Drawer)
    kb.tell(KNOWROB.Drawer13, KNOWROB.widthOfObject, Literal(0.289, datatype=XSD.double))
    kb.tell(KNOWROB.Drawer13, KNOWROB.depthOfObject, Literal(0.572, datatype=XSD.double))
    kb.tell(KNOWROB.Drawer13, KNOWROB.heightOfObject, Literal("1.318", datatype=XSD.float))
    kb.tell(KNOWROB.Drawer13, KNOWROB.describedInMap, URIRef(MAP0))
    kb.tell(KNOWROB.Drawer13, KNOWROB.properPhysicalParts, KNOWROB.Door16)
    kb.tell(KNOWROB.Door16, KNOWROB.properPhysicalParts, KNOWROB.Handle16)
    kb.tell(KNOWROB.Door16, KNOWROB.describedInMap, URIRef(MAP0))
    kb.tell(KNOWROB.Drawer13, RDFS.label, Literal("Drawer", datatype=XSD.string))
    kb.tell(KNOWROB.Drawer13, KNOWROB.openingTrajectory, KNOWROB.ArmTrajectory1)
    for name in POINT_NAMES:
        kb.tell(KNOWROB.ArmTrajectory1, KNOWROB.pointOnTrajectory, KNOWROB[name], mp)
    kb.tell(KNOWROB.Counter1, KNOWROB.describedInMap, URIRef(MAP0))
    kb.tell(KNOWROB.Counter1, RDFS.label, Literal("Theke", lang="de"))
    kb.tell(KNOWROB.Cup67, RDF.type, KNOWROB.Cup)
    kb.tell(KNOWROB.Cup67, HOMEKB.contains, KNOWROB.Water1)
    kb.tell(KNOWROB.Water1, RDF.type, KNOWROB.Water)
    kb.tell(KNOWROB.Plate2, HOMEKB.colour, Literal("blue"))
    kb.tell(KNOWROB.Shelf3, KNOWROB["typePrimaryFunction-StoragePlaceFor"], KNOWROB.Cup67)
    kb.tell(KNOWROB.Cup67, KNOWROB["on-Physical"], KNOWROB.Counter1)  # asserted
    # what the computables derive
    kb.tell(KNOWROB.Cup67, KNOWROB["in-ContGeneric"], KNOWROB.Drawer13, DERIVED_GRAPH)
    return kb


@pytest.fixture
def kb() -> KnowledgeBase:
    return seed_kb()


def iris(*names: str) -> list[str]:
    return [K + name for name in names]


def values(solutions: list[dict], name: str) -> list:
    return [solution[name] for solution in solutions]


# ------------------------------------------------------------------ seed queries
def test_demo_queries_on_the_seed_map(kb: KnowledgeBase) -> None:
    found = prolog_query(kb, "rdf_has(knowrob:'Drawer13', knowrob:openingTrajectory, T)")
    assert found == [{"T": K + "ArmTrajectory1"}]
    points = prolog_query(kb, "findall(P, rdf_has(T, knowrob:pointOnTrajectory, P), Ps)")
    assert points == [{"Ps": iris(*POINT_NAMES)}]
    dims = prolog_query(kb, "object_dimensions(knowrob:'Drawer13', D, W, H)")
    assert dims == [{"D": 0.572, "W": 0.289, "H": pytest.approx(1.318)}]
    assert all(isinstance(v, float) for v in dims[0].values())


def test_mission_seed_queries_verbatim(kb: KnowledgeBase) -> None:
    where = prolog_query(kb, "rdfs_subproperty_of(Prop, knowrob:spatiallyRelated), "
                             "rdf_triple(Prop, knowrob:'Cup67', Loc)")
    assert {s["Loc"] for s in where} == {K + "Drawer13", K + "Counter1"}
    assert {"Prop": K + "in-ContGeneric", "Loc": K + "Drawer13"} in where
    steps = prolog_query(
        kb, "rdf_triple(knowrob:'in-ContGeneric', knowrob:'Cup67', B), "
            "rdf_has(B, knowrob:openingTrajectory, Traj),\n"
            "   findall(P, rdf_has(Traj, knowrob:pointOnTrajectory, P), Points)")
    assert steps == [{"B": K + "Drawer13", "Traj": K + "ArmTrajectory1",
                      "Points": iris(*POINT_NAMES)}]


# ------------------------------------------------------------- triple predicates
def test_rdf_has_is_asserted_only_and_walks_sub_properties(kb: KnowledgeBase) -> None:
    asserted = prolog_query(kb, "rdf_has(knowrob:'Cup67', knowrob:topologicalRelations, O)")
    assert asserted == [{"O": K + "Counter1"}]  # on-Physical is asserted, in-ContGeneric derived
    assert prolog_query(kb, "rdf_has(knowrob:'Cup67', knowrob:'in-ContGeneric', O)") == []
    assert prolog_query(kb, "rdf(knowrob:'Cup67', knowrob:'in-ContGeneric', O)") == []
    derived = prolog_query(kb, "rdf_triple(knowrob:'in-ContGeneric', knowrob:'Cup67', O)")
    assert derived == [{"O": K + "Drawer13"}]
    walked = prolog_query(kb, "rdf_triple(knowrob:spatiallyRelated, knowrob:'Cup67', O)")
    assert sorted(values(walked, "O")) == iris("Counter1", "Drawer13")
    # with the property open, rdf_triple gives each triple once, under its own property
    everything = prolog_query(kb, "rdf_triple(P, knowrob:'Cup67', O)")
    assert {"P": K + "in-ContGeneric", "O": K + "Drawer13"} in everything
    assert {"P": str(RDF.type), "O": K + "Cup"} in everything
    assert len(everything) == 4


def test_rdfs_subproperty_of_is_reflexive_and_transitive(kb: KnowledgeBase) -> None:
    subs = values(prolog_query(kb, "rdfs_subproperty_of(P, knowrob:directionalRelations)"), "P")
    assert sorted(subs) == iris("directionalRelations", "toTheLeftOf", "toTheSideOf")
    supers = values(prolog_query(kb, "rdfs_subproperty_of(knowrob:'in-ContGeneric', S)"), "S")
    assert sorted(supers) == iris("in-ContGeneric", "spatiallyRelated", "topologicalRelations")


def test_rdfs_individual_of_through_a_subclass_chain(kb: KnowledgeBase) -> None:
    classes = values(prolog_query(kb, "rdfs_individual_of(knowrob:'Cup67', C)"), "C")
    assert set(iris("Cup", "DrinkingVessel", "FoodVessel", "Container")) <= set(classes)
    assert prolog_query(kb, "rdfs_individual_of(X, knowrob:'Container')") == [{"X": K + "Cup67"}]
    assert prolog_query(kb, "rdfs_individual_of(knowrob:'Drawer13', knowrob:'Container')") == []


def test_owl_individual_of_someValuesFrom_and_hasValue(kb: KnowledgeBase) -> None:
    assert prolog_query(kb, "owl_individual_of(knowrob:'Cup67', homekb:'FilledContainer')") == [{}]
    assert prolog_query(kb, "rdfs_individual_of(knowrob:'Cup67', homekb:'FilledContainer')") == []
    assert prolog_query(kb, "owl_individual_of(X, homekb:'FilledContainer')") == [
        {"X": K + "Cup67"}]
    assert prolog_query(kb, "owl_individual_of(X, homekb:'BlueThing')") == [{"X": K + "Plate2"}]
    # rdfs membership still counts, once per answer
    assert prolog_query(kb, "owl_individual_of(knowrob:'Cup67', knowrob:'FoodVessel')") == [{}]
    # a restriction that is only a necessary condition (Cupboard [= ...) classifies nothing
    assert prolog_query(kb, "owl_individual_of(knowrob:'Shelf3', knowrob:'Cupboard')") == []
    classes = values(prolog_query(kb, "owl_individual_of(knowrob:'Cup67', C)"), "C")
    assert str(HOMEKB.FilledContainer) in classes and K + "Container" in classes
    assert len(classes) == len(set(classes))


def test_owl_individual_of_survives_a_cyclic_definition() -> None:
    kb = KnowledgeBase(ontology=False)
    loop = BNode()
    kb.tell(loop, OWL.onProperty, HOMEKB.next, ONTOLOGY_GRAPH)
    kb.tell(loop, OWL.someValuesFrom, HOMEKB.Chain, ONTOLOGY_GRAPH)
    kb.tell(HOMEKB.Chain, OWL.equivalentClass, loop, ONTOLOGY_GRAPH)
    kb.tell(HOMEKB.a, HOMEKB.next, HOMEKB.b)
    kb.tell(HOMEKB.b, HOMEKB.next, HOMEKB.a)
    assert prolog_query(kb, "owl_individual_of(homekb:a, homekb:'Chain')", timeout=5) == []


def tell_list(kb: KnowledgeBase, items: list[URIRef]) -> BNode:
    """Tell an RDF collection into the ontology graph; return its head."""
    head = cell = BNode()
    for index, item in enumerate(items):
        kb.tell(cell, RDF.first, item, ONTOLOGY_GRAPH)
        rest = RDF.nil if index == len(items) - 1 else BNode()
        kb.tell(cell, RDF.rest, rest, ONTOLOGY_GRAPH)
        cell = rest
    return head


def test_owl_individual_of_intersection_and_union() -> None:
    kb = KnowledgeBase(ontology=False)
    both, either = BNode(), BNode()
    kb.tell(both, OWL.intersectionOf, tell_list(kb, [KNOWROB.Cup, KNOWROB.Blue]), ONTOLOGY_GRAPH)
    kb.tell(HOMEKB.BlueCup, OWL.equivalentClass, both, ONTOLOGY_GRAPH)
    kb.tell(either, OWL.unionOf, tell_list(kb, [KNOWROB.Cup, KNOWROB.Plate]), ONTOLOGY_GRAPH)
    kb.tell(HOMEKB.CupOrPlate, OWL.equivalentClass, either, ONTOLOGY_GRAPH)
    kb.tell(KNOWROB.c1, RDF.type, KNOWROB.Cup)
    kb.tell(KNOWROB.c1, RDF.type, KNOWROB.Blue)
    kb.tell(KNOWROB.c2, RDF.type, KNOWROB.Cup)
    kb.tell(KNOWROB.p1, RDF.type, KNOWROB.Plate)
    assert prolog_query(kb, "owl_individual_of(X, homekb:'BlueCup')") == [{"X": K + "c1"}]
    union = values(prolog_query(kb, "owl_individual_of(X, homekb:'CupOrPlate')"), "X")
    assert sorted(union) == iris("c1", "c2", "p1")


# ---------------------------------------------------------------- map predicates
def test_map_predicates_on_the_seed_map(kb: KnowledgeBase) -> None:
    roots = prolog_query(kb, "map_root_objects(Map, Objs)")
    assert roots == [{"Map": MAP0, "Objs": iris("Counter1", "Drawer13")}]  # sorted
    children = prolog_query(kb, "map_child_objects(knowrob:'Drawer13', C)")
    assert children == [{"C": iris("Door16", "Handle16")}]
    assert prolog_query(kb, "map_child_objects(knowrob:'Handle16', C)") == [{"C": []}]
    assert prolog_query(kb, "map_object_label(knowrob:'Drawer13', L)") == [{"L": "Drawer"}]
    assert prolog_query(kb, "map_object_label(knowrob:'Counter1', L)") == [{"L": "Theke"}]
    assert prolog_query(kb, "object_dimensions(knowrob:'Cup67', D, W, H)") == []


def test_object_dimensions_reads_every_xsd_number_form() -> None:
    kb = KnowledgeBase(ontology=False)
    for prop, text in [("depthOfObject", "1e-1"), ("widthOfObject", ".5"),
                       ("heightOfObject", "2")]:
        kb.tell(KNOWROB.Box1, KNOWROB[prop], Literal(text, datatype=XSD.double))
    assert prolog_query(kb, "object_dimensions(O, D, W, H)") == [
        {"O": K + "Box1", "D": 0.1, "W": 0.5, "H": 2}]


# ------------------------------------------------------------------- the runner
def test_result_values_are_python_values(kb: KnowledgeBase) -> None:
    answer = prolog_query(
        kb, "X = \"text\", Y = [1, 2.5, abc, knowrob:'Cup67'], Z = f(A, 'b c'), _Hidden = 1, "
            "L = literal(type(xsd:double, '0.5')), N = literal(lang(en, hello)), "
            "I = 12345678901234, Unbound = _")
    assert len(answer) == 1
    solution = answer[0]
    z = solution.pop("Z")
    assert z.startswith("f(_") and z.endswith(",'b c')")
    assert solution == {"X": "text", "Y": [1, 2.5, "abc", K + "Cup67"], "L": 0.5,
                        "N": "hello", "I": 12345678901234}
    assert isinstance(solution["L"], float) and isinstance(solution["Y"][0], int)


def test_query_terms_keeps_rdf_terms(kb: KnowledgeBase) -> None:
    mirror = PrologMirror(kb)
    height = mirror.query_terms("rdf_has(knowrob:'Drawer13', knowrob:heightOfObject, H)")
    assert height == [{"H": Literal("1.318", datatype=XSD.float)}]
    label = mirror.query_terms("rdf_has(knowrob:'Counter1', rdfs:label, L)")
    assert label == [{"L": Literal("Theke", lang="de")}]
    restriction = mirror.query_terms("rdf_has(R, owl:someValuesFrom, knowrob:'Liquid')")
    assert isinstance(restriction[0]["R"], BNode)


def test_literal_patterns_expand_prefixes(kb: KnowledgeBase) -> None:
    doubles = prolog_query(kb, "rdf_has(knowrob:'Drawer13', P, literal(type(xsd:double, V)))")
    assert sorted(values(doubles, "V")) == ["0.289", "0.572"]
    german = prolog_query(kb, "rdf_has(X, rdfs:label, literal(lang(de, L)))")
    assert german == [{"X": K + "Counter1", "L": "Theke"}]


def test_prefix_terms_bound_at_run_time_work(kb: KnowledgeBase) -> None:
    answer = prolog_query(kb, "X = knowrob:'Drawer13', rdf_has(X, knowrob:openingTrajectory, T)")
    assert answer == [{"X": K + "Drawer13", "T": K + "ArmTrajectory1"}]


def test_limit_and_timeout(kb: KnowledgeBase) -> None:
    assert len(prolog_query(kb, "between(1, inf, X)", limit=3)) == 3
    assert prolog_query(kb, "member(X, [a, b])", limit=0) == []
    with pytest.raises(QueryError, match="time limit"):
        prolog_query(kb, "repeat, fail", timeout=0.3)


def test_syntax_error_names_line_and_column(kb: KnowledgeBase) -> None:
    with pytest.raises(QueryError) as error:
        prolog_query(kb, "rdf_has(X,\n  knowrob:p Y)")
    assert error.value.line == 2 and error.value.column == 12  # where SWI-Prolog points
    assert "\n" not in str(error.value) and str(error.value).startswith("query:2:12: ")
    assert "yntax error" in str(error.value)
    with pytest.raises(QueryError, match="one query expected"):
        prolog_query(kb, "X = 1. Y = 2.")
    with pytest.raises(QueryError, match="empty"):
        prolog_query(kb, "   ")


def test_unknown_prefix_and_unknown_predicate_are_named(kb: KnowledgeBase) -> None:
    with pytest.raises(QueryError, match="unknown prefix nowhere"):
        prolog_query(kb, "rdf_has(nowhere:'Cup67', P, O)")
    with pytest.raises(QueryError, match="unknown prefix nowhere"):
        prolog_query(kb, "X = nowhere:a, rdf_has(X, P, O)")
    with pytest.raises(QueryError, match=r"unknown procedure storagePlaceFr/2"):
        prolog_query(kb, "storagePlaceFr(knowrob:'Drawer13', X)")


def test_other_errors_are_one_line(kb: KnowledgeBase) -> None:
    with pytest.raises(QueryError) as error:
        prolog_query(kb, "atom_length(X, L)")
    assert "\n" not in str(error.value) and "nstantiat" in str(error.value)


def test_quote_bearing_iris_pass_through(kb: KnowledgeBase) -> None:
    odd = URIRef("http://example.org/map#Cupboard'1\"b")
    kb.tell(odd, RDF.type, KNOWROB.Cupboard)
    kb.tell(odd, RDFS.label, Literal('the "odd" one\\n'))
    assert prolog_query(kb, "rdf_has(S, P, O)", bindings={"S": odd, "P": RDF.type}) == [
        {"S": str(odd), "P": str(RDF.type), "O": K + "Cupboard"}]
    by_text = prolog_query(kb, "rdf_has('http://example.org/map#Cupboard\\'1\"b', rdfs:label, L)")
    assert by_text == [{"L": 'the "odd" one\\n'}]
    found = prolog_query(kb, "rdf_has(X, rdf:type, knowrob:'Cupboard')")
    assert found == [{"X": str(odd)}]


def test_bindings_are_values_never_code(kb: KnowledgeBase) -> None:
    hostile = "x'), halt, ('"
    assert prolog_query(kb, "atom_length(A, N)", bindings={"A": hostile}) == [
        {"A": hostile, "N": len(hostile)}]
    assert prolog_query(kb, "X == Y", bindings={"X": 1.5, "Y": 1.5}) == [{"X": 1.5, "Y": 1.5}]
    both = prolog_query(kb, "rdf_has(D, knowrob:heightOfObject, H)",
                        bindings={"H": Literal("1.318", datatype=XSD.float)})
    assert both == [{"D": K + "Drawer13", "H": pytest.approx(1.318)}]
    with pytest.raises(QueryError, match="not a variable of the query"):
        prolog_query(kb, "true", bindings={"Q": 1})


def test_unicode_iris_and_literals(kb: KnowledgeBase) -> None:
    cup = URIRef("http://example.org/küche#Tasse✓")
    kb.tell(cup, RDFS.label, Literal("Tässchen\nzwei", lang="de"))
    labels = prolog_query(kb, "rdf_has(S, rdfs:label, literal(lang(de, L)))")
    assert {s["S"]: s["L"] for s in labels} == {K + "Counter1": "Theke",
                                                 str(cup): "Tässchen\nzwei"}
    assert prolog_query(kb, "rdf_has(S, rdfs:label, L)", bindings={"S": cup}) == [
        {"S": str(cup), "L": "Tässchen\nzwei"}]


def test_output_is_captured(kb: KnowledgeBase) -> None:
    mirror = PrologMirror(kb)
    assert mirror.query("format('hello ~w~n', [world])") == [{}]
    assert mirror.last_output == "hello world\n"


def test_the_mirror_is_read_only(kb: KnowledgeBase) -> None:
    with pytest.raises(QueryError, match="read-only"):
        prolog_query(kb, "rdf_assert(knowrob:a, knowrob:b, knowrob:c)")
    # a write that goes around homekb_user is undone: the mirror reloads from the KB
    mirror = PrologMirror(kb)
    mirror.query("rdf_db:rdf_assert('http://x/a', 'http://x/b', 'http://x/c', 'http://x/g')")
    assert mirror.sync().mode == "full"
    assert mirror.query("rdf('http://x/a', P, O)") == []


# --------------------------------------------------------------- synchronising
def test_incremental_updates_and_derived_facts() -> None:
    kb = seed_kb()
    mirror = PrologMirror(kb)
    mirror.sync()
    kb.forget(KNOWROB.Cup67, KNOWROB["in-ContGeneric"], None, DERIVED_GRAPH)
    kb.tell(KNOWROB.Cup67, KNOWROB["in-ContGeneric"], KNOWROB.Fridge1, DERIVED_GRAPH)
    kb.tell(KNOWROB.Fridge1, KNOWROB.openingTrajectory, KNOWROB.ArmTrajectory9)
    report = mirror.sync()
    assert report.mode == "incremental" and report.changes == 3
    assert mirror.query("rdf_triple(knowrob:'in-ContGeneric', knowrob:'Cup67', B), "
                        "rdf_has(B, knowrob:openingTrajectory, T)") == [
        {"B": K + "Fridge1", "T": K + "ArmTrajectory9"}]
    assert mirror.sync().mode == "none"
    assert mirror.counts() == (len(kb.ontology) + len(kb.map), len(kb.derived))


def test_insertion_order_on_full_and_incremental_paths() -> None:
    kb = KnowledgeBase(ontology=False)
    first = ["P9", "P2", "P10", "P1"]
    for name in first:
        kb.tell(KNOWROB.T1, KNOWROB.pointOnTrajectory, KNOWROB[name])
    mirror = PrologMirror(kb)
    query = "findall(P, rdf_has(knowrob:'T1', knowrob:pointOnTrajectory, P), Ps)"
    assert mirror.query(query) == [{"Ps": iris(*first)}]
    for name in ["P0", "P33"]:
        kb.tell(KNOWROB.T1, KNOWROB.pointOnTrajectory, KNOWROB[name])
    kb.forget(KNOWROB.T1, KNOWROB.pointOnTrajectory, KNOWROB.P2)
    kb.tell(KNOWROB.T1, KNOWROB.pointOnTrajectory, KNOWROB.P2)  # re-told: now last
    assert mirror.sync().mode == "incremental"
    expected = [str(o) for o in kb.map.objects(KNOWROB.T1, KNOWROB.pointOnTrajectory)]
    assert expected == iris("P9", "P10", "P1", "P0", "P33", "P2")
    assert mirror.query(query) == [{"Ps": expected}]
    kb.changes.reset()  # as when a saved KB replaces the dataset: reload from scratch
    assert mirror.sync().mode == "full"
    assert mirror.query(query) == [{"Ps": expected}]
    triple = mirror.query("findall(P, rdf_triple(knowrob:pointOnTrajectory, knowrob:'T1', P), Ps)")
    assert triple == [{"Ps": expected}]


def test_order_survives_rdf_db_index_growth() -> None:
    """rdf_db itself returns 150,000 triples over 97 subjects out of order; rdf_has does not."""
    kb = KnowledgeBase(ontology=False)
    rng = random.Random(7)
    told: dict[int, list[URIRef]] = {}
    with kb.transaction():
        for i in range(150_000):
            subject = i % 97
            point = KNOWROB[f"Pt{rng.randrange(10**9)}_{i}"]
            told.setdefault(subject, []).append(point)
            kb.tell(KNOWROB[f"Traj{subject}"], KNOWROB.pointOnTrajectory, point)
    mirror = PrologMirror(kb)
    for subject in (5, 50, 96):
        got = mirror.query("findall(P, rdf_has(T, knowrob:pointOnTrajectory, P), Ps)",
                           bindings={"T": KNOWROB[f"Traj{subject}"]})
        assert got[0]["Ps"] == [str(p) for p in told[subject]]


def test_switching_between_knowledge_bases() -> None:
    one, two = seed_kb(), KnowledgeBase(ontology=False)
    two.tell(KNOWROB.Drawer13, KNOWROB.openingTrajectory, KNOWROB.Other)
    query = "rdf_has(knowrob:'Drawer13', knowrob:openingTrajectory, T)"
    assert prolog_query(one, query) == [{"T": K + "ArmTrajectory1"}]
    assert prolog_query(two, query) == [{"T": K + "Other"}]
    one.tell(KNOWROB.Drawer13, KNOWROB.openingTrajectory, KNOWROB.ArmTrajectory2)
    assert values(prolog_query(one, query), "T") == iris("ArmTrajectory1", "ArmTrajectory2")
    assert PrologMirror(two).sync().mode == "full"


def test_a_rolled_back_transaction_leaves_the_mirror_consistent(kb: KnowledgeBase) -> None:
    mirror = PrologMirror(kb)
    mirror.sync()
    with pytest.raises(RuntimeError):
        with kb.transaction():
            kb.tell(KNOWROB.Ghost, RDF.type, KNOWROB.Cup)
            kb.forget(KNOWROB.Drawer13, None, None)
            raise RuntimeError("abort")
    assert mirror.query("rdf_has(knowrob:'Ghost', P, O)") == []
    assert len(mirror.query("rdf_has(knowrob:'Drawer13', P, O)")) == len(
        list(kb.map.triples((KNOWROB.Drawer13, None, None))))


EXIT_SCRIPT = """
from homekb.kb.namespaces import KNOWROB, DERIVED_GRAPH
from homekb.kb.prolog import prolog_query
from homekb.kb.store import KnowledgeBase
kb = KnowledgeBase(ontology=False)
kb.tell(KNOWROB.a, KNOWROB.p, KNOWROB.b)
kb.tell(KNOWROB.a, KNOWROB.p, KNOWROB.b, DERIVED_GRAPH)
assert prolog_query(kb, "rdf_has(knowrob:a, knowrob:p, O)")
kb.forget(KNOWROB.a, KNOWROB.p, KNOWROB.b)
assert prolog_query(kb, "rdf_has(knowrob:a, knowrob:p, O)") == []
"""


def test_process_exit_is_clean_after_retractions() -> None:
    """Retractions start rdf_db's GC thread, and pyswip's PL_cleanup() at exit crashed
    now and then while it ran (timing-dependent, so this is a smoke test)."""
    for _ in range(2):
        done = subprocess.run([sys.executable, "-c", EXIT_SCRIPT], capture_output=True,
                              text=True, timeout=300)
        assert done.returncode == 0, done.stderr
        assert "Warning" not in done.stderr


def test_nquads_terms_escape_what_n_triples_forbids() -> None:
    assert nquads_term(URIRef("http://x/a b>")) == "<http://x/a\\u0020b\\u003E>"
    assert nquads_term(Literal("a\\b\"c\td")) == '"a\\\\b\\"c\\td"'
    assert nquads_term(BNode("n1")) == "<_:n1>"
    assert to_value(Literal("7", datatype=XSD.integer)) == 7
    assert to_value(Literal("true", datatype=XSD.boolean)) is True
    assert to_value(Literal("x", datatype=XSD.double)) == "x"


# ------------------------------------------------------------------ computables
def test_python_computable_answers_rdf_triple(kb: KnowledgeBase) -> None:
    mirror = PrologMirror(kb)
    calls: list[tuple] = []

    def left_of(kb_: KnowledgeBase, s, o):
        calls.append((kb_ is kb, s, o))
        return [(KNOWROB.Cup67, KNOWROB.Plate2), (KNOWROB.Plate2, KNOWROB.Shelf3)]

    # registrations are process-wide: the directional one (homekb.kb.directional), if
    # this process made it, is put back for the tests that run after this one
    previous = mirror.engine.computables.get(str(KNOWROB.toTheLeftOf))
    mirror.register_computable(KNOWROB.toTheLeftOf, left_of)
    try:
        try:
            assert mirror.query("rdf_triple(knowrob:toTheLeftOf, knowrob:'Cup67', X)") == [
                {"X": K + "Plate2"}]
            assert calls[-1] == (True, KNOWROB.Cup67, None)
            walked = mirror.query("rdf_triple(knowrob:spatiallyRelated, knowrob:'Cup67', X)")
            assert sorted(values(walked, "X")) == iris("Counter1", "Drawer13", "Plate2")
            assert mirror.query("rdf_has(knowrob:'Cup67', knowrob:toTheLeftOf, X)") == []

            def broken(kb_: KnowledgeBase, s, o):
                raise ValueError("no viewpoint")

            mirror.register_computable(KNOWROB.toTheLeftOf, broken)
            with pytest.raises(QueryError, match="no viewpoint"):
                mirror.query("rdf_triple(knowrob:toTheLeftOf, A, B)")
        finally:
            mirror.unregister_computable(KNOWROB.toTheLeftOf)
        assert mirror.query("rdf_triple(knowrob:toTheLeftOf, A, B)") == []
    finally:
        if previous is not None:
            mirror.register_computable(KNOWROB.toTheLeftOf, previous)


def test_prolog_computable_module(kb: KnowledgeBase, tmp_path: Path) -> None:
    source = tmp_path / "test_near_computable.pl"
    source.write_text(
        ":- module(test_near_computable, [near_twice/2]).\n"
        ":- use_module(library(semweb/rdf_db)).\n"
        "knowrob_compat:computable_triple('http://homekb.org/ontology#testNear', S, O) :-\n"
        "    rdf_has(S, 'http://knowrob.org/kb/knowrob.owl#describedInMap', M),\n"
        "    rdf_has(O, 'http://knowrob.org/kb/knowrob.owl#describedInMap', M), S \\== O.\n"
        "near_twice(S, O) :- knowrob_compat:rdf_triple('http://homekb.org/ontology#testNear',"
        " S, O).\n", encoding="utf-8")
    mirror = PrologMirror(kb)
    mirror.load_module(source)
    near = mirror.query("rdf_triple(homekb:testNear, knowrob:'Drawer13', X)")
    assert sorted(values(near, "X")) == iris("Counter1", "Door16")
    assert len(mirror.query("near_twice(A, B)")) == 6
    with pytest.raises(QueryError, match="no such file"):
        mirror.load_module(tmp_path / "missing.pl")


# ------------------------------------------------------------- real and demo maps
def ccrl2_kb(with_addons: bool = False) -> KnowledgeBase:
    if not CCRL2.is_file():
        pytest.skip(f"shared data not found at {CCRL2}")
    graph = Graph()
    graph.parse(CCRL2, format="xml")
    if with_addons:
        graph.parse(CCRL2_ADDONS, format="xml")
    kb = KnowledgeBase(ontology=False)
    kb.add_triples(graph, MAP_GRAPH)
    return kb


def check_ccrl2_answers(kb: KnowledgeBase) -> None:
    roots = prolog_query(kb, "map_root_objects(M, Os), length(Os, N)", bindings={"M": URIRef(MAP0)})
    assert roots[0]["N"] == 23 and K + "CounterTop205" in roots[0]["Os"]
    dims = prolog_query(kb, "object_dimensions(knowrob:'CounterTop205', D, W, H)")[0]
    assert dims == {"D": pytest.approx(2.05, abs=1e-4), "W": pytest.approx(0.575, abs=1e-4),
                    "H": pytest.approx(0.02, abs=1e-4)}
    assert prolog_query(kb, "map_object_label(knowrob:'CounterTop205', L)") == [{"L": "Counter"}]
    children = prolog_query(kb, "map_child_objects(knowrob:'Dishwasher37', C)")[0]["C"]
    assert set(iris("Door40", "Handle145")) <= set(children)


def test_ccrl2_map_as_parsed_rdf() -> None:
    check_ccrl2_answers(ccrl2_kb())


def test_ccrl2_map_through_the_map_importer() -> None:
    if not CCRL2.is_file():
        pytest.skip(f"shared data not found at {CCRL2}")
    maps = pytest.importorskip("homekb.kb.maps", reason="map import (kb/maps.py) not there yet")
    try:
        kb = maps.open_kb([str(CCRL2), str(CCRL2_ADDONS)])
    except HomekbError as exc:
        pytest.skip(f"the map importer cannot load CCRL2 yet: {exc}")
    check_ccrl2_answers(kb)
    knowrob_map = pytest.importorskip("homekb.kb.knowrob_map")
    mirror = PrologMirror(kb)
    trajectories = mirror.query("findall(T, rdf_has(T, rdf:type, knowrob:'ArmTrajectory'), Ts)")
    assert len(trajectories[0]["Ts"]) == 11
    for trajectory in trajectories[0]["Ts"]:
        points = mirror.query("findall(P, rdf_has(T, knowrob:pointOnTrajectory, P), Ps)",
                              bindings={"T": URIRef(trajectory)})[0]["Ps"]
        assert points == [str(p) for p in knowrob_map.trajectory_points(kb, URIRef(trajectory))]
        assert 9 <= len(points) <= 16


def test_demo_home_queries() -> None:
    maps = pytest.importorskip("homekb.kb.maps", reason="map import (kb/maps.py) not there yet")
    try:
        kb = maps.open_kb(["demo"])
    except HomekbError as exc:
        pytest.skip(f"the demo home does not load yet: {exc}")
    assert prolog_query(kb, "rdf_has(knowrob:'Drawer13', knowrob:openingTrajectory, T)") == [
        {"T": K + "ArmTrajectory1"}]
    points = prolog_query(kb, "rdf_has(knowrob:'ArmTrajectory1', knowrob:pointOnTrajectory, _), "
                              "findall(P, rdf_has(knowrob:'ArmTrajectory1', "
                              "knowrob:pointOnTrajectory, P), Ps)", limit=1)[0]["Ps"]
    knowrob_map = pytest.importorskip("homekb.kb.knowrob_map")
    assert points == [str(p) for p in knowrob_map.trajectory_points(kb, KNOWROB.ArmTrajectory1)]
    assert len(points) >= 2
    dims = prolog_query(kb, "object_dimensions(knowrob:'Drawer13', D, W, H)")
    assert dims == [{"D": pytest.approx(0.572), "W": pytest.approx(0.289),
                     "H": pytest.approx(1.318)}]
