"""Cross-dataset generalisation table (the paper's "Generalization Performance").

Every baseline (IDM by differential evolution, DNN, PIDL) is trained on each dataset's training
split, tuned on its validation split and tested on every dataset's test split; every KIDL model
(trained on LLM labels only) is tested on every test split. Per dataset the error is the spacing
RMSE of replay, pooled over all samples of the test pairs [m]. The aggregated error is the
paper's IDM*-weighted average: with ``I_d`` the test error of the IDM fitted on dataset d and
tested on d (IDM*),

    aggregated = sum_d (e_d / I_d) / sum_d (1 / I_d),

so IDM* itself aggregates to the harmonic mean of its errors. Models are ranked by it; the
number of test pairs with a collision (simulated gap <= 0) is summed over the test sets.

:func:`run_evaluation` does the work and returns tables; :func:`write_outputs` writes them.
"""
from __future__ import annotations

import hashlib
import logging
import math
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import torch
from tqdm import tqdm

from kidl_sumo.files import write_json_atomic
from kidl_sumo.idm import save_idm
from kidl_sumo.model import CarFollowingModel, load_model, save_model

from .baselines import (IDMCalibConfig, MLPConfig, PIDLConfig, calibrate_idm, train_dnn,
                        train_pidl)
from .loaders import SHARED_DATASETS, PairCriteria, load_shared
from .replay import Driver, replay
from .splits import SplitConfig, assign_splits, split_pairs, write_splits
from .trajectories import Pair, PairBatch, cut_windows, pairs_summary

log = logging.getLogger(__name__)

LLM_TRAIN_LABEL = "LLM labels"
"""Train-data label of KIDL models (no real trajectories)."""
BASELINES = ("IDM", "DNN", "PIDL")


@dataclass(frozen=True)
class EvalConfig:
    """Everything that decides the table; ``seed`` overrides the seeds of the parts."""

    datasets: tuple[str, ...] = tuple(SHARED_DATASETS)
    models: tuple[str, ...] = ()  # contract model files (KIDL variants) to test
    seed: int = 0
    baselines: tuple[str, ...] = BASELINES  # IDM is always fitted: it is the normaliser
    window_s: float = 60.0  # window length for long pairs [s]
    cut_longer_than_s: float = 300.0  # pairs longer than this are cut into windows [s]
    max_pairs: int | None = None  # keep at most this many pairs per dataset (quick runs)
    criteria: PairCriteria = PairCriteria()
    split: SplitConfig = SplitConfig()
    idm: IDMCalibConfig = IDMCalibConfig()
    mlp: MLPConfig = MLPConfig()
    pidl: PIDLConfig = PIDLConfig()
    threads: int = 1  # torch threads
    progress: bool = True  # progress bars (shown on a terminal only)
    data_root: str | None = None  # folder of the trajectory files (default data/trajectories)

    def seeded(self) -> "EvalConfig":
        """The config with ``seed`` pushed into split, IDM and network settings."""
        return replace(self, split=replace(self.split, seed=self.seed),
                       idm=replace(self.idm, seed=self.seed), mlp=replace(self.mlp, seed=self.seed))


@dataclass
class EvalResult:
    """Tables of one evaluation run (pandas frames) plus the run's provenance."""

    long: pd.DataFrame  # one row per (model, test dataset)
    table: pd.DataFrame  # ranked, one row per model
    normaliser: dict[str, float]  # dataset -> IDM* error [m]
    per_pair: pd.DataFrame
    summary: dict[str, Any] = field(default_factory=dict)
    splits: dict[str, tuple[list[Pair], dict[str, str]]] = field(default_factory=dict)


def dataset_label(name: str) -> str:
    """Display label of a dataset (``NGSIM-I80``...)."""
    return SHARED_DATASETS[name].label if name in SHARED_DATASETS else name


