"""Placement judgement for any named object: is ROOM|RECEPTACLE a correct place for it?

``homekb belongs`` and ``homekb verify`` (for objects no storage axiom covers) ask
:func:`judge`: for an object named in free text and candidate receptacles named by
room and type (``kitchen|fridge``), a score in [0, 1] (the probability that people
call it a correct place), a verdict (``correct``; ``misplaced``: found there, but it
does not belong; ``implausible``) and the evidence used.

Evidence (:mod:`homekb.kb.build_priors` regenerates everything, into
``kb/data/placement_priors.json``, from the Housekeep train objects and ProcTHOR):

* Housekeep co-occurrence (train objects only): how the annotators judged this
  room and receptacle for the train objects most similar to the object, the
  similarity being a cosine over the object's ontology classes and their ancestors,
  its WordNet hypernyms and its words, weighted by inverse document frequency;
  and, beside it, the place's popularity over all train objects (the share of
  annotators who called it correct, misplaced, implausible) and its positive rate
  (the share of train objects most annotators called it correct for);
* Housekeep receptacle types (train objects only): how much more or less than a
  room's other receptacles the train objects like it (all of them, weighted by the
  square of the similarity, shrunk towards no deviation) were called correct on the
  receptacle's type in any room, in logits: pooling over rooms, and projecting the
  estimate onto the few directions in which the train objects' type residuals vary
  most, average away much of the annotator noise of a single object and place
  (:meth:`PlacementModel.receptacle_residual`);
* room priors: the same neighbours' judgement of the room as a whole, the
  ontology's purposes of the object and the room, and ProcTHOR's placement
  annotations (how likely an object type is in kitchens, living rooms, bedrooms,
  bathrooms) for the ProcTHOR types most similar to it;
* ProcTHOR's on-receptacle counts: how often similar object types lie on the
  receptacle type in AI2-THOR scenes;
* storage axioms of the ontology (``typePrimaryFunction-StoragePlaceFor``): whether
  a class of the receptacle (as its room qualifies it: a cabinet in a bathroom is a
  bathroom cabinet) is a storage place for a class of the object (strength: the
  confidences of both readings, halved per step when the receptacle is known only
  by a broader class than the storage place), or the object has storage places and
  this is none of them; the ontology's usual places (``homekb:usualPlaceFor``: a
  pillow on a bed, a toothbrush by the bathroom sink) count as storage places here,
  and for an object said to be dirty ("dirty socks") its places when dirty
  (``homekb:placeWhenDirtyFor``: the laundry basket) replace them.

The model:

* P(correct) is a logistic model with the logit of the place's popularity as a
  fixed offset, so that its weights only add what the other evidence says beyond
  popularity (and regularisation pulls it back to popularity); it is fitted on the
  train objects' leave-one-out rows with a listwise term that asks each (object,
  room)'s softmax over receptacles to put its mass on the receptacles most
  annotators called correct, since ranking a room's receptacles is what matters;
* P(misplaced) and P(implausible) share the rest as a three-way logistic model on
  the same inputs splits it;
* a strong storage-axiom match then moves a share of the non-correct mass to
  "correct" (:meth:`PlacementModel.with_knowledge`);
* the verdict is the most probable after per-verdict offsets.

The target, listwise weight, regularisation, neighbours, the rank of the
receptacle-type denoising, the storage threshold and the verdict offsets are chosen
by cross-validation over the train objects (see
:func:`homekb.kb.build_priors.build`; the file's ``model`` records the choice).

Rooms and receptacles are matched to Housekeep's by name, or through their
ontology classes (a "wardrobe" is a cabinet); a receptacle with no counterpart keeps
the storage and ProcTHOR evidence and the Housekeep averages. A receptacle that
cannot be grounded at all is an :class:`InputError`.

>>> from homekb.kb.store import KnowledgeBase
>>> kb = KnowledgeBase()
>>> ranked = judge(kb, "cup", ["kitchen|top_cabinet", "bathroom|toilet"])
>>> [(j.candidate, j.verdict) for j in ranked]
[('kitchen|top_cabinet', 'correct'), ('bathroom|toilet', 'implausible')]
"""

from __future__ import annotations

import json
import math
import re
from collections import defaultdict
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
from rdflib import OWL, URIRef

from homekb.kb.errors import InputError
from homekb.kb.grounding import (
    ATTRIBUTES,
    FURNITURE,
    GENERIC_SYNSETS,
    ROOMS,
    Grounding,
    ground,
    ground_or_fail,
    lexicon,
    words_of,
)
from homekb.kb.namespaces import short
from homekb.kb.placement_eval import POSITIVE_VOTES
from homekb.kb.store import KnowledgeBase

PRIORS_FILE = Path(__file__).resolve().parent / "data" / "placement_priors.json"
VERDICTS = ("correct", "misplaced", "implausible")

#: The model's inputs, in order (see :meth:`PlacementModel.features`). Vote shares go
#: in as logarithms, so that the model multiplies the evidence of its sources.
FEATURES = ("bias", "log_knn_correct", "log_knn_misplaced", "log_knn_implausible",
            "log_pop_correct", "log_pop_misplaced", "log_pop_implausible", "log_positive_rate",
            "knn_room",
            "similarity", "knn_x_similarity", "storage", "storage_elsewhere", "purpose_room",
            "purpose_known",
            "procthor_room", "procthor_room_known", "procthor_on", "procthor_on_known",
            "receptacle_residual")
