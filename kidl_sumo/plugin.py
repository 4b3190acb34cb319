"""The KIDL plugin: drives the KIDL vehicles of a SUMO simulation someone else runs.

    import libsumo                       # or: import traci
    libsumo.start(["sumo", "-c", "my.sumocfg"])
    plugin = kidl_sumo.attach(libsumo)   # a step listener from now on
    while libsumo.simulation.getMinExpectedNumber() > 0:
        libsumo.simulationStep()         # the plugin commands its vehicles after each step
    plugin.detach()

In the spirit of SUMO's ``simpla``: :func:`attach` registers a step listener (or, with
``listener=False``, the caller calls :meth:`KidlPlugin.step` before each simulationStep) and
:meth:`KidlPlugin.detach` removes everything it added. Side effects on the simulation: the
speed mode of every KIDL vehicle (:data:`~kidl_sumo.sumo.SPEED_MODE_BACKSTOP`, or
:data:`~kidl_sumo.sumo.SPEED_MODE_BACKSTOP_SAFE` with the sumo-safe failsafe), its commanded
speed every step, its colour when ``color`` is given, one step listener. Lane changes stay
SUMO's.

One control step for each model's vehicles, as named stages over arrays:

read       this step's speed, leader and leader gap from SUMO (no cache)
obstacles  nearest of: leader, red/yellow stop line, yield point, lane end (obstacles.py)
model      one batched forward: raw acceleration (controller.py)
limits     vType accel/decel; speed cap = lane's allowed speed x speedFactor, vType maxSpeed
failsafe   kinematic bound where the closing rate leaves the model's domain; counted
command    setSpeed whenever the command changed or SUMO's speed differs from it
record     raw/applied acceleration, obstacle kind, gap and speed, model inputs (optional)
"""
from __future__ import annotations

import inspect
import logging
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from . import obstacles as ob
from .controller import INTERVENTION_TOLERANCE, Failsafe, compute_step
from .errors import UserInputError
from .model import CarFollowingModel, load_model
from .coverage import DEFAULT_BINS, Coverage, InputHistogram
from .scenario import (KIDL_FAILSAFE_PARAM, KIDL_MODEL_PARAM, default_model_path,
                       resolve_model_ref)
from .sumo import (BLINKER_LEFT, BLINKER_RIGHT, SPEED_MODE_BACKSTOP, SPEED_MODE_BACKSTOP_SAFE,
                   SumoAdapter)

log = logging.getLogger(__name__)

LANE_SPEED_REFRESH_STEPS = 100
"""The per-(lane, vType) speed limits are read again after this many steps (variable speed
signs, TraCI ``lane.setMaxSpeed``)."""
MERGE_FOLLOW_TARGET = True
"""Merge courtesy: a car signalling a change off a lane it must leave also follows the leader
on its target lane."""
ALL = "all"
"""``kidl_vtypes`` entry: every vType is KIDL."""
NO_KIDL = "none"
"""``kidl_vtypes`` entry: no vType is KIDL (a SUMO-only baseline through the same loop)."""
SUMO_DRIVES = -1.0
"""setSpeed value that hands the speed to SUMO's own model until the next command."""
RECORD_COLUMNS = ("time", "id", "raw_accel", "accel", "obstacle", "obstacle_gap",
                  "obstacle_speed", "v", "s", "dv", "backstop", "failsafe", "sumo_drives")
"""Columns of :meth:`KidlPlugin.drain_records` (KIDL vehicles only): time [s], vehicle id,
model output and applied acceleration [m/s^2], obstacle kind (:data:`obstacles.KINDS`), its
net gap [m] and speed [m/s] (NaN when none), the model inputs v [m/s], s [m], dv [m/s] after
clamping into the domain, whether SUMO's speed after the previous step was below that step's
command (backstop/sumo-safe), whether the kinematic failsafe bound the command, whether SUMO's
own model drove the vehicle this step (junction clearing: ``accel`` is then the model's, not
applied)."""
COLOR_MODES = ("model", "accel")
"""``color``: one colour per model, or the raw model acceleration (red brake, green accel)."""
_PALETTE = ((31, 119, 180, 255), (255, 127, 14, 255), (44, 160, 44, 255), (214, 39, 40, 255),
            (148, 103, 189, 255), (140, 86, 75, 255), (227, 119, 194, 255))


@dataclass
class PluginStats:
    """Counters since attach; :meth:`as_dict` for summary.json."""

    steps: int = 0  # control steps
    vehicles_controlled: int = 0  # distinct KIDL vehicles
    vehicle_steps: int = 0  # KIDL vehicle-steps
    clamped_inputs: int = 0  # vehicle-steps with inputs clamped into the model's domain
    model_braking_steps: int = 0  # vehicle-steps where the model itself decelerated
    hard_braking_steps: int = 0  # of which harder than the vType's decel (up to emergencyDecel)
    speed_capped_steps: int = 0  # commands lowered to the speed cap
    lane_change_capped_steps: int = 0  # caps lowered by SUMO's lane-change speed requests
    junction_clearing_steps: int = 0  # vehicle-steps SUMO's own model drove inside a junction
    backstop_actions: int = 0  # vehicle-steps SUMO drove below the command (mode 24)
    sumo_safe_interventions: int = 0  # the same for sumo-safe vehicles (mode 25)
    kinematic_interventions: int = 0  # commands lowered by the kinematic failsafe
    kinematic_vehicle_steps: int = 0
    safe_vehicle_steps: int = 0
    commands_sent: int = 0  # setSpeed calls
    obstacle_steps: dict[str, int] = field(
        default_factory=lambda: {k: 0 for k in ob.KINDS[1:]})  # vehicle-steps per kind

    @property
    def failsafe_interventions(self) -> int:
        return self.kinematic_interventions + self.sumo_safe_interventions

    def as_dict(self) -> dict[str, Any]:
        d = asdict(self)
        fs_steps = self.kinematic_vehicle_steps + self.safe_vehicle_steps
        d["failsafe_interventions"] = self.failsafe_interventions
        d["failsafe_intervention_share"] = (self.failsafe_interventions / fs_steps
                                            if fs_steps else 0.0)
        d["backstop_share"] = (self.backstop_actions / self.vehicle_steps
                               if self.vehicle_steps else 0.0)
        return d


