"""Sweeps that lose nothing and leave nothing behind: Ctrl-C and SIGTERM stop them within
seconds, a killed worker fails only its own run, a run id follows every input file, one sweep
per folder, workers die with the sweep, non-ASCII folders keep correct paths.

Every SUMO run here is the 22-vehicle ring for a few simulated seconds; the cost is the worker
processes' start-up (importing torch)."""
from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pandas as pd
import pytest

from kidl_sumo.cli import main
from kidl_sumo.sweep import RESULTS_FILE, RUNS_DIR, expand, load_sweep, run_sweep

ROOT = Path(__file__).resolve().parents[1]
RING_DIR = ROOT / "scenarios" / "ring"
RING_NET = ROOT / "networks" / "ring_230.net.xml"


def _sweep_toml(folder: Path, scenario: Path, *, seeds: str = "[1]", end: float = 5.0,
                name: str = "s.toml") -> Path:
    p = folder / name
    p.write_text(f'[sweep]\nname = "t"\nout = "out"\nend = {end}\njobs = 1\n\n'
                 f'[grid]\nscenario = ["{scenario}"]\nseed = {seeds}\n')
    return p


def _ring_copy(folder: Path, additional: bool = False) -> Path:
    """A private copy of scenarios/ring/ring_mixed (sumocfg, routes, net; optional additional)
    that a test may edit."""
    folder.mkdir(parents=True, exist_ok=True)
    shutil.copy(RING_DIR / "ring_mixed.rou.xml", folder / "ring.rou.xml")
    shutil.copy(RING_NET, folder / "ring.net.xml")
    add = ""
    if additional:
        (folder / "extra.add.xml").write_text('<additional><vType id="spare"/></additional>\n')
        add = '<additional-files value="extra.add.xml"/>'
    cfg = folder / "ring.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="ring.net.xml"/>'
                   f'<route-files value="ring.rou.xml"/>{add}</input>'
                   '<time><end value="300"/><step-length value="0.1"/></time>'
                   '<processing><step-method.ballistic value="true"/>'
                   '<collision.action value="warn"/></processing></configuration>\n')
    return cfg


