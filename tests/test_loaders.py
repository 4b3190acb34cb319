"""Loaders: long format, raw NGSIM (feet, 10 Hz), HighD (25 Hz); every drop counted."""
from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from cf_synth import pairs_to_long, simulate_pair

from kidl_sumo.idm import IDMParameters
from kidl_train.loaders import (FEET, NGSIM_COLUMNS, load_highd, load_long, load_ngsim_raw,
                                load_shared)
from kidl_train.splits import SplitConfig, assign_splits, read_splits, write_splits
from kidl_train.trajectories import PairBatch, cut_windows

P = IDMParameters(v0=20.0, T=1.2, s0=2.0, a=1.2, b=2.0)


# --------------------------------------------------------------------------- raw NGSIM

def _ngsim_vehicle(vid: int, frames: range, y0_ft: float, v_ftps: float, *, cls: int = 2,
                   lane: int | list[int] = 3, preceding: int | list[int] = 0,
                   length_ft: float = 15.0) -> pd.DataFrame:
    f = np.asarray(list(frames))
    t = (f - f[0]) * 0.1
    n = len(f)
    return pd.DataFrame({
        "Vehicle_ID": vid, "Frame_ID": f, "Total_Frames": n, "Global_Time": 1113433135300 + f * 100,
        "Local_X": 30.0, "Local_Y": y0_ft + v_ftps * t, "Global_X": 6042800.0,
        "Global_Y": 2133000.0, "v_Length": length_ft, "v_Width": 6.0, "v_Class": cls,
        "v_Vel": v_ftps, "v_Acc": 0.0, "Lane_ID": lane, "Preceding": preceding, "Following": 0,
        "Space_Headway": 0.0, "Time_Headway": 0.0})


def _ngsim_table() -> pd.DataFrame:
    parts = [
        _ngsim_vehicle(1, range(1, 401), 160.0, 40.0),  # leader
        _ngsim_vehicle(2, range(1, 401), 100.0, 40.0, preceding=1),  # good pair, 39.9 s
        _ngsim_vehicle(4, range(1, 401), 500.0, 40.0, cls=3, lane=2),  # truck, no leader
        _ngsim_vehicle(3, range(1, 401), 440.0, 40.0, lane=2, preceding=4),  # behind a truck
        _ngsim_vehicle(5, range(1, 401), 40.0, 40.0, cls=3, preceding=2),  # truck following
        _ngsim_vehicle(7, range(1, 351), 900.0, 40.0, lane=6),  # leader vanishes at 350
        _ngsim_vehicle(6, range(1, 401), 840.0, 40.0, lane=6, preceding=7),
        # both change lane at frame 351, same leader: a lane_change break, two pairs
        _ngsim_vehicle(12, range(1, 701), 1500.0, 40.0, lane=[1] * 350 + [2] * 350),
        _ngsim_vehicle(11, range(1, 701), 1440.0, 40.0, lane=[1] * 350 + [2] * 350,
                       preceding=12),
        # new leader after frame 350: a leader_change break, two pairs
        _ngsim_vehicle(9, range(1, 351), 2100.0, 40.0, lane=4),
        _ngsim_vehicle(10, range(351, 701), 2100.0 + 350 * 4.0, 40.0, lane=4),
        _ngsim_vehicle(8, range(1, 701), 2040.0, 40.0, lane=4, preceding=[9] * 350 + [10] * 350),
        _ngsim_vehicle(14, range(1, 701), 3100.0, 40.0, lane=5),
        _ngsim_vehicle(13, [*range(1, 300), *range(310, 701)], 3040.0, 40.0, lane=5,
                       preceding=14),  # frames 300-309 missing
        _ngsim_vehicle(16, range(1, 401), 4100.0, 40.0, lane=7),
        _ngsim_vehicle(15, range(1, 401), 4040.0, 40.0, lane=7, preceding=16),
    ]
    df = pd.concat(parts, ignore_index=True).astype({"v_Vel": object})
    bad = df.index[(df.Vehicle_ID == 15) & (df.Frame_ID == 200)][0]
    df.loc[bad, "v_Vel"] = "abc"  # a non-numeric value splits 15 into two short stretches
    dup = df[(df.Vehicle_ID == 2) & (df.Frame_ID == 100)]
    return pd.concat([df, dup], ignore_index=True)  # one duplicated row


