"""The sweep's measures of a finished run, read from SUMO's tripinfo and edgeData outputs."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from lxml import etree

from .grid import RunSpec


def parse_tripinfo(path: Path, warmup: float) -> dict[str, float | int | None]:
    """Trips that arrived after ``warmup`` [s]: count, arrivals per hour, mean duration [s],
    mean time loss [s], mean depart delay [s]."""
    if not path.is_file():
        return {"arrived": 0, "arrivals_per_hour": None, "trip_duration": None,
                "time_loss": None, "depart_delay": None}
    n, dur, loss, delay = 0, 0.0, 0.0, 0.0
    for _, el in etree.iterparse(str(path), tag="tripinfo"):
        arr = float(el.get("arrival", "-1"))
        if arr >= warmup:
            n += 1
            dur += float(el.get("duration", "0"))
            loss += float(el.get("timeLoss", "0"))
            delay += float(el.get("departDelay", "0"))
        el.clear()
    return {"arrived": n, "arrivals_per_hour": None, "trip_duration": dur / n if n else None,
            "time_loss": loss / n if n else None, "depart_delay": delay / n if n else None}


def parse_edgedata(path: Path, edges: tuple[str, ...]) -> dict[str, float | None]:
    """Segment measures from a periodic edgeData file.

    ``segment_left``: vehicles leaving the last edge; ``segment_travel_time`` [s]: sum over the
    edges of length / mean speed (mean speed weighted by the vehicles' sampled seconds);
    ``segment_speed`` [m/s]: segment length / travel time; ``wave_amplification`` [-]: standard
    deviation over the intervals of the first edge's mean speed divided by that of the last
    edge's (> 1: speed oscillations grow as they travel upstream); ``segment_interval`` [s].
    """
    out: dict[str, float | None] = {"segment_left": None, "segment_travel_time": None,
                                    "segment_speed": None, "segment_interval": None,
                                    "wave_amplification": None}
    if not path.is_file() or not edges:
        return out
    root = etree.parse(str(path)).getroot()
    length: dict[str, float] = {}
    weighted: dict[str, float] = {e: 0.0 for e in edges}
    seconds: dict[str, float] = {e: 0.0 for e in edges}
    series: dict[str, list[float]] = {e: [] for e in edges}
    left = 0.0
    span = 0.0
    for iv in root.iter("interval"):
        span += float(iv.get("end")) - float(iv.get("begin"))
        for e in iv.iter("edge"):
            eid = e.get("id")
            if eid not in seconds:
                continue
            if eid == edges[-1]:
                left += float(e.get("left", "0"))
            sp, tt = e.get("speed"), e.get("traveltime")
            if sp is None or tt is None:
                continue
            sp_f, ss = float(sp), float(e.get("sampledSeconds", "0"))
            length.setdefault(eid, sp_f * float(tt))
            weighted[eid] += sp_f * ss
            seconds[eid] += ss
            series[eid].append(sp_f)
    out["segment_left"] = left
    out["segment_interval"] = span
    if all(seconds[e] > 0 and e in length for e in edges):
        speed = {e: weighted[e] / seconds[e] for e in edges}
        tt_total = sum(length[e] / speed[e] for e in edges)
        out["segment_travel_time"] = tt_total
        out["segment_speed"] = sum(length[e] for e in edges) / tt_total
    first, last = series[edges[0]], series[edges[-1]]
    if len(edges) > 1 and len(first) > 1 and len(last) > 1:
        import numpy as np
        s_last = float(np.std(last))
        if s_last > 0:
            out["wave_amplification"] = float(np.std(first)) / s_last
    return out


def measures(spec: RunSpec, run_dir: Path, sim_seconds: float) -> dict[str, Any]:
    """The sweep's measures of a finished run (see :func:`parse_tripinfo`, :func:`parse_edgedata`).

    ``throughput_vph``: vehicles per hour leaving the study segment (its last edge) after the
    warm-up; without ``[measure] edges``, arrivals per hour after the warm-up.
    """
    window = max(sim_seconds - spec.warmup, 0.0)
    m: dict[str, Any] = parse_tripinfo(run_dir / "tripinfo.xml", spec.warmup)
    if window > 0:
        m["arrivals_per_hour"] = m["arrived"] * 3600.0 / window
    m.update(parse_edgedata(run_dir / "edgedata.xml", spec.measure_edges))
    if m["segment_left"] is not None and window > 0:
        m["throughput_vph"] = m["segment_left"] * 3600.0 / window
        m["travel_time"] = m["segment_travel_time"]
    else:
        m["throughput_vph"] = m["arrivals_per_hour"]
        m["travel_time"] = m["trip_duration"]
    m["window_seconds"] = window
    return m
