"""Equilibria and linear stability of any contract model, by bisection and finite differences.

Pure numerics on :class:`kidl_sumo.model.CarFollowingModel` (numpy, no autograd): the runtime
needs them for the platoon test without depending on the trainer. With dv = v - v_leader:

* equilibrium gap ``s_e(v_e)``: ``a(v_e, s_e, 0) = 0``;
* partial derivatives ``f_v, f_s, f_dv`` at the equilibrium (central differences);
* local stability (KIDL paper): ``f_v + f_dv < 0`` and ``f_s > 0`` (linearise with a fixed
  leader: ``u'' = (f_v + f_dv) u' - f_s u``);
* string-stability margin ``f_v^2 - 2 f_s + 2 f_v f_dv`` [1/s^2], the paper's criterion. With dv
  the approach rate, ``f_dv`` is minus the derivative w.r.t. ``v_leader - v``, so this is the
  classic ``f_v^2/2 - f_v f_dl - f_s > 0`` (``f_dl`` w.r.t. ``v_leader - v``) times two.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .model import CarFollowingModel

FD_STEP = (1e-3, 1e-3, 1e-3)
"""Central-difference steps for v [m/s], s [m], dv [m/s]."""
GRID_POINTS = 2001
"""Gap grid for the sign-change search of the equilibrium."""


@dataclass(frozen=True)
class Equilibrium:
    """One equilibrium of a model, with its linear-stability quantities."""

    v: float  # [m/s]
    s: float  # [m]; nan when the model has no equilibrium at this speed in its domain
    f_v: float  # [1/s]
    f_s: float  # [1/s^2]
    f_dv: float  # [1/s]

    @property
    def exists(self) -> bool:
        return bool(np.isfinite(self.s))

    @property
    def string_margin(self) -> float:
        """f_v^2 - 2 f_s + 2 f_v f_dv [1/s^2]: > 0 means string stable."""
        return self.f_v ** 2 - 2.0 * self.f_s + 2.0 * self.f_v * self.f_dv

    @property
    def locally_stable(self) -> bool:
        return (self.f_v + self.f_dv) < 0 and self.f_s > 0


def equilibrium_gaps(model: CarFollowingModel, speeds: np.ndarray, tol: float = 1e-6
                     ) -> np.ndarray:
    """s_e [m] per speed: the smallest gap where a(v, s, 0) changes sign from - to +."""
    speeds = np.asarray(speeds, dtype=float)
    s_lo, s_hi = model.domain.s
    grid = np.linspace(s_lo, s_hi, GRID_POINTS)
    vv, ss = np.meshgrid(speeds, grid, indexing="ij")
    a = model.predict(vv.ravel(), ss.ravel(), np.zeros(vv.size)).reshape(vv.shape)
    out = np.full(len(speeds), np.nan)
    lo = np.full(len(speeds), np.nan)
    hi = np.full(len(speeds), np.nan)
    for i in range(len(speeds)):
        idx = np.nonzero((a[i, :-1] <= 0) & (a[i, 1:] > 0))[0]
        if idx.size:
            lo[i], hi[i] = grid[idx[0]], grid[idx[0] + 1]
    ok = np.isfinite(lo)
    if not ok.any():
        return out
    v_ok = speeds[ok]
    lo_ok, hi_ok = lo[ok], hi[ok]
    for _ in range(60):
        mid = 0.5 * (lo_ok + hi_ok)
        am = model.predict(v_ok, mid, np.zeros_like(mid))
        lo_ok = np.where(am <= 0, mid, lo_ok)
        hi_ok = np.where(am <= 0, hi_ok, mid)
        if np.max(hi_ok - lo_ok) < tol:
            break
    out[ok] = 0.5 * (lo_ok + hi_ok)
    return out


def partials(model: CarFollowingModel, v: np.ndarray, s: np.ndarray, dv: np.ndarray
             ) -> np.ndarray:
    """[N, 3] central-difference derivatives (f_v, f_s, f_dv) at the given points."""
    x = np.column_stack([v, s, dv]).astype(float)
    out = np.empty_like(x)
    for j, h in enumerate(FD_STEP):
        xp, xm = x.copy(), x.copy()
        xp[:, j] += h
        xm[:, j] -= h
        out[:, j] = (model.predict_rows(xp) - model.predict_rows(xm)) / (2 * h)
    return out


def equilibria(model: CarFollowingModel, speeds: np.ndarray) -> list[Equilibrium]:
    """Equilibrium and its derivatives at every speed [m/s] (s nan where none exists)."""
    speeds = np.asarray(speeds, dtype=float)
    s_e = equilibrium_gaps(model, speeds)
    d = np.full((len(speeds), 3), np.nan)
    ok = np.isfinite(s_e)
    if ok.any():
        d[ok] = partials(model, speeds[ok], s_e[ok], np.zeros(int(ok.sum())))
    return [Equilibrium(float(v), float(s), *map(float, row)) for v, s, row in
            zip(speeds, s_e, d)]
