"""Self-consistency voting: discretise the samples of a scenario and take the majority.

Tie rule (deterministic, stated once): values are binned to multiples of ``resolution``
[m/s^2] (half-way values go up). The bin with most samples wins. Among bins with the same
count, the one whose centre is closest to the median of the scenario's valid samples wins;
if still tied, the one of smaller magnitude; if still tied (e.g. +0.5 and -0.5 around a median
of 0), the lower one (the more cautious choice). The voted value is the winning bin's centre.

``agreement`` is the share of a scenario's valid samples in the winning bin. A sample is a
*hallucination* when it lies more than ``HALLUCINATION_THRESHOLD`` [m/s^2] from its
scenario's vote.
"""
from __future__ import annotations

import hashlib
import logging
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

log = logging.getLogger(__name__)

DEFAULT_RESOLUTION = 0.1
"""Vote bin width [m/s^2]."""
HALLUCINATION_THRESHOLD = 1.0
"""A sample further than this from its scenario's vote counts as a hallucination [m/s^2]."""
SCENARIO_COLUMNS = ("v", "s", "dv", "v_leader")
VOTE_COLUMNS = ("sid", "v", "s", "dv", "v_leader", "vacc", "n_samples", "n_valid",
                "agreement", "n_tied")
"""Columns of :func:`majority_vote`'s table (``style`` is added when the samples have it)."""


def discretise(values: np.ndarray, resolution: float = DEFAULT_RESOLUTION) -> np.ndarray:
    """Bin index of each value: ``floor(value / resolution + 0.5)`` (NaN stays NaN)."""
    if not resolution > 0:
        raise ValueError(f"resolution must be > 0, got {resolution}")
    q = np.round(np.asarray(values, dtype=float) / resolution, 9)
    return np.floor(q + 0.5)


def _check_single_style(samples: pd.DataFrame) -> str | None:
    if "style" not in samples.columns:
        return None
    styles = sorted(samples["style"].dropna().unique().tolist())
    if len(styles) > 1:
        raise ValueError(f"samples mix driver styles {styles}: vote each style separately")
    return styles[0] if styles else None


def majority_vote(samples: pd.DataFrame, resolution: float = DEFAULT_RESOLUTION,
                  keep_empty: bool = False) -> pd.DataFrame:
    """Vote per scenario (``sid``) over the samples' ``vacc`` [m/s^2] (NaN = invalid).

    Returns one row per scenario with columns :data:`VOTE_COLUMNS` (``vacc`` is the voted
    value, ``n_tied`` the number of bins that shared the top count). Scenarios without a
    valid sample are dropped (and logged) unless ``keep_empty`` (then ``vacc`` is NaN).
    """
    missing = {"sid", "vacc"} - set(samples.columns)
    if missing:
        raise ValueError(f"samples lack columns {sorted(missing)}")
    style = _check_single_style(samples)
    scen_cols = [c for c in SCENARIO_COLUMNS if c in samples.columns]
    scen = samples.groupby("sid", sort=True)[scen_cols].first()
    n_samples = samples.groupby("sid", sort=True).size().rename("n_samples")

    valid = samples.loc[samples["vacc"].notna(), ["sid", "vacc"]].copy()
    valid["bin"] = discretise(valid["vacc"].to_numpy(), resolution).astype(np.int64)
    median = valid.groupby("sid")["vacc"].median().rename("median")
    n_valid = valid.groupby("sid").size().rename("n_valid")
    counts = valid.groupby(["sid", "bin"]).size().rename("count").reset_index()
    counts = counts.join(median, on="sid")
    counts["dist"] = np.round(np.abs(counts["bin"] * resolution - counts["median"]), 9)
    counts["mag"] = counts["bin"].abs()
    top = counts.groupby("sid")["count"].transform("max")
    n_tied = (counts["count"] == top).groupby(counts["sid"]).sum().rename("n_tied")
    ordered = counts.sort_values(["sid", "count", "dist", "mag", "bin"],
                                 ascending=[True, False, True, True, True], kind="mergesort")
    win = ordered.drop_duplicates("sid", keep="first").set_index("sid")

    out = scen.join(n_samples)
    out["vacc"] = np.round(win["bin"] * resolution, 10).reindex(out.index)
    out = out.join(n_valid)
    out["n_valid"] = out["n_valid"].fillna(0).astype(int)
    out["agreement"] = (win["count"] / n_valid).reindex(out.index)
    out["n_tied"] = n_tied.reindex(out.index).fillna(0).astype(int)
    out = out.reset_index()
    n_empty = int((out["n_valid"] == 0).sum())
    if n_empty and not keep_empty:
        log.info("dropped %d scenario(s) without a valid sample", n_empty)
        out = out[out["n_valid"] > 0].reset_index(drop=True)
    cols = [c for c in VOTE_COLUMNS if c in out.columns]
    out = out[cols]
    if style is not None:
        out.insert(1, "style", style)
    out.attrs["resolution"] = resolution
    return out


