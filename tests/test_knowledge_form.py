"""The caregiver form, driven through its Python API (no browser), and the drawing."""

from __future__ import annotations

import html
import subprocess
import sys
from datetime import UTC, datetime

import pytest

from carebook.knowledge.store import ProtocolStore

pytest.importorskip("ipywidgets")
pytest.importorskip("matplotlib")

from matplotlib.colors import to_hex

from carebook.ui.plan_diff import draw_customisation, save_customisation_figure
from carebook.ui.plan_figure import ADDED_COLOUR
from carebook.ui.questionnaire_form import QuestionnaireForm


@pytest.fixture
def store(tmp_path):
    return ProtocolStore(tmp_path, clock=lambda: datetime(2026, 1, 2, 21, 0, tzinfo=UTC))


def test_fill_checks_each_answer_inline():
    form = QuestionnaireForm("medication")
    errors = form.fill(find_bottle="maybe",
                       instructions=["Before the remindr, turn on the light"])
    assert set(errors) == {"find_bottle", "instructions"}
    assert "answer yes or no" in errors["find_bottle"]
    assert 'did you mean: "Before the reminder, turn on the light."' in errors["instructions"]
    assert form.submit() is None and form.result is None
    form.fill(find_bottle=True, instructions=["Before the reminder, turn on the light."])
    assert form.errors == {}


def test_submit_builds_the_plan_saves_and_reverts(store):
    form = QuestionnaireForm("medication", store=store)
    form.fill(find_bottle="yes")
    result = form.submit()
    assert result is not None and result.graph.solved
    assert form.version.number == 1 and form.version.time.startswith("2026-01-02T21:00")
    assert result.diff.lines[0].startswith("New: if the person cannot find the bottle")
    back = form.revert(0)
    assert back.number == 2 and form.answers["find_bottle"] == "no"


def test_widgets_are_one_per_question_and_messages_show(store):
    form = QuestionnaireForm("wandering", store=store)
    root = form.widget
    assert len(form._widgets) == len(form.questionnaire.questions)
    kinds = {q.id: type(form._widgets[q.id]).__name__ for q in form.questionnaire.questions}
    assert kinds["police_only_if_unreachable"] == "ToggleButtons"
    assert kinds["after_video"] == "Dropdown" and kinds["instructions"] == "Textarea"
    form._widgets["instructions"].value = "Call the polise only if the caregiver is not reachable"
    form._typing.flush()  # the caregiver pauses
    assert "did you mean" in form._messages["instructions"].value
    form._widgets["instructions"].value = ""
    form._widgets["police_only_if_unreachable"].value = "yes"
    # the police are no longer called once the caregiver answers: told, not saved ...
    assert form.submit() is None and store.numbers("wandering") == []
    assert "no longer calls the police" in form._status.value
    assert "Nothing was saved. Warning: this change takes a call for help away" in html.unescape(
        form._status.value)
    assert "no longer calls the police" in form._messages["confirm_removes_emergency"].value
    # ... until the caregiver confirms it on the form
    form._widgets["confirm_removes_emergency"].value = "yes"
    assert form.submit() is not None and "version 1" in form._status.value
    assert "Warning: When the door is still open" in form.result.diff.text()
    assert root is form.widget


def test_failure_is_shown_and_nothing_saved(store):
    form = QuestionnaireForm("medication", store=store)
    form.fill(not_taken="show my video")
    assert form.submit() is None and "video_recorded" in str(form.failure)
    assert store.numbers("medication") == []


def test_read_role_cannot_submit_and_the_form_says_so(store):
    store.grant("reader", "read")
    form = QuestionnaireForm("medication", store=ProtocolStore(store.root, user="reader"))
    form.widget  # noqa: B018 -- the status line
    form.fill(find_bottle="yes")
    assert form.submit() is None and form.result is None and form.version is None
    assert "read" in form.failure and "Nothing was saved" in form._status.value
    assert store.numbers("medication") == []


def test_a_store_that_cannot_be_written_is_told_in_the_form(tmp_path):
    blocker = tmp_path / "not-a-folder"
    blocker.write_text("a file where the store should be", encoding="utf-8")
    form = QuestionnaireForm("medication", store=ProtocolStore(blocker))
    form.widget  # noqa: B018
    form.fill(find_bottle="yes")
    assert form.submit() is None and form.version is None
    assert str(blocker) in form.failure and "Nothing was saved" in form._status.value


class Clock:
    """A stand-in for the event loop: callbacks wait until the test lets time pass."""

    def __init__(self) -> None:
        self.waiting: list[list] = []

    def __call__(self, delay, callback):
        entry = [delay, callback, False]
        self.waiting.append(entry)

        class Handle:
            def cancel(self) -> None:
                entry[2] = True

        return Handle()

    def pass_time(self) -> int:
        due = [e for e in self.waiting if not e[2]]
        self.waiting = []
        for entry in due:
            entry[1]()
        return len(due)


def test_sentences_are_checked_on_a_pause_not_on_every_keystroke(monkeypatch):
    import carebook.ui.questionnaire_form as form_module

    checked: list[str] = []
    real = form_module.parse_sentence

    def counting(sentence, *args, **kwargs):
        checked.append(sentence)
        return real(sentence, *args, **kwargs)

    monkeypatch.setattr(form_module, "parse_sentence", counting)
    clock = Clock()
    form = QuestionnaireForm("medication", schedule=clock)
    box = form._widgets["instructions"] if form.widget else None
    sentence = "If the reminder fails, bring the glasess."  # 41 characters, one typo
    for end in range(1, len(sentence) + 1):  # typed key by key
        box.value = sentence[:end]
    assert checked == [] and form._messages["instructions"].value == ""
    assert clock.pass_time() == 1  # one check waits, restarted by every key
    assert checked == [sentence]
    assert 'did you mean: "If the reminder fails, bring the glasses."' in html.unescape(
        form._messages["instructions"].value)
    # typing again, then leaving for another question checks at once
    box.value = "If the reminder fails, bring the glasses."
    form._widgets["find_bottle"].value = "yes"
    assert checked[-1] == "If the reminder fails, bring the glasses."
    assert form._messages["instructions"].value == "" and clock.pass_time() == 0


