"""Tests of KnowRob OWL map import: the real CCRL2 and IAI maps, KnowRob's fixtures, glitches."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from rdflib import OWL, RDF, RDFS, Graph, URIRef

from homekb.kb.errors import InputError
from homekb.kb.knowrob_map import (
    load_knowrob_map,
    load_knowrob_maps,
    parse_knowrob_map,
    trajectory_points,
)
from homekb.kb.maps import (
    environment_maps,
    load_map,
    load_maps,
    map_child_objects,
    map_root_objects,
    open_kb,
)
from homekb.kb.namespaces import DERIVED_GRAPH, HOMEKB, KNOWROB, ONTOLOGY_GRAPH
from homekb.kb.store import KnowledgeBase

DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data"
KNOWROB_DATA = DATA / "knowrob"
IAI_DATA = DATA / "iai_kitchen"
needs_data = pytest.mark.skipif(not KNOWROB_DATA.is_dir(),
                                reason=f"reference data not found at {DATA}")
MAP0 = URIRef("http://knowrob.org/kb/ias_semantic_map.owl#SemanticEnvironmentMap0")
CCRL2 = ["ccrl2_semantic_map.owl", "ccrl2_semantic_map_addons.owl",
         "ccrl2_semantic_map_objects.owl", "ccrl2_map_objects.owl"]


@pytest.fixture(scope="module")
def ccrl2() -> KnowledgeBase:
    if not KNOWROB_DATA.is_dir():
        pytest.skip(f"reference data not found at {DATA}")
    kb = KnowledgeBase()
    load_knowrob_map(kb, KNOWROB_DATA / "ccrl2_semantic_map.owl")
    return kb


@pytest.fixture(scope="module")
def ccrl2_all() -> KnowledgeBase:
    if not KNOWROB_DATA.is_dir():
        pytest.skip(f"reference data not found at {DATA}")
    kb = KnowledgeBase()
    load_knowrob_maps(kb, [KNOWROB_DATA / name for name in CCRL2])
    return kb


def warnings_about(kb: KnowledgeBase, text: str) -> list[str]:
    return [w for w in kb.warnings if text in w]


# ------------------------------------------------------------------ CCRL2 map
def test_ccrl2_has_23_root_objects(ccrl2: KnowledgeBase) -> None:
    assert environment_maps(ccrl2) == [MAP0]
    roots = map_root_objects(ccrl2, MAP0)
    assert len(roots) == 23
    assert KNOWROB.CounterTop205 in roots
    assert {KNOWROB.Dishwasher37, KNOWROB.Refrigerator67, KNOWROB.Oven19} <= set(roots)
    assert KNOWROB.Door40 not in roots  # a part, not a root


def test_ccrl2_counter_top_dimensions_and_label(ccrl2: KnowledgeBase) -> None:
    top = KNOWROB.CounterTop205
    assert float(ccrl2.value(top, KNOWROB.depthOfObject)) == pytest.approx(2.05, abs=1e-4)
    assert float(ccrl2.value(top, KNOWROB.widthOfObject)) == pytest.approx(0.575, abs=1e-4)
    assert float(ccrl2.value(top, KNOWROB.heightOfObject)) == pytest.approx(0.02, abs=1e-4)
    assert str(ccrl2.value(top, RDFS.label)) == "Counter"


def test_ccrl2_dishwasher_children(ccrl2: KnowledgeBase) -> None:
    children = map_child_objects(ccrl2, KNOWROB.Dishwasher37)
    assert {KNOWROB.Door40, KNOWROB.Handle145, KNOWROB.Hinge40} <= set(children)
    assert set(children) == {KNOWROB.Door40, KNOWROB.Handle145, KNOWROB.Hinge40}
    assert ccrl2.joint_limits(KNOWROB.Hinge40) == (0.0, 2.2)


def test_ccrl2_dishwasher_pose_is_its_latest_rotation_matrix(ccrl2: KnowledgeBase) -> None:
    # In the file, Dishwasher37 is perceived once: SemanticMapPerception92 at
    # timepoint_1331040457, located at RotationMatrix3D91 (a yaw of about 5 degrees).
    events = set(ccrl2.dataset.subjects(KNOWROB.objectActedOn, KNOWROB.Dishwasher37))
    assert events == {KNOWROB.SemanticMapPerception92}
    assert ccrl2.value(KNOWROB.SemanticMapPerception92, KNOWROB.eventOccursAt) == \
        KNOWROB.RotationMatrix3D91
    expected = np.array([[0.99607825, -0.08847681, 0.0, 1.1171718],
                         [0.08847681, 0.99607825, 0.0, 0.44037533],
                         [0.0, 0.0, 1.0, 0.4702375],
                         [0.0, 0.0, 0.0, 1.0]])
    assert np.allclose(ccrl2.pose(KNOWROB.Dishwasher37), expected, atol=1e-9)
    assert np.degrees(np.arctan2(expected[1, 0], expected[0, 0])) == pytest.approx(5.08, abs=0.01)


def test_latest_perception_wins_over_the_map() -> None:
    if not KNOWROB_DATA.is_dir():
        pytest.skip(f"reference data not found at {DATA}")
    kb = KnowledgeBase(ontology=False)
    load_knowrob_map(kb, KNOWROB_DATA / "ccrl2_semantic_map.owl")
    moved = np.eye(4)
    moved[:3, 3] = (1.5, 0.5, 0.47)
    kb.set_pose(KNOWROB.Dishwasher37, moved)
    assert np.allclose(kb.pose(KNOWROB.Dishwasher37), moved)
    assert (KNOWROB.RotationMatrix3D91, KNOWROB.m03, None) in kb.map  # history kept


def test_ccrl2_repeated_declarations_are_dropped_with_knowrob_owl() -> None:
    if not KNOWROB_DATA.is_dir():
        pytest.skip(f"reference data not found at {DATA}")
    kb = KnowledgeBase(knowrob_owl=KNOWROB_DATA / "knowrob.owl")
    report = load_knowrob_map(kb, KNOWROB_DATA / "ccrl2_semantic_map.owl")
    assert (KNOWROB.Drawer, RDF.type, OWL.Class) in kb.graph(ONTOLOGY_GRAPH)
    assert (KNOWROB.Drawer, RDF.type, OWL.Class) not in kb.map
    assert (KNOWROB.depthOfObject, RDF.type, OWL.DatatypeProperty) not in kb.map
    assert not [w for w in report.warnings if "not in the ontology" in w]
    assert report.imports == ["package://knowrob_common/owl/knowrob.owl"]
    assert report.warnings == []  # the knowrob.owl import resolves to the KB's ontology
    assert (None, OWL.imports, None) not in kb.map
    assert len(map_root_objects(kb, MAP0)) == 23


# ------------------------------------------------------ CCRL2 with addons, objects
def test_ccrl2_files_load_together_with_their_warnings(ccrl2_all: KnowledgeBase) -> None:
    stray = warnings_about(ccrl2_all, "ccrl2_semantic_map_addons.owl:318: stray <rdf:type>")
    assert len(stray) == 1
    renamed = warnings_about(ccrl2_all, "renamed")
    assert len(renamed) == 2
    assert all("ccrl2_semantic_map_objects.owl" in w for w in renamed)
    assert [s for s in ccrl2_all.sources if s.endswith(".owl")] == [
        str(KNOWROB_DATA / name) for name in CCRL2]


def test_reused_perception_names_keep_both_poses(ccrl2_all: KnowledgeBase) -> None:
    # SemanticMapPerception11 is Drawer7's in the map and a bottle's in the objects file.
    acted_on = set(ccrl2_all.map.objects(KNOWROB.SemanticMapPerception11, KNOWROB.objectActedOn))
    assert acted_on == {KNOWROB.Drawer7}
    assert len(set(ccrl2_all.map.objects(KNOWROB.SemanticMapPerception64,
                                         KNOWROB.eventOccursAt))) == 1
    bottle = ccrl2_all.pose(KNOWROB.DrinkingBottle_aLazy5)
    assert bottle[:3, 3] == pytest.approx([1.2057359, 1.7412556, 0.815785])
    assert ccrl2_all.pose(KNOWROB.Drawer13)[:3, 3] == pytest.approx(
        [1.1277804, 2.6304414, 0.816479])
    assert ccrl2_all.pose(KNOWROB.Cup_n8p9V6) is not None


def test_ccrl2_addons_trajectories_in_file_order(ccrl2_all: KnowledgeBase) -> None:
    trajectories = set(ccrl2_all.map.subjects(RDF.type, KNOWROB.ArmTrajectory))
    assert len(trajectories) == 11
    sizes = [len(trajectory_points(ccrl2_all, t)) for t in trajectories]
    assert min(sizes) >= 9 and max(sizes) <= 16
    trajectory = ccrl2_all.value(KNOWROB.Drawer13, KNOWROB.openingTrajectory)
    assert trajectory == KNOWROB.ArmTrajectory564
    points = trajectory_points(ccrl2_all, trajectory)
    assert points == [KNOWROB[f"Point3D{n}"] for n in range(150, 187, 3)]
    assert [int(ccrl2_all.value(p, HOMEKB.pointIndex)) for p in points] == list(range(13))
    assert all(ccrl2_all.pose(p) is not None for p in points)
    # insertion order (what KnowRob's findall returns) is the file's order too
    told = [c.object for c in ccrl2_all.changes.since(0)
            if c.added and c.subject == trajectory and c.predicate == KNOWROB.pointOnTrajectory]
    assert told == points


def test_ccrl2_objects_file_content(ccrl2_all: KnowledgeBase) -> None:
    milk = URIRef("http://knowrob.org/kb/ccrl2_map_objects.owl#milk1")
    assert (milk, RDF.type, KNOWROB["CowsMilk-Product"]) in ccrl2_all.map
    assert ccrl2_all.pose(milk) is not None
    buttermilk = URIRef("http://knowrob.org/kb/ccrl2_map_objects.owl#buttermilk1")
    assert ccrl2_all.pose(buttermilk) is not None


# ------------------------------------------------------------- other real files
@pytest.mark.skipif(not IAI_DATA.is_dir(), reason=f"reference data not found at {DATA}")
def test_iai_kitchen_room_owl() -> None:
    kb = open_kb([IAI_DATA / "room.owl"], ontology=False)
    assert len(set(kb.map.subjects(RDF.type, KNOWROB.Drawer))) == 15
    assert len(set(kb.map.subjects(RDF.type, KNOWROB.PrismaticJoint))) == 15
    assert len(set(kb.map.subjects(RDF.type, KNOWROB.HingedJoint))) == 3
    assert len(set(kb.map.subjects(RDF.type, KNOWROB.Cupboard))) == 3
    assert kb.pose(KNOWROB.drawer_sinkblock_upper)[:3, 3] == pytest.approx([1.4, 0.9, 0.75])
    # lights are posed by translation + quaternion; they get an equivalent matrix
    assert kb.pose(KNOWROB.Lightbulb_dfr0zuejssdfx)[:3, 3] == pytest.approx([0.2, -1.6, 2.5])
    assert warnings_about(kb, "knowrob:pose (translation and quaternion)")
    identical = warnings_about(kb, "identical poses")
    assert len(identical) == 1 and "drawer_fridge_upper_door" in identical[0]


@needs_data
def test_comp_spatial_fixture_with_misplaced_matrix_type() -> None:
    kb = open_kb([KNOWROB_DATA / "test_comp_spatial.owl"], ontology=False)
    test = "http://knowrob.org/kb/test_comp_spatial.owl#"
    assert kb.pose(URIRef(test + "cup1"))[:3, 3] == pytest.approx([1.25, 0.75, 1.05])
    assert kb.pose(URIRef(test + "cup2"))[:3, 3] == pytest.approx([1.0, 1.0, 1.05])
    assert kb.pose(URIRef(test + "cup3"))[:3, 3] == pytest.approx([1.0, 1.0, 0.5])
    assert kb.pose(URIRef(test + "cupboard1"))[:3, 3] == pytest.approx([1.0, 1.0, 0.5])
    matrix = URIRef(test + "RotMat3D_cup1")
    assert (matrix, RDF.type, KNOWROB.RotationMatrix3D) in kb.map
    assert (matrix, RDF.type, URIRef(test + "RotationMatrix3D")) not in kb.map
    assert len(warnings_about(kb, "retyped knowrob:RotationMatrix3D")) == 1


@needs_data
def test_knowrob_objects_fixture() -> None:
    kb = open_kb([KNOWROB_DATA / "test_knowrob_objects.owl"], ontology=False)
    test = "http://knowrob.org/kb/test_knowrob_objects.owl#"
    dishwasher = URIRef(test + "Dishwasher1")
    assert set(map_child_objects(kb, dishwasher)) == {URIRef(test + "Door1"),
                                                       URIRef(test + "Hinge1"),
                                                       URIRef(test + "Handle1")}
    assert kb.joint_limits(URIRef(test + "Hinge1")) == (0.0, 2.2)
    assert kb.pose(URIRef(test + "Cup1"))[:3, 3] == pytest.approx([1.1277804, 2.6304414, 0.816479])
    assert kb.pose(URIRef(test + "Cup2")) is None
    assert kb.warnings == []  # the hinge's zero size is a joint's, not a glitch


# ------------------------------------------------------------------ glitches
HEAD = """<?xml version="1.0"?>
<!DOCTYPE rdf:RDF [
    <!ENTITY knowrob "http://knowrob.org/kb/knowrob.owl#" >
    <!ENTITY xsd "http://www.w3.org/2001/XMLSchema#" >
]>
<rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#"
     xmlns:owl="http://www.w3.org/2002/07/owl#"
     xmlns:knowrob="http://knowrob.org/kb/knowrob.owl#"
     xml:base="http://example.org/glitches.owl">
    <owl:Ontology rdf:about="http://example.org/glitches.owl">
        <owl:imports rdf:resource="package://knowrob_common/owl/knowrob.owl"/>
        <owl:imports rdf:resource="package://other_pkg/owl/extra.owl"/>
    </owl:Ontology>
