"""The teacher client against a real HTTP server on 127.0.0.1 that misbehaves on purpose."""
from __future__ import annotations

import json
import logging
import threading
import time
from collections import Counter, defaultdict
from email.utils import formatdate
from pathlib import Path
from typing import Any, Callable

import pandas as pd
import pytest

from kidl_train.fake_teacher import FakeReply, FakeTeacherServer
from kidl_train.label_cache import read_cache
from kidl_train.prompt import prompt_hash
from kidl_train.recorded import load_cache_samples, load_labels, parse_stats
from kidl_train.scenarios import ScenarioConfig, sample_scenarios
from kidl_train.teacher import (TeacherConfig, TeacherError, label_scenarios, parse_retry_after,
                                sample_seed)
from kidl_train.voting import majority_vote, vote_stats

pytestmark = pytest.mark.timeout(60)


def scen(n: int) -> pd.DataFrame:
    return sample_scenarios(ScenarioConfig(n=n, seed=11))


def cfg_for(srv: FakeTeacherServer, **kw: Any) -> TeacherConfig:
    base: dict[str, Any] = dict(base_url=srv.base_url, model="fake-m", samples=3,
                                concurrency=4, max_retries=4, timeout_s=5.0,
                                backoff_base_s=0.01, backoff_max_s=0.05, progress=False,
                                jitter_seed=0, fsync=False)
    base.update(kw)
    return TeacherConfig(**base)


def per_key(script: Callable[[int, dict[str, Any]], FakeReply]
            ) -> Callable[[int, dict[str, Any]], FakeReply]:
    """Behaviour that calls ``script(attempt_of_this_request, body)``."""
    seen: Counter[int] = Counter()
    lock = threading.Lock()

    def behaviour(i: int, body: dict[str, Any]) -> FakeReply:
        with lock:
            attempt = seen[body.get("seed")]
            seen[body.get("seed")] += 1
        return script(attempt, body)
    return behaviour


def keys_once(cache: Path, n: int) -> None:
    """Every one of ``n`` keys is answered exactly once in the raw file (corrupt lines aside)."""
    lines = []
    for ln in cache.read_text().splitlines():
        try:
            lines.append(json.loads(ln))
        except json.JSONDecodeError:
            continue
    ok = Counter(r["key"] for r in lines if r["status"] == "ok")
    assert len(ok) == n and set(ok.values()) == {1}


VARIED = [
    'Headway is short.\n{"vacc": -1.5}',
    "I keep my speed. vacc: 0.0",
    "```json\n{\"vacc\": 0.4}\n```",
    "**{'vacc': 0.3}** Smooth.",
    "Hmm, hard to say.",                       # garbage
    '{"vacc": -9.0}',                          # clipped
    "vacc = 1.2 m/s^2 is my choice",
]


def test_varied_text_parsed_like_recorded(tmp_path: Path) -> None:
    it = iter(range(10**6))
    beh = lambda i, b: FakeReply(content=VARIED[next(it) % len(VARIED)])  # noqa: E731
    with FakeTeacherServer(beh) as srv:
        s = label_scenarios(scen(7), tmp_path / "c.jsonl", cfg_for(srv))
    assert s.n_ok == 21 and s.n_failed == 0
    df = load_labels(tmp_path / "c.jsonl")
    assert list(df.columns) == ["sid", "sample", "style", "v", "s", "dv", "v_leader", "vacc"]
    st = parse_stats(df)
    assert st.n_total == 21 and st.n_unparseable == 3 and st.n_clipped == 3
    assert df["vacc"].dropna().between(-5, 5).all()
    assert df.attrs["teacher"] == "fake-m" and df.attrs["prompt_hash"] == prompt_hash("normal")
    votes = majority_vote(df)
    assert len(votes) == 7
    vote_stats(df, votes)


def test_429_retry_after_is_honoured(tmp_path: Path) -> None:
    beh = per_key(lambda a, b: FakeReply(status=429, headers={"Retry-After": "1"}) if a == 0
                  else FakeReply())
    with FakeTeacherServer(beh) as srv:
        t0 = time.monotonic()
        s = label_scenarios(scen(2), tmp_path / "c.jsonl", cfg_for(srv, samples=1))
        elapsed = time.monotonic() - t0
    assert s.n_ok == 2 and s.n_retries == 2
    assert elapsed >= 1.0  # waited Retry-After, not the 0.01 s backoff
    recs = read_cache(tmp_path / "c.jsonl").records.values()
    assert all(r["attempts"] == 2 for r in recs)


