"""A reader for the PPDDL subset homekb's domains use, and the grounded model built from it.

The subset (PPDDL 1.0, Younes & Littman 2004, restricted):

- requirements ``:strips``, ``:typing``, ``:negative-preconditions``, ``:equality`` and
  ``:probabilistic-effects``;
- ``:types`` (with ``- parent``), ``:constants``, ``:predicates``, and ``:action`` with
  ``:parameters``, a ``:precondition`` that is a conjunction of literals and equalities,
  and an ``:effect`` built from atoms, ``(not atom)``, ``(and ...)`` and
  ``(probabilistic p1 e1 p2 e2 ...)`` (nested freely; the probabilities of one
  ``probabilistic`` add up to at most 1 and the rest is "nothing happens");
- problems with ``:objects``, an ``:init`` of ground atoms and *probabilistic initial facts*
  ``(probabilistic p1 (and atoms) p2 atom ...)`` (each such block independently picks one
  branch, so the initial state is a distribution over states), and a ``:goal`` that is a
  conjunction of literals.

Anything else (conditional effects, quantifiers, disjunctions, rewards, numeric fluents,
``:metric``, ...) and any malformed input raises :class:`~homekb.kb.errors.InputError`
naming the file, line and column at fault.

:func:`ground` turns a domain and a problem into a :class:`Task`: ground actions over the
fluent atoms (static predicates are evaluated away), each with its outcome distribution,
and the distribution over initial states. States are frozensets of true fluent atoms;
atoms are tuples ``(predicate, arg, ...)``.

Example::

    >>> from homekb.planning.ppddl import parse_domain, parse_problem, ground
    >>> d = parse_domain("(define (domain coin) (:requirements :probabilistic-effects)"
    ...                  " (:predicates (heads)) (:action flip :parameters ()"
    ...                  " :effect (probabilistic 0.5 (heads))))")
    >>> p = parse_problem("(define (problem p) (:domain coin) (:init) (:goal (heads)))", d)
    >>> task = ground(d, p)
    >>> [(o.probability, sorted(o.add)) for o in task.actions[0].outcomes]
    [(0.5, [('heads',)]), (0.5, [])]
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

from homekb.kb.errors import InputError

SUPPORTED_REQUIREMENTS = (":strips", ":typing", ":negative-preconditions", ":equality",
                          ":disjunctive-preconditions", ":probabilistic-effects")
UNSUPPORTED_FORMS = {
    "when": "conditional effects (when)", "forall": "universal quantification (forall)",
    "exists": "existential quantification (exists)",
    "imply": "implication (imply)", "increase": "numeric effects (increase)",
    "decrease": "numeric effects (decrease)", "assign": "numeric effects (assign)",
    "oneof": "non-deterministic effects (oneof; write probabilistic instead)",
}
PROBABILITY_SLACK = 1e-9

Atom = tuple[str, ...]
"""A ground or lifted atom ``(predicate, term, ...)``; lifted terms start with ``?``."""
State = frozenset
"""A state: the frozenset of the fluent atoms that are true in it."""


# ----------------------------------------------------------------------------- s-expressions

@dataclass(frozen=True)
class Token:
    """A symbol or number with the place where it starts."""

    text: str
    line: int
    column: int


@dataclass(frozen=True)
class SList:
    """A parenthesised list with the place of its opening parenthesis."""

    items: tuple[Token | SList, ...]
    line: int
    column: int


Node = Token | SList


class _Reader:
    """Tokenizes and parses one file's text into s-expressions, remembering positions."""

    def __init__(self, text: str, source: str) -> None:
        self.text = text
        self.source = source

    def error(self, message: str, line: int | None = None, column: int | None = None
              ) -> InputError:
        return InputError(message, source=self.source, line=line, column=column)

    def at(self, node: Node, message: str) -> InputError:
        return self.error(message, node.line, node.column)

    def tokens(self) -> Iterator[Token]:
        text, i, line, column = self.text, 0, 1, 1
        n = len(text)
        while i < n:
            ch = text[i]
            if ch == "\n":
                i, line, column = i + 1, line + 1, 1
            elif ch.isspace():
                i, column = i + 1, column + 1
            elif ch == ";":
                while i < n and text[i] != "\n":
                    i += 1
            elif ch in "()":
                yield Token(ch, line, column)
                i, column = i + 1, column + 1
            else:
                start, start_column = i, column
                while i < n and not text[i].isspace() and text[i] not in "();":
                    i, column = i + 1, column + 1
                yield Token(text[start:i].lower(), line, start_column)

    def parse(self) -> SList:
        """The one top-level list of the file."""
        stack: list[tuple[Token, list[Node]]] = []
        top: list[Node] = []
        last = Token("", 1, 1)
        for token in self.tokens():
            last = token
            if token.text == "(":
                stack.append((token, []))
            elif token.text == ")":
                if not stack:
                    raise self.at(token, "unbalanced ')' with no matching '('")
                opener, items = stack.pop()
                node = SList(tuple(items), opener.line, opener.column)
                (stack[-1][1] if stack else top).append(node)
            else:
                (stack[-1][1] if stack else top).append(token)
        if stack:
            opener = stack[-1][0]
            raise self.at(opener, "unbalanced '(': this list is never closed "
                                  f"(file ends at line {last.line})")
        if not top:
            raise self.error("empty file: expected (define ...)", 1, 1)
        if len(top) > 1:
            raise self.at(top[1], "unexpected text after the closing ')' of (define ...)")
        if not isinstance(top[0], SList):
            raise self.at(top[0], f"expected (define ...), found {top[0].text!r}")
        return top[0]


