"""Label sets as a samples table: the recorded teacher (``data/labels``) and live caches.

Both go through the same parser (:mod:`kidl_train.parsing`), so a recorded label set and a
live teacher run are voted (:mod:`kidl_train.voting`) by the same code.

Samples table (:data:`SAMPLE_COLUMNS`): one row per answer, ``sid``, ``sample``, ``style``,
``v`` [m/s], ``s`` [m], ``dv`` [m/s], ``v_leader`` [m/s], ``vacc`` [m/s^2] (NaN where the
answer was unparseable or the request failed; clipped to [-5, 5]). ``df.attrs`` holds
``parse_stats`` (a dict of :class:`~kidl_train.parsing.ParseStats`), ``source``, ``teacher``,
``prompt_hash``, ``prompt_version`` and ``read`` (corrupt/truncated lines met).
"""
from __future__ import annotations

import logging
from pathlib import Path
from typing import Any, Iterable

import numpy as np
import pandas as pd

from kidl_train.label_cache import STATUS_OK, ReadReport, iter_jsonl, read_cache
from kidl_train.parsing import A_MAX, ParseStats, parse_answers
from kidl_train.paths import labels_dir
from kidl_train.prompt import PROMPT_VERSION, STYLES, get_prompt

log = logging.getLogger(__name__)

SAMPLE_COLUMNS = ("sid", "sample", "style", "v", "s", "dv", "v_leader", "vacc")
RECORDED_TEACHER = "recorded:claude-frontier-2026-12-13"
"""Teacher identity given to the shared recorded label sets."""
DEFAULT_LABEL_FILES = {
    "normal": "llm_labels_v1.jsonl.gz",
    "cautious": "llm_labels_cautious_v1.jsonl.gz",
    "aggressive": "llm_labels_aggressive_v1.jsonl.gz",
    "uniform": "llm_labels_uniform_v1.jsonl.gz",
    "wide": "llm_labels_wide_v1.jsonl.gz",
    "wide_cautious": "llm_labels_wide_cautious_v1.jsonl.gz",
    "wide_aggressive": "llm_labels_wide_aggressive_v1.jsonl.gz",
}
"""File names of the shared label sets inside :func:`shared_labels_dir`."""


def shared_labels_dir() -> Path:
    """The label sets folder: ``data/labels`` of the repository (or ``$KIDL_DATA_DIR/labels``).

    Kept under its old name; see :func:`kidl_train.paths.labels_dir`."""
    return labels_dir()


def default_label_path(name: str = "normal") -> Path:
    """Path of a label set of ``data/labels`` by name (a key of :data:`DEFAULT_LABEL_FILES`)."""
    try:
        return shared_labels_dir() / DEFAULT_LABEL_FILES[name]
    except KeyError as exc:
        raise ValueError(f"unknown label set {name!r}; known: {', '.join(DEFAULT_LABEL_FILES)}") \
            from exc


def _samples_frame(records: list[dict[str, Any]], texts: list[str | None],
                   a_max: float) -> tuple[pd.DataFrame, ParseStats]:
    values, stats = parse_answers(texts, a_max=a_max)
    df = pd.DataFrame({
        "sid": np.array([int(r["sid"]) for r in records], dtype=np.int64),
        "sample": np.array([int(r["sample"]) for r in records], dtype=np.int64),
        "style": [str(r.get("style") or "normal") for r in records],
        **{c: np.array([float(r[c]) for r in records], dtype=float)
           for c in ("v", "s", "dv", "v_leader")},
        "vacc": values,
    }, columns=list(SAMPLE_COLUMNS))
    df = df.sort_values(["sid", "sample"], kind="mergesort").reset_index(drop=True)
    return df, stats


def _check_records(records: Iterable[dict[str, Any]], path: Path) -> None:
    for r in records:
        missing = [c for c in ("sid", "sample", "v", "s", "dv", "v_leader") if c not in r]
        if missing:
            raise ValueError(f"{path}: a record lacks {missing}; not a label file")


