"""KnowRob-style Prolog over the knowledge base: a mirror in SWI-Prolog's rdf_db, and queries.

The Python :class:`~homekb.kb.store.KnowledgeBase` is the one truth. This module keeps
a mirror of it inside SWI-Prolog (through pyswip) and runs users' Prolog queries
there, with the predicates KnowRob users know (``kb/*.pl``): ``rdf_has/3``,
``rdf_triple/3``, ``rdfs_subproperty_of/2``, ``rdfs_individual_of/2``,
``owl_individual_of/2``, ``object_dimensions/4``, ``map_root_objects/2``,
``map_child_objects/2``, ``map_object_label/2``, with ``knowrob:`` and ``homekb:``
registered as prefixes.

What the mirror holds
    The ontology and map graphs go into rdf_db, each triple in the rdf_db graph named
    by the graph's IRI. The derived graph (computed relations) goes into the dynamic
    predicate ``homekb_mirror:derived_triple/3`` instead, outside rdf_db: so ``rdf/3``
    and ``rdf_has/3`` see asserted triples only, as in KnowRob, while ``rdf_triple/3``
    sees asserted, then derived, then on-demand computed triples
    (:meth:`PrologMirror.register_computable`, or Prolog clauses of the multifile
    hook ``knowrob_compat:computable_triple/3``).

Keeping it up to date
    Before every query the mirror reads ``kb.changes`` from its cursor and applies the
    backlog as one N-Quads batch, parsed by SWI-Prolog's C N-Triples reader (much
    faster than one pyswip call per triple). It reloads everything instead when the
    mirror is fresh, when the change record was reset (``kb.changes.generation``),
    when a different KnowledgeBase was mirrored last (there is one Prolog engine per
    process, so the engine remembers which KB it holds and resynchronises on a
    switch), when something other than the mirror wrote to rdf_db, or when the
    backlog is larger than the KB itself (a reload then costs less).

Order
    rdf_db does not keep insertion order once its indexes grow (150,000 triples over
    97 subjects come back out of order), so every mirrored triple carries a sequence
    number and ``rdf_has/3`` / ``rdf_triple/3`` sort by it: the values of one subject
    and property come in the order they were told to the KB (the order rdflib keeps
    too), on the full-load and the incremental path alike, so a trajectory's
    ``pointOnTrajectory`` points come back in order. Across subjects the order is
    only insertion order on the incremental path (a full load goes subject by
    subject); ``map_root_objects/2`` sorts its answer.

Safety
    Query text and values never become Prolog source: the text is passed as a string
    and parsed by ``read_term/3`` in Prolog; bindings are terms built through the
    SWI-Prolog C interface; the triples travel as N-Quads, escaped here.

Example:

>>> from rdflib import Literal
>>> from homekb.kb.store import KnowledgeBase
>>> from homekb.kb.namespaces import KNOWROB
>>> kb = KnowledgeBase(ontology=False)
>>> _ = kb.tell(KNOWROB.Drawer13, KNOWROB.depthOfObject, Literal(0.572))
>>> prolog_query(kb, "rdf_has(knowrob:'Drawer13', knowrob:depthOfObject, D)")
[{'D': 0.572}]
"""

from __future__ import annotations

import atexit
import ctypes
import json
import os
import re
import tempfile
import threading
import time
import weakref
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from decimal import Decimal, InvalidOperation
from pathlib import Path
from typing import Any

from rdflib import XSD, BNode, Literal, URIRef
from rdflib.term import Node

from homekb.kb.errors import HomekbError, QueryError
from homekb.kb.namespaces import DERIVED_GRAPH, MAP_GRAPH, ONTOLOGY_GRAPH, PREFIXES
from homekb.kb.store import Change, KnowledgeBase

__all__ = [
    "DEFAULT_TIMEOUT",
    "Computable",
    "PrologMirror",
    "PrologUnavailable",
    "SyncReport",
    "prolog_query",
    "to_value",
]

#: Seconds a query may run before it is stopped (``timeout=None`` removes the limit).
DEFAULT_TIMEOUT = 30.0

#: A backlog of at most this many changes is always applied incrementally; a larger
#: one is replaced by a full reload when it exceeds ``RELOAD_FACTOR`` times the KB's
#: size. Measured (bench/bench_kb.py): an incremental change costs about 22 us, a
#: reloaded triple about 30 us (Python snapshot plus rdf_db assert), so a reload
#: only pays when the backlog is well beyond the KB's size.
INCREMENTAL_ALWAYS = 50_000
RELOAD_FACTOR = 1.5

