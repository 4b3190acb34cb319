"""Replay: ballistic updates, vectorisation over pairs of different lengths, metrics."""
from __future__ import annotations

import numpy as np
import pytest
import torch
from cf_synth import simulate_pair

from kidl_sumo.idm import IDMModule, IDMParameters, save_idm
from kidl_sumo.model import Domain, load_model
from kidl_train.baselines import idm_accel
from kidl_train.loaders import load_shared
from kidl_train.replay import Driver, ballistic_step, one_step_accel, replay, simulate, wmape
from kidl_train.trajectories import PairBatch

P = IDMParameters(v0=20.0, T=1.2, s0=2.0, a=1.2, b=2.0)


@pytest.fixture(scope="module")
def synth_batch() -> PairBatch:
    pairs = [simulate_pair(P, pair_id=f"p{i}", n=n, seed=i, dt=dt)
             for i, (n, dt) in enumerate([(300, 0.1), (451, 0.1), (120, 0.1), (700, 0.04),
                                          (451, 0.1)])]
    return PairBatch.from_pairs(pairs)


def copy_recorded(batch: PairBatch):
    """A model that returns the recorded acceleration of each pair at each step."""
    return lambda k, idx, v, s, dv: batch.a_follower[idx, k]


def test_copy_model_reproduces_recorded_spacing(synth_batch):
    sim = simulate(synth_batch, copy_recorded(synth_batch), store=True)
    m = synth_batch.mask
    np.testing.assert_allclose(sim.x[m], synth_batch.x_follower[m], atol=1e-8)
    np.testing.assert_allclose(sim.v[m], synth_batch.v_follower[m], atol=1e-10)
    assert np.all(sim.spacing_rmse < 1e-8) and not sim.collision.any()
    assert np.all(np.isnan(sim.x[~m]))


def test_copy_model_on_real_i80_pairs():
    """Accelerations implied by the recorded speeds, replayed, give back the recorded spacing
    (within the source's own position/speed consistency, a few cm)."""
    pairs, _ = load_shared("ngsim_i80")
    batch = PairBatch.from_pairs(pairs[:60])
    implied = np.zeros_like(batch.v_follower)
    implied[:, :-1] = np.diff(batch.v_follower, axis=1) / batch.dt[:, None]
    sim = simulate(batch, lambda k, idx, v, s, dv: implied[idx, k])
    assert np.median(sim.spacing_rmse) < 0.05
    assert np.max(sim.spacing_rmse) < 0.5


def test_vectorised_equals_one_pair_at_a_time(synth_batch):
    drv = Driver(lambda x: idm_accel(x[:, 0], x[:, 1], x[:, 2], 25.0, 1.0, 1.5, 1.5, 1.0))
    whole = simulate(synth_batch, drv)
    for i in range(len(synth_batch)):
        one = PairBatch.from_pairs([_pair_of(synth_batch, i)])
        single = simulate(one, drv)
        assert single.sq_spacing[0] == pytest.approx(whole.sq_spacing[i], rel=1e-12, abs=1e-12)
        assert single.min_gap[0] == pytest.approx(whole.min_gap[i])


def _pair_of(batch: PairBatch, i: int):
    from kidl_train.trajectories import Pair
    n = batch.lengths[i]
    return Pair(pair_id=batch.pair_ids[i], dataset="x", dt=float(batch.dt[i]),
                x_follower=batch.x_follower[i, :n], v_follower=batch.v_follower[i, :n],
                a_follower=batch.a_follower[i, :n], x_leader=batch.leader_rear[i, :n],
                v_leader=batch.v_leader[i, :n], a_leader=np.zeros(n), length_leader=0.0)


def test_parameter_axis_matches_separate_runs(synth_batch):
    params = [(25.0, 1.0, 1.5, 1.5, 1.0), (15.0, 2.0, 3.0, 0.8, 2.5)]
    X = np.array(params).T
    v0, T, s0, a, b = (X[i][None, :] for i in range(5))
    both = simulate(synth_batch, lambda k, idx, v, s, dv: idm_accel(v, s, dv, v0, T, s0, a, b),
                    extra_shape=(2,))
    for j, p in enumerate(params):
        one = simulate(synth_batch, lambda k, idx, v, s, dv: idm_accel(v, s, dv, *p))
        np.testing.assert_allclose(both.sq_spacing[:, j], one.sq_spacing, rtol=1e-12)


def test_ballistic_stop_within_step():
    x, v = ballistic_step(np.array([0.0, 0.0]), np.array([1.0, 10.0]), np.array([-5.0, 1.0]), 1.0)
    np.testing.assert_allclose(v, [0.0, 11.0])
    np.testing.assert_allclose(x, [0.1, 10.5])  # 1^2 / (2 * 5) = 0.1 m, no reversing


def test_collision_detected(synth_batch):
    sim = simulate(synth_batch, lambda k, idx, v, s, dv: np.full_like(v, 3.0))
    assert sim.collision.all() and np.all(sim.min_gap <= 0)


def test_numpy_idm_equals_torch_module():
    rng = np.random.default_rng(0)
    x = np.column_stack([rng.uniform(0, 35, 2000), rng.uniform(-1, 120, 2000),
                         rng.uniform(-8, 8, 2000)])
    ref = IDMModule(P)(torch.from_numpy(x)).numpy()
    np.testing.assert_allclose(idm_accel(x[:, 0], x[:, 1], x[:, 2], P.v0, P.T, P.s0, P.a, P.b),
                               ref, rtol=1e-12, atol=1e-9)


def test_contract_model_replay_with_clamp_and_wmape(tmp_path, synth_batch):
    path = save_idm(tmp_path / "idm.pt", P, domain=Domain(v=(0, 40), s=(0.1, 20), dv=(-5, 5)))
    model = load_model(path)
    drv = Driver(model.predict_rows, lower=model.domain.lower, upper=model.domain.upper)
    met, sim = replay(synth_batch, drv)
    assert drv.clamped > 0 and drv.calls > 0  # gaps above 20 m were clamped
    assert met.pooled["pairs"] == len(synth_batch) and met.pooled["collisions"] == 0
    free = Driver(lambda x: idm_accel(x[:, 0], x[:, 1], x[:, 2], P.v0, P.T, P.s0, P.a, P.b))
    met_free, _ = replay(synth_batch, free)
    assert met_free.pooled["spacing_rmse"] < 1e-6  # the generating model, unclamped
    assert met_free.pooled["wmape"] < 0.01
    pred = one_step_accel(synth_batch, free.rows)
    assert np.isnan(pred[~synth_batch.mask]).all()


def test_wmape_formula():
    assert wmape(np.array([1.0, -1.0, 0.0]), np.array([2.0, -2.0, 0.0])) == pytest.approx(0.5)
    assert wmape(np.array([1.0, np.nan]), np.array([1.0, 5.0])) == 0.0
