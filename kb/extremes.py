"""Which individual a position, size, mass or ordinal word picks out: "the top drawer",
"the leftmost cup", "the big plate", "the tallest bottle", "the heaviest can", "the second
drawer from the top", "the middle drawer", "the cup closest to the sofa".

Each word names a measure of an individual (a coordinate of its pose, seen from the
viewpoint, an extent of its box, or the mass the map records) and a direction; of
several candidates the word means the one at that end. A size word only tells
candidates apart when their sizes differ: when the largest is within :data:`SAME_SIZE`
of the smallest, the word picks none and says so, rather than taking one at random.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from rdflib import URIRef

from homekb.kb.namespaces import local_name
from homekb.kb.store import KnowledgeBase

#: Position words: the axis of the viewpoint's frame and its direction.
POSITION_WORDS: dict[str, tuple[str, int]] = {
    "top": ("z", 1), "upper": ("z", 1), "topmost": ("z", 1), "highest": ("z", 1),
    "bottom": ("z", -1), "lower": ("z", -1), "lowest": ("z", -1),
    "left": ("y", 1), "leftmost": ("y", 1), "right": ("y", -1), "rightmost": ("y", -1),
    "front": ("x", 1), "frontmost": ("x", 1), "back": ("x", -1),
}
#: How an answer says the end an ordinal counts from ("the second from the left").
_END_SAID = {"leftmost": "left", "rightmost": "right", "frontmost": "front",
             "topmost": "top", "highest": "top", "upper": "top", "lowest": "bottom",
             "lower": "bottom"}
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
#: Mass words: the direction and how the answer says it ("the heaviest cup"). A map
#: holds a mass (``knowrob:massOfObject``, kg) only for what was weighed; without two
#: known masses the word picks none, and the answer says the map does not tell.
MASS_WORDS: dict[str, tuple[int, str]] = {
    "heavy": (1, "heaviest"), "heavier": (1, "heaviest"), "heaviest": (1, "heaviest"),
    "lighter": (-1, "lightest"), "lightest": (-1, "lightest")}
#: Ordinal words: which one counted from an end ("the second drawer from the top").
ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6,
            "2nd": 2, "3rd": 3, "4th": 4, "5th": 5}
#: ... and every word that counts from an end.
ORDINAL_WORDS = frozenset({*ORDINALS, "middle", "last", "penultimate"})
#: Sizes within this ratio of each other are the same size.
SAME_SIZE = 1.05
#: Positions within this many metres of each other are the same position (a tie).
SAME_POSITION = 0.01
#: What a candidate that is not the one meant keeps of its confidence.
NOT_MEANT = 0.5
#: The reason's words when a size word tells none apart (the answer looks for them).
ALL_SAME_SIZE = "they are all the same size"
#: The reason's words when a position word tells none apart, and how each direction is
#: said in them ("the right bottle" of two bottles level in the map's frame).
ALL_LEVEL = "seen in the map's frame, none is {} than the others"
_LEVEL_SAID = {("y", 1): "further left", ("y", -1): "further right", ("z", 1): "higher",
               ("z", -1): "lower", ("x", 1): "further to the front",
               ("x", -1): "further to the back"}

Candidates = dict[URIRef, tuple[float, str, URIRef | None]]


def size_of(kb: KnowledgeBase, iri: URIRef, measure: str) -> float | None:
    """The ``measure`` of ``iri``'s box: "volume" (m³), "height", "length" (the longer
    horizontal extent) or "width" (the shorter), in metres; None without a box."""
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


def mass_of(kb: KnowledgeBase, iri: URIRef) -> float | None:
    """The mass of ``iri`` in kg (``knowrob:massOfObject``); None when the map has none."""
    from homekb.kb.namespaces import KNOWROB

    try:
        return float(kb.value(iri, KNOWROB.massOfObject))  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return None


def _position(kb: KnowledgeBase, iri: URIRef, axis: str, viewpoint: np.ndarray | None
              ) -> float | None:
    pose = kb.pose(iri)
    if pose is None:
        return None
    inverse = np.linalg.inv(viewpoint) if viewpoint is not None else np.eye(4)
    return float((inverse @ pose[:, 3])["xyz".index(axis)])


def _by_holder_label(kb: KnowledgeBase, candidates: Candidates, word: str) -> bool:
    """Level in the map's frame, "the right can" may still name the one on the table
    labelled "right table": keep the candidates in or on a thing whose label has the
    word, lower the others, and say so. False (nothing changed) when none or all are."""
    from rdflib import RDFS

    from homekb.kb.computables import IN, ON

    said: dict[URIRef, str] = {}
    for iri in candidates:
        for prop in (ON, IN):
            for holder in kb.derived.objects(iri, prop):
                label = str(kb.map.value(holder, RDFS.label) or "")
                if word.removesuffix("most") in label.lower().split():
                    said[iri] = f"{'on' if prop == ON else 'in'} the {label} " \
                                f"({local_name(str(holder))})"
    if not said or len(said) == len(candidates):
        return False
    for iri, (conf, why, cls) in list(candidates.items()):
        if iri in said:
            candidates[iri] = (conf, f"{why}; {said[iri]}", cls)
        else:
            candidates[iri] = (conf * NOT_MEANT,
                               f"{why}; not on or in the {word.removesuffix('most')} one", cls)
    return True


def _pick(candidates: Candidates, measured: dict[URIRef, float], meant: str,
          not_meant: str, same: Callable[[float, float], bool]) -> None:
    """Keep the candidates whose measure is the largest, or the ``same`` as it (a tie,
    which the answer then names); lower the others."""
    best = max(measured.values())
    chosen = {i for i, v in measured.items() if same(v, best)}
    for iri, (conf, why, cls) in list(candidates.items()):
        if iri in chosen:
            candidates[iri] = (conf, f"{why}; {meant}", cls)
        else:
            candidates[iri] = (conf * NOT_MEANT, f"{why}; {not_meant}", cls)


def _measure(kb: KnowledgeBase, iri: URIRef, word: str, viewpoint: np.ndarray | None
             ) -> float | None:
    """The measure ``word`` ranks by, signed so that the one meant has the largest."""
    if word in POSITION_WORDS:
        axis, sign = POSITION_WORDS[word]
        value = _position(kb, iri, axis, viewpoint)
    elif word in MASS_WORDS:
        sign = MASS_WORDS[word][0]
        value = mass_of(kb, iri)
    else:
        kind, sign, _ = SIZE_WORDS[word]
        value = size_of(kb, iri, kind)
    return None if value is None else value * sign


def _footprint(kb: KnowledgeBase, iri: URIRef) -> tuple[np.ndarray, np.ndarray] | None:
    """The x-y bounds of ``iri``'s box in the map frame."""
    from homekb.kb.computables import relations_of

    box = relations_of(kb).box(iri)
    if box is None:
        return None
    extents = np.abs(box.rotation) @ box.half
    return box.center[:2] - extents[:2], box.center[:2] + extents[:2]


