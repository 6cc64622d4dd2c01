"""Strong-cyclic policies for PPDDL tasks, built the way PRP does it, and a policy checker.

A policy is a list of PRP-style rules ``(partial state, ground action, intended outcome,
distance)``: in a state, the applicable rule with the smallest distance to the goal whose
partial state matches (and whose action is not forbidden there) gives the action.

:func:`build_policy` (Muise, McIlraith & Beck, ICAPS 2012, simplified):

1. start from every possible initial state (probabilistic initial facts are a distribution
   over initial states; the policy must cover each);
2. take an open state that no rule handles and ask Fast Downward for a plan on the
   all-outcome determinisation; regress the goal through the plan, step by step, into the
   weakest partial state from which the rest of the plan works, and add one rule per step
   (so a rule also handles states never seen, which is what keeps the number of planner
   calls small);
3. follow the policy's action in each reached state and push *every* outcome's successor
   (not only the intended one) as a new open state;
4. a state from which there is no plan is a dead end: it is generalised (by delete-relaxed
   reachability where that proves it, otherwise the state itself), every state-action pair
   whose outcome can lead into it is forbidden (in lookup and, through preconditions, in
   the planner), and the construction starts again with those pairs avoided; plans found
   before are reused when they respect the forbidden pairs.

The result is strong-cyclic (every reachable state handled, the goal reachable from each)
unless dead ends cannot be avoided from some initial state. :func:`classify` checks that
independently by exploring the states the policy reaches: ``strong`` (closed, goal always
reachable, no cycles), ``strong-cyclic`` (closed, goal reachable from every reached state,
with cycles), ``not-closed`` (otherwise: some reached non-goal state is unhandled, handled by
an inapplicable action, or cannot reach the goal under the policy).

Example::

    >>> from homekb.planning.ppddl import read_domain, read_problem, ground
    >>> from homekb.planning.determinize import DeterminizedPlanner
    >>> d = read_domain("domains/recycle.ppddl")
    >>> task = ground(d, read_problem("domains/recycle-uncertain.ppddl", d))
    >>> result = build_policy(task, DeterminizedPlanner(task))   # doctest: +SKIP
    >>> classify(task, result.policy).policy_class               # doctest: +SKIP
    'strong-cyclic'
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

from homekb.planning.determinize import DeterminizedPlanner, Forbidden, PartialState
from homekb.planning.ppddl import Atom, GroundAction, GroundOutcome, Task, relaxed_goal_reachable

STRONG = "strong"
STRONG_CYCLIC = "strong-cyclic"
NOT_CLOSED = "not-closed"


@dataclass(frozen=True)
class Rule:
    """If the state matches ``condition``, do ``action``; ``outcome`` is the outcome the plan
    it came from relies on and ``distance`` the number of steps left on that plan."""

    condition: PartialState
    action: GroundAction
    outcome: int
    distance: int

    def to_dict(self) -> dict:
        """JSON form."""
        return {"if": str(self.condition), "do": str(self.action), "distance": self.distance}


class Policy:
    """A PRP-style policy: rules matched against states, minus forbidden pairs."""

    def __init__(self, task: Task, rules: Iterable[Rule] = (),
                 forbidden: Iterable[Forbidden] = ()) -> None:
        self.task = task
        self.rules: list[Rule] = []
        self._keys: dict[tuple[PartialState, GroundAction], int] = {}
        self.forbidden: list[Forbidden] = []
        self._forbidden_by_action: dict[GroundAction, list[PartialState]] = {}
        self._memo: dict[frozenset[Atom], Rule | None] = {}
        for rule in rules:
            self.add(rule)
        for f in forbidden:
            self.forbid(f)

    def __len__(self) -> int:
        return len(self.rules)

    @property
    def size(self) -> int:
        """The number of rules (partial state -> action pairs)."""
        return len(self.rules)

    def add(self, rule: Rule) -> None:
        """Add a rule (one with the same condition and action keeps the smaller distance)."""
        key = (rule.condition, rule.action)
        if key in self._keys:
            i = self._keys[key]
            if self.rules[i].distance <= rule.distance:
                return
            self.rules[i] = rule
        else:
            self._keys[key] = len(self.rules)
            self.rules.append(rule)
        self._memo.clear()

    def forbid(self, pair: Forbidden) -> bool:
        """Forbid a state-action pair; False when it was forbidden already."""
        conditions = self._forbidden_by_action.setdefault(pair.action, [])
        if pair.condition in conditions:
            return False
        conditions.append(pair.condition)
        self.forbidden.append(pair)
        self._memo.clear()
        return True

    def is_forbidden(self, state: frozenset[Atom], action: GroundAction) -> bool:
        """Whether ``action`` is forbidden in ``state``."""
        return any(c.matches(state) for c in self._forbidden_by_action.get(action, ()))

    def rule_for(self, state: frozenset[Atom]) -> Rule | None:
        """The rule that acts in ``state`` (smallest distance, first added on ties)."""
        if state in self._memo:
            return self._memo[state]
        best: Rule | None = None
        for rule in self.rules:
            if (best is None or rule.distance < best.distance) and \
                    rule.condition.matches(state) and rule.action.applicable(state) and \
                    not self.is_forbidden(state, rule.action):
                best = rule
        self._memo[state] = best
        return best

    def action_for(self, state: frozenset[Atom]) -> GroundAction | None:
        """The action the policy takes in ``state`` (None when it has none)."""
        rule = self.rule_for(state)
        return rule.action if rule else None

    __call__ = action_for


def regress(condition: PartialState, action: GroundAction, outcome: GroundOutcome
            ) -> PartialState | None:
    """The weakest partial state from which ``action`` with ``outcome`` reaches
    ``condition`` (None when that outcome can never produce it)."""
    deletes = outcome.delete - outcome.add
    if condition.pos & deletes or condition.neg & outcome.add:
        return None
    pos = (condition.pos - outcome.add) | action.pre_pos
    neg = (condition.neg - deletes) | action.pre_neg
    if pos & neg:
        return None
    return PartialState(frozenset(pos), frozenset(neg))


def plan_rules(task: Task, steps: list[tuple[GroundAction, int]]) -> list[Rule]:
    """The rules of a plan: the goal regressed through its steps, last step first."""
    condition = PartialState(task.goal_pos, task.goal_neg)
    rules = []
    for i in range(len(steps) - 1, -1, -1):
        action, outcome = steps[i]
        regressed = regress(condition, action, action.outcomes[outcome])
        if regressed is None:
            raise ValueError(f"plan step {action} undoes what the rest of the plan needs")
        condition = regressed
        rules.append(Rule(condition, action, outcome, len(steps) - i))
    return rules


def exact_rules(task: Task, start: frozenset[Atom], steps: list[tuple[GroundAction, int]],
                atoms: frozenset[Atom]) -> list[Rule]:
    """The rules of a plan without regression: each step's exact state as its condition."""
    rules, state = [], start
    for i, (action, outcome) in enumerate(steps):
        rules.append(Rule(PartialState(state, atoms - state), action, outcome, len(steps) - i))
        state = action.outcomes[outcome].apply(state)
    return rules


