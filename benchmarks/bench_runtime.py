#!/usr/bin/env python3
"""Runtime cost of the KIDL plugin against SUMO's IDM and against the floor of its design.

Same process, same scenario (a 3-lane straight road, N vehicles standing in queues that drive
off; no FCD, no outputs), each variant a fresh libsumo simulation of the same seed:

* ``sumo``: every vehicle is SUMO's own IDM (plain ``simulationStep`` loop);
* ``floor``: the bare minimum of this design: per vehicle getLeader, getSpeed and setSpeed
  (raw libsumo bindings, speed mode 24) with a numpy IDM in between;
* ``kidl``: ``kidl_sumo.attach(libsumo, listener=False)`` + ``plugin.step()`` before each
  ``simulationStep`` (all vehicles KIDL, the model file given).

Rounds: each round runs the three variants once, in an order that rotates from round to
round (so a busy spell of the machine does not always hit the same variant). It prints, per
vehicle count, ms/step (steps after a warm-up) and the ratios kidl/sumo and kidl/floor
(target <= 1.3x the floor) three ways:

* ``best``: best round of each variant (the old figure);
* ``median``: the median over rounds of the ratio within a round (paired), with its range;
* ``per-step min``: every run of a variant is the same deterministic simulation, so the time
  of step k is taken as its minimum over rounds before summing (noise only ever adds time).

Then the model's inference time per batch of 1,000 rows: TorchScript on one thread vs the
runtime's numpy forward of the same weights (:mod:`kidl_sumo.model_numpy`).

    python benchmarks/bench_runtime.py [--model models/kidl.pt] [--vehicles 1000] [--repeat 5]
"""
from __future__ import annotations

import argparse
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np
import sumolib

from kidl_sumo.model import CarFollowingModel, load_model
from kidl_sumo.scenario import default_model_path
from kidl_sumo.sumo import SPEED_MODE_BACKSTOP, _import_libsumo

LANES = 3
SPACING = 11.0  # front-to-front distance in the initial queues [m]
ROAD = 12000.0  # [m]
IDM = dict(a=2.6, b=4.5, T=1.2, s0=2.0, v0=30.0, delta=4.0)  # the vType's, for the floor
SUMO_ARGS = ["--step-length", "0.1", "--step-method.ballistic", "true", "--no-step-log",
             "true", "--duration-log.disable", "true", "--no-warnings", "true",
             "--collision.action", "warn", "--collision.mingap-factor", "0",
             "--collision.check-junctions", "true", "--seed", "42"]


