"""The Earley parser of household requests (``requests.lark``), and the readings of a
sequence of word classes, each part of a request (a step with its ellipses) parsed on
its own.

Earley's cost is mostly in predicting: at the start of a request, and after every
"and", lark predicts every rule a step can begin with, about 2.5 ms on this
project's machine even for a one-word request. Two things cut it, without changing a
reading:

* A request is cut before each step that must begin where it does (:func:`cut`): after
  "and" or "then" the grammar allows only a new step or an item (of a list, an
  ellipsis, a gap), so a word class no item begins with starts a step.
* Each part is parsed from a start rule for the word class it begins with
  (``part_k``, added to the grammar when :func:`parser` builds it), which holds only the clauses
  that can begin with that class: "throw the bottle into the bin" is parsed from the
  rules of ``dispose`` and ``put`` alone.

If any part does not parse so, the whole request is parsed from ``start``, which is also
what says where a request not understood was lost. Readings are kept by the word
classes of the part (:func:`readings`): a part of a shape parsed before is not parsed
again, and neither is a shape that did not parse.

The readings are those of the whole request parsed from ``start`` whenever it has at
most :data:`MAX_READINGS`; beyond that both keep that many, but not always the same
ones (the whole forest is cut in lark's order, the parts' readings in their product's).
"""

from __future__ import annotations

from collections.abc import Iterable
from functools import lru_cache
from importlib import resources
from itertools import chain, islice, product
from typing import TypeVar

from lark import Lark, Token, Tree
from lark.exceptions import LarkError
from lark.grammar import Rule
from lark.lexer import Lexer

#: Readings of one request looked at, at most (an Earley forest can be large).
MAX_READINGS = 24
#: A word class no request has: the rule of a part that has no such alternative.
_NEVER = "NEVER"
T = TypeVar("T")


class _Lexer(Lexer):
    """Hands lark the tokens it is given: (word class, value) pairs."""

    def __init__(self, lexer_conf: object) -> None:
        pass

    def lex(self, data: list[tuple[str, str]]):  # type: ignore[override]
        for kind, value in data:
            yield Token(kind, value)


def _earley(grammar: str, starts: list[str]) -> Lark:
    return Lark(grammar, parser="earley", lexer=_Lexer, ambiguity="explicit", start=starts)


def _grammar() -> str:
    return resources.files("homekb.kb").joinpath("requests.lark").read_text("utf-8")


def first_sets(rules: Iterable[Rule]) -> dict[str, frozenset[str]]:
    """Each rule's FIRST set: the word classes it can begin with (least fixed point)."""
    rules = list(rules)
    nullable: set[str] = set()
    first: dict[str, set[str]] = {rule.origin.name: set() for rule in rules}
    changed = True
    while changed:
        changed = False
        for rule in rules:
            name = rule.origin.name
            found, size, empty = first[name], len(first[name]), True
            for symbol in rule.expansion:
                found |= {symbol.name} if symbol.is_term else first[symbol.name]
                if symbol.is_term or symbol.name not in nullable:
                    empty = False
                    break
            if empty and name not in nullable:
                nullable.add(name)
                changed = True
            changed |= len(found) != size
    return {name: frozenset(found) for name, found in first.items()}


def _alternatives(rules: list[Rule], name: str) -> list[str]:
    """The rules ``name`` stands for, through the inlined rules (``_positive``) of its
    one-symbol alternatives."""
    found: list[str] = []
    for rule in rules:
        if rule.origin.name != name:
            continue
        if len(rule.expansion) != 1:
            raise ValueError(f"requests.lark: each alternative of {name} must be one rule, "
                             "for the part rules of homekb.kb.request_parser")
        (symbol,) = rule.expansion
        if symbol.name.startswith("_"):
            found += _alternatives(rules, symbol.name)
        else:
            found.append(symbol.name)
    return found


@lru_cache(maxsize=1)
def _analysis() -> tuple[str, dict[str, str], frozenset[str]]:
    """The grammar with a start rule per word class a step can begin with, those rules
    by class, and the classes an item can begin with."""
    base = _grammar()
    rules = list(_earley(base, ["start"]).rules)
    first = first_sets(rules)
    clauses, gapped = _alternatives(rules, "clause"), _alternatives(rules, "_gapped")
    lines, starts = [f"%declare {_NEVER}"], {}
    for kind in sorted(first["_step"]):
        k = kind.lower()

        def can(names: list[str], kind: str = kind) -> str:
            return " | ".join(n for n in names if kind in first[n]) or _NEVER

        starts[kind] = f"part_{k}"
        lines += [f"part_{k}: _step_of{{_c_{k}, _g_{k}, _p_{k}}} (THEN ellipsis)*",
                  f"_c_{k}: {can(clauses)}", f"_g_{k}: {can(gapped)}",
                  f"_p_{k}: {can(['put'])}"]
    return base + "\n" + "\n".join(lines) + "\n", starts, first["item"]


