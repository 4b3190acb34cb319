#!/usr/bin/env python3
"""Write the shipped scenarios (``scenarios/*/*.sumocfg`` + ``.rou.xml``).

The files are committed; this script is how they were made (positions on the rings and in the
platoon are computed, not typed). Run after ``tools/build_networks.py``::

    python tools/build_scenarios.py

Vehicle types (all lengths in m, speeds in m/s, accelerations in m/s^2):

* KIDL types (``kidl``, ``kidl_hov``, ``kidl_cautious``, ``kidl_normal``, ``kidl_aggressive``
  and their ``_hov`` variants) carry
  ``<param key="kidl.model" value="..."/>``; length 5, minGap 2. ``accel`` 2.6 / ``decel`` 4.5
  are the bounds the runtime clips the model's acceleration to (SUMO's passenger defaults);
  ``emergencyDecel`` 9. On the rings their SUMO model (IDM, tau 1.5) only matters for SUMO's
  own insertion checks and the ``sumo-safe`` failsafe.
* SUMO's IDM types (``idm``, ``idm_hov``): ``carFollowModel="IDM"`` with the parameters of
  ``models/idm.pt`` (v0 30, T 1.5, s0 2, a 1.0, b 1.5, delta 4), length 5.
  On the freeways their desired speeds vary (``speedDev`` 0.1); on the rings they do not.

The KIDL share of a mixed scenario is the sum of the KIDL types' ``probability`` in its
``vTypeDistribution`` (see docs/scenarios.md; ``kidl-sumo sweep`` rewrites it per run).
"""
from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import sumolib

ROOT = Path(__file__).resolve().parents[1]
"""Repository root."""
SCENARIOS = ROOT / "scenarios"
"""Where the scenarios go."""
NETWORKS = ROOT / "networks"
"""Where the networks are (built by tools/build_networks.py)."""

VEH_LENGTH = 5.0
"""Vehicle length [m] of every type."""
MIN_GAP = 2.0
"""SUMO minGap [m] of every type (= IDM s0)."""
IDM_V0, IDM_T, IDM_S0, IDM_A, IDM_B, IDM_DELTA = 30.0, 1.5, 2.0, 1.0, 1.5, 4.0
"""Parameters of models/idm.pt and SUMO's IDM types [m/s, s, m, m/s^2, m/s^2, -]."""

KIDL_TYPE_ATTRS = (f'length="{VEH_LENGTH:g}" minGap="{MIN_GAP:g}" maxSpeed="{IDM_V0:g}" '
                   f'accel="2.6" decel="4.5" emergencyDecel="9" carFollowModel="IDM" '
                   f'tau="{IDM_T:g}" delta="{IDM_DELTA:g}" speedFactor="1" speedDev="0"')
"""Attributes shared by the KIDL vTypes (accel/decel are the runtime's clip bounds)."""
FREEWAY_KIDL_TYPE_ATTRS = (f'length="{VEH_LENGTH:g}" minGap="{MIN_GAP:g}" '
                           f'maxSpeed="{IDM_V0:g}" accel="2.6" decel="4.5" emergencyDecel="9" '
                           f'carFollowModel="Krauss" sigma="0" tau="1" speedFactor="1" '
                           f'speedDev="0"')
"""KIDL vTypes on the freeways: SUMO's model is Krauss (sigma 0, tau 1 s), whose safe speed is a
pure collision bound: where the runtime lets SUMO's safe speed back a KIDL vehicle up (merge
edges, lane ends, the ``sumo-safe`` failsafe) it steps in only when a command is unsafe, not
whenever IDM would drive slower. The freeway types carry no ``kidl.failsafe`` param: the
whole-domain models drive them alone (failsafe ``none``)."""


def idm_type_attrs(speed_dev: float) -> str:
    """Attributes of a SUMO-IDM vType with models/idm.pt's parameters."""
    return (f'length="{VEH_LENGTH:g}" minGap="{IDM_S0:g}" maxSpeed="{IDM_V0:g}" '
            f'accel="{IDM_A:g}" decel="{IDM_B:g}" emergencyDecel="9" carFollowModel="IDM" '
            f'tau="{IDM_T:g}" delta="{IDM_DELTA:g}" speedFactor="1" speedDev="{speed_dev:g}"')


