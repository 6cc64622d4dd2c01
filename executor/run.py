"""Plan, execute, monitor, replan: the loop behind ``homekb run``.

:class:`Executor` carries a goal out on a simulated world:

1. **plan** from the KB's current state with the household planner
   (:func:`homekb.planning.household.plan_household`, the same goal handling as
   ``homekb plan``: a formula with KB names, a place-at task, ``tidy``), starting
   where the robot's base is;
2. **execute** the plan step by step through the action primitives
   (:mod:`homekb.executor.primitives`): ``navigate`` drives to the base place
   (unless the base stands within ``NEAR_PLACE`` of it already),
   ``open``/``close`` pull or push the handle, ``pick-up``/``pick-from`` first look
   for the object where the KB has it (``locate``: segmentation mask and depth;
   when furniture hides that spot, again from a base pose where nothing does),
   ``place-in``/``place-on`` put it down; bookkeeping actions (``confirm-stored``)
   move nothing;
3. **monitor** after each step: read the simulation back into the KB
   (:func:`homekb.executor.state.read_back`: joint values, what the hand holds and
   the poses of the objects the step moved; the robot does not see through walls,
   so other objects keep the poses the KB believes), recompute the relations, and
   check the step's expected effects (:mod:`homekb.executor.monitor`);
4. on a **mismatch**, record what happened in the KB and **replan** from the new
   state: a grasp that slipped leaves the object where it fell (read back); a
   drawer whose joint did not move although the hand held its handle, twice, is
   told ``homekb:stuck`` (the planner then no longer opens it); an object not seen
   where the KB has it is looked for around the robot and, when seen, given the
   pose the camera found, else told not seen there (``homekb:NonDetection``) and
   the run fails, naming the step.

Bounds (every loop has one): an action with the same arguments fails at most
``max_attempts`` times in a phase (a step's ``attempts`` counts its tries), a
phase replans at most ``max_replans`` times, a run executes at most ``max_steps``
steps, a find or bring searches at most ``max_places`` places (and never more than its
plan has); a planner call has ``plan_timeout`` seconds; every primitive bounds its own
physics steps. Something no retry can
change (an object too wide or too heavy to grasp, a container or object the
simulated world does not have) ends the run at once, and so does a pick with no base
pose from which the arm reaches it (found before anything moves: a retry from the
same state finds none either).

Goals may also be a **sequence** ``(then G1 G2 ...)``: each ``Gi`` (any goal form)
is planned, executed and verified in turn from the state the previous one left,
e.g. ``(then (opened Drawer50) (closed Drawer50))`` opens a drawer and closes it
again. A plan leaves every container that was closed when its phase began closed
at the end (unless its goal says otherwise), also after replanning from the middle.

Goals may also be **object searches**: ``find OBJECT`` and ``bring OBJECT`` (and
``(find OBJECT)``, ``(bring OBJECT)`` as phases of a sequence), with OBJECT a KB
individual, a class or a noun phrase. The robot searches as
:func:`homekb.planning.search.staged` plans on the KB's belief, looking with its
camera and opening and closing containers, updates the KB with what it saw, and for a
bring fetches the object by the planner and brings it back to where the phase began
(:mod:`homekb.executor.search_run`). A run with a search ends by reading back only the
joints and the hand: the KB keeps what the robot saw, not the simulation's truth.

The run ends with a **verification** against the simulation: every object's pose
read back (the whole simulated state), relations recomputed, and each phase's goal
formula evaluated in the KB when the phase ended (the last one again at the end).
:class:`RunReport` is the result: ``status`` (``success``, ``failed``,
``gave-up``), the steps with their outcomes and attempts, the replans, the
verification, where time went (planning, simulation, KB updates), and with
``snapshots`` a PNG before and after each step.
"""

from __future__ import annotations

import json
import math
import struct
import time
import zlib
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pybullet as p
from rdflib import URIRef

from homekb.executor import monitor
from homekb.executor.faults import FaultInjector, Faults
from homekb.executor.primitives import ActionResult, Primitives
from homekb.executor.robot import Robot
from homekb.executor.search_run import HAND_ABOVE, SearchPhase, parse_search_goal
from homekb.executor.state import read_back
from homekb.executor.world import World
from homekb.kb.computables import IN, relations_of
from homekb.kb.errors import InputError
from homekb.kb.namespaces import local_name
from homekb.kb.store import KnowledgeBase
from homekb.planning.goals import Formula
from homekb.planning.household import HouseholdPlan, plan_household
from homekb.planning.problem import BOOKKEEPING, COUNTED, HouseholdProblem

