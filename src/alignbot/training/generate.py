"""Greedy (or sampled) answers of a LLaVA-architecture model to (prompt, image) questions."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from PIL import Image

from alignbot.training.collate import load_image, prompt_text
from alignbot.training.samples import Sample


def answer(
    model: Any,
    processor: Any,
    prompt: str,
    image: Image.Image,
    *,
    max_new_tokens: int = 256,
    temperature: float = 0.0,
) -> str:
    """The model's answer text to one question about one picture (greedy at temperature 0)."""
    import torch

    enc = processor(text=prompt_text(processor, prompt), images=image, return_tensors="pt")
    device = next(model.parameters()).device
    enc = {key: value.to(device) for key, value in enc.items()}
    if "pixel_values" in enc:  # a bf16 (or 4-bit, bf16-compute) model wants bf16 pixels
        dtype = next(p.dtype for p in model.parameters() if p.is_floating_point())
        enc["pixel_values"] = enc["pixel_values"].to(dtype)
    options: dict[str, Any] = {"max_new_tokens": max_new_tokens, "do_sample": temperature > 0}
    if temperature > 0:
        options["temperature"] = temperature
    tokenizer = processor.tokenizer
    with torch.no_grad():
        output = model.generate(
            **enc,
            **options,
            pad_token_id=tokenizer.pad_token_id,
            eos_token_id=tokenizer.eos_token_id,
        )
    new_tokens = output[0, enc["input_ids"].shape[1] :]
    return str(tokenizer.decode(new_tokens, skip_special_tokens=True)).strip()


def answer_rows(
    model: Any, processor: Any, rows: Sequence[Sample], root: Path, max_new_tokens: int = 256
) -> list[str]:
    """Answers to dataset rows (their prompt and picture), in order."""
    was_training = model.training
    model.eval()
    try:
        return [
            answer(
                model,
                processor,
                row.prompt,
                load_image(root, row.image),
                max_new_tokens=max_new_tokens,
            )
            for row in rows
        ]
    finally:
        model.train(was_training)
