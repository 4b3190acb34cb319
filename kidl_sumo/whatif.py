"""What-if report from a sweep: traffic measures against the KIDL share.

``whatif_report(sweep_dir)`` reads ``results.parquet`` (rebuilt from the run folders when it is
missing), averages the completed runs over seeds for every (scenario, model, demand scale, SUMO
options, KIDL share), and writes into ``sweep_dir/whatif/``:

* ``whatif.md`` - one table per scenario: throughput [veh/h], mean speed [m/s], speed standard
  deviation [m/s], travel time [s] and collisions against the KIDL share (mean +- std over
  seeds, n runs);
* ``whatif.png`` - the same five measures against the share, one line per group;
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
)
"""(results column, label with unit) of every reported measure."""


@dataclass
class WhatIfReport:
    """Paths written by :func:`whatif_report`, and the aggregated table."""

    markdown: Path
    figure: Path
    table: Path
    aggregated: pd.DataFrame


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
    if "kidl_share" not in df or df["kidl_share"].isna().all():
        raise UserInputError(path, "the sweep does not vary kidl_share")
    return df


def _group_columns(df: pd.DataFrame) -> list[str]:
    cols = ["scenario", "model", "scale"] + sorted(c for c in df.columns if c.startswith("sumo."))
    return [c for c in cols if c in df.columns]


def aggregate(df: pd.DataFrame) -> pd.DataFrame:
    """Mean, std and count of every metric over seeds, per group and KIDL share."""
    keys = _group_columns(df) + ["kidl_share"]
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
        parts.append(Path(str(row["model"])).stem)
    if "scale" in keys and float(row["scale"]) != 1.0:
        parts.append(f"scale {row['scale']:g}")
    parts += [f"{k[5:]}={row[k]}" for k in keys if k.startswith("sumo.")]
    return ", ".join(parts)


def whatif_report(sweep_dir: str | Path, out: str | Path | None = None) -> WhatIfReport:
    """Write the what-if report of a sweep folder (see the module docstring)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sweep_dir = Path(sweep_dir)
    df = load_results(sweep_dir)
    agg = aggregate(df)
    out_dir = Path(out) if out is not None else sweep_dir / "whatif"
    out_dir.mkdir(parents=True, exist_ok=True)
    keys = _group_columns(df)
    table = out_dir / "whatif.csv"
    agg.to_csv(table, index=False)

    fig, axes = plt.subplots(1, len(METRICS), figsize=(4.2 * len(METRICS), 3.6))
    lines = [f"# What-if report: {sweep_dir.name}", "",
             f"{len(df)} completed runs; values are mean ± std over seeds (n = runs per row). "
             "Throughput: vehicles per hour leaving the study segment after the warm-up (or "
             "arrivals per hour when the sweep names no segment); mean speed and speed std: all "
             "vehicles in the network, sampled every `fcd_period`; travel time: segment travel "
             "time (or mean trip duration).", ""]
    for _, grp in agg.groupby(keys, dropna=False):
        first = grp.iloc[0]
        label = _label(first, keys)
        x = grp["kidl_share"].astype(float).values
        for ax, (m, name) in zip(axes, METRICS):
            if f"{m}_mean" not in grp:
                continue
            y = grp[f"{m}_mean"].astype(float).values
            e = grp[f"{m}_std"].astype(float).fillna(0.0).values
            ax.errorbar(x, y, yerr=e, marker="o", capsize=3, label=label)
        lines += [f"## {label}", "", "| KIDL share | runs | " +
                  " | ".join(n for _, n in METRICS) + " |",
                  "|---:|---:|" + "---:|" * len(METRICS)]
        for _, r in grp.iterrows():
            cells = [_fmt(r.get(f"{m}_mean"), r.get(f"{m}_std")) for m, _ in METRICS]
            lines.append(f"| {float(r['kidl_share']):.2f} | {int(r['runs'])} | "
                         + " | ".join(cells) + " |")
        lines.append("")
    for ax, (_, name) in zip(axes, METRICS):
        ax.set_xlabel("KIDL share [-]")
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
