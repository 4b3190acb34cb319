#!/usr/bin/env python3
"""Runtime cost of KIDL control against SUMO's built-in IDM, same scenario, same process.

For N controlled vehicles (default 100 and 1,000) on the straight 12 km road, standing in a
queue then driving off, it runs the scenario twice with no FCD output:

* baseline: every vehicle is SUMO's built-in IDM;
* KIDL: every vehicle is driven by a model file through libsumo (read, predict, setSpeed);

and prints ms/step of both and the ratio (target at 1,000 vehicles: <= 1.5x). It then times
model inference for a batch of 1,000: the TorchScript module vs a plain numpy forward of the
same weights.

    python benchmarks/bench_runtime.py [--model models/kidl.pt] [--vehicles 100 1000]
"""
from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from kidl_sumo.model import CarFollowingModel, load_model
from kidl_sumo.runner import RunConfig, run_scenario
from kidl_sumo.scenario import default_model_path

ROOT = Path(__file__).resolve().parents[1]
NET = ROOT / "networks" / "straight_12km.net.xml"
SPACING = 11.0  # front-to-front distance in the initial queue [m]


def write_queue(folder: Path, n: int, model: Path | None, steps: int) -> Path:
    kidl = f'<param key="kidl.model" value="{model}"/>' if model else ""
    lines = ['<routes>',
             f'<vType id="car" length="5" minGap="2" accel="2.6" decel="4.5" tau="1.2" '
             f'maxSpeed="30" speedDev="0" carFollowModel="IDM">{kidl}</vType>',
             '<route id="road" edges="road"/>']
    x0 = n * SPACING + 10
    for i in range(n):
        lines.append(f'<vehicle id="q{i:04d}" type="car" route="road" depart="0" '
                     f'departPos="{x0 - i * SPACING:.2f}" departSpeed="0" '
                     f'insertionChecks="none"/>')
    lines.append("</routes>")
    name = "kidl" if model else "idm"
    (folder / f"{name}.rou.xml").write_text("\n".join(lines))
    cfg = folder / f"{name}.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{NET}"/><route-files '
                   f'value="{name}.rou.xml"/></input><time><end value="{steps / 10:g}"/></time>'
                   '</configuration>')
    return cfg


def ms_per_step(cfg: Path, warm_steps: int) -> tuple[float, dict]:
    marks: list[float] = []
    summary = run_scenario(RunConfig(sumocfg=cfg, out=None, write_fcd=False, plots=False),
                           on_step=lambda t: marks.append(time.perf_counter()))
    timed = marks[warm_steps:]
    return 1000.0 * (timed[-1] - timed[0]) / (len(timed) - 1), summary


def numpy_forward(model: CarFollowingModel):
    """A plain numpy forward of the same weights (StudentMLP layout or IDM parameters)."""
    sd = {k: v.detach().double().numpy() for k, v in model.module.state_dict().items()}
    if "x_mean" in sd:
        layers = sorted({int(k.split(".")[1]) for k in sd if k.startswith("net.")})
        acts = {"tanh": np.tanh, "softplus": lambda z: np.logaddexp(0, z),
                "silu": lambda z: z / (1 + np.exp(-z))}
        act = acts[(model.card.metadata.get("training", {}).get("student", {}) or {})
                   .get("activation", "tanh")] if isinstance(
            model.card.metadata.get("training"), dict) else np.tanh

        def f(x: np.ndarray) -> np.ndarray:
            z = (x - sd["x_mean"]) / sd["x_std"]
            for j, i in enumerate(layers):
                z = z @ sd[f"net.{i}.weight"].T + sd[f"net.{i}.bias"]
                if j < len(layers) - 1:
                    z = act(z)
            return z[:, 0] * sd["a_scale"][0] + sd["a_shift"][0]
        return f
    p = model.card.metadata["parameters"]

    def idm(x: np.ndarray) -> np.ndarray:
        v, s, dv = x[:, 0], x[:, 1], x[:, 2]
        ss = p["s0"] + np.maximum(0, v * p["T"] + v * dv / (2 * np.sqrt(p["a"] * p["b"])))
        return p["a"] * (1 - (v / p["v0"]) ** p["delta"] - (ss / np.maximum(s, 1e-3)) ** 2)
    return idm


def bench_inference(model: CarFollowingModel, n: int = 1000, reps: int = 2000) -> None:
    rng = np.random.default_rng(0)
    lo, hi = model.domain.lower, model.domain.upper
    x = lo + rng.random((n, 3)) * (hi - lo)
    f = numpy_forward(model)
    np.testing.assert_allclose(f(x), model.predict_rows(x), rtol=1e-4, atol=1e-4)
    for name, fn in (("torchscript", model.predict_rows), ("numpy", f)):
        fn(x)
        t0 = time.perf_counter()
        for _ in range(reps):
            fn(x)
        print(f"inference batch {n}: {name:12s} {1e6 * (time.perf_counter() - t0) / reps:8.1f} us")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", type=Path, default=None)
    ap.add_argument("--vehicles", type=int, nargs="+", default=[100, 1000])
    ap.add_argument("--steps", type=int, default=600)
    args = ap.parse_args()
    model_path = (args.model or default_model_path()).resolve()
    model = load_model(model_path)
    print(f"model: {model_path.name}")
    with tempfile.TemporaryDirectory() as tmp:
        for n in args.vehicles:
            folder = Path(tmp) / f"n{n}"
            folder.mkdir()
            base, sb = ms_per_step(write_queue(folder, n, None, args.steps), 50)
            kidl, sk = ms_per_step(write_queue(folder, n, model_path, args.steps), 50)
            assert sk["vehicles_controlled"] == n and sb["vehicles_controlled"] == 0
            print(f"{n:5d} vehicles: SUMO IDM {base:7.3f} ms/step   KIDL ({model.name}) "
                  f"{kidl:7.3f} ms/step   ratio {kidl / base:5.2f}x")
    bench_inference(model)


if __name__ == "__main__":
    main()