def model_label(path: Path, model: CarFollowingModel) -> tuple[str, str]:
    """(model name as in the paper's table, train-data label) of a contract model file."""
    stem = path.stem
    if stem.lower().startswith("kidl"):
        rest = stem[4:].lstrip("-_")
        return ("KIDL" + (f"-{rest}" if rest else "")), LLM_TRAIN_LABEL
    md = model.card.metadata
    if md.get("teacher") or md.get("label_set_hash"):
        return stem, LLM_TRAIN_LABEL
    return stem, "given parameters"  # a reference model file, e.g. models/idm.pt


def contract_driver(model: CarFollowingModel) -> Driver:
    """Replay driver of a contract model, inputs clamped into its domain (clamps counted).

    TorchScript's profiling executor re-specialises the graph for every new batch size, and
    replay shrinks the batch as pairs end (up to ~1,700 sizes): that made an MLP replay 10-30x
    slower, so the model runs with optimised execution off (same numbers, no re-compiles).
    """

    def rows(x: np.ndarray) -> np.ndarray:
        with torch.jit.optimized_execution(False):
            return model.predict_rows(x)

    return Driver(rows, name=model.name, lower=model.domain.lower, upper=model.domain.upper)


def aggregate(errors: dict[str, float], normaliser: dict[str, float]) -> float:
    """IDM*-weighted average ``sum(e_d / I_d) / sum(1 / I_d)`` over the datasets of ``errors``."""
    num = sum(errors[d] / normaliser[d] for d in normaliser)
    den = sum(1.0 / normaliser[d] for d in normaliser)
    return float(num / den)


def _test_model(driver: Driver, tests: dict[str, PairBatch], train_data: str, model: str,
                model_file: str) -> tuple[list[dict], list[pd.DataFrame]]:
    rows, per_pair = [], []
    for d, batch in tests.items():
        driver.clamped, driver.calls = 0, 0
        met, _ = replay(batch, driver)
        rows.append({"train_data": train_data, "model": model, "model_file": model_file,
                     "test_data": d, **met.pooled, "clamped_rows": driver.clamped,
                     "clamped_share": driver.clamped / max(driver.calls, 1)})
        per_pair.append(pd.DataFrame({
            "train_data": train_data, "model": model, "test_data": d, "pair_id": met.pair_ids,
            "samples": met.n, "spacing_rmse": met.spacing_rmse, "speed_rmse": met.speed_rmse,
            "collision": met.collision, "min_gap": met.min_gap, "wmape": met.wmape}))
        log.info("%-14s %-12s on %-14s spacing RMSE %6.3f m, collisions %d, WMAPE %.3f, "
                 "clamped %.1f%%", train_data, model, d, met.pooled["spacing_rmse"],
                 met.pooled["collisions"], met.pooled["wmape"], 100 * rows[-1]["clamped_share"])
    return rows, per_pair


def load_datasets(cfg: EvalConfig) -> tuple[dict[str, dict[str, list[Pair]]], dict[str, Any]]:
    """Load, window and split every dataset of ``cfg``; returns splits and loader reports."""
    root = Path(cfg.data_root) if cfg.data_root else None
    out, info = {}, {}
    for d in cfg.datasets:
        pairs, report = load_shared(d, criteria=cfg.criteria, root=root)
        spec = SHARED_DATASETS[d]
        windows = cut_windows(pairs, window_s=cfg.window_s, longer_than_s=cfg.cut_longer_than_s,
                              min_s=cfg.criteria.min_duration_s)
        if cfg.max_pairs is not None and len(windows) > cfg.max_pairs:
            rng = np.random.default_rng(cfg.seed)
            keep = sorted(rng.choice(len(windows), cfg.max_pairs, replace=False).tolist())
            windows = [windows[i] for i in keep]
        assignment = assign_splits(windows, cfg.split)
        out[d] = {"pairs": windows, "assignment": assignment,
                  **split_pairs(windows, assignment)}
        info[d] = {"label": spec.label, "file": spec.file, "loader": report.to_dict(),
                   "source_pairs": pairs_summary(pairs), "evaluated_pairs": pairs_summary(windows),
                   "split_sizes": {k: len(out[d][k]) for k in ("train", "val", "test")}}
    return out, info


