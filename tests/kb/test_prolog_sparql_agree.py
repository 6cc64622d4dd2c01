"""Prolog and SPARQL give the same answers after thousands of random changes.

A seeded random sequence of tell / forget / set_pose / derived-fact changes (and
rolled-back transactions, hierarchy edits, a change-record reset, a switch to
another KB and back) hits a small pool of subjects, so changes collide. After
each batch the Prolog mirror (brought up to date from the change record) and
SPARQL on rdflib (values passed as bindings) must agree on:

* ``S ? ?``  -- ``rdf(S, P, O)`` against the asserted graphs;
* ``? p ?``  -- ``rdf_has(S, p, O)`` (sub-properties included) against
  ``?q rdfs:subPropertyOf* p`` over the asserted graphs, and ``rdf_triple(p, S, O)``
  against the same over all graphs (derived facts included);
* ``? p o``  -- ``rdf_has(S, p, o)``;
* counts of asserted and of derived triples.
"""

from __future__ import annotations

import random
from collections.abc import Iterable

import numpy as np
import pytest
from rdflib import RDF, RDFS, XSD, BNode, Literal, URIRef
from rdflib.term import Node

from homekb.kb import sparql
from homekb.kb.namespaces import DERIVED_GRAPH, HOMEKB, KNOWROB, MAP_GRAPH, ONTOLOGY_GRAPH
from homekb.kb.prolog import PrologMirror
from homekb.kb.store import KnowledgeBase

SEED = 20251213
BATCHES = 40
OPS_PER_BATCH = 80

SUBJECTS: list[Node] = [KNOWROB[f"Obj{i}"] for i in range(7)] + [
    URIRef("http://example.org/map#Cupboard'1\"b"), BNode("agreeBlank1")]
PREDICATES: list[URIRef] = [KNOWROB[f"rel{i}"] for i in range(4)] + [RDF.type, RDFS.label]
HIERARCHY = [(KNOWROB.rel1, KNOWROB.rel0), (KNOWROB.rel2, KNOWROB.rel1),
             (KNOWROB.rel3, KNOWROB.rel0), (KNOWROB.rel0, KNOWROB.rel2)]  # the last makes a cycle
LITERALS: list[Literal] = [
    Literal(0.5, datatype=XSD.double), Literal("1.318", datatype=XSD.float), Literal(7),
    Literal("with 'single' and \"double\" quotes\n"), Literal("Küche", lang="de"),
    Literal("plain"), Literal("x", datatype=XSD.string)]
ASSERTED = f"VALUES ?g {{ <{ONTOLOGY_GRAPH}> <{MAP_GRAPH}> }}"  # constants, not data


class Abort(Exception):
    """Raised inside a transaction to roll it back."""


def random_object(rng: random.Random) -> Node:
    if rng.random() < 0.55:
        return rng.choice(SUBJECTS)
    if rng.random() < 0.3:
        return Literal(round(rng.uniform(-5, 5), rng.randrange(1, 6)), datatype=XSD.double)
    return rng.choice(LITERALS)


def random_change(kb: KnowledgeBase, rng: random.Random) -> None:
    roll = rng.random()
    s, p = rng.choice(SUBJECTS), rng.choice(PREDICATES)
    if roll < 0.40:
        kb.tell(s, p, random_object(rng))
    elif roll < 0.52:
        kb.tell(s, rng.choice(PREDICATES[:4]), random_object(rng), DERIVED_GRAPH)
    elif roll < 0.70:
        existing = list(kb.map.triples((s, None, None)))
        if existing:
            kb.forget(*rng.choice(existing))
    elif roll < 0.74:
        kb.forget(s, None, None)
    elif roll < 0.80:
        existing = list(kb.derived.triples((s, None, None)))
        if existing:
            kb.forget(*rng.choice(existing), graph=DERIVED_GRAPH)
    elif roll < 0.88:
        if isinstance(s, URIRef):
            kb.set_pose(s, np.array([rng.uniform(0, 5), rng.uniform(0, 5), rng.uniform(0, 2)]))
    elif roll < 0.94:
        sub, sup = rng.choice(HIERARCHY)
        if rng.random() < 0.5:
            kb.tell(sub, RDFS.subPropertyOf, sup, ONTOLOGY_GRAPH)
        else:
            kb.forget(sub, RDFS.subPropertyOf, sup, ONTOLOGY_GRAPH)
    else:
        try:
            with kb.transaction():
                kb.tell(s, p, random_object(rng))
                kb.forget(rng.choice(SUBJECTS), None, None)
                kb.tell(s, HOMEKB.ghost, Literal("rolled back"), DERIVED_GRAPH)
                raise Abort
        except Abort:
            pass


def rows(result: Iterable) -> set[tuple[Node, ...]]:
    return {tuple(row) for row in result}


