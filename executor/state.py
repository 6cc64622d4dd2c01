"""Monitoring: read the simulation back into the KB.

After a primitive, :func:`read_back` writes what the simulation shows into the
KB through its write API, so that the computables (``in-ContGeneric``,
``on-Physical``) and every query see the executed state:

* every joint the world maps to a KB joint gets the simulated value
  (``kb.set_joint_value``), and every KB box riding on the joint's link (a
  drawer's box, front and handle; a door and its handle) the pose the simulation
  gives it. (Not :func:`homekb.kb.articulation.set_joint`: it finds the joint's
  container among the joint's ``connectedTo-Rigidly`` individuals, and for
  room.owl's doors and drawers may take the front for the container and move the
  carcass with it; without a joint direction it turns doors about a vertical
  axis, where the URDF knows the real one.) Objects inside move in the KB when
  they are among the objects read back (the loop reads back a container's
  contents after opening or closing it);
* every movable object (or those asked for: the ones a step moved) gets its
  simulated pose (``kb.set_pose``) when it moved
  more than ``POSITION_TOLERANCE`` or turned more than ``ANGLE_TOLERANCE``
  (objects in a drawer that opened are first carried by ``set_joint``, then put
  where the simulation has them);
* what the gripper holds is told as ``homekb:holding`` of the robot individual
  ``ROBOT`` (and forgotten when it holds nothing).

The report says what changed, for an execution log.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field

import numpy as np
from rdflib import RDF, URIRef

from homekb.executor.world import LinkRef, World
from homekb.kb.articulation import current_value
from homekb.kb.namespaces import HOMEKB, KNOWROB, local_name

#: Smaller changes than these are not written back (metres, radians, joint units).
POSITION_TOLERANCE = 0.002
ANGLE_TOLERANCE = 0.01
JOINT_TOLERANCE = 0.002
#: The robot individual and the property that says what it holds.
ROBOT = HOMEKB.Robot1
HOLDING = HOMEKB.holding


@dataclass
class StateReport:
    """What :func:`read_back` changed in the KB."""

    joints: dict[str, tuple[float, float]] = field(default_factory=dict)
    moved: dict[str, float] = field(default_factory=dict)
    held: str | None = None

    def to_dict(self) -> dict:
        return {"joints": {k: list(v) for k, v in self.joints.items()},
                "moved": dict(self.moved), "held": self.held}


def held_object(world: World) -> URIRef | None:
    """The KB individual the robot's hand holds, if any."""
    robot = world.robot
    body = None if robot is None else robot.held_body()
    if body is None:
        return None
    return next((iri for iri, info in world.objects.items() if info.body == body), None)


def read_back(world: World, refresh: bool = True,
              objects: Iterable[URIRef] | None = None) -> StateReport:
    """Write joint values, object poses and the held object from the simulation to the KB.

    ``objects`` limits the poses written to those objects (and the held one): what a
    robot knows after a step without looking, the objects it moved. None writes
    every object's pose (the simulation's whole state, as a final verification
    reads it).
    """
    kb = world.kb
    report = StateReport()
    with kb.transaction():
        for articulation in world.articulations.values():
            joint = articulation.joint_iri
            if joint is None:
                continue
            value = world.joint_value(articulation)
            low, high = articulation.limits
            kb_low, kb_high = kb.joint_limits(joint)  # a URDF's pi/2 is a map's 1.57
            low = low if kb_low is None else max(low, kb_low)
            high = high if kb_high is None else min(high, kb_high)
            value = float(np.clip(value, low, high))
            old = current_value(kb, joint)
            if abs(value - old) > JOINT_TOLERANCE:
                kb.set_joint_value(joint, value)
                ref = LinkRef(articulation.body, articulation.joint)
                for part, (link, local, _) in world.box_links.items():
                    if link == ref and part not in world.objects:
                        kb.set_pose(part, world.link_pose(link) @ local)
                report.joints[local_name(str(joint))] = (old, value)
        chosen = world.objects if objects is None else [
            o for o in dict.fromkeys([*objects, *([] if held_object(world) is None
                                                  else [held_object(world)])])
            if o in world.objects]
        for iri in chosen:
            pose = world.object_pose(iri)
            known = kb.pose(iri)
            if known is not None:
                shift = float(np.linalg.norm(pose[:3, 3] - known[:3, 3]))
                turn = math.acos(float(np.clip((np.trace(known[:3, :3].T @ pose[:3, :3]) - 1) / 2,
                                               -1.0, 1.0)))
                if shift <= POSITION_TOLERANCE and turn <= ANGLE_TOLERANCE:
                    continue
            else:
                shift = float("nan")
            kb.set_pose(iri, pose)
            report.moved[local_name(str(iri))] = shift
        held = held_object(world)
        current = set(kb.dataset.objects(ROBOT, HOLDING))
        if held is None and current:
            kb.forget(ROBOT, HOLDING, None)
        elif held is not None and current != {held}:
            kb.forget(ROBOT, HOLDING, None)
            kb.tell(ROBOT, RDF.type, KNOWROB.Robot)
            kb.tell(ROBOT, HOLDING, held)
        report.held = None if held is None else local_name(str(held))
    if refresh:
        kb.refresh()
    return report
