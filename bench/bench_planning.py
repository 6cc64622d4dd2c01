"""Planning benchmark: tidy-up on generated homes, against planning one object at a time.

Run ``python bench/bench_planning.py`` (``make bench``); it rewrites the
"## Planning" section of ``bench/RESULTS.md`` and leaves the other sections alone.

Each generated home is one long kitchen: base units with doors along the north
and south walls (cupboards with hinged doors, drawers, a dishwasher and a
refrigerator), tables down the middle, and N misplaced objects (cups, plates,
saucers, forks, milk, butter) on the tables. For each home the benchmark measures:

- **generation**: :func:`homekb.planning.problem.build_problem` for ``tidy`` (storage
  places, fit facts, base places and path distances, the unified-planning problem);
- **solve**: :func:`homekb.planning.solve.solve` (Fast Downward ``lama-first``,
  plan validated), with plan length and cost;
- **anytime**: the same problem with Fast Downward's anytime LAMA for 10 s, its
  cheapest plan's cost;
- **baseline**: the same problem solved one object at a time: a plan for the first
  misplaced object alone, then from that plan's final state a plan for the next,
  and so on; its total cost, length and solve time, and a check that the
  concatenated plan is valid for the whole tidy problem.

Then the seed recycle problem of MISSION.md section 5.
"""

from __future__ import annotations

import math
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

from results import machine_line, write_section  # noqa: E402

SIZES = (5, 10, 20, 40, 80)
#: Kinds of misplaced object, each a homekb home-file class with a size.
KINDS = (("Cup", [0.08, 0.08, 0.10]), ("DinnerPlate", [0.25, 0.25, 0.02]),
         ("Saucer", [0.15, 0.15, 0.02]), ("DinnerFork", [0.20, 0.03, 0.02]),
         ("CowsMilk-Product", [0.07, 0.07, 0.20]), ("Butter", [0.10, 0.06, 0.04]))
UNIT = 0.6  # width of a base unit
#: Generation and solve are timed this many times; the table gives the fastest.
REPEATS = 3
#: The time budget of the anytime (plan-improving) run.
ANYTIME_SECONDS = 10.0


