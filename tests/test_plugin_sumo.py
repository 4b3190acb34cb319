"""The plugin in real SUMO: signals, right of way, lane drops, speed limits, both backends,
detach. Tiny networks built with netconvert from plain XML in tmp folders."""
from __future__ import annotations

import subprocess
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from conftest import ROOT, write_constant_model
import kidl_sumo
from kidl_sumo.sumo import SPEED_MODE_BACKSTOP, SPEED_MODE_SUMO_DEFAULT, _import_libsumo

pytestmark = pytest.mark.sumo

KIDL = ROOT / "models" / "kidl.pt"
SUMO_ARGS = ["--step-length", "0.1", "--step-method.ballistic", "true",
             "--collision.check-junctions", "true", "--collision.action", "warn",
             "--collision.mingap-factor", "0", "--no-step-log", "true",
             "--duration-log.disable", "true", "--no-warnings", "true"]


def _net(folder: Path, nodes: str, edges: str, connections: str = "", name: str = "net"
         ) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"{name}.nod.xml").write_text(f"<nodes>{nodes}</nodes>")
    (folder / f"{name}.edg.xml").write_text(f"<edges>{edges}</edges>")
    cmd = ["netconvert", "-n", f"{name}.nod.xml", "-e", f"{name}.edg.xml",
           "-o", f"{name}.net.xml", "--no-turnarounds", "true", "--no-warnings", "true"]
    if connections:
        (folder / f"{name}.con.xml").write_text(f"<connections>{connections}</connections>")
        cmd += ["-x", f"{name}.con.xml"]
    subprocess.run(cmd, cwd=folder, check=True, capture_output=True)
    return folder / f"{name}.net.xml"


def _cfg(folder: Path, net: Path, routes: str, end: float) -> Path:
    (folder / "r.rou.xml").write_text(f"<routes>{routes}</routes>")
    cfg = folder / "s.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{net}"/>'
                   f'<route-files value="r.rou.xml"/></input><time><end value="{end:g}"/>'
                   f'</time></configuration>')
    return cfg


KIDL_TYPE = (f'<vType id="kidl" length="5" minGap="2" accel="2.6" decel="4.5" '
             f'emergencyDecel="9" maxSpeed="40" speedFactor="1" speedDev="0">'
             f'<param key="kidl.model" value="{KIDL}"/></vType>')


def _start(cfg: Path, seed: int = 42):
    libsumo = _import_libsumo()
    libsumo.start(["sumo", "-c", str(cfg), "--seed", str(seed)] + SUMO_ARGS)
    return libsumo


def _red_light_scenario(tmp_path: Path) -> Path:
    net = _net(tmp_path, '<node id="w" x="-400" y="0"/><node id="c" x="0" y="0" '
                         'type="traffic_light"/><node id="e" x="300" y="0"/>'
                         '<node id="s" x="0" y="-300"/>',
               '<edge id="wc" from="w" to="c" numLanes="1" speed="15"/>'
               '<edge id="ce" from="c" to="e" numLanes="1" speed="15"/>'
               '<edge id="sc" from="s" to="c" numLanes="1" speed="15"/>')
    return _cfg(tmp_path, net, KIDL_TYPE + '<route id="r" edges="wc ce"/>'
                '<vehicle id="car" type="kidl" route="r" depart="0" departPos="100" '
                'departSpeed="14"/>', 60)


def test_car_at_14_mps_stops_before_a_red_light(tmp_path):
    """The stop line of a red signal is a standing leader: the car stops before it, on its
    own (SUMO's red-light backstop never acts), at no speed above the lane's limit."""
    cfg = _red_light_scenario(tmp_path)
    sumo = _start(cfg)
    try:
        tls = sumo.trafficlight
        tls.setRedYellowGreenState("c", "r" * len(tls.getRedYellowGreenState("c")))
        plugin = kidl_sumo.attach(sumo, record=True)
        line = sumo.lane.getLength("wc_0")
        v_max, pos_max, lanes, over = 0.0, 0.0, set(), 0
        for _ in range(400):
            sumo.simulationStep()
            if "car" in sumo.vehicle.getIDList():
                lanes.add(sumo.vehicle.getLaneID("car"))
                pos_max = max(pos_max, sumo.vehicle.getLanePosition("car"))
                v = sumo.vehicle.getSpeed("car")
                v_max = max(v_max, v)
                over += v > 1.05 * sumo.vehicle.getAllowedSpeed("car") + 1e-9
        v_end = sumo.vehicle.getSpeed("car")
        rec = plugin.drain_records()
        stats = plugin.stats
        plugin.detach()
    finally:
        sumo.close()
    assert lanes == {"wc_0"}  # never entered the junction
    # stopped just before the line (the shipped model creeps on at under 0.5 m/s in its last
    # metres to a standing obstacle, never across it)
    assert v_end < 0.5 and line - 8.0 < pos_max < line
    assert v_max <= 15.0 + 1e-6 and over == 0
    assert "red_light" in rec["obstacle"] and stats.obstacle_steps["red_light"] > 0
    assert stats.backstop_actions == 0  # the model braked, not SUMO


