"""A world loaded from a URDF (the real IAI kitchen), mapped to a KB semantic map.

:func:`load_urdf_world` loads the URDF into pybullet (fixed base, fixed links
merged so that only movable joints remain: the IAI kitchen becomes 24 links),
finds each movable joint's handle among the fixed links below it (a link whose
name contains ``handle``; its grasp point is the bar's centre from the link's
collision geometry, a box or an OBJ mesh's bounds), and matches the KB's
articulated containers to the joints **by geometry**: the cost of a KB container
and a URDF joint is the distance between their handles plus half the distance
between the container's box centre and the joint's child link bounding-box
centre (see :func:`_cost`), and a
one-to-one assignment (``scipy.optimize.linear_sum_assignment``) is made per
kind (prismatic drawers, hinged doors). Pairs farther apart than ``MATCH_GATE``
stay unmatched; the :class:`MatchReport` lists both sides' leftovers (in the
IAI kitchen: the dishwasher tray, which ``room.owl`` does not model, and the
oven's knobs, which have no handle). :func:`register_unmatched` tells the KB about
the URDF's unmatched drawers (the tray), modelled as ``room.owl`` models drawers.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pybullet as p
from rdflib import RDF, URIRef
from scipy.optimize import linear_sum_assignment

from homekb.executor.transforms import matrix_from_quat
from homekb.executor.world import (
    FURNITURE_GROUP,
    HINGED,
    JOINT_FRICTION,
    PRISMATIC,
    Articulation,
    LinkRef,
    World,
    quiet_stdout,
)
from homekb.kb.articulation import openings
from homekb.kb.computables import relations_of
from homekb.kb.namespaces import KNOWROB, local_name
from homekb.kb.store import KnowledgeBase

#: KB container and URDF joint farther apart than this (metres) are not matched.
MATCH_GATE = 0.5


@dataclass
class MatchReport:
    """How the KB's articulated containers were matched to the URDF's joints."""

    pairs: dict[str, str] = field(default_factory=dict)  # KB container -> URDF joint
    distances: dict[str, float] = field(default_factory=dict)
    unmatched_kb: list[str] = field(default_factory=list)
    unmatched_urdf: list[str] = field(default_factory=list)


def _origin(element: ET.Element | None) -> np.ndarray:
    pose = np.eye(4)
    if element is None:
        return pose
    xyz = [float(v) for v in element.get("xyz", "0 0 0").split()]
    r, pitch, y = (float(v) for v in element.get("rpy", "0 0 0").split())
    quat = p.getQuaternionFromEuler((r, pitch, y))
    pose[:3, :3] = matrix_from_quat(quat)
    pose[:3, 3] = xyz
    return pose


def _mesh_bounds(path: Path) -> tuple[np.ndarray, np.ndarray] | None:
    if path.suffix.lower() != ".obj" or not path.exists():
        return None
    vertices = [line.split()[1:4] for line in path.read_text(errors="replace").splitlines()
                if line.startswith("v ")]
    if not vertices:
        return None
    array = np.array(vertices, dtype=float)
    return array.min(axis=0), array.max(axis=0)


def _geometry_bounds(link: ET.Element, folder: Path) -> tuple[np.ndarray, np.ndarray] | None:
    """The bounds of a link's collision geometry in the link frame (corners, 8x3 -> box)."""
    corners = []
    for collision in link.findall("collision"):
        origin = _origin(collision.find("origin"))
        geometry = collision.find("geometry")
        if geometry is None:
            continue
        box = geometry.find("box")
        mesh = geometry.find("mesh")
        if box is not None:
            half = np.array([float(v) for v in box.get("size", "0 0 0").split()]) / 2
            low, high = -half, half
        elif mesh is not None:
            name = mesh.get("filename", "")
            relative = name.split("://", 1)[-1]
            bounds = _mesh_bounds(folder / relative)
            if bounds is None:
                continue
            scale = np.array([float(v) for v in mesh.get("scale", "1 1 1").split()])
            low, high = bounds[0] * scale, bounds[1] * scale
        else:
            continue
        for sx in (low[0], high[0]):
            for sy in (low[1], high[1]):
                for sz in (low[2], high[2]):
                    corners.append(origin[:3, :3] @ np.array([sx, sy, sz]) + origin[:3, 3])
    if not corners:
        return None
    array = np.array(corners)
    return array.min(axis=0), array.max(axis=0)


