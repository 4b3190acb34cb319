"""Issue 9 on the traffic scenarios (signalised grid, motorway with ramps, lane drop, zipper):
the audit counts known violations of SUMO-driven vehicles, and KIDL vehicles (all cars, and a
50 % share, failsafe none) break no rule more often than SUMO's own models on the same small
scenario: 0 red-light passes, collisions / yield violations / teleports no more than SUMO's,
no vehicle-step above 1.05 x its allowed speed, arrivals at least 95 % of SUMO's."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import sumolib

ROOT = Path(__file__).resolve().parents[1]
GRID_NET = ROOT / "networks" / "grid.net.xml"
SMALL = {"grid": ROOT / "scenarios" / "grid" / "grid_small.sumocfg",
         "motorway": ROOT / "scenarios" / "motorway" / "motorway_small.sumocfg"}
MIX = {"grid": ROOT / "scenarios" / "grid" / "grid_small_mix.sumocfg",
       "motorway": ROOT / "scenarios" / "motorway" / "motorway_small_mix.sumocfg"}

pytestmark = pytest.mark.sumo

# ------------------------------------------------------------------ the audit itself ---------

def test_totals_add_groups_and_weight_the_mean_speed() -> None:
    from kidl_sumo.audit import Counts, totals
    a, b = Counts(collisions=2, vehicle_steps=100, speed_sum=1000.0), Counts(
        collisions=1, vehicle_steps=300, speed_sum=600.0, max_speed_ratio=1.2)
    a.teleports.jam, b.teleports.jam, b.teleports.total = 1, 2, 2
    d = {"kidl": {**a.as_dict(), "backstop_interventions": 5},
         "sumo": {**b.as_dict(), "backstop_interventions": None}}
    t = totals(d)
    assert t["collisions"] == 3 and t["vehicle_steps"] == 400
    assert t["mean_speed"] == pytest.approx(1600.0 / 400)
    assert t["teleports"]["jam"] == 3 and t["max_speed_ratio"] == pytest.approx(1.2)
    assert t["backstop_interventions"] == 5


_FORCED = """
import json, sys
from kidl_sumo.sumo import SumoSession
from kidl_sumo.audit import Audit
cfg, forced, speed, end = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
sim = SumoSession(cfg, seed=1)
audit = Audit(sim, set())
seen = set()
while sim.time < end and (sim.time < 1 or sim.expects_more()):
    for vid in sim.conn.vehicle.getIDList():
        if vid == forced and vid not in seen:
            seen.add(vid)
            sim.conn.vehicle.setSpeedMode(vid, 0)   # no safe speed, no red light, no right of way
            sim.conn.vehicle.setLaneChangeMode(vid, 0)  # no lane changes either
            sim.conn.vehicle.setSpeed(vid, speed)
    sim.step()
    audit.after_step()
print(json.dumps({**audit.as_dict()["sumo"], "info": audit.info()}))
sim.close()
"""


def _write_case(tmp: Path, vehicles: list[str], end: float, net: Path = GRID_NET) -> Path:
    rou = tmp / "case.rou.xml"
    rou.write_text("<routes>\n"
                   '    <vType id="t" vClass="passenger" speedFactor="1" speedDev="0" '
                   'sigma="0"/>\n' + "\n".join(vehicles) + "\n</routes>\n")
    cfg = tmp / "case.sumocfg"
    cfg.write_text(f"""<configuration>
    <input><net-file value="{net}"/><route-files value="{rou}"/></input>
    <time><begin value="0"/><end value="{end:g}"/><step-length value="0.1"/></time>
    <processing><step-method.ballistic value="true"/><collision.action value="warn"/>
        <collision.check-junctions value="true"/></processing>
    <report><no-step-log value="true"/><no-warnings value="true"/></report>
