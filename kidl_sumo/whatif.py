"""What-if report from a sweep: traffic measures against the KIDL share.

``whatif_report(sweep_dir)`` reads ``results.parquet`` (rebuilt from the run folders when it is
missing), averages the completed runs over seeds for every (scenario, model, demand scale, SUMO
options, KIDL share), and writes into ``sweep_dir/whatif/``:

* ``whatif.md`` - one table per group: throughput [veh/h], mean speed [m/s], speed standard
  deviation [m/s], travel time [s], collisions and wave amplification against the KIDL share
  (or a ``vtype_share`` column), mean +- std over seeds, n runs;
* ``whatif.png`` - the same measures against the share, one line per group;
* ``whatif.csv`` - the aggregated table.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from .errors import UserInputError
from .sweep import RESULTS_FILE, write_results

log = logging.getLogger(__name__)

METRICS = (
    ("throughput_vph", "throughput [veh/h]"),
    ("mean_speed", "mean speed [m/s]"),
    ("speed_std", "speed std [m/s]"),
    ("travel_time", "travel time [s]"),
    ("collisions", "collisions [-]"),
    ("wave_amplification", "wave amplification [-]"),
)
"""(results column, label with unit) of every reported measure."""


@dataclass
class WhatIfReport:
    """Paths written by :func:`whatif_report`, and the aggregated table."""

    markdown: Path
    figure: Path
    table: Path
    aggregated: pd.DataFrame


def share_column(df: pd.DataFrame, x: str | None = None) -> str:
    """The share the report is plotted against: ``x`` if given, else ``kidl_share`` when the
    sweep varies it, else the one ``share.<vType>`` column."""
    if x is not None:
        if x not in df.columns:
            raise UserInputError(None, f"results have no column {x!r}; share columns: "
                                       f"{[c for c in df.columns if 'share' in c]}")
        return x
    if "kidl_share" in df and df["kidl_share"].notna().any() and df["kidl_share"].nunique() > 1:
        return "kidl_share"
    shares = [c for c in df.columns if c.startswith("share.")]
    if len(shares) == 1:
        return shares[0]
    if "kidl_share" in df and df["kidl_share"].notna().any():
        return "kidl_share"
    raise UserInputError(None, "the sweep varies no share (kidl_share or one vtype_share)")


def load_results(sweep_dir: Path) -> pd.DataFrame:
    """The sweep's results table (completed runs only); rebuilt if results.parquet is missing."""
    sweep_dir = Path(sweep_dir)
    path = sweep_dir / RESULTS_FILE
    if not path.is_file():
        if not (sweep_dir / "runs").is_dir():
            raise UserInputError(sweep_dir, f"not a sweep folder (no {RESULTS_FILE}, no runs/)")
        path = write_results(sweep_dir)
    df = pd.read_parquet(path)
    if df.empty or "status" not in df:
        raise UserInputError(path, "results table has no runs")
    df = df[df["status"] == "completed"].copy()
    if df.empty:
        raise UserInputError(path, "no completed runs in the results table")
    return df


def _group_columns(df: pd.DataFrame, x: str) -> list[str]:
    cols = ["scenario", "model", "scale", "failsafe", "kidl_share"] + sorted(
        c for c in df.columns if c.startswith(("sumo.", "share.")))
    return [c for c in cols if c in df.columns and c != x and df[c].notna().any()]


def aggregate(df: pd.DataFrame, x: str = "kidl_share") -> pd.DataFrame:
    """Mean, std and count of every metric over seeds, per group and share ``x``."""
    keys = _group_columns(df, x) + [x]
    metrics = [m for m, _ in METRICS if m in df.columns]
    num = df[keys + metrics].copy()
    for m in metrics:
        num[m] = pd.to_numeric(num[m], errors="coerce")
    g = num.groupby(keys, dropna=False)[metrics]
    agg = g.agg(["mean", "std", "count"])
    agg.columns = [f"{m}_{s}" for m, s in agg.columns]
    agg = agg.reset_index().sort_values(keys)
    agg["runs"] = g.size().values
    return agg


def _fmt(mean: float, std: float) -> str:
    if mean is None or (isinstance(mean, float) and np.isnan(mean)):
        return "-"
    if std is None or np.isnan(std):
        return f"{mean:.2f}"
    return f"{mean:.2f} ± {std:.2f}"


