"""Stability numerics for car-following models ``a = f(v, s, dv)`` (pure numerics, no I/O).

Conventions (the model contract): ``v`` follower speed [m/s], ``s`` net gap [m],
``dv = v - v_leader`` approach rate [m/s], ``a`` acceleration [m/s^2]. Partial derivatives
``f_v``, ``f_s``, ``f_dv`` are taken with the other two inputs held fixed; so ``f_dv`` is the
derivative with respect to the approach rate (a rational driver has ``f_dv < 0``).

Linearising a platoon around an equilibrium ``(v_e, s_e, 0)`` with speed disturbances
``u_n`` gives ``u_n'' = f_s (u_{n-1} - u_n) + (f_v + f_dv) u_n' - f_dv u_{n-1}'``, hence

* local stability (paper, after Treiber & Kesting): ``f_v + f_dv < 0`` and ``f_s > 0``;
* string stability (low-frequency limit of ``|G(i w)| <= 1``):
  ``f_v^2 - 2 f_s + 2 f_v f_dv > 0`` -- the *string margin* [1/s^2], exactly the paper's
  criterion with its ``Delta v`` read as the approach rate (its monotonicity rule
  ``f_dv < 0`` fixes that reading).

Equilibria ``f(v_e, s_e, 0) = 0`` are found for a grid of ``v_e`` by a batched grid search over
``s`` (geometric grid over the gap domain) for the first sign change from negative to
positive, refined by bisection. :func:`equilibrium_derivatives` re-evaluates the derivatives
at the found ``s_e`` and, with ``implicit=True``, lets gradients flow through ``s_e`` by the
implicit function theorem (one Newton step with a detached slope: the value stays ``s_e``,
the gradient is ``-da/dtheta / f_s``).
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any, Callable

import numpy as np
import torch

from kidl_sumo.model import Domain

Model = Callable[[torch.Tensor], torch.Tensor]
"""Anything mapping ``x[N, 3] = [v, s, dv]`` to ``a[N]`` (nn.Module or TorchScript)."""


@dataclass
class StabilityConfig:
    """Grids used by the stability checks."""

    n_v: int = 81  # equilibrium speeds v_e, evenly spaced over the v domain
    v_eq_min: float | None = None  # lowest v_e [m/s]; None: the domain's lower bound
    n_s_search: int = 400  # geometric s grid for the equilibrium grid search
    bisection_iters: int = 40  # refinement steps (float32 reaches its resolution well before)
    n_mono: int = 41  # dense monotonicity grid: n_mono^3 points over the domain
    mono_tol: float = 0.0  # a derivative counts as violating when beyond this [m/s^2 per unit]


def model_dtype(model: Model) -> torch.dtype:
    """Floating dtype of a module's parameters or buffers (float32 if it has none)."""
    if isinstance(model, torch.nn.Module):
        for t in list(model.parameters()) + list(model.buffers()):
            if t.is_floating_point():
                return t.dtype
    return torch.float32


def derivatives(model: Model, x: torch.Tensor, create_graph: bool = False
                ) -> tuple[torch.Tensor, torch.Tensor]:
    """``(a[N], J[N, 3])`` with ``J = [f_v, f_s, f_dv]`` at rows ``x = [v, s, dv]``.

    With ``create_graph=True`` the derivatives stay differentiable (for training losses), also
    with respect to ``x`` itself when ``x`` requires grad.
    Rows are independent, so one backward pass of ``a.sum()`` gives every row's gradient.
    """
    if not (create_graph and x.requires_grad):
        x = x.detach().clone().requires_grad_(True)
    with torch.enable_grad():
        a = model(x)
        (jac,) = torch.autograd.grad(a.sum(), x, create_graph=create_graph)
    return a, jac


def string_margin(f_v: torch.Tensor, f_s: torch.Tensor, f_dv: torch.Tensor) -> torch.Tensor:
    """String-stability margin ``f_v^2 - 2 f_s + 2 f_v f_dv`` [1/s^2]; > 0 is string stable."""
    return f_v * f_v - 2.0 * f_s + 2.0 * f_v * f_dv


def local_stable(f_v: torch.Tensor, f_s: torch.Tensor, f_dv: torch.Tensor) -> torch.Tensor:
    """Local stability at an equilibrium: ``f_v + f_dv < 0`` and ``f_s > 0`` (bool tensor)."""
    return (f_v + f_dv < 0) & (f_s > 0)


def s_search_grid(s_range: tuple[float, float], n: int, dtype: torch.dtype = torch.float64
                  ) -> torch.Tensor:
    """Geometric grid of ``n`` gaps [m] over ``s_range`` (denser at small gaps)."""
    lo, hi = float(s_range[0]), float(s_range[1])
    lo = max(lo, 1e-3)
    return torch.logspace(math.log10(lo), math.log10(hi), n, dtype=dtype)


