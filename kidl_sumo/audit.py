"""Traffic-rule audit of a run: what KIDL vehicles and SUMO's own vehicles did wrong, per step.

``Audit(session, is_kidl)`` watches a running simulation; call :meth:`Audit.after_step` once
after every ``simulationStep`` and :meth:`Audit.as_dict` at the end (before the session closes:
SUMO's warning log is read from the session's log file). Figures, separately for the vehicles
``is_kidl`` names and for the others (``{"kidl": {...}, "sumo": {...}}``):

* ``collisions`` (each colliding pair once, counted for the collider's group), split into
  ``collisions_lane`` and ``collisions_junction`` (internal lanes, ids starting with ':'); SUMO
  must check junctions (``--collision.check-junctions``, on by default in :class:`SumoSession`);
* ``red_light_passes``: a vehicle entered a junction through a signalised link whose state was
  red ('r', or red-yellow 'u') during the step it crossed the stop line; ``yellow_entries``
  the same on yellow (legal when stopping was not possible; reported, not a violation);
* ``yield_violations``: a vehicle entered a give-way link (minor 'm', right-before-left '=',
  stop 's', allway stop 'w', off-blinking 'o', or a signal's permissive green 'g') that SUMO
  reported closed for that vehicle one step before (``vehicle.getNextLinks``' open
  flag: a foe has the right of way);
* ``speeding_vehicle_steps``: vehicle-steps with speed above ``speed_tolerance`` (1.05) x the
  allowed speed = min(lane speed limit x the vehicle's speedFactor, its maxSpeed); of these
  ``speeding_vehicle_steps_junction`` on internal lanes; ``vehicle_steps`` all vehicle-steps;
* ``emergency_stops``: vehicle-steps in SUMO's emergency-stopping list (SUMO forcing a vehicle
  to stand, e.g. "performs emergency stop at the end of lane"); ``lane_end_emergency_stops``
  those within 2 m of their lane's end (the lane-end warnings);
* ``zipper_closed_entries``: entries into a zipper link SUMO reported closed one step before
  (SUMO's own zipper merging does this routinely, so it is not a yield violation);
* ``mean_speed`` over the group's vehicle-steps [m/s];
* ``teleports``: ``{jam, yield, wrong_lane, collision, other, total}`` (causes from SUMO's
  live teleport statistics, read in the steps a teleport starts), and ``arrivals``;
* ``backstop_interventions``: for KIDL vehicles the value of ``backstop()`` (the driving
  plugin's count of SUMO overriding a command), None for SUMO's vehicles.

Cost: per vehicle one speed read; its lane and position only when the distance it may have
driven since the last read could have taken it past its lane's end, and its next link only
within two steps of a watched stop line; one state read per traffic light; SUMO's collision,
emergency-stop, teleport and arrival lists (its teleport statistics in the steps a teleport
starts). ``benchmarks/bench_audit.py`` measures it against the step.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any, Callable, Sequence

import numpy as np

from .sumo import YIELD_STATES, AuditLink, AuditReader

SPEED_TOLERANCE = 1.05
"""A vehicle-step speeds above this factor x its allowed speed [-]."""
RED_STATES = frozenset("ru")
"""Signal states where entering the junction is a red-light pass."""
YELLOW_STATES = frozenset("yY")
"""Signal states counted as yellow entries."""
GIVE_WAY_STATES = (YIELD_STATES - {"Z"}) | {"g"}
"""Link states where entering while the link is closed is a yield violation."""
STOP_LINE_REACH = 2.0
"""A front vehicle is watched when its distance to the stop line [m] is below
``STOP_LINE_REACH`` x (speed x step + 1 m): it may cross the line within the next step."""
STATS_EVERY = 100
"""Steps between two reads of SUMO's own totals (``info()['sumo_statistics']``)."""
LANE_END_REACH = 2.0
"""An emergency stop this close to the lane's end [m] is a lane-end emergency stop."""


