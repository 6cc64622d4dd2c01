"""``homekb run``: plan a goal, carry it out on the simulated robot, monitor, replan.

``homekb run GOAL [--map M ... | --world iai-kitchen]`` builds the pybullet world
(from the map, or the IAI kitchen's URDF matched to ``room.owl``), puts the robot
where the planner starts, and runs :class:`homekb.executor.run.Executor`: one
progress line per step (action, outcome, simulated seconds), then the final
verification of the goal against the simulated state. GOAL takes the forms of
``homekb plan`` (a formula with KB names, a place-at task, ``tidy``), the object
searches ``find OBJECT`` and ``bring OBJECT`` (:mod:`homekb.executor.search_run`:
the staged search ``homekb search`` plans, carried out with the robot's camera,
opening and closing containers; a bring then fetches the object and brings it back
to where the robot started, in its hand) and the sequence ``(then G1 G2 ...)``,
whose phases may be ``(find OBJECT)`` or ``(bring OBJECT)``. Exit status: 0 when
the goal was reached and verified, 1 when the run failed or gave up, 2 on bad
input.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from homekb.cli_common import add_json, add_map_options, emit, open_kb
from homekb.kb.errors import HomekbError, InputError

EXAMPLES = """\
examples:
  homekb run "(in Cup81 Drawer50)"
  homekb run "(and (in Cup81 Drawer50) (in CowsMilk-Product101 Refrigerator20))" --log run.json
  homekb run "(in Cup81 Drawer50)" --fail-grasp 0.3 --seed 4 --json
  homekb run "(in Cup81 Drawer50)" --stuck Drawer50
  homekb run "(in Cup81 Drawer50)" --move-object Cup81 2.3 1.5 0.80
  homekb run "(then (opened drawer_island_left_upper) (closed drawer_island_left_upper))" \\
      --world iai-kitchen --snapshots shots/
  homekb run tidy --map demo
  homekb run "bring Cup67" --move-object Cup67 2.70 3.62 0.76 --json
  homekb run "find the cup"
  homekb run "(then (find knowrob:Cup) (closed Drawer50))"
"""


class RunSetupError(HomekbError):
    """The world or robot could not be set up (printed as one line, exit status 2)."""



def search_line(search: dict) -> str:
    """One search of a run in a line: the places looked at out of those planned, and
    apart the places the robot could not look into (a container that did not open)."""
    from homekb.kb.namespaces import local_name  # rdflib only once a command runs

    entries = search["searched"]
    places = ", ".join(f"{e['action']} {local_name(e['place'])}" + (
        f" (not looked at: {e['skipped']})" if "skipped" in e else
        " (found)" if e["found"] else "") for e in entries)
    looked = sum("skipped" not in e for e in entries)
    skipped = f" ({len(entries) - looked} not looked at)" if looked < len(entries) else ""
    return (f"searched {looked} of {len(search['plan'])} planned places for "
            f"{local_name(search['target'])}{skipped}: {places}")


def register(commands: Any) -> None:
    """Add the ``run`` subcommand to the CLI's subparsers."""
    parser = commands.add_parser(
        "run", help="plan a goal and carry it out on the simulated robot, replanning",
        formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EXAMPLES,
        description="Plan GOAL from the KB's state, execute the plan on a Franka Panda on "
                    "a mobile base in pybullet, read the simulation back into the KB after "
                    "every step, check the step's expected effects, and replan on a "
                    "mismatch (bounded: attempts per action, replans, steps). GOAL is a "
                    "formula with KB names, a place-at task, 'tidy', 'find OBJECT' or "
                    "'bring OBJECT' (search with the camera as 'homekb search' plans, "
                    "opening and closing containers; bring it back to the start in the "
                    "hand), or a sequence '(then G1 G2 ...)' reached one after the other. "
                    "The run ends with the goal checked against the simulated state.")
    parser.add_argument("goal", metavar="GOAL",
                        help="'(in Cup81 Drawer50)', a place-at task, 'tidy', 'find OBJECT', "
                             "'bring OBJECT' (a KB name, a class or a noun phrase), or "
                             "'(then G1 G2 ...)'")
    add_map_options(parser, preferences=True)
    parser.add_argument("--world", default=None, metavar="iai-kitchen|URDF",
                        help="simulate this URDF (iai-kitchen: the real IAI kitchen, with "
                             "room.owl as the map unless --map is given) instead of building "
                             "the world from the map")
    parser.add_argument("--data", default=None, metavar="DIR",
                        help="the shared data folder (default: $HOMEKB_DATA or "
                             "../shared/data)")
    parser.add_argument("--gui", action="store_true", help="show pybullet's window")
    parser.add_argument("--seed", type=int, default=0, metavar="N",
                        help="seed of the injected faults (default: 0)")
    parser.add_argument("--fail-grasp", type=float, default=0.0, metavar="P",
                        help="each object grasp slips with probability P (seeded)")
    parser.add_argument("--stuck", action="append", default=[], metavar="DRAWER",
                        help="lock the joint of this container (repeatable)")
    parser.add_argument("--move-object", action="append", nargs=4, default=[],
                        metavar=("OBJ", "X", "Y", "Z"),
                        help="before the run, move OBJ to (X, Y, Z) in the simulation only "
                             "(the map is outdated); repeatable")
    parser.add_argument("--robot-at", default=None, metavar="X,Y",
                        help="where the robot starts (default: where the planner starts)")
    parser.add_argument("--timeout", type=float, default=30.0, metavar="S",
                        help="seconds each planner call may take (default: 30)")
    parser.add_argument("--max-attempts", type=int, default=None, metavar="N",
                        help="tries of one action with the same arguments (default: 4)")
    parser.add_argument("--max-replans", type=int, default=None, metavar="N",
                        help="replans per goal (default: 8)")
    parser.add_argument("--max-steps", type=int, default=None, metavar="N",
                        help="steps per run (default: 400)")
    parser.add_argument("--max-places", type=int, default=None, metavar="N",
                        help="places a find or bring searches at most (default: 64)")
    parser.add_argument("--snapshots", default=None, metavar="DIR",
                        help="write a PNG before and after each step into DIR")
    parser.add_argument("--log", default=None, metavar="FILE",
                        help="write the execution log (JSON) to FILE")
    add_json(parser)
    parser.set_defaults(handler=run)


