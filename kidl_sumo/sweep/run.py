"""``run_sweep``: expand the grid, lock the folder, run what is unfinished, write the table."""
from __future__ import annotations

import logging
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from ..files import write_json_atomic
from .executor import Executor, Result, local_executor
from .grid import SweepConfig, expand
from .store import (RUNS_DIR, clean_stale_attempts, is_complete, prepare_sweep_folder,
                    sweep_lock, write_results)

log = logging.getLogger(__name__)


@dataclass
class SweepOutcome:
    """What :func:`run_sweep` did (``interrupted``: stopped by Ctrl-C / SIGTERM, the runs in
    flight were discarded and ``not_started`` runs were never begun)."""

    out: Path
    total: int
    skipped: int
    completed: int
    failed: int
    results: Path
    failures: list[dict[str, Any]] = field(default_factory=list)
    interrupted: bool = False
    not_started: int = 0


def run_sweep(cfg: SweepConfig, jobs: int | None = None, executor: Executor | None = None,
              progress: bool = True) -> SweepOutcome:
    """Run every unfinished run of the sweep, then write ``OUT/results.parquet``.

    Holds ``OUT/sweep.lock`` throughout (a second sweep on the same folder is refused with a
    :class:`~kidl_sumo.errors.UserInputError`). A KeyboardInterrupt stops it: no queued run
    starts, runs in flight are killed, the table is written from what finished and the outcome
    says ``interrupted``. ``progress``: a tqdm bar on stderr.
    """
    specs = expand(cfg)
    out = prepare_sweep_folder(Path(cfg.out))
    with sweep_lock(out):
        clean_stale_attempts(out)
        write_json_atomic(out / "sweep.json", {
            "name": cfg.name, "config": asdict(cfg), "runs": [s.run_id for s in specs]})
        todo = [s for s in specs if not is_complete(out / RUNS_DIR / s.run_id, s.run_id)]
        skipped = len(specs) - len(todo)
        log.info("sweep %s: %d runs, %d already finished", cfg.name, len(specs), skipped)
        counts = {"completed": 0, "failed": 0, "skipped": 0, "cancelled": 0}
        failures: list[dict[str, Any]] = []
        bar = None
        if progress and todo:
            from tqdm import tqdm
            bar = tqdm(total=len(specs), initial=skipped, unit="run", desc=cfg.name,
                       dynamic_ncols=True)

        def on_done(r: Result) -> None:
            counts[r["status"]] = counts.get(r["status"], 0) + 1
            if r["status"] == "failed":
                failures.append(r)
            if bar is not None:
                bar.update(1)
                bar.set_postfix(failed=counts["failed"])

        interrupted = False
        try:
            if todo:
                (executor or local_executor)(todo, jobs or cfg.jobs, on_done)
        except KeyboardInterrupt:
            interrupted = True
        finally:
            if bar is not None:
                bar.close()
            clean_stale_attempts(out)
        results = write_results(out, specs)
    done = sum(counts.values())
    return SweepOutcome(out=out, total=len(specs), skipped=skipped + counts["skipped"],
                        completed=counts["completed"], failed=counts["failed"],
                        results=results, failures=failures, interrupted=interrupted,
                        not_started=len(todo) - done)
