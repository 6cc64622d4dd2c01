"""Input files that cannot be read (missing, a directory, not UTF-8, empty batches) are
refused with one line naming the file, for every command that reads one."""

from __future__ import annotations

from pathlib import Path

import pytest

from homekb.cli import main
from homekb.kb.errors import InputError
from homekb.kb.inputfiles import read_text


def test_read_text_names_the_file_and_line(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yml"
    bad.write_bytes(b"receptacles: [shelf]\nexamples: [[mug, caf\xe9]]\n")
    with pytest.raises(InputError, match=r"bad.yml:2: not UTF-8 text \(byte 41 "):
        read_text(bad)
    with pytest.raises(InputError, match=r": is a directory, not a file"):
        read_text(tmp_path)
    with pytest.raises(InputError, match=r"nope.yml: no such file"):
        read_text(tmp_path / "nope.yml")
    bom = tmp_path / "bom.yml"
    bom.write_bytes(b"\xef\xbb\xbfa: 1\n")
    assert read_text(bom) == "a: 1\n"


def _utf16(tmp_path: Path, name: str, text: str) -> str:
    path = tmp_path / name
    path.write_text(text, encoding="utf-16")
    return str(path)


@pytest.mark.parametrize("command", [
    lambda d: ["belongs", "--batch", _utf16(d, "b.jsonl", '{"object": "cup"}\n')],
    lambda d: ["ask", "--batch", _utf16(d, "a.jsonl", '{"text": "bring me the milk"}\n')],
    lambda d: ["prefer", "--batch", _utf16(d, "p.jsonl", '{"objects": ["bowl"]}\n')],
    lambda d: ["prefer", "-e", _utf16(d, "e.yml", "receptacles: [a]\nexamples: []\n"),
               "-o", "bowl"],
    lambda d: ["ask", "bring me the milk", "--preferences",
               _utf16(d, "e.yml", "receptacles: [a]\nexamples: []\n")],
    lambda d: ["ask", "bring me the milk", "--map", _utf16(d, "home.yaml", "rooms: []\n")],
    lambda d: ["ask", "--batch", str(d)],
    lambda d: ["belongs", "--batch", str(d)],
], ids=["belongs-batch", "ask-batch", "prefer-batch", "prefer-examples", "preferences",
        "map", "ask-batch-directory", "belongs-batch-directory"])
def test_unreadable_files_are_one_line_errors(command, tmp_path: Path, capsys) -> None:
    args = command(tmp_path)
    assert main(args) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    err = captured.err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    assert ("not UTF-8 text" in err or "is a directory, not a file" in err), err
    assert Path(args[args.index("--batch") + 1 if "--batch" in args else
                     args.index("-e") + 1 if "-e" in args else
                     args.index("--preferences") + 1 if "--preferences" in args else
                     args.index("--map") + 1]).name in err


def test_an_empty_batch_and_a_batch_beside_a_request_are_refused(tmp_path: Path,
                                                                 capsys) -> None:
    empty = tmp_path / "empty.jsonl"
    empty.write_text("\n  \n", encoding="utf-8")
    assert main(["ask", "--batch", str(empty)]) == 2
    assert "empty.jsonl: no requests: the file is empty" in capsys.readouterr().err
    assert main(["ask", "bring me the milk", "--batch", str(empty)]) == 2
    assert "not both" in capsys.readouterr().err
    assert main(["belongs", "cup", "-c", "kitchen|fridge", "--batch", str(empty)]) == 2
    assert "not both" in capsys.readouterr().err
