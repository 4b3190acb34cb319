"""Stability experiments in SUMO: the platoon test agrees with IDM's analytic criterion."""
from __future__ import annotations

import numpy as np
import pytest

from kidl_sumo.equilibrium import equilibria
from kidl_sumo.experiments import PlatoonConfig, RingConfig, run_platoon, run_ring
from kidl_sumo.idm import IDMParameters, save_idm
from kidl_sumo.model import load_model
from kidl_sumo.stringtest import leader_speed_profile, string_verdict


def _idm_margin(p: IDMParameters, v: float) -> float:
    """Analytic IDM partials at equilibrium -> f_v^2 - 2 f_s + 2 f_v f_dv."""
    s_e = (p.s0 + v * p.T) / np.sqrt(1 - (v / p.v0) ** p.delta)
    f_s = 2 * p.a * (p.s0 + v * p.T) ** 2 / s_e ** 3
    f_v = -p.a * (p.delta * v ** (p.delta - 1) / p.v0 ** p.delta
                  + 2 * (p.s0 + v * p.T) * p.T / s_e ** 2)
    f_dv = -2 * p.a * (p.s0 + v * p.T) * v / (2 * np.sqrt(p.a * p.b)) / s_e ** 2
    return f_v ** 2 - 2 * f_s + 2 * f_v * f_dv


def test_numeric_equilibria_and_margins_match_idm_closed_form(tmp_path):
    p = IDMParameters()
    model = load_model(save_idm(tmp_path / "idm.pt", p))
    for e in equilibria(model, np.array([3.0, 8.0, 15.0, 22.0])):
        s_closed = (p.s0 + e.v * p.T) / np.sqrt(1 - (e.v / p.v0) ** p.delta)
        assert e.s == pytest.approx(s_closed, rel=1e-6)
        assert model.predict(np.array([e.v]), np.array([e.s]), np.zeros(1))[0] == \
            pytest.approx(0.0, abs=1e-6)
        assert e.string_margin == pytest.approx(_idm_margin(p, e.v), abs=1e-5)


def test_leader_profile_and_verdict():
    f = leader_speed_profile(10.0)
    assert [f(0), f(6), f(9), f(12), f(50)] == pytest.approx([10, 10, 8.5, 10, 10])
    speeds = np.array([[10, 9, 10], [10, 8.9, 10], [10, 9.5, 10]])
    v = string_verdict(speeds, 10.0, tolerance=1e-3)
    assert not v.stable and v.max_difference == pytest.approx(0.1)


@pytest.mark.sumo
@pytest.mark.parametrize("params, expect_stable", [
    (IDMParameters(a=0.3, b=3.0, T=1.0), False),  # margin -0.069 at 10 m/s
    (IDMParameters(a=2.0, b=1.5, T=1.5), True),   # margin +0.148 at 10 m/s
])
def test_platoon_test_agrees_with_analytic_criterion(tmp_path, params, expect_stable):
    assert (_idm_margin(params, 10.0) > 0) == expect_stable
    path = save_idm(tmp_path / "idm.pt", params)
    rows = run_platoon(PlatoonConfig(model=path, speeds=[10.0], out=tmp_path / "out",
                                     vehicles=40, duration=60.0, plots=False))
    r = rows[0]
    assert r["stable"] is expect_stable and r["agrees"]
    assert r["collisions"] == 0 and r["min_gap"] > 0
    assert r["leader_norm"] == pytest.approx(1.5, abs=1e-6)


@pytest.mark.sumo
def test_ring_experiment_detects_stop_and_go_for_unstable_idm(tmp_path):
    path = save_idm(tmp_path / "idm.pt", IDMParameters(a=0.3, b=3.0, T=1.0))
    res = run_ring(RingConfig(model=path, out=tmp_path / "ring", duration=200.0))
    assert res["wave"] and res["collisions"] == 0
    assert (tmp_path / "ring" / "speed_std.png").exists()


# ---------------------------------------------------------------- CLI (issue 12) -----------

@pytest.mark.parametrize("speeds", [["-3"], ["10", "-3"], ["nan"], ["1"]])
def test_platoon_refuses_speeds_it_cannot_test(tmp_path, capsys, idm_model_path, speeds):
    from kidl_sumo.cli import main
    out = tmp_path / "out"
    assert main(["platoon", "--model", str(idm_model_path), "--speed", *speeds,
                 "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--speed" in err[0] and "must exceed 1.5 m/s" in err[0], err
    assert not out.exists()


@pytest.mark.sumo
def test_platoon_shows_progress_and_ring_accepts_no_progress(tmp_path, capfd, idm_model_path):
    from kidl_sumo.cli import main
    assert main(["platoon", "--model", str(idm_model_path), "--speed", "8", "10",
                 "--vehicles", "5", "--duration", "15", "--out", str(tmp_path / "p")]) == 0
    err = capfd.readouterr().err
    assert "platoon idm" in err and "2/2" in err  # the tqdm bar, on stderr
    assert main(["ring", "--model", str(idm_model_path), "--vehicles", "10", "--duration", "3",
                 "--no-progress", "--out", str(tmp_path / "r")]) == 0
    captured = capfd.readouterr()
    assert "sim s" not in captured.err and "%|" not in captured.err  # no bar
    assert (tmp_path / "r" / "ring_result.json").is_file()
