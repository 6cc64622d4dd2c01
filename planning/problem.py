"""Planning problems from the knowledge base's current state, for the household domain.

:func:`build_problem` reads ``domains/household.pddl`` with unified-planning's
PDDL reader and fills in a problem from the KB:

- **objects and types**: the movable objects (:func:`homekb.kb.verify.movable_objects`)
  are ``item``\\ s, the furniture that holds or supports them ``furnishing``\\ s;
  each gets its ontology class as its PDDL type, under ``item``
  (``homekb:EverydayObject``) or ``furnishing`` (``homekb:Furnishing``). The class
  hierarchy is flattened: an object's class climbs its shortest
  ``rdfs:subClassOf`` path to the root, and of the classes on those paths only the
  objects' own classes and the ones where paths branch are kept (Cup and
  DinnerPlate under FoodVessel, FoodVessel under item), so the PDDL types stay few
  and still group what the ontology groups;
- **init**: ``(in o c)`` and ``(on o s)`` from the computables (innermost container
  first; an object inside is not also "on"), ``(opened c)`` when one of the
  container's own joints is not closed (:func:`is_opened`, :func:`own_openings`: a
  kitchen island does not open with one of its drawers), ``(openable c)`` for a
  container with such a joint that has a range and a front or handle to pull (and
  is not stuck),
  ``(robot-at p)`` for the robot's place, ``(holding o)`` for what a robot
  individual holds (``homekb:holding``; else ``(hand-free)``), ``(reachable f p)``
  for each piece of furniture and its base place, ``(path a b)`` and ``(distance a b)`` (centimetres
  of the shortest collision-free path, :mod:`homekb.planning.navigation`),
  ``(fits o c)`` precomputed with :mod:`homekb.kb.fit`'s rules for the pairs the
  goal can use, and capacity (``roomy``, or ``free`` places counted in ``count``
  objects when the container cannot take all that may go in);
- **goal**: from :mod:`homekb.planning.goals`; tidy becomes one disjunction per
  object over the storage places it fits. Every container that starts closed must
  be closed again at the end (a robot leaves doors as it found them) unless the
  goal says otherwise.

Names: unified-planning objects are named by the KB individuals' local names;
:meth:`HouseholdProblem.iri` maps a PDDL name (as the writer spells it) back to the
IRI through the writer's ``get_item_named``.

:func:`read_pddl` reads any domain and problem file, reporting a malformed file
with its line and column.
"""

from __future__ import annotations

import math
import re
import time
import warnings
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import unified_planning as up
from rdflib import OWL, RDF, RDFS, Literal, URIRef
from unified_planning.environment import Environment
from unified_planning.io import PDDLReader, PDDLWriter
from unified_planning.model import Fluent, Object, Problem
from unified_planning.model.metrics import MinimizeActionCosts
from unified_planning.shortcuts import FALSE, TRUE

from homekb.kb.articulation import current_value, openings
from homekb.kb.computables import IN, ON, relations_of, subclasses
from homekb.kb.errors import InputError, UnknownTermError
from homekb.kb.fit import (
    FILL_LIMIT,
    WALL_CLEARANCE,
    may_lie_down,
    object_size,
    orientation_that_fits,
)
from homekb.kb.names import resolve
from homekb.kb.namespaces import HOMEKB, KNOWROB, local_name
from homekb.kb.store import KnowledgeBase
from homekb.kb.verify import movable_objects, wholes
from homekb.planning import goals as goals_module
from homekb.planning.goals import And, Atom, Formula, Goal, Not, Or
from homekb.planning.navigation import BaseMap, build_basemap, default_start
from homekb.planning.solve import action_cost

DOMAINS_DIR = Path(__file__).resolve().parent.parent / "domains"
HOUSEHOLD_DOMAIN = DOMAINS_DIR / "household.pddl"

#: Centimetres of driving per metre.
COST_PER_METRE = 100
COUNTED = "-counted"
#: A joint past this share of its range from its closed end leaves its container open
#: (ajar), for the planner and for checking a plan's effects.
AJAR_SHARE = 0.05
#: ``(joint homekb:stuck true)``: the executor found the joint does not move (a stuck
#: drawer); a container that opens only through stuck joints is not ``openable``.
STUCK = HOMEKB.stuck
TRUE_LITERAL = Literal(True)
#: Actions that record a fact and move nothing: not steps for a robot.
BOOKKEEPING = frozenset({"confirm-stored"})


# ================================================================== reading PDDL
def domain_path(name_or_file: str | Path) -> Path:
    """A domain by name (``household``, ``recycle``: ``domains/<name>.pddl``) or file."""
    text = str(name_or_file)
    candidate = DOMAINS_DIR / f"{text}.pddl"
    if "/" not in text and not text.endswith((".pddl", ".ppddl")) and candidate.is_file():
        return candidate
    path = Path(text)
    if not path.is_file():
        known = sorted(p.stem for p in DOMAINS_DIR.glob("*.pddl"))
        raise InputError(f"no such domain {text!r}: give a file or one of {', '.join(known)}")
    return path


