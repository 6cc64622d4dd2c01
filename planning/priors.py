"""Where is it likely to be? Search priors over the landmarks of a home.

The formulas are MISSION.md sections 3 and 4 (named below as the papers name them).

**isOn prior** ``P_on(T|L)``, per landmark class, from three sources:

* co-occurrence counts from ProcTHOR (``planning/data/procthor_priors.json``, built
  by :mod:`homekb.planning.priors_build` from ``../shared/data/procthor``), Lidstone
  smoothed: ``P(O|L) = (N(O and L) + v) / (N(O) + v d)``, ``v = 0.5``, ``d`` the
  number of ProcTHOR receptacle types (so it sums to one over them). A landmark class
  without counts of its own borrows the mean of its nearest relatives that have them
  (descendants, then ancestors, then siblings under a specific parent; a kitchen table
  borrows the dining table's); with none, it gets the smoothing floor ``v / (N(O) + v d)``;
* the ontology's storage places (:func:`homekb.kb.storage.storage_classes_for`): each
  storage class of T gets ``1 / (number of storage classes)``;
* mixed as ``(1 - w) P_co + w P_storage`` with ``w = STORAGE_WEIGHT`` (0.5) when T has
  both, ``w = 1`` with storage only, ``w = 0`` with counts only;
* times the object-to-room factor from ProcTHOR's placement annotations (0/1/2 per
  kitchen, living room, bedroom, bathroom), Lidstone smoothed the same way and scaled
  to average 1 over the four room types; 1 in rooms of other kinds.

Priors **scale with instance counts**: a class's prior is shared by its instances in
the home, ``P_on(T|l) = P_on(T|class(l)) / n(class(l))``.

**Spatial decay** ``SDF(d) = 1 (d <= 1 m); 1 - ((d - 1)/(3 - 1))^2 (1 < d <= 3 m); 0``.

**Environment-specific prior** (section 4)::

    P_env(T|L) = eta (P_on(T|L) + lambda sum_{L' != L} P_near(T|L') SDF(L, L')),  lambda = 0.5

with ``d(L, L')`` between footprint centres. ``P_near(T|L')`` is a class-level isNear
table when one is given (the paper's, in the tests); otherwise section 3's
construction, where a landmark's nearness prior comes from its neighbours' isOn
priors, so ``P_near(T|L') = P_on(T|L')``. By default only landmarks in the same room
count (section 3: a remote behind a wall is not near the sofa); ``eta`` normalises
over the home's landmarks.

**Task-driven prior** (section 3) for an object outside the dictionary (no counts):
each purpose p in {Entertainment, Work, Hygiene, Consumable, Essentials} has a fuzzy
membership LOW / MEDIUM / HIGH, annotated on the ontology's classes
(``homekb:purpose*``, inherited from the nearest annotated superclass; a phrase the
ontology does not know takes those of the classes it grounds to, else
``homekb:EverydayObject``'s). The similarity of two memberships is
:data:`SIMILARITY` (equal: HIGH, one step apart: MEDIUM, LOW vs HIGH: LOW). In room R
with purposes ``p*`` (``homekb:roomPurpose``; all five when unknown) the similarity
of T and a dictionary object D is the lowest over ``p*``; ``D*`` are the most
similar dictionary objects, weighted by that similarity's value ``a`` (centroids of
three equal fuzzy sets on [0, 1]: 1/6, 1/2, 5/6)::

    P_tdp(T|L) = c sum_{D in D*_R} a_{D,R} P_csp(D|L) / |D*_R|,   P_csp = the environment prior

normalised over the home; then mixed with T's storage places like ``P_co`` above. The
division by ``|D*_R|`` is homekb's: the paper's dictionary has six objects, so ``D*`` is
small everywhere; with ProcTHOR's 43 classes one room's ``D*`` may hold 6 objects and
another's 29, and a plain sum would rank rooms by how many objects are similar, not by
where similar objects are.

>>> from homekb.kb.maps import open_kb
>>> from homekb.kb.namespaces import KNOWROB
>>> model = PriorModel(open_kb(["demo"]))
>>> prior = model.prior("remote control")
>>> max(prior.landmarks, key=lambda l: prior.value(l)) == KNOWROB.CoffeeTable112
True
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np
from rdflib import RDFS, Literal, URIRef

from homekb.kb.computables import subclasses
from homekb.kb.fit import may_lie_down, typical_size
from homekb.kb.namespaces import HOMEKB, KNOWROB, local_name, short
from homekb.kb.scene_graph import EnvironmentGraph, environment_graph, scene_graph
from homekb.kb.store import KnowledgeBase

DATA_FILE = Path(__file__).resolve().parent / "data" / "procthor_priors.json"

LAMBDA = 0.5
D_MIN, D_MAX = 1.0, 3.0
LIDSTONE_V = 0.5
STORAGE_WEIGHT = 0.5

PURPOSES = ("Entertainment", "Work", "Hygiene", "Consumable", "Essentials")
LOW, MEDIUM, HIGH = "LOW", "MEDIUM", "HIGH"
LEVELS = (LOW, MEDIUM, HIGH)
#: The value of a fuzzy level: the centroid of its third of [0, 1].
LEVEL_VALUE = {LOW: 1 / 6, MEDIUM: 1 / 2, HIGH: 5 / 6}
#: Section 3's similarity of two memberships: equal HIGH, one step apart MEDIUM,
#: LOW against HIGH LOW.
SIMILARITY = {(a, b): LEVELS[2 - abs(LEVELS.index(a) - LEVELS.index(b))]
              for a in LEVELS for b in LEVELS}

_PURPOSE_PROPERTY = {p: HOMEKB[f"purpose{p}"] for p in PURPOSES}

#: Parents too general to borrow co-occurrence counts from their other children.
_GENERIC = (HOMEKB.Furnishing, KNOWROB.FurniturePiece, KNOWROB.HumanScaleObject,
            KNOWROB["Box-Container"], KNOWROB.StorageConstruct, KNOWROB.ContainerArtifact,
            KNOWROB.ElectricalHouseholdAppliance, KNOWROB.HouseholdAppliance,
            KNOWROB["Object-SupportingFurniture"], KNOWROB["Person-SupportingFurniture"],
            KNOWROB.StorageConstructInABuilding, HOMEKB.EverydayObject)


# ----------------------------------------------------------------- formulas
def sdf(distance: float | np.ndarray, d_min: float = D_MIN, d_max: float = D_MAX
        ) -> float | np.ndarray:
    """The spatial decay function of section 3.

    >>> sdf(0.5), sdf(2.0), sdf(3.5)
    (1.0, 0.75, 0.0)
    """
    d = np.asarray(distance, dtype=float)
    value = np.where(d <= d_min, 1.0,
                     np.where(d <= d_max, 1.0 - ((d - d_min) / (d_max - d_min)) ** 2, 0.0))
    return float(value) if value.ndim == 0 else value


def lidstone(n_together: float, n_object: float, classes: int, v: float = LIDSTONE_V) -> float:
    """Lidstone-smoothed co-occurrence ``(N(O and L) + v) / (N(O) + v d)``.

    >>> round(lidstone(22, 134, 26), 4)
    0.1531
    """
    return (n_together + v) / (n_object + v * classes)


def similarity(a: str, b: str) -> str:
    """Section 3's fuzzy similarity of two membership levels (see :data:`SIMILARITY`)."""
    return SIMILARITY[(a.upper(), b.upper())]


