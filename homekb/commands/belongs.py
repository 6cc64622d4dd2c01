"""``homekb belongs OBJECT --candidates ROOM|RECEPTACLE ...``: is each place right for it?

For an object named in free text and candidate places named by room and receptacle
type, a score in [0, 1], a verdict (correct, misplaced, implausible) and the
evidence (storage axioms, Housekeep and ProcTHOR co-occurrence, room priors); see
:mod:`homekb.kb.placement_priors`. ``--batch FILE.jsonl`` judges one request per
line (``{"object": ..., "candidates": [...]}``) and prints one JSON answer per line.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from homekb.cli_common import add_json, add_map_options, emit
from homekb.kb.errors import HomekbError, InputError

EXAMPLES = """\
examples:
  homekb belongs cup --candidates "kitchen|top_cabinet" "kitchen|fridge" "bathroom|toilet"
  homekb belongs "tennis ball" --candidates "childs_room|shelf" "kitchen|oven" --json
  homekb belongs --batch requests.jsonl
"""


def register(commands: Any) -> None:
    """Add the ``belongs`` subcommand to the CLI's subparsers."""
    parser = commands.add_parser(
        "belongs", help="judge candidate places (ROOM|RECEPTACLE) for a named object",
        formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EXAMPLES,
        description="For an object named in free text, score each candidate place "
                    "(ROOM|RECEPTACLE, e.g. kitchen|fridge) in [0, 1] and call it correct, "
                    "misplaced (found there, but does not belong) or implausible, with the "
                    "evidence used. Priors: Housekeep train objects and ProcTHOR "
                    "(python -m homekb.kb.build_priors), and the ontology's storage axioms.")
    parser.add_argument("object", nargs="?", metavar="OBJECT", help="the object, in words")
    parser.add_argument("--candidates", "-c", nargs="+", metavar="ROOM|RECEPTACLE",
                        help="candidate places")
    parser.add_argument("--batch", metavar="FILE.jsonl",
                        help='one request per line: {"object": ..., "candidates": [...]}')
    parser.add_argument("--priors", metavar="FILE", help="another placement priors file")
    add_map_options(parser, preferences=True)
    add_json(parser)
    parser.set_defaults(handler=run)


def knowledge_base(args: argparse.Namespace):
    """The ontology-only KB, or the maps' KB when --map or --knowrob-owl is given."""
    if (getattr(args, "maps", None) or getattr(args, "knowrob_owl", None)
            or getattr(args, "preferences", None)):
        from homekb.cli_common import open_kb

        return open_kb(args)
    from homekb.kb.store import KnowledgeBase

    return KnowledgeBase()


def answer(kb: Any, obj: str, candidates: list[str], model: Any) -> dict[str, Any]:
    """The JSON answer for one object and its candidates."""
    from homekb.kb.grounding import ground_or_fail
    from homekb.kb.placement_priors import judge
    from homekb.kb.preferences import with_preferences

    if not isinstance(obj, str) or not isinstance(candidates, list) or not all(
            isinstance(c, str) for c in candidates):
        raise InputError('a request needs "object" (text) and "candidates" (a list of text)')
    classes = ground_or_fail(kb, obj, kind="object")
    judged = with_preferences(kb, obj, judge(kb, obj, candidates, model=model))
    return {"object": obj,
            "classes": [{"class": str(g.cls), "confidence": g.confidence, "reason": g.reason}
                        for g in classes[:3]],
            "candidates": [{"candidate": j.candidate, "score": j.score, "verdict": j.verdict,
                            "evidence": j.evidence, "probabilities": j.probabilities}
                           for j in judged]}


def run(args: argparse.Namespace) -> int:
    """Judge the candidates (or a batch); print the answer."""
    from homekb.kb.placement_priors import load_model

    if args.batch is None and (args.object is None or not args.candidates):
        raise InputError("give OBJECT and --candidates ROOM|RECEPTACLE ..., or --batch FILE")
    if args.batch is not None and (args.object is not None or args.candidates):
        raise InputError("give OBJECT and --candidates or --batch FILE, not both (each line "
                         "of the batch names its own)")
    model = load_model(args.priors)
    kb = knowledge_base(args)
    if args.batch is not None:
        return run_batch(args.batch, lambda request: answer(
            kb, request.get("object"), request.get("candidates"), model))
    data = answer(kb, args.object, args.candidates, model)

    def text() -> str:
        from homekb.kb.namespaces import short

        best = data["classes"][0]
        lines = [f"{args.object}: {short(best['class'])} ({best['confidence']:.2f}; "
                 f"{best['reason']})"]
        width = max(len(c["candidate"]) for c in data["candidates"])
        for rank, c in enumerate(data["candidates"], 1):
            lines.append(f"{rank}. {c['candidate']:<{width}}  {c['score']:.2f}  {c['verdict']}")
            for e in c["evidence"]:
                if e["source"] in ("grounding",):
                    continue
                value = e["value"]
                if isinstance(value, dict):
                    value = ", ".join(f"{k} {v:.2f}" for k, v in value.items())
                lines.append(f"     {e['source']}: {e['detail']}"
                             + (f" [{value}]" if value not in (None, "") else ""))
        return "\n".join(lines)

    emit(args, data, text)
    return 0


def run_batch(path: str, handle: Any) -> int:
    """Answer each JSON line of ``path`` with ``handle(request)``; one JSON line out each.

    A bad line gets ``{"line": N, "error": "..."}`` (with what ``handle`` could say of it,
    when it answers with an ``error`` of its own) and the exit status becomes 2.
    """
    from homekb.kb.inputfiles import read_text

    text = read_text(path)
    if not text.strip():
        raise InputError("no requests: the file is empty", source=path)
    status = 0
    for number, line in enumerate(text.split("\n"), 1):
        if not line.strip():
            continue
        try:
            request = json.loads(line.rstrip("\r\n"))
            if not isinstance(request, dict):
                raise InputError("a request must be a JSON object")
            result = {"line": number, **handle(request)}
            # (an answer that says its error: ask's full interpretation; prefer's
            # object it could not place)
            if "error" in result or any("error" in p for p in result.get("placements", [])):
                status = 2
        except json.JSONDecodeError as exc:
            result = {"line": number, "error": f"not JSON: {exc.msg} at column {exc.colno}"}
            status = 2
        except HomekbError as exc:
            result = {"line": number, "error": str(exc)}
            status = 2
        print(json.dumps(result, default=str))
        sys.stdout.flush()
    return status