def _label(row: pd.Series, keys: list[str]) -> str:
    parts = [Path(str(row["scenario"])).stem]
    if "model" in keys:
        m = str(row["model"])
        parts.append("scenario's models" if m == "scenario" else Path(m).stem)
    if "scale" in keys and float(row["scale"]) != 1.0:
        parts.append(f"scale {row['scale']:g}")
    if "failsafe" in keys and row["failsafe"] != "none":
        parts.append(f"failsafe {row['failsafe']}")
    if "kidl_share" in keys:
        parts.append(f"KIDL share {float(row['kidl_share']):g}")
    parts += [f"{k.split('.', 1)[1]}={row[k]}" for k in keys if k.startswith(("sumo.", "share."))]
    return ", ".join(parts)


def whatif_report(sweep_dir: str | Path, out: str | Path | None = None,
                  x: str | None = None) -> WhatIfReport:
    """Write the what-if report of a sweep folder (see the module docstring).

    ``x``: the share column to plot against (default: see :func:`share_column`).
    """
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sweep_dir = Path(sweep_dir)
    df = load_results(sweep_dir)
    x = share_column(df, x)
    xlabel = "KIDL share [-]" if x == "kidl_share" else f"share of {x.split('.', 1)[1]} [-]"
    agg = aggregate(df, x)
    out_dir = Path(out) if out is not None else sweep_dir / "whatif"
    out_dir.mkdir(parents=True, exist_ok=True)
    keys = _group_columns(df, x)
    table = out_dir / "whatif.csv"
    agg.to_csv(table, index=False)

    metrics = [(m, n) for m, n in METRICS if m in df.columns and df[m].notna().any()]
    ncols = min(3, len(metrics))
    nrows = -(-len(metrics) // ncols)
    fig, grid = plt.subplots(nrows, ncols, figsize=(4.6 * ncols, 3.5 * nrows), squeeze=False)
    axes = list(grid.ravel())
    for ax in axes[len(metrics):]:
        ax.set_visible(False)
    lines = [f"# What-if report: {sweep_dir.name}", "",
             f"{len(df)} completed runs; values are mean ± std over seeds (n = runs per row). "
             "Throughput: vehicles per hour leaving the study segment after the warm-up (or "
             "arrivals per hour when the sweep names no segment); mean speed and speed std: all "
             "vehicles in the network, sampled every `fcd_period`; travel time: segment travel "
             "time (or mean trip duration); wave amplification: std over 10 s intervals of the "
             "mean speed on the first segment edge / on the last one.", ""]
    groups = agg.groupby(keys, dropna=False) if keys else [((), agg)]
    for _, grp in groups:
        first = grp.iloc[0]
        label = _label(first, keys)
        xs = grp[x].astype(float).values
        for ax, (m, name) in zip(axes, metrics):
            y = grp[f"{m}_mean"].astype(float).values
            e = grp[f"{m}_std"].astype(float).fillna(0.0).values
            ax.errorbar(xs, y, yerr=e, marker="o", capsize=3, label=label)
        lines += [f"## {label}", "", f"| {xlabel} | runs | " +
                  " | ".join(n for _, n in metrics) + " |",
                  "|---:|---:|" + "---:|" * len(metrics)]
        for _, r in grp.iterrows():
            cells = [_fmt(r.get(f"{m}_mean"), r.get(f"{m}_std")) for m, _ in metrics]
            lines.append(f"| {float(r[x]):.2f} | {int(r['runs'])} | "
                         + " | ".join(cells) + " |")
        lines.append("")
    for ax, (_, name) in zip(axes, metrics):
        ax.set_xlabel(xlabel)
        ax.set_title(name)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle(f"What-if: {sweep_dir.name}")
    fig.tight_layout()
    figure = out_dir / "whatif.png"
    fig.savefig(figure, dpi=110)
    plt.close(fig)
    lines += [f"![what-if]({figure.name})", ""]
    md = out_dir / "whatif.md"
    md.write_text("\n".join(lines))
    return WhatIfReport(markdown=md, figure=figure, table=table, aggregated=agg)
