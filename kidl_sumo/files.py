"""Small file helpers shared by the runner and the sweeps (no simulator, no torch)."""
from __future__ import annotations

import json
import os
import uuid
from pathlib import Path
from typing import Any


def write_json_atomic(path: Path, data: dict[str, Any]) -> None:
    """Write JSON through a uniquely named temporary file and rename: readers (and a resumed
    sweep) never see half a file, concurrent writers never share a temporary."""
    tmp = path.with_name(f".{path.name}.{uuid.uuid4().hex[:8]}.tmp")
    tmp.write_text(json.dumps(data, indent=2, default=str))
    os.replace(tmp, path)
