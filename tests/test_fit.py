"""Fitting: splits, variants, configs, export round trip, and keeping a stable teacher stable."""
from __future__ import annotations

import gzip
import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch

from kidl_sumo.model import load_model
from kidl_train.fit import (FitConfig, config_from_dict, export_model, fit_samples,
                            load_config, prepare_split, split_scenarios)
from kidl_train.losses import LossConfig, kidl_loss, monotonicity_penalty, wmape
from kidl_sumo.model import Domain
from kidl_train.student import StudentMLP

K1, K2 = 0.5, 0.5  # [1/s] speed and approach-rate gains of the stable teacher


def stable_teacher(v: np.ndarray, s: np.ndarray, dv: np.ndarray) -> np.ndarray:
    """A monotone, string-stable function: a = 2 tanh((K1 (V(s) - v) - K2 dv) / 2) [m/s^2],
    V(s) = 30 tanh(s / 50) m/s. At equilibrium the margin is K1 (K1 + 2 K2 - 2 V'(s)) >= 0.15."""
    V = 30.0 * np.tanh(s / 50.0)
    return 2.0 * np.tanh((K1 * (V - v) - K2 * dv) / 2.0)


def synthetic_samples(n: int, seed: int = 0, noise: float = 0.15) -> pd.DataFrame:
    """Samples table (load_recorded layout): n scenarios uniform over the domain x 5 answers."""
    rng = np.random.default_rng(seed)
    v = rng.uniform(0, 40, n).round(2)
    s = rng.uniform(0.1, 100, n).round(2)
    dv = rng.uniform(-5, 5, n).round(2)
    a = stable_teacher(v, s, dv)
    rows = []
    for i in range(n):
        for k in range(5):
            val = np.nan if rng.random() < 0.02 else round(float(a[i] + rng.normal(0, noise)), 1)
            rows.append({"sid": i, "sample": k, "style": "normal", "v": v[i], "s": s[i],
                         "dv": dv[i], "v_leader": v[i] - dv[i], "vacc": val})
    return pd.DataFrame(rows)


@pytest.fixture(scope="module")
def samples() -> pd.DataFrame:
    return synthetic_samples(500)


def small_config(variant: str, steps: int = 300, **loss: object) -> FitConfig:
    cfg = config_from_dict({
        "student": {"hidden": [32, 32]},
        "loss": {"mon_domain_points": 512, "eq_n_v": 21, **loss},
        "train": {"max_steps": steps, "warmup_steps": steps // 3, "min_steps": steps,
                  "stab_ramp_steps": steps // 3,
                  "eval_every": 25, "threads": 1, "lr": 5e-3},
        "stability": {"n_v": 41, "n_mono": 21},
        "val_domain_points": 512,
    }, variant=variant)
    return cfg


def test_split_by_scenario_is_seeded_and_disjoint() -> None:
    sids = np.arange(1000)
    a = split_scenarios(sids, [0.8, 0.1, 0.1], 3)
    b = split_scenarios(np.repeat(sids, 5)[::-1], [0.8, 0.1, 0.1], 3)
    for x, y in zip(a, b):
        assert np.array_equal(x, y)
    assert [len(x) for x in a] == [800, 100, 100]
    assert len(set(a[0]) | set(a[1]) | set(a[2])) == 1000
    c = split_scenarios(sids, [0.8, 0.1, 0.1], 4)
    assert not np.array_equal(a[2], c[2])


def test_variant_rows(samples: pd.DataFrame) -> None:
    valid = samples[samples.vacc.notna()]
    tr, _, _ = split_scenarios(samples.sid.unique(), [0.8, 0.1, 0.1], 0)
    basic = prepare_split(samples, "basic", 0, [0.8, 0.1, 0.1], 0.1)
    rand = prepare_split(samples, "random", 0, [0.8, 0.1, 0.1], 0.1)
    cons = prepare_split(samples, "consist", 0, [0.8, 0.1, 0.1], 0.1)
    assert len(basic.train_y) == int(valid.sid.isin(tr).sum())
    assert len(rand.train_y) == len(cons.train_y) == len(tr)
    assert np.array_equal(basic.test_y, cons.test_y)  # test is always the votes
    # random picks one of the scenario's own valid answers
    pool = valid[valid.sid.isin(tr)]
    for x, y in zip(rand.train_x[:20], rand.train_y[:20]):
        match = pool[(pool.v == x[0]) & (pool.s == x[1]) & (pool.dv == x[2])]
        assert y in set(match.vacc)


