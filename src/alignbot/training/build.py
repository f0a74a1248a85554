"""``alignbot dataset build``: D_s and D_c from the store, split by scenario, exported.

Writes into the output folder: ``images/``, the flat rows ``{grounding,cues}_{train,validation}
.jsonl`` (what the trainer and ``datasets`` read), the LLaVA conversation files under ``llava/``,
the ShareGPT files under ``sharegpt/`` with LLaMA-Factory's ``dataset_info.json``, and
``manifest.json`` (counts and the held-out scenarios).
"""

from __future__ import annotations

import json
import logging
import random
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from alignbot.memory.home import make_private
from alignbot.memory.store import Store
from alignbot.training.bank import ImageBank
from alignbot.training.conversation import cue_prompt
from alignbot.training.dataset_dc import (
    CueGroup,
    answer_text,
    consolidate,
    observed_groups,
    unobserved_groups,
)
from alignbot.training.dataset_ds import grounding_rows
from alignbot.training.export import export_all
from alignbot.training.images import BLANK_KEY, find_renderer
from alignbot.training.observations import Observation, collect_observations
from alignbot.training.samples import PHASES, SPLITS, Sample
from alignbot.training.split import assign, validation_scenarios

log = logging.getLogger(__name__)

MANIFEST = "manifest.json"


@dataclass
class BuildConfig:
    validation_fraction: float = 0.2
    seed: int = 0
    views_per_image: int = 2  # crops and occlusions per observation (needs object boxes)
    think_variants: bool = True  # also ask D_c with the inference-time "think step by step" line
    unrelated_views: int = 2  # extra pictures for cues given without any observation
    render: bool = True  # draw scenes that have no stored image (when the sim renderer exists)


@dataclass
class BuildReport:
    out: Path
    counts: dict[str, int] = field(default_factory=dict)
    scenarios: int = 0
    validation_scenarios: list[str] = field(default_factory=list)
    rendered: int = 0
    groups: int = 0

    def as_json(self) -> dict[str, Any]:
        data = asdict(self)
        data["out"] = str(self.out)
        return data


def _observation_images(
    observations: dict[str, Observation], bank: ImageBank, config: BuildConfig
) -> tuple[dict[str, str], list[Sample]]:
    """Scenario -> picture path, and the D_s rows of every observation that has a picture."""
    pictures: dict[str, str] = {}
    rows: list[Sample] = []
    rng = random.Random(config.seed)
    for key, obs in sorted(observations.items()):
        found = bank.observation(obs) if key != BLANK_KEY else None
        if found is None:
            continue
        pictures[key], drawn = found
        if obs.scene is not None:
            rows += grounding_rows(
                key,
                obs.scene,
                pictures[key],
                bank,
                rng,
                config.views_per_image,
                bank.renderer if drawn else None,
            )
    return pictures, rows


def _cue_rows(
    groups: list[CueGroup], pictures: dict[str, str], bank: ImageBank, config: BuildConfig
) -> list[Sample]:
    rows: list[Sample] = []
    for group in groups:
        if not group.reminders:
            continue
        answer = answer_text(consolidate(group.reminders), group.user)
        scenario = group.scenario if group.scenario in pictures else BLANK_KEY
        views = [(pictures.get(scenario) or bank.blank(), "original")]
        if scenario == BLANK_KEY:  # these cues hold whatever the robot sees
            views += [
                (path, "unrelated") for path in bank.unrelated(config.unrelated_views, config.seed)
            ]
        for think in (False, True) if config.think_variants else (False,):
            prompt = cue_prompt(group.user, group.task, think=think)
            for image, view in views:
                rows.append(
                    Sample(
                        id=f"cues-{len(rows)}",
                        phase="cues",
                        scenario=scenario,
                        image=image,
                        prompt=prompt,
                        answer=answer,
                        kind="cues",
                        view=view + ("+think" * think),
                        user=group.user,
                        task=group.task,
                    )
                )
    return rows


def build_datasets(store: Store, out: Path, config: BuildConfig | None = None) -> BuildReport:
    config = config or BuildConfig()
    out.mkdir(parents=True, exist_ok=True)
    bank = ImageBank(out, find_renderer() if config.render else None)
    observations = collect_observations(store)
    pictures, grounding = _observation_images(observations, bank, config)
    groups = observed_groups(store, observations.values())
    groups += unobserved_groups(store, groups)
    cues = _cue_rows(groups, pictures, bank, config)
    rows = grounding + cues
    held_out = validation_scenarios(
        (r.scenario for r in rows), config.validation_fraction, config.seed
    )
    rows = assign(rows, held_out)
    counts = export_all(out, rows)
    report = BuildReport(
        out=out,
        counts=counts,
        scenarios=len({r.scenario for r in rows}),
        validation_scenarios=sorted(held_out),
        rendered=bank.rendered,
        groups=sum(1 for g in groups if g.reminders),
    )
    manifest = {
        **report.as_json(),
        "config": asdict(config),
        "phases": list(PHASES),
        "splits": list(SPLITS),
    }
    (out / MANIFEST).write_text(json.dumps(manifest, indent=2), encoding="utf-8")
    _keep_private(out)
    log.info("dataset written to %s: %s", out, counts)
    return report


def _keep_private(out: Path) -> None:
    """The dataset holds what members said and their photos: private like the data home
    (folders 0700, files 0600), whatever the umask."""
    make_private(out, 0o700)
    for path in out.rglob("*"):
        make_private(path, 0o700 if path.is_dir() else 0o600)
