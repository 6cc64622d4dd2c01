"""Monitoring: what a plan step should have changed, and whether the KB says it did.

The plan-and-execute loop (:mod:`homekb.executor.run`) reads the simulation back
into the KB after every step (:func:`homekb.executor.state.read_back`, which also
recomputes the spatial relations) and then asks this module two questions:

* **expected effects** (:func:`expected_effects`): the plan action's PDDL effects,
  with the action's actual arguments put in, as facts about KB individuals. Only
  facts the KB can observe are kept:

  - ``(in o c)`` and ``(on o s)``: the computables (``in-ContGeneric``,
    ``on-Physical``, also through the parts of a container), as for the planner's
    initial state. The *negated* ones that a pick asserts are not checked: a
    lifted object can still lie within a drawer's box, and ``(holding o)`` says
    what matters;
  - ``(opened c)``: the values of the container's own joints, as the planner reads
    them (:func:`homekb.planning.problem.is_opened`), both ways;
  - ``(holding o)`` and ``(hand-free)``: ``homekb:holding`` of the robot, both ways;
  - ``(robot-at p)``: the base stands within ``PLACE_TOLERANCE`` of where it
    drove for ``p``.

  Counting and bookkeeping facts (``free``, ``stowed``, costs) are not about the
  world and are left out;
* **checks** (:func:`check`): each expected fact evaluated in the KB; every fact
  that does not hold is a :class:`Mismatch`, with a sentence saying what the KB
  shows instead.

:func:`evaluate` and :func:`unmet` evaluate a whole goal formula (``and``, ``or``,
``not`` over the same predicates) in the KB: that is the final verification of a
run against the simulated state. :func:`unmodelled_problem` finds, before a step
runs, what the planner does not model and no retry can change: an object the
hand cannot grasp (too wide for the fingers, heavier than the arm's payload), a
container the world has no joint for, an object the world does not have.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

from rdflib import RDF, Literal, URIRef
from rdflib.namespace import XSD

from homekb.executor.primitives import boxed_in_problem, rim_graspable
from homekb.executor.robot import GRASP_OPENING
from homekb.executor.state import HOLDING, ROBOT
from homekb.executor.world import World
from homekb.kb.computables import IN, ON
from homekb.kb.namespaces import local_name
from homekb.kb.observe import NON_DETECTION, NOT_SEEN_IN, NOT_SEEN_OBJECT, NOT_SEEN_TIME
from homekb.kb.store import KnowledgeBase
from homekb.kb.verify import wholes
from homekb.planning.goals import And, Atom, Formula, Not, Or
from homekb.planning.problem import STUCK, TRUE_LITERAL, HouseholdProblem, is_opened

#: Predicates whose truth the KB can tell after a read-back.
OBSERVABLE = frozenset({"in", "on", "opened", "holding", "hand-free", "robot-at"})
#: A base within this distance (metres) of where it drove for a place stands at the place.
PLACE_TOLERANCE = 0.30
#: The most the arm lifts (kg): the Franka Panda's rated payload.
PAYLOAD = 3.0


@dataclass(frozen=True)
class Expectation:
    """A fact a step should make true (``value``) or false, about KB individuals."""

    predicate: str
    args: tuple[URIRef, ...]
    value: bool = True

    def __str__(self) -> str:
        text = "(" + " ".join([self.predicate, *(local_name(str(a)) for a in self.args)]) + ")"
        return text if self.value else f"(not {text})"


@dataclass(frozen=True)
class Mismatch:
    """An expected fact that the KB, read back from the simulation, does not show."""

    expected: Expectation
    observed: str

    def __str__(self) -> str:
        return f"expected {self.expected}, but {self.observed}"


@dataclass
class Context:
    """What a fact about the robot's place is checked against: where the base is, and
    where it drove for each place it navigated to."""

    robot_xy: tuple[float, float] | None = None
    place_xy: dict[URIRef, tuple[float, float]] | None = None


# ------------------------------------------------------------------ effects
def step_arguments(hp: HouseholdProblem, action_instance: Any) -> list[URIRef | None]:
    """The IRIs of a plan action's arguments (None for counts and other non-KB objects)."""
    return [hp.names.get(p.object().name) for p in action_instance.actual_parameters]


