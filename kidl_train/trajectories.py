"""The in-memory form of leader-follower pairs, shared by loaders, replay and evaluation.

A :class:`Pair` is one car-following trajectory at a fixed time step: follower and leader front
bumper positions along the lane [m], speeds [m/s], accelerations [m/s^2] and the leader length
[m]. The net gap is ``x_leader - length_leader - x_follower`` [m]. Where a source gives the
leader's rear bumper instead of its front (OpenACC), ``length_leader`` is 0.

A :class:`PairBatch` pads many pairs of different lengths into ``[P, T]`` arrays with a mask,
which is what the vectorised replay works on.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class Pair:
    """One leader-follower trajectory, sampled every ``dt`` seconds (arrays of length n)."""

    pair_id: str
    dataset: str
    dt: float  # sampling step [s]
    x_follower: np.ndarray  # follower front bumper position [m]
    v_follower: np.ndarray  # [m/s]
    a_follower: np.ndarray  # [m/s^2]
    x_leader: np.ndarray  # leader front bumper position [m] (rear bumper where length is 0)
    v_leader: np.ndarray  # [m/s]
    a_leader: np.ndarray  # [m/s^2]
    length_leader: float = 0.0  # [m]
    source_id: str = ""  # id of the source trajectory a window was cut from ("" = itself)
    t0: float = 0.0  # time of the first sample within the source trajectory [s]

    def __post_init__(self) -> None:
        n = len(self.x_follower)
        for name in ("v_follower", "a_follower", "x_leader", "v_leader", "a_leader"):
            arr = np.asarray(getattr(self, name), dtype=np.float64)
            if len(arr) != n:
                raise ValueError(f"pair {self.pair_id}: {name} has {len(arr)} samples, "
                                 f"x_follower has {n}")
            setattr(self, name, arr)
        self.x_follower = np.asarray(self.x_follower, dtype=np.float64)
        if not self.dt > 0:
            raise ValueError(f"pair {self.pair_id}: dt must be > 0, got {self.dt}")
        if not self.source_id:
            self.source_id = self.pair_id

    def __len__(self) -> int:
        return len(self.x_follower)

    @property
    def duration(self) -> float:
        """Time from the first to the last sample [s]."""
        return (len(self) - 1) * self.dt

    @property
    def spacing(self) -> np.ndarray:
        """Net gap, bumper to bumper [m]."""
        return self.x_leader - self.length_leader - self.x_follower

    @property
    def dv(self) -> np.ndarray:
        """Approach rate ``v_follower - v_leader`` [m/s]."""
        return self.v_follower - self.v_leader

    def slice(self, start: int, stop: int, suffix: str) -> "Pair":
        """Samples ``[start, stop)`` as a new pair named ``pair_id + suffix``."""
        return Pair(
            pair_id=f"{self.pair_id}{suffix}", dataset=self.dataset, dt=self.dt,
            x_follower=self.x_follower[start:stop], v_follower=self.v_follower[start:stop],
            a_follower=self.a_follower[start:stop], x_leader=self.x_leader[start:stop],
            v_leader=self.v_leader[start:stop], a_leader=self.a_leader[start:stop],
            length_leader=self.length_leader, source_id=self.source_id,
            t0=self.t0 + start * self.dt,
        )


@dataclass
class PairBatch:
    """Pairs padded to ``[P, T]`` (T = longest pair); ``mask[p, t]`` marks real samples.

    Padding repeats each pair's last sample, so padded values are finite but meaningless.
    """

    pair_ids: list[str]
    datasets: list[str]
    dt: np.ndarray  # [P] sampling step per pair [s]
    lengths: np.ndarray  # [P] samples per pair
    x_follower: np.ndarray  # [P, T] [m]
    v_follower: np.ndarray  # [P, T] [m/s]
    a_follower: np.ndarray  # [P, T] [m/s^2]
    leader_rear: np.ndarray  # [P, T] leader rear bumper position [m]
    v_leader: np.ndarray  # [P, T] [m/s]
    mask: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), dtype=bool))  # [P, T]

    @classmethod
    def from_pairs(cls, pairs: list[Pair]) -> "PairBatch":
        """Pad ``pairs`` into one batch."""
        if not pairs:
            raise ValueError("no pairs to batch")
        lengths = np.array([len(p) for p in pairs], dtype=np.int64)
        T = int(lengths.max())
        P = len(pairs)

        def pad(get) -> np.ndarray:
            out = np.empty((P, T))
            for i, p in enumerate(pairs):
                arr = get(p)
                out[i, :len(arr)] = arr
                out[i, len(arr):] = arr[-1]
            return out

        mask = np.arange(T)[None, :] < lengths[:, None]
        return cls(
            pair_ids=[p.pair_id for p in pairs], datasets=[p.dataset for p in pairs],
            dt=np.array([p.dt for p in pairs], dtype=np.float64), lengths=lengths,
            x_follower=pad(lambda p: p.x_follower), v_follower=pad(lambda p: p.v_follower),
            a_follower=pad(lambda p: p.a_follower),
            leader_rear=pad(lambda p: p.x_leader - p.length_leader),
            v_leader=pad(lambda p: p.v_leader), mask=mask,
        )

    def __len__(self) -> int:
        return len(self.pair_ids)

    @property
    def spacing(self) -> np.ndarray:
        """Recorded net gap [m], ``[P, T]``."""
        return self.leader_rear - self.x_follower

    @property
    def n_samples(self) -> int:
        return int(self.lengths.sum())


def cut_windows(pairs: list[Pair], window_s: float = 60.0, longer_than_s: float = 300.0,
                min_s: float = 30.0) -> list[Pair]:
    """Cut pairs longer than ``longer_than_s`` [s] into consecutive ``window_s`` [s] windows.

    A trailing remainder is kept as its own window when it lasts at least ``min_s`` [s].
    Shorter pairs are returned unchanged. Window ids are ``<pair_id>_w<k>``.
    """
    out: list[Pair] = []
    for p in pairs:
        if p.duration <= longer_than_s:
            out.append(p)
            continue
        n_win = int(round(window_s / p.dt)) + 1  # samples per window (inclusive ends)
        step = n_win - 1
        k = 0
        for start in range(0, len(p) - 1, step):
            stop = min(start + n_win, len(p))
            if (stop - start - 1) * p.dt + 1e-9 < min_s:
                break
            out.append(p.slice(start, stop, f"_w{k:03d}"))
            k += 1
    return out


def pairs_summary(pairs: list[Pair]) -> dict[str, float]:
    """Count, total hours and duration range [s] of a list of pairs."""
    if not pairs:
        return {"pairs": 0, "hours": 0.0, "min_s": 0.0, "median_s": 0.0, "max_s": 0.0}
    d = np.array([p.duration for p in pairs])
    return {"pairs": len(pairs), "hours": float(d.sum() / 3600), "min_s": float(d.min()),
            "median_s": float(np.median(d)), "max_s": float(d.max())}
