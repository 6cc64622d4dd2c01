"""``homekb observe --map M DETECTIONS.json``: apply a batch of detections to the map.

Detections are matched to known objects (Hungarian association with a gate), fused
with a Kalman filter, new ones added, and objects expected in the places looked at but
not seen are recorded (:mod:`homekb.kb.observe`). The command prints what changed;
``--output FILE.trig`` saves the updated KB (reopen it with ``--map FILE.trig``).
"""

from __future__ import annotations

import argparse
from typing import Any

from homekb.cli_common import add_json, add_map_options, emit, open_kb
from homekb.kb.errors import InputError

EXAMPLES = """\
examples:
  homekb observe --map demo detections.json
  homekb observe --map demo detections.json --output demo-seen.trig --json

detections.json:
  {"time": 1700000100, "observed": ["CounterTop80"],
   "detections": [{"class": "Cup", "position": [1.7, 3.6, 0.95], "size": [0.08, 0.08, 0.1]},
                  {"class": "coffee mug", "position": [7.4, 1.7, 0.5]}]}
"""


def register(commands: Any) -> None:
    """Add the ``observe`` subcommand to the CLI's subparsers."""
    parser = commands.add_parser(
        "observe", help="apply detections to the map: match, fuse, add, record unseen",
        formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EXAMPLES,
        description="Read a JSON batch of detections (class or noun phrase, position, "
                    "optional size and time; optional list of places looked at), match them "
                    "to known objects of compatible classes by the Hungarian algorithm on "
                    "Euclidean distance with a gate, fuse matches with a Kalman filter "
                    "(identity models, process noise 0.3 I, measurement noise 0.5 I), add "
                    "unmatched detections as new objects and record known objects that were "
                    "expected in a place looked at but not seen. Every change goes through "
                    "the KB's write API.")
    parser.add_argument("detections", metavar="DETECTIONS.json", help="the batch (JSON)")
    parser.add_argument("--gate", type=float, default=None, metavar="M",
                        help="association gate alpha in metres (default: 1.0)")
    parser.add_argument("--output", "-o", metavar="FILE.trig", default=None,
                        help="save the updated KB (TriG)")
    add_map_options(parser)
    add_json(parser)
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Apply the detections and print what changed."""
    from homekb.kb.observe import GATE, apply_detections, read_detections

    gate = GATE if args.gate is None else args.gate
    if not gate > 0:
        raise InputError(f"--gate must be positive, got {args.gate}")
    if args.output is not None and not str(args.output).endswith(".trig"):
        raise InputError(f"--output must be a .trig file, got {args.output!r}")
    kb = open_kb(args)
    detections, observed, when = read_detections(kb, args.detections)
    report = apply_detections(kb, detections, observed, gate=gate, time=when)
    data = report.to_dict()
    if args.output is not None:
        data["saved"] = str(kb.save(args.output))

    def text() -> str:
        lines = [report.text()]
        if args.output is not None:
            lines.append(f"saved {data['saved']}")
        return "\n".join(lines)

    emit(args, data, text)
    return 0
