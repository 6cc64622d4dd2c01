"""Action primitives: one call per plan step, each returning an :class:`ActionResult`.

A plan-and-execute loop calls :class:`Primitives` once per step:
``navigate(place)``, ``open(container)``, ``close(container)``, ``pick(obj)``,
``place_in(obj, container)``, ``place_on(obj, surface)``, ``detect(obj)`` and the
looks of an object search (``look``, ``look_down``).
Each acts only through the simulation (the base drives, the arm moves by IK and
motors, fingers close, physics moves the rest), never writes the KB (that is
:mod:`homekb.executor.state`'s job), and returns success, a message, and the
simulated and wall seconds it took. Every loop is bounded by a step count, so a
primitive always returns.

* ``navigate``: a path on the occupancy grid (:mod:`navigation`), driven by the base.
* ``open`` / ``close``: drive to a base pose in front of the handle, approach and
  grasp it (the grasp model of :mod:`robot`), then follow the opening trajectory
  the KB recorded (``openingTrajectory``) when there is one and the joint is
  closed, else the joint's own motion (the prismatic axis, or the arc about the
  hinge), to the joint limit or the wanted opening. The base follows the handle
  (base-assisted opening) and the lift its height, so long pulls and door arcs
  stay within the arm's reach. The drawer or door moves only because the hand
  pulls it. A stance is chosen where approach and pull are in reach on one branch
  of the arm; letting go, the hand backs off and the arm folds only where it sweeps
  through no furniture (the base and lift back it off first).
* ``pick``: a base pose from which the object is reachable, a top-down grasp
  whose finger yaw leaves the fingers free of neighbours (tried in pi/4 steps,
  MISSION.md section 5), the hand brought above the object from the robot's side
  (another stance when the arm is stopped on the way), close, attach on contact,
  lift. In a container under furniture (a cupboard under a counter) the hand goes in
  level from the front just over the object, every link of the arm clear of the
  furniture on the way in, and comes out the same way with it. A flat object wider than
  the hand opens but thin (a plate) is pulled over the nearest edge of what it lies on
  and taken by the rim that overhangs, the fingers across its thickness, the hand
  pitched down from outside the edge; it is put down level by its rim, into a container
  (a dishwasher, its door let down) tilted, its far rim down, where level does not fit,
  the whole way in checked clear before the base drives.
* ``place_in`` / ``place_on``: a free spot on the container's floor (open to
  the hand from above) or on the surface, put down, release, settle.
* ``detect``: a camera on the robot's mast looks at where the object should be;
  the object is detected when its body shows in the segmentation mask;
  ``locate`` also estimates where it is from the depth image (to find an object
  that is not where the map says); ``look`` reports every object in view with its
  estimated position (an object search), the lift raising the mast camera to look
  down on the point; ``look_down`` holds the hand, palm down, above a deep and
  narrow container and looks into it with the hand's camera.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field

import numpy as np
import pybullet as p
import shapely
import shapely.ops
from rdflib import URIRef

from homekb.executor.navigation import (
    Grid,
    base_pose_in_front,
    occupancy,
    path_length,
    plan_path,
    room_floor,
)
from homekb.executor.robot import (
    ARM_FORWARD,
    FINGER_TRAVEL,
    FOOTPRINT_RADIUS,
    GRASP_OPENING,
    LIFT_RANGE,
    LINE_JUMP,
    TUCKED,
    Robot,
)
from homekb.executor.transforms import gripper_rotation, planar_pose
from homekb.executor.world import (
    FURNITURE_GROUP,
    HINGED,
    OBJECT_GROUP,
    PANEL,
    PRISMATIC,
    Articulation,
    LinkRef,
    World,
)
from homekb.kb.articulation import OPEN_FRACTION as KB_OPEN_FRACTION
from homekb.kb.articulation import openings
from homekb.kb.computables import relations_of
from homekb.kb.geometry import rotation_about
from homekb.kb.namespaces import local_name

#: Horizontal distance from the arm's base to what the hand works on (metres).
REACH = 0.55
#: The hand works this far above the arm's base (the lift is set from it).
WORK_HEIGHT = 0.10
#: Distances from the arm's base to a handle that a stance for opening or closing tries,
#: the usual one first.
STANCE_REACHES = (REACH, REACH - 0.15, REACH - 0.25, REACH + 0.1)
#: Sideways offsets of a stance from straight in front of a handle (metres), in order.
STANCE_LATERALS = (0.0, 0.25, -0.25, 0.4, -0.4, 0.55, -0.55, 0.65, -0.65)
#: Default share of a joint's range that ``open`` aims for.
OPEN_FRACTION = 0.95
#: While pulling or pushing a drawer's handle, the arm gets this many physics steps per
#: waypoint at most and moves on when within this many radians of it: a nearly steady
#: pull (a stop at every waypoint jerked the drawer, and a fork in Drawer50 slid 2 cm in
#: one open-close cycle; now under 1 cm). Doors keep the hand close to the handle's arc.
PULL_STEPS, PULL_TOLERANCE = 12, 0.02
#: Closing a door whose handle the hand would have to reach from below (the approach
#: pointing up more than this), the hand takes the door's edge, this far in from it.
EDGE_GRASP_UPWARD, EDGE_INSET = 0.5, 0.015
#: Pushing a door shut, the hand presses this share of the way from the hinge to its edge.
PUSH_AT = 0.7
#: The hand opens this much (metres) wider than the handle bar it takes.
HANDLE_SLACK = 0.05
#: Handle path resolution while opening (metres of handle travel per waypoint).
PATH_STEP = 0.01
#: A stance's pull (or push) is checked every this many waypoints, each joint solution
#: continuing the last (the arm cannot switch its branch while it holds a handle).
CHECK_EVERY = 3
#: Pulling along a path, no joint may turn more than this (radians) between two
#: waypoints: a larger turn is a change of the arm's branch, which tears at the handle.
FOLLOW_JUMP = 0.6
#: Letting go of a handle the hand backs off this far (metres), and moves this far
#: towards the robot when it is then under furniture (a door let down).
RETREAT, UNDER_EXIT = 0.10, 0.20
#: When folding the arm from there would sweep it through furniture, the arm backs off
#: this far (metres) at a time, this many times at most.
SWEEP_SHIFT, SWEEP_SHIFTS = 0.1, 3
#: The folded arm keeps this far (metres) under what hangs within this radius of the
#: base's centre, the lift lowered for it.
DUCK_CLEARANCE, DUCK_RADIUS = 0.08, 0.5
#: Furniture higher than this (metres) is over the base (above the column at its highest).
BASE_TOP = LIFT_RANGE[1] + 0.1
#: The planner keeps the base centre this far (metres) inside the rooms' walls.
INSIDE_WALLS = 0.36
#: Farther than this from a manipulation pose, a primitive asks to navigate first.
APPROACH_LIMIT = 3.0
#: ... unless the pose is that near in a straight line and the way there at most this
#: long (metres): an opened door and a table beside it box the base in, and the way out
#: to the door's front goes round the table (:meth:`Primitives._drive_to`; the stances
#: :meth:`Primitives._stances` chooses still need a way within the limit).
DETOUR_LIMIT = 8.0
#: Clearance (metres) from furniture that a navigation goal needs: the folded arm reaches
#: past the chassis' footprint radius as the base turns in place.
TURN_CLEARANCE = 0.45
#: Rays looking for the floor of a container start this far under the top of its box.
INSIDE_RAY_START = 2 * PANEL
#: The mast camera: its height above the arm's base, and how far above what it looks at
#: the lift raises it at least (metres).
CAMERA_MAST, CAMERA_ABOVE = 0.55, 0.45
#: The mast camera: vertical field of view (degrees), near and far planes (metres).
CAMERA_FOV, CAMERA_NEAR, CAMERA_FAR = 70.0, 0.05, 8.0
#: A stance to see a point from: this far (metres) from it, in this many directions;
#: the shortest drive of the first this many the base can reach.
VIEW_DISTANCES = (0.8, 1.0, 1.2, 1.4, 1.7)
VIEW_DIRECTIONS, VIEW_CANDIDATES = 24, 4
#: Looking down from the hand, no other furniture may be this near (metres) the hand.
HAND_CLEARANCE = 0.15
#: A pick's hand first stops this far (metres) short of the point above the object.
APPROACH_SHORT = 0.2
#: Stances a pick tries when the arm is stopped on its way to the object.
PICK_STANCES = 3
#: Distances (metres) from a pick's base pose to the object, beyond ``ARM_FORWARD``.
PICK_REACHES = (REACH, REACH + 0.1, REACH - 0.1, REACH + 0.2)
#: A pick in a container with furniture this near (metres) over the point above the
#: object (a cupboard under a counter) goes in level under it: the hand this far over the
#: object's top, from a point drawn back towards the robot in steps of this, at most this
#: far, until nothing is over it, and then this much farther (the hand's width).
UNDER_HEIGHT, UNDER_ABOVE = 0.6, 0.05
ENTRY_STEP, ENTRY_LIMIT, ENTRY_MARGIN = 0.05, 0.7, 0.08
#: ... with every link of the arm this far (metres) from furniture on the way in (the
#: arm fits under a counter with little to spare), from farther out than other picks (a
#: bent arm's elbow rises into the counter's edge).
UNDER_MARGIN = 0.008
UNDER_REACHES = (REACH + 0.25, REACH + 0.2, REACH + 0.3, REACH + 0.15)
#: Clearance of the fingers from neighbours that a grasp yaw needs (metres).
FINGER_CLEARANCE = 0.005
#: The fingertips reach this far (metres) below the grasp point (panda_grasptarget: 1.1 cm
#: by the fingers' boxes); the probes of a grasp yaw stand this tall from there. A thin
#: object is grasped this high over its bottom, the fingertips 6 mm over its support.
FINGERTIP_BELOW, FINGER_PROBE, THIN_GRASP = 0.011, 0.06, 0.017
#: A flat object wider than the hand opens (a plate) is taken by its rim: pulled over the
#: edge of what it lies on until this much of it (metres) overhangs, then grasped across
#: its thickness with the hand pitched this far (radians) down from level, the grasp point
#: this far in from the rim (the lower finger, behind it, just under the rim).
RIM_OVERHANG, RIM_PITCH, RIM_INSET = 0.09, math.radians(60), 0.035
#: Pulling it, the fingertips go down this far (metres) beyond its far rim, the grasp point
#: this high over the surface.
PULL_GAP, PULL_HEIGHT = 0.03, 0.018
#: ... in strokes of at most this long (metres), at most this many; a stroke that moved it
#: less than this (metres) made no headway (the fingers slid over it).
PULL_STROKE, PULL_STROKES, PULL_HEADWAY = 0.25, 4, 0.02
#: ... nor one that would bring its centre within this far (metres) of the edge.
PULL_TIP_MARGIN = 0.02
#: ... and where no stance at ``PICK_REACHES`` within ``APPROACH_LIMIT`` has the start of a
#: stroke in reach (its far rim deep in on a seat, the base kept off by the seat's front),
#: from one farther (the arm near its full stretch, palm down) and at most
#: ``RIM_DRIVE_LIMIT`` a drive away (behind or at the end of the seat).
PULL_REACHES = (*PICK_REACHES, REACH + 0.25, REACH + 0.3)
#: Grasped by its rim, the base backs off this far (metres) on free floor as it lifts it.
RIM_BACK_OFF = 0.3
#: Put down by its rim, its bottom is let go of this high (metres) over the floor (the
#: lower finger is under it).
RIM_DROP = 0.03
#: ... from a stance at most this far a drive away (metres): the hand must come in from
#: a narrow range of directions, and the short way there may be blocked.
RIM_DRIVE_LIMIT = DETOUR_LIMIT
#: ... the hand going down to it from this far (metres) over where it lets go.
RIM_ABOVE = 0.08
#: ... into a container with a front, tilted this far (radians) about the horizontal across
#: the hand's approach, its far rim down and let go of as high as it would be level, where
#: it does not fit level (the hand pitched down at its near rim, low over the floor, struck
#: the let-down door of a dishwasher or the walls beside it); let go, it falls flat.
RIM_TILTS = (0.0, math.radians(20), math.radians(40))
#: ... over a let-down door, the tilts tried are found from the door instead: first the
#: one that brings its near rim (where the hand holds it) up level with the door's top,
#: then those this far (radians) from it, in turn, none beyond ``RIM_TILT_MAX``. Lower,
#: the wrist pitched down at the rim strikes the door; higher, the arm swinging in
#: strikes the counter over the container: the tilts that work are a window 5-15 degrees
#: wide that starts near the door's tilt, its top depending on how the object is held and
#: from where (a plate into the demo dishwasher, tried every 5 degrees at the first
#: spot: the door's tilt 27 degrees, windows 25-30, 25-35 and 25-40 on three jittered
#: runs of bench/bench_run.py; the tilts 0, 20 and 40 alone missed two of them).
RIM_TILT_OFFSETS = (0.0, math.radians(5), math.radians(10), math.radians(-5))
RIM_TILT_MAX = math.radians(60)
#: ... its way in checked before the base drives: the arm and what it holds this far
#: (metres) from furniture and other objects, the hand's line motions in steps of this
#: (metres), from at most this many stances for each way of putting it down.
RIM_CLEARANCE, RIM_LINE_STEP, RIM_STANCES = 0.005, 0.04, 6
#: ... at spots at least this far apart (metres): each spot is a search of stances for every
#: way of putting it down, and spots a few centimetres apart fail alike.
RIM_SPOT_SPACING = 0.1
#: A door that opens to less than this high (metres) lies let down in front of its
#: container; an object comes in this far (metres) over its top.
LET_DOWN_HEIGHT, SILL_CLEARANCE = 0.15, 0.03
#: ... into a container level from this far (metres) out in front of it; letting go, it
#: draws back this far.
RIM_OUT, RIM_BACK = 0.3, 0.12
#: Putting an object down into a container from above, the hand comes down this far
#: (metres) onto the spot; the hand and wrist reach this high over the grasp point, this
#: far either way along the finger axis and across it: a spot with furniture over the
#: container's top in that column (a counter top over a drawer pulled out only part of the
#: way) cannot be reached from above.
PLACE_DROP = 0.12
HAND_TOP, HAND_HALF_LENGTH, HAND_HALF_THICKNESS = 0.12, 0.10, 0.035
#: Opening a drawer only as far as what goes into it needs: joint values tried in steps
#: of this (metres), and this much farther than the first that leaves a free spot (the
#: drawer may be nudged back a little on the way).
OPENING_STEP, OPENING_MARGIN = 0.01, 0.01
#: Why a reach failed when no base pose has the hand poses in reach: a fact of the world
#: as it is, which a retry from the same state does not change (``data["no_stance"]``).
NO_STANCE = "no free base pose within reach"


def grasp_height(top: float, height: float) -> float:
    """The height of the grasp point of a pick from above: 3 cm under the object's top,
    or ``THIN_GRASP`` over its bottom when it is thinner (a fork, a remote), the
    fingertips clear of what it lies on."""
    return max(top - 0.03, top - height + THIN_GRASP)


def rim_graspable(size: Sequence[float]) -> bool:
    """Whether an object of ``size`` (depth, width, height) is too wide for the hand at any
    yaw but thin enough for a grasp by its rim (the fingers across its thickness, at
    ``RIM_PITCH``)."""
    too_wide = min(size[0], size[1]) > GRASP_OPENING
    return too_wide and size[2] / math.cos(RIM_PITCH) + 0.02 <= GRASP_OPENING


def boxed_in_problem(name: str, size: Sequence[float], container: str) -> str:
    """Why an object too wide for the hand cannot be taken from a container: a grasp by
    its rim needs it pulled over an edge, and a drawer's or a cupboard's sides stop the
    pull short of its floor's edge."""
    return (f"{name} is {min(size[0], size[1]):.2f} m across at its narrowest, wider "
            f"than the hand opens ({GRASP_OPENING:.2f} m), and lies in {container}, whose "
            "sides leave no edge to slide it over for a grasp by its rim")


