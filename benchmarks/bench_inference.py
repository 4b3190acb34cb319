#!/usr/bin/env python3
"""Benchmark: inference time of contract model files per 1,000 rows (TorchScript, one thread).

For each model: median wall time of ``CarFollowingModel.predict_rows`` (what the runtime calls
every step: numpy in, inference mode, numpy out) on a [1000, 3] batch of inputs spread over its
domain, and its ratio to the first model, so the numbers stay comparable on a loaded machine. The baseline in the same process: ``torch.tanh``
on a [1000, 64] tensor (the activation of one hidden layer alone).
"""
from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np
import torch

from kidl_sumo.model import load_model

ROWS = 1000


def _median_ms(fn, reps: int, rounds: int = 7) -> float:
    """Median over ``rounds`` of the mean time of ``reps`` calls [ms]."""
    fn()
    out = []
    for _ in range(rounds):
        t0 = time.perf_counter()
        for _ in range(reps):
            fn()
        out.append((time.perf_counter() - t0) / reps * 1e3)
    return statistics.median(out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("models", nargs="+", type=Path)
    ap.add_argument("--reps", type=int, default=300)
    args = ap.parse_args()
    torch.set_num_threads(1)
    rng = np.random.default_rng(0)
    z = torch.rand(ROWS, 64)
    base = _median_ms(lambda: torch.tanh(z), args.reps)
    print(f"baseline torch.tanh [{ROWS}, 64]: {base:.3f} ms")
    first = None
    for path in args.models:
        m = load_model(path)
        lo, hi = np.asarray(m.domain.lower), np.asarray(m.domain.upper)
        x = lo + rng.random((ROWS, 3)) * (hi - lo)
        ms = _median_ms(lambda: m.predict_rows(x), args.reps)
        first = first or ms
        hidden = ((m.card.metadata.get("training") or {}).get("config") or {}).get(
            "student", {}).get("hidden")
        print(f"{path}: hidden {hidden}: {ms:.3f} ms per {ROWS} rows "
              f"({ms / base:.2f}x tanh, {ms / first:.2f}x the first model)")


if __name__ == "__main__":
    main()
