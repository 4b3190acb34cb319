"""SUMO runs end to end through libsumo: IDM oracle, untouched vehicles, outputs, failsafes."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from conftest import read_json, write_constant_model, write_ring_scenario
from kidl_sumo.model import load_model
from kidl_sumo.outputs import read_fcd
from kidl_sumo.runner import FCD_COLUMNS, RunConfig, run_scenario

pytestmark = pytest.mark.sumo

SUMMARY_KEYS = {"scenario", "model", "seed", "steps", "sim_seconds", "wall_seconds",
                "vehicles_total", "vehicles_controlled", "collisions", "mean_speed",
                "speed_std", "min_gap", "clamped_inputs", "failsafe_interventions"}


def _idm_vtype_attrs(idm_model_path) -> str:
    """vType attributes carrying the IDM parameters written in the model card."""
    p = load_model(idm_model_path).card.metadata["parameters"]
    return f'accel="{p["a"]}" decel="{p["b"]}" tau="{p["T"]}" delta="{p["delta"]}"'


def test_idm_model_matches_sumo_builtin_idm(tmp_path, ring_edges, idm_model_path):
    """models/idm.pt driving half the ring gives SUMO's own IDM speeds to 1e-6 over 3000 steps."""
    params = load_model(idm_model_path).card.metadata["parameters"]
    assert params["s0"] == 2.0 and params["v0"] == 30.0  # the ring vType's minGap / maxSpeed
    attrs = _idm_vtype_attrs(idm_model_path)
    runs = {}
    for name, every in (("builtin", 0), ("mixed", 2)):
        cfg = write_ring_scenario(tmp_path / name, ring_edges, n=12, kidl_every=every,
                                  model_ref=str(idm_model_path), end=300.0, vtype_attrs=attrs)
        summary = run_scenario(RunConfig(sumocfg=cfg, out=tmp_path / f"out_{name}",
                                         plots=False))
        assert summary["steps"] == 3000 and summary["status"] == "completed"
        runs[name] = (summary, read_fcd(tmp_path / f"out_{name}"))
    assert runs["builtin"][0]["vehicles_controlled"] == 0
    assert runs["mixed"][0]["vehicles_controlled"] == 6
    assert {m["forward"] for m in runs["mixed"][0]["models"].values()} == {"torchscript"}
    a, b = runs["builtin"][1], runs["mixed"][1]
    merged = a.merge(b, on=["time", "id"], suffixes=("_sumo", "_kidl"))
    assert len(merged) == len(a) == 12 * 3000
    assert merged["speed_sumo"].max() > 5.0  # the vehicles really drive
    diff = (merged["speed_sumo"] - merged["speed_kidl"]).abs()
    assert diff.max() < 1e-6
    # SUMO-driven vehicles carry no raw model acceleration; KIDL ones do once commanded
    kidl_rows = b[(b["vtype"] == "kidl") & (b["time"] > 0.15)]
    assert kidl_rows["raw_accel"].notna().all()
    assert b[b["vtype"] == "sumo_idm"]["raw_accel"].isna().all()


def test_vehicles_without_param_are_untouched(tmp_path, ring_edges):
    """A constant-accel model drives KIDL vehicles only; SUMO's vehicles follow IDM safely."""
    model = write_constant_model(tmp_path / "s" / "const.pt", 0.3)
    cfg = write_ring_scenario(tmp_path / "s", ring_edges, n=6, kidl_every=3,
                              model_ref=str(model), end=20.0, depart_speed="0")
    run_scenario(RunConfig(sumocfg=cfg, out=tmp_path / "o", plots=False))
    fcd = read_fcd(tmp_path / "o")
    kidl = fcd[fcd["vtype"] == "kidl"].sort_values("time")
    # KIDL vehicles accelerate at exactly 0.3 m/s^2 (clip: vType accel 1.0) until the leader
    # interferes: inserted in step 0, commanded in steps 0.1 ... 5.0 (SUMO labels an FCD row
    # with the step that moved the vehicle there), 1.5 m/s at t = 5 s
    v5 = kidl[np.isclose(kidl["time"], 5.0)]["speed"].to_numpy()
    assert np.allclose(v5, 0.3 * 5.0, atol=1e-6)
    sumo_v = fcd[fcd["vtype"] == "sumo_idm"]
    assert not np.allclose(sumo_v[np.isclose(sumo_v["time"], 5.0)]["speed"], 0.3 * 5.0,
                           atol=1e-3)