def write_scenario(folder: Path, n: int, steps: int, model: Path) -> Path:
    """A 3-lane road with ``n`` vehicles in ``LANES`` standing queues (vType IDM, KIDL
    param naming ``model``)."""
    (folder / "r.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/>'
                                      f'<node id="b" x="{ROAD:g}" y="0"/></nodes>')
    (folder / "r.edg.xml").write_text('<edges><edge id="road" from="a" to="b" '
                                      f'numLanes="{LANES}" speed="40"/></edges>')
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", "r.nod.xml", "-e", "r.edg.xml", "-o", "road.net.xml",
                    "--no-warnings", "true"], cwd=folder, check=True, capture_output=True)
    p = IDM
    lines = ['<routes>',
             f'<vType id="car" length="5" minGap="{p["s0"]}" accel="{p["a"]}" '
             f'decel="{p["b"]}" tau="{p["T"]}" maxSpeed="{p["v0"]}" speedDev="0" '
             f'carFollowModel="IDM" laneChangeModel="LC2013">'
             f'<param key="kidl.model" value="{model}"/></vType>',
             '<route id="road" edges="road"/>']
    per_lane = -(-n // LANES)
    x0 = per_lane * SPACING + 10
    for i in range(n):
        lane, k = i % LANES, i // LANES
        lines.append(f'<vehicle id="q{i:05d}" type="car" route="road" depart="0" '
                     f'departLane="{lane}" departPos="{x0 - k * SPACING:.2f}" '
                     f'departSpeed="0" insertionChecks="none"/>')
    lines.append("</routes>")
    (folder / "q.rou.xml").write_text("\n".join(lines))
    cfg = folder / "q.sumocfg"
    cfg.write_text('<configuration><input><net-file value="road.net.xml"/><route-files '
                   f'value="q.rou.xml"/></input><time><end value="{steps / 10 + 1:g}"/>'
                   '</time></configuration>')
    return cfg


def _numpy_idm(v: np.ndarray, gap: np.ndarray, vl: np.ndarray) -> np.ndarray:
    p = IDM
    has = ~np.isnan(gap)
    s = np.where(has, gap, 1e6)
    dv = np.where(has, v - np.nan_to_num(vl), 0.0)
    ss = p["s0"] + np.maximum(0.0, v * p["T"] + v * dv / (2 * np.sqrt(p["a"] * p["b"])))
    return p["a"] * (1 - (v / p["v0"]) ** p["delta"] - (ss / np.maximum(s, 0.1)) ** 2)


def run_variant(cfg: Path, variant: str, steps: int, warm: int, model: Path) -> np.ndarray:
    """Duration of each step after the first ``warm`` ones [ms]: the variant's control work
    plus SUMO's simulationStep."""
    import kidl_sumo
    libsumo = _import_libsumo()
    libsumo.start(["sumo", "-c", str(cfg)] + SUMO_ARGS)
    raw = libsumo._libsumo
    get_speed, get_leader, set_speed = (raw.vehicle_getSpeed, raw.vehicle_getLeader,
                                        raw.vehicle_setSpeed)
    step = libsumo.simulationStep
    plugin = None
    try:
        step()
        ids = list(libsumo.vehicle.getIDList())
        if variant == "kidl":
            plugin = kidl_sumo.attach(libsumo, kidl_vtypes=["all"], model=model,
                                      listener=False)
        elif variant == "floor":
            for vid in ids:
                libsumo.vehicle.setSpeedMode(vid, SPEED_MODE_BACKSTOP)
        clock = time.perf_counter
        times = np.zeros(steps)
        for k in range(steps):
            t0 = clock()
            if plugin is not None:
                plugin.step()
            elif variant == "floor":
                v = np.fromiter((get_speed(x) for x in ids), float, len(ids))
                speed = dict(zip(ids, v.tolist()))
                lead = [get_leader(x, 1000.0) for x in ids]
                gap = np.array([(d + IDM["s0"]) if lid else np.nan for lid, d in lead])
                vl = np.array([speed[lid] if lid in speed else (get_speed(lid) if lid
                               else np.nan) for lid, _ in lead])
                v_next = np.maximum(v + _numpy_idm(v, gap, vl) * 0.1, 0.0)
                for x, s in zip(ids, v_next.tolist()):
                    set_speed(x, s)
            step()
            times[k] = clock() - t0
        if plugin is not None:
            assert plugin.stats.vehicles_controlled == len(ids)
    finally:
        libsumo.close()
    return 1000.0 * times[warm:]


def bench_inference(model: CarFollowingModel, n: int = 1000, reps: int = 2000) -> None:
    """Forward of ``n`` rows through ``predict_rows``: the TorchScript module on one thread vs
    the runtime's numpy forward of the same weights (where the model has one), hot loop."""
    import torch
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    twin = getattr(model, "numpy_forward", None)  # None also for code before it existed
    try:
        rng = np.random.default_rng(0)
        lo, hi = model.domain.lower, model.domain.upper
        x = lo + rng.random((n, 3)) * (hi - lo)
        paths = [("torchscript", None)] + ([("numpy", twin)] if twin is not None else [])
        out = {}
        for name, f in paths:
            if hasattr(model, "numpy_forward"):
                model.numpy_forward = f
            out[name] = model.predict_rows(x)
            t0 = time.perf_counter()
            for _ in range(reps):
                model.predict_rows(x)
            print(f"inference, batch of {n}: {name:12s} "
                  f"{1e6 * (time.perf_counter() - t0) / reps:8.1f} us")
        if twin is not None:
            print(f"  numpy vs torchscript: max |diff| "
                  f"{np.abs(out['numpy'] - out['torchscript']).max():.2g} m/s^2")
        else:
            print("  (no numpy forward for this model: the runtime uses TorchScript)")
    finally:
        if hasattr(model, "numpy_forward"):
            model.numpy_forward = twin
        torch.set_num_threads(before)


VARIANTS = ("sumo", "floor", "kidl")


def report(n: int, runs: dict[str, list[np.ndarray]]) -> None:
    """Print ms/step and the ratios of ``runs`` (per variant, one per-step array per round)."""
    mean = {k: [float(t.mean()) for t in v] for k, v in runs.items()}
    best = {k: min(v) for k, v in mean.items()}
    step_min = {k: float(np.min(np.stack(v), axis=0).mean()) for k, v in runs.items()}

    def paired(base: str) -> str:
        r = [a / b for a, b in zip(mean["kidl"], mean[base])]
        return f"{statistics.median(r):5.2f}x ({min(r):.2f}-{max(r):.2f})"

    print(f"{n:5d} vehicles, {len(mean['kidl'])} rounds, ms/step "
          f"(SUMO IDM / floor / KIDL) and KIDL/SUMO, KIDL/floor (target <= 1.3x):")
    for label, ms in (("best", best), ("per-step min", step_min)):
        print(f"  {label:13s} {ms['sumo']:7.3f} {ms['floor']:7.3f} {ms['kidl']:7.3f} | "
              f"KIDL/SUMO {ms['kidl'] / ms['sumo']:5.2f}x  KIDL/floor "
              f"{ms['kidl'] / ms['floor']:5.2f}x  floor/SUMO {ms['floor'] / ms['sumo']:5.2f}x")
    print(f"  median of paired rounds (range): KIDL/SUMO {paired('sumo')}  "
          f"KIDL/floor {paired('floor')}")
    print("  rounds, KIDL/floor: " + " ".join(f"{a / b:.2f}" for a, b in
                                             zip(mean["kidl"], mean["floor"])))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", type=Path, default=None)
    ap.add_argument("--vehicles", type=int, nargs="+", default=[1000])
    ap.add_argument("--steps", type=int, default=400)
    ap.add_argument("--warm", type=int, default=50)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    model_path = (args.model or default_model_path()).resolve()
    model = load_model(model_path)
    print(f"model: {model_path.name}; {LANES}-lane road, no FCD, ms/step after "
          f"{args.warm} warm-up steps, {args.repeat} interleaved rounds")
    with tempfile.TemporaryDirectory() as tmp:
        for n in args.vehicles:
            folder = Path(tmp) / f"n{n}"
            folder.mkdir()
            cfg = write_scenario(folder, n, args.steps, model_path)
            runs: dict[str, list[np.ndarray]] = {k: [] for k in VARIANTS}
            for r in range(args.repeat):
                for variant in VARIANTS[r % 3:] + VARIANTS[:r % 3]:
                    runs[variant].append(run_variant(cfg, variant, args.steps, args.warm,
                                                     model_path))
            report(n, runs)
    bench_inference(model)


if __name__ == "__main__":
    main()
