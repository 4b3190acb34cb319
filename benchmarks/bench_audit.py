#!/usr/bin/env python3
"""Cost of the safety audit (kidl_sumo/audit.py) against the SUMO step, same run, same process.

Two cases, SUMO's own models only (the audit's cost does not depend on who drives):

* ``queue``: 1,000 vehicles standing in a queue on the straight 12 km road, driving off (SUMO's
  IDM): the per-vehicle speed check dominates;
* ``grid``: the full signalised grid (scenarios/grid/grid.sumocfg, 9 signals, 236 watched
  links) from t = 200 s, where the per-lane and per-signal reads dominate;
* the same grid with every car KIDL: the step timed is the plugin's step + SUMO's step.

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

from kidl_sumo.audit import Audit  # noqa: E402
from kidl_sumo.sumo import SumoSession  # noqa: E402


SPACING = 11.0
"""Front-to-front distance in the initial queue [m]."""


def write_queue(folder: Path, n: int, end: float) -> Path:
    """``n`` SUMO-IDM cars standing in one queue on the 12 km road."""
    net = ROOT / "networks" / "straight_12km.net.xml"
    lines = ["<routes>", '<vType id="car" length="5" minGap="2" accel="2.6" decel="4.5" '
             'tau="1.2" maxSpeed="30" speedDev="0" carFollowModel="IDM"/>',
             '<route id="road" edges="road"/>']
    x0 = n * SPACING + 10
    lines += [f'<vehicle id="q{i:04d}" type="car" route="road" depart="0" departPos='
              f'"{x0 - i * SPACING:.2f}" departSpeed="0" insertionChecks="none"/>'
              for i in range(n)]
    (folder / "queue.rou.xml").write_text("\n".join(lines + ["</routes>"]))
    cfg = folder / "queue.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{net}"/><route-files '
                   f'value="queue.rou.xml"/></input><time><end value="{end:g}"/></time>'
                   "</configuration>")
    return cfg


def measure(cfg: Path, steps: int, warm: int, kidl: bool = False) -> dict:
    """ms per step of SUMO's step (with the KIDL plugin's step when ``kidl``) and of the
    audit."""
    sim = SumoSession(cfg, seed=1)
    plugin = None
    try:
        if kidl:
            from kidl_sumo.plugin import attach
            plugin = attach(sim.conn, kidl_vtypes=["all"], failsafe="none", listener=False)
        for _ in range(warm):
            if plugin is not None:
                plugin.step()
            sim.step()
        audit = Audit.for_plugin(sim, plugin) if plugin is not None else Audit(sim, set())
        t_step = t_audit = 0.0
        vehicles = 0
        for _ in range(steps):
            t0 = time.perf_counter()
            if plugin is not None:
                plugin.step()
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
    with tempfile.TemporaryDirectory() as tmp:
        queue = write_queue(Path(tmp), 1000, 200.0)
        cases = {"queue (1,000 vehicles)": measure(queue, args.steps, 20),
                 "grid (full scenario, t >= 200 s)": measure(
                     ROOT / "scenarios" / "grid" / "grid.sumocfg", args.steps, 2000),
                 "grid, all cars KIDL (plugin step + SUMO step)": measure(
                     ROOT / "scenarios" / "grid" / "grid.sumocfg", args.steps, 2000, True)}
    print("| case | vehicles | step [ms] | audit [ms] | audit / step |")
    print("| --- | ---: | ---: | ---: | ---: |")
    for name, r in cases.items():
        print(f"| {name} | {r['vehicles']:.0f} | {r['step_ms']:.2f} | {r['audit_ms']:.2f} | "
              f"{r['ratio']:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
