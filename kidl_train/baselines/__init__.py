"""Baseline car-following models fitted to real trajectories: IDM (genetic algorithm), DNN, PIDL.

Each baseline is trained on one dataset's training split, tuned on its validation split and
written as a contract TorchScript file (:mod:`kidl_sumo.model`), so that evaluation replays it
exactly as it replays a KIDL model.
"""
from ._idm import IDMCalibConfig, IDMCalibResult, calibrate_idm, idm_accel
from ._nn import MLPConfig, NNResult, PIDLConfig, train_dnn, train_pidl

__all__ = ["IDMCalibConfig", "IDMCalibResult", "calibrate_idm", "idm_accel", "MLPConfig",
           "PIDLConfig", "NNResult", "train_dnn", "train_pidl"]
