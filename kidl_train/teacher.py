"""Async client for any OpenAI-compatible chat endpoint, acting as the KIDL teacher.

``POST {base_url}/chat/completions`` once per (scenario, sample), with bounded concurrency
(``concurrency`` workers, each with its own keep-alive connection, under one semaphore). Retries with exponential
backoff and jitter on 429 (honouring ``Retry-After``), 408, 5xx, malformed 200 bodies,
timeouts and dropped connections; after ``max_retries`` retries the request is recorded as
failed and the run goes on. 401/403 stop the run (every request would fail the same way).

Every answer is appended to the JSONL cache (:mod:`kidl_train.label_cache`) the moment it
arrives; a rerun skips keys already answered (and retries failed ones unless told not to).
Each sample gets its own ``seed`` (:func:`sample_seed`), so the samples of a scenario differ.
The API key is read from the environment variable the user names and is only ever sent in the
``Authorization`` header: never stored, logged or put into an error message.
"""
from __future__ import annotations

import asyncio
import contextlib
import email.utils
import hashlib
import logging
import math
import os
import random
import ssl
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import httpx
import pandas as pd
from tqdm import tqdm

from kidl_train.label_cache import (STATUS_FAILED, STATUS_OK, CacheWriter, cache_key,
                                    read_cache)
from kidl_train.prompt import PROMPT_VERSION, Prompt, get_prompt

log = logging.getLogger(__name__)

RETRY_STATUS = frozenset({408, 409, 425, 429, 500, 502, 503, 504, 520, 522, 524, 529})
"""HTTP statuses retried with backoff (others >= 500 are retried too)."""
FATAL_STATUS = frozenset({401, 403})
"""HTTP statuses that stop the whole run."""


class TeacherError(RuntimeError):
    """The run cannot go on (bad credentials, missing API key)."""


@dataclass
class TeacherConfig:
    """Settings of a labelling run."""

    base_url: str
    """Endpoint root, e.g. ``https://api.deepseek.com/v1``; ``/chat/completions`` is added."""
    model: str
    api_key_env: str | None = None
    """Name of the environment variable holding the API key (None: send no key)."""
    samples: int = 5
    """Independent answers per scenario."""
    temperature: float = 0.7
    concurrency: int = 8
    """Requests in flight at most."""
    max_retries: int = 6
    """Retries per request after the first try; then it is recorded as failed."""
    timeout_s: float = 120.0
    """Per-request timeout (connect, read, write, pool) [s]."""
    backoff_base_s: float = 0.5
    """First retry waits about this long; doubles per retry [s]."""
    backoff_max_s: float = 30.0
    """Cap on one backoff wait [s]."""
    retry_after_max_s: float = 300.0
    """Cap on an honoured Retry-After [s]."""
    max_tokens: int | None = None
    style: str = "normal"
    send_seed: bool = True
    """Send the per-sample ``seed`` (some servers reject unknown fields)."""
    retry_failed: bool = True
    """On a rerun, retry keys whose earlier request failed."""
    price_prompt_per_m: float | None = None
    """Price per 1M prompt (input) tokens, for the cost estimate (any currency)."""
    price_completion_per_m: float | None = None
    """Price per 1M completion (output) tokens."""
    fsync: bool = True
    """fsync the cache (every answer is flushed at once anyway, which survives kill -9)."""
    fsync_interval_s: float = 0.25
    """At most one fsync per interval [s]; 0 = after every answer."""
    progress: bool = True
    abort_after_failures: int = 20
    """Stop the run (TeacherError) after this many failed requests in a row, e.g. a wrong URL
    or a down endpoint (0: never); the failures stay recorded and are retried on a rerun."""
    jitter_seed: int | None = None
    """Seed of the backoff jitter (None: from the OS)."""
    extra_body: dict[str, Any] = field(default_factory=dict)
    """Extra fields merged into each request body (e.g. ``{"top_p": 0.95}``)."""

    def __post_init__(self) -> None:
        if not self.base_url.startswith(("http://", "https://")):
            raise ValueError(f"base URL must start with http:// or https://, got {self.base_url!r}")
        if self.samples < 1:
            raise ValueError(f"samples must be >= 1, got {self.samples}")
        if self.concurrency < 1:
            raise ValueError(f"concurrency must be >= 1, got {self.concurrency}")
        if self.max_retries < 0:
            raise ValueError(f"max retries must be >= 0, got {self.max_retries}")
        if not self.timeout_s > 0:
            raise ValueError(f"timeout must be > 0 s, got {self.timeout_s}")
        if not (0.0 <= self.temperature <= 2.0):
            raise ValueError(f"temperature must be in [0, 2], got {self.temperature}")

    @property
    def url(self) -> str:
        return self.base_url.rstrip("/") + "/chat/completions"

    def safe_dict(self) -> dict[str, Any]:
        """The settings as a dict (holds the env var's name, never the key)."""
        return asdict(self)