def planning_environment() -> Environment:
    """The unified-planning environment homekb plans in: the shared one, told to accept
    a name used twice (the ARM challenge's ``object`` predicate shares its name with
    PDDL's root type) and to print no engine credits.

    (Not an environment of its own: unified-planning 1.3's PDDL reader builds action-cost
    metrics in the shared environment whatever environment it reads into.)
    """
    env = up.environment.get_environment()
    env.error_used_name = False
    env.credits_stream = None
    return env


def _located(exc: Exception, source: str, text: str) -> InputError:
    """An InputError with the line and column of a reader error (pyparsing gives them;
    for unified-planning's own errors, the first mention of the quoted name)."""
    line = getattr(exc, "lineno", None)
    column = getattr(exc, "col", None)
    message = getattr(exc, "msg", None) or str(exc).splitlines()[0] if str(exc) else repr(exc)
    if line is None:
        quoted = re.findall(r"['\"]([^'\"]+)['\"]", str(exc)) or re.findall(
            r"\b([A-Za-z][\w-]*)\b(?= (?:is|not) )", str(exc))
        for name in quoted:
            match = re.search(r"(?<![\w-])" + re.escape(name) + r"(?![\w-])", text,
                              re.IGNORECASE)
            if match:
                line = text.count("\n", 0, match.start()) + 1
                column = match.start() - (text.rfind("\n", 0, match.start()) + 1) + 1
                break
    return InputError(f"PDDL error: {message}", source=source, line=line, column=column)


def read_pddl(domain: str | Path, problem: str | Path | None = None,
              environment: Environment | None = None) -> Problem:
    """Read a PDDL domain (and problem) file into a unified-planning problem.

    A malformed file raises :class:`InputError` naming the file, line and column.
    """
    env = environment or planning_environment()
    domain_file = domain_path(domain)
    domain_text = domain_file.read_text(encoding="utf-8")
    problem_text = None
    if problem is not None:
        problem_file = Path(problem)
        if not problem_file.is_file():
            raise InputError(f"no such problem file: {problem}")
        problem_text = problem_file.read_text(encoding="utf-8")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "Name object already defined" and the like
        # the domain alone first, so that an error names the right file
        try:
            parsed = PDDLReader(environment=env).parse_problem_string(domain_text)
        except Exception as exc:  # pyparsing and unified-planning raise several types
            raise _located(exc, str(domain_file), domain_text) from exc
        if problem_text is None:
            return parsed
        try:
            parsed = PDDLReader(environment=env).parse_problem_string(domain_text, problem_text)
        except Exception as exc:
            raise _located(exc, str(problem), problem_text) from exc
    return integer_action_costs(parsed)


def _integral(value: Any) -> bool:
    try:
        number = value.constant_value()
    except Exception:  # not a constant
        return False
    return float(number) == int(number)


def integer_action_costs(problem: Problem) -> Problem:
    """The problem with real-typed action costs made integer where every value is a whole
    number (PDDL's ``number`` functions read as reals; Fast Downward takes integers only).
    The problem itself when there is nothing to change."""
    metric = problem.quality_metrics[0] if problem.quality_metrics else None
    if not isinstance(metric, MinimizeActionCosts):
        return problem
    env = problem.environment
    em, tm = env.expression_manager, env.type_manager
    costs = {a: metric.get_action_cost(a) for a in problem.actions}
    real = {c.fluent() for c in costs.values()
            if c is not None and c.is_fluent_exp() and c.fluent().type.is_real_type()}
    constants = [c for c in costs.values() if c is not None and c.is_real_constant()]
    if not real and not constants:
        return problem
    explicit = problem.explicit_initial_values
    for fluent in real:
        values = [v for k, v in explicit.items() if k.fluent() == fluent]
        default = problem.fluents_defaults.get(fluent)
        if default is not None:
            values.append(default)
        if not all(_integral(v) for v in values):
            return problem
    if not all(_integral(c) for c in constants):
        return problem
    mapping = {f: Fluent(f.name, tm.IntType(), f.signature, environment=env) for f in real}
    new = Problem(problem.name, env)
    for fluent in problem.fluents:
        default = problem.fluents_defaults.get(fluent)
        if fluent in mapping:
            new.add_fluent(mapping[fluent], default_initial_value=None if default is None
                           else em.Int(int(default.constant_value())))
        else:
            new.add_fluent(fluent, default_initial_value=default)
    new.add_objects(problem.all_objects)
    new.add_actions(problem.actions)
    for key, value in explicit.items():
        if key.fluent() in mapping:
            new.set_initial_value(mapping[key.fluent()](*key.args),
                                  em.Int(int(value.constant_value())))
        else:
            new.set_initial_value(key, value)
    for goal in problem.goals:
        new.add_goal(goal)
    converted = {}
    for action, cost in costs.items():
        if cost is None:
            continue
        if cost.is_fluent_exp() and cost.fluent() in mapping:
            cost = mapping[cost.fluent()](*cost.args)
        elif cost.is_real_constant():
            cost = em.Int(int(cost.constant_value()))
        converted[action] = cost
    new.add_quality_metric(MinimizeActionCosts(converted, metric.default, environment=env))
    return new


_METRIC_STUB = ("(define (problem stub) (:domain {name}) (:init (= (total-cost) 0)) "
                "(:goal (and)) (:metric minimize (total-cost)))")