</configuration>
""")
    return cfg


def _run_forced(cfg: Path, forced: str, speed: float, end: float) -> dict:
    proc = subprocess.run([sys.executable, "-c", _FORCED, str(cfg), forced, str(speed),
                           str(end)], capture_output=True, text=True, timeout=120,
                          cwd=ROOT, env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"})
    assert proc.returncode == 0, proc.stderr[-2000:]
    return json.loads(proc.stdout.strip().splitlines()[-1])


def _red_approach() -> tuple[str, str]:
    """An edge into signal B1 and its straight continuation whose link is red in the first
    phase of B1's program (42 s), from the network itself."""
    net = sumolib.net.readNet(str(GRID_NET), withPrograms=True)
    tls = net.getTLS("B1")
    state = next(iter(tls.getPrograms().values())).getPhases()[0].state
    for edge in net.getNode("B1").getIncoming():
        for conn in edge.getOutgoing().values():
            for c in conn:
                if c.getDirection() == "s" and state[c.getTLLinkIndex()] == "r":
                    return edge.getID(), c.getTo().getID()
    raise AssertionError("no red straight approach at B1")


@pytest.fixture(scope="module")
def red_case(tmp_path_factory) -> Path:
    frm, to = _red_approach()
    veh = (f'    <vehicle id="red" type="t" depart="0" departSpeed="13" departPos="0">'
           f'<route edges="{frm} {to}"/></vehicle>')
    return _write_case(tmp_path_factory.mktemp("red"), [veh], 120)


def test_audit_counts_a_car_forced_through_a_red_light(red_case: Path) -> None:
    forced = _run_forced(red_case, "red", 13.0, 60)
    assert forced["red_light_passes"] == 1
    assert forced["arrivals"] == 1


def test_audit_counts_no_red_light_pass_of_a_car_that_waits(red_case: Path) -> None:
    normal = _run_forced(red_case, "nobody", 0.0, 120)
    assert normal["red_light_passes"] == 0
    assert normal["junction_entries"] == 1 and normal["arrivals"] == 1


@pytest.fixture(scope="module")
def yield_case(tmp_path_factory) -> Path:
    """At priority junction A2 (east-west has priority): a car on the minor street (A1A2,
    straight on to A2A3) 50 m from the junction and a car on the major street (left2A2 -> A2B2)
    70 m from it, both at 13 m/s: the minor car must wait."""
    net = sumolib.net.readNet(str(GRID_NET))
    minor_len = net.getEdge("A1A2").getLength()
    major_len = net.getEdge("left2A2").getLength()
    vehs = [f'    <vehicle id="minor" type="t" depart="0" departSpeed="13" '
            f'departPos="{minor_len - 50:.1f}"><route edges="A1A2 A2A3"/></vehicle>',
            f'    <vehicle id="major" type="t" depart="0" departSpeed="13" '
            f'departPos="{major_len - 70:.1f}"><route edges="left2A2 A2B2"/></vehicle>']
    return _write_case(tmp_path_factory.mktemp("yield"), vehs, 60)


def test_audit_counts_a_car_forced_into_a_closed_minor_link(yield_case: Path) -> None:
    forced = _run_forced(yield_case, "minor", 13.0, 30)
    assert forced["yield_violations"] == 1
    assert forced["yield_violations_by_state"] == {"m": 1}


def test_audit_counts_no_yield_violation_of_a_car_that_gives_way(yield_case: Path) -> None:
    normal = _run_forced(yield_case, "nobody", 0.0, 60)
    assert normal["yield_violations"] == 0 and normal["collisions"] == 0
    assert normal["junction_entries"] == 1  # the minor car's entry (the major link is 'M')
    assert normal["arrivals"] == 2