def _head(node: Node) -> str | None:
    if isinstance(node, SList) and node.items and isinstance(node.items[0], Token):
        return node.items[0].text
    return None


# ----------------------------------------------------------------------------- lifted model

@dataclass(frozen=True)
class Literal:
    """An atom or its negation; ``("=", a, b)`` is an equality."""

    atom: Atom
    positive: bool = True

    def __str__(self) -> str:
        text = "(" + " ".join(self.atom) + ")"
        return text if self.positive else f"(not {text})"


@dataclass(frozen=True)
class Disjunction:
    """``(or LITERAL ...)`` in a precondition; only over static predicates (grounding
    evaluates it), such as ``(or (area ?to) (position ?to))``."""

    literals: tuple[Literal, ...]
    line: int = 0
    column: int = 0

    def __str__(self) -> str:
        return "(or " + " ".join(str(lit) for lit in self.literals) + ")"


Condition = Literal | Disjunction


@dataclass(frozen=True)
class Outcome:
    """One way an action can turn out: atoms added and deleted, with its probability."""

    probability: float
    add: tuple[Atom, ...]
    delete: tuple[Atom, ...]

    @property
    def empty(self) -> bool:
        """True when the outcome changes nothing at all."""
        return not self.add and not self.delete


@dataclass(frozen=True)
class Action:
    """A lifted PPDDL action: typed parameters, precondition literals, outcome distribution."""

    name: str
    parameters: tuple[tuple[str, str], ...]
    precondition: tuple[Condition, ...]
    outcomes: tuple[Outcome, ...]
    line: int = 0
    column: int = 0

    @property
    def probabilistic(self) -> bool:
        """True when the action has more than one outcome."""
        return len(self.outcomes) > 1


@dataclass
class Domain:
    """A parsed PPDDL domain."""

    name: str
    requirements: tuple[str, ...]
    types: dict[str, str]
    constants: dict[str, str]
    predicates: dict[str, tuple[str, ...]]
    actions: tuple[Action, ...]
    source: str = "<string>"

    def action(self, name: str) -> Action:
        """The action called ``name``."""
        for action in self.actions:
            if action.name == name:
                return action
        raise KeyError(name)

    def subtypes(self, type_name: str) -> set[str]:
        """``type_name`` and every type below it."""
        result = {type_name}
        changed = True
        while changed:
            changed = False
            for child, parent in self.types.items():
                if parent in result and child not in result:
                    result.add(child)
                    changed = True
        return result

    @property
    def fluent_predicates(self) -> frozenset[str]:
        """Predicates some action changes (the rest are static)."""
        return frozenset(atom[0] for action in self.actions for outcome in action.outcomes
                         for atom in (*outcome.add, *outcome.delete))


@dataclass
class Problem:
    """A parsed PPDDL problem: certain initial atoms plus independent uncertain blocks."""

    name: str
    domain_name: str
    objects: dict[str, str]
    init: frozenset[Atom]
    uncertain_init: tuple[tuple[tuple[float, frozenset[Atom]], ...], ...]
    goal: tuple[Literal, ...]
    source: str = "<string>"

    def initial_distribution(self) -> list[tuple[float, frozenset[Atom]]]:
        """Every possible initial atom set with its probability (product of the blocks)."""
        result: list[tuple[float, frozenset[Atom]]] = [(1.0, self.init)]
        for block in self.uncertain_init:
            result = [(p * q, atoms | branch) for p, atoms in result for q, branch in block
                      if p * q > 0]
        merged: dict[frozenset[Atom], float] = {}
        for p, atoms in result:
            merged[atoms] = merged.get(atoms, 0.0) + p
        return [(p, atoms) for atoms, p in merged.items()]


# ----------------------------------------------------------------------------- parsing