def environment_prior(p_on: np.ndarray, p_near: np.ndarray, distances: np.ndarray,
                      lam: float = LAMBDA, mask: np.ndarray | None = None,
                      normalise: bool = True) -> np.ndarray:
    """``P_env(T|L) = eta (P_on(T|L) + lambda sum_{L' != L} P_near(T|L') SDF(d(L, L')))``.

    ``distances`` is the landmarks' (n, n) distance matrix; ``mask`` (n, n) says which
    pairs may count (same room). Without ``normalise`` the bracket is returned (eta = 1).
    """
    weights = sdf(np.asarray(distances, dtype=float))
    weights = np.array(weights, dtype=float)
    np.fill_diagonal(weights, 0.0)
    if mask is not None:
        weights = weights * mask
    score = np.asarray(p_on, dtype=float) + lam * weights @ np.asarray(p_near, dtype=float)
    if not normalise:
        return score
    total = float(score.sum())
    return score / total if total > 0 else np.full(len(score), 1.0 / max(len(score), 1))


# --------------------------------------------------------------------- data
@dataclass
class PriorData:
    """The ProcTHOR counts and room scores (see :mod:`homekb.planning.priors_build`)."""

    counts: dict[URIRef, dict[URIRef, int]]
    totals: dict[URIRef, int]
    classes: int
    room_scores: dict[URIRef, dict[URIRef, float]]
    rooms: list[URIRef]
    v: float = LIDSTONE_V

    @classmethod
    def load(cls, path: str | Path = DATA_FILE) -> PriorData:
        """Read the generated data file."""
        data = _read_json(str(path))
        return cls(
            counts={URIRef(o): {URIRef(c): int(n) for c, n in row.items()}
                    for o, row in data["counts"].items()},
            totals={URIRef(o): int(n) for o, n in data["totals"].items()},
            classes=int(data["receptacle_types"]),
            room_scores={URIRef(o): {URIRef(r): float(s) for r, s in row.items()}
                         for o, row in data["room_scores"].items()},
            rooms=sorted({URIRef(r) for r in data["rooms"].values()}, key=str))

    @property
    def columns(self) -> set[URIRef]:
        """The landmark classes with co-occurrence counts."""
        return {c for row in self.counts.values() for c in row}

    def known(self, obj: URIRef) -> bool:
        """Whether the object class has co-occurrence counts (is in the dictionary)."""
        return self.totals.get(obj, 0) > 0

    def co_occurrence(self, obj: URIRef, landmark: URIRef) -> float:
        """Lidstone-smoothed ``P(obj | landmark class)``."""
        return lidstone(self.counts.get(obj, {}).get(landmark, 0), self.totals.get(obj, 0),
                        self.classes, self.v)

    def floor(self, obj: URIRef) -> float:
        """The smoothed value of a landmark class the data never saw with ``obj``."""
        return lidstone(0, self.totals.get(obj, 0), self.classes, self.v)


