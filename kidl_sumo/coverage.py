"""Where a model's labels are, and where a run feeds it inputs (pure numerics, no SUMO).

A KIDL model is only as good as its labels around the inputs it sees. This module stores the
label coverage in the model card and compares a run's inputs with it:

* :class:`Coverage`: occupancy grids of the training label scenarios over fixed bins, as
  2-D counts of ``(s, dv)`` and ``(v, dv)``. ``kidl-train fit`` writes it into the card
  (``metadata["coverage"]``, see :meth:`Coverage.to_dict`); an input row ``[v, s, dv]`` is
  *covered* when its ``(s, dv)`` cell and its ``(v, dv)`` cell both hold at least one label.
* :class:`InputHistogram`: accumulates the inputs a run gives a model over the same bins
  (one ``np.searchsorted`` per column and one ``np.bincount`` per step), counts the rows
  beyond the grid, gives the exact share outside the coverage, and draws (s, dv) and (v, dv)
  over the coverage region (:meth:`InputHistogram.plot`).

Runtime integration (one histogram per model; ``x`` the model inputs ``[v, s, dv]`` of a step,
*before* clamping into the domain)::

    from kidl_sumo.coverage import Coverage, InputHistogram
    cov = Coverage.from_metadata(model.card.metadata)   # None: the card has no coverage
    hist = InputHistogram(cov.bins if cov else DEFAULT_BINS)
    ...  # every step
    hist.add(x)                                         # x: np.ndarray [N, 3]
    ...  # at the end
    summary["inputs_outside_label_coverage"] = hist.share_outside(cov)  # None without cov
    summary["model_inputs"] = hist.summary(cov)          # counts, shares, bins (strict JSON)
    hist.plot(run_dir / "model_inputs.png", cov, title=model.name)

Units: ``v`` [m/s], ``s`` net gap [m], ``dv = v - v_leader`` [m/s].
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

COVERAGE_VERSION = 1
"""Layout version of ``metadata["coverage"]``."""


def _edges(*pieces: np.ndarray) -> list[float]:
    return sorted({round(float(x), 6) for p in pieces for x in p})


DEFAULT_BINS: dict[str, list[float]] = {
    # [m/s] follower speed: 2.5 m/s cells
    "v": _edges(np.arange(0.0, 40.01, 2.5)),
    # [m] net gap: fine near the leader, coarse far away (traffic domain up to 250 m)
    "s": _edges(np.arange(0.0, 10.0, 1.0), np.arange(10.0, 30.0, 2.5), np.arange(30.0, 60.0, 5.0),
                np.arange(60.0, 100.0, 10.0), np.arange(100.0, 250.01, 25.0)),
    # [m/s] approach rate: 1 m/s cells inside the paper's [-5, 5], wider outside (to +-40)
    "dv": _edges(np.arange(-5.0, 5.01, 1.0), [-40, -30, -20, -15, -10, -7.5],
                 [7.5, 10, 15, 20, 30, 40]),
}
"""Fixed bin edges of the grids (shared by the card and the run histograms)."""

_COLS = {"v": 0, "s": 1, "dv": 2}


def _cells(x: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Cell index of each value (0..len(edges)-2), -1 outside ``[edges[0], edges[-1]]``."""
    idx = np.searchsorted(edges, x, side="right") - 1
    idx = np.where(x == edges[-1], len(edges) - 2, idx)  # the top edge belongs to the last cell
    return np.where((x < edges[0]) | (x > edges[-1]) | ~np.isfinite(x), -1, idx)


def _grid(x: np.ndarray, a: str, b: str, bins: dict[str, np.ndarray]) -> tuple[np.ndarray, int]:
    """2-D counts over ``(a, b)`` (shape [len(a)-1, len(b)-1]) and the rows outside the grid."""
    ea, eb = bins[a], bins[b]
    ia, ib = _cells(x[:, _COLS[a]], ea), _cells(x[:, _COLS[b]], eb)
    ok = (ia >= 0) & (ib >= 0)
    na, nb = len(ea) - 1, len(eb) - 1
    counts = np.bincount(ia[ok] * nb + ib[ok], minlength=na * nb).reshape(na, nb)
    return counts, int((~ok).sum())


