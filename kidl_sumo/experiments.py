"""The paper's stability experiments run in SUMO: the 100-vehicle platoon and the Sugiyama ring.

Both write their own route files into the run directory (on the shipped networks), run them
through :func:`kidl_sumo.runner.run_scenario` and analyse the FCD.
"""
from __future__ import annotations

import logging
import math
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from .equilibrium import equilibria
from .files import write_json_atomic
from .plots import agg_pyplot
from .errors import UserInputError
from .model import CarFollowingModel, load_model
from .outputs import read_fcd
from .runner import RunConfig, run_scenario
from .stringtest import STRING_TOLERANCE, leader_speed_profile, string_verdict

log = logging.getLogger(__name__)

NETWORKS = Path(__file__).resolve().parents[1] / "networks"
PLATOON_NET = NETWORKS / "straight_20km.net.xml"
PLATOON_EDGE = "road"
VEHICLE_LENGTH = 5.0
"""Length of every experiment vehicle [m]."""
MIN_GAP = 2.0
"""SUMO minGap of experiment vehicles [m] (only used to read gaps back; the model sets gaps)."""
MARGIN_NEAR_ZERO = 0.005
"""|theoretical margin| below this [1/s^2] is too close to 0 to predict a verdict firmly."""
RING_NETS = {230: NETWORKS / "ring_230.net.xml", 1000: NETWORKS / "ring_1000.net.xml"}


def _vtype(model_path: Path, vid: str = "kidl") -> str:
    return (f'<vType id="{vid}" length="{VEHICLE_LENGTH}" minGap="{MIN_GAP}" maxSpeed="60" '
            f'accel="5" decel="5" emergencyDecel="9" speedDev="0" '
            f'carFollowModel="IDM"><param key="kidl.model" value="{model_path}"/></vType>')


def _write_cfg(folder: Path, name: str, net: Path, end: float) -> Path:
    cfg = folder / f"{name}.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{net.resolve()}"/>'
                   f'<route-files value="{name}.rou.xml"/></input>'
                   f'<time><end value="{end:g}"/></time></configuration>\n')
    return cfg


def theoretical_margin(model: CarFollowingModel, v_e: float) -> tuple[float, str]:
    """String margin at v_e [1/s^2] from the model card's report, else by finite differences."""
    stab = model.card.stability or {}
    eq = [e for e in stab.get("equilibria", []) if e.get("string_margin") is not None]
    if len(eq) >= 2:
        v = np.array([e["v"] for e in eq])
        m = np.array([e["string_margin"] for e in eq])
        order = np.argsort(v)
        if v.min() <= v_e <= v.max():
            return float(np.interp(v_e, v[order], m[order])), "model card"
    e = equilibria(model, np.array([v_e]))[0]
    return e.string_margin, "finite differences"


# ------------------------------------------------------------------------------ platoon ---
@dataclass
class PlatoonConfig:
    """The 100-vehicle platoon disturbance test (KIDL paper, after Zhang et al. 2024)."""

    model: Path
    speeds: list[float]  # equilibrium speeds v_e to test [m/s]
    out: Path
    vehicles: int = 100
    duration: float = 100.0  # [s]
    tolerance: float = STRING_TOLERANCE  # [m/s]
    seed: int = 42
    plots: bool = True
    keep_runs: bool = False  # keep each v_e's route, sumocfg, summary.json and norms.npz
    progress: bool = False  # a tqdm bar over the speeds, on stderr


