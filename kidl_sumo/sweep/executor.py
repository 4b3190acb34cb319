"""Executing runs: one run in this process (:func:`execute_run`), and the executors that give
every run a fresh process (libsumo holds one simulation per process).

* :func:`local_executor`: ``jobs`` 'spawn' processes on this machine, one per run. A worker that
  dies (a SUMO segfault, the OOM killer) fails only its own run, recorded in ``failed/`` with
  the cause; the next run gets a new process. Ctrl-C (KeyboardInterrupt) kills the workers
  in flight and starts no queued run. Workers die with the sweep (``PR_SET_PDEATHSIG`` on
  Linux, and a thread watching the parent everywhere).
* :func:`ray_executor`: Ray tasks (``max_calls=1``, no retries), local or on a cluster.

An executor is ``(runs, jobs, on_done) -> None`` and calls ``on_done`` with each run's result
``{"run_id", "status": completed | failed | skipped | cancelled, "error"}``.
"""
from __future__ import annotations

import collections
import contextlib
import ctypes
import json
import logging
import multiprocessing
import multiprocessing.connection as mpc
import os
import shutil
import signal
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterator

from ..errors import UserInputError
from ..files import write_json_atomic
from .grid import SCENARIO_FAILSAFE, SCENARIO_MODEL, RunSpec
from .measure import measures
from .rewrite import prepare_scenario
from .store import (RUN_LOG, RUNS_DIR, attempts_of, clear_failure, is_complete, new_attempt,
                    publish, record_failure, relocate_paths)

log = logging.getLogger(__name__)

Result = dict[str, Any]
Executor = Callable[[list[RunSpec], int, Callable[[Result], None]], None]
"""(runs, jobs, on_done) -> None: executes every run, calling on_done with each result."""
PARENT_POLL = 1.0
"""How often [s] a worker checks that the sweep that started it is still alive."""
WAIT_POLL = 0.5
"""Longest wait [s] of the local executor between checks of its workers."""
PR_SET_PDEATHSIG = 1
"""Linux prctl option: the signal a process receives when its parent dies."""


def _result(spec: RunSpec, status: str, error: str | None = None) -> Result:
    return {"run_id": spec.run_id, "status": status, "error": error}


# ---------------------------------------------------------------- one run -------------------

@contextlib.contextmanager
def output_to(path: Path) -> Iterator[None]:
    """Send this process's stdout and stderr (file descriptors 1 and 2, so SUMO's C++ output
    too) to ``path`` for the duration."""
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(Exception):
            stream.flush()
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
    saved = [os.dup(1), os.dup(2)]
    try:
        os.dup2(fd, 1)
        os.dup2(fd, 2)
        os.close(fd)
        yield
    finally:
        for stream in (sys.stdout, sys.stderr):
            with contextlib.suppress(Exception):
                stream.flush()
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for s in saved:
            os.close(s)


def _run_in(spec: RunSpec, tmp: Path, final: Path) -> None:
    """Run the simulation in attempt folder ``tmp`` and write its summary.json (with the paths
    it will have in ``final``). Raises on any failure."""
    from ..runner import RunConfig, run_scenario
    sumocfg, args = prepare_scenario(spec, tmp)
    summary = run_scenario(RunConfig(
        sumocfg=sumocfg, out=tmp, model=None if spec.model == SCENARIO_MODEL
        else Path(spec.model), end=spec.end, seed=spec.seed,
        failsafe=None if spec.failsafe == SCENARIO_FAILSAFE else spec.failsafe,
        sumo_args=args, progress=False, write_fcd=True, fcd_period=spec.fcd_period,
        plots=spec.plots, model_roots=(Path(spec.scenario).resolve().parent,)))
    status = summary.get("status", "completed")
    if status != "completed":
        raise RuntimeError(f"run ended {status}: {summary.get('error') or 'no reason given'}")
    summary = json.loads(json.dumps(summary, default=str))
    summary["sweep"] = {**spec.params(), **measures(spec, tmp, float(summary["sim_seconds"])),
                        "executed_pid": os.getpid()}
    if not spec.keep_fcd:
        _drop_per_step_tables(tmp)
        listing = summary.get("outputs")
        if isinstance(listing, dict):  # list only what the run folder still holds
            summary["outputs"] = {k: v for k, v in listing.items() if not (
                isinstance(v, str) and v.startswith(str(tmp)) and not Path(v).exists())}
    write_json_atomic(tmp / "summary.json", relocate_paths(summary, str(tmp), str(final)))


PER_STEP_TABLES = ("fcd.parquet", "fcd", "kidl_steps")
"""A run's per-step tables (FCD file or parts, the runtime's per-step rows): dropped from a
sweep's run folders unless ``keep_fcd`` (the measures are in summary.json)."""


def _drop_per_step_tables(run_dir: Path) -> None:
    for name in PER_STEP_TABLES:
        p = run_dir / name
        if p.is_dir():
            shutil.rmtree(p, ignore_errors=True)
        else:
            p.unlink(missing_ok=True)


