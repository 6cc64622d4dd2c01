"""The ``homekb`` command line: parses arguments and dispatches to the library.

Every command prints readable text by default and JSON with ``--json``. Errors
the user can fix (a malformed map, an unknown term, a query syntax error) are
printed as one line on stderr with exit status 2, never as a traceback.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Sequence
from typing import Any

from homekb import __version__
from homekb.cli_common import add_json, add_map_options, emit, open_kb
from homekb.kb.errors import HomekbError, InputError, UnknownTermError

EXAMPLES = """\
examples:
  homekb info --map demo
  homekb query --prolog "object_dimensions(knowrob:'Drawer13', D, W, H)"
  homekb query --sparql "SELECT ?o WHERE { knowrob:Dishwasher37 knowrob:properPhysicalParts ?o }" \\
      --map ../shared/data/knowrob/ccrl2_semantic_map.owl
  homekb check --map demo
  homekb export --map demo --format turtle -o demo.ttl
"""


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``homekb`` command, with every subcommand."""
    parser = argparse.ArgumentParser(
        prog="homekb", formatter_class=argparse.RawDescriptionHelpFormatter,
        description="A KnowRob-style knowledge base and task planner for household robots.",
        epilog=EXAMPLES)
    parser.add_argument("--version", action="version", version=f"homekb {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)

    query = commands.add_parser(
        "query", help="ask the KB in KnowRob-style Prolog or in SPARQL",
        description="Ask the KB a question. Prolog queries see KnowRob's predicates "
                    "(rdf_has/3, rdf_triple/3, rdfs_subproperty_of/2, owl_individual_of/2, "
                    "object_dimensions/4, map_root_objects/2, ...) with the knowrob: and "
                    "homekb: prefixes registered. SPARQL queries have the prefixes knowrob:, "
                    "homekb:, rdf:, rdfs:, owl:, xsd:, skos: predefined; the default graph "
                    "is the union of ontology, map and derived facts.")
    language = query.add_mutually_exclusive_group(required=True)
    language.add_argument("--prolog", metavar="QUERY", help="a Prolog goal, e.g. "
                          "\"rdf_has(knowrob:'Drawer13', knowrob:openingTrajectory, T)\"")
    language.add_argument("--sparql", metavar="QUERY", help="a SPARQL 1.1 query")
    query.add_argument("--limit", type=int, default=None, metavar="N",
                       help="stop after N Prolog solutions (default: all)")
    add_map_options(query)
    add_json(query)
    query.set_defaults(handler=_cmd_query)

    info = commands.add_parser("info", help="counts of classes, individuals and triples",
                               description="Show what the loaded KB holds: counts of classes, "
                                           "individuals and triples per graph, and each map's "
                                           "root objects.")
    add_map_options(info)
    add_json(info)
    info.set_defaults(handler=_cmd_info)

    check = commands.add_parser(
        "check", help="check ontology and map for consistency (HermiT)",
        description="Run the HermiT reasoner (through owlready2) over the ontology and the "
                    "map: report consistency, the individuals at fault, and inferred types. "
                    "Exit status 1 when inconsistent.")
    add_map_options(check)
    add_json(check)
    check.set_defaults(handler=_cmd_check)

    export = commands.add_parser("export", help="write the KB as Turtle or RDF/XML",
                                 description="Export the loaded map (and derived facts) as "
                                             "Turtle or RDF/XML.")
    add_map_options(export)
    export.add_argument("--format", "-f", choices=["turtle", "xml"], default="turtle")
    export.add_argument("--output", "-o", metavar="FILE", required=True, help="file to write")
    export.add_argument("--with-ontology", action="store_true",
                        help="include the ontology (TBox) in the export")
    add_json(export)
    export.set_defaults(handler=_cmd_export)

    verify = commands.add_parser(
        "verify", help="check whether objects are where they belong",
        description="For each object: where it is (computed in/on relations), where it "
                    "belongs (storage places with the reason class), a verdict (correct, "
                    "misplaced, no-rule) and, for misplaced ones, storage places in the map "
                    "that it fits into, nearest first. Exit status 1 when any is misplaced.")
    verify.add_argument("objects", nargs="*", metavar="OBJECT",
                        help="objects to verify, by name (Cup81) or in words (cup: every cup; "
                             "\"the milk\"); default: every movable object")
    add_map_options(verify, preferences=True)
    add_json(verify)
    verify.set_defaults(handler=_cmd_verify)

    place = commands.add_parser(
        "place-at", help="interpret releasing an object at a pointed-at spot",
        description="Describe the target of a release point qualitatively (in Drawer13, "
                    "on CounterTop205), check it against the storage knowledge (warning "
                    "when it is not a storage place for the object), check the fit, and "
                    "derive the steps: open the container (front, handle, trajectory), "
                    "place, close. The JSON output is a task the planner takes as a goal.")
    place.add_argument("object", metavar="OBJECT")
    for axis in "XYZ":
        place.add_argument(axis.lower(), type=float, metavar=axis,
                           help=f"release point {axis} in the map frame (metres)")
    add_map_options(place)
    add_json(place)
    place.set_defaults(handler=_cmd_place_at)
    for module in _command_modules():
        module.register(commands)
    return parser


def _command_modules() -> list:
    """The modules of ``homekb.commands``, each adding its subcommands."""
    import importlib
    import pkgutil

    import homekb.commands

    return [importlib.import_module(f"homekb.commands.{info.name}")
            for info in sorted(pkgutil.iter_modules(homekb.commands.__path__),
                               key=lambda i: i.name)]


def _cmd_query(args: argparse.Namespace) -> int:
    kb = open_kb(args)
    if args.prolog is not None:
        from homekb.kb.prolog import prolog_query

        solutions = prolog_query(kb, args.prolog, limit=args.limit)
        emit(args, solutions, lambda: _format_solutions(solutions))
        return 0 if solutions else 1
    from homekb.kb import sparql

    result = sparql.run(kb, args.sparql)
    if result.type in ("CONSTRUCT", "DESCRIBE"):
        print(sparql.graph_text(result, "json-ld" if args.json else "turtle"))
        return 0
    table = sparql.to_json(result)
    emit(args, table, lambda: _format_sparql(table))
    return 0


def _format_value(value: Any) -> str:
    from homekb.kb.namespaces import short

    if isinstance(value, list):
        return "[" + ", ".join(_format_value(v) for v in value) + "]"
    if isinstance(value, str) and value.startswith(("http://", "https://")):
        return short(value)
    if isinstance(value, str):
        return repr(value)
    return str(value)


def _format_solutions(solutions: list[dict[str, Any]]) -> str:
    if not solutions:
        return "false."
    lines = []
    for solution in solutions:
        if not solution:
            lines.append("true.")
            continue
        lines.append(",\n".join(f"{name} = {_format_value(value)}"
                                for name, value in solution.items()) + " ;")
    lines[-1] = lines[-1].rstrip(" ;") + "."
    return "\n".join(lines)


def _format_sparql(table: dict[str, Any]) -> str:
    from homekb.kb.namespaces import short

    if "boolean" in table:
        return "yes" if table["boolean"] else "no"
    names = table["head"]["vars"]
    rows = []
    for binding in table["results"]["bindings"]:
        row = []
        for name in names:
            cell = binding.get(name)
            if cell is None:
                row.append("")
            elif cell["type"] == "uri":
                row.append(short(cell["value"]))
            else:
                row.append(cell["value"])
        rows.append(row)
    widths = [max([len(n) + 1] + [len(r[i]) for r in rows]) for i, n in enumerate(names)]
    header = "  ".join(f"?{n}".ljust(w) for n, w in zip(names, widths, strict=True))
    body = ["  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)) for r in rows]
    return "\n".join([header, *body, f"({len(rows)} row{'s' if len(rows) != 1 else ''})"])


def _cmd_info(args: argparse.Namespace) -> int:
    from homekb.kb.summary import summarize

    kb = open_kb(args)
    summary = summarize(kb)

    def text() -> str:
        from homekb.kb.namespaces import short

        lines = [f"sources: {', '.join(summary['sources']) or '(none)'}",
                 f"classes: {summary['classes']}",
                 f"individuals: {summary['individuals']}",
                 "triples: " + ", ".join(f"{k} {v}" for k, v in summary["triples"].items())]
        for entry in summary["maps"]:
            roots = entry["root_objects"]
            lines.append(f"map {short(entry['map'])}: {len(roots)} root objects")
            lines.extend(f"  {short(r)}" for r in roots)
        return "\n".join(lines)

    emit(args, summary, text)
    return 0


def _cmd_check(args: argparse.Namespace) -> int:
    from dataclasses import asdict

    from homekb.kb.owlcheck import check

    kb = open_kb(args)
    report = check(kb)
    data = asdict(report)

    def text() -> str:
        from homekb.kb.namespaces import short

        verdict = "consistent" if report.consistent else "INCONSISTENT"
        lines = [f"{verdict} ({report.seconds:.1f} s, HermiT)"]
        if report.inconsistent_individuals:
            lines.append("individuals at fault: "
                         + ", ".join(short(i) for i in report.inconsistent_individuals))
        if report.unsatisfiable_classes:
            lines.append("unsatisfiable classes: "
                         + ", ".join(short(c) for c in report.unsatisfiable_classes))
        inferred = report.inferred_types
        if inferred:
            lines.append(f"inferred types for {len(inferred)} individuals, e.g.:")
            for individual in sorted(inferred)[:10]:
                lines.append(f"  {short(individual)}: "
                             + ", ".join(short(c) for c in inferred[individual]))
        lines.extend(report.messages)
        return "\n".join(lines)

    emit(args, data, text)
    return 0 if report.consistent else 1


def _cmd_export(args: argparse.Namespace) -> int:
    from homekb.kb.export import export

    kb = open_kb(args)
    path = export(kb, args.output, args.format, with_ontology=args.with_ontology)
    emit(args, {"file": str(path), "format": args.format},
          lambda: f"wrote {path} ({args.format})")
    return 0


def _named_objects(kb: Any, phrase: str, movable: list) -> list:
    """The movable objects of the map a phrase names best ("cup": every cup)."""
    from homekb.kb.grounding import ground_individual

    wanted = set(movable)
    found = [c for c in ground_individual(kb, phrase, limit=1000) if c.iri in wanted]
    return sorted({c.iri for c in found if c.confidence >= found[0].confidence - 1e-9},
                  key=str) if found else []


def _not_named(kb: Any, phrase: str, movable: list) -> str | None:
    """Why ``phrase`` names no movable object: it names furniture or a room, or a kind the
    map has none of; None when it names nothing known."""
    from homekb.kb.grounding import ground, ground_individual
    from homekb.kb.namespaces import short

    found = ground_individual(kb, phrase, limit=3)
    if found and found[0].confidence >= 0.5:
        names = ", ".join(short(c.iri) for c in found if c.confidence >= found[0].confidence
                          - 1e-9)
        return (f"'{phrase}' names {names}, which is no movable object: verify judges where "
                f"movable objects are ({len(movable)} in this map)")
    classes = ground(kb, phrase, limit=1)
    if classes and classes[0].confidence >= 0.5:
        return f"the map has no {phrase!r} ({short(classes[0].cls)}) to verify"
    return None


def _cmd_verify(args: argparse.Namespace) -> int:
    from dataclasses import asdict

    from homekb.kb.names import resolve
    from homekb.kb.namespaces import short
    from homekb.kb.verify import MISPLACED, movable_objects, verify

    kb = open_kb(args)
    targets: list = []
    for name in args.objects:
        try:
            found = [resolve(kb, name)]
        except UnknownTermError:
            # "cup", "the milk": the movable objects the words name, else the error
            found = _named_objects(kb, name, movable_objects(kb))
            if not found:
                why = _not_named(kb, name, movable_objects(kb))
                if why is None:
                    raise
                raise InputError(why) from None
        targets.extend(t for t in found if t not in targets)
    verdicts = [verify(kb, obj) for obj in targets or movable_objects(kb)]

    def text() -> str:
        lines = []
        for v in verdicts:
            lines.append(f"{short(v.object)}: {v.verdict} - {v.message}")
            if v.belongs:
                lines.append("  belongs in: " + ", ".join(
                    f"{short(b['place'])} (as {short(b['reason'])})" for b in v.belongs))
            for s in v.suggestions[:3]:
                lines.append(f"  suggest: {short(s['place'])} ({s['distance']:.2f} m away)")
            if v.verdict == MISPLACED and not v.suggestions:
                lines.append("  no storage place in this map fits it")
        return "\n".join(lines) or "no objects to verify"

    emit(args, [asdict(v) for v in verdicts], text)
    return 1 if any(v.verdict == MISPLACED for v in verdicts) else 0


def _cmd_place_at(args: argparse.Namespace) -> int:
    from homekb.kb.names import resolve
    from homekb.kb.namespaces import short
    from homekb.kb.place_at import place_at

    kb = open_kb(args)
    task = place_at(kb, resolve(kb, args.object), (args.x, args.y, args.z))

    def text() -> str:
        lines = [f"{short(str(task.object))} -> {task.description}"]
        if task.storage_ok:
            lines.append("storage: fine (" + ", ".join(short(r) for r in task.storage_reasons)
                         + ")")
        lines.extend(f"warning: {w}" for w in task.warnings)
        for number, step in enumerate(task.steps, 1):
            detail = {k: v for k, v in step.items() if k != "action" and v not in (None, [])}
            if step["action"] == "open":
                what = short(step["front"] or step["container"])
                extra = f", handle {short(step['handle'])}" if step.get("handle") else ""
                points = step.get("trajectory_points") or []
                how = (f"along {len(points)} recorded trajectory points" if points else
                       f"{step['kind']} joint {short(step['joint'])} to "
                       f"{step['limits'][1]:g}")
                lines.append(f"{number}. open {short(step['container'])}: pull {what}{extra} "
                             f"{how}")
            elif step["action"] == "close":
                lines.append(f"{number}. close {short(step['container'])}")
            else:
                target = detail.get("container") or detail.get("surface")
                lines.append(f"{number}. {step['action']} {short(step['object'])} "
                             f"{short(target)}")
        return "\n".join(lines)

    emit(args, task.to_dict(), text)
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``homekb`` command; return its exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.handler(args)
    except HomekbError as exc:
        print(f"homekb {args.command}: error: {exc}", file=sys.stderr)
        if getattr(args, "json", False):
            # a program reading --json gets the error on stdout as well, as --batch does,
            # with what was made of the input when the command has it (ask: the
            # interpretation, its phrases' nearest classes)
            details = getattr(exc, "details", None) or {}
            print(json.dumps({**details, "error": str(exc)}, indent=2 if details else None,
                             default=str))
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        # "homekb ask ... | head -1": the reader left; no traceback, and none when Python
        # flushes stdout at exit either
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 141


if __name__ == "__main__":
    sys.exit(main())