STATUSES = ("success", "failed", "gave-up")
#: The demo task (``make demo``): a cup from the counter into a drawer that must be opened
#: and closed, and the milk from the kitchen table into the refrigerator.
DEMO_GOAL = "(and (in Cup81 Drawer50) (in CowsMilk-Product101 Refrigerator20))"
#: Tries of one action with the same arguments within a phase.
MAX_ATTEMPTS = 4
#: Replans within one phase.
MAX_REPLANS = 8
#: Steps executed in a run (all phases).
MAX_STEPS = 400
#: A joint that did not move this many times while the hand pulled its handle is stuck.
STUCK_CONFIRM = 2
#: A pull that moved the joint less than this share of the way did not move it.
STUCK_SHARE = 0.1
#: The camera finding an object this far (metres) from where the KB has it: it moved.
SEEN_TOLERANCE = 0.10
#: Looking for a missing object: furniture within this distance of the base (metres),
#: at most this many looks.
LOOK_RADIUS = 3.5
MAX_LOOKS = 16
#: A base this close (metres) to the base place a step drives to stays where it is: the
#: manipulation that follows finds its own stance (it drives there by a short path).
NEAR_PLACE = 1.0
#: Seconds an optimal planner call may take before the satisficing planner is asked
#: (fetching a found object: lama-first once parked a cup on the sofa, 4.5 m away, to
#: close the drawer it came from; the optimal plan puts it on the counter above).
OPTIMAL_TIMEOUT = 10.0
#: Snapshot size (pixels).
SNAPSHOT_SIZE = (320, 240)

PICKS = ("pick-up", "pick-from")
PLACES = ("place-in", "place-on")


# ====================================================================== records
@dataclass
class StepRecord:
    """One executed step: the plan action, what happened, and how long it took."""

    number: int
    phase: int
    action: str
    args: list[str]
    outcome: str  # "succeeded" or "failed"
    attempts: int
    message: str
    sim_seconds: float
    elapsed: float  # simulated seconds since the run began, at the end of the step
    wall_seconds: float
    expected: list[str] = field(default_factory=list)
    mismatches: list[str] = field(default_factory=list)
    observed: dict[str, Any] = field(default_factory=dict)
    faults: list[dict] = field(default_factory=list)
    snapshots: dict[str, str] = field(default_factory=dict)

    @property
    def label(self) -> str:
        return describe_step(self.action, self.args)

    def to_dict(self) -> dict[str, Any]:
        return {"number": self.number, "phase": self.phase, "action": self.action,
                "args": self.args, "outcome": self.outcome, "attempts": self.attempts,
                "message": self.message, "sim_seconds": round(self.sim_seconds, 2),
                "elapsed": round(self.elapsed, 2), "wall_seconds": round(self.wall_seconds, 3),
                "expected": self.expected, "mismatches": self.mismatches,
                "observed": self.observed, "faults": self.faults, "snapshots": self.snapshots}


@dataclass
class PhaseRecord:
    """One goal of a sequence (the only one for a plain goal) and how it ended."""

    goal: str
    formula: str | None = None
    verified: bool = False
    unmet: list[str] = field(default_factory=list)
    plans: list[dict[str, Any]] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return {"goal": self.goal, "formula": self.formula, "verified": self.verified,
                "unmet": self.unmet, "plans": self.plans}


@dataclass
class RunReport:
    """The result of :meth:`Executor.run` (see the module docstring)."""

    goal: str
    status: str = "success"
    reason: str = ""
    failed_step: dict[str, Any] | None = None
    steps: list[StepRecord] = field(default_factory=list)
    phases: list[PhaseRecord] = field(default_factory=list)
    replans: int = 0
    verified: bool = False
    unmet: list[str] = field(default_factory=list)
    sim_seconds: float = 0.0
    timing: dict[str, float] = field(default_factory=dict)
    faults: dict[str, Any] = field(default_factory=dict)
    fault_events: list[dict] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    searches: list[dict[str, Any]] = field(default_factory=list)

    @property
    def searched(self) -> list[dict[str, Any]]:
        """The places the find and bring phases searched, in order."""
        return [entry for search in self.searches for entry in search["searched"]]

    @property
    def success(self) -> bool:
        return self.status == "success" and self.verified

    def to_dict(self) -> dict[str, Any]:
        return {"goal": self.goal, "status": self.status, "verified": self.verified,
                "reason": self.reason, "failed_step": self.failed_step,
                "replans": self.replans, "unmet": self.unmet,
                "steps": [s.to_dict() for s in self.steps],
                "phases": [ph.to_dict() for ph in self.phases],
                "sim_seconds": round(self.sim_seconds, 2),
                "timing": {k: round(v, 3) for k, v in self.timing.items()},
                "faults": self.faults, "fault_events": self.fault_events,
                "notes": self.notes, "searched": self.searched, "searches": self.searches}

    def write(self, path: str | Path) -> Path:
        """Write the report as a JSON execution log."""
        out = Path(path)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(self.to_dict(), indent=2, default=str) + "\n",
                       encoding="utf-8")
        return out


@dataclass
class RunOptions:
    """Bounds and outputs of a run (see the module docstring)."""

    max_attempts: int = MAX_ATTEMPTS
    max_replans: int = MAX_REPLANS
    max_steps: int = MAX_STEPS
    plan_timeout: float = 30.0
    max_places: int = 64
    snapshots: Path | None = None
    progress: Callable[[str], None] | None = None


class _Stop(Exception):
    """Ends a run: status and the reason (naming the step)."""

    def __init__(self, status: str, reason: str, step: StepRecord | None = None) -> None:
        super().__init__(reason)
        self.status = status
        self.reason = reason
        self.step = step