def _as_rows(x: Any) -> np.ndarray:
    x = np.asarray(x, dtype=np.float64)
    if x.ndim != 2 or x.shape[1] != 3:
        raise ValueError(f"inputs must be rows [v, s, dv] of shape [N, 3], got {x.shape}")
    return x


@dataclass
class Coverage:
    """Label occupancy grids: ``s_dv[i, j]`` label scenarios with s in cell i and dv in cell j;
    ``v_dv`` likewise for (v, dv). ``bins`` are the edges (see :data:`DEFAULT_BINS`)."""

    bins: dict[str, np.ndarray]
    s_dv: np.ndarray
    v_dv: np.ndarray
    n_labels: int
    source: str = ""
    min_count: int = 1  # a cell is covered when it holds at least this many labels

    @classmethod
    def from_inputs(cls, x: Any, bins: dict[str, list[float]] | None = None, source: str = "",
                    min_count: int = 1) -> "Coverage":
        """Coverage of label inputs ``x[N, 3] = [v, s, dv]`` (one row per scenario)."""
        x = _as_rows(x)
        b = {k: np.asarray(v, dtype=np.float64) for k, v in (bins or DEFAULT_BINS).items()}
        s_dv, _ = _grid(x, "s", "dv", b)
        v_dv, _ = _grid(x, "v", "dv", b)
        return cls(bins=b, s_dv=s_dv, v_dv=v_dv, n_labels=int(len(x)), source=source,
                   min_count=min_count)

    def covered(self, x: Any) -> np.ndarray:
        """Bool per row: both its (s, dv) and (v, dv) cells hold >= ``min_count`` labels."""
        x = _as_rows(x)
        out = np.ones(len(x), dtype=bool)
        for grid, (a, b) in ((self.s_dv, ("s", "dv")), (self.v_dv, ("v", "dv"))):
            ia, ib = _cells(x[:, _COLS[a]], self.bins[a]), _cells(x[:, _COLS[b]], self.bins[b])
            ok = (ia >= 0) & (ib >= 0)
            hit = np.zeros(len(x), dtype=bool)
            hit[ok] = grid[ia[ok], ib[ok]] >= self.min_count
            out &= hit
        return out

    def covered_share(self, grid: str = "s_dv") -> float:
        """Share of the cells of one grid that hold labels [-]."""
        g = getattr(self, grid)
        return float((g >= self.min_count).mean())

    def extent(self) -> dict[str, list[float]]:
        """Smallest box [lo, hi] per input holding every covered cell."""
        out: dict[str, list[float]] = {}
        for grid, a, b in ((self.s_dv, "s", "dv"), (self.v_dv, "v", "dv")):
            rows, cols = np.nonzero(grid >= self.min_count)
            if rows.size:
                out[a] = [float(self.bins[a][rows.min()]), float(self.bins[a][rows.max() + 1])]
                lo = float(self.bins[b][cols.min()])
                hi = float(self.bins[b][cols.max() + 1])
                old = out.get(b, [lo, hi])
                out[b] = [min(lo, old[0]), max(hi, old[1])]
        return out

    def to_dict(self) -> dict[str, Any]:
        """Strict-JSON form stored as ``metadata["coverage"]`` of a model card."""
        return {"version": COVERAGE_VERSION, "source": self.source,
                "n_labels": self.n_labels, "min_count": self.min_count,
                "bins": {k: [float(e) for e in v] for k, v in self.bins.items()},
                "s_dv": self.s_dv.astype(int).tolist(), "v_dv": self.v_dv.astype(int).tolist(),
                "rule": "a row [v, s, dv] is covered when its (s, dv) and (v, dv) cells both "
                        "hold >= min_count label scenarios"}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "Coverage":
        bins = {k: np.asarray(v, dtype=np.float64) for k, v in d["bins"].items()}
        cov = cls(bins=bins, s_dv=np.asarray(d["s_dv"], dtype=np.int64),
                  v_dv=np.asarray(d["v_dv"], dtype=np.int64), n_labels=int(d["n_labels"]),
                  source=str(d.get("source", "")), min_count=int(d.get("min_count", 1)))
        for grid, a, b in ((cov.s_dv, "s", "dv"), (cov.v_dv, "v", "dv")):
            if grid.shape != (len(bins[a]) - 1, len(bins[b]) - 1):
                raise ValueError(f"coverage grid shape {grid.shape} does not match its bins")
        return cov

    @classmethod
    def from_metadata(cls, metadata: dict[str, Any]) -> "Coverage | None":
        """The coverage of a model card's metadata, None if the card has none."""
        d = metadata.get("coverage") if isinstance(metadata, dict) else None
        return cls.from_dict(d) if d else None


