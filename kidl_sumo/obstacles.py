"""Obstacles the model sees besides its real leader: pure numerics, no SUMO calls.

A car-following model knows one thing ahead: a leader at a gap, with a speed. Everything a
KIDL vehicle must stop for is therefore given to it as a leader (DESIGN: "obstacles"):

* the stop line of a red signal it can still stop for, and of a yellow one it can stop for
  at under :data:`YELLOW_STOP_DECEL` (SUMO's own yellow rule);
* the stop line of a link where it must yield: a minor, permissive-green, equal, off-blinking,
  all-way-stop or zipper link that SUMO reports as not open; a stop sign also until the
  vehicle has come to a full stop there;
* the end of a lane its route must leave, seen from as far as it needs to stop;
* on merge edges, a car ahead on the adjacent lane whose blinker says it wants into this lane
  (merge courtesy, :func:`makes_room`), and for a car that signals a change itself, the
  leader on the target lane (it slows into the merge).

Stop lines and lane ends are *standing* leaders (speed 0) at that distance; a merging car is a
leader with its own speed. :func:`nearest` keeps, per vehicle,
the closest of the real leader and these. SUMO reads live in :mod:`kidl_sumo.sumo`; the
per-step assembly in :mod:`kidl_sumo.plugin`.
"""
from __future__ import annotations

import math

import numpy as np

NONE, LEADER, RED_LIGHT, YELLOW, YIELD, LANE_END, MERGE = range(7)
"""Obstacle kind codes (index into :data:`KINDS`)."""
KINDS = ("none", "leader", "red_light", "yellow", "yield", "lane_end", "merge")
"""Names of the obstacle kinds, as recorded."""

YELLOW_STOP_DECEL = 4.0
"""A yellow signal counts as a stop line when stopping before it needs less than this
deceleration [m/s^2] (DESIGN lesson; SUMO lets vehicles pass a yellow they cannot brake for)."""
SIGHT_DECEL = 1.5
"""Junctions and lane ends are looked up from where braking at this rate would stop the
vehicle [m/s^2] ..."""
SIGHT_MARGIN = 15.0
"""... plus this margin [m] ..."""
SIGHT_MIN = 50.0
"""... and never from closer than this [m]."""
STOPPED_SPEED = 0.1
"""A vehicle slower than this has stopped (stop signs) [m/s]."""
STOP_LINE_REACH = 6.0
"""A stop at most this far before a stop line counts as stopping at it [m]."""

MERGE_RANGE = 60.0
"""A merging car on the adjacent lane is made room for when it is at most this far ahead [m]
(its rear to the follower's front, minus the follower's minGap) ..."""
MERGE_MIN_HEADWAY = 0.5
"""... at least this time gap ahead at the follower's speed [s] (closer ones go behind it) ..."""
MERGE_MAX_DECEL_SHARE = 1.0
"""... and when matching its speed needs at most this share of the follower's comfortable
deceleration (a car standing at its lane end is not waited for on the through lanes)."""

RED_STATES = frozenset("rRu")
YELLOW_STATES = frozenset("yY")
YIELD_IF_CLOSED_STATES = frozenset("gmo=w")
"""Permissive green, minor, off-blinking, equal (right before left), all-way stop: a stop line
while SUMO reports the link not open. Zipper links (``Z``) are not: SUMO's zipper merging lets
vehicles take turns into links it reports closed, and a stop line there held the cars of the
merging road (measured on scenarios/motorway: 326 s instead of 17 s through the zipper, half
of them still queued at 600 s); the safe speed (mode 25 on zipper approaches) decides. An approaching foe alone does not make one:
waiting on every foe SUMO announces (``hasFoe``) cut arrivals on a signalised grid to 41 % of
SUMO's (measured); gap acceptance is left to SUMO's safe speed near junctions (the plugin's
``junction_safe_speed``)."""


def sight_distance(v: np.ndarray) -> np.ndarray:
    """How far ahead junctions and lane ends are looked up [m] at speed ``v`` [m/s]."""
    return np.maximum(SIGHT_MIN, v * v / (2.0 * SIGHT_DECEL) + SIGHT_MARGIN)


def stop_decel(v: float, dist: float) -> float:
    """Constant deceleration that stops from ``v`` [m/s] within ``dist`` [m], [m/s^2]."""
    return v * v / (2.0 * max(dist, 1e-3))


def link_obstacle(state: str, has_prio: bool, is_open: bool, has_foe: bool, v: float,
                  dist: float, decel: float, emergency_decel: float,
                  stopped_here: bool) -> int:
    """Obstacle kind at a stop line ``dist`` [m] ahead for one link as SUMO reports it.

    ``state`` is SUMO's one-letter link state; ``decel`` and ``emergency_decel`` the vType's
    [m/s^2]; ``stopped_here`` whether the vehicle has already stood at this stop line (stop
    signs need a full stop first). A yellow light counts where stopping needs less than
    both ``decel`` and :data:`YELLOW_STOP_DECEL`, a red one where it needs at most
    ``emergency_decel``. ``has_foe`` is not used (see :data:`YIELD_IF_CLOSED_STATES`).
    """
    if state in RED_STATES:
        return RED_LIGHT if stop_decel(v, dist) <= emergency_decel else NONE
    if state in YELLOW_STATES:
        return YELLOW if stop_decel(v, dist) < min(decel, YELLOW_STOP_DECEL) else NONE
    if state == "s":
        return YIELD if (not stopped_here or not is_open) else NONE
    if state in YIELD_IF_CLOSED_STATES or (state == "O" and not has_prio):
        return YIELD if not is_open else NONE
    return NONE  # 'G', 'M', 'O' with priority: go


def makes_room(v: float, gap: float, v_other: float, decel: float) -> bool:
    """Whether a follower at ``v`` [m/s] takes a car merging ``gap`` [m] ahead at ``v_other``
    [m/s] as its leader (see :data:`MERGE_RANGE`), ``decel`` its comfortable deceleration
    [m/s^2]."""
    if not (0.0 <= gap <= MERGE_RANGE) or gap < MERGE_MIN_HEADWAY * v:
        return False
    closing = max(v - v_other, 0.0)
    return closing * closing / (2.0 * max(gap, 1e-3)) <= MERGE_MAX_DECEL_SHARE * decel


def nearest(gap: np.ndarray, v_leader: np.ndarray, kind: np.ndarray, ob_gap: np.ndarray,
            ob_speed: np.ndarray, ob_kind: np.ndarray) -> None:
    """Where an obstacle (finite ``ob_gap`` [m]) is nearer than the current one (NaN = none),
    it becomes the leader: gap, speed [m/s] and kind are overwritten in place."""
    use = np.isfinite(ob_gap) & (np.isnan(gap) | (ob_gap < gap))
    gap[use] = ob_gap[use]
    v_leader[use] = ob_speed[use]
    kind[use] = ob_kind[use]


def approach_speed(v_limit: float, dist: float, decel: float) -> float:
    """Highest speed [m/s] from which braking at ``decel`` [m/s^2] reaches ``v_limit``
    [m/s] (a slower lane ahead, e.g. a turn) within ``dist`` [m]."""
    return math.sqrt(v_limit * v_limit + 2.0 * decel * max(dist, 0.0))