def _overlap(a: tuple[np.ndarray, np.ndarray], b: tuple[np.ndarray, np.ndarray]) -> bool:
    """Whether two x-y bounds overlap by more than :data:`SAME_POSITION`."""
    return bool(np.all(a[0] < b[1] - SAME_POSITION) and np.all(b[0] < a[1] - SAME_POSITION))


def stack(kb: KnowledgeBase, candidates: list[URIRef]) -> list[URIRef]:
    """The most candidates that stand one over another (footprints overlapping, in a
    chain): the drawers of one chest, not the tall pull-out beside it; one candidate
    when no two overlap."""
    boxes = {i: b for i in candidates if (b := _footprint(kb, i)) is not None}
    groups: list[set[URIRef]] = []
    for iri, box in boxes.items():
        joined = [g for g in groups if any(_overlap(box, boxes[o]) for o in g)]
        groups = [g for g in groups if g not in joined] + [{iri}.union(*joined)]
    return sorted(max(groups, key=len, default=set()), key=str)


def _apply_ordinal(kb: KnowledgeBase, candidates: Candidates, said: str, end: str | None,
                   viewpoint: np.ndarray | None) -> None:
    """Lower, in place, the candidates ``said`` (an :data:`ORDINAL_WORDS` word) does not
    pick out, counted from ``end`` (a position word; none: from the top, for furniture
    of which some stand one over another, else not counted). Counted up or down, only
    the biggest stack counts; those at one height or place (within
    :data:`SAME_POSITION`) count as one. None is meant past the last one."""
    pile = stack(kb, list(candidates))
    if end is None:
        from homekb.kb.grounding import lexicon
        from homekb.kb.namespaces import HOMEKB

        things = lexicon(kb).descendants([HOMEKB.EverydayObject])
        if len(pile) < 2 or any(cls in things for _conf, _why, cls in candidates.values()):
            return  # "the second cup": from where is not known (the answer says so)
        end = "top"
    pool = pile if POSITION_WORDS[end][0] == "z" and len(pile) > 1 else list(candidates)
    measured = {i: v for i in pool if (v := _measure(kb, i, end, viewpoint)) is not None}
    levels: list[list[URIRef]] = []
    for iri in sorted(measured, key=lambda i: (-measured[i], str(i))):
        if levels and measured[levels[-1][0]] - measured[iri] <= SAME_POSITION:
            levels[-1].append(iri)
        else:
            levels.append([iri])
    chosen: list[URIRef] = []
    if said == "middle" and len(levels) > 2:  # of two, neither is in the middle
        half = len(levels) // 2
        chosen = levels[half] if len(levels) % 2 else levels[half - 1] + levels[half]
    elif said == "last" and levels:
        chosen = levels[-1]
    elif said == "penultimate" and len(levels) > 1:
        chosen = levels[-2]
    elif said in ORDINALS and ORDINALS[said] <= len(levels):
        chosen = levels[ORDINALS[said] - 1]
    meant = f"the {said}" + ("" if said == "middle" else
                             f" from the {_END_SAID.get(end, end)}")
    for iri, (conf, why, cls) in list(candidates.items()):
        if not chosen:
            del candidates[iri]  # "the fifth drawer" of four: none is meant
        elif iri in chosen:
            candidates[iri] = (conf, f"{why}; {meant}", cls)
        else:
            candidates[iri] = (conf * NOT_MEANT, f"{why}; not {meant}", cls)