def test_ngsim_raw_pairs_and_counts(tmp_path):
    path = tmp_path / "trajectories-0400-0415.csv"
    _ngsim_table().to_csv(path, index=False)
    pairs, rep = load_ngsim_raw(path, dataset="i80raw")
    ids = sorted(p.pair_id for p in pairs)
    assert ids == sorted(["i80raw_2_1_1", "i80raw_6_7_1", "i80raw_11_12_1", "i80raw_11_12_351",
                          "i80raw_8_9_1", "i80raw_8_10_351", "i80raw_13_14_310"])
    assert rep.rows_read == len(_ngsim_table())
    assert rep.rows_dropped["missing_or_bad_value"] == 1
    assert rep.rows_dropped["duplicate_frame"] == 1
    assert rep.rows_dropped["follower_not_automobile"] == 400  # the truck following 2
    assert rep.rows_dropped["leader_not_automobile"] == 400  # 3 behind the truck
    assert rep.rows_dropped["leader_missing"] == 50  # 6 after its leader vanished
    assert rep.breaks["lane_change"] == 1 and rep.breaks["leader_change"] == 1
    assert rep.breaks["frame_gap"] == 2  # 13's missing frames and 15's bad row
    assert rep.segments_dropped["too_short"] == 3  # 13's first piece, 15's two pieces
    assert rep.pairs_kept == 7
    p = next(p for p in pairs if p.pair_id == "i80raw_2_1_1")
    assert p.dt == pytest.approx(0.1) and len(p) == 400
    np.testing.assert_allclose(p.spacing, (60.0 - 15.0) * FEET, atol=1e-9)
    np.testing.assert_allclose(p.v_follower, 40.0 * FEET)
    assert all(p.duration >= 30.0 for p in pairs)


def test_ngsim_raw_txt_without_header(tmp_path):
    path = tmp_path / "trajectories.txt"
    df = _ngsim_table()
    df = df[df.Vehicle_ID.isin([1, 2])]
    path.write_text("\n".join("  ".join(str(v) for v in row) for row in df.itertuples(index=False)))
    pairs, rep = load_ngsim_raw(path, dataset="x")
    assert [p.pair_id for p in pairs] == ["x_2_1_1"]
    assert rep.rows_dropped["duplicate_frame"] == 1
    assert list(df.columns) == list(NGSIM_COLUMNS)


def test_ngsim_raw_missing_columns():
    with pytest.raises(ValueError, match="missing NGSIM columns"):
        load_ngsim_raw(pd.DataFrame({"Vehicle_ID": [1]}))


# --------------------------------------------------------------------------- HighD

def _highd_vehicle(vid: int, frames: range, x0: float, v: float, *, lane: int | list[int] = 5,
                   preceding: int | list[int] = 0, width: float = 4.5) -> pd.DataFrame:
    f = np.asarray(list(frames))
    return pd.DataFrame({
        "frame": f, "id": vid, "x": x0 + v * (f - f[0]) * 0.04, "y": 10.0, "width": width,
        "height": 1.8, "xVelocity": v, "yVelocity": 0.0, "xAcceleration": 0.0,
        "yAcceleration": 0.0, "frontSightDistance": 100.0, "backSightDistance": 100.0,
        "dhw": 0.0, "thw": 0.0, "ttc": 0.0, "precedingXVelocity": 0.0, "precedingId": preceding,
        "followingId": 0, "leftPrecedingId": 0, "leftAlongsideId": 0, "leftFollowingId": 0,
        "rightPrecedingId": 0, "rightAlongsideId": 0, "rightFollowingId": 0, "laneId": lane})


