"""Loading maps by name or file, opening a KB from ``--map`` specs, and map structure.

A map spec (what ``--map`` takes) is one of:

* a built-in home's name: ``demo`` and every other ``kb/homes/<name>.yaml``
  (:func:`builtin_homes`);
* a homekb home file, ``.yaml`` / ``.yml`` (:mod:`homekb.kb.homefile`);
* a classic KnowRob map, ``.owl`` / ``.rdf`` / ``.xml`` (RDF/XML), or a map in
  Turtle or N-Triples, ``.ttl`` / ``.nt`` (:mod:`homekb.kb.knowrob_map`);
* a saved homekb KB, ``.trig`` (:meth:`KnowledgeBase.save`): its map and
  derived graphs are merged into the KB, and ontology triples it has that the KB
  lacks are added to the ontology graph.

Every loaded file is appended to ``kb.sources`` and its warnings to
``kb.warnings``. Map structure follows KnowRob: a map's **root objects** are the
individuals ``knowrob:describedInMap`` it that are no ``knowrob:properPhysicalParts``
of anything; an object's **child objects** are its parts, transitively.

>>> kb = open_kb(["demo"])
>>> from homekb.kb.namespaces import KNOWROB
>>> KNOWROB.Door16 in map_child_objects(kb, KNOWROB.Drawer13)
True
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from rdflib import RDF, Dataset, URIRef
from rdflib.graph import DATASET_DEFAULT_GRAPH_ID

from homekb.kb.errors import InputError
from homekb.kb.homefile import HOMES_DIR, load_home
from homekb.kb.inputfiles import require_file
from homekb.kb.knowrob_map import LoadReport, load_knowrob_map, parse_error
from homekb.kb.namespaces import (
    DERIVED_GRAPH,
    KNOWROB,
    MAP_GRAPH,
    ONTOLOGY_GRAPH,
    PREFERENCES_GRAPH,
)
from homekb.kb.preferences import restore_preferences
from homekb.kb.store import KnowledgeBase, told_order

HOME_SUFFIXES = (".yaml", ".yml")
OWL_SUFFIXES = (".owl", ".rdf", ".xml", ".ttl", ".nt")
SAVED_SUFFIXES = (".trig",)


def builtin_homes() -> list[str]:
    """The names of the built-in homes (``kb/homes/*.yaml``), sorted."""
    return sorted(p.stem for p in HOMES_DIR.glob("*.yaml"))


def builtin_home_path(name: str) -> Path:
    """The file of built-in home ``name``; an unknown name lists the built-ins."""
    path = HOMES_DIR / f"{name}.yaml"
    if not path.is_file():
        raise InputError(f"unknown built-in map {name!r}; built-in maps: "
                         f"{', '.join(builtin_homes())}; or give a .yaml, .owl or .trig file")
    return path


def load_map(kb: KnowledgeBase, spec: str | Path) -> LoadReport:
    """Load one map spec into ``kb`` (see the module docstring); the KB is unchanged on error."""
    text = str(spec)
    path = Path(text)
    if not path.suffix and "/" not in text and "\\" not in text and not path.exists():
        return load_home(kb, builtin_home_path(text))
    require_file(path, text)
    suffix = path.suffix.lower()
    if suffix in HOME_SUFFIXES:
        return load_home(kb, text)
    if suffix in OWL_SUFFIXES:
        return load_knowrob_map(kb, text)
    if suffix in SAVED_SUFFIXES:
        return load_saved_kb(kb, text)
    raise InputError(f"unknown map format {path.suffix or '(no suffix)'!r}; expected a "
                     f"built-in name ({', '.join(builtin_homes())}), "
                     f"{', '.join(HOME_SUFFIXES + OWL_SUFFIXES + SAVED_SUFFIXES)}", source=text)


def load_maps(kb: KnowledgeBase, specs: Sequence[str | Path]) -> list[LoadReport]:
    """Load several map specs in order, all or nothing."""
    sources, warnings, preferences = len(kb.sources), len(kb.warnings), kb.preferences
    try:
        with kb.transaction():
            return [load_map(kb, spec) for spec in specs]
    except BaseException:
        del kb.sources[sources:]
        del kb.warnings[warnings:]
        kb.preferences = preferences
        raise


def load_saved_kb(kb: KnowledgeBase, path: str | Path) -> LoadReport:
    """Merge a KB saved by :meth:`KnowledgeBase.save` (TriG) into ``kb``."""
    source = str(path)
    require_file(path, source)
    loaded = Dataset(default_union=True)
    try:
        loaded.parse(source, format="trig")
    except Exception as exc:  # rdflib raises many parser-specific types
        raise parse_error(exc, source) from exc
    report = LoadReport(source=source, kind="saved-kb")
    known = {str(g.identifier) for g in loaded.graphs()}
    if not known & {str(MAP_GRAPH), str(DERIVED_GRAPH), str(ONTOLOGY_GRAPH)}:
        report.warn("no homekb named graphs in this file; its triples go to the map graph")
        graphs = [(loaded.graph(DATASET_DEFAULT_GRAPH_ID), MAP_GRAPH)]
    else:
        graphs = [(loaded.graph(name), name) for name in (ONTOLOGY_GRAPH, MAP_GRAPH,
                                                          DERIVED_GRAPH)]
    preferences = kb.preferences
    try:
        with kb.transaction():
            for graph, name in graphs:
                report.added += kb.add_triples(told_order(graph), name)
            restore_preferences(kb, loaded.graph(PREFERENCES_GRAPH), source)
    except BaseException:
        kb.preferences = preferences
        raise
    report.maps = environment_maps(kb)
    kb.sources.append(source)
    kb.warnings.extend(report.warnings)
    return report


def open_kb(specs: Sequence[str | Path], knowrob_owl: str | Path | None = None, *,
            ontology: bool = True, preferences: str | Path | None = None) -> KnowledgeBase:
    """A KB with homekb's ontology (or ``knowrob_owl`` for KnowRob's vocabulary) and the maps.

    A single saved KB (``.trig``) without ``knowrob_owl`` is reopened exactly as saved.
    ``ontology=False`` builds a KB without any ontology (classes are then not checked).
    ``preferences``: a preferences file (:func:`homekb.kb.preferences.load_preferences`),
    which replaces any the maps carry.
    """
    if (len(specs) == 1 and knowrob_owl is None
            and Path(str(specs[0])).suffix.lower() in SAVED_SUFFIXES):
        kb = KnowledgeBase.open(specs[0])
    else:
        kb = KnowledgeBase(ontology=ontology, knowrob_owl=knowrob_owl)
        if knowrob_owl is not None:
            kb.sources.append(str(knowrob_owl))
        load_maps(kb, specs)
    if preferences is not None:
        from homekb.kb.preferences import load_preferences

        load_preferences(kb, preferences)
        kb.sources.append(str(preferences))
    return kb


def environment_maps(kb: KnowledgeBase) -> list[URIRef]:
    """Every ``knowrob:SemanticEnvironmentMap`` individual in the KB, sorted by IRI."""
    return sorted({m for m in kb.dataset.subjects(RDF.type, KNOWROB.SemanticEnvironmentMap)
                   if isinstance(m, URIRef)}, key=str)


def map_root_objects(kb: KnowledgeBase, map_iri: URIRef) -> list[URIRef]:
    """Objects described in ``map_iri`` that are no part of anything, sorted by IRI."""
    described = {o for o in kb.dataset.subjects(KNOWROB.describedInMap, map_iri)
                 if isinstance(o, URIRef)}
    parts = set(kb.dataset.objects(None, KNOWROB.properPhysicalParts))
    return sorted(described - parts, key=str)


def map_child_objects(kb: KnowledgeBase, obj: URIRef) -> list[URIRef]:
    """The parts of ``obj``, transitively (``properPhysicalParts`` is transitive), sorted."""
    found: set[URIRef] = set()
    stack = [obj]
    while stack:
        current = stack.pop()
        for part in kb.dataset.objects(current, KNOWROB.properPhysicalParts):
            if isinstance(part, URIRef) and part not in found and part != obj:
                found.add(part)
                stack.append(part)
    return sorted(found, key=str)


__all__ = ["builtin_homes", "builtin_home_path", "environment_maps", "load_map", "load_maps",
           "load_saved_kb", "map_child_objects", "map_root_objects", "open_kb"]