def test_500_drop_garbage_body_then_ok(tmp_path: Path) -> None:
    def script(a: int, body: dict[str, Any]) -> FakeReply:
        return [FakeReply(status=500), FakeReply(drop=True), FakeReply(body=b"<html>oops"),
                FakeReply(status=502), FakeReply()][min(a, 4)]
    with FakeTeacherServer(per_key(script)) as srv:
        s = label_scenarios(scen(3), tmp_path / "c.jsonl", cfg_for(srv, max_retries=4))
    assert s.n_ok == 9 and s.n_failed == 0 and s.n_retries == 36
    keys_once(tmp_path / "c.jsonl", 9)


def test_slow_reply_times_out_and_is_retried(tmp_path: Path) -> None:
    beh = per_key(lambda a, b: FakeReply(delay_s=3.0) if a == 0 else FakeReply())
    with FakeTeacherServer(beh) as srv:
        t0 = time.monotonic()
        s = label_scenarios(scen(2), tmp_path / "c.jsonl",
                            cfg_for(srv, samples=2, timeout_s=0.3))
        assert time.monotonic() - t0 < 2.5
    assert s.n_ok == 4 and s.n_retries == 4


def test_max_retries_records_failure_and_rerun_retries(tmp_path: Path) -> None:
    cache = tmp_path / "c.jsonl"
    with FakeTeacherServer(lambda i, b: FakeReply(status=503)) as srv:
        s = label_scenarios(scen(2), cache, cfg_for(srv, max_retries=2,
                                                    abort_after_failures=0))
    assert s.n_ok == 0 and s.n_failed == 6 and s.errors == {"HTTP 503": 6}
    recs = list(read_cache(cache).records.values())
    assert all(r["status"] == "failed" and r["attempts"] == 3 and r["content"] is None
               for r in recs)
    df = load_cache_samples(cache)
    assert parse_stats(df).n_missing == 6 and df["vacc"].isna().all()
    with FakeTeacherServer() as srv:
        s2 = label_scenarios(scen(2), cache, cfg_for(srv))
    assert s2.n_ok == 6 and s2.n_skipped == 0
    keys_once(cache, 6)
    assert load_cache_samples(cache)["vacc"].notna().all()


def test_abort_after_consecutive_failures(tmp_path: Path) -> None:
    with FakeTeacherServer(lambda i, b: FakeReply(status=404)) as srv:
        with pytest.raises(TeacherError, match="in a row failed"):
            label_scenarios(scen(20), tmp_path / "c.jsonl",
                            cfg_for(srv, concurrency=2, abort_after_failures=5))
        assert len(srv.requests) < 20  # 404 is not retried and the run stopped early


def test_401_stops_the_run(tmp_path: Path) -> None:
    with FakeTeacherServer(lambda i, b: FakeReply(status=401)) as srv:
        with pytest.raises(TeacherError, match="401"):
            label_scenarios(scen(3), tmp_path / "c.jsonl", cfg_for(srv))


def test_api_key_sent_never_stored_or_logged(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                             caplog: pytest.LogCaptureFixture) -> None:
    secret = "sk-test-SECRET-0123456789"
    monkeypatch.setenv("KIDL_TEST_KEY", secret)
    caplog.set_level(logging.DEBUG)
    beh = per_key(lambda a, b: FakeReply(status=500) if a == 0 else FakeReply())
    with FakeTeacherServer(beh) as srv:
        label_scenarios(scen(2), tmp_path / "c.jsonl",
                        cfg_for(srv, api_key_env="KIDL_TEST_KEY", samples=1))
        assert all(h.get("authorization") == f"Bearer {secret}" for h in srv.headers_seen)
    assert secret not in (tmp_path / "c.jsonl").read_text()
    assert secret not in caplog.text
    assert "KIDL_TEST_KEY" not in (tmp_path / "c.jsonl").read_text()
    monkeypatch.delenv("KIDL_TEST_KEY")
    with pytest.raises(TeacherError, match="KIDL_TEST_KEY is not set"):
        label_scenarios(scen(1), tmp_path / "d.jsonl",
                        TeacherConfig(base_url="http://127.0.0.1:9/v1", model="m",
                                      api_key_env="KIDL_TEST_KEY", progress=False))


