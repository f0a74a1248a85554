"""LoRA training throughput of a llava-1.5-7b-shaped model with random weights, on one GPU.

No download: the configuration is built with llava-1.5-7b's dimensions (CLIP ViT-L/14 at 336
pixels, 576 image tokens, a two-layer GELU projector, a Llama-2-7B language model) and the
weights are random, in bf16. LoRA (rank 8, the language model's projections) is trained on
synthetic batches through the same code path as ``alignbot train`` (peft, the collate's label
masking shape, AdamW); reported: samples per second, tokens per second and peak GPU memory.
Not part of CI. Without CUDA it exits with status 2 and says so. Run as

    .venv/bin/python benchmarks/gpu_lora_throughput.py [--steps 30] [--batch-size 4]
        [--answer-tokens 64] [--gradient-checkpointing] [--load-in-4bit]

``--shape small`` runs the same loop with a tiny configuration (on a CPU too), to check the
script itself.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from typing import Any

LLAVA_7B: dict[str, Any] = {
    "vision": {
        "hidden_size": 1024,
        "intermediate_size": 4096,
        "num_hidden_layers": 24,
        "num_attention_heads": 16,
        "image_size": 336,
        "patch_size": 14,
        "projection_dim": 768,
    },
    "text": {
        "vocab_size": 32064,
        "hidden_size": 4096,
        "intermediate_size": 11008,
        "num_hidden_layers": 32,
        "num_attention_heads": 32,
        "num_key_value_heads": 32,
        "max_position_embeddings": 4096,
        "rms_norm_eps": 1e-5,
    },
    "image_token_index": 32000,
    "image_seq_length": 576,
}
SMALL: dict[str, Any] = {
    "vision": {
        "hidden_size": 64,
        "intermediate_size": 128,
        "num_hidden_layers": 2,
        "num_attention_heads": 2,
        "image_size": 64,
        "patch_size": 16,
    },
    "text": {
        "vocab_size": 512,
        "hidden_size": 128,
        "intermediate_size": 256,
        "num_hidden_layers": 2,
        "num_attention_heads": 4,
        "num_key_value_heads": 4,
        "max_position_embeddings": 512,
    },
    "image_token_index": 500,
    "image_seq_length": 16,
}


def build(shape: dict[str, Any], device: Any, dtype: Any, load_in_4bit: bool) -> Any:
    import torch
    from transformers import CLIPVisionConfig, LlamaConfig, LlavaConfig
    from transformers import LlavaForConditionalGeneration as Llava

    config = LlavaConfig(
        vision_config=CLIPVisionConfig(**shape["vision"]),
        text_config=LlamaConfig(**shape["text"], pad_token_id=0),
        image_token_index=shape["image_token_index"],
        image_seq_length=shape["image_seq_length"],
        vision_feature_layer=-2,
        vision_feature_select_strategy="default",
    )
    previous = torch.get_default_dtype()
    torch.set_default_dtype(dtype)
    try:
        with torch.device(device):  # random weights made on the GPU, in bf16: seconds, not minutes
            model = Llava(config)
    finally:
        torch.set_default_dtype(previous)
    if load_in_4bit:
        raise SystemExit(
            "--load-in-4bit needs saved weights to quantise; the random-weight "
            "benchmark measures bf16 LoRA (QLoRA: use `alignbot train` on a real "
            "model folder)"
        )
    return model


def batch(
    shape: dict[str, Any], size: int, answer_tokens: int, device: Any, dtype: Any
) -> dict[str, Any]:
    """Prompt (image tokens + ~40 text tokens) then the answer; labels on the answer only."""
    import torch

    vocab, image_id = shape["text"]["vocab_size"], shape["image_token_index"]
    text = torch.randint(3, min(image_id, vocab) - 1, (size, 40 + answer_tokens), device=device)
    images = torch.full((size, shape["image_seq_length"]), image_id, device=device)
    ids = torch.cat([text[:, :4], images, text[:, 4:]], dim=1)
    labels = ids.clone()
    labels[:, : ids.shape[1] - answer_tokens] = -100
    side = shape["vision"]["image_size"]
    pixels = torch.randn(size, 3, side, side, device=device, dtype=dtype)
    return {
        "input_ids": ids,
        "attention_mask": torch.ones_like(ids),
        "labels": labels,
        "pixel_values": pixels,
    }


def run(args: argparse.Namespace) -> dict[str, Any]:
    import torch
    from peft import LoraConfig, get_peft_model

    from alignbot.training.schedule import LM_TARGETS

    cuda = torch.cuda.is_available()
    device = torch.device("cuda" if cuda else "cpu")
    dtype = torch.bfloat16 if cuda else torch.float32
    shape = SMALL if args.shape == "small" else LLAVA_7B
    started = time.perf_counter()
    model = build(shape, device, dtype, args.load_in_4bit)
    if args.gradient_checkpointing:
        model.gradient_checkpointing_enable()
        model.enable_input_require_grads()
    lora = LoraConfig(
        r=args.lora_r,
        lora_alpha=2 * args.lora_r,
        lora_dropout=0.05,
        target_modules=LM_TARGETS,
        task_type="CAUSAL_LM",
    )
    model = get_peft_model(model, lora)
    trainable, total = model.get_nb_trainable_parameters()
    build_s = time.perf_counter() - started
    optimizer = torch.optim.AdamW([p for p in model.parameters() if p.requires_grad], lr=2e-5)
    data = batch(shape, args.batch_size, args.answer_tokens, device, dtype)
    model.train()
    timings = []
    for step in range(args.warmup + args.steps):
        if cuda:
            torch.cuda.synchronize()
        tick = time.perf_counter()
        with torch.autocast(device.type, dtype=dtype, enabled=cuda):
            loss = model(**data).loss
        loss.backward()
        optimizer.step()
        optimizer.zero_grad(set_to_none=True)
        if cuda:
            torch.cuda.synchronize()
        if step >= args.warmup:
            timings.append(time.perf_counter() - tick)
    seconds = sum(timings)
    samples = args.batch_size * len(timings)
    return {
        "device": torch.cuda.get_device_name(0) if cuda else "cpu",
        "shape": args.shape,
        "dtype": str(dtype).replace("torch.", ""),
        "parameters": total,
        "trainable": trainable,
        "build_s": round(build_s, 1),
        "batch_size": args.batch_size,
        "sequence": int(data["input_ids"].shape[1]),
        "steps": len(timings),
        "step_s": round(seconds / max(len(timings), 1), 4),
        "samples_per_s": round(samples / seconds, 2),
        "tokens_per_s": round(samples * int(data["input_ids"].shape[1]) / seconds, 1),
        "peak_memory_gib": round(torch.cuda.max_memory_allocated() / 2**30, 2) if cuda else None,
        "final_loss": round(float(loss.item()), 4),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shape", choices=["7b", "small"], default="7b")
    parser.add_argument("--steps", type=int, default=30)
    parser.add_argument("--warmup", type=int, default=3)
    parser.add_argument("--batch-size", type=int, default=4)
    parser.add_argument("--answer-tokens", type=int, default=64)
    parser.add_argument("--lora-r", type=int, default=8)
    parser.add_argument("--gradient-checkpointing", action="store_true")
    parser.add_argument("--load-in-4bit", action="store_true")
    args = parser.parse_args()
    try:
        import torch
    except ImportError:
        sys.exit("gpu_lora_throughput: torch is not installed (pip install -e '.[llava]')")
    if args.shape == "7b" and not torch.cuda.is_available():
        sys.stderr.write(
            "gpu_lora_throughput: no CUDA GPU here; this benchmark needs one "
            "(about 20 GiB free for the 7B shape). Use --shape small to check "
            "the script on a CPU.\n"
        )
        sys.exit(2)
    print(json.dumps(run(args), indent=2))


if __name__ == "__main__":
    main()