def fluent_atoms(task: Task) -> frozenset[Atom]:
    """Every fluent atom that can ever be true (initial states and add effects)."""
    atoms: set[Atom] = set()
    for _, state in task.initial_states:
        atoms |= state
    for action in task.actions:
        for outcome in action.outcomes:
            atoms |= outcome.add
    return frozenset(atoms)


def generalize_dead_end(task: Task, state: frozenset[Atom],
                        atoms: frozenset[Atom] | None = None) -> PartialState:
    """A partial state containing dead end ``state`` whose every state is a dead end.

    When delete-relaxed reachability shows the goal unreachable from ``state``, atoms are
    added greedily while that stays so, and the dead ends are "every state whose true atoms
    are among those" (false for all the others). Otherwise only ``state`` itself.
    """
    atoms = atoms if atoms is not None else fluent_atoms(task)
    if relaxed_goal_reachable(task, state):
        return PartialState(state, frozenset(atoms - state))
    grown = set(state)
    for atom in sorted(atoms - state):
        if not relaxed_goal_reachable(task, frozenset(grown | {atom})):
            grown.add(atom)
    return PartialState(frozenset(), frozenset(atoms - grown))


@dataclass
class BuildResult:
    """What :func:`build_policy` produced, with its costs."""

    status: str  # solved | no-plan | timeout
    policy: Policy
    seconds: float
    planner_calls: int
    planner_seconds: float
    cache_hits: int
    rounds: int
    states_expanded: int
    connected: int = 0
    dead_ends: list[PartialState] = field(default_factory=list)
    unsolvable_initial_states: list[frozenset[Atom]] = field(default_factory=list)
    message: str = ""

    def to_dict(self) -> dict:
        """JSON form of the costs (the policy itself is in ``policy``)."""
        return {"status": self.status, "policy_size": self.policy.size,
                "build_seconds": round(self.seconds, 3), "planner_calls": self.planner_calls,
                "planner_seconds": round(self.planner_seconds, 3),
                "cache_hits": self.cache_hits, "rounds": self.rounds,
                "states_expanded": self.states_expanded,
                "connected_without_planner": self.connected,
                "dead_ends": len(self.dead_ends),
                "forbidden_pairs": len(self.policy.forbidden),
                "unsolvable_initial_states": len(self.unsolvable_initial_states),
                "message": self.message}


