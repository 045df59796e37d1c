"""The error families of the knowledge room (DESIGN, "Rules of the house").

* :class:`AnswerError` -- a caregiver's answer carebook cannot use; it names the
  question, quotes the answer, lists the accepted forms and suggests the closest one.
* :class:`AccessDenied` -- the role may not do this (seed 000, "Task Layer": *read*,
  *write* and *drive* access).
* :class:`PlanningFailed` -- the customised protocol has no plan; it says which fact no
  action achieves or which object or resource is missing, and what the caregiver could
  add (seed 000, "Discussion").
"""

from __future__ import annotations

from collections.abc import Sequence

from carebook.errors import CarebookError


def quote(text: str, limit: int = 80) -> str:
    """``text`` in double quotes, control and non-ASCII characters escaped, shortened."""
    shown = "".join(c if " " <= c <= "~" else c.encode("unicode_escape").decode("ascii")
                    for c in text)
    if len(shown) > limit:
        shown = shown[: limit - 1] + "…"
    return f'"{shown}"'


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
        text = f"question '{self.question}'"
        text += f", sentence {self.number}: " if self.number is not None else ": "
        if self.answer is not None:
            text += f"{quote(self.answer)}: "
        text += self.problem
        if self.accepted:
            text += "\n  accepted forms:\n" + "\n".join(f"    {f}" for f in self.accepted)
        if self.suggestion:
            text += f"\n  did you mean: {quote(self.suggestion, 200)}?"
        return text


class AccessDenied(CarebookError, PermissionError):  # noqa: N818 -- DESIGN names it
    """The role in use may not do what was asked."""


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
