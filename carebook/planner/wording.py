"""Plans people can read: an indented text tree and numbered plain-language steps.

The wording comes from data (``assets/language/en.yaml``): a sentence per action schema
and a phrase per observed predicate, with placeholders for parameters, plus labels for
objects.  Anything not described falls back to a readable form of its PDDL name, so a
new protocol needs new data, not code (DESIGN, "Rules of the house"; seed 000, "PDDL
files ... can easily be translated to human readable descriptions").
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from carebook.pddl.checks import is_subtype
from carebook.pddl.model import Domain, TypedName
from carebook.planner.graph import GOAL, PlanGraph, PlanNode
from carebook.resources import asset_path

#: ``{name}``, ``{name:type}`` or ``{2}`` (the second parameter) in a sentence
PLACEHOLDER = re.compile(r"\{([A-Za-z_][\w\-]*|\d+)(?::([A-Za-z_][\w\-]*))?\}")


@dataclass(frozen=True)
class Wording:
    """Sentences for actions, phrases for observations, labels for objects.

    ``observations`` is keyed by predicate (``is_on``) or, to override it for one fact,
    by the grounded fact (``is_on door_after_video``).

    A placeholder in a sentence says which argument it stands for (see :func:`bind`):
    ``{ss:sensor}`` is the parameter called ``?ss`` if the action has one, else its first
    ``sensor`` not yet used (by position, subtypes included); ``{2}`` is the second
    parameter.  So a protocol written elsewhere, with other parameter names, reads the
    same; a sentence whose placeholders cannot all be bound is not used, and the step
    falls back to words made from the action's name and its typed arguments -- no
    ``{placeholder}`` ever reaches a caregiver.
    """

    actions: dict[str, str] = field(default_factory=dict)
    observations: dict[str, dict[str, str]] = field(default_factory=dict)
    objects: dict[str, str] = field(default_factory=dict)

    @classmethod
    def load(cls, path: Path | None = None) -> Wording:
        """Read a wording file (default: ``assets/language/en.yaml``)."""
        import yaml  # only for plain-language plans: the tree and CFF texts need no YAML

        data = yaml.safe_load((path or asset_path("language", "en.yaml")).read_text("utf-8"))
        data = data or {}
        return cls(dict(data.get("actions") or {}),
                   {k: {str(b).lower(): t for b, t in v.items()}
                    for k, v in (data.get("observations") or {}).items()},
                   dict(data.get("objects") or {}))

    def label(self, name: str) -> str:
        return self.objects.get(name, readable(name))

    def _fill(self, template: str, params: tuple[TypedName, ...], args: tuple[str, ...],
              domain: Domain) -> str | None:
        """``template`` with its placeholders bound to ``args``; None if one cannot be
        (or if the template holds a brace that is no placeholder)."""
        bound = bind(template, params, domain.type_parent())
        if bound is None or any(position >= len(args) for position in bound) or (
                set(PLACEHOLDER.sub("", template)) & {"{", "}"}):
            return None
        values = iter([self.label(args[position]) for position in bound])
        text = PLACEHOLDER.sub(lambda _: next(values), template)
        return text[:1].upper() + text[1:]

    def action(self, node: PlanNode, domain: Domain) -> str:
        """The sentence for a plan node's action."""
        schema = domain.action(node.schema) if domain is not None else None
        params = schema.parameters if schema else ()
        template = self.actions.get(node.schema)
        if template is not None:
            text = self._fill(template, params, node.args, domain)
            if text is not None:
                return text
        words = self.described(node.schema, params, node.args, action=True)
        return f"The robot does: {words}."

    def short(self, node: PlanNode, domain: Domain | None) -> str:
        """A short plain label for a drawn plan node: the action's sentence without
        "The robot" and the full stop ("Gives the message “It is time ...”"; words made from
        PDDL names lose their bracketed arguments) and, for a sensing step that branches,
        on a second line the question it answers ("finds the person?").

        The full grounded action belongs in the picture's caption or tooltip.
        """
        text = self.action(node, domain).rstrip(".")
        if text.startswith("The robot does: "):  # words made from names: drop the extras
            text = re.sub(r" \(.*\)$", "", text[len("The robot does: "):])
        elif text.startswith("The robot "):
            text = text[len("The robot "):]
        text = text[:1].upper() + text[1:]
        if node.branches and domain is not None:
            seen = self.observation(str(node.observe), True, domain)
            for lead in ("it ", "the "):
                seen = seen[len(lead):] if seen.startswith(lead) else seen
            if seen.lower().startswith(text.lower() + " "):  # "find the bottle succeeded"
                seen = seen[len(text) + 1:]
            text += f"\n{seen}?"
        return text

    def labels(self, graph: PlanGraph, domain: Domain | None) -> dict[str, str]:
        """:meth:`short` for every node of ``graph`` (node id -> label)."""
        return {node.id: self.short(node, domain) for node in graph.walk()}

    def described(self, name: str, params: tuple[TypedName, ...], args: tuple[str, ...],
                  action: bool = False) -> str:
        """Words for an undescribed action or fact, built from its names.

        An argument the name already spells is told once, by its label
        ("turn_on_light light" -> "turn on the light"); a sensing pair's ``_success`` /
        ``_fail`` (and a merge's ``_2``) is left out of an ``action``'s name -- the
        observation tells the outcome.
        The other arguments follow, each led by its type unless the label names it
        already, in brackets when the action is known ("call caregiver (phonemessage:
        stove phone msg, stove sensor)").
        """
        words = readable(name).split(" ")
        if action and len(words) > 1 and words[-1] in ("success", "fail"):
            words = words[:-1]
        if action and len(words) > 1 and words[-1].isdigit():  # a merge's renaming (x_2)
            words = words[:-1]
        rest: list[str] = []
        for arg in dict.fromkeys(args):  # each argument told once
            position = args.index(arg)
            spelt = readable(arg).split(" ")
            for i in range(len(words) - len(spelt), -1, -1):
                if words[i:i + len(spelt)] == spelt:
                    words[i:i + len(spelt)] = [self.label(arg)]
                    break
            else:
                kind = params[position].type if position < len(params) else "object"
                label, word = self.label(arg), readable(kind)
                rest.append(label if kind == "object" or word in label.lower()
                            else f"{word}: {label}")
        said = " ".join(words)
        if not rest:
            return said
        # bracketed when the action is known (its arguments are typed), else read on
        return f"{said} ({', '.join(rest)})" if params else f"{said} {' '.join(rest)}"

    def observation(self, fact: str, value: bool, domain: Domain) -> str:
        """The phrase for observing ``fact`` to be ``value`` ("it finds the person")."""
        predicate, *args = fact.split(" ")
        declared = domain.predicate(predicate)
        params = declared.params if declared else ()
        phrases = self.observations.get(fact) or self.observations.get(predicate)
        if phrases is not None and str(value).lower() in phrases:
            text = self._fill(phrases[str(value).lower()], params, tuple(args), domain)
            if text is not None:
                return text[:1].lower() + text[1:]
        words = self.described(predicate, params, tuple(args))
        return words if value else f"not {words}"