def test_distinct_seeds_usage_and_cost(tmp_path: Path) -> None:
    with FakeTeacherServer() as srv:
        s = label_scenarios(scen(4), tmp_path / "c.jsonl",
                            cfg_for(srv, samples=5, price_prompt_per_m=1.0,
                                    price_completion_per_m=2.0, temperature=0.9))
        bodies = srv.requests
    seeds = [b["seed"] for b in bodies]
    assert len(set(seeds)) == 20
    assert {(b["seed"]) for b in bodies} == {sample_seed(sid, k) for sid in range(4)
                                            for k in range(5)}
    assert all(b["temperature"] == 0.9 and b["model"] == "fake-m" for b in bodies)
    assert all(b["messages"][0]["role"] == "system" for b in bodies)
    assert s.usage.prompt_tokens == 20 * 250 and s.usage.completion_tokens == 20 * 60
    assert s.cost == pytest.approx((5000 * 1.0 + 1200 * 2.0) / 1e6)


def test_resume_skips_done_and_tolerates_truncated_line(tmp_path: Path) -> None:
    cache = tmp_path / "c.jsonl"
    with FakeTeacherServer() as srv:
        label_scenarios(scen(3), cache, cfg_for(srv))
        with open(cache, "a") as fh:            # a crash mid-write
            fh.write('{"key": "fake-m|x|99|0", "mod')
        st0 = read_cache(cache)
        assert st0.report.truncated_last_line and len(st0.records) == 9
        n_before = len(srv.requests)
        s = label_scenarios(scen(5), cache, cfg_for(srv))
        assert len(srv.requests) - n_before == 6  # only the two new scenarios x 3 samples
    assert s.n_skipped == 9 and s.n_ok == 6
    state = read_cache(cache)
    assert state.report.n_corrupt == 1 and not state.report.truncated_last_line
    keys_once(cache, 15)
    assert len(load_cache_samples(cache)) == 15


def test_styles_never_mix_in_cache(tmp_path: Path) -> None:
    cache = tmp_path / "c.jsonl"
    with FakeTeacherServer() as srv:
        label_scenarios(scen(2), cache, cfg_for(srv, samples=2, style="normal"))
        s = label_scenarios(scen(2), cache, cfg_for(srv, samples=2, style="aggressive"))
        systems = {b["messages"][0]["content"] for b in srv.requests}
    assert s.n_skipped == 0 and s.n_ok == 4  # the normal answers are not reused
    assert len(systems) == 2
    recs = list(read_cache(cache).records.values())
    assert len(recs) == 8
    by_style = defaultdict(set)
    for r in recs:
        by_style[r["style"]].add(r["prompt_hash"])
    assert by_style == {"normal": {prompt_hash("normal")},
                        "aggressive": {prompt_hash("aggressive")}}
    with pytest.raises(ValueError, match="mixes"):
        load_cache_samples(cache)
    agg = load_cache_samples(cache, prompt_hash=prompt_hash("aggressive"))
    assert set(agg["style"]) == {"aggressive"} and len(agg) == 4


def test_parse_retry_after() -> None:
    assert parse_retry_after("2") == 2.0
    assert parse_retry_after("0.5") == 0.5
    assert parse_retry_after("-3") == 0.0
    assert parse_retry_after(None) is None and parse_retry_after("soon") is None
    now = time.time()
    assert parse_retry_after(formatdate(now + 30, usegmt=True), now=now) == \
        pytest.approx(30, abs=1.5)


def test_config_validation() -> None:
    with pytest.raises(ValueError, match="http"):
        TeacherConfig(base_url="api.example.com", model="m")
    with pytest.raises(ValueError, match="concurrency"):
        TeacherConfig(base_url="http://x", model="m", concurrency=0)


def test_one_writer_per_cache(tmp_path: Path) -> None:
    from kidl_train.label_cache import CacheWriter

    with CacheWriter(tmp_path / "c.jsonl") as w:
        w.append({"key": "a"})
        with pytest.raises(ValueError, match="in use"):
            CacheWriter(tmp_path / "c.jsonl")
    with CacheWriter(tmp_path / "c.jsonl") as w2:  # free again after close
        w2.append({"key": "b"})
    assert (tmp_path / "c.jsonl").read_text().count("\n") == 2


def test_dead_endpoint_fails_fast(tmp_path: Path) -> None:
    """Nothing listens on the port: the run stops at the first refused connection (it waited
    through every backoff, about 124 s, before), with a message naming the URL."""
    import socket

    with socket.socket() as s:  # a free port, closed again: connections are refused
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    cfg = TeacherConfig(base_url=f"http://127.0.0.1:{port}/v1", model="m", samples=2,
                        concurrency=2, progress=False, fsync=False)
    t0 = time.monotonic()
    with pytest.raises(TeacherError, match=f"127.0.0.1:{port}.*cannot connect"):
        label_scenarios(scen(5), tmp_path / "c.jsonl", cfg)
    assert time.monotonic() - t0 < 5.0
