"""Replaying a recorded episode at a speed a person can follow (issue 16, item 2).

An :class:`~carebook.ui.meshcat_view.EpisodeRecorder` samples the home every ``every``
seconds of simulated time while something moves; while everything is still, the home's
clock jumps ahead, so a still spell is one long gap between two samples.
:func:`playback_timeline` turns the sample times into animation times in *simulated*
seconds -- the animation plays at the speed of the simulated clock times a chosen
factor -- with each still gap shortened to one sample interval, so a ten-minute wait
does not freeze the replay for ten minutes at 1x.

:func:`playback_bar` is the control a static 3D page carries under the view: play /
pause, a time slider and the simulated clock (``HH:MM:SS``) of the moment shown, with a
speed choice; the animation does not start by itself.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass

SPEEDS = (0.5, 1.0, 2.0, 5.0, 10.0)  # the speed factors a page offers
FRAME_RATE = 20  # [frames per animation second] meshcat keyframes are whole frames


@dataclass(frozen=True)
class PlaybackTimeline:
    """When each recorded sample is shown, and what the clock said then.

    Attributes
    ----------
    times
        Animation time of each sample [s of simulated time, still gaps shortened].
    clock
        The home's clock at each sample [s since midnight].
    speed
        The speed factor the page starts at (1.0: as fast as the simulated clock).
    """

    times: tuple[float, ...]
    clock: tuple[float, ...]
    speed: float = 1.0

    @property
    def duration(self) -> float:
        """Animation seconds at 1x (the replay lasts ``duration / speed`` seconds)."""
        return self.times[-1] if self.times else 0.0

    def frames(self) -> list[int]:
        """Each sample's meshcat keyframe number at :data:`FRAME_RATE` (strictly rising)."""
        out: list[int] = []
        for t in self.times:
            frame = round(t * FRAME_RATE)
            out.append(max(frame, out[-1] + 1) if out else frame)
        return out

    def clock_at(self, time: float) -> float:
        """The simulated clock [s] at animation ``time`` (the last sample not after it)."""
        shown = self.clock[0]
        for t, c in zip(self.times, self.clock, strict=True):
            if t > time + 1e-9:
                break
            shown = c
        return shown


def playback_timeline(clock: Sequence[float], every: float, speed: float = 1.0
                      ) -> PlaybackTimeline:
    """Animation times for samples taken at the simulated ``clock`` times [s].

    A gap between two samples longer than ``every`` (the clock jumped over a still
    spell) is shown as ``every``; other gaps keep their length, so the replay runs at
    ``speed`` times the simulated clock.

    Raises
    ------
    ValueError
        If ``every`` or ``speed`` is not positive, or the clock runs backwards.
    """
    if every <= 0 or speed <= 0:
        raise ValueError(f"every ({every}) and speed ({speed}) must be positive")
    times: list[float] = []
    for i, now in enumerate(clock):
        if i == 0:
            times.append(0.0)
            continue
        gap = now - clock[i - 1]
        if gap < 0:
            raise ValueError(f"the clock runs backwards at sample {i}: {clock[i - 1]} > {now}")
        times.append(times[-1] + min(gap, every))
    return PlaybackTimeline(tuple(times), tuple(float(c) for c in clock), speed)


def playback_bar(timeline: PlaybackTimeline) -> str:
    """HTML and script of the play / pause, time slider, clock and speed control.

    Drives meshcat's own animator (``viewer.animator``) in the page the script is put in
    after the scene's commands; hidden when the page holds no animation.
    """
    options = "".join(f'<option value="{s:g}"{" selected" if s == timeline.speed else ""}>'
                      f"{s:g}&times;</option>" for s in sorted({*SPEEDS, timeline.speed}))
    data = json.dumps({"times": timeline.times, "clock": timeline.clock})
    return (
        '<div id="carebook-playback" style="position:fixed;left:0;right:0;bottom:0;'
        "display:none;align-items:center;gap:8px;padding:4px 8px;font:13px sans-serif;"
        'background:rgba(255,255,255,0.85)">'
        '<button id="carebook-play" style="width:5em">&#9654; play</button>'
        '<input id="carebook-time" type="range" min="0" step="0.01" value="0" '
        'style="flex:1" aria-label="time">'
        '<span id="carebook-clock" style="font-family:monospace">--:--:--</span>'
        '<label>speed <select id="carebook-speed">' + options + "</select></label></div>\n"
        "<script>\n(function () {\n"
        f"  const timeline = {data};\n"
        "  const animator = viewer.animator;\n"
        "  if (!animator || !animator.duration) return;\n"
        "  const bar = document.getElementById('carebook-playback');\n"
        "  const button = document.getElementById('carebook-play');\n"
        "  const slider = document.getElementById('carebook-time');\n"
        "  const clock = document.getElementById('carebook-clock');\n"
        "  const speed = document.getElementById('carebook-speed');\n"
        "  bar.style.display = 'flex';\n"
        "  slider.max = animator.duration;\n"
        "  animator.mixer.timeScale = Number(speed.value);\n"
        "  animator.play(); animator.pause(); animator.seek(0);  // ready, not running\n"
        "  function shown(t) {\n"
        "    let c = timeline.clock[0];\n"
        "    for (let i = 0; i < timeline.times.length && timeline.times[i] <= t + 1e-6; i++)"
        " c = timeline.clock[i];\n"
        "    const s = Math.round(c), h = Math.floor(s / 3600) % 24;\n"
        "    const pad = (n) => String(n).padStart(2, '0');\n"
        "    return pad(h) + ':' + pad(Math.floor(s / 60) % 60) + ':' + pad(s % 60);\n"
        "  }\n"
        "  button.onclick = () => {\n"
        "    if (animator.playing) { animator.pause(); return; }\n"
        "    if (Number(slider.value) >= animator.duration - 1e-3) animator.seek(0);\n"
        "    animator.play();\n"
        "  };\n"
        "  speed.onchange = () => { animator.mixer.timeScale = Number(speed.value); };\n"
        "  slider.oninput = () => { animator.pause(); animator.seek(Number(slider.value)); };\n"
        "  let was = false;\n"
        "  function tick() {\n"
        "    const t = animator.actions.reduce((m, a) => Math.max(m, a.time), 0);\n"
        "    if (animator.playing) slider.value = t;\n"
        "    else if (was) {  // the end: stay there, not back at the start\n"
        "      slider.value = animator.duration; animator.seek(animator.duration);\n"
        "    }\n"
        "    was = animator.playing;\n"
        "    clock.textContent = shown(Number(slider.value));\n"
        "    button.innerHTML = animator.playing ? '&#10074;&#10074; pause' : '&#9654; play';\n"
        "    requestAnimationFrame(tick);\n"
        "  }\n"
        "  tick();\n"
        "})();\n</script>\n")