def build_policy(task: Task, planner: DeterminizedPlanner | None = None, *,
                 timeout: float = 120.0, max_rounds: int = 100,
                 max_states: int = 200_000, regression: bool = True,
                 connect: bool = True) -> BuildResult:
    """A strong-cyclic policy for ``task`` where one exists, PRP's way (see the module
    docstring). ``planner`` defaults to the all-outcome determinisation; ``timeout`` bounds
    the whole construction (each planner call gets what is left).

    When dead ends cannot be avoided from some initial state, the status is ``no-plan`` and
    the policy returned is the best effort: planned from every state without forbidding
    anything, stopping at the dead ends (it is ``not-closed``, and simulation tells how
    often it still reaches the goal).

    ``regression=False`` keeps each plan step's exact state as the rule's condition instead
    of the regressed partial state; ``connect=False`` calls the planner for every unhandled
    state even when one action leads back into the policy (both for measuring what they
    save).
    """
    planner = planner or DeterminizedPlanner(task, "all-outcome")
    builder = _Builder(task, planner, timeout, max_states)
    builder.regression = regression
    builder.connect = connect
    forbidden: list[Forbidden] = []
    policy = Policy(task)
    rounds = 0
    while rounds < max_rounds:
        rounds += 1
        policy = Policy(task, forbidden=forbidden)
        new_forbidden = builder.explore(policy, learn=True)
        if builder.status != "solved" or not new_forbidden:
            break
        forbidden = list(policy.forbidden)
        # also forbid every pair of this round's rules that can lead into a dead end found
        # late in the round, then plan again from scratch with those pairs avoided
        for d in builder.dead_ends:
            for rule in policy.rules:
                for outcome in rule.action.outcomes:
                    condition = regress(d, rule.action, outcome)
                    if condition is not None and _overlap(condition, rule.condition):
                        pair = Forbidden(rule.action, condition)
                        if pair not in forbidden:
                            forbidden.append(pair)
    else:
        if builder.status == "solved":
            builder.status = "timeout"
            builder.message = f"no closed policy after {max_rounds} rounds"
    unsolvable = list(builder.unsolvable)
    if builder.status == "solved" and unsolvable:
        builder.status = "no-plan"
        builder.message = (f"{len(unsolvable)} of {len(task.initial_states)} initial states "
                           "cannot avoid dead ends")
        best = Policy(task)
        builder.dead_ends = list(builder.proven_dead_ends)
        builder.explore(best, learn=False)
        policy = best
    return BuildResult(builder.status, policy, time.monotonic() - builder.started,
                       planner.calls - builder.calls0,
                       planner.planner_seconds - builder.seconds0,
                       planner.cache_hits - builder.hits0, rounds, builder.expanded,
                       builder.connected, list(builder.dead_ends), unsolvable,
                       builder.message)


