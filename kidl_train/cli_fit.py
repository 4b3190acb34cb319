"""``kidl-train fit | stability | sweep-theta``: distil the student, check and tune its stability.

Also runnable alone as ``python -m kidl_train.cli_fit`` (same subcommands).
"""
from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path
from typing import Any

from kidl_sumo.files import write_json_atomic
from kidl_train.cli import UserError

log = logging.getLogger(__name__)


def _config(args: argparse.Namespace, **overrides: Any) -> Any:
    from kidl_train.fit import load_config

    try:
        return load_config(args.config, seed=args.seed, **overrides)
    except (TypeError, ValueError) as exc:
        raise UserError(f"bad fit config: {exc}") from exc


def label_sets(args: argparse.Namespace) -> list[Any]:
    """``--labels`` (repeatable) with ``--weight`` (one per --labels, or none), plus the older
    ``--extra-labels``; empty: the config's ``labels``."""
    from kidl_train.fit import LabelSet

    files = list(args.labels or [])
    weights = list(getattr(args, "weight", None) or [])
    if weights and len(weights) != len(files):
        raise UserError(f"--weight given {len(weights)} times for {len(files)} --labels; give "
                        "one weight per label set or none")
    try:
        sets = [LabelSet(file=f, weight=w) for f, w in
                zip(files, weights or [1.0] * len(files))]
    except ValueError as exc:
        raise UserError(str(exc)) from exc
    if args.extra_labels:
        sets.append(LabelSet(file=args.extra_labels))
    return sets


def cmd_fit(args: argparse.Namespace) -> int:
    """Fit one variant and export the model file."""
    from kidl_train.fit import fit_files, resolve_label_file

    cfg = _config(args, variant=args.variant)
    if args.threads is not None:
        cfg.train.threads = args.threads
    if args.domain_check is not None:
        cfg.domain_check = args.domain_check
    sets = label_sets(args) or list(cfg.labels)
    if not sets:
        raise UserError("no label set: give --labels FILE (repeatable) or labels = [...] in "
                        "the --config TOML")
    for ls in sets:
        if not resolve_label_file(ls.file).is_file():
            raise UserError(f"label file {ls.file} not found")
    try:
        res = fit_files(sets, cfg, args.out, style=args.style, progress=not args.no_progress,
                        name=args.name)
    except ValueError as exc:
        raise UserError(str(exc)) from exc
    if args.pt2:  # the same model and card as a torch.export archive beside it
        from kidl_sumo.model import read_card, save_model

        pt2 = Path(args.out).with_suffix(".pt2")
        save_model(res.model, pt2, read_card(args.out).metadata)
        print(f"wrote {pt2} (torch.export, same card)")
    m, st = res.metrics, res.stability
    for s in m.get("sets", []):
        sc = s["scenarios"]
        drop = s.get("dropped_outside_domain", 0)
        print(f"label set {s['name']} (weight {s['weight']:g}): {sc['train']} train / "
              f"{sc['val']} val / {sc['test']} test scenarios, {s['train_rows']} training rows"
              + (f", {drop} scenarios outside the domain dropped" if drop else "")
              + f"; test WMAPE {s.get('test_wmape', float('nan')):.3f}")
    mm = st.get("min_string_margin")
    print(f"wrote {args.out}: variant {cfg.variant}, test WMAPE {m.get('test_wmape', float('nan')):.3f}"
          f" (vs voted labels, {m.get('test', 0)} scenarios), monotonicity violations "
          f"{100 * st['monotonicity_violation_share']:.2f}% of {st['monotonicity_grid_points']} "
          f"grid points, min string margin "
          f"{'n/a' if mm is None else f'{mm:+.4f}'} 1/s^2; {m['verdict']}; "
          f"{m['train_seconds']:.1f} s")
    return 0


def cmd_stability(args: argparse.Namespace) -> int:
    """Stability report and PNGs of a model file."""
    from kidl_sumo.model import load_model
    from kidl_train.stability import StabilityConfig, stability_report, verdict
    from kidl_train.stability_plots import plot_stability

    model = load_model(args.model)
    cfg = StabilityConfig(n_v=args.n_v, n_mono=args.n_mono)
    rep = stability_report(model.module, model.domain, cfg)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    name = Path(args.model).stem
    write_json_atomic(out / f"{name}_stability.json", rep, indent=1)
    pngs = plot_stability(rep, out, name)
    mm = rep.get("min_string_margin")
    print(f"{args.model}: {verdict(rep)}; monotonicity violations "
          f"{100 * rep['monotonicity_violation_share']:.3f}% of {rep['monotonicity_grid_points']}; "
          f"{len(rep['equilibria'])} equilibria, min string margin "
          f"{'n/a' if mm is None else f'{mm:+.4f}'} 1/s^2 at v_e = {rep.get('v_min_string_margin')}"
          f" m/s")
    print("wrote " + ", ".join(str(p) for p in [out / f"{name}_stability.json", *pngs]))
    return 0


def _parse_thetas(text: str) -> list[float]:
    try:
        vals = [float(t) for t in text.split(",") if t.strip()]
    except ValueError as exc:
        raise UserError(f"--thetas needs comma-separated numbers: {exc}") from exc
    if not vals or min(vals) < 0:
        raise UserError("--thetas needs at least one weight >= 0")
    return sorted(vals)


