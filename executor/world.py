"""The simulated world: a pybullet scene built from the KB, with a map back to it.

:class:`World` owns one pybullet physics client (``p.DIRECT`` by default, a GUI
for people) and remembers which simulated body, link and joint stands for which
KB individual, so that primitives can act on KB names and :mod:`state` can read
the simulation back into the KB.

:func:`build_from_kb` builds the scene from a KB's map (the demo home, a home
file, a KnowRob map with boxes):

* furniture without a joint is a static box of its real size at its box-centre
  pose; a container without a joint (a shelf) is a shell open at its front
  (local -x, see :mod:`homekb.kb.geometry`);
* a drawer (a container opened by a ``PrismaticJoint``) is a fixed base and one
  prismatic link: an open-top tray of the container's box (the KB moves that box
  with the joint, so the tray is the volume that holds things), its front and its
  handle, sliding along the joint's direction within its limits;
* a hinged container (refrigerator, dishwasher, cupboard, oven) is a shell open
  at its front and a revolute door link (its front and handle) turning about the
  joint's axis through the joint's pose, within its limits;
* everyday objects are dynamic boxes (cylinders for cups, bottles, cartons) of
  their KB size with their KB mass (KnowRob's ``massOfObject``) or else a
  plausible one (``OBJECT_DENSITY``, clipped).

Furniture does not collide with furniture (units stand flush against each
other); objects collide with everything; the robot collides with furniture and
objects but not the floor. Joints carry a little friction so that a drawer stays
where it is left. :mod:`homekb.executor.urdf_world` loads a URDF world instead.
"""

from __future__ import annotations

import contextlib
import math
import os
import sys
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field

import numpy as np
import pybullet as p
from rdflib import RDF, URIRef

from homekb.executor.transforms import from_pos_quat, to_pos_quat
from homekb.kb.articulation import HINGED, PRISMATIC, current_value, openings
from homekb.kb.computables import relations_of, subclasses
from homekb.kb.maps import environment_maps, map_root_objects
from homekb.kb.namespaces import KNOWROB, local_name
from homekb.kb.store import KnowledgeBase
from homekb.kb.verify import movable_objects

#: Collision groups (bit masks). Bit 1 is the group of ray tests (Bullet's default
#: filter), which every mask lets through and no body belongs to.
RAY_GROUP, FURNITURE_GROUP, OBJECT_GROUP, ROBOT_GROUP, FLOOR_GROUP = 1, 2, 4, 8, 16
_MASKS = {FURNITURE_GROUP: RAY_GROUP | OBJECT_GROUP | ROBOT_GROUP,
          OBJECT_GROUP: RAY_GROUP | FURNITURE_GROUP | OBJECT_GROUP | ROBOT_GROUP | FLOOR_GROUP,
          ROBOT_GROUP: RAY_GROUP | FURNITURE_GROUP | OBJECT_GROUP,
          FLOOR_GROUP: RAY_GROUP | OBJECT_GROUP}

#: Physics time step (seconds).
TIME_STEP = 1.0 / 240.0
#: Wall panels of shells and trays (metres); the KB's contents stand on a 2 cm floor.
PANEL = 0.02
#: kg per m^3 of an everyday object's box, and the clip of the resulting mass (kg).
OBJECT_DENSITY = 500.0
MASS_RANGE = (0.05, 2.0)
#: Mass of a drawer tray or door link (kg) and the friction force/torque of its joint.
MOVING_PART_MASS = 2.0
JOINT_FRICTION = {PRISMATIC: 4.0, HINGED: 1.0}
#: Class-name fragments of objects built as upright cylinders.
CYLINDER_WORDS = ("Cup", "Mug", "Glass", "Bottle", "Can", "Milk", "Yogurt", "Jar", "Carton")


@dataclass(frozen=True)
class LinkRef:
    """A simulated body and one of its links (-1: the base)."""

    body: int
    link: int = -1


