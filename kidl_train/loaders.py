"""Loaders of real car-following data into :class:`~kidl_train.trajectories.Pair` lists.

Three formats:

* the long format of ``data/trajectories`` (one row per sample, SI units), :func:`load_long`;
* the raw NGSIM trajectory table as the US DOT publishes it (feet, 10 Hz),
  :func:`load_ngsim_raw`;
* HighD ``NN_tracks.csv`` + ``NN_tracksMeta.csv`` (25 Hz), :func:`load_highd`.

Pair extraction follows the paper (Montanino & Punzo 2015 style): the leader and the lane stay the
same throughout, frames are contiguous, the pair lasts at least ``min_duration_s`` and both
vehicles are automobiles. Every row or stretch that is left out is counted by reason in a
:class:`LoadReport`; nothing is dropped silently and nothing is interpolated.
"""
from __future__ import annotations

import logging
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable

import numpy as np
import pandas as pd

from .paths import trajectories_dir
from .trajectories import Pair

log = logging.getLogger(__name__)

FEET = 0.3048
"""One foot [m]."""
NGSIM_DT = 0.1
"""NGSIM sampling step [s] (10 Hz)."""
HIGHD_DT = 0.04
"""HighD sampling step [s] (25 Hz)."""
NGSIM_AUTOMOBILE = 2
"""NGSIM ``v_Class`` of automobiles (1 motorcycle, 2 automobile, 3 truck)."""

LONG_COLUMNS = ("pair_id", "t", "x_follower", "v_follower", "a_follower", "x_leader",
                "v_leader", "a_leader", "length_leader")
"""Columns the long format must have (``dataset``, ids, ``lane``, ``spacing`` are optional)."""
NGSIM_COLUMNS = ("Vehicle_ID", "Frame_ID", "Total_Frames", "Global_Time", "Local_X", "Local_Y",
                 "Global_X", "Global_Y", "v_Length", "v_Width", "v_Class", "v_Vel", "v_Acc",
                 "Lane_ID", "Preceding", "Following", "Space_Headway", "Time_Headway")
"""Columns of the US DOT NGSIM trajectory table."""
HIGHD_TRACK_COLUMNS = ("frame", "id", "x", "width", "xVelocity", "xAcceleration",
                       "precedingId", "laneId")
HIGHD_META_COLUMNS = ("id", "class", "drivingDirection")


@dataclass(frozen=True)
class PairCriteria:
    """What makes a stretch of samples a car-following pair."""

    min_duration_s: float = 30.0  # shortest pair kept [s]
    spacing_tolerance: float = 0.05  # long format: |spacing - identity| above this drops a row [m]
    max_accel: float = 10.0  # |a| above this marks a bad row [m/s^2]


@dataclass
class LoadReport:
    """What a loader read, kept and left out, by reason."""

    source: str
    rows_read: int = 0
    rows_dropped: Counter = field(default_factory=Counter)  # reason -> rows
    breaks: Counter = field(default_factory=Counter)  # reason -> trajectory splits
    segments_dropped: Counter = field(default_factory=Counter)  # reason -> stretches
    pairs_kept: int = 0
    rows_kept: int = 0

    def to_dict(self) -> dict:
        return {"source": self.source, "rows_read": self.rows_read,
                "rows_dropped": dict(self.rows_dropped), "breaks": dict(self.breaks),
                "segments_dropped": dict(self.segments_dropped), "pairs_kept": self.pairs_kept,
                "rows_kept": self.rows_kept}

    def log(self) -> None:
        log.info("%s: %d rows read, %d pairs kept (%d rows); rows dropped %s; breaks %s; "
                 "stretches dropped %s", self.source, self.rows_read, self.pairs_kept,
                 self.rows_kept, dict(self.rows_dropped), dict(self.breaks),
                 dict(self.segments_dropped))


# --------------------------------------------------------------------------- shared data

@dataclass(frozen=True)
class DatasetSpec:
    """One shipped dataset: file under ``data/trajectories/``, label used in tables, windowing."""

    name: str
    file: str
    label: str
    window_s: float = 60.0  # window length for long pairs [s]
    cut_longer_than_s: float = 300.0  # pairs longer than this are cut into windows [s]


SHARED_DATASETS: dict[str, DatasetSpec] = {
    "ngsim_i80": DatasetSpec("ngsim_i80", "ngsim_i80_pairs.csv.gz", "NGSIM-I80"),
    "ngsim_zhu2020": DatasetSpec("ngsim_zhu2020", "ngsim_zhu2020_events.csv.gz", "NGSIM-Zhu2020"),
    "openacc": DatasetSpec("openacc", "openacc_astazero_human_pairs.csv.gz", "OpenACC-AstaZero"),
}
"""The three shipped sets (see ``data/trajectories/README.md``)."""


