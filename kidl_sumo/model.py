"""The KIDL model contract, written once and checked when a model is loaded and at every call.

A car-following model file is a TorchScript module (``.pt``, the shipped format) or a
``torch.export`` program (``.pt2``) computing

    forward(x: Tensor[N, 3]) -> Tensor[N]

with input columns ``[v, s, dv]``:

* ``v``  follower speed                                   [m/s]
* ``s``  net gap, front bumper to the leader's rear bumper [m]
* ``dv`` approach rate ``v_follower - v_leader``           [m/s]  (positive = closing in)

and output the follower's acceleration [m/s^2]. Input normalisation lives inside the module.
The file carries its metadata as the extra file ``kidl.json`` (see :data:`REQUIRED_KEYS`).

Free road (no leader within sight) is fed to the model as ``s = domain.s[1]`` (the top of the
gap domain) and ``dv = 0``: :data:`FREE_ROAD_RULE`.

A model file is code. :func:`read_card` reads ``kidl.json`` straight from the zip archive
and runs nothing (``kidl-sumo inspect``). :func:`load_model` checks, in this order:

1. the file exists and is a TorchScript or ``torch.export`` archive;
2. it carries ``kidl.json`` with every required key and the current contract version;
3. the conventions written there are the contract's (input order, units, gap, dv sign);
4. its code runs nothing at load (no TorchScript ``__setstate__``, no ``.pt2`` pickle of more
   than tensors: see :func:`export_archive_risks`) and its graph uses only
   tensor operators of :data:`kidl_sumo.model_graph.ALLOWED_OPS` (no file, storage, process
   or Python ops), unless ``trust_model=True``;
5. a probe batch spread over the model's domain gives a finite float output of shape ``[N]``.

Rule 5 is checked again on every :meth:`CarFollowingModel.predict_rows` call: a bad output or
a forward that raises is a :class:`ModelOutputError` naming the file, the rule and an input row.

A TorchScript module of the project's own student layout (tanh ``StudentMLP``) is run by a numpy
forward of its weights once it agrees with the module on a check batch
(:mod:`kidl_sumo.model_numpy`); a non-finite result there falls back to the module, so the
checks and errors above are unchanged.
"""
from __future__ import annotations

import json
import math
import re
import uuid
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping

import numpy as np
import torch

from . import model_graph
from .errors import UserInputError
from .files import dumps_strict

CONTRACT_VERSION = 1
"""Version of this contract; a file written for another version is refused."""
METADATA_FILE = "kidl.json"
"""Name of the metadata entry inside the model archive (both formats)."""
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


FORMATS = {"torchscript": ".pt", "export": ".pt2"}
"""Model file formats: TorchScript (shipped) and ``torch.export``, with their usual suffix."""
MAX_METADATA_BYTES = 8 * 1024 * 1024
"""Largest ``kidl.json`` read from an archive [bytes] (a card is a few kB)."""
RAISE_SEARCH_ROWS = 64
"""When a forward raises, up to this many single rows are tried to name one that fails."""


class ModelContractError(UserInputError, ValueError):
    """A model file breaks the contract; ``str()`` names the file and the rule."""


class ModelOutputError(ModelContractError):
    """A model's forward raised or gave a bad output (shape, dtype, NaN/inf) for some input.

    ``row`` is an input ``[v, s, dv]`` that broke the rule (None when no single row did).
    """

    def __init__(self, path: str | Path, rule: str, row: np.ndarray | None = None) -> None:
        self.row = None if row is None else [float(r) for r in row]
        super().__init__(path, rule)


def format_row(row: Any) -> str:
    """``[v=3, s=5.2, dv=0.1]`` for an input row."""
    return "[" + ", ".join(f"{k}={float(x):.6g}" for k, x in zip(INPUT_COLUMNS, row)) + "]"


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
        """Clamp rows ``[v, s, dv]`` into the domain; returns (clamped copy, rows changed; a
        NaN counts as changed). Column by column (fewer array passes than a clip of the
        whole array and a comparison with it, on the runtime's path every step)."""
        x = np.asarray(x, dtype=float)
        out = np.empty(x.shape)
        inside = np.ones(x.shape[0], dtype=bool)
        for j, (lo, hi) in enumerate((self.v, self.s, self.dv)):
            col, dst = x[:, j], out[:, j]
            np.maximum(col, lo, out=dst)  # maximum/minimum, not np.clip: its fast path
            np.minimum(dst, hi, out=dst)  # keeps -0.0 where a bound is +0.0
            inside &= col >= lo
            inside &= col <= hi
        return out, x.shape[0] - int(np.count_nonzero(inside))

    def grid(self, n: int) -> np.ndarray:
        """A dense ``n^3 x 3`` grid over the domain (rows ``[v, s, dv]``)."""
        axes = [np.linspace(lo, hi, n) for lo, hi in (self.v, self.s, self.dv)]
        return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)


