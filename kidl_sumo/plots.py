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


def _fcd_source(fcd: Path):
    """A pyarrow dataset over a run's FCD: a folder of parts or one Parquet file. Columns
    named the runtime's way (``time``, ``x``, ``speed``, ``lane``) or SUMO's."""
    import pyarrow.dataset as ds
    fcd = Path(fcd)
    if fcd.is_dir():
        files = sorted(str(p) for p in fcd.glob("part-*.parquet"))
        return ds.dataset(files, format="parquet")
    return ds.dataset(str(fcd), format="parquet")


_SUMO_NAMES = {"time": "timestep_time", "x": "vehicle_odometer", "speed": "vehicle_speed",
               "lane": "vehicle_lane"}


def read_time_space(fcd: Path, *, lane: str | None = None, max_points: int = MAX_POINTS,
                    batch_rows: int = 262_144) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(time [s], x [m], speed [m/s]) of at most ``max_points`` FCD rows, read batch by batch
    (only these columns; every k-th row kept), so memory stays flat however long the run."""
    import pyarrow.dataset as ds
    data = _fcd_source(fcd)
    names = set(data.schema.names)
    col = {k: (k if k in names else _SUMO_NAMES[k]) for k in _SUMO_NAMES}
    filt = (ds.field(col["lane"]) == lane) if lane is not None else None
    total = data.count_rows(filter=filt)
    stride = max(1, -(-total // max_points)) if total else 1
    out_t, out_x, out_v = [], [], []
    seen = 0
    for batch in data.to_batches(columns=[col["time"], col["x"], col["speed"]], filter=filt,
                                 batch_size=batch_rows):
        n = batch.num_rows
        if n == 0:
            continue
        first = (-seen) % stride
        idx = np.arange(first, n, stride)
        seen += n
        if idx.size == 0:
            continue
        take = batch.take(idx)
        out_t.append(take.column(0).to_numpy(zero_copy_only=False).astype(float))
        out_x.append(take.column(1).to_numpy(zero_copy_only=False).astype(float))
        out_v.append(take.column(2).to_numpy(zero_copy_only=False).astype(float))
    if not out_t:
        return np.empty(0), np.empty(0), np.empty(0)
    return np.concatenate(out_t), np.concatenate(out_x), np.concatenate(out_v)


def time_space_diagram(fcd_parquet: Path, png: Path, *, wrap_length: float | None = None,
                       title: str = "", lane: str | None = None) -> Path:
    """Route position x [m] over time [s], coloured by speed [m/s]; rings wrap at their length.

    ``fcd_parquet``: a folder of FCD parts or one Parquet file; only the drawn columns are
    read, in batches, downsampled to :data:`MAX_POINTS`."""
    t, x, v = read_time_space(fcd_parquet, lane=lane)
    if wrap_length:
        x = np.mod(x, wrap_length)
    plt = agg_pyplot()
    fig, ax = plt.subplots(figsize=(10, 5), dpi=110)
    ok = np.isfinite(v)
    sc = ax.scatter(t[ok], x[ok], c=v[ok], s=0.6, cmap="RdYlGn", vmin=0,
                    vmax=max(1.0, float(v[ok].max())) if ok.any() else 1.0, rasterized=True,
                    linewidths=0)
    fig.colorbar(sc, ax=ax, label="speed [m/s]")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("position on ring [m]" if wrap_length else "position along route [m]")
    ax.set_title(f"time-space diagram {title}".strip())
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)
    return png
