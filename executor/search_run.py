"""Find and bring: an object search carried out by the simulated robot.

``find OBJECT`` and ``bring OBJECT`` (also ``(find OBJECT)`` and ``(bring OBJECT)``,
which may be phases of ``(then ...)``) are goals of :class:`homekb.executor.run.Executor`.
OBJECT is a map individual (``Cup67``), a class (``knowrob:Cup``, ``Cup``) or a noun
phrase ("the cup", grounded by :mod:`homekb.kb.grounding`); a class or phrase is found
by any instance of the class. ``find OBJECT within PLACE`` looks only in that room or
piece of furniture (:func:`homekb.planning.search.places_within`), as ``homekb search
OBJECT --within PLACE`` plans it.

**The search** follows :func:`homekb.planning.search.staged` on the KB's belief, the
plan ``homekb search OBJECT --from X Y`` prints for the robot's position: the last-seen
place, then furniture by prior, then the concealed spaces the object fits into. At each
place the robot drives to the place's base place, opens a closed container with the
``open`` primitive, looks with its mast camera (:meth:`Primitives.look`: every object
that shows in the segmentation mask, its centre estimated from the depth image), and
closes the container again. The strategy is told after each place whether the object
was seen, and the search ends when it was (anywhere in view, not only at the place
looked at) or when the strategy has nothing left (or ``max_places`` were tried). A
place not looked at (the drive there failed, or its container did not open) is not
counted as searched: its entry says ``skipped`` (``unreached``, ``not opened``) and a
failure names it apart; the strategy takes no such answer (only what was found), so
it marks the place visited and the search does not come back to it.
Where the object really is in the simulation is never read to decide where to look:
only what the camera shows reveals it.

**What is seen updates the KB** through its write API (so the scene graph, Prolog and
SPARQL see it): an object seen more than ``SEEN_TOLERANCE`` from its believed position
gets the camera's estimate; an object the KB has in or on a place looked at and not
seen there, though a camera had its believed position in view (inside the image
frame, and no furniture in the line of sight), gets the ``homekb:NonDetection``
record of :mod:`homekb.kb.observe`, which a later sighting forgets. Objects the KB has
inside a container move with its front in the KB when the robot opens or closes it
(the robot knows what it pulled); so does the object searched for when it was seen
inside (its pose, the camera's estimate, is never read from the simulation). After a
container is closed, the other objects seen inside are read back from the
simulation, as the executor reads back what a step moved. The segmentation mask tells instances
apart, so detections need no association by position: Hungarian association on
distance (:func:`homekb.kb.observe.apply_detections`) would give a cup found in a
drawer to another cup 0.4 m away on the counter above it.

**Bring** then fetches the object by the household planner (the goal ``(holding O)``
from the state the search left, with the container it was found in to be closed again,
so a drawer is closed after the object was taken out and put down for a moment), and
drives back to where the phase began, holding it. "Bring it to the start" is read as
*hand it over where the request was made*: the robot returns to its start pose with
the object in its hand, carried upright over the chassis, so a person there can take
it. Putting it down on some furniture near the start is another goal, one ``homekb
run "(on O Table)"`` states already, and one that may follow in a ``(then ...)``.

**Verification** against the simulation: a find holds when the KB's pose of the
found object (what the camera saw, moved with a container's front as above) is within
``SEEN_TOLERANCE`` of its simulated pose and every container
the search opened is closed; a bring when, in addition, the hand holds the object (read
back) and the base stands within ``START_TOLERANCE`` of the start.
"""

from __future__ import annotations

import math
import re
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from rdflib import URIRef

from homekb.executor import monitor
from homekb.executor.primitives import CAMERA_ABOVE, ActionResult
from homekb.kb.computables import IN, ON
from homekb.kb.errors import InputError, UnknownTermError
from homekb.kb.namespaces import local_name
from homekb.kb.scene_graph import scene_graph
from homekb.kb.store import KnowledgeBase

