#!/usr/bin/env python3
"""Where the time of one control step goes: the plugin's stages against the floor's parts.

Same scenario as benchmarks/bench_runtime.py (N vehicles in queues on a 3-lane road, no FCD).
Runs the floor loop and the plugin once each in this process (floor first) and prints ms per
step after the warm-up for each part, timed with perf_counter around the stage methods of
:class:`kidl_sumo.plugin.KidlPlugin` (a few microseconds of timing overhead per stage):

    floor  speeds, leaders, gap/leader speed, IDM, setSpeed, simulationStep
    KIDL   sync, read, obstacles+limits, model (compute_step; predict_rows inside it),
           command (setSpeed inside it), count, record, simulationStep

    python benchmarks/profile_runtime.py [--vehicles 1000] [--model models/kidl.pt]
"""
from __future__ import annotations

import argparse
import collections
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Callable

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bench_runtime as br  # noqa: E402  (the same scenario and floor)
from kidl_sumo.scenario import default_model_path  # noqa: E402

Timer = collections.defaultdict


def _wrap(owner: Any, name: str, label: str, acc: dict[str, float]) -> Callable[[], None]:
    """Time ``owner.name`` into ``acc[label]``; returns the undo."""
    f = getattr(owner, name)

    def timed(*a, **k):
        t0 = time.perf_counter()
        try:
            return f(*a, **k)
        finally:
            acc[label] += time.perf_counter() - t0
    setattr(owner, name, timed)
    return lambda: setattr(owner, name, f)


def profile_floor(cfg: Path, steps: int, warm: int) -> dict[str, float]:
    """ms per step of the floor's parts (the loop of bench_runtime.run_variant, timed)."""
    libsumo = br._import_libsumo()
    libsumo.start(["sumo", "-c", str(cfg)] + br.SUMO_ARGS)
    raw = libsumo._libsumo
    get_speed, get_leader, set_speed = (raw.vehicle_getSpeed, raw.vehicle_getLeader,
                                        raw.vehicle_setSpeed)
    acc: dict[str, float] = Timer(float)
    try:
        libsumo.simulationStep()
        ids = list(libsumo.vehicle.getIDList())
        for vid in ids:
            libsumo.vehicle.setSpeedMode(vid, br.SPEED_MODE_BACKSTOP)
        for k in range(steps):
            if k == warm:
                acc.clear()
            t = [time.perf_counter()]
            v = np.fromiter((get_speed(x) for x in ids), float, len(ids))
            speed = dict(zip(ids, v.tolist()))
            t.append(time.perf_counter())
            lead = [get_leader(x, 1000.0) for x in ids]
            t.append(time.perf_counter())
            gap = np.array([(d + br.IDM["s0"]) if lid else np.nan for lid, d in lead])
            vl = np.array([speed[lid] if lid in speed else (get_speed(lid) if lid else np.nan)
                           for lid, _ in lead])
            t.append(time.perf_counter())
            v_next = np.maximum(v + br._numpy_idm(v, gap, vl) * 0.1, 0.0)
            t.append(time.perf_counter())
            for x, s in zip(ids, v_next.tolist()):
                set_speed(x, s)
            t.append(time.perf_counter())
            libsumo.simulationStep()
            t.append(time.perf_counter())
            for label, a, b in zip(("speeds", "leaders", "gap/leader speed", "IDM",
                                    "setSpeed", "simulationStep"), t, t[1:]):
                acc[label] += b - a
    finally:
        libsumo.close()
    return {k: 1000.0 * v / (steps - warm) for k, v in acc.items()}


def profile_kidl(cfg: Path, steps: int, warm: int, model: Path) -> dict[str, float]:
    """ms per step of the plugin's stages."""
    import kidl_sumo
    from kidl_sumo import plugin as P
    from kidl_sumo.model import CarFollowingModel
    from kidl_sumo.sumo import SumoAdapter
    acc: dict[str, float] = Timer(float)
    undo = [_wrap(P.KidlPlugin, name, label, acc) for name, label in (
        ("_sync_vehicles", "sync"), ("_read", "read"),
        ("_obstacles_and_caps", "obstacles+limits"), ("_command", "command"),
        ("_count", "count"), ("_record", "record")) if hasattr(P.KidlPlugin, name)]
    undo.append(_wrap(P, "compute_step", "model (compute_step)", acc))
    undo.append(_wrap(CarFollowingModel, "predict_rows", "  of which predict_rows", acc))
    undo.append(_wrap(SumoAdapter, "command", "  of which setSpeed calls", acc))
    libsumo = br._import_libsumo()
    libsumo.start(["sumo", "-c", str(cfg)] + br.SUMO_ARGS)
    try:
        libsumo.simulationStep()
        plugin = kidl_sumo.attach(libsumo, kidl_vtypes=["all"], model=model, listener=False)
        forward = ("numpy" if getattr(plugin.groups[0].model, "numpy_forward", None)
                   is not None else "TorchScript")
        for k in range(steps):
            if k == warm:
                acc.clear()
            t0 = time.perf_counter()
            plugin.step()
            t1 = time.perf_counter()
            libsumo.simulationStep()
            acc["(plugin.step total)"] += t1 - t0
            acc["simulationStep"] += time.perf_counter() - t1
    finally:
        libsumo.close()
        for u in undo:
            u()
    out = {k: 1000.0 * v / (steps - warm) for k, v in acc.items()}
    out[f"(forward: {forward})"] = float("nan")
    return out


ORDER = {"floor": ["speeds", "leaders", "gap/leader speed", "IDM", "setSpeed"],
         "KIDL": ["sync", "read", "obstacles+limits", "model (compute_step)",
                  "  of which predict_rows", "command", "  of which setSpeed calls", "count",
                  "record", "(plugin.step total)"]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", type=Path, default=None)
    ap.add_argument("--vehicles", type=int, default=1000)
    ap.add_argument("--steps", type=int, default=400)
    ap.add_argument("--warm", type=int, default=50)
    args = ap.parse_args()
    model = (args.model or default_model_path()).resolve()
    with tempfile.TemporaryDirectory() as tmp:
        cfg = br.write_scenario(Path(tmp), args.vehicles, args.steps, model)
        floor = profile_floor(cfg, args.steps, args.warm)
        kidl = profile_kidl(cfg, args.steps, args.warm, model)
    print(f"{args.vehicles} vehicles, ms/step after {args.warm} warm-up steps, {model.name}")
    for name, parts in (("floor", floor), ("KIDL", kidl)):
        work = sum(v for k, v in parts.items() if k != "simulationStep"
                   and not k.startswith(("(", " ")))  # the stages, not their parts
        print(f"{name}: control work {work:.3f} ms + simulationStep "
              f"{parts['simulationStep']:.3f} ms")
        for k in ORDER[name] + [k for k in parts if k not in ORDER[name]]:
            if k in parts and k != "simulationStep":
                v = parts[k]
                print(f"  {k:26s} " + ("" if np.isnan(v) else f"{v:7.3f}"))


if __name__ == "__main__":
    main()
