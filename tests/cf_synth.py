"""Synthetic leader-follower pairs for the loader/replay/baseline/evaluate tests."""
from __future__ import annotations

import numpy as np
import pandas as pd

from kidl_sumo.idm import IDMParameters
from kidl_train.baselines import idm_accel
from kidl_train.replay import ballistic_step
from kidl_train.trajectories import Pair


def leader_profile(n: int, dt: float, rng: np.random.Generator, v_mean: float = 12.0):
    """A leader speed [m/s] with slow waves and a braking event, and its position [m]."""
    t = np.arange(n) * dt
    period = rng.uniform(15, 40)
    v = v_mean + 0.4 * v_mean * np.sin(2 * np.pi * t / period + rng.uniform(0, 6))
    tb = rng.uniform(0.3, 0.7) * t[-1]
    v -= 0.5 * v_mean * np.exp(-((t - tb) / 4.0) ** 2)
    v = np.clip(v, 0.0, None)
    a = np.gradient(v, dt)
    x = 50.0 + np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * dt)])
    return x, v, a


def simulate_pair(p: IDMParameters, *, pair_id: str, n: int = 400, dt: float = 0.1,
                  seed: int = 0, v_mean: float = 12.0, length_leader: float = 4.5,
                  dataset: str = "synthetic") -> Pair:
    """A follower driven by IDM ``p`` behind a synthetic leader; ``a_follower[k]`` is the
    acceleration applied from sample k to k+1 (so replaying it reproduces the trajectory)."""
    rng = np.random.default_rng(seed)
    xl, vl, al = leader_profile(n, dt, rng, v_mean)
    v = np.empty(n)
    x = np.empty(n)
    a = np.empty(n)
    v[0] = vl[0] * rng.uniform(0.8, 1.1)
    x[0] = xl[0] - length_leader - (p.s0 + v[0] * p.T) * rng.uniform(0.8, 1.5)
    for k in range(n - 1):
        s = xl[k] - length_leader - x[k]
        a[k] = idm_accel(np.array(v[k]), np.array(s), np.array(v[k] - vl[k]), p.v0, p.T, p.s0,
                         p.a, p.b, p.delta)
        xn, vn = ballistic_step(np.array(x[k]), np.array(v[k]), np.array(a[k]), dt)
        x[k + 1], v[k + 1] = float(xn), float(vn)
    a[-1] = a[-2]
    return Pair(pair_id=pair_id, dataset=dataset, dt=dt, x_follower=x, v_follower=v,
                a_follower=a, x_leader=xl, v_leader=vl, a_leader=al,
                length_leader=length_leader)


def pairs_to_long(pairs: list[Pair], dataset: str) -> pd.DataFrame:
    """The shared long format of ``pairs`` (one row per sample)."""
    frames = []
    for p in pairs:
        n = len(p)
        frames.append(pd.DataFrame({
            "pair_id": p.pair_id, "dataset": dataset, "t": np.round(np.arange(n) * p.dt, 6),
            "follower_id": 1, "leader_id": 2, "lane": 1, "x_follower": p.x_follower,
            "v_follower": p.v_follower, "a_follower": p.a_follower, "x_leader": p.x_leader,
            "v_leader": p.v_leader, "a_leader": p.a_leader, "length_leader": p.length_leader,
            "length_follower": np.nan, "spacing": p.spacing}))
    return pd.concat(frames, ignore_index=True)
