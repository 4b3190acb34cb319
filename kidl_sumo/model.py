"""The KIDL model contract, written once and checked when a model is loaded.

A car-following model file is a TorchScript module

    forward(x: Tensor[N, 3]) -> Tensor[N]

with input columns ``[v, s, dv]``:

* ``v``  follower speed                                   [m/s]
* ``s``  net gap, front bumper to the leader's rear bumper [m]
* ``dv`` approach rate ``v_follower - v_leader``           [m/s]  (positive = closing in)

and output the follower's acceleration [m/s^2]. Input normalisation lives inside the module.
The file carries its metadata as the extra file ``kidl.json`` (see :data:`REQUIRED_KEYS`).

Free road (no leader within sight) is fed to the model as ``s = domain.s[1]`` (the top of the
gap domain) and ``dv = 0``: :data:`FREE_ROAD_RULE`.

Rules checked by :func:`load_model`, each with its own message:

1. the file exists and is a TorchScript archive;
2. it carries ``kidl.json`` with every required key and the current contract version;
3. the conventions written there are the contract's (input order, units, gap, dv sign);
4. a probe batch spread over the model's domain gives an output of shape ``[N]``;
5. that output is finite everywhere.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np
import torch

CONTRACT_VERSION = 1
"""Version of this contract; a file written for another version is refused."""
METADATA_FILE = "kidl.json"
"""Name of the metadata entry inside the TorchScript archive."""
INPUT_COLUMNS = ("v", "s", "dv")
"""Order of the input columns."""
UNITS = {"v": "m/s", "s": "m", "dv": "m/s", "a": "m/s^2"}
"""SI units of inputs and output."""
GAP_DEFINITION = "net gap, follower front bumper to leader rear bumper"
DV_DEFINITION = "v_follower - v_leader"
FREE_ROAD_RULE = "no leader: s = domain s upper bound, dv = 0"
REQUIRED_KEYS = (
    "contract_version",
    "name",
    "inputs",
    "units",
    "gap_definition",
    "dv_definition",
    "domain",
    "dtype",
)
"""Keys every model card must have; optional ones: description, free_road, teacher,
prompt_hash, label_set_hash, style, training, stability (see :func:`stability_schema`)."""
PROBE_POINTS_PER_AXIS = 9
"""Probe batch: a 9x9x9 grid over the domain plus its corners."""


class ModelContractError(ValueError):
    """A model file breaks the contract; ``str()`` names the file and the rule."""

    def __init__(self, path: str | Path, rule: str) -> None:
        self.path = str(path)
        self.rule = rule
        super().__init__(f"{path}: {rule}")


@dataclass(frozen=True)
class Domain:
    """Input ranges the model was trained on; inputs outside are clamped by the runtime."""

    v: tuple[float, float] = (0.0, 40.0)  # [m/s]
    s: tuple[float, float] = (0.1, 100.0)  # [m]
    dv: tuple[float, float] = (-5.0, 5.0)  # [m/s]

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Domain":
        try:
            dom = cls(**{k: (float(d[k][0]), float(d[k][1])) for k in INPUT_COLUMNS})
        except (KeyError, TypeError, IndexError, ValueError) as exc:
            raise ValueError(f"domain needs [lo, hi] for each of {INPUT_COLUMNS}: {exc}") from exc
        for k in INPUT_COLUMNS:
            lo, hi = getattr(dom, k)
            if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
                raise ValueError(f"domain {k} = [{lo}, {hi}] is not a finite, increasing range")
        return dom

    def to_dict(self) -> dict[str, list[float]]:
        return {k: list(getattr(self, k)) for k in INPUT_COLUMNS}

    @property
    def lower(self) -> np.ndarray:
        return np.array([self.v[0], self.s[0], self.dv[0]])

    @property
    def upper(self) -> np.ndarray:
        return np.array([self.v[1], self.s[1], self.dv[1]])

    def clamp(self, x: np.ndarray) -> tuple[np.ndarray, int]:
        """Clamp rows ``[v, s, dv]`` into the domain; returns (clamped copy, rows changed)."""
        clamped = np.clip(x, self.lower, self.upper)
        changed = int(np.count_nonzero(np.any(clamped != x, axis=1)))
        return clamped, changed

    def grid(self, n: int) -> np.ndarray:
        """A dense ``n^3 x 3`` grid over the domain (rows ``[v, s, dv]``)."""
        axes = [np.linspace(lo, hi, n) for lo, hi in (self.v, self.s, self.dv)]
        return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)


@dataclass
class ModelCard:
    """The metadata of a model file (``kidl.json``), plus the file it came from."""

    name: str
    domain: Domain
    dtype: str
    metadata: dict[str, Any] = field(default_factory=dict)
    path: str = ""

    @property
    def style(self) -> str | None:
        return self.metadata.get("style")

    @property
    def stability(self) -> dict[str, Any] | None:
        return self.metadata.get("stability")

    def summary_lines(self) -> list[str]:
        """Human-readable model card, one fact per line (used by ``kidl-sumo inspect``)."""
        md = self.metadata
        lines = [
            f"model:         {self.name}",
            f"file:          {self.path}",
            f"contract:      v{md.get('contract_version')}  inputs {md.get('inputs')}  "
            f"dtype {self.dtype}",
            f"units:         {md.get('units')}",
            f"gap:           {md.get('gap_definition')}",
            f"dv:            {md.get('dv_definition')}",
            f"free road:     {md.get('free_road', FREE_ROAD_RULE)}",
            "domain:        "
            + ", ".join(f"{k} [{lo:g}, {hi:g}] {UNITS[k]}" for k, (lo, hi) in
                        ((k, getattr(self.domain, k)) for k in INPUT_COLUMNS)),
        ]
        for key in ("description", "style", "teacher", "prompt_hash", "label_set_hash"):
            if md.get(key) is not None:
                val = md[key]
                lines.append(f"{key + ':':<15}{json.dumps(val) if isinstance(val, dict) else val}")
        if md.get("parameters"):
            lines.append("parameters:    " + ", ".join(f"{k}={v:g}" if isinstance(v, (int, float))
                                                      else f"{k}={v}"
                                                      for k, v in md["parameters"].items()))
        if md.get("training"):
            lines.append("training:")
            for key, val in sorted(md["training"].items()):
                lines.append(f"  {key}: " + (json.dumps(val, sort_keys=True)
                                             if isinstance(val, (dict, list)) else str(val)))
        stab = self.stability
        if stab:
            lines.append("stability:")
            for key in ("monotonicity_violation_share", "monotonicity_grid_points",
                        "local_stable", "string_stable", "min_string_margin",
                        "v_min_string_margin"):
                if key in stab:
                    lines.append(f"  {key}: {stab[key]}")
            eq = stab.get("equilibria") or []
            if eq:
                lines.append(f"  equilibria ({len(eq)}):   v_e [m/s]  s_e [m]  string margin")
                step = max(1, len(eq) // 10)
                for e in eq[::step]:
                    lines.append(f"    {e['v']:8.2f} {e['s']:8.2f} {e['string_margin']:+.4g}")
        else:
            lines.append("stability:     (no stability report in this file)")
        return lines


def stability_schema() -> dict[str, str]:
    """Documented shape of ``metadata['stability']`` (written by ``kidl_train``)."""
    return {
        "monotonicity_violation_share": "share of a dense grid with da/ds < 0 or da/ddv > 0",
        "monotonicity_grid_points": "number of grid points checked",
        "local_stable": "bool: f_v < 0, f_s > 0, f_dv < 0... at every equilibrium",
        "string_stable": "bool: string margin > 0 at every equilibrium",
        "min_string_margin": "min over equilibria of f_v^2 - 2 f_s + 2 f_v f_dv [1/s^2]",
        "v_min_string_margin": "v_e where the minimum is reached [m/s]",
        "equilibria": "list of {v, s, f_v, f_s, f_dv, string_margin} along the equilibrium curve",
    }


class CarFollowingModel:
    """A loaded, checked model: one batched :meth:`predict` over numpy arrays."""

    def __init__(self, module: torch.jit.ScriptModule, card: ModelCard) -> None:
        self.module = module
        self.card = card
        self.domain = card.domain
        self._dtype = getattr(torch, card.dtype)

    @property
    def name(self) -> str:
        return self.card.name

    def predict_rows(self, x: np.ndarray) -> np.ndarray:
        """Acceleration [m/s^2] for rows ``[v, s, dv]`` (no clamping), as float64."""
        if x.shape[0] == 0:
            return np.zeros(0)
        with torch.inference_mode():
            out = self.module(torch.from_numpy(np.ascontiguousarray(x)).to(self._dtype))
        return out.numpy().astype(np.float64, copy=False)

    def predict(self, v: np.ndarray, s: np.ndarray, dv: np.ndarray) -> np.ndarray:
        """Acceleration [m/s^2] for speeds v [m/s], net gaps s [m], approach rates dv [m/s]."""
        return self.predict_rows(np.column_stack([v, s, dv]).astype(np.float64))

    def free_road_input(self) -> tuple[float, float]:
        """(s, dv) fed to the model when there is no leader."""
        return self.domain.s[1], 0.0


def build_metadata(*, name: str, domain: Domain, dtype: str = "float32",
                   description: str = "", **extra: Any) -> dict[str, Any]:
    """The contract's fixed fields plus ``extra`` (teacher, training, stability, ...)."""
    md: dict[str, Any] = {
        "contract_version": CONTRACT_VERSION,
        "name": name,
        "description": description,
        "inputs": list(INPUT_COLUMNS),
        "units": dict(UNITS),
        "gap_definition": GAP_DEFINITION,
        "dv_definition": DV_DEFINITION,
        "free_road": FREE_ROAD_RULE,
        "domain": domain.to_dict(),
        "dtype": dtype,
    }
    md.update({k: v for k, v in extra.items() if v is not None})
    return md