def write_platoon_scenario(folder: Path, model_path: Path, v_e: float, s_e: float,
                           vehicles: int, duration: float) -> Path:
    """Route file: leader + followers at gap s_e [m], all at v_e [m/s], on the straight road."""
    import sumolib
    road = sumolib.net.readNet(str(PLATOON_NET)).getEdge(PLATOON_EDGE).getLength()
    spacing = s_e + VEHICLE_LENGTH
    x_lead = (vehicles - 1) * spacing + VEHICLE_LENGTH + 1.0
    needed = x_lead + v_e * duration + 10.0
    if needed > road:
        raise UserInputError(PLATOON_NET, f"platoon needs {needed:.0f} m of road (v_e {v_e:g} "
                                          f"m/s, s_e {s_e:.1f} m, {vehicles} vehicles, "
                                          f"{duration:g} s) but the road is {road:.0f} m")
    folder.mkdir(parents=True, exist_ok=True)
    lines = ["<routes>", _vtype(model_path),
             f'<vType id="leader" length="{VEHICLE_LENGTH}" minGap="{MIN_GAP}" maxSpeed="60" '
             f'accel="5" decel="5" speedDev="0"/>',
             f'<route id="road" edges="{PLATOON_EDGE}"/>']
    for i in range(vehicles):
        vtype = "leader" if i == 0 else "kidl"
        lines.append(f'<vehicle id="p{i:03d}" type="{vtype}" route="road" depart="0" '
                     f'departPos="{x_lead - i * spacing:.4f}" departSpeed="{v_e:.6f}" '
                     f'insertionChecks="none"/>')
    lines.append("</routes>")
    (folder / "platoon.rou.xml").write_text("\n".join(lines) + "\n")
    return _write_cfg(folder, "platoon", PLATOON_NET, duration)


def platoon_speeds(fcd: pd.DataFrame, vehicles: int) -> tuple[np.ndarray, np.ndarray]:
    """(times [s], speeds [vehicles, times]) from an FCD table, row 0 = leader."""
    wide = fcd.pivot_table(index="id", columns="time", values="speed")
    wide = wide.reindex([f"p{i:03d}" for i in range(vehicles)])
    return wide.columns.to_numpy(dtype=float), wide.to_numpy()


def run_platoon(cfg: PlatoonConfig) -> list[dict[str, Any]]:
    """Run the disturbance test at every v_e; write results.json/csv and PNGs into cfg.out."""
    model_path = Path(cfg.model).resolve()
    model = load_model(model_path)
    cfg.out.mkdir(parents=True, exist_ok=True)
    results: list[dict[str, Any]] = []
    eqs = equilibria(model, np.asarray(cfg.speeds, dtype=float))
    items: Any = list(zip(cfg.speeds, eqs))
    if cfg.progress:
        from tqdm import tqdm
        items = tqdm(items, unit="v_e", desc=f"platoon {model.name}")
    for v_e, eq in items:
        if cfg.progress:
            items.set_postfix_str(f"v_e {v_e:g} m/s")
        row: dict[str, Any] = {"model": model.name, "v_e": v_e}
        margin, source = theoretical_margin(model, v_e)
        row.update({"s_e": eq.s, "margin": margin, "margin_source": source,
                    "margin_fd": eq.string_margin, "predicted_stable": bool(margin > 0)})
        if not eq.exists:
            row.update(verdict="no equilibrium", stable=None, agrees=None,
                       note=f"a({v_e:g}, s, 0) has no zero crossing in the gap domain")
            results.append(row)
            continue
        if v_e <= 1.5:
            row.update(verdict="skipped", stable=None, agrees=None,
                       note="v_e must exceed the 1.5 m/s disturbance")
            results.append(row)
            continue
        folder = cfg.out / f"v{v_e:g}"
        work = folder if cfg.keep_runs else Path(tempfile.mkdtemp(prefix="kidl-platoon-"))
        scen = write_platoon_scenario(work, model_path, v_e, eq.s, cfg.vehicles, cfg.duration)
        # the model path is the user's choice (--model), not a scenario's: pass it as such
        summary = run_scenario(RunConfig(sumocfg=scen, out=work, seed=cfg.seed, plots=False,
                                         model=model_path,
                                         scripted={"p000": leader_speed_profile(v_e)}))
        t, speeds = platoon_speeds(read_fcd(work), cfg.vehicles)
        verdict = string_verdict(speeds, v_e, cfg.tolerance)
        row.update({"stable": verdict.stable,
                    "verdict": "string stable" if verdict.stable else "string unstable",
                    "max_difference": verdict.max_difference,
                    "amplification": verdict.amplification,
                    "leader_norm": float(verdict.norms[0]),
                    "last_norm": float(verdict.norms[-1]),
                    "collisions": summary["collisions"],
                    "min_gap": summary["min_gap"]})
        row["agrees"] = row["stable"] == row["predicted_stable"]
        if not row["agrees"]:
            row["note"] = _disagreement_cause(row)
        row["norms"] = [round(float(x), 6) for x in verdict.norms]
        if cfg.plots:
            folder.mkdir(parents=True, exist_ok=True)
            platoon_figure(t, speeds, verdict, v_e, model.name, folder / "platoon.png")
        if cfg.keep_runs:
            shutil.rmtree(work / "fcd", ignore_errors=True)  # the PNG and norms keep it
        else:
            shutil.rmtree(work, ignore_errors=True)
        results.append(row)
        log.info("v_e %.1f: %s (max diff %.2e, margin %.3g)", v_e, row["verdict"],
                 row["max_difference"], margin)
    pd.DataFrame(results).drop(columns=["norms"], errors="ignore").to_csv(
        cfg.out / "results.csv", index=False)
    write_json_atomic(cfg.out / "results.json", results, indent=2, default=float)
    if cfg.plots:
        verdict_figure(results, model.name, cfg.out / "verdicts.png")
    return results


