"""A run's outputs survive any death, and `kidl-sumo run` is scriptable (real SUMO, real
processes): kill -9 and SIGTERM mid-run, stdout one strict JSON document, SUMO's messages in
sumo.log, SUMO's output options in the run folder, the FCD period."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from conftest import read_json, write_ring_scenario
from kidl_sumo.outputs import read_fcd, read_parts

pytestmark = pytest.mark.sumo
ROOT = Path(__file__).resolve().parents[1]


def _env() -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": str(ROOT)}


def _cli(*args: str, timeout: float = 180) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "kidl_sumo.cli", *args], capture_output=True,
                          text=True, timeout=timeout, env=_env())


def _strict_load(text: str):
    return json.loads(text, parse_constant=lambda c: pytest.fail(f"bare {c} in JSON"))


def _start(cfg: Path, out: Path) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "kidl_sumo.cli", "run", str(cfg), "--out",
                             str(out), "--no-progress"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=_env())


def _wait_for_parts(proc: subprocess.Popen, out: Path, timeout: float = 120) -> None:
    """Until summary.json says running (refreshed at least once after the start) and FCD and
    kidl_steps each have a closed part."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        assert proc.poll() is None, proc.communicate()
        try:
            on_disk = read_json(out / "summary.json")
            running = on_disk.get("status") == "running" and on_disk.get("steps", 0) > 0
        except (OSError, ValueError):
            running = False
        if (running and list((out / "fcd").glob("part-*.parquet"))
                and list((out / "kidl_steps").glob("part-*.parquet"))):
            return
        time.sleep(0.2)
    proc.kill()
    pytest.fail("no summary.json / closed parts appeared while the run went on")


@pytest.fixture
def long_ring(tmp_path, ring_edges):
    """A ring that runs far longer than any test waits."""
    return write_ring_scenario(tmp_path / "s", ring_edges, n=22, kidl_every=2, model_ref="idm",
                               end=20000.0)


def _check_parts_readable(out: Path) -> None:
    for folder in ("fcd", "kidl_steps"):
        parts = sorted((out / folder).glob("part-*.parquet"))
        assert parts, folder
        for p in parts:
            assert pq.ParquetFile(p).metadata.num_rows > 0
    fcd = read_parts(out / "fcd")
    steps = read_parts(out / "kidl_steps")
    assert fcd["time"].max() > 0 and np.isfinite(fcd["speed"]).all()
    assert set(steps["id"]) == {f"v{i:02d}" for i in range(0, 22, 2)}  # KIDL ones only


def test_kill_9_leaves_summary_and_closed_parts(long_ring, tmp_path):
    out = tmp_path / "run"
    proc = _start(long_ring, out)
    _wait_for_parts(proc, out)
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    summary = _strict_load((out / "summary.json").read_text())
    assert summary["status"] == "running" and summary["steps"] > 0
    _check_parts_readable(out)


def test_sigterm_ends_like_ctrl_c(long_ring, tmp_path):
    out = tmp_path / "run"
    proc = _start(long_ring, out)
    _wait_for_parts(proc, out)
    proc.send_signal(signal.SIGTERM)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 143, stderr
    assert "Traceback" not in stderr
    printed = _strict_load(stdout)
    on_disk = _strict_load((out / "summary.json").read_text())
    assert printed["status"] == on_disk["status"] == "interrupted"
    assert on_disk["signal"] == "SIGTERM"
    assert not (out / "fcd" / "fcd.csv").exists()  # everything converted into parts
    _check_parts_readable(out)
    fcd = read_parts(out / "fcd")
    assert abs(fcd["time"].max() - on_disk["sim_seconds"]) < 1.0  # nothing lost at the end


def test_stdout_is_one_strict_json_document_and_sumo_talks_to_its_log(tmp_path, ring_edges):
    """Colliding vehicles make SUMO warn: the warnings land in sumo.log and are counted, the
    terminal gets none; stdout parses as exactly one JSON document (`| jq` works)."""
    cfg = write_ring_scenario(tmp_path / "s", ring_edges, n=30, kidl_every=1,
                              model_ref="idm", end=5.0)
    rou = cfg.with_name("ring.rou.xml")
    # a vehicle inserted on top of v00: SUMO warns about the collision
    rou.write_text(rou.read_text().replace(
        "</routes>", '<vehicle id="dup" type="sumo_idm" route="r0" depart="0" departPos="1" '
                     'departSpeed="0" insertionChecks="none"/></routes>'))
    out = tmp_path / "run"
    proc = _cli("run", str(cfg), "--out", str(out), "--no-progress",
                "--sumo-arg=--tripinfo-output=trips.xml",
                "--sumo-arg=--statistic-output", "--sumo-arg=stats.xml")
    assert proc.returncode == 0, proc.stderr
    summary = _strict_load(proc.stdout)  # one document, nothing else on stdout
    assert summary == _strict_load((out / "summary.json").read_text())
    assert summary["status"] == "completed"
    assert "Warning" not in proc.stderr
    log_text = (out / "sumo.log").read_text()
    assert summary["sumo_warnings"] == log_text.count("Warning:") > 0
    assert summary["sumo_warning_kinds"]["collision"] > 0
    assert (out / "trips.xml").stat().st_size > 0 and (out / "stats.xml").stat().st_size > 0
    assert summary["outputs"]["sumo:tripinfo-output"] == str(out / "trips.xml")
    assert summary["outputs"]["sumo:statistic-output"] == str(out / "stats.xml")


