"""Directional (observer-relative) relations, computed on demand.

``aboveOf``, ``belowOf``, ``inFrontOf-Generally``, ``behind-Generally``,
``toTheLeftOf``, ``toTheRightOf``, ``toTheSideOf`` and ``near`` hold between many
pairs (in KnowRob's rule, every two objects are in front of or behind each other),
so they are not kept in the derived graph. They are computed when asked, from the
same boxes and the same rules (:mod:`homekb.kb.spatial`) as the topological ones:

* in Prolog, ``rdf_triple(knowrob:aboveOf, A, B)`` and the walk from
  ``spatiallyRelated`` call :func:`pairs` through the mirror's computable hook;
* in SPARQL, the named graph ``http://homekb.org/graph/directional`` holds them for
  the map frame whenever a query mentions one of these properties
  (:func:`materialize` is run before such a query);
* from Python, :func:`pairs` takes any viewpoint (a 4x4 pose of the observer).

To keep the answer sets finite and meaningful, directional relations relate
objects whose boxes come within ``DIRECTIONAL_RANGE`` (3 m) of each other; ``near``
uses :data:`homekb.kb.spatial.NEAR_DISTANCE`.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import shapely
from rdflib import URIRef
from rdflib.term import Node

from homekb.kb import spatial
from homekb.kb.computables import relations_of
from homekb.kb.namespaces import GRAPH, HOMEKB, KNOWROB
from homekb.kb.store import KnowledgeBase

DIRECTIONAL_GRAPH = GRAPH.directional
DIRECTIONAL_RANGE = 3.0

ABOVE, BELOW = KNOWROB.aboveOf, KNOWROB.belowOf
FRONT, BEHIND = KNOWROB["inFrontOf-Generally"], KNOWROB["behind-Generally"]
LEFT, RIGHT, SIDE = KNOWROB.toTheLeftOf, KNOWROB.toTheRightOf, KNOWROB.toTheSideOf
NEAR = HOMEKB.near

PairTest = Callable[[spatial.Boxes, np.ndarray, np.ndarray], np.ndarray]


def _reverse(test: PairTest) -> PairTest:
    return lambda boxes, a, b: test(boxes, b, a)


def _side(boxes: spatial.Boxes, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return spatial.left_pairs(boxes, a, b) | spatial.left_pairs(boxes, b, a)


def _near(boxes: spatial.Boxes, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return _gaps(boxes, a, b) <= spatial.NEAR_DISTANCE + 1e-9


#: Each directional property and its rule, as a test over pairs of boxes.
RULES: dict[URIRef, PairTest] = {
    ABOVE: spatial.above_pairs, BELOW: _reverse(spatial.above_pairs),
    FRONT: spatial.in_front_pairs, BEHIND: _reverse(spatial.in_front_pairs),
    LEFT: spatial.left_pairs, RIGHT: _reverse(spatial.left_pairs), SIDE: _side, NEAR: _near,
}


def _gaps(boxes: spatial.Boxes, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distances between the boxes' closest points (footprints and vertical gap)."""
    hulls = shapely.convex_hull(shapely.multipoints(boxes.corners[:, :, :2]))
    horizontal = shapely.distance(hulls[a], hulls[b])
    vertical = np.maximum(0.0, np.maximum(boxes.bottoms[a] - boxes.tops[b],
                                          boxes.bottoms[b] - boxes.tops[a]))
    return np.hypot(horizontal, vertical)


def _candidates(boxes: spatial.Boxes, subject: int | None, obj: int | None
                ) -> tuple[np.ndarray, np.ndarray]:
    n = len(boxes)
    if subject is not None and obj is not None:
        return np.array([subject]), np.array([obj])
    if subject is not None:
        others = np.array([k for k in range(n) if k != subject], dtype=int)
        return np.full(len(others), subject), others
    if obj is not None:
        others = np.array([k for k in range(n) if k != obj], dtype=int)
        return others, np.full(len(others), obj)
    reach = DIRECTIONAL_RANGE
    rectangles = shapely.box(boxes.mins[:, 0] - reach, boxes.mins[:, 1] - reach,
                             boxes.maxs[:, 0] + reach, boxes.maxs[:, 1] + reach)
    first, second = shapely.STRtree(rectangles).query(rectangles, predicate="intersects")
    keep = first != second
    return first[keep], second[keep]


