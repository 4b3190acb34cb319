#!/usr/bin/env python3
"""Benchmark: a full KIDL fit (variant kidl) on the shared label set, target < 60 s on 2 cores.

Times label loading + voting and the fit (warm-up, C_mon, C_str, early stopping, final
stability report) separately and prints them with the resulting WMAPE and stability verdict.
Nothing is written unless ``--out`` is given.
"""
from __future__ import annotations

import argparse
import logging
import time
from pathlib import Path

from kidl_train.fit import export_model, fit_samples, load_config, load_samples
from kidl_train.recorded import default_label_path

TARGET_S = 60.0
"""Target wall time of the fit [s]."""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--labels", type=Path, default=None,
                    help="label set (default: the shared llm_labels_v1.jsonl.gz)")
    ap.add_argument("--config", type=Path, default=None, help="FitConfig TOML")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--out", type=Path, default=None, help="also export the model here")
    args = ap.parse_args()
    logging.basicConfig(level=logging.WARNING)
    labels = args.labels or default_label_path("normal")

    t0 = time.perf_counter()
    samples = load_samples(labels)
    t_load = time.perf_counter() - t0
    cfg = load_config(args.config, variant="kidl")
    cfg.train.threads = args.threads
    t1 = time.perf_counter()
    res = fit_samples(samples, cfg)
    t_fit = time.perf_counter() - t1
    m, st = res.metrics, res.stability
    print(f"labels: {labels.name} ({len(samples)} samples) loaded in {t_load:.2f} s")
    print(f"kidl fit: {t_fit:.1f} s wall ({m['steps']} steps, best {m['best_step']}, "
          f"{args.threads} threads) -> {'PASS' if t_fit < TARGET_S else 'FAIL'} "
          f"(target < {TARGET_S:.0f} s)")
    print(f"test WMAPE {m['test_wmape']:.3f}; monotonicity violations "
          f"{100 * st['monotonicity_violation_share']:.3f}%; min string margin "
          f"{st['min_string_margin']}; {m['verdict']}")
    if args.out:
        export_model(res, args.out, name=args.out.stem, teacher=f"recorded: {labels.name}",
                     style="normal", prompt_hash=samples.attrs.get("prompt_hash"),
                     label_set_hash=None)
        print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
