"""A run's folder and everything written into it, built to survive any death of the run.

* :func:`prepare_run_folder` checks the folder is writable before SUMO starts (one line, exit 2).
* :class:`SummaryFile` writes ``summary.json`` at start (``status: running``), refreshes it
  during the run by atomic replace, and writes the final status; strict JSON (NaN -> null).
* :class:`FcdParts`: SUMO's own FCD writer streams CSV into ``fcd/fcd.csv``; a background thread
  turns every complete chunk into a closed Parquet part (``fcd/part-00000.parquet`` ...), with
  the runtime's column names. A killed run keeps every closed part plus the CSV tail. (SUMO
  1.28's Parquet writer keeps the whole table in memory and writes the file only when SUMO
  closes: a killed run leaves 0 bytes; ``fcd_format="parquet"`` still offers it.)
* :class:`PartWriter`: the runtime's own rows (``kidl_steps/part-*.parquet``), closed parts.
* :func:`route_sumo_outputs`: SUMO output options given on the command line land in the run
  folder when relative; every output is listed in the summary.
* :class:`SumoLog`: SUMO's messages go to ``sumo.log`` (not the terminal), counted.

No simulator calls here: this module only reads and writes files.
"""
from __future__ import annotations

import errno
import logging
import math
import os
import re
import threading
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping, Sequence

import numpy as np

from .errors import UserInputError
from .files import dumps_strict, strict_jsonable, write_json_atomic

log = logging.getLogger(__name__)

SUMMARY_REFRESH_SECONDS = 5.0
"""summary.json is rewritten at most this often during a run [s wall clock]."""
PART_SECONDS = 5.0
"""A new closed FCD / kidl_steps part is cut at least this often while data comes in [s wall]."""
PART_BYTES = 16 << 20
"""... or as soon as this much FCD CSV has accumulated [bytes]."""
PART_ROWS = 200_000
"""kidl_steps rows buffered before a part is written."""
PROBE_BYTES = 64 << 10
"""Bytes written (and synced) to prove the run folder takes data before SUMO starts."""
FCD_LEADER_LOOKAHEAD = 1000.0
"""SUMO's FCD leader search distance [m] (``--fcd-output.max-leader-distance``)."""
FCD_ATTRIBUTES = ("type", "lane", "pos", "odometer", "speed", "acceleration", "leaderID",
                  "leaderGap", "leaderSpeed")
"""What SUMO's FCD writer is asked for (``--fcd-output.attributes``)."""
FCD_RENAME = {"timestep_time": "time", "vehicle_id": "id", "vehicle_type": "vtype",
              "vehicle_lane": "lane", "vehicle_pos": "pos", "vehicle_odometer": "odometer",
              "vehicle_speed": "speed", "vehicle_acceleration": "accel",
              "vehicle_leaderID": "leader", "vehicle_leaderGap": "gap",
              "vehicle_leaderSpeed": "leader_speed"}
"""SUMO's FCD column -> the runtime's column (docs/outputs.md has the table)."""
FCD_COLUMNS = ("time", "id", "vtype", "lane", "pos", "x", "odometer", "speed", "accel", "leader",
               "gap", "leader_speed")
"""Columns of the FCD parts, in order (units in docs/outputs.md)."""
FCD_FORMATS = ("parts", "parquet")
LOG_OPTIONS = ("--log", "-l", "--message-log", "--error-log")


# -- strict JSON (one implementation: kidl_sumo.files) ----------------------------------
strict = strict_jsonable


def write_strict_json(path: Path, data: Any) -> None:
    """Strict JSON written through a unique temporary, fsynced and renamed into place."""
    write_json_atomic(path, data, fsync=True)


class _quiet:
    """``with _quiet():`` ignores OSError (cleanup paths)."""

    def __enter__(self) -> None:
        return None

    def __exit__(self, kind, exc, tb) -> bool:
        return kind is not None and issubclass(kind, OSError)


# -- the run folder -----------------------------------------------------------------------
def _os_reason(exc: OSError) -> str:
    if exc.errno == errno.ENOSPC:
        return "no space left on the device"
    if exc.errno in (errno.EACCES, errno.EPERM, errno.EROFS):
        return "not writable (permission denied or read-only file system)"
    if exc.errno == errno.ENOTDIR:
        return "a part of the path is a file, not a folder"
    if exc.errno == errno.EEXIST:
        return "exists and is not a folder"
    return exc.strerror or str(exc)