@dataclass
class InputHistogram:
    """Counts of the inputs a run feeds a model, over fixed bins (see module docstring).

    Keeps one 3-D count grid over (v, s, dv) (about 10,000 cells), so the share outside a
    coverage is exact; the 2-D histograms are its sums.
    """

    bins: dict[str, Any] = field(default_factory=lambda: dict(DEFAULT_BINS))
    n: int = 0  # rows added
    n_outside_grid: int = 0  # rows with some input beyond the bin edges (or not finite)

    def __post_init__(self) -> None:
        self.bins = {k: np.asarray(v, dtype=np.float64) for k, v in self.bins.items()}
        self._shape = tuple(len(self.bins[k]) - 1 for k in ("v", "s", "dv"))
        self.counts = np.zeros(self._shape, dtype=np.int64)

    def add(self, x: Any) -> None:
        """Accumulate one batch of model inputs ``x[N, 3] = [v, s, dv]``."""
        x = _as_rows(x)
        if not len(x):
            return
        iv, is_, id_ = (_cells(x[:, _COLS[k]], self.bins[k]) for k in ("v", "s", "dv"))
        ok = (iv >= 0) & (is_ >= 0) & (id_ >= 0)
        _, ns, nd = self._shape
        flat = (iv[ok] * ns + is_[ok]) * nd + id_[ok]
        self.counts += np.bincount(flat, minlength=self.counts.size).reshape(self._shape)
        self.n += len(x)
        self.n_outside_grid += int(len(x) - ok.sum())

    @property
    def s_dv(self) -> np.ndarray:
        """Counts over (s, dv) [len(s)-1, len(dv)-1]."""
        return self.counts.sum(axis=0)

    @property
    def v_dv(self) -> np.ndarray:
        """Counts over (v, dv) [len(v)-1, len(dv)-1]."""
        return self.counts.sum(axis=1)

    def share_outside(self, coverage: Coverage | None) -> float | None:
        """Share of the rows added that are not covered by ``coverage`` (rows beyond the grid
        count as outside); None without a coverage or before any row."""
        if coverage is None or self.n == 0:
            return None
        if any(not np.array_equal(self.bins[k], coverage.bins[k]) for k in _COLS):
            raise ValueError("histogram and coverage use different bins")
        ok_sd = coverage.s_dv >= coverage.min_count  # [s, dv]
        ok_vd = coverage.v_dv >= coverage.min_count  # [v, dv]
        covered = ok_vd[:, None, :] & ok_sd[None, :, :]
        inside = int(self.counts[covered].sum())
        return float((self.n - inside) / self.n)

    def summary(self, coverage: Coverage | None = None) -> dict[str, Any]:
        """Strict-JSON summary: rows, rows beyond the grid, share outside the coverage."""
        return {"rows": self.n, "rows_outside_grid": self.n_outside_grid,
                "share_outside_label_coverage": self.share_outside(coverage),
                "bins": {k: [float(e) for e in v] for k, v in self.bins.items()}}

    def plot(self, png: str | Path, coverage: Coverage | None = None, title: str = "") -> Path:
        """2-D histograms of (s, dv) and (v, dv) of the inputs, over the coverage region."""
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.collections import LineCollection
        from matplotlib.colors import LogNorm

        png = Path(png)
        png.parent.mkdir(parents=True, exist_ok=True)
        fig, axes = plt.subplots(1, 2, figsize=(12, 4.6), dpi=110)
        share = self.share_outside(coverage)
        for ax, name, (a, b) in zip(axes, ("s_dv", "v_dv"), (("s", "dv"), ("v", "dv"))):
            ea, eb = self.bins[a], self.bins[b]
            counts = getattr(self, name).astype(float)
            if coverage is not None:
                cov = getattr(coverage, name) >= coverage.min_count
                ax.pcolormesh(eb, ea, np.where(cov, 1.0, np.nan), cmap="Greys", vmin=0,
                              vmax=4, shading="flat")
            if counts.max() > 0:
                mesh = ax.pcolormesh(eb, ea, np.where(counts > 0, counts, np.nan),
                                     norm=LogNorm(vmin=1, vmax=counts.max()), cmap="viridis",
                                     shading="flat")
                fig.colorbar(mesh, ax=ax, label="model inputs per cell")
            if coverage is not None:
                ax.add_collection(LineCollection(_outline((counts > 0) & ~cov, ea, eb),
                                                 colors="tab:red", linewidths=1.2))
            ax.set_xlabel("approach rate dv = v - v_leader [m/s]")
            ax.set_ylabel("net gap s [m]" if a == "s" else "speed v [m/s]")
            ax.set_title(f"({a}, {b}): grey = labels; red = inputs where no label is")
        head = title + ": " if title else ""
        fig.suptitle(f"{head}{self.n:,} model inputs; "
                     + ("no label coverage in the card" if share is None else
                        f"{100 * share:.2f}% outside the label coverage")
                     + (f"; {self.n_outside_grid:,} beyond the grid" if self.n_outside_grid else ""))
        fig.tight_layout()
        fig.savefig(png)
        plt.close(fig)
        return png


