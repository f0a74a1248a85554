from __future__ import annotations

from alignbot.bench.rating import rate, relevant_rules
from alignbot.sim.suite import load_suite
from alignbot.types import Constraint, Cue, ReminderKind


def cue(c: Constraint) -> Cue:
    return Cue(kind=ReminderKind.PREFERENCE, text=c.describe(), constraint=c)


def test_ground_truth_cues_rate_three_and_strangers_lower() -> None:
    suite = load_suite(None)
    members = suite.members()
    for scenario in suite.scenarios("eval")[:40]:
        for member in members:
            truth = relevant_rules(member, scenario)
            if not truth:
                continue
            perfect = [cue(r.constraint) for r in truth]
            assert rate(perfect, member, scenario, members) == 3
            assert rate([], member, scenario, members) == 0
            raw = [Cue(text="whatever you did last time")] * 3
            assert rate(raw, member, scenario, members) <= 1
            return
    raise AssertionError("no scenario with relevant rules")