def prepare_run_folder(out: Path, option: str = "--out") -> Path:
    """Create ``out`` (parents too) and prove it takes data: a probe of :data:`PROBE_BYTES`
    is written, synced and removed. Raises :class:`UserInputError` (one line) when ``out`` is
    a file, lies under a file, is read-only or its disk is full."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise UserInputError(out, f"{option}: exists and is not a folder")
    for parent in out.parents:
        if parent.exists():
            if not parent.is_dir():
                raise UserInputError(out, f"{option}: {parent} is a file, not a folder")
            break
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UserInputError(out, f"{option}: cannot create the run folder: "
                                  f"{_os_reason(exc)}") from None
    probe = out / f".kidl-write-probe-{uuid.uuid4().hex[:8]}"
    try:
        fd = os.open(probe, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        try:
            os.write(fd, b"\0" * PROBE_BYTES)
            os.fsync(fd)
        finally:
            os.close(fd)
    except OSError as exc:
        raise UserInputError(out, f"{option}: the run folder does not take data: "
                                  f"{_os_reason(exc)}") from None
    finally:
        with _quiet():
            probe.unlink()
    return out


# -- summary.json -------------------------------------------------------------------------
def merge_summary(base: Mapping[str, Any], *sections: Mapping[str, Any] | None
                  ) -> dict[str, Any]:
    """The summary: ``base`` updated by each section in order (later wins); ``None`` sections
    are skipped. The one place where the plugin's, the audit's and the runner's counters meet."""
    out = dict(base)
    for sec in sections:
        if sec:
            out.update(sec)
    return out


class SummaryFile:
    """``summary.json`` of a run: written at start, refreshed during the run, final at the end.

    ``sources`` are callables returning dicts merged into the summary at every write
    (``summary["safety"] = audit.as_dict()`` style: pass ``lambda: {"safety": audit.as_dict()}``).
    ``path`` None keeps the summary in memory only.
    """

    def __init__(self, path: Path | None, base: Mapping[str, Any],
                 refresh_seconds: float = SUMMARY_REFRESH_SECONDS) -> None:
        self.path = path
        self.data: dict[str, Any] = dict(base)
        self.sources: list[Callable[[], Mapping[str, Any] | None]] = []
        self.refresh_seconds = refresh_seconds
        self._last = -math.inf
        self.writes = 0

    def add_source(self, fn: Callable[[], Mapping[str, Any] | None]) -> None:
        self.sources.append(fn)

    def build(self) -> dict[str, Any]:
        parts = []
        for fn in self.sources:
            try:
                parts.append(fn())
            except Exception as exc:  # a broken counter must not lose the summary
                log.warning("summary source %r failed: %s", fn, exc)
        self.data = merge_summary(self.data, *parts)
        return self.data

    def write(self, **updates: Any) -> dict[str, Any]:
        """Merge ``updates`` and the sources, write now (atomic); return the summary."""
        self.data.update(updates)
        self.build()
        self.data["updated_unix"] = round(time.time(), 3)
        if self.path is not None:
            write_strict_json(self.path, self.data)
            self.writes += 1
        self._last = time.monotonic()
        return self.data

    def maybe_refresh(self, **updates: Any) -> bool:
        """Write if :attr:`refresh_seconds` have passed since the last write."""
        if time.monotonic() - self._last < self.refresh_seconds:
            return False
        self.write(**updates)
        return True


# -- FCD: SUMO streams CSV, closed Parquet parts are cut from it ----------------------------
def fcd_sumo_args(csv_or_parquet: Path, period: float | None) -> list[str]:
    """SUMO options for its FCD writer: the columns of :data:`FCD_RENAME`, one sample every
    ``period`` [s] (None: every step)."""
    args = ["--fcd-output", str(csv_or_parquet),
            "--fcd-output.attributes", ",".join(FCD_ATTRIBUTES),
            "--fcd-output.max-leader-distance", f"{FCD_LEADER_LOOKAHEAD:g}"]
    if str(csv_or_parquet).endswith(".parquet"):
        # SUMO 1.28's Parquet writer infers the leader columns' type from the first row and
        # aborts when that row has no leader (-1 written as int32): no leader columns there.
        args[3] = ",".join(a for a in FCD_ATTRIBUTES if not a.startswith("leader"))
        del args[4:6]
    if period is not None:
        args += ["--device.fcd.period", f"{period:g}"]
    return args