def _handles(root: ET.Element, folder: Path) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """For each movable joint: its handle's bounds in the child link frame (min, max)."""
    links = {link.get("name"): link for link in root.findall("link")}
    joints = root.findall("joint")
    children: dict[str, list[ET.Element]] = {}
    for joint in joints:
        parent = joint.find("parent")
        if parent is not None:
            children.setdefault(parent.get("link", ""), []).append(joint)
    found: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    for joint in joints:
        if joint.get("type") not in ("prismatic", "revolute", "continuous"):
            continue
        child = joint.find("child")
        if child is None:
            continue
        frontier = [(child.get("link", ""), np.eye(4))]
        best = None
        while frontier:
            name, pose = frontier.pop(0)
            for sub in children.get(name, []):
                if sub.get("type") != "fixed":
                    continue
                sub_child = sub.find("child")
                if sub_child is None:
                    continue
                sub_name = sub_child.get("link", "")
                sub_pose = pose @ _origin(sub.find("origin"))
                frontier.append((sub_name, sub_pose))
                if "handle" in sub_name and sub_name in links:
                    bounds = _geometry_bounds(links[sub_name], folder)
                    if bounds is None:
                        continue
                    corners = np.array([[x, y, z] for x in (bounds[0][0], bounds[1][0])
                                        for y in (bounds[0][1], bounds[1][1])
                                        for z in (bounds[0][2], bounds[1][2])])
                    world_corners = corners @ sub_pose[:3, :3].T + sub_pose[:3, 3]
                    candidate = (world_corners.min(axis=0), world_corners.max(axis=0))
                    # prefer the front bar of a multi-part handle
                    if best is None or "front" in sub_name:
                        best = candidate
        if best is not None:
            found[joint.get("name", "")] = best
    return found


def _grasp(bounds: tuple[np.ndarray, np.ndarray], outward: np.ndarray
           ) -> tuple[np.ndarray, np.ndarray]:
    """Grasp point (the bar, at the handle's outer face) and bar axis, in the link frame."""
    low, high = bounds
    centre = (low + high) / 2
    extent = high - low
    axis = int(np.argmax(np.abs(outward)))
    sign = 1.0 if outward[axis] > 0 else -1.0
    outer = high[axis] if sign > 0 else low[axis]
    point = centre.copy()
    point[axis] = outer - sign * min(0.008, extent[axis] / 2)
    others = [k for k in range(3) if k != axis]
    bar = np.zeros(3)
    bar[max(others, key=lambda k: extent[k])] = 1.0
    return point, bar


def load_urdf_world(kb: KnowledgeBase, urdf: str | Path, gui: bool = False
                    ) -> tuple[World, MatchReport]:
    """Load ``urdf`` as the world's furniture and map the KB's containers to its joints."""
    path = Path(urdf).resolve()
    world = World(kb, gui)
    c = world.client
    with quiet_stdout():
        p.setAdditionalSearchPath(str(path.parent), physicsClientId=c)
        body = p.loadURDF(str(path), useFixedBase=True, flags=p.URDF_MERGE_FIXED_LINKS,
                          physicsClientId=c)
    world.furniture.append(body)
    root = ET.parse(path).getroot()
    handles = _handles(root, path.parent)
    for link in range(-1, p.getNumJoints(body, physicsClientId=c)):
        world.set_group(LinkRef(body, link), FURNITURE_GROUP)
    urdf_joints: dict[str, Articulation] = {}
    for j in range(p.getNumJoints(body, physicsClientId=c)):
        info = p.getJointInfo(body, j, physicsClientId=c)
        name, kind_id = info[1].decode(), info[2]
        world.urdf_links[info[12].decode()] = LinkRef(body, j)
        if kind_id not in (p.JOINT_PRISMATIC, p.JOINT_REVOLUTE):
            continue
        kind = PRISMATIC if kind_id == p.JOINT_PRISMATIC else HINGED
        p.changeDynamics(body, j, jointDamping=0.0, lateralFriction=1.0, physicsClientId=c)
        axis = np.asarray(info[13], dtype=float)
        grasp = bar = None
        if name in handles:
            low, high = handles[name]
            centre = (low + high) / 2
            outward = axis if kind == PRISMATIC else np.cross(axis, centre)
            outward = outward / np.linalg.norm(outward)
            grasp, bar = _grasp((low, high), outward)
        art = Articulation(name, body, j, kind, (float(info[8]), float(info[9])), grasp, bar)
        world.set_joint_friction(art, JOINT_FRICTION[kind])
        world.articulations[name] = art
        urdf_joints[name] = art
    report = _match(world, kb, urdf_joints)
    world.bodies.setdefault(URIRef(f"urdf:{path.name}"), LinkRef(body))
    world.step(1)
    return world, report


