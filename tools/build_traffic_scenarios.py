#!/usr/bin/env python3
"""Build the traffic scenarios outside the paper's car-following bubble (issue 9).

Two networks and their demand, all made by SUMO's own tools and deterministic (seeded)::

    python tools/build_traffic_scenarios.py            # networks/ + scenarios/{grid,motorway}/

* ``networks/grid.net.xml`` - ``netgenerate --grid``: 5 x 5 junctions, 150 m blocks, 100 m
  streets attached at the border, one lane each way, 50 km/h (13.89 m/s) everywhere. The inner
  3 x 3 junctions are traffic lights (netconvert's static programs), the left and right columns
  priority junctions (east-west streets have priority), the other border junctions
  right-before-left. The plain XML netgenerate wrote is edited (node types, edge priorities) and
  converted again by netconvert; it is kept in ``networks/src/grid.*.xml``.
* ``networks/motorway.net.xml`` - plain XML through netconvert, 3.7 km, x = travel direction:
  3 lanes at 120 km/h; an on-ramp (80 km/h) onto a 300 m acceleration lane that ends; an
  off-ramp; a lane drop (3 -> 2, the right lane ends, 100 km/h after it); a zipper merge
  where a 1-lane link road joins the right lane (node type ``zipper``).

Demand: ``randomTrips.py`` (fringe trips, routed by duarouter) on the grid; flows between the
motorway's entries and exits routed by ``duarouter``. Every vehicle is of vType ``car``: a
plain SUMO passenger car (Krauss, SUMO's defaults), so ``kidl-sumo run X.sumocfg --kidl-vtypes
passenger`` (or ``all``) makes them KIDL. The ``*_mix`` configurations load
``types_mix.rou.xml`` instead, where ``car`` is a vTypeDistribution of ``car_sumo`` (SUMO
drives) and ``car_kidl`` (carries ``kidl.model``), 50 % each.

Scenarios (in ``scenarios/grid/`` and ``scenarios/motorway/``):

* ``grid.sumocfg``, ``grid_mix.sumocfg``: 600 s, insertions over 0-480 s.
* ``motorway.sumocfg``, ``motorway_mix.sumocfg``: 600 s, insertions over 0-450 s.
* ``grid_small*.sumocfg``, ``motorway_small*.sumocfg``: the same networks, few vehicles, for
  the tests (200 s).

Every configuration checks collisions inside junctions (``collision.check-junctions``).
"""
from __future__ import annotations

import argparse
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import sumolib
from lxml import etree

sys.path.insert(0, str(Path(__file__).resolve().parent))
from build_scenarios import sumocfg as shipped_sumocfg  # noqa: E402  (one .sumocfg writer)

ROOT = Path(__file__).resolve().parents[1]
"""Repository root."""
NETWORKS = ROOT / "networks"
"""Networks (``.net.xml``) and their plain XML (``src/``)."""
SCENARIOS = ROOT / "scenarios"
"""Scenario folders."""

URBAN_SPEED = 13.89
"""Urban speed limit, 50 km/h [m/s]."""
MOTORWAY_SPEED = 33.33
"""Motorway speed limit, 120 km/h [m/s]."""
REDUCED_SPEED = 27.78
"""Motorway speed limit after the lane drop, 100 km/h [m/s]."""
RAMP_SPEED = 22.22
"""Ramp and link-road speed limit, 80 km/h [m/s]."""
GRID_N = 5
"""Junctions per direction in the grid."""
GRID_BLOCK = 150.0
"""Grid block length [m]."""
GRID_ATTACH = 100.0
"""Length of the streets attached at the grid's border [m]."""
SEED = 9
"""Seed of every random draw (randomTrips, duarouter)."""

