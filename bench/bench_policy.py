"""Benchmark of PPDDL policies: the seed recycle policy (target: built in under 10 s), how
building grows with the number of uncertain objects, and simulation of the policy against
replanning executors. Writes the "Policies" section of bench/RESULTS.md.

Run: ``.venv/bin/python bench/bench_policy.py``
"""

from __future__ import annotations

import re
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

from results import write_section  # noqa: E402

from homekb.planning.determinize import DeterminizedPlanner  # noqa: E402
from homekb.planning.policy import build_policy, classify  # noqa: E402
from homekb.planning.ppddl import (  # noqa: E402
    ground,
    parse_domain,
    parse_problem,
    read_domain,
)
from homekb.planning.simulate import simulate_policy, simulate_replanning  # noqa: E402

DOMAIN = ROOT / "domains" / "recycle.ppddl"
PROBLEM = ROOT / "domains" / "recycle-uncertain.ppddl"
TRIALS = 1000
SEED = 0
# objects made uncertain one after the other (bottle1 is the seed problem's)
UNCERTAIN = [("bottle1", "region1", ("region1", "region2", "region3")),
             ("bottle2", "region2", ("region2", "region3", "region4")),
             ("can3", "region3", ("region3", "region4", "region1")),
             ("pouch3", "region4", ("region4", "region1", "region2"))]


def variant(k: int) -> str:
    """The seed problem with the first ``k`` objects of UNCERTAIN uncertain."""
    text = PROBLEM.read_text()
    text = re.sub(r"\(probabilistic 0\.34 \(at bottle1 region1\)\s*0\.33 \(at bottle1 region2\)"
                  r"\s*0\.33 \(at bottle1 region3\)\)", "(at bottle1 region1)", text)
    for obj, home, regions in UNCERTAIN[:k]:
        block = (f"(probabilistic 0.34 (at {obj} {regions[0]}) 0.33 (at {obj} {regions[1]}) "
                 f"0.33 (at {obj} {regions[2]}))")
        text = text.replace(f"(at {obj} {home})", block, 1)
    return text


def build(task, repeats: int = 1, **options):
    runs = []
    for _ in range(repeats):
        planner = DeterminizedPlanner(task, "all-outcome")
        runs.append(build_policy(task, planner, **options))
    seconds = statistics.median(r.seconds for r in runs)
    return runs[0], seconds


