"""Error types that carry a one-line, user-facing message (file, line or term at fault)."""

from __future__ import annotations


class HomekbError(Exception):
    """Base class for errors the command line reports as one line, without a traceback."""


class InputError(HomekbError):
    """Bad input: a malformed file, an unknown term, a syntax error in a query."""

    def __init__(self, message: str, *, source: str | None = None, line: int | None = None,
                 column: int | None = None) -> None:
        self.source = source
        self.line = line
        self.column = column
        where = ""
        if source:
            where = source
            if line is not None:
                where += f":{line}"
                if column is not None:
                    where += f":{column}"
            where += ": "
        super().__init__(where + message)


class QueryError(InputError):
    """A Prolog or SPARQL query that cannot be parsed or run."""


class UnknownTermError(InputError):
    """A name that the knowledge base does not know, with close matches when there are any."""

    def __init__(self, term: str, suggestions: list[str] | None = None, *, kind: str = "term",
                 source: str | None = None) -> None:
        self.term = term
        self.suggestions = suggestions or []
        hint = f" (did you mean: {', '.join(self.suggestions)}?)" if self.suggestions else ""
        super().__init__(f"unknown {kind} {term!r}{hint}", source=source)
