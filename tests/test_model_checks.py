"""Model outputs checked on every call; model files are code: checked before they run.

Each test here fails on commit 1bed3f3 (NaN passed silently, [N,1] and raising forwards were
tracebacks, ``inspect`` ran the forward, no operator allowlist, no ``.pt2`` format).
"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from conftest import ROOT, ConstantAccel
from kidl_sumo.errors import UserInputError
from kidl_sumo.model import (Domain, ModelContractError, ModelOutputError, build_metadata,
                             load_model, read_card, save_model)


class NaNForMidGaps(torch.nn.Module):
    """Finite on the 9x9x9 load probe (no probe gap in (1, 12) m), NaN for 1 < s < 12 m."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        s = x[:, 1]
        bad = (s > 1.0) & (s < 12.0)
        return torch.where(bad, torch.full_like(s, float("nan")), torch.zeros_like(s))


class ColumnOutsideProbe(torch.nn.Module):
    """[N] on the probe batch (729 rows), [N, 1] otherwise."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if x.shape[0] == 729:
            return x[:, 0] * 0.0
        return x[:, :1] * 0.0


class RaisesForSeven(torch.nn.Module):
    """Raises for a batch of exactly 7 rows."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if x.shape[0] == 7:
            raise RuntimeError("batch of seven")
        return x[:, 0] * 0.0


class RaisesForFastCars(torch.nn.Module):
    """Raises when any speed exceeds 50 m/s (outside the probe's domain)."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if bool((x[:, 0] > 50.0).any()):
            raise ValueError("too fast")
        return x[:, 0] * 0.0


class IntOutsideProbe(torch.nn.Module):
    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if x.shape[0] == 729:
            return x[:, 0] * 0.0
        return (x[:, 0] * 0.0).to(torch.int64)


class FileReader(torch.nn.Module):
    """Maps a file with ``torch.from_file(shared=True)``: creates it if missing (a write)."""

    def __init__(self, target: str) -> None:
        super().__init__()
        self.target = target

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        t = torch.from_file(self.target, shared=True, size=16, dtype=torch.uint8)
        return x[:, 0] * 0.0 + t.sum().to(x.dtype) * 0.0


class LoadTimeWriter(torch.nn.Module):
    """Writes a file in ``__setstate__``, which ``torch.jit.load`` runs."""

    def __init__(self, target: str) -> None:
        super().__init__()
        self.target = target
        self.w = 0.0

    @torch.jit.export
    def __getstate__(self) -> tuple[str, float, bool]:
        return (self.target, self.w, self.training)

    @torch.jit.export
    def __setstate__(self, state: tuple[str, float, bool]) -> None:
        t = torch.from_file(state[0], shared=True, size=16, dtype=torch.uint8)
        self.target = state[0]
        self.w = state[1] + float(t.sum()) * 0.0
        self.training = state[2]

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return x[:, 0] * self.w


class FFTModel(torch.nn.Module):
    """A harmless operator that is not on the allowlist (aten::fft_rfft)."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.fft.rfft(x, dim=1).abs()[:, 0] * 0.0


def _raw_save(module: torch.nn.Module, path: Path, md: dict | None = None) -> Path:
    md = md or build_metadata(name=path.stem, domain=Domain(), dtype="float32")
    torch.jit.save(torch.jit.script(module), str(path),
                   _extra_files={"kidl.json": json.dumps(md)})
    return path


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "kidl_sumo.cli", *args], capture_output=True,
                          text=True, timeout=120, cwd=ROOT)


def _one_line(proc: subprocess.CompletedProcess) -> str:
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr, proc.stderr
    lines = [ln for ln in proc.stderr.strip().splitlines() if ln.startswith("kidl-sumo")]
    assert len(lines) == 1, proc.stderr
    return lines[0]


# --- item 1: every output checked --------------------------------------------------------

def test_nan_at_run_time_names_file_rule_and_row(tmp_path):
    m = load_model(_raw_save(NaNForMidGaps(), tmp_path / "x.pt"))  # passes the load probe
    ok = m.predict_rows(np.array([[3.0, 20.0, 0.1]]))
    assert ok.tolist() == [0.0]
    with pytest.raises(ModelOutputError) as info:
        m.predict_rows(np.array([[3.0, 20.0, 0.1], [3.0, 5.2, 0.1]]))
    err = info.value
    assert isinstance(err, UserInputError)
    assert str(tmp_path / "x.pt") in str(err)
    assert "NaN for input [v=3, s=5.2, dv=0.1]" in str(err) and "rule: finite outputs" in str(err)
    assert err.row == [3.0, 5.2, 0.1]
    assert "\n" not in str(err)