@lru_cache(maxsize=8)
def _template(path: str, mtime: float) -> Problem:
    """The household domain as a problem with its action-cost metric and integer distances
    (read once per file version)."""
    text = Path(path).read_text(encoding="utf-8")
    name = re.search(r"\(\s*domain\s+([^\s)]+)", text, re.IGNORECASE)
    env = planning_environment()
    try:
        problem = PDDLReader(environment=env).parse_problem_string(
            text, _METRIC_STUB.format(name=name.group(1) if name else "household"))
    except Exception as exc:
        raise _located(exc, path, text) from exc
    problem.clear_goals()
    # Fast Downward takes integer costs: the distance function becomes an integer fluent.
    fluents = list(problem.fluents)
    real = next((f for f in fluents if f.name == "distance"), None)
    if real is None:
        return problem
    integer = Fluent("distance", env.type_manager.IntType(), real.signature,
                     environment=env)
    problem.clear_fluents()
    for fluent in fluents:
        if fluent.name == "total-cost":
            continue
        if fluent is real:
            problem.add_fluent(integer, default_initial_value=0)
        elif fluent.type.is_bool_type():
            problem.add_fluent(fluent, default_initial_value=False)
        else:
            problem.add_fluent(fluent)
    metric = problem.quality_metrics[0] if problem.quality_metrics else None
    if isinstance(metric, MinimizeActionCosts):
        costs = {}
        for action in problem.actions:
            cost = metric.get_action_cost(action)
            if cost is not None and cost.is_fluent_exp() and cost.fluent().name == "distance":
                cost = integer(*cost.args)
            costs[action] = cost
        problem.clear_quality_metrics()
        problem.add_quality_metric(MinimizeActionCosts(costs, environment=env))
    return problem


def household_template(path: str | Path = HOUSEHOLD_DOMAIN) -> Problem:
    """A fresh copy of the household domain as an empty problem."""
    file = domain_path(path)
    return _template(str(file.resolve()), file.stat().st_mtime).clone()


# ================================================================== the problem
@dataclass
class FitAnswer:
    """Whether an object fits a container (shape and free volume), and why not."""

    fits: bool
    reason: str


@dataclass
class HouseholdProblem:
    """A unified-planning problem built from the KB, with what it was built from."""

    problem: Problem
    goal: Goal
    kb: KnowledgeBase
    items: list[URIRef]
    containers: list[URIRef]
    surfaces: list[URIRef]
    basemap: BaseMap
    names: dict[str, URIRef] = field(default_factory=dict)
    objects: dict[URIRef, Object] = field(default_factory=dict)
    location: dict[URIRef, tuple[str, URIRef]] = field(default_factory=dict)
    held: set[URIRef] = field(default_factory=set)
    is_open: dict[URIRef, bool] = field(default_factory=dict)
    openable: set[URIRef] = field(default_factory=set)
    unopenable: dict[URIRef, str] = field(default_factory=dict)
    fit: dict[tuple[URIRef, URIRef], FitAnswer] = field(default_factory=dict)
    capacity: dict[URIRef, int | None] = field(default_factory=dict)
    tidy_options: dict[URIRef, list[tuple[str, URIRef]]] = field(default_factory=dict)
    tidy_goals: dict[URIRef, Formula] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    goal_formula: Formula | None = None
    seconds: float = 0.0
    _writer: PDDLWriter | None = None

    # ----------------------------------------------------------- names
    @property
    def writer(self) -> PDDLWriter:
        """The PDDL writer of this problem (one, so that names stay the same)."""
        if self._writer is None:
            self._writer = PDDLWriter(self.problem)
            self._writer.get_domain()  # fixes the renamings
            self._writer.get_problem()
        return self._writer

    def iri(self, name: str) -> URIRef | None:
        """The IRI of an object by its PDDL name (through the writer's ``get_item_named``)
        or its unified-planning name; None for objects that are no KB individual (counts)."""
        if name in self.names:
            return self.names[name]
        try:
            item = self.writer.get_item_named(name.lower())
        except (KeyError, up.exceptions.UPException):
            return None
        return self.names.get(getattr(item, "name", ""))

    @property
    def robot_start(self) -> URIRef | None:
        return self.basemap.start

    # ----------------------------------------------------------- plans
    def household_steps(self, plan: Any) -> list[dict[str, Any]]:
        """The plan's steps with KB IRIs and costs: ``{"action", "args", "cost"}``;
        the -counted variants show as their plain action, count arguments dropped, and
        bookkeeping actions (``confirm-stored``: no motion) are left out."""
        steps = []
        for ai in plan.actions:
            args = []
            for p in ai.actual_parameters:
                obj = p.object()
                if obj.name in self.names:
                    args.append(str(self.names[obj.name]))
            name = ai.action.name
            if name in BOOKKEEPING:
                continue
            if name.endswith(COUNTED):
                name = name[: -len(COUNTED)]
            steps.append({"action": name, "args": args, "cost": action_cost(self.problem, ai)})
        return steps


# ------------------------------------------------------------------ helpers
def _asserted_types(kb: KnowledgeBase, obj: URIRef) -> list[URIRef]:
    return sorted((t for t in kb.dataset.objects(obj, RDF.type)
                   if isinstance(t, URIRef) and t != OWL.NamedIndividual), key=str)


