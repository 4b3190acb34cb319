"""``kidl-sumo sweep`` (a grid of runs, resumable, local processes or Ray) and
``kidl-sumo whatif`` (the report of a sweep against the KIDL share)."""
from __future__ import annotations

import argparse
import contextlib
import signal
import sys
import threading
from pathlib import Path
from typing import Iterator

from .errors import UserInputError


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``sweep`` and ``whatif`` subcommands."""
    sw = sub.add_parser("sweep", help="run a grid of scenarios x models x KIDL shares x demand "
                                      "scales x seeds (resumable)")
    sw.add_argument("sweep", type=Path, help="sweep file (.toml), see docs/scenarios.md")
    sw.add_argument("--jobs", type=int, default=None,
                    help="runs at a time (default: the file's [sweep] jobs, else 1)")
    sw.add_argument("--out", type=Path, default=None,
                    help="sweep folder (default: the file's [sweep] out)")
    sw.add_argument("--executor", choices=["local", "ray"], default="local",
                    help="local: one process per run on this machine; ray: Ray tasks")
    sw.add_argument("--address", default=None,
                    help="Ray cluster address (default: start a local Ray on 127.0.0.1)")
    sw.add_argument("--no-progress", action="store_true", help="no progress bar")
    sw.add_argument("--whatif", action="store_true",
                    help="write the what-if report when the sweep has finished")
    sw.set_defaults(func=_sweep)

    wi = sub.add_parser("whatif", help="what-if report of a sweep: measures against KIDL share")
    wi.add_argument("results_dir", type=Path, help="the sweep folder (holds results.parquet)")
    wi.add_argument("--out", type=Path, default=None,
                    help="report folder (default RESULTS_DIR/whatif)")
    wi.add_argument("--x", default=None, metavar="COLUMN",
                    help="share column to plot against (default kidl_share, or the sweep's "
                         "one vtype_share column, e.g. share.kidl_aggressive)")
    wi.set_defaults(func=_whatif)


@contextlib.contextmanager
def _sigterm_as_interrupt() -> Iterator[None]:
    """SIGTERM stops the sweep like Ctrl-C (queued runs cancelled, results written)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handler(signum: int, frame: object) -> None:
        raise KeyboardInterrupt

    old = signal.signal(signal.SIGTERM, handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, old)


def _sweep(args: argparse.Namespace) -> int:
    from .sweep import load_sweep, ray_executor, run_sweep
    cfg = load_sweep(args.sweep)
    if args.out is not None:
        cfg.out = args.out
    if args.jobs is not None and args.jobs < 1:
        raise UserInputError(None, f"--jobs must be at least 1, got {args.jobs}")
    if args.address and args.executor != "ray":
        raise UserInputError(None, "--address needs --executor ray")
    executor = ray_executor(args.address) if args.executor == "ray" else None
    with _sigterm_as_interrupt():
        outcome = run_sweep(cfg, jobs=args.jobs, executor=executor,
                            progress=not args.no_progress)
    if outcome.interrupted:
        print(f"kidl-sumo sweep: interrupted: {outcome.completed} ran, {outcome.failed} "
              f"failed, {outcome.not_started} not started (of {outcome.total}); the same "
              "command resumes", file=sys.stderr)
        return 130
    if outcome.total and outcome.skipped == outcome.total:
        print(f"sweep {cfg.name}: all {outcome.total} runs already finished in {outcome.out} "
              "(nothing to run; --out NEW_FOLDER runs the grid again)")
    else:
        print(f"sweep {cfg.name}: {outcome.total} runs: {outcome.completed} ran, "
              f"{outcome.skipped} already finished, {outcome.failed} failed")
    for f in outcome.failures:
        print(f"  failed {f['run_id']}: {f['error']}")
    print(f"results: {outcome.results}")
    if args.whatif and outcome.completed + outcome.skipped:
        from .whatif import whatif_report
        rep = whatif_report(outcome.out)
        print(f"what-if report: {rep.markdown}, {rep.figure}")
    return 1 if outcome.failed else 0


def _whatif(args: argparse.Namespace) -> int:
    from .whatif import whatif_report
    rep = whatif_report(args.results_dir, args.out, x=args.x)
    print(rep.markdown.read_text())
    print(f"written: {rep.markdown}, {rep.figure}, {rep.table}")
    return 0