# ====================================================================== goals
def split_sequence(goal: str | Mapping[str, Any]) -> list[str | Mapping[str, Any]]:
    """The phases of a goal: ``(then G1 G2 ...)`` gives ``[G1, G2, ...]`` (texts), any
    other goal itself. Bare words inside (``tidy``, a ``.json`` task file) are phases
    too."""
    if isinstance(goal, Mapping):
        return [goal]
    text = str(goal).strip()
    head = text[1:].lstrip().split(None, 1)[0].lower() if text.startswith("(") and \
        len(text) > 1 and text[1:].strip() else ""
    if not head.startswith("then"):
        return [text]
    head_end = text.lower().index("then") + 4
    if head_end < len(text) and text[head_end] not in " \t\n()":
        return [text]  # a predicate that starts with "then"
    phases: list[str | Mapping[str, Any]] = []
    depth, start, i = 0, None, head_end
    body_end = None
    while i < len(text):
        ch = text[i]
        if ch == "(":
            if depth == 0:
                start = i
            depth += 1
        elif ch == ")":
            if depth == 0:
                body_end = i
                break
            depth -= 1
            if depth == 0 and start is not None:
                phases.append(text[start:i + 1])
                start = None
        elif depth == 0 and not ch.isspace():
            j = i
            while j < len(text) and not text[j].isspace() and text[j] not in "()":
                j += 1
            phases.append(text[i:j])
            i = j
            continue
        i += 1
    if depth != 0 or body_end is None:
        raise InputError("unbalanced parenthesis in the (then ...) sequence", source="goal")
    if text[body_end + 1:].strip():
        raise InputError("text after the end of the (then ...) sequence", source="goal",
                         column=body_end + 2)
    if not phases:
        raise InputError("(then ...) needs at least one goal", source="goal")
    for phase in phases:
        if isinstance(phase, str) and phase.lower().startswith("(then"):
            raise InputError("(then ...) sequences do not nest", source="goal")
    return phases


def check_goal(kb: KnowledgeBase, goal: str | Mapping[str, Any]) -> list[str | Mapping[str, Any]]:
    """The phases of ``goal``, each parsed once against the KB so that bad input (an
    unknown name, a malformed formula) is reported before any simulation starts."""
    from homekb.planning.goals import parse_goal

    phases = split_sequence(goal)
    for phase in phases:
        if parse_search_goal(kb, phase) is not None:
            continue
        if not (isinstance(phase, str) and phase.strip().lower() == "tidy"):
            parse_goal(kb, phase)
    return phases


def describe_step(action: str, args: Sequence[str]) -> str:
    """A step as one line with KB names (base places left out: the base finds its own
    stance), e.g. ``pick-up Cup81 CounterTop80``, ``navigate to Drawer13``."""
    names = [local_name(a) for a in args]
    if action == "navigate" and names:  # (from, to) in a plan; (to) in a search
        return f"navigate to {names[-1]}"
    shown = [n for n in names if not n.startswith("BasePlace-") and n != "RobotStart"]
    return " ".join([action, *shown])


# ====================================================================== snapshots
def write_png(path: Path, rgb: np.ndarray) -> None:
    """Write an RGB image (h x w x 3, uint8) as a PNG file (zlib, no other library)."""
    height, width = rgb.shape[:2]
    raw = b"".join(b"\x00" + rgb[row].astype(np.uint8).tobytes() for row in range(height))

    def chunk(kind: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    png = (b"\x89PNG\r\n\x1a\n"
           + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))
    path.write_bytes(png)


def snapshot(world: World, robot: Robot, path: Path,
             size: tuple[int, int] = SNAPSHOT_SIZE) -> Path:
    """A PNG from pybullet's camera: the robot and what it works on, from behind and
    above it."""
    width, height = size
    heading = np.array([math.cos(robot.yaw), math.sin(robot.yaw), 0.0])
    target = np.array([robot.x, robot.y, 0.6]) + 0.7 * heading
    eye = np.array([robot.x, robot.y, 2.6]) - 1.6 * heading
    view = p.computeViewMatrix(eye.tolist(), target.tolist(), [0, 0, 1])
    proj = p.computeProjectionMatrixFOV(60, width / height, 0.05, 20.0)
    renderer = p.ER_BULLET_HARDWARE_OPENGL if world.gui else p.ER_TINY_RENDERER
    _, _, rgba, _, _ = p.getCameraImage(width, height, view, proj, renderer=renderer,
                                        physicsClientId=world.client)
    image = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]
    path.parent.mkdir(parents=True, exist_ok=True)
    write_png(path, image)
    return path


