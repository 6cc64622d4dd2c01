"""Regenerate homekb's placement priors: ``python -m homekb.kb.build_priors``.

Reads, in place (never copied into the project):

* ``housekeep/annotations_trainval.csv`` (Housekeep, MIT): per object, room and
  receptacle, how many of 10 annotators called it a correct, misplaced or
  implausible place. Only the rows of the **train** objects (``split`` column
  ``train``, 110 objects) go into the priors; the 27 ``val`` objects are held out
  for measurement (``bench/bench_language.py``), and Housekeep's test objects are not
  in the data at all.
* ``procthor/receptacles.json`` and ``procthor/placement-annotations.json``
  (ProcTHOR, Apache-2.0): on-receptacle counts of 67 object types on 26 receptacle
  types, and room scores (0/1/2 for kitchens, living rooms, bedrooms, bathrooms) of
  109 types.

Writes ``kb/data/placement_priors.json``: the train objects' vote fractions per
room and receptacle, their feature representations (:func:`represent`), inverse
document frequencies, the ProcTHOR tables mapped to Housekeep's rooms and
receptacles through the ontology, and the placement model of
:mod:`homekb.kb.placement_priors`, fitted on leave-one-object-out features of the
train objects (each train object judged from the other 109, popularity and positive
rate included): a binary logistic model of "correct" with the popularity as offset
(:func:`fit_correct`), a three-way logistic regression on soft labels (the vote
fractions) that splits the rest (:func:`fit`), the storage-axiom threshold, and
per-verdict offsets that maximise macro-F1. Every choice (neighbours, the rank of the
receptacle-type residual's denoising, the "correct" model's target, listwise weight
and regularisation, the threshold, the offsets) is
scored by 10-fold cross-validation over the train objects on those rows, keeping the
one with the best macro-F1 plus the lower bound (gain less one bootstrap standard
error) of its mAP gain over the popularity baseline. Nothing here reads the val
objects' votes.
"""

from __future__ import annotations

import argparse
import csv
import datetime as _dt
import json
import math
import re
import sys
import time
from collections import defaultdict
from pathlib import Path
from typing import Any

import numpy as np
from scipy.optimize import minimize

from homekb.kb.grounding import FURNITURE, ROOMS, ground
from homekb.kb.namespaces import HOMEKB, KNOWROB
from homekb.kb.placement_eval import (
    POSITIVE_VOTES,
    average_precision,
    majority,
    mean_average_precision,
    verdict_scores,
)
from homekb.kb.placement_priors import (
    FEATURES,
    PRIORS_FILE,
    VERDICTS,
    PlacementModel,
    represent,
)
from homekb.kb.store import KnowledgeBase

DEFAULT_DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"
HOUSEKEEP = Path("housekeep") / "annotations_trainval.csv"
PROCTHOR_ON = Path("procthor") / "receptacles.json"
PROCTHOR_ROOMS = Path("procthor") / "placement-annotations.json"

#: ProcTHOR's room columns and the ontology classes they stand for.
PROCTHOR_ROOM_CLASSES = {"inKitchens": KNOWROB.Kitchen, "inLivingRooms": HOMEKB.LivingRoom,
                         "inBedrooms": KNOWROB.BedRoom, "inBathrooms": KNOWROB.BathRoom}
#: Hyper-parameters tried, on leave-one-out train rows only.
NEIGHBOURS = (20, 110)
POWERS = (1.0,)
SHRINKAGE = (0.1,)
#: Ranks of the denoising of the receptacle-type residual tried (see
#: :meth:`PlacementModel.receptacle_residual`; 0: none). On train cross-validation rank
#: 16 and no denoising did worse than 4 and 8 (mAP gain over popularity +0.008 and
#: +0.006 against +0.009 and +0.010) and cost build time, so they are not tried.
RANKS = (4, 8)
L2 = 1e-4
#: "correct" models tried: None (the three-way model alone), or (target, listwise weight)
#: of :func:`fit_correct`.
CORRECT_MODELS: tuple[tuple[str, float, float] | None, ...] = (None, *(
    (target, listwise, l2) for target in ("share", "positive") for listwise in (0.0, 0.5)
    for l2 in (1e-3, 1e-2, 1e-1)))