@lru_cache(maxsize=4)
def _read_json(path: str) -> dict:
    return json.loads(Path(path).read_text(encoding="utf-8"))


@lru_cache(maxsize=1)
def default_data() -> PriorData:
    """The shipped ProcTHOR priors."""
    return PriorData.load(DATA_FILE)


# ------------------------------------------------------------------ targets
@dataclass
class Target:
    """What is searched for: the phrase, the class it means, and what is known of it."""

    text: str
    cls: URIRef | None
    confidence: float
    grounding: str
    known: bool
    memberships: dict[str, str]
    membership_source: URIRef | None
    storage: list[tuple[URIRef, URIRef]]
    size: tuple[float, float, float] | None
    may_lie: bool
    instance: URIRef | None = None
    data_cls: URIRef | None = None  # the class whose counts it uses: its own or a superclass

    @property
    def key(self) -> str:
        """A stable key for caches: the instance, else the class, else the phrase."""
        return str(self.instance or self.cls or self.text)

    def name(self) -> str:
        """A short readable name."""
        if self.instance is not None:
            return local_name(str(self.instance))
        return self.text

    def to_dict(self) -> dict:
        return {"text": self.text, "class": None if self.cls is None else str(self.cls),
                "instance": None if self.instance is None else str(self.instance),
                "confidence": round(self.confidence, 4), "grounding": self.grounding,
                "known": self.known, "memberships": self.memberships,
                "data_class": None if self.data_cls is None else str(self.data_cls),
                "storage": [{"place": str(p), "because": str(r)} for p, r in self.storage],
                "size": None if self.size is None else list(self.size),
                "may_lie_down": self.may_lie}


def memberships_of(kb: KnowledgeBase, cls: URIRef | None) -> tuple[dict[str, str], URIRef | None]:
    """The five purpose memberships of ``cls``, each from the nearest annotated class
    (breadth first up ``rdfs:subClassOf``), defaulting to ``homekb:EverydayObject``'s;
    and the class the first one came from."""
    found: dict[str, str] = {}
    source = None
    frontier = [cls] if cls is not None else []
    seen = set(frontier)
    while frontier and len(found) < len(PURPOSES):
        nxt = []
        for current in frontier:
            for purpose, prop in _PURPOSE_PROPERTY.items():
                if purpose in found:
                    continue
                value = kb.value(current, prop)
                if isinstance(value, Literal) and str(value).upper() in LEVELS:
                    found[purpose] = str(value).upper()
                    source = source or current
            for parent in kb.dataset.objects(current, RDFS.subClassOf):
                if isinstance(parent, URIRef) and parent not in seen:
                    seen.add(parent)
                    nxt.append(parent)
        frontier = nxt
    if len(found) < len(PURPOSES):
        for purpose, prop in _PURPOSE_PROPERTY.items():
            value = kb.value(HOMEKB.EverydayObject, prop)
            found.setdefault(purpose, str(value).upper() if value is not None else LOW)
    return {p: found[p] for p in PURPOSES}, source