def bind(template: str, params: tuple[TypedName, ...], parents: dict[str, str]
         ) -> list[int] | None:
    """The parameter position each placeholder of ``template`` stands for, in order.

    ``{name}`` / ``{name:type}``: the parameter ``?name`` if there is one (and it is of
    that type, when one is given); otherwise, with a type, the first parameter of that
    type (or a subtype) not bound yet -- the same placeholder twice is the same
    parameter.  ``{k}``: the k-th parameter (1-based).  ``None`` if some placeholder
    binds nothing.
    """
    names = [p.name.lstrip("?") for p in params]
    taken: dict[tuple[str, str | None], int] = {}
    found = []
    for match in PLACEHOLDER.finditer(template):
        name, kind = match.group(1), match.group(2)
        position: int | None = None
        if (name, kind) in taken:
            position = taken[name, kind]
        elif name.isdigit():
            position = int(name) - 1 if 0 < int(name) <= len(params) else None
        elif name in names and (kind is None or is_subtype(
                params[names.index(name)].type, kind, parents)):
            position = names.index(name)
        elif kind is not None:
            used = set(taken.values())
            position = next((i for i, p in enumerate(params) if i not in used
                             and is_subtype(p.type, kind, parents)), None)
        if position is None:
            return None
        taken[name, kind] = position
        found.append(position)
    return found


