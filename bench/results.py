"""Shared by the benchmarks: the machine line and writing one section of RESULTS.md."""

from __future__ import annotations

import datetime as _dt
import os
import platform
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "RESULTS.md"


def machine_line() -> str:
    """Machine, Python and date, as every section of RESULTS.md starts."""
    import rdflib

    now = _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%d %H:%M UTC")
    return (f"Machine: {platform.machine()}, {os.cpu_count()} CPUs, Python "
            f"{platform.python_version()}, rdflib {rdflib.__version__}; {now}.")


def write_section(title: str, body: str, path: Path = RESULTS) -> None:
    """Replace (or append) the ``## title`` section of RESULTS.md, keeping the others."""
    heading = f"## {title}"
    old = path.read_text(encoding="utf-8") if path.is_file() else "# Benchmark results\n"
    lines = old.splitlines()
    start = next((i for i, line in enumerate(lines) if line.strip() == heading), None)
    if start is None:
        before, after = lines, []
    else:
        end = next((i for i in range(start + 1, len(lines)) if lines[i].startswith("## ")),
                   len(lines))
        before, after = lines[:start], lines[end:]
    while before and not before[-1].strip():
        before.pop()
    text = before + ["", heading, "", *body.rstrip().splitlines()]
    if after:
        text += ["", *after]
    temp = path.with_suffix(".md.tmp")
    temp.write_text("\n".join(text) + "\n", encoding="utf-8")
    os.replace(temp, path)
