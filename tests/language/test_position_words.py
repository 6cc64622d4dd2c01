"""Position words among things level in the map's frame (homekb.kb.extremes): said when
nothing tells them apart, else read by the label of what holds them."""

from __future__ import annotations

from pathlib import Path

import pytest
from rdflib import Namespace

from homekb.kb.extremes import ALL_LEVEL
from homekb.kb.grounding import ground_individual
from homekb.kb.maps import open_kb

HOME = Namespace("http://homekb.org/homes/level#")


def _home(tmp_path: Path, labels: tuple[str, str] | None) -> object:
    said = [f", label: {label}" if labels else "" for label in (labels or ("", ""))]
    text = f"""\
homekb: 1
namespace: {HOME}
map: LevelMap
rooms:
  - {{name: Room1, class: Kitchen, box: {{x: [0, 6], y: [0, 6]}}}}
furniture:
  - {{name: TableA, class: Table-PieceOfFurniture{said[0]}, pose: {{x: 1.5, y: 3.4}},
     size: [0.8, 1.2, 0.75]}}
  - {{name: TableB, class: Table-PieceOfFurniture{said[1]}, pose: {{x: 4.5, y: 3.4}},
     size: [0.8, 1.2, 0.75]}}
objects:
  - {{name: Cup1, class: Cup, on: TableA, size: [0.08, 0.08, 0.10]}}
  - {{name: Cup2, class: Cup, on: TableB, size: [0.08, 0.08, 0.10]}}
"""
    path = tmp_path / "level.yaml"
    path.write_text(text, encoding="utf-8")
    return open_kb([str(path)])


def test_level_things_are_said_to_be_level(tmp_path: Path) -> None:
    found = ground_individual(_home(tmp_path, None), "the right cup")
    assert {c.iri for c in found} == {HOME.Cup1, HOME.Cup2}
    assert found[0].confidence == found[1].confidence
    assert ALL_LEVEL.format("further right") in found[0].reason


@pytest.mark.parametrize(("phrase", "meant"), [("the right cup", HOME.Cup2),
                                               ("the left cup", HOME.Cup1)])
def test_level_things_are_told_apart_by_their_holders_labels(tmp_path: Path, phrase: str,
                                                             meant) -> None:
    found = ground_individual(_home(tmp_path, ("left table", "right table")), phrase)
    assert found[0].iri == meant and found[0].confidence > found[1].confidence
    assert "the " + phrase.split()[1] + " table" in found[0].reason
