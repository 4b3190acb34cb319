"""Run one SUMO scenario with its KIDL vehicles driven by their models: a thin loop over the
plugin (:func:`kidl_sumo.plugin.attach`), plus the run folder.

``run_scenario(RunConfig(...))`` is the library call behind ``kidl-sumo run``:

1. the run folder is checked writable and ``summary.json`` written (``status: running``)
   before SUMO starts; a ``--model`` is loaded and checked once;
2. SUMO starts (libsumo, or sumo-gui over TraCI) with its own FCD writer streaming into
   ``fcd/`` and every message going to ``sumo.log``; the plugin attaches;
3. per step: ``plugin.step()``, ``simulationStep``; the plugin's per-step rows for KIDL
   vehicles go to ``kidl_steps/`` as closed Parquet parts; ``summary.json`` is refreshed
   every few seconds (atomic replace);
4. at the end (completed, failed, Ctrl-C or SIGTERM) the plugin detaches, SUMO closes, the
   last parts are written and ``summary.json`` gets its final ``status``. A kill -9 leaves
   ``summary.json`` (``running``, last refresh) and every closed part.

Docs: docs/outputs.md (files, columns, durability, scripting with jq).
"""
from __future__ import annotations

import contextlib
import hashlib
import inspect
import logging
import math
import signal
import threading
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator, Sequence

from .errors import UserInputError
from .outputs import (FCD_FORMATS, FcdParquet, FcdParts, MutedStderr, PartWriter, RunOutputs,
                      SpeedStats, SummaryFile, SumoLog, clear_parts, has_option, prepare_run_folder, route_sumo_outputs,
                      sumocfg_outputs)
from .scenario import check_sumocfg

log = logging.getLogger(__name__)

STEP_LENGTH = 0.1
"""Simulation step [s]; KIDL models were distilled for 0.1 s decisions."""
FCD_COLUMNS = ("time", "id", "vtype", "lane", "pos", "x", "speed", "accel", "raw_accel", "gap",
               "leader")
"""Columns of :func:`kidl_sumo.outputs.read_fcd` (the FCD of earlier versions): time [s], lane
position and route position x [m], speed [m/s], applied and raw model acceleration [m/s^2]
(raw null for SUMO-driven vehicles), net gap [m], leader id."""
FCD_PRECISION = 6
"""Digits after the comma in SUMO's outputs (``--precision``) unless the user sets it."""


@dataclass
class RunConfig:
    """One run. Paths may be relative to the current directory."""

    sumocfg: Path
    out: Path | None = None  # run directory; None: no files written
    model: Path | None = None  # replaces the model of every KIDL vType
    end: float | None = None  # [s]; None: the .sumocfg's end, else until no vehicle is left
    seed: int = 42
    failsafe: str | None = None  # "none" | "sumo-safe" | "kinematic"; None: per vType
    sumo_args: list[str] = field(default_factory=list)
    progress: bool = False
    write_fcd: bool = True
    fcd_period: float = STEP_LENGTH  # [s]
    fcd_format: str = "parts"  # "parts" (durable, default) | "parquet" (SUMO's own writer)
    plots: bool = True
    step_length: float = STEP_LENGTH  # [s]
    torch_threads: int = 1
    """Intra-op threads for model inference during the run (restored afterwards)."""
    gui: bool = False  # sumo-gui over TraCI
    backend: str = "libsumo"  # "libsumo" | "traci"
    kidl_vtypes: str | None = None
    """Which vTypes are KIDL: None = those with a kidl.model param; "all"; "none"; or a
    comma-separated list of vType ids and vClasses."""
    trust_model: bool = False  # let a model file run operators outside the allowlist
    model_roots: tuple[Path, ...] = ()  # further folders kidl.model paths may lie in
    junction_clearing: bool = True  # SUMO's own model drives KIDL cars across junctions
    write_steps: bool = True  # kidl_steps/ (the plugin's per-step rows)
    summary_refresh_seconds: float = 5.0  # [s wall clock]
    part_seconds: float = 5.0  # a closed FCD / kidl_steps part at least this often [s wall]
    handle_sigterm: bool = True
    """SIGTERM ends the run like Ctrl-C (status interrupted, outputs closed) while it runs in
    the main thread; a pool worker whose parent kills it with SIGTERM may turn this off."""
    scripted: dict[str, Callable[[float], float]] = field(default_factory=dict)
    """Vehicles driven by a speed profile: id -> speed [m/s] at time t [s] (e.g. a platoon
    leader's disturbance)."""