def _alive(pid: int) -> bool:
    """The process exists and is not a zombie."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except (OSError, IndexError):
        return True


def _attempt_pids(out: Path) -> list[int]:
    """Pids of the processes running attempts (folders OUT/.tmp/RUN_ID-PID-XXXXXX)."""
    pids = []
    for d in (out / ".tmp").glob("*"):
        try:
            pids.append(int(d.name.rsplit("-", 2)[-2]))
        except (IndexError, ValueError):
            pass
    return pids


def _wait_for_worker(out: Path, timeout: float = 120.0) -> int:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        pids = [p for p in _attempt_pids(out) if _alive(p)]
        if pids:
            return pids[0]
        time.sleep(0.02)
    raise AssertionError("no worker started a run")


def _cli(*args: str) -> list[str]:
    return [sys.executable, "-m", "kidl_sumo.cli", *args]


def _env() -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": str(ROOT)}


# ---------------------------------------------------------------- run ids ------------------

def test_run_id_follows_every_input_file(tmp_path: Path) -> None:
    cfg = _ring_copy(tmp_path / "scn", additional=True)
    rou = tmp_path / "scn" / "ring.rou.xml"  # the KIDL vType names a model beside it
    rou.write_text(rou.read_text().replace('value="default"', 'value="m.pt"'))
    (tmp_path / "scn" / "m.pt").write_text("model one")
    toml = _sweep_toml(tmp_path, cfg)
    first = expand(load_sweep(toml))[0].run_id
    assert expand(load_sweep(toml))[0].run_id == first  # stable while nothing changes
    seen = {first}
    for name in ("ring.rou.xml", "ring.net.xml", "extra.add.xml", "ring.sumocfg", "m.pt"):
        f = tmp_path / "scn" / name
        f.write_text(f.read_text() + "\n<!-- edited -->\n")
        rid = expand(load_sweep(toml))[0].run_id
        assert rid not in seen, f"editing {name} kept the run id"
        seen.add(rid)


@pytest.mark.sumo
def test_edited_route_file_reruns_and_non_ascii_folder_keeps_final_paths(
        tmp_path: Path) -> None:
    base = tmp_path / "Überlandstraße_é"
    cfg = _ring_copy(base / "scn")
    toml = _sweep_toml(base, cfg, end=3.0)
    first = run_sweep(load_sweep(toml), progress=False)
    assert (first.completed, first.failed) == (1, 0), first.failures
    run_dir = next((first.out / RUNS_DIR).iterdir())
    text = (run_dir / "summary.json").read_text()
    assert ".tmp" not in text  # no path into the deleted attempt
    summary = json.loads(text)
    assert summary["vehicles_total"] == 22
    paths = [v for v in summary.values() if isinstance(v, str) and str(base) in v]
    assert paths and all(Path(p).exists() for p in paths), paths

    rou = base / "scn" / "ring.rou.xml"  # drop the last two vehicles
    lines = [ln for ln in rou.read_text().splitlines()
             if 'id="v20"' not in ln and 'id="v21"' not in ln]
    rou.write_text("\n".join(lines) + "\n")
    second = run_sweep(load_sweep(toml), progress=False)
    assert (second.completed, second.skipped) == (1, 0)  # recomputed, not the stale result
    df = pd.read_parquet(second.results)
    assert df["vehicles_total"].tolist() == [20]


# ---------------------------------------------------------------- a dead worker -----------

@pytest.mark.sumo
def test_killed_worker_fails_only_its_own_run(tmp_path: Path) -> None:
    toml = _sweep_toml(tmp_path, RING_DIR / "ring_mixed.sumocfg", seeds="[1, 2]", end=3.0)
    out = tmp_path / "out"
    killed: list[int] = []

    def kill_first_worker() -> None:
        pid = _wait_for_worker(out)
        os.kill(pid, signal.SIGKILL)  # stands in for a SUMO segfault or the OOM killer
        killed.append(pid)

    killer = threading.Thread(target=kill_first_worker, daemon=True)
    killer.start()
    outcome = run_sweep(load_sweep(toml), progress=False)
    killer.join(timeout=5)
    assert killed
    assert (outcome.completed, outcome.failed) == (1, 1), outcome.failures
    specs = expand(load_sweep(toml))
    record = json.loads((out / "failed" / f"{specs[0].run_id}.json").read_text())
    assert "SIGKILL" in record["error"] and record["seed"] == 1
    assert Path(record["log"]).is_file()  # what the run printed before it died
    df = pd.read_parquet(out / RESULTS_FILE)
    assert df.set_index("seed")["status"].to_dict() == {1: "failed", 2: "completed"}
    assert not list((out / ".tmp").glob("*"))
    again = run_sweep(load_sweep(toml), progress=False)  # the failed run is retried
    assert (again.completed, again.skipped, again.failed) == (1, 1, 0)
    assert not (out / "failed" / f"{specs[0].run_id}.json").exists()


@pytest.mark.sumo
def test_failed_run_is_recorded_with_its_cause_and_no_traceback(
        tmp_path: Path, capfd: pytest.CaptureFixture) -> None:
    cfg = _ring_copy(tmp_path / "scn")
    rou = tmp_path / "scn" / "ring.rou.xml"
    rou.write_text(rou.read_text().replace('value="default"', 'value="no_such_model.pt"'))
    toml = _sweep_toml(tmp_path, cfg)
    assert main(["sweep", str(toml), "--no-progress"]) == 1
    captured = capfd.readouterr()
    assert "Traceback" not in captured.err + captured.out
    assert "failed" in captured.out and "no_such_model.pt" in captured.out
    (record_file,) = (tmp_path / "out" / "failed").glob("*.json")
    record = json.loads(record_file.read_text())
    assert "no_such_model.pt" in record["error"] and "missing model" in record["error"]
    assert "Traceback" in Path(record["log"]).read_text()  # the details stay in the log


# ---------------------------------------------------------------- stopping -----------------

@pytest.mark.sumo
@pytest.mark.parametrize("sig,group", [(signal.SIGINT, False), (signal.SIGTERM, False),
                                       (signal.SIGINT, True)], ids=["sigint", "sigterm",
                                                                     "ctrl-c-to-group"])
def test_interrupt_stops_the_sweep_within_seconds(tmp_path: Path, sig: signal.Signals,
                                                  group: bool,
                                                  capsys: pytest.CaptureFixture) -> None:
    toml = _sweep_toml(tmp_path, RING_DIR / "ring_mixed.sumocfg",
                       seeds="[1, 2, 3, 4, 5, 6, 7, 8]", end=20.0)
    out = tmp_path / "out"
    proc = subprocess.Popen(_cli("sweep", str(toml), "--no-progress"), env=_env(),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    try:
        worker = _wait_for_worker(out)
        # a second sweep on the same folder is refused with one line while this one runs
        assert main(["sweep", str(toml), "--no-progress"]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "another sweep" in err[0] and str(proc.pid) in err[0], err
        t0 = time.monotonic()
        if group:  # what Ctrl-C at a terminal does: every process of the group
            os.killpg(proc.pid, sig)
        else:  # the sweep process alone, as `kill` does
            os.kill(proc.pid, sig)
        stdout, stderr = proc.communicate(timeout=60)
        stopped = time.monotonic() - t0
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 130, stderr
    lines = stderr.strip().splitlines()
    assert len(lines) == 1 and "interrupted" in lines[0] and "not started" in lines[0], lines
    assert stopped < 10.0, f"took {stopped:.1f} s to stop"
    assert len(list((out / RUNS_DIR).glob("*"))) < 8  # queued runs were not run
    assert not _alive(worker)
    assert not list((out / ".tmp").glob("*"))
    assert len(pd.read_parquet(out / RESULTS_FILE)) < 8  # the table holds what finished


@pytest.mark.parametrize("where", ["a_file", "a_file/sub"])
def test_unusable_sweep_folder_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture,
                                           where: str) -> None:
    (tmp_path / "a_file").write_text("not a folder")
    toml = _sweep_toml(tmp_path, RING_DIR / "ring_mixed.sumocfg")
    assert main(["sweep", str(toml), "--out", str(tmp_path / where), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "sweep folder" in err[0], err


def test_stale_lock_is_taken_over(tmp_path: Path) -> None:
    from kidl_sumo.sweep import LOCK_FILE, sweep_lock
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    (tmp_path / LOCK_FILE).write_text(f"{dead.pid}\n")
    with sweep_lock(tmp_path):
        assert (tmp_path / LOCK_FILE).read_text().split()[0] == str(os.getpid())


@pytest.mark.sumo
def test_workers_die_with_the_sweep(tmp_path: Path) -> None:
    toml = _sweep_toml(tmp_path, RING_DIR / "ring_mixed.sumocfg", end=5000.0)
    out = tmp_path / "out"
    proc = subprocess.Popen(_cli("sweep", str(toml), "--no-progress"), env=_env(),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    worker = None
    try:
        worker = _wait_for_worker(out)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
        deadline = time.monotonic() + 5.0
        while _alive(worker) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not _alive(worker), "the worker outlived its sweep"
    finally:
        if proc.poll() is None:
            proc.kill()
        if worker is not None and _alive(worker):
            os.kill(worker, signal.SIGKILL)


# ---------------------------------------------------------------- quiet runs ---------------

@pytest.mark.sumo
def test_sumo_warnings_go_to_the_run_log_not_over_the_progress_bar(
        tmp_path: Path, capfd: pytest.CaptureFixture) -> None:
    scn = tmp_path / "scn"
    scn.mkdir()
    loop = " ".join(f"ring_230_{k}" for k in range(8))
    cars = "".join(f'<vehicle id="c{i}" type="k" route="loop" depart="0" departPos="{10 + i}" '
                   'departSpeed="0" insertionChecks="none"/>' for i in range(3))
    (scn / "c.rou.xml").write_text(  # overlapping cars: SUMO warns of collisions at once
        '<routes><vType id="k" length="5" minGap="2" carFollowModel="IDM">'
        '<param key="kidl.model" value="default"/></vType>'
        f'<route id="loop" edges="{loop}" repeat="50"/>{cars}</routes>\n')
    cfg = scn / "c.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{RING_NET}"/>'
                   '<route-files value="c.rou.xml"/></input><time><end value="5"/></time>'
                   '<processing><collision.action value="warn"/></processing></configuration>\n')
    outcome = run_sweep(load_sweep(_sweep_toml(tmp_path, cfg, end=2.0)), progress=True)
    assert outcome.completed == 1, outcome.failures
    err = capfd.readouterr().err
    assert "Warning" not in err and "collision" not in err, err[-500:]
    assert "1/1" in err  # the progress bar itself is there
    run_dir = next((outcome.out / RUNS_DIR).iterdir())  # SUMO's messages: its sumo.log
    assert "collision" in "".join(f.read_text() for f in run_dir.glob("*.log"))  # or run.log


# ---------------------------------------------------------------- Ray glue -----------------

class _FakeRayError(Exception):
    pass


class _FakeRay:
    """Just enough of Ray's API for the executor's bookkeeping (the real Ray is tested in
    test_sweep.py when installed): tasks 'run' when fetched; seed 2 crashes its worker."""

    def __init__(self) -> None:
        import types
        self.exceptions = types.SimpleNamespace(RayError=_FakeRayError)
        self.up = False
        self.init_kwargs: dict = {}
        self.options: dict = {}
        self.cancelled: list = []

    def is_initialized(self) -> bool:
        return self.up

    def init(self, **kwargs) -> None:
        self.up, self.init_kwargs = True, kwargs

    def shutdown(self) -> None:
        self.up = False

    def remote(self, **options):
        self.options = options
        return lambda fn: type("Task", (), {"remote": staticmethod(lambda spec: spec)})()

    def wait(self, refs, num_returns=1, timeout=None):
        return refs[:num_returns], refs[num_returns:]

    def get(self, spec):
        if spec.seed == 2:
            raise _FakeRayError("The worker died unexpectedly (SIGSEGV)")
        return {"run_id": spec.run_id, "status": "completed", "error": None}

    def cancel(self, ref, force=False) -> None:
        self.cancelled.append((ref, force))


def test_ray_executor_records_a_crashed_task_and_cancels_on_interrupt(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from kidl_sumo.sweep import ray_executor
    fake = _FakeRay()
    monkeypatch.setitem(sys.modules, "ray", fake)
    specs = expand(load_sweep(_sweep_toml(tmp_path, RING_DIR / "ring_mixed.sumocfg",
                                          seeds="[1, 2, 3]")))
    results: list[dict] = []
    ray_executor(None)(specs, 2, results.append)
    assert [r["status"] for r in results] == ["completed", "failed", "completed"]
    assert fake.options["max_calls"] == 1 and fake.options["max_retries"] == 0
    assert fake.init_kwargs["_node_ip_address"] == "127.0.0.1" and not fake.up
    record = json.loads((tmp_path / "out" / "failed" / f"{specs[1].run_id}.json").read_text())
    assert "SIGSEGV" in record["error"]

    def interrupt(result: dict) -> None:
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        ray_executor(None)(specs, 2, interrupt)
    assert [(ref.seed, force) for ref, force in fake.cancelled] == [(2, True), (3, True)]
    assert not fake.up
