"""Plots of run outputs (PNG, matplotlib's Agg backend; no display needed)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

MAX_POINTS = 400_000
"""Time-space diagrams subsample to at most this many points."""


def agg_pyplot():
    """matplotlib.pyplot on the Agg backend (no display needed)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def time_space_diagram(fcd_parquet: Path, png: Path, *, wrap_length: float | None = None,
                       title: str = "", lane: str | None = None) -> Path:
    """Route position x [m] over time [s], coloured by speed [m/s]; rings wrap at their length."""
    import pandas as pd
    df = pd.read_parquet(fcd_parquet, columns=["time", "x", "speed", "lane"])
    if lane is not None:
        df = df[df["lane"] == lane]
    if len(df) > MAX_POINTS:
        df = df.sample(MAX_POINTS, random_state=0).sort_values("time")
    x = df["x"].to_numpy()
    if wrap_length:
        x = np.mod(x, wrap_length)
    plt = agg_pyplot()
    fig, ax = plt.subplots(figsize=(10, 5), dpi=110)
    sc = ax.scatter(df["time"], x, c=df["speed"], s=0.6, cmap="RdYlGn", vmin=0,
                    vmax=max(1.0, float(df["speed"].max())), rasterized=True, linewidths=0)
    fig.colorbar(sc, ax=ax, label="speed [m/s]")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("position on ring [m]" if wrap_length else "position along route [m]")
    ax.set_title(f"time-space diagram {title}".strip())
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)
    return png
