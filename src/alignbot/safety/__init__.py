"""Household safety rules beneath every member's wishes (rules as data: ``data/rules.yaml``).

``SafetyLayer`` checks and repairs plans from every planner; ``hazards`` says what is dangerous
in a scene; ``reminders`` flags reminders that try to switch a rule off or call a hazard safe,
and keeps health and safety wishes from being superseded silently.
"""

from alignbot.safety.layer import Guarded, SafetyLayer, guard_plan
from alignbot.safety.rules import RuleBook, SafetyRule, rulebook

__all__ = ["Guarded", "RuleBook", "SafetyLayer", "SafetyRule", "guard_plan", "rulebook"]
