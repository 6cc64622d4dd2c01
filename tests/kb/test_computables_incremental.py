"""Incrementally maintained relations equal a full recomputation (property test)."""

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from rdflib import RDF, XSD, Literal

from homekb.kb.computables import IN, ON, TOPOLOGICAL, SpatialRelations, relations_of
from homekb.kb.namespaces import KNOWROB, ONTOLOGY_GRAPH
from homekb.kb.spatial import rotation_z, translation
from homekb.kb.store import KnowledgeBase

SIZES = (KNOWROB.depthOfObject, KNOWROB.widthOfObject, KNOWROB.heightOfObject)


def add_object(kb, name, kind, pose, size):
    obj = KNOWROB[name]
    kb.tell(obj, RDF.type, kind)
    for prop, value in zip(SIZES, size, strict=True):
        kb.tell(obj, prop, Literal(float(value), datatype=XSD.double))
    kb.set_pose(obj, pose)
    return obj


def derived(kb):
    return {t for p in TOPOLOGICAL for t in kb.derived.triples((None, p, None))}


def fresh_relations(kb):
    """What a from-scratch computation over the same asserted facts gives."""
    other = KnowledgeBase(ontology=False)
    other.add_triples(kb.ontology, ONTOLOGY_GRAPH)
    other.add_triples(kb.map)
    SpatialRelations(other).refresh()
    return derived(other)


coordinate = st.floats(min_value=0.0, max_value=2.0, allow_nan=False)
move = st.tuples(st.integers(0, 7), coordinate, coordinate, st.floats(0.0, 1.2),
                 st.sampled_from([0.0, 0.3, 0.785]))


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(move, min_size=1, max_size=12), st.integers(1, 4))
def test_incremental_equals_full_recomputation(moves, refresh_every):
    kb = KnowledgeBase(ontology=False)
    add_object(kb, "Box0", KNOWROB.Container, translation(0.5, 0.5, 0.4), (1.0, 1.0, 0.8))
    add_object(kb, "Box1", KNOWROB.Container, translation(1.5, 1.5, 0.3), (0.6, 0.6, 0.6))
    objects = [add_object(kb, f"Thing{k}", KNOWROB.Cup, translation(0.5, 0.5, 0.85),
                          (0.1, 0.1, 0.1)) for k in range(6)]
    everything = [KNOWROB.Box0, KNOWROB.Box1, *objects]
    relations = relations_of(kb)
    kb.refresh()
    for step, (index, x, y, z, yaw) in enumerate(moves):
        kb.set_pose(everything[index], translation(x, y, z) @ rotation_z(yaw))
        if step % refresh_every == 0:
            kb.refresh()
    relations.refresh()
    assert derived(kb) == fresh_relations(kb)


def test_moving_an_object_out_removes_its_relation_and_back_restores_it():
    kb = KnowledgeBase(ontology=False)
    box = add_object(kb, "Box0", KNOWROB.Container, translation(0, 0, 0.5), (1, 1, 1))
    cup = add_object(kb, "Cup0", KNOWROB.Cup, translation(0, 0, 0.5), (0.1, 0.1, 0.1))
    plate = add_object(kb, "Plate0", KNOWROB.Cup, translation(0.2, 0.2, 1.01), (0.2, 0.2, 0.02))
    relations_of(kb)
    kb.refresh()
    assert (cup, IN, box) in kb.derived and (plate, ON, box) in kb.derived
    kb.set_pose(cup, translation(3, 0, 0.05))
    kb.refresh()
    assert (cup, IN, box) not in kb.derived and (plate, ON, box) in kb.derived
    kb.set_pose(cup, translation(0.1, 0, 0.3))
    kb.refresh()
    assert (cup, IN, box) in kb.derived


def test_objects_without_size_are_left_out_with_one_warning():
    kb = KnowledgeBase(ontology=False)
    add_object(kb, "Box0", KNOWROB.Container, translation(0, 0, 0.5), (1, 1, 1))
    add_object(kb, "Door0", KNOWROB.Door, translation(0.5, 0, 0.5), (0.0, 1, 1))
    relations_of(kb)
    kb.refresh()
    kb.refresh()
    door_warnings = [w for w in kb.warnings if "Door0" in w]
    assert len(door_warnings) == 1 and "zero size" in door_warnings[0]
    assert not any(KNOWROB.Door0 in t for t in kb.derived)


def test_non_containers_contain_nothing():
    kb = KnowledgeBase(ontology=False)
    add_object(kb, "Table0", KNOWROB.Table, translation(0, 0, 0.5), (1, 1, 1))
    cup = add_object(kb, "Cup0", KNOWROB.Cup, translation(0, 0, 0.5), (0.1, 0.1, 0.1))
    relations_of(kb)
    kb.refresh()
    assert not list(kb.derived.triples((cup, IN, None)))


def test_objects_rest_directly_on_their_highest_support_also_after_moves():
    kb = KnowledgeBase(ontology=False)
    cupboard = add_object(kb, "Cupboard0", KNOWROB.Container, translation(0, 0, 0.45),
                          (0.6, 0.6, 0.9))
    counter = add_object(kb, "Counter0", KNOWROB.CounterTop, translation(0, 0, 0.91),
                         (0.6, 0.6, 0.02))
    cup = add_object(kb, "Cup0", KNOWROB.Cup, translation(0, 0, 0.97), (0.08, 0.08, 0.1))
    relations_of(kb)
    kb.refresh()
    assert set(kb.derived.objects(cup, ON)) == {counter}
    kb.set_pose(counter, translation(3, 0, 0.01))
    kb.refresh()
    assert set(kb.derived.objects(cup, ON)) == {cupboard}
    assert derived(kb) == fresh_relations(kb)
    kb.set_pose(counter, translation(0, 0, 0.91))
    kb.refresh()
    assert set(kb.derived.objects(cup, ON)) == {counter}
    assert derived(kb) == fresh_relations(kb)


def demo_copy(demo_map):
    kb = KnowledgeBase()
    kb.add_triples(demo_map)
    return kb


joint_or_move = st.one_of(
    st.tuples(st.just("joint"), st.integers(0, 20), st.floats(0.0, 1.0)),
    st.tuples(st.just("move"), st.integers(0, 40), st.floats(0.0, 1.0)))


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(joint_or_move, min_size=1, max_size=6))
def test_incremental_equals_full_after_joint_and_pose_changes(changes):
    from homekb.kb.articulation import openings, set_joint
    from homekb.kb.maps import open_kb
    from homekb.kb.verify import movable_objects

    global _DEMO
    if _DEMO is None:
        _DEMO = tuple(open_kb(["demo"]).map)
    kb = demo_copy(_DEMO)
    kb.refresh()
    containers = sorted({c for c in kb.map.subjects(KNOWROB.openingTrajectory, None)}, key=str)
    joints = [o for c in containers for o in openings(kb, c)]
    movable = movable_objects(kb)
    for kind, index, fraction in changes:
        if kind == "joint":
            opening = joints[index % len(joints)]
            low, high = opening.limits
            set_joint(kb, opening.joint, low + fraction * (high - low))
        else:
            obj = movable[index % len(movable)]
            pose = kb.pose(obj).copy()
            pose[0, 3] += fraction - 0.5
            kb.set_pose(obj, pose)
    kb.refresh()
    assert derived(kb) == fresh_relations(kb)


_DEMO = None
