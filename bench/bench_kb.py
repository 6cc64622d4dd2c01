"""Foundation benchmark: map loading, Prolog and SPARQL lookups, keeping the Prolog mirror current.

Run with ``python bench/bench_kb.py`` (``make bench``). It measures

* the time to load the real CCRL2 kitchen map plus its addons (``homekb.kb.maps``,
  from ../shared/data), and to mirror that KB into Prolog;
* on a synthetic KB of 100,000 triples: the median latency of a Prolog point query
  (``rdf_has(S, P, O)`` with subject and property given, through pyswip and the whole
  query runner) and of a SPARQL lookup by subject (``homekb.kb.sparql``, rdflib);
* the time to bring the Prolog mirror up to date after 10,000 changed triples
  (5,000 retracted, 5,000 asserted: the incremental path), and from it the cost per
  asserted fact, compared with the ~0.2 s per asserted fact KnowRob's users report
  through its json_prolog interface;

prints a table and rewrites the "Knowledge base" section of bench/RESULTS.md
(other sections are kept), with the machine and the date.
"""

from __future__ import annotations

import datetime as _dt
import os
import platform
import random
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from rdflib import XSD, Literal

from homekb.kb import sparql
from homekb.kb.namespaces import KNOWROB, MAP_GRAPH
from homekb.kb.prolog import PrologMirror
from homekb.kb.store import KnowledgeBase

sys.path.insert(0, str(Path(__file__).resolve().parent))
from results import write_section  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "bench" / "RESULTS.md"
DATA = ROOT.parent / "shared" / "data" / "knowrob"
SECTION = "## Knowledge base"

SYNTHETIC_TRIPLES = 100_000
SUBJECTS = 10_000
CHANGED = 10_000
POINT_QUERIES = 2_000
SPARQL_QUERIES = 500
KNOWROB_SECONDS_PER_FACT = 0.2


@dataclass
class Row:
    """One measured quantity with its target (None: reported only)."""

    name: str
    value: float | None
    unit: str
    target: float | None = None
    note: str = ""

    @property
    def verdict(self) -> str:
        if self.value is None:
            return "skipped"
        if self.target is None:
            return ""
        return "ok" if self.value < self.target else "MISSED"

    def cells(self) -> list[str]:
        value = "-" if self.value is None else f"{self.value:.3g}"
        target = "" if self.target is None else f"< {self.target:g} {self.unit}"
        return [self.name, value, self.unit, target, self.verdict, self.note]


