"""The robot: a Franka Panda arm on a mobile base with a torso lift, in pybullet.

Model
-----
* **Base**: a 0.44 m square chassis (0.20 m high) that moves in x, y and yaw. It is
  driven kinematically (``resetBasePositionAndOrientation`` every physics step
  at a bounded speed), as a planar holonomic base; :meth:`Robot.drive` follows a
  path segment by segment, turning in place first, and stops at the first
  contact with furniture (checked with ``getClosestPoints``).
* **Torso lift**: the arm stands on a column at the chassis front whose height
  (the arm base height) ranges over ``LIFT_RANGE``, like a PR2's torso; it is
  set together with the base.
* **Arm**: ``franka_panda/panda.urdf`` from ``pybullet_data`` on a fixed base that
  rides on the column. Its seven joints are position-controlled motors with the
  Panda's torque limits (87 / 12 N m); a motion is a sequence of inverse
  kinematics targets (``calculateInverseKinematics``, refined on a kinematic
  copy of the arm in a second, headless client so that the real simulation is
  never disturbed) followed for a bounded number of steps.
* **Carrying**: the base drives with the arm folded, an object in the hand hanging
  upright above the chassis front (:meth:`Robot.carry`).
* **Gripper**: the Panda's two prismatic fingers, force-controlled; their
  travel is widened from 0.04 to ``FINGER_TRAVEL`` per finger so that the 8 cm
  cups of the demo home fit (a wide-jaw variant of the hand).

Grasp model
-----------
Friction grasps of small objects with the Panda fingers in pybullet slip and
jitter, so a grasp is modelled the way many simulators do it: the arm really
approaches the object or handle (IK, motors), the fingers really close on it
under force, and only when **both fingers touch it** (``getContactPoints``) is a
fixed constraint created between the hand and the object (or the drawer or door
link), keeping their relative pose. Releasing removes the constraint and opens
the fingers. Objects are never moved except by physics and this constraint.
"""

from __future__ import annotations

import contextlib
import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pybullet as p
import pybullet_data

from homekb.executor.transforms import (
    from_pos_quat,
    planar_pose,
    to_pos_quat,
    wrap_angle,
)
from homekb.executor.world import ROBOT_GROUP, TIME_STEP, LinkRef, World, quiet_stdout

#: Chassis size (x, y, z) in metres and the radius that bounds the robot's footprint.
CHASSIS = (0.44, 0.44, 0.20)
FOOTPRINT_RADIUS = 0.32
#: How far ahead of the chassis centre the arm's base stands (metres).
ARM_FORWARD = 0.12
#: Range of the arm base's height above the floor (the torso lift), metres.
LIFT_RANGE = (0.25, 1.15)
#: Base speeds: metres and radians per second.
DRIVE_SPEED = 0.6
TURN_SPEED = 1.5
#: Travel of each Panda finger (metres): the hand opens to twice this.
FINGER_TRAVEL = 0.055
#: The widest an object may be between the fingers (metres): the opening, less a margin.
GRASP_OPENING = 2 * FINGER_TRAVEL - 0.01
ARM_JOINTS = tuple(range(7))
FINGERS = (9, 10)
HAND_LINK = 8
TCP_LINK = 11  # panda_grasptarget, between the fingertips
ARM_FORCES = (87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0)
ARM_SPEED = 1.2  # rad/s per joint
#: Along a straight hand motion, no joint may turn more than this (radians) between two
#: waypoints (a 2 cm step): a larger turn is a change of the arm's branch.
LINE_JUMP = 0.6
#: A folded arm that keeps the hand above the chassis while driving.
TUCKED = (0.0, -1.2, 0.0, -2.6, 0.0, 1.5, 0.785)
#: Default joint configuration for inverse kinematics' null space (hand forward, level).
READY = (0.0, -0.3, 0.0, -2.0, 0.0, 1.75, 0.785)
#: Further IK seeds, tried when the first ones fail (found by a seeded random search as the
#: ones from which pybullet's solver reaches most horizontal-approach poses in front).
EXTRA_SEEDS = ((0.12, -0.27, -2.73, -2.53, 2.64, 0.55, 2.09),
               (0.87, 0.41, -2.53, -2.37, 0.44, 1.45, 2.92),
               (2.26, 0.04, -0.92, -0.02, -1.09, 0.63, 2.26))