@dataclass
class Articulation:
    """A simulated joint that opens something, with where its handle is.

    ``handle_local`` is the grasp point on the handle and ``bar_local`` the unit
    long axis of the handle bar, both in the moving link's frame. ``kind`` is
    ``'prismatic'`` or ``'hinged'`` (as in :mod:`homekb.kb.articulation`).
    """

    name: str
    body: int
    joint: int
    kind: str
    limits: tuple[float, float]
    handle_local: np.ndarray | None
    bar_local: np.ndarray | None
    container: URIRef | None = None
    joint_iri: URIRef | None = None
    front: URIRef | None = None
    handle: URIRef | None = None
    friction: float = 0.0


@dataclass
class ObjectInfo:
    """A movable object in the simulation."""

    iri: URIRef
    body: int
    size: tuple[float, float, float]
    shape: str
    mass: float


@contextlib.contextmanager
def quiet_stdout() -> Iterator[None]:
    """Silence C-level output on stdout (pybullet's URDF importer prints a lot)."""
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, ValueError, OSError):
        yield
        return
    sys.stdout.flush()
    saved = os.dup(fd)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, fd)
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, fd)
        os.close(devnull)
        os.close(saved)


class World:
    """One pybullet client and the map between KB individuals and simulated things."""

    def __init__(self, kb: KnowledgeBase, gui: bool = False) -> None:
        self.kb = kb
        with quiet_stdout():
            self.client = p.connect(p.GUI if gui else p.DIRECT)
        self.gui = gui
        p.setGravity(0, 0, -9.81, physicsClientId=self.client)
        p.setPhysicsEngineParameter(fixedTimeStep=TIME_STEP, numSolverIterations=80,
                                    physicsClientId=self.client)
        plane = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=self.client)
        self.floor = p.createMultiBody(0, plane, physicsClientId=self.client)
        self.set_group(LinkRef(self.floor), FLOOR_GROUP)
        self.steps = 0
        self.bodies: dict[URIRef, LinkRef] = {}
        self.boxes: dict[URIRef, tuple[np.ndarray, tuple[float, float, float]]] = {}
        self.articulations: dict[str, Articulation] = {}
        self.by_container: dict[URIRef, list[str]] = {}
        self.objects: dict[URIRef, ObjectInfo] = {}
        self.furniture: list[int] = []
        self.urdf_links: dict[str, LinkRef] = {}
        #: KB boxes rigidly attached to a simulated link: (link, box pose in the link frame, size)
        self.box_links: dict[URIRef, tuple[LinkRef, np.ndarray, tuple[float, float, float]]] = {}
        self.robot = None  # set by Robot

    # ------------------------------------------------------------ simulation
    @property
    def sim_time(self) -> float:
        """Simulated seconds since the world was built."""
        return self.steps * TIME_STEP

    def step(self, n: int = 1) -> None:
        """Advance the physics by ``n`` steps of ``TIME_STEP``."""
        for _ in range(n):
            p.stepSimulation(physicsClientId=self.client)
        self.steps += n

    def settle(self, max_steps: int = 480, speed: float = 0.01) -> int:
        """Step until every object moves slower than ``speed`` m/s (bounded); the steps taken."""
        for taken in range(1, max_steps + 1):
            self.step()
            if taken % 12 == 0 and all(
                    np.linalg.norm(p.getBaseVelocity(o.body, physicsClientId=self.client)[0])
                    < speed for o in self.objects.values()):
                return taken
        return max_steps

    def close(self) -> None:
        """Disconnect the physics client."""
        with contextlib.suppress(p.error):
            p.disconnect(physicsClientId=self.client)

    # --------------------------------------------------------------- lookups
    def link_pose(self, ref: LinkRef) -> np.ndarray:
        """The 4x4 world pose of a link's frame (a base: its frame, set at its centre)."""
        if ref.link < 0:
            pos, quat = p.getBasePositionAndOrientation(ref.body, physicsClientId=self.client)
        else:
            state = p.getLinkState(ref.body, ref.link, computeForwardKinematics=True,
                                   physicsClientId=self.client)
            pos, quat = state[4], state[5]
        return from_pos_quat(pos, quat)

    def object_pose(self, obj: URIRef) -> np.ndarray:
        """The world pose of a movable object's box centre."""
        return self.link_pose(LinkRef(self.objects[obj].body))

    def joint_value(self, articulation: Articulation) -> float:
        """The articulation's current joint value (metres or radians)."""
        return float(p.getJointState(articulation.body, articulation.joint,
                                     physicsClientId=self.client)[0])

    def set_joint_value(self, articulation: Articulation, value: float) -> None:
        """Put a joint at ``value`` directly (scene set-up and fault injection only)."""
        p.resetJointState(articulation.body, articulation.joint, value,
                          physicsClientId=self.client)

    def articulation_of(self, container: URIRef) -> Articulation | None:
        """The (first) articulation that opens ``container``, if the world has one."""
        names = self.by_container.get(container, [])
        return self.articulations[names[0]] if names else None

    def handle_world(self, articulation: Articulation) -> np.ndarray | None:
        """The handle's grasp point in the world, at the joint's current value."""
        if articulation.handle_local is None:
            return None
        pose = self.link_pose(LinkRef(articulation.body, articulation.joint))
        return pose[:3, :3] @ articulation.handle_local + pose[:3, 3]

    def aabb(self, ref: LinkRef) -> tuple[np.ndarray, np.ndarray]:
        """The axis-aligned bounds of a link's collision shapes."""
        low, high = p.getAABB(ref.body, ref.link, physicsClientId=self.client)
        return np.array(low), np.array(high)

    def set_group(self, ref: LinkRef, group: int) -> None:
        """Put a link into a collision group (see ``_MASKS``)."""
        p.setCollisionFilterGroupMask(ref.body, ref.link, group, _MASKS[group],
                                      physicsClientId=self.client)

    def set_joint_friction(self, articulation: Articulation, force: float) -> None:
        """A joint's friction: the force (N) or torque (N m) a motor at rest resists with."""
        articulation.friction = force
        p.setJointMotorControl2(articulation.body, articulation.joint, p.VELOCITY_CONTROL,
                                targetVelocity=0.0, force=force, physicsClientId=self.client)

    def name_of(self, body: int) -> str:
        """A readable name for a body (its KB individual, else pybullet's name)."""
        for iri, ref in self.bodies.items():
            if ref.body == body and ref.link < 0:
                return local_name(str(iri))
        for iri, info in self.objects.items():
            if info.body == body:
                return local_name(str(iri))
        return p.getBodyInfo(body, physicsClientId=self.client)[1].decode()

    # -------------------------------------------------------------- building
    def add_object(self, iri: URIRef, size: Sequence[float], pose: np.ndarray,
                   shape: str = "box", mass: float | None = None) -> ObjectInfo:
        """Add a dynamic object of ``size`` (depth, width, height) at ``pose`` (box centre)."""
        d, w, h = (float(v) for v in size)
        volume = d * w * h * (math.pi / 4 if shape == "cylinder" else 1.0)
        if mass is None:
            mass = float(np.clip(volume * OBJECT_DENSITY, *MASS_RANGE))
        if shape == "cylinder":
            radius = min(d, w) / 2
            col = p.createCollisionShape(p.GEOM_CYLINDER, radius=radius, height=h,
                                         physicsClientId=self.client)
            vis = p.createVisualShape(p.GEOM_CYLINDER, radius=radius, length=h,
                                      rgbaColor=(0.9, 0.5, 0.2, 1), physicsClientId=self.client)
        else:
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=(d / 2, w / 2, h / 2),
                                         physicsClientId=self.client)
            vis = p.createVisualShape(p.GEOM_BOX, halfExtents=(d / 2, w / 2, h / 2),
                                      rgbaColor=(0.2, 0.6, 0.9, 1), physicsClientId=self.client)
        pos, quat = to_pos_quat(pose)
        body = p.createMultiBody(mass, col, vis, pos, quat, physicsClientId=self.client)
        # objects at rest sleep (Bullet skips them until something touches them): most of
        # a home's objects rest all the time, and solving their contacts was most of a step
        p.changeDynamics(body, -1, lateralFriction=0.9, spinningFriction=0.002,
                         rollingFriction=0.0005,
                         activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING,
                         physicsClientId=self.client)
        self.set_group(LinkRef(body), OBJECT_GROUP)
        info = ObjectInfo(iri, body, (d, w, h), shape, mass)
        self.objects[iri] = info
        self.bodies[iri] = LinkRef(body)
        self.boxes[iri] = (pose.copy(), (d, w, h))
        return info


