"""``kidl-sumo run`` and ``kidl-sumo inspect``."""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from .errors import UserInputError
from .model import load_model

SUMMARY_KEYS = ("scenario", "model", "seed", "status", "steps", "sim_seconds", "wall_seconds",
                "vehicles_total", "vehicles_controlled", "collisions", "teleports",
                "mean_speed", "speed_std", "min_gap", "clamped_inputs",
                "failsafe_interventions")


def register(sub: argparse._SubParsersAction) -> None:
    run = sub.add_parser("run", help="run a .sumocfg with its KIDL vehicles driven by their "
                                     "models")
    run.add_argument("sumocfg", type=Path, help="SUMO configuration (.sumocfg)")
    run.add_argument("--model", type=Path, default=None,
                     help="model file replacing the model of every KIDL vType")
    run.add_argument("--end", type=float, default=None, help="end time [s]")
    run.add_argument("--seed", type=int, default=42, help="SUMO random seed (default 42)")
    run.add_argument("--out", type=Path, default=None,
                     help="run directory (default runs/<scenario name>)")
    run.add_argument("--failsafe", choices=["none", "sumo-safe", "kinematic"], default=None,
                     help="for every KIDL vType: none = the model alone; sumo-safe = SUMO may "
                          "lower speeds to its safe speed; kinematic = brake hard enough where "
                          "the closing rate leaves the model's domain (interventions counted). "
                          "Default: each vType's kidl.failsafe param, else none")
    run.add_argument("--fcd-period", type=float, default=0.1,
                     help="FCD sampling period [s] (default every step)")
    run.add_argument("--no-fcd", action="store_true", help="write no fcd.parquet / plot")
    run.add_argument("--no-progress", action="store_true", help="no progress bar")
    run.add_argument("--sumo-arg", action="append", default=[], metavar="ARG",
                     help="extra SUMO option, repeatable, e.g. --sumo-arg=--scale=1.5")
    run.set_defaults(func=_run)

    ins = sub.add_parser("inspect", help="print a model's card (metadata, domain, stability)")
    ins.add_argument("model", type=Path)
    ins.add_argument("--json", action="store_true", help="print the raw kidl.json")
    ins.set_defaults(func=_inspect)


def _run(args: argparse.Namespace) -> int:
    from .runner import RunConfig, run_scenario
    if args.end is not None and args.end <= 0:
        raise UserInputError(None, f"--end must be positive, got {args.end}")
    out = args.out or Path("runs") / args.sumocfg.stem
    sumo_args: list[str] = []
    for a in args.sumo_arg:
        sumo_args += a.split("=", 1) if a.startswith("--") and "=" in a else [a]
    cfg = RunConfig(sumocfg=args.sumocfg, out=out, model=args.model, end=args.end,
                    seed=args.seed, failsafe=args.failsafe, sumo_args=sumo_args,
                    progress=not args.no_progress, write_fcd=not args.no_fcd,
                    fcd_period=args.fcd_period)
    summary = run_scenario(cfg)
    print(json.dumps({k: summary.get(k) for k in SUMMARY_KEYS}, indent=2))
    print(f"outputs: {out}/summary.json" + ("" if args.no_fcd else
                                            f", {out}/fcd.parquet, {out}/time_space.png"))
    return 0


def _inspect(args: argparse.Namespace) -> int:
    model = load_model(args.model)
    if args.json:
        print(json.dumps(model.card.metadata, indent=2))
    else:
        print("\n".join(model.card.summary_lines()))
        from kidl_sumo.coverage import coverage_lines  # the label coverage (issue 10)
        print("\n".join(coverage_lines(model.card.metadata)))
    return 0