if TYPE_CHECKING:
    from homekb.executor.run import Executor, PhaseRecord, RunReport

FIND, BRING = "find", "bring"
#: An object seen this far (metres) from where the KB has it: it moved (as in run.py).
SEEN_TOLERANCE = 0.10
#: A bring ends with the base this close (metres) to where the phase began.
START_TOLERANCE = 0.30
#: Looking into an opened container, the lift raises the camera this far above the
#: point looked at, to see over a drawer's front panel into it (metres; 0.45, the
#: default of a look, hid a cup in a drawer behind the front but for 17 pixels).
CONTAINER_ABOVE = 0.70
#: Surfaces wider than this are looked at in several points along their width (metres).
LOOK_SPACING = 1.2
#: At most this many looks at one place.
MAX_LOOKS = 3
#: A container whose joint opened less than this share of its range is not looked into.
LOOK_OPENED = 0.3
#: Tries to open a container (until it opens at least LOOK_OPENED) and to close it.
OPEN_TRIES, CLOSE_TRIES = 2, 3
#: Objects in a container stand on its floor: look this high above it (metres).
FLOOR_LOOK = 0.15
#: When furniture hides an opened container's floor from the mast camera, the hand's
#: camera looks down into it from this far above its top (metres).
HAND_ABOVE = 0.12
#: How far beyond a piece of furniture's footprint a sighting still counts as on or in
#: it, for ``find X within FURNITURE`` (metres).
AREA_MARGIN = 0.10
#: How high over a surface's top a sighting still counts as on it (metres).
ABOVE_SURFACE = 0.5

_GOAL = re.compile(r"^\s*(\()?\s*(find|bring)(?:\s+(.*?))?\s*(\))?\s*$", re.IGNORECASE | re.DOTALL)
_INDIVIDUAL = re.compile(r"^[\w:.-]*\d$")


@dataclass(frozen=True)
class SearchGoal:
    """A ``find`` or ``bring`` goal: the verb, the text given and what it names."""

    verb: str
    text: str
    target: URIRef
    instance: bool  # an individual (else a class: any instance will do)
    within: URIRef | None = None  # "find X within Kitchen1": look only there

    @property
    def name(self) -> str:
        return local_name(str(self.target))

    def to_dict(self) -> dict[str, Any]:
        return {"verb": self.verb, "text": self.text, "target": str(self.target),
                "instance": self.instance,
                "within": None if self.within is None else str(self.within)}


def resolve_target(kb: KnowledgeBase, text: str) -> tuple[URIRef, bool]:
    """What ``text`` names: (a map individual, True) or (an everyday-object class, False).

    A single word is first looked up as an individual; one ending in a digit is taken
    to be meant as an individual name (an unknown ``Cup6`` is an error with the close
    names, not a grounding to the class ``Cup``). Anything else is a class name, a
    ``prefix:Class`` or a noun phrase (:func:`homekb.kb.observe.resolve_class`).
    """
    from homekb.kb.names import resolve
    from homekb.kb.observe import resolve_class

    word = text.strip()
    if not word:
        raise InputError("find and bring need an object: a KB name, a class or a phrase",
                         source="goal")
    if " " not in word:
        try:
            iri = resolve(kb, word, kind="object")
        except UnknownTermError:
            if _INDIVIDUAL.match(word):
                raise
        else:
            if iri in set(scene_graph(kb).objects()):
                return iri, True
            raise InputError(f"{local_name(str(iri))} is no movable object to find",
                             source="goal")
    return resolve_class(kb, word), False


