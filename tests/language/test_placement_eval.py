"""The Housekeep metrics (homekb.kb.placement_eval) and the priors build script."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest

from homekb.kb.build_priors import build, fit, read_housekeep
from homekb.kb.placement_eval import (
    average_precision,
    majority,
    mean_average_precision,
    verdict_scores,
)
from homekb.kb.placement_priors import FEATURES, PlacementModel, judge
from homekb.kb.store import KnowledgeBase


def test_average_precision() -> None:
    assert average_precision([0.9, 0.8, 0.1], [True, True, False]) == 1.0
    assert average_precision([0.9, 0.5, 0.1], [False, False, True]) == pytest.approx(1 / 3)
    m, groups = mean_average_precision([("a", "k", 0.9, True), ("a", "k", 0.1, False),
                                        ("a", "b", 0.5, False), ("b", "k", 0.2, True),
                                        ("b", "k", 0.4, False)])
    assert groups == 2 and m == pytest.approx((1.0 + 0.5) / 2)


def test_majority_and_ties() -> None:
    assert majority((7, 2, 1)) == "correct"
    assert majority((1, 2, 7)) == "implausible"
    assert majority((4, 4, 2)) == "misplaced"
    assert majority((4, 2, 4)) == "misplaced"


def test_verdict_scores() -> None:
    scores = verdict_scores(["correct", "misplaced", "implausible", "correct"],
                            ["correct", "implausible", "implausible", "correct"])
    assert scores["accuracy"] == 0.75
    assert scores["f1_correct"] == 1.0 and scores["f1_misplaced"] == 0.0
    assert scores["macro_f1"] == pytest.approx((1 + 0 + 2 / 3) / 3)


def test_fit_recovers_a_separable_rule() -> None:
    import numpy as np

    rng = np.random.default_rng(0)
    x = np.column_stack([np.ones(300), rng.uniform(-1, 1, 300)])
    y = np.zeros((300, 3))
    y[x[:, 1] > 0.3, 0] = 1
    y[(x[:, 1] <= 0.3) & (x[:, 1] > -0.3), 1] = 1
    y[x[:, 1] <= -0.3, 2] = 1
    w = fit(x, y, l2=1e-6)
    logits = x @ w
    assert (logits.argmax(axis=1) == y.argmax(axis=1)).mean() > 0.9


def tiny_data(root: Path) -> Path:
    rows = ["object,split,room,receptacle,n_correct,n_misplaced,n_implausible,raw_ranks"]
    votes = {"cup": (8, 1, 1, 1, 2, 7), "plate": (7, 2, 1, 0, 3, 7), "towel": (1, 2, 7, 8, 1, 1),
             "soap": (0, 3, 7, 9, 1, 0), "sponge": (5, 3, 2, 5, 3, 2)}
    for obj, v in votes.items():
        split = "val" if obj == "sponge" else "train"
        rows.append(f"{obj},{split},kitchen,top_cabinet,{v[0]},{v[1]},{v[2]},0")
        rows.append(f"{obj},{split},bathroom,shelf,{v[3]},{v[4]},{v[5]},0")
    (root / "housekeep").mkdir(parents=True)
    (root / "housekeep" / "annotations_trainval.csv").write_text("\n".join(rows) + "\n")
    (root / "procthor").mkdir()
    (root / "procthor" / "receptacles.json").write_text(json.dumps(
        {"ShelvingUnit": {"Cup": {"count": 3, "p": 0.5}, "Towel": {"count": 3, "p": 0.5}}}))
    columns = ["inKitchens", "inLivingRooms", "inBedrooms", "inBathrooms"]
    table = {"instances": {"Cup": 3, "Towel": 2}, "isPickupable": {"Cup": True, "Towel": True}}
    for column, cup, towel in zip(columns, (2, 0, 0, 0), (0, 0, 0, 2), strict=True):
        table[column] = {"Cup": cup, "Towel": towel}
    (root / "procthor" / "placement-annotations.json").write_text(json.dumps(table))
    return root


def test_build_on_tiny_data(tmp_path: Path) -> None:
    data_dir = tiny_data(tmp_path / "data")
    output = tmp_path / "priors.json"
    log = io.StringIO()
    content = build(data_dir, output, log=log, grid=[(2, 1.0, 0.0)])
    assert "chose k=2" in log.getvalue()
    saved = json.loads(output.read_text())
    assert saved["housekeep"]["objects"] == ["cup", "plate", "soap", "towel"]  # not sponge
    assert saved["sources"]["housekeep"]["used"].startswith("rows of the train objects only")
    assert len(saved["model"]["weights"]) == len(FEATURES)
    assert saved["procthor"]["room_map"] == {"bathroom": "inBathrooms", "kitchen": "inKitchens"}
    assert saved["procthor"]["receptacle_map"] == {"shelf": ["ShelvingUnit"]}
    model = PlacementModel(content)
    ranked = judge(KnowledgeBase(), "mug", ["kitchen|top_cabinet", "bathroom|shelf"],
                   model=model)
    assert ranked[0].candidate == "kitchen|top_cabinet"
    assert read_housekeep(data_dir / "housekeep" / "annotations_trainval.csv")["sponge"][
        "split"] == "val"


def test_fit_correct_adds_to_the_popularity_offset() -> None:
    import numpy as np

    from homekb.kb.build_priors import fit_correct

    rng = np.random.default_rng(1)
    n = 400
    popularity = rng.uniform(0.1, 0.6, n)
    signal = rng.uniform(-1, 1, n)
    x = np.zeros((n, len(FEATURES)))
    x[:, 0] = 1.0
    x[:, FEATURES.index("log_pop_correct")] = np.log(popularity)
    x[:, FEATURES.index("similarity")] = signal
    share = 1 / (1 + np.exp(-(np.log(popularity / (1 - popularity)) + 2 * signal)))
    y = np.column_stack([share, (1 - share) / 2, (1 - share) / 2])
    groups = np.arange(n) // 8
    w = fit_correct(x, y, groups, "share", 0.5, 1e-6)
    assert w[FEATURES.index("similarity")] > 1.0  # what the offset does not explain
    strong = fit_correct(x, y, groups, "share", 0.0, 10.0)
    assert abs(strong[FEATURES.index("similarity")]) < 0.1  # pulled back to popularity


def test_map_gain_over_a_baseline() -> None:
    import numpy as np

    from homekb.kb.build_priors import map_gain

    keys = [("a", "k"), ("a", "k"), ("b", "k"), ("b", "k")]
    y = np.array([[0.8, 0.1, 0.1], [0.1, 0.1, 0.8]] * 2)
    gain, error = map_gain(np.array([0.9, 0.1, 0.9, 0.1]), np.array([0.1, 0.9, 0.1, 0.9]),
                           y, keys)
    assert gain == pytest.approx(0.5) and error == pytest.approx(0.0)


def test_leave_one_out_popularity_leaves_the_object_out() -> None:
    model = PlacementModel(json.loads(
        (Path(__file__).resolve().parents[2] / "kb" / "data" / "placement_priors.json"
         ).read_text()))
    obj = model.objects[0]
    kb = KnowledgeBase()
    left_out = model.profile(kb, obj.replace("_", " "), exclude=obj)
    n = len(model.objects)
    expected = (model.fractions.sum(axis=0) - model.fractions[0]) / (n - 1)
    assert left_out.popularity == pytest.approx(expected)
    assert model.profile(kb, obj.replace("_", " ")).popularity is model.popularity


def test_storage_boost_only_for_strong_matches() -> None:
    import numpy as np

    data = json.loads((Path(__file__).resolve().parents[2] / "kb" / "data"
                       / "placement_priors.json").read_text())
    data["model"].update(knowledge_trust=0.5, knowledge_threshold=0.5)
    model = PlacementModel(data)
    x = np.zeros((2, len(FEATURES)))
    x[:, FEATURES.index("storage")] = [0.3, 0.8]
    p = model.with_knowledge(x, np.array([[0.2, 0.4, 0.4]] * 2))
    assert p[0] == pytest.approx([0.2, 0.4, 0.4])
    assert p[1, 0] == pytest.approx(0.2 + 0.4 * 0.8)
    assert p[1].sum() == pytest.approx(1.0)


def test_receptacle_residual_leaves_the_object_out_and_needs_similar_objects() -> None:
    import numpy as np

    data = json.loads((Path(__file__).resolve().parents[2] / "kb" / "data"
                       / "placement_priors.json").read_text())
    data["model"]["residual_rank"] = 4
    model = PlacementModel(data)
    n = len(model.objects)
    similarities = np.linspace(0.0, 1.0, n)
    assert model.receptacle_residual(np.zeros(n)) == pytest.approx(0.0)
    left_out = model.receptacle_residual(similarities, index=0)
    changed = json.loads(json.dumps(data))
    changed["housekeep"]["fractions"][0] = [[1.0, 0.0, 0.0]] * len(model.pairs)
    assert PlacementModel(changed).receptacle_residual(similarities, index=0) == (
        pytest.approx(left_out))  # the left-out object's votes are not used
    assert PlacementModel(changed).receptacle_residual(similarities) != (
        pytest.approx(model.receptacle_residual(similarities)))
    # an object like one train object only: that object's preferences, against the
    # other receptacles of a room
    one = np.zeros(n)
    one[3] = 1.0
    data["model"]["residual_rank"] = 0
    plain = PlacementModel(data)
    shares = np.clip(plain.fractions[3, :, 0], 0.02, 0.98)
    residual = plain.receptacle_residual(one)
    best = int(np.argmax(residual))
    pairs = plain.receptacle_pairs[plain.receptacles[best]]
    mean = np.log(shares / (1 - shares)).mean()
    assert np.log(shares[pairs] / (1 - shares[pairs])).mean() > mean
