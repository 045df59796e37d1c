"""The error families of the knowledge room (DESIGN, "Rules of the house").

* :class:`AnswerError` -- a caregiver's answer carebook cannot use; it names the
  question, quotes the answer, lists the accepted forms and suggests the closest one.
* :class:`StoreError` -- a protocol store or version carebook cannot use (it names
  the folder and the file).
* :class:`AccessDenied` -- the role may not do this (seed 000, "Task Layer": *read*,
  *write* and *drive* access).
* :class:`PlanningFailed` -- the customised protocol has no plan; it says which fact no
  action achieves or which object or resource is missing, and what the caregiver could
  add (seed 000, "Discussion").
"""

from __future__ import annotations

from collections.abc import Sequence

from carebook.errors import CarebookError
from carebook.roles import AccessDenied  # noqa: F401 -- its family lives in carebook.roles


def quote(text: str, limit: int = 80) -> str:
    """``text`` in double quotes, control and non-ASCII characters escaped, shortened."""
    shown = "".join(c if " " <= c <= "~" else c.encode("unicode_escape").decode("ascii")
                    for c in text)
    if len(shown) > limit:
        shown = shown[: limit - 1] + "…"
    return f'"{shown}"'


def preview(value: object, limit: int = 80) -> str:
    """A short ``repr``-like text of ``value`` that stops after ``limit`` characters.

    Never renders the whole value to cut it after: a list nested 10 000 deep or a
    megabyte string costs ``limit`` characters of work (and no recursion).
    """
    out: list[str] = []
    size = 0
    stack: list[object] = [value]
    while stack and size <= limit:
        item = stack.pop()
        if isinstance(item, _Text):
            piece = item.text
        elif isinstance(item, list | tuple):
            piece = "["
            stack.append(_Text("]"))
            for i, entry in enumerate(reversed(item[: limit])):
                stack.append(entry)
                if i < min(len(item), limit) - 1:
                    stack.append(_Text(", "))
        elif isinstance(item, dict):
            piece = "{"
            stack.append(_Text("}"))
            pairs = list(item.items())[: limit]
            for i, (key, entry) in enumerate(reversed(pairs)):
                stack += [entry, _Text(": "), key]
                if i < len(pairs) - 1:
                    stack.append(_Text(", "))
        elif isinstance(item, int) and not isinstance(item, bool) and item.bit_length() > 256:
            piece = f"<a number of about {int(item.bit_length() * 0.30103)} digits>"
        elif isinstance(item, str):
            piece = repr(item[: limit + 1])
        else:
            piece = repr(item)[: limit + 1]
        out.append(piece)
        size += len(piece)
    text = "".join(out)
    return text if len(text) <= limit and not stack else text[: limit - 1] + "…"


class _Text:
    """Punctuation pushed on :func:`preview`'s stack."""

    __slots__ = ("text",)

    def __init__(self, text: str) -> None:
        self.text = text


class AnswerError(CarebookError, ValueError):
    """An answer to a questionnaire that carebook cannot use.

    Parameters
    ----------
    question
        The question's id (``"instructions"``).
    problem
        What is wrong, in one sentence.
    answer
        The answer as given (quoted, escaped and shortened in the message).
    accepted
        The forms that are accepted.
    suggestion
        The closest accepted answer, if one is close.
    number
        For a list answer, which entry (1-based).
    """

    def __init__(self, question: str, problem: str, answer: str | None = None,
                 accepted: Sequence[str] = (), suggestion: str | None = None,
                 number: int | None = None) -> None:
        self.question = question
        self.number = number
        self.problem = problem
        self.answer = answer
        self.accepted = tuple(accepted)
        self.suggestion = suggestion
        super().__init__(str(self))

    def __str__(self) -> str:
        return self._message(f"question '{self.question}'")

    def told(self, asked: str) -> str:
        """The message as a caregiver's form shows it: the question named by its text
        (``asked``), as the caregiver reads it, instead of its id."""
        return self._message(f"the question {quote(asked, 200)}")

    def _message(self, named: str) -> str:
        text = named
        text += f", sentence {self.number}: " if self.number is not None else ": "
        if self.answer is not None:
            text += f"{quote(self.answer)}: "
        text += self.problem
        if self.accepted:
            text += "\n  accepted forms:\n" + "\n".join(f"    {f}" for f in self.accepted)
        if self.suggestion:
            text += f"\n  did you mean: {quote(self.suggestion, 200)}?"
        return text


class PlanningFailed(CarebookError, RuntimeError):  # noqa: N818 -- DESIGN names it
    """A customised protocol has no plan.

    Attributes
    ----------
    missing
        What is missing, one entry per finding ("no video in the home", "no action
        achieves (is_safe)").
    remedies
        What the caregiver could add or change.
    """

    def __init__(self, summary: str, missing: Sequence[str] = (),
                 remedies: Sequence[str] = ()) -> None:
        self.summary = summary
        self.missing = tuple(missing)
        self.remedies = tuple(remedies)
        super().__init__(str(self))

    def __str__(self) -> str:
        lines = [self.summary]
        lines += [f"  missing: {m}" for m in self.missing]
        lines += [f"  you could: {r}" for r in self.remedies]
        return "\n".join(lines)


class StoreError(CarebookError):
    """A version that does not exist or is damaged, or a store folder carebook cannot use."""
