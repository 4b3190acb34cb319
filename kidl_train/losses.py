"""KIDL training loss ``L = MSE + theta_mon * C_mon + theta_str * C_str`` (paper, eq. loss).

* ``C_mon = mean over points of (d_v relu(f_v) + d_s relu(eps - f_s) + d_dv relu(f_dv + eps))``
  from autograd derivatives (paper: weights d_v 0, d_s 1, d_dv 1; theta_mon 5000; eps 0).
  Per the project's measured lessons it is applied at the training samples *and* at points
  drawn uniformly over the whole domain (fresh each step), since the samples alone leave
  6-8% of a dense grid non-monotone.
* ``C_str = max(0, target - min over equilibria of (f_v^2 - 2 f_s + 2 f_v f_dv))`` [1/s^2]
  (paper: target 0, theta_str 0.9). A positive ``target`` (default 0.01) leaves a robust
  margin; ``str_reduction="min+mean"`` adds the mean hinge over all equilibria so that every
  equilibrium below the target gets a gradient, not only the worst one.

Units: accelerations [m/s^2], ``f_v``/``f_dv`` [1/s], ``f_s`` [1/s^2].
"""
from __future__ import annotations

from dataclasses import dataclass, field

import torch

from kidl_sumo.model import Domain

from .stability import Model, equilibrium_derivatives, find_equilibria, string_margin

STR_REDUCTIONS = ("min", "mean", "min+mean")
"""How C_str reduces the margins of the equilibria: the paper's min, the mean hinge, or both."""


@dataclass
class LossConfig:
    """Weights and sampling of the stability terms (defaults: the paper, plus our lessons)."""

    theta_mon: float = 5000.0  # weight of C_mon [-]
    mon_weights: list[float] = field(default_factory=lambda: [0.0, 1.0, 1.0])  # d_v, d_s, d_dv
    mon_eps: float = 1e-3  # hinge offset: penalise f_s < eps and f_dv > -eps (paper: 0)
    mon_at_samples: bool = True  # apply C_mon at the training samples (paper)
    mon_domain_points: int = 2048  # plus this many uniform points over the domain per step
    mon_boundary_share: float = 0.25  # share of those put on the domain's faces
    theta_str: float = 0.9  # weight of C_str [s^2 m/s^2 ...] (paper 0.9)
    str_target: float = 0.01  # penalise margins below this [1/s^2] (paper: 0)
    str_reduction: str = "min+mean"  # one of STR_REDUCTIONS (paper: min)
    eq_n_v: int = 41  # equilibrium speeds per step (evenly spaced over the v domain)
    eq_v_min: float | None = None  # lowest equilibrium speed [m/s]; None: domain low
    eq_jitter: bool = True  # shift the v_e grid randomly within a cell each step
    eq_n_s: int = 64  # geometric s grid of the equilibrium search (ratio ~1.11 per cell)
    eq_iters: int = 14  # bisection steps (cell / 2^14; the implicit Newton step refines it)
    eq_implicit: bool = True  # differentiate through s_e (implicit function theorem)

    def __post_init__(self) -> None:
        if self.str_reduction not in STR_REDUCTIONS:
            raise ValueError(f"str_reduction {self.str_reduction!r} not in {STR_REDUCTIONS}")
        if len(self.mon_weights) != 3:
            raise ValueError("mon_weights needs three values (v, s, dv)")


def uniform_domain_points(domain: Domain, n: int, generator: torch.Generator | None = None,
                          dtype: torch.dtype = torch.float32, boundary_share: float = 0.0
                          ) -> torch.Tensor:
    """``n`` rows ``[v, s, dv]`` drawn uniformly over ``domain``; a ``boundary_share`` of them
    has one random coordinate moved onto the domain's lower or upper bound (the faces, where
    the dense check grid has points but uniform draws almost never land)."""
    lo = torch.tensor(domain.lower, dtype=dtype)
    hi = torch.tensor(domain.upper, dtype=dtype)
    u = torch.rand(n, 3, generator=generator, dtype=dtype)
    nb = int(round(boundary_share * n))
    if nb > 0:
        rows = torch.arange(nb)
        cols = torch.randint(0, 3, (nb,), generator=generator)
        u[rows, cols] = torch.randint(0, 2, (nb,), generator=generator).to(dtype)
    return lo + u * (hi - lo)


def monotonicity_penalty(jac: torch.Tensor, weights: list[float], eps: float = 0.0
                         ) -> torch.Tensor:
    """Paper's C_mon from derivatives ``jac[N, 3] = [f_v, f_s, f_dv]`` (mean over rows)."""
    w_v, w_s, w_dv = (float(w) for w in weights)
    pen = torch.zeros((), dtype=jac.dtype)
    if w_v:
        pen = pen + w_v * torch.relu(jac[:, 0]).mean()
    if w_s:
        pen = pen + w_s * torch.relu(eps - jac[:, 1]).mean()
    if w_dv:
        pen = pen + w_dv * torch.relu(jac[:, 2] + eps).mean()
    return pen


