"""What the notebooks print, in words and tables a person reads (issue 16, item 6).

The skills, trials and planner return plain dataclasses; their reprs are for tests and
debuggers (``SlipFigures(events=5, ..., delays=(np.float64(0.1125), ...))``,
``0.04999999999999999``).  Each function here takes one such result and returns what a
notebook shows instead: a sentence with rounded, named figures and units, or a
:class:`Table` that prints as aligned text and renders as an HTML table in JupyterLab.
"""

from __future__ import annotations

import html
import math
import re
import unicodedata
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from carebook.home.clock import format_time

#: the weightings of seed 001 §4.2 as the notebooks and figures name them
WEIGHTING_NAMES = {"plain": "plain J⁺ (W = I)", "metric": "metric W₀",
                   "weighted": "W₀·w(q, q̇), §4.2"}
_NUMBER = re.compile(r"^[-+−]?\d[\d.,]*\s*(%|[a-zA-Z°/]+)?$")  # right-aligned cells


@dataclass(frozen=True, repr=False)
class Table:
    """A small table of formatted cells: ``print()`` it, or let JupyterLab render it
    (HTML; a plain console shows the same aligned text as ``print``).

    Raises
    ------
    ValueError
        If a row has more or fewer cells than there are columns.
    """

    columns: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]
    title: str = ""

    def __post_init__(self) -> None:
        for row in self.rows:
            if len(row) != len(self.columns):
                raise ValueError(f"row {row} has {len(row)} cells for {len(self.columns)} "
                                 f"columns {self.columns}")

    def _right(self, column: int) -> bool:
        cells = [row[column] for row in self.rows if row[column]]
        return bool(cells) and all(_NUMBER.match(c) for c in cells)

    def __str__(self) -> str:
        widths = [max(_width(c), *(_width(r[i]) for r in self.rows)) if self.rows
                  else _width(c) for i, c in enumerate(self.columns)]
        right = [self._right(i) for i in range(len(self.columns))]

        def line(cells: Sequence[str]) -> str:
            pads = [" " * (w - _width(c)) for c, w in zip(cells, widths, strict=True)]
            return "  ".join(p + c if r else c + p
                             for c, p, r in zip(cells, pads, right, strict=True)).rstrip()

        out = [self.title] if self.title else []
        out += [line(self.columns), "  ".join("-" * w for w in widths)]
        out += [line(row) for row in self.rows]
        return "\n".join(out)

    __repr__ = __str__

    def _repr_html_(self) -> str:
        right = [self._right(i) for i in range(len(self.columns))]

        def cell(tag: str, text: str, r: bool) -> str:
            style = ' style="text-align:right"' if r else ' style="text-align:left"'
            return f"<{tag}{style}>{html.escape(text)}</{tag}>"

        head = "".join(cell("th", c, r) for c, r in zip(self.columns, right, strict=True))
        body = "".join("<tr>" + "".join(cell("td", c, r) for c, r in zip(row, right,
                                                                          strict=True))
                       + "</tr>" for row in self.rows)
        caption = (f'<caption style="text-align:left">{html.escape(self.title)}</caption>'
                   if self.title else "")
        return f"<table>{caption}<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def _width(text: str) -> int:
    """Columns ``text`` takes in a monospace font (combining marks such as q̇'s dot: none)."""
    return sum(not unicodedata.combining(c) for c in text)


def _words(symbol: str) -> str:
    return str(symbol).replace("_", " ")


def _yes(flag: bool) -> str:
    return "yes" if flag else "no"


def _plural(count: int, noun: str) -> str:
    return f"{count} {noun}{'' if count == 1 else 's'}"


# -- 04: RAMCIP on the robot ----------------------------------------------------------------
def task_mapping(planner) -> Table:
    """The POMDP's actions and the task call each runs, with its two outcomes
    (``planner``: :class:`carebook.pomdp.task_planner.TaskPlanner`)."""
    return Table(("action", "task it runs", "ω1 (success)", "ω2 (failure)"),
                 tuple((action, str(b.call), b.w1, b.w2)
                       for action, b in planner.bindings.items()),
                 "Table 1's actions as tasks on the robot (assets/pomdp/tasks.yaml)")