PROLOG_DIR = Path(__file__).resolve().parent
ENTRY_FILE = PROLOG_DIR / "homekb.pl"

#: The asserted graphs mirrored into rdf_db (the derived graph goes to derived_triple/3).
ASSERTED_GRAPHS: tuple[URIRef, ...] = (ONTOLOGY_GRAPH, MAP_GRAPH)

#: A computable: ``function(kb, subject, object)`` with each of subject and object an
#: rdflib node, or None when the query leaves it open; returns ``(subject, object)``
#: pairs for which the property holds.
Computable = Callable[[KnowledgeBase, Node | None, Node | None], Iterable[tuple[Node, Node]]]


@dataclass(frozen=True, slots=True)
class SyncReport:
    """What :meth:`PrologMirror.sync` did: ``mode`` is "none", "incremental" or "full"."""

    mode: str
    changes: int
    seconds: float


# ---------------------------------------------------------------------- N-Quads
_IRI_UNSAFE = re.compile(r'[\x00-\x20<>"{}|^`\\]')
_LITERAL_UNSAFE = re.compile(r'[\x00-\x1f"\\\x7f]')
_LITERAL_ESCAPES = {"\\": "\\\\", '"': '\\"', "\n": "\\n", "\r": "\\r", "\t": "\\t"}


def _uchar(match: re.Match[str]) -> str:
    return f"\\u{ord(match.group()):04X}"


def _literal_char(match: re.Match[str]) -> str:
    char = match.group()
    return _LITERAL_ESCAPES.get(char) or f"\\u{ord(char):04X}"


def _iri(text: str) -> str:
    if _IRI_UNSAFE.search(text):
        text = _IRI_UNSAFE.sub(_uchar, text)
    return f"<{text}>"


def nquads_term(node: Node) -> str:
    """One RDF term in N-Triples syntax as the mirror reads it.

    Blank nodes are written as ``<_:id>``, which SWI-Prolog keeps as the atom
    ``'_:id'`` (rdf_db's blank-node form), so a blank node has the same name in every
    batch.

    >>> nquads_term(URIRef("http://x/it's"))
    "<http://x/it's>"
    >>> nquads_term(Literal('say "hi"', lang="en"))
    '"say \\\\"hi\\\\""@en'
    """
    if isinstance(node, URIRef):
        return _iri(str(node))
    if isinstance(node, BNode):
        return _iri(f"_:{node}")
    if isinstance(node, Literal):
        lexical = str(node)
        if _LITERAL_UNSAFE.search(lexical):
            lexical = _LITERAL_UNSAFE.sub(_literal_char, lexical)
        if node.language:
            return f'"{lexical}"@{node.language}'
        if node.datatype is not None:
            return f'"{lexical}"^^{_iri(str(node.datatype))}'
        return f'"{lexical}"'
    raise QueryError(f"cannot mirror the RDF term {node!r}")


class _QuadWriter:
    """Writes change batches in the mirror's N-Quads dialect (see homekb_mirror.pl)."""

    def __init__(self) -> None:
        self._resources: dict[str, str] = {}

    def term(self, node: Node) -> str:
        if isinstance(node, URIRef):  # cached: IRIs repeat, literals mostly do not
            text = self._resources.get(node)
            if text is None:
                if len(self._resources) > 500_000:
                    self._resources.clear()
                text = self._resources[node] = _iri(str(node))
            return text
        return nquads_term(node)

    @staticmethod
    def op(added: bool, graph: URIRef, fresh: bool = False) -> str:
        """The fourth field: what to do with the triple, and where."""
        if graph == DERIVED_GRAPH:
            return "<homekb-op:dadd:>" if added else "<homekb-op:ddel:>"
        kind = "load" if fresh else "add" if added else "del"
        return _iri(f"homekb-op:{kind}:{graph}")

    def changes(self, changes: Sequence[Change]) -> str:
        term, op = self.term, self.op
        ops: dict[tuple[bool, URIRef], str] = {}
        lines = []
        for change in changes:
            key = (change.added, change.graph)
            field = ops.get(key)
            if field is None:
                field = ops[key] = op(change.added, change.graph)
            lines.append(f"{term(change.subject)} {term(change.predicate)} "
                         f"{term(change.object)} {field} .\n")
        return "".join(lines)

    def snapshot(self, kb: KnowledgeBase) -> Iterator[str]:
        """Every triple of ``kb`` for loading into an empty mirror, subject by subject
        so that each subject's values of a property keep rdflib's (insertion) order."""
        term = self.term
        for graph_name in (*ASSERTED_GRAPHS, DERIVED_GRAPH):
            graph = kb.graph(graph_name)
            field = self.op(True, graph_name, fresh=True)
            for subject in set(graph.subjects()):
                s = term(subject)
                for _, p, o in graph.triples((subject, None, None)):
                    yield f"{s} {term(p)} {term(o)} {field} .\n"