def _disagreement_cause(row: dict[str, Any]) -> str:
    if abs(row["margin"]) < MARGIN_NEAR_ZERO:
        return (f"theoretical margin {row['margin']:+.4f} is within {MARGIN_NEAR_ZERO} of 0: "
                "the linear criterion cannot call it; the finite disturbance decides")
    if row["margin_source"] == "model card" and (row["margin_fd"] > 0) == row["stable"]:
        return (f"model card margin {row['margin']:+.4f} disagrees with the margin "
                f"{row['margin_fd']:+.4f} measured on the model itself (card interpolation)")
    if row["margin"] < 0:
        return (f"linear margin {row['margin']:+.4f} < 0 but ||u_i|| never grew (max growth "
                f"{row['max_difference']:+.2e} m/s): the criterion is the long-wave limit; a "
                "weak instability does not amplify the 12 s pulse within this platoon and "
                "duration (it is damped at the pulse's frequencies)")
    return (f"linear margin {row['margin']:+.4f} > 0 but ||u_i|| grew by "
            f"{row['max_difference']:+.2e} m/s: the 1.5 m/s disturbance is not small for this "
            "model (nonlinear response)")


# ------------------------------------------------------------------------------- plots ----
def platoon_figure(t: np.ndarray, speeds: np.ndarray, verdict, v_e: float, name: str,
                   png: Path) -> Path:
    """The paper's figure: speeds over time (left), ||u_i|| - ||u_(i-1)|| along the platoon."""
    plt = agg_pyplot()
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.2), dpi=80)
    cmap = plt.get_cmap("viridis")
    n = speeds.shape[0]
    for i in range(n):
        ax1.plot(t, speeds[i], color=cmap(i / max(1, n - 1)), lw=0.7)
    ax1.set_xlabel("time [s]")
    ax1.set_ylabel("speed [m/s]")
    ax1.set_title(f"{name}: platoon speeds, v_e = {v_e:g} m/s")
    idx = np.arange(1, n)
    ax2.bar(idx, verdict.differences, color=np.where(verdict.differences > verdict.tolerance,
                                                     "tab:red", "tab:blue"))
    ax2.axhline(0, color="k", lw=0.6)
    ax2.set_xlabel("vehicle index i")
    ax2.set_ylabel("||u_i||_inf - ||u_(i-1)||_inf [m/s]")
    ax2.set_title("string stable" if verdict.stable else "string UNSTABLE")
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)
    return png


def verdict_figure(results: list[dict[str, Any]], name: str, png: Path) -> Path:
    """Max growth along the platoon and the theoretical margin against v_e."""
    rows = [r for r in results if r.get("stable") is not None]
    plt = agg_pyplot()
    fig, ax1 = plt.subplots(figsize=(8, 4), dpi=110)
    if rows:
        v = [r["v_e"] for r in rows]
        ax1.plot(v, [r["max_difference"] for r in rows], "o-", color="tab:blue",
                 label="max ||u_i|| - ||u_(i-1)|| (SUMO)")
        ax1.axhline(rows[0].get("tolerance", STRING_TOLERANCE), color="tab:blue", ls=":",
                    lw=0.8)
        ax2 = ax1.twinx()
        ax2.plot(v, [r["margin"] for r in rows], "s--", color="tab:red",
                 label="string margin (theory)")
        ax2.axhline(0, color="tab:red", lw=0.6)
        ax2.set_ylabel("f_v^2 - 2 f_s + 2 f_v f_dv [1/s^2]", color="tab:red")
        for r in rows:
            if not r["agrees"]:
                ax1.axvline(r["v_e"], color="orange", alpha=0.4, lw=4)
    ax1.set_xlabel("equilibrium speed v_e [m/s]")
    ax1.set_ylabel("max growth [m/s]", color="tab:blue")
    ax1.set_title(f"{name}: platoon test vs theory (orange: disagreement)")
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)
    return png