CAR_TYPE = ('<vType id="car" vClass="passenger" color="0,0.4,1"/>')
"""SUMO's own passenger car (Krauss, SUMO's defaults: accel 2.6, decel 4.5, sigma 0.5,
speedDev 0.1, length 5 m, minGap 2.5 m)."""
MIX_TYPES = """<vTypeDistribution id="car">
        <vType id="car_sumo" vClass="passenger" color="0,0.4,1" probability="0.5"/>
        <vType id="car_kidl" vClass="passenger" color="1,0,0" probability="0.5">
            <param key="kidl.model" value="default"/>
        </vType>
    </vTypeDistribution>"""
"""50 % KIDL share: ``car`` drawn from SUMO's car and the same car with ``kidl.model``."""


@dataclass(frozen=True)
class Demand:
    """Insertions of one scenario."""

    name: str
    insert_end: float  # last insertion [s]
    end: float  # simulation end [s]
    scale: float  # share of the full demand [-]


FULL_GRID = Demand("grid", 480.0, 600.0, 1.0)
SMALL_GRID = Demand("grid_small", 100.0, 200.0, 0.5)
FULL_MOTORWAY = Demand("motorway", 450.0, 600.0, 1.0)
SMALL_MOTORWAY = Demand("motorway_small", 40.0, 200.0, 0.6)

GRID_PERIOD = 0.9
"""Mean time between two grid trips at full demand [s] (4,000 veh/h over the network)."""
MOTORWAY_FLOWS = (  # (id, from edge, to edge, veh/h at full demand)
    ("main", "mw_a", "mw_e", 1800.0),
    ("main_exit", "mw_a", "ramp_off", 400.0),
    ("ramp", "ramp_on", "mw_e", 450.0),
    ("ramp_exit", "ramp_on", "ramp_off", 50.0),
    ("link", "link_in", "mw_e", 400.0),
)
"""Motorway demand [veh/h]: 2,750 veh/h on the 3 lanes between the ramps, 2,700 on the 2 lanes
after the zipper."""


def _bin(name: str) -> str:
    return sumolib.checkBinary(name)


def _tools() -> Path:
    import sumo
    return Path(sumo.SUMO_HOME) / "tools"


def _run(cmd: list[str], cwd: Path | None = None) -> None:
    env = dict(os.environ)
    try:
        import sumo
        env.setdefault("SUMO_HOME", sumo.SUMO_HOME)
    except ImportError:
        pass
    proc = subprocess.run([str(c) for c in cmd], cwd=cwd, capture_output=True, text=True,
                          env=env)
    if proc.returncode != 0:
        raise RuntimeError(f"{Path(str(cmd[0])).name} failed:\n{proc.stdout}\n{proc.stderr}")


NETCONVERT = ["--no-turnarounds", "true", "--offset.disable-normalization", "true",
              "--junctions.corner-detail", "5", "--tls.default-type", "static"]
"""netconvert options of both networks."""


# ------------------------------------------------------------------ grid ---------------------

def _grid_node_type(nid: str) -> str:
    """Junction type of grid node ``nid`` ('A0'..'E4'; fringe nodes are dead ends)."""
    col, row = nid[0], int(nid[1:])
    last = chr(ord("A") + GRID_N - 1)
    if col in ("A", last):
        return "priority"
    if row in (0, GRID_N - 1):
        return "right_before_left"
    return "traffic_light"


