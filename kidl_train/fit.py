"""Fit the KIDL student variants to LLM labels and export them as contract model files.

Variants (paper, "CFMs for comparison"):

========  =====================================  ==========  ==========
variant   training rows                          C_mon       C_str
========  =====================================  ==========  ==========
basic     every valid sample of a scenario       no          no
random    one random valid sample per scenario   no          no
consist   the majority vote per scenario         no          no
mono      the majority vote                      yes         no
kidl      the majority vote                      yes         yes
========  =====================================  ==========  ==========

A fit takes any number of label sets (``FitConfig.labels`` or ``kidl-train fit --labels A
--labels B``), each with an optional per-sample weight; each set is split 80/10/10 (seeded)
into train/validation/test by scenario before the rows are chosen, so no scenario's samples
leak across splits. The fit's domain (``domain_v/s/dv``) is checked against every set: with
``domain_check = "refuse"`` (default) a set with scenarios outside it is refused with their
count, with ``"drop"`` those scenarios are left out and counted in the card. ``test_*``
metrics are the first set's test scenarios; ``sets`` in the metrics gives each set's own. Validation and test always compare against the
voted labels. Early stopping keeps the state with the lowest validation objective
(validation MSE plus the variant's stability terms on fixed points); the test WMAPE is
``sum |a_hat - a_vote| / sum |a_vote|`` over the test scenarios.
"""
from __future__ import annotations

import copy
import logging
import math
import time
import tomllib
from dataclasses import asdict, dataclass, field, fields, is_dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import torch
from tqdm import tqdm

from kidl_sumo.model import Domain, save_model

from .losses import LossConfig, kidl_loss, string_penalty, uniform_domain_points, wmape
from .stability import StabilityConfig, stability_report, verdict
from .student import StudentConfig, StudentMLP, n_parameters

log = logging.getLogger(__name__)

VARIANTS = ("basic", "random", "consist", "mono", "kidl")
"""Training variants, from the plainest to the full KIDL model."""
_ROWS = {"basic": "all", "random": "one", "consist": "vote", "mono": "vote", "kidl": "vote"}
_USE_MON = {"basic": False, "random": False, "consist": False, "mono": True, "kidl": True}
_USE_STR = {"basic": False, "random": False, "consist": False, "mono": False, "kidl": True}


@dataclass
class TrainConfig:
    """Optimiser and early stopping (full-batch Adam by default)."""

    lr: float = 3e-3  # Adam learning rate
    lr_final_factor: float = 0.1  # cosine decay to lr * this at max_steps
    weight_decay: float = 0.0
    max_steps: int = 2000  # optimiser steps
    batch_size: int = 0  # rows per step; 0 = full batch
    eval_every: int = 25  # steps between validation checks
    patience: int = 16  # validation checks without improvement before stopping
    min_steps: int = 600  # never stop before this many steps
    warmup_steps: int = 800  # MSE-only steps before the stability terms are switched on
    stab_lr_factor: float = 1.0  # learning rate x this once the stability terms are on
    stab_ramp_steps: int = 200  # ramp theta_mon/theta_str linearly from 0 over this many steps
    # (measured: switching them on at full weight throws the fit off, train MSE 0.06 -> 0.7)
    # (measured: switching C_mon/C_str on from the start leaves the fit far from converged)
    threads: int = 1  # torch intra-op threads (2 threads on 2 busy cores measured far slower)


DOMAIN_CHECKS = ("refuse", "drop")
"""What a fit does with label scenarios outside its domain: refuse the set, or leave them out."""


@dataclass
class LabelSet:
    """One label file of a fit and the weight of its training rows in the MSE."""

    file: str  # recorded label set or label cache (.jsonl[.gz]); relative: cwd, else repo root
    weight: float = 1.0  # per-sample weight of this set's rows in the (weighted) MSE [-]

    def __post_init__(self) -> None:
        if not (isinstance(self.weight, (int, float)) and math.isfinite(self.weight)
                and self.weight > 0):
            raise ValueError(f"label set {self.file}: weight {self.weight!r} must be > 0")

    @property
    def name(self) -> str:
        return Path(self.file).name


