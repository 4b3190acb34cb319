"""The shipped model files keep what their cards promise over the whole traffic domain
(issue 10): domain, label coverage, stability of kidl and the profiles, the ablation pattern,
the profile ordering; and kidl.pt stops behind a standing queue without any failsafe."""
from __future__ import annotations

import numpy as np
import pytest

from conftest import ROOT
from kidl_sumo.coverage import Coverage
from kidl_sumo.model import load_model

MODELS = ROOT / "models"
TRAFFIC_DOMAIN = {"v": (0.0, 40.0), "s": (0.1, 250.0), "dv": (-40.0, 40.0)}
STABLE = ("kidl", "kidl-cautious", "kidl-aggressive")


@pytest.fixture(scope="module")
def cards():
    return {p.stem: load_model(p).card for p in sorted(MODELS.glob("kidl*.pt"))}


def test_every_kidl_model_covers_the_traffic_domain(cards) -> None:
    assert set(cards) >= {"kidl", "kidl-mono", "kidl-consist", "kidl-random", "kidl-basic",
                          *STABLE}
    for name, card in cards.items():
        dom = card.metadata["domain"]
        assert {k: tuple(dom[k]) for k in TRAFFIC_DOMAIN} == TRAFFIC_DOMAIN, name
        cov = Coverage.from_metadata(card.metadata)
        assert cov is not None and cov.n_labels >= 1700, name
        # the wide labels reach the far gaps and fast closing rates
        ext = cov.extent()
        assert ext["s"][1] == 250.0 and ext["dv"][0] <= -30 and ext["dv"][1] >= 30, name
        assert cov.covered(np.array([[25.0, 60.0, 20.0]])).all(), name


def test_stability_promises(cards) -> None:
    for name in STABLE + ("kidl-mono",):
        st = cards[name].stability
        assert st["monotonicity_violation_share"] == 0.0, name
        assert st["local_stable"], name
    for name in STABLE:
        st = cards[name].stability
        assert st["string_stable"] and st["min_string_margin"] >= 0.01, name
        assert len(st["equilibria"]) >= 60, name
    # the paper's ablation pattern: only C_str makes it string stable, only C_mon monotone
    assert cards["kidl-mono"].stability["string_stable"] is False
    for name in ("kidl-consist", "kidl-random", "kidl-basic"):
        assert cards[name].stability["monotonicity_violation_share"] > 0.01, name


def test_profile_ordering_everywhere() -> None:
    from kidl_train.profiles import PROFILE_ORDER, ordering_exceptions, profile_curves

    curves = [profile_curves(p, load_model(MODELS / f"kidl{'' if p == 'normal' else '-' + p}.pt"))
              for p in PROFILE_ORDER]
    assert ordering_exceptions(curves) == []


@pytest.mark.slow
def test_kidl_stops_behind_a_standing_queue_without_failsafe(tmp_path) -> None:
    """Closing in at 25 m/s on a standing vehicle 255 m ahead: no collision, no clamped input
    (the paper-domain model collides here, tests/test_runtime_sumo.py)."""
    from test_runtime_sumo import _standing_queue

    res = _standing_queue(tmp_path, MODELS / "kidl.pt", "none")
    assert res["collisions"] == 0 and res["clamped_inputs"] == 0
    assert res["min_gap"] > 0.5
