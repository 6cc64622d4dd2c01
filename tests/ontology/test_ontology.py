"""homekb's ontology: it parses, covers homes, names KnowRob's terms exactly, and is consistent.

Tests that compare against KnowRob's own files read them from ../shared/data and
skip when it is absent; the HermiT tests skip without Java.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from rdflib import OWL, RDF, RDFS, XSD, BNode, Graph, Literal, URIRef
from rdflib.collection import Collection
from rdflib.namespace import SKOS

from homekb.kb.namespaces import HOMEKB, KNOWROB
from homekb.kb.owlcheck import check_graphs, java_available
from homekb.ontology import HOMEKB_TERMS, KNOWROB_TERMS, load_ontology

DATA = Path(__file__).parents[2] / ".." / "shared" / "data"
KNOWROB_OWL = DATA / "knowrob" / "knowrob.owl"
needs_data = pytest.mark.skipif(not KNOWROB_OWL.is_file(),
                                reason="../shared/data (KnowRob's files) is absent")
needs_java = pytest.mark.skipif(not java_available(), reason="Java (for HermiT) is not installed")

STORAGE = KNOWROB["typePrimaryFunction-StoragePlaceFor"]
LEVELS = {"LOW", "MEDIUM", "HIGH"}
PURPOSES = [HOMEKB.purposeEntertainment, HOMEKB.purposeWork, HOMEKB.purposeHygiene,
            HOMEKB.purposeConsumable, HOMEKB.purposeEssentials]

#: The spatial property hierarchy as KnowRob names it: property -> its super-property.
SPATIAL_EDGES = {
    "topologicalRelations": "spatiallyRelated",
    "in-ContGeneric": "topologicalRelations",
    "on-Physical": "topologicalRelations",
    "inCenterOf": "topologicalRelations",
    "insideOf": "topologicalRelations",
    "outsideOf": "topologicalRelations",
    "near": "topologicalRelations",
    "directionalRelations": "spatiallyRelated",
    "aboveOf": "directionalRelations",
    "belowOf": "directionalRelations",
    "inFrontOf-Generally": "directionalRelations",
    "behind-Generally": "directionalRelations",
    "toTheSideOf": "directionalRelations",
    "toTheLeftOf": "toTheSideOf",
    "toTheRightOf": "toTheSideOf",
    "inReachOf": "spatiallyRelated",
    "visibleFrom": "spatiallyRelated",
    "connectedTo": "spatiallyRelated",
    "connectedTo-Rigidly": "connectedTo",
    "prismaticallyConnectedTo": "connectedTo",
    "rotationallyConnectedTo": "connectedTo",
    "thermicallyConnectedTo": "connectedTo",
    "hingedTo": "rotationallyConnectedTo",
    "doorHingedTo": "hingedTo",
}


@pytest.fixture(scope="module")
def onto() -> Graph:
    return load_ontology()


def superclasses(graph: Graph, cls: URIRef) -> set[URIRef]:
    """``cls`` and all its named superclasses (told, via rdfs:subClassOf)."""
    return {c for c in graph.transitive_objects(cls, RDFS.subClassOf) if isinstance(c, URIRef)}


def subclasses(graph: Graph, cls: URIRef) -> set[URIRef]:
    """All named subclasses of ``cls``, itself excluded."""
    return {c for c in graph.transitive_subjects(RDFS.subClassOf, cls)
            if isinstance(c, URIRef)} - {cls}


def storage_fillers(graph: Graph, cls: URIRef) -> list[frozenset[URIRef]]:
    """The fillers of cls's own storage restrictions, a union as the set of its members."""
    fillers = []
    for restriction in graph.objects(cls, RDFS.subClassOf):
        if (restriction, OWL.onProperty, STORAGE) not in graph:
            continue
        filler = graph.value(restriction, OWL.someValuesFrom)
        union = graph.value(filler, OWL.unionOf) if isinstance(filler, BNode) else None
        members = Collection(graph, union) if union is not None else [filler]
        fillers.append(frozenset(members))
    return fillers


