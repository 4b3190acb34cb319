#!/usr/bin/env python3
"""Quick real-data score of model files: the aggregated spacing RMSE of ``kidl-train evaluate``
without re-fitting the baselines.

Replays each model on the test splits of the three datasets (the splits of ``kidl-train
evaluate`` for the seed) and aggregates with the IDM* normaliser stored in a previous
evaluation's ``summary.json`` (default ``reports/generalization``), so the number is the one
the generalisation table would show. Prints one line per model; ``--json`` writes them.
"""
from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import torch

from kidl_sumo.model import load_model
from kidl_train.evaluate import EvalConfig, aggregate, contract_driver, load_datasets
from kidl_train.replay import replay
from kidl_train.trajectories import PairBatch

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("models", nargs="+", type=Path)
    ap.add_argument("--summary", type=Path, default=ROOT / "reports/generalization/summary.json")
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    torch.set_num_threads(1)
    summ = json.loads(args.summary.read_text())
    norm = summ["normaliser_idm_star"]
    splits, _ = load_datasets(EvalConfig(seed=int(summ.get("seed", 0))).seeded())
    tests = {d: PairBatch.from_pairs(splits[d]["test"]) for d in norm}
    rows = []
    for path in args.models:
        t0 = time.perf_counter()
        model = load_model(path)
        drv = contract_driver(model)
        err, coll, clamped, calls = {}, 0, 0, 0
        for d, batch in tests.items():
            drv.clamped, drv.calls = 0, 0
            met, _ = replay(batch, drv)
            err[d] = met.pooled["spacing_rmse"]
            coll += int(met.pooled["collisions"])
            clamped, calls = clamped + drv.clamped, calls + drv.calls
        row = {"model": str(path), "aggregated": aggregate(err, norm), **err,
               "collisions": coll, "clamped_share": clamped / max(calls, 1),
               "seconds": time.perf_counter() - t0}
        rows.append(row)
        print(f"{path}: aggregated {row['aggregated']:.3f} ("
              + ", ".join(f"{d} {e:.3f}" for d, e in err.items())
              + f"), collisions {coll}, clamped {100 * row['clamped_share']:.2f}%", flush=True)
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