def test_config_toml(tmp_path: Path) -> None:
    p = tmp_path / "fit.toml"
    p.write_text('seed = 5\n[loss]\ntheta_str = 2.5\nstr_target = 0.02\n'
                 '[train]\nmax_steps = 10\n[student]\nhidden = [8]\n')
    cfg = load_config(p, variant="mono")
    assert (cfg.seed, cfg.variant, cfg.loss.theta_str, cfg.train.max_steps) == (5, "mono", 2.5, 10)
    assert cfg.student.hidden == [8] and cfg.loss.theta_mon == 5000.0
    p.write_text("[loss]\nthetastr = 1\n")
    with pytest.raises(ValueError, match="unknown LossConfig keys"):
        load_config(p)
    with pytest.raises(ValueError, match="variant"):
        FitConfig(variant="nope")


def test_losses_terms() -> None:
    jac = torch.tensor([[0.5, -0.2, 0.3], [-0.1, 0.1, -0.1]])
    # d_v 0: f_v > 0 not penalised; f_s < 0 and f_dv > 0 in row 0: (0.2 + 0.3) / 2
    assert float(monotonicity_penalty(jac, [0.0, 1.0, 1.0])) == pytest.approx(0.25)
    assert wmape(torch.tensor([1.0, -1.0]), torch.tensor([2.0, -2.0])) == pytest.approx(0.5)
    m = StudentMLP()
    x = torch.rand(10, 3) * 10
    y = torch.zeros(10)
    total, parts = kidl_loss(m, x, y, LossConfig(), Domain(), True, True)
    total.backward()
    assert {"mse", "c_mon"} <= set(parts)
    assert all(p.grad is not None for p in m.parameters())


def test_fit_stable_teacher_stays_stable_and_exports(samples: pd.DataFrame, tmp_path: Path
                                                     ) -> None:
    """Training KIDL on labels of a monotone, string-stable function keeps both properties."""
    res = fit_samples(samples, small_config("kidl", steps=450))
    st = res.stability
    assert st["monotonicity_violation_share"] == 0.0, st["monotonicity_violation_share"]
    assert st["string_stable"] and st["local_stable"]
    assert st["min_string_margin"] > 0.01
    assert res.metrics["test_wmape"] < 0.35
    # equilibria close to the teacher's s_e = 50 atanh(v / 30)
    mid = [e for e in st["equilibria"] if 8 <= e["v"] <= 25]
    assert mid
    for e in mid:
        assert e["s"] == pytest.approx(50 * math.atanh(e["v"] / 30), rel=0.25, abs=3.0), e
    path = export_model(res, tmp_path / "k.pt", name="k", teacher="synthetic",
                        style="normal", prompt_hash=None, label_set_hash="x")
    model = load_model(path)
    md = model.card.metadata
    assert md["training"]["variant"] == "kidl"
    assert md["training"]["config"]["loss"]["str_target"] == pytest.approx(0.01)
    assert md["stability"]["string_stable"] is True
    x = np.column_stack([np.full(5, 10.0), np.linspace(5, 80, 5), np.zeros(5)])
    with torch.no_grad():
        want = res.model(torch.tensor(x, dtype=torch.float32)).numpy()
    np.testing.assert_allclose(model.predict_rows(x), want, rtol=1e-5, atol=1e-6)


def _write_recorded(path: Path, df: pd.DataFrame) -> None:
    with gzip.open(path, "wt") as fh:
        for r in df.itertuples():
            content = "Reasoning.\n" + (json.dumps({"vacc": r.vacc}) if not math.isnan(r.vacc)
                                         else "no idea")
            fh.write(json.dumps({"sid": r.sid, "sample": r.sample, "style": r.style, "v": r.v,
                                 "s": r.s, "dv": r.dv, "v_leader": r.v_leader,
                                 "user_message": "", "content": content}) + "\n")