def pairs(kb: KnowledgeBase, prop: URIRef, subject: Node | None = None,
          obj: Node | None = None, viewpoint: np.ndarray | None = None
          ) -> list[tuple[URIRef, URIRef]]:
    """The (subject, object) pairs for which ``prop`` holds, optionally with either fixed.

    ``viewpoint`` is the observer's 4x4 pose (its x axis pointing from the scene
    towards the observer); the map frame by default.
    """
    rule = RULES.get(URIRef(prop))
    if rule is None:
        raise KeyError(f"{prop} is not a directional relation")
    if not kb.computables:  # a KB whose derived facts are told by hand computes nothing
        return []
    relations = relations_of(kb)
    ids = relations.objects()
    index = {o: k for k, o in enumerate(ids)}
    if (subject is not None and subject not in index) or (obj is not None and obj not in index):
        return []
    boxes = spatial.in_view(relations.boxes(), viewpoint)
    first, second = _candidates(boxes, None if subject is None else index[subject],
                                None if obj is None else index[obj])
    if len(first) == 0:
        return []
    # the range holds for one pair asked about as for all (it was skipped when both
    # were given: the butter in the fridge, 7 m away, was "behind" the sofa)
    close = _gaps(boxes, first, second) <= DIRECTIONAL_RANGE
    first, second = first[close], second[close]
    holds = rule(boxes, first, second)
    return [(ids[a], ids[b]) for a, b in zip(first[holds], second[holds], strict=True)]


def gaps(kb: KnowledgeBase, subjects: list[URIRef], landmark: URIRef) -> dict[URIRef, float]:
    """The distance (m) between the closest points of each subject's box and the
    landmark's (footprints and vertical gap), for the subjects that have a box."""
    relations = relations_of(kb)
    index = {o: k for k, o in enumerate(relations.objects())}
    if landmark not in index:
        return {}
    known = [s for s in subjects if s in index and s != landmark]
    if not known:
        return {}
    first = np.array([index[s] for s in known], dtype=int)
    distances = _gaps(relations.boxes(), first, np.full(len(first), index[landmark]))
    return {s: float(d) for s, d in zip(known, distances, strict=True)}


def materialize(kb: KnowledgeBase) -> int:
    """Write the map-frame directional relations into :data:`DIRECTIONAL_GRAPH`.

    The graph is a cache for SPARQL, rebuilt when the KB changed since the last
    build; it is not part of the KB's change record, its saved files or the
    Prolog mirror (which computes the same relations on demand).
    """
    stamp = (kb.changes.generation, len(kb.changes))
    if getattr(kb, "_directional_stamp", None) == stamp:
        return len(kb.dataset.graph(DIRECTIONAL_GRAPH))
    graph = kb.dataset.graph(DIRECTIONAL_GRAPH)
    graph.remove((None, None, None))
    for prop in RULES:
        for s, o in pairs(kb, prop):
            graph.add((s, prop, o))
    kb._directional_stamp = (kb.changes.generation, len(kb.changes))  # type: ignore[attr-defined]
    return len(graph)


def mentions_directional(query: str) -> bool:
    """Whether a SPARQL query's text names a directional property (or a super-property)."""
    names = ("aboveOf", "belowOf", "inFrontOf-Generally", "behind-Generally", "toTheLeftOf",
             "toTheRightOf", "toTheSideOf", "directionalRelations", "spatiallyRelated", "near")
    return any(name in query for name in names)


def register_in_prolog(mirror) -> None:
    """Answer the directional properties in Prolog through :func:`pairs` (once per process).

    ``mirror`` is any :class:`homekb.kb.prolog.PrologMirror`: registrations are
    process-wide and the functions receive the KB being queried.
    """
    global _REGISTERED
    if _REGISTERED:
        return
    _REGISTERED = True
    for prop in RULES:
        if prop == SIDE:  # rdf_triple's walk already answers it from left and right
            continue
        mirror.register_computable(prop, lambda kb, s, o, prop=prop: pairs(kb, prop, s, o))


_REGISTERED = False