@dataclass
class SpeedStats:
    """Running speed statistics over FCD rows [m/s]."""

    n: int = 0
    total: float = 0.0
    total_sq: float = 0.0
    minimum: float = math.inf

    def add(self, v: np.ndarray) -> None:
        v = np.asarray(v, dtype=float)
        v = v[np.isfinite(v)]
        if v.size:
            self.n += int(v.size)
            self.total += float(v.sum())
            self.total_sq += float((v * v).sum())
            self.minimum = min(self.minimum, float(v.min()))

    def as_dict(self) -> dict[str, Any]:
        """mean/std/min speed [m/s]; None (JSON null) when no sample was taken."""
        if not self.n:
            return {"mean_speed": None, "speed_std": None, "min_speed": None,
                    "negative_speeds": False, "speed_samples": 0}
        m = self.total / self.n
        return {"mean_speed": m, "speed_std": math.sqrt(max(self.total_sq / self.n - m * m, 0)),
                "min_speed": self.minimum, "negative_speeds": self.minimum < 0,
                "speed_samples": self.n}


_STRING_COLUMNS = ("vehicle_id", "vehicle_type", "vehicle_lane", "vehicle_leaderID",
                   "vehicle_edge")


def _csv_types(header: bytes) -> dict:
    """Fixed column types for SUMO's FCD CSV (every part gets the same schema, whatever
    values a chunk happens to hold): strings for ids, float64 for the rest."""
    import pyarrow as pa
    names = header.decode().strip().split(";")
    return {n: (pa.string() if n in _STRING_COLUMNS else pa.float64()) for n in names}


def _vehicle_rows(table):
    """Drop SUMO's empty time-step rows (``0.00;;;;``: no vehicle in the network then)."""
    import pyarrow.compute as pc
    if "vehicle_id" not in table.column_names:
        return table.slice(0, 0)
    ids = table["vehicle_id"]
    return table.filter(pc.greater(pc.utf8_length(pc.fill_null(ids, "")), 0))


def _tidy_fcd(table):
    """SUMO CSV/Parquet FCD table -> runtime columns; SUMO's -1 'no leader' -> null."""
    import pyarrow as pa
    import pyarrow.compute as pc
    names = [FCD_RENAME.get(n, n) for n in table.column_names]
    table = table.rename_columns(names)
    if "leader" in names:
        has = pc.greater(pc.utf8_length(pc.fill_null(table["leader"], "")), 0)
        for col in ("gap", "leader_speed"):
            if col in names:
                i = names.index(col)
                vals = pc.cast(table[col], pa.float64())
                table = table.set_column(i, col, pc.if_else(has, vals, pa.scalar(None,
                                                                                  pa.float64())))
        i = names.index("leader")
        table = table.set_column(i, "leader", pc.if_else(has, table["leader"],
                                                         pa.scalar(None, pa.string())))
    order = [c for c in FCD_COLUMNS if c in table.column_names]
    return table.select(order + [c for c in table.column_names if c not in order])


def clear_parts(folder: Path) -> None:
    """Remove a previous run's parts (and leftovers) from ``folder``: a run folder holds one
    run, so a re-run into it never mixes old parts with new ones."""
    for pattern in ("part-*.parquet", ".part-*.parquet.tmp", "fcd.csv"):
        for old in Path(folder).glob(pattern):
            with _quiet():
                old.unlink()


