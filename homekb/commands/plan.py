"""``homekb plan``: a validated plan for a goal in a home, or for given PDDL files.

``homekb plan GOAL [--map M ...]`` plans in the household domain from the KB's
current state; GOAL is a formula with KB names (``"(in Cup67 Dishwasher30)"``),
a placement task from ``homekb place-at --json`` (JSON text or a ``.json`` file),
or ``tidy``. ``homekb plan --domain FILE --problem FILE`` plans a PDDL problem
without a map. Exit status: 0 with a plan, 1 without one (no-plan, timeout), 2 on
bad input or a planner error.
"""

from __future__ import annotations

import argparse
import textwrap
from typing import Any

from homekb.cli_common import add_json, add_map_options, emit, open_kb
from homekb.kb.errors import HomekbError, InputError

EXAMPLES = """\
examples:
  homekb plan "(in Cup67 Dishwasher30)"
  homekb plan "(in CowsMilk-Product101 Refrigerator20)" --optimal
  homekb plan tidy --map demo --emit-pddl out/
  homekb place-at Cup81 0.85 3.5 0.8 --json > task.json && homekb plan task.json
  homekb plan --domain recycle --problem domains/recycle-seed.pddl --json
"""


DESCRIPTION = ("Build a planning problem from the KB's current state for GOAL (a formula "
               "with KB names, a place-at task, or tidy), find out first whether something "
               "makes it unreachable (an object that fits no allowed place, a container that "
               "cannot be opened, an unreachable place), solve it with Fast Downward "
               "(lama-first; A* with LM-cut with --optimal) and check the plan with "
               "unified-planning's validator. Costs are centimetres of driving; manipulation "
               "actions cost 20-30. With --problem, plan a PDDL domain and problem without a "
               "map.")


class PlanningFailed(HomekbError):
    """The planner failed (not a missing plan): printed as one line, exit status 2."""


def register(commands: Any) -> None:
    """Add the ``plan`` subcommand to the CLI's subparsers."""
    parser = commands.add_parser(
        "plan", help="plan a goal in a home (or a PDDL problem) with Fast Downward",
        formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EXAMPLES,
        description=textwrap.fill(DESCRIPTION, 79))
    parser.add_argument("goal", nargs="?", metavar="GOAL",
                        help="'(in Cup67 Dishwasher30)', a place-at task (JSON or .json "
                             "file), or 'tidy'")
    add_map_options(parser, preferences=True)
    parser.add_argument("--domain", default=None, metavar="NAME|FILE",
                        help="domain: household (default with GOAL), recycle, or a file")
    parser.add_argument("--problem", default=None, metavar="FILE",
                        help="a PDDL problem file for --domain (no map, no GOAL)")
    parser.add_argument("--robot-at", default=None, metavar="FURNITURE|X,Y",
                        help="where the robot starts: a piece of furniture (its base place) "
                             "or map x,y (default: the middle of the rooms)")
    parser.add_argument("--optimal", action="store_true",
                        help="an optimal plan (A* with LM-cut) instead of lama-first")
    parser.add_argument("--anytime", action="store_true",
                        help="keep improving the plan (Fast Downward's anytime LAMA, which "
                             "minds costs) until --timeout, and give the cheapest")
    parser.add_argument("--timeout", type=float, default=30.0, metavar="S",
                        help="seconds the planner may take (default: 30)")
    parser.add_argument("--emit-pddl", default=None, metavar="DIR",
                        help="write domain.pddl, problem.pddl and plan.pddl into DIR")
    add_json(parser)
    parser.set_defaults(handler=run)


def _robot_at(text: str | None) -> Any:
    if text is None:
        return None
    parts = text.replace(" ", "").split(",")
    if len(parts) == 2:
        try:
            return (float(parts[0]), float(parts[1]))
        except ValueError:
            pass
    return text


def run(args: argparse.Namespace) -> int:
    """Plan and print; the exit status says whether there is a plan."""
    if args.anytime and args.optimal:
        raise InputError("--anytime improves satisficing plans: not with --optimal")
    if args.timeout <= 0:
        raise InputError(f"--timeout must be positive, got {args.timeout:g}")
    if args.problem is not None:
        if args.goal is not None:
            raise InputError("give either GOAL (planning in a map) or --domain and --problem, "
                             "not both")
        return _run_files(args)
    if args.goal is None:
        raise InputError("give a GOAL ('(in Cup67 Dishwasher30)', a place-at task, or "
                         "tidy), or --domain FILE --problem FILE")
    return _run_goal(args)


