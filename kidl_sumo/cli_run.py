"""``kidl-sumo run`` and ``kidl-sumo inspect``."""
from __future__ import annotations

import argparse
import contextlib
import json
import sys
from pathlib import Path

from .errors import UserInputError
from .model import ModelContractError, load_model, read_card
from .outputs import dumps_strict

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
                     help="FCD sampling period [s], positive (default every step)")
    run.add_argument("--fcd-format", choices=["parts", "parquet"], default="parts",
                     help="parts (default): SUMO's FCD streamed and cut into closed Parquet "
                          "parts under fcd/, kept up to the last part if the run is killed; "
                          "parquet: SUMO's own Parquet writer (fcd.parquet, fastest, written "
                          "only when SUMO closes, no leader columns)")
    run.add_argument("--no-fcd", action="store_true", help="write no FCD / plot")
    run.add_argument("--no-plot", action="store_true", help="no time-space PNG")
    run.add_argument("--no-progress", action="store_true", help="no progress bar (stderr)")
    run.add_argument("--gui", action="store_true",
                     help="watch the run in sumo-gui (TraCI); KIDL vehicles are coloured")
    run.add_argument("--kidl-vtypes", default=None, metavar="WHICH",
                     help="which vTypes KIDL drives: comma-separated vType ids and/or vClasses, "
                          "'all' or 'none' (default: vTypes with a kidl.model param)")
    run.add_argument("--trust-model", action="store_true",
                     help="let the model file run operators outside the tensor allowlist "
                          "(a model file is code: only for files you trust)")
    run.add_argument("--model-in-junctions", action="store_true",
                     help="let the model drive KIDL vehicles inside junctions too (default: "
                          "SUMO's own model drives them across internal lanes that cross "
                          "another, counted as junction_clearing_steps)")
    run.add_argument("--sumo-arg", action="append", default=[], metavar="ARG",
                     help="extra SUMO option, repeatable, e.g. --sumo-arg=--tripinfo-output="
                          "trips.xml (relative output paths land in the run folder)")
    run.set_defaults(func=_run)

    ins = sub.add_parser("inspect", help="print a model's card (metadata, domain, stability) "
                                         "without loading or running the model")
    ins.add_argument("model", type=Path)
    ins.add_argument("--json", action="store_true", help="print the raw kidl.json")
    ins.add_argument("--check", action="store_true",
                     help="also load the model and check its graph and a probe batch")
    ins.add_argument("--trust-model", action="store_true",
                     help="with --check: let the model use operators outside the tensor-op "
                          "allowlist (a model file is code: only for files you trust)")
    ins.set_defaults(func=_inspect)


def _run(args: argparse.Namespace) -> int:
    """Run; the JSON summary is the only thing on stdout (``| jq`` works), logs on stderr."""
    from .runner import RunConfig, Terminated, check_config, run_scenario
    out = args.out or Path("runs") / args.sumocfg.stem
    sumo_args: list[str] = []
    for a in args.sumo_arg:
        sumo_args += a.split("=", 1) if a.startswith("--") and "=" in a else [a]
    cfg = RunConfig(sumocfg=args.sumocfg, out=out, model=args.model, end=args.end,
                    seed=args.seed, failsafe=args.failsafe, sumo_args=sumo_args,
                    progress=not args.no_progress, write_fcd=not args.no_fcd,
                    fcd_period=args.fcd_period, fcd_format=args.fcd_format,
                    plots=not args.no_plot, gui=args.gui, kidl_vtypes=args.kidl_vtypes,
                    trust_model=args.trust_model,
                    junction_clearing=not args.model_in_junctions)
    check_config(cfg)
    try:
        # stdout is the summary's alone: whatever prints during the run (traci's connection
        # retries, a library's chatter) goes to stderr
        with contextlib.redirect_stdout(sys.stderr):
            summary = run_scenario(cfg)
    except KeyboardInterrupt as exc:
        _print_summary(exc)
        print("kidl-sumo: interrupted" + (" (SIGTERM)" if isinstance(exc, Terminated) else ""),
              file=sys.stderr)
        return 143 if isinstance(exc, Terminated) else 130
    except (UserInputError, ModelContractError) as exc:
        _print_summary(exc)
        raise
    except OSError as exc:  # a disk that fills or a folder that vanishes mid-run
        _print_summary(exc)
        raise UserInputError(out, f"writing the run's outputs failed: {exc}") from None
    print(dumps_strict(summary))
    print(f"kidl-sumo: outputs in {out}", file=sys.stderr)
    return 0


def _print_summary(exc: BaseException) -> None:
    """Print the summary of a run that stopped early (when it got far enough to have one)."""
    summary = getattr(exc, "summary", None)
    if summary is not None:
        print(dumps_strict(summary))


def _inspect(args: argparse.Namespace) -> int:
    card = read_card(args.model)  # reads kidl.json from the archive, runs nothing
    if args.json:
        print(dumps_strict(card.metadata, indent=2))
    else:
        print("\n".join(card.summary_lines()))
        from kidl_sumo.coverage import coverage_lines  # the label coverage (issue 10)
        print("\n".join(coverage_lines(card.metadata)))
    if args.check:
        load_model(args.model, trust_model=args.trust_model)
        print("check:         contract OK (graph allowlist"
              + (" skipped: --trust-model" if args.trust_model else "") + ", load probe)")
    return 0