def kidl_type(tid: str, model: str = "default", vclass: str = "passenger",
              color: str = "1,0,0", probability: float | None = None,
              freeway: bool = False) -> str:
    """A KIDL vType element driven by ``model`` (see the runtime's model-name rules).

    ``freeway``: Krauss (sigma 0) as SUMO's model of the vType (the runtime's backstop at merge
    edges and lane ends), no failsafe param: the model drives alone (failsafe ``none``)."""
    prob = f' probability="{probability:g}"' if probability is not None else ""
    attrs = FREEWAY_KIDL_TYPE_ATTRS if freeway else KIDL_TYPE_ATTRS
    return (f'        <vType id="{tid}" vClass="{vclass}" {attrs} color="{color}"'
            f'{prob}>\n'
            f'            <param key="kidl.model" value="{model}"/>\n'
            f'        </vType>')


def idm_type(tid: str, vclass: str = "passenger", speed_dev: float = 0.0,
             probability: float | None = None, color: str = "0,0.4,1") -> str:
    """A SUMO-IDM vType element."""
    prob = f' probability="{probability:g}"' if probability is not None else ""
    return (f'        <vType id="{tid}" vClass="{vclass}" {idm_type_attrs(speed_dev)} '
            f'color="{color}"{prob}/>')


def sumocfg(net: str, routes: str | list[str], end: float, comment: str, *,
            check_junctions: bool = False, writer: str = "tools/build_scenarios.py") -> str:
    """A .sumocfg text (paths relative to the config's folder; step 0.1 s, ballistic).
    ``check_junctions``: SUMO counts collisions inside junctions too (the runtime always asks
    for it; this puts it into the file for plain ``sumo`` runs)."""
    routes = routes if isinstance(routes, str) else ",".join(routes)
    junctions = ('        <collision.check-junctions value="true"/>\n' if check_junctions
                 else "")
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- {comment} Written by {writer}. -->
<configuration>
    <input>
        <net-file value="{net}"/>
        <route-files value="{routes}"/>
    </input>
    <time>
        <begin value="0"/>
        <end value="{end:g}"/>
        <step-length value="0.1"/>
    </time>
    <processing>
        <step-method.ballistic value="true"/>
        <collision.action value="warn"/>
{junctions}        <time-to-teleport value="300"/>
    </processing>
    <report>
        <no-step-log value="true"/>
    </report>
