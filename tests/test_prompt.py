"""Prompt v1 equals the one the shared labels were recorded under; styles change the hash."""
from __future__ import annotations

import pytest

from kidl_train.label_cache import cache_key
from kidl_train.prompt import STYLES, get_prompt, prompt_hash
from kidl_train.recorded import shared_labels_dir

FILES = {"normal": "system_message.txt", "cautious": "system_message_cautious.txt",
         "aggressive": "system_message_aggressive.txt"}


@pytest.mark.parametrize("style", STYLES)
def test_system_message_matches_shared(style: str) -> None:
    path = shared_labels_dir() / FILES[style]

    assert get_prompt(style).system == path.read_text()


def test_five_parts_and_constraints() -> None:
    text = get_prompt().system
    for part in ("Background:", "Objective:", "Guidelines:", "Instructions:", "Format:"):
        assert part in text
    assert "Safety first" in text and "never exceeds 5 m/s^2" in text
    assert '{"vacc": X}' in text
    assert text.index("Background") < text.index("Objective") < text.index("Guidelines") \
        < text.index("Instructions") < text.index("Format")


def test_user_message_matches_recorded() -> None:
    p = get_prompt()
    assert p.user_message(26.9, 8.35, 30.62) == (
        "Current scenario: vsp = 26.9 m/s, vgap = 8.35 m, lvsp = 30.62 m/s. Reason step by "
        "step, then give vacc for the next time step.")
    assert p.user_message(27.0, 10.004, 0.0) .startswith(
        "Current scenario: vsp = 27.0 m/s, vgap = 10.0 m, lvsp = 0.0 m/s.")
    msgs = p.messages(1, 2, 3)
    assert [m["role"] for m in msgs] == ["system", "user"]


def test_recorded_user_messages_carry_prompt_identity() -> None:
    from kidl_train.recorded import default_label_path, load_recorded

    for style in STYLES:
        path = default_label_path(style)

        df = load_recorded(path)
        assert df.attrs["prompt_hash"] == prompt_hash(style)


def test_styles_differ_in_hash_and_cache_key() -> None:
    hashes = {s: prompt_hash(s) for s in STYLES}
    assert len(set(hashes.values())) == 3
    assert all(len(h) == 16 and int(h, 16) >= 0 for h in hashes.values())
    assert prompt_hash("normal") == prompt_hash("normal")
    keys = {cache_key("m", hashes[s], 0, 0) for s in STYLES}
    assert len(keys) == 3
    # background and objective differ, the rest is shared
    n, c = get_prompt("normal").system, get_prompt("cautious").system
    assert n.split("Guidelines:")[1] == c.split("Guidelines:")[1]
    with pytest.raises(ValueError, match="style"):
        get_prompt("reckless")
    with pytest.raises(ValueError, match="version"):
        get_prompt("normal", version=2)