def equilibrium_grid(domain: Domain, cfg: LossConfig, generator: torch.Generator | None,
                     dtype: torch.dtype = torch.float32, jitter: bool | None = None
                     ) -> torch.Tensor:
    """Equilibrium speeds [m/s] for one loss evaluation (optionally jittered within cells)."""
    lo = domain.v[0] if cfg.eq_v_min is None else float(cfg.eq_v_min)
    hi = domain.v[1]
    n = cfg.eq_n_v
    v = torch.linspace(lo, hi, n, dtype=dtype)
    if (cfg.eq_jitter if jitter is None else jitter) and n > 1:
        step = (hi - lo) / (n - 1)
        v = (v + (torch.rand(n, generator=generator, dtype=dtype) - 0.5) * step).clamp(lo, hi)
    return v


def string_penalty(model: Model, domain: Domain, cfg: LossConfig,
                   generator: torch.Generator | None = None, jitter: bool | None = None,
                   create_graph: bool = True) -> tuple[torch.Tensor, torch.Tensor]:
    """``(C_str, min margin)`` over the equilibria of ``model`` (0 and NaN if none found)."""
    dtype = next((p.dtype for p in getattr(model, "parameters", lambda: [])()), torch.float32)
    v_e = equilibrium_grid(domain, cfg, generator, dtype, jitter)
    s_e, _ = find_equilibria(model, v_e, domain.s, cfg.eq_n_s, cfg.eq_iters)
    ok = torch.isfinite(s_e)
    if not bool(ok.any()):
        zero = torch.zeros((), dtype=dtype)
        return zero, torch.tensor(float("nan"), dtype=dtype)
    f_v, f_s, f_dv = equilibrium_derivatives(model, v_e[ok], s_e[ok], create_graph=create_graph,
                                             implicit=cfg.eq_implicit)
    margin = string_margin(f_v, f_s, f_dv)
    hinge = torch.relu(cfg.str_target - margin)
    if cfg.str_reduction == "min":
        pen = hinge.max()
    elif cfg.str_reduction == "mean":
        pen = hinge.mean()
    else:
        pen = hinge.max() + hinge.mean()
    return pen, margin.min().detach()


def kidl_loss(model: Model, x: torch.Tensor, y: torch.Tensor, cfg: LossConfig, domain: Domain,
              use_mon: bool, use_str: bool, generator: torch.Generator | None = None,
              domain_points: torch.Tensor | None = None, ramp: float = 1.0,
              weight: torch.Tensor | None = None) -> tuple[torch.Tensor, dict[str, float]]:
    """Total loss and its parts (floats: mse, c_mon, c_str, min_margin) for a batch.

    ``x[N, 3]`` rows ``[v, s, dv]``, ``y[N]`` labels [m/s^2]. ``domain_points`` overrides the
    random uniform points of C_mon (used for a fixed validation set); ``ramp`` in [0, 1]
    scales both stability weights (a warm-up ramp). ``weight[N]`` (optional) makes the MSE
    the weighted mean ``sum w (pred - y)^2 / sum w`` (per-label-set sample weights).
    """
    parts: dict[str, float] = {}
    if use_mon and cfg.theta_mon > 0:
        pts = []
        if cfg.mon_at_samples:
            pts.append(x)
        if domain_points is not None:
            pts.append(domain_points)
        elif cfg.mon_domain_points > 0:
            pts.append(uniform_domain_points(domain, cfg.mon_domain_points, generator, x.dtype,
                                             cfg.mon_boundary_share))
        xa = torch.cat(pts, 0) if pts else x
        xa = xa.detach().clone().requires_grad_(True)
        a_all = model(xa)
        (jac,) = torch.autograd.grad(a_all.sum(), xa, create_graph=True)
        pred = a_all[: x.shape[0]] if cfg.mon_at_samples else model(x)
        c_mon = monotonicity_penalty(jac, cfg.mon_weights, cfg.mon_eps)
    else:
        pred = model(x)
        c_mon = torch.zeros((), dtype=x.dtype)
    if weight is None:
        mse = torch.mean((pred - y) ** 2)
    else:
        mse = torch.sum(weight * (pred - y) ** 2) / weight.sum().clamp_min(1e-12)
    total = mse + (ramp * cfg.theta_mon * c_mon if use_mon else 0.0)
    parts["mse"] = float(mse.detach())
    parts["c_mon"] = float(c_mon.detach())
    if use_str and cfg.theta_str > 0:
        c_str, mmin = string_penalty(model, domain, cfg, generator)
        total = total + ramp * cfg.theta_str * c_str
        parts["c_str"] = float(c_str.detach())
        parts["min_margin"] = float(mmin)
    return total, parts


def wmape(pred: torch.Tensor, target: torch.Tensor) -> float:
    """Weighted MAPE ``sum |pred - target| / sum |target|`` [-].

    The paper writes ``sum a_i`` in the denominator; with accelerations of both signs that sum
    can vanish, so (as is usual for WMAPE) the absolute values are summed.
    """
    return float((pred - target).abs().sum() / target.abs().sum().clamp_min(1e-12))


__all__ = ["STR_REDUCTIONS", "LossConfig", "uniform_domain_points", "monotonicity_penalty",
           "equilibrium_grid", "string_penalty", "kidl_loss", "wmape"]
