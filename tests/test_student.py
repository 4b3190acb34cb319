"""The student MLP: contract shape, TorchScript, normalisation inside, export round trip."""
from __future__ import annotations

import json

import pytest
import torch

from kidl_sumo.model import Domain, load_model, read_metadata, save_model
from kidl_train.stability import stability_report, StabilityConfig
from kidl_train.student import StudentConfig, StudentMLP, n_parameters


def test_forward_shape_and_dtype() -> None:
    m = StudentMLP()
    x = torch.rand(17, 3)
    out = m(x)
    assert out.shape == (17,)
    assert out.dtype == torch.float32
    assert m(torch.zeros(0, 3)).shape == (0,)


def test_normalisation_lives_in_buffers() -> None:
    m = StudentMLP(StudentConfig(hidden=[8]))
    x = torch.tensor([[10.0, 20.0, 0.0], [30.0, 60.0, 2.0], [20.0, 40.0, -2.0]])
    a = torch.tensor([1.0, -1.0, 0.0])
    m.set_normalisation(x, a)
    names = dict(m.named_buffers())
    assert set(names) == {"x_mean", "x_std", "a_shift", "a_scale"}
    assert torch.allclose(names["x_mean"], x.mean(0))
    assert torch.allclose(names["a_scale"], a.std().reshape(1))
    assert n_parameters(m) == 3 * 8 + 8 + 8 + 1


@pytest.mark.parametrize("act", ["tanh", "softplus", "silu"])
def test_torchscript_matches_eager(act: str) -> None:
    torch.manual_seed(0)
    m = StudentMLP(StudentConfig(hidden=[16, 16], activation=act)).eval()
    sm = torch.jit.script(m)
    x = torch.rand(50, 3) * torch.tensor([40.0, 100.0, 10.0]) - torch.tensor([0.0, 0.0, 5.0])
    assert torch.allclose(sm(x), m(x))


def test_bad_activation() -> None:
    with pytest.raises(ValueError, match="activation"):
        StudentMLP(StudentConfig(activation="relu"))


def test_export_round_trip(tmp_path) -> None:
    torch.manual_seed(1)
    m = StudentMLP(StudentConfig(hidden=[16, 16])).eval()
    dom = Domain()
    rep = stability_report(m, dom, StabilityConfig(n_v=9, n_mono=9))
    path = save_model(m, tmp_path / "s.pt", name="student", domain=dom, description="test",
                      teacher="recorded: x", prompt_hash="abc", label_set_hash="def",
                      style="normal", training={"variant": "consist"}, stability=rep)
    loaded = load_model(path)
    x = torch.from_numpy(dom.grid(5)).float()
    assert torch.allclose(loaded.module(x), m(x))
    assert loaded.card.dtype == "float32"
    assert loaded.card.style == "normal"
    st = loaded.card.stability
    for key in ("monotonicity_violation_share", "monotonicity_grid_points", "local_stable",
                "string_stable", "min_string_margin", "v_min_string_margin", "equilibria"):
        assert key in st
    for e in st["equilibria"]:
        assert {"v", "s", "f_v", "f_s", "f_dv", "string_margin"} <= set(e)
    _, md = read_metadata(path)
    json.dumps(md)  # plain JSON
    assert path.stat().st_size < 1_000_000
