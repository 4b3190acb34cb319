#!/usr/bin/env python3
"""Build every network in ``networks/`` from plain XML through netconvert.

Each network is described here by its geometry; the script writes the plain-XML inputs
(``networks/src/NAME.nod.xml``, ``.edg.xml`` and, where lanes must be wired by hand,
``.con.xml``) and runs netconvert on them, writing ``networks/NAME.net.xml``. Both the plain
XML and the ``.net.xml`` outputs are committed; rerun this script after changing a geometry::

    python tools/build_networks.py            # all networks into networks/
    python tools/build_networks.py --only ring_230 --out /tmp/nets

Networks (lengths in metres, speeds in m/s):

* ``ring_230``  - single-lane ring, 230.0 m loop (Sugiyama et al. 2008, 22 vehicles), 8 arc edges
  ``ring_230_0`` .. ``ring_230_7``.
* ``ring_1000`` - single-lane ring, 1000.0 m loop, 8 arc edges (longer-wave studies).
* ``straight_12km`` - single-lane straight road, 12,000 m, speed limit 40 m/s (runtime tests).
* ``straight_20km`` - the same, 20,000 m (platoon tests: 100 cautious vehicles at 30 m/s
  stand 98 m apart, 13.2 km of road with the 100 s run).
* ``i80`` - I-80 Emeryville (NGSIM) approximation: 500 m study segment, 6 lanes (leftmost HOV,
  ``allow="hov bus emergency authority"``), Powell Street on-ramp joining a 200 m
  acceleration lane; 200 m upstream and downstream edges for insertion and exit.
* ``us101`` - US-101 Hollywood Freeway (NGSIM) approximation: 640 m study segment, 5 lanes, plus a
  300 m auxiliary lane from the Ventura Boulevard on-ramp to the Cahuenga Boulevard off-ramp;
  200 m upstream and downstream edges.

Ring lengths are hit exactly: the radius is refined until the loop (edges plus internal
junction lanes) measures the target within 0.05 m.
"""
from __future__ import annotations

import argparse
import logging
import math
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

import sumolib

log = logging.getLogger("build_networks")

ROOT = Path(__file__).resolve().parents[1]
"""Repository root."""
NETWORKS = ROOT / "networks"
"""Default output folder (``.net.xml``); plain XML goes to its ``src/`` sub-folder."""

MPH = 0.44704
"""One mile per hour [m/s]."""
FREEWAY_SPEED = round(65 * MPH, 2)
"""Posted speed limit of both NGSIM freeways, 65 mph [m/s] (29.06)."""
RAMP_SPEED = round(45 * MPH, 2)
"""Ramp speed limit, 45 mph [m/s] (20.12)."""
HOV_ALLOW = "hov bus emergency authority"
"""Vehicle classes allowed on an HOV lane."""

NETCONVERT_OPTIONS = [
    "--no-turnarounds", "true",
    "--offset.disable-normalization", "true",
    "--junctions.corner-detail", "5",
    "--no-warnings", "false",
]
"""Options common to every netconvert call."""