def cmd_sweep_theta(args: argparse.Namespace) -> int:
    """Fit the kidl variant for each theta_str; error and min string margin per weight."""
    from kidl_train.fit import load_samples
    from kidl_train.stability_plots import plot_theta_sweep

    thetas = _parse_thetas(args.thetas)
    from kidl_train.fit import fit_sets, resolve_label_file
    sets_cfg = label_sets(args)
    sets = [(Path(ls.file).name, ls.weight, load_samples(resolve_label_file(ls.file), args.style))
            for ls in sets_cfg]
    rows = []
    for th in thetas:
        cfg = _config(args, variant="kidl")
        cfg.loss.theta_str = th
        if args.threads is not None:
            cfg.train.threads = args.threads
        res = fit_sets(sets, cfg, progress=not args.no_progress)
        st = res.stability
        rows.append({"theta_str": th, "test_wmape": res.metrics.get("test_wmape"),
                     "test_mse": res.metrics.get("test_mse"),
                     "min_string_margin": st.get("min_string_margin"),
                     "string_stable": bool(st.get("string_stable")),
                     "string_stable_share": st.get("string_stable_share"),
                     "monotonicity_violation_share": st["monotonicity_violation_share"],
                     "train_seconds": res.metrics.get("train_seconds")})
        r = rows[-1]
        mm = r["min_string_margin"]
        print(f"theta_str {th:g}: test WMAPE {r['test_wmape']:.3f}, min string margin "
              f"{'n/a' if mm is None else f'{mm:+.4f}'}, string stable {r['string_stable']}, "
              f"monotonicity violations {100 * r['monotonicity_violation_share']:.2f}%",
              flush=True)
    stable = [r["theta_str"] for r in rows if r["string_stable"]
              and r["monotonicity_violation_share"] == 0.0]
    chosen = min(stable) if stable else None
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    seed = _config(args, variant="kidl").seed
    summary = {"labels": [{"file": Path(ls.file).name, "weight": ls.weight} for ls in sets_cfg],
               "seed": seed, "config": args.config, "rows": rows, "chosen_theta_str": chosen,
               "rule": "smallest theta_str whose model is string stable at every equilibrium "
                       "and monotone on the grid"}
    write_json_atomic(out / "theta_sweep.json", summary, indent=1)
    png = plot_theta_sweep([r["theta_str"] for r in rows], [r["test_wmape"] for r in rows],
                           [r["min_string_margin"] for r in rows], out / "theta_sweep.png",
                           chosen)
    print(f"chosen theta_str: {chosen if chosen is not None else 'none (no weight was stable)'}"
          f"; wrote {out / 'theta_sweep.json'}, {png}")
    return 0


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--config", default=None, help="TOML file with FitConfig fields")
    p.add_argument("--seed", type=int, default=None, help="split/initialisation seed (default 0)")
    p.add_argument("--style", default=None, help="keep only samples of this driver style")
    p.add_argument("--extra-labels", default=None,
                   help="one more label set (older form of a second --labels)")
    p.add_argument("--weight", type=float, action="append", default=None,
                   help="per-sample weight of the matching --labels set (repeat, in order)")
    p.add_argument("--domain-check", choices=("refuse", "drop"), default=None,
                   help="labels outside the fit domain: refuse the set (default) or drop them")
    p.add_argument("--threads", type=int, default=None, help="torch threads (default 1)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def register(subparsers: Any) -> None:
    """Add ``fit``, ``stability`` and ``sweep-theta`` to the ``kidl-train`` parser."""
    from kidl_train.fit import VARIANTS

    p = subparsers.add_parser("fit", help="distil a student variant from LLM labels")
    p.add_argument("--variant", choices=VARIANTS, default="kidl")
    p.add_argument("--labels", action="append", default=None,
                   help="recorded label set or label cache (.jsonl[.gz]); repeat for several "
                        "sets (default: labels = [...] of --config)")
    p.add_argument("--out", required=True, help="model file to write (.pt)")
    p.add_argument("--name", default=None, help="model name in the card (default: file stem)")
    p.add_argument("--pt2", action="store_true",
                   help="also write the model as a torch.export archive (<out stem>.pt2); an "
                        "--out ending in .pt2 writes only that format")
    _common(p)
    p.set_defaults(func=cmd_fit)

    p = subparsers.add_parser("stability", help="stability report + PNGs of a model file")
    p.add_argument("model", help="model file (.pt)")
    p.add_argument("--out", required=True, help="directory for the JSON report and PNGs")
    p.add_argument("--n-v", type=int, default=81, help="equilibrium speeds checked")
    p.add_argument("--n-mono", type=int, default=41, help="monotonicity grid points per axis")
    p.set_defaults(func=cmd_stability)

    p = subparsers.add_parser("sweep-theta", help="error and string margin against theta_str")
    p.add_argument("--labels", action="append", required=True, help="label set (repeatable)")
    p.add_argument("--thetas", default="0,0.1,0.3,0.6,0.9,1.5,3",
                   help="comma-separated theta_str values")
    p.add_argument("--out", default="reports/theta_sweep", help="directory for JSON and PNG")
    _common(p)
    p.set_defaults(func=cmd_sweep_theta)


def main(argv: list[str] | None = None) -> int:
    """Entry point for ``python -m kidl_train.cli_fit``."""
    from kidl_train.cli import main as cli_main

    return cli_main(argv)


if __name__ == "__main__":
    sys.exit(main())