#: How far the ontology's storage axioms move the fitted model's probabilities (see
#: :meth:`PlacementModel.with_knowledge`) when the priors file names no trust fitted
#: on the train objects.
KNOWLEDGE_TRUST = 0.8
#: Pseudo-objects that smooth a place's positive rate towards its mean correct share.
RATE_SMOOTHING = 2.0
#: How a storage place's strength falls per step when the receptacle is only known as a
#: broader class than the storage place (a "cabinet" may be a bathroom cabinet; a
#: "furnishing" is only remotely a cupboard).
BROADER_DECAY = 0.5
#: The receptacle-type residual (:meth:`PlacementModel.receptacle_residual`): similarity
#: weights are cosine ** this over all train objects, and the weighted mean is shrunk
#: towards no deviation by this many units of weight. Both were set on train
#: cross-validation (powers 1 to 3 and shrinkages 0.3 to 3 gave mAP gains over
#: popularity from +0.0085 to +0.0101, these the most); the build chooses the rank.
RESIDUAL_POWER = 2.0
RESIDUAL_SHRINKAGE = 1.0
PURPOSES = ("Entertainment", "Work", "Hygiene", "Consumable", "Essentials")
MEMBERSHIP = {"LOW": 0.0, "MEDIUM": 0.5, "HIGH": 1.0}
_FLOOR = 0.02


def _log(x: np.ndarray) -> np.ndarray:
    return np.log(np.clip(x, _FLOOR, 1.0))


def class_purposes(kb: KnowledgeBase, cls: URIRef) -> dict[str, float]:
    """The fuzzy purpose memberships (``homekb:purpose*``) of a class, from the nearest
    class up its hierarchy that states them."""
    from homekb.kb.namespaces import HOMEKB

    for ancestor in sorted(_ancestor_distances(kb, cls).items(), key=lambda kv: kv[1]):
        found = {}
        for purpose in PURPOSES:
            value = kb.ontology.value(ancestor[0], HOMEKB[f"purpose{purpose}"])
            if value is not None and str(value) in MEMBERSHIP:
                found[purpose] = MEMBERSHIP[str(value)]
        if found:
            return found
    return {}


def room_purposes(kb: KnowledgeBase, cls: URIRef) -> list[str]:
    """The purposes a room class is for (``homekb:roomPurpose``), inherited."""
    from homekb.kb.namespaces import HOMEKB

    for ancestor in sorted(_ancestor_distances(kb, cls).items(), key=lambda kv: kv[1]):
        found = [str(v) for v in kb.ontology.objects(ancestor[0], HOMEKB.roomPurpose)]
        if found:
            return found
    return []


# ------------------------------------------------------------ representation
def _ancestor_distances(kb: KnowledgeBase, cls: URIRef) -> dict[URIRef, int]:
    return lexicon(kb).ancestor_distances(cls)


# Variants of this representation tried on the train objects only (2026-12-18), in the
# build's cross-validation at its chosen configuration (k=20, residual rank 8, "correct" by
# share, listwise 0.5, l2 0.001), as the mAP gain over popularity less the current one's
# (+0.0101), paired bootstrap standard error over objects: the content words of the WordNet
# gloss at weight 0.3 +0.0001 (0.0011); the WordNet lexicographer file (noun.food,
# noun.artifact ...) at 0.3 -0.0013 (0.0007), at 0.6 -0.0021 (0.0011); both -0.0017
# (0.0014); hypernym decay 0.9 instead of 0.8 -0.0032 (0.0016); the first physical sense
# only -0.0021 (0.0014); words at 0.25 instead of 0.5 +0.0011 (0.0010). A cheaper
# diagnostic (each train object ranked by the vote shares of its nearest other train
# objects, with and without the near-twins that share its head word or have cosine > 0.6)
# agreed: no variant moved it by more than its noise. None is adopted.
def represent(kb: KnowledgeBase, name: str) -> dict[str, float]:
    """An object name as weighted features: its ontology classes and their ancestors
    (``c:``), its WordNet hypernyms (``w:``, also those of the nouns in front of the
    head at half weight) and its words (``t:``)."""
    lex = lexicon(kb)
    words = words_of(name)
    features: dict[str, float] = defaultdict(float)
    for grounding in ground(kb, name, limit=4):
        for ancestor, distance in _ancestor_distances(kb, grounding.cls).items():
            key = f"c:{ancestor}"
            features[key] = max(features[key], grounding.confidence * 0.8 ** distance)
    wn = lex.wordnet
    if wn is not None and words:
        for start in range(len(words)):
            span = words[start:]
            offsets = list(wn.offsets("_".join(span)))
            if not offsets:
                for base in wn.base_forms(span[-1]):
                    offsets = list(wn.offsets("_".join([*span[:-1], base])))
                    if offsets:
                        break
            if not offsets:
                continue
            _add_wordnet(wn, offsets, features, 1.0)
            for word in words[:start]:
                _add_wordnet(wn, list(wn.offsets(lex.lemma(word))), features, 0.5)
            break
    for word in words:
        features[f"t:{lex.lemma(word)}"] += 0.5
    return dict(features)


def _add_wordnet(wn: Any, offsets: list[int], features: dict[str, float], scale: float) -> None:
    physical = [o for o in offsets if wn.synset(o).physical][:3]
    for rank, offset in enumerate(physical):
        weight = scale / (1.0 + rank)
        for ancestor, depth in wn.hypernym_closure(offset).items():
            if wn.synset(ancestor).words[0] in GENERIC_SYNSETS:
                continue
            key = f"w:{ancestor}"
            features[key] = max(features.get(key, 0.0), weight * 0.8 ** depth)


def _weighted(features: dict[str, float], idf: dict[str, float], default_idf: float
              ) -> dict[str, float]:
    vector = {k: v * idf.get(k, default_idf) for k, v in features.items()}
    norm = math.sqrt(sum(v * v for v in vector.values())) or 1.0
    return {k: v / norm for k, v in vector.items()}


def cosine(a: dict[str, float], b: dict[str, float]) -> float:
    """Cosine of two normalised sparse vectors."""
    if len(a) > len(b):
        a, b = b, a
    return sum(v * b.get(k, 0.0) for k, v in a.items())


