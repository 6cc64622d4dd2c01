"""``homekb policy DOMAIN PROBLEM``: a strong-cyclic policy for a PPDDL problem, checked and
simulated, beside a replanning executor's simulation.

DOMAIN and PROBLEM are PPDDL files, or names of files in homekb's ``domains/`` folder
(``recycle`` for ``domains/recycle.ppddl``, ``recycle-uncertain`` for the seed problem with
the uncertain bottle).
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from homekb.cli_common import add_json, emit
from homekb.kb.errors import InputError

EXAMPLES = """\
examples:
  homekb policy recycle recycle-uncertain
  homekb policy domains/recycle.ppddl domains/recycle-uncertain.ppddl --trials 1000 --json
"""


def register(commands: Any) -> None:
    """Add the ``policy`` subcommand to the CLI's subparsers."""
    parser = commands.add_parser(
        "policy", help="a strong-cyclic policy for a PPDDL problem, simulated",
        formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EXAMPLES,
        description="Read a PPDDL domain and problem (probabilistic effects and "
                    "probabilistic initial facts), build a policy the way PRP does (Fast "
                    "Downward on the all-outcome determinisation from every state the policy "
                    "reaches, over every possible initial state), classify it (strong, "
                    "strong-cyclic or not-closed), and simulate it; simulate a replanning "
                    "executor beside it for comparison. Exit status 0 when the policy is "
                    "strong or strong-cyclic, 1 otherwise.")
    parser.add_argument("domain", metavar="DOMAIN", help="PPDDL domain file or domains/ name")
    parser.add_argument("problem", metavar="PROBLEM", help="PPDDL problem file or domains/ name")
    parser.add_argument("--trials", type=int, default=1000, metavar="N",
                        help="simulated runs of each executor (default: 1000)")
    parser.add_argument("--seed", type=int, default=0, metavar="N",
                        help="random seed of the simulations (default: 0)")
    parser.add_argument("--timeout", type=float, default=120.0, metavar="S",
                        help="seconds for building the policy (default: 120)")
    parser.add_argument("--replan-on", choices=["most-likely", "all-outcome"],
                        default="most-likely",
                        help="the determinisation the replanning executor plans on "
                             "(default: most-likely)")
    parser.add_argument("--max-steps", type=int, default=1000, metavar="N",
                        help="actions after which a simulated run counts as failed "
                             "(default: 1000)")
    add_json(parser)
    parser.set_defaults(handler=run)


def find_file(name: str, kind: str) -> Path:
    """A PPDDL file given by path, or by name in homekb's ``domains/`` folder."""
    import homekb.domains

    path = Path(name)
    if path.is_file():
        return path
    folder = Path(homekb.domains.__file__).parent
    for candidate in (folder / name, folder / f"{name}.ppddl"):
        if candidate.is_file():
            return candidate
    known = sorted(p.stem for p in folder.glob("*.ppddl"))
    raise InputError(f"no such {kind} file (nor {name}.ppddl among homekb's domains: "
                     f"{', '.join(known)})", source=name)


def run(args: argparse.Namespace) -> int:
    """Build, check and simulate; print the report."""
    from homekb.planning.determinize import DeterminizedPlanner, PlanningError
    from homekb.planning.policy import NOT_CLOSED, build_policy, classify
    from homekb.planning.ppddl import ground, read_domain, read_problem
    from homekb.planning.simulate import simulate_policy, simulate_replanning

    if args.trials < 1:
        raise InputError(f"--trials must be at least 1, got {args.trials}")
    domain = read_domain(find_file(args.domain, "domain"))
    problem = read_problem(find_file(args.problem, "problem"), domain)
    task = ground(domain, problem)
    try:
        built = build_policy(task, DeterminizedPlanner(task, "all-outcome"),
                             timeout=args.timeout)
        check = classify(task, built.policy)
        simulated = simulate_policy(task, built.policy, trials=args.trials, seed=args.seed,
                                    max_steps=args.max_steps)
        replanner = DeterminizedPlanner(task, args.replan_on)
        replanned = simulate_replanning(task, replanner, trials=args.trials, seed=args.seed,
                                        max_steps=args.max_steps)
    except PlanningError as exc:
        message = str(exc)
        emit(args, {"status": "error", "message": message}, lambda: f"error: {message}")
        return 1
    status = built.status
    if status == "solved" and check.policy_class == NOT_CLOSED:
        status = "no-plan"
    data = {
        "status": status,
        "policy_size": built.policy.size,
        "class": check.policy_class,
        "success_rate": simulated.success_rate,
        "mean_actions": _round(simulated.mean_actions),
        "p95_actions": simulated.p95_actions,
        "max_actions": simulated.max_actions,
        "trials": args.trials,
        "seed": args.seed,
        "initial_states": len(task.initial_states),
        "reachable_states": check.reachable_states,
        "build": built.to_dict(),
        "check": check.to_dict(),
        "simulation": simulated.to_dict(),
        "replanning": {
            "determinisation": args.replan_on,
            "success_rate": replanned.success_rate,
            "mean_actions": _round(replanned.mean_actions),
            "p95_actions": replanned.p95_actions,
            "max_actions": replanned.max_actions,
            "mean_replans": _round(replanned.mean_replans),
            "planner_calls": replanned.planner_calls,
            "planner_seconds": round(replanned.planner_seconds, 3),
            "failures": dict(replanned.failures),
        },
        "message": built.message,
    }

    def text() -> str:
        lines = [f"{problem.name} ({domain.name}): {status}"
                 + (f" - {built.message}" if built.message else ""),
                 f"policy: {check.policy_class}, {built.policy.size} rules, "
                 f"{check.reachable_states} reachable states from "
                 f"{len(task.initial_states)} initial state(s); built in "
                 f"{built.seconds:.2f} s with {built.planner_calls} Fast Downward call(s) "
                 f"({built.planner_seconds:.2f} s)"]
        if check.unhandled or check.trapped or check.inapplicable:
            lines.append(f"  unhandled states {len(check.unhandled)}, trapped "
                         f"{len(check.trapped)}, inapplicable {len(check.inapplicable)}")
        lines.append(_sim_line("policy", simulated))
        lines.append(_sim_line(f"replanning ({args.replan_on})", replanned)
                     + f"; {replanned.mean_replans or 0:.2f} replans per trial, "
                       f"{replanned.planner_calls} Fast Downward call(s) "
                       f"({replanned.planner_seconds:.2f} s)")
        return "\n".join(lines)

    emit(args, data, text)
    return 0 if check.policy_class != NOT_CLOSED else 1


def _round(value: float | None) -> float | None:
    return None if value is None else round(value, 3)


def _sim_line(label: str, result: Any) -> str:
    line = f"{label}: {result.trials} trials, success {100 * result.success_rate:.1f}%"
    if result.actions:
        line += (f", actions mean {result.mean_actions:.1f}, p95 {result.p95_actions}, "
                 f"max {result.max_actions}")
    if result.failures:
        line += " (failures: " + ", ".join(f"{k} {v}" for k, v in result.failures.items()) + ")"
    return line
