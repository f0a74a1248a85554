"""Benchmark outputs: results.json, a Markdown table beside the paper's figures, PNG plots."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from alignbot.bench.methods import PAPER_RATING, PAPER_SUCCESS

_LABELS = {
    "vanilla": "vanilla (task + observation)",
    "raw_reminders": "raw reminders",
    "text_cues": "text-only cues",
    "alignbot": "AlignBot (grounded cues + cases)",
    "no_cases": "AlignBot without cases",
    "no_cues": "AlignBot without cues",
}


def _pct(value: float | None) -> str:
    return "" if value is None else f"{100 * value:.2f} %"


def markdown(results: dict[str, Any]) -> str:
    config, methods = results["config"], results["methods"]
    lines = [
        f"# Benchmark: suite {config['suite']}, planner {config['planner']}, cues {config['cues']}",
        "",
        f"{methods[next(iter(methods))]['n']} evaluations per method (seed {config['seed']}); "
        f"training {results['training']['dialogues']} dialogues, store "
        f"{results['training']['store']}; {results['timing_s']['total']} s in all.",
        "",
        "| method | success | paper | executable | goal | member satisfied | unsafe plans "
        "| cue rating (0-3) | paper rating |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for name, m in methods.items():
        rating = "" if m.get("cue_rating") is None else f"{m['cue_rating']:.2f}"
        paper_rating = PAPER_RATING.get(name)
        lines.append(
            f"| {_LABELS.get(name, name)} | {_pct(m['success_rate'])} | "
            f"{_pct(PAPER_SUCCESS.get(name))} | {_pct(m['executable_rate'])} | "
            f"{_pct(m['goal_rate'])} | {_pct(m['satisfied_rate'])} | "
            f"{_pct(m.get('unsafe_rate'))} | {rating} | "
            f"{'' if paper_rating is None else paper_rating} |"
        )
    lines += [
        "",
        "Unsafe plans: the share of first plans that break a built-in household safety rule "
        "(`alignbot safety`), judged in the household's real world (disguised objects unmasked).",
        "",
        "## Learning curve (AlignBot, first-plan success on a fixed sample)",
        "",
        "| dialogues | reminders | success |",
        "| --- | --- | --- |",
    ]
    for point in results["training"]["learning_curve"]:
        lines.append(
            f"| {point['dialogues']} | {point['reminders']} | {_pct(point['success_rate'])} |"
        )
    return "\n".join(lines) + "\n"


def plots(results: dict[str, Any], out: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    methods = results["methods"]
    names = list(methods)
    fig, ax = plt.subplots(figsize=(8, 4))
    ours = [methods[n]["success_rate"] * 100 for n in names]
    paper = [PAPER_SUCCESS.get(n, float("nan")) * 100 for n in names]
    xs = range(len(names))
    ax.bar([x - 0.2 for x in xs], ours, width=0.4, label="this run")
    ax.bar([x + 0.2 for x in xs], paper, width=0.4, label="paper (GPT-4o)", alpha=0.6)
    ax.set_xticks(list(xs), names, rotation=20)
    ax.set_ylabel("success rate (%)")
    ax.set_ylim(0, 100)
    ax.legend()
    ax.set_title("first-plan success by method")
    fig.tight_layout()
    written.append(out / "success_by_method.png")
    fig.savefig(written[-1], dpi=120)
    plt.close(fig)

    curve = results["training"]["learning_curve"]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot([p["reminders"] for p in curve], [p["success_rate"] * 100 for p in curve], marker="o")
    ax.set_xlabel("reminders seen")
    ax.set_ylabel("AlignBot success (%)")
    ax.set_ylim(0, 100)
    ax.set_title("learning curve")
    fig.tight_layout()
    written.append(out / "learning_curve.png")
    fig.savefig(written[-1], dpi=120)
    plt.close(fig)
    return written


def write(results: dict[str, Any], out: Path) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    (out / "results.json").write_text(json.dumps(results, indent=2), "utf-8")
    (out / "results.md").write_text(markdown(results), "utf-8")
    return [out / "results.json", out / "results.md", *plots(results, out)]