def parse_search_goal(kb: KnowledgeBase, goal: Any) -> SearchGoal | None:
    """The :class:`SearchGoal` of ``goal`` when it is one (``find X``, ``(bring X)``), else
    None. Raises :class:`~homekb.kb.errors.InputError` for a find or bring whose object
    names nothing."""
    if not isinstance(goal, str):
        return None
    match = _GOAL.match(goal)
    if match is None:
        return None
    opened, verb, what, closed = match.groups()
    if bool(opened) != bool(closed):
        raise InputError(f"unbalanced parenthesis in {goal.strip()!r}", source="goal")
    if re.search(r"(^|\s)within$", (what or "").strip(), re.IGNORECASE):
        raise InputError("'within' needs a room or piece of furniture after it", source="goal")
    what, *where = re.split(r"\s+within\s+", what or "", maxsplit=1, flags=re.IGNORECASE)
    from homekb.planning.search import resolve_area

    within = resolve_area(kb, where[0], source="goal") if where else None
    target, instance = resolve_target(kb, what)
    return SearchGoal(verb.lower(), what.strip(), target, instance, within)




# ====================================================================== the search
class SearchPhase:
    """One find or bring phase on an executor (see the module docstring)."""

    def __init__(self, executor: Executor, report: RunReport, index: int,
                 record: PhaseRecord, goal: SearchGoal) -> None:
        self.ex = executor
        self.report = report
        self.index = index
        self.record = record
        self.goal = goal
        self.kb: KnowledgeBase = executor.kb
        self.prims = executor.prims
        self.world = executor.world
        self.robot = executor.robot
        self.start = (self.robot.x, self.robot.y, self.robot.yaw)
        self.opened: list[URIRef] = []   # containers the search opened
        self.left_open: list[URIRef] = []
        self.found: URIRef | None = None
        self.found_at: URIRef | None = None
        self._missing: list[URIRef] = []  # what the last look expected and did not see
        self._area: tuple[Any, list[int]] | None = None  # (space, places) of "within"

    # ------------------------------------------------------------ entry point
    def run(self) -> None:
        """Search, then (bring) fetch and return; raises the executor's stop on failure."""
        from homekb.executor.run import _Stop
        from homekb.planning.priors import PriorModel
        from homekb.planning.search import places_within, plan_steps, problem, staged
        from homekb.planning.search_space import OPEN, SearchSpace

        goal, kb = self.goal, self.kb
        started = time.perf_counter()
        space = SearchSpace(kb)
        if not space.places:
            raise _Stop("failed", f"phase {self.index}: the map has no furniture to search")
        model = PriorModel(kb)
        places = None
        if goal.within is not None:
            try:
                places = places_within(space, goal.within)
            except ValueError as exc:
                raise _Stop("failed", f"phase {self.index}: {exc}") from exc
            self._area = (space, places)
        prob = problem(space, model, [goal.target], start=(self.robot.x, self.robot.y),
                       places=places)
        plan = plan_steps(prob, staged)
        self.ex._timing["planning"] += time.perf_counter() - started
        info = {"phase": self.index, "verb": goal.verb, "target": str(goal.target),
                "start": [round(v, 3) for v in self.start],
                "plan": [{"place": str(s.landmark), "action": s.action, "stage": s.stage}
                         for s, _, _ in plan],
                "searched": [], "found": None}
        self.report.searches.append(info)
        self.ex._say(f"search for {goal.name}: {len(plan)} places planned ("
                     + ", ".join(f"{s.action} {local_name(str(s.landmark))}"
                                 for s, _, _ in plan[:6]) + (" ..." if len(plan) > 6 else "")
                     + ")")
        generator = staged(prob)
        bound = min(self.ex.options.max_places, 4 * prob.n + 8)
        try:
            step = next(generator)
            while True:
                place = space.places[step.place]
                entry = self._search_place(place, step.stage, place.action == OPEN, space)
                info["searched"].append(entry)
                if self.found is not None:
                    info["found"] = {"object": str(self.found), "place": str(self.found_at),
                                     "position": [round(float(v), 4) for v in
                                                  self.kb.pose(self.found)[:3, 3]]}
                    break
                if "skipped" in entry:
                    # the strategy takes no "not looked at": its answer (nothing found)
                    # marks the place visited, so it is not tried again in this search
                    entry["note"] = ("not looked at (" + entry["skipped"] + "); the "
                                     "strategy moved on without it")
                    self.ex._say(f"{local_name(str(place.landmark))} not looked at "
                                 f"({entry['skipped']}): skipped")
                if len(info["searched"]) >= bound:
                    raise _Stop("gave-up", f"phase {self.index}: {goal.name} not found after "
                                f"{len(info['searched'])} places (the bound): "
                                + self._searched_text(info))
                step = generator.send(set())
        except StopIteration:
            pass
        if self.found is None:
            still = [local_name(str(c)) for c in dict.fromkeys(self.opened)
                     if self._open_share(c) > 0.05]
            raise _Stop("failed", f"phase {self.index}: {goal.name} not found: "
                        + self._searched_text(info) + "; the KB records where it was not "
                        "seen" + (f"; left open: {', '.join(still)}" if still else ""))
        self.ex._say(f"found {local_name(str(self.found))} at "
                     f"{local_name(str(self.found_at))}")
        if goal.verb == BRING:
            self._fetch()
            from homekb.planning.problem import is_opened

            for entry in info["searched"]:  # the drawer the fetch closed
                if URIRef(entry["place"]) in self.left_open:
                    entry["closed"] = not is_opened(kb, URIRef(entry["place"]))
        self.ex._search_checks[self.index] = self.unmet
        self.record.unmet = self.unmet()
        self.record.verified = not self.record.unmet

    @staticmethod
    def _searched_text(info: dict) -> str:
        """The places looked at, then apart those not looked at (not reached, not
        opened), which the search did not search."""
        entries = info["searched"]
        looked = [e for e in entries if "skipped" not in e]
        text = f"searched {len(looked)} places (" + ", ".join(
            f"{e['action']} {local_name(e['place'])}" for e in looked) + ")"
        skipped = [e for e in entries if "skipped" in e]
        if skipped:
            text += f"; {len(skipped)} not looked at (" + ", ".join(
                f"{e['action']} {local_name(e['place'])}: {e['skipped']}"
                for e in skipped) + ")"
        return text

    # ------------------------------------------------------------ one place
    def _search_place(self, place: Any, stage: str, closed: bool, space: Any) -> dict:
        landmark = place.landmark
        entry: dict[str, Any] = {"place": str(landmark), "action": place.action,
                                 "stage": stage, "reached": False, "opened": False,
                                 "closed": None, "looked": False, "seen": [],
                                 "not_seen": [], "found": False}
        if not self._go_to(place, space):
            entry["skipped"] = "unreached"
            return entry
        entry["reached"] = True
        contents: list[URIRef] = []
        if closed and self.world.articulation_of(landmark) is None:
            # the map's container opens through parts the simulated world does not move
            # as one (the IAI kitchen's island and its drawers): look at it from outside
            entry.update(action="inspect", planned="open",
                         note="no joint in the simulated world: looked at from outside")
            closed = False
        if closed:
            before = self._box(landmark)
            contents = sorted(o for o in self.kb.derived.subjects(IN, landmark)
                              if isinstance(o, URIRef))
            for _ in range(OPEN_TRIES):  # a handle the fingers missed: once more
                result = self._act("open", [landmark], lambda: self.prims.open(landmark))
                self.ex._sync([])
                share = self._open_share(landmark)
                if result.success or share >= LOOK_OPENED:
                    break
            if share > 0.02:
                self.opened.append(landmark)
                self._carry(contents, before, self._box(landmark))
            entry["opened"] = result.success
            if share < LOOK_OPENED:
                if share > 0.02:
                    entry["closed"] = self._close(landmark, contents, [])
                entry["skipped"] = "not opened"
                return entry
        seen = self._look(landmark, closed)
        entry["looked"] = True
        entry["seen"] = [local_name(k) for k in sorted(seen)]
        entry["not_seen"] = [local_name(str(o)) for o in self._missing]
        found = self._target_in(seen)
        if found is not None:
            self.found, self.found_at = found, landmark
            entry["found"] = True
        if closed:
            if found is not None and self.goal.verb == BRING and \
                    (found, IN, landmark) in self.kb.derived:
                self.left_open.append(landmark)  # the fetch takes it out, then closes it
            else:
                inside = [URIRef(k) for k in seen
                          if (URIRef(k), IN, landmark) in self.kb.derived]
                carried = [o for o in contents if str(o) not in seen]
                if found is not None and found in inside:
                    # the object searched for keeps the camera's estimate, moved with
                    # the front as the robot closes it: the verification then compares
                    # that belief with the simulation, not the simulation with itself
                    inside.remove(found)
                    carried.append(found)
                entry["closed"] = self._close(landmark, carried, inside)
        return entry

    def _go_to(self, place: Any, space: Any) -> bool:
        """Drive to the place's base place (unless within the executor's NEAR_PLACE)."""
        from homekb.executor.run import NEAR_PLACE

        base = space.basemap.places.get(place.unit)
        x, y = place.base
        if math.hypot(x - self.robot.x, y - self.robot.y) <= NEAR_PLACE:
            return True

        def drive() -> ActionResult:
            result = ActionResult("navigate", (), False, "no base place")
            if base is not None:
                result = self.prims.navigate((base.x, base.y, base.yaw))
            if not result.success:
                result = self.prims.navigate(place.landmark)  # in front of its KB box
            return result
        result = self._act("navigate", [place.landmark], drive)
        return result.success

    def _look(self, landmark: URIRef, opened: bool) -> dict[str, dict]:
        """Look at a place (``opened``: a container the search opened); update the KB with
        what was seen; the objects seen."""
        points = self._look_points(landmark, opened)
        seen: dict[str, dict] = {}

        def take(result: ActionResult, target: np.ndarray,
                 up: tuple[float, float, float] = (0.0, 0.0, 1.0)) -> None:
            messages.append(result.message)
            if "eye" in result.data:
                eye = result.data["eye"]
                if up != (0.0, 0.0, 1.0):  # looking straight down on target's height
                    target = np.array([eye[0], eye[1], float(target[2])])
                eyes.append((eye, [float(v) for v in target], up))
            for key, value in result.data.get("seen", {}).items():
                if key not in seen or value["pixels"] > seen[key]["pixels"]:
                    seen[key] = value

        messages: list[str] = []
        eyes: list[tuple[list[float], list[float], tuple[float, float, float]]] = []

        def look() -> ActionResult:
            blocked = False
            for k, point in enumerate(points):
                result = self.prims.look(point, above=CONTAINER_ABOVE if opened else
                                         CAMERA_ABOVE)
                take(result, point)
                blocked |= opened and k == 0 and bool(result.data.get("blocked"))
            how = f"{len(points)} looks"
            if blocked:  # deep and narrow (a tall pull-out): look down from the hand
                pose, size = self._box_and_size(landmark)
                down = self.prims.look_down(points[0], float(pose[2, 3] + size[2] / 2
                                                             + HAND_ABOVE), landmark)
                # the hand camera's image is upright along the robot's heading
                take(down, points[0], (math.cos(self.robot.yaw), math.sin(self.robot.yaw),
                                       0.0))
                how += ", then down from the hand"
            names = ", ".join(local_name(k) for k in sorted(seen)) or "nothing"
            return ActionResult("look", (local_name(str(landmark)),), True,
                                f"saw {names} ({how})", data={"looks": messages})

        self._act("look", [landmark], look)
        started = time.perf_counter()
        try:
            moved = self._observe(seen, landmark, eyes)
        finally:
            self.ex._timing["kb"] += time.perf_counter() - started
        last = self.report.steps[-1]
        last.observed["seen"] = {local_name(k): v for k, v in seen.items()}
        last.observed["moved_in_kb"] = moved
        last.observed["looks"] = messages
        last.observed["not_seen"] = [local_name(str(o)) for o in self._missing]
        found = self._target_in(seen)
        if found is not None:
            last.message += f"; found {local_name(str(found))}"
        return seen

    def _look_points(self, landmark: URIRef, opened: bool) -> list[np.ndarray]:
        """Where to point the camera: into a container (its floor, and the middle of a tall
        one), on a surface (its top, along its width when wide), both for a container
        without a door (a shelf: things stand in and on it)."""
        from homekb.kb.computables import relations_of

        pose, size = self._box_and_size(landmark)
        centre = pose[:3, 3]
        points = []
        inside = opened or relations_of(self.kb).is_container(landmark)
        if not opened:
            top = centre.copy()
            top[2] = centre[2] + size[2] / 2 + 0.05
            count = min(MAX_LOOKS, max(1, math.ceil(size[1] / LOOK_SPACING)))
            across = pose[:3, 1]
            span = size[1] / 2 - LOOK_SPACING / 3 if count > 1 else 0.0
            points += [top + across * s for s in np.linspace(-span, span, count)]
        if inside:
            floor = centre[2] - size[2] / 2
            middle = self._exposed_middle(landmark, pose, size) if opened else centre
            points.append(np.array([middle[0], middle[1], min(centre[2], floor + FLOOR_LOOK)]))
            if size[2] > 4 * FLOOR_LOOK:  # a tall cupboard, a fridge, a shelf: its middle too
                points.append(centre.copy())
        return points

    def _observe(self, seen: dict[str, dict], landmark: URIRef, eyes: list[tuple]
                 ) -> dict[str, list[float]]:
        """Write what a look saw into the KB; the objects given a new pose. An object the
        KB has at the place and no camera saw is recorded as not seen there when a
        camera had it in view: its believed position inside the image frame and no
        furniture in the line of sight (else it may be hidden: under the drawer above
        a drawer opened halfway, behind a door; or the camera never pointed at it)."""
        kb = self.kb
        moved: dict[str, list[float]] = {}
        with kb.transaction():
            for key, value in seen.items():
                obj = URIRef(key)
                estimate = np.asarray(value["position"], dtype=float)
                believed = kb.pose(obj)
                if believed is None or float(np.linalg.norm(
                        estimate - believed[:3, 3])) > SEEN_TOLERANCE:
                    pose = np.eye(4) if believed is None else believed.copy()
                    pose[:3, 3] = estimate
                    kb.set_pose(obj, pose)
                    moved[local_name(key)] = [round(float(v), 3) for v in estimate]
                monitor.forget_not_seen(kb, obj)
            self._missing = [o for o in self._believed_missing(landmark, seen)
                             if self._viewed(o, eyes)]
            for obj in self._missing:
                monitor.record_not_seen(kb, obj, [landmark], self.world.sim_time)
        kb.refresh()
        return moved

    def _viewed(self, obj: URIRef, eyes: list[tuple]) -> bool:
        """Whether some look had ``obj``'s believed position in its image frame and in
        an unobstructed line of sight ((eye, target, up) of each look)."""
        pose = self.kb.pose(obj)
        if pose is None:
            return False
        point = pose[:3, 3]
        return any(self.prims.in_frame(eye, target, point, up)
                   and self.prims.in_view(eye, point) for eye, target, up in eyes)

    def _believed_missing(self, landmark: URIRef, seen: dict[str, dict]) -> list[URIRef]:
        """Objects the KB has in or on ``landmark`` that the look did not see."""
        kb = self.kb
        believed = {o for rel in (IN, ON) for o in kb.derived.subjects(rel, landmark)
                    if isinstance(o, URIRef) and o in set(scene_graph(kb).objects())}
        return sorted((o for o in believed if str(o) not in seen), key=str)

    def _target_in(self, seen: dict[str, dict]) -> URIRef | None:
        if self.goal.instance:
            hit = self.goal.target if str(self.goal.target) in seen else None
            return hit if hit is not None and self._in_area(seen[str(hit)]) else None
        members = set(scene_graph(self.kb).instances_of(self.goal.target))
        hits = [URIRef(k) for k in seen if URIRef(k) in members and self._in_area(seen[k])]
        if not hits:
            return None
        return max(hits, key=lambda o: seen[str(o)]["pixels"])

    def _exposed_middle(self, container: URIRef, pose: np.ndarray, size: np.ndarray
                        ) -> np.ndarray:
        """The middle of the part of a pulled-out drawer that stands out of its carcass
        (the rest is under the drawer or counter above); a door's container: its centre."""
        from homekb.executor.world import PRISMATIC

        art = self.world.articulation_of(container)
        centre = pose[:3, 3].copy()
        if art is None or art.kind != PRISMATIC:
            return centre
        out = self.prims._outward(art)
        depth = float(np.abs(pose[:3, :3].T @ out) @ size)
        travel = min(max(self.world.joint_value(art) - art.limits[0], 0.0), depth)
        return centre + out * (depth - travel) / 2

    def _in_area(self, sighting: dict) -> bool:
        """Whether what the camera saw (its estimated position) lies where the search
        was told to look (``find X within PLACE``): in the room, or in one of the
        furniture's containers (inside its box, the footprint grown by ``AREA_MARGIN``)
        or on one of its surfaces (up to ``ABOVE_SURFACE`` over it). Without an area,
        anywhere in view counts; with one, a cup seen through the door in the next
        room is not what was asked for."""
        from homekb.planning.search_space import OPEN

        if self.goal.within is None or self._area is None:
            return True
        space, places = self._area
        point = np.asarray(sighting["position"], dtype=float)
        if any(space.places[i].room == self.goal.within for i in places):
            return space.room_at(point[:2]) == self.goal.within
        for i in places:
            pose, size = self._box_and_size(space.places[i].landmark)
            half = np.asarray(size, dtype=float) / 2
            local = pose[:3, :3].T @ (point - pose[:3, 3])
            if np.any(np.abs(local[:2]) > half[:2] + AREA_MARGIN) or local[2] < -half[2]:
                continue
            # in a container: below its top (what stands on the counter above a drawer is
            # not in the drawer); on a surface: up to ABOVE_SURFACE over it
            top = half[2] + (0.0 if space.places[i].action == OPEN else ABOVE_SURFACE)
            if local[2] <= top:
                return True
        return False

    # ------------------------------------------------------------ containers
    def _box(self, iri: URIRef) -> np.ndarray:
        return self._box_and_size(iri)[0]

    def _box_and_size(self, iri: URIRef) -> tuple[np.ndarray, np.ndarray]:
        return self.prims.current_box(iri)

    def _open_share(self, container: URIRef) -> float:
        art = self.world.articulation_of(container)
        if art is None:
            return 0.0
        low, high = art.limits
        return (self.world.joint_value(art) - low) / (high - low) if high > low else 0.0

    def _carry(self, objects: Iterable[URIRef], before: np.ndarray, after: np.ndarray) -> None:
        """Move the KB poses of objects believed in a container with its front."""
        motion = after @ np.linalg.inv(before)
        if np.allclose(motion, np.eye(4), atol=1e-4):
            return
        with self.kb.transaction():
            for obj in objects:
                pose = self.kb.pose(obj)
                if pose is not None:
                    self.kb.set_pose(obj, motion @ pose)
        self.kb.refresh()

    def _close(self, container: URIRef, believed: list[URIRef], seen_inside: list[URIRef]
               ) -> bool:
        """Close a container the search opened (``CLOSE_TRIES`` tries). In the
        KB, the objects ``believed`` inside (not seen, and the object found) move back
        with its front; the others ``seen_inside`` are read back from the simulation
        (the robot pushed them in)."""
        before = self._box(container)
        ok = False
        for _ in range(CLOSE_TRIES):
            result = self._act("close", [container], lambda: self.prims.close(container))
            if result.success:
                ok = True
                break
        self._carry([o for o in believed if o not in seen_inside], before,
                    self._box(container))
        self.ex._sync(seen_inside)
        return ok

    # ------------------------------------------------------------ bring
    def _fetch(self) -> None:
        """Take the found object into the hand (the household planner), then drive back."""
        from homekb.executor.run import _Stop
        from homekb.planning.navigation import START_IRI

        obj = self.found
        assert obj is not None
        try:
            self.ex._run_phase(self.report, self.index, f"(holding {local_name(str(obj))})",
                               record=self.record, closed=set(self.left_open), optimal=True)
        except _Stop:
            if self.robot.grasp is None:  # leave no container the search opened open
                for container in self.left_open:
                    if self._open_share(container) > 0.05:
                        self._close(container, [], [])
            raise
        x, y, yaw = self.start
        result = self._act("navigate", [START_IRI], lambda: self.prims.navigate((x, y, yaw)))
        self.ex._sync([])  # the object in the hand came along
        if not result.success:
            raise _Stop("failed", f"phase {self.index}: could not drive back to the start "
                        f"({x:.2f}, {y:.2f}): {result.message}", self.report.steps[-1])

    # ------------------------------------------------------------ verification
    def unmet(self) -> list[str]:
        """What does not hold in the simulation (see the module docstring)."""
        out = []
        obj = self.found
        if obj is None:
            return [f"{self.goal.name} was not found"]
        believed = self.kb.pose(obj)
        if obj in self.world.objects:
            truth = self.world.object_pose(obj)[:3, 3]
            off = math.inf if believed is None else float(np.linalg.norm(
                believed[:3, 3] - truth))
            if off > SEEN_TOLERANCE:
                out.append(f"the KB has {local_name(str(obj))} {off:.2f} m from where it is")
        for container in dict.fromkeys(self.opened):
            if self._open_share(container) > 0.05:
                out.append(f"{local_name(str(container))} was left open")
        if self.goal.verb == BRING:
            if obj not in monitor.held(self.kb):
                out.append(f"the hand does not hold {local_name(str(obj))}")
            x, y, _ = self.start
            away = math.hypot(self.robot.x - x, self.robot.y - y)
            if away > START_TOLERANCE:
                out.append(f"the robot is {away:.2f} m from where it started")
        return out

    # ------------------------------------------------------------ steps
    def _act(self, action: str, args: list[URIRef], body: Callable[[], ActionResult]
             ) -> ActionResult:
        """Run one search primitive as a recorded step."""
        from homekb.executor.run import StepRecord, _Stop, snapshot

        ex, report = self.ex, self.report
        if len(report.steps) >= ex.options.max_steps:
            raise _Stop("gave-up", f"the run reached its bound of {ex.options.max_steps} steps")
        number = len(report.steps) + 1
        step = StepRecord(number, self.index, action, [str(a) for a in args], "failed", 1, "",
                          0.0, 0.0, 0.0)
        report.steps.append(step)
        shots = ex.options.snapshots
        if shots is not None:
            step.snapshots["before"] = str(snapshot(self.world, self.robot,
                                                    shots / f"step{number:03d}-before.png"))
        sim0, wall0 = self.world.sim_time, time.perf_counter()
        try:
            result = body()
        finally:
            ex._timing["simulation"] += time.perf_counter() - wall0
            if shots is not None:
                step.snapshots["after"] = str(snapshot(self.world, self.robot,
                                                       shots / f"step{number:03d}-after.png"))
        step.outcome = "succeeded" if result.success else "failed"
        step.message = result.message
        step.observed["primitive"] = {"success": result.success}
        step.sim_seconds = self.world.sim_time - sim0
        step.elapsed = self.world.sim_time - ex._sim0
        step.wall_seconds = time.perf_counter() - wall0
        ex._progress(step)
        return result


__all__ = ["BRING", "CONTAINER_ABOVE", "FIND", "SEEN_TOLERANCE", "START_TOLERANCE",
           "SearchGoal", "SearchPhase", "parse_search_goal", "resolve_target"]