@dataclass
class Teleports:
    jam: int = 0
    yield_: int = 0
    wrong_lane: int = 0
    collision: int = 0
    other: int = 0
    total: int = 0

    def as_dict(self) -> dict[str, int]:
        d = asdict(self)
        d["yield"] = d.pop("yield_")
        return {k: d[k] for k in ("jam", "yield", "wrong_lane", "collision", "other", "total")}


@dataclass
class Counts:
    """Figures of one group of vehicles (see the module docstring)."""

    collisions: int = 0
    collisions_lane: int = 0
    collisions_junction: int = 0
    red_light_passes: int = 0
    yellow_entries: int = 0
    yield_violations: int = 0
    speeding_vehicle_steps: int = 0
    speeding_vehicle_steps_junction: int = 0
    vehicle_steps: int = 0
    lane_end_emergency_stops: int = 0
    emergency_stops: int = 0
    zipper_closed_entries: int = 0
    teleports: Teleports = field(default_factory=Teleports)
    arrivals: int = 0
    junction_entries: int = 0  # watched links entered (signalised or give-way)
    max_speed_ratio: float = 0.0  # highest speed / allowed speed seen [-]
    speed_sum: float = 0.0  # sum of speeds over vehicle-steps [m/s]
    yield_violations_by_state: dict[str, int] = field(default_factory=dict)

    def as_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["teleports"] = self.teleports.as_dict()
        d["max_speed_ratio"] = round(self.max_speed_ratio, 4)
        d["mean_speed"] = (round(self.speed_sum / self.vehicle_steps, 4) if self.vehicle_steps
                           else None)  # [m/s]
        del d["speed_sum"]
        return d


