"""``homekb ask "TEXT"``: a request in plain English, answered, planned or carried out.

The request is parsed and grounded by :mod:`homekb.kb.requests` (a grammar with the
ontology as lexicon; noun phrases grounded in the map); the answer is a sentence, the
planner goal (``(in Cup81 Drawer50)``, ``tidy``, ``(then G1 G2)``, ``bring NAME``,
``find NAME``) and, for things the map does not show or that someone asks to find, a
search plan from :mod:`homekb.planning.search` (the staged strategy). ``--run`` carries
the goal out through ``homekb run``'s own code; ``--batch FILE.jsonl`` answers one
``{"text": ..., "map": ...}`` per line in one process, with a KB per map.

Exit status: 0 when the request is understood (and, with ``--run``, reached; an
understood request without a goal, "count the cups", has nothing to carry out: its
answer, a note on stderr, exit 0), 1 when it is impossible (nothing fits, no bin) or
the run failed, 2 on bad input: nothing understood, or nothing the home has (one line
on stderr).
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import io
import json
import math
import sys
from typing import Any

from homekb.cli_common import add_json, add_map_options, emit
from homekb.kb.errors import HomekbError, InputError
from homekb.kb.request_words import spoken_back

EXAMPLES = """\
examples:
  homekb ask "bring me the water bottle"
  homekb ask "where is my tennis ball?" --json
  homekb ask "put the cup on the counter in the drawer"
  homekb ask "put everything away except the cups"
  homekb ask "recycle a bottle and then a can" --map recycling.yaml
  homekb ask "what is out of place in the kitchen?"
  homekb ask "which drawers are empty and which are not?"
  homekb ask "put the milk in the fridge" --run
  homekb ask --batch requests.jsonl
"""

#: Search steps shown in the text answer.
SHOWN_STEPS = 4
#: Searches described in the answer (the others are in --json).
SHOWN_SEARCHES = 2


class AskError(InputError):
    """A request homekb cannot act on (nothing understood, nothing the home has);
    ``details`` is the interpretation as ``--json`` gives it, when there is one."""

    def __init__(self, message: str, details: dict[str, Any] | None = None) -> None:
        super().__init__(message)
        self.details = details


def register(commands: Any) -> None:
    """Add the ``ask`` subcommand to the CLI's subparsers."""
    parser = commands.add_parser(
        "ask", help="a request in plain English: answer, goal, search or run",
        formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EXAMPLES,
        description="Parse a request (bring, find, put X in/on Y, put X down, put away, "
                    "load the dishwasher, set the table, tidy up, throw "
                    "away / recycle, count, weigh, what is in / next to / is there, is Y "
                    "open / empty, what is out of place, does X belong in Y, put X back where you "
                    "found it ...; negation, "
                    "'except', 'first ... then' sequences, polite forms; 'the red cup', "
                    "'the big plate', 'the top drawer', 'the cup closest to the sofa'), ground "
                    "its noun phrases "
                    "in the home, and answer: a sentence, the planner goal, a search plan "
                    "for what the map does not show. --run carries the goal out on the "
                    "simulated robot as homekb run does.")
    parser.add_argument("text", nargs="?", metavar="TEXT", help="the request, in English")
    add_map_options(parser, preferences=True)
    parser.add_argument("--run", action="store_true",
                        help="carry the goal out on the simulated robot (homekb run)")
    parser.add_argument("--interactive", action="store_true",
                        help="ask which one is meant when a request is ambiguous")
    parser.add_argument("--batch", metavar="FILE.jsonl",
                        help='one request per line: {"text": ..., "map": ...} (map optional)')
    parser.add_argument("--from", dest="start", nargs=2, type=float, metavar=("X", "Y"),
                        default=None, help="where the robot is (default: where the planner "
                                           "starts)")
    parser.add_argument("--seed", type=int, default=0, metavar="N",
                        help="seed for 'a random X' (default: 0)")
    add_json(parser)
    parser.set_defaults(handler=run)


def _freeze_start_up() -> None:
    """Move what start-up built (KB, lexicon, parser, search space) out of the garbage
    collector's sight. It lives as long as the process, yet every full collection walked
    it: with a home loaded, one took about 70 ms in the middle of a request (the
    slowest requests of bench/bench_ask.py were exactly those). Garbage is collected
    first so that none of it is kept."""
    gc.collect()
    gc.freeze()