def load_shared(name: str, criteria: PairCriteria = PairCriteria(),
                root: Path | None = None) -> tuple[list[Pair], LoadReport]:
    """Load one of :data:`SHARED_DATASETS` from ``root`` (default ``data/trajectories`` of
    the repository, or ``$KIDL_DATA_DIR/trajectories``)."""
    if name not in SHARED_DATASETS:
        raise ValueError(f"unknown dataset {name!r}; known: {sorted(SHARED_DATASETS)}")
    spec = SHARED_DATASETS[name]
    path = (root or trajectories_dir()) / spec.file
    if not path.is_file():
        raise FileNotFoundError(f"{path} not found (the repository ships it under "
                                f"data/trajectories/; KIDL_DATA_DIR names another data folder)")
    return load_long(path, dataset=name, criteria=criteria)


# --------------------------------------------------------------------------- segmentation

def _segments(group: np.ndarray, frame: np.ndarray, keys: dict[str, np.ndarray],
              report: LoadReport) -> list[tuple[int, int]]:
    """Split rows sorted by (group, frame) into stretches with contiguous frames and constant keys.

    ``frame`` is an integer sample index; a jump other than +1 inside a group is a ``frame_gap``
    break, a change of any key a ``<key>_change`` break. Returns ``[(start, stop), ...]``.
    """
    n = len(frame)
    if n == 0:
        return []
    new_group = np.ones(n, dtype=bool)
    new_group[1:] = group[1:] != group[:-1]
    brk = new_group.copy()
    same = ~new_group[1:]
    gap = np.zeros(n, dtype=bool)
    gap[1:] = same & (np.diff(frame) != 1)
    report.breaks["frame_gap"] += int(gap.sum())
    brk |= gap
    for name, arr in keys.items():
        ch = np.zeros(n, dtype=bool)
        ch[1:] = same & ~gap[1:] & (arr[1:] != arr[:-1])
        report.breaks[f"{name}_change"] += int((ch & ~brk).sum())
        brk |= ch
    starts = np.flatnonzero(brk)
    stops = np.append(starts[1:], n)
    return list(zip(starts.tolist(), stops.tolist()))


def _drop(df: pd.DataFrame, bad: np.ndarray | pd.Series, reason: str,
          report: LoadReport) -> pd.DataFrame:
    bad = np.asarray(bad, dtype=bool)
    k = int(bad.sum())
    if k:
        report.rows_dropped[reason] += k
        return df.loc[~bad]
    return df


def _codes(values: pd.Series) -> np.ndarray:
    """Integer codes of a column, missing values sharing one code."""
    return pd.factorize(values.astype("string").fillna("<na>"))[0]


def _build_pairs(df: pd.DataFrame, segs: Iterable[tuple[int, int]], *, dataset: str, dt: float,
                 criteria: PairCriteria, report: LoadReport, id_of) -> list[Pair]:
    """Turn stretches of ``df`` (columns as the long format) into pairs of minimum duration."""
    min_n = int(np.ceil(criteria.min_duration_s / dt - 1e-9)) + 1
    cols = {c: df[c].to_numpy(dtype=np.float64) for c in
            ("x_follower", "v_follower", "a_follower", "x_leader", "v_leader", "a_leader",
             "length_leader")}
    pairs: list[Pair] = []
    for start, stop in segs:
        if stop - start < min_n:
            report.segments_dropped["too_short"] += 1
            report.rows_dropped["in_short_stretch"] += stop - start
            continue
        ll = cols["length_leader"][start:stop]
        pairs.append(Pair(
            pair_id=id_of(start, stop), dataset=dataset, dt=dt,
            x_follower=cols["x_follower"][start:stop], v_follower=cols["v_follower"][start:stop],
            a_follower=cols["a_follower"][start:stop], x_leader=cols["x_leader"][start:stop],
            v_leader=cols["v_leader"][start:stop], a_leader=cols["a_leader"][start:stop],
            length_leader=float(np.median(ll)),
        ))
    report.pairs_kept = len(pairs)
    report.rows_kept = sum(len(p) for p in pairs)
    return pairs


