"""The teacher prompt: a versioned system message and user-message template.

The system message has the paper's five parts: background, objective, guidelines (safety first;
|a| <= 5 m/s^2), instructions (step-by-step reasoning) and output format (``{"vacc": X}``).
Driver styles (normal, cautious, aggressive) change the background and the objective only.
The prompt identity is (version, style, system text, user template); :func:`prompt_hash` hashes
it and goes into every cache record and model file, so labels of different prompts or styles
never mix.

Prompt v1 is exactly the one the shared label sets were recorded under
(``data/labels/system_message*.txt`` and their ``user_message`` field).
"""
from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass

PROMPT_VERSION = 1
"""Current prompt version."""
STYLES = ("normal", "cautious", "aggressive")
"""Driver styles the prompt can describe."""

_V1_BACKGROUND = {
    "normal": "Background: You are a human driver on a highway, following a leading vehicle "
              "(LV) in the same lane.",
    "cautious": "Background: You are a cautious, defensive human driver on a highway, following "
                "a leading vehicle (LV) in the same lane.",
    "aggressive": "Background: You are an assertive, hurried human driver in the fast lane of a "
                  "highway, following a leading vehicle (LV) in the same lane.",
}
_V1_STYLE_TRAITS = {
    "normal": "",
    "cautious": " You prefer long gaps and smooth, early reactions, and you would rather fall "
                "back than tailgate.",
    "aggressive": " You accept short gaps, keep up with the traffic ahead, and react late but "
                  "firmly.",
}
_V1_BACKGROUND_TAIL = (
    " Every 0.1 seconds you decide how hard to press the accelerator or the brake. You are "
    "given: FV speed (vsp, m/s), the net gap from your front bumper to the LV's rear bumper "
    "(vgap, m), and the LV speed (lvsp, m/s)."
)
_V1_DRIVER = {
    "normal": "as a typical, attentive human driver would choose it.",
    "cautious": "as this cautious driver would choose it.",
    "aggressive": "as this aggressive driver would choose it.",
}
_V1_OBJECTIVE = ("Objective: Predict the acceleration of the FV (vacc, m/s^2) for the next time "
                 "step, ")
_V1_GUIDELINES = (
    "Guidelines:\n"
    "- Safety first: if the gap or the time to collision is critically short, brake at once to "
    "avoid a crash.\n"
    "- The magnitude of acceleration or deceleration never exceeds 5 m/s^2."
)
_V1_INSTRUCTIONS = (
    "Instructions: Think step by step. Look at the gap, your speed, the LV speed and how fast "
    "you are closing in (or falling back); consider the time headway and the time to collision; "
    "then decide on vacc."
)
_V1_FORMAT = ('Format: After your reasoning, end your reply with a single line of the form '
              '{"vacc": X}, where X is a number with one decimal.')
_V1_USER_TEMPLATE = ("Current scenario: vsp = {v} m/s, vgap = {s} m, lvsp = {v_leader} m/s. "
                     "Reason step by step, then give vacc for the next time step.")


def _v1_system(style: str) -> str:
    parts = [
        _V1_BACKGROUND[style] + " You drive the following vehicle (FV)."
        + _V1_STYLE_TRAITS[style] + _V1_BACKGROUND_TAIL,
        _V1_OBJECTIVE + _V1_DRIVER[style],
        _V1_GUIDELINES,
        _V1_INSTRUCTIONS,
        _V1_FORMAT,
    ]
    return "\n\n".join(parts) + "\n"


def format_value(x: float, decimals: int = 2) -> str:
    """A scenario value as the user message writes it: rounded, shortest repr (``26.9``)."""
    return repr(round(float(x), decimals) + 0.0)


@dataclass(frozen=True)
class Prompt:
    """One prompt identity: version, style, system message and user template."""

    version: int
    style: str
    system: str
    user_template: str

    def user_message(self, v: float, s: float, v_leader: float) -> str:
        """The user message for one scenario: speeds [m/s], net gap [m]."""
        return self.user_template.format(v=format_value(v), s=format_value(s),
                                         v_leader=format_value(v_leader))

    def messages(self, v: float, s: float, v_leader: float) -> list[dict[str, str]]:
        """Chat messages (system, user) for one scenario."""
        return [{"role": "system", "content": self.system},
                {"role": "user", "content": self.user_message(v, s, v_leader)}]

    def canonical(self) -> str:
        """Canonical JSON of the prompt identity (what :attr:`hash` covers)."""
        return json.dumps({"version": self.version, "style": self.style, "system": self.system,
                           "user_template": self.user_template}, sort_keys=True,
                          ensure_ascii=True, separators=(",", ":"))

    @property
    def hash(self) -> str:
        """Short sha256 hex of :meth:`canonical`."""
        return hashlib.sha256(self.canonical().encode()).hexdigest()[:16]


def get_prompt(style: str = "normal", version: int = PROMPT_VERSION) -> Prompt:
    """The prompt of ``version`` for a driver ``style``; ValueError for unknown ones."""
    if style not in STYLES:
        raise ValueError(f"unknown driver style {style!r}; choose one of {', '.join(STYLES)}")
    if version != 1:
        raise ValueError(f"unknown prompt version {version}; known: 1")
    return Prompt(version=1, style=style, system=_v1_system(style),
                  user_template=_V1_USER_TEMPLATE)


def prompt_hash(style: str = "normal", version: int = PROMPT_VERSION) -> str:
    """Short sha256 hex of the canonical prompt (version, style, system text, user template)."""
    return get_prompt(style, version).hash
