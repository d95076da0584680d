"""One exception family for everything a user can get wrong.

Every message names where the problem is (file, line, dotted key, or the library argument it
came by), the value found and what was expected, so that it reads as one line. The library
names its own arguments (`gait`, `output`); the command line names them as its flags.
"""

from __future__ import annotations

from collections.abc import Mapping


class QuadbakeError(Exception):
    """A problem with the user's input: a file, a key, a value or an argument.

    file, line: where it is (line 1-based); key: the dotted key in that file; argument: the
    name of the library argument the value came by (`gait`, `output`, `speed`, ...).
    """

    def __init__(self, message: str, *, file: str | None = None, line: int | None = None,
                 key: str | None = None, argument: str | None = None):
        self.message = message
        self.file = file
        self.line = line
        self.key = key
        self.argument = argument
        super().__init__(self.one_line())

    def __reduce__(self):  # pickled whole, as a batch's workers send it back
        return _rebuild, (self.message, self.file, self.line, self.key, self.argument)

    def one_line(self, argument_names: Mapping[str, str] | None = None) -> str:
        """The error as one line; `argument_names` renames arguments (the CLI: to flags)."""
        where = ""
        if self.file is not None:
            where = self.file if self.line is None else f"{self.file}:{self.line}"
        label = self.key
        if not label and self.argument:
            label = (argument_names or {}).get(self.argument, self.argument)
        if label:
            where = f"{where}: {label}" if where else label
        return f"{where}: {self.message}" if where else self.message


def _rebuild(message, file, line, key, argument) -> QuadbakeError:
    return QuadbakeError(message, file=file, line=line, key=key, argument=argument)