def _yield_scenario(tmp_path: Path, foe: bool) -> Path:
    net = _net(tmp_path, '<node id="w" x="-300" y="0"/><node id="c" x="0" y="0" '
                         'type="priority"/><node id="e" x="300" y="0"/>'
                         '<node id="s" x="0" y="-300"/><node id="n" x="0" y="300"/>',
               '<edge id="wc" from="w" to="c" priority="3" numLanes="1" speed="13.9"/>'
               '<edge id="ce" from="c" to="e" priority="3" numLanes="1" speed="13.9"/>'
               '<edge id="sc" from="s" to="c" priority="1" numLanes="1" speed="13.9"/>'
               '<edge id="cn" from="c" to="n" priority="1" numLanes="1" speed="13.9"/>')
    foe_xml = ('<vehicle id="foe0" type="sumo" route="major" depart="0" departPos="180" '
               'departSpeed="13.9"/><vehicle id="foe" type="sumo" route="major" depart="0" '
               'departPos="150" departSpeed="13.9"/>' if foe else "")
    return _cfg(tmp_path, net, KIDL_TYPE + '<vType id="sumo" length="5" minGap="2" '
                'speedDev="0"/><route id="major" edges="wc ce"/><route id="minor" '
                'edges="sc cn"/>' + foe_xml + '<vehicle id="car" type="kidl" route="minor" '
                'depart="0" departPos="180" departSpeed="10"/>', 60)


def _yield_run(cfg: Path, kidl_vtypes=None) -> dict:
    sumo = _start(cfg)
    out = {"car_enter": None, "foe_leave": None, "collisions": 0, "car_v_min": 99.0}
    try:
        plugin = kidl_sumo.attach(sumo, record=True, kidl_vtypes=kidl_vtypes)
        kinds = []
        for _ in range(400):
            sumo.simulationStep()
            t = sumo.simulation.getTime()
            out["collisions"] += sumo.simulation.getCollidingVehiclesNumber()
            ids = sumo.vehicle.getIDList()
            if "car" in ids:
                road = sumo.vehicle.getRoadID("car")
                if road == "sc":
                    out["car_v_min"] = min(out["car_v_min"], sumo.vehicle.getSpeed("car"))
                if road.startswith(":") and out["car_enter"] is None:
                    out["car_enter"] = t
            if "foe" in ids and sumo.vehicle.getRoadID("foe") == "ce" and out["foe_leave"] is None:
                out["foe_leave"] = t
            rec = plugin.drain_records()
            if rec:
                kinds += rec["obstacle"]
        out["yield_steps"] = kinds.count("yield")
        out["backstop"] = plugin.stats.backstop_actions
        plugin.detach()
    finally:
        sumo.close()
    return out


def test_car_at_a_priority_junction_waits_for_the_foe(tmp_path):
    """On the minor road the car lets the major-road car cross first (SUMO's gap acceptance
    backs the model up near junctions: counted as backstop actions), then goes; with no foe
    it crosses earlier."""
    waited = _yield_run(_yield_scenario(tmp_path / "foe", foe=True))
    assert waited["collisions"] == 0
    assert waited["foe_leave"] is not None and waited["car_enter"] is not None
    assert waited["car_enter"] > waited["foe_leave"] - 1.0  # the foe crossed first
    assert waited["backstop"] + waited["yield_steps"] > 0
    free = _yield_run(_yield_scenario(tmp_path / "free", foe=False))
    assert free["collisions"] == 0 and free["car_enter"] is not None
    assert free["car_enter"] < waited["car_enter"] - 0.5


