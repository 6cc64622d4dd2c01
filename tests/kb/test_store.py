"""Tests of the KB store: save/reopen, transactions, poses (latest wins), joint limits."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from rdflib import RDF, XSD, BNode, Graph, Literal, URIRef
from rdflib.compare import isomorphic

from homekb.kb.errors import InputError
from homekb.kb.homefile import HOMES_DIR, load_home
from homekb.kb.knowrob_map import load_knowrob_maps
from homekb.kb.namespaces import (
    DERIVED_GRAPH,
    HOMEKB,
    KNOWROB,
    MAP_GRAPH,
    MATRIX_PROPERTIES,
    ONTOLOGY_GRAPH,
)
from homekb.kb.store import KnowledgeBase

DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data"
KNOWROB_DATA = DATA / "knowrob"
needs_data = pytest.mark.skipif(not KNOWROB_DATA.is_dir(),
                                reason=f"reference data not found at {DATA}")
GRAPHS = (ONTOLOGY_GRAPH, MAP_GRAPH, DERIVED_GRAPH)


def demo_kb() -> KnowledgeBase:
    kb = KnowledgeBase(ontology=False)
    load_home(kb, HOMES_DIR / "demo.yaml")
    return kb


def perceive(kb: KnowledgeBase, obj: URIRef, name: str, when: float | None,
             xyz: tuple[float, float, float], entries: int = 16) -> None:
    """Add a perception of ``obj`` at ``xyz`` (with only the first ``entries`` matrix entries)."""
    event, matrix = KNOWROB[f"Event_{name}"], KNOWROB[f"Matrix_{name}"]
    pose = np.eye(4)
    pose[:3, 3] = xyz
    kb.tell(event, RDF.type, KNOWROB.SemanticMapPerception)
    kb.tell(event, KNOWROB.objectActedOn, obj)
    kb.tell(event, KNOWROB.eventOccursAt, matrix)
    if when is not None:
        kb.tell(event, KNOWROB.startTime, KNOWROB[f"timepoint_{int(when)}"])
    for prop, value in list(zip(MATRIX_PROPERTIES, pose.ravel(), strict=True))[:entries]:
        kb.tell(matrix, prop, Literal(float(value), datatype=XSD.double))


# ------------------------------------------------------------------ save/open
def ground(graph: Graph) -> set:
    """The triples without blank nodes (those compare equal across a parse)."""
    return {t for t in graph if not any(isinstance(n, BNode) for n in t)}


def assert_same(kb: KnowledgeBase, reopened: KnowledgeBase) -> None:
    for name in GRAPHS:
        assert len(kb.graph(name)) == len(reopened.graph(name)), name
        assert isomorphic(kb.graph(name), reopened.graph(name)), name
        assert ground(kb.graph(name)) == ground(reopened.graph(name)), name  # same literals


def test_save_reopen_demo_identical_per_named_graph(tmp_path: Path) -> None:
    kb = KnowledgeBase()  # with homekb's ontology, so all three graphs are exercised
    kb.add_triples(demo_kb().map)
    assert len(kb.ontology) > 0 and len(kb.map) > 2000
    kb.tell(KNOWROB.Cup67, KNOWROB["in-ContGeneric"], KNOWROB.Drawer13, DERIVED_GRAPH)
    kb.tell(KNOWROB.Cup67, RDF.type, KNOWROB.Cup, ONTOLOGY_GRAPH)
    saved = kb.save(tmp_path / "demo.trig")
    reopened = KnowledgeBase.open(saved)
    assert_same(kb, reopened)
    assert reopened.sources == [str(saved)]
    assert np.allclose(reopened.pose(KNOWROB.Cup67), kb.pose(KNOWROB.Cup67))


@needs_data
def test_save_reopen_real_map_keeps_every_digit(tmp_path: Path) -> None:
    """rdflib's TriG writer rounds doubles to 7 digits; the KB must not (0.57500005)."""
    kb = KnowledgeBase()
    load_knowrob_maps(kb, [KNOWROB_DATA / "ccrl2_semantic_map.owl",
                           KNOWROB_DATA / "ccrl2_semantic_map_addons.owl"])
    reopened = KnowledgeBase.open(kb.save(tmp_path / "ccrl2.trig"))
    assert_same(kb, reopened)
    width = reopened.value(KNOWROB.CounterTop205, KNOWROB.widthOfObject)
    assert str(width) == "0.57500005"
    assert np.array_equal(reopened.pose(KNOWROB.Dishwasher37), kb.pose(KNOWROB.Dishwasher37))


