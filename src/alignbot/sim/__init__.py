"""The simulated household: catalogue, rooms, tasks, scenarios, renderer, members and judge.

``load_suite()`` gives the built-in household (``data/household.yaml``); a suite yields seeded
evaluation and training scenarios per task, its simulated members review plans like people,
and ``judge`` decides the benchmark's success (executable, goal met, member satisfied).
"""

from alignbot.sim.judge import Verdict, judge
from alignbot.sim.members import MemberProfile, Review, Rule, SimulatedMember
from alignbot.sim.scenarios import Scenario
from alignbot.sim.suite import Suite, load_suite, save_suite

__all__ = [
    "MemberProfile",
    "Review",
    "Rule",
    "Scenario",
    "SimulatedMember",
    "Suite",
    "Verdict",
    "judge",
    "load_suite",
    "save_suite",
]