def save_model(module: torch.nn.Module, path: str | Path, *, name: str, domain: Domain,
               description: str = "", dtype: str | None = None, **extra: Any) -> Path:
    """Script ``module`` (if needed), attach ``kidl.json`` and write it; re-load to check.

    ``extra`` goes into the metadata (teacher, prompt_hash, label_set_hash, style, training,
    parameters, stability). Raises :class:`ModelContractError` if the result breaks the contract.
    """
    path = Path(path)
    scripted = module if isinstance(module, torch.jit.ScriptModule) else torch.jit.script(module)
    scripted.eval()
    if dtype is None:
        tensors = list(scripted.parameters()) + list(scripted.buffers())
        dtype = str(tensors[0].dtype).replace("torch.", "") if tensors else "float64"
    md = build_metadata(name=name, domain=domain, dtype=dtype, description=description, **extra)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    torch.jit.save(scripted, str(tmp), _extra_files={METADATA_FILE: json.dumps(md, indent=1)})
    load_model(tmp)  # refuse to write a file that would be refused at load
    tmp.replace(path)
    return path


def read_metadata(path: str | Path) -> tuple[torch.jit.ScriptModule, dict[str, Any]]:
    """Load the TorchScript module and its raw ``kidl.json`` (rules 1-2 only)."""
    path = Path(path)
    if not path.is_file():
        raise ModelContractError(path, "model file not found")
    extra = {METADATA_FILE: ""}
    try:
        module = torch.jit.load(str(path), map_location="cpu", _extra_files=extra)
    except Exception as exc:  # torch raises RuntimeError or ValueError with long C++ traces
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise ModelContractError(path, f"not a readable TorchScript file ({first})") from exc
    raw = extra[METADATA_FILE]
    if not raw:
        raise ModelContractError(path, f"missing metadata: no '{METADATA_FILE}' inside the file")
    try:
        md = json.loads(raw)
    except json.JSONDecodeError as exc:
        raise ModelContractError(path, f"metadata '{METADATA_FILE}' is not valid JSON ({exc})")
    if not isinstance(md, dict):
        raise ModelContractError(path, f"metadata '{METADATA_FILE}' must be a JSON object")
    return module, md


