"""The sweep's grid: the TOML file, its Cartesian product of runs, and the run ids (which
cover the content of every file a run reads, so an edited input is never a finished run)."""
from __future__ import annotations

import hashlib
import itertools
import json
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from lxml import etree

from ..errors import UserInputError
from ..scenario import KIDL_MODEL_PARAM, resolve_model_ref

SCENARIO_FAILSAFE = "scenario"
"""Failsafe value meaning: as each KIDL vType's ``kidl.failsafe`` param says (default none)."""
SCENARIO_MODEL = "scenario"
"""Grid value for ``model`` meaning: keep each vType's own ``kidl.model``."""
FAILSAFES = ("none", "sumo-safe", "kinematic", SCENARIO_FAILSAFE)
"""Accepted failsafe values."""


@dataclass
class MeasureConfig:
    """What the sweep measures beyond the runner's summary.

    ``edges``: the study segment, in driving order; throughput is counted where vehicles leave
    its last edge, travel time is the sum of the edges' mean travel times. ``warmup``: seconds
    [s] excluded at the start of every measure taken from SUMO's outputs.
    """

    edges: list[str] = field(default_factory=list)
    warmup: float = 0.0


@dataclass
class GridConfig:
    """The grid; the sweep is the Cartesian product of these lists (empty = not varied)."""

    scenario: list[str] = field(default_factory=list)  # .sumocfg paths (relative to the TOML)
    model: list[str] = field(default_factory=lambda: [SCENARIO_MODEL])
    kidl_share: list[float | None] = field(default_factory=lambda: [None])  # [0, 1]; None: as is
    scale: list[float] = field(default_factory=lambda: [1.0])  # SUMO --scale [-]
    seed: list[int] = field(default_factory=lambda: [42])
    failsafe: list[str] = field(default_factory=list)  # empty: the [sweep] failsafe
    sumo: dict[str, list[Any]] = field(default_factory=dict)  # SUMO option -> values
    vtype_share: dict[str, list[float]] = field(default_factory=dict)
    """vType id -> shares [0, 1] of that type in every vTypeDistribution holding it (e.g. the
    share of ``kidl_aggressive`` drivers); the distribution's other members share the rest."""


@dataclass
class SweepConfig:
    """A sweep, usually loaded from TOML by :func:`load_sweep` (see docs/scenarios.md)."""

    name: str
    grid: GridConfig
    out: Path = Path("runs/sweep")  # sweep folder; in TOML relative to the TOML's folder
    end: float | None = None  # [s]; None: each scenario's own end
    failsafe: str = "scenario"  # "scenario": each vType's kidl.failsafe param; none; sumo-safe
    sumo_args: list[str] = field(default_factory=list)  # fixed extra SUMO options
    keep_fcd: bool = False  # keep fcd.parquet in each run folder
    fcd_period: float = 1.0  # [s] sampling period of the speed statistics
    plots: bool = False  # time-space diagram per run
    jobs: int = 1
    measure: MeasureConfig = field(default_factory=MeasureConfig)
    base_dir: Path = Path(".")  # folder the TOML's relative paths start from


@dataclass(frozen=True)
class RunSpec:
    """One run of a sweep: everything a worker process needs (plain, picklable values)."""

    run_id: str
    index: int
    scenario: str  # absolute .sumocfg path
    model: str  # SCENARIO_MODEL or an absolute model path
    kidl_share: float | None
    scale: float
    seed: int
    sumo_options: tuple[tuple[str, str], ...]
    vtype_shares: tuple[tuple[str, float], ...]
    end: float | None
    failsafe: str
    sumo_args: tuple[str, ...]
    keep_fcd: bool
    fcd_period: float
    plots: bool
    measure_edges: tuple[str, ...]
    warmup: float
    sweep_out: str  # absolute sweep folder

    def params(self) -> dict[str, Any]:
        """The grid coordinates of this run (the results table's parameter columns)."""
        d = {"run_id": self.run_id, "index": self.index, "scenario": self.scenario,
             "model": self.model, "kidl_share": self.kidl_share, "scale": self.scale,
             "failsafe": self.failsafe, "seed": self.seed}
        d.update({f"sumo.{k}": v for k, v in self.sumo_options})
        d.update({f"share.{k}": v for k, v in self.vtype_shares})
        return d


