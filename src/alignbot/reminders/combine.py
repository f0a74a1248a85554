"""From the readings of all clauses to the one constraint a reminder states.

Clauses complete each other: "put the bananas on the counter, they shouldn't go in the fridge"
is one placement with what it replaces; "I don't want cola, give me water" one preference;
"the white bottle is bleach ... do not use it as water" one identity. Otherwise the most
actionable reading wins: a rule the planner enforces over a description it only uses to match.
"""

from __future__ import annotations

from alignbot.reminders.readings import Reading

PRIORITY = {
    "keep_apart": 7,
    "place": 7,
    "require_before": 6,
    "require_after": 6,
    "require_at_end": 5,
    "prefer": 4,
    "avoid": 4,
    "identify": 2,
}


def _same(a: str | None, b: str | None) -> bool:
    """The same thing, or one description narrowing the other ("mug", "red mug")."""
    if not a or not b:
        return False
    if a == b:
        return True
    wa, wb = a.split(), b.split()
    return wa[-1:] == wb[-1:] and (set(wa) <= set(wb) or set(wb) <= set(wa))


def _merge_places(readings: list[Reading]) -> list[Reading]:
    out = list(readings)
    for place in [r for r in readings if r.type == "place"]:
        for other in readings:
            if other is place or other not in out or not _same(other.subject, place.subject):
                continue
            if other.type == "keep_apart" and other.obj != place.obj:
                merged = place.with_(
                    instead_of=place.instead_of or other.obj,
                    strength=max(place.strength, other.strength),
                )
                out[out.index(place)] = merged
                out.remove(other)
                place = merged
    return out


def _merge_choices(readings: list[Reading]) -> list[Reading]:
    prefers = [r for r in readings if r.type == "prefer" and not r.reason]
    avoids = [r for r in readings if r.type == "avoid" and not r.reason]
    if not prefers or not avoids:
        return readings
    out = list(readings)
    prefer = max(prefers, key=lambda r: r.strength)
    for avoid in avoids:
        if avoid.subject == prefer.subject:
            continue
        merged = prefer.with_(
            instead_of=prefer.instead_of or avoid.subject,
            strength=max(prefer.strength, avoid.strength),
        )
        out[out.index(prefer)] = merged
        out.remove(avoid)
        prefer = merged
    return out


def _merge_identities(readings: list[Reading]) -> list[Reading]:
    out: list[Reading] = []
    for reading in readings:
        twin = next(
            (
                r
                for r in out
                if r.type == "identify"
                and reading.type == "identify"
                and _same(r.subject, reading.subject)
            ),
            None,
        )
        if twin is None:
            out.append(reading)
            continue
        merged = twin.with_(
            obj=twin.obj or reading.obj,
            instead_of=twin.instead_of or reading.instead_of,
            strength=max(twin.strength, reading.strength),
        )
        out[out.index(twin)] = merged
    return out


def combine(readings: list[Reading]) -> Reading | None:
    if not readings:
        return None
    readings = _merge_identities(_merge_choices(_merge_places(readings)))
    candidates = [r for r in readings if not r.reason] or readings
    ranked = sorted(
        enumerate(candidates),
        key=lambda item: (
            item[1].strength >= 2,
            PRIORITY[item[1].type],
            item[1].strength,
            -item[0],
        ),
    )
    return ranked[-1][1]