def apply_extremes(kb: KnowledgeBase, candidates: Candidates, attributes: list[str],
                   viewpoint: np.ndarray | None) -> None:
    """Lower, in place, the confidence of the candidates a position or size word of
    ``attributes`` does not pick out, and give each candidate's reason the word's
    verdict. A word weighs only when at least two candidates have the pose or box it
    measures; candidates without one then count as not picked out. An ordinal ("the
    second drawer (from the top)", "the middle one", "the last") counts them from one
    end (:func:`_apply_ordinal`), and the position word is that end."""
    said = next((w for w in attributes if w in ORDINAL_WORDS), None)
    if said in ORDINALS and ORDINALS[said] > len(candidates):
        candidates.clear()  # "the second cup on the coffee table", with one there
        return
    if said is not None and len(candidates) > 1:
        end = next((w for w in attributes if w in POSITION_WORDS and w != said), None)
        _apply_ordinal(kb, candidates, said, end, viewpoint)
        attributes = [w for w in attributes if w not in (said, end)]
    for word in attributes:
        if len(candidates) < 2 or word not in POSITION_WORDS and word not in SIZE_WORDS \
                and word not in MASS_WORDS:
            continue
        measured = {iri: value for iri in candidates
                    if (value := _measure(kb, iri, word, viewpoint)) is not None
                    and (word in POSITION_WORDS or value != 0)}
        if len(measured) < 2:
            continue
        if word in POSITION_WORDS:
            best = max(measured.values())
            if len(measured) == len(candidates) \
                    and all(v >= best - SAME_POSITION for v in measured.values()):
                if _by_holder_label(kb, candidates, word):
                    continue
                level = ALL_LEVEL.format(_LEVEL_SAID[POSITION_WORDS[word]])
                for iri, (conf, why, cls) in list(candidates.items()):
                    candidates[iri] = (conf, f"{why}; {level}", cls)
                continue
            meant = f"the {word}most" if word in ("left", "right") else f"the {word} one"
            _pick(candidates, measured, meant, f"not the {word} one",
                  lambda v, best: v >= best - SAME_POSITION)
            continue
        if word in MASS_WORDS:
            most = MASS_WORDS[word][1]
            _pick(candidates, measured, f"the {most}", f"not the {most}",
                  lambda v, best: v >= best - 1e-9)
            continue
        sizes = [abs(v) for v in measured.values()]
        if max(sizes) / min(sizes) <= SAME_SIZE:
            for iri, (conf, why, cls) in list(candidates.items()):
                candidates[iri] = (conf, f"{why}; {ALL_SAME_SIZE} ({word}?)", cls)
            continue
        most = SIZE_WORDS[word][2]
        _pick(candidates, measured, f"the {most}", f"not the {most}",
              lambda v, best: abs(v) * SAME_SIZE >= abs(best) if best > 0
              else abs(v) <= abs(best) * SAME_SIZE)