@dataclass
class FitConfig:
    """Everything one fit needs; loadable from TOML (sections student, loss, train, stability)."""

    variant: str = "kidl"
    seed: int = 0
    split: list[float] = field(default_factory=lambda: [0.8, 0.1, 0.1])  # train/val/test
    vote_resolution: float = 0.1  # majority-vote bin width [m/s^2]
    domain_v: list[float] = field(default_factory=lambda: [0.0, 40.0])  # [m/s]
    domain_s: list[float] = field(default_factory=lambda: [0.1, 100.0])  # [m]
    domain_dv: list[float] = field(default_factory=lambda: [-5.0, 5.0])  # [m/s]
    val_domain_points: int = 4096  # fixed uniform points for the validation C_mon
    labels: list[LabelSet] = field(default_factory=list)  # label sets (CLI --labels overrides)
    domain_check: str = "refuse"  # one of DOMAIN_CHECKS
    student: StudentConfig = field(default_factory=StudentConfig)
    loss: LossConfig = field(default_factory=LossConfig)
    train: TrainConfig = field(default_factory=TrainConfig)
    stability: StabilityConfig = field(default_factory=StabilityConfig)

    def __post_init__(self) -> None:
        if self.variant not in VARIANTS:
            raise ValueError(f"variant {self.variant!r} is not one of {VARIANTS}")
        if len(self.split) != 3 or abs(sum(self.split) - 1.0) > 1e-6 or min(self.split) < 0:
            raise ValueError(f"split {self.split} must be three shares summing to 1")
        if self.domain_check not in DOMAIN_CHECKS:
            raise ValueError(f"domain_check {self.domain_check!r} is not one of {DOMAIN_CHECKS}")
        self.labels = [as_label_set(x) for x in self.labels]
        for name in ("domain_v", "domain_s", "domain_dv"):
            lo_hi = getattr(self, name)
            if len(lo_hi) != 2 or not lo_hi[0] < lo_hi[1]:
                raise ValueError(f"{name} {lo_hi} must be [low, high] with low < high")

    @property
    def domain(self) -> Domain:
        return Domain(v=tuple(self.domain_v), s=tuple(self.domain_s), dv=tuple(self.domain_dv))

    @property
    def use_mon(self) -> bool:
        return _USE_MON[self.variant]

    @property
    def use_str(self) -> bool:
        return _USE_STR[self.variant]

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def as_label_set(item: Any) -> LabelSet:
    """A :class:`LabelSet` from a path, a ``{file, weight}`` table or a LabelSet."""
    if isinstance(item, LabelSet):
        return item
    if isinstance(item, (str, Path)):
        return LabelSet(file=str(item))
    if isinstance(item, dict):
        unknown = set(item) - {"file", "weight"}
        if unknown or "file" not in item:
            raise ValueError(f"a label set needs 'file' (and optionally 'weight'), got "
                             f"{sorted(item)}")
        return LabelSet(file=str(item["file"]), weight=float(item.get("weight", 1.0)))
    raise ValueError(f"a label set is a path or a {{file, weight}} table, not {item!r}")


def _build(cls: type, data: dict[str, Any]) -> Any:
    known = {f.name: f for f in fields(cls)}
    unknown = set(data) - set(known)
    if unknown:
        raise ValueError(f"unknown {cls.__name__} keys: {sorted(unknown)}")
    kwargs: dict[str, Any] = {}
    for k, v in data.items():
        sub = {"student": StudentConfig, "loss": LossConfig, "train": TrainConfig,
               "stability": StabilityConfig}.get(k) if cls is FitConfig else None
        kwargs[k] = _build(sub, v) if sub is not None and isinstance(v, dict) else v
    return cls(**kwargs)


