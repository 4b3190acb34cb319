"""``kidl-train evaluate``: the cross-dataset generalisation table (Markdown, CSV, PNG)."""
from __future__ import annotations

import argparse
import glob
import logging
import sys
from dataclasses import replace
from pathlib import Path

from .baselines import IDMCalibConfig, MLPConfig, PIDLConfig
from .evaluate import BASELINES, EvalConfig, run_evaluation, write_outputs
from .loaders import SHARED_DATASETS
from .paths import repo_root

log = logging.getLogger(__name__)

DEFAULT_MODELS = ["models/kidl*.pt", "models/idm.pt"]
"""Models tested by default: every shipped KIDL model and the reference IDM (README table)."""


def find_models(patterns: list[str]) -> list[str]:
    """Expand globs, relative to the working directory, else to the repository root."""
    found: list[str] = []
    for pat in patterns:
        hits = sorted(glob.glob(pat))
        if not hits and not Path(pat).is_absolute():
            hits = sorted(glob.glob(str(repo_root() / pat)))
        if not hits:
            log.warning("no model file matches %s", pat)
        found += [h for h in hits if h not in found]
    return found


def config_from_args(args: argparse.Namespace) -> EvalConfig:
    """An :class:`EvalConfig` from the parsed options."""
    cfg = EvalConfig(
        datasets=tuple(args.datasets), models=tuple(find_models(args.models)), seed=args.seed,
        baselines=tuple(args.baselines), window_s=args.window, max_pairs=args.max_pairs,
        idm=IDMCalibConfig(popsize=args.ga_popsize, maxiter=args.ga_generations),
        mlp=replace(MLPConfig(), max_epochs=args.epochs), pidl=PIDLConfig(),
        threads=args.threads, progress=not getattr(args, "no_progress", False))
    return cfg


def cmd_evaluate(args: argparse.Namespace) -> int:
    unknown = [d for d in args.datasets if d not in SHARED_DATASETS]
    if unknown:
        raise ValueError(f"unknown dataset(s) {unknown}; known: {sorted(SHARED_DATASETS)}")
    cfg = config_from_args(args)
    if not cfg.models:
        log.warning("no KIDL model found (%s): the table has baselines only", args.models)
    res = run_evaluation(cfg, args.out)
    paths = write_outputs(res, cfg, args.out)
    cols = ["rank", "train_data", "model", "aggregated", "collisions"]
    print(res.table[cols].to_string(index=False, float_format=lambda x: f"{x:.3f}"))
    print("IDM* normaliser:", {k: round(v, 3) for k, v in res.normaliser.items()})
    for what, p in paths.items():
        print(f"wrote {what:9s} {p}")
    return 0


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", required=True, type=Path, help="output directory")
    p.add_argument("--datasets", nargs="+", default=list(SHARED_DATASETS),
                   help=f"shared datasets (default: all of {list(SHARED_DATASETS)})")
    p.add_argument("--models", nargs="+", default=list(DEFAULT_MODELS),
                   help=f"contract model files or globs to test (default {' '.join(DEFAULT_MODELS)})")
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    p.add_argument("--seed", type=int, default=0, help="seed of splits, GA and networks")
    p.add_argument("--baselines", nargs="+", default=list(BASELINES), choices=BASELINES,
                   help="baselines to train (IDM is always fitted: it is the normaliser)")
    p.add_argument("--window", type=float, default=60.0,
                   help="window length for pairs longer than 300 s [s] (default 60)")
    p.add_argument("--max-pairs", type=int, default=None,
                   help="at most this many pairs per dataset (quick runs)")
    p.add_argument("--ga-popsize", type=int, default=IDMCalibConfig.popsize,
                   help="differential evolution population multiplier (x5 parameters)")
    p.add_argument("--ga-generations", type=int, default=IDMCalibConfig.maxiter,
                   help="differential evolution generations")
    p.add_argument("--epochs", type=int, default=MLPConfig.max_epochs,
                   help="maximum epochs of DNN/PIDL training")
    p.add_argument("--threads", type=int, default=1, help="torch threads")


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add ``evaluate`` to ``kidl-train``."""
    p = subparsers.add_parser("evaluate", help="cross-dataset generalisation table",
                              description=__doc__.splitlines()[0])
    add_arguments(p)
    p.set_defaults(func=cmd_evaluate)


def main(argv: list[str] | None = None) -> int:
    """Run ``evaluate`` alone (``python -m kidl_train.cli_evaluate ARGS`` = ``kidl-train
    evaluate ARGS``)."""
    from .cli import main as cli_main

    return cli_main(["evaluate", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":
    sys.exit(main())
