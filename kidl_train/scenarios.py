"""Car-following scenarios for the teacher, drawn from truncated normals (paper, Table 1).

A scenario table (:data:`SCENARIO_COLUMNS`) has one row per scenario: ``sid`` (id), ``v``
follower speed [m/s], ``s`` net gap [m], ``dv = v - v_leader`` [m/s], ``v_leader`` [m/s].

Sampling (reproduces the shared label sets' scenarios exactly for their seeds): with a numpy
``Generator(PCG64(seed))``, draw a batch of ``ceil(oversample * n)`` values of v, then of s,
then of dv (``scipy.stats.truncnorm``; for ``distribution="uniform"`` one ``(batch, 3)``
uniform draw over the ranges), round to ``decimals``, drop rows whose leader speed
``v - dv`` is negative, keep the first ``n``; draw further batches if short.
"""
from __future__ import annotations

import logging
import math
import tomllib
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any, Mapping

import numpy as np
import pandas as pd

from kidl_sumo.files import write_json_atomic

log = logging.getLogger(__name__)

SCENARIO_COLUMNS = ("sid", "v", "s", "dv", "v_leader")
DISTRIBUTIONS = ("truncnorm", "uniform")


@dataclass(frozen=True)
class TruncNormal:
    """A normal N(mean, std^2) truncated to [lo, hi] (units of the variable)."""

    mean: float
    std: float
    lo: float
    hi: float

    def __post_init__(self) -> None:
        if not (self.std > 0 and self.lo < self.hi and all(
                math.isfinite(x) for x in (self.mean, self.std, self.lo, self.hi))):
            raise ValueError(f"bad truncated normal {self}: need std > 0 and lo < hi")

    def sample(self, size: int, rng: np.random.Generator) -> np.ndarray:
        from scipy.stats import truncnorm  # local: scipy.stats costs ~1 s to import

        a, b = (self.lo - self.mean) / self.std, (self.hi - self.mean) / self.std
        return truncnorm.rvs(a, b, loc=self.mean, scale=self.std, size=size, random_state=rng)


@dataclass(frozen=True)
class ScenarioConfig:
    """How scenarios are drawn; defaults are the paper's and the shared v1 label set's."""

    n: int = 2000
    seed: int = 20261213
    distribution: str = "truncnorm"
    v: TruncNormal = field(default_factory=lambda: TruncNormal(15.0, 15.0, 0.0, 40.0))  # [m/s]
    s: TruncNormal = field(default_factory=lambda: TruncNormal(15.0, 15.0, 0.1, 100.0))  # [m]
    dv: TruncNormal = field(default_factory=lambda: TruncNormal(0.0, 2.0, -5.0, 5.0))  # [m/s]
    decimals: int = 2
    """Values are rounded to this many decimals (the user message shows them)."""
    sid_start: int = 0
    oversample: float = 1.5
    """Batch size factor over ``n`` (part of the reproducible stream; keep 1.5)."""

    def __post_init__(self) -> None:
        if self.n < 1:
            raise ValueError(f"n must be >= 1, got {self.n}")
        if self.distribution not in DISTRIBUTIONS:
            raise ValueError(f"distribution must be one of {DISTRIBUTIONS}, "
                             f"got {self.distribution!r}")
        if self.oversample < 1.0:
            raise ValueError("oversample must be >= 1")

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "ScenarioConfig":
        """From a plain mapping; ``v``/``s``/``dv`` as ``{mean, std, lo, hi}`` tables."""
        known = {f.name for f in fields(cls)}
        unknown = set(d) - known
        if unknown:
            raise ValueError(f"unknown scenario config keys: {sorted(unknown)}")
        kw: dict[str, Any] = {}
        for k, val in d.items():
            if k in ("v", "s", "dv"):
                kw[k] = val if isinstance(val, TruncNormal) else TruncNormal(
                    **{n: float(x) for n, x in dict(val).items()})
            else:
                kw[k] = val
        return cls(**kw)

    @classmethod
    def from_toml(cls, path: str | Path) -> "ScenarioConfig":
        """From a TOML file (top level or a ``[scenarios]`` table)."""
        with open(path, "rb") as fh:
            d = tomllib.load(fh)
        return cls.from_dict(d.get("scenarios", d))

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def sample_scenarios(cfg: ScenarioConfig | None = None) -> pd.DataFrame:
    """Draw ``cfg.n`` scenarios (columns :data:`SCENARIO_COLUMNS`); seeded by ``cfg.seed``."""
    cfg = cfg or ScenarioConfig()
    rng = np.random.default_rng(cfg.seed)
    batch = int(math.ceil(cfg.oversample * cfg.n))
    kept: list[np.ndarray] = []
    n_kept = 0
    n_drawn = 0
    while n_kept < cfg.n:
        if cfg.distribution == "truncnorm":
            x = np.column_stack([cfg.v.sample(batch, rng), cfg.s.sample(batch, rng),
                                 cfg.dv.sample(batch, rng)])
        else:
            lo = [cfg.v.lo, cfg.s.lo, cfg.dv.lo]
            hi = [cfg.v.hi, cfg.s.hi, cfg.dv.hi]
            x = rng.uniform(lo, hi, size=(batch, 3))
        x = np.round(x, cfg.decimals)
        n_drawn += batch
        ok = x[:, 0] - x[:, 2] >= 0.0
        kept.append(x[ok])
        n_kept += int(ok.sum())
    x = np.concatenate(kept)[: cfg.n]
    log.debug("drew %d candidate scenarios, kept %d", n_drawn, cfg.n)
    df = pd.DataFrame({
        "sid": np.arange(cfg.sid_start, cfg.sid_start + cfg.n, dtype=np.int64),
        "v": x[:, 0] + 0.0, "s": x[:, 1] + 0.0, "dv": x[:, 2] + 0.0,
        "v_leader": np.round(x[:, 0] - x[:, 2], cfg.decimals) + 0.0,
    })
    df.attrs["config"] = cfg.to_dict()
    return df