def readable(name: str) -> str:
    """``call_caregiver_person_not_found`` -> ``call caregiver person not found``."""
    return name.replace("_", " ").replace("-", " ").strip()


def as_text(graph: PlanGraph) -> str:
    """An indented tree with observation labels; a shared node is printed once."""
    if not graph.solved:
        return f"no plan ({graph.status}): {graph.reason}"
    if graph.root == GOAL:
        return "the goal already holds: nothing to do"
    lines: list[str] = []
    printed: set[str] = set()

    def chain(node_id: str, depth: int) -> None:
        pad = "  " * depth
        while node_id != GOAL:
            if node_id in printed:
                lines.append(f"{pad}-> continue at [{node_id}]")
                return
            printed.add(node_id)
            node = graph.nodes[node_id]
            if not node.branches:
                known = f"  ? ({node.observe}): known already" if node.is_sensing else ""
                lines.append(f"{pad}[{node.id}] {node.action}{known}")
                node_id = node.then
                continue
            lines.append(f"{pad}[{node.id}] {node.action}  ? ({node.observe})")
            for value, child in node.successors():
                lines.append(f"{pad}  {'yes' if value else 'no'} ({node.observe}):")
                chain(child, depth + 2)
            return
        lines.append(f"{pad}GOAL")

    chain(graph.root or GOAL, 0)
    return "\n".join(lines)


def as_plain(graph: PlanGraph, domain: Domain, wording: Wording | None = None) -> str:
    """Numbered plain-language steps for a caregiver.

    Straight-line steps are numbered 1, 2, 3 ...; after a check, a branch that ends
    without further checks is told inline ("If it cannot find the person: the robot calls
    you. Done."), and the remaining branch goes on in the numbered list; when both
    branches hold further checks, the first is told as sub-steps (3.1, 3.2 ...).
    """
    if not graph.solved:
        return f"No plan ({graph.status}): {graph.reason}"
    if graph.root == GOAL:
        return "Nothing to do: everything is already as it should be."
    words = wording or Wording.load()
    lines: list[str] = []
    numbered: dict[str, str] = {}

    def simple(node_id: str) -> list[str] | None:
        """The sentences of a check-free chain to the goal, or None."""
        out = []
        while node_id != GOAL:
            node = graph.nodes[node_id]
            if node.branches or node_id in numbered:
                return None
            out.append(words.action(node, domain))
            node_id = node.then
        return out

    def steps(node_id: str, prefix: str, depth: int) -> None:
        pad = "   " * depth
        count = 0
        while node_id != GOAL:
            if node_id in numbered:
                lines.append(f"{pad}Then go on as in step {numbered[node_id]}.")
                return
            count += 1
            number = f"{prefix}{count}"
            numbered[node_id] = number
            node = graph.nodes[node_id]
            lines.append(f"{pad}{number}. {words.action(node, domain)}")
            if not node.branches:
                node_id = node.then
                continue
            branches = [(value, child, simple(child)) for value, child in node.successors()]
            branches.sort(key=lambda b: b[2] is None)  # inline branches first
            last = branches[-1][1] if branches[-1][2] is None else None
            rest = None
            for value, child, inline in branches:
                when = words.observation(str(node.observe), bool(value), domain)
                if inline is not None:
                    told = " ".join([*inline, "Done."]) if inline else "Done."
                    lines.append(f"{pad}   If {when}: {told[:1].lower() + told[1:]}")
                elif child in numbered:  # told already, maybe in a sibling's sub-steps
                    lines.append(f"{pad}   If {when}: go on as in step {numbered[child]}.")
                elif child == last:  # the numbered list goes on with it
                    lines.append(f"{pad}   If {when}: go on with step {prefix}{count + 1}.")
                    rest = child
                else:
                    lines.append(f"{pad}   If {when}:")
                    steps(child, f"{number}.", depth + 1)
            if rest is None:
                return
            node_id = rest
        lines.append(f"{pad}Done.")

    steps(graph.root or GOAL, "", 0)
    return "\n".join(lines)
