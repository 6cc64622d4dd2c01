"""Object search strategies: where to look, in which order, and what opening is worth it.

A search runs on a :class:`SearchProblem`: the places of a home
(:class:`~homekb.planning.search_space.SearchSpace`), the targets' priors over them
(:class:`~homekb.planning.priors.PriorModel`), what the scene graph remembers (where
each target was last seen) and the fit of each target into each closed container.

A strategy is a generator: it yields :class:`Step` s (a place and ``inspect`` or
``open``) and is sent back the set of targets found so far, so it can change course
(the multi-object heuristic drops to single-object search once one is found). Run
it against a model world with :func:`simulate`, or with nothing found to list a
plan (:func:`plan_steps`). The strategies of MISSION.md:

* :func:`staged` (section 2, Stretch-Compose): (1) *spatial*: the last-seen place
  (the closest if several), inspecting its whole open volume, or opening it if it is
  a closed container; (2) *semantic*: furniture units ranked by the target's prior,
  visited in order, ``BATCH`` at a time, inspecting what is open; (3)
  *semantic-geometric*: then the concealed spaces of the visited units, but only those
  the target fits into (:func:`homekb.kb.fit.fits` for a known object, else
  :func:`~homekb.kb.fit.orientation_that_fits` on the class's typical size and the
  free volume), by prior. ``geometric=False`` is the semantic-only baseline (every
  concealed space of a visited unit, in the same order);
* :func:`room_first` (section 3): the room with the largest summed prior first, its
  places by the trade-off ``Dist / P``, then the next room;
* :func:`multi_object` (section 4): greedy on ``H(L) = Dist(A, L) / (alpha P(T1|L) + beta
  P(T2|L))``, priors renormalised over the places not yet looked at, a found target's
  term dropped (single-object search from then on); with ``mode="region"`` it drives
  to observable regions instead of base places. ``Dist`` is the path length; for a
  closed container, which the papers' landmarks never are, the extra time of opening
  it is added in metres at the robot's speed (:func:`effort`);
* :func:`rollout`: ``H`` improved by one-step lookahead on the expected search cost:
  at each step the ``ROLLOUT_K`` best places by ``H`` are each costed as "go there,
  then ``H``'s choices for ``ROLLOUT_HORIZON`` steps, then the order kept so far", by
  the exact expected cost of a fixed order for independent targets
  (:func:`fixed_order_cost`), against the kept order itself; re-planned after every
  step. Under the model it never costs more than ``H``'s own order (see the function).

Every strategy looks at the last-seen place first when the scene graph has one (the
spatial stage is a property of the map, not of the ordering), skips closed
containers none of the remaining targets fits into until everything else was seen,
and then looks there too (a typical size can be wrong), so every strategy is
complete. Baselines are in :mod:`homekb.planning.baselines`.

:func:`ptpo_position` is the post-task position optimisation of section 4.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Generator, Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np
from rdflib import URIRef

from homekb.kb.computables import IN, relations_of
from homekb.kb.fit import FILL_LIMIT, WALL_CLEARANCE, fits, object_size, orientation_that_fits
from homekb.kb.namespaces import local_name
from homekb.kb.observe import not_seen
from homekb.kb.scene_graph import scene_graph
from homekb.kb.store import KnowledgeBase
from homekb.planning.priors import D_MIN, PriorModel, Target
from homekb.planning.search_space import BASE, INSPECT, OPEN, REGION, SearchSpace

#: Furniture units visited per round of the semantic stage (the paper's top 3).
BATCH = 3
#: The belief a target is still where it was last seen (for expected costs only).
LAST_SEEN_WEIGHT = 0.5

SPATIAL, SEMANTIC, GEOMETRIC, SWEEP = "spatial", "semantic", "semantic-geometric", "sweep"

Strategy = Callable[["SearchProblem"], Generator["Step", set[int], None]]


@dataclass(frozen=True)
class Step:
    """One action of a search: at a place, ``inspect`` or ``open``; the stage it belongs to."""

    place: int
    landmark: URIRef
    action: str
    stage: str
    note: str = ""


@dataclass
class SearchProblem:
    """Everything a strategy needs (see the module docstring); build with :func:`problem`."""

    space: SearchSpace
    model: PriorModel
    targets: list[Target]
    priors: np.ndarray          # (targets, places), each row sums to 1
    weights: np.ndarray         # priority weights alpha, beta, ...
    start: tuple[float, float]
    memory: list[int | None]    # last-seen place per target
    fit: np.ndarray             # (targets, places): may the target be there?
    fit_reason: list[list[str]]
    mode: str = BASE
    allowed: np.ndarray | None = None   # (places,): where the search may look at all

    @property
    def n(self) -> int:
        return len(self.space.places)

    def arrive(self, place: int, position: Sequence[float], action: str
               ) -> tuple[float, tuple[float, float]]:
        """Path length from ``position`` to act at ``place``, and where the robot stops."""
        mode = self.mode if action == INSPECT else BASE
        length, point = self.space.arrival(position, place, mode)
        if point is None:
            return math.inf, (float(position[0]), float(position[1]))
        return length, point

    def action(self, place: int) -> str:
        return self.space.places[place].action


def _contents(kb) -> dict[URIRef, list[tuple[URIRef, float]]]:
    """What each container holds now (``in-ContGeneric``), with the volumes."""
    relations_of(kb).refresh()
    found: dict[URIRef, list[tuple[URIRef, float]]] = {}
    for inner, container in kb.derived.subject_objects(IN):
        size = object_size(kb, inner)
        if size is not None:
            found.setdefault(container, []).append((inner, size[0] * size[1] * size[2]))
    return found


def _fits_hypothetical(target: Target, container: URIRef, size: Sequence[float] | None,
                       contents: list[tuple[URIRef, float]],
                       ignore: frozenset[URIRef] = frozenset()) -> tuple[bool, str]:
    """Whether a target of the class's typical size fits the container (of ``size``, with
    ``contents``) now; objects in ``ignore`` are taken to be elsewhere."""
    if target.size is None:
        return True, "no size known: cannot rule it out"
    if size is None:
        return True, "container has no size"
    interior = tuple(max(0.0, v - WALL_CLEARANCE) for v in size)
    orientation = orientation_that_fits(target.size, interior, target.may_lie)
    if orientation is None:
        return False, (f"{target.name()} ({' x '.join(f'{v:.2f}' for v in target.size)} m) "
                       f"does not fit {local_name(str(container))}'s interior "
                       f"({' x '.join(f'{v:.2f}' for v in interior)} m)")
    used = sum(v for obj, v in contents if obj not in ignore)
    free = FILL_LIMIT * interior[0] * interior[1] * interior[2] - used
    volume = target.size[0] * target.size[1] * target.size[2]
    if volume > free:
        return False, f"{local_name(str(container))} has {max(free, 0) * 1000:.1f} l free"
    return True, f"fits {orientation}"


def fit_table(space: SearchSpace, targets: Sequence[Target],
              ignore: Iterable[URIRef] = ()) -> tuple[np.ndarray, list[list[str]]]:
    """(targets, places) booleans: inspect places always; a closed container when the
    target fits into it (the fit test of :mod:`homekb.kb.fit`), with the reasons.
    Objects in ``ignore`` are taken to be absent from the map."""
    ignored = frozenset(ignore)
    kb = space.kb
    contents = _contents(kb)
    table = np.ones((len(targets), len(space.places)), dtype=bool)
    reasons = [["" for _ in space.places] for _ in targets]
    for t, target in enumerate(targets):
        for place in space.places:
            if place.action != OPEN:
                continue
            if target.instance is not None and target.size is not None:
                answer = fits(kb, target.instance, place.landmark)
                ok, why = answer.fits, answer.reason
            else:
                ok, why = _fits_hypothetical(target, place.landmark, place.interior,
                                             contents.get(place.landmark, []), ignored)
            table[t, place.index] = ok
            reasons[t][place.index] = why
    return table, reasons


def last_seen_place(space: SearchSpace, target: Target, start: Sequence[float]
                    ) -> int | None:
    """The place where the scene graph last saw the target (the closest of its instances
    for a class), skipping places where it was recorded as not seen."""
    sg = scene_graph(space.kb)
    if target.instance is not None:
        instances = [target.instance]
    elif target.cls is not None:
        instances = sg.instances_of(target.cls)
    else:
        return None
    best, best_d = None, math.inf
    dist = space.distances_to(start, BASE)
    for inst in instances:
        if inst not in sg.graph:
            continue
        landmark = sg.landmark_of(inst)
        if landmark is None or landmark not in space.index:
            continue
        if landmark in set(not_seen(space.kb, inst)):
            continue
        i = space.index[landmark]
        if dist[i] < best_d - 1e-9:
            best, best_d = i, float(dist[i])
    return best


def resolve_area(kb: KnowledgeBase, text: str, source: str | None = None) -> URIRef:
    """The room or piece of furniture a search is restricted to, by its map name
    (``LivingRoom1``); a thing, or a name the map lacks, is an input error."""
    from homekb.kb.errors import InputError
    from homekb.kb.names import resolve

    iri = resolve(kb, text.strip(), kind="room or furniture")
    if iri in set(scene_graph(kb).objects()):
        raise InputError(f"{local_name(str(iri))} is a thing, not a room or furniture to "
                         "search within", source=source)
    return iri


def places_within(space: SearchSpace, where: URIRef) -> list[int]:
    """The places a search restricted to ``where`` may look at: those of a room, or a
    piece of furniture and its parts (a cupboard's drawers), or the one place itself.
    Raises ``ValueError`` when ``where`` holds none of the home's places."""
    from homekb.kb.verify import wholes

    found = [p.index for p in space.places
             if where in (p.room, p.unit, p.landmark) or where in wholes(space.kb, p.landmark)]
    if not found:
        raise ValueError(f"{local_name(str(where))} is no room or furniture with places to "
                         "search")
    return found


def problem(space: SearchSpace, model: PriorModel, targets: Sequence[str | URIRef | Target],
            weights: Sequence[float] | None = None, start: Sequence[float] | None = None,
            memory: bool | Sequence[int | None] = True, mode: str = BASE,
            ignore: Iterable[URIRef] = (), places: Iterable[int] | None = None
            ) -> SearchProblem:
    """A :class:`SearchProblem` for the targets (phrases, classes, individuals).

    ``weights``: the priority of each target (alpha, beta; default equal). ``memory``:
    True to take last-seen places from the scene graph, False for none, or one place
    index (or None) per target. ``mode``: ``base`` or ``region`` (observable regions).
    ``ignore``: map objects to treat as absent (they take no room in containers).
    ``places``: look only at these places (priors renormalised over them).
    """
    resolved = [model.target(t) for t in targets]
    if not resolved:
        raise ValueError("a search needs at least one target")
    if model.landmarks != [p.landmark for p in space.places]:
        raise ValueError("the prior model and the search space describe different homes")
    priors = np.array([model.prior(t).values for t in resolved]).reshape(len(resolved), -1)
    w = np.ones(len(resolved)) if weights is None else np.asarray(weights, dtype=float)
    if len(w) != len(resolved) or np.any(w < 0) or not np.any(w > 0):
        raise ValueError("give one non-negative priority weight per target, not all zero")
    origin = tuple(float(v) for v in (start if start is not None else space.start()))
    if memory is True:
        remembered = [last_seen_place(space, t, origin) for t in resolved]
    elif memory is False:
        remembered = [None] * len(resolved)
    else:
        remembered = list(memory)
    table, reasons = fit_table(space, resolved, ignore)
    allowed = None
    if places is not None:
        allowed = np.zeros(len(space.places), dtype=bool)
        allowed[list(places)] = True
        priors = priors * allowed
        sums = priors.sum(axis=1, keepdims=True)
        priors = np.divide(priors, sums, out=np.zeros_like(priors), where=sums > 0)
        remembered = [m if m is not None and allowed[m] else None for m in remembered]
    return SearchProblem(space, model, resolved, priors, w, origin, remembered, table,
                         reasons, mode, allowed)


# ------------------------------------------------------------ strategy helpers
class _Walker:
    """Shared state of a running strategy: position, visited places, found targets."""

    def __init__(self, prob: SearchProblem) -> None:
        self.p = prob
        self.position = prob.start
        self.visited: set[int] = set()
        self.found: set[int] = set()
        space = prob.space
        self._seen = np.zeros(prob.n, dtype=bool)
        self._open = np.array([pl.reachable for pl in space.places], dtype=bool)
        if prob.allowed is not None:
            self._open &= prob.allowed
        self._inspect = np.array([pl.action == INSPECT for pl in space.places], dtype=bool)
        self._mask: np.ndarray | None = None

    @property
    def remaining(self) -> list[int]:
        return [t for t in range(len(self.p.targets)) if t not in self.found]

    @property
    def done(self) -> bool:
        return len(self.found) >= len(self.p.targets)

    def step(self, place: int, stage: str, note: str = ""
             ) -> Generator[Step, set[int], None]:
        """Yield one step, then move the walker there and take in what was found."""
        action = self.p.action(place)
        found = yield Step(place, self.p.space.places[place].landmark, action, stage, note)
        _, self.position = self.p.arrive(place, self.position, action)
        self.visited.add(place)
        self._seen[place] = True
        self._mask = None
        if found:
            self.found |= set(found)

    def candidates(self) -> np.ndarray:
        """Places that are reachable, allowed, not yet visited, and (closed containers)
        fit some remaining target (a boolean array)."""
        if self._mask is None:
            rem = self.remaining
            fits_any = self.p.fit[rem].any(axis=0) if rem else np.zeros(self.p.n, dtype=bool)
            self._mask = self._open & ~self._seen & fits_any
        return self._mask

    def candidate(self, place: int) -> bool:
        """Whether ``place`` is one of :meth:`candidates`."""
        return bool(self.candidates()[place])

    def left(self) -> np.ndarray:
        """Reachable, allowed places not yet visited (fitting or not)."""
        return self._open & ~self._seen

    def posterior(self, t: int) -> np.ndarray:
        """Target ``t``'s prior renormalised over the places not yet looked at."""
        values = np.where(self._seen, 0.0, self.p.priors[t])
        total = values.sum()
        return values / total if total > 0 else values

    def combined(self) -> np.ndarray:
        """The weighted posterior of the remaining targets."""
        total = np.zeros(self.p.n)
        for t in self.remaining:
            total += self.p.weights[t] * self.posterior(t)
        return total

    def distances(self) -> np.ndarray:
        """Path length from here to every place, approached as its action needs."""
        base = self.p.space.distances_to(self.position, BASE)
        if self.p.mode == REGION:
            region = self.p.space.distances_to(self.position, REGION)
            return np.where(self._inspect, region, base)
        return base

    def memory_steps(self) -> Generator[Step, set[int], None]:
        """The spatial stage: each remaining target's last-seen place."""
        for t in list(self.remaining):
            place = self.p.memory[t]
            if place is None or place in self.visited or t in self.found:
                continue
            yield from self.step(place, SPATIAL, f"last seen: {self.p.targets[t].name()}")

    def sweep(self) -> Generator[Step, set[int], None]:
        """Whatever is left, nearest first (containers no remaining target fits last)."""
        while not self.done:
            left = self.left()
            if not left.any():
                return
            fitting = self.candidates()
            pool = fitting if fitting.any() else left
            d = np.where(pool, self.distances(), np.inf)
            nxt = int(np.argmin(d))
            yield from self.step(nxt, SWEEP, "" if fitting.any() else
                                 "does not fit: last resort")


# ------------------------------------------------------------------ strategies
def staged(prob: SearchProblem, geometric: bool = True, batch: int = BATCH
           ) -> Generator[Step, set[int], None]:
    """Section 2's three stages (see the module docstring)."""
    walker = _Walker(prob)
    yield from walker.memory_steps()
    space = prob.space
    units = list(space.units)
    prior = prob.weights @ prob.priors / prob.weights.sum()
    start_d = space.distances_to(prob.start, BASE)
    score = {u: float(sum(prior[i] for i in space.units[u])) for u in units}
    order = sorted(units, key=lambda u: (-score[u], min(start_d[i] for i in space.units[u]),
                                         str(u)))
    for k in range(0, len(order), batch):
        if walker.done:
            return
        group = order[k:k + batch]
        for unit in group:  # stage 2: what is open
            for i in sorted(space.units[unit], key=lambda i: (-prior[i], i)):
                if walker.done:
                    return
                if space.places[i].action == INSPECT and walker.candidate(i):
                    yield from walker.step(i, SEMANTIC)
        for unit in group:  # stage 3: concealed spaces it fits into
            for i in sorted(space.units[unit], key=lambda i: (-prior[i], i)):
                if walker.done:
                    return
                if space.places[i].action != OPEN or i in walker.visited:
                    continue
                if not space.places[i].reachable or (
                        prob.allowed is not None and not prob.allowed[i]):
                    continue
                if geometric and not walker.candidate(i):
                    continue
                yield from walker.step(i, GEOMETRIC if geometric else SEMANTIC)
    yield from walker.sweep()


def semantic_only(prob: SearchProblem) -> Generator[Step, set[int], None]:
    """The semantic-only baseline: :func:`staged` without geometric pruning."""
    return staged(prob, geometric=False)


def effort(prob: SearchProblem, distances: np.ndarray) -> np.ndarray:
    """The ``Dist`` of the trade-off heuristics: path length to each place plus, for a
    closed container, the extra time of opening it over looking, in metres at the
    robot's speed. With only visible landmarks (the papers' setting) it is the path
    length itself."""
    extra = getattr(prob, "_effort_extra", None)
    if extra is None:
        cost = prob.space.cost
        extra = np.array([(cost.open - cost.inspect) * cost.speed if p.action == OPEN else 0.0
                          for p in prob.space.places])
        prob._effort_extra = extra  # type: ignore[attr-defined]
    return distances + extra


def _greedy_tradeoff(walker: _Walker, allowed: Iterable[int] | None = None
                     ) -> int | None:
    """The candidate place minimising ``Dist / (sum_t w_t P_t)`` (zero prior: last, nearest),
    ``Dist`` being :func:`effort`."""
    mask = walker.candidates()
    if allowed is not None:
        within = np.zeros(walker.p.n, dtype=bool)
        within[list(allowed)] = True
        mask = mask & within
    if not mask.any():
        return None
    d = effort(walker.p, walker.distances())
    combined = walker.combined()
    positive = mask & (combined > 0)
    if positive.any():
        h = np.where(positive, np.maximum(d, 1e-6) / np.where(positive, combined, 1.0), np.inf)
    else:
        h = np.where(mask, d, np.inf)
    return int(np.argmin(h))


def multi_object(prob: SearchProblem) -> Generator[Step, set[int], None]:
    """Section 4's heuristic ``H = Dist / (alpha P1 + beta P2)``, greedy, dropping found
    targets' terms."""
    walker = _Walker(prob)
    yield from walker.memory_steps()
    while not walker.done:
        nxt = _greedy_tradeoff(walker)
        if nxt is None:
            break
        yield from walker.step(nxt, SEMANTIC)
    yield from walker.sweep()


def room_first(prob: SearchProblem) -> Generator[Step, set[int], None]:
    """Section 3: rooms by summed prior, within a room by ``Dist / P``."""
    walker = _Walker(prob)
    yield from walker.memory_steps()
    space = prob.space
    rooms = sorted({p.room for p in space.places}, key=str)
    while not walker.done:
        combined = walker.combined()
        mass = {r: sum(combined[p.index] for p in space.places
                       if p.room == r and walker.candidate(p.index)) for r in rooms}
        open_rooms = [r for r in rooms if any(walker.candidate(p.index) for p in space.places
                                              if p.room == r)]
        if not open_rooms:
            break
        room = max(open_rooms, key=lambda r: (mass[r], str(r)))
        members = [p.index for p in space.places if p.room == room]
        while not walker.done:
            nxt = _greedy_tradeoff(walker, members)
            if nxt is None:
                break
            yield from walker.step(nxt, SEMANTIC, f"room {local_name(str(room))}")
    yield from walker.sweep()


# ------------------------------------------------------- expected-cost rollout
#: Candidates (the best by ``H``) whose expected cost the rollout computes at each step.
ROLLOUT_K = 5
#: Steps of ``H`` a candidate's rollout follows before the kept order takes over. K and
#: the horizon bound the planning time (a full plan on the benchmark's 101-landmark home
#: in < 50 ms; ``horizon=None``, H to the end, takes 2-3 times as long). K was set before
#: any result; horizons 1, 10 and None gave two-object distances within 10% of each other.
ROLLOUT_HORIZON = 10


def fixed_order_cost(seconds: Sequence[float], masses: np.ndarray,
                     weights: Sequence[float] | None = None) -> float:
    """Expected cost of following a fixed order of places, targets independent.

    ``seconds[k]``: the cost of step ``k`` (driving there and acting); ``masses[t, k]``:
    the probability that target ``t`` is at step ``k``'s place (its belief over the
    order's places; a row may sum to less than 1 when it may be elsewhere). With
    ``F_t(k)`` the mass of target ``t`` over steps ``0..k``:

    * equal (or no) weights: ``E[time until every target is found] = sum_k seconds[k] *
      (1 - prod_t F_t(k-1))``, ``F_t(-1) = 0``;
    * unequal priority weights: the weighted mean of the targets' expected times,
      ``sum_t w_t sum_k seconds[k] (1 - F_t(k-1)) / sum_t w_t``.

    O(targets x steps).
    """
    c = np.asarray(seconds, dtype=float)
    m = np.atleast_2d(np.asarray(masses, dtype=float))
    before = np.zeros_like(m)
    if m.shape[1] > 1:
        before[:, 1:] = np.cumsum(m, axis=1)[:, :-1]
    w = None if weights is None else np.asarray(weights, dtype=float)
    if w is None or w.max() - w.min() <= 1e-12 * w.max():
        return float(np.sum(c * (1.0 - np.prod(before, axis=0))))
    return float(np.sum(w[:, None] * c[None, :] * (1.0 - before)) / w.sum())


class _Rollout:
    """The arrays a rollout needs, from the problem's distance fields (cell-major)."""

    def __init__(self, prob: SearchProblem) -> None:
        space = prob.space
        cost = space.cost
        self.p = prob
        self.speed = cost.speed
        self.base = space._mode_fields(BASE)
        self.region = space._mode_fields(REGION) if prob.mode == REGION else None
        self.inspect = np.array([pl.action == INSPECT for pl in space.places], dtype=bool)
        self.act = np.array([cost.action(pl.action) for pl in space.places])
        self.extra = effort(prob, np.zeros(prob.n))
        # with base places only, the robot stands at the same cell after acting at a
        # place wherever it came from: place-to-place path lengths are one matrix
        self.matrix = None
        if self.region is None:
            cells = np.array([space.cell_of(pl.base) for pl in space.places], dtype=np.int64)
            self.matrix = self.base[0][cells]

    def rows(self, cells: np.ndarray, idx: np.ndarray) -> np.ndarray:
        """Path lengths from each cell to the places ``idx`` (as each is approached)."""
        d = self.base[0][cells[:, None], idx[None, :]]
        if self.region is not None:
            d = np.where(self.inspect[idx][None, :], self.region[0][cells[:, None], idx[None, :]],
                         d)
        return d

    def arrive(self, cells: np.ndarray, places: np.ndarray) -> np.ndarray:
        """The cells reached acting at ``places[k]`` from ``cells[k]``."""
        nxt = self.base[1][cells, places]
        if self.region is not None:
            nxt = np.where(self.inspect[places], self.region[1][cells, places], nxt)
        return nxt

    def seconds(self, cells: np.ndarray, idx: np.ndarray, orders: np.ndarray
                ) -> np.ndarray:
        """Seconds of each step of each row of ``orders`` (positions into ``idx``), row
        ``k`` starting from ``cells[k]``."""
        k, length = orders.shape
        out = np.zeros((k, length))
        if length == 0:
            return out
        ar = np.arange(k)
        if self.matrix is not None:
            d = np.empty((k, length))
            d[:, 0] = self.rows(cells, idx)[ar, orders[:, 0]]
            if length > 1:
                d[:, 1:] = self.matrix[idx[orders[:, :-1]], idx[orders[:, 1:]]]
        else:
            d = np.empty((k, length))
            for s in range(length):
                places = idx[orders[:, s]]
                d[:, s] = self.rows(cells, idx)[ar, orders[:, s]]
                cells = self.arrive(cells, places)
        return np.where(np.isfinite(d), d, 0.0) / self.speed + self.act[idx[orders]]

    def beliefs(self, walker: _Walker, idx: np.ndarray) -> np.ndarray:
        """(remaining targets, candidates): each remaining target's prior over the
        candidate places it fits, renormalised (uniform there if its prior is zero)."""
        out = []
        for t in walker.remaining:
            support = self.p.fit[t, idx]
            b = np.where(support, self.p.priors[t, idx], 0.0)
            total = b.sum()
            if total <= 0 and support.any():
                b, total = support.astype(float), float(support.sum())
            out.append(b / total if total > 0 else b)
        return np.array(out).reshape(len(out), len(idx))

    def h_orders(self, walker: _Walker, idx: np.ndarray, firsts: np.ndarray,
                 horizon: int | None = None, tail: np.ndarray | None = None,
                 exact: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """For each first place (positions into ``idx``), the order that visits it and
        then follows ``H``'s greedy choices if nothing more is found, for ``horizon``
        steps in all, then the places left in the order ``tail`` (without a ``tail``:
        ``H`` to the end); every candidate once. Returns (K, m) positions into ``idx``
        and the (K, m) seconds of the steps. ``exact``: renormalise as
        :meth:`_Walker.combined` does, so that ties between like places (drawers of
        one chest) break as in :func:`multi_object` (slower); else by subtraction."""
        prob = self.p
        k, m = len(firsts), len(idx)
        steps = m if tail is None or horizon is None else min(m, max(1, horizon))
        rem = walker.remaining
        w = prob.weights[rem]
        # H's renormalisation over the places not yet looked at, computed as
        # :meth:`_Walker.combined` computes it (ties between like places break alike)
        unseen = [np.tile(np.where(walker._seen, 0.0, prob.priors[t]), (k, 1)) for t in rem]
        masses = np.array([u.sum(axis=1) for u in unseen]).reshape(len(rem), k)   # (T, K)
        p_idx = prob.priors[rem][:, idx]                                  # (T, m)
        cells = np.full(k, walker.p.space.cell_of(walker.position), dtype=np.int64)
        blocked = np.zeros((k, m))                                        # inf: visited
        orders = np.zeros((k, m), dtype=np.int64)
        seconds = np.zeros((k, m))
        ar = np.arange(k)
        extra = self.extra[idx][None, :]
        act = self.act[idx]
        sub = self.matrix[np.ix_(idx, idx)] if self.matrix is not None and steps > 1 else None
        if sub is not None:
            sub_e = np.maximum(sub + extra, 1e-6)
        j = firsts
        d = self.rows(cells, idx)
        for step in range(steps):
            if step > 0:
                prev = j
                if sub is None:
                    d = self.rows(cells, idx)
                    e = np.maximum(d + extra, 1e-6)
                else:
                    e = sub_e[prev]
                if not exact and masses.min() > 0:
                    comb = (w[None, :] / masses.T) @ p_idx                 # (K, m)
                else:
                    comb = np.zeros((k, m))
                    for t in range(len(rem)):
                        total = (unseen[t].sum(axis=1) if exact else masses[t])[:, None]
                        comb += w[t] * np.divide(p_idx[t], total, out=np.zeros((k, m)),
                                                 where=total > 0)
                if comb.min() > 0:
                    h = e / comb
                    h += blocked
                    j = np.argmin(h, axis=1)
                else:
                    h = np.divide(e, comb, out=np.full((k, m), np.inf), where=comb > 0)
                    h += blocked
                    j = np.argmin(h, axis=1)
                    stuck = ~np.isfinite(h[ar, j])
                    if stuck.any():  # no prior left on any place: the nearest next
                        j = np.where(stuck, np.argmin(e + blocked, axis=1), j)
                dj = d[ar, j] if sub is None else sub[prev, j]
            else:
                dj = d[ar, j]
            seconds[:, step] = np.where(np.isfinite(dj), dj, 0.0) / self.speed + act[j]
            orders[:, step] = j
            if sub is None or step == 0:
                cells = self.arrive(cells, idx[j])
            blocked[ar, j] = np.inf
            if exact:
                for t in range(len(rem)):
                    unseen[t][ar, idx[j]] = 0.0
            else:
                masses = masses - p_idx[:, j]
        avail = ~np.isinf(blocked)
        if steps < m:
            left = avail[:, tail]
            rest = np.broadcast_to(tail, (k, m))[left].reshape(k, m - steps)
            orders[:, steps:] = rest
            if self.matrix is not None:
                prev = idx[orders[:, steps - 1:m - 1]]
                d = self.matrix[prev, idx[rest]]
                seconds[:, steps:] = (np.where(np.isfinite(d), d, 0.0) / self.speed
                                      + self.act[idx[rest]])
            else:
                seconds[:, steps:] = self.seconds(cells, idx, rest)
        return orders, seconds


def _h_ranking(walker: _Walker, idx: np.ndarray) -> np.ndarray:
    """The candidate places ``idx`` ranked by ``H`` (positions into ``idx``, best first),
    as :func:`_greedy_tradeoff` ranks them."""
    d = effort(walker.p, walker.distances())[idx]
    combined = walker.combined()[idx]
    positive = combined > 0
    if positive.any():
        h = np.where(positive, np.maximum(d, 1e-6) / np.where(positive, combined, 1.0), np.inf)
    else:
        h = d
    return np.argsort(h, kind="stable")


def _costs(orders: np.ndarray, seconds: np.ndarray, beliefs: np.ndarray,
           weights: np.ndarray) -> np.ndarray:
    """:func:`fixed_order_cost` of each row of ``orders`` (positions into the candidates)."""
    masses = beliefs[:, orders]                                     # (T, K, m)
    before = np.zeros_like(masses)
    before[:, :, 1:] = np.cumsum(masses, axis=2)[:, :, :-1]
    if weights.max() - weights.min() <= 1e-12 * weights.max():
        return np.sum(seconds * (1.0 - np.prod(before, axis=0)), axis=1)
    return np.einsum("t,km,tkm->k", weights, seconds, 1.0 - before) / weights.sum()


def rollout(prob: SearchProblem, k: int = ROLLOUT_K, horizon: int | None = ROLLOUT_HORIZON
            ) -> Generator[Step, set[int], None]:
    """One-step lookahead on the expected search cost over a kept order built by ``H``.

    The robot keeps an order of every candidate place: at the start, and whenever a
    target is found, the order ``H`` (:func:`multi_object`) would follow if nothing more
    were found (or the rest of the order kept so far, without places only a found
    target fits, when that is cheaper). At each step, for each of the ``k`` best
    candidates by ``H``, it costs the order "go there, follow ``H``'s choices for
    ``horizon`` steps in all, then the kept order's remaining places" (``horizon=None``:
    ``H`` to the end) exactly by :func:`fixed_order_cost` (seconds of the cost model;
    beliefs: each remaining target's prior over the candidate places it fits,
    renormalised over those not yet looked at), and the kept order itself; it goes to
    the first place of the cheapest and keeps the rest. It re-plans after every step.
    The kept order is always one of the options, so under the model the expected cost
    never exceeds that of ``H``'s own order from the start (a fortified rollout; with
    observable regions only nearly: dropping a place from an order there need not shorten
    it). ``H`` itself re-plans after a find, which its order does not: against ``H`` there
    is no such bound. Equal weights minimise the expected time until every target is
    found; unequal priority weights the weighted mean of the targets' expected times
    (what a priority asks for: the first target sooner), both exact in O(places).
    """
    walker = _Walker(prob)
    yield from walker.memory_steps()
    ctx = _Rollout(prob)
    kept: list[int] = []
    found = -1
    while not walker.done:
        mask = walker.candidates()
        idx = np.flatnonzero(mask)
        if not len(idx):
            break
        w = prob.weights[walker.remaining]
        b = ctx.beliefs(walker, idx)
        pos = np.full(prob.n, -1, dtype=np.int64)
        pos[idx] = np.arange(len(idx))
        kept = [i for i in kept if mask[i]]
        cell = np.array([prob.space.cell_of(walker.position)], dtype=np.int64)
        if len(walker.found) != found or len(kept) != len(idx):
            # at the start or after a find: H's own order from here, unless the rest of
            # the kept order is cheaper
            first = _h_ranking(walker, idx)[:1]
            order, secs = ctx.h_orders(walker, idx, first, exact=True)
            h_cost = _costs(order, secs, b, w)[0]
            if len(kept) == len(idx):
                tail = pos[np.array(kept)][None, :]
                if _costs(tail, ctx.seconds(cell, idx, tail), b, w)[0] > h_cost:
                    kept = [int(idx[q]) for q in order[0]]
            else:
                kept = [int(idx[q]) for q in order[0]]
            found = len(walker.found)
        tail = pos[np.array(kept)]
        kept_cost = _costs(tail[None, :], ctx.seconds(cell, idx, tail[None, :]), b, w)[0]
        firsts = _h_ranking(walker, idx)[:max(1, k)]
        orders, secs = ctx.h_orders(walker, idx, firsts, horizon, tail)
        costs = _costs(orders, secs, b, w)
        best = int(np.argmin(costs))
        if kept_cost <= costs[best] + 1e-9:
            note = f"rollout: kept order, expected {kept_cost:.0f} s"
        else:
            kept = [int(idx[q]) for q in orders[best]]
            note = f"rollout: expected {costs[best]:.0f} s"
        nxt, kept = kept[0], kept[1:]
        yield from walker.step(nxt, SEMANTIC, note)
    yield from walker.sweep()

STRATEGIES: dict[str, Strategy] = {
    "staged": staged,
    "semantic-only": semantic_only,
    "room-first": room_first,
    "multi-object": multi_object,
    "rollout": rollout,
}


# -------------------------------------------------------------- running them
@dataclass
class Outcome:
    """A simulated search: what was done, how far and how long, what was found when."""

    steps: list[Step] = field(default_factory=list)
    found_at: list[int | None] = field(default_factory=list)   # step index per target
    distance: float = 0.0
    time: float = 0.0
    opened: int = 0
    inspected: int = 0
    distance_when_found: list[float | None] = field(default_factory=list)
    time_when_found: list[float | None] = field(default_factory=list)
    end: tuple[float, float] = (0.0, 0.0)
    rooms: list[URIRef | None] = field(default_factory=list)

    @property
    def success(self) -> bool:
        return all(f is not None for f in self.found_at)

    @property
    def landmarks(self) -> int:
        """Distinct landmarks acted at."""
        return len({s.landmark for s in self.steps})

    def room_transitions(self) -> int:
        """How often the robot passed from one room to another between its steps."""
        return sum(1 for a, b in zip(self.rooms, self.rooms[1:], strict=False) if a != b)


def simulate(prob: SearchProblem, strategy: Strategy, truth: Sequence[int | None],
             max_steps: int | None = None) -> Outcome:
    """Run ``strategy`` in a world where target ``t`` is at place ``truth[t]``.

    A target is found when the robot does that place's action there (inspect an open
    place, open a closed container). Driving follows the problem's approach mode;
    time follows the space's cost model.
    """
    space = prob.space
    cost = space.cost
    outcome = Outcome(found_at=[None] * len(prob.targets),
                      distance_when_found=[None] * len(prob.targets),
                      time_when_found=[None] * len(prob.targets))
    position = prob.start
    outcome.rooms.append(space.room_at(position))
    generator = strategy(prob)
    found: set[int] = set()
    limit = max_steps if max_steps is not None else 4 * len(space.places) + 8
    try:
        step = next(generator)
        while True:
            travel, position = prob.arrive(step.place, position, step.action)
            if not math.isfinite(travel):
                travel = 0.0
            outcome.distance += travel
            outcome.time += cost.travel(travel) + cost.action(step.action)
            if step.action == OPEN:
                outcome.opened += 1
            else:
                outcome.inspected += 1
            outcome.steps.append(step)
            outcome.rooms.append(space.room_at(position))
            for t, where in enumerate(truth):
                if t not in found and where == step.place:
                    found.add(t)
                    outcome.found_at[t] = len(outcome.steps) - 1
                    outcome.distance_when_found[t] = outcome.distance
                    outcome.time_when_found[t] = outcome.time
            if len(found) == len(prob.targets) or len(outcome.steps) >= limit:
                break
            step = generator.send(set(found))
    except StopIteration:
        pass
    outcome.end = (float(position[0]), float(position[1]))
    return outcome


def plan_steps(prob: SearchProblem, strategy: Strategy) -> list[tuple[Step, float, float]]:
    """The strategy's plan when nothing is found: (step, metres driven, seconds)."""
    cost = prob.space.cost
    position = prob.start
    steps = []
    generator = strategy(prob)
    seen: set[int] = set()
    try:
        step = next(generator)
        while len(steps) < 4 * prob.n + 8:
            travel, position = prob.arrive(step.place, position, step.action)
            travel = travel if math.isfinite(travel) else 0.0
            steps.append((step, travel, cost.travel(travel) + cost.action(step.action)))
            seen.add(step.place)
            step = generator.send(set())
    except StopIteration:
        pass
    return steps


def belief(prob: SearchProblem, t: int) -> np.ndarray:
    """Where target ``t`` may be: its prior, with ``LAST_SEEN_WEIGHT`` on its last-seen place."""
    values = prob.priors[t].copy()
    place = prob.memory[t]
    if place is not None:
        values = (1 - LAST_SEEN_WEIGHT) * values
        values[place] += LAST_SEEN_WEIGHT
    return values


def expected_cost(prob: SearchProblem, plan: Sequence[tuple[Step, float, float]]) -> float:
    """Expected seconds until every target is found, following ``plan`` (targets
    independent): ``sum_k cost_k * P(not all found before step k)``."""
    beliefs = [belief(prob, t) for t in range(len(prob.targets))]
    found_by = np.ones(len(prob.targets))  # P(t not yet found)
    total = 0.0
    for step, _, seconds in plan:
        not_all = 1.0 - float(np.prod(1.0 - found_by))
        total += seconds * not_all
        for t, b in enumerate(beliefs):
            found_by[t] = max(0.0, found_by[t] - b[step.place])
    return total


# ------------------------------------------------------------------------ PTPO
@dataclass
class Waypoint:
    """A candidate waiting position with its utility."""

    xy: tuple[float, float]
    utility: float
    room: URIRef | None


def ptpo_position(space: SearchSpace, landmark_weights: np.ndarray,
                  agent: Sequence[float] | None = None, reading: str = "landmark",
                  candidates: Sequence[Sequence[float]] | None = None) -> Waypoint:
    """Section 4's post-task position: the candidate Q maximising

    ``U(Q) = sum_R sum_{L in R} w_L / Dist(., .) * 2^-delta(R, R_Q)``, ``w_L = sum_T P_env(T|L)``.

    ``reading="landmark"`` (default) takes the distance from Q to each landmark L (the
    double sum then weighs nearby likely landmarks); ``reading="agent"`` takes the
    formula's ``Dist(A, Q)`` literally, from the agent's position ``agent`` to Q.
    Distances under ``D_MIN`` count as ``D_MIN``. ``delta`` counts room transitions.
    Candidates default to every place's base place and the free point nearest each
    room's centre.
    """
    w = np.asarray(landmark_weights, dtype=float)
    if candidates is None:
        points = [p.base for p in space.places]
        for room in space.env.rooms:
            centre = space.env.graph.nodes[room]["xy"]
            points.append(tuple(space.grid.xy[space.grid.cell(centre)]))
    else:
        points = [tuple(float(v) for v in c[:2]) for c in candidates]
    rooms_of_places = [p.room for p in space.places]
    if reading == "agent" and agent is None:
        raise ValueError("the agent reading needs the agent's position")
    agent_d = space.grid.from_cell(space.grid.cell(agent)) if reading == "agent" else None
    best: Waypoint | None = None
    seen_cells = set()
    for q in points:
        cell = space.grid.cell(q)
        if cell in seen_cells or space.component[cell] != space.main_component:
            continue
        seen_cells.add(cell)
        q_room = space.room_at(space.grid.xy[cell])
        decay = np.array([2.0 ** -space.room_steps(r, q_room) for r in rooms_of_places])
        if reading == "agent":
            d = max(float(agent_d[cell]), D_MIN)
            utility = float(np.sum(w * decay)) / d
        else:
            dist = space.distances_to(space.grid.xy[cell], BASE)
            utility = float(np.sum(w * decay / np.maximum(dist, D_MIN)))
        xy = (float(space.grid.xy[cell][0]), float(space.grid.xy[cell][1]))
        if best is None or utility > best.utility + 1e-12:
            best = Waypoint(xy, utility, q_room)
    if best is None:
        raise ValueError("no candidate position")
    return best


__all__ = ["BATCH", "LAST_SEEN_WEIGHT", "Outcome", "ROLLOUT_HORIZON", "ROLLOUT_K",
           "STRATEGIES", "SearchProblem", "Step", "Waypoint", "belief", "expected_cost",
           "fit_table", "fixed_order_cost", "last_seen_place", "effort", "multi_object",
           "plan_steps", "problem", "ptpo_position", "rollout", "room_first",
           "semantic_only", "simulate", "staged"]
