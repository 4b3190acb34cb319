"""Shipped scenarios: each loads and runs in plain SUMO (SUMO's own models) with no errors,
collisions or teleports; ring and platoon vehicles are evenly spaced; the freeway scenarios'
KIDL share is their vTypeDistribution's."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import sumolib
from lxml import etree

from kidl_sumo.sweep import kidl_share_of

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = sorted((ROOT / "scenarios").glob("*/*.sumocfg"))
SHIPPED = {"ring", "ring_mixed", "ring_profiles", "ring_1000", "platoon", "i80", "i80_profiles",
           "us101"}
RUN_SECONDS = {"i80": 120, "i80_profiles": 120, "us101": 120}
"""Simulated seconds per scenario in the plain-SUMO check (default: the scenario's end)."""


def test_every_scenario_is_shipped() -> None:
    assert {p.stem for p in SCENARIOS} >= SHIPPED


@pytest.mark.parametrize("cfg", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_runs_in_plain_sumo(cfg: Path, tmp_path: Path) -> None:
    stats = tmp_path / "stats.xml"
    cmd = [sumolib.checkBinary("sumo"), "-c", str(cfg), "--statistic-output", str(stats),
           "--no-step-log", "true", "--duration-log.disable", "true"]
    if cfg.stem in RUN_SECONDS:
        cmd += ["--end", str(RUN_SECONDS[cfg.stem])]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "Error" not in proc.stderr, proc.stderr
    root = etree.parse(str(stats)).getroot()
    assert int(root.find("teleports").get("total")) == 0
    assert int(root.find("safety").get("collisions")) == 0
    assert int(root.find("vehicles").get("inserted")) > 0


def _departures(rou: Path) -> list[etree._Element]:
    return list(etree.parse(str(rou)).getroot().iter("vehicle"))


@pytest.mark.parametrize("name,n", [("ring", 22), ("ring_mixed", 22), ("ring_profiles", 22),
                                    ("ring_1000", 96)])
def test_ring_vehicles_evenly_spaced_and_looping(name: str, n: int) -> None:
    rou = ROOT / "scenarios" / "ring" / f"{name}.rou.xml"
    root = etree.parse(str(rou)).getroot()
    route = root.find("route")
    assert int(route.get("repeat")) >= 1000
    edges = route.get("edges").split()
    net_name = "ring_1000" if name == "ring_1000" else "ring_230"
    net = sumolib.net.readNet(str(ROOT / "networks" / f"{net_name}.net.xml"), withInternal=True)
    # position along the loop of every vehicle
    offsets, acc = {}, 0.0
    for a, b in zip(edges, edges[1:] + edges[:1]):
        offsets[a] = acc
        e = net.getEdge(a)
        via = e.getConnections(net.getEdge(b))[0].getViaLaneID()
        acc += e.getLength() + (net.getLane(via).getLength() if via else 0.0)
    vehs = _departures(rou)
    assert len(vehs) == n
    x = sorted(offsets[edges[int(v.get("departEdge"))]] + float(v.get("departPos"))
               for v in vehs)
    gaps = [b - a for a, b in zip(x, x[1:] + [x[0] + acc])]
    assert max(gaps) - min(gaps) < 0.25
    assert all(v.get("departSpeed") == "0" for v in vehs)


def test_platoon_at_equilibrium_spacing() -> None:
    vehs = _departures(ROOT / "scenarios" / "platoon" / "platoon.rou.xml")
    assert len(vehs) == 100
    pos = [float(v.get("departPos")) for v in vehs]
    spacing = [a - b for a, b in zip(pos, pos[1:])]
    assert max(spacing) - min(spacing) < 1e-2
    # models/idm.pt equilibrium at 20 m/s: (s0 + v T) / sqrt(1 - (v/v0)^4), plus 5 m length
    s_e = (2.0 + 20.0 * 1.5) / (1.0 - (20.0 / 30.0) ** 4) ** 0.5
    assert spacing[0] == pytest.approx(s_e + 5.0, abs=1e-2)
    assert {v.get("departSpeed") for v in vehs} == {"20"}


@pytest.mark.parametrize("name", ["i80", "us101"])
def test_freeway_kidl_share_is_the_distribution(name: str) -> None:
    rou = ROOT / "scenarios" / name / f"{name}.rou.xml"
    assert kidl_share_of([rou]) == pytest.approx(0.25)


def test_ring_mixed_has_kidl_and_sumo_idm() -> None:
    rou = ROOT / "scenarios" / "ring" / "ring_mixed.rou.xml"
    assert kidl_share_of([rou]) == pytest.approx(0.5)
    types = {vt.get("id"): vt for vt in etree.parse(str(rou)).getroot().iter("vType")}
    assert types["idm"].get("carFollowModel") == "IDM"


_RUNTIME_CHECK = """
import json, sys
from pathlib import Path
from kidl_sumo.runner import RunConfig, run_scenario
s = run_scenario(RunConfig(Path(sys.argv[1]), None, end=float(sys.argv[2]), write_fcd=False,
                           plots=False, failsafe=sys.argv[3]))
print(json.dumps({k: s[k] for k in ("status", "collisions", "teleports", "vehicles_controlled",
                                    "min_speed", "clamped_inputs", "controlled_vehicle_steps",
                                    "models")}))
"""


def _run_runtime(name: str, end: float, failsafe: str) -> dict:
    cfg = ROOT / "scenarios" / f"{name}.sumocfg"
    proc = subprocess.run([sys.executable, "-c", _RUNTIME_CHECK, str(cfg), str(end), failsafe],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return json.loads(proc.stdout.strip().splitlines()[-1])


@pytest.mark.sumo
@pytest.mark.parametrize("name", ["i80/i80", "us101/us101"])
def test_freeway_runs_with_the_runtime_sumo_safe(name: str) -> None:
    """The freeway scenarios run through the KIDL runtime (default model) with the sumo-safe
    failsafe: no collisions, no teleports, KIDL vehicles controlled."""
    s = _run_runtime(name, 40.0, "sumo-safe")
    assert s["status"] == "completed" and s["collisions"] == 0 and s["teleports"] == 0
    assert s["vehicles_controlled"] > 0 and s["min_speed"] >= 0


@pytest.mark.sumo
@pytest.mark.parametrize("name", ["i80/i80", "us101/us101"])
def test_freeway_runs_without_a_failsafe(name: str) -> None:
    """The shipped freeway scenarios as shipped (failsafe none, the whole-domain model alone,
    the lane ends and weaves of US-101 included): no collisions, no teleports, and the
    model's inputs stay in its domain (clamped in under 0.1 % of vehicle-steps)."""
    s = _run_runtime(name, 40.0, "none")
    assert s["status"] == "completed" and s["collisions"] == 0 and s["teleports"] == 0
    assert s["vehicles_controlled"] > 0 and s["min_speed"] >= 0
    assert s["clamped_inputs"] <= 0.001 * s["controlled_vehicle_steps"]
    # the shipped tanh student runs its checked numpy twin; the summary says so
    assert {m["forward"] for m in s["models"].values()} == {"numpy"}
