"""``kidl-sumo platoon`` and ``kidl-sumo ring``: the paper's stability experiments in SUMO."""
from __future__ import annotations

import argparse
import math
from pathlib import Path

from .files import dumps_strict
from .errors import UserInputError
from .scenario import default_model_path
from .stringtest import DISTURBANCE_PHASE, DISTURBANCE_RATE, STRING_TOLERANCE

MIN_PLATOON_SPEED = DISTURBANCE_RATE * DISTURBANCE_PHASE
"""Slowest equilibrium speed the platoon test can use [m/s]: the leader brakes by this much."""


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("platoon", help="100-vehicle platoon disturbance test (string stability)")
    p.add_argument("--model", type=Path, nargs="+", default=None,
                   help="model file(s) (default: models/kidl.pt); several: one folder each "
                        "plus a combined README.md table")
    p.add_argument("--speed", type=float, nargs="+", required=True, metavar="V_E",
                   help="equilibrium speed(s) [m/s]")
    p.add_argument("--vehicles", type=int, default=100)
    p.add_argument("--duration", type=float, default=100.0, help="[s]")
    p.add_argument("--tolerance", type=float, default=STRING_TOLERANCE,
                   help=f"growth of ||u_i||_inf still called stable [m/s] "
                        f"(default {STRING_TOLERANCE})")
    p.add_argument("--out", type=Path, default=None, help="default runs/platoon_<model>")
    p.add_argument("--keep-runs", action="store_true",
                   help="keep each v_e's SUMO files and summary beside its PNG")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=_platoon)

    r = sub.add_parser("ring", help="Sugiyama ring: waves and stop-and-go from a small nudge")
    r.add_argument("--model", type=Path, default=None)
    r.add_argument("--vehicles", type=int, default=22)
    r.add_argument("--length", type=int, default=230, help="ring length [m]: 230 or 1000")
    r.add_argument("--duration", type=float, default=300.0, help="[s]")
    r.add_argument("--perturbation", type=float, default=1.0,
                   help="first vehicle's initial offset [m]")
    r.add_argument("--out", type=Path, default=None)
    r.add_argument("--no-progress", action="store_true", help="no progress bar")
    r.set_defaults(func=_ring)


def _positive(name: str, value: float) -> None:
    if not (math.isfinite(value) and value > 0):
        raise UserInputError(None, f"{name} must be a positive number, got {value:g}")


def _check_platoon(args: argparse.Namespace) -> None:
    """Refuse what the test cannot run (one line, before anything is written)."""
    if args.vehicles < 2:
        raise UserInputError(None, "--vehicles must be at least 2")
    _positive("--duration", args.duration)
    if not (math.isfinite(args.tolerance) and args.tolerance >= 0):
        raise UserInputError(None, f"--tolerance must be >= 0 [m/s], got {args.tolerance:g}")
    bad = [v for v in args.speed if not (math.isfinite(v) and v > MIN_PLATOON_SPEED)]
    if bad:
        raise UserInputError(None, f"--speed {' '.join(f'{v:g}' for v in bad)}: equilibrium "
                                   f"speeds must exceed {MIN_PLATOON_SPEED:g} m/s (the "
                                   "leader's braking disturbance)")


def _platoon(args: argparse.Namespace) -> int:
    from .experiments import PlatoonConfig, platoon_report, run_platoon
    _check_platoon(args)
    models = args.model or [default_model_path()]
    out = args.out or Path("runs") / ("platoon" if len(models) > 1
                                      else f"platoon_{models[0].stem}")
    results = {}
    for model in models:
        folder = out / model.stem if len(models) > 1 else out
        rows = run_platoon(PlatoonConfig(model=model, speeds=args.speed, out=folder,
                                         vehicles=args.vehicles, duration=args.duration,
                                         tolerance=args.tolerance,
                                         keep_runs=args.keep_runs,
                                         progress=not args.no_progress))
        results[model.stem] = rows
        print(f"== {model}")
        print(f"{'v_e':>6} {'s_e':>8} {'verdict':>16} {'max growth':>11} {'margin':>9} agrees")
        for r in rows:
            growth = r.get("max_difference")
            print(f"{r['v_e']:6.1f} {r['s_e']:8.2f} {r['verdict']:>16} "
                  f"{'-' if growth is None else format(growth, '+.2e'):>11} "
                  f"{r['margin']:+9.4f} {r['agrees']}")
        for r in rows:
            if r.get("agrees") is False:
                print(f"DISAGREEMENT at v_e = {r['v_e']:g} m/s: {r['note']}")
    md = platoon_report(results, out)
    print(f"outputs: {md}, {out}/platoon_results.csv, per model: results.csv, verdicts.png, "
          "v*/platoon.png")
    return 0


def _ring(args: argparse.Namespace) -> int:
    from .experiments import RingConfig, run_ring
    if args.vehicles < 2:
        raise UserInputError(None, "--vehicles must be at least 2")
    _positive("--duration", args.duration)
    if not math.isfinite(args.perturbation):
        raise UserInputError(None, f"--perturbation must be finite, got {args.perturbation}")
    model = args.model or default_model_path()
    out = args.out or Path("runs") / f"ring_{model.stem}"
    result = run_ring(RingConfig(model=model, out=out, vehicles=args.vehicles,
                                 length=args.length, duration=args.duration,
                                 perturbation=args.perturbation,
                                 progress=not args.no_progress))
    print(dumps_strict(result, indent=2))
    print(f"outputs: {out}/ring_result.json, {out}/speed_std.png, {out}/time_space.png")
    return 0
