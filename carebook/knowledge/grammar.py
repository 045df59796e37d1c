"""The generated part of the controlled-sentence grammar: the words of a vocabulary.

``sentences.lark`` holds the sentence forms; this module turns a protocol's vocabulary
(``assets/vocabulary/``) into the rules and terminals for its verbs, things, contacts,
conditions, states and steps, so a new word needs data, not code.  Each phrase becomes
a case-insensitive terminal that ends at a word boundary.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from carebook.knowledge.vocabulary import Vocabulary, VocabularyError


def _regex(phrase: str) -> str:
    return "/" + re.escape(phrase).replace("\\ ", " ") + "(?![a-z'])/i"


@dataclass
class Words:
    """The generated part of the grammar: terminal name -> (category, key, phrase)."""

    terminals: dict[str, tuple[str, str, str]]
    text: str


def generated(vocabulary: Vocabulary) -> Words:
    """The word rules and terminals of ``vocabulary``'s sentences.

    Raises
    ------
    VocabularyError
        If one phrase means two different keys of the same kind.
    """
    terminals: dict[str, tuple[str, str, str]] = {}
    rules: dict[str, list[str]] = {"verb": [], "target": [], "contact": [], "cond": [],
                                   "state": [], "step": []}
    seen: dict[tuple[str, str], str] = {}

    def add(category: str, prefix: str, key: str, phrase: str, *rule_names: str) -> None:
        owner = seen.setdefault((prefix, phrase), key)
        if owner != key:
            raise VocabularyError(f"phrase {phrase!r} means both '{owner}' and '{key}'")
        name = f"{prefix}_{len(terminals)}"
        terminals[name] = (category, key, phrase)
        for rule in rule_names:
            rules[rule].append(name)

    for verb in vocabulary.verbs.values():
        if not verb.internal:
            for phrase in verb.says:
                add("verb", "VERB", verb.key, phrase, "verb")
    for thing in vocabulary.things.values():
        prefix = "CONTACT" if thing.kind == "contact" else "THING"
        for phrase in thing.says:
            add(thing.kind, prefix, thing.key, phrase,
                *(("target", "contact") if thing.kind == "contact" else ("target",)))
    for condition in vocabulary.conditions.values():
        for phrase in condition.says:
            add("condition", "COND", condition.key, phrase, "cond")
    for state in vocabulary.states.values():
        for phrase in state.says:
            add("state", "STATE", state.key, phrase, "state")
    for step in vocabulary.steps.values():
        for phrase in step.says:
            add("step", "STEP", step.key, phrase, "step")
    lines = [f"{rule}: {' | '.join(names)}" for rule, names in rules.items() if names]
    lines += [f"{rule}: COND_NONE" for rule, names in rules.items() if not names]
    lines.append('COND_NONE: "\\x00"')
    lines += [f"{name}: {_regex(phrase)}" for name, (_, _, phrase) in terminals.items()]
    return Words(terminals, "\n".join(lines) + "\n")