class _DomainParser:
    def __init__(self, reader: _Reader) -> None:
        self.r = reader
        self.types: dict[str, str] = {}
        self.constants: dict[str, str] = {}
        self.predicates: dict[str, tuple[str, ...]] = {}
        self.requirements: list[str] = []
        self.typing = False

    def symbol(self, node: Node, what: str) -> str:
        if not isinstance(node, Token) or node.text in "()":
            raise self.r.at(node, f"expected {what}, found a list")
        return node.text

    def typed_list(self, items: Sequence[Node], what: str, variables: bool
                   ) -> list[tuple[str, str, Node]]:
        """``a b - t c`` as ``[(a, t), (b, t), (c, object)]`` with each name's node."""
        result: list[tuple[str, str, Node]] = []
        pending: list[tuple[str, Node]] = []
        i = 0
        while i < len(items):
            node = items[i]
            name = self.symbol(node, what)
            if name == "-":
                if not pending:
                    raise self.r.at(node, f"'-' without a {what} before it")
                if i + 1 >= len(items):
                    raise self.r.at(node, "'-' without a type after it")
                type_node = items[i + 1]
                if isinstance(type_node, SList):
                    if _head(type_node) == "either":
                        raise self.r.at(type_node, "(either ...) types are not supported")
                    raise self.r.at(type_node, "expected a type name")
                type_name = type_node.text
                if not self.typing:
                    raise self.r.at(node, "typed list needs the :typing requirement")
                if type_name != "object" and type_name not in self.types:
                    raise self.r.at(type_node, f"unknown type {type_name!r}")
                result.extend((n, type_name, at) for n, at in pending)
                pending = []
                i += 2
                continue
            if variables and not name.startswith("?"):
                raise self.r.at(node, f"expected a variable (?name), found {name!r}")
            if not variables and name.startswith("?"):
                raise self.r.at(node, f"expected a name, found the variable {name!r}")
            pending.append((name, node))
            i += 1
        result.extend((n, "object", at) for n, at in pending)
        seen: set[str] = set()
        for name, _, node in result:
            if name in seen:
                raise self.r.at(node, f"{what} {name!r} declared twice")
            seen.add(name)
        return result

    def parse(self, root: SList) -> Domain:
        r = self.r
        items = root.items
        if _head(root) != "define" or len(items) < 2:
            raise r.at(root, "expected (define (domain NAME) ...)")
        header = items[1]
        if _head(header) != "domain" or len(header.items) != 2:
            if _head(header) == "problem":
                raise r.at(header, "this is a problem file, not a domain (expected "
                                   "(domain NAME))")
            raise r.at(header, "expected (domain NAME)")
        name = self.symbol(header.items[1], "a domain name")
        action_nodes: list[SList] = []
        seen_sections: set[str] = set()
        for section in items[2:]:
            key = _head(section)
            if key is None or not key.startswith(":"):
                raise r.at(section, "expected a domain section such as (:predicates ...)")
            assert isinstance(section, SList)
            if key != ":action" and key in seen_sections:
                raise r.at(section, f"section {key} appears twice")
            seen_sections.add(key)
            body = section.items[1:]
            if key == ":requirements":
                self.requirements_section(body)
            elif key == ":types":
                self.types_section(section, body)
            elif key == ":constants":
                for cname, ctype, _ in self.typed_list(body, "constant", variables=False):
                    self.constants[cname] = ctype
            elif key == ":predicates":
                self.predicates_section(body)
            elif key == ":action":
                action_nodes.append(section)
            else:
                raise r.at(section, f"section {key} is not supported by homekb's PPDDL "
                                    "reader (supported: :requirements, :types, :constants, "
                                    ":predicates, :action)")
        actions = [self.action(node) for node in action_nodes]
        names = [a.name for a in actions]
        for action, node in zip(actions, action_nodes, strict=True):
            if names.count(action.name) > 1:
                raise r.at(node, f"action {action.name!r} defined twice")
        return Domain(name, tuple(self.requirements), dict(self.types), dict(self.constants),
                      dict(self.predicates), tuple(actions), r.source)

    def requirements_section(self, body: Sequence[Node]) -> None:
        for node in body:
            req = self.symbol(node, "a requirement")
            if req not in SUPPORTED_REQUIREMENTS:
                raise self.r.at(node, f"requirement {req} is not supported by homekb's PPDDL "
                                      f"reader (supported: {' '.join(SUPPORTED_REQUIREMENTS)})")
            self.requirements.append(req)
        self.typing = ":typing" in self.requirements

    def types_section(self, section: SList, body: Sequence[Node]) -> None:
        if not self.typing:
            raise self.r.at(section, "(:types ...) needs the :typing requirement")
        # declare every name first so that later parents may be referenced
        for node in body:
            text = self.symbol(node, "a type name")
            if text != "-":
                self.types.setdefault(text, "object")
        i = 0
        pending: list[str] = []
        while i < len(body):
            text = self.symbol(body[i], "a type name")
            if text == "-":
                parent = self.symbol(body[i + 1], "a parent type") if i + 1 < len(body) else ""
                if not parent or not pending:
                    raise self.r.at(body[i], "malformed type declaration")
                for child in pending:
                    self.types[child] = parent
                pending = []
                i += 2
                continue
            pending.append(text)
            i += 1
        self.types.pop("object", None)
        for child in self.types:  # reject cycles
            seen, t = {child}, self.types[child]
            while t != "object":
                if t in seen:
                    raise self.r.at(section, f"type {child!r} is its own ancestor")
                seen.add(t)
                t = self.types.get(t, "object")

    def predicates_section(self, body: Sequence[Node]) -> None:
        for node in body:
            if not isinstance(node, SList) or not node.items:
                raise self.r.at(node, "expected a predicate declaration (name ?x ...)")
            pname = self.symbol(node.items[0], "a predicate name")
            if pname in self.predicates:
                raise self.r.at(node, f"predicate {pname!r} declared twice")
            params = self.typed_list(node.items[1:], "parameter", variables=True)
            self.predicates[pname] = tuple(t for _, t, _ in params)

    # -- actions

    def action(self, node: SList) -> Action:
        r = self.r
        items = node.items
        if len(items) < 2:
            raise r.at(node, "expected (:action NAME :parameters (...) ...)")
        name = self.symbol(items[1], "an action name")
        values: dict[str, Node] = {}
        i = 2
        while i < len(items):
            key = self.symbol(items[i], "a keyword such as :parameters")
            if key not in (":parameters", ":precondition", ":effect"):
                raise r.at(items[i], f"unexpected {key!r} in action {name!r} (expected "
                                     ":parameters, :precondition or :effect)")
            if key in values:
                raise r.at(items[i], f"{key} given twice in action {name!r}")
            if i + 1 >= len(items):
                raise r.at(items[i], f"{key} without a value")
            values[key] = items[i + 1]
            i += 2
        parameters: list[tuple[str, str]] = []
        if ":parameters" in values:
            value = values[":parameters"]
            if not isinstance(value, SList):
                raise r.at(value, "expected a parameter list (?x ?y ...)")
            parameters = [(n, t) for n, t, _ in
                          self.typed_list(value.items, "parameter", variables=True)]
        scope = dict(parameters)
        precondition: tuple[Condition, ...] = ()
        if ":precondition" in values:
            precondition = tuple(self.condition(values[":precondition"], scope, ground=False,
                                                allow_or=True))
        effect = values.get(":effect")
        if effect is None:
            raise r.at(node, f"action {name!r} has no :effect")
        outcomes = _merge_outcomes(self.effect(effect, scope))
        return Action(name, tuple(parameters), precondition, tuple(outcomes),
                      node.line, node.column)

    def term(self, node: Node, scope: dict[str, str], ground: bool,
             objects: dict[str, str] | None = None) -> tuple[str, str]:
        text = self.symbol(node, "a term")
        if text.startswith("?"):
            if ground:
                raise self.r.at(node, f"variable {text!r} where a ground term is required")
            if text not in scope:
                raise self.r.at(node, f"unknown variable {text!r} (parameters: "
                                      f"{' '.join(scope) or 'none'})")
            return text, scope[text]
        known = {**self.constants, **(objects or {})}
        if text not in known:
            where = "objects or constants" if objects is not None else "constants"
            raise self.r.at(node, f"unknown object {text!r} (not among the {where})")
        return text, known[text]

    def atom(self, node: SList, scope: dict[str, str], ground: bool,
             objects: dict[str, str] | None = None) -> Atom:
        pname = self.symbol(node.items[0], "a predicate name") if node.items else ""
        if not pname:
            raise self.r.at(node, "empty list where an atom was expected")
        if pname in UNSUPPORTED_FORMS:
            raise self.r.at(node, f"{UNSUPPORTED_FORMS[pname]} is not supported by homekb's "
                                  "PPDDL reader")
        if pname.startswith(":"):
            raise self.r.at(node, f"unexpected keyword {pname!r} where an atom was expected")
        if pname not in self.predicates:
            raise self.r.at(node, f"unknown predicate {pname!r}" + _close(pname,
                                                                         self.predicates))
        terms = [self.term(t, scope, ground, objects) for t in node.items[1:]]
        declared = self.predicates[pname]
        if len(terms) != len(declared):
            raise self.r.at(node, f"predicate {pname!r} takes {len(declared)} argument(s), "
                                  f"given {len(terms)}")
        if self.typing:
            for (text, ttype), want, tnode in zip(terms, declared, node.items[1:], strict=True):
                if not self.compatible(ttype, want):
                    raise self.r.at(tnode, f"{text!r} of type {ttype} does not fit argument "
                                           f"type {want} of {pname!r}")
        return (pname, *(t for t, _ in terms))

    def compatible(self, have: str, want: str) -> bool:
        t = have
        while True:
            if t == want or want == "object":
                return True
            if t == "object":
                return False
            t = self.types.get(t, "object")

    def condition(self, node: Node, scope: dict[str, str], ground: bool,
                  objects: dict[str, str] | None = None, allow_or: bool = False
                  ) -> list[Condition]:
        """A conjunction of literals (and equalities; in preconditions also disjunctions of
        literals) as a flat list."""
        if isinstance(node, Token):
            raise self.r.at(node, f"expected a condition, found {node.text!r}")
        head = _head(node)
        if not node.items:
            return []
        if head == "and":
            return [lit for sub in node.items[1:]
                    for lit in self.condition(sub, scope, ground, objects, allow_or)]
        if head == "or":
            if not allow_or:
                raise self.r.at(node, "disjunction (or) is supported only in action "
                                      "preconditions")
            if ":disjunctive-preconditions" not in self.requirements:
                raise self.r.at(node, "(or ...) needs the :disjunctive-preconditions "
                                      "requirement")
            literals: list[Literal] = []
            for sub in node.items[1:]:
                if _head(sub) in ("and", "or"):
                    raise self.r.at(sub, "only disjunctions of literals are supported")
                for lit in self.condition(sub, scope, ground, objects):
                    assert isinstance(lit, Literal)
                    literals.append(lit)
            return [Disjunction(tuple(literals), node.line, node.column)]
        if head == "not":
            if len(node.items) != 2 or not isinstance(node.items[1], SList):
                raise self.r.at(node, "expected (not ATOM)")
            inner = node.items[1]
            if _head(inner) in ("and", "not", "probabilistic"):
                raise self.r.at(inner, "only (not ATOM) is supported in conditions: negated "
                                       "formulas are outside homekb's PPDDL subset")
            if _head(inner) != "=" and ":negative-preconditions" not in self.requirements \
                    and not ground:
                raise self.r.at(node, "negative preconditions need :negative-preconditions")
            return [Literal(lit.atom, False) for lit in self.condition(inner, scope, ground,
                                                                       objects)
                    if isinstance(lit, Literal)]
        if head == "=":
            if ":equality" not in self.requirements:
                raise self.r.at(node, "(= ...) needs the :equality requirement")
            if len(node.items) != 3:
                raise self.r.at(node, "expected (= TERM TERM)")
            a = self.term(node.items[1], scope, ground, objects)[0]
            b = self.term(node.items[2], scope, ground, objects)[0]
            return [Literal(("=", a, b))]
        if head == "probabilistic":
            raise self.r.at(node, "probabilistic is allowed in effects and :init, not in "
                                  "conditions")
        assert isinstance(node, SList)
        return [Literal(self.atom(node, scope, ground, objects))]

    def effect(self, node: Node, scope: dict[str, str]) -> list[tuple[float, set, set]]:
        """The effect as a list of outcomes ``(probability, adds, deletes)``."""
        if isinstance(node, Token):
            raise self.r.at(node, f"expected an effect, found {node.text!r}")
        head = _head(node)
        if not node.items:
            return [(1.0, set(), set())]
        if head == "and":
            result: list[tuple[float, set, set]] = [(1.0, set(), set())]
            for sub in node.items[1:]:
                parts = self.effect(sub, scope)
                result = [(p * q, a | a2, d | d2) for p, a, d in result for q, a2, d2 in parts]
            return result
        if head == "not":
            if len(node.items) != 2 or not isinstance(node.items[1], SList) or \
                    _head(node.items[1]) in ("and", "not", "probabilistic", "="):
                raise self.r.at(node, "expected (not ATOM) in an effect")
            return [(1.0, set(), {self.atom(node.items[1], scope, ground=False)})]
        if head == "probabilistic":
            if ":probabilistic-effects" not in self.requirements:
                raise self.r.at(node, "probabilistic effects need :probabilistic-effects")
            branches = self.branches(node)
            result = []
            total = 0.0
            for p, sub in branches:
                total += p
                result.extend((p * q, a, d) for q, a, d in self.effect(sub, scope))
            if total < 1.0 - PROBABILITY_SLACK:
                result.append((1.0 - total, set(), set()))
            return result
        if head == "=":
            raise self.r.at(node, "equality cannot be an effect")
        assert isinstance(node, SList)
        return [(1.0, {self.atom(node, scope, ground=False)}, set())]

    def branches(self, node: SList) -> list[tuple[float, Node]]:
        """The (probability, body) pairs of a ``(probabilistic ...)``, checked."""
        items = node.items[1:]
        if not items or len(items) % 2:
            raise self.r.at(node, "expected (probabilistic P1 E1 P2 E2 ...) with a "
                                  "probability before each branch")
        result: list[tuple[float, Node]] = []
        total = 0.0
        for pnode, body in zip(items[::2], items[1::2], strict=True):
            if not isinstance(pnode, Token):
                raise self.r.at(pnode, "expected a probability (a number), found a list")
            p = _number(pnode.text)
            if p is None:
                raise self.r.at(pnode, f"expected a probability, found {pnode.text!r}")
            if p < 0 or p > 1:
                raise self.r.at(pnode, f"probability {pnode.text} is outside [0, 1]")
            total += p
            result.append((p, body))
        if total > 1.0 + PROBABILITY_SLACK:
            raise self.r.at(node, f"probabilities add up to {total:g}, more than 1")
        return result