#: Bootstrap resamples of the train objects for the standard error of a choice's mAP
#: gain over the popularity baseline.
BOOTSTRAP = 200
#: Storage-axiom trust (:meth:`PlacementModel.with_knowledge`), set a priori: the
#: train objects hold none of the classes most axioms are about (perishable food,
#: toiletries), so they cannot say how far to believe them. On their cross-validated
#: rows any trust from 0.4 to 1.0 scores alike once weak matches are left out (mAP
#: 0.8638 to 0.8645, macro-F1 0.6733 to 0.6740, standard error of mAP 0.003), while
#: weak matches cost mAP; 0.8 lets a strong axiom outweigh what the train objects say
#: about classes they do not contain (cheese and milk belong in the fridge, though
#: the most similar train objects go in cabinets).
TRUSTS = (0.8,)
#: Least strengths of a storage-axiom match that moves probabilities, tried.
THRESHOLDS = (0.0, 0.5)
# Two things were checked on these folds and not adopted (2026-12-18, train objects
# only). (1) Averaging the out-of-fold P(correct) of the top configurations by the
# objective does worse than the best alone: mAP gain over popularity +0.0101 (one),
# +0.0099 (two), +0.0076 (three), +0.0087 (five), +0.0082 (eight); choosing on nine folds
# and scoring the tenth, the best alone keeps +0.0090 (0.0034), so selection inflates
# the chosen gain by only about 0.001, while the top three or five give +0.0068 and
# +0.0062. (2) Leaving out, beside the object itself, the train objects that share its
# head word or have cosine > 0.6 to it (near-twins: 42 of the 110 have some), as a test
# for novel objects: the chosen "correct" model (out of fold, axioms left aside) keeps
# +0.0069 (0.0030) on such rows against +0.0102 (0.0034) on the leave-one-out rows;
# fitting it on such rows as well gives +0.0061 (0.0024), so fitting on leave-one-out
# rows stays.
#: Folds of the cross-validation over train objects that scores each choice.
FOLDS = 10


def camel_words(name: str) -> str:
    """``CellPhone`` -> ``cell phone``."""
    return re.sub(r"(?<=[a-z])(?=[A-Z])", " ", name).lower()


def read_housekeep(path: Path) -> dict[str, dict[str, Any]]:
    """Per object: its split and its votes per (room, receptacle)."""
    objects: dict[str, dict[str, Any]] = {}
    with open(path, newline="", encoding="utf-8") as handle:
        for row in csv.DictReader(handle):
            entry = objects.setdefault(row["object"], {"split": row["split"], "votes": {}})
            entry["votes"][(row["room"], row["receptacle"])] = (
                int(row["n_correct"]), int(row["n_misplaced"]), int(row["n_implausible"]))
    return objects


def _groundings(kb: KnowledgeBase, name: str, within: Any) -> list[list[Any]]:
    found = ground(kb, name.replace("_", " "), within) or ground(kb, name.replace("_", " "))
    if not found:
        return []
    top = found[0].confidence
    return [[str(g.cls), g.confidence] for g in found[:3] if g.confidence >= 0.8 * top]


