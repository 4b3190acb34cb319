"""A numpy forward of the project's own student layout, used in place of its TorchScript module.

In the control loop a TorchScript call on 1,000 rows costs ~0.5 ms (its dispatcher runs
cache-cold after each SUMO step) and slows SUMO's next step; the same weights in numpy cost
~0.1 ms (measured with benchmarks/bench_runtime.py). :func:`numpy_twin` builds such a forward
only for a module that is exactly ``kidl_train.student.StudentMLP`` with tanh activations
(its TorchScript code compared line by line, every weight of the card's dtype, layers narrow
enough for single-threaded BLAS blocks: :data:`BLAS_BLOCK_MNK`), and only when
it agrees with the module within :data:`TWIN_RTOL`/:data:`TWIN_ATOL` on a check batch over the
model's domain; anything else keeps TorchScript. Pure numerics, no I/O.
"""
from __future__ import annotations

from typing import Any, Callable

import numpy as np

TWIN_RTOL = 1e-6
TWIN_ATOL = 1e-6
"""The numpy forward replaces the module only where ``|numpy - torch| <= ATOL + RTOL |torch|``
on every row of the check batch [m/s^2] (float32: a few units in the last place)."""

BLAS_BLOCK_MNK = 1 << 18
"""Rows x inputs x outputs of one matmul at most: OpenBLAS runs products up to about this size
on the calling thread and larger ones on its thread pool, which stalls on busy cores
(measured with numpy's OpenBLAS 0.3.31 on the 2-core dev machine with one core busy: 4,000
rows through the 3x16 MLP in one block took 22 ms, single-threaded blocks 0.5 ms). Larger
batches are run in row blocks."""
MIN_BLOCK_ROWS = 128
"""Networks whose widest layer leaves smaller blocks than this keep TorchScript."""

_ROOT_CODE = ("def forward(self, x: Tensor) -> Tensor: x_mean = self.x_mean _0 = torch.sub(x, "
              "x_mean) x_std = self.x_std z = torch.div(_0, x_std) net = self.net _1 = "
              "torch.squeeze((net).forward(z, ), -1) a_scale = self.a_scale _2 = torch.mul(_1, "
              "a_scale) a_shift = self.a_shift return torch.add(_2, a_shift)")
_LINEAR_CODE = ("def forward(self, input: Tensor) -> Tensor: weight = self.weight bias = "
                "self.bias return torch.linear(input, weight, bias)")
_TANH_CODE = "def forward(self, input: Tensor) -> Tensor: return torch.tanh(input)"
_DTYPES = {"float32": np.float32, "float64": np.float64}


def _code(module: Any) -> str | None:
    try:
        return " ".join(str(module.code).split())
    except Exception:  # noqa: BLE001 - not a TorchScript module, or no forward
        return None


def _sequential_code(n: int) -> str:
    lines = ["def forward(self, input: Tensor) -> Tensor:"]
    lines += [f'_{i} = getattr(self, "{i}")' for i in range(n)]
    src = "input"
    for i in range(n - 1):
        lines.append(f"input{i} = (_{i}).forward({src}, )")
        src = f"input{i}"
    lines.append(f"return (_{n - 1}).forward({src}, )")
    return " ".join(lines)


def _weights(module: Any, dtype: str) -> dict[str, np.ndarray] | None:
    """The StudentMLP buffers and [(W^T, b), ...] of a tanh MLP, or None if ``module`` is
    anything else."""
    if getattr(module, "original_name", None) != "StudentMLP" or _code(module) != _ROOT_CODE:
        return None
    net = getattr(module, "net", None)
    if getattr(net, "original_name", None) != "Sequential":
        return None
    kids = list(net.named_children())
    n = len(kids)
    if n < 1 or n % 2 != 1 or _code(net) != _sequential_code(n):
        return None
    for i, (name, child) in enumerate(kids):
        want = _LINEAR_CODE if i % 2 == 0 else _TANH_CODE
        if name != str(i) or _code(child) != want or list(child.named_children()):
            return None
        if getattr(child, "original_name", None) != ("Linear" if i % 2 == 0 else "Tanh"):
            return None
    np_dtype = _DTYPES.get(dtype)
    if np_dtype is None:
        return None
    out: dict[str, Any] = {}
    for key, t in list(module.state_dict().items()):
        if str(t.dtype).replace("torch.", "") != dtype or t.device.type != "cpu":
            return None
        out[key] = t.detach().numpy().copy()
    for key in ("x_mean", "x_std", "a_scale", "a_shift"):
        if key not in out:
            return None
    if out["x_mean"].shape != (3,) or out["x_std"].shape != (3,) \
            or out["a_scale"].shape != (1,) or out["a_shift"].shape != (1,):
        return None
    layers, width = [], 3
    for i in range(0, n, 2):
        w, b = out.get(f"net.{i}.weight"), out.get(f"net.{i}.bias")
        if w is None or b is None or w.ndim != 2 or w.shape[1] != width \
                or b.shape != (w.shape[0],):
            return None
        layers.append((np.ascontiguousarray(w.T), b))
        width = w.shape[0]
    if width != 1:
        return None
    out["layers"] = layers
    out["dtype"] = np_dtype
    return out


def numpy_forward(module: Any, dtype: str) -> Callable[[np.ndarray], np.ndarray] | None:
    """``f(x[N, 3] float64) -> a[N] float64`` computing ``module``'s forward in numpy (in the
    card's ``dtype``), or None when ``module`` is not the tanh StudentMLP layout."""
    wts = _weights(module, dtype)
    if wts is None:
        return None
    dt = wts["dtype"]
    mean, std = wts["x_mean"], wts["x_std"]
    scale, shift = wts["a_scale"], wts["a_shift"]
    layers = wts["layers"]
    last = len(layers) - 1
    block = BLAS_BLOCK_MNK // max(w.size for w, _ in layers)
    if block < MIN_BLOCK_ROWS:
        return None
    tanh, matmul = np.tanh, np.matmul

    def rows(x: np.ndarray) -> np.ndarray:
        z = (x.astype(dt) - mean) / std
        for j, (w, b) in enumerate(layers):
            z = matmul(z, w)
            z += b
            if j < last:
                tanh(z, out=z)
        return (z[:, 0] * scale + shift).astype(np.float64)

    def forward(x: np.ndarray) -> np.ndarray:
        n = len(x)
        if n <= block:
            return rows(x)
        out = np.empty(n)
        for i in range(0, n, block):
            out[i:i + block] = rows(x[i:i + block])
        return out
    return forward


def numpy_twin(module: Any, dtype: str, check: np.ndarray, reference: np.ndarray
               ) -> Callable[[np.ndarray], np.ndarray] | None:
    """:func:`numpy_forward` of ``module`` if it agrees with ``reference`` (the module's
    float64 output on rows ``check``) within the tolerances on every row, else None."""
    try:
        f = numpy_forward(module, dtype)
        if f is None:
            return None
        with np.errstate(all="ignore"):
            got = f(np.ascontiguousarray(check, dtype=np.float64))
    except Exception:  # noqa: BLE001 - any oddity of the module: keep TorchScript
        return None
    if got.shape != reference.shape or not np.isfinite(got).all() \
            or not np.allclose(got, reference, rtol=TWIN_RTOL, atol=TWIN_ATOL):
        return None
    return f
