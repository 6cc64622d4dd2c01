"""Planner calls that share a working directory (processes) or a process (threads).

Fast Downward's driver writes the translator's output to ``output.sas`` in the
current directory unless told otherwise; the plan-and-execute loop, the test suite
and people at a shell often plan from the same directory at the same time.
"""

from __future__ import annotations

import os
import subprocess
import sys
import threading
from pathlib import Path

from homekb.planning.problem import DOMAINS_DIR, read_pddl
from homekb.planning.solve import solve

SCRIPT = """
from homekb.planning.problem import DOMAINS_DIR, read_pddl
from homekb.planning.solve import solve
problem = read_pddl(DOMAINS_DIR / "recycle.pddl", DOMAINS_DIR / "recycle-seed.pddl")
results = [solve(problem, timeout=60) for _ in range(3)]
print(",".join(f"{r.status}:{r.cost}" for r in results))
"""


def test_processes_in_one_directory_each_translate_in_their_own(tmp_path: Path):
    env = dict(os.environ)
    procs = [subprocess.Popen([sys.executable, "-c", SCRIPT], cwd=tmp_path, env=env,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for _ in range(2)]
    outputs = [proc.communicate(timeout=300) for proc in procs]
    for (out, err), proc in zip(outputs, procs, strict=True):
        assert proc.returncode == 0, err
        assert out.strip() == ",".join(["solved:50.0"] * 3)
    assert list(tmp_path.iterdir()) == []  # no output.sas (nor anything else) left behind


def test_threads_are_serialised_and_all_solve(tmp_path: Path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    problem = read_pddl(DOMAINS_DIR / "recycle.pddl", DOMAINS_DIR / "recycle-seed.pddl")
    results = []

    def go() -> None:
        results.append(solve(problem.clone(), timeout=60))

    threads = [threading.Thread(target=go) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=300)
    assert [(r.status, r.cost) for r in results] == [("solved", 50.0)] * 3
    assert list(tmp_path.iterdir()) == []


def test_the_translation_goes_beside_the_plan_file():
    from homekb.planning.solve import _OptimalFastDownward, _SatisficingFastDownward

    for engine in (_SatisficingFastDownward(fast_downward_alias="lama-first"),
                   _OptimalFastDownward(search_time_limit="5")):
        cmd = engine._get_cmd("/tmp/run/domain.pddl", "/tmp/run/problem.pddl",
                              "/tmp/run/plan.txt")
        at = cmd.index("--sas-file")
        assert cmd[at + 1] == "/tmp/run/output.sas"
        assert at < cmd.index("/tmp/run/domain.pddl")  # a driver option, before the inputs