def run_evaluation(cfg: EvalConfig, out_dir: str | Path) -> EvalResult:
    """Train baselines, test every model on every test split, build the ranked table.

    Baseline model files go to ``out_dir/models`` and split files to ``out_dir/splits`` (both
    written here because later steps read them back through the model contract).
    """
    t_start = time.perf_counter()
    cfg = cfg.seeded()
    torch.set_num_threads(max(1, cfg.threads))
    out_dir = Path(out_dir)
    model_dir = out_dir / "models"
    data, data_info = load_datasets(cfg)
    for d in cfg.datasets:
        write_splits(out_dir / "splits" / f"{d}.csv", data[d]["pairs"], data[d]["assignment"],
                     cfg.split)
    batches = {d: {k: PairBatch.from_pairs(data[d][k]) for k in ("train", "val", "test")
                   if data[d][k]} for d in cfg.datasets}
    for d in cfg.datasets:
        missing = [k for k in ("train", "val", "test") if k not in batches[d]]
        if missing:
            raise ValueError(f"dataset {d}: empty {missing} split(s); need more pairs")
    tests = {d: batches[d]["test"] for d in cfg.datasets}
    rows: list[dict] = []
    per_pair: list[pd.DataFrame] = []
    fits: dict[str, dict[str, Any]] = {}
    quiet = None if cfg.progress else True  # None: tqdm shows bars on a terminal only
    for d in tqdm(cfg.datasets, desc="baselines (per train set)", disable=quiet):
        tr, va = batches[d]["train"], batches[d]["val"]
        fits[d] = {}
        log.info("training baselines on %s (%d train, %d val pairs)", d, len(tr), len(va))
        idm_res = calibrate_idm(tr, va, cfg.idm)
        fits[d]["IDM"] = {"params": asdict(idm_res.params), "train_rmse": idm_res.train_rmse,
                          "val_rmse": idm_res.val_rmse, "generations": idm_res.generations,
                          "replays": idm_res.evaluations, "seconds": idm_res.seconds,
                          "candidates": idm_res.candidates}
        files = {"IDM": save_idm(model_dir / f"idm_{d}.pt", idm_res.params, name=f"idm_{d}")}
        if "DNN" in cfg.baselines:
            dnn = train_dnn(tr, va, cfg.mlp)
            files["DNN"] = save_model(dnn.module, model_dir / f"dnn_{d}.pt", name=f"dnn_{d}",
                                      domain=dnn.domain, training=dnn.settings,
                                      description=f"DNN baseline trained on {d}")
            fits[d]["DNN"] = {"val_mse": dnn.val_mse, "val_rmse": dnn.val_rmse,
                              "epochs": dnn.epochs, "seconds": dnn.seconds, **dnn.settings}
        if "PIDL" in cfg.baselines:
            pidl = train_pidl(tr, va, idm_res.params, cfg.mlp, cfg.pidl)
            files["PIDL"] = save_model(pidl.module, model_dir / f"pidl_{d}.pt",
                                       name=f"pidl_{d}", domain=pidl.domain,
                                       training=pidl.settings,
                                       description=f"PIDL baseline trained on {d}")
            fits[d]["PIDL"] = {"val_mse": pidl.val_mse, "val_rmse": pidl.val_rmse,
                               "epochs": pidl.epochs, "seconds": pidl.seconds, **pidl.settings}
        for name in BASELINES:
            if name not in files:
                continue
            model = load_model(files[name])
            r, pp = _test_model(contract_driver(model), tests, d, name,
                                str(Path(files[name]).relative_to(out_dir)))
            rows += r
            per_pair += pp
    kidl_info = {}
    for f in tqdm(cfg.models, desc="models (replay on every test set)", disable=quiet):
        path = Path(f)
        model = load_model(path)
        name, train_label = model_label(path, model)
        r, pp = _test_model(contract_driver(model), tests, train_label, name, str(path))
        rows += r
        per_pair += pp
        kidl_info[name] = {"file": str(path), "sha256": hashlib.sha256(path.read_bytes())
                           .hexdigest()[:16], "name": model.name, "style": model.card.style,
                           "domain": model.domain.to_dict(),
                           "label_set_hash": model.card.metadata.get("label_set_hash"),
                           "stability": {k: v for k, v in (model.card.stability or {}).items()
                                         if k != "equilibria"}}
    long = pd.DataFrame(rows)
    normaliser = {d: float(long.query("model == 'IDM' and train_data == @d and test_data == @d")
                           ["spacing_rmse"].iloc[0]) for d in cfg.datasets}
    table = build_table(long, normaliser, list(cfg.datasets))
    pp = pd.concat(per_pair, ignore_index=True)
    boot = bootstrap_aggregate(pp, list(cfg.datasets), seed=cfg.seed,
                               ranking=list(zip(table["train_data"], table["model"])))
    table = table.merge(boot, on=["train_data", "model"], how="left")
    summary = {
        "seed": cfg.seed, "config": _jsonable(asdict(cfg)), "datasets": data_info,
        "normaliser_idm_star": normaliser, "baseline_fits": fits, "kidl_models": kidl_info,
        "seconds": time.perf_counter() - t_start,
        "metric": "spacing RMSE pooled over all samples of a dataset's test pairs [m]; "
                  "aggregated = sum(e_d / IDM*_d) / sum(1 / IDM*_d)",
    }
    log.info("evaluation done in %.0f s", summary["seconds"])
    return EvalResult(long=long, table=table, normaliser=normaliser,
                      per_pair=pp, summary=summary)


