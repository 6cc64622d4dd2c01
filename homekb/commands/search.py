"""``homekb search OBJECT [OBJECT2 ...]``: where to look for things, and in which order.

Each OBJECT is a map individual (``Cup67``), a class (``knowrob:Cup``) or any noun
phrase ("tennis ball", "water bottle"). The answer lists ranked hypotheses (places with
their probability and the reasons: last seen, storage place, co-occurrence, nearness,
task-driven similarity, fit) and the visiting plan (each place with ``inspect`` or
``open`` and its cost in seconds) with its expected cost. One object is searched by the
staged strategy of Stretch-Compose (last-seen place, furniture by prior, then the
concealed spaces it fits into); several by the multi-object heuristic
``H = Dist / (alpha P1 + beta P2)`` with ``--priority`` weights, improved by a rollout
on the expected search cost (``rollout``; ``--strategy multi-object`` for ``H`` alone).
Nothing moves: the plan is what the robot would do if it found nothing on the way.
"""

from __future__ import annotations

import argparse
import math
from typing import Any

from homekb.cli_common import add_json, add_map_options, emit, open_kb
from homekb.kb.errors import InputError

EXAMPLES = """\
examples:
  homekb search cup
  homekb search "tennis ball" --from 7 2
  homekb search "remote control" "water bottle" --priority 0.7,0.3 --json
  homekb search Cup67 --strategy semantic-only
  homekb search cup --within LivingRoom1
"""

STRATEGY_NAMES = ("staged", "semantic-only", "room-first", "multi-object", "rollout",
                  "greedy-prior", "d-tsp", "nearest-neighbour")


def register(commands: Any) -> None:
    """Add the ``search`` subcommand to the CLI's subparsers."""
    parser = commands.add_parser(
        "search", help="where to look for one or more objects, and in which order",
        formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EXAMPLES,
        description="Rank the places where OBJECT may be (priors from ProcTHOR co-occurrence, "
                    "the ontology's storage places, nearness and, for objects outside the "
                    "dictionary, task-driven fuzzy similarity; the scene graph's last-seen "
                    "place first) and plan the search: which places to inspect and which "
                    "containers to open (only those the object fits into), with the cost of "
                    "each step (driving 0.4 m/s on collision-free paths, 5 s to inspect, 20 s "
                    "to open, look and close) and the expected cost until found.")
    parser.add_argument("objects", nargs="+", metavar="OBJECT",
                        help="a map individual, a class, or a noun phrase ('tennis ball')")
    parser.add_argument("--priority", metavar="W1,W2", default=None,
                        help="priority weights of the objects (alpha, beta; default equal)")
    parser.add_argument("--from", dest="start", nargs=2, type=float, metavar=("X", "Y"),
                        default=None, help="where the robot starts (default: the middle of "
                                           "the rooms)")
    parser.add_argument("--strategy", choices=STRATEGY_NAMES, default=None,
                        help="search strategy (default: staged for one object, rollout "
                             "(the H heuristic improved on the expected cost) for several)")
    parser.add_argument("--within", metavar="PLACE", default=None,
                        help="look only in this room or piece of furniture (a map name: "
                             "LivingRoom1, Cupboard40); priors renormalised over its places")
    parser.add_argument("--regions", action="store_true",
                        help="drive to observable regions for inspections, not base places")
    parser.add_argument("--no-memory", action="store_true",
                        help="ignore where the scene graph last saw the objects")
    parser.add_argument("--top", type=int, default=6, metavar="N",
                        help="hypotheses shown per object (default: 6; JSON has all)")
    add_map_options(parser)
    add_json(parser)
    parser.set_defaults(handler=run)


def _weights(text: str | None, count: int) -> list[float] | None:
    if text is None:
        return None
    try:
        values = [float(v) for v in text.replace(" ", "").split(",") if v]
    except ValueError as exc:
        raise InputError(f"--priority takes numbers separated by commas, got {text!r}") from exc
    if len(values) != count:
        raise InputError(f"--priority gives {len(values)} weights for {count} objects")
    if any(v < 0 or not math.isfinite(v) for v in values) or not any(v > 0 for v in values):
        raise InputError("--priority weights must be non-negative and not all zero")
    return values


def _strategy(name: str):
    from homekb.planning import baselines, search

    return {"staged": search.staged, "semantic-only": search.semantic_only,
            "room-first": search.room_first, "multi-object": search.multi_object,
            "rollout": search.rollout,
            "greedy-prior": baselines.greedy_prior, "d-tsp": baselines.distance_tsp,
            "nearest-neighbour": baselines.nearest_neighbour}[name]