@dataclass
class PlainNet:
    """A network as plain XML: nodes, edges and (optionally) connections."""

    name: str
    nodes: list[dict[str, str]] = field(default_factory=list)
    edges: list[dict[str, str]] = field(default_factory=list)
    lanes: dict[str, list[dict[str, str]]] = field(default_factory=dict)  # edge id -> lane attrs
    connections: list[dict[str, str]] = field(default_factory=list)
    description: str = ""

    def node(self, nid: str, x: float, y: float, **attrs: str) -> None:
        """Add a node at (x, y) [m]."""
        self.nodes.append({"id": nid, "x": f"{x:.3f}", "y": f"{y:.3f}", **attrs})

    def edge(self, eid: str, frm: str, to: str, lanes: int, speed: float,
             shape: list[tuple[float, float]] | None = None, **attrs: str) -> None:
        """Add an edge with ``lanes`` lanes and speed limit ``speed`` [m/s]."""
        e = {"id": eid, "from": frm, "to": to, "numLanes": str(lanes), "speed": f"{speed:.2f}",
             "priority": attrs.pop("priority", "10")}
        if shape:
            e["shape"] = " ".join(f"{x:.3f},{y:.3f}" for x, y in shape)
        e.update(attrs)
        self.edges.append(e)

    def connect(self, frm: str, to: str, from_lane: int, to_lane: int) -> None:
        """Wire lane ``from_lane`` of edge ``frm`` to lane ``to_lane`` of edge ``to``."""
        self.connections.append({"from": frm, "to": to, "fromLane": str(from_lane),
                                 "toLane": str(to_lane)})

    def write(self, src: Path) -> list[str]:
        """Write the plain XML files into ``src``; return netconvert's input options."""
        src.mkdir(parents=True, exist_ok=True)
        head = f"<!-- {self.description} Written by tools/build_networks.py. -->\n" \
            if self.description else ""
        nod = src / f"{self.name}.nod.xml"
        edg = src / f"{self.name}.edg.xml"
        nod.write_text(_xml("nodes", head, [("node", n, []) for n in self.nodes]))
        edg.write_text(_xml("edges", head, [
            ("edge", e, [("lane", la) for la in self.lanes.get(e["id"], [])])
            for e in self.edges]))
        opts = ["--node-files", f"src/{nod.name}", "--edge-files", f"src/{edg.name}"]
        if self.connections:
            con = src / f"{self.name}.con.xml"
            con.write_text(_xml("connections", head,
                                [("connection", c, []) for c in self.connections]))
            opts += ["--connection-files", f"src/{con.name}"]
        return opts


def _attrs(d: dict[str, str]) -> str:
    return " ".join(f"{k}={quoteattr(v)}" for k, v in d.items())


def _xml(root: str, head: str, items: list[tuple[str, dict[str, str], list]]) -> str:
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', head.rstrip("\n")] if head else \
        ['<?xml version="1.0" encoding="UTF-8"?>']
    lines.append(f"<{root}>")
    for tag, attrs, children in items:
        if children:
            lines.append(f"    <{tag} {_attrs(attrs)}>")
            lines += [f"        <{ct} {_attrs(ca)}/>" for ct, ca in children]
            lines.append(f"    </{tag}>")
        else:
            lines.append(f"    <{tag} {_attrs(attrs)}/>")
    lines.append(f"</{root}>")
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------- geometry --------------------

def ring(name: str, radius: float, n_edges: int = 8, speed: float = 30.0,
         points_per_edge: int = 12) -> PlainNet:
    """Single-lane ring of ``n_edges`` arc edges ``{name}_0..`` on a circle of ``radius`` [m].

    Edge ``k`` runs counter-clockwise from node ``n{k}`` to ``n{k+1}``.
    """
    net = PlainNet(name, description=f"Single-lane ring, {n_edges} arc edges, radius "
                                      f"{radius:.4f} m.")
    for k in range(n_edges):
        a = 2 * math.pi * k / n_edges
        net.node(f"n{k}", radius * math.cos(a), radius * math.sin(a), type="priority")
    for k in range(n_edges):
        a0, a1 = 2 * math.pi * k / n_edges, 2 * math.pi * (k + 1) / n_edges
        shape = [(radius * math.cos(a0 + (a1 - a0) * i / points_per_edge),
                  radius * math.sin(a0 + (a1 - a0) * i / points_per_edge))
                 for i in range(points_per_edge + 1)]
        net.edge(f"{name}_{k}", f"n{k}", f"n{(k + 1) % n_edges}", 1, speed, shape)
    return net


def straight(name: str, length: float, speed: float) -> PlainNet:
    """Single-lane straight road, one edge ``road`` of ``length`` [m] along the x axis."""
    net = PlainNet(name, description=f"Single-lane straight road, {length:.0f} m, "
                                      f"{speed} m/s.")
    net.node("start", 0.0, 0.0, type="priority")
    net.node("end", length, 0.0, type="priority")
    net.edge("road", "start", "end", 1, speed)
    return net