@torch.no_grad()
def find_equilibria(model: Model, v_e: torch.Tensor, s_range: tuple[float, float],
                    n_s: int = 400, iters: int = 40) -> tuple[torch.Tensor, torch.Tensor]:
    """Equilibrium gaps ``s_e`` [m] with ``f(v_e, s_e, 0) = 0`` for each speed in ``v_e`` [m/s].

    Returns ``(s_e, n_roots)``: ``s_e`` is NaN where ``f(v_e, ., 0)`` has no sign change from
    negative to positive in ``s_range`` (e.g. ``v_e`` above the desired speed); otherwise the
    smallest such root, refined by bisection. ``n_roots`` counts the sign changes from - to +
    (more than one means the model is not monotone in ``s`` along that speed).
    """
    dtype = v_e.dtype
    s_grid = s_search_grid(s_range, n_s, dtype)
    nv = v_e.shape[0]
    vv = v_e[:, None].expand(nv, n_s)
    ss = s_grid[None, :].expand(nv, n_s)
    x = torch.stack([vv, ss, torch.zeros_like(vv)], dim=-1).reshape(-1, 3)
    a = model(x).reshape(nv, n_s)
    neg = a < 0
    up = neg[:, :-1] & ~neg[:, 1:]  # sign change from - to + between j and j+1
    n_roots = up.sum(1)
    has = n_roots > 0
    j = torch.argmax(up.to(torch.int8), dim=1)  # first True (0 where none; masked below)
    lo = s_grid[j].clone()
    hi = s_grid[torch.clamp(j + 1, max=n_s - 1)].clone()
    zeros = torch.zeros_like(v_e)
    for _ in range(iters):
        mid = 0.5 * (lo + hi)
        am = model(torch.stack([v_e, mid, zeros], dim=-1))
        go_up = am < 0
        lo = torch.where(go_up, mid, lo)
        hi = torch.where(go_up, hi, mid)
    s_e = 0.5 * (lo + hi)
    s_e = torch.where(has, s_e, torch.full_like(s_e, float("nan")))
    return s_e, n_roots


