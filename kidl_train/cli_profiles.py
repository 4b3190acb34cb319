"""``kidl-train profiles``: the driver-profile report (cautious / normal / aggressive)."""
from __future__ import annotations

import argparse
from pathlib import Path

from kidl_sumo.files import dumps_strict
from .profiles import DEFAULT_PROFILE_MODELS, ProfileReportConfig, write_profile_report


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("profiles", help="compare the cautious / normal / aggressive models")
    for name, default in DEFAULT_PROFILE_MODELS.items():
        p.add_argument(f"--{name}", type=Path, default=Path(default),
                       help=f"{name} model (default {default})")
    p.add_argument("--out", type=Path, default=Path("reports/profiles"))
    p.add_argument("--no-replay", action="store_true",
                   help="skip the replay on the real datasets in data/trajectories")
    p.add_argument("--seed", type=int, default=0, help="dataset split seed")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=_profiles)


def _profiles(args: argparse.Namespace) -> int:
    models = {name: getattr(args, name) for name in DEFAULT_PROFILE_MODELS}
    result = write_profile_report(ProfileReportConfig(models=models, out=args.out,
                                                      replay=not args.no_replay,
                                                      seed=args.seed,
                                                      progress=not args.no_progress))
    print(dumps_strict({k: v for k, v in result.items() if k != "ordering_exceptions"},
                     indent=2, default=float))
    n = len(result["ordering_exceptions"])
    print(f"ordering cautious > normal > aggressive: "
          f"{'holds everywhere' if n == 0 else f'{n} exceptions (see profiles.md)'}")
    print(f"outputs: {args.out}/profiles.md, {args.out}/profiles.png")
    return 0
