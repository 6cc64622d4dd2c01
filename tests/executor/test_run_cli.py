"""``homekb run``: progress lines, JSON, the execution log, snapshots, bad input."""

from __future__ import annotations

import json

import pytest

from homekb.cli import main


def run(capsys, *args: str) -> tuple[int, str, str]:
    status = main(["run", *args])
    out, err = capsys.readouterr()
    return status, out, err


def test_json_log_and_snapshots_of_a_run_with_slipping_grasps(capsys, tmp_path):
    log, shots = tmp_path / "run.json", tmp_path / "shots"
    status, out, err = run(capsys, "(on Cup81 KitchenTable100)", "--robot-at", "2.25,2.85",
                           "--fail-grasp", "0.3", "--seed", "4", "--json", "--log", str(log),
                           "--snapshots", str(shots))
    assert status == 0, err
    data = json.loads(out)
    assert data["status"] == "success" and data["verified"] is True
    assert data["replans"] == 2
    steps = data["steps"]
    assert all({"action", "args", "outcome", "attempts"} <= set(s) for s in steps)
    picks = [s for s in steps if s["action"] == "pick-up"]
    assert [(s["outcome"], s["attempts"]) for s in picks] == [
        ("failed", 1), ("failed", 2), ("succeeded", 3)]
    assert [e["kind"] for e in data["fault_events"]] == ["grasp-slip", "grasp-slip"]
    assert json.loads(log.read_text()) == data
    pngs = sorted(p.name for p in shots.iterdir())
    assert len(pngs) == 2 * len(steps) and pngs[0] == "step001-after.png"
    assert all((shots / p).read_bytes()[:4] == b"\x89PNG" for p in pngs)
    # progress goes to stderr with --json: one line per step
    progress = [line for line in err.splitlines() if line[:4].strip().rstrip(".").isdigit()]
    assert len(progress) == len(steps)
    assert "pick-up Cup81 CounterTop80: FAILED" in progress[0]


def test_text_output_a_progress_line_per_step_and_the_verification(capsys):
    status, out, _ = run(capsys, "(on Cup81 CounterTop80)")
    assert status == 0
    lines = out.strip().splitlines()
    assert "phase 1: the goal holds" in lines
    assert lines[-1] == "verified: the goal holds in the simulation"
    assert any(line.startswith("success: 0 steps, 0 replans") for line in lines)


def test_a_failed_run_exits_1_with_the_step_and_the_reason(capsys):
    status, out, _ = run(capsys, "(in Cup81 Drawer50)", "--robot-at", "2.55,2.9",
                         "--stuck", "Drawer50", "--max-attempts", "2")
    assert status == 1
    assert "(open Drawer50)" in out and "stuck" in out
    assert out.strip().splitlines()[-1] == "not verified"


@pytest.mark.parametrize("args, words", [
    (["(in Cup999 Drawer50)"], "unknown object 'Cup999'"),
    (["(then (in Cup81 Drawer50)"], "unbalanced"),
    (["(in Cup81 Drawer50)", "--fail-grasp", "2"], "probability"),
    (["(in Cup81 Drawer50)", "--move-object", "Cup81", "1", "x", "0.9"], "must be numbers"),
    (["(in Cup81 Drawer50)", "--stuck", "Drawer999"], "Drawer999"),
    (["(in Cup81 Drawer50)", "--world", "/nonexistent/kitchen.urdf"], "no such URDF"),
    (["(in Cup81 Drawer50)", "--robot-at", "here"], "X,Y"),
    (["(in Cup81 Drawer50)", "--max-steps", "0"], "at least 1"),
])
def test_bad_input_is_one_line_and_exit_2(capsys, args, words):
    status, _, err = run(capsys, *args)
    assert status == 2
    lines = [line for line in err.splitlines() if line.startswith("homekb run: error:")]
    assert len(lines) == 1 and words in lines[0], err
