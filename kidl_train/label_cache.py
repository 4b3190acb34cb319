"""Append-only JSONL cache of teacher answers, one JSON object per finished request.

Key: (teacher model, prompt hash, scenario id, sample index). Each record is written as one
line, flushed (and fsync'ed unless disabled) as soon as its answer arrives, so a run killed with
SIGKILL loses at most the requests in flight (fsync per record or per interval guards
against power loss too), and a rerun skips every key already answered.
A truncated or corrupt line (a crash mid-write) is skipped with a warning on reading; the
writer starts a fresh line if the file does not end with a newline.

Record fields (:data:`RECORD_FIELDS`): ``key``, ``model``, ``prompt_hash``, ``prompt_version``,
``style``, ``sid``, ``sample``, ``seed``, ``temperature``, ``v``, ``s``, ``dv``, ``v_leader``,
``user_message``, ``status`` (``ok`` / ``failed``), ``content`` (answer text, null when failed),
``error``, ``finish_reason``, ``usage`` (``prompt_tokens``, ``completion_tokens``),
``attempts``, ``latency_s``, ``time`` (unix s). Never an API key.
"""
from __future__ import annotations

import fcntl
import gzip
import io
import json
import logging
import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any, Iterator

from kidl_sumo.files import dumps_strict

log = logging.getLogger(__name__)

RECORD_FIELDS = ("key", "model", "prompt_hash", "prompt_version", "style", "sid", "sample",
                 "seed", "temperature", "v", "s", "dv", "v_leader", "user_message", "status",
                 "content", "error", "finish_reason", "usage", "attempts", "latency_s", "time")
STATUS_OK = "ok"
STATUS_FAILED = "failed"


def cache_key(model: str, prompt_hash: str, sid: int, sample: int) -> str:
    """The cache key of one request."""
    return f"{model}|{prompt_hash}|{int(sid)}|{int(sample)}"


@dataclass
class ReadReport:
    """What reading a JSONL file met."""

    n_lines: int = 0
    n_records: int = 0
    n_corrupt: int = 0
    truncated_last_line: bool = False


def _open_text(path: Path) -> IO[str]:
    if path.suffix == ".gz":
        return io.TextIOWrapper(gzip.open(path, "rb"), encoding="utf-8")
    return open(path, "r", encoding="utf-8")


def iter_jsonl(path: str | Path, report: ReadReport | None = None) -> Iterator[dict[str, Any]]:
    """Records of a ``.jsonl`` or ``.jsonl.gz`` file; corrupt lines are skipped and counted.

    A truncated final line (a crash mid-write) is expected and logged at INFO; corrupt lines
    elsewhere are logged as warnings.
    """
    path = Path(path)
    rep = report if report is not None else ReadReport()
    pending: tuple[int, str] | None = None
    with _open_text(path) as fh:
        for lineno, line in enumerate(fh, 1):
            rep.n_lines += 1
            if pending is not None:
                log.warning("%s:%d: skipped a corrupt line (%.40r)", path, *pending)
                pending = None
            stripped = line.strip()
            if not stripped:
                continue
            try:
                rec = json.loads(stripped)
            except json.JSONDecodeError:
                rep.n_corrupt += 1
                pending = (lineno, stripped)
                continue
            if not isinstance(rec, dict):
                rep.n_corrupt += 1
                pending = (lineno, stripped)
                continue
            rep.n_records += 1
            yield rec
    if pending is not None:
        rep.truncated_last_line = True
        log.info("%s:%d: ignored a truncated last line (interrupted write)", path, pending[0])


@dataclass
class CacheState:
    """The usable content of a cache: the latest record per key, ok answers preferred."""

    records: dict[str, dict[str, Any]] = field(default_factory=dict)
    report: ReadReport = field(default_factory=ReadReport)
    n_duplicates: int = 0

    @property
    def done_keys(self) -> set[str]:
        return {k for k, r in self.records.items() if r.get("status") == STATUS_OK}

    @property
    def failed_keys(self) -> set[str]:
        return {k for k, r in self.records.items() if r.get("status") != STATUS_OK}


def read_cache(path: str | Path) -> CacheState:
    """Read a cache file (missing file = empty cache).

    Per key the first ``ok`` record wins; a key with only failed records keeps the last one.
    """
    st = CacheState()
    path = Path(path)
    if not path.exists():
        return st
    for rec in iter_jsonl(path, st.report):
        key = rec.get("key")
        if not isinstance(key, str):
            st.report.n_corrupt += 1
            continue
        old = st.records.get(key)
        if old is None:
            st.records[key] = rec
        elif old.get("status") == STATUS_OK:
            if rec.get("status") == STATUS_OK:
                st.n_duplicates += 1
        else:
            st.records[key] = rec
    return st


class CacheWriter:
    """Appends records to a JSONL cache, one line each.

    Every record is flushed to the OS before :meth:`append` returns (so kill -9 loses
    nothing written); with ``fsync`` the file is also fsync'ed, after every record when
    ``fsync_interval_s`` is 0, else at most once per interval and on close (power loss then
    loses at most that interval's records) [s].
    """

    def __init__(self, path: str | Path, fsync: bool = True,
                 fsync_interval_s: float = 0.0) -> None:
        self.path = Path(path)
        self.fsync = fsync
        self.fsync_interval_s = fsync_interval_s
        self._last_fsync = time.monotonic()
        if self.path.suffix == ".gz":
            raise ValueError(f"{self.path}: the live cache is plain .jsonl (gz is read-only)")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        needs_newline = False
        if self.path.exists() and self.path.stat().st_size > 0:
            with open(self.path, "rb") as fh:
                fh.seek(-1, os.SEEK_END)
                needs_newline = fh.read(1) != b"\n"
        self._fh: IO[str] | None = open(self.path, "a", encoding="utf-8")
        try:  # one writer per cache; the OS drops the lock when the process dies (kill -9 too)
            fcntl.flock(self._fh.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError as exc:
            self._fh.close()
            self._fh = None
            raise ValueError(f"{self.path}: cache is in use by another labelling run") from exc
        if needs_newline:
            self._fh.write("\n")
            self._sync()

    def _sync(self, force: bool = False) -> None:
        assert self._fh is not None
        self._fh.flush()
        if self.fsync:
            now = time.monotonic()
            if force or now - self._last_fsync >= self.fsync_interval_s:
                os.fsync(self._fh.fileno())
                self._last_fsync = now

    def append(self, record: dict[str, Any]) -> None:
        """Write one record as a line and make it durable before returning."""
        if self._fh is None:
            raise ValueError(f"{self.path}: cache writer is closed")
        self._fh.write(dumps_strict(record, ensure_ascii=False, separators=(",", ":")) + "\n")
        self._sync()

    def close(self) -> None:
        if self._fh is not None:
            self._sync(force=True)
            self._fh.close()
            self._fh = None

    def __enter__(self) -> "CacheWriter":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