def _check_metadata(path: Path, md: dict[str, Any]) -> ModelCard:
    missing = [k for k in REQUIRED_KEYS if k not in md]
    if missing:
        raise ModelContractError(path, f"missing metadata keys in {METADATA_FILE}: {missing}")
    if md["contract_version"] != CONTRACT_VERSION:
        raise ModelContractError(path, f"contract version {md['contract_version']!r} is not the "
                                       f"supported version {CONTRACT_VERSION}")
    if list(md["inputs"]) != list(INPUT_COLUMNS):
        raise ModelContractError(path, f"input order {md['inputs']} is not {list(INPUT_COLUMNS)}")
    if md["units"] != UNITS:
        raise ModelContractError(path, f"units {md['units']} are not {UNITS}")
    if md["gap_definition"] != GAP_DEFINITION:
        raise ModelContractError(path, f"gap definition must be '{GAP_DEFINITION}'")
    if md["dv_definition"] != DV_DEFINITION:
        raise ModelContractError(path, f"dv definition must be '{DV_DEFINITION}'")
    if md["dtype"] not in ("float32", "float64"):
        raise ModelContractError(path, f"dtype {md['dtype']!r} is not float32 or float64")
    try:
        domain = Domain.from_dict(md["domain"])
    except ValueError as exc:
        raise ModelContractError(path, str(exc)) from exc
    return ModelCard(name=str(md["name"]), domain=domain, dtype=md["dtype"], metadata=md,
                     path=str(path))


