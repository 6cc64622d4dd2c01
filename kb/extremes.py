"""Which individual a position or size word picks out: "the top drawer", "the leftmost
cup", "the big plate", "the tallest bottle", "the cup closest to the sofa".

Each word names a measure of an individual (a coordinate of its pose, seen from the
viewpoint, or an extent of its box) and a direction; of several candidates the word
means the one at that end. A size word only tells candidates apart when their sizes
differ: when the largest is within :data:`SAME_SIZE` of the smallest, the word picks
none and says so, rather than taking one at random.
"""

from __future__ import annotations

import numpy as np
from rdflib import URIRef

from homekb.kb.namespaces import local_name
from homekb.kb.store import KnowledgeBase

#: Position words: the axis of the viewpoint's frame and its direction.
POSITION_WORDS: dict[str, tuple[str, int]] = {
    "top": ("z", 1), "upper": ("z", 1), "topmost": ("z", 1), "highest": ("z", 1),
    "bottom": ("z", -1), "lower": ("z", -1), "lowest": ("z", -1),
    "left": ("y", 1), "leftmost": ("y", 1), "right": ("y", -1), "rightmost": ("y", -1),
    "front": ("x", 1), "back": ("x", -1),
}
#: Size words: the extent of the box they measure, its direction and how the answer
#: says it ("the big cup" is the biggest of the cups meant, as "the top drawer" is the
#: topmost).
_SIZE_GROUPS = (
    ("volume", 1, "biggest", "big bigger biggest large larger largest huge"),
    ("volume", -1, "smallest", "small smaller smallest little tiny"),
    ("height", 1, "tallest", "tall taller tallest"),
    ("height", -1, "shortest", "short shorter shortest"),
    ("length", 1, "longest", "long longer longest"),
    ("width", 1, "widest", "wide wider widest"),
    ("width", -1, "narrowest", "narrow narrower narrowest"),
)
SIZE_WORDS: dict[str, tuple[str, int, str]] = {
    word: (measure, sign, superlative) for measure, sign, superlative, said in _SIZE_GROUPS
    for word in said.split()}
#: Sizes within this ratio of each other are the same size.
SAME_SIZE = 1.05
#: What a candidate that is not the one meant keeps of its confidence.
NOT_MEANT = 0.5
#: The reason's words when a size word tells none apart (the answer looks for them).
ALL_SAME_SIZE = "they are all the same size"

Candidates = dict[URIRef, tuple[float, str, URIRef | None]]


def _size(kb: KnowledgeBase, iri: URIRef, measure: str) -> float | None:
    from homekb.kb.computables import relations_of

    box = relations_of(kb).box(iri)
    if box is None:
        return None
    extents = np.abs(box.rotation) @ (2 * box.half)  # the box's extents along x, y, z
    if measure == "volume":
        return float(np.prod(2 * box.half))
    if measure == "height":
        return float(extents[2])
    horizontal = sorted(extents[:2])
    return float(horizontal[1] if measure == "length" else horizontal[0])


def _position(kb: KnowledgeBase, iri: URIRef, axis: str, viewpoint: np.ndarray | None
              ) -> float | None:
    pose = kb.pose(iri)
    if pose is None:
        return None
    inverse = np.linalg.inv(viewpoint) if viewpoint is not None else np.eye(4)
    return float((inverse @ pose[:, 3])["xyz".index(axis)])


def _pick(candidates: Candidates, measured: dict[URIRef, float], meant: str,
          not_meant: str) -> None:
    chosen = max(measured, key=lambda i: (measured[i], str(i)))
    for iri, (conf, why, cls) in list(candidates.items()):
        if iri == chosen:
            candidates[iri] = (conf, f"{why}; {meant}", cls)
        else:
            candidates[iri] = (conf * NOT_MEANT, f"{why}; {not_meant}", cls)


def _measure(kb: KnowledgeBase, iri: URIRef, word: str, viewpoint: np.ndarray | None
             ) -> float | None:
    """The measure ``word`` ranks by, signed so that the one meant has the largest."""
    if word in POSITION_WORDS:
        axis, sign = POSITION_WORDS[word]
        value = _position(kb, iri, axis, viewpoint)
    else:
        kind, sign, _ = SIZE_WORDS[word]
        value = _size(kb, iri, kind)
    return None if value is None else value * sign


def apply_extremes(kb: KnowledgeBase, candidates: Candidates, attributes: list[str],
                   viewpoint: np.ndarray | None) -> None:
    """Lower, in place, the confidence of the candidates a position or size word of
    ``attributes`` does not pick out, and give each candidate's reason the word's
    verdict. A word weighs only when at least two candidates have the pose or box it
    measures; candidates without one then count as not picked out."""
    for word in attributes:
        if len(candidates) < 2 or word not in POSITION_WORDS and word not in SIZE_WORDS:
            continue
        measured = {iri: value for iri in candidates
                    if (value := _measure(kb, iri, word, viewpoint)) is not None
                    and (word in POSITION_WORDS or value != 0)}
        if len(measured) < 2:
            continue
        if word in POSITION_WORDS:
            meant = f"the {word}most" if word in ("left", "right") else f"the {word} one"
            _pick(candidates, measured, meant, f"not the {word} one")
            continue
        sizes = [abs(v) for v in measured.values()]
        if max(sizes) / min(sizes) <= SAME_SIZE:
            for iri, (conf, why, cls) in list(candidates.items()):
                candidates[iri] = (conf, f"{why}; {ALL_SAME_SIZE} ({word}?)", cls)
            continue
        most = SIZE_WORDS[word][2]
        _pick(candidates, measured, f"the {most}", f"not the {most}")


#: The relations of "the cup closest to the sofa" (``split_relation``'s names): the
#: sign that makes the one meant the largest, and how the reason says it.
DISTANCE_RELATIONS = {"nearest": (-1, "nearest"), "farthest": (1, "farthest")}


def apply_distance(kb: KnowledgeBase, candidates: Candidates, relation: str,
                   landmarks: list[URIRef]) -> None:
    """Lower, in place, the confidence of the candidates that are not the nearest to
    (or farthest from) the ``landmarks`` (the nearest of them), by the gap between their
    boxes; a candidate with no box, or itself a landmark, counts as not picked out. With
    fewer than two measured, nothing changes but the reasons."""
    from homekb.kb.directional import gaps

    sign, said = DISTANCE_RELATIONS[relation]
    distances: dict[URIRef, tuple[float, URIRef]] = {}
    for landmark in landmarks:
        for iri, gap in gaps(kb, list(candidates), landmark).items():
            if iri not in distances or gap < distances[iri][0]:
                distances[iri] = (gap, landmark)

    def away(iri: URIRef) -> str:
        if iri not in distances:
            return "no known distance"
        gap, landmark = distances[iri]
        return f"{gap:.2f} m from {local_name(str(landmark))}"

    if len(distances) < 2:
        for iri, (conf, why, cls) in list(candidates.items()):
            candidates[iri] = (conf, f"{why}; {away(iri)}", cls)
        return
    chosen = max(distances, key=lambda i: (sign * distances[i][0], str(i)))
    for iri, (conf, why, cls) in list(candidates.items()):
        if iri == chosen:
            candidates[iri] = (conf, f"{why}; the one {said}, {away(iri)}", cls)
        else:
            candidates[iri] = (conf * NOT_MEANT, f"{why}; not the one {said}, {away(iri)}",
                               cls)


__all__ = ["ALL_SAME_SIZE", "DISTANCE_RELATIONS", "POSITION_WORDS", "SIZE_WORDS",
           "apply_distance", "apply_extremes"]
