"""Baseline search orders, to compare the strategies of :mod:`homekb.planning.search` with.

Each is a strategy in the same generator form (yields steps, is sent what was found)
and shares the common parts of every strategy: the last-seen place first when the
scene graph has one, closed containers no remaining target fits into left to the
end (then visited too), so that they differ only in the order they choose:

* :func:`random_order`: a seeded random permutation of the places;
* :func:`greedy_prior`: the place with the highest (weighted, renormalised) prior
  next, ignoring distance;
* :func:`distance_tsp`: the distance-only travelling-salesman tour over the places,
  from the start, by networkx's Christofides approximation
  (:func:`networkx.algorithms.approximation.traveling_salesman_problem`) on the
  shortest-path distances between base places;
* :func:`nearest_neighbour`: the nearest place not yet visited, next;
* :func:`~homekb.planning.search.semantic_only`: the staged search without
  geometric pruning (re-exported here).
"""

from __future__ import annotations

from collections.abc import Generator

import networkx as nx
import numpy as np
from networkx.algorithms import approximation

from homekb.planning.search import SEMANTIC, SearchProblem, Step, _Walker, semantic_only
from homekb.planning.search_space import BASE

START = "start"


def random_order(prob: SearchProblem, seed: int = 0) -> Generator[Step, set[int], None]:
    """The places in a random order (seeded), candidates first."""
    walker = _Walker(prob)
    yield from walker.memory_steps()
    order = list(np.random.default_rng(seed).permutation(prob.n))
    for i in order:
        if walker.done:
            return
        if walker.candidate(int(i)):
            yield from walker.step(int(i), SEMANTIC)
    yield from walker.sweep()


def seeded_random(seed: int):
    """:func:`random_order` with a fixed seed, as a one-argument strategy."""
    def strategy(prob: SearchProblem) -> Generator[Step, set[int], None]:
        return random_order(prob, seed)
    strategy.__name__ = f"random_order_{seed}"
    return strategy


def greedy_prior(prob: SearchProblem) -> Generator[Step, set[int], None]:
    """Highest remaining prior next (the remaining targets' weighted posterior)."""
    walker = _Walker(prob)
    yield from walker.memory_steps()
    while not walker.done:
        combined = walker.combined()
        pool = [i for i in range(prob.n) if walker.candidate(i)]
        if not pool:
            break
        nxt = max(pool, key=lambda i: (combined[i], -i))
        yield from walker.step(nxt, SEMANTIC)
    yield from walker.sweep()


def tour(prob: SearchProblem, places: list[int], origin: tuple[float, float]) -> list[int]:
    """A Christofides tour over ``places`` from ``origin`` (base-place path distances),
    opened at the start and run in the direction that is shorter."""
    if len(places) <= 1:
        return list(places)
    space = prob.space
    graph = nx.Graph()
    from_origin = space.distances_to(origin, BASE)
    rows = {i: space.distances_to(space.places[i].base, BASE) for i in places}
    for a in places:
        graph.add_edge(START, a, weight=float(from_origin[a]))
        for b in places:
            if a < b:
                graph.add_edge(a, b, weight=float((rows[a][b] + rows[b][a]) / 2))
    cycle = approximation.traveling_salesman_problem(graph, weight="weight", cycle=True,
                                                     method=approximation.christofides)
    k = cycle.index(START)
    seen: set = {START}
    rotated = []
    for node in cycle[k + 1:] + cycle[:k]:  # networkx expands the metric closure's
        if node not in seen:                # shortcuts into paths: keep first visits
            seen.add(node)
            rotated.append(node)

    def length(order: list[int]) -> float:
        total = graph[START][order[0]]["weight"]
        return total + sum(graph[a][b]["weight"] for a, b in zip(order, order[1:], strict=False))

    backwards = rotated[::-1]
    return rotated if length(rotated) <= length(backwards) else backwards


def distance_tsp(prob: SearchProblem) -> Generator[Step, set[int], None]:
    """The distance-only TSP tour over the candidate places."""
    walker = _Walker(prob)
    yield from walker.memory_steps()
    pool = [i for i in range(prob.n) if walker.candidate(i)]
    for i in tour(prob, pool, walker.position):
        if walker.done:
            return
        if walker.candidate(i):
            yield from walker.step(i, SEMANTIC)
    yield from walker.sweep()


def nearest_neighbour(prob: SearchProblem) -> Generator[Step, set[int], None]:
    """The nearest candidate place next."""
    walker = _Walker(prob)
    yield from walker.memory_steps()
    yield from walker.sweep()


BASELINES = {
    "random": random_order,
    "greedy-prior": greedy_prior,
    "d-tsp": distance_tsp,
    "nearest-neighbour": nearest_neighbour,
    "semantic-only": semantic_only,
}

__all__ = ["BASELINES", "distance_tsp", "greedy_prior", "nearest_neighbour", "random_order",
           "seeded_random", "semantic_only", "tour"]
