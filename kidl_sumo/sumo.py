"""The SUMO adapter: the only module of the project that calls libsumo or traci.

:class:`SumoAdapter` wraps a running simulation (the libsumo module, the traci module or a
traci Connection: one code path for both backends, raw libsumo bindings on the hot path);
:class:`SumoSession` starts one (libsumo in this process, or sumo / sumo-gui over TraCI).

Side effects of a session, all undone by :meth:`SumoSession.close`:

* starts one SUMO simulation (libsumo: one per process);
* writes SUMO's error log to a temporary file, read back into error messages.

SUMO is found through the ``eclipse-sumo`` wheel (``import sumo`` sets SUMO_HOME), so no
environment variable is needed.
"""
from __future__ import annotations

import contextlib
import itertools
import logging
import os
import sys
import tempfile
from dataclasses import dataclass
from operator import itemgetter
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np

from .errors import SumoError

log = logging.getLogger(__name__)

SPEED_MODE_BACKSTOP = 24
"""Speed mode of KIDL vehicles (failsafe none/kinematic): bits 8 (right of way at junctions)
and 16 (brake for red lights) stay SUMO's as a backstop; no safe speed, no accel/decel checks,
lane speed limit respected (bit 64 off)."""
SPEED_MODE_BACKSTOP_SAFE = 25
"""Speed mode of KIDL vehicles with failsafe sumo-safe: as 24 plus bit 1 (SUMO's safe speed)."""
SPEED_MODE_SUMO_DEFAULT = 31
"""SUMO's default speed mode, restored by :meth:`SumoAdapter.release`."""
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


_TRACI_LABELS = itertools.count()
"""Unique labels for the TraCI connections this process opens."""


def _error_lines(text: str) -> str:
    """SUMO's error lines with the line after each one (where SUMO puts the reason), joined
    into one line; the closing 'Quitting (on error).' is dropped."""
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    keep: list[str] = []
    for k, ln in enumerate(lines):
        if ln.startswith("Error"):
            keep.append(ln)
            nxt = lines[k + 1] if k + 1 < len(lines) else ""
            if nxt and not nxt.startswith(("Error", "Warning", "Quitting")):
                keep.append(nxt)
    return " | ".join(dict.fromkeys(keep[:8]))


def _one_line(text: str) -> str:
    """A multi-line SUMO/TraCI message as one line, without retry and quit notices."""
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    keep = [ln for ln in lines if not ln.startswith(("Retrying", "Quitting"))]
    return " | ".join(keep or lines)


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


def _backend_of(conn: Any) -> str:
    """'libsumo' or 'traci', from the module or connection the caller passes."""
    name = getattr(conn, "__name__", "")
    if name == "libsumo" or hasattr(conn, "_libsumo"):
        return "libsumo"
    if name == "traci" or type(conn).__name__ == "Connection" or hasattr(conn, "getConnection"):
        return "traci"
    raise TypeError(f"expected the libsumo or traci module or a traci Connection, got {conn!r}")


NON_PRIORITY_STATES = frozenset("rRyYgumsw=oZ")
"""Link states (SUMO's one-letter codes) where a vehicle may have to stop at the stop line:
red, yellow, permissive green (g), red-yellow (u), minor (m), stop (s), allway stop (w),
equal/right-before-left (=), off-blinking (o), zipper (Z). 'G' and 'M' have priority; 'O' is
an unsignalled junction whose priority is the link's own."""


BLINKER_RIGHT, BLINKER_LEFT = 1, 2
"""SUMO's signal bits (``vehicle.getSignals``) of the right and left blinkers."""

LC_BUSY_BITS = (1 << 8) | (0xF << 9) | (1 << 16) | (1 << 17) | (1 << 20)
"""Lane-change state bits (SUMO's LaneChangeAction): LCA_URGENT, LCA_BLOCKED (4 bits),
LCA_AMBLOCKINGLEADER, LCA_AMBLOCKINGFOLLOWER, LCA_AMBLOCKINGFOLLOWER_DONTBRAKE."""


