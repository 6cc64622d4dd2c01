"""Tests of exporting a KB to Turtle, RDF/XML, N-Triples and TriG."""

from __future__ import annotations

from pathlib import Path

import pytest
from rdflib import OWL, RDF, BNode, Dataset, Graph, URIRef
from rdflib.compare import isomorphic

from homekb.kb.errors import InputError
from homekb.kb.export import export, export_graph, serialize
from homekb.kb.maps import load_map, map_root_objects, open_kb
from homekb.kb.namespaces import DERIVED_GRAPH, KNOWROB, MAP_GRAPH, ONTOLOGY_GRAPH
from homekb.kb.store import KnowledgeBase

DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data"
PARSERS = {"turtle": "turtle", "xml": "xml", "nt": "nt"}


@pytest.fixture(scope="module")
def demo() -> KnowledgeBase:
    kb = open_kb(["demo"], ontology=False)
    kb.tell(KNOWROB.Cup67, KNOWROB["in-ContGeneric"], KNOWROB.Drawer13, DERIVED_GRAPH)
    return kb


def reparse(path: Path, fmt: str) -> Graph:
    graph = Graph()
    graph.parse(path, format=PARSERS[fmt])
    return graph


@pytest.mark.parametrize("fmt", ["turtle", "xml", "nt"])
def test_export_reparses_to_an_isomorphic_graph(demo: KnowledgeBase, tmp_path: Path,
                                                fmt: str) -> None:
    target = export(demo, tmp_path / f"demo.{fmt}", fmt)
    graph = reparse(target, fmt)
    expected = export_graph(demo)
    assert len(graph) == len(demo.map) + len(demo.derived) == len(expected)
    assert isomorphic(graph, expected)
    assert set(graph) == set(expected)  # no blank nodes here: even the literals are identical
    assert (KNOWROB.Cup67, KNOWROB["in-ContGeneric"], KNOWROB.Drawer13) in graph
    assert [p.name for p in tmp_path.iterdir()] == [f"demo.{fmt}"]  # no temp file left


def test_trig_export_keeps_the_named_graphs(demo: KnowledgeBase, tmp_path: Path) -> None:
    target = export(demo, tmp_path / "demo.trig", "trig")
    dataset = Dataset()
    dataset.parse(target, format="trig")
    assert isomorphic(dataset.graph(MAP_GRAPH), demo.map)
    assert isomorphic(dataset.graph(DERIVED_GRAPH), demo.derived)
    assert len(dataset.graph(ONTOLOGY_GRAPH)) == 0


def test_ontology_is_left_out_unless_asked_for(tmp_path: Path) -> None:
    kb = KnowledgeBase()
    load_map(kb, "small")
    assert len(kb.ontology) > 0
    plain = reparse(export(kb, tmp_path / "plain.ttl"), "turtle")
    assert len(plain) == len(kb.map)
    assert not set(plain.subjects(RDF.type, OWL.Class))
    full = reparse(export(kb, tmp_path / "full.ttl", with_ontology=True), "turtle")
    assert len(full) == len(kb.map) + len(kb.ontology)
    assert isomorphic(full, export_graph(kb, with_ontology=True))
    only_map = reparse(export(kb, tmp_path / "map.owl", "xml", graphs=[MAP_GRAPH]), "xml")
    assert isomorphic(only_map, kb.map)
    assert any(isinstance(n, BNode) for t in full for n in t) == any(
        isinstance(n, BNode) for t in kb.ontology for n in t)


def test_exported_owl_loads_again_as_a_map(demo: KnowledgeBase, tmp_path: Path) -> None:
    header = "http://example.org/demo-export.owl"
    target = export(demo, tmp_path / "demo.owl", "xml", graphs=[MAP_GRAPH],
                    knowrob_header=header)
    text = target.read_text()
    assert "package://knowrob_common/owl/knowrob.owl" in text
    again = KnowledgeBase(ontology=False)
    report = load_map(again, target)
    assert report.warnings == []
    assert report.imports == ["package://knowrob_common/owl/knowrob.owl"]
    assert isomorphic(again.map, demo.map)  # the header is dropped again on import
    demo_map = KNOWROB.SemanticEnvironmentMap_DemoHome
    assert map_root_objects(again, demo_map) == map_root_objects(demo, demo_map)


def test_real_map_literals_survive_turtle(tmp_path: Path) -> None:
    owl = DATA / "knowrob" / "ccrl2_semantic_map.owl"
    if not owl.is_file():
        pytest.skip(f"reference data not found at {DATA}")
    kb = open_kb([owl], ontology=False)
    graph = reparse(export(kb, tmp_path / "ccrl2.ttl", "turtle"), "turtle")
    assert set(graph) == set(kb.map)
    assert str(graph.value(KNOWROB.CounterTop205, KNOWROB.depthOfObject)) == "2.0500002"


def test_export_is_atomic(demo: KnowledgeBase, tmp_path: Path,
                          monkeypatch: pytest.MonkeyPatch) -> None:
    target = tmp_path / "demo.ttl"
    target.write_text("previous export")

    def broken_replace(*_: object) -> None:
        raise OSError("disk full")

    monkeypatch.setattr("homekb.kb.export.os.replace", broken_replace)
    with pytest.raises(OSError):
        export(demo, target, "turtle")
    assert target.read_text() == "previous export"
    assert [p.name for p in tmp_path.iterdir()] == ["demo.ttl"]


def test_bad_export_requests(demo: KnowledgeBase, tmp_path: Path) -> None:
    with pytest.raises(InputError, match="unknown export format 'json'"):
        export(demo, tmp_path / "x.json", "json")
    with pytest.raises(InputError, match="no such folder"):
        export(demo, tmp_path / "absent" / "x.ttl", "turtle")
    assert serialize(demo, "ttl") == serialize(demo, "turtle")
    assert URIRef("http://knowrob.org/kb/knowrob.owl#Drawer13").n3() in serialize(demo, "nt")
