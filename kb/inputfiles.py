"""The user's input files (maps, batches, examples, observations), read with one-line
errors that name the file: missing, a directory, or not UTF-8 text."""

from __future__ import annotations

from pathlib import Path

from homekb.kb.errors import InputError


def require_file(path: str | Path, source: str | None = None) -> Path:
    """``path`` as a :class:`Path`, if it names a file; else an :class:`InputError`."""
    file = Path(path)
    if file.is_dir():
        raise InputError("is a directory, not a file", source=source or str(path))
    if not file.is_file():
        raise InputError("no such file", source=source or str(path))
    return file


def read_text(path: str | Path, source: str | None = None) -> str:
    """The text of the file at ``path``, which must be UTF-8 (a byte-order mark is
    dropped)."""
    data = require_file(path, source).read_bytes()
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data[:exc.start].count(b"\n") + 1
        raise InputError(f"not UTF-8 text (byte {exc.start} cannot be read: "
                         f"{exc.reason}); save the file as UTF-8",
                         source=source or str(path), line=line) from exc
