"""PNG plots of a stability report (paper, "Stability Analysis"): equilibrium curve and margins.

Input is the ``stability`` dict of :func:`kidl_train.stability.stability_report`; files are
written with matplotlib's Agg backend (no display needed).
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def _save(fig, path: str | Path) -> Path:
    """Lay out, write (folder created) and close a figure; return its path."""
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def _eq_arrays(report: dict[str, Any]) -> dict[str, np.ndarray]:
    eq = report.get("equilibria") or []
    return {k: np.array([e[k] for e in eq], dtype=float)
            for k in ("v", "s", "f_v", "f_s", "f_dv", "string_margin")}


def plot_stability(report: dict[str, Any], out_dir: str | Path, name: str = "model"
                   ) -> list[Path]:
    """Write ``<name>_equilibrium.png`` (s_e and time headway vs v_e) and
    ``<name>_string.png`` (string margin and the three derivatives vs v_e); return the paths."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    d = _eq_arrays(report)
    paths: list[Path] = []

    fig, ax = plt.subplots(figsize=(6, 4))
    if d["v"].size:
        ax.plot(d["v"], d["s"], "o-", ms=3, color="tab:blue", label="equilibrium gap $s_e$")
        ax2 = ax.twinx()
        with np.errstate(divide="ignore", invalid="ignore"):
            th = np.where(d["v"] > 0, d["s"] / d["v"], np.nan)
        ax2.plot(d["v"], th, "--", color="tab:gray", label="time headway $s_e/v_e$")
        ax2.set_ylabel("time headway [s]")
        ax2.set_ylim(0, min(10.0, np.nanmax(th) * 1.1) if np.isfinite(np.nanmax(th)) else 10)
    ax.set_xlabel("equilibrium speed $v_e$ [m/s]")
    ax.set_ylabel("equilibrium gap $s_e$ [m]")
    ax.set_title(f"{name}: equilibrium curve")
    ax.grid(alpha=0.3)
    paths.append(_save(fig, out / f"{name}_equilibrium.png"))

    fig, (ax, axd) = plt.subplots(2, 1, figsize=(6, 6), sharex=True)
    if d["v"].size:
        m = d["string_margin"]
        ax.axhline(0, color="k", lw=0.8)
        ax.plot(d["v"], m, "o-", ms=3, color="tab:red")
        ax.fill_between(d["v"], m, 0, where=m < 0, color="tab:red", alpha=0.2,
                        label="string unstable")
        ax.fill_between(d["v"], m, 0, where=m >= 0, color="tab:green", alpha=0.2,
                        label="string stable")
        ax.legend(loc="best", fontsize=8)
        axd.plot(d["v"], d["f_v"], label="$f_v$ [1/s]")
        axd.plot(d["v"], d["f_s"], label="$f_s$ [1/s$^2$]")
        axd.plot(d["v"], d["f_dv"], label="$f_{\\Delta v}$ [1/s]")
        axd.axhline(0, color="k", lw=0.8)
        axd.legend(loc="best", fontsize=8)
    mm = report.get("min_string_margin")
    ax.set_title(f"{name}: string margin $f_v^2-2f_s+2f_vf_{{\\Delta v}}$"
                 + (f" (min {mm:+.3g})" if mm is not None else ""))
    ax.set_ylabel("margin [1/s$^2$]")
    axd.set_xlabel("equilibrium speed $v_e$ [m/s]")
    axd.set_ylabel("derivative at equilibrium")
    ax.grid(alpha=0.3)
    axd.grid(alpha=0.3)
    paths.append(_save(fig, out / f"{name}_string.png"))
    return paths


def plot_margins_overlay(reports: dict[str, dict[str, Any]], path: str | Path) -> Path:
    """One plot of the string margin along v_e for several models (``{label: report}``)."""
    fig, ax = plt.subplots(figsize=(6.5, 4))
    ax.axhline(0, color="k", lw=0.8)
    for label, rep in reports.items():
        d = _eq_arrays(rep)
        if d["v"].size:
            ax.plot(d["v"], d["string_margin"], "-", label=label)
    ax.set_xlabel("equilibrium speed $v_e$ [m/s]")
    ax.set_ylabel("string margin [1/s$^2$]")
    ax.set_title("string-stability margin along the equilibrium curve")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return _save(fig, path)


def plot_theta_sweep(thetas: Sequence[float], errors: Sequence[float],
                     margins: Sequence[float | None], path: str | Path,
                     chosen: float | None = None, error_label: str = "test WMAPE vs votes"
                     ) -> Path:
    """Error (left axis) and minimum string margin (right axis) against theta_str."""
    fig, ax = plt.subplots(figsize=(6.5, 4))
    ax.plot(thetas, errors, "o-", color="tab:blue")
    ax.set_xlabel(r"string-stability weight $\theta_{str}$")
    ax.set_ylabel(error_label, color="tab:blue")
    ax2 = ax.twinx()
    mm = [np.nan if m is None else m for m in margins]
    ax2.plot(thetas, mm, "s-", color="tab:red")
    ax2.axhline(0, color="tab:red", lw=0.8, ls=":")
    ax2.set_ylabel("min string margin [1/s$^2$]", color="tab:red")
    if chosen is not None:
        ax.axvline(chosen, color="k", ls="--", lw=0.8)
        ax.set_title(rf"$\theta_{{str}}$ sweep (chosen {chosen:g})")
    ax.grid(alpha=0.3)
    return _save(fig, path)


__all__ = ["plot_stability", "plot_margins_overlay", "plot_theta_sweep"]
