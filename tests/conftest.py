"""Shared fixtures: canonical networks, small model files, ring route builders."""
from __future__ import annotations

import json
from pathlib import Path

import pytest
import torch

from kidl_sumo.model import Domain, save_model

ROOT = Path(__file__).resolve().parents[1]
RING_NET = ROOT / "networks" / "ring_230.net.xml"


class ConstantAccel(torch.nn.Module):
    """A model that always wants the same acceleration [m/s^2]."""

    def __init__(self, a: float) -> None:
        super().__init__()
        self.a = a

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.full((x.shape[0],), self.a, dtype=x.dtype)


def write_constant_model(path: Path, a: float) -> Path:
    return save_model(ConstantAccel(a), path, name=f"const{a:g}", domain=Domain(),
                      dtype="float32")


@pytest.fixture(scope="session")
def ring_edges() -> list[tuple[str, float]]:
    import sumolib
    net = sumolib.net.readNet(str(RING_NET))
    edges = [e for e in net.getEdges() if not e.getID().startswith(":")]
    edges.sort(key=lambda e: int(e.getID().split("_")[-1]))
    return [(e.getID(), e.getLength()) for e in edges]


def write_ring_scenario(folder: Path, ring_edges: list[tuple[str, float]], *, n: int,
                        kidl_every: int, model_ref: str, end: float, name: str = "ring",
                        vtype_attrs: str = 'accel="1.0" decel="1.5" tau="1.5" delta="4"',
                        depart_speed: str = "0", net: Path = RING_NET) -> Path:
    """A ring of ``n`` evenly spaced vehicles; every ``kidl_every``-th is KIDL (0: none)."""
    folder.mkdir(parents=True, exist_ok=True)
    total = sum(L for _, L in ring_edges)
    common = (f'length="5" minGap="2" {vtype_attrs} maxSpeed="30" speedDev="0" '
              f'carFollowModel="IDM"')
    lines = ["<routes>", f'<vType id="sumo_idm" {common}/>',
             f'<vType id="kidl" {common}><param key="kidl.model" value="{model_ref}"/></vType>']
    m = len(ring_edges)
    for k in range(m):
        seq = " ".join(ring_edges[(k + j) % m][0] for j in range(m))
        lines.append(f'<route id="r{k}" edges="{seq}" repeat="100"/>')
    for i in range(n):
        d = i * total / n
        k = 0
        while d >= ring_edges[k][1] - 1e-9:
            d -= ring_edges[k][1]
            k += 1
        vtype = "kidl" if kidl_every and i % kidl_every == 0 else "sumo_idm"
        lines.append(f'<vehicle id="v{i:02d}" type="{vtype}" route="r{k}" depart="0" '
                     f'departPos="{max(d, 0.0):.3f}" departSpeed="{depart_speed}"/>')
    lines.append("</routes>")
    (folder / f"{name}.rou.xml").write_text("\n".join(lines))
    cfg = folder / f"{name}.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{net}"/>'
                   f'<route-files value="{name}.rou.xml"/></input>'
                   f'<time><end value="{end:g}"/></time></configuration>')
    return cfg


@pytest.fixture
def idm_model_path() -> Path:
    return ROOT / "models" / "idm.pt"


def read_json(path: Path) -> dict:
    return json.loads(Path(path).read_text())