#: The phrases of "the cup closest to the sofa" and the relation each ranks by.
RANK_PHRASES = {"closest to": "nearest", "nearest to": "nearest", "farthest from": "farthest",
                "furthest from": "farthest",
                # of several, the one "closer" is the closest ("which cup is closer to ...")
                "closer to": "nearest", "nearer to": "nearest", "farther from": "farthest",
                "further from": "farthest"}
#: Each ranking relation: the sign that makes the one meant the largest, and its word.
DISTANCE_RELATIONS = {"nearest": (-1, "nearest"), "farthest": (1, "farthest")}
#: Gaps within this many metres of each other are the same distance.
SAME_DISTANCE = 0.02


def distances_to(kb: KnowledgeBase, subjects: list[URIRef], landmarks: list[URIRef]
                 ) -> dict[URIRef, tuple[float, URIRef]]:
    """Each subject's gap (m) to the nearest of ``landmarks`` (between the boxes' closest
    points) and that landmark, for the subjects that have a box and are no landmark."""
    from homekb.kb.directional import gaps

    found: dict[URIRef, tuple[float, URIRef]] = {}
    for landmark in landmarks:
        for iri, gap in gaps(kb, subjects, landmark).items():
            if iri not in landmarks and (iri not in found or gap < found[iri][0]):
                found[iri] = (gap, landmark)
    return found


def by_distance(subjects: list[URIRef], distances: dict[URIRef, tuple[float, URIRef]],
                relation: str) -> list[URIRef]:
    """The subjects with a distance (:func:`distances_to`), the one ``relation`` means
    first (the nearest, or the farthest), ties by name."""
    sign = DISTANCE_RELATIONS[relation][0]
    return sorted((i for i in subjects if i in distances),
                  key=lambda i: (-sign * distances[i][0], str(i)))


def apply_distance(kb: KnowledgeBase, candidates: Candidates, relation: str,
                   landmarks: list[URIRef], count: int = 1) -> None:
    """Lower, in place, the confidence of the candidates that are not the ``count``
    nearest to (or farthest from) the ``landmarks``, by :func:`distances_to`; those as
    near as the last one meant (within :data:`SAME_DISTANCE`) are meant too, and a
    candidate with no box, or itself a landmark, is not. Only the candidates still
    meant are ranked (of "the top drawer closest to the oven", the top one): the
    others keep their lower confidence, and all give their distance in the reason."""
    sign, said = DISTANCE_RELATIONS[relation]
    top = max((conf for conf, _why, _cls in candidates.values()), default=0.0)
    meant = [iri for iri, (conf, _why, _cls) in candidates.items() if conf > NOT_MEANT * top]
    distances = distances_to(kb, list(candidates), landmarks)
    ranked = by_distance(meant, distances, relation)
    if len(ranked) < 2:
        chosen = set(ranked)
    else:
        last = distances[ranked[min(count, len(ranked)) - 1]][0]
        chosen = {i for i in ranked if sign * (distances[i][0] - last) >= -SAME_DISTANCE}
    tied = len(chosen) > count
    for iri, (conf, why, cls) in list(candidates.items()):
        away = f"{distances[iri][0]:.2f} m from {local_name(str(distances[iri][1]))}" \
            if iri in distances else "no known distance"
        if iri in chosen:
            verdict = f"as {said} as another" if tied else f"the {said}"
            candidates[iri] = (conf, f"{why}; {verdict}, {away}", cls)
        else:
            candidates[iri] = (conf * NOT_MEANT, f"{why}; not the {said}, {away}", cls)


__all__ = ["ALL_LEVEL", "ALL_SAME_SIZE", "DISTANCE_RELATIONS", "MASS_WORDS", "ORDINAL_WORDS",
           "ORDINALS", "POSITION_WORDS", "RANK_PHRASES", "SAME_DISTANCE", "SIZE_WORDS",
           "apply_distance", "apply_extremes", "by_distance", "distances_to", "mass_of",
           "size_of", "stack"]