def build_data(kb: KnowledgeBase, data_dir: Path) -> dict[str, Any]:
    """Everything but the fitted model."""
    housekeep = read_housekeep(data_dir / HOUSEKEEP)
    train = sorted(o for o, e in housekeep.items() if e["split"] == "train")
    pairs = sorted({pair for o in train for pair in housekeep[o]["votes"]})
    rooms = sorted({r for r, _ in pairs})
    receptacles = sorted({c for _, c in pairs})
    fractions = []
    for obj in train:
        votes = housekeep[obj]["votes"]
        rows = []
        for pair in pairs:
            v = votes.get(pair, (0, 0, 0))
            total = sum(v) or 1
            rows.append([round(x / total, 3) for x in v])
        fractions.append(rows)
    features = [represent(kb, o.replace("_", " ")) for o in train]

    on_table = json.loads((data_dir / PROCTHOR_ON).read_text(encoding="utf-8"))
    room_table = json.loads((data_dir / PROCTHOR_ROOMS).read_text(encoding="utf-8"))
    counts: dict[str, dict[str, float]] = defaultdict(dict)
    for receptacle, objects in on_table.items():
        for obj, entry in objects.items():
            counts[obj][receptacle] = float(entry["count"])
    on = {obj: {r: round(c / sum(by.values()), 4) for r, c in by.items()}
          for obj, by in counts.items()}
    room_scores = {}
    for obj in room_table["instances"]:
        if not room_table.get("isPickupable", {}).get(obj, False):
            continue  # furniture and structure are receptacles, not objects
        room_scores[obj] = {key: room_table[key][obj] / 2.0 for key in PROCTHOR_ROOM_CLASSES}
    pt_types = sorted(set(on) | set(room_scores))
    pt_features = [represent(kb, camel_words(t)) for t in pt_types]

    documents = features + pt_features
    df: dict[str, int] = defaultdict(int)
    for doc in documents:
        for key in doc:
            df[key] += 1
    n = len(documents)
    idf = {k: round(math.log((1 + n) / (1 + d)) + 1, 4) for k, d in df.items()}

    room_classes = {r: _groundings(kb, r, ROOMS) for r in rooms}
    receptacle_classes = {c: _groundings(kb, c, FURNITURE) for c in receptacles}
    room_map = {}
    for room, classes in room_classes.items():
        for key, cls in PROCTHOR_ROOM_CLASSES.items():
            if any(c == str(cls) and conf >= 0.8 for c, conf in classes):
                room_map[room] = key
    pt_receptacle_classes = {r: _groundings(kb, camel_words(r), FURNITURE) for r in on_table}
    receptacle_map: dict[str, list[str]] = {}
    for rec, classes in receptacle_classes.items():
        mine = {c for c, conf in classes if conf >= 0.7}
        matched = sorted(r for r, theirs in pt_receptacle_classes.items()
                         if mine & {c for c, conf in theirs if conf >= 0.7}
                         or camel_words(r).replace(" ", "_") == rec)
        if matched:
            receptacle_map[rec] = matched
    return {
        "rooms": rooms, "receptacles": receptacles, "pairs": [list(p) for p in pairs],
        "room_classes": room_classes, "receptacle_classes": receptacle_classes,
        "idf": idf, "default_idf": round(math.log(1 + n) + 1, 4),
        "housekeep": {"objects": train, "fractions": fractions, "features": features},
        "procthor": {"types": pt_types, "features": pt_features, "on": on,
                     "rooms": room_scores, "room_map": room_map,
                     "receptacle_map": receptacle_map},
    }


def leave_one_out(kb: KnowledgeBase, model: PlacementModel) -> tuple[np.ndarray, np.ndarray,
                                                                      list[tuple[str, str]]]:
    """Feature rows of every train object and pair, each object judged without itself."""
    rows, targets, keys = [], [], []
    storage_cache: dict[tuple[str, str, str], tuple[float, str | None]] = {}
    rec_classes = {c: _as_groundings(v) for c, v in model.data["receptacle_classes"].items()}
    for i, obj in enumerate(model.objects):
        profile = model.profile(kb, obj.replace("_", " "), exclude=obj,
                                features=model.data["housekeep"]["features"][i])
        for j, (room, rec) in enumerate(model.pairs):
            key = (obj, room, rec)
            if key not in storage_cache:
                places = model.place_classes(kb, room, rec, rec_classes[rec])
                storage_cache[key] = model.storage(kb, profile.classes, places)
            x, _ = model.features(kb, profile, room, rec, rec_classes[rec], storage_cache[key],
                                  explain=False)
            rows.append(x)
            targets.append(model.fractions[i][j])
            keys.append((obj, room))
    return np.array(rows), np.array(targets), keys


def _as_groundings(entries: list[list[Any]]) -> list:
    from rdflib import URIRef

    from homekb.kb.grounding import Grounding

    return [Grounding(URIRef(c), float(conf), "") for c, conf in entries]


