"""The plan graph: a contingent plan as a DAG (identical belief states share a node).

A node holds one grounded action (``"notify medicine_robot_msg"``).  A sensing node
observes a fluent and has two successors, ``true`` and ``false``; any other node has
``next``.  A successor is a node id or ``"goal"``.  This is the data every renderer,
validator, executive and exporter reads (DESIGN, "Contracts between rooms": PlanTree).
"""

from __future__ import annotations

import json
from collections import deque
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, TypeVar

if TYPE_CHECKING:
    from carebook.planner.grounding import GroundTask

#: a belief of either planner (factored in the search, explicit in the reference planner)
B = TypeVar("B")

GOAL = "goal"
STATUSES = ("solved", "unsolvable", "timeout")


@dataclass(frozen=True)
class PlanNode:
    """One step of a contingent plan."""

    id: str
    action: str
    observe: str | None = None
    true: str | None = None
    false: str | None = None
    next: str | None = None

    @property
    def is_sensing(self) -> bool:
        return self.observe is not None

    @property
    def schema(self) -> str:
        """The action's schema name (the grounded name without arguments)."""
        return self.action.split(" ", 1)[0]

    @property
    def args(self) -> tuple[str, ...]:
        return tuple(self.action.split(" ")[1:])

    @property
    def branches(self) -> bool:
        """Whether the plan branches here: a sensing node with two different successors
        (a sensing step whose outcome is known, used for its effect, has one on both)."""
        return self.is_sensing and (self.true or GOAL) != (self.false or GOAL)

    @property
    def then(self) -> str:
        """The successor of a node that does not branch (see :attr:`branches`)."""
        return (self.true if self.is_sensing else self.next) or GOAL

    def successors(self) -> list[tuple[bool | None, str]]:
        """``[(True, id), (False, id)]`` for sensing nodes, ``[(None, id)]`` otherwise."""
        if self.is_sensing:
            return [(True, self.true or GOAL), (False, self.false or GOAL)]
        return [(None, self.next or GOAL)]

    def to_json(self) -> dict[str, str]:
        """The node as the JSON schema has it; a missing successor is written ``"goal"``."""
        if self.is_sensing:
            return {"action": self.action, "observe": str(self.observe),
                    "true": self.true or GOAL, "false": self.false or GOAL}
        return {"action": self.action, "next": self.next or GOAL}


