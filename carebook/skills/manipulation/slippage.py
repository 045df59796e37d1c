"""Slippage detection from finger force magnitudes, and the reaction (seed 001 §4.3.3).

RAMCIP detects a grasped object slipping from the magnitude of the 3-D forces its
fingertip sensors measure, with a feature vector that combines time- and
frequency-domain content of short windows of that signal, and reacts by raising the
grip force gradually (§4.3.3, ref. [36]).  Here:

* :func:`record_slip` makes a labelled recording in the simulated home: the table grasp
  (friction only, no hold constraint), a hold with small arm motions (forces change,
  nothing slips), then — unless it is a control recording — the grip torque ramps down
  until the box slides out of the hand.  The label is the truth of the physics engine:
  the box more than :data:`SLIP_DISTANCE` from where it sat in the hand.
  In carebook's hand the box bears on the finger links as well as the tips, so each
  finger's "sensor" is the magnitude of the total contact force on that finger.
* :func:`features` turns a window of force magnitudes (``WINDOW`` samples per finger)
  into time-domain figures (mean, spread, range, mean absolute and peak change) and
  frequency-domain ones (the share of the signal's power in four bands, by FFT).
* :class:`SlipDetector` is a scikit-learn random forest over those features;
  :func:`evaluate` reports the detection rate (slip events flagged within
  ``max_delay``), the false-alarm rate (windows flagged with nothing slipping) and the
  detection delay on recordings it was not trained on.
* :func:`hold_with_reaction` holds a grasp while the detector listens and raises the
  grip each time it fires — the reaction of §4.3.3.
"""

from __future__ import annotations

import io
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from sklearn.ensemble import RandomForestClassifier

from carebook.atomic import write_bytes
from carebook.home import Home
from carebook.home.bullet import pb
from carebook.skills.manipulation.arm_control import ArmController, manipulation_options
from carebook.skills.manipulation.grasp_states import observed_box, surface_of
from carebook.skills.manipulation.grasping import GraspOptions, grasp_from_table
from carebook.skills.manipulation.hand import FINGER_LENGTH, FINGERS, TABLE_OPEN, joints
from carebook.skills.manipulation.kinematics import arm_kinematics
from carebook.skills.manipulation.reaches import READY

WINDOW = 24  # samples (0.1 s at 240 Hz)
HOP = 6  # samples between windows
SLIP_DISTANCE = 0.01  # [m] the box this far from where it sat in the hand: it slipped
CREEP_SPEED = 0.005  # [m/s] slower than this the box is not sliding
BANDS = ((0.0, 5.0), (5.0, 15.0), (15.0, 40.0), (40.0, 120.0))  # [Hz]


@dataclass(frozen=True)
class SlipRecording:
    """A recording at ``rate`` [Hz]: finger force magnitudes (n, 3) [N] of fingers a, b, c,
    whether the box was slipping at each sample, the first slipping sample (−1: none) and
    which samples count (not after the box has left the hand)."""

    seed: int
    rate: float
    forces: np.ndarray
    slipping: np.ndarray
    onset: int
    valid: np.ndarray  # False once the object has left the hand


def finger_force_magnitudes(home: Home, body: int) -> np.ndarray:
    """|Σ f| of the 3-D contact forces (normal + friction) on each finger, from ``body``."""
    vectors = np.zeros((3, 3))
    for c in home.robot.contacts(body):
        if c.link.startswith("finger_"):
            i = FINGERS.index(c.link.split("_")[1])
            vectors[i] += c.normal * c.normal_force + c.lateral.T @ c.friction
    return np.linalg.norm(vectors, axis=1)


def _set_grip(home: Home, grip: float) -> None:
    home.robot.limit_joint_forces({joints(f)[0]: grip / (1 if f == "c" else 2) * FINGER_LENGTH
                                   for f in FINGERS})