def storage_classes_for(graph: Graph, cls: URIRef) -> set[URIRef]:
    """The named classes of storage place that objects of ``cls`` belong in (KnowRob's rule)."""
    supers = superclasses(graph, cls)
    places = set()
    for restriction in graph.subjects(OWL.onProperty, STORAGE):
        for place in graph.subjects(RDFS.subClassOf, restriction):
            if isinstance(place, URIRef) and any(
                    supers & filler for filler in storage_fillers(graph, place)):
                places.add(place)
    return places


# ----------------------------------------------------------------------- parsing
def test_both_files_parse_as_owl_ontologies(onto: Graph) -> None:
    for path, iri in ((KNOWROB_TERMS, "http://knowrob.org/kb/knowrob.owl"),
                      (HOMEKB_TERMS, "http://homekb.org/ontology")):
        graph = Graph().parse(path, format="turtle")
        assert (URIRef(iri), RDF.type, OWL.Ontology) in graph
    classes = set(onto.subjects(RDF.type, OWL.Class))
    assert len(classes) > 300
    assert (HOMEKB.jointValue, RDF.type, OWL.DatatypeProperty) in onto
    assert (KNOWROB.properPhysicalParts, RDF.type, OWL.TransitiveProperty) in onto
    for prop in (KNOWROB.depthOfObject, KNOWROB.widthOfObject, KNOWROB.heightOfObject,
                 KNOWROB.minJointValue, KNOWROB.maxJointValue, KNOWROB.m00, KNOWROB.m33):
        assert (prop, RDF.type, OWL.DatatypeProperty) in onto
    for prop in (KNOWROB.openingTrajectory, KNOWROB.pointOnTrajectory, KNOWROB.describedInMap,
                 KNOWROB.objectActedOn, KNOWROB.eventOccursAt, KNOWROB.startTime,
                 KNOWROB.direction, STORAGE):
        assert (prop, RDF.type, OWL.ObjectProperty) in onto


def test_every_term_is_declared_once_as_one_kind(onto: Graph) -> None:
    kinds = {OWL.Class, OWL.ObjectProperty, OWL.DatatypeProperty, OWL.AnnotationProperty}
    for term in {s for k in kinds for s in onto.subjects(RDF.type, k)}:
        assert len(set(onto.objects(term, RDF.type)) & kinds) == 1, term
    # every class used in an axiom is declared (no typos in either file)
    declared = set(onto.subjects(RDF.type, OWL.Class))
    used = {o for o in onto.objects(None, RDFS.subClassOf) if isinstance(o, URIRef)}
    used |= {o for o in onto.objects(None, OWL.someValuesFrom) if isinstance(o, URIRef)}
    for members in onto.objects(None, OWL.members):
        used |= set(Collection(onto, members))
    assert used - declared - {OWL.Thing} == set()


# ---------------------------------------------------------------- everyday objects
def test_at_least_80_everyday_object_classes_with_names_sizes_and_purposes(onto: Graph) -> None:
    objects = subclasses(onto, HOMEKB.EverydayObject)
    assert len(objects) >= 80
    leaves = [c for c in objects if not subclasses(onto, c)]
    assert len(leaves) >= 80
    for cls in objects:
        label = onto.value(cls, RDFS.label)
        alternatives = list(onto.objects(cls, SKOS.altLabel))
        assert label is not None and str(label) == str(label).lower(), cls
        assert alternatives and all(str(a) == str(a).lower() for a in alternatives), cls
        assert {str(onto.value(cls, p)) for p in PURPOSES} <= LEVELS, cls
    for cls in leaves:
        size = [onto.value(cls, p) for p in (HOMEKB.typicalDepth, HOMEKB.typicalWidth,
                                             HOMEKB.typicalHeight)]
        assert all(v is not None and 0 < float(v) <= 2.0 for v in size), cls
        lie = onto.value(cls, HOMEKB.mayLieDown)
        assert isinstance(lie, Literal) and lie.datatype == XSD.boolean, cls