def _status_code(status: str) -> int:
    if status in ("solved", "solved-optimally"):
        return 0
    if status == "error":
        return 2
    return 1


def _run_goal(args: argparse.Namespace) -> int:
    from homekb.kb.namespaces import local_name
    from homekb.planning.household import emit_pddl, plan_household
    from homekb.planning.problem import HOUSEHOLD_DOMAIN, domain_path

    domain = HOUSEHOLD_DOMAIN if args.domain is None else domain_path(args.domain)
    if domain.stem in ("recycle",) and args.domain is not None and "/" not in args.domain:
        raise InputError("the recycle domain plans given problems: use --domain recycle "
                         "--problem FILE")
    kb = open_kb(args)
    answer = plan_household(kb, args.goal, optimal=args.optimal, timeout=args.timeout,
                            robot_at=_robot_at(args.robot_at), domain=domain,
                            anytime=args.anytime)
    written: dict[str, Any] = {}
    if args.emit_pddl and answer.problem is not None:
        hp = answer.problem
        written = emit_pddl(hp.problem, args.emit_pddl, answer.result, writer=hp.writer)
    if answer.status == "error":
        raise PlanningFailed(f"planner error: {answer.message}")
    data = answer.to_dict()
    if written:
        data["pddl"] = {k: str(v) for k, v in written.items()}

    def text() -> str:
        head = f"{answer.status}"
        if answer.steps:
            head += f": {len(answer.steps)} steps, cost {answer.cost:g}"
        search = ("A* with LM-cut" if args.optimal else
                  "anytime LAMA" if args.anytime else "lama-first")
        head += (f" ({search}; "
                 f"{answer.generation_seconds:.2f} s to build, "
                 f"{answer.solve_seconds:.2f} s to solve)")
        lines = [head]
        width = len(str(len(answer.steps)))
        for number, step in enumerate(answer.steps, 1):
            names = " ".join(local_name(a) for a in step["args"])
            lines.append(f"{number:>{width}}. {step['action']} {names}  [{step['cost']:g}]")
        if answer.status not in ("solved", "solved-optimally") and answer.message:
            lines.append(answer.message)
        lines += [f"note: {n}" for n in answer.notes]
        lines += [f"wrote {path}" for path in written.values()]
        return "\n".join(lines)

    emit(args, data, text)
    return _status_code(answer.status)


def _run_files(args: argparse.Namespace) -> int:
    from homekb.planning.household import emit_pddl, plan_pddl_files
    from homekb.planning.solve import action_cost

    if args.domain is None:
        raise InputError("--problem needs --domain (a name such as recycle, or a file)")
    problem, result = plan_pddl_files(args.domain, args.problem, optimal=args.optimal,
                                      timeout=args.timeout, anytime=args.anytime)
    written = emit_pddl(problem, args.emit_pddl, result) if args.emit_pddl else {}
    if result.status == "error":
        raise PlanningFailed(f"planner error: {result.message}")
    costs = [action_cost(problem, ai) for ai in result.plan.actions] if result.plan else []
    steps = [{**s, "cost": c} for s, c in zip(result.steps, costs, strict=True)]
    data = {"status": result.status, "steps": steps, "cost": result.cost,
            "message": result.message, "seconds": round(result.seconds, 3)}
    if written:
        data["pddl"] = {k: str(v) for k, v in written.items()}

    def text() -> str:
        lines = [result.status + (f": {len(steps)} steps, cost {result.cost:g}"
                                  if result.cost is not None else "")
                 + f" ({result.seconds:.2f} s)"]
        width = len(str(len(steps)))
        for number, step in enumerate(steps, 1):
            lines.append(f"{number:>{width}}. {step['action']} {' '.join(step['args'])}"
                         f"  [{step['cost']:g}]")
        if not result.solved and result.message:
            lines.append(result.message)
        lines += [f"wrote {path}" for path in written.values()]
        return "\n".join(lines)

    emit(args, data, text)
    return _status_code(result.status)