def fit(x: np.ndarray, y: np.ndarray, l2: float = L2) -> np.ndarray:
    """Multinomial logistic regression on soft labels; the implausible column is 0."""
    n, d = x.shape
    scale = np.full(d, l2)
    scale[0] = 0.0  # the bias is not penalised

    def loss(flat: np.ndarray) -> tuple[float, np.ndarray]:
        w = np.zeros((d, 3))
        w[:, :2] = flat.reshape(d, 2)
        logits = x @ w
        logits -= logits.max(axis=1, keepdims=True)
        p = np.exp(logits)
        p /= p.sum(axis=1, keepdims=True)
        value = -np.sum(y * np.log(np.clip(p, 1e-12, 1))) / n
        value += 0.5 * float(np.sum(scale[:, None] * w[:, :2] ** 2))
        grad = x.T @ (p - y) / n + scale[:, None] * w
        return value, grad[:, :2].ravel()

    result = minimize(loss, np.zeros(d * 2), jac=True, method="L-BFGS-B",
                      options={"maxiter": 2000})
    w = np.zeros((d, 3))
    w[:, :2] = result.x.reshape(d, 2)
    return w


def fit_correct(x: np.ndarray, y: np.ndarray, groups: np.ndarray, target: str = "positive",
                listwise: float = 0.0, l2: float = L2) -> np.ndarray:
    """Binary logistic model of "correct" on soft labels (``target`` "share": the
    share of annotators who said correct; "positive": whether at least
    :data:`POSITIVE_VOTES` of 10 did) with the place's popularity as an offset
    (:func:`correct_offset`: the weights only add what the other evidence says
    beyond it, and ``l2`` pulls them back to it), plus ``listwise`` times a listwise
    term: within each (object, room) group a softmax over its receptacles should put
    its mass on the positives, which is what ranking a room's receptacles (mAP) asks
    of the score."""
    n, d = x.shape
    offset = correct_offset(x)
    positive = (np.round(y[:, 0] * 10) >= POSITIVE_VOTES).astype(float)
    t = y[:, 0] if target == "share" else positive
    _, gi = np.unique(groups, return_inverse=True)
    count = int(gi.max()) + 1
    totals = np.bincount(gi, positive, count)
    share = np.where(totals[gi] > 0, positive / np.maximum(totals[gi], 1e-9), 0.0)
    covered = np.bincount(gi, share, count)
    n_groups = max(1, int((totals > 0).sum()))
    scale = np.full(d, l2)
    scale[0] = 0.0

    def loss(w: np.ndarray) -> tuple[float, np.ndarray]:
        s = x @ w + offset
        p = 1.0 / (1.0 + np.exp(-s))
        value = -np.mean(t * np.log(np.clip(p, 1e-12, 1)) + (1 - t) * np.log(
            np.clip(1 - p, 1e-12, 1)))
        grad = x.T @ (p - t) / n
        if listwise:
            top = np.full(count, -np.inf)
            np.maximum.at(top, gi, s)
            e = np.exp(s - top[gi])
            z = np.bincount(gi, e, count)
            log_q = s - top[gi] - np.log(z[gi])
            value -= listwise * float(np.sum(share * log_q)) / n_groups
            grad += listwise * x.T @ (e / z[gi] * covered[gi] - share) / n_groups
        value += 0.5 * float(np.sum(scale * w ** 2))
        return value, grad + scale * w

    return minimize(loss, np.zeros(d), jac=True, method="L-BFGS-B",
                    options={"maxiter": 3000}).x


def correct_offset(x: np.ndarray) -> np.ndarray:
    """The logit of each row's popularity (feature ``log_pop_correct``)."""
    return PlacementModel.correct_offset(x)


def _macro_f1(truth: np.ndarray, predicted: np.ndarray) -> float:
    f1s = []
    for v in range(3):
        tp = np.sum((truth == v) & (predicted == v))
        fp = np.sum((truth != v) & (predicted == v))
        fn = np.sum((truth == v) & (predicted != v))
        f1s.append(2 * tp / (2 * tp + fp + fn) if tp else 0.0)
    return float(np.mean(f1s))


