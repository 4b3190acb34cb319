"""``kidl-train sample | label | votes`` end to end, and their one-line errors."""
from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest

from kidl_train.cli_labels import main
from kidl_train.fake_teacher import FakeTeacherServer
from kidl_train.recorded import default_label_path

pytestmark = pytest.mark.timeout(60)


def test_sample_label_votes(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    sc = tmp_path / "sc.parquet"
    assert main(["sample", "--out", str(sc), "--n", "6", "--seed", "3",
                 "--v", "20", "5", "10", "30"]) == 0
    df = pd.read_parquet(sc)
    assert len(df) == 6 and df["v"].between(10, 30).all()
    assert json.loads(Path(str(sc) + ".json").read_text())["config"]["seed"] == 3
    cache = tmp_path / "c.jsonl"
    with FakeTeacherServer() as srv:
        rc = main(["label", "--scenarios", str(sc), "--base-url", srv.base_url, "--model", "fk",
                   "--cache", str(cache), "--samples", "3", "--no-progress",
                   "--price-prompt", "0.5", "--price-completion", "1.5", "--style", "cautious"])
    assert rc == 0
    out = capsys.readouterr().out
    assert "18 answered" in out and "estimated cost" in out and "(cautious)" in out
    votes = tmp_path / "v.csv"
    assert main(["votes", str(cache), "--out", str(votes), "--stats-json",
                 str(tmp_path / "s.json")]) == 0
    out = capsys.readouterr().out
    assert "parsed 18 (100.00%)" in out and "hallucinations" in out
    v = pd.read_csv(votes)
    assert len(v) == 6 and set(v["style"]) == {"cautious"}
    stats = json.loads((tmp_path / "s.json").read_text())
    assert stats["parse"]["n_parsed"] == 18 and "label_set_hash" in stats


def test_votes_on_recorded(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = default_label_path("aggressive")

    assert main(["votes", str(path), "--out", str(tmp_path / "v.parquet")]) == 0
    out = capsys.readouterr().out
    assert "answers 5000" in out and "scenarios 1000" in out
    assert len(pd.read_parquet(tmp_path / "v.parquet")) == 1000


@pytest.mark.parametrize("argv,msg", [
    (["votes", "missing.jsonl", "--out", "v.csv"], "no such label file"),
    (["label", "--scenarios", "nope.csv", "--base-url", "http://127.0.0.1:9/v1", "--model", "m",
      "--cache", "c.jsonl"], "no such scenario file"),
    (["label", "--scenarios", "bad.csv", "--base-url", "http://127.0.0.1:9/v1", "--model", "m",
      "--cache", "c.jsonl"], "lacks columns"),
    (["label", "--scenarios", "sc.csv", "--base-url", "127.0.0.1:9", "--model", "m",
      "--cache", "c.jsonl"], "http://"),
    (["label", "--scenarios", "sc.csv", "--base-url", "http://127.0.0.1:9/v1", "--model", "m",
      "--cache", "c.jsonl", "--api-key-env", "KIDL_SURELY_UNSET_VAR"], "is not set"),
    (["sample", "--out", "sc.txt", "--n", "3"], ".csv or .parquet"),
    (["sample", "--out", "sc2.csv", "--n", "0"], "n must be >= 1"),
    (["votes", "bad.csv", "--out", "v.csv"], "no label records"),
])
def test_one_line_errors(argv: list[str], msg: str, tmp_path: Path,
                         monkeypatch: pytest.MonkeyPatch,
                         capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.chdir(tmp_path)
    Path("bad.csv").write_text("a,b\n1,2\n")
    Path("sc.csv").write_text("sid,v,s,dv,v_leader\n0,10,20,1,9\n")
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert msg in err and len(err.splitlines()) == 1 and err.startswith("kidl-train ")


def test_registered_in_kidl_train_cli() -> None:
    from kidl_train import cli

    try:
        parser = cli.build_parser()
    except ImportError as exc:  # another group's module not there yet
        pytest.skip(f"kidl-train parser incomplete: {exc}")
    ns = parser.parse_args(["votes", "x.jsonl", "--out", "v.csv"])
    assert ns.func.__name__ == "cmd_votes"