def i80() -> PlainNet:
    """I-80 Emeryville approximation (NGSIM study area, eastbound, x = travel direction).

    Edges: ``i80_up`` (200 m, 6 lanes) -> ``i80_merge`` (200 m, 7 lanes: lane 0 is the Powell
    Street acceleration lane, which ends) -> ``i80_main`` (300 m, 6 lanes) -> ``i80_down``
    (200 m, 6 lanes). ``powell_on`` (1 lane, about 150 m) feeds the acceleration lane. The
    study segment is ``i80_merge`` + ``i80_main`` = 500 m; the leftmost lane is HOV throughout.
    """
    net = PlainNet("i80", description="I-80 Emeryville approximation (NGSIM): 500 m, 6 lanes "
                                       "incl. HOV, Powell St on-ramp.")
    net.node("up", -200.0, 0.0, type="priority")
    net.node("m0", 0.0, 0.0, type="priority")
    net.node("m1", 200.0, 0.0, type="priority")
    net.node("m2", 500.0, 0.0, type="priority")
    net.node("dn", 700.0, 0.0, type="priority")
    net.node("powell", -150.0, -50.0, type="priority")
    hov6 = [{"index": "5", "allow": HOV_ALLOW}]
    net.edge("i80_up", "up", "m0", 6, FREEWAY_SPEED, priority="10")
    net.edge("i80_merge", "m0", "m1", 7, FREEWAY_SPEED, priority="10")
    net.edge("i80_main", "m1", "m2", 6, FREEWAY_SPEED, priority="10")
    net.edge("i80_down", "m2", "dn", 6, FREEWAY_SPEED, priority="10")
    net.edge("powell_on", "powell", "m0", 1, RAMP_SPEED, priority="5",
             shape=[(-150.0, -50.0), (-70.0, -26.0), (-25.0, -21.2), (0.0, -20.8)],
             spreadType="center")
    net.lanes["i80_up"] = hov6
    net.lanes["i80_merge"] = [{"index": "6", "allow": HOV_ALLOW}]
    net.lanes["i80_main"] = hov6
    net.lanes["i80_down"] = hov6
    for i in range(6):
        net.connect("i80_up", "i80_merge", i, i + 1)
        net.connect("i80_merge", "i80_main", i + 1, i)
        net.connect("i80_main", "i80_down", i, i)
    net.connect("powell_on", "i80_merge", 0, 0)
    return net


def us101() -> PlainNet:
    """US-101 Hollywood Freeway approximation (NGSIM study area, southbound, x = travel).

    Edges: ``us101_up`` (200 m, 5 lanes) -> ``us101_s1`` (130 m, 5 lanes) -> ``us101_aux``
    (300 m, 6 lanes: lane 0 is the auxiliary lane) -> ``us101_s3`` (210 m, 5 lanes) ->
    ``us101_down`` (200 m, 5 lanes). ``ventura_on`` (1 lane) joins the auxiliary lane at its
    start; ``cahuenga_off`` (1 lane) leaves from it at its end. Study segment = s1 + aux + s3
    = 640 m.
    """
    net = PlainNet("us101", description="US-101 Los Angeles approximation (NGSIM): 640 m, "
                                         "5 lanes + auxiliary lane Ventura on-ramp to Cahuenga "
                                         "off-ramp.")
    net.node("up", -200.0, 0.0, type="priority")
    net.node("a", 0.0, 0.0, type="priority")
    net.node("b", 130.0, 0.0, type="priority")
    net.node("c", 430.0, 0.0, type="priority")
    net.node("d", 640.0, 0.0, type="priority")
    net.node("dn", 840.0, 0.0, type="priority")
    net.node("ventura", -20.0, -50.0, type="priority")
    net.node("cahuenga", 580.0, -50.0, type="priority")
    net.edge("us101_up", "up", "a", 5, FREEWAY_SPEED)
    net.edge("us101_s1", "a", "b", 5, FREEWAY_SPEED)
    net.edge("us101_aux", "b", "c", 6, FREEWAY_SPEED)
    net.edge("us101_s3", "c", "d", 5, FREEWAY_SPEED)
    net.edge("us101_down", "d", "dn", 5, FREEWAY_SPEED)
    net.edge("ventura_on", "ventura", "b", 1, RAMP_SPEED, priority="5",
             shape=[(-20.0, -50.0), (60.0, -23.0), (105.0, -18.0), (130.0, -17.6)],
             spreadType="center")
    net.edge("cahuenga_off", "c", "cahuenga", 1, RAMP_SPEED, priority="5",
             shape=[(430.0, -17.6), (455.0, -18.0), (500.0, -23.0), (580.0, -50.0)],
             spreadType="center")
    for i in range(5):
        net.connect("us101_up", "us101_s1", i, i)
        net.connect("us101_s1", "us101_aux", i, i + 1)
        net.connect("us101_aux", "us101_s3", i + 1, i)
        net.connect("us101_s3", "us101_down", i, i)
    net.connect("ventura_on", "us101_aux", 0, 0)
    net.connect("us101_aux", "cahuenga_off", 0, 0)
    return net


