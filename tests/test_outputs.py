"""The run folder's writers on their own: strict JSON, the writable check, closed parts,
SUMO output pass-through, sumo.log counting, the FCD conversion and the plot's flat memory."""
from __future__ import annotations

import errno
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from kidl_sumo.errors import UserInputError
from kidl_sumo.outputs import (FCD_COLUMNS, FcdParts, PartWriter, SummaryFile, SumoLog,
                               dumps_strict, merge_summary, prepare_run_folder, read_parts,
                               route_sumo_outputs, strict)


def test_strict_json_has_no_bare_nan():
    data = {"a": float("nan"), "b": [float("inf"), 1.5, np.float64("nan")],
            "c": np.int64(3), "d": {"e": -float("inf")}, "f": np.array([1.0, np.nan]),
            "g": Path("/x"), "h": (1, 2)}
    text = dumps_strict(data)
    back = json.loads(text, parse_constant=lambda c: pytest.fail(f"bare {c} in JSON"))
    assert back == {"a": None, "b": [None, 1.5, None], "c": 3, "d": {"e": None},
                    "f": [1.0, None], "g": "/x", "h": [1, 2]}
    assert strict(2.5) == 2.5 and strict(True) is True


def test_summary_file_refreshes_atomically_and_merges_sources(tmp_path):
    path = tmp_path / "summary.json"
    counter = {"n": 0}
    s = SummaryFile(path, {"status": "starting", "mean_speed": float("nan")},
                    refresh_seconds=3600)
    s.add_source(lambda: {"safety": {"collisions": counter["n"]}})
    s.add_source(lambda: 1 / 0)  # a broken source must not lose the summary
    s.write(status="running")
    on_disk = json.loads(path.read_text())
    assert on_disk["status"] == "running" and on_disk["mean_speed"] is None
    assert on_disk["safety"] == {"collisions": 0}
    counter["n"] = 4
    assert not s.maybe_refresh()  # too soon
    s.write(status="completed")
    assert json.loads(path.read_text())["safety"]["collisions"] == 4
    assert [p.name for p in tmp_path.iterdir()] == ["summary.json"]  # no temporaries left
    assert merge_summary({"a": 1}, None, {"b": 2}, {"a": 3}) == {"a": 3, "b": 2}


def _assert_refused(out: Path, *needles: str) -> None:
    with pytest.raises(UserInputError) as info:
        prepare_run_folder(out)
    text = str(info.value)
    assert "\n" not in text
    for n in needles:
        assert n in text, text


def test_run_folder_refusals(tmp_path):
    f = tmp_path / "afile"
    f.write_text("x")
    _assert_refused(f, "exists and is not a folder")
    _assert_refused(f / "sub" / "run", "is a file, not a folder")
    ok = prepare_run_folder(tmp_path / "new" / "run")
    assert ok.is_dir() and list(ok.iterdir()) == []  # the probe is removed


def test_run_folder_full_disk_is_refused(tmp_path, monkeypatch):
    real_write = os.write

    def full(fd, data):
        raise OSError(errno.ENOSPC, "No space left on device")
    monkeypatch.setattr(os, "write", full)
    try:
        _assert_refused(tmp_path / "run", "no space left")
    finally:
        monkeypatch.setattr(os, "write", real_write)
    assert not any((tmp_path / "run").iterdir())


def test_part_writer_writes_closed_parts(tmp_path):
    w = PartWriter(tmp_path / "steps", part_rows=5, part_seconds=3600)
    for k in range(4):
        w.add({"time": np.full(3, 0.1 * k), "id": [f"v{i}" for i in range(3)],
               "raw_accel": np.array([0.5, np.nan, -1.0])})
    w.add(None)
    parts = sorted((tmp_path / "steps").glob("part-*.parquet"))
    assert len(parts) == 2  # 6 rows each time the buffer passed 5; the rest still buffered
    for p in parts:
        assert pq.ParquetFile(p).metadata.num_rows == 6
    w.close()
    df = read_parts(tmp_path / "steps")
    assert len(df) == 12 and w.rows == 12
    assert not list((tmp_path / "steps").glob(".*tmp"))


def test_sumo_outputs_land_in_the_run_folder(tmp_path):
    args, outputs = route_sumo_outputs(
        ["--tripinfo-output", "trips.xml", "--summary-output=sum.xml",
         "--statistic-output", str(tmp_path / "abs.xml"), "--scale", "2",
         "--emission-output", "sub/em.xml"], tmp_path / "run")
    assert args == ["--tripinfo-output", str(tmp_path / "run" / "trips.xml"),
                    "--summary-output", str(tmp_path / "run" / "sum.xml"),
                    "--statistic-output", str(tmp_path / "abs.xml"), "--scale", "2",
                    "--emission-output", str(tmp_path / "run" / "sub" / "em.xml")]
    assert set(outputs) == {"tripinfo-output", "summary-output", "statistic-output",
                            "emission-output"}


