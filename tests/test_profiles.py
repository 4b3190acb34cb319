"""Driver-profile numerics: the ordering check, free-road speed, on IDM profiles with known order."""
from __future__ import annotations

import numpy as np
import pytest

from kidl_sumo.idm import IDMParameters, save_idm
from kidl_sumo.model import load_model
from kidl_train.profiles import free_road_speed, ordering_exceptions, profile_curves

SPEEDS = np.arange(1.0, 25.0, 1.0)


@pytest.fixture
def idm_profiles(tmp_path):
    """IDM 'drivers': larger T and s0 = more cautious; all with v0 = 30 m/s."""
    params = {"cautious": IDMParameters(T=2.0, s0=3.0), "normal": IDMParameters(T=1.5),
              "aggressive": IDMParameters(T=1.0, s0=1.5)}
    return {k: load_model(save_idm(tmp_path / f"{k}.pt", p)) for k, p in params.items()}


def test_ordering_holds_for_ordered_profiles(idm_profiles):
    curves = [profile_curves(k, idm_profiles[k], SPEEDS) for k in
              ("cautious", "normal", "aggressive")]
    assert ordering_exceptions(curves) == []
    assert all(np.all(np.diff(c.s_e) > 0) for c in curves)  # gaps grow with speed


def test_ordering_check_fails_on_swapped_pair(idm_profiles):
    curves = [profile_curves(k, idm_profiles[k], SPEEDS) for k in
              ("cautious", "aggressive", "normal")]  # normal and aggressive swapped
    exc = ordering_exceptions(curves)
    assert len(exc) == len(SPEEDS)
    assert {e["pair"] for e in exc} == {"aggressive > normal"}


def test_free_road_speed_of_idm_is_v0(idm_profiles):
    # IDM's free-road input is s = 1000 m: a(v0) is slightly negative, so just below v0
    assert free_road_speed(idm_profiles["normal"]) == pytest.approx(30.0, abs=0.2)