</configuration>
"""


@dataclass(frozen=True)
class RingSpot:
    """A position on a ring: edge index in the loop route and position on that edge [m]."""

    edge_index: int
    pos: float


def ring_spots(net_file: Path, n: int) -> tuple[list[str], list[RingSpot], float]:
    """Edge ids of the loop, ``n`` evenly spaced positions, and the loop length [m].

    Positions that would fall on an internal junction lane (0.1 m long) are moved to the start
    of the next edge, so spacings stay within 0.11 m of equal.
    """
    net = sumolib.net.readNet(str(net_file), withInternal=True)
    edges = sorted((e for e in net.getEdges(withInternal=False)),
                   key=lambda e: int(e.getID().rsplit("_", 1)[1]))
    segs: list[tuple[int | None, float]] = []  # (edge index or None for internal, length)
    for k, e in enumerate(edges):
        segs.append((k, e.getLength()))
        nxt = edges[(k + 1) % len(edges)]
        conn = e.getConnections(nxt)
        via = conn[0].getViaLaneID() if conn else ""
        if via:
            segs.append((None, net.getLane(via).getLength()))
    total = sum(length for _, length in segs)
    spots: list[RingSpot] = []
    for i in range(n):
        d = i * total / n
        acc = 0.0
        for j, (k, length) in enumerate(segs):
            if d < acc + length:
                if k is None:
                    nk = segs[(j + 1) % len(segs)][0]
                    spots.append(RingSpot(int(nk), 0.0))
                else:
                    spots.append(RingSpot(k, round(d - acc, 3)))
                break
            acc += length
    return [e.getID() for e in edges], spots, total


def ring_routes(net_name: str, n: int, type_block: str, veh_type: str, repeat: int,
                comment: str) -> str:
    """Route file: one looping route (``repeat``), ``n`` vehicles evenly spaced, standing."""
    edge_ids, spots, total = ring_spots(NETWORKS / f"{net_name}.net.xml", n)
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f"<!-- {comment} Loop {total:.2f} m, spacing {total / n:.3f} m. "
             "Written by tools/build_scenarios.py. -->",
             "<routes>", type_block,
             f'    <route id="loop" edges="{" ".join(edge_ids)}" repeat="{repeat}"/>']
    for i, sp in enumerate(spots):
        lines.append(f'    <vehicle id="v{i:02d}" type="{veh_type}" route="loop" depart="0" '
                     f'departEdge="{sp.edge_index}" departPos="{sp.pos:.3f}" departSpeed="0" '
                     f'departLane="0"/>')
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def idm_equilibrium_gap(v: float) -> float:
    """Net equilibrium gap [m] of models/idm.pt at speed ``v`` [m/s]."""
    return (IDM_S0 + v * IDM_T) / math.sqrt(1.0 - (v / IDM_V0) ** IDM_DELTA)


def platoon_routes(n: int = 100, v_e: float = 20.0, front: float = 4500.0) -> str:
    """100 vehicles on the straight road at models/idm.pt's equilibrium for ``v_e`` [m/s].

    ``veh000`` leads: a SUMO vehicle holding ``v_e`` (maxSpeed = v_e); the other 99 are KIDL.
    """
    gap = idm_equilibrium_gap(v_e)
    spacing = gap + VEH_LENGTH
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f"<!-- Platoon of {n} vehicles at {v_e:g} m/s, net gap {gap:.3f} m (the equilibrium "
             "of models/idm.pt; `kidl-sumo platoon` writes its own route with the model's own "
             "equilibrium gap). Written by tools/build_scenarios.py. -->",
             "<routes>",
             _dedent(kidl_type("kidl")),
             f'    <vType id="leader" vClass="passenger" length="{VEH_LENGTH:g}" '
             f'minGap="{MIN_GAP:g}" maxSpeed="{v_e:g}" accel="2.6" decel="4.5" '
             f'emergencyDecel="9" sigma="0" speedFactor="1" speedDev="0" color="1,1,0"/>',
             '    <route id="road" edges="road"/>']
    for i in range(n):
        lines.append(f'    <vehicle id="veh{i:03d}" type="{"leader" if i == 0 else "kidl"}" '
                     f'route="road" depart="0" departPos="{front - i * spacing:.3f}" '
                     f'departSpeed="{v_e:g}" departLane="0"/>')
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def _dedent(block: str) -> str:
    return block.replace("        <vType", "    <vType").replace(
        "            <param", "        <param").replace("        </vType>", "    </vType>")


def freeway_types(kidl_share: float) -> str:
    """Two vTypeDistributions: ``mix`` (passenger) and ``mix_hov`` (HOV), KIDL share given."""
    out = []
    for dist, vclass, suffix in (("mix", "passenger", ""), ("mix_hov", "hov", "_hov")):
        out.append(f'    <vTypeDistribution id="{dist}">')
        out.append(kidl_type(f"kidl{suffix}", vclass=vclass, probability=kidl_share,
                             freeway=True))
        out.append(idm_type(f"idm{suffix}", vclass=vclass, speed_dev=0.1,
                            probability=1.0 - kidl_share))
        out.append("    </vTypeDistribution>")
    return "\n".join(out)


PROFILES = (("kidl_cautious", "kidl-cautious", "0,0.8,0"), ("kidl_normal", "kidl", "1,0,0"),
            ("kidl_aggressive", "kidl-aggressive", "1,0,1"))
"""Driver profiles: vType id, model name in models/, colour."""


def profile_types() -> str:
    """Distributions ``mix`` / ``mix_hov`` of the three KIDL driver profiles, 1/3 each."""
    out = []
    for dist, vclass, suffix in (("mix", "passenger", ""), ("mix_hov", "hov", "_hov")):
        out.append(f'    <vTypeDistribution id="{dist}">')
        out += [kidl_type(f"{tid}{suffix}", model, vclass=vclass, color=color,
                          probability=1 / 3, freeway=True) for tid, model, color in PROFILES]
        out.append("    </vTypeDistribution>")
    return "\n".join(out)


I80_DEMAND = {"general_lane": 1650.0, "hov_lane": 1100.0, "powell_on": 800.0}
"""I-80 demand [veh/h]: each of the 5 general lanes, the HOV lane, the Powell St on-ramp."""
US101_DEMAND = {"lane": 1750.0, "ventura_on": 1300.0, "exit_share": 0.15}
"""US-101 demand: each of the 5 lanes [veh/h], Ventura on-ramp [veh/h], and the share of
mainline and on-ramp traffic taking the Cahuenga off-ramp [-]."""


def i80_routes(kidl_share: float = 0.25, types: str | None = None,
               what: str = "KIDL share = probability of the kidl types in each "
                           "vTypeDistribution.") -> str:
    """I-80 route file: per-lane mainline flows, the HOV lane, the Powell Street on-ramp.

    ``types``: the two distributions ``mix`` and ``mix_hov`` (default: KIDL / SUMO-IDM at
    ``kidl_share``).
    """
    d = I80_DEMAND
    total = 5 * d["general_lane"] + d["hov_lane"] + d["powell_on"]
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             "<!-- I-80 Emeryville approximation, congested demand: 5 general lanes x "
             f"{d['general_lane']:g} veh/h, HOV lane {d['hov_lane']:g} veh/h, Powell St on-ramp "
             f"{d['powell_on']:g} veh/h (total {total:g}"
             f" veh/h). {what} Written by tools/build_scenarios.py. -->",
             "<routes>", types if types is not None else freeway_types(kidl_share),
             '    <route id="main" edges="i80_up i80_merge i80_main i80_down"/>',
             '    <route id="ramp" edges="powell_on i80_merge i80_main i80_down"/>']
    for lane in range(5):
        lines.append(f'    <flow id="main_{lane}" type="mix" route="main" begin="0" end="3600" '
                     f'vehsPerHour="{d["general_lane"]:g}" departLane="{lane}" '
                     'departSpeed="max" departPos="free"/>')
    lines.append(f'    <flow id="hov" type="mix_hov" route="main" begin="0" end="3600" '
                 f'vehsPerHour="{d["hov_lane"]:g}" departLane="5" departSpeed="max" '
                 'departPos="free"/>')
    lines.append(f'    <flow id="powell" type="mix" route="ramp" begin="0" end="3600" '
                 f'vehsPerHour="{d["powell_on"]:g}" departLane="0" departSpeed="max" '
                 'departPos="base"/>')
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def us101_routes(kidl_share: float = 0.25) -> str:
    """US-101 route file: mainline flows (through and exiting), Ventura on-ramp flows."""
    d = US101_DEMAND
    x = d["exit_share"]
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f"<!-- US-101 Hollywood Fwy approximation, congested demand: 5 lanes x {d['lane']:g} "
             f"veh/h, Ventura on-ramp {d['ventura_on']:g} veh/h, {x:.0%} of each leaving at the "
             "Cahuenga off-ramp. KIDL share = probability of the kidl types in the "
             "vTypeDistribution. Written by tools/build_scenarios.py. -->",
             "<routes>", freeway_types(kidl_share),
             '    <route id="through" edges="us101_up us101_s1 us101_aux us101_s3 us101_down"/>',
             '    <route id="exit" edges="us101_up us101_s1 us101_aux cahuenga_off"/>',
             '    <route id="ramp_through" edges="ventura_on us101_aux us101_s3 us101_down"/>',
             '    <route id="ramp_exit" edges="ventura_on us101_aux cahuenga_off"/>']
    for lane in range(5):
        lines.append(f'    <flow id="through_{lane}" type="mix" route="through" begin="0" '
                     f'end="3600" vehsPerHour="{d["lane"] * (1 - x):g}" departLane="{lane}" '
                     'departSpeed="max" departPos="free"/>')
    for lane in range(2):  # exiting traffic starts in the two right lanes
        lines.append(f'    <flow id="exit_{lane}" type="mix" route="exit" begin="0" end="3600" '
                     f'vehsPerHour="{5 * d["lane"] * x / 2:g}" departLane="{lane}" '
                     'departSpeed="max" departPos="free"/>')
    lines.append(f'    <flow id="ventura_through" type="mix" route="ramp_through" begin="0" '
                 f'end="3600" vehsPerHour="{d["ventura_on"] * (1 - x):g}" departLane="0" '
                 'departSpeed="max" departPos="base"/>')
    lines.append(f'    <flow id="ventura_exit" type="mix" route="ramp_exit" begin="0" '
                 f'end="3600" vehsPerHour="{d["ventura_on"] * x:g}" departLane="0" '
                 'departSpeed="max" departPos="base"/>')
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


RING_REPEAT = 5000
"""Loops of the ring route: 5000 x 230 m = 1,150 km, over 10 h at 30 m/s."""


def write_all(out: Path = SCENARIOS) -> list[Path]:
    """Write every scenario under ``out``; return the written files."""
    files: dict[Path, str] = {}
    ring_dir, plat_dir = out / "ring", out / "platoon"
    rel_ring = "../../networks/ring_230.net.xml"
    files[ring_dir / "ring.rou.xml"] = ring_routes(
        "ring_230", 22, _dedent(kidl_type("kidl")), "kidl", RING_REPEAT,
        "Sugiyama et al. (2008): 22 KIDL vehicles evenly spaced on the 230 m ring, standing.")
    files[ring_dir / "ring.sumocfg"] = sumocfg(rel_ring, "ring.rou.xml", 300,
                                               "Ring, 22 KIDL vehicles.")
    mixed = "\n".join(["    <vTypeDistribution id=\"mix\">",
                       kidl_type("kidl", probability=0.5),
                       idm_type("idm", probability=0.5),
                       "    </vTypeDistribution>"])
    files[ring_dir / "ring_mixed.rou.xml"] = ring_routes(
        "ring_230", 22, mixed, "mix", RING_REPEAT,
        "22 vehicles on the 230 m ring, KIDL and SUMO-IDM drawn 50/50 from vTypeDistribution "
        "'mix'.")
    files[ring_dir / "ring_mixed.sumocfg"] = sumocfg(rel_ring, "ring_mixed.rou.xml", 300,
                                                     "Ring, mixed KIDL / SUMO-IDM.")
    profiles = "\n".join(["    <vTypeDistribution id=\"profiles\">",
                          kidl_type("kidl_cautious", "kidl-cautious", color="0,0.8,0",
                                    probability=1 / 3),
                          kidl_type("kidl_normal", "kidl", probability=1 / 3),
                          kidl_type("kidl_aggressive", "kidl-aggressive", color="1,0,1",
                                    probability=1 / 3),
                          "    </vTypeDistribution>"])
    files[ring_dir / "ring_profiles.rou.xml"] = ring_routes(
        "ring_230", 22, profiles, "profiles", RING_REPEAT,
        "22 vehicles on the 230 m ring, driver profiles cautious / normal / aggressive drawn "
        "1/3 each from vTypeDistribution 'profiles'.")
    files[ring_dir / "ring_profiles.sumocfg"] = sumocfg(
        rel_ring, "ring_profiles.rou.xml", 300, "Ring, KIDL driver profiles.")
    files[ring_dir / "ring_1000.rou.xml"] = ring_routes(
        "ring_1000", 96, _dedent(kidl_type("kidl")), "kidl", RING_REPEAT // 4,
        "96 KIDL vehicles evenly spaced on the 1,000 m ring (same density as 22 on 230 m).")
    files[ring_dir / "ring_1000.sumocfg"] = sumocfg(
        "../../networks/ring_1000.net.xml", "ring_1000.rou.xml", 300, "Large ring, 96 KIDL.")
    files[plat_dir / "platoon.rou.xml"] = platoon_routes()
    files[plat_dir / "platoon.sumocfg"] = sumocfg(
        "../../networks/straight_12km.net.xml", "platoon.rou.xml", 100,
        "Platoon of 100 vehicles at equilibrium on the 12 km straight road.")
    files[out / "i80" / "i80.rou.xml"] = i80_routes()
    files[out / "i80" / "i80.sumocfg"] = sumocfg(
        "../../networks/i80.net.xml", "i80.rou.xml", 600,
        "I-80 Emeryville approximation, congested demand, 25% KIDL.")
    files[out / "i80" / "i80_profiles.rou.xml"] = i80_routes(
        types=profile_types(),
        what="All vehicles KIDL, driver profiles cautious / normal / aggressive 1/3 each "
             "(vTypeDistributions mix, mix_hov).")
    files[out / "i80" / "i80_profiles.sumocfg"] = sumocfg(
        "../../networks/i80.net.xml", "i80_profiles.rou.xml", 600,
        "I-80 Emeryville approximation, congested demand, KIDL driver profiles.")
    files[out / "us101" / "us101.rou.xml"] = us101_routes()
    files[out / "us101" / "us101.sumocfg"] = sumocfg(
        "../../networks/us101.net.xml", "us101.rou.xml", 600,
        "US-101 Los Angeles approximation, congested demand, 25% KIDL.")
    for path, text in files.items():
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return list(files)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=SCENARIOS)
    args = ap.parse_args(argv)
    for p in write_all(args.out):
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
