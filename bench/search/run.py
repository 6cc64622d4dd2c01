"""The object-search benchmark: generated homes, four conditions, pairs, PTPO, planning time.

Run: ``.venv/bin/python bench/search/run.py`` (about ten minutes; ``--homes 3`` for a
quick look). It writes the "Object search" section of ``bench/RESULTS.md`` (other
sections are kept) and one PNG plot per table into ``bench/search/figures/``.

What it does (the design is argued in the README's benchmark section):

1. generates ``--homes`` homes (seeds 0..N-1, :mod:`homes`), loads each into a KB and
   checks every object's placement;
2. runs every strategy on every single-object trial of the four conditions and on
   the two-object trials (:mod:`trials`), from the free point nearest the middle of
   the home;
3. runs two-task sets (find T1, then T2) with three ways of spending the time in
   between: return to a dock (the same central point), or wait at the PTPO position
   (both readings of the formula), with base places and with observable regions;
4. times search planning (:func:`homekb.planning.search.problem` plus the full plan
   of the multi-object heuristic, and of its expected-cost rollout) per query on a home
   of at least 100 landmarks.

Everything is seeded: the same command gives the same tables (times of step 4 vary
with the machine).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))

from homes import HOUSEKEEP, PRIOR, Home, generate, validate  # noqa: E402
from results import machine_line, write_section  # noqa: E402
from trials import (  # noqa: E402
    CONDITIONS,
    Result,
    Trial,
    expected_time,
    housekeep_weights,
    open_pair_trials,
    pair_trials,
    score,
    single_trials,
    summarise,
    target_refs,
)

from homekb.planning import baselines, search  # noqa: E402
from homekb.planning.priors import PriorModel  # noqa: E402
from homekb.planning.search_space import BASE, REGION, SearchSpace  # noqa: E402

FIGURES = HERE / "figures"

SINGLE = {
    "staged (ours, section 2)": (search.staged, BASE),
    "semantic-only": (search.semantic_only, BASE),
    "room-first (section 3)": (search.room_first, BASE),
    "H heuristic (section 4)": (search.multi_object, BASE),
    "H rollout (expected cost)": (search.rollout, BASE),
    "greedy on prior": (baselines.greedy_prior, BASE),
    "distance-only TSP": (baselines.distance_tsp, BASE),
    "nearest neighbour": (baselines.nearest_neighbour, BASE),
    "random": (None, BASE),
}
PAIRS = {
    "H heuristic (ours)": (search.multi_object, BASE),
    "H heuristic + observable regions": (search.multi_object, REGION),
    "H rollout (expected cost)": (search.rollout, BASE),
    "H rollout + observable regions": (search.rollout, REGION),
    "greedy on prior": (baselines.greedy_prior, BASE),
    "distance-only TSP": (baselines.distance_tsp, BASE),
    "nearest neighbour": (baselines.nearest_neighbour, BASE),
    "room-first (section 3)": (search.room_first, BASE),
    "staged (section 2)": (search.staged, BASE),
    "random": (None, BASE),
}


#: Whole-home pairs per home whose expected time under the robot's model is computed
#: exactly (2n + 1 simulations each), for the strategies below.
MODEL_PAIRS = 4
MODELLED = {"H heuristic (ours)": search.multi_object,
            "H rollout (expected cost)": search.rollout}


class World:
    """One generated home with its KB, search space and priors."""

    def __init__(self, seed: int, extra_rooms: tuple[str, ...] = (),
                 world: str = HOUSEKEEP) -> None:
        self.home: Home = generate(seed, extra_rooms=extra_rooms, world=world)
        self.kb = self.home.kb()
        self.objects = validate(self.home, self.kb)
        self.space = SearchSpace(self.kb)
        self.space.prepare(BASE, REGION)
        self.model = PriorModel(self.kb)
        self.start = self.space.start()

    def weigh(self):
        """Where relocated and concealed objects go in this world."""
        if self.home.world == HOUSEKEEP:
            return housekeep_weights(self.home)

        def prior(obj, candidates: list[str]) -> np.ndarray:
            values = self.model.prior(obj.cls).values
            return np.array([values[self.place(c)] for c in candidates])
        return prior

    def place(self, landmark: str) -> int:
        return self.space.index[self.home.iri(landmark)]

    def problem(self, trial: Trial, mode: str, start: tuple[float, float] | None = None,
                weights: list[float] | None = None) -> search.SearchProblem:
        refs, ignore = target_refs(self.home, trial)
        memory = [None if m is None else self.place(m) for m in trial.memory]
        places = None
        if trial.condition == "open pair":
            places = [p.index for p in self.space.places if p.action == "inspect"]
        return search.problem(self.space, self.model, refs, weights=weights,
                              start=start or self.start, memory=memory, mode=mode,
                              ignore=ignore, places=places)


def run_trials(world: World, trials: list[Trial], strategies: dict, counter: list[int]
               ) -> list[Result]:
    out = []
    for trial in trials:
        truth = [world.place(t) for t in trial.truth]
        problems: dict[str, search.SearchProblem] = {}
        for name, (strategy, mode) in strategies.items():
            if mode not in problems:
                problems[mode] = world.problem(trial, mode)
            counter[0] += 1
            chosen = strategy or baselines.seeded_random(counter[0])
            out.append(score(name, trial, problems[mode], chosen, truth))
    return out


# ------------------------------------------------------------------------ PTPO
def ptpo_sets(world: World, trials: list[Trial]) -> dict[str, list[dict]]:
    """Two-task sets: task 1 from the dock, then dock / PTPO / PTPO (literal) before task 2."""
    space, model = world.space, world.model
    classes = sorted({o.cls for o in world.objects}, key=str)
    weights = np.sum([model.prior(c).values for c in classes], axis=0)
    dock = world.start
    rows: dict[str, list[dict]] = {}
    for trial in trials:
        first = Trial(trial.home, trial.condition, trial.objects[:1], (None,), trial.truth[:1])
        second = Trial(trial.home, trial.condition, trial.objects[1:], (None,),
                       trial.truth[1:])
        for mode in (BASE, REGION):
            p1 = world.problem(first, mode, start=dock)
            o1 = search.simulate(p1, search.multi_object, [world.place(trial.truth[0])])
            end = o1.end
            waits = {"return to dock": dock,
                     "PTPO": search.ptpo_position(space, weights, end, "landmark").xy,
                     "PTPO, literal Dist(A, Q)": search.ptpo_position(space, weights, end,
                                                                      "agent").xy}
            for label, wait in waits.items():
                move = space.distance(end, wait)
                p2 = world.problem(second, mode, start=wait)
                o2 = search.simulate(p2, search.multi_object, [world.place(trial.truth[1])])
                rooms = o1.rooms + [space.room_at(wait)] + o2.rooms[1:]
                transitions = sum(1 for a, b in zip(rooms, rooms[1:], strict=False) if a != b)
                key = f"{label} ({'observable regions' if mode == REGION else 'base places'})"
                rows.setdefault(key, []).append({
                    "time": o1.time + space.cost.travel(move) + o2.time,
                    "distance": o1.distance + move + o2.distance,
                    "after_task": space.cost.travel(move) + o2.time,
                    "after_distance": move + o2.distance,
                    "rooms": transitions, "success": o1.success and o2.success})
    return rows


# -------------------------------------------------------------- planning time
def planning_time(seed: int = 1000) -> dict:
    """Per-query planning time on a home with >= 100 landmarks."""
    extra = ("bedroom", "bathroom", "home_office", "living_room", "kitchen", "bedroom",
             "dining_room", "kitchen")
    while True:  # the first seed from ``seed`` on whose home has at least 100 landmarks
        t0 = time.perf_counter()
        world = World(seed, extra_rooms=extra)
        build = time.perf_counter() - t0
        if len(world.space.places) >= 100:
            break
        seed += 1
    t0 = time.perf_counter()
    world.model._dictionary_priors()
    warm = time.perf_counter() - t0
    classes = [o.cls for o in world.objects]
    queries: list[list] = [[c] for c in classes]
    queries += [[a, b] for a, b in zip(classes[::2], classes[1::2], strict=False)]
    queries += [["tennis ball"], ["water bottle"], ["reading glasses"], ["phone charger"],
                ["frisbee"]]
    for q in queries:  # first sight of each phrase: grounding, cached per KB afterwards
        world.model.target(q[0])
    out = {"landmarks": len(world.space.places), "rooms": len(world.home.rooms),
           "cells": world.space.grid.n, "build_s": build, "warm_s": warm,
           "queries": len(queries), "strategies": {}}
    for name, strategy in TIMED.items():
        times = []
        steps = []
        for q in queries:
            t0 = time.perf_counter()
            prob = search.problem(world.space, world.model, q, start=world.start, memory=False)
            plan = search.plan_steps(prob, strategy)
            times.append(time.perf_counter() - t0)
            steps.append(len(plan))
        times_ms = sorted(1000 * t for t in times)
        out["strategies"][name] = {
            "median_ms": statistics.median(times_ms),
            "p95_ms": times_ms[int(0.95 * (len(times_ms) - 1))], "max_ms": times_ms[-1],
            "plan_steps": statistics.median(steps)}
    return out


TIMED = {"the H heuristic": search.multi_object,
         f"the H rollout (K = {search.ROLLOUT_K}, horizon {search.ROLLOUT_HORIZON})":
             search.rollout}


# -------------------------------------------------------------------- output
def table(rows: dict[str, dict[str, float]], columns: list[tuple[str, str, str]]) -> str:
    head = "| strategy | " + " | ".join(c[1] for c in columns) + " |"
    rule = "|---|" + "---|" * len(columns)
    lines = [head, rule]
    for name, values in rows.items():
        cells = [format(values.get(key, float("nan")), fmt) for key, _, fmt in columns]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


COLUMNS = [("n", "trials", ".0f"), ("success", "success", ".2f"), ("time", "time (s)", ".1f"),
           ("distance", "distance (m)", ".2f"), ("landmarks", "landmarks", ".2f"),
           ("opened", "opened", ".2f"), ("spl", "SPL", ".3f"), ("pws", "PWS", ".3f"),
           ("cp", "CP", ".3f")]


def plot(path: Path, title: str, groups: dict[str, dict[str, dict[str, float]]],
         metrics: tuple[str, ...] = ("time", "distance")) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    FIGURES.mkdir(exist_ok=True)
    fig, axes = plt.subplots(1, len(metrics), figsize=(6 * len(metrics), 4.2))
    axes = np.atleast_1d(axes)
    group_names = list(groups)
    strategies = list(next(iter(groups.values())))
    width = 0.8 / max(len(strategies), 1)
    for ax, metric in zip(axes, metrics, strict=True):
        for k, name in enumerate(strategies):
            values = [groups[g].get(name, {}).get(metric, np.nan) for g in group_names]
            ax.bar(np.arange(len(group_names)) + k * width - 0.4 + width / 2, values, width,
                   label=name)
        ax.set_xticks(np.arange(len(group_names)))
        ax.set_xticklabels(group_names)
        ax.set_ylabel({"time": "mean time (s)", "distance": "mean distance (m)",
                       "opened": "containers opened", "spl": "SPL"}.get(metric, metric))
        ax.grid(axis="y", alpha=0.3)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=8, loc="lower center", ncol=min(4, len(labels)),
               frameon=False)
    fig.suptitle(title)
    fig.tight_layout(rect=(0, 0.06 + 0.035 * ((len(labels) - 1) // 4), 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)


WORLDS = {PRIOR: "objects placed by homekb's priors (the best case for priors)",
          HOUSEKEEP: "objects where Housekeep's annotators put them (priors from another "
                     "source)"}


def run_world(world: str, args: argparse.Namespace, counter: list[int], t_start: float
              ) -> dict:
    single: list[Result] = []
    pairs: list[Result] = []
    open_pairs: list[Result] = []
    ptpo: dict[str, dict[str, list[dict]]] = {}
    stats = {"homes": 0, "landmarks": [], "containers": [], "rooms": [], "objects": 0,
             "dropped": 0, "lift": [], "fit": []}
    model: list[dict[str, float]] = []
    for seed in range(args.homes):
        w = World(seed, world=world)
        rng = np.random.default_rng(10_000 + seed)
        stats["homes"] += 1
        n = len(w.space.places)
        stats["landmarks"].append(n)
        stats["containers"].append(sum(p.action == "open" for p in w.space.places))
        stats["rooms"].append(len(w.home.rooms))
        stats["objects"] += len(w.objects)
        stats["dropped"] += len(w.home.dropped)
        stats["lift"] += [n * w.model.prior(o.cls).values[w.place(o.landmark)]
                          for o in w.objects]
        single += run_trials(w, single_trials(w.home, w.objects, rng, w.weigh()), SINGLE,
                             counter)
        chosen = pair_trials(w.home, w.objects, rng, args.pairs)
        pairs += run_trials(w, chosen, PAIRS, counter)
        for trial in chosen[:MODEL_PAIRS]:
            prob = w.problem(trial, BASE)
            model.append({name: expected_time(prob, strategy)
                          for name, strategy in MODELLED.items()})
        opened = open_pair_trials(w.home, chosen, rng, w.weigh())
        open_pairs += run_trials(w, opened, PAIRS, counter)
        for setting, sets in (("full", chosen), ("open", opened)):
            for key, rows in ptpo_sets(w, sets).items():
                ptpo.setdefault(setting, {}).setdefault(key, []).extend(rows)
        fit = [bool(f) for o in w.objects for f in search.fit_table(
            w.space, [w.model.target(w.home.iri(o.name))])[0][0][
                [p.index for p in w.space.places if p.action == "open"]]]
        stats["fit"] += fit
        print(f"{world} home {seed}: {n} landmarks, {len(w.objects)} objects, "
              f"{time.perf_counter() - t_start:.0f} s", flush=True)
    return {"single": single, "pairs": pairs, "open_pairs": open_pairs, "ptpo": ptpo,
            "stats": stats, "model": model}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--homes", type=int, default=10, help="generated homes (default 10)")
    parser.add_argument("--pairs", type=int, default=12, help="object pairs per home")
    parser.add_argument("--no-write", action="store_true", help="print, do not write RESULTS")
    args = parser.parse_args(argv)
    t_start = time.perf_counter()
    counter = [0]
    runs = {world: run_world(world, args, counter, t_start) for world in WORLDS}
    timing = planning_time()
    body = report(runs, timing, args, time.perf_counter() - t_start)
    if not args.no_write:
        write_section("Object search", body)
    print(body)
    return 0


def _by(results: list[Result], condition: str | None = None) -> dict[str, dict[str, float]]:
    names = list(dict.fromkeys(r.strategy for r in results))
    return {n: summarise([r for r in results if r.strategy == n
                          and (condition is None or r.trial.condition == condition)])
            for n in names}


def _ok(flag: bool) -> str:
    return "met" if flag else "not met"


def report(runs: dict, timing: dict, args: argparse.Namespace, seconds: float) -> str:
    from homekb.planning.search_space import CostModel

    cost = CostModel()
    first = next(iter(runs.values()))["stats"]
    out = [machine_line(), ""]
    out.append(f"Command: `.venv/bin/python bench/search/run.py --homes {args.homes} --pairs "
               f"{args.pairs}` ({seconds / 60:.1f} min). In each of two worlds, "
               f"{first['homes']} generated homes (seeds 0-{first['homes'] - 1}: "
               f"{min(first['rooms'])}-{max(first['rooms'])} rooms, "
               f"{min(first['landmarks'])}-{max(first['landmarks'])} landmarks of which "
               f"{min(first['containers'])}-{max(first['containers'])} closed containers), 14 "
               f"objects each. Cost model: driving {cost.speed} m/s on shortest paths of the "
               f"navigation grid, {cost.inspect:g} s per inspection, {cost.open:g} s to open, "
               f"look into and close a container. Priors: ProcTHOR co-occurrence and the "
               f"ontology's storage places. Every strategy looks at the last-seen place first "
               f"when the map has one. Means over trials; SPL, PWS and CP as defined in "
               f"bench/search/trials.py; 'opened' counts containers opened. The design is "
               f"argued in the README.")
    out.append("")
    for world, run in runs.items():
        out += world_report(world, run)
    out.append("### Planning time")
    out.append("")
    out.append(f"Home of {timing['landmarks']} landmarks in {timing['rooms']} rooms "
               f"({timing['cells']} grid cells): building the search space, distance fields and "
               f"priors once takes {timing['build_s']:.1f} s, the dictionary's priors for "
               f"task-driven queries {timing['warm_s']:.2f} s. Per query: the problem and the "
               f"full plan; {timing['queries']} queries of one or two objects, five of them "
               f"phrases outside the dictionary.")
    out.append("")
    for name, t in timing["strategies"].items():
        out.append(f"- **{name[0].upper() + name[1:]} ({t['plan_steps']:.0f} steps): median "
                   f"{t['median_ms']:.1f} ms, p95 {t['p95_ms']:.1f} ms, max {t['max_ms']:.1f} ms "
                   f"(target < 50 ms: {_ok(t['p95_ms'] < 50)}).**")
    return "\n".join(out)


def world_report(world: str, run: dict) -> list[str]:
    stats = run["stats"]
    out = [f"### World '{world}': {WORLDS[world]}", ""]
    out.append(f"{stats['objects']} objects placed ({stats['dropped']} dropped by the placement "
               f"check). How informative the priors are here: the prior of an object's true "
               f"landmark is on average {np.mean(stats['lift']):.2f} times the uniform 1/n "
               f"(median {np.median(stats['lift']):.2f}). What geometric pruning can remove: "
               f"an object fits {100 * np.mean(stats['fit']):.0f}% of the closed containers of "
               f"its home.")
    out.append("")
    conditions = {}
    for condition in CONDITIONS:
        rows = _by(run["single"], condition)
        conditions[condition] = rows
        out.append(f"#### Single object, {condition}")
        out.append("")
        out.append(table(rows, COLUMNS))
        out.append("")
    plot(FIGURES / f"{world}-conditions.png", f"Single-object search by condition ({world} world)",
         conditions)
    out.append(f"![single-object search by condition](search/figures/{world}-conditions.png)")
    out.append("")
    concealed = conditions["concealed"]
    ours, semantic = concealed["staged (ours, section 2)"], concealed["semantic-only"]
    cut = 1 - ours["time"] / semantic["time"]
    opened_cut = 1 - ours["opened"] / semantic["opened"] if semantic["opened"] else 0.0
    plot(FIGURES / f"{world}-concealed.png", f"Concealed condition ({world} world)",
         {"concealed": {"staged (fit pruning)": ours, "semantic-only": semantic}},
         ("time", "opened"))
    out.append(f"**Concealed condition: geometric pruning cuts search time by {100 * cut:.0f}% "
               f"against semantic-only** ({ours['time']:.1f} s vs {semantic['time']:.1f} s; "
               f"containers opened {ours['opened']:.2f} vs {semantic['opened']:.2f}, "
               f"{-100 * opened_cut:+.0f}%; target >= 68% lower: {_ok(cut >= 0.68)}).")
    hard = [r for r in run["single"] if r.trial.condition == "concealed" and r.fit_share < 0.75]
    if hard:
        by = _by(hard)
        o, m = by["staged (ours, section 2)"], by["semantic-only"]
        out.append(f"Where pruning has something to prune, the {o['n']:.0f} concealed trials "
                   f"whose object fits fewer than 75% of its home's closed containers: "
                   f"{100 * (1 - o['time'] / m['time']):.0f}% less time ({o['time']:.1f} s vs "
                   f"{m['time']:.1f} s), {o['opened']:.2f} containers opened vs "
                   f"{m['opened']:.2f}.")
    out.append("")
    out.append(f"![concealed condition](search/figures/{world}-concealed.png)")
    out.append("")
    for key, title in (("pairs", "Two objects, whole homes (both absent from the map, equal "
                                 "priority)"),
                       ("open_pairs", "Two objects, section 4's setting: objects and search "
                                      "on open landmarks only")):
        rows = _by(run[key])
        out.append(f"#### {title}")
        out.append("")
        out.append(table(rows, COLUMNS))
        out.append("")
        plot(FIGURES / f"{world}-{key}.png", f"{title.split(':')[0]} ({world} world)",
             {"two objects": rows}, ("time", "distance", "spl"))
        out.append(f"![two-object search](search/figures/{world}-{key}.png)")
        out.append("")
        tsp, greedy = rows["distance-only TSP"], rows["greedy on prior"]
        where = "whole homes" if key == "pairs" else "open landmarks"
        for name in ("H heuristic (ours)", "H heuristic + observable regions",
                     "H rollout (expected cost)", "H rollout + observable regions"):
            h = rows[name]
            r_tsp = h["distance"] / tsp["distance"]
            r_greedy = h["distance"] / greedy["distance"]
            out.append(f"**Multi-object ({where}), {name}: distance {r_tsp:.2f}x the "
                       f"distance-only TSP (target <= 0.81: {_ok(r_tsp <= 0.81)}), "
                       f"{r_greedy:.2f}x greedy on prior (target <= 0.76: "
                       f"{_ok(r_greedy <= 0.76)}), SPL {h['spl']:.3f} (target >= 0.57: "
                       f"{_ok(h['spl'] >= 0.57)}); time {h['time']:.1f} s; landmarks "
                       f"{h['landmarks']:.2f}, CP {h['cp']:.3f}.**")
            out.append("")
    if run["model"]:
        h = np.array([m["H heuristic (ours)"] for m in run["model"]])
        r = np.array([m["H rollout (expected cost)"] for m in run["model"]])
        out.append(f"**Expected time under the robot's own model** (exact: each object "
                   f"independently at a reachable place it fits, with its renormalised "
                   f"prior; the first {MODEL_PAIRS} whole-home pairs of each home, "
                   f"{len(h)} pairs): H heuristic {h.mean():.1f} s, H rollout {r.mean():.1f} s "
                   f"({100 * (1 - r.mean() / h.mean()):.1f}% less; the rollout cheaper in "
                   f"{int(np.sum(r < h - 1e-9))} of {len(h)} pairs, dearer in "
                   f"{int(np.sum(r > h + 1e-9))}). The rollout costs orders as if nothing more "
                   f"were found; H also re-plans after a find, so it has no bound against H.")
        out.append("")
    for setting, sets in run["ptpo"].items():
        label = "whole homes" if setting == "full" else "open landmarks only"
        out.append(f"#### Two-task sets ({label}): where to wait between the tasks")
        out.append("")
        out.append("| between the tasks | sets | success | time (s) | distance (m) | after task "
                   "1: time (s) | after task 1: distance (m) | room transitions |")
        out.append("|---|---|---|---|---|---|---|---|")
        summary = {}
        for key, values in sets.items():
            summary[key] = {m: float(np.mean([v[m] for v in values]))
                            for m in ("time", "distance", "after_task", "after_distance",
                                      "rooms", "success")}
            s = summary[key]
            out.append(f"| {key} | {len(values)} | {s['success']:.2f} | {s['time']:.1f} | "
                       f"{s['distance']:.2f} | {s['after_task']:.1f} | "
                       f"{s['after_distance']:.2f} | {s['rooms']:.2f} |")
        out.append("")
        plot(FIGURES / f"{world}-ptpo-{setting}.png", f"Two-task sets, {label} ({world} world)",
             {"two tasks": summary}, ("time", "distance"))
        out.append(f"![two-task sets](search/figures/{world}-ptpo-{setting}.png)")
        out.append("")
        dock = summary["return to dock (base places)"]
        best = summary["PTPO (base places)"]
        both = summary["PTPO (observable regions)"]
        lower = best["time"] < dock["time"] and best["distance"] < dock["distance"]
        out.append(f"**PTPO ({label}) against returning to the dock: time {best['time']:.1f} "
                   f"vs {dock['time']:.1f} s, distance {best['distance']:.2f} vs "
                   f"{dock['distance']:.2f} m (target lower on both: {_ok(lower)}); PTPO with "
                   f"observable regions {both['time']:.1f} s, {both['distance']:.2f} m, "
                   f"{both['rooms']:.2f} room transitions against the dock's "
                   f"{dock['rooms']:.2f}.**")
        out.append("")
    return out


if __name__ == "__main__":
    sys.exit(main())