def record_slip(seed: int, slip: bool = True, hold: float = 1.0, after: float = 0.6,
                grip: float = 6.0) -> SlipRecording | None:
    """One labelled recording (module docstring); None when the grasp itself failed."""
    rng = np.random.default_rng(seed)
    arm = arm_kinematics()
    with Home("default", seed=seed, script="quiet_evening",
              options=manipulation_options()) as home:
        at = (5.0 + rng.uniform(-0.3, 0.3), 1.75 + rng.uniform(-0.05, 0.05))
        home.place_object("pill_box", at=at, on="kitchen_table")
        home.robot.set_base_pose(at[0], at[1] + 0.7, -np.pi / 2)
        home.robot.set_joint_positions({**arm.named(READY), **TABLE_OPEN})
        ctl = ArmController(home)
        result = grasp_from_table(ctl, "pill_box", observed_box(home, "pill_box"),
                                  surface_of(home, "kitchen_table"),
                                  GraspOptions(attach=False, hold_time=0.2, grip_force=grip))
        if not result.success:
            return None
        body, dt = home.bodies["pill_box"], home.options.dt
        rate = 1.0 / dt
        hold_steps = int((hold + rng.uniform(0.0, 0.5)) * rate)
        ramp = rng.uniform(0.8, 2.0)  # [s] the grip falls to zero over this
        total = hold_steps + int((ramp + after) * rate)
        amplitude, freq = rng.uniform(0.0, 0.03), rng.uniform(0.3, 1.5)  # arm motion
        forces, rel = [], []
        g = grip
        for k in range(total):
            if slip and k >= hold_steps:
                g = max(g - grip * dt / ramp, 0.0)
            _set_grip(home, g)
            vz = amplitude * 2 * np.pi * freq * np.cos(2 * np.pi * freq * k * dt)
            ctl.step(np.array([0.0, 0.0, vz, 0.0, 0.0, 0.0]))
            forces.append(finger_force_magnitudes(home, body))
            home.robot.settle()
            state = pb.getLinkState(home.robot.body, home.robot.links["hand"],
                                    physicsClientId=home.client)
            rot = np.array(pb.getMatrixFromQuaternion(state[1])).reshape(3, 3)
            rel.append(rot.T @ (home.object_position("pill_box") - np.array(state[0])))
    f = np.array(forces)
    slipping, valid = slip_labels(np.array(rel), f, rate)
    onset = int(np.argmax(slipping)) if slipping.any() else -1
    return SlipRecording(seed, rate, f, slipping, onset, valid)


def slip_labels(relative: np.ndarray, forces: np.ndarray, rate: float = 240.0
                ) -> tuple[np.ndarray, np.ndarray]:
    """``(slipping, valid)`` per sample from the object's position in the hand frame
    (n, 3) and the finger forces (n, 3).

    A slip is the object sliding out of the hand: it ends up :data:`SLIP_DISTANCE` from
    where it sat (a loose grip rocks it a few millimetres without that), and it started
    when that final, continuous slide began — the last moment before it the object
    moved slower than :data:`CREEP_SPEED`.  Samples after the object has left the
    fingers are not valid: neither slip nor hold.
    """
    moved = np.linalg.norm(relative - relative[:12].mean(axis=0), axis=1)
    n = len(moved)
    touching = forces.sum(axis=1) > 0.2
    slipping, valid = np.zeros(n, bool), np.ones(n, bool)
    far = np.flatnonzero(moved > SLIP_DISTANCE)
    if len(far) == 0:
        return slipping, valid
    k = max(int(0.05 * rate), 1)
    speed = np.zeros(n)
    speed[k:] = np.linalg.norm(relative[k:] - relative[:-k], axis=1) * rate / k
    end = int(far[0])
    slow = np.flatnonzero(speed[:end] < CREEP_SPEED)
    onset = int(slow[-1]) + 1 if len(slow) else 0
    lost = np.flatnonzero(~touching[end:])
    gone = end + int(lost[0]) if len(lost) else n
    slipping[onset:gone] = True
    valid[gone:] = False
    return slipping, valid


def features(window: np.ndarray, rate: float = 240.0) -> np.ndarray:
    """Time- and frequency-domain features of a ``(WINDOW, 3)`` window of magnitudes."""
    w = np.asarray(window, float)
    total = w.sum(axis=1, keepdims=True)
    signals = np.hstack([w, total])
    d = np.diff(signals, axis=0)
    time_domain = [signals.mean(0), signals.std(0), np.ptp(signals, 0), np.abs(d).mean(0),
                   np.abs(d).max(0), signals[-1] - signals[0]]
    spectrum = np.abs(np.fft.rfft(signals - signals.mean(0), axis=0)) ** 2
    freqs = np.fft.rfftfreq(len(signals), 1.0 / rate)
    power = spectrum.sum(0) + 1e-12
    bands = [spectrum[(freqs >= lo) & (freqs < hi)].sum(0) / power for lo, hi in BANDS]
    return np.concatenate([*time_domain, *bands, [np.log10(power[-1])]])