# ---------------------------------------------------------------------- shapes
@dataclass
class _Shapes:
    """Boxes (half extents, local pose) that make one link's collision and visual shape."""

    halves: list[tuple[float, float, float]] = field(default_factory=list)
    poses: list[np.ndarray] = field(default_factory=list)
    colors: list[tuple[float, float, float, float]] = field(default_factory=list)

    def add(self, size: Sequence[float], pose: np.ndarray,
            color: tuple[float, float, float, float] = (0.8, 0.75, 0.65, 1)) -> None:
        self.halves.append(tuple(max(float(v) / 2, 1e-3) for v in size))  # type: ignore[arg-type]
        self.poses.append(pose)
        self.colors.append(color)

    def create(self, client: int) -> tuple[int, int]:
        if not self.halves:
            return -1, -1
        positions = [tuple(float(v) for v in pose[:3, 3]) for pose in self.poses]
        quats = [to_pos_quat(pose)[1] for pose in self.poses]
        col = p.createCollisionShapeArray([p.GEOM_BOX] * len(self.halves),
                                          halfExtents=self.halves,
                                          collisionFramePositions=positions,
                                          collisionFrameOrientations=quats,
                                          physicsClientId=client)
        vis = p.createVisualShapeArray([p.GEOM_BOX] * len(self.halves), halfExtents=self.halves,
                                       visualFramePositions=positions,
                                       visualFrameOrientations=quats, rgbaColors=self.colors,
                                       physicsClientId=client)
        return col, vis