class Session:
    """KBs, interpreters and search spaces per set of maps, built once (for --batch).

    With ``freeze`` (``--batch``, the benchmark) what each home's start-up built is
    frozen out of the garbage collector's sight (:func:`_freeze_start_up`); a
    process that builds and drops many homes (the test suite) must not freeze them,
    since frozen objects are never freed."""

    def __init__(self, args: argparse.Namespace, choose: Any = None,
                 freeze: bool = False) -> None:
        self.args = args
        self.choose = choose
        self.freeze = freeze
        self._homes: dict[tuple[str, ...], tuple[Any, Any]] = {}
        self._searchers: dict[tuple[str, ...], Any] = {}

    def home(self, maps: list[str] | None) -> tuple[Any, Any]:
        """(KB, interpreter) for these maps (the demo home by default)."""
        from homekb.kb.maps import open_kb
        from homekb.kb.requests import Interpreter
        from homekb.planning.navigation import default_start

        key = tuple(maps or ["demo"])
        if key not in self._homes:
            kb = open_kb(list(key), knowrob_owl=getattr(self.args, "knowrob_owl", None),
                         preferences=getattr(self.args, "preferences", None))
            for warning in kb.warnings:
                print(f"warning: {warning}", file=sys.stderr)
            start = self.args.start if getattr(self.args, "start", None) else \
                default_start(kb)
            interpreter = Interpreter(kb, start, seed=self.args.seed, choose=self.choose)
            interpreter.warm()
            self._homes[key] = (kb, interpreter)
            if self.freeze:
                _freeze_start_up()
        return self._homes[key]

    def searcher(self, maps: list[str] | None) -> Any:
        """The object-search planner of these maps (built on first use)."""
        from homekb.planning.priors import PriorModel
        from homekb.planning.search_space import SearchSpace

        key = tuple(maps or ["demo"])
        if key not in self._searchers:
            kb, _ = self.home(maps)
            space = SearchSpace(kb)
            self._searchers[key] = (space, PriorModel(kb))
            if self.freeze:
                _freeze_start_up()
        return self._searchers[key]

    def answer(self, text: Any, maps: list[str] | None = None) -> dict[str, Any]:
        """The JSON answer for one request; raises :class:`AskError` on bad input."""
        from homekb.kb.requests import BAD_INPUT, SEARCH

        if not isinstance(text, str):
            raise AskError('a request needs "text" (the request, in words)')
        _, interpreter = self.home(maps)
        result = interpreter.interpret(text)
        if result.status in BAD_INPUT:
            raise AskError(" ".join(result.answer.split()), result.to_dict())
        data = result.to_dict()
        searches = [t for step in data["steps"] for t in step["search"]]
        if searches:
            data["answer"] = self._plan_searches(maps, searches, data["answer"])
            data["search"] = searches
        if result.status == SEARCH:
            data["status"] = SEARCH
        return data

    def _plan_searches(self, maps: list[str] | None, searches: list[dict[str, Any]],
                       answer: str) -> str:
        from rdflib import URIRef

        from homekb.kb.namespaces import local_name
        from homekb.planning.search import (
            expected_cost,
            places_within,
            plan_steps,
            problem,
            staged,
        )

        space, model = self.searcher(maps)
        _, interpreter = self.home(maps)
        start = interpreter.start or space.start()
        sentences = []
        said_for: set[tuple[str, str | None]] = set()
        for entry in searches:
            what = URIRef(entry.get("individual") or entry["class"])
            places = None
            if entry.get("within"):
                try:
                    places = places_within(space, URIRef(entry["within"]))
                except ValueError as exc:
                    # the interpreter names only areas with furniture; the search space
                    # disagreeing is answered plainly, not planned for the whole home
                    # under a goal that says "within"
                    raise AskError(f"I can't search there: {exc}.") from exc
            prob = problem(space, model, [what], start=start, places=places)
            plan = plan_steps(prob, staged)
            entry["plan"] = [{"place": str(step.landmark), "action": step.action,
                              "stage": step.stage, "cost": round(seconds, 3)}
                             for step, _, seconds in plan]
            entry["expected_cost"] = round(expected_cost(prob, plan), 3)
            shown = [f"{'open' if s.action == 'open' else 'look at'} "
                     f"{local_name(str(s.landmark))}" for s, _, _ in plan[:SHOWN_STEPS]]
            if shown and (str(what), entry.get("within")) not in said_for:
                # "find a book and then bring it" searches once: one sentence
                said_for.add((str(what), entry.get("within")))
                more = " ..." if len(plan) > SHOWN_STEPS else ""
                same = sum(e["phrase"] == entry["phrase"] for e in searches) > 1
                name = local_name(entry["individual"]) if entry.get("individual") else None
                # ("where is Cup81": the map's name as the map spells it)
                said = name if name and (same or entry["phrase"] == name.lower()) \
                    else entry["phrase"]
                sentences.append(f"To find {spoken_back(said)} I'll {', then '.join(shown)}"
                                 f"{more} (expected {entry['expected_cost']:.0f} s).")
        if len(sentences) > SHOWN_SEARCHES:
            # "where are the cups": seven plans; --json has them all
            more = len(sentences) - SHOWN_SEARCHES
            sentences = sentences[:SHOWN_SEARCHES] + [
                f"({more} more search{'es' if more > 1 else ''} in --json.)"]
        return " ".join([answer, *sentences]).strip()