def tune_offsets(p: np.ndarray, truth: list[str]) -> tuple[np.ndarray, float]:
    """Per-verdict log offsets that maximise macro-F1 on these rows."""
    logp = np.log(np.clip(p, 1e-12, 1))
    index = np.array([VERDICTS.index(t) for t in truth])
    best, best_f1 = np.zeros(3), -1.0
    grid = np.linspace(-1.5, 1.5, 31)
    for a in grid:
        for b in grid:
            offsets = np.array([a, b, 0.0])
            f1 = _macro_f1(index, (logp + offsets).argmax(axis=1))
            if f1 > best_f1 + 1e-9:
                best, best_f1 = offsets, f1
    return best, best_f1


def map_gain(p: np.ndarray, baseline: np.ndarray, y: np.ndarray,
             keys: list[tuple[str, str]]) -> tuple[float, float]:
    """The mAP gain of scores ``p`` over ``baseline`` and its standard error by a
    bootstrap over objects (:data:`BOOTSTRAP` resamples, fixed seed)."""
    groups: dict[tuple[str, str], list[int]] = defaultdict(list)
    for i, key in enumerate(keys):
        groups[key].append(i)
    by_object: dict[str, list[float]] = defaultdict(list)
    for (obj, _), rows in groups.items():
        flags = [round(y[i, 0] * 10) >= POSITIVE_VOTES for i in rows]
        if any(flags):
            by_object[obj].append(average_precision([p[i] for i in rows], flags)
                                  - average_precision([baseline[i] for i in rows], flags))
    objects = sorted(by_object)
    if not objects:
        return 0.0, 0.0
    gain = float(np.mean([d for o in objects for d in by_object[o]]))
    rng = np.random.default_rng(0)
    resampled = []
    for _ in range(BOOTSTRAP):
        chosen = rng.integers(0, len(objects), len(objects))
        resampled.append(np.mean([d for i in chosen for d in by_object[objects[i]]]))
    return gain, float(np.std(resampled))


def scores_of(p: np.ndarray, y: np.ndarray, keys: list[tuple[str, str]],
              offsets: np.ndarray) -> dict[str, float]:
    """mAP and verdict scores of probabilities ``p`` on rows with vote fractions ``y``."""
    truth = [majority(tuple(round(v * 10) for v in row)) for row in y]
    adjusted = np.log(np.clip(p, 1e-12, 1.0)) + offsets
    predicted = [VERDICTS[int(i)] for i in adjusted.argmax(axis=1)]
    rows = [(o, r, float(s), round(t[0] * 10) >= POSITIVE_VOTES)
            for (o, r), s, t in zip(keys, p[:, 0], y, strict=True)]
    m, groups = mean_average_precision(rows)
    return {"map": m, "groups": groups, **verdict_scores(truth, predicted)}


def evaluate(model: PlacementModel, x: np.ndarray, y: np.ndarray,
             keys: list[tuple[str, str]], knowledge: bool = False) -> dict[str, float]:
    """mAP and verdict scores of the model (with ``knowledge``: and the storage axioms)
    on feature rows with known vote fractions."""
    p = model.judge_rows(x) if knowledge else model.probabilities(x)
    return scores_of(p, y, keys, model.offsets)


def cross_validate(data: dict[str, Any], x: np.ndarray, y: np.ndarray,
                   keys: list[tuple[str, str]], correct: tuple[str, float, float] | None,
                   trusts: tuple[float, ...], three_way: dict[int, Any] | None = None,
                   thresholds: tuple[float, ...] = (0.0,)) -> list[dict[str, Any]]:
    """Out-of-fold probabilities of the model (three-way; with ``correct`` = (target,
    listwise weight) also the binary "correct" model) by :data:`FOLDS`-fold
    cross-validation over train objects, on leave-one-out feature rows; for each
    storage-axiom trust, the scores with verdict offsets tuned on those out-of-fold
    rows."""
    objects = sorted({o for o, _ in keys})
    fold_of = {o: i % FOLDS for i, o in enumerate(np.random.default_rng(0).permutation(
        objects))}
    folds = np.array([fold_of[o] for o, _ in keys])
    groups = np.array([hash(k) for k in keys])
    p = np.zeros((len(x), 3))
    for f in range(min(FOLDS, len(objects))):
        train, test = folds != f, folds == f
        if not test.any():
            continue
        if three_way is None:
            three_way = {}
        if f not in three_way:
            three_way[f] = fit(x[train], y[train]).tolist()
        fold_model = {"weights": three_way[f], "correct_weights": None}
        if correct is not None:
            fold_model["correct_weights"] = fit_correct(x[train], y[train], groups[train],
                                                        *correct).tolist()
        p[test] = PlacementModel({**data, "model": {**data["model"], **fold_model}}
                                 ).probabilities(x[test])
    truth = [majority(tuple(round(v * 10) for v in row)) for row in y]
    results = []
    for trust in trusts:
        for threshold in thresholds:
            model = PlacementModel({**data, "model": {
                **data["model"], "knowledge_trust": trust, "knowledge_threshold": threshold,
                "weights": np.zeros((x.shape[1], 3))}})
            q = model.with_knowledge(x, p)
            offsets, _ = tune_offsets(q, truth)
            results.append({"trust": trust, "threshold": threshold, "offsets": offsets, "p": q,
                            "scores": scores_of(q, y, keys, offsets)})
    return results


