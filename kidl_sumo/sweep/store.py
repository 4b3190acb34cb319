"""The sweep folder: finished runs, failures, attempts in flight, the lock and the results table.

Layout of a sweep folder ``OUT``::

    OUT/sweep.lock            held (flock) by the one sweep working in OUT; holds its pid
    OUT/sweep.json            the resolved sweep (for the record)
    OUT/runs/RUN_ID/          a finished run (summary.json with a "sweep" block, scenario/,
                              tripinfo.xml, edgedata.xml, run.log, fcd.parquet when kept)
    OUT/failed/RUN_ID.json    the last failure of a run that has not succeeded yet (cause in
                              "error"); RUN_ID.log, RUN_ID.sumo.log: its attempt's logs
    OUT/.tmp/RUN_ID-PID-XXXX/ an attempt in flight (PID: the process running it)
    OUT/results.parquet       one row per run (written atomically at the end of the sweep)
"""
from __future__ import annotations

import contextlib
import json
import math
import os
import shutil
import uuid
from pathlib import Path
from typing import Any, Iterator

from ..errors import UserInputError
from ..files import write_json_atomic
from .grid import RunSpec

RESULTS_FILE = "results.parquet"
"""Name of the results table in a sweep folder."""
RUNS_DIR = "runs"
"""Sub-folder of finished runs."""
FAILED_DIR = "failed"
"""Sub-folder of failure records."""
TMP_DIR = ".tmp"
"""Sub-folder of attempts in flight."""
LOCK_FILE = "sweep.lock"
"""Lock file of a sweep folder."""
RUN_LOG = "run.log"
"""What a run's process printed (Python warnings, SUMO's messages), in its run folder."""
RESULT_COLUMNS = ("status", "error", "steps", "sim_seconds", "wall_seconds", "vehicles_total",
                  "vehicles_controlled", "collisions", "teleports", "mean_speed", "speed_std",
                  "min_gap", "clamped_inputs", "failsafe_interventions",
                  "controlled_vehicle_steps", "backstop_actions", "backstop_share",
                  "inputs_outside_label_coverage")
"""Runner summary fields copied into the results table (plus the run's parameters and the
sweep measures)."""


# ---------------------------------------------------------------- runs and attempts ---------

def is_complete(run_dir: Path, run_id: str) -> bool:
    """True when ``run_dir/summary.json`` is a finished run of ``run_id``."""
    try:
        s = json.loads((run_dir / "summary.json").read_text())
    except (OSError, ValueError):
        return False
    return s.get("status") == "completed" and s.get("sweep", {}).get("run_id") == run_id


def new_attempt(out: Path, run_id: str) -> Path:
    """A fresh attempt folder ``OUT/.tmp/RUN_ID-PID-XXXXXX`` for this process."""
    tmp = out / TMP_DIR / f"{run_id}-{os.getpid()}-{uuid.uuid4().hex[:6]}"
    tmp.mkdir(parents=True)
    return tmp


def attempts_of(out: Path, run_id: str, pid: int) -> list[Path]:
    """The attempt folders of ``run_id`` made by process ``pid``."""
    return [d for d in (out / TMP_DIR).glob(f"{run_id}-{pid}-*") if d.is_dir()]


def publish(tmp: Path, final: Path, run_id: str) -> None:
    """Rename a complete attempt to its run folder (atomic); a finished twin wins."""
    final.parent.mkdir(parents=True, exist_ok=True)
    try:
        os.rename(tmp, final)
    except OSError:  # another attempt finished first
        if is_complete(final, run_id):
            shutil.rmtree(tmp, ignore_errors=True)
        else:
            shutil.rmtree(final, ignore_errors=True)
            os.rename(tmp, final)


