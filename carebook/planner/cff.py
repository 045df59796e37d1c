"""Contingent-FF's layered plan format, written and read.

Contingent-FF (Hoffmann & Brafman 2005), the planner of seed 000 ("A
Knowledge-engineering-enhanced AI planner"), prints its plan tree layer by layer, and
ROSPlan's CFF plan parser reads that text::

    ff: found plan as follows
    -------------------------------------------------
      0||0 --- SEARCH_AND_APPROACH_PERSON_SUCCESS --- TRUESON: 1||0 --- FALSESON: 1||1
    -------------------------------------------------
      1||0 --- NOTIFY MEDICINE_ROBOT_MSG --- SON: 2||0
      1||1 --- CALL_CAREGIVER_PERSON_NOT_FOUND PERSON_NOT_FOUND_PHONE_MSG --- SON: 2||-1
    -------------------------------------------------
    ...

A step ``t||i`` is the ``i``-th step of layer ``t``; its sons are in layer ``t+1``, and
index ``-1`` is the goal.  carebook's plan graph is a DAG, and a node can be reached at
several depths; it is written once per layer it appears in (steps of one layer are
shared, as ROSPlan's parser allows), so the text grows with nodes x depth, not with the
tree.  Reading merges steps with equal action and equal sons again, so
``read_cff(write_cff(g), task).same_plan(g)``.
"""

from __future__ import annotations

import os
import re

from carebook.errors import CarebookError
from carebook.planner.graph import GOAL, PlanGraph, PlanNode
from carebook.planner.grounding import GroundTask
from carebook.text_files import read_text

HEADER = "ff: found plan as follows"
DIVIDER = "-" * 49
EMPTY = "(empty plan)"
#: the longest plan file read (characters): ``--from-cff /dev/zero`` is an error, not a hang
MAX_CHARACTERS = 64 * 1024 * 1024
_STEP = re.compile(
    r"^\s*(\d+)\|\|(\d+)\s+---\s+(.+?)\s+---\s+"
    r"(?:SON:\s*(\d+)\|\|(-?\d+)|TRUESON:\s*(\d+)\|\|(-?\d+)\s+---\s+FALSESON:\s*(\d+)\|\|(-?\d+))"
    r"\s*$", re.IGNORECASE)


class PlanFormatError(CarebookError, ValueError):
    """A Contingent-FF plan text that cannot be read, with file and line."""

    def __init__(self, message: str, file: str = "<string>", line: int | None = None) -> None:
        self.message, self.file, self.line = message, file, line
        super().__init__(f"{file}:{line}: {message}" if line else f"{file}: {message}")


def read_cff_file(path: str | os.PathLike[str]) -> str:
    """The text of a plan file, as UTF-8.

    Raises
    ------
    PlanFormatError
        Naming the file, if it is missing, a folder, unreadable, not UTF-8 text or longer
        than :data:`MAX_CHARACTERS` (the same words as :func:`carebook.pddl.load_domain`
        uses for a PDDL file).
    """
    name = os.fspath(path)
    return read_text(name, lambda message: PlanFormatError(message, name),
                     limit=MAX_CHARACTERS)


def write_cff(graph: PlanGraph) -> str:
    """The plan in Contingent-FF's layered format (action names upper-case, as CFF)."""
    if not graph.solved or graph.root is None:
        raise ValueError(f"no plan to write: status is {graph.status}")
    lines = [HEADER]
    if graph.root == GOAL:
        return "\n".join([*lines, EMPTY, ""])
    layer = [graph.root]
    depth = total = 0
    while layer:
        following: list[str] = []
        index: dict[str, int] = {}
        lines.append(DIVIDER)
        for position, node_id in enumerate(layer):
            node = graph.nodes[node_id]
            head = f"{depth:>3}||{position} --- {node.action.upper()} --- "
            sons = [_son(child, depth + 1, index, following)
                    for child in ((node.true, node.false) if node.is_sensing else (node.next,))]
            if node.is_sensing:
                lines.append(f"{head}TRUESON: {sons[0]} --- FALSESON: {sons[1]}")
            else:
                lines.append(f"{head}SON: {sons[0]}")
            total += 1
        layer = following
        depth += 1
    lines += [DIVIDER, "", f"tree layers: {depth}", f"total nr. actions: {total}", ""]
    return "\n".join(lines)