class _TypeTree:
    """The ontology's class hierarchy as the type builder reads it (superclasses cached)."""

    def __init__(self, kb: KnowledgeBase) -> None:
        self.kb = kb
        self._parents: dict[URIRef, list[URIRef]] = {}

    def parents(self, cls: URIRef) -> list[URIRef]:
        if cls not in self._parents:
            self._parents[cls] = sorted((p for p in self.kb.dataset.objects(cls, RDFS.subClassOf)
                                         if isinstance(p, URIRef)), key=str)
        return self._parents[cls]

    def most_specific(self, classes: Sequence[URIRef]) -> URIRef | None:
        """The most specific of ``classes``: one that no other of them is a subclass of,
        the one with the most superclasses when several are, ties by IRI."""
        if not classes:
            return None
        best = None
        for cls in classes:
            supers = self._ancestors(cls)
            if not any(other != cls and cls in self._ancestors(other) for other in classes):
                if best is None or len(supers) > len(self._ancestors(best)):
                    best = cls
        return best or classes[0]

    def _ancestors(self, cls: URIRef) -> set[URIRef]:
        seen: set[URIRef] = set()
        frontier = [cls]
        while frontier:
            current = frontier.pop()
            for parent in self.parents(current):
                if parent not in seen:
                    seen.add(parent)
                    frontier.append(parent)
        return seen


def _flatten(chains: Mapping[URIRef, tuple[list[URIRef], str]]) -> dict[URIRef, URIRef | str]:
    """For each class on the chains, its PDDL parent: the nearest class above it that is
    used by an object or where chains branch, else the root type name."""
    used = set(chains)
    children: dict[URIRef | str, set] = {}
    for chain, root in chains.values():
        nodes: list[URIRef | str] = [*chain, root]
        for child, parent in zip(nodes, nodes[1:], strict=False):
            children.setdefault(parent, set()).add(child)
    roots = {root for _, root in chains.values()}
    keep = used | {c for c, kids in children.items() if len(kids) >= 2 and c not in roots}
    parents: dict[URIRef, URIRef | str] = {}
    for chain, root in chains.values():
        kept = [c for c in chain if c in keep]
        for child, parent in zip(kept, [*kept[1:], root], strict=True):
            parents.setdefault(child, parent)
    return parents


def _volume(size: Sequence[float]) -> float:
    return float(size[0] * size[1] * size[2])


def _unique_name(base: str, taken: set[str]) -> str:
    name = base
    index = 1
    while name.lower() in taken:
        name = f"{base}_{index}"
        index += 1
    taken.add(name.lower())
    return name


# ================================================================== building
def _places(kb: KnowledgeBase, items: set[URIRef]) -> tuple[list[URIRef], list[URIRef]]:
    """The containers and the surfaces of the map (furniture that holds or supports)."""
    relations = relations_of(kb)
    rooms = subclasses(kb, [KNOWROB.RoomInAConstruction])
    movable = subclasses(kb, [HOMEKB.EverydayObject])
    skip = subclasses(kb, [KNOWROB["Joint-Physical"], KNOWROB.Handle, KNOWROB.Door])
    parts = set(kb.dataset.objects(None, KNOWROB.properPhysicalParts))
    # a container counts as a surface too when something stands on it (not things inside
    # a drawer that rests on the drawer below)
    supports = {s for o in items if (o, IN, None) not in kb.derived
                for s in kb.derived.objects(o, ON)}
    containers, surfaces = [], []
    for obj in relations.objects():
        types = set(kb.dataset.objects(obj, RDF.type))
        if obj in items or types & rooms or types & movable or relations.box(obj) is None:
            continue
        if relations.is_container(obj):
            containers.append(obj)
            if obj in supports:
                surfaces.append(obj)
        elif obj not in parts and not types & skip:
            surfaces.append(obj)
    return sorted(containers, key=str), sorted(surfaces, key=str)


def _location(kb: KnowledgeBase, obj: URIRef, containers: set[URIRef],
              surfaces: set[URIRef]) -> tuple[str, URIRef] | None:
    """Where an item is: ``("in", innermost container)`` or ``("on", highest support)``."""
    relations = relations_of(kb)
    inside = [c for c in kb.derived.objects(obj, IN) if c in containers]
    if not inside:
        for c in kb.derived.objects(obj, IN):
            inside += [w for w in wholes(kb, c) if w in containers]  # type: ignore[arg-type]
    if inside:
        def size(c: URIRef) -> float:
            b = relations.box(c)
            return float("inf") if b is None else float(b.half.prod())
        return "in", min(inside, key=lambda c: (size(c), str(c)))  # type: ignore[arg-type]
    on = sorted((s for s in kb.derived.objects(obj, ON) if s in surfaces), key=str)
    if on:
        return "on", on[0]  # type: ignore[return-value]
    # on another item: use what that item stands in or on
    for below in sorted(kb.derived.objects(obj, ON), key=str):
        if below != obj and isinstance(below, URIRef):
            found = _location(kb, below, containers, surfaces)
            if found is not None:
                return found
    return None