def windows(recording: SlipRecording) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(X, y, ends)``: features, labels (slipping at the window's last sample) and the
    index of each window's last sample, for the valid windows."""
    f = recording.forces
    ends = np.arange(WINDOW - 1, len(f), HOP)
    ends = ends[recording.valid[ends]]
    x = np.array([features(f[e - WINDOW + 1:e + 1], recording.rate) for e in ends])
    y = recording.slipping[ends]
    return x, y, ends


@dataclass
class SlipDetector:
    """A random forest over :func:`features` (scikit-learn), trained on recordings."""

    seed: int = 0
    model: RandomForestClassifier = field(init=False)

    def __post_init__(self) -> None:
        self.model = RandomForestClassifier(n_estimators=100, min_samples_leaf=2,
                                            class_weight="balanced", random_state=self.seed)

    def fit(self, recordings: list[SlipRecording]) -> SlipDetector:
        xs, ys = zip(*[windows(r)[:2] for r in recordings], strict=True)
        self.model.fit(np.vstack(xs), np.concatenate(ys))
        return self

    def predict(self, recording: SlipRecording) -> tuple[np.ndarray, np.ndarray]:
        """Per window: slipping predicted, and the window's last sample index."""
        x, _, ends = windows(recording)
        return self.model.predict(x).astype(bool), ends

    def slipping(self, window: np.ndarray, rate: float = 240.0) -> bool:
        """Online: is the object slipping, judging the last ``WINDOW`` samples?"""
        return bool(self.model.predict(features(window, rate)[None, :])[0])


@dataclass(frozen=True)
class SlipFigures:
    """Detection rate, false-alarm rate (per window) and mean detection delay [s]."""

    events: int
    detected: int
    detection_rate: float
    false_alarm_rate: float
    mean_delay: float
    delays: tuple[float, ...]


def evaluate(detector: SlipDetector, recordings: list[SlipRecording],
             max_delay: float = 0.3) -> SlipFigures:
    """Score ``detector`` on recordings it was not trained on (module docstring)."""
    delays, events, false, quiet = [], 0, 0, 0
    for rec in recordings:
        flagged, ends = detector.predict(rec)
        truth = rec.slipping[ends]
        before = ends < rec.onset if rec.onset >= 0 else np.ones_like(ends, bool)
        quiet += int((before & ~truth).sum())
        false += int((flagged & before & ~truth).sum())
        if rec.onset >= 0:
            events += 1
            hits = ends[flagged & (ends >= rec.onset)]
            if len(hits) and (hits[0] - rec.onset) / rec.rate <= max_delay:
                delays.append((hits[0] - rec.onset) / rec.rate)
    return SlipFigures(events, len(delays), len(delays) / events if events else 0.0,
                       false / quiet if quiet else 0.0,
                       float(np.mean(delays)) if delays else float("nan"), tuple(delays))


def save_recordings(path: str | Path, recordings: list[SlipRecording]) -> Path:
    """Write recordings to one ``.npz`` file (atomically: never a half-written file)."""
    arrays: dict[str, np.ndarray] = {}
    for i, r in enumerate(recordings):
        arrays[f"r{i}_forces"] = r.forces.astype(np.float32)
        arrays[f"r{i}_slipping"] = r.slipping
        arrays[f"r{i}_valid"] = r.valid
        arrays[f"r{i}_meta"] = np.array([r.seed, r.rate, r.onset], dtype=float)
    buffer = io.BytesIO()
    np.savez_compressed(buffer, **arrays)
    return write_bytes(path, buffer.getvalue())


def load_recordings(path: str | Path) -> list[SlipRecording]:
    """Read recordings written by :func:`save_recordings`."""
    with np.load(path) as data:
        n = len([k for k in data.files if k.endswith("_meta")])
        out = []
        for i in range(n):
            seed, rate, onset = data[f"r{i}_meta"]
            out.append(SlipRecording(int(seed), float(rate),
                                     data[f"r{i}_forces"].astype(float),
                                     data[f"r{i}_slipping"], int(onset), data[f"r{i}_valid"]))
    return out


@dataclass(frozen=True)
class HoldResult:
    """A hold with the slip reaction: still held at the end, when the detector fired [s],
    and the grip force [N] per step."""

    held: bool
    detections: tuple[float, ...]
    grip: np.ndarray


def hold_with_reaction(ctl: ArmController, name: str, detector: SlipDetector | None,
                       seconds: float, grip: float = 6.0, loosen: float = 3.0,
                       raise_by: float = 0.5, max_grip: float = 12.0) -> HoldResult:
    """Hold the grasped object ``name`` for ``seconds`` while the grip loosens by
    ``loosen`` [N/s] (a disturbance); each time ``detector`` flags a slip the grip is
    raised by ``raise_by`` [N] (the gradual increase of §4.3.3).  ``detector=None`` holds
    without the reaction."""
    home = ctl.home
    body, dt = home.bodies[name], home.options.dt
    forces, grips, fired = [], [], []
    g = grip
    for k in range(int(seconds / dt)):
        g = max(g - loosen * dt, 0.0)
        forces.append(finger_force_magnitudes(home, body))
        if detector is not None and k >= WINDOW and k % HOP == 0 and detector.slipping(
                np.array(forces[-WINDOW:]), 1.0 / dt):
            g = min(g + raise_by, max_grip)
            fired.append(k * dt)
        _set_grip(home, g)
        ctl.step(np.zeros(6))
        grips.append(g)
    held = bool(finger_force_magnitudes(home, body).sum() > 0.2)
    return HoldResult(held, tuple(fired), np.array(grips))