def build_grid(net_dir: Path) -> Path:
    """netgenerate's grid, node types and priorities edited, converted again by netconvert."""
    src = net_dir / "src"
    src.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        prefix = Path(tmp) / "grid"
        _run([_bin("netgenerate"), "--grid", "--grid.number", GRID_N, "--grid.length",
              GRID_BLOCK, "--grid.attach-length", GRID_ATTACH, "--default.speed", URBAN_SPEED,
              "--default.lanenumber", 1, "--no-turnarounds", "true",
              "--plain-output-prefix", prefix, "--output-file", Path(tmp) / "raw.net.xml",
              "--seed", SEED])
        nodes = etree.parse(str(prefix) + ".nod.xml")
        edges = etree.parse(str(prefix) + ".edg.xml")
    ys: dict[str, float] = {}
    grid_ids = {f"{chr(ord('A') + c)}{r}" for c in range(GRID_N) for r in range(GRID_N)}
    for n in nodes.getroot().iter("node"):
        ys[n.get("id")] = float(n.get("y"))
        for k in list(n.attrib):
            if k.startswith("tl") or k == "radius":
                del n.attrib[k]
        if n.get("id") in grid_ids:
            n.set("type", _grid_node_type(n.get("id")))
        else:
            n.set("type", "dead_end")
    for e in edges.getroot().iter("edge"):
        horizontal = abs(ys[e.get("from")] - ys[e.get("to")]) < 1e-6
        e.set("priority", "3" if horizontal else "2")
        e.set("speed", f"{URBAN_SPEED:.2f}")
    comment = etree.Comment(" netgenerate grid 5x5, 150 m, attached 100 m, 13.89 m/s; node "
                            "types and priorities set by tools/build_traffic_scenarios.py ")
    for tree, ext in ((nodes, "nod"), (edges, "edg")):
        root = tree.getroot()
        for c in [c for c in root if not isinstance(c.tag, str)]:
            root.remove(c)
        root.insert(0, comment)
        for k in [k for k in root.attrib]:
            del root.attrib[k]
        _write_root(root, src / f"grid.{ext}.xml")
    out = net_dir / "grid.net.xml"
    _run([_bin("netconvert"), "--node-files", "src/grid.nod.xml", "--edge-files",
          "src/grid.edg.xml", *NETCONVERT, "--output-file", "grid.net.xml"], cwd=net_dir)
    _drop_stamp(out)
    return out


def _drop_stamp(path: Path) -> None:
    """Remove the "generated on <time>" header SUMO's tools write (rebuilds stay identical)."""
    text = path.read_text()
    path.write_text(re.sub(r"<!-- generated on .*?-->\n", "", text, count=1, flags=re.S))


def grid_routes(net: Path, d: Demand, out: Path) -> None:
    """Fringe-to-fringe trips by randomTrips.py, routed by duarouter (type ``car``)."""
    with tempfile.TemporaryDirectory() as tmp:
        types = Path(tmp) / "types.xml"
        types.write_text(f'<routes>\n    {CAR_TYPE}\n</routes>\n')
        routed = Path(tmp) / "routes.xml"
        _run([sys.executable, _tools() / "randomTrips.py", "-n", net, "-o",
              Path(tmp) / "trips.xml", "-r", routed, "--seed", SEED, "--begin", 0, "--end",
              d.insert_end, "--period", f"{GRID_PERIOD / d.scale:g}", "--fringe-factor",
              "max", "--min-distance", 300, "--prefix", "g", "--validate",
              "--trip-attributes", 'type="car" departLane="best" departSpeed="max"',
              "--additional-file", types, "--remove-loops"])
        shutil.copyfile(routed, out)
    _strip_router_types(out, f"randomTrips.py, seed {SEED}, period "
                             f"{GRID_PERIOD / d.scale:g} s, fringe factor max, 0-"
                             f"{d.insert_end:g} s, routed by duarouter")


def _strip_router_types(route_file: Path, what: str) -> None:
    """Drop the vTypes duarouter copied in (types live in types*.rou.xml) and its header."""
    tree = etree.parse(str(route_file))
    root = tree.getroot()
    for c in list(root):
        if not isinstance(c.tag, str) or c.tag in ("vType", "vTypeDistribution"):
            root.remove(c)
    for k in list(root.attrib):
        del root.attrib[k]
    root.insert(0, etree.Comment(f" {what}; written by tools/build_traffic_scenarios.py "))
    _write_root(root, route_file)


def _write_root(root: etree._Element, path: Path) -> None:
    """Write ``root`` alone (no tool header with its time stamp, so rebuilds are identical)."""
    for el in root.iter():
        if isinstance(el.tag, str):
            el.text = None if el.text is None or not el.text.strip() else el.text
            el.tail = None
    etree.indent(root, space="    ")
    path.write_bytes(b'<?xml version="1.0" encoding="UTF-8"?>\n'
                     + etree.tostring(root, encoding="UTF-8") + b"\n")