def test_audit_counts_speeding_vehicle_steps(red_case: Path, tmp_path: Path) -> None:
    """A car held at 16 m/s on 13.89 m/s streets (1.15 x) speeds every step it drives; one
    at 14.2 m/s (1.02 x) never counts."""
    fast = _run_forced(red_case, "red", 16.0, 20)
    assert fast["speeding_vehicle_steps"] > 0.8 * fast["vehicle_steps"]
    assert fast["max_speed_ratio"] == pytest.approx(16.0 / 13.89, abs=0.01)
    slow = _run_forced(red_case, "red", 14.2, 20)
    assert slow["speeding_vehicle_steps"] == 0 and slow["vehicle_steps"] > 100


def test_audit_counts_lane_end_emergency_stops(tmp_path: Path) -> None:
    """A car held at 20 m/s on the motorway's acceleration lane with lane changes off is
    stopped by SUMO at the lane's end every step: each is a lane-end emergency stop, and the
    audit's count is SUMO's own."""
    veh = ('    <vehicle id="stuck" type="t" depart="0" departSpeed="20" departLane="0">'
           '<route edges="ramp_on mw_acc mw_b mw_c"/></vehicle>')
    cfg = _write_case(tmp_path, [veh], 60, ROOT / "networks" / "motorway.net.xml")
    forced = _run_forced(cfg, "stuck", 20.0, 40)
    assert forced["lane_end_emergency_stops"] > 20  # one per step once it stands there
    assert forced["lane_end_emergency_stops"] == forced["emergency_stops"]
    assert forced["emergency_stops"] == forced["info"]["sumo_statistics"]["safety.emergencyStops"]
    assert forced["arrivals"] == 0


# ------------------------------------------------------------------ KIDL against SUMO -------

_RUN = """
import json, sys
from kidl_sumo.sumo import SumoSession
from kidl_sumo.plugin import attach
from kidl_sumo.audit import Audit
cfg, which = sys.argv[1], sys.argv[2]
sim = SumoSession(cfg, seed=42)
vtypes = None if which == "default" else [which]
plugin = attach(sim.conn, kidl_vtypes=vtypes, failsafe="none", listener=False)
audit = Audit.for_plugin(sim, plugin)
while sim.expects_more() and sim.time < sim.end_time() - 1e-9:
    plugin.step()
    sim.step()
    audit.after_step()
out = audit.as_dict()
plugin.detach()
sim.close()
print(json.dumps(out))
"""


