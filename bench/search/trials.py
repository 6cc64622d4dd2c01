"""Trials of the object-search benchmark: the four conditions, pairs, two-task sets, metrics.

**Single-object conditions** (MISSION.md section 2), one trial per object of a home
and condition. The map (the KB) always holds the home as generated, every object
where Housekeep put it; the *world* may differ:

* ``absent``: the object is not in the map (the search is told no last-seen place and
  the object takes no room in its container); it is where it was generated;
* ``relocated``: the map has it at its generated place; in the world it is on or in
  another *visible* landmark (a surface or an open container), drawn by the world's
  weights (Housekeep's ``n_correct + n_misplaced``, or homekb's prior in the ``prior``
  world) over this home's landmarks (uniformly when none has any weight);
* ``displaced``: moved a little on the same landmark: the map's landmark is right;
* ``concealed``: in the world it is inside another *closed* container that it fits
  into (by :func:`homekb.kb.fit.orientation_that_fits` with its own size), drawn the
  same way.

**Two-object trials** (section 4): pairs of distinct objects of a home, both absent
from the map, each where it was generated, equal priority; and the same pairs in
section 4's own setting (``open pair``): objects only on open landmarks (one generated
in a closed container is moved to an open landmark drawn by the world's weights), and
the robot looks only at open landmarks.

**Metrics** per trial: success; distance (m) and time (s) until every target is
found (the cost model of :class:`~homekb.planning.search_space.CostModel`);
landmarks acted at; containers opened; SPL ``S * L_opt / max(L, L_opt)`` with
``L_opt`` the shortest path from the start to the target's place (to both, in the
better order), approached as the strategy approaches places; PWS ``P * D``, the
prior of the target's true place (mean over targets) times the distance (lower is
better); CP, the prior mass of the places looked at before the last target was found.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from rdflib import URIRef

from homekb.kb.fit import WALL_CLEARANCE, orientation_that_fits
from homekb.planning.search import SearchProblem, Strategy, simulate

try:
    from homes import Home, Placed
    from housekeep import judgements
except ImportError:  # pragma: no cover
    from .homes import Home, Placed
    from .housekeep import judgements

CONDITIONS = ("absent", "relocated", "displaced", "concealed")


@dataclass(frozen=True)
class Trial:
    """One search: which objects, what the map remembers, where they really are."""

    home: int
    condition: str
    objects: tuple[Placed, ...]
    memory: tuple[str | None, ...]     # last-seen landmark per object (None: absent)
    truth: tuple[str, ...]             # true landmark per object


Weigh = Callable[[Placed, list[str]], np.ndarray]


def housekeep_weights(home: Home) -> Weigh:
    """Where an object moves in the ``housekeep`` world: Housekeep's ``n_correct +
    n_misplaced`` of each candidate's (room, receptacle)."""
    def weigh(obj: Placed, candidates: list[str]) -> np.ndarray:
        table = {(j.room, j.receptacle): j.correct + j.misplaced
                 for j in judgements()[obj.housekeep]}
        return np.array([table.get((home.landmarks[c].room_type,
                                    home.landmarks[c].receptacle), 0) for c in candidates],
                        dtype=float)
    return weigh


def _draw(rng: np.random.Generator, weigh: Weigh, obj: Placed, options: list[str]) -> str:
    w = np.asarray(weigh(obj, options), dtype=float)
    if not np.isfinite(w).all() or w.sum() <= 0:
        w = np.ones(len(options))
    return options[int(rng.choice(len(options), p=w / w.sum()))]


def _fits(home: Home, obj: Placed, landmark: str) -> bool:
    lm = home.landmarks[landmark]
    interior = tuple(v - WALL_CLEARANCE for v in lm.size)
    return orientation_that_fits(obj.size, interior, True) is not None


