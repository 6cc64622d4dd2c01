"""Determinisations of a PPDDL domain, and a classical planner over them (Fast Downward).

unified-planning has no probabilistic effects, so a PPDDL domain is planned on through a
determinisation:

- **all-outcome**: every outcome of a probabilistic action becomes an action of its own
  (``pick_o0`` for "held", ``pick_o1`` for "slipped"), as PRP and FF-Replan do;
- **most-likely**: each action keeps only its most probable outcome (and its name).

Outcomes without effects (the "nothing happens" rest of a ``probabilistic``) never reach
Fast Downward: they are dropped, and so is an action left without an outcome that changes
anything (Fast Downward's translator fails on effect-free actions, and no plan needs them).

:class:`DeterminizedPlanner` builds the unified-planning problem of a determinisation once
(fluents, objects, static facts, goal) and for each call only sets the initial state, then
solves it with :func:`homekb.planning.solve.solve` and maps the plan back to ground PPDDL
actions and outcome indices. It can forbid ground actions in the states matching a partial
state (PRP's forbidden state-action pairs, used to steer around dead ends); they become
preconditions ``(not (and (= ?x obj) ... literals))`` of the lifted actions. Plans are
cached by state, together with every suffix of every plan (a plan from a state met along an
earlier plan is that plan's rest), and reused as long as they respect the forbidden pairs.

Example::

    >>> from homekb.planning.ppddl import read_domain, read_problem, ground
    >>> d = read_domain("domains/recycle.ppddl")
    >>> task = ground(d, read_problem("domains/recycle-uncertain.ppddl", d))
    >>> planner = DeterminizedPlanner(task)                 # all-outcome
    >>> steps = planner.plan(task.initial_states[0][1]).steps   # doctest: +SKIP
    >>> str(steps[0][0]), steps[0][1]                       # doctest: +SKIP
    ('(detect bottle1 region1 arm)', 0)
"""

from __future__ import annotations

import contextlib
import shutil
import tempfile
import time
import weakref
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from unified_planning.model import Fluent, InstantaneousAction, Object
from unified_planning.model import Problem as UPProblem
from unified_planning.shortcuts import And, BoolType, Equals, Not, Or, UserType

from homekb.kb.errors import HomekbError
from homekb.planning.ppddl import (
    Action,
    Atom,
    Disjunction,
    Domain,
    GroundAction,
    Literal,
    Outcome,
    Task,
    relaxed_goal_reachable,
)

MODES = ("all-outcome", "most-likely")


class PlanningError(HomekbError):
    """The classical planner failed in a way that is not "no plan" (error, bad plan)."""


@dataclass(frozen=True)
class PartialState:
    """A set of states: those where every atom of ``pos`` is true and every one of ``neg``
    false."""

    pos: frozenset[Atom]
    neg: frozenset[Atom]

    def matches(self, state: frozenset[Atom]) -> bool:
        """Whether ``state`` is one of these states."""
        return self.pos <= state and not (self.neg & state)

    def __len__(self) -> int:
        return len(self.pos) + len(self.neg)

    def __str__(self) -> str:
        parts = ["(" + " ".join(a) + ")" for a in sorted(self.pos)]
        parts += ["(not (" + " ".join(a) + "))" for a in sorted(self.neg)]
        return "(and " + " ".join(parts) + ")" if parts else "(and)"


@dataclass(frozen=True)
class Forbidden:
    """PRP's forbidden state-action pair: never apply ``action`` in a state matching
    ``condition``."""

    action: GroundAction
    condition: PartialState


@dataclass
class Determinization:
    """A deterministic version of a PPDDL domain.

    ``domain`` has one outcome per action; ``origin`` maps each of its action names to the
    original action's name and the index of the outcome it stands for.
    """

    mode: str
    domain: Domain
    origin: dict[str, tuple[str, int]]
    dropped: list[str] = field(default_factory=list)


