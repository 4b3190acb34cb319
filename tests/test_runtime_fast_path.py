"""Domain.clamp's column-wise array code gives exactly what a clip of the whole array and a
comparison with it give (its plain definition), -0.0 and NaN included."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from kidl_sumo.controller import model_inputs
from kidl_sumo.model import load_model

MODELS = Path(__file__).resolve().parents[1] / "models"
SPECIAL = [np.nan, -1.0, 0.0, -0.0, 0.1, 5.0, -5.0, 40.0, 41.0, 100.0, 100.5, np.inf, -np.inf]


def _plain_clamp(domain, x: np.ndarray) -> tuple[np.ndarray, int]:
    clamped = np.clip(x, domain.lower, domain.upper)
    return clamped, int(np.count_nonzero(np.any(clamped != x, axis=1)))


@pytest.mark.parametrize("name", ["kidl.pt", "idm.pt"])
def test_domain_clamp_equals_the_plain_clip_of_model_inputs(name: str) -> None:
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
            x = model_inputs(model, v, gap, vl)
            want, n_want = _plain_clamp(model.domain, x)
            got, n_got = model.domain.clamp(x)
            assert n_got == n_want
            assert got.shape == want.shape == (n, 3) and got.dtype == want.dtype
            assert np.array_equal(got, want, equal_nan=True)
            assert np.array_equal(np.signbit(got), np.signbit(want))  # -0.0 as before
            assert got is not x
