"""IDM calibrated by differential evolution (scipy), objective: spacing RMSE of replay."""
from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import differential_evolution

from kidl_sumo.idm import NUMERICAL_EPS, IDMParameters

from ..replay import simulate
from ..trajectories import PairBatch

log = logging.getLogger(__name__)

PARAM_NAMES = ("v0", "T", "s0", "a", "b")
"""IDM parameters calibrated (``delta`` is fixed)."""


def idm_accel(v: np.ndarray, s: np.ndarray, dv: np.ndarray, v0: np.ndarray | float,
              T: np.ndarray | float, s0: np.ndarray | float, a: np.ndarray | float,
              b: np.ndarray | float, delta: float = 4.0) -> np.ndarray:
    """IDM acceleration [m/s^2], numerically the same as :class:`kidl_sumo.idm.IDMModule`.

    Speeds [m/s], gaps [m], approach rate ``dv = v - v_leader`` [m/s]; parameters broadcast
    against the states (e.g. shape ``[S]`` against states ``[n, S]``).
    """
    s_star = s0 + np.maximum(v * T + v * dv / (2.0 * np.sqrt(a * b)), 0.0)
    gap = np.maximum(s, NUMERICAL_EPS)
    r = v / np.maximum(v0, NUMERICAL_EPS)
    if delta == 4.0:  # the usual exponent: two multiplications instead of a power
        r2 = r * r
        free = r2 * r2
    else:
        free = r ** delta
    q = s_star / gap
    return a * (1.0 - free - q * q)


@dataclass(frozen=True)
class IDMCalibConfig:
    """Differential evolution settings and parameter bounds for IDM calibration."""

    bounds: dict[str, tuple[float, float]] = field(default_factory=lambda: {
        "v0": (5.0, 40.0),  # desired speed [m/s]
        "T": (0.1, 4.0),  # time headway [s]
        "s0": (0.1, 8.0),  # jam distance [m]
        "a": (0.1, 4.0),  # maximum acceleration [m/s^2]
        "b": (0.1, 6.0),  # comfortable deceleration [m/s^2]
    })
    delta: float = 4.0  # acceleration exponent, fixed [-]
    popsize: int = 8  # scipy's multiplier: popsize x 5 candidates per generation
    maxiter: int = 50  # generations
    tol: float = 1e-5  # scipy's relative convergence tolerance
    seed: int = 0
    n_select: int = 5  # best final candidates re-scored on the validation split


@dataclass
class IDMCalibResult:
    """Calibrated parameters with their training and validation spacing RMSE [m]."""

    params: IDMParameters
    train_rmse: float
    val_rmse: float
    generations: int
    evaluations: int
    seconds: float
    candidates: list[dict] = field(default_factory=list)  # the re-scored final candidates


def population_rmse(batch: PairBatch, X: np.ndarray, delta: float = 4.0) -> np.ndarray:
    """Pooled spacing RMSE [m] of IDM replay for each parameter column of ``X`` ``[5, S]``."""
    X = np.asarray(X, dtype=np.float64).reshape(len(PARAM_NAMES), -1)
    v0, T, s0, a, b = (X[i][None, :] for i in range(len(PARAM_NAMES)))

    def fn(k: int, idx: np.ndarray, v: np.ndarray, s: np.ndarray, dv: np.ndarray) -> np.ndarray:
        return idm_accel(v, s, dv, v0, T, s0, a, b, delta)

    return simulate(batch, fn, extra_shape=(X.shape[1],)).pooled_spacing_rmse()


def calibrate_idm(train: PairBatch, val: PairBatch,
                  cfg: IDMCalibConfig = IDMCalibConfig()) -> IDMCalibResult:
    """Fit IDM to ``train`` by spacing RMSE (differential evolution, whole population replayed
    at once), then pick, among the ``n_select`` best final candidates, the one with the lowest
    validation spacing RMSE."""
    t0 = time.perf_counter()
    bounds = [cfg.bounds[n] for n in PARAM_NAMES]
    n_eval = [0]

    def objective(X: np.ndarray) -> np.ndarray:
        X = np.atleast_2d(np.asarray(X, dtype=np.float64).T).T
        n_eval[0] += X.shape[1]
        return population_rmse(train, X, cfg.delta)

    res = differential_evolution(
        objective, bounds, popsize=cfg.popsize, maxiter=cfg.maxiter, tol=cfg.tol,
        seed=cfg.seed, polish=False, vectorized=True, updating="deferred", init="sobol")
    pop = np.asarray(res.population)
    energies = np.asarray(res.population_energies)
    best = np.argsort(energies)[:max(1, cfg.n_select)]
    cand = pop[best].T  # [5, k]
    val_rmse = population_rmse(val, cand, cfg.delta)
    j = int(np.argmin(val_rmse))
    chosen = dict(zip(PARAM_NAMES, map(float, cand[:, j])))
    params = IDMParameters(delta=cfg.delta, **chosen)
    candidates = [dict(zip(PARAM_NAMES, map(float, cand[:, i])),
                       train_rmse=float(energies[best[i]]), val_rmse=float(val_rmse[i]))
                  for i in range(cand.shape[1])]
    out = IDMCalibResult(params=params, train_rmse=float(energies[best[j]]),
                         val_rmse=float(val_rmse[j]), generations=int(res.nit),
                         evaluations=n_eval[0], seconds=time.perf_counter() - t0,
                         candidates=candidates)
    log.info("IDM calibrated in %.1f s (%d generations, %d replays): %s; train %.3f m, "
             "val %.3f m", out.seconds, out.generations, out.evaluations,
             {k: round(v, 3) for k, v in chosen.items()}, out.train_rmse, out.val_rmse)
    return out
