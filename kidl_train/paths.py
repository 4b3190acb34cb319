"""Where the repository and its read-only inputs are.

The label sets and real trajectories live in the repository under ``data/`` (byte-identical
copies of the project's shared folder, see ``data/README.md``), so a fresh clone trains,
evaluates and tests on its own:

* ``data/labels/``        LLM teacher label sets and their system messages
* ``data/trajectories/``  real leader-follower pairs (long format, gzip CSV)

``$KIDL_DATA_DIR`` names another folder with the same two subfolders (e.g. synthetic data in
a test). There is no silent fallback: a missing file is an error that names its path.
"""
from __future__ import annotations

import os
from pathlib import Path

DATA_DIR_ENV = "KIDL_DATA_DIR"
"""Environment variable naming a data folder (holding ``labels/`` and ``trajectories/``)."""
SHARED_DIR_ENV = "KIDL_SHARED_DIR"
"""Environment variable naming the shared folder the repository copies came from."""


def repo_root() -> Path:
    """The repository root (the folder above the ``kidl_train`` package)."""
    return Path(__file__).resolve().parents[1]


def data_dir() -> Path:
    """``$KIDL_DATA_DIR``, else ``<repo root>/data``."""
    env = os.environ.get(DATA_DIR_ENV)
    return Path(env).expanduser() if env else repo_root() / "data"


def labels_dir() -> Path:
    """The label sets: ``data_dir()/labels``."""
    return data_dir() / "labels"


def trajectories_dir() -> Path:
    """The real trajectory sets: ``data_dir()/trajectories``."""
    return data_dir() / "trajectories"


def shared_dir() -> Path:
    """``$KIDL_SHARED_DIR``, else ``<repo root>/../shared``: the origin of the repository's
    ``data/`` copies (only used to check they are still byte-identical). Not checked for
    existence."""
    env = os.environ.get(SHARED_DIR_ENV)
    return Path(env).expanduser() if env else repo_root().parent / "shared"