class SumoAdapter:
    """One running SUMO simulation seen through libsumo or traci (module or Connection).

    Every read returns SUMO's state of the current step; nothing is cached except what SUMO
    never changes during a run (vType bounds, lane lengths, the network's lane classes).
    With libsumo the raw SWIG bindings are used for the per-vehicle hot path (the Python
    wrappers double the cost of each call).

    Side effects: :meth:`take` sets a vehicle's speed mode, :meth:`command` its speed,
    :meth:`release` restores SUMO's default (speed -1, mode 31), :meth:`add_listener`
    registers a step listener (undone by :meth:`remove_listener`), :meth:`set_color` colours
    a vehicle.
    """

    def __init__(self, conn: Any) -> None:
        self.conn = conn
        self.backend = _backend_of(conn)

        def pick(name: str):
            return self.binding("vehicle", name)

        self._get_speed = pick("getSpeed")
        self._get_leader = pick("getLeader")
        self._set_speed = pick("setSpeed")
        self._get_lane = pick("getLaneID")
        self._get_pos = pick("getLanePosition")
        self._get_links = pick("getNextLinks")
        self._get_allowed = pick("getAllowedSpeed")
        self._get_own_speed = pick("getSpeedWithoutTraCI")
        self._get_lc_state = pick("getLaneChangeState")
        self._get_neighbors = pick("getNeighbors")
        self._get_signals = pick("getSignals")
        self._type_cache: dict[str, TypeBounds] = {}
        self._lane_length: dict[str, float] = {}
        self._lane_speed: dict[str, float] = {}

    def binding(self, module: str, name: str) -> Callable[..., Any]:
        """``conn.<module>.<name>``; with libsumo its raw binding (the Python wrappers double
        the cost of each call)."""
        raw = getattr(self.conn, "_libsumo", None) if self.backend == "libsumo" else None
        return (getattr(raw, f"{module}_{name}", None) if raw is not None else None) \
            or getattr(getattr(self.conn, module), name)

    # -- time ----------------------------------------------------------------------------------
    @property
    def time(self) -> float:
        return float(self.conn.simulation.getTime())  # [s]

    @property
    def dt(self) -> float:
        return float(self.conn.simulation.getDeltaT())  # [s]

    def expects_more(self) -> bool:
        """True while vehicles are running or still to be inserted."""
        return self.conn.simulation.getMinExpectedNumber() > 0

    def end_time(self) -> float:
        return float(self.conn.simulation.getEndTime())

    # -- vehicles and types ------------------------------------------------------------------
    def departed(self) -> tuple[str, ...]:
        return tuple(self.conn.simulation.getDepartedIDList())

    def arrived(self) -> tuple[str, ...]:
        return tuple(self.conn.simulation.getArrivedIDList())

    def teleport_started(self) -> tuple[str, ...]:
        return tuple(self.conn.simulation.getStartingTeleportIDList())

    def teleport_ended(self) -> tuple[str, ...]:
        return tuple(self.conn.simulation.getEndingTeleportIDList())

    def teleported(self) -> tuple[str, ...]:
        """Vehicles that started or ended a teleport in the last step."""
        return self.teleport_started() + self.teleport_ended()

    def teleports(self) -> int:
        return int(self.conn.simulation.getStartingTeleportNumber())

    def vehicle_ids(self) -> tuple[str, ...]:
        return tuple(self.conn.vehicle.getIDList())

    def type_of(self, vid: str) -> str:
        """The vehicle's concrete vType (never a vTypeDistribution id)."""
        return self.conn.vehicle.getTypeID(vid)

    def type_ids(self) -> tuple[str, ...]:
        """All vType ids SUMO knows; this list also holds vTypeDistribution ids."""
        return tuple(self.conn.vehicletype.getIDList())

    def type_param(self, type_id: str, key: str) -> str:
        """A ``<param>`` of a vType; empty string when absent."""
        return self.conn.vehicletype.getParameter(type_id, key)

    def type_vclass(self, type_id: str) -> str:
        return self.conn.vehicletype.getVehicleClass(type_id)

    def type_color(self, type_id: str) -> tuple[int, ...]:
        return tuple(self.conn.vehicletype.getColor(type_id))

    def type_bounds(self, type_id: str) -> TypeBounds:
        tb = self._type_cache.get(type_id)
        if tb is None:
            vt = self.conn.vehicletype
            tb = TypeBounds(accel=vt.getAccel(type_id), decel=vt.getDecel(type_id),
                            min_gap=vt.getMinGap(type_id), max_speed=vt.getMaxSpeed(type_id),
                            length=vt.getLength(type_id),
                            emergency_decel=vt.getEmergencyDecel(type_id))
            self._type_cache[type_id] = tb
        return tb

    def speed_factor(self, vid: str) -> float:
        return float(self.conn.vehicle.getSpeedFactor(vid))

    # -- control -------------------------------------------------------------------------------
    def take(self, vid: str, speed_mode: int) -> None:
        """Hand the vehicle's speed to the caller with ``speed_mode`` (SUMO's bit field)."""
        self.conn.vehicle.setSpeedMode(vid, speed_mode)

    def release(self, vid: str) -> None:
        """Give the vehicle back to SUMO's own car-following model (speed -1, mode 31)."""
        veh = self.conn.vehicle
        veh.setSpeed(vid, -1.0)
        veh.setSpeedMode(vid, SPEED_MODE_SUMO_DEFAULT)

    def command(self, vids: Sequence[str], speeds: np.ndarray) -> None:
        """setSpeed [m/s] for each vehicle (it holds in SUMO until changed)."""
        for _ in map(self._set_speed, vids, speeds.tolist()):
            pass

    def set_color(self, vid: str, rgba: tuple[int, ...]) -> None:
        self.conn.vehicle.setColor(vid, rgba)

    def add_listener(self, step: Callable[[float], bool]) -> int:
        """Register ``step(t)`` to run after every simulationStep; returns the listener id."""
        base = self.conn.StepListener if hasattr(self.conn, "StepListener") else None
        if base is None:
            import traci
            base = traci.StepListener

        class _Listener(base):  # type: ignore[misc, valid-type]
            def step(self, t=0):
                return step(t)
        return self.conn.addStepListener(_Listener())

    def remove_listener(self, listener_id: int) -> None:
        self.conn.removeStepListener(listener_id)

    # -- per-step reads (SUMO's state of this step) ------------------------------------------
    def speeds(self, vids: Sequence[str]) -> np.ndarray:
        """Speeds [m/s] read from SUMO."""
        return np.fromiter(map(self._get_speed, vids), dtype=float, count=len(vids))

    def leaders(self, vids: Sequence[str], lookahead: float = LEADER_LOOKAHEAD
                ) -> tuple[list[str], np.ndarray]:
        """Leader ids ('' for none) and SUMO's leader distances [m] (gap minus minGap; NaN
        for none)."""
        get_leader = self._get_leader
        pairs = [get_leader(v, lookahead) for v in vids]
        if self.backend == "traci" and None in pairs:  # traci: None, libsumo: ('', -1)
            pairs = [p or ("", -1.0) for p in pairs]
        n = len(pairs)
        lid = list(map(itemgetter(0), pairs))
        dist = np.fromiter(map(itemgetter(1), pairs), dtype=float, count=n)
        dist[~np.fromiter(map(bool, lid), dtype=bool, count=n)] = np.nan
        return lid, dist

    def speeds_without_traci(self, vids: Sequence[str]) -> np.ndarray:
        """The speed SUMO's own model (car following and lane-change adjustments) chose for
        each vehicle in the last step, before the commanded speed replaced it [m/s]."""
        return np.array(list(map(self._get_own_speed, vids)), dtype=float)

    def lane_change_busy(self, vids: Sequence[str]) -> list[bool]:
        """Whether the lane-change model of each vehicle is working on a change (urgent or
        blocked, either side) or helping one (blocking a merging leader/follower)."""
        get = self._get_lc_state
        return [bool((get(v, 1)[0] | get(v, -1)[0]) & LC_BUSY_BITS) for v in vids]

    def signals(self, vids: Sequence[str]) -> list[int]:
        """SUMO's signal bits of each vehicle (1: right blinker, 2: left blinker, ...)."""
        return list(map(self._get_signals, vids))

    def side_leaders(self, vid: str, right: bool) -> list[tuple[str, float]]:
        """Leaders on the lane to the right (``right``) or left of ``vid``: (id, distance
        [m], gap minus the vehicle's minGap as for getLeader), SUMO's ``getNeighbors``."""
        return list(self._get_neighbors(vid, 3 if right else 2) or ())

    def lanes(self, vids: Sequence[str]) -> list[str]:
        get_lane = self._get_lane
        return [get_lane(v) for v in vids]

    def lane_positions(self, vids: Sequence[str]) -> np.ndarray:
        """Front bumper position on the current lane [m]."""
        get_pos = self._get_pos
        return np.fromiter((get_pos(v) for v in vids), dtype=float, count=len(vids))

    def allowed_speeds(self, vids: Sequence[str]) -> np.ndarray:
        """Lane speed limit for the vehicle's class x its speedFactor [m/s] (SUMO's
        ``getAllowedSpeed``)."""
        get_allowed = self._get_allowed
        return np.fromiter((get_allowed(v) for v in vids), dtype=float, count=len(vids))

    @property
    def get_speed(self) -> Callable[[str], float]:
        """The fastest per-vehicle speed getter of this backend: ``get_speed(vid)`` [m/s]."""
        return self._get_speed

    def lane_speed_limits(self) -> list[float]:
        """Speed limit of every lane, internal lanes included [m/s]."""
        lane = self.conn.lane
        return [float(lane.getMaxSpeed(ln)) for ln in lane.getIDList()]

    def lane_limit_for(self, vid: str, lane: str) -> float:
        """Speed limit of ``lane`` (the vehicle's current lane) for its vClass, before its
        speedFactor [m/s]."""
        veh = self.conn.vehicle
        allowed, top = self._get_allowed(vid), veh.getMaxSpeed(vid)
        if allowed < top - 1e-9:
            return float(allowed / veh.getSpeedFactor(vid))
        return float(self.conn.lane.getMaxSpeed(lane))

    def lane_length(self, lane: str) -> float:
        length = self._lane_length.get(lane)
        if length is None:
            length = self._lane_length[lane] = float(self.conn.lane.getLength(lane))
        return length

    def next_link(self, vid: str) -> tuple | None:
        """The first link ahead (at the end of the current lane) as SUMO reports it for this
        vehicle: (lane, hasPrio, isOpen, hasFoe, via, state, direction, length), or None."""
        links = self._get_links(vid)
        return tuple(links[0]) if links else None

    def junction_lanes(self) -> frozenset[str]:
        """Lanes (internal ones included) that end at a link where a vehicle may have to stop
        or slow down: a signal, a minor/stop/allway/equal/zipper link (see
        :data:`NON_PRIORITY_STATES`), or a link into a slower internal lane (a turn)."""
        lane_api = self.conn.lane
        out = set()
        for ln in lane_api.getIDList():
            own = lane_api.getMaxSpeed(ln)
            for link in lane_api.getLinks(ln):
                via = link[4]
                if (link[5] in NON_PRIORITY_STATES or not link[1]
                        or (via and self.lane_speed(via) < own - 1e-9)):
                    out.add(ln)
                    break
        return frozenset(out)

    def conflict_internal_lanes(self) -> frozenset[str]:
        """Internal lanes (inside junctions) that cross or merge with another internal lane
        (SUMO's ``lane.getInternalFoes``): where foes meet inside a junction."""
        lane_api = self.conn.lane
        return frozenset(ln for ln in lane_api.getIDList()
                         if ln.startswith(":") and lane_api.getInternalFoes(ln))

    def lanes_of_edges_with(self, lanes: frozenset[str]) -> frozenset[str]:
        """Every lane of the (non-internal) edges that hold one of ``lanes``."""
        lane_api, edge_api = self.conn.lane, self.conn.edge
        edges = {lane_api.getEdgeID(ln) for ln in lanes if not ln.startswith(":")}
        return frozenset(f"{e}_{k}" for e in edges for k in range(edge_api.getLaneNumber(e)))

    def merge_target_lanes(self) -> frozenset[str]:
        """Lanes entered from two or more incoming lanes (merges, zipper merges, the exits of
        a junction): vehicles from different lanes meet there, cut in where SUMO's junction
        model lets them."""
        lane_api = self.conn.lane
        sources: dict[str, set[str]] = {}
        for ln in lane_api.getIDList():
            if ln.startswith(":"):
                continue
            for link in lane_api.getLinks(ln):
                sources.setdefault(link[0], set()).add(ln)
        return frozenset(ln for ln, src in sources.items() if len(src) > 1)

    def zipper_lanes(self) -> frozenset[str]:
        """Lanes ending at a zipper link (SUMO's zipper merging decides who goes first)."""
        lane_api = self.conn.lane
        return frozenset(ln for ln in lane_api.getIDList()
                         if any(link[5] == "Z" for link in lane_api.getLinks(ln)))

    def lane_speed(self, lane: str) -> float:
        """A lane's speed limit [m/s] (read once; see :meth:`lane_limit_for` for live)."""
        v = self._lane_speed.get(lane)
        if v is None:
            v = self._lane_speed[lane] = float(self.conn.lane.getMaxSpeed(lane))
        return v

    def collisions(self) -> list[dict[str, object]]:
        """Collisions of the last step: collider, victim, their vTypes, kind, lane, position."""
        return [{"collider": c.collider, "victim": c.victim, "collider_type": c.colliderType,
                 "victim_type": c.victimType, "type": c.type, "lane": c.lane,
                 "pos": round(c.pos, 2)} for c in self.conn.simulation.getCollisions()]

    def route_length(self, vid: str) -> tuple[float, bool]:
        """(length of the vehicle's route up to its first repeat [m], whether it loops)."""
        edges = list(self.conn.vehicle.getRoute(vid))
        seen: list[str] = []
        for e in edges:
            if e in seen:
                break
            seen.append(e)
        loops = len(seen) < len(edges)
        road = self.conn.simulation.getDistanceRoad
        first = seen[0]
        length = 0.0
        if len(seen) > 1:
            last = seen[-1]
            last_len = self.conn.lane.getLength(f"{last}_0")
            length = road(first, 0.0, last, last_len, True)
            if loops:
                length += road(last, last_len, first, 0.0, True)
        else:
            length = self.conn.lane.getLength(f"{first}_0")
        return float(length), loops

    def route_position(self, vid: str) -> float:
        """Distance from the start of the vehicle's route to its front bumper [m]."""
        veh = self.conn.vehicle
        route = veh.getRoute(vid)
        road, pos = veh.getRoadID(vid), veh.getLanePosition(vid)
        if not route or road == route[0]:
            return float(pos)
        return float(self.conn.simulation.getDistanceRoad(route[0], 0.0, road, pos, True))

    def route_id(self, vid: str) -> str:
        return self.conn.vehicle.getRouteID(vid)

    # -- lane ends ---------------------------------------------------------------------------
    def lane_end_zone(self, lookback: float = 300.0) -> frozenset[str]:
        """Lanes (internal ones included) within ``lookback`` [m] upstream of a lane that does
        not reach every successor edge of its edge (lane drops, acceleration lanes, lanes that
        must be left to take an exit). Vehicles there may need to stop at a lane end."""
        lane_api, edge_api = self.conn.lane, self.conn.edge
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

    def lane_end_distance(self, vid: str) -> float:
        """Distance [m] from the front bumper to the end of the current lane when the vehicle
        must leave that lane to follow its route (shorter than the best lane), else nan."""
        veh = self.conn.vehicle
        lane = veh.getLaneID(vid)
        best = veh.getBestLanes(vid)
        own = next((b for b in best if b[0] == lane), None)
        if own is None or not best:
            return float("nan")
        longest = max(b[1] for b in best)
        if own[4] and own[1] >= longest - 1.0:
            return float("nan")
        return max(0.0, own[1] - veh.getLanePosition(vid))