@dataclass
class VoteStats:
    """Agreement and hallucination figures of a voted label set."""

    n_scenarios: int
    n_voted: int
    n_samples: int
    n_valid: int
    mean_agreement: float
    unanimous_share: float
    """Share of voted scenarios whose valid samples all fell in the winning bin."""
    agreement_distribution: dict[str, int] = field(default_factory=dict)
    """Scenario counts by winning-bin size ``"k/n"`` (k samples of n valid in the winner)."""
    n_ties: int = 0
    """Voted scenarios where more than one bin shared the top count (tie rule used)."""
    n_hallucinations: int = 0
    hallucination_rate: float = 0.0
    """Hallucinations per valid sample."""
    hallucination_threshold: float = HALLUCINATION_THRESHOLD

    def to_dict(self) -> dict[str, object]:
        return asdict(self)


def vote_stats(samples: pd.DataFrame, votes: pd.DataFrame,
               threshold: float = HALLUCINATION_THRESHOLD) -> VoteStats:
    """Agreement and hallucination counts of ``votes`` (from :func:`majority_vote`)."""
    voted = votes[votes["vacc"].notna()]
    merged = samples[["sid", "vacc"]].merge(voted[["sid", "vacc"]], on="sid",
                                            suffixes=("", "_vote"))
    merged = merged[merged["vacc"].notna()]
    halluc = int((np.abs(merged["vacc"] - merged["vacc_vote"]) > threshold + 1e-9).sum())
    wins = np.round(voted["agreement"] * voted["n_valid"]).astype(int)
    keys = wins.astype(str) + "/" + voted["n_valid"].astype(str)
    dist = {k: int(v) for k, v in keys.value_counts().sort_index().items()}
    n_valid = int(samples["vacc"].notna().sum())
    return VoteStats(
        n_scenarios=int(samples["sid"].nunique()),
        n_voted=int(len(voted)),
        n_samples=int(len(samples)),
        n_valid=n_valid,
        mean_agreement=float(voted["agreement"].mean()) if len(voted) else float("nan"),
        unanimous_share=float((voted["agreement"] >= 1.0 - 1e-12).mean()) if len(voted)
        else float("nan"),
        agreement_distribution=dist,
        n_ties=int((voted["n_tied"] > 1).sum()) if "n_tied" in voted else 0,
        n_hallucinations=halluc,
        hallucination_rate=halluc / len(merged) if len(merged) else float("nan"),
        hallucination_threshold=threshold,
    )


_HASH_COLUMNS = ("style", "sid", "sample", "v", "s", "dv", "v_leader", "vacc")


def label_set_hash(path_or_df: str | Path | pd.DataFrame, length: int = 16) -> str:
    """Short sha256 hex of a label set's parsed content.

    A path is read with :func:`kidl_train.recorded.load_labels` (recorded set or live cache);
    a DataFrame may be a samples table or a voted table. The hash covers the columns of
    ``style, sid, sample, v, s, dv, v_leader, vacc`` that are present, rows sorted by
    (sid, sample), floats written with 6 significant decimals, so the same labels hash the
    same whether they came from a cache or a recorded file.
    """
    if isinstance(path_or_df, pd.DataFrame):
        df = path_or_df
    else:
        from kidl_train.recorded import load_labels  # local: recorded imports this module

        df = load_labels(path_or_df)
    cols = [c for c in _HASH_COLUMNS if c in df.columns]
    if "sid" not in cols:
        raise ValueError("label set has no 'sid' column")
    order = [c for c in ("sid", "sample") if c in cols]
    d = df[cols].sort_values(order, kind="mergesort")
    h = hashlib.sha256(("|".join(cols) + "\n").encode())
    parts = []
    for c in cols:
        s = d[c]
        if pd.api.types.is_float_dtype(s):
            parts.append(s.map(lambda x: "nan" if pd.isna(x) else f"{x + 0.0:.6f}").to_numpy())
        else:
            parts.append(s.astype(str).to_numpy())
    for row in zip(*parts):
        h.update(("|".join(row) + "\n").encode())
    return h.hexdigest()[:length]