def room_purposes(kb: KnowledgeBase, room_cls: URIRef | None) -> tuple[str, ...]:
    """The purposes a room class is most associated with (``homekb:roomPurpose``, from the
    nearest annotated class); all five when unknown."""
    frontier = [room_cls] if room_cls is not None else []
    seen = set(frontier)
    while frontier:
        values = sorted({str(v) for c in frontier for v in
                         kb.dataset.objects(c, HOMEKB.roomPurpose) if str(v) in PURPOSES})
        if values:
            return tuple(p for p in PURPOSES if p in values)
        nxt = []
        for current in frontier:
            for parent in kb.dataset.objects(current, RDFS.subClassOf):
                if isinstance(parent, URIRef) and parent not in seen:
                    seen.add(parent)
                    nxt.append(parent)
        frontier = nxt
    return PURPOSES


STORAGE_PAIRS_SPARQL = """
SELECT DISTINCT ?placeClass ?reason WHERE {
  ?placeClass rdfs:subClassOf ?restriction .
  ?restriction owl:onProperty knowrob:typePrimaryFunction-StoragePlaceFor ;
               owl:someValuesFrom ?filler .
  ?filler (owl:unionOf/rdf:rest*/rdf:first)? ?reason .
  FILTER(isIRI(?reason)) FILTER(isIRI(?placeClass))
}
"""


class ClassKnowledge:
    """What the ontology says about object classes, computed once per KB ontology:
    storage classes (the storage rule of :mod:`homekb.kb.storage`, all pairs in one
    SPARQL query), purpose memberships, typical sizes and whether they may lie down."""

    def __init__(self, kb: KnowledgeBase) -> None:
        from homekb.kb import sparql

        self.kb = kb
        self.pairs = sorted({(row.placeClass, row.reason)
                             for row in sparql.select(kb, STORAGE_PAIRS_SPARQL)},
                            key=lambda pair: (str(pair[0]), str(pair[1])))
        self._storage: dict[URIRef, list[tuple[URIRef, URIRef]]] = {}
        self._members: dict[URIRef | None, tuple[dict[str, str], URIRef | None]] = {}
        self._size: dict[URIRef, tuple[float, float, float] | None] = {}
        self._lying: dict[URIRef, bool] = {}

    @classmethod
    def of(cls, kb: KnowledgeBase) -> ClassKnowledge:
        """The KB's instance, rebuilt when its ontology changed."""
        size = len(kb.ontology)
        cached = getattr(kb, "_class_knowledge", None)
        if cached is None or cached[0] != size:
            cached = (size, cls(kb))
            kb._class_knowledge = cached  # type: ignore[attr-defined]
        return cached[1]

    def storage(self, obj: URIRef) -> list[tuple[URIRef, URIRef]]:
        """(storage place class, reason) for an object class, as
        :func:`homekb.kb.storage.storage_classes_for` gives them."""
        if obj not in self._storage:
            above = _ancestors_or_self(self.kb, obj)
            self._storage[obj] = [(p, r) for p, r in self.pairs if r in above]
        return self._storage[obj]

    def memberships(self, obj: URIRef | None) -> tuple[dict[str, str], URIRef | None]:
        """:func:`memberships_of`, cached."""
        if obj not in self._members:
            self._members[obj] = memberships_of(self.kb, obj)
        return self._members[obj]

    def size(self, obj: URIRef) -> tuple[float, float, float] | None:
        """The class's typical size (depth, width, height), inherited."""
        if obj not in self._size:
            self._size[obj] = typical_size(self.kb, obj)
        return self._size[obj]

    def may_lie(self, obj: URIRef) -> bool:
        """Whether the class's objects may be stored lying on a side."""
        if obj not in self._lying:
            self._lying[obj] = may_lie_down(self.kb, obj)
        return self._lying[obj]