def _number(text: str) -> float | None:
    try:
        if "/" in text:
            return float(Fraction(text))
        value = float(text)
    except (ValueError, ZeroDivisionError):
        return None
    return value if math.isfinite(value) else None


def _close(name: str, known: Iterable[str]) -> str:
    import difflib

    matches = difflib.get_close_matches(name, list(known), n=3)
    return f" (did you mean: {', '.join(matches)}?)" if matches else ""


def _merge_outcomes(raw: list[tuple[float, set, set]]) -> list[Outcome]:
    """Merge outcomes with the same effects; drop those of probability 0; stable order."""
    merged: dict[tuple[tuple[Atom, ...], tuple[Atom, ...]], float] = {}
    for p, add, delete in raw:
        if p <= 0:
            continue
        key = (tuple(sorted(add)), tuple(sorted(delete)))
        merged[key] = merged.get(key, 0.0) + p
    return [Outcome(round(p, 12), add, delete) for (add, delete), p in merged.items()]


def parse_domain(text: str, source: str = "<domain>") -> Domain:
    """Parse PPDDL domain text; ``source`` names it in error messages."""
    reader = _Reader(text, source)
    return _DomainParser(reader).parse(reader.parse())


def parse_problem(text: str, domain: Domain, source: str = "<problem>") -> Problem:
    """Parse PPDDL problem text for ``domain``; ``source`` names it in error messages."""
    reader = _Reader(text, source)
    root = reader.parse()
    parser = _DomainParser(reader)
    parser.types = dict(domain.types)
    parser.constants = dict(domain.constants)
    parser.predicates = dict(domain.predicates)
    parser.requirements = list(domain.requirements)
    parser.typing = ":typing" in domain.requirements
    items = root.items
    if _head(root) != "define" or len(items) < 2:
        raise reader.at(root, "expected (define (problem NAME) ...)")
    header = items[1]
    if _head(header) != "problem" or len(header.items) != 2:
        if _head(header) == "domain":
            raise reader.at(header, "this is a domain file, not a problem (expected "
                                    "(problem NAME))")
        raise reader.at(header, "expected (problem NAME)")
    name = parser.symbol(header.items[1], "a problem name")
    domain_name = ""
    objects: dict[str, str] = {}
    init_node: SList | None = None
    goal_node: SList | None = None
    seen: set[str] = set()
    for section in items[2:]:
        key = _head(section)
        if key is None or not key.startswith(":"):
            raise reader.at(section, "expected a problem section such as (:init ...)")
        assert isinstance(section, SList)
        if key in seen:
            raise reader.at(section, f"section {key} appears twice")
        seen.add(key)
        body = section.items[1:]
        if key == ":domain":
            if len(body) != 1:
                raise reader.at(section, "expected (:domain NAME)")
            domain_name = parser.symbol(body[0], "a domain name")
            if domain_name != domain.name:
                raise reader.at(body[0], f"problem is for domain {domain_name!r}, but the "
                                         f"domain is {domain.name!r}")
        elif key == ":requirements":
            parser.requirements_section(body)
            parser.requirements = sorted(set(parser.requirements) | set(domain.requirements))
            parser.typing = ":typing" in parser.requirements
        elif key == ":objects":
            for oname, otype, onode in parser.typed_list(body, "object", variables=False):
                if oname in domain.constants:
                    raise reader.at(onode, f"object {oname!r} is already a domain constant")
                if otype != "object" and otype not in domain.types:
                    raise reader.at(onode, f"unknown type {otype!r}")
                objects[oname] = otype
        elif key == ":init":
            init_node = section
        elif key == ":goal":
            if len(body) != 1:
                raise reader.at(section, "expected (:goal CONDITION)")
            goal_node = body[0] if isinstance(body[0], SList) else None
            if goal_node is None:
                raise reader.at(body[0], "expected a goal condition")
        else:
            raise reader.at(section, f"section {key} is not supported by homekb's PPDDL "
                                     "reader (supported: :domain, :requirements, :objects, "
                                     ":init, :goal)")
    if not domain_name:
        raise reader.at(root, "problem has no (:domain NAME)")
    if goal_node is None:
        raise reader.at(root, "problem has no (:goal ...)")
    init: set[Atom] = set()
    uncertain: list[tuple[tuple[float, frozenset[Atom]], ...]] = []
    for node in (init_node.items[1:] if init_node else ()):
        if not isinstance(node, SList):
            raise reader.at(node, f"expected an initial fact, found {node.text!r}")
        head = _head(node)
        if head == "probabilistic":
            block = []
            total = 0.0
            for p, body in parser.branches(node):
                atoms = frozenset(_init_atoms(parser, reader, body, objects))
                block.append((p, atoms))
                total += p
            if total < 1.0 - PROBABILITY_SLACK:
                block.append((1.0 - total, frozenset()))
            uncertain.append(tuple((p, a) for p, a in block if p > 0))
        elif head in ("not", "and"):
            raise reader.at(node, f"({head} ...) is not allowed in :init: list the true "
                                  "atoms (everything else is false)")
        elif head == "=":
            raise reader.at(node, "numeric or equality facts are not supported in :init")
        else:
            init.add(parser.atom(node, {}, ground=True, objects=objects))
    goal = tuple(parser.condition(goal_node, {}, ground=True, objects=objects))
    return Problem(name, domain_name, objects, frozenset(init), tuple(uncertain), goal,
                   reader.source)