def place_names(landmarks: Mapping[str, str]) -> str:
    """``"shelf is the kitchen counter, ..."``: how place symbols bind to the home."""
    return ", ".join(f"{symbol} is the {_words(place)}" for symbol, place in landmarks.items())


def person_did(events: Iterable[Any], since: float | None = None) -> str:
    """What the person did, one line per ground-truth event: ``20:00:11  took medication
    (pill box)``; ``events`` are person-log entries (``time``/``what``/``detail``) or
    their JSON form (``t``/``what``/``detail``); ``since`` [s] prints seconds after it."""
    lines = []
    for e in events:
        t, what, detail = ((e["t"], e["what"], e.get("detail", "")) if isinstance(e, Mapping)
                           else (e.time, e.what, e.detail))
        when = f"{t - since:6.1f} s" if since is not None else format_time(t)
        lines.append(f"{when}  {_words(what)}" + (f" ({_words(detail)})" if detail else ""))
    return "\n".join(lines) if lines else "the person's log says nothing happened"


# -- 05: navigation ------------------------------------------------------------------------
def velocity(command: tuple[float, float] | None) -> str:
    """A DWA command ``(v, ω)`` in words: ``"0.50 m/s, turning right at 0.70 rad/s"``."""
    if command is None:
        return "none: V_safe is empty, stop and replan"
    v, w = (float(x) for x in command)
    turn = ("straight on" if abs(w) < 5e-3 else
            f"turning {'left' if w > 0 else 'right'} at {abs(w):.2f} rad/s")
    return f"{v:.2f} m/s, {turn}"


def drive_result(outcome) -> str:
    """How a drive ended: ``arrived``, ``already in place`` (it started where it had to
    be) or its reason in words (``blocked``, ``door shut``)."""
    if outcome.succeeded:
        return "already in place" if outcome.travelled < 0.05 else "arrived"
    return _words(outcome.reason)


def drives(outcomes: Mapping[str, Any]) -> Table:
    """One row per named drive (:class:`~carebook.skills.navigation.navigate.
    NavigationOutcome`): how it ended, metres, simulated seconds, replans."""
    return Table(("drive", "result", "travelled", "simulated time", "replans"),
                 tuple((name, drive_result(o), f"{o.travelled:.1f} m", f"{o.duration:.1f} s",
                        str(o.replans)) for name, o in outcomes.items()))


def doors(home) -> Table:
    """Each door of a home: the rooms it joins, its leaf and whether it is open now."""
    return Table(("door", "between", "leaf", "now"),
                 tuple((name, " and ".join(_words(r) for r in door.between),
                        door.kind if door.leaf else "none (a doorway)", home.door_state(name))
                       for name, door in home.layout.doors.items()))


# -- 06: manipulation ----------------------------------------------------------------------
def weighting_table(comparison) -> Table:
    """Per family of reaches and weighting: the share reached and how close the arm came
    to a joint limit (normalised distance: 0 at a limit, 0.5 mid-range)."""
    return Table(("reaches", "weighting", "W", "reached", "closest to a limit: mean",
                  "worst"),
                 tuple((family, name, WEIGHTING_NAMES.get(name, ""), f"{reached:.0%}",
                        f"{mean:.3f}", f"{worst:.3f}")
                       for family, name, reached, mean, worst in comparison.rows()),
                 f"joint-limit weighting, {comparison.per_family} seeded reaches per family")


def grasp_candidates(result) -> Table:
    """The ranked initial grasp states of a grasp (``GraspResult.candidates``)."""
    return Table(("grasp state", "reachable (IK)", "clear of the scene", "score"),
                 tuple((c.state.label, _yes(c.reachable), _yes(c.collision_free),
                        f"{c.score:+.3f}") for c in result.candidates))