def make_target(kb: KnowledgeBase, what: str | URIRef, data: PriorData | None = None
                ) -> Target:
    """The :class:`Target` for a phrase ("tennis ball"), a class or a map individual.

    A map individual (``Cup67``) is searched for as itself: its class gives the priors.
    A phrase is grounded with :func:`homekb.kb.grounding.ground` among everyday
    objects; a phrase nothing grounds keeps ``cls = None`` (task-driven priors with
    ``homekb:EverydayObject``'s memberships).
    """
    from homekb.kb.errors import UnknownTermError
    from homekb.kb.grounding import ground
    from homekb.kb.names import resolve
    from homekb.kb.scene_graph import most_specific

    data = data or default_data()
    knowledge = ClassKnowledge.of(kb)
    text = str(what).strip()
    instance = None
    cls: URIRef | None = None
    confidence, how = 0.0, "not in the ontology"
    sg = scene_graph(kb)
    if isinstance(what, URIRef) and what in sg.graph:
        instance = what
    elif isinstance(what, URIRef) and (what, RDFS.subClassOf, None) in kb.dataset:
        cls, confidence, how = what, 1.0, "class IRI"
    elif " " not in text:
        try:
            candidate = resolve(kb, text, kind="object")
            if candidate in sg.graph and sg.graph.nodes[candidate]["kind"] == "object":
                instance = candidate
        except UnknownTermError:
            pass
    if instance is not None:
        cls = sg.graph.nodes[instance]["cls"] or most_specific(
            kb, sg.graph.nodes[instance]["classes"])
        confidence, how = 1.0, f"map individual {short(str(instance))}"
        text = local_name(str(instance))
    elif cls is None:
        readings = ground(kb, text, [HOMEKB.EverydayObject])
        if readings:
            cls, confidence, how = (readings[0].cls, float(readings[0].confidence),
                                    readings[0].reason)
    data_cls = None
    if cls is not None:  # its own counts, else those of its nearest superclass with counts
        for level in [[cls], *_ancestors_by_distance(kb, cls)]:
            hit = sorted((c for c in level if data.known(c)), key=str)
            if hit:
                data_cls = hit[0]
                break
    known = data_cls is not None
    memberships, source = knowledge.memberships(cls)
    storage = knowledge.storage(cls) if cls is not None else []
    size = None
    if instance is not None:
        from homekb.kb.fit import object_size

        size = object_size(kb, instance)
    if size is None and cls is not None:
        size = knowledge.size(cls)
    if instance is not None:
        lying = may_lie_down(kb, instance)
    else:
        lying = knowledge.may_lie(cls) if cls is not None else True
    return Target(text, cls, confidence, how, known, dict(memberships), source, storage,
                  size, lying, instance, data_cls)


# ------------------------------------------------------------------- priors
@dataclass
class Prior:
    """A target's prior over the home's landmarks, with the parts it is made of."""

    target: Target
    landmarks: list[URIRef]
    values: np.ndarray
    p_on: np.ndarray
    near: np.ndarray
    parts: dict[str, np.ndarray] = field(default_factory=dict)
    similar: dict[URIRef, list[URIRef]] = field(default_factory=dict)

    def score(self, landmark: URIRef) -> float:
        """The bracket of ``P_env`` before normalising (eta = 1), where there is one."""
        if "score" not in self.parts:
            return math.nan
        return float(self.parts["score"][self.landmarks.index(landmark)])

    def value(self, landmark: URIRef) -> float:
        """``P(T | landmark)``; 0 for a landmark the home does not have."""
        try:
            return float(self.values[self.landmarks.index(landmark)])
        except ValueError:
            return 0.0

    def as_dict(self) -> dict[URIRef, float]:
        """Landmark -> prior."""
        return {lm: float(v) for lm, v in zip(self.landmarks, self.values, strict=True)}


