"""``kidl-sumo``: run SUMO scenarios with KIDL vehicles, inspect models, run experiments.

Each module in :data:`COMMAND_MODULES` exposes ``register(subparsers)``, adding its
subcommands with ``func`` set (takes the parsed namespace, returns an exit code).
Bad input raises :class:`kidl_sumo.errors.UserInputError` and is printed as one line with exit
code 2, no traceback.
"""
from __future__ import annotations

import argparse
import importlib
import logging
import sys

from .errors import UserInputError
from .model import ModelContractError

COMMAND_MODULES = (
    "kidl_sumo.cli_run",          # run, inspect
    "kidl_sumo.cli_sweep",        # sweep, whatif
    "kidl_sumo.cli_experiments",  # platoon, ring
    "kidl_sumo.compare",          # compare
)


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="kidl-sumo", description=__doc__.splitlines()[0])
    ap.add_argument("-v", "--verbose", action="store_true", help="debug logging")
    sub = ap.add_subparsers(dest="command", required=True)
    for name in COMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return ap


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=logging.DEBUG if args.verbose else logging.WARNING,
                        format="%(levelname)s %(name)s: %(message)s")
    try:
        return int(args.func(args) or 0)
    except (UserInputError, ModelContractError) as exc:
        print(f"kidl-sumo {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("kidl-sumo: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
