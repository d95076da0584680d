"""One exception family for everything a user can get wrong.

Every message names where the problem is (file, line, dotted key), the value found and what was
expected, so the CLI can print it as one line and exit with status 2.
"""

from __future__ import annotations


class QuadbakeError(Exception):
    """A problem with the user's input: a file, a key, a value or an option."""

    def __init__(self, message: str, *, file: str | None = None, line: int | None = None,
                 key: str | None = None):
        self.message = message
        self.file = file
        self.line = line
        self.key = key
        super().__init__(self.one_line())

    def one_line(self) -> str:
        where = ""
        if self.file is not None:
            where = self.file if self.line is None else f"{self.file}:{self.line}"
        if self.key:
            where = f"{where}: {self.key}" if where else self.key
        return f"{where}: {self.message}" if where else self.message