class Audit:
    """Counts traffic-rule violations of KIDL vehicles and of SUMO's vehicles, per step.

    ``session``: a :class:`kidl_sumo.sumo.SumoAdapter` (a :class:`SumoSession` or an attached
    libsumo/traci connection). ``is_kidl``: a set of vehicle ids or a predicate, asked once per
    vehicle, the first time :meth:`after_step` sees it (so it must be right from the step
    after the vehicle departed). ``backstop``: returns the driving plugin's backstop
    interventions (KIDL only). Side effects: none on the simulation (reads only).
    """

    def __init__(self, session: Any,
                 is_kidl: Callable[[str], bool] | set[str] | frozenset[str] | None = None,
                 *, backstop: Callable[[], int | None] | None = None,
                 speed_tolerance: float = SPEED_TOLERANCE) -> None:
        self.reader = AuditReader(session)
        if is_kidl is None:
            is_kidl = _by_type(session, lambda t: bool(
                session.type_param(t, "kidl.model").strip()))
        self._is_kidl = is_kidl.__contains__ if isinstance(is_kidl, (set, frozenset)) \
            else is_kidl
        self._backstop = backstop
        self.tol = float(speed_tolerance)
        self.dt = float(session.dt)
        links = self.reader.watched_links()
        self._link: dict[tuple[str, str], AuditLink] = {(lk.lane, lk.via): lk for lk in links}
        self._watched_set = frozenset(lk.lane for lk in links)
        self._tls_ids = sorted({lk.tls for lk in links if lk.tls})
        self.counts = {True: Counts(), False: Counts()}
        self._group: dict[str, bool] = {}
        self._slot: dict[str, int] = {}  # vehicle -> index into the arrays below
        self._arr: dict[str, np.ndarray] = {
            "kidl": np.zeros(0, dtype=bool), "sf": np.zeros(0), "vmax": np.zeros(0),
            "allowed": np.zeros(0), "v_prev": np.zeros(0), "remaining": np.zeros(0),
            "junction": np.zeros(0, dtype=bool)}
        self._lane: list[str] = []
        self._free: list[int] = []
        self._candidates: dict[str, tuple[str, str, str, bool]] = {}
        self._pairs: set[tuple[str, str]] = set()
        self._teleport_stats = self.reader.teleport_stats()
        self._stats0 = dict(self.reader.teleport_stats(all_stats=True))
        self._steps = 0
        self.junction_collisions_checked = self.reader.junction_collisions_checked()

    @classmethod
    def for_plugin(cls, session: Any, plugin: Any, **kw: Any) -> "Audit":
        """An audit whose KIDL group is the vTypes ``plugin`` (a :class:`KidlPlugin`) drives,
        with its backstop count (``stats.backstop_actions``)."""
        pick = plugin.is_kidl_type

        def backstop() -> int | None:
            return plugin.stats.as_dict().get("backstop_actions")
        return cls(session, _by_type(session, pick), backstop=backstop, **kw)

    def step(self) -> None:
        """Alias of :meth:`after_step` (the runner's observer protocol)."""
        self.after_step()

    # -- groups ----------------------------------------------------------------------------------
    def _kidl(self, vid: str) -> bool:
        g = self._group.get(vid)
        if g is None:
            g = self._group[vid] = bool(self._is_kidl(vid))
        return g

    def _new_vehicle(self, vid: str) -> int:
        """A slot in the per-vehicle arrays for a vehicle first seen (or back from a
        teleport): group, speedFactor, maxSpeed [m/s]; lane unknown (read at once)."""
        k = self._free.pop() if self._free else self._grow()
        a = self._arr
        a["kidl"][k] = self._kidl(vid)
        a["sf"][k] = self.reader.speed_factor(vid)
        a["vmax"][k] = a["allowed"][k] = self.reader.max_speed(vid)
        a["v_prev"][k] = a["remaining"][k] = 0.0
        a["junction"][k] = False
        self._lane[k] = ""
        self._slot[vid] = k
        return k

    def _grow(self) -> int:
        """Double the per-vehicle arrays; return the first new slot (the rest are free)."""
        old = len(self._lane)
        size = max(64, 2 * old)
        for key, arr in self._arr.items():
            new = np.zeros(size, dtype=arr.dtype)
            new[:old] = arr
            self._arr[key] = new
        self._lane += [""] * (size - old)
        self._free += list(range(size - 1, old, -1))
        return old

    def _drop(self, vid: str) -> None:
        k = self._slot.pop(vid, None)
        if k is not None:
            self._free.append(k)

    # -- per step ----------------------------------------------------------------------------------
    def after_step(self) -> None:
        """Count what happened in the step SUMO just made."""
        r = self.reader
        self._steps += 1
        states = r.tls_states(self._tls_ids) if self._tls_ids else {}
        ids = r.vehicle_ids()
        present = set(ids)
        self._check_entries(states, present)
        self._check_vehicles(ids)
        for collider, victim, lane in r.collisions():
            pair = (collider, victim)
            if pair in self._pairs:  # with collision.action warn a crash persists
                continue
            self._pairs.add(pair)
            c = self.counts[self._kidl(collider)]
            c.collisions += 1
            if lane.startswith(":"):
                c.collisions_junction += 1
            else:
                c.collisions_lane += 1
        for vid in r.emergency_stopping():
            c = self.counts[self._kidl(vid)]
            c.emergency_stops += 1
            if vid in present and r.distance_to_end(vid, r.lane_of(vid)) <= LANE_END_REACH:
                c.lane_end_emergency_stops += 1
        starts = r.teleport_starts()
        if starts:
            self._count_teleports(starts)
            for vid in starts:  # read its lane afresh when it is back
                self._drop(vid)
        for vid in r.arrived():
            self.counts[self._kidl(vid)].arrivals += 1
            self._drop(vid)
            self._candidates.pop(vid, None)
        if self._steps % STATS_EVERY == 0:
            self._sumo_statistics()

    def _count_teleports(self, starts: tuple[str, ...]) -> None:
        """Attribute the rise of SUMO's teleport counters this step to the vehicles."""
        now = self.reader.teleport_stats()
        rise = {k: now[k] - self._teleport_stats[k] for k in now}
        self._teleport_stats = now
        for vid in starts:
            t = self.counts[self._kidl(vid)].teleports
            t.total += 1
            for key, attr in (("jam", "jam"), ("yield", "yield_"), ("wrongLane", "wrong_lane")):
                if rise.get(key, 0) > 0:
                    rise[key] -= 1
                    setattr(t, attr, getattr(t, attr) + 1)
                    break
            else:
                if any(vid in p for p in self._pairs):
                    t.collision += 1
                else:
                    t.other += 1

    def _check_entries(self, states: dict[str, str], present: set[str]) -> None:
        """Vehicles that were about to cross a watched stop line: did they, and how?"""
        r = self.reader
        for vid, (lane, via, state, is_open) in self._candidates.items():
            if vid not in present:
                continue
            now = r.lane_of(vid)
            if now != via and not (now.startswith(":") and now.rsplit("_", 2)[0]
                                   == via.rsplit("_", 2)[0]):
                continue
            link = self._link[(lane, via)]
            c = self.counts[self._kidl(vid)]
            c.junction_entries += 1
            if link.tls:
                ch = states[link.tls][link.index]
                if ch in RED_STATES:
                    c.red_light_passes += 1
                    continue
                if ch in YELLOW_STATES:
                    c.yellow_entries += 1
                    continue
            if is_open:
                continue
            if state in GIVE_WAY_STATES:
                c.yield_violations += 1
                c.yield_violations_by_state[state] = c.yield_violations_by_state.get(state, 0) + 1
            elif state == "Z":
                c.zipper_closed_entries += 1
        self._candidates = {}

    def _check_vehicles(self, ids: Sequence[str]) -> None:
        """One pass over the vehicles: speed against the allowed speed, and the vehicles that
        may cross a watched stop line in the next step (their next link is read).

        Per vehicle one speed read (mapped in C), the rest over arrays. A vehicle's lane is
        read again only when the distance it may have driven since the last read (max of
        this and last step's speed x step: an over-estimate) could have taken it past its
        lane's end, or when it is near a watched stop line."""
        n = len(ids)
        if n == 0:
            return
        r = self.reader
        slot_of = self._slot
        slots = [slot_of.get(v, -1) for v in ids]
        if -1 in slots:
            slots = [self._new_vehicle(v) if k < 0 else k for v, k in zip(ids, slots)]
        idx = np.fromiter(slots, dtype=np.intp, count=n)
        v = np.fromiter(map(r._veh_speed, ids), dtype=float, count=n)  # [m/s]
        a = self._arr
        dt = self.dt
        rem = a["remaining"][idx] - np.maximum(v, a["v_prev"][idx]) * dt
        a["v_prev"][idx] = v
        near = STOP_LINE_REACH * (v * dt + 1.0)
        stale = np.flatnonzero(rem <= near)
        if stale.size:
            get_lane, get_pos = r._veh_lane, r._veh_pos
            watched = self._watched_set
            for i in stale.tolist():
                vid = ids[i]
                k = slots[i]
                lane = get_lane(vid)
                rem[i] = r.lane_length(lane) - get_pos(vid) if lane else 0.0
                if lane != self._lane[k]:
                    self._lane[k] = lane
                    a["allowed"][k] = (min(r.lane_speed(lane) * a["sf"][k], a["vmax"][k])
                                       if lane else a["vmax"][k])
                    a["junction"][k] = lane.startswith(":")
                if lane in watched and rem[i] <= near[i]:
                    nl = r.next_link(vid)
                    if nl is not None and (lane, nl[0]) in self._link:
                        self._candidates[vid] = (lane, nl[0], nl[1], nl[2])
        a["remaining"][idx] = rem
        allowed = a["allowed"][idx]
        kidl = a["kidl"][idx]
        ratio = np.divide(v, allowed, out=np.zeros(n), where=allowed > 0)
        fast = ratio > self.tol + 1e-9
        junction = a["junction"][idx]
        for g, mask in ((True, kidl), (False, ~kidl)):
            c = self.counts[g]
            m = int(np.count_nonzero(mask))
            c.vehicle_steps += m
            if not m:
                continue
            c.speed_sum += float(v[mask].sum())
            f = fast & mask
            nf = int(np.count_nonzero(f))
            if nf:
                c.speeding_vehicle_steps += nf
                c.speeding_vehicle_steps_junction += int(np.count_nonzero(f & junction))
            c.max_speed_ratio = max(c.max_speed_ratio, float(ratio[mask].max()))

    # -- results -------------------------------------------------------------------------------
    def as_dict(self) -> dict[str, dict[str, Any]]:
        """``{"kidl": {...}, "sumo": {...}}`` (call before the session closes)."""
        kidl = self.counts[True].as_dict()
        sumo = self.counts[False].as_dict()
        kidl["backstop_interventions"] = self._backstop() if self._backstop else None
        sumo["backstop_interventions"] = None
        return {"kidl": kidl, "sumo": sumo}

    def info(self) -> dict[str, Any]:
        """How the audit counted: tolerance, watched links and signals, junction checks."""
        return {"speed_tolerance": self.tol, "watched_links": len(self._link),
                "traffic_lights": len(self._tls_ids),
                "junction_collisions_checked": self.junction_collisions_checked,
                "steps": self._steps,
                "sumo_statistics": self._sumo_statistics()}

    def _sumo_statistics(self) -> dict[str, int]:
        """SUMO's own totals since the audit started (the last read when SUMO has closed)."""
        try:
            now = self.reader.teleport_stats(all_stats=True)
            if now:
                self._stats_last = {k: v - self._stats0.get(k, 0) for k, v in
                                    now.items()}
        except Exception:  # the simulation is closed: keep the last figures
            pass
        return dict(getattr(self, "_stats_last", {}))


