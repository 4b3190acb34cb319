"""The libsumo adapter: the only module of the project that calls libsumo.

Side effects, all undone by :meth:`SumoSession.close`:

* starts one SUMO simulation in this process (libsumo: one per process);
* sets the speed mode of the vehicles handed to :meth:`SumoSession.take_control`;
* writes SUMO's error log to a temporary file, read back into error messages.

SUMO is found through the ``eclipse-sumo`` wheel (``import sumo`` sets SUMO_HOME), so no
environment variable is needed.
"""
from __future__ import annotations

import contextlib
import logging
import os
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from .errors import SumoError

log = logging.getLogger(__name__)

SPEED_MODE_MODEL_ONLY = 32
"""Speed mode: SUMO applies the commanded speed unchanged (no safe-speed, accel, decel checks)."""
SPEED_MODE_SUMO_SAFE = 33
"""Speed mode: as 32, but SUMO may lower the speed to its own safe speed (bit 0)."""
LEADER_LOOKAHEAD = 1000.0
"""How far ahead a leader is searched [m]."""


def _import_libsumo():
    try:
        import sumo  # noqa: F401  (sets SUMO_HOME for the wheel's binaries and data)
    except ImportError:
        pass
    if "SUMO_HOME" not in os.environ:
        try:
            import sumo as _sumo
            os.environ["SUMO_HOME"] = _sumo.SUMO_HOME
        except (ImportError, AttributeError):
            pass
    import libsumo
    return libsumo


class _Captured:
    text: str = ""


@contextlib.contextmanager
def _captured_stderr():
    """Copy what SUMO's C++ code writes to file descriptor 2 while loading (it is passed on
    to the real stderr afterwards), so load errors can be quoted in one line."""
    captured = _Captured()
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile(mode="w+b") as tmp:
        os.dup2(tmp.fileno(), 2)
        try:
            yield captured
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            data = tmp.read()
            captured.text = data.decode(errors="replace")
            if data:
                os.write(2, data)


@dataclass(frozen=True)
class TypeBounds:
    """Limits of a vType used by the controller."""

    accel: float  # maximum acceleration [m/s^2]
    decel: float  # comfortable deceleration, positive [m/s^2]
    min_gap: float  # standstill gap [m]
    max_speed: float  # vehicle's maximum speed [m/s]
    length: float  # [m]
    emergency_decel: float = 9.0  # [m/s^2]


@dataclass
class LeaderState:
    """What the model needs for a batch of vehicles, read in one pass."""

    speed: np.ndarray  # follower speed [m/s]
    gap: np.ndarray  # net gap bumper to bumper [m] (SUMO's leader distance + minGap); nan if none
    leader_speed: np.ndarray  # [m/s]; nan if no leader
    leader_id: list[str]

    @property
    def has_leader(self) -> np.ndarray:
        return ~np.isnan(self.gap)


@dataclass
class FcdRows:
    """One FCD sample of all vehicles in the network."""

    ids: list[str]
    vtype: list[str]
    lane: list[str]
    pos: np.ndarray  # lane position [m]
    odometer: np.ndarray  # distance driven since departure [m]
    speed: np.ndarray  # [m/s]
    accel: np.ndarray  # [m/s^2]
    gap: np.ndarray  # [m]
    leader: list[str]


