"""Batch sweeps: a grid of runs (scenario x model x KIDL share x demand scale x seed x SUMO
options), each in its own process, resumable, with one results table.

Layout of a sweep folder ``OUT``::

    OUT/sweep.json            the resolved sweep (for the record)
    OUT/runs/RUN_ID/          one folder per finished run: summary.json (runner summary plus a
                              "sweep" block with the run's parameters and measures),
                              scenario/ (the per-run scenario copy), tripinfo.xml, edgedata.xml,
                              fcd.parquet (when kept)
    OUT/failed/RUN_ID.json    the last failure of a run that has not succeeded yet
    OUT/results.parquet       one row per run (written atomically at the end of the sweep)

Resumability: a run executes in ``OUT/.tmp/RUN_ID-<random>/`` and its folder is renamed to
``OUT/runs/RUN_ID`` only once its summary.json is complete (rename is atomic), so a folder in
``runs/`` is always a finished run and is skipped next time; killing the sweep at any moment
loses only the runs in flight. Each run is one process: libsumo holds one simulation per process
(local: a 'spawn' process pool with one task per child; Ray: tasks with ``max_calls=1``).

The KIDL share of a run is applied to a copy of the scenario: in every ``vTypeDistribution``
that mixes KIDL vTypes (``<param key="kidl.model">``) and other vTypes, the KIDL members'
probabilities are scaled to sum to the share and the others to ``1 - share`` (relative weights
within each group are kept). Demand scale is SUMO's ``--scale``.
"""
from __future__ import annotations

import concurrent.futures as cf
import contextlib
import hashlib
import itertools
import json
import logging
import math
import multiprocessing
import os
import shutil
import sys
import tomllib
import uuid
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Iterator

from lxml import etree

from .errors import UserInputError
from .files import write_json_atomic
from .scenario import KIDL_MODEL_PARAM

log = logging.getLogger(__name__)

SCENARIO_FAILSAFE = "scenario"
"""Failsafe value meaning: as each KIDL vType's ``kidl.failsafe`` param says (default none)."""
SCENARIO_MODEL = "scenario"
"""Grid value for ``model`` meaning: keep each vType's own ``kidl.model``."""
RESULTS_FILE = "results.parquet"
"""Name of the results table in a sweep folder."""
RUNS_DIR = "runs"
"""Sub-folder of finished runs."""
EDGEDATA_PERIOD = 10.0
"""Aggregation period [s] of the study-segment edgeData (the speed time series behind
``wave_amplification``)."""


# ---------------------------------------------------------------- configuration ---------------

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
        if f not in ("none", "sumo-safe", "kinematic", SCENARIO_FAILSAFE):
            raise UserInputError(path, f"failsafe {f!r} is not one of none, sumo-safe, "
                                       f"kinematic, {SCENARIO_FAILSAFE}")
    if any(x <= 0 for x in grid.scale):
        raise UserInputError(path, "scale values must be positive")
    return cfg


def _slug(value: Any) -> str:
    s = f"{value:g}" if isinstance(value, float) else str(value)
    return "".join(c if c.isalnum() or c in ".-" else "-" for c in s)[:40]


def _file_sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()[:16]


def model_fingerprint(scenario: Path, model: str) -> list[str]:
    """Content hashes of the model files a run would load (so a run id changes when a model
    file changes, e.g. when models/kidl.pt replaces models/idm.pt as the default).

    ``model`` other than :data:`SCENARIO_MODEL` is a model path; otherwise the scenario's
    ``kidl.model`` params are resolved as the runtime does. A missing model is recorded as
    ``missing:<ref>`` (the run will fail and say so).
    """
    from .scenario import resolve_model_ref
    if model != SCENARIO_MODEL:
        return [_file_sha(Path(model))]
    refs: set[str] = set()
    try:
        root = etree.parse(str(scenario)).getroot()
        files = [(scenario.parent / v).resolve() for tag in ("route-files", "additional-files")
                 for v in _sumocfg_values(root, tag)]
        for f in files:
            if f.is_file():
                for prm in etree.parse(str(f)).getroot().iter("param"):
                    if prm.get("key") == KIDL_MODEL_PARAM:
                        refs.add(prm.get("value", "").strip())
    except (etree.XMLSyntaxError, OSError):
        return ["unreadable"]
    out = []
    for ref in sorted(refs):
        try:
            out.append(f"{ref}:{_file_sha(resolve_model_ref(ref, scenario.parent, ref))}")
        except UserInputError:
            out.append(f"missing:{ref}")
    return out