# ---------------------------------------------------------------- building --------------------

def netconvert(inputs: list[str], out: Path, cwd: Path) -> None:
    """Run netconvert in ``cwd`` with ``inputs``, writing ``out``; raise with SUMO's text."""
    cmd = [sumolib.checkBinary("netconvert"), *inputs, *NETCONVERT_OPTIONS,
           "--output-file", str(out.relative_to(cwd) if out.is_relative_to(cwd) else out)]
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"netconvert failed for {out.name}:\n{proc.stderr}")
    for line in proc.stderr.splitlines():
        if line.strip():
            log.info("netconvert %s: %s", out.name, line)


def loop_length(net_file: Path) -> float:
    """Length [m] of one loop of a single-lane ring: all lanes, internal ones included."""
    net = sumolib.net.readNet(str(net_file), withInternal=True)
    return sum(lane.getLength() for e in net.getEdges(withInternal=True) for lane in e.getLanes())


def build_ring(name: str, length: float, out_dir: Path, n_edges: int = 8,
               tol: float = 0.05) -> Path:
    """Build a ring whose loop measures ``length`` [m] within ``tol`` [m]."""
    radius = length / (2 * math.pi)
    out = out_dir / f"{name}.net.xml"
    for _ in range(8):
        inputs = ring(name, radius, n_edges).write(out_dir / "src")
        netconvert(inputs, out, out_dir)
        got = loop_length(out)
        log.info("%s: radius %.4f m -> loop %.4f m", name, radius, got)
        if abs(got - length) <= tol:
            return out
        radius *= length / got
    raise RuntimeError(f"{name}: loop length {got:.3f} m did not converge to {length} m")


def build_plain(net: PlainNet, out_dir: Path) -> Path:
    """Write ``net``'s plain XML and convert it."""
    out = out_dir / f"{net.name}.net.xml"
    netconvert(net.write(out_dir / "src"), out, out_dir)
    return out


BUILDERS = {
    "ring_230": lambda d: build_ring("ring_230", 230.0, d),
    "ring_1000": lambda d: build_ring("ring_1000", 1000.0, d),
    "straight_12km": lambda d: build_plain(straight("straight_12km", 12000.0, 40.0), d),
    "straight_20km": lambda d: build_plain(straight("straight_20km", 20000.0, 40.0), d),
    "i80": lambda d: build_plain(i80(), d),
    "us101": lambda d: build_plain(us101(), d),
}
"""Network name -> builder(out_dir) -> .net.xml path."""


def build_all(out_dir: Path = NETWORKS, only: list[str] | None = None) -> dict[str, Path]:
    """Build the named networks (all by default) into ``out_dir``; return name -> path."""
    out_dir = out_dir.resolve()
    out_dir.mkdir(parents=True, exist_ok=True)
    names = only or list(BUILDERS)
    unknown = sorted(set(names) - set(BUILDERS))
    if unknown:
        raise ValueError(f"unknown network(s) {unknown}; known: {sorted(BUILDERS)}")
    return {n: BUILDERS[n](out_dir) for n in names}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=NETWORKS, help="output folder (default networks/)")
    ap.add_argument("--only", nargs="+", choices=sorted(BUILDERS), help="build only these")
    ap.add_argument("-v", "--verbose", action="store_true")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING,
                        format="%(levelname)s %(name)s: %(message)s")
    for name, path in build_all(args.out, args.only).items():
        print(f"{name}: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
