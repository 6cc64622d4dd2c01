"""Colour words and the RGB values they stand for, shared by home files and grounding.

A map records an object's colour as KnowRob does, ``knowrob:mainColorOfObject`` "r g b a"
(each in [0, 1]); "the red cup" compares that with :data:`COLOURS`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from rdflib import URIRef

from homekb.kb.namespaces import KNOWROB

if TYPE_CHECKING:
    from homekb.kb.store import KnowledgeBase

COLOURS: dict[str, tuple[float, float, float]] = {
    "red": (1, 0, 0), "green": (0, 0.6, 0), "blue": (0, 0, 1), "yellow": (1, 1, 0),
    "black": (0, 0, 0), "white": (1, 1, 1), "grey": (0.5, 0.5, 0.5), "gray": (0.5, 0.5, 0.5),
    "brown": (0.55, 0.35, 0.15), "pink": (1, 0.6, 0.75), "purple": (0.5, 0, 0.5),
    "violet": (0.5, 0, 0.5), "orange": (1, 0.55, 0), "silver": (0.75, 0.75, 0.75),
    "golden": (0.85, 0.65, 0.1), "beige": (0.9, 0.85, 0.7), "turquoise": (0.25, 0.88, 0.82),
}


def nearest_colour(rgb: tuple[float, ...]) -> str:
    """The colour word whose RGB value is nearest ``rgb``."""
    return min(COLOURS, key=lambda name: sum((a - b) ** 2 for a, b in
                                             zip(COLOURS[name], rgb, strict=False)))


def colour_literal(rgb: tuple[float, float, float]) -> str:
    """KnowRob's text for an opaque colour: ``"1 0 0 1"``."""
    return " ".join(f"{v:g}" for v in (*rgb, 1))


def colour_of(kb: KnowledgeBase, iri: URIRef) -> tuple[float, ...] | None:
    """The individual's ``knowrob:mainColorOfObject`` as (r, g, b), or None when the map
    records none (or something that is no colour)."""
    value = kb.dataset.value(iri, KNOWROB.mainColorOfObject)
    if value is None:
        return None
    try:
        numbers = [float(x) for x in str(value).replace(",", " ").split()]
    except ValueError:
        return None
    return tuple(numbers[:3]) if len(numbers) >= 3 else None
