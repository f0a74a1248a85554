"""What "it" and "them" stand for in a request: the things named before, by what they can do.

"put the teddy in the toy box and shut it": "it" is the toy box (a teddy cannot be shut), not
the last thing named. "grab the dino book and the gruffalo and put them both on the bed":
"them both" is the whole last group. Mentions are kept in the order the request names them,
objects and places alike.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from alignbot.domain.goals import ObjectQuery, candidates
from alignbot.domain.world import WorldState

SINGULAR = frozenset({"it", "that", "this", "that one", "this one", "the one", "one"})
PLURAL = frozenset(
    {"them", "those", "these", "them both", "both of them", "all of them", "them all", "both"}
)
PRONOUNS = SINGULAR | PLURAL


@dataclass
class Mentions:
    world: WorldState
    named: list[str] = field(default_factory=list)  # every phrase, in order
    group: list[str] = field(default_factory=list)  # the last object phrase's items

    def snapshot(self) -> tuple[int, list[str]]:
        return len(self.named), list(self.group)

    def restore(self, snapshot: tuple[int, list[str]]) -> None:
        del self.named[snapshot[0] :]
        self.group = list(snapshot[1])

    def objects(self, texts: list[str]) -> None:
        if texts:
            self.group = list(texts)
            self.named += texts

    def place(self, text: str) -> None:
        self.named.append(text)

    def rename(self, old: str, new: str) -> None:
        """A phrase grounded after the fact ("the coke" -> "cola") is that thing from now on."""
        self.named = [new if t == old else t for t in self.named]
        self.group = [new if t == old else t for t in self.group]

    @property
    def last(self) -> str | None:
        return self.group[-1] if self.group else None

    def referent(self, pronoun: str, needs: frozenset[str] = frozenset()) -> list[str]:
        """What a pronoun stands for; ``needs``: what the verb asks of it (shut: openable)."""
        if needs:
            for text in reversed(self.named):
                if self._can(text, needs):
                    return [text]
        if pronoun in PLURAL and self.group:
            return list(self.group)
        return [self.group[-1]] if self.group else []

    def _can(self, text: str, needs: frozenset[str]) -> bool:
        found = candidates(self.world, ObjectQuery(text=text))
        return any(needs & self.world.objects[n].affordances.flags for n in found)
