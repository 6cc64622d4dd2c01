"""``homekb prefer --examples FILE.yml --objects "a, b, c"``: place objects as a person would.

FILE.yml has ``receptacles: [...]`` and ``examples: [[object, receptacle], ...]``;
each object goes to the receptacle of the most specific ontology category that
explains the examples without contradicting any (:mod:`homekb.kb.preferences`), and
the rule is printed. ``--batch FILE.jsonl`` takes one request per line
(``{"receptacles": [...], "examples": [...], "objects": [...]}``).
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from homekb.cli_common import add_json, add_map_options, emit
from homekb.kb.errors import InputError

EXAMPLES = """\
examples:
  homekb prefer --examples kitchen.yml --objects "bowl, knife, ladle, conditioner"
  homekb prefer --examples kitchen.yml --objects "bowl" --json
  homekb prefer --batch requests.jsonl
"""


def register(commands: Any) -> None:
    """Add the ``prefer`` subcommand to the CLI's subparsers."""
    parser = commands.add_parser(
        "prefer", help="place objects by a person's example placements",
        formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EXAMPLES,
        description="Generalise example placements (object -> receptacle) to new objects by "
                    "the most specific ontology category that explains the examples without "
                    "contradicting any; print each object's receptacle and the rule.")
    parser.add_argument("--examples", "-e", metavar="FILE.yml",
                        help="receptacles: [...] and examples: [[object, receptacle], ...]")
    parser.add_argument("--objects", "-o", metavar='"a, b, c"',
                        help="the objects to place, separated by commas or semicolons")
    parser.add_argument("--batch", metavar="FILE.jsonl",
                        help='one request per line: {"receptacles": [...], "examples": '
                             '[...], "objects": [...]}')
    add_map_options(parser)
    add_json(parser)
    parser.set_defaults(handler=run)


def answer(kb: Any, receptacles: Any, examples: Any, objects: Any,
           source: str | None = None) -> dict[str, Any]:
    """The JSON answer for one request (``source``: the file the receptacles and examples
    come from, named by their errors). An object homekb cannot ground gets a placement
    with receptacle null and an ``error``; the others are placed."""
    from homekb.kb.preferences import learn, place_all, split_objects

    if isinstance(objects, str):
        objects = split_objects(objects)
    if not isinstance(objects, list) or not all(isinstance(o, str) for o in objects):
        raise InputError('"objects" must be a list of names (or one comma-separated text)')
    if not isinstance(examples, list):
        raise InputError('"examples" must be a list of [object, receptacle] pairs',
                         source=source)
    try:
        prefs = learn(kb, receptacles, examples)
    except InputError as exc:
        if exc.source is None and source is not None:
            raise InputError(str(exc), source=source) from None
        raise
    return {"placements": [p.to_dict() for p in place_all(kb, prefs, objects)]}


def run(args: argparse.Namespace) -> int:
    """Place the objects (or a batch); print the answer."""
    from homekb.commands.belongs import knowledge_base, run_batch
    from homekb.kb.preferences import read_examples, split_objects

    if args.batch is None and (args.examples is None or args.objects is None):
        raise InputError('give --examples FILE.yml and --objects "a, b, c", or --batch FILE')
    if args.batch is not None and (args.examples is not None or args.objects is not None):
        raise InputError("give --examples and --objects or --batch FILE, not both (each line "
                         "of the batch names its own)")
    kb = knowledge_base(args)
    if args.batch is not None:
        return run_batch(args.batch, lambda request: answer(
            kb, request.get("receptacles"), request.get("examples"), request.get("objects")))
    receptacles, examples = read_examples(args.examples)
    data = answer(kb, receptacles, examples, split_objects(args.objects),
                  source=args.examples)

    def text() -> str:
        width = max(len(p["object"]) for p in data["placements"])
        shown = [p["receptacle"] or "(nowhere)" for p in data["placements"]]
        room = max(len(r) for r in shown)
        return "\n".join(f"{p['object']:<{width}} -> {r:<{room}}   ({p['rule']})"
                         for p, r in zip(data["placements"], shown, strict=True))

    emit(args, data, text)
    # an object homekb cannot ground is bad input, though the others are placed
    unknown = [p for p in data["placements"] if "error" in p]
    for placement in unknown:
        print(f"homekb prefer: error: {placement['error']}", file=sys.stderr)
    return 2 if unknown else 0
