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


def _fcd_files(fcd: Path) -> list[Path]:
    """The Parquet files of a run's FCD: the closed parts of a folder, or one file."""
    fcd = Path(fcd)
    return sorted(fcd.glob("part-*.parquet")) if fcd.is_dir() else [fcd]


_SUMO_NAMES = {"time": "timestep_time", "x": "vehicle_odometer", "speed": "vehicle_speed",
               "lane": "vehicle_lane"}


def _iter_batches(files: list[Path], columns: list[str], batch_rows: int):
    """Record batches of only ``columns``, one file and row group at a time (no readahead)."""
    import pyarrow.parquet as pq
    for path in files:
        f = pq.ParquetFile(path)
        names = set(f.schema_arrow.names)
        cols = [c if c in names else _SUMO_NAMES.get(c, c) for c in columns]
        yield from f.iter_batches(batch_size=batch_rows, columns=cols, use_threads=False)


def read_time_space(fcd: Path, *, lane: str | None = None, max_points: int = MAX_POINTS,
                    batch_rows: int = 65_536) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(time [s], x [m], speed [m/s]) of at most ``max_points`` FCD rows, read batch by batch
    (only these columns; every k-th row kept), so memory stays flat however long the run."""
    import pyarrow.compute as pc
    import pyarrow.parquet as pq
    files = _fcd_files(fcd)
    columns = ["time", "x", "speed"] + (["lane"] if lane is not None else [])
    if lane is None:
        total = sum(pq.ParquetFile(p).metadata.num_rows for p in files)
    else:
        total = sum(int(pc.sum(pc.equal(b.column(0), lane)).as_py() or 0)
                    for b in _iter_batches(files, ["lane"], batch_rows))
    stride = max(1, -(-total // max_points)) if total else 1
    out: list[list[np.ndarray]] = [[], [], []]
    seen = 0
    for batch in _iter_batches(files, columns, batch_rows):
        if lane is not None:
            batch = batch.filter(pc.equal(batch.column(3), lane))
        n = batch.num_rows
        if n == 0:
            continue
        idx = np.arange((-seen) % stride, n, stride)
        seen += n
        if idx.size:
            for j in range(3):
                out[j].append(batch.column(j).take(idx).to_numpy(zero_copy_only=False)
                              .astype(float))
    if not out[0]:
        return np.empty(0), np.empty(0), np.empty(0)
    t, x, v = (np.concatenate(o) for o in out)
    return t, x, v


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