def _translation(x: float, y: float, z: float) -> np.ndarray:
    pose = np.eye(4)
    pose[:3, 3] = (x, y, z)
    return pose


def _shell(shapes: _Shapes, size: Sequence[float], top: bool = True,
           front: bool = False, floor: bool = True) -> None:
    """Panels of a box of ``size`` centred at the origin, open at -x unless ``front``."""
    d, w, h = size
    t = min(PANEL, d / 4, w / 4, h / 4)
    if floor:
        shapes.add((d, w, t), _translation(0, 0, -h / 2 + t / 2))
    if top:
        shapes.add((d, w, t), _translation(0, 0, h / 2 - t / 2))
    shapes.add((t, w, h), _translation(d / 2 - t / 2, 0, 0))
    if front:
        shapes.add((t, w, h), _translation(-d / 2 + t / 2, 0, 0))
    shapes.add((d, t, h), _translation(0, w / 2 - t / 2, 0))
    shapes.add((d, t, h), _translation(0, -(w / 2 - t / 2), 0))


def _box_pose(box) -> np.ndarray:  # noqa: ANN001 - a spatial.Box
    pose = np.eye(4)
    pose[:3, :3] = box.rotation
    pose[:3, 3] = box.center
    return pose


def _is_cylinder(kb: KnowledgeBase, obj: URIRef) -> bool:
    return any(word in local_name(str(t)) for t in kb.dataset.objects(obj, RDF.type)
               for word in CYLINDER_WORDS)


def kb_mass(kb: KnowledgeBase, obj: URIRef) -> float | None:
    """The object's mass from the KB (KnowRob's ``massOfObject``, kg), if it has one."""
    literal = kb.value(obj, KNOWROB.massOfObject)
    try:
        mass = float(literal)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return None
    return mass if mass > 0 and math.isfinite(mass) else None


def _closing_transform(kb: KnowledgeBase, opening, value: float) -> np.ndarray:  # noqa: ANN001
    """The map transform that takes the moving parts from ``value`` back to closed (0)."""
    if value == 0.0:
        return np.eye(4)
    if opening.kind == PRISMATIC:
        direction = opening.direction
        if direction is None:
            pose = kb.pose(opening.container)
            direction = pose[:3, :3] @ np.array([-1.0, 0.0, 0.0])
        return _translation(*(-value * np.asarray(direction)))
    from homekb.kb.geometry import rotation_about

    joint_pose = kb.pose(opening.joint)
    axis = opening.direction if opening.direction is not None else np.array([0, 0, 1.0])
    turn = np.eye(4)
    turn[:3, :3] = rotation_about(axis, -value)
    pivot = joint_pose[:3, 3]
    return _translation(*pivot) @ turn @ _translation(*(-pivot))