class PriorModel:
    """The priors of one home: landmark classes, rooms, distances and the decay weights.

    Built from the KB's environment graph; it follows the KB (rebuilt when the scene
    graph changed). ``on_table`` / ``near_table`` (``{object class: {landmark class:
    value}}``) replace the data's isOn / isNear priors for the objects they name, as
    the paper's tables do; ``same_room`` limits isNear to one room.
    """

    def __init__(self, kb: KnowledgeBase, data: PriorData | None = None, *,
                 lam: float = LAMBDA, same_room: bool = True,
                 on_table: Mapping[URIRef, Mapping[URIRef, float]] | None = None,
                 near_table: Mapping[URIRef, Mapping[URIRef, float]] | None = None,
                 storage_weight: float = STORAGE_WEIGHT,
                 env: EnvironmentGraph | None = None) -> None:
        self.kb = kb
        self.data = data or default_data()
        self.lam = lam
        self.same_room = same_room
        self.on_table = {URIRef(k): {URIRef(c): float(v) for c, v in row.items()}
                         for k, row in (on_table or {}).items()}
        self.near_table = {URIRef(k): {URIRef(c): float(v) for c, v in row.items()}
                           for k, row in (near_table or {}).items()}
        self.storage_weight = storage_weight
        self._fixed_env = env
        self._version: int | None = None
        self._targets: dict[str, Target] = {}
        self._priors: dict[str, Prior] = {}
        self._dictionary: np.ndarray | None = None
        self._build()

    # ------------------------------------------------------------- structure
    def _build(self) -> None:
        kb = self.kb
        sg = scene_graph(kb)
        self._version = sg.version
        self.env = self._fixed_env or environment_graph(kb)
        env = self.env
        self.landmarks = list(env.landmarks)
        self.index = {lm: i for i, lm in enumerate(self.landmarks)}
        self.classes = [env.graph.nodes[lm]["cls"] for lm in self.landmarks]
        self.rooms = [env.room_of(lm) for lm in self.landmarks]
        self.room_classes = {r: env.graph.nodes[r].get("cls") for r in env.rooms}
        xy = np.array([env.position(lm) for lm in self.landmarks]).reshape(-1, 2)
        self.distances = np.linalg.norm(xy[:, None] - xy[None], axis=-1)
        rooms = np.array([str(r) for r in self.rooms])
        self.mask = (rooms[:, None] == rooms[None]).astype(float) if self.same_room else None
        counts: dict[URIRef | None, int] = {}
        for c in self.classes:
            counts[c] = counts.get(c, 0) + 1
        self.instances = np.array([counts[c] for c in self.classes], dtype=float)
        self.distinct = sorted({c for c in self.classes if c is not None}, key=str)
        self._relatives = {c: self._column_relatives(c) for c in self.distinct}
        room_types = {}
        for room, rcls in self.room_classes.items():
            room_types[room] = next((r for r in self.data.rooms if rcls is not None
                                     and r in _ancestors_or_self(kb, rcls)), None)
        self.room_type = [room_types.get(r) for r in self.rooms]
        self._targets.clear()
        self._priors.clear()
        self._dictionary = None

    def _current(self) -> None:
        if self._fixed_env is None and scene_graph(self.kb).version != self._version:
            self._build()

    def _column_relatives(self, cls: URIRef) -> tuple[list[URIRef], str]:
        """The landmark classes whose counts ``cls`` uses, and how they relate to it."""
        columns = self.data.columns
        if cls in columns:
            return [cls], "own"
        below = sorted((c for c in columns if c in subclasses(self.kb, [cls])), key=str)
        if below:
            return below, "kinds of it"
        up = _ancestors_by_distance(self.kb, cls)
        for level in up:
            hit = sorted((c for c in level if c in columns), key=str)
            if hit:
                return hit, "its kind"
        generic = set(_GENERIC)
        for parent in (up[0] if up else []):
            if parent in generic:
                continue
            siblings = sorted((c for c in columns if c in subclasses(self.kb, [parent])
                               and c != cls), key=str)
            if siblings:
                return siblings, f"like it, a kind of {local_name(str(parent))}"
        return [], "no data"

    # ---------------------------------------------------------------- targets
    def target(self, what: str | URIRef | Target) -> Target:
        """The :class:`Target` for ``what`` (cached)."""
        if isinstance(what, Target):
            return what
        key = str(what)
        if key not in self._targets:
            self._targets[key] = make_target(self.kb, what, self.data)
        return self._targets[key]

    # ----------------------------------------------------------------- priors
    def class_on(self, obj: URIRef, cls: URIRef | None) -> float:
        """``P_co(obj | landmark class)`` with borrowing (see the module docstring)."""
        if cls is None:
            return self.data.floor(obj)
        relatives, _ = self._relatives.get(cls) or self._column_relatives(cls)
        if not relatives:
            return self.data.floor(obj)
        return float(np.mean([self.data.co_occurrence(obj, c) for c in relatives]))

    def _storage_vector(self, target: Target) -> np.ndarray:
        places = target.storage
        if not places:
            return np.zeros(len(self.landmarks))
        share = 1.0 / len({p for p, _ in places})
        by_class = {}
        for c in self.distinct:
            above = _ancestors_or_self(self.kb, c)
            by_class[c] = share * sum(1 for p in {p for p, _ in places} if p in above)
        return np.array([by_class.get(c, 0.0) for c in self.classes], dtype=float)

    def _room_vector(self, cls: URIRef | None) -> np.ndarray:
        scores = None
        if cls is not None:
            for candidate in [cls, *[c for level in _ancestors_by_distance(self.kb, cls)
                                     for c in level]]:
                if candidate in self.data.room_scores:
                    scores = self.data.room_scores[candidate]
                    break
        if not scores:
            return np.ones(len(self.landmarks))
        v = self.data.v
        mean = np.mean([scores.get(r, 0.0) + v for r in self.data.rooms])
        return np.array([1.0 if t is None else (scores.get(t, 0.0) + v) / mean
                         for t in self.room_type], dtype=float)

    def _on_vector(self, target: Target) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """The unnormalised per-landmark isOn prior and its parts."""
        n = len(self.landmarks)
        cls = target.cls
        parts: dict[str, np.ndarray] = {}
        if cls is not None and cls in self.on_table:
            row = self.on_table[cls]
            values = np.array([row.get(c, 0.0) for c in self.classes], dtype=float)
            parts["table"] = values
            return values / self.instances, parts
        storage = self._storage_vector(target)
        data_cls = target.data_cls
        if data_cls is not None:
            co = np.array([self.class_on(data_cls, c) for c in self.classes], dtype=float)
            w = self.storage_weight if storage.any() else 0.0
            values = (1.0 - w) * co + w * storage
            parts["co_occurrence"] = co
        else:
            values = storage.copy() if storage.any() else np.zeros(n)
        parts["storage"] = storage
        room = self._room_vector(data_cls or cls)
        parts["room"] = room
        return values * room / self.instances, parts

    def _near_vector(self, target: Target, p_on: np.ndarray) -> np.ndarray:
        cls = target.cls
        if cls is not None and cls in self.near_table:
            row = self.near_table[cls]
            return np.array([row.get(c, 0.0) for c in self.classes], dtype=float) / self.instances
        return p_on

    def _environment(self, target: Target) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                     dict[str, np.ndarray]]:
        p_on, parts = self._on_vector(target)
        p_near = self._near_vector(target, p_on)
        parts["score"] = environment_prior(p_on, p_near, self.distances, self.lam, self.mask,
                                           normalise=False)
        total = float(parts["score"].sum())
        values = (parts["score"] / total if total > 0
                  else np.full(len(p_on), 1.0 / max(len(p_on), 1)))
        return values, p_on, p_near, parts

    def dictionary(self) -> list[URIRef]:
        """The dictionary: object classes with co-occurrence counts, sorted."""
        return sorted((o for o in self.data.totals if self.data.known(o)), key=str)

    def _dictionary_priors(self) -> np.ndarray:
        if self._dictionary is None:
            rows = []
            for obj in self.dictionary():
                t = self.target(obj)
                rows.append(self._environment(t)[0])
            self._dictionary = np.array(rows).reshape(len(rows), len(self.landmarks))
        return self._dictionary

    def task_driven(self, target: Target) -> tuple[np.ndarray, dict[URIRef, list[URIRef]]]:
        """``P_tdp(T|L)`` (normalised) and, per room, the dictionary objects ``D*`` used."""
        dictionary = self.dictionary()
        priors = self._dictionary_priors()
        member = [memberships_of(self.kb, d)[0] for d in dictionary]
        result = np.zeros(len(self.landmarks))
        chosen: dict[URIRef, list[URIRef]] = {}
        for room in sorted({r for r in self.rooms if r is not None}, key=str):
            purposes = room_purposes(self.kb, self.room_classes.get(room))
            levels = []
            for m in member:
                sims = [LEVELS.index(SIMILARITY[(target.memberships[p], m[p])])
                        for p in purposes]
                levels.append(min(sims))
            best = max(levels)
            picked = [i for i, lv in enumerate(levels) if lv == best]
            weight = LEVEL_VALUE[LEVELS[best]]
            rows = [i for i, r in enumerate(self.rooms) if r == room]
            result[rows] = weight * priors[picked][:, rows].sum(axis=0) / len(picked)
            chosen[room] = [dictionary[i] for i in picked]
        total = result.sum()
        return (result / total if total > 0 else np.full(len(result), 1 / len(result)),
                chosen)

    def prior(self, what: str | URIRef | Target) -> Prior:
        """The target's prior over the landmarks (cached; see the module docstring)."""
        self._current()
        target = self.target(what)
        cached = self._priors.get(target.key)
        if cached is not None:
            return cached
        if not self.landmarks:
            prior = Prior(target, [], np.zeros(0), np.zeros(0), np.zeros(0))
        elif target.known or (target.cls is not None and target.cls in self.on_table):
            values, p_on, near, parts = self._environment(target)
            prior = Prior(target, self.landmarks, values, p_on, near, parts)
        else:
            tdp, chosen = self.task_driven(target)
            storage_env, p_on, near, parts = self._environment(target)
            if parts["storage"].any():
                values = (1 - self.storage_weight) * tdp + self.storage_weight * storage_env
            else:
                values = tdp
            parts["task_driven"] = tdp
            prior = Prior(target, self.landmarks, values / values.sum(), p_on, near, parts,
                          chosen)
        self._priors[target.key] = prior
        return prior

    # --------------------------------------------------------------- reasons
    def reasons(self, prior: Prior, landmark: URIRef, limit: int = 3) -> list[str]:
        """Why ``landmark`` is plausible for the prior's target, strongest first."""
        i = self.index[landmark]
        target = prior.target
        cls = self.classes[i]
        out: list[str] = []
        name = local_name(str(cls)) if cls is not None else "landmark"
        for place_cls, reason in target.storage:
            if cls is not None and place_cls in _ancestors_or_self(self.kb, cls):
                out.append(f"storage place: a {local_name(str(place_cls))} stores "
                           f"{local_name(str(reason))}")
        if "table" in prior.parts:
            out.append(f"isOn prior {prior.parts['table'][i]:.3f} for a {name}")
        if "co_occurrence" in prior.parts and target.data_cls is not None:
            relatives, how = self._relatives.get(cls, ([], "no data"))
            value = prior.parts["co_occurrence"][i]
            data_cls = target.data_cls
            if relatives and how == "own":
                n = self.data.counts.get(data_cls, {}).get(cls, 0)
                out.append(f"co-occurrence (ProcTHOR): {n} of {self.data.totals[data_cls]} "
                           f"{local_name(str(data_cls))} on a {name}, P {value:.3f}")
            elif relatives:
                out.append(f"co-occurrence (ProcTHOR) of "
                           f"{', '.join(local_name(str(c)) for c in relatives)} ({how}), "
                           f"P {value:.3f}")
        if "task_driven" in prior.parts:
            room = self.rooms[i]
            similar = prior.similar.get(room, [])
            purposes = room_purposes(self.kb, self.room_classes.get(room))
            names = ", ".join(local_name(str(d)) for d in similar[:4])
            more = f" and {len(similar) - 4} more" if len(similar) > 4 else ""
            out.append(f"task-driven ({'/'.join(purposes)} room): like {names}{more}")
        room_factor = prior.parts.get("room")
        if room_factor is not None and abs(room_factor[i] - 1.0) > 1e-9:
            room_cls = self.room_classes.get(self.rooms[i])
            out.append(f"room: {local_name(str(room_cls))} x{room_factor[i]:.2f} "
                       f"(ProcTHOR placement annotations)")
        neighbours = []
        for j, other in enumerate(self.landmarks):
            if j == i or self.distances[i, j] > D_MAX:
                continue
            if self.mask is not None and not self.mask[i, j]:
                continue
            gain = self.lam * float(sdf(self.distances[i, j])) * prior.near[j]
            if gain > 0:
                neighbours.append((gain, other, self.distances[i, j]))
        neighbours.sort(key=lambda t: (-t[0], str(t[1])))
        for _gain, other, d in neighbours[:1]:
            out.append(f"near {local_name(str(other))} ({d:.1f} m)")
        return out[:limit] if limit else out


