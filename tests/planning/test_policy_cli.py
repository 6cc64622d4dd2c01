"""``homekb policy DOMAIN PROBLEM``: the report, its JSON, and bad input."""

from __future__ import annotations

import json

from homekb.cli import main

BRIDGE = """(define (domain bridge)
  (:requirements :strips :probabilistic-effects)
  (:predicates (at-start) (at-middle) (at-goal) (fallen))
  (:action shortcut :parameters () :precondition (at-start)
    :effect (probabilistic 0.9 (and (at-goal) (not (at-start)))
                           0.1 (and (fallen) (not (at-start)))))
  (:action walk :parameters () :precondition (at-start)
    :effect (and (at-middle) (not (at-start))))
  (:action climb :parameters () :precondition (at-middle)
    :effect (probabilistic 0.5 (and (at-goal) (not (at-middle))))))"""
CROSS = "(define (problem cross) (:domain bridge) (:init (at-start)) (:goal (at-goal)))"


def run(capsys, *args):
    status = main(["policy", *args])
    out, err = capsys.readouterr()
    return status, out, err


def test_recycle_policy_json_reports_policy_and_replanning_side_by_side(capsys):
    status, out, err = run(capsys, "recycle", "recycle-uncertain", "--trials", "1000",
                           "--seed", "0", "--json")
    assert status == 0, err
    data = json.loads(out)
    assert data["status"] == "solved"
    assert data["class"] == "strong-cyclic"
    assert data["success_rate"] == 1.0
    assert data["initial_states"] == 3 and data["trials"] == 1000
    assert data["policy_size"] == data["build"]["policy_size"] > 0
    assert data["mean_actions"] >= 36 and data["p95_actions"] >= data["mean_actions"]
    replanning = data["replanning"]
    assert replanning["determinisation"] == "most-likely"
    assert replanning["success_rate"] == 1.0
    assert replanning["mean_actions"] >= 36
    assert replanning["planner_calls"] >= 3
    assert data["check"]["unhandled_states"] == 0 and data["check"]["closed"] is True
    assert data["build"]["planner_calls"] >= 3  # at least one plan per initial state


def test_text_report_names_class_success_and_the_baseline(capsys, tmp_path):
    (tmp_path / "bridge.ppddl").write_text(BRIDGE)
    (tmp_path / "cross.ppddl").write_text(CROSS)
    status, out, _ = run(capsys, str(tmp_path / "bridge.ppddl"), str(tmp_path / "cross.ppddl"),
                         "--trials", "500", "--seed", "2")
    assert status == 0
    lines = out.splitlines()
    assert lines[0] == "cross (bridge): solved"
    assert lines[1].startswith("policy: strong-cyclic, 2 rules, 3 reachable states from 1 "
                               "initial state(s)")
    assert lines[2].startswith("policy: 500 trials, success 100.0%")
    assert lines[3].startswith("replanning (most-likely): 500 trials, success 90.0%, "
                               "actions mean 1.0, p95 1, max 1 (failures: planner: no-plan 50)")


def test_policy_that_cannot_be_closed_exits_1(capsys, tmp_path):
    walk = BRIDGE.index("  (:action walk")
    (tmp_path / "cliff.ppddl").write_text(BRIDGE[:walk] + BRIDGE[BRIDGE.index("  (:action climb"):])
    (tmp_path / "cross.ppddl").write_text(CROSS)
    status, out, _ = run(capsys, str(tmp_path / "cliff.ppddl"), str(tmp_path / "cross.ppddl"),
                         "--trials", "100", "--json")
    data = json.loads(out)
    assert status == 1
    assert data["status"] == "no-plan" and data["class"] == "not-closed"
    assert 0.8 <= data["success_rate"] < 1.0


def test_malformed_ppddl_is_one_line_with_file_line_and_column(capsys, tmp_path):
    bad = tmp_path / "bad.ppddl"
    bad.write_text(BRIDGE.replace("0.9 (and", "0.95 (and"))  # 0.95 + 0.1 > 1
    (tmp_path / "cross.ppddl").write_text(CROSS)
    status, out, err = run(capsys, str(bad), str(tmp_path / "cross.ppddl"))
    assert status == 2 and out == ""
    assert err.strip() == (f"homekb policy: error: {bad}:5:13: probabilities add up to 1.05, "
                           "more than 1")
    assert len(err.strip().splitlines()) == 1


def test_unknown_files_and_mismatched_problems_are_reported(capsys, tmp_path):
    status, _, err = run(capsys, "no-such-domain", "recycle-uncertain")
    assert status == 2
    assert err.strip() == ("homekb policy: error: no-such-domain: no such domain file (nor "
                           "no-such-domain.ppddl among homekb's domains: recycle, "
                           "recycle-uncertain)")
    (tmp_path / "cross.ppddl").write_text(CROSS)
    status, _, err = run(capsys, "recycle", str(tmp_path / "cross.ppddl"))
    assert status == 2
    assert err.strip() == (f"homekb policy: error: {tmp_path / 'cross.ppddl'}:1:34: problem "
                           "is for domain 'bridge', but the domain is 'arm_domain'")
    status, _, err = run(capsys, "recycle", "recycle-uncertain", "--trials", "0")
    assert status == 2 and "--trials must be at least 1" in err
