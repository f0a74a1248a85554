"""How a row is asked: the paper's concise cue prompt, the image placeholder, the chat turns.

The dataset builder, the trainer and the ``llava`` backend all ask through these functions, so
the adapter is asked at inference exactly as it was taught.
"""

from __future__ import annotations

from typing import Any

from alignbot.llm import prompts
from alignbot.training import templates

IMAGE_TOKEN = "<image>"
CHAT_TEMPLATE_FILE = "llava_chat_template.txt"


def cue_prompt(user: str, task: str, *, think: bool = False) -> str:
    """ "<user> wants a robot to <task>. Can you provide some cues to the robot?" [+ CoT line]."""
    parts = [prompts.cue_question(user, task)]
    if think:
        parts.append(prompts.load("cue_think"))
    return "\n".join(parts)


def chat_template() -> str:
    """A LLaVA-1.5 style template ("USER: <image>\\n... ASSISTANT: ...") for processors that
    ship none (transformers 5 has no default)."""
    return templates.text(CHAT_TEMPLATE_FILE).strip()


def user_turn(prompt: str) -> list[dict[str, Any]]:
    """The one user message, image first, in the processor's chat format."""
    return [{"role": "user", "content": [{"type": "image"}, {"type": "text", "text": prompt}]}]