@dataclass
class PlanGraph:
    """A contingent plan, or the reason there is none.

    Attributes
    ----------
    status
        ``"solved"``, ``"unsolvable"`` or ``"timeout"``.
    root
        Id of the first node (``"goal"`` if the goal holds initially; ``None`` unless solved).
    nodes
        Node id -> :class:`PlanNode`.
    seconds
        Planning time (grounding included).
    reason
        For an unsolved status: one sentence saying which limit or what is missing.
    stats
        Search figures (expanded belief states, worlds ...), for benchmarks.
    """

    status: str
    root: str | None = None
    nodes: dict[str, PlanNode] = field(default_factory=dict)
    seconds: float = 0.0
    reason: str = ""
    stats: dict[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.status not in STATUSES:
            raise ValueError(f"status must be one of {STATUSES}, got {self.status!r}")

    @property
    def solved(self) -> bool:
        return self.status == "solved"

    def __len__(self) -> int:
        return len(self.nodes)

    def walk(self) -> Iterator[PlanNode]:
        """Every node once, in breadth-first order from the root."""
        if self.root is None or self.root == GOAL:
            return
        seen, queue = {self.root}, deque([self.root])
        while queue:
            node = self.nodes[queue.popleft()]
            yield node
            for _, child in node.successors():
                if child != GOAL and child not in seen:
                    seen.add(child)
                    queue.append(child)

    def tree_leaves(self) -> int:
        """How many leaves the same plan has when written out as a tree."""
        if self.root is None:
            return 0
        return self._fold(1, sum)

    def height(self) -> int | None:
        """The most steps any run of the plan takes: actions on its longest branch.

        What the robot may have to do in the worst world -- the figure ``--optimise steps``
        brings down.  ``0`` when the goal holds at once, ``None`` unless solved.
        """
        if self.root is None:
            return None
        return self._fold(0, lambda depths: 1 + max(depths))

    def _fold(self, at_goal: int, combine: Callable[[list[int]], int]) -> int:
        """A value per node from its children's, from the goal up to the root.

        Post-order without recursion (plans can be thousands of steps deep), each node
        once (a DAG shares them).  Raises ``ValueError`` on a cycle.
        """
        value: dict[str, int] = {GOAL: at_goal}
        stack = [str(self.root)]
        on_path: set[str] = set()
        while stack:
            node_id = stack[-1]
            if node_id in value:
                stack.pop()
                continue
            children = [c for _, c in self.nodes[node_id].successors()]
            todo = [c for c in children if c not in value]
            if todo and node_id not in on_path:
                on_path.add(node_id)
                for child in todo:
                    if child in on_path:
                        raise ValueError(f"the plan has a cycle through {child}")
                    stack.append(child)
                continue
            if todo:
                raise ValueError(f"the plan has a cycle through {node_id}")
            on_path.discard(node_id)
            value[node_id] = combine([value[c] for c in children])
            stack.pop()
        return value[str(self.root)]

    def branches(self) -> list[list[tuple[str, bool | None]]]:
        """Every root-to-goal path as ``[(action, observed value or None), ...]``.

        Exponential in the number of sensing steps on a path; meant for small plans.
        """
        out: list[list[tuple[str, bool | None]]] = []

        def descend(node_id: str, path: list[tuple[str, bool | None]]) -> None:
            if node_id == GOAL:
                out.append(path)
                return
            node = self.nodes[node_id]
            for value, child in node.successors():
                descend(child, [*path, (node.action, value)])

        if self.root is not None:
            descend(self.root, [])
        return out

    # -- JSON (the schema other tools read) -----------------------------------------
    def to_json(self) -> dict:
        """``{"status", "seconds", "root", "nodes"}`` exactly (issue 2's schema)."""
        return {
            "status": self.status,
            "seconds": round(self.seconds, 6),
            "root": self.root,
            "nodes": {node.id: node.to_json() for node in self.walk()},
        }

    # -- graph exports (graphviz, networkx) --------------------------------------------
    def edges(self) -> list[tuple[str, str, str]]:
        """``(source, target, label)`` of every edge, breadth-first; the label is
        ``"yes"`` / ``"no"`` after a sensing step, ``""`` otherwise (target may be goal)."""
        return [(node.id, child, "" if value is None else ("yes" if value else "no"))
                for node in self.walk() for value, child in node.successors()]

    def to_dot(self, labels: dict[str, str] | None = None, name: str = "plan") -> str:
        """The plan as a graphviz ``digraph`` (``dot -Tsvg plan.dot``).

        Each node's label is ``labels[id]`` when given (e.g. the short plain words of
        :meth:`carebook.planner.wording.Wording.short`), else its grounded action; the
        tooltip is always the full action (and the fact a sensing step observes).
        Sensing steps are amber diamonds, the goal one green terminal.
        """
        def quoted(text: str) -> str:
            escaped = text.replace("\\", "\\\\").replace('"', '\\"')
            return '"' + escaped.replace("\n", "\\n") + '"'

        lines = [f"digraph {quoted(name)} {{", "  rankdir=TB;",
                 '  node [shape=box, style="rounded,filled", fillcolor="#d6e6fb", '
                 'fontname="Helvetica"];']
        for node in self.walk():
            tooltip = node.action + (f" ? ({node.observe})" if node.is_sensing else "")
            shape = ', shape=diamond, fillcolor="#ffe8a8"' if node.is_sensing else ""
            label = (labels or {}).get(node.id, node.action)
            lines.append(f"  {quoted(node.id)} [label={quoted(label)}, "
                         f"tooltip={quoted(tooltip)}{shape}];")
        if any(target == GOAL for _, target, _ in self.edges()) or self.root == GOAL:
            lines.append(f'  {quoted(GOAL)} [label="goal", shape=circle, '
                         'fillcolor="#3a9d3a", fontcolor=white];')
        for source, target, label in self.edges():
            text = f" [label={quoted(label)}]" if label else ""
            lines.append(f"  {quoted(source)} -> {quoted(target)}{text};")
        lines.append("}")
        return "\n".join(lines) + "\n"

    def to_networkx(self, labels: dict[str, str] | None = None):
        """The plan as a ``networkx.MultiDiGraph`` (networkx is imported here only).

        Node attributes: ``action``, ``observe`` (or None), ``label`` (``labels[id]`` or
        the action); the goal is the node ``"goal"``.  Edge attributes: ``label``
        (``"yes"``, ``"no"`` or ``""``) and ``observed`` (True, False or None).  A
        multigraph, because a sensing step whose outcome does not matter has both its
        edges to the same successor.
        """
        import networkx as nx

        out = nx.MultiDiGraph(status=self.status, root=self.root)
        for node in self.walk():
            out.add_node(node.id, action=node.action, observe=node.observe,
                         label=(labels or {}).get(node.id, node.action))
        for node in self.walk():
            for value, child in node.successors():
                if child == GOAL and GOAL not in out:
                    out.add_node(GOAL, action=None, observe=None, label="goal")
                out.add_edge(node.id, child, observed=value,
                             label="" if value is None else ("yes" if value else "no"))
        return out

    def dumps(self, indent: int | None = 2) -> str:
        return json.dumps(self.to_json(), indent=indent)

    @classmethod
    def from_json(cls, data: dict) -> PlanGraph:
        """Rebuild a graph from :meth:`to_json` output."""
        nodes = {
            node_id: PlanNode(node_id, body["action"], body.get("observe"), body.get("true"),
                              body.get("false"), body.get("next"))
            for node_id, body in data.get("nodes", {}).items()
        }
        return cls(data["status"], data.get("root"), nodes, float(data.get("seconds", 0.0)))

    def same_plan(self, other: PlanGraph) -> bool:
        """True if both graphs describe the same plan: the same actions and branches
        from the root, whatever the node ids and whether a step is shared by several
        branches or written out once per branch (a bisimulation, so it is symmetric).
        """
        if self.status != other.status:
            return False
        paired: set[tuple[str, str]] = set()

        def match(a: str | None, b: str | None) -> bool:
            if a == GOAL or b == GOAL or a is None or b is None:
                return a == b
            if (a, b) in paired:
                return True  # already matched, or being matched further up this branch
            paired.add((a, b))
            x, y = self.nodes[a], other.nodes[b]
            if (x.action, x.observe) != (y.action, y.observe):
                return False
            return all(match(ca, cb) for (_, ca), (_, cb)
                       in zip(x.successors(), y.successors(), strict=True))

        return match(self.root, other.root)


def number_plan(task: GroundTask, root: B, is_goal: Callable[[B], bool],
                chosen: Callable[[B], tuple[int, tuple[B, ...]]]
                ) -> tuple[str, dict[str, PlanNode]]:
    """Number the beliefs of a plan breadth-first from ``root`` into plan nodes.

    ``chosen(belief)`` is the plan's step there: an action index of ``task`` and its
    children (two for sensing, true first); a goal belief becomes ``"goal"``.
    """
    ids: dict[B, str] = {}
    order: list[B] = []

    def ident(belief: B) -> str:
        if is_goal(belief):
            return GOAL
        if belief not in ids:
            ids[belief] = f"n{len(ids)}"
            order.append(belief)
        return ids[belief]

    root_id = ident(root)
    nodes: dict[str, PlanNode] = {}
    for belief in order:  # grows while it is read
        index, children = chosen(belief)
        action = task.actions[index]
        node_id = ids[belief]
        if action.observe is not None:
            yes, no = (ident(c) for c in children)
            nodes[node_id] = PlanNode(node_id, action.name, task.atom_name(action.observe),
                                      yes, no)
        else:
            nodes[node_id] = PlanNode(node_id, action.name, next=ident(children[0]))
    return root_id, nodes