class Terminated(KeyboardInterrupt):
    """SIGTERM received: the run stops like on Ctrl-C (status ``interrupted``)."""


def check_config(cfg: RunConfig) -> None:
    """Refuse settings that cannot run (one line each), before anything starts."""
    if not (isinstance(cfg.fcd_period, (int, float)) and math.isfinite(cfg.fcd_period)
            and cfg.fcd_period > 0):
        raise UserInputError(None, f"--fcd-period must be a positive number of seconds, "
                                   f"got {cfg.fcd_period}")
    if cfg.end is not None and not (math.isfinite(cfg.end) and cfg.end > 0):
        raise UserInputError(None, f"--end must be a positive number of seconds, got {cfg.end}")
    if not (math.isfinite(cfg.step_length) and cfg.step_length > 0):
        raise UserInputError(None, f"step length must be positive, got {cfg.step_length}")
    if cfg.fcd_format not in FCD_FORMATS:
        raise UserInputError(None, f"--fcd-format must be one of {', '.join(FCD_FORMATS)}, "
                                   f"got {cfg.fcd_format!r}")
    if cfg.backend not in ("libsumo", "traci"):
        raise UserInputError(None, f"backend must be libsumo or traci, got {cfg.backend!r}")


def load_override_model(path: Path, trust: bool):
    """Load and check a ``--model`` once (the plugin gets the loaded object)."""
    from .model import load_model
    path = Path(path)
    if not path.is_file():
        raise UserInputError(path, "model file not found")
    if "trust" in inspect.signature(load_model).parameters:
        return load_model(path, trust=trust)
    return load_model(path)


_SHA_CACHE: dict[str, str] = {}


def _sha256(path: Path) -> str:
    """First 16 hex digits of the file's SHA-256 (cached per path for the summary refreshes)."""
    key = str(path)
    if key in _SHA_CACHE:
        return _SHA_CACHE[key]
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    _SHA_CACHE[key] = h.hexdigest()[:16]
    return _SHA_CACHE[key]