def _match(world: World, kb: KnowledgeBase, joints: dict[str, Articulation]) -> MatchReport:
    relations = relations_of(kb)
    relations.refresh()
    report = MatchReport()
    c = world.client
    kb_side: dict[str, list[tuple]] = {PRISMATIC: [], HINGED: []}
    seen = set()
    for container in sorted({o for o in kb.dataset.subjects(RDF.type, None)
                             if isinstance(o, URIRef)}, key=str):
        for opening in openings(kb, container):
            if opening.joint in seen:
                continue
            # the container the joint belongs to: the one it is rigidly connected to
            if container not in set(kb.dataset.objects(opening.joint,
                                                       KNOWROB["connectedTo-Rigidly"])):
                continue
            seen.add(opening.joint)
            box = relations.box(container)
            if box is None:
                continue
            handle_box = relations.box(opening.handle) if opening.handle is not None else None
            handle = None if handle_box is None else handle_box.center
            kb_side[opening.kind].append((container, opening, box.center, handle))
    for kind in (PRISMATIC, HINGED):
        candidates = [a for a in joints.values() if a.kind == kind and a.handle_local is not None]
        rows = kb_side[kind]
        if not rows or not candidates:
            report.unmatched_kb += [local_name(str(r[0])) for r in rows]
            continue
        centres = []
        for art in candidates:
            low, high = p.getAABB(art.body, art.joint, physicsClientId=c)
            centres.append((np.array(low) + np.array(high)) / 2)
        grasps = [world.handle_world(art) for art in candidates]
        cost = np.array([[_cost(r[2], r[3], centre, grasp)
                          for centre, grasp in zip(centres, grasps, strict=True)]
                         for r in rows])
        row_ids, col_ids = linear_sum_assignment(cost)
        used = set()
        for ri, ci in zip(row_ids, col_ids, strict=True):
            container, opening = rows[ri][0], rows[ri][1]
            if cost[ri, ci] > MATCH_GATE:
                continue
            art = candidates[ci]
            art.container, art.joint_iri = container, opening.joint  # type: ignore[attr-defined]
            art.front, art.handle = opening.front, opening.handle  # type: ignore[attr-defined]
            world.by_container.setdefault(container, []).append(art.name)
            moving = LinkRef(art.body, art.joint)
            fixed = LinkRef(art.body, -1)
            for part in (container, opening.front, opening.handle):  # type: ignore[attr-defined]
                if part is None:
                    continue
                # a drawer's box slides with its link; a hinged container's carcass stays
                ref = fixed if part == container and kind == HINGED else moving
                world.bodies[part] = ref
                box = relations_of(kb).box(part)
                if box is not None:
                    pose = np.eye(4)
                    pose[:3, :3], pose[:3, 3] = box.rotation, box.center
                    world.box_links[part] = (ref, np.linalg.inv(world.link_pose(ref)) @ pose,
                                             tuple(float(v) for v in 2 * box.half))
            name = local_name(str(container))
            report.pairs[name] = art.name
            report.distances[name] = float(cost[ri, ci])
            used.add(ri)
        report.unmatched_kb += [local_name(str(rows[k][0])) for k in range(len(rows))
                                if k not in used]
    matched = set(report.pairs.values())
    report.unmatched_urdf = sorted(a.name for a in joints.values() if a.name not in matched)
    return report