def _highd_files(tmp_path):
    tracks = pd.concat([
        _highd_vehicle(1, range(0, 901), 50.0, 30.0),  # direction 2 (+x)
        _highd_vehicle(2, range(0, 901), 5.5, 30.0, preceding=1),  # gap 40 m
        _highd_vehicle(3, range(0, 901), 380.0, -30.0, lane=2),  # direction 1 (-x)
        _highd_vehicle(4, range(0, 901), 424.5, -30.0, lane=2, preceding=3),  # gap 40 m
        _highd_vehicle(5, range(0, 901), 300.0, 25.0, lane=6, width=12.0),  # truck
        _highd_vehicle(6, range(0, 901), 250.0, 25.0, lane=6, preceding=5),
        _highd_vehicle(8, range(0, 501), 600.0, 25.0, lane=4),  # leaves at frame 500
        _highd_vehicle(7, range(0, 901), 550.0, 25.0, lane=4, preceding=8),
        _highd_vehicle(10, range(0, 1601), 900.0, 25.0, lane=[5] * 800 + [6] * 801),
        _highd_vehicle(9, range(0, 1601), 855.5, 25.0, lane=[5] * 800 + [6] * 801,
                       preceding=10),
    ], ignore_index=True)
    tracks.loc[(tracks.id == 1) & (tracks.frame == 0), "xVelocity"] = np.nan  # a bad row
    meta = pd.DataFrame({"id": [1, 2, 3, 4, 5, 6, 7, 8, 9, 10], "width": 4.5, "height": 1.8,
                         "initialFrame": 0, "finalFrame": 900, "numFrames": 901,
                         "class": ["Car", "Car", "Car", "Car", "Truck", "Car", "Car", "Car",
                                   "Car", "Car"],
                         "drivingDirection": [2, 2, 1, 1, 2, 2, 2, 2, 2, 2]})
    tp, mp = tmp_path / "01_tracks.csv", tmp_path / "01_tracksMeta.csv"
    tracks.to_csv(tp, index=False)
    meta.to_csv(mp, index=False)
    return tp, mp


def test_highd_pairs_and_counts(tmp_path):
    tp, mp = _highd_files(tmp_path)
    pairs, rep = load_highd(tp, mp, dataset="highd01")
    ids = sorted(p.pair_id for p in pairs)
    assert ids == sorted(["highd01_2_1_1", "highd01_4_3_0", "highd01_9_10_0",
                          "highd01_9_10_800"])
    assert rep.rows_dropped["missing_or_bad_value"] == 1
    assert rep.rows_dropped["leader_missing"] == 1 + 400  # bad leader row, vanished leader
    assert rep.rows_dropped["leader_not_automobile"] == 901
    assert rep.breaks["lane_change"] == 1
    assert rep.segments_dropped["too_short"] == 1  # 7 behind 8: 20 s
    for p in pairs:
        assert p.dt == pytest.approx(0.04)
        np.testing.assert_allclose(p.spacing, 40.0, atol=1e-6)  # both driving directions
        assert np.all(p.v_follower > 0)
    assert rep.pairs_kept == 4


def test_highd_missing_meta_columns(tmp_path):
    tp, _ = _highd_files(tmp_path)
    with pytest.raises(ValueError, match="meta columns"):
        load_highd(tp, pd.DataFrame({"id": [1]}))


# --------------------------------------------------------------------------- long format

def _long_with_defects() -> pd.DataFrame:
    pairs = [simulate_pair(P, pair_id=f"p{i}", n=501, seed=i) for i in range(5)]
    df = pairs_to_long(pairs, "syn")
    df.loc[(df.pair_id == "p0") & (df.t == 10.0), "v_follower"] = np.nan  # bad row -> gap
    df.loc[(df.pair_id == "p1") & (df.t >= 35.0), "lane"] = 2  # lane change at 35 s
    df.loc[(df.pair_id == "p2") & (df.t >= 15.0), "leader_id"] = 9  # new leader at 15 s
    df = df[~((df.pair_id == "p3") & (df.t > 20.0) & (df.t < 21.0))]  # missing samples
    df.loc[(df.pair_id == "p4") & (df.t == 40.0), "spacing"] += 3.0  # inconsistent spacing
    short = pairs_to_long([simulate_pair(P, pair_id="short", n=200, seed=9)], "syn")
    dup = df[(df.pair_id == "p4") & (df.t == 5.0)]
    return pd.concat([df, short, dup], ignore_index=True).sample(frac=1.0, random_state=0)


