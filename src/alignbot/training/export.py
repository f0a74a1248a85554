"""Dataset files: flat rows, LLaVA conversations, ShareGPT for LLaMA-Factory, HF ``datasets``.

Image paths are relative to the dataset folder everywhere, which is also LLaMA-Factory's
``dataset_dir`` (and media folder): point ``--dataset_dir`` at it and name a ``dataset_info``
entry (``alignbot_cues_train`` ...).
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from alignbot.errors import InputError
from alignbot.training.conversation import IMAGE_TOKEN
from alignbot.training.samples import PHASES, SPLITS, Phase, Sample, rows_file, write_rows

if TYPE_CHECKING:
    from datasets import DatasetDict

DATASET_INFO = "dataset_info.json"


def llava_record(row: Sample) -> dict[str, Any]:
    """LLaVA's training format: ``image`` and human/gpt ``conversations``."""
    return {
        "id": row.id,
        "image": row.image,
        "conversations": [
            {"from": "human", "value": f"{IMAGE_TOKEN}\n{row.prompt}"},
            {"from": "gpt", "value": row.answer},
        ],
    }


def sharegpt_record(row: Sample) -> dict[str, Any]:
    """LLaMA-Factory's ShareGPT (OpenAI-style messages) with one image per conversation."""
    return {
        "messages": [
            {"role": "user", "content": f"{IMAGE_TOKEN}{row.prompt}"},
            {"role": "assistant", "content": row.answer},
        ],
        "images": [row.image],
    }


def _info_entry(file_name: str) -> dict[str, Any]:
    return {
        "file_name": file_name,
        "formatting": "sharegpt",
        "columns": {"messages": "messages", "images": "images"},
        "tags": {
            "role_tag": "role",
            "content_tag": "content",
            "user_tag": "user",
            "assistant_tag": "assistant",
        },
    }


def _dump(path: Path, records: list[dict[str, Any]]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(records, ensure_ascii=False, indent=1), encoding="utf-8")


def export_all(out: Path, rows: Sequence[Sample]) -> dict[str, int]:
    """Write every format; the row count of each (phase, split)."""
    counts: dict[str, int] = {}
    info: dict[str, Any] = {}
    for phase in PHASES:
        for split in SPLITS:
            part = [r for r in rows if r.phase == phase and r.split == split]
            name = f"{phase}_{split}"
            counts[name] = write_rows(rows_file(out, phase, split), part)
            _dump(out / "llava" / f"{name}.json", [llava_record(r) for r in part])
            _dump(out / "sharegpt" / f"{name}.json", [sharegpt_record(r) for r in part])
            info[f"alignbot_{name}"] = _info_entry(f"sharegpt/{name}.json")
    (out / DATASET_INFO).write_text(json.dumps(info, indent=2), encoding="utf-8")
    return counts


def hf_dataset(root: str | Path, phase: Phase = "cues", *, images: bool = False) -> DatasetDict:
    """The (train, validation) rows of one phase as a Hugging Face ``DatasetDict``.

    ``image`` holds absolute paths; ``images=True`` casts it to ``datasets.Image`` (decoded).
    """
    from datasets import Dataset, DatasetDict, Image

    root = Path(root)
    if not (root / DATASET_INFO).exists():
        raise InputError(f"{root} is not a dataset folder: run `alignbot dataset build --out DIR`")
    parts = {}
    for split in SPLITS:
        path = rows_file(root, phase, split)
        records = [json.loads(line) for line in path.read_text("utf-8").splitlines() if line]
        for record in records:
            record["image"] = str(root / record["image"])
        part = (
            Dataset.from_list(records)
            if records
            else Dataset.from_dict({key: [] for key in Sample.model_fields})
        )
        parts[split] = part.cast_column("image", Image()) if images else part
    return DatasetDict(parts)
