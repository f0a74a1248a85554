"""Reminders structured by a chat model (gpt-4o-mini by default) as schema-checked JSON.

The model is asked for ``{"kind", "cue", "constraint"}`` through ``response_format`` with a
strict JSON schema derived from the ``Constraint`` model. An answer that is not valid JSON, does
not match the schema, or names a robot action outside the vocabulary is re-asked once with the
reason; after that the reminder is kept as kind ``unknown`` with its raw text as the cue, never
dropped. The client negotiates how to ask for JSON (``json_schema``, then ``json_object`` with the
schema, then plain text) and remembers what each server took.
"""

from __future__ import annotations

import json
import logging
import os
import re
from collections.abc import Sequence
from typing import Any, ClassVar, get_args

from pydantic import BaseModel, ValidationError

from alignbot.domain.vocabulary import ACTION_NAMES, ACTIONS
from alignbot.errors import InputError
from alignbot.llm import prompts
from alignbot.llm.client import ChatClient, Message, client_config
from alignbot.reminders.base import Interpretation
from alignbot.types import Constraint, ConstraintType, ReminderKind, Scene

log = logging.getLogger(__name__)

_JSON_OBJECT = re.compile(r"\{.*\}", re.DOTALL)


class _Answer(BaseModel):
    kind: ReminderKind
    cue: str
    constraint: Constraint | None = None


def constraint_schema() -> dict[str, Any]:
    """A ``Constraint``'s JSON schema in the strict form: every key present, null if unused."""
    properties: dict[str, Any] = {}
    for name, info in Constraint.model_fields.items():
        if name == "type":
            properties[name] = {"type": "string", "enum": list(get_args(ConstraintType))}
        elif info.is_required():
            properties[name] = {"type": "string"}
        else:
            properties[name] = {"type": ["string", "null"]}
    return {
        "type": "object",
        "properties": properties,
        "required": list(properties),
        "additionalProperties": False,
    }


def reminder_schema() -> dict[str, Any]:
    """The JSON schema of one answer: ``{"kind", "cue", "constraint"}``."""
    return {
        "type": "object",
        "properties": {
            "kind": {"type": "string", "enum": [kind.value for kind in ReminderKind]},
            "cue": {"type": "string"},
            "constraint": {"anyOf": [constraint_schema(), {"type": "null"}]},
        },
        "required": ["kind", "cue", "constraint"],
        "additionalProperties": False,
    }


def response_format() -> dict[str, Any]:
    return {
        "type": "json_schema",
        "json_schema": {"name": "reminder", "strict": True, "schema": reminder_schema()},
    }


def read_answer(answer: str) -> tuple[Interpretation | None, str]:
    """The interpretation in ``answer``, or None and the reason it cannot be used."""
    match = _JSON_OBJECT.search(answer)  # tolerate code fences or a sentence around the JSON
    if match is None:
        return None, "no JSON object in the answer"
    try:
        data = json.loads(match.group(0))
        parsed = _Answer.model_validate(data)
    except json.JSONDecodeError as exc:
        return None, f"invalid JSON ({exc.msg} at position {exc.pos})"
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(part) for part in first["loc"]) or "answer"
        return None, f"{where}: {first['msg']}"
    constraint = parsed.constraint
    if constraint is not None:
        for verb in (constraint.action, constraint.trigger):
            if verb is not None and verb not in ACTIONS:
                return None, f"'{verb}' is not a robot action; use one of {', '.join(ACTION_NAMES)}"
    return Interpretation(
        kind=parsed.kind, cue=" ".join(parsed.cue.split()), constraint=constraint
    ), ""


MODEL_ENV = "ALIGNBOT_INTERPRETER_MODEL"
DEFAULT_MODEL = "gpt-4o-mini"


class OpenAIInterpreter:
    """Kind, cue sentence and constraint of one reminder, from a chat model."""

    name: ClassVar[str] = "openai"

    def __init__(
        self,
        model: str | None = None,  # None: $ALIGNBOT_INTERPRETER_MODEL, else gpt-4o-mini
        temperature: float = 0.0,
        max_tokens: int = 400,
        *,
        base_url: str | None = None,
        api_key: str | None = None,
        timeout_s: float | None = None,  # None: ClientConfig.resolved_timeout_s
        max_retries: int = 3,
        backoff_s: float = 1.0,
        structured: bool = True,
        client: ChatClient | None = None,
        **ignored: object,
    ) -> None:
        if ignored:  # the CLI hands every backend of a kind the same options
            log.debug("openai interpreter ignores options: %s", ", ".join(sorted(ignored)))
        self.structured = structured  # send response_format; turned off if the server refuses it
        self.client = client or ChatClient(
            client_config(
                model=model or os.environ.get(MODEL_ENV, "").strip() or DEFAULT_MODEL,
                temperature=temperature,
                max_tokens=max_tokens,
                base_url=base_url,
                api_key=api_key,
                timeout_s=timeout_s,
                max_retries=max_retries,
                backoff_s=backoff_s,
            )
        )

    def interpret(
        self,
        text: str,
        *,
        user: str,
        task: str | None = None,
        scene: Scene | None = None,
        people: Sequence[str] = (),
    ) -> Interpretation:
        said = " ".join(text.split())
        if not said:
            raise InputError("the reminder is empty: write what the robot should remember")
        messages = self._messages(said, user, task, scene)
        problem = ""
        for attempt in range(2):
            answer = self._ask(messages)
            found, problem = read_answer(answer)
            if found is not None:
                return found if found.cue else found.model_copy(update={"cue": said})
            log.info("interpreter answer %d unusable: %s", attempt + 1, problem)
            messages += [
                {"role": "assistant", "content": answer},
                {"role": "user", "content": prompts.render("interpreter_retry", problem=problem)},
            ]
        log.warning("could not structure the reminder (%s); kept as unknown: %.80r", problem, said)
        return Interpretation(kind=ReminderKind.UNKNOWN, cue=said, constraint=None)

    def _messages(
        self, text: str, user: str, task: str | None, scene: Scene | None
    ) -> list[Message]:
        objects = ", ".join(scene.names()) if scene is not None and scene.objects else "(not given)"
        system = prompts.render("interpreter_system", actions=", ".join(ACTION_NAMES))
        question = prompts.render(
            "interpreter_user", user=user, task=task or "(not given)", objects=objects, text=text
        )
        return [{"role": "system", "content": system}, {"role": "user", "content": question}]

    def _ask(self, messages: list[Message]) -> str:
        if not self.structured:
            return self.client.complete(messages)
        return self.client.complete_json(messages, reminder_schema(), name="reminder")