def write_part(folder: Path, index: int, table) -> Path:
    """Write one closed Parquet part (temporary name, fsync, rename): readers see whole
    parts only."""
    import pyarrow.parquet as pq
    path = folder / f"part-{index:05d}.parquet"
    tmp = folder / f".part-{index:05d}.parquet.tmp"
    pq.write_table(table, tmp)
    fd = os.open(tmp, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
    os.replace(tmp, path)
    return path


class FcdParts:
    """SUMO's FCD CSV stream cut into closed Parquet parts by a background thread.

    Start it before SUMO (it only names the CSV file SUMO will write, :attr:`sumo_args`);
    call :meth:`close` after SUMO has closed (SUMO flushes the CSV then). Speed statistics
    are kept over every converted row. pyarrow parses and writes in C++, mostly outside the
    GIL, so the conversion runs beside the simulation.
    """

    def __init__(self, folder: Path, period: float | None, *,
                 part_seconds: float = PART_SECONDS, part_bytes: int = PART_BYTES,
                 x_offsets: dict[str, float] | None = None) -> None:
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        clear_parts(self.folder)
        self.x_offsets = x_offsets if x_offsets is not None else {}
        """vehicle -> its route position at departure [m], filled by the runner; rows are
        converted only up to :meth:`mark_ready` so every vehicle's entry is there."""
        self._ready = 0  # bytes of the CSV known complete (see mark_ready)
        self.folder.mkdir(parents=True, exist_ok=True)
        self.csv = self.folder / "fcd.csv"
        self.sumo_args = fcd_sumo_args(self.csv, period)
        self.part_seconds = part_seconds
        self.part_bytes = part_bytes
        self.parts = 0
        self.rows = 0
        self.max_time: float | None = None
        self.speed = SpeedStats()
        self.error: BaseException | None = None
        self._offset = 0
        self._x0: dict[str, float] = {}  # vehicle -> route position at its first row [m]
        self._header: bytes | None = None
        self._stop = threading.Event()
        self._lock = threading.Lock()
        self._thread = threading.Thread(target=self._loop, name="kidl-fcd-parts", daemon=True)
        self._thread.start()

    def mark_ready(self) -> None:
        """Everything SUMO has written so far may be converted (call between steps, after
        the departed vehicles' :attr:`x_offsets` are filled)."""
        try:
            self._ready = self.csv.stat().st_size
        except OSError:
            pass

    def _loop(self) -> None:
        last = time.monotonic()
        while not self._stop.wait(0.25):
            size = self._ready
            if (size - self._offset >= self.part_bytes
                    or (size > self._offset and time.monotonic() - last >= self.part_seconds)):
                try:
                    self.convert(final=False)
                except Exception as exc:  # reported by close(); the run goes on
                    self.error = exc
                    return
                last = time.monotonic()

    def convert(self, final: bool) -> int:
        """Turn the complete lines written since the last part into a part; return its rows.
        Not final: a time step may be cut in two parts (rows stay ordered by time)."""
        import pyarrow as pa
        import pyarrow.csv as pacsv
        with self._lock:
            try:
                with open(self.csv, "rb") as fh:
                    if self._header is None:
                        head = fh.readline()
                        if not head.endswith(b"\n"):
                            return 0
                        self._header = head
                        self._offset = len(head)
                    fh.seek(self._offset)
                    data = fh.read() if final else fh.read(max(0, self._ready - self._offset))
            except FileNotFoundError:
                return 0
            cut = len(data) if final else data.rfind(b"\n") + 1
            if cut <= 0:
                return 0
            if final and not data.endswith(b"\n"):
                data += b"\n"
                cut += 1
            names = self._header.decode().strip().split(";")
            table = pacsv.read_csv(  # zero-copy view of the complete lines
                pa.py_buffer(memoryview(data)[:cut]),
                read_options=pacsv.ReadOptions(column_names=names),
                parse_options=pacsv.ParseOptions(delimiter=";"),
                convert_options=pacsv.ConvertOptions(
                    column_types=_csv_types(self._header), strings_can_be_null=False))
            del data
            table = _vehicle_rows(table)
            if table.num_rows:
                table = self._add_x(_tidy_fcd(table))
                write_part(self.folder, self.parts, table)
                self.parts += 1
                self.rows += table.num_rows
                self.speed.add(table["speed"].to_numpy(zero_copy_only=False))
                t = table["time"].to_numpy(zero_copy_only=False)
                self.max_time = float(t.max())
            self._offset += cut
            return table.num_rows

    def _add_x(self, table):
        """x = route position [m]: odometer + the vehicle's route position at departure
        (:attr:`x_offsets`; else its lane position on its first row)."""
        import pandas as pd
        import pyarrow as pa
        if table.num_rows == 0 or "odometer" not in table.column_names:
            return table
        ids = table["id"].to_numpy(zero_copy_only=False)
        odo = table["odometer"].to_numpy(zero_copy_only=False).astype(float)
        pos = table["pos"].to_numpy(zero_copy_only=False).astype(float)
        codes, uniq = pd.factorize(ids)
        _, first = np.unique(codes, return_index=True)
        x0, known = self._x0, self.x_offsets
        for k, vid in enumerate(uniq):
            if vid not in x0:
                i = first[k]
                x0[vid] = known.get(vid, pos[i] - odo[i])
        offset = np.fromiter((x0[v] for v in uniq), dtype=float, count=len(uniq))[codes]
        i = table.column_names.index("pos") + 1
        return table.add_column(i, "x", pa.array(odo + offset))

    def close(self, keep_csv: bool = False) -> None:
        """Stop the thread, convert the rest (call after SUMO closed), remove the CSV."""
        self._stop.set()
        self._thread.join()
        if self.error is not None:
            raise OSError(f"FCD conversion failed: {self.error}")
        self.convert(final=True)
        if not keep_csv:
            with _quiet():
                self.csv.unlink()

    def as_dict(self) -> dict[str, Any]:
        return {"fcd_rows": self.rows, "fcd_parts": self.parts, **self.speed.as_dict()}


class FcdParquet:
    """SUMO writes ``fcd.parquet`` itself (fastest; nothing on disk until SUMO closes)."""

    def __init__(self, path: Path, period: float | None) -> None:
        self.path = Path(path)
        with _quiet():
            self.path.unlink()
        self.sumo_args = fcd_sumo_args(self.path, period)
        self.rows = 0
        self.parts = 0
        self.speed = SpeedStats()

    def close(self, keep_csv: bool = False) -> None:
        import pyarrow.parquet as pq
        if not self.path.is_file() or self.path.stat().st_size == 0:
            return
        f = pq.ParquetFile(self.path)
        self.rows = f.metadata.num_rows
        self.parts = 1
        for batch in f.iter_batches(columns=["vehicle_speed"], batch_size=262_144):
            self.speed.add(batch.column(0).to_numpy(zero_copy_only=False))

    def as_dict(self) -> dict[str, Any]:
        return {"fcd_rows": self.rows, "fcd_parts": self.parts, **self.speed.as_dict()}


# -- the runtime's own rows ---------------------------------------------------------------
class PartWriter:
    """Rows the runtime alone knows, buffered and written as closed Parquet parts
    (``folder/part-00000.parquet`` ...): a killed run keeps every part written."""

    def __init__(self, folder: Path, *, part_rows: int = PART_ROWS,
                 part_seconds: float = PART_SECONDS) -> None:
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        clear_parts(self.folder)
        self.part_rows = part_rows
        self.part_seconds = part_seconds
        self.parts = 0
        self.rows = 0
        self._buf: list[Any] = []
        self._buf_rows = 0
        self._last = time.monotonic()

    def add(self, rows: Any) -> None:
        """Add rows: a pyarrow Table, a dict of equal-length columns, or a list of dicts."""
        import pyarrow as pa
        if rows is None:
            return
        if isinstance(rows, pa.Table):
            table = rows
        elif isinstance(rows, Mapping):
            table = pa.table({k: (np.asarray(v) if isinstance(v, np.ndarray) else list(v))
                              for k, v in rows.items()})
        else:
            rows = list(rows)
            if not rows:
                return
            table = pa.Table.from_pylist(rows)
        if table.num_rows == 0:
            return
        self._buf.append(table)
        self._buf_rows += table.num_rows
        if (self._buf_rows >= self.part_rows
                or time.monotonic() - self._last >= self.part_seconds):
            self.flush()

    def flush(self) -> None:
        import pyarrow as pa
        self._last = time.monotonic()
        if not self._buf:
            return
        table = pa.concat_tables(self._buf, promote_options="permissive")
        write_part(self.folder, self.parts, table)
        self.parts += 1
        self.rows += table.num_rows
        self._buf, self._buf_rows = [], 0

    def close(self) -> None:
        self.flush()

    def as_dict(self) -> dict[str, Any]:
        return {"kidl_step_rows": self.rows, "kidl_step_parts": self.parts}


# -- SUMO's own outputs and log -----------------------------------------------------------
_OUTPUT_OPT = re.compile(r"^--[a-z0-9.-]*-output$|^--(?:log|message-log|error-log)$|^-l$")


def _is_output_option(name: str) -> bool:
    return bool(_OUTPUT_OPT.match(name)) or name in ("--save-state.files", "--netstate-dump",
                                                      "--ndump", "--save-configuration")


def route_sumo_outputs(args: Sequence[str], out: Path | None) -> tuple[list[str], dict[str, str]]:
    """SUMO options with output files given on the command line: relative paths are moved
    into the run folder ``out``. Returns (new args, {option: file}). ``--opt=value`` and
    ``--opt value`` are both understood."""
    new: list[str] = []
    outputs: dict[str, str] = {}
    i = 0
    args = list(args)
    while i < len(args):
        a = args[i]
        name, value, joined = a, None, False
        if a.startswith("-") and "=" in a:
            name, value = a.split("=", 1)
            joined = True
        elif i + 1 < len(args) and _is_output_option(a):
            value = args[i + 1]
        if _is_output_option(name) and value is not None:
            files = []
            for v in value.split(","):
                p = Path(v)
                if out is not None and not p.is_absolute() and v not in ("", "-", "stdout"):
                    p = Path(out) / p
                files.append(str(p))
            outputs[name.lstrip("-")] = ",".join(files)
            new += [name, ",".join(files)]
            i += 1 if joined else 2
            continue
        new.append(a)
        i += 1
    return new, outputs


def sumocfg_outputs(sumocfg: Path) -> dict[str, str]:
    """Output files the .sumocfg itself names (``<output>`` section and any ``*-output``
    element), resolved the way SUMO does: relative to the .sumocfg's folder."""
    try:
        from lxml import etree
        root = etree.parse(str(sumocfg)).getroot()
    except Exception:
        return {}
    found: dict[str, str] = {}
    for el in root.iter():
        tag = el.tag if isinstance(el.tag, str) else ""
        if _is_output_option("--" + tag) and el.get("value"):
            found[tag] = ",".join(str((Path(sumocfg).parent / v).resolve()) if v else v
                                  for v in el.get("value").split(","))
    return found


WARNING_KINDS = {"emergency_braking": "emergency braking", "emergency_stop": "emergency stop",
                 "teleport": "teleporting vehicle", "collision": "collision with"}
"""Counted kinds of SUMO warnings (substring of the lower-cased line)."""


class SumoLog:
    """``sumo.log`` in the run folder: every SUMO message (``--log``), none on the terminal.
    :meth:`count` reads what was added since the last call and counts warnings."""

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        self.warnings = 0
        self.errors = 0
        self.kinds = {k: 0 for k in WARNING_KINDS}
        self._offset = 0
        self._rest = b""

    @property
    def sumo_args(self) -> list[str]:
        return ["--log", str(self.path)]

    def count(self) -> None:
        try:
            with open(self.path, "rb") as fh:
                fh.seek(self._offset)
                data = fh.read()
        except OSError:
            return
        self._offset += len(data)
        data = self._rest + data
        lines = data.split(b"\n")
        self._rest = lines.pop()
        for raw in lines:
            self._count_line(raw)

    def _count_line(self, raw: bytes) -> None:
        # SUMO sometimes writes a warning right after the previous one without a newline
        for piece in re.split(rb"(?=Warning: )|(?=Error: )", raw):
            if piece.startswith(b"Warning:"):
                self.warnings += 1
                low = piece.lower()
                for k, needle in WARNING_KINDS.items():
                    if needle.encode() in low:
                        self.kinds[k] += 1
            elif piece.startswith(b"Error:"):
                self.errors += 1

    def finish(self) -> None:
        self.count()
        if self._rest:
            self._count_line(self._rest)
            self._rest = b""

    def as_dict(self) -> dict[str, Any]:
        return {"sumo_warnings": self.warnings, "sumo_errors": self.errors,
                "sumo_warning_kinds": dict(self.kinds), "sumo_log": str(self.path)}


class MutedStderr:
    """``with muted:`` points file descriptor 2 at /dev/null (libsumo's C++ code prints every
    warning there as well as into ``--log``); Python's own stderr output outside the block is
    untouched. Re-entrant use is cheap: two dup2 calls. :meth:`close` releases the fds."""

    def __init__(self) -> None:
        self._null = os.open(os.devnull, os.O_WRONLY)
        self._saved = os.dup(2)

    def __enter__(self) -> None:
        os.dup2(self._null, 2)

    def __exit__(self, *exc) -> None:
        os.dup2(self._saved, 2)

    def close(self) -> None:
        for fd in (self._null, self._saved):
            with _quiet():
                os.close(fd)


def has_option(args: Iterable[str], *names: str) -> bool:
    """Whether any of ``names`` is among ``args`` (``--x v`` or ``--x=v``)."""
    for a in args:
        if a.split("=", 1)[0] in names:
            return True
    return False


@dataclass
class RunOutputs:
    """Every writer of one run folder, opened before SUMO starts, closed after it stops."""

    out: Path | None
    fcd: FcdParts | FcdParquet | None = None
    steps: PartWriter | None = None
    sumo_log: SumoLog | None = None
    sumo_outputs: dict[str, str] = field(default_factory=dict)

    def listing(self) -> dict[str, Any]:
        """What the run wrote (for ``summary["outputs"]``)."""
        files: dict[str, Any] = {}
        if self.out is None:
            return files
        files["summary"] = str(self.out / "summary.json")
        if isinstance(self.fcd, FcdParts):
            files["fcd"] = str(self.fcd.folder)
        elif isinstance(self.fcd, FcdParquet):
            files["fcd"] = str(self.fcd.path)
        if self.steps is not None:
            files["kidl_steps"] = str(self.steps.folder)
        if self.sumo_log is not None:
            files["sumo_log"] = str(self.sumo_log.path)
        files.update({f"sumo:{k}": v for k, v in self.sumo_outputs.items()})
        return files


# -- reading a run back -------------------------------------------------------------------
def _parts(folder: Path) -> list[str]:
    return sorted(str(p) for p in Path(folder).glob("part-*.parquet"))


def read_parts(folder: Path, columns: Sequence[str] | None = None):
    """All closed parts of a folder (``fcd/``, ``kidl_steps/``) as one pandas DataFrame."""
    import pandas as pd
    import pyarrow.dataset as ds
    files = _parts(folder)
    if not files:
        return pd.DataFrame(columns=list(columns) if columns else None)
    return ds.dataset(files, format="parquet").to_table(columns=columns).to_pandas()


def read_fcd(run_dir: Path):
    """A run's FCD as one DataFrame with the columns of earlier versions
    (:data:`kidl_sumo.runner.FCD_COLUMNS`) plus ``odometer`` and ``leader_speed``:
    SUMO's rows from ``fcd/`` joined on (time, id) with the model's raw acceleration from
    ``kidl_steps/`` (SUMO labels a row with the step that moved the vehicle there; the
    plugin labels a command with the step it is applied in, so the two meet; null for SUMO's
    vehicles)."""
    run_dir = Path(run_dir)
    fcd = read_parts(run_dir / "fcd")
    if fcd.empty and (run_dir / "fcd.parquet").is_file():
        import pandas as pd
        fcd = pd.read_parquet(run_dir / "fcd.parquet").rename(columns=FCD_RENAME)
    steps_dir = run_dir / "kidl_steps"
    raw = read_parts(steps_dir, ["time", "id", "raw_accel"]) if steps_dir.is_dir() else None
    if raw is not None and not raw.empty and not fcd.empty:
        raw = raw.assign(t_key=np.round(raw["time"].to_numpy() * 1000)
                         .astype(np.int64)).drop(columns="time")
        fcd = fcd.assign(t_key=np.round(fcd["time"].to_numpy() * 1000).astype(np.int64))
        fcd = fcd.merge(raw, on=["t_key", "id"], how="left").drop(columns="t_key")
    elif "raw_accel" not in fcd.columns:
        fcd["raw_accel"] = np.nan
    first = ["time", "id", "vtype", "lane", "pos", "x", "speed", "accel", "raw_accel", "gap",
             "leader"]
    return fcd[[c for c in first if c in fcd.columns]
               + [c for c in fcd.columns if c not in first]]