def _attach(df: pd.DataFrame, stats: ParseStats, source: Path, teacher: str | None,
            p_hash: str | None, report: ReadReport) -> pd.DataFrame:
    df.attrs.update({
        "parse_stats": stats.to_dict(),
        "source": str(source),
        "teacher": teacher,
        "prompt_hash": p_hash,
        "prompt_version": PROMPT_VERSION if p_hash else None,
        "read": {"n_corrupt": report.n_corrupt, "truncated_last_line": report.truncated_last_line},
    })
    return df


def load_recorded(path: str | Path | None = None, a_max: float = A_MAX) -> pd.DataFrame:
    """Read a recorded label set (``.jsonl[.gz]`` of the shared-labels format) as samples.

    ``path`` None: the shared v1 set (:func:`default_label_path`).

    Parse counts go to ``df.attrs["parse_stats"]`` (see :func:`parse_stats`). If every user
    message equals prompt v1's for the file's style, ``attrs["prompt_hash"]`` is that prompt's
    hash (the recorded labels carry the project's prompt identity); otherwise it is None.
    """
    path = default_label_path("normal") if path is None else Path(path)
    if not path.exists():
        raise FileNotFoundError(f"{path}: no such label file")
    report = ReadReport()
    records = list(iter_jsonl(path, report))
    if not records:
        raise ValueError(f"{path}: no label records (not a .jsonl label file?)")
    _check_records(records, path)
    df, stats = _samples_frame(records, [r.get("content") for r in records], a_max)
    styles = sorted(df["style"].unique().tolist())
    p_hash = None
    if len(styles) == 1 and styles[0] in STYLES:
        prompt = get_prompt(styles[0])
        if all(r.get("user_message") == prompt.user_message(r["v"], r["s"], r["v_leader"])
               for r in records):
            p_hash = prompt.hash
        else:
            log.warning("%s: user messages differ from prompt v1; prompt identity unknown", path)
    return _attach(df, stats, path, RECORDED_TEACHER, p_hash, report)


def load_cache_samples(path: str | Path, model: str | None = None,
                       prompt_hash: str | None = None, a_max: float = A_MAX) -> pd.DataFrame:
    """Read a live teacher cache as samples (same columns and attrs as :func:`load_recorded`).

    Failed requests become rows with NaN ``vacc`` (counted as missing). A cache holding several
    (model, prompt hash) groups needs ``model`` / ``prompt_hash`` to pick one.
    """
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"{path}: no such cache file")
    state = read_cache(path)
    recs = [r for r in state.records.values()
            if (model is None or r.get("model") == model)
            and (prompt_hash is None or r.get("prompt_hash") == prompt_hash)]
    if not recs:
        raise ValueError(f"{path}: no cache records"
                         + (f" for model={model} prompt_hash={prompt_hash}"
                            if model or prompt_hash else ""))
    groups = sorted({(str(r.get("model")), str(r.get("prompt_hash"))) for r in recs})
    if len(groups) > 1:
        raise ValueError(f"{path}: cache mixes teachers/prompts {groups}; pick one "
                         "(--model / --prompt-hash / --style)")
    _check_records(recs, path)
    texts = [r.get("content") if r.get("status") == STATUS_OK else None for r in recs]
    df, stats = _samples_frame(recs, texts, a_max)
    return _attach(df, stats, path, groups[0][0], groups[0][1], state.report)


def is_cache_file(path: str | Path) -> bool:
    """True if the first record of ``path`` looks like a live-cache record (has ``key``)."""
    for rec in iter_jsonl(path):
        return "key" in rec and "prompt_hash" in rec
    return False


def load_labels(path: str | Path, **kwargs: Any) -> pd.DataFrame:
    """Samples table from either a live cache or a recorded label set (detected by content)."""
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"{path}: no such label file")
    if is_cache_file(path):
        return load_cache_samples(path, **kwargs)
    return load_recorded(path, **{k: v for k, v in kwargs.items() if k == "a_max"})


def parse_stats(df: pd.DataFrame) -> ParseStats:
    """The :class:`ParseStats` a samples table was read with."""
    d = dict(df.attrs.get("parse_stats") or {})
    d.pop("parse_rate", None)
    return ParseStats(**{k: int(v) for k, v in d.items()})
