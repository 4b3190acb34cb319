#!/usr/bin/env python3
"""Cost of the safety audit (kidl_sumo/audit.py) against the SUMO step, same run, same process.

Two cases, SUMO's own models only (the audit's cost does not depend on who drives):

* ``queue``: 1,000 vehicles on the straight 12 km road (benchmarks/bench_runtime.py's queue,
  driving off): the per-vehicle speed check dominates;
* ``grid``: the full signalised grid (scenarios/grid/grid.sumocfg, 9 signals, 236 watched
  links) from t = 200 s, where the per-lane and per-signal reads dominate.

Each step is timed twice: ``simulationStep`` alone and ``Audit.after_step`` alone; the ratio is
audit time / step time (0.10 = the audit adds 10 % to the step).

    python benchmarks/bench_audit.py [--steps 300]
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from kidl_sumo.audit import Audit  # noqa: E402
from kidl_sumo.sumo import SumoSession  # noqa: E402


def measure(cfg: Path, steps: int, warm: int) -> dict:
    sim = SumoSession(cfg, seed=1)
    try:
        for _ in range(warm):
            sim.step()
        audit = Audit(sim, set())
        t_step = t_audit = 0.0
        vehicles = 0
        for _ in range(steps):
            t0 = time.perf_counter()
            sim.step()
            t1 = time.perf_counter()
            audit.after_step()
            t2 = time.perf_counter()
            t_step += t1 - t0
            t_audit += t2 - t1
            vehicles += len(sim.conn.vehicle.getIDList())
        return {"vehicles": vehicles / steps, "step_ms": 1000 * t_step / steps,
                "audit_ms": 1000 * t_audit / steps, "ratio": t_audit / t_step,
                "watched_links": audit.info()["watched_links"]}
    finally:
        sim.close()


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=300)
    args = ap.parse_args(argv)
    from bench_runtime import write_queue
    with tempfile.TemporaryDirectory() as tmp:
        queue = write_queue(Path(tmp), 1000, None, 2000)
        cases = {"queue (1,000 vehicles)": measure(queue, args.steps, 20),
                 "grid (full scenario, t >= 200 s)": measure(
                     ROOT / "scenarios" / "grid" / "grid.sumocfg", args.steps, 2000)}
    print("| case | vehicles | SUMO step [ms] | audit [ms] | audit / step |")
    print("| --- | ---: | ---: | ---: | ---: |")
    for name, r in cases.items():
        print(f"| {name} | {r['vehicles']:.0f} | {r['step_ms']:.2f} | {r['audit_ms']:.2f} | "
              f"{r['ratio']:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