def _leader_pairs(veh: pd.DataFrame, leader_ids: np.ndarray, id_col: str, frame_col: str, *,
                  dataset: str, dt: float, criteria: PairCriteria, report: LoadReport
                  ) -> tuple[list[Pair], LoadReport]:
    """Pairs from a per-frame vehicle table of a raw source (NGSIM, HighD).

    ``veh`` has ``id_col``, ``frame_col``, ``x`` (front bumper [m]), ``v`` [m/s], ``a``
    [m/s^2], ``length`` [m], ``auto`` (bool) and ``lane``; ``leader_ids`` the preceding
    vehicle per row (<= 0: none). Each row is joined to its leader's same frame; rows without
    a leader, with a non-automobile follower or leader, a missing leader or a leader in another
    lane are dropped and counted; contiguous same-leader, same-lane stretches become pairs.
    """
    fol = veh.assign(leader=leader_ids)
    fol = _drop(fol, fol["leader"] <= 0, "no_leader", report)
    fol = _drop(fol, ~fol["auto"].to_numpy(dtype=bool), "follower_not_automobile", report)
    lead = veh.rename(columns={id_col: "leader", "x": "x_leader", "v": "v_leader",
                               "a": "a_leader", "length": "length_leader", "auto": "auto_leader",
                               "lane": "lane_leader"})
    m = fol.merge(lead, on=["leader", frame_col], how="left")
    m = _drop(m, m["x_leader"].isna(), "leader_missing", report)
    m = _drop(m, ~m["auto_leader"].astype(bool).to_numpy(), "leader_not_automobile", report)
    m = _drop(m, m["lane_leader"] != m["lane"], "leader_other_lane", report)
    m = m.sort_values([id_col, frame_col], kind="stable").reset_index(drop=True)
    m = m.rename(columns={"x": "x_follower", "v": "v_follower", "a": "a_follower"})
    segs = _segments(m[id_col].to_numpy(), m[frame_col].to_numpy(),
                     {"leader": m["leader"].to_numpy(), "lane": m["lane"].to_numpy()}, report)
    fid, lid, frm = (m[c].to_numpy() for c in (id_col, "leader", frame_col))
    pairs = _build_pairs(m, segs, dataset=dataset, dt=dt, criteria=criteria, report=report,
                         id_of=lambda s, e: f"{dataset}_{fid[s]}_{lid[s]}_{frm[s]}")
    report.log()
    return pairs, report


def _bad_motion(df: pd.DataFrame, criteria: PairCriteria) -> np.ndarray:
    """Rows with a negative speed or an implausible acceleration, follower or leader."""
    return ((df["v_follower"] < 0) | (df["v_leader"] < 0)
            | (df["a_follower"].abs() > criteria.max_accel)
            | (df["a_leader"].abs() > criteria.max_accel)).to_numpy()


# --------------------------------------------------------------------------- long format

def load_long(path: str | Path | pd.DataFrame, dataset: str | None = None,
              criteria: PairCriteria = PairCriteria(),
              dt: float | None = None) -> tuple[list[Pair], LoadReport]:
    """Read the long format (one row per sample, SI units) into pairs.

    Rows with a missing or non-numeric value, a negative speed, an implausible acceleration,
    a duplicate time or a spacing that contradicts the positions (beyond
    ``criteria.spacing_tolerance``) are dropped and counted; pairs are split where samples are
    missing or where ``leader_id`` / ``lane`` change, and stretches shorter than
    ``criteria.min_duration_s`` are dropped. ``dt`` [s] defaults to the median time step.
    """
    src = str(path) if not isinstance(path, pd.DataFrame) else (dataset or "dataframe")
    df = path.copy() if isinstance(path, pd.DataFrame) else pd.read_csv(path, low_memory=False)
    report = LoadReport(source=src, rows_read=len(df))
    missing = [c for c in LONG_COLUMNS if c not in df.columns]
    if missing:
        raise ValueError(f"{src}: missing columns {missing} (long format needs {LONG_COLUMNS})")
    if dataset is None:
        dataset = str(df["dataset"].iloc[0]) if "dataset" in df.columns and len(df) else "unknown"
    num = [c for c in LONG_COLUMNS if c != "pair_id"] + (["spacing"] if "spacing" in df else [])
    for c in num:
        df[c] = pd.to_numeric(df[c], errors="coerce")
    df["length_leader"] = df["length_leader"].fillna(0.0)
    df = _drop(df, df["pair_id"].isna(), "missing_pair_id", report)
    df = _drop(df, ~np.isfinite(df[[c for c in num if c != "spacing"]].to_numpy()).all(axis=1),
               "missing_or_bad_value", report)
    df = _drop(df, _bad_motion(df, criteria), "implausible_motion", report)
    if "spacing" in df.columns:
        ident = df["x_leader"] - df["length_leader"] - df["x_follower"]
        bad = ~(np.abs(df["spacing"] - ident) <= criteria.spacing_tolerance)
        df = _drop(df, bad.to_numpy() & df["spacing"].notna().to_numpy(), "spacing_mismatch",
                   report)
    df = df.sort_values(["pair_id", "t"], kind="stable").reset_index(drop=True)
    dup = df.duplicated(["pair_id", "t"], keep="first")
    df = _drop(df, dup, "duplicate_time", report).reset_index(drop=True)
    if len(df) == 0:
        return [], report
    if dt is None:
        dts = np.diff(df["t"].to_numpy())
        same = df["pair_id"].to_numpy()[1:] == df["pair_id"].to_numpy()[:-1]
        dt = float(np.round(np.median(dts[same]), 6)) if same.any() else NGSIM_DT
    frame = np.round(df["t"].to_numpy() / dt).astype(np.int64)
    keys = {}
    if "leader_id" in df.columns:
        keys["leader"] = _codes(df["leader_id"])
    if "lane" in df.columns:
        keys["lane"] = _codes(df["lane"])
    group = _codes(df["pair_id"])
    segs = _segments(group, frame, keys, report)
    pid = df["pair_id"].astype(str).to_numpy()
    seg_count: Counter = Counter(pid[s] for s, _ in segs)

    def id_of(start: int, stop: int) -> str:
        p = pid[start]
        return p if seg_count[p] == 1 else f"{p}_s{frame[start]}"

    pairs = _build_pairs(df, segs, dataset=dataset, dt=dt, criteria=criteria, report=report,
                         id_of=id_of)
    report.log()
    return pairs, report