# ------------------------------------------------------------ SWI-Prolog C interface
class _Text(str):
    """A Python string passed to Prolog as a Prolog string (not an atom)."""


class _Out:
    """An output argument: an unbound variable whose value is read back as text."""


class _Compound:
    """A compound term ``name(args...)`` to build in Prolog."""

    __slots__ = ("name", "args")

    def __init__(self, name: str, *args: Any) -> None:
        self.name = name
        self.args = args


class PrologUnavailable(HomekbError):
    """SWI-Prolog or pyswip cannot be loaded."""


class _Engine:
    """The process's one SWI-Prolog engine, with homekb's Prolog files loaded.

    pyswip starts one embedded SWI-Prolog per process, so this object is a
    singleton; it remembers which KnowledgeBase the rdf_db mirror currently holds.
    """

    _instance: _Engine | None = None
    _create_lock = threading.Lock()

    @classmethod
    def get(cls) -> _Engine:
        with cls._create_lock:
            if cls._instance is None:
                cls._instance = cls()
            return cls._instance

    def __init__(self) -> None:
        try:
            from pyswip import core
            from pyswip.prolog import Prolog
        except Exception as exc:  # SwiPrologNotFoundError, OSError ...
            raise PrologUnavailable(f"SWI-Prolog is not available through pyswip: {exc}; "
                                    "install swi-prolog-nox") from exc
        self.lock = threading.RLock()
        self._pyswip_prolog = Prolog
        self._core = core
        self._bind_c(core)
        self.owner: weakref.ref[KnowledgeBase] | None = None
        self.cursor = 0
        self.generation = -1
        self.rdf_generation: int | None = None
        self.dirty = True
        self.computables: dict[str, Computable] = {}
        self.in_callback = False
        self._predicates: dict[tuple[str, str, int], int] = {}
        self._functors: dict[tuple[str, int], int] = {}
        self._callback = self._make_callback()
        if not self.lib.PL_register_foreign_in_module(b"knowrob_compat",
                                                      b"homekb_py_computable", 4,
                                                      self._callback, 0):
            raise PrologUnavailable("cannot register homekb_py_computable/4 in SWI-Prolog")
        self.call("user", "consult", [str(ENTRY_FILE)])
        if not self.succeeds("system", "current_predicate",
                             [_Compound(":", "homekb_query",
                                        _Compound("/", "run_query", 5))]):
            raise PrologUnavailable(f"loading {ENTRY_FILE} failed (see messages above)")
        for prefix, namespace in PREFIXES.items():
            self.call("rdf_db", "rdf_register_prefix",
                      [prefix, str(namespace), [_Compound("force", "true")]])
        # Registered after pyswip's own exit handler, so it runs before it (atexit is
        # last-in, first-out): PL_cleanup() can crash while rdf_db's GC thread runs.
        atexit.register(self._shutdown)

    def _shutdown(self) -> None:
        try:
            if self.lib.PL_thread_self() != -1:
                self._run("homekb_mirror", "mirror_shutdown", [])
        except Exception:  # at exit, never fail
            pass

    # ---------------------------------------------------------------- C binding
    def _bind_c(self, core: Any) -> None:
        lib = ctypes.CDLL(core._lib._name, mode=ctypes.RTLD_GLOBAL)
        word = ctypes.c_size_t
        pointer = ctypes.c_void_p
        signatures: dict[str, tuple[Any, list[Any]]] = {
            "PL_open_foreign_frame": (word, []),
            "PL_discard_foreign_frame": (None, [word]),
            "PL_new_term_refs": (word, [ctypes.c_size_t]),
            "PL_new_term_ref": (word, []),
            "PL_put_chars": (ctypes.c_int, [word, ctypes.c_int, ctypes.c_size_t,
                                            ctypes.c_char_p]),
            "PL_put_int64": (ctypes.c_int, [word, ctypes.c_int64]),
            "PL_put_float": (ctypes.c_int, [word, ctypes.c_double]),
            "PL_put_nil": (ctypes.c_int, [word]),
            "PL_put_variable": (ctypes.c_int, [word]),
            "PL_cons_list": (ctypes.c_int, [word, word, word]),
            "PL_cons_functor_v": (ctypes.c_int, [word, word, word]),
            "PL_new_atom": (word, [ctypes.c_char_p]),
            "PL_new_functor": (word, [word, ctypes.c_int]),
            "PL_predicate": (pointer, [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p]),
            "PL_open_query": (word, [pointer, ctypes.c_int, pointer, word]),
            "PL_next_solution": (ctypes.c_int, [word]),
            "PL_close_query": (ctypes.c_int, [word]),
            "PL_exception": (word, [word]),
            "PL_get_nchars": (ctypes.c_int, [word, ctypes.POINTER(ctypes.c_size_t),
                                             ctypes.POINTER(ctypes.c_char_p),
                                             ctypes.c_uint]),
            "PL_unify_chars": (ctypes.c_int, [word, ctypes.c_int, ctypes.c_size_t,
                                              ctypes.c_char_p]),
            "PL_thread_self": (ctypes.c_int, []),
            "PL_thread_attach_engine": (ctypes.c_int, [pointer]),
            "PL_register_foreign_in_module": (ctypes.c_int, [ctypes.c_char_p,
                                                             ctypes.c_char_p, ctypes.c_int,
                                                             pointer, ctypes.c_int]),
        }
        for name, (restype, argtypes) in signatures.items():
            function = getattr(lib, name)
            function.restype = restype
            function.argtypes = argtypes
        self.lib = lib
        self.PL_ATOM = core.PL_ATOM
        self.PL_STRING = core.PL_STRING
        self.REP_UTF8 = core.REP_UTF8
        self.CVT_TEXT = core.CVT_ATOMIC
        self.CVT_WRITEQ = core.CVT_WRITEQ
        self.BUF_DISCARDABLE = core.BUF_DISCARDABLE
        self.QUERY_FLAGS = core.PL_Q_NODEBUG | core.PL_Q_CATCH_EXCEPTION

    def _attach_thread(self) -> None:
        if self.lib.PL_thread_self() == -1 and self.lib.PL_thread_attach_engine(None) < 0:
            raise PrologUnavailable("cannot attach a Prolog engine to this thread")

    def _functor(self, name: str, arity: int) -> int:
        key = (name, arity)
        functor = self._functors.get(key)
        if functor is None:
            atom = self.lib.PL_new_atom(name.encode("ascii"))
            functor = self.lib.PL_new_functor(atom, arity)
            self._functors[key] = functor
        return functor

    def _predicate(self, module: str, name: str, arity: int) -> int:
        key = (module, name, arity)
        predicate = self._predicates.get(key)
        if predicate is None:
            predicate = self.lib.PL_predicate(name.encode(), arity, module.encode())
            self._predicates[key] = predicate
        return predicate

    def _put(self, term: int, value: Any) -> None:
        """Build ``value`` in the term reference ``term``."""
        lib = self.lib
        if isinstance(value, _Out) or value is None:
            lib.PL_put_variable(term)
        elif isinstance(value, _Text):
            data = value.encode("utf-8")
            lib.PL_put_chars(term, self.PL_STRING | self.REP_UTF8, len(data), data)
        elif isinstance(value, str):
            data = value.encode("utf-8")
            lib.PL_put_chars(term, self.PL_ATOM | self.REP_UTF8, len(data), data)
        elif isinstance(value, bool):
            self._put(term, "true" if value else "false")
        elif isinstance(value, int):
            if not -(2 ** 63) <= value < 2 ** 63:
                raise QueryError(f"integer {value} is too large to pass to Prolog")
            lib.PL_put_int64(term, value)
        elif isinstance(value, float):
            lib.PL_put_float(term, value)
        elif isinstance(value, (list, tuple)):
            lib.PL_put_nil(term)
            head = lib.PL_new_term_ref()
            for item in reversed(value):
                self._put(head, item)
                lib.PL_cons_list(term, head, term)
        elif isinstance(value, _Compound):
            args = lib.PL_new_term_refs(len(value.args))
            for index, arg in enumerate(value.args):
                self._put(args + index, arg)
            lib.PL_cons_functor_v(term, self._functor(value.name, len(value.args)), args)
        else:
            raise QueryError(f"cannot pass {value!r} to Prolog")

    def _text(self, term: int, flags: int | None = None) -> str | None:
        length = ctypes.c_size_t()
        chars = ctypes.c_char_p()
        mode = self.CVT_TEXT if flags is None else flags
        if not self.lib.PL_get_nchars(term, ctypes.byref(length), ctypes.byref(chars),
                                      mode | self.REP_UTF8 | self.BUF_DISCARDABLE):
            return None
        return ctypes.string_at(chars, length.value).decode("utf-8")

    def _open(self) -> None:
        if self.in_callback:
            raise QueryError("a computable cannot run Prolog queries itself")
        if getattr(self._pyswip_prolog, "_queryIsOpen", False):
            raise QueryError("a pyswip query is still open; close it before querying homekb")
        self._attach_thread()

    def call(self, module: str, name: str, args: Sequence[Any]) -> list[str | None]:
        """Call ``module:name(args...)`` once; return the text of each :class:`_Out`.

        Raises :class:`QueryError` when the goal fails or raises.
        """
        ok, outputs, error = self._run(module, name, args)
        if error is not None:
            raise QueryError(f"Prolog error in {name}/{len(args)}: {error}")
        if not ok:
            raise QueryError(f"Prolog goal {name}/{len(args)} failed")
        return outputs

    def succeeds(self, module: str, name: str, args: Sequence[Any]) -> bool:
        ok, _, error = self._run(module, name, args)
        return ok and error is None

    def _run(self, module: str, name: str,
             args: Sequence[Any]) -> tuple[bool, list[str | None], str | None]:
        with self.lock:
            self._open()
            lib = self.lib
            frame = lib.PL_open_foreign_frame()
            prolog = self._pyswip_prolog
            prolog._queryIsOpen = True
            try:
                terms = lib.PL_new_term_refs(len(args))
                for index, arg in enumerate(args):
                    self._put(terms + index, arg)
                query = lib.PL_open_query(None, self.QUERY_FLAGS,
                                          self._predicate(module, name, len(args)), terms)
                try:
                    ok = bool(lib.PL_next_solution(query))
                    error = None
                    outputs: list[str | None] = []
                    if ok:
                        outputs = [self._text(terms + index)
                                   for index, arg in enumerate(args) if isinstance(arg, _Out)]
                    else:
                        exception = lib.PL_exception(query)
                        if exception:
                            error = self._text(exception, self.CVT_WRITEQ) or "unknown error"
                finally:
                    lib.PL_close_query(query)
                return ok, outputs, error
            finally:
                prolog._queryIsOpen = False
                lib.PL_discard_foreign_frame(frame)

    # -------------------------------------------------------------- computables
    def _make_callback(self) -> Any:
        prototype = ctypes.CFUNCTYPE(ctypes.c_size_t, ctypes.c_size_t, ctypes.c_size_t,
                                     ctypes.c_size_t, ctypes.c_size_t)

        def homekb_py_computable(prop: int, subject: int, obj: int, out: int) -> int:
            try:
                text = self._computable_text(prop, subject, obj)
            except Exception as exc:  # reported to Prolog, which raises it in the query
                text = f"!error:{type(exc).__name__}: {exc}"
            data = text.encode("utf-8")
            return self.lib.PL_unify_chars(out, self.PL_STRING | self.REP_UTF8,
                                           len(data), data)

        return prototype(homekb_py_computable)

    def _node_arg(self, term: int) -> Node | None:
        text = self._text(term, self._core.CVT_ATOM)
        if text is None:
            return None
        return BNode(text[2:]) if text.startswith("_:") else URIRef(text)

    def _computable_text(self, prop: int, subject: int, obj: int) -> str:
        name = self._text(prop, self._core.CVT_ATOM)
        function = self.computables.get(name or "")
        owner = self.owner() if self.owner is not None else None
        if function is None or owner is None:
            return ""
        predicate = URIRef(name)
        s, o = self._node_arg(subject), self._node_arg(obj)
        self.in_callback = True
        try:
            pairs = list(function(owner, s, o))
        finally:
            self.in_callback = False
        term = nquads_term
        return "".join(f"{term(a)} {term(predicate)} {term(b)} .\n" for a, b in pairs)


