"""The per-run scenario copy: KIDL share and vType shares written into the vTypeDistributions,
measurement outputs added, every other file named by absolute path (no simulator here)."""
from __future__ import annotations

from pathlib import Path
from typing import Iterable

from lxml import etree

from ..errors import UserInputError
from ..scenario import KIDL_MODEL_PARAM
from .grid import RunSpec, sumocfg_values

EDGEDATA_PERIOD = 10.0
"""Aggregation period [s] of the study-segment edgeData (the speed time series behind
``wave_amplification``)."""
FILE_TAGS = ("route-files", "additional-files")
"""``.sumocfg`` options whose files may hold vTypes (rewritten per run)."""


def _is_kidl(vtype: etree._Element) -> bool:
    return any(p.get("key") == KIDL_MODEL_PARAM for p in vtype.findall("param"))


def _members(dist: etree._Element) -> tuple[list[str], list[float], list[etree._Element]]:
    """(vType ids, probabilities, nested vType elements or []) of a vTypeDistribution, in
    either form (nested ``<vType probability=..>`` or ``vTypes=".." probabilities=".."``)."""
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


def _kidl_ids(trees: list[etree._ElementTree]) -> set[str]:
    return {vt.get("id") for t in trees for vt in t.getroot().iter("vType") if _is_kidl(vt)}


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


def set_kidl_share(trees: list[etree._ElementTree], share: float) -> int:
    """Rescale every mixed vTypeDistribution in ``trees`` to KIDL share ``share`` [0, 1].

    Handles nested ``<vType probability=..>`` members and the ``vTypes="a b"
    probabilities="p q"`` form. Returns how many distributions were changed.
    """
    kidl_ids = _kidl_ids(trees)
    changed = 0
    for t in trees:
        for dist in t.getroot().iter("vTypeDistribution"):
            ids, probs, members = _members(dist)
            is_k = [i in kidl_ids for i in ids]
            if not any(is_k) or all(is_k):
                continue
            _store(dist, members, _rescale(probs, is_k, share))
            changed += 1
    return changed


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


def kidl_share_of(route_files: Iterable[Path]) -> float | None:
    """The KIDL share of the first mixed vTypeDistribution in ``route_files`` (None: none)."""
    trees = [etree.parse(str(f)) for f in route_files]
    kidl_ids = _kidl_ids(trees)
    for t in trees:
        for dist in t.getroot().iter("vTypeDistribution"):
            ids, probs, _ = _members(dist)
            is_k = [i in kidl_ids for i in ids]
            if any(is_k) and not all(is_k):
                return sum(p for p, k in zip(probs, is_k) if k) / sum(probs)
    return None


def _measure_additional(spec: RunSpec, scen_dir: Path, root: etree._Element) -> None:
    """Add the study segment's periodic edgeData (written to ``../edgedata.xml``)."""
    measure_add = scen_dir / "measure.add.xml"
    measure_add.write_text(
        '<additional>\n    <edgeData id="sweep_measure" file="{}" begin="{:g}" '
        'period="{:g}" excludeEmpty="false" edges="{}"/>\n</additional>\n'.format(
            "../edgedata.xml", spec.warmup, EDGEDATA_PERIOD, " ".join(spec.measure_edges)))
    inp = root.find("input")
    if inp is None:
        inp = etree.SubElement(root, "input")
    add = inp.find("additional-files")
    if add is None:
        etree.SubElement(inp, "additional-files", value=measure_add.name)
    else:
        add.set("value", ",".join(filter(None, [add.get("value", ""), measure_add.name])))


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
    trees: dict[Path, etree._ElementTree] = {}
    for tag in FILE_TAGS:
        for v in sumocfg_values(root, tag):
            p = (src_dir / v).resolve()
            if not p.is_file():
                raise UserInputError(src, f"{tag} entry {v} not found (looked at {p})")
            try:
                trees[p] = etree.parse(str(p))
            except etree.XMLSyntaxError as exc:
                raise UserInputError(p, f"malformed XML ({exc})") from exc
    vtype_files = {p for p, t in trees.items() if t.getroot().find(".//vType") is not None}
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
    for tag in ("net-file", *FILE_TAGS):
        for el in root.iter(tag):
            vals = [(src_dir / v.strip()).resolve() for v in el.get("value", "").split(",")
                    if v.strip()]
            # rewritten files by name (they sit beside the copy, which moves with the run
            # folder), the others by absolute path
            el.set("value", ",".join(rewritten[p].name if p in rewritten else str(p)
                                     for p in vals))
    if spec.measure_edges:
        _measure_additional(spec, scen_dir, root)
    dst_cfg = scen_dir / src.name
    cfg.write(str(dst_cfg), xml_declaration=True, encoding="UTF-8")
    args = ["--tripinfo-output", str(run_dir / "tripinfo.xml"),
            "--scale", f"{spec.scale:g}", *spec.sumo_args]
    for k, v in spec.sumo_options:
        args += [f"--{k.lstrip('-')}", v]
    return dst_cfg, args
