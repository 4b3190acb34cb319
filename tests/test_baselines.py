"""Baselines: IDM calibration recovers known parameters; DNN and PIDL fit and replay."""
from __future__ import annotations

import numpy as np
import pytest
import torch
from cf_synth import simulate_pair

from kidl_sumo.idm import IDMParameters
from kidl_sumo.model import load_model, save_model
from kidl_train.baselines import (IDMCalibConfig, MLPConfig, PIDLConfig, calibrate_idm,
                                  train_dnn, train_pidl)
from kidl_train.baselines._nn import module_driver
from kidl_train.replay import simulate
from kidl_train.trajectories import PairBatch

TRUE = IDMParameters(v0=22.0, T=1.3, s0=2.5, a=1.4, b=1.8)


def _batch(p: IDMParameters, seeds: range, n: int = 400) -> PairBatch:
    return PairBatch.from_pairs([simulate_pair(p, pair_id=f"s{s}", n=n, seed=s,
                                               v_mean=8.0 + 1.2 * (s % 9))
                                 for s in seeds])


@pytest.fixture(scope="module")
def idm_batches() -> dict[str, PairBatch]:
    return {"train": _batch(TRUE, range(0, 12)), "val": _batch(TRUE, range(100, 104))}


def test_idm_calibration_recovers_known_parameters(idm_batches):
    cfg = IDMCalibConfig(popsize=8, maxiter=60, seed=1, tol=1e-8)
    res = calibrate_idm(idm_batches["train"], idm_batches["val"], cfg)
    assert res.train_rmse < 0.05 and res.val_rmse < 0.05
    for name in ("v0", "T", "s0", "a", "b"):  # recovered within ~1 %, tested at 5 %
        assert getattr(res.params, name) == pytest.approx(getattr(TRUE, name), rel=0.05), name
    assert len(res.candidates) == cfg.n_select and res.evaluations > 0


def test_dnn_and_pidl_fit_and_save(tmp_path, idm_batches):
    torch.set_num_threads(1)
    cfg = MLPConfig(hidden=(32, 32), max_epochs=6, sample_stride=2, lr=3e-3, batch_size=256)
    dnn = train_dnn(idm_batches["train"], idm_batches["val"], cfg)
    assert dnn.val_mse < 0.1  # synthetic IDM accelerations are learnable
    pidl = train_pidl(idm_batches["train"], idm_batches["val"], TRUE, cfg,
                      PIDLConfig(alphas=(0.5,), n_collocation=256))
    assert pidl.settings["alpha"] == 0.5 and "idm_learned" in pidl.settings
    path = save_model(pidl.module, tmp_path / "pidl.pt", name="pidl", domain=pidl.domain)
    model = load_model(path)
    assert model.domain.v[1] == pytest.approx(pidl.domain.v[1])
    sim = simulate(idm_batches["val"], module_driver(model.module, model.domain))
    assert np.isfinite(sim.pooled_spacing_rmse())
