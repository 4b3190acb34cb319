"""Every bad input gets one clear line naming the file and the rule, exit code 2, no traceback."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from conftest import write_ring_scenario
from kidl_sumo.model import Domain, build_metadata

pytestmark = pytest.mark.sumo


def _cli(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "kidl_sumo.cli", *args], capture_output=True,
                          text=True, cwd=cwd, timeout=120)


def _assert_one_line_error(proc: subprocess.CompletedProcess, *needles: str) -> None:
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr
    lines = [ln for ln in proc.stderr.strip().splitlines() if ln.startswith("kidl-sumo")]
    assert len(lines) == 1, proc.stderr
    for needle in needles:
        assert needle in lines[0], lines[0]


class WrongShape(torch.nn.Module):
    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return x[:, :2]


class NaNOut(torch.nn.Module):
    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.where(x[:, 1] > 50.0, torch.full_like(x[:, 0], float("nan")), x[:, 0] * 0)


def _save_raw(module: torch.nn.Module, path: Path, metadata: bool = True) -> Path:
    extra = {"kidl.json": __import__("json").dumps(
        build_metadata(name="bad", domain=Domain()))} if metadata else {}
    torch.jit.save(torch.jit.script(module), str(path), _extra_files=extra)
    return path


@pytest.fixture
def ring_cfg(tmp_path, ring_edges):
    return write_ring_scenario(tmp_path / "s", ring_edges, n=4, kidl_every=1, model_ref="idm",
                               end=2.0)


def test_missing_sumocfg(tmp_path):
    _assert_one_line_error(_cli("run", str(tmp_path / "nope.sumocfg")), "nope.sumocfg",
                           "not found")


def test_malformed_sumocfg(tmp_path):
    bad = tmp_path / "bad.sumocfg"
    bad.write_text("<configuration><input>")
    _assert_one_line_error(_cli("run", str(bad)), "bad.sumocfg", "malformed")


def test_missing_net_and_route_files(ring_cfg):
    text = ring_cfg.read_text()
    ring_cfg.write_text(text.replace("ring.rou.xml", "gone.rou.xml"))
    _assert_one_line_error(_cli("run", str(ring_cfg)), "route file gone.rou.xml not found")
    ring_cfg.write_text(text.replace("ring_230.net.xml", "gone.net.xml"))
    _assert_one_line_error(_cli("run", str(ring_cfg)), "net file gone.net.xml not found")


def test_sumo_error_text_is_shown(ring_cfg):
    rou = ring_cfg.with_name("ring.rou.xml")
    rou.write_text(rou.read_text().replace('edges="ring_230_0', 'edges="no_such_edge', 1))
    proc = _cli("run", str(ring_cfg), "--out", str(ring_cfg.parent / "o"))
    _assert_one_line_error(proc, "SUMO failed to load", "no_such_edge")


def test_model_file_missing(ring_cfg, tmp_path):
    _assert_one_line_error(_cli("run", str(ring_cfg), "--model", str(tmp_path / "x.pt")),
                           "x.pt", "model file not found")


def test_model_unreadable(ring_cfg, tmp_path):
    junk = tmp_path / "junk.pt"
    junk.write_bytes(b"not a torchscript archive at all")
    _assert_one_line_error(_cli("run", str(ring_cfg), "--model", str(junk)), "junk.pt",
                           "not a readable TorchScript file")


def test_model_wrong_shape(ring_cfg, tmp_path):
    path = _save_raw(WrongShape(), tmp_path / "shape.pt")
    _assert_one_line_error(_cli("run", str(ring_cfg), "--model", str(path)), "shape.pt",
                           "wrong output shape")


def test_model_nan_output(ring_cfg, tmp_path):
    path = _save_raw(NaNOut(), tmp_path / "nan.pt")
    _assert_one_line_error(_cli("inspect", str(path), "--check"), "nan.pt", "non-finite output")


def test_model_missing_metadata(ring_cfg, tmp_path):
    path = _save_raw(NaNOut(), tmp_path / "nometa.pt", metadata=False)
    _assert_one_line_error(_cli("run", str(ring_cfg), "--model", str(path)), "nometa.pt",
                           "missing metadata")


def test_vtype_names_missing_model(ring_cfg):
    rou = ring_cfg.with_name("ring.rou.xml")
    rou.write_text(rou.read_text().replace('value="idm"', 'value="models/ghost.pt"'))
    _assert_one_line_error(_cli("run", str(ring_cfg), "--out", str(ring_cfg.parent / "o")),
                           "vType kidl", "ghost.pt", "missing model")


def test_inspect_prints_card(idm_model_path):
    proc = _cli("inspect", str(idm_model_path))
    assert proc.returncode == 0, proc.stderr
    assert "model:         idm" in proc.stdout and "v0=30" in proc.stdout


def test_sumo_load_error_from_additional_file_is_quoted(ring_cfg):
    """Errors SUMO only prints to its stderr (not its error log) still reach the one line."""
    (ring_cfg.parent / "bad.add.xml").write_text(
        '<additional><edgeData id="dump" file="dump.xml" begin="100"/></additional>')
    ring_cfg.write_text(ring_cfg.read_text().replace(
        "</input>", '<additional-files value="bad.add.xml"/></input>'))
    proc = _cli("run", str(ring_cfg), "--out", str(ring_cfg.parent / "o"))
    _assert_one_line_error(proc, "SUMO failed to load", "End before or at begin")


# -- the run folder: refused in one line before SUMO starts ---------------------------------
@pytest.fixture
def broken_for_sumo(ring_cfg):
    """A scenario SUMO itself would refuse: an --out error proves it came first."""
    rou = ring_cfg.with_name("ring.rou.xml")
    rou.write_text(rou.read_text().replace('edges="ring_230_0', 'edges="no_such_edge', 1))
    return ring_cfg


def _assert_out_refused(proc: subprocess.CompletedProcess, *needles: str) -> None:
    _assert_one_line_error(proc, "--out", *needles)
    assert "SUMO" not in proc.stderr  # SUMO never started
    assert proc.stdout == ""


def test_out_is_an_existing_file(broken_for_sumo, tmp_path):
    f = tmp_path / "taken"
    f.write_text("keep me")
    _assert_out_refused(_cli("run", str(broken_for_sumo), "--out", str(f)),
                        "exists and is not a folder")
    assert f.read_text() == "keep me"


def test_out_under_a_file(broken_for_sumo, tmp_path):
    f = tmp_path / "taken"
    f.write_text("x")
    _assert_out_refused(_cli("run", str(broken_for_sumo), "--out", str(f / "a" / "run")),
                        "is a file, not a folder")


def _mount_tmpfs(path: Path, options: str) -> None:
    path.mkdir(parents=True, exist_ok=True)
    proc = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(path)],
                          capture_output=True, text=True)
    if proc.returncode != 0:
        pytest.skip(f"needs root to mount a tmpfs ({proc.stderr.strip()}); "
                    "test_outputs.py covers this refusal without a mount")


@pytest.fixture
def mounts():
    made: list[Path] = []
    yield made
    for m in reversed(made):
        subprocess.run(["umount", "-l", str(m)], capture_output=True)


def test_out_read_only(broken_for_sumo, tmp_path, mounts):
    ro = tmp_path / "ro"
    _mount_tmpfs(ro, "ro,size=1m")
    mounts.append(ro)
    _assert_out_refused(_cli("run", str(broken_for_sumo), "--out", str(ro / "run")),
                        "read-only")
    _assert_out_refused(_cli("run", str(broken_for_sumo), "--out", str(ro)), "read-only")


def test_out_on_a_full_disk(broken_for_sumo, tmp_path, mounts):
    full = tmp_path / "full"
    _mount_tmpfs(full, "size=256k")
    mounts.append(full)
    (full / "run").mkdir()
    fd = os.open(full / "filler", os.O_WRONLY | os.O_CREAT)
    try:
        while os.write(fd, b"\0" * 4096):
            pass
    except OSError:
        pass
    finally:
        os.close(fd)
    _assert_out_refused(_cli("run", str(broken_for_sumo), "--out", str(full / "run")),
                        "no space left")


def test_bad_vtype_selector_and_end(ring_cfg, tmp_path):
    _assert_one_line_error(_cli("run", str(ring_cfg), "--out", str(tmp_path / "o"),
                                "--end", "nan"), "--end")
    _assert_one_line_error(_cli("run", str(ring_cfg), "--out", str(tmp_path / "o"),
                                "--kidl-vtypes", "none,kidl"), "kidl_vtypes")
