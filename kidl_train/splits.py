"""Seeded train/validation/test splits by pair (60/20/20 by default), written next to results."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from .trajectories import Pair

SPLIT_NAMES = ("train", "val", "test")


@dataclass(frozen=True)
class SplitConfig:
    """Fractions of pairs per split and the seed of the shuffle."""

    train: float = 0.6
    val: float = 0.2
    test: float = 0.2
    seed: int = 0
    by_source: bool = False  # keep all windows of one source trajectory in the same split


def assign_splits(pairs: list[Pair], cfg: SplitConfig = SplitConfig()) -> dict[str, str]:
    """Map ``pair_id -> 'train' | 'val' | 'test'``; the same pairs and seed give the same split.

    Units are shuffled with ``numpy.random.default_rng(seed)`` after sorting their ids, so the
    order the pairs were loaded in does not matter; counts are rounded, test takes the rest.
    """
    total = cfg.train + cfg.val + cfg.test
    if not np.isclose(total, 1.0) or min(cfg.train, cfg.val, cfg.test) < 0:
        raise ValueError(f"split fractions must be >= 0 and sum to 1, got {total}")
    unit_of = {p.pair_id: (p.source_id if cfg.by_source else p.pair_id) for p in pairs}
    units = sorted(set(unit_of.values()))
    rng = np.random.default_rng(cfg.seed)
    perm = [units[i] for i in rng.permutation(len(units))]
    n_tr = int(round(cfg.train * len(units)))
    n_va = int(round(cfg.val * len(units)))
    split_of_unit = {u: ("train" if i < n_tr else "val" if i < n_tr + n_va else "test")
                     for i, u in enumerate(perm)}
    return {pid: split_of_unit[u] for pid, u in unit_of.items()}


def split_pairs(pairs: list[Pair], assignment: dict[str, str]) -> dict[str, list[Pair]]:
    """Group ``pairs`` by their split (every split present, possibly empty)."""
    out: dict[str, list[Pair]] = {name: [] for name in SPLIT_NAMES}
    for p in pairs:
        out[assignment[p.pair_id]].append(p)
    return out


def write_splits(path: str | Path, pairs: list[Pair], assignment: dict[str, str],
                 cfg: SplitConfig) -> Path:
    """Write ``pair_id, dataset, source_id, t0_s, duration_s, split, seed`` as CSV."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    pd.DataFrame({
        "pair_id": [p.pair_id for p in pairs], "dataset": [p.dataset for p in pairs],
        "source_id": [p.source_id for p in pairs], "t0_s": [p.t0 for p in pairs],
        "duration_s": [round(p.duration, 6) for p in pairs],
        "split": [assignment[p.pair_id] for p in pairs], "seed": cfg.seed,
    }).to_csv(path, index=False)
    return path


def read_splits(path: str | Path) -> dict[str, str]:
    """Read a split file written by :func:`write_splits` back into ``pair_id -> split``."""
    df = pd.read_csv(path)
    return dict(zip(df["pair_id"].astype(str), df["split"].astype(str)))