def median_seconds(action: Callable[[], object], repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        action()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def bench_ccrl2() -> list[Row]:
    files = [DATA / "ccrl2_semantic_map.owl", DATA / "ccrl2_semantic_map_addons.owl"]
    if not all(f.is_file() for f in files):
        note = f"shared data not found at {DATA}"
        return [Row("load CCRL2 map + addons", None, "s", note=note)]
    try:
        from homekb.kb.maps import open_kb
    except ImportError as exc:
        return [Row("load CCRL2 map + addons", None, "s",
                    note=f"homekb.kb.maps not available ({exc})")]
    loads, mirrors, size = [], [], 0
    for _ in range(3):
        start = time.perf_counter()
        kb = open_kb([str(f) for f in files])
        loads.append(time.perf_counter() - start)
        size = len(kb)
        report = PrologMirror(kb).sync()
        mirrors.append(report.seconds)
    return [
        Row("load CCRL2 map + addons (ontology included)", statistics.median(loads), "s",
            note=f"{size} triples, median of 3"),
        Row("mirror that KB into Prolog (full load)", statistics.median(mirrors), "s"),
    ]


def synthetic_kb(rng: random.Random) -> KnowledgeBase:
    kb = KnowledgeBase(ontology=False)
    predicates = [KNOWROB[f"rel{i}"] for i in range(10)]
    triples = []
    for i in range(SYNTHETIC_TRIPLES):
        subject = KNOWROB[f"Thing{i % SUBJECTS}"]
        predicate = predicates[(i // SUBJECTS) % len(predicates)]
        if i % 3:
            obj = Literal(round(rng.uniform(0, 10), 4), datatype=XSD.double)
        else:
            obj = KNOWROB[f"Thing{rng.randrange(SUBJECTS)}"]
        triples.append((subject, predicate, obj))
    with kb.transaction():
        kb.add_triples(triples, MAP_GRAPH)
    return kb


def bench_synthetic() -> list[Row]:
    rng = random.Random(2025)
    start = time.perf_counter()
    kb = synthetic_kb(rng)
    build = time.perf_counter() - start
    mirror = PrologMirror(kb)
    full = mirror.sync()

    subjects = [KNOWROB[f"Thing{rng.randrange(SUBJECTS)}"] for _ in range(POINT_QUERIES)]
    predicate = KNOWROB.rel3
    point = []
    for subject in subjects:
        begin = time.perf_counter()
        answer = mirror.query("rdf_has(S, P, O)", bindings={"S": subject, "P": predicate})
        point.append(time.perf_counter() - begin)
        assert len(answer) == 1, answer
    lookups = []
    for subject in subjects[:SPARQL_QUERIES]:
        begin = time.perf_counter()
        found = sparql.select(kb, "SELECT ?p ?o WHERE { ?s ?p ?o }", {"s": subject})
        lookups.append(time.perf_counter() - begin)
        assert len(found) == 10, found

    # 10,000 changed triples: retract 5,000 existing ones, assert 5,000 new ones
    updates, per_fact = [], []
    for round_ in range(3):
        existing = rng.sample(list(kb.map.triples((None, None, None))), CHANGED // 2)
        for triple in existing:
            kb.forget(*triple)
        for i in range(CHANGED // 2):
            kb.tell(KNOWROB[f"New{round_}_{i}"], KNOWROB.rel0,
                    Literal(float(i), datatype=XSD.double))
        report = mirror.sync()
        assert report.mode == "incremental" and report.changes == CHANGED, report
        updates.append(report.seconds)
        per_fact.append(report.seconds / CHANGED)
    check = mirror.query("rdf_has(knowrob:'New2_4999', knowrob:rel0, V)")
    assert check == [{"V": 4999.0}], check

    # one fact at a time, the way json_prolog users assert: tell, then query it back
    single = []
    for i in range(200):
        begin = time.perf_counter()
        kb.tell(KNOWROB[f"Single{i}"], KNOWROB.rel1, KNOWROB.Thing1)
        assert mirror.query("rdf_has(S, knowrob:rel1, O)", bindings={"S": KNOWROB[f"Single{i}"]})
        single.append(time.perf_counter() - begin)

    fact = statistics.median(per_fact)
    one = statistics.median(single)
    return [
        Row("build synthetic KB (kb.tell, one transaction)", build, "s",
            note=f"{SYNTHETIC_TRIPLES} triples, {SUBJECTS} subjects"),
        Row("mirror it into Prolog (full load)", full.seconds, "s"),
        Row("Prolog point query rdf_has(S, P, O), median", statistics.median(point) * 1e3, "ms",
            target=1.0, note=f"p95 {sorted(point)[int(0.95 * len(point))] * 1e3:.3f} ms, "
                             f"{POINT_QUERIES} queries via pyswip"),
        Row("SPARQL lookup by subject, median", statistics.median(lookups) * 1e3, "ms",
            target=5.0, note=f"{SPARQL_QUERIES} queries, rdflib"),
        Row("mirror update after 10,000 changed triples", statistics.median(updates), "s",
            target=1.0, note="incremental path, median of 3"),
        Row("per asserted fact, batched", fact * 1e6, "us",
            note=f"{KNOWROB_SECONDS_PER_FACT / fact:,.0f}x faster than KnowRob's ~0.2 s "
                 "via json_prolog"),
        Row("per fact told then queried back, one at a time", one * 1e3, "ms",
            note=f"{KNOWROB_SECONDS_PER_FACT / one:,.0f}x faster than 0.2 s"),
    ]


def machine() -> str:
    swipl = PrologMirror(KnowledgeBase(ontology=False)).query(
        "current_prolog_flag(version, V)")[0]["V"]
    import rdflib

    return (f"{platform.machine()}, {os.cpu_count()} CPUs, Python "
            f"{platform.python_version()}, SWI-Prolog {swipl // 10000}.{swipl // 100 % 100}."
            f"{swipl % 100}, rdflib {rdflib.__version__}; "
            f"{_dt.datetime.now(_dt.UTC).strftime('%Y-%m-%d %H:%M UTC')}")


def table(rows: list[Row]) -> str:
    header = ["measure", "value", "unit", "target", "", "note"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row.cells()) + " |" for row in rows]
    return "\n".join(lines)


def main() -> int:
    rows = bench_ccrl2() + bench_synthetic()
    where = machine()
    print(f"homekb knowledge-base benchmark -- {where}")
    print(table(rows))
    section = "\n".join([
        f"Machine: {where}.", "",
        "Command: `python bench/bench_kb.py` (`make bench`). Prolog queries go through the "
        "whole runner (sync check, parse, rdf_meta expansion, time limit, JSON answer); the "
        "mirror update is `PrologMirror.sync()` after 5,000 retracted and 5,000 asserted "
        "triples.", "",
        table(rows), "",
    ])
    write_section(SECTION.removeprefix("## "), section)
    print(f"wrote {RESULTS.relative_to(ROOT)}")
    return 0 if all(row.verdict != "MISSED" for row in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