def _describe(exc: BaseException) -> str:
    """One line for a failure: the message of bad input, else the exception's type too."""
    text = " ".join(str(exc).split()) or repr(exc)
    return text if isinstance(exc, UserInputError) else f"{type(exc).__name__}: {text}"


def execute_run(spec: RunSpec, capture_output: bool = False) -> Result:
    """Run one sweep run in this process (call it in a fresh process: libsumo).

    Works in a private attempt folder and renames it to ``runs/RUN_ID`` when complete; a
    failure is recorded in ``failed/RUN_ID.json``. ``capture_output``: this process's output
    goes to the run's ``run.log`` (workers: nothing is printed over the sweep's progress bar).
    Never raises for a failed simulation; a KeyboardInterrupt gives status ``cancelled``.
    """
    out = Path(spec.sweep_out)
    final = out / RUNS_DIR / spec.run_id
    if is_complete(final, spec.run_id):
        return _result(spec, "skipped")
    tmp = new_attempt(out, spec.run_id)
    error = None
    try:
        with output_to(tmp / RUN_LOG) if capture_output else contextlib.nullcontext():
            try:
                _run_in(spec, tmp, final)
            except Exception as exc:  # recorded; the sweep goes on with the other runs
                error = _describe(exc)
                log.warning("run %s failed: %s", spec.run_id, error, exc_info=True)
    except KeyboardInterrupt:
        shutil.rmtree(tmp, ignore_errors=True)
        return _result(spec, "cancelled", "interrupted")
    if error is not None:
        record_failure(out, spec, error, tmp)
        shutil.rmtree(tmp, ignore_errors=True)
        return _result(spec, "failed", error)
    publish(tmp, final, spec.run_id)
    clear_failure(out, spec.run_id)
    return _result(spec, "completed")


# ---------------------------------------------------------------- worker processes ----------

def die_with_parent(parent_pid: int) -> None:
    """End this process when ``parent_pid`` (the sweep) dies: PR_SET_PDEATHSIG (SIGKILL) on
    Linux, and a daemon thread that polls the parent every :data:`PARENT_POLL` seconds."""
    if sys.platform.startswith("linux"):
        with contextlib.suppress(OSError, AttributeError):
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)
    if os.getppid() != parent_pid:  # the parent died before the prctl
        os._exit(1)

    def watch() -> None:
        while True:
            time.sleep(PARENT_POLL)
            if os.getppid() != parent_pid:
                os._exit(1)

    threading.Thread(target=watch, name="kidl-parent-watch", daemon=True).start()


def _worker_main(spec: RunSpec, conn: mpc.Connection, parent_pid: int) -> None:
    """Entry point of a local worker process: one run, its result sent back on ``conn``."""
    die_with_parent(parent_pid)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the sweep decides; it kills its workers
    try:
        result = execute_run(spec, capture_output=True)
    except BaseException as exc:  # noqa: BLE001 - reported to the parent, not printed
        result = _result(spec, "failed", _describe(exc))
    conn.send(result)
    conn.close()


@dataclass
class _Worker:
    spec: RunSpec
    process: Any  # multiprocessing.Process (spawn context)
    conn: mpc.Connection


def _death_cause(exitcode: int | None) -> str:
    if exitcode is not None and exitcode < 0:
        try:
            name = signal.Signals(-exitcode).name
        except ValueError:
            name = f"signal {-exitcode}"
        return (f"worker process died: killed by {name} (a SUMO crash, the out-of-memory "
                "killer, or a kill)")
    return f"worker process exited with code {exitcode} without a result"


def _worker_died(w: _Worker) -> Result:
    """Record the run of a worker that died without a result; remove its attempt."""
    out = Path(w.spec.sweep_out)
    cause = _death_cause(w.process.exitcode)
    attempts = attempts_of(out, w.spec.run_id, w.process.pid)
    record_failure(out, w.spec, cause, attempts[0] if attempts else None)
    for d in attempts:
        shutil.rmtree(d, ignore_errors=True)
    return _result(w.spec, "failed", cause)


def _collect(w: _Worker) -> Result | None:
    """The worker's result once it has one or has died; None while it is still running."""
    try:
        if w.conn.poll():
            result = w.conn.recv()
            w.process.join(timeout=5)
            if w.process.is_alive():  # hangs on its way out; the result is safe
                w.process.kill()
                w.process.join()
            return result
    except (EOFError, OSError):
        pass
    if w.process.is_alive():
        return None
    w.process.join()
    return _worker_died(w)