def _init_atoms(parser: _DomainParser, reader: _Reader, node: Node,
                objects: dict[str, str]) -> list[Atom]:
    if not isinstance(node, SList):
        raise reader.at(node, f"expected an atom or (and ATOMS), found {node.text!r}")
    head = _head(node)
    if head == "and":
        return [a for sub in node.items[1:] for a in _init_atoms(parser, reader, sub, objects)]
    if head in ("not", "probabilistic", "="):
        raise reader.at(node, f"({head} ...) is not supported inside a probabilistic "
                              "initial fact (use atoms or (and atoms))")
    return [parser.atom(node, {}, ground=True, objects=objects)]


def read_domain(path: str | Path) -> Domain:
    """Read a PPDDL domain file (errors name the file, line and column)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read domain file: {exc}", source=str(path)) from exc
    return parse_domain(text, str(path))


def read_problem(path: str | Path, domain: Domain) -> Problem:
    """Read a PPDDL problem file for ``domain``."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read problem file: {exc}", source=str(path)) from exc
    return parse_problem(text, domain, str(path))


# ----------------------------------------------------------------------------- ground model

@dataclass(frozen=True)
class GroundOutcome:
    """One outcome of a ground action."""

    probability: float
    add: frozenset[Atom]
    delete: frozenset[Atom]

    @property
    def empty(self) -> bool:
        """True when the outcome changes nothing."""
        return not self.add and not self.delete

    def apply(self, state: frozenset[Atom]) -> frozenset[Atom]:
        """The successor state (deletes first, then adds, as in PDDL)."""
        return (state - self.delete) | self.add