def probe_batch(domain: Domain) -> np.ndarray:
    """Points spread over the domain where every model must give a finite output."""
    return domain.grid(PROBE_POINTS_PER_AXIS)


def load_model(path: str | Path) -> CarFollowingModel:
    """Load a model file and check every contract rule; raises :class:`ModelContractError`."""
    path = Path(path)
    module, md = read_metadata(path)
    card = _check_metadata(path, md)
    model = CarFollowingModel(module, card)
    x = probe_batch(card.domain)
    try:
        with torch.inference_mode():
            out = module(torch.from_numpy(x).to(getattr(torch, card.dtype)))
    except Exception as exc:
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise ModelContractError(path, f"forward on a probe batch of shape [{len(x)}, 3] failed "
                                       f"({first})") from exc
    if not isinstance(out, torch.Tensor) or tuple(out.shape) != (len(x),):
        shape = tuple(out.shape) if isinstance(out, torch.Tensor) else type(out).__name__
        raise ModelContractError(path, f"wrong output shape: input [{len(x)}, 3] gave {shape}, "
                                       f"expected [{len(x)}]")
    bad = ~torch.isfinite(out)
    if bool(bad.any()):
        i = int(torch.nonzero(bad)[0])
        raise ModelContractError(path, f"non-finite output (NaN/inf) on {int(bad.sum())} of "
                                       f"{len(x)} probe inputs, e.g. [v, s, dv] = "
                                       f"{x[i].round(3).tolist()}")
    return model


__all__ = [
    "CONTRACT_VERSION", "METADATA_FILE", "INPUT_COLUMNS", "UNITS", "GAP_DEFINITION",
    "DV_DEFINITION", "FREE_ROAD_RULE", "REQUIRED_KEYS", "Domain", "ModelCard",
    "CarFollowingModel", "ModelContractError", "build_metadata", "save_model", "load_model",
    "read_metadata", "probe_batch", "stability_schema",
]
