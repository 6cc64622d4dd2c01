"""``--fail-grasp 0.3`` over 40 seeded runs: the goal is still reached through replanning.

The issue's measure, as a test: one pick-and-place on the demo home (Cup81 from the
counter onto the kitchen table) with every grasp slipping with probability 0.3, seeds
0-39. At least 95% of the runs must reach the goal and verify it on the simulated
state, and each run's log must show its slips as failed pick-ups followed by replans.
(bench/bench_run.py measures the same runs with timings.)
"""

from __future__ import annotations

from test_run_faults import run

from homekb.executor.faults import Faults

SEEDS = range(40)
GOAL = "(on Cup81 KitchenTable100)"


def test_slipping_grasps_at_0_3_are_recovered_in_95_percent_of_40_seeded_runs():
    reached, slips_seen, replans_seen = 0, 0, 0
    for seed in SEEDS:
        _, _, report, _ = run(GOAL, Faults(fail_grasp=0.3, seed=seed))
        if report.status == "success" and report.verified:
            reached += 1
        slips = [e for e in report.fault_events if e["kind"] == "grasp-slip"]
        failed_picks = [s for s in report.steps
                        if s.action == "pick-up" and s.outcome == "failed"]
        # the log names every slip as a failed pick-up, and each one was replanned
        assert len(failed_picks) == len(slips), (seed, report.reason)
        assert all(s.faults and s.faults[0]["kind"] == "grasp-slip" for s in failed_picks)
        if report.status == "success":
            assert report.replans >= len(slips), seed
        slips_seen += len(slips)
        replans_seen += report.replans
    assert reached >= 38, f"{reached}/40 runs reached the goal"
    # with p = 0.3 over 40 runs, slips (and so replans) must have happened
    assert slips_seen >= 5 and replans_seen >= slips_seen - (40 - reached)