def _lane_drop_scenario(tmp_path: Path) -> Path:
    net = _net(tmp_path, '<node id="a" x="0" y="0"/><node id="b" x="600" y="0" '
                         'type="priority"/><node id="c" x="1200" y="0"/>',
               '<edge id="ab" from="a" to="b" numLanes="2" speed="25"/>'
               '<edge id="bc" from="b" to="c" numLanes="1" speed="25"/>',
               '<connection from="ab" to="bc" fromLane="0" toLane="0"/>')
    flows = ('<flow id="main" type="sumo" route="r" begin="0" end="60" period="3" '
             'departLane="0" departSpeed="max"/>'
             '<flow id="drop" type="kidl" route="r" begin="0" end="60" period="6" '
             'departLane="1" departSpeed="max"/>')
    return _cfg(tmp_path, net, KIDL_TYPE + '<vType id="sumo" length="5" minGap="2" '
                'speedDev="0"/><route id="r" edges="ab bc"/>' + flows, 200)


def test_cars_on_a_lane_drop_merge_without_emergency_stops(tmp_path):
    """KIDL cars on the ending lane slow down for its end (a standing obstacle seen from far
    enough to stop) and merge: no emergency stop, no collision, no teleport, all arrive, and
    no KIDL vehicle-step above 1.05x its allowed speed."""
    cfg = _lane_drop_scenario(tmp_path)
    sumo = _start(cfg)
    emergency, collisions, teleports, arrived, over = set(), 0, 0, set(), 0
    try:
        plugin = kidl_sumo.attach(sumo, failsafe="none")
        while sumo.simulation.getMinExpectedNumber() > 0 and sumo.simulation.getTime() < 200:
            sumo.simulationStep()
            emergency.update(sumo.simulation.getEmergencyStoppingVehiclesIDList())
            collisions += sumo.simulation.getCollidingVehiclesNumber()
            teleports += sumo.simulation.getStartingTeleportNumber()
            arrived.update(sumo.simulation.getArrivedIDList())
            for vid in plugin.vehicles:
                over += (sumo.vehicle.getSpeed(vid)
                         > 1.05 * sumo.vehicle.getAllowedSpeed(vid) + 1e-9)
        stats = plugin.stats
        plugin.detach()
    finally:
        sumo.close()
    kidl_arrived = {v for v in arrived if v.startswith("drop")}
    assert stats.vehicles_controlled == 10 and len(kidl_arrived) == 10
    assert not emergency and collisions == 0 and teleports == 0 and over == 0
    assert stats.obstacle_steps["lane_end"] > 0


def _traj_scenario(tmp_path: Path) -> Path:
    """A signalised crossing and a priority junction, random speedFactor: the seed matters."""
    net = _net(tmp_path, '<node id="w" x="-300" y="0"/><node id="c" x="0" y="0" '
                         'type="traffic_light"/><node id="e" x="300" y="0"/>'
                         '<node id="s" x="0" y="-300"/><node id="n" x="0" y="300"/>',
               ''.join(f'<edge id="{a}{b}" from="{a}" to="{b}" numLanes="1" speed="13.9"/>'
                       for a, b in (("w", "c"), ("c", "e"), ("s", "c"), ("c", "n"))))
    return _cfg(tmp_path, net, KIDL_TYPE.replace('speedDev="0"', 'speedDev="0.1"')
                + '<vType id="sumo" length="5" minGap="2" speedDev="0.1"/>'
                '<route id="we" edges="wc ce"/><route id="sn" edges="sc cn"/>'
                '<flow id="k" type="kidl" route="we" begin="0" end="40" period="4"/>'
                '<flow id="m" type="sumo" route="sn" begin="0" end="40" period="5"/>', 80)


def _trajectories(conn, steps: int) -> tuple[dict, dict]:
    """(time, id) -> (speed, odometer) of every vehicle, and -> (v, raw_accel) of the
    plugin's rows for KIDL vehicles."""
    out, rows = {}, {}
    plugin = kidl_sumo.attach(conn, record=True)
    for _ in range(steps):
        conn.simulationStep()
        t = round(conn.simulation.getTime(), 3)
        for vid in conn.vehicle.getIDList():
            out[(t, vid)] = (conn.vehicle.getSpeed(vid), conn.vehicle.getDistance(vid))
        _add_rows(rows, plugin.drain_records())
    assert plugin.stats.vehicles_controlled > 5
    plugin.detach()
    return out, rows


