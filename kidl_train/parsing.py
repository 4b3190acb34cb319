"""Extract the teacher's final acceleration ``{"vacc": X}`` [m/s^2] from its answer text.

Rule (one place, used for live and recorded labels alike):

1. Markdown decoration is ignored: ``**bold**``, ``__bold__``, backticks and code fences.
2. Candidates are ``vacc`` followed by ``:``, ``=``, ``~``, an approx sign or ``is`` and a
   number, with or without quotes around the key or the number (``{"vacc": -1.5}``,
   ``{'vacc': '-1.5'}``, ``vacc: -1.5 m/s^2``, ``vacc = -1.5``, ``"vacc" : +0.3``), unicode
   minus included.
3. If any candidate sits inside braces (the JSON form the prompt asks for), the LAST braced one
   wins; otherwise the last loose candidate wins. A trailing sentence after the JSON is ignored.
4. No candidate, or a non-finite number -> ``None`` (counted as unparseable / non-finite).
5. Parsed values are clipped to ``[-A_MAX, A_MAX]`` and the clips are counted.
"""
from __future__ import annotations

import math
import re
from dataclasses import asdict, dataclass
from typing import Iterable

import numpy as np

A_MAX = 5.0
"""Bound on |acceleration| from the prompt's guidelines [m/s^2]."""

_NUMBER = r"[-+]?(?:\d+(?:\.\d*)?(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?|nan\b|inf(?:inity)?\b)"
_KEY = r"""["'\u201c\u201d\u2018\u2019]?\bvacc\b["'\u201c\u201d\u2018\u2019]?"""
_UNIT = r"(?:\s*[\(\[]\s*m\s*/\s*s(?:\^?2|\u00b2|\*\*2)\s*[\)\]])?"
_LOOSE = re.compile(
    _KEY + _UNIT + r"""\s*(?::|=|\u2248|~|\bis\b)\s*["'\u201c\u201d\u2018\u2019]?\s*(""" + _NUMBER + r")",
    re.IGNORECASE,
)
_BRACED = re.compile(r"\{[^{}]*\}")
_DECORATION = re.compile(r"\*\*|__|`+")


@dataclass
class ParseStats:
    """Counts from parsing a batch of answers."""

    n_total: int = 0
    n_parsed: int = 0
    n_unparseable: int = 0
    n_nonfinite: int = 0
    n_missing: int = 0
    n_clipped: int = 0

    @property
    def parse_rate(self) -> float:
        """Share of answers that gave a finite value."""
        return self.n_parsed / self.n_total if self.n_total else float("nan")

    def to_dict(self) -> dict[str, float]:
        d: dict[str, float] = dict(asdict(self))
        d["parse_rate"] = self.parse_rate
        return d

    def __add__(self, other: "ParseStats") -> "ParseStats":
        return ParseStats(**{k: getattr(self, k) + getattr(other, k) for k in asdict(self)})


def _normalise(text: str) -> str:
    text = text.replace("\u2212", "-").replace("\u2013", "-")
    return _DECORATION.sub("", text)


def _to_float(token: str) -> float | None:
    try:
        return float(token)
    except ValueError:
        return None


def parse_vacc_raw(text: str | None) -> float | None:
    """The final vacc in ``text`` [m/s^2], unclipped; ``None`` if absent. May be non-finite."""
    if not text:
        return None
    norm = _normalise(text)
    braced: list[str] = []
    for block in _BRACED.finditer(norm):
        braced.extend(m.group(1) for m in _LOOSE.finditer(block.group(0)))
    if braced:
        return _to_float(braced[-1])
    loose = [m.group(1) for m in _LOOSE.finditer(norm)]
    return _to_float(loose[-1]) if loose else None


def parse_vacc(text: str | None, a_max: float = A_MAX) -> float | None:
    """The final vacc in ``text`` [m/s^2], clipped to [-a_max, a_max]; ``None`` if unusable."""
    raw = parse_vacc_raw(text)
    if raw is None or not math.isfinite(raw):
        return None
    return min(max(raw, -a_max), a_max)


def parse_answers(texts: Iterable[str | None], a_max: float = A_MAX) -> tuple[np.ndarray, ParseStats]:
    """Parse many answers: (values [m/s^2], NaN where unusable, clipped; counts).

    ``None`` in ``texts`` (a failed request) counts as missing, not as unparseable.
    """
    out: list[float] = []
    st = ParseStats()
    for text in texts:
        st.n_total += 1
        if text is None:
            st.n_missing += 1
            out.append(math.nan)
            continue
        raw = parse_vacc_raw(text)
        if raw is None:
            st.n_unparseable += 1
            out.append(math.nan)
        elif not math.isfinite(raw):
            st.n_nonfinite += 1
            out.append(math.nan)
        else:
            st.n_parsed += 1
            if abs(raw) > a_max:
                st.n_clipped += 1
            out.append(min(max(raw, -a_max), a_max))
    return np.asarray(out, dtype=float), st