class _FitCache:
    """:func:`homekb.kb.fit.fits` for many pairs, reading each size and each container's
    contents once (the same rule: interior less wall clearance, orientations, and the
    volume left of ``FILL_LIMIT`` of the interior)."""

    def __init__(self, kb: KnowledgeBase) -> None:
        self.kb = kb
        self._size: dict[URIRef, tuple[float, float, float] | None] = {}
        self._lie: dict[URIRef, bool] = {}
        self._contents: dict[URIRef, list[URIRef]] = {}

    def size(self, obj: URIRef) -> tuple[float, float, float] | None:
        if obj not in self._size:
            self._size[obj] = object_size(self.kb, obj)
        return self._size[obj]

    def contents(self, container: URIRef) -> list[URIRef]:
        if container not in self._contents:
            self._contents[container] = [o for o in self.kb.derived.subjects(IN, container)
                                         if isinstance(o, URIRef)]
        return self._contents[container]

    def interior(self, container: URIRef) -> tuple[float, float, float] | None:
        box = self.size(container)
        if box is None or min(box) <= 0:
            return None
        return tuple(max(0.0, v - WALL_CLEARANCE) for v in box)  # type: ignore[return-value]

    def free_volume(self, container: URIRef, excluding: URIRef | None = None) -> float:
        interior = self.interior(container)
        if interior is None:
            return 0.0
        used = 0.0
        for inner in self.contents(container):
            if inner == excluding:
                continue
            s = self.size(inner)
            if s is not None:
                used += _volume(s)
        return FILL_LIMIT * _volume(interior) - used

    def fits(self, obj: URIRef, container: URIRef) -> FitAnswer:
        name, where = local_name(str(obj)), local_name(str(container))
        size = self.size(obj)
        if size is None:
            return FitAnswer(False, f"{name} has no size and its class no typical size")
        interior = self.interior(container)
        if interior is None:
            return FitAnswer(False, f"container {where} has no usable size")
        if obj not in self._lie:
            self._lie[obj] = may_lie_down(self.kb, obj)
        if orientation_that_fits(size, interior, self._lie[obj]) is None:
            dims = " x ".join(f"{v:.2f}" for v in size)
            inner = " x ".join(f"{v:.2f}" for v in interior)
            return FitAnswer(False, f"{name} ({dims} m) does not fit {where}'s interior "
                                    f"({inner} m) in any allowed orientation")
        free = self.free_volume(container, excluding=obj)
        if _volume(size) > free:
            return FitAnswer(False, f"{where} has {max(free, 0.0) * 1000:.1f} l free, "
                                    f"{name} needs {_volume(size) * 1000:.1f} l")
        return FitAnswer(True, f"{name} fits {where}")


def own_openings(kb: KnowledgeBase, container: URIRef) -> list[Any]:
    """The container's openings through joints rigidly connected to the container itself
    (a drawer's slider, a refrigerator's hinge), not those of its parts (the drawers of
    a kitchen island, which :func:`homekb.kb.articulation.openings` also lists)."""
    rigid = KNOWROB["connectedTo-Rigidly"]
    return [o for o in openings(kb, container) if (o.joint, rigid, container) in kb.dataset]


def is_opened(kb: KnowledgeBase, container: URIRef) -> bool:
    """``(opened c)`` as the planner reads it: one of the container's own joints is not
    closed (past ``AJAR_SHARE`` of its range: a door left ajar must be closed to leave it
    closed); a container with no joint at all is open (a shelf), one with only its
    parts' joints (a kitchen island with drawers) closed."""
    own = own_openings(kb, container)
    if not own:
        return not openings(kb, container)
    for opening in own:
        low, high = opening.limits
        if high > low and current_value(kb, opening.joint) > low + AJAR_SHARE * (high - low):
            return True
    return False


def _usable_opening(kb: KnowledgeBase, container: URIRef) -> tuple[bool, str]:
    """(openable, reason when not) for a container with joints."""
    found = own_openings(kb, container)
    reasons = []
    for opening in found:
        low, high = opening.limits
        if (opening.joint, STUCK, TRUE_LITERAL) in kb.dataset:
            reasons.append(f"joint {local_name(str(opening.joint))} is stuck (it did not "
                           "move when the robot pulled it)")
        elif high <= low:
            reasons.append(f"joint {local_name(str(opening.joint))} has no range "
                           f"(limits {low:g} .. {high:g})")
        elif opening.front is None and opening.handle is None:
            reasons.append(f"joint {local_name(str(opening.joint))} moves no front and has "
                           "no handle to pull")
        else:
            return True, ""
    return False, "; ".join(reasons)


def _robot_position(kb: KnowledgeBase, robot_at: Any,
                    furnishings: Sequence[URIRef]) -> tuple[tuple[float, float] | None,
                                                        URIRef | None]:
    """(x, y) to start from, or the furnishing whose base place the robot is at."""
    if robot_at is None:
        robots = subclasses(kb, [KNOWROB.Robot])
        for robot in sorted({s for t in robots for s in kb.dataset.subjects(RDF.type, t)},
                            key=str):
            pose = kb.pose(robot)  # type: ignore[arg-type]
            if pose is not None:
                return (float(pose[0, 3]), float(pose[1, 3])), None
        return default_start(kb), None
    if isinstance(robot_at, str):
        furnishing = resolve(kb, robot_at)
        if furnishing not in furnishings:
            raise InputError(f"the robot can stand only at furniture: "
                             f"{local_name(str(furnishing))} is none")
        return None, furnishing
    if isinstance(robot_at, URIRef):
        return None, robot_at
    x, y = robot_at
    return (float(x), float(y)), None


