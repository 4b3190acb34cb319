"""Scenario files: checking a .sumocfg before SUMO sees it, and resolving ``kidl.model`` refs."""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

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


def resolve_model_ref(ref: str, base_dir: Path, where: str) -> Path:
    """Path of the model named by a vType param: 'default', a name in models/, or a path.

    Paths are relative to the .sumocfg's folder. Raises :class:`UserInputError` when missing.
    """
    ref = ref.strip()
    if ref == DEFAULT_MODEL_REF:
        path = default_model_path()
    else:
        candidates = [base_dir / ref, models_dir() / ref, models_dir() / f"{ref}.pt"]
        path = next((c for c in candidates if c.is_file()), candidates[0])
    if not path.is_file():
        raise UserInputError(where, f"{KIDL_MODEL_PARAM}={ref!r} names a missing model "
                                    f"(looked for {path} and in {models_dir()})")
    return path.resolve()


@dataclass
class ScenarioFiles:
    """The files a .sumocfg names, all checked to exist."""

    sumocfg: Path
    net_file: Path
    route_files: list[Path] = field(default_factory=list)
    additional_files: list[Path] = field(default_factory=list)
    end: float | None = None  # [s]


def _values(root: etree._Element, tag: str) -> list[str]:
    out: list[str] = []
    for el in root.iter(tag):
        out += [v.strip() for v in el.get("value", "").split(",") if v.strip()]
    return out


def check_sumocfg(path: str | Path) -> ScenarioFiles:
    """Refuse a missing or malformed .sumocfg, or one whose net/route files are missing."""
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
    ends = _values(root, "end")
    if ends:
        try:
            files.end = float(ends[0])
        except ValueError:
            raise UserInputError(path, f"malformed .sumocfg: end {ends[0]!r} is not a number")
    return files
