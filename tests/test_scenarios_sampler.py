"""Scenario sampler: distributions, bounds, rejection of negative leader speeds, seeding."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.stats import truncnorm

from kidl_train.scenarios import (ScenarioConfig, TruncNormal, read_scenarios, sample_scenarios,
                                  write_scenarios)


@pytest.fixture(scope="module")
def big() -> "object":
    return sample_scenarios(ScenarioConfig(n=20_000, seed=7))


def test_columns_bounds_and_consistency(big) -> None:
    df = big
    assert list(df.columns) == ["sid", "v", "s", "dv", "v_leader"]
    assert df["sid"].is_unique and df["sid"].iloc[0] == 0
    assert df["v"].between(0, 40).all()
    assert df["s"].between(0.1, 100).all()
    assert df["dv"].between(-5, 5).all()
    assert (df["v_leader"] >= 0).all()
    assert np.allclose(df["v"] - df["v_leader"], df["dv"], atol=0.011)
    assert np.allclose(df[["v", "s", "dv"]].to_numpy() * 100,
                       np.round(df[["v", "s", "dv"]].to_numpy() * 100), atol=1e-6)


def test_marginal_statistics(big) -> None:
    # s is independent of the rejection (which depends on v and dv only): exact truncnorm
    s_ref = truncnorm(((0.1 - 15) / 15), ((100 - 15) / 15), loc=15, scale=15)
    assert big["s"].mean() == pytest.approx(s_ref.mean(), abs=0.3)
    assert big["s"].std() == pytest.approx(s_ref.std(), abs=0.3)
    # v: truncnorm on [0, 40], slightly shifted up by rejecting v < dv
    v_ref = truncnorm(-1.0, 25 / 15, loc=15, scale=15)
    assert big["v"].mean() == pytest.approx(v_ref.mean(), abs=0.6)
    assert big["dv"].mean() == pytest.approx(0.0, abs=0.1)
    dv_ref = truncnorm(-2.5, 2.5, loc=0, scale=2)
    assert big["dv"].std() == pytest.approx(dv_ref.std(), abs=0.05)


def test_seeding() -> None:
    a = sample_scenarios(ScenarioConfig(n=300, seed=1))
    b = sample_scenarios(ScenarioConfig(n=300, seed=1))
    c = sample_scenarios(ScenarioConfig(n=300, seed=2))
    assert a.equals(b)
    assert not a.equals(c)


def test_configurable_ranges_and_uniform() -> None:
    cfg = ScenarioConfig.from_dict({"n": 500, "seed": 3, "v": {"mean": 30, "std": 2, "lo": 25,
                                                               "hi": 35},
                                    "sid_start": 100})
    df = sample_scenarios(cfg)
    assert df["v"].between(25, 35).all() and df["sid"].iloc[0] == 100
    u = sample_scenarios(ScenarioConfig(n=2000, seed=3, distribution="uniform"))
    assert u["s"].max() > 90 and u["s"].min() < 10
    with pytest.raises(ValueError):
        ScenarioConfig.from_dict({"bogus": 1})
    with pytest.raises(ValueError):
        TruncNormal(0, -1, 0, 1)


def test_reproduces_shared_scenarios() -> None:
    from kidl_train.recorded import default_label_path, load_recorded

    path = default_label_path("normal")

    ref = load_recorded(path).groupby("sid").first().reset_index()
    df = sample_scenarios(ScenarioConfig(n=2000, seed=20261213))
    assert np.array_equal(df[["v", "s", "dv", "v_leader"]].to_numpy(),
                          ref[["v", "s", "dv", "v_leader"]].to_numpy())


def test_write_read_roundtrip(tmp_path: Path) -> None:
    df = sample_scenarios(ScenarioConfig(n=50))
    for name in ("sc.csv", "sc.parquet"):
        p = write_scenarios(df, tmp_path / name)
        back = read_scenarios(p)
        assert np.allclose(back[["v", "s", "dv", "v_leader"]], df[["v", "s", "dv", "v_leader"]])
        assert (tmp_path / (name + ".json")).exists()
    bad = df.copy()
    bad.loc[3, "dv"] = 9.0
    bad.to_csv(tmp_path / "bad.csv", index=False)
    with pytest.raises(ValueError, match="dv must equal"):
        read_scenarios(tmp_path / "bad.csv")
    df.drop(columns=["s"]).to_csv(tmp_path / "nos.csv", index=False)
    with pytest.raises(ValueError, match="lacks columns"):
        read_scenarios(tmp_path / "nos.csv")
    with pytest.raises(ValueError, match=".csv or .parquet"):
        write_scenarios(df, tmp_path / "x.txt")


def test_from_toml(tmp_path: Path) -> None:
    p = tmp_path / "c.toml"
    p.write_text("[scenarios]\nn = 10\nseed = 5\n[scenarios.dv]\nmean = 0\nstd = 1\nlo = -2\n"
                 "hi = 2\n")
    cfg = ScenarioConfig.from_toml(p)
    assert cfg.n == 10 and cfg.dv == TruncNormal(0, 1, -2, 2)
