"""``homekb prefer --examples FILE.yml --objects "a, b, c"``: place objects as a person would.

FILE.yml has ``receptacles: [...]`` and ``examples: [[object, receptacle], ...]``;
each object goes to the receptacle of the most specific ontology category that
explains the examples without contradicting any (:mod:`homekb.kb.preferences`), and
the rule is printed. ``--batch FILE.jsonl`` takes one request per line
(``{"receptacles": [...], "examples": [...], "objects": [...]}``).
"""

from __future__ import annotations

import argparse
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
                        help="the objects to place, separated by commas")
    parser.add_argument("--batch", metavar="FILE.jsonl",
                        help='one request per line: {"receptacles": [...], "examples": '
                             '[...], "objects": [...]}')
    add_map_options(parser)
    add_json(parser)
    parser.set_defaults(handler=run)


def answer(kb: Any, receptacles: Any, examples: Any, objects: Any) -> dict[str, Any]:
    """The JSON answer for one request."""
    from homekb.kb.preferences import prefer, split_objects

    if isinstance(objects, str):
        objects = split_objects(objects)
    if not isinstance(objects, list) or not all(isinstance(o, str) for o in objects):
        raise InputError('"objects" must be a list of names (or one comma-separated text)')
    if not isinstance(examples, list):
        raise InputError('"examples" must be a list of [object, receptacle] pairs')
    placements = prefer(kb, receptacles, examples, objects)
    return {"placements": [p.to_dict() for p in placements]}


def run(args: argparse.Namespace) -> int:
    """Place the objects (or a batch); print the answer."""
    from homekb.commands.belongs import knowledge_base, run_batch
    from homekb.kb.preferences import read_examples, split_objects

    if args.batch is None and (args.examples is None or args.objects is None):
        raise InputError('give --examples FILE.yml and --objects "a, b, c", or --batch FILE')
    kb = knowledge_base(args)
    if args.batch is not None:
        return run_batch(args.batch, lambda request: answer(
            kb, request.get("receptacles"), request.get("examples"), request.get("objects")))
    receptacles, examples = read_examples(args.examples)
    data = answer(kb, receptacles, examples, split_objects(args.objects))

    def text() -> str:
        width = max(len(p["object"]) for p in data["placements"])
        return "\n".join(f"{p['object']:<{width}} -> {p['receptacle']}   ({p['rule']})"
                         for p in data["placements"])

    emit(args, data, text)
    return 0