def determinize(domain: Domain, mode: str = "all-outcome") -> Determinization:
    """The all-outcome or most-likely determinisation of ``domain``."""
    if mode not in MODES:
        raise ValueError(f"unknown determinisation {mode!r} (use one of {', '.join(MODES)})")
    taken = {a.name for a in domain.actions}
    actions: list[Action] = []
    origin: dict[str, tuple[str, int]] = {}
    dropped: list[str] = []
    for action in domain.actions:
        indexed = [(i, o) for i, o in enumerate(action.outcomes) if not o.empty]
        if mode == "most-likely" and action.outcomes:
            best = max(range(len(action.outcomes)),
                       key=lambda i: (action.outcomes[i].probability, -i))
            indexed = [] if action.outcomes[best].empty else [(best, action.outcomes[best])]
        if not indexed:
            dropped.append(action.name)
            continue
        for i, outcome in indexed:
            if len(indexed) == 1:  # one outcome left: the action keeps its name
                name = action.name
            else:
                name = f"{action.name}_o{i}"
                while name in taken:
                    name += "_"
                taken.add(name)
            actions.append(Action(name, action.parameters, action.precondition,
                                  (Outcome(1.0, outcome.add, outcome.delete),),
                                  action.line, action.column))
            origin[name] = (action.name, i)
    det = Domain(f"{domain.name}-{mode}", domain.requirements, dict(domain.types),
                 dict(domain.constants), dict(domain.predicates), tuple(actions), domain.source)
    return Determinization(mode, det, origin, dropped)


@dataclass
class PlanResult:
    """A planner answer: ``status`` as :func:`solve` gives it; ``steps`` the plan as
    ``(ground action, outcome index)`` pairs when solved."""

    status: str
    steps: list[tuple[GroundAction, int]] | None
    seconds: float
    message: str = ""
    cached: bool = False

    @property
    def solved(self) -> bool:
        """True when there is a plan."""
        return self.steps is not None


