"""Benchmark of the spatial computables (issue: computables).

On random homes of 100, 1,000 and 10,000 objects (furniture with things in and on
it, all turned by random yaws) it measures:

* the full computation of all topological relations (``recompute_all``), split
  into reading the boxes from the KB and computing the relations;
* an all-pairs baseline, KnowRob's approach of testing every ordered pair, with
  the same vectorised rules, in the same run. For 10,000 objects it is measured on
  a sample of rows (every pair of 500 inner objects against all outer ones) and
  scaled by n / 500, which is exact for a cost linear in the number of rows;
* the median cost of updating after one object moves (``set_pose`` + refresh);
* the median latency of ``rdf_triple(knowrob:'in-ContGeneric', X, Y)`` for one
  bound object through Prolog.

Run: ``python bench/bench_spatial.py`` (``make bench``). Writes the "Spatial
relations" section of bench/RESULTS.md.
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

import numpy as np
from rdflib import RDF, XSD, Literal

from homekb.kb import spatial
from homekb.kb.computables import IN, SpatialRelations
from homekb.kb.namespaces import KNOWROB
from homekb.kb.prolog import prolog_query
from homekb.kb.store import KnowledgeBase

sys.path.insert(0, str(Path(__file__).resolve().parent))
from results import machine_line, write_section  # noqa: E402

SIZES = (KNOWROB.depthOfObject, KNOWROB.widthOfObject, KNOWROB.heightOfObject)


def pose(x: float, y: float, z: float, yaw: float) -> np.ndarray:
    return spatial.translation(x, y, z) @ spatial.rotation_z(yaw)


def random_home(n: int, seed: int = 7) -> tuple[KnowledgeBase, list, list]:
    """A home of ``n`` objects: 10% cupboards on a grid, the rest in, on or near them."""
    rng = np.random.default_rng(seed)
    kb = KnowledgeBase()
    furniture_count = max(2, n // 10)
    side = int(np.ceil(np.sqrt(furniture_count)))
    furniture, things = [], []
    with kb.transaction():
        for k in range(furniture_count):
            obj = KNOWROB[f"Cupboard{k}"]
            x, y, yaw = (k % side) * 2.0, (k // side) * 2.0, rng.uniform(-np.pi, np.pi)
            add(kb, obj, KNOWROB.Cupboard, pose(x, y, 0.45, yaw), (0.6, 1.0, 0.9))
            furniture.append((obj, x, y, yaw))
        for k in range(n - furniture_count):
            obj = KNOWROB[f"Cup{k}"]
            home, x, y, yaw = furniture[rng.integers(len(furniture))]
            local = rng.uniform([-0.2, -0.4], [0.2, 0.4])
            c, s = np.cos(yaw), np.sin(yaw)
            px, py = x + c * local[0] - s * local[1], y + s * local[0] + c * local[1]
            z = 0.3 if rng.random() < 0.5 else 0.95  # inside, or on top
            add(kb, obj, KNOWROB.Cup, pose(px, py, z, rng.uniform(-np.pi, np.pi)),
                (0.08, 0.08, 0.1))
            things.append(obj)
    return kb, furniture, things


def add(kb: KnowledgeBase, obj, cls, at: np.ndarray, size: tuple[float, float, float]) -> None:
    kb.tell(obj, RDF.type, cls)
    for prop, value in zip(SIZES, size, strict=True):
        kb.tell(obj, prop, Literal(float(value), datatype=XSD.double))
    kb.set_pose(obj, at)


def all_pairs_seconds(relations: SpatialRelations, rows: int | None = None) -> float:
    """Time of testing every ordered pair (or ``rows`` inner objects against all)."""
    boxes = relations.boxes()
    n = len(boxes)
    containers = np.array([relations.is_container(o) for o in relations.objects()])
    sample = np.arange(n) if rows is None else np.arange(min(rows, n))
    start = time.perf_counter()
    for inner in sample:
        outer = np.arange(n)
        outer = outer[outer != inner]
        first = np.full(len(outer), inner)
        hits = spatial.inside_pairs(boxes, first, outer) & containers[outer]
        spatial.in_center_pairs(boxes, first, outer)
        spatial.on_pairs(boxes, first, outer)
        del hits
    elapsed = time.perf_counter() - start
    return elapsed * (n / len(sample))


def measure(n: int) -> dict:
    build_start = time.perf_counter()
    kb, _, things = random_home(n)
    build = time.perf_counter() - build_start
    relations = SpatialRelations(kb)  # a second maintainer, measured from scratch
    kb._spatial_relations.refresh()   # the KB's own one, so later moves are incremental
    start = time.perf_counter()
    objects, boxes = relations._read_all_boxes()
    read = time.perf_counter() - start
    start = time.perf_counter()
    relations._ids, relations._boxes = objects, boxes
    relations._row = {o: k for k, o in enumerate(objects)}
    relations._container = relations._containers(objects)
    first, second = relations._candidate_pairs_all()
    found = relations._relations(first, second)
    compute = time.perf_counter() - start
    baseline = all_pairs_seconds(relations, None if n <= 1000 else 500)
    rng = np.random.default_rng(3)
    moves = []
    for _ in range(100):
        obj = things[rng.integers(len(things))]
        target = pose(*rng.uniform([0, 0, 0.05], [10, 10, 1.0]), rng.uniform(-3, 3))
        start = time.perf_counter()
        kb.set_pose(obj, target)
        kb.refresh()
        moves.append(time.perf_counter() - start)
    prolog_query(kb, "true")  # bring the mirror up to date once
    queries = []
    for k in range(100):
        obj = things[k % len(things)]
        start = time.perf_counter()
        prolog_query(kb, "rdf_triple(knowrob:'in-ContGeneric', X, Y)", bindings={"X": obj})
        queries.append(time.perf_counter() - start)
    return {"n": n, "build": build, "read": read, "compute": compute,
            "relations": len(found), "in": sum(1 for t in found if t[1] == IN),
            "baseline": baseline, "move": statistics.median(moves),
            "prolog": statistics.median(queries)}


def main() -> None:
    rows = []
    for n in (100, 1000, 10000):
        result = measure(n)
        rows.append(result)
        print(f"n={n}: read {result['read']:.3f} s, compute {result['compute']:.3f} s, "
              f"all-pairs {result['baseline']:.2f} s, move {result['move'] * 1000:.2f} ms, "
              f"prolog {result['prolog'] * 1000:.2f} ms, {result['relations']} relations")
    lines = [machine_line(), "",
             "Command: `python bench/bench_spatial.py` (`make bench`). Random homes: 10% "
             "cupboards (0.6 x 1.0 x 0.9 m) on a 2 m grid, 90% cups in or on them, all at "
             "random yaws. 'compute' is candidate pairs (STRtree over footprints) plus the "
             "exact oriented rules; 'read' is reading sizes and latest poses from the RDF "
             "graph. The all-pairs baseline tests every ordered pair with the same "
             "vectorised rules (for n = 10,000: 500 rows measured, scaled by n/500).", "",
             "| objects | relations | read boxes (s) | compute (s) | all-pairs (s) | speed-up "
             "| one move, median (ms) | Prolog rdf_triple in-ContGeneric, median (ms) |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['n']:,} | {r['relations']:,} | {r['read']:.3f} | "
                     f"{r['compute']:.3f} | {r['baseline']:.2f} | "
                     f"{r['baseline'] / r['compute']:.0f}x | {r['move'] * 1000:.2f} | "
                     f"{r['prolog'] * 1000:.2f} |")
    small, large = rows[0], rows[-1]
    growth = np.log(large["compute"] / small["compute"]) / np.log(large["n"] / small["n"])
    lines += ["", f"Targets: 10,000 objects under 1 s and >= 50x faster than all-pairs; one "
              f"move under 5 ms; Prolog query under 2 ms. Compute time grows as "
              f"n^{growth:.2f} from 100 to 10,000 objects (all-pairs grows as n^2)."]
    write_section("Spatial relations", "\n".join(lines))


if __name__ == "__main__":
    main()
