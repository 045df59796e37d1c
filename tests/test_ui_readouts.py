"""What the notebooks print (issue 16, item 6): rounded, named figures and small tables in
place of dataclass reprs, long float reprs and bare dicts."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from carebook.home.person import PersonEvent
from carebook.planner.validate import Validation
from carebook.skills.manipulation.reaches import FamilyFigures, WeightingComparison
from carebook.skills.manipulation.slippage import SlipFigures
from carebook.skills.perception.activity import Sighting, Triplet
from carebook.trials.episodes import EpisodeRecord
from carebook.trials.faults import load_faults
from carebook.ui import readouts


def test_a_table_aligns_its_columns_and_renders_as_html() -> None:
    table = readouts.Table(("drive", "travelled"), (("to the person", "2.0 m"),
                                                    ("to the shelf", "14.6 m")), "drives")
    lines = str(table).splitlines()
    assert lines[0] == "drives" and lines[1].startswith("drive") and "travelled" in lines[1]
    assert lines[3].endswith(" 2.0 m") and lines[4].endswith("14.6 m")  # numbers right
    assert len(lines[3]) == len(lines[4])  # one width per column
    page = table._repr_html_()
    assert ">drives</caption>" in page and "<td style=\"text-align:right\">2.0 m" in page
    assert readouts.Table(("a",), (("<b>",),))._repr_html_().count("&lt;b&gt;") == 1
    with pytest.raises(ValueError, match="2 cells for 1 columns"):
        readouts.Table(("a",), (("x", "y"),))


def test_slip_figures_read_as_a_sentence_not_a_repr() -> None:
    figures = SlipFigures(5, 4, 0.8, 0.019271948608137045, 0.065,
                          (0.1125, 0.0875, 0.016666666666666666, 0.04))
    text = readouts.slip_figures(figures)
    assert text == ("4 of 5 slips detected (80%), 65 ms after the slip began on average "
                    "(17–112 ms); false alarms in 1.9% of the windows before a slip")
    none = readouts.slip_figures(SlipFigures(1, 0, 0.0, 0.0, float("nan"), ()))
    assert none.startswith("0 of 1 slip detected (0%);")


def test_weightings_and_grasp_candidates_are_tables_with_units() -> None:
    figures = {name: {"table": FamilyFigures(reached, mean, worst, (mean,))}
               for name, reached, mean, worst in (("plain", 0.0, 0.0, 0.0),
                                                  ("weighted", 1.0, 0.12549, 0.1))}
    table = readouts.weighting_table(WeightingComparison(0, 3, figures))
    assert table.rows == (("table", "plain", "plain J⁺ (W = I)", "0%", "0.000", "0.000"),
                          ("table", "weighted", "W₀·w(q, q̇), §4.2", "100%", "0.125", "0.100"))
    first, second = str(table).splitlines()[-2:]  # q̇'s dot takes no column
    assert first.index("0%") + 1 == second.index("100%") + 2
    candidate = SimpleNamespace(state=SimpleNamespace(label="u=-x_O"), reachable=True,
                                collision_free=False, score=0.0719999)
    assert readouts.grasp_candidates(SimpleNamespace(candidates=[candidate])).rows == (
        ("u=-x_O", "yes", "no", "+0.072"),)


def test_velocities_and_drives_in_words() -> None:
    assert readouts.velocity((0.5, -0.6999999999999999)) == "0.50 m/s, turning right at 0.70 rad/s"
    assert readouts.velocity((0.05, 1e-17)) == "0.05 m/s, straight on"
    assert readouts.velocity((0.2, 0.3)).endswith("turning left at 0.30 rad/s")
    assert "stop and replan" in readouts.velocity(None)
    moved = SimpleNamespace(succeeded=True, travelled=2.04, duration=7.94, replans=28,
                            reason="succeeded")
    still = SimpleNamespace(succeeded=True, travelled=0.0, duration=0.0, replans=1,
                            reason="succeeded")
    stuck = SimpleNamespace(succeeded=False, travelled=1.1, duration=30.0, replans=9,
                            reason="door_shut")
    table = readouts.drives({"to the person": moved, "within reach": still, "out": stuck})
    assert table.rows == (("to the person", "arrived", "2.0 m", "7.9 s", "28"),
                          ("within reach", "already in place", "0.0 m", "0.0 s", "1"),
                          ("out", "door shut", "1.1 m", "30.0 s", "9"))


def test_the_ramcip_readouts_name_what_a_dict_and_a_list_held() -> None:
    assert readouts.place_names({"shelf": "kitchen_counter", "parking": "charging_station"}) \
        == "shelf is the kitchen counter, parking is the charging station"
    truth = [{"t": 72011.829, "what": "took_medication", "detail": "pill_box"}]
    assert readouts.person_did(truth) == "20:00:11  took medication (pill box)"
    events = [PersonEvent(72007.9, "picked_up", "pill_box"), PersonEvent(72010.0, "sat_down")]
    assert readouts.person_did(events, since=72000.0) == (
        "   7.9 s  picked up (pill box)\n  10.0 s  sat down")
    assert readouts.person_did([]) == "the person's log says nothing happened"


def test_the_task_mapping_is_a_table_of_every_action() -> None:
    from carebook.executive.ramcip import load_task_planner

    planner = load_task_planner()
    table = readouts.task_mapping(planner)
    assert [row[0] for row in table.rows] == list(planner.bindings)
    act3 = next(row for row in table.rows if row[0] == "Act3")
    assert act3 == ("Act3", "fetch_pill_box(grasp, shelf)", "pill_box_grasped",
                    "pill_box_not_grasped")


def test_the_intake_timeline_puts_truth_and_recognition_in_time_order() -> None:
    took = Triplet("take", "pill_box", "held", "takes a pill")
    table = readouts.intake_timeline(
        [PersonEvent(72011.9, "took_medication", "pill_box"), PersonEvent(72007.9, "picked_up",
                                                                           "pill_box")],
        [Sighting(72008.8, took)])
    assert table.rows == (("20:00:07.9", "picked up (pill box)", ""),
                          ("20:00:08.8", "", "takes a pill"),
                          ("20:00:11.9", "took medication (pill box)", ""))


def test_trial_readouts_faults_validation_episodes_and_terminals() -> None:
    faults = load_faults("paper")
    table = readouts.fault_table(faults)
    assert len(table.rows) == len(faults.kinds) and table.columns[0] == "fault"
    misheard = next(r for r in table.rows if r[0] == "misheard answer")
    assert misheard[1] == "remind_medication (medication reminder)" and misheard[5] == "3 of 84"
    header, _, *lines = str(table).splitlines()[1:]
    at = header.index("category")  # every row's category starts under its header
    assert {line[at:].split("  ")[0] for line in lines} == {
        k.category.replace("_", " ") for k in faults.kinds}
    assert readouts.validation(Validation(True, 16)) == (
        "valid: the plan reaches the goal in every one of the 16 initial worlds (run world by "
        "world)")
    bad = readouts.validation(Validation(False, 4, ["world 2: goal not reached"]))
    assert bad == "not valid (1 problem in 4 worlds): world 2: goal not reached"
    record = EpisodeRecord(3, 12, "ramcip", "pomdp", False, "terminated", False,
                           "localisation", truth=False,
                           path=["look_for_person() -> person_is_found",
                                 "fetch_pill_box(navigate, shelf) -> terminated"])
    assert readouts.episode_story(record) == (
        "seed 12: terminated by a localisation error, verdict wrong (the person did not "
        "take it)\n  1. look_for_person() -> person_is_found\n"
        "  2. fetch_pill_box(navigate, shelf) -> terminated")
    ends = [SimpleNamespace(terminal=t) for t in ("aborted", "completed", "completed")]
    assert readouts.terminal_counts(ends) == "completed 2, aborted 1"


def test_a_table_shows_as_text_in_a_plain_console_too() -> None:
    table = readouts.Table(("a", "b"), (("x", "1"),))
    assert repr(table) == str(table) == "a  b\n-  -\nx  1"


def test_the_doors_of_a_home_with_their_leaves_and_state() -> None:
    from carebook.home import Home

    with Home("default", seed=1, script=[]) as home:
        home.close_door("kitchen_living")
        rows = {row[0]: row for row in readouts.doors(home).rows}
        assert set(rows) == set(home.layout.doors)
        assert rows["kitchen_living"][3] == "closed" and rows["hall_kitchen"][3] == "open"
        door = home.layout.doors["kitchen_living"]
        assert rows["kitchen_living"][1] == " and ".join(r.replace("_", " ")
                                                         for r in door.between)
        assert rows["kitchen_living"][2] == door.kind