@dataclass(frozen=True)
class GroundAction:
    """A ground action over the fluent atoms; static preconditions are already checked."""

    name: str
    args: tuple[str, ...]
    pre_pos: frozenset[Atom]
    pre_neg: frozenset[Atom]
    outcomes: tuple[GroundOutcome, ...]

    def applicable(self, state: frozenset[Atom]) -> bool:
        """Whether the precondition holds in ``state``."""
        return self.pre_pos <= state and not (self.pre_neg & state)

    @property
    def key(self) -> tuple[str, ...]:
        """``(name, arg, ...)``: how plans name this action."""
        return (self.name, *self.args)

    def __str__(self) -> str:
        return "(" + " ".join(self.key) + ")"


@dataclass
class Task:
    """A grounded PPDDL problem: ground actions, initial distribution, goal literals."""

    domain: Domain
    problem: Problem
    static: frozenset[Atom]
    actions: tuple[GroundAction, ...]
    initial_states: tuple[tuple[float, frozenset[Atom]], ...]
    goal_pos: frozenset[Atom]
    goal_neg: frozenset[Atom]
    goal_possible: bool = True
    by_key: dict[tuple[str, ...], GroundAction] = field(default_factory=dict)

    def is_goal(self, state: frozenset[Atom]) -> bool:
        """Whether ``state`` satisfies the goal."""
        return self.goal_possible and self.goal_pos <= state and not (self.goal_neg & state)

    def applicable(self, state: frozenset[Atom]) -> list[GroundAction]:
        """Every ground action applicable in ``state`` (a linear scan)."""
        return [a for a in self.actions if a.applicable(state)]

    def action(self, name: str, *args: str) -> GroundAction:
        """The ground action ``name(args)``."""
        return self.by_key[(name, *args)]