@dataclass
class ModelGroup:
    """KIDL vehicles driven by one model, with per-vehicle arrays kept aligned."""

    model: CarFollowingModel
    path: Path | None
    index: int
    vids: list[str] = field(default_factory=list)
    rows: list[tuple] = field(default_factory=list)  # per vehicle: see _ROW
    last_cmd: np.ndarray = field(default_factory=lambda: np.zeros(0))  # [m/s]; NaN: none
    inputs: InputHistogram | None = None  # what the run fed the model (record mode)
    _arrays: dict[str, np.ndarray] | None = None
    _counts: tuple[int, int] | None = None

    @property
    def coverage(self) -> Coverage | None:
        """The label coverage stated in the model's card (None: not stated)."""
        return Coverage.from_metadata(self.model.card.metadata)

    _ROW = ("accel", "decel", "min_gap", "max_speed", "emergency_decel", "speed_factor",
            "kinematic", "safe")

    def add(self, vid: str, row: tuple) -> None:
        self.vids.append(vid)
        self.rows.append(row)
        self.last_cmd = np.append(self.last_cmd, np.nan)
        self._arrays = None

    def remove(self, vid: str) -> None:
        i = self.vids.index(vid)
        del self.vids[i], self.rows[i]
        self.last_cmd = np.delete(self.last_cmd, i)
        self._arrays = None

    def counts(self) -> tuple[int, int]:
        """(sumo-safe vehicles, kinematic-failsafe vehicles) in the group."""
        b = self.arrays()
        if self._counts is None:
            self._counts = (int(np.count_nonzero(b["safe"])),
                            int(np.count_nonzero(b["kinematic"])))
        return self._counts

    def arrays(self) -> dict[str, np.ndarray]:
        if self._arrays is None:
            self._counts = None
            a = np.array(self.rows, dtype=float).reshape(-1, len(self._ROW))
            self._arrays = {k: a[:, j] for j, k in enumerate(self._ROW)}
            self._arrays["kinematic"] = self._arrays["kinematic"] > 0
            self._arrays["safe"] = self._arrays["safe"] > 0
        return self._arrays


@dataclass
class _TypeInfo:
    group: ModelGroup
    failsafe: Failsafe
    row: tuple


