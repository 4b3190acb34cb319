"""The model contract: every rule refused with its own message; round trips keep metadata."""
from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from conftest import ConstantAccel
from kidl_sumo.model import (CONTRACT_VERSION, Domain, ModelContractError, build_metadata,
                             load_model, save_model)


def _save_with(tmp_path, md: dict, module=None):
    path = tmp_path / "m.pt"
    torch.jit.save(torch.jit.script(module or ConstantAccel(0.1)), str(path),
                   _extra_files={"kidl.json": json.dumps(md)})
    return path


def test_round_trip_keeps_metadata(tmp_path):
    path = save_model(ConstantAccel(0.25), tmp_path / "c.pt", name="c", domain=Domain(),
                      teacher="test", training={"epochs": 3})
    m = load_model(path)
    assert m.card.metadata["teacher"] == "test"
    assert m.card.metadata["training"] == {"epochs": 3}
    assert m.card.metadata["contract_version"] == CONTRACT_VERSION
    np.testing.assert_allclose(m.predict(np.array([1.0, 2.0]), np.array([5.0, 6.0]),
                                         np.zeros(2)), 0.25, rtol=1e-6)


@pytest.mark.parametrize("mutate, needle", [
    (lambda md: md.pop("domain"), "missing metadata keys"),
    (lambda md: md.update(contract_version=99), "contract version"),
    (lambda md: md.update(inputs=["s", "v", "dv"]), "input order"),
    (lambda md: md.update(dv_definition="v_leader - v_follower"), "dv definition"),
    (lambda md: md.update(gap_definition="front to front"), "gap definition"),
    (lambda md: md.update(units={"v": "km/h", "s": "m", "dv": "m/s", "a": "m/s^2"}), "units"),
    (lambda md: md.update(domain={"v": [5, 1], "s": [0, 1], "dv": [0, 1]}), "increasing"),
    (lambda md: md.update(dtype="int8"), "dtype"),
])
def test_metadata_rules(tmp_path, mutate, needle):
    md = build_metadata(name="x", domain=Domain())
    mutate(md)
    with pytest.raises(ModelContractError, match=needle):
        load_model(_save_with(tmp_path, md))


def test_metadata_not_json(tmp_path):
    path = tmp_path / "m.pt"
    torch.jit.save(torch.jit.script(ConstantAccel(0.1)), str(path),
                   _extra_files={"kidl.json": "{not json"})
    with pytest.raises(ModelContractError, match="not valid JSON"):
        load_model(path)


def test_save_refuses_a_model_that_would_be_refused(tmp_path):
    class Bad(torch.nn.Module):
        def forward(self, x: torch.Tensor) -> torch.Tensor:
            return x

    with pytest.raises(ModelContractError, match="wrong output shape"):
        save_model(Bad(), tmp_path / "bad.pt", name="bad", domain=Domain())
    assert not (tmp_path / "bad.pt").exists()


def test_domain_clamp_counts_rows():
    d = Domain(v=(0, 40), s=(0.1, 100), dv=(-5, 5))
    x = np.array([[10, 20, 0], [-1, 20, 0], [10, 200, 9], [10, 0.0, 0]], dtype=float)
    clamped, n = d.clamp(x)
    assert n == 3
    np.testing.assert_array_equal(clamped[2], [10, 100, 5])
    np.testing.assert_array_equal(clamped[3], [10, 0.1, 0])
