"""Metrics for placement judgement, by the Housekeep protocol.

* Ranking: for each object and each room, the room's receptacles are ranked by
  score; the positives are the receptacles at least 6 of 10 annotators called a
  correct place (:data:`POSITIVE_VOTES`); average precision per (object, room) with
  at least one positive, and their mean (mAP).
* Verdicts: three-way (correct, misplaced, implausible) against the annotators'
  majority vote; a tie goes to the verdict earlier in :data:`VERDICTS` order of
  the tie-break (:func:`majority`); accuracy and macro-F1 over the three.

>>> average_precision([0.9, 0.5, 0.1], [True, False, True])
0.8333333333333333
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence

VERDICTS = ("correct", "misplaced", "implausible")
POSITIVE_VOTES = 6
#: Order in which ties of the majority vote are broken: the middle verdict first, as
#: a tie between "correct" and "implausible" (or with "misplaced") is a split
#: judgement, which is what "misplaced" (found there, but does not belong) means.
TIE_ORDER = ("misplaced", "correct", "implausible")


def majority(votes: Sequence[int]) -> str:
    """The majority verdict of (n_correct, n_misplaced, n_implausible)."""
    best = max(votes)
    tied = [VERDICTS[i] for i, v in enumerate(votes) if v == best]
    if len(tied) == 1:
        return tied[0]
    if "correct" in tied and "implausible" in tied:
        return "misplaced"  # a split judgement
    return next(v for v in TIE_ORDER if v in tied)


def average_precision(scores: Sequence[float], positives: Sequence[bool]) -> float:
    """Average precision of a ranking by ``scores`` (ties broken by input order)."""
    order = sorted(range(len(scores)), key=lambda i: -scores[i])
    hits, total, count = 0, 0.0, sum(bool(p) for p in positives)
    if count == 0:
        return float("nan")
    for rank, i in enumerate(order, 1):
        if positives[i]:
            hits += 1
            total += hits / rank
    return total / count


def mean_average_precision(rows: Sequence[tuple[str, str, float, bool]]) -> tuple[float, int]:
    """mAP over (object, room) groups of rows (object, room, score, positive); also the
    number of groups that had a positive."""
    groups: dict[tuple[str, str], tuple[list[float], list[bool]]] = defaultdict(
        lambda: ([], []))
    for obj, room, score, positive in rows:
        scores, flags = groups[(obj, room)]
        scores.append(score)
        flags.append(positive)
    values = [average_precision(s, f) for s, f in groups.values() if any(f)]
    return (sum(values) / len(values) if values else float("nan")), len(values)


def verdict_scores(truth: Sequence[str], predicted: Sequence[str]) -> dict[str, float]:
    """Accuracy, macro-F1 and per-verdict F1 of predicted verdicts."""
    result: dict[str, float] = {}
    f1s = []
    for verdict in VERDICTS:
        tp = sum(t == verdict and p == verdict for t, p in zip(truth, predicted, strict=True))
        fp = sum(t != verdict and p == verdict for t, p in zip(truth, predicted, strict=True))
        fn = sum(t == verdict and p != verdict for t, p in zip(truth, predicted, strict=True))
        precision = tp / (tp + fp) if tp + fp else 0.0
        recall = tp / (tp + fn) if tp + fn else 0.0
        f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
        result[f"f1_{verdict}"] = f1
        f1s.append(f1)
    result["macro_f1"] = sum(f1s) / len(f1s)
    result["accuracy"] = (sum(t == p for t, p in zip(truth, predicted, strict=True))
                          / len(truth) if truth else float("nan"))
    return result


__all__ = ["POSITIVE_VOTES", "TIE_ORDER", "VERDICTS", "average_precision", "majority",
           "mean_average_precision", "verdict_scores"]
