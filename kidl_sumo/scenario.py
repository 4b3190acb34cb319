"""Scenario files: checking a .sumocfg before SUMO sees it, and resolving ``kidl.model`` refs."""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

from lxml import etree

from .errors import UserInputError

KIDL_MODEL_PARAM = "kidl.model"
"""vType ``<param>`` key that marks a type as KIDL-driven; its value names the model."""
KIDL_FAILSAFE_PARAM = "kidl.failsafe"
"""Optional vType ``<param>``: "none" (default) or "sumo-safe" for that type's vehicles."""
DEFAULT_MODEL_REF = "default"
"""Param value meaning the runtime's default model (models/kidl.pt, else models/idm.pt)."""


def models_dir() -> Path:
    """Folder of the shipped models: $KIDL_MODELS_DIR, else ``models/`` beside the package."""
    env = os.environ.get("KIDL_MODELS_DIR")
    return Path(env) if env else Path(__file__).resolve().parents[1] / "models"


def default_model_path() -> Path:
    """``models/kidl.pt`` when it has been trained, else the IDM reference ``models/idm.pt``."""
    d = models_dir()
    kidl = d / "kidl.pt"
    return kidl if kidl.is_file() else d / "idm.pt"


def _inside(path: Path, root: Path) -> bool:
    try:
        path.relative_to(root)
        return True
    except ValueError:
        return False


def resolve_model_ref(ref: str, base_dir: Path, where: str, *, trust_model: bool = False,
                      roots: Sequence[Path] = ()) -> Path:
    """Path of the model named by a vType param: 'default', a name in models/, or a path.

    Paths are relative to the .sumocfg's folder. A model file is code, and a scenario may come
    from anyone: the resolved file (symlinks followed) must lie inside ``base_dir``'s folder
    tree, the shipped models folder (:func:`models_dir`) or one of ``roots`` (folders the
    caller vouches for, e.g. a sweep's original scenario folder), unless ``trust_model``.
    Raises :class:`UserInputError` when the value is empty, the model missing or outside.
    """
    if not ref.strip():
        raise UserInputError(where, f"{KIDL_MODEL_PARAM}={ref!r} is empty: name a model file, "
                                    f"a model in {models_dir()}, or '{DEFAULT_MODEL_REF}' "
                                    "(or remove the param to leave the vType to SUMO)")
    ref = ref.strip()
    if ref == DEFAULT_MODEL_REF:
        path = default_model_path()
    else:
        candidates = [base_dir / ref, models_dir() / ref, models_dir() / f"{ref}.pt"]
        path = next((c for c in candidates if c.is_file()), candidates[0])
    if not path.is_file():
        raise UserInputError(where, f"{KIDL_MODEL_PARAM}={ref!r} names a missing model "
                                    f"(looked for {path} and in {models_dir()})")
    path = path.resolve()
    allowed = [Path(base_dir).resolve(), models_dir().resolve(),
               *(Path(r).resolve() for r in roots)]
    if not trust_model and not any(_inside(path, r) for r in allowed):
        raise UserInputError(where, f"{KIDL_MODEL_PARAM}={ref!r} resolves to {path}, outside "
                                    f"the scenario's folder {allowed[0]} and the shipped "
                                    f"models {allowed[1]}; a model file is code: copy it there "
                                    "or pass --trust-model")
    return path


def kidl_model_params(files: Sequence[Path]) -> dict[str, str]:
    """vType id -> raw ``kidl.model`` value, from route/additional files (lxml, no SUMO).

    Raises :class:`UserInputError` for an empty or blank value, which SUMO's own API cannot
    tell apart from a missing param (the vType would silently stay SUMO-driven)."""
    out: dict[str, str] = {}
    for f in files:
        try:
            for _, vtype in etree.iterparse(str(f), tag="vType", huge_tree=True):
                for prm in vtype.iter("param"):
                    if prm.get("key") != KIDL_MODEL_PARAM:
                        continue
                    value = prm.get("value", "")
                    if not value.strip():
                        raise UserInputError(f, f"vType {vtype.get('id')}: "
                                                f"{KIDL_MODEL_PARAM}={value!r} is empty: name "
                                                f"a model file, a model in models/, or "
                                                f"'{DEFAULT_MODEL_REF}' (or remove the param)")
                    out[str(vtype.get("id"))] = value
                vtype.clear(keep_tail=True)
        except etree.XMLSyntaxError as exc:
            raise UserInputError(f, f"malformed XML ({exc})") from exc
    return out


@dataclass
class ScenarioFiles:
    """The files a .sumocfg names, all checked to exist."""

    sumocfg: Path
    net_file: Path
    route_files: list[Path] = field(default_factory=list)
    additional_files: list[Path] = field(default_factory=list)
    end: float | None = None  # [s]
    kidl_models: dict[str, str] = field(default_factory=dict)  # vType id -> kidl.model value


def _values(root: etree._Element, tag: str) -> list[str]:
    out: list[str] = []
    for el in root.iter(tag):
        out += [v.strip() for v in el.get("value", "").split(",") if v.strip()]
    return out


def check_sumocfg(path: str | Path) -> ScenarioFiles:
    """Refuse a missing or malformed .sumocfg, one whose net/route files are missing, or one with
    an empty ``kidl.model`` param (see :func:`kidl_model_params`)."""
    path = Path(path)
    if not path.is_file():
        raise UserInputError(path, "scenario file not found")
    try:
        root = etree.parse(str(path)).getroot()
    except (etree.XMLSyntaxError, OSError) as exc:
        raise UserInputError(path, f"malformed .sumocfg (not valid XML: {exc})") from exc
    if root.tag not in ("configuration", "sumoConfiguration"):
        raise UserInputError(path, f"malformed .sumocfg: root element is <{root.tag}>, "
                                   "expected <configuration>")
    base = path.parent
    nets = _values(root, "net-file")
    if not nets:
        raise UserInputError(path, "malformed .sumocfg: no <net-file value=...> given")
    files = ScenarioFiles(sumocfg=path, net_file=base / nets[0])
    files.route_files = [base / r for r in _values(root, "route-files")]
    files.additional_files = [base / r for r in _values(root, "additional-files")]
    for f, what in ([(files.net_file, "net")] + [(r, "route") for r in files.route_files]
                    + [(a, "additional") for a in files.additional_files]):
        if not f.is_file():
            raise UserInputError(path, f"{what} file {f.name} not found (looked at {f})")
    files.kidl_models = kidl_model_params(files.route_files + files.additional_files)
    ends = _values(root, "end")
    if ends:
        try:
            files.end = float(ends[0])
        except ValueError:
            raise UserInputError(path, f"malformed .sumocfg: end {ends[0]!r} is not a number")
    return files
