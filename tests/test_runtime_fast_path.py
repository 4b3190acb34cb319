"""The control step's fused array code gives exactly what the plain composition gives."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from kidl_sumo.controller import clamped_inputs, model_inputs
from kidl_sumo.model import load_model

MODELS = Path(__file__).resolve().parents[1] / "models"
SPECIAL = [np.nan, -1.0, 0.0, -0.0, 0.1, 5.0, -5.0, 40.0, 41.0, 100.0, 100.5, np.inf, -np.inf]


@pytest.mark.parametrize("name", ["kidl.pt", "idm.pt"])
def test_clamped_inputs_equal_domain_clamp_of_model_inputs(name: str) -> None:
    model = load_model(MODELS / name)
    rng = np.random.default_rng(0)
    with np.errstate(all="ignore"):
        for _ in range(500):
            n = int(rng.integers(0, 40))

            def col(scale: float, off: float) -> np.ndarray:
                return np.where(rng.random(n) < 0.4, rng.choice(SPECIAL, n),
                                rng.random(n) * scale + off)
            v, vl = col(50, -5), col(45, -2)
            gap = np.where(rng.random(n) < 0.3, np.nan, col(150, -10))
            want, n_want = model.domain.clamp(model_inputs(model, v, gap, vl))
            got, n_got = clamped_inputs(model, v, gap, vl)
            assert n_got == n_want
            assert got.shape == want.shape == (n, 3) and got.dtype == want.dtype
            assert np.array_equal(got, want, equal_nan=True)
            assert np.array_equal(np.signbit(got), np.signbit(want))  # -0.0 as before
