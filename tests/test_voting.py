"""Majority vote, its tie rule, agreement and hallucination statistics, label-set hash."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kidl_train.voting import discretise, label_set_hash, majority_vote, vote_stats


def _samples(groups: dict[int, list[float]], style: str = "normal") -> pd.DataFrame:
    rows = []
    for sid, vals in groups.items():
        for k, a in enumerate(vals):
            rows.append({"sid": sid, "sample": k, "style": style, "v": 10.0 + sid, "s": 20.0,
                         "dv": 0.0, "v_leader": 10.0 + sid, "vacc": a})
    return pd.DataFrame(rows)


def _vote(vals: list[float]) -> float:
    return float(majority_vote(_samples({0: vals}))["vacc"].iloc[0])


def test_plain_majority() -> None:
    assert _vote([1.0, 1.0, 1.0, -5.0, 0.2]) == pytest.approx(1.0)
    assert _vote([1.04, 0.96, 1.0, -5.0, 0.2]) == pytest.approx(1.0)  # same 0.1 bin


def test_discretise_half_up() -> None:
    assert discretise(np.array([0.05, -0.05, 0.3, -0.25, 0.149]), 0.1).tolist() == \
        [1.0, 0.0, 3.0, -2.0, 1.0]


def test_tie_rule_closest_to_median() -> None:
    # bins 0.5 (x2) and -1.0 (x2), median of all five is 0.5 -> 0.5 wins
    assert _vote([0.5, 0.5, -1.0, -1.0, 2.0]) == pytest.approx(0.5)
    # median -1.0 -> -1.0 wins
    assert _vote([0.5, 0.5, -1.0, -1.0, -3.0]) == pytest.approx(-1.0)


def test_tie_rule_smaller_magnitude_then_lower() -> None:
    # two bins, median halfway: equal distance -> smaller magnitude (0.2 over -0.4)
    assert _vote([0.2, 0.2, -0.4, -0.4]) == pytest.approx(0.2)
    # symmetric: +0.5 / -0.5, median 0 -> same magnitude -> the lower one
    assert _vote([0.5, -0.5]) == pytest.approx(-0.5)
    # all five different: median sample's bin wins
    assert _vote([3.0, -2.0, 0.7, 1.1, -0.3]) == pytest.approx(0.7)


@settings(max_examples=20, deadline=None)
@given(st.lists(st.lists(st.floats(-5, 5, allow_nan=False), min_size=1, max_size=7),
                min_size=1, max_size=30), st.randoms())
def test_vote_is_order_independent(groups: list[list[float]], rnd) -> None:
    shuffled = []
    for vals in groups:
        s = list(vals)
        rnd.shuffle(s)
        shuffled.append(s)
    a = majority_vote(_samples(dict(enumerate(groups))))
    b = majority_vote(_samples(dict(enumerate(shuffled))))
    assert a["vacc"].tolist() == b["vacc"].tolist()
    for sid, vals in enumerate(groups):  # the winner is a bin with the top count
        counts = pd.Series(discretise(np.array(vals), 0.1)).value_counts()
        assert counts[round(a["vacc"].iloc[sid] / 0.1)] == counts.max()


def test_invalid_samples_and_empty_scenarios() -> None:
    df = _samples({0: [1.0, math.nan, 1.0, math.nan, 2.0], 1: [math.nan] * 5})
    v = majority_vote(df)
    assert v["sid"].tolist() == [0]
    assert v["n_valid"].tolist() == [3]
    assert v["agreement"].iloc[0] == pytest.approx(2 / 3)
    kept = majority_vote(df, keep_empty=True)
    assert kept["sid"].tolist() == [0, 1] and math.isnan(kept["vacc"].iloc[1])
    for c in ("sid", "v", "s", "dv", "vacc", "n_valid", "agreement"):
        assert c in v.columns


def test_stats_hallucinations_and_distribution() -> None:
    df = _samples({0: [1.0, 1.0, 1.0, 1.0, -4.0],      # one hallucination
                   1: [0.0, 0.0, 0.0, 0.0, 0.0],        # unanimous
                   2: [0.5, 0.5, 1.5, 1.6, -0.6]})      # 1.6 and -0.6 are > 1 away? -0.6: 1.1
    v = majority_vote(df)
    s = vote_stats(df, v)
    assert s.n_scenarios == 3 and s.n_voted == 3
    assert s.agreement_distribution == {"2/5": 1, "4/5": 1, "5/5": 1}
    assert s.unanimous_share == pytest.approx(1 / 3)
    assert s.n_hallucinations == 3   # -4.0 (sid 0); 1.6 and -0.6 (sid 2, vote 0.5)
    assert s.mean_agreement == pytest.approx((0.8 + 1.0 + 0.4) / 3)
    # exactly 1.0 away is not a hallucination
    s2 = vote_stats(_samples({0: [0.0, 0.0, 1.0]}), majority_vote(_samples({0: [0.0, 0.0, 1.0]})))
    assert s2.n_hallucinations == 0


def test_styles_never_mix() -> None:
    df = pd.concat([_samples({0: [1.0]}, "normal"), _samples({0: [2.0]}, "aggressive")])
    with pytest.raises(ValueError, match="styles"):
        majority_vote(df)


def test_label_set_hash() -> None:
    a = _samples({0: [1.0, 1.1], 1: [0.0, 0.0]})
    b = a.sample(frac=1.0, random_state=3)
    assert label_set_hash(a) == label_set_hash(b)  # row order does not matter
    c = a.copy()
    c.loc[0, "vacc"] = 1.2
    assert label_set_hash(a) != label_set_hash(c)
    d = a.copy()
    d["style"] = "cautious"
    assert label_set_hash(a) != label_set_hash(d)
    assert len(label_set_hash(a)) == 16


def test_shared_label_set_votes() -> None:
    from kidl_train.recorded import default_label_path, load_recorded

    path = default_label_path("normal")

    df = load_recorded(path)
    v = majority_vote(df)
    s = vote_stats(df, v)
    print(f"shared v1: mean agreement {s.mean_agreement:.3f}, hallucinations "
          f"{s.n_hallucinations}/{s.n_valid}, ties {s.n_ties}")
    assert len(v) == 2000 and (v["n_valid"] == 5).all()
    assert 0.5 < s.mean_agreement < 1.0
    assert s.n_hallucinations < 100
    assert label_set_hash(path) == label_set_hash(df)