def build_problem(kb: KnowledgeBase, goal: Goal | str | Mapping[str, Any], *,
                  robot_at: Any = None, domain: str | Path = HOUSEHOLD_DOMAIN,
                  leave_closed: bool = True,
                  keep_closed: Iterable[URIRef] = ()) -> HouseholdProblem:
    """The household planning problem for ``goal`` in the KB's current state.

    Parameters
    ----------
    kb:
        the knowledge base (its derived relations are brought up to date).
    goal:
        a :class:`Goal` or anything :func:`homekb.planning.goals.parse_goal` takes.
    robot_at:
        where the robot is: ``(x, y)`` in the map frame, a piece of furniture (name or
        IRI) whose base place it stands at, or None (a robot individual's pose in the
        KB, else the free point nearest the middle of the rooms).
    domain:
        the household domain file (a variant with the same predicates may be given).
    leave_closed:
        require every container that starts closed to end closed.
    keep_closed:
        containers that must end closed although they are open now (with
        ``leave_closed``; the executor names those it opened on the way when it
        replans from the middle of a plan).
    """
    started = time.perf_counter()
    kb.refresh()
    if not isinstance(goal, Goal):
        goal = goals_module.parse_goal(kb, goal)
    problem = household_template(domain)
    problem.name = "household-" + re.sub(r"[^A-Za-z0-9_-]", "-", goal.kind)
    env = problem.environment
    tm = env.type_manager
    item_t, furn_t = tm.UserType("item"), tm.UserType("furnishing")
    place_t, count_t = tm.UserType("place"), tm.UserType("count")

    items = list(movable_objects(kb))
    item_set = set(items)
    containers, surfaces = _places(kb, item_set)
    container_set, surface_set = set(containers), set(surfaces)
    furnishings = sorted(container_set | surface_set, key=str)
    start_xy, start_at = _robot_position(kb, robot_at, furnishings)
    basemap = build_basemap(kb, furnishings, start=start_xy)
    if start_at is not None:
        if start_at not in basemap.base_of:
            raise InputError(f"the robot cannot stand at {local_name(str(start_at))}: "
                             f"{basemap.unplaced.get(start_at, 'no base place')}")
        basemap.start = basemap.base_of[start_at]
    hp = HouseholdProblem(problem, goal, kb, items, containers, surfaces, basemap)

    # ---------------------------------------------------------------- types
    tree = _TypeTree(kb)
    chains: dict[URIRef, tuple[list[URIRef], str]] = {}
    primary: dict[URIRef, URIRef | None] = {}
    for obj in [*items, *furnishings]:
        root_cls, root_name = ((HOMEKB.EverydayObject, "item") if obj in item_set
                               else (HOMEKB.Furnishing, "furnishing"))
        cls = tree.most_specific(_asserted_types(kb, obj))
        primary[obj] = cls
        if cls is not None and cls != root_cls and cls not in chains:
            chain = _class_chain(tree, cls, root_cls)
            chains[cls] = (chain, root_name)
    parents = _flatten(chains)
    taken = {f.name.lower() for f in problem.fluents} | {a.name.lower() for a in
                                                         problem.actions}
    taken |= {"item", "furnishing", "place", "count", "object"}
    types: dict[URIRef | str, Any] = {"item": item_t, "furnishing": furn_t}

    def pddl_type(cls: URIRef | str) -> Any:
        if cls in types:
            return types[cls]
        parent = pddl_type(parents.get(cls, "item"))  # type: ignore[arg-type]
        t = tm.UserType(_unique_name(_type_name(cls), taken), parent)  # type: ignore[arg-type]
        types[cls] = t
        return t

    def add(iri: URIRef, utype: Any) -> Object:
        obj = Object(_unique_name(_object_name(iri), taken), utype, environment=env)
        problem.add_object(obj)
        hp.objects[iri] = obj
        hp.names[obj.name] = iri
        return obj

    for obj in [*items, *furnishings]:
        cls = primary[obj]
        root = "item" if obj in item_set else "furnishing"
        utype = types[root] if cls is None or cls not in chains else pddl_type(cls)
        add(obj, utype)
    for place in basemap.places.values():
        add(place.iri, place_t)

    fl = {f.name: f for f in problem.fluents}

    def fact(name: str, *args: Any) -> None:
        problem.set_initial_value(fl[name](*args), TRUE())

    o = hp.objects
    # ---------------------------------------------------------------- state
    if basemap.start is None:
        raise InputError("the robot has no place to start from")
    fact("robot-at", o[basemap.start])
    # what a robot individual holds (the executor's read-back tells homekb:holding)
    hp.held = {h for h in kb.dataset.objects(None, HOMEKB.holding) if h in item_set}
    for item in sorted(hp.held, key=str):
        fact("holding", o[item])
    if not hp.held:
        fact("hand-free")
    for item in items:
        if item in hp.held:
            continue
        where = _location(kb, item, container_set, surface_set)
        if where is None:
            continue
        hp.location[item] = where
        fact(where[0], o[item], o[where[1]])
    for c in containers:
        fact("container", o[c])
        has_joints = bool(own_openings(kb, c))
        is_open = is_opened(kb, c)
        hp.is_open[c] = is_open
        if has_joints:
            usable, why = _usable_opening(kb, c)
            if usable:
                hp.openable.add(c)
                fact("openable", o[c])
            elif not is_open:
                hp.unopenable[c] = why
        if is_open:
            fact("opened", o[c])
    for s in surfaces:
        fact("surface", o[s])
    for f in furnishings:
        base = basemap.base_of.get(f)
        if base is not None:
            fact("reachable", o[f], o[base])
    distance = fl["distance"]
    for (a, b), metres in basemap.distances.items():
        fact("path", o[a], o[b])
        problem.set_initial_value(distance(o[a], o[b]),
                                  env.expression_manager.Int(distance_cm(metres)))

    # ---------------------------------------------------------------- goal
    fitter = _FitCache(kb)
    formula = _goal_formula(hp, goal, fitter)
    _add_fits_and_capacity(hp, fitter, fact, count_t, add_count=lambda n: _count(problem, n,
                                                                                  count_t, env))
    if leave_closed:
        mentioned = {a.args[0] for a in _atoms(formula) if a.predicate == "opened"}
        keep = set(keep_closed)
        closing = [Not(Atom("opened", (c,))) for c in containers
                   if c in hp.openable and (not hp.is_open[c] or c in keep)
                   and c not in mentioned]
        if closing:
            head = (list(formula.args) if isinstance(formula, And) else [formula]
                    if formula is not None else [])
            formula = And((*head, *closing))
    hp.goal_formula = formula
    if formula is not None:
        problem.add_goal(_to_up_goal(hp, formula, fact))
    hp.seconds = time.perf_counter() - started
    return hp


