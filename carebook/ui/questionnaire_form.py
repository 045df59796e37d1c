"""The caregiver's form: an ipywidgets form generated from a questionnaire.

Seed 000 lets a caregiver "customize a default care-protocol at any time through
answering a set of simple questions which automatically updates the PDDL file and,
in-turn, the planner".  :class:`QuestionnaireForm` builds one widget per question kind
(yes/no: toggle buttons, choice: a drop-down, open: a text area, one sentence per
line), checks each answer as it is given (the :class:`AnswerError` message shows under
the question) and on *submit* customises the protocol, saves a version if a store is
given, and shows the diff, the new plan and the drawing with the new steps green.

Sentences are checked when the caregiver pauses typing (:data:`PAUSE`) or moves on to
another question, not on every keystroke.  Whatever goes wrong on submit -- an answer,
a role that may not save, a store that cannot be written, a plan that cannot be made --
is told in the form's status line; :meth:`submit` never raises for it.

Everything the widgets do goes through a Python API -- :meth:`fill`, :attr:`errors`,
:meth:`submit`, :meth:`revert` -- so tests drive the form without a browser; the widgets
are built only when :attr:`widget` is first used.
"""

from __future__ import annotations

import asyncio
import html
import threading
from collections.abc import Callable
from typing import Any, Protocol

from carebook.errors import CarebookError
from carebook.knowledge.customise import Customisation, customise
from carebook.knowledge.errors import AnswerError, PlanningFailed
from carebook.knowledge.questionnaire import Question, load_questionnaire
from carebook.knowledge.safety import LostCallError
from carebook.knowledge.sentences import parse_sentence
from carebook.knowledge.store import ProtocolStore, Version
from carebook.knowledge.vocabulary import load_vocabulary
from carebook.pddl import PddlError
from carebook.planner import PlannerOptions

PAUSE = 0.6  # [s] a pause in typing after which an open answer is checked


class Pending(Protocol):
    def cancel(self) -> object: ...


Schedule = Callable[[float, Callable[[], None]], Pending]


def later(delay: float, callback: Callable[[], None]) -> Pending:
    """Run ``callback`` after ``delay`` seconds: on the notebook's event loop when one
    runs (ipykernel handles widget messages on it), else on a timer thread."""
    try:
        return asyncio.get_running_loop().call_later(delay, callback)
    except RuntimeError:
        timer = threading.Timer(delay, callback)
        timer.daemon = True
        timer.start()
        return timer


class Debounce:
    """Runs one check per key once changes pause: each change restarts the wait."""

    def __init__(self, delay: float, schedule: Schedule = later) -> None:
        self.delay = delay
        self.schedule = schedule
        self.pending: dict[str, tuple[Pending, Callable[[], None]]] = {}

    def __call__(self, key: str, action: Callable[[], None]) -> None:
        self.cancel(key)

        def run() -> None:
            if self.pending.pop(key, (None, None))[1] is not None:
                action()

        self.pending[key] = (self.schedule(self.delay, run), action)

    def cancel(self, key: str) -> None:
        handle = self.pending.pop(key, None)
        if handle is not None:
            handle[0].cancel()

    def flush(self, but: str | None = None) -> None:
        """Run the waiting checks now (the caregiver left the field, or submits)."""
        for key in [k for k in self.pending if k != but]:
            handle, action = self.pending.pop(key)
            handle.cancel()
            action()