@dataclass
class Usage:
    """Token totals and the cost estimate."""

    prompt_tokens: int = 0
    completion_tokens: int = 0

    def add(self, usage: dict[str, Any] | None) -> None:
        if isinstance(usage, dict):
            self.prompt_tokens += int(usage.get("prompt_tokens") or 0)
            self.completion_tokens += int(usage.get("completion_tokens") or 0)

    def cost(self, price_prompt_per_m: float | None,
             price_completion_per_m: float | None) -> float | None:
        """Estimated cost from prices per 1M tokens; None if no price was given."""
        if price_prompt_per_m is None and price_completion_per_m is None:
            return None
        return (self.prompt_tokens * (price_prompt_per_m or 0.0)
                + self.completion_tokens * (price_completion_per_m or 0.0)) / 1e6


@dataclass
class LabelRunSummary:
    """What a labelling run did."""

    n_keys: int = 0
    """(scenario, sample) pairs asked for."""
    n_skipped: int = 0
    """Already in the cache before this run."""
    n_ok: int = 0
    n_failed: int = 0
    n_retries: int = 0
    errors: dict[str, int] = field(default_factory=dict)
    """Failure causes of the requests recorded as failed."""
    usage: Usage = field(default_factory=Usage)
    """Tokens of this run."""
    cost: float | None = None
    elapsed_s: float = 0.0
    prompt_hash: str = ""
    model: str = ""

    @property
    def requests_per_s(self) -> float:
        done = self.n_ok + self.n_failed
        return done / self.elapsed_s if self.elapsed_s > 0 else float("nan")

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["requests_per_s"] = self.requests_per_s
        return d


def sample_seed(sid: int, sample: int) -> int:
    """Distinct, reproducible request seed of one (scenario, sample): 31-bit, from sha256."""
    digest = hashlib.sha256(f"kidl-seed|{int(sid)}|{int(sample)}".encode()).digest()
    return int.from_bytes(digest[:4], "big") & 0x7FFFFFFF


def resolve_api_key(env_name: str | None) -> str | None:
    """The API key from the environment variable ``env_name`` (None: no key)."""
    if env_name is None or env_name == "":
        return None
    key = os.environ.get(env_name)
    if not key:
        raise TeacherError(f"environment variable {env_name} is not set (it should hold the "
                           "API key); export it or leave out --api-key-env")
    return key


def parse_retry_after(value: str | None, now: float | None = None) -> float | None:
    """Seconds to wait from a Retry-After header (delta seconds or HTTP date); None if bad."""
    if not value:
        return None
    value = value.strip()
    try:
        sec = float(value)
    except ValueError:
        try:
            when = email.utils.parsedate_to_datetime(value)
        except (TypeError, ValueError):
            return None
        if when is None:
            return None
        sec = when.timestamp() - (time.time() if now is None else now)
    if not math.isfinite(sec):
        return None
    return max(0.0, sec)


@dataclass
class _Item:
    sid: int
    sample: int
    v: float
    s: float
    dv: float
    v_leader: float


class _Retry(Exception):
    def __init__(self, reason: str, wait_s: float | None = None) -> None:
        super().__init__(reason)
        self.reason = reason
        self.wait_s = wait_s


class _Fail(Exception):
    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


