"""Label coverage grids and run input histograms (kidl_sumo.coverage): counts, the share of
inputs outside the coverage, the card round trip and the picture."""
from __future__ import annotations

import json

import numpy as np
import pytest

from kidl_sumo.coverage import DEFAULT_BINS, Coverage, InputHistogram, coverage_lines


def _rows(n: int, seed: int, v=(0, 40), s=(0.1, 100), dv=(-5, 5)) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.uniform(*v, n), rng.uniform(*s, n), rng.uniform(*dv, n)])


@pytest.fixture(scope="module")
def cov() -> Coverage:
    return Coverage.from_inputs(_rows(3000, 0), source="test labels")


def test_grids_count_every_label_once(cov: Coverage) -> None:
    assert cov.s_dv.sum() == cov.v_dv.sum() == 3000
    assert cov.s_dv.shape == (len(DEFAULT_BINS["s"]) - 1, len(DEFAULT_BINS["dv"]) - 1)
    ext = cov.extent()
    assert ext["dv"] == [-5.0, 5.0] and ext["s"][1] == 100.0


def test_share_outside_is_exact(cov: Coverage) -> None:
    inside = _rows(500, 1, s=(5, 90), dv=(-4, 4))  # well inside the labelled box
    far = _rows(300, 2, s=(120, 240), dv=(-30, -10))  # far gaps, leader pulling away
    beyond = np.array([[10.0, 400.0, 0.0], [10.0, 20.0, np.nan]])  # off the grid
    h = InputHistogram(cov.bins)
    h.add(inside)
    assert h.share_outside(cov) == pytest.approx(1 - cov.covered(inside).mean())
    assert h.share_outside(cov) < 0.05
    h.add(far)
    h.add(beyond)
    assert h.n == 802 and h.n_outside_grid == 2
    want = (np.sum(~cov.covered(inside)) + 300 + 2) / 802
    assert h.share_outside(cov) == pytest.approx(want)
    assert h.s_dv.sum() == h.v_dv.sum() == 800
    assert InputHistogram().share_outside(None) is None


def test_card_round_trip_and_lines(cov: Coverage) -> None:
    d = json.loads(json.dumps(cov.to_dict(), allow_nan=False))
    back = Coverage.from_metadata({"coverage": d})
    assert np.array_equal(back.s_dv, cov.s_dv) and back.n_labels == 3000
    x = _rows(100, 5, s=(0.1, 250), dv=(-40, 40))
    assert np.array_equal(back.covered(x), cov.covered(x))
    assert Coverage.from_metadata({}) is None
    assert "3000 label scenarios" in coverage_lines({"coverage": d})[0]
    assert "none" in coverage_lines({})[0]
    bad = dict(d, s_dv=d["s_dv"][:-1])
    with pytest.raises(ValueError, match="shape"):
        Coverage.from_dict(bad)


def test_plot_writes_png(cov: Coverage, tmp_path) -> None:
    h = InputHistogram(cov.bins)
    h.add(_rows(200, 3, s=(0.1, 250), dv=(-40, 40)))
    png = h.plot(tmp_path / "inputs.png", cov, title="kidl")
    assert png.stat().st_size > 10_000
    with pytest.raises(ValueError, match=r"\[N, 3\]"):
        h.add(np.zeros((3, 2)))


@pytest.mark.sumo
def test_run_summary_states_the_share_of_inputs_outside_the_labels(tmp_path) -> None:
    """A real run: every KIDL vehicle-step is one histogram row, the share outside the
    coverage is what the card's coverage says of those rows, and the picture is written."""
    from pathlib import Path

    from kidl_sumo.model import read_card
    from kidl_sumo.runner import RunConfig, run_scenario

    root = Path(__file__).resolve().parents[1]
    summary = run_scenario(RunConfig(sumocfg=root / "scenarios" / "ring" / "ring.sumocfg",
                                     out=tmp_path / "run", end=30, write_fcd=False))
    (path, inputs), = summary["model_inputs"].items()
    assert inputs["rows"] == summary["controlled_vehicle_steps"] > 0
    share = inputs["share_outside_label_coverage"]
    assert 0.0 <= share <= 1.0 and summary["inputs_outside_label_coverage"] == share
    assert Coverage.from_metadata(read_card(Path(path)).metadata) is not None
    (png,) = summary["outputs"]["model_inputs_png"]
    assert Path(png).stat().st_size > 10_000
