"""Driver profiles: cautious, normal and aggressive KIDL models compared (issue: driver profiles).

Pure numerics first (:func:`profile_curves`, :func:`ordering_exceptions`, :func:`free_road_speed`),
then the report (:func:`write_profile_report`): equilibrium gaps s_e(v) and net time headways
s_e / v of the three profiles on one plot, the ordering cautious > normal > aggressive checked
at every speed with every exception listed, desired free-road speeds, string margins, and the
replay errors of each profile on each real dataset.
"""
from __future__ import annotations

import logging
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from kidl_sumo.files import write_json_atomic
from kidl_sumo.equilibrium import equilibria
from kidl_sumo.model import CarFollowingModel, load_model

log = logging.getLogger(__name__)

PROFILE_ORDER = ("cautious", "normal", "aggressive")
"""Expected order of equilibrium gaps, largest first."""
DEFAULT_PROFILE_MODELS = {"cautious": "models/kidl-cautious.pt", "normal": "models/kidl.pt",
                          "aggressive": "models/kidl-aggressive.pt"}
SPEEDS = np.round(np.arange(1.0, 35.01, 0.5), 3)
"""Speeds where the profiles are compared [m/s]."""
ORDER_TOLERANCE = 0.0
"""s_e of the more cautious profile must exceed the next one by more than this [m]."""


@dataclass
class ProfileCurves:
    """Equilibrium curve and stability quantities of one model over :data:`SPEEDS`."""

    name: str
    v: np.ndarray  # [m/s]
    s_e: np.ndarray  # [m], nan where no equilibrium
    margin: np.ndarray  # string margin [1/s^2]
    free_speed: float  # desired free-road speed [m/s]

    @property
    def headway(self) -> np.ndarray:
        """Net time headway s_e / v [s]."""
        return self.s_e / self.v


def free_road_speed(model: CarFollowingModel) -> float:
    """Speed [m/s] where the free-road acceleration a(v, s_max, 0) reaches 0.

    ``inf`` when the model still accelerates at the top of its speed domain (the vType's
    maxSpeed then caps it), ``nan`` when it decelerates everywhere."""
    lo, hi = model.domain.v
    v = np.linspace(lo, hi, 801)
    s_free, dv_free = model.free_road_input()
    a = model.predict(v, np.full_like(v, s_free), np.full_like(v, dv_free))
    idx = np.nonzero((a[:-1] > 0) & (a[1:] <= 0))[0]
    if not idx.size:
        return float("inf") if a[-1] > 0 else float("nan")
    a0, a1 = a[idx[0]], a[idx[0] + 1]
    return float(v[idx[0]] + (v[idx[0] + 1] - v[idx[0]]) * a0 / (a0 - a1))


def profile_curves(name: str, model: CarFollowingModel, speeds: np.ndarray = SPEEDS
                   ) -> ProfileCurves:
    eqs = equilibria(model, speeds)
    return ProfileCurves(name=name, v=np.asarray(speeds, dtype=float),
                         s_e=np.array([e.s for e in eqs]),
                         margin=np.array([e.string_margin for e in eqs]),
                         free_speed=free_road_speed(model))


def ordering_exceptions(curves: list[ProfileCurves], tolerance: float = ORDER_TOLERANCE
                        ) -> list[dict[str, Any]]:
    """Every speed where s_e does not strictly decrease along ``curves`` (cautious first)."""
    out: list[dict[str, Any]] = []
    for a, b in zip(curves[:-1], curves[1:]):
        for v, sa, sb in zip(a.v, a.s_e, b.s_e):
            if not (np.isfinite(sa) and np.isfinite(sb)):
                which = " and ".join(c.name for c, s in ((a, sa), (b, sb)) if not np.isfinite(s))
                out.append({"v": float(v), "pair": f"{a.name} > {b.name}", "s_a": float(sa),
                            "s_b": float(sb), "reason": f"no equilibrium of {which} inside the "
                            f"gap domain (s_e above its top) at this speed; the other's s_e "
                            f"is {sb if np.isfinite(sb) else sa:.1f} m"})
            elif not sa > sb + tolerance:
                out.append({"v": float(v), "pair": f"{a.name} > {b.name}", "s_a": float(sa),
                            "s_b": float(sb), "reason": f"s_e {sa:.2f} <= {sb:.2f} m"})
    return out