def build_from_kb(kb: KnowledgeBase, gui: bool = False, settle: bool = True) -> World:
    """Build the pybullet world of every map in ``kb`` (see the module docstring).

    >>> from homekb.kb.maps import open_kb
    >>> world = build_from_kb(open_kb(["demo"]))
    >>> len(world.objects) > 10 and world.articulation_of(KNOWROB.Drawer13).kind
    'prismatic'
    >>> world.close()
    """
    world = World(kb, gui)
    relations = relations_of(kb)
    relations.refresh()
    movable = set(movable_objects(kb))
    rooms = subclasses(kb, [KNOWROB.RoomInAConstruction])
    roots: list[URIRef] = []
    for map_iri in environment_maps(kb):
        for obj in map_root_objects(kb, map_iri):
            if obj in movable or obj in roots:
                continue
            if any(t in rooms for t in kb.dataset.objects(obj, RDF.type)):
                continue
            if relations.box(obj) is None:
                continue
            roots.append(obj)
    for furniture in roots:
        _build_furniture(world, kb, furniture)
    for obj in sorted(movable, key=str):
        box = relations.box(obj)
        if box is None:
            continue
        world.add_object(obj, tuple(2 * box.half), _box_pose(box),
                         "cylinder" if _is_cylinder(kb, obj) else "box", kb_mass(kb, obj))
    if settle:
        world.settle(max_steps=120)
    return world