def _substitute(atom: Atom, binding: dict[str, str]) -> Atom:
    return (atom[0], *(binding.get(t, t) for t in atom[1:]))


def ground(domain: Domain, problem: Problem) -> Task:
    """Ground ``problem``: every action instance whose static precondition holds."""
    fluent = domain.fluent_predicates
    objects = {**domain.constants, **problem.objects}
    by_type: dict[str, list[str]] = {}

    def candidates(type_name: str) -> list[str]:
        if type_name not in by_type:
            allowed = domain.subtypes(type_name)
            by_type[type_name] = sorted(o for o, t in objects.items()
                                        if type_name == "object" or t in allowed)
        return by_type[type_name]

    distribution = problem.initial_distribution()
    static = frozenset(a for a in problem.init if a[0] not in fluent)
    for _, atoms in distribution:
        if any(a[0] not in fluent for a in atoms - problem.init):
            # uncertain static facts would make grounding depend on the state: treat
            # such predicates as fluents by failing loudly instead of silently
            bad = sorted(a for a in atoms - problem.init if a[0] not in fluent)[0]
            raise InputError(f"probabilistic initial fact ({' '.join(bad)}) uses predicate "
                             f"{bad[0]!r}, which no action changes; uncertain facts must be "
                             "about fluent predicates", source=problem.source)
    actions: list[GroundAction] = []
    for action in domain.actions:
        params = [name for name, _ in action.parameters]

        def is_static(cond: Condition) -> bool:
            lits = cond.literals if isinstance(cond, Disjunction) else (cond,)
            return all(lit.atom[0] == "=" or lit.atom[0] not in fluent for lit in lits)

        static_conds = [c for c in action.precondition if is_static(c)]
        fluent_lits = [c for c in action.precondition if not is_static(c)]
        for cond in fluent_lits:
            if isinstance(cond, Disjunction):
                raise InputError(f"action {action.name!r}: {cond} mentions a predicate that "
                                 "actions change; homekb's PPDDL subset allows (or ...) only "
                                 "over static predicates", source=domain.source,
                                 line=cond.line, column=cond.column)

        def static_ok(cond: Condition, binding: dict[str, str]) -> bool:
            if isinstance(cond, Disjunction):
                return any(static_ok(lit, binding) for lit in cond.literals)
            atom = _substitute(cond.atom, binding)
            holds = atom[1] == atom[2] if atom[0] == "=" else atom in static
            return holds == cond.positive

        # check each static condition as soon as its last variable is bound
        checks: list[list[Condition]] = [[] for _ in range(len(params) + 1)]
        for cond in static_conds:
            lits = cond.literals if isinstance(cond, Disjunction) else (cond,)
            positions = [params.index(t) + 1 for lit in lits for t in lit.atom[1:]
                         if t.startswith("?")]
            checks[max(positions, default=0)].append(cond)
        if not all(static_ok(lit, {}) for lit in checks[0]):
            continue
        domains_of = [candidates(t) for _, t in action.parameters]

        def extend(i: int, binding: dict[str, str],
                   action: Action = action, params: list[str] = params,
                   checks: list[list[Condition]] = checks,
                   domains_of: list[list[str]] = domains_of) -> Iterator[dict[str, str]]:
            if i == len(params):
                yield dict(binding)
                return
            for obj in domains_of[i]:
                binding[params[i]] = obj
                if all(static_ok(lit, binding) for lit in checks[i + 1]):
                    yield from extend(i + 1, binding)
                del binding[params[i]]

        for binding in extend(0, {}):
            pre_pos = frozenset(_substitute(lit.atom, binding) for lit in fluent_lits
                                if isinstance(lit, Literal) and lit.positive)
            pre_neg = frozenset(_substitute(lit.atom, binding) for lit in fluent_lits
                                if isinstance(lit, Literal) and not lit.positive)
            if pre_pos & pre_neg:
                continue
            outcomes = tuple(GroundOutcome(o.probability,
                                           frozenset(_substitute(a, binding) for a in o.add),
                                           frozenset(_substitute(a, binding) for a in o.delete))
                             for o in action.outcomes)
            actions.append(GroundAction(action.name, tuple(binding[p] for p in params),
                                        pre_pos, pre_neg, outcomes))
    goal_pos = frozenset(lit.atom for lit in problem.goal if lit.positive and lit.atom[0] != "=")
    goal_neg = frozenset(lit.atom for lit in problem.goal
                         if not lit.positive and lit.atom[0] != "=")
    possible = all((lit.atom[1] == lit.atom[2]) == lit.positive
                   for lit in problem.goal if lit.atom[0] == "=")
    possible = possible and all(a in static for a in goal_pos if a[0] not in fluent) and \
        not any(a in static for a in goal_neg if a[0] not in fluent)
    goal_pos = frozenset(a for a in goal_pos if a[0] in fluent)
    goal_neg = frozenset(a for a in goal_neg if a[0] in fluent)
    initial = tuple((p, frozenset(a for a in atoms if a[0] in fluent))
                    for p, atoms in distribution)
    task = Task(domain, problem, static, tuple(actions), initial, goal_pos, goal_neg, possible)
    task.by_key = {a.key: a for a in actions}
    return task


def relaxed_goal_reachable(task: Task, true_atoms: frozenset[Atom]) -> bool:
    """Whether the goal's positive atoms are reachable ignoring deletes and negative
    preconditions (an over-approximation: False proves a dead end)."""
    if not task.goal_possible:
        return False
    reached = set(true_atoms)
    remaining = [a for a in task.actions]
    changed = True
    while changed:
        if task.goal_pos <= reached:
            return True
        changed = False
        still = []
        for action in remaining:
            if action.pre_pos <= reached:
                for outcome in action.outcomes:
                    if not outcome.add <= reached:
                        reached |= outcome.add
                        changed = True
            else:
                still.append(action)
        remaining = still
    return task.goal_pos <= reached
