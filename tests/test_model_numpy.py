"""The numpy forward that replaces a student's TorchScript module in predict_rows."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

from kidl_sumo.model import Domain, ModelOutputError, load_model, save_model
from kidl_sumo.model_numpy import (BLAS_BLOCK_MNK, MIN_BLOCK_ROWS, TWIN_ATOL, TWIN_RTOL,
                                   numpy_twin)
from kidl_train.student import StudentConfig, StudentMLP

MODELS = Path(__file__).resolve().parents[1] / "models"


def _module_output(model, x: np.ndarray) -> np.ndarray:
    """predict_rows through the TorchScript module only."""
    twin, model.numpy_forward = model.numpy_forward, None
    try:
        return model.predict_rows(x)
    finally:
        model.numpy_forward = twin


def _rows(domain: Domain, n: int, seed: int, spread: float = 1.0) -> np.ndarray:
    lo, hi = domain.lower, domain.upper
    mid, half = (lo + hi) / 2, (hi - lo) / 2 * spread
    return mid - half + np.random.default_rng(seed).random((n, 3)) * 2 * half


def _student(tmp_path: Path, activation: str = "tanh", hidden=(16, 16, 16)) -> Path:
    torch.manual_seed(3)
    m = StudentMLP(StudentConfig(hidden=list(hidden), activation=activation)).eval()
    x = torch.from_numpy(_rows(Domain(), 500, 1)).float()
    m.set_normalisation(x, torch.randn(500))
    return save_model(m, tmp_path / f"s_{activation}.pt", name="s", domain=Domain())


@pytest.mark.parametrize("name", ["kidl.pt", "kidl-aggressive.pt"])
def test_shipped_student_runs_numpy_forward_matching_module(name: str) -> None:
    model = load_model(MODELS / name)
    assert model.numpy_forward is not None
    for spread in (1.0, 1.5):  # the domain, and beyond it (predict_rows does not clamp)
        x = _rows(model.domain, 5000, 7, spread)
        got, want = model.predict_rows(x), _module_output(model, x)
        assert got.dtype == np.float64 and got.shape == (5000,)
        np.testing.assert_allclose(got, want, rtol=TWIN_RTOL, atol=TWIN_ATOL)


def test_tanh_student_of_other_widths(tmp_path: Path) -> None:
    model = load_model(_student(tmp_path, hidden=(32, 24)))
    assert model.numpy_forward is not None
    for n in (1, 2000, 9000):  # 9,000 rows: several single-threaded BLAS blocks
        x = _rows(model.domain, n, 2)
        np.testing.assert_allclose(model.predict_rows(x), _module_output(model, x),
                                   rtol=TWIN_RTOL, atol=TWIN_ATOL)
    # 64 x 64 leaves row blocks below MIN_BLOCK_ROWS: TorchScript stays
    assert BLAS_BLOCK_MNK // (64 * 64) < MIN_BLOCK_ROWS
    assert load_model(_student(tmp_path, hidden=(64, 64))).numpy_forward is None


@pytest.mark.parametrize("activation", ["softplus", "silu"])
def test_other_activations_keep_torchscript(tmp_path: Path, activation: str) -> None:
    assert load_model(_student(tmp_path, activation)).numpy_forward is None


def test_idm_model_keeps_torchscript() -> None:
    assert load_model(MODELS / "idm.pt").numpy_forward is None


class StudentMLPDoubled(StudentMLP):
    def forward(self, x: torch.Tensor) -> torch.Tensor:
        z = (x - self.x_mean) / self.x_std
        return self.net(z).squeeze(-1) * self.a_scale * 2.0 + self.a_shift


def test_same_weights_other_code_keeps_torchscript(tmp_path: Path) -> None:
    torch.manual_seed(4)
    m = StudentMLPDoubled(StudentConfig(hidden=[16, 16])).eval()
    StudentMLPDoubled.__name__ = "StudentMLP"  # the TorchScript class name is the same
    try:
        path = save_model(m, tmp_path / "d.pt", name="d", domain=Domain())
    finally:
        StudentMLPDoubled.__name__ = "StudentMLPDoubled"
    model = load_model(path)
    assert model.numpy_forward is None
    x = _rows(model.domain, 50, 5)
    with torch.no_grad():
        want = m(torch.from_numpy(x).float()).double().numpy()
    np.testing.assert_allclose(model.predict_rows(x), want, rtol=1e-6, atol=1e-6)


def test_twin_refused_where_it_disagrees_with_the_module() -> None:
    model = load_model(MODELS / "kidl.pt")
    x = _rows(model.domain, 200, 9)
    ref = _module_output(model, x)
    assert numpy_twin(model.module, "float32", x, ref) is not None
    bad = ref.copy()
    bad[17] += 1e-4
    assert numpy_twin(model.module, "float32", x, bad) is None
    assert numpy_twin(model.module, "float64", x, ref) is None  # weights are float32


def test_non_finite_input_is_still_a_model_output_error() -> None:
    model = load_model(MODELS / "kidl.pt")
    x = _rows(model.domain, 4, 1)
    x[2, 1] = np.nan
    with pytest.raises(ModelOutputError, match="non-finite output"):
        model.predict_rows(x)