# ------------------------------------------------------------------- values
_INTEGER_TYPES = {XSD[name] for name in (
    "integer", "int", "long", "short", "byte", "nonNegativeInteger", "positiveInteger",
    "negativeInteger", "nonPositiveInteger", "unsignedLong", "unsignedInt",
    "unsignedShort", "unsignedByte")}
_FLOAT_TYPES = {XSD.double, XSD.float, XSD.decimal}


def _literal_value(lexical: str, datatype: str | None) -> Any:
    if datatype is None:
        return lexical
    dt = URIRef(datatype)
    text = lexical.strip()
    try:
        if dt in _FLOAT_TYPES:
            if dt == XSD.decimal:
                return float(Decimal(text))
            return float({"INF": "inf", "+INF": "inf", "-INF": "-inf"}.get(text, text))
        if dt in _INTEGER_TYPES:
            return int(text)
    except (ValueError, InvalidOperation):
        return lexical
    if dt == XSD.boolean and text in ("true", "false", "1", "0"):
        return text in ("true", "1")
    return lexical


def to_value(node: Node | None) -> Any:
    """The Python value a Prolog answer gives for an RDF term.

    IRIs become their full IRI string, blank nodes ``"_:id"``, numeric literals
    numbers, booleans bools, other literals their text. This is what
    :meth:`PrologMirror.query` returns, so SPARQL answers can be compared with it.

    >>> to_value(Literal("0.5", datatype=XSD.double))
    0.5
    >>> to_value(URIRef("http://knowrob.org/kb/knowrob.owl#Cup67"))
    'http://knowrob.org/kb/knowrob.owl#Cup67'
    """
    if node is None:
        return None
    if isinstance(node, BNode):
        return f"_:{node}"
    if isinstance(node, Literal):
        if node.language:
            return str(node)
        return _literal_value(str(node), None if node.datatype is None else str(node.datatype))
    return str(node)


