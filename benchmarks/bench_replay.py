#!/usr/bin/env python3
"""Benchmark: replay all 327 NGSIM I-80 pairs with a KIDL model (target < 2 s on 2 cores).

Uses ``models/kidl.pt`` when it exists, else ``models/idm.pt``; prints the wall time of the
replay (closed-loop simulation plus one-step predictions) and the resulting metrics.
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

import torch

from kidl_sumo.model import load_model
from kidl_train.evaluate import contract_driver
from kidl_train.loaders import load_shared
from kidl_train.replay import replay
from kidl_train.trajectories import PairBatch

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", type=Path, default=None)
    ap.add_argument("--threads", type=int, default=1,
                    help="torch intra-op threads (1: batches of <= 327 rows gain nothing "
                         "from more, and 2 threads on 2 busy cores were 10x slower)")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    path = args.model or next(p for p in (ROOT / "models" / "kidl.pt", ROOT / "models" / "idm.pt")
                              if p.is_file())
    torch.set_num_threads(args.threads)
    pairs, _ = load_shared("ngsim_i80")
    batch = PairBatch.from_pairs(pairs)
    model = load_model(path)
    times, cpu = [], []
    for _ in range(args.repeat):
        driver = contract_driver(model)
        t0, c0 = time.perf_counter(), time.process_time()
        met, _ = replay(batch, driver)
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    print(f"model {path.name}: {len(batch)} pairs, {batch.n_samples} samples, "
          f"{batch.x_follower.shape[1]} steps max, torch threads {args.threads}")
    print(f"replay time: best {min(times):.3f} s, all {[round(t, 3) for t in times]} "
          f"(target < 2 s); CPU time best {min(cpu):.3f} s (wall > CPU: other load)")
    print(f"spacing RMSE {met.pooled['spacing_rmse']:.3f} m, collisions "
          f"{met.pooled['collisions']}, WMAPE {met.pooled['wmape']:.3f}, clamped rows "
          f"{driver.clamped} of {driver.calls}")


if __name__ == "__main__":
    main()