def expected_effects(hp: HouseholdProblem, action_instance: Any) -> list[Expectation]:
    """The observable effects of one plan action, with its arguments put in.

    Negated ``in`` and ``on`` (a pick's) are left out (see the module docstring), and
    so are ``robot-at`` negations (the base left the place it came from).
    """
    action = action_instance.action
    binding = {param.name: arg for param, arg in
               zip(action.parameters, action_instance.actual_parameters, strict=True)}
    found: list[Expectation] = []
    for effect in action.effects:
        if not effect.fluent.is_fluent_exp() or not effect.value.is_bool_constant():
            continue  # costs and other numbers
        name = effect.fluent.fluent().name
        if name not in OBSERVABLE:
            continue
        value = bool(effect.value.bool_constant_value())
        if not value and name in ("in", "on", "robot-at"):
            continue
        args: list[URIRef] = []
        for arg in effect.fluent.args:
            node = binding[arg.parameter().name] if arg.is_parameter_exp() else arg
            iri = hp.names.get(node.object().name) if node.is_object_exp() else None
            if iri is None:
                break
            args.append(iri)
        else:
            found.append(Expectation(name, tuple(args), value))
    return found


# ------------------------------------------------------------------ facts
def located(kb: KnowledgeBase, obj: URIRef, relation: str) -> set[URIRef]:
    """What ``obj`` is ``in`` (or ``on``) by the computables, with the wholes of each
    (an object in a drawer of a cupboard is in the cupboard too)."""
    predicate = IN if relation == "in" else ON
    direct = {o for o in kb.derived.objects(obj, predicate) if isinstance(o, URIRef)}
    found = set(direct)
    for holder in direct:
        found.update(w for w in wholes(kb, holder) if isinstance(w, URIRef))
    return found


def held(kb: KnowledgeBase) -> set[URIRef]:
    """What the KB says the robot holds."""
    return {o for o in kb.dataset.objects(ROBOT, HOLDING) if isinstance(o, URIRef)}


def holds(kb: KnowledgeBase, predicate: str, args: Sequence[URIRef],
          context: Context | None = None) -> bool:
    """Whether a fact holds in the KB now (after a read-back)."""
    if predicate in ("in", "on"):
        return args[1] in located(kb, args[0], predicate)
    if predicate == "opened":
        return is_opened(kb, args[0])
    if predicate == "holding":
        return args[0] in held(kb)
    if predicate == "hand-free":
        return not held(kb)
    if predicate == "robot-at":
        if context is None or context.robot_xy is None:
            return True
        target = (context.place_xy or {}).get(args[0])
        if target is None:
            return True
        return math.dist(context.robot_xy, target) <= PLACE_TOLERANCE
    raise ValueError(f"cannot observe ({predicate} ...)")


def describe(kb: KnowledgeBase, predicate: str, args: Sequence[URIRef],
             context: Context | None = None) -> str:
    """What the KB shows about a fact's subject, for a mismatch message."""
    name = local_name(str(args[0])) if args else ""
    if predicate in ("in", "on"):
        where = sorted(local_name(str(o)) for o in located(kb, args[0], "in")) or []
        on = sorted(local_name(str(o)) for o in located(kb, args[0], "on"))
        parts = ([f"in {', '.join(where)}"] if where else []) + (
            [f"on {', '.join(on)}"] if on else [])
        pose = kb.pose(args[0])
        at = "" if pose is None else " at ({:.2f}, {:.2f}, {:.2f})".format(*pose[:3, 3])
        if args[0] in held(kb):
            return f"the hand holds {name}"
        return f"{name} is {' and '.join(parts) if parts else 'in or on nothing'}{at}"
    if predicate == "opened":
        return f"{name} is {'open' if is_opened(kb, args[0]) else 'closed'}"
    if predicate in ("holding", "hand-free"):
        now = sorted(local_name(str(o)) for o in held(kb))
        return f"the hand holds {', '.join(now)}" if now else "the hand is empty"
    if predicate == "robot-at" and context is not None and context.robot_xy is not None:
        return "the base stands at ({:.2f}, {:.2f})".format(*context.robot_xy)
    return "it does not hold"


def check(kb: KnowledgeBase, expectations: Iterable[Expectation],
          context: Context | None = None) -> list[Mismatch]:
    """The expected facts that do not hold in the KB, each with what it shows."""
    mismatches = []
    for expected in expectations:
        if holds(kb, expected.predicate, expected.args, context) != expected.value:
            mismatches.append(Mismatch(expected, describe(kb, expected.predicate,
                                                          expected.args, context)))
    return mismatches