def _class_chain(tree: _TypeTree, cls: URIRef, root: URIRef) -> list[URIRef]:
    """``cls`` and its superclasses up to, not including, ``root`` (shortest path)."""
    previous: dict[URIRef, URIRef | None] = {cls: None}
    frontier = [cls]
    while frontier:
        nxt = []
        for current in frontier:
            for parent in tree.parents(current):
                if parent in previous:
                    continue
                previous[parent] = current
                if parent == root:
                    chain = []
                    node: URIRef | None = current
                    while node is not None:
                        chain.append(node)
                        node = previous[node]
                    return chain[::-1]
                nxt.append(parent)
        frontier = nxt
    return [cls]


def _type_name(cls: URIRef | str) -> str:
    return local_name(str(cls)) or "thing"


def _object_name(iri: URIRef) -> str:
    name = local_name(str(iri)) or "individual"
    if not re.match(r"[A-Za-z]", name):
        name = "x" + name
    return name


def _count(problem: Problem, n: int, count_t: Any, env: Environment) -> Object:
    name = f"n{n}"
    if problem.has_object(name):
        return problem.object(name)
    obj = Object(name, count_t, environment=env)
    problem.add_object(obj)
    return obj


def _atoms(formula: Formula | None) -> list[Atom]:
    if formula is None:
        return []
    if isinstance(formula, Atom):
        return [formula]
    if isinstance(formula, Not):
        return _atoms(formula.arg)
    return [a for sub in formula.args for a in _atoms(sub)]


def _goal_formula(hp: HouseholdProblem, goal: Goal, fitter: _FitCache) -> Formula | None:
    """The goal as a formula; for tidy, one disjunction per object over the storage
    places it fits (objects it cannot help are noted and left out)."""
    if goal.kind != "tidy":
        for atom in _atoms(goal.formula):
            _check_atom(hp, atom)
            if atom.predicate == "in":
                obj, container = atom.args
                hp.fit[(obj, container)] = fitter.fits(obj, container)
        return goal.formula
    for _obj, why in goal.skipped:
        hp.notes.append(f"left as it is: {why}")
    parts: list[Formula] = []
    for target in goal.targets:
        obj = target.object
        name = local_name(str(obj))
        if obj not in hp.objects:
            hp.notes.append(f"left as it is: {name} takes no part in spatial relations")
            continue
        if obj not in hp.location and obj not in hp.held:
            hp.notes.append(f"left as it is: {name} is not in or on any furniture of the "
                            "map, so no base place reaches it")
            continue
        options: list[tuple[str, URIRef]] = []
        atoms: list[Formula] = []
        for place, relation, _reason in target.places:
            if place not in hp.objects:
                continue
            if relation == "in":
                if place not in hp.containers:
                    continue
                answer = fitter.fits(obj, place)
                hp.fit[(obj, place)] = answer
                if not answer.fits:
                    continue
            elif place not in hp.surfaces:
                continue
            options.append((relation, place))
            atoms.append(Atom(relation, (obj, place)))
        hp.tidy_options[obj] = options
        if atoms:
            part = atoms[0] if len(atoms) == 1 else Or(tuple(atoms))
            hp.tidy_goals[obj] = part
            parts.append(part)
            continue
        # no place it fits: kept in the goal so that the diagnosis names the reason
        tried: list[Formula] = [Atom(rel, (obj, place)) for place, rel, _ in target.places
                                if place in hp.objects]
        if not tried:
            hp.notes.append(f"left as it is: none of {name}'s storage places is furniture "
                            "the robot can work at")
            continue
        parts.append(tried[0] if len(tried) == 1 else Or(tuple(tried)))
    if not parts:
        return None
    return And(tuple(parts))