@dataclass
class ProfileReportConfig:
    models: dict[str, Path] = field(default_factory=lambda: {
        k: Path(v) for k, v in DEFAULT_PROFILE_MODELS.items()})
    out: Path = Path("reports/profiles")
    replay: bool = True  # replay errors on the real datasets (data/trajectories)
    seed: int = 0
    progress: bool = True  # progress bar of the replay (shown on a terminal only)


def replay_errors(models: dict[str, CarFollowingModel], seed: int = 0,
                  progress: bool = True) -> pd.DataFrame:
    """Spacing RMSE, speed RMSE, WMAPE and collisions of each profile on each dataset's test
    split (the splits of ``kidl-train evaluate``)."""
    from .evaluate import EvalConfig, contract_driver, load_datasets
    from .replay import replay
    from tqdm import tqdm

    from .trajectories import PairBatch
    splits, _ = load_datasets(EvalConfig(seed=seed))
    rows = []
    bar = tqdm(total=len(splits) * len(models), desc="profile replay", unit="run",
               disable=None if progress else True)
    for data, parts in splits.items():
        batch = PairBatch.from_pairs(parts["test"])
        for name, model in models.items():
            bar.update(1)
            metrics, _ = replay(batch, contract_driver(model))
            p = metrics.pooled
            rows.append({"profile": name, "dataset": data, "spacing_rmse": p["spacing_rmse"],
                         "speed_rmse": p["speed_rmse"], "wmape": p["wmape"],
                         "collisions": p["collisions"], "pairs": p["pairs"]})
    bar.close()
    return pd.DataFrame(rows)


def _speed(v: float, speeds: np.ndarray) -> str:
    return f"> {speeds[-1]:g} m/s" if v == float("inf") else f"{v:.1f} m/s"


def _plot(curves: list[ProfileCurves], png: Path) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colours = {"cautious": "tab:blue", "normal": "tab:green", "aggressive": "tab:red"}
    fig, (ax1, ax2, ax3) = plt.subplots(1, 3, figsize=(15, 4.2), dpi=110)
    for c in curves:
        col = colours.get(c.name)
        ax1.plot(c.v, c.s_e, label=f"{c.name} (free speed {_speed(c.free_speed, c.v)})",
                 color=col)
        ax2.plot(c.v, c.headway, label=c.name, color=col)
        ax3.plot(c.v, c.margin, label=c.name, color=col)
    ax1.set(xlabel="equilibrium speed v_e [m/s]", ylabel="equilibrium gap s_e [m]",
            title="equilibrium gap curves")
    ax2.set(xlabel="v_e [m/s]", ylabel="net time headway s_e / v_e [s]", title="time headway")
    ax2.set_ylim(0, min(6.0, float(np.nanmax([np.nanmax(c.headway) for c in curves])) + 0.5))
    ax3.axhline(0, color="k", lw=0.6)
    ax3.set(xlabel="v_e [m/s]", ylabel="f_v^2 - 2 f_s + 2 f_v f_dv [1/s^2]",
            title="string-stability margin")
    for ax in (ax1, ax2, ax3):
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)
    return png


