"""The KIDL controller: pure numerics from (v, gap, v_leader) to the next commanded speed.

No simulator calls here; :mod:`kidl_sumo.runner` feeds it arrays read by :mod:`kidl_sumo.sumo`.

One step for a batch of vehicles driven by the same model:

1. inputs ``[v, s, dv]`` with ``dv = v - v_leader``; no leader: the contract's free-road input
   (``s`` = top of the model's gap domain, ``dv = 0``);
2. inputs outside the model's domain are clamped into it (and counted);
3. ``raw_accel = model(v, s, dv)``; ``accel`` = raw clipped to ``[-decel, accel]`` of the vType;
4. ``v_next = min(max(0, v + accel dt), max_speed)``; the applied acceleration is logged beside the
   raw one.
"""
from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

import numpy as np

from .model import CarFollowingModel


class Failsafe(str, Enum):
    """Named failsafes; each maps to how SUMO treats the commanded speed."""

    NONE = "none"  # the model alone: SUMO applies the commanded speed unchanged
    SUMO_SAFE = "sumo-safe"  # SUMO may lower the commanded speed to its own safe speed
    KINEMATIC = "kinematic"  # brake hard enough where the closing rate leaves the domain

    @classmethod
    def parse(cls, value: str) -> "Failsafe":
        try:
            return cls(value)
        except ValueError:
            raise ValueError(f"unknown failsafe {value!r}; choose one of "
                             f"{[f.value for f in cls]}") from None


KINEMATIC_STOP_GAP = 1.0
"""The kinematic failsafe brakes so the approach rate reaches 0 before the gap is this [m]."""
INTERVENTION_TOLERANCE = 1e-6
"""A SUMO speed below the commanded one by more than this counts as an intervention [m/s]."""


@dataclass
class StepCommand:
    """What the controller decided for a batch of vehicles in one step."""

    raw_accel: np.ndarray  # model output [m/s^2]
    accel: np.ndarray  # applied acceleration after clipping and the v >= 0 floor [m/s^2]
    v_next: np.ndarray  # commanded speed for the next step [m/s]
    clamped: int  # number of vehicles whose inputs were clamped into the model's domain
    interventions: int = 0  # vehicles whose command the kinematic failsafe lowered
    capped: int = 0  # vehicles whose command was lowered to ``max_speed``


def model_inputs(model: CarFollowingModel, v: np.ndarray, gap: np.ndarray,
                 v_leader: np.ndarray) -> np.ndarray:
    """Rows ``[v, s, dv]``; vehicles without a leader (gap NaN) get the free-road input."""
    s_free, dv_free = model.free_road_input()
    has_leader = ~np.isnan(gap)
    s = np.where(has_leader, gap, s_free)
    dv = np.where(has_leader, v - np.nan_to_num(v_leader), dv_free)
    return np.column_stack([v, s, dv])


def apply_lane_ends(gap: np.ndarray, v_leader: np.ndarray, lane_end: np.ndarray,
                    sight: float) -> int:
    """Treat a lane end the vehicle must leave as a standing leader (in place).

    Where ``lane_end`` [m] is finite, within ``sight`` [m] (the model's gap domain) and closer
    than the real leader, the gap becomes that distance and the leader speed 0. Returns how
    many vehicles see a lane end this step.
    """
    use = np.isfinite(lane_end) & (lane_end <= sight) & (np.isnan(gap) | (lane_end < gap))
    gap[use] = lane_end[use]
    v_leader[use] = 0.0
    return int(use.sum())


def kinematic_bound(v: np.ndarray, gap: np.ndarray, v_leader: np.ndarray,
                    dv_max: float) -> np.ndarray:
    """Acceleration bound [m/s^2] where the approach rate exceeds the model's domain.

    A model clamps dv to ``dv_max`` (5 m/s for KIDL), so closing in on a standing queue at
    20 m/s looks like closing in at 5 m/s and it brakes too late. Where ``v - v_leader >
    dv_max`` the bound is the constant deceleration that brings the approach rate to 0 before
    the gap shrinks to :data:`KINEMATIC_STOP_GAP`: ``-(v - v_l)^2 / (2 (s - s_stop))``;
    elsewhere ``+inf`` (no bound).
    """
    dv = v - np.nan_to_num(v_leader)
    use = ~np.isnan(gap) & (dv > dv_max)
    room = np.maximum(np.nan_to_num(gap) - KINEMATIC_STOP_GAP, 0.1)
    return np.where(use, -(dv * dv) / (2.0 * room), np.inf)


def compute_step(model: CarFollowingModel, v: np.ndarray, gap: np.ndarray,
                 v_leader: np.ndarray, accel_max: np.ndarray, decel_max: np.ndarray,
                 max_speed: np.ndarray, dt: float, kinematic: np.ndarray | None = None,
                 emergency_decel: np.ndarray | None = None) -> StepCommand:
    """Next commanded speeds for vehicles driven by ``model`` (all arrays of equal length).

    ``kinematic`` (bool per vehicle) applies :func:`kinematic_bound`; where it binds, braking
    may reach ``emergency_decel`` [m/s^2] instead of ``decel_max``. :attr:`StepCommand.
    interventions` counts the vehicles where it did.
    """
    x, clamped = model.domain.clamp(model_inputs(model, v, gap, v_leader))
    raw = model.predict_rows(x)
    accel = np.clip(raw, -decel_max, accel_max)
    interventions = 0
    if kinematic is not None and kinematic.any():
        bound = np.where(kinematic, kinematic_bound(v, gap, v_leader, model.domain.dv[1]),
                         np.inf)
        binds = bound < accel
        if binds.any():
            floor = -(emergency_decel if emergency_decel is not None else decel_max)
            accel = np.where(binds, np.maximum(bound, floor), accel)
            interventions = int(binds.sum())
    v_free = v + accel * dt
    capped = int(np.count_nonzero(v_free > max_speed + 1e-9))
    v_next = np.minimum(np.maximum(v_free, 0.0), max_speed)
    return StepCommand(raw_accel=raw, accel=(v_next - v) / dt, v_next=v_next, clamped=clamped,
                       capped=capped,
                       interventions=interventions)


def count_interventions(commanded: np.ndarray, actual: np.ndarray) -> int:
    """Vehicles whose speed after the step is below the commanded speed."""
    return int(np.count_nonzero(actual < commanded - INTERVENTION_TOLERANCE))