def _check_atom(hp: HouseholdProblem, atom: Atom) -> None:
    """Argument kinds of a goal atom: items, containers, surfaces."""
    def need(iri: URIRef, kinds: Sequence[str]) -> None:
        pools = {"item": hp.items, "container": hp.containers, "surface": hp.surfaces}
        if any(iri in pools[k] for k in kinds):
            return
        everything = [*hp.items, *hp.containers, *hp.surfaces] if "item" in kinds else [
            *hp.containers, *hp.surfaces]
        names = sorted({local_name(str(i)) for k in kinds for i in pools[k]})
        import difflib

        close = difflib.get_close_matches(local_name(str(iri)), names, n=5, cutoff=0.5)
        del everything
        raise UnknownTermError(local_name(str(iri)), close,
                               kind=f"{' or '.join(kinds)} for ({atom.predicate} ...)",
                               source="goal")

    if atom.predicate == "in":
        need(atom.args[0], ["item"])
        need(atom.args[1], ["container"])
    elif atom.predicate == "on":
        need(atom.args[0], ["item"])
        need(atom.args[1], ["surface"])
    elif atom.predicate == "opened":
        need(atom.args[0], ["container"])
    elif atom.predicate == "holding":
        need(atom.args[0], ["item"])


def _add_fits_and_capacity(hp: HouseholdProblem, fitter: _FitCache, fact: Any,
                           count_t: Any, add_count: Any) -> None:
    """``(fits o c)`` for the pairs found to fit; per container ``(roomy c)``, or its free
    places counted when not every object that may go in fits at once."""
    o = hp.objects
    candidates: dict[URIRef, list[URIRef]] = {}
    for (obj, container), answer in hp.fit.items():
        if answer.fits and obj in o and container in o:
            fact("fits", o[obj], o[container])
            if hp.location.get(obj) != ("in", container):
                candidates.setdefault(container, []).append(obj)
    counted: dict[URIRef, int] = {}
    for container in hp.containers:
        incoming = candidates.get(container, [])
        volumes = sorted(_volume(fitter.size(x) or (0, 0, 0)) for x in incoming)
        free = fitter.free_volume(container)
        if sum(volumes) <= free + 1e-12:
            hp.capacity[container] = None
            fact("roomy", o[container])
            continue
        k, total = 0, 0.0
        for v in volumes:
            if total + v > free + 1e-12:
                break
            total += v
            k += 1
        hp.capacity[container] = k
        counted[container] = k
    if counted:
        inside = {c: sum(1 for x in hp.items if hp.location.get(x) == ("in", c))
                  for c in counted}
        top = max(k + inside[c] for c, k in counted.items())
        numbers = [add_count(n) for n in range(top + 1)]
        for a, b in zip(numbers, numbers[1:], strict=False):
            fact("succ", a, b)
        for c, k in counted.items():
            fact("free", o[c], numbers[k])


def _to_up_goal(hp: HouseholdProblem, formula: Formula, fact: Any) -> Any:
    """The goal for unified-planning. A tidy-up's "o in one of its places" parts become
    ``(stowed o)`` with ``(storage o place)`` facts (see the domain file: a conjunction of
    disjunctions would be multiplied out by Fast Downward's translator)."""
    if not hp.tidy_goals or not hp.problem.has_fluent("stowed"):
        return _to_up(hp, formula)
    stand_ins = {id(part): obj for obj, part in hp.tidy_goals.items()}
    stowed = hp.problem.fluent("stowed")
    parts = formula.args if isinstance(formula, And) else (formula,)
    exprs = []
    for part in parts:
        obj = stand_ins.get(id(part))
        if obj is None:
            exprs.append(_to_up(hp, part))
            continue
        for _relation, place in hp.tidy_options[obj]:
            fact("storage", hp.objects[obj], hp.objects[place])
        exprs.append(stowed(hp.objects[obj]))
    return hp.problem.environment.expression_manager.And(*exprs)


def _to_up(hp: HouseholdProblem, formula: Formula) -> Any:
    """A goal formula as a unified-planning expression."""
    em = hp.problem.environment.expression_manager
    fl = {f.name: f for f in hp.problem.fluents}
    if isinstance(formula, Atom):
        args = [hp.objects[a] for a in formula.args]
        if formula.predicate not in fl:
            raise UnknownTermError(formula.predicate, sorted(fl), kind="predicate")
        return fl[formula.predicate](*args)
    if isinstance(formula, Not):
        return em.Not(_to_up(hp, formula.arg))
    parts = [_to_up(hp, f) for f in formula.args]
    if isinstance(formula, And):
        return em.And(*parts) if parts else TRUE()
    return em.Or(*parts) if parts else FALSE()


def distance_cm(metres: float) -> int:
    """A navigation cost: whole centimetres, at least 1."""
    return max(1, int(math.floor(metres * COST_PER_METRE + 0.5)))
