"""The repository's data/ copies: every file the trainer and tests read is there, and each is
byte-identical to the shared folder it came from (compared whenever that folder exists)."""
from __future__ import annotations

import hashlib
import re

import pytest

from kidl_train.loaders import SHARED_DATASETS
from kidl_train.paths import data_dir, labels_dir, repo_root, shared_dir, trajectories_dir
from kidl_train.recorded import DEFAULT_LABEL_FILES

COPIES = {"labels": "labels", "trajectories": "data"}
"""Repository subfolder of data/ -> subfolder of the shared folder it copies."""


def _sha(path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_every_input_is_in_the_repository() -> None:
    assert data_dir() == repo_root() / "data"
    for name in DEFAULT_LABEL_FILES.values():
        assert (labels_dir() / name).is_file(), name
    for spec in SHARED_DATASETS.values():
        assert (trajectories_dir() / spec.file).is_file(), spec.file
    for style in ("", "_cautious", "_aggressive"):
        assert (labels_dir() / f"system_message{style}.txt").is_file()


def test_provenance_readme_lists_every_file_with_its_hash() -> None:
    text = (data_dir() / "README.md").read_text()
    listed = dict(re.findall(r"`([\w./-]+)`\s*\|\s*`([0-9a-f]{64})`", text))
    files = sorted(p for p in data_dir().glob("*/*") if p.is_file())
    assert files
    for p in files:
        rel = f"{p.parent.name}/{p.name}"
        assert rel in listed, f"{rel} missing from data/README.md"
        assert listed[rel] == _sha(p), f"{rel}: hash in data/README.md is stale"


@pytest.mark.skipif(not shared_dir().is_dir(), reason="no shared folder to compare with "
                    "(a fresh clone): the copies are checked against data/README.md instead")
def test_copies_are_byte_identical_to_shared() -> None:
    for mine, theirs in COPIES.items():
        src = shared_dir() / theirs
        names = sorted(p.name for p in src.iterdir() if p.is_file())
        assert names == sorted(p.name for p in (data_dir() / mine).iterdir() if p.is_file())
        for name in names:
            assert (data_dir() / mine / name).read_bytes() == (src / name).read_bytes(), name
