#!/usr/bin/env python3
"""Measure shipped student models against the voted labels: the variant table of docs/trainer.md.

For each model file: WMAPE against the voted labels of the v1 test split (the split the model
was trained with: seed and shares from its card), WMAPE on the uniform coverage set (its own
test split, and all 500 scenarios), on the wide set's test split (scenarios inside the model's
domain), the stability verdict from the card, the free-road speed
(``a(v, s_max, 0) = 0``) and equilibrium gaps at 10/20/30 m/s. Prints a markdown table and
writes it as JSON when ``--json`` is given.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import torch

from kidl_sumo.files import write_json_atomic
from kidl_sumo.model import load_model
from kidl_train.fit import split_scenarios, vote
from kidl_train.losses import wmape
from kidl_train.recorded import default_label_path, load_labels
from kidl_train.stability import find_equilibria

ROOT = Path(__file__).resolve().parents[1]


def _votes(path: Path) -> "object":
    return vote(load_labels(path), 0.1)


def _wmape(model, votes, sids) -> float:
    sel = votes[votes["sid"].isin(sids)]
    pred = model.predict(sel["v"].to_numpy(), sel["s"].to_numpy(), sel["dv"].to_numpy())
    return wmape(torch.from_numpy(pred), torch.from_numpy(sel["vacc"].to_numpy(float)))


def _wmape_in(model, votes, sids) -> float | None:
    """WMAPE on the scenarios inside the model's domain (None if none are)."""
    lo, hi = np.asarray(model.domain.lower), np.asarray(model.domain.upper)
    x = votes[["v", "s", "dv"]].to_numpy(float)
    inside = votes[np.all((x >= lo) & (x <= hi), axis=1)]
    sel = inside[inside["sid"].isin(sids)]
    return _wmape(model, inside, sids) if len(sel) else None


def free_road_speed(model) -> float | None:
    """Speed [m/s] where the free-road acceleration a(v, s_max, 0) crosses zero (None: none)."""
    v = np.linspace(model.domain.v[0], model.domain.v[1], 801)
    a = model.predict(v, np.full_like(v, model.domain.s[1]), np.zeros_like(v))
    idx = np.nonzero((a[:-1] > 0) & (a[1:] <= 0))[0]
    if not len(idx):
        return None
    i = int(idx[0])
    return float(v[i] + (v[i + 1] - v[i]) * a[i] / (a[i] - a[i + 1]))


def measure(path: Path, v1_votes, uni_votes, wide_votes) -> dict:
    model = load_model(path)
    md = model.card.metadata
    cfg = (md.get("training") or {}).get("config") or {}
    seed, shares = int(cfg.get("seed", 0)), cfg.get("split", [0.8, 0.1, 0.1])
    _, _, te = split_scenarios(v1_votes["sid"].to_numpy(), shares, seed)
    _, _, ute = split_scenarios(uni_votes["sid"].to_numpy(), shares, seed)
    _, _, wte = split_scenarios(wide_votes["sid"].to_numpy(), shares, seed)
    st = md.get("stability") or {}
    dtype = getattr(torch, model.card.dtype)
    v_e = torch.tensor([10.0, 20.0, 30.0], dtype=dtype)
    s_e, _ = find_equilibria(model.module, v_e, model.domain.s)
    lab = (md.get("training") or {}).get("labels") or {}
    files = [s["file"] for s in lab.get("sets", [])] or [lab.get("file")] + (
        [lab["extra_labels"]["file"]] if lab.get("extra_labels") else [])
    return {
        "model": path.name, "variant": (md.get("training") or {}).get("variant"),
        "style": md.get("style"), "label_sets": [f for f in files if f],
        "wmape_v1_test": _wmape(model, v1_votes, te),
        "wmape_uniform_test": _wmape(model, uni_votes, ute),
        "wmape_uniform_all": _wmape(model, uni_votes, uni_votes["sid"].unique()),
        "wmape_wide_test": _wmape_in(model, wide_votes, wte),
        "monotonicity_violation_share": st.get("monotonicity_violation_share"),
        "min_string_margin": st.get("min_string_margin"),
        "string_stable_share": st.get("string_stable_share"),
        "local_stable": st.get("local_stable"), "string_stable": st.get("string_stable"),
        "free_road_speed": free_road_speed(model),
        "s_e_10_20_30": [None if not np.isfinite(x) else round(float(x), 1) for x in s_e],
        "size_bytes": path.stat().st_size,
    }


def _sets(files: list[str]) -> str:
    """Short names of label files: llm_labels_wide_v1.jsonl.gz -> wide."""
    names = [f.replace("llm_labels_", "").replace(".jsonl.gz", "").replace("_v1", "")
             for f in files]
    return " + ".join(n if n != "v1" else "v1" for n in names)


def markdown(rows: list[dict]) -> str:
    head = ("| model | variant | WMAPE v1 test | WMAPE uniform test | WMAPE wide test | "
            "mono violations | "
            "min string margin [1/s^2] | string-stable equilibria | free-road speed [m/s] | "
            "s_e at 10/20/30 m/s [m] | verdict |")
    lines = [head, "|" + "---|" * 11]
    for r in rows:
        mm = r["min_string_margin"]
        verdict = ("monotone" if r["monotonicity_violation_share"] == 0 else "non-monotone") + \
            (", string stable" if r["string_stable"] else ", string unstable")
        fr = r["free_road_speed"]
        lines.append(
            f"| {r['model']} | {r['variant']} ({_sets(r['label_sets'])}) | "
            f"{r['wmape_v1_test']:.3f} | {r['wmape_uniform_test']:.3f} | "
            f"{'-' if r['wmape_wide_test'] is None else format(r['wmape_wide_test'], '.3f')} | "
            f"{100 * r['monotonicity_violation_share']:.2f}% | "
            f"{'n/a' if mm is None else f'{mm:+.4f}'} | "
            f"{100 * (r['string_stable_share'] or 0):.0f}% | "
            f"{'none' if fr is None else f'{fr:.1f}'} | "
            f"{' / '.join('-' if x is None else f'{x:g}' for x in r['s_e_10_20_30'])} | "
            f"{verdict} |")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("models", nargs="*", type=Path)
    ap.add_argument("--json", type=Path, default=None)
    args = ap.parse_args()
    models = args.models or [ROOT / "models" / f"{n}.pt" for n in
                             ("kidl-basic", "kidl-random", "kidl-consist", "kidl-mono", "kidl")]
    v1 = _votes(default_label_path("normal"))
    uni = _votes(default_label_path("uniform"))
    wide = _votes(default_label_path("wide"))
    rows = [measure(p, v1, uni, wide) for p in models if p.exists()]
    print(markdown(rows))
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        write_json_atomic(args.json, rows, indent=1)


if __name__ == "__main__":
    main()