def build_table(long: pd.DataFrame, normaliser: dict[str, float],
                datasets: list[str]) -> pd.DataFrame:
    """Ranked wide table: per-dataset spacing RMSE, aggregated error, collisions, WMAPE."""
    out = []
    for (train, model), g in long.groupby(["train_data", "model"], sort=False):
        err = dict(zip(g["test_data"], g["spacing_rmse"]))
        row: dict[str, Any] = {"train_data": train, "model": model}
        for d in datasets:
            row[dataset_label(d)] = err[d]
        row["aggregated"] = aggregate(err, normaliser)
        row["collisions"] = int(g["collisions"].sum())
        row["test_pairs"] = int(g["pairs"].sum())
        row["wmape_mean"] = float(g["wmape"].mean())
        row["speed_rmse_mean"] = float(g["speed_rmse"].mean())
        row["clamped_share"] = float((g["clamped_share"] * g["samples"]).sum() / g["samples"].sum())
        out.append(row)
    table = pd.DataFrame(out).sort_values(["aggregated", "collisions"], kind="stable")
    table.insert(0, "rank", np.arange(1, len(table) + 1))
    return table.reset_index(drop=True)


def bootstrap_aggregate(per_pair: pd.DataFrame, datasets: list[str], n_boot: int = 2000,
                        seed: int = 0, level: float = 0.9,
                        ranking: list[tuple[str, str]] | None = None) -> pd.DataFrame:
    """Bootstrap over test pairs of the aggregated error (IDM* re-computed in each resample).

    Pairs are resampled with replacement within each dataset, the same resample for every model
    (a paired comparison). Returns per (train_data, model): the ``level`` interval of the
    aggregated error [m], ``p_best`` (share of resamples where the model ranks first) and, given
    the ``ranking`` of (train_data, model), ``p_beats_next``: share of resamples where the model
    has a lower aggregated error than the one ranked after it.
    """
    rng = np.random.default_rng(seed)
    keys = list(dict.fromkeys(zip(per_pair["train_data"], per_pair["model"])))
    pooled = {}
    for d in datasets:
        g = per_pair[per_pair["test_data"] == d]
        sq = g.assign(sq=g["spacing_rmse"] ** 2 * g["samples"]).pivot_table(
            index="pair_id", columns=["train_data", "model"], values="sq", sort=False)
        n = g.drop_duplicates("pair_id").set_index("pair_id")["samples"].reindex(sq.index)
        idx = rng.integers(0, len(sq), size=(n_boot, len(sq)))
        num = sq[keys].to_numpy()[idx].sum(axis=1)  # [B, models]
        pooled[d] = np.sqrt(num / n.to_numpy()[idx].sum(axis=1)[:, None])
    star = {d: pooled[d][:, keys.index((d, "IDM"))] for d in datasets}
    w = sum(1.0 / star[d] for d in datasets)
    agg = sum(pooled[d] / star[d][:, None] for d in datasets) / w[:, None]
    lo, hi = np.quantile(agg, [(1 - level) / 2, (1 + level) / 2], axis=0)
    best = np.bincount(np.argmin(agg, axis=1), minlength=len(keys)) / n_boot
    nxt = np.full(len(keys), np.nan)
    for a, b in zip(ranking or [], (ranking or [])[1:]):
        nxt[keys.index(a)] = float(np.mean(agg[:, keys.index(a)] < agg[:, keys.index(b)]))
    return pd.DataFrame({"train_data": [k[0] for k in keys], "model": [k[1] for k in keys],
                         "aggregated_lo": lo, "aggregated_hi": hi, "p_best": best,
                         "p_beats_next": nxt})