def containers_for(objects: int) -> int:
    """Containers with doors in the home of ``objects`` misplaced objects (10 to 40)."""
    return max(10, min(40, objects // 2))


def home_text(objects: int, containers: int) -> str:
    """A generated home (homekb home-file YAML)."""
    per_wall = math.ceil(containers / 2)
    length = max(6.0, per_wall * UNIT + 2.0)
    lines = ["homekb: 1", "map: SemanticEnvironmentMap_Bench", "rooms:",
             f"  - {{name: Kitchen1, class: Kitchen, box: {{x: [0, {length:.2f}], "
             f"y: [0, 5]}}}}", "furniture:"]
    kinds = ["Refrigerator", "Dishwasher"] + [
        "Cupboard" if i % 3 else "Drawer" for i in range(containers - 2)]
    for i, kind in enumerate(kinds):
        wall, slot = i % 2, i // 2
        x = 1.0 + UNIT / 2 + slot * UNIT
        y, facing = (4.7, -90) if wall == 0 else (0.3, 90)
        height = 1.8 if kind == "Refrigerator" else 0.86
        name = f"{kind}{i + 1}"
        side = "bottom" if kind == "Dishwasher" else "right"
        joint = (f"{{name: Slider{i + 1}, type: prismatic, min: 0.0, max: 0.45}}"
                 if kind == "Drawer" else
                 f"{{name: Hinge{i + 1}, type: hinged, side: {side}, min: 0.0, max: 1.57}}")
        lines += [f"  - name: {name}", f"    class: {kind}",
                  f"    pose: {{x: {x:.3f}, y: {y}, facing: {facing}}}",
                  f"    size: {{depth: 0.6, width: {UNIT - 0.004:.3f}, height: {height}}}",
                  "    parts:", f"      - name: Front{i + 1}", f"        joint: {joint}",
                  "        parts:",
                  f"          - {{name: Handle{i + 1}, class: Handle, size: [0.03, 0.2, 0.02]}}"]
    tables = max(1, math.ceil(objects / 12))
    table_names = []
    for t in range(tables):
        x = 1.5 + (t * (length - 3.0) / max(1, tables - 1) if tables > 1 else length / 2 - 1.5)
        name = f"KitchenTable{t + 1}"
        table_names.append(name)
        lines += [f"  - name: {name}", "    class: KitchenTable",
                  f"    pose: {{x: {x:.3f}, y: 2.5, yaw: 0}}",
                  "    size: {depth: 0.8, width: 1.2, height: 0.75}"]
    lines.append("objects:")
    for k in range(objects):
        kind, size = KINDS[k % len(KINDS)]
        table = table_names[k // 12]
        slot = k % 12
        at_x, at_y = -0.3 + (slot % 3) * 0.3, -0.45 + (slot // 3) * 0.3
        lines.append(f"  - {{name: {kind.replace('-', '')}{1000 + k}, class: {kind}, "
                     f"on: {table}, at: {{x: {at_x:.2f}, y: {at_y:.2f}}}, size: {size}}}")
    return "\n".join(lines) + "\n"


def open_home(objects: int, containers: int):
    from homekb.kb.maps import open_kb

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "bench-home.yaml"
        path.write_text(home_text(objects, containers), encoding="utf-8")
        kb = open_kb([str(path)])
    kb.refresh()
    return kb


# ------------------------------------------------------------------ one at a time
def _dynamic_fluents(hp):
    """Every grounding of the fluents actions change, as unified-planning expressions."""
    from itertools import product

    problem = hp.problem
    changed = {e.fluent.fluent() for a in problem.actions for e in a.effects}
    by_type: dict = {}
    for obj in problem.all_objects:
        t = obj.type
        while t is not None:
            by_type.setdefault(t, []).append(obj)
            t = t.father
    for fluent in problem.fluents:
        if fluent.name not in {f.name for f in changed}:
            continue
        pools = [by_type.get(p.type, []) for p in fluent.signature]
        for args in product(*pools):
            yield fluent(*args)


def one_at_a_time(hp, timeout: float = 60.0) -> dict:
    """Solve ``hp``'s tidy goal object by object, each from the last plan's final state."""
    from unified_planning.plans import SequentialPlan

    from homekb.planning.solve import solve, validate

    problem_goal = hp.problem.goals[0]
    parts = list(problem_goal.args) if problem_goal.is_and() else [problem_goal]
    objects = [p for p in parts if not p.is_not()]  # (stowed o), one per misplaced object
    closing = [p for p in parts if p.is_not()]      # containers closed at the end
    fluents = list(_dynamic_fluents(hp))
    em = hp.problem.environment.expression_manager
    state = None
    actions: list = []
    seconds = 0.0
    for part in objects:
        problem = hp.problem.clone()
        problem.clear_goals()
        if state is not None:
            for f in fluents:
                problem.set_initial_value(f, state.get_value(f))
        problem.add_goal(em.And(part, *closing))
        result = solve(problem, timeout=timeout)
        seconds += result.seconds
        if not result.solved:
            return {"status": result.status, "seconds": seconds}
        actions += result.plan.actions
        state = result.trace[-1]
    plan = SequentialPlan(actions, environment=hp.problem.environment)
    valid, cost, reason, _ = validate(hp.problem, plan)
    return {"status": "solved" if valid else f"invalid: {reason}", "seconds": seconds,
            "length": len(actions), "cost": cost}


# ------------------------------------------------------------------ runs
def run_home(objects: int) -> dict:
    from homekb.planning.problem import build_problem
    from homekb.planning.solve import solve

    containers = containers_for(objects)
    kb = open_home(objects, containers)
    generations, results = [], []
    for _ in range(REPEATS):  # best of REPEATS: the machine is shared
        started = time.perf_counter()
        hp = build_problem(kb, "tidy")
        generations.append(time.perf_counter() - started)
        results.append(solve(hp.problem, timeout=120))
    generation = min(generations)
    result = min(results, key=lambda r: r.seconds)
    misplaced = len(hp.goal.targets)
    improved = solve(hp.problem, anytime=True, timeout=ANYTIME_SECONDS)
    baseline = one_at_a_time(hp)
    return {"objects": objects, "containers": containers, "misplaced": misplaced,
            "generation": generation, "solve": result.seconds, "status": result.status,
            "length": len(result.steps), "cost": result.cost, "baseline": baseline,
            "anytime": improved}


def run_recycle() -> dict:
    from homekb.planning.problem import read_pddl
    from homekb.planning.solve import solve

    domains = ROOT / "domains"
    started = time.perf_counter()
    problem = read_pddl(domains / "recycle.pddl", domains / "recycle-seed.pddl")
    read = time.perf_counter() - started
    result = solve(problem, timeout=60)
    optimal = solve(problem, optimal=True, timeout=60)
    return {"read": read, "solve": result.seconds, "status": result.status,
            "length": len(result.steps), "optimal": optimal}


def _number(value: float | None) -> str:
    return "" if value is None else f"{value:g}"


def _anytime(row: dict) -> str:
    result = row["anytime"]
    if not result.solved:
        return result.status
    return f"{result.cost:g}"


def growth(rows: list[dict], key) -> str:
    """The exponent k of time ~ n^k between consecutive homes, and over the whole range."""
    def k(a: dict, b: dict) -> str:
        ta, tb = key(a), key(b)
        if ta <= 0 or tb <= 0:
            return "n/a"
        return f"{math.log(tb / ta) / math.log(b['objects'] / a['objects']):.2f}"

    steps = ", ".join(f"{a['objects']}->{b['objects']}: {k(a, b)}"
                      for a, b in zip(rows, rows[1:], strict=False))
    return f"{k(rows[0], rows[-1])} overall ({steps})"


def main() -> None:
    import os

    import homekb.planning.solve  # noqa: F401  (imports unified-planning before timing)

    load = " / ".join(f"{v:.1f}" for v in os.getloadavg())

    rows = []
    for n in SIZES:
        row = run_home(n)
        rows.append(row)
        b = row["baseline"]
        print(f"{n:3d} objects, {row['containers']} containers: generation "
              f"{row['generation']:.2f} s, solve {row['solve']:.2f} s, {row['status']}, "
              f"{row['length']} steps, cost {row['cost']}; one at a time: {b['status']}, "
              f"{b.get('seconds', 0):.2f} s, {b.get('length')} steps, cost {b.get('cost')}",
              flush=True)
    recycle = run_recycle()
    print(f"recycle seed: {recycle['status']}, {recycle['length']} steps, "
          f"{recycle['solve']:.2f} s; optimal {recycle['optimal'].status}", flush=True)

    import unified_planning

    table = ["| misplaced objects | containers with doors | generation (s) | solve (s) | total (s) "
             "| target | plan length | plan cost | one at a time: solve (s) | length | cost "
             "| cost vs one at a time | anytime cost (10 s) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    targets = {20: 1.0, 80: 10.0}
    for row in rows:
        total = row["generation"] + row["solve"]
        target = targets.get(row["objects"])
        mark = "" if target is None else (f"< {target:g} s " + ("ok" if total < target
                                                                else "missed"))
        b = row["baseline"]
        ratio = (f"{row['cost'] / b['cost']:.2f}x" if b.get("cost") and row["cost"]
                 else "")
        table.append(
            f"| {row['objects']} | {row['containers']} | {row['generation']:.2f} | "
            f"{row['solve']:.2f} | {total:.2f} | {mark} | {row['length']} | "
            f"{row['cost']:g} | {b.get('seconds', float('nan')):.2f} | {b.get('length', '')} | "
            f"{_number(b.get('cost'))} | {ratio} | {_anytime(row)} |")
    opt = recycle["optimal"]
    body = "\n".join([
        machine_line().rstrip(".") + f", unified-planning {unified_planning.__version__}, "
        f"up-fast-downward 0.5.2; load average {load} when the run started.",
        "",
        "Command: `python bench/bench_planning.py` (`make bench`). Tidy-up on generated "
        "kitchens (base units with doors along two walls: cupboards, drawers, a dishwasher, "
        "a refrigerator; the misplaced objects on tables in the middle). 'generation' is "
        "`build_problem(kb, 'tidy')` (storage places, fit facts, base places and path "
        "distances, the unified-planning problem); 'solve' is Fast Downward lama-first "
        "through unified-planning plus the plan validator; both the fastest of "
        f"{REPEATS} runs. 'one at a time' solves the same "
        "problem object by object, each from the previous plan's final state (the "
        "concatenated plan is validated against the whole tidy problem). 'anytime' is the "
        "same problem with `solve(..., anytime=True, timeout=10)`: Fast Downward's "
        "seq-sat-lama-2011, which minds action costs, improving its plan for 10 s. Costs "
        "are centimetres of driving plus 20-30 per manipulation.",
        "",
        *table,
        "",
        f"How time grows with the number of objects n (time ~ n^k): generation k = "
        f"{growth(rows, lambda r: r['generation'])}; solve k = "
        f"{growth(rows, lambda r: r['solve'])}; one at a time k = "
        f"{growth(rows, lambda r: r['baseline'].get('seconds', 0))}. Generation is "
        "dominated by fixed costs (storage-place queries per kind of object, the base map); "
        "the joint solve is mostly fixed costs up to 20 objects and grows faster than "
        "linearly beyond (Fast Downward's search: each state has a navigate per base place "
        "and a place-on per surface); one at a time pays a whole translation of the home per "
        "object, so its time grows with n times the problem size. lama-first ignores costs "
        "(it searches for short plans), which is why its plans cost about as much as the "
        "greedy one-at-a-time ones; the anytime search, which minds costs, cuts that by a "
        "fifth to a half within 10 s where it gets past its first plan (not at 80 objects).",
        "",
        f"Seed recycle problem (4 bottles, 3 cans, 3 pouches, 4 regions, 2 bins): "
        f"{recycle['status']}, {recycle['length']} steps, read {recycle['read']:.2f} s, "
        f"solve {recycle['solve']:.2f} s (lama-first); optimal search: {opt.status}"
        + (f", {len(opt.steps)} steps, {opt.seconds:.2f} s" if opt.solved
           else f" ({opt.message})") + ".",
    ])
    write_section("Planning", body)
    print("wrote the Planning section of bench/RESULTS.md")


if __name__ == "__main__":
    main()