def test_hierarchy_puts_objects_where_storage_needs_them(onto: Graph) -> None:
    for name in ("Milk", "Cheese", "Sausage", "Yogurt", "Buttermilk", "CowsMilk-Product",
                 "Butter"):
        assert KNOWROB.Perishable in superclasses(onto, KNOWROB[name]), name
    for name in ("Cup", "DrinkingMug", "DrinkingGlass", "DinnerPlate", "Bowl-Eating", "Saucer"):
        assert KNOWROB.FoodVessel in superclasses(onto, KNOWROB[name]), name
    for name in ("DinnerFork", "TableKnife", "Teaspoon", "Spatula", "Knife"):
        assert KNOWROB.FoodUtensil in superclasses(onto, KNOWROB[name]), name
    assert KNOWROB.Frozen in superclasses(onto, KNOWROB.IceCream)
    for cls in (HOMEKB.Bottle, HOMEKB.Can, HOMEKB.Pouch):
        assert HOMEKB.Recyclable in superclasses(onto, cls)
    for cls in (KNOWROB.Cup, KNOWROB.Milk, KNOWROB.BookCopy, HOMEKB.Shirt, HOMEKB.Hammer,
                KNOWROB.Shampoo, KNOWROB.CellularTelephone, HOMEKB.TeddyBear):
        assert HOMEKB.EverydayObject in superclasses(onto, cls), cls
    for cls in (KNOWROB.Cupboard, KNOWROB.Drawer, KNOWROB.Refrigerator, KNOWROB.Dishwasher,
                KNOWROB.Oven, KNOWROB.Sink, KNOWROB.CounterTop, HOMEKB.Table, HOMEKB.Shelf,
                KNOWROB["Sofa-PieceOfFurniture"], KNOWROB["Bed-PieceOfFurniture"],
                HOMEKB.TVStand, HOMEKB.Wardrobe, HOMEKB.RecyclingBin, KNOWROB.TrashContainer):
        assert HOMEKB.Furnishing in superclasses(onto, cls), cls


# ------------------------------------------------------------------ spatial
def test_spatial_hierarchy_is_knowrobs_edge_for_edge(onto: Graph) -> None:
    below = {p for p in onto.transitive_subjects(RDFS.subPropertyOf, KNOWROB.spatiallyRelated)
             if str(p).startswith(str(KNOWROB))} - {KNOWROB.spatiallyRelated}
    edges = {str(p)[len(str(KNOWROB)):]: str(onto.value(p, RDFS.subPropertyOf))[len(str(KNOWROB)):]
             for p in below}
    assert edges == SPATIAL_EDGES
    assert (HOMEKB.near, RDFS.subPropertyOf, KNOWROB.near) in onto
    assert HOMEKB.near in set(onto.transitive_subjects(RDFS.subPropertyOf,
                                                       KNOWROB.spatiallyRelated))


@needs_data
def test_spatial_hierarchy_matches_knowrob_owl() -> None:
    knowrob = Graph().parse(KNOWROB_OWL, format="xml")
    edges = {}
    for prop in knowrob.transitive_subjects(RDFS.subPropertyOf, KNOWROB.spatiallyRelated):
        if prop != KNOWROB.spatiallyRelated:
            edges[str(prop)[len(str(KNOWROB)):]] = str(
                knowrob.value(prop, RDFS.subPropertyOf))[len(str(KNOWROB)):]
    assert edges == SPATIAL_EDGES
    # KnowRob links no spatial property to an inverse (homekb.ttl adds above/below,
    # front/behind, left/right); its parts and storage properties have inverses,
    # and knowrob-home.ttl states the same pairs.
    spatial = {KNOWROB[name] for name in SPATIAL_EDGES}
    assert not any(s in spatial or o in spatial
                   for s, o in knowrob.subject_objects(OWL.inverseOf))
    home = Graph().parse(KNOWROB_TERMS, format="turtle")
    for a, b in ((KNOWROB.physicalParts, KNOWROB.physicalPartOf),
                 (STORAGE, KNOWROB.storedAtPlace)):
        assert (a, OWL.inverseOf, b) in knowrob or (b, OWL.inverseOf, a) in knowrob
        assert (a, OWL.inverseOf, b) in home or (b, OWL.inverseOf, a) in home
    for graph in (knowrob, home):
        assert (KNOWROB.properPhysicalParts, RDFS.subPropertyOf, KNOWROB.physicalParts) in graph
        assert (KNOWROB.properPhysicalParts, RDF.type, OWL.TransitiveProperty) in graph