def _jsonable(obj: Any) -> Any:
    if isinstance(obj, dict):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, (np.floating, np.integer)):
        return obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


# --------------------------------------------------------------------------- outputs

def markdown_table(res: EvalResult, datasets: list[str]) -> str:
    """The paper-style Markdown: IDM* normaliser line, then the ranked table."""
    labels = [dataset_label(d) for d in datasets]
    head = ("| rank | train data | model | " + " | ".join(labels)
            + " | aggregated | 90% CI | P(best) | P(beats next) | collisions | WMAPE (mean) "
              "| clamped |")
    sep = "|" + "---|" * (len(labels) + 10)
    lines = [head, sep]
    star = {dataset_label(d): res.normaliser[d] for d in datasets}
    lines.append("| | (normaliser) | IDM* | " + " | ".join(f"{star[lb]:.3f}" for lb in labels)
                 + f" | {aggregate(res.normaliser, res.normaliser):.3f} | | | | | | |")
    for _, r in res.table.iterrows():
        lines.append(f"| {r['rank']} | {dataset_label(r['train_data'])} | {r['model']} | "
                     + " | ".join(f"{r[lb]:.3f}" for lb in labels)
                     + f" | **{r['aggregated']:.3f}** | {_ci(r)} | {_pbest(r)} | "
                       f"{_p(r, 'p_beats_next')} | {r['collisions']} | "
                       f"{r['wmape_mean']:.3f} | {100 * r['clamped_share']:.1f}% |")
    return "\n".join(lines)


def _ci(r: pd.Series) -> str:
    lo, hi = r.get("aggregated_lo"), r.get("aggregated_hi")
    return f"{lo:.2f}-{hi:.2f}" if lo is not None and pd.notna(lo) else ""


def _pbest(r: pd.Series) -> str:
    return _p(r, "p_best")


def _p(r: pd.Series, key: str) -> str:
    p = r.get(key)
    return f"{p:.2f}" if p is not None and pd.notna(p) else ""


