"""Run one SUMO scenario with its KIDL vehicles driven by their models, step by step.

``run_scenario(RunConfig(...))`` is the library call behind ``kidl-sumo run``. Per step:

1. vehicles that departed are checked: a vType with ``<param key="kidl.model">`` makes them
   KIDL vehicles (speed mode 32, or 33 with the ``sumo-safe`` failsafe, chosen per run or per
   vType with ``<param key="kidl.failsafe" value="sumo-safe"/>``); others stay SUMO's;
2. (speed, net gap, leader speed) of all KIDL vehicles are read in one pass;
3. each model computes its vehicles' next speeds in one batched call; speeds are set;
4. SUMO steps; collisions, failsafe interventions and FCD rows are collected.

Outputs in ``out``: ``summary.json`` (also written when the run fails or is interrupted, with
``status``), ``fcd.parquet`` (written in chunks as the run goes) and ``time_space.png``.
"""
from __future__ import annotations

import hashlib
import logging
import math
import os
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .controller import Failsafe, apply_lane_ends, compute_step, count_interventions
from .errors import UserInputError
from .files import write_json_atomic
from .model import CarFollowingModel, load_model
from .scenario import KIDL_FAILSAFE_PARAM, KIDL_MODEL_PARAM, check_sumocfg, resolve_model_ref
from .sumo import SumoSession

log = logging.getLogger(__name__)

STEP_LENGTH = 0.1
"""Simulation step [s]; KIDL models were distilled for 0.1 s decisions."""
FCD_COLUMNS = ("time", "id", "vtype", "lane", "pos", "x", "speed", "accel", "raw_accel", "gap",
               "leader")
"""Columns of fcd.parquet: time [s], lane position and route position x [m], speed [m/s],
applied and raw model acceleration [m/s^2] (raw NaN for SUMO-driven vehicles), net gap [m]."""
SPEED_RESYNC_STEPS = 100
"""Every this many steps the commanded speeds are checked against SUMO's (summary:
``speed_cache_mismatches``, 0 when SUMO applied every command unchanged)."""
FCD_CHUNK_ROWS = 200_000
"""Rows buffered before a chunk is appended to fcd.parquet."""


@dataclass
class RunConfig:
    """One run. Paths may be relative to the current directory."""

    sumocfg: Path
    out: Path | None = None  # run directory; None: no files written
    model: Path | None = None  # replaces the model of every KIDL vType
    end: float | None = None  # [s]; None: the .sumocfg's end, else until no vehicle is left
    seed: int = 42
    failsafe: str | None = None  # "none" | "sumo-safe"; None: each vType's kidl.failsafe
    sumo_args: list[str] = field(default_factory=list)
    progress: bool = False
    write_fcd: bool = True
    fcd_period: float = STEP_LENGTH  # [s]
    plots: bool = True
    step_length: float = STEP_LENGTH  # [s]
    torch_threads: int = 1
    """Intra-op threads for model inference during the run (restored afterwards): batches of
    at most a few thousand rows are fastest on one thread, and extra threads stall badly when
    the cores are busy (measured: 9 ms vs 0.6 ms per call for 22 rows on a loaded machine)."""
    scripted: dict[str, Callable[[float], float]] = field(default_factory=dict)
    """Vehicles driven by a speed profile: id -> speed [m/s] at time t [s] (e.g. a platoon
    leader's disturbance); they are commanded like KIDL vehicles (speed mode 32)."""


@dataclass
class _Group:
    """KIDL vehicles sharing one model."""

    model: CarFollowingModel
    path: Path
    vids: list[str] = field(default_factory=list)
    bounds: list[tuple[float, ...]] = field(default_factory=list)
    _array: np.ndarray | None = None

    def add(self, vid: str, bounds: tuple[float, ...]) -> None:
        self.vids.append(vid)
        self.bounds.append(bounds)
        self._array = None

    def remove(self, vid: str) -> None:
        i = self.vids.index(vid)
        del self.vids[i], self.bounds[i]
        self._array = None

    def bounds_array(self) -> np.ndarray:
        """[n, 6] per vehicle: accel [m/s^2], decel [m/s^2], minGap [m], maxSpeed [m/s],
        emergencyDecel [m/s^2], 1.0 if the kinematic failsafe applies."""
        if self._array is None:
            self._array = np.array(self.bounds, dtype=float).reshape(-1, 6)
        return self._array


