"""Trajectory replay: a model drives the follower behind the recorded leader (pure numerics).

For each pair the follower starts at its recorded position and speed; at every step of the
data's own time step ``dt`` the model gives an acceleration from ``[v, s, dv]`` (simulated
follower, recorded leader), and the follower moves by a ballistic update::

    v_next = max(0, v + a dt)
    x_next = x + v dt + a dt^2 / 2          (or x + v^2 / (2 |a|) when it stops within the step)

Many pairs of different lengths run in one vectorised loop: pairs are sorted by length so the
pairs still running at step k are a prefix of the batch. An optional trailing axis runs many
parameter sets at once (used by IDM calibration).

Metrics per pair: spacing RMSE [m], speed RMSE [m/s], collision (simulated net gap <= 0 at any
step) and the WMAPE of one-step acceleration predictions at the recorded states.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Protocol

import numpy as np

from .trajectories import PairBatch

AccelFn = Callable[[int, np.ndarray, np.ndarray, np.ndarray, np.ndarray], np.ndarray]
"""``accel_fn(k, idx, v, s, dv) -> a``: step index, batch indices of the running pairs [n],
follower speed [m/s], net gap [m], approach rate [m/s] (shape ``[n, ...]``) -> acceleration
[m/s^2] of the same shape."""


class RowPredictor(Protocol):
    def __call__(self, x: np.ndarray) -> np.ndarray:
        """Acceleration [m/s^2] for rows ``[v, s, dv]``."""
        ...


@dataclass
class Driver:
    """A model seen by replay: rows ``[v, s, dv]`` -> acceleration, optional input clamping.

    ``lower``/``upper`` (3 values each, [v, s, dv]) clamp inputs into a model's domain, as the
    runtime does; :attr:`clamped` counts the rows changed, :attr:`calls` the rows predicted.
    """

    predict_rows: RowPredictor
    name: str = "model"
    lower: np.ndarray | None = None
    upper: np.ndarray | None = None
    clamped: int = 0
    calls: int = 0

    def rows(self, x: np.ndarray) -> np.ndarray:
        """Acceleration [m/s^2] for rows ``[v, s, dv]``, inputs clamped into the domain."""
        self.calls += len(x)
        if self.lower is not None and self.upper is not None:
            xc = np.clip(x, self.lower, self.upper)
            self.clamped += int(np.count_nonzero(np.any(xc != x, axis=1)))
            x = xc
        return np.asarray(self.predict_rows(x), dtype=np.float64)

    def __call__(self, k: int, idx: np.ndarray, v: np.ndarray, s: np.ndarray,
                 dv: np.ndarray) -> np.ndarray:
        return self.rows(np.column_stack([v, s, dv]))


@dataclass
class SimResult:
    """Accumulated errors of one replay (shape ``[P]`` or ``[P, S]`` with a parameter axis)."""

    n: np.ndarray  # samples per pair (including the initial one)
    sq_spacing: np.ndarray  # sum of squared spacing errors [m^2]
    sq_speed: np.ndarray  # sum of squared speed errors [(m/s)^2]
    min_gap: np.ndarray  # smallest simulated net gap [m]
    x: np.ndarray | None = None  # [P, T] simulated follower position [m] (store=True only)
    v: np.ndarray | None = None  # [P, T] simulated follower speed [m/s]
    a: np.ndarray | None = None  # [P, T] acceleration applied from step t to t+1 [m/s^2]
    nonfinite: int = 0  # model outputs that were NaN/inf (replaced by a -1000 m/s^2 brake)

    @property
    def spacing_rmse(self) -> np.ndarray:
        return np.sqrt(self.sq_spacing / self._n)

    @property
    def speed_rmse(self) -> np.ndarray:
        return np.sqrt(self.sq_speed / self._n)

    @property
    def collision(self) -> np.ndarray:
        return self.min_gap <= 0.0

    @property
    def _n(self) -> np.ndarray:
        n = self.n.astype(np.float64)
        return n.reshape(n.shape + (1,) * (self.sq_spacing.ndim - 1))

    def pooled_spacing_rmse(self) -> np.ndarray:
        """RMSE over every sample of every pair [m] (shape ``[]`` or ``[S]``)."""
        return np.sqrt(self.sq_spacing.sum(axis=0) / self.n.sum())


def ballistic_step(x: np.ndarray, v: np.ndarray, a: np.ndarray,
                   dt: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:
    """One ballistic update [m, m/s]; a vehicle that would reverse stops within the step."""
    v_next = v + a * dt
    stops = v_next < 0.0
    x_next = x + v * dt + 0.5 * a * dt * dt
    if np.any(stops):
        denom = np.where(stops, -a, 1.0)  # a < 0 wherever the vehicle stops
        x_next = np.where(stops, x + v * v / (2.0 * denom), x_next)
        v_next = np.maximum(v_next, 0.0)
    return x_next, v_next


def simulate(batch: PairBatch, accel_fn: AccelFn, extra_shape: tuple[int, ...] = (),
             store: bool = False) -> SimResult:
    """Replay every pair of ``batch`` with ``accel_fn`` and accumulate spacing/speed errors.

    ``extra_shape`` adds trailing axes to the follower state (e.g. ``(S,)`` for S parameter
    sets driven at once); ``store`` keeps the simulated trajectories (only without extra axes).
    """
    if store and extra_shape:
        raise ValueError("store=True needs extra_shape=()")
    P, T = batch.x_follower.shape
    order = np.argsort(-batch.lengths, kind="stable")
    lengths = batch.lengths[order]
    tail = (1,) * len(extra_shape)
    lead_x = batch.leader_rear[order]
    lead_v = batch.v_leader[order]
    rec_x = batch.x_follower[order]
    rec_v = batch.v_follower[order]
    dt = batch.dt[order].reshape((P,) + tail)
    x = np.broadcast_to(rec_x[:, 0].reshape((P,) + tail), (P,) + extra_shape).copy()
    v = np.broadcast_to(rec_v[:, 0].reshape((P,) + tail), (P,) + extra_shape).copy()
    sq_s = np.zeros((P,) + extra_shape)
    sq_v = np.zeros((P,) + extra_shape)
    min_gap = (lead_x[:, 0] - rec_x[:, 0]).reshape((P,) + tail) + np.zeros((P,) + extra_shape)
    if store:
        xs = np.full((P, T), np.nan)
        vs = np.full((P, T), np.nan)
        acc = np.full((P, T), np.nan)
        xs[:, 0], vs[:, 0] = x, v
    # n_active[k]: pairs that still have a sample k+1
    nonfinite = 0
    n_active = np.searchsorted(-lengths, -(np.arange(T) + 1), side="left")
    for k in range(T - 1):
        n = int(n_active[k])
        if n == 0:
            break
        lx = lead_x[:n, k].reshape((n,) + tail)
        lv = lead_v[:n, k].reshape((n,) + tail)
        xa, va = x[:n], v[:n]
        s = lx - xa
        a = np.asarray(accel_fn(k, order[:n], va, s, va - lv), dtype=np.float64)
        fin = np.isfinite(a)
        if not fin.all():
            nonfinite += int((~fin).sum())
            a = np.where(fin, a, -1e3)
        xn, vn = ballistic_step(xa, va, a, dt[:n])
        x[:n], v[:n] = xn, vn
        gap = lead_x[:n, k + 1].reshape((n,) + tail) - xn
        sq_s[:n] += (gap - (lead_x[:n, k + 1] - rec_x[:n, k + 1]).reshape((n,) + tail)) ** 2
        sq_v[:n] += (vn - rec_v[:n, k + 1].reshape((n,) + tail)) ** 2
        np.minimum(min_gap[:n], gap, out=min_gap[:n])
        if store:
            xs[:n, k + 1], vs[:n, k + 1], acc[:n, k] = xn, vn, a
    inv = np.empty(P, dtype=np.int64)
    inv[order] = np.arange(P)
    res = SimResult(n=batch.lengths.copy(), sq_spacing=sq_s[inv], sq_speed=sq_v[inv],
                    min_gap=min_gap[inv], nonfinite=nonfinite)
    if store:
        res.x, res.v, res.a = xs[inv], vs[inv], acc[inv]
    return res


def one_step_accel(batch: PairBatch, rows_fn: Callable[[np.ndarray], np.ndarray]) -> np.ndarray:
    """Predicted acceleration [m/s^2] at every recorded state, ``[P, T]`` (NaN on padding)."""
    m = batch.mask
    v = batch.v_follower[m]
    s = batch.spacing[m]
    dv = v - batch.v_leader[m]
    out = np.full(m.shape, np.nan)
    out[m] = rows_fn(np.column_stack([v, s, dv]))
    return out


def wmape(pred: np.ndarray, obs: np.ndarray) -> float:
    """Weighted MAPE ``sum |pred - obs| / sum |obs|`` over finite entries (|obs| so that signed
    accelerations do not cancel in the denominator)."""
    ok = np.isfinite(pred) & np.isfinite(obs)
    den = float(np.abs(obs[ok]).sum())
    return float(np.abs(pred[ok] - obs[ok]).sum() / den) if den > 0 else float("nan")


@dataclass
class ReplayMetrics:
    """Per-pair metrics of one model on one batch, plus pooled figures."""

    pair_ids: list[str]
    n: np.ndarray  # samples per pair
    spacing_rmse: np.ndarray  # [m]
    speed_rmse: np.ndarray  # [m/s]
    collision: np.ndarray  # bool
    min_gap: np.ndarray  # [m]
    wmape: np.ndarray  # one-step acceleration WMAPE per pair [-]
    pooled: dict[str, float] = field(default_factory=dict)


def replay(batch: PairBatch, driver: Driver, store: bool = False) -> tuple[ReplayMetrics,
                                                                          SimResult]:
    """Replay ``batch`` with ``driver`` and compute every metric (per pair and pooled)."""
    sim = simulate(batch, driver, store=store)
    pred = one_step_accel(batch, driver.rows)
    obs = np.where(batch.mask, batch.a_follower, np.nan)
    per_wmape = np.array([wmape(pred[i], obs[i]) for i in range(len(batch))])
    pooled = {
        "spacing_rmse": float(sim.pooled_spacing_rmse()),
        "speed_rmse": float(np.sqrt(sim.sq_speed.sum() / sim.n.sum())),
        "mean_pair_spacing_rmse": float(sim.spacing_rmse.mean()),
        "collisions": int(sim.collision.sum()),
        "wmape": wmape(pred, obs),
        "nonfinite": sim.nonfinite,
        "pairs": len(batch),
        "samples": int(sim.n.sum()),
    }
    return ReplayMetrics(pair_ids=list(batch.pair_ids), n=sim.n, spacing_rmse=sim.spacing_rmse,
                         speed_rmse=sim.speed_rmse, collision=sim.collision,
                         min_gap=sim.min_gap, wmape=per_wmape, pooled=pooled), sim