def single_trials(home: Home, objects: list[Placed], rng: np.random.Generator,
                  weigh: Weigh | None = None) -> list[Trial]:
    """The four conditions for every object of the home; ``weigh`` draws where relocated
    and concealed objects go (default: :func:`housekeep_weights`)."""
    weigh = weigh or housekeep_weights(home)
    trials = []
    visible = [n for n, lm in home.landmarks.items()
               if not lm.closed and (lm.surface or lm.holds_inside)]
    closed = [n for n, lm in home.landmarks.items() if lm.closed]
    for obj in objects:
        trials.append(Trial(home.seed, "absent", (obj,), (None,), (obj.landmark,)))
        options = [n for n in visible if n != obj.landmark]
        if options:
            moved = _draw(rng, weigh, obj, options)
            trials.append(Trial(home.seed, "relocated", (obj,), (obj.landmark,), (moved,)))
        trials.append(Trial(home.seed, "displaced", (obj,), (obj.landmark,), (obj.landmark,)))
        options = [n for n in closed if n != obj.landmark and _fits(home, obj, n)]
        if options:
            hidden = _draw(rng, weigh, obj, options)
            trials.append(Trial(home.seed, "concealed", (obj,), (obj.landmark,), (hidden,)))
    return trials


def pair_trials(home: Home, objects: list[Placed], rng: np.random.Generator,
                count: int = 12) -> list[Trial]:
    """``count`` pairs of distinct objects, both absent from the map."""
    pairs = [(a, b) for i, a in enumerate(objects) for b in objects[i + 1:]]
    chosen = [pairs[i] for i in rng.permutation(len(pairs))[:count]]
    return [Trial(home.seed, "pair", (a, b), (None, None), (a.landmark, b.landmark))
            for a, b in chosen]


def open_pair_trials(home: Home, pairs: list[Trial], rng: np.random.Generator,
                     weigh: Weigh | None = None) -> list[Trial]:
    """The same pairs in section 4's setting: every object on an open landmark (one in a
    closed container is moved to an open landmark drawn by the world's weights)."""
    weigh = weigh or housekeep_weights(home)
    visible = [n for n, lm in home.landmarks.items()
               if not lm.closed and (lm.surface or lm.holds_inside)]
    out = []
    for trial in pairs:
        truth = tuple(t if not home.landmarks[t].closed else _draw(rng, weigh, o, visible)
                      for o, t in zip(trial.objects, trial.truth, strict=True))
        out.append(Trial(home.seed, "open pair", trial.objects, trial.memory, truth))
    return out


@dataclass
class Result:
    """One strategy on one trial."""

    strategy: str
    trial: Trial
    success: bool
    distance: float
    time: float
    landmarks: int
    opened: int
    spl: float
    pws: float
    cp: float
    rooms: int
    end: tuple[float, float]
    fit_share: float = 1.0   # share of the home's closed containers the first target fits


def optimal_length(prob: SearchProblem, truth: list[int]) -> float:
    """The shortest path from the start through every target's place (best order)."""
    import itertools

    best = math.inf
    for order in itertools.permutations(truth):
        position, total = prob.start, 0.0
        for place in order:
            d, position = prob.arrive(place, position, prob.action(place))
            total += d
        best = min(best, total)
    return best


def score(name: str, trial: Trial, prob: SearchProblem, strategy: Strategy,
          truth: list[int]) -> Result:
    """Simulate ``strategy`` on the trial and compute its metrics."""
    outcome = simulate(prob, strategy, truth)
    l_opt = optimal_length(prob, truth)
    success = outcome.success
    distance = outcome.distance
    spl = (l_opt / max(distance, l_opt) if max(distance, l_opt) > 0 else 1.0) if success else 0.0
    combined = prob.weights @ prob.priors / prob.weights.sum()
    p_true = float(np.mean([prob.priors[t][truth[t]] for t in range(len(truth))]))
    last = max(f for f in outcome.found_at if f is not None) if success else len(outcome.steps)
    before = {s.place for s in outcome.steps[:last]}
    cp = float(sum(combined[i] for i in before))
    closed = [p.index for p in prob.space.places if p.action == "open"]
    share = float(np.mean(prob.fit[0][closed])) if closed else 1.0
    return Result(name, trial, success, distance, outcome.time, outcome.landmarks,
                  outcome.opened, spl, p_true * distance, cp, outcome.room_transitions(),
                  outcome.end, share)