class DeterminizedPlanner:
    """Fast Downward (through :func:`homekb.planning.solve.solve`) on a determinisation of a
    grounded PPDDL task, from any state.

    ``calls`` counts Fast Downward runs and ``planner_seconds`` their wall time;
    ``cache_hits`` the plans answered from the cache.
    """

    def __init__(self, task: Task, mode: str = "all-outcome", *, timeout: float = 30.0,
                 optimal: bool = False) -> None:
        self.task = task
        self.det = determinize(task.domain, mode)
        self.mode = mode
        self.timeout = timeout
        self.optimal = optimal
        self.calls = 0
        self.cache_hits = 0
        self.planner_seconds = 0.0
        self._cache: dict[frozenset[Atom], list[tuple[GroundAction, int]]] = {}
        self._no_plan: dict[tuple[frozenset[Atom], tuple[Forbidden, ...]], str] = {}
        self._forbidden_version: tuple[Forbidden, ...] = ()
        self._build_base()
        self._base_forbidden = self._base
        # Fast Downward's driver writes its translation to output.sas in the working
        # directory: two planners running in one directory (parallel test runs, two
        # commands) would overwrite each other's, so each planner runs it in its own
        self._workdir = tempfile.mkdtemp(prefix="homekb-fd-")
        weakref.finalize(self, shutil.rmtree, self._workdir, True)

    # -- building the unified-planning problem

    def _build_base(self) -> None:
        domain, problem = self.det.domain, self.task.problem
        # unified-planning wants every name unique: types must not share one with a
        # predicate (the ARM domain has a predicate called "object"), object or action
        used = set(domain.predicates) | set(domain.constants) | set(problem.objects) | \
            {a.name for a in domain.actions}

        def unique(name: str) -> str:
            while name in used:
                name += "_type"
            used.add(name)
            return name

        types: dict[str, UserType] = {"object": UserType(unique("object"))}

        def utype(name: str) -> UserType:
            if name not in types:
                parent = domain.types.get(name, "object")
                types[name] = UserType(unique(name), utype(parent))
            return types[name]

        self._fluents: dict[str, Fluent] = {}
        up = UPProblem(f"{problem.name}-{self.mode}")
        for pname, arg_types in domain.predicates.items():
            fluent = Fluent(pname, BoolType(),
                            **{f"p{i}": utype(t) for i, t in enumerate(arg_types)})
            self._fluents[pname] = fluent
            up.add_fluent(fluent, default_initial_value=False)
        self._objects: dict[str, Object] = {}
        for name, tname in {**domain.constants, **problem.objects}.items():
            obj = Object(name, utype(tname))
            self._objects[name] = obj
            up.add_object(obj)
        self._actions: dict[str, InstantaneousAction] = {}
        self._params: dict[str, list[str]] = {}
        for action in domain.actions:
            ua = InstantaneousAction(action.name, **{_pname(n): utype(t)
                                                     for n, t in action.parameters})
            self._params[action.name] = [n for n, _ in action.parameters]

            def term(t: str, ua: InstantaneousAction = ua):
                return ua.parameter(_pname(t)) if t.startswith("?") else self._objects[t]

            for cond in action.precondition:
                ua.add_precondition(self._condition(cond, term))
            outcome = action.outcomes[0]
            for atom in outcome.delete:
                if atom not in outcome.add:  # add wins, as in PDDL
                    ua.add_effect(self._fluents[atom[0]](*(term(t) for t in atom[1:])), False)
            for atom in outcome.add:
                ua.add_effect(self._fluents[atom[0]](*(term(t) for t in atom[1:])), True)
            self._actions[action.name] = ua
            up.add_action(ua)
        for atom in sorted(self.task.static):
            up.set_initial_value(self.expr(atom), True)
        for atom in sorted(self.task.goal_pos):
            up.add_goal(self.expr(atom))
        for atom in sorted(self.task.goal_neg):
            up.add_goal(Not(self.expr(atom)))
        for lit in self.task.problem.goal:
            if lit.atom[0] == "=" or lit.atom[0] not in self.task.domain.fluent_predicates:
                # static goal literals: decided at grounding, passed on unchanged
                up.add_goal(self._condition(lit, lambda t: self._objects[t]))
        self._base = up

    def _condition(self, cond: Literal | Disjunction, term):
        if isinstance(cond, Disjunction):
            return Or(*(self._condition(lit, term) for lit in cond.literals))
        if cond.atom[0] == "=":
            expr = Equals(term(cond.atom[1]), term(cond.atom[2]))
        else:
            expr = self._fluents[cond.atom[0]](*(term(t) for t in cond.atom[1:]))
        return expr if cond.positive else Not(expr)

    def expr(self, atom: Atom):
        """The unified-planning expression of a ground atom."""
        return self._fluents[atom[0]](*(self._objects[t] for t in atom[1:]))

    def problem(self, state: Iterable[Atom]) -> UPProblem:
        """The classical unified-planning problem from ``state`` (with the forbidden pairs
        of the last :meth:`plan` call)."""
        up = self._base_forbidden.clone()
        for atom in state:
            up.set_initial_value(self.expr(atom), True)
        return up

    def _with_forbidden(self, forbidden: Sequence[Forbidden]) -> UPProblem:
        if not forbidden:
            return self._base
        up = self._base.clone()
        by_name: dict[str, list[Forbidden]] = {}
        for f in forbidden:
            by_name.setdefault(f.action.name, []).append(f)
        for det_name, (orig, _) in self.det.origin.items():
            ua = up.action(det_name)
            for f in by_name.get(orig, ()):
                same = [Equals(ua.parameter(_pname(p)), self._objects[v])
                        for p, v in zip(self._params[det_name], f.action.args, strict=True)]
                lits = [self.expr(a) for a in sorted(f.condition.pos)]
                lits += [Not(self.expr(a)) for a in sorted(f.condition.neg)]
                ua.add_precondition(Not(And(*same, *lits)))
        return up

    # -- planning

    def _respects(self, state: frozenset[Atom], steps: list[tuple[GroundAction, int]],
                  forbidden: Sequence[Forbidden]) -> bool:
        if not forbidden:
            return True
        for action, outcome in steps:
            if any(f.action == action and f.condition.matches(state) for f in forbidden):
                return False
            state = action.outcomes[outcome].apply(state)
        return True

    def plan(self, state: frozenset[Atom], forbidden: Sequence[Forbidden] = (),
             timeout: float | None = None) -> PlanResult:
        """A plan from ``state`` to the goal that avoids ``forbidden`` (``no-plan`` when
        Fast Downward proves there is none; ``timeout`` and ``error`` as :func:`solve`)."""
        from homekb.planning.solve import solve

        started = time.monotonic()
        forbidden = tuple(forbidden)
        if self.task.is_goal(state):
            return PlanResult("solved", [], 0.0)
        cached = self._cache.get(state)
        if cached is not None and self._respects(state, cached, forbidden):
            self.cache_hits += 1
            return PlanResult("solved", list(cached), time.monotonic() - started, cached=True)
        if (state, forbidden) in self._no_plan:
            self.cache_hits += 1
            return PlanResult("no-plan", None, time.monotonic() - started,
                              self._no_plan[(state, forbidden)], cached=True)
        if not relaxed_goal_reachable(self.task, state):
            message = "the goal is unreachable even ignoring deletes (a dead end)"
            self._no_plan[(state, forbidden)] = message
            return PlanResult("no-plan", None, time.monotonic() - started, message)
        if forbidden != self._forbidden_version:
            self._base_forbidden = self._with_forbidden(forbidden)
            self._forbidden_version = forbidden
        problem = self.problem(state)
        with contextlib.chdir(self._workdir):
            result = solve(problem, optimal=self.optimal,
                           timeout=self.timeout if timeout is None else timeout)
        self.calls += 1
        self.planner_seconds += result.seconds
        if not result.solved:
            if result.status == "error":
                raise PlanningError(f"Fast Downward failed on the {self.mode} determinisation: "
                                    f"{result.message}")
            if result.status == "no-plan":
                self._no_plan[(state, forbidden)] = result.message
            return PlanResult(result.status, None, time.monotonic() - started, result.message)
        steps = []
        for step in result.steps:
            orig, outcome = self.det.origin[step["action"]]
            key = (orig, *step["args"])
            if key not in self.task.by_key:
                raise PlanningError(f"the plan's step ({' '.join(key)}) is not a ground action "
                                    "of the PPDDL task")
            steps.append((self.task.by_key[key], outcome))
        self._check(state, steps)
        s = state
        for i in range(len(steps)):
            self._cache.setdefault(s, steps[i:])
            action, outcome = steps[i]
            s = action.outcomes[outcome].apply(s)
        return PlanResult("solved", steps, time.monotonic() - started)

    def _check(self, state: frozenset[Atom], steps: list[tuple[GroundAction, int]]) -> None:
        """Replay the plan in homekb's ground model (a cross-check of the translation)."""
        for action, outcome in steps:
            if not action.applicable(state):
                raise PlanningError(f"the plan's step {action} is not applicable in homekb's "
                                    "ground model")
            state = action.outcomes[outcome].apply(state)
        if not self.task.is_goal(state):
            raise PlanningError("the plan does not reach the goal in homekb's ground model")

    def pddl(self, state: frozenset[Atom]) -> tuple[str, str]:
        """The determinised domain and the problem from ``state`` as PDDL text."""
        from unified_planning.io import PDDLWriter

        writer = PDDLWriter(self.problem(state))
        return writer.get_domain(), writer.get_problem()


def _pname(variable: str) -> str:
    """A PDDL variable's name as a unified-planning parameter name."""
    return variable.lstrip("?").replace("-", "_")