class KidlPlugin:
    """Drives the KIDL vehicles of one running simulation; made by :func:`attach`."""

    def __init__(self, sim: SumoAdapter, *, model: CarFollowingModel | str | Path | None,
                 failsafe: str | Failsafe | None, kidl_vtypes: Sequence[str] | None,
                 base_dir: Path | None, trust_model: bool, record: bool,
                 color: str | None, torch_threads: int | None = 1,
                 speed_mode: int | None = None, junction_safe_speed: bool = True,
                 lane_change_speeds: bool = True, merge_courtesy: bool = False,
                 model_roots: Sequence[Path] = (), junction_clearing: bool = True) -> None:
        if color is not None and color not in COLOR_MODES:
            raise UserInputError(None, f"color must be one of {COLOR_MODES}, got {color!r}")
        self.sim = sim
        self.stats = PluginStats()
        self.record = record
        self.color = color
        self.torch_threads = torch_threads
        self.speed_mode = SPEED_MODE_BACKSTOP if speed_mode is None else int(speed_mode)
        self.junction_safe_speed = junction_safe_speed
        self.lane_change_speeds = lane_change_speeds
        self._trust = trust_model
        self._base_dir = Path(base_dir) if base_dir is not None else Path.cwd()
        self._model_roots = tuple(Path(r) for r in model_roots)
        self._forced_failsafe = (Failsafe.parse(failsafe.value if isinstance(failsafe, Failsafe)
                                                else failsafe) if failsafe is not None else None)
        self._selector = _parse_selector(kidl_vtypes)
        self._override: CarFollowingModel | None = None
        self._override_path: Path | None = None
        if isinstance(model, CarFollowingModel):
            self._override = model
        elif model is not None:
            self._override_path = Path(model).resolve()
            if not self._override_path.is_file():
                raise UserInputError(model, "model file not found")
        self._groups_by_path: dict[Any, ModelGroup] = {}
        self.groups: list[ModelGroup] = []
        self._types: dict[str, _TypeInfo | None] = {}
        self._vehicle_type: dict[str, str] = {}  # KIDL vehicle -> vType
        self._teleporting: set[str] = set()
        self._stopped_at: dict[str, str] = {}  # vehicle -> lane whose stop line it stood at
        self._safe_near: set[str] = set()  # vehicles switched to mode 25 at a minor link
        self._lane_speed: dict[tuple[str, str], float] = {}  # (lane, vType) -> limit [m/s]
        self._records: list[dict[str, Any]] = []
        self._listener: int | None = None
        self._last_time = -math.inf
        self._attached = True
        self.dt = sim.dt
        self._check_type_refs()
        self.junction_lanes = sim.junction_lanes()
        self.lane_end_zone = sim.lane_end_zone()
        self.merge_lanes = sim.lanes_of_edges_with(
            self.lane_end_zone | sim.merge_target_lanes() | sim.zipper_lanes())
        self._merge_sides = self._merge_side_table() if merge_courtesy else {}
        self.clearing_lanes = sim.conflict_internal_lanes() if junction_clearing else frozenset()
        self._uniform_speed = self._network_uniform_speed()
        for vid in sim.vehicle_ids():
            self._register(vid)

    # -- public --------------------------------------------------------------------------------
    @property
    def models(self) -> dict[str, dict[str, Any]]:
        """vType id -> {path, name, failsafe, forward} for every KIDL vType seen so far
        (``forward``: "numpy" where the checked numpy twin of the module runs, else
        "torchscript")."""
        return {t: {"path": str(i.group.path) if i.group.path else None,
                    "name": i.group.model.name, "failsafe": i.failsafe.value,
                    "forward": ("numpy" if i.group.model.numpy_forward is not None
                                else "torchscript")}
                for t, i in self._types.items() if i is not None}

    def input_coverage(self) -> dict[str, dict[str, Any]]:
        """Model file -> the inputs fed to it so far against its label coverage (record mode):
        rows, rows beyond the grid, ``share_outside_label_coverage`` (None: the card states
        no coverage)."""
        return {str(g.path or g.model.name): {k: v for k, v in
                                              g.inputs.summary(g.coverage).items() if k != "bins"}
                for g in self.groups if g.inputs is not None}

    def plot_inputs(self, folder: str | Path) -> list[Path]:
        """One PNG per model: 2-D histograms of the (s, dv) and (v, dv) inputs fed to it,
        over the region its labels cover (``model_inputs_<model>.png`` in ``folder``)."""
        return [g.inputs.plot(Path(folder) / f"model_inputs_{g.model.name}.png", g.coverage,
                              title=g.model.name)
                for g in self.groups if g.inputs is not None and g.inputs.n]

    @property
    def vehicles(self) -> list[str]:
        """KIDL vehicles driven now."""
        return [v for g in self.groups for v in g.vids]

    def step(self) -> None:
        """One control step: call it before each simulationStep (the listener does).

        Calling it twice in the same simulation step does nothing the second time."""
        t = self.sim.time
        if not self._attached or t <= self._last_time + 1e-9:
            return
        self._sync_vehicles()
        if self.stats.steps % LANE_SPEED_REFRESH_STEPS == 0:
            self._lane_speed.clear()
        speeds_now: dict[str, float] = {}
        torch_used = any(g.vids and getattr(g.model, "numpy_forward", None) is None
                         for g in self.groups)
        threads = _torch_threads(self.torch_threads if torch_used else None)
        try:
            for g in self.groups:
                if g.vids:
                    self._control(g, t, speeds_now)
        finally:
            _torch_threads(threads)
        self._last_time = t
        self.stats.steps += 1

    def detach(self) -> None:
        """Hand every KIDL vehicle back to SUMO (speed -1, speed mode 31) and remove the step
        listener. The plugin does nothing afterwards."""
        if not self._attached:
            return
        if self._listener is not None:
            self.sim.remove_listener(self._listener)
            self._listener = None
        for vid in self.vehicles:
            try:
                self.sim.release(vid)
            except Exception as exc:  # a vehicle that left since the last step
                log.debug("release %s: %s", vid, exc)
        for g in self.groups:
            g.vids.clear(), g.rows.clear()
            g.last_cmd = np.zeros(0)
            g._arrays = None
        self._attached = False

    def drain_records(self) -> dict[str, Any] | None:
        """Rows recorded since the last drain (``record=True``), as column arrays; None when
        there are none."""
        if not self._records:
            return None
        out: dict[str, Any] = {}
        for c in RECORD_COLUMNS:
            parts = [r[c] for r in self._records]
            out[c] = ([x for p in parts for x in p] if c == "id"
                      else np.concatenate(parts))
        out["obstacle"] = [ob.KINDS[k] for k in out["obstacle"]]
        self._records.clear()
        return out

    # -- vehicles ------------------------------------------------------------------------------
    def _sync_vehicles(self) -> None:
        """Vehicles that arrived or started a teleport leave their group; departed ones and
        those back from a teleport join theirs."""
        sim = self.sim
        gone = set(sim.arrived())
        tele = set(sim.teleport_started()) - gone
        back = set(sim.teleport_ended())
        for vid in gone:
            if vid in self._vehicle_type:
                if vid not in self._teleporting:
                    self._unregister(vid)
                del self._vehicle_type[vid]
            self._teleporting.discard(vid)
        for vid in tele:
            if vid in self._vehicle_type and vid not in self._teleporting:
                self._unregister(vid)
                self._teleporting.add(vid)
        for vid in back - gone:
            if vid in self._teleporting:
                self._teleporting.discard(vid)
                del self._vehicle_type[vid]
                self._register(vid)
        for vid in sim.departed():
            if vid not in self._vehicle_type:
                self._register(vid)

    def _register(self, vid: str) -> None:
        type_id = self.sim.type_of(vid)
        info = self._type_info(type_id)
        if info is None:
            return
        sf = self.sim.speed_factor(vid)
        self.sim.take(vid, SPEED_MODE_BACKSTOP_SAFE if info.failsafe is Failsafe.SUMO_SAFE
                      else self.speed_mode)
        info.group.add(vid, info.row + (sf, float(info.failsafe is Failsafe.KINEMATIC),
                                        float(info.failsafe is Failsafe.SUMO_SAFE)))
        self._vehicle_type[vid] = type_id
        self.stats.vehicles_controlled += 1
        if self._uniform_speed is not None:
            allowed = float(self.sim.allowed_speeds([vid])[0])
            expect = min(self._uniform_speed * sf, info.row[3])
            if abs(allowed - expect) > 1e-6:  # a vClass speed restriction: read per lane
                self._uniform_speed = None
        if self.color == "model":
            self.sim.set_color(vid, _PALETTE[info.group.index % len(_PALETTE)])

    def _unregister(self, vid: str) -> None:
        type_id = self._vehicle_type.get(vid)
        info = self._types.get(type_id) if type_id else None
        if info is not None and vid in info.group.vids:
            info.group.remove(vid)
        self._stopped_at.pop(vid, None)
        self._safe_near.discard(vid)

    # -- types and models --------------------------------------------------------------------
    def is_kidl_type(self, type_id: str) -> bool:
        """Whether vehicles of this (concrete) vType are KIDL vehicles in this simulation."""
        sel = self._selector
        if sel is None:
            return bool(self.sim.type_param(type_id, KIDL_MODEL_PARAM).strip())
        if NO_KIDL in sel:
            return False
        return ALL in sel or type_id in sel or self.sim.type_vclass(type_id) in sel

    def _model_path(self, type_id: str) -> Path:
        if self._override_path is not None:
            return self._override_path
        ref = self.sim.type_param(type_id, KIDL_MODEL_PARAM).strip()
        if not ref:
            return default_model_path().resolve()
        return resolve_model_ref(ref, self._base_dir, f"vType {type_id}",
                                 trust_model=self._trust, roots=self._model_roots)

    def _check_type_refs(self) -> None:
        """Refuse missing model files and bad failsafe params before the first step."""
        for type_id in self.sim.type_ids():
            if self.is_kidl_type(type_id):
                if self._override is None:
                    self._model_path(type_id)
                self._type_failsafe(type_id)

    def _type_failsafe(self, type_id: str) -> Failsafe:
        if self._forced_failsafe is not None:
            return self._forced_failsafe
        value = self.sim.type_param(type_id, KIDL_FAILSAFE_PARAM).strip() or Failsafe.NONE.value
        try:
            return Failsafe.parse(value)
        except ValueError as exc:
            raise UserInputError(None, f"vType {type_id}: {KIDL_FAILSAFE_PARAM}: {exc}"
                                 ) from None

    def _type_info(self, type_id: str) -> _TypeInfo | None:
        """The group, failsafe and bounds of a concrete vType (None: not KIDL), cached."""
        if type_id in self._types:
            return self._types[type_id]
        info = None
        if self.is_kidl_type(type_id):
            if self._override is not None:
                key, path, model = "override", None, self._override
            else:
                path = self._model_path(type_id)
                key, model = path, None
            group = self._groups_by_path.get(key)
            if group is None:
                model = model or _load(path, self._trust)
                group = ModelGroup(model=model, path=path, index=len(self.groups))
                if self.record:
                    cov = group.coverage
                    group.inputs = InputHistogram(cov.bins if cov else DEFAULT_BINS)
                self._groups_by_path[key] = group
                self.groups.append(group)
            tb = self.sim.type_bounds(type_id)
            info = _TypeInfo(group=group, failsafe=self._type_failsafe(type_id),
                             row=(tb.accel, tb.decel, tb.min_gap, tb.max_speed,
                                  tb.emergency_decel))
        self._types[type_id] = info
        return info

    def _network_uniform_speed(self) -> float | None:
        """The one speed limit of every lane [m/s] when the network has no junction lanes, no
        lane-end zone and a single limit (vehicles then need no lane reads), else None."""
        if self.junction_lanes or self.lane_end_zone or self.clearing_lanes:
            return None
        speeds = self.sim.lane_speed_limits()
        return speeds[0] if len(set(speeds)) == 1 else None

    # -- the control step --------------------------------------------------------------------
    def _control(self, g: ModelGroup, t: float, speeds_now: dict[str, float]) -> None:
        b = g.arrays()
        vids = g.vids
        v, gap, v_lead, backstop = self._read(g, b, speeds_now)
        kind = np.where(np.isnan(gap), ob.NONE, ob.LEADER).astype(np.int8)
        cap, lanes = self._obstacles_and_caps(vids, b, v, gap, v_lead, kind)
        cmd = compute_step(g.model, v, gap, v_lead, accel_max=b["accel"],
                           decel_max=b["emergency_decel"], max_speed=cap, dt=self.dt, kinematic=b["kinematic"],
                           emergency_decel=b["emergency_decel"])
        v_next, sumo_drives = self._junction_clearing(lanes, cmd.v_next)
        self._command(g, v, v_next)
        self._count(g, b, v, cap, kind, backstop, cmd)
        if self.record:
            self._record(t, g, v, gap, v_lead, kind, backstop, cmd, sumo_drives)
        if self.color == "accel":
            for vid, a in zip(vids, cmd.raw_accel.tolist()):
                self.sim.set_color(vid, _accel_color(a))

    def _junction_clearing(self, lanes: list[str] | None, v_next: np.ndarray
                           ) -> tuple[np.ndarray, np.ndarray]:
        """JUNCTION CLEARING: inside a junction, on an internal lane that crosses or merges with
        another (:data:`clearing_lanes`), SUMO's own model drives (command
        :data:`SUMO_DRIVES`): the car clears the junction as SUMO's junction model plans for
        it, so the gap acceptance of its foes holds. Measured: with the model's slower
        start inside the junction (kidl.pt starts at ~1.3 m/s^2 against the Krauss car's
        2.6), a SUMO car entering on the next green ran into a KIDL left-turner still
        crossing (scenarios/grid/grid_mix.sumocfg, seed 3). Counted as
        ``junction_clearing_steps``. Returns the commands and which vehicles SUMO drives."""
        mask = np.zeros(len(v_next), dtype=bool)
        if lanes is None or not self.clearing_lanes:
            return v_next, mask
        inside = [i for i, ln in enumerate(lanes) if ln in self.clearing_lanes]
        if not inside:
            return v_next, mask
        out = v_next.copy()
        out[inside] = SUMO_DRIVES
        mask[inside] = True
        self.stats.junction_clearing_steps += len(inside)
        return out, mask

    def _read(self, g: ModelGroup, b: dict[str, np.ndarray], speeds_now: dict[str, float]
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """READ: SUMO's speed, net gap (leader distance + minGap) and leader speed of this
        step; ``backstop``: SUMO drove below the previous command."""
        vids = g.vids
        v = self.sim.speeds(vids)
        speeds_now.update(zip(vids, v.tolist()))
        lid, dist = self.sim.leaders(vids)
        gap = dist + b["min_gap"]
        get_speed = self.sim.get_speed
        nan = math.nan
        known = speeds_now.get
        v_lead = [known(ld) if ld else nan for ld in lid]
        if None in v_lead:  # leaders that are not KIDL vehicles read so far
            v_lead = [get_speed(ld) if w is None else w for ld, w in zip(lid, v_lead)]
        v_lead = np.array(v_lead, dtype=float)
        last = g.last_cmd
        backstop = np.isfinite(last) & (v < last - INTERVENTION_TOLERANCE)
        return v, gap, v_lead, backstop

    def _obstacles_and_caps(self, vids: list[str], b: dict[str, np.ndarray], v: np.ndarray,
                            gap: np.ndarray, v_lead: np.ndarray, kind: np.ndarray
                            ) -> tuple[np.ndarray, list[str] | None]:
        """OBSTACLES and LIMITS: the nearest of leader, stop lines, yield points and lane ends
        (in place), and the speed cap [m/s] of each vehicle; with the lanes read (None on a
        network with one speed limit and no junction or lane end to look for)."""
        if self._uniform_speed is not None:
            return np.minimum(self._uniform_speed * b["speed_factor"], b["max_speed"]), None
        sim = self.sim
        lanes = sim.lanes(vids)
        cap = np.minimum(self._lane_caps(vids, lanes) * b["speed_factor"], b["max_speed"])
        near = [i for i, ln in enumerate(lanes) if ln in self.junction_lanes
                or ln in self.lane_end_zone]
        merging = ({vids[i] for i, ln in enumerate(lanes) if ln in self.merge_lanes
                    and not b["safe"][i]} if self.merge_lanes else set())
        if self.lane_change_speeds and self.merge_lanes:
            self._lane_change_caps(vids, lanes, b, cap)
        if self._merge_sides:
            self._merge_leaders(vids, lanes, b, v, gap, v_lead, kind)
        if not near:
            if (self._safe_near or merging) and self.junction_safe_speed:
                self._switch_junction_modes(vids, lanes, merging)
            return cap, lanes
        n = len(vids)
        ob_gap, ob_kind = [math.nan] * n, [ob.NONE] * n
        near_vids = [vids[i] for i in near]
        pos = sim.lane_positions(near_vids).tolist()
        sight = ob.sight_distance(v[near]).tolist()
        v_l, cap_l = v.tolist(), cap.tolist()
        decel, emerg = b["decel"].tolist(), b["emergency_decel"].tolist()
        sf, safe = b["speed_factor"].tolist(), b["safe"].tolist()
        minor_now: set[str] = merging
        for j, i in enumerate(near):
            vid, lane = vids[i], lanes[i]
            to_end = sim.lane_length(lane) - pos[j]  # front bumper to the stop line [m]
            if lane in self.junction_lanes and to_end <= sight[j]:
                link = sim.next_link(vid)
                if link is not None:
                    if not safe[i]:
                        minor_now.add(vid)
                    # inside a junction the stop line is behind: a signal's red/yellow there
                    # no longer applies, foes at internal junctions are SUMO's (mode 25)
                    k = (self._link_kind(vid, lane, link, v_l[i], to_end, decel[i], emerg[i])
                         if lane[:1] != ":" else ob.NONE)
                    if k != ob.NONE:
                        ob_gap[i], ob_kind[i] = to_end, k
                    via = link[4]
                    if via:  # slow down for a slower internal lane (a turn) ahead
                        cap_l[i] = min(cap_l[i], ob.approach_speed(
                            sim.lane_speed(via) * sf[i], to_end, decel[i]))
            if lane in self.lane_end_zone:
                d = sim.lane_end_distance(vid)
                if math.isfinite(d) and d <= sight[j] and not d >= ob_gap[i]:
                    ob_gap[i], ob_kind[i] = d, ob.LANE_END
        cap[:] = cap_l
        ob.nearest(gap, v_lead, kind, np.array(ob_gap), np.zeros(n),
                   np.array(ob_kind, dtype=np.int8))
        if self.junction_safe_speed:
            self._switch_junction_modes(vids, lanes, minor_now)
        return cap, lanes

    def _merge_side_table(self) -> dict[str, tuple[bool, bool, bool]]:
        """Merge-edge lane -> (right neighbour lane must be left, left neighbour lane must be
        left, this lane must be left): where :meth:`_merge_leaders` looks (lanes with none
        of these are left out)."""
        out: dict[str, tuple[bool, bool, bool]] = {}
        zone = self.lane_end_zone
        for ln in self.merge_lanes:
            edge, _, k = ln.rpartition("_")
            if not k.isdigit():
                continue
            right, left = f"{edge}_{int(k) - 1}", f"{edge}_{int(k) + 1}"
            sides = (right in zone and right in self.merge_lanes,
                     left in zone and left in self.merge_lanes, ln in zone)
            if any(sides):
                out[ln] = sides
        return out

    def _merge_leaders(self, vids: list[str], lanes: list[str], b: dict[str, np.ndarray],
                       v: np.ndarray, gap: np.ndarray, v_lead: np.ndarray,
                       kind: np.ndarray) -> None:
        """MERGE COURTESY (in place): on merge edges, a car ahead on an adjacent lane that must
        be left whose blinker points into this lane becomes the follower's leader (it makes
        room, :func:`obstacles.makes_room`); a car on a lane it must leave that signals a
        change follows the leader on its target lane too (it slows into the gap). Per-vehicle
        reads (signals, ``getNeighbors``) only on merge edges."""
        table = self._merge_sides
        idx = [i for i, ln in enumerate(lanes) if ln in table]
        if not idx:
            return
        sim = self.sim
        own = sim.signals([vids[i] for i in idx])
        get_speed = sim.get_speed
        n = len(vids)
        ob_gap, ob_speed = [math.nan] * n, [0.0] * n
        min_gap, decel = b["min_gap"].tolist(), b["decel"].tolist()
        v_l = v.tolist()
        for j, i in enumerate(idx):
            courtesy_r, courtesy_l, must_leave = table[lanes[i]]
            for right, courtesy in ((True, courtesy_r), (False, courtesy_l)):
                mine = MERGE_FOLLOW_TARGET and must_leave and own[j] & (BLINKER_RIGHT if right else BLINKER_LEFT)
                if not (courtesy or mine):
                    continue
                toward_me = BLINKER_LEFT if right else BLINKER_RIGHT
                for other, dist in sim.side_leaders(vids[i], right):
                    g = dist + min_gap[i]
                    if g > ob.MERGE_RANGE or g >= ob_gap[i]:
                        continue
                    if mine or sim.signals([other])[0] & toward_me:
                        w = get_speed(other)
                        if ob.makes_room(v_l[i], g, w, decel[i]):
                            ob_gap[i], ob_speed[i] = g, w
        ob.nearest(gap, v_lead, kind, np.array(ob_gap), np.array(ob_speed),
                   np.full(n, ob.MERGE, dtype=np.int8))

    def _lane_change_caps(self, vids: list[str], lanes: list[str], b: dict[str, np.ndarray],
                          cap: np.ndarray) -> None:
        """SUMO's lane-change speed requests on merge edges (in place): where SUMO's own
        model, lane-change adjustments included (``getSpeedWithoutTraCI``, last step), drove
        slower than the vehicle's speed cap while its lane-change model is busy (blocked,
        urgent, blocking a merging vehicle), that speed plus one step of acceleration caps
        the command."""
        idx = [i for i, ln in enumerate(lanes) if ln in self.merge_lanes]
        if not idx:
            return
        sub = [vids[i] for i in idx]
        own = self.sim.speeds_without_traci(sub)
        busy = self.sim.lane_change_busy(sub)
        for j, i in enumerate(idx):
            if busy[j]:
                limit = max(own[j], 0.0) + b["accel"][i] * self.dt
                if limit < cap[i]:
                    cap[i] = limit
                    self.stats.lane_change_capped_steps += 1

    def _switch_junction_modes(self, vids: list[str], lanes: list[str],
                               minor_now: set[str]) -> None:
        """Vehicles within sight of a junction link (``minor_now``) get SUMO's safe speed as a
        backstop (mode 25: its gap acceptance and the foes inside the junction) until they
        leave the junction; then mode 24 again. Only mode changes are sent."""
        inside = self._safe_near
        want = {v for v, ln in zip(vids, lanes)
                if v in minor_now or (v in inside and ln[:1] == ":")}
        mine = inside.intersection(vids)
        for vid in want - mine:
            self.sim.take(vid, SPEED_MODE_BACKSTOP_SAFE)
        for vid in mine - want:
            self.sim.take(vid, self.speed_mode)
        self._safe_near = (inside - mine) | want

    def _link_kind(self, vid: str, lane: str, link: tuple, v: float, to_end: float,
                   decel: float, emergency_decel: float) -> int:
        _, has_prio, is_open, has_foe, _, state, _, _ = link
        if v < ob.STOPPED_SPEED and to_end < ob.STOP_LINE_REACH:
            self._stopped_at[vid] = lane
        return ob.link_obstacle(state, has_prio, is_open, has_foe, v, to_end, decel,
                                emergency_decel, self._stopped_at.get(vid) == lane)

    def _lane_caps(self, vids: list[str], lanes: list[str]) -> np.ndarray:
        """Speed limit of each vehicle's lane for its vType, before speedFactor [m/s]."""
        cache = self._lane_speed
        vtype = self._vehicle_type
        out = np.empty(len(vids))
        for i, (vid, lane) in enumerate(zip(vids, lanes)):
            key = (lane, vtype[vid])
            lim = cache.get(key)
            if lim is None:
                lim = cache[key] = self.sim.lane_limit_for(vid, lane)
            out[i] = lim
        return out

    def _command(self, g: ModelGroup, v: np.ndarray, v_next: np.ndarray) -> None:
        """COMMAND: setSpeed where the command changed or SUMO's speed differs from it."""
        last = g.last_cmd
        # SUMO_DRIVES (-1) holds in SUMO until replaced: sent once
        send = ~((v_next == last) & ((v == last) | (v_next == SUMO_DRIVES)))
        idx = np.flatnonzero(send)
        if idx.size == len(g.vids):
            self.sim.command(g.vids, v_next)
        elif idx.size:
            self.sim.command([g.vids[i] for i in idx], v_next[idx])
        self.stats.commands_sent += int(idx.size)
        g.last_cmd = v_next.copy()

    def _count(self, g: ModelGroup, b: dict[str, np.ndarray], v: np.ndarray, cap: np.ndarray,
               kind: np.ndarray, backstop: np.ndarray, cmd) -> None:
        s = self.stats
        n = len(g.vids)
        s.vehicle_steps += n
        s.clamped_inputs += cmd.clamped
        s.model_braking_steps += int(np.count_nonzero(cmd.raw_accel < 0))
        s.speed_capped_steps += cmd.capped
        s.hard_braking_steps += int(np.count_nonzero(cmd.accel < -b["decel"] - 1e-9))
        n_safe, n_kinematic = g.counts()
        if n_safe:
            safe = b["safe"]
            s.backstop_actions += int(np.count_nonzero(backstop & ~safe))
            s.sumo_safe_interventions += int(np.count_nonzero(backstop & safe))
        else:
            s.backstop_actions += int(np.count_nonzero(backstop))
        s.kinematic_interventions += cmd.interventions
        s.kinematic_vehicle_steps += n_kinematic
        s.safe_vehicle_steps += n_safe
        counts = np.bincount(kind, minlength=len(ob.KINDS))
        for k in range(1, len(ob.KINDS)):
            s.obstacle_steps[ob.KINDS[k]] += int(counts[k])

    def _record(self, t: float, g: ModelGroup, v: np.ndarray, gap: np.ndarray,
                v_lead: np.ndarray, kind: np.ndarray, backstop: np.ndarray, cmd,
                sumo_drives: np.ndarray) -> None:
        raw_x = _inputs(g.model, v, gap, v_lead)
        if g.inputs is not None:
            g.inputs.add(raw_x)  # before clamping: where SUMO really took the model
        x, _ = g.model.domain.clamp(raw_x)
        n = len(g.vids)
        free = kind == ob.NONE
        self._records.append({
            "time": np.full(n, t), "id": list(g.vids), "raw_accel": cmd.raw_accel,
            "accel": cmd.accel, "obstacle": kind.copy(),
            "obstacle_gap": np.where(free, np.nan, gap),
            "obstacle_speed": np.where(free, np.nan, v_lead),
            "v": x[:, 0], "s": x[:, 1], "dv": x[:, 2], "backstop": backstop,
            "failsafe": _kinematic_bound_mask(g, v, gap, v_lead, cmd),
            "sumo_drives": sumo_drives})


def _inputs(model: CarFollowingModel, v, gap, v_lead) -> np.ndarray:
    from .controller import model_inputs
    return model_inputs(model, v, gap, v_lead)


def _kinematic_bound_mask(g: ModelGroup, v, gap, v_lead, cmd) -> np.ndarray:
    """Vehicles whose command the kinematic failsafe lowered this step."""
    b = g.arrays()
    if not b["kinematic"].any():
        return np.zeros(len(g.vids), dtype=bool)
    from .controller import kinematic_bound
    bound = kinematic_bound(v, gap, v_lead, g.model.domain.dv[1])
    return b["kinematic"] & (bound < np.clip(cmd.raw_accel, -b["emergency_decel"], b["accel"]))


def _torch_threads(n: int | None) -> int | None:
    """Set torch's intra-op threads to ``n`` (None: leave); return the previous number."""
    if n is None:
        return None
    import torch
    before = torch.get_num_threads()
    if before != n:
        torch.set_num_threads(n)
    return before


def _accel_color(a: float) -> tuple[int, int, int, int]:
    """Red for braking, green for accelerating, grey near 0 (saturating at 3 m/s^2)."""
    x = max(-1.0, min(1.0, a / 3.0))
    if x < 0:
        return (200, int(200 * (1 + x)), int(200 * (1 + x)), 255)
    return (int(200 * (1 - x)), 200, int(200 * (1 - x)), 255)


def _parse_selector(kidl_vtypes: Sequence[str] | None) -> frozenset[str] | None:
    if kidl_vtypes is None:
        return None
    if isinstance(kidl_vtypes, str):
        kidl_vtypes = [p for p in kidl_vtypes.split(",")]
    sel = frozenset(p.strip() for p in kidl_vtypes if p.strip())
    if not sel:
        raise UserInputError(None, "kidl_vtypes is empty: give vType ids, vClasses, 'all' "
                                   "or 'none'")
    if NO_KIDL in sel and len(sel) > 1:
        raise UserInputError(None, "kidl_vtypes: 'none' cannot be combined with other entries")
    return sel


def _load(path: Path, trust: bool) -> CarFollowingModel:
    if trust and "trust" in inspect.signature(load_model).parameters:
        return load_model(path, trust=True)  # type: ignore[call-arg]
    return load_model(path)


def attach(conn: Any, *, model: CarFollowingModel | str | Path | None = None,
           failsafe: str | Failsafe | None = None, kidl_vtypes: Sequence[str] | None = None,
           base_dir: str | Path | None = None, trust_model: bool = False,
           record: bool = False, listener: bool = True, color: str | None = None,
           torch_threads: int | None = 1, speed_mode: int | None = None,
           junction_safe_speed: bool = True, lane_change_speeds: bool = True,
           merge_courtesy: bool = False, model_roots: Sequence[str | Path] = (),
           junction_clearing: bool = True) -> KidlPlugin:
    """Drive the KIDL vehicles of a running simulation from now on.

    ``conn``: the ``libsumo`` module, the ``traci`` module or a traci ``Connection`` of a
    simulation the caller started. ``model``: a model file or loaded model for every KIDL
    vType (default: each vType's ``kidl.model`` param, else models/kidl.pt). ``failsafe``:
    "none" | "kinematic" | "sumo-safe" for every KIDL vType (default: each vType's
    ``kidl.failsafe`` param, else none). ``kidl_vtypes``: None = the vTypes carrying
    ``kidl.model``; else vType ids and/or vClasses, ``["all"]``, or ``["none"]`` (no KIDL
    vehicle at all). ``base_dir``: where relative ``kidl.model`` paths start (the .sumocfg's
    folder; default the current directory). ``trust_model``: passed to the model loader, and
    lets ``kidl.model`` paths leave ``base_dir``. ``model_roots``: further folders a
    ``kidl.model`` path may lie in (a sweep's original scenario folder).
    ``record``: keep per-step rows for :meth:`KidlPlugin.drain_records`. ``listener``: register
    a step listener (else call :meth:`KidlPlugin.step` before each simulationStep).
    ``color``: None, "model" or "accel" (for sumo-gui). ``torch_threads``: intra-op threads
    for inference during :meth:`KidlPlugin.step`, restored after it (batches of a few
    thousand rows are fastest on one; extra threads stall on busy cores); None: leave torch's.
    Not touched in steps where every model runs its numpy forward (:mod:`kidl_sumo.model_numpy`).
    ``speed_mode``: SUMO speed mode of KIDL vehicles without the sumo-safe failsafe (default
    :data:`~kidl_sumo.sumo.SPEED_MODE_BACKSTOP`); for experiments. ``junction_safe_speed``:
    vehicles within sight of a signal, a non-priority link or a turn, and inside that
    junction, drive in mode 25: SUMO's safe speed (its gap acceptance, foes inside the
    junction) backs the model up there; counted as backstop actions.
    ``lane_change_speeds``: on merge edges, SUMO's lane-change speed requests cap the
    command (see :meth:`KidlPlugin._lane_change_caps`; counted). On by default: on
    scenarios/motorway (600 s) it took models/idm.pt on an IDM vType from 354 to 376 arrivals
    (SUMO's own IDM: 384) and left kidl.pt (401) and the grid unchanged (measured), for two
    more calls per vehicle on merge edges. ``merge_courtesy``: on merge edges, cars signalling a change from a
    lane that must be left into a KIDL vehicle's lane become its leader (it makes room), and
    such a car follows its target-lane leader (:meth:`KidlPlugin._merge_leaders`). Off by
    default: on scenarios/motorway (all KIDL, 600 s) it changed arrivals from 401 to 398 and
    teleports from 0 to 1 (measured). ``junction_clearing``: on internal lanes that cross or
    merge with another, SUMO's own model drives the vehicle through the junction (see
    :meth:`KidlPlugin._junction_clearing`; counted as ``junction_clearing_steps``).

    Vehicles already in the network are taken over at once, and, with the listener, the
    first control step runs before this returns.
    """
    sim = SumoAdapter(conn)
    plugin = KidlPlugin(sim, model=model, failsafe=failsafe, kidl_vtypes=kidl_vtypes,
                        base_dir=Path(base_dir) if base_dir is not None else None,
                        trust_model=trust_model, record=record, color=color,
                        torch_threads=torch_threads, speed_mode=speed_mode,
                        junction_safe_speed=junction_safe_speed,
                        lane_change_speeds=lane_change_speeds,
                        merge_courtesy=merge_courtesy,
                        model_roots=[Path(r) for r in model_roots],
                        junction_clearing=junction_clearing)
    if listener:
        plugin.step()

        def _on_step(t=0) -> bool:
            plugin.step()
            return plugin._attached
        plugin._listener = sim.add_listener(_on_step)
    return plugin
