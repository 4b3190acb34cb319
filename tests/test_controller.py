"""Controller numerics: free-road rule, clipping, no backward speeds."""
from __future__ import annotations

import numpy as np
from hypothesis import given, settings, strategies as st

from kidl_sumo.controller import Failsafe, compute_step, count_interventions, model_inputs
from kidl_sumo.model import load_model
from conftest import ROOT

IDM = load_model(ROOT / "models" / "idm.pt")


def test_free_road_input_is_top_of_gap_domain():
    x = model_inputs(IDM, np.array([10.0, 10.0]), np.array([np.nan, 20.0]),
                     np.array([np.nan, 12.0]))
    np.testing.assert_array_equal(x[0], [10.0, IDM.domain.s[1], 0.0])
    np.testing.assert_array_equal(x[1], [10.0, 20.0, -2.0])  # dv = v - v_leader


@settings(max_examples=200, deadline=None)
@given(v=st.floats(0, 40), gap=st.floats(0.0, 150), vl=st.floats(0, 40),
       amax=st.floats(0.5, 5), bmax=st.floats(0.5, 9))
def test_commands_respect_bounds_and_never_go_backwards(v, gap, vl, amax, bmax):
    cmd = compute_step(IDM, np.array([v]), np.array([gap]), np.array([vl]),
                       accel_max=np.array([amax]), decel_max=np.array([bmax]),
                       max_speed=np.array([50.0]), dt=0.1)
    assert cmd.v_next[0] >= 0.0
    assert -bmax - 1e-9 <= cmd.accel[0] <= amax + 1e-9
    assert np.isfinite(cmd.raw_accel[0])


def test_stopped_vehicle_close_behind_stays_stopped():
    cmd = compute_step(IDM, np.array([0.0]), np.array([0.5]), np.array([0.0]),
                       accel_max=np.array([2.0]), decel_max=np.array([4.5]),
                       max_speed=np.array([50.0]), dt=0.1)
    assert cmd.raw_accel[0] < 0 and cmd.v_next[0] == 0.0 and cmd.accel[0] == 0.0


def test_interventions_and_failsafe_names():
    assert count_interventions(np.array([5.0, 5.0, 5.0]), np.array([5.0, 4.0, 5.0 - 1e-9])) == 1
    assert Failsafe.parse("sumo-safe") is Failsafe.SUMO_SAFE
    try:
        Failsafe.parse("magic")
    except ValueError as exc:
        assert "none" in str(exc)
    else:
        raise AssertionError("unknown failsafe accepted")


def test_kinematic_bound_only_outside_the_domain():
    from kidl_sumo.controller import KINEMATIC_STOP_GAP, kinematic_bound
    v = np.array([20.0, 20.0, 20.0])
    gap = np.array([51.0, 51.0, np.nan])
    vl = np.array([0.0, 17.0, np.nan])  # dv 20 (outside [-5, 5]), dv 3 (inside), no leader
    b = kinematic_bound(v, gap, vl, dv_max=5.0)
    assert b[0] == -(20.0 ** 2) / (2 * (51.0 - KINEMATIC_STOP_GAP))
    assert np.isinf(b[1]) and np.isinf(b[2])
    cmd = compute_step(IDM, v[:1], gap[:1], vl[:1], accel_max=np.array([2.0]),
                       decel_max=np.array([4.5]), max_speed=np.array([50.0]), dt=0.1,
                       kinematic=np.array([True]), emergency_decel=np.array([9.0]))
    assert cmd.accel[0] <= b[0] + 1e-9 or cmd.raw_accel[0] <= b[0]