class SumoSession(SumoAdapter):
    """One SUMO simulation started by the project: libsumo in this process (default), or a
    ``sumo`` / ``sumo-gui`` process over TraCI (``backend="traci"``; ``gui=True`` opens
    sumo-gui, which starts running at once and closes at the end).

    Junction collisions are checked (``--collision.check-junctions true``) unless
    ``extra_args`` says otherwise.
    """

    def __init__(self, sumocfg: str | Path, *, step_length: float = 0.1, seed: int = 42,
                 end: float | None = None, extra_args: Sequence[str] = (),
                 collision_action: str = "warn", backend: str = "libsumo",
                 gui: bool = False) -> None:
        if gui:
            backend = "traci"
        if backend not in ("libsumo", "traci"):
            raise ValueError(f"backend must be 'libsumo' or 'traci', got {backend!r}")
        self.sumocfg = Path(sumocfg)
        self._errlog = tempfile.NamedTemporaryFile(prefix="kidl-sumo-", suffix=".log",
                                                   delete=False)
        self._errlog.close()
        args = ["sumo-gui" if gui else "sumo", "-c", str(self.sumocfg),
                "--step-length", f"{step_length:g}",
                "--step-method.ballistic", "true",
                "--collision.action", collision_action,
                "--collision.mingap-factor", "0",
                "--collision.check-junctions", "true",
                "--seed", str(seed),
                "--no-step-log", "true",
                "--duration-log.disable", "true",
                "--error-log", self._errlog.name]
        if gui:
            args += ["--start", "true", "--quit-on-end", "true"]
        if end is not None:
            args += ["--end", f"{end:g}"]
        args += list(extra_args)
        self.args = args
        self._open = False
        failure: Exception | None = None
        with _captured_stderr() as captured:
            try:
                conn = self._start(backend, args)
            except Exception as exc:  # libsumo/traci raise TraCIException / FatalTraCIError
                failure = exc
        if failure is not None:
            text = (self._sumo_error_text() or _error_lines(captured.text)
                    or _one_line(str(failure)))
            self._cleanup_log()
            raise SumoError(self.sumocfg, f"SUMO failed to load the scenario: {text}"
                            ) from failure
        self.libsumo = conn  # legacy name: the libsumo module or the traci Connection
        SumoAdapter.__init__(self, conn)
        self._open = True

    @staticmethod
    def _start(backend: str, args: list[str]) -> Any:
        """Start SUMO; return the libsumo module or the traci Connection."""
        libsumo = _import_libsumo()  # also sets SUMO_HOME for the wheel's binaries
        if backend == "libsumo":
            libsumo.start(args)
            return libsumo
        import sumolib
        import traci
        label = f"kidl-{os.getpid()}-{next(_TRACI_LABELS)}"
        cmd = [sumolib.checkBinary(args[0])] + args[1:]
        traci.start(cmd, label=label)
        return traci.getConnection(label)

    # -- lifecycle ---------------------------------------------------------------------------
    def _sumo_error_text(self) -> str:
        try:
            lines = Path(self._errlog.name).read_text(errors="replace").strip().splitlines()
        except OSError:
            return ""
        text = "\n".join(lines)
        return _error_lines(text) or " | ".join(ln.strip() for ln in lines[:5] if ln.strip())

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
    def step(self) -> None:
        try:
            self.libsumo.simulationStep()
        except Exception as exc:
            raise SumoError(self.sumocfg, f"SUMO stopped at t={self.time:.1f} s: "
                                          f"{self._sumo_error_text() or exc}") from exc