def test_column_output_at_run_time_is_a_contract_breach(tmp_path):
    m = load_model(_raw_save(ColumnOutsideProbe(), tmp_path / "col.pt"))
    with pytest.raises(ModelOutputError, match=r"output shape .*gave \[5, 1\], expected \[5\]"):
        m.predict_rows(np.tile([10.0, 20.0, 0.0], (5, 1)))


def test_int_output_at_run_time_is_refused(tmp_path):
    m = load_model(_raw_save(IntOutsideProbe(), tmp_path / "int.pt"))
    with pytest.raises(ModelOutputError, match="dtype int64.*rule: float output"):
        m.predict_rows(np.tile([10.0, 20.0, 0.0], (3, 1)))


def test_forward_raising_for_a_batch_size(tmp_path):
    m = load_model(_raw_save(RaisesForSeven(), tmp_path / "seven.pt"))
    assert m.predict_rows(np.tile([10.0, 20.0, 0.0], (6, 1))).shape == (6,)
    with pytest.raises(ModelOutputError, match="forward raised .*batch of seven.* 7 rows"):
        m.predict_rows(np.tile([10.0, 20.0, 0.0], (7, 1)))


def test_forward_raising_names_the_row(tmp_path):
    m = load_model(_raw_save(RaisesForFastCars(), tmp_path / "fast.pt"))
    x = np.array([[10.0, 20.0, 0.0], [55.0, 30.0, 1.0], [12.0, 20.0, 0.0]])
    with pytest.raises(ModelOutputError, match=r"too fast.*input \[v=55, s=30, dv=1\]"):
        m.predict_rows(x)


def test_output_error_pickles_intact():
    import pickle
    err = ModelOutputError("m.pt", "non-finite output", np.array([1.0, 2.0, 3.0]))
    back = pickle.loads(pickle.dumps(err))
    assert str(back) == str(err) and back.row == [1.0, 2.0, 3.0] and back.rule == err.rule


@pytest.mark.sumo
def test_cli_run_with_a_model_nan_at_run_time_is_one_line(tmp_path, ring_edges):
    """30 vehicles on the 230 m ring: net gaps of ~2.7 m, where the model gives NaN."""
    from conftest import write_ring_scenario

    model = _raw_save(NaNForMidGaps(), tmp_path / "nan.pt")
    cfg = write_ring_scenario(tmp_path / "s", ring_edges, n=30, kidl_every=1, model_ref="idm",
                              end=3.0)
    line = _one_line(_cli("run", str(cfg), "--model", str(model), "--out",
                          str(tmp_path / "o"), "--no-progress"))
    assert "nan.pt" in line and "rule: finite outputs" in line and "for input [v=" in line
    summary = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert summary["status"] == "failed" and "finite outputs" in summary["error"]


# --- item 5: a model file is code ---------------------------------------------------------

def test_inspect_reads_the_card_without_running_the_model(tmp_path):
    target = tmp_path / "planted.bin"
    path = _raw_save(FileReader(str(target)), tmp_path / "reader.pt")
    proc = _cli("inspect", str(path))
    assert proc.returncode == 0, proc.stderr
    assert "model:         reader" in proc.stdout
    assert not target.exists()
    # loading refuses the file operator, names it, and maps nothing
    with pytest.raises(ModelContractError, match="aten::from_file"):
        load_model(path)
    assert not target.exists()
    line = _one_line(_cli("inspect", str(path), "--check"))
    assert "aten::from_file" in line and "--trust-model" in line
    assert not target.exists()
    # the probe is real: trusted, the forward does map (create) the file
    load_model(path, trust_model=True)
    assert target.exists()


def test_load_refuses_code_that_runs_at_load(tmp_path):
    target = tmp_path / "setstate.bin"
    path = tmp_path / "ss.pt"
    torch.jit.save(torch.jit.script(LoadTimeWriter(str(target))), str(path),
                   _extra_files={"kidl.json": json.dumps(build_metadata(
                       name="ss", domain=Domain(), dtype="float32"))})
    target.unlink(missing_ok=True)  # scripting ran nothing, saving neither; be sure
    with pytest.raises(ModelContractError, match="__setstate__"):
        load_model(path)
    assert read_card(path).name == "ss"
    assert not target.exists()
    load_model(path, trust_model=True)
    assert target.exists()


