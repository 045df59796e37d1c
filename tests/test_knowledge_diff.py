"""What a customisation changed: only the caregiver's new steps are new (and green)."""

from __future__ import annotations

from carebook.knowledge.customise import customise


def test_baseline_steps_after_a_re_read_sensor_are_not_new():
    result = customise("wandering", {"after_request": "turn on the light"})
    added = {result.graph.nodes[i].schema for i in result.diff.added}
    assert added == {"turn_on_light"}  # the video, the calls, the checks were there before
    assert result.diff.lines == ("New: if the reminder fails, the robot turns on the light.",)
    assert not any("video" in line for line in result.diff.lines)


def test_medication_calm_music_paints_only_the_music_green():
    result = customise("medication", {"not_taken": "play calm music"})
    assert [result.graph.nodes[i].schema for i in result.diff.added] == ["play_music"]
    assert result.diff.gone == ()