# --------------------------------------------------------------------------- raw NGSIM

def _read_ngsim(path: Path) -> pd.DataFrame:
    """A CSV with a header row, or the whitespace-separated ``.txt`` release without one."""
    if path.suffix.lower() == ".txt" or path.name.lower().endswith(".txt.gz"):
        df = pd.read_csv(path, sep=r"\s+", header=None, engine="python")
        if str(df.iloc[0, 0]).strip() == "Vehicle_ID":
            df.columns = [str(c) for c in df.iloc[0]]
            return df.iloc[1:].reset_index(drop=True)
        if df.shape[1] < len(NGSIM_COLUMNS):
            raise ValueError(f"{path}: {df.shape[1]} columns, NGSIM has {len(NGSIM_COLUMNS)}")
        df = df.iloc[:, :len(NGSIM_COLUMNS)]
        df.columns = list(NGSIM_COLUMNS)
        return df
    return pd.read_csv(path, low_memory=False)


def load_ngsim_raw(path: str | Path | pd.DataFrame, dataset: str = "ngsim_raw",
                   criteria: PairCriteria = PairCriteria()) -> tuple[list[Pair], LoadReport]:
    """Extract pairs from a US DOT NGSIM trajectory table (feet, 10 Hz).

    ``Local_Y`` is the front bumper position along the lane, ``v_Length`` the vehicle length,
    ``Preceding`` the leader's ``Vehicle_ID`` (0 = none). A follower sample belongs to a pair
    when it has a leader, the leader's row exists at the same ``Frame_ID`` (else
    ``leader_missing``: a vanished leader), both are automobiles (``v_Class`` 2) and the leader
    is in the follower's lane. Pairs break at frame gaps, leader changes and lane changes.
    """
    src = str(path) if not isinstance(path, pd.DataFrame) else dataset
    raw = path.copy() if isinstance(path, pd.DataFrame) else _read_ngsim(Path(path))
    report = LoadReport(source=src, rows_read=len(raw))
    need = ("Vehicle_ID", "Frame_ID", "Local_Y", "v_Length", "v_Class", "v_Vel", "v_Acc",
            "Lane_ID", "Preceding")
    missing = [c for c in need if c not in raw.columns]
    if missing:
        raise ValueError(f"{src}: missing NGSIM columns {missing}")
    df = raw[list(need)].apply(pd.to_numeric, errors="coerce")
    df = _drop(df, ~np.isfinite(df.to_numpy(dtype=np.float64)).all(axis=1),
               "missing_or_bad_value", report)
    df = _drop(df, (df["v_Vel"] < 0) | (df["v_Length"] <= 0)
               | (df["v_Acc"].abs() * FEET > criteria.max_accel), "implausible_motion", report)
    df = df.astype({"Vehicle_ID": np.int64, "Frame_ID": np.int64, "Preceding": np.int64,
                    "Lane_ID": np.int64, "v_Class": np.int64})
    dup = df.duplicated(["Vehicle_ID", "Frame_ID"], keep="first")
    df = _drop(df, dup, "duplicate_frame", report)
    veh = pd.DataFrame({
        "Vehicle_ID": df["Vehicle_ID"], "Frame_ID": df["Frame_ID"],
        "x": df["Local_Y"] * FEET, "v": df["v_Vel"] * FEET, "a": df["v_Acc"] * FEET,
        "length": df["v_Length"] * FEET,
        "auto": (df["v_Class"] == NGSIM_AUTOMOBILE).to_numpy(), "lane": df["Lane_ID"],
    })
    return _leader_pairs(veh, df["Preceding"].to_numpy(), "Vehicle_ID", "Frame_ID",
                         dataset=dataset, dt=NGSIM_DT, criteria=criteria, report=report)