def expand(cfg: SweepConfig) -> list[RunSpec]:
    """The sweep's runs in grid order (scenario, model, KIDL share, vType shares, scale, seed,
    SUMO options).

    Run ids are readable and stable:
    ``<scenario>_<model>[_s<share>][_<vtype><share>]_x<scale>[_<failsafe>]_seed<seed>_<hash>``
    where the hash covers every setting that changes the result, the content of the model
    files included, so editing the TOML or replacing a model never reuses a finished run whose
    settings differ.
    """
    from .scenario import resolve_model_ref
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
    fingerprints = {(scn, m): model_fingerprint(scn, m) for scn in scenarios for m in models}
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
        if vtype_shares:  # only when used, so ids of sweeps without it stay as they were
            key_items.append(vtype_shares)
        key = json.dumps(key_items)
        h = hashlib.sha256(key.encode()).hexdigest()[:8]
        mname = "scn" if model == SCENARIO_MODEL else Path(model).stem
        share_s = "" if share is None else f"_s{_slug(share)}"
        vt_s = "".join(f"_{_slug(k)}{_slug(v)}" for k, v in vtype_shares)
        fs_s = "" if failsafe in ("none", SCENARIO_FAILSAFE) else f"_{_slug(failsafe)}"
        run_id = (f"{_slug(scn.stem)}_{_slug(mname)}{share_s}{vt_s}_x{_slug(scale)}{fs_s}"
                  f"_seed{seed}_{h}")
        specs.append(RunSpec(
            run_id=run_id, index=i, scenario=str(scn), model=model, kidl_share=share,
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


# ---------------------------------------------------------------- per-run scenario copy -------

def _sumocfg_values(root: etree._Element, tag: str) -> list[str]:
    out: list[str] = []
    for el in root.iter(tag):
        out += [v.strip() for v in el.get("value", "").split(",") if v.strip()]
    return out


def _is_kidl(vtype: etree._Element) -> bool:
    return any(p.get("key") == KIDL_MODEL_PARAM for p in vtype.findall("param"))


def set_kidl_share(trees: list[etree._ElementTree], share: float) -> int:
    """Rescale every mixed vTypeDistribution in ``trees`` to KIDL share ``share`` [0, 1].

    Handles nested ``<vType probability=..>`` members and the ``vTypes="a b"
    probabilities="p q"`` form. Returns how many distributions were changed.
    """
    kidl_ids = {vt.get("id") for t in trees for vt in t.getroot().iter("vType") if _is_kidl(vt)}
    changed = 0
    for t in trees:
        for dist in t.getroot().iter("vTypeDistribution"):
            members = dist.findall("vType")
            if members:
                ids = [m.get("id") for m in members]
                probs = [float(m.get("probability", "1")) for m in members]
            else:
                ids = dist.get("vTypes", "").split()
                given = dist.get("probabilities", "").split()
                probs = [float(x) for x in given] if given else [1.0] * len(ids)
            is_k = [i in kidl_ids for i in ids]
            if not any(is_k) or all(is_k):
                continue
            new = _rescale(probs, is_k, share)
            if members:
                for m, p in zip(members, new):
                    m.set("probability", f"{p:.12g}")
            else:
                dist.set("probabilities", " ".join(f"{p:.12g}" for p in new))
            changed += 1
    return changed


def _members(dist: etree._Element) -> tuple[list[str], list[float], list[etree._Element]]:
    members = dist.findall("vType")
    if members:
        return ([m.get("id") for m in members],
                [float(m.get("probability", "1")) for m in members], members)
    ids = dist.get("vTypes", "").split()
    given = dist.get("probabilities", "").split()
    return ids, ([float(x) for x in given] if given else [1.0] * len(ids)), []


def _store(dist: etree._Element, members: list[etree._Element], probs: list[float]) -> None:
    if members:
        for m, p in zip(members, probs):
            m.set("probability", f"{p:.12g}")
    else:
        dist.set("probabilities", " ".join(f"{p:.12g}" for p in probs))


def set_vtype_shares(trees: list[etree._ElementTree], shares: dict[str, float],
                     where: str | Path) -> int:
    """Give each named group of vTypes its share [0, 1] in every vTypeDistribution holding it.

    A key is a vType id or several joined by ``+`` (``"kidl_aggressive+kidl_aggressive_hov"``):
    the group's members present in a distribution share the group's share in their original
    proportions; the distribution's other members share the rest likewise. Raises
    :class:`UserInputError` when a group is in no distribution or the shares exceed 1.
    Returns how many distributions were changed.
    """
    groups = {key: set(key.split("+")) for key in shares}
    changed, found = 0, set()
    for t in trees:
        for dist in t.getroot().iter("vTypeDistribution"):
            ids, probs, members = _members(dist)
            label = ["" for _ in ids]
            for key, g in groups.items():
                for k, i in enumerate(ids):
                    if i in g:
                        label[k] = key
            present = {lab for lab in label if lab}
            if not present:
                continue
            found.update(present)
            rest = 1.0 - sum(shares[key] for key in present)
            if rest < -1e-9:
                raise UserInputError(where, f"vtype shares {shares} sum to more than 1")
            targets = {key: shares[key] for key in present} | {"": max(rest, 0.0)}
            new = list(probs)
            for lab, target in targets.items():
                idx = [k for k in range(len(ids)) if label[k] == lab]
                tot = sum(probs[k] for k in idx)
                for k in idx:
                    new[k] = target * (probs[k] / tot if tot > 0 else 1.0 / len(idx))
            _store(dist, members, new)
            changed += 1
    missing = sorted(set(shares) - found)
    if missing:
        raise UserInputError(where, f"vtype_share names vType(s) {missing} that are in no "
                                    "vTypeDistribution")
    return changed


def _rescale(probs: list[float], is_kidl: list[bool], share: float) -> list[float]:
    """Probabilities with the KIDL group summing to ``share`` and the rest to ``1 - share``."""
    out = []
    for group, target in ((True, share), (False, 1.0 - share)):
        idx = [i for i, k in enumerate(is_kidl) if k is group]
        tot = sum(probs[i] for i in idx)
        for i in idx:
            w = probs[i] / tot if tot > 0 else 1.0 / len(idx)
            out.append((i, target * w))
    return [p for _, p in sorted(out)]


def kidl_share_of(route_files: Iterable[Path]) -> float | None:
    """The KIDL share of the first mixed vTypeDistribution in ``route_files`` (None: none)."""
    trees = [etree.parse(str(f)) for f in route_files]
    kidl_ids = {vt.get("id") for t in trees for vt in t.getroot().iter("vType") if _is_kidl(vt)}
    for t in trees:
        for dist in t.getroot().iter("vTypeDistribution"):
            members = dist.findall("vType")
            ids = [m.get("id") for m in members] or dist.get("vTypes", "").split()
            probs = ([float(m.get("probability", "1")) for m in members] if members else
                     [float(x) for x in dist.get("probabilities", "").split()] or [1.0] * len(ids))
            is_k = [i in kidl_ids for i in ids]
            if any(is_k) and not all(is_k):
                return sum(p for p, k in zip(probs, is_k) if k) / sum(probs)
    return None


def prepare_scenario(spec: RunSpec, run_dir: Path) -> tuple[Path, list[str]]:
    """Write the run's scenario copy under ``run_dir/scenario``; return (.sumocfg, SUMO args).

    The copy names the original net file, route and additional files by absolute path,
    except the files holding vTypes (rewritten for the KIDL share, and with relative
    ``kidl.model`` paths made absolute). Measurement outputs go to ``run_dir``.
    """
    src = Path(spec.scenario)
    src_dir = src.parent
    try:
        cfg = etree.parse(str(src))
    except (etree.XMLSyntaxError, OSError) as exc:
        raise UserInputError(src, f"malformed .sumocfg ({exc})") from exc
    scen_dir = run_dir / "scenario"
    scen_dir.mkdir(parents=True, exist_ok=True)
    root = cfg.getroot()
    file_tags = ("route-files", "additional-files")
    trees: dict[Path, etree._ElementTree] = {}
    for tag in file_tags:
        for v in _sumocfg_values(root, tag):
            p = (src_dir / v).resolve()
            if not p.is_file():
                raise UserInputError(src, f"{tag} entry {v} not found (looked at {p})")
            trees[p] = etree.parse(str(p))
    vtype_files = {p for p, t in trees.items()
                   if t.getroot().find(".//vType") is not None}
    if spec.kidl_share is not None:
        n = set_kidl_share([trees[p] for p in vtype_files], spec.kidl_share)
        if n == 0:
            raise UserInputError(src, "kidl_share is set but the scenario has no "
                                      "vTypeDistribution mixing KIDL and other vTypes")
    if spec.vtype_shares:
        set_vtype_shares([trees[p] for p in vtype_files], dict(spec.vtype_shares), src)
    rewritten: dict[Path, Path] = {}
    for k, p in enumerate(sorted(vtype_files)):
        for prm in trees[p].getroot().iter("param"):
            if prm.get("key") == KIDL_MODEL_PARAM:
                ref = prm.get("value", "")
                if (p.parent / ref).is_file():
                    prm.set("value", str((p.parent / ref).resolve()))
                elif (src_dir / ref).is_file():
                    prm.set("value", str((src_dir / ref).resolve()))
        dst = scen_dir / f"{k}_{p.name}"
        trees[p].write(str(dst), xml_declaration=True, encoding="UTF-8")
        rewritten[p] = dst
    for tag in ("net-file", *file_tags):
        for el in root.iter(tag):
            vals = [(src_dir / v.strip()).resolve() for v in el.get("value", "").split(",")
                    if v.strip()]
            # rewritten files by name (they sit beside the copy, which moves with the run
            # folder), the others by absolute path
            el.set("value", ",".join(rewritten[p].name if p in rewritten else str(p)
                                     for p in vals))
    measure_add = None
    if spec.measure_edges:
        measure_add = scen_dir / "measure.add.xml"
        measure_add.write_text(
            '<additional>\n    <edgeData id="sweep_measure" file="{}" begin="{:g}" '
            'period="{:g}" excludeEmpty="false" edges="{}"/>\n</additional>\n'.format(
                "../edgedata.xml", spec.warmup, EDGEDATA_PERIOD,
                " ".join(spec.measure_edges)))
        inp = root.find("input")
        if inp is None:
            inp = etree.SubElement(root, "input")
        add = inp.find("additional-files")
        if add is None:
            etree.SubElement(inp, "additional-files", value=measure_add.name)
        else:
            add.set("value", ",".join(filter(None, [add.get("value", ""), measure_add.name])))
    dst_cfg = scen_dir / src.name
    cfg.write(str(dst_cfg), xml_declaration=True, encoding="UTF-8")
    args = ["--tripinfo-output", str(run_dir / "tripinfo.xml"),
            "--scale", f"{spec.scale:g}", *spec.sumo_args]
    for k, v in spec.sumo_options:
        args += [f"--{k.lstrip('-')}", v]
    return dst_cfg, args


# ---------------------------------------------------------------- measures --------------------

def parse_tripinfo(path: Path, warmup: float) -> dict[str, float | int | None]:
    """Trips that arrived after ``warmup`` [s]: count, arrivals per hour, mean duration [s],
    mean time loss [s], mean depart delay [s]."""
    if not path.is_file():
        return {"arrived": 0, "arrivals_per_hour": None, "trip_duration": None,
                "time_loss": None, "depart_delay": None}
    n, dur, loss, delay = 0, 0.0, 0.0, 0.0
    for _, el in etree.iterparse(str(path), tag="tripinfo"):
        arr = float(el.get("arrival", "-1"))
        if arr >= warmup:
            n += 1
            dur += float(el.get("duration", "0"))
            loss += float(el.get("timeLoss", "0"))
            delay += float(el.get("departDelay", "0"))
        el.clear()
    return {"arrived": n, "arrivals_per_hour": None, "trip_duration": dur / n if n else None,
            "time_loss": loss / n if n else None, "depart_delay": delay / n if n else None}


def parse_edgedata(path: Path, edges: tuple[str, ...]) -> dict[str, float | None]:
    """Segment measures from a periodic edgeData file.

    ``segment_left``: vehicles leaving the last edge; ``segment_travel_time`` [s]: sum over the
    edges of length / mean speed (mean speed weighted by the vehicles' sampled seconds);
    ``segment_speed`` [m/s]: segment length / travel time; ``wave_amplification`` [-]: standard
    deviation over the intervals of the first edge's mean speed divided by that of the last
    edge's (> 1: speed oscillations grow as they travel upstream); ``segment_interval`` [s].
    """
    out: dict[str, float | None] = {"segment_left": None, "segment_travel_time": None,
                                    "segment_speed": None, "segment_interval": None,
                                    "wave_amplification": None}
    if not path.is_file() or not edges:
        return out
    root = etree.parse(str(path)).getroot()
    length: dict[str, float] = {}
    weighted: dict[str, float] = {e: 0.0 for e in edges}
    seconds: dict[str, float] = {e: 0.0 for e in edges}
    series: dict[str, list[float]] = {e: [] for e in edges}
    left = 0.0
    span = 0.0
    for iv in root.iter("interval"):
        span += float(iv.get("end")) - float(iv.get("begin"))
        for e in iv.iter("edge"):
            eid = e.get("id")
            if eid not in seconds:
                continue
            if eid == edges[-1]:
                left += float(e.get("left", "0"))
            sp, tt = e.get("speed"), e.get("traveltime")
            if sp is None or tt is None:
                continue
            sp_f, ss = float(sp), float(e.get("sampledSeconds", "0"))
            length.setdefault(eid, sp_f * float(tt))
            weighted[eid] += sp_f * ss
            seconds[eid] += ss
            series[eid].append(sp_f)
    out["segment_left"] = left
    out["segment_interval"] = span
    if all(seconds[e] > 0 and e in length for e in edges):
        speed = {e: weighted[e] / seconds[e] for e in edges}
        tt_total = sum(length[e] / speed[e] for e in edges)
        out["segment_travel_time"] = tt_total
        out["segment_speed"] = sum(length[e] for e in edges) / tt_total
    first, last = series[edges[0]], series[edges[-1]]
    if len(edges) > 1 and len(first) > 1 and len(last) > 1:
        import numpy as np
        s_last = float(np.std(last))
        if s_last > 0:
            out["wave_amplification"] = float(np.std(first)) / s_last
    return out


def measures(spec: RunSpec, run_dir: Path, sim_seconds: float) -> dict[str, Any]:
    """The sweep's measures of a finished run (see :func:`parse_tripinfo`, :func:`parse_edgedata`).

    ``throughput_vph``: vehicles per hour leaving the study segment (its last edge) after the
    warm-up; without ``[measure] edges``, arrivals per hour after the warm-up.
    """
    window = max(sim_seconds - spec.warmup, 0.0)
    m: dict[str, Any] = parse_tripinfo(run_dir / "tripinfo.xml", spec.warmup)
    if window > 0:
        m["arrivals_per_hour"] = m["arrived"] * 3600.0 / window
    m.update(parse_edgedata(run_dir / "edgedata.xml", spec.measure_edges))
    if m["segment_left"] is not None and window > 0:
        m["throughput_vph"] = m["segment_left"] * 3600.0 / window
        m["travel_time"] = m["segment_travel_time"]
    else:
        m["throughput_vph"] = m["arrivals_per_hour"]
        m["travel_time"] = m["trip_duration"]
    m["window_seconds"] = window
    return m


# ---------------------------------------------------------------- one run ---------------------

def is_complete(run_dir: Path, run_id: str) -> bool:
    """True when ``run_dir/summary.json`` is a finished run of ``run_id``."""
    try:
        s = json.loads((run_dir / "summary.json").read_text())
    except (OSError, ValueError):
        return False
    return s.get("status") == "completed" and s.get("sweep", {}).get("run_id") == run_id


def execute_run(spec: RunSpec) -> dict[str, Any]:
    """Run one sweep run in this process (call it in a fresh process: libsumo).

    Works in a private temporary folder and renames it to ``runs/RUN_ID`` when complete.
    Returns ``{"run_id", "status", "error"}``; never raises for a failed simulation.
    """
    from .runner import RunConfig, run_scenario
    out = Path(spec.sweep_out)
    final = out / RUNS_DIR / spec.run_id
    if is_complete(final, spec.run_id):
        return {"run_id": spec.run_id, "status": "skipped", "error": None}
    tmp = out / ".tmp" / f"{spec.run_id}-{os.getpid()}-{uuid.uuid4().hex[:6]}"
    tmp.mkdir(parents=True)
    failed = out / "failed" / f"{spec.run_id}.json"
    try:
        sumocfg, args = prepare_scenario(spec, tmp)
        summary = run_scenario(RunConfig(
            sumocfg=sumocfg, out=tmp, model=None if spec.model == SCENARIO_MODEL
            else Path(spec.model), end=spec.end, seed=spec.seed,
            failsafe=None if spec.failsafe == SCENARIO_FAILSAFE else spec.failsafe,
            sumo_args=args, progress=False, write_fcd=True, fcd_period=spec.fcd_period,
            plots=spec.plots))
        summary["sweep"] = {**spec.params(), **measures(spec, tmp, float(summary["sim_seconds"])),
                            "executed_pid": os.getpid()}
        if not spec.keep_fcd:
            (tmp / "fcd.parquet").unlink(missing_ok=True)
            shutil.rmtree(tmp / "fcd", ignore_errors=True)
        # paths inside the summary name the folder the run will have once renamed
        summary = json.loads(json.dumps(summary, default=str).replace(str(tmp), str(final)))
        write_json_atomic(tmp / "summary.json", summary)
    except Exception as exc:  # recorded and reported; the sweep goes on with the other runs
        log.warning("run %s failed: %s", spec.run_id, exc)
        failed.parent.mkdir(parents=True, exist_ok=True)
        write_json_atomic(failed, {**spec.params(), "status": "failed", "error": str(exc)})
        shutil.rmtree(tmp, ignore_errors=True)
        return {"run_id": spec.run_id, "status": "failed", "error": str(exc)}
    final.parent.mkdir(parents=True, exist_ok=True)
    try:
        os.rename(tmp, final)
    except OSError:  # another attempt finished first (e.g. an orphan of a killed sweep)
        if is_complete(final, spec.run_id):
            shutil.rmtree(tmp, ignore_errors=True)
        else:
            shutil.rmtree(final, ignore_errors=True)
            os.rename(tmp, final)
    failed.unlink(missing_ok=True)
    return {"run_id": spec.run_id, "status": "completed", "error": None}


# ---------------------------------------------------------------- executors -------------------

Executor = Callable[[list[RunSpec], int, Callable[[dict[str, Any]], None]], None]
"""(runs, jobs, on_done) -> None: executes every run, calling on_done with each result."""


def local_executor(specs: list[RunSpec], jobs: int,
                   on_done: Callable[[dict[str, Any]], None]) -> None:
    """Run each spec in a fresh 'spawn' process, ``jobs`` at a time."""
    ctx = multiprocessing.get_context("spawn")
    with cf.ProcessPoolExecutor(max_workers=max(1, jobs), mp_context=ctx,
                                max_tasks_per_child=1) as pool:
        futures = {pool.submit(execute_run, s): s for s in specs}
        for fut in cf.as_completed(futures):
            s = futures[fut]
            try:
                on_done(fut.result())
            except cf.process.BrokenProcessPool as exc:
                on_done({"run_id": s.run_id, "status": "failed",
                         "error": f"worker process died: {exc}"})


RAY_LOCAL_ONLY_ENV = "RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"
"""Ray setting that, when "0", keeps a local Ray on the loopback address (read at import)."""


@contextlib.contextmanager
def _ray_loopback_only() -> Iterator[None]:
    """Make a local Ray instance bind 127.0.0.1 only (DESIGN: servers listen on 127.0.0.1).

    Ray replaces a node address of 127.0.0.1 by a reachable one, and its servers listen on all
    interfaces, unless ``RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=0``; Ray reads that when imported, so
    an already-imported Ray gets the same value set on its constants module. Both are restored
    on exit. A value the user set in the environment is respected.
    """
    if RAY_LOCAL_ONLY_ENV in os.environ:
        yield
        return
    os.environ[RAY_LOCAL_ONLY_ENV] = "0"
    consts = sys.modules.get("ray._private.ray_constants")
    old = getattr(consts, "ENABLE_RAY_CLUSTER", None)
    if consts is not None:
        consts.ENABLE_RAY_CLUSTER = False
    try:
        yield
    finally:
        del os.environ[RAY_LOCAL_ONLY_ENV]
        if consts is not None:
            consts.ENABLE_RAY_CLUSTER = old


def ray_executor(address: str | None = None) -> Executor:
    """An executor running each spec as a Ray task (one fresh worker process per task).

    ``address``: an existing cluster (``ray://host:10001`` or ``host:6379``, or ``auto``);
    None starts a local Ray instance listening on 127.0.0.1. The sweep folder and the
    scenarios must be on a filesystem every node sees, and kidl-sumo installed on the nodes.
    """
    try:
        import ray
    except ImportError as exc:
        raise UserInputError(None, "--executor ray needs Ray: pip install 'kidl-sumo[ray]' "
                                   "(or pip install 'ray[default]')") from exc

    def run(specs: list[RunSpec], jobs: int, on_done: Callable[[dict[str, Any]], None]) -> None:
        started_here = False
        if not ray.is_initialized():
            if address:
                ray.init(address=address, log_to_driver=False)
            else:
                # "local": a new instance even when `ray start` left one registered here
                with _ray_loopback_only():
                    ray.init(address="local", num_cpus=max(1, jobs), include_dashboard=False,
                             log_to_driver=False, _node_ip_address="127.0.0.1")
            started_here = True
        try:
            task = ray.remote(num_cpus=1, max_calls=1)(execute_run)
            pending = {task.remote(s): s for s in specs}
            while pending:
                done, _ = ray.wait(list(pending), num_returns=1)
                for ref in done:
                    s = pending.pop(ref)
                    try:
                        on_done(ray.get(ref))
                    except ray.exceptions.RayError as exc:
                        on_done({"run_id": s.run_id, "status": "failed", "error": str(exc)})
        finally:
            if started_here:
                ray.shutdown()

    return run


# ---------------------------------------------------------------- the sweep -------------------

@dataclass
class SweepOutcome:
    """What :func:`run_sweep` did."""

    out: Path
    total: int
    skipped: int
    completed: int
    failed: int
    results: Path
    failures: list[dict[str, Any]] = field(default_factory=list)


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _clean_stale_attempts(out: Path) -> None:
    """Remove attempt folders in ``OUT/.tmp`` whose process is gone (a killed sweep's)."""
    for d in (out / ".tmp").glob("*"):
        try:
            pid = int(d.name.rsplit("-", 2)[-2])
        except (IndexError, ValueError):
            pid = -1
        if pid <= 0 or not _pid_alive(pid):
            shutil.rmtree(d, ignore_errors=True)


def run_sweep(cfg: SweepConfig, jobs: int | None = None, executor: Executor | None = None,
              progress: bool = True) -> SweepOutcome:
    """Run every unfinished run of the sweep, then write ``OUT/results.parquet``."""
    specs = expand(cfg)
    out = Path(cfg.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    _clean_stale_attempts(out)
    write_json_atomic(out / "sweep.json", {
        "name": cfg.name, "config": asdict(cfg), "runs": [s.run_id for s in specs]})
    todo = [s for s in specs if not is_complete(out / RUNS_DIR / s.run_id, s.run_id)]
    skipped = len(specs) - len(todo)
    log.info("sweep %s: %d runs, %d already finished", cfg.name, len(specs), skipped)
    counts = {"completed": 0, "failed": 0, "skipped": 0}
    failures: list[dict[str, Any]] = []
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=len(specs), initial=skipped, unit="run", desc=cfg.name)

    def on_done(r: dict[str, Any]) -> None:
        counts[r["status"]] = counts.get(r["status"], 0) + 1
        if r["status"] == "failed":
            failures.append(r)
        if bar is not None:
            bar.update(1)
            bar.set_postfix(failed=counts["failed"])

    try:
        if todo:
            (executor or local_executor)(todo, jobs or cfg.jobs, on_done)
    finally:
        if bar is not None:
            bar.close()
    results = write_results(out, specs)
    return SweepOutcome(out=out, total=len(specs), skipped=skipped + counts["skipped"],
                        completed=counts["completed"], failed=counts["failed"],
                        results=results, failures=failures)


RESULT_COLUMNS = ("status", "error", "steps", "sim_seconds", "wall_seconds", "vehicles_total",
                  "vehicles_controlled", "collisions", "teleports", "mean_speed", "speed_std",
                  "min_gap", "clamped_inputs", "failsafe_interventions")
"""Runner summary fields copied into the results table (plus the run's parameters and the
sweep measures)."""


def collect_rows(out: Path, specs: list[RunSpec] | None = None) -> list[dict[str, Any]]:
    """One row per run: finished runs from ``runs/``, failures from ``failed/``."""
    rows: list[dict[str, Any]] = []
    seen: set[str] = set()
    for d in sorted((out / RUNS_DIR).glob("*")):
        if not d.is_dir():
            continue
        try:
            s = json.loads((d / "summary.json").read_text())
        except (OSError, ValueError):
            continue
        sw = s.get("sweep", {})
        if s.get("status") != "completed" or sw.get("run_id") != d.name:
            continue
        row = dict(sw)
        row.update({k: s.get(k) for k in RESULT_COLUMNS})
        row["run_dir"] = str(d)
        rows.append(row)
        seen.add(d.name)
    for f in sorted((out / "failed").glob("*.json")):
        try:
            r = json.loads(f.read_text())
        except (OSError, ValueError):
            continue
        if r.get("run_id") not in seen:
            rows.append(r)
            seen.add(r.get("run_id"))
    if specs is not None:
        wanted = {s.run_id for s in specs}
        rows = [r for r in rows if r.get("run_id") in wanted]
    rows.sort(key=lambda r: (r.get("index", math.inf), r.get("run_id")))
    return rows


def write_results(out: Path, specs: list[RunSpec] | None = None) -> Path:
    """Write ``out/results.parquet`` atomically from the run folders; return its path."""
    import pandas as pd
    rows = collect_rows(out, specs)
    df = pd.DataFrame(rows)
    for c in df.columns:  # mixed-type object columns (e.g. all-None) -> string for Parquet
        if df[c].dtype == object and not df[c].map(lambda v: v is None or isinstance(v, str)).all():
            df[c] = df[c].astype(str)
    path = out / RESULTS_FILE
    tmp = out / f".{RESULTS_FILE}.{uuid.uuid4().hex[:8]}.tmp"
    df.to_parquet(tmp, index=False)
    os.replace(tmp, path)
    return path
