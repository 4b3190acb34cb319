"""End-to-end ``kidl-train evaluate`` on small synthetic datasets in the shared long format."""
from __future__ import annotations

import json

import pandas as pd
import pytest
from cf_synth import pairs_to_long, simulate_pair

from kidl_sumo.idm import IDMParameters, save_idm
from kidl_train.cli_evaluate import main
from kidl_train.evaluate import aggregate, bootstrap_aggregate, build_table
from kidl_train.loaders import SHARED_DATASETS

PARAMS = {
    "ngsim_i80": IDMParameters(v0=18.0, T=1.2, s0=2.0, a=1.0, b=1.5),
    "ngsim_zhu2020": IDMParameters(v0=22.0, T=1.6, s0=2.5, a=1.5, b=2.0),
    "openacc": IDMParameters(v0=30.0, T=1.0, s0=3.0, a=0.8, b=1.2),
}


@pytest.fixture(scope="module")
def shared(tmp_path_factory):
    root = tmp_path_factory.mktemp("data")
    (root / "trajectories").mkdir()
    for i, (name, p) in enumerate(PARAMS.items()):
        if name == "openacc":  # two long pairs, cut into 60 s windows by evaluate
            pairs = [simulate_pair(p, pair_id=f"oa{k}", n=3601, seed=50 + k, v_mean=20.0,
                                   length_leader=0.0) for k in range(2)]
        else:
            pairs = [simulate_pair(p, pair_id=f"{name}_{k}", n=351, seed=10 * i + k,
                                   v_mean=6.0 + k) for k in range(10)]
        pairs_to_long(pairs, name).to_csv(root / "trajectories" / SHARED_DATASETS[name].file,
                                          index=False)
    return root


def test_aggregate_matches_paper_table():
    """The paper's IDM* (4.769, 6.987, 4.715) aggregates to 5.311 and IDM to 6.218."""
    star = {"a": 4.769, "b": 6.987, "c": 4.715}
    assert aggregate(star, star) == pytest.approx(5.311, abs=1e-3)
    assert aggregate({"a": 4.769, "b": 7.972, "c": 6.466}, star) == pytest.approx(6.218,
                                                                                   abs=1e-3)
    long = pd.DataFrame({"train_data": ["x"] * 3, "model": ["m"] * 3, "test_data": list("abc"),
                         "spacing_rmse": [4.769, 7.972, 6.466], "collisions": [0, 1, 2],
                         "pairs": 10, "samples": 100, "wmape": 0.5, "speed_rmse": 1.0,
                         "clamped_share": 0.0})
    t = build_table(long, star, list("abc"))
    assert t.loc[0, "collisions"] == 3 and t.loc[0, "aggregated"] == pytest.approx(6.218, 1e-3)


def test_bootstrap_paired_ranking():
    rows = []
    for d, star in (("a", 4.0), ("b", 6.0)):
        for k in range(20):
            for model, train, err in (("IDM", d, star), ("IDM", "b" if d == "a" else "a",
                                                          star * 1.5), ("good", "x", star * 0.9)):
                rows.append({"train_data": train, "model": model, "test_data": d,
                             "pair_id": f"{d}{k}", "samples": 100,
                             "spacing_rmse": err * (1 + 0.3 * ((k * 7) % 5 - 2) / 2)})
    b = bootstrap_aggregate(pd.DataFrame(rows), ["a", "b"], n_boot=300,
                            ranking=[("x", "good"), ("a", "IDM")]).set_index("model")
    good = b.loc["good"]
    assert good["p_best"] == 1.0 and good["aggregated_lo"] <= good["aggregated_hi"]
    assert good["p_beats_next"] == 1.0 and b["p_beats_next"].isna().sum() == 2


def test_evaluate_end_to_end(shared, tmp_path, monkeypatch):
    monkeypatch.setenv("KIDL_DATA_DIR", str(shared))
    save_idm(tmp_path / "models" / "kidl-test.pt", PARAMS["ngsim_i80"], name="kidl-test")
    out = tmp_path / "gen"
    rc = main(["--out", str(out), "--models", str(tmp_path / "models" / "kidl*.pt"),
               "--seed", "7", "--ga-popsize", "4", "--ga-generations", "6", "--epochs", "2"])
    assert rc == 0
    for f in ("generalization.md", "generalization.csv", "generalization.png",
              "results_long.csv", "per_pair.csv", "summary.json", "splits/openacc.csv",
              "models/idm_ngsim_i80.pt", "models/dnn_openacc.pt", "models/pidl_ngsim_zhu2020.pt"):
        assert (out / f).is_file(), f
    table = pd.read_csv(out / "generalization.csv")
    assert len(table) == 3 * 3 + 1  # 3 baselines x 3 train sets + the KIDL file
    assert list(table["rank"]) == list(range(1, 11))
    assert table["aggregated"].is_monotonic_increasing
    row = table[table.model == "KIDL-test"].iloc[0]
    summary = json.loads((out / "summary.json").read_text())
    n_test = sum(summary["datasets"][d]["split_sizes"]["test"] for d in PARAMS)
    assert row["train_data"] == "LLM labels" and row["test_pairs"] == n_test == 2 + 2 + 3
    assert summary["seed"] == 7
    assert summary["datasets"]["openacc"]["evaluated_pairs"]["pairs"] == 12  # 2 x 360 s / 60 s
    long = pd.read_csv(out / "results_long.csv")
    star = summary["normaliser_idm_star"]
    for d in PARAMS:
        own = long[(long.model == "IDM") & (long.train_data == d) & (long.test_data == d)]
        assert own["spacing_rmse"].iloc[0] == pytest.approx(star[d], rel=1e-3)
    splits = pd.read_csv(out / "splits" / "ngsim_i80.csv")
    assert splits["split"].value_counts().to_dict() == {"train": 6, "val": 2, "test": 2}
    assert table["p_best"].sum() == pytest.approx(1.0)
    assert (table["aggregated_lo"] <= table["aggregated_hi"]).all()
    md = (out / "generalization.md").read_text()
    assert "IDM*" in md and "KIDL-test" in md


def test_register_adds_evaluate_subcommand():
    import argparse

    from kidl_train import cli_evaluate
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="command")
    cli_evaluate.register(sub)
    args = ap.parse_args(["evaluate", "--out", "x", "--datasets", "openacc", "--seed", "3"])
    assert args.func is cli_evaluate.cmd_evaluate and args.seed == 3
    assert args.datasets == ["openacc"] and args.models == cli_evaluate.DEFAULT_MODELS
    # the README table has the reference IDM: the default finds it in the repository
    found = cli_evaluate.find_models(args.models)
    assert any(f.endswith("models/idm.pt") for f in found)
    assert any(f.endswith("models/kidl.pt") for f in found)


def test_unknown_dataset_is_refused(tmp_path):
    assert main(["--out", str(tmp_path), "--datasets", "nope"]) == 2


@pytest.mark.slow
def test_evaluate_on_shared_subset(tmp_path):
    """The real shared sets, 30 pairs each, small GA: runs and ranks (slow, ~1 min)."""
    idm = save_idm(tmp_path / "idm.pt")
    out = tmp_path / "gen"
    assert main(["--out", str(out), "--models", str(idm), "--max-pairs", "30",
                 "--ga-popsize", "4", "--ga-generations", "8", "--epochs", "3"]) == 0
    table = pd.read_csv(out / "generalization.csv")
    assert len(table) == 10 and table["aggregated"].notna().all()