# ====================================================================== the loop
class Executor:
    """Plans, executes and monitors goals on one world and robot (module docstring)."""

    def __init__(self, world: World, robot: Robot, options: RunOptions | None = None,
                 faults: Faults | None = None) -> None:
        self.world = world
        self.robot = robot
        self.kb: KnowledgeBase = world.kb
        self.options = options or RunOptions()
        self.prims = Primitives(world, robot)
        self.faults = faults or Faults()
        self.injector: FaultInjector | None = None
        self._timing = {"planning": 0.0, "simulation": 0.0, "kb": 0.0}
        self._stuck_seen: dict[URIRef, int] = {}
        self._place_xy: dict[URIRef, tuple[float, float]] = {}
        self._formulas: dict[int, Formula | None] = {}
        self._search_checks: dict[int, Callable[[], list[str]]] = {}
        self._sim0 = world.sim_time

    # ------------------------------------------------------------ entry point
    def run(self, goal: str | Mapping[str, Any]) -> RunReport:
        """Carry ``goal`` out (see the module docstring); never raises for what happens
        in the simulation, only for bad input (an unparsable goal, unknown names)."""
        wall0 = time.perf_counter()
        sim0 = self.world.sim_time
        text = goal if isinstance(goal, str) else json.dumps(dict(goal), default=str)
        report = RunReport(goal=text, faults=self.faults.to_dict())
        phases = split_sequence(goal)
        searches = {i: parse_search_goal(self.kb, ph) for i, ph in enumerate(phases, 1)}
        if self.faults.any:
            self.injector = FaultInjector(self.faults, self.world, self.robot).install()
        self._sim0 = sim0
        try:
            for index, phase in enumerate(phases, 1):
                search = searches[index]
                if search is None:
                    self._run_phase(report, index, phase)
                else:
                    record = PhaseRecord(str(phase))
                    report.phases.append(record)
                    SearchPhase(self, report, index, record, search).run()
        except _Stop as stop:
            report.status = stop.status
            report.reason = stop.reason
            if stop.step is not None:
                report.failed_step = {"number": stop.step.number, "action": stop.step.action,
                                      "args": stop.step.args, "label": stop.step.label}
        # the final verification: the whole simulated state read back; after a search
        # only the joints and the hand (the KB keeps what the robot saw, not the truth)
        started = time.perf_counter()
        read_back(self.world, objects=[] if any(searches.values()) else None)
        self._timing["kb"] += time.perf_counter() - started
        last = report.phases[-1] if report.phases else None
        if report.status == "success" and last is not None:
            check = self._search_checks.get(len(report.phases))
            formula = self._formulas.get(len(report.phases))
            last.unmet = check() if check is not None else monitor.unmet(self.kb, formula)
            last.verified = last.verified and not last.unmet
            report.unmet = last.unmet
        report.verified = report.status == "success" and bool(report.phases) and all(
            ph.verified for ph in report.phases)
        if report.status == "success" and not report.verified:
            report.reason = "the goal does not hold in the simulation: " + (
                ", ".join(report.unmet) or "a phase's goal did not hold when it ended")
        report.sim_seconds = self.world.sim_time - sim0
        total = time.perf_counter() - wall0
        report.timing = dict(self._timing, total=total,
                             other=max(0.0, total - sum(self._timing.values())))
        if self.injector is not None:
            report.fault_events = [e.to_dict() for e in self.injector.events]
        return report

    # ------------------------------------------------------------ phases
    def _run_phase(self, report: RunReport, index: int, goal: str | Mapping[str, Any],
                   record: PhaseRecord | None = None, closed: set[URIRef] | None = None,
                   optimal: bool = False) -> None:
        """Plan, execute and replan one goal. ``record``: the phase's record (a new one by
        default); ``closed``: containers, open now, that the plans must close (besides
        those closed when the phase began); ``optimal``: plan with the optimal search."""
        if record is None:
            record = PhaseRecord(goal if isinstance(goal, str) else json.dumps(dict(goal)))
            report.phases.append(record)
        failures: dict[tuple, int] = {}
        failed_in: dict[tuple, tuple | None] = {}
        keep_closed: set[URIRef] | None = None
        extra = set(closed or ())
        replans = 0
        last_failure: StepRecord | None = None
        while True:
            answer = self._plan(goal, keep_closed if keep_closed is not None else extra,
                                optimal)
            hp = answer.problem
            record.plans.append({"status": answer.status, "cost": answer.cost,
                                 "steps": len(answer.steps), "message": answer.message,
                                 "seconds": round(answer.generation_seconds
                                                  + answer.solve_seconds, 3)})
            if hp is not None and index not in self._formulas:
                self._formulas[index] = hp.goal_formula
                record.formula = None if hp.goal_formula is None else str(hp.goal_formula)
                keep_closed = {c for c in hp.openable if not hp.is_open.get(c, False)} | extra
                report.notes += [n for n in answer.notes if n not in report.notes]
            if answer.status not in ("solved", "solved-optimally"):
                why = answer.message or answer.status
                where = (f"after step {last_failure.number} ({last_failure.label}) failed: "
                         f"{last_failure.message}; " if last_failure is not None else
                         f"planning before step {len(report.steps) + 1}: ")
                raise _Stop("failed", f"phase {index}: {where}{why}", last_failure)
            formula = self._formulas.get(index)
            if not answer.result or not answer.result.plan or not answer.result.plan.actions:
                record.unmet = monitor.unmet(self.kb, formula)
                record.verified = not record.unmet
                self._say(f"phase {index}: the goal holds" if record.verified else
                          f"phase {index}: nothing to do, yet {', '.join(record.unmet)}")
                if not record.verified:
                    raise _Stop("failed", f"phase {index}: the planner found nothing to do but "
                                f"{', '.join(record.unmet)} does not hold", last_failure)
                return
            self._say(f"plan{' (replanned)' if replans else ''}: {len(answer.steps)} steps, "
                      f"cost {answer.cost:g}")
            failure = self._execute(report, index, hp, answer, failures, failed_in)
            if failure is None:
                self._sync([])
                record.unmet = monitor.unmet(self.kb, formula)
                if not record.unmet:
                    record.verified = True
                    return
                failure_text = f"the plan ran but {', '.join(record.unmet)} does not hold"
                self._say(f"  {failure_text}; replanning")
            else:
                last_failure = failure
            replans += 1
            report.replans += 1
            if replans > self.options.max_replans:
                raise _Stop("gave-up", f"phase {index}: gave up after {replans - 1} replans"
                            + (f"; the last failure was step {last_failure.number} "
                               f"({last_failure.label}): {last_failure.message}"
                               if last_failure is not None else ""), last_failure)

    def _plan(self, goal: str | Mapping[str, Any], keep_closed: set[URIRef],
              optimal: bool = False) -> HouseholdPlan:
        """A plan from the KB's state; ``optimal`` tries the optimal search first (for at
        most ``OPTIMAL_TIMEOUT`` seconds), then the satisficing one."""
        started = time.perf_counter()
        try:
            if optimal:
                answer = plan_household(self.kb, goal, optimal=True,
                                        timeout=min(OPTIMAL_TIMEOUT, self.options.plan_timeout),
                                        robot_at=(self.robot.x, self.robot.y),
                                        keep_closed=keep_closed)
                if answer.status != "timeout":
                    return answer
            return plan_household(self.kb, goal, timeout=self.options.plan_timeout,
                                  robot_at=(self.robot.x, self.robot.y),
                                  keep_closed=keep_closed)
        finally:
            self._timing["planning"] += time.perf_counter() - started

    # ------------------------------------------------------------ steps
    def _execute(self, report: RunReport, phase: int, hp: HouseholdProblem,
                 answer: HouseholdPlan, failures: dict[tuple, int],
                 failed_in: dict[tuple, tuple | None]) -> StepRecord | None:
        """Run a plan's steps; the failed step (after recording it), or None when all ran.
        ``failures`` counts the failed tries of each action (name and arguments) in the
        phase: a step's attempt is one more than that; ``failed_in`` keeps, for each, its
        last failure's message and :meth:`_world_state` (None when a fault was injected):
        the same again ends the run."""
        assert answer.result is not None and answer.result.plan is not None
        actions = answer.result.plan.actions
        for index, ai in enumerate(actions):
            name = ai.action.name
            if name in BOOKKEEPING:
                continue
            action = name[: -len(COUNTED)] if name.endswith(COUNTED) else name
            iris = monitor.step_arguments(hp, ai)
            args = [str(a) for a in iris if a is not None]
            if len(report.steps) >= self.options.max_steps:
                raise _Stop("gave-up", f"the run reached its bound of {self.options.max_steps} "
                            "steps")
            key = (action, tuple(args))
            fraction = (self._opening(hp, actions[index + 1:], iris[0])
                        if action == "open" and iris[0] is not None else None)
            step = self._step(report, phase, hp, ai, action, iris, args,
                              failures.get(key, 0) + 1, fraction)
            if step.outcome == "succeeded":
                continue
            failures[key] = failures.get(key, 0) + 1
            if step.observed.get("primitive", {}).get("no_stance"):
                raise _Stop("failed", f"step {step.number} ({step.label}): {step.message} "
                            "(the robot and the world are as they were: a retry would find "
                            "the same)", step)
            state = (step.message, self._world_state())
            if not step.faults and failed_in.get(key) == state:
                raise _Stop("failed", f"step {step.number} ({step.label}) failed as it did "
                            f"the time before, with no object, door or drawer moved since: "
                            f"{step.message} (a retry would most likely find the same)", step)
            failed_in[key] = None if step.faults else state
            if failures[key] >= self.options.max_attempts:
                raise _Stop("gave-up", f"step {step.number} ({step.label}) failed "
                            f"{failures[key]} times; the last time: {step.message}", step)
            return step
        return None

    def _world_state(self) -> tuple:
        """What a retry depends on besides the robot's own place: where each object is
        (to the centimetre), what the hand holds and how far each door and drawer is
        open (to the hundredth)."""
        world = self.world
        grasp = self.robot.grasp
        held = None if grasp is None else grasp.body
        return (held,
                tuple((str(iri), *np.round(world.object_pose(iri)[:3, 3], 2))
                      for iri, info in sorted(world.objects.items(), key=lambda o: str(o[0]))
                      if info.body != held),  # the held one goes where the hand does
                tuple((name, round(world.joint_value(art), 2))
                      for name, art in sorted(world.articulations.items())))

    def _opening(self, hp: HouseholdProblem, later: Sequence[Any], container: URIRef
                 ) -> float | None:
        """How far (a share of its joint range) an ``open`` of ``container`` pulls it:
        when the rest of the plan (``later``) picks things up and puts them into it
        before closing it, and takes nothing out of it, what
        :meth:`Primitives.opening_for` says (short of all the way only when a drawer
        open all the way keeps a pick out of reach); None (the primitive's default)
        otherwise."""
        puts: list[URIRef] = []
        picks: list[URIRef] = []
        for ai in later:
            name = ai.action.name
            action = name[: -len(COUNTED)] if name.endswith(COUNTED) else name
            iris = monitor.step_arguments(hp, ai)
            if action == "close" and iris[0] == container:
                break
            if action == "pick-from" and iris[1] == container:
                return None
            if action == "place-in" and iris[1] == container and iris[0] is not None:
                puts.append(iris[0])
            elif action in PICKS and iris[0] is not None:
                picks.append(iris[0])
        if not puts or not picks:
            return None
        started = time.perf_counter()
        try:
            return self.prims.opening_for(container, puts, picks)
        finally:
            self._timing["simulation"] += time.perf_counter() - started

    def _step(self, report: RunReport, phase: int, hp: HouseholdProblem, ai: Any, action: str,
              iris: list[URIRef | None], args: list[str], attempt: int,
              fraction: float | None = None) -> StepRecord:
        number = len(report.steps) + 1
        step = StepRecord(number, phase, action, args, "failed", attempt, "", 0.0, 0.0, 0.0)
        report.steps.append(step)
        sim0, wall0 = self.world.sim_time, time.perf_counter()
        fired = len(self.injector.events) if self.injector is not None else 0
        if self.options.snapshots is not None:
            step.snapshots["before"] = str(snapshot(
                self.world, self.robot, self.options.snapshots / f"step{number:03d}-before.png"))
        try:
            problem = monitor.unmodelled_problem(self.world, action, iris)
            if problem is not None:
                step.message = problem
                raise _Stop("failed", f"step {number} ({step.label}): {problem}", step)
            expectations = monitor.expected_effects(hp, ai)
            step.expected = [str(e) for e in expectations]
            result, moved = self._act(step, action, iris, hp, fraction)
            step.message = result.message
            step.observed["primitive"] = {"success": result.success, **_jsonable(result.data)}
            state = self._sync(moved)
            step.observed["state"] = state
            context = monitor.Context((self.robot.x, self.robot.y), self._place_xy)
            mismatches = monitor.check(self.kb, expectations, context)
            step.mismatches = [str(m) for m in mismatches]
            ok = result.success and not mismatches
            step.outcome = "succeeded" if ok else "failed"
            if not ok:
                self._record_failure(step, action, iris, result)
        finally:
            step.sim_seconds = self.world.sim_time - sim0
            step.elapsed = self.world.sim_time - self._sim0
            step.wall_seconds = time.perf_counter() - wall0
            if self.injector is not None:
                step.faults = [e.to_dict() for e in self.injector.events[fired:]]
            if self.options.snapshots is not None:
                step.snapshots["after"] = str(snapshot(
                    self.world, self.robot, self.options.snapshots / f"step{number:03d}-after.png"))
            self._progress(step)
        return step

    def _act(self, step: StepRecord, action: str, iris: list[URIRef | None],
             hp: HouseholdProblem, fraction: float | None = None
             ) -> tuple[ActionResult, list[URIRef]]:
        """Run the primitive for a step; also the objects it moved (to read back);
        ``fraction``: how far an ``open`` opens (a share of the joint's range; None: the
        primitive's default)."""
        prims = self.prims
        started = time.perf_counter()
        try:
            if action == "navigate":
                place = hp.basemap.places.get(iris[1]) if iris[1] is not None else None
                if place is None:
                    return ActionResult("navigate", tuple(step.args), False,
                                        "the plan's base place is unknown"), []
                near = math.hypot(place.x - self.robot.x, place.y - self.robot.y)
                if near <= NEAR_PLACE:
                    self._place_xy[place.iri] = (self.robot.x, self.robot.y)
                    return ActionResult("navigate", tuple(step.args), True, (
                        f"already {near:.2f} m from {place.name}: the next step finds its "
                        "stance from here"), data={"skipped": True}), []
                result = prims.navigate((place.x, place.y, place.yaw))
                if not result.success and place.serves:
                    result = prims.navigate(place.serves[0])  # from the KB box instead
                goal = result.data.get("goal")
                if goal is not None:
                    self._place_xy[place.iri] = (float(goal[0]), float(goal[1]))
                return result, []
            if action in ("open", "close"):
                container = iris[0]
                assert container is not None
                inside = [o for o in self.kb.derived.subjects(IN, container)
                          if isinstance(o, URIRef) and o in self.world.objects]
                if action == "close":
                    result = prims.close(container)
                elif fraction is None:
                    result = prims.open(container)
                else:
                    result = prims.open(container, fraction)
                return result, inside
            if action in PICKS:
                obj = iris[0]
                assert obj is not None
                found = self._find(step, obj)
                if found is not None:
                    return found, [obj]
                return prims.pick(obj), [obj]
            if action in PLACES:
                obj, target = iris[0], iris[1]
                assert obj is not None and target is not None
                result = (prims.place_in(obj, target) if action == "place-in"
                          else prims.place_on(obj, target))
                return result, [obj]
            return ActionResult(action, tuple(step.args), False,
                                f"no primitive carries out {action}"), []
        finally:
            self._timing["simulation"] += time.perf_counter() - started

    def _find(self, step: StepRecord, obj: URIRef) -> ActionResult | None:
        """Look for ``obj`` where the KB has it before picking it. None when it is there;
        else a failed result (the KB updated: a new pose where the camera saw it, or a
        not-seen record, after which the run stops)."""
        prims, kb = self.prims, self.kb
        name = local_name(str(obj))
        believed = kb.pose(obj)
        seen = prims.locate(obj)
        step.observed["looked"] = [seen.message]
        if not seen.success and believed is not None and seen.data.get("blocked"):
            # furniture stands between the camera and where the KB has it (the door the
            # robot just opened, from where the opening left the base): look again from
            # where nothing does
            stance = prims.view_stance(believed[:3, 3])
            if stance is not None:
                moved = prims.navigate(stance)
                step.observed["looked"].append(
                    f"to see it: {moved.message}" if moved.success else
                    f"no clear view: {moved.message}")
                if moved.success:
                    seen = prims.locate(obj)
                    step.observed["looked"].append(seen.message)
        if not seen.success and believed is not None:
            seen = self._look_down_into(obj, believed, seen, step)
        if not seen.success:  # look round: the furniture near the base, nearest first
            for _, top in self._places_near():
                look = prims.locate(obj, look_at=top)
                step.observed["looked"].append(look.message)
                if look.success:
                    seen = look
                    break
        position = seen.data.get("position")
        if seen.success and position is not None and believed is not None and \
                float(np.linalg.norm(np.asarray(position) - believed[:3, 3])) <= SEEN_TOLERANCE:
            monitor.forget_not_seen(kb, obj)
            return None
        inside = sorted(monitor.located(kb, obj, "in"), key=str)
        on = sorted(monitor.located(kb, obj, "on"), key=str)
        support = inside + on
        where = " and ".join([*(f"in {local_name(str(c))}" for c in inside),
                              *(f"on {local_name(str(c))}" for c in on)]) or "at its last pose"
        started = time.perf_counter()
        try:
            if seen.success and position is not None:
                pose = np.eye(4) if believed is None else believed.copy()
                pose[:3, 3] = position
                kb.set_pose(obj, pose)
                monitor.forget_not_seen(kb, obj)
                kb.refresh()
                now = sorted({*monitor.located(kb, obj, "in"), *monitor.located(kb, obj, "on")},
                             key=str)
                step.observed["moved_to"] = [round(float(v), 3) for v in position]
                return ActionResult("pick", (name,), False, (
                    f"{name} is not where the map said ({where}): seen at ({position[0]:.2f}, "
                    f"{position[1]:.2f}, {position[2]:.2f})"
                    + (f", {'in or on ' + ', '.join(local_name(str(s)) for s in now)}"
                       if now else ", on nothing the robot can reach from a base place")
                    + "; the KB has its new pose"), {"moved": True})
            monitor.record_not_seen(kb, obj, support, self.world.sim_time)
        finally:
            self._timing["kb"] += time.perf_counter() - started
        message = (f"{name} is not where the map said ({where}) and was not seen around the "
                   f"robot at ({self.robot.x:.2f}, {self.robot.y:.2f}); the KB records it as "
                   "not seen there")
        step.message = message
        raise _Stop("failed", f"step {step.number} ({step.label}): {message}", step)

    def _look_down_into(self, obj: URIRef, believed: np.ndarray, seen: ActionResult,
                        step: StepRecord) -> ActionResult:
        """Look for ``obj`` with the hand's camera, down into the container the KB has it
        in (a deep, narrow one hides its floor from the mast camera); ``seen`` unless
        that shows it."""
        for container in sorted(monitor.located(self.kb, obj, "in"), key=str):
            if container not in self.world.box_links and \
                    self.world.articulation_of(container) is None:
                continue
            pose, size = self.prims.current_box(container)
            look = self.prims.look_down(believed[:3, 3], float(pose[2, 3] + size[2] / 2
                                                               + HAND_ABOVE), container)
            step.observed["looked"].append(look.message)
            found = look.data.get("seen", {}).get(str(obj))
            if found is not None:
                return ActionResult("locate", seen.args, True, look.message, data={
                    "visible": True, "pixels": found["pixels"],
                    "position": found["position"]})
        return seen

    def _places_near(self) -> list[tuple[URIRef, np.ndarray]]:
        """Furniture to look at for a missing object: tops of boxes near the robot."""
        relations = relations_of(self.kb)
        robot = np.array([self.robot.x, self.robot.y])
        found = []
        items = set(self.world.objects)
        for iri in relations.objects():
            if iri in items:
                continue
            box = relations.box(iri)
            if box is None or float(np.max(2 * box.half)) > 6.0:
                continue  # rooms
            top = box.center.copy()
            top[2] = float(box.corners[:, 2].max())
            distance = float(np.linalg.norm(top[:2] - robot))
            if distance <= LOOK_RADIUS:
                found.append((distance, iri, top))
        found.sort(key=lambda f: f[0])
        return [(iri, top) for _, iri, top in found[:MAX_LOOKS]]

    def _record_failure(self, step: StepRecord, action: str, iris: list[URIRef | None],
                        result: ActionResult) -> None:
        """Tell the KB what a failed step showed beyond the read-back state."""
        if action not in ("open", "close") or iris[0] is None:
            return
        data = result.data
        if "start" not in data or "joint" not in data or "goal" not in data:
            return  # the hand never held the handle: not evidence about the joint
        travel = abs(float(data["goal"]) - float(data["start"]))
        moved = abs(float(data["joint"]) - float(data["start"]))
        if travel <= 0 or moved >= STUCK_SHARE * travel:
            return
        art = self.world.articulation_of(iris[0])
        joint = None if art is None else art.joint_iri
        if joint is None:
            return
        self._stuck_seen[joint] = self._stuck_seen.get(joint, 0) + 1
        step.observed["stuck_evidence"] = self._stuck_seen[joint]
        if self._stuck_seen[joint] >= STUCK_CONFIRM:
            monitor.record_stuck(self.kb, joint)
            step.message += (f"; {local_name(str(iris[0]))} is stuck: its joint "
                             f"{local_name(str(joint))} did not move in "
                             f"{self._stuck_seen[joint]} pulls (told the KB)")

    def _sync(self, moved: Sequence[URIRef]) -> dict[str, Any]:
        """Read the simulation back (joints, the hand, the objects a step moved)."""
        started = time.perf_counter()
        try:
            return read_back(self.world, objects=moved).to_dict()
        finally:
            self._timing["kb"] += time.perf_counter() - started

    # ------------------------------------------------------------ output
    def _progress(self, step: StepRecord) -> None:
        outcome = "ok" if step.outcome == "succeeded" else "FAILED"
        retry = f" (attempt {step.attempts})" if step.attempts > 1 else ""
        line = (f"{step.number:3d}. {step.label}{retry}: {outcome} "
                f"[{step.sim_seconds:.1f} s, t={step.elapsed:.1f} s] {step.message}")
        if step.mismatches:
            line += " | " + "; ".join(step.mismatches)
        self._say(line)

    def _say(self, text: str) -> None:
        if self.options.progress is not None:
            self.options.progress(text)