def model_beliefs(prob: SearchProblem) -> list[np.ndarray]:
    """The robot's model of where each target is: its prior over the reachable places it
    fits (allowed by the problem), renormalised."""
    ok = np.array([p.reachable for p in prob.space.places], dtype=bool)
    if prob.allowed is not None:
        ok &= prob.allowed
    out = []
    for t in range(len(prob.targets)):
        b = np.where(prob.fit[t] & ok, prob.priors[t], 0.0)
        out.append(b / b.sum() if b.sum() > 0 else b)
    return out


def _times(prob: SearchProblem, outcome) -> list[float]:
    """Seconds from the start until each step of ``outcome`` is done."""
    cost, position, t, out = prob.space.cost, prob.start, 0.0, []
    for step in outcome.steps:
        d, position = prob.arrive(step.place, position, step.action)
        t += cost.travel(d if math.isfinite(d) else 0.0) + cost.action(step.action)
        out.append(t)
    return out


def expected_time(prob: SearchProblem, strategy: Strategy) -> float:
    """The strategy's exact expected time until every target (one or two) is found, over
    every placement of the targets drawn independently from :func:`model_beliefs`.

    The strategy only changes course on a find, so the path with nothing found and,
    for two targets, the paths after the first find at each of its steps cover every
    placement: 2n + 1 simulations instead of n^2.
    """
    beliefs = model_beliefs(prob)
    if len(beliefs) not in (1, 2):
        raise ValueError("expected_time takes one or two targets")
    path = simulate(prob, strategy, [None] * len(beliefs))
    places = [s.place for s in path.steps]
    done = _times(prob, path)
    if len(beliefs) == 1:
        return float(sum(beliefs[0][p] * c for p, c in zip(places, done, strict=True)))
    total, seen = 0.0, set()
    left = [1.0, 1.0]   # probability mass of each target not yet looked at
    for k, p in enumerate(places):
        seen.add(p)
        q = [beliefs[0][p], beliefs[1][p]]
        total += q[0] * q[1] * done[k]
        for first in (0, 1):
            other = 1 - first
            rest = left[other] - q[other]           # the other is still elsewhere
            if q[first] <= 0 or rest <= 1e-12:
                continue
            truth: list[int | None] = [None, None]
            truth[first] = p
            branch = simulate(prob, strategy, truth)
            times = _times(prob, branch)
            tail = sum(beliefs[other][s.place] * c for s, c in
                       zip(branch.steps[k + 1:], times[k + 1:], strict=True)
                       if s.place not in seen)
            total += q[first] * tail
        left = [left[0] - q[0], left[1] - q[1]]
    return float(total)


def summarise(results: list[Result]) -> dict[str, float]:
    """Means of the metrics over results (success as a rate)."""
    if not results:
        return {}
    return {
        "n": len(results),
        "success": float(np.mean([r.success for r in results])),
        "time": float(np.mean([r.time for r in results])),
        "distance": float(np.mean([r.distance for r in results])),
        "landmarks": float(np.mean([r.landmarks for r in results])),
        "opened": float(np.mean([r.opened for r in results])),
        "spl": float(np.mean([r.spl for r in results])),
        "pws": float(np.mean([r.pws for r in results])),
        "cp": float(np.mean([r.cp for r in results])),
    }


def target_refs(home: Home, trial: Trial) -> tuple[list[URIRef], list[URIRef]]:
    """What the strategy is asked for (the individual when the map has it, else its
    class) and the map objects to treat as absent."""
    refs, ignore = [], []
    for obj, memory in zip(trial.objects, trial.memory, strict=True):
        if memory is None:
            refs.append(obj.cls)
            ignore.append(home.iri(obj.name))
        else:
            refs.append(home.iri(obj.name))
    return refs, ignore


__all__ = ["CONDITIONS", "Result", "Trial", "Weigh", "expected_time", "housekeep_weights",
           "model_beliefs", "open_pair_trials", "optimal_length", "pair_trials", "score",
           "single_trials", "summarise", "target_refs"]
