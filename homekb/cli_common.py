"""Options and output helpers shared by every ``homekb`` subcommand."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable
from typing import Any

MAP_HELP = ("a map to load: a built-in name (demo), a homekb home file (.yaml), a KnowRob "
            "OWL map (.owl) or a saved KB (.trig); repeat to load several together "
            "(default: demo)")


def add_map_options(parser: argparse.ArgumentParser, *, preferences: bool = False) -> None:
    """``--map M`` (repeatable), ``--knowrob-owl FILE`` and, for the commands that judge
    where things belong, ``--preferences FILE.yml``."""
    parser.add_argument("--map", "-m", dest="maps", action="append", metavar="M", help=MAP_HELP)
    parser.add_argument("--knowrob-owl", metavar="FILE",
                        help="use this KnowRob OWL file for KnowRob's vocabulary instead of "
                             "homekb's own definitions of it (never fetched from the network)")
    if not preferences:
        return
    parser.add_argument("--preferences", metavar="FILE.yml",
                        help="a person's placement preferences (receptacles: [...], "
                             "examples: [[object, receptacle], ...], as for homekb prefer): "
                             "where they teach a rule, it overrides the storage axioms in "
                             "verify, tidy, put-away and belongs")


def add_json(parser: argparse.ArgumentParser) -> None:
    """``--json``: machine-readable output."""
    parser.add_argument("--json", action="store_true", help="print JSON for programs")


def open_kb(args: argparse.Namespace):
    """The KB the ``--map`` options name (the demo home by default); warnings to stderr."""
    from homekb.kb.maps import open_kb as open_maps

    kb = open_maps(getattr(args, "maps", None) or ["demo"],
                   knowrob_owl=getattr(args, "knowrob_owl", None),
                   preferences=getattr(args, "preferences", None))
    for warning in kb.warnings:
        print(f"warning: {warning}", file=sys.stderr)
    return kb


def emit(args: argparse.Namespace, data: Any, text: Callable[[], str]) -> None:
    """Print ``data`` as JSON with ``--json``, else the human text."""
    if getattr(args, "json", False):
        print(json.dumps(data, indent=2, default=str))
    else:
        print(text())