def _audited(cfg: Path, which: str) -> dict:
    proc = subprocess.run([sys.executable, "-c", _RUN, str(cfg), which], capture_output=True,
                          text=True, timeout=600, cwd=ROOT,
                          env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"})
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def runs() -> dict:
    """name -> {"sumo": audit, "kidl": audit of all cars KIDL, "mix": audit at 50 %}, lazily."""
    cache: dict[tuple[str, str], dict] = {}

    def get(name: str, variant: str) -> dict:
        key = (name, variant)
        if key not in cache:
            if variant == "sumo":
                cache[key] = _audited(SMALL[name], "none")
            elif variant == "kidl":
                cache[key] = _audited(SMALL[name], "passenger")
            else:
                cache[key] = _audited(MIX[name], "default")
        return cache[key]
    return get


def _total(audit: dict, key: str) -> int:
    return sum((g[key]["total"] if isinstance(g[key], dict) else g[key])
               for g in audit.values())


SCENARIOS = ("grid", "motorway")
VARIANTS = ("kidl", "mix")


@pytest.mark.parametrize("variant", VARIANTS)
@pytest.mark.parametrize("name", SCENARIOS)
def test_kidl_vehicles_are_counted_as_kidl(runs, name: str, variant: str) -> None:
    a = runs(name, variant)
    share = a["kidl"]["vehicle_steps"] / (a["kidl"]["vehicle_steps"] + a["sumo"]["vehicle_steps"])
    assert share == pytest.approx(1.0 if variant == "kidl" else 0.5, abs=0.2)
    assert runs(name, "sumo")["kidl"]["vehicle_steps"] == 0


@pytest.mark.parametrize("variant", VARIANTS)
@pytest.mark.parametrize("name", SCENARIOS)
def test_no_red_light_passes(runs, name: str, variant: str) -> None:
    assert _total(runs(name, variant), "red_light_passes") == 0


@pytest.mark.parametrize("variant", VARIANTS)
@pytest.mark.parametrize("name", SCENARIOS)
def test_collisions_no_more_than_sumo(runs, name: str, variant: str) -> None:
    assert _total(runs(name, variant), "collisions") <= _total(runs(name, "sumo"), "collisions")


@pytest.mark.parametrize("variant", VARIANTS)
@pytest.mark.parametrize("name", SCENARIOS)
def test_yield_violations_no_more_than_sumo(runs, name: str, variant: str) -> None:
    assert (_total(runs(name, variant), "yield_violations")
            <= _total(runs(name, "sumo"), "yield_violations"))


@pytest.mark.parametrize("variant", VARIANTS)
@pytest.mark.parametrize("name", SCENARIOS)
def test_teleports_no_more_than_sumo(runs, name: str, variant: str) -> None:
    assert _total(runs(name, variant), "teleports") <= _total(runs(name, "sumo"), "teleports")


@pytest.mark.parametrize("variant", VARIANTS)
@pytest.mark.parametrize("name", SCENARIOS)
def test_no_vehicle_step_above_allowed_speed(runs, name: str, variant: str) -> None:
    a = runs(name, variant)
    assert a["kidl"]["speeding_vehicle_steps"] == 0, a["kidl"]["max_speed_ratio"]
    assert _total(a, "speeding_vehicle_steps") == 0


@pytest.mark.parametrize("variant", VARIANTS)
@pytest.mark.parametrize("name", SCENARIOS)
def test_arrivals_at_least_95_percent_of_sumo(runs, name: str, variant: str) -> None:
    assert _total(runs(name, variant), "arrivals") >= 0.95 * _total(runs(name, "sumo"),
                                                                     "arrivals")


@pytest.mark.parametrize("name", SCENARIOS)
def test_sumo_alone_is_sane(runs, name: str) -> None:
    """The small scenarios themselves: SUMO's own cars arrive, do not collide or teleport."""
    a = runs(name, "sumo")
    assert _total(a, "arrivals") >= 20
    assert _total(a, "collisions") == 0 and _total(a, "teleports") == 0
    assert _total(a, "red_light_passes") == 0


# ------------------------------------------------------------------ kidl-sumo compare --------

def _cli(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "kidl_sumo.cli", *args], capture_output=True,
                          text=True, timeout=600, cwd=cwd,
                          env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"})


def test_compare_runs_sumo_and_kidl_side_by_side(tmp_path: Path) -> None:
    proc = _cli("compare", str(SMALL["motorway"]), "--kidl-vtypes", "passenger", "--also",
                str(MIX["motorway"]), "--end", "20", "--out", str(tmp_path))
    assert proc.returncode == 0, proc.stderr[-2000:]
    table = proc.stdout.strip().splitlines()
    assert table[0] == "| figure | SUMO | KIDL-passenger | motorway_small_mix |"
    assert any(row.startswith("| red-light passes |") for row in table)
    assert "[3/3]" in proc.stderr  # progress on stderr
    res = json.loads((tmp_path / "compare.json").read_text())
    share = [r["figures"]["kidl_share"] for r in res["runs"]]
    assert share[0] == 0.0 and share[1] == 1.0 and 0.0 < share[2] < 1.0
    inserted = [r["figures"]["vehicles_total"] for r in res["runs"]]
    assert inserted[0] == inserted[1] > 0
    assert (tmp_path / "compare.png").stat().st_size > 10_000
    for r in res["runs"]:
        assert (Path(r["run_dir"]) / "summary.json").is_file()


def test_compare_refuses_a_missing_scenario(tmp_path: Path) -> None:
    proc = _cli("compare", str(tmp_path / "nope.sumocfg"), "--out", str(tmp_path / "o"))
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("kidl-sumo") and "nope.sumocfg" in lines[0]
