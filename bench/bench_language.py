"""Benchmark of grounding, placement judgement and preferences; writes the "Grounding and
placement" section of bench/RESULTS.md.

* Grounding: top-1 accuracy and time per phrase on tests/language/grounding_corpus.yaml
  (after start-up: lexicon and WordNet anchors built once), and how many object names
  of Housekeep and ProcTHOR (names only) ground at all, with and without WordNet.
* Placement (``homekb belongs``): Housekeep's protocol on the **val** objects, which the
  priors never saw (kb/data/placement_priors.json holds train objects only): mAP of
  ranking each room's receptacles (positives: >= 6 of 10 annotators said correct) and
  three-way verdict accuracy and macro-F1 against the majority vote, beside a baseline
  that uses receptacle popularity over the train objects alone.
* Preferences (``homekb prefer``): accuracy on tests/language/preference_scenarios.yaml.

Run: ``.venv/bin/python bench/bench_language.py`` (needs ../shared/data for placement).
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

from results import machine_line, write_section  # noqa: E402

from homekb.kb.build_priors import (  # noqa: E402
    DEFAULT_DATA,
    HOUSEKEEP,
    _as_groundings,
    map_gain,
    read_housekeep,
)
from homekb.kb.grounding import ground, lexicon  # noqa: E402
from homekb.kb.namespaces import short  # noqa: E402
from homekb.kb.placement_eval import (  # noqa: E402
    POSITIVE_VOTES,
    majority,
    mean_average_precision,
    verdict_scores,
)
from homekb.kb.placement_priors import VERDICTS, judge, load_model  # noqa: E402
from homekb.kb.preferences import prefer  # noqa: E402
from homekb.kb.store import KnowledgeBase  # noqa: E402
from homekb.kb.wordnet import WordNet, find_database  # noqa: E402

TESTS = ROOT / "tests" / "language"


def percentile(values: list[float], q: float) -> float:
    return float(np.percentile(values, q)) if values else float("nan")


def bench_grounding(kb: KnowledgeBase) -> tuple[list[str], dict]:
    corpus = yaml.safe_load((TESTS / "grounding_corpus.yaml").read_text())["phrases"]
    started = time.perf_counter()
    lex = lexicon(kb)
    lex.anchors()
    startup = time.perf_counter() - started
    times, hits, misses = [], 0, []
    for entry in corpus:
        t = time.perf_counter()
        found = ground(kb, entry["text"])
        times.append(time.perf_counter() - t)
        best = short(str(found[0].cls)) if found else None
        if best in entry["expect"]:
            hits += 1
        else:
            misses.append(f"{entry['text']!r} -> {best}")
    wordnet_only = [e for e in corpus if e.get("wordnet")]
    wn_hits = sum(1 for e in wordnet_only if (g := ground(kb, e["text"]))
                  and short(str(g[0].cls)) in e["expect"])
    no_wordnet = sum(1 for e in corpus if (g := ground(kb, e["text"], wordnet=False))
                     and short(str(g[0].cls)) in e["expect"])
    # coverage of real object names (names only; no votes are read)
    names = sorted(read_housekeep(DEFAULT_DATA / HOUSEKEEP)) if (DEFAULT_DATA / HOUSEKEEP
                                                                 ).is_file() else []
    coverage = {}
    for label, wordnet in (("ontology only", False), ("ontology + WordNet", True)):
        t = time.perf_counter()
        grounded = sum(1 for n in names if ground(kb, n.replace("_", " "), wordnet=wordnet))
        coverage[label] = (grounded, len(names), (time.perf_counter() - t) / max(1, len(names)))
    # the WordNet reader itself
    root = find_database()
    reader = {}
    if root is not None:
        t = time.perf_counter()
        wn = WordNet(root)
        reader["open_ms"] = (time.perf_counter() - t) * 1000
        words = ["frisbee", "mug", "tennis_ball", "dumbbell", "toothbrush", "knife", "spatula",
                 "washcloth", "lantern", "treadmill"] * 20
        t = time.perf_counter()
        for w in words:
            for s in wn.synsets(w):
                wn.hypernym_closure(s.offset)
        reader["lookup_ms"] = (time.perf_counter() - t) * 1000 / len(words)
    lines = [
        f"Grounding corpus (`tests/language/grounding_corpus.yaml`, {len(corpus)} phrases "
        f"written for homekb, expected classes given): **top-1 accuracy {hits}/{len(corpus)} "
        f"= {hits / len(corpus):.1%}**; the {len(wordnet_only)} phrases whose words the "
        f"ontology lacks: {wn_hits}/{len(wordnet_only)} through WordNet. Without WordNet "
        f"(ontology only): {no_wordnet}/{len(corpus)}.",
        "",
        "| measure | value | target |",
        "|---|---|---|",
        f"| start-up: lexicon + WordNet sense anchors | {startup * 1000:.0f} ms | |",
        f"| grounding per phrase, median | {statistics.median(times) * 1000:.2f} ms | |",
        f"| grounding per phrase, p95 | {percentile(times, 95) * 1000:.2f} ms | < 20 ms |",
        f"| grounding per phrase, max | {max(times) * 1000:.2f} ms | < 20 ms "
        f"{'ok' if max(times) < 0.02 else 'MISSED'} |",
    ]
    for label, (grounded, total, per) in coverage.items():
        lines.append(f"| Housekeep object names (137, train + val) that ground, {label} | "
                     f"{grounded}/{total} ({per * 1000:.2f} ms each) | |")
    if reader:
        lines.append(f"| WordNet reader: open (mmap of index.noun, data.noun) | "
                     f"{reader['open_ms']:.2f} ms | |")
        lines.append(f"| WordNet reader: synsets + hypernym closure of a word | "
                     f"{reader['lookup_ms']:.3f} ms | |")
    if misses:
        lines += ["", "Misses: " + "; ".join(misses) + "."]
    return lines, {"accuracy": hits / len(corpus), "max_ms": max(times) * 1000}


def bench_placement(kb: KnowledgeBase) -> tuple[list[str], dict]:
    path = DEFAULT_DATA / HOUSEKEEP
    if not path.is_file():
        return ["Placement: skipped (no ../shared/data/housekeep)."], {}
    model = load_model()
    housekeep = read_housekeep(path)
    val = sorted(o for o, e in housekeep.items() if e["split"] == "val")
    assert not set(val) & set(model.objects), "val objects must not be in the priors"
    receptacle_classes = {c: _as_groundings(v) for c, v in model.data["receptacle_classes"].items()}
    ours, base, truth, predicted, baseline = [], [], [], [], []
    plain, plain_predicted, rate, shares = [], [], [], []
    started = time.perf_counter()
    for obj in val:
        profile = model.profile(kb, obj.replace("_", " "))
        rows = [model.features(kb, profile, room, rec, receptacle_classes[rec], explain=False)[0]
                for room, rec in model.pairs]
        p_model = model.probabilities(np.array(rows))
        p = model.with_knowledge(np.array(rows), p_model)
        verdicts, model_verdicts = model.verdicts(p), model.verdicts(p_model)
        for j, pair in enumerate(model.pairs):
            votes = housekeep[obj]["votes"][pair]
            positive = votes[0] >= POSITIVE_VOTES
            ours.append((obj, pair[0], float(p[j, 0]), positive))
            plain.append((obj, pair[0], float(p_model[j, 0]), positive))
            plain_predicted.append(model_verdicts[j])
            base.append((obj, pair[0], float(model.popularity[j, 0]), positive))
            rate.append((obj, pair[0], float(model.positive_rate[j]), positive))
            shares.append([v / (sum(votes) or 1) for v in votes])
            truth.append(majority(votes))
            predicted.append(verdicts[j])
            baseline.append(VERDICTS[int(np.argmax(model.popularity[j]))])
    seconds = time.perf_counter() - started
    m_ours, groups = mean_average_precision(ours)
    m_base, _ = mean_average_precision(base)
    m_plain, _ = mean_average_precision(plain)
    m_rate, _ = mean_average_precision(rate)
    val_gain, val_error = map_gain(np.array([r[2] for r in ours]), np.array([r[2] for r in base]),
                                   np.array(shares), [(r[0], r[1]) for r in ours])
    s_ours, s_base = verdict_scores(truth, predicted), verdict_scores(truth, baseline)
    s_plain = verdict_scores(truth, plain_predicted)
    t = time.perf_counter()
    for _ in range(20):
        judge(kb, "cup", ["kitchen|top_cabinet", "kitchen|fridge", "bathroom|toilet"],
              model=model)
    per_request = (time.perf_counter() - t) / 20
    fitted = model.data["model"]
    cv_axioms = fitted["train_cross_validated"]
    cv = fitted.get("train_cross_validated_without_axioms", cv_axioms)
    correct = fitted.get("correct_model")
    gain = fitted.get("train_map_gain_over_popularity", {"gain": float("nan"),
                                                         "standard_error": float("nan")})
    how = (f"P(correct) by a logistic model with the popularity as offset "
           f"(target: {correct['target']}, listwise weight {correct['listwise']:g}, "
           f"l2 {correct['l2']:g}), the rest split by the three-way model"
           if correct else "three-way logistic model")
    counts = {v: truth.count(v) for v in VERDICTS}
    lines = [
        f"Placement (`homekb belongs`) on the Housekeep **val** objects ({len(val)} objects x "
        f"{len(model.pairs)} room-receptacles = {len(truth)} judgements; majority votes: "
        + ", ".join(f"{v} {n}" for v, n in counts.items())
        + f"). Priors from the {len(model.objects)} train objects only "
        f"(`python -m homekb.kb.build_priors`; {how}; k={model.k}, power={model.power:g}, "
        f"shrinkage={model.shrinkage:g}, receptacle-type residual denoised to rank "
        f"{model.rank}, storage-axiom trust {model.trust:g} for matches "
        f"of strength >= {model.strong:g}; choices by 10-fold cross-validation over the "
        f"train objects on leave-one-out features). mAP over the {groups} (object, room) "
        f"pairs with a positive.",
        "",
        "| measure | homekb (model + storage axioms) | fitted model alone | popularity "
        "baseline | target |",
        "|---|---|---|---|---|",
        f"| mAP, ranking receptacles within a room | {m_ours:.3f} | {m_plain:.3f} | "
        f"{m_base:.3f} | above baseline: {'ok' if m_ours > m_base else 'MISSED'} |",
        f"| verdict macro-F1 | {s_ours['macro_f1']:.3f} | {s_plain['macro_f1']:.3f} | "
        f"{s_base['macro_f1']:.3f} | > 0.6: {'ok' if s_ours['macro_f1'] > 0.6 else 'MISSED'} |",
        f"| verdict accuracy | {s_ours['accuracy']:.3f} | {s_plain['accuracy']:.3f} | "
        f"{s_base['accuracy']:.3f} | |",
        "| F1 correct / misplaced / implausible | "
        + " / ".join(f"{s_ours[f'f1_{v}']:.3f}" for v in VERDICTS) + " | "
        + " / ".join(f"{s_plain[f'f1_{v}']:.3f}" for v in VERDICTS) + " | "
        + " / ".join(f"{s_base[f'f1_{v}']:.3f}" for v in VERDICTS) + " | |",
        f"| val mAP gain over popularity (bootstrap standard error over objects) | "
        f"{val_gain:+.4f} ({val_error:.4f}) | | | |",
        f"| train cross-validated mAP gain over popularity | {gain['gain']:+.4f} "
        f"({gain['standard_error']:.4f}) | | | |",
        f"| train cross-validated mAP / macro-F1 (for reference) | {cv_axioms['map']:.3f} / "
        f"{cv_axioms['macro_f1']:.3f} | {cv['map']:.3f} / {cv['macro_f1']:.3f} | "
        f"{fitted.get('train_popularity_baseline_map', float('nan')):.3f} (mAP) | |",
        f"| mAP ranking by the train positive rate alone (a second baseline) | | | "
        f"{m_rate:.3f} | |",
        f"| judging one object's 128 places | {seconds / len(val) * 1000:.0f} ms | | | |",
        f"| `judge` with 3 candidates (grounding included) | {per_request * 1000:.1f} ms | | "
        f"| < 20 ms {'ok' if per_request < 0.02 else 'MISSED'} |",
        "",
        "The baseline ranks by the share of annotators who called the room-receptacle "
        "correct over all train objects and gives each place its majority verdict over "
        "them. Ties of the majority vote count as misplaced (`placement_eval.TIE_ORDER`). "
        "The positive rate is the share of train objects for which at least 6 of 10 "
        "annotators called the room-receptacle correct (smoothed towards its mean share); "
        "it is one of the model's inputs. Train numbers: 10-fold "
        "cross-validation over the train objects, each object's features from the others "
        "(popularity included).",
    ]
    return lines, {"map": m_ours, "map_baseline": m_base, "macro_f1": s_ours["macro_f1"]}


def bench_preferences(kb: KnowledgeBase) -> tuple[list[str], dict]:
    scenarios = yaml.safe_load((TESTS / "preference_scenarios.yaml").read_text())["scenarios"]
    right = total = 0
    times = []
    for scenario in scenarios:
        t = time.perf_counter()
        placements = prefer(kb, scenario["receptacles"], scenario["examples"],
                            list(scenario["expect"]))
        times.append((time.perf_counter() - t) / len(placements))
        for p in placements:
            total += 1
            right += p.receptacle == scenario["expect"][p.object]
    lines = [f"Preferences (`homekb prefer`, `tests/language/preference_scenarios.yaml`, "
             f"{len(scenarios)} scenarios written for homekb): **{right}/{total} objects "
             f"placed as expected ({right / total:.1%})**, "
             f"{statistics.mean(times) * 1000:.1f} ms per object."]
    return lines, {"accuracy": right / total}


def main() -> int:
    kb = KnowledgeBase()
    grounding, g = bench_grounding(kb)
    placement, p = bench_placement(kb)
    preferences, f = bench_preferences(kb)
    body = "\n".join([machine_line(), "",
                      "Command: `.venv/bin/python bench/bench_language.py`.", "",
                      *grounding, "", *placement, "", *preferences])
    write_section("Grounding and placement", body)
    print(body)
    return 0


if __name__ == "__main__":
    sys.exit(main())
