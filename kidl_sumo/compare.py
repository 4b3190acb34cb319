"""``kidl-sumo compare``: one scenario with SUMO's own models and with KIDL, side by side.

Each run is its own process (``python -m kidl_sumo.cli run ...``; libsumo holds one
simulation per process), with no FCD. The first run is SUMO alone (``--kidl-vtypes none``), the
second the KIDL run (``--kidl-vtypes`` as given, default: the vTypes carrying ``kidl.model``),
then one run per ``--also`` configuration (e.g. the 50 % KIDL variant of the scenario, with
its own ``kidl.model`` vTypes). The figures come from each run's ``summary.json`` (its
``safety`` section, written by :mod:`kidl_sumo.audit`, both vehicle groups added up) and go to
stdout as a Markdown table, to ``compare.json`` and to ``compare.png`` (one bar chart per
figure). Progress is shown on stderr.
"""
from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .errors import UserInputError
from .files import write_json_atomic

FIGURES: tuple[tuple[str, str], ...] = (
    ("vehicles_total", "vehicles inserted"),
    ("arrivals", "arrivals"),
    ("collisions", "collisions (junctions checked)"),
    ("collisions_junction", "  of which inside junctions"),
    ("red_light_passes", "red-light passes"),
    ("yellow_entries", "yellow entries"),
    ("yield_violations", "entries into a closed give-way link"),
    ("zipper_closed_entries", "entries into a closed zipper link"),
    ("speeding_vehicle_steps", "vehicle-steps above 1.05 x allowed speed"),
    ("max_speed_ratio", "highest speed / allowed speed"),
    ("lane_end_emergency_stops", "lane-end emergency stops"),
    ("emergency_stops", "emergency stops (vehicle-steps)"),
    ("teleports", "teleports"),
    ("teleports_jam", "  jam"),
    ("teleports_yield", "  yield"),
    ("teleports_wrong_lane", "  wrong lane"),
    ("backstop_interventions", "backstop interventions (KIDL)"),
    ("junction_clearing_steps", "KIDL vehicle-steps SUMO drove inside junctions"),
    ("mean_travel_speed", "mean speed, all vehicle-steps [m/s]"),
    ("wall_seconds", "wall time [s]"),
)
"""(key in a run's figures, row label); the figures :func:`figures` extracts."""
PLOTTED = ("arrivals", "collisions", "red_light_passes", "yield_violations",
           "speeding_vehicle_steps", "lane_end_emergency_stops", "teleports",
           "backstop_interventions", "wall_seconds")
"""Figures drawn in compare.png."""


@dataclass
class Variant:
    """One run of the comparison."""

    label: str
    sumocfg: Path
    kidl_vtypes: str | None  # None: the vTypes carrying kidl.model
    summary: dict[str, Any] = field(default_factory=dict)

    @property
    def folder(self) -> str:
        """The run's sub-folder: the label with only letters, digits, '-', '_' and '.'."""
        return "".join(c if c.isalnum() or c in "-_." else "_" for c in self.label).strip("_")


def figures(summary: dict[str, Any]) -> dict[str, Any]:
    """The compared figures of one run's summary (safety: KIDL and SUMO vehicles added)."""
    from .audit import totals
    safety = summary.get("safety") or {}
    groups = {k: v for k, v in safety.items() if k in ("kidl", "sumo")}
    if not groups:
        raise UserInputError(summary.get("scenario"), "the run's summary.json has no 'safety' "
                                                      "section (the audit did not run)")
    tot = totals(groups)
    tele = tot.get("teleports") or {}
    kidl = groups.get("kidl") or {}
    out = {k: tot.get(k) for k, _ in FIGURES if k in tot}
    out.update({"vehicles_total": summary.get("vehicles_total"),
                "teleports": tele.get("total", 0), "teleports_jam": tele.get("jam", 0),
                "teleports_yield": tele.get("yield", 0),
                "teleports_wrong_lane": tele.get("wrong_lane", 0),
                "backstop_interventions": (kidl.get("backstop_interventions")
                                           if kidl.get("vehicle_steps") else None),
                "junction_clearing_steps": (summary.get("junction_clearing_steps")
                                            if kidl.get("vehicle_steps") else None),
                "kidl_vehicle_steps": kidl.get("vehicle_steps", 0),
                "vehicle_steps": tot.get("vehicle_steps", 0),
                "mean_travel_speed": tot.get("mean_speed"),
                "wall_seconds": summary.get("wall_seconds"),
                "status": summary.get("status")})
    out["kidl_share"] = (out["kidl_vehicle_steps"] / out["vehicle_steps"]
                         if out["vehicle_steps"] else 0.0)
    return out