def _add_rows(rows: dict, rec) -> None:
    if rec:
        for t, vid, v, a in zip(rec["time"], rec["id"], rec["v"], rec["raw_accel"]):
            rows[(round(float(t), 3), vid)] = (float(v), float(a))


def test_libsumo_traci_and_runner_give_identical_trajectories(tmp_path):
    """attach() in a user-written libsumo loop, in a traci loop (headless sumo) and inside
    ``kidl-sumo run`` (run_scenario), same seed: every speed and odometer of every vehicle at
    every step is the same in both loops, and the runner's per-step rows (SUMO's speed read
    by the plugin, raw model output) match the loops' exactly."""
    import sumolib
    import traci
    from kidl_sumo.outputs import read_parts
    from kidl_sumo.runner import RunConfig, run_scenario
    cfg = _traj_scenario(tmp_path)
    sumo = _start(cfg, seed=7)
    try:
        a, rows_a = _trajectories(sumo, 700)
    finally:
        sumo.close()
    traci.start([sumolib.checkBinary("sumo"), "-c", str(cfg), "--seed", "7"] + SUMO_ARGS,
                label="plugin-test")
    conn = traci.getConnection("plugin-test")
    try:
        b, rows_b = _trajectories(conn, 700)
    finally:
        conn.close()
    assert len(a) > 2000 and a.keys() == b.keys()
    diff = max(abs(a[k][0] - b[k][0]) + abs(a[k][1] - b[k][1]) for k in a)
    assert diff < 1e-6
    assert rows_a == rows_b
    run_scenario(RunConfig(sumocfg=cfg, out=tmp_path / "run", seed=7, end=70.0, plots=False))
    steps = read_parts(tmp_path / "run" / "kidl_steps")
    rows_r: dict = {}
    _add_rows(rows_r, {c: steps[c].tolist() for c in ("time", "id", "v", "raw_accel")})
    common = rows_r.keys() & rows_a.keys()
    assert len(common) > 1000 and len(common) >= 0.95 * len(rows_r)
    assert max(abs(rows_r[k][0] - rows_a[k][0]) + abs(rows_r[k][1] - rows_a[k][1])
               for k in common) < 1e-6


def test_detach_returns_vehicles_to_sumo(tmp_path):
    """A model holding speed 0 keeps the car standing; after detach SUMO's own model (speed
    mode 31, no commanded speed) drives it off."""
    model = write_constant_model(tmp_path / "stand.pt", -1.0)
    cfg = _cfg(tmp_path, ROOT / "networks" / "straight_12km.net.xml",
               KIDL_TYPE.replace(str(KIDL), str(model)) + '<route id="r" edges="road"/>'
               '<vehicle id="car" type="kidl" route="r" depart="0" departPos="50" '
               'departSpeed="0"/>', 60)
    sumo = _start(cfg)
    try:
        plugin = kidl_sumo.attach(sumo, trust_model=True)  # a model file in tmp_path
        for _ in range(50):
            sumo.simulationStep()
        assert sumo.vehicle.getSpeed("car") == 0.0
        assert sumo.vehicle.getSpeedMode("car") == SPEED_MODE_BACKSTOP
        plugin.detach()
        assert sumo.vehicle.getSpeedMode("car") == SPEED_MODE_SUMO_DEFAULT
        for _ in range(50):
            sumo.simulationStep()
        v = sumo.vehicle.getSpeed("car")
        plugin.step()  # does nothing once detached
        sumo.simulationStep()
        assert v > 5.0 and sumo.vehicle.getSpeed("car") > v
    finally:
        sumo.close()


def test_kidl_vtypes_selects_by_class_and_none(tmp_path):
    """``kidl_vtypes``: a vClass makes types without the param KIDL; 'none' leaves all to
    SUMO."""
    cfg = _traj_scenario(tmp_path)
    for sel, expect in ((["passenger"], {"k", "m"}), (["none"], set()), (None, {"k"})):
        sumo = _start(cfg)
        try:
            plugin = kidl_sumo.attach(sumo, kidl_vtypes=sel)
            for _ in range(100):
                sumo.simulationStep()
            flows = {v.split(".")[0] for v in plugin.vehicles}
            plugin.detach()
        finally:
            sumo.close()
        assert flows == expect, sel


