"""Networks in networks/: built from plain XML by tools/build_networks.py, with the stated
lengths and lanes (read with sumolib)."""
from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest
import sumolib

ROOT = Path(__file__).resolve().parents[1]
NETWORKS = ROOT / "networks"


def _load_builder():
    spec = importlib.util.spec_from_file_location("build_networks",
                                                  ROOT / "tools" / "build_networks.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules["build_networks"] = mod  # dataclasses look their module up
    spec.loader.exec_module(mod)
    return mod


def _net(name: str, root: Path = NETWORKS) -> sumolib.net.Net:
    return sumolib.net.readNet(str(root / f"{name}.net.xml"), withInternal=True)


def _path_length(net: sumolib.net.Net, edges: list[str]) -> float:
    """Length [m] along lane 0-side continuations: edges plus the internal lanes between."""
    total = 0.0
    for a, b in zip(edges, edges[1:] + [None]):
        ea = net.getEdge(a)
        total += ea.getLength()
        if b is not None:
            conns = ea.getConnections(net.getEdge(b))
            via = conns[0].getViaLaneID() if conns else ""
            total += net.getLane(via).getLength() if via else 0.0
    return total


@pytest.mark.parametrize("name,length", [("ring_230", 230.0), ("ring_1000", 1000.0)])
def test_ring_loop_length_and_lanes(name: str, length: float) -> None:
    net = _net(name)
    edges = [e for e in net.getEdges(withInternal=False)]
    assert len(edges) == 8 and all(e.getLaneNumber() == 1 for e in edges)
    loop = sum(la.getLength() for e in net.getEdges(withInternal=True) for la in e.getLanes())
    assert loop == pytest.approx(length, abs=0.1)
    # closed loop: every edge continues into the next one
    for k, e in enumerate(sorted(edges, key=lambda e: int(e.getID().rsplit("_", 1)[1]))):
        nxt = net.getEdge(f"{name}_{(k + 1) % 8}")
        assert e.getConnections(nxt), f"{e.getID()} does not continue into {nxt.getID()}"


def test_straight_road_fits_a_100_vehicle_platoon() -> None:
    net = _net("straight_12km")
    road = net.getEdge("road")
    assert road.getLaneNumber() == 1
    assert road.getLength() == pytest.approx(12000.0, abs=0.5)
    assert road.getSpeed() > 30.0
    # 100 vehicles at 60 m spacing plus 100 s at 30 m/s
    assert road.getLength() >= 100 * 60.0 + 100 * 30.0


def test_i80_segment() -> None:
    net = _net("i80")
    seg = _path_length(net, ["i80_merge", "i80_main"]) + 1.5  # + half of junction m0
    assert seg == pytest.approx(500.0, abs=1.0)
    assert net.getEdge("i80_main").getLaneNumber() == 6
    assert net.getEdge("i80_merge").getLaneNumber() == 7
    assert net.getEdge("i80_up").getLength() >= 150 and net.getEdge("i80_down").getLength() >= 150
    for eid, hov in (("i80_up", 5), ("i80_merge", 6), ("i80_main", 5), ("i80_down", 5)):
        lanes = net.getEdge(eid).getLanes()
        assert not lanes[hov].allows("passenger") and lanes[hov].allows("hov")
        assert all(la.allows("passenger") for la in lanes[:hov])
    ramp = net.getEdge("powell_on")
    conns = ramp.getConnections(net.getEdge("i80_merge"))
    assert [c.getToLane().getIndex() for c in conns] == [0]
    # the acceleration lane ends: no continuation from merge lane 0
    assert not [c for c in net.getEdge("i80_merge").getOutgoing().get(net.getEdge("i80_main"), [])
                if c.getFromLane().getIndex() == 0]


def test_us101_segment() -> None:
    net = _net("us101")
    seg = _path_length(net, ["us101_s1", "us101_aux", "us101_s3"])
    assert seg == pytest.approx(640.0, abs=1.0)
    for eid in ("us101_up", "us101_s1", "us101_s3", "us101_down"):
        assert net.getEdge(eid).getLaneNumber() == 5
    aux = net.getEdge("us101_aux")
    assert aux.getLaneNumber() == 6
    on = net.getEdge("ventura_on").getConnections(aux)
    assert [c.getToLane().getIndex() for c in on] == [0]
    off = aux.getConnections(net.getEdge("cahuenga_off"))
    assert [c.getFromLane().getIndex() for c in off] == [0]


def test_build_reproduces_committed_networks(tmp_path: Path) -> None:
    bn = _load_builder()
    built = bn.build_all(tmp_path)
    assert set(built) == {"ring_230", "ring_1000", "straight_12km", "straight_20km", "i80",
                          "us101"}
    for name in built:
        new, old = _net(name, tmp_path), _net(name)
        got = {e.getID(): (e.getLaneNumber(), round(e.getLength(), 2))
               for e in new.getEdges(withInternal=True)}
        want = {e.getID(): (e.getLaneNumber(), round(e.getLength(), 2))
                for e in old.getEdges(withInternal=True)}
        assert got == want, f"{name}: rebuilt network differs from the committed one"
        assert (tmp_path / "src" / f"{name}.nod.xml").is_file()