def test_cli_fit_and_stability(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from kidl_train.cli import main

    lab = tmp_path / "labels.jsonl.gz"
    _write_recorded(lab, synthetic_samples(120, seed=2))
    cfg = tmp_path / "c.toml"
    cfg.write_text("[train]\nmax_steps = 60\nwarmup_steps = 20\nmin_steps = 60\nthreads = 1\n"
                   "[student]\nhidden = [16]\n[loss]\nmon_domain_points = 128\neq_n_v = 11\n"
                   "[stability]\nn_v = 11\nn_mono = 9\n")
    out = tmp_path / "m.pt"
    rc = main(["fit", "--variant", "kidl", "--labels", str(lab), "--out", str(out),
               "--config", str(cfg), "--no-progress", "--seed", "1"])
    assert rc == 0
    text = capsys.readouterr().out
    assert "test WMAPE" in text
    card = load_model(out).card
    assert card.metadata["teacher"] == "recorded: labels.jsonl.gz"
    assert card.metadata["training"]["seed"] == 1
    assert card.metadata["label_set_hash"]
    rc = main(["stability", str(out), "--out", str(tmp_path / "rep"), "--n-v", "11",
               "--n-mono", "9"])
    assert rc == 0
    assert (tmp_path / "rep" / "m_string.png").exists()
    rep = json.loads((tmp_path / "rep" / "m_stability.json").read_text())
    assert rep["monotonicity_grid_points"] == 9**3


@pytest.mark.slow
def test_fit_stable_teacher_all_variants(samples: pd.DataFrame) -> None:
    """Every variant fits the stable teacher; mono and kidl stay monotone on the grid."""
    for variant in ("basic", "random", "consist", "mono", "kidl"):
        res = fit_samples(samples, small_config(variant, steps=600))
        assert res.metrics["test_wmape"] < 0.5, variant
        if variant in ("mono", "kidl"):
            assert res.stability["monotonicity_violation_share"] == 0.0, variant


def test_weighted_mse_is_the_weighted_mean() -> None:
    m = StudentMLP()
    x = torch.rand(6, 3) * 10
    y = torch.arange(6.0)
    w = torch.tensor([1.0, 1.0, 1.0, 3.0, 3.0, 3.0])
    with torch.no_grad():
        err = (m(x) - y) ** 2
    _, parts = kidl_loss(m, x, y, LossConfig(), Domain(), False, False, weight=w)
    assert parts["mse"] == pytest.approx(float((w * err).sum() / w.sum()), rel=1e-5)
    _, plain = kidl_loss(m, x, y, LossConfig(), Domain(), False, False)
    assert plain["mse"] == pytest.approx(float(err.mean()), rel=1e-5)


def test_domain_check_refuses_or_drops(samples: pd.DataFrame) -> None:
    from kidl_train.fit import check_domain

    far = samples.copy()
    far.loc[far["sid"] < 7, "dv"] = 12.0  # seven scenarios closing in fast
    dom = Domain(v=(0.0, 40.0), s=(0.1, 100.0), dv=(-5.0, 5.0))
    with pytest.raises(ValueError, match=r"wide\.jsonl: 7 of 500 scenarios lie outside"):
        check_domain(far, dom, "wide.jsonl")
    kept, dropped = check_domain(far, dom, "wide.jsonl", "drop")
    assert dropped == 7 and kept["sid"].nunique() == 493
    kept, dropped = check_domain(far, Domain(v=(0.0, 40.0), s=(0.1, 100.0), dv=(-40.0, 40.0)),
                                 "wide.jsonl")
    assert dropped == 0 and len(kept) == len(far)


def test_label_sets_in_toml_and_validation(tmp_path: Path) -> None:
    p = tmp_path / "fit.toml"
    p.write_text('labels = ["a.jsonl", {file = "b.jsonl", weight = 0.5}]\n'
                 'domain_dv = [-40.0, 40.0]\n')
    cfg = load_config(p)
    assert [(ls.file, ls.weight) for ls in cfg.labels] == [("a.jsonl", 1.0), ("b.jsonl", 0.5)]
    assert cfg.domain.dv == (-40.0, 40.0)
    with pytest.raises(ValueError, match="weight"):
        config_from_dict({"labels": [{"file": "a", "weight": -1}]})
    with pytest.raises(ValueError, match="domain_check"):
        config_from_dict({"domain_check": "ignore"})


def test_cli_fit_several_label_sets(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Two sets with weights: each says what it contributed; the card lists both and its
    label coverage; a set outside the domain is refused with one line, exit 2."""
    from kidl_sumo.coverage import Coverage
    from kidl_train.cli import main

    a, b = tmp_path / "a.jsonl.gz", tmp_path / "b.jsonl.gz"
    _write_recorded(a, synthetic_samples(100, seed=3))
    wide = synthetic_samples(60, seed=4)
    wide["sid"] += 1000
    wide["s"] = wide["s"] * 2.0  # gaps up to 200 m
    _write_recorded(b, wide)
    cfg = tmp_path / "c.toml"
    cfg.write_text("domain_s = [0.1, 200.0]\n"
                   "[train]\nmax_steps = 40\nwarmup_steps = 20\nmin_steps = 40\nthreads = 1\n"
                   "[student]\nhidden = [8]\n[loss]\nmon_domain_points = 64\neq_n_v = 5\n"
                   "[stability]\nn_v = 5\nn_mono = 5\n")
    out = tmp_path / "m.pt"
    rc = main(["fit", "--variant", "mono", "--labels", str(a), "--labels", str(b),
               "--weight", "1", "--weight", "0.5", "--out", str(out), "--config", str(cfg),
               "--no-progress"])
    assert rc == 0
    text = capsys.readouterr().out
    assert "label set a.jsonl.gz (weight 1): 80 train / 10 val / 10 test" in text
    assert "label set b.jsonl.gz (weight 0.5): 48 train / 6 val / 6 test" in text
    md = load_model(out).card.metadata
    sets = md["training"]["labels"]["sets"]
    assert [(s["file"], s["weight"]) for s in sets] == [("a.jsonl.gz", 1.0), ("b.jsonl.gz", 0.5)]
    assert md["teacher"] == "recorded: a.jsonl.gz + b.jsonl.gz"
    cov = Coverage.from_metadata(md)
    assert cov is not None and cov.n_labels == 160
    assert cov.covered(np.array([[10.0, 150.0, 0.0]]))[0] or cov.s_dv[-3:].sum() > 0
    # the same labels against the default 100 m gap domain: refused, one line, exit 2
    cfg.write_text(cfg.read_text().replace("domain_s = [0.1, 200.0]\n", ""))
    rc = main(["fit", "--labels", str(a), "--labels", str(b), "--out", str(tmp_path / "n.pt"),
               "--config", str(cfg), "--no-progress"])
    err = capsys.readouterr().err
    assert rc == 2 and "b.jsonl.gz" in err and "outside the fit domain" in err
    assert not (tmp_path / "n.pt").exists()
    rc = main(["fit", "--labels", str(a), "--weight", "1", "--weight", "2", "--out",
               str(tmp_path / "n.pt"), "--config", str(cfg), "--no-progress"])
    assert rc == 2 and "--weight" in capsys.readouterr().err


def test_python_m_cli_reports_user_errors_in_one_line(tmp_path: Path) -> None:
    """``python -m kidl_train.cli`` (a second copy of the module as __main__) still turns a
    user error into one line and exit code 2, not a traceback."""
    import subprocess
    import sys

    from kidl_train.paths import repo_root

    lab = tmp_path / "a.jsonl.gz"
    far = synthetic_samples(20, seed=5)
    far["dv"] = 12.0
    _write_recorded(lab, far)
    r = subprocess.run([sys.executable, "-m", "kidl_train.cli", "fit", "--labels", str(lab),
                        "--out", str(tmp_path / "m.pt"), "--no-progress"],
                       capture_output=True, text=True, cwd=repo_root(), timeout=120)
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr and "outside the fit domain" in r.stderr
