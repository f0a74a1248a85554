"""Rows -> model inputs: the chat-formatted prompt, the answer, labels on the answer only.

The prompt (image tokens included) is encoded twice, alone and followed by the answer; the
labels are -100 over the prompt's length, so the loss is the cross-entropy of the answer tokens
(and the end-of-sequence token) only.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from PIL import Image

from alignbot.training.conversation import user_turn
from alignbot.training.samples import Sample

if TYPE_CHECKING:
    import torch

log = logging.getLogger(__name__)

IGNORE = -100


@dataclass
class Encoded:
    input_ids: torch.Tensor  # 1-D
    labels: torch.Tensor  # 1-D, IGNORE over the prompt
    pixel_values: torch.Tensor  # (3, H, W)


def prompt_text(processor: Any, prompt: str) -> str:
    return str(
        processor.apply_chat_template(user_turn(prompt), add_generation_prompt=True, tokenize=False)
    )


def full_text(processor: Any, prompt: str, answer: str) -> str:
    turns = [
        *user_turn(prompt),
        {"role": "assistant", "content": [{"type": "text", "text": answer}]},
    ]
    return str(processor.apply_chat_template(turns, tokenize=False))


def load_image(root: Path, relative: str) -> Image.Image:
    with Image.open(root / relative) as opened:
        return opened.convert("RGB")


def _prompt_length(prompt_ids: list[int], full_ids: list[int]) -> int:
    """Where the answer starts: the prompt's length, or the common prefix if they disagree."""
    if full_ids[: len(prompt_ids)] == prompt_ids:
        return len(prompt_ids)
    same = 0
    while same < min(len(prompt_ids), len(full_ids)) and prompt_ids[same] == full_ids[same]:
        same += 1
    log.debug("prompt tokens differ inside the full text after %d tokens", same)
    return same


def encode(processor: Any, row: Sample, root: Path, max_length: int = 2048) -> Encoded:
    import torch

    image = load_image(root, row.image)
    texts = [prompt_text(processor, row.prompt), full_text(processor, row.prompt, row.answer)]
    enc = processor(text=texts, images=[image, image], return_tensors="pt", padding=True)
    mask = enc["attention_mask"]
    prompt_ids = enc["input_ids"][0][mask[0].bool()].tolist()
    full_ids = enc["input_ids"][1][mask[1].bool()].tolist()
    eos = processor.tokenizer.eos_token_id
    if eos is not None and full_ids[-1] != eos:
        full_ids.append(eos)  # the answer must teach the model to stop
    start = _prompt_length(prompt_ids, full_ids)
    full_ids = full_ids[:max_length]
    labels = [IGNORE] * min(start, len(full_ids)) + full_ids[start:]
    return Encoded(torch.tensor(full_ids), torch.tensor(labels), enc["pixel_values"][0])


def collate(batch: Sequence[Encoded], pad_id: int) -> dict[str, torch.Tensor]:
    """Right-padded batch (the loss ignores padding through the labels and attention mask)."""
    import torch

    length = max(len(item.input_ids) for item in batch)
    ids = torch.full((len(batch), length), pad_id, dtype=torch.long)
    labels = torch.full((len(batch), length), IGNORE, dtype=torch.long)
    attention = torch.zeros((len(batch), length), dtype=torch.long)
    for index, item in enumerate(batch):
        size = len(item.input_ids)
        ids[index, :size] = item.input_ids
        labels[index, :size] = item.labels
        attention[index, :size] = 1
    pixels = torch.stack([item.pixel_values for item in batch])
    return {"input_ids": ids, "labels": labels, "attention_mask": attention, "pixel_values": pixels}
