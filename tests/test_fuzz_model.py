"""Fuzz the output checks: whatever a forward returns or raises, ``predict_rows`` gives a
finite float64 [N] or raises :class:`ModelOutputError`, never another exception.

On commit 1bed3f3 NaN/inf passed silently and [N, 1], int, tuple or raising forwards ended in
other exceptions (or wrong shapes downstream).
"""
from __future__ import annotations

from typing import Any, Callable

import numpy as np
import pytest
import torch
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kidl_sumo.model import CarFollowingModel, Domain, ModelCard, ModelOutputError

DTYPES = [torch.float32, torch.float64, torch.float16, torch.bfloat16, torch.int64,
          torch.int32, torch.bool, torch.uint8, torch.complex64]
SPECIALS = [float("nan"), float("inf"), float("-inf"), 0.0, -0.0, 1e38, -3.5]
EXCEPTIONS = [RuntimeError("boom"), ValueError("bad"), IndexError("idx"), ZeroDivisionError(),
              TypeError("t"), AssertionError(), KeyError("k"), torch.jit.Error("jit")
              if hasattr(torch.jit, "Error") else RuntimeError("jit")]


@st.composite
def forwards(draw: Any) -> Callable[[torch.Tensor], Any]:
    """A forward that returns a tensor of a random shape/dtype with specials, a non-tensor,
    or raises, possibly depending on the batch size."""
    kind = draw(st.sampled_from(["tensor", "tensor", "tensor", "raise", "other"]))
    dtype = draw(st.sampled_from(DTYPES))
    shape_kind = draw(st.sampled_from(["n", "n", "n1", "1", "scalar", "n+1", "0", "nn", "3n"]))
    specials = draw(st.lists(st.tuples(st.integers(0, 50), st.sampled_from(SPECIALS)),
                             max_size=3))
    exc = draw(st.sampled_from(EXCEPTIONS))
    raise_when = draw(st.sampled_from(["always", "even", "big", "never"]))
    other = draw(st.sampled_from([None, 1.0, [1.0], (torch.zeros(1),), "a", np.zeros(3)]))

    def shape_for(n: int) -> tuple[int, ...]:
        return {"n": (n,), "n1": (n, 1), "1": (1,), "scalar": (), "n+1": (n + 1,),
                "0": (0,), "nn": (n, n), "3n": (3, n)}[shape_kind]

    def forward(x: torch.Tensor) -> Any:
        n = x.shape[0]
        if kind == "raise" and (raise_when == "always" or (raise_when == "even" and n % 2 == 0)
                                or (raise_when == "big" and n > 4)):
            raise exc
        if kind == "other":
            return other
        out = torch.zeros(shape_for(n), dtype=torch.float64)
        flat = out.reshape(-1)
        for i, val in specials:
            if flat.numel():
                flat[i % flat.numel()] = val
        if dtype.is_floating_point or dtype.is_complex:
            return out.to(dtype)
        return torch.nan_to_num(out, nan=0.0, posinf=1.0, neginf=-1.0).to(dtype)

    return forward


def _model(forward: Callable[[torch.Tensor], Any], dtype: str) -> CarFollowingModel:
    card = ModelCard(name="fuzz", domain=Domain(), dtype=dtype, path="fuzz.pt")
    return CarFollowingModel(forward, card)


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(forward=forwards(), n=st.integers(1, 40), dtype=st.sampled_from(["float32", "float64"]),
       seed=st.integers(0, 2**16))
def test_predict_rows_is_clean_or_a_model_output_error(forward, n, dtype, seed):
    x = np.random.default_rng(seed).uniform([0, 0.1, -5], [40, 100, 5], size=(n, 3))
    model = _model(forward, dtype)
    try:
        a = model.predict_rows(x)
    except ModelOutputError as err:
        text = str(err)
        assert text.startswith("fuzz.pt: ") and "\n" not in text and "rule" in text
        assert err.row is None or len(err.row) == 3
        return
    assert isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == (n,)
    assert np.isfinite(a).all()


@pytest.mark.parametrize("n", [1, 2, 1000])
def test_clean_outputs_pass_and_are_copies(n):
    x = np.random.default_rng(0).uniform(1, 10, size=(n, 3))
    model = _model(lambda t: t[:, 0], "float64")  # a view of the input
    a = model.predict_rows(x)
    np.testing.assert_array_equal(a, x[:, 0])
    a[:] = -1.0
    assert (x[:, 0] > 0).all()  # the result never aliases the caller's rows


JSON = st.recursive(st.none() | st.booleans() | st.integers(-10, 10)
                    | st.floats(allow_nan=True, allow_infinity=True) | st.text(max_size=5),
                    lambda kids: st.lists(kids, max_size=3)
                    | st.dictionaries(st.text(max_size=4), kids, max_size=3), max_leaves=8)
CARD_KEYS = ["contract_version", "name", "inputs", "units", "domain", "dtype", "parameters",
             "training", "stability", "description", "style", "teacher"]


@settings(max_examples=300, deadline=None)
@given(changes=st.dictionaries(st.sampled_from(CARD_KEYS), JSON, max_size=4),
       stability=st.dictionaries(st.sampled_from(["equilibria", "min_string_margin",
                                                  "string_stable"]), JSON, max_size=3))
def test_card_of_any_metadata_is_shown_or_refused(changes, stability):
    """Whatever ``kidl.json`` holds, the card is summarised or refused with the contract's
    error: never another exception (``kidl-sumo inspect`` never crashes)."""
    from kidl_sumo.model import ModelContractError, _check_metadata, build_metadata
    from pathlib import Path

    md = build_metadata(name="f", domain=Domain(), stability=stability or None)
    md.update(changes)
    try:
        card = _check_metadata(Path("f.pt"), md)
    except ModelContractError:
        return
    lines = card.summary_lines()
    assert lines[0].startswith("model:") and all(isinstance(ln, str) for ln in lines)
