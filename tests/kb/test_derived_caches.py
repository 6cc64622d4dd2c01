"""What is read from the KB and cached (poses, openings, movable objects, labels) follows
every change to it, and a caller cannot change a cached answer by changing its copy."""

import difflib
import random

import numpy as np
import pytest
from rdflib import RDF, RDFS, Literal

from homekb.kb.articulation import container_is_open, openings, set_joint
from homekb.kb.grounding import ground_individual, lexicon, one_slip
from homekb.kb.maps import open_kb
from homekb.kb.namespaces import KNOWROB
from homekb.kb.spatial import translation
from homekb.kb.verify import movable_objects, wholes


@pytest.fixture()
def demo():
    return open_kb(["demo"])


def test_a_pose_read_twice_is_a_copy_and_follows_set_pose(demo):
    first = demo.pose(KNOWROB.Cup81)
    first[:3, 3] = 99.0  # a caller changing its own copy
    again = demo.pose(KNOWROB.Cup81)
    assert not np.allclose(again[:3, 3], 99.0)
    demo.set_pose(KNOWROB.Cup81, translation(1.0, 2.0, 0.9))
    assert np.allclose(demo.pose(KNOWROB.Cup81)[:3, 3], [1.0, 2.0, 0.9])


def test_the_stamp_changes_with_a_triple_added_to_the_map_graph_directly(demo):
    stamp = demo.stamp()
    demo.map.add((KNOWROB.Cup81, RDFS.comment, Literal("moved by hand")))
    assert demo.stamp() != stamp


def test_openings_follow_a_joint_told_later_and_open_state_follows_the_joint(demo):
    assert openings(demo, KNOWROB.Shelf115) == []
    with demo.transaction():
        demo.tell(KNOWROB.ShelfJoint1, RDF.type, KNOWROB.PrismaticJoint)
        demo.tell(KNOWROB.ShelfJoint1, KNOWROB["connectedTo-Rigidly"], KNOWROB.Shelf115)
    assert [o.joint for o in openings(demo, KNOWROB.Shelf115)] == [KNOWROB.ShelfJoint1]
    opening = openings(demo, KNOWROB.Drawer13)[0]
    assert not container_is_open(demo, KNOWROB.Drawer13)
    set_joint(demo, opening.joint, opening.limits[1])
    assert container_is_open(demo, KNOWROB.Drawer13)


def test_a_pose_comes_back_when_its_transaction_is_undone(demo):
    before = demo.pose(KNOWROB.Cup81)
    with pytest.raises(RuntimeError), demo.transaction():
        demo.set_pose(KNOWROB.Cup81, translation(1.0, 2.0, 0.9))
        assert np.allclose(demo.pose(KNOWROB.Cup81)[:3, 3], [1.0, 2.0, 0.9])
        raise RuntimeError("undo")
    assert np.allclose(demo.pose(KNOWROB.Cup81), before)


def test_close_spellings_are_difflibs_over_all_names(demo):
    lex = lexicon(demo)
    rng = random.Random(7)
    for _ in range(400):
        word = list(rng.choice(lex.keys))
        for _ in range(rng.randint(0, 3)):  # letters put in, taken out or changed
            at = rng.randrange(len(word) + 1)
            change = rng.randint(0, 2)
            if change == 0:
                word.insert(at, rng.choice("aeiost"))
            elif at < len(word):
                word[at:at + 1] = [] if change == 1 else [rng.choice("bdnrst")]
        text = "".join(word)
        # one slip away first (of four letters or more), then difflib's over all names
        slipped = sorted(k for k in lex.keys if one_slip(text, k)) if len(text) >= 4 else []
        for cutoff in (0.6, 0.8):
            assert lex.close_spellings(text, 3, cutoff) == list(dict.fromkeys(
                [*slipped, *difflib.get_close_matches(text, lex.keys, n=3, cutoff=cutoff)]
            ))[:3], text


def test_a_name_one_slip_away_is_close_though_difflib_rates_it_low(demo):
    lex = lexicon(demo)
    assert difflib.SequenceMatcher(None, "mlik", "milk").ratio() < 0.8
    assert lex.close_spellings("mlik")[0] == "milk"  # two letters swapped
    assert lex.close_spellings("milj")[0] == "milk"  # one changed


def test_movable_objects_follow_a_new_object_and_are_a_copy(demo):
    found = movable_objects(demo)
    assert KNOWROB.Cup81 in found
    found.clear()
    assert KNOWROB.Cup81 in movable_objects(demo)
    with demo.transaction():
        demo.tell(KNOWROB.Cup999, RDF.type, KNOWROB.Cup)
        demo.tell(KNOWROB.Cup999, KNOWROB.depthOfObject, Literal(0.08))
        demo.tell(KNOWROB.Cup999, KNOWROB.widthOfObject, Literal(0.08))
        demo.tell(KNOWROB.Cup999, KNOWROB.heightOfObject, Literal(0.1))
    demo.set_pose(KNOWROB.Cup999, translation(1.0, 1.0, 0.9))
    assert KNOWROB.Cup999 in movable_objects(demo)


def test_a_label_told_later_grounds_the_individual(demo):
    assert not [c for c in ground_individual(demo, "grandma's teapot") if c.confidence >= 1.0]
    demo.tell(KNOWROB.Cup81, RDFS.label, Literal("grandma's teapot"))
    found = ground_individual(demo, "grandma's teapot")
    assert found and found[0].iri == KNOWROB.Cup81 and found[0].confidence == 1.0


def test_wholes_follow_a_part_told_later_and_are_a_copy(demo):
    assert wholes(demo, KNOWROB.Cup81) == []
    wholes(demo, KNOWROB.Cup81).append(KNOWROB.Sofa110)  # a caller changing its copy
    assert wholes(demo, KNOWROB.Cup81) == []
    demo.tell(KNOWROB.CounterTop80, KNOWROB.properPhysicalParts, KNOWROB.Cup81)
    assert wholes(demo, KNOWROB.Cup81) == [KNOWROB.CounterTop80]