def test_fcd_columns_and_raw_accel(tmp_path, ring_edges):
    cfg = write_ring_scenario(tmp_path / "s", ring_edges, n=12, kidl_every=2,
                              model_ref="idm", end=10.0)
    proc = _cli("run", str(cfg), "--out", str(tmp_path / "run"), "--no-progress")
    assert proc.returncode == 0, proc.stderr
    from kidl_sumo.runner import FCD_COLUMNS
    fcd = read_fcd(tmp_path / "run")
    assert tuple(fcd.columns[:len(FCD_COLUMNS)]) == FCD_COLUMNS
    kidl = fcd[(fcd["vtype"] == "kidl") & (fcd["time"] > 0.15)]
    assert kidl["raw_accel"].notna().all()
    assert fcd[fcd["vtype"] == "sumo_idm"]["raw_accel"].isna().all()
    # x is the route position: it grows by what the vehicle drove (ballistic update)
    v = fcd[fcd["id"] == "v03"].sort_values("time")
    dx = np.diff(v["x"].to_numpy())
    speed = v["speed"].to_numpy()
    assert np.allclose(dx, 0.05 * (speed[1:] + speed[:-1]), atol=1e-5)
    assert v["x"].iloc[0] == v["pos"].iloc[0]  # departs on its route's first edge
    assert (tmp_path / "run" / "time_space.png").stat().st_size > 10_000


@pytest.mark.parametrize("period", ["nan", "0", "-1", "inf"])
def test_bad_fcd_period_is_refused(tmp_path, ring_edges, period):
    cfg = write_ring_scenario(tmp_path / "s", ring_edges, n=4, kidl_every=1,
                              model_ref="idm", end=2.0)
    proc = _cli("run", str(cfg), "--out", str(tmp_path / "o"), f"--fcd-period={period}")
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("kidl-sumo")]
    assert len(lines) == 1 and "--fcd-period" in lines[0]
    assert proc.stdout == ""
    assert not (tmp_path / "o").exists()  # refused before anything was written


def test_fcd_period_longer_than_the_run_gives_null_statistics(tmp_path, ring_edges):
    cfg = write_ring_scenario(tmp_path / "s", ring_edges, n=4, kidl_every=1,
                              model_ref="idm", end=3.0)
    rou = cfg.with_name("ring.rou.xml")
    rou.write_text(rou.read_text().replace('depart="0"', 'depart="0.5"'))
    proc = _cli("run", str(cfg), "--out", str(tmp_path / "o"), "--fcd-period", "100")
    assert proc.returncode == 0, proc.stderr
    summary = _strict_load(proc.stdout)
    assert summary["status"] == "completed" and summary["fcd_rows"] == 0
    assert summary["mean_speed"] is None and summary["speed_std"] is None


def test_model_is_loaded_once(tmp_path, ring_edges, idm_model_path):
    """--model is read from disk once per run (it used to be loaded and probed twice)."""
    cfg = write_ring_scenario(tmp_path / "s", ring_edges, n=4, kidl_every=1,
                              model_ref="idm", end=1.0)
    code = ("import sys, kidl_sumo.model as m\n"
            "calls = []\n"
            "real = m.load_model\n"
            "m.load_model = lambda *a, **k: (calls.append(a[0]), real(*a, **k))[1]\n"
            "from kidl_sumo.runner import RunConfig, run_scenario\n"
            f"run_scenario(RunConfig(sumocfg={str(cfg)!r}, out={str(tmp_path / 'o')!r}, "
            f"model={str(idm_model_path)!r}, plots=False))\n"
            "print(len(calls))\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120, env=_env())
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip().splitlines()[-1] == "1"


def test_kidl_vtypes_choose_the_driven_vehicles(tmp_path, ring_edges, idm_model_path):
    cfg = write_ring_scenario(tmp_path / "s", ring_edges, n=6, kidl_every=2,
                              model_ref="idm", end=1.0)
    counts = {}
    for which in ("none", "kidl,sumo_idm", "passenger"):
        proc = _cli("run", str(cfg), "--out", str(tmp_path / which), "--no-progress",
                    "--no-plot", "--kidl-vtypes", which, "--model", str(idm_model_path))
        assert proc.returncode == 0, proc.stderr
        counts[which] = _strict_load(proc.stdout)["vehicles_controlled"]
    # the ring's vTypes have the default vClass passenger
    assert counts == {"none": 0, "kidl,sumo_idm": 6, "passenger": 6}


def test_traci_backend_matches_libsumo_and_keeps_stdout_clean(tmp_path, ring_edges):
    """The TraCI backend (what --gui uses, here headless) drives the same trajectories; traci's
    own prints ('Retrying in 1 seconds') do not reach stdout."""
    cfg = write_ring_scenario(tmp_path / "s", ring_edges, n=8, kidl_every=2,
                              model_ref="idm", end=5.0)
    code = ("import sys\n"
            "from kidl_sumo.cli import main\n"
            "import kidl_sumo.runner as r\n"
            "real = r.RunConfig\n"
            "r.RunConfig = lambda *a, **k: real(*a, **{**k, 'backend': 'traci'})\n"
            "sys.exit(main(sys.argv[1:]))\n")
    proc = subprocess.run([sys.executable, "-c", code, "run", str(cfg), "--out",
                           str(tmp_path / "traci"), "--no-progress", "--no-plot"],
                          capture_output=True, text=True, timeout=180, env=_env())
    assert proc.returncode == 0, proc.stderr
    assert _strict_load(proc.stdout)["status"] == "completed"
    ref = _cli("run", str(cfg), "--out", str(tmp_path / "libsumo"), "--no-progress",
               "--no-plot")
    assert ref.returncode == 0, ref.stderr
    a, b = read_fcd(tmp_path / "traci"), read_fcd(tmp_path / "libsumo")
    assert len(a) == len(b) > 0
    assert np.abs(a["speed"].to_numpy() - b["speed"].to_numpy()).max() < 1e-9
