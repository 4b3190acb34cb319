"""Stability numerics: autograd derivatives, equilibria and margins against IDM's closed forms."""
from __future__ import annotations

import math

import pytest
import torch

from kidl_sumo.idm import IDMModule, IDMParameters
from kidl_sumo.model import Domain
from kidl_train.stability import (StabilityConfig, derivatives, equilibrium_derivatives,
                                  equilibrium_table, find_equilibria, local_stable,
                                  monotonicity_check, stability_report, string_margin, verdict)
from kidl_train.student import StudentConfig, StudentMLP

P = IDMParameters()


@pytest.fixture(scope="module")
def idm() -> IDMModule:
    return IDMModule(P)


def idm_equilibrium_gap(v: torch.Tensor, p: IDMParameters = P) -> torch.Tensor:
    """IDM closed form s_e = (s0 + v T) / sqrt(1 - (v/v0)^delta) [m]."""
    return (p.s0 + v * p.T) / torch.sqrt(1 - (v / p.v0) ** p.delta)


def idm_equilibrium_derivatives(v: torch.Tensor, p: IDMParameters = P
                                ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Analytic (f_v, f_s, f_dv) of IDM at (v, s_e(v), 0)."""
    s = idm_equilibrium_gap(v, p)
    s_star = p.s0 + v * p.T
    f_v = -p.a * p.delta * v ** (p.delta - 1) / p.v0 ** p.delta - 2 * p.a * s_star * p.T / s**2
    f_s = 2 * p.a * s_star**2 / s**3
    f_dv = -p.a * s_star * v / (math.sqrt(p.a * p.b) * s**2)
    return f_v, f_s, f_dv


def _student64(seed: int = 0) -> StudentMLP:
    torch.manual_seed(seed)
    m = StudentMLP(StudentConfig(hidden=[8, 8])).double()
    m.set_normalisation(torch.tensor([[0.0, 0.1, -5.0], [40.0, 100.0, 5.0]], dtype=torch.float64),
                        torch.tensor([-2.0, 2.0], dtype=torch.float64))
    return m


def test_student_gradcheck() -> None:
    """Autograd derivatives of the student agree with finite differences (float64)."""
    m = _student64()
    x = torch.tensor([[10.0, 20.0, 0.5], [25.0, 50.0, -1.0], [3.0, 4.0, 2.0]],
                     dtype=torch.float64, requires_grad=True)
    assert torch.autograd.gradcheck(m, (x,))
    # the Jacobian itself is differentiable (the losses backpropagate through it)
    assert torch.autograd.gradcheck(lambda z: derivatives(m, z, create_graph=True)[1], (x,))


def test_idm_gradcheck_and_derivatives(idm: IDMModule) -> None:
    v = torch.tensor([5.0, 12.0, 20.0, 27.0], dtype=torch.float64)
    s = idm_equilibrium_gap(v)
    x = torch.stack([v, s, torch.zeros_like(v)], -1).requires_grad_(True)
    assert torch.autograd.gradcheck(idm, (x,))
    _, jac = derivatives(idm, x)
    f_v, f_s, f_dv = idm_equilibrium_derivatives(v)
    torch.testing.assert_close(jac[:, 0], f_v)
    torch.testing.assert_close(jac[:, 1], f_s)
    torch.testing.assert_close(jac[:, 2], f_dv)


def test_equilibria_match_idm_closed_form(idm: IDMModule) -> None:
    v = torch.linspace(0.5, 29.0, 30, dtype=torch.float64)
    s_e, n_roots = find_equilibria(idm, v, (0.1, 1000.0), n_s=400, iters=60)
    torch.testing.assert_close(s_e, idm_equilibrium_gap(v), rtol=1e-9, atol=1e-9)
    assert bool((n_roots == 1).all())


def test_no_equilibrium_above_desired_speed(idm: IDMModule) -> None:
    v = torch.tensor([29.0, 30.0, 35.0], dtype=torch.float64)
    s_e, _ = find_equilibria(idm, v, (0.1, 100.0))
    assert math.isfinite(float(s_e[0])) is False  # s_e(29) ~ 79/sqrt(1-0.87) > 100 m
    assert bool(torch.isnan(s_e).all())


def test_idm_string_margin_analytic(idm: IDMModule) -> None:
    v = torch.linspace(1.0, 25.0, 13, dtype=torch.float64)
    s = idm_equilibrium_gap(v)
    f_v, f_s, f_dv = equilibrium_derivatives(idm, v, s)
    a_v, a_s, a_dv = idm_equilibrium_derivatives(v)
    expect = a_v**2 - 2 * a_s + 2 * a_v * a_dv
    torch.testing.assert_close(string_margin(f_v, f_s, f_dv), expect)
    assert bool(local_stable(f_v, f_s, f_dv).all())


def test_idm_report_and_known_instability(idm: IDMModule) -> None:
    """IDM with a=1, b=1.5 is string unstable at low speeds and stable near v0 (known)."""
    dom = Domain(v=(0.0, 40.0), s=(0.1, 200.0), dv=(-5.0, 5.0))
    rep = stability_report(idm, dom, StabilityConfig(n_v=41, n_mono=11))
    assert rep["monotonicity_violation_share"] == 0.0
    assert rep["local_stable"] is True
    assert rep["string_stable"] is False
    eq = rep["equilibria"]
    assert all(e["v"] < P.v0 for e in eq)
    margins = {round(e["v"]): e["string_margin"] for e in eq}
    assert margins[5] < 0 < margins[28]
    assert rep["min_string_margin"] == min(e["string_margin"] for e in eq)
    assert "string unstable" in verdict(rep)
    for e in eq:
        want = float(idm_equilibrium_gap(torch.tensor(e["v"], dtype=torch.float64)))
        assert e["s"] == pytest.approx(want, rel=1e-6)


class _ParamIDM(torch.nn.Module):
    """IDM with a learnable time headway T [s] (for the implicit-gradient check)."""

    def __init__(self, T: float) -> None:
        super().__init__()
        self.T = torch.nn.Parameter(torch.tensor(T, dtype=torch.float64))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        v, s, dv = x[:, 0], x[:, 1], x[:, 2]
        s_star = P.s0 + v * self.T + v * dv / (2 * math.sqrt(P.a * P.b))
        return P.a * (1 - (v / P.v0) ** P.delta - (s_star / s) ** 2)


def _margin_at_equilibrium(m: torch.nn.Module, v: torch.Tensor, implicit: bool) -> torch.Tensor:
    s_e, _ = find_equilibria(m, v, (0.1, 500.0), n_s=200, iters=80)
    f_v, f_s, f_dv = equilibrium_derivatives(m, v, s_e, create_graph=True, implicit=implicit)
    return string_margin(f_v, f_s, f_dv)


def test_implicit_equilibrium_gradient_matches_finite_difference() -> None:
    v = torch.tensor([8.0, 20.0], dtype=torch.float64)
    m = _ParamIDM(1.5)
    g_impl = torch.autograd.grad(_margin_at_equilibrium(m, v, True).sum(), m.T)[0]
    g_fixed = torch.autograd.grad(_margin_at_equilibrium(m, v, False).sum(), m.T)[0]
    h = 1e-5
    with torch.no_grad():
        m.T += h
    up = _margin_at_equilibrium(m, v, False).sum().detach()
    with torch.no_grad():
        m.T -= 2 * h
    down = _margin_at_equilibrium(m, v, False).sum().detach()
    fd = (up - down) / (2 * h)
    assert float(g_impl) == pytest.approx(float(fd), rel=1e-4)
    assert abs(float(g_fixed) - float(fd)) > 1e-3 * abs(float(fd))  # s_e matters


class _Decreasing(torch.nn.Module):
    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return -0.1 * x[:, 1] + 0.2 * x[:, 2] * (x[:, 0] > 20).to(x.dtype)


def test_monotonicity_check_counts_violations(idm: IDMModule) -> None:
    dom = Domain()
    assert monotonicity_check(idm, dom, n=9)["monotonicity_violation_share"] == 0.0
    res = monotonicity_check(_Decreasing(), dom, n=11)
    assert res["monotonicity_violation_share"] == 1.0
    assert res["share_f_s_negative"] == 1.0
    assert res["share_f_dv_positive"] == pytest.approx(5 / 11)  # v in {24, 28, 32, 36, 40}
    assert res["monotonicity_grid_points"] == 11**3


def test_equilibrium_table_keys() -> None:
    m = _student64(3)
    rows = equilibrium_table(m, Domain(), StabilityConfig(n_v=5))
    for r in rows:
        assert {"v", "s", "f_v", "f_s", "f_dv", "string_margin", "local_stable"} <= set(r)


def test_plots(tmp_path, idm: IDMModule) -> None:
    from kidl_train.stability_plots import plot_margins_overlay, plot_stability, plot_theta_sweep

    rep = stability_report(idm, Domain(), StabilityConfig(n_v=21, n_mono=5))
    paths = plot_stability(rep, tmp_path, "idm")
    paths.append(plot_margins_overlay({"idm": rep}, tmp_path / "overlay.png"))
    paths.append(plot_theta_sweep([0, 1], [0.2, 0.3], [-0.1, 0.02], tmp_path / "sw.png", 1.0))
    for p in paths:
        assert p.stat().st_size > 1000
        assert p.read_bytes()[:4] == b"\x89PNG"