class SumoSession:
    """One running SUMO simulation driven through libsumo."""

    def __init__(self, sumocfg: str | Path, *, step_length: float = 0.1, seed: int = 42,
                 end: float | None = None, extra_args: Sequence[str] = (),
                 collision_action: str = "warn") -> None:
        self.libsumo = _import_libsumo()
        self.sumocfg = Path(sumocfg)
        self._errlog = tempfile.NamedTemporaryFile(prefix="kidl-sumo-", suffix=".log",
                                                   delete=False)
        self._errlog.close()
        args = ["sumo", "-c", str(self.sumocfg),
                "--step-length", f"{step_length:g}",
                "--step-method.ballistic", "true",
                "--collision.action", collision_action,
                "--collision.mingap-factor", "0",
                "--seed", str(seed),
                "--no-step-log", "true",
                "--duration-log.disable", "true",
                "--error-log", self._errlog.name]
        if end is not None:
            args += ["--end", f"{end:g}"]
        args += list(extra_args)
        self.args = args
        self._open = False
        self._controlled: set[str] = set()
        self._type_cache: dict[str, TypeBounds] = {}
        self._known_speed: dict[str, float] = {}  # speeds commanded in mode 32 [m/s]
        self._commanded: set[str] = set()  # vehicles that hold a commanded speed
        self._cache_speeds = True
        raw = getattr(self.libsumo, "_libsumo", None)
        veh = self.libsumo.vehicle
        self._raw_get_speed = getattr(raw, "vehicle_getSpeed", veh.getSpeed)
        self._raw_get_leader = getattr(raw, "vehicle_getLeader", veh.getLeader)
        self._raw_set_speed = getattr(raw, "vehicle_setSpeed", veh.setSpeed)
        with _captured_stderr() as captured:
            try:
                self.libsumo.start(args)
                failure = None
            except Exception as exc:  # libsumo raises TraCIException / FatalTraCIError
                failure = exc
        if failure is not None:
            lines = [ln.strip() for ln in captured.text.splitlines() if ln.strip()]
            errors = [ln for ln in lines if ln.startswith("Error")]
            text = self._sumo_error_text() or " | ".join(errors[:5]) or str(failure)
            self._cleanup_log()
            raise SumoError(self.sumocfg, f"SUMO failed to load the scenario: {text}"
                            ) from failure
        self._open = True
        self.dt = float(self.libsumo.simulation.getDeltaT())  # [s]

    # -- lifecycle ---------------------------------------------------------------------------
    def _sumo_error_text(self) -> str:
        try:
            lines = Path(self._errlog.name).read_text(errors="replace").strip().splitlines()
        except OSError:
            return ""
        lines = [ln.strip() for ln in lines if ln.strip()]
        errors = [ln for ln in lines if ln.startswith("Error")] or lines
        return " | ".join(errors[:5])

    def _cleanup_log(self) -> None:
        try:
            os.unlink(self._errlog.name)
        except OSError:
            pass

    def close(self) -> None:
        """Close SUMO (safe to call twice, and from error handlers)."""
        if self._open:
            self._open = False
            try:
                self.libsumo.close()
            except Exception as exc:  # closing a crashed simulation may raise; report, go on
                log.warning("closing SUMO raised: %s", exc)
        self._cleanup_log()

    def __enter__(self) -> "SumoSession":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- time ----------------------------------------------------------------------------------
    @property
    def time(self) -> float:
        return float(self.libsumo.simulation.getTime())  # [s]

    def step(self) -> None:
        try:
            self.libsumo.simulationStep()
        except Exception as exc:
            raise SumoError(self.sumocfg, f"SUMO stopped at t={self.time:.1f} s: "
                                          f"{self._sumo_error_text() or exc}") from exc

    def expects_more(self) -> bool:
        """True while vehicles are running or still to be inserted."""
        return self.libsumo.simulation.getMinExpectedNumber() > 0

    def end_time(self) -> float:
        return float(self.libsumo.simulation.getEndTime())

    # -- vehicles ------------------------------------------------------------------------------
    def departed(self) -> tuple[str, ...]:
        return self.libsumo.simulation.getDepartedIDList()

    def arrived(self) -> tuple[str, ...]:
        return self.libsumo.simulation.getArrivedIDList()

    def vehicle_ids(self) -> tuple[str, ...]:
        return self.libsumo.vehicle.getIDList()

    def type_of(self, vid: str) -> str:
        return self.libsumo.vehicle.getTypeID(vid)

    def type_param(self, type_id: str, key: str) -> str:
        """A ``<param>`` of a vType; empty string when absent."""
        return self.libsumo.vehicletype.getParameter(type_id, key)

    def type_bounds(self, type_id: str) -> TypeBounds:
        tb = self._type_cache.get(type_id)
        if tb is None:
            vt = self.libsumo.vehicletype
            tb = TypeBounds(accel=vt.getAccel(type_id), decel=vt.getDecel(type_id),
                            min_gap=vt.getMinGap(type_id), max_speed=vt.getMaxSpeed(type_id),
                            length=vt.getLength(type_id),
                            emergency_decel=vt.getEmergencyDecel(type_id))
            self._type_cache[type_id] = tb
        return tb

    def take_control(self, vid: str, *, sumo_safe: bool = False) -> None:
        """Hand a vehicle's speed to the caller (speed mode 32, or 33 with SUMO's safe speed).

        In mode 32 SUMO applies a commanded speed unchanged, so the adapter remembers what it
        commanded and does not read it back every step (:meth:`resync_speeds` checks this).
        In mode 33 SUMO may change it, so speeds are always read.
        """
        self.libsumo.vehicle.setSpeedMode(vid, SPEED_MODE_SUMO_SAFE if sumo_safe
                                          else SPEED_MODE_MODEL_ONLY)
        self._controlled.add(vid)
        self._cache_speeds = self._cache_speeds and not sumo_safe

    def forget(self, vid: str) -> None:
        """Drop a vehicle that left the network."""
        self._controlled.discard(vid)
        self._known_speed.pop(vid, None)
        self._commanded.discard(vid)

    def invalidate_speeds(self, vids: Sequence[str]) -> None:
        """Forget remembered speeds (teleported vehicles): they are read on the next pass."""
        for vid in vids:
            self._known_speed.pop(vid, None)
            self._commanded.discard(vid)

    def resync_speeds(self) -> int:
        """Read every controlled vehicle's speed; return how many differed from the command."""
        get_speed = self._raw_get_speed
        mismatches = 0
        for vid, v in list(self._known_speed.items()):
            actual = get_speed(vid)
            if abs(actual - v) > 1e-9:
                mismatches += 1
                self._known_speed[vid] = actual
        return mismatches

    def read_leader_states(self, vids: Sequence[str], min_gaps: np.ndarray,
                           lookahead: float = LEADER_LOOKAHEAD) -> LeaderState:
        """Speed, net gap (SUMO's leader distance + minGap) and leader speed, one pass.

        Uses libsumo's raw bindings (the Python wrappers double the cost of each call).
        """
        get_speed, get_leader = self._raw_get_speed, self._raw_get_leader
        known = self._known_speed
        speed_list = [known.get(vid) for vid in vids]
        if None in speed_list:
            speed_list = [get_speed(vid) if v is None else v
                          for vid, v in zip(vids, speed_list)]
        leaders = [get_leader(vid, lookahead) for vid in vids]
        lid = [ld for ld, _ in leaders]
        dist = np.fromiter((d for _, d in leaders), dtype=float, count=len(vids))
        has = np.fromiter((bool(ld) for ld in lid), dtype=bool, count=len(vids))
        nan = float("nan")
        vl_list = [(known.get(ld) if ld else nan) for ld in lid]
        if None in vl_list:
            vl_list = [get_speed(ld) if w is None else w for ld, w in zip(lid, vl_list)]
        gap = np.where(has, dist + min_gaps, np.nan)
        return LeaderState(speed=np.array(speed_list, dtype=float), gap=gap,
                           leader_speed=np.array(vl_list, dtype=float), leader_id=lid)

    def set_speeds(self, vids: Sequence[str], speeds: np.ndarray) -> None:
        """Command speeds [m/s] for the next step.

        A commanded speed persists in SUMO, so in mode 32 a vehicle whose command is unchanged
        (a queue standing still, cruising at a capped speed) is not commanded again.
        """
        set_speed = self._raw_set_speed
        values = speeds.tolist()
        if not self._cache_speeds:
            for vid, v in zip(vids, values):
                set_speed(vid, v)
            return
        known = self._known_speed
        for vid, v in zip(vids, values):
            if known.get(vid) != v or vid not in self._commanded:
                set_speed(vid, v)
                self._commanded.add(vid)
        known.update(zip(vids, values))

    def speeds(self, vids: Sequence[str]) -> np.ndarray:
        get_speed = self._raw_get_speed
        return np.fromiter((get_speed(v) for v in vids), dtype=float, count=len(vids))

    def read_fcd(self) -> FcdRows:
        """Position, speed, acceleration and leader of every vehicle in the network."""
        veh = self.libsumo.vehicle
        ids = list(veh.getIDList())
        n = len(ids)
        pos, odo, spd, acc, gap = (np.empty(n) for _ in range(5))
        vtype, lane, leader = [""] * n, [""] * n, [""] * n
        for i, vid in enumerate(ids):
            vtype[i] = veh.getTypeID(vid)
            lane[i] = veh.getLaneID(vid)
            pos[i] = veh.getLanePosition(vid)
            odo[i] = veh.getDistance(vid)
            spd[i] = veh.getSpeed(vid)
            acc[i] = veh.getAcceleration(vid)
            ld = veh.getLeader(vid, LEADER_LOOKAHEAD)
            if ld and ld[0]:
                leader[i] = ld[0]
                gap[i] = ld[1] + veh.getMinGap(vid)
            else:
                gap[i] = np.nan
        return FcdRows(ids, vtype, lane, pos, odo, spd, acc, gap, leader)

    def collisions(self) -> list[dict[str, object]]:
        """Collisions of the last step: collider, victim, their vTypes, kind, lane, position."""
        return [{"collider": c.collider, "victim": c.victim, "collider_type": c.colliderType,
                 "victim_type": c.victimType, "type": c.type, "lane": c.lane,
                 "pos": round(c.pos, 2)} for c in self.libsumo.simulation.getCollisions()]

    def teleported(self) -> tuple[str, ...]:
        """Vehicles that started or ended a teleport in the last step."""
        sim = self.libsumo.simulation
        return tuple(sim.getStartingTeleportIDList()) + tuple(sim.getEndingTeleportIDList())

    def teleports(self) -> int:
        return int(self.libsumo.simulation.getStartingTeleportNumber())

    def route_length(self, vid: str) -> tuple[float, bool]:
        """(length of the vehicle's route up to its first repeat [m], whether it loops)."""
        edges = list(self.libsumo.vehicle.getRoute(vid))
        seen: list[str] = []
        for e in edges:
            if e in seen:
                break
            seen.append(e)
        loops = len(seen) < len(edges)
        road = self.libsumo.simulation.getDistanceRoad
        first = seen[0]
        length = 0.0
        if len(seen) > 1:
            last = seen[-1]
            last_len = self.libsumo.lane.getLength(f"{last}_0")
            length = road(first, 0.0, last, last_len, True)
            if loops:
                length += road(last, last_len, first, 0.0, True)
        else:
            length = self.libsumo.lane.getLength(f"{first}_0")
        return float(length), loops

    def type_ids(self) -> tuple[str, ...]:
        """All vTypes loaded (vTypeDistribution members included)."""
        return self.libsumo.vehicletype.getIDList()

    def route_position(self, vid: str) -> float:
        """Distance from the start of the vehicle's route to its front bumper [m]."""
        veh = self.libsumo.vehicle
        route = veh.getRoute(vid)
        road, pos = veh.getRoadID(vid), veh.getLanePosition(vid)
        if not route or road == route[0]:
            return float(pos)
        return float(self.libsumo.simulation.getDistanceRoad(route[0], 0.0, road, pos, True))

    def route_id(self, vid: str) -> str:
        return self.libsumo.vehicle.getRouteID(vid)

    # -- lane ends ---------------------------------------------------------------------------
    def lane_end_zone(self, lookback: float = 300.0) -> frozenset[str]:
        """Lanes (internal ones included) within ``lookback`` [m] upstream of a lane that does
        not reach every successor edge of its edge (lane drops, acceleration lanes, lanes that
        must be left to take an exit). Vehicles there may need to stop at a lane end."""
        lane_api, edge_api = self.libsumo.lane, self.libsumo.edge
        lanes = [ln for ln in lane_api.getIDList()]
        links = {ln: lane_api.getLinks(ln) for ln in lanes if not ln.startswith(":")}
        edge_of = {ln: lane_api.getEdgeID(ln) for ln in lanes}
        reach: dict[str, set[str]] = {}
        for ln, lk in links.items():
            reach.setdefault(edge_of[ln], set()).update(edge_of[t[0]] for t in lk)
        restricted = [ln for ln, lk in links.items()
                      if {edge_of[t[0]] for t in lk} != reach.get(edge_of[ln], set())
                      and edge_api.getLaneNumber(edge_of[ln]) > 1]
        upstream: dict[str, list[tuple[str, float]]] = {}
        for ln, lk in links.items():
            for t in lk:
                to, via = t[0], t[4]
                if via:
                    upstream.setdefault(via, []).append((ln, lane_api.getLength(ln)))
                    upstream.setdefault(to, []).append((via, lane_api.getLength(via)))
                else:
                    upstream.setdefault(to, []).append((ln, lane_api.getLength(ln)))
        zone: dict[str, float] = {}
        stack = [(ln, 0.0) for ln in restricted]
        while stack:
            ln, dist = stack.pop()
            if ln in zone and zone[ln] <= dist:
                continue
            zone[ln] = dist
            for up, length in upstream.get(ln, []):
                if dist + length <= lookback:
                    stack.append((up, dist + length))
        return frozenset(zone)

    def lanes(self, vids: Sequence[str]) -> list[str]:
        get_lane = self.libsumo.vehicle.getLaneID
        return [get_lane(v) for v in vids]

    def lane_end_distance(self, vid: str) -> float:
        """Distance [m] from the front bumper to the end of the current lane when the vehicle
        must leave that lane to follow its route (shorter than the best lane), else nan."""
        veh = self.libsumo.vehicle
        lane = veh.getLaneID(vid)
        best = veh.getBestLanes(vid)
        own = next((b for b in best if b[0] == lane), None)
        if own is None or not best:
            return float("nan")
        longest = max(b[1] for b in best)
        if own[4] and own[1] >= longest - 1.0:
            return float("nan")
        return max(0.0, own[1] - veh.getLanePosition(vid))
