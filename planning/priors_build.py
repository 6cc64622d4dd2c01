"""Regenerate homekb's data-derived search priors from the ProcTHOR databases.

Source (read in place, never copied): ``../shared/data/procthor/`` from
allenai/procthor (Apache-2.0):

* ``receptacles.json``: for 26 receptacle types, how many times each of 67 object
  types was placed on (or in) it in AI2-THOR scenes (``count``). These counts are
  the co-occurrence data ``N(O and L)`` of the isOn prior (MISSION.md section 3);
* ``placement-annotations.json``: per object type, a 0/1/2 score of how likely it
  is in kitchens, living rooms, bedrooms and bathrooms: the object-to-room prior.

ProcTHOR's type names (``RemoteControl``, ``CoffeeTable``) are grounded in the
ontology with :func:`homekb.kb.grounding.ground` on their words ("remote control";
CamelCase split, and also written as one word, "armchair"), from the ontology's
own labels only (no WordNet, so the result depends on the ontology alone). A
grounding is kept when its confidence is at least :data:`MIN_CONFIDENCE` (label
and alternative-label matches, compounds, head nouns; not spelling guesses or
associations). :data:`NOT_A_KIND` lists the head-noun readings that are wrong (a
credit card is no playing card); it is vocabulary, not data. Types that ground to
the same class are summed. Counts are stored raw: the Lidstone smoothing
``(N(O and L) + v) / (N(O) + v d)`` is applied where the priors are used
(:mod:`homekb.planning.priors`), with ``d`` the number of receptacle types.

Run: ``python -m homekb.planning.priors_build`` (or ``python planning/priors_build.py``)
writes ``planning/data/procthor_priors.json``; ``--check`` only compares a fresh build
with the file (exit status 1 when they differ). The test suite runs the check.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import re
import sys
from pathlib import Path

from rdflib import URIRef

from homekb.kb.grounding import ground
from homekb.kb.namespaces import HOMEKB, KNOWROB, short
from homekb.kb.store import KnowledgeBase

HERE = Path(__file__).resolve().parent
OUTPUT = HERE / "data" / "procthor_priors.json"
#: ``../shared/data`` seen from the project root (the folder above ``planning/``).
DATA = HERE.parent.parent / "shared" / "data" / "procthor"

#: Groundings below this confidence are not used (spelling guesses, associations).
MIN_CONFIDENCE = 0.7

#: ProcTHOR types whose head-noun reading names the wrong kind (vocabulary, not data).
#: (Object types only: as a receptacle, GarbageCan grounds to the bin it is.)
NOT_A_KIND = {
    "CreditCard": "a credit card is not a playing card",
    "WateringCan": "a watering can is not a tin can",
    "GarbageCan": "a garbage can is a bin, not a tin can",
}

#: placement-annotations.json's room columns, and the words that name the room class.
ROOM_COLUMNS = {"inKitchens": "kitchen", "inLivingRooms": "living room",
                "inBedrooms": "bedroom", "inBathrooms": "bathroom"}

_CAMEL = re.compile(r"(?<=[a-z0-9])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])")


def words_of_type(name: str) -> str:
    """ProcTHOR's CamelCase type name as words: ``RemoteControl`` -> "remote control"."""
    return _CAMEL.sub(" ", name).replace("_", " ").lower()


