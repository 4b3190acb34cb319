"""Obstacle numerics: which links are stop lines, nearest obstacle, sight, approach speeds."""
from __future__ import annotations

import numpy as np
from hypothesis import given, settings, strategies as st

from kidl_sumo import obstacles as ob


def _kind(state, v=10.0, dist=40.0, *, prio=False, open_=True, foe=False, stopped=False,
          decel=4.5, emergency=9.0):
    return ob.link_obstacle(state, prio, open_, foe, v, dist, decel, emergency, stopped)


def test_red_is_a_stop_line_unless_even_emergency_braking_cannot_stop():
    assert _kind("r", v=14.0, dist=30.0) == ob.RED_LIGHT  # needs 3.3 m/s^2
    assert _kind("r", v=14.0, dist=10.0) == ob.NONE  # needs 9.8 > 9 m/s^2: passes
    assert _kind("u", v=0.0, dist=3.0) == ob.RED_LIGHT  # red-yellow: still red


def test_yellow_counts_only_where_stopping_is_comfortable():
    # 14 m/s, 30 m: 3.27 m/s^2 < min(decel 4.5, 4.0) -> stop; 20 m: 4.9 -> go
    assert _kind("y", v=14.0, dist=30.0) == ob.YELLOW
    assert _kind("y", v=14.0, dist=20.0) == ob.NONE
    assert _kind("y", v=14.0, dist=30.0, decel=3.0) == ob.NONE  # the vType's decel rules


def test_priority_links_are_free_and_closed_minor_links_stop():
    assert _kind("G") == ob.NONE and _kind("M") == ob.NONE
    assert _kind("O", prio=True) == ob.NONE
    for state in "gmo=w":
        assert _kind(state, open_=False) == ob.YIELD, state
        assert _kind(state, open_=True) == ob.NONE, state
    assert _kind("O", prio=False, open_=False) == ob.YIELD


def test_zipper_links_are_left_to_sumos_zipper_merging():
    """SUMO's zipper lets cars take turns into links it reports closed: no stop line there."""
    assert _kind("Z", open_=False) == ob.NONE and _kind("Z", open_=True) == ob.NONE


def test_merge_courtesy_only_for_cars_ahead_that_can_be_let_in_comfortably():
    assert ob.makes_room(v=20.0, gap=30.0, v_other=18.0, decel=4.5)
    assert not ob.makes_room(v=20.0, gap=5.0, v_other=20.0, decel=4.5)  # under 0.5 s: behind
    assert not ob.makes_room(v=20.0, gap=ob.MERGE_RANGE + 1, v_other=20.0, decel=4.5)
    assert not ob.makes_room(v=30.0, gap=40.0, v_other=0.0, decel=4.5)  # standing at its end
    assert not ob.makes_room(v=20.0, gap=-1.0, v_other=20.0, decel=4.5)  # not ahead


def test_stop_sign_needs_a_full_stop_first():
    assert _kind("s", open_=True) == ob.YIELD
    assert _kind("s", open_=True, stopped=True) == ob.NONE
    assert _kind("s", open_=False, stopped=True) == ob.YIELD


def test_nearest_keeps_the_closest_in_place():
    gap = np.array([np.nan, 30.0, 30.0, np.nan])
    vl = np.array([np.nan, 10.0, 10.0, np.nan])
    kind = np.array([ob.NONE, ob.LEADER, ob.LEADER, ob.NONE], dtype=np.int8)
    ob_gap = np.array([50.0, 20.0, 40.0, np.nan])
    ob.nearest(gap, vl, kind, ob_gap, np.zeros(4), np.full(4, ob.RED_LIGHT, dtype=np.int8))
    np.testing.assert_array_equal(gap[:3], [50.0, 20.0, 30.0])
    np.testing.assert_array_equal(vl[:3], [0.0, 0.0, 10.0])
    assert list(kind) == [ob.RED_LIGHT, ob.RED_LIGHT, ob.LEADER, ob.NONE]
    assert np.isnan(gap[3])


@settings(max_examples=200, deadline=None)
@given(v=st.floats(0, 45))
def test_sight_covers_the_comfortable_stopping_distance(v):
    """Obstacles are looked up from at least where braking at SIGHT_DECEL stops the car,
    beyond the model's 100 m gap domain at motorway speeds."""
    d = float(ob.sight_distance(np.array([v]))[0])
    assert d >= ob.SIGHT_MIN and d >= v * v / (2 * ob.SIGHT_DECEL)
    if v >= 25:
        assert d > 100.0


@settings(max_examples=200, deadline=None)
@given(v_lim=st.floats(0, 20), dist=st.floats(0, 300), decel=st.floats(0.5, 9))
def test_approach_speed_brakes_exactly_to_the_limit(v_lim, dist, decel):
    v0 = ob.approach_speed(v_lim, dist, decel)
    assert v0 >= v_lim - 1e-12
    # braking at decel from v0 over dist ends at v_lim
    np.testing.assert_allclose(v0 * v0 - 2 * decel * dist, v_lim * v_lim, rtol=1e-9,
                               atol=1e-9)