class Teacher:
    """Labels scenarios through a chat endpoint into a cache (see module doc)."""

    def __init__(self, cfg: TeacherConfig, prompt: Prompt | None = None) -> None:
        self.cfg = cfg
        self.prompt = prompt or get_prompt(cfg.style)
        self._rng = random.Random(cfg.jitter_seed)
        self._reached = False  # True once the endpoint has answered any request

    def backoff_s(self, retry: int) -> float:
        """Wait before retry number ``retry`` (0-based): base * 2^retry, capped, x U(0.5, 1.5)."""
        base = min(self.cfg.backoff_max_s, self.cfg.backoff_base_s * (2.0 ** retry))
        return base * (0.5 + self._rng.random())

    def _body(self, item: _Item) -> dict[str, Any]:
        body: dict[str, Any] = {
            "model": self.cfg.model,
            "messages": self.prompt.messages(item.v, item.s, item.v_leader),
            "temperature": self.cfg.temperature,
        }
        if self.cfg.send_seed:
            body["seed"] = sample_seed(item.sid, item.sample)
        if self.cfg.max_tokens is not None:
            body["max_tokens"] = self.cfg.max_tokens
        body.update(self.cfg.extra_body)
        return body

    async def _attempt(self, client: httpx.AsyncClient, body: dict[str, Any]
                       ) -> tuple[str, str | None, dict[str, Any] | None]:
        try:
            resp = await client.post(self.cfg.url, json=body)
        except httpx.ConnectError as exc:
            if not self._reached:  # refused / unresolvable before any answer: fail fast
                raise TeacherError(f"{self.cfg.url}: cannot connect ({exc or type(exc).__name__})"
                                   "; is the server running and --base-url right?") from exc
            raise _Retry(f"connection ({type(exc).__name__})") from exc
        except httpx.TimeoutException as exc:
            raise _Retry(f"timeout ({type(exc).__name__})") from exc
        except httpx.TransportError as exc:
            raise _Retry(f"connection ({type(exc).__name__})") from exc
        self._reached = True  # the endpoint answered once: later refusals are retried
        code = resp.status_code
        if code == 200:
            try:
                data = resp.json()
                msg = data["choices"][0]["message"]
                content = msg.get("content") or ""
                finish = data["choices"][0].get("finish_reason")
                usage = data.get("usage")
            except (ValueError, KeyError, IndexError, TypeError, AttributeError) as exc:
                raise _Retry("malformed response") from exc
            if not isinstance(content, str):
                raise _Retry("malformed response")
            return content, finish, usage if isinstance(usage, dict) else None
        if code in FATAL_STATUS:
            raise TeacherError(f"{self.cfg.url}: HTTP {code} (check the API key and model "
                               "access)")
        if code == 429:
            wait = parse_retry_after(resp.headers.get("retry-after"))
            if wait is not None:
                wait = min(wait, self.cfg.retry_after_max_s) * (1.0 + 0.1 * self._rng.random())
            raise _Retry("HTTP 429", wait)
        if code in RETRY_STATUS or code >= 500:
            raise _Retry(f"HTTP {code}", parse_retry_after(resp.headers.get("retry-after")))
        raise _Fail(f"HTTP {code}: {resp.text[:200]}")

    async def _request(self, client: httpx.AsyncClient, item: _Item,
                       summary: LabelRunSummary) -> dict[str, Any]:
        body = self._body(item)
        t0 = time.monotonic()
        attempts = 0
        content: str | None = None
        finish: str | None = None
        usage: dict[str, Any] | None = None
        error: str | None = None
        for retry in range(self.cfg.max_retries + 1):
            attempts += 1
            try:
                content, finish, usage = await self._attempt(client, body)
                error = None
                break
            except _Fail as exc:
                error = exc.reason
                break
            except _Retry as exc:
                error = exc.reason
                if retry >= self.cfg.max_retries:
                    break
                wait = exc.wait_s if exc.wait_s is not None else self.backoff_s(retry)
                log.debug("sid %d sample %d: %s, retry %d in %.2f s", item.sid, item.sample,
                          exc.reason, retry + 1, wait)
                summary.n_retries += 1
                await asyncio.sleep(wait)
        ok = error is None
        return {
            "key": cache_key(self.cfg.model, self.prompt.hash, item.sid, item.sample),
            "model": self.cfg.model,
            "prompt_hash": self.prompt.hash,
            "prompt_version": self.prompt.version,
            "style": self.prompt.style,
            "sid": item.sid, "sample": item.sample,
            "seed": body.get("seed"),
            "temperature": self.cfg.temperature,
            "v": item.v, "s": item.s, "dv": item.dv, "v_leader": item.v_leader,
            "user_message": body["messages"][-1]["content"],
            "status": STATUS_OK if ok else STATUS_FAILED,
            "content": content if ok else None,
            "error": error,
            "finish_reason": finish,
            "usage": usage,
            "attempts": attempts,
            "latency_s": round(time.monotonic() - t0, 4),
            "time": round(time.time(), 3),
        }

    def plan(self, scenarios: pd.DataFrame, cache_path: str | Path
             ) -> tuple[list[_Item], int]:
        """Items still to ask for, and how many keys the cache already holds."""
        state = read_cache(cache_path)
        skip = state.done_keys if self.cfg.retry_failed else set(state.records)
        todo: list[_Item] = []
        n_keys = 0
        seen: set[int] = set()
        for row in scenarios.itertuples(index=False):
            if int(row.sid) in seen:
                raise ValueError(f"duplicate scenario id {int(row.sid)} in the scenario table")
            seen.add(int(row.sid))
            for k in range(self.cfg.samples):
                n_keys += 1
                key = cache_key(self.cfg.model, self.prompt.hash, int(row.sid), k)
                if key not in skip:
                    todo.append(_Item(int(row.sid), k, float(row.v), float(row.s),
                                      float(row.dv), float(row.v_leader)))
        return todo, n_keys - len(todo)

    async def run(self, scenarios: pd.DataFrame, cache_path: str | Path) -> LabelRunSummary:
        """Label every (scenario, sample) not yet in ``cache_path``; returns the summary."""
        cfg = self.cfg
        missing = {"sid", "v", "s", "dv", "v_leader"} - set(scenarios.columns)
        if missing:
            raise ValueError(f"scenario table lacks columns {sorted(missing)}")
        api_key = resolve_api_key(cfg.api_key_env)
        todo, n_skipped = self.plan(scenarios, cache_path)
        summary = LabelRunSummary(n_keys=len(todo) + n_skipped, n_skipped=n_skipped,
                                  prompt_hash=self.prompt.hash, model=cfg.model)
        log.info("teacher %s, prompt %s (%s): %d to ask, %d already cached", cfg.model,
                 self.prompt.hash, self.prompt.style, len(todo), n_skipped)
        if not todo:
            return summary
        headers = {"Authorization": f"Bearer {api_key}"} if api_key else {}
        limits = httpx.Limits(max_connections=1, max_keepalive_connections=1)
        queue: asyncio.Queue[_Item] = asyncio.Queue()
        for it in todo:
            queue.put_nowait(it)
        sem = asyncio.Semaphore(cfg.concurrency)
        fatal: list[BaseException] = []
        streak = [0]  # failed requests in a row
        t0 = time.monotonic()
        bar = tqdm(total=len(todo), desc="labels", unit="req", disable=not cfg.progress,
                   smoothing=0.05)

        async def worker(client: httpx.AsyncClient, writer: CacheWriter) -> None:
            while not fatal:
                try:
                    item = queue.get_nowait()
                except asyncio.QueueEmpty:
                    return
                async with sem:
                    try:
                        rec = await self._request(client, item, summary)
                    except TeacherError as exc:
                        fatal.append(exc)
                        return
                writer.append(rec)
                if rec["status"] == STATUS_OK:
                    streak[0] = 0
                    summary.n_ok += 1
                    summary.usage.add(rec["usage"])
                else:
                    streak[0] += 1
                    if 0 < cfg.abort_after_failures <= streak[0] and not fatal:
                        fatal.append(TeacherError(
                            f"{cfg.url}: {streak[0]} requests in a row failed (last: "
                            f"{rec['error']}); stopping. Check --base-url and --model; "
                            "a rerun retries the failed ones"))
                    summary.n_failed += 1
                    cause = str(rec["error"]).split(":")[0]
                    summary.errors[cause] = summary.errors.get(cause, 0) + 1
                    log.warning("sid %d sample %d failed after %d attempts: %s", item.sid,
                                item.sample, rec["attempts"], rec["error"])
                bar.update(1)

        n_workers = min(cfg.concurrency, len(todo))
        try:
            with CacheWriter(cache_path, fsync=cfg.fsync,
                             fsync_interval_s=cfg.fsync_interval_s) as writer:
                # one single-connection client per worker: httpcore's shared pool costs
                # O(connections) per request and halves throughput at 16+ connections
                # (sharing one SSL context: building one costs ~0.1 s)
                verify: ssl.SSLContext | bool = (httpx.create_ssl_context()
                                                 if cfg.url.startswith("https://") else False)
                async with contextlib.AsyncExitStack() as stack:
                    clients = [await stack.enter_async_context(httpx.AsyncClient(
                        headers=headers, limits=limits, timeout=httpx.Timeout(cfg.timeout_s),
                        verify=verify)) for _ in range(n_workers)]
                    await asyncio.gather(*(worker(c, writer) for c in clients))
        finally:
            bar.close()
            summary.elapsed_s = time.monotonic() - t0
        summary.cost = summary.usage.cost(cfg.price_prompt_per_m, cfg.price_completion_per_m)
        if fatal:
            raise fatal[0]
        return summary


def label_scenarios(scenarios: pd.DataFrame, cache_path: str | Path,
                    cfg: TeacherConfig) -> LabelRunSummary:
    """Synchronous wrapper of :meth:`Teacher.run`."""
    return asyncio.run(Teacher(cfg).run(scenarios, cache_path))


def cache_usage(cache_path: str | Path, model: str, prompt_hash: str) -> tuple[int, Usage]:
    """(answered keys, token totals) of one teacher and prompt in a cache."""
    state = read_cache(cache_path)
    u = Usage()
    n = 0
    for rec in state.records.values():
        if (rec.get("model") == model and rec.get("prompt_hash") == prompt_hash
                and rec.get("status") == STATUS_OK):
            n += 1
            u.add(rec.get("usage"))
    return n, u


__all__ = ["PROMPT_VERSION", "TeacherConfig", "Teacher", "TeacherError", "LabelRunSummary",
           "Usage", "sample_seed", "resolve_api_key", "parse_retry_after", "label_scenarios",
           "cache_usage"]
