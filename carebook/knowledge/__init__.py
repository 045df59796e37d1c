"""carebook.knowledge — caregivers customise care protocols without programming.

Seed 000, "A Knowledge-engineering-enhanced AI planner", "Results" (Figures 6, 7, 9)
and "Discussion": a questionnaire (:mod:`.questionnaire`) whose answers become
controlled sentences (:mod:`.sentences`, words from :mod:`.vocabulary`); each sentence
instantiates the wildcard template (:mod:`.wildcard`), which is merged into the baseline
domain with conflicts resolved (:mod:`.merge`); the customised protocol is planned
(:mod:`.customise`), compared with the baseline (:mod:`.diff`), explained when it has no
plan (:mod:`.diagnosis`), and saved as a new version (:mod:`.store`) under access
roles (:mod:`.access`).

This room imports neither ipywidgets nor matplotlib; the form and the drawings live in
:mod:`carebook.ui`.
"""

from carebook.knowledge.errors import AccessDenied, AnswerError, PlanningFailed

__all__ = ["AccessDenied", "AnswerError", "PlanningFailed"]
