"""Benchmark of plan-and-execute (``homekb run``) on the demo home.

1. **Demo tasks, jittered**: five tasks (Cup81 from the counter into Drawer50,
   which must be opened and closed; the milk from the kitchen table into the
   refrigerator; Cup81 into the dishwasher under the counter, its door let down;
   the dinner plate from the kitchen table into the dishwasher, held by its rim;
   the book brought from the sofa, pulled by its rim over the seat's edge), each as
   its own run, over ``--runs`` seeds (the plate and the book, each run several times
   as long, over ``--slow-runs``). Each seed moves
   every object standing on a surface (not inside a container) and the robot's
   start by up to 5 cm in x and y (uniform in the disc), in the map, before the
   world is built. Reported: success (reached and verified on the simulated
   state), simulated seconds, wall seconds per run and per action, and the shares
   of wall time spent planning, simulating (the primitives, with perception) and
   updating the KB (read-back, relations, records). Targets: >= 95 % success
   without faults; a whole demo task under 30 s of wall time.
2. **Slipping grasps**: ``--fail-grasp 0.3`` on one pick-and-place (Cup81 from the
   counter onto the kitchen table, the robot starting at the counter) over
   ``--grasp-runs`` seeds. Target: the goal reached through replanning in >= 95 %.

Writes the "Plan and execute" section of bench/RESULTS.md, and every run's numbers to
bench/bench_run.json: with ``--tasks`` (some of the demo tasks) or ``--grasp-runs 0``, the
tasks not run this time are reported from that file as they were last measured (their
date said beside them).

Run: ``.venv/bin/python bench/bench_run.py [--runs 50] [--slow-runs 10] [--grasp-runs 40]
[--tasks "plate into Dishwasher30,book from Sofa110"]``
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

from results import machine_line, write_section  # noqa: E402

from homekb.executor.faults import Faults  # noqa: E402
from homekb.executor.run import Executor, load_world, place_robot  # noqa: E402
from homekb.kb.jitter import jitter  # noqa: E402
from homekb.kb.maps import open_kb  # noqa: E402

TASKS = {"cup into Drawer50": "(in Cup81 Drawer50)",
         "milk into Refrigerator20": "(in CowsMilk-Product101 Refrigerator20)",
         "cup into Dishwasher30": "(in Cup81 Dishwasher30)",
         "plate into Dishwasher30": "(in DinnerPlate102 Dishwasher30)",
         "book from Sofa110": "bring Book111"}
#: Tasks run over ``--slow-runs`` seeds, not ``--runs`` (35-80 s of wall time a run).
SLOW_TASKS = frozenset({"plate into Dishwasher30", "book from Sofa110"})
#: Every run's numbers, by task, for reporting tasks not run this time.
STORED = ROOT / "bench" / "bench_run.json"
GRASP = "fail-grasp"
GRASP_GOAL = "(on Cup81 KitchenTable100)"
COUNTER_BASE = (2.25, 2.85)
JITTER = 0.05


def jittered_kb(seed: int):
    """The demo home with every object standing on a surface and the robot's start moved
    by up to ``JITTER`` (:func:`homekb.kb.jitter.jitter`), and that start."""
    kb = open_kb(["demo"])
    return kb, jitter(kb, seed, JITTER)


def one_run(goal: str, seed: int, jitter: bool = True, faults: Faults | None = None,
            at: tuple[float, float] | None = None) -> dict:
    started = time.perf_counter()
    if jitter:
        kb, start = jittered_kb(seed)
    else:
        kb, start = open_kb(["demo"]), at
    world, _ = load_world(kb)
    robot = place_robot(world, at or start)
    setup = time.perf_counter() - started
    try:
        report = Executor(world, robot, faults=faults).run(goal)
    finally:
        robot.close()
        world.close()
    wall = report.timing["total"]
    return {"seed": seed, "status": report.status, "verified": report.verified,
            "success": report.success, "reason": report.reason, "replans": report.replans,
            "steps": [(s.action, s.wall_seconds, s.outcome) for s in report.steps],
            "sim": report.sim_seconds, "wall": wall, "setup": setup,
            "timing": report.timing, "faults": len(report.fault_events)}


def pct(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(math.ceil(q * len(ordered))) - 1)]


def summarise_tasks(runs: dict[str, list[dict]]) -> list[str]:
    lines = ["| task | runs | success | sim s mean (p95) | wall s mean (p95, max) | "
             "steps mean | replans |", "|---|---|---|---|---|---|---|"]
    for task, results in runs.items():
        ok = sum(r["success"] for r in results)
        sims = [r["sim"] for r in results]
        walls = [r["wall"] for r in results]
        lines.append(
            f"| {task} | {len(results)} | {ok}/{len(results)} ({100 * ok / len(results):.0f} %)"
            f" | {statistics.mean(sims):.1f} ({pct(sims, 0.95):.1f}) | "
            f"{statistics.mean(walls):.1f} ({pct(walls, 0.95):.1f}, {max(walls):.1f}) | "
            f"{statistics.mean(len(r['steps']) for r in results):.1f} | "
            f"{sum(r['replans'] for r in results)} |")
    return lines


def action_table(results: list[dict]) -> list[str]:
    per: dict[str, list[float]] = {}
    for r in results:
        for action, wall, _ in r["steps"]:
            per.setdefault(action, []).append(wall)
    lines = ["| action | executed | wall s mean | wall s p95 |", "|---|---|---|---|"]
    for action in sorted(per):
        values = per[action]
        lines.append(f"| {action} | {len(values)} | {statistics.mean(values):.2f} | "
                     f"{pct(values, 0.95):.2f} |")
    return lines


def shares(results: list[dict]) -> str:
    total = sum(r["timing"]["total"] for r in results)
    parts = {k: sum(r["timing"][k] for r in results) / total
             for k in ("planning", "simulation", "kb", "other")}
    return ", ".join(f"{k} {100 * v:.1f} %" for k, v in parts.items())


def load_stored(path: Path = STORED) -> dict[str, dict]:
    """The stored measurements: task (or ``GRASP``) -> {"when", "load", "runs"}."""
    if not path.is_file():
        return {}
    return json.loads(path.read_text(encoding="utf-8"))


def save_stored(stored: dict[str, dict], path: Path = STORED) -> None:
    """Write the stored measurements (see :func:`load_stored`)."""
    path.write_text(json.dumps(stored, indent=1, sort_keys=True) + "\n", encoding="utf-8")


def chosen_tasks(names: str | None) -> list[str]:
    """The demo tasks named in ``--tasks`` (comma-separated), all when None."""
    if names is None:
        return list(TASKS)
    chosen = [n.strip() for n in names.split(",") if n.strip()]
    unknown = [n for n in chosen if n not in TASKS]
    if unknown:
        raise SystemExit(f"unknown tasks {unknown}; known: {list(TASKS)}")
    return chosen


def run_tasks(tasks: list[str], runs: int, slow_runs: int) -> dict[str, list[dict]]:
    """Each of ``tasks`` over its seeds (``slow_runs`` for ``SLOW_TASKS``)."""
    results: dict[str, list[dict]] = {task: [] for task in tasks}
    for seed in range(max([runs, slow_runs] if tasks else [0])):
        for task in tasks:
            if seed >= (slow_runs if task in SLOW_TASKS else runs):
                continue
            result = one_run(TASKS[task], seed)
            results[task].append(result)
            print(f"{task} seed {seed}: {result['status']} verified={result['verified']} "
                  f"sim {result['sim']:.1f} s wall {result['wall']:.1f} s"
                  + (f" | {result['reason']}" if not result["success"] else ""), flush=True)
    return results


def run_grasp(count: int) -> list[dict]:
    """The pick-and-place with slipping grasps over ``count`` seeds."""
    grasp: list[dict] = []
    for seed in range(count):
        result = one_run(GRASP_GOAL, seed, jitter=False, at=COUNTER_BASE,
                         faults=Faults(fail_grasp=0.3, seed=seed))
        grasp.append(result)
        print(f"fail-grasp seed {seed}: {result['status']} slips {result['faults']} "
              f"replans {result['replans']} wall {result['wall']:.1f} s"
              + (f" | {result['reason']}" if not result["success"] else ""), flush=True)
    return grasp


def report(stored: dict[str, dict], fresh: set[str], elapsed: float) -> str:
    """The "Plan and execute" section from the stored measurements; ``fresh``: the keys
    measured in this run (the others are said to be carried over)."""
    runs = {task: stored[task]["runs"] for task in TASKS if task in stored}
    grasp = stored.get(GRASP, {}).get("runs", [])
    first = next((stored[k] for k in [*TASKS, GRASP] if k in fresh), None)
    when = first["when"] if first else "No runs this time."
    load = first["load"] if first else float("nan")
    everything = [r for results in runs.values() for r in results]
    body = [when + f" Load average at the start: {load:.1f} (other work on the "
            "machine slows wall times).", ""]
    old = [k for k in [*runs, *([GRASP] if grasp else [])] if k not in fresh]
    if old:
        body += ["Carried over from an earlier run of this benchmark (bench/bench_run.json): "
                 + "; ".join(f"{k} ({stored[k]['when'].split('; ')[-1].rstrip('.')})"
                             for k in old) + ".", ""]
    body += [f"Demo tasks on the demo home, {runs_phrase(runs)}, every object on a surface "
             f"and the robot's start jittered by up to {100 * JITTER:.0f} cm (no faults); a "
             "run succeeds when the goal is reached and verified on the whole simulated "
             "state. Wall times exclude building the world and robot "
             f"(mean {statistics.mean(r['setup'] for r in everything):.1f} s)." if everything
             else "No demo runs.", ""]
    if everything:
        body += summarise_tasks(runs)
        body += ["", "Wall time per executed action (all demo runs):", ""]
        body += action_table(everything)
        body += ["", f"Share of wall time: {shares(everything)}.", ""]
        failures = [f"{task} seed {r['seed']}: {r['reason']}" for task, results in runs.items()
                    for r in results if not r["success"]]
        if failures:
            body += ["Failed runs:", ""] + [f"- {f}" for f in failures] + [""]
    if grasp:
        ok = sum(r["success"] for r in grasp)
        slipped = [r for r in grasp if r["faults"]]
        body += [f"`--fail-grasp 0.3` (seeded) on one pick-and-place ({GRASP_GOAL}, from the "
                 f"counter), {len(grasp)} runs: reached and verified in {ok}/{len(grasp)} "
                 f"({100 * ok / len(grasp):.0f} %); {len(slipped)} runs had slips "
                 f"({sum(r['faults'] for r in grasp)} slips), "
                 f"{sum(r['replans'] for r in grasp)} replans in all; wall "
                 f"{statistics.mean(r['wall'] for r in grasp):.1f} s per run."]
        failures = [f"seed {r['seed']}: {r['reason']}" for r in grasp if not r["success"]]
        body += [""] + [f"- {f}" for f in failures] if failures else []
    body += ["", f"Targets: >= 95 % success without faults; a whole demo task under 30 s "
             f"wall; >= 95 % with slipping grasps. Benchmark wall time {elapsed / 60:.1f} min"
             + (" (this run)." if old else ".")]
    return "\n".join(body)


def runs_phrase(runs: dict[str, list[dict]]) -> str:
    """'25 seeds each' or, when the tasks had different counts, 'seeds 0 to n-1 each (n
    in the runs column)'."""
    counts = {len(results) for results in runs.values()}
    if len(counts) == 1:
        return f"{counts.pop()} seeds each"
    return "seeds 0 to n - 1 of each (n in the runs column)"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=50, help="seeds per demo task")
    parser.add_argument("--slow-runs", type=int, default=10,
                        help=f"seeds for the slow tasks ({', '.join(sorted(SLOW_TASKS))})")
    parser.add_argument("--tasks", help="comma-separated demo tasks to run (default: all); "
                        "the others are reported as stored in bench/bench_run.json")
    parser.add_argument("--grasp-runs", type=int, default=40, help="seeds with --fail-grasp "
                        "(0: report the stored ones)")
    parser.add_argument("--no-write", action="store_true",
                        help="do not touch RESULTS.md or bench/bench_run.json")
    args = parser.parse_args()
    tasks = chosen_tasks(args.tasks)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    when = machine_line()
    began = time.perf_counter()
    runs = run_tasks(tasks, args.runs, args.slow_runs)
    grasp = run_grasp(args.grasp_runs)
    elapsed = time.perf_counter() - began
    stored = load_stored()
    fresh = {task for task, results in runs.items() if results}
    if grasp:
        fresh.add(GRASP)
    for key, results in [*runs.items(), (GRASP, grasp)]:
        if results:
            stored[key] = {"when": when, "load": load, "runs": results}
    text = report(stored, fresh, elapsed)
    print(text)
    if not args.no_write:
        save_stored(stored)
        write_section("Plan and execute", text)


if __name__ == "__main__":
    main()
