#!/usr/bin/env python3
"""What the run's outputs cost: wall time against SUMO writing the same FCD, and peak memory
against run length. Whole processes, as a user runs them.

cost    the 1,000-vehicle queues of bench_runtime.py (3-lane straight road, every vehicle
        KIDL), ``--steps`` long and 100 steps long; marginal ms/step = difference of the two
        wall times / difference of steps (start-up removed). Processes, each timed
        ``--reps`` times interleaved, best kept:
          sumo, no FCD                    | sumo writing Parquet FCD (baseline)
          sumo writing CSV FCD (what kidl-sumo asks SUMO for)
          kidl-sumo run (default: FCD parts) | --fcd-format parquet | --no-fcd
        Ratios are against ``sumo`` writing the same FCD columns in Parquet.
memory  peak RSS (ru_maxrss of the process, SUMO included: libsumo runs in it) of
        ``kidl-sumo run scenarios/i80/i80.sumocfg`` at two run lengths, with FCD and the
        time-space plot, with ``--fcd-format parquet`` and without FCD.

    python benchmarks/bench_outputs.py [--vehicles 1000] [--steps 600] [--reps 2]
                                       [--lengths 300 900] [--skip-cost] [--skip-memory]
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import sumolib

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from bench_runtime import write_scenario  # noqa: E402  (the 3-lane queue road)
from kidl_sumo.outputs import fcd_sumo_args  # noqa: E402
from kidl_sumo.scenario import default_model_path  # noqa: E402

RSS_WRAPPER = ("import resource, sys, contextlib, io\n"
               "from kidl_sumo.cli import main\n"
               "with contextlib.redirect_stdout(io.StringIO()):\n"
               "    rc = main(sys.argv[2:])\n"
               "open(sys.argv[1], 'w').write(str(resource.getrusage("
               "resource.RUSAGE_SELF).ru_maxrss))\n"
               "sys.exit(rc)\n")


def _env() -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": str(ROOT)}


def _wall(cmd: list[str], cwd: Path) -> float:
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, env=_env())
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise RuntimeError(f"{cmd[:4]}... failed: {proc.stderr[-600:]}")
    return wall


def _sumo(cfg: Path, steps: int, extra: list[str]) -> list[str]:
    return [sumolib.checkBinary("sumo"), "-c", str(cfg), "--end", f"{steps / 10:g}",
            "--step-length", "0.1",
            "--step-method.ballistic", "true", "--no-step-log", "true",
            "--duration-log.disable", "true", "--precision", "6", *extra]


def _kidl(cfg: Path, steps: int, out: Path, extra: list[str]) -> list[str]:
    return [sys.executable, "-m", "kidl_sumo.cli", "run", str(cfg), "--end", f"{steps / 10:g}",
            "--out", str(out), "--no-progress", *extra]


def bench_cost(n: int, steps: int, reps: int) -> None:
    model = default_model_path().resolve()
    short = 100
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        kidl_cfg = write_scenario(folder, n, steps, model)
        sumo_cfg = kidl_cfg  # the sumo binary ignores the kidl.model param: SUMO's IDM
        csv_args = [a for a in fcd_sumo_args(folder / "f.csv", None)]
        pq_args = fcd_sumo_args(folder / "f.parquet", None)
        cases = {
            "sumo, no FCD": lambda s: _sumo(sumo_cfg, s, []),
            "sumo, Parquet FCD (baseline)": lambda s: _sumo(sumo_cfg, s, pq_args),
            "sumo, CSV FCD": lambda s: _sumo(sumo_cfg, s, csv_args),
            "kidl-sumo run (FCD parts, default)": lambda s: _kidl(kidl_cfg, s, folder / "o1",
                                                                  ["--no-plot"]),
            "kidl-sumo run --fcd-format parquet": lambda s: _kidl(
                kidl_cfg, s, folder / "o2", ["--no-plot", "--fcd-format", "parquet"]),
            "kidl-sumo run --no-fcd": lambda s: _kidl(kidl_cfg, s, folder / "o3", ["--no-fcd"]),
        }
        best: dict[str, dict[int, float]] = {k: {} for k in cases}
        for _ in range(reps):
            for name, make in cases.items():
                for s in (short, steps):
                    w = _wall(make(s), folder)
                    best[name][s] = min(best[name].get(s, float("inf")), w)
        base = best["sumo, Parquet FCD (baseline)"]
        base_marg = (base[steps] - base[short]) / (steps - short) * 1000
        print(f"cost: {n} vehicles, {steps} steps (marginal over {steps - short} steps), "
              f"best of {reps}, load average {os.getloadavg()[0]:.1f}")
        print(f"{'process':38s} {'whole s':>8s} {'ratio':>6s} {'ms/step':>8s} {'ratio':>6s}")
        for name, b in best.items():
            marg = (b[steps] - b[short]) / (steps - short) * 1000
            print(f"{name:38s} {b[steps]:8.2f} {b[steps] / base[steps]:5.2f}x {marg:8.2f} "
                  f"{marg / base_marg:5.2f}x")


def _peak_rss(args: list[str]) -> float:
    """Peak RSS [MB] of one kidl-sumo process running ``args``."""
    with tempfile.NamedTemporaryFile(suffix=".rss") as f:
        proc = subprocess.run([sys.executable, "-c", RSS_WRAPPER, f.name, *args],
                              capture_output=True, text=True, env=_env())
        if proc.returncode != 0:
            raise RuntimeError(proc.stderr[-600:])
        return int(Path(f.name).read_text()) / 1024


def bench_memory(lengths: list[int]) -> None:
    cfg = ROOT / "scenarios" / "i80" / "i80.sumocfg"
    variants = {"FCD parts + plot (default)": [], "--fcd-format parquet + plot":
                ["--fcd-format", "parquet"], "--no-fcd": ["--no-fcd"]}
    print(f"memory: {cfg.relative_to(ROOT)}, peak RSS [MB] by run length")
    print(f"{'variant':30s} " + " ".join(f"{L:>7d} s" for L in lengths) + "   growth")
    with tempfile.TemporaryDirectory() as tmp:
        for name, extra in variants.items():
            peaks = []
            for L in lengths:
                out = Path(tmp) / f"{len(peaks)}-{L}"
                peaks.append(_peak_rss(["run", str(cfg), "--end", str(L), "--out", str(out),
                                        "--no-progress", *extra]))
                rows = json.loads((out / "summary.json").read_text()).get("fcd_rows")
            print(f"{name:30s} " + " ".join(f"{p:9.0f}" for p in peaks)
                  + f"   {peaks[-1] / peaks[0]:5.2f}x  (fcd rows at {lengths[-1]} s: {rows})")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vehicles", type=int, default=1000)
    ap.add_argument("--steps", type=int, default=600)
    ap.add_argument("--reps", type=int, default=2)
    ap.add_argument("--lengths", type=int, nargs=2, default=[300, 900])
    ap.add_argument("--skip-cost", action="store_true")
    ap.add_argument("--skip-memory", action="store_true")
    args = ap.parse_args()
    if not args.skip_cost:
        bench_cost(args.vehicles, args.steps, args.reps)
    if not args.skip_memory:
        bench_memory(args.lengths)


if __name__ == "__main__":
    main()