def relocate_paths(obj: Any, old: str, new: str) -> Any:
    """``obj`` (JSON-like) with every string starting with ``old`` moved under ``new`` (the
    paths of an attempt's summary, once its folder is renamed)."""
    if isinstance(obj, dict):
        return {k: relocate_paths(v, old, new) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [relocate_paths(v, old, new) for v in obj]
    if isinstance(obj, (str, Path)):
        s = str(obj)
        return new + s[len(old):] if s == old or s.startswith(old + os.sep) else s
    return obj


def record_failure(out: Path, spec: RunSpec, error: str, attempt: Path | None = None) -> None:
    """Write ``failed/RUN_ID.json`` (the run's parameters and the cause) and keep the logs of
    its attempt folder: ``run.log`` as ``failed/RUN_ID.log``, ``sumo.log`` as
    ``failed/RUN_ID.sumo.log``."""
    folder = out / FAILED_DIR
    folder.mkdir(parents=True, exist_ok=True)
    record: dict[str, Any] = {**spec.params(), "status": "failed", "error": error}
    logs = sorted(attempt.glob("*.log")) if attempt is not None and attempt.is_dir() else []
    for f in logs:
        name = f"{spec.run_id}.log" if f.name == RUN_LOG else f"{spec.run_id}.{f.name}"
        shutil.copyfile(f, folder / name)
        record["log" if f.name == RUN_LOG else f"log.{f.stem}"] = str(folder / name)
    write_json_atomic(folder / f"{spec.run_id}.json", record)


def clear_failure(out: Path, run_id: str) -> None:
    """Forget an earlier failure of a run that has now finished."""
    (out / FAILED_DIR / f"{run_id}.json").unlink(missing_ok=True)
    for f in (out / FAILED_DIR).glob(f"{run_id}.*log"):
        f.unlink(missing_ok=True)


def pid_alive(pid: int) -> bool:
    """True when process ``pid`` exists on this machine (and is not a zombie)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
        return stat.rsplit(")", 1)[1].split()[0] != "Z"
    except (OSError, IndexError):
        return True


def clean_stale_attempts(out: Path) -> None:
    """Remove attempt folders in ``OUT/.tmp`` whose process is gone (a killed sweep's)."""
    for d in (out / TMP_DIR).glob("*"):
        try:
            pid = int(d.name.rsplit("-", 2)[-2])
        except (IndexError, ValueError):
            pid = -1
        if pid <= 0 or not pid_alive(pid):
            shutil.rmtree(d, ignore_errors=True)


# ---------------------------------------------------------------- the lock ------------------

def prepare_sweep_folder(out: Path) -> Path:
    """Create the sweep folder (parents too) and return its absolute path; a folder that
    cannot be made or written is :class:`UserInputError` (one line), before any run starts."""
    out = Path(out).resolve()
    if out.exists() and not out.is_dir():
        raise UserInputError(out, "sweep folder (--out / [sweep] out) exists and is not a folder")
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / f".kidl-probe-{uuid.uuid4().hex[:8]}"
        probe.write_bytes(b"probe")
        probe.unlink()
    except OSError as exc:
        raise UserInputError(out, f"cannot use the sweep folder: {exc.strerror or exc}") from None
    return out



@contextlib.contextmanager
def sweep_lock(out: Path) -> Iterator[Path]:
    """Hold ``OUT/sweep.lock`` for the duration; refuse (:class:`UserInputError`) when another
    live sweep holds it. A lock left by a dead sweep is taken over.

    On POSIX the lock is an ``flock`` on the file (released by the kernel when its holder
    dies, whatever the pid in the file says); elsewhere the pid in the file decides.
    """
    path = out / LOCK_FILE
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX
        fcntl = None
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        if fcntl is not None:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                _refuse(out, path)
        else:  # pragma: no cover
            holder = _lock_pid(path)
            if holder and holder != os.getpid() and pid_alive(holder):
                _refuse(out, path)
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode())
        yield path
        os.ftruncate(fd, 0)
    finally:
        os.close(fd)  # releases the flock; the file stays (unlinking would race)


def _lock_pid(path: Path) -> int | None:
    try:
        return int(path.read_text().split()[0])
    except (OSError, ValueError, IndexError):
        return None


def _refuse(out: Path, path: Path) -> None:
    holder = _lock_pid(path)
    who = f"pid {holder}" if holder else "another process"
    raise UserInputError(out, f"another sweep ({who}) is running in this folder; wait for it "
                              f"to finish or stop it (lock: {path.name})")


# ---------------------------------------------------------------- results table -------------

def collect_rows(out: Path, specs: list[RunSpec] | None = None) -> list[dict[str, Any]]:
    """One row per run: finished runs from ``runs/``, failures from ``failed/``."""
    rows: list[dict[str, Any]] = []
    seen: set[str] = set()
    for d in sorted((out / RUNS_DIR).glob("*")):
        if not d.is_dir():
            continue
        try:
            s = json.loads((d / "summary.json").read_text())
        except (OSError, ValueError):
            continue
        sw = s.get("sweep", {})
        if s.get("status") != "completed" or sw.get("run_id") != d.name:
            continue
        row = dict(sw)
        row.update({k: s.get(k) for k in RESULT_COLUMNS})
        row["run_dir"] = str(d)
        rows.append(row)
        seen.add(d.name)
    for f in sorted((out / FAILED_DIR).glob("*.json")):
        try:
            r = json.loads(f.read_text())
        except (OSError, ValueError):
            continue
        if r.get("run_id") not in seen:
            rows.append(r)
            seen.add(r.get("run_id"))
    if specs is not None:
        wanted = {s.run_id for s in specs}
        rows = [r for r in rows if r.get("run_id") in wanted]
    rows.sort(key=lambda r: (r.get("index", math.inf), r.get("run_id")))
    return rows


def write_results(out: Path, specs: list[RunSpec] | None = None) -> Path:
    """Write ``out/results.parquet`` atomically from the run folders; return its path."""
    import pandas as pd
    rows = collect_rows(out, specs)
    df = pd.DataFrame(rows)
    for c in df.columns:  # mixed-type object columns (e.g. all-None) -> string for Parquet
        if df[c].dtype == object and not df[c].map(
                lambda v: v is None or isinstance(v, str)).all():
            df[c] = df[c].astype(str)
    path = out / RESULTS_FILE
    tmp = out / f".{RESULTS_FILE}.{uuid.uuid4().hex[:8]}.tmp"
    df.to_parquet(tmp, index=False)
    os.replace(tmp, path)
    return path