def _chooser(question: str, candidates: list) -> Any:
    """Ask on the terminal which candidate is meant (the first when nothing is typed)."""
    from homekb.kb.namespaces import local_name

    print(question, file=sys.stderr)
    for number, candidate in enumerate(candidates, 1):
        print(f"  {number}. {local_name(str(candidate))}", file=sys.stderr)
    print("which one? [1] ", end="", file=sys.stderr, flush=True)
    reply = sys.stdin.readline().strip()
    if reply.isdigit() and 1 <= int(reply) <= len(candidates):
        return candidates[int(reply) - 1]
    for candidate in candidates:
        if reply and local_name(str(candidate)).lower() == reply.lower():
            return candidate
    return candidates[0]


def _text(data: dict[str, Any]) -> str:
    lines = [data["answer"]]
    if data.get("goal"):
        lines.append(f"goal: {data['goal']}")
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    """Answer the request (or a batch); with --run, carry its goal out."""
    from homekb.commands.belongs import run_batch
    from homekb.kb.requests import IMPOSSIBLE

    if args.batch is None and args.text is None:
        raise InputError('give a request: homekb ask "bring me the milk", or --batch FILE')
    if args.batch is not None and args.text is not None:
        raise InputError("give a request or --batch FILE, not both (each line of the batch "
                         "is a request)")
    if args.batch is not None and (args.run or args.interactive):
        raise InputError("--batch answers requests; it does not take --run or --interactive")
    if args.start is not None and not all(math.isfinite(v) for v in args.start):
        raise InputError("--from needs finite coordinates")
    session = Session(args, _chooser if args.interactive else None,
                      freeze=args.batch is not None)
    if args.batch is not None:
        def handle(request: dict[str, Any]) -> dict[str, Any]:
            maps = request.get("map")
            if isinstance(maps, str):
                maps = [maps]
            elif maps is not None and not (isinstance(maps, list)
                                           and all(isinstance(m, str) for m in maps)):
                raise InputError('"map" must be a map name or a list of them')
            try:
                return session.answer(request.get("text"), maps or args.maps)
            except AskError as exc:
                if exc.details is None:
                    raise
                # as ask --json gives it: the interpretation, and the error
                return {**exc.details, "error": str(exc)}

        return run_batch(args.batch, handle)
    data = session.answer(args.text, args.maps)
    if not args.run:
        emit(args, data, lambda: _text(data))
        return 1 if data["status"] == IMPOSSIBLE else 0
    if not data["goal"]:
        # "count the cups" --run: answered, nothing for the robot to do; not an error
        emit(args, data, lambda: _text(data))
        if data["status"] == IMPOSSIBLE:
            return 1
        print("homekb ask: note: nothing to carry out: the request has no goal for the "
              "robot", file=sys.stderr)
        return 0
    return _run_goal(args, data)


def _run_goal(args: argparse.Namespace, data: dict[str, Any]) -> int:
    """Carry the goal out with ``homekb run``'s own handler (same parser, same code)."""
    from homekb.cli import build_parser

    argv = ["run", data["goal"]]
    for m in args.maps or []:
        argv += ["--map", m]
    if args.knowrob_owl:
        argv += ["--knowrob-owl", args.knowrob_owl]
    if getattr(args, "preferences", None):
        argv += ["--preferences", args.preferences]
    if args.start:
        argv += ["--robot-at", f"{args.start[0]},{args.start[1]}"]
    if args.json:
        argv.append("--json")
    run_args = build_parser().parse_args(argv)
    if not args.json:
        print(_text(data), flush=True)
        return run_args.handler(run_args)
    captured = io.StringIO()
    try:
        with contextlib.redirect_stdout(captured):
            status = run_args.handler(run_args)
    except HomekbError as exc:
        data["run"] = {"error": str(exc)}
        print(json.dumps(data, indent=2, default=str))
        raise
    text = captured.getvalue()
    try:
        data["run"] = json.loads(text)
    except json.JSONDecodeError:
        data["run"] = {"output": text}
    print(json.dumps(data, indent=2, default=str))
    return status