# ------------------------------------------------------------------ goals
def evaluate(kb: KnowledgeBase, formula: Formula | None) -> bool:
    """Whether a goal formula holds in the KB (an empty goal always does)."""
    if formula is None:
        return True
    if isinstance(formula, Atom):
        return holds(kb, formula.predicate, formula.args)
    if isinstance(formula, Not):
        return not evaluate(kb, formula.arg)
    if isinstance(formula, And):
        return all(evaluate(kb, f) for f in formula.args)
    if isinstance(formula, Or):
        return any(evaluate(kb, f) for f in formula.args)
    raise TypeError(f"not a goal formula: {formula!r}")


def unmet(kb: KnowledgeBase, formula: Formula | None) -> list[str]:
    """The parts of a goal formula's top-level conjunction that do not hold, as text."""
    if formula is None:
        return []
    parts = formula.args if isinstance(formula, And) else (formula,)
    return [str(part) for part in parts if not evaluate(kb, part)]


# ------------------------------------------------------------------ before a step
def grasp_problem(world: World, obj: URIRef, container: URIRef | None = None) -> str | None:
    """Why the hand cannot grasp ``obj`` whatever it tries (None when it may): too wide
    between the fingers at every yaw and too thick for a grasp by its rim (a plate's),
    heavier than the arm's payload, or too wide and in a ``container`` (no edge to take it
    by its rim over)."""
    info = world.objects.get(obj)
    name = local_name(str(obj))
    if info is None:
        return f"the simulation has no {name}"
    opening = GRASP_OPENING
    narrowest = min(info.size[0], info.size[1])  # across a box at any yaw, or a cylinder
    if narrowest > opening and not rim_graspable(info.size):
        return (f"{name} is {narrowest:.2f} m across at its narrowest; the hand opens "
                f"{opening:.2f} m")
    if info.mass > PAYLOAD:
        return f"{name} weighs {info.mass:.1f} kg; the arm lifts at most {PAYLOAD:.1f} kg"
    if narrowest > opening and container is not None:
        return boxed_in_problem(name, info.size, local_name(str(container)))
    return None


def unmodelled_problem(world: World, action: str, args: Sequence[URIRef | None]
                       ) -> str | None:
    """What makes a step impossible that the planner does not know and no retry changes
    (see the module docstring), or None."""
    if action in ("pick-up", "pick-from"):
        return grasp_problem(world, args[0],  # type: ignore[arg-type]
                             args[1] if action == "pick-from" else None)
    if action in ("open", "close"):
        container = args[0]
        art = world.articulation_of(container)  # type: ignore[arg-type]
        if art is None:
            return (f"the simulated world has no joint for {local_name(str(container))} "
                    "(its URDF or model lacks the link the KB names)")
        if art.handle_local is None:
            return f"{local_name(str(container))} has no handle in the simulated world"
    if action in ("place-in", "place-on"):
        target = args[1]
        if target not in world.bodies and target not in world.box_links:
            return (f"the simulated world has nothing for {local_name(str(target))} "
                    "(its URDF or model lacks the link the KB names)")
    return None


# ------------------------------------------------------------------ records
def record_not_seen(kb: KnowledgeBase, obj: URIRef, places: Iterable[URIRef],
                    when: float) -> None:
    """Tell the KB that ``obj`` was looked for at ``places`` and not seen (the
    ``homekb:NonDetection`` record of :mod:`homekb.kb.observe`)."""
    record = URIRef(f"{obj}_HomekbNotSeen")
    with kb.transaction():
        kb.forget(record, None, None)
        kb.tell(record, RDF.type, NON_DETECTION)
        kb.tell(record, NOT_SEEN_OBJECT, obj)
        for place in places:
            kb.tell(record, NOT_SEEN_IN, place)
        kb.tell(record, NOT_SEEN_TIME, Literal(float(when), datatype=XSD.double))


def forget_not_seen(kb: KnowledgeBase, obj: URIRef) -> None:
    """Drop ``obj``'s not-seen record (it was seen again)."""
    kb.forget(URIRef(f"{obj}_HomekbNotSeen"), None, None)


def record_stuck(kb: KnowledgeBase, joint: URIRef) -> None:
    """Tell the KB that ``joint`` does not move (the planner then leaves its container
    closed, see :data:`homekb.planning.problem.STUCK`)."""
    kb.tell(joint, STUCK, TRUE_LITERAL)


__all__ = ["Context", "Expectation", "Mismatch", "OBSERVABLE", "PAYLOAD", "check",
           "describe", "evaluate", "expected_effects", "forget_not_seen", "grasp_problem",
           "held", "holds", "located", "record_not_seen", "record_stuck", "step_arguments",
           "unmet", "unmodelled_problem"]