def test_save_is_atomic_and_leaves_no_temp_file(tmp_path: Path,
                                                monkeypatch: pytest.MonkeyPatch) -> None:
    kb = demo_kb()
    target = tmp_path / "kb.trig"
    target.write_text("old contents")

    def broken_replace(*_: object) -> None:
        raise OSError("disk full")

    monkeypatch.setattr("homekb.kb.export.os.replace", broken_replace)
    with pytest.raises(OSError):
        kb.save(target)
    assert target.read_text() == "old contents"
    assert [p.name for p in tmp_path.iterdir()] == ["kb.trig"]


def test_open_missing_or_broken_file(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="no such file"):
        KnowledgeBase.open(tmp_path / "absent.trig")
    broken = tmp_path / "broken.trig"
    broken.write_text("<http://a> { <http://b> ")
    with pytest.raises(InputError, match="broken.trig"):
        KnowledgeBase.open(broken)


# --------------------------------------------------------------- transactions
def test_transaction_rolls_back_every_change() -> None:
    kb = demo_kb()
    mirror = {(s, p, o, MAP_GRAPH) for s, p, o in kb.map}

    def follow(change: object) -> None:
        key = (change.subject, change.predicate, change.object, change.graph)  # type: ignore[attr-defined]
        if change.added:  # type: ignore[attr-defined]
            mirror.add(key)
        else:
            mirror.discard(key)

    kb.subscribe(follow)
    before_len, before = len(kb), set(kb.map)
    with pytest.raises(RuntimeError, match="boom"):
        with kb.transaction():
            kb.tell(KNOWROB.Cup999, RDF.type, KNOWROB.Cup)
            kb.forget(KNOWROB.Cup67, None, None)
            kb.set_pose(KNOWROB.Cup81, np.array([1.0, 1.0, 1.0]))
            kb.set_joint_value(KNOWROB.Slider17, 0.3)
            raise RuntimeError("boom")
    assert len(kb) == before_len
    assert set(kb.map) == before
    assert mirror == {(s, p, o, MAP_GRAPH) for s, p, o in kb.map}
    assert kb.joint_value(KNOWROB.Slider17) == 0.0


def test_transaction_commits_without_error() -> None:
    kb = KnowledgeBase(ontology=False)
    with kb.transaction():
        kb.tell(KNOWROB.Cup1, RDF.type, KNOWROB.Cup)
    assert (KNOWROB.Cup1, RDF.type, KNOWROB.Cup) in kb.map
    assert len(kb.changes) == 1


# ----------------------------------------------------------------------- poses
def test_pose_is_the_latest_perception() -> None:
    kb = KnowledgeBase(ontology=False)
    cup = KNOWROB.CupA
    perceive(kb, cup, "early", 100, (1.0, 0.0, 0.0))
    perceive(kb, cup, "late", 300, (3.0, 0.0, 0.0))
    perceive(kb, cup, "middle", 200, (2.0, 0.0, 0.0))
    assert kb.pose(cup)[:3, 3].tolist() == [3.0, 0.0, 0.0]
    perceive(kb, cup, "untimed", None, (9.0, 0.0, 0.0))
    assert kb.pose(cup)[:3, 3].tolist() == [3.0, 0.0, 0.0]
    assert kb.pose(KNOWROB.Nothing) is None


def test_pose_skips_a_matrix_with_missing_entries() -> None:
    kb = KnowledgeBase(ontology=False)
    cup = KNOWROB.CupB
    perceive(kb, cup, "complete", 100, (1.0, 2.0, 3.0))
    perceive(kb, cup, "partial", 200, (5.0, 5.0, 5.0), entries=12)
    assert kb.pose(cup)[:3, 3].tolist() == [1.0, 2.0, 3.0]