def totals(d: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """Both groups of :meth:`Audit.as_dict` added up (teleports per cause too)."""
    out: dict[str, Any] = {}
    steps = sum(g.get("vehicle_steps", 0) for g in d.values())
    mean = sum((g.get("mean_speed") or 0.0) * g.get("vehicle_steps", 0) for g in d.values())
    for group in d.values():
        for k, v in group.items():
            if isinstance(v, dict):
                sub = out.setdefault(k, {})
                for kk, vv in v.items():
                    sub[kk] = sub.get(kk, 0) + vv
            elif isinstance(v, bool) or v is None:
                out.setdefault(k, v)
            elif k == "max_speed_ratio":
                out[k] = max(out.get(k, 0.0), v)
            elif k == "mean_speed":
                out[k] = round(mean / steps, 4) if steps else None
            else:
                out[k] = out.get(k, 0) + v
    return out


def _by_type(session: Any, selected: Callable[[str], bool]) -> Callable[[str], bool]:
    """A vehicle predicate from a vType predicate (asked once per vType)."""
    cache: dict[str, bool] = {}

    def is_kidl(vid: str) -> bool:
        t = session.type_of(vid)
        g = cache.get(t)
        if g is None:
            g = cache[t] = bool(selected(t))
        return g
    return is_kidl


class SafetyObserver:
    """The audit as a runner observer: ``step()`` after every simulation step, ``as_dict()``
    -> ``{"safety": {"kidl": ..., "sumo": ..., "audit": info}}``."""

    def __init__(self, audit: Audit) -> None:
        self.audit = audit

    def step(self) -> None:
        self.audit.after_step()

    def as_dict(self) -> dict[str, Any]:
        return {"safety": {**self.audit.as_dict(), "audit": self.audit.info()}}


def safety_observer(session: Any, plugin: Any = None) -> SafetyObserver:
    """Observer factory for :func:`kidl_sumo.runner.run_scenario`: with the plugin, its KIDL
    vTypes and backstop count; without it, vTypes carrying ``kidl.model``."""
    audit = Audit.for_plugin(session, plugin) if plugin is not None else Audit(session)
    return SafetyObserver(audit)
