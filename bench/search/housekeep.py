"""Where people put things: the Housekeep train/val annotations, read in place.

Source: ``../shared/data/housekeep/annotations_trainval.csv`` (yashkant/housekeep,
MIT): for 137 train/val objects and 128 (room, receptacle) pairs, how many of 10
annotators ranked the receptacle a correct place (``n_correct``), a place where the
object would be misplaced but found (``n_misplaced``), or implausible. The test
split of objects is not in the file, and nothing here looks for it.

The benchmark uses these human judgements as the *world*: where the generated homes
put objects. The search strategies never see them; their priors come from ProcTHOR
and the ontology (:mod:`homekb.planning.priors`). So the benchmark does not grade
the priors against themselves.

Objects are grounded in the ontology with :func:`homekb.kb.grounding.ground` (the
ontology's names only, no WordNet), keeping readings of confidence >= 0.9 for
everyday-object classes that have a typical size; of several objects grounding to one
class the first (by name) is kept.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from rdflib import URIRef

from homekb.kb.fit import typical_size
from homekb.kb.grounding import ground
from homekb.kb.namespaces import HOMEKB
from homekb.kb.store import KnowledgeBase

DATA = Path(__file__).resolve().parents[2].parent / "shared" / "data" / "housekeep"
CSV = DATA / "annotations_trainval.csv"
MIN_CONFIDENCE = 0.9


@dataclass(frozen=True)
class Judgement:
    """How many annotators found (room, receptacle) correct / misplaced for an object."""

    room: str
    receptacle: str
    correct: int
    misplaced: int


@lru_cache(maxsize=1)
def rows() -> tuple[dict, ...]:
    """The CSV rows (train and val only: that is all the file has)."""
    if not CSV.is_file():
        raise FileNotFoundError(f"{CSV}: the Housekeep annotations are not there")
    with CSV.open(encoding="utf-8", newline="") as stream:
        return tuple(r for r in csv.DictReader(stream) if r["split"] in ("train", "val"))


@lru_cache(maxsize=1)
def room_receptacles() -> dict[str, frozenset[str]]:
    """The receptacles Housekeep has in each room type."""
    found: dict[str, set[str]] = {}
    for r in rows():
        found.setdefault(r["room"], set()).add(r["receptacle"])
    return {room: frozenset(v) for room, v in found.items()}


@lru_cache(maxsize=1)
def judgements() -> dict[str, tuple[Judgement, ...]]:
    """Per object, its judgements over all (room, receptacle) pairs."""
    found: dict[str, list[Judgement]] = {}
    for r in rows():
        found.setdefault(r["object"], []).append(
            Judgement(r["room"], r["receptacle"], int(r["n_correct"]), int(r["n_misplaced"])))
    return {o: tuple(v) for o, v in found.items()}


def grounded_objects(kb: KnowledgeBase) -> dict[str, URIRef]:
    """Housekeep objects that ground to an everyday-object class with a typical size
    (one object per class), name -> class."""
    out: dict[str, URIRef] = {}
    used: set[URIRef] = set()
    for name in sorted(judgements()):
        readings = ground(kb, name.replace("_", " "), [HOMEKB.EverydayObject], wordnet=False,
                          limit=1)
        if not readings or readings[0].confidence < MIN_CONFIDENCE:
            continue
        cls = readings[0].cls
        if cls in used or typical_size(kb, cls) is None:
            continue
        used.add(cls)
        out[name] = cls
    return out


__all__ = ["CSV", "Judgement", "grounded_objects", "judgements", "room_receptacles", "rows"]