def run_variant(v: Variant, out: Path, *, model: Path | None, end: float | None, seed: int,
                failsafe: str | None, sumo_args: list[str], timeout: float | None = None
                ) -> dict[str, Any]:
    """Run one variant in a child process; return its summary."""
    run_dir = out / v.folder
    cmd = [sys.executable, "-m", "kidl_sumo.cli", "run", str(v.sumocfg), "--out", str(run_dir),
           "--no-fcd", "--no-progress", "--seed", str(seed)]
    if v.kidl_vtypes is not None:
        cmd += ["--kidl-vtypes", v.kidl_vtypes]
    if model is not None and v.kidl_vtypes != "none":
        cmd += ["--model", str(model)]
    if end is not None:
        cmd += ["--end", f"{end:g}"]
    if failsafe is not None and v.kidl_vtypes != "none":
        cmd += ["--failsafe", failsafe]
    cmd += [f"--sumo-arg={a}" for a in sumo_args]
    env = dict(os.environ)
    root = str(Path(__file__).resolve().parents[1])
    env["PYTHONPATH"] = root + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=timeout)
    summary_path = run_dir / "summary.json"
    if proc.returncode != 0 or not summary_path.is_file():
        tail = " | ".join(ln for ln in proc.stderr.strip().splitlines()[-3:])
        if proc.returncode == 2:
            raise UserInputError(v.sumocfg, tail or "the run refused its input")
        raise RuntimeError(f"run '{v.label}' failed (exit {proc.returncode}): {tail}")
    return json.loads(summary_path.read_text())


def _fmt(x: Any) -> str:
    if x is None:
        return "-"
    if isinstance(x, float):
        if not math.isfinite(x):
            return "-"
        return f"{x:,.2f}" if abs(x) < 100 else f"{x:,.0f}"
    if isinstance(x, int):
        return f"{x:,}"
    return str(x)


def markdown_table(variants: list[Variant], figs: list[dict[str, Any]]) -> str:
    """Figures as rows, runs as columns."""
    head = "| figure | " + " | ".join(v.label for v in variants) + " |"
    sep = "| --- | " + " | ".join("---:" for _ in variants) + " |"
    rows = [head, sep]
    for key, label in FIGURES:
        vals = [f.get(key) for f in figs]
        if all(x is None for x in vals):
            continue
        rows.append(f"| {label} | " + " | ".join(_fmt(x) for x in vals) + " |")
    share = [f"{100 * f.get('kidl_share', 0):.0f} %" for f in figs]
    rows.append("| KIDL share of vehicle-steps | " + " | ".join(share) + " |")
    return "\n".join(rows)