def _as_list(value: Any) -> list[Any]:
    return list(value) if isinstance(value, (list, tuple)) else [value]


def load_sweep(path: str | Path) -> SweepConfig:
    """Read a sweep TOML; relative paths are relative to the TOML's folder.

    Raises :class:`UserInputError` naming the file and the rule for bad input.
    """
    path = Path(path)
    if not path.is_file():
        raise UserInputError(path, "sweep file not found")
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise UserInputError(path, f"malformed TOML: {exc}") from exc
    known = {"sweep", "grid", "measure"}
    extra = set(data) - known
    if extra:
        raise UserInputError(path, f"unknown table(s) {sorted(extra)}; known: {sorted(known)}")
    sw = dict(data.get("sweep", {}))
    g = dict(data.get("grid", {}))
    m = dict(data.get("measure", {}))
    try:
        grid = GridConfig(
            scenario=[str(s) for s in _as_list(g.pop("scenario", []))],
            model=[str(x) for x in _as_list(g.pop("model", [SCENARIO_MODEL]))],
            kidl_share=[None if (isinstance(x, str) and x == "scenario") else float(x)
                        for x in _as_list(g.pop("kidl_share", ["scenario"]))],
            scale=[float(x) for x in _as_list(g.pop("scale", [1.0]))],
            seed=[int(x) for x in _as_list(g.pop("seed", [42]))],
            failsafe=[str(x) for x in _as_list(g.pop("failsafe", []))],
            sumo={str(k): _as_list(v) for k, v in dict(g.pop("sumo", {})).items()},
            vtype_share={str(k): [float(x) for x in _as_list(v)]
                         for k, v in dict(g.pop("vtype_share", {})).items()},
        )
        if g:
            raise UserInputError(path, f"unknown [grid] key(s) {sorted(g)}")
        cfg = SweepConfig(
            name=str(sw.pop("name", path.stem)), grid=grid,
            out=path.resolve().parent / str(sw.pop("out", f"runs/sweeps/{path.stem}")),
            end=None if sw.get("end") is None else float(sw.pop("end")),
            failsafe=str(sw.pop("failsafe", SCENARIO_FAILSAFE)),
            sumo_args=[str(a) for a in _as_list(sw.pop("sumo_args", []))],
            keep_fcd=bool(sw.pop("keep_fcd", False)),
            fcd_period=float(sw.pop("fcd_period", 1.0)),
            plots=bool(sw.pop("plots", False)),
            jobs=int(sw.pop("jobs", 1)),
            measure=MeasureConfig(edges=[str(e) for e in _as_list(m.pop("edges", []))],
                                  warmup=float(m.pop("warmup", 0.0))),
            base_dir=path.resolve().parent,
        )
        sw.pop("end", None)
    except (TypeError, ValueError) as exc:
        raise UserInputError(path, f"bad value: {exc}") from exc
    if sw or m:
        raise UserInputError(path, f"unknown key(s) {sorted(sw) + sorted(m)} in [sweep]/[measure]")
    if not grid.scenario:
        raise UserInputError(path, "[grid] scenario must name at least one .sumocfg")
    for s in grid.kidl_share + [x for v in grid.vtype_share.values() for x in v]:
        if s is not None and not 0.0 <= s <= 1.0:
            raise UserInputError(path, f"share {s} is outside [0, 1]")
    for f in grid.failsafe + [cfg.failsafe]:
        if f not in FAILSAFES:
            raise UserInputError(path, f"failsafe {f!r} is not one of none, sumo-safe, "
                                       f"kinematic, {SCENARIO_FAILSAFE}")
    if any(x <= 0 for x in grid.scale):
        raise UserInputError(path, "scale values must be positive")
    return cfg


def _slug(value: Any) -> str:
    s = f"{value:g}" if isinstance(value, float) else str(value)
    return "".join(c if c.isalnum() or c in ".-" else "-" for c in s)[:40]