class _Builder:
    """The state of one :func:`build_policy` run: dead ends, budget, counters."""

    def __init__(self, task: Task, planner: DeterminizedPlanner, timeout: float,
                 max_states: int) -> None:
        self.task = task
        self.planner = planner
        self.timeout = timeout
        self.max_states = max_states
        self.regression = True
        self.connect = True
        self.connected = 0
        self.started = time.monotonic()
        self.calls0, self.seconds0 = planner.calls, planner.planner_seconds
        self.hits0 = planner.cache_hits
        self.atoms = fluent_atoms(task)
        self.dead_ends: list[PartialState] = []
        #: dead ends whatever is forbidden (found with nothing forbidden, or by relaxation)
        self.proven_dead_ends: list[PartialState] = []
        self.unsolvable: list[frozenset[Atom]] = []
        self.expanded = 0
        self.status, self.message = "solved", ""

    def dead(self, state: frozenset[Atom]) -> list[PartialState]:
        return [d for d in self.dead_ends if d.matches(state)]

    def explore(self, policy: Policy, learn: bool) -> bool:
        """Extend ``policy`` until it handles every state it reaches from the initial states
        (or a budget runs out). With ``learn``, dead ends found make the state-action pairs
        leading into them forbidden; returns whether any pair was newly forbidden (or a dead
        end found whose predecessors must now be re-planned)."""
        task = self.task
        initial = {s for _, s in task.initial_states}
        self.unsolvable = []
        new_forbidden = False
        queue: deque[frozenset[Atom]] = deque(s for _, s in task.initial_states)
        seen: set[frozenset[Atom]] = set()
        while queue:
            state = queue.popleft()
            if state in seen or task.is_goal(state):
                continue
            seen.add(state)
            self.expanded += 1
            if len(seen) > self.max_states:
                self.status, self.message = "timeout", f"more than {self.max_states} states"
                break
            if self.dead(state):
                if state in initial:
                    self.unsolvable.append(state)
                continue
            rule = policy.rule_for(state)
            if rule is None and self.connect:
                rule = connecting_rule(task, policy, state)
                if rule is not None:
                    policy.add(rule)
                    self.connected += 1
            if rule is None:
                left = self.timeout - (time.monotonic() - self.started)
                if left <= 0:
                    self.status = "timeout"
                    self.message = f"policy not finished within {self.timeout:g} s"
                    break
                answer = self.planner.plan(state, policy.forbidden, timeout=left)
                if answer.status == "timeout":
                    self.status, self.message = "timeout", answer.message
                    break
                if not answer.solved:
                    dead_end = generalize_dead_end(task, state, self.atoms)
                    self.dead_ends.append(dead_end)
                    if not policy.forbidden or not dead_end.pos:
                        self.proven_dead_ends.append(dead_end)
                    if state in initial:
                        self.unsolvable.append(state)
                    elif learn:
                        new_forbidden = True  # its predecessors must now avoid it
                    continue
                if self.regression:
                    rules = plan_rules(task, answer.steps)
                else:
                    rules = exact_rules(task, state, answer.steps, self.atoms)
                for new in rules:
                    policy.add(new)
                rule = policy.rule_for(state)
                if rule is None:  # cannot happen: the plan's first rule matches
                    raise AssertionError(f"no rule after planning from {sorted(state)}")
            for outcome in rule.action.outcomes:
                successor = outcome.apply(state)
                if successor in seen or task.is_goal(successor):
                    continue
                traps = self.dead(successor)
                if traps and learn:
                    for d in traps:
                        condition = regress(d, rule.action, outcome)
                        if condition is not None and policy.forbid(
                                Forbidden(rule.action, condition)):
                            new_forbidden = True
                    continue
                queue.append(successor)
        return new_forbidden


def connecting_rule(task: Task, policy: Policy, state: frozenset[Atom]) -> Rule | None:
    """A rule for ``state`` whose action has an outcome that leads straight into a state the
    policy handles (or the goal), the nearest to the goal; None when no action does.

    This is the one-step case of PRP's rule that planning stops as soon as it reaches a
    state the incumbent policy handles: after a slipped grasp, detecting the object again
    leads back to the state before the grasp, so no planner call is needed. The rule's
    condition is the regression of the rule it connects to.
    """
    goal = PartialState(task.goal_pos, task.goal_neg)
    best: Rule | None = None
    for action in task.applicable(state):
        if policy.is_forbidden(state, action):
            continue
        for index, outcome in enumerate(action.outcomes):
            successor = outcome.apply(state)
            if successor == state:
                continue
            if task.is_goal(successor):
                target, distance = goal, 0
            else:
                next_rule = policy.rule_for(successor)
                if next_rule is None:
                    continue
                target, distance = next_rule.condition, next_rule.distance
            if best is not None and distance + 1 >= best.distance:
                continue
            condition = regress(target, action, outcome)
            if condition is not None and condition.matches(state):
                best = Rule(condition, action, index, distance + 1)
    return best