# --------------------------------------------------------------------------------- ring ----
@dataclass
class RingConfig:
    """Sugiyama et al. (2008): vehicles evenly spaced on a ring, one nudged."""

    model: Path
    out: Path
    vehicles: int = 22
    length: int = 230  # ring length [m]: a shipped ring network
    duration: float = 300.0  # [s]
    perturbation: float = 1.0  # the first vehicle starts this far ahead of its slot [m]
    warmup: float = 60.0  # [s] excluded from stop-and-go detection
    seed: int = 42
    extra: dict[str, Any] = field(default_factory=dict)
    progress: bool = True  # the run's tqdm bar (simulated seconds), on stderr


STOP_SPEED = 0.5
"""A vehicle slower than this [m/s] after warm-up, while the ring moves, marks stop-and-go."""
WAVE_STD = 0.5
"""Speed standard deviation across the ring above this [m/s] marks a wave."""


def write_ring_scenario(folder: Path, model_path: Path, net: Path, vehicles: int,
                        perturbation: float, depart_speed: float, duration: float) -> Path:
    import sumolib
    network = sumolib.net.readNet(str(net))
    edges = sorted((e for e in network.getEdges() if not e.getID().startswith(":")),
                   key=lambda e: int(e.getID().rsplit("_", 1)[-1]))
    lengths = [e.getLength() for e in edges]
    total = sum(lengths)
    folder.mkdir(parents=True, exist_ok=True)
    lines = ["<routes>", _vtype(model_path),
             f'<route id="loop" edges="{" ".join(e.getID() for e in edges)}" repeat="10000"/>']
    for i in range(vehicles):
        d = (i * total / vehicles + (perturbation if i == 0 else 0.0)) % total
        k = 0
        while d >= lengths[k] - 1e-6 and k < len(lengths) - 1:
            d -= lengths[k]
            k += 1
        lines.append(f'<vehicle id="r{i:02d}" type="kidl" route="loop" depart="0" '
                     f'departEdge="{k}" departPos="{max(0.0, d):.3f}" '
                     f'departSpeed="{depart_speed:.4f}" insertionChecks="none"/>')
    lines.append("</routes>")
    (folder / "ring.rou.xml").write_text("\n".join(lines) + "\n")
    return _write_cfg(folder, "ring", net, duration)


def ring_metrics(fcd: pd.DataFrame, warmup: float) -> tuple[dict[str, Any], pd.DataFrame]:
    """Speed std across the ring over time, and stop-and-go detection after warm-up."""
    per_t = fcd.groupby("time")["speed"].agg(["mean", "std", "min"])
    late = per_t[per_t.index >= warmup]
    stop_and_go = bool(((late["min"] < STOP_SPEED) & (late["mean"] > 2 * STOP_SPEED)).any())
    return {"speed_std_final": float(per_t["std"].iloc[-1]),
            "speed_std_max_after_warmup": float(late["std"].max()) if len(late) else math.nan,
            "mean_speed_after_warmup": float(late["mean"].mean()) if len(late) else math.nan,
            "min_speed_after_warmup": float(late["min"].min()) if len(late) else math.nan,
            "wave": bool((late["std"] > WAVE_STD).any()),
            "stop_and_go": stop_and_go}, per_t