class QuestionnaireForm:
    """A caregiver's form for one protocol.

    Parameters
    ----------
    protocol
        ``"medication"`` or ``"wandering"``.
    store
        Where submitted customisations are saved (``None``: not saved); submitting
        needs the *write* role of the store's user (from the store's access file).
    options
        Planner limits.
    schedule
        Runs a callback after a delay (default :func:`later`); the open answers are
        checked through it once typing pauses.
    """

    def __init__(self, protocol: str, store: ProtocolStore | None = None,
                 options: PlannerOptions | None = None, schedule: Schedule = later) -> None:
        self.protocol = protocol
        self.questionnaire = load_questionnaire(protocol)
        self.vocabulary = load_vocabulary(protocol)
        self.store = store
        self.options = options
        self.answers: dict[str, Any] = self.questionnaire.defaults()
        self.errors: dict[str, str] = {}
        self.result: Customisation | None = None
        self.failure: str | None = None
        self.version: Version | None = None
        #: the customisation whose plan the form shows under Submit (None: none shown)
        self.shown: Customisation | None = None
        self._widgets: dict[str, Any] = {}
        self._messages: dict[str, Any] = {}
        self._root: Any = None
        self._output: Any = None
        self._status: Any = None
        self._typing = Debounce(PAUSE, schedule)

    # -- the Python API -------------------------------------------------------------
    def fill(self, answers: dict[str, Any] | None = None, **more: Any) -> dict[str, str]:
        """Give answers (by question id); each is checked at once.

        Returns the messages of the answers that are not accepted (also in
        :attr:`errors` and under the questions).  A mistyped question id is kept in
        :attr:`errors` (so :meth:`submit` waits) until the next call of :meth:`fill`.
        """
        ids = self.questionnaire.ids
        for stale in [key for key in self.errors if key not in ids]:
            del self.errors[stale]  # a mistyped id is told once, by the fill that gave it
        for key, value in {**(answers or {}), **more}.items():
            if key not in ids:
                self.errors[key] = str(self.questionnaire.unknown_question(key))
                continue
            self.answers[key] = value
            self._check(self.questionnaire.question(key))
            self._show_value(key)
            self._typing.cancel(key)  # checked just now
        return dict(self.errors)

    def _check(self, question: Question) -> None:
        self.errors.pop(question.id, None)
        try:
            value = self.questionnaire.normalise({question.id: self.answers[question.id]})
            if question.kind == "open":
                for number, sentence in enumerate(value[question.id], 1):
                    parse_sentence(sentence, self.vocabulary, question.id, number)
        except AnswerError as error:
            self.errors[question.id] = error.told(question.text)
        self._show_message(question.id)

    def submit(self) -> Customisation | None:
        """Customise the protocol from the answers; returns the result or None.

        With errors in the answers nothing is built.  Answers that are each fine but
        cannot be used together, or that take a call for help away without the
        confirmation, are an error of the question concerned (in :attr:`errors`); a
        customised protocol that has no plan or cannot be merged, a role that may not
        save and a store that cannot be written put the reason in :attr:`failure`.
        Every one is shown in the status line, never raised, and the store is
        unchanged.
        """
        self.failure = None
        self.result = None
        self._clear_result()  # a failed submit must not leave the last plan on show
        self._typing.flush()
        self.errors.pop("(answers)", None)  # a clash found by the last submit
        for question in self.questionnaire.questions:
            self._check(question)
        if self.errors:
            self._show_status(f"{len(self.errors)} answer(s) need a change before the "
                              "robot can use them.")
            return None
        try:
            if self.store is not None:
                self.store.require("change")
            result = customise(self.protocol, self.answers, options=self.options)
        except AnswerError as error:  # answers that clash, or a call for help taken away
            key = error.question if error.question in self.questionnaire.ids else "(answers)"
            told = error.told(self.questionnaire.question(key).text) \
                if key in self.questionnaire.ids else str(error)
            self.errors[key] = told
            self._show_message(key)
            if isinstance(error, LostCallError):  # told first, saved once confirmed
                self._show_status(f"Nothing was saved. Warning: {error.problem}")
            else:
                self._show_status(f"An answer needs a change before the robot can use "
                                  f"it:\n{told}")
            return None
        except (PlanningFailed, PddlError, CarebookError) as failure:  # no plan, no merge
            return self._fail(failure)
        try:
            version = self.store.save(result) if self.store is not None else None
        except CarebookError as failure:  # a role that may not save, a store in trouble
            return self._fail(failure)
        self.result, self.version = result, version
        saved = f" Saved as version {version.number}." if version else ""
        self._show_status(f"The robot has a new plan.{saved}")
        self._show_result()
        return result

    def _fail(self, failure: Exception) -> None:
        self.failure = str(failure)
        self._show_status(f"Nothing was saved: {self.failure}")

    def revert(self, number: int) -> Version:
        """Go back to a stored version (a new version with its content)."""
        if self.store is None:
            raise AnswerError("(form)", "this form has no store to revert in")
        version = self.store.revert(self.protocol, number)
        self.answers = {**self.questionnaire.defaults(), **version.answers}
        self.errors, self.result, self.failure = {}, None, None
        for key in self.answers:
            self._show_value(key)
            self._show_message(key)
        self._clear_result()
        self.version = version
        self._show_status(f"Went back to version {number} (saved as version "
                          f"{version.number}).")
        return version

    # -- the widgets ----------------------------------------------------------------
    @property
    def widget(self) -> Any:
        """The ipywidgets form (built on first use)."""
        if self._root is None:
            self._root = self._build()
        return self._root

    def _ipython_display_(self) -> None:
        from IPython.display import display

        display(self.widget)

    def _build(self) -> Any:
        import ipywidgets as w

        rows = [w.HTML(f"<h3>{html.escape(self.questionnaire.title)}</h3>")]
        for question in self.questionnaire.questions:
            label = w.HTML(f"<b>{html.escape(question.text)}</b><br><small>"
                           f"{html.escape(question.help)}</small>")
            if question.kind == "yes_no":
                widget = w.ToggleButtons(options=["no", "yes"], value=str(
                    self.questionnaire.normalise({question.id: self.answers[question.id]})
                    [question.id]))
            elif question.kind == "choice":
                widget = w.Dropdown(options=list(question.choices),
                                    value=self.answers[question.id])
            else:
                widget = w.Textarea(value="\n".join(self.answers[question.id] or []),
                                    placeholder="One instruction per line",
                                    layout=w.Layout(width="95%", height="6em"),
                                    continuous_update=True)
            message = w.HTML("")
            widget.observe(self._on_change(question.id), names="value")
            self._widgets[question.id] = widget
            self._messages[question.id] = message
            rows.append(w.VBox([label, widget, message]))
        button = w.Button(description="Submit", button_style="success")
        button.on_click(lambda _: self.submit())
        self._status = w.HTML("")
        self._output = w.Output()
        return w.VBox([*rows, button, self._status, self._output])

    def _on_change(self, question_id: str):
        """A widget's change: sentences are checked once typing pauses (or when the
        caregiver moves on to another question); other answers at once."""
        question = self.questionnaire.question(question_id)

        def changed(change: dict) -> None:
            self._typing.flush(but=question_id)  # left another field: check it now
            value = change["new"]
            if question.kind == "open":
                self.answers[question_id] = [line for line in str(value).splitlines()
                                             if line.strip()]
                self._typing(question_id, lambda: self._check(question))
                return
            self.answers[question_id] = value
            self._check(question)
        return changed

    def _show_value(self, question_id: str) -> None:
        widget = self._widgets.get(question_id)
        if widget is None:
            return
        value = self.answers[question_id]
        question = self.questionnaire.question(question_id)
        if question.kind == "open":
            value = "\n".join(value or []) if isinstance(value, list) else str(value)
        elif question.kind == "yes_no" and question_id not in self.errors:
            value = self.questionnaire.normalise({question_id: value})[question_id]
        if question_id not in self.errors and widget.value != value:
            widget.value = value

    def _show_message(self, question_id: str) -> None:
        message = self._messages.get(question_id)
        if message is not None:
            text = self.errors.get(question_id, "")
            message.value = (f"<pre style='color:#b00020;white-space:pre-wrap'>"
                             f"{html.escape(text)}</pre>" if text else "")

    def _show_status(self, text: str) -> None:
        if self._status is not None:
            self._status.value = f"<pre style='white-space:pre-wrap'>{html.escape(text)}</pre>"

    def _clear_result(self) -> None:
        self.shown = None
        if self._output is not None:
            self._output.clear_output()

    def _show_result(self) -> None:
        self.shown = self.result
        if self._output is None or self.result is None:
            return
        from IPython.display import display

        from carebook.ui.plan_diff import customisation_picture

        self._output.clear_output()
        with self._output:
            print(self.result.diff.text())
            print()
            print(self.result.plain())
            display(customisation_picture(self.result))
