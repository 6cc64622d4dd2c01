"""Scene graph, environment graph and scene-graph updates from observations.

Association: noisy detections are matched to the right instances and fused by the
Kalman filter of section 4 (identity models, Q = 0.3 I, R = 0.5 I), a detection far
from every instance becomes a new one, objects expected where the robot looked are
recorded as not seen, and SPARQL, Prolog and the computed relations see every change.
"""

from __future__ import annotations

import numpy as np
import pytest
from rdflib import RDF, URIRef

from homekb.kb import sparql
from homekb.kb.computables import ON
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import HOMEKB, KNOWROB
from homekb.kb.observe import (
    MEASUREMENT_NOISE,
    PROCESS_NOISE,
    Detection,
    apply_detections,
    associate,
    not_seen,
)
from homekb.kb.scene_graph import environment_graph, kmeans_rooms, scene_graph


@pytest.fixture()
def demo():
    return open_kb(["demo"])


def test_scene_graph_has_rooms_landmarks_parts_and_containment(demo):
    sg = scene_graph(demo)
    g = sg.graph
    assert set(sg.rooms()) == {KNOWROB.Kitchen1, KNOWROB.LivingRoom1}
    assert KNOWROB.Drawer13 in sg.landmarks() and KNOWROB.Cup67 in sg.objects()
    assert g.nodes[KNOWROB.Drawer13]["container"] and not g.nodes[KNOWROB.Sofa110]["container"]
    assert g.edges[KNOWROB.Cup67, KNOWROB.Drawer13]["relation"] == "in"
    assert g.edges[KNOWROB.Cup81, KNOWROB.CounterTop80]["relation"] == "on"
    assert g.edges[KNOWROB.Door16, KNOWROB.Drawer13]["relation"] == "partOf"
    assert g.edges[KNOWROB.Sofa110, KNOWROB.LivingRoom1]["relation"] == "inRoom"
    assert g.nodes[KNOWROB.Door16]["kind"] == "part"
    assert sg.landmark_of(KNOWROB.Cup67) == KNOWROB.Drawer13
    assert set(sg.instances_of(KNOWROB.Cup)) >= {KNOWROB.Cup67, KNOWROB.Cup81}


def test_scene_graph_follows_the_kb(demo):
    sg = scene_graph(demo)
    assert sg.landmark_of(KNOWROB.Cup81) == KNOWROB.CounterTop80
    pose = demo.pose(KNOWROB.Cup81)
    pose[:3, 3] = demo.pose(KNOWROB.Book111)[:3, 3] + np.array([0.3, 0.0, 0.02])  # on the sofa
    demo.set_pose(KNOWROB.Cup81, pose)
    assert sg.landmark_of(KNOWROB.Cup81) == KNOWROB.Sofa110
    assert sg.graph.edges[KNOWROB.Cup81, KNOWROB.Sofa110]["relation"] == "on"


def test_environment_graph_rooms_and_near_edges(demo):
    env = environment_graph(demo)
    assert not env.inferred_rooms
    assert env.room_of(KNOWROB.Sofa110) == KNOWROB.LivingRoom1
    assert env.room_of(KNOWROB.Drawer13) == KNOWROB.Kitchen1
    assert KNOWROB.Shelf115 in env.landmarks_in(KNOWROB.LivingRoom1)
    near = env.near(KNOWROB.Drawer50)
    assert near[KNOWROB.Drawer57] == pytest.approx(0.0, abs=1e-9)  # one column
    assert KNOWROB.Sofa110 not in near  # 5 m away
    sofa, table = env.position(KNOWROB.Sofa110), env.position(KNOWROB.CoffeeTable112)
    assert env.near(KNOWROB.Sofa110)[KNOWROB.CoffeeTable112] == pytest.approx(
        np.hypot(sofa[0] - table[0], sofa[1] - table[1]))
    # without rooms in the map: k-means on the landmarks finds the kitchen / living split
    forced = environment_graph(demo, rooms_k=2)
    assert forced.inferred_rooms
    assert forced.room_of(KNOWROB.Sofa110) == forced.room_of(KNOWROB.Shelf115)
    assert forced.room_of(KNOWROB.Sofa110) != forced.room_of(KNOWROB.Drawer13)


def test_kmeans_rooms_chooses_the_number_of_rooms():
    rng = np.random.default_rng(3)
    points = np.vstack([rng.normal((0, 0), 0.5, (8, 2)), rng.normal((8, 0), 0.5, (8, 2)),
                        rng.normal((4, 7), 0.5, (8, 2))])
    labels = kmeans_rooms(points)
    assert len(set(labels)) == 3
    assert len(set(labels[:8])) == len(set(labels[8:16])) == len(set(labels[16:])) == 1
    assert set(kmeans_rooms(rng.normal((0, 0), 0.3, (10, 2)))) == {0}  # one blob: one room