@dataclass
class Grasp:
    """What the hand holds: a body and link, through a fixed constraint; ``rim``: a flat
    object held by its rim, the fingers across its thickness."""

    body: int
    link: int
    constraint: int
    rim: bool = False


class Robot:
    """A Panda on a holonomic base with a lift; see the module docstring."""

    def __init__(self, world: World, x: float = 0.0, y: float = 0.0, yaw: float = 0.0,
                 lift: float = 0.6) -> None:
        self.world = world
        self.client = world.client
        c = self.client
        chassis_col = p.createCollisionShape(p.GEOM_BOX,
                                             halfExtents=[v / 2 for v in CHASSIS],
                                             physicsClientId=c)
        chassis_vis = p.createVisualShape(p.GEOM_BOX, halfExtents=[v / 2 for v in CHASSIS],
                                          rgbaColor=(0.25, 0.25, 0.3, 1), physicsClientId=c)
        self.chassis = p.createMultiBody(0, chassis_col, chassis_vis, physicsClientId=c)
        column_half = (0.07, 0.07, 0.6)
        column_col = p.createCollisionShape(p.GEOM_BOX, halfExtents=column_half,
                                            physicsClientId=c)
        column_vis = p.createVisualShape(p.GEOM_BOX, halfExtents=column_half,
                                         rgbaColor=(0.5, 0.5, 0.55, 1), physicsClientId=c)
        self.column = p.createMultiBody(0, column_col, column_vis, physicsClientId=c)
        with quiet_stdout():
            self.arm = p.loadURDF(pybullet_data.getDataPath() + "/franka_panda/panda.urdf",
                                  useFixedBase=True, physicsClientId=c)
            self._shadow_client = p.connect(p.DIRECT)
            self._shadow = p.loadURDF(pybullet_data.getDataPath() + "/franka_panda/panda.urdf",
                                      useFixedBase=True, physicsClientId=self._shadow_client)
        for body in (self.chassis, self.column):
            world.set_group(LinkRef(body), ROBOT_GROUP)
        for link in range(-1, p.getNumJoints(self.arm, physicsClientId=c)):
            world.set_group(LinkRef(self.arm, link), ROBOT_GROUP)
        for finger in FINGERS:
            for client, body in ((c, self.arm), (self._shadow_client, self._shadow)):
                p.changeDynamics(body, finger, jointLowerLimit=0.0, jointUpperLimit=FINGER_TRAVEL,
                                 physicsClientId=client)
            p.changeDynamics(self.arm, finger, lateralFriction=1.2, physicsClientId=c)
        info = [p.getJointInfo(self.arm, j, physicsClientId=c) for j in ARM_JOINTS]
        self._lower = [i[8] for i in info]
        self._upper = [i[9] for i in info]
        self.grasp: Grasp | None = None
        self._tolerated: set[int] = set()
        self._tolerance_left = 0.0
        self.x, self.y, self.yaw, self.lift = x, y, yaw, float(np.clip(lift, *LIFT_RANGE))
        self._place_base()
        for j, q in zip(ARM_JOINTS, TUCKED, strict=True):
            p.resetJointState(self.arm, j, q, physicsClientId=c)
        self._targets = list(TUCKED)
        self._hold_arm()
        self.set_fingers(FINGER_TRAVEL * 2)
        world.robot = self

    # ---------------------------------------------------------------- base
    def base_pose(self) -> np.ndarray:
        """The chassis centre on the floor as a 4x4 pose (z = 0)."""
        return planar_pose(self.x, self.y, self.yaw)

    def arm_base_pose(self, x: float | None = None, y: float | None = None,
                      yaw: float | None = None, lift: float | None = None) -> np.ndarray:
        """Where the arm's base stands for a base pose (default: the current one)."""
        x = self.x if x is None else x
        y = self.y if y is None else y
        yaw = self.yaw if yaw is None else yaw
        lift = self.lift if lift is None else lift
        return planar_pose(x + ARM_FORWARD * math.cos(yaw), y + ARM_FORWARD * math.sin(yaw),
                           yaw, lift)

    def _place_base(self) -> None:
        c = self.client
        quat = p.getQuaternionFromEuler((0, 0, self.yaw))
        p.resetBasePositionAndOrientation(self.chassis, (self.x, self.y, CHASSIS[2] / 2), quat,
                                          physicsClientId=c)
        arm_pos, arm_quat = to_pos_quat(self.arm_base_pose())
        p.resetBasePositionAndOrientation(self.column, (arm_pos[0], arm_pos[1], self.lift - 0.6),
                                          quat, physicsClientId=c)
        p.resetBasePositionAndOrientation(self.arm, arm_pos, arm_quat, physicsClientId=c)

    def base_collisions(self, margin: float = 0.0, arm: bool = True) -> list[int]:
        """Furniture bodies the chassis, column or (with ``arm``) the arm touch (within
        ``margin``)."""
        hits = []
        for body in self.world.furniture:
            for part in (self.chassis, self.column, self.arm) if arm else (self.chassis,
                                                                           self.column):
                if part == self.arm and self.grasp is not None and self.grasp.body == body:
                    continue
                if p.getClosestPoints(part, body, margin, physicsClientId=self.client):
                    hits.append(body)
                    break
        return hits

    def set_base(self, x: float, y: float, yaw: float, lift: float | None = None) -> None:
        """Put the base (and lift) at a pose at once: for set-up only; motion is :meth:`drive`."""
        self.x, self.y, self.yaw = x, y, wrap_angle(yaw)
        if lift is not None:
            self.lift = float(np.clip(lift, *LIFT_RANGE))
        self._place_base()

    def drive(self, waypoints: Sequence[tuple[float, float]], yaw: float | None = None,
              lift: float | None = None, max_steps: int = 40000) -> tuple[bool, str]:
        """Drive through ``waypoints`` (turn in place, then straight), then turn to ``yaw``.

        Every physics step moves the base by at most ``DRIVE_SPEED`` or ``TURN_SPEED``
        times the time step and the lift towards ``lift``. Stops, with a message
        naming what it touched, at the first contact with furniture, and after
        ``max_steps`` steps at the latest.
        """
        dt = TIME_STEP
        lift_goal = self.lift if lift is None else float(np.clip(lift, *LIFT_RANGE))
        taken = 0
        # contacts the base starts in (after manipulating) may last while it backs away
        self._tolerated = set(self.base_collisions())
        self._tolerance_left = 0.25 if self._tolerated else 0.0

        def advance() -> tuple[bool, str]:
            nonlocal taken
            self.lift += float(np.clip(lift_goal - self.lift, -0.3 * dt, 0.3 * dt))
            taken += 1
            if taken > max_steps:
                return False, "drive step bound reached"
            return self._drive_step()

        def turn(heading: float) -> tuple[bool, str]:
            while abs(wrap_angle(heading - self.yaw)) > 1e-4:
                delta = wrap_angle(heading - self.yaw)
                self.yaw = wrap_angle(self.yaw + float(np.clip(delta, -TURN_SPEED * dt,
                                                               TURN_SPEED * dt)))
                ok, message = advance()
                if not ok:
                    return ok, message
            return True, ""

        for gx, gy in waypoints:
            dist = math.hypot(gx - self.x, gy - self.y)
            if dist < 1e-4:
                continue
            ok, message = turn(math.atan2(gy - self.y, gx - self.x))
            if not ok:
                return ok, message
            while True:
                dx, dy = gx - self.x, gy - self.y
                dist = math.hypot(dx, dy)
                if dist < 1e-5:
                    break
                move = min(DRIVE_SPEED * dt, dist)
                self.x += dx / dist * move
                self.y += dy / dist * move
                ok, message = advance()
                if not ok:
                    return ok, message
        if yaw is not None:
            ok, message = turn(yaw)
            if not ok:
                return ok, message
        while abs(lift_goal - self.lift) > 1e-4:
            ok, message = advance()
            if not ok:
                return ok, message
        return True, "arrived"

    def _drive_step(self) -> tuple[bool, str]:
        self._place_base()
        self._hold_arm()
        self.world.step()
        self._tolerance_left = max(0.0, self._tolerance_left - DRIVE_SPEED * TIME_STEP)
        if self.world.steps % 4 == 0:
            hits = self.base_collisions()
            if self._tolerance_left > 0.0:
                hits = [h for h in hits if h not in self._tolerated]
            if hits:
                names = ", ".join(self.world.name_of(b) for b in hits)
                return False, f"base touched {names} at ({self.x:.2f}, {self.y:.2f})"
        return True, ""

    # ----------------------------------------------------------------- arm
    def joint_positions(self) -> list[float]:
        """The arm's seven joint angles."""
        return [p.getJointState(self.arm, j, physicsClientId=self.client)[0] for j in ARM_JOINTS]

    def hand_pose(self) -> np.ndarray:
        """The 4x4 world pose of the grasp point between the fingertips."""
        state = p.getLinkState(self.arm, TCP_LINK, computeForwardKinematics=True,
                               physicsClientId=self.client)
        return from_pos_quat(state[4], state[5])

    def ik(self, pose: np.ndarray, seed: Sequence[float] | None = None,
           arm_base: np.ndarray | None = None, tolerance: float = 0.01,
           angle_tolerance: float = 0.1, max_jump: float | None = None
           ) -> list[float] | None:
        """Joint angles that put the grasp point at ``pose``, or None when out of reach.

        Solved on the kinematic copy with the arm base at ``arm_base`` (default:
        where it is), seeded by ``seed`` (default: the current joints). With
        ``max_jump`` the solution must continue the seed's configuration: only the
        seed is tried and no joint may be more than ``max_jump`` radians from it (the
        other seeds give another branch of the arm, and a motion between two
        branches sweeps the arm through what stands around the hand).
        """
        sc, shadow = self._shadow_client, self._shadow
        base = self.arm_base_pose() if arm_base is None else arm_base
        bpos, bquat = to_pos_quat(base)
        p.resetBasePositionAndOrientation(shadow, bpos, bquat, physicsClientId=sc)
        start = list(self.joint_positions() if seed is None else seed)
        pos, quat = to_pos_quat(pose)
        best, best_err = None, float("inf")
        ranges = [u - lo for lo, u in zip(self._lower, self._upper, strict=True)]
        seeds = [start] if max_jump is not None else [start, list(READY), list(TUCKED),
                                                      *map(list, EXTRA_SEEDS)]
        for attempt, rest in enumerate(seeds):
            for j, q in zip(ARM_JOINTS, rest if attempt else start, strict=True):
                p.resetJointState(shadow, j, q, physicsClientId=sc)
            for _ in range(6):
                solution = p.calculateInverseKinematics(
                    shadow, TCP_LINK, pos, quat, lowerLimits=self._lower + [0, 0],
                    upperLimits=self._upper + [FINGER_TRAVEL] * 2,
                    jointRanges=ranges + [FINGER_TRAVEL] * 2, restPoses=list(rest) + [0.02] * 2,
                    maxNumIterations=200, residualThreshold=1e-5, physicsClientId=sc)
                q = [float(np.clip(v, lo, u)) for v, lo, u in
                     zip(solution[:7], self._lower, self._upper, strict=True)]
                for j, v in zip(ARM_JOINTS, q, strict=True):
                    p.resetJointState(shadow, j, v, physicsClientId=sc)
                state = p.getLinkState(shadow, TCP_LINK, computeForwardKinematics=True,
                                       physicsClientId=sc)
                reached = from_pos_quat(state[4], state[5])
                err = float(np.linalg.norm(reached[:3, 3] - pose[:3, 3]))
                rot = reached[:3, :3].T @ pose[:3, :3]
                angle = math.acos(float(np.clip((np.trace(rot) - 1) / 2, -1, 1)))
                score = err + 0.05 * angle
                if score < best_err:
                    best, best_err = (q, err, angle), score
                if err < tolerance * 0.2 and angle < angle_tolerance * 0.2:
                    break
            if best is not None and best[1] < tolerance and best[2] < angle_tolerance:
                if max_jump is not None and max(
                        abs(a - b) for a, b in zip(best[0], start, strict=True)) > max_jump:
                    return None
                return best[0]
        return None

    def _hold_arm(self) -> None:
        for j, q, force in zip(ARM_JOINTS, self._targets, ARM_FORCES, strict=True):
            p.setJointMotorControl2(self.arm, j, p.POSITION_CONTROL, targetPosition=q,
                                    force=force, maxVelocity=ARM_SPEED, positionGain=0.3,
                                    physicsClientId=self.client)

    def drive_joints(self, q: Sequence[float], max_steps: int = 720,
                     tolerance: float = 0.01) -> bool:
        """Move the arm's motors to ``q``; True when every joint got within ``tolerance``."""
        self._targets = list(q)
        self._hold_arm()
        for taken in range(max_steps):
            self.world.step()
            if taken % 4 == 3:
                current = self.joint_positions()
                if max(abs(a - b) for a, b in zip(current, q, strict=True)) < tolerance:
                    return True
        return False

    def move_hand(self, pose: np.ndarray, max_steps: int = 720) -> tuple[bool, str]:
        """Move the grasp point to ``pose`` (IK, then the motors)."""
        q = self.ik(pose)
        if q is None:
            return False, "pose out of reach"
        self.drive_joints(q, max_steps=max_steps)
        error = float(np.linalg.norm(self.hand_pose()[:3, 3] - pose[:3, 3]))
        if error > 0.03:
            return False, f"hand stopped {error:.3f} m from its target"
        return True, ""

    def move_hand_linear(self, pose: np.ndarray, step: float = 0.02,
                         steps_per_waypoint: int = 120, continuous: bool = False
                         ) -> tuple[bool, str]:
        """Move the grasp point along a straight line to ``pose``, orientation held;
        ``continuous``: fail rather than switch the arm's branch on the way."""
        start = self.hand_pose()
        distance = float(np.linalg.norm(pose[:3, 3] - start[:3, 3]))
        n = max(1, int(math.ceil(distance / step)))
        seed = self.joint_positions()
        for k in range(1, n + 1):
            target = pose.copy()
            target[:3, 3] = start[:3, 3] + (pose[:3, 3] - start[:3, 3]) * k / n
            q = self.ik(target, seed=seed, max_jump=LINE_JUMP if continuous else None)
            if q is None:
                return False, f"line out of reach at {k}/{n}"
            self.drive_joints(q, max_steps=steps_per_waypoint, tolerance=0.02)
            seed = q
        self.drive_joints(seed, max_steps=240)
        error = float(np.linalg.norm(self.hand_pose()[:3, 3] - pose[:3, 3]))
        if error > 0.03:
            return False, f"hand stopped {error:.3f} m from its target"
        return True, ""

    def shift(self, offset: Sequence[float], speed: float = 0.2,
              max_steps: int = 480) -> float:
        """Translate the arm, joints held, by ``offset`` (world x, y, z; metres): the base
        moves in x and y without turning, the lift in z (within its range), so the hand
        moves straight where the arm cannot (at the edge of its reach). Stops when the
        chassis or column would touch furniture; the distance moved."""
        move = np.asarray(offset, dtype=float)
        length = float(np.linalg.norm(move))
        n = min(max_steps, max(1, int(math.ceil(length / (speed * TIME_STEP)))))
        x0, y0, lift0 = self.x, self.y, self.lift
        done = 0.0
        for k in range(1, n + 1):
            x, y, z = (x0, y0, lift0) + move * k / n
            previous = (self.x, self.y, self.lift)
            self.x, self.y, self.lift = float(x), float(y), float(np.clip(z, *LIFT_RANGE))
            self._place_base()
            if self.base_collisions(arm=False):
                self.x, self.y, self.lift = previous
                self._place_base()
                break
            self._hold_arm()
            self.world.step()
            done = length * k / n
        return done

    def line_ik(self, start: np.ndarray, end: np.ndarray, seed: Sequence[float],
                arm_base: np.ndarray | None = None, step: float = 0.02
                ) -> list[float] | None:
        """The joints at ``end`` reached from ``seed`` (the joints at ``start``) along a
        straight hand motion without a change of branch, or None."""
        distance = float(np.linalg.norm(end[:3, 3] - start[:3, 3]))
        n = max(1, int(math.ceil(distance / step)))
        q: list[float] | None = list(seed)
        for k in range(1, n + 1):
            target = end.copy()
            target[:3, 3] = start[:3, 3] + (end[:3, 3] - start[:3, 3]) * k / n
            q = self.ik(target, seed=q, arm_base=arm_base, max_jump=LINE_JUMP)
            if q is None:
                return None
        return q

    def clear_line(self, start: np.ndarray, end: np.ndarray, bodies: Sequence[int],
                   step: float = 0.02, margin: float = 0.02) -> list[list[float]] | None:
        """Joints along a straight hand motion from ``start`` to ``end`` (orientation of
        ``end``), on one branch of the arm, with no link of the arm within ``margin`` of
        ``bodies`` at any of them nor on the motors' sweep from the current joints to the
        first: the first such path of the IK seeds, or None (an arm reaching in under a
        counter: the IK's first solution raises the elbow into the counter's edge)."""
        c = self.client
        now = self.joint_positions()
        distance = float(np.linalg.norm(end[:3, 3] - start[:3, 3]))
        n = max(1, int(math.ceil(distance / step)))

        def touches(q: Sequence[float]) -> bool:
            for j, v in zip(ARM_JOINTS, q, strict=True):
                p.resetJointState(self.arm, j, v, physicsClientId=c)
            return any(p.getClosestPoints(self.arm, body, margin, physicsClientId=c)
                       for body in bodies)

        try:
            for seed in (now, READY, TUCKED, *EXTRA_SEEDS):
                first = start.copy()
                first[:3, :3] = end[:3, :3]
                q = self.ik(first, seed=seed, max_jump=math.inf)  # from this seed only
                if q is None or touches(q):
                    continue
                path = [q]
                for k in range(1, n + 1):
                    target = end.copy()
                    target[:3, 3] = start[:3, 3] + (end[:3, 3] - start[:3, 3]) * k / n
                    q = self.ik(target, seed=path[-1], max_jump=LINE_JUMP)
                    if q is None or touches(q):
                        break
                    path.append(q)
                else:
                    for j, v in zip(ARM_JOINTS, now, strict=True):
                        p.resetJointState(self.arm, j, v, physicsClientId=c)
                    if not self.sweep_touches(path[0], bodies, margin=margin / 2):
                        return path
        finally:
            for j, v in zip(ARM_JOINTS, now, strict=True):
                p.resetJointState(self.arm, j, v, physicsClientId=c)
        return None

    def follow_joints(self, path: Sequence[Sequence[float]], substeps: int = 4) -> None:
        """Drive the arm's motors through ``path`` (joints, as :meth:`clear_line` gives),
        each step between two of them in ``substeps`` targets (a reaching arm dipped
        4 cm between targets a whole step apart)."""
        self.drive_joints(path[0])
        for a, b in itertools.pairwise(path):
            for k in range(1, substeps + 1):
                q = [u + (v - u) * k / substeps for u, v in zip(a, b, strict=True)]
                self.drive_joints(q, max_steps=40, tolerance=0.004)
        self.drive_joints(path[-1], max_steps=240)

    def sweep_touches(self, q: Sequence[float], bodies: Sequence[int],
                      samples: int = 24, margin: float = 0.03) -> bool:
        """Whether moving the arm's motors to ``q`` would sweep a link of the arm through
        one of ``bodies`` or within ``margin`` of it (checked kinematically: every joint
        at one speed, as the motors turn them; the arm put back where it was after)."""
        c = self.client
        now = self.joint_positions()
        steps = max(abs(a - b) for a, b in zip(q, now, strict=True))
        touched = False
        for k in range(1, samples + 1):
            turn = steps * k / samples
            for j, a, b in zip(ARM_JOINTS, now, q, strict=True):
                p.resetJointState(self.arm, j, a + float(np.clip(b - a, -turn, turn)),
                                  physicsClientId=c)
            if any(p.getClosestPoints(self.arm, body, margin, physicsClientId=c)
                   for body in bodies):
                touched = True
                break
        for j, a in zip(ARM_JOINTS, now, strict=True):
            p.resetJointState(self.arm, j, a, physicsClientId=c)
        return touched

    def swing(self, q: Sequence[float], start: Sequence[float] | None = None,
              samples: int = 12) -> list[list[float]]:
        """Joints along the motors' way from ``start`` (default: the current joints) to
        ``q``, every joint at one speed as :meth:`drive_joints` turns them, ``q`` last."""
        now = self.joint_positions() if start is None else list(start)
        turn = max(abs(a - b) for a, b in zip(q, now, strict=True))
        return [[a + float(np.clip(b - a, -turn * k / samples, turn * k / samples))
                 for a, b in zip(now, q, strict=True)] for k in range(1, samples + 1)]

    def path_touches(self, path: Sequence[Sequence[float]], bodies: Sequence[int],
                     arm_base: np.ndarray | None = None, margin: float = 0.0) -> bool:
        """Whether the arm, or what the hand holds (carried along as it is held), comes
        within ``margin`` of one of ``bodies`` at any joints of ``path``, the arm's base at
        ``arm_base`` (default: where it is); checked kinematically, everything put back
        where it was after."""
        c = self.client
        now = self.joint_positions()
        arm_at = p.getBasePositionAndOrientation(self.arm, physicsClientId=c)
        held = self.grasp.body if self.grasp is not None else None
        if held is not None:
            held_at = p.getBasePositionAndOrientation(held, physicsClientId=c)
            held_speed = p.getBaseVelocity(held, physicsClientId=c)
            in_hand = np.linalg.inv(self.hand_pose()) @ from_pos_quat(*held_at)
        try:
            if arm_base is not None:
                p.resetBasePositionAndOrientation(self.arm, *to_pos_quat(arm_base),
                                                  physicsClientId=c)
            for q in path:
                for j, v in zip(ARM_JOINTS, q, strict=True):
                    p.resetJointState(self.arm, j, v, physicsClientId=c)
                parts = [self.arm]
                if held is not None:
                    p.resetBasePositionAndOrientation(
                        held, *to_pos_quat(self.hand_pose() @ in_hand), physicsClientId=c)
                    parts.append(held)
                if any(p.getClosestPoints(part, body, margin, physicsClientId=c)
                       for part in parts for body in bodies if body != held):
                    return True
            return False
        finally:
            p.resetBasePositionAndOrientation(self.arm, *arm_at, physicsClientId=c)
            for j, v in zip(ARM_JOINTS, now, strict=True):
                p.resetJointState(self.arm, j, v, physicsClientId=c)
            if held is not None:
                p.resetBasePositionAndOrientation(held, *held_at, physicsClientId=c)
                p.resetBaseVelocity(held, *held_speed, physicsClientId=c)

    def tuck(self) -> bool:
        """Fold the arm above the chassis (for driving)."""
        return self.drive_joints(TUCKED, max_steps=720, tolerance=0.03)

    def carry(self) -> bool:
        """Fold the arm as :meth:`tuck` does with what the hand holds (for driving with a
        load; an arm left reaching out sweeps furniture as the base turns): the folded
        arm points the hand down above the chassis front, so the load hangs upright
        within the footprint; the wrist keeps its turn. False when the arm did not get
        there."""
        q = list(TUCKED)
        q[6] = self.joint_positions()[6]
        return self.drive_joints(q, max_steps=720, tolerance=0.03)

    # ------------------------------------------------------------- gripper
    def set_fingers(self, width: float, force: float = 40.0, steps: int = 0) -> None:
        """Command the hand opening to ``width`` metres (and step ``steps`` times)."""
        for finger in FINGERS:
            p.setJointMotorControl2(self.arm, finger, p.POSITION_CONTROL,
                                    targetPosition=float(np.clip(width / 2, 0, FINGER_TRAVEL)),
                                    force=force, maxVelocity=0.2, physicsClientId=self.client)
        if steps:
            self._hold_arm()
            self.world.step(steps)

    def finger_opening(self) -> float:
        """The current distance between the fingers (metres)."""
        return sum(p.getJointState(self.arm, f, physicsClientId=self.client)[0] for f in FINGERS)

    def finger_contacts(self, body: int, link: int | None = None) -> tuple[bool, bool]:
        """Whether each finger touches ``body`` (optionally one of its links)."""
        touching = []
        for finger in FINGERS:
            points = p.getContactPoints(self.arm, body, finger, physicsClientId=self.client)
            if link is not None:
                points = [pt for pt in points if pt[4] == link]
            touching.append(bool(points))
        return touching[0], touching[1]

    def close_on(self, body: int, link: int = -1, max_steps: int = 240) -> bool:
        """Close the fingers; True when both touch ``body``/``link`` (not yet attached)."""
        self.set_fingers(0.0, force=60.0)
        for taken in range(max_steps):
            self._hold_arm()
            self.world.step()
            if taken % 6 == 5 and all(self.finger_contacts(body, link)):
                self.world.step(12)
                return all(self.finger_contacts(body, link))
        return False

    def attach(self, body: int, link: int = -1, max_force: float = 800.0,
               rim: bool = False) -> Grasp:
        """Fix ``body``/``link`` to the hand where it is now (the grasp model); ``rim``:
        held by its rim (see :class:`Grasp`)."""
        c = self.client
        hand = p.getLinkState(self.arm, TCP_LINK, computeForwardKinematics=True,
                              physicsClientId=c)
        if link < 0:
            cpos, cquat = p.getBasePositionAndOrientation(body, physicsClientId=c)
        else:
            state = p.getLinkState(body, link, computeForwardKinematics=True,
                                   physicsClientId=c)
            cpos, cquat = state[0], state[1]
        inv_pos, inv_quat = p.invertTransform(hand[0], hand[1])
        rel_pos, rel_quat = p.multiplyTransforms(inv_pos, inv_quat, cpos, cquat)
        constraint = p.createConstraint(self.arm, TCP_LINK, body, link, p.JOINT_FIXED,
                                        (0, 0, 0), rel_pos, (0, 0, 0), rel_quat, (0, 0, 0, 1),
                                        physicsClientId=c)
        p.changeConstraint(constraint, maxForce=max_force, physicsClientId=c)
        for finger in (HAND_LINK, *FINGERS):
            p.setCollisionFilterPair(self.arm, body, finger, link, 0, physicsClientId=c)
        self.set_fingers(self.finger_opening(), force=20.0)  # hold the fingers where they are
        self.grasp = Grasp(body, link, constraint, rim)
        return self.grasp

    def release(self, steps: int = 60) -> None:
        """Remove the grasp constraint and open the fingers."""
        c = self.client
        if self.grasp is not None:
            with contextlib.suppress(p.error):
                p.removeConstraint(self.grasp.constraint, physicsClientId=c)
            for finger in (HAND_LINK, *FINGERS):
                p.setCollisionFilterPair(self.arm, self.grasp.body, finger, self.grasp.link, 1,
                                         physicsClientId=c)
            self.grasp = None
        self.set_fingers(FINGER_TRAVEL * 2, steps=steps)

    def held_body(self) -> int | None:
        """The body the hand holds, if any."""
        return None if self.grasp is None else self.grasp.body

    def close(self) -> None:
        """Disconnect the kinematic copy's client."""
        with contextlib.suppress(p.error):
            p.disconnect(physicsClientId=self._shadow_client)

