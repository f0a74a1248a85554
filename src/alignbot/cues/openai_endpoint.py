"""Cues from a vision-language model behind an OpenAI-compatible endpoint.

This is how the paper serves its LoRA-tuned LLaVA-1.5-7B (vLLM or LLaMA-Factory's API): the
concise question "<user> wants a robot to <task>. Can you provide some cues to the robot?",
"Let's think step by step." added at inference, and the image in the message. Without an image
the scene is described in words instead. The answer is read into cues by
``alignbot.cues.format.parse_cues``, the same reader every cue generator's text goes through.
As with the in-process ``llava`` backend, an answer with no readable cue falls back on the
memory adapter's cues (logged), so a member's reminders are never lost to one bad answer.
"""

from __future__ import annotations

import logging
import os
from typing import ClassVar

from alignbot.cues.base import CueGenerator, CueRequest
from alignbot.llm import prompts
from alignbot.llm.client import BASE_URL_ENV, ChatClient, client_config, user_message
from alignbot.reminders.base import ReminderInterpreter
from alignbot.types import Cue

log = logging.getLogger(__name__)

# the cue model usually runs on another server than the planner (local LLaVA vs. GPT-4o)
CUES_BASE_URL_ENV = ("ALIGNBOT_CUES_BASE_URL", *BASE_URL_ENV)
CUES_MODEL_ENV = "ALIGNBOT_CUES_MODEL"  # e.g. the LoRA name vLLM serves the adapter under
DEFAULT_MODEL = "llava-1.5-7b"


class OpenAICueGenerator:
    """Ask a served (fine-tuned) LLaVA, or any vision chat model, for this member's cues."""

    name: ClassVar[str] = "openai"

    def __init__(
        self,
        model: str | None = None,  # None: $ALIGNBOT_CUES_MODEL, else llava-1.5-7b
        temperature: float = 0.6,
        max_tokens: int = 512,
        *,
        base_url: str | None = None,
        api_key: str | None = None,
        timeout_s: float | None = None,  # None: ClientConfig.resolved_timeout_s
        max_retries: int = 3,
        backoff_s: float = 1.0,
        think: bool = True,
        include_reminders: bool = False,
        interpreter: ReminderInterpreter | None = None,
        fallback: CueGenerator | None = None,
        client: ChatClient | None = None,
        **ignored: object,
    ) -> None:
        if ignored:  # the CLI hands every cue backend the same options
            log.debug("openai cue generator ignores options: %s", ", ".join(sorted(ignored)))
        self.think = think  # the zero-shot chain-of-thought line of the paper
        # a fine-tuned adapter has learned the reminders; a stock model can be shown them
        self.include_reminders = include_reminders
        self.interpreter = interpreter  # structures cue lines parse_cues cannot read alone
        self.fallback = fallback
        self.client = client or ChatClient(
            client_config(
                model=model or os.environ.get(CUES_MODEL_ENV, "").strip() or DEFAULT_MODEL,
                temperature=temperature,
                max_tokens=max_tokens,
                base_url=base_url,
                api_key=api_key,
                timeout_s=timeout_s,
                max_retries=max_retries,
                backoff_s=backoff_s,
                base_url_env=CUES_BASE_URL_ENV,
            )
        )

    def prompt_text(self, request: CueRequest) -> str:
        """The question sent with the image (or with the scene in words)."""
        parts = [prompts.cue_question(request.user, request.task)]
        if request.image is None and request.scene is not None and request.scene.objects:
            parts.append(prompts.render("cue_scene", scene=prompts.scene_text(request.scene)))
        if self.include_reminders:
            from alignbot.planning.prompt import FENCE, quote  # one quoting for every prompt

            said = [
                quote(r.user, r.kind.value, r.cue or r.text, r.shared)
                for r in request.reminders
                if r.active
            ]
            if said:
                lines = "\n".join([f"{FENCE}reminders", *said, FENCE])
                parts.append(prompts.render("cue_reminders", user=request.user, reminders=lines))
        if self.think:
            parts.append(prompts.load("cue_think"))
        return "\n".join(parts)

    def generate(self, request: CueRequest) -> list[Cue]:
        from alignbot.cues.format import parse_cues  # the shared reader of cue text

        message = user_message(self.prompt_text(request), request.image)
        answer = self.client.complete([message])
        cues = parse_cues(answer, user=request.user, interpreter=self.interpreter)
        if cues:
            return cues
        log.warning(
            "the cue model wrote no readable cue (%.120r): using the memory adapter's cues instead",
            answer,
        )
        return self._fallback().generate(request)

    def _fallback(self) -> CueGenerator:
        if self.fallback is None:
            from alignbot.cues.memory import MemoryCueGenerator

            self.fallback = MemoryCueGenerator()
        return self.fallback
