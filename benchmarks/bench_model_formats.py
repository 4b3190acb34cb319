#!/usr/bin/env python3
"""Inference per 1,000 rows: TorchScript (.pt) vs torch.export (.pt2), and the cost of the
output checks, all in one process, one torch thread.

For the shipped KIDL student (``models/kidl.pt``, rebuilt as an ``nn.Module`` from its weights
and written as ``.pt2`` with the same card) and the IDM reference (``models/idm.pt``) it times

* ``checked``: :meth:`CarFollowingModel.predict_rows` (shape, dtype, finite checks, a copy);
* ``unchecked``: the same forward and numpy conversion without the checks (the old call);
* ``check_output`` alone on a precomputed output (the checks' own cost);

interleaved, median of ``--rounds`` rounds of ``--reps`` calls, and prints us per call, the
.pt2/.pt ratio and the check overhead (us and % of the unchecked call).

    python benchmarks/bench_model_formats.py [--rows 1000] [--reps 300] [--rounds 7]
"""
from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path
from typing import Callable

import numpy as np
import torch

from kidl_sumo.idm import IDMModule, IDMParameters
from kidl_sumo.model import (CarFollowingModel, check_output, load_model, read_card,
                             save_model)

ROOT = Path(__file__).resolve().parents[1]


def unchecked(model: CarFollowingModel) -> Callable[[np.ndarray], np.ndarray]:
    """The pre-check ``predict_rows``: forward and conversion only."""
    dtype = getattr(torch, model.card.dtype)

    def predict(x: np.ndarray) -> np.ndarray:
        with torch.inference_mode():
            out = model.module(torch.from_numpy(np.ascontiguousarray(x)).to(dtype))
        return out.numpy().astype(np.float64, copy=False)
    return predict


def student_module(path: Path) -> torch.nn.Module:
    """The KIDL student as a plain nn.Module with the weights of a TorchScript file."""
    from kidl_train.student import StudentConfig, StudentMLP

    card = read_card(path)
    st = card.metadata["training"]["config"]["student"]
    module = StudentMLP(StudentConfig(hidden=list(st["hidden"]), activation=st["activation"]))
    module.load_state_dict(torch.jit.load(str(path)).state_dict())
    return module.eval()


def time_us(fns: dict[str, Callable[[np.ndarray], np.ndarray]], x: np.ndarray, reps: int,
            rounds: int) -> dict[str, float]:
    """Median us per call of each function, rounds interleaved."""
    samples: dict[str, list[float]] = {k: [] for k in fns}
    for fn in fns.values():
        for _ in range(20):
            fn(x)
    for _ in range(rounds):
        for name, fn in fns.items():
            t0 = time.perf_counter()
            for _ in range(reps):
                fn(x)
            samples[name].append(1e6 * (time.perf_counter() - t0) / reps)
    return {k: statistics.median(v) for k, v in samples.items()}


def bench(name: str, pt: Path, pt2: Path, rows: int, reps: int, rounds: int) -> None:
    a, b = load_model(pt), load_model(pt2)
    rng = np.random.default_rng(0)
    lo, hi = a.domain.lower, a.domain.upper
    x = lo + rng.random((rows, 3)) * (hi - lo)
    np.testing.assert_allclose(a.predict_rows(x), b.predict_rows(x), rtol=1e-5, atol=1e-5)
    t = time_us({"pt checked": a.predict_rows, "pt unchecked": unchecked(a),
                 "pt2 checked": b.predict_rows, "pt2 unchecked": unchecked(b)}, x, reps, rounds)
    print(f"{name} ({rows} rows, us per call, median of {rounds} x {reps}):")
    for k, v in t.items():
        print(f"  {k:14s} {v:8.1f}")
    print(f"  .pt2 / .pt (checked):     {t['pt2 checked'] / t['pt checked']:.2f}x")
    for fmt in ("pt", "pt2"):
        over = t[f"{fmt} checked"] - t[f"{fmt} unchecked"]
        print(f"  check overhead .{fmt}:{'' if fmt == 'pt2' else ' '}     {over:+6.1f} us "
              f"({100 * over / t[f'{fmt} unchecked']:+.1f} %)")
    # the checks alone, on a precomputed output (less noisy than the difference above)
    with torch.inference_mode():
        out = a.module(torch.from_numpy(x).to(getattr(torch, a.card.dtype)))
    alone = time_us({"check": lambda x_: check_output("m", x_, out)}, x, reps, rounds)["check"]
    print(f"  check_output alone:       {alone:6.1f} us "
          f"({100 * alone / t['pt unchecked']:.1f} % of the unchecked .pt call)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rows", type=int, default=1000)
    ap.add_argument("--reps", type=int, default=300)
    ap.add_argument("--rounds", type=int, default=7)
    args = ap.parse_args()
    torch.set_num_threads(1)
    with tempfile.TemporaryDirectory() as tmp:
        kidl = ROOT / "models" / "kidl.pt"
        if kidl.is_file():
            pt2 = save_model(student_module(kidl), Path(tmp) / "kidl.pt2",
                             read_card(kidl).metadata)
            bench("kidl (MLP 64x64 tanh, float32)", kidl, pt2, args.rows, args.reps,
                  args.rounds)
        idm = ROOT / "models" / "idm.pt"
        pt2 = save_model(IDMModule(IDMParameters()), Path(tmp) / "idm.pt2",
                         read_card(idm).metadata)
        bench("idm (float64)", idm, pt2, args.rows, args.reps, args.rounds)


if __name__ == "__main__":
    main()
