"""The KIDL student: a small MLP on ``[v, s, dv]`` with its input normalisation inside.

The module follows the model contract of :mod:`kidl_sumo.model`: ``forward(x[N, 3]) -> a[N]``
with columns ``v`` [m/s], ``s`` (net gap) [m], ``dv = v - v_leader`` [m/s], output the
acceleration [m/s^2]. It is TorchScript-able and float32 by default; smooth activations
(tanh by default) keep the derivatives used by the stability terms continuous.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import torch
from torch import nn

ACTIVATIONS = ("tanh", "softplus", "silu")
"""Smooth activations the student may use (ReLU is excluded: its f_s is piecewise constant)."""


@dataclass
class StudentConfig:
    """Architecture of the student MLP."""

    hidden: list[int] = field(default_factory=lambda: [64, 64])  # widths of the hidden layers
    activation: str = "tanh"  # one of ACTIVATIONS


def _activation(name: str) -> nn.Module:
    if name == "tanh":
        return nn.Tanh()
    if name == "softplus":
        return nn.Softplus()
    if name == "silu":
        return nn.SiLU()
    raise ValueError(f"activation {name!r} is not one of {ACTIVATIONS}")


class StudentMLP(nn.Module):
    """``forward(x[N, 3] = [v, s, dv]) -> a[N]`` [m/s^2].

    ``x`` is normalised with the buffers ``x_mean``/``x_std`` (set from training inputs by
    :meth:`set_normalisation`) and the network output is scaled by ``a_scale`` [m/s^2] and
    shifted by ``a_shift`` [m/s^2].
    """

    def __init__(self, config: StudentConfig | None = None) -> None:
        super().__init__()
        cfg = config or StudentConfig()
        layers: list[nn.Module] = []
        width = 3
        for h in cfg.hidden:
            layers.append(nn.Linear(width, int(h)))
            layers.append(_activation(cfg.activation))
            width = int(h)
        layers.append(nn.Linear(width, 1))
        self.net = nn.Sequential(*layers)
        self.register_buffer("x_mean", torch.zeros(3))
        self.register_buffer("x_std", torch.ones(3))
        self.register_buffer("a_shift", torch.zeros(1))
        self.register_buffer("a_scale", torch.ones(1))

    @torch.jit.ignore
    def set_normalisation(self, x: torch.Tensor, a: torch.Tensor | None = None) -> None:
        """Set input mean/std from rows ``x[N, 3]`` and output shift/scale from labels ``a``."""
        with torch.no_grad():
            self.x_mean.copy_(x.mean(0).to(self.x_mean))
            self.x_std.copy_(x.std(0).clamp_min(1e-6).to(self.x_std))
            if a is not None:
                self.a_shift.fill_(float(a.mean()))
                self.a_scale.fill_(float(a.std().clamp_min(1e-3)))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        z = (x - self.x_mean) / self.x_std
        return self.net(z).squeeze(-1) * self.a_scale + self.a_shift


def n_parameters(module: nn.Module) -> int:
    """Number of trainable parameters."""
    return sum(p.numel() for p in module.parameters() if p.requires_grad)


__all__ = ["ACTIVATIONS", "StudentConfig", "StudentMLP", "n_parameters"]
