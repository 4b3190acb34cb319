"""A labelling run killed with SIGKILL mid-way and resumed ends with every label exactly once."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

import pytest

from kidl_train.cli_labels import main as labels_main
from kidl_train.fake_teacher import FakeReply, FakeTeacherServer
from kidl_train.recorded import load_labels
from kidl_train.scenarios import ScenarioConfig, sample_scenarios, write_scenarios

pytestmark = pytest.mark.timeout(90)

N_SCEN, N_SAMPLES, CONC = 40, 5, 4


def _ok_keys(cache: Path) -> Counter[str]:
    c: Counter[str] = Counter()
    for ln in cache.read_text().splitlines():
        try:
            rec = json.loads(ln)
        except json.JSONDecodeError:
            continue
        if rec.get("status") == "ok":
            c[rec["key"]] += 1
    return c


def test_sigkill_and_resume(tmp_path: Path) -> None:
    sc = write_scenarios(sample_scenarios(ScenarioConfig(n=N_SCEN, seed=5)), tmp_path / "sc.csv")
    cache = tmp_path / "cache.jsonl"
    with FakeTeacherServer(lambda i, b: FakeReply(delay_s=0.03)) as srv:
        args = ["label", "--scenarios", str(sc), "--base-url", srv.base_url, "--model", "fake",
                "--cache", str(cache), "--samples", str(N_SAMPLES), "--concurrency", str(CONC),
                "--no-progress", "--max-retries", "2"]
        env = dict(os.environ, PYTHONUNBUFFERED="1")
        proc = subprocess.Popen([sys.executable, "-m", "kidl_train.cli_labels", *args],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
        try:
            deadline = time.monotonic() + 60
            while time.monotonic() < deadline and proc.poll() is None:
                if cache.exists() and cache.read_bytes().count(b"\n") >= 30:
                    break
                time.sleep(0.01)
            assert proc.poll() is None, "the run ended before it could be killed"
            os.kill(proc.pid, signal.SIGKILL)
            proc.wait(10)
        finally:
            if proc.poll() is None:
                proc.kill()
                proc.wait()
        assert proc.returncode == -signal.SIGKILL
        done_before = sum(_ok_keys(cache).values())
        assert 30 <= done_before < N_SCEN * N_SAMPLES
        n_req_first = len(srv.requests)
        assert labels_main(args) == 0
        n_req_total = len(srv.requests)
    keys = _ok_keys(cache)
    assert len(keys) == N_SCEN * N_SAMPLES and set(keys.values()) == {1}
    # the kill lost at most the requests in flight
    assert n_req_total - N_SCEN * N_SAMPLES <= CONC
    assert n_req_total - n_req_first == N_SCEN * N_SAMPLES - done_before
    df = load_labels(cache)
    assert len(df) == N_SCEN * N_SAMPLES and df["vacc"].notna().all()