# ------------------------------------------------------------------- judgement
@dataclass
class Judgement:
    """The judgement of one candidate place for an object."""

    candidate: str
    score: float
    verdict: str
    evidence: list[dict[str, Any]] = field(default_factory=list)
    probabilities: dict[str, float] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: ``{candidate, score, verdict, evidence, probabilities}``."""
        return {"candidate": self.candidate, "score": self.score, "verdict": self.verdict,
                "evidence": self.evidence, "probabilities": self.probabilities}


@dataclass
class Profile:
    """What the priors say about one object, whatever the place."""

    name: str
    classes: list[Grounding]
    neighbours: list[tuple[int, float]]  # (train object index, similarity ** power)
    similarity: float
    procthor: list[tuple[str, float]]  # (ProcTHOR type, weight)
    popularity: np.ndarray | None = None  # (pairs, 3) vote shares over the other objects
    positive_rate: np.ndarray | None = None  # (pairs,) smoothed share of positives
    receptacle_residual: np.ndarray | None = None  # (receptacles,) see receptacle_residual
    dirty: bool = False  # said to be dirty or used ("dirty socks"): see _storage_places


class PlacementModel:
    """The priors file, ready to judge places."""

    def __init__(self, data: dict[str, Any]) -> None:
        self.data = data
        self.rooms: list[str] = data["rooms"]
        self.receptacles: list[str] = data["receptacles"]
        self.pairs: list[tuple[str, str]] = [tuple(p) for p in data["pairs"]]
        self.pair_index = {p: i for i, p in enumerate(self.pairs)}
        self.objects: list[str] = list(data["housekeep"]["objects"])
        self.fractions = np.asarray(data["housekeep"]["fractions"], dtype=float)
        self.idf: dict[str, float] = data["idf"]
        self.default_idf = float(data["default_idf"])
        self.vectors = [_weighted(f, self.idf, self.default_idf)
                        for f in data["housekeep"]["features"]]
        self.popularity = self.fractions.mean(axis=0)  # (pairs, 3)
        self._positives = (np.round(self.fractions[:, :, 0] * 10) >= POSITIVE_VOTES
                           ).astype(float)
        self.positive_rate = self._rate(self._positives.sum(axis=0), self.popularity,
                                        len(self.objects))
        self.room_pairs = {room: [i for i, (r, _) in enumerate(self.pairs) if r == room]
                           for room in self.rooms}
        self.receptacle_pairs = {rec: [i for i, (_, c) in enumerate(self.pairs) if c == rec]
                                 for rec in self.receptacles}
        procthor = data["procthor"]
        self.pt_types: list[str] = procthor["types"]
        self.pt_vectors = [_weighted(f, self.idf, self.default_idf)
                           for f in procthor["features"]]
        self.pt_on: dict[str, dict[str, float]] = procthor["on"]
        self.pt_rooms: dict[str, dict[str, float]] = procthor["rooms"]
        self.pt_receptacles: dict[str, list[str]] = procthor["receptacle_map"]
        self.pt_room_map: dict[str, str] = procthor["room_map"]
        model = data.get("model") or {}
        self.k = int(model.get("neighbours", 10))
        self.power = float(model.get("power", 2.0))
        self.shrinkage = float(model.get("shrinkage", 0.0))
        self.rank = int(model.get("residual_rank", 0))
        self.receptacle_index = {c: i for i, c in enumerate(self.receptacles)}
        self._residual_cache: dict[int | None, tuple[np.ndarray, np.ndarray | None]] = {}
        self.weights = np.asarray(model["weights"], dtype=float) if "weights" in model else None
        self.correct_weights = (np.asarray(model["correct_weights"], dtype=float)
                                if model.get("correct_weights") is not None else None)
        self.trust = float(model.get("knowledge_trust", KNOWLEDGE_TRUST))
        self.strong = float(model.get("knowledge_threshold", 0.0))
        self.offsets = np.asarray(model.get("verdict_offsets", [0.0, 0.0, 0.0]), dtype=float)
        self._storage_cache: dict[tuple[URIRef, bool], list[tuple[URIRef, URIRef]]] = {}
        #: what a (place, reason, dirty) that is no storage place is: "a usual place", ...
        self._kinds: dict[tuple[URIRef, URIRef, bool], str] = {}
        self._purpose_cache: dict[tuple[URIRef, str], tuple[float, float, str | None]] = {}
        self._place_cache: dict[tuple[str, str], list[Grounding]] = {}

    @staticmethod
    def _rate(positives: np.ndarray, popularity: np.ndarray, count: int) -> np.ndarray:
        """The share of objects most annotators (>= 6 of 10) called a place correct
        for, smoothed towards its mean correct share by :data:`RATE_SMOOTHING`
        pseudo-objects (no two places tie on a count alone)."""
        return (positives + RATE_SMOOTHING * popularity[:, 0]) / (count + RATE_SMOOTHING)

    def _without(self, index: int | None) -> tuple[np.ndarray, np.ndarray]:
        """Popularity and positive rate over the train objects but ``index``."""
        if index is None:
            return self.popularity, self.positive_rate
        n = len(self.objects)
        popularity = (self.popularity * n - self.fractions[index]) / (n - 1)
        positives = self._positives.sum(axis=0) - self._positives[index]
        return popularity, self._rate(positives, popularity, n - 1)

    # ---------------------------------------------------------------- profile
    def profile(self, kb: KnowledgeBase, name: str, exclude: str | None = None,
                features: dict[str, float] | None = None) -> Profile:
        """The object's classes, nearest train objects and nearest ProcTHOR types
        (``exclude`` leaves one train object out; ``features`` are its representation
        when already computed)."""
        rep = _weighted(features if features is not None else represent(kb, name),
                        self.idf, self.default_idf)
        sims = [(i, cosine(rep, v)) for i, v in enumerate(self.vectors)
                if self.objects[i] != exclude]
        everyone = np.zeros(len(self.objects))
        for i, s in sims:
            everyone[i] = s
        sims.sort(key=lambda x: (-x[1], self.objects[x[0]]))
        top = [(i, s) for i, s in sims[: self.k] if s > 0]
        neighbours = [(i, s ** self.power) for i, s in top]
        similarity = top[0][1] if top else 0.0
        pt = sorted(((t, cosine(rep, v)) for t, v in zip(self.pt_types, self.pt_vectors,
                                                         strict=True)),
                    key=lambda x: (-x[1], x[0]))[:3]
        pt = [(t, s) for t, s in pt if s >= 0.2]
        left_out = self.objects.index(exclude) if exclude in self.objects else None
        popularity, rate = self._without(left_out)
        return Profile(name, ground(kb, name, limit=4), neighbours, similarity, pt,
                       popularity, rate, self.receptacle_residual(everyone, left_out))

    def _type_residuals(self, index: int | None) -> tuple[np.ndarray, np.ndarray | None]:
        """The train objects' (but ``index``'s) receptacle-type residuals and the basis
        that denoises an estimate of them, once per left-out object.

        An object's residual at a pair is the logit of its correct share less the pair's
        mean logit over the objects, less its mean over the pair's room (only the order
        within a room counts); averaging it over the rooms with a receptacle type gives
        the type's residual (a receptacle's suitability is mostly shared across rooms,
        and the average reduces annotator noise: on the train objects about 84% of the
        variance of an object's correct share at a place around the place's mean is
        what the binomial noise of 10 annotators gives). The basis is the top
        :attr:`rank` right singular vectors of the objects x types matrix (None: no
        denoising)."""
        cached = self._residual_cache.get(index)
        if cached is not None:
            return cached
        keep = np.array([i != index for i in range(len(self.objects))])
        shares = np.clip(self.fractions[keep, :, 0], _FLOOR, 1.0 - _FLOOR)
        logits = np.log(shares / (1.0 - shares))
        residual = logits - logits.mean(axis=0)
        for members in self.room_pairs.values():
            residual[:, members] -= residual[:, members].mean(axis=1, keepdims=True)
        types = np.zeros((residual.shape[0], len(self.receptacles)))
        for c, members in enumerate(self.receptacle_pairs.values()):
            types[:, c] = residual[:, members].mean(axis=1)
        basis = None
        if 0 < self.rank < min(types.shape):
            basis = np.linalg.svd(types, full_matrices=False)[2][: self.rank].T
        self._residual_cache[index] = (types, basis)
        return types, basis

    def receptacle_residual(self, similarities: np.ndarray, index: int | None = None
                            ) -> np.ndarray:
        """How much more (positive) or less than usual an object with these cosine
        similarities to the train objects belongs on each receptacle type, against the
        other receptacles of a room, in logits: the similarity-weighted
        (:data:`RESIDUAL_POWER`) mean of the train objects' receptacle-type residuals
        (:meth:`_type_residuals`), shrunk towards 0 by :data:`RESIDUAL_SHRINKAGE`,
        projected onto their top singular vectors (``index``: the train object left
        out)."""
        types, basis = self._type_residuals(index)
        keep = [i for i in range(len(self.objects)) if i != index]
        weights = np.clip(similarities[keep], 0.0, None) ** RESIDUAL_POWER
        estimate = weights @ types / (weights.sum() + RESIDUAL_SHRINKAGE)
        return basis @ (basis.T @ estimate) if basis is not None else estimate

    def _popularity(self, profile: Profile) -> np.ndarray:
        return profile.popularity if profile.popularity is not None else self.popularity

    def _positive_rate(self, profile: Profile) -> np.ndarray:
        return (profile.positive_rate if profile.positive_rate is not None
                else self.positive_rate)

    # --------------------------------------------------------------- features
    def _knn(self, profile: Profile, indices: list[int]) -> np.ndarray:
        """The neighbours' vote shares at these pairs, shrunk towards the popularity by
        ``shrinkage`` (in units of similarity weight)."""
        if not indices:
            return np.full(3, 1 / 3)
        prior = self._popularity(profile)[indices].mean(axis=0)
        total = sum(w for _, w in profile.neighbours)
        if total + self.shrinkage <= 0:
            return prior
        mixed = sum((w * self.fractions[i][indices].mean(axis=0)
                     for i, w in profile.neighbours), np.zeros(3))
        return (mixed + self.shrinkage * prior) / (total + self.shrinkage)

    def place_classes(self, kb: KnowledgeBase, room: str | None, receptacle_text: str,
                      receptacle_classes: list[Grounding]) -> list[Grounding]:
        """The classes of a receptacle in a room: the more specific class the room gives
        it when the ontology names one (a cabinet in a bathroom is a "bathroom cabinet",
        in a utility room a "utility cabinet", in a kitchen a "kitchen cabinet", that is
        a cupboard; an exact name of the room's words before the receptacle's, position
        words dropped), else the receptacle's best reading alone (a cabinet in a bedroom
        is no kitchen cupboard)."""
        key = (room or "", receptacle_text)
        cached = self._place_cache.get(key)
        if cached is None:
            cached = self._compose(kb, room, receptacle_text)
            self._place_cache[key] = cached
        if cached:
            return cached
        if not receptacle_classes:
            return []
        top = receptacle_classes[0].confidence
        return [g for g in receptacle_classes if g.confidence >= top - 1e-9]

    def _compose(self, kb: KnowledgeBase, room: str | None, receptacle_text: str
                 ) -> list[Grounding]:
        lex = lexicon(kb)
        found: list[Grounding] = []
        head = [w for w in words_of(receptacle_text) if w not in ATTRIBUTES]
        room_words = words_of(room or "")
        if head and room_words:
            for modifier in (room_words, [w for w in room_words if w != "room"]):
                if not modifier:
                    continue
                hits = lex.lookup([*modifier, *head])
                if hits:
                    name = " ".join([*modifier, *head])
                    found = [Grounding(cls, weight, f"a {receptacle_text} in a {room} is a "
                                                    f"'{name}' ({short(str(cls))})")
                             for cls, weight, _kind, _name, _inflected in hits]
                    break
        return found

    def _storage_places(self, kb: KnowledgeBase, cls: URIRef, dirty: bool = False
                        ) -> list[tuple[URIRef, URIRef]]:
        """The ontology's storage places and usual places for ``cls`` with their
        reasons, once per class; for a thing said to be ``dirty``, its places when dirty
        instead (the laundry basket, the dishwasher), when the ontology names any."""
        from homekb.kb.storage import (
            DIRTY_PLACE_PROPERTY,
            USUAL_PLACE_PROPERTY,
            place_classes_for,
            storage_classes_for,
        )

        places = self._storage_cache.get((cls, dirty))
        if places is None:
            if dirty:
                places = place_classes_for(kb, cls, DIRTY_PLACE_PROPERTY)
                self._kinds.update({(*p, True): "a place when dirty" for p in places})
                if places:
                    self._storage_cache[(cls, dirty)] = places
                    return places
            stored = storage_classes_for(kb, cls)
            usual = [p for p in place_classes_for(kb, cls, USUAL_PLACE_PROPERTY)
                     if p not in stored]
            self._kinds.update({(*p, dirty): "a usual place" for p in usual})
            places = self._storage_cache[(cls, dirty)] = stored + usual
        return places

    def _axiom_kind(self, place: URIRef, reason: URIRef, dirty: bool = False) -> str:
        return self._kinds.get((place, reason, dirty), "a storage place")

    def axiom_places(self, kb: KnowledgeBase, objects: list[Grounding], dirty: bool = False
                     ) -> list[tuple[URIRef, URIRef]]:
        """The storage place classes the ontology gives the object's best readings (for
        a dirty thing, its places when dirty where there are any)."""
        if not objects:
            return []
        top = objects[0].confidence
        found: list[tuple[URIRef, URIRef]] = []
        for obj in objects:
            if obj.confidence < 0.5 * top:
                continue
            places = self._storage_places(kb, obj.cls, dirty)
            found.extend(p for p in places if p not in found)
        return found

    def storage(self, kb: KnowledgeBase, objects: list[Grounding],
                receptacle_classes: list[Grounding], dirty: bool = False
                ) -> tuple[float, str | None]:
        """Whether a class of the receptacle is a storage place for a class of the
        object (for a ``dirty`` one, a place when dirty): (strength, explanation)."""
        if not objects or not receptacle_classes:
            return 0.0, None
        lex = lexicon(kb)
        best, why = 0.0, None
        top = objects[0].confidence
        for obj in objects:
            if obj.confidence < 0.5 * top:
                continue
            for place, reason in self._storage_places(kb, obj.cls, dirty):
                for rec in receptacle_classes:
                    if place in lex.ancestors(rec.cls):
                        strength = obj.confidence * rec.confidence
                    elif rec.cls in lex.ancestors(place):
                        steps = _ancestor_distances(kb, place).get(rec.cls, 99)
                        strength = BROADER_DECAY ** steps * obj.confidence * rec.confidence
                    else:
                        continue
                    if strength > best:
                        best = strength
                        kind = self._axiom_kind(place, reason, dirty)
                        why = (f"{short(str(place))} is {kind} for "
                               f"{short(str(reason))} ({short(str(obj.cls))} is one); "
                               f"the receptacle is a {short(str(rec.cls))}")
        return round(best, 3), why

    def purpose_match(self, kb: KnowledgeBase, profile: Profile, room: str | None
                      ) -> tuple[float, float, str | None]:
        """How much the object's purposes fit the room's: (value, known, why)."""
        if not room or not profile.classes:
            return 0.0, 0.0, None
        cache = self._purpose_cache
        key = (profile.classes[0].cls, room)
        if key not in cache:
            memberships = class_purposes(kb, profile.classes[0].cls)
            purposes: list[str] = []
            for cls_text, _conf in self.data["room_classes"].get(room, [])[:1]:
                purposes = room_purposes(kb, URIRef(cls_text))
            if not memberships or not purposes:
                cache[key] = (0.0, 0.0, None)
            else:
                value = max(memberships.get(p, 0.0) for p in purposes)
                cache[key] = (value, 1.0,
                              f"{short(str(profile.classes[0].cls))} serves "
                              + ", ".join(f"{p} {memberships.get(p, 0.0):g}" for p in purposes)
                              + f"; a {room.replace('_', ' ')} is for {', '.join(purposes)}")
        return cache[key]

    def features(self, kb: KnowledgeBase | None, profile: Profile, room: str | None,
                 receptacle: str | None, receptacle_classes: list[Grounding],
                 storage: tuple[float, str | None] | None = None, *, explain: bool = True
                 ) -> tuple[np.ndarray, list[dict[str, Any]]]:
        """The model's inputs for one place, and (with ``explain``) the evidence they
        stand for."""
        evidence: list[dict[str, Any]] = []
        if room is not None and receptacle is not None and (room, receptacle) in self.pair_index:
            indices = [self.pair_index[(room, receptacle)]]
            where = f"{room}|{receptacle}"
        elif receptacle is not None:
            indices = self.receptacle_pairs[receptacle]
            where = (f"{receptacle} in any room (Housekeep has no {room or 'given'} room "
                     f"with one)")
        else:
            indices = list(range(len(self.pairs)))
            where = "an average receptacle (no Housekeep counterpart)"
        knn = self._knn(profile, indices)
        pop = self._popularity(profile)[indices].mean(axis=0)
        rate = float(self._positive_rate(profile)[indices].mean())
        room_indices = self.room_pairs.get(room, []) if room else []
        knn_room = self._knn(profile, room_indices)[0] if room_indices else float(pop[0])
        if storage is None:
            places = (self.place_classes(kb, room, receptacle, receptacle_classes)
                      if kb is not None and receptacle else receptacle_classes)
            storage = (self.storage(kb, profile.classes, places, profile.dirty)
                       if kb is not None else (0.0, None))
        elsewhere, elsewhere_why = 0.0, None
        if kb is not None and storage[0] == 0 and profile.classes:
            axioms = self.axiom_places(kb, profile.classes, profile.dirty)
            said = {self._axiom_kind(p, r, profile.dirty) for p, r in axioms}
            # usual places say where a thing is while in use, not where else it may be
            # put away: with no storage place known, being elsewhere says nothing
            if axioms and said != {"a usual place"}:
                elsewhere = profile.classes[0].confidence
                kinds = ("places when dirty" if said == {"a place when dirty"} else
                         "storage and usual places" if "a usual place" in said
                         else "storage places")
                elsewhere_why = (f"the ontology's {kinds} for it are "
                                 + ", ".join(sorted({f"{short(str(p))} (as {short(str(r))})"
                                                     for p, r in axioms}))
                                 + "; this receptacle is none of them")
        purpose, purpose_known, purpose_why = (self.purpose_match(kb, profile, room)
                                               if kb is not None else (0.0, 0.0, None))
        pt_room, pt_room_known = 0.0, 0.0
        key = self.pt_room_map.get(room or "")
        room_types = [(t, s) for t, s in profile.procthor if t in self.pt_rooms]
        if key and room_types:
            total = sum(s for _, s in room_types)
            pt_room = sum(s * self.pt_rooms[t].get(key, 0.0) for t, s in room_types) / total
            pt_room_known = 1.0
        pt_on, pt_on_known = 0.0, 0.0
        pt_recs = self.pt_receptacles.get(receptacle or "", [])
        on_types = [(t, s) for t, s in profile.procthor if t in self.pt_on]
        if pt_recs and on_types:
            total = sum(s for _, s in on_types)
            pt_on = max(sum(s * self.pt_on[t].get(r, 0.0) for t, s in on_types) / total
                        for r in pt_recs)
            pt_on_known = 1.0
        residual = 0.0
        if profile.receptacle_residual is not None and receptacle in self.receptacle_index:
            residual = float(profile.receptacle_residual[self.receptacle_index[receptacle]])
        x = np.array([1.0, *_log(knn), *_log(pop), math.log(max(rate, 1e-3)), knn_room,
                      profile.similarity,
                      knn[0] * profile.similarity, storage[0], elsewhere, purpose, purpose_known,
                      pt_room, pt_room_known, pt_on, pt_on_known, residual])
        if not explain:
            return x, evidence

        def shares(values: np.ndarray) -> dict[str, float]:
            return {v: round(float(q), 3) for v, q in zip(VERDICTS, values, strict=True)}

        if profile.neighbours:
            names = ", ".join(f"{self.objects[i]} ({w ** (1 / self.power):.2f})"
                              for i, w in profile.neighbours[:4])
            evidence.append({"source": "housekeep co-occurrence",
                             "detail": f"train objects most like it: {names}; how their "
                                       f"annotators judged {where}", "value": shares(knn)})
        evidence.append({"source": "housekeep popularity",
                         "detail": f"how annotators judged {where} over all train objects",
                         "value": shares(pop)})
        evidence.append({"source": "housekeep popularity",
                         "detail": f"share of train objects most annotators (>= "
                                   f"{POSITIVE_VOTES} of 10) called {where} correct for",
                         "value": round(rate, 3)})
        if profile.receptacle_residual is not None and receptacle in self.receptacle_index:
            evidence.append({"source": "housekeep co-occurrence (receptacle type)",
                             "detail": f"how much more (+) or less (-) than a room's other "
                                       f"receptacles the train objects like it were called "
                                       f"correct on a {receptacle} in any room (logits, "
                                       f"denoised)", "value": round(residual, 3)})
        if room_indices:
            evidence.append({"source": "room prior (housekeep)",
                             "detail": f"share of the {room}'s receptacles the similar "
                                       f"objects' annotators called correct",
                             "value": round(float(knn_room), 3)})
        if purpose_why:
            evidence.append({"source": "room prior (ontology purposes)",
                             "detail": purpose_why, "value": purpose})
        if pt_room_known:
            evidence.append({"source": "room prior (procthor)",
                             "detail": f"{key} score (0..1) of ProcTHOR types like it: "
                                       + ", ".join(t for t, _ in room_types),
                             "value": round(pt_room, 3)})
        if pt_on_known:
            evidence.append({"source": "co-occurrence (procthor)",
                             "detail": f"share of ProcTHOR objects like it ("
                                       f"{', '.join(t for t, _ in on_types)}) lying on a "
                                       f"{' or '.join(pt_recs)}", "value": round(pt_on, 3)})
        if storage[1]:
            evidence.append({"source": "storage axiom", "detail": storage[1],
                             "value": storage[0]})
        if elsewhere_why:
            evidence.append({"source": "storage axiom", "detail": elsewhere_why,
                             "value": 0.0})
        return x, evidence

    # ------------------------------------------------------------------ model
    def probabilities(self, x: np.ndarray) -> np.ndarray:
        """P(correct), P(misplaced), P(implausible) for feature rows."""
        if self.weights is None:
            raise InputError("the placement priors have no fitted model; run "
                             "python -m homekb.kb.build_priors")
        x = np.atleast_2d(x)
        logits = x @ self.weights
        logits -= logits.max(axis=1, keepdims=True)
        p = np.exp(logits)
        p /= p.sum(axis=1, keepdims=True)
        if self.correct_weights is None:
            return p
        correct = 1.0 / (1.0 + np.exp(-(x @ self.correct_weights + self.correct_offset(x))))
        rest = p[:, 1:] / np.clip(p[:, 1:].sum(axis=1, keepdims=True), 1e-12, None)
        return np.column_stack([correct, (1.0 - correct)[:, None] * rest])

    @staticmethod
    def correct_offset(x: np.ndarray) -> np.ndarray:
        """The logit of each feature row's popularity (the share of annotators who
        called the place correct over the train objects): the "correct" model's offset,
        so that its weights only add what the other evidence says beyond popularity."""
        rate = np.clip(np.exp(np.atleast_2d(x)[:, FEATURES.index("log_pop_correct")]),
                       1e-3, 1 - 1e-3)
        return np.log(rate / (1.0 - rate))

    def with_knowledge(self, x: np.ndarray, probabilities: np.ndarray) -> np.ndarray:
        """The model's probabilities moved by the ontology's storage axioms.

        Where a class of the place is a storage place for the object with a strength s
        of at least the fitted threshold (``knowledge_threshold``), a share
        ``trust * s`` of the non-correct mass moves to "correct". The threshold is
        chosen by cross-validation over the train objects: weak matches (an object
        grounded with little confidence, or a receptacle known only by a broad class
        such as a furnishing) cost mAP there. The trust is set a priori
        (:data:`KNOWLEDGE_TRUST` unless the priors file names one): Housekeep's train
        objects include no perishable food, toiletry or cleaning supply, so the data
        cannot say how far to believe the axioms for those (the fitted model would
        call a cabinet a better place for cheese than the fridge), and on their
        cross-validated rows trusts from 0.4 to 1.0 score alike once weak matches
        are left out; 0.8 lets a strong axiom outweigh what the train objects say
        about classes they do not contain. The converse, taking "correct" mass away
        where the object has storage places and this is none of them, is only a model
        input: Housekeep's annotators accept many places the axioms do not name.
        """
        x = np.atleast_2d(x)
        p = np.array(np.atleast_2d(probabilities), dtype=float)
        strength = x[:, FEATURES.index("storage")]
        boost = self.trust * np.where(strength >= self.strong, strength, 0.0)
        p[:, 0] += boost * (1.0 - p[:, 0])
        p[:, 1:] *= (1.0 - boost)[:, None]
        return p

    def judge_rows(self, x: np.ndarray) -> np.ndarray:
        """Final probabilities for feature rows: the model, then the storage axioms."""
        return self.with_knowledge(x, self.probabilities(x))

    def verdicts(self, probabilities: np.ndarray) -> list[str]:
        """The verdict of each row: the most probable, after the fitted offsets."""
        adjusted = np.log(np.clip(probabilities, 1e-12, 1.0)) + self.offsets
        return [VERDICTS[int(i)] for i in adjusted.argmax(axis=1)]

    # ------------------------------------------------------------ candidates
    def match_room(self, kb: KnowledgeBase, text: str) -> tuple[str | None, list[Grounding],
                                                                 str]:
        """A room name as Housekeep's room, with its classes and how it was matched."""
        key = "_".join(words_of(text))
        if key in self.rooms:
            return key, ground(kb, text, ROOMS), "Housekeep's room of that name"
        classes = ground_or_fail(kb, text, ROOMS, kind="room")
        known = self.data["room_classes"]
        return (self._nearest(kb, classes, known), classes,
                self._nearest_how(kb, classes, known, "room"))

    def match_receptacle(self, kb: KnowledgeBase, text: str
                         ) -> tuple[str | None, list[Grounding], str]:
        """A receptacle name as Housekeep's receptacle, with its classes."""
        key = "_".join(words_of(text))
        classes = ground(kb, text, FURNITURE)
        if not classes and key not in self.receptacles and ground(kb, text, ROOMS):
            raise InputError(f"{text!r} names a room, not a receptacle: give "
                             f"ROOM|RECEPTACLE, e.g. '{key}|cabinet'")
        classes = classes or ground(kb, text)
        if key in self.receptacles:
            return key, classes, "Housekeep's receptacle of that name"
        if not classes:
            ground_or_fail(kb, text, FURNITURE, kind="receptacle")
        nearest = self._nearest(kb, classes, self.data["receptacle_classes"])
        return nearest, classes, self._nearest_how(kb, classes, self.data["receptacle_classes"],
                                                   "receptacle")

    def _nearest(self, kb: KnowledgeBase, classes: list[Grounding],
                 known: dict[str, list[list[Any]]]) -> str | None:
        scored = self._nearest_scores(kb, classes, known)
        return scored[0][0] if scored else None

    def _nearest_scores(self, kb: KnowledgeBase, classes: list[Grounding],
                        known: dict[str, list[list[Any]]]) -> list[tuple[str, float]]:
        scores = []
        for name, entries in known.items():
            best = 0.0
            for cls_text, conf in entries:
                other = URIRef(cls_text)
                for g in classes:
                    up = _ancestor_distances(kb, g.cls).get(other)
                    down = _ancestor_distances(kb, other).get(g.cls)
                    steps = min(d for d in (up, down, 99) if d is not None)
                    if steps == 99:
                        continue
                    best = max(best, 0.75 ** steps * g.confidence * conf)
            if best >= 0.3:
                scores.append((name, best))
        scores.sort(key=lambda x: (-x[1], x[0]))
        return scores

    def _nearest_how(self, kb: KnowledgeBase, classes: list[Grounding],
                     known: dict[str, list[list[Any]]], what: str) -> str:
        scored = self._nearest_scores(kb, classes, known)
        if not scored:
            return f"no Housekeep {what} is of its classes"
        name, score = scored[0]
        return f"nearest Housekeep {what} by class: {name} (match {score:.2f})"