def _decode(tagged: list[Any], terms: bool) -> Any:
    tag = tagged[0]
    if tag == "i":
        return URIRef(tagged[1]) if terms else tagged[1]
    if tag == "b":
        return BNode(tagged[1]) if terms else f"_:{tagged[1]}"
    if tag == "l":
        lexical, datatype, language = tagged[1], tagged[2], tagged[3]
        if terms:
            return Literal(lexical, lang=language,
                           datatype=None if datatype is None else URIRef(datatype))
        return lexical if language is not None else _literal_value(lexical, datatype)
    if tag == "L":
        return [_decode(item, terms) for item in tagged[1]]
    if tag == "v":
        return None
    return tagged[1]  # "n" number, "s" string, "a" atom, "t" term text


def _binding_term(value: Any) -> Any:
    """A Python value as the Prolog term a query variable is bound to."""
    if isinstance(value, URIRef):
        return str(value)
    if isinstance(value, BNode):
        return f"_:{value}"
    if isinstance(value, Literal):
        lexical = str(value)
        if value.language:
            return _Compound("literal", _Compound("lang", value.language, lexical))
        if value.datatype is not None:
            return _Compound("literal", _Compound("type", str(value.datatype), lexical))
        return _Compound("literal", lexical)
    if isinstance(value, (str, bool, int, float)):
        return value
    if isinstance(value, (list, tuple)):
        return [_binding_term(item) for item in value]
    raise QueryError(f"cannot bind a query variable to {value!r}")


