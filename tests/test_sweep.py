"""Sweeps: TOML config, KIDL-share rewriting, the per-run scenario copy, resumability after a
SIGKILL, the what-if report, and the Ray executor against local processes."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import sumolib
from lxml import etree

from kidl_sumo.errors import UserInputError
from kidl_sumo.sweep import (RESULTS_FILE, RUNS_DIR, expand, kidl_share_of, load_sweep,
                             prepare_scenario, run_sweep, set_kidl_share)

ROOT = Path(__file__).resolve().parents[1]
RING_MIXED = ROOT / "scenarios" / "ring" / "ring_mixed.sumocfg"


def _toml(tmp: Path, body: str, name: str = "s.toml") -> Path:
    p = tmp / name
    p.write_text(body)
    return p


def _ring_sweep(tmp: Path, shares: str = "[0.0, 1.0]", seeds: str = "[1, 2]",
                end: float = 5.0) -> Path:
    return _toml(tmp, f"""
[sweep]
name = "t"
out = "out"
end = {end}
jobs = 1

[grid]
scenario = ["{RING_MIXED}"]
kidl_share = {shares}
seed = {seeds}

[measure]
edges = ["ring_230_0", "ring_230_1"]
""")


# ---------------------------------------------------------------- config and grid -----------

def test_load_and_expand(tmp_path: Path) -> None:
    cfg = load_sweep(_toml(tmp_path, f"""
[sweep]
end = 30
[grid]
scenario = ["{RING_MIXED}"]
kidl_share = [0, 0.5]
scale = [1.0, 1.5]
seed = [1, 2, 3]
[grid.sumo]
"lanechange.duration" = [0, 2]
[measure]
edges = ["ring_230_0"]
warmup = 5
"""))
    assert cfg.out == tmp_path / "runs/sweeps/s"  # relative to the TOML
    specs = expand(cfg)
    assert len(specs) == 2 * 2 * 3 * 2
    assert len({s.run_id for s in specs}) == len(specs)
    assert specs == expand(load_sweep(tmp_path / "s.toml"))  # stable ids
    assert specs[0].sumo_options == (("lanechange.duration", "0"),)
    assert {s.failsafe for s in specs} == {"scenario"}  # each vType's kidl.failsafe


def test_run_id_follows_the_model_file_content(tmp_path: Path) -> None:
    model = tmp_path / "m.pt"
    model.write_bytes(b"one")
    toml = _toml(tmp_path, f'[grid]\nscenario = ["{RING_MIXED}"]\nmodel = ["m.pt"]\n')
    first = expand(load_sweep(toml))[0].run_id
    assert expand(load_sweep(toml))[0].run_id == first
    model.write_bytes(b"two")
    assert expand(load_sweep(toml))[0].run_id != first


def test_failsafe_grid(tmp_path: Path) -> None:
    cfg = load_sweep(_toml(tmp_path, f'[grid]\nscenario = ["{RING_MIXED}"]\n'
                                     'failsafe = ["none", "sumo-safe"]\n'))
    specs = expand(cfg)
    assert [s.failsafe for s in specs] == ["none", "sumo-safe"]
    assert "sumo-safe" in specs[1].run_id and specs[1].params()["failsafe"] == "sumo-safe"


@pytest.mark.parametrize("body,rule", [
    ("[grid]\n", "at least one"),
    (f'[grid]\nscenario = ["{RING_MIXED}"]\nkidl_share = [1.5]\n', "outside [0, 1]"),
    (f'[grid]\nscenario = ["{RING_MIXED}"]\nshare = [0.5]\n', "unknown [grid]"),
    ("[sweeep]\n", "unknown table"),
    (f'[grid]\nscenario = ["{RING_MIXED}"]\nfailsafe = ["maybe"]\n', "not one of"),
    ("[grid\n", "malformed TOML"),
])
def test_bad_sweep_files(tmp_path: Path, body: str, rule: str) -> None:
    with pytest.raises(UserInputError, match=rule.replace("[", r"\[").replace("]", r"\]")):
        load_sweep(_toml(tmp_path, body))


def test_set_kidl_share_both_forms() -> None:
    nested = etree.fromstring(
        '<routes><vTypeDistribution id="d">'
        '<vType id="k1" probability="1"><param key="kidl.model" value="default"/></vType>'
        '<vType id="k2" probability="3"><param key="kidl.model" value="idm"/></vType>'
        '<vType id="s" probability="5"/></vTypeDistribution>'
        '<vType id="a"><param key="kidl.model" value="default"/></vType><vType id="b"/>'
        '<vTypeDistribution id="e" vTypes="a b" probabilities="0.1 0.9"/>'
        '<vTypeDistribution id="only_sumo"><vType id="c"/></vTypeDistribution></routes>')
    tree = etree.ElementTree(nested)
    assert set_kidl_share([tree], 0.4) == 2
    d = {vt.get("id"): float(vt.get("probability")) for vt in nested.iter("vType")
         if vt.get("probability")}
    assert d["k1"] == pytest.approx(0.1) and d["k2"] == pytest.approx(0.3)
    assert d["s"] == pytest.approx(0.6)
    e = nested.find("vTypeDistribution[@id='e']")
    assert [float(x) for x in e.get("probabilities").split()] == pytest.approx([0.4, 0.6])


def test_set_vtype_shares() -> None:
    root = etree.fromstring(
        '<routes><vTypeDistribution id="p">'
        '<vType id="cautious" probability="1"/><vType id="normal" probability="3"/>'
        '<vType id="aggressive" probability="1"/></vTypeDistribution></routes>')
    from kidl_sumo.sweep import set_vtype_shares
    assert set_vtype_shares([etree.ElementTree(root)], {"aggressive": 0.6}, "x") == 1
    p = {vt.get("id"): float(vt.get("probability")) for vt in root.iter("vType")}
    assert p == pytest.approx({"cautious": 0.1, "normal": 0.3, "aggressive": 0.6})
    with pytest.raises(UserInputError, match="in no vTypeDistribution"):
        set_vtype_shares([etree.ElementTree(root)], {"reckless": 0.1}, "x")


def test_vtype_share_grid(tmp_path: Path) -> None:
    prof = ROOT / "scenarios" / "ring" / "ring_profiles.sumocfg"
    cfg = load_sweep(_toml(tmp_path, f"""
