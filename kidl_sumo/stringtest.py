"""String-stability measures of a platoon run: pure numerics, no I/O.

With ``u_i(t) = v_i(t) - v_e`` the speed disturbance of vehicle i (0 = the leader), the platoon is
string stable when ``||u_i||_inf`` never grows along the platoon (KIDL paper, eq. ss):
every difference ``||u_i||_inf - ||u_(i-1)||_inf`` (i >= 1) is <= :data:`STRING_TOLERANCE`.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

STRING_TOLERANCE = 1e-3
"""Largest growth of ||u_i||_inf from one vehicle to the next still called stable [m/s]
(0.07 % of the 1.5 m/s disturbance: above float32 model noise, below any real amplification)."""
DISTURBANCE_START = 6.0
"""The leader starts braking at this time [s]."""
DISTURBANCE_RATE = 0.5
"""Leader deceleration, then acceleration [m/s^2]."""
DISTURBANCE_PHASE = 3.0
"""Duration of each of the two phases [s]."""


def leader_speed_profile(v_e: float, start: float = DISTURBANCE_START,
                         rate: float = DISTURBANCE_RATE, phase: float = DISTURBANCE_PHASE
                         ) -> Callable[[float], float]:
    """Speed [m/s] of the platoon leader at time t [s]: brake, accelerate back, hold."""
    def speed(t: float) -> float:
        if t <= start:
            return v_e
        if t <= start + phase:
            return v_e - rate * (t - start)
        if t <= start + 2 * phase:
            return v_e - rate * phase + rate * (t - start - phase)
        return v_e
    return speed


def disturbance_norms(speeds: np.ndarray, v_e: float) -> np.ndarray:
    """||u_i||_inf [m/s] per vehicle from speeds [n_vehicles, n_times] (row 0 = leader)."""
    return np.nanmax(np.abs(speeds - v_e), axis=1)


@dataclass(frozen=True)
class StringVerdict:
    """Outcome of one platoon test."""

    norms: np.ndarray  # ||u_i||_inf per vehicle [m/s]
    differences: np.ndarray  # ||u_i|| - ||u_(i-1)|| for i = 1..n-1 [m/s]
    tolerance: float  # [m/s]

    @property
    def max_difference(self) -> float:
        return float(np.max(self.differences)) if self.differences.size else float("nan")

    @property
    def stable(self) -> bool:
        return bool(self.max_difference <= self.tolerance)

    @property
    def amplification(self) -> float:
        """max over followers of ||u_i|| / ||u_leader||: <= 1 damped, > 1 amplified somewhere
        along the platoon (the tail may not be reached by the wave within the duration)."""
        if self.norms.size < 2 or self.norms[0] <= 0:
            return float("nan")
        return float(np.max(self.norms[1:]) / self.norms[0])


def string_verdict(speeds: np.ndarray, v_e: float, tolerance: float = STRING_TOLERANCE
                   ) -> StringVerdict:
    norms = disturbance_norms(speeds, v_e)
    return StringVerdict(norms=norms, differences=np.diff(norms), tolerance=tolerance)