def prolog_rows(mirror: PrologMirror, query: str, names: tuple[str, ...],
                **bindings: Node) -> list[tuple[Node, ...]]:
    return [tuple(solution[name] for name in names)
            for solution in mirror.query_terms(query, bindings=bindings)]


def check_agreement(kb: KnowledgeBase, mirror: PrologMirror, rng: random.Random) -> int:
    """Compare every pattern once; return how many comparisons were made."""
    checks = 0
    for s in SUBJECTS:
        expected = rows(sparql.select(
            kb, f"SELECT DISTINCT ?p ?o WHERE {{ {ASSERTED} GRAPH ?g {{ ?s ?p ?o }} }}",
            {"s": s}))
        got = prolog_rows(mirror, "rdf(S, P, O)", ("P", "O"), S=s)
        assert len(got) == len(set(got)), f"duplicates for {s}"
        assert set(got) == expected, f"rdf({s}, P, O)"
        checks += 1
    for p in PREDICATES:
        expected = rows(sparql.select(
            kb, f"SELECT DISTINCT ?s ?o WHERE {{ {ASSERTED} GRAPH ?g {{ ?s ?q ?o }} "
                "?q rdfs:subPropertyOf* ?p }", {"p": p}))
        assert set(prolog_rows(mirror, "rdf_has(S, P, O)", ("S", "O"), P=p)) == expected, (
            f"rdf_has(S, {p}, O)")
        everything = rows(sparql.select(
            kb, "SELECT DISTINCT ?s ?o WHERE { ?s ?q ?o . ?q rdfs:subPropertyOf* ?p }",
            {"p": p}))
        got = set(prolog_rows(mirror, "rdf_triple(P, S, O)", ("S", "O"), P=p))
        assert got == everything, f"rdf_triple({p}, S, O)"
        checks += 2
        for o in rng.sample([o for _, o in expected] or [random_object(rng)], k=1):
            subjects = rows(sparql.select(
                kb, f"SELECT DISTINCT ?s WHERE {{ {ASSERTED} GRAPH ?g {{ ?s ?q ?o }} "
                    "?q rdfs:subPropertyOf* ?p }", {"p": p, "o": o}))
            got_s = set(prolog_rows(mirror, "rdf_has(S, P, O)", ("S",), P=p, O=o))
            assert got_s == subjects, f"rdf_has(S, {p}, {o})"
            checks += 1
    count = sparql.select(kb, "SELECT (COUNT(*) AS ?n) WHERE { SELECT DISTINCT ?s ?p ?o "
                              f"WHERE {{ {ASSERTED} GRAPH ?g {{ ?s ?p ?o }} }} }}")[0].n
    derived = sparql.select(kb, f"SELECT (COUNT(*) AS ?n) WHERE {{ GRAPH <{DERIVED_GRAPH}> "
                                "{ ?s ?p ?o } }")[0].n
    counted = mirror.query("aggregate_all(count, rdf(_, _, _), A), "
                           "aggregate_all(count, homekb_mirror:derived_triple(_, _, _), D)")
    assert counted == [{"A": int(count), "D": int(derived)}]
    return checks + 1


def test_prolog_and_sparql_agree_after_random_changes() -> None:
    rng = random.Random(SEED)
    kb = KnowledgeBase(ontology=False)
    for sub, sup in HIERARCHY[:2]:
        kb.tell(sub, RDFS.subPropertyOf, sup, ONTOLOGY_GRAPH)
    mirror = PrologMirror(kb)
    other = KnowledgeBase(ontology=False)
    other.tell(KNOWROB.Obj1, KNOWROB.rel0, KNOWROB.Elsewhere)
    modes: set[str] = set()
    checks = changes = 0
    for batch in range(BATCHES):
        before = len(kb.changes)
        for _ in range(OPS_PER_BATCH):
            random_change(kb, rng)
        changes += len(kb.changes) - before
        if batch == 13:
            kb.changes.reset()  # as when the dataset is replaced: a full reload follows
        if batch == 27:  # another KB takes the engine over, then this one takes it back
            assert PrologMirror(other).query("rdf_has(knowrob:'Obj1', knowrob:rel0, X)") == [
                {"X": str(KNOWROB.Elsewhere)}]
        modes.add(mirror.sync().mode)
        checks += check_agreement(kb, mirror, rng)
    assert changes >= 3000
    assert {"incremental", "full"} <= modes
    assert checks > 1000
    # and from scratch: a fresh full load agrees too
    kb.changes.reset()
    assert mirror.sync().mode == "full"
    check_agreement(kb, mirror, rng)


@pytest.mark.parametrize("seed", [1, 2])
def test_agreement_with_other_seeds_small(seed: int) -> None:
    rng = random.Random(seed)
    kb = KnowledgeBase(ontology=False)
    mirror = PrologMirror(kb)
    for _ in range(8):
        for _ in range(40):
            random_change(kb, rng)
        check_agreement(kb, mirror, rng)