def test_pose_is_deterministic_with_two_places_for_one_event() -> None:
    kb = KnowledgeBase(ontology=False)
    cup = KNOWROB.CupC
    perceive(kb, cup, "a", 100, (1.0, 0.0, 0.0))
    perceive(kb, KNOWROB.Other, "b", 100, (2.0, 0.0, 0.0))
    kb.tell(KNOWROB.Event_a, KNOWROB.eventOccursAt, KNOWROB.Matrix_b)
    answers = {tuple(kb.pose(cup)[:3, 3]) for _ in range(5)}
    assert answers == {(2.0, 0.0, 0.0)}  # ties broken by matrix IRI: Matrix_b > Matrix_a


def test_set_pose_latest_wins_and_rewrites_its_own_event() -> None:
    kb = demo_kb()
    cup = KNOWROB.Cup81
    events_before = set(kb.dataset.subjects(KNOWROB.objectActedOn, cup))
    target = np.eye(4)
    target[:3, 3] = (2.2, 1.5, 0.80)
    kb.set_pose(cup, target)
    assert np.allclose(kb.pose(cup), target)
    kb.set_pose(cup, np.array([2.3, 1.4, 0.80]))
    assert np.allclose(kb.pose(cup)[:3, 3], (2.3, 1.4, 0.80))
    assert set(kb.dataset.subjects(KNOWROB.objectActedOn, cup)) == events_before
    assert len(list(kb.dataset.objects(KNOWROB.Cup81_HomekbPerception, KNOWROB.startTime))) == 1
    with pytest.raises(InputError, match="finite 4x4"):
        kb.set_pose(cup, np.full((4, 4), np.nan))


# ---------------------------------------------------------------------- joints
def test_set_joint_value_checks_limits() -> None:
    kb = demo_kb()
    assert kb.joint_limits(KNOWROB.Slider17) == (0.0, 0.48)
    assert kb.joint_value(KNOWROB.Slider17) == 0.0
    kb.set_joint_value(KNOWROB.Slider17, 0.48)
    assert kb.joint_value(KNOWROB.Slider17) == 0.48
    assert len(list(kb.map.objects(KNOWROB.Slider17, HOMEKB.jointValue))) == 1
    with pytest.raises(InputError, match="outside its limits"):
        kb.set_joint_value(KNOWROB.Slider17, 0.5)
    with pytest.raises(InputError, match="outside its limits"):
        kb.set_joint_value(KNOWROB.Hinge22, -0.1)
    with pytest.raises(InputError, match="unknown joint"):
        kb.set_joint_value(KNOWROB.NoSuchJoint, 0.1)
    assert kb.joint_value(KNOWROB.Slider17) == 0.48


def told_points(kb: KnowledgeBase, trajectory: URIRef) -> list:
    return [c.object for c in kb.changes.since(0)
            if c.added and c.subject == trajectory and c.predicate == KNOWROB.pointOnTrajectory]


def test_reopened_kb_tells_trajectory_points_in_order(tmp_path: Path) -> None:
    """The Prolog mirror answers in told order, so a reopened KB must tell points in order."""
    kb = demo_kb()
    reopened = KnowledgeBase.open(kb.save(tmp_path / "demo.trig"))
    for trajectory in (KNOWROB.ArmTrajectory1, KNOWROB.ArmTrajectory24):
        assert told_points(reopened, trajectory) == told_points(kb, trajectory)
        assert len(told_points(kb, trajectory)) >= 7
    if KNOWROB_DATA.is_dir():
        real = KnowledgeBase(ontology=False)
        load_knowrob_maps(real, [KNOWROB_DATA / "ccrl2_semantic_map.owl",
                                 KNOWROB_DATA / "ccrl2_semantic_map_addons.owl"])
        again = KnowledgeBase.open(real.save(tmp_path / "ccrl2.trig"))
        for trajectory in set(real.map.subjects(RDF.type, KNOWROB.ArmTrajectory)):
            assert told_points(again, trajectory) == told_points(real, trajectory)