def plot_table(res: EvalResult, datasets: list[str], path: Path) -> Path:
    """Bar chart of the aggregated error (collisions annotated) and per-dataset errors."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = res.table.iloc[::-1]
    colours = {"KIDL": "tab:green", "IDM": "tab:blue", "DNN": "tab:orange", "PIDL": "tab:red"}
    names = [f"{r['model']} ({dataset_label(r['train_data'])})" for _, r in t.iterrows()]
    col = [next((c for k, c in colours.items() if str(r["model"]).startswith(k)), "tab:gray")
           for _, r in t.iterrows()]
    fig, axes = plt.subplots(1, 2, figsize=(13, 0.38 * len(t) + 1.8),
                             gridspec_kw={"width_ratios": [1.1, 1]})
    ax = axes[0]
    err = None
    if "aggregated_lo" in t and t["aggregated_lo"].notna().all():
        err = np.vstack([t["aggregated"] - t["aggregated_lo"], t["aggregated_hi"] - t["aggregated"]])
    ax.barh(names, t["aggregated"], color=col, xerr=err, ecolor="0.3", capsize=2)
    ax.axvline(aggregate(res.normaliser, res.normaliser), color="k", ls="--", lw=1,
               label="IDM* (normaliser)")
    for i, (_, r) in enumerate(t.iterrows()):
        x_txt = max(r["aggregated"], r["aggregated_hi"]) if err is not None else r["aggregated"]
        ax.text(x_txt, i, f" {r['aggregated']:.2f}  ({r['collisions']} coll.)",
                va="center", fontsize=8)
    ax.set_xlabel("aggregated spacing RMSE [m] (IDM*-weighted; bars: 90% bootstrap CI)")
    ax.set_xlim(0, float(t[["aggregated"] + (["aggregated_hi"] if err is not None else [])]
                         .max().max()) * 1.4)
    ax.legend(loc="lower right", fontsize=8)
    ax = axes[1]
    labels = [dataset_label(d) for d in datasets]
    y = np.arange(len(t))
    h = 0.8 / len(labels)
    for j, lb in enumerate(labels):
        ax.barh(y + (j - (len(labels) - 1) / 2) * h, t[lb], height=h, label=lb)
    ax.set_yticks(y)
    ax.set_yticklabels([])
    ax.set_xscale("log")
    ax.set_xlabel("spacing RMSE on the test split [m] (log scale)")
    ax.legend(fontsize=8, loc="lower right")
    fig.suptitle("Cross-dataset generalisation: replay of real leader-follower pairs")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def write_outputs(res: EvalResult, cfg: EvalConfig, out_dir: str | Path) -> dict[str, Path]:
    """Write generalization.md / .csv / .png, results_long.csv, per_pair.csv, summary.json."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    datasets = list(cfg.datasets)
    paths = {"markdown": out_dir / "generalization.md", "csv": out_dir / "generalization.csv",
             "png": out_dir / "generalization.png", "long": out_dir / "results_long.csv",
             "per_pair": out_dir / "per_pair.csv", "summary": out_dir / "summary.json"}
    table = res.table.copy()
    table.to_csv(paths["csv"], index=False, float_format="%.4f")
    res.long.to_csv(paths["long"], index=False, float_format="%.4f")
    res.per_pair.to_csv(paths["per_pair"], index=False, float_format="%.4f")
    info = res.summary["datasets"]
    md = ["# Cross-dataset generalisation", "",
          f"Seed {cfg.seed}. Error: spacing RMSE [m] of replaying each test pair (follower "
          "simulated against the recorded leader, ballistic update at the data's time step), "
          "pooled over all samples of a dataset's test split. Aggregated: weighted by "
          "1 / IDM* error per dataset, IDM* = IDM fitted and tested on the same dataset. "
          "Collisions: test pairs with a simulated gap <= 0, summed over the test sets. "
          "Clamped: share of model inputs clamped into the model's domain. 90% CI and "
          "P(best): bootstrap over the test pairs of each dataset (2,000 resamples, the same "
          "for every model; the IDM* normaliser is recomputed in each), P(best) = share of "
          "resamples in which the model ranks first, P(beats next) = share in which it beats "
          "the model ranked after it.", "",
          markdown_table(res, datasets), "",
          "| dataset | test pairs | train / val / test | evaluated hours |", "|---|---|---|---|"]
    for d in datasets:
        s = info[d]["split_sizes"]
        md.append(f"| {dataset_label(d)} | {s['test']} | {s['train']} / {s['val']} / "
                  f"{s['test']} | {info[d]['evaluated_pairs']['hours']:.2f} |")
    md += ["", f"Run time {res.summary['seconds']:.0f} s. Per-pair metrics: `per_pair.csv`; "
           "per (model, test set): `results_long.csv`; settings, splits and fitted parameters: "
           "`summary.json`, `splits/`, `models/`.", ""]
    paths["markdown"].write_text("\n".join(md))
    plot_table(res, datasets, paths["png"])
    write_json_atomic(paths["summary"], _jsonable(res.summary), indent=1)
    return paths