@dataclass
class ActionResult:
    """What a primitive did: success, a message, simulated and wall seconds, details."""

    action: str
    args: tuple[str, ...]
    success: bool
    message: str
    sim_seconds: float = 0.0
    wall_seconds: float = 0.0
    data: dict = field(default_factory=dict)

    def __bool__(self) -> bool:
        return self.success


class Primitives:
    """The action primitives on a world and its robot (see the module docstring)."""

    def __init__(self, world: World, robot: Robot) -> None:
        self.world = world
        self.robot = robot
        self.kb = world.kb
        self._grid: Grid | None = None
        self._grid_key: tuple[float, ...] = ()
        self._ducked = False  # the lift went down for what hangs over the robot

    # ----------------------------------------------------------- bookkeeping
    def _run(self, action: str, args: Sequence[URIRef | str | float],
             body: Callable[[], tuple[bool, str, dict]]) -> ActionResult:
        sim0, wall0 = self.world.sim_time, time.perf_counter()
        names = tuple(local_name(str(a)) if isinstance(a, URIRef) else str(a) for a in args)
        try:
            ok, message, data = body()
        except _Failure as failure:
            ok, message, data = False, str(failure), {}
        return ActionResult(action, names, ok, message, self.world.sim_time - sim0,
                            time.perf_counter() - wall0, data)

    def grid(self, fresh: bool = True) -> Grid:
        """The occupancy grid of the furniture as it is now (``fresh``) or as last built.

        Furniture moves only at its joints, so the grid is rebuilt only when a joint
        value changed by more than a millimetre (or a milliradian) since it was built.
        """
        if self._grid is not None and not fresh:
            return self._grid
        key = tuple(round(self.world.joint_value(a), 3)
                    for a in self.world.articulations.values())
        if self._grid is None or key != self._grid_key:
            self._grid = occupancy(self.world)
            self._grid_key = key
        return self._grid

    # ---------------------------------------------------------------- navigate
    def navigate(self, place: URIRef | Sequence[float], delta: float = 0.75) -> ActionResult:
        """Drive to a base place: ``(x, y, yaw)``, or in front of a KB individual.

        For furniture the pose is ``t_b = x + delta * n`` facing its front; for a
        movable object, in front of what holds it. A pose on floor that furniture now
        covers (an open drawer or door in front of it) becomes the nearest free one.
        """
        def body() -> tuple[bool, str, dict]:
            x, y, yaw = self.place_pose(place, delta)
            if self.robot.grasp is None:
                self.robot.tuck()
            else:
                self.robot.carry()
            ok, message, length = self._drive_to(x, y, yaw, None, limit=math.inf)
            return ok, message, {"path_length": length, "goal": (x, y, yaw)}
        return self._run("navigate", (place,) if isinstance(place, URIRef) else
                         tuple(f"{v:.2f}" for v in place), body)

    def place_pose(self, place: URIRef | Sequence[float], delta: float = 0.75
                   ) -> tuple[float, float, float]:
        """The base pose (x, y, yaw) that ``navigate`` drives to for ``place``."""
        if not isinstance(place, URIRef):
            # a pose; where the base could not turn (an open door beside it): the nearest
            # free one where it can
            x, y, yaw = (float(v) for v in place)
            grid = self.grid()
            if grid.clearance_at(x, y) < TURN_CLEARANCE:
                x, y = self._nearest_free(grid, x, y, TURN_CLEARANCE)
            return x, y, yaw
        target = place
        if target in self.world.objects:
            support = self._support_of(target)
            if support is None:
                raise _Failure(f"nothing known holds {local_name(str(target))}")
            target = support
        box = relations_of(self.kb).box(target)
        if box is None:
            raise _Failure(f"{local_name(str(target))} has no pose and size in the KB")
        pose = np.eye(4)
        pose[:3, :3], pose[:3, 3] = box.rotation, box.center
        x, y, yaw = base_pose_in_front(pose, 2 * box.half, delta)
        grid = self.grid()
        if grid.clearance_at(x, y) < FOOTPRINT_RADIUS + grid.resolution:
            x, y = self._nearest_free(grid, x, y)
        return x, y, yaw

    def _nearest_free(self, grid: Grid, x: float, y: float, need: float | None = None
                      ) -> tuple[float, float]:
        need = FOOTPRINT_RADIUS + grid.resolution if need is None else need
        for r in np.arange(grid.resolution, 1.5, grid.resolution):
            for a in np.linspace(0, 2 * math.pi, 24, endpoint=False):
                cx, cy = x + r * math.cos(a), y + r * math.sin(a)
                if grid.clearance_at(cx, cy) >= need:
                    return cx, cy
        raise _Failure(f"no free base pose near ({x:.2f}, {y:.2f})")

    def _drive_to(self, x: float, y: float, yaw: float, lift: float | None,
                  limit: float = APPROACH_LIMIT) -> tuple[bool, str, float]:
        robot = self.robot
        if math.hypot(x - robot.x, y - robot.y) < 0.01:
            ok, message = robot.drive([], yaw=yaw, lift=lift)
            return ok, message, 0.0
        grid = self.grid()
        path = plan_path(grid, (robot.x, robot.y), (x, y))
        if path is None:
            return False, f"no collision-free path to ({x:.2f}, {y:.2f})", 0.0
        length = path_length(path)
        near = math.hypot(x - robot.x, y - robot.y) <= limit
        if length > limit and not (near and length <= DETOUR_LIMIT):
            return False, (f"the robot is {length:.1f} m away from ({x:.2f}, {y:.2f}); "
                           f"navigate there first"), length
        if self._ducked and lift is not None and lift > robot.lift:
            # ducked under a door opened over the robot: up only once out from under it
            # (the folded arm, raised as the base turned away, hit it)
            ok, message = robot.drive(path[1:], yaw=yaw)
            if ok:
                ok, message = robot.drive([], lift=lift)
        else:
            ok, message = robot.drive(path[1:], yaw=yaw, lift=lift)
        self._ducked = False
        if ok:
            message = f"drove {length:.2f} m to ({x:.2f}, {y:.2f})"
        return ok, message, length

    # -------------------------------------------------------- open and close
    def open(self, container: URIRef, fraction: float = OPEN_FRACTION,
             articulation: Articulation | None = None) -> ActionResult:
        """Open ``container`` to ``fraction`` of its joint range by pulling its handle."""
        def body() -> tuple[bool, str, dict]:
            art = articulation or self._articulation(container)
            low, high = art.limits
            return self._actuate(art, low + fraction * (high - low), container)
        return self._run("open", (container if articulation is None else articulation.name,),
                         body)

    def close(self, container: URIRef, articulation: Articulation | None = None
              ) -> ActionResult:
        """Close ``container`` by pushing its handle back to the joint's lower limit."""
        def body() -> tuple[bool, str, dict]:
            art = articulation or self._articulation(container)
            return self._actuate(art, art.limits[0], container)
        return self._run("close", (container if articulation is None else articulation.name,),
                         body)

    def opening_for(self, container: URIRef, puts: Sequence[URIRef],
                    picks: Sequence[URIRef] = ()) -> float | None:
        """How far (a share of its joint range) to open drawer ``container`` when opened
        all the way (``OPEN_FRACTION``) it keeps some of ``picks`` (to be picked up before
        ``puts`` go into it) out of the arm's reach from every base pose: a fork on the
        counter right over the cutlery drawer was. Then it opens only as far as each of
        ``puts`` (put into it from above) needs for a free spot (:meth:`_spots`, the
        hand's and the object's way down clear of the furniture over it), and
        ``OPENING_MARGIN`` farther; never less than what the KB counts as open
        (``KB_OPEN_FRACTION``). None (open all the way) when every pick is in reach so,
        when no such opening leaves them in reach, or for a door, an object held by its
        rim or one without a free grasp yaw. The joint is tried at values
        ``OPENING_STEP`` apart, the objects inside riding along, and put back as it was."""
        world = self.world
        art = world.articulation_of(container)
        if art is None or art.kind != PRISMATIC or art.handle_local is None or not puts:
            return None
        columns = []
        for obj in puts:
            info = world.objects.get(obj)
            if info is None or rim_graspable(info.size):
                return None
            yaw = self.grasp_yaw(obj)
            if yaw is None:
                return None
            top = self._top_z(info.body)
            pose = world.object_pose(obj)
            finger_axis = np.array([math.cos(yaw), math.sin(yaw), 0.0])
            columns.append((info, (grasp_height(top, info.size[2]) - (top - info.size[2]),
                                   self.column_offsets(info.size, pose, finger_axis))))
        low, high = art.limits
        full = low + OPEN_FRACTION * (high - low)
        with self._drawer_at(container, art) as (move, q0):
            move(full)
            if all(self.pick_reachable(obj) for obj in picks):
                return None
            start = max(q0, low + KB_OPEN_FRACTION * (high - low) - OPENING_MARGIN)
            for q in np.arange(start, full - OPENING_MARGIN, OPENING_STEP):
                move(float(q))
                box, size = self.current_box(container)
                if all(self._spots(info, box, size, True, column) for info, column in columns):
                    chosen = float(q) + OPENING_MARGIN
                    move(chosen)
                    if all(self.pick_reachable(obj) for obj in picks):
                        return (chosen - low) / (high - low)
                    return None
        return None

    @contextmanager
    def _drawer_at(self, container: URIRef, art: Articulation
                   ) -> Iterator[tuple[Callable[[float], None], float]]:
        """A way to set drawer ``container``'s joint (``art``) to a value, the objects in
        it moved along (they slide out with it), for looking only, and the joint's value
        on entering: on leaving, the joint, those objects and their velocities are as
        they were."""
        world, client = self.world, self.world.client
        q0 = world.joint_value(art)
        box0, size = self.current_box(container)
        axis, _ = self._joint_frame(art)
        riding = []
        for other in world.objects.values():
            pos, orn = p.getBasePositionAndOrientation(other.body, physicsClientId=client)
            local = (np.linalg.inv(box0) @ np.append(pos, 1.0))[:3]
            if np.all(np.abs(local) <= size / 2 + 0.01):
                riding.append((other.body, np.asarray(pos), orn,
                               p.getBaseVelocity(other.body, physicsClientId=client)))
        velocity = p.getJointState(art.body, art.joint, physicsClientId=client)[1]

        def move(q: float) -> None:
            p.resetJointState(art.body, art.joint, q, physicsClientId=client)
            for body, pos, orn, _ in riding:
                p.resetBasePositionAndOrientation(body, (pos + (q - q0) * axis).tolist(),
                                                  orn, physicsClientId=client)
            p.performCollisionDetection(physicsClientId=client)

        try:
            yield move, q0
        finally:
            p.resetJointState(art.body, art.joint, q0, velocity, physicsClientId=client)
            for body, pos, orn, (linear, angular) in riding:
                p.resetBasePositionAndOrientation(body, pos.tolist(), orn,
                                                  physicsClientId=client)
                p.resetBaseVelocity(body, linear, angular, physicsClientId=client)
            p.performCollisionDetection(physicsClientId=client)

    def open_joint(self, name: str, fraction: float = OPEN_FRACTION) -> ActionResult:
        """Open a world articulation by name (e.g. a URDF joint no KB individual names)."""
        art = self.world.articulations.get(name)
        if art is None:
            return ActionResult("open", (name,), False, f"the world has no joint {name!r}")
        return self.open(art.container or URIRef(name), fraction, articulation=art)

    def close_joint(self, name: str) -> ActionResult:
        """Close a world articulation by name."""
        art = self.world.articulations.get(name)
        if art is None:
            return ActionResult("close", (name,), False, f"the world has no joint {name!r}")
        return self.close(art.container or URIRef(name), articulation=art)

    def _articulation(self, container: URIRef) -> Articulation:
        art = self.world.articulation_of(container)
        if art is None:
            raise _Failure(f"{local_name(str(container))} has no joint in the simulation")
        if art.handle_local is None:
            raise _Failure(f"{local_name(str(container))} has no handle to grasp")
        return art

    def _joint_frame(self, art: Articulation) -> tuple[np.ndarray, np.ndarray]:
        """The joint's axis (world) and a point on it, at the current value."""
        info = p.getJointInfo(art.body, art.joint, physicsClientId=self.world.client)
        link = self.world.link_pose(LinkRef(art.body, art.joint))
        axis = link[:3, :3] @ np.asarray(info[13], dtype=float)
        return axis / np.linalg.norm(axis), link[:3, 3]

    def _handle_path(self, art: Articulation, q0: float, q1: float,
                     start: np.ndarray | None = None) -> tuple[list[np.ndarray], list[float]]:
        """Positions of the handle (or of the grasped point ``start``) from q0 to q1 and
        the joint value at each (joint model)."""
        axis, pivot = self._joint_frame(art)
        h0 = self.world.handle_world(art) if start is None else start
        assert h0 is not None
        if art.kind == PRISMATIC:
            travel = abs(q1 - q0)
        else:
            radius = np.linalg.norm(np.cross(axis, h0 - pivot))
            travel = abs(q1 - q0) * radius
        n = max(1, int(math.ceil(travel / PATH_STEP)))
        values = [q0 + (q1 - q0) * k / n for k in range(1, n + 1)]
        points = [self._handle_at(art, axis, pivot, h0, q - q0) for q in values]
        return points, values

    @staticmethod
    def _handle_at(art: Articulation, axis: np.ndarray, pivot: np.ndarray, h0: np.ndarray,
                   dq: float) -> np.ndarray:
        if art.kind == PRISMATIC:
            return h0 + dq * axis
        return pivot + rotation_about(axis, dq) @ (h0 - pivot)

    def _recorded_path(self, art: Articulation, q0: float, q1: float
                       ) -> tuple[list[np.ndarray], list[float]] | None:
        """The KB's recorded opening trajectory as handle positions, when it applies."""
        if art.joint_iri is None or art.container is None or q1 <= q0:
            return None
        if abs(q0 - art.limits[0]) > 0.01:
            return None
        found = [o for o in openings(self.kb, art.container) if o.joint == art.joint_iri]
        if not found or len(found[0].trajectory_points) < 2:
            return None
        raw = [np.array(xyz, dtype=float) for _, xyz in found[0].trajectory_points]
        if any(not np.all(np.isfinite(pt)) for pt in raw):
            return None
        axis, pivot = self._joint_frame(art)
        h0 = self.world.handle_world(art)
        assert h0 is not None
        start = raw[0]
        if np.linalg.norm(start - h0) > 0.08:  # recorded for another geometry
            return None
        values = []
        for pt in raw:
            if art.kind == PRISMATIC:
                values.append(q0 + float((pt - start) @ axis))
            else:
                a = np.cross(axis, np.cross(start - pivot, axis))
                b = np.cross(axis, np.cross(pt - pivot, axis))
                angle = math.atan2(float(np.cross(a, b) @ axis), float(a @ b))
                values.append(q0 + angle)
        points, qs = [], []
        previous = h0
        for pt, q in zip(raw, values, strict=True):
            q = min(q, q1)
            pt = self._handle_at(art, axis, pivot, h0, q - q0) if q == q1 else pt
            steps = max(1, int(math.ceil(np.linalg.norm(pt - previous) / PATH_STEP)))
            q_prev = qs[-1] if qs else q0
            for k in range(1, steps + 1):
                points.append(previous + (pt - previous) * k / steps)
                qs.append(q_prev + (q - q_prev) * k / steps)
            previous = pt
            if q >= q1:
                break
        if qs and qs[-1] < q1 - 1e-6:  # the recording stops short: go on along the joint
            more_points, more_values = self._handle_path_from(art, axis, pivot, h0, q0,
                                                              qs[-1], q1)
            points += more_points
            qs += more_values
        return points, qs

    def _handle_path_from(self, art: Articulation, axis: np.ndarray, pivot: np.ndarray,
                          h0: np.ndarray, q0: float, qa: float, qb: float
                          ) -> tuple[list[np.ndarray], list[float]]:
        span = abs(qb - qa) * (1.0 if art.kind == PRISMATIC else
                               float(np.linalg.norm(np.cross(axis, h0 - pivot))))
        n = max(1, int(math.ceil(span / PATH_STEP)))
        values = [qa + (qb - qa) * k / n for k in range(1, n + 1)]
        return [self._handle_at(art, axis, pivot, h0, q - q0) for q in values], values

    def _outward(self, art: Articulation, q: float | None = None) -> np.ndarray:
        """The unit direction the handle moves in as the joint opens (at value ``q``)."""
        axis, pivot = self._joint_frame(art)
        if art.kind == PRISMATIC:
            return axis
        h = self.world.handle_world(art)
        assert h is not None
        if q is not None:
            h = self._handle_at(art, axis, pivot, h, q - self.world.joint_value(art))
        v = np.cross(axis, h - pivot)
        return v / np.linalg.norm(v)

    def _front_direction(self, art: Articulation) -> np.ndarray:
        """Horizontal unit vector out of the closed front (where the robot stands)."""
        out = self._outward(art, art.limits[0])
        flat = np.array([out[0], out[1], 0.0])
        if np.linalg.norm(flat) < 1e-6:
            raise _Failure(f"{art.name}: cannot tell which way its front faces")
        return flat / np.linalg.norm(flat)

    def _base_for(self, point: np.ndarray, front: np.ndarray, lateral: float = 0.0,
                  reach: float = REACH) -> tuple[float, float, float, float]:
        """Base pose (x, y, yaw, lift) to work on ``point``: in front, ``lateral`` aside,
        the arm's base ``reach`` away from it."""
        side = np.array([-front[1], front[0], 0.0])
        along = math.sqrt(max((reach + ARM_FORWARD) ** 2 - lateral ** 2, 0.04))
        base = point + along * front + lateral * side
        lift = float(np.clip(point[2] - WORK_HEIGHT, *LIFT_RANGE))
        yaw = math.atan2(point[1] - base[1], point[0] - base[0])
        return float(base[0]), float(base[1]), yaw, lift

    def _tracking_base(self, point: np.ndarray, front: np.ndarray, lateral: float,
                       start: np.ndarray, backup: float, reach: float = REACH
                       ) -> tuple[float, float, float, float]:
        """The base while the hand pulls: it follows the handle as far as the floor is free."""
        bx, by, _, lift = self._base_for(point, front, lateral, reach)
        offset = np.array([bx, by]) - start
        along = float(offset @ front[:2])
        side = offset - along * front[:2]
        base = start + float(np.clip(along, -0.3, backup)) * front[:2] + side
        yaw = math.atan2(point[1] - base[1], point[0] - base[0])
        return float(base[0]), float(base[1]), yaw, lift

    def _stance(self, art: Articulation, front: np.ndarray, handle: np.ndarray,
                pre: np.ndarray, points: list[np.ndarray], values: list[float], q0: float,
                rotation: np.ndarray, far: list[tuple[float, float, float]] | None = None
                ) -> tuple[float, float, float] | None:
        """A lateral offset, free backing distance and reach from which the pull (or
        push) is in reach. Stances from which the whole path is in reach but that the
        base drives to only the long way round go into ``far`` when given (the caller
        may drive closer and ask again).

        Spots: straight in front first; then to either side, where the arm reaches
        diagonally (a drawer opening towards a nearby table, a tray behind an
        open dishwasher door, reached from beside the door); then the same closer in
        (an open drawer whose front stands near a table leaves little floor in front
        of it to close it from), then a little farther out. Each is checked by IK at the
        approach and along the path, and must be one the base drives to within
        ``APPROACH_LIMIT`` (behind an oven door let down next to the table, a stance
        round the table failed on every attempt). In this order of preference:

        1. the whole path on one branch of the arm;
        2. the path on one branch as far as the joint counts as there
           (:meth:`_there`), opening all the way (``OPEN_FRACTION``) or closing: the
           dishwasher's door opens to 1.34 of 1.49 rad from any stance, and the search
           went on through every spot (6 s) and then pulled from straight in front, the
           first of these;
        3. as before there was the one-branch check, each of four points in reach.
        """
        grid = self.grid()
        # closing, the base follows the front in: the floor the front stands on now is
        # free by the time the base gets there
        closing = bool(values) and values[-1] < q0
        track_grid = self._grid_without(art) if closing else grid
        need = FOOTPRINT_RADIUS + grid.resolution
        grasp = pre.copy()
        grasp[:3, 3] = handle
        spots = [(r, side) for r in STANCE_REACHES for side in STANCE_LATERALS]
        goal = values[-1] if values else q0
        low, high = art.limits
        # (a drawer opened only as far as a put needs must get there: no tier 2)
        partial = not closing and goal < low + OPEN_FRACTION * (high - low) - 1e-6
        there = len(values) - 1 if partial else next(
            (k for k, v in enumerate(values) if self._there(art, q0, goal, v)), len(values) - 1)
        enough: tuple[float, float, float] | None = None
        for continuous in (True, False):
            checks = (sorted({*range(0, len(points), CHECK_EVERY), there, len(points) - 1})
                      if continuous else
                      sorted({0, len(points) // 3, (2 * len(points)) // 3, len(points) - 1}))
            for reach, lateral in spots:
                x, y, yaw, lift = self._base_for(handle, front, lateral, reach)
                if grid.clearance_at(x, y) < need:
                    continue
                start = np.array([x, y])
                backup = self._free_backup(start, front)
                arm = self.robot.arm_base_pose(x, y, yaw, lift)
                if continuous:
                    joints = self._approach_joints(pre, grasp, arm)
                    if joints is None:
                        continue
                    q = joints[1]
                elif self.robot.ik(pre, arm_base=arm) is None:
                    continue
                passed = -1  # the last waypoint checked in reach
                for k in checks if points else []:
                    bx, by, byaw, blift = self._tracking_base(points[k], front, lateral, start,
                                                              backup, reach)
                    if track_grid.clearance_at(bx, by) < need - grid.resolution:
                        break
                    target = np.eye(4)
                    target[:3, :3] = self._hand_rotation(art, values[k], q0, rotation)
                    target[:3, 3] = points[k]
                    solution = self.robot.ik(
                        target, seed=q if continuous else None,
                        arm_base=self.robot.arm_base_pose(bx, by, byaw, blift),
                        max_jump=FOLLOW_JUMP * CHECK_EVERY if continuous else None)
                    if solution is None:
                        break
                    q, passed = solution, k
                whole = not points or passed == len(points) - 1
                if not whole and (not continuous or enough is not None or passed < there):
                    continue
                if self._within_drive(grid, x, y):
                    if whole:
                        return lateral, backup, reach
                    enough = lateral, backup, reach
                elif far is not None and whole:
                    far.append((lateral, backup, reach))
            if enough is not None:
                return enough
        return None

    @staticmethod
    def _there(art: Articulation, q0: float, goal: float, q: float) -> bool:
        """Whether a joint moved from ``q0`` towards ``goal`` counts as there at ``q``:
        opening, within a tenth of its range of the goal; closing, within a twentieth
        of its lower limit."""
        low, high = art.limits
        return abs(q - goal) <= 0.1 * (high - low) if goal > q0 else \
            q <= low + 0.05 * (high - low)

    def _within_drive(self, grid: Grid, x: float, y: float,
                      limit: float = APPROACH_LIMIT) -> bool:
        """Whether the base can drive to ``(x, y)`` within ``limit`` metres (an opened
        door and a table beside it may leave the floor in front of the door reachable
        only the long way round, and the step then failed on every attempt)."""
        robot = self.robot
        if math.hypot(x - robot.x, y - robot.y) < 0.05:
            return True
        path = plan_path(grid, (robot.x, robot.y), (x, y))
        return path is not None and path_length(path) <= limit

    def _approach_joints(self, pre: np.ndarray, grasp: np.ndarray,
                         arm_base: np.ndarray | None = None
                         ) -> tuple[list[float], list[float]] | None:
        """Arm joints at ``pre`` and at ``grasp`` joined by a straight hand motion on one
        branch of the arm (None when there are none): solved from ``pre`` forwards,
        else from ``grasp`` backwards (the first solution at ``pre`` may lie on a branch
        that folds up on the way in, and the arm swept the hand away from the handle)."""
        robot = self.robot
        q_pre = robot.ik(pre, arm_base=arm_base)
        if q_pre is not None:
            q_grasp = robot.line_ik(pre, grasp, q_pre, arm_base)
            if q_grasp is not None:
                return q_pre, q_grasp
        q_grasp = robot.ik(grasp, arm_base=arm_base)
        if q_grasp is None:
            return None
        q_back = robot.line_ik(grasp, pre, q_grasp, arm_base)
        if q_back is None:
            return None
        q_again = robot.line_ik(pre, grasp, q_back, arm_base)
        return None if q_again is None else (q_back, q_again)

    def _door_edge(self, art: Articulation) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """A grasp on a door's free edge: the point (just inside the edge farthest from
        the hinge, level with the handle along the hinge), the approach (towards the
        hinge) and the finger axis (across the door's thickness). In a world built from
        the map, from the door's box as it rides on its link (a door let down halfway,
        an oven's that stopped at 55 degrees, too); in a URDF world from the link's
        simulated bounds, which hug a door let down flat (a map's door box may be a
        copy of another's: room.owl's three doors share one pose)."""
        axis, pivot = self._joint_frame(art)
        handle = self.world.handle_world(art)
        if handle is None:
            return None
        radial = handle - pivot
        along = float(radial @ axis)
        radial = radial - along * axis
        if np.linalg.norm(radial) < 1e-6:
            return None
        radial /= np.linalg.norm(radial)
        tangent = np.cross(axis, radial)
        if art.front is not None and art.front in self.world.box_links and \
                not self.world.urdf_links:
            # a world built from the map: the door's own box (its bounds hug it only when
            # it is flat or upright, and point into the air beside a door let down halfway)
            ref, local, size = self.world.box_links[art.front]
            pose = self.world.link_pose(ref) @ local
            half = np.asarray(size, dtype=float) / 2
            corners = np.array([pose[:3, :3] @ (half * np.array([sx, sy, sz])) + pose[:3, 3]
                                for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) - pivot
        else:
            low, high = self.world.aabb(LinkRef(art.body, art.joint))
            corners = np.array([[x, y, z] for x in (low[0], high[0]) for y in (low[1], high[1])
                                for z in (low[2], high[2])]) - pivot
        reach = float((corners @ radial).max())
        across = corners @ tangent
        point = (pivot + radial * max(reach - EDGE_INSET, 0.0) + axis * along
                 + tangent * float(across.min() + across.max()) / 2)
        return point, -radial, tangent

    def _grid_without(self, art: Articulation) -> Grid:
        """The occupancy grid without the articulation's moving link (rays pass it by)."""
        ref = LinkRef(art.body, art.joint)
        p.setCollisionFilterGroupMask(art.body, art.joint, 0, 0,
                                      physicsClientId=self.world.client)
        try:
            return occupancy(self.world)
        finally:
            self.world.set_group(ref, FURNITURE_GROUP)

    def _free_backup(self, base: np.ndarray, front: np.ndarray, limit: float = 1.0) -> float:
        """How far the base can back away from a front (along ``front``) on free floor."""
        grid = self.grid()
        need = FOOTPRINT_RADIUS + grid.resolution
        free = 0.0
        for s in np.arange(0.0, limit + 1e-9, grid.resolution / 2):
            x, y = base + s * front[:2]
            if grid.clearance_at(float(x), float(y)) < need:
                break
            free = float(s)
        return free

    def _hand_rotation(self, art: Articulation, q: float, q_ref: float,
                       rotation_ref: np.ndarray) -> np.ndarray:
        if art.kind == PRISMATIC:
            return rotation_ref
        axis, _ = self._joint_frame(art)
        return rotation_about(axis, q - q_ref) @ rotation_ref

    def _actuate(self, art: Articulation, goal: float, container: URIRef
                 ) -> tuple[bool, str, dict]:
        world, robot = self.world, self.robot
        name = local_name(str(container))
        low, high = art.limits
        span = high - low
        q0 = world.joint_value(art)
        tolerance = 0.03 * span
        if abs(q0 - goal) <= tolerance:
            return True, f"{name} is already at {q0:.3f}", {"joint": q0}
        if robot.grasp is not None:
            raise _Failure(f"the hand holds something; cannot grasp the handle of {name}")
        handle = world.handle_world(art)
        assert handle is not None
        front = self._front_direction(art)
        outward = self._outward(art)
        approach = -outward
        link_pose = world.link_pose(LinkRef(art.body, art.joint))
        bar = link_pose[:3, :3] @ art.bar_local
        rotation = gripper_rotation(approach, np.cross(approach, bar))
        edge = None
        if art.kind == HINGED and goal < q0 and approach[2] > EDGE_GRASP_UPWARD:
            # a door let down (a dishwasher's, an oven's): its handle faces the floor, to be
            # reached only from below; the hand takes the door's free edge instead
            edge = self._door_edge(art)
        if edge is not None:
            handle, approach, fingers = edge
            rotation = gripper_rotation(approach, fingers)
        grasp_pose = np.eye(4)
        grasp_pose[:3, :3], grasp_pose[:3, 3] = rotation, handle
        pre = grasp_pose.copy()
        pre[:3, 3] = handle - 0.12 * approach
        path = self._recorded_path(art, q0, goal) if goal > q0 else None
        used = "joint axis" if art.kind == PRISMATIC else "hinge arc"
        if path is not None:
            used = "recorded opening trajectory"
        else:
            path = self._handle_path(art, q0, goal, start=handle if edge is not None else None)
            if edge is not None:
                used = "hinge arc, holding the door's edge"
        points, values = path
        far: list[tuple[float, float, float]] = []
        stance = self._stance(art, front, handle, pre, points, values, q0, rotation, far)
        x, y, yaw, lift = self._base_for(handle, front)
        was = (robot.x, robot.y)
        if stance is None and far and math.hypot(x - robot.x, y - robot.y) > 0.05:
            # checked stances the base reaches only the long way round from here may be
            # near from straight in front: beside the dishwasher's door let down, the
            # counter's side of it was cut off from the other by the kitchen table, and
            # the close from straight in front failed and was tried again (and the oven's,
            # from as near it as the base got beside the table)
            self._drive_to(x, y, yaw, lift)
            if math.hypot(robot.x - was[0], robot.y - was[1]) > 0.05:
                stance = self._stance(art, front, handle, pre, points, values, q0, rotation)
        if stance is None:  # no checked stance: straight in front, and see how far it gets
            stance = (0.0, self._free_backup(np.array([x, y]), front), REACH)
        lateral, backup, reach = stance
        x, y, yaw, lift = self._base_for(handle, front, lateral, reach)
        ok, message, _ = self._drive_to(x, y, yaw, lift)
        if not ok:
            return False, f"cannot reach the handle of {name}: {message}", {}
        # grasp the handle
        robot.set_fingers(self._opening_for(art, rotation, edge is not None), steps=10)
        joints = self._approach_joints(pre, grasp_pose)
        if joints is not None:
            robot.drive_joints(joints[0])
            error = float(np.linalg.norm(robot.hand_pose()[:3, 3] - pre[:3, 3]))
            ok, message = error <= 0.03, f"hand stopped {error:.3f} m from its target"
        else:
            ok, message = robot.move_hand(pre)
        if not ok:
            robot.tuck()
            return False, f"cannot reach the handle of {name}: {message}", {}
        ok, message = robot.move_hand_linear(grasp_pose, continuous=joints is not None)
        if not ok or not robot.close_on(art.body, art.joint):
            robot.release()
            robot.move_hand_linear(pre)
            robot.tuck()
            return False, f"the fingers did not close on the handle of {name}", {}
        robot.attach(art.body, art.joint)
        tcp_offset = robot.hand_pose()[:3, 3] - handle
        stalled = self._follow(art, points, values, q0, rotation, tcp_offset, front, lateral,
                               backup, reach)
        world.step(30)
        robot.release(steps=30)
        self._withdraw(self._outward(art), front)
        reached = world.joint_value(art)  # where the door or drawer stays, let go of
        if edge is not None and reached > low + 0.05 * span:
            # the hand on the edge cannot fold the door up under a counter top: push it shut
            pushed = self._push_closed(art, front)
            if pushed is not None:
                reached, stalled = pushed
                used += ", then pushed shut"
        self._back_inside()
        ok = self._there(art, q0, goal, reached)
        why = {0: "", -1: "; the base would touch furniture", -2: "; the arm ran out of reach"}
        message = (f"{name}: joint {q0:.3f} -> {reached:.3f} (goal {goal:.3f}, limits "
                   f"{low:.2f}..{high:.2f}) along the {used}{why.get(stalled, '; stuck')}")
        return ok, message, {"joint": reached, "start": q0, "goal": goal, "path": used}

    def _opening_for(self, art: Articulation, rotation: np.ndarray, edge: bool) -> float:
        """How wide the hand opens to take the handle: the bar's width across the fingers
        and ``HANDLE_SLACK`` (the hand fully open, a finger above a dishwasher's handle
        hit the counter top 5 cm over it once the door stood 0.02 rad in)."""
        box = self.world.box_links.get(art.handle) if art.handle is not None else None
        if edge or box is None:
            return 2 * FINGER_TRAVEL
        ref, local, size = box
        frame = (self.world.link_pose(ref) @ local)[:3, :3]
        across = float(np.abs(frame.T @ rotation[:, 1]) @ np.asarray(size, dtype=float))
        return float(min(2 * FINGER_TRAVEL, across + HANDLE_SLACK))

    def _follow(self, art: Articulation, points: list[np.ndarray], values: list[float],
                q0: float, rotation: np.ndarray, offset: np.ndarray, front: np.ndarray,
                lateral: float, backup: float, reach: float, pushing: bool = False) -> int:
        """Move the hand along the moving point's path (the base following): 0 when it
        got to the end, -1 when the base would touch furniture, -2 out of reach, more
        than 5 when the hand lagged (stuck)."""
        robot = self.robot
        stalled = 0
        start_base = np.array([robot.x, robot.y])
        for point, q in zip(points, values, strict=True):
            target = np.eye(4)
            target[:3, :3] = self._hand_rotation(art, q, q0, rotation)
            target[:3, 3] = point + offset
            bx, by, byaw, blift = self._tracking_base(point, front, lateral, start_base, backup,
                                                      reach)
            robot.set_base(bx, by, byaw, blift)
            if robot.base_collisions(arm=not pushing):  # a pushing hand touches the door
                return -1
            solution = robot.ik(target, max_jump=FOLLOW_JUMP)
            if solution is None:
                return -2
            if art.kind == PRISMATIC:
                robot.drive_joints(solution, max_steps=PULL_STEPS, tolerance=PULL_TOLERANCE)
            else:  # an arc: the hand keeps close to the handle's circle
                robot.drive_joints(solution, max_steps=24, tolerance=0.004)
            if np.linalg.norm(robot.hand_pose()[:3, 3] - target[:3, 3]) > 0.05:
                stalled += 1
                if stalled > 5:
                    return stalled
            else:
                stalled = 0
        return stalled

    def _withdraw(self, away: np.ndarray, front: np.ndarray) -> None:
        """Back the open hand off the handle (along ``away``), out from under any
        furniture above it, then fold the arm.

        Where the arm cannot back off (at the edge of its reach) the whole arm does,
        joints held (base and lift), straight out along the fingers; a hand left under a
        door let down first moves out towards the robot (``front``). Folding the arm from
        the handle swung it through the door or drawer front (an oven door opened to
        1.49 rad was pushed back to 1.02)."""
        robot = self.robot
        for distance in (RETREAT, RETREAT / 2):
            retreat = robot.hand_pose()
            retreat[:3, 3] += distance * away
            ok, _ = robot.move_hand_linear(retreat, continuous=True)
            if ok:
                break
        else:
            robot.shift(-RETREAT * robot.hand_pose()[:3, 2])
        hand = robot.hand_pose()
        if self._furniture_above(hand[:3, 3]):
            out = hand.copy()
            out[:3, 3] += UNDER_EXIT * front
            ok, _ = robot.move_hand_linear(out, continuous=True)
            if not ok:
                robot.shift(UNDER_EXIT * front)
        # a door opened wide: the hand is on its far side, and folding the arm swings it
        # through the door (a wall cupboard's, opened to 1.66 rad, was pushed to 1.36):
        # back the arm off along the door's face first
        flat = np.array([away[0], away[1], 0.0])
        flat = flat / np.linalg.norm(flat) if np.linalg.norm(flat) > 0.5 else front
        # (or, where the floor behind is taken, up: a low drawer pulled out towards a
        # table was pushed back from 0.43 to 0.27 m)
        low: Grid | None = None
        for _ in range(SWEEP_SHIFTS):
            if not robot.sweep_touches(TUCKED, self.world.furniture):
                break
            # the base ends where it can drive on (what hangs over it, a wall cupboard's
            # door opened, does not count)
            low = low or occupancy(self.world, top=BASE_TOP)
            x, y = robot.x + SWEEP_SHIFT * flat[0], robot.y + SWEEP_SHIFT * flat[1]
            if low.clearance_at(x, y) >= FOOTPRINT_RADIUS + low.resolution and \
                    robot.shift(SWEEP_SHIFT * flat) >= SWEEP_SHIFT / 2:
                continue
            if robot.lift >= LIFT_RANGE[1] - 0.01 or \
                    robot.shift((0.0, 0.0, SWEEP_SHIFT)) < SWEEP_SHIFT / 2:
                break
        robot.tuck()
        self._duck()

    def _duck(self) -> None:
        """Lower the lift until the folded arm, turning, clears what hangs over the robot
        (a wall cupboard's door opened over it: the arm hit it as the base turned away,
        and the drive failed three times)."""
        robot, client = self.robot, self.world.client
        top = max(p.getAABB(robot.arm, link, physicsClientId=client)[1][2]
                  for link in range(-1, p.getNumJoints(robot.arm, physicsClientId=client)))
        low = [robot.x - DUCK_RADIUS, robot.y - DUCK_RADIUS, robot.lift]
        high = [robot.x + DUCK_RADIUS, robot.y + DUCK_RADIUS, top + DUCK_CLEARANCE]
        over = [p.getAABB(body, link, physicsClientId=client)[0][2]
                for body, link in p.getOverlappingObjects(low, high, physicsClientId=client)
                or [] if body in self.world.furniture]
        # what starts above the arm's base hangs over the arm (the rest stands beside it)
        lowest = min((z for z in over if z > robot.lift + 0.05), default=math.inf)
        if lowest < top + DUCK_CLEARANCE:
            robot.drive([], lift=max(LIFT_RANGE[0], robot.lift - (top + DUCK_CLEARANCE
                                                                  - lowest)))
            self._ducked = True

    def _back_inside(self) -> None:
        """Drive the base back onto the rooms' floor when working at a unit beside a wall
        left it partly beyond the wall's line (closing the refrigerator, whose handle is
        0.1 m from the west wall): the planner plans from inside the rooms only."""
        floor = room_floor(self.world)
        robot = self.robot
        if floor is None:
            return
        inner = floor.buffer(-INSIDE_WALLS)
        here = shapely.Point(robot.x, robot.y)
        if inner.is_empty or inner.contains(here):
            return
        target = shapely.ops.nearest_points(inner.buffer(-0.02), here)[0]
        grid = self.grid()
        if grid.clearance_at(target.x, target.y) < FOOTPRINT_RADIUS + grid.resolution:
            return
        robot.tuck()
        self._drive_to(float(target.x), float(target.y), robot.yaw, None)

    def _furniture_above(self, point: np.ndarray, height: float = 0.4) -> bool:
        """Whether furniture stands within ``height`` right above ``point``."""
        top = [float(point[0]), float(point[1]), float(point[2]) + height]
        hit = p.rayTest([float(v) for v in point], top, collisionFilterMask=FURNITURE_GROUP,
                        physicsClientId=self.world.client)[0]
        return hit[0] >= 0

    def _push_closed(self, art: Articulation, front: np.ndarray) -> tuple[float, int] | None:
        """Push a door that is nearly shut closed with the flat of the closed hand on its
        outer face (``PUSH_AT`` of the way from the hinge to its edge); the joint value
        then and how the push ended (see :meth:`_follow`), or None when it cannot."""
        world, robot = self.world, self.robot
        edge = self._door_edge(art)
        if edge is None or art.front is None:
            return None
        point, _, normal = edge
        axis, pivot = self._joint_frame(art)
        q = world.joint_value(art)
        opening = np.cross(axis, point - pivot)
        normal = normal if float(normal @ opening) > 0 else -normal  # the outer face
        thickness = float(min(world.box_links[art.front][2]))
        at = pivot + PUSH_AT * (point - pivot) + normal * (thickness / 2 + 0.01)
        rotation = gripper_rotation(-normal, axis)
        points, values = self._handle_path(art, q, art.limits[0], start=at)
        points.append(points[-1] - 0.01 * normal)  # a centimetre into the closed front
        values.append(values[-1])
        touch = np.eye(4)
        touch[:3, :3], touch[:3, 3] = rotation, at
        pre = touch.copy()
        pre[:3, 3] = at + 0.08 * normal
        stance = self._stance(art, front, at, pre, points, values, q, rotation)
        if stance is None:
            return None
        lateral, backup, reach = stance
        x, y, yaw, lift = self._base_for(at, front, lateral, reach)
        ok, _, _ = self._drive_to(x, y, yaw, lift)
        if not ok:
            return None
        robot.set_fingers(0.0, steps=20)
        ok, _ = robot.move_hand(pre)
        if ok:
            ok, _ = robot.move_hand_linear(touch)
        stalled = self._follow(art, points, values, q, rotation, np.zeros(3), front, lateral,
                               backup, reach, pushing=True) if ok else -2
        world.step(30)
        retreat = robot.hand_pose()
        retreat[:3, 3] += 0.10 * normal
        robot.move_hand_linear(retreat)
        robot.set_fingers(2 * FINGER_TRAVEL)
        robot.tuck()
        return world.joint_value(art), stalled

    # --------------------------------------------------------------------- pick
    def pick(self, obj: URIRef) -> ActionResult:
        """Grasp ``obj`` from above with a collision-free finger yaw, and lift it."""
        def body() -> tuple[bool, str, dict]:
            world, robot = self.world, self.robot
            name = local_name(str(obj))
            info = world.objects.get(obj)
            if info is None:
                raise _Failure(f"{name} is not in the simulation")
            if robot.grasp is not None:
                return False, "the hand already holds something", {}
            if rim_graspable(info.size):
                return self._rim_pick(obj)
            poses = self._pick_poses(obj)
            if poses is None:
                return False, f"no finger yaw leaves the fingers free around {name}", {}
            pre, grasp, under, yaw = poses
            top = self._top_z(info.body)
            entry = None
            for stance in range(PICK_STANCES):  # an arm blocked on the way: another stance
                ok, message = self._reach_from_base(pre, grasp, obj, skip=stance,
                                                    under=under)
                if not ok and under and stance == 0:  # no way in level: from above
                    under, pre[2, 3] = False, top + 0.12
                    ok, message = self._reach_from_base(pre, grasp, obj)
                if not ok:
                    # no stance at all, before anything moved: the same again on a retry
                    return False, f"cannot reach {name}: {message}", {
                        "no_stance": stance == 0 and message == NO_STANCE}
                robot.set_fingers(min(2 * FINGER_TRAVEL, self._width_along(info, yaw) + 0.03),
                                  steps=30)
                entry = self._entry_under(pre) if under else None
                if entry is not None:
                    ok, message = self._go_in_under(entry, pre)
                else:
                    ok, message = self._approach_over(pre)
                if ok:
                    ok, message = robot.move_hand_linear(grasp)
                if ok:
                    break
                self._come_out(entry)
                robot.tuck()
            if not ok:
                return False, f"approach to {name} failed: {message}", {}
            if not robot.close_on(info.body):
                robot.release()
                robot.move_hand_linear(pre)
                self._come_out(entry)
                robot.tuck()
                return False, f"the fingers did not close on {name}", {}
            robot.attach(info.body)
            z0 = world.object_pose(obj)[2, 3]
            lift = grasp.copy()
            lift[2, 3] = pre[2, 3] + (0.0 if entry is not None else 0.05)
            robot.move_hand_linear(lift)
            risen = world.object_pose(obj)[2, 3] - z0
            if risen < 0.05:
                robot.release()
                self._come_out(entry)
                return False, f"{name} did not come up with the hand ({risen:.3f} m)", {}
            self._come_out(entry)  # out from under the counter before the arm folds
            return True, f"picked {name} (finger yaw {math.degrees(yaw):.0f} deg)", {
                "yaw": yaw}
        return self._run("pick", (obj,), body)

    # ------------------------------------------------------- pick by the rim
    def _rim_pick(self, obj: URIRef) -> tuple[bool, str, dict]:
        """Pick a flat ``obj`` too wide for the hand by its rim: pull it over the nearest
        edge of what it lies on (:meth:`_pull_over_edge`), grasp the part that overhangs
        across its thickness, the hand pitched down from outside the edge, and lift it."""
        name = local_name(str(obj))
        support = self._support_of(obj)
        if support is None:
            return False, f"nothing known holds {name}", {}
        if self._in_container(obj):
            return False, "cannot pick it by its rim: " + boxed_in_problem(
                name, self.world.objects[obj].size, local_name(str(support))), {}
        message = f"no edge of {local_name(str(support))} to take {name} from"
        reached = False
        edges = self._edges_by_distance(obj, support)
        for index in range(len(edges)):
            # the gaps as they are now: a pull that stopped may have moved it
            outward, gap = min(self._edges_by_distance(obj, support),
                               key=lambda e, o=edges[index][0]: float(np.linalg.norm(e[0] - o)))
            ok, message, stance = self._pull_over_edge(obj, outward, gap)
            reached |= stance
            if ok:
                ok, message = self._grasp_rim(obj, outward)
            if ok:
                return True, f"picked {name} by its rim ({message})", {"rim": True}
            self.robot.tuck()
        if not reached:
            return False, (f"cannot pick {name} by its rim: it lies {edges[0][1]:.2f} m or "
                           f"more in from every edge of {local_name(str(support))}, and from "
                           "no side does the arm reach past its far rim to pull it out"), {
                               "no_stance": True}
        return False, f"cannot pick {name} by its rim: {message}", {}

    def _edges_by_distance(self, obj: URIRef, support: URIRef
                           ) -> list[tuple[np.ndarray, float]]:
        """The sides of ``support``'s box as (outward horizontal normal, gap from ``obj``'s
        rim to that edge), the nearest first."""
        pose, size = self.current_box(support)
        centre = self.world.object_pose(obj)[:3, 3]
        local = pose[:3, :3].T @ (centre - pose[:3, 3])
        info = self.world.objects[obj]
        edges = []
        for axis in (0, 1):
            for sign in (1.0, -1.0):
                normal = pose[:3, :3][:, axis] * sign
                normal = np.array([normal[0], normal[1], 0.0]) / np.linalg.norm(normal[:2])
                half = self._width_along(info, math.atan2(normal[1], normal[0])) / 2
                gap = size[axis] / 2 - sign * local[axis] - half
                edges.append((normal, float(gap)))
        edges.sort(key=lambda e: e[1])
        return edges

    def _pull_over_edge(self, obj: URIRef, outward: np.ndarray, gap: float
                        ) -> tuple[bool, str, bool]:
        """Pull ``obj`` along ``outward`` until ``RIM_OVERHANG`` of it overhangs the edge
        ``gap`` metres beyond its rim: the open fingers, palm down, go down on the surface
        just beyond its far rim and draw it towards the edge, in strokes of at most
        ``PULL_STROKE`` from a stance that reaches the whole stroke; after the first, each
        stroke is longer by what the thing fell short of the hand in the one before, but
        never so long that, coming the whole stroke, its centre would get within
        ``PULL_TIP_MARGIN`` of the edge. Also whether a stance reached the first stroke
        (not when the edge is farther than the strokes pull)."""
        world = self.world
        travel = gap + RIM_OVERHANG
        if travel < 0.01:
            return True, "it overhangs already", True
        if travel - 0.03 > PULL_STROKES * PULL_STROKE:
            return False, (f"it lies {gap:.2f} m in from that edge, farther than "
                           f"{PULL_STROKES} strokes pull"), False
        origin = world.object_pose(obj)[:3, 3]
        edge = float(origin @ outward) + self._half_along(obj, outward) + gap
        shortfall = 0.0
        for stroke in range(PULL_STROKES):
            centre = world.object_pose(obj)[:3, 3]
            done = float((centre - origin) @ outward)
            # from its rim as it lies now: a thing lying askew turns as it comes
            half = self._half_along(obj, outward)
            overhang = float(centre @ outward) + half - edge
            left = RIM_OVERHANG - overhang
            room = half - PULL_TIP_MARGIN - overhang
            if left < 0.03 or (stroke and room < 0.03):
                said = f"pulled {done:.2f} m in {stroke} stroke{'s' * (stroke > 1)}" \
                    if stroke else "it overhangs enough already"
                return True, said, True
            # the fingers go down a gap beyond its far rim, and a thing lying askew
            # slides in between them and turns: it comes less than the hand
            length = min(left + shortfall, room, PULL_STROKE)
            ok, message, stance = self._pull_stroke(obj, outward, length)
            if not ok:
                said = f"the pull stopped: {message}" if stroke == 0 else (
                    f"the pull stopped after {done:.2f} m of {travel:.2f} m: {message}")
                return False, said, stance or stroke > 0
            moved = float((world.object_pose(obj)[:3, 3] - centre) @ outward)
            shortfall = max(0.0, length - moved)
        centre = world.object_pose(obj)[:3, 3]
        overhang = float(centre @ outward) + self._half_along(obj, outward) - edge
        if overhang < RIM_OVERHANG - 0.03:
            return False, f"it overhangs {overhang:.2f} m of {RIM_OVERHANG:.2f} m", True
        return True, f"pulled {float((centre - origin) @ outward):.2f} m in " \
            f"{PULL_STROKES} strokes", True

    def _half_along(self, obj: URIRef, direction: np.ndarray) -> float:
        """Half ``obj``'s width along the horizontal ``direction``, as it lies now."""
        info = self.world.objects[obj]
        return self._width_along(info, math.atan2(direction[1], direction[0])) / 2

    def _pull_stroke(self, obj: URIRef, outward: np.ndarray, length: float
                     ) -> tuple[bool, str, bool]:
        """One stroke of :meth:`_pull_over_edge`: the hand ``length`` metres along
        ``outward``, from a stance at the usual reaches or, where none has it in reach,
        farther (``PULL_REACHES``); it fails when the thing came less than
        ``PULL_HEADWAY``. Also whether a stance reached it."""
        robot, world = self.robot, self.world
        info = world.objects[obj]
        centre = world.object_pose(obj)[:3, 3]
        half = self._width_along(info, math.atan2(outward[1], outward[0])) / 2
        surface = centre[2] - info.size[2] / 2
        start = np.eye(4)
        start[:3, :3] = gripper_rotation((0, 0, -1), np.cross((0, 0, 1), outward))
        start[:3, 3] = centre - outward * (half + PULL_GAP)
        start[2, 3] = surface + PULL_HEIGHT
        pre = start.copy()
        pre[2, 3] += 0.12
        end = start.copy()
        end[:3, 3] += outward * length
        ok, message = self._reach_from_base(pre, start, obj, toward=outward, through=[end])
        if not ok and message == NO_STANCE:
            ok, message = self._reach_from_base(pre, start, obj, toward=outward,
                                                through=[end], limit=RIM_DRIVE_LIMIT,
                                                reaches=PULL_REACHES)
        if not ok:
            return False, f"no stance to pull it from: {message}", False
        robot.set_fingers(2 * FINGER_TRAVEL, steps=30)
        ok, message = self._approach_over(pre)
        if ok:
            ok, message = robot.move_hand_linear(start)
        if ok:
            ok, message = robot.move_hand_linear(end, step=0.01)
        after = end.copy()
        after[2, 3] = pre[2, 3]
        robot.move_hand_linear(after)
        if not ok:
            return False, message, True
        moved = float((world.object_pose(obj)[:3, 3] - centre) @ outward)
        # any headway counts: the next stroke pulls the rest (:meth:`_pull_over_edge`)
        if moved < PULL_HEADWAY:
            return False, f"it came {moved:.2f} m of {length:.2f} m", True
        robot.tuck()
        return True, f"pulled {moved:.2f} m", True

    def _grasp_rim(self, obj: URIRef, outward: np.ndarray) -> tuple[bool, str]:
        """Grasp the rim of ``obj`` that overhangs along ``outward`` (the hand pitched down
        from outside, :func:`rim_rotation`), attach on both fingers' contact, lift it and
        back the base off, as far as the floor is free (the arm folding with it swept it
        into the edge)."""
        robot, world = self.robot, self.world
        info = world.objects[obj]
        pose = world.object_pose(obj)
        half = self._width_along(info, math.atan2(outward[1], outward[0])) / 2
        grasp = np.eye(4)
        grasp[:3, :3] = rim_rotation(outward)
        grasp[:3, 3] = pose[:3, 3] + outward * (half - RIM_INSET)
        pre = grasp.copy()
        pre[:3, 3] -= grasp[:3, 2] * 0.10  # back along the approach
        ok, message = self._reach_from_base(pre, grasp, obj, toward=outward)
        if not ok:
            return False, f"no stance to grasp the rim from: {message}"
        robot.set_fingers(min(2 * FINGER_TRAVEL, info.size[2] / math.cos(RIM_PITCH) + 0.04),
                          steps=30)
        ok, message = robot.move_hand(pre)
        if ok:
            ok, message = robot.move_hand_linear(grasp)
        if not ok:
            return False, f"approach to the rim failed: {message}"
        if not robot.close_on(info.body):
            robot.release()
            robot.move_hand_linear(pre)
            return False, "the fingers did not close on the rim"
        robot.attach(info.body, rim=True)
        z0 = pose[2, 3]
        lift = grasp.copy()
        lift[2, 3] += 0.08
        robot.move_hand_linear(lift)
        risen = world.object_pose(obj)[2, 3] - z0
        if risen < 0.04:
            robot.release()
            return False, f"it did not come up with the hand ({risen:.3f} m)"
        # on free floor only: backed off farther, beside a low table, the base had no
        # room to turn and drive away
        base = np.array([robot.x, robot.y])
        robot.shift(outward * self._free_backup(base, outward, RIM_BACK_OFF))
        return True, f"pitched {math.degrees(RIM_PITCH):.0f} deg"

    def _approach_over(self, pre: np.ndarray) -> tuple[bool, str]:
        """Bring the hand to ``pre`` (above an object) through a point short of it, on the
        robot's side: the arm's swing from its folded pose stays in front of the furniture,
        clear of a wall cupboard hanging over the counter, and the last stretch is a
        straight line in."""
        robot = self.robot
        toward = pre[:3, 3] - np.array([robot.x, robot.y, pre[2, 3]])
        toward[2] = 0.0
        if np.linalg.norm(toward) > 1e-6:
            short = pre.copy()
            short[:3, 3] -= APPROACH_SHORT * toward / np.linalg.norm(toward)
            # only when the straight stretch is clear (not through a drawer's front)
            if self._stretch_clear(short[:3, 3], pre[:3, 3]):
                ok, _ = robot.move_hand(short)
                if ok:
                    return robot.move_hand_linear(pre)
        return robot.move_hand(pre)

    def _stretch_clear(self, start: np.ndarray, end: np.ndarray) -> bool:
        """Whether no furniture stands on the hand's straight way from ``start`` to
        ``end`` (rays at the fingertips', the grasp point's and the wrist's height)."""
        lifts = (-0.03, 0.0, 0.08)
        rays = p.rayTestBatch([(start + (0, 0, dz)).tolist() for dz in lifts],
                              [(end + (0, 0, dz)).tolist() for dz in lifts],
                              collisionFilterMask=FURNITURE_GROUP,
                              physicsClientId=self.world.client)
        return all(hit[0] < 0 for hit in rays)

    def _in_container(self, obj: URIRef) -> bool:
        """Whether the KB has ``obj`` in a container."""
        from homekb.kb.computables import IN

        self.kb.refresh()
        return next(iter(self.kb.derived.objects(obj, IN)), None) is not None

    def _entry_under(self, pre: np.ndarray) -> np.ndarray | None:
        """Where the hand goes in level to ``pre`` from when furniture is over it: ``pre``
        drawn back towards the robot until nothing is over it (out in front of the
        counter) and ``ENTRY_MARGIN`` farther, the straight way in clear of furniture;
        None when nothing is over ``pre`` or there is no such point."""
        robot = self.robot
        point = pre[:3, 3]
        if not self._furniture_above(point, UNDER_HEIGHT):
            return None
        back = np.array([robot.x - point[0], robot.y - point[1], 0.0])
        if np.linalg.norm(back) < 1e-6:
            return None
        back /= np.linalg.norm(back)
        for distance in np.arange(ENTRY_STEP, ENTRY_LIMIT + 1e-9, ENTRY_STEP):
            if self._furniture_above(point + distance * back, UNDER_HEIGHT):
                continue
            spot = point + (distance + ENTRY_MARGIN) * back
            if not self._stretch_clear(spot, point):
                return None
            entry = pre.copy()
            entry[:3, 3] = spot
            return entry
        return None

    def _way_in(self, pre: np.ndarray, x: float, y: float, yaw: float, lift: float) -> bool:
        """Whether from the base pose (x, y, yaw, lift) the hand gets level in to ``pre``
        (:meth:`_entry_under`) with the arm clear of furniture (:meth:`Robot.clear_line`);
        checked with the base put there for a moment."""
        robot = self.robot
        here = (robot.x, robot.y, robot.yaw, robot.lift)
        robot.set_base(x, y, yaw, lift)
        try:
            entry = self._entry_under(pre)
            return entry is not None and robot.clear_line(
                entry, pre, self.world.furniture, margin=UNDER_MARGIN) is not None
        finally:
            robot.set_base(*here)

    def _go_in_under(self, entry: np.ndarray, pre: np.ndarray) -> tuple[bool, str]:
        """The hand to ``entry`` and from there level in to ``pre``, the arm clear of the
        furniture all the way (:meth:`Robot.clear_line`)."""
        robot = self.robot
        path = robot.clear_line(entry, pre, self.world.furniture, margin=UNDER_MARGIN)
        if path is None:
            return False, "no way in under the furniture keeps the arm clear of it"
        robot.follow_joints(path)
        error = float(np.linalg.norm(robot.hand_pose()[:3, 3] - pre[:3, 3]))
        if error > 0.03:
            return False, f"hand stopped {error:.3f} m from its target"
        return True, ""

    def _come_out(self, entry: np.ndarray | None) -> None:
        """After going in under furniture (``entry`` not None), draw the hand and what it
        holds back level, at the hand's height, to above ``entry``: folding the arm from
        under a counter drags it along the counter's underside."""
        if entry is None:
            return
        out = self.robot.hand_pose()
        out[:3, 3] = (entry[0, 3], entry[1, 3], out[2, 3])
        self.robot.move_hand_linear(out)

    def _width_along(self, info, yaw: float) -> float:  # noqa: ANN001
        pose = self.world.object_pose(info.iri)
        axis = np.array([math.cos(yaw), math.sin(yaw), 0.0])
        if info.shape == "cylinder":
            return min(info.size[0], info.size[1])
        half = np.array(info.size) / 2
        return float(2 * np.sum(half * np.abs(pose[:3, :3].T @ axis)))

    def _top_z(self, body: int) -> float:
        return float(p.getAABB(body, physicsClientId=self.world.client)[1][2])

    def grasp_yaw(self, obj: URIRef) -> float | None:
        """The first finger yaw (object yaw + k * pi/4) whose fingers fit and touch nothing.

        The fingers are two boxes beside the object along the finger axis, from their
        tips (``FINGERTIP_BELOW`` under the grasp point of :meth:`pick`) up
        ``FINGER_PROBE`` metres; a yaw is free when neither comes within
        ``FINGER_CLEARANCE`` of any other body (furniture walls, neighbouring objects, the
        surface under a fork).
        """
        world = self.world
        info = world.objects[obj]
        pose = world.object_pose(obj)
        base_yaw = math.atan2(pose[1, 0], pose[0, 0])
        top = self._top_z(info.body)
        z = grasp_height(top, info.size[2]) - FINGERTIP_BELOW + FINGER_PROBE / 2
        probe_col = p.createCollisionShape(p.GEOM_BOX,
                                           halfExtents=(0.012, 0.01, FINGER_PROBE / 2),
                                           physicsClientId=world.client)
        probes = [p.createMultiBody(0, probe_col, physicsClientId=world.client)
                  for _ in range(2)]
        for probe in probes:
            p.setCollisionFilterGroupMask(probe, -1, 0, 0, physicsClientId=world.client)
        try:
            for k in range(4):
                yaw = base_yaw + k * math.pi / 4
                width = self._width_along(info, yaw)
                if width > 2 * FINGER_TRAVEL - 0.01:
                    continue
                axis = np.array([math.cos(yaw), math.sin(yaw), 0.0])
                free = True
                for sign, probe in zip((1, -1), probes, strict=True):
                    centre = pose[:3, 3] + sign * axis * (width / 2 + 0.02)
                    centre[2] = z
                    quat = p.getQuaternionFromEuler((0, 0, yaw))
                    p.resetBasePositionAndOrientation(probe, centre.tolist(), quat,
                                                      physicsClientId=world.client)
                    for other in self._bodies_near(centre, 0.1):
                        if other in (info.body, *probes) or other == self.robot.arm:
                            continue
                        if p.getClosestPoints(probe, other, FINGER_CLEARANCE,
                                              physicsClientId=world.client):
                            free = False
                            break
                    if not free:
                        break
                if free:
                    return yaw
            return None
        finally:
            for probe in probes:
                p.removeBody(probe, physicsClientId=world.client)

    def _bodies_near(self, centre: np.ndarray, radius: float) -> list[int]:
        low = (centre - radius).tolist()
        high = (centre + radius).tolist()
        found = p.getOverlappingObjects(low, high, physicsClientId=self.world.client) or []
        return sorted({body for body, _ in found})

    def _pick_poses(self, obj: URIRef) -> tuple[np.ndarray, np.ndarray, bool, float] | None:
        """The hand's poses picking ``obj`` (not held by its rim) from above: over it, at
        the grasp, whether it goes in level under furniture over it, and the finger yaw;
        None when no finger yaw leaves the fingers free."""
        info = self.world.objects[obj]
        yaw = self.grasp_yaw(obj)
        if yaw is None:
            return None
        pose = self.world.object_pose(obj)
        top = self._top_z(info.body)
        finger_axis = np.array([math.cos(yaw), math.sin(yaw), 0.0])
        grasp = np.eye(4)
        grasp[:3, :3] = gripper_rotation((0, 0, -1), finger_axis)
        grasp[:3, 3] = (pose[0, 3], pose[1, 3], grasp_height(top, info.size[2]))
        pre = grasp.copy()
        pre[2, 3] = top + 0.12
        # in a cupboard under a counter the arm, swinging down from its folded pose
        # onto the object, ran into the counter's edge: it goes in level from the
        # front instead, the hand just over the object (the wrist, 0.12 m over it,
        # touched the counter)
        under = self._in_container(obj) and self._furniture_above(pre[:3, 3], UNDER_HEIGHT)
        if under:
            pre[2, 3] = top + UNDER_ABOVE
        return pre, grasp, under, yaw

    def pick_reachable(self, obj: URIRef) -> bool:
        """Whether some base pose (:meth:`_stances`) has ``obj``'s grasp from above in
        reach, as the world is now; the robot does not move. An object held by its rim
        or without a free finger yaw counts as reachable (this asks about reach only)."""
        info = self.world.objects.get(obj)
        if info is None or rim_graspable(info.size):
            return True
        poses = self._pick_poses(obj)
        if poses is None:
            return True
        pre, grasp, under, _ = poses
        if self._stances(pre, grasp, obj, under=under):
            return True
        if not under:
            return False
        pre = pre.copy()
        pre[2, 3] = self._top_z(info.body) + 0.12  # from above, as pick tries next
        return bool(self._stances(pre, grasp, obj))

    def _reach_from_base(self, pre: np.ndarray, grasp: np.ndarray,
                         about: URIRef | None = None, skip: int = 0, under: bool = False,
                         toward: np.ndarray | None = None,
                         directions: list[np.ndarray] | None = None,
                         limit: float = APPROACH_LIMIT,
                         through: Sequence[np.ndarray] = (),
                         reaches: Sequence[float] | None = None) -> tuple[bool, str]:
        """Drive to a base pose from which both hand poses are within reach (the first
        one :meth:`_stances` finds, or with ``skip`` the one after ``skip`` others)."""
        robot = self.robot
        candidates = self._stances(pre, grasp, about, skip + 1, under, toward, directions,
                                   limit, through, reaches)
        if len(candidates) <= skip:
            return False, (NO_STANCE if not candidates else
                           f"no other free base pose within reach (tried {len(candidates)})")
        x, y, yaw = candidates[skip]
        if robot.grasp is None:
            robot.tuck()
        else:
            robot.carry()
        lift = float(np.clip(grasp[2, 3] - 0.05, *LIFT_RANGE))
        ok, message, _ = self._drive_to(x, y, yaw, lift, limit)
        return ok, message

    def _stances(self, pre: np.ndarray, grasp: np.ndarray, about: URIRef | None = None,
                 count: int = 1, under: bool = False, toward: np.ndarray | None = None,
                 directions: list[np.ndarray] | None = None, limit: float = APPROACH_LIMIT,
                 through: Sequence[np.ndarray] = (), reaches: Sequence[float] | None = None
                 ) -> list[tuple[float, float, float]]:
        """Up to ``count`` free base poses (x, y, yaw), best first, from which both hand
        poses are within reach and which the base can drive to within ``limit``;
        ``under``: from which the hand also gets level in to ``pre`` under the furniture
        over it (:meth:`_way_in`); ``toward``: the direction from the target to try
        first; ``directions``: the only ones to try; ``through``: more hand poses that
        must be within reach from there (a pull's end); ``reaches``: the distances to
        the target to try (default ``PICK_REACHES``, or ``UNDER_REACHES``)."""
        robot = self.robot
        grid = self.grid()
        target = grasp[:3, 3]
        lift = float(np.clip(target[2] - 0.05, *LIFT_RANGE))
        fronts = (self._preferred_directions(about, target) if directions is None
                  else list(directions))
        if toward is not None:
            fronts.insert(0, toward)
        candidates: list[tuple[float, float, float]] = []
        for direction in fronts:
            for distance in reaches or (UNDER_REACHES if under else PICK_REACHES):
                d = distance + ARM_FORWARD
                x, y = target[0] + d * direction[0], target[1] + d * direction[1]
                if grid.clearance_at(x, y) < FOOTPRINT_RADIUS + grid.resolution:
                    continue
                yaw = math.atan2(-direction[1], -direction[0])
                arm_base = robot.arm_base_pose(x, y, yaw, lift)
                if robot.ik(pre, arm_base=arm_base, seed=None) is None:
                    continue
                if robot.ik(grasp, arm_base=arm_base) is None:
                    continue
                if any(robot.ik(pose, arm_base=arm_base) is None for pose in through):
                    continue
                if not self._within_drive(grid, x, y, limit):
                    continue
                if under and not self._way_in(pre, x, y, yaw, lift):
                    continue
                candidates.append((x, y, yaw))
                if len(candidates) >= count:
                    return candidates
        return candidates

    def _preferred_directions(self, about: URIRef | None, target: np.ndarray
                              ) -> list[np.ndarray]:
        """Directions from the target towards base poses: the holder's front first, then
        towards the robot, then all round, nearest the robot first."""
        result: list[np.ndarray] = []
        holder = self._support_of(about) if about is not None else None
        if holder is not None:
            art = self.world.articulation_of(holder)
            if art is not None and art.handle_local is not None:
                result.append(self._front_direction(art))
            box = relations_of(self.kb).box(holder)
            if box is not None:
                n = box.rotation @ np.array([-1.0, 0, 0])
                if abs(n[2]) < 0.9:
                    result.append(np.array([n[0], n[1], 0]) / np.linalg.norm(n[:2]))
        to_robot = np.array([self.robot.x - target[0], self.robot.y - target[1], 0.0])
        if np.linalg.norm(to_robot) > 1e-6:
            result.append(to_robot / np.linalg.norm(to_robot))
        around = [np.array([math.cos(k * math.pi / 8), math.sin(k * math.pi / 8), 0.0])
                  for k in range(16)]
        # the sides nearest the robot first: a short drive round a table, not the far side
        nominal = REACH + ARM_FORWARD
        robot_xy = np.array([self.robot.x, self.robot.y])
        around.sort(key=lambda d: float(np.linalg.norm(target[:2] + nominal * d[:2]
                                                       - robot_xy)))
        return result + around

    def _support_of(self, obj: URIRef | None) -> URIRef | None:
        if obj is None:
            return None
        from homekb.kb.computables import IN, ON

        self.kb.refresh()
        for predicate in (IN, ON):
            holder = next(iter(self.kb.derived.objects(obj, predicate)), None)
            if holder is not None:
                return holder  # type: ignore[return-value]
        return None

    # -------------------------------------------------------------------- place
    def place_in(self, obj: URIRef, container: URIRef) -> ActionResult:
        """Put the held ``obj`` down on the floor of ``container`` (which must be open)."""
        return self._run("place_in", (obj, container),
                         lambda: self._place(obj, container, inside=True))

    def place_on(self, obj: URIRef, surface: URIRef) -> ActionResult:
        """Put the held ``obj`` down on top of ``surface``."""
        return self._run("place_on", (obj, surface),
                         lambda: self._place(obj, surface, inside=False))

    def current_box(self, iri: URIRef) -> tuple[np.ndarray, np.ndarray]:
        """The pose and size of ``iri``'s KB box as it is in the simulation now."""
        world = self.world
        if iri in world.box_links:
            ref, local, size = world.box_links[iri]
            return world.link_pose(ref) @ local, np.asarray(size, dtype=float)
        box = relations_of(self.kb).box(iri)
        if box is None:
            raise _Failure(f"{local_name(str(iri))} has no box")
        pose = np.eye(4)
        pose[:3, :3], pose[:3, 3] = box.rotation, box.center
        return pose, 2 * box.half

    def _place(self, obj: URIRef, target: URIRef, inside: bool) -> tuple[bool, str, dict]:
        world, robot = self.world, self.robot
        name, where = local_name(str(obj)), local_name(str(target))
        info = world.objects.get(obj)
        if info is None or robot.grasp is None or robot.grasp.body != info.body:
            return False, f"the hand does not hold {name}", {}
        pose, size = self.current_box(target)
        hand = robot.hand_pose()
        held = np.linalg.inv(hand) @ world.object_pose(obj)
        obj_half_h = info.size[2] / 2
        rim = robot.grasp.rim
        column = None
        if inside and not rim:
            # the grasp point over the object's bottom, as it is held
            now = world.object_pose(obj)
            column = (obj_half_h + float(hand[2, 3] - now[2, 3]),
                      self.column_offsets(info.size, now, hand[:3, 1]))
        spots = self._spots(info, pose, size, inside, column)
        if not spots:
            return False, f"no free spot {'in' if inside else 'on'} {where}", {}
        if rim and inside:
            spots = _spread(spots, RIM_SPOT_SPACING)
        tried, from_front = 0, False
        while spots:
            spot, floor = spots.pop(0)
            tried += 1
            if tried > 12:
                break
            if rim:
                front = self._front_normal(target) if inside else None
                z = floor + obj_half_h + RIM_DROP
                if front is None:
                    ok, message = self._put_down_by_rim(held, spot, z, None)
                else:
                    ok, message = self._put_down_by_rim_into(
                        held, info, spot, z, front, self._sill(target))
                if not ok:
                    continue
            else:
                goal_obj = world.object_pose(obj)
                goal_obj[:3, 3] = (spot[0], spot[1], floor + obj_half_h + 0.01)
                down = goal_obj @ np.linalg.inv(held)
                above = down.copy()
                above[2, 3] += PLACE_DROP
                ok, message, way_out = False, "", []
                if not from_front:
                    ok, message = self._reach_from_base(above, down, target)
                    if ok:
                        ok, message = robot.move_hand(above)
                    if not ok and inside and self._sill(target) is not None \
                            and self._front_normal(target) is not None:
                        # from here on from the front, the spots nearest its middle first
                        # (the forearm comes in through the opening, not past its side)
                        robot.carry()
                        from_front = True
                        spots.insert(0, (spot, floor))
                        spots.sort(key=lambda s: self._off_middle(s[0], pose))
                        continue
                else:
                    ok, message, way_out = self._in_from_front(
                        above, down, target, floor + 0.01 + PLACE_DROP)
                if not ok:
                    continue
                ok, message = robot.move_hand_linear(down)
                robot.release(steps=60)
                world.settle(max_steps=240)
                robot.move_hand_linear(above)
                for pose_out in way_out:
                    robot.move_hand_linear(pose_out)
                robot.tuck()
            final = world.object_pose(obj)
            local = (np.linalg.inv(pose) @ np.append(final[:3, 3], 1.0))[:3]
            if inside:
                within = bool(np.all(np.abs(local) <= size / 2 + 0.01))
            else:
                within = bool(final[2, 3] - obj_half_h >= pose[2, 3] + size[2] / 2 - 0.03)
            placed = f"{name} at ({final[0, 3]:.2f}, {final[1, 3]:.2f}, {final[2, 3]:.2f})"
            if not within:
                return False, f"{placed} is not {'in' if inside else 'on'} {where}", {}
            return True, f"put {placed} {'in' if inside else 'on'} {where}", {
                "position": final[:3, 3].tolist()}
        return False, f"no reachable free spot {'in' if inside else 'on'} {where}", {}

    @staticmethod
    def _off_middle(point: np.ndarray, pose: np.ndarray) -> tuple[float, float]:
        """How far ``point`` lies from the middle of the front of the box at ``pose``:
        sideways, then in from the front (its -x face)."""
        local = (np.linalg.inv(pose) @ np.append(point, 1.0))[:3]
        return round(abs(float(local[1])), 2), float(local[0])

    def _in_from_front(self, above: np.ndarray, down: np.ndarray, container: URIRef,
                       bottom: float) -> tuple[bool, str, list[np.ndarray]]:
        """Bring the held object over its spot in ``container`` from the front: the hand
        high out in front of the spot, down there, then level in (a dishwasher or an oven
        under the counter, its door let down: an arm swinging straight down into it from
        the carrying pose strikes the counter's edge), its bottom (at height ``bottom``
        with the hand at ``above``) over the let-down door, then down over the spot.
        Also the way back out, in order."""
        robot = self.robot
        front = self._front_normal(container)
        if front is None:
            return False, "no front to come in from", []
        level = above.copy()
        sill = self._sill(container)
        if sill is not None:
            level[2, 3] += max(0.0, sill + SILL_CLEARANCE - bottom)
        out_low = level.copy()
        out_low[:3, 3] += front * RIM_OUT
        out_high = out_low.copy()
        out_high[2, 3] = max(out_low[2, 3], robot.lift + WORK_HEIGHT)
        ok, message = self._reach_from_base(above, down, container,
                                            through=(out_low, out_high, level))
        if ok:
            ok, message = robot.move_hand(out_high)
        for pose in (out_low, level, above):
            if ok:
                ok, message = robot.move_hand_linear(pose)
        if not ok:
            robot.carry()
        return ok, message, [level, out_low, out_high]

    def _sill(self, container: URIRef) -> float | None:
        """The height (metres) of the top of ``container``'s door where it lies let down
        in front of it (a dishwasher's, an oven's), None when it has no such door."""
        art = self.world.articulation_of(container)
        if art is None or art.kind != HINGED:
            return None
        low, high = self.world.aabb(LinkRef(art.body, art.joint))
        return float(high[2]) if high[2] - low[2] < LET_DOWN_HEIGHT else None

    def _put_down_by_rim(self, held: np.ndarray, spot: np.ndarray, z: float,
                         front: np.ndarray | None) -> tuple[bool, str]:
        """Put an object held by its rim down level at ``spot``, its centre at height
        ``z`` (:meth:`_reach_rim_put_down`): the hand over the spot, into a container
        with its ``front`` (outward normal) first over a point ``RIM_OUT`` out in front
        of the spot, high (an arm swinging straight down into a dishwasher from the
        carrying pose struck the edge of the counter over it), down there and level in;
        then down, let go, back out from under the rim and up; False when the hand did
        not get over the spot."""
        robot, world = self.robot, self.world
        ok, message, down, away = self._reach_rim_put_down(held, spot, z)
        if not ok:
            return False, message
        above = down.copy()
        above[2, 3] += RIM_ABOVE
        if front is None:
            ok, message = robot.move_hand(above)
        else:
            out_low = above.copy()
            out_low[:3, 3] += front * RIM_OUT
            out_high = out_low.copy()
            out_high[2, 3] = max(out_low[2, 3], robot.lift + WORK_HEIGHT)
            ok, message = robot.move_hand(out_high)
            if ok:
                ok, message = robot.move_hand_linear(out_low)
            if ok:
                ok, message = robot.move_hand_linear(above)
        if not ok:
            robot.tuck()
            return False, message
        robot.move_hand_linear(down)
        robot.release(steps=60)
        world.settle(max_steps=240)
        back = down.copy()  # the lower finger out from under the rim first
        back[:3, 3] += away * RIM_BACK + (0.0, 0.0, 0.02)
        robot.move_hand_linear(back)
        robot.tuck()
        return True, ""

    def _reach_rim_put_down(self, held: np.ndarray, spot: np.ndarray, z: float
                            ) -> tuple[bool, str, np.ndarray, np.ndarray]:
        """For an object held by its rim (``held``: its pose in the hand's frame), drive to
        a stance from which the hand puts it down level, its centre at ``spot`` and height
        ``z``: the hand on the robot's side of it first, then turned round the spot by
        up to 90 degrees either way (an open dishwasher door lies between the robot and
        the dishwasher: the hand comes in from beside the door, the base driving round
        the table there if need be). Also the hand's pose there and the horizontal
        direction from the spot to the hand."""
        robot = self.robot
        to_robot = math.atan2(robot.y - spot[1], robot.x - spot[0])
        centre = np.array([spot[0], spot[1], z])
        message = "no stance puts it down"
        down, away = np.eye(4), np.zeros(3)
        for turn in (0, 30, -30, 60, -60, 90, -90):
            angle = to_robot + math.radians(turn)
            away = np.array([math.cos(angle), math.sin(angle), 0.0])
            down = np.eye(4)
            down[:3, :3] = rim_rotation(away)
            down[:3, 3] = centre - down[:3, :3] @ held[:3, 3]
            above = down.copy()
            above[2, 3] += RIM_ABOVE
            ok, message = self._reach_from_base(above, down, directions=[away],
                                                limit=RIM_DRIVE_LIMIT)
            if ok:
                return True, message, down, away
        return False, message, down, away

    def _put_down_by_rim_into(self, held: np.ndarray, info, spot: np.ndarray,  # noqa: ANN001
                              z: float, front: np.ndarray, sill: float | None
                              ) -> tuple[bool, str]:
        """Put an object held by its rim (``held``: its pose in the hand's frame) down into
        a container whose front has the outward normal ``front``, its centre at ``spot``
        and, held level, at height ``z``: the first way of putting it down
        (:meth:`_rim_releases`) with a stance from which the whole way in is in reach and
        clear (:meth:`_clear_way`), checked before the base drives; along that way, let
        go, then the hand back from under the rim and out the way it came."""
        robot, world = self.robot, self.world
        message = "no stance puts it down"
        for down, away in self._rim_releases(held, info, spot, z, front, sill):
            way = self._rim_way_in(down, held, info, front, sill)
            stances = self._stances(way[-2], down, None, RIM_STANCES, through=way[:-2],
                                    limit=RIM_DRIVE_LIMIT)
            for x, y, yaw in stances:
                lift = float(np.clip(down[2, 3] - 0.05, *LIFT_RANGE))
                path = self._clear_way(way, robot.arm_base_pose(x, y, yaw, lift))
                if path is None:
                    message = "no stance has the way in clear"
                    continue
                robot.carry()
                ok, message, _ = self._drive_to(x, y, yaw, lift, RIM_DRIVE_LIMIT)
                if not ok:
                    continue
                robot.follow_joints(path)
                error = float(np.linalg.norm(robot.hand_pose()[:3, 3] - down[:3, 3]))
                if error > 0.03:
                    self._rim_way_out(way, away, robot.hand_pose())
                    return False, f"hand stopped {error:.3f} m from where it lets go"
                robot.release(steps=60)
                world.settle(max_steps=240)
                self._rim_way_out(way, away, down)
                return True, ""
        return False, message

    def _rim_releases(self, held: np.ndarray, info, spot: np.ndarray, z: float,  # noqa: ANN001
                      front: np.ndarray, sill: float | None = None
                      ) -> Iterator[tuple[np.ndarray, np.ndarray]]:
        """The hand's poses letting go of an object held by its rim over ``spot`` in a
        container, with the horizontal direction from the spot to the hand: tilted by
        each of ``RIM_TILTS`` (level first, its centre at height ``z``) or, over a
        let-down door whose top is at height ``sill``, by each of :func:`sill_tilts`; the
        hand on the side of the container's ``front`` and turned round the spot by up to
        90 degrees either way."""
        facing = math.atan2(front[1], front[0])
        half = max(info.size[0], info.size[1]) / 2
        tilts = RIM_TILTS if sill is None else sill_tilts(half, z, sill)
        for tilt in tilts:
            for turn in (0, 30, -30, 60, -60, 90, -90):
                angle = facing + math.radians(turn)
                away = np.array([math.cos(angle), math.sin(angle), 0.0])
                down = np.eye(4)
                down[:3, :3] = rotation_about(np.cross((0.0, 0.0, 1.0), away), -tilt) \
                    @ rim_rotation(away)
                centre = np.array([spot[0], spot[1], z + half * math.sin(tilt)])
                down[:3, 3] = centre - down[:3, :3] @ held[:3, 3]
                yield down, away

    def _rim_way_in(self, down: np.ndarray, held: np.ndarray, info, front: np.ndarray,  # noqa: ANN001
                    sill: float | None) -> list[np.ndarray]:
        """The hand's poses putting an object held by its rim down at ``down`` in a
        container: high out in front of it, down there, level in over the let-down door
        (``sill``: its top) with the object's lowest corner clear of it, down over the
        spot and onto it."""
        above = down.copy()
        above[2, 3] += RIM_ABOVE
        level = above.copy()
        if sill is not None:
            level[2, 3] += max(0.0, sill + SILL_CLEARANCE - _lowest(above @ held, info.size))
        out_low = level.copy()
        out_low[:3, 3] += front * RIM_OUT
        out_high = out_low.copy()
        lift = float(np.clip(down[2, 3] - 0.05, *LIFT_RANGE))
        out_high[2, 3] = max(out_low[2, 3], lift + WORK_HEIGHT)
        return [out_high, out_low, level, above, down]

    def _clear_way(self, way: Sequence[np.ndarray], arm_base: np.ndarray
                   ) -> list[list[float]] | None:
        """Joints bringing the hand from the carrying pose to ``way[0]`` and then in straight
        lines through the rest of ``way``, the arm's base at ``arm_base``, on one branch of
        the arm, with the arm and what it holds ``RIM_CLEARANCE`` clear of furniture and of
        other objects all the way (the swing from the carrying pose sampled as the motors
        turn); None when there are none. The swing is checked before the lines are
        solved: it is what strikes most often (the counter over a dishwasher)."""
        robot = self.robot
        carrying = list(TUCKED)
        carrying[6] = robot.joint_positions()[6]
        q = robot.ik(way[0], seed=carrying, arm_base=arm_base)
        if q is None:
            return None
        held = robot.held_body()
        bodies = list(self.world.furniture) + [o.body for o in self.world.objects.values()
                                               if o.body != held]
        if robot.path_touches(robot.swing(q, carrying), bodies, arm_base, RIM_CLEARANCE):
            return None
        path = [q]
        for start, end in zip(way, way[1:], strict=False):
            n = max(1, math.ceil(float(np.linalg.norm(end[:3, 3] - start[:3, 3])) / RIM_LINE_STEP))
            for k in range(1, n + 1):
                target = end.copy()
                target[:3, 3] = start[:3, 3] + (end[:3, 3] - start[:3, 3]) * k / n
                q = robot.ik(target, seed=path[-1], arm_base=arm_base, max_jump=LINE_JUMP)
                if q is None:
                    return None
                path.append(q)
        if robot.path_touches(path, bodies, arm_base, RIM_CLEARANCE):
            return None
        return path

    def _rim_way_out(self, way: Sequence[np.ndarray], away: np.ndarray, hand: np.ndarray
                     ) -> None:
        """Take the hand, let go of what it held by its rim or stopped on the ``way`` in,
        back from under the rim (along ``away``), up to where it came in level and out
        the way it came; then fold the arm."""
        robot = self.robot
        back = hand.copy()
        back[:3, 3] += away * RIM_BACK + (0.0, 0.0, 0.02)
        robot.move_hand_linear(back)
        up = back.copy()
        up[2, 3] = max(back[2, 3], way[2][2, 3])
        robot.move_hand_linear(up)
        for pose in (way[1], way[0]):
            robot.move_hand_linear(pose)
        robot.tuck()

    def _front_normal(self, container: URIRef) -> np.ndarray | None:
        """The horizontal outward normal of ``container``'s front (its box's -x), or None
        when its box has none."""
        box = relations_of(self.kb).box(container)
        if box is None:
            return None
        n = box.rotation @ np.array([-1.0, 0.0, 0.0])
        if abs(n[2]) > 0.9:
            return None
        return np.array([n[0], n[1], 0.0]) / np.linalg.norm(n[:2])

    def _spots(self, info, pose: np.ndarray, size: np.ndarray,  # noqa: ANN001
               inside: bool, column: tuple[float, list[np.ndarray]] | None = None
               ) -> list[tuple[np.ndarray, float]]:
        """Free put-down points (x, y) with the height of what they stand on, best first.

        ``column``: for an object put down into the container from above, the height of
        the grasp point over the object's bottom and :meth:`column_offsets`; then a spot
        is free only when no furniture over the container's top stands in the way down of
        the hand and the object (:meth:`_covered`)."""
        world = self.world
        radius = float(np.hypot(info.size[0], info.size[1])) / 2 + 0.03
        if rim_graspable(info.size):
            # put down by its rim, its sides line up with the hand's approach from the
            # robot's side: not a circle round its corners (a plate fits a dishwasher
            # beside a cup)
            radius = max(info.size[0], info.size[1]) / 2 + 0.02
        half = size / 2
        xs = np.arange(-half[0] + radius, half[0] - radius + 1e-9, 0.04)
        ys = np.arange(-half[1] + radius, half[1] - radius + 1e-9, 0.04)
        if len(xs) == 0 or len(ys) == 0:
            return []
        top_z = pose[2, 3] + half[2]
        spots = []
        for lx in xs:
            for ly in ys:
                point = pose[:3, :3] @ np.array([lx, ly, 0.0]) + pose[:3, 3]
                # into a container, from just under its top (a refrigerator's or a
                # cupboard's top panel, a counter top above a drawer); onto a surface, from
                # above it
                start = [point[0], point[1], top_z - INSIDE_RAY_START if inside else top_z + 0.6]
                end = [point[0], point[1], pose[2, 3] - half[2] - 0.01]
                hit = p.rayTest(start, end, collisionFilterMask=FURNITURE_GROUP | OBJECT_GROUP,
                                physicsClientId=world.client)[0]
                if hit[0] < 0 or hit[0] == info.body:
                    continue
                floor = float(hit[3][2])
                if hit[0] not in world.furniture:
                    continue  # another object
                if inside and floor > top_z - info.size[2] * 0.5:
                    continue  # covered (a counter top above a drawer) or not the floor
                if column is not None and self._covered(
                        point, top_z, floor + 0.01 + column[0] + PLACE_DROP + HAND_TOP,
                        column[1]):
                    continue
                if not inside and floor < top_z - 0.02:
                    continue
                if self._crowded(point, floor, info, radius):
                    continue
                spots.append((point, floor, lx, ly))
        robot_xy = np.array([self.robot.x, self.robot.y])
        spots.sort(key=lambda s: (float(np.linalg.norm(s[0][:2] - robot_xy)),
                                  abs(s[3])))
        return [(s[0], s[1]) for s in spots]

    @staticmethod
    def column_offsets(size: Sequence[float], pose: np.ndarray, finger_axis: np.ndarray
                       ) -> list[np.ndarray]:
        """Horizontal offsets from an object's centre of what comes down with it onto a
        spot, held from above: the object's footprint corners (``pose``'s axes, ``size``)
        and the hand's middle, its ends along ``finger_axis`` and its sides across it."""
        along = np.array([finger_axis[0], finger_axis[1], 0.0])
        along = along / np.linalg.norm(along) if np.linalg.norm(along) > 1e-6 else \
            np.array([1.0, 0.0, 0.0])
        across = np.array([-along[1], along[0], 0.0])
        ax = np.array([pose[0, 0], pose[1, 0], 0.0]) * size[0] / 2
        ay = np.array([pose[0, 1], pose[1, 1], 0.0]) * size[1] / 2
        return [np.zeros(3), HAND_HALF_LENGTH * along, -HAND_HALF_LENGTH * along,
                HAND_HALF_THICKNESS * across, -HAND_HALF_THICKNESS * across,
                ax + ay, ax - ay, -ax + ay, -ax - ay]

    def _covered(self, point: np.ndarray, top_z: float, column_top: float,
                 offsets: Sequence[np.ndarray]) -> bool:
        """Whether furniture stands over a container's top (at height ``top_z``) in the
        column the hand and what it holds sweep coming down onto ``point`` from above, up
        to ``column_top``: rays down from there at ``point`` + each of ``offsets``
        (:meth:`column_offsets`), each stopping just over the top (the container's own
        walls end there)."""
        if column_top <= top_z:
            return False
        starts = [[float(point[0] + o[0]), float(point[1] + o[1]), column_top] for o in offsets]
        ends = [[x, y, top_z + 0.005] for x, y, _ in starts]
        hits = p.rayTestBatch(starts, ends, collisionFilterMask=FURNITURE_GROUP,
                              physicsClientId=self.world.client)
        return any(hit[0] >= 0 and hit[0] in self.world.furniture for hit in hits)

    def _crowded(self, point: np.ndarray, floor: float, info, radius: float) -> bool:  # noqa: ANN001
        for other in self.world.objects.values():
            if other.body == info.body:
                continue
            low, high = p.getAABB(other.body, physicsClientId=self.world.client)
            if (low[0] - radius < point[0] < high[0] + radius
                    and low[1] - radius < point[1] < high[1] + radius
                    and low[2] < floor + info.size[2] and high[2] > floor):
                return True
        return False

    # ------------------------------------------------------------------- detect
    def detect(self, obj: URIRef, width: int = 160, height: int = 120,
               min_pixels: int = 4) -> ActionResult:
        """Look at where ``obj`` should be; success when it shows in the segmentation mask."""
        def body() -> tuple[bool, str, dict]:
            name = local_name(str(obj))
            info = self.world.objects.get(obj)
            expected = self._expected_position(obj)
            if expected is None:
                return False, f"no idea where to look for {name}", {"visible": False}
            seg, _, _ = self._look(expected, width, height)
            pixels = 0 if info is None else int(np.count_nonzero(seg == info.body))
            visible = pixels >= min_pixels
            message = (f"{name} {'seen' if visible else 'not seen'} ({pixels} pixels) looking "
                       f"at ({expected[0]:.2f}, {expected[1]:.2f}, {expected[2]:.2f})")
            return visible, message, {"visible": visible, "pixels": pixels}
        return self._run("detect", (obj,), body)

    def locate(self, obj: URIRef, look_at: Sequence[float] | None = None, width: int = 240,
               height: int = 180, min_pixels: int = 6) -> ActionResult:
        """Look at ``look_at`` (default: where the KB has ``obj``) and, when ``obj`` shows
        in the segmentation mask, estimate where its box centre is from the depth image.

        The estimate: the mask pixels back-projected through the depth buffer give
        points on the object's visible surface; its top is their highest point, its
        centre half its KB height below that, and horizontally the points' centroid
        pushed away from the camera by a quarter of its width (the visible side is
        the near one). ``data`` holds ``visible``, ``pixels`` and ``position``.
        """
        def body() -> tuple[bool, str, dict]:
            name = local_name(str(obj))
            info = self.world.objects.get(obj)
            target = (np.asarray(look_at, dtype=float) if look_at is not None
                      else self._expected_position(obj))
            if target is None:
                return False, f"no idea where to look for {name}", {"visible": False}
            seg, depth, (view, proj, eye) = self._look(target, width, height, depth=True)
            mask = np.zeros_like(seg, dtype=bool) if info is None else seg == info.body
            pixels = int(np.count_nonzero(mask))
            where = f"looking at ({target[0]:.2f}, {target[1]:.2f}, {target[2]:.2f})"
            if info is None or pixels < min_pixels:
                return False, f"{name} not seen ({pixels} pixels) {where}", {
                    "visible": False, "pixels": pixels,
                    "blocked": not self.in_view(eye, target)}
            assert depth is not None
            position = _estimate(info, mask, depth, view, proj, eye)
            return True, (f"{name} seen ({pixels} pixels) {where}, at about "
                          f"({position[0]:.2f}, {position[1]:.2f}, {position[2]:.2f})"), {
                "visible": True, "pixels": pixels, "position": position.tolist()}
        return self._run("locate", (obj,), body)

    def look(self, look_at: Sequence[float], width: int = 240, height: int = 180,
             min_pixels: int = 6, above: float = CAMERA_ABOVE) -> ActionResult:
        """Look at the point ``look_at`` and report every movable object that shows in the
        segmentation mask with at least ``min_pixels`` pixels, each with the centre
        estimated as :meth:`locate` does. ``data["seen"]`` maps each object's IRI (text)
        to ``pixels`` and ``position``; ``data["blocked"]`` says whether furniture stands
        between the camera and the point itself. ``above``: the lift raises the camera at
        least this far above the point (to look over a drawer's front into it). Where
        the objects are in the simulation is never consulted: only the image."""
        def body() -> tuple[bool, str, dict]:
            target = np.asarray(look_at, dtype=float)
            seg, depth, (view, proj, eye) = self._look(target, width, height, depth=True,
                                                       above=above)
            assert depth is not None
            seen = self._seen(seg, depth, view, proj, eye, min_pixels)
            names = ", ".join(local_name(k) for k in sorted(seen)) or "no object"
            blocked = not self.in_view(eye, target)
            return True, (f"looking at ({target[0]:.2f}, {target[1]:.2f}, {target[2]:.2f}): "
                          f"{names}" + ("; the view is blocked" if blocked else "")), {
                "seen": seen, "blocked": blocked, "eye": [float(v) for v in eye]}
        return self._run("look", tuple(f"{v:.2f}" for v in look_at), body)

    def look_down(self, look_at: Sequence[float], height: float,
                  container: URIRef | None = None, width: int = 240, height_px: int = 180,
                  min_pixels: int = 6) -> ActionResult:
        """Look straight down on ``look_at`` with the camera in the hand, held palm down at
        ``height`` above the floor (into a deep, narrow container the mast camera sees
        only the walls of). Reports what :meth:`look` reports; fails when the arm cannot
        hold the hand there (tried right above the point, then up to 0.3 m nearer the
        robot, the camera's wide view still taking the point in; then again with the
        base driven as near as the free floor lets it), and without moving when other
        furniture than ``container`` stands over the point or within ``HAND_CLEARANCE``
        of the hand's place (a drawer under other drawers: the arm would push them in)."""
        def body() -> tuple[bool, str, dict]:
            robot = self.robot
            if robot.grasp is not None:
                return False, "the hand holds something", {}
            target = np.asarray(look_at, dtype=float)
            over = p.rayTest([float(target[0]), float(target[1]), float(height)],
                             target.tolist(), collisionFilterMask=FURNITURE_GROUP,
                             physicsClientId=self.world.client)[0]
            own = set()
            if container is not None:
                art = self.world.articulation_of(container)
                own = {art.body} if art is not None else set()
                if container in self.world.bodies:
                    own.add(self.world.bodies[container].body)
            low = [target[0] - HAND_CLEARANCE, target[1] - HAND_CLEARANCE, target[2]]
            high = [target[0] + HAND_CLEARANCE, target[1] + HAND_CLEARANCE, height + 0.1]
            near = {body for body, _ in p.getOverlappingObjects(
                low, high, physicsClientId=self.world.client) or []}
            crowded = (near & set(self.world.furniture)) - own
            if (over[0] >= 0 and over[0] not in own) or crowded:
                return False, (f"furniture over or beside ({target[0]:.2f}, {target[1]:.2f}, "
                               f"{target[2]:.2f}) keeps the hand from looking down on it"), {
                    "seen": {}}
            heading = np.array([math.cos(robot.yaw), math.sin(robot.yaw), 0.0])
            rotation = gripper_rotation((0, 0, -1), (-heading[1], heading[0], 0.0))
            lift = float(np.clip(height - WORK_HEIGHT - 0.2, *LIFT_RANGE))
            if robot.lift < lift:
                robot.drive([], lift=lift)
            toward = np.array([robot.x, robot.y, 0.0]) - np.append(target[:2], 0.0)
            toward = toward / max(float(np.linalg.norm(toward)), 1e-9)
            backs = (0.0, 0.1, 0.2, 0.3)
            for closer, back in [(False, b) for b in backs] + [(True, b) for b in backs]:
                if closer and back == 0.0:  # drive up as near as the floor lets it
                    x, y = target[:2] + toward[:2] * (REACH + ARM_FORWARD)
                    grid = self.grid()
                    if grid.clearance_at(float(x), float(y)) < FOOTPRINT_RADIUS + \
                            grid.resolution:
                        x, y = self._nearest_free(grid, float(x), float(y))
                    if math.hypot(x - robot.x, y - robot.y) < 0.05:
                        break
                    robot.tuck()
                    ok, _, _ = self._drive_to(float(x), float(y), robot.yaw, lift)
                    if not ok:
                        break
                hand = np.eye(4)
                hand[:3, :3] = rotation
                hand[:3, 3] = (target[0] + back * toward[0], target[1] + back * toward[1],
                               height)
                if robot.ik(hand) is None:
                    continue
                ok, message = robot.move_hand(hand)
                if not ok:
                    continue
                eye = robot.hand_pose()[:3, 3]
                seg, depth, (view, proj, eye) = self._look(
                    np.array([eye[0], eye[1], target[2]]), width, height_px, depth=True,
                    eye=eye)
                robot.tuck()
                assert depth is not None
                seen = self._seen(seg, depth, view, proj, eye, min_pixels)
                names = ", ".join(local_name(k) for k in sorted(seen)) or "no object"
                return True, (f"looking down from the hand at ({eye[0]:.2f}, {eye[1]:.2f}, "
                              f"{eye[2]:.2f}): {names}"), {
                    "seen": seen, "eye": [float(v) for v in eye]}
            robot.tuck()
            return False, (f"the hand cannot be held {height:.2f} m high above "
                           f"({target[0]:.2f}, {target[1]:.2f})"), {"seen": {}}
        return self._run("look_down", tuple(f"{v:.2f}" for v in look_at), body)

    def view_stance(self, point: Sequence[float]) -> tuple[float, float, float] | None:
        """A base pose (x, y, yaw) from which the mast camera sees ``point`` with no
        furniture in the line of sight (as the furniture stands now: an opened door
        beside the robot hides the inside of its cupboard from where the opening left
        the base), or None. Tried on rings round the point, nearest the robot first;
        of the first few the base can drive to, the one with the shortest drive."""
        robot = self.robot
        target = np.asarray(point, dtype=float)
        grid = self.grid()
        floor = room_floor(self.world)
        inner = None if floor is None else floor.buffer(-INSIDE_WALLS)
        if inner is not None and inner.is_empty:
            inner = None
        lift = float(np.clip(max(robot.lift, target[2] + CAMERA_ABOVE - CAMERA_MAST),
                             *LIFT_RANGE))
        candidates = []
        for distance in VIEW_DISTANCES:
            for k in range(VIEW_DIRECTIONS):
                angle = 2 * math.pi * k / VIEW_DIRECTIONS
                x = float(target[0] + distance * math.cos(angle))
                y = float(target[1] + distance * math.sin(angle))
                candidates.append((math.hypot(x - robot.x, y - robot.y), x, y))
        candidates.sort()
        found: list[tuple[float, float, float, float]] = []
        for _, x, y in candidates:
            if grid.clearance_at(x, y) < TURN_CLEARANCE:
                continue
            if inner is not None and not inner.contains(shapely.Point(x, y)):
                continue
            yaw = math.atan2(target[1] - y, target[0] - x)
            if not self.in_view((x, y, lift + CAMERA_MAST), target):
                continue
            if math.hypot(x - robot.x, y - robot.y) < 0.05:
                return x, y, yaw
            path = plan_path(grid, (robot.x, robot.y), (x, y))
            if path is None:
                continue
            found.append((path_length(path), x, y, yaw))
            if len(found) >= VIEW_CANDIDATES:
                break
        if not found:
            return None
        _, x, y, yaw = min(found)
        return x, y, yaw

    def in_view(self, eye: Sequence[float], point: Sequence[float], margin: float = 0.05
                ) -> bool:
        """Whether no furniture stands between a camera at ``eye`` and ``point`` (up to
        ``margin`` short of it): the geometry of the furniture as it is now."""
        a, b = np.asarray(eye, dtype=float), np.asarray(point, dtype=float)
        length = float(np.linalg.norm(b - a))
        hit = p.rayTest(a.tolist(), b.tolist(), collisionFilterMask=FURNITURE_GROUP,
                        physicsClientId=self.world.client)[0]
        return hit[0] < 0 or hit[2] * length >= length - margin

    @staticmethod
    def in_frame(eye: Sequence[float], target: Sequence[float], point: Sequence[float],
                 up: Sequence[float] = (0.0, 0.0, 1.0), width: int = 240, height: int = 180,
                 border: float = 0.1) -> bool:
        """Whether ``point`` projects into the image of a camera at ``eye`` looking at
        ``target`` (the view and projection matrices :meth:`_look` renders with), at
        least ``border`` (a share of the half-width and half-height) inside its edges
        and between the near and far planes."""
        view = p.computeViewMatrix([float(v) for v in eye], [float(v) for v in target],
                                   [float(v) for v in up])
        proj = p.computeProjectionMatrixFOV(CAMERA_FOV, width / height, CAMERA_NEAR,
                                            CAMERA_FAR)
        # pybullet's matrices are column-major lists
        matrix = np.asarray(proj).reshape(4, 4).T @ np.asarray(view).reshape(4, 4).T
        clip = matrix @ np.append(np.asarray(point, dtype=float), 1.0)
        if clip[3] <= 1e-9:  # behind the camera
            return False
        ndc = clip[:3] / clip[3]
        edge = 1.0 - border
        return bool(abs(ndc[0]) <= edge and abs(ndc[1]) <= edge and -1.0 <= ndc[2] <= 1.0)

    def _seen(self, seg: np.ndarray, depth: np.ndarray, view: Sequence[float],
              proj: Sequence[float], eye: np.ndarray, min_pixels: int) -> dict[str, dict]:
        """Every movable object in a segmentation mask with its estimated centre."""
        ids, counts = np.unique(seg, return_counts=True)
        by_body = {info.body: info for info in self.world.objects.values()}
        seen = {}
        for body_id, count in zip(ids.tolist(), counts.tolist(), strict=True):
            info = by_body.get(int(body_id))
            if info is None or count < min_pixels:
                continue
            position = _estimate(info, seg == body_id, depth, view, proj, eye)
            seen[str(info.iri)] = {"pixels": int(count),
                                   "position": [round(float(v), 4) for v in position]}
        return seen

    def _look(self, target: np.ndarray, width: int, height: int, depth: bool = False,
              above: float = CAMERA_ABOVE, eye: np.ndarray | None = None
              ) -> tuple[np.ndarray, np.ndarray | None, tuple]:
        """A camera image from the robot's mast (or from ``eye``, the hand's camera)
        towards ``target``: the segmentation mask (body ids), the depth buffer when
        asked, and (view, projection, eye)."""
        world, robot = self.world, self.robot
        up = [0, 0, 1]
        if eye is None:
            if robot.grasp is None:
                robot.tuck()
            # the camera rides on the lift: raise it to look down on the target (after
            # working at a low drawer it would look at a counter top from below its edge)
            wanted = float(target[2]) + above - CAMERA_MAST
            if robot.lift < wanted and robot.lift < LIFT_RANGE[1]:
                robot.drive([], lift=min(wanted, LIFT_RANGE[1]))
            eye = robot.arm_base_pose()[:3, 3] + np.array([0.0, 0.0, CAMERA_MAST])
            eye[:2] = np.array([robot.x, robot.y])
        else:  # looking straight down: the image's up is the robot's heading
            up = [math.cos(robot.yaw), math.sin(robot.yaw), 0.0]
        view = p.computeViewMatrix([float(v) for v in eye], [float(v) for v in target], up)
        proj = p.computeProjectionMatrixFOV(CAMERA_FOV, width / height, CAMERA_NEAR,
                                            CAMERA_FAR)
        robot_bodies = (robot.arm, robot.chassis, robot.column)
        for body_id in robot_bodies:  # the camera sits on the robot: do not see it
            for link in range(-1, p.getNumJoints(body_id, physicsClientId=world.client)):
                p.changeVisualShape(body_id, link, rgbaColor=(0, 0, 0, 0),
                                    physicsClientId=world.client)
        try:
            _, _, _, depth_buffer, seg = p.getCameraImage(width, height, view, proj,
                                                          renderer=p.ER_TINY_RENDERER,
                                                          physicsClientId=world.client)
        finally:
            for body_id in robot_bodies:
                for link in range(-1, p.getNumJoints(body_id, physicsClientId=world.client)):
                    p.changeVisualShape(body_id, link, rgbaColor=(0.7, 0.7, 0.75, 1),
                                        physicsClientId=world.client)
        world.step(int(0.2 / 0.0041666))  # the time a camera frame takes
        mask = np.asarray(seg).reshape(height, width)
        buffer = np.asarray(depth_buffer, dtype=float).reshape(height, width) if depth else None
        return mask, buffer, (view, proj, eye)

    def _expected_position(self, obj: URIRef) -> np.ndarray | None:
        pose = self.kb.pose(obj)
        if pose is not None:
            return pose[:3, 3].copy()
        info = self.world.objects.get(obj)
        return None if info is None else self.world.object_pose(obj)[:3, 3]


def _spread(spots: list[tuple[np.ndarray, float]], spacing: float
            ) -> list[tuple[np.ndarray, float]]:
    """``spots`` in their order, leaving out each within ``spacing`` (metres,
    horizontally) of one kept before it."""
    kept: list[tuple[np.ndarray, float]] = []
    for spot in spots:
        if all(np.linalg.norm(spot[0][:2] - other[0][:2]) >= spacing for other in kept):
            kept.append(spot)
    return kept


def _lowest(pose: np.ndarray, size: Sequence[float]) -> float:
    """The height of the lowest corner of a box of ``size`` at ``pose``."""
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    return float(np.min((pose[:3, :3] @ (corners * np.asarray(size) / 2).T)[2]) + pose[2, 3])


def sill_tilts(half: float, z: float, sill: float) -> list[float]:
    """The tilts (radians, far rim down) to try putting down an object held by its rim,
    ``half`` (metres) from its centre to its rim and its centre at height ``z`` were it
    level, over a let-down door whose top is at height ``sill``: the one with its near
    rim level with the door's top (raised ``2 * half * sin(tilt)`` over the far rim,
    which stays at ``z``), then the others ``RIM_TILT_OFFSETS`` from it, within 0 and
    ``RIM_TILT_MAX``."""
    rise = float(np.clip((sill - z) / (2 * half), 0.0, 1.0))
    door = min(math.asin(rise), RIM_TILT_MAX)
    tilts = [door + offset for offset in RIM_TILT_OFFSETS]
    return [t for t in tilts if 0.0 <= t <= RIM_TILT_MAX]


def rim_rotation(outward: np.ndarray) -> np.ndarray:
    """The hand's orientation for a grasp by the rim of a flat object lying level, from
    outside its rim along ``outward`` (horizontal): the approach pitched ``RIM_PITCH``
    down from level towards the object, the fingers closing across its thickness."""
    c, s = math.cos(RIM_PITCH), math.sin(RIM_PITCH)
    up = np.array([0.0, 0.0, 1.0])
    approach = -outward * c - up * s
    finger_axis = -outward * s + up * c
    return gripper_rotation(approach, finger_axis)


def _estimate(info, mask: np.ndarray, depth: np.ndarray, view: Sequence[float],  # noqa: ANN001
              proj: Sequence[float], eye: np.ndarray) -> np.ndarray:
    """An object's box centre from its mask pixels (see :meth:`Primitives.locate`)."""
    points = _back_project(mask, depth, view, proj)
    top = float(points[:, 2].max())
    centre = points[:, :2].mean(axis=0)
    away = centre - eye[:2]
    if np.linalg.norm(away) > 1e-6:
        centre = centre + away / np.linalg.norm(away) * min(info.size[:2]) / 4
    return np.array([centre[0], centre[1], top - info.size[2] / 2])


def _back_project(mask: np.ndarray, depth: np.ndarray, view: Sequence[float],
                  proj: Sequence[float]) -> np.ndarray:
    """World points (n x 3) of the masked pixels of a pybullet depth buffer."""
    height, width = mask.shape
    rows, cols = np.nonzero(mask)
    x = (2.0 * cols + 1.0) / width - 1.0
    y = 1.0 - (2.0 * rows + 1.0) / height
    z = 2.0 * depth[rows, cols] - 1.0
    clip = np.stack([x, y, z, np.ones_like(x)])
    # pybullet's matrices are column-major lists
    inverse = np.linalg.inv(np.asarray(proj).reshape(4, 4).T @ np.asarray(view).reshape(4, 4).T)
    world = inverse @ clip
    return (world[:3] / world[3]).T


class _Failure(Exception):
    """A primitive cannot go on; its message becomes the result's."""


def base_place(world: World, furniture: URIRef, delta: float = 0.75
               ) -> tuple[float, float, float]:
    """The base pose in front of ``furniture`` (``t_b = x + delta * n``), from the KB box."""
    box = relations_of(world.kb).box(furniture)
    if box is None:
        raise ValueError(f"{local_name(str(furniture))} has no box in the KB")
    pose = planar_pose(0, 0, 0)
    pose[:3, :3], pose[:3, 3] = box.rotation, box.center
    return base_pose_in_front(pose, 2 * box.half, delta)


__all__ = ["ActionResult", "Primitives", "base_place", "HINGED", "PRISMATIC"]
