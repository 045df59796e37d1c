"""The RAMCIP POMDP's value objects and their fixed-order lists (seed 001 §5.1, Table 1).

A state is ``(stage, medication, fault)`` with its level of robot alert; an action is a
row of Table 1; an observation is Table 1's ``<action>_w1`` / ``<action>_w2``.  Value
objects as pomdp-py wants them (``__eq__``, ``__hash__``, ``__repr__``); the lists are
built in the parameter file's order, never from a set.
"""

from __future__ import annotations

import pomdp_py

from carebook.pomdp.parameters import RamcipParameters

TAKEN = ("taken_before", "taken_now")


class RamcipState(pomdp_py.State):
    """``(stage, medication, fault)``; ``level`` is the stage's LoRA, ``high`` if faulty."""

    def __init__(self, stage: str, medication: str, fault: bool = False, level: str = ""):
        self.stage, self.medication, self.fault, self.level = stage, medication, fault, level
        self._hash = hash((stage, medication, fault))
        self.index = -1  # position in RamcipSpaces.states (set there): the samplers' tables

    @property
    def taken(self) -> bool:
        """Whether the person has taken the medication (the verdict's ground truth)."""
        return self.medication in TAKEN

    def _key(self) -> tuple[str, str, bool]:
        return (self.stage, self.medication, self.fault)

    def __hash__(self) -> int:
        return self._hash

    def __eq__(self, other: object) -> bool:
        return self is other or (isinstance(other, RamcipState) and self._key() == other._key())

    def __repr__(self) -> str:
        return f"S{{{self.stage}}}({self.medication}{', fault' if self.fault else ''})"


class RamcipAction(pomdp_py.Action):
    """One action of Table 1, e.g. ``Act2`` (group ``Act``)."""

    def __init__(self, name: str, group: str):
        self.name, self.group = name, group
        self._hash = hash(name)
        self.index = -1  # position in RamcipSpaces.actions (set there)

    def __hash__(self) -> int:
        return self._hash

    def __eq__(self, other: object) -> bool:
        return self is other or (isinstance(other, RamcipAction) and self.name == other.name)

    def __repr__(self) -> str:
        return f"A{{{self.name}}}"


class RamcipObservation(pomdp_py.Observation):
    """Table 1's observation ``index`` (1 or 2) of ``action``, e.g. ``Act2_w1``."""

    def __init__(self, action: str, index: int):
        self.action, self.index = action, index
        self._hash = hash((action, index))  # POUCT's tree looks observations up per step

    @property
    def name(self) -> str:
        return f"{self.action}_w{self.index}"

    def __hash__(self) -> int:
        return self._hash

    def __eq__(self, other: object) -> bool:
        return self is other or (isinstance(other, RamcipObservation)
                                 and self.action == other.action and self.index == other.index)

    def __repr__(self) -> str:
        return f"Ω{{{self.action}_ω{self.index}}}"


class RamcipSpaces:
    """The fixed-order state, action and observation lists of one parameter set."""

    def __init__(self, params: RamcipParameters):
        self.params = params
        states = []
        for stage, level in params.stages.items():
            for medication in params.medication:
                for fault in ((False,) if stage == "L0" else (False, True)):
                    states.append(RamcipState(stage, medication, fault,
                                              "high" if fault else level))
        self.states: list[RamcipState] = states
        self.actions = [RamcipAction(n, s.group) for n, s in params.actions.items()]
        self.observations = [RamcipObservation(a.name, i) for a in self.actions for i in (1, 2)]
        for i, item in enumerate(states):
            item.index = i
        for i, item in enumerate(self.actions):
            item.index = i
        self._by_key = {s._key(): s for s in states}
        #: per stage, the first action that applies there (Monitor at L0)
        self.own_action = {stage: next((n for n, spec in params.actions.items()
                                        if stage in spec.moves), "Monitor")
                           for stage in params.stages}
        self._action_by_name = {a.name: a for a in self.actions}

    def state(self, stage: str, medication: str, fault: bool = False) -> RamcipState:
        """The state object with these fields (shared, so it carries its level)."""
        return self._by_key[(stage, medication, fault if stage != "L0" else False)]

    def action(self, name: str) -> RamcipAction:
        return self._action_by_name[name]

    def observation(self, action: RamcipAction, index: int) -> RamcipObservation:
        """The shared observation object ``<action>_w<index>``."""
        return self.observations[2 * action.index + index - 1]
