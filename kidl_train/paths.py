"""Where the repository and the shared read-only inputs (``data/``, ``labels/``) are."""
from __future__ import annotations

import os
from pathlib import Path

SHARED_DIR_ENV = "KIDL_SHARED_DIR"
"""Environment variable naming the shared folder (the parent of ``data/`` and ``labels/``)."""


def repo_root() -> Path:
    """The repository root (the folder above the ``kidl_train`` package)."""
    return Path(__file__).resolve().parents[1]


def shared_dir() -> Path:
    """``$KIDL_SHARED_DIR``, else ``<repo root>/../shared``. Not checked for existence."""
    env = os.environ.get(SHARED_DIR_ENV)
    return Path(env).expanduser() if env else repo_root().parent / "shared"