def test_drawing_highlights_the_added_steps(tmp_path):
    form = QuestionnaireForm("medication")
    form.fill(find_bottle="yes")
    result = form.submit()
    added = {result.graph.nodes[node_id].action for node_id in result.diff.added}
    assert added == {"find_bottle_success bottle mediciness", "show_bottle bottle bottle",
                     "report_bottle bottle bottle"}
    figure = draw_customisation(result)
    assert len(figure.axes) == 2
    baseline_axes, customised_axes = figure.axes

    def green_steps(ax) -> set[str]:
        return {text.get_text().split("\n? ")[0].replace("\n", " ")
                for text in ax.texts if text.get_bbox_patch() is not None
                and to_hex(text.get_bbox_patch().get_facecolor()) == ADDED_COLOUR}

    # exactly the added steps are green; the steps the baseline already had are not
    assert green_steps(customised_axes) == {a.replace("_", " ") for a in added}
    assert green_steps(baseline_axes) == set()
    path = save_customisation_figure(result, tmp_path / "fig6.svg")
    svg = path.read_text(encoding="utf-8")
    assert svg.count(f"fill: {ADDED_COLOUR}") == len(added) == 3  # one green box each


def test_knowledge_imports_without_widgets_or_matplotlib():
    code = ("import sys; import carebook.knowledge.customise, carebook.knowledge.store, "
            "carebook.knowledge.diagnosis, carebook.commands.customize; "
            "bad = [m for m in ('ipywidgets', 'matplotlib') if m in sys.modules]; "
            "print(bad); raise SystemExit(1 if bad else 0)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=False)
    assert done.returncode == 0, done.stdout + done.stderr


def test_a_mistyped_question_id_does_not_lock_the_form():
    form = QuestionnaireForm("medication")
    errors = form.fill(find_botle="yes")
    assert "there is no such question" in errors["find_botle"]
    assert 'did you mean: "find_bottle"' in errors["find_botle"]
    assert form.submit() is None  # the typo is not silently dropped
    assert form.fill(find_bottle="yes") == {}
    result = form.submit()
    assert result is not None and result.answers["find_bottle"] == "yes"


def test_answers_that_clash_are_an_error_of_the_question_not_a_crash():
    form = QuestionnaireForm("medication")
    form.widget  # noqa: B018 -- build the widgets: the Submit button calls submit()
    assert form.fill(not_taken="play calm music",
                     instructions=["If the person is not found, play calm music."]) == {}
    assert form.submit() is None and form.result is None
    assert "already adds this step elsewhere" in form.errors["instructions"]
    assert "already adds this step" in form._messages["instructions"].value
    assert "Anything else?" in form._status.value  # the question as the caregiver reads it
    form.fill(instructions=[])
    assert form.submit() is not None and form.errors == {}


def test_revert_clears_errors_and_shows_the_reverted_answers(store):
    form = QuestionnaireForm("medication", store=store)
    form.widget  # noqa: B018
    form.fill(find_bottle="yes")
    assert form.submit() is not None
    form.fill(find_bottle="maybe", not_taken="show my video")
    assert form.submit() is None and form.failure is None and "find_bottle" in form.errors
    form.fill(find_bottle="no")
    assert form.submit() is None and "video_recorded" in form.failure
    form.fill(find_bottle="yes", not_taken="nothing")
    form.fill(find_bottle="maybe", not_taken="show my video")  # the widget keeps "yes"
    assert form._widgets["find_bottle"].value == "yes"
    form.revert(0)
    assert form.errors == {} and form.failure is None and form.result is None
    assert form._widgets["find_bottle"].value == "no"
    assert form._widgets["not_taken"].value == "nothing"
    assert form._messages["find_bottle"].value == ""
    assert form.submit() is not None and form.version.number == 3


def test_errors_name_the_question_by_its_text_and_point_at_the_word_not_understood():
    form = QuestionnaireForm("medication")
    asked = form.questionnaire.question("find_bottle").text
    message = form.fill(find_bottle="perhaps")["find_bottle"]
    assert message.startswith(f'the question "{asked}": "perhaps": answer yes or no')
    assert "'find_bottle'" not in message
    typo = form.fill(find_bottle="yes", instructions=[
        "If the person cannot find the glases, show the glasses"])["instructions"]
    assert typo.startswith('the question "Anything else? Write one instruction per line.", '
                           "sentence 1:")
    assert 'does not understand "glases"' in typo and "(at 'the')" not in typo


def test_a_failed_submit_clears_the_plan_shown_before():
    form = QuestionnaireForm("medication")
    form.widget  # noqa: B018 -- the output area under Submit
    form.fill(find_bottle="yes")
    first = form.submit()
    assert first is not None and form.shown is first
    form.fill(not_taken="show my video")  # needs a video the caregiver has not recorded
    assert form.submit() is None and form.shown is None
    assert "Nothing was saved" in form._status.value
    form.fill(video_recorded="yes")
    again = form.submit()
    assert again is not None and form.shown is again
