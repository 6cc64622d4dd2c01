"""``homekb plan``: text and JSON output, emitted PDDL, PDDL files, bad input, timeouts."""

from __future__ import annotations

import json
from pathlib import Path

from homekb.cli import main
from homekb.kb.namespaces import KNOWROB

DOMAINS = Path(__file__).resolve().parents[2] / "domains"


def run(capsys, *args: str) -> tuple[int, str, str]:
    status = main(list(args))
    out, err = capsys.readouterr()
    return status, out, err


def test_plan_json_has_status_steps_with_iris_and_cost(capsys):
    status, out, _ = run(capsys, "plan", "(in Cup67 Dishwasher30)", "--json")
    assert status == 0
    data = json.loads(out)
    assert data["status"] == "solved"
    assert data["cost"] == sum(s["cost"] for s in data["steps"]) > 0
    place = next(s for s in data["steps"] if s["action"] == "place-in")
    assert place["args"][:2] == [str(KNOWROB.Cup67), str(KNOWROB.Dishwasher30)]
    assert all(a.startswith("http://") for s in data["steps"] for a in s["args"])


def test_plan_text_is_one_step_a_line_with_kb_names_and_costs(capsys):
    status, out, _ = run(capsys, "plan", "(in CowsMilk-Product101 Refrigerator20)", "--optimal")
    assert status == 0
    lines = out.strip().splitlines()
    assert lines[0].startswith("solved-optimally: 7 steps, cost ")
    assert lines[1].startswith("1. navigate RobotStart BasePlace-Refrigerator20  [")
    assert lines[2] == "2. open Refrigerator20 BasePlace-Refrigerator20  [30]"
    assert lines[-1] == "7. close Refrigerator20 BasePlace-Refrigerator20  [30]"


def test_emitted_pddl_reruns_to_the_same_cost(capsys, tmp_path):
    status, out, _ = run(capsys, "plan", "(in Cup81 Drawer50)", "--optimal", "--json",
                         "--emit-pddl", str(tmp_path))
    assert status == 0
    data = json.loads(out)
    assert set(data["pddl"]) == {"domain", "problem", "plan"}
    assert f"; cost = {data['cost']:g}" in (tmp_path / "plan.pddl").read_text()
    status, out, _ = run(capsys, "plan", "--domain", str(tmp_path / "domain.pddl"),
                         "--problem", str(tmp_path / "problem.pddl"), "--optimal", "--json")
    assert status == 0 and json.loads(out)["cost"] == data["cost"]


def test_plan_given_pddl_files_without_a_map(capsys):
    status, out, _ = run(capsys, "plan", "--domain", "recycle", "--problem",
                         str(DOMAINS / "recycle-seed.pddl"), "--json")
    assert status == 0
    data = json.loads(out)
    assert data["status"] == "solved" and data["cost"] == len(data["steps"])
    assert {s["action"] for s in data["steps"]} == {"move", "detect", "pick", "throw"}


def test_malformed_pddl_reports_file_line_and_column(capsys, tmp_path):
    bad = tmp_path / "broken.pddl"
    bad.write_text("(define (domain broken)\n  (:predicates (p ?x)\n"
                   "  (:action a :parameters (?x) :precondition (p ?x) :effect (not (p ?x))))\n")
    status, _, err = run(capsys, "plan", "--domain", str(bad), "--problem",
                         str(DOMAINS / "recycle-seed.pddl"))
    assert status == 2
    assert err.strip().startswith(f"homekb plan: error: {bad}:3:3: PDDL error:")
    assert len(err.strip().splitlines()) == 1


def test_unknown_object_and_predicate_list_close_matches(capsys):
    status, _, err = run(capsys, "plan", "(in Cup76 Dishwasher30)")
    assert status == 2 and "did you mean: Cup67" in err
    status, _, err = run(capsys, "plan", "(inn Cup67 Dishwasher30)")
    assert status == 2 and "unknown predicate 'inn' (did you mean: in" in err


def test_no_plan_reason_and_exit_status(capsys):
    status, out, _ = run(capsys, "plan", "(in CowsMilk-Product101 Drawer50)", "--json")
    assert status == 1
    data = json.loads(out)
    assert data["status"] == "no-plan" and data["steps"] == []
    assert data["reasons"][0]["kind"] == "no-fit"
    assert "CowsMilk-Product101 (0.07 x 0.07 x 0.20 m) does not fit Drawer50" in data["message"]


def test_timeout_reports_timeout_and_exits_cleanly(capsys):
    status, out, _ = run(capsys, "plan", "tidy", "--optimal", "--timeout", "1", "--json")
    assert status == 1
    data = json.loads(out)
    assert data["status"] == "timeout" and data["steps"] == [] and data["cost"] is None
    assert data["seconds"]["solve"] < 6


def test_bad_arguments(capsys):
    status, _, err = run(capsys, "plan")
    assert status == 2 and "give a GOAL" in err
    status, _, err = run(capsys, "plan", "tidy", "--timeout", "0")
    assert status == 2 and "--timeout" in err
    status, _, err = run(capsys, "plan", "--problem", str(DOMAINS / "recycle-seed.pddl"))
    assert status == 2 and "--domain" in err
