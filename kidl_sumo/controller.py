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

    @classmethod
    def parse(cls, value: str) -> "Failsafe":
        try:
            return cls(value)
        except ValueError:
            raise ValueError(f"unknown failsafe {value!r}; choose one of "
                             f"{[f.value for f in cls]}") from None


INTERVENTION_TOLERANCE = 1e-6
"""A SUMO speed below the commanded one by more than this counts as an intervention [m/s]."""


@dataclass
class StepCommand:
    """What the controller decided for a batch of vehicles in one step."""

    raw_accel: np.ndarray  # model output [m/s^2]
    accel: np.ndarray  # applied acceleration after clipping and the v >= 0 floor [m/s^2]
    v_next: np.ndarray  # commanded speed for the next step [m/s]
    clamped: int  # number of vehicles whose inputs were clamped into the model's domain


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


def compute_step(model: CarFollowingModel, v: np.ndarray, gap: np.ndarray,
                 v_leader: np.ndarray, accel_max: np.ndarray, decel_max: np.ndarray,
                 max_speed: np.ndarray, dt: float) -> StepCommand:
    """Next commanded speeds for vehicles driven by ``model`` (all arrays of equal length)."""
    x, clamped = model.domain.clamp(model_inputs(model, v, gap, v_leader))
    raw = model.predict_rows(x)
    accel = np.clip(raw, -decel_max, accel_max)
    v_next = np.minimum(np.maximum(v + accel * dt, 0.0), max_speed)
    return StepCommand(raw_accel=raw, accel=(v_next - v) / dt, v_next=v_next, clamped=clamped)


def count_interventions(commanded: np.ndarray, actual: np.ndarray) -> int:
    """Vehicles whose speed after the step is below the commanded speed."""
    return int(np.count_nonzero(actual < commanded - INTERVENTION_TOLERANCE))
