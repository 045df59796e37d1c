"""Bit-mask helpers over compiled conditions (fluent ``i`` is bit ``1 << i``)."""

from __future__ import annotations

from collections.abc import Sequence

from carebook.planner.grounding import Condition, condition_atoms


def atom_mask(condition: Condition) -> int:
    """The fluents a compiled condition reads, as a bit mask."""
    mask = 0
    for atom in condition_atoms(condition):
        mask |= 1 << atom
    return mask


def literal_masks(condition: Condition) -> tuple[int, int] | None:
    """``(positive, negative)`` masks if ``condition`` is a conjunction of literals."""
    parts = condition[1] if condition[0] == "and" else (condition,)
    positive = negative = 0
    for part in parts:
        if part[0] == "atom":
            positive |= 1 << part[1]
        elif part[0] == "not" and part[1][0] == "atom":
            negative |= 1 << part[1][1]
        elif part[0] != "true":
            return None
    return positive, negative


class Components:
    """Union-find over integers (fluent indices, or knowledge literals)."""

    def __init__(self) -> None:
        self.parent: dict[int, int] = {}

    def find(self, atom: int) -> int:
        root = self.parent.setdefault(atom, atom)
        while root != self.parent[root]:
            root = self.parent[root]
        while self.parent[atom] != root:
            self.parent[atom], atom = root, self.parent[atom]
        return root

    def join(self, items: Sequence[int]) -> None:
        """Put ``items`` in one component (each is added if new)."""
        for item in items[1:]:
            self.parent[self.find(item)] = self.find(items[0])
        if items:
            self.find(items[0])

    def union(self, mask: int) -> None:
        """Put the fluents of ``mask`` in one component."""
        self.join(bits(mask))

    def members(self, mask: int) -> dict[int, int]:
        """``{root: the fluents of mask in its component}`` for the fluents of ``mask``."""
        out: dict[int, int] = {}
        for atom in bits(mask):
            root = self.find(atom)
            out[root] = out.get(root, 0) | 1 << atom
        return out


def bits(mask: int) -> list[int]:
    """The indices of the set bits of ``mask``, lowest first."""
    out = []
    while mask:
        low = mask & -mask
        out.append(low.bit_length() - 1)
        mask ^= low
    return out


def atom_mask_all(conditions: list[Condition]) -> int:
    mask = 0
    for condition in conditions:
        mask |= atom_mask(condition)
    return mask