class _FcdWriter:
    """Appends FCD rows to a Parquet file in chunks, so a crash keeps what was written."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.tmp = path.with_name(path.name + ".partial")
        self._buf: dict[str, list] = {c: [] for c in FCD_COLUMNS}
        self._rows = 0
        self._writer = None
        self.rows_written = 0

    def add(self, t: float, ids, vtype, lane, pos, x, speed, accel, raw, gap, leader) -> None:
        n = len(ids)
        b = self._buf
        b["time"].append(np.full(n, t))
        b["id"] += ids
        b["vtype"] += vtype
        b["lane"] += lane
        b["pos"].append(pos)
        b["x"].append(x)
        b["speed"].append(speed)
        b["accel"].append(accel)
        b["raw_accel"].append(raw)
        b["gap"].append(gap)
        b["leader"] += leader
        self._rows += n
        if self._rows >= FCD_CHUNK_ROWS:
            self.flush()

    def flush(self) -> None:
        if self._rows == 0:
            return
        import pyarrow as pa
        import pyarrow.parquet as pq
        b = self._buf
        cols = {c: (np.concatenate(b[c]) if isinstance(b[c][0], np.ndarray) else b[c])
                for c in FCD_COLUMNS}
        table = pa.table(cols)
        if self._writer is None:
            self._writer = pq.ParquetWriter(str(self.tmp), table.schema)
        self._writer.write_table(table)
        self.rows_written += self._rows
        self._buf = {c: [] for c in FCD_COLUMNS}
        self._rows = 0

    def close(self) -> None:
        self.flush()
        if self._writer is not None:
            self._writer.close()
            os.replace(self.tmp, self.path)


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()[:16]


class _Stats:
    """Running statistics for the summary."""

    def __init__(self) -> None:
        self.speed_sum = 0.0
        self.speed_sq = 0.0
        self.speed_n = 0
        self.min_gap = math.inf
        self.min_speed = math.inf
        self.collisions: list[dict[str, Any]] = []
        self.colliding_pairs: set[tuple[str, str]] = set()
        self.clamped = 0
        self.interventions = 0
        self.teleports = 0
        self.speed_resyncs = 0
        self.lane_end_stops = 0  # vehicle-steps where a lane end acted as a standing leader
        self.vehicle_steps = 0  # controlled vehicle-steps
        self.kinematic_vehicle_steps = 0
        self.safe_vehicle_steps = 0  # of which under the sumo-safe failsafe
        self.departed = 0
        self.controlled: set[str] = set()
        self.steps = 0

    def add_speeds(self, v: np.ndarray) -> None:
        if v.size:
            self.speed_sum += float(v.sum())
            self.speed_sq += float((v * v).sum())
            self.speed_n += v.size
            self.min_speed = min(self.min_speed, float(v.min()))

    @property
    def mean_speed(self) -> float:
        return self.speed_sum / self.speed_n if self.speed_n else float("nan")

    @property
    def speed_std(self) -> float:
        if not self.speed_n:
            return float("nan")
        m = self.mean_speed
        return math.sqrt(max(self.speed_sq / self.speed_n - m * m, 0.0))


def _load_groups(sim: SumoSession, cfg: RunConfig) -> dict[str, _Group]:
    """Map KIDL vType id -> group, loading each model file once (contract checked)."""
    groups_by_path: dict[Path, _Group] = {}
    by_type: dict[str, _Group] = {}
    override = None
    if cfg.model is not None:
        override = Path(cfg.model).resolve()
        if not override.is_file():
            raise UserInputError(cfg.model, "model file not found")
    for type_id in sim.type_ids():
        ref = sim.type_param(type_id, KIDL_MODEL_PARAM)
        if not ref:
            continue
        path = override or resolve_model_ref(ref, Path(cfg.sumocfg).resolve().parent,
                                             f"{cfg.sumocfg} (vType {type_id})")
        if path not in groups_by_path:
            groups_by_path[path] = _Group(model=load_model(path), path=path)
        by_type[type_id] = groups_by_path[path]
    return by_type


def _type_failsafe(sim: SumoSession, cfg: RunConfig, type_id: str) -> Failsafe:
    value = sim.type_param(type_id, KIDL_FAILSAFE_PARAM) or Failsafe.NONE.value
    try:
        return Failsafe.parse(value)
    except ValueError as exc:
        raise UserInputError(cfg.sumocfg, f"vType {type_id}: {KIDL_FAILSAFE_PARAM}: {exc}")


def run_scenario(cfg: RunConfig, on_step: Callable[[float], None] | None = None
                 ) -> dict[str, Any]:
    """Run the scenario; return the summary (also written to ``cfg.out/summary.json``)."""
    forced_failsafe = Failsafe.parse(cfg.failsafe) if cfg.failsafe is not None else None
    files = check_sumocfg(cfg.sumocfg)
    out = Path(cfg.out) if cfg.out is not None else None
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    stats = _Stats()
    summary: dict[str, Any] = {"scenario": str(cfg.sumocfg), "seed": cfg.seed,
                               "failsafe": cfg.failsafe or "per vType", "status": "starting"}
    if cfg.model is not None:
        load_model(cfg.model)  # refuse a bad --model before SUMO starts
    route_info: dict[str, tuple[float, bool]] = {}
    import torch
    threads_before = torch.get_num_threads()
    fcd = _FcdWriter(out / "fcd.parquet") if (out is not None and cfg.write_fcd) else None
    sim = SumoSession(cfg.sumocfg, step_length=cfg.step_length, seed=cfg.seed, end=cfg.end,
                      extra_args=cfg.sumo_args)
    bar = None
    try:
        torch.set_num_threads(max(1, cfg.torch_threads))
        by_type = _load_groups(sim, cfg)
        failsafe_of = {t: forced_failsafe or _type_failsafe(sim, cfg, t) for t in by_type}
        summary["failsafes"] = {t: f.value for t, f in failsafe_of.items()}
        safe_vids: set[str] = set()
        lane_end_zone = sim.lane_end_zone() if by_type else frozenset()
        groups = list({id(g): g for g in by_type.values()}.values())
        summary["model"] = ", ".join(sorted({str(g.path) for g in groups})) or None
        summary["models"] = {t: {"path": str(g.path), "name": g.model.name,
                                 "sha256": _sha256(g.path)} for t, g in by_type.items()}
        end = cfg.end if cfg.end is not None else files.end
        dt = sim.dt
        fcd_every = max(1, int(round(cfg.fcd_period / dt)))
        if cfg.progress:
            from tqdm import tqdm
            bar = tqdm(total=end, unit="sim s", desc=Path(cfg.sumocfg).name,
                       bar_format="{l_bar}{bar}| {n:.0f}/{total_fmt} s [{elapsed}<{remaining}]")
        bounds: dict[str, tuple[float, ...]] = {}
        x_offset: dict[str, float] = {}
        raw_by_vid: dict[str, float] = {}
        scripted_live: list[str] = []
        summary["status"] = "running"
        while True:
            if end is not None and sim.time >= end - 1e-9:
                break
            if stats.steps > 0 and not sim.expects_more():
                break
            # --- control: read, predict, command -------------------------------------
            commanded: list[tuple[list[str], np.ndarray]] = []
            for g in groups:
                if not g.vids:
                    continue
                b = g.bounds_array()
                stats.vehicle_steps += len(g.vids)
                stats.kinematic_vehicle_steps += int(np.count_nonzero(b[:, 5]))
                st = sim.read_leader_states(g.vids, b[:, 2])
                if lane_end_zone:
                    ends = np.full(len(g.vids), np.nan)
                    for i, lane in enumerate(sim.lanes(g.vids)):
                        if lane in lane_end_zone:
                            ends[i] = sim.lane_end_distance(g.vids[i])
                    stats.lane_end_stops += apply_lane_ends(st.gap, st.leader_speed, ends,
                                                            g.model.domain.s[1])
                cmd = compute_step(g.model, st.speed, st.gap, st.leader_speed,
                                   accel_max=b[:, 0], decel_max=b[:, 1], max_speed=b[:, 3],
                                   dt=dt, kinematic=b[:, 5] > 0, emergency_decel=b[:, 4])
                stats.interventions += cmd.interventions
                sim.set_speeds(g.vids, cmd.v_next)
                stats.clamped += cmd.clamped
                gaps = st.gap[~np.isnan(st.gap)]
                if gaps.size:
                    stats.min_gap = min(stats.min_gap, float(gaps.min()))
                if fcd is not None:
                    raw_by_vid.update(zip(g.vids, cmd.raw_accel.tolist()))
                commanded.append((list(g.vids), cmd.v_next))
            if scripted_live:
                t_next = sim.time + dt
                sim.set_speeds(scripted_live, np.array([max(0.0, cfg.scripted[v](t_next))
                                                        for v in scripted_live]))
            sim.step()
            stats.steps += 1
            # --- bookkeeping ------------------------------------------------------------
            for vid in sim.arrived():
                sim.forget(vid)
                for g in groups:
                    if vid in bounds and vid in g.vids:
                        g.remove(vid)
                bounds.pop(vid, None)
                safe_vids.discard(vid)
                if vid in scripted_live:
                    scripted_live.remove(vid)
                x_offset.pop(vid, None)
                raw_by_vid.pop(vid, None)
            if safe_vids:
                for vids, v_cmd in commanded:
                    keep = [i for i, v in enumerate(vids) if v in safe_vids]
                    if keep:
                        stats.safe_vehicle_steps += len(keep)
                        actual = sim.speeds([vids[i] for i in keep])
                        stats.interventions += count_interventions(v_cmd[keep], actual)
            for vid in sim.departed():
                stats.departed += 1
                type_id = sim.type_of(vid)
                if fcd is not None:
                    rid = sim.route_id(vid)
                    if rid not in route_info:
                        route_info[rid] = sim.route_length(vid)
                    x_offset[vid] = sim.route_position(vid)
                if vid in cfg.scripted:
                    sim.take_control(vid)
                    scripted_live.append(vid)
                    continue
                g = by_type.get(type_id)
                if g is None:
                    continue
                tb = sim.type_bounds(type_id)
                kinematic = failsafe_of[type_id] is Failsafe.KINEMATIC
                bounds[vid] = (tb.accel, tb.decel, tb.min_gap, tb.max_speed, tb.emergency_decel,
                               1.0 if kinematic else 0.0)
                sumo_safe = failsafe_of[type_id] is Failsafe.SUMO_SAFE
                sim.take_control(vid, sumo_safe=sumo_safe)
                if sumo_safe:
                    safe_vids.add(vid)
                g.add(vid, bounds[vid])
                stats.controlled.add(vid)
            for c in sim.collisions():
                pair = (c["collider"], c["victim"])
                if pair not in stats.colliding_pairs:  # with action warn a crash persists
                    stats.colliding_pairs.add(pair)
                    stats.collisions.append({"time": round(sim.time, 3), **c})
            stats.teleports += sim.teleports()
            sim.invalidate_speeds(sim.teleported())
            if stats.steps % SPEED_RESYNC_STEPS == 0:
                stats.speed_resyncs += sim.resync_speeds()
            if fcd is not None and stats.steps % fcd_every == 0:
                rows = sim.read_fcd()
                stats.add_speeds(rows.speed)
                x = np.array([x_offset.get(v, 0.0) for v in rows.ids]) + rows.odometer
                raw = np.array([raw_by_vid.get(v, np.nan) for v in rows.ids])
                fcd.add(sim.time, rows.ids, rows.vtype, rows.lane, rows.pos, x, rows.speed,
                        rows.accel, raw, rows.gap, rows.leader)
            elif fcd is None:
                for _, v_cmd in commanded:
                    stats.add_speeds(v_cmd)
            if bar is not None:
                if stats.steps % 50 == 0:
                    bar.n = sim.time
                    bar.refresh()
            if on_step is not None:
                on_step(sim.time)
        summary["status"] = "completed"
    except KeyboardInterrupt:
        summary["status"] = "interrupted"
        raise
    except Exception as exc:
        summary["status"] = "failed"
        summary["error"] = str(exc)
        raise
    finally:
        torch.set_num_threads(threads_before)
        sim_time = sim.time if sim._open else None
        sim.close()
        if bar is not None:
            bar.close()
        if fcd is not None:
            fcd.close()
        wall = time.perf_counter() - started
        summary.update({
            "steps": stats.steps,
            "step_length": cfg.step_length,
            "sim_seconds": round(stats.steps * cfg.step_length, 6) if sim_time is None
            else round(sim_time, 6),
            "wall_seconds": round(wall, 3),
            "vehicles_total": stats.departed,
            "vehicles_controlled": len(stats.controlled),
            "collisions": len(stats.collisions),
            "collision_events": stats.collisions[:100],
            "teleports": stats.teleports,
            "speed_cache_mismatches": stats.speed_resyncs,
            "mean_speed": stats.mean_speed,
            "speed_std": stats.speed_std,
            "min_speed": stats.min_speed if stats.speed_n else None,
            "negative_speeds": bool(stats.speed_n and stats.min_speed < 0),
            "min_gap": stats.min_gap if math.isfinite(stats.min_gap) else None,
            "clamped_inputs": stats.clamped,
            "lane_end_vehicle_steps": stats.lane_end_stops,
            "failsafe_interventions": stats.interventions,
            "failsafe_intervention_share": (
                stats.interventions / (stats.safe_vehicle_steps + stats.kinematic_vehicle_steps)
                if stats.safe_vehicle_steps + stats.kinematic_vehicle_steps else 0.0),
            "controlled_vehicle_steps": stats.vehicle_steps,
            "fcd_rows": fcd.rows_written if fcd is not None else 0,
            "sumo_args": sim.args,
            "config": {k: (str(v) if isinstance(v, Path) else v) for k, v in asdict(cfg).items()
                       if k != "scripted"},
            "scripted_vehicles": sorted(cfg.scripted),
        })
        if out is not None:
            loops = {rid: {"length": L, "loops": lp} for rid, (L, lp) in route_info.items()}
            summary["routes"] = loops
            write_json_atomic(out / "summary.json", summary)
    if out is not None and fcd is not None and cfg.plots and fcd.rows_written:
        from .plots import time_space_diagram
        loop_lengths = [r["length"] for r in summary["routes"].values() if r["loops"]]
        png = time_space_diagram(out / "fcd.parquet", out / "time_space.png",
                                 wrap_length=max(loop_lengths) if loop_lengths else None,
                                 title=Path(cfg.sumocfg).stem)
        summary["time_space_png"] = str(png)
        write_json_atomic(out / "summary.json", summary)
    return summary