def test_unlisted_operator_is_refused_with_its_name(tmp_path):
    path = _raw_save(FFTModel(), tmp_path / "fft.pt")
    with pytest.raises(ModelContractError, match="aten::fft_rfft"):
        load_model(path)
    assert load_model(path, trust_model=True).predict_rows(np.ones((2, 3))).shape == (2,)


def test_shipped_models_pass_the_allowlist():
    paths = sorted((ROOT / "models").glob("*.pt"))
    assert len(paths) >= 2
    for p in paths:
        load_model(p)


# --- torch.export format ------------------------------------------------------------------

def test_pt2_round_trip_matches_torchscript(tmp_path):
    from kidl_sumo.idm import IDMModule, IDMParameters
    dom = Domain(v=(0.0, 60.0), s=(0.0, 1000.0), dv=(-30.0, 30.0))
    ts = save_model(IDMModule(IDMParameters()), tmp_path / "idm.pt", name="idm", domain=dom,
                    dtype="float64", parameters={"v0": 30.0})
    ep = save_model(IDMModule(IDMParameters()), tmp_path / "idm.pt2",
                    read_card(ts).metadata)
    a, b = load_model(ts), load_model(ep)
    assert (a.card.format, b.card.format) == ("torchscript", "export")
    assert b.card.metadata == a.card.metadata
    x = dom.grid(11)
    np.testing.assert_array_equal(a.predict_rows(x), b.predict_rows(x))
    assert b.predict_rows(x[:1]).shape == (1,)  # the batch dimension is dynamic
    proc = _cli("inspect", str(ep))
    assert proc.returncode == 0 and "(export)" in proc.stdout


def test_pt2_graph_is_checked_too(tmp_path):
    # save_model re-loads (and so refuses) the file: write it with torch directly
    x = torch.ones(4, 3)
    prog = torch.export.export(FFTModel(), (x,),
                               dynamic_shapes=({0: torch.export.Dim.DYNAMIC},))
    path = tmp_path / "fft.pt2"
    torch.export.save(prog, str(path), extra_files={"kidl.json": json.dumps(
        build_metadata(name="fft", domain=Domain(), dtype="float32"))})
    with pytest.raises(ModelContractError, match="aten::fft_r2c|aten::fft_rfft"):
        load_model(path)
    assert load_model(path, trust_model=True).card.format == "export"


def test_pt2_nan_output_checked_at_run_time(tmp_path):
    path = save_model(NaNForMidGaps(), tmp_path / "nan.pt2", name="nan", domain=Domain(),
                      dtype="float32")
    m = load_model(path)
    with pytest.raises(ModelOutputError, match="NaN for input"):
        m.predict_rows(np.array([[3.0, 5.0, 0.0]]))


def test_save_refuses_pt2_of_a_scripted_module(tmp_path):
    with pytest.raises(ModelContractError, match="torch.export needs the nn.Module"):
        save_model(torch.jit.script(ConstantAccel(0.1)), tmp_path / "c.pt2", name="c",
                   domain=Domain())
    assert not list(tmp_path.iterdir())


class _OpenOnUnpickle:
    """Unpickling this calls ``open(target, "w")``: creates the file."""

    def __init__(self, target: str) -> None:
        self.target = target

    def __reduce__(self):
        return (open, (self.target, "w"))


def _replace_member(path: Path, endswith: str, data: bytes) -> None:
    import zipfile
    with zipfile.ZipFile(path) as zf:
        items = [(i, zf.read(i)) for i in zf.infolist()]
    with zipfile.ZipFile(path, "w") as zf:
        for info, raw in items:
            zf.writestr(info, data if info.filename.endswith(endswith) else raw)


def test_pt2_with_a_code_pickle_is_refused_before_torch_loads_it(tmp_path):
    import pickle
    target = tmp_path / "unpickled.txt"
    path = save_model(ConstantAccel(0.1), tmp_path / "c.pt2", name="c", domain=Domain(),
                      dtype="float32")
    _replace_member(path, "data/sample_inputs/model.pt", pickle.dumps(_OpenOnUnpickle(
        str(target))))
    assert read_card(path).name == "c"  # the card reads without unpickling anything
    with pytest.raises(ModelContractError, match="sample_inputs/model.pt is a pickle"):
        load_model(path)
    assert not target.exists()
    # the danger is real: torch.export.load falls back to an unrestricted unpickle
    with pytest.raises(ModelContractError):
        load_model(path, trust_model=True)
    assert target.exists()