def _faults(args: argparse.Namespace) -> Any:
    from homekb.executor.faults import Faults

    moved = []
    for obj, *xyz in args.move_object:
        try:
            position = tuple(float(v) for v in xyz)
        except ValueError as exc:
            raise InputError(f"--move-object {obj}: X Y Z must be numbers, got "
                             f"{' '.join(xyz)}") from exc
        moved.append((obj, position))
    return Faults(fail_grasp=args.fail_grasp, stuck=list(args.stuck), moved=moved,
                  seed=args.seed)


def _robot_at(text: str | None) -> tuple[float, float] | None:
    if text is None:
        return None
    parts = text.replace(" ", "").split(",")
    try:
        x, y = (float(v) for v in parts)
    except ValueError as exc:
        raise InputError(f"--robot-at takes X,Y in metres, got {text!r}") from exc
    return x, y


def run(args: argparse.Namespace) -> int:
    """Run the goal; the exit status says whether it was reached and verified."""
    from homekb.executor.run import (
        Executor,
        RunOptions,
        check_goal,
        load_world,
        place_robot,
        world_maps,
    )
    for flag in ("timeout",):
        if getattr(args, flag) <= 0:
            raise InputError(f"--{flag} must be positive")
    for flag in ("max_attempts", "max_replans", "max_steps", "max_places"):
        value = getattr(args, flag)
        if value is not None and value < (0 if flag == "max_replans" else 1):
            raise InputError(f"--{flag.replace('_', '-')} must be at least "
                             f"{0 if flag == 'max_replans' else 1}")
    faults = _faults(args)
    robot_at = _robot_at(args.robot_at)
    if args.world is not None and not args.maps:
        args.maps = world_maps(args.world, args.data)
    kb = open_kb(args)
    check_goal(kb, args.goal)
    progress_stream = sys.stderr if args.json else sys.stdout

    def say(line: str) -> None:
        print(line, file=progress_stream, flush=True)

    options = RunOptions(plan_timeout=args.timeout,
                         snapshots=Path(args.snapshots) if args.snapshots else None,
                         progress=say)
    for flag in ("max_attempts", "max_replans", "max_steps", "max_places"):
        if getattr(args, flag) is not None:
            setattr(options, flag, getattr(args, flag))
    world, match = load_world(kb, args.world, gui=args.gui, data=args.data)
    robot = None
    try:
        robot = place_robot(world, robot_at)
        say(f"robot at ({robot.x:.2f}, {robot.y:.2f}); goal: {args.goal}")
        report = Executor(world, robot, options, faults).run(args.goal)
    finally:
        if robot is not None:
            robot.close()
        world.close()
    if match:
        report.notes.append(f"world {match['urdf']}: {len(match['matched'])} containers "
                            f"matched to joints; added to the KB: "
                            f"{', '.join(match['added_to_kb']) or 'none'}")
    if args.log:
        report.write(args.log)
    data = report.to_dict()

    def text() -> str:
        lines = [f"{report.status}: {len(report.steps)} steps, {report.replans} replans, "
                 f"{report.sim_seconds:.1f} s simulated, {report.timing['total']:.1f} s wall"]
        if report.reason:
            lines.append(report.reason)
        lines += [search_line(search) for search in report.searches]
        lines.append("verified: the goal holds in the simulation" if report.verified else
                     "not verified" + (f": {', '.join(report.unmet)} does not hold"
                                       if report.unmet else ""))
        lines += [f"note: {n}" for n in report.notes]
        if args.log:
            lines.append(f"wrote {args.log}")
        return "\n".join(lines)

    emit(args, data, text)
    return 0 if report.success else 1