def test_summary_and_fcd_columns(tmp_path, ring_edges, idm_model_path):
    cfg = write_ring_scenario(tmp_path / "s", ring_edges, n=22, kidl_every=1,
                              model_ref="idm", end=30.0)
    summary = run_scenario(RunConfig(sumocfg=cfg, out=tmp_path / "o", seed=7))
    on_disk = read_json(tmp_path / "o" / "summary.json")
    assert SUMMARY_KEYS <= set(on_disk)
    assert on_disk["seed"] == 7 and on_disk["vehicles_total"] == 22
    assert on_disk["collisions"] == 0 and on_disk["negative_speeds"] is False
    assert on_disk["min_gap"] > 0
    assert on_disk["backstop_actions"] == 0  # SUMO applied every command unchanged
    fcd = read_fcd(tmp_path / "o")
    assert tuple(fcd.columns[:len(FCD_COLUMNS)]) == FCD_COLUMNS
    assert (fcd["speed"] >= 0).all()
    assert (tmp_path / "o" / "time_space.png").stat().st_size > 10_000
    assert summary["model"].endswith("idm.pt")


def test_clamped_inputs_are_counted(tmp_path, ring_edges):
    """A model whose domain excludes v = 0 sees every standing vehicle clamped."""
    from kidl_sumo.model import Domain, save_model
    from conftest import ConstantAccel
    path = save_model(ConstantAccel(0.5), tmp_path / "s" / "narrow.pt", name="narrow",
                      domain=Domain(v=(1.0, 40.0)), dtype="float32")
    cfg = write_ring_scenario(tmp_path / "s", ring_edges, n=4, kidl_every=1,
                              model_ref=str(path), end=1.0)
    summary = run_scenario(RunConfig(sumocfg=cfg, out=None))
    # 4 vehicles x steps 2..10 with v < 1 m/s (speed reaches 0.5 m/s after 1 s)
    assert summary["clamped_inputs"] == 4 * 9


def test_failsafe_sumo_safe_prevents_collisions_and_counts(tmp_path, ring_edges):
    """A model that always accelerates crashes alone; with sumo-safe SUMO steps in, counted."""
    model = write_constant_model(tmp_path / "s" / "reckless.pt", 1.0)
    cfg = write_ring_scenario(tmp_path / "s", ring_edges, n=22, kidl_every=2,
                              model_ref=str(model), end=40.0)
    alone = run_scenario(RunConfig(sumocfg=cfg, out=None, failsafe="none"))
    safe = run_scenario(RunConfig(sumocfg=cfg, out=None, failsafe="sumo-safe"))
    assert alone["collisions"] > 0 and alone["failsafe_interventions"] == 0
    assert safe["collisions"] == 0 and safe["failsafe_interventions"] > 0
    assert safe["min_speed"] >= 0 and alone["min_speed"] >= 0


def _standing_queue(tmp_path, model, failsafe: str) -> dict:
    """A KIDL car at 25 m/s closing in on a standing car 250 m ahead (dv far above 5 m/s)."""
    from conftest import ROOT
    net = ROOT / "networks" / "straight_12km.net.xml"
    rou = tmp_path / f"q_{failsafe}.rou.xml"
    rou.write_text(
        '<routes><vType id="kidl" length="5" minGap="2" accel="2.6" decel="4.5" '
        'emergencyDecel="9" maxSpeed="40" speedDev="0">'
        f'<param key="kidl.model" value="{model}"/></vType>'
        '<vType id="stand" length="5" minGap="2" speedDev="0"/>'
        '<route id="r" edges="road"/>'
        '<vehicle id="a_stand" type="stand" route="r" depart="0" departPos="300" '
        'departSpeed="0"/>'
        '<vehicle id="b_kidl" type="kidl" route="r" depart="0" departPos="45" '
        'departSpeed="25" insertionChecks="none"/></routes>')
    cfg = tmp_path / f"q_{failsafe}.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{net}"/><route-files '
                   f'value="{rou.name}"/></input><time><end value="40"/></time>'
                   '</configuration>')
    return run_scenario(RunConfig(sumocfg=cfg, out=None, failsafe=failsafe,
                                  scripted={"a_stand": lambda t: 0.0},
                                  model_roots=(Path(model).parent,)))


def test_kinematic_failsafe_stops_before_a_standing_queue(tmp_path):
    """Out of its domain (dv clamped to 5 m/s) a paper-domain model brakes too late; the
    kinematic failsafe brakes where the closing rate leaves the domain, and only there.
    (tests/data/kidl_paper_domain.pt: the kidl.pt shipped before the wide-domain models.)"""
    from conftest import ROOT
    model = ROOT / "tests" / "data" / "kidl_paper_domain.pt"
    alone = _standing_queue(tmp_path, model, "none")
    safe = _standing_queue(tmp_path, model, "kinematic")
    assert alone["collisions"] == 1 and alone["clamped_inputs"] > 0
    assert safe["collisions"] == 0 and safe["min_gap"] > 0.5
    assert 0 < safe["failsafe_interventions"] < safe["controlled_vehicle_steps"]