def test_type_distribution_ids_are_not_vtypes(tmp_path):
    """A vTypeDistribution with one KIDL member: only that member's vehicles are KIDL, and
    the distribution id never shows up as a KIDL vType (whatever the seed draws)."""
    net = _net(tmp_path, '<node id="a" x="0" y="0"/><node id="b" x="500" y="0"/>',
               '<edge id="ab" from="a" to="b" numLanes="1" speed="13.9"/>')
    cfg = _cfg(tmp_path, net, '<vTypeDistribution id="car">'
               '<vType id="car_sumo" probability="0.5"/>'
               f'<vType id="car_kidl" probability="0.5"><param key="kidl.model" value="{KIDL}"/>'
               '</vType></vTypeDistribution><route id="r" edges="ab"/>'
               '<flow id="f" type="car" route="r" begin="0" end="60" period="3"/>', 80)
    for seed in (1, 2):
        sumo = _start(cfg, seed=seed)
        try:
            plugin = kidl_sumo.attach(sumo)
            types = set()
            for _ in range(600):
                sumo.simulationStep()
                types.update(sumo.vehicle.getTypeID(v) for v in plugin.vehicles)
            models = plugin.models
            plugin.detach()
        finally:
            sumo.close()
        assert set(models) == {"car_kidl"} and types == {"car_kidl"}


@pytest.mark.parametrize("backend", ["libsumo", "traci"])
def test_load_error_is_one_line_with_sumos_reason(tmp_path, backend):
    """A route over an unknown edge: one line naming the edge and SUMO's reason line."""
    from kidl_sumo.errors import SumoError
    from kidl_sumo.sumo import SumoSession
    cfg = _cfg(tmp_path, ROOT / "networks" / "ring_230.net.xml",
               '<vehicle id="v" depart="0"><route edges="nope"/></vehicle>', 10)
    with pytest.raises(SumoError) as err:
        SumoSession(cfg, backend=backend)
    text = str(err.value)
    assert "\n" not in text and "'nope'" in text and "route can not be build" in text


def test_colours_for_sumo_gui(tmp_path):
    """color="model" paints each KIDL vehicle once in its model's colour; color="accel"
    every step by the raw model acceleration (constant 0.5 m/s^2: green-ish)."""
    model = write_constant_model(tmp_path / "half.pt", 0.5)
    cfg = _cfg(tmp_path, ROOT / "networks" / "straight_12km.net.xml",
               KIDL_TYPE.replace(str(KIDL), str(model)) + '<route id="r" edges="road"/>'
               '<vehicle id="car" type="kidl" route="r" depart="0" departSpeed="0"/>', 30)
    colours = {}
    for mode in ("model", "accel"):
        sumo = _start(cfg)
        try:
            plugin = kidl_sumo.attach(sumo, color=mode, trust_model=True)
            for _ in range(5):
                sumo.simulationStep()
            colours[mode] = tuple(sumo.vehicle.getColor("car"))
            plugin.detach()
        finally:
            sumo.close()
    assert colours["model"] == kidl_sumo.plugin._PALETTE[0]
    r, g, b, _ = colours["accel"]
    assert g == 200 and r == b < 200