@lru_cache(maxsize=4)
def _load(path: str) -> PlacementModel:
    file = Path(path)
    if not file.is_file():
        raise InputError(f"no placement priors at {file}; run python -m homekb.kb.build_priors")
    return PlacementModel(json.loads(file.read_text(encoding="utf-8")))


def load_model(path: str | Path | None = None) -> PlacementModel:
    """The placement model of the priors file (homekb's own by default), cached."""
    return _load(str(path or PRIORS_FILE))


#: Words that say a thing is dirty or used, and so goes where dirty things go.
DIRTY_WORDS = frozenset("dirty used soiled unwashed filthy muddy stained sweaty smelly worn"
                        .split())


def said_dirty(kb: KnowledgeBase, phrase: str) -> bool:
    """Whether the noun phrase says its thing is dirty ("dirty socks", "a used cup")."""
    from homekb.kb.grounding import analyse

    analysis = analyse(kb, phrase)
    return bool(DIRTY_WORDS & {*analysis.attributes, *analysis.modifiers})


def parse_candidate(text: str) -> tuple[str | None, str]:
    """``ROOM|RECEPTACLE`` (or a bare receptacle) as (room, receptacle) text."""
    if text.count("|") > 1:
        raise InputError(f"candidate {text!r} has more than one '|': give ROOM|RECEPTACLE")
    if "|" in text:
        room, _, receptacle = text.partition("|")
        if not words_of(receptacle):
            raise InputError(f"candidate {text!r} names no receptacle after '|'")
        if not words_of(room):
            raise InputError(f"candidate {text!r} names no room before '|': give "
                             f"ROOM|RECEPTACLE, or the receptacle alone")
        return room, receptacle
    if not words_of(text):
        raise InputError(f"empty candidate {text!r}: give ROOM|RECEPTACLE")
    return None, text