@contextlib.contextmanager
def _sigint_ignored() -> Iterator[None]:
    """Ignore SIGINT for the duration (main thread only): a process started meanwhile inherits
    it, so a Ctrl-C at the terminal (sent to every process of the group) reaches the sweep
    alone, even while a worker is still importing."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def _start_worker(ctx: Any, spec: RunSpec) -> _Worker:
    recv, send = ctx.Pipe(duplex=False)
    p = ctx.Process(target=_worker_main, args=(spec, send, os.getpid()),
                    name=f"kidl-sweep-{spec.index}")
    with _sigint_ignored():
        p.start()
    send.close()
    return _Worker(spec, p, recv)


def local_executor(specs: list[RunSpec], jobs: int, on_done: Callable[[Result], None]) -> None:
    """Run each spec in a fresh 'spawn' process, ``jobs`` at a time (see the module doc)."""
    ctx = multiprocessing.get_context("spawn")
    queue = collections.deque(specs)
    running: list[_Worker] = []
    try:
        while queue or running:
            while queue and len(running) < max(1, jobs):
                running.append(_start_worker(ctx, queue.popleft()))
            mpc.wait([w.conn for w in running] + [w.process.sentinel for w in running],
                     timeout=WAIT_POLL)
            for w in list(running):
                result = _collect(w)
                if result is not None:
                    running.remove(w)
                    w.conn.close()
                    on_done(result)
    finally:  # interrupted (or on_done raised): no queued run starts, none in flight survives
        for w in running:
            with contextlib.suppress(Exception):
                w.process.kill()
        for w in running:
            w.process.join(timeout=10)
            for d in attempts_of(Path(w.spec.sweep_out), w.spec.run_id, w.process.pid):
                shutil.rmtree(d, ignore_errors=True)


# ---------------------------------------------------------------- Ray -----------------------

RAY_LOCAL_ONLY_ENV = "RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"
"""Ray setting that, when "0", keeps a local Ray on the loopback address (read at import)."""


@contextlib.contextmanager
def _ray_loopback_only() -> Iterator[None]:
    """Make a local Ray instance bind 127.0.0.1 only (DESIGN: servers listen on 127.0.0.1).

    Ray replaces a node address of 127.0.0.1 by a reachable one, and its servers listen on all
    interfaces, unless ``RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=0``; Ray reads that when imported, so
    an already-imported Ray gets the same value set on its constants module. Both are restored
    on exit. A value the user set in the environment is respected.
    """
    if RAY_LOCAL_ONLY_ENV in os.environ:
        yield
        return
    os.environ[RAY_LOCAL_ONLY_ENV] = "0"
    consts = sys.modules.get("ray._private.ray_constants")
    old = getattr(consts, "ENABLE_RAY_CLUSTER", None)
    if consts is not None:
        consts.ENABLE_RAY_CLUSTER = False
    try:
        yield
    finally:
        del os.environ[RAY_LOCAL_ONLY_ENV]
        if consts is not None:
            consts.ENABLE_RAY_CLUSTER = old


def _ray_task(spec: RunSpec) -> Result:
    """A Ray task: one run, its output in the run's log."""
    return execute_run(spec, capture_output=True)


def ray_executor(address: str | None = None) -> Executor:
    """An executor running each spec as a Ray task (one fresh worker process per task, no
    retries: a crashed worker fails its run, recorded in ``failed/``).

    ``address``: an existing cluster (``ray://host:10001`` or ``host:6379``, or ``auto``);
    None starts a local Ray instance listening on 127.0.0.1. The sweep folder and the
    scenarios must be on a filesystem every node sees, and kidl-sumo installed on the nodes.
    Ctrl-C cancels the pending tasks (force: their workers are killed).
    """
    try:
        import ray
    except ImportError as exc:
        raise UserInputError(None, "--executor ray needs Ray: pip install 'kidl-sumo[ray]' "
                                   "(or pip install 'ray[default]')") from exc

    def run(specs: list[RunSpec], jobs: int, on_done: Callable[[Result], None]) -> None:
        started_here = False
        if not ray.is_initialized():
            if address:
                ray.init(address=address, log_to_driver=False)
            else:
                # "local": a new instance even when `ray start` left one registered here
                with _ray_loopback_only():
                    ray.init(address="local", num_cpus=max(1, jobs), include_dashboard=False,
                             log_to_driver=False, _node_ip_address="127.0.0.1")
            started_here = True
        pending: dict[Any, RunSpec] = {}
        try:
            task = ray.remote(num_cpus=1, max_calls=1, max_retries=0)(_ray_task)
            pending = {task.remote(s): s for s in specs}
            while pending:
                done, _ = ray.wait(list(pending), num_returns=1, timeout=WAIT_POLL)
                for ref in done:
                    s = pending.pop(ref)
                    try:
                        on_done(ray.get(ref))
                    except ray.exceptions.RayError as exc:
                        cause = f"Ray task failed: {' '.join(str(exc).split())[:500]}"
                        record_failure(Path(s.sweep_out), s, cause)
                        on_done(_result(s, "failed", cause))
        finally:
            for ref in pending:
                with contextlib.suppress(Exception):
                    ray.cancel(ref, force=True)
            if started_here:
                ray.shutdown()

    return run
