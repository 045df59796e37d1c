"""The one error type of the PDDL family (DESIGN, "Rules of the house")."""

from __future__ import annotations

from carebook.errors import CarebookError


class PddlError(CarebookError, ValueError):
    """A mistake in a PDDL file, located by file, line and column.

    Parameters
    ----------
    message
        What is wrong: what was expected, or what is undeclared (predicate, type,
        object, variable) or has the wrong arity.
    file
        The file name (or ``"<string>"`` for text parsed from memory).
    line, column
        1-based position of the offending token; ``None`` when unknown.
    """

    def __init__(
        self, message: str, file: str = "<string>", line: int | None = None,
        column: int | None = None,
    ) -> None:
        self.message = message
        self.file = file
        self.line = line
        self.column = column
        super().__init__(str(self))

    def __str__(self) -> str:
        where = self.file
        if self.line is not None:
            where += f":{self.line}"
            if self.column is not None:
                where += f":{self.column}"
        return f"{where}: {self.message}"
