"""The Intelligent Driver Model (Treiber et al. 2000) as a contract-following TorchScript module.

Written to match SUMO's built-in ``carFollowModel="IDM"`` (``MSCFModel_IDM``) at one internal
iteration per step: the desired gap is ``s* = s0 + max(0, v T + v dv / (2 sqrt(a b)))`` and
``acc = a (1 - (v / v0)^delta - (s* / s)^2)``, with ``s0`` = SUMO's minGap and the net gap
floored at 1e-3 m (SUMO NUMERICAL_EPS). It is the test oracle against SUMO and the fallback default model.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path

import torch

from .model import Domain, save_model

NUMERICAL_EPS = 0.001
"""SUMO's NUMERICAL_EPS, used by MSCFModel_IDM to floor the desired speed and the gap."""


@dataclass(frozen=True)
class IDMParameters:
    """IDM parameters, named as SUMO's vType attributes."""

    v0: float = 30.0  # desired speed [m/s] (SUMO: maxSpeed x speedFactor)
    T: float = 1.5  # time headway [s] (SUMO: tau)
    s0: float = 2.0  # jam distance [m] (SUMO: minGap)
    a: float = 1.0  # maximum acceleration [m/s^2] (SUMO: accel)
    b: float = 1.5  # comfortable deceleration [m/s^2] (SUMO: decel)
    delta: float = 4.0  # acceleration exponent [-] (SUMO: delta)


class IDMModule(torch.nn.Module):
    """``forward(x[N, 3] = [v, s, dv]) -> a[N]`` [m/s^2], float64."""

    def __init__(self, p: IDMParameters) -> None:
        super().__init__()
        self.v0 = float(p.v0)
        self.T = float(p.T)
        self.s0 = float(p.s0)
        self.a = float(p.a)
        self.two_sqrt_ab = float(2.0 * (p.a * p.b) ** 0.5)
        self.delta = float(p.delta)
        self.eps = NUMERICAL_EPS
        self.register_buffer("_probe", torch.zeros(1, dtype=torch.float64))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        v = x[:, 0]
        s = x[:, 1]
        dv = x[:, 2]
        s_star = self.s0 + torch.clamp(v * self.T + v * dv / self.two_sqrt_ab, min=0.0)
        gap = torch.clamp(s, min=self.eps)
        v0 = max(self.v0, self.eps)
        return self.a * (1.0 - torch.pow(v / v0, self.delta) - (s_star * s_star) / (gap * gap))


def save_idm(path: str | Path, params: IDMParameters = IDMParameters(),
             domain: Domain = Domain(v=(0.0, 60.0), s=(0.0, 1000.0), dv=(-30.0, 30.0)),
             name: str = "idm") -> Path:
    """Write an IDM model file that follows the contract, parameters in its metadata."""
    return save_model(
        IDMModule(params), path, name=name, domain=domain, dtype="float64",
        description="Intelligent Driver Model, as SUMO's MSCFModel_IDM (one iteration per step)",
        parameters=asdict(params),
    )
