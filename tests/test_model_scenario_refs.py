"""Scenario model refs are confined and never empty; malformed optional metadata is shown,
not a crash; a bool is not a contract version; JSON the project writes is strict.

Each test fails on commit 1bed3f3.
"""
from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from conftest import ROOT, ConstantAccel, write_constant_model
from kidl_sumo.errors import UserInputError
from kidl_sumo.files import dumps_strict, write_json_atomic
from kidl_sumo.model import (Domain, ModelContractError, build_metadata, load_model,
                             read_card)
from kidl_sumo.scenario import check_sumocfg, models_dir, resolve_model_ref


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "kidl_sumo.cli", *args], capture_output=True,
                          text=True, timeout=120, cwd=ROOT)


# --- confinement ---------------------------------------------------------------------------

def test_model_ref_inside_the_scenario_tree_or_models_is_accepted(tmp_path):
    scen = tmp_path / "scen"
    model = write_constant_model(scen / "sub" / "m.pt", 0.1)
    assert resolve_model_ref("sub/m.pt", scen, "w") == model.resolve()
    assert resolve_model_ref(str(model), scen, "w") == model.resolve()
    assert resolve_model_ref("idm", scen, "w") == (models_dir() / "idm.pt").resolve()
    assert resolve_model_ref("default", scen, "w").parent == models_dir().resolve()


def test_model_ref_outside_is_refused_unless_trusted(tmp_path):
    scen = tmp_path / "scen"
    scen.mkdir()
    outside = write_constant_model(tmp_path / "elsewhere" / "m.pt", 0.1)
    for ref in (str(outside), "../elsewhere/m.pt"):
        with pytest.raises(UserInputError, match="outside the scenario's folder"):
            resolve_model_ref(ref, scen, "r.rou.xml (vType kidl)")
        assert resolve_model_ref(ref, scen, "w", trust_model=True) == outside.resolve()
    assert resolve_model_ref(str(outside), scen, "w", roots=[outside.parent]) == \
        outside.resolve()


def test_symlink_out_of_the_tree_is_refused(tmp_path):
    scen = tmp_path / "scen"
    scen.mkdir()
    outside = write_constant_model(tmp_path / "elsewhere" / "m.pt", 0.1)
    os.symlink(outside, scen / "link.pt")
    with pytest.raises(UserInputError, match="outside"):
        resolve_model_ref("link.pt", scen, "w")


@pytest.mark.parametrize("value", ["", "   "])
def test_empty_model_ref_is_refused(tmp_path, value):
    with pytest.raises(UserInputError, match="is empty"):
        resolve_model_ref(value, tmp_path, "w")


@pytest.mark.parametrize("value", ["", "  "])
def test_sumocfg_with_an_empty_kidl_model_param_is_refused(tmp_path, value):
    net = ROOT / "networks" / "ring_230.net.xml"
    (tmp_path / "r.rou.xml").write_text(
        '<routes><vTypeDistribution id="mix"><vType id="sumo" probability="0.5"/>'
        f'<vType id="k" probability="0.5"><param key="kidl.model" value="{value}"/></vType>'
        '</vTypeDistribution></routes>')
    cfg = tmp_path / "s.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{net}"/>'
                   '<route-files value="r.rou.xml"/></input></configuration>')
    with pytest.raises(UserInputError, match="vType k: kidl.model=.* is empty"):
        check_sumocfg(cfg)
    (tmp_path / "r.rou.xml").write_text(
        '<routes><vType id="k"><param key="kidl.model" value="idm"/></vType></routes>')
    assert check_sumocfg(cfg).kidl_models == {"k": "idm"}


@pytest.mark.sumo
def test_cli_run_empty_kidl_model_is_one_line(tmp_path, ring_edges):
    from conftest import write_ring_scenario
    cfg = write_ring_scenario(tmp_path / "s", ring_edges, n=2, kidl_every=1, model_ref="",
                              end=1.0)
    proc = _cli("run", str(cfg), "--out", str(tmp_path / "o"), "--no-progress")
    assert proc.returncode == 2 and "Traceback" not in proc.stderr, proc.stderr
    assert "is empty" in proc.stderr and len(proc.stderr.strip().splitlines()) == 1


# --- metadata -------------------------------------------------------------------------------

def _save_md(path: Path, md: dict) -> Path:
    torch.jit.save(torch.jit.script(ConstantAccel(0.1)), str(path),
                   _extra_files={"kidl.json": json.dumps(md)})
    return path


def test_contract_version_true_is_refused(tmp_path):
    md = build_metadata(name="b", domain=Domain())
    md["contract_version"] = True
    path = _save_md(tmp_path / "b.pt", md)
    with pytest.raises(ModelContractError, match="contract version True"):
        load_model(path)
    with pytest.raises(ModelContractError, match="contract version True"):
        read_card(path)


@pytest.mark.parametrize("extra, shown", [
    ({"stability": {"min_string_margin": 0.1,
                    "equilibria": [{"v": 1.0, "string_margin": 0.2}]}},
     "equilibria malformed"),
    ({"parameters": [1, 2, 3]}, "parameters:    (malformed: expected an object, got list)"),
    ({"training": "fast"}, "training:      (malformed: expected an object, got str)"),
    ({"stability": [0.1]}, "stability:     (malformed: expected an object, got list)"),
    ({"stability": {"equilibria": {"v": 1}}}, "equilibria:    (malformed: expected a list"),
])
def test_inspect_shows_malformed_optional_metadata(tmp_path, extra, shown):
    md = build_metadata(name="odd", domain=Domain(), **extra)
    path = _save_md(tmp_path / "odd.pt", md)
    proc = _cli("inspect", str(path))
    assert proc.returncode == 0, proc.stderr
    assert "model:         odd" in proc.stdout and shown in proc.stdout, proc.stdout


# --- strict JSON --------------------------------------------------------------------------

def _strict_load(text: str):
    def refuse(c: str):
        raise ValueError(f"non-standard JSON constant {c}")
    return json.loads(text, parse_constant=refuse)


def test_json_writer_turns_nan_and_inf_into_null(tmp_path):
    data = {"a": float("nan"), "b": [1.0, float("inf"), -math.inf], "c": np.float32("nan"),
            "d": np.array([1.5, np.nan]), "e": {"f": np.int64(3)}, "p": tmp_path}
    write_json_atomic(tmp_path / "x.json", data)
    back = _strict_load((tmp_path / "x.json").read_text())
    assert back == {"a": None, "b": [1.0, None, None], "c": None, "d": [1.5, None],
                    "e": {"f": 3}, "p": str(tmp_path)}
    assert _strict_load(dumps_strict({"x": float("nan")})) == {"x": None}
    assert [p.name for p in tmp_path.iterdir()] == ["x.json"]  # no temporary left behind


def test_model_card_with_nan_is_written_strict(tmp_path):
    from kidl_sumo.model import save_model
    import zipfile
    path = save_model(ConstantAccel(0.1), tmp_path / "n.pt", name="n", domain=Domain(),
                      stability={"min_string_margin": float("nan")})
    with zipfile.ZipFile(path) as zf:
        raw = zf.read(next(n for n in zf.namelist() if n.endswith("extra/kidl.json")))
    assert _strict_load(raw.decode())["stability"]["min_string_margin"] is None