def write_scenarios(df: pd.DataFrame, path: str | Path,
                    cfg: ScenarioConfig | None = None) -> Path:
    """Write a scenario table as ``.csv`` or ``.parquet`` (by suffix), plus ``<path>.json``
    holding the sampling config (seed included)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix == ".parquet":
        df.to_parquet(path, index=False)
    elif path.suffix == ".csv":
        df.to_csv(path, index=False)
    else:
        raise ValueError(f"{path}: scenario file must end in .csv or .parquet")
    meta = cfg.to_dict() if cfg is not None else df.attrs.get("config")
    if meta is not None:
        write_json_atomic(Path(str(path) + ".json"), {"config": meta, "n": len(df)}, indent=2)
    return path


def read_scenarios(path: str | Path) -> pd.DataFrame:
    """Read and check a scenario table (``.csv`` or ``.parquet``).

    ``v_leader`` is derived from ``v - dv`` when absent; duplicate ``sid``, missing columns,
    non-finite values, negative speeds, non-positive gaps or ``dv != v - v_leader`` (beyond
    0.011 m/s) are refused with a ValueError naming the problem.
    """
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"{path}: no such scenario file")
    if path.suffix == ".parquet":
        df = pd.read_parquet(path)
    elif path.suffix == ".csv":
        df = pd.read_csv(path)
    else:
        raise ValueError(f"{path}: scenario file must end in .csv or .parquet")
    if "v_leader" not in df.columns and {"v", "dv"} <= set(df.columns):
        df["v_leader"] = df["v"] - df["dv"]
    missing = [c for c in SCENARIO_COLUMNS if c not in df.columns]
    if missing:
        raise ValueError(f"{path}: scenario table lacks columns {missing}")
    df = df[list(SCENARIO_COLUMNS)].copy()
    try:
        df["sid"] = df["sid"].astype(np.int64)
        for c in ("v", "s", "dv", "v_leader"):
            df[c] = df[c].astype(float)
    except (ValueError, TypeError) as exc:
        raise ValueError(f"{path}: non-numeric scenario values ({exc})") from exc
    vals = df[["v", "s", "dv", "v_leader"]].to_numpy()
    if not np.isfinite(vals).all():
        raise ValueError(f"{path}: non-finite scenario values")
    if df["sid"].duplicated().any():
        raise ValueError(f"{path}: duplicate sid {int(df['sid'][df['sid'].duplicated()].iloc[0])}")
    if (df["v"] < 0).any() or (df["v_leader"] < 0).any():
        raise ValueError(f"{path}: negative speed in scenario table")
    if (df["s"] <= 0).any():
        raise ValueError(f"{path}: gap s must be > 0 m")
    if (np.abs(df["v"] - df["v_leader"] - df["dv"]) > 0.011).any():
        raise ValueError(f"{path}: dv must equal v - v_leader")
    return df