def run_ring(cfg: RingConfig) -> dict[str, Any]:
    net = RING_NETS.get(int(cfg.length))
    if net is None:
        raise UserInputError(None, f"--length {cfg.length}: shipped rings are "
                                   f"{sorted(RING_NETS)} m (build others with "
                                   f"tools/build_networks.py)")
    model_path = Path(cfg.model).resolve()
    model = load_model(model_path)
    import sumolib
    total = sum(e.getLength() for e in sumolib.net.readNet(str(net)).getEdges()
                if not e.getID().startswith(":"))
    gap = total / cfg.vehicles - VEHICLE_LENGTH
    if gap <= 0:
        raise UserInputError(None, f"{cfg.vehicles} vehicles of {VEHICLE_LENGTH} m do not fit "
                                   f"on a {cfg.length} m ring")
    speeds = np.linspace(0.0, model.domain.v[1], 401)
    s_e = np.array([e.s for e in equilibria(model, speeds)])
    ok = np.isfinite(s_e) & (s_e <= gap)
    v_start = float(speeds[ok].max()) if ok.any() else 0.0
    scen = write_ring_scenario(cfg.out, model_path, net, cfg.vehicles, cfg.perturbation,
                               v_start, cfg.duration)
    summary = run_scenario(RunConfig(sumocfg=scen, out=cfg.out, seed=cfg.seed,
                                     progress=cfg.progress, model=model_path))
    metrics, per_t = ring_metrics(read_fcd(cfg.out), cfg.warmup)
    result = {"model": model.name, "vehicles": cfg.vehicles, "ring_length": total,
              "gap_at_rest_spacing": gap, "start_speed": v_start,
              "perturbation": cfg.perturbation, **metrics,
              "collisions": summary["collisions"], "min_gap": summary["min_gap"]}
    write_json_atomic(cfg.out / "ring_result.json", result, indent=2)
    plt = agg_pyplot()
    fig, ax = plt.subplots(figsize=(8, 3.5), dpi=110)
    ax.plot(per_t.index, per_t["std"], label="speed std across vehicles")
    ax.plot(per_t.index, per_t["mean"], label="mean speed", alpha=0.7)
    ax.axvline(cfg.warmup, color="grey", ls=":")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("[m/s]")
    ax.set_title(f"{model.name} on a {total:.0f} m ring, {cfg.vehicles} vehicles"
                 + (": stop-and-go" if metrics["stop_and_go"] else ""))
    ax.legend()
    fig.tight_layout()
    fig.savefig(cfg.out / "speed_std.png")
    plt.close(fig)
    return result


def platoon_report(results: dict[str, list[dict[str, Any]]], out: Path) -> Path:
    """Markdown table (model x v_e: verdict, max growth, margin, agreement) + combined CSV."""
    rows = [r for rs in results.values() for r in rs]
    pd.DataFrame(rows).drop(columns=["norms"], errors="ignore").to_csv(
        out / "platoon_results.csv", index=False)
    lines = ["# Platoon disturbance test in SUMO", "",
             "100 vehicles at the model's own equilibrium gap; at t = 6 s the leader brakes at "
             "0.5 m/s^2 for 3 s, then accelerates at 0.5 m/s^2 for 3 s; 100 s at 0.1 s steps "
             f"(ballistic). Stable when no ||u_i||_inf - ||u_(i-1)||_inf exceeds "
             f"{STRING_TOLERANCE} m/s. Theory: the string margin f_v^2 - 2 f_s + 2 f_v f_dv at "
             "the same equilibrium (model card, else finite differences).", "",
             "| model | v_e [m/s] | s_e [m] | SUMO verdict | max growth [m/s] | "
             "peak follower / leader | margin [1/s^2] | theory predicts | agree |",
             "| --- | ---: | ---: | --- | ---: | ---: | ---: | --- | --- |"]
    for r in rows:
        growth = r.get("max_difference")
        amp = r.get("amplification")
        lines.append(
            f"| {r['model']} | {r['v_e']:g} | {r['s_e']:.2f} | {r['verdict']} | "
            f"{'' if growth is None else format(growth, '+.2e')} | "
            f"{'' if amp is None else format(amp, '.3f')} | {r['margin']:+.4f} | "
            f"{'stable' if r['predicted_stable'] else 'unstable'} | "
            f"{'' if r.get('agrees') is None else ('yes' if r['agrees'] else '**no**')} |")
    dis = [r for r in rows if r.get("agrees") is False]
    lines += ["", f"Disagreements between SUMO and theory: {len(dis)}", ""]
    for r in dis:
        lines.append(f"- {r['model']} at v_e = {r['v_e']:g} m/s: {r['note']}")
    md = out / "README.md"
    md.write_text("\n".join(lines) + "\n")
    return md
