"""Requests per second of the teacher client against a local server that answers at once.

The server (:mod:`kidl_train.fake_teacher`) runs in its own process on 127.0.0.1, so client and
server do not share a GIL. Every answer goes through the real path: request, JSON decode, cache
append + flush (+ fsync per interval). Target: >= 200 requests/s.

    python benchmarks/bench_teacher_client.py [--requests 2000] [--concurrency 8 16]
"""
from __future__ import annotations

import argparse
import asyncio
import logging
import subprocess
import sys
import tempfile
from pathlib import Path

from kidl_train.scenarios import ScenarioConfig, sample_scenarios
from kidl_train.teacher import Teacher, TeacherConfig

TARGET_RPS = 200.0
"""Requests per second the client should reach against an instant local server."""


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--requests", type=int, default=2000, help="requests per measurement")
    ap.add_argument("--concurrency", type=int, nargs="+", default=[8, 16])
    ap.add_argument("--fsync-every", action="store_true", help="also measure fsync per answer")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.WARNING)
    n_scen = max(1, args.requests // 5)
    scen = sample_scenarios(ScenarioConfig(n=n_scen, seed=1))
    srv = subprocess.Popen([sys.executable, "-m", "kidl_train.fake_teacher", "--port", "0"],
                           stdout=subprocess.PIPE, text=True)
    try:
        assert srv.stdout is not None
        url = srv.stdout.readline().strip()
        runs = [(c, 0.25) for c in args.concurrency]
        if args.fsync_every:
            runs.append((args.concurrency[0], 0.0))
        best = 0.0
        for conc, interval in runs:
            with tempfile.TemporaryDirectory() as d:
                cfg = TeacherConfig(base_url=url, model="bench", samples=5, concurrency=conc,
                                    progress=False, fsync_interval_s=interval)
                s = asyncio.run(Teacher(cfg).run(scen, Path(d) / "cache.jsonl"))
            rps = s.requests_per_s
            best = max(best, rps)
            print(f"concurrency {conc:3d}, fsync every {interval:g} s: {s.n_ok} requests in "
                  f"{s.elapsed_s:.2f} s = {rps:.0f} req/s")
        verdict = "meets" if best >= TARGET_RPS else "BELOW"
        print(f"best {best:.0f} req/s ({verdict} the {TARGET_RPS:.0f} req/s target)")
    finally:
        srv.terminate()
        srv.wait(10)
    return 0


if __name__ == "__main__":
    sys.exit(main())