# ------------------------------------------------------------------ motorway -----------------

def _motorway_plain(src: Path) -> list[str]:
    """Write the motorway's plain XML; return netconvert's input options."""
    nodes = [("n0", 0, 0, "priority"), ("n1", 1000, 0, "priority"), ("n2", 1300, 0, "priority"),
             ("n3", 2000, 0, "priority"), ("n4", 2600, 0, "priority"),
             ("n5", 3200, 0, "zipper"), ("n6", 3700, 0, "priority"),
             ("r0", 650, -90, "priority"), ("r1", 2350, -90, "priority"),
             ("z0", 2850, -90, "priority")]
    edges = [  # id, from, to, lanes, speed, priority
        ("mw_a", "n0", "n1", 3, MOTORWAY_SPEED, 10), ("mw_acc", "n1", "n2", 4, MOTORWAY_SPEED, 10),
        ("mw_b", "n2", "n3", 3, MOTORWAY_SPEED, 10), ("mw_c", "n3", "n4", 3, MOTORWAY_SPEED, 10),
        ("mw_d", "n4", "n5", 2, REDUCED_SPEED, 10), ("mw_e", "n5", "n6", 2, REDUCED_SPEED, 10),
        ("ramp_on", "r0", "n1", 1, RAMP_SPEED, 5), ("ramp_off", "n3", "r1", 1, RAMP_SPEED, 5),
        ("link_in", "z0", "n5", 1, RAMP_SPEED, 5)]
    cons = [("ramp_on", "mw_acc", 0, 0)] + [("mw_a", "mw_acc", i, i + 1) for i in range(3)]
    cons += [("mw_acc", "mw_b", i + 1, i) for i in range(3)]  # lane 0 (acceleration) ends
    cons += [("mw_b", "mw_c", i, i) for i in range(3)] + [("mw_b", "ramp_off", 0, 0)]
    cons += [("mw_c", "mw_d", i + 1, i) for i in range(2)]  # lane drop: lane 0 ends
    cons += [("mw_d", "mw_e", 0, 0), ("mw_d", "mw_e", 1, 1), ("link_in", "mw_e", 0, 0)]
    head = ('<?xml version="1.0" encoding="UTF-8"?>\n<!-- Motorway with on-ramp, off-ramp, '
            'lane drop and zipper merge; written by tools/build_traffic_scenarios.py -->\n')
    (src / "motorway.nod.xml").write_text(head + "<nodes>\n" + "".join(
        f'    <node id="{n}" x="{x:.1f}" y="{y:.1f}" type="{t}"/>\n' for n, x, y, t in nodes)
        + "</nodes>\n")
    (src / "motorway.edg.xml").write_text(head + "<edges>\n" + "".join(
        f'    <edge id="{e}" from="{f}" to="{t}" numLanes="{n}" speed="{v:.2f}" '
        f'priority="{p}"/>\n' for e, f, t, n, v, p in edges) + "</edges>\n")
    (src / "motorway.con.xml").write_text(head + "<connections>\n" + "".join(
        f'    <connection from="{f}" to="{t}" fromLane="{a}" toLane="{b}"/>\n'
        for f, t, a, b in cons) + "</connections>\n")
    return ["--node-files", "src/motorway.nod.xml", "--edge-files", "src/motorway.edg.xml",
            "--connection-files", "src/motorway.con.xml"]


def build_motorway(net_dir: Path) -> Path:
    (net_dir / "src").mkdir(parents=True, exist_ok=True)
    inputs = _motorway_plain(net_dir / "src")
    _run([_bin("netconvert"), *inputs, *NETCONVERT, "--output-file", "motorway.net.xml"],
         cwd=net_dir)
    _drop_stamp(net_dir / "motorway.net.xml")
    return net_dir / "motorway.net.xml"


