"""Benchmark of plan-and-execute (``homekb run``) on the demo home.

1. **Demo tasks, jittered**: three tasks (Cup81 from the counter into Drawer50,
   which must be opened and closed; the milk from the kitchen table into the
   refrigerator; Cup81 into the dishwasher under the counter, its door let down),
   each as its own run, over ``--runs`` seeds. Each seed moves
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

Writes the "Plan and execute" section of bench/RESULTS.md.

Run: ``.venv/bin/python bench/bench_run.py [--runs 50] [--grasp-runs 40]``
"""

from __future__ import annotations

import argparse
import math
import os
import random
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

from results import machine_line, write_section  # noqa: E402

from homekb.executor.faults import Faults  # noqa: E402
from homekb.executor.run import Executor, load_world, place_robot  # noqa: E402
from homekb.kb.computables import IN, ON  # noqa: E402
from homekb.kb.maps import open_kb  # noqa: E402
from homekb.kb.verify import movable_objects  # noqa: E402
from homekb.planning.navigation import default_start  # noqa: E402

TASKS = {"cup into Drawer50": "(in Cup81 Drawer50)",
         "milk into Refrigerator20": "(in CowsMilk-Product101 Refrigerator20)",
         "cup into Dishwasher30": "(in Cup81 Dishwasher30)"}
GRASP_GOAL = "(on Cup81 KitchenTable100)"
COUNTER_BASE = (2.25, 2.85)
JITTER = 0.05


def disc(rng: random.Random, radius: float) -> np.ndarray:
    """A point uniform in the disc of ``radius``."""
    r, a = radius * math.sqrt(rng.random()), rng.uniform(0, 2 * math.pi)
    return np.array([r * math.cos(a), r * math.sin(a)])


def jittered_kb(seed: int):
    """The demo home with every object standing on a surface moved by up to 5 cm."""
    rng = random.Random(seed)
    kb = open_kb(["demo"])
    kb.refresh()
    for obj in sorted(movable_objects(kb), key=str):
        if (obj, IN, None) in kb.derived or (obj, ON, None) not in kb.derived:
            continue
        pose = kb.pose(obj)
        if pose is None:
            continue
        pose = pose.copy()
        pose[:2, 3] += disc(rng, JITTER)
        kb.set_pose(obj, pose)
    x, y = default_start(kb)
    start = np.array([x, y]) + disc(rng, JITTER)
    return kb, (float(start[0]), float(start[1]))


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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=50, help="seeds per demo task")
    parser.add_argument("--grasp-runs", type=int, default=40, help="seeds with --fail-grasp")
    parser.add_argument("--no-write", action="store_true", help="do not touch RESULTS.md")
    args = parser.parse_args()
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    began = time.perf_counter()
    runs: dict[str, list[dict]] = {task: [] for task in TASKS}
    for seed in range(args.runs):
        for task, goal in TASKS.items():
            result = one_run(goal, seed)
            runs[task].append(result)
            print(f"{task} seed {seed}: {result['status']} verified={result['verified']} "
                  f"sim {result['sim']:.1f} s wall {result['wall']:.1f} s"
                  + (f" | {result['reason']}" if not result["success"] else ""), flush=True)
    grasp: list[dict] = []
    for seed in range(args.grasp_runs):
        result = one_run(GRASP_GOAL, seed, jitter=False, at=COUNTER_BASE,
                         faults=Faults(fail_grasp=0.3, seed=seed))
        grasp.append(result)
        print(f"fail-grasp seed {seed}: {result['status']} slips {result['faults']} "
              f"replans {result['replans']} wall {result['wall']:.1f} s"
              + (f" | {result['reason']}" if not result["success"] else ""), flush=True)
    elapsed = time.perf_counter() - began
    everything = [r for results in runs.values() for r in results]
    body = [machine_line() + f" Load average at the start: {load:.1f} (other work on the "
            "machine slows wall times).", "",
            f"Demo tasks on the demo home, {args.runs} seeds each, every object on a surface "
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
             f"wall; >= 95 % with slipping grasps. Benchmark wall time {elapsed / 60:.1f} min."]
    text = "\n".join(body)
    print(text)
    if not args.no_write:
        write_section("Plan and execute", text)


if __name__ == "__main__":
    main()
