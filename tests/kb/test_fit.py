"""fits(Obj, Container): orientation, lying down, and what is already inside."""

from rdflib import RDF, XSD, Literal

from homekb.kb.fit import fits, orientation_that_fits
from homekb.kb.namespaces import HOMEKB, KNOWROB
from homekb.kb.spatial import translation
from homekb.kb.store import KnowledgeBase


def test_orientations():
    assert orientation_that_fits((0.1, 0.1, 0.1), (0.5, 0.5, 0.5), False) == "upright"
    assert orientation_that_fits((0.6, 0.2, 0.1), (0.3, 0.7, 0.5), False) == (
        "upright, turned 90 degrees")
    assert orientation_that_fits((0.05, 0.2, 0.3), (0.4, 0.4, 0.1), False) is None
    assert orientation_that_fits((0.05, 0.2, 0.3), (0.4, 0.4, 0.1), True) == "lying down"


def box(kb, name, cls, position, size):
    obj = KNOWROB[name]
    kb.tell(obj, RDF.type, cls)
    for prop, value in zip((KNOWROB.depthOfObject, KNOWROB.widthOfObject,
                            KNOWROB.heightOfObject), size, strict=True):
        kb.tell(obj, prop, Literal(float(value), datatype=XSD.double))
    kb.set_pose(obj, translation(*position))
    return obj


def test_fit_takes_contents_and_lying_classes_into_account():
    kb = KnowledgeBase()
    drawer = box(kb, "Drawer1", KNOWROB.Drawer, (0, 0, 0.1), (0.5, 0.4, 0.2))
    cup = box(kb, "Cup1", KNOWROB.Cup, (3, 0, 0.05), (0.08, 0.08, 0.1))
    assert fits(kb, cup, drawer).fits
    # a bottle too tall to stand in the drawer fits lying down (bottles may lie)
    bottle = box(kb, "Bottle1", HOMEKB.Bottle, (3, 1, 0.15), (0.08, 0.08, 0.3))
    answer = fits(kb, bottle, drawer)
    assert answer.fits and answer.orientation == "lying down", answer
    # fill the drawer: a big box inside leaves no room for the cup
    box(kb, "Brick1", KNOWROB.Cup, (0, 0, 0.1), (0.46, 0.36, 0.17))
    answer = fits(kb, cup, drawer)
    assert not answer.fits and "free" in answer.reason
    fridge = box(kb, "Fridge1", KNOWROB.Refrigerator, (5, 0, 0.9), (0.6, 0.6, 1.8))
    sofa = box(kb, "Sofa1", KNOWROB.Cup, (8, 0, 0.4), (0.9, 2.0, 0.8))
    assert not fits(kb, sofa, fridge).fits