def write_profile_report(cfg: ProfileReportConfig) -> dict[str, Any]:
    """Write ``profiles.md``, ``profiles.png``, ``profile_curves.csv`` (+ replay CSV) to out."""
    cfg.out.mkdir(parents=True, exist_ok=True)
    models = {name: load_model(cfg.models[name]) for name in PROFILE_ORDER}
    curves = [profile_curves(name, models[name]) for name in PROFILE_ORDER]
    exceptions = ordering_exceptions(curves)
    png = _plot(curves, cfg.out / "profiles.png")
    pd.DataFrame({"v": curves[0].v, **{f"s_e_{c.name}": c.s_e for c in curves},
                  **{f"headway_{c.name}": c.headway for c in curves},
                  **{f"margin_{c.name}": c.margin for c in curves}}
                 ).to_csv(cfg.out / "profile_curves.csv", index=False)
    lines = ["# Driver profiles: cautious, normal, aggressive", "",
             "Three KIDL models distilled from style-conditioned LLM labels (the system message "
             "names the driver style; everything else is the normal prompt). Made by "
             "`kidl-train profiles --out reports/profiles`.", "",
             f"![profiles]({png.name})", "",
             "| profile | model | style (card) | free-road speed | s_e at 10 / 20 / 30 "
             "m/s [m] | headway at 20 m/s [s] | min string margin [1/s^2] | string stable | "
             "monotonicity violations |",
             "| --- | --- | --- | ---: | --- | ---: | ---: | --- | ---: |"]
    for c in curves:
        m = models[c.name]
        stab = m.card.stability or {}
        at = {v: c.s_e[np.argmin(np.abs(c.v - v))] for v in (10, 20, 30)}
        lines.append(
            f"| {c.name} | `{Path(cfg.models[c.name]).name}` | {m.card.style} | "
            f"{_speed(c.free_speed, np.array([m.domain.v[1]]))} | {at[10]:.1f} / {at[20]:.1f} / {at[30]:.1f} | "
            f"{c.headway[np.argmin(np.abs(c.v - 20))]:.2f} | "
            f"{np.nanmin(c.margin):+.4f} | {stab.get('string_stable')} | "
            f"{stab.get('monotonicity_violation_share')} |")
    lines += ["", f"Ordering cautious > normal > aggressive of s_e over {len(SPEEDS)} speeds "
                  f"({SPEEDS[0]:g}-{SPEEDS[-1]:g} m/s): "
                  + ("holds at every speed." if not exceptions else
                     f"**{len(exceptions)} exceptions**:"), ""]
    for e in exceptions:
        lines.append(f"- v = {e['v']:g} m/s, {e['pair']}: {e['reason']}")
    result: dict[str, Any] = {"ordering_exceptions": exceptions,
                              "free_speeds": {c.name: c.free_speed for c in curves},
                              "min_margins": {c.name: float(np.nanmin(c.margin))
                                              for c in curves}}
    if cfg.replay:
        errors = replay_errors(models, cfg.seed, cfg.progress)
        errors.to_csv(cfg.out / "profile_replay.csv", index=False)
        best = errors.loc[errors.groupby("dataset")["spacing_rmse"].idxmin()]
        lines += ["", "## Replay on real trajectories (test splits of `kidl-train evaluate`)",
                  "", "| dataset | " + " | ".join(f"{p} spacing RMSE [m]" for p in PROFILE_ORDER)
                  + " | best fit |", "| --- |" + " ---: |" * len(PROFILE_ORDER) + " --- |"]
        for data in errors["dataset"].unique():
            sub = errors[errors["dataset"] == data].set_index("profile")
            lines.append(f"| {data} | " + " | ".join(
                f"{sub.loc[p, 'spacing_rmse']:.2f} ({int(sub.loc[p, 'collisions'])} coll.)"
                for p in PROFILE_ORDER) + f" | {best[best['dataset'] == data]['profile'].iloc[0]} |")
        result["best_fit"] = dict(zip(best["dataset"], best["profile"]))
    (cfg.out / "profiles.md").write_text("\n".join(lines) + "\n")
    write_json_atomic(cfg.out / "profiles.json", result, indent=2, default=float)
    return result