def _son(node_id: str | None, layer: int, index: dict[str, int], following: list[str]) -> str:
    """``layer||i`` for a son (``-1`` for the goal), adding it to the next layer once."""
    if node_id is None or node_id == GOAL:
        return f"{layer}||-1"
    if node_id not in index:
        index[node_id] = len(following)
        following.append(node_id)
    return f"{layer}||{index[node_id]}"


def read_cff(text: str, task: GroundTask, file: str = "<string>") -> PlanGraph:
    """Read a Contingent-FF plan into a :class:`PlanGraph` over ``task``'s actions.

    Action names are matched case-insensitively to the grounded actions; a ``TRUESON``/
    ``FALSESON`` step must be a sensing action, and its node observes that action's fact.
    A sensing action with one ``SON`` -- Contingent-FF prints it so where the outcome is
    already known in the belief -- becomes a node whose two branches both go on to it.
    Steps with equal action and equal sons become one node.

    Raises
    ------
    PlanFormatError
        No plan header, an unreadable step, an unknown action, a son that is no step.
    """
    lines = text.splitlines()
    start = next((n for n, line in enumerate(lines) if line.strip().lower() == HEADER), None)
    if start is None:
        raise PlanFormatError(f"no plan: the line {HEADER!r} is missing", file)
    actions = {action.name.lower(): action for action in task.actions}
    steps: dict[tuple[int, int], tuple[int, object, tuple]] = {}
    for number, line in enumerate(lines[start + 1:], start + 2):
        stripped = line.strip()
        if stripped.lower() == EMPTY:
            return PlanGraph("solved", GOAL, {})
        if "---" not in stripped or set(stripped) == {"-"}:
            continue
        match = _STEP.match(stripped)
        if match is None:
            raise PlanFormatError(f"cannot read this step: {stripped!r}", file, number)
        layer, position = int(match[1]), int(match[2])
        name = " ".join(match[3].split()).lower()
        action = actions.get(name)
        if action is None:
            raise PlanFormatError(f"'{name}' is not an action of the task", file, number)
        if match[4] is not None:
            sons = ((int(match[4]), int(match[5])),)
            if action.is_sensing:  # Contingent-FF's sensing step whose outcome is known
                sons *= 2  # in its belief: both branches go on to its one son
        else:
            if not action.is_sensing:
                raise PlanFormatError(f"'{name}' senses nothing but has TRUESON/FALSESON",
                                      file, number)
            sons = ((int(match[6]), int(match[7])), (int(match[8]), int(match[9])))
        for son_layer, _ in sons:
            if son_layer != layer + 1:
                raise PlanFormatError(f"a son of step {layer}||{position} must be in layer "
                                      f"{layer + 1}", file, number)
        steps[layer, position] = (number, action, sons)
    if (0, 0) not in steps:
        raise PlanFormatError("no step 0||0 after the plan header", file)
    return _merge(steps, task, file)


def _merge(steps: dict, task: GroundTask, file: str) -> PlanGraph:
    """Build nodes bottom-up, one per distinct (action, sons): the DAG again."""
    canonical: dict[tuple, str] = {}
    nodes: dict[str, PlanNode] = {}
    step_node: dict[tuple[int, int], str] = {}
    for key in sorted(steps, reverse=True):
        number, action, sons = steps[key]
        children = []
        for son in sons:
            if son[1] == -1:
                children.append(GOAL)
            elif son in step_node:
                children.append(step_node[son])
            else:
                raise PlanFormatError(f"son {son[0]}||{son[1]} is not a step of the plan",
                                      file, number)
        identity = (action.name, *children)
        node_id = canonical.get(identity)
        if node_id is None:
            node_id = canonical[identity] = f"s{len(canonical)}"
            if action.is_sensing:
                nodes[node_id] = PlanNode(node_id, action.name, task.atom_name(action.observe),
                                          children[0], children[1])
            else:
                nodes[node_id] = PlanNode(node_id, action.name, next=children[0])
        step_node[key] = node_id
    return _renumber(PlanGraph("solved", step_node[0, 0], nodes))


def _renumber(graph: PlanGraph) -> PlanGraph:
    """Node ids ``n0, n1, ...`` breadth-first from the root, as the planner numbers them."""
    names = {node.id: f"n{number}" for number, node in enumerate(graph.walk())}
    names[GOAL] = GOAL

    def new(node_id: str | None) -> str | None:
        return None if node_id is None else names[node_id]

    nodes = {names[n.id]: PlanNode(names[n.id], n.action, n.observe, new(n.true),
                                   new(n.false), new(n.next)) for n in graph.walk()}
    return PlanGraph(graph.status, names[str(graph.root)], nodes)
