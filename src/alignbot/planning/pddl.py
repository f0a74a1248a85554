"""A PDDL planner backend: the symbolic planner's goals, solved by Fast Downward.

Everything but the search is shared with ``SymbolicPlanner`` (goal reading, cue-driven choices,
end-state rules, validation); the facts go to Fast Downward through unified-planning. It is
slower per plan (a subprocess, ~0.1 s) but complete for the PDDL domain, and a check that the
HTN methods miss nothing. Needs the ``pddl`` extra: ``pip install 'alignbot[pddl]'``.
"""

from __future__ import annotations

import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any, ClassVar

from alignbot.domain.pddl import actions_from_pddl, domain_text, problem_text
from alignbot.domain.world import WorldState
from alignbot.errors import BackendError
from alignbot.planning.symbolic import Fact, SymbolicPlanner
from alignbot.types import Action, Constraint


def _engine() -> Any:
    try:
        from unified_planning.shortcuts import get_environment
        from up_fast_downward import FastDownwardPDDLPlanner
    except ImportError:
        raise BackendError(
            "the pddl planner needs unified-planning and up-fast-downward: "
            "pip install 'alignbot[pddl]'"
        ) from None
    get_environment().credits_stream = None

    class TemporarySasPlanner(FastDownwardPDDLPlanner):
        """Fast Downward with its translator's output beside the plan file, in the engine's
        temporary folder: by default it writes ``output.sas`` into the working directory."""

        def _base_cmd(self, plan_filename: str) -> list[str]:
            cmd = super()._base_cmd(plan_filename)  # [python, fast-downward.py, options...]
            return [*cmd[:2], "--sas-file", str(Path(plan_filename).with_suffix(".sas")), *cmd[2:]]

    return TemporarySasPlanner()


class PddlPlanner(SymbolicPlanner):
    name: ClassVar[str] = "pddl"

    def __init__(self, timeout_s: float = 30.0, **_: object) -> None:
        super().__init__()
        self.timeout_s = timeout_s

    def _plan_facts(
        self,
        world: WorldState,
        facts: list[Fact],
        banned: frozenset[str],
        constraints: Sequence[Constraint],
    ) -> list[Action] | None:
        del constraints  # end-state rules are already among the facts
        return solve(world, facts, banned, self.timeout_s)


def solve(
    world: WorldState,
    facts: Sequence[Fact],
    banned: frozenset[str] = frozenset(),
    timeout_s: float = 30.0,
) -> list[Action] | None:
    from unified_planning.engines import PlanGenerationResultStatus as Status
    from unified_planning.io import PDDLReader

    with tempfile.TemporaryDirectory() as folder:
        domain_file, problem_file = Path(folder, "domain.pddl"), Path(folder, "problem.pddl")
        domain_file.write_text(domain_text(), "utf-8")
        problem_file.write_text(problem_text(world, facts, banned), "utf-8")
        problem = PDDLReader().parse_problem(str(domain_file), str(problem_file))
    with _engine() as planner:
        result = planner.solve(problem, timeout=timeout_s)
    if result.status not in (Status.SOLVED_SATISFICING, Status.SOLVED_OPTIMALLY):
        return None
    steps = [(a.action.name, [str(p) for p in a.actual_parameters]) for a in result.plan.actions]
    return actions_from_pddl(steps, world)