def bar_chart(variants: list[Variant], figs: list[dict[str, Any]], path: Path,
              title: str) -> Path:
    """compare.png: one bar chart per figure, one bar per run."""
    from .plots import agg_pyplot
    plt = agg_pyplot()
    keys = [k for k in PLOTTED if any(f.get(k) is not None for f in figs)]
    labels = dict(FIGURES)
    cols = 3
    rows = max(1, math.ceil(len(keys) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 2.8 * rows), squeeze=False)
    colours = ["#1f77b4", "#d62728", "#ff7f0e", "#2ca02c", "#9467bd"]
    for ax, key in zip(axes.flat, keys):
        vals = [float(f.get(key) or 0.0) for f in figs]
        bars = ax.bar(range(len(vals)), vals,
                      color=[colours[i % len(colours)] for i in range(len(vals))])
        ax.set_title(labels[key].strip(), fontsize=9)
        ax.set_xticks(range(len(vals)), [v.label for v in variants], fontsize=8)
        for b, x in zip(bars, vals):
            ax.annotate(_fmt(int(x) if float(x).is_integer() else x),
                        (b.get_x() + b.get_width() / 2, b.get_height()), ha="center",
                        va="bottom", fontsize=7)
        ax.set_ylim(0, max(1.0, max(vals)) * 1.2)
    for ax in list(axes.flat)[len(keys):]:
        ax.axis("off")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def compare(sumocfg: Path, *, out: Path, model: Path | None = None,
            kidl_vtypes: str | None = None, also: list[Path] | None = None,
            end: float | None = None, seed: int = 42, failsafe: str | None = "none",
            sumo_args: list[str] | None = None, png: bool = True, quiet: bool = False
            ) -> dict[str, Any]:
    """Run the variants, write compare.json (+ compare.png); return the comparison."""
    sumocfg = Path(sumocfg)
    if not sumocfg.is_file():
        raise UserInputError(sumocfg, "no such .sumocfg")
    for extra in also or []:
        if not Path(extra).is_file():
            raise UserInputError(extra, "no such .sumocfg (--also)")
    if model is not None and not Path(model).is_file():
        raise UserInputError(model, "model file not found")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    variants = [Variant("SUMO", sumocfg, "none"),
                Variant("KIDL" if kidl_vtypes is None else f"KIDL-{kidl_vtypes}", sumocfg,
                        kidl_vtypes)]
    variants += [Variant(Path(p).stem, Path(p), None) for p in also or []]
    figs: list[dict[str, Any]] = []
    for i, v in enumerate(variants, 1):
        if not quiet:
            print(f"kidl-sumo compare: [{i}/{len(variants)}] {v.label}: {v.sumocfg} ...",
                  file=sys.stderr, flush=True)
        t0 = time.perf_counter()
        v.summary = run_variant(v, out, model=model, end=end, seed=seed, failsafe=failsafe,
                                sumo_args=sumo_args or [])
        figs.append(figures(v.summary))
        if v.kidl_vtypes != "none" and not figs[-1]["kidl_vehicle_steps"] and not quiet:
            print(f"kidl-sumo compare: warning: no vehicle of '{v.label}' was KIDL (no vType "
                  "carries kidl.model; give --kidl-vtypes, e.g. passenger or all)",
                  file=sys.stderr, flush=True)
        if not quiet:
            print(f"kidl-sumo compare: [{i}/{len(variants)}] {v.label} done in "
                  f"{time.perf_counter() - t0:.0f} s", file=sys.stderr, flush=True)
    table = markdown_table(variants, figs)
    result = {"scenario": str(sumocfg), "seed": seed, "end": end, "failsafe": failsafe,
              "model": str(model) if model else None,
              "runs": [{"label": v.label, "sumocfg": str(v.sumocfg),
                        "kidl_vtypes": v.kidl_vtypes, "run_dir": str(out / v.folder),
                        "figures": f} for v, f in zip(variants, figs)],
              "table_markdown": table}
    if png:
        result["png"] = str(bar_chart(variants, figs, out / "compare.png",
                                      f"{sumocfg.stem}: SUMO vs KIDL (seed {seed})"))
    write_json_atomic(out / "compare.json", _strict(result))
    return result


def _strict(obj: Any) -> Any:
    """NaN/inf -> None, recursively (strict JSON)."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: _strict(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_strict(v) for v in obj]
    return obj


def register(sub) -> None:
    """Add the ``compare`` subcommand."""
    p = sub.add_parser("compare", help="run a scenario with SUMO's own models and with KIDL, "
                                       "print the safety figures side by side (table + PNG)")
    p.add_argument("sumocfg", type=Path)
    p.add_argument("--model", type=Path, default=None, help="model for every KIDL vType")
    p.add_argument("--kidl-vtypes", default=None, metavar="WHICH",
                   help="KIDL vTypes of the KIDL run: vType ids / vClasses, comma-separated, "
                        "or 'all' (default: vTypes with a kidl.model param)")
    p.add_argument("--also", type=Path, action="append", default=[], metavar="SUMOCFG",
                   help="another configuration run with its own kidl.model vTypes (e.g. the "
                        "50 %% KIDL variant), repeatable")
    p.add_argument("--end", type=float, default=None, help="end time [s]")
    p.add_argument("--seed", type=int, default=42)
    p.add_argument("--failsafe", choices=["none", "kinematic", "sumo-safe", "per-vtype"],
                   default="none", help="failsafe of the KIDL runs (default none; per-vtype: "
                                        "each vType's kidl.failsafe)")
    p.add_argument("--out", type=Path, default=None,
                   help="folder for the runs, compare.json, compare.png "
                        "(default runs/compare/<scenario>)")
    p.add_argument("--no-png", action="store_true")
    p.add_argument("--sumo-arg", action="append", default=[], metavar="ARG",
                   help="extra SUMO option for every run, e.g. --sumo-arg=--scale=1.5")
    p.set_defaults(func=_main)


def _main(args) -> int:
    if args.end is not None and args.end <= 0:
        raise UserInputError(None, f"--end must be positive, got {args.end}")
    out = args.out or Path("runs") / "compare" / args.sumocfg.stem
    res = compare(args.sumocfg, out=out, model=args.model, kidl_vtypes=args.kidl_vtypes,
                  also=args.also, end=args.end, seed=args.seed,
                  failsafe=None if args.failsafe == "per-vtype" else args.failsafe,
                  sumo_args=args.sumo_arg, png=not args.no_png)
    print(res["table_markdown"])
    print(f"kidl-sumo compare: wrote {out}/compare.json" +
          (f", {res['png']}" if res.get("png") else ""), file=sys.stderr)
    return 0
