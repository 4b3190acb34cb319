"""Small file helpers shared by the runner and the sweeps (no simulator, no torch).

Every JSON the project writes goes through :func:`dumps_strict` (or :func:`write_json_atomic`):
NaN and +-inf become ``null`` and the encoder runs with ``allow_nan=False``, so no file holds
the bare ``NaN`` that strict JSON parsers refuse.
"""
from __future__ import annotations

import json
import math
import os
import uuid
from pathlib import Path
from typing import Any, Mapping


def strict_jsonable(obj: Any) -> Any:
    """A copy of ``obj`` that is valid JSON: NaN/inf -> None, numpy and torch scalars and arrays
    -> Python, mapping keys -> str, tuples -> lists, sets -> sorted lists; anything else is
    left for the encoder's ``default`` (``str`` in :func:`dumps_strict`)."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, (bool, int, str)) or obj is None:
        return obj
    if isinstance(obj, Mapping):
        return {str(k): strict_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (set, frozenset)):
        return [strict_jsonable(v) for v in sorted(obj, key=str)]
    if isinstance(obj, (list, tuple)):
        return [strict_jsonable(v) for v in obj]
    tolist = getattr(obj, "tolist", None)  # numpy scalars and arrays, torch tensors
    if callable(tolist) and type(obj).__module__ in ("numpy", "torch"):
        return strict_jsonable(tolist())
    return obj


def dumps_strict(data: Any, **kwargs: Any) -> str:
    """``json.dumps`` that writes NaN/inf as null and refuses anything else non-standard.

    Objects json cannot encode are written as ``str(obj)`` (paths, enums), as before.
    """
    fallback = kwargs.pop("default", None) or str
    return json.dumps(strict_jsonable(data), allow_nan=False,
                      default=lambda obj: strict_jsonable(fallback(obj)), **kwargs)


def write_json_atomic(path: Path, data: Any, *, fsync: bool = False, **kwargs: Any) -> None:
    """Write strict JSON through a uniquely named temporary file and rename: readers (and a
    resumed sweep) never see half a file, concurrent writers never share a temporary.
    ``fsync``: flush the data to disk before the rename (a run's summary.json, which must
    survive a crash of the machine as well as of the process)."""
    path = Path(path)
    kwargs.setdefault("indent", 2)
    tmp = path.with_name(f".{path.name}.{uuid.uuid4().hex[:8]}.tmp")
    text = dumps_strict(data, **kwargs)
    try:
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.write(text)
            if fsync:
                fh.flush()
                os.fsync(fh.fileno())
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