def _ancestors_by_distance(kb: KnowledgeBase, cls: URIRef) -> list[list[URIRef]]:
    """Superclasses of ``cls`` level by level (parents, grandparents, ...)."""
    levels = []
    seen = {cls}
    frontier = [cls]
    while frontier:
        nxt = []
        for current in frontier:
            for parent in kb.dataset.objects(current, RDFS.subClassOf):
                if isinstance(parent, URIRef) and parent not in seen:
                    seen.add(parent)
                    nxt.append(parent)
        if nxt:
            levels.append(sorted(nxt, key=str))
        frontier = nxt
    return levels


def _ancestors_or_self(kb: KnowledgeBase, cls: URIRef) -> set[URIRef]:
    return {cls} | {c for level in _ancestors_by_distance(kb, cls) for c in level}


def combined(priors: Sequence[Prior], weights: Sequence[float] | None = None) -> np.ndarray:
    """A weighted mixture of priors over the same landmarks (weights default to equal)."""
    if not priors:
        return np.zeros(0)
    w = np.ones(len(priors)) if weights is None else np.asarray(weights, dtype=float)
    total = sum(wi * p.values for wi, p in zip(w, priors, strict=True))
    s = float(np.sum(total))
    return total / s if s > 0 else total


def top(prior: Prior, k: int = 5) -> list[tuple[URIRef, float]]:
    """The ``k`` most plausible landmarks, ties by IRI."""
    pairs = sorted(prior.as_dict().items(), key=lambda kv: (-kv[1], str(kv[0])))
    return pairs[:k]


__all__ = ["D_MAX", "D_MIN", "HIGH", "LAMBDA", "LEVELS", "LEVEL_VALUE", "LIDSTONE_V", "LOW",
           "MEDIUM", "PURPOSES", "Prior", "PriorData", "PriorModel", "SIMILARITY",
           "STORAGE_WEIGHT", "Target", "combined", "default_data", "environment_prior",
           "lidstone", "make_target", "memberships_of", "room_purposes", "sdf", "similarity",
           "top"]