def _build_furniture(world: World, kb: KnowledgeBase, furniture: URIRef) -> None:
    relations = relations_of(kb)
    client = world.client
    box = relations.box(furniture)
    found = [o for o in openings(kb, furniture) if o.kind in (PRISMATIC, HINGED)]
    opening = found[0] if found else None
    value = current_value(kb, opening.joint) if opening is not None else 0.0
    closing = _closing_transform(kb, opening, value) if opening is not None else np.eye(4)
    size = tuple(float(v) for v in 2 * box.half)
    pose_now = _box_pose(box)
    # the base frame: the furniture's closed box pose
    moves_container = opening is not None and opening.kind == PRISMATIC
    base_pose = closing @ pose_now if moves_container else pose_now
    inverse = np.linalg.inv(base_pose)
    base_shapes = _Shapes()
    link_shapes = _Shapes()
    if opening is None:
        if relations.is_container(furniture):
            _shell(base_shapes, size)
        else:
            base_shapes.add(size, np.eye(4))
    elif opening.kind == PRISMATIC:
        _shell(link_shapes, size, top=False, front=True)
    else:
        _shell(base_shapes, size)
    world.boxes[furniture] = (pose_now, size)  # type: ignore[assignment]
    parts_built: list[URIRef] = []
    part_local: dict[URIRef, tuple[np.ndarray, tuple]] = {}
    handle_local = bar_local = None
    link_frame = np.eye(4)  # link frame in the base frame
    if opening is not None:
        if opening.kind == HINGED:
            joint_pose = kb.pose(opening.joint)
            pivot = (joint_pose if joint_pose is not None else pose_now)[:3, 3]
            link_frame = inverse @ _translation(*pivot)
            link_frame[:3, :3] = np.eye(3)
        link_in_world = base_pose @ link_frame
        to_link = np.linalg.inv(link_in_world)
        for part, color in ((opening.front, (0.85, 0.85, 0.8, 1)),
                            (opening.handle, (0.3, 0.3, 0.3, 1))):
            if part is None or part in parts_built:
                continue
            part_box = relations.box(part)
            if part_box is None:
                continue
            part_now = _box_pose(part_box)
            part_size = tuple(float(v) for v in 2 * part_box.half)
            part_closed = closing @ part_now
            link_shapes.add(part_size, to_link @ part_closed, color)
            world.boxes[part] = (part_now, part_size)  # type: ignore[assignment]
            part_local[part] = (to_link @ part_closed, part_size)
            parts_built.append(part)
            if part == opening.handle:
                local = to_link @ part_closed
                outward = _opening_direction(kb, opening, base_pose, link_in_world, local)
                depth_axis = int(np.argmax(np.abs(local[:3, :3].T @ outward)))
                half_depth = part_size[depth_axis] / 2
                handle_local = local[:3, 3] + outward * max(half_depth - 0.01, 0.0)
                extents = list(part_size)
                extents[depth_axis] = 0.0
                bar_local = local[:3, :3][:, int(np.argmax(extents))]
    col, vis = base_shapes.create(client)
    base_pos, base_quat = to_pos_quat(base_pose)
    if opening is None:
        body = p.createMultiBody(0, col, vis, base_pos, base_quat, physicsClientId=client)
    else:
        lcol, lvis = link_shapes.create(client)
        axis_world = opening.direction
        if axis_world is None:
            axis_world = (base_pose[:3, :3] @ np.array([-1.0, 0, 0]) if opening.kind == PRISMATIC
                          else np.array([0, 0, 1.0]))
        axis_local = base_pose[:3, :3].T @ np.asarray(axis_world, dtype=float)
        body = p.createMultiBody(
            0, col, vis, base_pos, base_quat,
            linkMasses=[MOVING_PART_MASS], linkCollisionShapeIndices=[lcol],
            linkVisualShapeIndices=[lvis],
            linkPositions=[tuple(float(v) for v in link_frame[:3, 3])],
            linkOrientations=[(0, 0, 0, 1)], linkInertialFramePositions=[(0, 0, 0)],
            linkInertialFrameOrientations=[(0, 0, 0, 1)], linkParentIndices=[0],
            linkJointTypes=[p.JOINT_PRISMATIC if opening.kind == PRISMATIC
                            else p.JOINT_REVOLUTE],
            linkJointAxis=[tuple(float(v) for v in axis_local)], physicsClientId=client)
        low, high = opening.limits
        p.changeDynamics(body, 0, jointLowerLimit=low, jointUpperLimit=high,
                         jointLimitForce=2000, linearDamping=0.5, angularDamping=0.5,
                         physicsClientId=client)
        world.set_group(LinkRef(body, 0), FURNITURE_GROUP)
        name = str(opening.joint)
        articulation = Articulation(name, body, 0, opening.kind, (low, high), handle_local,
                                    bar_local, furniture, opening.joint, opening.front,
                                    opening.handle)
        world.articulations[name] = articulation
        world.by_container.setdefault(furniture, []).append(name)
        p.resetJointState(body, 0, value, physicsClientId=client)
        world.set_joint_friction(articulation, JOINT_FRICTION[opening.kind])
        moving = LinkRef(body, 0)
        for part in parts_built:
            world.bodies[part] = moving
            world.box_links[part] = (moving, *part_local[part])  # type: ignore[assignment]
        if opening.kind == PRISMATIC:
            world.bodies[furniture] = moving
            world.box_links[furniture] = (moving, np.eye(4), size)  # type: ignore[assignment]
    world.set_group(LinkRef(body), FURNITURE_GROUP)
    p.changeDynamics(body, -1, lateralFriction=1.0, physicsClientId=client)
    if opening is not None:
        p.changeDynamics(body, 0, lateralFriction=1.0, physicsClientId=client)
    world.furniture.append(body)
    world.bodies.setdefault(furniture, LinkRef(body))
    world.box_links.setdefault(furniture, (LinkRef(body), np.eye(4), size))  # type: ignore[arg-type]


def _opening_direction(kb: KnowledgeBase, opening, base_pose: np.ndarray,  # noqa: ANN001
                       link_in_world: np.ndarray, handle_local: np.ndarray) -> np.ndarray:
    """The unit direction (link frame) in which the handle moves as the joint opens."""
    axis = opening.direction
    if opening.kind == PRISMATIC:
        if axis is None:
            axis = base_pose[:3, :3] @ np.array([-1.0, 0, 0])
        return link_in_world[:3, :3].T @ np.asarray(axis, dtype=float)
    axis = np.array([0, 0, 1.0]) if axis is None else np.asarray(axis, dtype=float)
    axis_local = link_in_world[:3, :3].T @ axis
    velocity = np.cross(axis_local, handle_local[:3, 3])
    norm = np.linalg.norm(velocity)
    return velocity / norm if norm > 1e-9 else -np.eye(3)[0]