def test_long_format_defects_counted(tmp_path):
    path = tmp_path / "syn.csv.gz"
    _long_with_defects().to_csv(path, index=False)
    pairs, rep = load_long(path)
    ids = sorted(p.pair_id for p in pairs)
    # p0: 0-9.9 s too short, 10.1-50 s kept; p1: 0-34.9 kept, 35-50 too short; p2: 15-50 s kept;
    # p3: 0-20 s too short, 21-50 s short (29 s); p4: 0-39.9 kept, 40.1-50 short
    assert ids == ["p0_s101", "p1_s0", "p2_s150", "p4_s0"]
    assert rep.rows_dropped["missing_or_bad_value"] == 1
    assert rep.rows_dropped["spacing_mismatch"] == 1
    assert rep.rows_dropped["duplicate_time"] == 1
    assert rep.breaks["lane_change"] == 1 and rep.breaks["leader_change"] == 1
    assert rep.breaks["frame_gap"] == 3
    assert rep.segments_dropped["too_short"] == 1 + 1 + 1 + 2 + 1 + 1  # ...and "short"
    assert rep.rows_kept + rep.rows_dropped["in_short_stretch"] + 3 == rep.rows_read
    assert all(p.dataset == "syn" and p.duration >= 30.0 for p in pairs)


def test_long_format_missing_column():
    with pytest.raises(ValueError, match="missing columns"):
        load_long(pd.DataFrame({"pair_id": ["a"], "t": [0.0]}))


# --------------------------------------------------------------------------- windows, splits

def test_cut_windows_and_splits(tmp_path):
    long = simulate_pair(P, pair_id="long", n=4001, seed=1)  # 400 s
    short = simulate_pair(P, pair_id="short", n=601, seed=2)
    w = cut_windows([long, short], window_s=60.0, longer_than_s=300.0, min_s=30.0)
    assert [p.pair_id for p in w][:2] == ["long_w000", "long_w001"]
    assert len(w) == 1 + 7  # 6 full windows + a 40 s remainder, plus "short"
    assert w[0].duration == pytest.approx(60.0) and w[6].duration == pytest.approx(40.0)
    assert w[1].t0 == pytest.approx(60.0) and w[1].source_id == "long"
    np.testing.assert_allclose(w[1].x_follower[0], long.x_follower[600])
    pairs = [simulate_pair(P, pair_id=f"q{i}", n=50, seed=i) for i in range(20)]
    a1, a2 = assign_splits(pairs, SplitConfig(seed=3)), assign_splits(pairs[::-1],
                                                                      SplitConfig(seed=3))
    assert a1 == a2
    assert sorted(a1.values()).count("train") == 12 and sorted(a1.values()).count("test") == 4
    assert a1 != assign_splits(pairs, SplitConfig(seed=4))
    f = write_splits(tmp_path / "s.csv", pairs, a1, SplitConfig(seed=3))
    assert read_splits(f) == a1
    by_src = assign_splits(w, SplitConfig(by_source=True))
    assert len({by_src[p.pair_id] for p in w if p.source_id == "long"}) == 1


def test_batch_padding():
    a = simulate_pair(P, pair_id="a", n=50, seed=1)
    b = simulate_pair(P, pair_id="b", n=80, seed=2)
    batch = PairBatch.from_pairs([a, b])
    assert batch.x_follower.shape == (2, 80) and batch.mask.sum() == 130
    np.testing.assert_allclose(batch.spacing[0, :50], a.spacing)


def test_shared_i80_loads_whole():
    pairs, rep = load_shared("ngsim_i80")
    assert len(pairs) == 327 and rep.rows_kept == rep.rows_read
    assert sum(rep.rows_dropped.values()) == 0
