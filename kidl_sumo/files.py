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
from typing import Any


def strict_jsonable(obj: Any) -> Any:
    """``obj`` with every non-finite float replaced by None (numpy scalars/arrays included)."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: strict_jsonable(v) for k, v in obj.items()}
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


def write_json_atomic(path: Path, data: Any, **kwargs: Any) -> None:
    """Write strict JSON through a uniquely named temporary file and rename: readers (and a
    resumed sweep) never see half a file, concurrent writers never share a temporary."""
    path = Path(path)
    kwargs.setdefault("indent", 2)
    tmp = path.with_name(f".{path.name}.{uuid.uuid4().hex[:8]}.tmp")
    try:
        tmp.write_text(dumps_strict(data, **kwargs))
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
