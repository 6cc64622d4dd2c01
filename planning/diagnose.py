"""Why a household goal cannot be reached, found before the planner runs.

:func:`diagnose` checks a :class:`~homekb.planning.problem.HouseholdProblem`'s goal
against what never changes while the robot works (sizes, base places, paths,
joints) and names the reasons it cannot hold in any reachable state:

- ``no-fit``: an object fits none of the containers the goal allows (too large
  for the interior in every allowed orientation, or too little room left);
- ``cannot-open``: a closed container whose joint has no range or no front or
  handle to pull, so nothing goes in or comes out;
- ``no-door``: a goal asks to close a container that has nothing to close;
- ``unreachable``: a piece of furniture with no free base place in front of it,
  or whose base place no collision-free path reaches from the robot's place;
- ``not-located``: an object in or on no furniture of the map (on the floor, or
  with no pose), so no base place reaches it;
- ``full``: a container with room for no more objects.

A formula fails when an ``and`` has a failing part or every part of an ``or``
fails; the reasons found are reported, each naming the object, furniture and
place at fault. An empty answer does not promise a plan, only that none of these
reasons applies; the planner decides the rest.
"""

from __future__ import annotations

from dataclasses import dataclass

from rdflib import URIRef

from homekb.kb.namespaces import local_name
from homekb.planning.goals import And, Atom, Formula, Not
from homekb.planning.problem import HouseholdProblem


@dataclass(frozen=True)
class Reason:
    """One reason a goal cannot be reached: its kind, the individual at fault, a message."""

    kind: str
    subject: str
    message: str

    def to_dict(self) -> dict[str, str]:
        return {"kind": self.kind, "subject": self.subject, "message": self.message}


def _name(iri: URIRef) -> str:
    return local_name(str(iri))


def _reach(hp: HouseholdProblem, furnishing: URIRef) -> list[Reason]:
    """Reasons the robot cannot work at ``furnishing``."""
    basemap = hp.basemap
    if furnishing in basemap.unplaced:
        return [Reason("unreachable", str(furnishing), basemap.unplaced[furnishing])]
    base = basemap.base_of.get(furnishing)
    if base is None:
        return [Reason("unreachable", str(furnishing),
                       f"{_name(furnishing)} has no base place")]
    start = basemap.start
    if start is not None and base != start and basemap.distance(start, base) is None:
        return [Reason("unreachable", str(furnishing),
                       f"no collision-free path leads from the robot's place to "
                       f"{_name(base)}, in front of {_name(furnishing)}")]
    return []


def _accessible(hp: HouseholdProblem, container: URIRef) -> list[Reason]:
    """Reasons nothing can go into or come out of ``container`` (closed for good)."""
    if not hp.is_open.get(container, True) and container not in hp.openable:
        why = hp.unopenable.get(container, "it has no joint the robot can move")
        return [Reason("cannot-open", str(container),
                       f"{_name(container)} is closed and cannot be opened: {why}")]
    return []


def _pickable(hp: HouseholdProblem, obj: URIRef) -> list[Reason]:
    if obj in hp.held:
        return []  # in the hand already
    where = hp.location.get(obj)
    if where is None:
        return [Reason("not-located", str(obj),
                       f"{_name(obj)} is in or on no furniture of the map, so no base "
                       "place reaches it")]
    relation, place = where
    reasons = _reach(hp, place)
    if relation == "in":
        reasons += _accessible(hp, place)
    return reasons


def _atom(hp: HouseholdProblem, atom: Atom) -> list[Reason]:
    pred, args = atom.predicate, atom.args
    if pred in ("in", "on"):
        obj, place = args
        if hp.location.get(obj) == (pred, place):
            return []
        reasons = _pickable(hp, obj)
        reasons += _reach(hp, place)
        if pred == "in":
            reasons += _accessible(hp, place)
            answer = hp.fit.get((obj, place))
            if answer is not None and not answer.fits:
                reasons.append(Reason("no-fit", str(obj), answer.reason))
            elif hp.capacity.get(place) == 0:
                reasons.append(Reason("full", str(place),
                                      f"{_name(place)} has room for no more objects"))
        return reasons
    if pred == "opened":
        container = args[0]
        if hp.is_open.get(container, False):
            return []
        return _reach(hp, container) + _accessible(hp, container)
    if pred == "holding":
        return _pickable(hp, args[0])
    return []


def _negated(hp: HouseholdProblem, atom: Atom) -> list[Reason]:
    if atom.predicate == "opened":
        container = atom.args[0]
        if not hp.is_open.get(container, False):
            return []
        if container not in hp.openable:
            return [Reason("no-door", str(container),
                           f"{_name(container)} has nothing to close")]
        return _reach(hp, container)
    if atom.predicate in ("in", "on"):
        obj, place = atom.args
        if hp.location.get(obj) != (atom.predicate, place):
            return []
        return _pickable(hp, obj)
    return []


def _unique(reasons: list[Reason]) -> list[Reason]:
    seen: set[Reason] = set()
    out = []
    for r in reasons:
        if r not in seen:
            seen.add(r)
            out.append(r)
    return out


def _formula(hp: HouseholdProblem, formula: Formula) -> list[Reason]:
    if isinstance(formula, Atom):
        return _atom(hp, formula)
    if isinstance(formula, Not):
        if isinstance(formula.arg, Atom):
            return _negated(hp, formula.arg)
        return []  # a negated compound: not checked
    parts = [_formula(hp, f) for f in formula.args]
    if isinstance(formula, And):
        return _unique([r for p in parts for r in p])
    if all(parts):
        reasons = _unique([r for p in parts for r in p])
        subjects = {a.args[0] for a in formula.args if isinstance(a, Atom)}
        if len(subjects) == 1 and all(isinstance(a, Atom) and a.predicate in ("in", "on")
                                      for a in formula.args):
            obj = next(iter(subjects))
            places = ", ".join(_name(a.args[1]) for a in formula.args)  # type: ignore[union-attr]
            summary = Reason("no-place", str(obj),
                             f"{_name(obj)} can go to none of its allowed places ({places})")
            return [summary, *reasons]
        return reasons
    return []


def diagnose(hp: HouseholdProblem) -> list[Reason]:
    """The reasons the problem's goal cannot be reached (empty when none is found)."""
    goals = hp.problem.goals
    if not goals:
        return []
    formula = hp.goal_formula
    if formula is None:
        return []
    return _formula(hp, formula)