def main() -> None:
    domain = read_domain(DOMAIN)
    header = ("| uncertain objects | initial states | build (s) | Fast Downward calls | "
              "per call (s) | slips connected without a call | rules | reachable states | "
              "status | class |")
    rows = [header, "|---|---|---|---|---|---|---|---|---|---|"]
    seed_result = None
    seed_seconds = 0.0
    for k in range(len(UNCERTAIN) + 1):
        problem = parse_problem(variant(k), domain, f"recycle-uncertain (k={k})")
        task = ground(domain, problem)
        result, seconds = build(task, repeats=3 if k == 1 else 1)
        check = classify(task, result.policy)
        per_call = result.planner_seconds / max(1, result.planner_calls)
        rows.append(f"| {k} | {len(task.initial_states)} | {seconds:.2f} | "
                    f"{result.planner_calls} | {per_call:.3f} | {result.connected} | "
                    f"{result.policy.size} | {check.reachable_states} | {result.status} | "
                    f"{check.policy_class} |")
        print(rows[-1], flush=True)
        if k == 1:
            seed_task, seed_result, seed_seconds, seed_check = task, result, seconds, check

    assert seed_result is not None
    ablation = ["| construction | build (s) | Fast Downward calls | rules | class |",
                "|---|---|---|---|---|"]
    for label, options in (("regression + one-step connection (default)", {}),
                           ("no one-step connection", {"connect": False}),
                           ("no regression (exact states as conditions)", {"regression": False}),
                           ("neither", {"connect": False, "regression": False})):
        result, seconds = build(seed_task, **options)
        kind = classify(seed_task, result.policy).policy_class
        ablation.append(f"| {label} | {seconds:.2f} | {result.planner_calls} | "
                        f"{result.policy.size} | {kind} |")
        print(ablation[-1], flush=True)

    sims = []
    policy_run = simulate_policy(seed_task, seed_result.policy, trials=TRIALS, seed=SEED)
    sims.append(("policy", policy_run))
    for mode in ("most-likely", "all-outcome"):
        run = simulate_replanning(seed_task, DeterminizedPlanner(seed_task, mode),
                                  trials=TRIALS, seed=SEED)
        sims.append((f"replanning ({mode})", run))
    sim_rows = ["| executor | success | mean actions | p95 actions | max | replans per run | "
                "Fast Downward calls | wall time (s) |", "|---|---|---|---|---|---|---|---|"]
    for label, run in sims:
        replans = "" if run.mean_replans is None else f"{run.mean_replans:.2f}"
        calls = "" if label == "policy" else str(run.planner_calls)
        sim_rows.append(f"| {label} | {run.success_rate:.3f} | {run.mean_actions:.2f} | "
                        f"{run.p95_actions} | {run.max_actions} | {replans} | {calls} | "
                        f"{run.seconds:.2f} |")
        print(sim_rows[-1], flush=True)

    # the fixed cost of one Fast Downward call: a one-action problem
    tiny_domain = parse_domain("(define (domain tiny) (:requirements :strips)"
                               " (:predicates (done)) (:action finish :parameters ()"
                               " :effect (done)))")
    tiny = ground(tiny_domain, parse_problem("(define (problem t) (:domain tiny) (:init)"
                                             " (:goal (done)))", tiny_domain))
    costs = []
    for _ in range(5):
        planner = DeterminizedPlanner(tiny)
        started = time.monotonic()
        planner.plan(tiny.initial_states[0][1])
        costs.append(time.monotonic() - started)
    fixed = statistics.median(costs)

    verdict = "ok" if seed_seconds < 10 else "MISSED"
    import platform

    import unified_planning

    body = [
        f"Machine: {platform.machine()}, Python {platform.python_version()}, "
        f"unified-planning {unified_planning.__version__}, Fast Downward lama-first through "
        f"up-fast-downward; {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}.",
        "",
        "Command: `.venv/bin/python bench/bench_policy.py`. Domain `domains/recycle.ppddl` "
        "(pick succeeds with 0.8, else the detection is lost); problem "
        "`domains/recycle-uncertain.ppddl` (the 10-object seed problem with bottle1 in "
        "region1/2/3 with 0.34/0.33/0.33) and variants with more objects made uncertain the "
        "same way (k = 0 to 4, 3^k initial states). PRP-style construction on the all-outcome "
        "determinisation: a Fast Downward call for each reached state that no rule handles "
        "and from which no single action leads into a handled state; build timeout 120 s.",
        "",
        f"**Seed PPDDL recycle policy: built in {seed_seconds:.2f} s (median of 3; target "
        f"< 10 s: {verdict})**, {seed_result.policy.size} rules, "
        f"{seed_check.reachable_states} reachable states, class {seed_check.policy_class}, "
        f"{seed_result.planner_calls} Fast Downward calls taking "
        f"{seed_result.planner_seconds:.2f} s of it.",
        "",
        *rows,
        "",
        f"Each Fast Downward call costs ~"
        f"{seed_result.planner_seconds / max(1, seed_result.planner_calls):.2f} s, of which "
        f"{fixed:.2f} s is the fixed cost of any call (a one-action problem: unified-planning "
        "writes PDDL, Fast Downward starts, translates and searches, unified-planning "
        "validates the plan). With the one-step connection a slipped grasp never needs the "
        "planner (detecting the object again leads back to the state before the grasp), so "
        "the calls are one per initial state and building grows linearly with the number of "
        "initial states (3^k here). What each part saves on the seed problem:",
        "",
        *ablation,
        "",
        "Regression saves nothing here: lama-first detects objects ahead of picking them, and "
        "a slip then leaves a pattern of detections that no earlier plan's regressed "
        "condition allows (detect needs its object undetected), so the states needing a new "
        "plan are the same as without it.",
        "",
        f"Simulation of the seed problem, {TRIALS} trials each, seed {SEED} (the same random "
        "numbers for every executor); action counts over the successful runs. Replanning "
        "plans with Fast Downward from the current state after every surprise; its plans are "
        "cached by state across trials, so the calls column counts distinct states planned "
        "from.",
        "",
        *sim_rows,
        "",
        "In this domain a slip is never fatal, so replanning succeeds as often as the policy "
        "and, planning with the same planner from the same states, takes the same actions; "
        "the policy's advantage is that it needs no planner at run time. Where an outcome "
        "is a dead end (tests/planning: a bridge with a 10% fall), the policy avoids it and "
        "succeeds always while most-likely replanning succeeds ~90%.",
    ]
    write_section("Policies", "\n".join(body))
    print("\n".join(body))


if __name__ == "__main__":
    main()
