"""The HermiT check: consistent maps are classified, contradictions are blamed on individuals.

Each HermiT run costs about a second, so the tests are few and each asserts a lot.
They skip without Java; the real-map tests also skip without ../shared/data.
"""

from __future__ import annotations

import importlib.util
import tempfile
from pathlib import Path

import pytest
from rdflib import OWL, RDF, XSD, Graph, Literal, URIRef

from homekb.kb import owlcheck
from homekb.kb.namespaces import HOMEKB, KNOWROB
from homekb.kb.owlcheck import check, check_graphs, java_available
from homekb.kb.store import KnowledgeBase

DATA = Path(__file__).parents[2] / ".." / "shared" / "data"
needs_java = pytest.mark.skipif(not java_available(), reason="Java (for HermiT) is not installed")
needs_data = pytest.mark.skipif(not (DATA / "knowrob").is_dir(),
                                reason="../shared/data (KnowRob's maps) is absent")


@pytest.fixture
def private_tmp(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """Point tempfile at an empty folder, to see that a check leaves no files behind."""
    folder = tmp_path / "tmp"
    folder.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(folder))
    return folder


def kitchen() -> KnowledgeBase:
    """A small map written through the KB's API: a cup, milk, a fridge and its door."""
    kb = KnowledgeBase()
    kb.tell(KNOWROB.Cup67, RDF.type, KNOWROB.Cup)
    kb.tell(KNOWROB.Milk1, RDF.type, KNOWROB.Milk)
    kb.tell(KNOWROB.Fridge1, RDF.type, KNOWROB.Refrigerator)
    kb.tell(KNOWROB.Door1, RDF.type, KNOWROB.Door)
    kb.tell(KNOWROB.Hinge1, RDF.type, KNOWROB.HingedJoint)
    kb.tell(KNOWROB.Fridge1, KNOWROB.properPhysicalParts, KNOWROB.Door1)
    kb.tell(KNOWROB.Fridge1, KNOWROB.properPhysicalParts, KNOWROB.Hinge1)
    kb.tell(KNOWROB.Hinge1, KNOWROB.maxJointValue, Literal(2.2, datatype=XSD.double))
    kb.tell(KNOWROB.Milk1, KNOWROB["in-ContGeneric"], KNOWROB.Fridge1)
    kb.tell(KNOWROB.Cup67, KNOWROB.heightOfObject, Literal(0.09, datatype=XSD.float))
    kb.set_pose(KNOWROB.Cup67, (1.0, 2.0, 0.9))
    kb.set_joint_value(KNOWROB.Hinge1, 0.5)
    return kb


@needs_java
def test_small_map_is_consistent_and_classified(private_tmp: Path) -> None:
    report = check(kitchen())
    assert report.consistent
    assert report.inconsistent_individuals == []
    assert report.unsatisfiable_classes == []
    assert report.reasoner_calls == 1
    cup = set(report.inferred_types[str(KNOWROB.Cup67)])
    assert {str(KNOWROB.FoodVessel), str(KNOWROB.DrinkingVessel),
            str(HOMEKB.EverydayObject)} <= cup
    assert str(KNOWROB.Cup) not in cup           # asserted, so not reported as inferred
    assert str(KNOWROB.Perishable) in report.inferred_types[str(KNOWROB.Milk1)]
    fridge = set(report.inferred_types[str(KNOWROB.Fridge1)])
    assert {str(HOMEKB.Furnishing), str(KNOWROB.StorageConstruct), str(KNOWROB.Place)} <= fridge
    # the pose matrix and perception that set_pose wrote are classified too
    assert str(KNOWROB.Matrix) in report.inferred_types[str(KNOWROB.Cup67) + "_HomekbPose"]
    # homekb's own perceptions point startTime at TimePoint individuals, as KnowRob's
    # maps do, so nothing about them needs reporting
    assert not any("startTime" in m for m in report.messages)
    assert report.seconds > 0 and report.reasoner_seconds > 0
    assert list(private_tmp.iterdir()) == []


@needs_java
def test_disjoint_types_are_blamed_on_the_individual(private_tmp: Path) -> None:
    kb = kitchen()
    # a thing that is both a cup and a refrigerator, and an innocent object pointing at it
    kb.tell(KNOWROB.Thing7, RDF.type, KNOWROB.Cup)
    kb.tell(KNOWROB.Thing7, RDF.type, KNOWROB.Refrigerator)
    kb.tell(KNOWROB.Milk1, KNOWROB["on-Physical"], KNOWROB.Thing7)
    # a cup with a joint limit: the data value's domain (joints) excludes cups
    kb.tell(KNOWROB.Cup68, RDF.type, KNOWROB.Cup)
    kb.tell(KNOWROB.Cup68, KNOWROB.minJointValue, Literal(0.0))
    report = check(kb)
    assert not report.consistent
    assert sorted(report.inconsistent_individuals) == [str(KNOWROB.Cup68), str(KNOWROB.Thing7)]
    assert report.reasoner_calls == 3            # full check, isolation, the rest without them
    # the rest of the map is still classified
    assert str(KNOWROB.FoodVessel) in report.inferred_types[str(KNOWROB.Cup67)]
    assert str(KNOWROB.Thing7) not in report.inferred_types
    assert "INCONSISTENT" in report.summary() and "knowrob:Thing7" in report.summary()
    assert list(private_tmp.iterdir()) == []