def ground_type(kb: KnowledgeBase, name: str, roots: list[URIRef],
                exceptions: dict[str, str] | None = None) -> dict | None:
    """The class a ProcTHOR type means, with the confidence and reason; None if none
    (or when ``exceptions`` names the type)."""
    if exceptions and name in exceptions:
        return None
    phrase = words_of_type(name)
    readings = [phrase] + ([phrase.replace(" ", "")] if " " in phrase else [])
    best = None
    for reading in readings:
        for g in ground(kb, reading, roots, wordnet=False, limit=1):
            if best is None or g.confidence > best.confidence + 1e-9:
                best = g
    if best is None or best.confidence < MIN_CONFIDENCE:
        return None
    return {"class": str(best.cls), "confidence": round(float(best.confidence), 4),
            "reason": best.reason}


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def build(data_dir: Path = DATA, kb: KnowledgeBase | None = None) -> dict:
    """The priors data as a JSON-ready dict (deterministic for the same inputs)."""
    receptacles_file = data_dir / "receptacles.json"
    placement_file = data_dir / "placement-annotations.json"
    for path in (receptacles_file, placement_file):
        if not path.is_file():
            raise FileNotFoundError(f"{path}: the ProcTHOR data is not there")
    receptacles = json.loads(receptacles_file.read_text(encoding="utf-8"))
    placement = json.loads(placement_file.read_text(encoding="utf-8"))
    kb = kb or KnowledgeBase()
    landmark_roots = [HOMEKB.Furnishing, HOMEKB.EverydayObject]
    object_roots = [HOMEKB.EverydayObject]

    receptacle_map = {r: ground_type(kb, r, landmark_roots) for r in sorted(receptacles)}
    object_types = sorted({o for counts in receptacles.values() for o in counts}
                          | {o for o, ok in placement.get("isPickupable", {}).items() if ok})
    object_map = {o: ground_type(kb, o, object_roots, NOT_A_KIND) for o in object_types}

    counts: dict[str, dict[str, int]] = {}
    totals: dict[str, int] = {}
    for receptacle, objects in sorted(receptacles.items()):
        column = receptacle_map[receptacle]
        for obj, entry in sorted(objects.items()):
            row = object_map.get(obj)
            if row is None:
                continue
            n = int(entry["count"])
            totals[row["class"]] = totals.get(row["class"], 0) + n
            if column is None:
                continue
            cell = counts.setdefault(row["class"], {})
            cell[column["class"]] = cell.get(column["class"], 0) + n

    rooms: dict[str, str] = {}
    for column, words in ROOM_COLUMNS.items():
        found = ground(kb, words, [KNOWROB.RoomInAConstruction], wordnet=False, limit=1)
        if not found:
            raise RuntimeError(f"the ontology has no room class for {words!r}")
        rooms[column] = str(found[0].cls)
    room_scores: dict[str, dict[str, float]] = {}
    for obj, row in sorted(object_map.items()):
        if row is None or obj not in placement.get("inKitchens", {}):
            continue
        scores = room_scores.setdefault(row["class"], {})
        for column, room_cls in rooms.items():
            value = placement[column].get(obj)
            if value is None:
                continue
            # several ProcTHOR types of one class: keep the highest score per room
            scores[room_cls] = max(scores.get(room_cls, 0.0), float(value))

    return {
        "about": ("Search priors derived from ProcTHOR (allenai/procthor, Apache-2.0) by "
                  "planning/priors_build.py; do not edit by hand. counts[object][landmark] "
                  "is N(O and L), totals[object] is N(O) over all receptacle types; "
                  "room_scores are placement-annotations' 0/1/2 room scores."),
        "sources": {"receptacles.json": _digest(receptacles_file),
                    "placement-annotations.json": _digest(placement_file)},
        "min_confidence": MIN_CONFIDENCE,
        "not_a_kind": NOT_A_KIND,
        "receptacle_types": len(receptacles),
        "receptacles": {k: v for k, v in receptacle_map.items()},
        "objects": {k: v for k, v in object_map.items()},
        "rooms": rooms,
        "counts": {o: dict(sorted(c.items())) for o, c in sorted(counts.items())},
        "totals": dict(sorted(totals.items())),
        "room_scores": room_scores,
    }


def render(data: dict) -> str:
    """The file text of ``data`` (sorted keys, two-space indents, final newline)."""
    return json.dumps(data, indent=2, sort_keys=True, ensure_ascii=False) + "\n"


def main(argv: list[str] | None = None) -> int:
    """Write (or with ``--check`` compare) ``planning/data/procthor_priors.json``."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", type=Path, default=DATA, help="the procthor/ folder")
    parser.add_argument("--output", type=Path, default=OUTPUT)
    parser.add_argument("--check", action="store_true",
                        help="compare a fresh build with the file; exit 1 when they differ")
    args = parser.parse_args(argv)
    text = render(build(args.data))
    if args.check:
        same = args.output.is_file() and args.output.read_text(encoding="utf-8") == text
        print(f"{args.output}: {'up to date' if same else 'differs from a fresh build'}")
        return 0 if same else 1
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_text(text, encoding="utf-8")
    data = json.loads(text)
    mapped = sum(v is not None for v in data["objects"].values())
    columns = sum(v is not None for v in data["receptacles"].values())
    print(f"wrote {args.output}: {mapped} object types and {columns} receptacle types "
          f"grounded ({len(data['counts'])} object classes with counts)")
    for name, row in sorted(data["receptacles"].items()):
        print(f"  receptacle {name:18s} -> {short(row['class']) if row else '(none)'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
