#!/usr/bin/env python3
"""Benchmark: the full KIDL fit (variant kidl, the shipped config and its label sets), target
< 60 s on one thread.

Times label loading + voting and the fit (warm-up, C_mon, C_str, early stopping, final
stability report) separately and prints them with the resulting WMAPE and stability verdict.
``--compare CONFIG`` also times a second config in the same process and prints the ratio (so a
loaded machine still gives a comparable number). Nothing is written unless ``--out`` is given.
"""
from __future__ import annotations

import argparse
import logging
import time
from pathlib import Path

from kidl_train.fit import (export_model, fit_sets, load_config, load_samples,
                            resolve_label_file)
from kidl_train.paths import repo_root
from kidl_train.recorded import default_label_path

TARGET_S = 60.0
"""Target wall time of the fit [s]."""
DEFAULT_CONFIG = repo_root() / "configs" / "kidl.toml"


def timed_fit(config: Path | None, labels: Path | None, threads: int) -> tuple[float, float, object]:
    """(load seconds, fit seconds, FitResult) of one kidl fit."""
    cfg = load_config(config, variant="kidl")
    cfg.train.threads = threads
    t0 = time.perf_counter()
    if labels is not None:
        sets = [(labels.name, 1.0, load_samples(labels))]
    elif cfg.labels:
        sets = [(Path(ls.file).name, ls.weight, load_samples(resolve_label_file(ls.file)))
                for ls in cfg.labels]
    else:
        p = default_label_path("normal")
        sets = [(p.name, 1.0, load_samples(p))]
    t_load = time.perf_counter() - t0
    t1 = time.perf_counter()
    res = fit_sets(sets, cfg)
    t_fit = time.perf_counter() - t1
    names = " + ".join(n for n, _, _ in sets)
    m, st = res.metrics, res.stability
    print(f"{config}: labels {names} loaded in {t_load:.2f} s; fit {t_fit:.1f} s wall "
          f"({m['steps']} steps, best {m['best_step']}, {threads} threads), test WMAPE "
          f"{m['test_wmape']:.3f}, min string margin {st['min_string_margin']}; "
          f"{m['verdict']}", flush=True)
    return t_load, t_fit, res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--labels", type=Path, default=None,
                    help="one label set instead of the config's labels")
    ap.add_argument("--config", type=Path, default=DEFAULT_CONFIG, help="FitConfig TOML")
    ap.add_argument("--compare", type=Path, default=None,
                    help="also time this config in the same process and print the ratio")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--out", type=Path, default=None, help="also export the model here")
    args = ap.parse_args()
    logging.basicConfig(level=logging.WARNING)
    _, t_fit, res = timed_fit(args.config, args.labels, args.threads)
    print(f"kidl fit: {t_fit:.1f} s -> {'PASS' if t_fit < TARGET_S else 'FAIL'} "
          f"(target < {TARGET_S:.0f} s)")
    if args.compare:
        _, t_cmp, _ = timed_fit(args.compare, args.labels, args.threads)
        print(f"ratio {args.config.name} / {args.compare.name}: {t_fit / t_cmp:.2f}x")
    if args.out:
        export_model(res, args.out, name=args.out.stem, teacher="benchmark", style="normal",
                     prompt_hash=None, label_set_hash=None)
        print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