def run(args: argparse.Namespace) -> int:
    """Plan the search and print it."""
    from homekb.kb.namespaces import local_name, short
    from homekb.planning.priors import PriorModel
    from homekb.planning.search import belief, expected_cost, plan_steps, problem
    from homekb.planning.search_space import BASE, OPEN, REGION, SearchSpace

    phrases = [o.strip() for o in args.objects]
    if any(not p for p in phrases):
        raise InputError("an OBJECT is empty: give a name or a noun phrase")
    if args.top < 1:
        raise InputError("--top must be at least 1")
    weights = _weights(args.priority, len(phrases))
    kb = open_kb(args)
    space = SearchSpace(kb)
    if not space.places:
        raise InputError("the map has no furniture to search")
    model = PriorModel(kb)
    start = tuple(args.start) if args.start is not None else space.start()
    if not all(math.isfinite(v) for v in start):
        raise InputError("--from needs finite coordinates")
    snapped = space.grid.xy[space.grid.cell(start)]
    notes = []
    if math.dist(snapped, start) > 0.5:
        notes.append(f"start ({start[0]:g}, {start[1]:g}) is not on the free floor; starting "
                     f"from ({snapped[0]:.2f}, {snapped[1]:.2f})")
    mode = REGION if args.regions else BASE
    within = None
    if args.within is not None:
        from homekb.planning.search import places_within, resolve_area

        within = resolve_area(kb, args.within, source="--within")
        try:
            places = places_within(space, within)
        except ValueError as exc:
            raise InputError(f"--within: {exc}") from exc
    prob = problem(space, model, phrases, weights=weights, start=start,
                   memory=not args.no_memory, mode=mode,
                   places=None if within is None else places)
    name = args.strategy or ("staged" if len(phrases) == 1 else "rollout")
    plan = plan_steps(prob, _strategy(name))
    expected = expected_cost(prob, plan)

    hypotheses = []
    for t, target in enumerate(prob.targets):
        prior = model.prior(target)
        values = belief(prob, t)
        for i in sorted(range(prob.n), key=lambda i: (-values[i], i)):
            if prob.allowed is not None and not prob.allowed[i]:
                continue  # --within: only the area's places are hypotheses
            place = space.places[i]
            reasons = []
            if prob.memory[t] == i:
                reasons.append(f"last seen here ({target.name()})")
            reasons += model.reasons(prior, place.landmark, limit=0)
            if place.action == OPEN:
                reasons.append(("fits: " if prob.fit[t, i] else "does not fit: ")
                               + prob.fit_reason[t][i])
            hypotheses.append({"object": target.text, "place": str(place.landmark),
                               "prior": round(float(values[i]), 6), "action": place.action,
                               "fits": bool(prob.fit[t, i]), "reasons": reasons})
    steps = []
    for step, metres, seconds in plan:
        steps.append({"place": str(step.landmark), "action": step.action,
                      "cost": round(seconds, 3), "travel_m": round(metres, 3),
                      "stage": step.stage, "note": step.note})
    data = {"targets": [t.to_dict() for t in prob.targets], "strategy": name,
            "approach": mode, "start": [round(float(v), 4) for v in start],
            "priority": None if weights is None else weights,
            "within": None if within is None else str(within),
            "hypotheses": hypotheses, "plan": steps,
            "expected_cost": round(expected, 3),
            "plan_cost": round(sum(s["cost"] for s in steps), 3),
            "plan_distance": round(sum(s["travel_m"] for s in steps), 3),
            "cost_model": space.cost.to_dict(), "notes": notes}

    def text() -> str:
        lines = []
        for target in prob.targets:
            what = short(str(target.cls)) if target.cls is not None else "no ontology class"
            known = "dictionary object" if target.known else "task-driven priors"
            lines.append(f"{target.text}: {what} ({target.grounding}; {known})")
        for target in prob.targets:
            lines.append(f"where {target.text} may be:")
            rows = [h for h in hypotheses if h["object"] == target.text][:args.top]
            for k, h in enumerate(rows, 1):
                why = "; ".join(h["reasons"][:3])
                lines.append(f"  {k}. {local_name(h['place']):<22} {h['prior']:.3f}  {why}")
        if len(prob.targets) > 1:
            order = ", ".join(f"{local_name(str(p.landmark))}" for p, _, _ in plan[:8])
            lines.append(f"combined order ({name}): {order}{' ...' if len(plan) > 8 else ''}")
        lines.append(f"plan ({name}, {'observable regions' if args.regions else 'base places'}, "
                     f"from ({start[0]:.2f}, {start[1]:.2f})"
                     + ("" if within is None else f", within {local_name(str(within))}")
                     + "):")
        width = len(str(len(steps)))
        for k, s in enumerate(steps, 1):
            lines.append(f"  {k:>{width}}. {s['action']:<7} {local_name(s['place']):<22} "
                         f"{s['cost']:6.1f} s  [{s['stage']}]")
        lines.append(f"expected cost until found: {expected:.1f} s (the whole plan: "
                     f"{data['plan_cost']:.1f} s, {data['plan_distance']:.1f} m)")
        lines += [f"note: {n}" for n in notes]
        return "\n".join(lines)

    emit(args, data, text)
    return 0