def judge(kb: KnowledgeBase, obj: str, candidates: list[str], *,
          model: PlacementModel | None = None) -> list[Judgement]:
    """Judge each candidate place for the object named ``obj``; best first.

    ``candidates`` are ``ROOM|RECEPTACLE`` strings (``kitchen|top_cabinet``), kept
    verbatim in the answer.
    """
    model = model or load_model()
    if not candidates:
        raise InputError("no candidate places given")
    classes = ground_or_fail(kb, obj, kind="object")
    profile = model.profile(kb, obj)
    profile.classes = classes
    profile.dirty = said_dirty(kb, obj)
    results = []
    for candidate in candidates:
        room_text, receptacle_text = parse_candidate(candidate)
        evidence: list[dict[str, Any]] = [{
            "source": "grounding", "detail": f"{obj!r}: " + "; ".join(
                f"{short(str(g.cls))} {g.confidence:.2f}" for g in classes[:3]),
            "value": classes[0].reason}]
        room = None
        if room_text is not None:
            room, room_classes, how = model.match_room(kb, room_text)
            evidence.append({"source": "room", "detail": f"{room_text!r}: {how}",
                             "value": room})
        receptacle, receptacle_classes, how = model.match_receptacle(kb, receptacle_text)
        evidence.append({"source": "receptacle", "detail": f"{receptacle_text!r}: {how}",
                         "value": receptacle})
        places = model.place_classes(kb, room_text, receptacle_text, receptacle_classes)
        storage = model.storage(kb, classes, places, profile.dirty)
        x, more = model.features(kb, profile, room, receptacle, receptacle_classes, storage)
        evidence.extend(more)
        p = model.judge_rows(x)[0]
        verdict = model.verdicts(p[None, :])[0]
        results.append(Judgement(candidate, round(float(p[0]), 3), verdict, evidence,
                                 {v: round(float(q), 3) for v, q in zip(VERDICTS, p,
                                                                        strict=True)}))
    results.sort(key=lambda j: -j.score)
    return results