def motorway_routes(net: Path, d: Demand, out: Path) -> None:
    """Poisson flows between entries and exits (seeded), routed by duarouter."""
    rng = random.Random(SEED)
    lines = ["<routes>", f"    {CAR_TYPE}"]
    vehicles = []
    for fid, frm, to, vph in MOTORWAY_FLOWS:
        rate = vph * d.scale / 3600.0  # [veh/s]
        t, k = rng.expovariate(rate), 0
        while t < d.insert_end:
            vehicles.append((round(t, 1), f"{fid}.{k}", frm, to))
            t += rng.expovariate(rate)
            k += 1
    for t, vid, frm, to in sorted(vehicles):
        lines.append(f'    <trip id="{vid}" type="car" depart="{t:.1f}" from="{frm}" to="{to}" '
                     'departLane="best" departSpeed="max"/>')
    lines.append("</routes>")
    with tempfile.TemporaryDirectory() as tmp:
        trips = Path(tmp) / "trips.xml"
        trips.write_text("\n".join(lines) + "\n")
        routed = Path(tmp) / "routes.xml"
        _run([_bin("duarouter"), "-n", net, "--route-files", trips, "-o", routed, "--seed",
              SEED, "--no-step-log", "true", "--no-warnings", "true"])
        shutil.copyfile(routed, out)
    _strip_router_types(out, f"Poisson flows (seed {SEED}, scale {d.scale:g}) over 0-"
                             f"{d.insert_end:g} s, routed by duarouter")


# ------------------------------------------------------------------ configs ------------------

def sumocfg(net: str, routes: list[str], end: float, comment: str) -> str:
    """A .sumocfg (step 0.1 s, ballistic, collisions checked inside junctions too)."""
    return shipped_sumocfg(net, routes, end, comment, check_junctions=True,
                           writer="tools/build_traffic_scenarios.py")


def write_scenario(name: str, net: Path, demands: tuple[Demand, ...], routes_fn,
                   what: str, out: Path) -> list[Path]:
    folder = out / name
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "types.rou.xml").write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n<!-- SUMO\'s passenger car; written by '
        f'tools/build_traffic_scenarios.py -->\n<routes>\n    {CAR_TYPE}\n</routes>\n')
    (folder / "types_mix.rou.xml").write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n<!-- 50 % KIDL: car = car_sumo or car_kidl; '
        f'written by tools/build_traffic_scenarios.py -->\n<routes>\n    {MIX_TYPES}\n'
        '</routes>\n')
    written = [folder / "types.rou.xml", folder / "types_mix.rou.xml"]
    rel_net = os.path.relpath(net, folder)
    for d in demands:
        rou = folder / f"{d.name}.rou.xml"
        routes_fn(net, d, rou)
        written.append(rou)
        for suffix, types, share in (("", "types.rou.xml", "SUMO's cars (KIDL by the "
                                      "kidl-vtypes option)"),
                                     ("_mix", "types_mix.rou.xml", "50 % KIDL")):
            cfg = folder / f"{d.name}{suffix}.sumocfg"
            cfg.write_text(sumocfg(rel_net, [types, rou.name], d.end,
                                   f"{what}, {d.end:g} s, demand x{d.scale:g}, {share}."))
            written.append(cfg)
    return written


def build_all(net_dir: Path = NETWORKS, out: Path = SCENARIOS) -> list[Path]:
    net_dir.mkdir(parents=True, exist_ok=True)
    grid = build_grid(net_dir)
    motorway = build_motorway(net_dir)
    files = [grid, motorway]
    files += write_scenario("grid", grid, (FULL_GRID, SMALL_GRID), grid_routes,
                            "Signalised grid (9 signals, priority and right-before-left "
                            "junctions, 50 km/h)", out)
    files += write_scenario("motorway", motorway, (FULL_MOTORWAY, SMALL_MOTORWAY),
                            motorway_routes, "Motorway with on-ramp, off-ramp, lane drop and "
                            "zipper merge", out)
    return files


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--networks", type=Path, default=NETWORKS)
    ap.add_argument("--out", type=Path, default=SCENARIOS)
    args = ap.parse_args(argv)
    for p in build_all(args.networks.resolve(), args.out.resolve()):
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