# ------------------------------------------------------------------- the mirror
class PrologMirror:
    """Prolog queries over one KnowledgeBase, through the process's SWI-Prolog engine.

    Creating one is cheap; all mirrors share the one engine, which holds the triples
    of the KB queried last and resynchronises when another KB is queried.

    >>> from homekb.kb.namespaces import KNOWROB
    >>> from rdflib import RDF
    >>> kb = KnowledgeBase(ontology=False)
    >>> _ = kb.tell(KNOWROB.Cup1, RDF.type, KNOWROB.Cup)
    >>> PrologMirror(kb).query("rdf_has(C, rdf:type, knowrob:'Cup')")
    [{'C': 'http://knowrob.org/kb/knowrob.owl#Cup1'}]
    """

    def __init__(self, kb: KnowledgeBase) -> None:
        self.kb = kb
        #: What the last query printed (write/1, format/2 ...).
        self.last_output = ""
        self._writer = _QuadWriter()
        from homekb.kb.directional import register_in_prolog

        register_in_prolog(self)  # directional relations, computed on demand

    @property
    def engine(self) -> _Engine:
        return _Engine.get()

    # ---------------------------------------------------------------- syncing
    def sync(self) -> SyncReport:
        """Bring the Prolog mirror up to date with the KB; say how.

        Lazily derived facts are brought up to date first (``kb.refresh()``, as
        before a SPARQL query), so the mirror sees the same derived graph.
        """
        engine = self.engine
        with engine.lock:
            start = time.perf_counter()
            self.kb.refresh()
            kb, log = self.kb, self.kb.changes
            owner = engine.owner() if engine.owner is not None else None
            backlog = len(log) - engine.cursor
            full = (engine.dirty or owner is not kb or engine.generation != log.generation
                    or backlog < 0)
            if not full and backlog == 0:
                return SyncReport("none", 0, 0.0)
            if (not full and backlog > INCREMENTAL_ALWAYS
                    and backlog > RELOAD_FACTOR * len(kb)):
                full = True
            if not full:
                try:
                    self._apply_incremental(log.since(engine.cursor))
                    mode, count = "incremental", backlog
                except QueryError:
                    full = True
            if full:
                count = self._reload()
                mode = "full"
            engine.owner = weakref.ref(kb)
            engine.cursor = len(log)
            engine.generation = log.generation
            engine.rdf_generation = int(engine.call("homekb_mirror", "mirror_generation",
                                                    [_Out()])[0] or 0)
            engine.dirty = False
            return SyncReport(mode, count, time.perf_counter() - start)

    def _apply_incremental(self, changes: Sequence[Change]) -> None:
        text = self._writer.changes(changes)
        self.engine.call("homekb_mirror", "mirror_apply_text", [_Text(text), _Out()])

    def _reload(self) -> int:
        engine = self.engine
        engine.dirty = True
        handle, name = tempfile.mkstemp(prefix="homekb-mirror-", suffix=".nq")
        count = 0
        try:
            with os.fdopen(handle, "w", encoding="utf-8") as stream:
                for line in self._writer.snapshot(self.kb):
                    stream.write(line)
                    count += 1
            engine.call("homekb_mirror", "mirror_reset", [])
            engine.call("homekb_mirror", "mirror_apply_file", [name, _Out()])
        finally:
            Path(name).unlink(missing_ok=True)
        return count

    # ---------------------------------------------------------------- queries
    def query(self, text: str, limit: int | None = None, *,
              timeout: float | None = DEFAULT_TIMEOUT,
              bindings: Mapping[str, Any] | None = None) -> list[dict[str, Any]]:
        """Run a Prolog query; return one dict per solution, variable name to value.

        IRIs come back as full IRI strings, numbers (and numeric literals such as
        ``literal(type(xsd:double, '0.5'))``) as numbers, other literals and strings
        as strings, lists as lists, other compound terms as their text. Variables
        whose name starts with ``_``, and variables a solution leaves unbound, are
        left out of that solution's dict (as in SWI-Prolog's toplevel and SPARQL's
        JSON results); an unbound variable inside a list comes back as None.

        Parameters
        ----------
        text:
            The query, e.g. ``"rdf_has(knowrob:'Drawer13', knowrob:openingTrajectory, T)"``;
            a final ``.`` and a leading ``?-`` are optional.
        limit:
            At most this many solutions (None: all).
        timeout:
            Seconds before the query is stopped with a :class:`QueryError` (None: no limit).
        bindings:
            Values for variables of the query, passed as Prolog terms (never as text):
            rdflib IRIs and literals, str (an atom), int, float, bool, lists.

        Raises :class:`QueryError` (one line, with line and column for syntax
        errors) when the query cannot be read or raises.
        """
        return [{name: _decode(value, False) for name, value in solution.items()}
                for solution in self._solutions(text, limit, timeout, bindings)]

    def query_terms(self, text: str, limit: int | None = None, *,
                    timeout: float | None = DEFAULT_TIMEOUT,
                    bindings: Mapping[str, Any] | None = None) -> list[dict[str, Any]]:
        """Like :meth:`query`, but resources and literals come back as rdflib terms
        (URIRef, BNode, Literal with its datatype or language)."""
        return [{name: _decode(value, True) for name, value in solution.items()}
                for solution in self._solutions(text, limit, timeout, bindings)]

    def _solutions(self, text: str, limit: int | None, timeout: float | None,
                   bindings: Mapping[str, Any] | None) -> list[dict[str, list[Any]]]:
        if not isinstance(text, str):
            raise QueryError("a Prolog query must be text")
        if limit is not None and (not isinstance(limit, int) or limit < 0):
            raise QueryError(f"limit must be a non-negative integer, not {limit!r}")
        seconds = 0.0 if timeout is None else float(timeout)
        if seconds < 0:
            raise QueryError("timeout must not be negative")
        terms = [_Compound("=", str(name), _binding_term(value))
                 for name, value in (bindings or {}).items()]
        engine = self.engine
        with engine.lock:
            self.sync()
            reply_text = engine.call("homekb_query", "run_query",
                                     [_Text(text), -1 if limit is None else limit, seconds,
                                      terms, _Out()])[0]
            reply = json.loads(reply_text or "{}")
            if reply.get("generation") != engine.rdf_generation:
                engine.dirty = True
        if "error" in reply:
            raise QueryError(reply["error"], source="query", line=reply.get("line"),
                             column=reply.get("column"))
        self.last_output = reply.get("output", "")
        return reply["solutions"]

    # ------------------------------------------------------------- extensions
    def register_computable(self, prop: URIRef | str, function: Computable) -> None:
        """Answer ``rdf_triple(prop, S, O)`` (and the walk from its super-properties) by
        calling ``function(kb, S, O)`` on demand.

        ``S`` and ``O`` are the query's values or None; the function returns
        ``(subject, object)`` pairs of rdflib nodes, and must not query Prolog itself.
        Registrations are process-wide, like the engine; for relations kept up to
        date eagerly, write them into the KB's derived graph instead.
        """
        engine = self.engine
        iri = str(prop)
        with engine.lock:
            engine.computables[iri] = function
            fact = _Compound(":", "knowrob_compat", _Compound("py_computable_property", iri))
            engine.call("system", "retractall", [fact])
            engine.call("system", "assertz", [fact])

    def unregister_computable(self, prop: URIRef | str) -> None:
        """Stop answering ``prop`` through a Python function."""
        engine = self.engine
        iri = str(prop)
        with engine.lock:
            engine.computables.pop(iri, None)
            engine.call("system", "retractall", [
                _Compound(":", "knowrob_compat", _Compound("py_computable_property", iri))])

    def load_module(self, path: str | Path) -> None:
        """Load a Prolog module file and make its exports callable in queries
        (e.g. a file adding ``knowrob_compat:computable_triple/3`` clauses or
        ``storagePlaceFor/2``)."""
        source = Path(path).resolve()
        if not source.is_file():
            raise QueryError("no such file", source=str(source))
        self.engine.call("homekb_query", "import_query_module", [str(source)])

    def counts(self) -> tuple[int, int]:
        """(asserted triples in rdf_db, derived triples), after bringing the mirror up
        to date."""
        engine = self.engine
        with engine.lock:
            self.sync()
            asserted, derived = engine.call("homekb_mirror", "mirror_counts", [_Out(), _Out()])
        return int(asserted or 0), int(derived or 0)


def prolog_query(kb: KnowledgeBase, text: str, limit: int | None = None, *,
                 timeout: float | None = DEFAULT_TIMEOUT,
                 bindings: Mapping[str, Any] | None = None) -> list[dict[str, Any]]:
    """Run a Prolog query on ``kb``; see :meth:`PrologMirror.query`.

    >>> from homekb.kb.namespaces import KNOWROB
    >>> kb = KnowledgeBase(ontology=False)
    >>> _ = kb.tell(KNOWROB.Drawer13, KNOWROB.openingTrajectory, KNOWROB.ArmTrajectory1)
    >>> prolog_query(kb, "rdf_has(knowrob:'Drawer13', knowrob:openingTrajectory, T)")
    [{'T': 'http://knowrob.org/kb/knowrob.owl#ArmTrajectory1'}]
    """
    return PrologMirror(kb).query(text, limit, timeout=timeout, bindings=bindings)