def register_unmatched(kb: KnowledgeBase, world: World, report: MatchReport
                       ) -> dict[URIRef, str]:
    """Tell the KB about the URDF's drawers that its map lacks, so that plans can use them.

    Each unmatched prismatic joint with a handle (in the IAI kitchen: the dishwasher's
    tray, which ``room.owl`` does not model) becomes, in the map's namespace and the
    way ``room.owl`` models its drawers: a ``Drawer`` named after the joint with the
    box of the joint's link (closed; its local -x the way it slides out), a
    ``Handle`` part at the grasp point, and a ``PrismaticJoint`` part (limits and
    direction from the URDF) ``connectedTo-Rigidly`` both. The world's articulation
    is then mapped to them like a matched one. Returns the new containers with
    their joint names.
    """
    from rdflib import Literal
    from rdflib.namespace import XSD

    from homekb.kb.maps import environment_maps

    matched = [URIRef(str(c)) for c in world.by_container]
    namespace = (str(matched[0]).rsplit("#", 1)[0] + "#") if matched and "#" in str(
        matched[0]) else str(KNOWROB)
    maps = environment_maps(kb)
    added: dict[URIRef, str] = {}

    def number(value: float) -> Literal:
        return Literal(float(value), datatype=XSD.double)

    for name in report.unmatched_urdf:
        art = world.articulations.get(name)
        if art is None or art.kind != PRISMATIC or art.handle_local is None or \
                art.container is not None:
            continue
        ref = LinkRef(art.body, art.joint)
        info = p.getJointInfo(art.body, art.joint, physicsClientId=world.client)
        link_pose = world.link_pose(ref)
        axis = link_pose[:3, :3] @ np.asarray(info[13], dtype=float)
        axis /= np.linalg.norm(axis)
        out = np.array([axis[0], axis[1], 0.0])
        if np.linalg.norm(out) < 0.5:
            continue  # not a drawer that slides out sideways
        out /= np.linalg.norm(out)
        rotation = np.column_stack([-out, np.cross([0.0, 0.0, 1.0], -out), [0.0, 0.0, 1.0]])
        low, high = (np.asarray(v) for v in p.getAABB(art.body, art.joint,
                                                      physicsClientId=world.client))
        corners = np.array([[x, y, z] for x in (low[0], high[0]) for y in (low[1], high[1])
                            for z in (low[2], high[2])])
        local = corners @ rotation
        size = local.max(axis=0) - local.min(axis=0)
        centre = rotation @ ((local.max(axis=0) + local.min(axis=0)) / 2)
        base = name[: -len("_joint")] if name.endswith("_joint") else name
        container = URIRef(namespace + base)
        handle = URIRef(namespace + base + "_handle")
        joint = URIRef(namespace + base + "_slider")
        direction = URIRef(namespace + base + "_direction")
        grasp = world.handle_world(art)
        assert grasp is not None
        with kb.transaction():
            for iri, cls, dims, at in ((container, KNOWROB.Drawer, size, centre),
                                       (handle, KNOWROB.Handle, (0.03, 0.10, 0.03), grasp)):
                kb.tell(iri, RDF.type, cls)
                for prop, value in zip((KNOWROB.depthOfObject, KNOWROB.widthOfObject,
                                        KNOWROB.heightOfObject), dims, strict=True):
                    kb.tell(iri, prop, number(value))
                if maps:
                    kb.tell(iri, KNOWROB.describedInMap, maps[0])
                pose = np.eye(4)
                pose[:3, :3], pose[:3, 3] = rotation, at
                kb.set_pose(iri, pose)
            kb.tell(joint, RDF.type, KNOWROB.PrismaticJoint)
            kb.tell(joint, KNOWROB.minJointValue, number(art.limits[0]))
            kb.tell(joint, KNOWROB.maxJointValue, number(art.limits[1]))
            kb.tell(direction, RDF.type, KNOWROB.Vector)
            for prop, value in zip((KNOWROB.vectorX, KNOWROB.vectorY, KNOWROB.vectorZ), axis,
                                   strict=True):
                kb.tell(direction, prop, number(value))
            kb.tell(joint, KNOWROB.direction, direction)
            for part in (handle, joint):
                kb.tell(container, KNOWROB.properPhysicalParts, part)
            for end in (handle, container):
                kb.tell(joint, KNOWROB["connectedTo-Rigidly"], end)
            kb.set_joint_value(joint, float(np.clip(world.joint_value(art), *art.limits)))
        art.container, art.joint_iri, art.front, art.handle = container, joint, handle, handle
        world.by_container.setdefault(container, []).append(art.name)
        for part in (container, handle):
            box = relations_of(kb).box(part)
            if box is None:
                continue
            pose = np.eye(4)
            pose[:3, :3], pose[:3, 3] = box.rotation, box.center
            world.bodies[part] = ref
            world.box_links[part] = (ref, np.linalg.inv(link_pose) @ pose,
                                     tuple(float(v) for v in 2 * box.half))
        added[container] = name
    return added


def _cost(kb_centre: np.ndarray, kb_handle: np.ndarray | None, link_centre: np.ndarray,
          grasp: np.ndarray | None) -> float:
    """Matching cost: handle to handle, plus half the box-centre distance (metres).

    Both terms count because real maps have glitches in either (``room.owl`` gives
    three doors one copied pose; link origins are not box centres).
    """
    centre = float(np.linalg.norm(kb_centre - link_centre))
    if kb_handle is None or grasp is None:
        return centre
    return float(np.linalg.norm(kb_handle - grasp)) + 0.5 * centre


def iai_kitchen_paths(data: str | Path) -> tuple[Path, Path]:
    """The IAI kitchen's URDF and room.owl under a shared data folder."""
    folder = Path(data) / "iai_kitchen"
    return folder / "kitchen.urdf", folder / "room.owl"


__all__ = ["MatchReport", "iai_kitchen_paths", "load_urdf_world", "math", "register_unmatched"]