# ------------------------------------------------------------------ storage
def test_knowrob_storage_restrictions(onto: Graph) -> None:
    assert frozenset({KNOWROB.FoodVessel}) in storage_fillers(onto, KNOWROB.Cupboard)
    assert frozenset({KNOWROB.FoodVessel}) in storage_fillers(onto, KNOWROB.Dishwasher)
    assert frozenset({KNOWROB.FoodUtensil, KNOWROB.FoodVessel}) in storage_fillers(
        onto, KNOWROB.Drawer)
    assert storage_fillers(onto, KNOWROB.Refrigerator) == [frozenset({KNOWROB.Perishable})]
    # KnowRob's freezer stores frozen things; homekb adds the ice cube tray
    assert sorted(storage_fillers(onto, KNOWROB["Refrigerator-Freezer"]), key=str) == [
        frozenset({HOMEKB.IceCubeTray}), frozenset({KNOWROB.Frozen})]
    # what follows for objects, by KnowRob's rule
    cup = storage_classes_for(onto, KNOWROB.Cup)
    assert {KNOWROB.Cupboard, KNOWROB.Dishwasher, KNOWROB.Drawer} <= cup
    assert KNOWROB.Refrigerator not in cup
    for name in ("Milk", "CowsMilk-Product", "Buttermilk", "Cheese", "Sausage", "Yogurt"):
        assert KNOWROB.Refrigerator in storage_classes_for(onto, KNOWROB[name]), name
        assert KNOWROB.Oven not in storage_classes_for(onto, KNOWROB[name]), name
    assert storage_classes_for(onto, KNOWROB.IceCream) == {KNOWROB["Refrigerator-Freezer"]}
    assert KNOWROB.Drawer in storage_classes_for(onto, KNOWROB.DinnerFork)


def test_homekb_storage_places(onto: Graph) -> None:
    expected = {
        HOMEKB.Shirt: HOMEKB.Wardrobe, HOMEKB.Sock: KNOWROB["Dresser-PieceOfFurniture"],
        KNOWROB.BookCopy: HOMEKB.Bookshelf, HOMEKB.Bottle: HOMEKB.BottleBin,
        HOMEKB.Can: HOMEKB.CanBin, HOMEKB.Pouch: HOMEKB.CanBin,
        HOMEKB.Jar: HOMEKB.RecyclingBin, HOMEKB.FoodWaste: KNOWROB.TrashContainer,
        KNOWROB.Toothpaste: HOMEKB.BathroomCabinet, HOMEKB.Medicine: HOMEKB.BathroomCabinet,
        HOMEKB.Hammer: HOMEKB.Toolbox, HOMEKB.TeddyBear: HOMEKB.ToyBox,
        HOMEKB.RemoteControl: HOMEKB.TVStand, HOMEKB.Shoe: HOMEKB.ShoeRack,
        KNOWROB.DishwashingSoap: HOMEKB.UtilityCabinet,
        KNOWROB.BreakfastCereal: KNOWROB.Cupboard,
    }
    for obj, place in expected.items():
        assert place in storage_classes_for(onto, obj), (obj, place)
    # sorting bins stay apart: a can does not belong in the bottle bin
    assert HOMEKB.BottleBin not in storage_classes_for(onto, HOMEKB.Can)
    assert HOMEKB.CanBin not in storage_classes_for(onto, HOMEKB.Bottle)
    # every restriction uses KnowRob's property with someValuesFrom
    for restriction in onto.subjects(OWL.onProperty, STORAGE):
        assert onto.value(restriction, OWL.someValuesFrom) is not None


# ------------------------------------------------------------------ rooms
def test_rooms_and_their_purposes(onto: Graph) -> None:
    expected = {KNOWROB.Kitchen: "Consumable", KNOWROB.BathRoom: "Hygiene",
                KNOWROB.StudyRoom: "Work", KNOWROB.OfficeRoom: "Work",
                HOMEKB.LivingRoom: "Entertainment", KNOWROB.BedRoom: "Essentials"}
    for room, purpose in expected.items():
        assert KNOWROB.RoomInAConstruction in superclasses(onto, room)
        assert purpose in {str(p) for p in onto.objects(room, HOMEKB.roomPurpose)}, room
    for room in subclasses(onto, KNOWROB.RoomInAConstruction):
        assert onto.value(room, RDFS.label) is not None
        assert set(map(str, onto.objects(room, HOMEKB.roomPurpose))) <= {
            "Entertainment", "Work", "Hygiene", "Consumable", "Essentials"}


