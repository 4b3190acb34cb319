"""The vacc parser on the variants real models write, and on the whole shared label set."""
from __future__ import annotations

import math

import pytest

from kidl_train.parsing import parse_answers, parse_vacc, parse_vacc_raw
from kidl_train.recorded import default_label_path, load_recorded, parse_stats

VARIANTS = [
    ('Reasoning...\n{"vacc": -1.5}', -1.5),
    ('{"vacc":-1.5}', -1.5),
    ('{ "vacc" : -1.5 }', -1.5),
    ("{'vacc': 0.3}", 0.3),
    ('{"vacc": "0.3"}', 0.3),
    ('{"vacc": +2}', 2.0),
    ('{"vacc": .5}', 0.5),
    ('{"vacc": -1.5 m/s^2}', -1.5),
    ('{"vacc": -1.5} That is a moderate brake to open the gap.', -1.5),
    ("vacc: -2.0", -2.0),
    ("vacc = -2.0 m/s^2", -2.0),
    ("Final answer: vacc = 1.2 m/s²", 1.2),
    ("The vacc is 0.8", 0.8),
    ("VACC: 0.4", 0.4),
    ("so vacc \u2248 -0.6 m/s^2", -0.6),
    ("vacc ~ 0.2", 0.2),
    ('```json\n{"vacc": -0.7}\n```', -0.7),
    ('**{"vacc": -0.7}**', -0.7),
    ("**vacc**: -0.7", -0.7),
    ('`{"vacc": 0.0}`', 0.0),
    ("{\"vacc\": \u22121.1}", -1.1),
    ("vacc (m/s^2): -0.9", -0.9),
    ('{"vacc": 1e-1}', 0.1),
    # the LAST occurrence wins
    ('First I thought {"vacc": -3.0}, but on reflection {"vacc": -1.0}', -1.0),
    ("vacc = -3.0 at first; vacc = -1.0 after checking", -1.0),
    # a braced answer wins over a later loose mention
    ('{"vacc": -1.0}\nNote: vacc = 5 would exceed comfort.', -1.0),
    ('I get vacc = 2.0 m/s^2 here.\n{"vacc": 1.5}', 1.5),
]


@pytest.mark.parametrize("text,expected", VARIANTS)
def test_variants(text: str, expected: float) -> None:
    assert parse_vacc(text) == pytest.approx(expected)


@pytest.mark.parametrize("text", [
    "", "I am not sure.", '{"vacc": X}', '{"vacc": null}', "vacc: unknown",
    "accelerate by 2 m/s^2", '{"acc": 1.0}', "vaccine: 3",
])
def test_unparseable(text: str) -> None:
    assert parse_vacc(text) is None


def test_nonfinite_and_clipping_counted() -> None:
    texts = ['{"vacc": NaN}', '{"vacc": inf}', '{"vacc": 1e999}', '{"vacc": -7.5}',
             '{"vacc": 6}', '{"vacc": 5.0}', "garbage", None, '{"vacc": 1.0}']
    values, st = parse_answers(texts)
    assert st.n_total == 9
    assert st.n_nonfinite == 3
    assert st.n_unparseable == 1
    assert st.n_missing == 1
    assert st.n_parsed == 4
    assert st.n_clipped == 2
    assert values[3] == -5.0 and values[4] == 5.0 and values[5] == 5.0
    assert all(math.isnan(values[i]) for i in (0, 1, 2, 6, 7))
    assert math.isinf(parse_vacc_raw('{"vacc": inf}'))


def test_shared_label_set_parse_rate() -> None:
    path = default_label_path("normal")

    df = load_recorded(path)
    st = parse_stats(df)
    assert st.n_total == 10_000
    print(f"shared v1 label set: parse rate {st.parse_rate:.4f}, clipped {st.n_clipped}")
    assert st.parse_rate >= 0.999
    assert df["vacc"].dropna().between(-5, 5).all()
    assert list(df.columns) == ["sid", "sample", "style", "v", "s", "dv", "v_leader", "vacc"]
    assert df.attrs["prompt_hash"] is not None