def build(data_dir: Path, output: Path, log: Any = sys.stderr,
          grid: list[tuple[Any, ...]] | None = None) -> dict[str, Any]:
    """Build, fit and write the priors file; returns its content. ``grid`` lists the
    (neighbours, power, shrinkage[, residual rank]) to try (default: every combination
    of :data:`NEIGHBOURS`, :data:`POWERS`, :data:`SHRINKAGE` and :data:`RANKS`; the rank
    is 0 when not given); for each, the
    "correct" models of :data:`CORRECT_MODELS` and the trusts of :data:`TRUSTS` are
    scored by cross-validation over train objects, and the one with the best sum of
    macro-F1 and the lower bound (gain less one bootstrap standard error) of its mAP
    gain over the popularity baseline is refitted on all train rows."""
    started = time.perf_counter()
    kb = KnowledgeBase()
    data = build_data(kb, data_dir)
    print(f"read {len(data['housekeep']['objects'])} train objects, "
          f"{len(data['pairs'])} room-receptacles, {len(data['procthor']['types'])} ProcTHOR "
          f"types ({time.perf_counter() - started:.1f} s)", file=log)
    best: dict[str, Any] | None = None
    if grid is None:
        grid = [(k, p, a, r) for k in NEIGHBOURS for p in POWERS for a in SHRINKAGE
                for r in RANKS]
    for k, power, shrinkage, rank in (tuple(g) if len(g) == 4 else (*g, 0) for g in grid):
        data["model"] = {"neighbours": k, "power": power, "shrinkage": shrinkage,
                         "residual_rank": rank}
        x, y, keys = leave_one_out(kb, PlacementModel(data))
        popularity = np.exp(x[:, FEATURES.index("log_pop_correct")])
        cache: dict[int, Any] = {}
        for correct in CORRECT_MODELS:
            for result in cross_validate(data, x, y, keys, correct, TRUSTS, cache,
                                         THRESHOLDS):
                scores = result["scores"]
                name = "three-way only" if correct is None else (
                    f"correct by {correct[0]}, listwise {correct[1]:g}, l2 {correct[2]:g}")
                print(f"  k={k:3d} power={power:.0f} shrinkage={shrinkage:.2f} rank={rank} {name}, "
                      f"trust {result['trust']:.1f} from {result['threshold']:.1f}: CV mAP "
                      f"{scores['map']:.4f}, macro-F1 {scores['macro_f1']:.4f}, accuracy "
                      f"{scores['accuracy']:.4f}",
                      file=log)
                gain, error = map_gain(result["p"][:, 0], popularity, y, keys)
                result.update(gain=gain, error=error)
                print(f"    mAP gain over popularity {gain:+.4f} +- {error:.4f}", file=log)
                objective = gain - error + scores["macro_f1"]
                if best is None or objective > best["objective"] + 1e-9:
                    best = {"objective": objective, "x": x, "y": y, "keys": keys,
                            "correct": correct, "model": dict(data["model"]), **result}
    assert best is not None
    x, y, keys = best["x"], best["y"], best["keys"]
    data["model"] = dict(best["model"])
    data["model"]["weights"] = [[round(v, 5) for v in row] for row in fit(x, y).tolist()]
    if best["correct"] is not None:
        groups = np.array([hash(k) for k in keys])
        data["model"]["correct_weights"] = [round(v, 5) for v in fit_correct(
            x, y, groups, *best["correct"]).tolist()]
        data["model"]["correct_model"] = dict(zip(("target", "listwise", "l2"),
                                                  best["correct"], strict=True))
    data["model"]["knowledge_trust"] = best["trust"]
    data["model"]["knowledge_threshold"] = best["threshold"]
    data["model"]["verdict_offsets"] = [round(float(v), 3) for v in best["offsets"]]
    data["model"]["features"] = list(FEATURES)
    data["model"]["train_cross_validated"] = {k: round(float(v), 4)
                                              for k, v in best["scores"].items()}
    data["model"]["train_map_gain_over_popularity"] = {
        "gain": round(best["gain"], 4), "standard_error": round(best["error"], 4)}
    without = cross_validate(data, x, y, keys, best["correct"], (0.0,))[0]["scores"]
    three_way = cross_validate(data, x, y, keys, None, (best["trust"],), None,
                               (best["threshold"],))[0]["scores"]
    data["model"]["train_cross_validated_three_way"] = {
        k: round(float(v), 4) for k, v in three_way.items()}
    data["model"]["train_cross_validated_without_axioms"] = {
        k: round(float(v), 4) for k, v in without.items()}
    popularity = np.exp(x[:, FEATURES.index("log_pop_correct")])
    baseline = [(o, r, float(s), round(t[0] * 10) >= POSITIVE_VOTES)
                for (o, r), s, t in zip(keys, popularity, y, strict=True)]
    data["model"]["train_popularity_baseline_map"] = round(
        mean_average_precision(baseline)[0], 4)
    print(f"  chosen: CV mAP {best['scores']['map']:.4f}, macro-F1 "
          f"{best['scores']['macro_f1']:.4f}; without the axioms: {without['map']:.4f} / "
          f"{without['macro_f1']:.4f}; popularity baseline (leave-one-out) mAP "
          f"{data['model']['train_popularity_baseline_map']:.4f}", file=log)
    data["generated_by"] = "python -m homekb.kb.build_priors"
    data["generated"] = _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%d %H:%M UTC")
    data["sources"] = {
        "housekeep": {"file": str(HOUSEKEEP), "project": "Housekeep (yashkant/housekeep)",
                      "license": "MIT",
                      "used": "rows of the train objects only (split = train); the val "
                              "objects are held out for measurement, the test objects are "
                              "not in the data"},
        "procthor": {"files": [str(PROCTHOR_ON), str(PROCTHOR_ROOMS)],
                     "project": "ProcTHOR (allenai/procthor)", "license": "Apache-2.0"},
    }
    ordered = {key: data[key] for key in ("generated_by", "generated", "sources", "model")}
    ordered.update({k: v for k, v in data.items() if k not in ordered})
    output.parent.mkdir(parents=True, exist_ok=True)
    output.write_text(json.dumps(ordered, separators=(",", ":")) + "\n", encoding="utf-8")
    print(f"chose k={best['model']['neighbours']} power={best['model']['power']:.0f} "
          f"shrinkage={best['model']['shrinkage']} residual rank "
          f"{best['model']['residual_rank']}; wrote "
          f"{output} ({output.stat().st_size // 1024} kB, {time.perf_counter() - started:.1f} s)",
          file=log)
    return ordered


def main(argv: list[str] | None = None) -> int:
    """Command-line entry point."""
    parser = argparse.ArgumentParser(prog="python -m homekb.kb.build_priors",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", type=Path, default=DEFAULT_DATA,
                        help=f"the shared data folder (default: {DEFAULT_DATA})")
    parser.add_argument("--output", type=Path, default=PRIORS_FILE,
                        help=f"where to write (default: {PRIORS_FILE})")
    args = parser.parse_args(argv)
    if not (args.data / HOUSEKEEP).is_file():
        print(f"error: no Housekeep annotations at {args.data / HOUSEKEEP}", file=sys.stderr)
        return 2
    build(args.data, args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
