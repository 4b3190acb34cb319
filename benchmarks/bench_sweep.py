#!/usr/bin/env python3
"""Sweep throughput: the same sweep with ``--jobs 2`` against ``--jobs 1`` (local processes).

The sweep: ``--runs`` runs (KIDL share x seed) of ``scenarios/ring/ring_mixed.sumocfg`` for
``--end`` simulated seconds each, every run in its own 'spawn' process, into fresh temporary
folders. Prints runs per minute for each job count and the ratio jobs-2 / jobs-1 (ideal 2.0 on
two free cores; the per-process start-up, chiefly importing torch, is included, as in any
real sweep).

    python benchmarks/bench_sweep.py [--runs 8] [--end 60] [--jobs 1 2] [--scenario PATH]
"""
from __future__ import annotations

import argparse
import logging
import os
import tempfile
import time
from pathlib import Path

from kidl_sumo.sweep import GridConfig, SweepConfig, run_sweep

ROOT = Path(__file__).resolve().parents[1]


def sweep_config(scenario: Path, runs: int, end: float, out: Path) -> SweepConfig:
    """``runs`` runs: shares 0, 0.5, 1 cycled over seeds 1, 2, ..."""
    shares = [0.0, 0.5, 1.0]
    seeds = list(range(1, -(-runs // len(shares)) + 1))
    cfg = SweepConfig(name="bench", grid=GridConfig(scenario=[str(scenario)], kidl_share=shares,
                                                   seed=seeds), out=out, end=end)
    return cfg


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=6, help="runs per sweep (rounded up to 3k)")
    ap.add_argument("--end", type=float, default=60.0, help="simulated seconds per run [s]")
    ap.add_argument("--jobs", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--scenario", type=Path,
                    default=ROOT / "scenarios" / "ring" / "ring_mixed.sumocfg")
    args = ap.parse_args()
    logging.basicConfig(level=logging.WARNING)
    print(f"cpus: {os.cpu_count()}, load average: {os.getloadavg()[0]:.2f}")
    rate: dict[int, float] = {}
    for jobs in args.jobs:
        with tempfile.TemporaryDirectory(prefix="bench_sweep_") as tmp:
            cfg = sweep_config(args.scenario, args.runs, args.end, Path(tmp))
            t0 = time.perf_counter()
            outcome = run_sweep(cfg, jobs=jobs, progress=False)
            wall = time.perf_counter() - t0
        assert outcome.failed == 0, outcome.failures
        rate[jobs] = outcome.completed / wall * 60.0
        print(f"--jobs {jobs}: {outcome.completed} runs x {args.end:g} s in {wall:.1f} s wall "
              f"= {rate[jobs]:.1f} runs/min")
    if 1 in rate:
        for jobs in sorted(rate):
            if jobs != 1:
                print(f"ratio jobs {jobs} / jobs 1: {rate[jobs] / rate[1]:.2f}x")


if __name__ == "__main__":
    main()