def test_sumo_log_counts_warnings(tmp_path):
    log = tmp_path / "sumo.log"
    log.write_text("Loading net-file ... done.\n"
                   "Warning: Vehicle 'a'; collision with vehicle 'b', lane='x', gap=-1.\n"
                   "Warning: Teleporting vehicle 'a'; collision with vehicle 'b'.\n"
                   "Warning: Vehicle 'c' performs emergency braking with decel=9.")
    counter = SumoLog(log)
    counter.count()
    assert counter.warnings == 2  # the last line is not finished yet
    with open(log, "a") as fh:
        fh.write("Warning: Vehicle 'd' performs emergency stop.\n")
    counter.finish()
    d = counter.as_dict()
    assert d["sumo_warnings"] == 4
    assert d["sumo_warning_kinds"] == {"emergency_braking": 1, "emergency_stop": 1,
                                       "teleport": 1, "collision": 2}


CSV_HEADER = ("timestep_time;vehicle_id;vehicle_type;vehicle_speed;vehicle_pos;vehicle_lane;"
              "vehicle_acceleration;vehicle_odometer;vehicle_leaderID;vehicle_leaderSpeed;"
              "vehicle_leaderGap\n")


def test_fcd_parts_convert_sumo_csv(tmp_path):
    """SUMO's CSV rows become closed parts with the runtime's columns; 'no leader' is null;
    x = route position at departure + odometer; a half-written last line waits."""
    fcd = FcdParts(tmp_path / "fcd", None, part_seconds=3600, x_offsets={"b": 100.0})
    with open(fcd.csv, "w") as fh:
        fh.write(CSV_HEADER)
        fh.write("0.00;a;car;0.00;5.00;e_0;0.00;0.00;;-1;-1\n")
        fh.write("0.00;b;car;1.50;2.00;f_0;0.10;0.00;a;0.00;3.00\n")
        fh.write("0.10;a;car;0.2")  # SUMO is still writing this row
    fcd.mark_ready()
    assert fcd.convert(final=False) == 2
    with open(fcd.csv, "a") as fh:
        fh.write("0;5.02;e_0;2.00;0.02;;-1;-1\n")
    fcd.close()
    df = read_parts(tmp_path / "fcd")
    assert tuple(df.columns) == FCD_COLUMNS
    assert fcd.parts == 2 and len(df) == 3 and not fcd.csv.exists()
    a = df[df["id"] == "a"]
    assert a["leader"].isna().all() and a["gap"].isna().all()
    assert np.allclose(a["x"], [5.0, 5.02])  # no offset known: its first lane position
    b = df[df["id"] == "b"].iloc[0]
    assert b["leader"] == "a" and b["gap"] == 3.0 and b["x"] == 100.0
    assert math.isclose(fcd.as_dict()["mean_speed"], (0 + 1.5 + 0.2) / 3)


def test_time_space_plot_memory_is_flat(tmp_path):
    """The plot reads only what it draws: peak RSS for 4x the rows grows by far less than
    the extra data (measured in fresh processes)."""
    import pyarrow as pa
    rng = np.random.default_rng(0)
    sizes = {"small": 1_000_000, "large": 4_000_000}
    for name, n in sizes.items():
        folder = tmp_path / name
        folder.mkdir()
        per = 500_000
        for k in range(n // per):
            t = np.repeat(np.arange(k * 500, (k + 1) * 500) * 0.1, per // 500)
            pq.write_table(pa.table({
                "time": t, "id": pa.array([f"v{i % 1000}" for i in range(per)]),
                "x": rng.random(per) * 1000, "speed": rng.random(per) * 30,
                "lane": pa.array(["e_0"] * per), "pos": rng.random(per)}),
                folder / f"part-{k:05d}.parquet")
    code = ("import resource,sys; from kidl_sumo.plots import time_space_diagram as f;"
            "f(sys.argv[1], sys.argv[2]);"
            "print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)")
    rss = {}
    for name in sizes:
        proc = subprocess.run([sys.executable, "-c", code, str(tmp_path / name),
                               str(tmp_path / f"{name}.png")], capture_output=True, text=True,
                              timeout=300, env={**os.environ, "PYTHONPATH": str(
                                  Path(__file__).resolve().parents[1])})
        assert proc.returncode == 0, proc.stderr
        rss[name] = int(proc.stdout.strip()) / 1024  # [MB]
    extra_data_mb = (sizes["large"] - sizes["small"]) * 40 / 1e6  # ~40 bytes a row in memory
    assert rss["large"] - rss["small"] < 0.25 * extra_data_mb, rss


def test_a_rerun_into_the_same_folder_never_mixes_parts(tmp_path):
    first = PartWriter(tmp_path / "steps", part_rows=1, part_seconds=3600)
    for k in range(3):
        first.add({"time": [0.1 * k], "id": ["old"]})
    second = PartWriter(tmp_path / "steps", part_rows=1, part_seconds=3600)
    second.add({"time": [0.0], "id": ["new"]})
    second.close()
    assert read_parts(tmp_path / "steps")["id"].tolist() == ["new"]