def slip_figures(figures) -> str:
    """Slip detection on held-out recordings (``SlipFigures``) in one sentence."""
    text = f"{figures.detected} of {_plural(figures.events, 'slip')} detected " \
           f"({figures.detection_rate:.0%})"
    if figures.delays:
        delays = [1000 * float(d) for d in figures.delays]
        text += (f", {1000 * figures.mean_delay:.0f} ms after the slip began on average "
                 f"({min(delays):.0f}–{max(delays):.0f} ms)")
    return text + f"; false alarms in {figures.false_alarm_rate:.1%} of the windows before a slip"


# -- 07: perception ------------------------------------------------------------------------
def intake_timeline(person_log: Iterable[Any], seen: Iterable[Any]) -> Table:
    """What the person did (ground truth) beside what the robot recognised, in time order
    (``seen``: the watch report's sightings)."""
    rows = [(e.time, 0, _words(e.what) + (f" ({_words(e.detail)})" if e.detail else ""), "")
            for e in person_log]
    rows += [(s.time, 1, "", str(s.triplet)) for s in seen]
    rows.sort(key=lambda r: (r[0], r[1]))

    def tenths(t: float) -> str:
        whole, tenth = divmod(math.floor(10 * t + 0.5), 10)  # half a tenth rounds up
        return f"{format_time(whole)}.{tenth}"

    return Table(("time", "the person did (truth)", "the robot recognised"),
                 tuple((tenths(t), did, recognised) for t, _, did, recognised in rows))


# -- 09: trials ----------------------------------------------------------------------------
def fault_table(model) -> Table:
    """The kinds of a fault model (``carebook.trials.faults.FaultModel``); ``target``:
    how many of the seed's 84 runs the kind is calibrated to end."""
    def task(k) -> str:
        return f"{k.task} ({_words(k.step)})" if k.step else k.task

    return Table(("fault", "strikes", "category", "effect", "rate per call",
                  "target", "carebook's recovery"),
                 tuple((_words(k.name), task(k), _words(k.category), k.effect, f"{k.rate:.3f}",
                        f"{k.target} of 84" if k.target is not None else "",
                        _words(k.recovery.strategy) if k.recovery else "none")
                       for k in model.kinds),
                 f"fault model {model.name!r}")


def validation(result) -> str:
    """A plan's validation (``carebook.planner.Validation``) in one sentence."""
    how = {"worlds": "run world by world", "beliefs": "run on belief states"}.get(
        result.method, result.method)
    if result.valid:
        return (f"valid: the plan reaches the goal in every one of the {result.worlds} "
                f"initial worlds ({how})")
    return (f"not valid ({_plural(len(result.problems), 'problem')} in "
            f"{result.worlds} worlds): " + "; ".join(result.problems))


def episode_story(record) -> str:
    """One trial episode (``EpisodeRecord``): how it ended and its numbered calls."""
    truth = {True: "the person took the medication", False: "the person did not take it",
             None: "no ground truth"}[record.truth]
    ended = _words(record.terminal)
    if record.correct:
        head = f"seed {record.seed}: {ended}, verdict right ({truth})"
    else:
        cause = f" by a {_words(record.category)} error" if record.category else ""
        head = f"seed {record.seed}: {ended}{cause}, verdict wrong ({truth})"
    steps = [f"{i:3d}. {step}" for i, step in enumerate(record.path, 1)]
    return "\n".join([head, *steps])


TERMINALS = ("completed", "terminated", "aborted", "step_limit", "crashed")


def terminal_counts(records: Iterable[Any]) -> str:
    """How a batch's episodes ended: ``"completed 29, aborted 1"`` (none: left out)."""
    counts: dict[str, int] = {}
    for r in records:
        counts[r.terminal] = counts.get(r.terminal, 0) + 1
    order = [*TERMINALS, *sorted(set(counts) - set(TERMINALS))]
    return ", ".join(f"{_words(k)} {counts[k]}" for k in order if k in counts)