# -- audit ---------------------------------------------------------------------------------------
# SUMO reads of kidl_sumo/audit.py (per lane and per signal; per vehicle only the speed, and the
# lane of vehicles near a stop line or above their speed bound). Owned by the audit's author;
# nothing above this line is used or changed by it.

YIELD_STATES = frozenset("m=swZo")
"""Unsignalled link states where a vehicle must give way (minor, right-before-left, stop,
allway stop, zipper, off-blinking); a signal's permissive green 'g' is watched as well."""


@dataclass(frozen=True)
class AuditLink:
    """A link from a normal lane into a junction that the audit watches."""

    lane: str  # incoming lane
    via: str  # first internal lane of the link
    tls: str  # traffic light controlling it, "" if none
    index: int  # link index in the signal's state string, -1 if none
    state: str  # SUMO's state letter when unsignalled (M, m, =, s, w, Z, o)


class AuditReader:
    """Per-step reads of the audit on a :class:`SumoAdapter` (libsumo or traci)."""

    def __init__(self, sim: SumoAdapter) -> None:
        self.sim = sim
        self.conn = sim.conn
        self._veh_speed = sim.binding("vehicle", "getSpeed")
        self._veh_lane = sim.binding("vehicle", "getLaneID")
        self._veh_pos = sim.binding("vehicle", "getLanePosition")
        self._veh_links = sim.binding("vehicle", "getNextLinks")
        self._lane_ids = sim.binding("lane", "getLastStepVehicleIDs")
        self._tls_state = sim.binding("trafficlight", "getRedYellowGreenState")
        self.lane_length = sim.lane_length  # [m], the adapter's cache
        self.lane_speed = sim.lane_speed  # [m/s], the adapter's cache

    # -- network (read once) -------------------------------------------------------------------
    def watched_links(self) -> list[AuditLink]:
        """Signalised links and give-way links from normal lanes into junctions."""
        tl, lane_api = self.conn.trafficlight, self.conn.lane
        signal: dict[tuple[str, str], tuple[str, int]] = {}
        for tls in tl.getIDList():
            for index, links in enumerate(tl.getControlledLinks(tls)):
                for frm, _to, via in links:
                    signal[(frm, via)] = (tls, index)
        out: list[AuditLink] = []
        for ln in lane_api.getIDList():
            if ln.startswith(":"):
                continue
            for link in lane_api.getLinks(ln):  # (to, prio, open, foe, via, state, ..)
                via, state = link[4], link[5]
                if not via:
                    continue
                tls, index = signal.get((ln, via), ("", -1))
                if tls or state in YIELD_STATES:
                    out.append(AuditLink(ln, via, tls, index, "" if tls else state))
        return out

    def min_lane_speed(self) -> float:
        """Lowest speed limit of any lane [m/s] (internal lanes included)."""
        return min(self.lane_speed(ln) for ln in self.conn.lane.getIDList())

    def junction_collisions_checked(self) -> bool | None:
        try:
            return str(self.conn.simulation.getOption("collision.check-junctions")).lower() \
                in ("true", "1")
        except Exception:  # option reads need SUMO >= 1.20 over traci; unknown then
            return None

    def teleport_stats(self, all_stats: bool = False) -> dict[str, int]:
        """SUMO's running statistics (``stats.*``): teleports total and per cause; with
        ``all_stats`` also collisions, emergency stops and emergency braking."""
        keys = ["teleports.total", "teleports.jam", "teleports.yield", "teleports.wrongLane"]
        if all_stats:
            keys += ["safety.collisions", "safety.emergencyStops", "safety.emergencyBraking"]
        get = self.conn.simulation.getParameter
        out: dict[str, int] = {}
        for k in keys:
            try:
                out[k.split(".", 1)[1] if not all_stats else k] = int(float(get("", f"stats.{k}")))
            except Exception:  # older SUMO: no live statistics
                pass
        return out

    # -- per step --------------------------------------------------------------------------------
    def tls_states(self, ids: Sequence[str]) -> dict[str, str]:
        get = self._tls_state
        return {t: get(t) for t in ids}

    def front_vehicle(self, lane: str) -> str:
        """The vehicle nearest the end of ``lane`` ("" when empty)."""
        ids = self._lane_ids(lane)
        return ids[-1] if ids else ""

    def distance_to_end(self, vid: str, lane: str) -> float:
        return self.lane_length(lane) - self._veh_pos(vid)  # [m]

    def next_link(self, vid: str) -> tuple[str, str, bool, bool] | None:
        """(via lane, state letter, open for this vehicle, a foe approaches) of the vehicle's
        next link."""
        links = self._veh_links(vid)
        if not links:
            return None
        lk = links[0]
        return lk[4], lk[5], bool(lk[2]), bool(lk[3])  # (lane, prio, open, foe, via, state..)

    def lane_of(self, vid: str) -> str:
        return self._veh_lane(vid)

    def speed(self, vid: str) -> float:
        return self._veh_speed(vid)

    def speed_factor(self, vid: str) -> float:
        return float(self.conn.vehicle.getSpeedFactor(vid))

    def max_speed(self, vid: str) -> float:
        return float(self.conn.vehicle.getMaxSpeed(vid))

    def vehicle_ids(self) -> tuple[str, ...]:
        return self.conn.vehicle.getIDList()

    def arrived(self) -> tuple[str, ...]:
        return self.conn.simulation.getArrivedIDList()

    def collisions(self) -> list[tuple[str, str, str]]:
        """(collider, victim, lane) of this step's collisions."""
        return [(c.collider, c.victim, c.lane) for c in self.conn.simulation.getCollisions()]

    def emergency_stopping(self) -> tuple[str, ...]:
        return self.conn.simulation.getEmergencyStoppingVehiclesIDList()

    def teleport_starts(self) -> tuple[str, ...]:
        return self.conn.simulation.getStartingTeleportIDList()