@lru_cache(maxsize=1)
def parser() -> Lark:
    """The Earley parser of ``requests.lark`` and its part rules (built once)."""
    grammar, starts, _ = _analysis()
    return _earley(grammar, ["start", *starts.values()])


def cut(tokens: list[tuple[str, str]]) -> list[list[tuple[str, str]]]:
    """The request cut before each step that must begin where it does ("bring me the
    cup and then recycle the can"; not "recycle a bottle and then a can", whose second
    half is an ellipsis), the "and" or "then" between them dropped. A part may hold
    more than one step (a verb's ellipses and gaps), or none ("and, bring": an empty
    part, which does not parse).

    Sound because after "and" or "then" the grammar allows only a step, an item, or
    polite words (which the lexer drops), and no step begins with a word class an item
    can begin with (tests/language/test_request_shapes.py holds both)."""
    item_openers = _analysis()[2]
    parts: list[list[tuple[str, str]]] = [[]]
    for index, token in enumerate(tokens):
        # from index 2: a request that begins with "and" is not cut before its first word
        if index >= 2 and tokens[index - 1][0] in ("AND", "THEN") \
                and token[0] not in item_openers:
            parts[-1].pop()
            parts.append([])
        parts[-1].append(token)
    return parts


def readings(kinds: tuple[str, ...], whole: bool = False) -> list[Tree]:
    """The distinct readings of a part (or, ``whole``, a request) with these word
    classes, at most :data:`MAX_READINGS`: trees whose children are the body's (clauses,
    gaps, ellipses), each token's value its index (see :func:`fill`); the list is the
    cache's own, not to be changed. Raises lark's error when there is none."""
    found = _parsed(kinds, whole)
    if isinstance(found, LarkError):
        raise found
    return found


@lru_cache(maxsize=4096)
def _parsed(kinds: tuple[str, ...], whole: bool) -> list[Tree] | LarkError:
    tokens = [(kind, str(index)) for index, kind in enumerate(kinds)]
    try:
        if whole:
            forest = parser().parse(tokens, start="start")
        else:
            start = _analysis()[1].get(kinds[0]) if kinds else None
            if start is None:
                return LarkError(f"no step begins with {kinds[:1]}")
            forest = parser().parse(tokens, start=start)
    except LarkError as exc:
        return exc
    found: list[Tree] = []
    seen: set[str] = set()
    for tree in _trees(forest):
        body = next(c for c in tree.children if isinstance(c, Tree) and c.data == "body") \
            if whole else tree
        key = repr(body)
        if key not in seen:
            seen.add(key)
            found.append(body)
            if len(found) >= MAX_READINGS:
                break
    return found


def forget_parses() -> None:
    """Forget the shapes parsed so far (the benchmark times each request from scratch)."""
    _parsed.cache_clear()


def fill(tree: Tree, values: list[str]) -> Tree:
    """A reading of :func:`readings` with each token's words in place of its index."""
    return Tree(tree.data, [Token(child.type, values[int(child)]) if isinstance(child, Token)
                            else fill(child, values) for child in tree.children], tree.meta)


def combine(options: list[list[list[T]]]) -> list[list[T]]:
    """The readings of a request from those of its parts (each a list of clauses), at
    most :data:`MAX_READINGS`: one reading per part, joined, the last part's varying
    fastest."""
    return [list(chain.from_iterable(choice))
            for choice in islice(product(*options), MAX_READINGS)]


def _trees(forest: Tree) -> list[Tree]:
    if not any(t.data == "_ambig" for t in forest.iter_subtrees()):
        return [forest]
    return _expand(forest, {})


def _expand(node: Tree | Token, memo: dict[int, list]) -> list:
    """lark's CollapseAmbiguities, but each node keeps only its first
    :data:`MAX_READINGS` alternatives (the same first readings, without enumerating all
    of them), and a subtree the forest shares is expanded once: a long ambiguous request
    took seconds."""
    if isinstance(node, Token):
        return [node]
    if id(node) in memo:
        return memo[id(node)]
    options = [_expand(child, memo) for child in node.children]
    if node.data == "_ambig":
        found = list(islice(chain.from_iterable(options), MAX_READINGS))
    else:
        found = [Tree(node.data, list(children), node.meta)
                 for children in islice(product(*options), MAX_READINGS)]
    memo[id(node)] = found
    return found


__all__ = ["MAX_READINGS", "combine", "cut", "fill", "first_sets", "forget_parses",
           "parser", "readings"]