[grid]
scenario = ["{prof}"]
[grid.vtype_share]
kidl_aggressive = [0.0, 0.5]
"""))
    specs = expand(cfg)
    assert [s.vtype_shares for s in specs] == [(("kidl_aggressive", 0.0),),
                                               (("kidl_aggressive", 0.5),)]
    prepare_scenario(specs[1], tmp_path / "run")
    rou = next((tmp_path / "run" / "scenario").glob("*.rou.xml"))
    p = {vt.get("id"): float(vt.get("probability"))
         for vt in etree.parse(str(rou)).getroot().iter("vType")}
    assert p == pytest.approx({"kidl_cautious": 0.25, "kidl_normal": 0.25,
                               "kidl_aggressive": 0.5})


def test_prepare_scenario_copy_loads_in_sumo(tmp_path: Path) -> None:
    cfg = load_sweep(_ring_sweep(tmp_path, shares="[0.25]", seeds="[7]"))
    spec = expand(cfg)[0]
    sumocfg, args = prepare_scenario(spec, tmp_path / "run")
    rous = list((tmp_path / "run" / "scenario").glob("*.rou.xml"))
    assert kidl_share_of(rous) == pytest.approx(0.25)
    assert kidl_share_of([ROOT / "scenarios" / "ring" / "ring_mixed.rou.xml"]) == 0.5
    proc = subprocess.run([sumolib.checkBinary("sumo"), "-c", str(sumocfg), *args,
                           "--end", "2", "--no-step-log", "true"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr


def test_share_on_a_scenario_without_mix_is_refused(tmp_path: Path) -> None:
    ring = ROOT / "scenarios" / "ring" / "ring.sumocfg"
    cfg = load_sweep(_toml(tmp_path, f'[grid]\nscenario = ["{ring}"]\nkidl_share = [0.5]\n'))
    with pytest.raises(UserInputError, match="no vTypeDistribution mixing"):
        prepare_scenario(expand(cfg)[0], tmp_path / "run")


# ---------------------------------------------------------------- resumability ---------------

def _finished(out: Path) -> dict[str, dict]:
    res = {}
    for d in (out / RUNS_DIR).glob("*"):
        s = json.loads((d / "summary.json").read_text())
        res[d.name] = {"pid": s["sweep"]["executed_pid"],
                       "mtime": (d / "summary.json").stat().st_mtime_ns}
    return res


def _wait_group_gone(pgid: int, timeout: float) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            os.killpg(pgid, 0)
        except ProcessLookupError:
            return
        time.sleep(0.2)
    os.killpg(pgid, signal.SIGKILL)


@pytest.mark.sumo
def test_sweep_killed_midway_resumes_every_run_exactly_once(tmp_path: Path) -> None:
    toml = _ring_sweep(tmp_path, shares="[0.0, 1.0]", seeds="[1, 2]")
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "kidl_sumo.cli", "sweep", str(toml), "--no-progress"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and not (out / RUNS_DIR).is_dir():
            time.sleep(0.1)
        while time.monotonic() < deadline and len(list((out / RUNS_DIR).glob("*"))) < 1:
            time.sleep(0.1)
        os.kill(proc.pid, signal.SIGKILL)  # the sweep process only; its worker is orphaned
        proc.wait(timeout=10)
        before = _finished(out)
        assert 1 <= len(before) < 4, "kill came too late to test a resume"
        assert not (out / RESULTS_FILE).exists()
        resumed = subprocess.run(cmd, capture_output=True, text=True, timeout=240)
        assert resumed.returncode == 0, resumed.stderr[-2000:]
        assert f"{len(before)} already finished" in resumed.stdout or \
            "already finished" in resumed.stdout
    finally:
        _wait_group_gone(proc.pid, 60)
    df = pd.read_parquet(out / RESULTS_FILE)
    ids = [s.run_id for s in expand(load_sweep(toml))]
    assert sorted(df["run_id"]) == sorted(ids)  # every run, exactly once
    assert (df["status"] == "completed").all()
    assert df["segment_left"].notna().all()  # the edgeData output was written and read
    after = _finished(out)
    assert sorted(after) == sorted(ids)
    for rid, info in before.items():  # finished runs were not run again
        assert after[rid] == info
    assert not list((out / ".tmp").glob("*"))  # no attempt left behind
    # a third call finds everything done
    again = run_sweep(load_sweep(toml), progress=False)
    assert again.skipped == 4 and again.completed == 0


# ---------------------------------------------------------------- what-if report ------------

def test_whatif_report(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    from kidl_sumo.whatif import whatif_report
    rows = [{"run_id": f"r{i}", "index": i, "scenario": "/x/i80.sumocfg", "model": "scenario",
             "scale": 1.0, "seed": seed, "kidl_share": share, "status": "completed",
             "throughput_vph": 8000 + 1000 * share + seed, "mean_speed": 15 + share,
             "speed_std": 9 - share, "travel_time": 35 - 5 * share, "collisions": 0}
            for i, (share, seed) in enumerate((s, k) for s in (0.0, 0.5, 1.0) for k in (1, 2))]
    (tmp_path / "runs").mkdir()
    pd.DataFrame(rows).to_parquet(tmp_path / RESULTS_FILE)
    rep = whatif_report(tmp_path)
    md = rep.markdown.read_text()
    assert "| 0.50 | 2 | 8501.50 ± 0.71 |" in md
    assert rep.figure.stat().st_size > 10_000
    assert len(rep.aggregated) == 3
    from kidl_sumo.cli import main
    assert main(["whatif", str(tmp_path)]) == 0
    assert "KIDL share" in capsys.readouterr().out


def test_whatif_on_a_non_sweep_folder(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    from kidl_sumo.cli import main
    assert main(["whatif", str(tmp_path)]) == 2
    assert "not a sweep folder" in capsys.readouterr().err


# ---------------------------------------------------------------- Ray -----------------------

COMPARED = ["run_id", "kidl_share", "seed", "status", "steps", "vehicles_total",
            "vehicles_controlled", "collisions", "teleports", "mean_speed", "speed_std",
            "min_gap", "throughput_vph"]


def test_ray_missing_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    from kidl_sumo.sweep import ray_executor
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray -> ImportError
    with pytest.raises(UserInputError, match=r"pip install 'kidl-sumo\[ray\]'"):
        ray_executor(None)


@pytest.mark.slow
@pytest.mark.sumo
def test_ray_executor_matches_local_processes(tmp_path: Path) -> None:
    pytest.importorskip("ray")
    from kidl_sumo.sweep import ray_executor
    cfg = load_sweep(_ring_sweep(tmp_path, shares="[0.0, 0.5, 1.0]", seeds="[3]"))
    cfg.out = tmp_path / "local"
    local = run_sweep(cfg, jobs=2, progress=False)
    cfg.out = tmp_path / "ray"
    ray_out = run_sweep(cfg, jobs=2, executor=ray_executor(None), progress=False)
    assert local.completed == ray_out.completed == 3
    a = pd.read_parquet(local.results)[COMPARED]
    b = pd.read_parquet(ray_out.results)[COMPARED]
    pd.testing.assert_frame_equal(a, b)


def test_sweep_over_a_scenario_with_its_own_model_file(tmp_path: Path) -> None:
    """A kidl.model path inside the scenario's folder stays allowed in the per-run copy (the
    copy names it by absolute path, outside the copy's folder: the sweep vouches for the
    original scenario folder)."""
    import shutil
    scen = tmp_path / "scen"
    scen.mkdir()
    net = ROOT / "networks" / "ring_230.net.xml"
    shutil.copy(ROOT / "models" / "kidl.pt", scen / "mine.pt")
    routes = (RING_MIXED.parent / "ring_mixed.rou.xml").read_text().replace(
        'value="default"', 'value="mine.pt"')
    (scen / "ring_mixed.rou.xml").write_text(routes)
    cfg_text = RING_MIXED.read_text().replace("../../networks/ring_230.net.xml", str(net))
    (scen / "ring_mixed.sumocfg").write_text(cfg_text)
    toml = _ring_sweep(tmp_path, shares="[1.0]", seeds="[1]").read_text().replace(
        str(RING_MIXED), str(scen / "ring_mixed.sumocfg"))
    res = run_sweep(load_sweep(_toml(tmp_path, toml, "own.toml")), progress=False)
    assert (res.completed, res.failed) == (1, 0), res.failures
    table = pd.read_parquet(res.results)
    assert table["vehicles_controlled"].iloc[0] > 0