def config_from_dict(data: dict[str, Any], **overrides: Any) -> FitConfig:
    """A :class:`FitConfig` from a nested dict (TOML layout), top-level ``overrides`` applied."""
    data = copy.deepcopy(data)
    data.update({k: v for k, v in overrides.items() if v is not None})
    return _build(FitConfig, data)


def load_config(path: str | Path | None = None, **overrides: Any) -> FitConfig:
    """Read a TOML config (or the defaults when ``path`` is None) and apply ``overrides``."""
    data: dict[str, Any] = {}
    if path is not None:
        with open(path, "rb") as fh:
            data = tomllib.load(fh)
    return config_from_dict(data, **overrides)


# ----------------------------------------------------------------------------- data
@dataclass
class LabelSplit:
    """Rows of one label set, split by scenario. Arrays: x[N, 3] = [v, s, dv], y[N] [m/s^2]."""

    train_x: np.ndarray
    train_y: np.ndarray
    val_x: np.ndarray
    val_y: np.ndarray
    test_x: np.ndarray
    test_y: np.ndarray
    n_scenarios: dict[str, int]
    train_w: np.ndarray | None = None  # per-row weights of the MSE (None: all 1)
    val_w: np.ndarray | None = None
    sets: list[dict[str, Any]] = field(default_factory=list)  # per set: name, weight, counts,
    # and its own test rows (test_x, test_y) for per-set metrics

    def weights(self, part: str) -> np.ndarray:
        """Row weights of ``part`` ('train' or 'val'), ones where none were given."""
        w = getattr(self, f"{part}_w")
        n = len(getattr(self, f"{part}_y"))
        return np.ones(n) if w is None else np.asarray(w, dtype=np.float64)