"""


def matrix_xml(name: str, x: float, entries: int = 16) -> str:
    values = [1, 0, 0, x, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
    cells = "".join(f'<knowrob:m{i // 4}{i % 4} rdf:datatype="&xsd;double">{v}'
                    f'</knowrob:m{i // 4}{i % 4}>' for i, v in enumerate(values[:entries]))
    return (f'<owl:NamedIndividual rdf:about="&knowrob;{name}">'
            f'<rdf:type rdf:resource="&knowrob;RotationMatrix3D"/>{cells}</owl:NamedIndividual>\n')


def perception_xml(name: str, obj: str, matrix: str, time: int) -> str:
    return (f'<owl:NamedIndividual rdf:about="&knowrob;{name}">'
            f'<rdf:type rdf:resource="&knowrob;SemanticMapPerception"/>'
            f'<knowrob:objectActedOn rdf:resource="&knowrob;{obj}"/>'
            f'<knowrob:eventOccursAt rdf:resource="&knowrob;{matrix}"/>'
            f'<knowrob:startTime rdf:resource="&knowrob;timepoint_{time}"/>'
            f'</owl:NamedIndividual>\n')


def box_xml(name: str, cls: str, depth: float, width: float = 0.5, height: float = 0.5) -> str:
    return (f'<owl:NamedIndividual rdf:about="&knowrob;{name}">'
            f'<rdf:type rdf:resource="&knowrob;{cls}"/>'
            f'<knowrob:depthOfObject rdf:datatype="&xsd;double">{depth}</knowrob:depthOfObject>'
            f'<knowrob:widthOfObject rdf:datatype="&xsd;double">{width}</knowrob:widthOfObject>'
            f'<knowrob:heightOfObject rdf:datatype="&xsd;double">{height}</knowrob:heightOfObject>'
            f'</owl:NamedIndividual>\n')


def test_real_data_glitches_are_warnings_not_crashes(tmp_path: Path) -> None:
    body = (box_xml("Door1", "Door", 0.0)                      # a door of depth 0
            + box_xml("Cup1", "Cup", 0.1) + box_xml("Cup2", "Cup", 0.1)
            + matrix_xml("M1", 1.0) + matrix_xml("M2", 1.0)     # identical poses
            + perception_xml("P1", "Cup1", "M1", 100) + perception_xml("P2", "Cup2", "M2", 100)
            + matrix_xml("M3", 7.0, entries=10)                 # missing entries, but latest
            + perception_xml("P3", "Cup1", "M3", 200)
            + box_xml("Cup1", "Cup", 0.1)                       # a duplicated block
            + box_xml("O'Brien", "Cup", 0.1)                    # a name with a quote
            + '<rdf:type rdf:resource="&knowrob;Cup"/>\n'        # a stray element
            + "</rdf:RDF>\n")
    path = tmp_path / "glitches.owl"
    path.write_text(HEAD + body)
    kb = KnowledgeBase(ontology=False)
    report = load_knowrob_map(kb, path)
    text = "\n".join(report.warnings)
    assert "knowrob:Door1 has depth 0" in text
    assert "knowrob:Cup1, knowrob:Cup2 have identical poses" in text
    assert "matrix knowrob:M3 (pose of knowrob:Cup1) lacks m22, m23" in text
    assert "knowrob:Cup1 is described again" in text
    assert "O'Brien" in text and "quote" in text
    assert "stray <rdf:type>" in text
    assert "package://other_pkg/owl/extra.owl not loaded" in text
    assert "knowrob_common" not in text  # the KnowRob import resolves to the ontology
    assert all(w.startswith(f"{path}:") for w in report.warnings)
    stray_line = (HEAD + body).splitlines().index('<rdf:type rdf:resource="&knowrob;Cup"/>') + 1
    assert f"{path}:{stray_line}: stray" in text
    # the incomplete, later matrix is ignored for Cup1's pose
    assert kb.pose(KNOWROB.Cup1)[:3, 3].tolist() == [1.0, 0.0, 0.0]
    assert (URIRef("http://knowrob.org/kb/knowrob.owl#O'Brien"), RDF.type, KNOWROB.Cup) in kb.map
    assert kb.warnings == report.warnings


def test_unknown_class_is_reported_with_close_matches(tmp_path: Path) -> None:
    kb = KnowledgeBase(ontology=False)
    kb.add_triples([(KNOWROB.Cup, RDF.type, OWL.Class),
                    (KNOWROB.Cupboard, RDF.type, OWL.Class)], ONTOLOGY_GRAPH)
    path = tmp_path / "typo.owl"
    path.write_text(HEAD + box_xml("Cup1", "Cupp", 0.1) + box_xml("Cup2", "Cup", 0.1)
                    + "</rdf:RDF>\n")
    report = load_knowrob_map(kb, path)
    [warning] = [w for w in report.warnings if "not in the ontology" in w]
    assert "class knowrob:Cupp" in warning and "did you mean: Cup" in warning
    assert (KNOWROB.Cup1, RDF.type, KNOWROB.Cupp) in kb.map


def test_later_file_wins_for_a_changed_size(tmp_path: Path) -> None:
    first, second = tmp_path / "a.owl", tmp_path / "b.owl"
    first.write_text(HEAD + box_xml("Box1", "Cupboard", 1.0) + "</rdf:RDF>\n")
    second.write_text(HEAD + box_xml("Box1", "Cupboard", 2.0) + "</rdf:RDF>\n")
    kb = KnowledgeBase(ontology=False)
    load_knowrob_maps(kb, [first, second])
    assert [float(v) for v in kb.map.objects(KNOWROB.Box1, KNOWROB.depthOfObject)] == [2.0]
    assert any("depthOfObject of knowrob:Box1 changes from 1.0 to 2.0" in w for w in kb.warnings)


def test_turtle_maps_load_with_the_same_checks(tmp_path: Path) -> None:
    path = tmp_path / "map.ttl"
    path.write_text("@prefix knowrob: <http://knowrob.org/kb/knowrob.owl#> .\n"
                    "knowrob:Door1 a knowrob:Door ; knowrob:depthOfObject 0.0 .\n")
    kb = KnowledgeBase(ontology=False)
    report = load_knowrob_map(kb, path)
    assert report.kind == "turtle"
    assert (KNOWROB.Door1, RDF.type, KNOWROB.Door) in kb.map
    assert any("Door1 has depth 0" in w for w in report.warnings)


# ------------------------------------------------------------------ bad input
def snapshot(kb: KnowledgeBase) -> tuple[int, set, int, int]:
    return len(kb), set(kb.dataset.quads()), len(kb.sources), len(kb.warnings)


def test_malformed_xml_names_file_and_line_and_leaves_kb_unchanged(tmp_path: Path) -> None:
    kb = KnowledgeBase()
    good = tmp_path / "good.owl"
    good.write_text(HEAD + box_xml("Cup1", "Cup", 0.1) + "</rdf:RDF>\n")
    load_knowrob_map(kb, good)
    before = snapshot(kb)
    broken = tmp_path / "broken.owl"
    broken.write_text(HEAD + box_xml("Cup2", "Cup", 0.1)
                      + '<owl:NamedIndividual rdf:about="&knowrob;Cup3">\n'
                      + "  <knowrob:depthOfObject>0.1</knowrob:widthOfObject>\n"
                      + "</rdf:RDF>\n")
    with pytest.raises(InputError) as caught:
        load_knowrob_map(kb, broken)
    error = caught.value
    assert error.source == str(broken)
    assert error.line == len(HEAD.splitlines()) + 3
    assert str(error).startswith(f"{broken}:{error.line}:")
    assert "mismatched tag" in str(error)
    assert snapshot(kb) == before


def test_invalid_rdf_in_well_formed_xml_names_the_line(tmp_path: Path) -> None:
    path = tmp_path / "invalid.owl"
    path.write_text(HEAD + '<owl:NamedIndividual rdf:about="&knowrob;Cup1">\n'
                    + '  <knowrob:widthOfObject rdf:resource="&knowrob;X" rdf:parseType="Literal">'
                    + "<b/></knowrob:widthOfObject>\n</owl:NamedIndividual>\n</rdf:RDF>\n")
    kb = KnowledgeBase(ontology=False)
    with pytest.raises(InputError) as caught:
        load_knowrob_map(kb, path)
    assert caught.value.source == str(path) and caught.value.line is not None
    assert len(kb) == 0


def test_a_failing_file_in_a_batch_leaves_the_kb_unchanged(tmp_path: Path) -> None:
    kb = KnowledgeBase()
    before = snapshot(kb)
    good = tmp_path / "good.owl"
    good.write_text(HEAD + box_xml("Cup1", "Cup", 0.1) + "</rdf:RDF>\n")
    bad = tmp_path / "bad.owl"
    bad.write_text(HEAD + "<unclosed>\n</rdf:RDF>\n")
    with pytest.raises(InputError, match="bad.owl:"):
        load_knowrob_maps(kb, [good, bad])
    assert snapshot(kb) == before


def test_malformed_turtle_names_the_line(tmp_path: Path) -> None:
    path = tmp_path / "bad.ttl"
    path.write_text("@prefix knowrob: <http://knowrob.org/kb/knowrob.owl#> .\n"
                    "knowrob:Cup1 a knowrob:Cup .\n"
                    "knowrob:Cup2 a .\n")
    kb = KnowledgeBase(ontology=False)
    with pytest.raises(InputError) as caught:
        load_knowrob_map(kb, path)
    assert (caught.value.source, caught.value.line) == (str(path), 3)
    assert len(kb) == 0


def test_missing_file(tmp_path: Path) -> None:
    kb = KnowledgeBase(ontology=False)
    with pytest.raises(InputError, match="no such file") as caught:
        load_knowrob_map(kb, tmp_path / "absent.owl")
    assert caught.value.source == str(tmp_path / "absent.owl")


def test_parse_without_loading(tmp_path: Path) -> None:
    path = tmp_path / "one.owl"
    path.write_text(HEAD + box_xml("Cup1", "Cup", 0.1) + "</rdf:RDF>\n")
    kb = KnowledgeBase(ontology=False)
    triples, report = parse_knowrob_map(kb, path)
    assert (KNOWROB.Cup1, RDF.type, KNOWROB.Cup) in triples and len(kb) == 0
    graph = Graph()
    for triple in triples:
        graph.add(triple)
    assert float(graph.value(KNOWROB.Cup1, KNOWROB.depthOfObject)) == 0.1
    assert report.imports[0] == "package://knowrob_common/owl/knowrob.owl"


# ------------------------------------------------------------------ map specs
def test_map_specs_dispatch_and_report_bad_ones(tmp_path: Path) -> None:
    kb = KnowledgeBase(ontology=False)
    with pytest.raises(InputError, match="unknown built-in map 'dmeo'; built-in maps: demo, small"):
        load_map(kb, "dmeo")
    with pytest.raises(InputError, match="no such file") as caught:
        load_map(kb, str(tmp_path / "absent.owl"))
    assert caught.value.source == str(tmp_path / "absent.owl")
    odd = tmp_path / "map.json"
    odd.write_text("{}")
    with pytest.raises(InputError, match="unknown map format '.json'"):
        load_map(kb, odd)
    assert len(kb) == 0 and kb.sources == []
    assert load_map(kb, "small").kind == "home"
    assert kb.sources == [str(Path(kb.sources[0]))] and kb.sources[0].endswith("small.yaml")


def test_load_maps_is_all_or_nothing(tmp_path: Path) -> None:
    kb = KnowledgeBase(ontology=False)
    with pytest.raises(InputError, match="absent.owl: no such file"):
        load_maps(kb, ["demo", str(tmp_path / "absent.owl")])
    assert len(kb) == 0 and kb.sources == [] and kb.warnings == []


def test_saved_kb_reopens_or_merges(tmp_path: Path) -> None:
    kb = open_kb(["small"], ontology=False)
    kb.tell(KNOWROB.Anything, RDF.type, KNOWROB.Cup, DERIVED_GRAPH)
    saved = kb.save(tmp_path / "small.trig")
    exact = open_kb([saved])
    assert set(exact.map) == set(kb.map) and set(exact.derived) == set(kb.derived)
    merged = open_kb(["demo", str(saved)], ontology=False)
    assert len(merged.map) == len(kb.map) + len(open_kb(["demo"], ontology=False).map)
    assert (KNOWROB.Anything, RDF.type, KNOWROB.Cup) in merged.derived
    assert len(environment_maps(merged)) == 2
    assert merged.sources[-1] == str(saved)


def test_open_kb_with_knowrob_owl_records_it() -> None:
    owl = KNOWROB_DATA / "knowrob.owl"
    if not owl.is_file():
        pytest.skip(f"reference data not found at {DATA}")
    kb = open_kb([KNOWROB_DATA / "test_knowrob_objects.owl"], knowrob_owl=owl)
    assert kb.sources == [str(owl), str(KNOWROB_DATA / "test_knowrob_objects.owl")]
    assert (KNOWROB.Dishwasher, RDF.type, OWL.Class) in kb.ontology


def test_an_xml_file_that_is_not_rdf(tmp_path: Path) -> None:
    path = tmp_path / "robot.owl"
    path.write_text('<?xml version="1.0"?>\n<robot name="kitchen">\n  <link name="a"/>\n</robot>\n')
    kb = KnowledgeBase(ontology=False)
    with pytest.raises(InputError, match="root element is <robot>, not <rdf:RDF>") as caught:
        load_knowrob_map(kb, path)
    assert (caught.value.source, caught.value.line) == (str(path), 2)
