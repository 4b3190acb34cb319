#!/usr/bin/env python3
"""The inputs SUMO feeds a model in one run, over the label coverage of its card (a picture
until the runtime records it itself): runs a scenario with ``--model`` for every KIDL vType,
collects every model input row ``[v, s, dv]`` before clamping
(:class:`kidl_sumo.coverage.InputHistogram`) and writes ``model_inputs.png`` and
``model_inputs.json`` (share outside the label coverage) into ``--out``.

Usage: python tools/coverage_picture.py SUMOCFG --model models/kidl.pt --end 240 --out DIR
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import kidl_sumo.controller as controller
from kidl_sumo.coverage import DEFAULT_BINS, Coverage, InputHistogram
from kidl_sumo.model import load_model
from kidl_sumo.runner import RunConfig, run_scenario


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sumocfg", type=Path)
    ap.add_argument("--model", type=Path, required=True)
    ap.add_argument("--end", type=float, default=240.0)
    ap.add_argument("--failsafe", default="none")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    cov = Coverage.from_metadata(load_model(args.model).card.metadata)
    hist = InputHistogram(cov.bins if cov else DEFAULT_BINS)
    inner = controller.model_inputs
    free = {"rows": 0, "uncovered": 0}  # free-road rows (no leader: s = domain top, dv = 0)

    def recording(model, v, gap, v_leader):  # noqa: ANN001, ANN202 (same signature)
        x = inner(model, v, gap, v_leader)
        hist.add(x)
        is_free = (x[:, 1] == model.domain.s[1]) & (x[:, 2] == 0.0)
        free["rows"] += int(is_free.sum())
        if cov is not None and is_free.any():
            free["uncovered"] += int((~cov.covered(x[is_free])).sum())
        return x

    controller.model_inputs = recording
    args.out.mkdir(parents=True, exist_ok=True)
    summary = run_scenario(RunConfig(sumocfg=args.sumocfg, out=args.out / "run",
                                     model=args.model, end=args.end, failsafe=args.failsafe,
                                     write_fcd=False, plots=False))
    png = hist.plot(args.out / "model_inputs.png", cov,
                    title=f"{args.model.name} on {args.sumocfg.name}, {args.end:g} s")
    info = {"model": str(args.model), "scenario": str(args.sumocfg), "end": args.end,
            "failsafe": args.failsafe, "collisions": summary.get("collisions"),
            "clamped_inputs": summary.get("clamped_inputs"), "free_road_rows": free["rows"],
            "free_road_rows_outside_coverage": free["uncovered"], **hist.summary(cov)}
    (args.out / "model_inputs.json").write_text(json.dumps(info, indent=1, allow_nan=False))
    print(f"{hist.n:,} model inputs, {100 * (hist.share_outside(cov) or 0):.2f}% outside the "
          f"label coverage; wrote {png}")


if __name__ == "__main__":
    main()