def split_scenarios(sids: np.ndarray, shares: list[float], seed: int
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Seeded permutation of the unique scenario ids cut into train/val/test."""
    uniq = np.unique(sids)
    perm = np.random.default_rng(seed).permutation(uniq)
    n = len(perm)
    n_tr = int(round(shares[0] * n))
    n_va = int(round(shares[1] * n))
    return perm[:n_tr], perm[n_tr:n_tr + n_va], perm[n_tr + n_va:]


def vote(samples: pd.DataFrame, resolution: float) -> pd.DataFrame:
    """Majority vote per scenario (``kidl_train.voting.majority_vote``)."""
    from .voting import majority_vote

    return majority_vote(samples, resolution=resolution)


def prepare_split(samples: pd.DataFrame, variant: str, seed: int, shares: list[float],
                  resolution: float, votes: pd.DataFrame | None = None) -> LabelSplit:
    """Training rows for ``variant``; validation and test rows are the votes."""
    valid = samples[samples["vacc"].notna()]
    votes = vote(samples, resolution) if votes is None else votes
    votes = votes[votes["vacc"].notna()]
    tr, va, te = split_scenarios(votes["sid"].to_numpy(), shares, seed)
    cols = ["v", "s", "dv"]
    mode = _ROWS[variant]
    if mode == "vote":
        rows = votes[votes["sid"].isin(tr)]
    elif mode == "all":
        rows = valid[valid["sid"].isin(tr)]
    else:
        pool = valid[valid["sid"].isin(tr)]
        rng = np.random.default_rng(seed + 1)
        pick = pool.groupby("sid").indices
        idx = [ix[rng.integers(len(ix))] for _, ix in sorted(pick.items())]
        rows = pool.iloc[idx]
    vsel = votes[votes["sid"].isin(va)]
    tsel = votes[votes["sid"].isin(te)]
    f64 = np.float64
    return LabelSplit(
        train_x=rows[cols].to_numpy(f64), train_y=rows["vacc"].to_numpy(f64),
        val_x=vsel[cols].to_numpy(f64), val_y=vsel["vacc"].to_numpy(f64),
        test_x=tsel[cols].to_numpy(f64), test_y=tsel["vacc"].to_numpy(f64),
        n_scenarios={"train": len(tr), "val": len(va), "test": len(te),
                     "train_rows": int(len(rows))},
    )


# ----------------------------------------------------------------------------- training
@dataclass
class FitResult:
    """A trained student with its metrics, stability report and the settings used."""

    model: StudentMLP
    config: FitConfig
    metrics: dict[str, Any]
    stability: dict[str, Any]
    history: list[dict[str, float]] = field(default_factory=list)


def _tensor(a: np.ndarray) -> torch.Tensor:
    return torch.tensor(np.asarray(a, dtype=np.float32))


def _lr_at(step: int, cfg: TrainConfig) -> float:
    frac = min(1.0, step / max(1, cfg.max_steps))
    lo = cfg.lr * cfg.lr_final_factor
    return lo + 0.5 * (cfg.lr - lo) * (1.0 + math.cos(math.pi * frac))


def _metrics(model: StudentMLP, x: np.ndarray, y: np.ndarray, prefix: str) -> dict[str, float]:
    if len(x) == 0:
        return {}
    with torch.no_grad():
        pred = model(_tensor(x))
    yt = _tensor(y)
    return {f"{prefix}_mse": float(torch.mean((pred - yt) ** 2)),
            f"{prefix}_wmape": wmape(pred, yt),
            f"{prefix}_mae": float(torch.mean((pred - yt).abs()))}


def train_student(data: LabelSplit, config: FitConfig, progress: bool = False,
                  extra_test: LabelSplit | None = None) -> FitResult:
    """Train one student on ``data`` with ``config`` and return it with its metrics."""
    t0 = time.perf_counter()
    torch.set_num_threads(max(1, config.train.threads))
    torch.manual_seed(config.seed)
    gen = torch.Generator().manual_seed(config.seed)
    domain = config.domain
    lcfg, tcfg = config.loss, config.train
    use_mon, use_str = config.use_mon, config.use_str

    x_tr, y_tr = _tensor(data.train_x), _tensor(data.train_y)
    x_va, y_va = _tensor(data.val_x), _tensor(data.val_y)
    w_tr, w_va = _tensor(data.weights("train")), _tensor(data.weights("val"))
    if bool((w_tr == w_tr[0]).all()) and bool((w_va == w_va[0]).all()):
        w_tr = w_va = None  # all equal: the plain mean (bit-identical to an unweighted fit)
    model = StudentMLP(config.student)
    model.set_normalisation(x_tr, y_tr)
    opt = torch.optim.Adam(model.parameters(), lr=tcfg.lr, weight_decay=tcfg.weight_decay)
    val_pts = uniform_domain_points(domain, config.val_domain_points,
                                    torch.Generator().manual_seed(config.seed + 7),
                                    boundary_share=lcfg.mon_boundary_share)

    def val_objective() -> dict[str, float]:
        total, parts = kidl_loss(model, x_va, y_va, lcfg, domain, use_mon, False,
                                 domain_points=val_pts, weight=w_va)
        obj = float(total.detach())
        if use_str:
            c_str, mmin = string_penalty(model, domain, lcfg, jitter=False, create_graph=False)
            obj += lcfg.theta_str * float(c_str)
            parts["c_str"] = float(c_str)
            parts["min_margin"] = float(mmin)
        parts["objective"] = obj
        return parts

    best_obj, best_state, best_step, bad = math.inf, copy.deepcopy(model.state_dict()), 0, 0
    history: list[dict[str, float]] = []
    n = x_tr.shape[0]
    bs = n if tcfg.batch_size <= 0 else min(tcfg.batch_size, n)
    bar = tqdm(range(1, tcfg.max_steps + 1), desc=f"fit {config.variant}", disable=not progress,
               leave=False, dynamic_ncols=True)
    step = 0
    for step in bar:
        lr_now = _lr_at(step, tcfg) * (tcfg.stab_lr_factor if step > tcfg.warmup_steps
                                       and (use_mon or use_str) else 1.0)
        for g in opt.param_groups:
            g["lr"] = lr_now
        if bs < n:
            idx = torch.randint(0, n, (bs,), generator=gen)
            xb, yb = x_tr[idx], y_tr[idx]
            wb = None if w_tr is None else w_tr[idx]
        else:
            xb, yb, wb = x_tr, y_tr, w_tr
        warm = step <= tcfg.warmup_steps
        ramp = 1.0 if tcfg.stab_ramp_steps <= 0 else min(
            1.0, (step - tcfg.warmup_steps) / tcfg.stab_ramp_steps)
        loss, parts = kidl_loss(model, xb, yb, lcfg, domain, use_mon and not warm,
                                use_str and not warm, generator=gen, ramp=ramp, weight=wb)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
        if step == tcfg.warmup_steps and (use_mon or use_str):
            best_obj, bad = math.inf, 0  # the objective changes: restart early stopping
            # fresh Adam moments: the MSE-sized second moments would turn the first large
            # C_mon gradients into huge steps (measured: train MSE 0.03 -> 0.66 at switch-on)
            opt = torch.optim.Adam(model.parameters(), lr=_lr_at(step, tcfg),
                                   weight_decay=tcfg.weight_decay)
        if step % tcfg.eval_every == 0 or step == tcfg.max_steps:
            vparts = val_objective()
            rec = {"step": step, "loss": float(loss.detach()),
                   **{f"train_{k}": v for k, v in parts.items()},
                   **{f"val_{k}": v for k, v in vparts.items()}}
            history.append(rec)
            if vparts["objective"] < best_obj - 1e-7:
                best_obj, best_step, bad = vparts["objective"], step, 0
                best_state = copy.deepcopy(model.state_dict())
            else:
                bad += 1
            bar.set_postfix(val=f"{vparts['objective']:.4f}", mse=f"{parts['mse']:.3f}",
                            refresh=False)
            if bad >= tcfg.patience and step >= tcfg.min_steps and (
                    step > tcfg.warmup_steps + tcfg.patience * tcfg.eval_every
                    or not (use_mon or use_str)):
                log.info("early stop at step %d (best %d)", step, best_step)
                break
    bar.close()
    model.load_state_dict(best_state)
    model.eval()
    train_time = time.perf_counter() - t0
    report = stability_report(model, domain, config.stability)
    metrics: dict[str, Any] = {
        "steps": step, "best_step": best_step, "best_val_objective": best_obj,
        "train_seconds": round(train_time, 2), "n_parameters": n_parameters(model),
        **data.n_scenarios,
    }
    metrics.update(_metrics(model, data.train_x, data.train_y, "train"))
    metrics.update(_metrics(model, data.val_x, data.val_y, "val"))
    metrics.update(_metrics(model, data.test_x, data.test_y, "test"))
    if extra_test is not None:
        metrics.update(_metrics(model, extra_test.test_x, extra_test.test_y, "extra_test"))
    if data.sets:
        metrics["sets"] = [
            {**{k: v for k, v in s.items() if k not in ("test_x", "test_y")},
             **_metrics(model, s["test_x"], s["test_y"], "test")} for s in data.sets]
    metrics["verdict"] = verdict(report)
    log.info("%s: test WMAPE %.3f, %s (%.1f s)", config.variant, metrics.get("test_wmape", 0),
             metrics["verdict"], train_time)
    return FitResult(model=model, config=config, metrics=metrics, stability=report,
                     history=history)


def combine_splits(parts: list[tuple[str, float, LabelSplit]]) -> LabelSplit:
    """One training set from several label sets' splits ``(name, weight, split)``.

    Train and validation rows are concatenated with per-row weights; ``test_*`` stays the
    first set's (so a fit's headline test WMAPE is comparable across fits), and ``sets``
    keeps every set's own test rows and scenario counts.
    """
    if not parts:
        raise ValueError("a fit needs at least one label set")
    cat = np.concatenate
    first = parts[0][2]
    sets = []
    for name, w, sp in parts:
        sets.append({"name": name, "weight": float(w),
                     "scenarios": {k: sp.n_scenarios[k] for k in ("train", "val", "test")},
                     "train_rows": sp.n_scenarios["train_rows"],
                     "dropped_outside_domain": sp.n_scenarios.get("dropped_outside_domain", 0),
                     "test_x": sp.test_x, "test_y": sp.test_y})
    n_sc = {k: int(sum(sp.n_scenarios[k] for _, _, sp in parts))
            for k in ("train", "val", "train_rows")}
    n_sc["test"] = first.n_scenarios["test"]
    return LabelSplit(
        train_x=cat([sp.train_x for _, _, sp in parts]),
        train_y=cat([sp.train_y for _, _, sp in parts]),
        val_x=cat([sp.val_x for _, _, sp in parts]), val_y=cat([sp.val_y for _, _, sp in parts]),
        test_x=first.test_x, test_y=first.test_y, n_scenarios=n_sc,
        train_w=cat([np.full(len(sp.train_y), float(w)) for _, w, sp in parts]),
        val_w=cat([np.full(len(sp.val_y), float(w)) for _, w, sp in parts]),
        sets=sets)


def outside_domain(samples: pd.DataFrame, domain: Domain) -> np.ndarray:
    """Scenario ids of ``samples`` with v, s or dv outside ``domain`` (sorted, unique)."""
    bad = np.zeros(len(samples), dtype=bool)
    for col, (lo, hi) in (("v", domain.v), ("s", domain.s), ("dv", domain.dv)):
        x = samples[col].to_numpy(float)
        bad |= (x < lo) | (x > hi)
    return np.unique(samples.loc[bad, "sid"].to_numpy())


def check_domain(samples: pd.DataFrame, domain: Domain, name: str, mode: str = "refuse"
                 ) -> tuple[pd.DataFrame, int]:
    """``(samples inside domain, number of scenarios dropped)``; ``mode="refuse"`` raises a
    ValueError naming the set, the count and the ranges instead of dropping anything."""
    bad = outside_domain(samples, domain)
    if len(bad) == 0:
        return samples, 0
    n_all = samples["sid"].nunique()
    rng = {c: (float(samples[c].min()), float(samples[c].max())) for c in ("v", "s", "dv")}
    msg = (f"label set {name}: {len(bad)} of {n_all} scenarios lie outside the fit domain "
           f"(v {list(domain.v)}, s {list(domain.s)}, dv {list(domain.dv)}); the set spans "
           + ", ".join(f"{c} [{lo:g}, {hi:g}]" for c, (lo, hi) in rng.items()))
    if mode == "refuse":
        raise ValueError(msg + "; widen domain_v/domain_s/domain_dv or set domain_check = "
                               "\"drop\"")
    log.warning("%s: dropped", msg)
    return samples[~samples["sid"].isin(bad)].reset_index(drop=True), int(len(bad))


def fit_sets(sets: list[tuple[str, float, pd.DataFrame]], config: FitConfig,
             progress: bool = False) -> FitResult:
    """Fit ``config.variant`` to label sets ``(name, weight, samples)`` (first set: headline
    test metrics). Each set is domain-checked, split by scenario and voted on its own."""
    parts = []
    for name, w, samples in sets:
        kept, dropped = check_domain(samples, config.domain, name, config.domain_check)
        sp = prepare_split(kept, config.variant, config.seed, config.split,
                           config.vote_resolution)
        sp.n_scenarios["dropped_outside_domain"] = dropped
        parts.append((name, w, sp))
    data = combine_splits(parts)
    return train_student(data, config, progress=progress)


def fit_samples(samples: pd.DataFrame, config: FitConfig,
                extra_samples: pd.DataFrame | None = None, progress: bool = False
                ) -> FitResult:
    """Fit ``config.variant`` to a samples table (``load_recorded`` layout).

    ``extra_samples`` (e.g. the uniform coverage set) are split the same way and added to the
    training and validation rows; the test metrics stay on ``samples``' test scenarios.
    (:func:`fit_sets` takes any number of sets with weights.)
    """
    sets = [("labels", 1.0, samples)]
    if extra_samples is not None:
        sets.append(("extra", 1.0, extra_samples))
    return fit_sets(sets, config, progress=progress)


# ----------------------------------------------------------------------------- files
def load_samples(path: str | Path, style: str | None = None) -> pd.DataFrame:
    """Samples of a recorded label file or cache (``kidl_train.recorded.load_labels``)."""
    from .recorded import load_labels

    df = load_labels(path)
    if style is not None and "style" in df.columns:
        df = df[df["style"] == style].reset_index(drop=True)
        if df.empty:
            raise ValueError(f"{path}: no samples of style {style!r}")
    return df


def samples_style(samples: pd.DataFrame) -> str:
    """The single driver style of a samples table ('normal' if it has no style column)."""
    if "style" not in samples.columns:
        return "normal"
    styles = sorted(samples["style"].dropna().unique().tolist())
    if len(styles) != 1:
        raise ValueError(f"samples mix styles {styles}; pass --style")
    return str(styles[0])


def _to_jsonable(obj: Any) -> Any:
    if is_dataclass(obj):
        return _to_jsonable(asdict(obj))
    if isinstance(obj, dict):
        return {str(k): _to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_to_jsonable(v) for v in obj]
    if isinstance(obj, (np.floating, np.integer)):
        return obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def export_model(result: FitResult, path: str | Path, *, name: str, teacher: str,
                 style: str, prompt_hash: str | None, label_set_hash: str | None,
                 labels: dict[str, Any] | None = None, description: str = "",
                 coverage_samples: pd.DataFrame | None = None) -> Path:
    """Write ``result.model`` as a contract TorchScript file with its model card.

    ``coverage_samples`` (the training label sets' samples): their scenarios' label coverage
    (:class:`kidl_sumo.coverage.Coverage`) goes into the card as ``coverage``.
    """
    cfg = result.config
    coverage = None
    if coverage_samples is not None:
        coverage = label_coverage(coverage_samples, cfg.domain).to_dict()
    training = {
        "variant": cfg.variant,
        "seed": cfg.seed,
        "config": cfg.to_dict(),
        "metrics": result.metrics,
        "labels": labels or {},
        "stability_terms": {
            "C_mon": bool(cfg.use_mon), "C_str": bool(cfg.use_str),
            "mon_domain_points": cfg.loss.mon_domain_points if cfg.use_mon else 0,
            "str_target": cfg.loss.str_target if cfg.use_str else None,
        },
        "torch": torch.__version__,
    }
    desc = description or (f"KIDL student ({cfg.variant}): MLP {cfg.student.hidden} "
                           f"{cfg.student.activation} distilled from LLM labels")
    return save_model(result.model, path, name=name, domain=cfg.domain, description=desc,
                      teacher=teacher, prompt_hash=prompt_hash, label_set_hash=label_set_hash,
                      style=style, training=_to_jsonable(training),
                      stability=_to_jsonable(result.stability), coverage=coverage)


def label_coverage(samples: pd.DataFrame, domain: Domain | None = None) -> Any:
    """:class:`kidl_sumo.coverage.Coverage` of the scenarios with a valid label (inside
    ``domain`` if given)."""
    from kidl_sumo.coverage import Coverage

    ok = samples[samples["vacc"].notna()]
    sc = ok.drop_duplicates("sid")[["v", "s", "dv"]].to_numpy(np.float64)
    if domain is not None:
        lo, hi = np.asarray(domain.lower), np.asarray(domain.upper)
        sc = sc[np.all((sc >= lo) & (sc <= hi), axis=1)]
    return Coverage.from_inputs(sc, source="training label scenarios with a valid label")


def resolve_label_file(file: str | Path) -> Path:
    """A label file path: as given if it exists (or is absolute), else relative to the
    repository root (so a TOML's ``data/labels/...`` works from any directory)."""
    from .paths import repo_root

    p = Path(file).expanduser()
    if p.is_absolute() or p.exists():
        return p
    q = repo_root() / p
    return q if q.exists() else p


def fit_files(labels: str | Path | list[Any], config: FitConfig, out: str | Path,
              extra_labels: str | Path | None = None, style: str | None = None,
              progress: bool = False, name: str | None = None) -> FitResult:
    """Load label files, fit, and export to ``out`` (the ``kidl-train fit`` command).

    ``labels``: one path, or a list of paths / :class:`LabelSet` / ``{file, weight}`` tables
    (an empty list: ``config.labels``); ``extra_labels`` is appended (older form).
    """
    from .prompt import prompt_hash
    from .voting import label_set_hash

    items = list(labels) if isinstance(labels, (list, tuple)) else [labels]
    sets_cfg = [as_label_set(x) for x in items] or list(config.labels)
    if extra_labels is not None:
        sets_cfg.append(LabelSet(file=str(extra_labels)))
    if not sets_cfg:
        raise ValueError("no label set given (--labels, or labels = [...] in the config)")
    config.labels = sets_cfg
    loaded = []
    for i, ls in enumerate(sets_cfg):
        path = resolve_label_file(ls.file)
        df = load_samples(path, style)
        st_i = samples_style(df)
        loaded.append((path, ls.weight, df, st_i))
    st = style or loaded[0][3]
    mixed = sorted({s for *_, s in loaded} - {st})
    if mixed:
        raise ValueError(f"label sets mix driver styles ({st} and {mixed}); styles never mix "
                         f"in one fit (pass --style to keep one)")
    result = fit_sets([(p.name, w, df) for p, w, df, _ in loaded], config, progress=progress)
    per_set = {s["name"]: s for s in result.metrics.get("sets", [])}
    info: dict[str, Any] = {"sets": [], "n_samples": 0, "n_valid": 0}
    for p, w, df, _ in loaded:
        s = per_set.get(p.name, {})
        info["sets"].append({"file": p.name, "label_set_hash": label_set_hash(df),
                             "weight": w, "n_samples": int(len(df)),
                             "n_valid": int(df["vacc"].notna().sum()),
                             "scenarios": s.get("scenarios"),
                             "dropped_outside_domain": s.get("dropped_outside_domain", 0)})
        info["n_samples"] += int(len(df))
        info["n_valid"] += int(df["vacc"].notna().sum())
    combined = pd.concat([df for _, _, df, _ in loaded], ignore_index=True)
    teacher = "recorded: " + " + ".join(p.name for p, *_ in loaded)
    out_name = name or Path(out).stem
    # the recorded loader verifies the user messages against prompt v1 (None if they differ)
    hashes = {df.attrs.get("prompt_hash", prompt_hash(st)) for _, _, df, _ in loaded}
    p_hash = hashes.pop() if len(hashes) == 1 else None
    info["prompt_verified"] = p_hash is not None
    export_model(result, out, name=out_name, teacher=teacher, style=st,
                 prompt_hash=p_hash, label_set_hash=label_set_hash(combined),
                 labels=info, coverage_samples=combined)
    return result


__all__ = ["VARIANTS", "DOMAIN_CHECKS", "LabelSet", "as_label_set", "combine_splits",
           "outside_domain", "check_domain", "fit_sets", "resolve_label_file",
           "TrainConfig", "FitConfig", "LabelSplit", "FitResult", "load_config",
           "config_from_dict", "split_scenarios", "prepare_split", "train_student",
           "fit_samples", "load_samples", "samples_style", "export_model", "fit_files"]