def sumocfg_values(root: etree._Element, tag: str) -> list[str]:
    """The comma-separated values of every ``<tag value=..>`` under ``root``."""
    out: list[str] = []
    for el in root.iter(tag):
        out += [v.strip() for v in el.get("value", "").split(",") if v.strip()]
    return out


def _file_sha(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()[:16]


def scenario_inputs(scenario: Path) -> list[tuple[str, Path]]:
    """(option, file) for every file the ``.sumocfg`` names in its ``<input>`` section (net,
    routes, additionals, ...), resolved against its folder; missing files included (they fail
    the run)."""
    root = etree.parse(str(scenario)).getroot()
    inp = root.find("input")
    files: list[tuple[str, Path]] = []
    for el in ([] if inp is None else inp):
        if isinstance(el.tag, str):
            files += [(el.tag, (scenario.parent / v).resolve())
                      for v in sumocfg_values(el, el.tag)]
    return files


def _model_refs(files: list[tuple[str, Path]]) -> set[tuple[str, Path]]:
    """(``kidl.model`` value, folder of the file naming it) in the route and additional
    files."""
    refs: set[tuple[str, Path]] = set()
    for tag, f in files:
        if tag in ("route-files", "additional-files") and f.is_file():
            for prm in etree.parse(str(f)).getroot().iter("param"):
                if prm.get("key") == KIDL_MODEL_PARAM:
                    refs.add((prm.get("value", "").strip(), f.parent))
    return refs


def _model_file(ref: str, file_dir: Path, scenario_dir: Path) -> Path:
    """The model a ``kidl.model`` ref names, found as the per-run copy finds it: beside the
    file naming it, else as the runtime resolves it from the scenario's folder."""
    beside = file_dir / ref
    return beside if ref and beside.is_file() else resolve_model_ref(ref, scenario_dir, ref)


def input_fingerprint(scenario: Path, model: str) -> list[str]:
    """Content hashes of every file a run of ``scenario`` with ``model`` reads: the .sumocfg,
    each file of its ``<input>`` (net, routes, additionals) and each model file, so that a run
    id changes whenever any of them is edited (e.g. a route file, or models/kidl.pt replacing
    models/idm.pt as the default).

    ``model`` other than :data:`SCENARIO_MODEL` is a model path; otherwise the scenario's
    ``kidl.model`` params are resolved as the runtime does. A missing file is recorded as
    ``missing:<path>`` and an unreadable XML as ``unreadable`` (the run will fail and say so).
    """
    out = [f"cfg:{_file_sha(scenario)}"]
    try:
        files = scenario_inputs(scenario)
        refs = _model_refs(files) if model == SCENARIO_MODEL else set()
    except (etree.XMLSyntaxError, OSError):
        return out + ["unreadable"]
    for tag, f in files:
        out.append(f"{tag}:{f.name}:{_file_sha(f)}" if f.is_file() else f"missing:{f}")
    if model != SCENARIO_MODEL:
        return out + [f"model:{_file_sha(Path(model))}"]
    for ref, file_dir in sorted(refs):
        try:
            out.append(f"{ref}:{_file_sha(_model_file(ref, file_dir, scenario.parent))}")
        except UserInputError:
            out.append(f"missing:{ref}")
    return out


model_fingerprint = input_fingerprint
"""Former name of :func:`input_fingerprint`."""


def _args_fingerprint(values: list[str]) -> list[str]:
    """Content hashes of SUMO option values that name existing files (as SUMO, from the cwd)."""
    return [f"{v}:{_file_sha(Path(v))}" for v in values if v and Path(v).is_file()]


def _run_id(scn: Path, model: str, share: float | None,
            vtype_shares: tuple[tuple[str, float], ...], scale: float, failsafe: str,
            seed: int, digest: str) -> str:
    """The readable run id:
    ``<scenario>_<model>[_s<share>][_<vtype><share>]_x<scale>[_<failsafe>]_seed<seed>_<hash>``."""
    mname = "scn" if model == SCENARIO_MODEL else Path(model).stem
    share_s = "" if share is None else f"_s{_slug(share)}"
    vt_s = "".join(f"_{_slug(k)}{_slug(v)}" for k, v in vtype_shares)
    fs_s = "" if failsafe in ("none", SCENARIO_FAILSAFE) else f"_{_slug(failsafe)}"
    return (f"{_slug(scn.stem)}_{_slug(mname)}{share_s}{vt_s}_x{_slug(scale)}{fs_s}"
            f"_seed{seed}_{digest}")


def expand(cfg: SweepConfig) -> list[RunSpec]:
    """The sweep's runs in grid order (scenario, model, KIDL share, vType shares, scale, seed,
    SUMO options).

    Run ids are readable and stable:
    ``<scenario>_<model>[_s<share>][_<vtype><share>]_x<scale>[_<failsafe>]_seed<seed>_<hash>``
    where the hash covers every setting that changes the result and the content of every file
    the run reads (:func:`input_fingerprint`), so editing the TOML, a route, net or additional
    file, or replacing a model never reuses a finished run whose inputs differ.
    """
    base = cfg.base_dir
    scenarios = []
    for s in cfg.grid.scenario:
        p = (base / s).resolve()
        if not p.is_file():
            raise UserInputError(p, "scenario file not found (named in the sweep's [grid])")
        scenarios.append(p)
    models = [m if m == SCENARIO_MODEL else
              str(resolve_model_ref(m, base, f"sweep {cfg.name} [grid] model"))
              for m in cfg.grid.model]
    opt_names = sorted(cfg.grid.sumo)
    opt_values = [[str(v) for v in cfg.grid.sumo[k]] for k in opt_names]
    vt_names = sorted(cfg.grid.vtype_share)
    vt_values = [cfg.grid.vtype_share[k] for k in vt_names]
    out = Path(cfg.out).resolve()
    fingerprints = {(scn, m): input_fingerprint(scn, m) for scn in scenarios for m in models}
    args_fp = _args_fingerprint(list(cfg.sumo_args))
    specs: list[RunSpec] = []
    combos = itertools.product(scenarios, models, cfg.grid.kidl_share,
                               itertools.product(*vt_values), cfg.grid.scale,
                               cfg.grid.failsafe or [cfg.failsafe], cfg.grid.seed,
                               itertools.product(*opt_values))
    for i, (scn, model, share, vts, scale, failsafe, seed, opts) in enumerate(combos):
        sumo_options = tuple(zip(opt_names, opts))
        vtype_shares = tuple(zip(vt_names, vts))
        if sum(vts) > 1.0 + 1e-9:
            raise UserInputError(None, f"sweep {cfg.name}: vtype_share {dict(vtype_shares)} "
                                       "sums to more than 1")
        key_items = [str(scn), model, share, scale, seed, sumo_options, cfg.end, failsafe,
                     cfg.sumo_args, cfg.fcd_period, cfg.measure.edges, cfg.measure.warmup,
                     fingerprints[(scn, model)]]
        if vtype_shares:
            key_items.append(vtype_shares)
        file_args = args_fp + _args_fingerprint([v for _, v in sumo_options])
        if file_args:
            key_items.append(file_args)
        h = hashlib.sha256(json.dumps(key_items).encode()).hexdigest()[:8]
        specs.append(RunSpec(
            run_id=_run_id(scn, model, share, vtype_shares, scale, failsafe, seed, h), index=i,
            scenario=str(scn), model=model, kidl_share=share,
            scale=scale, seed=seed, sumo_options=sumo_options, vtype_shares=vtype_shares,
            end=cfg.end,
            failsafe=failsafe, sumo_args=tuple(cfg.sumo_args), keep_fcd=cfg.keep_fcd,
            fcd_period=cfg.fcd_period, plots=cfg.plots,
            measure_edges=tuple(cfg.measure.edges), warmup=cfg.measure.warmup,
            sweep_out=str(out)))
    ids = [s.run_id for s in specs]
    if len(set(ids)) != len(ids):
        raise UserInputError(None, f"sweep {cfg.name}: the grid repeats a combination")
    return specs