@needs_java
def test_conflict_spread_over_two_individuals_is_found_by_bisection() -> None:
    kb = KnowledgeBase()
    kb.tell(KNOWROB.Cup1, RDF.type, KNOWROB.Cup)
    kb.tell(KNOWROB.Fridge1, RDF.type, KNOWROB.Refrigerator)
    kb.tell(KNOWROB.Plate1, RDF.type, KNOWROB.DinnerPlate)
    kb.tell(KNOWROB.Cup1, OWL.sameAs, KNOWROB.Fridge1)    # neither is wrong on its own
    report = check(kb)
    assert not report.consistent
    assert sorted(report.inconsistent_individuals) == [str(KNOWROB.Cup1), str(KNOWROB.Fridge1)]
    assert any("bisection" in m for m in report.messages)
    assert str(KNOWROB.EatingVessel) in report.inferred_types[str(KNOWROB.Plate1)]


@needs_java
def test_real_data_glitches_are_reported_not_fatal() -> None:
    ontology = Graph()
    for triple in KnowledgeBase().ontology:
        ontology.add(triple)
    glitchy = Graph()
    odd = URIRef(str(KNOWROB) + 'Cup"3')                      # a name with a quote
    glitchy.add((URIRef("http://example.org/map"), RDF.type, OWL.Ontology))
    glitchy.add((URIRef("http://example.org/map"), OWL.imports,
                 URIRef("package://knowrob_common/owl/knowrob.owl")))
    glitchy.add((odd, RDF.type, KNOWROB.Cup))
    glitchy.add((odd, KNOWROB.depthOfObject, Literal("wide", datatype=XSD.double)))
    glitchy.add((odd, KNOWROB.widthOfObject, Literal("2020-01-01", datatype=XSD.date)))
    glitchy.add((odd, KNOWROB.mainColorOfObject, Literal("0.4 0.5 0.6 1")))
    glitchy.add((KNOWROB.Robot1, RDF.type, URIRef("http://example.org/robots#PR2")))
    glitchy.add((KNOWROB.Robot1, URIRef("http://example.org/robots#arm"), KNOWROB.Arm1))
    glitchy.add((KNOWROB.Vec1, RDF.type, KNOWROB.Vector))
    glitchy.add((KNOWROB.Vec1, KNOWROB.vectorX, KNOWROB.Robot1))   # a resource for a number
    report = check_graphs(ontology, glitchy)
    assert report.consistent
    text = " | ".join(report.messages)
    for expected in ("percent-encoded", "not valid for their datatype", "xsd:date",
                     "not declared in the ontology", "declared from their use",
                     "resource value(s) of data property knowrob:vectorX"):
        assert expected in text, expected
    assert str(KNOWROB.FoodVessel) in report.inferred_types[str(odd)]   # original name kept


def test_quickxplain_finds_a_minimal_conflict_without_java(monkeypatch: pytest.MonkeyPatch) -> None:
    """The bisection itself, with a stand-in reasoner: a, c and e conflict only together."""
    nodes = [URIRef(f"urn:x:{name}") for name in "abcdefgh"]
    prepared = owlcheck._Prepared(background=[], modules={n: [(n, RDF.type, OWL.Thing)]
                                                          for n in nodes},
                                  types={}, object_assertions=[], data_assertions=[],
                                  original={}, asserted={})
    conflict = {nodes[0], nodes[2], nodes[4]}

    class Oracle:
        calls = 0

        def run(self, triples: list) -> owlcheck._HermitResult:
            self.calls += 1
            present = {s for s, _, _ in triples}
            return owlcheck._HermitResult(consistent=not conflict <= present)

    oracle = Oracle()
    found = owlcheck._quickxplain(prepared, oracle, [], nodes)   # type: ignore[arg-type]
    assert set(found) == conflict
    assert oracle.calls <= 12


@needs_data
@needs_java
def test_real_knowrob_kitchen_is_consistent() -> None:
    knowrob_map = pytest.importorskip("homekb.kb.knowrob_map")
    kb = KnowledgeBase()
    for name in ("ccrl2_semantic_map.owl", "ccrl2_semantic_map_addons.owl",
                 "ccrl2_semantic_map_objects.owl"):
        knowrob_map.load_knowrob_map(kb, DATA / "knowrob" / name)
    report = check(kb)
    assert report.consistent, report.summary()
    assert report.unsatisfiable_classes == []
    ias = "http://knowrob.org/kb/ias_semantic_map.owl#"
    drawer = report.inferred_types.get(f"{ias}Drawer13") or report.inferred_types[
        str(KNOWROB.Drawer13)]
    assert str(HOMEKB.Furnishing) in drawer and str(KNOWROB.StorageConstruct) in drawer


@pytest.mark.skipif(importlib.util.find_spec("homekb.kb.maps") is None,
                    reason="the demo home (homekb.kb.maps) is not built yet")
@needs_java
def test_demo_home_is_consistent() -> None:
    from homekb.kb import maps

    kb = KnowledgeBase()
    maps.load_map(kb, "demo")
    report = check(kb)
    assert report.consistent, report.summary()
    assert report.unsatisfiable_classes == []
    assert str(KNOWROB.FoodVessel) in report.inferred_types[str(KNOWROB.Cup67)]
