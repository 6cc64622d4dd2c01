"""Fault injection for tests and demos: grasps that slip, stuck drawers, moved objects.

Every fault acts on the simulation only, never on the KB, so that the executor
has to find out by monitoring (:mod:`homekb.executor.monitor`):

* ``fail_grasp`` (``--fail-grasp P``): each grasp of an object that would hold
  fails with probability ``P``, drawn from a ``random.Random(seed)`` so that a run
  repeats exactly: the fingers close on the object, then slip off it before the
  arm lifts (the hand reports that the fingers did not close; the object stays
  where it was, up to the nudge the fingers gave it). Handle grasps never fail;
* ``stuck`` (``--stuck DRAWER``): the joint of each named container (a KB name, or
  a world joint name) gets a friction force no hand overcomes
  (:meth:`homekb.executor.world.World.set_joint_friction`): pulling the handle
  moves nothing;
* ``moved`` (``--move-object OBJ X Y Z``): before the run starts, the object is put
  at ``(X, Y, Z)`` (its box centre, orientation kept) and left to settle: the map
  is outdated, as a home's map is when people tidy up.

:class:`FaultInjector` installs them on a world and robot and records each fault
that fired (:attr:`FaultInjector.events`), which the execution log shows.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass, field

import pybullet as p
from rdflib import URIRef

from homekb.executor.robot import Robot
from homekb.executor.world import Articulation, World
from homekb.kb.errors import InputError
from homekb.kb.names import resolve
from homekb.kb.namespaces import local_name

#: The friction force (N) or torque (N m) of a stuck joint: far beyond the grasp's 800 N.
STUCK_FRICTION = 1.0e6


@dataclass
class Faults:
    """Which faults to inject (see the module docstring)."""

    fail_grasp: float = 0.0
    stuck: list[str] = field(default_factory=list)
    moved: list[tuple[str, tuple[float, float, float]]] = field(default_factory=list)
    seed: int = 0

    def __post_init__(self) -> None:
        if not 0.0 <= self.fail_grasp <= 1.0:
            raise InputError(f"--fail-grasp takes a probability in [0, 1], got {self.fail_grasp:g}")

    @property
    def any(self) -> bool:
        """Whether any fault is asked for."""
        return bool(self.fail_grasp or self.stuck or self.moved)

    def to_dict(self) -> dict:
        return {"fail_grasp": self.fail_grasp, "stuck": list(self.stuck),
                "moved": [{"object": o, "position": list(xyz)} for o, xyz in self.moved],
                "seed": self.seed}


@dataclass
class FaultEvent:
    """A fault that fired: its kind, what it hit, and when (simulated seconds)."""

    kind: str
    target: str
    sim_time: float
    detail: str = ""

    def to_dict(self) -> dict:
        return {"kind": self.kind, "target": self.target, "sim_time": round(self.sim_time, 2),
                "detail": self.detail}


class FaultInjector:
    """Installs :class:`Faults` on a world and its robot; records the faults that fire."""

    def __init__(self, faults: Faults, world: World, robot: Robot) -> None:
        self.faults = faults
        self.world = world
        self.robot = robot
        self.rng = random.Random(faults.seed)
        self.events: list[FaultEvent] = []
        self.stuck: dict[str, Articulation] = {}

    def install(self) -> FaultInjector:
        """Apply the set-up faults (stuck joints, moved objects) and hook the grasp."""
        for name in self.faults.stuck:
            art = self._articulation(name)
            self.world.set_joint_friction(art, STUCK_FRICTION)
            self.stuck[name] = art
            self.events.append(FaultEvent("stuck", name, self.world.sim_time,
                                          f"joint {local_name(art.name)} locked"))
        for name, position in self.faults.moved:
            self._move(name, position)
        if self.faults.fail_grasp > 0:
            self._hook_grasp()
        return self

    # --------------------------------------------------------------- faults
    def _articulation(self, name: str) -> Articulation:
        if name in self.world.articulations:
            return self.world.articulations[name]
        iri = resolve(self.world.kb, name)
        art = self.world.articulation_of(iri)
        if art is None:
            raise InputError(f"--stuck {name}: the simulated world has no joint that opens "
                             f"{local_name(str(iri))}")
        return art

    def _move(self, name: str, position: Sequence[float]) -> None:
        world = self.world
        iri = resolve(world.kb, name)
        info = world.objects.get(URIRef(str(iri)))
        if info is None:
            raise InputError(f"--move-object {name}: {local_name(str(iri))} is no movable "
                             "object of the simulated world")
        _, quat = p.getBasePositionAndOrientation(info.body, physicsClientId=world.client)
        p.resetBasePositionAndOrientation(info.body, [float(v) for v in position], quat,
                                          physicsClientId=world.client)
        p.resetBaseVelocity(info.body, [0, 0, 0], [0, 0, 0], physicsClientId=world.client)
        world.settle()
        now = world.object_pose(info.iri)[:3, 3]
        self.events.append(FaultEvent(
            "moved", local_name(str(iri)), world.sim_time,
            "put at ({:.2f}, {:.2f}, {:.2f}), settled at ({:.2f}, {:.2f}, {:.2f})".format(
                *position, *now)))

    def _hook_grasp(self) -> None:
        robot, world = self.robot, self.world
        original = robot.close_on

        def close_on(body: int, link: int = -1, max_steps: int = 240) -> bool:
            closed = original(body, link, max_steps)
            obj = next((iri for iri, info in world.objects.items() if info.body == body), None)
            if closed and link < 0 and obj is not None and \
                    self.rng.random() < self.faults.fail_grasp:
                self.events.append(FaultEvent("grasp-slip", local_name(str(obj)),
                                              world.sim_time, "the fingers slipped off"))
                return False
            return closed

        robot.close_on = close_on  # type: ignore[method-assign]


__all__ = ["FaultEvent", "FaultInjector", "Faults", "STUCK_FRICTION"]