def _outline(mask: np.ndarray, ea: np.ndarray, eb: np.ndarray) -> list[list[tuple[float, float]]]:
    """Line segments (x = b edges, y = a edges) around the True cells of ``mask[a, b]``."""
    m = np.pad(mask, 1)
    segs = []
    for i, j in zip(*np.nonzero(mask)):
        y0, y1, x0, x1 = ea[i], ea[i + 1], eb[j], eb[j + 1]
        if not m[i, j + 1]:
            segs.append([(x0, y0), (x1, y0)])
        if not m[i + 2, j + 1]:
            segs.append([(x0, y1), (x1, y1)])
        if not m[i + 1, j]:
            segs.append([(x0, y0), (x0, y1)])
        if not m[i + 1, j + 2]:
            segs.append([(x1, y0), (x1, y1)])
    return segs


def coverage_lines(metadata: dict[str, Any]) -> list[str]:
    """Text lines for ``kidl-sumo inspect``: what the card's label coverage spans."""
    cov = Coverage.from_metadata(metadata)
    if cov is None:
        return ["coverage:      none in the card (fitted before coverage was recorded)"]
    ext = cov.extent()
    span = ", ".join(f"{k} [{ext[k][0]:g}, {ext[k][1]:g}]" for k in ("v", "s", "dv") if k in ext)
    return [f"coverage:      {cov.n_labels} label scenarios ({cov.source}); cells with labels: "
            f"{100 * cov.covered_share('s_dv'):.0f}% of the (s, dv) grid, "
            f"{100 * cov.covered_share('v_dv'):.0f}% of the (v, dv) grid; span {span}"]


__all__ = ["COVERAGE_VERSION", "DEFAULT_BINS", "Coverage", "InputHistogram", "coverage_lines"]