def _merge_run(tmp_path: Path, courtesy: bool, lane_change_speeds: bool = False
               ) -> tuple[Any, int, int, int]:
    """KIDL cars on the through lane, SUMO's cars on the lane that ends and must merge in.
    Returns (plugin stats, halting vehicle-steps of the merging cars, collisions, arrived)."""
    net = _net(tmp_path, '<node id="a" x="0" y="0"/><node id="b" x="600" y="0" '
                         'type="priority"/><node id="c" x="1200" y="0"/>',
               '<edge id="ab" from="a" to="b" numLanes="2" speed="25"/>'
               '<edge id="bc" from="b" to="c" numLanes="1" speed="25"/>',
               '<connection from="ab" to="bc" fromLane="0" toLane="0"/>')
    flows = ('<flow id="thru" type="kidl" route="r" begin="0" end="60" period="2.5" '
             'departLane="0" departSpeed="max"/>'
             '<flow id="merge" type="sumo" route="r" begin="0" end="60" period="5" '
             'departLane="1" departSpeed="max"/>')
    cfg = _cfg(tmp_path, net, KIDL_TYPE + '<vType id="sumo" length="5" minGap="2" '
               'speedDev="0"/><route id="r" edges="ab bc"/>' + flows, 200)
    sumo = _start(cfg)
    halting = collisions = 0
    arrived: set[str] = set()
    try:
        plugin = kidl_sumo.attach(sumo, failsafe="none", merge_courtesy=courtesy,
                                  lane_change_speeds=lane_change_speeds)
        while sumo.simulation.getMinExpectedNumber() > 0 and sumo.simulation.getTime() < 200:
            sumo.simulationStep()
            collisions += sumo.simulation.getCollidingVehiclesNumber()
            arrived.update(sumo.simulation.getArrivedIDList())
            halting += sumo.lane.getLastStepHaltingNumber("ab_1")
        stats = plugin.stats
        plugin.detach()
    finally:
        sumo.close()
    return stats, halting, collisions, len(arrived)


def test_kidl_cars_make_room_for_a_car_merging_from_an_ending_lane(tmp_path):
    """Merge courtesy: a car ahead on the ending lane with its blinker towards the KIDL car's
    lane becomes the KIDL car's leader, so the merging cars wait less at their lane end than
    without it; SUMO's lane-change speed requests (the default) do the same. Nobody collides
    and everyone arrives."""
    on, halt_on, coll_on, arr_on = _merge_run(tmp_path / "on", True)
    off, halt_off, coll_off, arr_off = _merge_run(tmp_path / "off", False)
    lcs, halt_lcs, coll_lcs, arr_lcs = _merge_run(tmp_path / "lcs", False, True)
    assert on.obstacle_steps["merge"] > 0 and off.obstacle_steps["merge"] == 0
    assert coll_on == coll_off == coll_lcs == 0 and arr_on == arr_off == arr_lcs
    assert halt_on < halt_off and halt_lcs < halt_off
    assert lcs.lane_change_capped_steps > 0


def _crossing_run(cfg: Path, clearing: bool) -> dict:
    sumo = _start(cfg)
    out = {"inside": 0, "off_model": 0, "collisions": 0, "recorded_sumo_drives": 0}
    try:
        plugin = kidl_sumo.attach(sumo, junction_clearing=clearing, record=True)
        crossing = {ln for ln in sumo.lane.getIDList()
                    if ln.startswith(":") and sumo.lane.getInternalFoes(ln)}
        for _ in range(300):
            sumo.simulationStep()
            out["collisions"] += sumo.simulation.getCollidingVehiclesNumber()
            rec = plugin.drain_records()
            if rec:
                out["recorded_sumo_drives"] += int(sum(rec["sumo_drives"]))
            if "car" not in sumo.vehicle.getIDList():
                continue
            if sumo.vehicle.getLaneID("car") in crossing:
                out["inside"] += 1
                v, own = sumo.vehicle.getSpeed("car"), sumo.vehicle.getSpeedWithoutTraCI("car")
                out["off_model"] += abs(v - own) > 1e-9
        out["clearing_steps"] = plugin.stats.junction_clearing_steps
        plugin.detach()
    finally:
        sumo.close()
    return out


def test_sumo_drives_kidl_cars_across_a_junction(tmp_path):
    """Inside a junction, on internal lanes that cross another, SUMO's own model drives the
    KIDL car (so it clears the junction as SUMO's junction model plans for its foes): its
    speed there is SUMO's own speed every step, and those steps are counted; with
    ``junction_clearing=False`` the model keeps driving there."""
    cfg = _yield_scenario(tmp_path, foe=True)
    on = _crossing_run(cfg, clearing=True)
    assert on["inside"] > 5 and on["collisions"] == 0
    assert on["off_model"] <= 1  # the step it entered was still the model's command
    assert on["clearing_steps"] >= on["inside"] - 1
    assert on["recorded_sumo_drives"] == on["clearing_steps"]  # kidl_steps' sumo_drives column
    off = _crossing_run(cfg, clearing=False)
    assert off["clearing_steps"] == 0 and off["inside"] > 5
    assert off["off_model"] > off["inside"] // 2  # the model's speeds, not SUMO's
