"""The plan-tree decider: dispatch a contingent plan node by node (seed 000, "A
Knowledge-engineering-enhanced AI planner"; ROSPlan's *plan dispatcher*).

:class:`PlanTreeDecider` implements :class:`~carebook.tasks.Decider`.  On ``start`` it
writes the problem from what the home knows (:mod:`~carebook.executive.state`), plans it
with :func:`carebook.planner.plan` and keeps the *belief*: the initial worlds still
possible.  ``next_task`` maps the current node's action to its task through the
protocol file; ``observe`` follows the branch the task's outcome names (a sensing node:
the outcome equal to the observed predicate is *true*, another outcome of the same task
*false*; a plain action succeeds with its binding's ``true_if``, else the task's first
outcome), removes the worlds the observation rules out and applies the action's effects.

It re-plans from the current belief (:func:`~.state.problem_from_belief`), at most
``max_replans`` times, when an outcome is none the plan expects (a time-out, a failed
call) or when a fact the home reports and the next action needs has changed since the
plan was made.  The verdict at the goal is ``emergency_called`` if an emergency contact
was called, ``caregiver_called`` if anyone else was, otherwise ``safe``; a plan that
cannot go on ends ``aborted`` with the reason.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

from carebook.executive.protocol import CareProtocol
from carebook.executive.state import problem_from_belief, problem_from_state
from carebook.pddl import Action, Atom, Formula, Problem
from carebook.pddl.model import subformulas
from carebook.planner import GOAL, PlanGraph, PlannerOptions, ground, plan
from carebook.planner.grounding import apply_effects, holds
from carebook.tasks.contract import Concluding, Outcome, Situation, TaskCall, Verdict
from carebook.tasks.log import EpisodeLog
from carebook.tasks.registry import task_spec


class PlanTreeDecider(Concluding):
    """Seed 000's decider over one :class:`CareProtocol` (module docstring).

    Parameters
    ----------
    protocol
        The loaded protocol.
    known
        Returns the home's known facts now (:func:`~.state.known_facts`); checked before
        every step.
    log
        Where plans, nodes and re-plans are written.
    max_replans
        Re-plans allowed per episode.
    options
        Planner limits.
    """

    def __init__(self, protocol: CareProtocol, known: Callable[[], Mapping[str, bool]],
                 log: EpisodeLog | None = None, max_replans: int = 2,
                 options: PlannerOptions | None = None) -> None:
        self.protocol, self.known, self.max_replans = protocol, known, max_replans
        self.log = log if log is not None else EpisodeLog()
        self.options = options
        self.graphs: list[PlanGraph] = []
        self.replans = 0
        self.planning_s = 0.0
        self.path: list[tuple[str, str, bool | None]] = []  # (node id, action, observed)
        self.node: str | None = None
        self._pending: str | None = None
        self._verdict: Verdict | None = None
        self._calls: list[dict] = []
        self._assumed: dict[str, bool] = {}

    # -- the Decider contract ---------------------------------------------------------
    def start(self, situation: Situation) -> None:
        known = dict(situation.known)
        self._plan(problem_from_state(self.protocol, known), known, "start")

    def next_task(self) -> TaskCall | None:
        if self.done:
            return None
        known = dict(self.known())
        changed = {f: v for f, v in known.items() if self._assumed.get(f, v) != v}
        node = self.graph.nodes[self.node]
        if changed and _reads(self._schema(node.action), changed):
            self._replan(f"the home changed since planning ({_words(changed)}) and "
                         f"'{node.action}' depends on it", known)
            return self.next_task()
        self._pending = self.node
        call = self.protocol.call_for(node.action)
        self.log.write("node", node=node.id, action=node.action, task=call.name,
                       args=list(call.args), known=known)
        return call

    def observe(self, outcome: Outcome) -> None:
        if self._pending is None:
            raise RuntimeError("observe() without a task from next_task()")
        node = self.graph.nodes[self._pending]
        self._pending = None
        action = self.task.action_named(node.action)
        binding = self.protocol.binding(node.schema)
        spec = task_spec(binding.task)
        if node.is_sensing:
            fact = str(node.observe)
            true_if = binding.true_if or fact.split(" ")[0]
            if outcome.symbol not in spec.outcomes:
                self._unexpected(node.action, outcome)
                return
            value = outcome.symbol == true_if
            bit = self.task.atom_index[fact]
            kept = [w for w in self.belief if bool(w >> bit & 1) == value]
            if not kept:
                self._unexpected(node.action, outcome)
                return
            self.belief = [apply_effects(action, w) for w in kept]
            self.path.append((node.id, node.action, value))
            self.node = node.true if value else node.false
        else:
            if outcome.symbol != (binding.true_if or spec.outcomes[0]):
                self._unexpected(node.action, outcome)
                return
            if binding.task == "call":
                contact = self.protocol.call_for(node.action).args[0]
                self._calls.append({"contact": contact, **outcome.detail})
            self.belief = [apply_effects(action, w) for w in self.belief]
            self.path.append((node.id, node.action, None))
            self.node = node.next
        if self.node in (None, GOAL):
            self._finish()

    # -- planning -----------------------------------------------------------------------
    def _plan(self, problem: Problem, known: dict[str, bool], why: str) -> None:
        graph = plan(self.protocol.domain, problem, self.options)
        self.planning_s += graph.seconds
        self.graphs.append(graph)
        self.problem, self.graph, self._assumed = problem, graph, known
        self.log.write("plan", why=why, status=graph.status, seconds=round(graph.seconds, 4),
                       graph=graph.to_json(), reason=graph.reason)
        if not graph.solved:
            self._abort(f"no plan from the current state: {graph.reason or graph.status}")
            return
        self.task = ground(self.protocol.domain, problem)
        self.belief = list(self.task.initial_worlds)
        self.node = graph.root
        if self.node == GOAL:
            self._finish()

    def _replan(self, reason: str, known: dict[str, bool]) -> None:
        if self.replans >= self.max_replans:
            self._abort(f"{reason}; gave up after {self.replans} re-plan(s)")
            return
        self.replans += 1
        self.log.write("replan", reason=reason, number=self.replans)
        problem = problem_from_belief(self.protocol, self.problem, self.task, self.belief, known)
        self._plan(problem, known, reason)

    def _unexpected(self, action: str, outcome: Outcome) -> None:
        reason = f"'{action}' ended {outcome.symbol}" + (f" ({outcome.reason})"
                                                         if outcome.reason else "")
        self._replan(reason, dict(self.known()))

    def _abort(self, reason: str) -> None:
        self._verdict = Verdict("aborted", reason)
        self.log.write("verdict", kind="aborted", reason=reason)

    def _finish(self) -> None:
        if not self.belief or not all(holds(self.task.goal, w) for w in self.belief):
            self._abort("the plan ended without reaching its goal")
            return
        emergency = [c["contact"] for c in self._calls if c.get("emergency")]
        called = [c["contact"] for c in self._calls]
        if emergency:
            kind, reason = "emergency_called", f"called {', '.join(called)}"
        elif called:
            kind, reason = "caregiver_called", f"called {', '.join(called)}"
        else:
            kind, reason = "safe", "the person is safe; nobody needed to be called"
        self._verdict = Verdict(kind, reason)
        self.log.write("verdict", kind=kind, reason=reason)

    def _schema(self, grounded: str) -> Action:
        return self.protocol.domain.action(grounded.split(" ", 1)[0])


def _reads(action: Action, facts: Mapping[str, bool]) -> bool:
    """Whether ``action``'s precondition mentions the predicate of one of ``facts``."""
    wanted = {f.split(" ")[0] for f in facts}
    stack: list[Formula] = [action.precondition] if action.precondition is not None else []
    while stack:
        f = stack.pop()
        if isinstance(f, Atom) and f.predicate in wanted:
            return True
        stack.extend(subformulas(f))
    return False


def _words(facts: Mapping[str, bool]) -> str:
    return ", ".join(f"{f} is now {'true' if v else 'false'}" for f, v in facts.items())
