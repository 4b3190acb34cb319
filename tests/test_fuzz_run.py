"""Fuzzing `kidl-sumo run` with broken scenarios: truncated or garbled route XML, a missing net,
bad vType attributes, bad kidl params, negative or garbage times. Every case either completes
(strict JSON summary on stdout) or ends with one `kidl-sumo` line on stderr and exit code 2;
never a traceback, never another exit code. Each example is a real process and a real SUMO.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conftest import write_ring_scenario

pytestmark = pytest.mark.sumo
ROOT = Path(__file__).resolve().parents[1]
BAD_NUMBERS = ("-1", "0", "nan", "inf", "-inf", "abc", "1e309", "", "  ", "3,5")
VTYPE_ATTRS = ("accel", "decel", "minGap", "length", "maxSpeed", "tau", "emergencyDecel",
               "speedFactor", "sigma")

mutations = st.one_of(
    st.tuples(st.just("truncate_routes"), st.floats(0.0, 1.0)),
    st.tuples(st.just("garble_routes"), st.floats(0.0, 1.0),
              st.text(alphabet="<>\"'=/&; \x00abc", min_size=1, max_size=12)),
    st.tuples(st.just("missing_net"), st.just(None)),
    st.tuples(st.just("vtype_attr"), st.sampled_from(VTYPE_ATTRS),
              st.sampled_from(BAD_NUMBERS)),
    st.tuples(st.just("kidl_param"), st.sampled_from(("kidl.model", "kidl.failsafe")),
              st.sampled_from(("", "   ", "nope", "../../etc/passwd", "default", "sumo-safe"))),
    st.tuples(st.just("end"), st.sampled_from(("-5", "0", "abc", "nan", "1e12", "0.05"))),
    st.tuples(st.just("depart"), st.sampled_from(("depart", "departPos", "departSpeed")),
              st.sampled_from(("-3", "1e9", "max", "abc", "nan", "random"))),
    st.tuples(st.just("distribution"), st.just(None)),
)


def _mutate(cfg: Path, mutation: tuple) -> None:
    rou = cfg.with_name("ring.rou.xml")
    text = rou.read_text()
    kind = mutation[0]
    if kind == "truncate_routes":
        rou.write_text(text[:int(len(text) * mutation[1])])
    elif kind == "garble_routes":
        i = int(len(text) * mutation[1])
        rou.write_text(text[:i] + mutation[2] + text[i + len(mutation[2]):])
    elif kind == "missing_net":
        net = cfg.read_text().split('<net-file value="')[1].split('"')[0]
        cfg.write_text(cfg.read_text().replace(net, str(cfg.parent / "gone.net.xml")))
    elif kind == "vtype_attr":
        rou.write_text(text.replace('<vType id="kidl" ',
                                    f'<vType id="kidl" {mutation[1]}="{mutation[2]}" ', 1)
                       if f' {mutation[1]}="' not in text.split('<vType id="kidl"')[1][:300]
                       else text.replace(f'{mutation[1]}="', f'{mutation[1]}="{mutation[2]}" '
                                         f'x{mutation[1]}="', 1))
    elif kind == "kidl_param":
        key, value = mutation[1], mutation[2]
        rou.write_text(text.replace('<param key="kidl.model" value="idm"/>',
                                    f'<param key="{key}" value="{value}"/>'
                                    + ('<param key="kidl.model" value="idm"/>'
                                       if key != "kidl.model" else "")))
    elif kind == "end":
        cfg.write_text(cfg.read_text().replace('<end value="2"/>',
                                               f'<end value="{mutation[1]}"/>'))
    elif kind == "depart":
        attr = mutation[1]
        rou.write_text(text.replace(f'{attr}="', f'{attr}="{mutation[2]}" x{attr}="', 1)
                       if f'{attr}="' in text else text)
    elif kind == "distribution":
        rou.write_text(text.replace('<vType id="kidl" ', '<vTypeDistribution id="mix">'
                                    '<vType id="kidl" probability="0.5" ', 1)
                       .replace('</vType>', '</vType></vTypeDistribution>', 1)
                       .replace('type="kidl"', 'type="mix"'))


@settings(max_examples=20, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(mutation=mutations)
def test_broken_scenarios_end_in_one_line_or_complete(tmp_path_factory, ring_edges, mutation):
    folder = tmp_path_factory.mktemp("fuzz")
    cfg = write_ring_scenario(folder / "s", ring_edges, n=4, kidl_every=2, model_ref="idm",
                              end=2.0)
    _mutate(cfg, mutation)
    proc = subprocess.run([sys.executable, "-m", "kidl_sumo.cli", "run", str(cfg), "--out",
                           str(folder / "run"), "--no-progress"],
                          capture_output=True, text=True, timeout=180,
                          env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert "Traceback" not in proc.stderr, (mutation, proc.stderr)
    assert proc.returncode in (0, 2), (mutation, proc.returncode, proc.stderr)
    if proc.returncode == 0:
        summary = json.loads(proc.stdout, parse_constant=lambda c: pytest.fail(f"bare {c}"))
        assert summary["status"] == "completed", mutation
    else:
        lines = [ln for ln in proc.stderr.strip().splitlines() if ln.startswith("kidl-sumo")]
        assert len(lines) == 1, (mutation, proc.stderr)
        if proc.stdout:  # a run that started and failed prints its summary
            summary = json.loads(proc.stdout,
                                 parse_constant=lambda c: pytest.fail(f"bare {c}"))
            assert summary["status"] == "failed", mutation
