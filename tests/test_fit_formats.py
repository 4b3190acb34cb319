"""``kidl-train fit`` writes TorchScript and torch.export files with the same card (fails on
1bed3f3: no ``--pt2`` option, no ``.pt2`` format)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from kidl_sumo.model import load_model, read_card
from test_fit import _write_recorded, synthetic_samples


def test_cli_fit_writes_pt_and_pt2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from kidl_train.cli import main

    lab = tmp_path / "labels.jsonl.gz"
    _write_recorded(lab, synthetic_samples(80, seed=3))
    cfg = tmp_path / "c.toml"
    cfg.write_text("[train]\nmax_steps = 30\nwarmup_steps = 10\nmin_steps = 30\nthreads = 1\n"
                   "[student]\nhidden = [8]\n[loss]\nmon_domain_points = 64\neq_n_v = 7\n"
                   "[stability]\nn_v = 7\nn_mono = 5\n")
    out = tmp_path / "m.pt"
    rc = main(["fit", "--labels", str(lab), "--out", str(out), "--config", str(cfg),
               "--no-progress", "--pt2"])
    assert rc == 0
    assert "m.pt2 (torch.export" in capsys.readouterr().out
    ts, ep = load_model(out), load_model(tmp_path / "m.pt2")
    assert (ts.card.format, ep.card.format) == ("torchscript", "export")
    assert ep.card.metadata == ts.card.metadata
    x = ts.domain.grid(7)
    np.testing.assert_allclose(ep.predict_rows(x), ts.predict_rows(x), rtol=1e-5, atol=1e-5)
    # an --out ending in .pt2 writes that format alone
    rc = main(["fit", "--labels", str(lab), "--out", str(tmp_path / "only.pt2"), "--config",
               str(cfg), "--no-progress"])
    assert rc == 0 and read_card(tmp_path / "only.pt2").format == "export"
    assert not (tmp_path / "only.pt").exists()