# --------------------------------------------------------- KnowRob's real files
def _scan_map(path: Path) -> set[URIRef]:
    """KnowRob-namespace classes (rdf:type values) and properties a map file uses."""
    text = path.read_text(encoding="utf-8", errors="replace")
    graph = Graph()
    try:
        graph.parse(data=text, format="xml", publicID=path.as_uri())
    except Exception:  # e.g. the stray <rdf:type/> in the ccrl2 addons: scan the text
        entities = dict(re.findall(r'<!ENTITY\s+(\w+)\s+["\']([^"\']*)["\']', text))
        for name, value in entities.items():
            text = text.replace(f"&{name};", value)
        found = {KNOWROB[m] for m in re.findall(
            r'rdf:type\s+rdf:resource="http://knowrob\.org/kb/knowrob\.owl#([^"]+)"', text)}
        found |= {KNOWROB[m] for m in re.findall(r"<knowrob:([A-Za-z][\w.-]*)", text)}
        return found
    used = {p for p in graph.predicates() if str(p).startswith(str(KNOWROB))}
    used |= {o for o in graph.objects(None, RDF.type) if str(o).startswith(str(KNOWROB))}
    return used


MAP_FILES = ["knowrob/ccrl2_semantic_map.owl", "knowrob/ccrl2_semantic_map_addons.owl",
             "knowrob/ccrl2_semantic_map_objects.owl", "knowrob/ccrl2_map_objects.owl",
             "knowrob/knowrob_objects.owl", "knowrob/test_knowrob_objects.owl",
             "knowrob/test_comp_spatial.owl", "iai_kitchen/room.owl"]


@needs_data
def test_every_term_the_shared_maps_use_is_declared(onto: Graph) -> None:
    declared = {s for kind in (OWL.Class, OWL.ObjectProperty, OWL.DatatypeProperty,
                               OWL.AnnotationProperty) for s in onto.subjects(RDF.type, kind)}
    used: set[URIRef] = set()
    for name in MAP_FILES:
        used |= _scan_map(DATA / name)
    for term in ("Buttermilk", "CowsMilk-Product", "BreakfastCereal", "DinnerFork", "Saucer",
                 "ArmTrajectory", "Point3D", "TouchPerception", "SemanticMapPerception",
                 "openingTrajectory", "pointOnTrajectory", "hingedTo"):
        assert KNOWROB[term] in used, term
    assert sorted(str(t) for t in used - declared) == []


@needs_data
def test_homekb_ttl_refers_only_to_terms_knowrob_owl_defines() -> None:
    knowrob = Graph().parse(KNOWROB_OWL, format="xml")
    knowrob_terms = {t for triple in knowrob for t in triple if isinstance(t, URIRef)}
    home = Graph().parse(KNOWROB_TERMS, format="turtle")
    home_terms = set(home.subjects(RDF.type, None))
    additions = Graph().parse(HOMEKB_TERMS, format="turtle")
    referenced = {t for triple in additions for t in triple
                  if isinstance(t, URIRef) and str(t).startswith(str(KNOWROB))}
    assert referenced - home_terms == set()
    assert referenced - knowrob_terms == set()


# ------------------------------------------------------------------ HermiT
@needs_java
def test_ontology_is_consistent_under_hermit(onto: Graph) -> None:
    report = check_graphs(onto)
    assert report.consistent
    assert report.unsatisfiable_classes == []
    assert report.messages == []


@needs_data
@needs_java
def test_homekb_on_top_of_knowrob_owl_is_consistent() -> None:
    graph = load_ontology(knowrob_owl=KNOWROB_OWL)
    assert (HOMEKB.EverydayObject, RDF.type, OWL.Class) in graph
    report = check_graphs(graph)
    assert report.consistent
    assert report.unsatisfiable_classes == []