def _overlap(a: PartialState, b: PartialState) -> bool:
    """Whether some state matches both partial states."""
    return not (a.pos & b.neg) and not (a.neg & b.pos)


# ----------------------------------------------------------------------------- checker

@dataclass
class PolicyCheck:
    """What :func:`classify` found by exploring every state the policy can reach."""

    policy_class: str
    closed: bool
    proper: bool
    acyclic: bool
    reachable_states: int
    goal_states: int
    unhandled: list[frozenset[Atom]]
    inapplicable: list[frozenset[Atom]]
    trapped: list[frozenset[Atom]]
    truncated: bool = False

    def to_dict(self) -> dict:
        """JSON form (counts only)."""
        return {"class": self.policy_class, "closed": self.closed, "proper": self.proper,
                "acyclic": self.acyclic, "reachable_states": self.reachable_states,
                "goal_states": self.goal_states, "unhandled_states": len(self.unhandled),
                "inapplicable_states": len(self.inapplicable),
                "trapped_states": len(self.trapped), "truncated": self.truncated}


def classify(task: Task, policy: Callable[[frozenset[Atom]], GroundAction | None], *,
             max_states: int = 1_000_000) -> PolicyCheck:
    """Classify ``policy`` (any function from state to action, a :class:`Policy` included)
    as ``strong``, ``strong-cyclic`` or ``not-closed`` over all initial states.

    Every outcome with non-zero probability is followed, including outcomes that change
    nothing (self-loops). Closed: every reached non-goal state has an applicable action.
    Proper: from every reached state some sequence of outcomes reaches the goal. Strong:
    closed, proper and acyclic; strong-cyclic: closed and proper with cycles.
    """
    successors: dict[frozenset[Atom], list[frozenset[Atom]]] = {}
    goals: set[frozenset[Atom]] = set()
    unhandled: list[frozenset[Atom]] = []
    inapplicable: list[frozenset[Atom]] = []
    queue = deque(s for _, s in task.initial_states)
    seen: set[frozenset[Atom]] = set(queue)
    truncated = False
    while queue:
        state = queue.popleft()
        if task.is_goal(state):
            goals.add(state)
            continue
        action = policy(state)
        if action is None:
            unhandled.append(state)
            continue
        if not action.applicable(state):
            inapplicable.append(state)
            continue
        nexts = [o.apply(state) for o in action.outcomes if o.probability > 0]
        successors[state] = nexts
        for n in nexts:
            if n not in seen:
                if len(seen) >= max_states:
                    truncated = True
                    continue
                seen.add(n)
                queue.append(n)
    # proper: backwards reachability from the goal states over the policy graph
    predecessors: dict[frozenset[Atom], list[frozenset[Atom]]] = {}
    for s, nexts in successors.items():
        for n in nexts:
            predecessors.setdefault(n, []).append(s)
    good = set(goals)
    stack = list(goals)
    while stack:
        s = stack.pop()
        for p in predecessors.get(s, ()):
            if p not in good:
                good.add(p)
                stack.append(p)
    trapped = [s for s in successors if s not in good]
    # acyclic: Kahn's algorithm on the graph among non-goal states
    indegree = {s: 0 for s in successors}
    for nexts in successors.values():
        for n in nexts:
            if n in indegree:
                indegree[n] += 1
    ready = [s for s, d in indegree.items() if d == 0]
    removed = 0
    while ready:
        s = ready.pop()
        removed += 1
        for n in successors[s]:
            if n in indegree:
                indegree[n] -= 1
                if indegree[n] == 0:
                    ready.append(n)
    acyclic = removed == len(successors)
    closed = not unhandled and not inapplicable and not truncated
    proper = closed and not trapped
    if closed and proper:
        policy_class = STRONG if acyclic else STRONG_CYCLIC
    else:
        policy_class = NOT_CLOSED
    return PolicyCheck(policy_class, closed, proper, acyclic, len(seen), len(goals), unhandled,
                       inapplicable, trapped, truncated)