def place_candidate(kb: KnowledgeBase, place: URIRef) -> str:
    """A map's piece of furniture (or part) as a ``ROOM|RECEPTACLE`` candidate, by the
    names of its class and its room's (``homekb:inRoom``) class: ``kitchen|drawer``."""
    from rdflib import RDF, RDFS

    from homekb.kb.namespaces import HOMEKB, local_name

    lex = lexicon(kb)

    def class_name(node: URIRef) -> str:
        types = sorted((t for t in kb.dataset.objects(node, RDF.type)
                        if isinstance(t, URIRef) and t != OWL.NamedIndividual), key=str)
        if types:
            # "table (piece of furniture)": the qualifier is no part of the name
            return re.sub(r"\s*\([^)]*\)", "", lex.name(types[0])).strip() or lex.name(types[0])
        label = kb.dataset.value(node, RDFS.label)
        return str(label) if label is not None else local_name(str(node))

    room = kb.dataset.value(place, HOMEKB.inRoom)
    return (f"{class_name(room)}|{class_name(place)}" if isinstance(room, URIRef)
            else class_name(place))


def judge_place(kb: KnowledgeBase, obj: URIRef, place: URIRef, *,
                model: PlacementModel | None = None) -> Judgement:
    """Judge a map object where it is: ``place`` is the furniture (or part) it is in
    or on; its room is the place's ``homekb:inRoom``. For ``homekb verify`` on objects
    whose class has no storage axiom."""
    from rdflib import RDF

    types = sorted((t for t in kb.dataset.objects(obj, RDF.type)
                    if isinstance(t, URIRef) and t != OWL.NamedIndividual), key=str)
    name = lexicon(kb).name(types[0]) if types else place_candidate(kb, obj)
    return judge(kb, name, [place_candidate(kb, place)], model=model)[0]


__all__ = ["FEATURES", "Judgement", "PRIORS_FILE", "PlacementModel", "Profile", "VERDICTS",
           "cosine", "judge", "judge_place", "load_model", "parse_candidate", "place_candidate",
           "represent"]