def test_hungarian_association_with_a_gate():
    known = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [5.0, 5.0, 0.0]])
    detected = np.array([[0.9, 0.1, 0.0], [0.1, -0.1, 0.0], [9.0, 9.0, 0.0]])
    pairs = associate(known, detected, gate=1.0)
    assert [(d, k) for d, k, _ in pairs] == [(0, 1), (1, 0)]
    # the gate: nothing within 1 m of the third detection
    assert all(d != 2 for d, _, _ in pairs)
    # classes: a detection may only match an allowed instance
    allowed = np.array([[False, False, True], [True, True, True], [True, True, True]])
    assert [(d, k) for d, k, _ in associate(known, detected, allowed, gate=1.0)] == [(1, 0)]


def test_noisy_detections_update_the_right_objects_and_a_far_one_is_new(demo):
    cup81, fork83, cup114 = KNOWROB.Cup81, KNOWROB.DinnerFork83, KNOWROB.Cup114
    before = {o: demo.pose(o)[:3, 3].copy() for o in (cup81, fork83, cup114)}
    noise = {cup81: (0.12, -0.05, 0.0), fork83: (-0.04, 0.08, 0.0), cup114: (0.0, 0.15, 0.01)}
    sofa_top = demo.pose(KNOWROB.Sofa110)[2, 3] + 0.225
    detections = [Detection(KNOWROB.Cup, tuple(before[cup114] + noise[cup114])),
                  Detection(KNOWROB.DinnerFork, tuple(before[fork83] + noise[fork83])),
                  Detection(KNOWROB.Cup, (6.9, 3.55, sofa_top + 0.05), (0.08, 0.08, 0.1)),
                  Detection(KNOWROB.Cup, tuple(before[cup81] + noise[cup81]))]
    report = apply_detections(demo, detections, observed=[KNOWROB.KitchenTable100])
    matched = {URIRef(m["object"]): m["detection"] for m in report.matched}
    assert matched == {cup114: 0, fork83: 1, cup81: 3}
    gain = (MEASUREMENT_NOISE + PROCESS_NOISE) / (MEASUREMENT_NOISE + PROCESS_NOISE
                                                  + MEASUREMENT_NOISE)
    for obj, offset in noise.items():
        fused = demo.pose(obj)[:3, 3]
        assert fused == pytest.approx(before[obj] + gain * np.asarray(offset), abs=1e-9)
    variance = (1 - gain) * (MEASUREMENT_NOISE + PROCESS_NOISE)
    assert all(m["variance"] == pytest.approx(variance, abs=1e-6) for m in report.matched)
    # the far cup is new, and the computables, SPARQL and Prolog see it on the sofa
    assert len(report.created) == 1
    new = URIRef(report.created[0]["object"])
    assert (new, RDF.type, KNOWROB.Cup) in demo.map
    assert demo.value(new, HOMEKB.inRoom) == KNOWROB.LivingRoom1
    demo.refresh()
    assert (new, ON, KNOWROB.Sofa110) in demo.derived
    rows = sparql.select(demo, "SELECT ?s WHERE { ?x knowrob:on-Physical ?s }", {"x": new})
    assert [r.s for r in rows] == [KNOWROB.Sofa110]
    from homekb.kb.prolog import prolog_query

    answer = prolog_query(demo, "rdf_triple(knowrob:'on-Physical', X, knowrob:'Sofa110')")
    assert any(str(new).endswith(str(a["X"]).split(":")[-1]) for a in answer)
    assert scene_graph(demo).landmark_of(new) == KNOWROB.Sofa110
    # the kitchen table was looked at: milk and plate expected there, not seen
    missing = {URIRef(m["object"]) for m in report.missing}
    assert missing == {KNOWROB["CowsMilk-Product101"], KNOWROB.DinnerPlate102}
    assert not_seen(demo, KNOWROB.DinnerPlate102) == [KNOWROB.KitchenTable100]
    # a second sighting: the covariance grew by Q since, and the not-seen record goes
    plate = demo.pose(KNOWROB.DinnerPlate102)[:3, 3]
    second = apply_detections(demo, [Detection(KNOWROB.DinnerPlate, tuple(plate))])
    assert second.matched[0]["object"] == str(KNOWROB.DinnerPlate102)
    assert not_seen(demo, KNOWROB.DinnerPlate102) == []
    p = MEASUREMENT_NOISE + 2 * PROCESS_NOISE  # never updated before: two steps of Q
    assert second.matched[0]["variance"] == pytest.approx(p * MEASUREMENT_NOISE
                                                          / (p + MEASUREMENT_NOISE), abs=1e-6)


def test_a_failed_batch_changes_nothing(demo):
    size = len(demo.map)
    from homekb.kb.errors import InputError

    with pytest.raises(InputError):
        apply_detections(demo, [Detection(KNOWROB.Cup, (1.0, 1.0, float("nan")))])
    assert len(demo.map) == size