@contextlib.contextmanager
def sigterm_as_interrupt(enabled: bool = True) -> Iterator[None]:
    """While inside, SIGTERM raises :class:`Terminated` in the main thread (like Ctrl-C)."""
    if not enabled or threading.current_thread() is not threading.main_thread():
        yield
        return
    def handler(signum, frame):  # noqa: ANN001
        raise Terminated()
    previous = signal.signal(signal.SIGTERM, handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def open_outputs(cfg: RunConfig, out: Path | None) -> tuple[RunOutputs, list[str]]:
    """The run folder's writers and SUMO's arguments for them (FCD, log, pass-through)."""
    args, routed = route_sumo_outputs(cfg.sumo_args, out)
    outputs = RunOutputs(out=out, sumo_outputs={**sumocfg_outputs(Path(cfg.sumocfg)), **routed})
    if not has_option(args, "--precision"):
        args += ["--precision", str(FCD_PRECISION)]
    if out is None:
        return outputs, args
    for stale in ("time_space.png", "fcd.parquet"):  # a previous run's, in this folder
        (out / stale).unlink(missing_ok=True)
    if cfg.fcd_format == "parquet" or not cfg.write_fcd:
        clear_parts(out / "fcd")
    own = outputs.sumo_outputs  # the .sumocfg's and the command line's outputs
    if not (has_option(args, "--log", "-l", "--message-log") or "log" in own
            or "message-log" in own):
        outputs.sumo_log = SumoLog(out / "sumo.log")
        args += outputs.sumo_log.sumo_args
    if cfg.write_fcd and not has_option(args, "--fcd-output") and "fcd-output" not in own:
        period = None if abs(cfg.fcd_period - cfg.step_length) < 1e-9 else cfg.fcd_period
        if cfg.fcd_format == "parts":
            outputs.fcd = FcdParts(out / "fcd", period, part_seconds=cfg.part_seconds,
                                   x_offsets={})
        else:
            outputs.fcd = FcdParquet(out / "fcd.parquet", period)
        args += outputs.fcd.sumo_args
    if cfg.write_steps:
        outputs.steps = PartWriter(out / "kidl_steps", part_seconds=cfg.part_seconds)
    return outputs, args


def _base_summary(cfg: RunConfig) -> dict[str, Any]:
    return {"scenario": str(cfg.sumocfg), "seed": cfg.seed, "status": "starting",
            "failsafe": cfg.failsafe or "per vType", "step_length": cfg.step_length,
            "config": {k: v for k, v in asdict(cfg).items() if k != "scripted"},
            "scripted_vehicles": sorted(cfg.scripted)}


def _attach(sim, cfg: RunConfig, model):
    """The plugin on this simulation, with the run's choices; the runner calls its step()."""
    from .plugin import attach
    return attach(sim.conn, model=model if model is not None else cfg.model,
                  failsafe=cfg.failsafe, kidl_vtypes=cfg.kidl_vtypes,
                  base_dir=Path(cfg.sumocfg).resolve().parent, trust_model=cfg.trust_model,
                  model_roots=cfg.model_roots, record=True, listener=False,
                  color="model" if cfg.gui else None, torch_threads=cfg.torch_threads,
                  junction_clearing=cfg.junction_clearing)


class _Traffic:
    """What the runner itself counts over all vehicles: departures, collisions (once per
    pair), teleports, the smallest gap a KIDL vehicle had to its leader, route lengths (for
    the ring plot), and the scripted vehicles' speed profiles."""

    SCRIPTED_SPEED_MODE = 32  # the command is applied unchanged

    def __init__(self, sim, cfg: RunConfig, want_routes: bool,
                 x_offsets: dict[str, float] | None = None) -> None:
        self.sim = sim
        self.x_offsets = x_offsets  # vehicle -> route position at departure [m] (FCD x)
        self.cfg = cfg
        self.want_routes = want_routes
        self.departed = 0
        self.pairs: set[tuple[str, str]] = set()
        self.events: list[dict[str, Any]] = []
        self.teleports = 0
        self.min_gap = math.inf
        self.routes: dict[str, dict[str, Any]] = {}
        self.scripted_live: list[str] = []
        self.speeds: SpeedStats | None = None  # KIDL speeds from the records (no FCD)

    def before_step(self) -> None:
        """Command the scripted vehicles for the coming step."""
        if self.scripted_live:
            import numpy as np
            t_next = self.sim.time + self.sim.dt
            self.sim.command(self.scripted_live, np.array(
                [max(0.0, self.cfg.scripted[v](t_next)) for v in self.scripted_live]))

    def after_step(self) -> None:
        sim = self.sim
        for vid in sim.departed():
            self.departed += 1
            if vid in self.cfg.scripted:
                sim.take(vid, self.SCRIPTED_SPEED_MODE)
                self.scripted_live.append(vid)
            if self.x_offsets is not None:
                self.x_offsets[vid] = sim.route_position(vid)
            if self.want_routes:
                rid = sim.route_id(vid)
                if rid not in self.routes:
                    length, loops = sim.route_length(vid)
                    self.routes[rid] = {"length": length, "loops": loops}
        if self.scripted_live:
            gone = set(sim.arrived())
            if gone:
                self.scripted_live = [v for v in self.scripted_live if v not in gone]
        for c in sim.collisions():
            pair = (c["collider"], c["victim"])
            if pair not in self.pairs:  # with collision action warn a crash persists
                self.pairs.add(pair)
                if len(self.events) < 100:
                    self.events.append({"time": round(sim.time, 3), **c})
        self.teleports += sim.teleports()

    def add_records(self, rec: dict[str, Any] | None) -> None:
        if not rec:
            return
        import numpy as np
        kind = np.asarray(rec["obstacle"], dtype=object)
        gap = np.asarray(rec["obstacle_gap"], dtype=float)[kind == "leader"]
        gap = gap[np.isfinite(gap)]
        if gap.size:
            self.min_gap = min(self.min_gap, float(gap.min()))
        if self.speeds is not None:
            self.speeds.add(rec["v"])

    def as_dict(self) -> dict[str, Any]:
        return {"vehicles_total": self.departed, "collisions": len(self.pairs),
                "collision_events": list(self.events), "teleports": self.teleports,
                "min_gap": self.min_gap if math.isfinite(self.min_gap) else None,
                "routes": dict(self.routes),
                **({**self.speeds.as_dict(), "speed_source": "KIDL vehicles (model inputs)"}
                   if self.speeds is not None else {"speed_source": "FCD (all vehicles)"})}


Observer = Any
"""An object with ``step()`` (called after every simulationStep) and ``as_dict()`` (merged
into the summary at every refresh), e.g. the safety audit: ``lambda sim: Audit(sim)``."""


def run_scenario(cfg: RunConfig, on_step: Callable[[float], None] | None = None, *,
                 observers: Sequence[Callable[[Any], Observer]] = ()) -> dict[str, Any]:
    """Run the scenario; return the summary (also written to ``cfg.out/summary.json``).

    ``observers``: factories called with the started :class:`~kidl_sumo.sumo.SumoSession`;
    each observer's ``as_dict()`` is merged into the summary (``{"safety": {...}}``)."""
    check_config(cfg)
    files = check_sumocfg(cfg.sumocfg)
    out = prepare_run_folder(Path(cfg.out)) if cfg.out is not None else None
    model = load_override_model(cfg.model, cfg.trust_model) if cfg.model is not None else None
    outputs, sumo_args = open_outputs(cfg, out)
    summary = SummaryFile(out / "summary.json" if out is not None else None, _base_summary(cfg),
                          refresh_seconds=cfg.summary_refresh_seconds)
    summary.data["outputs"] = outputs.listing()
    for part in (outputs.fcd, outputs.steps, outputs.sumo_log):
        if part is not None:
            summary.add_source(part.as_dict)
    started = time.perf_counter()
    end = cfg.end if cfg.end is not None else files.end
    progress = _Progress(cfg, end)
    state: dict[str, Any] = {"steps": 0, "sim_seconds": 0.0}
    summary.add_source(lambda: {**state, "wall_seconds": round(time.perf_counter() - started, 3)})
    sim = plugin = None
    error: BaseException | None = None
    # libsumo prints SUMO's messages on fd 2 as well as into sumo.log: mute fd 2 around
    # SUMO's calls (start, steps); errors still reach the one-line message
    muted = (MutedStderr() if outputs.sumo_log is not None and cfg.backend == "libsumo"
             and not cfg.gui else contextlib.nullcontext())
    with sigterm_as_interrupt(cfg.handle_sigterm), _closing(muted):
        try:
            summary.write(status="running")
            from .sumo import SumoSession
            with muted:
                sim = SumoSession(cfg.sumocfg, step_length=cfg.step_length, seed=cfg.seed,
                                  end=cfg.end, extra_args=sumo_args, backend=cfg.backend,
                                  gui=cfg.gui)
            summary.data["sumo_args"] = sim.args
            traffic = _Traffic(sim, cfg, want_routes=out is not None and cfg.plots
                               and outputs.fcd is not None,
                               x_offsets=getattr(outputs.fcd, "x_offsets", None))
            if outputs.fcd is None:
                traffic.speeds = SpeedStats()
            summary.add_source(traffic.as_dict)
            plugin = _attach(sim, cfg, model)
            summary.add_source(lambda: _plugin_summary(plugin))
            from .audit import safety_observer  # summary "safety" (issue 9)
            watchers = [safety_observer(sim, plugin)] + [make(sim) for make in observers]
            for w in watchers:
                summary.add_source(w.as_dict)
            _loop(sim, plugin, traffic, watchers, outputs, summary, state, progress, on_step,
                  end, muted)
            summary.data["status"] = "completed"
        except KeyboardInterrupt as exc:  # Ctrl-C and SIGTERM (Terminated)
            summary.data["status"] = "interrupted"
            summary.data["signal"] = "SIGTERM" if isinstance(exc, Terminated) else "SIGINT"
            error = exc
        except BaseException as exc:
            summary.data["status"] = "failed"
            summary.data["error"] = str(exc) or type(exc).__name__
            error = exc
        finally:
            closing_error = _finish(sim, plugin, outputs, summary, state, progress)
    if error is None and closing_error is not None:
        error = (closing_error if isinstance(closing_error, (OSError, UserInputError))
                 else UserInputError(cfg.out, f"closing the run's outputs failed: "
                                              f"{closing_error}"))
    if error is not None:
        with contextlib.suppress(Exception):
            error.summary = summary.data  # type: ignore[attr-defined]  (printed by the CLI)
        raise error
    if out is not None and cfg.plots and plugin is not None:
        try:
            pngs = plugin.plot_inputs(out)
            summary.data["outputs"]["model_inputs_png"] = [str(p) for p in pngs]
        except Exception as exc:  # a plot must not fail a finished run
            log.warning("model-input plot failed: %s", exc)
    if out is not None and cfg.plots and outputs.fcd is not None and outputs.fcd.rows:
        try:
            png = _plot(cfg, out, outputs, summary.data.get("routes") or {})
            summary.data["outputs"]["time_space_png"] = str(png)
            summary.data["time_space_png"] = str(png)
        except Exception as exc:  # a plot must not fail a finished run
            log.warning("time-space plot failed: %s", exc)
        summary.write()
    return summary.data


@contextlib.contextmanager
def _closing(muted) -> Iterator[None]:
    try:
        yield
    finally:
        if isinstance(muted, MutedStderr):
            muted.close()


def _plugin_summary(plugin) -> dict[str, Any]:
    models = {t: {**m, "sha256": _sha256(Path(m["path"])) if m.get("path") else None}
              for t, m in plugin.models.items()}
    stats = plugin.stats.as_dict()
    inputs = plugin.input_coverage()
    shares = [(m["rows"], m["share_outside_label_coverage"]) for m in inputs.values()
              if m["share_outside_label_coverage"] is not None and m["rows"]]
    return {**stats, "models": models, "model_inputs": inputs,
            # share of all KIDL model inputs outside the labels of the model they were fed to
            "inputs_outside_label_coverage": (sum(n * f for n, f in shares)
                                              / sum(n for n, _ in shares)) if shares else None,
            # the names earlier summaries used
            "controlled_vehicle_steps": stats.get("vehicle_steps"),
            "lane_end_vehicle_steps": (stats.get("obstacle_steps") or {}).get("lane_end"),
            "model": ", ".join(sorted({m["path"] for m in models.values() if m["path"]}))
            or None}


def _loop(sim, plugin, traffic: _Traffic, watchers: list, outputs: RunOutputs,
          summary: SummaryFile, state: dict, progress: "_Progress",
          on_step: Callable[[float], None] | None, end: float | None, muted) -> None:
    """Step until the end time or until no vehicle is left."""
    writer = outputs.steps
    mark = getattr(outputs.fcd, "mark_ready", None)
    steps = 0
    while True:
        t = sim.time
        if end is not None and t >= end - 1e-9:
            break
        if steps > 0 and not sim.expects_more():
            break
        plugin.step()
        traffic.before_step()
        with muted:  # SUMO's warnings go to sumo.log only
            sim.step()
        steps += 1
        traffic.after_step()
        for w in watchers:
            w.step()
        rec = plugin.drain_records()
        traffic.add_records(rec)
        if writer is not None:
            writer.add(rec)
        state["steps"] = steps
        if steps % 20 == 0:
            if mark is not None:
                mark()
            t = sim.time
            state["sim_seconds"] = round(t, 6)
            if summary.maybe_refresh() and outputs.sumo_log is not None:
                outputs.sumo_log.count()
            progress.update(t)
        if on_step is not None:
            on_step(sim.time)
    state["sim_seconds"] = round(sim.time, 6)


def _finish(sim, plugin, outputs: RunOutputs, summary: SummaryFile, state: dict,
            progress: "_Progress") -> BaseException | None:
    """Detach, close SUMO, close every writer, write the final summary: each step runs even
    when an earlier one fails; the first failure is recorded and returned."""
    failures: list[BaseException] = []

    def attempt(what: str, fn: Callable[[], Any]) -> None:
        try:
            fn()
        except BaseException as exc:  # keep closing; the summary says what broke
            log.warning("%s failed: %s", what, exc)
            if summary.data.get("status") == "completed":
                summary.data["status"] = "failed"
            summary.data.setdefault("error", f"{what}: {exc}")
            failures.append(exc)

    progress.close()
    if sim is not None and getattr(sim, "_open", True):
        with contextlib.suppress(Exception):
            state["sim_seconds"] = round(sim.time, 6)
    if plugin is not None:
        if outputs.steps is not None:
            attempt("kidl_steps", lambda: outputs.steps.add(plugin.drain_records()))
        if sim is not None and getattr(sim, "_open", False):
            attempt("detaching the plugin", plugin.detach)
    if sim is not None:
        attempt("closing SUMO", sim.close)
    if outputs.steps is not None:
        attempt("kidl_steps", outputs.steps.close)
    if outputs.fcd is not None:
        attempt("FCD", outputs.fcd.close)
    if outputs.sumo_log is not None:
        attempt("sumo.log", outputs.sumo_log.finish)
    try:
        summary.write()
    except OSError as exc:
        summary.data.setdefault("error", f"writing summary.json: {exc}")
        if summary.data.get("status") == "completed":
            summary.data["status"] = "failed"
        log.error("could not write summary.json: %s", exc)
        failures.append(exc)
    return failures[0] if failures else None


def _plot(cfg: RunConfig, out: Path, outputs: RunOutputs, routes: dict) -> Path:
    from .plots import time_space_diagram
    loops = [r["length"] for r in routes.values() if r.get("loops")]
    fcd_path = outputs.fcd.folder if isinstance(outputs.fcd, FcdParts) else outputs.fcd.path
    return time_space_diagram(fcd_path, out / "time_space.png",
                              wrap_length=max(loops) if loops else None,
                              title=Path(cfg.sumocfg).stem)


class _Progress:
    """A tqdm bar on stderr over simulated seconds (only when asked)."""

    def __init__(self, cfg: RunConfig, end: float | None) -> None:
        self.bar = None
        if cfg.progress:
            from tqdm import tqdm
            self.bar = tqdm(total=end, unit="sim s", desc=Path(cfg.sumocfg).name,
                            bar_format="{l_bar}{bar}| {n:.0f}/{total_fmt} s "
                                       "[{elapsed}<{remaining}]")

    def update(self, t: float) -> None:
        if self.bar is not None:
            self.bar.n = t
            self.bar.refresh()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
            self.bar = None
