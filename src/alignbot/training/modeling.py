"""Loading a LLaVA-architecture base model, wrapping it with LoRA, and reloading adapters.

A real base (llava-hf/llava-1.5-7b-hf downloaded by the user) loads from its folder with
``AutoModelForImageTextToText`` and ``AutoProcessor``; ``tiny`` is built by ``tiny.py`` and
saved beside the adapter (``ADAPTER/base``), since its random weights exist nowhere else.
"""

from __future__ import annotations

import json
import logging
import re
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from alignbot.errors import BackendError, InputError
from alignbot.training.conversation import chat_template
from alignbot.training.schedule import TrainConfig
from alignbot.training.tiny import TINY, tiny_model, tiny_processor

log = logging.getLogger(__name__)

MANIFEST = "alignbot_adapter.json"
TINY_BASE = "base"


def _check_base(path: str) -> Path:
    folder = Path(path).expanduser()
    if not (folder / "config.json").exists():
        raise InputError(
            f"{path} is not a model folder (no config.json): download llava-hf/llava-1.5-7b-hf "
            "there first, or pass --base-model tiny"
        )
    return folder


def load_processor(folder: Path) -> Any:
    from transformers import AutoProcessor

    processor = AutoProcessor.from_pretrained(folder)
    if getattr(processor, "chat_template", None) is None:
        processor.chat_template = chat_template()
    return processor


def _quantization(config: TrainConfig) -> Any:
    import torch

    if not torch.cuda.is_available():
        raise InputError("--load-in-4bit (QLoRA) needs a CUDA GPU: drop the flag on this machine")
    try:
        import bitsandbytes  # noqa: F401
        from transformers import BitsAndBytesConfig
    except ImportError as exc:
        raise BackendError("--load-in-4bit needs bitsandbytes: pip install bitsandbytes") from exc
    return BitsAndBytesConfig(
        load_in_4bit=True,
        bnb_4bit_quant_type="nf4",
        bnb_4bit_use_double_quant=True,
        bnb_4bit_compute_dtype=torch.bfloat16,
        llm_int8_skip_modules=["vision_tower", "multi_modal_projector", "lm_head"],
    )


def load_model(
    folder: Path, *, dtype: Any = None, quantization: Any = None, device_map: Any = None
) -> Any:
    from transformers import AutoModelForImageTextToText

    options: dict[str, Any] = {}
    if dtype is not None:
        options["dtype"] = dtype
    if quantization is not None:
        options["quantization_config"] = quantization
    if device_map is not None:
        options["device_map"] = device_map
    return AutoModelForImageTextToText.from_pretrained(folder, **options)


def base_for_training(
    config: TrainConfig, texts: Iterable[str], dtype: Any = None, device_map: Any = None
) -> tuple[Any, Any, Path]:
    """(model, processor, base folder); the tiny base is built once and saved to OUT/base."""
    if config.tiny:
        folder = config.out / TINY_BASE
        if not (config.resume and (folder / "config.json").exists()):
            processor = tiny_processor(texts)
            tiny_model(processor, seed=config.seed).save_pretrained(folder)
            processor.save_pretrained(folder)
    else:
        folder = _check_base(config.base_model)
    quantization = _quantization(config) if config.load_in_4bit else None
    model = load_model(folder, dtype=dtype, quantization=quantization, device_map=device_map)
    return model, load_processor(folder), folder


def add_lora(model: Any, config: TrainConfig) -> Any:
    from peft import LoraConfig, get_peft_model, prepare_model_for_kbit_training

    check_module_names(model, config)
    if config.load_in_4bit:
        model = prepare_model_for_kbit_training(model)
    lora = LoraConfig(
        r=config.lora_r,
        lora_alpha=config.lora_alpha,
        lora_dropout=config.lora_dropout,
        target_modules=config.target_modules,
        modules_to_save=config.to_save(),
        task_type="CAUSAL_LM",
    )
    peft_model = get_peft_model(model, lora)
    trainable, total = peft_model.get_nb_trainable_parameters()
    log.info(
        "LoRA: %d of %d parameters trainable (%.2f%%)",
        trainable,
        total,
        100 * trainable / max(total, 1),
    )
    return peft_model


def check_module_names(model: Any, config: TrainConfig) -> None:
    """``--target-modules`` and ``--modules-to-save`` must name modules the model has (matched
    as peft matches them), else one line listing some that exist: an unknown name in
    ``modules_to_save`` would otherwise train nothing, silently."""
    names = [name for name, _ in model.named_modules() if name]

    def has(suffix: str) -> bool:
        return any(name == suffix or name.endswith("." + suffix) for name in names)

    leaves = sorted({name.rsplit(".", 1)[-1] for name in names if not name[-1].isdigit()})
    hint = ", ".join(leaves[:12])
    targets = config.target_modules
    if isinstance(targets, str):
        if not any(re.fullmatch(targets, name) for name in names):
            raise InputError(
                f"--target-modules {targets!r} matches no module of the model (some: {hint})"
            )
    else:
        missing = [t for t in targets if not has(t)]
        if missing:
            raise InputError(
                f"--target-modules: no module named {', '.join(missing)} (some: {hint})"
            )
    missing = [m for m in config.to_save() or [] if not has(m)]
    if missing:
        raise InputError(f"--modules-to-save: no module named {', '.join(missing)} (some: {hint})")


def write_manifest(adapter: Path, data: dict[str, Any]) -> None:
    (adapter / MANIFEST).write_text(json.dumps(data, indent=2, default=str), encoding="utf-8")


def read_manifest(adapter: Path) -> dict[str, Any]:
    path = adapter / MANIFEST
    return json.loads(path.read_text(encoding="utf-8")) if path.exists() else {}


def resolve_base(adapter: Path, base_model: str | None) -> Path:
    """The base an adapter was trained on: the one given, its manifest's, or peft's record."""
    if base_model:
        return _check_base(base_model)
    recorded = read_manifest(adapter).get("base_model")
    if recorded == TINY or (adapter / TINY_BASE / "config.json").exists():
        return adapter / TINY_BASE
    if recorded:
        candidate = Path(recorded)
        return _check_base(str(candidate if candidate.is_absolute() else adapter / candidate))
    config = adapter / "adapter_config.json"
    if config.exists():
        named = json.loads(config.read_text(encoding="utf-8")).get("base_model_name_or_path")
        if named:
            return _check_base(named)
    raise InputError(f"cannot tell which base model {adapter} belongs to: pass base_model")


def load_adapter(
    adapter: Path, base_model: str | None = None, *, dtype: Any = None, device_map: Any = None
) -> tuple[Any, Any]:
    """(model with the adapter, processor) ready for generation."""
    from peft import PeftModel

    if not (adapter / "adapter_config.json").exists():
        raise InputError(
            f"{adapter} holds no PEFT adapter (adapter_config.json): train one with "
            "`alignbot train --data DIR --out ADAPTER`"
        )
    base = resolve_base(adapter, base_model)
    model = PeftModel.from_pretrained(load_model(base, dtype=dtype, device_map=device_map), adapter)
    processor_dir = adapter if (adapter / "processor_config.json").exists() else base
    model.eval()
    return model, load_processor(processor_dir)


def merge_adapter(adapter: Path, out: Path, base_model: str | None = None) -> Path:
    """Fold the LoRA weights into the base and save a plain model folder (with its processor)."""
    model, processor = load_adapter(adapter, base_model)
    merged = model.merge_and_unload()
    merged.save_pretrained(out)
    processor.save_pretrained(out)
    write_manifest(out, {**read_manifest(adapter), "merged_from": str(adapter), "base_model": None})
    return out