def equilibrium_derivatives(model: Model, v_e: torch.Tensor, s_e: torch.Tensor,
                            create_graph: bool = False, implicit: bool = False
                            ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """``(f_v, f_s, f_dv)`` at the equilibria ``(v_e, s_e, 0)`` (rows with finite ``s_e``).

    ``s_e`` is treated as a constant; with ``implicit=True`` (and ``create_graph``) one Newton
    step ``s = s_e - f(v_e, s_e, 0) / stopgrad(f_s)`` makes the result differentiable through the
    equilibrium's dependence on the model parameters as well.
    """
    v_e = v_e.detach()
    s_e = s_e.detach()
    zeros = torch.zeros_like(v_e)
    if implicit and create_graph:
        a0, jac0 = derivatives(model, torch.stack([v_e, s_e, zeros], -1), create_graph=True)
        slope = jac0[:, 1].detach().clamp_min(1e-4)
        s_new = s_e - a0 / slope
        x = torch.stack([v_e, s_new, zeros], -1)
        with torch.enable_grad():
            if not x.requires_grad:
                x = x.requires_grad_(True)
            a = model(x)
            (jac,) = torch.autograd.grad(a.sum(), x, create_graph=True)
    else:
        _, jac = derivatives(model, torch.stack([v_e, s_e, zeros], -1),
                             create_graph=create_graph)
    return jac[:, 0], jac[:, 1], jac[:, 2]


def monotonicity_check(model: Model, domain: Domain, n: int = 41, tol: float = 0.0,
                       chunk: int = 65536) -> dict[str, Any]:
    """Share of a dense ``n^3`` grid over ``domain`` with ``f_s < -tol`` or ``f_dv > tol``.

    Also reports the share with ``f_v > tol`` (not part of the verdict: the paper's penalty
    weight for ``v`` is 0) and the worst derivative values found.
    """
    dtype = model_dtype(model)
    grid = torch.from_numpy(domain.grid(n)).to(dtype)
    bad_s = bad_dv = bad_v = bad_any = 0
    worst_s = math.inf
    worst_dv = -math.inf
    for i in range(0, grid.shape[0], chunk):
        _, jac = derivatives(model, grid[i:i + chunk])
        jac = jac.detach()
        vs = jac[:, 1] < -tol
        vd = jac[:, 2] > tol
        bad_s += int(vs.sum())
        bad_dv += int(vd.sum())
        bad_v += int((jac[:, 0] > tol).sum())
        bad_any += int((vs | vd).sum())
        worst_s = min(worst_s, float(jac[:, 1].min()))
        worst_dv = max(worst_dv, float(jac[:, 2].max()))
    total = int(grid.shape[0])
    return {
        "monotonicity_violation_share": bad_any / total,
        "monotonicity_grid_points": total,
        "monotonicity_grid_per_axis": n,
        "share_f_s_negative": bad_s / total,
        "share_f_dv_positive": bad_dv / total,
        "share_f_v_positive": bad_v / total,
        "min_f_s": worst_s,
        "max_f_dv": worst_dv,
    }


def equilibrium_speeds(domain: Domain, n_v: int, v_min: float | None = None,
                       dtype: torch.dtype = torch.float32) -> torch.Tensor:
    """``n_v`` equilibrium speeds [m/s] evenly spaced from ``v_min`` (default domain low) up."""
    lo = domain.v[0] if v_min is None else float(v_min)
    return torch.linspace(lo, domain.v[1], n_v, dtype=dtype)


def equilibrium_table(model: Model, domain: Domain, config: StabilityConfig | None = None
                      ) -> list[dict[str, Any]]:
    """Equilibria along ``v_e`` with their derivatives, margins and local-stability flags."""
    cfg = config or StabilityConfig()
    dtype = model_dtype(model)
    v_e = equilibrium_speeds(domain, cfg.n_v, cfg.v_eq_min, dtype)
    s_e, n_roots = find_equilibria(model, v_e, domain.s, cfg.n_s_search, cfg.bisection_iters)
    ok = torch.isfinite(s_e)
    rows: list[dict[str, Any]] = []
    if not bool(ok.any()):
        return rows
    f_v, f_s, f_dv = equilibrium_derivatives(model, v_e[ok], s_e[ok])
    margin = string_margin(f_v, f_s, f_dv)
    loc = local_stable(f_v, f_s, f_dv)
    for i, (v, s, nr) in enumerate(zip(v_e[ok].tolist(), s_e[ok].tolist(),
                                       n_roots[ok].tolist())):
        rows.append({
            "v": float(v), "s": float(s),
            "f_v": float(f_v[i]), "f_s": float(f_s[i]), "f_dv": float(f_dv[i]),
            "string_margin": float(margin[i]),
            "local_stable": bool(loc[i]),
            "time_headway": float(s / v) if v > 0 else None,
            "n_roots": int(nr),
        })
    return rows


def stability_report(model: Model, domain: Domain, config: StabilityConfig | None = None
                     ) -> dict[str, Any]:
    """The ``stability`` dict of the model card (see ``kidl_sumo.model.stability_schema``).

    Keys: monotonicity_violation_share, monotonicity_grid_points, local_stable, string_stable,
    min_string_margin, v_min_string_margin, equilibria (list of {v, s, f_v, f_s, f_dv,
    string_margin, ...}), plus the grids used and the speeds without an equilibrium.
    """
    cfg = config or StabilityConfig()
    mono = monotonicity_check(model, domain, cfg.n_mono, cfg.mono_tol)
    eq = equilibrium_table(model, domain, cfg)
    v_all = equilibrium_speeds(domain, cfg.n_v, cfg.v_eq_min, torch.float64).tolist()
    v_found = {round(e["v"], 6) for e in eq}
    no_eq = [float(v) for v in v_all if round(v, 6) not in v_found]
    report: dict[str, Any] = dict(mono)
    if eq:
        margins = np.array([e["string_margin"] for e in eq])
        k = int(np.argmin(margins))
        report.update({
            "local_stable": bool(all(e["local_stable"] for e in eq)),
            "string_stable": bool(np.all(margins > 0)),
            "min_string_margin": float(margins[k]),
            "v_min_string_margin": float(eq[k]["v"]),
            "string_stable_share": float(np.mean(margins > 0)),
            "multiple_equilibria_speeds": [e["v"] for e in eq if e["n_roots"] > 1],
        })
    else:
        report.update({"local_stable": False, "string_stable": False,
                       "min_string_margin": None, "v_min_string_margin": None,
                       "string_stable_share": 0.0, "multiple_equilibria_speeds": []})
    report["monotone"] = mono["monotonicity_violation_share"] == 0.0
    report["equilibria"] = eq
    report["speeds_without_equilibrium"] = no_eq
    report["criteria"] = {
        "local": "f_v + f_dv < 0 and f_s > 0 at the equilibrium",
        "string": "f_v^2 - 2 f_s + 2 f_v f_dv > 0 (dv = v - v_leader)",
        "monotonicity": "f_s >= 0 and f_dv <= 0 on the grid",
    }
    report["config"] = asdict(cfg)
    return report


def verdict(report: dict[str, Any]) -> str:
    """One-line stability verdict of a report: monotone / local / string stability."""
    parts = ["monotone" if report.get("monotone") else
             f"non-monotone ({100 * report['monotonicity_violation_share']:.2f}% of grid)"]
    parts.append("locally stable" if report.get("local_stable") else "not locally stable")
    if report.get("string_stable"):
        parts.append("string stable")
    else:
        parts.append(f"string unstable at {100 * (1 - report.get('string_stable_share', 0)):.0f}%"
                     " of equilibria")
    return ", ".join(parts)


__all__ = [
    "Model", "StabilityConfig", "model_dtype", "derivatives", "string_margin", "local_stable",
    "s_search_grid", "find_equilibria", "equilibrium_derivatives", "monotonicity_check",
    "equilibrium_speeds", "equilibrium_table", "stability_report", "verdict",
]