# ====================================================================== set-up
#: The real IAI kitchen, as ``--world`` names it.
IAI_KITCHEN = "iai-kitchen"


def default_data_dir() -> Path:
    """The shared data folder: ``$HOMEKB_DATA``, else ``../shared/data`` beside the
    project folder."""
    import os

    env = os.environ.get("HOMEKB_DATA")
    if env:
        return Path(env)
    return Path(__file__).resolve().parents[1].parent / "shared" / "data"


def world_maps(world: str | None, data: str | Path | None = None) -> list[str] | None:
    """The maps a ``--world`` needs when no ``--map`` is given (room.owl for the IAI
    kitchen), or None."""
    if world != IAI_KITCHEN:
        return None
    from homekb.executor.urdf_world import iai_kitchen_paths

    _, room = iai_kitchen_paths(data or default_data_dir())
    if not room.exists():
        raise InputError(f"the IAI kitchen's room.owl is not in {room.parent} (give --data)")
    return [str(room)]


def load_world(kb: KnowledgeBase, world: str | None = None, gui: bool = False,
               data: str | Path | None = None) -> tuple[World, dict[str, Any]]:
    """The simulated world for a KB: built from its map (``world`` None), the IAI
    kitchen's URDF (``iai-kitchen``) or any URDF file, matched to the KB's containers.
    Also a summary of the match (empty for a world built from the map)."""
    from homekb.executor.world import build_from_kb

    if world is None:
        return build_from_kb(kb, gui=gui), {}
    from homekb.executor.urdf_world import (
        iai_kitchen_paths,
        load_urdf_world,
        register_unmatched,
    )

    if world == IAI_KITCHEN:
        urdf, _ = iai_kitchen_paths(data or default_data_dir())
    else:
        urdf = Path(world)
    if not urdf.is_file():
        raise InputError(f"no such URDF: {urdf}" + (" (give --data)" if world == IAI_KITCHEN
                                                    else ""))
    sim, match = load_urdf_world(kb, urdf, gui=gui)
    added = register_unmatched(kb, sim, match)
    summary = {"urdf": str(urdf), "matched": dict(match.pairs),
               "unmatched_kb": list(match.unmatched_kb),
               "unmatched_urdf": list(match.unmatched_urdf),
               "added_to_kb": {local_name(str(k)): v for k, v in added.items()}}
    return sim, summary


def place_robot(world: World, at: tuple[float, float] | None = None) -> Robot:
    """The robot, at ``at`` or where the planner starts by default (the free point
    nearest the middle of the rooms), moved to the nearest spot where it can turn."""
    from homekb.planning.navigation import default_start

    x, y = at if at is not None else default_start(world.kb)
    robot = Robot(world, x, y, 0.0)
    fx, fy, _ = Primitives(world, robot).place_pose((x, y, 0.0))
    if (fx, fy) != (x, y):
        robot.set_base(fx, fy, 0.0)
    return robot


def _jsonable(data: Mapping[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in data.items():
        if isinstance(value, np.ndarray):
            value = value.tolist()
        elif isinstance(value, tuple):
            value = [float(v) if isinstance(v, (int, float, np.floating)) else v for v in value]
        elif isinstance(value, np.floating):
            value = float(value)
        out[key] = value
    return out


__all__ = ["DEMO_GOAL", "Executor", "IAI_KITCHEN", "PhaseRecord", "RunOptions", "RunReport",
           "STATUSES", "StepRecord", "check_goal", "default_data_dir", "describe_step",
           "load_world", "place_robot", "snapshot", "split_sequence", "world_maps", "write_png"]