def _fmt_value(val: Any) -> str:
    if isinstance(val, bool) or not isinstance(val, (int, float)):
        return json.dumps(val, sort_keys=True, default=str) if isinstance(val, (dict, list)) \
            else str(val)
    return f"{val:g}"


def _malformed(key: str, expected: str, val: Any) -> str:
    return f"{key + ':':<15}(malformed: expected {expected}, got {type(val).__name__})"


@dataclass
class ModelCard:
    """The metadata of a model file (``kidl.json``), plus the file it came from."""

    name: str
    domain: Domain
    dtype: str
    metadata: dict[str, Any] = field(default_factory=dict)
    path: str = ""
    format: str = "torchscript"

    @property
    def style(self) -> str | None:
        style = self.metadata.get("style")
        return style if isinstance(style, str) else None

    @property
    def stability(self) -> dict[str, Any] | None:
        stab = self.metadata.get("stability")
        return stab if isinstance(stab, dict) else None

    def summary_lines(self) -> list[str]:
        """Human-readable model card, one fact per line (used by ``kidl-sumo inspect``).

        Optional metadata that is malformed is shown as such, never a crash."""
        md = self.metadata
        lines = [
            f"model:         {self.name}",
            f"file:          {self.path}  ({self.format})",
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
                lines.append(f"{key + ':':<15}{_fmt_value(md[key])}")
        lines += self._parameter_lines() + self._training_lines() + self._stability_lines()
        return lines

    def _parameter_lines(self) -> list[str]:
        params = self.metadata.get("parameters")
        if not params:
            return []
        if not isinstance(params, dict):
            return [_malformed("parameters", "an object", params)]
        return ["parameters:    " + ", ".join(f"{k}={_fmt_value(v)}" for k, v in params.items())]

    def _training_lines(self) -> list[str]:
        training = self.metadata.get("training")
        if not training:
            return []
        if not isinstance(training, dict):
            return [_malformed("training", "an object", training)]
        return ["training:"] + [f"  {k}: {_fmt_value(v)}" for k, v in
                                sorted(training.items(), key=lambda kv: str(kv[0]))]

    def _stability_lines(self) -> list[str]:
        stab = self.metadata.get("stability")
        if not stab:
            return ["stability:     (no stability report in this file)"]
        if not isinstance(stab, dict):
            return [_malformed("stability", "an object", stab)]
        lines = ["stability:"]
        for key in ("monotonicity_violation_share", "monotonicity_grid_points",
                    "local_stable", "string_stable", "min_string_margin",
                    "v_min_string_margin"):
            if key in stab:
                lines.append(f"  {key}: {_fmt_value(stab[key])}")
        eq = stab.get("equilibria") or []
        if not isinstance(eq, list):
            return lines + ["  " + _malformed("equilibria", "a list", eq).strip()]
        if eq:
            lines.append(f"  equilibria ({len(eq)}):   v_e [m/s]  s_e [m]  string margin")
            step = max(1, len(eq) // 10)
            bad = 0
            for e in eq[::step]:
                try:
                    lines.append(f"    {float(e['v']):8.2f} {float(e['s']):8.2f} "
                                 f"{float(e['string_margin']):+.4g}")
                except (KeyError, TypeError, ValueError):
                    bad += 1
            if bad:
                lines.append(f"    ({bad} equilibria malformed: each needs numbers v, s, "
                             "string_margin)")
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


# --- output checks (every call) ---------------------------------------------------------

def _first_line(exc: BaseException) -> str:
    """One line for an exception; a TorchScript error's last line holds the real cause."""
    lines = [ln.strip() for ln in str(exc).strip().splitlines() if ln.strip()]
    if not lines:
        return type(exc).__name__
    if lines[0].startswith("The following operation failed in the TorchScript"):
        return lines[-1].removeprefix("builtins.")
    return f"{type(exc).__name__}: {lines[0]}"


def _raised_error(path: str, forward: Callable[[torch.Tensor], Any], xt: torch.Tensor,
                  x: np.ndarray, exc: Exception, when: str) -> ModelOutputError:
    """The error for a forward that raised on batch ``x``, naming a single row that raises."""
    culprit = None
    for i in range(min(len(x), RAISE_SEARCH_ROWS)):
        try:
            with torch.inference_mode():
                forward(xt[i:i + 1])
        except Exception:  # noqa: BLE001 - any failure of untrusted code names the row
            culprit = i
            break
    if culprit is not None:
        return ModelOutputError(path, f"forward raised {_first_line(exc)} {when} for input "
                                      f"{format_row(x[culprit])} (rule: forward runs on every "
                                      "input)", x[culprit])
    return ModelOutputError(path, f"forward raised {_first_line(exc)} {when} on a batch of "
                                  f"{len(x)} rows (first {format_row(x[0])}; single rows run; "
                                  "rule: forward runs on every batch)", x[0])


def check_output(path: str, x: np.ndarray, out: Any, when: str = "at run time") -> np.ndarray:
    """``out`` of a forward on rows ``x`` as float64 [N], or :class:`ModelOutputError`.

    Rules: a tensor (not a tuple or list), of shape ``[N]``, floating point, finite."""
    n = len(x)
    if not isinstance(out, torch.Tensor):
        raise ModelOutputError(path, f"wrong output type {type(out).__name__} {when} for a "
                                     f"batch of {n} rows, first {format_row(x[0])} (rule: "
                                     f"output is a Tensor[N])", x[0])
    if out.shape != (n,):
        raise ModelOutputError(path, f"wrong output shape {when}: input [{n}, 3] gave "
                                     f"{list(out.shape)}, expected [{n}] (first row "
                                     f"{format_row(x[0])}; rule: output shape [N])", x[0])
    if not out.is_floating_point():
        raise ModelOutputError(path, f"wrong output dtype {str(out.dtype).replace('torch.', '')}"
                                     f" {when} for input {format_row(x[0])} (rule: float "
                                     "output)", x[0])
    try:
        if out.dtype == torch.float64:
            a = out.numpy()
            if np.may_share_memory(a, x):  # e.g. ``return x[:, 0]``: never hand out a view
                a = a.copy()
        elif out.dtype == torch.float32:
            a = out.numpy().astype(np.float64)
        else:  # float16, bfloat16: numpy has no bfloat16
            a = out.to(torch.float64).numpy()
    except Exception as exc:  # noqa: BLE001 - sparse/quantized/odd tensors
        raise ModelOutputError(path, f"output not readable as an array {when} "
                                     f"({_first_line(exc)}; rule: dense CPU float output)",
                               x[0]) from exc
    if math.isfinite(a.sum()):  # NaN and inf propagate through a sum: the cheap common case
        return a
    finite = np.isfinite(a)  # a non-finite sum: NaN/inf, or finite values overflowing
    if not finite.all():
        i = int(np.flatnonzero(~finite)[0])
        what = "NaN" if np.isnan(a[i]) else ("+inf" if a[i] > 0 else "-inf")
        raise ModelOutputError(path, f"non-finite output {when}: {what} for input "
                                     f"{format_row(x[i])}, {int((~finite).sum())} of {n} rows "
                                     "(rule: finite outputs)", x[i])
    return a


class CarFollowingModel:
    """A loaded, checked model: one batched :meth:`predict` over numpy arrays.

    ``module`` is the TorchScript module or the ``torch.export`` program's module; every call
    checks the output (:func:`check_output`)."""

    def __init__(self, module: Any, card: ModelCard) -> None:
        self.module = module
        self.card = card
        self.domain = card.domain
        self._dtype = getattr(torch, card.dtype)
        self.numpy_forward: Callable[[np.ndarray], np.ndarray] | None = None
        """Set by :func:`load_model` where a checked numpy forward replaces the module."""

    @property
    def name(self) -> str:
        return self.card.name

    def predict_rows(self, x: np.ndarray) -> np.ndarray:
        """Acceleration [m/s^2] for rows ``[v, s, dv]`` (no clamping), as float64 [N].

        Raises :class:`ModelOutputError` when the forward raises or its output breaks the
        contract (not a float Tensor of shape [N], or NaN/inf)."""
        x = np.ascontiguousarray(x, dtype=np.float64)
        if x.ndim != 2 or x.shape[1] != 3:
            raise ValueError(f"predict_rows needs rows [N, 3], got shape {x.shape}")
        if x.shape[0] == 0:
            return np.zeros(0)
        if self.numpy_forward is not None:
            with np.errstate(all="ignore"):  # NaN/inf inputs: the module's path reports them
                a = self.numpy_forward(x)
                total = a.sum()
            if math.isfinite(total):  # else the module's own output and checks decide
                return a
        xt = torch.from_numpy(x).to(self._dtype)
        try:
            with torch.inference_mode():
                out = self.module(xt)
        except Exception as exc:  # noqa: BLE001 - the model is untrusted code
            raise _raised_error(self.card.path, self.module, xt, x, exc, "at run time") from exc
        return check_output(self.card.path, x, out)

    def predict(self, v: np.ndarray, s: np.ndarray, dv: np.ndarray) -> np.ndarray:
        """Acceleration [m/s^2] for speeds v [m/s], net gaps s [m], approach rates dv [m/s]."""
        return self.predict_rows(np.column_stack([v, s, dv]).astype(np.float64))

    def free_road_input(self) -> tuple[float, float]:
        """(s, dv) fed to the model when there is no leader."""
        return self.domain.s[1], 0.0


# --- metadata ----------------------------------------------------------------------------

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


def _check_metadata(path: Path, md: dict[str, Any], fmt: str = "torchscript") -> ModelCard:
    missing = [k for k in REQUIRED_KEYS if k not in md]
    if missing:
        raise ModelContractError(path, f"missing metadata keys in {METADATA_FILE}: {missing}")
    version = md["contract_version"]
    if type(version) is not int or version != CONTRACT_VERSION:  # True == 1, but not a version
        raise ModelContractError(path, f"contract version {version!r} is not the "
                                       f"supported version {CONTRACT_VERSION}")
    if not isinstance(md["inputs"], list) or md["inputs"] != list(INPUT_COLUMNS):
        raise ModelContractError(path, f"input order {md['inputs']} is not {list(INPUT_COLUMNS)}")
    if md["units"] != UNITS:
        raise ModelContractError(path, f"units {md['units']} are not {UNITS}")
    if md["gap_definition"] != GAP_DEFINITION:
        raise ModelContractError(path, f"gap definition must be '{GAP_DEFINITION}'")
    if md["dv_definition"] != DV_DEFINITION:
        raise ModelContractError(path, f"dv definition must be '{DV_DEFINITION}'")
    if md["dtype"] not in ("float32", "float64"):
        raise ModelContractError(path, f"dtype {md['dtype']!r} is not float32 or float64")
    if not isinstance(md["domain"], dict):
        raise ModelContractError(path, "domain needs [lo, hi] for each of "
                                       f"{INPUT_COLUMNS}, got {type(md['domain']).__name__}")
    try:
        domain = Domain.from_dict(md["domain"])
    except ValueError as exc:
        raise ModelContractError(path, str(exc)) from exc
    return ModelCard(name=str(md["name"]), domain=domain, dtype=md["dtype"], metadata=md,
                     path=str(path), format=fmt)


# --- archives (read without running anything) --------------------------------------------

_EXTRA_RE = re.compile(rf"^[^/]+/extra/{re.escape(METADATA_FILE)}$")
_CODE_RE = re.compile(r"^[^/]+/code/.*\.py$")


def _open_zip(path: Path) -> zipfile.ZipFile:
    if not path.is_file():
        raise ModelContractError(path, "model file not found")
    try:
        return zipfile.ZipFile(path)
    except (zipfile.BadZipFile, OSError) as exc:
        raise ModelContractError(path, "not a readable TorchScript file or torch.export "
                                       f"archive (not a zip archive: {exc})") from exc


def archive_format(names: list[str]) -> str | None:
    """'torchscript', 'export' or None from an archive's member names."""
    tops = {n.split("/", 2)[1] for n in names if n.count("/") >= 1}
    if "archive_format" in tops or "models" in tops:
        return "export"
    if "code" in tops or "constants.pkl" in tops:
        return "torchscript"
    return None


_PT2_CONFIG_RE = re.compile(r"^data/(weights|constants)/[^/]+_(weights|constants)_config\.json$")
_PT2_PICKLE_DIRS = ("data/sample_inputs/", "data/weights/", "data/constants/")


def _weights_only_loads(data: bytes) -> bool:
    """Whether ``data`` unpickles with torch's restricted (tensors-only) unpickler."""
    import io
    import warnings
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            torch.load(io.BytesIO(data), weights_only=True, map_location="cpu")
        return True
    except Exception:  # noqa: BLE001 - any refusal means: not plain tensors
        return False


def export_archive_risks(zf: zipfile.ZipFile) -> list[str]:
    """Members of a ``.pt2`` archive that ``torch.export.load`` would unpickle unrestricted.

    torch loads pickled weights/constants with ``weights_only=False``, opaque constants with
    ``pickle.loads``, and retries sample inputs unrestricted when the tensors-only load
    fails: each such pickle must load tensors-only, and Python-object constants are refused.
    Reads the archive only (runs no pickle)."""
    rel = {n.split("/", 1)[1]: n for n in zf.namelist() if "/" in n}
    risks: list[str] = []
    checked: set[str] = set()
    for r, full in rel.items():
        if not _PT2_CONFIG_RE.match(r):
            continue
        try:
            config = json.loads(zf.read(full)).get("config", {})
        except (ValueError, AttributeError) as exc:
            risks.append(f"{r} unreadable ({exc})")
            continue
        folder = r.rsplit("/", 1)[0] + "/"
        for fqn, meta in (config.items() if isinstance(config, dict) else []):
            name = str((meta or {}).get("path_name", "")) if isinstance(meta, dict) else ""
            if name.startswith(("custom_obj_", "opaque_obj_")):
                risks.append(f"constant {fqn} is a pickled object ({name})")
            elif isinstance(meta, dict) and meta.get("use_pickle"):
                member = rel.get(folder + name)
                checked.add(folder + name)
                if member is None or not _weights_only_loads(zf.read(member)):
                    risks.append(f"{folder + name} is a pickle of more than tensors")
    for r, full in rel.items():
        if r in checked or not r.startswith(_PT2_PICKLE_DIRS):
            continue
        if r.startswith("data/sample_inputs/") or r.endswith(".pt"):  # sample/legacy pickles
            if not _weights_only_loads(zf.read(full)):
                risks.append(f"{r} is a pickle of more than tensors")
    return risks


def _read_archive(path: Path) -> tuple[str, dict[str, Any], list[str]]:
    """(format, raw kidl.json, TorchScript code sources) from the zip; nothing is run."""
    with _open_zip(path) as zf:
        names = zf.namelist()
        fmt = archive_format(names)
        if fmt is None:
            raise ModelContractError(path, "not a readable TorchScript file or torch.export "
                                           "archive (no code/ or models/ inside)")
        meta = [zf.getinfo(n) for n in names if _EXTRA_RE.match(n)]
        if not meta:
            raise ModelContractError(path, f"missing metadata: no '{METADATA_FILE}' inside "
                                           "the file")
        if meta[0].file_size > MAX_METADATA_BYTES:
            raise ModelContractError(path, f"metadata '{METADATA_FILE}' is larger than "
                                           f"{MAX_METADATA_BYTES} bytes")
        try:
            raw = zf.read(meta[0]).decode("utf-8")
            code = [zf.read(n).decode("utf-8", "replace") for n in names if _CODE_RE.match(n)]
        except (zipfile.BadZipFile, OSError, UnicodeDecodeError, NotImplementedError) as exc:
            raise ModelContractError(path, f"unreadable archive member ({exc})") from exc
    try:
        md = json.loads(raw)
    except json.JSONDecodeError as exc:
        raise ModelContractError(path, f"metadata '{METADATA_FILE}' is not valid JSON ({exc})")
    if not isinstance(md, dict):
        raise ModelContractError(path, f"metadata '{METADATA_FILE}' must be a JSON object")
    return fmt, md, code


def read_card(path: str | Path) -> ModelCard:
    """The model card of a file, read from its archive without loading or running the model.

    Checks rules 1-3 (archive, metadata, conventions); raises :class:`ModelContractError`."""
    path = Path(path)
    fmt, md, _ = _read_archive(path)
    return _check_metadata(path, md, fmt)


# --- loading -----------------------------------------------------------------------------

def _refuse_ops(path: Path, refused: dict[str, str]) -> None:
    if refused:
        ops = ", ".join(f"{op} (in {where})" for op, where in sorted(refused.items()))
        raise ModelContractError(path, f"graph uses operators outside the tensor-op allowlist: "
                                       f"{ops}; a model file is code: pass trust_model=True "
                                       "(--trust-model) only for a file you trust")


def _load_torchscript(path: Path, code: list[str], trust_model: bool) -> Any:
    if not trust_model and model_graph.has_setstate(code):
        raise ModelContractError(path, "code defines __setstate__, which torch.jit.load would "
                                       "run; a model file is code: pass trust_model=True "
                                       "(--trust-model) only for a file you trust")
    try:
        module = torch.jit.load(str(path), map_location="cpu")
    except Exception as exc:  # torch raises RuntimeError or ValueError with long C++ traces
        raise ModelContractError(path, f"not a readable TorchScript file "
                                       f"({_first_line(exc)})") from exc
    if not trust_model:
        _refuse_ops(path, model_graph.refused_ops(model_graph.torchscript_ops(module)))
    module.eval()
    return module


def _load_export(path: Path, trust_model: bool) -> Any:
    if not trust_model:
        with _open_zip(path) as zf:
            risks = export_archive_risks(zf)
        if risks:
            raise ModelContractError(path, "torch.export.load would unpickle Python objects: "
                                           + "; ".join(risks[:3]) + "; a model file is code: "
                                           "pass trust_model=True (--trust-model) only for a "
                                           "file you trust")
    try:
        program = torch.export.load(str(path))
    except Exception as exc:  # noqa: BLE001 - deserialisation errors of many kinds
        raise ModelContractError(path, f"not a readable torch.export archive "
                                       f"({_first_line(exc)})") from exc
    if not trust_model:
        _refuse_ops(path, model_graph.refused_ops(model_graph.export_ops(program)))
    try:
        return program.module()
    except Exception as exc:  # noqa: BLE001
        raise ModelContractError(path, f"torch.export program has no callable module "
                                       f"({_first_line(exc)})") from exc


TWIN_CHECK_POINTS_PER_AXIS = 16
TWIN_CHECK_RANDOM_ROWS = 4096
"""The numpy forward must match the module on this grid over the domain and these random
rows in it (see :func:`_attach_numpy_forward`)."""


def probe_batch(domain: Domain) -> np.ndarray:
    """Points spread over the domain where every model must give a finite output."""
    return domain.grid(PROBE_POINTS_PER_AXIS)


def load_model(path: str | Path, trust_model: bool = False) -> CarFollowingModel:
    """Load a model file (``.pt`` TorchScript or ``.pt2`` torch.export, by its contents) and
    check every contract rule; raises :class:`ModelContractError`.

    ``trust_model`` skips the code checks (``__setstate__``, operator allowlist): only for
    files you trust, a model file is code."""
    path = Path(path)
    fmt, md, code = _read_archive(path)
    card = _check_metadata(path, md, fmt)
    module = (_load_torchscript(path, code, trust_model) if fmt == "torchscript"
              else _load_export(path, trust_model))
    model = CarFollowingModel(module, card)
    x = probe_batch(card.domain)
    xt = torch.from_numpy(x).to(getattr(torch, card.dtype))
    try:
        with torch.inference_mode():
            out = module(xt)
    except Exception as exc:  # noqa: BLE001
        raise _raised_error(str(path), module, xt, x, exc,
                            f"on the load probe [{len(x)}, 3]") from exc
    check_output(str(path), x, out, when="on the load probe")
    if fmt == "torchscript":
        _attach_numpy_forward(model)
    return model


def _attach_numpy_forward(model: CarFollowingModel) -> None:
    """Use :func:`kidl_sumo.model_numpy.numpy_twin` where the module allows (the check batch:
    a grid over the domain plus random rows in it)."""
    from .model_numpy import numpy_twin
    dom = model.domain
    rng = np.random.default_rng(0)
    lo, hi = dom.lower, dom.upper
    check = np.concatenate([dom.grid(TWIN_CHECK_POINTS_PER_AXIS),
                            lo + rng.random((TWIN_CHECK_RANDOM_ROWS, 3)) * (hi - lo)])
    try:
        reference = model.predict_rows(check)
    except ModelOutputError:
        return
    model.numpy_forward = numpy_twin(model.module, model.card.dtype, check, reference)


def read_metadata(path: str | Path) -> tuple[Any, dict[str, Any]]:
    """Load the module (code-checked) and its raw ``kidl.json`` (rules 1-2 and 4 only)."""
    path = Path(path)
    fmt, md, code = _read_archive(path)
    module = _load_torchscript(path, code, False) if fmt == "torchscript" \
        else _load_export(path, False)
    return module, md


# --- saving ------------------------------------------------------------------------------

def _export(module: torch.nn.Module, domain: Domain, dtype: str, path: Path) -> Any:
    if isinstance(module, torch.jit.ScriptModule):
        raise ModelContractError(path, "torch.export needs the nn.Module, not a TorchScript "
                                       "module; pass the unscripted module")
    example = torch.from_numpy(probe_batch(domain)).to(getattr(torch, dtype))
    try:
        return torch.export.export(module, (example,),
                                   dynamic_shapes=({0: torch.export.Dim.DYNAMIC},))
    except Exception as exc:  # noqa: BLE001 - export errors are many and long
        raise ModelContractError(path, f"torch.export failed ({_first_line(exc)})") from exc


def save_model(module: torch.nn.Module, path: str | Path, metadata: Mapping[str, Any] | None
               = None, *, name: str | None = None, domain: Domain | None = None,
               description: str = "", dtype: str | None = None, format: str | None = None,
               **extra: Any) -> Path:
    """Write ``module`` with its ``kidl.json``; re-load the file to check it, then rename.

    The format is ``format`` ('torchscript' or 'export'), else the suffix (``.pt2``: export,
    anything else: TorchScript, scripting ``module`` if needed). The card is ``metadata``
    (a whole card, e.g. from :func:`build_metadata`) or built from ``name``, ``domain`` and
    ``extra`` (teacher, prompt_hash, label_set_hash, style, training, parameters, stability).
    Raises :class:`ModelContractError` if the result breaks the contract."""
    path = Path(path)
    fmt = format or ("export" if path.suffix == FORMATS["export"] else "torchscript")
    if fmt not in FORMATS:
        raise ValueError(f"format {fmt!r} is not one of {sorted(FORMATS)}")
    module.eval()
    if dtype is None:
        dtype = (metadata or {}).get("dtype")
    if dtype is None:
        tensors = list(module.parameters()) + list(module.buffers())
        dtype = str(tensors[0].dtype).replace("torch.", "") if tensors else "float64"
    if metadata is not None:
        md = dict(metadata)
        md.setdefault("dtype", dtype)
    else:
        if name is None or domain is None:
            raise TypeError("save_model needs metadata, or name and domain")
        md = build_metadata(name=name, domain=domain, dtype=dtype, description=description,
                            **extra)
    text = dumps_strict(md, indent=1)
    card = _check_metadata(path, json.loads(text), fmt)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.{uuid.uuid4().hex[:8]}{path.suffix or '.pt'}")
    try:
        if fmt == "export":
            program = _export(module, card.domain, card.dtype, path)
            torch.export.save(program, str(tmp), extra_files={METADATA_FILE: text})
        else:
            scripted = module if isinstance(module, torch.jit.ScriptModule) \
                else torch.jit.script(module)
            torch.jit.save(scripted, str(tmp), _extra_files={METADATA_FILE: text})
        load_model(tmp)  # refuse to write a file that would be refused at load
        tmp.replace(path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path


__all__ = [
    "CONTRACT_VERSION", "METADATA_FILE", "INPUT_COLUMNS", "UNITS", "GAP_DEFINITION",
    "DV_DEFINITION", "FREE_ROAD_RULE", "REQUIRED_KEYS", "FORMATS", "Domain", "ModelCard",
    "CarFollowingModel", "ModelContractError", "ModelOutputError", "build_metadata",
    "save_model", "load_model", "read_card", "read_metadata", "probe_batch", "check_output",
    "stability_schema",
]
