"""The benchmark's home generator: reproducible, connected, objects where it says.

Skips when ../shared/data/housekeep (the benchmark's world) is not there.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT.parent / "shared" / "data" / "housekeep" / "annotations_trainval.csv"
pytestmark = pytest.mark.skipif(not DATA.is_file(), reason="../shared/data/housekeep is not there")


@pytest.fixture(scope="module")
def bench():
    sys.path.insert(0, str(ROOT / "bench" / "search"))
    import homes
    import trials

    return homes, trials


def test_generated_home_is_reproducible_and_consistent(bench):
    homes, trials = bench
    from homekb.planning.search_space import SearchSpace

    home = homes.generate(3)
    assert homes.generate(3).text == home.text  # seeded
    kb = home.kb()
    good = homes.validate(home, kb)
    assert len(good) == len(home.objects) == homes.N_OBJECTS and not home.dropped
    space = SearchSpace(kb)
    # every landmark has a place reachable from the start (doorways are wide enough)
    assert all(p.reachable for p in space.places)
    assert {space.room_at(p.base) for p in space.places} == set(space.env.rooms)
    # the conditions: a concealed object is in another closed container it fits into
    import numpy as np

    made = trials.single_trials(home, good, np.random.default_rng(0))
    assert {t.condition for t in made} == set(trials.CONDITIONS)
    for t in made:
        if t.condition == "concealed":
            assert home.landmarks[t.truth[0]].closed and t.truth[0] != t.memory[0]
        if t.condition == "relocated":
            assert not home.landmarks[t.truth[0]].closed and t.truth[0] != t.memory[0]
        if t.condition == "absent":
            assert t.memory == (None,)