# --------------------------------------------------------------------------- HighD

def load_highd(tracks: str | Path | pd.DataFrame, meta: str | Path | pd.DataFrame,
               dataset: str = "highd", dt: float = HIGHD_DT,
               criteria: PairCriteria = PairCriteria()) -> tuple[list[Pair], LoadReport]:
    """Extract pairs from HighD ``NN_tracks.csv`` and ``NN_tracksMeta.csv`` (25 Hz).

    HighD gives the bounding box's upper-left corner ``x`` and its length along x (``width``);
    ``drivingDirection`` 2 drives towards +x (front bumper ``x + width``), 1 towards -x (front
    bumper ``x``, positions mirrored). ``precedingId`` 0 means no leader; ``class`` must be
    ``Car`` for both vehicles. Pairs break at frame gaps, leader changes and lane changes.
    """
    src = str(tracks) if not isinstance(tracks, pd.DataFrame) else dataset
    tr = tracks.copy() if isinstance(tracks, pd.DataFrame) else pd.read_csv(tracks)
    me = meta.copy() if isinstance(meta, pd.DataFrame) else pd.read_csv(meta)
    report = LoadReport(source=src, rows_read=len(tr))
    for cols, df, what in ((HIGHD_TRACK_COLUMNS, tr, "tracks"), (HIGHD_META_COLUMNS, me, "meta")):
        missing = [c for c in cols if c not in df.columns]
        if missing:
            raise ValueError(f"{src}: missing HighD {what} columns {missing}")
    tr = tr[list(HIGHD_TRACK_COLUMNS)].apply(pd.to_numeric, errors="coerce")
    tr = _drop(tr, ~np.isfinite(tr.to_numpy(dtype=np.float64)).all(axis=1),
               "missing_or_bad_value", report)
    tr = tr.astype({"frame": np.int64, "id": np.int64, "precedingId": np.int64,
                    "laneId": np.int64})
    tr = _drop(tr, tr.duplicated(["id", "frame"], keep="first"), "duplicate_frame", report)
    me = me[list(HIGHD_META_COLUMNS)].copy()
    me["id"] = pd.to_numeric(me["id"], errors="coerce")
    me = me.dropna(subset=["id"]).astype({"id": np.int64}).drop_duplicates("id")
    me["is_car"] = me["class"].astype(str).str.strip().str.lower() == "car"
    me["sign"] = np.where(pd.to_numeric(me["drivingDirection"], errors="coerce") == 1, -1.0, 1.0)
    tr = tr.merge(me[["id", "is_car", "sign"]], on="id", how="left")
    tr = _drop(tr, tr["is_car"].isna(), "no_meta", report)
    sign = tr["sign"].to_numpy(dtype=np.float64)
    x, w = tr["x"].to_numpy(), tr["width"].to_numpy()
    veh = pd.DataFrame({
        "id": tr["id"].to_numpy(), "frame": tr["frame"].to_numpy(),
        "x": np.where(sign > 0, x + w, -x), "v": tr["xVelocity"].to_numpy() * sign,
        "a": tr["xAcceleration"].to_numpy() * sign, "length": w,
        "auto": tr["is_car"].to_numpy(dtype=bool), "lane": tr["laneId"].to_numpy(),
    })
    bad = ((veh["v"] < 0) | (veh["a"].abs() > criteria.max_accel) | (veh["length"] <= 0))
    keep = ~bad.to_numpy()
    report.rows_dropped["implausible_motion"] += int((~keep).sum())
    veh, tr = veh.loc[keep], tr.loc[keep]
    return _leader_pairs(veh, tr["precedingId"].to_numpy(), "id", "frame", dataset=dataset,
                         dt=dt, criteria=criteria, report=report)
